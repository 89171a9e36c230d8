/* winner.c: a finished search and its verified winner (see
 * bike_winner.h). */
#include "bike_winner.h"

#include "bike_model.h"
#include "bike_numeric.h"

#include <math.h>
#include <stdarg.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

/* The exact stable set of p over [0, inf) (what `eig` reports). */
static int exact_set(const bike_params *p, bike_stable_set *s, bike_err *err)
{
    bike_model m;
    int st = bike_model_from_params(p, &m, err);

    if (st == BIKE_OK) {
        st = bike_eig_stable_exact(&m, 0.0, HUGE_VAL, s, err);
    }
    return st;
}

/* The exact stable set of p closed by law (NULL: p alone). */
static int law_set(const bike_params *p, const bike_lin_law *law,
                   bike_stable_set *s, bike_err *err)
{
    bike_model m;
    bike_lin *L;
    bike_lin_ws *ws;
    int st;

    if (law == NULL) {
        return exact_set(p, s, err);
    }
    st = bike_model_from_params(p, &m, err);
    if (st != BIKE_OK) {
        return st;
    }
    L = malloc(2 * sizeof(*L));
    ws = bike_lin_ws_alloc();
    if ((L == NULL) || (ws == NULL)) {
        st = bike_err_set(err, BIKE_ENOMEM, "out of memory");
    }
    if (st == BIKE_OK) {
        st = bike_lin_from_whipple(&m, &L[0], err);
    }
    if (st == BIKE_OK) {
        st = bike_lin_closed(&L[0], law, &L[1], err);
    }
    if (st == BIKE_OK) {
        st = bike_lin_stable(ws, &L[1], 0.0, HUGE_VAL, s, NULL, err);
    }
    bike_lin_ws_free(ws);
    free(L);
    return st;
}

static int grid(const bike_params *p, bike_speeds_grid *g, bike_err *err)
{
    bike_model m;
    int st = bike_model_from_params(p, &m, err);

    if (st == BIKE_OK) {
        st = bike_speeds_grid_run(&m, 0.0, BIKE_WINNER_PLOT_VMAX,
                                  BIKE_WINNER_PLOT_POINTS, g, err);
    }
    return st;
}

/* The base design file scored as the search scores a candidate: the
 * config without variables is the base design itself (its variables'
 * base values applied would not always be: kR sets IRxx = IRyy / 2).
 * The weave frequency at its lowest stable speed is included:
 * bike_search_score computes it when the config bounds it, and an
 * unreachable bound asks for it without adding a constraint. */
static int base_eval(const bike_search_file *sf, const double x[],
                     bike_search_eval *ev, bike_err *err)
{
    bike_search_config cfg = sf->cfg;
    bike_eig_ws *ws = bike_eig_ws_alloc();

    if (ws == NULL) {
        return bike_err_set(err, BIKE_ENOMEM, "out of memory");
    }
    cfg.nvars = 0;
    if (!(cfg.max_weave_freq > 0.0)) {
        cfg.max_weave_freq = HUGE_VAL;
    }
    (void)bike_search_score(&cfg, ws, x, ev);
    bike_eig_ws_free(ws);
    return BIKE_OK;
}

/* The winner's "rider": the base's (its fit is the base bicycle's and
 * is not carried; a measured base's rule with it), scaled as rider_mass and rider_height of the winner
 * scaled it in B (bike_quant_rider_at). */
static void best_rider(const bike_search_file *sf,
                       const bike_search_result *r, bike_design *best)
{
    const bike_search_config *cfg = &sf->cfg;
    bike_quant_rider q;
    double sm, sh;

    best->rider = sf->base.rider;
    /* The rider described: the bicycle without it is the base's frame,
     * which a measured base's rule accepts (within its measurement
     * tolerance) and the strict one may not. */
    if (best->rider.kind != BIKE_DESIGN_NO_RIDER_KEY) {
        best->measured = sf->base.measured;
        best->allow_unphysical = sf->base.allow_unphysical;
    }
    if (cfg->rider.has) {
        bike_search_rider_at(cfg, r->top[0].x, &q, &sm, &sh);
        if ((sm != 1.0) || (sh != 1.0)) {
            bike_io_rider_scale(&best->rider, sm, sh, cfg->rider.ox,
                                cfg->rider.oz);
            (void)snprintf(best->rider.source, sizeof(best->rider.source),
                           "%.380s; scaled by the search to %.4g kg (x "
                           "%.6g) and lengths x %.6g about the bottom "
                           "bracket",
                           sf->base.rider.source, best->rider.mass, sm, sh);
        }
    }
    /* Variables of the rear frame (mB, xB, ..., with a ridden base) move
     * B as a whole: where the rider can no longer be taken out of it as a
     * bicycle, the winner's B holds a rider lumped in, said with the
     * base's name for it; a rider apart that no longer makes a bicycle
     * with it is dropped. */
    if ((best->rider.kind == BIKE_DESIGN_RIDER_APART) &&
        (bike_io_design_rider_pair(best, NULL) != BIKE_OK)) {
        memset(&best->rider, 0, sizeof(best->rider)); /* no pair left */
    }
    if ((best->rider.kind == BIKE_DESIGN_RIDER_IN) &&
        (bike_io_design_rider_pair(best, NULL) != BIKE_OK)) {
        bike_design_rider lumped;
        memset(&lumped, 0, sizeof(lumped));
        lumped.kind = BIKE_DESIGN_RIDER_LUMPED;
        (void)snprintf(lumped.name, sizeof(lumped.name), "%s",
                       best->rider.name);
        (void)snprintf(lumped.source, sizeof(lumped.source),
                       "%.300s; lumped by the search: the winner's rear "
                       "frame parameters no longer come apart into the "
                       "bicycle and this rider",
                       best->rider.source);
        best->rider = lumped;
    }
}

/* The winner as a design file: its name, description and source. */
static void best_design(const bike_search_file *sf, const char *cfg_path,
                        const bike_search_result *r, bike_design *best)
{
    const bike_search_objective_def *o = bike_search_objective_of(&sf->cfg);

    memset(best, 0, sizeof(*best));
    best->p = r->top[0].p;
    best_rider(sf, r, best);
    (void)snprintf(best->name, sizeof(best->name), "%.100s_best", sf->name);
    (void)snprintf(best->description, sizeof(best->description),
                   "Winner of the design search %.100s (objective %s)",
                   sf->name, (o != NULL) ? o->name : "unknown");
    (void)snprintf(best->source, sizeof(best->source),
                   "bikedesign search %.300s, seed %lu, base %.100s",
                   cfg_path, sf->cfg.seed, sf->base.name);
}

/* The margin set of p with sigma over [0, inf). */
static int margin_set(const bike_params *p, double sigma, bike_stable_set *s,
                      bike_err *err)
{
    bike_model m;
    int st = bike_model_from_params(p, &m, err);

    if (st == BIKE_OK) {
        st = bike_eig_stable_exact_margin(&m, sigma, 0.0, HUGE_VAL, s, err);
    }
    return st;
}

/* Bisection side of the largest margin: the margin set is not empty. */
typedef struct margin_ctx {
    const bike_model *m;
    bike_stable_set set; /* the last non-empty one */
} margin_ctx;

static int margin_side(double sigma, void *ctx, int *side)
{
    margin_ctx *c = ctx;
    bike_stable_set s;
    int st = bike_eig_stable_exact_margin(c->m, sigma, 0.0, HUGE_VAL, &s,
                                          NULL);

    *side = (st == BIKE_OK) && (s.n > 0);
    if (*side) {
        c->set = s;
    }
    return st;
}

/* The largest margin the design reaches and where: the supremum of the
 * sigma whose exact margin set is not empty (bisected to 1e-9 1/s; the set
 * then is a sliver around the speed of the best decay). */
static void best_margin(const bike_params *p, double *sigma, double *speed)
{
    static const bike_num_tol TOL = {1e-9, 0.0, 0};
    bike_model m;
    margin_ctx c;
    double lo = 0.0, hi = 1.0;
    int side = 0, k;

    *sigma = 0.0;
    *speed = nan("");
    if (bike_model_from_params(p, &m, NULL) != BIKE_OK) {
        return;
    }
    c.m = &m;
    if ((margin_side(0.0, &c, &side) != BIKE_OK) || !side) {
        return;
    }
    for (k = 0; k < 64; k++) {
        if ((margin_side(hi, &c, &side) != BIKE_OK) || !side) {
            break;
        }
        lo = hi;
        hi *= 2.0;
    }
    if (side) {
        return; /* a margin beyond 2^64 1/s: not a bicycle */
    }
    (void)margin_side(lo, &c, &side);
    (void)bike_num_bisect(margin_side, &c, 1, &lo, &hi, &TOL);
    *sigma = lo;
    *speed = isfinite(c.set.iv[0].hi)
                 ? bike_num_mid(c.set.iv[0].lo, c.set.iv[0].hi)
                 : c.set.iv[0].lo;
}

static double cruise_decay(const bike_params *p, double v, bike_eig_ws *ws)
{
    bike_model m;
    double g;

    if (!isfinite(v) || (bike_model_from_params(p, &m, NULL) != BIKE_OK) ||
        (bike_eig_max_real(ws, &m, v, &g) != BIKE_OK)) {
        return nan("");
    }
    return -g;
}

static void costs(const bike_winner *w, bike_eig_ws *ws, bike_winner_costs *c)
{
    const bike_params *d[2] = {&w->sf->base.p, &w->best.p};
    int k;

    for (k = 0; k < 2; k++) {
        const bike_params *p = d[k];
        c->mass[k] = bike_params_total_mass(p);
        c->mH[k] = p->mH;
        c->wheel_mass[k][0] = p->mR;
        c->wheel_mass[k][1] = p->mF;
        c->spin[k][0] = p->IRyy;
        c->spin[k][1] = p->IFyy;
        c->rim[k][0] = (p->mR * p->rR > 0.0)
                           ? p->IRyy / (p->mR * p->rR * p->rR)
                           : nan("");
        c->rim[k][1] = (p->mF * p->rF > 0.0)
                           ? p->IFyy / (p->mF * p->rF * p->rF)
                           : nan("");
        c->trail[k] = p->c;
        c->cruise_decay[k] =
            cruise_decay(p, bike_search_objective_speed(&w->sf->cfg), ws);
        best_margin(p, &c->sigma_max[k], &c->sigma_max_speed[k]);
    }
}

/* The goal text of row name (the rule with the config's values). */
static const char *goal_text(const bike_search_goal *g, size_t n,
                             const char *name)
{
    size_t i;

    for (i = 0; i < n; i++) {
        if (strcmp(g[i].name, name) == 0) {
            return g[i].text;
        }
    }
    return name;
}

static void add_unmet(bike_winner *w, const char *fmt, ...)
#if defined(__GNUC__)
    __attribute__((format(printf, 2, 3)))
#endif
    ;

/* One more sentence of what the winner fails (printf-style; cut at the
 * buffer's size). */
static void add_unmet(bike_winner *w, const char *fmt, ...)
{
    va_list ap;

    if (w->nunmet >= BIKE_WINNER_MAX_UNMET) {
        return;
    }
    va_start(ap, fmt);
    (void)vsnprintf(w->unmet[w->nunmet++], sizeof(w->unmet[0]), fmt, ap);
    va_end(ap);
}

/* What the infeasible best candidate fails, row by row. */
static void find_unmet(bike_winner *w)
{
    const bike_search_candidate *c = &w->r->top[0];
    const bike_search_config *cfg = &w->sf->cfg;
    const bike_search_constraint_def *rows;
    const bike_search_objective_def *obj = bike_search_objective_of(cfg);
    bike_search_goal goals[BIKE_SEARCH_MAX_GOALS];
    bike_search_eval ev = c->ev; /* the rows may fill fields of it */
    bike_search_cand cand;
    bike_interval iv;
    bike_model m;
    size_t i, n, ng;
    int have_iv = isfinite(ev.lowest), have_m;

    if (c->ev.feasible) {
        return;
    }
    ng = bike_search_goals(cfg, goals, BIKE_SEARCH_MAX_GOALS);
    if (ng > BIKE_SEARCH_MAX_GOALS) {
        ng = BIKE_SEARCH_MAX_GOALS;
    }
    have_m = (bike_model_from_params(&c->p, &m, NULL) == BIKE_OK);
    memset(&cand, 0, sizeof(cand));
    cand.cfg = cfg;
    cand.ws = bike_eig_ws_alloc();
    cand.p = &c->p;
    cand.m = have_m ? &m : NULL;
    cand.ev = &ev;
    iv.lo = ev.lowest;
    iv.hi = ev.upper;
    rows = bike_search_constraints(&n);
    for (i = 0; i < n; i++) {
        const bike_search_constraint_def *r = &rows[i];
        int needs_iv = (r->stage == BIKE_SSTAGE_INTERVAL) ||
                       (r->stage == BIKE_SSTAGE_CHOSEN);
        double v;
        if (!bike_search_constraint_on(r, cfg) || (r->violation == NULL) ||
            (needs_iv && !have_iv) ||
            ((r->stage == BIKE_SSTAGE_CHOSEN) &&
             (!have_m || (cand.ws == NULL)))) {
            continue;
        }
        v = r->violation(&cand, needs_iv ? &iv : NULL);
        if (!(v > 0.0)) {
            continue;
        }
        if (r->unmet != NULL) {
            char why[sizeof(w->unmet[0])];
            r->unmet(&cand, v, why, sizeof(why));
            add_unmet(w, "%s: %s", r->name, why);
        } else {
            add_unmet(w, "%s: %s, violated by %g", r->name,
                      goal_text(goals, ng, r->name), v);
        }
    }
    if (obj != NULL) {
        if (!have_iv) {
            add_unmet(w, "objective %s: %s: the design has no self-stable "
                         "speed interval",
                      obj->name, goal_text(goals, ng, obj->name));
        } else {
            double value, gap;
            obj->interval(&cand, &iv, &value, &gap);
            if (gap > 0.0) {
                add_unmet(w, "objective %s: %s: its stable interval [%.6g, "
                             "%.6g] m/s misses it by %.3g m/s",
                          obj->name, goal_text(goals, ng, obj->name), iv.lo,
                          iv.hi, gap);
            }
        }
    }
    bike_eig_ws_free(cand.ws);
}

int bike_winner_run(const bike_search_file *sf, const char *cfg_path,
                    const bike_search_result *r, double seconds,
                    bike_winner *w, bike_err *err)
{
    bike_model m;
    int st;

    memset(w, 0, sizeof(*w));
    w->sf = sf;
    w->cfg_path = cfg_path;
    w->r = r;
    w->seconds = seconds;
    bike_search_base_values(&sf->cfg, w->base_x);
    best_design(sf, cfg_path, r, &w->best);
    w->has_law = sf->cfg.has_law;
    if (w->has_law) {
        bike_search_law(&sf->cfg, r->top[0].x, &w->law);
    }
    st = law_set(&w->best.p, w->has_law ? &w->law : NULL, &w->best_set,
                 err);
    if (st == BIKE_OK) {
        st = law_set(&sf->base.p, w->has_law ? &sf->cfg.law : NULL,
                     &w->base_set, err);
    }
    if (st == BIKE_OK) {
        st = base_eval(sf, w->base_x, &w->base_ev, err);
    }
    if (st == BIKE_OK) {
        st = bike_model_from_params(&w->best.p, &m, err);
    }
    if (st == BIKE_OK) {
        st = bike_verify_run_law(sf, &r->top[0].ev, &w->best.p, &m,
                                 w->has_law ? &w->law : NULL, &w->best_set,
                                 &w->v, err);
    }
    if (st == BIKE_OK) {
        st = grid(&sf->base.p, &w->base_grid, err);
    }
    if (st == BIKE_OK) {
        st = grid(&w->best.p, &w->best_grid, err);
    }
    w->sigma_scored = (sf->cfg.sigma > 0.0);
    w->sigma = w->sigma_scored ? sf->cfg.sigma : BIKE_WINNER_REF_SIGMA;
    if (st == BIKE_OK) {
        st = margin_set(&w->best.p, w->sigma, &w->best_margin, err);
    }
    if (st == BIKE_OK) {
        st = margin_set(&sf->base.p, w->sigma, &w->base_margin, err);
    }
    if (st == BIKE_OK) {
        bike_eig_ws *ws = bike_eig_ws_alloc();
        if (ws == NULL) {
            return bike_err_set(err, BIKE_ENOMEM, "out of memory");
        }
        (void)bike_search_bound_prices(&sf->cfg, ws, r->top[0].x,
                                       r->at_lower, r->at_upper,
                                       &w->prices);
        costs(w, ws, &w->costs);
        bike_eig_ws_free(ws);
    }
    if (st == BIKE_OK) {
        st = bike_winner_handling_run(&w->handling, &sf->cfg, &sf->base.p,
                                      &w->best.p, err);
    }
    if (st == BIKE_OK) {
        find_unmet(w);
    }
    return st;
}

void bike_winner_free(bike_winner *w)
{
    if (w != NULL) {
        bike_verify_free(&w->v);
        bike_speeds_grid_free(&w->base_grid);
        bike_speeds_grid_free(&w->best_grid);
    }
}
