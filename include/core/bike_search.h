/* bike_search.h: design search for the bicycle that is self-stable from the
 * lowest speed.
 *
 * A search varies a few design quantities between manufacturability bounds,
 * keeps the rest of a base design, and minimizes a score computed from the
 * stable speed set of each candidate (bike_eig.h).  The optimizer is NLopt:
 * a global stage, then a local refinement from its best point, repeated
 * over several starts that run on worker threads.  Each start has its own
 * NLopt objects, its own eigenvalue workspace and its own seed (nlopt_srand
 * on the worker thread; Debian's NLopt keeps its generator thread-local),
 * and the starts are reduced in start order, so the result is bit-for-bit
 * the same for a given seed whatever the number of threads.
 *
 * Only search.c includes nlopt.h; the config names algorithms by NLopt's
 * own strings ("GN_ISRES", "LN_SBPLX", ...).  This module does no I/O.
 */
#ifndef BIKE_SEARCH_H
#define BIKE_SEARCH_H

#include <stddef.h>

#include "bike_eig.h"
#include "bike_err.h"
#include "bike_params.h"

/* ---- design variables -------------------------------------------------- */

/* What a variable sets.  BIKE_SVAR_PARAM is one benchmark parameter by its
 * table name; the others are physical design quantities mapped onto the
 * parameters of every candidate (bike_search_apply):
 *  - kF: IFyy = kF mF rF^2, IFxx = IFyy / 2 (a planar wheel); kR the same
 *    for the rear wheel (IRyy, IRxx from mR, rR);
 *  - xB_frac: xB = xB_frac w;
 *  - uH, hH: the front assembly's mass centre, uH [m] its perpendicular
 *    distance ahead of the steer axis and hH [m] its height above the
 *    ground: zH = -hH, xH = w + c - hH tan(lambda) + uH / cos(lambda).
 *    When only one of the two is a variable the other keeps the base
 *    design's value (computed from its xH, zH, w, c, lambda).
 * Whenever mH changes, the front assembly's inertias IHxx, IHyy, IHzz, IHxz
 * scale with mH / mH(base). */
typedef enum bike_svar_kind {
    BIKE_SVAR_PARAM,
    BIKE_SVAR_KF,
    BIKE_SVAR_KR,
    BIKE_SVAR_XB_FRAC,
    BIKE_SVAR_UH,
    BIKE_SVAR_HH
} bike_svar_kind;

typedef struct bike_search_var {
    char name[16];       /* as in the config: a parameter or kF, ... */
    bike_svar_kind kind;
    int param;           /* parameter index when kind is BIKE_SVAR_PARAM */
    double lo, hi;       /* bounds, in the variable's SI unit */
} bike_search_var;

#define BIKE_SEARCH_MAX_VARS 32

/* Resolves name into v (kind, param); ENOTFOUND when it is neither a
 * parameter of the table nor a derived quantity. */
int bike_search_var_resolve(const char *name, bike_search_var *v,
                            bike_err *err);

/* Unit of a variable as text ("m", "kg", "1", ...). */
const char *bike_search_var_unit(const bike_search_var *v);

/* ---- the configuration -------------------------------------------------- */

typedef enum bike_scorer {
    BIKE_SCORER_EXACT, /* bike_eig_stable_exact over [0, inf) */
    BIKE_SCORER_SWEEP  /* bike_eig_stable_sweep over [0, sweep_vmax] */
} bike_scorer;

typedef enum bike_objective {
    BIKE_OBJ_CRUISE,  /* lower end of the interval containing cruise_speed */
    BIKE_OBJ_LOWEST   /* lowest lower end of an interval >= min_width wide */
} bike_objective;

/* Defaults (bike_search_defaults). */
#define BIKE_SEARCH_CRUISE 6.0         /* [m/s] */
#define BIKE_SEARCH_SWEEP_VMAX 20.0    /* [m/s] */
#define BIKE_SEARCH_STARTS 8
#define BIKE_SEARCH_MAX_EVALS 100000   /* per start, global + local */
#define BIKE_SEARCH_LOCAL_FRACTION 0.25
#define BIKE_SEARCH_XTOL_REL 1e-12
#define BIKE_SEARCH_FTOL_ABS 1e-14
#define BIKE_SEARCH_THREADS 2
#define BIKE_SEARCH_TOP 5
#define BIKE_SEARCH_DISTINCT 1e-3      /* max-norm, in units of each range */
#define BIKE_SEARCH_BOUND_TOL 1e-4     /* "at a bound", same units */
#define BIKE_SEARCH_MAX_TOP 32
#define BIKE_SEARCH_MAX_STARTS 1024
#define BIKE_SEARCH_MARGIN_POINTS 401  /* grid of the margin set */

/* Score.  A candidate's stable intervals each cost lo + W (d + s), d the
 * interval's distance from the cruise speed (cruise objective), s its
 * shortfall from min_width; the cheapest is its interval, and
 * W * (constraint violations) is added: an exact L1 penalty, continuous
 * where an interval reaches the cruise speed or a constraint becomes
 * active, so the optimizer is led back to feasible designs.  Without any
 * stable interval: BIKE_SEARCH_PENALTY + BIKE_SEARCH_NO_INTERVAL_GAP + the
 * largest real part at the cruise speed + W * violation.  Not realizable:
 * BIKE_SEARCH_PENALTY_UNREAL + distance from the base design (in units of
 * the ranges).  Always finite.  Candidates are ranked feasible first (an
 * infeasible one ranks as score + BIKE_SEARCH_PENALTY). */
#define BIKE_SEARCH_PENALTY 1000.0
#define BIKE_SEARCH_PENALTY_UNREAL 10000.0
#define BIKE_SEARCH_VIOLATION_WEIGHT 100.0
#define BIKE_SEARCH_NO_INTERVAL_GAP 100.0

typedef struct bike_search_config {
    bike_params base;
    size_t nvars;
    bike_search_var var[BIKE_SEARCH_MAX_VARS];

    /* constraints (always: realizable, 0 < xT < w) */
    int has_offset;            /* fork offset rF sin(l) - c cos(l) bounded */
    double offset_lo, offset_hi; /* [m] */
    double sigma;    /* margin: stable means max Re <= -sigma [1/s]; 0 off */
    double min_width;          /* [m/s]; 0 off (with BIKE_OBJ_LOWEST: the
                                  width an interval needs) */
    double max_weave_freq;     /* [Hz] at the lowest stable speed; 0 off */

    /* objective and scorer */
    bike_objective objective;
    double cruise_speed;       /* [m/s] */
    bike_scorer scorer;
    double sweep_vmax;         /* [m/s] range of the sweep and margin set */
    size_t sweep_points;       /* grid of the sweep scorer */
    double sweep_vtol;         /* bisection tolerance of the sweep [m/s] */

    /* optimizer */
    char global_alg[32];       /* NLopt name, GN_* or G_MLSL* */
    char local_alg[32];        /* NLopt name, LN_*; "" for none */
    size_t starts;
    size_t max_evals;          /* per start, global + local */
    double local_fraction;     /* share of max_evals for the local stage */
    double xtol_rel, ftol_abs;
    unsigned long seed;
    size_t top;                /* distinct candidates kept */
    double distinct;           /* see BIKE_SEARCH_DISTINCT */
} bike_search_config;

/* Fills every field with the defaults above; base = benchmark bicycle,
 * no variables, GN_CRS2_LM then LN_BOBYQA, seed 1. */
void bike_search_defaults(bike_search_config *cfg);

/* Checks an algorithm name: global (GN_*, G_MLSL*, derivative-free) when
 * global is nonzero, else local (LN_*).  ENOTFOUND if NLopt does not know
 * it, EINVAL if it is of the wrong kind. */
int bike_search_check_algorithm(const char *name, int global, bike_err *err);

/* Checks a whole config: the base design realizable, each variable's
 * lo <= hi, the base design stays realizable with each variable alone at
 * either bound, algorithms, budgets, speeds.  The message begins with the
 * config key ("variables.w: ...", "optimizer.global: ..."). */
int bike_search_check_config(const bike_search_config *cfg, bike_err *err);

/* The base design's value of each variable (kF = IFyy / (mF rF^2), ...). */
void bike_search_base_values(const bike_search_config *cfg, double x[]);

/* The candidate with variable values x: the base design, the parameter
 * variables set, then the derived parameters recomputed. */
void bike_search_apply(const bike_search_config *cfg, const double x[],
                       bike_params *p);

/* ---- scoring ------------------------------------------------------------ */

typedef struct bike_search_eval {
    double score;         /* what the optimizer minimizes; always finite */
    int realizable;       /* bike_params_check passed */
    int feasible;         /* objective met and no constraint violated */
    double lowest;        /* objective value: lowest stable speed [m/s],
                             NAN when there is no such interval */
    double upper;         /* upper end of that interval (HUGE_VAL: none) */
    double violation;     /* sum of constraint violations (0 when met) */
    double gap;           /* distance to the objective (0 when met) */
    double xT;            /* total mass centre [m] */
    double fork_offset;   /* [m] */
    double weave_freq;    /* [Hz] at the lowest stable speed (computed by
                             bike_search_score only with max_weave_freq;
                             always for bike_search_run candidates) */
    bike_stable_set set;  /* the stable set the objective read */
} bike_search_eval;

/* Scores the candidate x.  ws is the caller's workspace (one per thread).
 * Returns BIKE_OK; every outcome (also unrealizable) is a score. */
int bike_search_score(const bike_search_config *cfg, bike_eig_ws *ws,
                      const double x[], bike_search_eval *ev);

/* ---- running ------------------------------------------------------------ */

/* Progress callback: called from worker threads, serialized by the search
 * (never concurrently), about every BIKE_SEARCH_PROGRESS_EVERY evaluations
 * of a start.  best is the lowest score so far. */
typedef void (*bike_search_progress_fn)(void *ctx, size_t evals,
                                        size_t budget, double best);
#define BIKE_SEARCH_PROGRESS_EVERY 512

/* Stop hook: called before every evaluation, from worker threads, maybe
 * concurrently (it must be thread-safe, e.g. read an atomic flag).  When
 * it returns nonzero the search stops (nlopt_force_stop; the calls NLopt
 * still makes before it looks, e.g. the rest of CRS2's initial
 * population, return at once) and bike_search_run returns BIKE_EFAIL,
 * "the search was stopped". */
typedef int (*bike_search_stop_fn)(void *ctx);

typedef struct bike_search_run_opts {
    size_t threads;                   /* >= 1 */
    bike_search_progress_fn progress; /* may be NULL */
    void *progress_ctx;
    bike_search_stop_fn stop;         /* may be NULL */
    void *stop_ctx;
} bike_search_run_opts;

typedef struct bike_search_candidate {
    double x[BIKE_SEARCH_MAX_VARS]; /* variable values */
    bike_params p;                  /* the design */
    bike_search_eval ev;
    size_t start;                   /* the start that found it */
} bike_search_candidate;

typedef struct bike_search_start {
    unsigned long seed;   /* nlopt_srand seed of this start */
    int global_status;    /* nlopt_result of each stage */
    int local_status;
    size_t evals;         /* evaluations of this start */
    size_t global_evals;  /* of which in the global stage */
    double best;          /* lowest score of this start */
    double *history;      /* [evals] score of evaluation i (0-based) */
} bike_search_start;

typedef struct bike_search_result {
    size_t ntop;                     /* top[0] is the winner */
    bike_search_candidate top[BIKE_SEARCH_MAX_TOP];
    int at_lower[BIKE_SEARCH_MAX_VARS]; /* winner's variable at a bound */
    int at_upper[BIKE_SEARCH_MAX_VARS];
    size_t evaluations;              /* all starts */
    size_t nstarts;
    bike_search_start *starts;       /* [nstarts] */
} bike_search_result;

/* Runs the search.  On BIKE_OK *res is allocated (free it with
 * bike_search_result_free); finding no feasible design is not an error:
 * check res->top[0].ev.feasible. */
int bike_search_run(const bike_search_config *cfg,
                    const bike_search_run_opts *opts,
                    bike_search_result **res, bike_err *err);

void bike_search_result_free(bike_search_result *res);

/* Limits of a config (bike_search_check_config): evaluations per start
 * (NLopt counts in int), sweep-scorer grid points and top speed [m/s]. */
#define BIKE_SEARCH_MAX_BUDGET 100000000
#define BIKE_SEARCH_MAX_POINTS 1000000
#define BIKE_SEARCH_MAX_VMAX 200.0

#endif
