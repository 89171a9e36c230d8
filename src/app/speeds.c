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
    if (isfinite(to)) {
        bike_eig_ws *ws = bike_eig_ws_alloc();
        if (ws == NULL) {
            return bike_err_set(err, BIKE_ENOMEM, "out of memory");
        }
        s->onset = bike_modes_weave_onset(ws, m, from, to);
        bike_eig_ws_free(ws);
    } else {
        s->onset = nan("");
    }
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
    if (st == BIKE_OK) {
        /* Names by continuity in speed (bike_modes.h), not by shape. */
        st = bike_modes_name(ws, m, g->v, n, g->re, g->im, g->mode,
                             &g->modes);
    }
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

/* Do [a, b] and [c, d] share more than a point? */
static int overlap(double a, double b, double c, double d)
{
    return (a < d) && (c < b);
}

static int close_to(double a, double b)
{
    return fabs(a - b) <= BIKE_SPEEDS_CHECK_TOL * fmax(1.0, fabs(b));
}

int bike_speeds_check_sweep(const bike_speeds *sp, const bike_interval *sw,
                            size_t n, size_t points,
                            const bike_speeds_grid *g, bike_speeds_check *c)
{
    int used[BIKE_MAX_INTERVALS] = {0};
    size_t i, j;

    memset(c, 0, sizeof(*c));
    c->spacing = (points > 1) ? (sp->to - sp->from) / (double)(points - 1)
                              : nan("");
    c->floor_from = nan("");
    for (i = 0; i < sp->set.n; i++) {
        double lo = fmax(sp->set.iv[i].lo, sp->from);
        double hi = fmin(sp->set.iv[i].hi, sp->to);
        if (!(hi > lo) || close_to(hi, lo)) {
            used[i] = 2; /* only touches the range */
        }
    }
    for (j = 0; j < n; j++) {
        int hit = 0;
        for (i = 0; i < sp->set.n; i++) {
            double lo = fmax(sp->set.iv[i].lo, sp->from);
            double hi = fmin(sp->set.iv[i].hi, sp->to);
            if ((used[i] == 2) || !overlap(lo, hi, sw[j].lo, sw[j].hi)) {
                continue;
            }
            hit = 1;
            if (used[i]) {
                c->extra++; /* a second piece of one exact interval */
                break;
            }
            used[i] = 1;
            if (!close_to(sw[j].lo, lo) || !close_to(sw[j].hi, hi)) {
                c->moved++;
            }
            c->worst = fmax(c->worst, fmax(fabs(sw[j].lo - lo),
                                           fabs(sw[j].hi - hi)));
            break;
        }
        if (!hit) {
            c->extra++;
        }
    }
    for (i = 0; i < sp->set.n; i++) {
        if (used[i] == 0) {
            c->missed++;
        }
    }
    /* From the end back to the last grid speed whose sign is resolved. */
    for (i = (g != NULL) ? g->n : 0; i-- > 0;) {
        const double *re = g->re + 4 * i, *im = g->im + 4 * i;
        double mr = fmax(fmax(re[0], re[1]), fmax(re[2], re[3]));
        if (fabs(mr) > bike_eig_sign_floor(re, im)) {
            break;
        }
        c->floor_from = g->v[i];
    }
    return (c->missed == 0) && (c->extra == 0) && (c->moved == 0);
}
