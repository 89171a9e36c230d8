/* report_search_json.c: summary.json of `bikedesign search`, which is also
 * what --json prints (see bike_report_search.h). */
#include "bike_report_search.h"

#include "bike_report_json.h"
#include "bike_report_nonlinear.h"

#include <math.h>
#include <stdio.h>

static bike_json *variables_json(const bike_winner *w)
{
    const bike_search_config *c = &w->sf->cfg;
    const bike_search_result *r = w->r;
    bike_json *o = bike_json_object();
    size_t i;

    for (i = 0; i < c->nvars; i++) {
        bike_json *v = bike_json_put(o, c->var[i].name, bike_json_object());
        bike_json_put_num(v, "value", r->top[0].x[i]);
        bike_json_put_num(v, "base", w->base_x[i]);
        bike_json_put_num(v, "lower", c->var[i].lo);
        bike_json_put_num(v, "upper", c->var[i].hi);
        bike_json_put_str(v, "unit", bike_search_var_unit(&c->var[i]));
        bike_json_put_str(v, "at_bound", r->at_lower[i]   ? "lower"
                                         : r->at_upper[i] ? "upper"
                                                          : "none");
    }
    return o;
}

/* "loads": the box of each load the config varies ({"box": [a, b, h],
 * "front_box": ...} [m]), when one is varied. */
static void loads_json(bike_json *o, const bike_search_config *c)
{
    static const char *const KEY[2] = {"box", "front_box"};
    bike_json *l = NULL;
    double box[3];
    int k;
    size_t i;

    for (k = 0; k < 2; k++) {
        if (bike_search_load_box(c, k, box)) {
            bike_json *a = bike_json_array();
            for (i = 0; i < 3; i++) {
                bike_json_push(a, bike_json_num(box[i]));
            }
            if (l == NULL) {
                l = bike_json_put(o, "loads", bike_json_object());
            }
            bike_json_put(l, KEY[k], a);
        }
    }
}

/* A row's parameter as a config writes it: a number or [lower, upper]. */
static bike_json *param_json(const bike_search_param *p, const double v[2])
{
    bike_json *a;

    if (p->kind != BIKE_SPARAM_RANGE) {
        return bike_json_num(v[0]);
    }
    a = bike_json_array();
    (void)bike_json_push(a, bike_json_num(v[0]));
    (void)bike_json_push(a, bike_json_num(v[1]));
    return a;
}

void bike_report_search_goals_json(bike_json *o, const bike_search_config *c)
{
    bike_search_goal g[BIKE_SEARCH_MAX_GOALS];
    bike_json *obj = bike_json_put(o, "objective", bike_json_object());
    bike_json *con = bike_json_put(o, "constraints", bike_json_object());
    bike_json *all = bike_json_put(o, "goals", bike_json_array());
    size_t n = bike_search_goals(c, g, BIKE_SEARCH_MAX_GOALS), i, k;

    n = (n < BIKE_SEARCH_MAX_GOALS) ? n : BIKE_SEARCH_MAX_GOALS;
    for (i = 0; i < n; i++) {
        bike_json *t = bike_json_push(all, bike_json_object());
        bike_json *where = (g[i].objective != NULL) ? obj : con;
        bike_json_put_str(t, "role", g[i].role);
        bike_json_put_str(t, "name", g[i].name);
        bike_json_put_bool(t, "always", g[i].always);
        bike_json_put_str(t, "text", g[i].text);
        if (g[i].objective != NULL) {
            bike_json_put_str(obj, "type", g[i].name);
        }
        for (k = 0; k < g[i].nparams; k++) {
            (void)bike_json_put(where, g[i].params[k].key,
                                param_json(&g[i].params[k], g[i].value[k]));
        }
    }
}

bike_json *bike_report_search_settings_json(const bike_search_file *sf)
{
    const bike_search_config *c = &sf->cfg;
    bike_json *o = bike_json_object(), *t;

    bike_report_search_goals_json(o, c);
    t = bike_json_put(o, "scorer", bike_json_object());
    bike_json_put_str(t, "method", bike_search_scorer_name(c->scorer));
    t = bike_json_put(o, "optimizer", bike_json_object());
    bike_json_put_str(t, "global", c->global_alg);
    bike_json_put_str(t, "local", c->local_alg);
    bike_json_put_size(t, "screen", c->screen);
    bike_json_put_size(t, "starts", c->starts);
    bike_json_put_size(t, "max_evals", c->max_evals);
    bike_json_put_num(t, "seed", (double)c->seed);
    bike_json_put_size(t, "threads", sf->threads);
    return o;
}

static bike_json *sim_json(const bike_response *s)
{
    bike_json *o = bike_json_object();

    bike_json_put_num(o, "speed", s->speed);
    bike_json_put_str(o, "control", bike_sim_control_name(s->control));
    bike_json_put(o, "eigenvalues", bike_json_complex(s->re, s->im, 4));
    bike_json_put_num(o, "max_real_part", s->max_re);
    bike_json_put_num(o, "weave_real_part", s->weave_re);
    bike_json_put_num(o, "weave_frequency_hz", s->weave_freq);
    bike_json_put_num(o, "measured_rate", s->sim_rate);
    bike_json_put_num(o, "measured_frequency_hz", s->sim_freq);
    bike_json_put_bool(o, "stable", s->stable);
    bike_json_put_bool(o, "decays", s->decays);
    bike_json_put_bool(o, "failed", s->failed);
    bike_json_put_num(o, "peak_roll", s->peak[0]);
    bike_json_put_num(o, "peak_steer", s->peak[1]);
    bike_json_put_num(o, "peak_steer_torque", s->peak_torque);
    bike_json_put_num(o, "final_time", s->final_time);
    return o;
}

static bike_json *gain_json(const bike_verify_gain *g)
{
    int chosen = !g->self_stable && (g->g.outcome == BIKE_RLOCUS_CHOSEN);
    int sim = chosen && g->g.have_sim;
    bike_json *j = bike_json_object();

    bike_json_put_str(j, "name", g->name);
    bike_json_put_str(j, "feedback", bike_rlocus_feedback_name(g->fb));
    bike_json_put_num(j, "speed", g->speed);
    bike_json_put_bool(j, "self_stable", g->self_stable);
    bike_json_put_str(j, "outcome",
                      g->self_stable ? "self-stable: no control needed"
                                     : bike_gain_outcome_text(g->g.outcome));
    bike_json_put_num(j, "gain", chosen ? g->g.gain : nan(""));
    bike_json_put_str(j, "gain_unit", bike_rlocus_gain_unit(g->fb));
    bike_json_put(j, "stabilizing_gains",
                  g->self_stable ? bike_json_null()
                                 : bike_json_gain_set(&g->g.rl.exact, 0));
    bike_json_put(j, "closed_loop_eigenvalues",
                  bike_json_complex(g->g.rl.cl_re, g->g.rl.cl_im,
                                    chosen ? 4 : 0));
    bike_json_put_str(j, "sign_meaning",
                      chosen ? bike_rlocus_sign_meaning(g->fb, g->g.gain)
                             : NULL);
    bike_json_put(j, "simulation",
                  sim ? sim_json(&g->g.sim) : bike_json_null());
    bike_json_put_num(j, "peak_steer_torque",
                      sim ? g->g.sim.peak_torque : nan(""));
    bike_json_put_bool(j, "ok", g->ok);
    return j;
}

static void push_reason(void *ctx, const bike_check *c)
{
    (void)bike_json_push(ctx, bike_json_str(c->reason));
}

static bike_json *verification_json(const bike_winner *w)
{
    const bike_verify *v = &w->v;
    bike_json *o = bike_json_object(), *arr;
    size_t i;

    bike_json_put_bool(o, "passed", v->passed);
    bike_verify_failures_of(v, 0, push_reason,
                            bike_json_put(o, "failures", bike_json_array()));
    bike_json_put_bool(o, "requirements_met", v->requirements_met);
    bike_verify_failures_of(v, 1, push_reason,
                            bike_json_put(o, "unmet_requirements",
                                          bike_json_array()));
    arr = bike_json_put(o, "simulations", bike_json_array());
    for (i = 0; i < v->nsim; i++) {
        const bike_verify_sim *s = &v->sim[i];
        bike_json *j = bike_json_push(arr, sim_json(&s->r));
        bike_json_put_str(j, "name", s->name);
        bike_json_put_str(j, "role", s->role);
        bike_json_put_bool(j, "expected_stable", s->expect_stable);
        bike_json_put_bool(j, "agrees", s->agrees);
    }
    arr = bike_json_put(o, "gains", bike_json_array());
    for (i = 0; i < v->ngain; i++) {
        (void)bike_json_push(arr, gain_json(&v->gain[i]));
    }
    bike_json_put(o, "nonlinear", bike_report_nl_json(&w->v));
    bike_json_put_num(o, "peak_assist_torque", w->v.peak_torque);
    return o;
}

static void put_config(bike_json *o, const bike_winner *w)
{
    const bike_search_file *sf = w->sf;
    const bike_search_config *c = &sf->cfg;

    bike_json_put_str(o, "name", sf->name);
    bike_json_put_str(o, "config", w->cfg_path);
    bike_json_put_str(o, "base", sf->base_path);
    bike_json_put_num(o, "seed", (double)c->seed);
    bike_json_put_str(o, "global", c->global_alg);
    bike_json_put_str(o, "local", c->local_alg);
    bike_json_put_size(o, "screen", c->screen);
    bike_json_put_size(o, "starts", c->starts);
    bike_json_put_size(o, "max_evals", c->max_evals);
    bike_json_put_str(o, "scorer", bike_search_scorer_name(c->scorer));
}

static bike_json *top_json(const bike_winner *w)
{
    const bike_search_config *c = &w->sf->cfg;
    const bike_search_result *r = w->r;
    bike_json *arr = bike_json_array();
    size_t i, j;

    for (i = 0; i < r->ntop; i++) {
        bike_json *t = bike_json_push(arr, bike_json_object()), *x;
        bike_json_put_num(t, "score", r->top[i].ev.score);
        bike_json_put_bool(t, "feasible", r->top[i].ev.feasible);
        bike_json_put_size(t, "start", r->top[i].start);
        x = bike_json_put(t, "variables", bike_json_object());
        for (j = 0; j < c->nvars; j++) {
            bike_json_put_num(x, c->var[j].name, r->top[i].x[j]);
        }
    }
    return arr;
}

static bike_json *starts_json(const bike_search_result *r)
{
    bike_json *arr = bike_json_array();
    size_t i;

    for (i = 0; i < r->nstarts; i++) {
        bike_json *t = bike_json_push(arr, bike_json_object());
        bike_json_put_num(t, "seed", (double)r->starts[i].seed);
        bike_json_put_size(t, "evaluations", r->starts[i].evals);
        bike_json_put_num(t, "best", r->starts[i].best);
        bike_json_put_bool(t, "best_feasible", r->starts[i].best_feasible);
        bike_json_put_size(t, "gradient_evaluations",
                           r->starts[i].grad_evals);
        bike_json_put_size(t, "gradient_fallbacks",
                           r->starts[i].grad_fallbacks);
        bike_json_put_num(t, "global_status", r->starts[i].global_status);
        bike_json_put_num(t, "local_status", r->starts[i].local_status);
    }
    return arr;
}

/* The margin sets (exact) and which set the search scored. */
static bike_json *margin_json(const bike_winner *w)
{
    bike_json *o = bike_json_object();

    bike_json_put_num(o, "sigma", w->sigma);
    bike_json_put_bool(o, "scored", w->sigma_scored);
    bike_json_put(o, "intervals", bike_json_intervals(&w->best_margin, 0));
    bike_json_put(o, "base_intervals",
                  bike_json_intervals(&w->base_margin, 0));
    return o;
}

/* The price of each binding bound and the multipliers of the active
 * requirements (bike_search_prices). */
static bike_json *prices_json(const bike_winner *w)
{
    const bike_search_config *c = &w->sf->cfg;
    const bike_search_prices *pr = &w->prices;
    bike_json *o = bike_json_object(), *arr;
    size_t i;

    bike_json_put_str(o, "status", bike_search_grad_status_name(pr->status));
    arr = bike_json_put(o, "bounds", bike_json_array());
    for (i = 0; i < pr->n; i++) {
        const bike_search_price *q = &pr->p[i];
        bike_json *t = bike_json_push(arr, bike_json_object());
        bike_json_put_str(t, "variable", c->var[q->var].name);
        bike_json_put_str(t, "bound", q->upper ? "upper" : "lower");
        bike_json_put_num(t, "value", q->bound);
        bike_json_put_str(t, "unit", bike_search_var_unit(&c->var[q->var]));
        bike_json_put_num(t, "price", q->price);
        bike_json_put_num(t, "price_per_percent", q->per_percent);
    }
    arr = bike_json_put(o, "active", bike_json_array());
    for (i = 0; i < pr->nactive; i++) {
        bike_json *t = bike_json_push(arr, bike_json_object());
        bike_json_put_str(t, "row", pr->active_row[i]);
        bike_json_put_size(t, "slack", pr->active_k[i]);
        bike_json_put_bool(t, "objective", pr->active_objective[i]);
        bike_json_put_num(t, "multiplier", pr->multiplier[i]);
    }
    bike_json_put_num(o, "sigma_rate", pr->dsigma);
    bike_json_put_num(o, "kkt_residual", pr->residual);
    return o;
}

/* What the winner gains and costs against the base ([base, winner]). */
static bike_json *pair(double a, double b)
{
    bike_json *arr = bike_json_array();

    (void)bike_json_push(arr, bike_json_num(a));
    (void)bike_json_push(arr, bike_json_num(b));
    return arr;
}

static bike_json *costs_json(const bike_winner *w)
{
    const bike_winner_costs *k = &w->costs;
    bike_json *o = bike_json_object();

    bike_json_put(o, "total_mass", pair(k->mass[0], k->mass[1]));
    bike_json_put(o, "mH", pair(k->mH[0], k->mH[1]));
    bike_json_put(o, "mR", pair(k->wheel_mass[0][0], k->wheel_mass[1][0]));
    bike_json_put(o, "mF", pair(k->wheel_mass[0][1], k->wheel_mass[1][1]));
    bike_json_put(o, "IRyy", pair(k->spin[0][0], k->spin[1][0]));
    bike_json_put(o, "IFyy", pair(k->spin[0][1], k->spin[1][1]));
    bike_json_put(o, "kR", pair(k->rim[0][0], k->rim[1][0]));
    bike_json_put(o, "kF", pair(k->rim[0][1], k->rim[1][1]));
    bike_json_put(o, "trail", pair(k->trail[0], k->trail[1]));
    bike_json_put(o, "decay_at_cruise",
                  pair(k->cruise_decay[0], k->cruise_decay[1]));
    bike_json_put(o, "largest_margin",
                  pair(k->sigma_max[0], k->sigma_max[1]));
    bike_json_put(o, "largest_margin_speed",
                  pair(k->sigma_max_speed[0], k->sigma_max_speed[1]));
    return o;
}

/* The winner's variables that ended at a bound, by name. */
static bike_json *bound_json(const bike_winner *w)
{
    const bike_search_config *c = &w->sf->cfg;
    bike_json *arr = bike_json_array();
    size_t n;

    for (n = 0; n < c->nvars; n++) {
        if (w->r->at_lower[n] || w->r->at_upper[n]) {
            (void)bike_json_push(arr, bike_json_str(c->var[n].name));
        }
    }
    return arr;
}

bike_json *bike_report_search_json(const bike_winner *w, const char *outdir)
{
    const bike_search_candidate *c = &w->r->top[0];
    bike_json *o = bike_json_object();
    char bp[4200];

    put_config(o, w);
    bike_json_put_size(o, "evaluations", w->r->evaluations);
    bike_json_put_num(o, "seconds", w->seconds);
    bike_json_put_bool(o, "feasible", c->ev.feasible);
    bike_json_put_num(o, "score", c->ev.score);
    bike_json_put_num(o, "lowest_stable_speed",
                      c->ev.feasible ? c->ev.lowest : nan(""));
    bike_json_put(o, "stable_intervals", bike_json_intervals(&w->best_set, 0));
    bike_json_put(o, "base_stable_intervals",
                  bike_json_intervals(&w->base_set, 0));
    bike_json_put(o, "variables", variables_json(w));
    loads_json(o, &w->sf->cfg);
    bike_json_put(o, "top", top_json(w));
    bike_json_put(o, "start_results", starts_json(w->r));
    bike_json_put(o, "verification", verification_json(w));
    bike_json_put(o, "control_law",
                  bike_report_json_law(w->has_law ? &w->law : NULL));
    bike_report_search_goals_json(o, &w->sf->cfg);
    bike_json_put_bool(o, "verified", w->v.passed);
    bike_json_put_bool(o, "requirements_met", w->v.requirements_met);
    {
        bike_json *a = bike_json_put(o, "unmet_constraints",
                                     bike_json_array());
        size_t k;
        for (k = 0; k < w->nunmet; k++) {
            (void)bike_json_push(a, bike_json_str(w->unmet[k]));
        }
    }
    bike_json_put(o, "bound_variables", bound_json(w));
    bike_json_put_str(o, "scored_set", w->sigma_scored ? "margin" : "plain");
    bike_json_put(o, "margin", margin_json(w));
    bike_json_put(o, "prices", prices_json(w));
    bike_json_put(o, "costs", costs_json(w));
    bike_json_put(o, "handling", bike_report_search_handling_json(w));
    bike_json_put(o, "handling_rider_stable_set",
                  bike_report_search_handling_set_json(w));
    if (outdir != NULL) {
        (void)snprintf(bp, sizeof(bp), "%s/best.json", outdir);
        bike_json_put_str(o, "best_design", bp);
        bike_json_put_str(o, "out", outdir);
    }
    return o;
}
