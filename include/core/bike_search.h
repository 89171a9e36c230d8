/* bike_search.h: design search for the bicycle that is self-stable from the
 * lowest speed.
 *
 * A search varies a few design quantities between manufacturability bounds,
 * keeps the rest of a base design, and minimizes a score computed from the
 * stable speed set of each candidate (bike_eig.h).  The optimizer is NLopt:
 * a global stage, then a local refinement from its best point, repeated
 * over several starts that run on worker threads.  A config may screen
 * the box first (the points of a Halton set, scored on the threads) and
 * begin each start at one of the best distinct points of the screen; the
 * global stage may then be left out ("global": "").  A gradient-based
 * local stage whose NLopt algorithm takes inequality constraints
 * (LD_SLSQP, LD_MMA, LD_CCSAQ) minimises the objective's value with the
 * rows' slacks as constraints (bike_search_score_grad gives both
 * exactly), not the penalized score, whose kinks at an active
 * requirement stall a quasi-Newton method.  Each start has its own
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
#include "bike_lin.h"
#include "bike_params.h"
#include "bike_quant.h"
#include "bike_sens.h"

/* ---- design variables -------------------------------------------------- */

/* A variable is one benchmark parameter by its table name or one of the
 * design quantities of bike_quant.h that are variables (kF, head_angle,
 * ...); bike_search_apply maps the values of a config's variables onto
 * the base design by bike_quant_apply, whose comment gives the rules
 * (the inertias that follow masses and radii among them). */
typedef struct bike_search_var {
    char name[16];       /* as in the config: a parameter or kF, ... */
    int param;           /* parameter index, or -1 (bike_quant_var) */
    int quant;           /* bike_quant_id, or -1 */
    int knot;            /* gain_N: the gain of knot N (1-based) of the
                            config's control law, param and quant -1;
                            0: not a gain */
    double lo, hi;       /* bounds, in the variable's SI unit */
} bike_search_var;

#define BIKE_SEARCH_MAX_VARS BIKE_QUANT_MAX_VARS

/* Resolves name into v (param, quant); ENOTFOUND when it is neither a
 * parameter of the table nor a design variable of bike_quant.h. */
int bike_search_var_resolve(const char *name, bike_search_var *v,
                            bike_err *err);

/* A gain of the control law as a variable: name "gain_N", N a knot of
 * the law's schedule (1 to BIKE_LIN_MAX_KNOTS; the config check bounds
 * it by the law's own knots).  BIKE_ENOTFOUND for another name. */
int bike_search_var_gain(const char *name, bike_search_var *v,
                         bike_err *err);

/* Unit of a variable as text ("m", "kg", "1", ...; a gain's: "N m s/rad"
 * or "N m/rad" by the law of the config, bike_search_var_unit_in). */
const char *bike_search_var_unit(const bike_search_var *v);

/* ---- the configuration -------------------------------------------------- */

typedef enum bike_scorer {
    BIKE_SCORER_EXACT, /* bike_eig_stable_exact over [0, inf) */
    BIKE_SCORER_SWEEP  /* bike_eig_stable_sweep over [0, sweep_vmax] */
} bike_scorer;

/* The built-in objectives: their row numbers in bike_search_objectives()
 * (a config's objective is a row number; a new objective is a new row). */
typedef enum bike_objective {
    BIKE_OBJ_CRUISE,  /* lower end of the interval containing cruise_speed */
    BIKE_OBJ_LOWEST   /* lowest lower end of an interval >= min_width wide */
} bike_objective;

const char *bike_search_scorer_name(bike_scorer s); /* "exact", "sweep" */
/* BIKE_OK, or BIKE_ENOTFOUND for an unknown name. */
int bike_search_scorer_from_string(const char *name, bike_scorer *s);

/* Defaults (bike_search_defaults). */
#define BIKE_SEARCH_CRUISE 6.0         /* [m/s] */
/* The cruise objective's margin when a config does not give one [m/s]:
 * the chosen interval must contain [cruise_speed - margin, cruise_speed +
 * margin] (clipped at 0), so that a winner is self-stable beyond the
 * cruise speed instead of neutral at it (README.md, "The cruise
 * margin"). */
#define BIKE_SEARCH_CRUISE_MARGIN 0.5  /* [m/s] */
#define BIKE_SEARCH_TOP_SPEED 10.0     /* [m/s] */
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
#define BIKE_SEARCH_MAX_SCREEN 1000000 /* points of a screen */
#define BIKE_SEARCH_SCREEN_BYTES 16    /* memory of a point of the screen
                                          while it runs [bytes] */
/* A constrained local stage asks every slack to be >= this [its unit], so
 * that the point it converges to is feasible, not 1e-15 outside. */
#define BIKE_SEARCH_SLACK_MARGIN 1e-12

/* Score (bike_search_score), from the rows of the objective and
 * constraint tables below.  A candidate's stable intervals each cost
 * value + W (gap + s), value and gap from the objective (cruise: lo and
 * the distance from the cruise speed; lowest: lo and 0), s the interval
 * constraints' shortfalls (min_width); the cheapest is its interval, and
 * W * (the design and chosen-interval constraints' violations) is added:
 * an exact L1 penalty, continuous where an interval reaches the cruise
 * speed or a constraint becomes active, so the optimizer is led back to
 * feasible designs.  Without any stable interval: BIKE_SEARCH_PENALTY +
 * the objective's no-interval gap (BIKE_SEARCH_NO_INTERVAL_GAP + the
 * largest real part at the cruise speed) + W * violation.  A broken gate
 * (not realizable): BIKE_SEARCH_PENALTY_UNREAL + distance from the base
 * design (in units of the ranges).  Always finite.  Candidates are ranked
 * feasible first (an infeasible one ranks as score +
 * BIKE_SEARCH_PENALTY). */
#define BIKE_SEARCH_PENALTY 1000.0
#define BIKE_SEARCH_PENALTY_UNREAL 10000.0
#define BIKE_SEARCH_VIOLATION_WEIGHT 100.0
#define BIKE_SEARCH_NO_INTERVAL_GAP 100.0

/* A total mass centre on a wheel contact (xT = 0 or xT = w) violates
 * 0 < xT < w by this much [m], so that "strictly inside" is rewarded. */
#define BIKE_SEARCH_XT_TOL 1e-13

typedef struct bike_search_config {
    bike_params base;
    /* The rider the base's B holds (rider_mass and rider_height need it;
     * has 0: none described).  The config reader fills it from the base
     * design's "rider". */
    bike_quant_rider rider;
    /* The sides [m] of the boxes of the loads added to B ([0]) and H
     * ([1]) (a config's "loads": "box", "front_box"); 0: the default
     * box of bike_quant.h. */
    double load_box[2][3];
    size_t nvars;
    bike_search_var var[BIKE_SEARCH_MAX_VARS];

    /* constraints (always: realizable, 0 < xT < w) */
    int has_offset;            /* fork offset rF sin(l) - c cos(l) bounded */
    double offset_lo, offset_hi; /* [m] */
    double sigma;    /* margin: stable means max Re <= -sigma [1/s]; 0 off */
    double min_width;          /* [m/s]; 0 off (with BIKE_OBJ_LOWEST: the
                                  width an interval needs) */
    double max_weave_freq;     /* [Hz] at the lowest stable speed; 0 off */
    int has_total_mass;        /* total mass mR + mB + mH + mF bounded */
    double total_mass_lo, total_mass_hi; /* [kg] */
    int has_handling_at;       /* handling_at: the peak HQM (bike_handling.h)
                                  at a speed bounded */
    double handling_at;        /* [m/s] */
    double max_hqm;            /* [1] the bound */

    /* objective (a row of bike_search_objectives) and scorer */
    bike_objective objective;
    double cruise_speed;       /* [m/s] */
    double cruise_margin;      /* [m/s] cruise: the cruise speed's distance
                                  inside the chosen interval */
    int has_cruise_margin;     /* the config gives it */
    double top_speed;          /* [m/s] widest: where a band's width stops
                                  counting */
    double handling_speed;     /* [m/s] objective handling: the speed whose
                                  peak HQM is minimised */
    double robust_lo, robust_hi; /* [m/s] objective robust: the band of
                                  speeds that must all be self-stable */
    double robust_sd_length;   /* [m] robust: standard deviation of every
                                  length */
    double robust_sd_angle;    /* [rad] of the steer axis tilt */
    double robust_sd_mass;     /* [1] relative, of every mass and inertia */

    /* A steer-torque control law (co-design): the stable set is the closed
     * loop's (the constraint row "control"), its gains may be variables
     * (bike_search_var.knot) */
    int has_law;
    bike_lin_law law;
    bike_scorer scorer;
    double sweep_vmax;         /* [m/s] range of the sweep and margin set */
    size_t sweep_points;       /* grid of the sweep scorer */
    double sweep_vtol;         /* bisection tolerance of the sweep [m/s] */

    /* optimizer */
    size_t screen;             /* points of the Halton screen (0: none;
                                  start 0 then begins at the base
                                  design, the others at random points) */
    char global_alg[32];       /* NLopt name, GN_* or G_MLSL*; "" for none
                                  (the whole budget to the local stage) */
    char local_alg[32];        /* NLopt name, LN_* or LD_*; "" for none */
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

/* The base design's value of each variable (bike_quant_read: kF = IFyy /
 * (mF rF^2), ...); a quantity the base does not define (kF of a skate's
 * wheel) is given the middle of its bounds. */
void bike_search_base_values(const bike_search_config *cfg, double x[]);

/* The sides [m] of the box of the load added to B (k = 0) or H (k = 1):
 * cfg->load_box[k], or the default box of bike_quant.h; returns whether
 * the config varies that load's mass (load_mass, front_load_mass). */
int bike_search_load_box(const bike_search_config *cfg, int k,
                         double box[3]);

/* The rider the candidate x's B holds: cfg->rider with rider_mass and
 * rider_height of x (bike_quant_rider_at). */
void bike_search_rider_at(const bike_search_config *cfg, const double x[],
                          bike_quant_rider *q, double *sm, double *sh);

/* The candidate with variable values x: bike_quant_apply of the base
 * design and the config's variables. */
void bike_search_apply(const bike_search_config *cfg, const double x[],
                       bike_params *p);

/* The control law of the candidate x: the config's law with its gains
 * that are variables set from x (the config's law itself without such
 * variables).  cfg must have a law. */
void bike_search_law(const bike_search_config *cfg, const double x[],
                     bike_lin_law *law);

/* Unit of variable j of cfg (a law gain's from its feedback). */
const char *bike_search_var_unit_in(const bike_search_config *cfg,
                                    size_t j);

/* The Jacobian of bike_search_apply at x (bike_quant_jacobian). */
void bike_search_jacobian(const bike_search_config *cfg, const double x[],
                          bike_quant_jac *jac);

/* The candidate x of a search: its design (bike_search_apply), its exact
 * set over [vmin, vmax] with the parameter derivatives of every end (s,
 * bike_sens_design), and dvdx[k][j] = dv_k/dx_j (bike_sens_end_vars
 * through bike_search_jacobian).  BIKE_EINVAL when the design has no
 * model. */
int bike_search_sens(const bike_search_config *cfg, const double x[],
                     double vmin, double vmax, bike_sens *s,
                     double dvdx[BIKE_SENS_MAX_ENDS][BIKE_SEARCH_MAX_VARS],
                     bike_err *err);

/* ---- objectives and constraints: rows of two tables --------------------- */

/* A number a row reads from the config's "objective" or "constraints"
 * object: its key, unit and allowed values, and where it lives in
 * bike_search_config.  io parses every row by these descriptors, and
 * bike_search_defaults and bike_search_check_config use them too, so a new
 * row needs no code outside its table entry. */
typedef enum bike_search_param_kind {
    BIKE_SPARAM_NUMBER, /* "key": x */
    BIKE_SPARAM_RANGE   /* "key": [lo, hi], lo <= hi */
} bike_search_param_kind;

typedef struct bike_search_param {
    const char *key;      /* e.g. "cruise_speed" */
    const char *unit;     /* e.g. "m/s" */
    const char *meaning;  /* one line for documents */
    bike_search_param_kind kind;
    double def[2];        /* default value(s) */
    double min, max;      /* allowed values, inclusive (+-HUGE_VAL: none) */
    size_t offset[2];     /* offsetof(bike_search_config, ...) of the
                             double(s) */
    size_t given;         /* offsetof of an int set to 1 when the key is
                             in the config, or BIKE_SPARAM_NOFLAG */
    double example[2];    /* a value that turns its row on (search --help
                             shows it; the tests run every row with it) */
} bike_search_param;

#define BIKE_SPARAM_NOFLAG ((size_t)-1)

/* The value(s) of p in cfg into v (v[1]: RANGE only). */
void bike_search_param_get(const bike_search_config *cfg,
                           const bike_search_param *p, double v[2]);
/* Sets p's value(s) in cfg from v and marks the key as given. */
void bike_search_param_set(bike_search_config *cfg,
                           const bike_search_param *p, const double v[2]);
/* BIKE_OK when v[0] (and v[1]) are finite, in [min, max] (and v[0] <=
 * v[1]); else BIKE_EINVAL with the rule ("must be >= 0", ...) in err. */
int bike_search_param_check(const bike_search_param *p, const double v[2],
                            bike_err *err);

/* What a row sees of a candidate while it is scored. */
typedef struct bike_search_cand {
    const bike_search_config *cfg;
    bike_eig_ws *ws;        /* the caller's eigenvalue workspace */
    const bike_params *p;   /* the candidate design */
    const bike_model *m;    /* its model (valid after the gates) */
    const bike_lin_law *law; /* its control law (cfg->has_law), or NULL */
    struct bike_search_eval *ev; /* filled so far: xT, fork_offset, once an
                               interval is chosen lowest, upper, value */
} bike_search_cand;

/* ---- gradients: what the rows give ------------------------------------ */

/* The derivatives a row's slacks read at a candidate: the Jacobian of
 * bike_search_apply (bike_quant.h) and the derivatives of the ends of the
 * candidate's chosen interval with respect to the variables (bike_sens.h:
 * implicit differentiation of the Routh-Hurwitz condition that vanishes
 * at each end; 0 for an end that is the range's, which does not move). */
typedef struct bike_search_dcand {
    size_t nvars;
    const bike_quant_jac *jac;        /* J[i][j] = dp_i / dx_j */
    double dlo[BIKE_SEARCH_MAX_VARS]; /* d iv.lo / dx_j [m/s per unit] */
    double dhi[BIKE_SEARCH_MAX_VARS]; /* d iv.hi / dx_j */
} bike_search_dcand;

/* A row's constraints as slacks s_k (s_k >= 0: met; the row's violation is
 * sum_k max(0, -s_k), up to a row's own tolerance) with their gradients
 * ds_k/dx_j: what the gradient of the score and the price of a bound
 * (bike_search_prices) are made of.  Returns the number of slacks (<=
 * BIKE_SEARCH_MAX_SLACKS).  A row without this function (NULL) has no
 * gradient: where it is violated the score has none either. */
#define BIKE_SEARCH_MAX_SLACKS 2
typedef size_t (*bike_search_slack_fn)(
    const struct bike_search_cand *c, const bike_interval *iv,
    const bike_search_dcand *d, double s[BIKE_SEARCH_MAX_SLACKS],
    double ds[BIKE_SEARCH_MAX_SLACKS][BIKE_SEARCH_MAX_VARS]);

/* The words of slack k of a row with the config's values, one clause
 * for documents ("the fork offset >= 0.01 m"), into buf (always
 * terminated). */
typedef void (*bike_search_slack_text_fn)(const bike_search_config *cfg,
                                          size_t k, char *buf, size_t cap);

/* An objective.  Every stable interval iv of a candidate gets a value
 * (what is minimised, in unit) and a gap (how far iv is from what the
 * objective requires, 0 when met; weighted by
 * BIKE_SEARCH_VIOLATION_WEIGHT); the interval of least value + W (gap +
 * interval constraints' shortfalls) is the candidate's.  A value may read
 * the design instead of iv (a mass, a trail), so objectives on the whole
 * design fit the same row.
 *
 * A row is all the program knows of its objective: the config parser
 * reads its parameters, summary.json and the page's config view write
 * them as "objective": {"type": name, key: value, ...} (where a config
 * has them), and report.md, report.html, --help and the page take its
 * words from the fields below; no writer names a row. */
typedef struct bike_search_objective_def {
    const char *name;     /* the config's "objective": {"type": name} */
    const char *unit;     /* of the value */
    const char *text;     /* what is minimised, one clause for reports */
    size_t nparams;
    const bike_search_param *params; /* the object's other keys */
    void (*interval)(const bike_search_cand *c, const bike_interval *iv,
                     double *value, double *gap);
    /* The gap of a candidate with no stable interval (guides the
     * optimizer towards one); > 0. */
    double (*no_interval)(const bike_search_cand *c);
    /* Text with the config's values into buf (always terminated); NULL:
     * text followed by the parameters' values. */
    void (*describe)(const bike_search_config *cfg, char *buf, size_t cap);
    /* The gradient of the value of iv, dvalue[j] = d value / dx_j (NULL:
     * none), and the gap as slacks (NULL: none; the gap is then taken to
     * have no gradient where it is > 0). */
    void (*value_grad)(const struct bike_search_cand *c,
                       const bike_interval *iv, const bike_search_dcand *d,
                       double dvalue[BIKE_SEARCH_MAX_VARS]);
    bike_search_slack_fn slacks;
    /* Words of the prices (bike_search_prices) and of the discussion:
     *  value_text: the value, a noun phrase ("the lowest stable speed");
     *  drop_text:  what a lower value means ("the best speed would
     *              drop": "How much the best speed would drop if ...");
     *  lower_text: lowering it ("lower the best speed"). */
    const char *value_text;
    const char *drop_text;
    const char *lower_text;
    /* The words of the gap's slacks (NULL: "NAME (condition k + 1)"). */
    bike_search_slack_text_fn slack_text;
    /* The speed the chosen interval must contain (NULL: none), its name
     * ("cruise speed") and adjective ("cruise": "the cruise
     * requirement"), and which slack says that the interval reaches it
     * (hi - speed >= 0). */
    double (*speed)(const bike_search_config *cfg);
    const char *speed_noun;
    const char *speed_adj;
    size_t speed_slack;
    /* How far beyond the speed the interval must reach (speed_slack is
     * then hi - speed - margin >= 0) [m/s]; NULL: 0. */
    double (*margin)(const bike_search_config *cfg);
    /* 1: the value reads the bicycle without a control law (a config with
     * "control" is refused). */
    int open_loop;
    /* The speed at which the row reads the rider's handling
     * (bike_handling.h) [m/s]; NULL: none.  The search report shows the
     * handling of the winner and the base there (bike_winner.h). */
    double (*handling_speed)(const bike_search_config *cfg);
} bike_search_objective_def;

/* The speed cfg's objective asks the chosen interval to contain [m/s],
 * NAN when it asks for none; and how far beyond it the interval must
 * reach (0 when the objective has no margin). */
double bike_search_objective_speed(const bike_search_config *cfg);
double bike_search_objective_margin(const bike_search_config *cfg);

/* The robust objective (README.md, "The robust objective").  The
 * standard deviations of the 26 parameters of p under cfg's tolerances
 * (table order): robust_sd_length for every length (wheelbase, trail,
 * wheel radii, mass centres: the rider's place included), robust_sd_angle
 * for the steer axis tilt, robust_sd_mass |value| for every mass and
 * inertia (the rider's, lumped into B, included), 0 for g. */
void bike_search_robust_sd(const bike_search_config *cfg, const bike_params *p,
                           double sd[BIKE_NPARAMS]);

/* The first-order probability that every speed of [v1, v2] (0 <= v1 <=
 * v2 < inf) is self-stable when the parameters are independent normal
 * about p with standard deviations sd (>= 0, table order).  Each end of
 * the exact stable set over [0, inf) is to first order a normal variable
 * (bike_sens.h: its derivatives g_i = dv/dp_i), of standard deviation
 * s^2 = sum_i (g_i sd_i)^2, and the lower and upper ends of an interval
 * have the covariance sum_i g_lo,i g_hi,i sd_i^2; the band is stable when
 * one interval [lo, hi] has lo < v1 and hi > v2, which for interval k has
 * the probability
 *     P_k = Phi2((v1 - lo) / s_lo, (hi - v2) / s_hi, -rho),
 * Phi2 the bivariate normal distribution (bike_stat_phi2) and rho the
 * correlation of the two ends; P = sum_k P_k (exact for normal ends that
 * keep their order).  An end of the range (0) or no upper end does not
 * move; an interval with an end without a derivative (bike_sens_status
 * tangent or coincident) counts 0.  At one speed (v1 = v2) this is
 * bike_uncert_prob_first_order's estimate less the probability that the
 * two ends cross.  BIKE_EINVAL for a bad band or sd, or a p without a
 * model; BIKE_ENOMEM. */
int bike_search_band_probability(const bike_params *p,
                                 const double sd[BIKE_NPARAMS], double v1,
                                 double v2, double *prob, bike_err *err);

/* When a constraint is evaluated, and what it reads. */
typedef enum bike_search_stage {
    BIKE_SSTAGE_GATE,     /* the design only; broken: the candidate is not
                             scored (BIKE_SEARCH_PENALTY_UNREAL + distance) */
    BIKE_SSTAGE_DESIGN,   /* the design only, before the stable set */
    BIKE_SSTAGE_SET,      /* defines the stable set the objective reads */
    BIKE_SSTAGE_INTERVAL, /* a shortfall of each stable interval */
    BIKE_SSTAGE_CHOSEN    /* the candidate's chosen interval */
} bike_search_stage;

/* A constraint: as the objective's row, all the program knows of it.
 * Its parameters are the config's "constraints" keys, written back there
 * in summary.json and the page's config view while the row is on. */
typedef struct bike_search_constraint_def {
    const char *name;     /* also its config key when it has parameters */
    const char *text;     /* the rule, one clause for reports */
    int always;           /* on in every search (no config key) */
    size_t nparams;
    const bike_search_param *params; /* keys of "constraints" */
    bike_search_stage stage;
    int (*active)(const bike_search_config *cfg); /* NULL: always */
    /* The violation (>= 0, 0 when met, in its unit); iv is the interval
     * for BIKE_SSTAGE_INTERVAL, else NULL.  May fill fields of c->ev. */
    double (*violation)(const bike_search_cand *c, const bike_interval *iv);
    /* BIKE_SSTAGE_SET: the stable set, interval by interval. */
    int (*stable_set)(const bike_search_cand *c, bike_interval_fn out,
                      void *ctx);
    /* As the objective's (NULL: text and the parameters' values). */
    void (*describe)(const bike_search_config *cfg, char *buf, size_t cap);
    /* The violation as slacks (above; NULL: no gradient). */
    bike_search_slack_fn slacks;
    /* The words of the slacks (NULL: "NAME (condition k + 1)"). */
    bike_search_slack_text_fn slack_text;
    /* What a candidate that violates the row (by violation > 0) fails, one
     * clause with its numbers ("x_T = 1.18 m >= w = 1 m (...)") into buf
     * (NULL: the described rule and "violated by" the violation).  c->ev
     * holds what the stages before the row filled. */
    void (*unmet)(const bike_search_cand *c, double violation, char *buf,
                  size_t cap);
    /* As the objective's (NULL: none). */
    double (*handling_speed)(const bike_search_config *cfg);
} bike_search_constraint_def;

/* The tables (n rows each); rows are looked up by name. */
const bike_search_objective_def *bike_search_objectives(size_t *n);
const bike_search_constraint_def *bike_search_constraints(size_t *n);
/* Row number of an objective name, or -1. */
int bike_search_objective_find(const char *name);
/* The row of cfg's objective (NULL for an invalid row number). */
const bike_search_objective_def *
bike_search_objective_of(const bike_search_config *cfg);
/* Whether constraint row r is on in cfg. */
int bike_search_constraint_on(const bike_search_constraint_def *r,
                              const bike_search_config *cfg);

/* What a config's search minimises and obeys, for reports and
 * summary.json: the objective first, then every constraint that is on
 * (the always-on ones included), in table order. */
typedef struct bike_search_goal {
    const char *role;     /* "objective" or "constraint" */
    const char *name;     /* the row's name */
    /* The row (one of the two is set): its words and functions. */
    const bike_search_objective_def *objective;
    const bike_search_constraint_def *constraint;
    int always;           /* always on (not from the config) */
    size_t nparams;       /* the row's parameters, with their values */
    const bike_search_param *params;
    double value[4][2];   /* value[i]: params[i] in the config */
    char text[256];       /* the row's text with the config's values,
                             e.g. "... the cruise speed (cruise_speed = 6
                             m/s)" */
} bike_search_goal;

#define BIKE_SEARCH_MAX_GOALS 16

/* Fills goal[0 .. min(count, cap) - 1]; returns the count.  The only way
 * a writer learns what a search asks for: report.md, summary.json and the
 * page iterate the goals (and --help the two tables). */
size_t bike_search_goals(const bike_search_config *cfg,
                         bike_search_goal *goal, size_t cap);

/* The words of slack k of row (a goal's name; objective: the objective's
 * row) in cfg, into buf: the row's slack_text, or "ROW (condition k +
 * 1)". */
void bike_search_slack_words(const bike_search_config *cfg, const char *row,
                             int objective, size_t k, char *buf, size_t cap);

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
    double value;         /* the objective's value of the chosen interval
                             (the lowest stable speed for cruise and
                             lowest), NAN without one */
    size_t nintervals;    /* stable intervals the objective read (all of
                             them: no limit) */
} bike_search_eval;

/* Scores the candidate x.  ws is the caller's workspace (one per thread).
 * Returns BIKE_OK; every outcome (also unrealizable) is a score. */
int bike_search_score(const bike_search_config *cfg, bike_eig_ws *ws,
                      const double x[], bike_search_eval *ev);

/* ---- the gradient of the score ------------------------------------------ */

/* Why a candidate's score has no gradient (BIKE_SEARCH_GRAD_OK: it has). */
typedef enum bike_search_grad_status {
    BIKE_SEARCH_GRAD_OK = 0,
    BIKE_SEARCH_GRAD_NO_INTERVAL, /* no stable interval: the guide (the
                                     largest real part at the cruise
                                     speed) is not differentiated */
    BIKE_SEARCH_GRAD_END,         /* an end of the chosen interval has no
                                     derivative (bike_sens_status: a
                                     tangency, two conditions at once) */
    BIKE_SEARCH_GRAD_ROW,         /* a violated row has no slacks, or the
                                     set comes from a row other than sigma */
    BIKE_SEARCH_GRAD_MAPPING,     /* bike_search_apply is not
                                     differentiable here (bike_quant_jac.ok) */
    BIKE_SEARCH_GRAD_FAILED,      /* the stable set failed */
    BIKE_SEARCH_GRAD_NSTATUS
} bike_search_grad_status;

/* "ok", "no_interval", "end", "row", "mapping", "failed". */
const char *bike_search_grad_status_name(int status);

/* Every slack of the rows that are on at a candidate, by row. */
#define BIKE_SEARCH_MAX_GRAD_SLACKS 16

typedef struct bike_search_slack {
    const char *row;   /* the row's name ("cruise" for the objective) */
    int objective;     /* 1: the objective's (its gap) */
    size_t k;          /* which slack of the row */
    double s;          /* >= 0: met */
    double ds[BIKE_SEARCH_MAX_VARS];
    double dsigma;     /* d s / d sigma (NAN without sigma) */
} bike_search_slack;

typedef struct bike_search_grad {
    int status;                          /* bike_search_grad_status */
    double score[BIKE_SEARCH_MAX_VARS];  /* d score / dx_j (OK only) */
    double value[BIKE_SEARCH_MAX_VARS];  /* d (objective value) / dx_j */
    double dlo[BIKE_SEARCH_MAX_VARS];    /* the chosen interval's ends */
    double dhi[BIKE_SEARCH_MAX_VARS];
    double dsigma[2];    /* d lo / d sigma, d hi / d sigma [m/s per 1/s]
                            of a margin set (NAN without sigma) */
    size_t nslack;
    bike_search_slack slack[BIKE_SEARCH_MAX_GRAD_SLACKS];
} bike_search_grad;

/* Scores x (as bike_search_score, the same *ev bit for bit) and
 * differentiates the score exactly: the chosen interval's ends by
 * bike_sens (the plain exact set, or the exact margin set when sigma is
 * on), chained through the Jacobian of bike_search_apply, and every row's
 * slacks.  The score is piecewise smooth: at a switch (an end equal to the
 * cruise speed, a violation just reaching 0, two intervals of equal cost)
 * the gradient of the branch taken by the strict inequalities of the
 * score is given (max(0, -s) has derivative 0 at s = 0).  An unrealizable
 * candidate gets the gradient of its distance penalty.  Where the score
 * has none, g->status says why (the search then falls back to finite
 * differences).  Returns BIKE_OK. */
int bike_search_score_grad(const bike_search_config *cfg, bike_eig_ws *ws,
                           const double x[], bike_search_eval *ev,
                           bike_search_grad *g);

/* Step of the finite differences that replace an undefined gradient, in
 * unit coordinates (the variable's range is 1). */
#define BIKE_SEARCH_FD_STEP 1e-7

/* ---- the price of each binding bound -------------------------------------- */

/* A slack is active when |s| <= BIKE_SEARCH_ACTIVE_TOL (in its unit). */
#define BIKE_SEARCH_ACTIVE_TOL 1e-6
#define BIKE_SEARCH_MAX_ACTIVE 8

typedef struct bike_search_price {
    size_t var;          /* the variable */
    int upper;           /* at its upper bound (else the lower) */
    double bound;        /* the bound [unit of the variable] */
    double price;        /* first-order drop of the best objective value
                            per unit the bound moves outward [m/s per
                            unit]: its KKT multiplier; < 0 when the bound
                            does not really bind */
    double per_percent;  /* the same for 1 % of the variable's range [m/s] */
} bike_search_price;

typedef struct bike_search_prices {
    int status;          /* bike_search_grad_status of the gradient */
    size_t n;            /* binding bounds */
    bike_search_price p[BIKE_SEARCH_MAX_VARS];
    size_t nactive;      /* active slacks of the rows (multipliers) */
    const char *active_row[BIKE_SEARCH_MAX_ACTIVE];
    size_t active_k[BIKE_SEARCH_MAX_ACTIVE];
    int active_objective[BIKE_SEARCH_MAX_ACTIVE];
    double multiplier[BIKE_SEARCH_MAX_ACTIVE]; /* drop of the optimum per
                            unit of that slack relaxed [m/s per unit] */
    double dsigma;       /* d (optimum) / d sigma [m/s per 1/s], NAN
                            without sigma */
    double residual;     /* max over the free variables of |stationarity
                            residual| (range units): 0 at an exact KKT
                            point */
    double gscale;       /* max |d value / du| over all variables (the
                            residual's scale) */
} bike_search_prices;

/* The prices of the bounds on which x sits (at_lower[j], at_upper[j], as
 * bike_search_result marks them) from the KKT conditions of the
 * objective value f (the lowest stable speed) at x:
 *     grad f = sum_a lambda_a grad s_a + sum_j mu_j sigma_j e_j
 * over the active slacks s_a >= 0 (the objective's own requirement, e.g.
 * an interval that reaches the cruise speed, and the constraints') and
 * the binding bounds j (sigma_j = +1 at a lower bound, -1 at an upper).
 * lambda is the least-squares solution on the free variables; mu_j =
 * sigma_j (df/dx_j - sum_a lambda_a ds_a/dx_j) is the price: relaxing
 * bound j by delta lowers the optimum by mu_j delta to first order
 * (e.g. Nocedal & Wright 2006, Numerical Optimization, 2nd ed., Sec.
 * 12.8).  pr->status is not BIKE_SEARCH_GRAD_OK (and pr->n = 0) when the
 * gradient does not exist at x. */
int bike_search_bound_prices(const bike_search_config *cfg, bike_eig_ws *ws,
                             const double x[], const int at_lower[],
                             const int at_upper[], bike_search_prices *pr);

/* The same from a gradient already computed (g, bike_search_score_grad's
 * at a realizable x with a stable interval): what bike_search_bound_prices
 * does after it.  lambda is the minimum-norm least-squares solution by
 * the singular value decomposition (src/core/search_price.c states the
 * rank tolerance); pr->status = g->status, and nothing else is set unless
 * it is BIKE_SEARCH_GRAD_OK. */
void bike_search_prices_from_grad(const bike_search_config *cfg,
                                  const bike_search_grad *g,
                                  const int at_lower[], const int at_upper[],
                                  bike_search_prices *pr);

/* ---- running ------------------------------------------------------------ */

/* Progress callback: called from worker threads, serialized by the search
 * (never concurrently), about every BIKE_SEARCH_PROGRESS_EVERY evaluations
 * of a start.  best is the lowest score so far. */
typedef void (*bike_search_progress_fn)(void *ctx, size_t evals,
                                        size_t budget, double best);
#define BIKE_SEARCH_PROGRESS_EVERY 512

/* Scores kept per start at first; the history then doubles as it fills
 * (up to max_evals and NLopt's overrun). */
#define BIKE_SEARCH_HISTORY_CHUNK 4096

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
    double best;          /* score of its best candidate (candidates
                             rank feasible first) */
    int best_feasible;    /* that candidate is feasible */
    size_t grad_evals;    /* evaluations with a gradient (LD_* local) */
    size_t grad_fallbacks; /* of which by finite differences (their
                              probes are among evals) */
    double *history;      /* [evals] score of evaluation i (0-based) */
    size_t screen_point;  /* Halton index of its initial point (1-based;
                             0: not from the screen) */
    int constrained;      /* its local stage ran on the constrained form */
} bike_search_start;

typedef struct bike_search_result {
    size_t ntop;                     /* top[0] is the winner */
    bike_search_candidate top[BIKE_SEARCH_MAX_TOP];
    int at_lower[BIKE_SEARCH_MAX_VARS]; /* winner's variable at a bound */
    int at_upper[BIKE_SEARCH_MAX_VARS];
    size_t evaluations;              /* all starts and the screen */
    size_t screen;                   /* evaluations of the screen */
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
