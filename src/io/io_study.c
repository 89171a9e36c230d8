/* io_study.c: strict loading of study configs (see bike_io_study.h).
 *
 * Every object is checked for duplicate and unknown keys against the keys
 * it may hold, every value for its type and range.  A sweep's or a map's
 * variables are checked as the variables of a search on the base design
 * (bike_search_check_config: the base stays realizable at each end of a
 * range); a front's levels as the search they make at both ends of the
 * range.  Messages read FILE: "KEY": rule, KEY as the config writes it
 * ("maps[0].x.range").
 */
#include "bike_io_study.h"

#include "bike_numeric.h"
#include "bike_quant.h"
#include "io_strict.h"

#include <cjson/cJSON.h>
#include <float.h>
#include <math.h>
#include <stdarg.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

/* Default points of a grid. */
#define SWEEP_POINTS 201
#define MAP_POINTS 101
#define FRONT_POINTS 10

static const char *const TOP_KEYS[] = {"name",   "description", "base",
                                       "threads", "seed",       "sweeps",
                                       "maps",   "fronts",      "atlases",
                                       NULL};
static const char *const SWEEP_KEYS[] = {"name",   "variable", "range",
                                         "points", "vmax",     NULL};
static const char *const MAP_KEYS[] = {"name", "x", "y", "vmax", NULL};
static const char *const AXIS_KEYS[] = {"variable", "range", "points", NULL};
static const char *const FRONT_KEYS[] = {"name",   "search", "goal",
                                         "range",  "points", "bound",
                                         "better", "optimizer", NULL};
static const char *const ATLAS_KEYS[] = {"name", "search",   "designs",
                                         "vmax", "bins",     "var_bins",
                                         NULL};
static const char *const FOPT_KEYS[] = {"global",   "local",
                                        "starts",   "max_evals",
                                        "local_fraction", "xtol_rel",
                                        "ftol_abs", "screen", NULL};

static const cJSON *item(const cJSON *obj, const char *name)
{
    return cJSON_GetObjectItemCaseSensitive(obj, name);
}

/* ---- grids and levels --------------------------------------------------- */

static double spaced(double lo, double hi, size_t n, size_t i)
{
    if (i + 1 >= n) {
        return hi;
    }
    return lo + (hi - lo) * ((double)i / (double)(n - 1));
}

double bike_io_study_grid_value(const bike_study_grid *g, size_t i)
{
    return spaced(g->var.lo, g->var.hi, g->points, i);
}

double bike_io_study_front_level(const bike_study_front *f, size_t i)
{
    return spaced(f->lo, f->hi, f->points, i);
}

void bike_io_study_grid_config(const bike_study_file *sf,
                               const bike_study_grid *g, size_t n,
                               bike_search_config *cfg)
{
    size_t i;

    bike_search_defaults(cfg);
    cfg->base = sf->base.p;
    bike_io_design_quant_rider(&sf->base, &cfg->rider);
    cfg->nvars = n;
    for (i = 0; i < n; i++) {
        cfg->var[i] = g[i].var;
    }
}

/* Whether a range parameter's key is in the config (its given flag). */
static int param_given(const bike_search_config *cfg,
                       const bike_search_param *p)
{
    int given = 0;

    if (p->given != BIKE_SPARAM_NOFLAG) {
        memcpy(&given, (const char *)cfg + p->given, sizeof(given));
    }
    return given;
}

int bike_io_study_front_config(const bike_study_front *f, double level,
                               bike_search_config *cfg, bike_err *err)
{
    bike_err e2;
    double v[2];

    *cfg = f->search.cfg;
    if (f->kind == BIKE_GOAL_VARIABLE) {
        bike_search_var *var = &cfg->var[f->var];
        if (f->bound == 0) {
            var->lo = level;
        } else {
            var->hi = level;
        }
        if (!(var->lo <= var->hi)) {
            return bike_err_set(err, BIKE_EINVAL,
                                "level %.17g puts the %s bound of %s beyond "
                                "its %s bound %.17g",
                                level, (f->bound == 0) ? "lower" : "upper",
                                var->name,
                                (f->bound == 0) ? "upper" : "lower",
                                (f->bound == 0) ? var->hi : var->lo);
        }
        return BIKE_OK;
    }
    bike_search_param_get(cfg, f->param, v);
    if (f->param->kind == BIKE_SPARAM_NUMBER) {
        v[0] = level;
        v[1] = level;
    } else {
        if (!param_given(cfg, f->param)) {
            /* The other end open: the rule's limit, or the largest finite
             * number. */
            v[0] = isfinite(f->param->min) ? f->param->min : -DBL_MAX;
            v[1] = isfinite(f->param->max) ? f->param->max : DBL_MAX;
        }
        v[f->bound] = level;
    }
    if (bike_search_param_check(f->param, v, &e2) != BIKE_OK) {
        return bike_err_set(err, BIKE_EINVAL, "level %.17g: %s%s", level,
                            e2.msg,
                            (v[0] > v[1]) ? " (against the other bound of "
                                            "the search's own range)"
                                          : "");
    }
    bike_search_param_set(cfg, f->param, v);
    return BIKE_OK;
}

/* ---- memory ------------------------------------------------------------- */

static const char *bytes_text(char *buf, size_t cap, double b)
{
    static const char *const UNIT[] = {"kiB", "MiB", "GiB", "TiB"};
    size_t u = 0;

    b /= 1024.0;
    while ((b >= 1024.0) && (u + 1 < sizeof(UNIT) / sizeof(UNIT[0]))) {
        b /= 1024.0;
        u++;
    }
    (void)snprintf(buf, cap, (b >= 100.0) ? "%.0f %s" : "%.3g %s", b,
                   UNIT[u]);
    return buf;
}

/* PATH: "KEY": RULE (printf-style) at the key path key of the study. */
static int memory_fail(bike_err *err, const char *path, const char *key,
                       const char *fmt, ...)
#if defined(__GNUC__)
    __attribute__((format(printf, 4, 5)))
#endif
    ;

static int memory_fail(bike_err *err, const char *path, const char *key,
                       const char *fmt, ...)
{
    bike_err_place at = {BIKE_ERR_KEY, path, key, 0, 0};
    char where[BIKE_ERR_MSG], rule[BIKE_ERR_MSG];
    va_list ap;

    va_start(ap, fmt);
    (void)vsnprintf(rule, sizeof(rule), fmt, ap);
    va_end(ap);
    (void)snprintf(where, sizeof(where), "%.400s: \"%.64s\": ", path, key);
    return bike_err_at(err, BIKE_EINVAL, &at, where, "%s", rule);
}

int bike_io_study_memory(const bike_study_file *sf, const char *path,
                         size_t threads, double *bytes, bike_err *err)
{
    char key[64], need[32], lim[32], all[32], tot[32];
    double total = 0.0, b;
    size_t i;

    bytes_text(lim, sizeof(lim), BIKE_STUDY_MAX_BYTES);
    for (i = 0; i < sf->nsweeps; i++) {
        b = (double)sf->sweep[i].x.points * BIKE_STUDY_SWEEP_POINT_BYTES;
        total += b;
        if (total > BIKE_STUDY_MAX_BYTES) {
            (void)snprintf(key, sizeof(key), "sweeps[%zu].points", i);
            return memory_fail(err, path, key,
                               "%zu points need about %s of "
                               "memory, the study %s (limit %s)",
                               sf->sweep[i].x.points,
                               bytes_text(need, sizeof(need), b),
                               bytes_text(all, sizeof(all), total), lim);
        }
    }
    for (i = 0; i < sf->nmaps; i++) {
        const bike_study_map *m = &sf->map[i];
        b = (double)m->x.points * (double)m->y.points *
            BIKE_STUDY_MAP_POINT_BYTES;
        total += b;
        if (total > BIKE_STUDY_MAX_BYTES) {
            (void)snprintf(key, sizeof(key), "maps[%zu]", i);
            return memory_fail(err, path, key,
                               "the grid of %zu x %zu points "
                               "needs about %s of memory, the study %s "
                               "(limit %s): use fewer points",
                               m->x.points, m->y.points,
                               bytes_text(need, sizeof(need), b),
                               bytes_text(all, sizeof(all), total), lim);
        }
    }
    for (i = 0; i < sf->nfronts; i++) {
        const bike_study_front *f = &sf->front[i];
        const bike_search_config *c = &f->search.cfg;
        size_t at_once = (threads < f->points) ? threads : f->points;
        double hist = (double)c->starts * ((double)c->max_evals + 64.0) *
                          (double)sizeof(double) +
                      (double)c->screen * BIKE_SEARCH_SCREEN_BYTES;
        b = (double)f->points * BIKE_STUDY_FRONT_POINT_BYTES +
            (double)at_once * hist;
        total += b;
        if (total > BIKE_STUDY_MAX_BYTES) {
            (void)snprintf(key, sizeof(key), "fronts[%zu].optimizer", i);
            return memory_fail(err, path, key,
                               "each search keeps %s of "
                               "history (starts x (max_evals + 64) x 8 "
                               "bytes, and 16 bytes a point of its "
                               "screen), %zu at once on %zu threads: %s, "
                               "the study %s (limit %s)",
                               bytes_text(need, sizeof(need), hist), at_once,
                               threads, bytes_text(all, sizeof(all), b),
                               bytes_text(all, sizeof(all), total), lim);
        }
    }
    for (i = 0; i < sf->natlases; i++) {
        /* One set of counts per thread, and rank 0's gathered copies (as
         * many as ranks: not known here, counted as two). */
        double per = bike_io_study_atlas_bytes(&sf->atlas[i]);
        b = ((double)threads + 2.0) * per;
        total += b;
        if (total > BIKE_STUDY_MAX_BYTES) {
            (void)snprintf(key, sizeof(key), "atlases[%zu].bins", i);
            return memory_fail(err, path, key,
                               "the counts take %s a thread, %s on %zu "
                               "threads, the study %s (limit %s): use fewer "
                               "bins",
                               bytes_text(need, sizeof(need), per),
                               bytes_text(all, sizeof(all), b), threads,
                               bytes_text(tot, sizeof(tot), total), lim);
        }
    }
    if (bytes != NULL) {
        *bytes = total;
    }
    return BIKE_OK;
}

double bike_io_study_atlas_bytes(const bike_study_atlas *a)
{
    /* bike_study.h: 5 totals, 4 histograms of bins + 2 cells, the speeds'
     * bins + 2 steps, and per variable bin 3 totals and 4 histograms. */
    double h = (double)a->bins + 2.0;
    double per_bin = 3.0 + 4.0 * h;

    return 8.0 * (5.0 + 4.0 * h + h +
                  (double)a->search.cfg.nvars * (double)a->var_bins *
                      per_bin);
}

/* ---- parsing ------------------------------------------------------------ */

/* "variable", "range" and "points" of obj into g. */
static int parse_grid(const bike_io_strict *s, const cJSON *obj,
                      size_t def_points, bike_study_grid *g)
{
    const cJSON *it;
    char name[64] = "";
    bike_err e2;
    int st;

    memset(g, 0, sizeof(*g));
    g->points = def_points;
    it = item(obj, "variable");
    if (it == NULL) {
        char names[256];
        return bike_io_strict_missing(s, obj, "variable",
                                      "missing key (a benchmark parameter "
                                      "or %s)",
                                      bike_quant_var_list(names,
                                                          sizeof(names)));
    }
    st = bike_io_strict_string(s, it, name, sizeof(name));
    if (st != BIKE_OK) {
        return st;
    }
    if (bike_search_var_resolve(name, &g->var, &e2) != BIKE_OK) {
        return bike_io_strict_fail(s, it, "\"%s\": %s", name, e2.msg);
    }
    it = item(obj, "range");
    if (it == NULL) {
        return bike_io_strict_missing(s, obj, "range",
                                      "missing key ([lower, upper])");
    }
    st = bike_io_strict_pair(s, it, &g->var.lo, &g->var.hi);
    if (st != BIKE_OK) {
        return st;
    }
    if (g->var.lo == g->var.hi) {
        return bike_io_strict_fail(s, it,
                                   "empty grid: the lower and the "
                                   "upper bound are equal");
    }
    {
        const bike_quant_var qv = {g->var.param, g->var.quant};
        if ((bike_quant_var_check(&qv, g->var.lo, &e2) != BIKE_OK) ||
            (bike_quant_var_check(&qv, g->var.hi, &e2) != BIKE_OK)) {
            return bike_io_strict_fail(s, it, "\"%s\": %s", name, e2.msg);
        }
    }
    it = item(obj, "points");
    st = bike_io_strict_count(s, it, 0.0, 1e15, &g->points);
    if ((st == BIKE_OK) && (g->points < 2)) {
        st = bike_io_strict_fail(s, it,
                                 "empty grid: %zu point%s (at least "
                                 "2)",
                                 g->points, (g->points == 1) ? "" : "s");
    }
    return st;
}

/* A sweep's or a map's grids as search variables on the base design; at:
 * the sweep or map, its y.variable (or NULL) and the range of each grid. */
static int check_grids(const bike_io_strict *s, const bike_study_file *f,
                       const bike_study_grid *g, size_t n,
                       const cJSON *const *at)
{
    bike_search_config *cfg = malloc(sizeof(*cfg));
    bike_err e2;
    size_t i;
    int st = BIKE_OK;

    if (cfg == NULL) {
        return bike_err_set(s->err, BIKE_ENOMEM, "out of memory");
    }
    if ((n == 2) && (strcmp(g[0].var.name, g[1].var.name) == 0)) {
        st = bike_io_strict_fail(s, at[1], "the same variable as x");
    }
    bike_io_study_grid_config(f, g, n, cfg);
    if ((st == BIKE_OK) && (bike_search_check_config(cfg, &e2) != BIKE_OK)) {
        /* A rule about a variable ("variables.c") is its grid's range's. */
        const cJSON *where = at[0];
        for (i = 0; i < n; i++) {
            char key[64];
            (void)snprintf(key, sizeof(key), "variables.%s", g[i].var.name);
            if ((e2.kind == BIKE_ERR_KEY) && (strcmp(e2.key, key) == 0)) {
                where = at[2 + i];
            }
        }
        st = bike_io_strict_fail(s, where, "%s", bike_err_rule(&e2));
    }
    free(cfg);
    return st;
}

static int parse_sweep(const bike_io_strict *s, const cJSON *obj,
                       bike_study_file *f, bike_study_sweep *w)
{
    const cJSON *at[3];
    int st = bike_io_strict_keys(s, obj, SWEEP_KEYS, NULL);

    if (st == BIKE_OK) {
        st = parse_grid(s, obj, SWEEP_POINTS, &w->x);
    }
    if (st == BIKE_OK) {
        strcpy(w->name, w->x.var.name); /* 15 characters at most */
        st = bike_io_strict_name(s, item(obj, "name"), w->name,
                                 sizeof(w->name));
    }
    w->vmax = BIKE_STUDY_VMAX;
    if (st == BIKE_OK) {
        st = bike_io_strict_number(s, item(obj, "vmax"), 1e-9,
                                   BIKE_SEARCH_MAX_VMAX, NULL, &w->vmax);
    }
    if (st == BIKE_OK) {
        at[0] = obj;
        at[1] = NULL;
        at[2] = item(obj, "range");
        st = check_grids(s, f, &w->x, 1, at);
    }
    return st;
}

static int parse_map(const bike_io_strict *s, const cJSON *obj,
                     bike_study_file *f, bike_study_map *m)
{
    const cJSON *at[4], *ax[2] = {NULL, NULL};
    int st = bike_io_strict_keys(s, obj, MAP_KEYS, NULL);
    int axis;

    for (axis = 0; (st == BIKE_OK) && (axis < 2); axis++) {
        const char *nm = (axis == 0) ? "x" : "y";
        ax[axis] = item(obj, nm);
        if (ax[axis] == NULL) {
            st = bike_io_strict_missing(s, obj, nm,
                                        "missing key ({\"variable\", "
                                        "\"range\", \"points\"})");
        } else {
            st = bike_io_strict_keys(s, ax[axis], AXIS_KEYS, NULL);
        }
        if (st == BIKE_OK) {
            st = parse_grid(s, ax[axis], MAP_POINTS,
                            (axis == 0) ? &m->x : &m->y);
        }
    }
    if (st == BIKE_OK) {
        char xn[sizeof(m->x.var.name)], yn[sizeof(m->y.var.name)];
        memcpy(xn, m->x.var.name, sizeof(xn));
        memcpy(yn, m->y.var.name, sizeof(yn));
        (void)snprintf(m->name, sizeof(m->name), "%.20s_%.20s", xn, yn);
        st = bike_io_strict_name(s, item(obj, "name"), m->name,
                                 sizeof(m->name));
    }
    m->vmax = BIKE_STUDY_VMAX;
    if (st == BIKE_OK) {
        st = bike_io_strict_number(s, item(obj, "vmax"), 1e-9,
                                   BIKE_SEARCH_MAX_VMAX, NULL, &m->vmax);
    }
    if (st == BIKE_OK) {
        bike_study_grid g[2];
        g[0] = m->x;
        g[1] = m->y;
        at[0] = obj;
        at[1] = item(ax[1], "variable");
        at[2] = item(ax[0], "range");
        at[3] = item(ax[1], "range");
        st = check_grids(s, f, g, 2, at);
    }
    return st;
}

/* The front's "optimizer": overrides of its search's settings. */
static int parse_front_opt(const bike_io_strict *s, const cJSON *obj,
                           bike_search_config *c)
{
    static const char PRE[] = "optimizer.";
    bike_err e2;
    int st = bike_io_strict_keys(s, obj, FOPT_KEYS, NULL);

    if (st == BIKE_OK) {
        st = bike_io_strict_string(s, item(obj, "global"), c->global_alg,
                                   sizeof(c->global_alg));
    }
    if (st == BIKE_OK) {
        st = bike_io_strict_string(s, item(obj, "local"), c->local_alg,
                                   sizeof(c->local_alg));
    }
    if (st == BIKE_OK) {
        st = bike_io_strict_count(s, item(obj, "starts"), 1.0,
                                  BIKE_SEARCH_MAX_STARTS, &c->starts);
    }
    if (st == BIKE_OK) {
        st = bike_io_strict_count(s, item(obj, "max_evals"), 10.0,
                                  BIKE_SEARCH_MAX_BUDGET, &c->max_evals);
    }
    if (st == BIKE_OK) {
        st = bike_io_strict_count(s, item(obj, "screen"), 0.0,
                                  BIKE_SEARCH_MAX_SCREEN, &c->screen);
    }
    if (st == BIKE_OK) {
        st = bike_io_strict_number(s, item(obj, "local_fraction"), 0.0,
                                   0.999999, NULL, &c->local_fraction);
    }
    if (st == BIKE_OK) {
        st = bike_io_strict_number(s, item(obj, "xtol_rel"), 0.0, HUGE_VAL,
                                   NULL, &c->xtol_rel);
    }
    if (st == BIKE_OK) {
        st = bike_io_strict_number(s, item(obj, "ftol_abs"), 0.0, HUGE_VAL,
                                   NULL, &c->ftol_abs);
    }
    if ((st == BIKE_OK) && (bike_search_check_config(c, &e2) != BIKE_OK)) {
        /* A rule of the search's optimizer ("optimizer.global") is about
         * the key of the same name here. */
        if ((e2.kind == BIKE_ERR_KEY) &&
            (strncmp(e2.key, PRE, sizeof(PRE) - 1) == 0)) {
            st = bike_io_strict_fail_in(s, obj, e2.key + sizeof(PRE) - 1, "%s",
                                        bike_err_rule(&e2));
        } else {
            st = bike_io_strict_fail(s, obj, "%s", e2.msg);
        }
    }
    return st;
}

/* The goal of a front: a parameter of the search's objective or of a
 * constraint row, or one of its variables. */
static int find_goal(const bike_io_strict *s, const cJSON *at,
                     bike_study_front *fr)
{
    const bike_search_config *c = &fr->search.cfg;
    const bike_search_objective_def *o = bike_search_objective_of(c);
    const bike_search_constraint_def *rows;
    char list[400];
    size_t nrows, i, k, n = 0;

    for (k = 0; (o != NULL) && (k < o->nparams); k++) {
        if (strcmp(o->params[k].key, fr->goal) == 0) {
            fr->kind = BIKE_GOAL_PARAM;
            fr->param = &o->params[k];
            return BIKE_OK;
        }
    }
    rows = bike_search_constraints(&nrows);
    for (i = 0; i < nrows; i++) {
        for (k = 0; k < rows[i].nparams; k++) {
            if (strcmp(rows[i].params[k].key, fr->goal) == 0) {
                fr->kind = BIKE_GOAL_PARAM;
                fr->param = &rows[i].params[k];
                fr->constraint = 1;
                return BIKE_OK;
            }
        }
    }
    for (i = 0; i < c->nvars; i++) {
        if (strcmp(c->var[i].name, fr->goal) == 0) {
            fr->kind = BIKE_GOAL_VARIABLE;
            fr->var = i;
            return BIKE_OK;
        }
    }
    /* Not defined: say what is. */
    list[0] = '\0';
#define ADD(...)                                                            \
    do {                                                                    \
        if (n < sizeof(list)) {                                             \
            int w_ = snprintf(list + n, sizeof(list) - n, __VA_ARGS__);     \
            n += (w_ > 0) ? (size_t)w_ : 0;                                 \
        }                                                                   \
    } while (0)
    ADD("objective:");
    for (k = 0; (o != NULL) && (k < o->nparams); k++) {
        ADD(" %s", o->params[k].key);
    }
    ADD("; constraints:");
    for (i = 0; i < nrows; i++) {
        for (k = 0; k < rows[i].nparams; k++) {
            ADD(" %s", rows[i].params[k].key);
        }
    }
    ADD("; variables:");
    for (i = 0; i < c->nvars; i++) {
        ADD(" %s", c->var[i].name);
    }
#undef ADD
    return bike_io_strict_fail(s, at,
                               "\"%s\" is not a goal of this search "
                               "(%s)",
                               fr->goal, list);
}

/* "bound" and "better" of a front whose goal is known. */
static int parse_bound(const bike_io_strict *s, const cJSON *obj,
                       bike_study_front *fr)
{
    const cJSON *it = item(obj, "bound");
    char word[16] = "";
    int ranged = (fr->kind == BIKE_GOAL_VARIABLE) ||
                 (fr->param->kind == BIKE_SPARAM_RANGE);
    int st = bike_io_strict_string(s, it, word, sizeof(word));

    if (st != BIKE_OK) {
        return st;
    }
    if (ranged && (it == NULL)) {
        return bike_io_strict_missing(s, obj, "bound",
                                      "missing key: \"lower\" or \"upper\" "
                                      "(which bound of %s the levels set)",
                                      fr->goal);
    }
    if (!ranged && (it != NULL)) {
        return bike_io_strict_fail(s, it,
                                   "%s is a number, not a range: it "
                                   "has no bound",
                                   fr->goal);
    }
    if (ranged) {
        if ((strcmp(word, "lower") != 0) && (strcmp(word, "upper") != 0)) {
            return bike_io_strict_fail(s, it,
                                       "must be \"lower\" or "
                                       "\"upper\"");
        }
        fr->bound = (strcmp(word, "upper") == 0);
    }
    fr->better = (fr->bound == 1) ? -1 : 1;
    it = item(obj, "better");
    st = bike_io_strict_string(s, it, word, sizeof(word));
    if ((st == BIKE_OK) && (it != NULL)) {
        if ((strcmp(word, "higher") != 0) && (strcmp(word, "lower") != 0)) {
            return bike_io_strict_fail(s, it,
                                       "must be \"higher\" or "
                                       "\"lower\" (which way the goal "
                                       "is harder)");
        }
        fr->better = (strcmp(word, "higher") == 0) ? 1 : -1;
    }
    return st;
}

/* obj's "search": the path of a search config, resolved against the
 * study config's folder into path and loaded into sf; a missing key's
 * message ends "(path of a search " what. */
static int load_search_key(const bike_io_strict *s, const cJSON *obj,
                           const char *what, char *path, size_t cap,
                           bike_search_file *sf)
{
    char rel[512] = "";
    const cJSON *it = item(obj, "search");
    bike_err e2;
    int st;

    if (it == NULL) {
        return bike_io_strict_missing(s, obj, "search",
                                      "missing key (path of a search %s",
                                      what);
    }
    st = bike_io_strict_string(s, it, rel, sizeof(rel));
    if (st != BIKE_OK) {
        return st;
    }
    if (bike_io_resolve(s->path, rel, path, cap) != 0) {
        return bike_io_strict_fail(s, it, "path too long");
    }
    if (bike_io_load_search(path, sf, &e2) != BIKE_OK) {
        return bike_io_strict_fail(s, it, "%s", e2.msg);
    }
    return BIKE_OK;
}

static int parse_front(const bike_io_strict *s, const cJSON *obj,
                       const bike_study_file *f, bike_study_front *fr)
{
    const cJSON *it, *range;
    bike_search_config *cfg = NULL;
    bike_err e2;
    size_t e;
    int st = bike_io_strict_keys(s, obj, FRONT_KEYS, NULL);

    if (st != BIKE_OK) {
        return st;
    }
    st = load_search_key(s, obj, "config)", fr->search_path,
                         sizeof(fr->search_path), &fr->search);
    if (st != BIKE_OK) {
        return st;
    }
    if (f->has_seed) {
        fr->search.cfg.seed = f->seed;
    }
    it = item(obj, "optimizer");
    if (it != NULL) {
        st = parse_front_opt(s, it, &fr->search.cfg);
        if (st != BIKE_OK) {
            return st;
        }
    }
    it = item(obj, "goal");
    if (it == NULL) {
        return bike_io_strict_missing(s, obj, "goal",
                                      "missing key (what the lowest speed "
                                      "is traded against, e.g. "
                                      "cruise_speed)");
    }
    st = bike_io_strict_string(s, it, fr->goal, sizeof(fr->goal));
    if (st == BIKE_OK) {
        st = find_goal(s, it, fr);
    }
    if (st == BIKE_OK) {
        st = parse_bound(s, obj, fr);
    }
    if (st != BIKE_OK) {
        return st;
    }
    range = item(obj, "range");
    if (range == NULL) {
        return bike_io_strict_missing(s, obj, "range",
                                      "missing key ([lower, upper] of the "
                                      "goal's levels)");
    }
    st = bike_io_strict_pair(s, range, &fr->lo, &fr->hi);
    if (st != BIKE_OK) {
        return st;
    }
    if (fr->lo == fr->hi) {
        return bike_io_strict_fail(s, range,
                                   "empty grid: the lower and the "
                                   "upper bound are equal");
    }
    fr->points = FRONT_POINTS;
    it = item(obj, "points");
    st = bike_io_strict_count(s, it, 0.0, 1e15, &fr->points);
    if ((st == BIKE_OK) && (fr->points < 2)) {
        st = bike_io_strict_fail(s, it,
                                 "empty grid: %zu point%s (at least "
                                 "2)",
                                 fr->points, (fr->points == 1) ? "" : "s");
    }
    if ((st == BIKE_OK) && (fr->points > 100000)) {
        st = bike_io_strict_fail(s, it,
                                 "at most 100000 points (a search "
                                 "each)");
    }
    if (st == BIKE_OK) {
        (void)snprintf(fr->name, sizeof(fr->name), "%s", fr->goal);
        st = bike_io_strict_name(s, item(obj, "name"), fr->name,
                                 sizeof(fr->name));
    }
    /* Both ends of the levels make valid searches. */
    cfg = (st == BIKE_OK) ? malloc(sizeof(*cfg)) : NULL;
    if ((st == BIKE_OK) && (cfg == NULL)) {
        st = bike_err_set(s->err, BIKE_ENOMEM, "out of memory");
    }
    for (e = 0; (st == BIKE_OK) && (e < 2); e++) {
        double level = (e == 0) ? fr->lo : fr->hi;
        if (bike_io_study_front_config(fr, level, cfg, &e2) != BIKE_OK) {
            st = bike_io_strict_fail(s, range, "%s", e2.msg);
        } else if (bike_search_check_config(cfg, &e2) != BIKE_OK) {
            st = bike_io_strict_fail(s, range,
                                     "at level %.17g the search "
                                     "breaks a rule: %s",
                                     level, e2.msg);
        }
    }
    free(cfg);
    return st;
}

static int parse_atlas(const bike_io_strict *s, const cJSON *obj,
                       bike_study_atlas *a)
{
    const cJSON *it;
    int st = bike_io_strict_keys(s, obj, ATLAS_KEYS, NULL);

    if (st != BIKE_OK) {
        return st;
    }
    st = load_search_key(s, obj,
                         "config: its variables and bounds are the atlas's "
                         "box)",
                         a->search_path, sizeof(a->search_path), &a->search);
    if (st != BIKE_OK) {
        return st;
    }
    it = item(obj, "search");
    if (a->search.cfg.nvars > BIKE_NUM_HALTON_MAX_DIM) {
        return bike_io_strict_fail(s, it,
                                   "%zu variables: an atlas's Halton "
                                   "sample has at most %d",
                                   a->search.cfg.nvars,
                                   BIKE_NUM_HALTON_MAX_DIM);
    }
    it = item(obj, "designs");
    if (it == NULL) {
        return bike_io_strict_missing(s, obj, "designs",
                                      "missing key (how many designs of "
                                      "the Halton sample, e.g. 1000000)");
    }
    st = bike_io_strict_count(s, it, 1.0, BIKE_STUDY_ATLAS_MAX_DESIGNS,
                              &a->designs);
    a->vmax = BIKE_STUDY_VMAX;
    if (st == BIKE_OK) {
        st = bike_io_strict_number(s, item(obj, "vmax"), 1e-9,
                                   BIKE_SEARCH_MAX_VMAX, NULL, &a->vmax);
    }
    a->bins = BIKE_STUDY_ATLAS_BINS;
    if (st == BIKE_OK) {
        st = bike_io_strict_count(s, item(obj, "bins"), 1.0,
                                  BIKE_STUDY_ATLAS_MAX_BINS, &a->bins);
    }
    a->var_bins = BIKE_STUDY_ATLAS_VAR_BINS;
    if (st == BIKE_OK) {
        st = bike_io_strict_count(s, item(obj, "var_bins"), 1.0,
                                  BIKE_STUDY_ATLAS_MAX_VAR_BINS,
                                  &a->var_bins);
    }
    if (st == BIKE_OK) {
        /* (Through a copy: gcc 12's -Wrestrict takes the search's name,
         * in the same struct, for the destination.) */
        char base[sizeof(a->name)];
        (void)snprintf(base, sizeof(base), "%.48s", a->search.name);
        (void)snprintf(a->name, sizeof(a->name), "%s", base);
        st = bike_io_strict_name(s, item(obj, "name"), a->name,
                                 sizeof(a->name));
    }
    return st;
}

/* The array section[] of obj, each element parsed by fn. */
typedef int (*item_fn)(const bike_io_strict *s, const cJSON *obj,
                       bike_study_file *f, size_t i);

static int parse_list(const bike_io_strict *s, const cJSON *root,
                      const char *section, bike_study_file *f, size_t *n,
                      item_fn fn)
{
    const cJSON *arr = item(root, section), *e;
    int st;

    if (arr == NULL) {
        return BIKE_OK;
    }
    if (!cJSON_IsArray(arr)) {
        return bike_io_strict_fail(s, arr, "must be an array of objects");
    }
    if (cJSON_GetArraySize(arr) > BIKE_STUDY_MAX_ITEMS) {
        return bike_io_strict_fail(s, arr, "at most %d entries",
                                   BIKE_STUDY_MAX_ITEMS);
    }
    cJSON_ArrayForEach(e, arr)
    {
        st = fn(s, e, f, *n);
        if (st != BIKE_OK) {
            return st;
        }
        (*n)++;
    }
    return BIKE_OK;
}

/* A name (it names result files) used by an earlier entry: the rule at the
 * entry's "name" (given or not). */
static int duplicate_name(const bike_io_strict *s, const cJSON *obj,
                          const char *name, const char *files)
{
    return bike_io_strict_fail_in(s, obj, "name",
                                  "duplicate name \"%s\" (it names the "
                                  "files %s)",
                                  name, files);
}

static int sweep_item(const bike_io_strict *s, const cJSON *obj,
                      bike_study_file *f, size_t i)
{
    size_t j;
    int st = parse_sweep(s, obj, f, &f->sweep[i]);

    for (j = 0; (st == BIKE_OK) && (j < i); j++) {
        if (strcmp(f->sweep[j].name, f->sweep[i].name) == 0) {
            char files[64];
            (void)snprintf(files, sizeof(files), "sweep_%s.*",
                           f->sweep[i].name);
            st = duplicate_name(s, obj, f->sweep[i].name, files);
        }
    }
    return st;
}

static int map_item(const bike_io_strict *s, const cJSON *obj,
                    bike_study_file *f, size_t i)
{
    size_t j;
    int st = parse_map(s, obj, f, &f->map[i]);

    for (j = 0; (st == BIKE_OK) && (j < i); j++) {
        if (strcmp(f->map[j].name, f->map[i].name) == 0) {
            char files[80];
            (void)snprintf(files, sizeof(files), "map_%s.*", f->map[i].name);
            st = duplicate_name(s, obj, f->map[i].name, files);
        }
    }
    return st;
}

static int front_item(const bike_io_strict *s, const cJSON *obj,
                      bike_study_file *f, size_t i)
{
    size_t j;
    int st = parse_front(s, obj, f, &f->front[i]);

    for (j = 0; (st == BIKE_OK) && (j < i); j++) {
        if (strcmp(f->front[j].name, f->front[i].name) == 0) {
            char files[160];
            (void)snprintf(files, sizeof(files), "front_%s.* and fronts/%s_*",
                           f->front[i].name, f->front[i].name);
            st = duplicate_name(s, obj, f->front[i].name, files);
        }
    }
    return st;
}

static int atlas_item(const bike_io_strict *s, const cJSON *obj,
                      bike_study_file *f, size_t i)
{
    size_t j;
    int st = parse_atlas(s, obj, &f->atlas[i]);

    for (j = 0; (st == BIKE_OK) && (j < i); j++) {
        if (strcmp(f->atlas[j].name, f->atlas[i].name) == 0) {
            char files[80];
            (void)snprintf(files, sizeof(files), "atlas_%s*",
                           f->atlas[i].name);
            st = duplicate_name(s, obj, f->atlas[i].name, files);
        }
    }
    return st;
}

int bike_io_parse_study(const char *text, size_t len, const char *path,
                        bike_study_file *f, bike_err *err)
{
    bike_io_strict s = {path, err, 0, 0, NULL, 0, NULL};
    cJSON *root = NULL;
    const cJSON *it;
    char rel[512] = "";
    bike_err e2;
    size_t seed = 0;
    int st;

    memset(f, 0, sizeof(*f));
    f->threads = BIKE_SEARCH_THREADS;
    st = bike_io_strict_parse(&s, text, len, "a study config", &root);
#define TRY(x)                                                              \
    do {                                                                    \
        if ((st == BIKE_OK) && ((st = (x)) != BIKE_OK)) {                   \
            goto done;                                                      \
        }                                                                   \
    } while (0)
    TRY(bike_io_strict_keys(&s, root, TOP_KEYS, NULL));
    bike_io_default_name(path, f->name, sizeof(f->name));
    TRY(bike_io_strict_name(&s, item(root, "name"), f->name, sizeof(f->name)));
    TRY(bike_io_strict_string(&s, item(root, "description"), f->description,
                              sizeof(f->description)));
    TRY(bike_io_strict_count(&s, item(root, "threads"), 1.0,
                             BIKE_STUDY_MAX_THREADS, &f->threads));
    it = item(root, "seed");
    if (it != NULL) {
        TRY(bike_io_strict_count(&s, it, 0.0, 4294967295.0, &seed));
        f->has_seed = 1;
        f->seed = (unsigned long)seed;
    }
    it = item(root, "base");
    if (it != NULL) {
        TRY(bike_io_strict_string(&s, it, rel, sizeof(rel)));
        if (bike_io_resolve(path, rel, f->base_path, sizeof(f->base_path)) !=
            0) {
            TRY(bike_io_strict_fail(&s, it, "path too long"));
        }
        if (bike_io_load_design(f->base_path, &f->base, &e2) != BIKE_OK) {
            TRY(bike_io_strict_fail(&s, it, "%s", e2.msg));
        }
        f->has_base = 1;
    }
    if (!f->has_base &&
        ((item(root, "sweeps") != NULL) || (item(root, "maps") != NULL))) {
        TRY(bike_io_strict_missing(&s, root, "base",
                                   "missing key (the base design of the "
                                   "sweeps and maps)"));
    }
    TRY(parse_list(&s, root, "sweeps", f, &f->nsweeps, sweep_item));
    TRY(parse_list(&s, root, "maps", f, &f->nmaps, map_item));
    TRY(parse_list(&s, root, "fronts", f, &f->nfronts, front_item));
    TRY(parse_list(&s, root, "atlases", f, &f->natlases, atlas_item));
    if (f->nsweeps + f->nmaps + f->nfronts + f->natlases == 0) {
        TRY(bike_io_strict_fail_in(&s, root, "sweeps",
                                   "a study needs at least one sweep, map, "
                                   "front or atlas"));
    }
    TRY(bike_io_study_memory(f, path, f->threads, NULL, err));
#undef TRY
done:
    cJSON_Delete(root);
    return st;
}

int bike_io_load_study(const char *path, bike_study_file *f, bike_err *err)
{
    char *text;
    size_t len;
    int st = bike_io_read_file(path, &text, &len, err);

    if (st != BIKE_OK) {
        return (st == BIKE_EIO) ? BIKE_EINVAL : st;
    }
    st = bike_io_parse_study(text, len, path, f, err);
    free(text);
    return st;
}
