/* gallery.c: every design of a folder and its exact self-stable speeds
 * (see bike_gallery.h). */
#include "bike_gallery.h"

#include "bike_io_dir.h"
#include "bike_model.h"

#include <math.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

/* One design: loaded, its model built, its speeds over [0, inf). */
static int entry(const char *dir, bike_gallery_entry *e, bike_err *err)
{
    char path[4096];
    bike_model m;
    int st, n;

    n = snprintf(path, sizeof(path), "%s/%s", dir, e->file);
    if ((n < 0) || ((size_t)n >= sizeof(path))) {
        return bike_err_set(err, BIKE_EINVAL, "%s/%s: path too long", dir,
                            e->file);
    }
    st = bike_io_load_design(path, &e->d, err);
    if (st == BIKE_OK) {
        st = bike_model_from_params(&e->d.p, &m, err);
        if (st != BIKE_OK) {
            bike_err_prefix(err, path);
        }
    }
    if (st != BIKE_OK) {
        return st;
    }
    if (bike_speeds_run(&m, 0.0, HUGE_VAL, &e->sp, err) != BIKE_OK) {
        bike_err_prefix(err, path);
        return BIKE_EFAIL;
    }
    return BIKE_OK;
}

int bike_gallery_run(const char *dir, bike_gallery *g, bike_err *err)
{
    char **names = NULL;
    size_t n = 0, k;
    int st;

    memset(g, 0, sizeof(*g));
    st = bike_io_list(dir, ".json", BIKE_GALLERY_MAX, "designs", &names, &n,
                      err);
    if (st != BIKE_OK) {
        return st;
    }
    g->e = calloc((n > 0) ? n : 1, sizeof(*g->e));
    if (g->e == NULL) {
        bike_io_names_free(names, n);
        return bike_err_set(err, BIKE_ENOMEM, "out of memory");
    }
    for (k = 0; k < n; k++) {
        g->e[k].file = names[k]; /* taken over */
    }
    free(names);
    g->n = n;
    for (k = 0; (k < n) && (st == BIKE_OK); k++) {
        st = entry(dir, &g->e[k], err);
    }
    return st;
}

void bike_gallery_free(bike_gallery *g)
{
    size_t k;

    if (g == NULL) {
        return;
    }
    for (k = 0; k < g->n; k++) {
        free(g->e[k].file);
    }
    free(g->e);
    memset(g, 0, sizeof(*g));
}
