/* report_search.c: the files and report.md of `bikedesign search` (see
 * bike_report_search.h). */
#include "bike_report_search.h"

#include "bike_numeric.h"
#include "bike_report.h"
#include "bike_report_nonlinear.h"
#include "bike_report_response.h"
#include "bike_sim.h"
#include "bike_text.h"

#include <math.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

static const double RAD2DEG = 180.0 / BIKE_PI;
/* Measured and predicted rates further apart than this (relative) get a
 * note on mixed modes. */
static const double MIX_TOL = 0.2;
/* A decay rate below this [1/s] (a time constant above 50 s) is called
 * barely stable in the discussion. */
static const double SLOW_DECAY = 0.02;
/* A decay rate this small [1/s] is an end of the stable set sitting at
 * the speed (polished to the last bit it leaves ~1e-15). */
static const double NEUTRAL_DECAY = 1e-9;

/* ---- files -------------------------------------------------------------- */

static int write_history(bike_out *out, const bike_search_result *r,
                         bike_err *err)
{
    FILE *f = bike_out_fopen(out, "history.csv", err);
    size_t s, i;

    if (f == NULL) {
        return BIKE_EIO;
    }
    /* Every evaluation that improved its start's best, and each start's
     * last evaluation (the full history is kept in memory only). */
    fprintf(f, "start,evaluation,score,best\n");
    for (s = 0; s < r->nstarts; s++) {
        const bike_search_start *st = &r->starts[s];
        double best = HUGE_VAL;
        for (i = 0; i < st->evals; i++) {
            double sc = st->history[i];
            if ((sc < best) || (i + 1 == st->evals)) {
                best = fmin(best, sc);
                fprintf(f, "%zu,%zu,%.17g,%.17g\n", s, i + 1, sc, best);
            }
        }
    }
    return bike_out_fclose(out, f, "history.csv", err);
}

static int verification_files(bike_out *out, const bike_winner *w,
                              bike_err *err)
{
    const bike_verify *v = &w->v;
    size_t i;
    int st = BIKE_OK;

    for (i = 0; (i < v->nsim) && (st == BIKE_OK); i++) {
        const bike_verify_sim *s = &v->sim[i];
        char law[160];
        (void)snprintf(law, sizeof(law), "%s, %s",
                       s->r.scheduled ? "the control law" : "no control",
                       s->role);
        st = bike_report_response_files(out, s->name, w->best.name, law,
                                         bike_report_response_unstable(&s->r),
                                         &s->r, err);
    }
    for (i = 0; (i < v->ngain) && (st == BIKE_OK); i++) {
        if (!v->gain[i].self_stable) {
            st = bike_report_gain_files(out, v->gain[i].name, w->best.name,
                                        &v->gain[i].g, err);
        }
    }
    if (st == BIKE_OK) {
        st = bike_report_nl_files(out, &w->v, w->best.name, err);
    }
    return st;
}

static void series(bike_eig_series *s, const char *label,
                   const bike_speeds_grid *g, const bike_stable_set *set)
{
    s->label = label;
    bike_report_eig_table(g, &s->t);
    s->set = *set;
}

int bike_report_search_files(bike_out *out, const bike_winner *w,
                             bike_err *err)
{
    const bike_search_file *sf = w->sf;
    bike_eig_series s[2];
    bike_design both[2];
    char title[256], *text;
    int st;

    text = bike_io_design_json(&w->best);
    st = (text == NULL) ? bike_err_set(err, BIKE_ENOMEM, "out of memory")
                        : bike_out_write(out, "best.json", text, err);
    free(text);
    if ((st == BIKE_OK) && w->has_law) {
        /* The winner's law as a law file (eig/sim --control-file). */
        bike_json *o = bike_json_object(), *a;
        size_t i;
        bike_json_put_str(o, "feedback",
                          bike_rlocus_feedback_name(w->law.feedback));
        a = bike_json_put(o, "gain", bike_json_array());
        for (i = 0; i < w->law.gain.n; i++) {
            const double k[2] = {w->law.gain.v[i], w->law.gain.k[i]};
            (void)bike_json_push(a, bike_json_nums(k, 2));
        }
        if ((w->law.torque_limit > 0.0) && isfinite(w->law.torque_limit)) {
            bike_json_put_num(o, "torque_limit", w->law.torque_limit);
        }
        text = bike_json_finish(o);
        st = (text == NULL) ? bike_err_set(err, BIKE_ENOMEM, "out of memory")
                            : bike_out_write(out, "best_law.json", text, err);
        free(text);
    }
    if (st == BIKE_OK) {
        st = verification_files(out, w, err);
    }
    if (st == BIKE_OK) {
        st = write_history(out, w->r, err);
    }
    if (st == BIKE_OK) {
        series(&s[0], sf->base.name, &w->base_grid, &w->base_set);
        series(&s[1], w->best.name, &w->best_grid, &w->best_set);
        (void)snprintf(title, sizeof(title),
                       "Search %s: winner against the base design",
                       sf->name);
        st = bike_report_eig_overlay(out, "eigenvalues", title, s, 2, err);
    }
    if (st == BIKE_OK) {
        both[0] = sf->base;
        both[1] = w->best;
        (void)snprintf(title, sizeof(title), "Search %s: base and winner",
                       sf->name);
        st = bike_report_geometry_overlay(out, "geometry", title, both, 2,
                                          err);
    }
    return st;
}

/* ---- report.md: the search ---------------------------------------------- */

/* An angle cell: "0.314159 rad (18.00 deg)". */
static void angle_cell(bike_doc_table *t, double rad)
{
    bike_doc_cellf(t, "%.6g rad (%.2f deg)", rad, rad * RAD2DEG);
}

/* A value of a variable of unit unit: radians also in degrees. */
static void var_cell(bike_doc_table *t, const char *unit, double x)
{
    if (strcmp(unit, "rad") == 0) {
        bike_doc_cellf(t, "%.6g (%.2f deg)", x, x * RAD2DEG);
    } else {
        bike_doc_cellf(t, "%.6g", x);
    }
}

/* The goals of w's config (bike_search_goals), at most
 * BIKE_SEARCH_MAX_GOALS; the objective first. */
static size_t goals_of(const bike_search_config *c, bike_search_goal *g)
{
    size_t n = bike_search_goals(c, g, BIKE_SEARCH_MAX_GOALS);

    return (n < BIKE_SEARCH_MAX_GOALS) ? n : BIKE_SEARCH_MAX_GOALS;
}

/* The objective's row (every config that ran has one). */
static const bike_search_objective_def *objective(const bike_winner *w)
{
    return bike_search_objective_of(&w->sf->cfg);
}

/* ---- search --help: the rows of the two tables --------------------------- */

#define HELP_WIDTH 78

/* text wrapped at HELP_WIDTH, every line indented by indent (the first
 * from column at, where the cursor is). */
static void wrap(bike_text *b, const char *text, size_t indent, size_t at)
{
    bike_text_wrap(b, text, indent, at, HELP_WIDTH);
}

/* "  key [unit]: meaning (e.g. VALUE)" of each parameter. */
static void help_params(bike_text *b, size_t n, const bike_search_param *p)
{
    char line[512], ub[32];
    size_t k;

    for (k = 0; k < n; k++) {
        if (p[k].kind == BIKE_SPARAM_RANGE) {
            (void)snprintf(line, sizeof(line),
                           "\"%s\": [lower, upper]%s: %s (e.g. [%g, %g])",
                           p[k].key, bike_text_unit_bracket(ub, sizeof(ub),
                                                            p[k].unit),
                           p[k].meaning,
                           p[k].example[0], p[k].example[1]);
        } else {
            (void)snprintf(line, sizeof(line), "\"%s\"%s: %s (e.g. %g)",
                           p[k].key,
                           bike_text_unit_bracket(ub, sizeof(ub), p[k].unit),
                           p[k].meaning,
                           p[k].example[0]);
        }
        bike_text_add(b, "      ");
        wrap(b, line, 8, 6);
    }
}

char *bike_report_search_goals_help(void)
{
    const bike_search_objective_def *o;
    const bike_search_constraint_def *r;
    bike_text b = BIKE_TEXT_INIT;
    size_t n, i;

    o = bike_search_objectives(&n);
    bike_text_add(&b, "Objectives (\"objective\": {\"type\": NAME, "
                      "KEY: VALUE, ...}; default %s):\n",
                  o[0].name);
    for (i = 0; i < n; i++) {
        bike_text_add(&b, "  %s:", o[i].name);
        wrap(&b, o[i].text, 4, 3 + strlen(o[i].name));
        help_params(&b, o[i].nparams, o[i].params);
    }
    r = bike_search_constraints(&n);
    bike_text_add(&b, "Constraints (\"constraints\": {KEY: VALUE, "
                      "...}):\n");
    for (i = 0; i < n; i++) {
        bike_text_add(&b, "  %s%s:", r[i].name,
                      r[i].always ? " (always)" : "");
        wrap(&b, r[i].text, 4,
             3 + strlen(r[i].name) + (r[i].always ? 9 : 0));
        help_params(&b, r[i].nparams, r[i].params);
    }
    return bike_text_take(&b);
}

/* A file name as inline code, normalized (bike_text_path). */
static void path_code(bike_doc_inline *p, const char *path)
{
    bike_text b = BIKE_TEXT_INIT;

    bike_text_path(&b, path);
    bike_doc_code(p, "%s", bike_text_str(&b));
    bike_text_free(&b);
}

static void intro(bike_doc *d, const bike_winner *w)
{
    const bike_search_file *sf = w->sf;
    const bike_search_config *c = &sf->cfg;
    bike_search_goal g[BIKE_SEARCH_MAX_GOALS];
    size_t i, ng = goals_of(c, g);
    bike_doc_inline *p;

    bike_doc_heading(d, 1, "Design search: %s", sf->name);
    if (sf->description[0] != '\0') {
        bike_doc_printf(bike_doc_para(d), "%s", sf->description);
    }
    p = bike_doc_para(d);
    bike_doc_printf(p, "Config ");
    path_code(p, w->cfg_path);
    bike_doc_printf(p, ", base design ");
    path_code(p, sf->base_path);
    bike_doc_printf(p, " (%s).", sf->base.name);
    /* The goals in their rows' words: the objective, then the
     * constraints that are on. */
    for (i = 0; i < ng; i++) {
        if (g[i].objective != NULL) {
            bike_doc_printf(p, "  Objective: %s, scored with the %s stable "
                               "set.",
                            g[i].text,
                            (c->scorer == BIKE_SCORER_EXACT)
                                ? "exact (Routh-Hurwitz)"
                                : "swept");
        } else {
            int first = (i == 0) || (g[i - 1].objective != NULL);
            bike_doc_printf(p, "%s%s", first ? "  Constraints: " : ", ",
                            g[i].text);
        }
    }
    if ((ng > 0) && (g[ng - 1].objective == NULL)) {
        bike_doc_printf(p, ".");
    }
    /* The run time is in summary.json: it changes from run to run. */
    {
        bike_text t = BIKE_TEXT_INIT;
        bike_text_optimizer(&t, c);
        bike_doc_printf(bike_doc_para(d),
                        "%s, %zu starts of at most %zu evaluations each, "
                        "seed %lu: %zu evaluations in all.",
                        bike_text_str(&t),
                        c->starts, c->max_evals, c->seed,
                        w->r->evaluations);
        bike_text_free(&t);
    }
}

/* A cell of a number with fmt, or "n/a (why)" when it is not finite. */
static void num_cell(bike_doc_table *t, const char *fmt, double x,
                     const char *why)
{
    if (isfinite(x)) {
        bike_doc_cellf(t, fmt, x);
    } else {
        bike_doc_cellf(t, "n/a (%s)", why);
    }
}

/* a and b differ (two NANs do not). */
static int differs(double a, double b)
{
    return !(a == b) && !(isnan(a) && isnan(b));
}

/* What a row of sets is: the plain stable set, or the margin set. */
static void cell_set_label(bike_doc_table *t, const bike_winner *w,
                           int margin)
{
    if (!margin) {
        bike_doc_cellf(t, "self-stable speeds [m/s] (exact: every Re < 0)");
    } else {
        bike_doc_cellf(t, "margin set [m/s] (exact: every Re < -%g 1/s%s)",
                       w->sigma,
                       w->sigma_scored ? ", the set this search scores"
                                       : ", for comparison");
    }
}

static void result(bike_doc *d, const bike_winner *w)
{
    const bike_search_candidate *c = &w->r->top[0];
    const bike_search_eval *be = &w->base_ev;
    bike_text set = BIKE_TEXT_INIT;
    bike_doc_inline *p;
    bike_doc_table *t;

    bike_doc_heading(d, 2, "Result");
    p = bike_doc_para(d);
    bike_text_speed_set(&set, &w->base_set, 6, " and ", " m/s");
    if (c->ev.feasible && w->sigma_scored) {
        bike_text b = BIKE_TEXT_INIT;
        bike_doc_printf(p, "The winner (");
        bike_doc_code(p, "best.json");
        bike_doc_printf(p, ") has every mode decaying at least as fast as "
                           "e^(-%g t) (the margin set, sigma = %g 1/s: what "
                           "this search scores) from ",
                        w->sigma, w->sigma);
        bike_doc_strong(p, "%.6f m/s", c->ev.lowest);
        if (isfinite(c->ev.upper)) {
            bike_doc_printf(p, " to %.6f m/s", c->ev.upper);
        } else {
            bike_doc_printf(p, " at every higher speed");
        }
        bike_text_speed_set(&b, &w->best_set, 6, " and ", " m/s");
        bike_doc_printf(p, ".  Without a margin (every Re < 0) it is "
                           "self-stable on %s, wider, as every margin set "
                           "lies inside the stable set; ",
                        bike_text_str(&b));
        bike_text_free(&b);
        bike_doc_printf(p, "the base design: the table below.");
    } else if (c->ev.feasible) {
        bike_doc_printf(p, "The winner (");
        bike_doc_code(p, "best.json");
        bike_doc_printf(p, ") is self-stable from ");
        bike_doc_strong(p, "%.6f m/s", c->ev.lowest);
        if (isfinite(c->ev.upper)) {
            bike_doc_printf(p, " to %.6f m/s", c->ev.upper);
        } else {
            bike_doc_printf(p, " at every higher speed");
        }
        bike_doc_printf(p, "; the base design (%s) is self-stable %s%s.",
                        w->sf->base.name,
                        (w->base_set.n > 0) ? "in " : "at no speed",
                        (w->base_set.n > 0) ? bike_text_str(&set) : "");
    } else {
        bike_doc_strong(p, "No design met the objective and every "
                           "constraint.");
        bike_doc_printf(p, " The best candidate is shown (score %.6g, "
                           "infeasible).",
                        c->ev.score);
        if (w->nunmet > 0) {
            bike_doc_list *l = bike_doc_list_new(d);
            size_t k;
            bike_doc_printf(p, "  It fails:");
            for (k = 0; k < w->nunmet; k++) {
                bike_doc_printf(bike_doc_item(l), "%s", w->unmet[k]);
            }
            p = NULL;
        }
    }
    bike_text_free(&set);
    t = bike_doc_table_head(d, "-rr", "", "base", "winner",
                            (const char *)NULL);
    bike_doc_row(t);
    cell_set_label(t, w, 0);
    bike_text_cell_speed_set(t, &w->base_set, 6);
    bike_text_cell_speed_set(t, &w->best_set, 6);
    bike_doc_row(t);
    cell_set_label(t, w, 1);
    bike_text_cell_speed_set(t, &w->base_margin, 6);
    bike_text_cell_speed_set(t, &w->best_margin, 6);
    bike_doc_row(t);
    bike_doc_cellf(t, "lowest speed of the objective [m/s]");
    num_cell(t, "%.6f", be->lowest, "no stable interval that meets it");
    num_cell(t, "%.6f", c->ev.lowest, "no stable interval that meets it");
    if (differs(be->value, be->lowest) || differs(c->ev.value, c->ev.lowest)) {
        /* an objective whose value is not the lowest speed itself */
        const bike_search_objective_def *o = objective(w);
        char ub[32];
        bike_doc_row(t);
        bike_doc_cellf(t, "the objective's value, %s%s", o->value_text,
                       bike_text_unit_bracket(ub, sizeof(ub), o->unit));
        num_cell(t, "%.6f", be->value, "no stable interval that meets it");
        num_cell(t, "%.6f", c->ev.value, "no stable interval that meets it");
    }
    bike_doc_row(t);
    bike_doc_cellf(t, "weave frequency at that speed [Hz]");
    num_cell(t, "%.4f", be->weave_freq, "no such speed");
    num_cell(t, "%.4f", c->ev.weave_freq, "no such speed");
    bike_doc_row(t);
    bike_doc_cellf(t, "total mass centre x_T [m] (inside 0 < x_T < w)");
    bike_doc_cellf(t, "%.4f (w = %.4f)", be->xT, w->sf->base.p.w);
    bike_doc_cellf(t, "%.4f (w = %.4f)", c->ev.xT, c->p.w);
    bike_doc_row(t);
    bike_doc_cellf(t, "fork offset [mm]");
    bike_doc_cellf(t, "%.1f", 1000.0 * be->fork_offset);
    bike_doc_cellf(t, "%.1f", 1000.0 * c->ev.fork_offset);
    bike_doc_row(t);
    bike_doc_cellf(t, "steer axis tilt lambda");
    angle_cell(t, w->sf->base.p.lambda);
    angle_cell(t, c->p.lambda);
}

/* What the load and rider variables place: each load's box, the rider
 * scaled. */
static void held_bodies(bike_doc *d, const bike_winner *w)
{
    static const char *const WHERE[2] = {"rear frame", "front frame"};
    static const char *const KEY[2] = {"loads.box", "loads.front_box"};
    const bike_search_config *c = &w->sf->cfg;
    bike_quant_rider q;
    double box[3], sm, sh;
    int k;

    for (k = 0; k < 2; k++) {
        if (bike_search_load_box(c, k, box)) {
            bike_doc_inline *p = bike_doc_para(d);
            bike_doc_printf(p,
                            "The load added to the %s is a uniform box of "
                            "%.3g x %.3g x %.3g m (along x, y, z; ",
                            WHERE[k], box[0], box[1], box[2]);
            if (c->load_box[k][0] > 0.0) {
                bike_doc_code(p, "%s", KEY[k]);
            } else {
                bike_doc_printf(p, "the default: ");
                bike_doc_code(p, "%s", KEY[k]);
                bike_doc_printf(p, " gives another");
            }
            bike_doc_printf(p, "), joined to it by the parallel-axis "
                               "theorem.");
        }
    }
    if (!c->rider.has) {
        return;
    }
    bike_search_rider_at(c, w->r->top[0].x, &q, &sm, &sh);
    if ((sm != 1.0) || (sh != 1.0)) {
        bike_doc_inline *p = bike_doc_para(d);
        bike_doc_printf(p,
                        "The rider the rear frame holds (%s, %.4g kg) is "
                        "taken out of it and put back scaled: the winner's "
                        "rider weighs %.4g kg",
                        (w->sf->base.rider.name[0] != '\0')
                            ? w->sf->base.rider.name
                            : "unnamed",
                        c->rider.b.m, q.b.m);
        if (c->rider.has_height) {
            bike_doc_printf(p, " and is %.4g m from the ankles to the top "
                               "of the head (the base's %.4g m; every "
                               "length scaled by %.4g about the bottom "
                               "bracket)",
                            q.height, c->rider.height, sh);
        }
        bike_doc_printf(p, ", its posture the base's; best.json's ");
        bike_doc_code(p, "rider");
        bike_doc_printf(p, " is that rider.");
    }
}

static void variables(bike_doc *d, const bike_winner *w)
{
    const bike_search_config *c = &w->sf->cfg;
    const bike_search_result *r = w->r;
    bike_doc_inline *p;
    bike_doc_table *t;
    size_t i;

    bike_doc_heading(d, 3, "Variables");
    t = bike_doc_table_head(d, "--rrrr-", "variable", "unit", "lower",
                            "upper", "base", "winner", "at a bound",
                            (const char *)NULL);
    for (i = 0; i < c->nvars; i++) {
        const char *unit = bike_search_var_unit(&c->var[i]);
        bike_doc_row(t);
        bike_doc_cellf(t, "%s", c->var[i].name);
        bike_doc_cellf(t, "%s", bike_text_unit(unit));
        var_cell(t, unit, c->var[i].lo);
        var_cell(t, unit, c->var[i].hi);
        var_cell(t, unit, w->base_x[i]);
        var_cell(t, unit, r->top[0].x[i]);
        if (r->at_lower[i] || r->at_upper[i]) {
            bike_doc_strong(bike_doc_cell(t), "%s",
                            r->at_lower[i] ? "lower" : "upper");
        } else {
            bike_doc_cellf(t, "no");
        }
    }
    held_bodies(d, w);
    p = NULL;
    for (i = 0; i < c->nvars; i++) {
        if ((w->base_x[i] < c->var[i].lo) || (w->base_x[i] > c->var[i].hi)) {
            if (p == NULL) {
                p = bike_doc_para(d);
                bike_doc_printf(p, "The base design lies outside the bounds "
                                   "of ");
            } else {
                bike_doc_printf(p, ", ");
            }
            bike_doc_code(p, "%s", c->var[i].name);
        }
    }
    if (p != NULL) {
        bike_doc_printf(p, ": the search looks only inside them.");
    }
    bike_doc_printf(bike_doc_para(d),
                    "At a bound: within %g%% of the range from it.",
                    100.0 * BIKE_SEARCH_BOUND_TOL);
}

static void candidates(bike_doc *d, const bike_winner *w)
{
    const bike_search_result *r = w->r;
    int grad = (strncmp(w->sf->cfg.local_alg, "LD_", 3) == 0);
    bike_doc_table *t;
    size_t i;

    bike_doc_heading(d, 3, "Top candidates");
    if (w->sigma_scored) {
        bike_doc_printf(bike_doc_para(d),
                        "Speeds of the margin set (sigma = %g 1/s), the set "
                        "the search scores.",
                        w->sigma);
    }
    t = bike_doc_table_head(d, "rrrrr-", "rank", "start",
                            w->sigma_scored ? "lowest speed, margin set "
                                              "[m/s]"
                                            : "lowest stable speed [m/s]",
                            "upper end [m/s]", "score", "feasible",
                            (const char *)NULL);
    for (i = 0; i < r->ntop; i++) {
        const bike_search_eval *ev = &r->top[i].ev;
        bike_doc_row(t);
        bike_doc_cellf(t, "%zu", i + 1);
        bike_doc_cellf(t, "%zu", r->top[i].start);
        num_cell(t, "%.6f", ev->lowest, "none");
        if (isinf(ev->upper)) {
            bike_doc_cellf(t, "inf (stable at every higher speed)");
        } else {
            num_cell(t, "%.6f", ev->upper, "none");
        }
        bike_doc_cellf(t, "%.10g", ev->score);
        bike_doc_cellf(t, "%s", ev->feasible ? "yes" : "no");
    }
    bike_doc_printf(bike_doc_para(d),
                    "A candidate is listed when some variable differs from "
                    "that of every better candidate by more than %g%% of "
                    "its range.",
                    100.0 * w->sf->cfg.distinct);
    bike_doc_heading(d, 3, "Starts");
    bike_doc_printf(bike_doc_para(d),
                    "Each start's best candidate (candidates rank feasible "
                    "first) with its score, what the optimizer minimizes%s.",
                    grad ? "; evaluations with the exact gradient (the "
                           "local stage) and of them those where it was not "
                           "defined and finite differences stood in"
                         : "");
    if (grad) {
        t = bike_doc_table_head(d, "rrrr-rr", "start", "seed", "evaluations",
                                "best score", "feasible", "with gradient",
                                "finite differences", (const char *)NULL);
    } else {
        t = bike_doc_table_head(d, "rrrr-", "start", "seed", "evaluations",
                                "best score", "feasible", (const char *)NULL);
    }
    for (i = 0; i < r->nstarts; i++) {
        bike_doc_row(t);
        bike_doc_cellf(t, "%zu", i);
        bike_doc_cellf(t, "%lu", r->starts[i].seed);
        bike_doc_cellf(t, "%zu", r->starts[i].evals);
        bike_doc_cellf(t, "%.10g", r->starts[i].best);
        bike_doc_cellf(t, "%s", r->starts[i].best_feasible ? "yes" : "no");
        if (grad) {
            bike_doc_cellf(t, "%zu", r->starts[i].grad_evals);
            bike_doc_cellf(t, "%zu", r->starts[i].grad_fallbacks);
        }
    }
}

/* ---- report.md: prices of the binding bounds ----------------------------- */

/* What an active slack of a row requires, in the row's words. */
static void slack_words(bike_doc_inline *p, const bike_search_config *c,
                        const char *row, size_t k, int objective)
{
    char buf[256];

    bike_search_slack_words(c, row, objective, k, buf, sizeof(buf));
    bike_doc_printf(p, "%s", buf);
}

/* "the interval reaches the objective's speed" (its speed_slack): the
 * price of the speed itself (its multiplier), or NAN when that
 * requirement is not active or the objective has no speed. */
static double speed_multiplier(const bike_search_objective_def *o,
                               const bike_search_prices *pr)
{
    size_t a;

    for (a = 0; (o->speed != NULL) && (a < pr->nactive); a++) {
        if (pr->active_objective[a] && (pr->active_k[a] == o->speed_slack)) {
            return pr->multiplier[a];
        }
    }
    return nan("");
}

static void prices(bike_doc *d, const bike_winner *w)
{
    const bike_search_config *c = &w->sf->cfg;
    const bike_search_objective_def *o = objective(w);
    const bike_search_prices *pr = &w->prices;
    char head[2][64], ou[32], ub[32];
    bike_doc_inline *p;
    bike_doc_table *t;
    size_t i, a;

    bike_doc_heading(d, 3, "Price of each binding bound");
    (void)bike_text_unit_after(ou, sizeof(ou), o->unit);
    p = bike_doc_para(d);
    if (pr->status != BIKE_SEARCH_GRAD_OK) {
        bike_doc_printf(p, "No prices: the objective has no gradient at the "
                           "winner (%s).",
                        bike_search_grad_status_name(pr->status));
        return;
    }
    if (pr->n == 0) {
        bike_doc_printf(p, "The winner sits on none of its bounds: none "
                           "binds.");
        return;
    }
    bike_doc_printf(p, "How much %s, to first order, if a bound the winner "
                       "sits on were moved outward: the bound's KKT "
                       "multiplier, from the exact gradient of %s "
                       "(bike_sens) at the winner, with the requirements "
                       "that bind there",
                    o->drop_text, o->value_text);
    for (a = 0; a < pr->nactive; a++) {
        bike_doc_printf(p, "%s", (a == 0) ? " (" : "; ");
        slack_words(p, c, pr->active_row[a], pr->active_k[a],
                    pr->active_objective[a]);
        bike_doc_printf(p, ": %.4g%s per unit relaxed", pr->multiplier[a],
                        ou);
    }
    bike_doc_printf(p, "%s held.  A negative price would mean that the "
                       "bound does not bind after all.  Largest KKT "
                       "residual on the free variables: %.2g%s per range "
                       "(the gradient's scale %.3g).",
                    (pr->nactive > 0) ? ")" : "", pr->residual, ou,
                    pr->gscale);
    (void)snprintf(head[0], sizeof(head[0]), "price [%s%sper unit]",
                   bike_text_unit(o->unit), ou[0] != '\0' ? " " : "");
    (void)snprintf(head[1], sizeof(head[1]), "per 1 %% of the range%s",
                   bike_text_unit_bracket(ub, sizeof(ub), o->unit));
    t = bike_doc_table_head(d, "--r-rr", "variable", "bound", "value", "unit",
                            head[0], head[1], (const char *)NULL);
    for (i = 0; i < pr->n; i++) {
        const bike_search_price *q = &pr->p[i];
        const bike_search_var *v = &c->var[q->var];
        bike_doc_row(t);
        bike_doc_cellf(t, "%s", v->name);
        bike_doc_cellf(t, "%s", q->upper ? "upper" : "lower");
        var_cell(t, bike_search_var_unit(v), q->bound);
        bike_doc_cellf(t, "%s", bike_text_unit(bike_search_var_unit(v)));
        bike_doc_cellf(t, "%.4g", q->price);
        bike_doc_cellf(t, "%.4g", q->per_percent);
    }
}

/* ---- report.md: the winner discussed -------------------------------------- */

/* The prices by decreasing effect per 1 % of the range. */
static void price_order(const bike_search_prices *pr, size_t *order)
{
    size_t i, j;

    for (i = 0; i < pr->n; i++) {
        order[i] = i;
    }
    for (i = 1; i < pr->n; i++) {
        size_t t = order[i];
        for (j = i; (j > 0) && (pr->p[order[j - 1]].per_percent <
                                pr->p[t].per_percent);
             j--) {
            order[j] = order[j - 1];
        }
        order[j] = t;
    }
}

/* The interval of the scored set the winner's objective chose (NULL if
 * none matches). */
static const bike_interval *chosen(const bike_winner *w)
{
    const bike_stable_set *s = w->sigma_scored ? &w->best_margin
                                               : &w->best_set;
    size_t i;

    for (i = 0; i < s->n; i++) {
        if (s->iv[i].lo == w->r->top[0].ev.lowest) {
            return &s->iv[i];
        }
    }
    return NULL;
}

static const char *check_kind_words(int k)
{
    static const char *const NAMES[BIKE_CHECK_NKINDS] = {
        [BIKE_CHECK_RANGE] = "a self-stable range to verify",
        [BIKE_CHECK_LINEAR] = "the linear time responses",
        [BIKE_CHECK_GAIN] = "the stabilizing gains",
        [BIKE_CHECK_NONLINEAR] = "the nonlinear bicycle returning upright",
        [BIKE_CHECK_REQUIREMENT] = "the gains the plan asks for (requirements)",
    };

    return ((k >= 0) && (k < BIKE_CHECK_NKINDS) && (NAMES[k] != NULL))
               ? NAMES[k]
               : "a further check";
}

static void gains_text(bike_doc *d, const bike_winner *w)
{
    const bike_verify *v = &w->v;
    bike_doc_inline *p = NULL;
    size_t i, n = 0;

    for (i = 0; i < v->ngain; i++) {
        const bike_verify_gain *g = &v->gain[i];
        const char *fb = bike_rlocus_feedback_name(g->fb);
        if (g->self_stable) {
            continue;
        }
        const char *where = (g->speed < v->lo)   ? "below the stable range"
                            : (g->speed > v->hi) ? "above it"
                                                 : "outside the stable set";
        if (p == NULL) {
            p = bike_doc_para(d);
            bike_doc_strong(p, "Steering.");
            bike_doc_printf(p, " Outside its stable range a rider has to "
                               "steer: ");
        }
        bike_doc_printf(p, "%s", (n++ > 0) ? "; " : "");
        if ((g->g.outcome == BIKE_RLOCUS_CHOSEN) && g->g.have_sim) {
            bike_doc_printf(p, "at %g m/s (%s) a %s feedback of k = %.3g %s "
                               "holds it from x0 = [5 deg, -2 deg, 0, 0] "
                               "with a peak steer torque of ",
                            g->speed, where, fb, g->g.gain,
                            bike_rlocus_gain_unit(g->fb));
            bike_doc_strong(p, "%.3g N m", g->g.sim.peak_torque);
            bike_doc_printf(p, " (slowest closed-loop decay %.3f 1/s)",
                            g->g.rl.maxre);
        } else {
            bike_doc_printf(p, "at %g m/s (%s) no %s gain within the "
                               "bandwidth stabilizes it (%s)",
                            g->speed, where, fb,
                            bike_gain_outcome_text(g->g.outcome));
        }
    }
    if (p != NULL) {
        bike_doc_printf(p, ".");
    } else if (v->ngain > 0) {
        bike_doc_printf(bike_doc_para(d),
                        "At every speed of the verification's gains the "
                        "winner is self-stable: no steer torque is needed "
                        "there.");
    }
}

/* The last sentence of the discussion's checks: whether a nonlinear
 * model agrees with the linearized predictions.  nl is the nonlinear
 * check's verdict (a bike_check of its own kind, its reason saying what
 * differed), NULL while the verification has none. */
/* The nonlinear check's word on the linear predictions above: that the
 * nonlinear bicycle returns upright from the lab's x0 at the speeds
 * inside the range, with the smallest largest recovered kick, or the
 * first reason it does not. */
static void nonlinear_sentence(bike_doc_inline *p, const bike_verify *v)
{
    size_t i, at = 0;
    double least = HUGE_VAL;

    if (!v->nonlinear) {
        bike_doc_printf(p, "  These are the linearized model's predictions; "
                           "the nonlinear bicycle was not simulated.");
        return;
    }
    for (i = 0; i < v->nnl; i++) {
        if (!v->nl[i].check.passed) {
            bike_doc_printf(p, "  The nonlinear bicycle does not agree with "
                               "these linearized predictions: %s.",
                            v->nl[i].check.reason);
            return;
        }
    }
    for (i = 0; i < v->nkick; i++) {
        if (v->kick[i].winner.linear_stable &&
            (v->kick[i].winner.largest < least)) {
            least = v->kick[i].winner.largest;
            at = i;
        }
    }
    bike_doc_printf(p, "  The nonlinear Whipple bicycle agrees: from the "
                       "start x0 it returns upright%s at the %zu speed%s "
                       "checked inside the range",
                    v->has_law ? " under the control law" : "", v->nnl,
                    (v->nnl == 1) ? "" : "s");
    if (isfinite(least)) {
        bike_doc_printf(p, ", and it recovers from roll-rate kicks up to "
                           "%.3g rad/s at %.3g m/s (the smallest of the "
                           "largest recovered kicks; see The nonlinear bicycle, "
                           "under Verification)",
                        least, v->kick[at].speed);
    }
    bike_doc_printf(p, ".");
}

/* The Margins paragraph's sentences on the objective's speed (a speed
 * the chosen interval must contain, as the cruise objective's): where the
 * set ends against it and how fast the winner and the base decay there.
 * Objectives without a speed say nothing here. */
static void speed_sentences(bike_doc_inline *p, const bike_winner *w,
                            double hi)
{
    const bike_search_config *c = &w->sf->cfg;
    const bike_search_objective_def *o = objective(w);
    const bike_winner_costs *k = &w->costs;
    double v, lam, gap;

    if (o->speed == NULL) {
        return;
    }
    v = o->speed(c);
    if (isfinite(hi)) {
        gap = hi - v;
        lam = speed_multiplier(o, &w->prices);
        if (fabs(gap) <= 1e-3 * v) {
            const bike_interval *iv = chosen(w);
            bike_doc_printf(p, ", right at the %s %g m/s: the search traded "
                               "the high-speed range for the low end until "
                               "the %s end met the %s requirement",
                            o->speed_noun, v,
                            bike_bound_name((iv != NULL) ? iv->hi_kind
                                                         : BIKE_BOUND_OTHER),
                            o->speed_adj);
            if (isfinite(lam)) {
                bike_doc_printf(p, " (each 1 m/s less %s would buy %.3g "
                                   "m/s of low-speed range)",
                                o->speed_noun, lam);
            }
        } else if (gap > 0.0) {
            bike_doc_printf(p, ", %.3g m/s above the %s %g m/s", gap,
                            o->speed_noun, v);
        } else {
            bike_doc_printf(p, ", below the %s %g m/s", o->speed_noun, v);
        }
    }
    if (fabs(k->cruise_decay[1]) <= NEUTRAL_DECAY) {
        bike_doc_printf(p, ".  At the %s itself the winner is neutral (its "
                           "slowest root is zero to within %.0e 1/s: the "
                           "end of the stable set), so a lean there neither "
                           "grows nor fades to first order",
                        o->speed_noun, NEUTRAL_DECAY);
    } else {
        bike_doc_printf(p, ".  At the %s itself its slowest mode decays at "
                           "%.3g 1/s",
                        o->speed_noun, k->cruise_decay[1]);
        if ((k->cruise_decay[1] > 0.0) && (k->cruise_decay[1] < SLOW_DECAY)) {
            bike_doc_printf(p, ", barely (a time constant of %.0f s)",
                            1.0 / k->cruise_decay[1]);
        }
    }
    bike_doc_printf(p, "; the base design's decays at %.3g 1/s",
                    k->cruise_decay[0]);
    if ((k->cruise_decay[0] > 0.0) && (k->cruise_decay[0] < SLOW_DECAY)) {
        bike_doc_printf(p, " (%.0f s)", 1.0 / k->cruise_decay[0]);
    }
}

static void discussion(bike_doc *d, const bike_winner *w)
{
    const bike_search_config *c = &w->sf->cfg;
    const bike_search_objective_def *o = objective(w);
    const bike_search_candidate *win = &w->r->top[0];
    const bike_winner_costs *k = &w->costs;
    const bike_search_prices *pr = &w->prices;
    const char *setname = w->sigma_scored ? "margin set" : "stable set";
    double base_lo, lo = win->ev.lowest, hi = win->ev.upper;
    size_t order[BIKE_SEARCH_MAX_VARS], i, nbound = 0;
    bike_doc_inline *p;
    bike_text b = BIKE_TEXT_INIT;

    bike_doc_heading(d, 2, "Discussion: what the design gains and what it "
                           "costs");
    if (!win->ev.feasible) {
        bike_doc_printf(bike_doc_para(d),
                        "No feasible design was found, so there is no "
                        "winner to discuss.");
        return;
    }
    for (i = 0; i < c->nvars; i++) {
        nbound += (w->r->at_lower[i] || w->r->at_upper[i]);
    }
    /* the gain */
    base_lo = bike_eig_lowest_stable(w->sigma_scored ? &w->base_margin
                                                     : &w->base_set);
    p = bike_doc_para(d);
    bike_doc_strong(p, "Gain.");
    bike_doc_printf(p, " The winner's %s begins at %.4f m/s", setname, lo);
    if (isfinite(base_lo)) {
        /* above it when the objective is not the lowest speed */
        bike_doc_printf(p, ", %.4f m/s (%.1f %%) %s the base design's "
                           "%.4f m/s",
                        fabs(base_lo - lo),
                        100.0 * fabs(base_lo - lo) / base_lo,
                        (lo <= base_lo) ? "below" : "above", base_lo);
    } else {
        bike_doc_printf(p, "; the base design has no such speed at all");
    }
    bike_doc_printf(p, ".  It sits on %zu of its %zu bounds", nbound,
                    c->nvars);
    if ((pr->status == BIKE_SEARCH_GRAD_OK) && (pr->n > 0)) {
        double sum = 0.0;
        char ou[32];
        (void)bike_text_unit_after(ou, sizeof(ou), o->unit);
        price_order(pr, order);
        for (i = 0; i < pr->n; i++) {
            sum += pr->p[i].per_percent;
        }
        bike_doc_printf(p, "; by their prices the dearest are ");
        for (i = 0; (i < pr->n) && (i < 3); i++) {
            const bike_search_price *q = &pr->p[order[i]];
            const bike_search_var *v = &c->var[q->var];
            char vu[32];
            bike_doc_printf(p, "%s%s at its %s bound %.4g%s (%.3g%s per "
                               "1 %% of its range)",
                            (i == 0) ? "" : ((i + 1 == pr->n) || (i == 2))
                                                ? " and "
                                                : ", ",
                            v->name, q->upper ? "upper" : "lower", q->bound,
                            bike_text_unit_after(vu, sizeof(vu),
                                                 bike_search_var_unit(v)),
                            q->per_percent, ou);
        }
        bike_doc_printf(p, "; moving every binding bound out by 1 %% of its "
                           "range would %s by about %.3g%s more (first "
                           "order).",
                        o->lower_text, sum, ou);
    } else {
        bike_doc_printf(p, ".");
    }
    /* margins */
    p = bike_doc_para(d);
    bike_doc_strong(p, "Margins.");
    if (isfinite(hi)) {
        bike_doc_printf(p, " The %s ends at %.4f m/s", setname, hi);
    } else {
        bike_doc_printf(p, " The %s has no upper end: the winner does not "
                           "capsize at any higher speed",
                        setname);
    }
    speed_sentences(p, w, hi);
    bike_doc_printf(p, ".  The largest margin it reaches anywhere is "
                       "%.3g 1/s at %.3g m/s (base %.3g 1/s at %.3g m/s); ",
                    k->sigma_max[1], k->sigma_max_speed[1], k->sigma_max[0],
                    k->sigma_max_speed[0]);
    bike_text_speed_set(&b, &w->best_margin, 3, " and ", " m/s");
    bike_doc_printf(p, "with every mode decaying at least as e^(-%g t) it is "
                       "stable on %s",
                    w->sigma, bike_text_str(&b));
    bike_text_free(&b);
    bike_text_speed_set(&b, &w->base_margin, 3, " and ", " m/s");
    bike_doc_printf(p, " (base: %s, exact margin sets)", bike_text_str(&b));
    bike_text_free(&b);
    if (w->sigma_scored && isfinite(pr->dsigma)) {
        bike_doc_printf(p, "; the margin the search asks for costs %.3g m/s "
                           "of low-speed range per 0.01 1/s",
                        0.01 * pr->dsigma);
    }
    bike_doc_printf(p, ".");
    /* weight and inertia */
    p = bike_doc_para(d);
    bike_doc_strong(p, "Weight and inertia.");
    bike_doc_printf(p, " The winner weighs %.2f kg against the base's %.2f kg "
                       "(%+.2f kg).  Its wheels weigh %.2f kg (rear) and "
                       "%.2f kg (front) against %.2f and %.2f kg, with spin "
                       "inertias %.3f and %.3f kg m^2 against %.3f and %.3f "
                       "(x%.2f and x%.2f)",
                    k->mass[1], k->mass[0], k->mass[1] - k->mass[0],
                    k->wheel_mass[1][0], k->wheel_mass[1][1],
                    k->wheel_mass[0][0], k->wheel_mass[0][1], k->spin[1][0],
                    k->spin[1][1], k->spin[0][0], k->spin[0][1],
                    k->spin[1][0] / k->spin[0][0],
                    k->spin[1][1] / k->spin[0][1]);
    if (isfinite(k->rim[1][0]) && isfinite(k->rim[1][1])) {
        int heavier = (k->wheel_mass[1][0] + k->wheel_mass[1][1] >
                       k->wheel_mass[0][0] + k->wheel_mass[0][1]);
        int rim = (k->rim[1][0] > k->rim[0][0]) ||
                  (k->rim[1][1] > k->rim[0][1]);
        bike_doc_printf(p, "; I / (m r^2) is %.2f and %.2f (base %.2f and "
                           "%.2f; 0.5 a uniform disc, 1 all mass on the rim)",
                        k->rim[1][0], k->rim[1][1], k->rim[0][0],
                        k->rim[0][1]);
        if (heavier || rim) {
            bike_doc_printf(p, ": %s%s%s wheels (more spin inertia, "
                               "slower to spin up and to turn)",
                            heavier ? "heavier" : "",
                            (heavier && rim) ? ", " : "",
                            rim ? "rim-loaded" : "");
        }
    }
    bike_doc_printf(p, ".  The front assembly carries %.2f kg against %.2f kg",
                    k->mH[1], k->mH[0]);
    if (k->mH[1] > k->mH[0]) {
        bike_doc_printf(p, " (a front load of %.2f kg more, which the rider "
                           "feels in the steering)",
                        k->mH[1] - k->mH[0]);
    }
    bike_doc_printf(p, "; trail %.1f mm against %.1f mm.",
                    1e3 * k->trail[1], 1e3 * k->trail[0]);
    /* steering below the range */
    gains_text(d, w);
    bike_report_search_handling_para(d, w);
    /* agreement */
    p = bike_doc_para(d);
    bike_doc_strong(p, "Checks.");
    bike_doc_printf(p, " %s:", w->v.passed ? "Every check of the "
                                             "verification passed"
                                           : "The verification failed");
    for (i = 0; i < BIKE_CHECK_NKINDS; i++) {
        bike_doc_printf(p, "%s %s: %s", (i == 0) ? "" : ";",
                        check_kind_words((int)i),
                        bike_verify_kind_passed(&w->v, (bike_check_kind)i)
                            ? "passed"
                            : "failed (see the verification)");
    }
    bike_doc_printf(p, ".");
    /* The verification has no nonlinear check yet: when it has one, its
     * verdict goes here instead of NULL. */
    nonlinear_sentence(p, &w->v);
}

/* ---- report.md: the verification --------------------------------------- */

/* "-0.1234 ± 4.5678i, -1.2345, -12.3456" (a conjugate pair once). */
static void eigs_text(bike_doc_inline *t, const double *re, const double *im)
{
    size_t i;
    int first = 1;

    for (i = 0; i < 4; i++) {
        if (im[i] < 0.0) {
            continue; /* printed with its partner */
        }
        if (im[i] > 0.0) {
            bike_doc_printf(t, "%s%.4f ± %.4fi", first ? "" : ", ", re[i],
                            im[i]);
        } else {
            bike_doc_printf(t, "%s%.4f", first ? "" : ", ", re[i]);
        }
        first = 0;
    }
}

/* "%.4f"-style or "n/a". */
static const char *fmt_num(char *buf, size_t cap, const char *fmt, double x)
{
    return bike_text_num(buf, cap, fmt, x, "n/a");
}

static const char *outcome_words(const bike_response *s)
{
    return s->failed ? "blew up"
                     : (s->diverged ? "diverges"
                                    : (s->decays ? "decays"
                                                 : "does not decay"));
}

/* The predicted (eigenvalues) against the measured (simulation) table. */
static void sim_table(bike_doc *d, const bike_response *s)
{
    bike_doc_table *t = bike_doc_table_new(d, 3, NULL);
    bike_doc_inline *p;
    char a[32], b[32];

    bike_doc_row(t);
    bike_doc_cellf(t, "%s", "");
    bike_doc_cellf(t, "eigenvalues at %.4g m/s (predicted)", s->speed);
    bike_doc_cellf(t, "simulation (roll angle, t >= %g s)",
                   0.25 * s->duration);
    bike_doc_row(t);
    bike_doc_cellf(t, "growth (+) / decay (-) rate of the slowest mode "
                      "[1/s]");
    bike_doc_cellf(t, "%s (weave %s)",
                   fmt_num(a, sizeof(a), "%+.4f", s->max_re),
                   fmt_num(b, sizeof(b), "%+.4f", s->weave_re));
    bike_doc_cellf(t, "%s", fmt_num(a, sizeof(a), "%+.4f", s->sim_rate));
    bike_doc_row(t);
    bike_doc_cellf(t, "its oscillation frequency [Hz]");
    bike_doc_cellf(t, "%s (weave %s)",
                   (s->slow_freq > 0.0)
                       ? fmt_num(a, sizeof(a), "%.4f", s->slow_freq)
                       : "0, a real mode",
                   (s->weave_freq > 0.0)
                       ? fmt_num(b, sizeof(b), "%.4f", s->weave_freq)
                       : "real");
    bike_doc_cellf(t, "%s", fmt_num(a, sizeof(a), "%.4f", s->sim_freq));
    bike_doc_row(t);
    bike_doc_cellf(t, "verdict");
    bike_doc_cellf(t, "%s", s->stable ? "stable" : "unstable");
    bike_doc_cellf(t, "%s", outcome_words(s));

    p = bike_doc_para(d);
    bike_doc_printf(p, "Eigenvalues [1/s]: ");
    eigs_text(p, s->re, s->im);
    bike_doc_printf(p, ".  Peak roll %.3g deg, peak steer %.3g deg",
                    s->peak[0] * RAD2DEG, s->peak[1] * RAD2DEG);
    if (s->control != BIKE_CONTROL_NONE) {
        bike_doc_printf(p, ", peak steer torque %.3g N m", s->peak_torque);
    }
    bike_doc_printf(p, ".  ");
    if (isfinite(s->sim_rate) && (s->max_re != 0.0) &&
        (fabs(s->sim_rate - s->max_re) > MIX_TOL * fabs(s->max_re))) {
        bike_doc_printf(p, "The measured rate differs from the slowest "
                           "eigenvalue by more than %g%%: the roll angle "
                           "still mixes modes of similar decay rate "
                           "(slowest %+.4f 1/s, weave %+.4f 1/s), so its "
                           "envelope is not one exponential.  ",
                        100.0 * MIX_TOL, s->max_re, s->weave_re);
    }
    bike_doc_printf(p, "Roll angle %.3g deg at t = %.3g s%s.",
                    s->final_state[0] * RAD2DEG, s->final_time,
                    (fabs(s->peak[0]) * RAD2DEG > 90.0)
                        ? " (the linear model, far outside its small-angle "
                          "range: the figure clips the angles at +/-90 deg)"
                        : "");
}

static void add_reason(void *ctx, const bike_check *c)
{
    bike_doc_printf(ctx, " %s;", c->reason);
}

/* The verdict (README "Search verdicts"): verification passed or FAILED
 * (with the reasons), and apart from it the requirements the design does
 * not meet. */
static void verdict(bike_doc *d, const bike_verify *v)
{
    bike_doc_inline *p = bike_doc_para(d);

    if (v->passed) {
        bike_doc_strong(p, "Verification passed");
        bike_doc_printf(p, ": every response does what the eigenvalues "
                           "predict, every chosen gain's closed loop "
                           "decays%s.",
                        v->nonlinear ? ", and the nonlinear bicycle returns "
                                       "upright from the start x0 inside "
                                       "the stable range"
                                     : "");
    } else {
        bike_doc_strong(p, "Verification FAILED");
        bike_doc_printf(p, ":");
        bike_verify_failures_of(v, 0, add_reason, p);
        bike_doc_printf(p, " see below.");
    }
    if (!v->requirements_met) {
        p = bike_doc_para(d);
        bike_doc_strong(p, "Requirements not met");
        bike_doc_printf(p, ":");
        bike_verify_failures_of(v, 1, add_reason, p);
        bike_doc_printf(p, " a property of the design that the plan asks "
                           "for, not a failed verification (the evidence "
                           "stands; the search exits 0 with a warning).");
    }
    if (v->has_law) {
        const bike_lin_sched *g = &v->law.gain;
        size_t i;
        p = bike_doc_para(d);
        bike_doc_strong(p, "With the control law");
        bike_doc_printf(p, ": every run is of the closed loop, T_delta = "
                           "-k(v) %s with k [%s] = ",
                        (v->law.feedback == BIKE_RLOCUS_ROLL_RATE)
                            ? "phi_dot"
                            : "phi",
                        bike_rlocus_gain_unit(v->law.feedback));
        for (i = 0; i < g->n; i++) {
            bike_doc_printf(p, "%s%.4g at %.4g m/s", (i == 0) ? "" : ", ",
                            g->k[i], g->v[i]);
        }
        if ((v->law.torque_limit > 0.0) && isfinite(v->law.torque_limit)) {
            bike_doc_printf(p, ", its torque limited to %g N m",
                            v->law.torque_limit);
        }
        bike_doc_printf(p, " (the winner's gains); the plan's gains are not "
                           "chosen (the law is the control).  The linear "
                           "runs inside the stable set needed an assist "
                           "torque of at most %.4g N m",
                        v->peak_torque);
        if (v->nonlinear && isfinite(v->nl_peak_torque)) {
            bike_doc_printf(p, ", the nonlinear bicycle from the same x0 "
                               "%.4g N m",
                            v->nl_peak_torque);
        }
        if (v->nonlinear && isfinite(v->kick_peak_torque)) {
            bike_doc_printf(p, " and at its largest recovered kicks %.4g "
                               "N m",
                            v->kick_peak_torque);
        }
        bike_doc_printf(p, " (the winner's law: best_law.json).");
    }
    if (v->nsim == 0) {
        bike_doc_printf(bike_doc_para(d), "No time response: the winner has "
                                          "no stable speed range.");
    }
}

static void sim_section(bike_doc *d, const bike_verify_sim *s)
{
    bike_doc_inline *p;
    char alt[96];

    if (s->r.scheduled) {
        bike_doc_heading(d, 3, "With the control law at %.4f m/s (%s)",
                         s->r.speed, s->role);
        (void)snprintf(alt, sizeof(alt), "Time response at %.4f m/s with "
                                         "the control law",
                       s->r.speed);
    } else {
        bike_doc_heading(d, 3, "No control at %.4f m/s (%s)", s->r.speed,
                         s->role);
        (void)snprintf(alt, sizeof(alt), "Time response at %.4f m/s without "
                                         "control",
                       s->r.speed);
    }
    bike_doc_figure(d, s->name, alt, NULL);
    sim_table(d, &s->r);
    p = bike_doc_para(d);
    bike_doc_strong(p, "%s", s->agrees ? "Agrees"
                                       : "Disagrees (verification failed)");
    bike_doc_printf(p, ": the exact stable set says %s at %.4f m/s and the "
                       "simulated response %s.",
                    s->expect_stable ? "stable" : "unstable", s->r.speed,
                    outcome_words(&s->r));
}

static void chosen_gain(bike_doc *d, const bike_verify_gain *g)
{
    const bike_rlocus_result *r = &g->g.rl;
    const char *unit = bike_rlocus_gain_unit(g->fb);
    bike_doc_inline *p = bike_doc_para(d);
    char a[32];

    bike_doc_printf(p, "Chosen gain ");
    bike_doc_strong(p, "k = %.4g %s", g->g.gain, unit);
    bike_doc_printf(p, ".  %s  Closed-loop eigenvalues [1/s]: ",
                    bike_rlocus_sign_meaning(g->fb, g->g.gain));
    eigs_text(p, r->cl_re, r->cl_im);
    bike_doc_printf(p, " (slowest decay rate %.4f 1/s, every |Im| <= %g "
                       "rad/s).",
                    r->maxre, BIKE_RLOCUS_MAX_FREQ);
    if (g->g.have_sim) {
        const bike_response *s = &g->g.sim;
        p = bike_doc_para(d);
        bike_doc_printf(p, "Closed-loop simulation: peak steer torque ");
        bike_doc_strong(p, "%.3g N m", s->peak_torque);
        bike_doc_printf(p, "; the response %s (measured rate %s 1/s against "
                           "max Re %+.4f 1/s).",
                        outcome_words(s),
                        fmt_num(a, sizeof(a), "%+.4f", s->sim_rate),
                        s->max_re);
    }
}

static void gain_section(bike_doc *d, const bike_verify_gain *g,
                         const bike_stable_set *set)
{
    const char *unit = bike_rlocus_gain_unit(g->fb);
    const char *fb = bike_rlocus_feedback_name(g->fb);
    bike_text b = BIKE_TEXT_INIT;
    bike_doc_inline *p;
    char alt[96], base[96];

    bike_doc_heading(d, 3, "%s feedback at %g m/s",
                     (g->fb == BIKE_RLOCUS_ROLL_RATE) ? "Roll-rate"
                                                      : "Roll-angle",
                     g->speed);
    if (g->self_stable) {
        bike_text_speed_set(&b, set, 6, " ", NULL);
        bike_doc_printf(bike_doc_para(d),
                        "The winner is self-stable at %g m/s (its stable "
                        "speeds are %s m/s): it needs no control there, so "
                        "no gain is chosen.",
                        g->speed, bike_text_str(&b));
        bike_text_free(&b);
        return;
    }
    bike_text_gain_set(&b, &g->g.rl.exact, 4, " and ");
    bike_doc_printf(bike_doc_para(d),
                    "The winner is not self-stable at %g m/s.  Steer torque "
                    "T_delta = -k %s; stabilizing gains (exact, "
                    "Routh-Hurwitz): %s%s%s.",
                    g->speed,
                    (g->fb == BIKE_RLOCUS_ROLL_RATE) ? "phi_dot" : "phi",
                    bike_text_str(&b), (g->g.rl.exact.n > 0) ? " " : "",
                    (g->g.rl.exact.n > 0) ? unit : "");
    bike_text_free(&b);
    if (g->g.outcome == BIKE_RLOCUS_CHOSEN) {
        chosen_gain(d, g);
    } else {
        p = bike_doc_para(d);
        bike_doc_strong(p, "No gain");
        bike_doc_printf(p, " (a requirement not met): %s.",
                        bike_gain_outcome_text(g->g.outcome));
    }
    (void)snprintf(alt, sizeof(alt), "Root locus, %s feedback at %g m/s", fb,
                   g->speed);
    (void)snprintf(base, sizeof(base), "%s_rootlocus", g->name);
    bike_doc_figure(d, base, alt, NULL);
    (void)snprintf(base, sizeof(base), "%s_gains", g->name);
    bike_doc_figure(d, base, "Largest real part and |Im| against the gain",
                    NULL);
    if (g->g.have_sim) {
        (void)snprintf(base, sizeof(base), "%s_simulation", g->name);
        bike_doc_figure(d, base,
                        "Closed-loop time response at the chosen gain", NULL);
    }
}

static void verification(bike_doc *d, const bike_winner *w)
{
    const bike_verify *v = &w->v;
    bike_doc_inline *p;
    size_t i;

    bike_doc_heading(d, 2, "Verification");
    p = bike_doc_para(d);
    bike_doc_code(p, "bikedesign eig best.json");
    bike_doc_printf(p, " reproduces the stable set above (best.json is a\n"
                       "plain design file).  Time responses start from the "
                       "start x0 = [5 deg, -2 deg, 0 deg/s, 0 deg/s] (a "
                       "small roll and steer) "
                       "and run for %g s (ARKODE Dormand-Prince 5(4)); for "
                       "the roll angle y, %s.",
                    BIKE_SIM_DURATION, bike_num_rate_method());
    verdict(d, v);
    for (i = 0; i < v->nsim; i++) {
        sim_section(d, &v->sim[i]);
    }
    for (i = 0; i < v->ngain; i++) {
        gain_section(d, &v->gain[i], &w->best_set);
    }
    bike_report_nl_section(d, &w->v, w->best.name, w->sf->base.name);
}

bike_doc *bike_report_search_doc(const bike_winner *w)
{
    bike_doc *d = bike_doc_new(w->sf->name);
    char cap[768];

    intro(d, w);
    result(d, w);
    variables(d, w);
    prices(d, w);
    candidates(d, w);
    bike_doc_heading(d, 2, "Figures");
    bike_report_eig_overlay_caption(cap, sizeof(cap),
                                    "the base design and the winner");
    bike_doc_figure(d, "eigenvalues",
                    "Eigenvalues against speed, winner and base design",
                    cap);
    bike_doc_figure(d, "geometry",
                    "Geometry of the base design and the winner",
                    "Side views to scale, overlaid: colour names the design "
                    "as in the eigenvalue figure (the winner drawn over the "
                    "base, thinner); rings mark the mass centres of the "
                    "rear frame and the front frame, crosses the total "
                    "mass centre.  The dimensioned drawing of one design: "
                    "bikedesign analyze DESIGN.json.");
    verification(d, w);
    bike_report_search_handling_section(d, w);
    discussion(d, w);
    if (bike_doc_status(d) != BIKE_OK) {
        bike_doc_free(d);
        return NULL;
    }
    return d;
}
