/* test_sim.c: the sim module (ARKODE ERKStep, Dormand-Prince 5(4)).
 *
 * Oracle: for the linear laws the response is x(t) = exp(A_cl t) x0; the
 * matrix exponential is computed here by scaling and squaring with a
 * Taylor series (Moler & Van Loan 2003, SIAM Review 45:3-49, method 3),
 * independent of the module.  Benchmark bicycle: Meijaard et al. 2007,
 * Table 1; its eigenvalues (Table 2 / Fig. 3): at 5 m/s weave
 * -0.775 +- 4.465i, capsize -0.323, caster -14.08; weave speed 4.292 m/s,
 * capsize speed 6.024 m/s.  Initial state and grid of the seed lab:
 * x0 = [5 deg, -2 deg, 0, 0], 0 to 5 s every 0.01 s.
 */
#include "bike_test.h"

#include <pthread.h>
#include <sched.h>
#include <stdatomic.h>
#include <stdlib.h>
#include <string.h>
#include <time.h>

#include "bike_eig.h"
#include "bike_model.h"
#include "bike_numeric.h"
#include "bike_params.h"
#include "bike_sim.h"
static const double DEG = BIKE_PI / 180.0;

/* Stabilizing gains found from the closed-loop eigenvalues (checked in
 * test_gains_stabilize): negative k steers into the fall. */
static const double K_ROLL_RATE_2 = -25.0;  /* N m s/rad at 2 m/s */
static const double K_ROLL_ANGLE_8 = -10.0; /* N m/rad at 8 m/s */

static void benchmark(bike_model *m)
{
    bike_params p;
    bike_err err;

    bike_params_benchmark(&p);
    assert_int_equal(bike_model_from_params(&p, m, &err), BIKE_OK);
}

/* ---- matrix exponential (the oracle) --------------------------------- */

static void matmul(const double a[16], const double b[16], double c[16])
{
    double t[16];
    int i, j, k;

    for (i = 0; i < 4; i++) {
        for (j = 0; j < 4; j++) {
            double s = 0.0;
            for (k = 0; k < 4; k++) {
                s += a[4 * i + k] * b[4 * k + j];
            }
            t[4 * i + j] = s;
        }
    }
    memcpy(c, t, sizeof(t));
}

/* E = exp(A t): scale by 2^-s so that ||A t / 2^s||_inf <= 1/2, sum the
 * Taylor series until the terms stop mattering, square s times. */
static void expm(const double A[16], double t, double E[16])
{
    double S[16], term[16], norm = 0.0, scale;
    int i, j, s = 0, n;

    for (i = 0; i < 4; i++) {
        double r = 0.0;
        for (j = 0; j < 4; j++) {
            r += fabs(A[4 * i + j] * t);
        }
        norm = fmax(norm, r);
    }
    while (norm > 0.5) {
        norm /= 2.0;
        s++;
    }
    scale = ldexp(t, -s);
    for (i = 0; i < 16; i++) {
        S[i] = A[i] * scale;
        E[i] = (i % 5 == 0) ? 1.0 : 0.0;
        term[i] = E[i];
    }
    for (n = 1; n <= 30; n++) {
        matmul(term, S, term);
        for (i = 0; i < 16; i++) {
            term[i] /= (double)n;
            E[i] += term[i];
        }
    }
    for (i = 0; i < s; i++) {
        matmul(E, E, E);
    }
}

/* A - B[:,1] k C, built here from A(v) and B without the module. */
static void closed_loop(const bike_model *m, double v, bike_control c,
                        double k, double Acl[16])
{
    double B[8];
    int i;

    bike_model_A(m, v, Acl);
    bike_model_B(m, B);
    for (i = 0; i < 4; i++) {
        if (c == BIKE_CONTROL_ROLL_RATE) {
            Acl[4 * i + 2] -= B[2 * i + 1] * k;
        } else if (c == BIKE_CONTROL_ROLL_ANGLE) {
            Acl[4 * i + 0] -= B[2 * i + 1] * k;
        }
    }
}

static void run_ok(const bike_model *m, const bike_sim_opts *o,
                   bike_sim_result *r)
{
    bike_err err;
    int st = bike_sim_run(m, o, r, &err);

    if (st != BIKE_OK) {
        print_error("bike_sim_run: %s\n", err.msg);
    }
    assert_int_equal(st, BIKE_OK);
    assert_int_equal(r->failed, 0);
}

/* Every output time of ARKODE against exp(A_cl t) x0, within 1e-7 of each
 * state's peak. */
static void check_oracle(double v, bike_control c, double k)
{
    bike_model m;
    bike_sim_opts o;
    bike_sim_result r;
    double Acl[16], peak[4] = {0, 0, 0, 0}, maxerr[4] = {0, 0, 0, 0};
    double *ex;
    size_t i;
    int j, l;

    benchmark(&m);
    bike_sim_defaults(&o);
    o.speed = v;
    o.control = c;
    o.gain = k;
    run_ok(&m, &o, &r);
    assert_int_equal(r.n, 501); /* 0 to 5 s every 0.01 s */
    assert_close(r.t[500], 5.0, 0.0, 0.0);
    assert_close(r.t[137], 1.37, 1e-15, 0.0);
    closed_loop(&m, v, c, k, Acl);
    ex = malloc(4 * r.n * sizeof(*ex));
    assert_non_null(ex);
    for (i = 0; i < r.n; i++) {
        double E[16];
        expm(Acl, r.t[i], E);
        for (j = 0; j < 4; j++) {
            double s = 0.0;
            for (l = 0; l < 4; l++) {
                s += E[4 * j + l] * o.x0[l];
            }
            ex[4 * i + j] = s;
            peak[j] = fmax(peak[j], fabs(s));
        }
    }
    for (i = 0; i < r.n; i++) {
        double T = (c == BIKE_CONTROL_ROLL_RATE)    ? -k * r.x[4 * i + 2]
                   : (c == BIKE_CONTROL_ROLL_ANGLE) ? -k * r.x[4 * i]
                                                    : 0.0;
        for (j = 0; j < 4; j++) {
            maxerr[j] = fmax(maxerr[j], fabs(r.x[4 * i + j] - ex[4 * i + j]));
        }
        assert_close(r.u[2 * i], 0.0, 0.0, 0.0);
        assert_close(r.u[2 * i + 1], T, 1e-15, 0.0);
    }
    for (j = 0; j < 4; j++) {
        if (maxerr[j] > 1e-7 * peak[j]) {
            print_error("v = %g, state %d: max error %.3g, peak %.3g\n", v,
                        j, maxerr[j], peak[j]);
        }
        assert_true(maxerr[j] <= 1e-7 * peak[j]);
    }
    free(ex);
    bike_sim_result_free(&r);
}

static void test_oracle_none_2(void **state)
{
    (void)state;
    check_oracle(2.0, BIKE_CONTROL_NONE, 0.0); /* unstable weave */
}

static void test_oracle_none_4_5(void **state)
{
    (void)state;
    check_oracle(4.5, BIKE_CONTROL_NONE, 0.0); /* just stable */
}

static void test_oracle_none_5(void **state)
{
    (void)state;
    check_oracle(5.0, BIKE_CONTROL_NONE, 0.0); /* stable */
}

static void test_oracle_none_8(void **state)
{
    (void)state;
    check_oracle(8.0, BIKE_CONTROL_NONE, 0.0); /* capsize unstable */
}

static void test_oracle_roll_rate_2(void **state)
{
    (void)state;
    check_oracle(2.0, BIKE_CONTROL_ROLL_RATE, K_ROLL_RATE_2);
}

static void test_oracle_roll_angle_8(void **state)
{
    (void)state;
    check_oracle(8.0, BIKE_CONTROL_ROLL_ANGLE, K_ROLL_ANGLE_8);
}

/* The chosen gains stabilize (all Re < 0) within the seed lab's human
 * bandwidth (|Im| <= 10 rad/s), while the open loop at those speeds is
 * unstable; the module's closed-loop matrix equals the test's. */
static void test_gains_stabilize(void **state)
{
    static const struct {
        double v;
        bike_control c;
        double k;
    } CASES[] = {{2.0, BIKE_CONTROL_ROLL_RATE, -25.0},
                 {8.0, BIKE_CONTROL_ROLL_ANGLE, -10.0}};
    bike_model m;
    bike_eig_ws *ws = bike_eig_ws_alloc();
    size_t n;
    int j;

    (void)state;
    assert_non_null(ws);
    benchmark(&m);
    for (n = 0; n < 2; n++) {
        double A[16], A2[16], re[4], im[4], open = -HUGE_VAL;
        bike_sim_opts o;
        bike_err err;
        bike_sim_defaults(&o);
        o.speed = CASES[n].v;
        o.control = CASES[n].c;
        o.gain = CASES[n].k;
        assert_int_equal(bike_sim_closed_loop(&m, &o, A, &err), BIKE_OK);
        closed_loop(&m, CASES[n].v, CASES[n].c, CASES[n].k, A2);
        assert_memory_equal(A, A2, sizeof(A));
        assert_int_equal(bike_eig_values(ws, A, re, im), BIKE_OK);
        for (j = 0; j < 4; j++) {
            assert_true(re[j] < -0.5);
            assert_true(fabs(im[j]) <= 10.0);
        }
        bike_model_A(&m, CASES[n].v, A);
        assert_int_equal(bike_eig_values(ws, A, re, im), BIKE_OK);
        for (j = 0; j < 4; j++) {
            open = fmax(open, re[j]);
        }
        assert_true(open > 0.0);
        /* The opposite sign steers away from the fall: unstable. */
        o.gain = -CASES[n].k;
        assert_int_equal(bike_sim_closed_loop(&m, &o, A, &err), BIKE_OK);
        assert_int_equal(bike_eig_values(ws, A, re, im), BIKE_OK);
        assert_true(fmax(fmax(re[0], re[1]), fmax(re[2], re[3])) > 0.0);
    }
    bike_eig_ws_free(ws);
}

/* Largest real part and the frequency of the eigenvalue that has it. */
static void slowest(const bike_model *m, double v, double *re_max,
                    double *im_of)
{
    bike_eig_ws *ws = bike_eig_ws_alloc();
    double A[16], re[4], im[4];
    int j;

    assert_non_null(ws);
    bike_model_A(m, v, A);
    assert_int_equal(bike_eig_values(ws, A, re, im), BIKE_OK);
    *re_max = -HUGE_VAL;
    *im_of = 0.0;
    for (j = 0; j < 4; j++) {
        if (re[j] > *re_max) {
            *re_max = re[j];
            *im_of = fabs(im[j]);
        }
    }
    bike_eig_ws_free(ws);
}

/* Stable range, real slowest eigenvalue (5 m/s: capsize -0.3229): once the
 * weave (-0.775) has died out, phi decays at exactly that rate. */
static void test_decay_rate_real(void **state)
{
    bike_model m;
    bike_sim_opts o;
    bike_sim_result r;
    double re, im, rate;

    (void)state;
    benchmark(&m);
    slowest(&m, 5.0, &re, &im);
    assert_true(re < 0.0);
    assert_close(im, 0.0, 0.0, 0.0);
    bike_sim_defaults(&o);
    o.speed = 5.0;
    o.duration = 25.0;
    run_ok(&m, &o, &r);
    /* rows 1500 and 2500: t = 15 s and 25 s */
    assert_close(r.t[1500], 15.0, 1e-14, 0.0);
    rate = log(fabs(r.x[4 * 2500] / r.x[4 * 1500])) / 10.0;
    assert_close(rate, re, 0.01, 0.0);
    assert_true(fabs(r.x[4 * 2500]) < 0.1 * fabs(o.x0[0]));
    bike_sim_result_free(&r);
}

/* Successive local maxima of phi after t_from: times and values. */
static size_t maxima(const bike_sim_result *r, double t_from, double *t,
                     double *val, size_t cap)
{
    size_t i, n = 0;

    for (i = 1; (i + 1 < r->n) && (n < cap); i++) {
        double a = r->x[4 * (i - 1)], b = r->x[4 * i], c = r->x[4 * (i + 1)];
        if ((r->t[i] >= t_from) && (b > a) && (b >= c) && (b > 0.0)) {
            t[n] = r->t[i];
            val[n] = b;
            n++;
        }
    }
    return n;
}

/* Stable range, oscillatory slowest pair (4.5 m/s: weave -0.263 +-
 * 3.727i, capsize -0.725): the peaks of phi decay at Re(weave). */
static void test_decay_rate_weave(void **state)
{
    bike_model m;
    bike_sim_opts o;
    bike_sim_result r;
    double re, im, t[64], pk[64], rate;
    size_t n;

    (void)state;
    benchmark(&m);
    slowest(&m, 4.5, &re, &im);
    assert_true((re < 0.0) && (im > 1.0));
    bike_sim_defaults(&o);
    o.speed = 4.5;
    o.duration = 25.0;
    run_ok(&m, &o, &r);
    n = maxima(&r, 10.0, t, pk, 64);
    assert_true(n >= 5);
    rate = log(pk[n - 1] / pk[0]) / (t[n - 1] - t[0]);
    assert_close(rate, re, 0.01, 0.0);
    bike_sim_result_free(&r);
}

/* Zero crossings of phi (either way), linearly interpolated: half a
 * period apart for a pure (growing or decaying) oscillation. */
static size_t crossings(const bike_sim_result *r, double t_from,
                           double *t, size_t cap)
{
    size_t i, n = 0;

    for (i = 1; (i < r->n) && (n < cap); i++) {
        double a = r->x[4 * (i - 1)], b = r->x[4 * i];
        if ((r->t[i] >= t_from) && ((a < 0.0) != (b < 0.0))) {
            t[n++] = r->t[i - 1] + (r->t[i] - r->t[i - 1]) * a / (a - b);
        }
    }
    return n;
}

/* Below the weave speed (3 m/s: weave +1.707 +- 2.316i) the response
 * grows and oscillates with period 2 pi / Im(weave), within 1%. */
static void test_weave_period(void **state)
{
    static const double SPEEDS[] = {2.5, 3.0, 3.5};
    bike_model m;
    size_t s;

    (void)state;
    benchmark(&m);
    for (s = 0; s < 3; s++) {
        bike_sim_opts o;
        bike_sim_result r;
        double re, im, t[32], period;
        size_t n;
        slowest(&m, SPEEDS[s], &re, &im);
        assert_true((re > 0.0) && (im > 1.0));
        bike_sim_defaults(&o);
        o.speed = SPEEDS[s];
        o.duration = 6.0;
        run_ok(&m, &o, &r);
        n = crossings(&r, 1.0, t, 32);
        assert_true(n >= 2);
        period = 2.0 * (t[n - 1] - t[0]) / (double)(n - 1);
        assert_close(period, 2.0 * BIKE_PI / im, 0.01, 0.0);
        /* it grows: the last second's peak beats the first second's */
        assert_true(fabs(r.x[4 * (r.n - 1)]) + fabs(r.x[4 * (r.n - 1) + 2]) >
                    10.0 * (fabs(o.x0[0]) + fabs(o.x0[1])));
        bike_sim_result_free(&r);
    }
}

/* Saturation: |T_delta| never exceeds the limit and the limit is active;
 * a limit that is never reached gives the unlimited result bit for bit. */
static void test_torque_limit(void **state)
{
    bike_model m;
    bike_sim_opts o;
    bike_sim_result r, big, free_;
    double peak = 0.0;
    size_t i;
    int hit = 0;

    (void)state;
    benchmark(&m);
    bike_sim_defaults(&o);
    o.speed = 2.0;
    o.control = BIKE_CONTROL_ROLL_RATE;
    o.gain = K_ROLL_RATE_2;
    run_ok(&m, &o, &free_);
    for (i = 0; i < free_.n; i++) {
        peak = fmax(peak, fabs(free_.u[2 * i + 1]));
    }
    assert_true(peak > 0.5);
    o.torque_limit = 0.25 * peak;
    run_ok(&m, &o, &r);
    for (i = 0; i < r.n; i++) {
        assert_true(fabs(r.u[2 * i + 1]) <= o.torque_limit);
        hit += (fabs(r.u[2 * i + 1]) == o.torque_limit);
    }
    assert_true(hit > 0);
    /* the saturated loop differs from the linear one */
    assert_true(fabs(r.x[4 * 50 + 2] - free_.x[4 * 50 + 2]) > 1e-6);
    o.torque_limit = 1e9;
    run_ok(&m, &o, &big);
    assert_int_equal(big.n, free_.n);
    assert_memory_equal(big.x, free_.x, 4 * free_.n * sizeof(double));
    assert_memory_equal(big.u, free_.u, 2 * free_.n * sizeof(double));
    o.torque_limit = HUGE_VAL; /* inf: no limit */
    bike_sim_result_free(&big);
    run_ok(&m, &o, &big);
    assert_memory_equal(big.x, free_.x, 4 * free_.n * sizeof(double));
    bike_sim_result_free(&r);
    bike_sim_result_free(&big);
    bike_sim_result_free(&free_);
}

/* A custom law equal to roll-rate feedback gives the built-in result. */
typedef struct law_params {
    double k;
    double fail_after; /* [s]: the law reports an error after this time */
} law_params;

static int my_law(double t, const double x[4], double u[2], void *params)
{
    const law_params *p = params;

    if (t > p->fail_after) {
        return BIKE_EFAIL;
    }
    u[0] = 0.0;
    u[1] = -p->k * x[2];
    return BIKE_OK;
}

static void test_custom_law(void **state)
{
    bike_model m;
    bike_sim_opts o;
    bike_sim_result a, b;
    law_params lp = {-25.0, HUGE_VAL};
    bike_err err;
    double A[16];

    (void)state;
    benchmark(&m);
    bike_sim_defaults(&o);
    o.speed = 2.0;
    o.control = BIKE_CONTROL_ROLL_RATE;
    o.gain = lp.k;
    run_ok(&m, &o, &a);
    o.control = BIKE_CONTROL_NONE; /* the law overrides the control */
    o.law = my_law;
    o.law_params = &lp;
    run_ok(&m, &o, &b);
    assert_memory_equal(a.x, b.x, 4 * a.n * sizeof(double));
    assert_memory_equal(a.u, b.u, 2 * a.n * sizeof(double));
    assert_int_equal(bike_sim_closed_loop(&m, &o, A, &err), BIKE_EINVAL);
    bike_sim_result_free(&b);
    /* a failing law stops the run: failure with the rows before it */
    lp.fail_after = 1.234;
    assert_int_equal(bike_sim_run(&m, &o, &b, &err), BIKE_EFAIL);
    assert_int_equal(b.failed, 1);
    assert_true((b.n > 100) && (b.n <= 124));
    assert_true(b.fail_time > 1.234 - 0.011);
    assert_true(b.fail_time <= 1.25);
    assert_non_null(strstr(err.msg, "input law"));
    bike_sim_result_free(&a);
    bike_sim_result_free(&b);
}

/* At rest (0 m/s) the bicycle falls over: the state passes 1e6 within 10
 * s; the run ends there as an outcome (a diverging linear response is a
 * result, not a failure) with the time it happened, and keeps the rows
 * before. */
static void test_blowup(void **state)
{
    bike_model m;
    bike_sim_opts o;
    bike_sim_result r;
    bike_err err;
    size_t i;
    int j;

    (void)state;
    benchmark(&m);
    bike_sim_defaults(&o);
    o.speed = 0.0;
    o.duration = 10.0;
    assert_int_equal(bike_sim_run(&m, &o, &r, &err), BIKE_OK);
    assert_int_equal(r.failed, 0);
    assert_int_equal(r.ended, 1);
    assert_int_equal(r.refused, 0);
    assert_true(r.event >= 0);
    assert_true(r.n > 10);
    assert_true(r.n < 1001);
    assert_close(r.end_time, r.event_time, 0.0, 0.0);
    /* The last row is the end, one step at most after the row before. */
    assert_close(r.t[r.n - 1], r.end_time, 0.0, 0.0);
    assert_true(r.end_time > r.t[r.n - 2]);
    assert_true(r.end_time <= r.t[r.n - 2] + o.step + 1e-12);
    assert_non_null(strstr(r.end_msg, "diverged"));
    assert_non_null(strstr(r.end_msg, " at t = "));
    for (i = 0; i + 1 < r.n; i++) {
        for (j = 0; j < 4; j++) {
            assert_true(fabs(r.x[4 * i + j]) < BIKE_SIM_BLOWUP);
        }
    }
    /* the largest state is on the bound at the end (the event's root) */
    {
        double top = 0.0;
        for (j = 0; j < 4; j++) {
            top = fmax(top, fabs(r.x[4 * (r.n - 1) + j]));
        }
        assert_close(top, BIKE_SIM_BLOWUP, 1e-9, 0.0);
    }
    bike_sim_result_free(&r);
}

/* Each bad option is rejected with its name in the message. */
static void test_bad_options(void **state)
{
    bike_model m;
    bike_sim_opts o;
    bike_sim_result r;
    bike_err err;
    int k;

    (void)state;
    benchmark(&m);
    for (k = 0; k < 16; k++) {
        const char *want = NULL;
        bike_sim_defaults(&o);
        o.speed = 5.0;
        switch (k) {
        case 0: o.speed = nan(""); want = "speed"; break;
        case 1: o.speed = HUGE_VAL; want = "speed"; break;
        case 2: o.duration = 0.0; want = "duration"; break;
        case 3: o.duration = -1.0; want = "duration"; break;
        case 4: o.duration = HUGE_VAL; want = "duration"; break;
        case 5: o.step = 0.0; want = "step"; break;
        case 6: o.step = -0.01; want = "step"; break;
        case 7: o.step = 6.0; want = "step"; break;
        case 8: o.x0[2] = nan(""); want = "x0"; break;
        case 9: o.x0[0] = 2e6; want = "x0"; break;
        case 10: o.control = BIKE_CONTROL_ROLL_RATE; o.gain = HUGE_VAL;
            want = "gain"; break;
        case 11: o.rtol = 0.0; want = "rtol"; break;
        case 12: o.atol = -1e-10; want = "atol"; break;
        case 13: o.rtol = nan(""); want = "rtol"; break;
        case 14: o.torque_limit = nan(""); want = "torque_limit"; break;
        default: o.step = 1e-9; want = "step"; break; /* too many rows */
        }
        assert_int_equal(bike_sim_run(&m, &o, &r, &err), BIKE_EINVAL);
        if (strstr(err.msg, want) == NULL) {
            print_error("case %d: '%s' lacks '%s'\n", k, err.msg, want);
        }
        assert_non_null(strstr(err.msg, want));
        assert_int_equal(r.n, 0);
        bike_sim_result_free(&r);
    }
}

/* Grid: a step that does not divide the duration ends on the duration;
 * step = duration gives two rows; the same input gives the same bits. */
static void test_grid_and_determinism(void **state)
{
    bike_model m;
    bike_sim_opts o;
    bike_sim_result a, b;

    (void)state;
    benchmark(&m);
    bike_sim_defaults(&o);
    o.speed = 4.5;
    o.duration = 1.0;
    o.step = 0.3;
    run_ok(&m, &o, &a);
    assert_int_equal(a.n, 5);
    assert_close(a.t[3], 0.9, 1e-15, 0.0);
    assert_close(a.t[4], 1.0, 0.0, 0.0);
    bike_sim_result_free(&a);
    o.step = 1.0;
    run_ok(&m, &o, &a);
    assert_int_equal(a.n, 2);
    bike_sim_result_free(&a);
    bike_sim_defaults(&o);
    o.speed = 5.0;
    run_ok(&m, &o, &a);
    run_ok(&m, &o, &b);
    assert_memory_equal(a.x, b.x, 4 * a.n * sizeof(double));
    assert_close(a.x[0], 5.0 * DEG, 0.0, 0.0);
    assert_close(a.x[1], -2.0 * DEG, 0.0, 0.0);
    bike_sim_result_free(&a);
    bike_sim_result_free(&b);
}

/* ---- a second system: the driver is generic ----------------------------- */

/* A damped oscillator q'' + 2 zeta w q' + w^2 q = T_delta (unit mass),
 * state [q, q'], seen as a bicycle that only rolls: phi = q, phi_dot = q'.
 * Closed form (e.g. Meirovitch, Elements of Vibration Analysis, 1986,
 * eq. 2.40): with s = zeta w and wd = w sqrt(1 - zeta^2),
 *     q(t) = e^(-s t) (q0 cos(wd t) + (v0 + s q0) / wd sin(wd t)).
 * Roll-rate feedback T_delta = -k phi_dot adds k to the damping 2 zeta w,
 * so the same closed form holds with zeta' = zeta + k / (2 w). */
typedef struct osc {
    double w, zeta;
    double q_stop; /* event: q reaches q_stop (a non-failing end) */
    int fail_after; /* rhs calls before the rhs fails; < 0: never */
    int refuse_negative; /* the rhs refuses q < 0 (BIKE_SIM_REFUSED) */
    int refusals;   /* how many times it did */
    long calls;     /* right-hand sides evaluated */
    double out_fail_at; /* the outputs fail from this time on; 0: never */
} osc;

static const char *const OSC_OUT[] = {"energy"};
static const char *const OSC_UNIT[] = {"J/kg"};

static int osc_rhs(double t, const double *x, const double u[2], double *dx,
                   void *params)
{
    osc *p = params;

    (void)t;
    p->calls++;
    if (p->fail_after == 0) {
        return BIKE_EFAIL;
    }
    if (p->fail_after > 0) {
        p->fail_after--;
    }
    if (p->refuse_negative && (x[0] < 0.0)) {
        p->refusals++;
        return BIKE_SIM_REFUSED;
    }
    dx[0] = x[1];
    dx[1] = -2.0 * p->zeta * p->w * x[1] - p->w * p->w * x[0] + u[1];
    return BIKE_OK;
}

static void osc_view(const double *x, double v[4], void *params)
{
    (void)params;
    v[0] = x[0];
    v[1] = 0.0;
    v[2] = x[1];
    v[3] = 0.0;
}

static int osc_init(const bike_sim_opts *o, double *x0, void *params,
                    bike_err *err)
{
    (void)params;
    (void)err;
    x0[0] = o->x0[0];
    x0[1] = o->x0[2];
    return BIKE_OK;
}

static int osc_energy(double t, const double *x, const double u[2],
                      double *y, void *params)
{
    const osc *p = params;

    (void)u;
    if ((p->out_fail_at > 0.0) && (t >= p->out_fail_at)) {
        return BIKE_EFAIL;
    }
    y[0] = 0.5 * x[1] * x[1] + 0.5 * p->w * p->w * x[0] * x[0];
    return BIKE_OK;
}

static int osc_events(double t, const double *x, const double u[2],
                      double *g, void *params)
{
    const osc *p = params;

    (void)t;
    (void)u;
    g[0] = x[0] - p->q_stop;
    return BIKE_OK;
}

static const bike_sim_event_def OSC_EVENT[] = {{"q reached q_stop", 0, 0}};

static void osc_system(osc *p, bike_sim_system *sys, int with_event)
{
    memset(sys, 0, sizeof(*sys));
    sys->name = "damped oscillator";
    sys->n = 2;
    sys->rhs = osc_rhs;
    sys->view = osc_view;
    sys->init = osc_init;
    sys->nout = 1;
    sys->out_names = OSC_OUT;
    sys->out_units = OSC_UNIT;
    sys->outputs = osc_energy;
    if (with_event) {
        sys->nevent = 1;
        sys->event_defs = OSC_EVENT;
        sys->events = osc_events;
    }
    sys->params = p;
}

static void osc_exact(double w, double zeta, double q0, double v0, double t,
                      double *q, double *v)
{
    double s = zeta * w, wd = w * sqrt(1.0 - zeta * zeta);
    double a = q0, b = (v0 + s * q0) / wd, e = exp(-s * t);
    double c = cos(wd * t), sn = sin(wd * t);

    *q = e * (a * c + b * sn);
    *v = e * (-s * (a * c + b * sn) + wd * (-a * sn + b * c));
}

/* The oscillator through the driver: every row equals the closed form
 * (to the integrator's tolerances), the state, view and energy output are
 * where the result says, and roll-rate feedback (a bicycle law) acts on
 * it as extra damping. */
static void test_system_oscillator(void **state)
{
    osc p = {2.3, 0.15, -10.0, -1, 0, 0, 0, 0.0};
    bike_sim_system sys;
    bike_sim_opts o;
    bike_sim_result r;
    bike_err err;
    double maxerr = 0.0;
    size_t i;
    int law;

    (void)state;
    for (law = 0; law < 2; law++) {
        double zeta = p.zeta;
        osc_system(&p, &sys, 0);
        bike_sim_defaults(&o);
        o.duration = 6.0;
        o.x0[0] = 0.3;
        o.x0[1] = 0.0;
        o.x0[2] = -0.7;
        if (law == 1) {
            o.control = BIKE_CONTROL_ROLL_RATE;
            o.gain = 0.9;
            zeta += o.gain / (2.0 * p.w);
        }
        assert_int_equal(bike_sim_integrate(&sys, &o, &r, &err), BIKE_OK);
        assert_int_equal(r.n, 601);
        assert_int_equal(r.nstate, 2);
        assert_int_equal(r.nout, 1);
        assert_string_equal(r.out_names[0], "energy");
        assert_true(r.state != r.x);
        assert_int_equal(r.event, -1);
        assert_int_equal(r.failed, 0);
        for (i = 0; i < r.n; i++) {
            double q, v;
            osc_exact(p.w, zeta, 0.3, -0.7, r.t[i], &q, &v);
            maxerr = fmax(maxerr, fabs(r.x[4 * i] - q));
            assert_close(r.x[4 * i], q, 0.0, 1e-7);
            assert_close(r.x[4 * i + 2], v, 0.0, 1e-7);
            assert_close(r.state[2 * i], r.x[4 * i], 0.0, 0.0);
            assert_close(r.state[2 * i + 1], r.x[4 * i + 2], 0.0, 0.0);
            assert_close(r.x[4 * i + 1], 0.0, 0.0, 0.0);
            assert_close(r.y[i], 0.5 * v * v + 0.5 * p.w * p.w * q * q,
                         0.0, 1e-7);
            assert_close(r.u[2 * i + 1],
                         (law == 1) ? -o.gain * r.x[4 * i + 2] : 0.0, 0.0,
                         0.0);
        }
        bike_sim_result_free(&r);
    }
    print_message("oscillator: max |q - closed form| = %.2g\n", maxerr);
}

/* A scheduled gain (bike_sim_opts.gain_at) reads the system's speed
 * (bike_sim_system.speed) at every evaluation: the oscillator's "speed"
 * here is 2 + q, the gain 0.3 v, so every row's steer torque is -0.3 (2 +
 * q) q'; without the system's speed the gain is the run's, 0.3 o.speed;
 * and the saturation still applies. */
static double osc_speed(const double *x, void *params)
{
    (void)params;
    return 2.0 + x[0];
}

static double gain_03(double v, void *params)
{
    (void)params;
    return 0.3 * v;
}

static void test_scheduled_gain(void **state)
{
    osc p = {2.3, 0.15, -10.0, -1, 0, 0, 0, 0.0};
    bike_sim_system sys;
    bike_sim_opts o;
    bike_sim_result r;
    bike_err err;
    size_t i;
    int pass;

    (void)state;
    for (pass = 0; pass < 3; pass++) {
        osc_system(&p, &sys, 0);
        if (pass != 1) {
            sys.speed = osc_speed;
        }
        bike_sim_defaults(&o);
        o.speed = 4.0;
        o.x0[0] = 0.3;
        o.x0[2] = -0.7;
        o.control = BIKE_CONTROL_ROLL_RATE;
        o.gain = 123.0; /* not used: gain_at is */
        o.gain_at = gain_03;
        if (pass == 2) {
            o.torque_limit = 0.1;
        }
        assert_int_equal(bike_sim_integrate(&sys, &o, &r, &err), BIKE_OK);
        for (i = 0; i < r.n; i++) {
            double k = 0.3 * ((pass != 1) ? 2.0 + r.state[2 * i] : o.speed);
            double T = -k * r.x[4 * i + 2];
            if (pass == 2) {
                T = fmax(-0.1, fmin(0.1, T));
            }
            assert_close(r.u[2 * i + 1], T, 1e-15, 0.0);
        }
        bike_sim_result_free(&r);
    }
}

/* The oscillator's event (q reaching q_stop) ended the run at t0 (within
 * tol), not as a failure, and the last row is the last grid time before
 * it. */
static void check_event_end(const bike_sim_result *r, double t0,
                            double step, double tol)
{
    assert_int_equal(r->event, 0);
    assert_int_equal(r->failed, 0);
    assert_close(r->event_time, t0, 0.0, tol);
    assert_true(r->t[r->n - 1] <= r->event_time);
    assert_true(r->t[r->n - 1] > r->event_time - step - 1e-12);
}

/* Events end the run where the closed form says: q first reaches 0 at
 * wd t = pi/2 + atan2(b, a) (a, b as in osc_exact); a non-failing event
 * is an outcome (BIKE_OK).  A right-hand side that fails, and systems
 * without what they need, are errors with a message. */
static void test_system_events_and_errors(void **state)
{
    osc p = {2.3, 0.15, 0.0, -1, 0, 0, 0, 0.0};
    bike_sim_system sys;
    bike_sim_opts o;
    bike_sim_result r;
    bike_err err;
    double s = p.zeta * p.w, wd = p.w * sqrt(1.0 - p.zeta * p.zeta);
    double a = 0.3, b = (-0.7 + s * 0.3) / wd;
    double t0 = (0.5 * BIKE_PI + atan2(b, a)) / wd;

    (void)state;
    osc_system(&p, &sys, 1);
    bike_sim_defaults(&o);
    o.x0[0] = 0.3;
    o.x0[2] = -0.7;
    assert_int_equal(bike_sim_integrate(&sys, &o, &r, &err), BIKE_OK);
    check_event_end(&r, t0, o.step, 1e-6);
    bike_sim_result_free(&r);

    p.fail_after = 50;
    osc_system(&p, &sys, 0);
    assert_int_equal(bike_sim_integrate(&sys, &o, &r, &err), BIKE_EFAIL);
    assert_int_equal(r.failed, 1);
    assert_non_null(strstr(err.msg, "damped oscillator"));
    assert_true(r.n >= 1);
    bike_sim_result_free(&r);

    p.fail_after = -1;
    osc_system(&p, &sys, 0);
    sys.init = NULL; /* n = 2 < 4 needs its own initial state */
    assert_int_equal(bike_sim_integrate(&sys, &o, &r, &err), BIKE_EINVAL);
    assert_non_null(strstr(err.msg, "initial state"));
    osc_system(&p, &sys, 0);
    sys.outputs = NULL;
    assert_int_equal(bike_sim_integrate(&sys, &o, &r, &err), BIKE_EINVAL);
    assert_int_equal(r.n, 0);
}

/* A run of many rows computes its outputs on a thread beside the
 * integration (sim.c, OUT_THREAD_ROWS = 4096): every row's outputs are
 * those of its own stored state, bit for bit; and a row whose outputs fail
 * ends the run there, even when an event came later in the integration,
 * as with the outputs computed in line (501 rows).  The same with rows
 * interpolated between steps (50,001 rows), where an event also ends the
 * rows at the closed form's time. */
static void test_outputs_beside(void **state)
{
    const double step[3] = {0.01, 1e-3, 1e-4}; /* 501 rows in line, 5001
                                                  and 50001 beside */
    const size_t nrows[3] = {501, 5001, 50001};
    const double wd = 2.3 * sqrt(1.0 - 0.15 * 0.15);
    const double b = (-0.7 + 0.15 * 2.3 * 0.3) / wd;
    const double t0 = (0.5 * BIKE_PI + atan2(b, 0.3)) / wd;
    osc p = {2.3, 0.15, -10.0, -1, 0, 0, 0, 0.0};
    bike_sim_system sys;
    bike_sim_opts o;
    bike_sim_result r;
    bike_err err;
    size_t i, k;

    (void)state;
    for (k = 0; k < 3; k++) {
        osc_system(&p, &sys, 0);
        bike_sim_defaults(&o);
        o.step = step[k];
        o.x0[0] = 0.3;
        o.x0[2] = -0.7;
        p.out_fail_at = 0.0;
        assert_int_equal(bike_sim_integrate(&sys, &o, &r, &err), BIKE_OK);
        assert_int_equal(r.n, nrows[k]);
        for (i = 0; i < r.n; i++) {
            const double *x = &r.state[2 * i];
            double e = 0.5 * x[1] * x[1] + 0.5 * p.w * p.w * x[0] * x[0];
            if (r.y[i] != e) {
                fail_msg("row %zu of %zu: energy %.17g, its state's %.17g",
                         i, r.n, r.y[i], e);
            }
        }
        bike_sim_result_free(&r);

        /* Failing from t = 0.2 s; q first reaches 0 at 0.375 s, as in
         * test_system_events_and_errors. */
        p.q_stop = 0.0;
        p.out_fail_at = 0.2 - 1e-9;
        osc_system(&p, &sys, 1);
        assert_int_equal(bike_sim_integrate(&sys, &o, &r, &err),
                         BIKE_EFAIL);
        assert_int_equal(r.failed, 1);
        assert_int_equal(r.n, (size_t)llround(0.2 / o.step) + 1);
        assert_close(r.fail_time, 0.2, 1e-12, 0.0);
        assert_string_equal(r.fail_msg, "the outputs failed at t = 0.2 s");
        assert_string_equal(err.msg, r.fail_msg);
        assert_int_equal(r.event, -1);
        assert_int_equal(r.ended, 0);
        assert_true(isnan(r.event_time));
        bike_sim_result_free(&r);

        /* Failing from 1 s: the event at 0.375 s ends the run first. */
        p.out_fail_at = 1.0;
        osc_system(&p, &sys, 1);
        assert_int_equal(bike_sim_integrate(&sys, &o, &r, &err), BIKE_OK);
        check_event_end(&r, t0, o.step, 1e-8);
        bike_sim_result_free(&r);
        p.q_stop = -10.0;
    }
}

/* The oscillator whose outputs record which thread computed them: the
 * worker's wait until the thread that called bike_sim_integrate has
 * computed a row (10 s at most, once), so the rows left when the
 * integration ends must be shared for the run to go on. */
typedef struct osc_shared {
    osc o; /* first: the oscillator's functions take the pointer */
    pthread_t caller;
    atomic_long caller_rows, worker_rows;
    atomic_int gave_up; /* the wait passed 10 s: no more waits */
} osc_shared;

static int osc_energy_shared(double t, const double *x, const double u[2],
                             double *y, void *params)
{
    osc_shared *p = params;

    if (pthread_equal(pthread_self(), p->caller)) {
        atomic_fetch_add(&p->caller_rows, 1);
    } else {
        time_t t0 = time(NULL);
        while ((atomic_load(&p->caller_rows) < 2) &&
               !atomic_load(&p->gave_up)) {
            if (difftime(time(NULL), t0) > 10.0) {
                atomic_store(&p->gave_up, 1);
            }
            (void)sched_yield();
        }
        atomic_fetch_add(&p->worker_rows, 1);
    }
    return osc_energy(t, x, u, y, &p->o);
}

/* When the integration ends, the integrating thread computes the rows
 * the worker has not taken beside it (row 0 is its own in any case):
 * every row's outputs, the same numbers; a row failing late ends the run
 * there as in line, whichever thread met it. */
static void test_outputs_shared(void **state)
{
    osc_shared p;
    bike_sim_system sys;
    bike_sim_opts o;
    bike_sim_result r;
    bike_err err;
    size_t i;
    int k;

    (void)state;
    for (k = 0; k < 2; k++) {
        memset(&p, 0, sizeof(p));
        p.o.w = 2.3;
        p.o.zeta = 0.15;
        p.o.q_stop = -10.0;
        p.o.fail_after = -1;
        p.o.out_fail_at = (k == 0) ? 0.0 : 4.9 - 1e-9;
        p.caller = pthread_self();
        atomic_init(&p.caller_rows, 0);
        atomic_init(&p.worker_rows, 0);
        atomic_init(&p.gave_up, 0);
        osc_system(&p.o, &sys, 0);
        sys.outputs = osc_energy_shared;
        sys.params = &p;
        bike_sim_defaults(&o);
        o.step = 1e-4;
        o.x0[0] = 0.3;
        o.x0[2] = -0.7;
        assert_int_equal(bike_sim_integrate(&sys, &o, &r, &err),
                         (k == 0) ? BIKE_OK : BIKE_EFAIL);
        /* The row 0 and at least one block after the integration. */
        assert_true(atomic_load(&p.caller_rows) > 1);
        if (k == 0) {
            assert_int_equal(r.n, 50001);
            assert_int_equal(atomic_load(&p.caller_rows) +
                                 atomic_load(&p.worker_rows),
                             50001);
        } else {
            assert_int_equal(r.n, 49001);
            assert_int_equal(r.failed, 1);
            assert_string_equal(r.fail_msg,
                                "the outputs failed at t = 4.9 s");
        }
        for (i = 0; i + (size_t)k < r.n; i++) { /* before the failed */
            const double *x = &r.state[2 * i];
            double e = 0.5 * x[1] * x[1] + 0.5 * 2.3 * 2.3 * x[0] * x[0];
            if (r.y[i] != e) {
                fail_msg("row %zu of %zu: energy %.17g, its state's %.17g",
                         i, r.n, r.y[i], e);
            }
        }
        bike_sim_result_free(&r);
    }
}

static void osc_refusal(char *msg, size_t cap, void *params)
{
    (void)params;
    (void)snprintf(msg, cap, "q left the domain q >= 0");
}

/* Below BIKE_SIM_DENSE_STEP the rows are interpolated between the
 * integrator's steps, from each step's interpolant built once: a grid 100
 * times finer than the default costs fewer right-hand sides than the
 * default grid (whose rows are stop times, a step of six each; ARKODE's
 * own interpolation at each output time would cost two more a row), its rows
 * are as close to the closed form as the integrator's tolerances ask (the
 * default grid's rows, steps of at most 10 ms, are closer still), and
 * they agree with the default grid's at the common times. */
static void test_interpolated_rows(void **state)
{
    osc p = {2.3, 0.15, -10.0, -1, 0, 0, 0, 0.0};
    bike_sim_system sys;
    bike_sim_opts o;
    bike_sim_result r[2];
    bike_err err;
    const double step[2] = {0.01, 1e-4};
    double maxerr[2] = {0.0, 0.0};
    long calls[2];
    size_t i, k;

    (void)state;
    for (k = 0; k < 2; k++) {
        osc_system(&p, &sys, 0);
        bike_sim_defaults(&o);
        o.duration = 6.0;
        o.step = step[k];
        o.x0[0] = 0.3;
        o.x0[2] = -0.7;
        p.calls = 0;
        assert_int_equal(bike_sim_integrate(&sys, &o, &r[k], &err), BIKE_OK);
        calls[k] = p.calls;
        for (i = 0; i < r[k].n; i++) {
            double q, v;
            osc_exact(p.w, p.zeta, 0.3, -0.7, r[k].t[i], &q, &v);
            maxerr[k] = fmax(maxerr[k], fabs(r[k].x[4 * i] - q));
            maxerr[k] = fmax(maxerr[k], fabs(r[k].x[4 * i + 2] - v));
        }
    }
    print_message("rows %zu and %zu: %ld and %ld right-hand sides; largest "
                  "error against the closed form %.3g and %.3g\n",
                  r[0].n, r[1].n, calls[0], calls[1], maxerr[0], maxerr[1]);
    assert_int_equal(r[0].n, 601);
    assert_int_equal(r[1].n, 60001);
    assert_true(calls[1] < calls[0]);
    assert_true(maxerr[0] < 1e-8);
    assert_true(maxerr[1] < 1e-8);
    assert_true(step[0] >= BIKE_SIM_DENSE_STEP);
    assert_true(step[1] < BIKE_SIM_DENSE_STEP);
    for (i = 0; i < r[0].n; i++) {
        assert_close(r[1].t[100 * i], r[0].t[i], 0.0, 1e-12);
        assert_close(r[1].x[4 * 100 * i], r[0].x[4 * i], 0.0, 1e-8);
        assert_close(r[1].x[4 * 100 * i + 2], r[0].x[4 * i + 2], 0.0, 1e-8);
    }
    bike_sim_result_free(&r[0]);
    bike_sim_result_free(&r[1]);
}

/* A right-hand side that refuses states (BIKE_SIM_REFUSED) outside its
 * domain q >= 0: the integrator's trial stages cross q = 0 before the
 * solution does, and the run ends as an outcome where the solution
 * reaches it, which is where the event of test_system_events_and_errors
 * fires (the closed form's first zero t0), within the driver's
 * BIKE_SIM_REFUSE_TOL output steps; the rows before it are those of the
 * unrefused run, bit for bit up to the refused step.  Without a refusal
 * text the system's name is used. */
static void system_refusal(double step)
{
    osc p = {2.3, 0.15, -10.0, -1, 1, 0, 0, 0.0};
    bike_sim_system sys;
    bike_sim_opts o;
    bike_sim_result r, free_run;
    bike_err err;
    double s = p.zeta * p.w, wd = p.w * sqrt(1.0 - p.zeta * p.zeta);
    double a = 0.3, b = (-0.7 + s * 0.3) / wd;
    double t0 = (0.5 * BIKE_PI + atan2(b, a)) / wd;
    size_t i;

    bike_sim_defaults(&o);
    o.step = step;
    o.x0[0] = 0.3;
    o.x0[2] = -0.7;
    osc_system(&p, &sys, 0);
    sys.refusal = osc_refusal;
    assert_int_equal(bike_sim_integrate(&sys, &o, &r, &err), BIKE_OK);
    print_message("refusal (rows every %g s): ended at %.12g s, "
                  "closed-form zero %.12g s, %d refused evaluations\n",
                  step, r.end_time, t0, p.refusals);
    assert_int_equal(r.ended, 1);
    assert_int_equal(r.refused, 1);
    assert_int_equal(r.failed, 0);
    assert_int_equal(r.event, -1);
    assert_true(p.refusals > 0);
    assert_true(r.end_time <= t0 + 1e-7);
    assert_true(r.end_time > t0 - BIKE_SIM_REFUSE_TOL * o.step - 1e-7);
    /* The rows end where the run does, at the boundary q = 0. */
    assert_close(r.t[r.n - 1], r.end_time, 0.0, 0.0);
    assert_true(r.t[r.n - 2] > r.end_time - o.step - 1e-12);
    assert_close(r.x[4 * (r.n - 1)], 0.0, 0.0, 1e-6);
    assert_non_null(strstr(r.end_msg, "q left the domain q >= 0 at t = "));
    /* The rows before the end are those of the run without a domain. */
    p.refuse_negative = 0;
    osc_system(&p, &sys, 0);
    assert_int_equal(bike_sim_integrate(&sys, &o, &free_run, &err), BIKE_OK);
    assert_int_equal(free_run.ended, 0);
    assert_true(free_run.n > r.n);
    for (i = 0; i + 1 < r.n; i++) {
        /* Rows before the step that was refused are interpolated from the
         * same steps; the rows while the boundary is closed in on (within
         * a step, far below 0.1 s here, of the end) from shorter steps, so
         * they agree within the tolerances only. */
        double tol = (r.t[i] < r.end_time - 0.1) ? 0.0 : 1e-9;
        assert_close(r.x[4 * i], free_run.x[4 * i], 0.0, tol);
        assert_close(r.x[4 * i + 2], free_run.x[4 * i + 2], 0.0, tol);
    }
    bike_sim_result_free(&free_run);
    bike_sim_result_free(&r);
    /* No text: the system's name says who refused. */
    p.refuse_negative = 1;
    osc_system(&p, &sys, 0);
    assert_int_equal(bike_sim_integrate(&sys, &o, &r, &err), BIKE_OK);
    assert_non_null(strstr(r.end_msg, "damped oscillator refused the state"));
    bike_sim_result_free(&r);
}

/* The same with the default grid (a stop time at every row) and with
 * interpolated rows (below BIKE_SIM_DENSE_STEP). */
static void test_system_refusal(void **state)
{
    (void)state;
    system_refusal(BIKE_SIM_STEP);
    system_refusal(1e-4);
}

/* ---- switching events and events past at the start ------------------- */

/* The damped oscillator stored in coordinates that switch: x = [s q, s
 * q', s] with the sign s = +1 or -1 (x[2], constant between switches).
 * The event switches s where q reaches +0.1 (from s = +1) or -0.1 (from
 * s = -1): the change rewrites x for the new sign, the same motion.  An
 * end event stops the run where t reaches t_stop. */
typedef struct sw_osc {
    double w, zeta, t_stop;
    int changes; /* change() calls */
} sw_osc;

static int sw_rhs(double t, const double *x, const double u[2], double *dx,
                  void *params)
{
    const sw_osc *p = params;
    double s = x[2], q = s * x[0], v = s * x[1];

    (void)t;
    dx[0] = s * v;
    dx[1] = s * (-2.0 * p->zeta * p->w * v - p->w * p->w * q + u[1]);
    dx[2] = 0.0;
    return BIKE_OK;
}

static void sw_view(const double *x, double v[4], void *params)
{
    (void)params;
    v[0] = x[2] * x[0];
    v[1] = 0.0;
    v[2] = x[2] * x[1];
    v[3] = 0.0;
}

static int sw_init(const bike_sim_opts *o, double *x0, void *params,
                   bike_err *err)
{
    (void)params;
    (void)err;
    x0[0] = o->x0[0];
    x0[1] = o->x0[2];
    x0[2] = 1.0;
    return BIKE_OK;
}

static int sw_events(double t, const double *x, const double u[2], double *g,
                     void *params)
{
    const sw_osc *p = params;
    double q = x[2] * x[0];

    (void)u;
    g[0] = (x[2] > 0.0) ? 0.1 - q : q + 0.1;
    g[1] = p->t_stop - t;
    return BIKE_OK;
}

static int sw_change(double t, double *x, int event, void *params)
{
    sw_osc *p = params;

    (void)t;
    assert_int_equal(event, 0);
    x[0] = -x[0];
    x[1] = -x[1];
    x[2] = -x[2];
    p->changes++;
    return BIKE_OK;
}

static const bike_sim_event_def SW_EVENT[] = {
    {"the sign switched", 0, 1}, {"t reached t_stop", 0, 0}};

/* Through switching events the rows follow the closed form as without
 * them (1e-8), on the default grid and with interpolated rows; each
 * crossing of +-0.1 in turn is one switch (counted in the result and by
 * the change function); the end event still ends the run there, its row
 * last.  A system whose event switches without a change function is
 * refused. */
static void test_switching_events(void **state)
{
    static const double STEP[2] = {BIKE_SIM_STEP, 1e-4};
    sw_osc p = {2.3, 0.05, 8.2, 0};
    bike_sim_system sys;
    bike_sim_opts o;
    bike_sim_result r;
    bike_err err;
    size_t i, crossings;
    int k;

    (void)state;
    memset(&sys, 0, sizeof(sys));
    sys.name = "switching oscillator";
    sys.n = 3;
    sys.rhs = sw_rhs;
    sys.view = sw_view;
    sys.init = sw_init;
    sys.nevent = 2;
    sys.event_defs = SW_EVENT;
    sys.events = sw_events;
    sys.change = sw_change;
    sys.params = &p;
    for (k = 0; k < 2; k++) {
        double worst = 0.0, side = 1.0;
        bike_sim_defaults(&o);
        o.step = STEP[k];
        o.duration = 10.0;
        o.x0[0] = 0.05; /* below +0.1, moving up: g > 0 at the start */
        o.x0[1] = 0.0;
        o.x0[2] = 0.7;
        o.rtol = 1e-10;
        o.atol = 1e-12;
        p.changes = 0;
        assert_int_equal(bike_sim_integrate(&sys, &o, &r, &err), BIKE_OK);
        crossings = 0;
        for (i = 0; i < r.n; i++) {
            double q, v;
            osc_exact(p.w, p.zeta, 0.05, 0.7, r.t[i], &q, &v);
            worst = fmax(worst, fmax(fabs(r.x[4 * i] - q),
                                     fabs(r.x[4 * i + 2] - v)));
            if (side * q >= 0.1) { /* the closed form reached the level */
                crossings++;
                side = -side;
            }
        }
        print_message("switching (rows every %g s): %zu switches, %zu "
                      "crossings of +-0.1 in the rows, largest error %.3g, "
                      "ended at %.6g s\n",
                      o.step, r.switches, crossings, worst, r.end_time);
        assert_true(worst < 1e-8);
        assert_true(r.switches >= 4);
        assert_int_equal(r.switches, crossings);
        assert_int_equal(p.changes, (int)r.switches);
        assert_int_equal(r.ended, 1);
        assert_int_equal(r.event, 1);
        assert_close(r.end_time, p.t_stop, 0.0, 1e-9);
        assert_close(r.t[r.n - 1], r.end_time, 0.0, 0.0);
        bike_sim_result_free(&r);
    }
    sys.change = NULL;
    assert_int_equal(bike_sim_integrate(&sys, &o, &r, &err), BIKE_EINVAL);
    assert_non_null(strstr(err.msg, "switches without a change function"));
}

/* An event already past at the start (its function negative at t = 0: q
 * below q_stop from the first row) ends the run there, on its only row,
 * as an outcome with the event's sentence. */
static void test_event_at_start(void **state)
{
    osc p = {2.3, 0.15, 0.5, -1, 0, 0, 0, 0.0};
    bike_sim_system sys;
    bike_sim_opts o;
    bike_sim_result r;
    bike_err err;

    (void)state;
    osc_system(&p, &sys, 1);
    bike_sim_defaults(&o);
    o.x0[0] = 0.3; /* below q_stop = 0.5: g = q - q_stop < 0 */
    o.x0[2] = 0.0;
    assert_int_equal(bike_sim_integrate(&sys, &o, &r, &err), BIKE_OK);
    assert_int_equal(r.n, 1);
    assert_int_equal(r.ended, 1);
    assert_int_equal(r.event, 0);
    assert_close(r.end_time, 0.0, 0.0, 0.0);
    assert_non_null(strstr(r.end_msg, "q reached q_stop at t = 0 s"));
    assert_int_equal(p.calls, 0);
    bike_sim_result_free(&r);
}

/* The linear benchmark is a system whose state is its bicycle view: one
 * array, and bike_sim_run is bike_sim_integrate of that system. */
static void test_linear_is_a_system(void **state)
{
    bike_model m;
    bike_sim_linear lin;
    bike_sim_system sys;
    bike_sim_opts o;
    bike_sim_result a, b;
    bike_err err;

    (void)state;
    benchmark(&m);
    bike_sim_defaults(&o);
    o.speed = 4.7;
    bike_sim_linear_system(&m, o.speed, &lin, &sys);
    assert_int_equal(sys.n, 4);
    assert_int_equal(bike_sim_integrate(&sys, &o, &a, &err), BIKE_OK);
    run_ok(&m, &o, &b);
    assert_true(a.state == a.x);
    assert_int_equal(a.nstate, 4);
    assert_int_equal(a.nout, 0);
    assert_int_equal(a.n, b.n);
    assert_memory_equal(a.x, b.x, 4 * a.n * sizeof(double));
    assert_memory_equal(a.u, b.u, 2 * a.n * sizeof(double));
    bike_sim_result_free(&a);
    bike_sim_result_free(&b);
}

int main(void)
{
    const struct CMUnitTest tests[] = {
        cmocka_unit_test(test_oracle_none_2),
        cmocka_unit_test(test_oracle_none_4_5),
        cmocka_unit_test(test_oracle_none_5),
        cmocka_unit_test(test_oracle_none_8),
        cmocka_unit_test(test_oracle_roll_rate_2),
        cmocka_unit_test(test_oracle_roll_angle_8),
        cmocka_unit_test(test_gains_stabilize),
        cmocka_unit_test(test_decay_rate_real),
        cmocka_unit_test(test_decay_rate_weave),
        cmocka_unit_test(test_weave_period),
        cmocka_unit_test(test_torque_limit),
        cmocka_unit_test(test_custom_law),
        cmocka_unit_test(test_blowup),
        cmocka_unit_test(test_bad_options),
        cmocka_unit_test(test_grid_and_determinism),
        cmocka_unit_test(test_system_oscillator),
        cmocka_unit_test(test_scheduled_gain),
        cmocka_unit_test(test_system_events_and_errors),
        cmocka_unit_test(test_interpolated_rows),
        cmocka_unit_test(test_outputs_beside),
        cmocka_unit_test(test_outputs_shared),
        cmocka_unit_test(test_system_refusal),
        cmocka_unit_test(test_switching_events),
        cmocka_unit_test(test_event_at_start),
        cmocka_unit_test(test_linear_is_a_system),
    };
    return cmocka_run_group_tests(tests, NULL, NULL);
}
