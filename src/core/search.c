/* search.c: design search with NLopt (see bike_search.h).
 *
 * The optimizer works in unit coordinates u in [0, 1]^n, x = lo + u (hi -
 * lo), so that tolerances and the distinctness of candidates mean the same
 * for every variable.  Each start: nlopt_srand(seed of the start) on its
 * thread, a global stage (any derivative-free GN_* algorithm, or G_MLSL*
 * with the local algorithm inside; or none), then a local stage from the
 * best point seen.  The objective wrapper records every score (the
 * history), the best point and the start's top distinct candidates; the
 * starts are merged in start order after all threads have joined.
 *
 * The screen (cfg->screen > 0) runs before the starts: Halton points 1 ..
 * N of the unit box (bike_num_halton, rotated by the seed), scored on
 * the threads in chunks,
 * each score stored by its index; the starts then begin at the best
 * points, in the order (rank, index), each farther than cfg->distinct
 * from those taken before.  Nothing of it depends on the threads.
 *
 * The constrained local stage (an LD_* algorithm that NLopt lets take
 * inequality constraints) minimises the objective's value f(x) subject
 * to s_k(x) >= BIKE_SEARCH_SLACK_MARGIN for every slack of the rows that
 * are on, with their exact gradients from one bike_search_score_grad per
 * point (kept for the constraints NLopt asks for at the same point): the
 * problem whose exact L1 penalty the score is, so that the same optimum
 * is found without the penalty's kinks.  Where the gradient does not
 * exist the score and its finite differences stand in and the slacks
 * read as met.  Every evaluation is recorded with its score, so the
 * winner is chosen as for any other stage.
 */
#define _POSIX_C_SOURCE 200809L
#include "bike_search.h"

#include "bike_handling.h"
#include "bike_model.h"
#include "bike_numeric.h"
#include "bike_quant.h"
#include "bike_sens.h"
#include "bike_stat.h"

#include <float.h>
#include <math.h>
#include <nlopt.h>
#include <pthread.h>
#include <stdarg.h>
#include <stddef.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

/* ---- variables ---------------------------------------------------------- */

int bike_search_var_resolve(const char *name, bike_search_var *v,
                            bike_err *err)
{
    bike_quant_var q;
    int st;

    if (strlen(name) >= sizeof(v->name)) {
        return bike_err_set(err, BIKE_ENOTFOUND, "unknown variable");
    }
    memset(v->name, 0, sizeof(v->name));
    strcpy(v->name, name);
    st = bike_quant_var_resolve(name, &q, err);
    v->param = q.param;
    v->quant = q.quant;
    v->knot = 0;
    return st;
}

int bike_search_var_gain(const char *name, bike_search_var *v,
                         bike_err *err)
{
    char *end;
    long n;

    if ((strncmp(name, "gain_", 5) != 0) || (strlen(name) >= sizeof(v->name))) {
        return bike_err_set(err, BIKE_ENOTFOUND, "not a control law gain");
    }
    n = strtol(name + 5, &end, 10);
    if ((*end != '\0') || (end == name + 5) || (name[5] == '+') ||
        (name[5] == '-') || (n < 1) || (n > BIKE_LIN_MAX_KNOTS)) {
        return bike_err_set(err, BIKE_ENOTFOUND,
                            "a control law gain is gain_N, N a knot of the "
                            "schedule from 1 to %d",
                            BIKE_LIN_MAX_KNOTS);
    }
    memset(v->name, 0, sizeof(v->name));
    strcpy(v->name, name);
    v->param = -1;
    v->quant = -1;
    v->knot = (int)n;
    return BIKE_OK;
}

static bike_quant_var qvar(const bike_search_var *v)
{
    bike_quant_var q;

    q.param = v->param;
    q.quant = v->quant;
    return q;
}

const char *bike_search_var_unit(const bike_search_var *v)
{
    bike_quant_var q = qvar(v);

    return (v->knot > 0) ? "N m s/rad" : bike_quant_var_unit(&q);
}

const char *bike_search_var_unit_in(const bike_search_config *cfg,
                                    size_t j)
{
    const bike_search_var *v = &cfg->var[j];

    if ((v->knot > 0) && cfg->has_law) {
        return bike_rlocus_gain_unit(cfg->law.feedback);
    }
    return bike_search_var_unit(v);
}

/* The config's design variables (its law gains left out) as a map of
 * bike_quant.h; idx[k] (may be NULL) the index among the config's
 * variables of the map's k-th. */
static void map_of_idx(const bike_search_config *cfg, bike_quant_map *m,
                       size_t *idx)
{
    size_t j;

    memset(m, 0, sizeof(*m));
    m->rider = cfg->rider;
    memcpy(m->load_box, cfg->load_box, sizeof(m->load_box));
    for (j = 0; j < cfg->nvars; j++) {
        if (cfg->var[j].knot > 0) {
            continue;
        }
        if (idx != NULL) {
            idx[m->n] = j;
        }
        m->v[m->n++] = qvar(&cfg->var[j]);
    }
}

static void map_of(const bike_search_config *cfg, bike_quant_map *m)
{
    map_of_idx(cfg, m, NULL);
}

/* The values of the map's variables among x. */
static void design_part(const bike_search_config *cfg, const double x[],
                        double xq[], size_t idx[])
{
    bike_quant_map m;
    size_t k;

    map_of_idx(cfg, &m, idx);
    for (k = 0; k < m.n; k++) {
        xq[k] = x[idx[k]];
    }
}

void bike_search_law(const bike_search_config *cfg, const double x[],
                     bike_lin_law *law)
{
    size_t j;

    *law = cfg->law;
    for (j = 0; j < cfg->nvars; j++) {
        int n = cfg->var[j].knot;
        if ((n > 0) && ((size_t)n <= law->gain.n)) {
            law->gain.k[n - 1] = x[j];
        }
    }
}

static void defaults_of(bike_search_config *cfg, const bike_search_param *p)
{
    char *base = (char *)cfg;

    memcpy(base + p->offset[0], &p->def[0], sizeof(double));
    if (p->kind == BIKE_SPARAM_RANGE) {
        memcpy(base + p->offset[1], &p->def[1], sizeof(double));
    }
}

void bike_search_defaults(bike_search_config *cfg)
{
    const bike_search_objective_def *objs;
    const bike_search_constraint_def *rows;
    size_t nobj, nrows, i, k;

    memset(cfg, 0, sizeof(*cfg));
    bike_params_benchmark(&cfg->base);
    cfg->objective = BIKE_OBJ_CRUISE;
    /* Each row's parameters at their defaults (not marked as given). */
    objs = bike_search_objectives(&nobj);
    for (i = 0; i < nobj; i++) {
        for (k = 0; k < objs[i].nparams; k++) {
            defaults_of(cfg, &objs[i].params[k]);
        }
    }
    rows = bike_search_constraints(&nrows);
    for (i = 0; i < nrows; i++) {
        for (k = 0; k < rows[i].nparams; k++) {
            defaults_of(cfg, &rows[i].params[k]);
        }
    }
    cfg->scorer = BIKE_SCORER_EXACT;
    cfg->sweep_vmax = BIKE_SEARCH_SWEEP_VMAX;
    cfg->sweep_points = BIKE_SWEEP_POINTS;
    cfg->sweep_vtol = BIKE_SWEEP_VTOL;
    cfg->screen = 0;
    strcpy(cfg->global_alg, "GN_CRS2_LM");
    strcpy(cfg->local_alg, "LN_BOBYQA");
    cfg->starts = BIKE_SEARCH_STARTS;
    cfg->max_evals = BIKE_SEARCH_MAX_EVALS;
    cfg->local_fraction = BIKE_SEARCH_LOCAL_FRACTION;
    cfg->xtol_rel = BIKE_SEARCH_XTOL_REL;
    cfg->ftol_abs = BIKE_SEARCH_FTOL_ABS;
    cfg->seed = 1;
    cfg->top = BIKE_SEARCH_TOP;
    cfg->distinct = BIKE_SEARCH_DISTINCT;
}

static const struct {
    const char *name;
    bike_scorer s;
} SCORERS[] = {{"exact", BIKE_SCORER_EXACT}, {"sweep", BIKE_SCORER_SWEEP}};

const char *bike_search_scorer_name(bike_scorer s)
{
    size_t i;

    for (i = 0; i < sizeof(SCORERS) / sizeof(SCORERS[0]); i++) {
        if (SCORERS[i].s == s) {
            return SCORERS[i].name;
        }
    }
    return "unknown";
}

int bike_search_scorer_from_string(const char *name, bike_scorer *s)
{
    size_t i;

    for (i = 0; i < sizeof(SCORERS) / sizeof(SCORERS[0]); i++) {
        if (strcmp(name, SCORERS[i].name) == 0) {
            *s = SCORERS[i].s;
            return BIKE_OK;
        }
    }
    return BIKE_ENOTFOUND;
}

static int has_quant(const bike_search_config *cfg, int q)
{
    size_t i;

    for (i = 0; i < cfg->nvars; i++) {
        if (cfg->var[i].quant == q) {
            return 1;
        }
    }
    return 0;
}

void bike_search_base_values(const bike_search_config *cfg, double x[])
{
    bike_quant_map m;
    double xq[BIKE_SEARCH_MAX_VARS];
    size_t idx[BIKE_SEARCH_MAX_VARS], i;

    map_of_idx(cfg, &m, idx);
    bike_quant_read(&cfg->base, &m, xq);
    for (i = 0; i < cfg->nvars; i++) {
        int n = cfg->var[i].knot;
        x[i] = ((n > 0) && cfg->has_law && ((size_t)n <= cfg->law.gain.n))
                   ? cfg->law.gain.k[n - 1]
                   : nan("");
    }
    for (i = 0; i < m.n; i++) {
        x[idx[i]] = xq[i];
    }
    for (i = 0; i < cfg->nvars; i++) {
        if (!isfinite(x[i])) {
            x[i] = 0.5 * (cfg->var[i].lo + cfg->var[i].hi);
        }
    }
}

int bike_search_load_box(const bike_search_config *cfg, int k,
                         double box[3])
{
    const double *b = cfg->load_box[(k != 0) ? 1 : 0];

    if ((b[0] > 0.0) && (b[1] > 0.0) && (b[2] > 0.0)) {
        box[0] = b[0];
        box[1] = b[1];
        box[2] = b[2];
    } else {
        box[0] = BIKE_QUANT_LOAD_LX;
        box[1] = BIKE_QUANT_LOAD_LY;
        box[2] = BIKE_QUANT_LOAD_LZ;
    }
    return has_quant(cfg, (k != 0) ? BIKE_QUANT_FLOAD_MASS
                                   : BIKE_QUANT_LOAD_MASS);
}

void bike_search_rider_at(const bike_search_config *cfg, const double x[],
                          bike_quant_rider *q, double *sm, double *sh)
{
    bike_quant_map m;
    double xq[BIKE_SEARCH_MAX_VARS];
    size_t idx[BIKE_SEARCH_MAX_VARS];

    map_of(cfg, &m);
    design_part(cfg, x, xq, idx);
    bike_quant_rider_at(&m, xq, q, sm, sh);
}

void bike_search_apply(const bike_search_config *cfg, const double x[],
                       bike_params *p)
{
    bike_quant_map m;
    double xq[BIKE_SEARCH_MAX_VARS];
    size_t idx[BIKE_SEARCH_MAX_VARS];

    map_of(cfg, &m);
    design_part(cfg, x, xq, idx);
    bike_quant_apply(&cfg->base, &m, xq, p);
}

void bike_search_jacobian(const bike_search_config *cfg, const double x[],
                          bike_quant_jac *jac)
{
    bike_quant_map m;
    bike_quant_jac jq;
    double xq[BIKE_SEARCH_MAX_VARS];
    size_t idx[BIKE_SEARCH_MAX_VARS], i, k;

    map_of(cfg, &m);
    design_part(cfg, x, xq, idx);
    bike_quant_jacobian(&cfg->base, &m, xq, &jq);
    /* A law gain moves no parameter: its column is zero. */
    *jac = jq;
    jac->nvars = cfg->nvars;
    for (i = 0; i < BIKE_NPARAMS; i++) {
        for (k = 0; k < cfg->nvars; k++) {
            jac->J[i][k] = 0.0;
        }
        for (k = 0; k < m.n; k++) {
            jac->J[i][idx[k]] = jq.J[i][k];
        }
    }
    for (k = 0; k < cfg->nvars; k++) {
        jac->ok[k] = 1;
    }
    for (k = 0; k < m.n; k++) {
        jac->ok[idx[k]] = jq.ok[k];
    }
}

int bike_search_sens(const bike_search_config *cfg, const double x[],
                     double vmin, double vmax, bike_sens *s,
                     double dvdx[BIKE_SENS_MAX_ENDS][BIKE_SEARCH_MAX_VARS],
                     bike_err *err)
{
    bike_quant_jac jac;
    bike_params p;
    size_t k;
    int st;

    bike_search_apply(cfg, x, &p);
    st = bike_sens_design(&p, vmin, vmax, s, err);
    if (st != BIKE_OK) {
        return st;
    }
    bike_search_jacobian(cfg, x, &jac);
    for (k = 0; k < s->n; k++) {
        bike_sens_end_vars(&s->end[k], &jac, dvdx[k]);
    }
    return BIKE_OK;
}

/* ---- configuration checks ---------------------------------------------- */

int bike_search_check_algorithm(const char *name, int global, bike_err *err)
{
    nlopt_algorithm a = nlopt_algorithm_from_string(name);

    if ((int)a < 0) {
        return bike_err_set(err, BIKE_ENOTFOUND,
                            "unknown NLopt algorithm \"%s\"", name);
    }
    if (global) {
        if ((strncmp(name, "GN_", 3) != 0) &&
            (strncmp(name, "G_MLSL", 6) != 0)) {
            return bike_err_set(err, BIKE_EINVAL,
                                "\"%s\": the global stage needs a "
                                "derivative-free global algorithm (GN_* or "
                                "G_MLSL*)",
                                name);
        }
    } else if ((strncmp(name, "LN_", 3) != 0) &&
               (strncmp(name, "LD_", 3) != 0)) {
        return bike_err_set(err, BIKE_EINVAL,
                            "\"%s\": the local stage needs a local "
                            "algorithm (LN_*, or LD_* with the exact "
                            "gradient)",
                            name);
    }
    return BIKE_OK;
}

/* Every parameter of the objective's row and of every constraint row
 * (on or off) within its descriptor's rules ("objective.cruise_speed: must
 * be >= 1e-09"). */
static int check_goals(const bike_search_config *cfg, bike_err *err)
{
    const bike_search_objective_def *o = bike_search_objective_of(cfg);
    const bike_search_constraint_def *rows;
    size_t nrows, i, k;
    bike_err e2;
    double v[2];

    if (o == NULL) {
        return bike_err_key(err, BIKE_EINVAL, "objective.type",
                            "unknown objective (row %d)", (int)cfg->objective);
    }
    if (o->open_loop && cfg->has_law) {
        return bike_err_key(err, BIKE_EINVAL, "objective.type",
                            "%s reads the bicycle without a control law: "
                            "not with \"control\"",
                            o->name);
    }
    for (k = 0; k < o->nparams; k++) {
        bike_search_param_get(cfg, &o->params[k], v);
        if (bike_search_param_check(&o->params[k], v, &e2) != BIKE_OK) {
            return bike_err_key_in(err, BIKE_EINVAL, "objective",
                                   o->params[k].key, "%s", e2.msg);
        }
    }
    rows = bike_search_constraints(&nrows);
    for (i = 0; i < nrows; i++) {
        for (k = 0; k < rows[i].nparams; k++) {
            bike_search_param_get(cfg, &rows[i].params[k], v);
            if (bike_search_param_check(&rows[i].params[k], v, &e2) !=
                BIKE_OK) {
                return bike_err_key_in(err, BIKE_EINVAL, "constraints",
                                       rows[i].params[k].key, "%s", e2.msg);
            }
        }
    }
    return BIKE_OK;
}

/* rider_mass and rider_height: the base's B holds the rider described
 * (and its height and bottom bracket are known for rider_height); the
 * rear frame's own parameters are not variables beside them (B would be
 * both the bicycle's and the rider's). */
static int check_rider_vars(const bike_search_config *cfg, bike_err *err)
{
    static const char *const RB[] = {"mB",   "xB",   "zB",  "IBxx",
                                     "IByy", "IBzz", "IBxz"};
    size_t i, k;

    for (i = 0; i < cfg->nvars; i++) {
        const bike_search_var *v = &cfg->var[i];
        if ((v->quant != BIKE_QUANT_RIDER_MASS) &&
            (v->quant != BIKE_QUANT_RIDER_HEIGHT)) {
            continue;
        }
        if (!cfg->rider.has) {
            return bike_err_key_in(
                err, BIKE_EINVAL, "variables", v->name,
                "needs a base design whose \"rider\" has \"included\": "
                "true and its body (bikedesign import BIKE --rider MEAS "
                "--rider-config CFG writes one): this base's rear frame "
                "holds no rider described apart");
        }
        if ((v->quant == BIKE_QUANT_RIDER_HEIGHT) && !cfg->rider.has_height) {
            return bike_err_key_in(
                err, BIKE_EINVAL, "variables", v->name,
                "needs the rider's \"height\" and the bicycle's \"fit\" "
                "(its bottom bracket) in the base design");
        }
        if (!(cfg->base.mB > cfg->rider.b.m)) {
            return bike_err_key_in(
                err, BIKE_EINVAL, "variables", v->name,
                "the base's rear frame (mB = %.6g kg) is not heavier than "
                "the rider it holds (%.6g kg)",
                cfg->base.mB, cfg->rider.b.m);
        }
        for (k = 0; k < cfg->nvars; k++) {
            size_t r;
            for (r = 0; r < sizeof(RB) / sizeof(RB[0]); r++) {
                if (strcmp(cfg->var[k].name, RB[r]) == 0) {
                    return bike_err_key_in(
                        err, BIKE_EINVAL, "variables", v->name,
                        "and \"%s\" both move the rear frame, which holds "
                        "the rider: vary the rider or the frame",
                        RB[r]);
                }
            }
        }
    }
    return BIKE_OK;
}

int bike_search_check_config(const bike_search_config *cfg, bike_err *err)
{
    double x[BIKE_SEARCH_MAX_VARS];
    bike_params p;
    bike_err e2;
    size_t i, j;
    int st;

    st = bike_params_check(&cfg->base, &e2);
    if (st != BIKE_OK) {
        return bike_err_key(err, BIKE_EINVAL, "base", "%s", e2.msg);
    }
    if ((cfg->nvars == 0) || (cfg->nvars > BIKE_SEARCH_MAX_VARS)) {
        return bike_err_key(err, BIKE_EINVAL, "variables",
                            "needs 1 to %d variables", BIKE_SEARCH_MAX_VARS);
    }
    bike_search_base_values(cfg, x);
    for (i = 0; i < cfg->nvars; i++) {
        const bike_search_var *v = &cfg->var[i];
        if (!isfinite(v->lo) || !isfinite(v->hi)) {
            return bike_err_key_in(err, BIKE_EINVAL, "variables", v->name,
                                   "bounds must be finite");
        }
        if (v->lo > v->hi) {
            return bike_err_key_in(err, BIKE_EINVAL, "variables", v->name,
                                   "lower bound %.17g > upper bound %.17g",
                                   v->lo, v->hi);
        }
        for (j = 0; j < i; j++) {
            if (strcmp(cfg->var[j].name, v->name) == 0) {
                return bike_err_key_in(err, BIKE_EINVAL, "variables", v->name,
                                       "duplicate variable");
            }
        }
    }
    if (cfg->has_law) {
        if (bike_lin_law_check(&cfg->law, &e2) != BIKE_OK) {
            return bike_err_key(err, BIKE_EINVAL, "control", "%s", e2.msg);
        }
        if (cfg->law.lag > 0.0) {
            return bike_err_key(err, BIKE_EINVAL, "control.lag",
                                "a motor lag is not simulated by the "
                                "verification: leave it out (eig "
                                "--control-file gives the eigenvalues with "
                                "one)");
        }
        if (cfg->sigma > 0.0) {
            return bike_err_key(err, BIKE_EINVAL, "constraints.sigma",
                                "a margin and a control law: one stable set "
                                "at a time (the margin is of the bicycle "
                                "alone)");
        }
    }
    for (i = 0; i < cfg->nvars; i++) {
        int n = cfg->var[i].knot;
        if ((n > 0) && !cfg->has_law) {
            return bike_err_key_in(err, BIKE_EINVAL, "variables",
                                   cfg->var[i].name,
                                   "a control law gain needs a \"control\" "
                                   "law in the config");
        }
        if ((n > 0) && ((size_t)n > cfg->law.gain.n)) {
            return bike_err_key_in(err, BIKE_EINVAL, "variables",
                                   cfg->var[i].name,
                                   "the control law has %zu knots (gain_1 "
                                   "to gain_%zu)",
                                   cfg->law.gain.n, cfg->law.gain.n);
        }
    }
    st = check_rider_vars(cfg, err);
    if (st != BIKE_OK) {
        return st;
    }
    if ((cfg->load_box[0][0] > 0.0) && !has_quant(cfg, BIKE_QUANT_LOAD_MASS)) {
        return bike_err_key(err, BIKE_EINVAL, "loads.box",
                            "a box for the rear load, but load_mass is not "
                            "a variable (the box would change nothing)");
    }
    if ((cfg->load_box[1][0] > 0.0) &&
        !has_quant(cfg, BIKE_QUANT_FLOAD_MASS)) {
        return bike_err_key(err, BIKE_EINVAL, "loads.front_box",
                            "a box for the front load, but front_load_mass "
                            "is not a variable (the box would change "
                            "nothing)");
    }
    if (has_quant(cfg, BIKE_QUANT_KF) &&
        !(cfg->base.mF * cfg->base.rF > 0.0)) {
        return bike_err_key(err, BIKE_EINVAL, "variables.kF",
                            "needs mF > 0 and rF > 0 in the base");
    }
    if (has_quant(cfg, BIKE_QUANT_KR) &&
        !(cfg->base.mR * cfg->base.rR > 0.0)) {
        return bike_err_key(err, BIKE_EINVAL, "variables.kR",
                            "needs mR > 0 and rR > 0 in the base");
    }
    for (i = 0; i < cfg->nvars; i++) {
        const double b[2] = {cfg->var[i].lo, cfg->var[i].hi};
        const bike_quant_var qv = {cfg->var[i].param, cfg->var[i].quant};
        for (j = 0; j < 2; j++) {
            double xs = x[i];
            if (bike_quant_var_check(&qv, b[j], &e2) != BIKE_OK) {
                return bike_err_key_in(err, BIKE_EINVAL, "variables",
                                       cfg->var[i].name, "the %s bound: %s",
                                       (j == 0) ? "lower" : "upper",
                                       e2.msg);
            }
            x[i] = b[j];
            bike_search_apply(cfg, x, &p);
            x[i] = xs;
            if (bike_params_check(&p, &e2) != BIKE_OK) {
                return bike_err_key_in(
                    err, BIKE_EINVAL, "variables", cfg->var[i].name,
                    "the %s bound %.17g makes the base "
                    "design unrealizable (%s)",
                    (j == 0) ? "lower" : "upper", b[j], e2.msg);
            }
            {
                /* What every analysis of a point builds first. */
                bike_model m;
                if (bike_model_from_params(&p, &m, &e2) != BIKE_OK) {
                    return bike_err_key_in(
                        err, BIKE_EINVAL, "variables", cfg->var[i].name,
                        "the %s bound %.17g makes the base design one the "
                        "model cannot be built from (%s)",
                        (j == 0) ? "lower" : "upper", b[j], e2.msg);
                }
            }
        }
    }
    st = check_goals(cfg, err);
    if (st != BIKE_OK) {
        return st;
    }
    if (!(cfg->sweep_vmax > 0.0) || !(cfg->sweep_vmax <= BIKE_SEARCH_MAX_VMAX) ||
        (cfg->sweep_points < 2) ||
        (cfg->sweep_points > BIKE_SEARCH_MAX_POINTS) ||
        !(cfg->sweep_vtol >= 4.0 * DBL_EPSILON * cfg->sweep_vmax)) {
        return bike_err_key(err, BIKE_EINVAL, "scorer",
                            "vmax must be in (0, %g] m/s, points in "
                            "[2, %d], vtol >= 4 eps vmax",
                            BIKE_SEARCH_MAX_VMAX, BIKE_SEARCH_MAX_POINTS);
    }
    if ((cfg->scorer == BIKE_SCORER_SWEEP) &&
        !(cfg->cruise_speed + bike_search_objective_margin(cfg) <
          cfg->sweep_vmax)) {
        return bike_err_key(err, BIKE_EINVAL, "scorer.vmax",
                            "must exceed the cruise speed (and its margin)");
    }
    if (cfg->global_alg[0] != '\0') {
        st = bike_search_check_algorithm(cfg->global_alg, 1, &e2);
        if (st != BIKE_OK) {
            return bike_err_key(err, st, "optimizer.global", "%s", e2.msg);
        }
    } else if (cfg->local_alg[0] == '\0') {
        return bike_err_key(err, BIKE_EINVAL, "optimizer.global",
                            "without a global stage the local stage is "
                            "needed");
    }
    if (cfg->screen > BIKE_SEARCH_MAX_SCREEN) {
        return bike_err_key(err, BIKE_EINVAL, "optimizer.screen",
                            "must be 0 to %d", BIKE_SEARCH_MAX_SCREEN);
    }
    if (cfg->local_alg[0] != '\0') {
        st = bike_search_check_algorithm(cfg->local_alg, 0, &e2);
        if (st != BIKE_OK) {
            return bike_err_key(err, st, "optimizer.local", "%s", e2.msg);
        }
    }
    if ((cfg->starts < 1) || (cfg->starts > BIKE_SEARCH_MAX_STARTS)) {
        return bike_err_key(err, BIKE_EINVAL, "optimizer.starts",
                            "must be 1 to %d", BIKE_SEARCH_MAX_STARTS);
    }
    if ((cfg->max_evals < 10) || (cfg->max_evals > BIKE_SEARCH_MAX_BUDGET)) {
        return bike_err_key(err, BIKE_EINVAL, "optimizer.max_evals",
                            "must be 10 to %d", BIKE_SEARCH_MAX_BUDGET);
    }
    if (!(cfg->local_fraction >= 0.0) || !(cfg->local_fraction < 1.0)) {
        return bike_err_key(err, BIKE_EINVAL, "optimizer.local_fraction",
                            "must be in [0, 1)");
    }
    if (!(cfg->xtol_rel >= 0.0) || !(cfg->ftol_abs >= 0.0)) {
        return bike_err_key(err, BIKE_EINVAL, "optimizer",
                            "tolerances must be >= 0");
    }
    if ((cfg->top < 1) || (cfg->top > BIKE_SEARCH_MAX_TOP)) {
        return bike_err_key(err, BIKE_EINVAL, "optimizer.top",
                            "must be 1 to %d", BIKE_SEARCH_MAX_TOP);
    }
    if (!(cfg->distinct >= 0.0)) {
        return bike_err_key(err, BIKE_EINVAL, "optimizer.distinct",
                            "must be >= 0");
    }
    return BIKE_OK;
}

/* ---- objectives and constraints ------------------------------------------ */

void bike_search_param_get(const bike_search_config *cfg,
                           const bike_search_param *p, double v[2])
{
    const char *base = (const char *)cfg;

    memcpy(&v[0], base + p->offset[0], sizeof(double));
    v[1] = v[0];
    if (p->kind == BIKE_SPARAM_RANGE) {
        memcpy(&v[1], base + p->offset[1], sizeof(double));
    }
}

void bike_search_param_set(bike_search_config *cfg,
                           const bike_search_param *p, const double v[2])
{
    char *base = (char *)cfg;
    const int one = 1;

    memcpy(base + p->offset[0], &v[0], sizeof(double));
    if (p->kind == BIKE_SPARAM_RANGE) {
        memcpy(base + p->offset[1], &v[1], sizeof(double));
    }
    if (p->given != BIKE_SPARAM_NOFLAG) {
        memcpy(base + p->given, &one, sizeof(int));
    }
}

int bike_search_param_check(const bike_search_param *p, const double v[2],
                            bike_err *err)
{
    size_t k, nv = (p->kind == BIKE_SPARAM_RANGE) ? 2 : 1;

    for (k = 0; k < nv; k++) {
        if (!isfinite(v[k])) {
            return bike_err_set(err, BIKE_EINVAL, "must be %s",
                                (nv == 2) ? "[lower, upper] (two finite "
                                            "numbers)"
                                          : "a finite number");
        }
        if (!(v[k] >= p->min)) {
            return bike_err_set(err, BIKE_EINVAL, "must be >= %g", p->min);
        }
        if (!(v[k] <= p->max)) {
            return bike_err_set(err, BIKE_EINVAL, "must be <= %g", p->max);
        }
    }
    if ((nv == 2) && (v[0] > v[1])) {
        return bike_err_set(err, BIKE_EINVAL, "lower bound > upper bound");
    }
    return BIKE_OK;
}

#define CFG(field) offsetof(bike_search_config, field)

static const bike_search_param CRUISE_SPEED[] = {
    {"cruise_speed", "m/s",
     "the speed the design must be self-stable at; an unstable candidate's "
     "largest real part there guides the optimizer",
     BIKE_SPARAM_NUMBER, {BIKE_SEARCH_CRUISE, 0.0}, 1e-9, HUGE_VAL,
     {CFG(cruise_speed), 0}, BIKE_SPARAM_NOFLAG, {BIKE_SEARCH_CRUISE, 0.0}},
    {"margin", "m/s",
     "how far inside the stable interval the cruise speed must be: the "
     "interval contains [cruise_speed - margin, cruise_speed + margin] "
     "(clipped at 0); 0 lets a winner be neutral at the cruise speed",
     BIKE_SPARAM_NUMBER, {BIKE_SEARCH_CRUISE_MARGIN, 0.0}, 0.0, HUGE_VAL,
     {CFG(cruise_margin), 0}, CFG(has_cruise_margin),
     {BIKE_SEARCH_CRUISE_MARGIN, 0.0}}};
/* The lowest objective asks for no speed: the same key only guides. */
static const bike_search_param GUIDE_SPEED[] = {
    {"cruise_speed", "m/s",
     "the speed whose largest real part guides the optimizer while a "
     "candidate has no stable interval",
     BIKE_SPARAM_NUMBER, {BIKE_SEARCH_CRUISE, 0.0}, 1e-9, HUGE_VAL,
     {CFG(cruise_speed), 0}, BIKE_SPARAM_NOFLAG, {BIKE_SEARCH_CRUISE, 0.0}}};
static const bike_search_param TOP_SPEED[] = {
    {"top_speed", "m/s",
     "the speed up to which a band's width counts (an interval without an "
     "upper end counts up to it); an unstable candidate's largest real "
     "part there guides the optimizer",
     BIKE_SPARAM_NUMBER, {BIKE_SEARCH_TOP_SPEED, 0.0}, 1e-9, HUGE_VAL,
     {CFG(top_speed), 0}, BIKE_SPARAM_NOFLAG, {BIKE_SEARCH_TOP_SPEED, 0.0}}};
static const bike_search_param FORK_OFFSET[] = {
    {"fork_offset", "m", "bounds of the fork offset rF sin(lambda) - c "
                         "cos(lambda)",
     BIKE_SPARAM_RANGE, {0.0, 0.0}, -HUGE_VAL, HUGE_VAL,
     {CFG(offset_lo), CFG(offset_hi)}, CFG(has_offset), {0.0, 0.08}}};
static const bike_search_param SIGMA[] = {
    {"sigma", "1/s", "stability margin: stable means max Re <= -sigma (0: "
                     "off)",
     BIKE_SPARAM_NUMBER, {0.0, 0.0}, 0.0, HUGE_VAL, {CFG(sigma), 0},
     BIKE_SPARAM_NOFLAG, {0.1, 0.0}}};
static const bike_search_param MIN_WIDTH[] = {
    {"min_width", "m/s", "the narrowest stable interval that counts (0: "
                         "off)",
     BIKE_SPARAM_NUMBER, {0.0, 0.0}, 0.0, HUGE_VAL, {CFG(min_width), 0},
     BIKE_SPARAM_NOFLAG, {1.0, 0.0}}};
static const bike_search_param MAX_WEAVE_FREQ[] = {
    {"max_weave_freq", "Hz", "the fastest weave allowed at the lowest "
                             "stable speed (0: off)",
     BIKE_SPARAM_NUMBER, {0.0, 0.0}, 0.0, HUGE_VAL,
     {CFG(max_weave_freq), 0}, BIKE_SPARAM_NOFLAG, {2.0, 0.0}}};

static const bike_search_param TOTAL_MASS[] = {
    {"total_mass", "kg", "bounds of the total mass mR + mB + mH + mF (the "
                         "bicycle with its rider)",
     BIKE_SPARAM_RANGE, {0.0, 0.0}, 0.0, HUGE_VAL,
     {CFG(total_mass_lo), CFG(total_mass_hi)}, CFG(has_total_mass),
     {80.0, 100.0}}};

static const bike_search_param HANDLING_SPEED[] = {
    {"handling_speed", "m/s",
     "the speed whose peak handling quality metric is minimised; an "
     "unstable candidate's largest real part there guides the optimizer",
     BIKE_SPARAM_NUMBER, {5.0, 0.0}, 1e-9, HUGE_VAL, {CFG(handling_speed), 0},
     BIKE_SPARAM_NOFLAG, {5.0, 0.0}}};
/* Either key turns the row on (a front may hold max_hqm at levels). */
static const bike_search_param HANDLING_AT[] = {
    {"handling_at", "m/s", "the speed of the handling constraint",
     BIKE_SPARAM_NUMBER, {5.0, 0.0}, 1e-9, HUGE_VAL, {CFG(handling_at), 0},
     CFG(has_handling_at), {5.0, 0.0}},
    {"max_hqm", "1",
     "the largest peak handling quality metric allowed there (level 1: "
     "below 5)",
     BIKE_SPARAM_NUMBER, {BIKE_HANDLING_LEVEL1, 0.0}, 0.0, HUGE_VAL,
     {CFG(max_hqm), 0}, CFG(has_handling_at), {5.0, 0.0}}};

/* The robust objective's band and tolerances.  The defaults are stated
 * tolerances of a built and ridden bicycle (README.md, "The robust
 * objective"): 5 mm on every length, 0.005 rad (0.29 deg) on the head
 * angle, 5 % on every mass and inertia. */
static const bike_search_param ROBUST[] = {
    {"band", "m/s",
     "the speeds that must all be self-stable, [lo, hi] (lo = hi: one "
     "speed)",
     BIKE_SPARAM_RANGE, {4.5, 5.5}, 1e-9, BIKE_SEARCH_MAX_VMAX,
     {CFG(robust_lo), CFG(robust_hi)}, BIKE_SPARAM_NOFLAG, {4.5, 5.5}},
    {"sd_length", "m",
     "the standard deviation of every length: wheelbase, trail, wheel "
     "radii and mass centres (the rider's place included)",
     BIKE_SPARAM_NUMBER, {0.005, 0.0}, 0.0, 1.0, {CFG(robust_sd_length), 0},
     BIKE_SPARAM_NOFLAG, {0.005, 0.0}},
    {"sd_angle", "rad", "the standard deviation of the steer axis tilt",
     BIKE_SPARAM_NUMBER, {0.005, 0.0}, 0.0, 1.0, {CFG(robust_sd_angle), 0},
     BIKE_SPARAM_NOFLAG, {0.005, 0.0}},
    {"sd_mass", "1",
     "the standard deviation of every mass and inertia (the rider's, "
     "lumped into the rear frame, included) as a fraction of itself",
     BIKE_SPARAM_NUMBER, {0.05, 0.0}, 0.0, 1.0, {CFG(robust_sd_mass), 0},
     BIKE_SPARAM_NOFLAG, {0.05, 0.0}}};

#define NPARAMS(a) (sizeof(a) / sizeof((a)[0]))

/* Largest |Im| of the eigenvalues at v, in Hz. */
static double weave_freq(bike_eig_ws *ws, const bike_model *m, double v)
{
    double A[16], re[4], im[4], f = 0.0;
    size_t j;

    bike_model_A(m, v, A);
    if (bike_eig_values(ws, A, re, im) != BIKE_OK) {
        return nan("");
    }
    for (j = 0; j < 4; j++) {
        f = fmax(f, fabs(im[j]));
    }
    return f / (2.0 * BIKE_PI);
}

/* snprintf into buf that never fails the caller (the text is cut). */
static void say(char *buf, size_t cap, const char *fmt, ...)
#if defined(__GNUC__)
    __attribute__((format(printf, 3, 4)))
#endif
    ;

static void say(char *buf, size_t cap, const char *fmt, ...)
{
    va_list ap;

    if (cap == 0) {
        return;
    }
    va_start(ap, fmt);
    if (vsnprintf(buf, cap, fmt, ap) < 0) {
        buf[0] = '\0';
    }
    va_end(ap);
}

/* Objectives. */

/* What the cruise objective asks of an interval: lo <= vlo and hi >= vhi,
 * [vlo, vhi] = [max(0, v - margin), v + margin]. */
static void cruise_band(const bike_search_config *cfg, double *vlo,
                        double *vhi)
{
    *vlo = fmax(0.0, cfg->cruise_speed - cfg->cruise_margin);
    *vhi = cfg->cruise_speed + cfg->cruise_margin;
}

static void cruise_interval(const bike_search_cand *c,
                            const bike_interval *iv, double *value,
                            double *gap)
{
    double vlo, vhi;

    cruise_band(c->cfg, &vlo, &vhi);
    *value = iv->lo;
    *gap = fmax(0.0, iv->lo - vlo) + fmax(0.0, vhi - iv->hi);
}

static void lowest_interval(const bike_search_cand *c,
                            const bike_interval *iv, double *value,
                            double *gap)
{
    (void)c;
    *value = iv->lo;
    *gap = 0.0;
}

/* The largest real part at speed v (clamped to [0, 1e6]) beyond a fixed
 * gap: the guide of a candidate without a stable interval. */
static double guide_at(const bike_search_cand *c, double v)
{
    double g;

    if (bike_eig_max_real(c->ws, c->m, v, &g) != BIKE_OK) {
        g = 0.0;
    }
    return BIKE_SEARCH_NO_INTERVAL_GAP + fmin(fmax(g, 0.0), 1e6);
}

static double guide_at_cruise(const bike_search_cand *c)
{
    return guide_at(c, c->cfg->cruise_speed);
}

static double cruise_speed_of(const bike_search_config *cfg)
{
    return cfg->cruise_speed;
}

static double cruise_margin_of(const bike_search_config *cfg)
{
    return cfg->cruise_margin;
}

static void cruise_slack_text(const bike_search_config *cfg, size_t k,
                              char *buf, size_t cap)
{
    double vlo, vhi;

    cruise_band(cfg, &vlo, &vhi);
    if (cfg->cruise_margin == 0.0) {
        say(buf, cap,
            (k == 1) ? "the stable interval reaches the cruise speed (%g "
                       "m/s)"
                     : "the stable interval begins below the cruise speed "
                       "(%g m/s)",
            cfg->cruise_speed);
    } else {
        say(buf, cap,
            (k == 1) ? "the stable interval reaches %g m/s (the cruise "
                       "speed plus its margin)"
                     : "the stable interval begins below %g m/s (the "
                       "cruise speed less its margin)",
            (k == 1) ? vhi : vlo);
    }
}

static void cruise_describe(const bike_search_config *cfg, char *buf,
                            size_t cap)
{
    double vlo, vhi;

    cruise_band(cfg, &vlo, &vhi);
    if (cfg->cruise_margin == 0.0) {
        say(buf, cap,
            "the lower end of the self-stable interval that contains the "
            "cruise speed (cruise speed %g m/s; margin 0: the winner may "
            "be neutral at the cruise speed)",
            cfg->cruise_speed);
    } else {
        say(buf, cap,
            "the lower end of the self-stable interval that contains the "
            "cruise speed with a margin: [%g, %g] m/s (cruise speed %g m/s, "
            "margin %g m/s%s)",
            vlo, vhi, cfg->cruise_speed, cfg->cruise_margin,
            cfg->has_cruise_margin ? "" : ", the default: the config "
                                          "gives none");
    }
}

static void lowest_describe(const bike_search_config *cfg, char *buf,
                            size_t cap)
{
    say(buf, cap,
        "the lowest speed of a self-stable interval (a candidate without "
        "one is guided by its largest real part at cruise_speed = %g m/s)",
        cfg->cruise_speed);
}

/* widest: the band [lo, min(hi, top_speed)] as wide as can be, its width
 * negated (the search minimises); an interval beyond top_speed has a
 * negative width, a positive value. */
static void widest_interval(const bike_search_cand *c,
                            const bike_interval *iv, double *value,
                            double *gap)
{
    *value = iv->lo - fmin(iv->hi, c->cfg->top_speed);
    *gap = 0.0;
}

static double guide_at_top(const bike_search_cand *c)
{
    return guide_at(c, c->cfg->top_speed);
}

static void widest_describe(const bike_search_config *cfg, char *buf,
                            size_t cap)
{
    say(buf, cap,
        "the widest self-stable interval, its width counted up to "
        "top_speed = %g m/s (an interval without an upper end reaches it)",
        cfg->top_speed);
}

/* Slacks and gradients of the rows (bike_search_slack_fn). */

/* dq/dx_j = sum_i dq/dp_i J[i][j] for a quantity q with dq/dp given as
 * (parameter index, derivative) pairs. */
typedef struct dpair {
    int i;
    double d;
} dpair;

static void chain(const bike_search_dcand *d, const dpair *dq, size_t n,
                  double out[BIKE_SEARCH_MAX_VARS])
{
    size_t j, k;

    for (j = 0; j < d->nvars; j++) {
        double sum = 0.0;
        for (k = 0; k < n; k++) {
            sum += dq[k].d * d->jac->J[dq[k].i][j];
        }
        out[j] = sum;
    }
}

/* dq/dx_j of the design quantity q (bike_quant.h) at the candidate: its
 * exact gradient over the parameters chained through J. */
static void quant_chain(const bike_search_cand *c, const bike_search_dcand *d,
                        int q, double out[BIKE_SEARCH_MAX_VARS])
{
    double g[BIKE_NPARAMS];
    dpair dq[BIKE_NPARAMS];
    size_t i, n = 0;

    bike_quant_grad(c->p, q, g);
    for (i = 0; i < BIKE_NPARAMS; i++) {
        if (g[i] != 0.0) {
            dq[n].i = (int)i;
            dq[n].d = g[i];
            n++;
        }
    }
    chain(d, dq, n, out);
}

static void lo_grad(const bike_search_cand *c, const bike_interval *iv,
                    const bike_search_dcand *d,
                    double dvalue[BIKE_SEARCH_MAX_VARS])
{
    (void)c;
    (void)iv;
    memcpy(dvalue, d->dlo, d->nvars * sizeof(double));
}

/* d (lo - min(hi, top)) / dx_j: the upper end counts below top_speed
 * only (an end of the range, or beyond top, does not move the value). */
static void widest_grad(const bike_search_cand *c, const bike_interval *iv,
                        const bike_search_dcand *d,
                        double dvalue[BIKE_SEARCH_MAX_VARS])
{
    int upper = (iv->hi < c->cfg->top_speed);
    size_t j;

    for (j = 0; j < d->nvars; j++) {
        dvalue[j] = d->dlo[j] - (upper ? d->dhi[j] : 0.0);
    }
}

/* cruise: lo <= max(0, cruise_speed - margin), cruise_speed + margin <=
 * hi. */
static size_t cruise_slacks(const bike_search_cand *c, const bike_interval *iv,
                            const bike_search_dcand *d,
                            double s[BIKE_SEARCH_MAX_SLACKS],
                            double ds[BIKE_SEARCH_MAX_SLACKS]
                                     [BIKE_SEARCH_MAX_VARS])
{
    double vlo, vhi;
    size_t j;

    cruise_band(c->cfg, &vlo, &vhi);
    s[0] = vlo - iv->lo;
    s[1] = iv->hi - vhi;
    for (j = 0; j < d->nvars; j++) {
        ds[0][j] = -d->dlo[j];
        ds[1][j] = d->dhi[j];
    }
    return 2;
}

/* handling: the score of the rider model at a speed (bike_handling.h:
 * the peak HQM of a stable closed loop, else the paper's penalty), the
 * same for every interval: the design's, not an interval's. */
static double handling_score(const bike_search_cand *c, double v,
                             bike_handling_point *pt)
{
    bike_handling_plant pl;
    bike_handling_opts o;
    double score;

    bike_handling_plant_of(c->m, c->p, &pl);
    bike_handling_defaults(&o);
    if (bike_handling_score_at(&pl, &o, v, pt, &score, NULL) != BIKE_OK) {
        return BIKE_HANDLING_SCORE_NO_GAINS;
    }
    return score;
}

static void handling_interval(const bike_search_cand *c,
                              const bike_interval *iv, double *value,
                              double *gap)
{
    bike_handling_point pt;

    (void)iv;
    *value = handling_score(c, c->cfg->handling_speed, &pt);
    *gap = 0.0;
}

static double guide_at_handling(const bike_search_cand *c)
{
    return guide_at(c, c->cfg->handling_speed);
}

static double handling_speed_of(const bike_search_config *cfg)
{
    return cfg->handling_speed;
}

static void handling_describe(const bike_search_config *cfg, char *buf,
                              size_t cap)
{
    say(buf, cap,
        "the peak handling quality metric at handling_speed = %g m/s "
        "(Hess, Moore & Hubbard 2012; an unstable or untunable rider loop "
        "scores max(10, 100 max Re) or 1000), of a design with a "
        "self-stable interval",
        cfg->handling_speed);
}

/* robust: 1 - the probability that the whole band is self-stable (the
 * design's, the same for every interval), and the band inside the chosen
 * interval as its requirement. */
static double robust_probability(const bike_search_cand *c)
{
    double sd[BIKE_NPARAMS], prob;

    bike_search_robust_sd(c->cfg, c->p, sd);
    if (bike_search_band_probability(c->p, sd, c->cfg->robust_lo,
                                     c->cfg->robust_hi, &prob,
                                     NULL) != BIKE_OK) {
        return 0.0;
    }
    return prob;
}

static void robust_interval(const bike_search_cand *c,
                            const bike_interval *iv, double *value,
                            double *gap)
{
    *value = 1.0 - robust_probability(c);
    *gap = fmax(0.0, iv->lo - c->cfg->robust_lo) +
           fmax(0.0, c->cfg->robust_hi - iv->hi);
}

static double guide_at_band(const bike_search_cand *c)
{
    return guide_at(c, 0.5 * (c->cfg->robust_lo + c->cfg->robust_hi));
}

/* robust: lo <= robust_lo, robust_hi <= hi. */
static size_t robust_slacks(const bike_search_cand *c, const bike_interval *iv,
                            const bike_search_dcand *d,
                            double s[BIKE_SEARCH_MAX_SLACKS],
                            double ds[BIKE_SEARCH_MAX_SLACKS]
                                     [BIKE_SEARCH_MAX_VARS])
{
    size_t j;

    s[0] = c->cfg->robust_lo - iv->lo;
    s[1] = iv->hi - c->cfg->robust_hi;
    for (j = 0; j < d->nvars; j++) {
        ds[0][j] = -d->dlo[j];
        ds[1][j] = d->dhi[j];
    }
    return 2;
}

static void robust_slack_text(const bike_search_config *cfg, size_t k,
                              char *buf, size_t cap)
{
    say(buf, cap,
        (k == 1) ? "the stable interval reaches %g m/s (the band's upper "
                   "end)"
                 : "the stable interval begins below %g m/s (the band's "
                   "lower end)",
        (k == 1) ? cfg->robust_hi : cfg->robust_lo);
}

static void robust_describe(const bike_search_config *cfg, char *buf,
                            size_t cap)
{
    say(buf, cap,
        "1 - P(every speed of [%g, %g] m/s self-stable), to first order in "
        "independent normal errors of sd %g mm on every length (the "
        "rider's place included), %.3g deg on the head angle and %g %% on "
        "every mass and inertia (the rider's included)",
        cfg->robust_lo, cfg->robust_hi, 1e3 * cfg->robust_sd_length,
        cfg->robust_sd_angle * 180.0 / BIKE_PI, 100.0 * cfg->robust_sd_mass);
}

static const bike_search_objective_def OBJECTIVES[] = {
    {.name = "cruise",
     .unit = "m/s",
     .text = "the lower end of the self-stable interval that contains the "
             "cruise speed",
     .nparams = NPARAMS(CRUISE_SPEED),
     .params = CRUISE_SPEED,
     .interval = cruise_interval,
     .no_interval = guide_at_cruise,
     .describe = cruise_describe,
     .value_grad = lo_grad,
     .slacks = cruise_slacks,
     .value_text = "the lowest stable speed",
     .drop_text = "the best speed would drop",
     .lower_text = "lower the best speed",
     .slack_text = cruise_slack_text,
     .speed = cruise_speed_of,
     .speed_noun = "cruise speed",
     .speed_adj = "cruise",
     .speed_slack = 1,
     .margin = cruise_margin_of},
    {.name = "lowest",
     .unit = "m/s",
     .text = "the lowest speed of a self-stable interval",
     .nparams = NPARAMS(GUIDE_SPEED),
     .params = GUIDE_SPEED,
     .interval = lowest_interval,
     .no_interval = guide_at_cruise,
     .describe = lowest_describe,
     .value_grad = lo_grad,
     .value_text = "the lowest stable speed",
     .drop_text = "the best speed would drop",
     .lower_text = "lower the best speed"},
    {.name = "widest",
     .unit = "m/s",
     .text = "minus the width of a self-stable interval, counted up to "
             "top_speed",
     .nparams = NPARAMS(TOP_SPEED),
     .params = TOP_SPEED,
     .interval = widest_interval,
     .no_interval = guide_at_top,
     .describe = widest_describe,
     .value_grad = widest_grad,
     .value_text = "minus the band's width",
     .drop_text = "the band would widen",
     .lower_text = "widen the band"},
    {.name = "handling",
     .unit = "1",
     .text = "the peak handling quality metric at handling_speed",
     .nparams = NPARAMS(HANDLING_SPEED),
     .params = HANDLING_SPEED,
     .interval = handling_interval,
     .no_interval = guide_at_handling,
     .describe = handling_describe,
     .value_text = "the peak HQM at the handling speed",
     .drop_text = "the peak HQM would drop",
     .lower_text = "lower the peak HQM",
     .handling_speed = handling_speed_of},
    {.name = "robust",
     .unit = "1",
     .text = "the probability that some speed of the band is not "
             "self-stable, to first order in the tolerances",
     .nparams = NPARAMS(ROBUST),
     .params = ROBUST,
     .interval = robust_interval,
     .no_interval = guide_at_band,
     .describe = robust_describe,
     .slacks = robust_slacks,
     .value_text = "the probability of a speed of the band not self-stable",
     .drop_text = "that probability would drop",
     .lower_text = "lower that probability",
     .slack_text = robust_slack_text,
     .open_loop = 1},
#ifdef BIKE_SEARCH_TEST_OBJECTIVES
    /* tests/test_search_rows.c: throw-away rows that no writer knows */
    BIKE_SEARCH_TEST_OBJECTIVES
#endif
};
#define NOBJECTIVES NPARAMS(OBJECTIVES)

_Static_assert(BIKE_OBJ_CRUISE == 0 && BIKE_OBJ_LOWEST == 1,
               "BIKE_OBJ_* are rows of OBJECTIVES");

double bike_search_objective_speed(const bike_search_config *cfg)
{
    const bike_search_objective_def *o = bike_search_objective_of(cfg);

    return ((o != NULL) && (o->speed != NULL)) ? o->speed(cfg) : nan("");
}

double bike_search_objective_margin(const bike_search_config *cfg)
{
    const bike_search_objective_def *o = bike_search_objective_of(cfg);

    return ((o != NULL) && (o->margin != NULL)) ? o->margin(cfg) : 0.0;
}

/* robust: the first-order probability that every speed of the band
 * [robust_lo, robust_hi] is self-stable under the config's tolerances
 * (bike_search_band_probability), of a design whose nominal stable set
 * covers the band. */
void bike_search_robust_sd(const bike_search_config *cfg, const bike_params *p,
                           double sd[BIKE_NPARAMS])
{
    const bike_param_info *t = bike_params_table();
    size_t i;

    for (i = 0; i < BIKE_NPARAMS; i++) {
        switch (t[i].kind) {
        case BIKE_KIND_LENGTH:
            sd[i] = cfg->robust_sd_length;
            break;
        case BIKE_KIND_ANGLE:
            sd[i] = cfg->robust_sd_angle;
            break;
        case BIKE_KIND_MASS:
        case BIKE_KIND_INERTIA:
            sd[i] = cfg->robust_sd_mass * fabs(bike_params_get(p, i));
            break;
        default: /* g */
            sd[i] = 0.0;
            break;
        }
    }
}

/* End e of s: its standard deviation and its derivatives scaled by sd
 * (g[i] = dv/dp_i sd_i) into g; 1 when it moves, 0 when it does not (an end
 * of the range, no upper end), -1 without a derivative. */
static int end_spread(const bike_sens_end *e, const double sd[BIKE_NPARAMS],
                      double g[BIKE_NPARAMS], double *sigma)
{
    double sum = 0.0;
    size_t i;

    *sigma = 0.0;
    if ((e->status == BIKE_SENS_RANGE) || (e->status == BIKE_SENS_UNBOUNDED)) {
        memset(g, 0, BIKE_NPARAMS * sizeof(double));
        return 0;
    }
    if (e->status != BIKE_SENS_OK) {
        return -1;
    }
    for (i = 0; i < BIKE_NPARAMS; i++) {
        g[i] = (sd[i] > 0.0) ? e->dv[i] * sd[i] : 0.0;
        if (!isfinite(g[i])) {
            return -1;
        }
        sum += g[i] * g[i];
    }
    *sigma = sqrt(sum);
    return 1;
}

/* (x - m) / sigma as an argument of Phi: a step when sigma is 0. */
static double zscore(double x, double m, double sigma)
{
    if (sigma > 0.0) {
        return (x - m) / sigma;
    }
    return (x > m) ? HUGE_VAL : -HUGE_VAL;
}

int bike_search_band_probability(const bike_params *p,
                                 const double sd[BIKE_NPARAMS], double v1,
                                 double v2, double *prob, bike_err *err)
{
    bike_sens *s;
    double sum = 0.0;
    size_t k, i;
    int st;

    *prob = nan("");
    if (!(v1 >= 0.0) || !(v2 >= v1) || !isfinite(v2)) {
        return bike_err_set(err, BIKE_EINVAL,
                            "the band must be 0 <= v1 <= v2 < inf m/s");
    }
    for (i = 0; i < BIKE_NPARAMS; i++) {
        if (!(sd[i] >= 0.0) || !isfinite(sd[i])) {
            return bike_err_set(err, BIKE_EINVAL,
                                "%s: a standard deviation must be finite "
                                "and >= 0",
                                bike_params_table()[i].name);
        }
    }
    s = malloc(sizeof(*s));
    if (s == NULL) {
        return bike_err_set(err, BIKE_ENOMEM, "out of memory");
    }
    st = bike_sens_design(p, 0.0, HUGE_VAL, s, err);
    for (k = 0; (st == BIKE_OK) && (k < s->set.n); k++) {
        double glo[BIKE_NPARAMS], ghi[BIKE_NPARAMS], slo, shi, cov = 0.0;
        double r = 0.0;
        const bike_sens_end *lo = &s->end[2 * k], *hi = &s->end[2 * k + 1];
        if ((end_spread(lo, sd, glo, &slo) < 0) ||
            (end_spread(hi, sd, ghi, &shi) < 0)) {
            continue; /* an end without a derivative: counted as 0 */
        }
        if ((slo > 0.0) && (shi > 0.0)) {
            for (i = 0; i < BIKE_NPARAMS; i++) {
                cov += glo[i] * ghi[i];
            }
            r = fmin(1.0, fmax(-1.0, -cov / (slo * shi)));
        }
        /* P(lo < v1 and hi > v2): X = (lo - lo0) / slo and Y = (hi0 - hi)
         * / shi are standard normal with correlation -corr(lo, hi). */
        sum += bike_stat_phi2(zscore(v1, lo->v, slo),
                              isinf(hi->v) ? HUGE_VAL
                                           : zscore(hi->v, v2, shi),
                              r);
    }
    free(s);
    if (st == BIKE_OK) {
        *prob = fmin(1.0, fmax(0.0, sum));
    }
    return st;
}

/* Constraints. */

static int realizable_gate(const bike_search_cand *c)
{
    return (bike_params_check(c->p, NULL) == BIKE_OK) &&
           isfinite(c->ev->xT);
}

static double realizable_violation(const bike_search_cand *c,
                                   const bike_interval *iv)
{
    (void)iv;
    return realizable_gate(c) ? 0.0 : 1.0;
}

static void realizable_describe(const bike_search_config *cfg, char *buf,
                                size_t cap)
{
    (void)cfg;
    say(buf, cap, "bodies that can exist (masses and radii >= 0, inertia "
                  "tensors positive semi-definite within the triangle "
                  "inequality)");
}

/* The rule the design breaks, bike_params_check's words. */
static void realizable_unmet(const bike_search_cand *c, double violation,
                             char *buf, size_t cap)
{
    bike_err err;

    (void)violation;
    if (bike_params_check(c->p, &err) != BIKE_OK) {
        say(buf, cap, "%s", err.msg);
    } else {
        say(buf, cap, "the total mass centre x_T is not finite");
    }
}

static double xt_violation(const bike_search_cand *c, const bike_interval *iv)
{
    double xT = c->ev->xT, w = c->p->w;
    double v = fmax(0.0, -xT) + fmax(0.0, xT - w);

    (void)iv;
    if ((xT <= 0.0) || (xT >= w)) {
        v += BIKE_SEARCH_XT_TOL; /* strictly inside */
    }
    return v;
}

static void xt_describe(const bike_search_config *cfg, char *buf, size_t cap)
{
    (void)cfg;
    say(buf, cap, "the total mass centre strictly between the wheel "
                  "contacts (0 < x_T < w)");
}

static void xt_slack_text(const bike_search_config *cfg, size_t k, char *buf,
                          size_t cap)
{
    (void)cfg;
    say(buf, cap, "%s", (k == 0) ? "x_T > 0" : "x_T < w");
}

static void xt_unmet(const bike_search_cand *c, double violation, char *buf,
                     size_t cap)
{
    (void)violation;
    if (c->ev->xT >= c->p->w) {
        say(buf, cap, "x_T = %.4g m >= w = %.4g m (0 < x_T < w: the total "
                      "mass centre must lie between the wheel contacts)",
            c->ev->xT, c->p->w);
    } else {
        say(buf, cap, "x_T = %.4g m <= 0 (0 < x_T < w: the total mass "
                      "centre must lie between the wheel contacts)",
            c->ev->xT);
    }
}

static int offset_on(const bike_search_config *cfg)
{
    return cfg->has_offset;
}

static double offset_violation(const bike_search_cand *c,
                               const bike_interval *iv)
{
    const bike_search_config *cfg = c->cfg;
    double f = c->ev->fork_offset;

    (void)iv;
    return fmax(0.0, cfg->offset_lo - f) + fmax(0.0, f - cfg->offset_hi);
}

static void offset_describe(const bike_search_config *cfg, char *buf,
                            size_t cap)
{
    say(buf, cap, "fork offset from %g to %g mm", 1000.0 * cfg->offset_lo,
        1000.0 * cfg->offset_hi);
}

static void offset_slack_text(const bike_search_config *cfg, size_t k,
                              char *buf, size_t cap)
{
    say(buf, cap, "the fork offset %s %g m", (k == 0) ? ">=" : "<=",
        (k == 0) ? cfg->offset_lo : cfg->offset_hi);
}

static int sigma_on(const bike_search_config *cfg)
{
    return cfg->sigma > 0.0;
}

/* The margin set of the scorer's method: exact over [0, inf)
 * (bike_eig_stable_exact_margin), or swept over [0, sweep_vmax]
 * (bike_eig_stable_margin_each). */
static int sigma_set(const bike_search_cand *c, bike_interval_fn out,
                     void *ctx)
{
    const bike_search_config *cfg = c->cfg;
    bike_stable_set set;
    size_t i;
    int st;

    if (cfg->scorer == BIKE_SCORER_SWEEP) {
        return bike_eig_stable_margin_each(c->ws, c->m, cfg->sigma,
                                           cfg->sweep_vmax,
                                           BIKE_SEARCH_MARGIN_POINTS,
                                           cfg->sweep_vtol, out, ctx, NULL);
    }
    st = bike_eig_stable_exact_margin(c->m, cfg->sigma, 0.0, HUGE_VAL, &set,
                                      NULL);
    for (i = 0; (st == BIKE_OK) && (i < set.n); i++) {
        st = out(ctx, &set.iv[i]);
    }
    return st;
}

static void sigma_describe(const bike_search_config *cfg, char *buf,
                           size_t cap)
{
    say(buf, cap, "a stability margin: stable means every real part <= "
                  "-%g 1/s",
        cfg->sigma);
}

static int width_on(const bike_search_config *cfg)
{
    return cfg->min_width > 0.0;
}

static double width_violation(const bike_search_cand *c,
                              const bike_interval *iv)
{
    return fmax(0.0, c->cfg->min_width - (iv->hi - iv->lo));
}

static void width_describe(const bike_search_config *cfg, char *buf,
                           size_t cap)
{
    say(buf, cap, "a stable interval at least %g m/s wide", cfg->min_width);
}

static void width_slack_text(const bike_search_config *cfg, size_t k,
                             char *buf, size_t cap)
{
    (void)k;
    say(buf, cap, "the interval is at least %g m/s wide", cfg->min_width);
}

static int weave_on(const bike_search_config *cfg)
{
    return cfg->max_weave_freq > 0.0;
}

/* One dgeev: only when the constraint is on (the reported candidates get
 * the frequency in bike_search_run). */
static double weave_violation(const bike_search_cand *c,
                              const bike_interval *iv)
{
    bike_search_eval *ev = c->ev;

    (void)iv;
    ev->weave_freq = weave_freq(c->ws, c->m, ev->lowest);
    return isfinite(ev->weave_freq)
               ? fmax(0.0, ev->weave_freq - c->cfg->max_weave_freq)
               : 0.0;
}

static void weave_describe(const bike_search_config *cfg, char *buf,
                           size_t cap)
{
    say(buf, cap, "weave frequency at the lowest stable speed at most %g Hz",
        cfg->max_weave_freq);
}

static int total_mass_on(const bike_search_config *cfg)
{
    return cfg->has_total_mass;
}

static double total_mass_violation(const bike_search_cand *c,
                                   const bike_interval *iv)
{
    const bike_search_config *cfg = c->cfg;
    double m = bike_params_total_mass(c->p);

    (void)iv;
    return fmax(0.0, cfg->total_mass_lo - m) +
           fmax(0.0, m - cfg->total_mass_hi);
}

static void total_mass_describe(const bike_search_config *cfg, char *buf,
                                size_t cap)
{
    say(buf, cap, "total mass (bicycle and rider) from %g to %g kg",
        cfg->total_mass_lo, cfg->total_mass_hi);
}

static void total_mass_slack_text(const bike_search_config *cfg, size_t k,
                                  char *buf, size_t cap)
{
    say(buf, cap, "the total mass %s %g kg", (k == 0) ? ">=" : "<=",
        (k == 0) ? cfg->total_mass_lo : cfg->total_mass_hi);
}

static void total_mass_unmet(const bike_search_cand *c, double violation,
                             char *buf, size_t cap)
{
    char rule[128];

    total_mass_describe(c->cfg, rule, sizeof(rule));
    say(buf, cap, "%s: the design weighs %.4g kg (%g kg outside)", rule,
        bike_params_total_mass(c->p), violation);
}

/* total_mass: mT - lo >= 0, hi - mT >= 0, mT = mR + mB + mH + mF. */
static size_t total_mass_slacks(const bike_search_cand *c,
                                const bike_interval *iv,
                                const bike_search_dcand *d,
                                double s[BIKE_SEARCH_MAX_SLACKS],
                                double ds[BIKE_SEARCH_MAX_SLACKS]
                                         [BIKE_SEARCH_MAX_VARS])
{
    double m = bike_params_total_mass(c->p), g[BIKE_SEARCH_MAX_VARS];
    size_t j;

    (void)iv;
    quant_chain(c, d, BIKE_QUANT_TOTAL_MASS, g);
    s[0] = m - c->cfg->total_mass_lo;
    s[1] = c->cfg->total_mass_hi - m;
    for (j = 0; j < d->nvars; j++) {
        ds[0][j] = g[j];
        ds[1][j] = -g[j];
    }
    return 2;
}

/* mass_centre: xT >= 0 and w - xT >= 0, xT = (xB mB + xH mH + w mF) /
 * mT (Meijaard et al. 2007, eq. A1-A2). */
static size_t xt_slacks(const bike_search_cand *c, const bike_interval *iv,
                        const bike_search_dcand *d,
                        double s[BIKE_SEARCH_MAX_SLACKS],
                        double ds[BIKE_SEARCH_MAX_SLACKS]
                                 [BIKE_SEARCH_MAX_VARS])
{
    const bike_params *p = c->p;
    double xT = c->ev->xT;
    const dpair dw[1] = {{bike_params_find("w"), 1.0}};
    double g[BIKE_SEARCH_MAX_VARS], gw[BIKE_SEARCH_MAX_VARS];
    size_t j;

    (void)iv;
    quant_chain(c, d, BIKE_QUANT_XT, g);
    chain(d, dw, 1, gw);
    s[0] = xT;
    s[1] = p->w - xT;
    for (j = 0; j < d->nvars; j++) {
        ds[0][j] = g[j];
        ds[1][j] = gw[j] - g[j];
    }
    return 2;
}

/* fork_offset: f - lo >= 0, hi - f >= 0, f = rF sin(l) - c cos(l). */
static size_t offset_slacks(const bike_search_cand *c,
                            const bike_interval *iv,
                            const bike_search_dcand *d,
                            double s[BIKE_SEARCH_MAX_SLACKS],
                            double ds[BIKE_SEARCH_MAX_SLACKS]
                                     [BIKE_SEARCH_MAX_VARS])
{
    double f = c->ev->fork_offset, g[BIKE_SEARCH_MAX_VARS];
    size_t j;

    (void)iv;
    quant_chain(c, d, BIKE_QUANT_FORK_OFFSET, g);
    s[0] = f - c->cfg->offset_lo;
    s[1] = c->cfg->offset_hi - f;
    for (j = 0; j < d->nvars; j++) {
        ds[0][j] = g[j];
        ds[1][j] = -g[j];
    }
    return 2;
}

/* min_width: (hi - lo) - min_width >= 0. */
static size_t width_slacks(const bike_search_cand *c, const bike_interval *iv,
                           const bike_search_dcand *d,
                           double s[BIKE_SEARCH_MAX_SLACKS],
                           double ds[BIKE_SEARCH_MAX_SLACKS]
                                    [BIKE_SEARCH_MAX_VARS])
{
    size_t j;

    s[0] = (iv->hi - iv->lo) - c->cfg->min_width;
    for (j = 0; j < d->nvars; j++) {
        ds[0][j] = d->dhi[j] - d->dlo[j];
    }
    return 1;
}

static int handling_at_on(const bike_search_config *cfg)
{
    return cfg->has_handling_at;
}

static double handling_at_violation(const bike_search_cand *c,
                                    const bike_interval *iv)
{
    bike_handling_point pt;

    (void)iv;
    return fmax(0.0, handling_score(c, c->cfg->handling_at, &pt) -
                         c->cfg->max_hqm);
}

static double handling_at_of(const bike_search_config *cfg)
{
    return cfg->handling_at;
}

static void handling_at_describe(const bike_search_config *cfg, char *buf,
                                 size_t cap)
{
    say(buf, cap,
        "the peak handling quality metric at %g m/s at most %g (Hess, "
        "Moore & Hubbard 2012; level 1 below 5, 2 below 8)",
        cfg->handling_at, cfg->max_hqm);
}

static void handling_at_unmet(const bike_search_cand *c, double violation,
                              char *buf, size_t cap)
{
    bike_handling_point pt;
    double score = handling_score(c, c->cfg->handling_at, &pt);

    (void)violation;
    if (!pt.g.found) {
        say(buf, cap,
            "the rider model finds no gains at %g m/s (score %g > %g)",
            c->cfg->handling_at, score, c->cfg->max_hqm);
    } else if (!pt.stable) {
        say(buf, cap,
            "the rider's closed loop is unstable at %g m/s (largest real "
            "part %.4g 1/s: score %.4g > %g)",
            c->cfg->handling_at, pt.max_re, score, c->cfg->max_hqm);
    } else {
        say(buf, cap, "the peak HQM at %g m/s is %.4g > %g (level %d)",
            c->cfg->handling_at, pt.peak, c->cfg->max_hqm, pt.level);
    }
}

/* control: the stable set of the closed loop of the candidate's law
 * (bike_lin_closed around the benchmark bicycle; exact: the schedule is
 * piecewise linear, bike_lin_stable_exact). */
static int control_on(const bike_search_config *cfg)
{
    return cfg->has_law;
}

static int control_set(const bike_search_cand *c, bike_interval_fn out,
                       void *ctx)
{
    bike_lin *L = malloc(2 * sizeof(*L));
    bike_lin_ws *ws = bike_lin_ws_alloc();
    bike_stable_set set;
    size_t i;
    int st = ((L == NULL) || (ws == NULL) || (c->law == NULL)) ? BIKE_ENOMEM
                                                               : BIKE_OK;

    if (st == BIKE_OK) {
        st = bike_lin_from_whipple(c->m, &L[0], NULL);
    }
    if (st == BIKE_OK) {
        st = bike_lin_closed(&L[0], c->law, &L[1], NULL);
    }
    if (st == BIKE_OK) {
        st = bike_lin_stable(ws, &L[1], 0.0, HUGE_VAL, &set, NULL, NULL);
    }
    for (i = 0; (st == BIKE_OK) && (i < set.n); i++) {
        st = out(ctx, &set.iv[i]);
    }
    bike_lin_ws_free(ws);
    free(L);
    return st;
}

static void control_describe(const bike_search_config *cfg, char *buf,
                             size_t cap)
{
    size_t i, n;
    int w;

    w = snprintf(buf, cap,
                 "stable in closed loop with the steer-torque law T_delta = "
                 "-k(v) %s, k [%s] by speed [m/s] ",
                 (cfg->law.feedback == BIKE_RLOCUS_ROLL_RATE) ? "phi_dot"
                                                             : "phi",
                 bike_rlocus_gain_unit(cfg->law.feedback));
    n = (w > 0) ? (size_t)w : 0;
    for (i = 0; (i < cfg->law.gain.n) && (n < cap); i++) {
        size_t j;
        const char *var = NULL;
        for (j = 0; j < cfg->nvars; j++) {
            if (cfg->var[j].knot == (int)i + 1) {
                var = cfg->var[j].name;
            }
        }
        w = (var != NULL) ? snprintf(buf + n, cap - n, "%s%g=%s", (i == 0) ? ""
                                                                     : "/",
                                     cfg->law.gain.v[i], var)
                          : snprintf(buf + n, cap - n, "%s%g=%g",
                                     (i == 0) ? "" : "/", cfg->law.gain.v[i],
                                     cfg->law.gain.k[i]);
        n += (w > 0) ? (size_t)w : 0;
    }
    if ((cfg->law.torque_limit > 0.0) && isfinite(cfg->law.torque_limit) &&
        (n < cap)) {
        (void)snprintf(buf + n, cap - n, ", torque limit %g N m",
                       cfg->law.torque_limit);
    }
}

static const bike_search_constraint_def CONSTRAINTS[] = {
    {.name = "realizable",
     .text = "the design can exist (bike_params_check) and its mass matrix "
             "is positive definite",
     .always = 1,
     .stage = BIKE_SSTAGE_GATE,
     .violation = realizable_violation,
     .describe = realizable_describe,
     .unmet = realizable_unmet},
    {.name = "mass_centre",
     .text = "0 < xT < w: the total mass centre lies between the wheel "
             "contacts",
     .always = 1,
     .stage = BIKE_SSTAGE_DESIGN,
     .violation = xt_violation,
     .describe = xt_describe,
     .slacks = xt_slacks,
     .slack_text = xt_slack_text,
     .unmet = xt_unmet},
    {.name = "fork_offset",
     .text = "the fork offset lies within bounds",
     .nparams = NPARAMS(FORK_OFFSET),
     .params = FORK_OFFSET,
     .stage = BIKE_SSTAGE_DESIGN,
     .active = offset_on,
     .violation = offset_violation,
     .describe = offset_describe,
     .slacks = offset_slacks,
     .slack_text = offset_slack_text},
    {.name = "sigma",
     .text = "every mode decays at least as e^(-sigma t) on the stable set",
     .nparams = NPARAMS(SIGMA),
     .params = SIGMA,
     .stage = BIKE_SSTAGE_SET,
     .active = sigma_on,
     .stable_set = sigma_set,
     .describe = sigma_describe},
    {.name = "min_width",
     .text = "the stable interval is at least min_width wide",
     .nparams = NPARAMS(MIN_WIDTH),
     .params = MIN_WIDTH,
     .stage = BIKE_SSTAGE_INTERVAL,
     .active = width_on,
     .violation = width_violation,
     .describe = width_describe,
     .slacks = width_slacks,
     .slack_text = width_slack_text},
    {.name = "max_weave_freq",
     .text = "the weave at the lowest stable speed is at most "
             "max_weave_freq",
     .nparams = NPARAMS(MAX_WEAVE_FREQ),
     .params = MAX_WEAVE_FREQ,
     .stage = BIKE_SSTAGE_CHOSEN,
     .active = weave_on,
     .violation = weave_violation,
     .describe = weave_describe},
    {.name = "total_mass",
     .text = "the total mass lies within bounds",
     .nparams = NPARAMS(TOTAL_MASS),
     .params = TOTAL_MASS,
     .stage = BIKE_SSTAGE_DESIGN,
     .active = total_mass_on,
     .violation = total_mass_violation,
     .describe = total_mass_describe,
     .slacks = total_mass_slacks,
     .slack_text = total_mass_slack_text,
     .unmet = total_mass_unmet},
    {.name = "handling_at",
     .text = "the peak handling quality metric at handling_at is at most "
             "max_hqm",
     .nparams = NPARAMS(HANDLING_AT),
     .params = HANDLING_AT,
     .stage = BIKE_SSTAGE_DESIGN,
     .active = handling_at_on,
     .violation = handling_at_violation,
     .describe = handling_at_describe,
     .unmet = handling_at_unmet,
     .handling_speed = handling_at_of},
    {.name = "control",
     .text = "the bicycle with its steer-torque control law is stable (the "
             "closed loop's exact stable set; the law's gains may be "
             "variables gain_N)",
     .stage = BIKE_SSTAGE_SET,
     .active = control_on,
     .stable_set = control_set,
     .describe = control_describe},
#ifdef BIKE_SEARCH_TEST_CONSTRAINTS
    BIKE_SEARCH_TEST_CONSTRAINTS
#endif
};
#define NCONSTRAINTS NPARAMS(CONSTRAINTS)
#define MAX_ROW_PARAMS 4 /* bike_search_goal.value */

const bike_search_objective_def *bike_search_objectives(size_t *n)
{
    *n = NOBJECTIVES;
    return OBJECTIVES;
}

const bike_search_constraint_def *bike_search_constraints(size_t *n)
{
    *n = NCONSTRAINTS;
    return CONSTRAINTS;
}

int bike_search_objective_find(const char *name)
{
    size_t i;

    for (i = 0; i < NOBJECTIVES; i++) {
        if (strcmp(name, OBJECTIVES[i].name) == 0) {
            return (int)i;
        }
    }
    return -1;
}

const bike_search_objective_def *
bike_search_objective_of(const bike_search_config *cfg)
{
    return ((int)cfg->objective >= 0) &&
                   ((size_t)cfg->objective < NOBJECTIVES)
               ? &OBJECTIVES[cfg->objective]
               : NULL;
}

int bike_search_constraint_on(const bike_search_constraint_def *r,
                              const bike_search_config *cfg)
{
    return r->always || (r->active == NULL) || r->active(cfg);
}

/* The row's text and its parameters' values: "TEXT (key = 6 m/s)". */
static void goal_text(bike_search_goal *g, const char *text)
{
    size_t k, n;
    int w = snprintf(g->text, sizeof(g->text), "%s", text);

    n = (w > 0) ? (size_t)w : 0;
    for (k = 0; (k < g->nparams) && (n < sizeof(g->text)); k++) {
        const bike_search_param *p = &g->params[k];
        w = (p->kind == BIKE_SPARAM_RANGE)
                ? snprintf(g->text + n, sizeof(g->text) - n,
                           "%s%s = [%g, %g] %s", (k == 0) ? " (" : ", ",
                           p->key, g->value[k][0], g->value[k][1], p->unit)
                : snprintf(g->text + n, sizeof(g->text) - n, "%s%s = %g %s",
                           (k == 0) ? " (" : ", ", p->key, g->value[k][0],
                           p->unit);
        n += (w > 0) ? (size_t)w : 0;
    }
    if ((g->nparams > 0) && (n + 1 < sizeof(g->text))) {
        g->text[n] = ')';
        g->text[n + 1] = '\0';
    }
}

static void goal_fill(bike_search_goal *g, const bike_search_config *cfg,
                      const char *role, const char *name, int always,
                      size_t np, const bike_search_param *params,
                      const char *text,
                      void (*describe)(const bike_search_config *, char *,
                                       size_t))
{
    size_t k;

    memset(g, 0, sizeof(*g));
    g->role = role;
    g->name = name;
    g->always = always;
    g->nparams = (np < MAX_ROW_PARAMS) ? np : MAX_ROW_PARAMS;
    g->params = params;
    for (k = 0; k < g->nparams; k++) {
        bike_search_param_get(cfg, &params[k], g->value[k]);
    }
    if (describe != NULL) {
        describe(cfg, g->text, sizeof(g->text));
    } else {
        goal_text(g, text);
    }
}

size_t bike_search_goals(const bike_search_config *cfg,
                         bike_search_goal *goal, size_t cap)
{
    const bike_search_objective_def *o = bike_search_objective_of(cfg);
    size_t n = 0, i;

    if (o != NULL) {
        if (n < cap) {
            goal_fill(&goal[n], cfg, "objective", o->name, 1, o->nparams,
                      o->params, o->text, o->describe);
            goal[n].objective = o;
        }
        n++;
    }
    for (i = 0; i < NCONSTRAINTS; i++) {
        const bike_search_constraint_def *r = &CONSTRAINTS[i];
        if (!bike_search_constraint_on(r, cfg)) {
            continue;
        }
        if (n < cap) {
            goal_fill(&goal[n], cfg, "constraint", r->name, r->always,
                      r->nparams, r->params, r->text, r->describe);
            goal[n].constraint = r;
        }
        n++;
    }
    return n;
}

void bike_search_slack_words(const bike_search_config *cfg, const char *row,
                             int objective, size_t k, char *buf, size_t cap)
{
    const bike_search_objective_def *o = bike_search_objective_of(cfg);
    bike_search_slack_text_fn fn = NULL;
    size_t i;

    if (objective) {
        fn = (o != NULL) ? o->slack_text : NULL;
    } else {
        for (i = 0; i < NCONSTRAINTS; i++) {
            if (strcmp(CONSTRAINTS[i].name, row) == 0) {
                fn = CONSTRAINTS[i].slack_text;
            }
        }
    }
    if (fn != NULL) {
        fn(cfg, k, buf, cap);
    } else {
        say(buf, cap, "%s (condition %zu)", row, k + 1);
    }
}

/* ---- scoring ------------------------------------------------------------ */

static double dist_unit(const bike_search_config *cfg, const double x[],
                        const double y[])
{
    double d = 0.0;
    size_t i;

    for (i = 0; i < cfg->nvars; i++) {
        double r = cfg->var[i].hi - cfg->var[i].lo;
        if (r > 0.0) {
            d += fabs(x[i] - y[i]) / r;
        }
    }
    return d;
}

/* The choice of the candidate's interval, fed one interval at a time. */
typedef struct pick {
    const bike_search_cand *c;
    const bike_search_objective_def *obj;
    size_t nrows;
    const bike_search_constraint_def *rows[NCONSTRAINTS]; /* INTERVAL */
    int found;
    double cost, value, gap;
    bike_interval iv;
    size_t n;
} pick;

static int pick_interval(void *ctx, const bike_interval *iv)
{
    pick *k = ctx;
    double value, gap, cost;
    size_t j;

    k->obj->interval(k->c, iv, &value, &gap);
    for (j = 0; j < k->nrows; j++) {
        gap += k->rows[j]->violation(k->c, iv);
    }
    cost = value + BIKE_SEARCH_VIOLATION_WEIGHT * gap;
    if (!k->found || (cost < k->cost)) {
        k->found = 1;
        k->cost = cost;
        k->value = value;
        k->gap = gap;
        k->iv = *iv;
    }
    k->n++;
    return BIKE_OK;
}

/* The stable set the objective reads: a SET-stage constraint's when one
 * is on, else the scorer's. */
static int stable_set(const bike_search_cand *c, pick *k)
{
    const bike_search_config *cfg = c->cfg;
    size_t i;

    for (i = 0; i < NCONSTRAINTS; i++) {
        const bike_search_constraint_def *r = &CONSTRAINTS[i];
        if ((r->stage == BIKE_SSTAGE_SET) && bike_search_constraint_on(r, cfg)) {
            return r->stable_set(c, pick_interval, k);
        }
    }
    if (cfg->scorer == BIKE_SCORER_SWEEP) {
        bike_sweep_opts so;
        bike_eig_sweep_defaults(&so);
        so.points = cfg->sweep_points;
        so.vtol = cfg->sweep_vtol;
        return bike_eig_stable_sweep_each(c->ws, c->m, 0.0, cfg->sweep_vmax,
                                          &so, pick_interval, k, NULL);
    } else {
        bike_stable_set set;
        int st = bike_eig_stable_exact(c->m, 0.0, HUGE_VAL, &set, NULL);
        for (i = 0; (st == BIKE_OK) && (i < set.n); i++) {
            st = pick_interval(k, &set.iv[i]);
        }
        return st;
    }
}

/* Sum of the violations of the constraints of one stage that are on. */
static double stage_violation(const bike_search_cand *c,
                              bike_search_stage stage, double viol)
{
    size_t i;

    for (i = 0; i < NCONSTRAINTS; i++) {
        const bike_search_constraint_def *r = &CONSTRAINTS[i];
        if ((r->stage == stage) && bike_search_constraint_on(r, c->cfg)) {
            viol += r->violation(c, NULL);
        }
    }
    return viol;
}

/* A scored candidate: what bike_search_score_grad differentiates. */
typedef struct scored {
    bike_params p;
    bike_model m;
    bike_lin_law law; /* the candidate's control law (cfg->has_law) */
    bike_search_cand c;
    pick k;
    int gate;       /* broken gate or no model: the distance penalty */
    int failed;     /* the stable set failed */
} scored;

static void score_full(const bike_search_config *cfg, bike_eig_ws *ws,
                       const double x[], bike_search_eval *ev, scored *sc)
{
    bike_search_cand *c = &sc->c;
    pick *k = &sc->k;
    double zT, viol, gap;
    size_t i;

    memset(ev, 0, sizeof(*ev));
    ev->lowest = nan("");
    ev->upper = nan("");
    ev->weave_freq = nan("");
    ev->value = nan("");
    c->cfg = cfg;
    c->ws = ws;
    c->p = &sc->p;
    c->m = &sc->m;
    c->ev = ev;
    c->law = NULL;
    if (cfg->has_law) {
        bike_search_law(cfg, x, &sc->law);
        c->law = &sc->law;
    }
    sc->gate = 0;
    sc->failed = 0;
    memset(k, 0, sizeof(*k));
    k->c = c;
    k->obj = bike_search_objective_of(cfg);
    bike_search_apply(cfg, x, &sc->p);
    bike_params_total_com(&sc->p, &ev->xT, &zT);
    ev->fork_offset = bike_quant_value(&sc->p, BIKE_QUANT_FORK_OFFSET);
    if ((k->obj == NULL) ||
        (stage_violation(c, BIKE_SSTAGE_GATE, 0.0) > 0.0) ||
        (bike_model_from_params(&sc->p, &sc->m, NULL) != BIKE_OK)) {
        double x0[BIKE_SEARCH_MAX_VARS];
        bike_search_base_values(cfg, x0);
        ev->score = BIKE_SEARCH_PENALTY_UNREAL + dist_unit(cfg, x, x0);
        sc->gate = 1;
        return;
    }
    ev->realizable = 1;
    viol = stage_violation(c, BIKE_SSTAGE_DESIGN, 0.0);
    for (i = 0; i < NCONSTRAINTS; i++) {
        if ((CONSTRAINTS[i].stage == BIKE_SSTAGE_INTERVAL) &&
            bike_search_constraint_on(&CONSTRAINTS[i], cfg)) {
            k->rows[k->nrows++] = &CONSTRAINTS[i];
        }
    }
    if (stable_set(c, k) != BIKE_OK) {
        ev->realizable = 0;
        ev->score = BIKE_SEARCH_PENALTY_UNREAL;
        sc->failed = 1;
        return;
    }
    ev->nintervals = k->n;
    if (!k->found) {
        gap = k->obj->no_interval(c);
    } else {
        gap = k->gap;
        ev->lowest = k->iv.lo;
        ev->upper = k->iv.hi;
        ev->value = k->value;
        viol = stage_violation(c, BIKE_SSTAGE_CHOSEN, viol);
    }
    ev->violation = viol;
    ev->gap = gap;
    viol = fmin(viol, 1e6);
    if (!k->found) {
        ev->score = BIKE_SEARCH_PENALTY + gap +
                    BIKE_SEARCH_VIOLATION_WEIGHT * viol;
    } else {
        ev->feasible = (gap == 0.0) && (viol == 0.0);
        ev->score = k->cost + BIKE_SEARCH_VIOLATION_WEIGHT * viol;
    }
    if (!isfinite(ev->score)) {
        ev->score = BIKE_SEARCH_PENALTY_UNREAL;
        sc->failed = 1;
    }
}

int bike_search_score(const bike_search_config *cfg, bike_eig_ws *ws,
                      const double x[], bike_search_eval *ev)
{
    scored sc;

    score_full(cfg, ws, x, ev, &sc);
    return BIKE_OK;
}

/* ---- the gradient of the score -------------------------------------------- */

const char *bike_search_grad_status_name(int status)
{
    static const char *const NAMES[BIKE_SEARCH_GRAD_NSTATUS] = {
        "ok", "no_interval", "end", "row", "mapping", "failed"};

    return ((status >= 0) && (status < BIKE_SEARCH_GRAD_NSTATUS))
               ? NAMES[status]
               : "unknown";
}

/* The row of the SET stage that is on (NULL: the scorer's set). */
static const bike_search_constraint_def *set_row(const bike_search_config *cfg)
{
    size_t i;

    for (i = 0; i < NCONSTRAINTS; i++) {
        if ((CONSTRAINTS[i].stage == BIKE_SSTAGE_SET) &&
            bike_search_constraint_on(&CONSTRAINTS[i], cfg)) {
            return &CONSTRAINTS[i];
        }
    }
    return NULL;
}

/* d end / dx_j of an end of the chosen interval; 0 for an end that does
 * not move (the range's).  Returns 0 when it has no derivative. */
static int end_grad(const bike_sens_end *e, const bike_quant_jac *jac,
                    double out[BIKE_SEARCH_MAX_VARS])
{
    size_t j;

    if ((e->status == BIKE_SENS_RANGE) || (e->status == BIKE_SENS_UNBOUNDED)) {
        for (j = 0; j < jac->nvars; j++) {
            out[j] = 0.0;
        }
        return 1;
    }
    if (e->status != BIKE_SENS_OK) {
        return 0;
    }
    bike_sens_end_vars(e, jac, out);
    for (j = 0; j < jac->nvars; j++) {
        if (!isfinite(out[j])) {
            return 0;
        }
    }
    return 1;
}

/* Adds the slacks of one row: w * d max(0, -s_k) / dx into acc (NULL:
 * none), each slack into g's list.  0 when the row has no slacks but is
 * violated (viol > 0). */
static int row_slacks(bike_search_slack_fn fn, const char *name,
                      int objective, const bike_search_cand *c,
                      const bike_interval *iv, const bike_search_dcand *d,
                      const bike_search_dcand *dsig, double viol, double w,
                      double *acc, bike_search_grad *g)
{
    double s[BIKE_SEARCH_MAX_SLACKS];
    double ds[BIKE_SEARCH_MAX_SLACKS][BIKE_SEARCH_MAX_VARS];
    double dss[BIKE_SEARCH_MAX_SLACKS][BIKE_SEARCH_MAX_VARS];
    size_t n, k, j;

    if (fn == NULL) {
        return !(viol > 0.0);
    }
    if (dsig != NULL) {
        /* sigma as a variable of its own: it moves the ends only */
        (void)fn(c, iv, dsig, s, dss);
    }
    n = fn(c, iv, d, s, ds);
    for (k = 0; k < n; k++) {
        if (s[k] < 0.0) {
            for (j = 0; (acc != NULL) && (j < d->nvars); j++) {
                acc[j] -= w * ds[k][j];
            }
        }
        if (g->nslack < BIKE_SEARCH_MAX_GRAD_SLACKS) {
            bike_search_slack *sl = &g->slack[g->nslack++];
            sl->row = name;
            sl->objective = objective;
            sl->k = k;
            sl->s = s[k];
            sl->dsigma = (dsig != NULL) ? dss[k][0] : nan("");
            memcpy(sl->ds, ds[k], d->nvars * sizeof(double));
        }
    }
    return 1;
}

int bike_search_score_grad(const bike_search_config *cfg, bike_eig_ws *ws,
                           const double x[], bike_search_eval *ev,
                           bike_search_grad *g)
{
    const bike_search_constraint_def *srow;
    const bike_search_objective_def *obj;
    static const bike_quant_jac NOJAC; /* zeros: sigma moves no parameter */
    bike_search_dcand d, dsg, *dsig = NULL;
    bike_stable_set one;
    bike_quant_jac jac;
    bike_sens sens;
    scored sc;
    double sigma = 0.0, W = BIKE_SEARCH_VIOLATION_WEIGHT;
    size_t i, j, n = cfg->nvars;
    int ok = 1;

    g->status = BIKE_SEARCH_GRAD_OK;
    g->nslack = 0;
    g->dsigma[0] = nan("");
    g->dsigma[1] = nan("");
    for (j = 0; j < n; j++) {
        g->score[j] = 0.0;
        g->value[j] = nan("");
        g->dlo[j] = nan("");
        g->dhi[j] = nan("");
    }
    score_full(cfg, ws, x, ev, &sc);
    if (sc.gate) {
        /* BIKE_SEARCH_PENALTY_UNREAL + sum |x_j - x0_j| / r_j */
        double x0[BIKE_SEARCH_MAX_VARS];
        bike_search_base_values(cfg, x0);
        for (j = 0; j < n; j++) {
            double r = cfg->var[j].hi - cfg->var[j].lo;
            g->score[j] = (r > 0.0) ? ((x[j] > x0[j]) - (x[j] < x0[j])) / r
                                    : 0.0;
        }
        return BIKE_OK;
    }
    if (sc.failed) {
        g->status = BIKE_SEARCH_GRAD_FAILED;
        return BIKE_OK;
    }
    if (!sc.k.found) {
        g->status = BIKE_SEARCH_GRAD_NO_INTERVAL;
        return BIKE_OK;
    }
    bike_search_jacobian(cfg, x, &jac);
    for (j = 0; j < n; j++) {
        if (!jac.ok[j]) {
            g->status = BIKE_SEARCH_GRAD_MAPPING;
            return BIKE_OK;
        }
    }
    srow = set_row(cfg);
    if ((srow != NULL) && (strcmp(srow->name, "sigma") != 0)) {
        g->status = BIKE_SEARCH_GRAD_ROW;
        return BIKE_OK;
    }
    if (srow != NULL) {
        sigma = cfg->sigma;
    }
    /* The chosen interval's ends, alone in a set. */
    one.n = 1;
    one.iv[0] = sc.k.iv;
    if (bike_sens_margin_of_set(&sc.p, sigma, &one, &sens, NULL) != BIKE_OK) {
        g->status = BIKE_SEARCH_GRAD_FAILED;
        return BIKE_OK;
    }
    d.nvars = n;
    d.jac = &jac;
    if (!end_grad(&sens.end[0], &jac, d.dlo) ||
        !end_grad(&sens.end[1], &jac, d.dhi)) {
        g->status = BIKE_SEARCH_GRAD_END;
        return BIKE_OK;
    }
    memcpy(g->dlo, d.dlo, n * sizeof(double));
    memcpy(g->dhi, d.dhi, n * sizeof(double));
    if (sigma > 0.0) {
        double dv[2];
        if (bike_sens_dsigma(&sc.p, &sens, dv) == BIKE_OK) {
            g->dsigma[0] = (sens.end[0].status == BIKE_SENS_OK) ? dv[0] : 0.0;
            g->dsigma[1] = (sens.end[1].status == BIKE_SENS_OK) ? dv[1] : 0.0;
            if (isfinite(g->dsigma[0]) && isfinite(g->dsigma[1])) {
                dsg.nvars = 1;
                dsg.jac = &NOJAC;
                dsg.dlo[0] = g->dsigma[0];
                dsg.dhi[0] = g->dsigma[1];
                dsig = &dsg;
            }
        }
    }
    obj = sc.k.obj;
    if (obj->value_grad == NULL) {
        g->status = BIKE_SEARCH_GRAD_ROW;
        return BIKE_OK;
    }
    obj->value_grad(&sc.c, &sc.k.iv, &d, g->value);
    memcpy(g->score, g->value, n * sizeof(double));
    {
        /* the objective's own gap, then the interval rows' shortfalls */
        double vgap = 0.0, gv;
        obj->interval(&sc.c, &sc.k.iv, &gv, &vgap);
        ok = row_slacks(obj->slacks, obj->name, 1, &sc.c, &sc.k.iv, &d, dsig,
                        vgap, W, g->score, g);
    }
    for (i = 0; ok && (i < sc.k.nrows); i++) {
        const bike_search_constraint_def *r = sc.k.rows[i];
        ok = row_slacks(r->slacks, r->name, 0, &sc.c, &sc.k.iv, &d, dsig,
                        r->violation(&sc.c, &sc.k.iv), W, g->score, g);
    }
    for (i = 0; ok && (i < NCONSTRAINTS); i++) {
        const bike_search_constraint_def *r = &CONSTRAINTS[i];
        if (((r->stage != BIKE_SSTAGE_DESIGN) &&
             (r->stage != BIKE_SSTAGE_CHOSEN)) ||
            !bike_search_constraint_on(r, cfg)) {
            continue;
        }
        /* the clamped total (fmin(viol, 1e6)) no longer moves */
        ok = row_slacks(r->slacks, r->name, 0, &sc.c, &sc.k.iv, &d, dsig,
                        r->violation(&sc.c, NULL),
                        (ev->violation < 1e6) ? W : 0.0, g->score, g);
    }
    if (!ok) {
        g->status = BIKE_SEARCH_GRAD_ROW;
    }
    return BIKE_OK;
}

/* ---- one start ---------------------------------------------------------- */

typedef struct top_item {
    double u[BIKE_SEARCH_MAX_VARS];
    double score;
    size_t start;
} top_item;

typedef struct shared {
    const bike_search_config *cfg;
    const bike_search_run_opts *opts;
    pthread_mutex_t lock;
    size_t next;       /* next start to run */
    size_t done_evals; /* progress */
    size_t budget;
    double best;
    int status;
    bike_err err;
    /* the screen */
    size_t screen_next;   /* next point to score */
    double *screen_rank;  /* [cfg->screen] rank of point i + 1 */
    size_t *screen_pick;  /* [cfg->starts] the starts' points (1-based;
                             0: none) */
} shared;

/* A slack's place among the constraints of a constrained local stage. */
typedef struct slack_id {
    const char *row;
    int objective;
    size_t k;
} slack_id;

typedef struct start_ctx {
    shared *sh;
    bike_eig_ws *ws;
    bike_search_start *st;
    size_t cap;           /* history capacity (grows as it fills) */
    size_t cap_max;       /* max_evals and NLopt's overrun */
    int oom;              /* the history could not grow */
    double best_u[BIKE_SEARCH_MAX_VARS];
    double best;          /* rank of the best candidate */
    double best_score;    /* its score */
    int best_feasible;
    size_t nhist;         /* history entries written */
    bike_search_grad *grad; /* workspace of a gradient-based local stage */
    size_t ntop;
    top_item top[BIKE_SEARCH_MAX_TOP];
    size_t since_progress;
    nlopt_opt opt;        /* the running optimizer (for the stop hook) */
    int stopped;          /* the stop hook fired */
    /* the constrained local stage: the last point scored with its
     * gradient, and the slacks' places (in the order first seen) */
    int have_last;
    double last_u[BIKE_SEARCH_MAX_VARS];
    bike_search_eval last_ev;
    size_t nids;
    slack_id ids[BIKE_SEARCH_MAX_GRAD_SLACKS];
} start_ctx;

static void to_x(const bike_search_config *cfg, const double *u, double *x)
{
    size_t i;

    for (i = 0; i < cfg->nvars; i++) {
        double t = fmin(fmax(u[i], 0.0), 1.0);
        const bike_search_var *v = &cfg->var[i];
        x[i] = (t >= 1.0) ? v->hi : v->lo + t * (v->hi - v->lo);
    }
}

static double dist_max(size_t n, const double *a, const double *b)
{
    double d = 0.0;
    size_t i;

    for (i = 0; i < n; i++) {
        d = fmax(d, fabs(a[i] - b[i]));
    }
    return d;
}

/* Keeps the best `cap` candidates that differ by more than tol. */
static void top_insert(top_item *top, size_t *ntop, size_t cap, size_t n,
                       double tol, const double *u, double score)
{
    size_t i, pos;

    for (i = 0; i < *ntop; i++) {
        if (dist_max(n, top[i].u, u) <= tol) {
            if (score < top[i].score) {
                /* Replace and move up to keep the list sorted. */
                memcpy(top[i].u, u, n * sizeof(*u));
                top[i].score = score;
                while ((i > 0) && (top[i].score < top[i - 1].score)) {
                    top_item t = top[i];
                    top[i] = top[i - 1];
                    top[i - 1] = t;
                    i--;
                }
            }
            return;
        }
    }
    if ((*ntop == cap) && !(score < top[cap - 1].score)) {
        return;
    }
    pos = (*ntop < cap) ? (*ntop)++ : cap - 1;
    while ((pos > 0) && (score < top[pos - 1].score)) {
        top[pos] = top[pos - 1];
        pos--;
    }
    memcpy(top[pos].u, u, n * sizeof(*u));
    top[pos].score = score;
}

static void report_progress(start_ctx *c, int final)
{
    shared *sh = c->sh;

    pthread_mutex_lock(&sh->lock);
    sh->done_evals += c->since_progress;
    c->since_progress = 0;
    if (c->best < sh->best) {
        sh->best = c->best;
    }
    if ((sh->opts->progress != NULL) && !final) {
        sh->opts->progress(sh->opts->progress_ctx, sh->done_evals,
                           sh->budget, sh->best);
    }
    pthread_mutex_unlock(&sh->lock);
}

/* Records one evaluation of u: the history (grown as needed: the
 * finite-difference probes of an undefined gradient can exceed the
 * budget NLopt counts), the best point, the top candidates, progress. */
static void record(start_ctx *c, unsigned n, const double *u,
                   const bike_search_eval *ev)
{
    const bike_search_config *cfg = c->sh->cfg;
    double rank;

    if ((c->st->evals >= c->cap) && (c->cap < c->cap_max)) {
        /* Grown as it fills, so that memory follows the evaluations made,
         * not the budget asked for; beyond cap_max (finite-difference
         * probes) the history is not kept. */
        size_t cap = (2 * c->cap < c->cap_max) ? 2 * c->cap : c->cap_max;
        double *h = realloc(c->st->history, cap * sizeof(*h));
        if (h == NULL) {
            c->oom = 1;
            nlopt_force_stop(c->opt);
        } else {
            c->st->history = h;
            c->cap = cap;
        }
    }
    if (c->st->evals < c->cap) {
        c->st->history[c->st->evals] = ev->score;
        c->nhist = c->st->evals + 1;
    }
    c->st->evals++;
    /* Candidates are ranked feasible first: the optimizer sees the
     * continuous score, the ranking adds the penalty to infeasible ones. */
    rank = ev->feasible ? ev->score : ev->score + BIKE_SEARCH_PENALTY;
    if (rank < c->best) {
        c->best = rank;
        c->best_score = ev->score;
        c->best_feasible = ev->feasible;
        memcpy(c->best_u, u, n * sizeof(*u));
    }
    top_insert(c->top, &c->ntop, cfg->top, n, cfg->distinct, u, rank);
    if (++c->since_progress >= BIKE_SEARCH_PROGRESS_EVERY) {
        report_progress(c, 0);
    }
}

static int stopped(start_ctx *c)
{
    if ((c->sh->opts->stop != NULL) &&
        c->sh->opts->stop(c->sh->opts->stop_ctx)) {
        c->stopped = 1;
        nlopt_force_stop(c->opt); /* also stops a running MLSL local */
        return 1;
    }
    return 0;
}

/* The gradient in unit coordinates by forward differences (backward at
 * the upper end of the unit box), each probe an evaluation of its own. */
static void fd_gradient(start_ctx *c, unsigned n, const double *u, double f,
                        double *grad)
{
    const bike_search_config *cfg = c->sh->cfg;
    double v[BIKE_SEARCH_MAX_VARS], x[BIKE_SEARCH_MAX_VARS];
    unsigned j;

    memcpy(v, u, n * sizeof(*u));
    for (j = 0; j < n; j++) {
        bike_search_eval ev;
        double h = (u[j] + BIKE_SEARCH_FD_STEP <= 1.0) ? BIKE_SEARCH_FD_STEP
                                                       : -BIKE_SEARCH_FD_STEP;
        if (stopped(c)) {
            grad[j] = 0.0;
            continue;
        }
        v[j] = u[j] + h;
        to_x(cfg, v, x);
        bike_search_score(cfg, c->ws, x, &ev);
        record(c, n, v, &ev);
        grad[j] = (ev.score - f) / h;
        v[j] = u[j];
    }
}

static double objective(unsigned n, const double *u, double *grad,
                        void *data)
{
    start_ctx *c = data;
    const bike_search_config *cfg = c->sh->cfg;
    double x[BIKE_SEARCH_MAX_VARS];
    bike_search_eval ev;
    unsigned j;

    if (stopped(c)) {
        return HUGE_VAL;
    }
    to_x(cfg, u, x);
    if (grad == NULL) {
        bike_search_score(cfg, c->ws, x, &ev);
        record(c, n, u, &ev);
        return ev.score;
    }
    /* A gradient-based local stage: the exact gradient of the score
     * (bike_search_score_grad) in unit coordinates, d/du_j = (hi_j - lo_j)
     * d/dx_j; where it does not exist, finite differences. */
    bike_search_score_grad(cfg, c->ws, x, &ev, c->grad);
    record(c, n, u, &ev);
    c->st->grad_evals++;
    if (c->grad->status == BIKE_SEARCH_GRAD_OK) {
        for (j = 0; j < n; j++) {
            grad[j] = c->grad->score[j] * (cfg->var[j].hi - cfg->var[j].lo);
        }
    } else {
        c->st->grad_fallbacks++;
        fd_gradient(c, n, u, ev.score, grad);
    }
    return ev.score;
}

/* ---- the constrained local stage ---------------------------------------- */

/* Scores u with its gradient unless it is the point scored last. */
static void score_at(start_ctx *c, unsigned n, const double *u)
{
    const bike_search_config *cfg = c->sh->cfg;
    double x[BIKE_SEARCH_MAX_VARS];

    if (c->have_last && (memcmp(u, c->last_u, n * sizeof(*u)) == 0)) {
        return;
    }
    to_x(cfg, u, x);
    bike_search_score_grad(cfg, c->ws, x, &c->last_ev, c->grad);
    record(c, n, u, &c->last_ev);
    c->st->grad_evals++;
    memcpy(c->last_u, u, n * sizeof(*u));
    c->have_last = 1;
}

static int has_grad(const start_ctx *c)
{
    return (c->grad->status == BIKE_SEARCH_GRAD_OK) &&
           isfinite(c->last_ev.value);
}

/* The objective's value and its gradient in unit coordinates; where the
 * gradient does not exist, the score and its finite differences. */
static double value_objective(unsigned n, const double *u, double *grad,
                              void *data)
{
    start_ctx *c = data;
    const bike_search_config *cfg = c->sh->cfg;
    unsigned j;

    if (stopped(c)) {
        return HUGE_VAL;
    }
    score_at(c, n, u);
    if (has_grad(c)) {
        if (grad != NULL) {
            for (j = 0; j < n; j++) {
                grad[j] = c->grad->value[j] *
                          (cfg->var[j].hi - cfg->var[j].lo);
            }
        }
        return c->last_ev.value;
    }
    if (grad != NULL) {
        double f = c->last_ev.score;
        c->st->grad_fallbacks++;
        fd_gradient(c, n, u, f, grad);
        /* the probes were scored without the gradient: u again next */
        c->have_last = 0;
        return f;
    }
    return c->last_ev.score;
}

/* The place of slack q among the constraints (appended when first seen;
 * m when they are full). */
static size_t slack_place(start_ctx *c, const bike_search_slack *q, size_t m)
{
    size_t i;

    for (i = 0; i < c->nids; i++) {
        if ((c->ids[i].objective == q->objective) && (c->ids[i].k == q->k) &&
            (strcmp(c->ids[i].row, q->row) == 0)) {
            return i;
        }
    }
    if (c->nids >= m) {
        return m;
    }
    c->ids[c->nids].row = q->row;
    c->ids[c->nids].objective = q->objective;
    c->ids[c->nids].k = q->k;
    return c->nids++;
}

/* NLopt's constraints r_i(u) <= 0: r = BIKE_SEARCH_SLACK_MARGIN - s for
 * each slack s of the point, by place; 0 (met) where there is none. */
static void slack_constraints(unsigned m, double *r, unsigned n,
                              const double *u, double *grad, void *data)
{
    start_ctx *c = data;
    const bike_search_config *cfg = c->sh->cfg;
    size_t i, q;
    unsigned j;

    for (i = 0; i < m; i++) {
        r[i] = 0.0;
    }
    if (grad != NULL) {
        memset(grad, 0, (size_t)m * n * sizeof(*grad));
    }
    if (stopped(c)) {
        return;
    }
    score_at(c, n, u);
    if (!has_grad(c)) {
        return;
    }
    for (q = 0; q < c->grad->nslack; q++) {
        const bike_search_slack *sl = &c->grad->slack[q];
        i = slack_place(c, sl, m);
        if (i >= m) {
            continue;
        }
        r[i] = BIKE_SEARCH_SLACK_MARGIN - sl->s;
        if (grad != NULL) {
            for (j = 0; j < n; j++) {
                grad[i * n + j] =
                    -sl->ds[j] * (cfg->var[j].hi - cfg->var[j].lo);
            }
        }
    }
}

/* The local optimizer of a start: the constrained form when the
 * algorithm is gradient-based and NLopt lets it take the slacks as
 * inequality constraints, else the score. */
static nlopt_opt local_opt(start_ctx *c, unsigned n, size_t budget)
{
    static const double TOL[BIKE_SEARCH_MAX_GRAD_SLACKS] = {0.0};
    const bike_search_config *cfg = c->sh->cfg;
    nlopt_opt opt = nlopt_create(nlopt_algorithm_from_string(cfg->local_alg),
                                 n);
    int constrained = 0;

    if (opt == NULL) {
        return NULL;
    }
    nlopt_set_lower_bounds1(opt, 0.0);
    nlopt_set_upper_bounds1(opt, 1.0);
    if (strncmp(cfg->local_alg, "LD_", 3) == 0) {
        constrained = (nlopt_add_inequality_mconstraint(
                           opt, BIKE_SEARCH_MAX_GRAD_SLACKS,
                           slack_constraints, c, TOL) == NLOPT_SUCCESS);
    }
    c->st->constrained = constrained;
    c->have_last = 0;
    nlopt_set_min_objective(opt, constrained ? value_objective : objective,
                            c);
    nlopt_set_maxeval(opt, (int)budget);
    nlopt_set_xtol_rel(opt, cfg->xtol_rel);
    nlopt_set_ftol_abs(opt, cfg->ftol_abs);
    return opt;
}

/* Point i (1-based) of the screen: the Halton point i shifted modulo 1 by
 * a vector drawn from the seed (a Cranley-Patterson rotation: Cranley &
 * Patterson 1976, SIAM J. Numer. Anal. 13, 904-914), so that another seed
 * screens other points of the same uniformity. */
static void screen_at(const bike_search_config *cfg, uint64_t i, double *u)
{
    size_t j;

    bike_num_halton_point(i, cfg->nvars, u);
    for (j = 0; j < cfg->nvars; j++) {
        uint64_t r = bike_num_mix64((uint64_t)cfg->seed *
                                        BIKE_NUM_GOLDEN_GAMMA +
                                    (uint64_t)(j + 1));
        u[j] += (double)(r >> 11) / 9007199254740992.0;
        if (u[j] >= 1.0) {
            u[j] -= 1.0;
        }
    }
}

/* Seed of start s: splitmix64 of the config seed and s (Steele, Lea &
 * Flood 2014), so that neighbouring seeds and starts are unrelated. */
static unsigned long start_seed(unsigned long seed, size_t s)
{
    uint64_t z = bike_num_mix64((uint64_t)seed * BIKE_NUM_GOLDEN_GAMMA +
                                (uint64_t)(s + 1) *
                                    UINT64_C(0xbf58476d1ce4e5b9));
    return (unsigned long)(z & 0xFFFFFFFFu);
}

static int run_start(start_ctx *c, size_t s)
{
    const bike_search_config *cfg = c->sh->cfg;
    const unsigned n = (unsigned)cfg->nvars;
    double u[BIKE_SEARCH_MAX_VARS], x0[BIKE_SEARCH_MAX_VARS], f;
    size_t local = 0, global, used, i;
    nlopt_opt opt = NULL, lopt = NULL;
    nlopt_algorithm ga = nlopt_algorithm_from_string(cfg->global_alg);
    int mlsl = (strncmp(cfg->global_alg, "G_MLSL", 6) == 0);
    bike_search_grad gw; /* the gradient's workspace (LD_* local) */

    c->grad = &gw;
    c->st->seed = start_seed(cfg->seed, s);
    nlopt_srand(c->st->seed);
    if (cfg->global_alg[0] == '\0') {
        local = cfg->max_evals;
    } else if (cfg->local_alg[0] != '\0') {
        local = (size_t)((double)cfg->max_evals * cfg->local_fraction);
    }
    global = cfg->max_evals - local;
    /* A start begins at its point of the screen; without one, start 0
     * at the base design and the others at random points. */
    c->st->screen_point = (c->sh->screen_pick != NULL)
                              ? c->sh->screen_pick[s]
                              : 0;
    if (c->st->screen_point > 0) {
        screen_at(cfg, c->st->screen_point, u);
    } else if (s == 0) {
        bike_search_base_values(cfg, x0);
        for (i = 0; i < n; i++) {
            double r = cfg->var[i].hi - cfg->var[i].lo;
            u[i] = (r > 0.0) ? fmin(fmax((x0[i] - cfg->var[i].lo) / r, 0.0),
                                    1.0)
                             : 0.0;
        }
    } else {
        /* NLopt's generator is internal: draw the start point with
         * splitmix64 from the start's seed (53-bit uniforms). */
        for (i = 0; i < n; i++) {
            unsigned long r = start_seed(c->st->seed, i);
            unsigned long r2 = start_seed(c->st->seed ^ 0x5bd1e995ul, i);
            u[i] = ((double)(r >> 11) * 2097152.0 + (double)(r2 >> 11)) /
                   9007199254740992.0;
        }
    }
    memcpy(c->best_u, u, n * sizeof(*u));
    c->best = HUGE_VAL;
    c->best_score = HUGE_VAL;
    c->best_feasible = 0;
    if (global == 0) {
        goto local_stage;
    }

    opt = nlopt_create(ga, n);
    if (opt == NULL) {
        return BIKE_ENOMEM;
    }
    nlopt_set_lower_bounds1(opt, 0.0);
    nlopt_set_upper_bounds1(opt, 1.0);
    nlopt_set_min_objective(opt, objective, c);
    nlopt_set_maxeval(opt, (int)global);
    c->opt = opt;
    if (mlsl) {
        lopt = nlopt_create(
            nlopt_algorithm_from_string(cfg->local_alg[0] != '\0'
                                            ? cfg->local_alg
                                            : "LN_SBPLX"),
            n);
        if (lopt == NULL) {
            nlopt_destroy(opt);
            return BIKE_ENOMEM;
        }
        nlopt_set_xtol_rel(lopt, 1e-6);
        nlopt_set_maxeval(lopt, (int)(global / 20 + 10));
        nlopt_set_local_optimizer(opt, lopt);
        nlopt_destroy(lopt);
        lopt = NULL;
    }
    c->st->global_status = (int)nlopt_optimize(opt, u, &f);
    nlopt_destroy(opt);
    c->st->global_evals = c->st->evals;

local_stage:
    /* Local refinement from the best point, restarted from the new best
     * while it still improves (restarts reset the simplex or trust region,
     * which helps on the kinks of this objective) and budget remains. */
    while ((local > 0) && !c->stopped) {
        size_t before = c->st->evals;
        double prev = c->best;
        /* The first run of a start without a global stage begins at the
         * start's point itself (nothing is scored yet). */
        if (isfinite(c->best)) {
            memcpy(u, c->best_u, n * sizeof(*u));
        }
        opt = local_opt(c, n, local);
        if (opt == NULL) {
            return BIKE_ENOMEM;
        }
        c->opt = opt;
        c->st->local_status = (int)nlopt_optimize(opt, u, &f);
        nlopt_destroy(opt);
        used = c->st->evals - before;
        local = (used < local) ? local - used : 0;
        if (!(c->best < prev - cfg->ftol_abs) || (used == 0)) {
            break;
        }
    }
    c->st->best = c->best_score;
    c->st->best_feasible = c->best_feasible;
    report_progress(c, 1);
    if (c->oom) {
        return BIKE_ENOMEM;
    }
    return c->stopped ? BIKE_EFAIL : BIKE_OK;
}

typedef struct worker_arg {
    shared *sh;
    bike_search_result *res;
    start_ctx *ctx; /* [nstarts] */
} worker_arg;

static void *worker(void *arg)
{
    worker_arg *w = arg;
    shared *sh = w->sh;
    bike_eig_ws *ws = bike_eig_ws_alloc();

    for (;;) {
        size_t s;
        int st;
        pthread_mutex_lock(&sh->lock);
        s = sh->next++;
        if (ws == NULL) {
            sh->status = BIKE_ENOMEM;
        }
        if (sh->status != BIKE_OK) {
            s = w->res->nstarts;
        }
        pthread_mutex_unlock(&sh->lock);
        if (s >= w->res->nstarts) {
            break;
        }
        w->ctx[s].ws = ws;
        st = run_start(&w->ctx[s], s);
        w->ctx[s].ws = NULL;
        if (st != BIKE_OK) {
            pthread_mutex_lock(&sh->lock);
            sh->status = st;
            pthread_mutex_unlock(&sh->lock);
        }
    }
    bike_eig_ws_free(ws);
    return NULL;
}

/* ---- the screen ---------------------------------------------------------- */

/* Points a screen worker takes at a time. */
#define SCREEN_CHUNK BIKE_SEARCH_PROGRESS_EVERY

typedef struct screen_item {
    double rank;  /* the score, + BIKE_SEARCH_PENALTY when infeasible */
    size_t i;     /* Halton index - 1 */
} screen_item;
_Static_assert(sizeof(screen_item) <= BIKE_SEARCH_SCREEN_BYTES,
               "BIKE_SEARCH_SCREEN_BYTES");

typedef struct screen_ctx {
    shared *sh;
    screen_item *item; /* [cfg->screen] */
    int stopped;       /* the stop hook fired */
} screen_ctx;

static void *screen_worker(void *arg)
{
    screen_ctx *sc = arg;
    shared *sh = sc->sh;
    const bike_search_config *cfg = sh->cfg;
    const size_t n = cfg->screen;
    bike_eig_ws *ws = bike_eig_ws_alloc();

    for (;;) {
        double u[BIKE_SEARCH_MAX_VARS], x[BIKE_SEARCH_MAX_VARS];
        double best = HUGE_VAL;
        size_t first, end, i;
        pthread_mutex_lock(&sh->lock);
        if (ws == NULL) {
            sh->status = BIKE_ENOMEM;
        }
        first = (sh->status == BIKE_OK) ? sh->screen_next : n;
        end = (first + SCREEN_CHUNK < n) ? first + SCREEN_CHUNK : n;
        sh->screen_next = end;
        pthread_mutex_unlock(&sh->lock);
        if (first >= n) {
            break;
        }
        if ((sh->opts->stop != NULL) && sh->opts->stop(sh->opts->stop_ctx)) {
            pthread_mutex_lock(&sh->lock);
            sc->stopped = 1;
            sh->status = BIKE_EFAIL;
            pthread_mutex_unlock(&sh->lock);
            break;
        }
        for (i = first; i < end; i++) {
            bike_search_eval ev;
            screen_at(cfg, (uint64_t)i + 1, u);
            to_x(cfg, u, x);
            bike_search_score(cfg, ws, x, &ev);
            sc->item[i].rank =
                ev.feasible ? ev.score : ev.score + BIKE_SEARCH_PENALTY;
            sc->item[i].i = i;
            best = fmin(best, sc->item[i].rank);
        }
        pthread_mutex_lock(&sh->lock);
        sh->done_evals += end - first;
        sh->best = fmin(sh->best, best);
        if (sh->opts->progress != NULL) {
            sh->opts->progress(sh->opts->progress_ctx, sh->done_evals,
                               sh->budget, sh->best);
        }
        pthread_mutex_unlock(&sh->lock);
    }
    bike_eig_ws_free(ws);
    return NULL;
}

static int screen_cmp(const void *a, const void *b)
{
    const screen_item *p = a, *q = b;

    if (p->rank != q->rank) {
        return (p->rank < q->rank) ? -1 : 1;
    }
    return (p->i > q->i) - (p->i < q->i);
}

/* Runs f(arg) on up to n threads (on this one when none starts). */
static void run_threads(void *(*f)(void *), void *arg, size_t n)
{
    pthread_t tid[BIKE_SEARCH_MAX_STARTS];
    size_t started = 0, i;

    for (i = 0; (i < n) && (i < BIKE_SEARCH_MAX_STARTS); i++) {
        if (pthread_create(&tid[i], NULL, f, arg) != 0) {
            break;
        }
        started++;
    }
    if (started == 0) {
        f(arg);
    }
    for (i = 0; i < started; i++) {
        pthread_join(tid[i], NULL);
    }
}

/* Scores the screen on the threads and picks the starts' points into
 * sh->screen_pick: the best in (rank, index) order, each farther than
 * cfg->distinct (max-norm, unit box) from those picked before. */
static int run_screen(shared *sh, size_t threads, bike_err *err)
{
    const bike_search_config *cfg = sh->cfg;
    const size_t n = cfg->screen, nv = cfg->nvars;
    screen_ctx sc;
    size_t i, k, npick = 0;

    sc.sh = sh;
    sc.stopped = 0;
    sc.item = malloc(n * sizeof(*sc.item));
    sh->screen_pick = calloc(cfg->starts, sizeof(*sh->screen_pick));
    if ((sc.item == NULL) || (sh->screen_pick == NULL)) {
        free(sc.item);
        return bike_err_set(err, BIKE_ENOMEM, "out of memory");
    }
    sh->screen_next = 0;
    run_threads(screen_worker, &sc, (threads < (n + SCREEN_CHUNK - 1) /
                                                   SCREEN_CHUNK)
                                        ? threads
                                        : (n + SCREEN_CHUNK - 1) /
                                              SCREEN_CHUNK);
    if (sh->status != BIKE_OK) {
        free(sc.item);
        return sc.stopped ? bike_err_set(err, BIKE_EFAIL,
                                         "the search was stopped")
                          : bike_err_set(err, sh->status,
                                         "search failed: %s",
                                         bike_strerror(sh->status));
    }
    qsort(sc.item, n, sizeof(*sc.item), screen_cmp);
    for (i = 0; (i < n) && (npick < cfg->starts); i++) {
        double u[BIKE_SEARCH_MAX_VARS], v[BIKE_SEARCH_MAX_VARS];
        int distinct = 1;
        screen_at(cfg, (uint64_t)sc.item[i].i + 1, u);
        for (k = 0; (k < npick) && distinct; k++) {
            screen_at(cfg, sh->screen_pick[k], v);
            distinct = (dist_max(nv, u, v) > cfg->distinct);
        }
        if (distinct) {
            sh->screen_pick[npick++] = sc.item[i].i + 1;
        }
    }
    free(sc.item);
    return BIKE_OK;
}

void bike_search_result_free(bike_search_result *res)
{
    size_t i;

    if (res == NULL) {
        return;
    }
    if (res->starts != NULL) {
        for (i = 0; i < res->nstarts; i++) {
            free(res->starts[i].history);
        }
    }
    free(res->starts);
    free(res);
}

int bike_search_run(const bike_search_config *cfg,
                    const bike_search_run_opts *opts,
                    bike_search_result **out, bike_err *err)
{
    bike_search_result *res = NULL;
    start_ctx *ctx = NULL;
    top_item *all = NULL;
    size_t nthreads, nall = 0, i, k;
    bike_eig_ws *ws = NULL;
    shared sh;
    worker_arg wa;
    int st;

    *out = NULL;
    memset(&sh, 0, sizeof(sh));
    st = bike_search_check_config(cfg, err);
    if (st != BIKE_OK) {
        return st;
    }
    nthreads = (opts != NULL) && (opts->threads > 0) ? opts->threads : 1;
    if (nthreads > cfg->starts) {
        nthreads = cfg->starts;
    }
    res = calloc(1, sizeof(*res));
    ctx = calloc(cfg->starts, sizeof(*ctx));
    all = calloc(cfg->starts * cfg->top, sizeof(*all));
    ws = bike_eig_ws_alloc();
    if ((res == NULL) || (ctx == NULL) || (all == NULL) || (ws == NULL)) {
        st = bike_err_set(err, BIKE_ENOMEM, "out of memory");
        goto fail;
    }
    res->nstarts = cfg->starts;
    res->starts = calloc(cfg->starts, sizeof(*res->starts));
    if (res->starts == NULL) {
        st = bike_err_set(err, BIKE_ENOMEM, "out of memory");
        goto fail;
    }
    sh.cfg = cfg;
    {
        static const bike_search_run_opts none = {1, NULL, NULL, NULL,
                                                     NULL};
        sh.opts = (opts != NULL) ? opts : &none;
    }
    sh.budget = cfg->starts * cfg->max_evals + cfg->screen;
    sh.best = HUGE_VAL;
    sh.status = BIKE_OK;
    pthread_mutex_init(&sh.lock, NULL);
    if (cfg->screen > 0) {
        st = run_screen(&sh, (opts != NULL) && (opts->threads > 0)
                                 ? opts->threads
                                 : 1,
                        err);
        if (st != BIKE_OK) {
            pthread_mutex_destroy(&sh.lock);
            goto fail;
        }
        res->screen = cfg->screen;
    }
    for (i = 0; i < cfg->starts; i++) {
        /* NLopt may overrun maxeval by a few (initial simplex, MLSL). */
        ctx[i].cap_max = cfg->max_evals + 64;
        ctx[i].cap = (ctx[i].cap_max < BIKE_SEARCH_HISTORY_CHUNK)
                         ? ctx[i].cap_max
                         : BIKE_SEARCH_HISTORY_CHUNK;
        res->starts[i].history = malloc(ctx[i].cap * sizeof(double));
        if (res->starts[i].history == NULL) {
            st = bike_err_set(err, BIKE_ENOMEM, "out of memory");
            pthread_mutex_destroy(&sh.lock);
            goto fail;
        }
        ctx[i].sh = &sh;
        ctx[i].st = &res->starts[i];
    }
    wa.sh = &sh;
    wa.res = res;
    wa.ctx = ctx;
    run_threads(worker, &wa, nthreads);
    pthread_mutex_destroy(&sh.lock);
    for (i = 0; (i < cfg->starts) && (sh.status == BIKE_EFAIL); i++) {
        if (ctx[i].stopped) {
            st = bike_err_set(err, BIKE_EFAIL, "the search was stopped");
            goto fail;
        }
    }
    if (sh.status != BIKE_OK) {
        st = bike_err_set(err, sh.status, "search failed: %s",
                          bike_strerror(sh.status));
        goto fail;
    }

    /* Reduce in start order.  A history the memory could not grow for is
     * cut (its count with it). */
    res->evaluations = res->screen;
    for (i = 0; i < cfg->starts; i++) {
        if (res->starts[i].evals > ctx[i].nhist) {
            res->starts[i].evals = ctx[i].nhist;
        }
        res->evaluations += res->starts[i].evals;
        for (k = 0; k < ctx[i].ntop; k++) {
            all[nall] = ctx[i].top[k];
            all[nall].start = i;
            nall++;
        }
    }
    /* Stable insertion sort by score (ties keep start order). */
    for (i = 1; i < nall; i++) {
        top_item t = all[i];
        k = i;
        while ((k > 0) && (t.score < all[k - 1].score)) {
            all[k] = all[k - 1];
            k--;
        }
        all[k] = t;
    }
    for (i = 0; (i < nall) && (res->ntop < cfg->top); i++) {
        int distinct = 1;
        for (k = 0; k < res->ntop; k++) {
            double uk[BIKE_SEARCH_MAX_VARS];
            size_t j;
            for (j = 0; j < cfg->nvars; j++) {
                double r = cfg->var[j].hi - cfg->var[j].lo;
                uk[j] = (r > 0.0) ? (res->top[k].x[j] - cfg->var[j].lo) / r
                                  : 0.0;
            }
            if (dist_max(cfg->nvars, uk, all[i].u) <= cfg->distinct) {
                distinct = 0;
                break;
            }
        }
        if (distinct) {
            bike_search_candidate *cd = &res->top[res->ntop++];
            to_x(cfg, all[i].u, cd->x);
            bike_search_apply(cfg, cd->x, &cd->p);
            bike_search_score(cfg, ws, cd->x, &cd->ev);
            if (isfinite(cd->ev.lowest) && isnan(cd->ev.weave_freq)) {
                bike_model m;
                if (bike_model_from_params(&cd->p, &m, NULL) == BIKE_OK) {
                    cd->ev.weave_freq = weave_freq(ws, &m, cd->ev.lowest);
                }
            }
            cd->start = all[i].start;
        }
    }
    if (res->ntop > 0) {
        for (i = 0; i < cfg->nvars; i++) {
            double r = cfg->var[i].hi - cfg->var[i].lo;
            double t = res->top[0].x[i] - cfg->var[i].lo;
            res->at_lower[i] = (t <= BIKE_SEARCH_BOUND_TOL * r);
            res->at_upper[i] = (cfg->var[i].hi - res->top[0].x[i] <=
                                BIKE_SEARCH_BOUND_TOL * r);
        }
    }
    free(ctx);
    free(all);
    free(sh.screen_pick);
    bike_eig_ws_free(ws);
    *out = res;
    return BIKE_OK;
fail:
    bike_search_result_free(res);
    free(ctx);
    free(all);
    free(sh.screen_pick);
    bike_eig_ws_free(ws);
    return st;
}
