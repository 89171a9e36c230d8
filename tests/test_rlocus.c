/* test_rlocus.c: the rlocus module (feedback gains from the root locus).
 *
 * Sources.  Benchmark bicycle: Meijaard et al. 2007, Proc. R. Soc. A 463,
 * Table 1 (parameters) and Section 3 / Table 2 (the canonical matrices:
 * M12 = 2.31941332208709 kg m^2, C1_12 = 33.86641391492494 kg m,
 * K0_12 = -2.59951685249872 kg m, K2_12 = 76.59734589573222 kg).  The
 * seed lab (deliverable 6): roll-rate feedback stabilizes the benchmark at
 * 2 m/s and roll-angle feedback at 8 m/s, steering into the fall, within
 * a human's arm control bandwidth of about 10 rad/s.  Roll-angle feedback
 * alone cannot stabilize at 2 m/s, and roll-rate feedback cannot above
 * the capsize speed (6.024 m/s): it leaves a0 = det K < 0 unchanged.
 * The remaining checks are properties: Cramer's rule (the closed-loop
 * characteristic polynomial is den + k num), poles = open-loop
 * eigenvalues, zeros = where the branches end for large |k|, exact and
 * sampled intervals agree, and max Re crosses 0 at the exact ends.
 */
#include "bike_test.h"

#include <stdlib.h>
#include <string.h>

#include "bike_eig.h"
#include "bike_model.h"
#include "bike_params.h"
#include "bike_rlocus.h"

static void benchmark(bike_model *m)
{
    bike_params p;
    bike_err err;

    bike_params_benchmark(&p);
    assert_int_equal(bike_model_from_params(&p, m, &err), BIKE_OK);
}

static void run(bike_rlocus_feedback fb, double v, double max_freq,
                bike_rlocus_result *r)
{
    bike_model m;
    bike_rlocus_opts o;
    bike_err err;

    benchmark(&m);
    bike_rlocus_defaults(&o);
    o.max_freq = max_freq;
    assert_int_equal(bike_rlocus_run(&m, v, fb, &o, r, &err), BIKE_OK);
}

/* Distance from (re, im) to the nearest of n complex numbers. */
static double nearest(double re, double im, const double *zr,
                      const double *zi, size_t n)
{
    double best = HUGE_VAL;
    size_t i;

    for (i = 0; i < n; i++) {
        best = fmin(best, hypot(re - zr[i], im - zi[i]));
    }
    return best;
}

/* Meijaard 2007 Table 2 entries: num(s) = -(M12 s^2 + v C1_12 s + K12). */
static void test_tf_numerator_table2(void **state)
{
    static const double M12 = 2.31941332208709, C12 = 33.86641391492494;
    static const double K0_12 = -2.59951685249872, K2_12 = 76.59734589573222;
    const double v = 4.75, g = 9.81;
    bike_model m;
    bike_eig_ws *ws = bike_eig_ws_alloc();
    bike_rlocus_tf tf;
    bike_err err;

    (void)state;
    benchmark(&m);
    assert_int_equal(
        bike_rlocus_transfer(ws, &m, v, BIKE_RLOCUS_ROLL_ANGLE, &tf, &err),
        BIKE_OK);
    assert_int_equal(tf.num_deg, 2);
    assert_close(tf.num[2], -M12, 1e-12, 0.0);
    assert_close(tf.num[1], -v * C12, 1e-12, 0.0);
    assert_close(tf.num[0], -(g * K0_12 + v * v * K2_12), 1e-12, 0.0);
    assert_int_equal(
        bike_rlocus_transfer(ws, &m, v, BIKE_RLOCUS_ROLL_RATE, &tf, &err),
        BIKE_OK);
    assert_int_equal(tf.num_deg, 3);
    assert_close(tf.num[0], 0.0, 0.0, 0.0);
    assert_close(tf.num[3], -M12, 1e-12, 0.0);
    assert_close(tf.num[1], -(g * K0_12 + v * v * K2_12), 1e-12, 0.0);
    bike_eig_ws_free(ws);
}

/* Property (Cramer's rule): every eigenvalue of A_cl(k) is a root of
 * den(s) + k num(s), for both feedbacks and both signs of k. */
static void test_closed_loop_polynomial(void **state)
{
    static const double KS[] = {-37.25, -3.1, 2.385, 61.0};
    const double v = 3.3;
    bike_model m;
    bike_eig_ws *ws = bike_eig_ws_alloc();
    int f;
    size_t i, j;

    (void)state;
    benchmark(&m);
    for (f = 0; f < 2; f++) {
        bike_rlocus_tf tf;
        bike_err err;
        assert_int_equal(bike_rlocus_transfer(ws, &m, v,
                                              (bike_rlocus_feedback)f, &tf,
                                              &err),
                         BIKE_OK);
        for (i = 0; i < sizeof(KS) / sizeof(KS[0]); i++) {
            double A[16], re[4], im[4];
            bike_rlocus_A_cl(&m, v, (bike_rlocus_feedback)f, KS[i], A);
            assert_int_equal(bike_eig_values(ws, A, re, im), BIKE_OK);
            for (j = 0; j < 4; j++) {
                /* Horner in complex arithmetic on (pr, pi). */
                double pr = 0.0, pi = 0.0, scale = 0.0;
                double mag = hypot(re[j], im[j]);
                int d;
                for (d = 4; d >= 0; d--) {
                    double c = tf.den[d] + KS[i] * tf.num[d];
                    double tr = pr * re[j] - pi * im[j] + c;
                    pi = pr * im[j] + pi * re[j];
                    pr = tr;
                    scale = scale * mag + fabs(c);
                }
                assert_true(hypot(pr, pi) <= 1e-12 * scale);
            }
        }
    }
    bike_eig_ws_free(ws);
}

/* Property: the poles (roots of den from its companion matrix) equal the
 * open-loop eigenvalues of A(v) to 1e-10. */
static void test_poles_are_open_loop_eigenvalues(void **state)
{
    static const double VS[] = {2.0, 4.292, 8.0};
    bike_model m;
    bike_eig_ws *ws = bike_eig_ws_alloc();
    size_t i, j;

    (void)state;
    benchmark(&m);
    for (i = 0; i < sizeof(VS) / sizeof(VS[0]); i++) {
        double A[16], re[4], im[4];
        bike_rlocus_tf tf;
        bike_err err;
        bike_model_A(&m, VS[i], A);
        assert_int_equal(bike_eig_values(ws, A, re, im), BIKE_OK);
        assert_int_equal(bike_rlocus_transfer(ws, &m, VS[i],
                                              BIKE_RLOCUS_ROLL_RATE, &tf,
                                              &err),
                         BIKE_OK);
        for (j = 0; j < 4; j++) {
            assert_true(nearest(re[j], im[j], tf.pole_re, tf.pole_im, 4) <=
                        1e-10);
            assert_true(nearest(tf.pole_re[j], tf.pole_im[j], re, im, 4) <=
                        1e-10);
        }
    }
    bike_eig_ws_free(ws);
}

/* Root-locus rule: for k -> +-inf, num_deg branches end at the zeros and
 * the others go to infinity.  The distance to a zero falls like 1/k:
 * within 10% of max(1, |z|) at k = +-1e6 and 1% at +-1e8, while the
 * other branches pass |lambda| = 100 and 1000. */
static void test_zeros_end_branches(void **state)
{
    static const double KS[] = {-1e8, -1e6, 1e6, 1e8};
    static const double VS[] = {2.0, 8.0};
    bike_model m;
    bike_eig_ws *ws = bike_eig_ws_alloc();
    int f;
    size_t i, iv, j, z;

    (void)state;
    benchmark(&m);
    for (f = 0; f < 2; f++) {
        for (iv = 0; iv < 2; iv++) {
            bike_rlocus_tf tf;
            bike_err err;
            assert_int_equal(bike_rlocus_transfer(ws, &m, VS[iv],
                                                  (bike_rlocus_feedback)f,
                                                  &tf, &err),
                             BIKE_OK);
            assert_int_equal(tf.nzeros, tf.num_deg);
            for (i = 0; i < 4; i++) {
                double A[16], re[4], im[4];
                double rel = (fabs(KS[i]) > 1e7) ? 0.01 : 0.1;
                double big = (fabs(KS[i]) > 1e7) ? 1000.0 : 100.0;
                size_t near = 0, far = 0;
                bike_rlocus_A_cl(&m, VS[iv], (bike_rlocus_feedback)f, KS[i],
                                 A);
                assert_int_equal(bike_eig_values(ws, A, re, im), BIKE_OK);
                for (j = 0; j < 4; j++) {
                    int is_near = 0;
                    for (z = 0; z < tf.nzeros; z++) {
                        double tol = rel * fmax(1.0, hypot(tf.zero_re[z],
                                                           tf.zero_im[z]));
                        if (hypot(re[j] - tf.zero_re[z],
                                  im[j] - tf.zero_im[z]) <= tol) {
                            is_near = 1;
                        }
                    }
                    near += (size_t)is_near;
                    far += (!is_near && (hypot(re[j], im[j]) >= big));
                }
                assert_int_equal(near, tf.num_deg);
                assert_int_equal(far, 4 - tf.num_deg);
                for (z = 0; z < tf.nzeros; z++) {
                    assert_true(nearest(tf.zero_re[z], tf.zero_im[z], re, im,
                                        4) <=
                                rel * fmax(1.0, hypot(tf.zero_re[z],
                                                      tf.zero_im[z])));
                }
            }
        }
    }
    bike_eig_ws_free(ws);
}

/* Exact and sampled sets agree within 1e-6 relative (finite ends; an
 * unbounded exact end is the range end of the sampled one). */
static void check_sets_agree(const bike_rlocus_result *r)
{
    size_t i;

    assert_int_equal(r->exact.n, r->sampled.n);
    for (i = 0; i < r->exact.n; i++) {
        const bike_rlocus_interval *e = &r->exact.iv[i], *s = &r->sampled.iv[i];
        if (isfinite(e->lo)) {
            assert_close(s->lo, e->lo, 1e-6, 0.0);
            assert_int_equal(s->lo_kind, e->lo_kind);
        } else {
            assert_close(s->lo, r->klo, 0.0, 0.0);
        }
        if (isfinite(e->hi)) {
            assert_close(s->hi, e->hi, 1e-6, 0.0);
            assert_int_equal(s->hi_kind, e->hi_kind);
        } else {
            assert_close(s->hi, r->khi, 0.0, 0.0);
        }
    }
}

/* Property: at every finite exact end, max Re of A_cl(k) crosses 0.
 * Returns the number of ends checked. */
static size_t check_ends_cross(const bike_rlocus_result *r)
{
    bike_model m;
    bike_eig_ws *ws = bike_eig_ws_alloc();
    size_t i, n = 0;
    int side;

    benchmark(&m);
    for (i = 0; i < r->exact.n; i++) {
        for (side = 0; side < 2; side++) {
            double e = side ? r->exact.iv[i].hi : r->exact.iv[i].lo;
            double d = 1e-6 * fabs(e), in, out, at;
            double dir = side ? -1.0 : 1.0; /* towards the inside */
            if (!isfinite(e)) {
                continue;
            }
            assert_int_equal(bike_rlocus_eval(ws, &m, r->v, r->fb,
                                              e + dir * d, &in, NULL),
                             BIKE_OK);
            assert_int_equal(bike_rlocus_eval(ws, &m, r->v, r->fb,
                                              e - dir * d, &out, NULL),
                             BIKE_OK);
            assert_int_equal(bike_rlocus_eval(ws, &m, r->v, r->fb, e, &at,
                                              NULL),
                             BIKE_OK);
            assert_true(in < 0.0);
            assert_true(out > 0.0);
            assert_true(fabs(at) < 1e-9);
            n++;
        }
    }
    bike_eig_ws_free(ws);
    return n;
}

static void check_chosen(const bike_rlocus_result *r)
{
    size_t j;
    double mr = -HUGE_VAL;

    assert_int_equal(r->outcome, BIKE_RLOCUS_CHOSEN);
    assert_true(isfinite(r->gain));
    for (j = 0; j < 4; j++) {
        assert_true(r->cl_re[j] < 0.0);
        assert_true(fabs(r->cl_im[j]) <= r->max_freq);
        assert_close(r->freq[j], hypot(r->cl_re[j], r->cl_im[j]), 1e-15,
                     0.0);
        assert_true((r->damping[j] > 0.0) && (r->damping[j] <= 1.0));
        mr = fmax(mr, r->cl_re[j]);
    }
    assert_close(r->maxre, mr, 1e-12, 0.0);
    /* Inside one exact interval. */
    for (j = 0; j < r->exact.n; j++) {
        if ((r->gain > r->exact.iv[j].lo) && (r->gain < r->exact.iv[j].hi)) {
            break;
        }
    }
    assert_true(j < r->exact.n);
}

/* Property over speeds and two designs (benchmark; two-mass-skate,
 * Kooijman et al. 2011): the exact and the sampled sets agree, and max Re
 * crosses 0 at every finite exact end.  So that the loops cannot pass
 * empty, the number of ends and gains checked is asserted (benchmark: 12
 * finite ends, 8 chosen gains of 14 cases; two-mass-skate: 11 of 14),
 * and roll-rate feedback has no stabilizing gain on the benchmark above
 * its capsize speed 6.024 m/s (a0 = det K < 0 whatever k). */
static void test_sets_agree_sweep(void **state)
{
    static const double VS[] = {0.5, 1.3, 2.0, 3.7, 4.9, 6.5, 8.0};
    bike_rlocus_opts o;
    int design, f;
    size_t i, nends = 0, nchosen[2] = {0, 0};

    (void)state;
    bike_rlocus_defaults(&o);
    for (design = 0; design < 2; design++) {
        bike_params p;
        bike_model m;
        bike_err err;
        if (design == 0) {
            bike_params_benchmark(&p);
        } else {
            bike_params_tms(&p);
        }
        assert_int_equal(bike_model_from_params(&p, &m, &err), BIKE_OK);
        for (i = 0; i < sizeof(VS) / sizeof(VS[0]); i++) {
            for (f = 0; f < 2; f++) {
                bike_rlocus_result r;
                assert_int_equal(bike_rlocus_run(&m, VS[i],
                                                 (bike_rlocus_feedback)f, &o,
                                                 &r, &err),
                                 BIKE_OK);
                check_sets_agree(&r);
                if (design == 0) {
                    nends += check_ends_cross(&r);
                    if (((bike_rlocus_feedback)f == BIKE_RLOCUS_ROLL_RATE) &&
                        (VS[i] > 6.024262)) {
                        assert_int_equal(r.exact.n, 0);
                        assert_int_equal(r.outcome, BIKE_RLOCUS_NONE_STABLE);
                    }
                }
                if (r.outcome == BIKE_RLOCUS_CHOSEN) {
                    check_chosen(&r);
                    nchosen[design]++;
                }
                bike_rlocus_result_free(&r);
            }
        }
    }
    assert_int_equal(nends, 12);
    assert_int_equal(nchosen[0], 8);
    assert_int_equal(nchosen[1], 11);
}

/* Seed lab deliverable 6 at 2 m/s: roll-rate feedback stabilizes with
 * k < 0 (steer into the fall); one interval (-inf, k_hopf). */
static void test_roll_rate_2(void **state)
{
    bike_rlocus_result r;

    (void)state;
    run(BIKE_RLOCUS_ROLL_RATE, 2.0, BIKE_RLOCUS_MAX_FREQ, &r);
    assert_int_equal(r.exact.n, 1);
    assert_true(isinf(r.exact.iv[0].lo) && (r.exact.iv[0].lo < 0.0));
    assert_true(r.exact.iv[0].hi < 0.0);
    assert_int_equal(r.exact.iv[0].hi_kind, BIKE_RLOCUS_END_HOPF);
    check_sets_agree(&r);
    assert_int_equal(check_ends_cross(&r), 1);
    check_chosen(&r);
    assert_true(r.gain < 0.0);
    assert_true(r.steers_into_fall);
    assert_non_null(strstr(bike_rlocus_sign_meaning(r.fb, r.gain),
                           "into the fall"));
    /* Better than the first grid guess of the seed lab's rlocus plot. */
    {
        bike_model m;
        bike_eig_ws *ws = bike_eig_ws_alloc();
        double mr;
        benchmark(&m);
        assert_int_equal(bike_rlocus_eval(ws, &m, 2.0, r.fb, -25.0, &mr,
                                          NULL),
                         BIKE_OK);
        assert_true(r.maxre <= mr);
        bike_eig_ws_free(ws);
    }
    bike_rlocus_result_free(&r);
}

/* Seed lab deliverable 6 at 8 m/s: roll-angle feedback stabilizes (the
 * open-loop capsize root is unstable there), again with k < 0. */
static void test_roll_angle_8(void **state)
{
    bike_rlocus_result r;

    (void)state;
    run(BIKE_RLOCUS_ROLL_ANGLE, 8.0, BIKE_RLOCUS_MAX_FREQ, &r);
    assert_int_equal(r.exact.n, 1);
    assert_true(isfinite(r.exact.iv[0].lo) && isfinite(r.exact.iv[0].hi));
    /* The upper end is where the capsize root returns: a0(k) = 0. */
    assert_int_equal(r.exact.iv[0].hi_kind, BIKE_RLOCUS_END_REAL);
    assert_int_equal(r.exact.iv[0].lo_kind, BIKE_RLOCUS_END_HOPF);
    check_sets_agree(&r);
    assert_int_equal(check_ends_cross(&r), 2);
    check_chosen(&r);
    assert_true(r.gain < 0.0);
    bike_rlocus_result_free(&r);
}

/* A tighter bandwidth binds at 2 m/s: with 6 rad/s the chosen gain sits
 * on the bandwidth limit (|Im| = 6 rad/s to the refinement's precision)
 * and decays more slowly than with 10 rad/s. */
static void test_bandwidth_binds(void **state)
{
    bike_rlocus_result r10, r6;
    double mi = 0.0;
    size_t j;

    (void)state;
    run(BIKE_RLOCUS_ROLL_RATE, 2.0, BIKE_RLOCUS_MAX_FREQ, &r10);
    run(BIKE_RLOCUS_ROLL_RATE, 2.0, 6.0, &r6);
    check_chosen(&r6);
    for (j = 0; j < 4; j++) {
        mi = fmax(mi, fabs(r6.cl_im[j]));
    }
    assert_true(mi <= 6.0);
    assert_close(mi, 6.0, 1e-6, 0.0);
    assert_true(r6.maxre > r10.maxre);
    bike_rlocus_result_free(&r10);
    bike_rlocus_result_free(&r6);
}

/* Property: the chosen gain does not depend on how wide the gain range
 * asked for is (a uniform grid over +/-1e6 or +/-1e300 used to miss the
 * admissible band next to the interval end, k ~ -25 at 2 m/s). */
static void test_choice_independent_of_range(void **state)
{
    static const double WIDTH[3] = {1e3, 1e6, 1e300};
    bike_rlocus_result r0, r;
    bike_model m;
    bike_rlocus_opts o;
    bike_err err;
    size_t i;

    (void)state;
    run(BIKE_RLOCUS_ROLL_RATE, 2.0, BIKE_RLOCUS_MAX_FREQ, &r0);
    check_chosen(&r0);
    benchmark(&m);
    for (i = 0; i < 3; i++) {
        bike_rlocus_defaults(&o);
        o.klo = -WIDTH[i];
        o.khi = WIDTH[i];
        assert_int_equal(bike_rlocus_run(&m, 2.0, BIKE_RLOCUS_ROLL_RATE, &o,
                                         &r, &err),
                         BIKE_OK);
        check_chosen(&r);
        assert_close(r.gain, r0.gain, 1e-6, 0.0);
        assert_close(r.maxre, r0.maxre, 1e-9, 1e-12);
        bike_rlocus_result_free(&r);
    }
    bike_rlocus_result_free(&r0);
}

/* Roll-angle feedback alone at 2 m/s, and roll-rate feedback at 8 m/s
 * (above the capsize speed a0 < 0 whatever k): no stabilizing gain, an
 * outcome with no invented gain. */
static void test_no_gain(void **state)
{
    bike_rlocus_result r;

    (void)state;
    run(BIKE_RLOCUS_ROLL_ANGLE, 2.0, BIKE_RLOCUS_MAX_FREQ, &r);
    assert_int_equal(r.outcome, BIKE_RLOCUS_NONE_STABLE);
    assert_int_equal(r.exact.n, 0);
    assert_int_equal(r.sampled.n, 0);
    assert_true(isnan(r.gain));
    bike_rlocus_result_free(&r);
    run(BIKE_RLOCUS_ROLL_RATE, 8.0, BIKE_RLOCUS_MAX_FREQ, &r);
    assert_int_equal(r.outcome, BIKE_RLOCUS_NONE_STABLE);
    assert_int_equal(r.exact.n, 0);
    assert_true(isnan(r.gain));
    bike_rlocus_result_free(&r);
}

/* Stabilizing gains exist at 2 m/s but none in the automatic range keeps
 * the weave within 0.5 rad/s: the outcome says so. */
static void test_none_in_band(void **state)
{
    bike_rlocus_result r;

    (void)state;
    run(BIKE_RLOCUS_ROLL_RATE, 2.0, 0.5, &r);
    assert_int_equal(r.outcome, BIKE_RLOCUS_NONE_IN_BAND);
    assert_int_equal(r.exact.n, 1);
    assert_true(isnan(r.gain));
    bike_rlocus_result_free(&r);
}

/* Adaptive sampling: ascending gains, both ends, denser than the initial
 * grid, and no branch jumps more than move_tol where the gap could still
 * be halved. */
static void test_adaptive_locus(void **state)
{
    bike_model m;
    bike_eig_ws *ws = bike_eig_ws_alloc();
    bike_rlocus_opts o;
    bike_rlocus_locus L;
    bike_err err;
    size_t i, j;

    (void)state;
    benchmark(&m);
    bike_rlocus_defaults(&o);
    assert_int_equal(bike_rlocus_locus_compute(ws, &m, 2.0,
                                               BIKE_RLOCUS_ROLL_RATE, -50.0,
                                               50.0, &o, &L, &err),
                     BIKE_OK);
    assert_true(L.n > o.points);
    assert_true(L.n < o.max_points);
    assert_close(L.k[0], -50.0, 0.0, 0.0);
    assert_close(L.k[L.n - 1], 50.0, 0.0, 0.0);
    for (i = 0; i + 1 < L.n; i++) {
        double mv = 0.0;
        assert_true(L.k[i + 1] > L.k[i]);
        for (j = 0; j < 4; j++) {
            mv = fmax(mv, hypot(L.re[4 * (i + 1) + j] - L.re[4 * i + j],
                                L.im[4 * (i + 1) + j] - L.im[4 * i + j]));
        }
        assert_true((mv <= o.move_tol) ||
                    (L.k[i + 1] - L.k[i] <= o.min_dk_rel * 100.0));
    }
    bike_rlocus_locus_free(&L);
    bike_eig_ws_free(ws);
}

/* Bit-for-bit determinism of the whole analysis. */
static void test_deterministic(void **state)
{
    bike_rlocus_result a, b;

    (void)state;
    run(BIKE_RLOCUS_ROLL_ANGLE, 8.0, BIKE_RLOCUS_MAX_FREQ, &a);
    run(BIKE_RLOCUS_ROLL_ANGLE, 8.0, BIKE_RLOCUS_MAX_FREQ, &b);
    assert_int_equal(a.locus.n, b.locus.n);
    assert_memory_equal(&a.gain, &b.gain, sizeof(double));
    assert_memory_equal(a.locus.re, b.locus.re, 4 * a.locus.n * sizeof(double));
    bike_rlocus_result_free(&a);
    bike_rlocus_result_free(&b);
}

/* Names by table, and the error paths. */
static void test_names_and_errors(void **state)
{
    bike_rlocus_feedback fb;
    bike_model m;
    bike_eig_ws *ws = bike_eig_ws_alloc();
    bike_rlocus_opts o;
    bike_rlocus_locus L;
    bike_rlocus_result r;
    bike_err err;

    (void)state;
    assert_int_equal(bike_rlocus_feedback_from_string("roll-angle", &fb),
                     BIKE_OK);
    assert_int_equal(fb, BIKE_RLOCUS_ROLL_ANGLE);
    assert_string_equal(bike_rlocus_feedback_name(BIKE_RLOCUS_ROLL_RATE),
                        "roll-rate");
    assert_int_equal(bike_rlocus_feedback_from_string("yaw", &fb),
                     BIKE_ENOTFOUND);
    assert_non_null(strstr(bike_rlocus_sign_meaning(BIKE_RLOCUS_ROLL_ANGLE,
                                                    3.0),
                           "away from the fall"));
    benchmark(&m);
    bike_rlocus_defaults(&o);
    assert_int_equal(bike_rlocus_locus_compute(ws, &m, 2.0,
                                               BIKE_RLOCUS_ROLL_RATE, 5.0,
                                               5.0, &o, &L, &err),
                     BIKE_EINVAL);
    o.max_freq = 0.0;
    assert_int_equal(bike_rlocus_run(&m, 2.0, BIKE_RLOCUS_ROLL_RATE, &o, &r,
                                     &err),
                     BIKE_EINVAL);
    assert_non_null(strstr(err.msg, "max_freq"));
    bike_rlocus_result_free(&r);
    bike_eig_ws_free(ws);
}

int main(void)
{
    const struct CMUnitTest tests[] = {
        cmocka_unit_test(test_tf_numerator_table2),
        cmocka_unit_test(test_closed_loop_polynomial),
        cmocka_unit_test(test_poles_are_open_loop_eigenvalues),
        cmocka_unit_test(test_zeros_end_branches),
        cmocka_unit_test(test_sets_agree_sweep),
        cmocka_unit_test(test_roll_rate_2),
        cmocka_unit_test(test_roll_angle_8),
        cmocka_unit_test(test_bandwidth_binds),
        cmocka_unit_test(test_choice_independent_of_range),
        cmocka_unit_test(test_no_gain),
        cmocka_unit_test(test_none_in_band),
        cmocka_unit_test(test_adaptive_locus),
        cmocka_unit_test(test_deterministic),
        cmocka_unit_test(test_names_and_errors),
    };
    return cmocka_run_group_tests(tests, NULL, NULL);
}
