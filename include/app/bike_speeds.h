/* bike_speeds.h: the speeds of interest of one design over a range, the
 * way every command reports them (eig, analyze, compare, gallery, search),
 * and the eigenvalues over a speed grid for the figures and tables.
 *
 * The set is the exact stable set over [0, inf) (Routh-Hurwitz,
 * bike_eig_stable_exact), restricted to the intervals that meet
 * [from, to] and kept with their true ends (which may lie outside).
 */
#ifndef BIKE_SPEEDS_H
#define BIKE_SPEEDS_H

#include <stddef.h>

#include "bike_eig.h"
#include "bike_err.h"
#include "bike_model.h"

typedef struct bike_speeds {
    double from, to;      /* the range [m/s]; to may be HUGE_VAL */
    bike_stable_set full; /* exact, over [0, inf) */
    bike_stable_set set;  /* the intervals of full that meet [from, to] */
    double weave;         /* weave speed of set [m/s], NAN: none */
    double capsize;       /* capsize speed of set [m/s], NAN: none */
    double lowest;        /* lowest stable speed of set [m/s], NAN: none */
    double onset;         /* weave onset v_d in [from, to] [m/s], NAN: none
                             (or to not finite) */
} bike_speeds;

/* Fills s for the model m over [from, to], 0 <= from < to. */
int bike_speeds_run(const bike_model *m, double from, double to,
                    bike_speeds *s, bike_err *err);

/* Eigenvalues over a speed grid (owned; bike_speeds_grid_free). */
typedef struct bike_speeds_grid {
    size_t n;         /* speeds */
    double *v;        /* [n] m/s: from + (to - from) i / (n - 1), the last
                         exactly to */
    double *re, *im;  /* [4 n], ordered as bike_eig_sort */
    bike_mode *mode;  /* [4 n] */
} bike_speeds_grid;

/* Eigenvalues of m at n >= 2 speeds over [from, to] (bike_eig_sweep).
 * BIKE_ENOMEM, or BIKE_EFAIL when LAPACK does not converge. */
int bike_speeds_grid_run(const bike_model *m, double from, double to,
                         size_t n, bike_speeds_grid *g, bike_err *err);

void bike_speeds_grid_free(bike_speeds_grid *g);

#endif
