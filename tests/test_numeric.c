/* test_numeric.c: the shared numeric tools (src/core/numeric.c): grids,
 * bisection, golden-section search, the Lienard-Chipart conditions of a
 * quartic, the roots of polynomials and quadratics, splitmix64 and the
 * rate measurement of a time response.
 *
 * Oracles: closed-form roots and minima; quartics built from chosen roots
 * (stable iff every root has Re < 0: Lienard & Chipart 1914, Gantmacher
 * 1959 Vol. 2 Ch. XV); sampled signals A e^(s t) cos(w t + p) with known s
 * and w; and the benchmark bicycle simulated at 3 m/s, whose weave grows
 * at 1.706756 1/s with 2.315824 rad/s (Meijaard et al. 2007, Table 2),
 * against the eigenvalues of the same model (bike_eig).
 */
#include "bike_test.h"
#include "bike_test_rand.h"

#include <float.h>
#include <stdlib.h>
#include <string.h>

#include "bike_eig.h"
#include "bike_model.h"
#include "bike_numeric.h"
#include "bike_params.h"
#include "bike_sim.h"

/* ---- grid ----------------------------------------------------------------- */

static void test_grid(void **state)
{
    (void)state;
    assert_close(bike_num_grid(0.1, 0.7, 0, 7), 0.1, 0.0, 0.0);
    assert_close(bike_num_grid(0.1, 0.7, 6, 7), 0.7, 0.0, 0.0);
    assert_close(bike_num_grid(0.1, 0.7, 3, 7), 0.4, 1e-15, 0.0);
    /* 0.1 + 0.6 * 6 / 6 need not round to 0.7: the end is exact anyway */
    assert_close(bike_num_grid(-2.385, 1e9, 1000, 1001), 1e9, 0.0, 0.0);
    assert_close(bike_num_mid(-DBL_MAX, DBL_MAX), 0.0, 0.0, 0.0);
    assert_close(bike_num_mid(DBL_MAX, DBL_MAX), DBL_MAX, 0.0, 0.0);
}

/* ---- bisection -------------------------------------------------------------- */

typedef struct fcount {
    double c;      /* root of x^3 - c or x - c */
    int cubic;
    size_t calls;
    size_t fail_at; /* call number that fails (0: none) */
    int exact;      /* an exact zero is the root (BIKE_NUM_FOUND) */
} fcount;

static int side_fn(double x, void *ctx, int *side)
{
    fcount *f = ctx;
    double v = f->cubic ? x * x * x - f->c : x - f->c;

    f->calls++;
    if ((f->fail_at > 0) && (f->calls == f->fail_at)) {
        return BIKE_EFAIL;
    }
    *side = (v < 0.0);
    return (f->exact && (v == 0.0)) ? BIKE_NUM_FOUND : BIKE_OK;
}

/* To the last bit: cbrt(2) between adjacent doubles; to an absolute width
 * in exactly ceil(log2(w0 / atol)) steps; to a relative width. */
static void test_bisect_tolerances(void **state)
{
    static const bike_num_tol LAST = {0.0, 0.0, 0};
    fcount f = {2.0, 1, 0, 0, 0};
    bike_num_tol tol = {1e-6, 0.0, 0};
    double lo = 1.0, hi = 2.0;

    (void)state;
    assert_int_equal(bike_num_bisect(side_fn, &f, 1, &lo, &hi, &LAST),
                     BIKE_OK);
    assert_true(lo < hi);
    assert_true(nextafter(lo, HUGE_VAL) == hi);
    assert_true(lo * lo * lo < 2.0);
    assert_true(hi * hi * hi >= 2.0);
    assert_close(bike_num_mid(lo, hi), cbrt(2.0), 2.0 * DBL_EPSILON, 0.0);

    f.calls = 0;
    lo = 1.0;
    hi = 2.0;
    assert_int_equal(bike_num_bisect(side_fn, &f, 1, &lo, &hi, &tol),
                     BIKE_OK);
    assert_true(hi - lo <= 1e-6);
    assert_int_equal(f.calls, 20); /* 2^-20 < 1e-6 < 2^-19 */
    assert_true((lo * lo * lo < 2.0) && (hi * hi * hi >= 2.0));

    f.cubic = 0;
    f.c = 1234567.891;
    tol.atol = 0.0;
    tol.rtol = 1e-12;
    lo = 1e6;
    hi = 2e6;
    assert_int_equal(bike_num_bisect(side_fn, &f, 1, &lo, &hi, &tol),
                     BIKE_OK);
    assert_true(hi - lo <= 1e-12 * hi);
    assert_true(hi - lo > 0.5e-12 * hi);
    assert_true((lo < f.c) && (hi >= f.c));
}

/* An exact root ends the bisection there; a failing callback's status is
 * returned with the last bracket; max_iter caps the halvings; a bracket
 * over the whole double range still ends at adjacent doubles within
 * BIKE_NUM_MAX_ITER. */
static void test_bisect_stops(void **state)
{
    static const bike_num_tol LAST = {0.0, 0.0, 0};
    fcount f = {0.75, 0, 0, 0, 1};
    bike_num_tol five = {0.0, 0.0, 5};
    double lo = 0.0, hi = 1.0;

    (void)state;
    assert_int_equal(bike_num_bisect(side_fn, &f, 1, &lo, &hi, &LAST),
                     BIKE_NUM_FOUND);
    assert_close(lo, 0.75, 0.0, 0.0);
    assert_close(hi, 0.75, 0.0, 0.0);
    assert_int_equal(f.calls, 2);

    f.c = 0.3;
    f.calls = 0;
    f.fail_at = 3;
    lo = 0.0;
    hi = 1.0;
    assert_int_equal(bike_num_bisect(side_fn, &f, 1, &lo, &hi, &LAST),
                     BIKE_EFAIL);
    assert_close(hi - lo, 0.25, 0.0, 0.0);
    assert_true((lo <= 0.3) && (hi >= 0.3));

    f.fail_at = 0;
    f.exact = 0;
    f.calls = 0;
    lo = 0.0;
    hi = 1.0;
    assert_int_equal(bike_num_bisect(side_fn, &f, 1, &lo, &hi, &five),
                     BIKE_OK);
    assert_close(hi - lo, 1.0 / 32.0, 0.0, 0.0);
    assert_int_equal(f.calls, 5);

    f.c = 3.3e-200;
    f.calls = 0;
    lo = -DBL_MAX;
    hi = DBL_MAX;
    assert_int_equal(bike_num_bisect(side_fn, &f, 1, &lo, &hi, &LAST),
                     BIKE_OK);
    assert_true(nextafter(lo, HUGE_VAL) == hi);
    assert_true((lo < f.c) && (hi >= f.c));
    assert_true(f.calls < BIKE_NUM_MAX_ITER);
}

/* ---- golden-section search ---------------------------------------------------- */

typedef struct gcount {
    double x0, f0; /* f = (x - x0)^2 + f0 */
    int stop_below; /* FOUND once f < 0 */
    int constant;
    size_t calls;
    double last; /* the last x evaluated */
} gcount;

static int golden_fn(double x, void *ctx, double *f)
{
    gcount *g = ctx;

    g->calls++;
    g->last = x;
    *f = g->constant ? 1.0 : (x - g->x0) * (x - g->x0) + g->f0;
    return (g->stop_below && (*f < 0.0)) ? BIKE_NUM_FOUND : BIKE_OK;
}

/* A parabola's minimum to the width asked for, in 2 + ceil(log(w0 / tol)
 * / log(1 / R)) evaluations (each step keeps a fraction R of the
 * bracket). */
static void test_golden_minimum(void **state)
{
    static const double R = 0.61803398874989484820;
    gcount g = {0.3, 1.0, 0, 0, 0, 0.0};
    bike_num_tol tol = {1e-10, 0.0, 0};
    double x = 0.0, fx = HUGE_VAL;
    size_t want = 2 + (size_t)ceil(log(3.0 / 1e-10) / log(1.0 / R));

    (void)state;
    assert_int_equal(bike_num_golden(golden_fn, &g, -1.0, 2.0, &tol, &x, &fx),
                     BIKE_OK);
    assert_close(x, 0.3, 0.0, 1e-7); /* f is flat to eps below 1e-8 */
    assert_close(fx, 1.0, 1e-15, 0.0);
    assert_true((g.calls >= want - 1) && (g.calls <= want + 1));
}

/* An early stop at the first value of the wanted sign; a better point the
 * caller knew is kept; on a constant f the first point evaluated stays the
 * best and the bracket moves left on every tie. */
static void test_golden_stops(void **state)
{
    static const double R = 0.61803398874989484820;
    gcount g = {0.3, -1e-3, 1, 0, 0, 0.0};
    bike_num_tol tol = {1e-12, 0.0, 0};
    double x = 0.0, fx = HUGE_VAL;

    (void)state;
    assert_int_equal(bike_num_golden(golden_fn, &g, -1.0, 2.0, &tol, &x, &fx),
                     BIKE_NUM_FOUND);
    assert_true(fabs(x - 0.3) < sqrt(1e-3));
    assert_true(fx < 0.0);
    assert_true(g.calls < 20);

    g.stop_below = 0;
    g.f0 = 1.0;
    x = 7.0;
    fx = 0.5;
    assert_int_equal(bike_num_golden(golden_fn, &g, -1.0, 2.0, &tol, &x, &fx),
                     BIKE_OK);
    assert_close(x, 7.0, 0.0, 0.0);
    assert_close(fx, 0.5, 0.0, 0.0);

    g.constant = 1;
    x = 0.0;
    fx = HUGE_VAL;
    assert_int_equal(bike_num_golden(golden_fn, &g, -1.0, 2.0, &tol, &x, &fx),
                     BIKE_OK);
    assert_close(x, 2.0 - R * 3.0, 0.0, 0.0);
    assert_true(g.last < -1.0 + 1e-9); /* ties keep the left side */
}

/* ---- Routh-Hurwitz ------------------------------------------------------------ */

/* Coefficients a[j] (of s^j) of prod_k (s - r_k), r_k = re[k] + i im[k]
 * (conjugate pairs give real coefficients). */
static void quartic(const double re[4], const double im[4], double a[5])
{
    double pr[5] = {1.0, 0.0, 0.0, 0.0, 0.0}, pim[5] = {0.0};
    int k, j;

    for (k = 0; k < 4; k++) { /* p <- p (s - r_k) */
        for (j = k + 1; j >= 0; j--) {
            double lr = (j > 0) ? pr[j - 1] : 0.0;
            double li = (j > 0) ? pim[j - 1] : 0.0;
            double mr = re[k] * pr[j] - im[k] * pim[j];
            double mi = re[k] * pim[j] + im[k] * pr[j];
            pr[j] = lr - mr;
            pim[j] = li - mi;
        }
    }
    for (j = 0; j < 5; j++) {
        a[j] = pr[j];
    }
}

/* Known quartics: (s+1)(s+2)(s^2+s+3) is stable; with s - 0.1 for s + 1 a
 * real root crosses (a0 < 0); (s+1)(s+2)(s^2-0.2s+3) has every a_i > 0
 * but D3 < 0 (a pair crossed); (s+1)(s+2)(s^2+3) sits on the boundary,
 * D3 = 0 exactly. */
static void test_hurwitz_known(void **state)
{
    const double hopf[5] = {6.0, 8.6, 4.4, 2.8, 1.0};
    const double edge[5] = {6.0, 9.0, 5.0, 3.0, 1.0};
    double c[BIKE_NUM_HW_N];

    (void)state;
    /* (s^2 + 3 s + 2)(s^2 + s + 3) = s^4 + 4 s^3 + 8 s^2 + 11 s + 6 */
    {
        const double a[5] = {6.0, 11.0, 8.0, 4.0, 1.0};
        assert_int_equal(bike_num_hurwitz4_stable(a), 1);
        bike_num_hurwitz4(a, c);
        assert_close(c[BIKE_NUM_HW_D3], 11.0 * 8.0 * 4.0 - 121.0 - 96.0,
                     0.0, 0.0);
    }
    /* (s - 0.1)(s + 2)(s^2 + s + 3): a0 = -0.6 */
    {
        const double a[5] = {-0.6, 5.7, 4.9, 2.9, 1.0};
        assert_int_equal(bike_num_hurwitz4_stable(a), 0);
        bike_num_hurwitz4(a, c);
        assert_true(c[BIKE_NUM_HW_A0] < 0.0);
    }
    assert_int_equal(bike_num_hurwitz4_stable(hopf), 0);
    bike_num_hurwitz4(hopf, c);
    assert_true((c[BIKE_NUM_HW_A0] > 0.0) && (c[BIKE_NUM_HW_A1] > 0.0) &&
                (c[BIKE_NUM_HW_A2] > 0.0) && (c[BIKE_NUM_HW_A3] > 0.0));
    assert_true(c[BIKE_NUM_HW_D3] < 0.0);
    bike_num_hurwitz4(edge, c);
    assert_close(c[BIKE_NUM_HW_D3], 0.0, 0.0, 0.0);
    assert_int_equal(bike_num_hurwitz4_stable(edge), 0);
    {
        const double neg4[5] = {6.0, 11.0, 8.0, 4.0, -1.0};
        assert_int_equal(bike_num_hurwitz4_stable(neg4), 0);
    }
    assert_int_equal(bike_num_hurwitz_crossing(BIKE_NUM_HW_A0),
                     BIKE_NUM_CROSS_REAL);
    assert_int_equal(bike_num_hurwitz_crossing(BIKE_NUM_HW_D3),
                     BIKE_NUM_CROSS_HOPF);
    assert_int_equal(bike_num_hurwitz_crossing(BIKE_NUM_HW_A2),
                     BIKE_NUM_CROSS_OTHER);
    assert_string_equal(bike_num_hurwitz_name(BIKE_NUM_HW_D3), "D3");
    assert_string_equal(bike_num_hurwitz_name(BIKE_NUM_HW_A0), "a0");
}

/* Property: for 4000 quartics built from random roots (real or complex
 * pairs, real parts in [-3, 3] at least 0.02 from the axis), the
 * conditions say stable exactly when every root has Re < 0. */
static void test_hurwitz_random(void **state)
{
    unsigned long seed = 12345;
    int k, nst = 0;

    (void)state;
    for (k = 0; k < 4000; k++) {
        double re[4], im[4], a[5];
        int j, stable = 1;
        for (j = 0; j < 4; j += 2) {
            double u[3];
            int i;
            for (i = 0; i < 3; i++) {
                seed = seed * 6364136223846793005ul + 1442695040888963407ul;
                u[i] = (double)(seed >> 11) / 9007199254740992.0;
            }
            re[j] = -3.0 + 6.0 * u[0];
            if (fabs(re[j]) < 0.02) {
                re[j] = (re[j] < 0.0) ? -0.02 : 0.02;
            }
            if (u[2] < 0.5) { /* a complex pair */
                re[j + 1] = re[j];
                im[j] = 4.0 * u[1];
                im[j + 1] = -im[j];
            } else { /* two real roots */
                re[j + 1] = -3.0 + 6.0 * u[1];
                if (fabs(re[j + 1]) < 0.02) {
                    re[j + 1] = 0.02;
                }
                im[j] = im[j + 1] = 0.0;
            }
        }
        for (j = 0; j < 4; j++) {
            stable = stable && (re[j] < 0.0);
        }
        quartic(re, im, a);
        if (bike_num_hurwitz4_stable(a) != stable) {
            fail_msg("case %d: roots %g%+gi %g%+gi %g%+gi %g%+gi", k, re[0],
                     im[0], re[1], im[1], re[2], im[2], re[3], im[3]);
        }
        nst += stable;
    }
    assert_true(nst > 100); /* both outcomes are exercised */
    assert_true(nst < 3900);
}

/* The conditions as polynomials in t agree with the conditions of the
 * quartic evaluated at t: linear coefficients (the gain set's
 * structure, D3 a cubic) and quadratic ones; degree 3 deg. */
static void test_hurwitz_poly(void **state)
{
    bike_num_quartic_t q;
    bike_num_hurwitz_t h;
    int deg, k, i;

    (void)state;
    for (deg = 1; deg <= BIKE_NUM_HW_MAXDEG; deg++) {
        memset(&q, 0, sizeof(q));
        q.deg = (size_t)deg;
        for (i = 0; i < 5; i++) {
            for (k = 0; k <= deg; k++) {
                q.a[i][k] = 0.37 * (double)(i + 1) - 0.91 * (double)k +
                            0.113 * (double)(i * k);
            }
        }
        bike_num_hurwitz4_poly(&q, &h);
        assert_int_equal(h.deg, 3 * deg);
        for (k = 0; k < 7; k++) {
            double t = -2.385 + 0.77 * (double)k, a[5], c[BIKE_NUM_HW_N];
            int j;
            for (j = 0; j < 5; j++) {
                a[j] = bike_num_poly_eval(q.a[j], q.deg, t);
            }
            bike_num_hurwitz4(a, c);
            for (j = 0; j < BIKE_NUM_HW_N; j++) {
                double got = bike_num_poly_eval(h.c[j], h.deg, t);
                assert_close(got, c[j], 1e-12, 1e-12);
            }
            assert_int_equal(bike_num_hurwitz_poly_positive(&h, t),
                             (c[0] > 0.0) && (c[1] > 0.0) && (c[2] > 0.0) &&
                                 (c[3] > 0.0) && (c[4] > 0.0));
        }
    }
}

/* The degree bounds (BIKE_NUM_HW_D3_DEG, BIKE_NUM_HW_ROOTS) against the
 * true degree of D3 that bike_num_hurwitz4_poly forms, for coefficients
 * of the degrees of the benchmark in u and in v (bike_model.h) and of
 * the gain set (linear in k, a4 constant): 2, 6 and 3, roots 6, 16, 7;
 * and two where one term of D3 alone has the top degree. */
static void test_hurwitz_degrees(void **state)
{
    static const int DEGS[5][5] = {{2, 1, 1, 0, 0},
                                   {4, 3, 2, 1, 0},
                                   {1, 1, 1, 1, 0},
                                   {3, 0, 0, 1, 0},
                                   {0, 2, 0, 0, 1}};
    static const int WANT_D3[5] = {2, 6, 3, 5, 5};
    static const int WANT_ROOTS[5] = {6, 16, 7, 9, 7};
    bike_num_quartic_t q;
    bike_num_hurwitz_t h;
    int t, i, k, top;

    (void)state;
    for (i = 0; i < 5; i++) {
        assert_int_equal(BIKE_CHARPOLY_DEG_U(i), DEGS[0][i]);
        assert_int_equal(BIKE_CHARPOLY_DEG_V(i), DEGS[1][i]);
    }
    for (t = 0; t < 5; t++) {
        const int *d = DEGS[t];
        assert_int_equal(BIKE_NUM_HW_D3_DEG(d[0], d[1], d[2], d[3], d[4]),
                         WANT_D3[t]);
        assert_int_equal(BIKE_NUM_HW_ROOTS(d[0], d[1], d[2], d[3], d[4]),
                         WANT_ROOTS[t]);
        memset(&q, 0, sizeof(q));
        for (i = 0; i < 5; i++) {
            q.deg = (q.deg > (size_t)d[i]) ? q.deg : (size_t)d[i];
        }
        for (i = 0; i < 5; i++) {
            for (k = 0; k <= d[i]; k++) {
                q.a[i][k] = 0.37 * (double)(i + 1) + 0.91 * (double)k +
                            0.113 * (double)(i * k) + 0.05;
            }
        }
        bike_num_hurwitz4_poly(&q, &h);
        for (top = (int)h.deg; (top > 0) && (h.c[BIKE_NUM_HW_D3][top] == 0.0);
             top--) {
        }
        assert_int_equal(top, WANT_D3[t]);
    }
}

/* The benchmark's conditions in u = v^2 (the structure eig.c expands by
 * hand): the generic polynomial conditions of the quartic with a3 / v and
 * a1 / v give D3 / v^2 at every speed. */
static void test_hurwitz_benchmark_structure(void **state)
{
    bike_params p;
    bike_model m;
    bike_err err;
    double P[BIKE_CHARPOLY_NCOEF];
    bike_num_quartic_t q;
    bike_num_hurwitz_t h;
    int k;

    (void)state;
    bike_params_benchmark(&p);
    assert_int_equal(bike_model_from_params(&p, &m, &err), BIKE_OK);
    bike_model_charpoly_v(&m, P);
    memset(&q, 0, sizeof(q));
    q.deg = 2;
    q.a[4][0] = P[0];
    q.a[3][0] = P[1];
    q.a[2][0] = P[2];
    q.a[2][1] = P[3];
    q.a[1][0] = P[4];
    q.a[1][1] = P[5];
    q.a[0][0] = P[6];
    q.a[0][1] = P[7];
    q.a[0][2] = P[8];
    bike_num_hurwitz4_poly(&q, &h);
    for (k = 1; k <= 10; k++) {
        double v = 0.913 * (double)k, a[5], c[BIKE_NUM_HW_N];
        bike_model_charpoly(&m, v, a);
        bike_num_hurwitz4(a, c);
        assert_close(v * v * bike_num_poly_eval(h.c[BIKE_NUM_HW_D3], h.deg,
                                                v * v),
                     c[BIKE_NUM_HW_D3], 1e-10,
                     1e-12 * fabs(a[1] * a[2] * a[3]));
    }
}


/* The Taylor shift: the quartic with roots 1, 2.385, -3 and -0.5 (product
 * form, leading coefficient 1.7) moved by t = -0.37 has its roots at
 * r + 0.37, and its value at z is p(z - 0.37); the polynomial version
 * shifts each power of the parameter alike, and with the coefficients in
 * t = v it gives the conditions of p(s - sigma) at each v. */
static void test_shift(void **state)
{
    static const double R[4] = {1.0, 2.385, -3.0, -0.5};
    double a[5] = {1.7, 0.0, 0.0, 0.0, 0.0}, b[5]; /* ascending */
    bike_num_quartic_t q;
    int i, j, k;

    (void)state;
    /* a(s) = 1.7 prod (s - r_i), multiplied out factor by factor. */
    for (i = 0; i < 4; i++) {
        for (j = i + 1; j > 0; j--) {
            a[j] = a[j - 1] - R[i] * a[j];
        }
        a[0] = -R[i] * a[0];
    }
    assert_close(a[4], 1.7, 0.0, 0.0);
    memcpy(b, a, sizeof(b));
    bike_num_shift4(b, -0.37);
    for (i = 0; i < 4; i++) {
        assert_close(bike_num_poly_eval(b, 4, R[i] + 0.37), 0.0, 0.0, 1e-12);
    }
    for (k = 0; k < 7; k++) {
        double z = -2.1 + 0.73 * (double)k;
        assert_close(bike_num_poly_eval(b, 4, z),
                     bike_num_poly_eval(a, 4, z - 0.37), 1e-13, 1e-12);
    }
    memset(&q, 0, sizeof(q));
    q.deg = 3;
    for (i = 0; i < 5; i++) {
        for (j = 0; j <= 3; j++) {
            q.a[i][j] = 0.31 * (double)(i + 1) - 0.57 * (double)j +
                        0.093 * (double)(i * j);
        }
    }
    {
        bike_num_quartic_t s2 = q;
        bike_num_quartic_shift(&s2, 0.61);
        for (k = 0; k < 5; k++) {
            double v = -1.3 + 0.9 * (double)k, c[5], d[5];
            for (i = 0; i < 5; i++) {
                c[i] = bike_num_poly_eval(q.a[i], 3, v);
                d[i] = bike_num_poly_eval(s2.a[i], 3, v);
            }
            bike_num_shift4(c, 0.61);
            for (i = 0; i < 5; i++) {
                assert_close(d[i], c[i], 1e-12, 1e-12);
            }
        }
    }
}

/* Real roots on an interval: (x - 0.3)(x - 1.1)(x - 2.385)(x + 1.7)(x -
 * 4)(x - 5) * 0.77 has 0.3, 1.1, 2.385 and 4 in [0, 4.5], every root on
 * (-inf, inf), each to a few ulps; an exact zero at an end is reported; a
 * double root counts only as an exact zero at a critical point; a
 * root-free interval gives none;
 * degree 1 and the leading exact zeros; a polynomial of degree 12 (the
 * largest, BIKE_NUM_POLY_MAXDEG) with its 12 roots. */
static void poly_from_roots(const double *r, size_t n, double lead,
                            double *c)
{
    size_t i, j;

    c[0] = lead;
    for (i = 1; i <= n; i++) {
        c[i] = 0.0;
    }
    for (i = 0; i < n; i++) {
        for (j = i + 1; j > 0; j--) {
            c[j] = c[j - 1] - r[i] * c[j];
        }
        c[0] = -r[i] * c[0];
    }
}

static void test_poly_roots(void **state)
{
    static const double R6[6] = {0.3, 1.1, 2.385, -1.7, 4.0, 5.0};
    static const double IN[4] = {0.3, 1.1, 2.385, 4.0};
    static const double ALL[6] = {-1.7, 0.3, 1.1, 2.385, 4.0, 5.0};
    double c[BIKE_NUM_POLY_MAXDEG + 1], r[BIKE_NUM_POLY_MAXDEG];
    double r12[12];
    size_t n, i;

    (void)state;
    poly_from_roots(R6, 6, 0.77, c);
    assert_close(c[6], 0.77, 0.0, 0.0);
    n = bike_num_poly_roots(c, 6, 0.0, 4.5, r);
    assert_int_equal(n, 4);
    for (i = 0; i < 4; i++) {
        assert_close(r[i], IN[i], 1e-14, 0.0);
    }
    n = bike_num_poly_roots(c, 6, -HUGE_VAL, HUGE_VAL, r);
    assert_int_equal(n, 6);
    for (i = 0; i < 6; i++) {
        assert_close(r[i], ALL[i], 1e-14, 1e-15);
    }
    /* exact zero at an end: x (x - 2) on [0, 1] */
    {
        const double z[3] = {0.0, -2.0, 1.0};
        n = bike_num_poly_roots(z, 2, 0.0, 1.0, r);
        assert_int_equal(n, 1);
        assert_close(r[0], 0.0, 0.0, 0.0);
    }
    /* (x - 1.5)^2 (x + 4), all exact in binary: the double root is an
     * exact zero at a critical point, reported once; lifted by 0.01 (x +
     * 4) it touches nothing and only -4 is left */
    {
        const double dr[3] = {1.5, 1.5, -4.0};
        poly_from_roots(dr, 3, 1.0, c);
        n = bike_num_poly_roots(c, 3, -10.0, 10.0, r);
        assert_int_equal(n, 2);
        assert_close(r[0], -4.0, 1e-14, 0.0);
        assert_close(r[1], 1.5, 0.0, 0.0);
        c[0] += 0.04;
        c[1] += 0.01;
        n = bike_num_poly_roots(c, 3, -10.0, 10.0, r);
        assert_int_equal(n, 1);
        assert_close(r[0], -4.0, 1e-14, 0.0);
    }
    poly_from_roots(R6, 6, 0.77, c);
    assert_int_equal(bike_num_poly_roots(c, 6, 5.5, 9.0, r), 0);
    assert_int_equal(bike_num_poly_roots(c, 6, 1.2, 2.3, r), 0);
    assert_int_equal(bike_num_poly_roots(c, 6, 2.0, 1.0, r), 0);
    /* degree 1 written with two leading exact zeros */
    {
        const double l[4] = {-2.385, 1.0, 0.0, 0.0};
        n = bike_num_poly_roots(l, 3, -HUGE_VAL, HUGE_VAL, r);
        assert_int_equal(n, 1);
        assert_close(r[0], 2.385, 0.0, 0.0);
        assert_int_equal(bike_num_poly_roots(l, 3, 3.0, HUGE_VAL, r), 0);
    }
    for (i = 0; i < 12; i++) {
        r12[i] = -2.5 + 0.4375 * (double)i + 0.01 * (double)(i * i);
    }
    poly_from_roots(r12, 12, 1.3, c);
    n = bike_num_poly_roots(c, 12, -HUGE_VAL, HUGE_VAL, r);
    assert_int_equal(n, 12);
    for (i = 0; i < 12; i++) {
        assert_close(r[i], r12[i], 1e-9, 1e-9);
    }
}

/* Descartes' rule in the Bernstein basis (bike_num_poly_sign_changes):
 * known cases (the sextic above: four roots in (0, 4.5), one in (2.2,
 * 2.6), none in (5.5, 9); a root at an end gives no certain count, a
 * double root counts twice); then random polynomials of degrees 1 to 12
 * on random intervals against bike_num_poly_roots: the count is never below the
 * number of roots and has its parity, and with one sign change
 * bike_num_poly_root_between gives a root where p changes sign between
 * adjacent doubles, bike_num_poly_roots' root to rounding. */
static void test_poly_sign_changes(void **state)
{
    static const double R6[6] = {0.3, 1.1, 2.385, -1.7, 4.0, 5.0};
    double c[BIKE_NUM_POLY_MAXDEG + 1], r[BIKE_NUM_POLY_MAXDEG];
    uint64_t seed = 1939u; /* fixed */
    size_t k, none = 0, one = 0, more = 0, unsure = 0, same = 0;

    (void)state;
    poly_from_roots(R6, 6, 0.77, c);
    assert_true(bike_num_poly_sign_changes(c, 6, 0.0, 4.5) >= 4);
    assert_int_equal(bike_num_poly_sign_changes(c, 6, 0.0, 4.5) % 2, 0);
    assert_int_equal(bike_num_poly_sign_changes(c, 6, 2.2, 2.6), 1);
    /* the evaluated sextic changes sign 4 to 7 ulps above 2.385 (its
     * rounded coefficients and the rounding of the sums): one of them */
    assert_close(bike_num_poly_root_between(c, 6, 2.2, 2.6), 2.385, 2e-15,
                 0.0);
    assert_int_equal(bike_num_poly_sign_changes(c, 6, 5.5, 9.0), 0);
    assert_int_equal(bike_num_poly_sign_changes(c, 6, 4.0, 4.5), -1);
    assert_int_equal(bike_num_poly_sign_changes(c, 6, 2.0, 1.0), -1);
    assert_int_equal(bike_num_poly_sign_changes(c, 6, 0.0, HUGE_VAL), -1);
    {
        const double dr[3] = {1.5, 1.5, -4.0};
        poly_from_roots(dr, 3, 1.0, c);
        assert_int_equal(bike_num_poly_sign_changes(c, 3, 1.0, 2.0), 2);
        assert_int_equal(bike_num_poly_sign_changes(c, 3, -5.0, -3.0), 1);
    }
    for (k = 0; k < 20000; k++) {
        double rt[BIKE_NUM_POLY_MAXDEG], a, b;
        size_t deg = 1 + (size_t)(rng_next(&seed) % 12), i, n;
        int v;
        for (i = 0; i < deg; i++) {
            rt[i] = -5.0 + 10.0 * rng_unif(&seed, 0.0, 1.0);
        }
        poly_from_roots(rt, deg, 0.1 + 10.0 * rng_unif(&seed, 0.0, 1.0), c);
        a = -6.0 + 12.0 * rng_unif(&seed, 0.0, 1.0);
        b = a + 0.01 + 6.0 * rng_unif(&seed, 0.0, 1.0);
        v = bike_num_poly_sign_changes(c, deg, a, b);
        n = bike_num_poly_roots(c, deg, a, b, r);
        if (v < 0) {
            unsure++;
            continue;
        }
        assert_true((size_t)v >= n);
        assert_int_equal(((size_t)v - n) % 2, 0);
        if (v == 0) {
            none++;
        } else if (v == 1) {
            double x = bike_num_poly_root_between(c, deg, a, b);
            double fx = bike_num_poly_eval(c, deg, x);
            double fl = bike_num_poly_eval(c, deg, nextafter(x, -HUGE_VAL));
            double fh = bike_num_poly_eval(c, deg, nextafter(x, HUGE_VAL));
            /* p changes sign next to x (or is 0 there), x the end of
             * smaller |p| of the two adjacent doubles (the lower on a
             * tie), near the root bike_num_poly_roots finds; where
             * evaluation noise leaves several sign changes they may pick
             * different ones */
            assert_int_equal(n, 1);
            assert_true((x > a) && (x < b));
            assert_true((fx == 0.0) ||
                        (((fx < 0.0) != (fh < 0.0)) &&
                         (fabs(fx) <= fabs(fh))) ||
                        (((fx < 0.0) != (fl < 0.0)) &&
                         (fabs(fx) < fabs(fl))));
            assert_close(x, r[0], 1e-9, 1e-9);
            same += (memcmp(&x, &r[0], sizeof(x)) == 0);
            one++;
        } else {
            more++;
        }
    }
    /* A root 8 eps from an end: p there is within the rounding allowance
     * (|p(a)| <= n 8 eps sum |c_i| |a|^i plus the rounding of its sum, and
     * the allowance is 32 (n + 1) eps of that sum), so never a count. */
    for (k = 0; k < 240; k++) {
        double rt[BIKE_NUM_POLY_MAXDEG], a, b;
        size_t deg = 1 + k % 12, i;
        for (i = 1; i < deg; i++) {
            rt[i] = -3.0 + 6.0 * rng_unif(&seed, 0.0, 1.0);
        }
        a = 0.5 + 2.0 * rng_unif(&seed, 0.0, 1.0);
        b = a + 0.1 + rng_unif(&seed, 0.0, 1.0);
        rt[0] = (k % 2 == 0) ? a * (1.0 + 8.0 * DBL_EPSILON)
                             : b * (1.0 - 8.0 * DBL_EPSILON);
        poly_from_roots(rt, deg, 0.5 + rng_unif(&seed, 0.0, 1.0), c);
        if (bike_num_poly_eval(c, deg, (k % 2 == 0) ? a : b) != 0.0) {
            assert_int_equal(bike_num_poly_sign_changes(c, deg, a, b), -1);
        }
    }
    print_message("Bernstein sign changes: %zu none, %zu one (%zu of their "
                  "roots the same bits as bike_num_poly_roots'), %zu more, "
                  "%zu not certain\n", none, one, same, more, unsure);
    assert_true((none > 1000) && (one > 1000) && (more > 1000));
    assert_true(unsure < 1000);
}

/* ---- quadratics and splitmix64 ------------------------------------------- */

/* Known roots; a small root next to a large one to full precision (the
 * textbook formula (-b - sqrt(b^2 - 4 a c)) / 2a would keep about 8 of
 * its 16 digits here); a complex pair with the + part first, also for a
 * < 0; the linear and the empty cases. */
static void test_quad_roots(void **state)
{
    double re[2], im[2];

    (void)state;
    assert_int_equal(bike_num_quad_roots(1.0, -3.0, 2.0, re, im), 2);
    assert_close(re[0], 2.0, 0.0, 0.0);
    assert_close(re[1], 1.0, 0.0, 0.0);
    assert_close(im[0], 0.0, 0.0, 0.0);
    assert_close(im[1], 0.0, 0.0, 0.0);
    /* (x - 1e8)(x - 1e-8) = x^2 - (1e8 + 1e-8) x + 1 */
    assert_int_equal(bike_num_quad_roots(1.0, -(1e8 + 1e-8), 1.0, re, im),
                     2);
    assert_close(re[0], 1e8, 1e-15, 0.0);
    assert_close(re[1], 1e-8, 1e-15, 0.0);
    /* 2 (x - 0.5)(x + 3) with the larger modulus first */
    assert_int_equal(bike_num_quad_roots(2.0, 5.0, -3.0, re, im), 2);
    assert_close(re[0], -3.0, 1e-15, 0.0);
    assert_close(re[1], 0.5, 1e-15, 0.0);
    /* x^2 + 2 x + 5 = (x + 1)^2 + 4; and times -3 */
    assert_int_equal(bike_num_quad_roots(1.0, 2.0, 5.0, re, im), 2);
    assert_close(re[0], -1.0, 0.0, 0.0);
    assert_close(re[1], -1.0, 0.0, 0.0);
    assert_close(im[0], 2.0, 1e-15, 0.0);
    assert_close(im[1], -2.0, 1e-15, 0.0);
    assert_int_equal(bike_num_quad_roots(-3.0, -6.0, -15.0, re, im), 2);
    assert_close(re[0], -1.0, 0.0, 0.0);
    assert_close(im[0], 2.0, 1e-15, 0.0);
    assert_close(im[1], -2.0, 1e-15, 0.0);
    /* a double root, and x^2 itself */
    assert_int_equal(bike_num_quad_roots(1.0, -4.0, 4.0, re, im), 2);
    assert_close(re[0], 2.0, 0.0, 0.0);
    assert_close(re[1], 2.0, 0.0, 0.0);
    assert_int_equal(bike_num_quad_roots(1.0, 0.0, 0.0, re, im), 2);
    assert_close(re[0], 0.0, 0.0, 0.0);
    assert_close(re[1], 0.0, 0.0, 0.0);
    /* linear, constant */
    assert_int_equal(bike_num_quad_roots(0.0, 4.0, -2.385, re, im), 1);
    assert_close(re[0], 2.385 / 4.0, 0.0, 0.0);
    assert_close(im[0], 0.0, 0.0, 0.0);
    assert_int_equal(bike_num_quad_roots(0.0, 0.0, 1.0, re, im), 0);
}

/* The first outputs of splitmix64 from state 0, as Vigna's reference
 * splitmix64.c (Steele, Lea & Flood 2014) gives them; the state advances
 * by the golden gamma; the mix alone is a bijection's output. */
/* The Halton sequence (Halton 1960): the van der Corput values of bases 2
 * and 3 by hand (1/2, 1/4, 3/4, 1/8; 1/3, 2/3, 1/9, 4/9, 7/9), the
 * stratification that defines it (the first b^k points of a base-b
 * coordinate are j / b^k, each j once; the first 2^3 3^2 = 72 points of
 * the bases 2 and 3 fall one in each box of 1/8 by 1/9), a large index
 * against the digit-by-digit sum (to 1e-15), and NAN past the table. */
static void test_halton(void **state)
{
    static const double B2[4] = {0.5, 0.25, 0.75, 0.125};
    static const double B3[5] = {1.0 / 3.0, 2.0 / 3.0, 1.0 / 9.0, 4.0 / 9.0,
                                 7.0 / 9.0};
    int seen[125], box[72];
    double u[BIKE_NUM_HALTON_MAX_DIM], f, r;
    uint64_t i, j;
    size_t k;

    (void)state;
    assert_true(bike_num_halton(0, 5) == 0.0);
    for (k = 0; k < 4; k++) {
        assert_true(bike_num_halton(k + 1, 0) == B2[k]);
    }
    for (k = 0; k < 5; k++) {
        assert_true(bike_num_halton(k + 1, 1) == B3[k]);
    }
    memset(seen, 0, sizeof(seen));
    for (i = 0; i < 125; i++) {
        double v = bike_num_halton(i, 2) * 125.0; /* base 5 */
        j = (uint64_t)v;
        assert_true((double)j == v);
        seen[j]++;
    }
    for (k = 0; k < 125; k++) {
        assert_int_equal(seen[k], 1);
    }
    memset(box, 0, sizeof(box));
    for (i = 0; i < 72; i++) {
        bike_num_halton_point(i, 2, u);
        box[(int)(u[0] * 8.0) * 9 + (int)(u[1] * 9.0)]++;
    }
    for (k = 0; k < 72; k++) {
        assert_int_equal(box[k], 1);
    }
    /* 10^12 in base 131 (the last prime), digit by digit. */
    i = UINT64_C(1000000000000);
    for (f = 1.0, r = 0.0, j = i; j > 0; j /= 131) {
        f /= 131.0;
        r += f * (double)(j % 131);
    }
    assert_close(bike_num_halton(i, BIKE_NUM_HALTON_MAX_DIM - 1), r, 1e-15,
                 0.0);
    bike_num_halton_point(i, BIKE_NUM_HALTON_MAX_DIM, u);
    assert_true(u[BIKE_NUM_HALTON_MAX_DIM - 1] ==
                bike_num_halton(i, BIKE_NUM_HALTON_MAX_DIM - 1));
    assert_true(isnan(bike_num_halton(1, BIKE_NUM_HALTON_MAX_DIM)));
}

static void test_splitmix64(void **state)
{
    static const uint64_t WANT[3] = {UINT64_C(0xe220a8397b1dcdaf),
                                     UINT64_C(0x6e789e6aa1b965f4),
                                     UINT64_C(0x06c45d188009454f)};
    uint64_t s = 0;
    size_t i;

    (void)state;
    for (i = 0; i < 3; i++) {
        assert_true(bike_num_splitmix64(&s) == WANT[i]);
        assert_true(s == (uint64_t)(i + 1) * BIKE_NUM_GOLDEN_GAMMA);
    }
    assert_true(bike_num_mix64(BIKE_NUM_GOLDEN_GAMMA) == WANT[0]);
    assert_true(bike_num_mix64(0) == 0);
}

/* ---- rate measurement ------------------------------------------------------- */

enum { NS = 501 }; /* the seed lab's grid: 0 to 5 s every 0.01 s */

static void sample(double (*f)(double, const double *), const double *c,
                   double *t, double *y)
{
    size_t i;

    for (i = 0; i < NS; i++) {
        t[i] = 0.01 * (double)i;
        y[i] = f(t[i], c);
    }
}

static double damped(double t, const double *c)
{
    return c[0] * exp(c[1] * t) * cos(c[2] * t + c[3]);
}

static double expo(double t, const double *c)
{
    return c[0] * exp(c[1] * t);
}

/* e^(s t) (1 + b e^(d t) cos(w t)): a real mode with a ripple. */
static double ripple(double t, const double *c)
{
    return exp(c[0] * t) * (1.0 + c[1] * exp(c[2] * t) * cos(c[3] * t + 0.3));
}

static double two_real(double t, const double *c)
{
    return exp(c[0] * t) - exp(c[1]) * exp(c[2] * t);
}

static double line(double t, const double *c)
{
    return t - c[0];
}

/* Oscillations, decaying and growing: rate and frequency to 1e-5 (the
 * peaks, refined by the vertex of a parabola through log |y|, lie on the
 * envelope; the samples alone would be off by ~1e-3). */
static void test_rate_oscillating(void **state)
{
    static double t[NS], y[NS];
    const double dec[4] = {0.087, -0.37, 2.0 * BIKE_PI * 0.83, 0.4};
    const double gro[4] = {-0.05, 0.6474, 2.7779, -1.1};
    bike_num_rate r;

    (void)state;
    sample(damped, dec, t, y);
    bike_num_rate_measure(t, y, 1, NS, &r);
    assert_int_equal(r.kind, BIKE_NUM_RATE_OSCILLATES);
    assert_close(r.rate, -0.37, 1e-5, 0.0);
    assert_close(r.freq, 0.83, 1e-5, 0.0);
    assert_true(r.npeaks >= 6);
    sample(damped, gro, t, y);
    bike_num_rate_measure(t, y, 1, NS, &r);
    assert_int_equal(r.kind, BIKE_NUM_RATE_OSCILLATES);
    assert_close(r.rate, 0.6474, 1e-5, 0.0);
    assert_close(r.freq, 2.7779 / (2.0 * BIKE_PI), 1e-5, 0.0);
    print_message("oscillating: rate %.6f (want 0.6474), freq %.6f "
                  "(want %.6f)\n",
                  r.rate, r.freq, 2.7779 / (2.0 * BIKE_PI));
}

/* Real responses: a decaying and a growing exponential to rounding, with
 * frequency 0; real modes of both signs crossing zero at t = 2 s: the
 * last quarter's slope, within 20% of the dominant 1.5 1/s (the slower
 * mode still adds e^(2 - t) / (1 - e^(2 - t)) there); a sign change late
 * without peaks, or fewer than 3 samples: not measurable. */
static void test_rate_real(void **state)
{
    static double t[NS], y[NS];
    const double dec[2] = {-2.0, -0.45}, gro[2] = {3.0, 0.1436};
    const double both[3] = {1.5, 2.0, 0.5}, late[1] = {4.4};
    bike_num_rate r;

    (void)state;
    sample(expo, dec, t, y);
    bike_num_rate_measure(t, y, 1, NS, &r);
    assert_int_equal(r.kind, BIKE_NUM_RATE_REAL);
    assert_close(r.rate, -0.45, 1e-12, 0.0);
    assert_close(r.freq, 0.0, 0.0, 0.0);
    sample(expo, gro, t, y);
    bike_num_rate_measure(t, y, 1, NS, &r);
    assert_close(r.rate, 0.1436, 1e-12, 0.0);
    sample(two_real, both, t, y);
    bike_num_rate_measure(t, y, 1, NS, &r);
    assert_int_equal(r.kind, BIKE_NUM_RATE_REAL);
    assert_close(r.rate, 1.5, 0.2, 0.0);
    assert_true(r.rate > 1.5); /* the bias has its sign */
    sample(line, late, t, y);
    bike_num_rate_measure(t, y, 1, NS, &r);
    assert_int_equal(r.kind, BIKE_NUM_RATE_NONE);
    assert_true(isnan(r.rate) && isnan(r.freq));
    bike_num_rate_measure(t, y, 1, 2, &r);
    assert_int_equal(r.kind, BIKE_NUM_RATE_NONE);
}

/* A real mode with a ripple that does not cross zero: frequency 0, and
 * the rate from one slope through the maxima and the minima of |y|.  When
 * the ripple decays as fast as the real mode (what a chosen gain gives: a
 * real root and a pair with the same real part, -0.8947 1/s and 6.5714
 * rad/s for the benchmark's roll-rate loop at 2 m/s) the rate is exact to
 * 1e-5; when it decays 0.2 1/s faster, within 2% (peaks alone would be
 * 5.6% off, samples over an incomplete number of ripple periods 6% for
 * the first signal). */
static void test_rate_ripple(void **state)
{
    static double t[NS], y[NS];
    const double same[4] = {-0.8947, 0.4, 0.0, 6.5714};
    const double faster[4] = {-0.3, 0.15, -0.2, 9.0};
    bike_num_rate r;

    (void)state;
    sample(ripple, same, t, y);
    bike_num_rate_measure(t, y, 1, NS, &r);
    assert_int_equal(r.kind, BIKE_NUM_RATE_REAL);
    assert_close(r.freq, 0.0, 0.0, 0.0);
    assert_close(r.rate, -0.8947, 1e-5, 0.0);
    sample(ripple, faster, t, y);
    bike_num_rate_measure(t, y, 1, NS, &r);
    assert_int_equal(r.kind, BIKE_NUM_RATE_REAL);
    assert_close(r.rate, -0.3, 2e-2, 0.0);
}

/* Samples below BIKE_NUM_RATE_FLOOR max |y| do not count: e^(-10 t) falls
 * below 1e-9 at 2.07 s and to 2e-22 at 5 s, and its rate is still -10;
 * exact zeros at the end change nothing.  A strided array reads as the
 * plain one. */
static void test_rate_floor_and_stride(void **state)
{
    static double t[NS], y[NS], y4[4 * NS];
    const double fast[2] = {0.087, -10.0};
    const double dec[4] = {0.087, -0.9115, 4.6963, 0.3};
    bike_num_rate r, r4;
    size_t i;

    (void)state;
    sample(expo, fast, t, y);
    for (i = 450; i < NS; i++) {
        y[i] = 0.0;
    }
    bike_num_rate_measure(t, y, 1, NS, &r);
    assert_int_equal(r.kind, BIKE_NUM_RATE_REAL);
    assert_close(r.rate, -10.0, 1e-9, 0.0);
    sample(damped, dec, t, y);
    for (i = 0; i < NS; i++) {
        y4[4 * i] = y[i];
        y4[4 * i + 1] = -7.0;
        y4[4 * i + 2] = 1e300;
        y4[4 * i + 3] = 0.0;
    }
    bike_num_rate_measure(t, y, 1, NS, &r);
    bike_num_rate_measure(t, y4, 4, NS, &r4);
    assert_memory_equal(&r, &r4, sizeof(r));
    assert_close(r.rate, -0.9115, 1e-5, 0.0);
    assert_close(r.freq, 4.6963 / (2.0 * BIKE_PI), 1e-5, 0.0);
}

/* The benchmark at 3 m/s from x0 = [5 deg, -2 deg, 0, 0]: the roll angle
 * grows with the weave, 1.706756 1/s at 2.315824 rad/s (Meijaard et al.
 * 2007, Table 2); the measurement agrees with bike_eig's eigenvalue of
 * the same model to 1e-4 in rate and frequency.  Inside the
 * stable range, at 5.6 m/s, the slowest mode is the real capsize root:
 * a real reading within 5% of it (what is left of the other modes is the
 * weave's ripple, which decays 14 times faster). */
static void test_rate_benchmark(void **state)
{
    bike_params p;
    bike_model m;
    bike_sim_opts o;
    bike_sim_result res;
    bike_err err;
    bike_eig_ws *ws = bike_eig_ws_alloc();
    double A[16], re[4], im[4];
    bike_num_rate r;

    (void)state;
    assert_non_null(ws);
    bike_params_benchmark(&p);
    assert_int_equal(bike_model_from_params(&p, &m, &err), BIKE_OK);
    bike_model_A(&m, 3.0, A);
    assert_int_equal(bike_eig_values(ws, A, re, im), BIKE_OK);
    assert_close(re[0], 1.706756, 0.0, 1e-6); /* weave, Table 2 */
    assert_close(fabs(im[0]), 2.315824, 0.0, 1e-6);
    bike_sim_defaults(&o);
    o.speed = 3.0;
    assert_int_equal(bike_sim_run(&m, &o, &res, &err), BIKE_OK);
    bike_num_rate_measure(res.t, res.x, 4, res.n, &r);
    assert_int_equal(r.kind, BIKE_NUM_RATE_OSCILLATES);
    assert_close(r.rate, re[0], 1e-4, 0.0);
    assert_close(r.freq, fabs(im[0]) / (2.0 * BIKE_PI), 1e-4, 0.0);
    print_message("benchmark 3 m/s: measured %.5f 1/s, %.5f Hz; eigenvalue "
                  "%.5f 1/s, %.5f Hz\n",
                  r.rate, r.freq, re[0], fabs(im[0]) / (2.0 * BIKE_PI));
    bike_sim_result_free(&res);

    bike_model_A(&m, 5.6, A);
    assert_int_equal(bike_eig_values(ws, A, re, im), BIKE_OK);
    assert_close(im[2], 0.0, 0.0, 0.0);
    assert_true(re[2] > re[0]); /* capsize is the slowest */
    o.speed = 5.6;
    assert_int_equal(bike_sim_run(&m, &o, &res, &err), BIKE_OK);
    bike_num_rate_measure(res.t, res.x, 4, res.n, &r);
    assert_int_equal(r.kind, BIKE_NUM_RATE_REAL);
    assert_close(r.rate, re[2], 5e-2, 0.0);
    print_message("benchmark 5.6 m/s: measured %.5f 1/s; capsize %.5f 1/s\n",
                  r.rate, re[2]);
    bike_sim_result_free(&res);
    bike_eig_ws_free(ws);
}

/* ---- assignment --------------------------------------------------------- */

/* The least total cost over all n! permutations, by Heap's algorithm. */
static double brute_assign(const double *cost, size_t n)
{
    size_t a[8], cnt[8], i = 1, k;
    double best = 0.0;

    for (k = 0; k < n; k++) {
        a[k] = k;
        cnt[k] = 0;
        best += cost[k * n + k];
    }
    while (i < n) {
        if (cnt[i] < i) {
            size_t j = (i % 2 == 0) ? 0 : cnt[i], t = a[j];
            double s = 0.0;
            a[j] = a[i];
            a[i] = t;
            for (k = 0; k < n; k++) {
                s += cost[k * n + a[k]];
            }
            best = fmin(best, s);
            cnt[i]++;
            i = 1;
        } else {
            cnt[i] = 0;
            i++;
        }
    }
    return best;
}

/* bike_num_assign gives a permutation of least total cost: against every
 * permutation for n <= 7 on random costs (some with ties), a 3 x 3 case
 * worked by hand (its diagonal is not the answer), and bad input. */
static void test_assign(void **state)
{
    static const double C3[9] = {4.0, 1.0, 3.0, 2.0, 0.0, 5.0,
                                 3.0, 2.0, 2.0};
    uint64_t s = 99;
    size_t p[8], n, trial, i;
    double cost[64];

    (void)state;
    assert_close(bike_num_assign(C3, 3, p), 5.0, 0.0, 0.0);
    assert_int_equal(p[0], 1);
    assert_int_equal(p[1], 0);
    assert_int_equal(p[2], 2);
    for (n = 1; n <= 7; n++) {
        for (trial = 0; trial < 40; trial++) {
            int used[8] = {0};
            double got;
            for (i = 0; i < n * n; i++) {
                uint64_t z = (s += 0x9e3779b97f4a7c15ULL);
                z = (z ^ (z >> 30)) * 0xbf58476d1ce4e5b9ULL;
                z = (z ^ (z >> 27)) * 0x94d049bb133111ebULL;
                z ^= z >> 31;
                /* every fourth trial on a coarse grid: ties */
                cost[i] = (trial % 4 == 0) ? (double)(z % 4)
                                           : (double)(z >> 11) * 0x1p-53;
            }
            got = bike_num_assign(cost, n, p);
            for (i = 0; i < n; i++) {
                assert_true(p[i] < n);
                assert_false(used[p[i]]);
                used[p[i]] = 1;
            }
            assert_close(got, brute_assign(cost, n), 1e-14, 1e-15);
        }
    }
    cost[0] = nan("");
    assert_true(isnan(bike_num_assign(cost, 2, p)));
    assert_int_equal(p[0], 0);
    assert_int_equal(p[1], 1);
    {
        size_t big[BIKE_NUM_ASSIGN_MAX + 1];
        assert_true(isnan(bike_num_assign(cost, BIKE_NUM_ASSIGN_MAX + 1,
                                          big)));
        assert_int_equal(big[BIKE_NUM_ASSIGN_MAX], BIKE_NUM_ASSIGN_MAX);
    }
}

int main(void)
{
    const struct CMUnitTest tests[] = {
        cmocka_unit_test(test_grid),
        cmocka_unit_test(test_bisect_tolerances),
        cmocka_unit_test(test_bisect_stops),
        cmocka_unit_test(test_golden_minimum),
        cmocka_unit_test(test_golden_stops),
        cmocka_unit_test(test_hurwitz_known),
        cmocka_unit_test(test_hurwitz_random),
        cmocka_unit_test(test_hurwitz_poly),
        cmocka_unit_test(test_hurwitz_degrees),
        cmocka_unit_test(test_hurwitz_benchmark_structure),
        cmocka_unit_test(test_shift),
        cmocka_unit_test(test_poly_roots),
        cmocka_unit_test(test_poly_sign_changes),
        cmocka_unit_test(test_quad_roots),
        cmocka_unit_test(test_splitmix64),
        cmocka_unit_test(test_halton),
        cmocka_unit_test(test_rate_oscillating),
        cmocka_unit_test(test_rate_real),
        cmocka_unit_test(test_rate_ripple),
        cmocka_unit_test(test_rate_floor_and_stride),
        cmocka_unit_test(test_rate_benchmark),
        cmocka_unit_test(test_assign),
    };
    return cmocka_run_group_tests(tests, NULL, NULL);
}
