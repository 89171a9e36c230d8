/* speeds.c: the speeds of interest of a design and its eigenvalues over a
 * speed grid (see bike_speeds.h). */
#include "bike_speeds.h"

#include <math.h>
#include <stdlib.h>
#include <string.h>

int bike_speeds_run(const bike_model *m, double from, double to,
                    bike_speeds *s, bike_err *err)
{
    size_t i;
    int st;

    memset(s, 0, sizeof(*s));
    s->from = from;
    s->to = to;
    st = bike_eig_stable_exact(m, 0.0, HUGE_VAL, &s->full, err);
    if (st != BIKE_OK) {
        return st;
    }
    for (i = 0; i < s->full.n; i++) {
        if ((s->full.iv[i].hi > from) && (s->full.iv[i].lo < to)) {
            s->set.iv[s->set.n++] = s->full.iv[i];
        }
    }
    s->weave = bike_eig_weave_speed(&s->set);
    s->capsize = bike_eig_capsize_speed(&s->set);
    s->lowest = bike_eig_lowest_stable(&s->set);
    s->onset = isfinite(to) ? bike_eig_weave_onset(m, from, to) : nan("");
    return BIKE_OK;
}

int bike_speeds_grid_run(const bike_model *m, double from, double to,
                         size_t n, bike_speeds_grid *g, bike_err *err)
{
    bike_eig_ws *ws;
    size_t i;
    int st;

    memset(g, 0, sizeof(*g));
    if (n < 2) {
        return bike_err_set(err, BIKE_EINVAL, "a speed grid needs 2 points");
    }
    g->v = malloc(n * sizeof(*g->v));
    g->re = malloc(4 * n * sizeof(*g->re));
    g->im = malloc(4 * n * sizeof(*g->im));
    g->mode = malloc(4 * n * sizeof(*g->mode));
    ws = bike_eig_ws_alloc();
    if ((g->v == NULL) || (g->re == NULL) || (g->im == NULL) ||
        (g->mode == NULL) || (ws == NULL)) {
        bike_eig_ws_free(ws);
        bike_speeds_grid_free(g);
        return bike_err_set(err, BIKE_ENOMEM, "out of memory");
    }
    g->n = n;
    for (i = 0; i < n; i++) {
        g->v[i] = (i + 1 == n)
                      ? to
                      : from + (to - from) * (double)i / (double)(n - 1);
    }
    st = bike_eig_sweep(ws, m, g->v, n, g->re, g->im, g->mode);
    bike_eig_ws_free(ws);
    if (st != BIKE_OK) {
        return bike_err_set(err, st, "the eigenvalues could not be computed "
                                     "(LAPACK dgeev did not converge)");
    }
    return BIKE_OK;
}

void bike_speeds_grid_free(bike_speeds_grid *g)
{
    if (g != NULL) {
        free(g->v);
        free(g->re);
        free(g->im);
        free(g->mode);
        memset(g, 0, sizeof(*g));
    }
}
