/* compare.c: the readings of several designs side by side (see
 * bike_compare.h). */
#include "bike_compare.h"

#include "bike_params.h"

#include <math.h>
#include <stdlib.h>
#include <string.h>

int bike_compare_init(bike_compare *c, double from, double to,
                      size_t points, size_t cap, bike_err *err)
{
    memset(c, 0, sizeof(*c));
    c->from = from;
    c->to = to;
    c->points = points;
    c->it = calloc((cap > 0) ? cap : 1, sizeof(*c->it));
    if (c->it == NULL) {
        return bike_err_set(err, BIKE_ENOMEM, "out of memory");
    }
    c->cap = cap;
    return BIKE_OK;
}

int bike_compare_add(bike_compare *c, const char *path, bike_err *err)
{
    bike_compare_item *it;
    size_t n = strlen(path);
    int st;

    if (c->n == c->cap) {
        return bike_err_set(err, BIKE_EINVAL, "too many designs");
    }
    it = &c->it[c->n];
    memset(it, 0, sizeof(*it));
    st = bike_io_load_design(path, &it->d, err);
    if (st == BIKE_OK) {
        st = bike_model_from_params(&it->d.p, &it->m, err);
        if (st != BIKE_OK) {
            bike_err_prefix(err, path);
        }
    }
    if (st != BIKE_OK) {
        return st;
    }
    it->path = malloc(n + 1);
    if (it->path == NULL) {
        return bike_err_set(err, BIKE_ENOMEM, "out of memory");
    }
    memcpy(it->path, path, n + 1);
    c->n++;
    return BIKE_OK;
}

/* The readings of one design. */
static int analyse(const bike_compare *c, bike_compare_item *it,
                   bike_eig_ws *ws, bike_err *err)
{
    double A[16], re[4], im[4];
    bike_mode mode[4];
    int st;

    st = bike_speeds_run(&it->m, c->from, c->to, &it->sp, err);
    if (st != BIKE_OK) {
        return st;
    }
    it->weave_im = nan("");
    if (isfinite(it->sp.lowest)) {
        bike_model_A(&it->m, it->sp.lowest, A);
        st = bike_eig_values(ws, A, re, im);
        if (st != BIKE_OK) {
            return bike_err_set(err, st, "eigenvalues at %g m/s failed",
                                it->sp.lowest);
        }
        bike_eig_sort(re, im, mode);
        it->weave_im = (mode[0] == BIKE_MODE_WEAVE) ? fabs(im[0]) : 0.0;
    }
    it->mass = bike_params_total_mass(&it->d.p);
    bike_params_total_com(&it->d.p, &it->xT, &it->zT);
    if (c->points > 0) {
        st = bike_speeds_grid_run(&it->m, c->from, c->to, c->points,
                                  &it->grid, err);
    }
    return st;
}

int bike_compare_run(bike_compare *c, bike_err *err)
{
    bike_eig_ws *ws = bike_eig_ws_alloc();
    size_t i;
    int st = BIKE_OK;

    if (ws == NULL) {
        return bike_err_set(err, BIKE_ENOMEM, "out of memory");
    }
    for (i = 0; (i < c->n) && (st == BIKE_OK); i++) {
        st = analyse(c, &c->it[i], ws, err);
        if (st != BIKE_OK) {
            bike_err_prefix(err, c->it[i].path);
        }
    }
    bike_eig_ws_free(ws);
    return st;
}

void bike_compare_free(bike_compare *c)
{
    size_t i;

    if (c == NULL) {
        return;
    }
    for (i = 0; i < c->n; i++) {
        free(c->it[i].path);
        bike_speeds_grid_free(&c->it[i].grid);
    }
    free(c->it);
    memset(c, 0, sizeof(*c));
}

int bike_compare_differs(const bike_compare *c, size_t i, size_t k)
{
    return bike_params_get(&c->it[0].d.p, k) !=
           bike_params_get(&c->it[i].d.p, k);
}
