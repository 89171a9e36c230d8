/* test_response.c: the verification building blocks (bike_response.h,
 * bike_gain.h): the measured envelope rate and frequency of a response, a
 * time response against its eigenvalues, and a gain choice with its
 * closed-loop response.
 *
 * Reference values: the benchmark bicycle of Meijaard et al. (2007), Proc.
 * R. Soc. A 463:1955-1982, Table 1 (bike_params_benchmark) and Table 2(b):
 * at v = 3 m/s the weave is 1.70675605663975 +/- 2.31582447384325i (the
 * other roots -2.63366137253667 and -10.35101467245920); at v = 5 m/s the
 * slowest root is the capsize -0.32286642900409.  Files are
 * written by the report layer; tests/cli/test_search.sh checks them.
 */
#include "bike_test.h"

#include "bike_gain.h"
#include "bike_model.h"
#include "bike_numeric.h"
#include "bike_params.h"
#include "bike_response.h"

#include <math.h>
#include <string.h>

static const double TWO_PI = 2.0 * BIKE_PI;

static void benchmark(bike_model *m)
{
    bike_params p;
    bike_err err;

    bike_params_benchmark(&p);
    assert_int_equal(bike_model_from_params(&p, m, &err), BIKE_OK);
}

/* Property: a damped cosine A e^(s t) cos(w t + p) has envelope peaks
 * spaced pi / w apart on the line log A + s t, so the measured rate and
 * frequency are s and w / 2 pi up to the sampling (0.01 s); a pure
 * exponential (a real mode) gives its rate and frequency 0; a signal
 * without enough peaks that changes sign in the last quarter gives NAN
 * (bike_num_rate_measure). */
static void test_rate_synthetic(void **state)
{
    enum { N = 501 };
    static double t[N], y[N];
    double rate, freq;
    size_t i;

    (void)state;
    for (i = 0; i < N; i++) {
        t[i] = 0.01 * (double)i;
        y[i] = 0.087 * exp(-0.37 * t[i]) * cos(TWO_PI * 0.83 * t[i] + 0.4);
    }
    bike_response_rate(t, y, 1, N, &rate, &freq);
    assert_close(rate, -0.37, 1e-2, 0.0);
    assert_close(freq, 0.83, 1e-2, 0.0);
    for (i = 0; i < N; i++) {
        y[i] = -2.0 * exp(-0.45 * t[i]);
    }
    bike_response_rate(t, y, 1, N, &rate, &freq);
    assert_close(rate, -0.45, 1e-12, 0.0);
    assert_close(freq, 0.0, 0.0, 0.0);
    for (i = 0; i < N; i++) {
        y[i] = t[i] - 4.4; /* a sign change late, no interior maximum */
    }
    bike_response_rate(t, y, 1, N, &rate, &freq);
    assert_true(isnan(rate) && isnan(freq));
}

/* Meijaard 2007 Table 2(b), v = 3 m/s: the weave grows at 1.706756 1/s
 * with 2.315824 rad/s; the simulation shows the same rate and frequency
 * (to 2%) and does not decay. */
static void test_sim_below_weave(void **state)
{
    bike_model m;
    bike_sim_opts o;
    bike_response s;
    bike_err err;

    (void)state;
    benchmark(&m);
    bike_sim_defaults(&o);
    o.speed = 3.0;
    assert_int_equal(bike_response_run(&m, &o, &s, &err),
                     BIKE_OK);
    assert_close(s.max_re, 1.70675605663975, 1e-9, 0.0);
    assert_close(s.weave_re, 1.70675605663975, 1e-9, 0.0);
    assert_close(s.weave_freq, 2.31582447384325 / TWO_PI, 1e-9, 0.0);
    assert_close(s.slow_freq, s.weave_freq, 0.0, 0.0);
    assert_false(s.stable);
    assert_false(s.decays);
    assert_false(s.failed);
    assert_int_equal(s.rows, 501);
    assert_close(s.final_time, 5.0, 1e-12, 0.0);
    assert_close(s.sim_rate, s.max_re, 2e-2, 0.0);
    assert_close(s.sim_freq, s.weave_freq, 2e-2, 0.0);
    assert_close(s.peak_torque, 0.0, 0.0, 0.0); /* no control */
    assert_close(s.x0[0], 5.0 * TWO_PI / 360.0, 1e-15, 0.0);
    assert_int_equal(s.run.n, s.rows); /* the rows are kept */
    bike_response_free(&s);
}

/* Meijaard 2007 Table 2(b), v = 5 m/s: stable, the slowest root is the
 * real capsize -0.322866 1/s; the response decays, and from x0 = 0
 * nothing moves, which counts as decaying because the bicycle is stable. */
static void test_sim_inside(void **state)
{
    bike_model m;
    bike_sim_opts o;
    bike_response s;
    bike_err err;

    (void)state;
    benchmark(&m);
    bike_sim_defaults(&o);
    o.speed = 5.0;
    assert_int_equal(bike_response_run(&m, &o, &s, &err),
                     BIKE_OK);
    assert_close(s.max_re, -0.32286642900409, 1e-9, 0.0);
    assert_close(s.slow_freq, 0.0, 0.0, 0.0);
    assert_close(s.weave_re, -0.77534188219585, 1e-9, 0.0);
    assert_true(s.stable);
    assert_true(s.decays);
    bike_response_free(&s);
    memset(o.x0, 0, sizeof(o.x0));
    assert_int_equal(bike_response_run(&m, &o, &s, &err),
                     BIKE_OK);
    assert_true(s.decays);
    assert_close(s.peak[0], 0.0, 0.0, 0.0);
    bike_response_free(&s);
}

/* Seed lab deliverable 6 on the benchmark: roll-rate feedback at 2 m/s
 * stabilizes with k < 0 (steer into the fall); the closed-loop response
 * decays at the rate the chosen gain's eigenvalues give and needs a
 * nonzero steer torque.  Roll-angle feedback at 2 m/s has no gain. */
static void test_gains(void **state)
{
    bike_model m;
    bike_rlocus_opts o;
    bike_gain g;
    bike_err err;

    (void)state;
    benchmark(&m);
    bike_rlocus_defaults(&o);
    assert_int_equal(bike_gain_run(&m, 2.0, BIKE_RLOCUS_ROLL_RATE, &o,
                                   BIKE_SIM_DURATION, &g, &err),
                     BIKE_OK);
    assert_int_equal(g.outcome, BIKE_RLOCUS_CHOSEN);
    assert_true(g.gain < 0.0);
    assert_close(g.gain, g.rl.gain, 0.0, 0.0);
    assert_true(g.have_sim);
    assert_int_equal(g.sim.control, BIKE_CONTROL_ROLL_RATE);
    assert_close(g.sim.max_re, g.rl.maxre, 1e-9, 1e-12);
    assert_true(g.sim.max_re < 0.0);
    /* The measured decay is the chosen gain's slowest eigenvalue (2%, as
     * for the open loop in test_sim_below_weave). */
    assert_close(g.sim.sim_rate, g.sim.max_re, 2e-2, 0.0);
    assert_true(g.sim.decays);
    assert_false(g.sim.failed);
    assert_true(g.sim.peak_torque > 0.0);
    bike_gain_free(&g);

    assert_int_equal(bike_gain_run(&m, 2.0, BIKE_RLOCUS_ROLL_ANGLE, &o,
                                   BIKE_SIM_DURATION, &g, &err),
                     BIKE_OK);
    assert_true(g.outcome != BIKE_RLOCUS_CHOSEN);
    assert_false(g.have_sim);
    assert_true(isnan(g.gain));
    bike_gain_free(&g);
}

/* Bad options are an error (err names the option), not an outcome. */
static void test_sim_bad_options(void **state)
{
    bike_model m;
    bike_sim_opts o;
    bike_response s;
    bike_err err;

    (void)state;
    benchmark(&m);
    bike_sim_defaults(&o);
    o.speed = 5.0;
    o.step = -1.0;
    assert_int_equal(bike_response_run(&m, &o, &s, &err),
                     BIKE_EINVAL);
    assert_true(strlen(err.msg) > 0);
    bike_response_free(&s);
}

int main(void)
{
    const struct CMUnitTest tests[] = {
        cmocka_unit_test(test_rate_synthetic),
        cmocka_unit_test(test_sim_below_weave),
        cmocka_unit_test(test_sim_inside),
        cmocka_unit_test(test_gains),
        cmocka_unit_test(test_sim_bad_options),
    };
    return cmocka_run_group_tests(tests, NULL, NULL);
}
