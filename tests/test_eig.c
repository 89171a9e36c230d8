/* test_eig.c: eigenvalues of A(v), the fast quartic sweep against dgeev,
 * mode naming, and the stable speed set by the exact Routh-Hurwitz method
 * and by the sweep (src/core/eig.c). */
#include "bike_test.h"

#include <complex.h>
#include <float.h>
#include <stdlib.h>
#include <string.h>

#include "bike_eig.h"
#include "bike_model.h"
#include "bike_params.h"
#include "bike_test_rand.h"

/* glibc defines C11's CMPLX only for GCC >= 4.7; clang has the builtin. */
#ifndef CMPLX
#define CMPLX(x, y) __builtin_complex((double)(x), (double)(y))
#endif

/* Meijaard et al. 2007, Table 2 (b): eigenvalues of the benchmark at
 * v = 0..10 m/s: weave Re, weave Im, capsize, castering.  At v = 0 the
 * four are real: +-3.13164324790656 and +-5.53094371765393 (the first two
 * columns hold the positive pair). */
static const double TABLE2[11][4] = {
    {5.53094371765393, 3.13164324790656, -3.13164324790656,
     -5.53094371765393},
    {3.52696170990070, 0.80774027519930, -3.13423125066578,
     -7.11008014637442},
    {2.68234517512745, 1.68066296590675, -3.07158645641514,
     -8.67387984831735},
    {1.70675605663975, 2.31582447384325, -2.63366137253667,
     -10.35101467245920},
    {0.41325331521125, 3.07910818603206, -1.42944427361326,
     -12.15861426576447},
    {-0.77534188219585, 4.46486771378823, -0.32286642900409,
     -14.07838969279822},
    {-1.52644486584142, 5.87673060598709, -0.00406690076970,
     -16.08537123098026},
    {-2.13875644258362, 7.19525913329805, 0.10268170574766,
     -18.15788466125262},
    {-2.69348683581097, 8.46037971396931, 0.14327879765713,
     -20.27940894394569},
    {-3.21675402252485, 9.69377351531791, 0.15790184030917,
     -22.43788559040858},
    {-3.72016840437287, 10.90681139476287, 0.16105338653172,
     -24.62459635017404},
};

/* Table 2 (b) is printed to 14 decimals and agrees with the exact values
 * to <= 8.8e-14, except the castering value at v = 7: the paper's
 * -18.15788466125262 is 6.0e-13 off the exact -18.157884661252021 (a
 * 50-digit evaluation of the Appendix A formula).  1e-12 admits that
 * misprint and still catches any real error of ours. */
static const double TABLE2_ATOL = 1e-12;

/* Meijaard et al. 2007, Table 2 (a): weave speed v_w, capsize speed v_c
 * and v_d, where the weave eigenvalues turn complex. */
static const double PUB_VW = 4.29238253634111;
static const double PUB_VC = 6.02426201538837;
static const double PUB_VD = 0.68428307889246;
/* Both speeds are printed to 14 decimals and within 1.1e-14 of exact. */
static const double SPEED_ATOL = 1e-12;

static void benchmark_model(bike_model *m)
{
    bike_params p;
    bike_err err;

    bike_params_benchmark(&p);
    assert_int_equal(bike_model_from_params(&p, m, &err), BIKE_OK);
}

/* Compares one speed's sorted eigenvalues with Table 2's row. */
static void check_table_row(const double re[4], const double im[4],
                            const bike_mode mode[4], size_t v)
{
    if (v == 0) {
        size_t j;
        for (j = 0; j < 4; j++) {
            assert_close(re[j], TABLE2[0][j], 0.0, TABLE2_ATOL);
            assert_close(im[j], 0.0, 0.0, 0.0);
        }
    } else {
        assert_close(re[0], TABLE2[v][0], 0.0, TABLE2_ATOL);
        assert_close(re[1], TABLE2[v][0], 0.0, TABLE2_ATOL);
        assert_close(im[0], TABLE2[v][1], 0.0, TABLE2_ATOL);
        assert_close(im[1], -TABLE2[v][1], 0.0, TABLE2_ATOL);
        assert_close(re[2], TABLE2[v][2], 0.0, TABLE2_ATOL);
        assert_close(re[3], TABLE2[v][3], 0.0, TABLE2_ATOL);
        assert_close(im[2], 0.0, 0.0, 0.0);
        assert_close(im[3], 0.0, 0.0, 0.0);
    }
    assert_int_equal(mode[0], BIKE_MODE_WEAVE);
    assert_int_equal(mode[1], BIKE_MODE_WEAVE);
    assert_int_equal(mode[2], BIKE_MODE_CAPSIZE);
    assert_int_equal(mode[3], BIKE_MODE_CASTER);
}

/* Meijaard et al. 2007, Table 2 (b), v = 0..10 m/s, by dgeev
 * (bike_eig_values, the reference). */
static void test_table2_dgeev(void **state)
{
    bike_model m;
    bike_eig_ws *ws = bike_eig_ws_alloc();
    size_t v;

    (void)state;
    assert_non_null(ws);
    benchmark_model(&m);
    for (v = 0; v <= 10; v++) {
        double A[16], re[4], im[4];
        bike_mode mode[4];
        bike_model_A(&m, (double)v, A);
        assert_int_equal(bike_eig_values(ws, A, re, im), BIKE_OK);
        bike_eig_sort(re, im, mode);
        check_table_row(re, im, mode, v);
    }
    bike_eig_ws_free(ws);
}

/* Meijaard et al. 2007, Table 2 (b), v = 0..10 m/s, by the fast quartic
 * sweep (bike_eig_sweep), as one sweep and each speed alone. */
static void test_table2_fast(void **state)
{
    bike_model m;
    bike_eig_ws *ws = bike_eig_ws_alloc();
    double v[11], re[44], im[44];
    bike_mode mode[44];
    size_t i;

    (void)state;
    benchmark_model(&m);
    for (i = 0; i <= 10; i++) {
        v[i] = (double)i;
    }
    assert_int_equal(bike_eig_sweep(ws, &m, v, 11, re, im, mode), BIKE_OK);
    for (i = 0; i <= 10; i++) {
        check_table_row(re + 4 * i, im + 4 * i, mode + 4 * i, i);
    }
    bike_eig_ws_free(ws);
}

/* Meijaard et al. 2007, Table 2 (a): v_w = 4.29238253634111 and v_c =
 * 6.02426201538837 m/s by the exact method (Routh-Hurwitz roots) and by
 * the sweep (fast path and dgeev), each within 1e-12; the ends are named
 * weave and capsize. */
static void test_weave_capsize_speeds(void **state)
{
    bike_model m;
    bike_eig_ws *ws = bike_eig_ws_alloc();
    bike_stable_set s;
    bike_sweep_opts o;
    bike_err err;
    int k;

    (void)state;
    benchmark_model(&m);
    assert_int_equal(bike_eig_stable_exact(&m, 0.0, HUGE_VAL, &s, &err),
                     BIKE_OK);
    assert_int_equal(s.n, 1);
    assert_close(s.iv[0].lo, PUB_VW, 0.0, SPEED_ATOL);
    assert_close(s.iv[0].hi, PUB_VC, 0.0, SPEED_ATOL);
    assert_int_equal(s.iv[0].lo_kind, BIKE_BOUND_WEAVE);
    assert_int_equal(s.iv[0].hi_kind, BIKE_BOUND_CAPSIZE);
    assert_close(bike_eig_weave_speed(&s), PUB_VW, 0.0, SPEED_ATOL);
    assert_close(bike_eig_capsize_speed(&s), PUB_VC, 0.0, SPEED_ATOL);
    assert_close(bike_eig_lowest_stable(&s), PUB_VW, 0.0, SPEED_ATOL);
    for (k = 0; k < 2; k++) {
        bike_eig_sweep_defaults(&o);
        o.use_dgeev = k;
        assert_int_equal(bike_eig_stable_sweep(ws, &m, 0.0, 10.0, &o, &s,
                                               &err),
                         BIKE_OK);
        assert_int_equal(s.n, 1);
        assert_close(s.iv[0].lo, PUB_VW, 0.0, SPEED_ATOL);
        assert_close(s.iv[0].hi, PUB_VC, 0.0, SPEED_ATOL);
        assert_int_equal(s.iv[0].lo_kind, BIKE_BOUND_WEAVE);
        assert_int_equal(s.iv[0].hi_kind, BIKE_BOUND_CAPSIZE);
    }
    bike_eig_ws_free(ws);
}

/* Meijaard et al. 2007, Table 2 (a): v_d = 0.68428307889246 m/s, where the
 * two real weave roots meet (at 3.78290405129320) and turn complex.
 * bike_eig_weave_onset bisects the sign of the quartic's discriminant.
 * The eigenvalues there are near-double and good only to ~1e-8, but v_d
 * itself is a simple root of the discriminant as a function of v (it
 * changes sign linearly), so the bisection is accurate to the rounding of
 * the discriminant: measured 3.3e-16 from the 50-digit value
 * 0.68428307889245580.  The published value is rounded to 14 decimals
 * (4.2e-15 off), so the test allows 2e-14. */
static const double VD_ATOL = 2e-14;

static void test_weave_onset(void **state)
{
    bike_model m;
    double vd, a[5], A[16], re[4], im[4];
    bike_eig_ws *ws = bike_eig_ws_alloc();

    (void)state;
    benchmark_model(&m);
    vd = bike_eig_weave_onset(&m, 0.0, 10.0);
    assert_close(vd, PUB_VD, 0.0, VD_ATOL);
    /* Just below v_d the weave roots are real, just above complex. */
    bike_model_A(&m, vd - 1e-6, A);
    assert_int_equal(bike_eig_values(ws, A, re, im), BIKE_OK);
    assert_close(im[0], 0.0, 0.0, 0.0);
    assert_close(re[0], 3.78290405129320, 0.0, 1e-2);
    bike_model_A(&m, vd + 1e-6, A);
    assert_int_equal(bike_eig_values(ws, A, re, im), BIKE_OK);
    assert_true(im[0] > 0.0);
    /* At v_d the pair's mean is the double root 3.78290405129320 (Table 2
     * (a)); the mean of a near-double pair is well conditioned, and it
     * moves by about 0.8 (1/s)/(m/s) with v, so 1e-9 m/s from vd it is
     * within 1e-8 of that. */
    bike_model_A(&m, vd + 1e-9, A);
    assert_int_equal(bike_eig_values(ws, A, re, im), BIKE_OK);
    assert_close(0.5 * (re[0] + re[1]), 3.78290405129320, 0.0, 1e-8);
    printf("v_d = %.17g m/s (bisection of the discriminant's sign); "
           "exact 0.68428307889245580, diff %.2g\n",
           vd, vd - 0.68428307889245580);
    /* No onset in a range without one. */
    assert_true(isnan(bike_eig_weave_onset(&m, 1.0, 10.0)));
    bike_model_charpoly(&m, vd, a);
    assert_true(a[4] > 0.0);
    bike_eig_ws_free(ws);
}

/* Property: the eigenvalues of A(v) (dgeev) are the roots of the
 * characteristic polynomial det(M s^2 + v C1 s + g K0 + v^2 K2)
 * (bike_model_charpoly): p(lambda) ~ 0 relative to the size of its terms,
 * and Vieta's sum and product hold. */
static void test_eig_vs_charpoly(void **state)
{
    bike_model m;
    bike_eig_ws *ws = bike_eig_ws_alloc();
    size_t k, j;

    (void)state;
    benchmark_model(&m);
    for (k = 0; k <= 40; k++) {
        double v = 0.25 * (double)k + 0.0371, A[16], re[4], im[4], a[5];
        double complex prod = 1.0;
        double sum = 0.0;
        bike_model_A(&m, v, A);
        assert_int_equal(bike_eig_values(ws, A, re, im), BIKE_OK);
        bike_model_charpoly(&m, v, a);
        for (j = 0; j < 4; j++) {
            double complex z = CMPLX(re[j], im[j]), p = a[4];
            double size = fabs(a[4]), az = cabs(z);
            int i;
            for (i = 3; i >= 0; i--) {
                p = p * z + a[i];
                size = size * az + fabs(a[i]);
            }
            assert_true(cabs(p) <= 1e-12 * size);
            sum += re[j];
            prod *= z;
        }
        assert_close(sum, -a[3] / a[4], 1e-12, 1e-12);
        assert_close(creal(prod), a[0] / a[4], 1e-11, 1e-11);
        assert_close(cimag(prod), 0.0, 0.0, 1e-11 * fabs(a[0] / a[4]));
    }
    bike_eig_ws_free(ws);
}

/* Property (bike_eig.h): the fast sweep equals dgeev within 1e-12 away
 * from double eigenvalues.  Benchmark, 0..10 m/s in 1001 points; speeds
 * within 0.02 m/s of v_d = 0.684 are skipped, because there the weave
 * pair is near-double and any method (dgeev too) is good only to about
 * sqrt(eps) ~ 1e-8.  The sorting and mode names must be identical. */
static void test_fast_vs_dgeev(void **state)
{
    enum { N = 1001 };
    bike_model m;
    bike_eig_ws *ws = bike_eig_ws_alloc();
    static double v[N], re1[4 * N], im1[4 * N], re2[4 * N], im2[4 * N];
    static bike_mode m1[4 * N], m2[4 * N];
    size_t i, j, nfb = 0;
    double worst = 0.0;

    (void)state;
    benchmark_model(&m);
    for (i = 0; i < N; i++) {
        v[i] = 10.0 * (double)i / (double)(N - 1);
    }
    assert_int_equal(bike_eig_sweep_fast(ws, &m, v, N, re1, im1, m1, &nfb),
                     BIKE_OK);
    assert_int_equal(bike_eig_sweep_dgeev(ws, &m, v, N, re2, im2, m2),
                     BIKE_OK);
    for (i = 0; i < N; i++) {
        if (fabs(v[i] - PUB_VD) < 0.02) {
            continue;
        }
        for (j = 0; j < 4; j++) {
            double d = hypot(re1[4 * i + j] - re2[4 * i + j],
                             im1[4 * i + j] - im2[4 * i + j]);
            if (d > worst) {
                worst = d;
            }
            assert_close(re1[4 * i + j], re2[4 * i + j], 0.0, 1e-12);
            assert_close(im1[4 * i + j], im2[4 * i + j], 0.0, 1e-12);
            assert_int_equal(m1[4 * i + j], m2[4 * i + j]);
        }
    }
    printf("fast vs dgeev, benchmark 0..10 m/s: max |diff| %.2g, %zu of %d "
           "speeds by the dgeev fallback\n",
           worst, nfb, N);
    /* The fast path must really be fast: only the seed speed by dgeev. */
    assert_true(nfb <= 3);
    bike_eig_ws_free(ws);
}

/* Property (bike_eig.h): bike_eig_sort's rule.  Four reals sort
 * descending as weave, weave, capsize, caster; a complex pair comes first
 * (+Im then -Im) and is the weave; two pairs: the larger real part is the
 * weave, the other "other". */
static void test_sort(void **state)
{
    double re[4] = {-1.5, 2.25, -7.0, 0.5}, im[4] = {0, 0, 0, 0};
    double re2[4] = {-0.3, -2.0, -2.0, -9.0}, im2[4] = {0, -3.0, 3.0, 0};
    double re3[4] = {-2.0, 1.0, -2.0, 1.0}, im3[4] = {1.0, -4.0, -1.0, 4.0};
    bike_mode mode[4];

    (void)state;
    bike_eig_sort(re, im, mode);
    assert_close(re[0], 2.25, 0.0, 0.0);
    assert_close(re[1], 0.5, 0.0, 0.0);
    assert_close(re[2], -1.5, 0.0, 0.0);
    assert_close(re[3], -7.0, 0.0, 0.0);
    assert_int_equal(mode[0], BIKE_MODE_WEAVE);
    assert_int_equal(mode[1], BIKE_MODE_WEAVE);
    assert_int_equal(mode[2], BIKE_MODE_CAPSIZE);
    assert_int_equal(mode[3], BIKE_MODE_CASTER);
    bike_eig_sort(re2, im2, mode);
    assert_close(im2[0], 3.0, 0.0, 0.0);
    assert_close(im2[1], -3.0, 0.0, 0.0);
    assert_close(re2[2], -0.3, 0.0, 0.0);
    assert_close(re2[3], -9.0, 0.0, 0.0);
    assert_int_equal(mode[0], BIKE_MODE_WEAVE);
    assert_int_equal(mode[2], BIKE_MODE_CAPSIZE);
    bike_eig_sort(re3, im3, mode);
    assert_close(re3[0], 1.0, 0.0, 0.0);
    assert_close(im3[0], 4.0, 0.0, 0.0);
    assert_close(im3[1], -4.0, 0.0, 0.0);
    assert_close(im3[2], 1.0, 0.0, 0.0);
    assert_int_equal(mode[0], BIKE_MODE_WEAVE);
    assert_int_equal(mode[2], BIKE_MODE_OTHER);
    assert_string_equal(bike_mode_name(BIKE_MODE_CASTER), "caster");
    assert_string_equal(bike_bound_name(BIKE_BOUND_WEAVE), "weave");
}

/* Property: eigenvectors satisfy A x = lambda x (unit 2-norm), in the
 * order of bike_eig_values. */
static void test_vectors(void **state)
{
    bike_model m;
    bike_eig_ws *ws = bike_eig_ws_alloc();
    double A[16], re[4], im[4], vre[16], vim[16];
    size_t j, r, c;

    (void)state;
    benchmark_model(&m);
    bike_model_A(&m, 5.0, A);
    assert_int_equal(bike_eig_vectors(ws, A, re, im, vre, vim), BIKE_OK);
    assert_close(re[0], TABLE2[5][0], 0.0, TABLE2_ATOL);
    for (j = 0; j < 4; j++) {
        double complex lam = CMPLX(re[j], im[j]), nrm = 0.0;
        for (r = 0; r < 4; r++) {
            double complex ax = 0.0, xr = CMPLX(vre[r * 4 + j], vim[r * 4 + j]);
            for (c = 0; c < 4; c++) {
                ax += A[r * 4 + c] * CMPLX(vre[c * 4 + j], vim[c * 4 + j]);
            }
            assert_true(cabs(ax - lam * xr) < 1e-12 * (1.0 + cabs(lam)));
            nrm += xr * conj(xr);
        }
        assert_close(creal(nrm), 1.0, 0.0, 1e-12);
    }
    bike_eig_ws_free(ws);
}

/* Kooijman et al. 2011 (Science 332:339): the two-mass-skate bicycle is
 * self-stable from its weave speed upwards and never capsizes (tested up
 * to 100 m/s by the sweep and for every speed by the exact method).  The
 * paper reports only that the prototype is stable above about 2.3 m/s;
 * the value here is the model's. */
static void test_tms(void **state)
{
    bike_params p;
    bike_model m;
    bike_err err;
    bike_stable_set s, w;
    bike_sweep_opts o;
    bike_eig_ws *ws = bike_eig_ws_alloc();
    int k;

    (void)state;
    bike_params_tms(&p);
    assert_int_equal(bike_model_from_params(&p, &m, &err), BIKE_OK);
    assert_int_equal(bike_eig_stable_exact(&m, 0.0, HUGE_VAL, &s, &err),
                     BIKE_OK);
    assert_int_equal(s.n, 1);
    assert_int_equal(s.iv[0].lo_kind, BIKE_BOUND_WEAVE);
    assert_true(isinf(s.iv[0].hi));
    assert_int_equal(s.iv[0].hi_kind, BIKE_BOUND_INF);
    assert_true(isnan(bike_eig_capsize_speed(&s)));
    assert_true((s.iv[0].lo > 1.0) && (s.iv[0].lo < 5.0));
    printf("two-mass-skate weave speed (exact): %.15g m/s\n", s.iv[0].lo);
    for (k = 0; k < 2; k++) {
        bike_eig_sweep_defaults(&o);
        o.use_dgeev = k;
        o.points = 5001;
        assert_int_equal(bike_eig_stable_sweep(ws, &m, 0.0, 100.0, &o, &w,
                                               &err),
                         BIKE_OK);
        assert_int_equal(w.n, 1);
        assert_close(w.iv[0].lo, s.iv[0].lo, 0.0, 1e-9);
        assert_close(w.iv[0].hi, 100.0, 0.0, 0.0);
        assert_int_equal(w.iv[0].hi_kind, BIKE_BOUND_RANGE);
    }
    bike_eig_ws_free(ws);
}

/* Error paths: bad speed ranges and too few sweep points are BIKE_EINVAL;
 * a range without stable speeds is an empty set, not an error. */
static void test_errors(void **state)
{
    bike_model m;
    bike_eig_ws *ws = bike_eig_ws_alloc();
    bike_stable_set s;
    bike_sweep_opts o;
    bike_err err;

    (void)state;
    benchmark_model(&m);
    assert_int_equal(bike_eig_stable_exact(&m, 2.0, 1.0, &s, &err),
                     BIKE_EINVAL);
    assert_int_equal(bike_eig_stable_exact(&m, -1.0, 1.0, &s, &err),
                     BIKE_EINVAL);
    assert_int_equal(bike_eig_stable_exact(&m, 0.0, nan(""), &s, &err),
                     BIKE_EINVAL);
    bike_eig_sweep_defaults(&o);
    assert_int_equal(bike_eig_stable_sweep(ws, &m, 0.0, HUGE_VAL, &o, &s,
                                           &err),
                     BIKE_EINVAL);
    o.points = 1;
    assert_int_equal(bike_eig_stable_sweep(ws, &m, 0.0, 10.0, &o, &s, &err),
                     BIKE_EINVAL);
    assert_int_equal(bike_eig_stable_exact(&m, 0.0, 4.0, &s, &err), BIKE_OK);
    assert_int_equal(s.n, 0);
    assert_true(isnan(bike_eig_lowest_stable(&s)));
    assert_true(isnan(bike_eig_weave_speed(&s)));
    /* A range that starts inside the stable interval: the lower end is the
     * range's, not a weave speed. */
    assert_int_equal(bike_eig_stable_exact(&m, 5.0, 20.0, &s, &err),
                     BIKE_OK);
    assert_int_equal(s.n, 1);
    assert_int_equal(s.iv[0].lo_kind, BIKE_BOUND_RANGE);
    assert_close(s.iv[0].lo, 5.0, 0.0, 0.0);
    assert_close(s.iv[0].hi, PUB_VC, 0.0, SPEED_ATOL);
    bike_eig_ws_free(ws);
}

/* ---- random designs ------------------------------------------------- */

/* rand_design: tests/bike_test_rand.h. */

/* DESIGN.md: the exact and the sweep stable sets agree to 1e-9
 * m/s over >= 1000 random physically realizable designs (fixed seed), over
 * 0..20 m/s; some designs have no stable speed, some no capsize speed.
 * The fast sweep is checked on every design, the dgeev sweep on every
 * 10th (the unit suite must stay fast), and the fast eigenvalues against
 * dgeev at a few speeds of each design where no two roots are close. */
static void test_random_designs(void **state)
{
    enum { NDESIGN = 1200 };
    uint64_t seed = 20070905u; /* fixed */
    bike_eig_ws *ws = bike_eig_ws_alloc();
    size_t d, used = 0, none = 0, nocap = 0, multi = 0, maxn = 0;
    size_t ncompare = 0, narrow = 0, nsorted = 0;
    double worst = 0.0, worst_eig = 0.0;

    (void)state;
    for (d = 0; d < NDESIGN; d++) {
        bike_params p;
        bike_model m;
        bike_err err;
        bike_stable_set ex, sw;
        bike_sweep_opts o;
        size_t i, k;
        int pass;
        rand_design(&seed, &p);
        if ((bike_params_check(&p, &err) != BIKE_OK) ||
            (bike_model_from_params(&p, &m, &err) != BIKE_OK)) {
            continue;
        }
        used++;
        assert_int_equal(bike_eig_stable_exact(&m, 0.0, 20.0, &ex, &err),
                         BIKE_OK);
        if (ex.n == 0) {
            none++;
        }
        if (ex.n > 1) {
            multi++;
        }
        if (ex.n > maxn) {
            maxn = ex.n;
        }
        if ((ex.n > 0) && isnan(bike_eig_capsize_speed(&ex))) {
            nocap++;
        }
        for (i = 0; i < ex.n; i++) {
            /* Narrower than the 0.02 m/s grid: found only by the search
             * around local extrema of max Re (eig.c, "Narrow intervals"). */
            if (ex.iv[i].hi - ex.iv[i].lo < 20.0 / 1000.0) {
                narrow++;
            }
        }
        for (pass = 0; pass < ((d % 10 == 0) ? 2 : 1); pass++) {
            bike_eig_sweep_defaults(&o);
            o.use_dgeev = pass;
            assert_int_equal(bike_eig_stable_sweep(ws, &m, 0.0, 20.0, &o,
                                                   &sw, &err),
                             BIKE_OK);
            if (sw.n != ex.n) {
                print_error("design %zu (%s): exact has %zu intervals, "
                            "sweep %zu\n",
                            d, pass ? "dgeev" : "fast", ex.n, sw.n);
                for (i = 0; i < ex.n; i++) {
                    print_error("  exact [%.17g, %.17g]\n", ex.iv[i].lo,
                                ex.iv[i].hi);
                }
                for (i = 0; i < sw.n; i++) {
                    print_error("  sweep [%.17g, %.17g]\n", sw.iv[i].lo,
                                sw.iv[i].hi);
                }
                fail();
            }
            for (i = 0; i < ex.n; i++) {
                double e = fmax(fabs(ex.iv[i].lo - sw.iv[i].lo),
                                fabs(ex.iv[i].hi - sw.iv[i].hi));
                if (e > worst) {
                    worst = e;
                }
                assert_close(sw.iv[i].lo, ex.iv[i].lo, 0.0, 1e-9);
                assert_close(sw.iv[i].hi, ex.iv[i].hi, 0.0, 1e-9);
                if ((ex.iv[i].lo_kind == BIKE_BOUND_WEAVE) ||
                    (ex.iv[i].lo_kind == BIKE_BOUND_CAPSIZE)) {
                    assert_int_equal(sw.iv[i].lo_kind, ex.iv[i].lo_kind);
                }
                if ((ex.iv[i].hi_kind == BIKE_BOUND_WEAVE) ||
                    (ex.iv[i].hi_kind == BIKE_BOUND_CAPSIZE)) {
                    assert_int_equal(sw.iv[i].hi_kind, ex.iv[i].hi_kind);
                }
            }
        }
        /* Fast eigenvalues against dgeev, away from close roots. */
        {
            double v[21], re1[84], im1[84], re2[84], im2[84];
            for (k = 0; k < 21; k++) {
                v[k] = (double)k;
            }
            assert_int_equal(bike_eig_sweep(ws, &m, v, 21, re1, im1, NULL),
                             BIKE_OK);
            assert_int_equal(bike_eig_sweep_dgeev(ws, &m, v, 21, re2, im2,
                                                  NULL),
                             BIKE_OK);
            for (k = 0; k < 21; k++) {
                double sep = HUGE_VAL, sc = 1.0, rs[4], is[4];
                size_t a, b;
                /* The fast path's roots come in bike_eig_sort's order,
                 * bit for bit (eig.c sorts the two factors' pairs by
                 * merging them). */
                memcpy(rs, re1 + 4 * k, sizeof(rs));
                memcpy(is, im1 + 4 * k, sizeof(is));
                bike_eig_sort(rs, is, NULL);
                assert_memory_equal(rs, re1 + 4 * k, sizeof(rs));
                assert_memory_equal(is, im1 + 4 * k, sizeof(is));
                nsorted++;
                for (a = 0; a < 4; a++) {
                    sc = fmax(sc, hypot(re2[4 * k + a], im2[4 * k + a]));
                    for (b = 0; b < a; b++) {
                        sep = fmin(sep, hypot(re2[4 * k + a] -
                                                  re2[4 * k + b],
                                              im2[4 * k + a] -
                                                  im2[4 * k + b]));
                    }
                }
                if (sep < 1e-2 * sc) {
                    continue; /* near-double: both good only to ~1e-8 */
                }
                ncompare++;
                for (a = 0; a < 4; a++) {
                    double e = hypot(re1[4 * k + a] - re2[4 * k + a],
                                     im1[4 * k + a] - im2[4 * k + a]);
                    worst_eig = fmax(worst_eig, e / sc);
                    assert_true(e <= 1e-12 * sc);
                }
            }
        }
    }
    printf("random designs: %zu realizable of %d; %zu without a stable "
           "speed in 0..20 m/s, %zu stable with no capsize speed up to 20 "
           "m/s, %zu with more than one stable interval (at most %zu), "
           "%zu intervals narrower than the grid; max |exact - sweep| %.2g m/s; fast vs dgeev at %zu speeds: max "
           "relative diff %.2g\n",
           used, NDESIGN, none, nocap, multi, maxn, narrow, worst, ncompare,
           worst_eig);
    assert_true(used >= 1000);
    assert_true(none > 0);
    assert_true(nocap > 0);
    assert_true(narrow > 0);
    assert_true(nsorted == 21 * used);
    bike_eig_ws_free(ws);
}

/* A design with two stable intervals, found by rand_design (the only one
 * in 20000 with this seed; 17 digits, so it is the same doubles): stable
 * on [2.68778, 2.70288] (capsize root enters the left half plane, then the
 * weave leaves it: a 0.015 m/s interval, narrower than the default grid)
 * and from 3.87871 upwards.  Exact and sweep (both paths) agree to 1e-9
 * m/s on both. */
static void test_two_intervals(void **state)
{
    bike_params p;
    bike_model m;
    bike_err err;
    bike_stable_set ex, sw;
    bike_sweep_opts o;
    bike_eig_ws *ws = bike_eig_ws_alloc();
    size_t i;
    int k;

    (void)state;
    for (i = 0; i < BIKE_NPARAMS; i++) {
        *bike_params_at(&p, i) = BIKE_TEST_TWO_INTERVALS[i];
    }
    assert_int_equal(bike_params_check(&p, &err), BIKE_OK);
    assert_int_equal(bike_model_from_params(&p, &m, &err), BIKE_OK);
    assert_int_equal(bike_eig_stable_exact(&m, 0.0, 20.0, &ex, &err),
                     BIKE_OK);
    assert_int_equal(ex.n, 2);
    assert_close(ex.iv[0].lo, 2.6877794097415042, 0.0, 1e-9);
    assert_int_equal(ex.iv[0].lo_kind, BIKE_BOUND_CAPSIZE);
    assert_int_equal(ex.iv[0].hi_kind, BIKE_BOUND_WEAVE);
    assert_close(ex.iv[1].lo, 3.8787108200055962, 0.0, 1e-9);
    for (k = 0; k < 2; k++) {
        bike_eig_sweep_defaults(&o);
        o.use_dgeev = k;
        assert_int_equal(bike_eig_stable_sweep(ws, &m, 0.0, 20.0, &o, &sw,
                                               &err),
                         BIKE_OK);
        assert_int_equal(sw.n, 2);
        for (i = 0; i < 2; i++) {
            assert_close(sw.iv[i].lo, ex.iv[i].lo, 0.0, 1e-9);
            assert_close(sw.iv[i].hi, ex.iv[i].hi, 0.0, 1e-9);
            assert_int_equal(sw.iv[i].lo_kind, ex.iv[i].lo_kind);
        }
    }
    bike_eig_ws_free(ws);
}

/* The sweep at high speed.  The benchmark's capsize
 * root tends to 0+ as 1/v (about 2.4e-8 1/s at 1e8 m/s) while the other
 * roots grow as v.  The fast path used to take the second factor's
 * constant term from the s^2 coefficient, where every digit cancels at
 * such speeds: the root came out as a multiple of 1.8e-8, max Re flipped
 * sign at rounding level and the sweep reported spurious stable
 * intervals near 9.8e7 m/s (and more than 16 to 1e9 m/s).  Now (a) the
 * fast path's capsize root equals dgeev's (balanced, backward stable) to
 * 1e-9 relative from 1e3 to 1e9 m/s; (b) the benchmark has no stable
 * speed in [10, 1e9] or [10, 1e12] m/s, exactly, and the sweep (fast and
 * dgeev) finds none; (c) the two-mass-skate, stable at every speed above
 * 2.84 m/s (exact), is one interval [10, 1e12] m/s by the sweep, although
 * from about 1e9 m/s on its two slowest roots are below the sign floor
 * (bike_eig_sign_floor): those points keep the last resolved sign.
 * (d) A list grows past its first allocation (no cap on the intervals of
 * a sweep: a10-core). */
static void test_sweep_high_speed(void **state)
{
    static const double TO[2] = {1e9, 1e12};
    bike_model m, tms;
    bike_params p;
    bike_eig_ws *ws = bike_eig_ws_alloc();
    bike_stable_list l = {0, 0, NULL};
    bike_interval iv = {1.0, 2.0, BIKE_BOUND_WEAVE, BIKE_BOUND_CAPSIZE};
    bike_stable_set ex;
    bike_sweep_opts o;
    bike_err err;
    double worst = 0.0, v;
    size_t i;
    int k, j;

    (void)state;
    benchmark_model(&m);
    bike_params_tms(&p);
    assert_int_equal(bike_model_from_params(&p, &tms, &err), BIKE_OK);
    for (v = 1e3; v <= 1e9; v *= 1.9) {
        double re[4], im[4], rd[4], id[4], A[16], fast = -HUGE_VAL;
        double dg = -HUGE_VAL, vv[3] = {v, 1.001 * v, 1.002 * v};
        double rr[12], ii[12];
        /* Three speeds so that the third is done from a warm start. */
        assert_int_equal(bike_eig_sweep_fast(ws, &m, vv, 3, rr, ii, NULL,
                                             NULL),
                         BIKE_OK);
        memcpy(re, rr + 8, sizeof(re));
        memcpy(im, ii + 8, sizeof(im));
        bike_model_A(&m, vv[2], A);
        assert_int_equal(bike_eig_values(ws, A, rd, id), BIKE_OK);
        for (j = 0; j < 4; j++) {
            fast = (re[j] > fast) ? re[j] : fast;
            dg = (rd[j] > dg) ? rd[j] : dg;
        }
        assert_true(fast > 0.0);
        worst = fmax(worst, fabs(fast - dg) / dg);
    }
    print_message("capsize root 1e3..1e9 m/s: fast vs dgeev max relative "
                  "difference %.2g\n", worst);
    assert_true(worst < 1e-9);
    for (i = 0; i < 2; i++) {
        assert_int_equal(bike_eig_stable_exact(&m, 10.0, TO[i], &ex, &err),
                         BIKE_OK);
        assert_int_equal(ex.n, 0);
        for (k = 0; k < 2; k++) {
            bike_eig_sweep_defaults(&o);
            o.use_dgeev = k;
            assert_int_equal(bike_eig_stable_sweep_list(ws, &m, 10.0, TO[i],
                                                        &o, &l, &err),
                             BIKE_OK);
            print_message("benchmark 10..%g m/s (%s): %zu intervals\n",
                          TO[i], k ? "dgeev" : "fast", l.n);
            assert_int_equal(l.n, 0);
            assert_int_equal(bike_eig_stable_sweep_list(ws, &tms, 10.0,
                                                        TO[i], &o, &l, &err),
                             BIKE_OK);
            print_message("two-mass-skate 10..%g m/s (%s): %zu intervals\n",
                          TO[i], k ? "dgeev" : "fast", l.n);
            assert_int_equal(l.n, 1);
            assert_close(l.iv[0].lo, 10.0, 0.0, 0.0);
            assert_close(l.iv[0].hi, TO[i], 0.0, 0.0);
        }
    }
    bike_stable_list_free(&l);
    for (i = 0; i < 100; i++) {
        assert_int_equal(bike_stable_list_push(&l, &iv), BIKE_OK);
    }
    assert_int_equal(l.n, 100);
    assert_true(l.cap >= 100);
    bike_stable_list_free(&l);
    assert_null(l.iv);
    bike_eig_ws_free(ws);
}

/* bike_eig_sign_floor: BIKE_EIG_SIGN_ULPS rounding errors of the largest
 * modulus (here |3 + 4i| = 5). */
static void test_sign_floor(void **state)
{
    const double re[4] = {1.0, 3.0, 3.0, -2.0}, im[4] = {0.0, 4.0, -4.0, 0.0};

    (void)state;
    assert_close(bike_eig_sign_floor(re, im),
                 BIKE_EIG_SIGN_ULPS * DBL_EPSILON * 5.0, 1e-15, 0.0);
}

/* The sigma margin set (bike_eig_stable_margin_each): with sigma = 0 it is
 * the exact set (the ends within 1e-9 m/s); with sigma = 0.2 1/s every
 * speed inside has max Re <= -0.2 and its ends are where max Re = -0.2
 * (to 1e-9 1/s), inside the exact set. */
static int collect(void *ctx, const bike_interval *iv)
{
    return bike_stable_list_push(ctx, iv);
}

static void test_margin_set(void **state)
{
    bike_model m;
    bike_eig_ws *ws = bike_eig_ws_alloc();
    bike_stable_list l = {0, 0, NULL};
    bike_stable_set ex;
    bike_err err;
    double mr;
    int k;

    (void)state;
    benchmark_model(&m);
    assert_int_equal(bike_eig_stable_exact(&m, 0.0, HUGE_VAL, &ex, &err),
                     BIKE_OK);
    assert_int_equal(bike_eig_stable_margin_each(ws, &m, 0.0, 20.0, 401,
                                                 1e-13, collect, &l, &err),
                     BIKE_OK);
    assert_int_equal(l.n, 1);
    assert_close(l.iv[0].lo, ex.iv[0].lo, 0.0, 1e-9);
    assert_close(l.iv[0].hi, ex.iv[0].hi, 0.0, 1e-9);
    l.n = 0;
    assert_int_equal(bike_eig_stable_margin_each(ws, &m, 0.2, 20.0, 401,
                                                 1e-13, collect, &l, &err),
                     BIKE_OK);
    assert_int_equal(l.n, 1);
    assert_true(l.iv[0].lo > ex.iv[0].lo);
    assert_true(l.iv[0].hi < ex.iv[0].hi);
    assert_int_equal(l.iv[0].lo_kind, BIKE_BOUND_OTHER);
    for (k = 0; k < 2; k++) {
        double v = (k == 0) ? l.iv[0].lo : l.iv[0].hi;
        assert_int_equal(bike_eig_max_real(ws, &m, v, &mr), BIKE_OK);
        assert_close(mr, -0.2, 0.0, 1e-9);
    }
    for (k = 1; k < 10; k++) {
        double v = l.iv[0].lo + (l.iv[0].hi - l.iv[0].lo) * k / 10.0;
        assert_int_equal(bike_eig_max_real(ws, &m, v, &mr), BIKE_OK);
        assert_true(mr <= -0.2);
    }
    assert_int_equal(bike_eig_stable_margin_each(ws, &m, -1.0, 20.0, 401,
                                                 1e-13, collect, &l, &err),
                     BIKE_EINVAL);
    bike_stable_list_free(&l);
    bike_eig_ws_free(ws);
}


/* The exact margin set (bike_eig_stable_exact_margin) against the sweep
 * margin set (bike_eig_stable_margin_each: dgeev on a grid, bisected to
 * 1e-13 m/s), an independent method.  The benchmark (Meijaard et al. 2007
 * parameters): sigma = 0 is the plain exact set bit for bit; sigma =
 * 1e-12 1/s, through the shifted polynomials, lies within 1e-9 m/s of it;
 * sigma = 0.1 and 0.2 1/s agree with the sweep to 1e-9 m/s, end where
 * max Re = -sigma (dgeev, 1e-9 1/s) with the weave (a complex pair) below
 * and the capsize root above; sigma = 0.5 1/s leaves an interval
 * [4.7133, 4.7370] m/s, narrower than the sweep's 0.05 m/s grid (which
 * misses it) but checked by dgeev; sigma = 1 1/s leaves nothing.  Errors:
 * sigma < 0 and NaN. */
static void test_margin_exact_benchmark(void **state)
{
    static const double SIG[] = {0.1, 0.2};
    bike_model m;
    bike_eig_ws *ws = bike_eig_ws_alloc();
    bike_stable_list l = {0, 0, NULL};
    bike_stable_set ex, mg;
    bike_err err;
    double mr;
    size_t i;
    int k;

    (void)state;
    benchmark_model(&m);
    for (k = 0; k < 2; k++) {
        double vmax = (k == 0) ? HUGE_VAL : 20.0;
        assert_int_equal(bike_eig_stable_exact(&m, 0.0, vmax, &ex, &err),
                         BIKE_OK);
        memset(&mg, 0xa5, sizeof(mg));
        assert_int_equal(bike_eig_stable_exact_margin(&m, 0.0, 0.0, vmax,
                                                      &mg, &err),
                         BIKE_OK);
        assert_int_equal(mg.n, ex.n);
        assert_memory_equal(mg.iv, ex.iv, ex.n * sizeof(ex.iv[0]));
    }
    assert_int_equal(bike_eig_stable_exact_margin(&m, 1e-12, 0.0, HUGE_VAL,
                                                  &mg, &err),
                     BIKE_OK);
    assert_int_equal(mg.n, 1);
    assert_close(mg.iv[0].lo, ex.iv[0].lo, 0.0, 1e-9);
    assert_close(mg.iv[0].hi, ex.iv[0].hi, 0.0, 1e-9);
    assert_true(mg.iv[0].lo > ex.iv[0].lo);
    assert_true(mg.iv[0].hi < ex.iv[0].hi);
    for (i = 0; i < 2; i++) {
        l.n = 0;
        assert_int_equal(bike_eig_stable_exact_margin(&m, SIG[i], 0.0,
                                                      HUGE_VAL, &mg, &err),
                         BIKE_OK);
        assert_int_equal(bike_eig_stable_margin_each(ws, &m, SIG[i], 20.0,
                                                     401, 1e-13, collect, &l,
                                                     &err),
                         BIKE_OK);
        assert_int_equal(mg.n, 1);
        assert_int_equal(l.n, 1);
        assert_close(mg.iv[0].lo, l.iv[0].lo, 0.0, 1e-9);
        assert_close(mg.iv[0].hi, l.iv[0].hi, 0.0, 1e-9);
        assert_int_equal(mg.iv[0].lo_kind, BIKE_BOUND_WEAVE);
        assert_int_equal(mg.iv[0].hi_kind, BIKE_BOUND_CAPSIZE);
        for (k = 0; k < 2; k++) {
            double v = (k == 0) ? mg.iv[0].lo : mg.iv[0].hi;
            assert_int_equal(bike_eig_max_real(ws, &m, v, &mr), BIKE_OK);
            assert_close(mr, -SIG[i], 0.0, 1e-9);
        }
    }
    l.n = 0;
    assert_int_equal(bike_eig_stable_exact_margin(&m, 0.5, 0.0, HUGE_VAL,
                                                  &mg, &err),
                     BIKE_OK);
    assert_int_equal(bike_eig_stable_margin_each(ws, &m, 0.5, 20.0, 401,
                                                 1e-13, collect, &l, &err),
                     BIKE_OK);
    assert_int_equal(l.n, 0);
    assert_int_equal(mg.n, 1);
    assert_close(mg.iv[0].lo, 4.7133, 0.0, 1e-4);
    assert_close(mg.iv[0].hi, 4.7370, 0.0, 1e-4);
    assert_int_equal(bike_eig_max_real(ws, &m, 0.5 * (mg.iv[0].lo +
                                                      mg.iv[0].hi),
                                       &mr),
                     BIKE_OK);
    assert_true(mr < -0.5);
    assert_int_equal(bike_eig_stable_exact_margin(&m, 1.0, 0.0, HUGE_VAL,
                                                  &mg, &err),
                     BIKE_OK);
    assert_int_equal(mg.n, 0);
    assert_int_equal(bike_eig_stable_exact_margin(&m, -0.1, 0.0, HUGE_VAL,
                                                  &mg, &err),
                     BIKE_EINVAL);
    assert_int_equal(bike_eig_stable_exact_margin(&m, nan(""), 0.0,
                                                  HUGE_VAL, &mg, &err),
                     BIKE_EINVAL);
    bike_stable_list_free(&l);
    bike_eig_ws_free(ws);
}

/* Random designs (bike_test_rand.h), sigma = 0.05, 0.3 and 1 1/s over
 * [0, 20] m/s: the exact margin set lies inside the plain exact set and
 * shrinks as sigma grows; against the sweep margin set on 1001 points,
 * every interval of one has a partner in the other with both ends within
 * 1e-7 m/s, except intervals narrower than two grid cells that the sweep
 * misses (each checked by dgeev at its midpoint: max Re < -sigma); at
 * every exact end inside the range max Re = -sigma to 1e-7 1/s. */
static int set_contains(const bike_stable_set *s, double lo, double hi)
{
    size_t i;

    for (i = 0; i < s->n; i++) {
        if ((lo >= s->iv[i].lo) && (hi <= s->iv[i].hi)) {
            return 1;
        }
    }
    return 0;
}

/* The margin conditions with the shift written out
 * (bike_eig_margin_conditions) against the generic tool: the benchmark's
 * quartic as polynomials in v, shifted by bike_num_quartic_shift, its
 * conditions by bike_num_hurwitz4_poly; evaluated at speeds 0..20 m/s for
 * random designs and three margins, they agree to rounding. */
static void test_margin_conditions_shift(void **state)
{
    static const double SIG[3] = {0.05, 0.3, 1.0};
    uint64_t seed = 777u; /* fixed */
    size_t d, k, c, i, compared = 0;
    double worst[BIKE_NUM_HW_N] = {0.0};

    (void)state;
    for (d = 0; d < 100; d++) {
        bike_params p;
        bike_model m;
        bike_err err;
        double P[BIKE_CHARPOLY_NCOEF];
        rand_design(&seed, &p);
        if ((bike_params_check(&p, &err) != BIKE_OK) ||
            (bike_model_from_params(&p, &m, &err) != BIKE_OK)) {
            continue;
        }
        bike_model_charpoly_v(&m, P);
        for (k = 0; k < 3; k++) {
            bike_num_quartic_t q;
            bike_num_hurwitz_t a, b;
            memset(&q, 0, sizeof(q));
            q.deg = 4;
            q.a[4][0] = P[0];
            q.a[3][1] = P[1];
            q.a[2][0] = P[2];
            q.a[2][2] = P[3];
            q.a[1][1] = P[4];
            q.a[1][3] = P[5];
            q.a[0][0] = P[6];
            q.a[0][2] = P[7];
            q.a[0][4] = P[8];
            bike_num_quartic_shift(&q, -SIG[k]);
            bike_num_hurwitz4_poly(&q, &b);
            bike_eig_margin_conditions(&m, SIG[k], &a);
            for (c = 0; c < BIKE_NUM_HW_N; c++) {
                for (i = 0; i <= 20; i++) {
                    double v = (double)i;
                    double x = bike_num_poly_eval(a.c[c], a.deg, v);
                    double y = bike_num_poly_eval(b.c[c], b.deg, v);
                    double scale = 0.0;
                    size_t j;
                    for (j = 0; j <= b.deg; j++) {
                        scale += fabs(b.c[c][j]) * pow(v, (double)j);
                    }
                    if (scale > 0.0) {
                        worst[c] = fmax(worst[c], fabs(x - y) / scale);
                    }
                    compared++;
                }
            }
        }
    }
    print_message("margin conditions: %zu values, largest difference of "
                  "the coefficients' terms: b0..b3 %.2g %.2g %.2g %.2g, D3 "
                  "%.2g\n",
                  compared, worst[0], worst[1], worst[2], worst[3], worst[4]);
    assert_true(compared > 10000);
    for (c = 0; c < BIKE_NUM_HW_N; c++) {
        /* D3 = b1 b2 b3 - b4 b1^2 - b0 b3^2 cancels: its terms are larger
         * than its coefficients */
        assert_true(worst[c] < ((c == BIKE_NUM_HW_D3) ? 1e-10 : 1e-13));
    }
}

/* The margin conditions bike_eig_margin_conditions forms (its products
 * unrolled at the benchmark's degrees) against bike_num_hurwitz4_poly of
 * the same quartic of p(z - sigma), written out as in eig.c: the same
 * bytes, coefficient by coefficient and the degree, for random designs,
 * the benchmark (Meijaard et al. 2007) and six margins. */
static void test_margin_conditions_bytes(void **state)
{
    static const double SIG[6] = {1e-12, 0.01, 0.1, 0.2385, 1.0, 7.5};
    uint64_t seed = 4711u; /* fixed */
    size_t d, k, compared = 0;

    (void)state;
    for (d = 0; d < 200; d++) {
        bike_params p;
        bike_model m;
        bike_err err;
        double P[BIKE_CHARPOLY_NCOEF];
        if (d == 0) {
            bike_params_benchmark(&p);
        } else {
            rand_design(&seed, &p);
        }
        if ((bike_params_check(&p, &err) != BIKE_OK) ||
            (bike_model_from_params(&p, &m, &err) != BIKE_OK)) {
            continue;
        }
        bike_model_charpoly_v(&m, P);
        for (k = 0; k < 6; k++) {
            double sg = SIG[k], s2 = sg * sg, s3 = s2 * sg;
            bike_num_quartic_t q;
            bike_num_hurwitz_t a, b;
            size_t c;
            memset(&q, 0, sizeof(q));
            q.deg = 4;
            q.a[4][0] = P[0];
            q.a[3][0] = -4.0 * sg * P[0];
            q.a[3][1] = P[1];
            q.a[2][0] = 6.0 * s2 * P[0] + P[2];
            q.a[2][1] = -3.0 * sg * P[1];
            q.a[2][2] = P[3];
            q.a[1][0] = -4.0 * s3 * P[0] - 2.0 * sg * P[2];
            q.a[1][1] = 3.0 * s2 * P[1] + P[4];
            q.a[1][2] = -2.0 * sg * P[3];
            q.a[1][3] = P[5];
            q.a[0][0] = s2 * s2 * P[0] + s2 * P[2] + P[6];
            q.a[0][1] = -s3 * P[1] - sg * P[4];
            q.a[0][2] = s2 * P[3] + P[7];
            q.a[0][3] = -sg * P[5];
            q.a[0][4] = P[8];
            bike_num_hurwitz4_poly(&q, &b);
            bike_eig_margin_conditions(&m, sg, &a);
            assert_int_equal(a.deg, b.deg);
            for (c = 0; c < BIKE_NUM_HW_N; c++) {
                assert_memory_equal(a.c[c], b.c[c], sizeof(a.c[c]));
            }
            compared++;
        }
    }
    assert_true(compared > 600);
}

/* The exact margin set over [0, inf) against one built without its
 * shortcuts: every root of b0, b2, b3 and D3 (bike_num_poly_roots over
 * all v > 0, not only inside the plain set), every piece between them
 * kept when all the conditions hold at its midpoint.  The ends agree to
 * 1e-12 relative and the kinds exactly (the same polynomials; the
 * brackets of their roots differ), for random designs and five margins
 * (a wrong count of a condition's roots in a plain interval drops or adds
 * an end). */
static void margin_reference(const bike_model *m, double sigma,
                             bike_stable_set *set)
{
    static const int COND[4] = {BIKE_NUM_HW_A0, BIKE_NUM_HW_A2,
                                BIKE_NUM_HW_A3, BIKE_NUM_HW_D3};
    bike_num_hurwitz_t h;
    double br[4 * BIKE_NUM_POLY_MAXDEG + 2];
    int kind[4 * BIKE_NUM_POLY_MAXDEG + 2];
    size_t nb = 0, i, j, k;

    bike_eig_margin_conditions(m, sigma, &h);
    br[nb] = 0.0;
    kind[nb++] = BIKE_BOUND_RANGE;
    for (k = 0; k < 4; k++) {
        double r[BIKE_NUM_POLY_MAXDEG];
        size_t nr = bike_num_poly_roots(h.c[COND[k]], h.deg, 0.0, HUGE_VAL,
                                        r);
        for (i = 0; i < nr; i++) {
            if (r[i] > 0.0) {
                br[nb] = r[i];
                kind[nb++] = (COND[k] == BIKE_NUM_HW_D3) ? BIKE_BOUND_WEAVE
                             : (COND[k] == BIKE_NUM_HW_A0)
                                 ? BIKE_BOUND_CAPSIZE
                                 : BIKE_BOUND_OTHER;
            }
        }
    }
    for (i = 2; i < nb; i++) { /* insertion sort of br[1 ..] */
        for (j = i; (j > 1) && (br[j - 1] > br[j]); j--) {
            double t = br[j];
            int tk = kind[j];
            br[j] = br[j - 1];
            kind[j] = kind[j - 1];
            br[j - 1] = t;
            kind[j - 1] = tk;
        }
    }
    br[nb] = HUGE_VAL;
    kind[nb++] = BIKE_BOUND_INF;
    set->n = 0;
    for (i = 0; i + 1 < nb; i++) {
        double a = br[i], b = br[i + 1];
        double mid = isinf(b) ? 2.0 * a + 1.0 : 0.5 * (a + b);
        if (!(b > a) || !bike_num_hurwitz_poly_positive(&h, mid)) {
            continue;
        }
        if ((set->n > 0) && (set->iv[set->n - 1].hi == a)) {
            set->iv[set->n - 1].hi = b;
            set->iv[set->n - 1].hi_kind = (bike_bound)kind[i + 1];
            continue;
        }
        assert_true(set->n < BIKE_MAX_INTERVALS);
        set->iv[set->n].lo = a;
        set->iv[set->n].lo_kind = (bike_bound)kind[i];
        set->iv[set->n].hi = b;
        set->iv[set->n].hi_kind = (bike_bound)kind[i + 1];
        set->n++;
    }
}

static void test_margin_exact_reference(void **state)
{
    static const double SIG[5] = {0.01, 0.05, 0.1, 0.3, 1.0};
    uint64_t seed = 1234567u; /* fixed */
    size_t d, k, i, intervals = 0;

    (void)state;
    for (d = 0; d < 3000; d++) {
        bike_params p;
        bike_model m;
        bike_err err;
        rand_design(&seed, &p);
        if ((bike_params_check(&p, &err) != BIKE_OK) ||
            (bike_model_from_params(&p, &m, &err) != BIKE_OK)) {
            continue;
        }
        for (k = 0; k < 5; k++) {
            bike_stable_set mg, ref;
            assert_int_equal(bike_eig_stable_exact_margin(&m, SIG[k], 0.0,
                                                          HUGE_VAL, &mg,
                                                          &err),
                             BIKE_OK);
            margin_reference(&m, SIG[k], &ref);
            if (mg.n != ref.n) {
                print_error("design %zu sigma %g: %zu intervals, the "
                            "reference %zu\n",
                            d, SIG[k], mg.n, ref.n);
            }
            assert_int_equal(mg.n, ref.n);
            for (i = 0; i < mg.n; i++) {
                assert_close(mg.iv[i].lo, ref.iv[i].lo, 1e-12, 0.0);
                assert_close(mg.iv[i].hi, ref.iv[i].hi, 1e-12, 0.0);
                assert_int_equal(mg.iv[i].lo_kind, ref.iv[i].lo_kind);
                assert_int_equal(mg.iv[i].hi_kind, ref.iv[i].hi_kind);
            }
            intervals += mg.n;
        }
    }
    print_message("margin sets against the reference: %zu intervals\n",
                  intervals);
    assert_true(intervals > 5000);
}

static void test_margin_exact_random(void **state)
{
    enum { NDESIGN = 240, POINTS = 1001 };
    static const double SIG[3] = {0.05, 0.3, 1.0};
    const double cell = 20.0 / (double)(POINTS - 1);
    uint64_t seed = 20240613u; /* fixed */
    bike_eig_ws *ws = bike_eig_ws_alloc();
    bike_stable_list l = {0, 0, NULL};
    size_t d, nonempty = 0, compared = 0, missed = 0, ends = 0;
    double worst = 0.0;

    (void)state;
    for (d = 0; d < NDESIGN; d++) {
        bike_params p;
        bike_model m;
        bike_err err;
        bike_stable_set ex, mg[3];
        size_t i, j, k;
        rand_design(&seed, &p);
        if ((bike_params_check(&p, &err) != BIKE_OK) ||
            (bike_model_from_params(&p, &m, &err) != BIKE_OK)) {
            continue;
        }
        assert_int_equal(bike_eig_stable_exact(&m, 0.0, 20.0, &ex, &err),
                         BIKE_OK);
        for (k = 0; k < 3; k++) {
            assert_int_equal(bike_eig_stable_exact_margin(&m, SIG[k], 0.0,
                                                          20.0, &mg[k], &err),
                             BIKE_OK);
            nonempty += (mg[k].n > 0);
            for (i = 0; i < mg[k].n; i++) {
                const bike_interval *iv = &mg[k].iv[i];
                assert_true(iv->lo < iv->hi);
                assert_true(set_contains(&ex, iv->lo, iv->hi));
                if (k > 0) {
                    assert_true(set_contains(&mg[k - 1], iv->lo, iv->hi));
                }
                for (j = 0; j < 2; j++) {
                    double v = (j == 0) ? iv->lo : iv->hi, mr;
                    bike_bound kd = (j == 0) ? iv->lo_kind : iv->hi_kind;
                    if (kd == BIKE_BOUND_RANGE) {
                        continue;
                    }
                    assert_int_equal(bike_eig_max_real(ws, &m, v, &mr),
                                     BIKE_OK);
                    assert_close(mr, -SIG[k], 0.0, 1e-7);
                    ends++;
                }
            }
            l.n = 0;
            assert_int_equal(bike_eig_stable_margin_each(ws, &m, SIG[k],
                                                         20.0, POINTS, 1e-13,
                                                         collect, &l, &err),
                             BIKE_OK);
            /* every sweep interval has an exact partner */
            for (j = 0; j < l.n; j++) {
                int found = 0;
                for (i = 0; i < mg[k].n; i++) {
                    double e = fmax(fabs(mg[k].iv[i].lo - l.iv[j].lo),
                                    fabs(mg[k].iv[i].hi - l.iv[j].hi));
                    if (e <= 1e-7) {
                        found = 1;
                        worst = fmax(worst, e);
                        compared++;
                    }
                }
                if (!found) {
                    print_error("design %zu sigma %g: sweep [%.17g, %.17g] "
                                "has no exact partner\n",
                                d, SIG[k], l.iv[j].lo, l.iv[j].hi);
                }
                assert_true(found);
            }
            /* every exact interval without a partner is narrow */
            for (i = 0; i < mg[k].n; i++) {
                int found = 0;
                for (j = 0; j < l.n; j++) {
                    found = found ||
                            (fmax(fabs(mg[k].iv[i].lo - l.iv[j].lo),
                                  fabs(mg[k].iv[i].hi - l.iv[j].hi)) <= 1e-7);
                }
                if (!found) {
                    double mid = 0.5 * (mg[k].iv[i].lo + mg[k].iv[i].hi), mr;
                    assert_true(mg[k].iv[i].hi - mg[k].iv[i].lo < 2.0 * cell);
                    assert_int_equal(bike_eig_max_real(ws, &m, mid, &mr),
                                     BIKE_OK);
                    assert_true(mr < -SIG[k]);
                    missed++;
                }
            }
        }
    }
    print_message("margin sets: %zu non-empty, %zu intervals agree with the "
                  "sweep (worst end %.3g m/s), %zu narrow ones only exact, "
                  "%zu ends at max Re = -sigma\n",
                  nonempty, compared, worst, missed, ends);
    assert_true(compared > 100); /* the comparison is exercised */
    assert_true(ends > 200);
    bike_stable_list_free(&l);
    bike_eig_ws_free(ws);
}

int main(void)
{
    const struct CMUnitTest tests[] = {
        cmocka_unit_test(test_table2_dgeev),
        cmocka_unit_test(test_table2_fast),
        cmocka_unit_test(test_weave_capsize_speeds),
        cmocka_unit_test(test_weave_onset),
        cmocka_unit_test(test_eig_vs_charpoly),
        cmocka_unit_test(test_fast_vs_dgeev),
        cmocka_unit_test(test_sort),
        cmocka_unit_test(test_vectors),
        cmocka_unit_test(test_tms),
        cmocka_unit_test(test_errors),
        cmocka_unit_test(test_random_designs),
        cmocka_unit_test(test_two_intervals),
        cmocka_unit_test(test_sweep_high_speed),
        cmocka_unit_test(test_sign_floor),
        cmocka_unit_test(test_margin_set),
        cmocka_unit_test(test_margin_exact_benchmark),
        cmocka_unit_test(test_margin_conditions_shift),
        cmocka_unit_test(test_margin_exact_random),
        cmocka_unit_test(test_margin_conditions_bytes),
        cmocka_unit_test(test_margin_exact_reference),
    };
    return cmocka_run_group_tests(tests, NULL, NULL);
}
