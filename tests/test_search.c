/* test_search.c: the design search (bike_search.h) and its config loader
 * (bike_io_search.h).
 *
 * Reference values: the benchmark bicycle of Meijaard et al. (2007), Proc.
 * R. Soc. A 463:1955-1982, Table 1 (bike_params_benchmark); its stable
 * speed range 4.292382 to 6.024262 m/s (Table 2) is what the search
 * improves on.  Known optima come from dense scans of the exact stable
 * set, computed here.
 */
#include "bike_test.h"

#include "bike_eig.h"
#include "bike_io_search.h"
#include "bike_measure.h"
#include "bike_model.h"
#include "bike_numeric.h"
#include "bike_params.h"
#include "bike_search.h"

#include <math.h>
#include <stdatomic.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

static const double DEG = BIKE_PI / 180.0;

static void add_var(bike_search_config *c, const char *name, double lo,
                    double hi)
{
    bike_search_var *v = &c->var[c->nvars++];
    assert_int_equal(bike_search_var_resolve(name, v, NULL), BIKE_OK);
    v->lo = lo;
    v->hi = hi;
}

/* The table of bounds (designs/searches/lowspeed.json). */
static void lowspeed(bike_search_config *c)
{
    bike_search_defaults(c);
    add_var(c, "w", 0.95, 1.20);
    add_var(c, "c", 0.03, 0.10);
    add_var(c, "lambda", 15.0 * DEG, 25.0 * DEG);
    add_var(c, "rF", 0.25, 0.36);
    add_var(c, "rR", 0.25, 0.36);
    add_var(c, "mF", 1.0, 3.5);
    add_var(c, "mR", 1.0, 3.5);
    add_var(c, "kF", 0.6, 0.9);
    add_var(c, "kR", 0.6, 0.9);
    add_var(c, "xB_frac", 0.25, 0.40);
    add_var(c, "zB", -1.15, -0.90);
    add_var(c, "mH", 2.0, 15.0);
    add_var(c, "uH", 0.0, 0.25);
    add_var(c, "hH", 0.5, 1.0);
}

/* Derived variables follow the formulas; mH scales the front
 * assembly's inertias; base values map back onto the base design. */
static void test_derived_mapping(void **state)
{
    bike_search_config c;
    bike_params b, p;
    double x[BIKE_SEARCH_MAX_VARS];
    double uH0, s;

    (void)state;
    bike_search_defaults(&c);
    add_var(&c, "rF", 0.2, 0.4);
    add_var(&c, "kF", 0.5, 1.0);
    add_var(&c, "kR", 0.5, 1.0);
    add_var(&c, "xB_frac", 0.2, 0.5);
    add_var(&c, "uH", -0.1, 0.3);
    add_var(&c, "hH", 0.3, 1.1);
    add_var(&c, "mH", 1.0, 20.0);
    add_var(&c, "lambda", 0.1, 0.5);
    b = c.base;
    bike_search_base_values(&c, x);
    /* Benchmark: kF = 0.28 / (3 0.35^2), xB/w = 0.3/1.02, hH = 0.7. */
    assert_close(x[1], 0.28 / (3.0 * 0.35 * 0.35), 1e-15, 0.0);
    assert_close(x[2], 0.12 / (2.0 * 0.3 * 0.3), 1e-15, 0.0);
    assert_close(x[3], 0.3 / 1.02, 1e-15, 0.0);
    assert_close(x[5], 0.7, 1e-15, 0.0);
    uH0 = x[4];
    bike_search_apply(&c, x, &p);
    assert_close(p.xH, b.xH, 1e-14, 0.0);
    assert_close(p.zH, b.zH, 1e-14, 0.0);
    assert_close(p.xB, b.xB, 1e-14, 0.0);
    assert_close(p.IFyy, b.IFyy, 1e-14, 0.0);

    x[0] = 0.3123;   /* rF */
    x[1] = 0.8123;   /* kF */
    x[2] = 0.7345;   /* kR */
    x[3] = 0.3517;   /* xB_frac */
    x[4] = 0.0873;   /* uH */
    x[5] = 0.6385;   /* hH */
    x[6] = 9.385;    /* mH */
    x[7] = 0.2385;   /* lambda */
    bike_search_apply(&c, x, &p);
    assert_close(p.IFyy, 0.8123 * b.mF * 0.3123 * 0.3123, 1e-15, 0.0);
    assert_close(p.IFxx, 0.5 * p.IFyy, 1e-15, 0.0);
    assert_close(p.IRyy, 0.7345 * b.mR * b.rR * b.rR, 1e-15, 0.0);
    assert_close(p.IRxx, 0.5 * p.IRyy, 1e-15, 0.0);
    assert_close(p.xB, 0.3517 * b.w, 1e-15, 0.0);
    assert_close(p.zH, -0.6385, 1e-15, 0.0);
    assert_close(p.xH,
                 b.w + b.c - 0.6385 * tan(0.2385) + 0.0873 / cos(0.2385),
                 1e-15, 0.0);
    s = 9.385 / b.mH;
    assert_close(p.IHxx, b.IHxx * s, 1e-15, 0.0);
    assert_close(p.IHzz, b.IHzz * s, 1e-15, 0.0);
    assert_close(p.IHxz, b.IHxz * s, 1e-15, 0.0);
    assert_close(p.mH, 9.385, 0.0, 0.0);
    assert_close(p.lambda, 0.2385, 0.0, 0.0);
    assert_true(uH0 > 0.0);
    /* Untouched parameters stay the base design's. */
    assert_close(p.mB, b.mB, 0.0, 0.0);
    assert_close(p.IBxz, b.IBxz, 0.0, 0.0);

    {
        bike_search_var v;
        assert_int_equal(bike_search_var_resolve("wheelbase", &v, NULL),
                         BIKE_ENOTFOUND);
    }
}

/* Every score is finite, also for unrealizable and unstable candidates. */
static void test_penalty_finite(void **state)
{
    bike_search_config c;
    bike_eig_ws *ws = bike_eig_ws_alloc();
    bike_search_eval ev;
    double x[BIKE_SEARCH_MAX_VARS];
    size_t i, j, nfeasible = 0;

    (void)state;
    lowspeed(&c);
    for (i = 0; i < 200; i++) {
        for (j = 0; j < c.nvars; j++) {
            double t = fmod(0.6180339887 * (double)(i * (j + 3) + j), 1.0);
            x[j] = c.var[j].lo + t * (c.var[j].hi - c.var[j].lo);
        }
        assert_int_equal(bike_search_score(&c, ws, x, &ev), BIKE_OK);
        assert_true(isfinite(ev.score));
        if (ev.feasible) {
            assert_close(ev.score, ev.lowest, 0.0, 0.0);
            nfeasible++;
        } else {
            assert_true(ev.score > ev.lowest || isnan(ev.lowest));
        }
    }
    /* Both branches ran: some candidates are feasible, some not. */
    print_message("%zu of 200 candidates feasible\n", nfeasible);
    assert_true((nfeasible > 0) && (nfeasible < 200));
    /* An inertia that breaks the triangle inequality: unrealizable. */
    bike_search_defaults(&c);
    add_var(&c, "IBxz", -20.0, 20.0);
    x[0] = 15.0;
    bike_search_score(&c, ws, x, &ev);
    assert_false(ev.realizable);
    assert_true(isfinite(ev.score));
    assert_true(ev.score >= BIKE_SEARCH_PENALTY_UNREAL);
    /* No stable speed: a very long trail backwards. */
    bike_search_defaults(&c);
    add_var(&c, "c", -0.5, 0.5);
    x[0] = -0.4;
    bike_search_score(&c, ws, x, &ev);
    assert_true(isfinite(ev.score));
    assert_false(ev.feasible);
    assert_true(ev.score >= BIKE_SEARCH_PENALTY);
    bike_eig_ws_free(ws);
}

/* Best feasible score of a one-variable config by a dense scan refined
 * three times around its best cell. */
static double scan(const bike_search_config *c, double *xbest)
{
    bike_eig_ws *ws = bike_eig_ws_alloc();
    double lo = c->var[0].lo, hi = c->var[0].hi, best = HUGE_VAL, bx = lo;
    const int n = 2000;
    int r, i;

    for (r = 0; r < 4; r++) {
        double h = (hi - lo) / n;
        for (i = 0; i <= n; i++) {
            double x = lo + h * i;
            bike_search_eval ev;
            bike_search_score(c, ws, &x, &ev);
            if (ev.feasible && (ev.score < best)) {
                best = ev.score;
                bx = x;
            }
        }
        lo = fmax(c->var[0].lo, bx - 2.0 * h);
        hi = fmin(c->var[0].hi, bx + 2.0 * h);
    }
    bike_eig_ws_free(ws);
    *xbest = bx;
    return best;
}

/* Property, independent of the scorer: the winner's design, rebuilt from
 * its variables, has by the exact method (bike_eig_stable_exact) a stable
 * interval that holds the cruise speed and starts at the reported lowest
 * speed (1e-12 relative), and the variables are inside their bounds. */
static void check_winner(const bike_search_config *c,
                         const bike_search_result *r)
{
    bike_params p;
    bike_model m;
    bike_err err;
    bike_stable_set s;
    size_t i;
    double v = c->cruise_speed;

    for (i = 0; i < c->nvars; i++) {
        assert_true(r->top[0].x[i] >= c->var[i].lo);
        assert_true(r->top[0].x[i] <= c->var[i].hi);
    }
    bike_search_apply(c, r->top[0].x, &p);
    assert_int_equal(bike_params_check(&p, &err), BIKE_OK);
    assert_int_equal(bike_model_from_params(&p, &m, &err), BIKE_OK);
    assert_int_equal(bike_eig_stable_exact(&m, 0.0, HUGE_VAL, &s, &err),
                     BIKE_OK);
    for (i = 0; i < s.n; i++) {
        if ((s.iv[i].lo <= v) && (s.iv[i].hi >= v - 1e-9)) {
            break;
        }
    }
    assert_true(i < s.n);
    assert_close(s.iv[i].lo, r->top[0].ev.lowest, 1e-12, 0.0);
}

/* Known optimum: the steer-axis tilt of the benchmark bicycle that gives
 * the lowest stable speed with 6 m/s still stable (the cruise objective
 * with margin 0: the optimum lies where the capsize speed reaches 6 m/s),
 * by the dense scan above; the search recovers it to 1e-6. */
static void test_known_optimum(void **state)
{
    bike_search_config c;
    bike_search_run_opts o = {2, NULL, NULL, NULL, NULL};
    bike_search_result *r = NULL;
    double want, xwant;

    (void)state;
    bike_search_defaults(&c);
    c.cruise_margin = 0.0;
    add_var(&c, "lambda", 0.2, 0.45);
    c.starts = 2;
    c.max_evals = 2000;
    want = scan(&c, &xwant);
    assert_true(want < 4.292382); /* better than the benchmark itself */
    assert_int_equal(bike_search_run(&c, &o, &r, NULL), BIKE_OK);
    assert_true(r->top[0].ev.feasible);
    assert_close(r->top[0].ev.lowest, want, 0.0, 1e-6);
    assert_close(r->top[0].x[0], xwant, 0.0, 1e-6);
    assert_close(r->top[0].ev.upper, 6.0, 0.0, 1e-6);
    check_winner(&c, r);
    bike_search_result_free(r);

    /* Two variables, also against a scan: trail and tilt, scanned as
     * trail on a grid, each with the tilt's own refined scan. */
    {
        bike_search_config c2;
        double best = HUGE_VAL, x1;
        int i;
        bike_search_defaults(&c2);
        c2.cruise_margin = 0.0;
        add_var(&c2, "c", 0.06, 0.10);
        add_var(&c2, "lambda", 0.2, 0.45);
        for (i = 0; i <= 20; i++) {
            bike_search_config c1;
            bike_search_defaults(&c1);
            c1.cruise_margin = 0.0;
            c1.base.c = 0.06 + 0.002 * i;
            add_var(&c1, "lambda", 0.2, 0.45);
            best = fmin(best, scan(&c1, &x1));
        }
        c2.starts = 4;
        c2.max_evals = 4000;
        assert_int_equal(bike_search_run(&c2, &o, &r, NULL), BIKE_OK);
        /* The search is free in c; it must do at least as well as the
         * scan's grid in c, and what it reports must be true of its
         * winner (an independent evaluation by the exact method). */
        assert_true(r->top[0].ev.feasible);
        assert_true(r->top[0].ev.lowest <= best + 1e-6);
        check_winner(&c2, r);
        bike_search_result_free(r);
    }
}

/* The cruise margin (0.5 m/s by default): the winner's interval holds
 * [cruise - margin, cruise + margin].  On the one-variable config of
 * test_known_optimum the optimum then lies where the capsize speed
 * reaches 6.5 m/s, the same tilt as margin 0 with a 6.5 m/s cruise (the
 * lower side does not bind); the search finds it and is not neutral at
 * the cruise speed; the goal says the margin is the default; on the base
 * benchmark (set [4.292, 6.024] m/s) a 4 m/s cruise asks the interval to
 * begin at 3.5 m/s: a gap of 0.792 m/s; a margin above the cruise speed
 * clips the lower side at 0. */
static void test_cruise_margin(void **state)
{
    bike_search_config c, c0;
    bike_search_run_opts o = {2, NULL, NULL, NULL, NULL};
    bike_search_result *r = NULL;
    bike_search_goal g[BIKE_SEARCH_MAX_GOALS];
    bike_search_grad gr;
    bike_search_eval ev;
    bike_eig_ws *ws = bike_eig_ws_alloc();
    double want, want0, xwant, x0, x[1], re;
    bike_model m;
    size_t k;

    (void)state;
    assert_non_null(ws);
    bike_search_defaults(&c);
    assert_close(c.cruise_margin, BIKE_SEARCH_CRUISE_MARGIN, 0.0, 0.0);
    assert_close(c.cruise_margin, 0.5, 0.0, 0.0);
    add_var(&c, "lambda", 0.2, 0.45);
    c.starts = 2;
    c.max_evals = 2000;
    want = scan(&c, &xwant);
    c0 = c;
    c0.cruise_margin = 0.0;
    c0.cruise_speed = 6.5;
    want0 = scan(&c0, &x0);
    assert_close(want, want0, 0.0, 1e-9);
    assert_close(xwant, x0, 0.0, 1e-9);
    assert_int_equal(bike_search_run(&c, &o, &r, NULL), BIKE_OK);
    assert_true(r->top[0].ev.feasible);
    assert_close(r->top[0].ev.lowest, want, 0.0, 1e-6);
    assert_close(r->top[0].ev.upper, 6.5, 0.0, 1e-6);
    check_winner(&c, r);
    /* at the cruise speed the winner decays: not the knife edge */
    assert_int_equal(bike_model_from_params(&r->top[0].p, &m, NULL),
                     BIKE_OK);
    assert_int_equal(bike_eig_max_real(ws, &m, 6.0, &re), BIKE_OK);
    print_message("margin 0.5 m/s: lowest %.7f m/s, max Re at 6 m/s %.4f "
                  "1/s\n",
                  r->top[0].ev.lowest, re);
    assert_true(re < -0.01);
    /* the requirement's slack is hi - (cruise + margin) */
    assert_int_equal(bike_search_score_grad(&c, ws, r->top[0].x, &ev, &gr),
                     BIKE_OK);
    assert_int_equal(gr.status, BIKE_SEARCH_GRAD_OK);
    for (k = 0; k < gr.nslack; k++) {
        if (gr.slack[k].objective && (gr.slack[k].k == 1)) {
            assert_close(gr.slack[k].s, ev.upper - 6.5, 0.0, 1e-12);
        }
    }
    bike_search_result_free(r);
    assert_true(bike_search_goals(&c, g, BIKE_SEARCH_MAX_GOALS) >= 1);
    assert_non_null(strstr(g[0].text, "[5.5, 6.5] m/s"));
    assert_non_null(strstr(g[0].text, "the default"));
    c.has_cruise_margin = 1;
    assert_true(bike_search_goals(&c, g, BIKE_SEARCH_MAX_GOALS) >= 1);
    assert_null(strstr(g[0].text, "the default"));
    assert_close(bike_search_objective_margin(&c), 0.5, 0.0, 0.0);
    /* the lower side: the base benchmark for a 4 m/s cruise */
    x[0] = c.base.lambda;
    c.cruise_speed = 4.0;
    assert_int_equal(bike_search_score(&c, ws, x, &ev), BIKE_OK);
    assert_false(ev.feasible);
    assert_close(ev.gap, 4.29238253634111 - 3.5, 0.0, 1e-9);
    c.cruise_margin = 0.0;
    assert_int_equal(bike_search_score(&c, ws, x, &ev), BIKE_OK);
    assert_close(ev.gap, 4.29238253634111 - 4.0, 0.0, 1e-9);
    /* clipped at 0: margin 5 at a 4.5 m/s cruise asks lo <= 0 and hi >=
     * 9.5 */
    c.cruise_speed = 4.5;
    c.cruise_margin = 5.0;
    assert_int_equal(bike_search_score(&c, ws, x, &ev), BIKE_OK);
    assert_close(ev.gap, 4.29238253634111 + (9.5 - 6.02426201538837), 0.0,
                 1e-8);
    bike_eig_ws_free(ws);
}

static int same_result(const bike_search_result *a,
                       const bike_search_result *b, size_t nvars)
{
    size_t i;

    if ((a->ntop != b->ntop) || (a->evaluations != b->evaluations)) {
        return 0;
    }
    for (i = 0; i < a->ntop; i++) {
        if ((memcmp(a->top[i].x, b->top[i].x, nvars * sizeof(double)) !=
             0) ||
            (memcmp(&a->top[i].ev.score, &b->top[i].ev.score,
                    sizeof(double)) != 0)) {
            return 0;
        }
    }
    for (i = 0; i < a->nstarts; i++) {
        if ((a->starts[i].evals != b->starts[i].evals) ||
            (memcmp(a->starts[i].history, b->starts[i].history,
                    a->starts[i].evals * sizeof(double)) != 0)) {
            return 0;
        }
    }
    return 1;
}

/* Same seed: bit-identical results with 1 and 2 threads; another seed
 * gives another path. */
static void test_deterministic(void **state)
{
    bike_search_config c;
    bike_search_run_opts o1 = {1, NULL, NULL, NULL, NULL};
    bike_search_run_opts o2 = {2, NULL, NULL, NULL, NULL};
    bike_search_result *a = NULL, *b = NULL, *d = NULL;

    (void)state;
    lowspeed(&c);
    c.starts = 4;
    c.max_evals = 3000;
    c.seed = 2385;
    assert_int_equal(bike_search_run(&c, &o1, &a, NULL), BIKE_OK);
    assert_int_equal(bike_search_run(&c, &o2, &b, NULL), BIKE_OK);
    assert_true(same_result(a, b, c.nvars));
    c.seed = 2386;
    assert_int_equal(bike_search_run(&c, &o2, &d, NULL), BIKE_OK);
    assert_false(same_result(a, d, c.nvars));
    bike_search_result_free(a);
    bike_search_result_free(b);
    bike_search_result_free(d);
}

/* The stop hook: a hook that never fires leaves the result bit-identical;
 * one that fires after STOP_AFTER calls ends the search (no evaluation is
 * scored after it, no local stage or further start runs; NLopt returns at
 * its next check, for CRS2 at worst after its initial population), also
 * from inside an MLSL local optimizer, with BIKE_EFAIL and "the search was
 * stopped". */
#define STOP_AFTER 700
typedef struct stop_count {
    atomic_size_t calls;
    atomic_size_t fired;  /* calls that asked to stop */
    size_t after; /* fire when calls exceed this (0: never) */
} stop_count;

static int stop_hook(void *ctx)
{
    stop_count *s = ctx;
    size_t n = atomic_fetch_add(&s->calls, 1) + 1;
    int stop = (s->after > 0) && (n > s->after);

    if (stop) {
        atomic_fetch_add(&s->fired, 1);
    }
    return stop;
}

static void test_stop(void **state)
{
    static const char *const GLOBALS[] = {"GN_CRS2_LM", "G_MLSL_LDS"};
    bike_search_config c;
    bike_search_run_opts o = {2, NULL, NULL, stop_hook, NULL};
    bike_search_result *a = NULL, *b = NULL;
    stop_count sc;
    bike_err err;
    size_t g;

    (void)state;
    lowspeed(&c);
    c.starts = 4;
    c.max_evals = 3000;
    o.stop_ctx = &sc;
    atomic_init(&sc.calls, 0);
    sc.after = 0;
    assert_int_equal(bike_search_run(&c, &o, &a, NULL), BIKE_OK);
    assert_int_equal(atomic_load(&sc.calls), a->evaluations);
    o.stop = NULL;
    assert_int_equal(bike_search_run(&c, &o, &b, NULL), BIKE_OK);
    assert_true(same_result(a, b, c.nvars));
    bike_search_result_free(a);
    bike_search_result_free(b);

    o.stop = stop_hook;
    for (g = 0; g < 2; g++) {
        (void)snprintf(c.global_alg, sizeof(c.global_alg), "%s", GLOBALS[g]);
        c.max_evals = 1000000; /* would take minutes */
        atomic_init(&sc.calls, 0);
        atomic_init(&sc.fired, 0);
        sc.after = STOP_AFTER;
        a = NULL;
        assert_int_equal(bike_search_run(&c, &o, &a, &err), BIKE_EFAIL);
        assert_null(a);
        assert_string_equal(err.msg, "the search was stopped");
        /* NLopt looks at the stop between its own steps: CRS2 fills its
         * initial population of 10 (n + 1) points (NLopt's default)
         * without looking, so a worker may call up to that many more
         * times (each returning at once); then the start ends. */
        assert_true(atomic_load(&sc.fired) >= 1);
        assert_true(atomic_load(&sc.fired) <=
                    o.threads * (10 * (c.nvars + 1) + 1));
    }
}

/* The exact and the sweep scorer lead to the same winner on the default
 * config's bounds, reduced to three variables (trail, tilt, front mass) so
 * that a small budget reaches the optimum with either scorer. */
static void test_exact_vs_sweep(void **state)
{
    bike_search_config c;
    bike_search_run_opts o = {2, NULL, NULL, NULL, NULL};
    bike_search_result *a = NULL, *b = NULL;
    size_t j;

    (void)state;
    bike_search_defaults(&c);
    add_var(&c, "c", 0.03, 0.10);
    add_var(&c, "lambda", 15.0 * DEG, 25.0 * DEG);
    add_var(&c, "mH", 2.0, 15.0);
    c.starts = 2;
    c.max_evals = 1500;
    assert_int_equal(bike_search_run(&c, &o, &a, NULL), BIKE_OK);
    c.scorer = BIKE_SCORER_SWEEP;
    c.sweep_vmax = 8.0;
    c.sweep_points = 81;
    assert_int_equal(bike_search_run(&c, &o, &b, NULL), BIKE_OK);
    assert_true(a->top[0].ev.feasible);
    assert_true(b->top[0].ev.feasible);
    assert_close(b->top[0].ev.lowest, a->top[0].ev.lowest, 1e-6, 0.0);
    for (j = 0; j < c.nvars; j++) {
        assert_close(b->top[0].x[j], a->top[0].x[j], 0.0,
                     1e-4 * (c.var[j].hi - c.var[j].lo));
    }
    bike_search_result_free(a);
    bike_search_result_free(b);
}

/* On the full default config (all 14 variables of lowspeed.json) the two
 * scorers rank the same candidates the same way, so they pick the same
 * winner: the exact search's top candidates, re-scored with the sweep
 * scorer (eigenvalues on a grid refined by bisection), keep their scores
 * to 1e-9 m/s and their order. */
static void test_exact_vs_sweep_default(void **state)
{
    bike_search_config c, cs;
    bike_search_run_opts o = {2, NULL, NULL, NULL, NULL};
    bike_search_result *a = NULL;
    bike_eig_ws *ws = bike_eig_ws_alloc();
    size_t k;
    double prev = -HUGE_VAL;

    (void)state;
    assert_non_null(ws);
    lowspeed(&c);
    c.starts = 2;
    c.max_evals = 20000;
    c.seed = 1;
    assert_int_equal(bike_search_run(&c, &o, &a, NULL), BIKE_OK);
    assert_true(a->ntop >= 2);
    assert_true(a->top[0].ev.feasible);
    cs = c;
    cs.scorer = BIKE_SCORER_SWEEP;
    for (k = 0; k < a->ntop; k++) {
        bike_search_eval e;
        assert_int_equal(bike_search_score(&cs, ws, a->top[k].x, &e),
                         BIKE_OK);
        assert_int_equal(e.feasible, a->top[k].ev.feasible);
        assert_close(e.score, a->top[k].ev.score, 0.0, 1e-9);
        assert_true(e.score >= prev - 1e-9);
        prev = e.score;
    }
    bike_search_result_free(a);
    bike_eig_ws_free(ws);
}

static int parse(const char *text, bike_search_file *f, bike_err *err)
{
    return bike_io_parse_search(text, strlen(text),
                                "designs/searches/test.json", f, err);
}

/* Strict config loading: every rule names the file and the key. */
static void test_config_errors(void **state)
{
    static const struct {
        const char *text;
        const char *key;
    } bad[] = {
        {"{\"variables\": {\"w\": [1, 1.1]}}", "\"base\""},
        {"{\"base\": \"../nope.json\", \"variables\": {\"w\": [1, 1.1]}}",
         "\"base\""},
        {"{\"base\": \"../benchmark.json\"}", "\"variables\""},
        {"{\"base\": \"../benchmark.json\", \"variables\": {\"w\": [1.2, "
         "1.1]}}",
         "\"variables.w\""},
        {"{\"base\": \"../benchmark.json\", \"variables\": {\"wheel\": [1, "
         "2]}}",
         "\"variables.wheel\""},
        {"{\"base\": \"../benchmark.json\", \"variables\": {\"w\": [1, 2], "
         "\"w\": [1, 2]}}",
         "\"variables.w\""},
        {"{\"base\": \"../benchmark.json\", \"variables\": {\"mH\": [-1, "
         "2]}}",
         "\"variables.mH\""},
        {"{\"base\": \"../benchmark.json\", \"variables\": {\"w\": [1, 2]}, "
         "\"optimizer\": {\"global\": \"GN_NOPE\"}}",
         "\"optimizer.global\""},
        {"{\"base\": \"../benchmark.json\", \"variables\": {\"w\": [1, 2]}, "
         "\"optimizer\": {\"local\": \"GN_ISRES\"}}",
         "\"optimizer.local\""},
        {"{\"base\": \"../benchmark.json\", \"variables\": {\"w\": [1, 2]}, "
         "\"optimizer\": {\"max_evals\": -5}}",
         "\"optimizer.max_evals\""},
        {"{\"base\": \"../benchmark.json\", \"variables\": {\"w\": [1, 2]}, "
         "\"optimizer\": {\"starts\": \"8\"}}",
         "\"optimizer.starts\""},
        {"{\"base\": \"../benchmark.json\", \"variables\": {\"w\": [1, 2]}, "
         "\"extra\": 1}",
         "\"extra\""},
        {"{\"base\": \"../benchmark.json\", \"variables\": {\"w\": [1, 2]}, "
         "\"scorer\": {\"method\": \"guess\"}}",
         "\"scorer.method\""},
        {"{\"base\": \"../benchmark.json\", \"variables\": {\"w\": [1, 2]}, "
         "\"optimizer\": {\"global\": \"\", \"local\": \"\"}}",
         "\"optimizer.global\""},
        {"{\"base\": \"../benchmark.json\", \"variables\": {\"w\": [1, 2]}, "
         "\"optimizer\": {\"screen\": 1000001}}",
         "\"optimizer.screen\""},
        {"{\"base\": \"../benchmark.json\", \"variables\": {\"w\": [1, 2]}, "
         "\"optimizer\": {\"screen\": 2.5}}",
         "\"optimizer.screen\""},
    };
    bike_search_file *f = malloc(sizeof(*f));
    bike_err err;
    size_t i;

    (void)state;
    assert_non_null(f);
    for (i = 0; i < sizeof(bad) / sizeof(bad[0]); i++) {
        err.msg[0] = '\0';
        assert_int_equal(parse(bad[i].text, f, &err), BIKE_EINVAL);
        if ((strstr(err.msg, bad[i].key) == NULL) ||
            (strstr(err.msg, "designs/searches/test.json") == NULL)) {
            fail_msg("case %zu: \"%s\" lacks %s", i, err.msg, bad[i].key);
        }
    }
    /* A good one, base relative to the config's folder. */
    assert_int_equal(
        parse("{\"base\": \"../benchmark.json\", \"variables\": {\"kF\": "
              "[0.6, 0.9], \"hH\": [0.5, 1.0]}, \"objective\": {\"type\": "
              "\"lowest\", \"cruise_speed\": 5}, \"constraints\": "
              "{\"min_width\": 1.5}, \"optimizer\": {\"seed\": 7, "
              "\"screen\": 256, \"global\": \"\", \"local\": "
              "\"LD_SLSQP\"}}",
              f, &err),
        BIKE_OK);
    assert_int_equal(f->cfg.nvars, 2);
    assert_int_equal(f->cfg.var[0].quant, BIKE_QUANT_KF);
    assert_int_equal(f->cfg.objective, BIKE_OBJ_LOWEST);
    assert_close(f->cfg.min_width, 1.5, 0.0, 0.0);
    assert_int_equal(f->cfg.seed, 7);
    assert_int_equal(f->cfg.screen, 256);
    assert_string_equal(f->cfg.global_alg, "");
    assert_string_equal(f->name, "test");
    assert_string_equal(f->base_path, "designs/searches/../benchmark.json");
    free(f);
}

/* The verification plan: without "verify" the gains are
 * roll-rate at 2 m/s and roll-angle at 8 m/s (the seed lab's deliverable
 * 6); "gains": [] means none; listed speeds and gains replace them. */
static void test_verify_plan(void **state)
{
    static const char V[] =
        "{\"base\": \"../benchmark.json\", \"variables\": {\"w\": [1, 2]}";
    bike_search_file *f = malloc(sizeof(*f));
    char text[512];
    bike_err err;

    (void)state;
    assert_non_null(f);
    (void)snprintf(text, sizeof(text), "%s}", V);
    assert_int_equal(parse(text, f, &err), BIKE_OK);
    assert_int_equal(f->nsim, 0);
    assert_int_equal(f->ngains, 2);
    assert_string_equal(f->gains[0].feedback, "roll-rate");
    assert_close(f->gains[0].speed, 2.0, 0.0, 0.0);
    assert_string_equal(f->gains[1].feedback, "roll-angle");
    assert_close(f->gains[1].speed, 8.0, 0.0, 0.0);
    (void)snprintf(text, sizeof(text), "%s, \"verify\": {\"gains\": []}}",
                   V);
    assert_int_equal(parse(text, f, &err), BIKE_OK);
    assert_int_equal(f->ngains, 0);
    (void)snprintf(text, sizeof(text),
                   "%s, \"verify\": {\"sim_speeds\": [3.25, 7], \"gains\": "
                   "[[\"roll-angle\", 1.5]]}}",
                   V);
    assert_int_equal(parse(text, f, &err), BIKE_OK);
    assert_int_equal(f->nsim, 2);
    assert_close(f->sim_speeds[0], 3.25, 0.0, 0.0);
    assert_int_equal(f->ngains, 1);
    assert_string_equal(f->gains[0].feedback, "roll-angle");
    assert_close(f->gains[0].speed, 1.5, 0.0, 0.0);
    (void)snprintf(text, sizeof(text),
                   "%s, \"verify\": {\"gains\": [[\"yaw\", 2]]}}", V);
    assert_int_equal(parse(text, f, &err), BIKE_EINVAL);
    assert_non_null(strstr(err.msg, "\"verify.gains\""));
    free(f);
}

/* Objectives and constraints are rows of two tables.  Every
 * row's parameters have unique keys and defaults within their own rules;
 * a config's goals (objective first, then the constraints that are on, in
 * table order, the always-on ones included) carry the config's values; a
 * parameter read by io lands where its descriptor says. */
static void test_goal_table(void **state)
{
    const bike_search_objective_def *obj;
    const bike_search_constraint_def *con;
    bike_search_goal g[BIKE_SEARCH_MAX_GOALS];
    bike_search_file *f = malloc(sizeof(*f));
    bike_search_config cfg;
    size_t nobj, ncon, i, j, k, n;
    bike_err err;

    (void)state;
    assert_non_null(f);
    obj = bike_search_objectives(&nobj);
    con = bike_search_constraints(&ncon);
    assert_int_equal(nobj, 5);
    assert_string_equal(obj[2].name, "widest");
    assert_string_equal(obj[3].name, "handling");
    assert_string_equal(obj[4].name, "robust");
    assert_string_equal(obj[BIKE_OBJ_CRUISE].name, "cruise");
    assert_string_equal(obj[BIKE_OBJ_LOWEST].name, "lowest");
    assert_int_equal(bike_search_objective_find("lowest"), BIKE_OBJ_LOWEST);
    assert_int_equal(bike_search_objective_find("fastest"), -1);
    bike_search_defaults(&cfg);
    for (i = 0; i < ncon; i++) {
        for (k = 0; k < con[i].nparams; k++) {
            double v[2];
            bike_search_param_get(&cfg, &con[i].params[k], v);
            assert_int_equal(bike_search_param_check(&con[i].params[k], v,
                                                     &err),
                             BIKE_OK);
            for (j = 0; j < ncon; j++) {
                size_t l;
                for (l = 0; l < con[j].nparams; l++) {
                    if ((i != j) || (k != l)) {
                        assert_true(strcmp(con[i].params[k].key,
                                           con[j].params[l].key) != 0);
                    }
                }
            }
        }
        assert_true(con[i].always || (con[i].active != NULL));
    }
    assert_close(cfg.cruise_speed, BIKE_SEARCH_CRUISE, 0.0, 0.0);

    /* Defaults: the objective and the two always-on rules. */
    n = bike_search_goals(&cfg, g, BIKE_SEARCH_MAX_GOALS);
    assert_int_equal(n, 3);
    assert_string_equal(g[0].role, "objective");
    assert_string_equal(g[0].name, "cruise");
    assert_close(g[0].value[0][0], 6.0, 0.0, 0.0);
    assert_non_null(strstr(g[0].text, "6 m/s"));
    assert_string_equal(g[1].name, "realizable");
    assert_string_equal(g[2].name, "mass_centre");
    assert_true(g[1].always && g[2].always);

    assert_int_equal(
        parse("{\"base\": \"../benchmark.json\", \"variables\": {\"w\": "
              "[1, 1.2]}, \"objective\": {\"type\": \"lowest\", "
              "\"cruise_speed\": 5}, \"constraints\": {\"min_width\": 1.5, "
              "\"fork_offset\": [0.01, 0.08], \"max_weave_freq\": 0.9, "
              "\"sigma\": 0.25}}",
              f, &err),
        BIKE_OK);
    assert_int_equal(f->cfg.has_offset, 1);
    assert_close(f->cfg.offset_lo, 0.01, 0.0, 0.0);
    assert_close(f->cfg.offset_hi, 0.08, 0.0, 0.0);
    assert_close(f->cfg.sigma, 0.25, 0.0, 0.0);
    assert_close(f->cfg.max_weave_freq, 0.9, 0.0, 0.0);
    assert_close(f->cfg.cruise_speed, 5.0, 0.0, 0.0);
    n = bike_search_goals(&f->cfg, g, 4);
    assert_int_equal(n, 7); /* objective + 6 constraints, 4 filled */
    n = bike_search_goals(&f->cfg, g, BIKE_SEARCH_MAX_GOALS);
    assert_string_equal(g[0].name, "lowest");
    assert_ptr_equal(g[0].objective, bike_search_objective_of(&f->cfg));
    assert_null(g[0].constraint);
    /* lowest asks for no speed: its text never calls it a cruise speed */
    assert_non_null(strstr(g[0].text, "cruise_speed = 5 m/s"));
    assert_null(strstr(g[0].text, "cruise speed"));
    assert_true(isnan(bike_search_objective_speed(&f->cfg)));
    assert_string_equal(g[3].name, "fork_offset");
    assert_close(g[3].value[0][0], 0.01, 0.0, 0.0);
    assert_close(g[3].value[0][1], 0.08, 0.0, 0.0);
    assert_string_equal(g[4].name, "sigma");
    assert_string_equal(g[5].name, "min_width");
    assert_non_null(strstr(g[5].text, "at least 1.5 m/s wide"));
    assert_non_null(strstr(g[3].text, "fork offset from 10 to 80 mm"));
    assert_ptr_equal(g[3].constraint, &con[2]);
    print_message("%s: %s\n", g[3].name, g[3].text);
    assert_string_equal(g[6].name, "max_weave_freq");
    assert_false(g[6].always);
    free(f);
}

/* 0 < xT < w is a length: a mass centre on the rear contact or beyond the
 * front one violates it by BIKE_SEARCH_XT_TOL metres more than its
 * distance outside (not by a speed tolerance). */
static void test_mass_centre_row(void **state)
{
    const bike_search_constraint_def *con;
    bike_search_config cfg;
    bike_search_eval ev;
    bike_search_cand c;
    size_t ncon, i;
    const bike_search_constraint_def *xt = NULL;

    (void)state;
    con = bike_search_constraints(&ncon);
    for (i = 0; i < ncon; i++) {
        if (strcmp(con[i].name, "mass_centre") == 0) {
            xt = &con[i];
        }
    }
    assert_non_null(xt);
    assert_int_equal(xt->stage, BIKE_SSTAGE_DESIGN);
    bike_search_defaults(&cfg);
    memset(&ev, 0, sizeof(ev));
    c.cfg = &cfg;
    c.ws = NULL;
    c.p = &cfg.base;
    c.m = NULL;
    c.ev = &ev;
    ev.xT = 0.5 * cfg.base.w;
    assert_close(xt->violation(&c, NULL), 0.0, 0.0, 0.0);
    ev.xT = 0.0;
    assert_close(xt->violation(&c, NULL), BIKE_SEARCH_XT_TOL, 0.0, 0.0);
    ev.xT = cfg.base.w + 0.0125;
    assert_close(xt->violation(&c, NULL), 0.0125 + BIKE_SEARCH_XT_TOL, 1e-12,
                 0.0);
}

/* The rows at work on the base benchmark (exact set [4.292383, 6.024262]
 * m/s, Meijaard et al. 2007): min_width 2 m/s leaves a shortfall of
 * 2 - 1.731879 m/s, added to the cost with the violation weight; the
 * lowest objective has no gap of its own; max_weave_freq below the weave
 * frequency at 4.292 m/s (|Im| / 2 pi of the eigenvalues there) violates
 * by the difference; a fork offset bound violates by the distance; sigma
 * 0.3 1/s narrows the set to where max Re <= -0.3. */
static void test_goal_rows_score(void **state)
{
    bike_search_config c;
    bike_eig_ws *ws = bike_eig_ws_alloc();
    bike_search_eval ev, ev0;
    double x[1], width, f;

    (void)state;
    bike_search_defaults(&c);
    c.cruise_margin = 0.0; /* the base reaches the cruise speed, 6 m/s */
    add_var(&c, "w", 0.9, 1.2);
    x[0] = c.base.w;
    assert_int_equal(bike_search_score(&c, ws, x, &ev0), BIKE_OK);
    assert_true(ev0.feasible);
    assert_int_equal(ev0.nintervals, 1);
    assert_close(ev0.value, ev0.lowest, 0.0, 0.0);
    assert_close(ev0.lowest, 4.29238253634111, 0.0, 1e-9);
    width = ev0.upper - ev0.lowest;

    c.min_width = 2.0;
    assert_int_equal(bike_search_score(&c, ws, x, &ev), BIKE_OK);
    assert_false(ev.feasible);
    assert_close(ev.gap, 2.0 - width, 1e-12, 0.0);
    assert_close(ev.score,
                 ev.lowest + BIKE_SEARCH_VIOLATION_WEIGHT * (2.0 - width),
                 1e-12, 0.0);

    c.objective = BIKE_OBJ_LOWEST;
    c.min_width = 0.0;
    c.cruise_speed = 9.0; /* outside the set: no gap for "lowest" */
    assert_int_equal(bike_search_score(&c, ws, x, &ev), BIKE_OK);
    assert_true(ev.feasible);
    c.objective = BIKE_OBJ_CRUISE;
    assert_int_equal(bike_search_score(&c, ws, x, &ev), BIKE_OK);
    assert_close(ev.gap, 9.0 - ev.upper, 1e-12, 0.0);
    c.cruise_speed = BIKE_SEARCH_CRUISE;

    c.max_weave_freq = 0.5;
    assert_int_equal(bike_search_score(&c, ws, x, &ev), BIKE_OK);
    f = ev.weave_freq;
    assert_true(f > 0.5);
    assert_close(ev.violation, f - 0.5, 1e-12, 0.0);
    c.max_weave_freq = 0.0;

    c.has_offset = 1;
    c.offset_lo = 0.0;
    c.offset_hi = ev0.fork_offset - 0.01;
    assert_int_equal(bike_search_score(&c, ws, x, &ev), BIKE_OK);
    assert_close(ev.violation, 0.01, 1e-9, 0.0);
    c.has_offset = 0;

    /* widest: the benchmark's band is its stable set, [4.292383,
     * 6.024262] m/s (Meijaard et al. 2007, Table 2), counted up to
     * top_speed */
    c.objective = (bike_objective)bike_search_objective_find("widest");
    assert_close(c.top_speed, BIKE_SEARCH_TOP_SPEED, 0.0, 0.0);
    assert_int_equal(bike_search_score(&c, ws, x, &ev), BIKE_OK);
    assert_true(ev.feasible);
    assert_close(ev.value, ev0.lowest - ev0.upper, 1e-15, 0.0);
    assert_close(ev.value, 4.292382536341 - 6.024262015388, 0.0, 1e-9);
    assert_close(ev.lowest, ev0.lowest, 0.0, 0.0);
    c.top_speed = 5.0;
    assert_int_equal(bike_search_score(&c, ws, x, &ev), BIKE_OK);
    assert_close(ev.value, ev0.lowest - 5.0, 1e-15, 0.0);
    assert_close(ev.score, ev.value, 0.0, 0.0);
    c.top_speed = BIKE_SEARCH_TOP_SPEED;
    c.objective = BIKE_OBJ_CRUISE;

    c.sigma = 0.3;
    assert_int_equal(bike_search_score(&c, ws, x, &ev), BIKE_OK);
    assert_true(ev.lowest > ev0.lowest);
    assert_true(ev.upper < ev0.upper);
    {
        bike_model m;
        double mr;
        assert_int_equal(bike_model_from_params(&c.base, &m, NULL), BIKE_OK);
        assert_int_equal(bike_eig_max_real(ws, &m, ev.lowest, &mr), BIKE_OK);
        assert_close(mr, -0.3, 0.0, 1e-9);
    }
    bike_eig_ws_free(ws);
}

/* The total_mass row (a design-stage range, off unless given): the
 * benchmark's total mass is mR + mB + mH + mF = 2 + 85 + 4 + 3 = 94 kg
 * (Meijaard et al. 2007, Table 1), so an upper bound of 90 kg is violated
 * by 4 kg and a lower bound of 100 kg by 6 kg; the config parser reads the
 * row from its descriptor, and the goals list it. */
static void test_total_mass_row(void **state)
{
    bike_search_config c;
    bike_search_file *f = malloc(sizeof(*f));
    bike_search_goal g[BIKE_SEARCH_MAX_GOALS];
    bike_eig_ws *ws = bike_eig_ws_alloc();
    bike_search_eval ev;
    bike_err err;
    double x[1];
    size_t n, i, found = 0;

    (void)state;
    assert_non_null(f);
    bike_search_defaults(&c);
    c.cruise_margin = 0.0; /* the base reaches the cruise speed, 6 m/s */
    add_var(&c, "w", 0.9, 1.2);
    x[0] = c.base.w;
    assert_close(bike_params_total_mass(&c.base), 94.0, 1e-15, 0.0);
    assert_int_equal(bike_search_score(&c, ws, x, &ev), BIKE_OK);
    assert_true(ev.feasible); /* off by default */
    c.has_total_mass = 1;
    c.total_mass_lo = 0.0;
    c.total_mass_hi = 90.0;
    assert_int_equal(bike_search_score(&c, ws, x, &ev), BIKE_OK);
    assert_false(ev.feasible);
    assert_close(ev.violation, 4.0, 1e-12, 0.0);
    c.total_mass_lo = 100.0;
    c.total_mass_hi = 120.0;
    assert_int_equal(bike_search_score(&c, ws, x, &ev), BIKE_OK);
    assert_close(ev.violation, 6.0, 1e-12, 0.0);
    c.total_mass_lo = 90.0;
    assert_int_equal(bike_search_score(&c, ws, x, &ev), BIKE_OK);
    assert_true(ev.feasible);

    assert_int_equal(
        parse("{\"base\": \"../benchmark.json\", \"variables\": {\"w\": "
              "[1, 1.2]}, \"constraints\": {\"total_mass\": [80, 92.5]}}",
              f, &err),
        BIKE_OK);
    assert_int_equal(f->cfg.has_total_mass, 1);
    assert_close(f->cfg.total_mass_lo, 80.0, 0.0, 0.0);
    assert_close(f->cfg.total_mass_hi, 92.5, 0.0, 0.0);
    n = bike_search_goals(&f->cfg, g, BIKE_SEARCH_MAX_GOALS);
    for (i = 0; i < n; i++) {
        if (strcmp(g[i].name, "total_mass") == 0) {
            found = 1;
            assert_non_null(strstr(g[i].text, "from 80 to 92.5 kg"));
        }
    }
    assert_int_equal(found, 1);
    assert_int_equal(
        parse("{\"base\": \"../benchmark.json\", \"variables\": {\"w\": "
              "[1, 1.2]}, \"constraints\": {\"total_mass\": [95, 92.5]}}",
              f, &err),
        BIKE_EINVAL);
    assert_non_null(strstr(err.msg, "\"constraints.total_mass\""));
    free(f);
    bike_eig_ws_free(ws);
}


/* ---- gradients and prices ----------------------------------------------- */

/* The exact gradient of the score (bike_search_score_grad) against
 * central finite differences of bike_search_score (step hrel = 1e-6 of
 * each range; agreement to 1e-5 of |g| + 1e-3), at 150 points of the default
 * bounds, plain and with sigma = 0.1 1/s (the margin set's ends), with
 * min_width 3 m/s (a shortfall of hi - lo) and with a fork-offset bound
 * that most points violate; the *ev it gives is bike_search_score's bit
 * for bit.  The statuses: a design with no stable speed has none
 * (no_interval); a violated max_weave_freq (a row without slacks) none
 * (row); an unrealizable one the gradient of its distance penalty. */
static size_t nstable; /* of the points checked: realizable, stable */

static void check_grad_points(const bike_search_config *c, bike_eig_ws *ws,
                              size_t npts, double hrel, size_t *nok)
{
    double x[BIKE_SEARCH_MAX_VARS];
    size_t i, j, k;

    for (i = 0; i < npts; i++) {
        bike_search_eval ev, ev0;
        bike_search_grad g;
        for (j = 0; j < c->nvars; j++) {
            double t = (double)((i * 7919 + j * 104729) % 1000) / 999.0;
            x[j] = c->var[j].lo + t * (c->var[j].hi - c->var[j].lo);
        }
        assert_int_equal(bike_search_score_grad(c, ws, x, &ev, &g), BIKE_OK);
        assert_int_equal(bike_search_score(c, ws, x, &ev0), BIKE_OK);
        assert_memory_equal(&ev.score, &ev0.score, sizeof(double));
        assert_memory_equal(&ev.lowest, &ev0.lowest, sizeof(double));
        if (g.status != BIKE_SEARCH_GRAD_OK) {
            continue;
        }
        (*nok)++;
        nstable += ev.realizable && isfinite(ev.lowest);
        for (j = 0; j < c->nvars; j++) {
            double h = hrel * (c->var[j].hi - c->var[j].lo), xp[32], xm[32];
            bike_search_eval e1, e2;
            double fd;
            for (k = 0; k < c->nvars; k++) {
                xp[k] = x[k];
                xm[k] = x[k];
            }
            xp[j] += h;
            xm[j] -= h;
            bike_search_score(c, ws, xp, &e1);
            bike_search_score(c, ws, xm, &e2);
            fd = (e1.score - e2.score) / (2.0 * h);
            if (!(fabs(fd - g.score[j]) <= 1e-5 * (fabs(g.score[j]) + 1e-3))) {
                print_error("point %zu d/d%s: %.12g, finite differences "
                            "%.12g\n",
                            i, c->var[j].name, g.score[j], fd);
            }
            assert_true(fabs(fd - g.score[j]) <=
                        1e-5 * (fabs(g.score[j]) + 1e-3));
        }
    }
}

static void test_score_grad(void **state)
{
    bike_search_config c;
    bike_eig_ws *ws = bike_eig_ws_alloc();
    bike_search_eval ev;
    bike_search_grad g;
    double x[BIKE_SEARCH_MAX_VARS];
    size_t nok = 0, j;

    (void)state;
    lowspeed(&c);
    check_grad_points(&c, ws, 150, 1e-6, &nok);
    assert_int_equal(nok, 150);
    nok = 0;
    c.sigma = 0.1;
    check_grad_points(&c, ws, 150, 1e-6, &nok);
    assert_true(nok > 140);
    c.sigma = 0.0;
    nok = 0;
    c.min_width = 3.0;
    check_grad_points(&c, ws, 150, 1e-6, &nok);
    assert_true(nok > 140);
    c.min_width = 0.0;
    nok = 0;
    c.has_offset = 1;
    c.offset_lo = 0.0;
    c.offset_hi = 0.01;
    check_grad_points(&c, ws, 150, 1e-6, &nok);
    assert_true(nok > 140);
    c.has_offset = 0;
    /* widest: value lo - min(hi, top_speed), the upper end's derivative
     * counting below top_speed only (the default 10 m/s, and 5.5 m/s,
     * below many candidates' upper ends) */
    c.objective = (bike_objective)bike_search_objective_find("widest");
    nok = 0;
    check_grad_points(&c, ws, 150, 1e-6, &nok);
    print_message("widest, top_speed 10: %zu of 150 with a gradient\n", nok);
    assert_true(nok > 140);
    c.top_speed = 5.5;
    nok = 0;
    check_grad_points(&c, ws, 150, 1e-6, &nok);
    print_message("widest, top_speed 5.5: %zu of 150 with a gradient\n", nok);
    assert_true(nok > 140);
    bike_search_defaults(&c);

    /* no stable speed: the benchmark with a rearward front load */
    bike_search_defaults(&c);
    add_var(&c, "xH", 0.5, 1.2);
    x[0] = 0.5;
    assert_int_equal(bike_search_score_grad(&c, ws, x, &ev, &g), BIKE_OK);
    assert_true(isnan(ev.lowest));
    assert_int_equal(g.status, BIKE_SEARCH_GRAD_NO_INTERVAL);
    assert_string_equal(bike_search_grad_status_name(g.status),
                        "no_interval");
    /* a weave frequency bound that the benchmark violates */
    bike_search_defaults(&c);
    add_var(&c, "w", 0.9, 1.2);
    x[0] = c.base.w;
    c.max_weave_freq = 0.5;
    assert_int_equal(bike_search_score_grad(&c, ws, x, &ev, &g), BIKE_OK);
    assert_true(ev.violation > 0.0);
    assert_int_equal(g.status, BIKE_SEARCH_GRAD_ROW);
    c.max_weave_freq = 0.0;
    /* unrealizable: the distance penalty's gradient, sign / range */
    bike_search_defaults(&c);
    add_var(&c, "mB", -50.0, 100.0);
    add_var(&c, "w", 0.9, 1.2);
    x[0] = -10.0;
    x[1] = 1.1;
    assert_int_equal(bike_search_score_grad(&c, ws, x, &ev, &g), BIKE_OK);
    assert_false(ev.realizable);
    assert_int_equal(g.status, BIKE_SEARCH_GRAD_OK);
    assert_close(g.score[0], -1.0 / 150.0, 1e-15, 0.0);
    assert_close(g.score[1], 1.0 / 0.3, 1e-12, 0.0);
    for (j = 0; j < 2; j++) {
        assert_true(isnan(g.value[j]));
    }
    bike_eig_ws_free(ws);
}

/* Variables whose mapping holds the bodies physical (masses and radii
 * with the inertias following, the builders' head angle and fork offset):
 * the score's exact gradient against finite differences as above, with
 * steps of 1e-4 of each range (at 1e-6 the ends' rounding, ~1e-13 m/s,
 * over the step is 1e-6 of some of these derivatives). */
static void test_score_grad_physical(void **state)
{
    bike_search_config c;
    bike_eig_ws *ws = bike_eig_ws_alloc();
    size_t nok = 0;

    (void)state;
    bike_search_defaults(&c);
    add_var(&c, "mB", 70.0, 100.0);
    add_var(&c, "rR", 0.25, 0.36);
    add_var(&c, "rF", 0.25, 0.36);
    add_var(&c, "mR", 1.0, 3.5);
    add_var(&c, "mF", 1.0, 3.5);
    add_var(&c, "mH", 2.0, 8.0);
    add_var(&c, "head_angle", 68.0 * DEG, 75.0 * DEG);
    add_var(&c, "fork_offset", 0.02, 0.06);
    add_var(&c, "zB", -1.15, -0.9);
    nstable = 0;
    check_grad_points(&c, ws, 150, 1e-4, &nok);
    printf("physical variables: %zu of 150 points with a gradient, %zu "
           "of them realizable with a stable interval\n",
           nok, nstable);
    assert_true(nstable > 100);
    nok = 0;
    nstable = 0;
    c.has_offset = 1;
    c.offset_lo = 0.0;
    c.offset_hi = 0.04;
    c.has_total_mass = 1;
    c.total_mass_lo = 80.0;
    c.total_mass_hi = 90.0;
    check_grad_points(&c, ws, 150, 1e-4, &nok);
    assert_true(nstable > 100);
    /* Added loads: the rear's mass and place, the wheelbase, the front
     * load's mass and place along x; steps of 1e-5 of each range (at 1e-4
     * the step in w at point 1 straddles a kink of the score, its lowest
     * speed 5.50004 m/s against the cruise margin's 5.5: -252.2 against
     * the gradient's -357.2858; at 1e-6 and below the differences agree
     * to 1e-8). */
    bike_search_defaults(&c);
    add_var(&c, "load_mass", 0.0, 30.0);
    add_var(&c, "load_x", -0.2, 0.6);
    add_var(&c, "load_z", -1.2, -0.5);
    add_var(&c, "w", 0.95, 1.2);
    add_var(&c, "front_load_mass", 0.0, 5.0);
    add_var(&c, "front_load_x", 0.9, 1.2);
    nok = 0;
    nstable = 0;
    check_grad_points(&c, ws, 150, 1e-5, &nok);
    printf("added loads: %zu of 150 points with a gradient, %zu of them "
           "realizable with a stable interval\n",
           nok, nstable);
    assert_true(nstable > 100);
    bike_eig_ws_free(ws);
}

/* The winners of searches over masses and radii describe bodies whose
 * inertias match them: mB in [20, 22] kg (of the benchmark's 85) gives a
 * winner whose rear-frame inertias over mB are the base's; a search over
 * rR keeps the rear wheel's I / (m r^2), unless kR is a variable, which
 * then sets it. */
static void test_physical_winners(void **state)
{
    bike_search_config c;
    bike_search_run_opts o = {2, NULL, NULL, NULL, NULL};
    bike_search_result *r = NULL;
    const bike_params *b, *p;

    (void)state;
    bike_search_defaults(&c);
    b = &c.base;
    add_var(&c, "mB", 20.0, 22.0);
    add_var(&c, "c", 0.03, 0.10);
    c.starts = 2;
    c.max_evals = 600;
    assert_int_equal(bike_search_run(&c, &o, &r, NULL), BIKE_OK);
    p = &r->top[0].p;
    assert_true((p->mB >= 20.0) && (p->mB <= 22.0));
    assert_close(p->IBxx / p->mB, b->IBxx / b->mB, 1e-15, 0.0);
    assert_close(p->IByy / p->mB, b->IByy / b->mB, 1e-15, 0.0);
    assert_close(p->IBzz / p->mB, b->IBzz / b->mB, 1e-15, 0.0);
    assert_close(p->IBxz / p->mB, b->IBxz / b->mB, 1e-15, 0.0);
    bike_search_result_free(r);

    bike_search_defaults(&c);
    c.cruise_margin = 0.0; /* a winner with rR inside its bounds */
    add_var(&c, "rR", 0.2, 0.3);
    add_var(&c, "w", 0.95, 1.2);
    c.starts = 2;
    c.max_evals = 600;
    assert_int_equal(bike_search_run(&c, &o, &r, NULL), BIKE_OK);
    p = &r->top[0].p;
    assert_true(p->rR != b->rR);
    assert_close(p->IRyy / (p->mR * p->rR * p->rR),
                 b->IRyy / (b->mR * b->rR * b->rR), 1e-15, 0.0);
    assert_close(p->IRxx / (p->mR * p->rR * p->rR),
                 b->IRxx / (b->mR * b->rR * b->rR), 1e-15, 0.0);
    bike_search_result_free(r);

    add_var(&c, "kR", 0.6, 0.9);
    assert_int_equal(bike_search_run(&c, &o, &r, NULL), BIKE_OK);
    p = &r->top[0].p;
    assert_close(p->IRyy / (p->mR * p->rR * p->rR), r->top[0].x[2], 1e-15,
                 0.0);
    assert_close(p->IRxx, 0.5 * p->IRyy, 1e-15, 0.0);
    bike_search_result_free(r);
}

/* A search over an added load, load_mass in [0, 10] kg on the
 * benchmark, alone, with the total mass at least 100 kg, and with a box
 * of 0.6 x 0.4 x 0.5 m (the config's "loads.box") instead of the
 * default: the winner's rear frame is the base's B joined with the box
 * load at B's mass centre by bike_body_combine (measure.c), bit for bit,
 * and its total mass the base's 94 kg plus the load. */
static void test_load_winner(void **state)
{
    bike_search_config c;
    bike_search_run_opts o = {2, NULL, NULL, NULL, NULL};
    bike_search_result *r = NULL;
    const bike_params *b, *p;
    bike_body bb, lb, ab;
    double m;
    int k;

    (void)state;
    for (k = 0; k < 3; k++) {
        double box[3] = {BIKE_QUANT_LOAD_LX, BIKE_QUANT_LOAD_LY,
                         BIKE_QUANT_LOAD_LZ};
        bike_search_defaults(&c);
        b = &c.base;
        add_var(&c, "load_mass", 0.0, 10.0);
        add_var(&c, "c", 0.03, 0.10);
        c.starts = 2;
        c.max_evals = 400;
        if (k >= 1) {
            /* at least 100 kg in all: a load of 6 kg or more */
            c.has_total_mass = 1;
            c.total_mass_lo = 100.0;
            c.total_mass_hi = 110.0;
        }
        if (k == 2) {
            c.load_box[0][0] = box[0] = 0.6;
            c.load_box[0][1] = box[1] = 0.4;
            c.load_box[0][2] = box[2] = 0.5;
        }
        {
            double got[3];
            assert_true(bike_search_load_box(&c, 0, got));
            assert_memory_equal(got, box, sizeof(box));
            assert_false(bike_search_load_box(&c, 1, got));
        }
        assert_int_equal(bike_search_run(&c, &o, &r, NULL), BIKE_OK);
        p = &r->top[0].p;
        m = r->top[0].x[0];
        print_message("load winner: load_mass %.6g kg, c %.6g m, lowest "
                      "%.6g m/s\n",
                      m, r->top[0].x[1], r->top[0].ev.lowest);
        assert_true((m >= ((k >= 1) ? 6.0 - 1e-6 : 0.0)) && (m <= 10.0));
        bb.m = b->mB;
        bb.x = b->xB;
        bb.z = b->zB;
        bb.Ixx = b->IBxx;
        bb.Iyy = b->IByy;
        bb.Izz = b->IBzz;
        bb.Ixz = b->IBxz;
        lb.m = m;
        lb.x = b->xB;
        lb.z = b->zB;
        lb.Ixx = m * (box[1] * box[1] + box[2] * box[2]) / 12.0;
        lb.Iyy = m * (box[0] * box[0] + box[2] * box[2]) / 12.0;
        lb.Izz = m * (box[0] * box[0] + box[1] * box[1]) / 12.0;
        lb.Ixz = 0.0;
        bike_body_combine(&bb, &lb, &ab);
        assert_true(p->mB == ab.m);
        assert_true(p->xB == ab.x);
        assert_true(p->zB == ab.z);
        assert_true(p->IBxx == ab.Ixx);
        assert_true(p->IByy == ab.Iyy);
        assert_true(p->IBzz == ab.Izz);
        assert_true(p->IBxz == ab.Ixz);
        assert_close(bike_params_total_mass(p), 94.0 + m, 1e-15, 0.0);
        assert_true(p->c == r->top[0].x[1]);
        bike_search_result_free(r);
    }
}

/* The small config of the price tests: five of the default variables;
 * its winner sits on three bounds (lambda low, xB_frac high, hH low) and
 * its capsize end at the cruise speed. */
static void small_config(bike_search_config *c)
{
    bike_search_defaults(c);
    add_var(c, "c", 0.03, 0.10);
    add_var(c, "lambda", 15.0 * DEG, 25.0 * DEG);
    add_var(c, "xB_frac", 0.25, 0.40);
    add_var(c, "mH", 2.0, 15.0);
    add_var(c, "hH", 0.5, 1.0);
    strcpy(c->local_alg, "LD_SLSQP");
    c->starts = 2;
    c->max_evals = 6000;
}

/* A gradient-based local stage (LD_SLSQP, LD_MMA): the same seed gives
 * the same result bit for bit with 1 and 2 threads; SLSQP reaches the
 * winner of the derivative-free LN_BOBYQA or better (3.931294 m/s on the
 * small config with the default cruise margin, 0.5 m/s: the interval
 * reaches 6.5 m/s; 3.79038 m/s with margin 0); evaluations with a gradient are counted per start; the
 * config check takes LD_* for the local stage and still refuses a global
 * algorithm there. */
static void test_gradient_local(void **state)
{
    static const char *const ALGS[] = {"LD_SLSQP", "LD_MMA"};
    bike_search_config c;
    bike_search_run_opts o1 = {1, NULL, NULL, NULL, NULL};
    bike_search_run_opts o2 = {2, NULL, NULL, NULL, NULL};
    bike_search_result *a = NULL, *b = NULL;
    double ld = 0.0, ln;
    size_t k, ngrad = 0;
    bike_err err;

    (void)state;
    for (k = 0; k < 2; k++) {
        small_config(&c);
        strcpy(c.local_alg, ALGS[k]);
        c.starts = 3;
        assert_int_equal(bike_search_run(&c, &o1, &a, NULL), BIKE_OK);
        assert_int_equal(bike_search_run(&c, &o2, &b, NULL), BIKE_OK);
        assert_true(same_result(a, b, c.nvars));
        ngrad += a->starts[0].grad_evals;
        if (k == 0) {
            ld = a->top[0].ev.lowest;
        }
        bike_search_result_free(a);
        bike_search_result_free(b);
    }
    assert_true(ngrad > 0);
    small_config(&c);
    strcpy(c.local_alg, "LN_BOBYQA");
    assert_int_equal(bike_search_run(&c, &o2, &a, NULL), BIKE_OK);
    ln = a->top[0].ev.lowest;
    assert_int_equal(a->starts[0].grad_evals, 0);
    bike_search_result_free(a);
    print_message("small config: LD_SLSQP %.10g m/s, LN_BOBYQA %.10g m/s\n",
                  ld, ln);
    assert_true(ld <= ln + 1e-9);
    assert_close(ld, 3.931294, 0.0, 1e-5);
    assert_int_equal(bike_search_check_algorithm("LD_SLSQP", 0, &err),
                     BIKE_OK);
    assert_int_equal(bike_search_check_algorithm("GN_ISRES", 0, &err),
                     BIKE_EINVAL);
    assert_int_equal(bike_search_check_algorithm("LD_SLSQP", 1, &err),
                     BIKE_EINVAL);
}

/* The default config searched as designs/searches/lowspeed.json does: a
 * Halton screen of 4096 points, then LD_SLSQP from the 8 best distinct
 * ones, no global stage.  Its winner is the best known optimum, 3.547857
 * m/s within 1e-6 (the penalized LD_SLSQP of bench_local, from
 * GN_CRS2_LM's best points and 94,968 local evaluations, ends at
 * 3.547857109 m/s, and LN_BOBYQA on the penalized score from the same
 * screen points, restarted to convergence, at 3.5478571085 after 112,563
 * evaluations), feasible, with its capsize end at the cruise speed.
 * Each start's local stage runs on the constrained form and converges in
 * under 600 evaluations (the penalty form needs about 12,000 a start
 * here); every start begins at a distinct point of the screen, in the
 * screen's order of scores; 1 and 2
 * threads give the same result bit for bit, and another seed screens
 * other points and finds the same optimum. */
static void test_screen_local(void **state)
{
    bike_search_config c;
    bike_search_run_opts o1 = {1, NULL, NULL, NULL, NULL};
    bike_search_run_opts o2 = {2, NULL, NULL, NULL, NULL};
    bike_search_result *a = NULL, *b = NULL;
    size_t s, k;

    (void)state;
    lowspeed(&c);
    /* designs/searches/lowspeed.json's margin: 0, its optimum the
     * reference 3.547857 m/s. */
    c.cruise_margin = 0.0;
    c.has_cruise_margin = 1;
    c.screen = 4096;
    c.global_alg[0] = '\0';
    strcpy(c.local_alg, "LD_SLSQP");
    c.max_evals = 2000;
    assert_int_equal(bike_search_run(&c, &o1, &a, NULL), BIKE_OK);
    assert_int_equal(bike_search_run(&c, &o2, &b, NULL), BIKE_OK);
    assert_true(same_result(a, b, c.nvars));
    print_message("screen + LD_SLSQP: %.10f m/s, %zu evaluations\n",
                  a->top[0].ev.lowest, a->evaluations);
    assert_true(a->top[0].ev.feasible);
    assert_close(a->top[0].ev.lowest, 3.547857, 0.0, 1e-6);
    assert_close(a->top[0].ev.upper, 6.0, 0.0, 1e-9);
    assert_int_equal(a->screen, 4096);
    check_winner(&c, a);
    for (s = 0; s < a->nstarts; s++) {
        assert_true(a->starts[s].constrained);
        assert_int_equal(a->starts[s].global_evals, 0);
        assert_true(a->starts[s].evals < 600);
        assert_true(a->starts[s].screen_point >= 1);
        assert_true(a->starts[s].screen_point <= 4096);
        /* first scored: its screen point, the starts in the screen's
         * order (these are all feasible, so score and rank agree) */
        assert_true((s == 0) || (a->starts[s].history[0] >=
                                 a->starts[s - 1].history[0]));
        for (k = 0; k < s; k++) {
            assert_true(a->starts[k].screen_point !=
                        a->starts[s].screen_point);
        }
    }
    c.seed = 2386;
    bike_search_result_free(b);
    assert_int_equal(bike_search_run(&c, &o2, &b, NULL), BIKE_OK);
    assert_false(same_result(a, b, c.nvars));
    assert_close(b->top[0].ev.lowest, 3.547857, 0.0, 1e-6);
    bike_search_result_free(a);
    bike_search_result_free(b);
}

/* The price of each binding bound (bike_search_bound_prices) against
 * rerunning the search with that bound moved outward by 0.2 % of its
 * range: the best speed drops by the price times the move, to 0.5 %
 * (the first-order prediction; the rest is curvature and the optimizer's
 * convergence).  The active cruise requirement's multiplier against a
 * rerun with the cruise speed 0.01 m/s lower, and with sigma = 0.1 1/s
 * the optimum's rate in sigma against a rerun at 0.099 1/s.  Each price
 * is > 0 (every bound binds) and the KKT residual on the free variables
 * is small. */
static double rerun(const bike_search_config *c)
{
    bike_search_run_opts o = {2, NULL, NULL, NULL, NULL};
    bike_search_result *r = NULL;
    double v;

    assert_int_equal(bike_search_run(c, &o, &r, NULL), BIKE_OK);
    assert_true(r->top[0].ev.feasible);
    v = r->top[0].ev.lowest;
    bike_search_result_free(r);
    return v;
}

static void check_prices(const bike_search_config *c0)
{
    bike_search_run_opts o = {2, NULL, NULL, NULL, NULL};
    bike_search_result *r = NULL;
    bike_eig_ws *ws = bike_eig_ws_alloc();
    bike_search_prices pr;
    double v0;
    size_t i, a, ncruise = 0;

    assert_int_equal(bike_search_run(c0, &o, &r, NULL), BIKE_OK);
    v0 = r->top[0].ev.lowest;
    assert_int_equal(bike_search_bound_prices(c0, ws, r->top[0].x,
                                              r->at_lower, r->at_upper, &pr),
                     BIKE_OK);
    assert_int_equal(pr.status, BIKE_SEARCH_GRAD_OK);
    assert_int_equal(pr.n, 3);
    assert_true(pr.residual <= 1e-4 * pr.gscale);
    for (i = 0; i < pr.n; i++) {
        bike_search_config c = *c0;
        size_t j = pr.p[i].var;
        double d = 0.002 * (c.var[j].hi - c.var[j].lo), v1;
        assert_true(pr.p[i].price > 0.0);
        assert_close(pr.p[i].per_percent,
                     pr.p[i].price * 0.01 * (c.var[j].hi - c.var[j].lo),
                     1e-12, 0.0);
        if (pr.p[i].upper) {
            c.var[j].hi += d;
        } else {
            c.var[j].lo -= d;
        }
        v1 = rerun(&c);
        print_message("  %s %s: price %.6g m/s per unit, rerun %.6g\n",
                      c.var[j].name, pr.p[i].upper ? "upper" : "lower",
                      pr.p[i].price, (v0 - v1) / d);
        assert_close((v0 - v1) / d, pr.p[i].price, 5e-3, 0.0);
    }
    for (a = 0; a < pr.nactive; a++) {
        bike_search_config c = *c0;
        if (!pr.active_objective[a]) {
            continue;
        }
        ncruise++;
        c.cruise_speed -= 0.01;
        print_message("  cruise speed: multiplier %.6g, rerun %.6g\n",
                      pr.multiplier[a], (v0 - rerun(&c)) / 0.01);
        assert_close((v0 - rerun(&c)) / 0.01, pr.multiplier[a], 5e-3, 0.0);
    }
    assert_int_equal(ncruise, 1);
    if (c0->sigma > 0.0) {
        bike_search_config c = *c0;
        c.sigma -= 0.001;
        print_message("  sigma: rate %.6g, rerun %.6g\n", pr.dsigma,
                      (v0 - rerun(&c)) / 0.001);
        assert_close((v0 - rerun(&c)) / 0.001, pr.dsigma, 5e-3, 0.0);
    } else {
        assert_true(isnan(pr.dsigma));
    }
    bike_search_result_free(r);
    bike_eig_ws_free(ws);
}

static void test_prices(void **state)
{
    bike_search_config c;

    (void)state;
    small_config(&c);
    check_prices(&c);
    c.sigma = 0.1;
    check_prices(&c);
}

int main(void)
{
    const struct CMUnitTest tests[] = {
        cmocka_unit_test(test_derived_mapping),
        cmocka_unit_test(test_penalty_finite),
        cmocka_unit_test(test_known_optimum),
        cmocka_unit_test(test_deterministic),
        cmocka_unit_test(test_stop),
        cmocka_unit_test(test_exact_vs_sweep),
        cmocka_unit_test(test_exact_vs_sweep_default),
        cmocka_unit_test(test_config_errors),
        cmocka_unit_test(test_verify_plan),
        cmocka_unit_test(test_goal_table),
        cmocka_unit_test(test_goal_rows_score),
        cmocka_unit_test(test_mass_centre_row),
        cmocka_unit_test(test_total_mass_row),
        cmocka_unit_test(test_score_grad),
        cmocka_unit_test(test_score_grad_physical),
        cmocka_unit_test(test_physical_winners),
        cmocka_unit_test(test_load_winner),
        cmocka_unit_test(test_cruise_margin),
        cmocka_unit_test(test_gradient_local),
        cmocka_unit_test(test_screen_local),
        cmocka_unit_test(test_prices),
    };
    return cmocka_run_group_tests(tests, NULL, NULL);
}
