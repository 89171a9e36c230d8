/* bike_uncert.h: the speeds of interest of a design whose parameters are
 * uncertain (its "uncertainty" object): the weave and capsize speeds (and
 * every other end of the stable set) as value +/- sigma, a Monte Carlo
 * check of those sigmas, and the probability that a speed is self-stable.
 *
 * Method (src/app/uncert.c has the details and sources):
 *  - first order: each end v of the exact stable set over [0, inf) is a
 *    smooth function of the 26 parameters (bike_sens.h: implicit
 *    differentiation of the Routh-Hurwitz condition that vanishes there),
 *    so sigma_v^2 = g^T S g with g_i = dv/dp_i and S the covariance of the
 *    parameters: S_ij = sigma_i R_ij sigma_j, R their correlation matrix
 *    (the design's "correlation"; the identity when it has none, and then
 *    sigma_v^2 = sum_i (dv/dp_i sigma_i)^2);
 *  - Monte Carlo: N samples p + sigma (L z), L the Cholesky factor of R
 *    (bike_stat_cholesky_psd) and z independent standard normal numbers
 *    that depend on the seed and the sample's index only
 *    (bike_stat_normals), so the numbers do not depend on how the samples
 *    are shared out; each sample is checked with the design's rule (a
 *    measured design with the measured-data rule, its allow_unphysical
 *    included, any other design strictly: bike_params_check); a sample
 *    that breaks it is counted as rejected, with the reason of the first
 *    one, and not used.  The mean and standard deviation of each speed
 *    over the accepted samples, with their standard errors, are set
 *    beside the first-order value: they agree when |std - sigma| is at
 *    most BIKE_UNCERT_AGREE_NSE standard errors of the std;
 *  - the probability that speed v is self-stable: the fraction of the
 *    accepted samples stable at v, and the first-order estimate
 *    sum_k [Phi((v - lo_k) / sigma_lo_k) - Phi((v - hi_k) / sigma_hi_k)]
 *    over the stable intervals [lo_k, hi_k] (Phi the standard normal
 *    distribution; exact for normal ends that keep their order).
 *
 * Correlations.  Parameters derived from the same raw measurements are
 * correlated (the torsional-pendulum inertias share the calibration rod,
 * the trail and the steer axis tilt share the head tube angle, ...).  A
 * BicycleParameters parameter file keeps only a standard deviation per
 * parameter; a design imported from raw measurements also carries their
 * correlations, and then both methods are exact to their order.  Without
 * "correlation" the parameters are taken as independent, as stored, which
 * for the measured bicycles overstates the spread of the speeds by 0-50 %
 * (README.md, "Uncertainty").
 *
 * The readings (weave, capsize, lowest stable speed) are those of
 * bike_speeds.h: of the intervals of the exact set over [0, inf) that meet
 * [from, to].  Nothing here writes files.  Ownership: a bike_uncert owns
 * its arrays; free it with bike_uncert_free, also after an error.
 */
#ifndef BIKE_UNCERT_H
#define BIKE_UNCERT_H

#include <stddef.h>
#include <stdint.h>

#include "bike_eig.h"
#include "bike_err.h"
#include "bike_io.h"
#include "bike_params.h"
#include "bike_sens.h"

/* Defaults of `eig` and `analyze`: 2000 samples (the standard error of a
 * standard deviation is then 1.6 % of it), seed 1. */
#define BIKE_UNCERT_SAMPLES 2000
#define BIKE_UNCERT_SEED 1
/* Most samples a run takes (memory: about 40 bytes a sample). */
#define BIKE_UNCERT_MAX_SAMPLES 10000000
/* Agreement of the Monte Carlo std with the first-order sigma, in
 * standard errors of the std. */
#define BIKE_UNCERT_AGREE_NSE 3.0
/* The automatic probability grid: BIKE_UNCERT_GRID speeds over the ends of
 * the stable intervals within the range, widened by BIKE_UNCERT_WINDOW_NSIGMA
 * times the largest first-order sigma (at least BIKE_UNCERT_WINDOW_FRAC of
 * the range) and clipped to the range. */
#define BIKE_UNCERT_GRID 401
#define BIKE_UNCERT_WINDOW_NSIGMA 4.0
#define BIKE_UNCERT_WINDOW_FRAC 0.02
/* Most speeds asked about (bike_uncert_opts.at). */
#define BIKE_UNCERT_MAX_AT 64

/* Which realizability rule the samples must pass. */
typedef enum bike_uncert_rule {
    BIKE_UNCERT_STRICT,    /* bike_params_check */
    BIKE_UNCERT_MEASURED,  /* bike_params_check_measured, the design's
                              sigmas */
    BIKE_UNCERT_UNPHYSICAL /* the same, allow_unphysical */
} bike_uncert_rule;

/* "strict", "measured", "measured, allow_unphysical". */
const char *bike_uncert_rule_name(bike_uncert_rule r);

typedef struct bike_uncert_opts {
    double from, to;     /* readings: intervals that meet [from, to] */
    size_t samples;      /* Monte Carlo samples, 0: none */
    uint64_t seed;
    bike_uncert_rule rule;
    const double *grid;  /* speeds of the probability curve, ascending
                            [m/s]; NULL with ngrid > 0: ngrid speeds over
                            the automatic window (above) */
    size_t ngrid;
    const double *at;    /* further speeds whose probability is asked
                            (any order, at most BIKE_UNCERT_MAX_AT) */
    size_t nat;
} bike_uncert_opts;

/* from 0, to 10, BIKE_UNCERT_SAMPLES, BIKE_UNCERT_SEED, strict, the
 * automatic grid of BIKE_UNCERT_GRID speeds, no speeds asked about. */
void bike_uncert_defaults(bike_uncert_opts *o);

/* The Monte Carlo statistics of one speed. */
typedef struct bike_uncert_stat {
    size_t n;            /* accepted samples where the speed exists */
    double mean, std;    /* [m/s]; std with n - 1; NAN when n < 2 */
    double se_mean;      /* std / sqrt(n) */
    double se_std;       /* std / sqrt(2 (n - 1)) (normal samples) */
    double q025, q975;   /* the 2.5 % and 97.5 % quantiles (order
                            statistics, linear interpolation) */
} bike_uncert_stat;

/* A speed of interest (or an end of the set) with its uncertainty. */
typedef struct bike_uncert_value {
    double v;            /* nominal [m/s], NAN: none (INFINITY: no upper
                            end) */
    int end;             /* index in sens.end, -1: none */
    int status;          /* bike_sens_status of the derivative */
    double sigma;        /* first order [m/s], NAN: undefined */
    bike_uncert_stat mc; /* Monte Carlo (n = 0: not run) */
    size_t missing;      /* accepted samples without it (another shape of
                            the set, or no such speed) */
    int agrees;          /* 1/0: the MC std agrees with sigma; -1: not
                            tested (no MC, or sigma undefined) */
} bike_uncert_value;

typedef struct bike_uncert {
    bike_uncert_opts o;        /* as run (grid: u's own copy) */
    bike_params p;             /* nominal */
    double sigma_p[BIKE_NPARAMS]; /* the parameters' standard deviations */
    size_t nuncertain;         /* parameters with sigma > 0 */
    int correlated;            /* a correlation matrix was given */
    double corr[BIKE_NPARAMS][BIKE_NPARAMS]; /* it (the identity when
                                                none) */
    double chol[BIKE_NPARAMS][BIKE_NPARAMS]; /* its factor L, R = L L^T */
    bike_sens sens;            /* nominal set over [0, inf), derivatives */
    bike_uncert_value end[BIKE_SENS_MAX_ENDS]; /* sens.n of them */
    bike_uncert_value weave, capsize, lowest;  /* the readings */
    /* Monte Carlo */
    size_t samples;            /* drawn (0: not run) */
    size_t accepted, rejected; /* accepted + rejected = samples */
    size_t reject_first;       /* index of the first rejected sample */
    char reject_msg[BIKE_ERR_MSG]; /* its reason ("" when none) */
    size_t reshaped;           /* accepted samples whose set has another
                                  number or kind of ends than the nominal */
    /* The probability of self-stability on the grid (o.ngrid values
     * each) and at the speeds asked about (o.nat values each). */
    double *grid;              /* the grid's speeds (owned) [m/s] */
    double *p_mc;              /* fraction of accepted samples [0, 1];
                                  NAN when none was accepted (or no MC) */
    double *p_fo;              /* first order; NAN when an end's sigma is
                                  undefined */
    double at[BIKE_UNCERT_MAX_AT];
    double at_mc[BIKE_UNCERT_MAX_AT], at_fo[BIKE_UNCERT_MAX_AT];
} bike_uncert;

/* Runs the analysis of parameters p with standard deviations sigma (table
 * order, finite and >= 0) and correlation matrix corr (row-major
 * BIKE_NPARAMS x BIKE_NPARAMS, 1 on the diagonal, positive
 * semi-definite; NULL: independent) into *u.  BIKE_EINVAL for a bad
 * option (a range, a grid not ascending, too many samples), a bad sigma
 * or correlation matrix, or a p without a model; BIKE_ENOMEM.  A sample
 * that is rejected is an outcome, not an error. */
int bike_uncert_run(const bike_params *p, const double sigma[BIKE_NPARAMS],
                    const double *corr, const bike_uncert_opts *o,
                    bike_uncert *u, bike_err *err);

/* The same for design d: its sigmas (d->sigma, all 0 without an
 * "uncertainty" object), its correlations (when it has them) and the rule
 * of its "measured" and "allow_unphysical" (o->rule is ignored). */
int bike_uncert_design(const bike_design *d, const bike_uncert_opts *o,
                       bike_uncert *u, bike_err *err);

void bike_uncert_free(bike_uncert *u);

/* The first-order probability that v is self-stable (see above); NAN when
 * an end's sigma is undefined. */
double bike_uncert_prob_first_order(const bike_uncert *u, double v);

#endif
