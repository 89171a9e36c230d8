/* test_robust.c: numerical robustness of model and eig at the edges of
 * the valid parameter space.  Property checked throughout: a design that
 * passes bike_params_check either gives finite matrices, eigenvalues and
 * stable-speed ends (an interval's upper end may be +inf, meaning
 * "unbounded"), or bike_model_from_params / bike_eig_* return an error
 * with a message; never NaN; and the sweep never reports a stable speed
 * that the exact method does not.  Each test also states which designs
 * must be built and computed to the end (not merely refused), and asserts
 * it.  Speeds go from 0 to 100 m/s. */
#include "bike_test.h"

#include "bike_eig.h"
#include "bike_model.h"
#include "bike_params.h"

#include <stdlib.h>
#include <string.h>

static const double SPEEDS[] = {0.0, 1e-9, 0.5, 1.0, 4.3, 6.0, 10.0,
                                25.0, 50.0, 75.0, 100.0};
#define NSPEEDS (sizeof(SPEEDS) / sizeof(SPEEDS[0]))

static int all_finite(const double *x, size_t n)
{
    size_t i;

    for (i = 0; i < n; i++) {
        if (!isfinite(x[i])) {
            return 0;
        }
    }
    return 1;
}

static void assert_set_sane(const bike_stable_set *s, double vmax)
{
    size_t i;

    for (i = 0; i < s->n; i++) {
        assert_true(isfinite(s->iv[i].lo));
        assert_false(isnan(s->iv[i].hi));
        assert_true(s->iv[i].lo >= 0.0);
        assert_true(s->iv[i].hi > s->iv[i].lo);
        assert_true(s->iv[i].hi <= vmax);
        if (i > 0) {
            assert_true(s->iv[i].lo >= s->iv[i - 1].hi);
        }
    }
}

/* Property: the sweep never calls a speed stable that the exact method
 * does not (it may miss an interval narrower than its grid, bike_eig.h):
 * each sweep interval lies inside one exact interval, up to 1e-9 relative
 * at its ends. */
static void assert_sweep_inside_exact(const bike_stable_set *sweep,
                                      const bike_stable_set *exact)
{
    size_t i, j;

    for (i = 0; i < sweep->n; i++) {
        double lo = sweep->iv[i].lo, hi = sweep->iv[i].hi;
        for (j = 0; j < exact->n; j++) {
            if ((lo >= exact->iv[j].lo - 1e-9 * (1.0 + exact->iv[j].lo)) &&
                (hi <= exact->iv[j].hi + 1e-9 * (1.0 + hi))) {
                break;
            }
        }
        if (j == exact->n) {
            print_error("sweep interval [%.17g, %.17g] is in no exact "
                        "interval (%zu of them)\n",
                        lo, hi, exact->n);
            fail();
        }
    }
}

/* What the numeric path did with one design. */
typedef struct outcome {
    int built;            /* bike_model_from_params accepted it */
    size_t eig_failed;    /* speeds where bike_eig_values failed */
    int exact_ok;         /* bike_eig_stable_exact succeeded */
    int sweep_ok;         /* bike_eig_stable_sweep succeeded */
    bike_stable_set exact; /* on [0, inf), when exact_ok */
} outcome;

/* Runs the whole numeric path on p and fills *o.  Fails the test on any
 * NaN, on an error without a message, and on a sweep interval that the
 * exact set (restricted to the sweep's 0..100 m/s) does not contain. */
static void run_path(const bike_params *p, bike_eig_ws *ws, outcome *o)
{
    bike_model m;
    bike_err err;
    bike_stable_set exact100, sweep;
    bike_sweep_opts so;
    double A[16], B[8], a[5], P[BIKE_CHARPOLY_NCOEF], re[4], im[4];
    size_t i;
    int st;

    memset(o, 0, sizeof(*o));
    err.msg[0] = '\0';
    st = bike_model_from_params(p, &m, &err);
    if (st != BIKE_OK) {
        assert_int_equal(st, BIKE_EINVAL);
        assert_true(strlen(err.msg) > 0);
        return;
    }
    o->built = 1;
    assert_true(all_finite(m.M, 4) && all_finite(m.C1, 4));
    assert_true(all_finite(m.K0, 4) && all_finite(m.K2, 4));
    assert_true(all_finite(m.Minv, 4));
    bike_model_B(&m, B);
    assert_true(all_finite(B, 8));
    bike_model_charpoly_v(&m, P);
    assert_true(all_finite(P, BIKE_CHARPOLY_NCOEF));
    for (i = 0; i < NSPEEDS; i++) {
        bike_model_A(&m, SPEEDS[i], A);
        assert_true(all_finite(A, 16));
        bike_model_charpoly(&m, SPEEDS[i], a);
        assert_true(all_finite(a, 5));
        err.msg[0] = '\0';
        st = bike_eig_values(ws, A, re, im);
        if (st == BIKE_OK) {
            assert_true(all_finite(re, 4) && all_finite(im, 4));
        } else {
            assert_int_equal(st, BIKE_EFAIL);
            o->eig_failed++;
        }
    }
    err.msg[0] = '\0';
    st = bike_eig_stable_exact(&m, 0.0, HUGE_VAL, &o->exact, &err);
    if (st == BIKE_OK) {
        o->exact_ok = 1;
        assert_set_sane(&o->exact, HUGE_VAL);
    } else {
        assert_true(strlen(err.msg) > 0);
    }
    bike_eig_sweep_defaults(&so);
    so.points = 201;
    err.msg[0] = '\0';
    st = bike_eig_stable_sweep(ws, &m, 0.0, 100.0, &so, &sweep, &err);
    if (st == BIKE_OK) {
        o->sweep_ok = 1;
        assert_set_sane(&sweep, 100.0);
        assert_int_equal(bike_eig_stable_exact(&m, 0.0, 100.0, &exact100,
                                               &err),
                         BIKE_OK);
        assert_sweep_inside_exact(&sweep, &exact100);
    } else {
        assert_true(strlen(err.msg) > 0);
    }
}

/* A design that must go through the whole path: built, every eigenvalue
 * computed, both stable sets found. */
static void expect_complete(const bike_params *p, bike_eig_ws *ws,
                            outcome *o)
{
    run_path(p, ws, o);
    assert_true(o->built);
    assert_int_equal(o->eig_failed, 0);
    assert_true(o->exact_ok);
    assert_true(o->sweep_ok);
}

static bike_eig_ws *WS;

static int setup(void **state)
{
    (void)state;
    WS = bike_eig_ws_alloc();
    return (WS == NULL) ? -1 : 0;
}

static int teardown(void **state)
{
    (void)state;
    bike_eig_ws_free(WS);
    return 0;
}

/* Meijaard et al. 2007, Table 2(b), v = 0: four real eigenvalues
 * +-5.5309437176539346 and +-3.1316432479065557 (17-digit values). */
static void test_zero_speed_benchmark(void **state)
{
    bike_params p;
    bike_model m;
    bike_err err;
    double A[16], re[4], im[4], s[4];
    size_t i;

    (void)state;
    bike_params_benchmark(&p);
    assert_int_equal(bike_model_from_params(&p, &m, &err), BIKE_OK);
    bike_model_A(&m, 0.0, A);
    assert_int_equal(bike_eig_values(WS, A, re, im), BIKE_OK);
    for (i = 0; i < 4; i++) {
        assert_close(im[i], 0.0, 0.0, 1e-9);
        s[i] = re[i];
    }
    /* Sort ascending (four values). */
    for (i = 1; i < 4; i++) {
        size_t j = i;
        while ((j > 0) && (s[j - 1] > s[j])) {
            double t = s[j];
            s[j] = s[j - 1];
            s[j - 1] = t;
            j--;
        }
    }
    assert_close(s[0], -5.5309437176539346, 1e-10, 0.0);
    assert_close(s[1], -3.1316432479065557, 1e-10, 0.0);
    assert_close(s[2], 3.1316432479065557, 1e-10, 0.0);
    assert_close(s[3], 5.5309437176539346, 1e-10, 0.0);
    {
        /* The whole path, with Table 2 (a)'s stable range. */
        outcome o;
        expect_complete(&p, WS, &o);
        assert_int_equal(o.exact.n, 1);
        assert_close(o.exact.iv[0].lo, 4.29238253634111, 0.0, 1e-12);
        assert_close(o.exact.iv[0].hi, 6.02426201538837, 0.0, 1e-12);
    }
}

/* Up to 100 m/s the benchmark stays finite, and its only stable interval
 * is Meijaard et al. 2007's [4.292382, 6.024262] m/s (Section 6): past the
 * capsize speed the capsize root stays positive. */
static void test_speed_100_benchmark(void **state)
{
    bike_params p;
    bike_model m;
    bike_err err;
    bike_stable_set s;
    double maxre;
    double v;

    (void)state;
    bike_params_benchmark(&p);
    assert_int_equal(bike_model_from_params(&p, &m, &err), BIKE_OK);
    assert_int_equal(bike_eig_stable_exact(&m, 0.0, 100.0, &s, &err),
                     BIKE_OK);
    assert_int_equal(s.n, 1);
    assert_close(s.iv[0].lo, 4.292382, 0.0, 1e-6);
    assert_close(s.iv[0].hi, 6.024262, 0.0, 1e-6);
    for (v = 10.0; v <= 100.0; v += 9.0) {
        assert_int_equal(bike_eig_max_real(WS, &m, v, &maxre), BIKE_OK);
        assert_true(isfinite(maxre));
        assert_true(maxre > 0.0);
    }
}

/* Near-singular M: the front assembly (fork, handlebar, front wheel) made
 * ever lighter (factors 1e-3 down to 1e-300), so the steer row of M goes
 * to zero.  Each design passes bike_params_check.  With the benchmark's
 * trail the rear frame keeps M's steer row positive, so every one is built
 * and goes through the whole path; with zero trail the lightest are
 * refused with a message, the heaviest (1e-3) is built, and once one is
 * refused every lighter one is too. */
static void test_near_singular_mass_matrix(void **state)
{
    static const double SCALE[] = {1e-3, 1e-6, 1e-9, 1e-12, 1e-15, 1e-300};
    const size_t ns = sizeof(SCALE) / sizeof(SCALE[0]);
    size_t k;
    int trail, built = 0, refused = 0;

    (void)state;
    for (trail = 1; trail >= 0; trail--) {
        int seen_refusal = 0;
        for (k = 0; k < ns; k++) {
            bike_params p;
            bike_err err;
            outcome o;
            double f = SCALE[k];
            bike_params_benchmark(&p);
            if (!trail) {
                p.c = 0.0;
            }
            p.mH *= f;
            p.IHxx *= f;
            p.IHyy *= f;
            p.IHzz *= f;
            p.IHxz *= f;
            p.mF *= f;
            p.IFxx *= f;
            p.IFyy *= f;
            assert_int_equal(bike_params_check(&p, &err), BIKE_OK);
            if (trail || (k == 0)) {
                expect_complete(&p, WS, &o);
            } else {
                run_path(&p, WS, &o);
                if (o.built) {
                    /* Built after a lighter one was refused: not monotone. */
                    assert_false(seen_refusal);
                    assert_int_equal(o.eig_failed, 0);
                    assert_true(o.exact_ok && o.sweep_ok);
                }
            }
            seen_refusal |= !o.built;
            built += o.built;
            refused += !o.built;
        }
        if (!trail) {
            assert_true(seen_refusal); /* the 1e-300 front at least */
        }
    }
    print_message("near-singular M: %d built, %d refused\n", built, refused);
}

/* A massless front assembly on a skate (rF = 0): M's steer row is exactly
 * zero, so M is singular and the model must be refused with a message. */
static void test_singular_mass_matrix_refused(void **state)
{
    bike_params p;
    bike_model m;
    bike_err err;

    (void)state;
    bike_params_benchmark(&p);
    p.mH = p.IHxx = p.IHyy = p.IHzz = p.IHxz = 0.0;
    p.mF = p.IFxx = p.IFyy = 0.0;
    p.rF = 0.0;
    p.c = 0.0; /* with trail, steering would move the rear frame */
    if (bike_params_check(&p, &err) != BIKE_OK) {
        print_error("%s\n", err.msg);
        fail();
    }
    err.msg[0] = '\0';
    assert_int_equal(bike_model_from_params(&p, &m, &err), BIKE_EINVAL);
    assert_true(strlen(err.msg) > 0);
}

/* Huge and tiny (1e-9 times) but valid inertias of every body; masses
 * unchanged, so the tensors keep their shape and stay realizable: each one
 * goes through the whole path. */
static void test_huge_and_tiny_inertias(void **state)
{
    static const double SCALE[] = {1e-9, 1e-6, 1e3, 1e6, 1e9};
    const bike_param_info *tab = bike_params_table();
    size_t k, i;

    (void)state;
    for (k = 0; k < sizeof(SCALE) / sizeof(SCALE[0]); k++) {
        bike_params p;
        bike_err err;
        outcome o;
        bike_params_benchmark(&p);
        for (i = 0; i < BIKE_NPARAMS; i++) {
            if (tab[i].kind == BIKE_KIND_INERTIA) {
                *bike_params_at(&p, i) *= SCALE[k];
            }
        }
        assert_int_equal(bike_params_check(&p, &err), BIKE_OK);
        expect_complete(&p, WS, &o);
    }
}

/* Extreme but valid masses, trail, tilt and wheelbase: a 1e6 kg rider, a
 * 1 g frame, a trail of -0.5 m, a head 1e-7 rad short of horizontal either
 * way, a wheelbase of 1 nm and of 1 km.  Each passes bike_params_check
 * and goes through the whole path (M stays positive definite: every body
 * keeps its mass and inertia). */
static void test_extreme_geometry(void **state)
{
    bike_params p;
    bike_err err;
    outcome o;
    int k;

    (void)state;
    for (k = 0; k < 7; k++) {
        bike_params_benchmark(&p);
        switch (k) {
        case 0: p.mB = 1e6; break;
        case 1: p.mB = 1e-3; break;
        case 2: p.c = -0.5; break;
        case 3: p.lambda = 1.5707963; break;
        case 4: p.lambda = -1.5707963; break;
        case 5: p.w = 1e-9; break;
        default: p.w = 1e3; break;
        }
        if (bike_params_check(&p, &err) != BIKE_OK) {
            print_error("case %d: %s\n", k, err.msg);
            fail();
        }
        expect_complete(&p, WS, &o);
    }
}

/* Property over 1000 pseudo-random designs (fixed LCG seed): every
 * parameter of the benchmark multiplied by a factor in [1e-3, 1e3]
 * (log-uniform; one factor for all inertias of a body, so the tensors stay
 * realizable) and lambda drawn in (-pi/2, pi/2).  Every draw passes
 * bike_params_check (the factors keep masses and inertias positive and the
 * tensors' shapes), and none is near-singular (every body keeps at least
 * 1e-3 of its mass), so each one must be built and go through the whole
 * path; some are self-stable somewhere and some nowhere. */
static void test_random_valid_designs(void **state)
{
    const bike_param_info *tab = bike_params_table();
    unsigned long long s = 0x2545F4914F6CDD1DULL;
    size_t n, i;
    int tried = 0, valid = 0, complete = 0, stable = 0;

    (void)state;
    for (n = 0; n < 1000; n++) {
        bike_params p;
        bike_err err;
        outcome o;
        double body[4]; /* inertia factors of R, B, H, F */
        bike_params_benchmark(&p);
        for (i = 0; i < 4; i++) {
            s = s * 6364136223846793005ULL + 1442695040888963407ULL;
            body[i] = pow(10.0, 6.0 * ((double)(s >> 11) /
                                       9007199254740992.0) - 3.0);
        }
        for (i = 0; i < BIKE_NPARAMS; i++) {
            double u;
            s = s * 6364136223846793005ULL + 1442695040888963407ULL;
            u = (double)(s >> 11) / 9007199254740992.0;
            if (tab[i].kind == BIKE_KIND_ANGLE) {
                *bike_params_at(&p, i) = (u - 0.5) * 3.14159;
            } else if (tab[i].kind == BIKE_KIND_INERTIA) {
                const char *b = strchr("RBHF", tab[i].name[1]);
                *bike_params_at(&p, i) *= body[(b != NULL) ? b - "RBHF" : 0];
            } else {
                *bike_params_at(&p, i) *= pow(10.0, 6.0 * u - 3.0);
            }
        }
        tried++;
        if (bike_params_check(&p, &err) != BIKE_OK) {
            print_error("draw %zu: %s\n", n, err.msg);
            continue;
        }
        valid++;
        run_path(&p, WS, &o);
        if (o.built && (o.eig_failed == 0) && o.exact_ok && o.sweep_ok) {
            complete++;
            stable += (o.exact.n > 0);
        } else {
            print_error("draw %zu: built %d, %zu eigenvalue failures, "
                        "exact %d, sweep %d\n",
                        n, o.built, o.eig_failed, o.exact_ok, o.sweep_ok);
        }
    }
    print_message("random designs: %d tried, %d valid, %d through the "
                  "whole path, %d of them self-stable somewhere\n",
                  tried, valid, complete, stable);
    assert_int_equal(tried, 1000);
    assert_int_equal(valid, tried);
    assert_int_equal(complete, valid);
    assert_true(stable > 0);
    assert_true(stable < complete);
}

int main(void)
{
    const struct CMUnitTest tests[] = {
        cmocka_unit_test(test_zero_speed_benchmark),
        cmocka_unit_test(test_speed_100_benchmark),
        cmocka_unit_test(test_near_singular_mass_matrix),
        cmocka_unit_test(test_singular_mass_matrix_refused),
        cmocka_unit_test(test_huge_and_tiny_inertias),
        cmocka_unit_test(test_extreme_geometry),
        cmocka_unit_test(test_random_valid_designs),
    };
    return cmocka_run_group_tests(tests, setup, teardown);
}
