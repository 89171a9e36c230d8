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
        (void)snprintf(law, sizeof(law), "no control, %s", s->role);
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
    s->t.n = g->n;
    s->t.v = g->v;
    s->t.re = g->re;
    s->t.im = g->im;
    s->t.mode = g->mode;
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
        st = bike_report_geometry(out, "geometry", title, both, 2, err);
    }
    return st;
}

/* ---- report.md: the search ---------------------------------------------- */

const char *bike_report_search_objective_text(const bike_search_config *c)
{
    const bike_search_objective_def *o = bike_search_objective_of(c);

    return (o != NULL) ? o->text : "unknown";
}

static void intro(bike_doc *d, const bike_winner *w)
{
    const bike_search_file *sf = w->sf;
    const bike_search_config *c = &sf->cfg;
    bike_doc_inline *p;

    bike_doc_heading(d, 1, "Design search: %s", sf->name);
    if (sf->description[0] != '\0') {
        bike_doc_printf(bike_doc_para(d), "%s", sf->description);
    }
    p = bike_doc_para(d);
    bike_doc_printf(p, "Config ");
    bike_doc_code(p, "%s", w->cfg_path);
    bike_doc_printf(p, ", base design ");
    bike_doc_code(p, "%s", sf->base_path);
    bike_doc_printf(p, " (%s).  Objective: %s (cruise speed %g m/s",
                    sf->base.name, bike_report_search_objective_text(c),
                    c->cruise_speed);
    if (c->min_width > 0.0) {
        bike_doc_printf(p, ", min_width %g m/s", c->min_width);
    }
    bike_doc_printf(p, "), scored with the %s stable set.",
                    (c->scorer == BIKE_SCORER_EXACT) ? "exact (Routh-Hurwitz)"
                                                     : "swept");
    bike_doc_printf(bike_doc_para(d),
                    "NLopt %s then %s, %zu starts x %zu evaluations, seed "
                    "%lu: %zu evaluations in %.2f s.",
                    c->global_alg,
                    (c->local_alg[0] != '\0') ? c->local_alg : "none",
                    c->starts, c->max_evals, c->seed, w->r->evaluations,
                    w->seconds);
}

static void result(bike_doc *d, const bike_winner *w)
{
    const bike_search_candidate *c = &w->r->top[0];
    bike_doc_inline *p;
    bike_doc_table *t;

    bike_doc_heading(d, 2, "Result");
    p = bike_doc_para(d);
    if (c->ev.feasible) {
        bike_doc_printf(p, "The winner (");
        bike_doc_code(p, "best.json");
        bike_doc_printf(p, ") is self-stable from ");
        bike_doc_strong(p, "%.6f m/s", c->ev.lowest);
        if (isfinite(c->ev.upper)) {
            bike_doc_printf(p, " to %.6f m/s", c->ev.upper);
        } else {
            bike_doc_printf(p, " at every higher speed");
        }
        bike_doc_printf(p, "; the base design from %s.",
                        (w->base_set.n > 0) ? "the table below"
                                            : "no speed");
    } else {
        bike_doc_strong(p, "No design met the objective and every "
                           "constraint.");
        bike_doc_printf(p, " The best candidate is shown (score %.6g).",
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
    t = bike_doc_table_head(d, NULL, "", "base", "winner",
                            (const char *)NULL);
    bike_doc_row(t);
    bike_doc_cellf(t, "self-stable speeds [m/s] (exact)");
    bike_text_cell_speed_set(t, &w->base_set, 6);
    bike_text_cell_speed_set(t, &w->best_set, 6);
    bike_doc_row(t);
    bike_doc_cellf(t, "weave frequency at the lowest stable speed [Hz]");
    bike_doc_cell(t);
    bike_doc_cellf(t, "%.4f", c->ev.weave_freq);
    bike_doc_row(t);
    bike_doc_cellf(t, "total mass centre x_T [m] (0 < x_T < w = %.4f)",
                   c->p.w);
    bike_doc_cell(t);
    bike_doc_cellf(t, "%.4f", c->ev.xT);
    bike_doc_row(t);
    bike_doc_cellf(t, "fork offset [m]");
    bike_doc_cell(t);
    bike_doc_cellf(t, "%.4f", c->ev.fork_offset);
}

static void variables(bike_doc *d, const bike_winner *w)
{
    const bike_search_config *c = &w->sf->cfg;
    const bike_search_result *r = w->r;
    bike_doc_table *t;
    size_t i;

    bike_doc_heading(d, 3, "Variables");
    t = bike_doc_table_head(d, NULL, "variable", "unit", "lower", "upper",
                            "base", "winner", "bound", (const char *)NULL);
    for (i = 0; i < c->nvars; i++) {
        bike_doc_row(t);
        bike_doc_cellf(t, "%s", c->var[i].name);
        bike_doc_cellf(t, "%s", bike_search_var_unit(&c->var[i]));
        bike_doc_cellf(t, "%.6g", c->var[i].lo);
        bike_doc_cellf(t, "%.6g", c->var[i].hi);
        bike_doc_cellf(t, "%.6g", w->base_x[i]);
        bike_doc_cellf(t, "%.6g", r->top[0].x[i]);
        if (r->at_lower[i] || r->at_upper[i]) {
            bike_doc_strong(bike_doc_cell(t), "%s",
                            r->at_lower[i] ? "lower" : "upper");
        }
    }
}

static void candidates(bike_doc *d, const bike_search_result *r)
{
    bike_doc_table *t;
    size_t i;

    bike_doc_heading(d, 3, "Top candidates");
    t = bike_doc_table_head(d, NULL, "rank", "start",
                            "lowest stable speed [m/s]", "upper end [m/s]",
                            "feasible", (const char *)NULL);
    for (i = 0; i < r->ntop; i++) {
        bike_doc_row(t);
        bike_doc_cellf(t, "%zu", i + 1);
        bike_doc_cellf(t, "%zu", r->top[i].start);
        bike_doc_cellf(t, "%.8f", r->top[i].ev.lowest);
        bike_doc_cellf(t, "%.6g", r->top[i].ev.upper);
        bike_doc_cellf(t, "%s", r->top[i].ev.feasible ? "yes" : "no");
    }
    bike_doc_heading(d, 3, "Starts");
    t = bike_doc_table_head(d, NULL, "start", "seed", "evaluations",
                            "best score", (const char *)NULL);
    for (i = 0; i < r->nstarts; i++) {
        bike_doc_row(t);
        bike_doc_cellf(t, "%zu", i);
        bike_doc_cellf(t, "%lu", r->starts[i].seed);
        bike_doc_cellf(t, "%zu", r->starts[i].evals);
        bike_doc_cellf(t, "%.10g", r->starts[i].best);
    }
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
                                       "upright from the lab's x0 inside "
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
    if (v->nsim == 0) {
        bike_doc_printf(bike_doc_para(d), "No time response: the winner has "
                                          "no stable speed range.");
    }
}

static void sim_section(bike_doc *d, const bike_verify_sim *s)
{
    bike_doc_inline *p;
    char alt[96];

    bike_doc_heading(d, 3, "No control at %.4f m/s (%s)", s->r.speed,
                     s->role);
    (void)snprintf(alt, sizeof(alt), "Time response at %.4f m/s without "
                                     "control",
                   s->r.speed);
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
    bike_doc_printf(p, ": %s  Closed-loop eigenvalues [1/s]: ",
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
                       "seed lab's x0 = [5 deg, -2 deg, 0, 0] and run for "
                       "%g s (ARKODE Dormand-Prince 5(4)); for the roll "
                       "angle y, %s.",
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

    intro(d, w);
    result(d, w);
    variables(d, w);
    candidates(d, w->r);
    bike_doc_heading(d, 2, "Figures");
    bike_doc_figure(d, "eigenvalues",
                    "Real parts of the eigenvalues against speed, winner and "
                    "base",
                    NULL);
    bike_doc_figure(d, "geometry",
                    "Geometry of the base design and the winner", NULL);
    verification(d, w);
    if (bike_doc_status(d) != BIKE_OK) {
        bike_doc_free(d);
        return NULL;
    }
    return d;
}
