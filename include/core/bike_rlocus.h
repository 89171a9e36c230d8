/* bike_rlocus.h: steer-torque feedback T_delta = -k y, y = C x, from the
 * root locus: the open-loop transfer function y(s)/T_delta(s), closed-loop
 * eigenvalues over gains of both signs, the stabilizing gain set (exact
 * and sampled), and a chosen gain within the human control bandwidth.
 *
 * x = [phi, delta, phi_dot, delta_dot]; positive roll and steer are to the
 * right (the seed lab's convention).  Roll-rate feedback: C = [0 0 1 0],
 * k in N m s/rad; roll-angle feedback: C = [1 0 0 0], k in N m/rad.  The
 * closed loop is A_cl(k) = A(v) - B[:, 1] k C.
 *
 * Transfer function.  With P(s) = M s^2 + v C1 s + g K0 + v^2 K2 and the
 * torque on the steer row, Cramer's rule gives
 *     phi(s)/T_delta(s) = -(M12 s^2 + v C1_12 s + K12) / det P(s),
 * and roll rate multiplies the numerator by s.  The closed-loop
 * characteristic polynomial is den(s) + k num(s): each coefficient is
 * linear in k, a_i(k) = a_i + k b_i, so the Routh-Hurwitz conditions
 * a_0..a_3 > 0 and D3 = a1 a2 a3 - a4 a1^2 - a0 a3^2 > 0 (a cubic in k)
 * give the stabilizing set exactly.
 *
 * Ownership: bike_rlocus_run allocates the locus inside its result; the
 * caller frees it with bike_rlocus_result_free.  Nothing here prints.
 */
#ifndef BIKE_RLOCUS_H
#define BIKE_RLOCUS_H

#include <stddef.h>

#include "bike_eig.h"
#include "bike_err.h"
#include "bike_model.h"

typedef enum bike_rlocus_feedback {
    BIKE_RLOCUS_ROLL_RATE,  /* y = phi_dot [rad/s] */
    BIKE_RLOCUS_ROLL_ANGLE  /* y = phi [rad] */
} bike_rlocus_feedback;

/* "roll-rate" / "roll-angle" <-> enum; from_string returns BIKE_OK or
 * BIKE_ENOTFOUND. */
const char *bike_rlocus_feedback_name(bike_rlocus_feedback fb);
int bike_rlocus_feedback_from_string(const char *s,
                                     bike_rlocus_feedback *fb);
/* Unit of k: "N m s/rad" or "N m/rad". */
const char *bike_rlocus_gain_unit(bike_rlocus_feedback fb);

/* The output row C (1x4). */
void bike_rlocus_output(bike_rlocus_feedback fb, double C[4]);

/* A_cl(k) = A(v) - B[:, 1] k C (row-major 4x4). */
void bike_rlocus_A_cl(const bike_model *m, double v, bike_rlocus_feedback fb,
                      double k, double A[16]);

/* ---- transfer function ------------------------------------------------ */

typedef struct bike_rlocus_tf {
    double num[5];   /* num[i]: coefficient of s^i [rad / (N m) units] */
    size_t num_deg;  /* 3 (roll rate) or 2 (roll angle) */
    double den[5];   /* den[i]: coefficient of s^i, den[4] = det M */
    double pole_re[4], pole_im[4]; /* roots of den, as bike_eig_sort */
    size_t nzeros;                 /* roots of num: num_deg of them */
    double zero_re[3], zero_im[3]; /* sorted by real, then imag part */
} bike_rlocus_tf;

/* y(s)/T_delta(s) at speed v.  Poles are the roots of den computed from
 * its companion matrix (bike_eig_values), zeros the closed-form roots of
 * the numerator.  BIKE_EINVAL if the numerator vanishes identically. */
int bike_rlocus_transfer(bike_eig_ws *ws, const bike_model *m, double v,
                         bike_rlocus_feedback fb, bike_rlocus_tf *tf,
                         bike_err *err);

/* ---- stabilizing gain sets -------------------------------------------- */

/* What ends an interval of stabilizing gains. */
typedef enum bike_rlocus_end {
    BIKE_RLOCUS_END_RANGE, /* the end of the sampled gain range */
    BIKE_RLOCUS_END_INF,   /* none: stable for every larger |k| */
    BIKE_RLOCUS_END_REAL,  /* a real eigenvalue crosses 0: a0(k) = 0 */
    BIKE_RLOCUS_END_HOPF,  /* a complex pair crosses: D3(k) = 0 */
    BIKE_RLOCUS_END_OTHER  /* another Routh-Hurwitz coefficient */
} bike_rlocus_end;

const char *bike_rlocus_end_name(bike_rlocus_end e);

typedef struct bike_rlocus_interval {
    double lo, hi; /* gains; -HUGE_VAL / HUGE_VAL when unbounded */
    bike_rlocus_end lo_kind, hi_kind;
} bike_rlocus_interval;

#define BIKE_RLOCUS_MAX_INTERVALS 8

typedef struct bike_rlocus_set {
    size_t n;
    bike_rlocus_interval iv[BIKE_RLOCUS_MAX_INTERVALS];
} bike_rlocus_set;

/* Exact stabilizing set over all real k from the Routh-Hurwitz conditions;
 * the cubic D3(k) and the linear a_i(k) are solved by bracketing between
 * the roots of their derivatives and bisection to full precision.  The
 * real roots of all conditions (also those that bound nothing) go to
 * breaks[] (sorted, distinct) when breaks is not NULL. */
#define BIKE_RLOCUS_MAX_BREAKS 7
int bike_rlocus_stable_exact(const bike_model *m, double v,
                             bike_rlocus_feedback fb, bike_rlocus_set *set,
                             double breaks[BIKE_RLOCUS_MAX_BREAKS],
                             size_t *nbreaks, bike_err *err);

/* ---- root locus ------------------------------------------------------- */

typedef struct bike_rlocus_locus {
    size_t n;   /* samples, k ascending */
    size_t cap;
    double *k;  /* [cap] gains */
    double *re; /* [4 cap] eigenvalues; column j follows one branch */
    double *im; /* [4 cap] */
    double *maxre; /* [cap] largest real part [1/s] */
} bike_rlocus_locus;

void bike_rlocus_locus_free(bike_rlocus_locus *L);

/* Options; bike_rlocus_defaults fills them. */
#define BIKE_RLOCUS_MAX_FREQ 10.0   /* human arm control bandwidth [rad/s] */
#define BIKE_RLOCUS_POINTS 401      /* initial uniform gain samples */
#define BIKE_RLOCUS_MOVE_TOL 0.05   /* refine while a branch moves > [1/s] */
#define BIKE_RLOCUS_MAX_POINTS 40000
#define BIKE_RLOCUS_MIN_DK_REL 1e-9 /* smallest gap / range width */
#define BIKE_RLOCUS_KTOL_REL 1e-14  /* bisection width / |k| */
#define BIKE_RLOCUS_CHOOSE_POINTS 4001 /* grid over each admissible interval */
#define BIKE_RLOCUS_RANGE_FACTOR 2.0   /* auto range: this x largest end */
#define BIKE_RLOCUS_EXPAND_FACTOR 10.0 /* auto range growth ... */
#define BIKE_RLOCUS_MAX_EXPAND 4       /* ... at most this many times */

typedef struct bike_rlocus_opts {
    double max_freq;     /* bound on every closed-loop |Im| [rad/s] */
    double klo, khi;     /* gain range; both NAN: automatic (symmetric) */
    size_t points;       /* initial uniform samples (>= 3) */
    double move_tol;     /* adaptive sampling threshold [1/s] */
    size_t max_points;   /* cap of samples */
    double min_dk_rel;   /* smallest sample gap relative to khi - klo */
    double ktol_rel;     /* bisection tolerance relative to |k| */
    size_t choose_points;/* grid points for the choice per interval */
    double range_factor; /* automatic range factor */
} bike_rlocus_opts;

void bike_rlocus_defaults(bike_rlocus_opts *o);

/* Closed-loop eigenvalues over [klo, khi]: a uniform grid, then midpoints
 * inserted wherever some eigenvalue moves more than move_tol between
 * neighbours (matched by the permutation of least largest distance), until
 * none does or max_points is reached; finally each sample's eigenvalues
 * are ordered to follow the branches.  L is allocated here. */
int bike_rlocus_locus_compute(bike_eig_ws *ws, const bike_model *m,
                              double v, bike_rlocus_feedback fb, double klo,
                              double khi, const bike_rlocus_opts *o,
                              bike_rlocus_locus *L, bike_err *err);

/* Stabilizing set within [L->k[0], L->k[n-1]] from the samples: each sign
 * change of max Re between neighbours refined by bisection. */
int bike_rlocus_stable_sampled(bike_eig_ws *ws, const bike_model *m,
                               double v, bike_rlocus_feedback fb,
                               const bike_rlocus_locus *L, double ktol_rel,
                               bike_rlocus_set *set, bike_err *err);

/* Largest real part and largest |Im| of the eigenvalues of A_cl(k). */
int bike_rlocus_eval(bike_eig_ws *ws, const bike_model *m, double v,
                     bike_rlocus_feedback fb, double k, double *maxre,
                     double *maxim);

/* ---- the whole analysis and the chosen gain --------------------------- */

typedef enum bike_rlocus_outcome {
    BIKE_RLOCUS_CHOSEN,        /* a gain was chosen */
    BIKE_RLOCUS_NONE_STABLE,   /* no gain stabilizes (in the range) */
    BIKE_RLOCUS_NONE_IN_BAND   /* stabilizing gains exist, none keeps
                                  every |Im| <= max_freq */
} bike_rlocus_outcome;

typedef struct bike_rlocus_result {
    bike_rlocus_feedback fb;
    double v;                   /* speed [m/s] */
    double max_freq;            /* the bandwidth used [rad/s] */
    bike_rlocus_tf tf;
    double klo, khi;            /* gain range used */
    bike_rlocus_locus locus;
    bike_rlocus_set exact;      /* over all k */
    bike_rlocus_set sampled;    /* within [klo, khi] */
    bike_rlocus_outcome outcome;
    double gain;                /* chosen k, NAN unless CHOSEN */
    double maxre;               /* its largest real part [1/s] */
    double cl_re[4], cl_im[4];  /* closed-loop eigenvalues (bike_eig_sort) */
    double damping[4];          /* -Re/|lambda| (NAN for lambda = 0) */
    double freq[4];             /* natural frequency |lambda| [rad/s] */
    int steers_into_fall;       /* 1 when k < 0 (torque along the roll) */
} bike_rlocus_result;

/* Transfer function, exact set, the chosen gain, the locus over the range
 * and the sampled set.  The automatic range is symmetric: range_factor
 * times the largest finite end of the stabilizing set (else of any
 * Routh-Hurwitz condition), rounded up to 1, 2 or 5 times a power of ten,
 * and grown EXPAND_FACTOR-fold (at most MAX_EXPAND times) while the best
 * gain sits at an end the range cut off.  The chosen gain: over the
 * stabilizing set within the range, every closed-loop |Im| <= max_freq,
 * the most negative largest real part (choose_points grid per interval,
 * then golden-section refinement around the best grid point).  "No gain"
 * is an outcome, not an error. */
int bike_rlocus_run(const bike_model *m, double v, bike_rlocus_feedback fb,
                    const bike_rlocus_opts *o, bike_rlocus_result *r,
                    bike_err *err);

void bike_rlocus_result_free(bike_rlocus_result *r);

/* One sentence on what the sign of k means for feedback fb: k < 0 applies
 * steer torque in the direction of the roll (steer into the fall). */
const char *bike_rlocus_sign_meaning(bike_rlocus_feedback fb, double k);

#endif
