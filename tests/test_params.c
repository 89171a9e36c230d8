/* test_params.c: the parameter table, the benchmark and two-mass-skate
 * parameter sets, and the physical-realizability rules (src/core/params.c). */
#include "bike_test.h"

#include <string.h>

#include "bike_params.h"

/* Runs bike_params_check on p; it must fail naming key and saying rule. */
static void expect_bad(const bike_params *p, const char *key,
                       const char *rule)
{
    bike_err err;
    char quoted[64];

    memset(&err, 0, sizeof(err));
    assert_int_equal(bike_params_check(p, &err), BIKE_EINVAL);
    snprintf(quoted, sizeof(quoted), "\"%s\"", key);
    if ((strstr(err.msg, quoted) == NULL) || (strstr(err.msg, rule) == NULL)) {
        print_error("message '%s' lacks %s or '%s'\n", err.msg, quoted, rule);
        fail();
    }
}

/* Meijaard et al. 2007, Table 1: the benchmark's parameters (exact
 * decimals), lambda = pi/10; it passes every realizability rule. */
static void test_benchmark_values(void **state)
{
    bike_params p;
    bike_err err;

    (void)state;
    bike_params_benchmark(&p);
    assert_close(p.w, 1.02, 0.0, 0.0);
    assert_close(p.c, 0.08, 0.0, 0.0);
    assert_close(p.lambda, 3.14159265358979323846 / 10.0, 0.0, 0.0);
    assert_close(p.IBxz, 2.4, 0.0, 0.0); /* the sign of Table 1 */
    assert_close(p.IHxz, -0.00756, 0.0, 0.0);
    assert_close(p.IFyy, 0.28, 0.0, 0.0);
    assert_close(bike_params_total_mass(&p), 94.0, 0.0, 0.0);
    assert_int_equal(bike_params_check(&p, &err), BIKE_OK);
}

/* Kooijman et al. 2011, Science 332:339, Table S1: the two-mass-skate
 * bicycle (no wheels' mass or inertia, zero radii, zero trail). */
static void test_tms_values(void **state)
{
    bike_params p;
    bike_err err;

    (void)state;
    bike_params_tms(&p);
    assert_close(p.w, 1.0, 0.0, 0.0);
    assert_close(p.c, 0.0, 0.0, 0.0);
    assert_close(p.lambda, 0.0872664626, 0.0, 0.0);
    assert_close(p.mB, 10.0, 0.0, 0.0);
    assert_close(p.xB, 1.2, 0.0, 0.0);
    assert_close(p.zB, -0.4, 0.0, 0.0);
    assert_close(p.mH, 1.0, 0.0, 0.0);
    assert_close(p.xH, 1.02, 0.0, 0.0);
    assert_close(p.zH, -0.2, 0.0, 0.0);
    assert_close(p.rR + p.rF + p.mR + p.mF + p.IRyy + p.IFyy, 0.0, 0.0, 0.0);
    assert_int_equal(bike_params_check(&p, &err), BIKE_OK);
}

/* Property: the table has 26 distinct names in struct order, each found
 * again by bike_params_find, each offset pointing at its own field. */
static void test_table(void **state)
{
    const bike_param_info *t = bike_params_table();
    bike_params p;
    size_t i, j;

    (void)state;
    memset(&p, 0, sizeof(p));
    for (i = 0; i < BIKE_NPARAMS; i++) {
        assert_int_equal(bike_params_find(t[i].name), (int)i);
        *bike_params_at(&p, i) = 1.5 + (double)i;
        for (j = 0; j < i; j++) {
            assert_true(strcmp(t[i].name, t[j].name) != 0);
        }
    }
    for (i = 0; i < BIKE_NPARAMS; i++) {
        assert_close(bike_params_get(&p, i), 1.5 + (double)i, 0.0, 0.0);
    }
    assert_close(p.w, 1.5, 0.0, 0.0);
    assert_close(p.IFyy, 1.5 + 25.0, 0.0, 0.0);
    assert_int_equal(bike_params_find("wheelbase"), -1);
    assert_int_equal(bike_params_find(NULL), -1);
}

/* DESIGN.md, params: masses must be >= 0. */
static void test_negative_mass(void **state)
{
    bike_params p;

    (void)state;
    bike_params_benchmark(&p);
    p.mH = -0.25;
    expect_bad(&p, "mH", "mass must be >= 0");
}

/* DESIGN.md, params: principal moments obey the triangle inequality.
 * The benchmark rear frame's x-z principal moments are 10 and 2 (Table 1:
 * IBxx 9.2, IBzz 2.8, IBxz 2.4), so IByy may be at most 12. */
static void test_triangle(void **state)
{
    bike_params p;

    (void)state;
    bike_params_benchmark(&p);
    p.IByy = 12.5; /* principal x-z moments of the rear frame sum to 12 */
    expect_bad(&p, "IByy", "triangle inequality");
    bike_params_benchmark(&p);
    p.IFyy = 2.0 * p.IFxx + 0.01; /* a wheel: spin <= 2 x radial */
    expect_bad(&p, "IFyy", "triangle inequality");
}

/* DESIGN.md, params: each inertia tensor is positive semi-definite
 * (IBxx IBzz >= IBxz^2). */
static void test_not_psd(void **state)
{
    bike_params p;

    (void)state;
    bike_params_benchmark(&p);
    p.IBxz = 5.2; /* 9.2 * 2.8 = 25.76 < 27.04 */
    expect_bad(&p, "IBxz", "positive semi-definite");
    bike_params_benchmark(&p);
    p.IHzz = -0.001;
    expect_bad(&p, "IHzz", ">= 0");
}

/* DESIGN.md, params: a wheel of zero radius (a skate) only with zero spin
 * inertia. */
static void test_skate_spin(void **state)
{
    bike_params p;

    (void)state;
    bike_params_benchmark(&p);
    p.rR = 0.0;
    expect_bad(&p, "IRyy", "zero radius");
    bike_params_benchmark(&p);
    p.rF = 0.0;
    expect_bad(&p, "IFyy", "zero radius");
    bike_params_benchmark(&p);
    p.rF = -0.35;
    expect_bad(&p, "rF", "radius must be >= 0");
}

/* Meijaard et al. 2007, Section 3: the steer axis tilt lies strictly
 * between -pi/2 and pi/2 (at pi/2 the axis is horizontal). */
static void test_lambda(void **state)
{
    bike_params p;

    (void)state;
    bike_params_benchmark(&p);
    p.lambda = 1.57079632679489661923;
    expect_bad(&p, "lambda", "between -pi/2 and pi/2");
    p.lambda = 2.0;
    expect_bad(&p, "lambda", "between -pi/2 and pi/2");
}

/* DESIGN.md, params: the wheelbase and g are positive; every value is a
 * finite number (NaN and Inf refused, naming the key). */
static void test_w_and_finite(void **state)
{
    bike_params p;

    (void)state;
    bike_params_benchmark(&p);
    p.w = 0.0;
    expect_bad(&p, "w", "wheelbase must be > 0");
    p.w = -1.02;
    expect_bad(&p, "w", "wheelbase must be > 0");
    bike_params_benchmark(&p);
    p.g = 0.0;
    expect_bad(&p, "g", "> 0");
    bike_params_benchmark(&p);
    p.zH = nan("");
    expect_bad(&p, "zH", "finite");
    bike_params_benchmark(&p);
    p.IHxx = HUGE_VAL;
    expect_bad(&p, "IHxx", "finite");
}

/* DESIGN.md, params: a massless body cannot have inertia; the total mass
 * must be positive. */
static void test_massless(void **state)
{
    bike_params p;

    (void)state;
    bike_params_benchmark(&p);
    p.mF = 0.0; /* IFxx = 0.1405 remains */
    expect_bad(&p, "IFxx", "no mass");
    bike_params_tms(&p);
    p.mB = 0.0;
    p.mH = 0.0;
    expect_bad(&p, "mB", "total mass");
}

/* Property: the rounding slack BIKE_INERTIA_RTOL admits a tensor on the
 * PSD boundary (IBxx IBzz = IBxz^2 up to rounding), and the benchmark's
 * mass centre is Meijaard et al. 2007 eq. A2-A3's (xT, zT). */
static void test_boundary_and_com(void **state)
{
    bike_params p;
    bike_err err;
    double xT, zT;

    (void)state;
    bike_params_benchmark(&p);
    p.IBxz = sqrt(p.IBxx * p.IBzz);
    p.IByy = p.IBxx + p.IBzz; /* the x-z block is rank 1: sum = trace */
    assert_int_equal(bike_params_check(&p, &err), BIKE_OK);
    bike_params_benchmark(&p);
    bike_params_total_com(&p, &xT, &zT);
    assert_close(xT, (0.3 * 85.0 + 0.9 * 4.0 + 1.02 * 3.0) / 94.0, 1e-15,
                 0.0);
    assert_close(zT, (-0.3 * 2.0 - 0.9 * 85.0 - 0.7 * 4.0 - 0.35 * 3.0) /
                         94.0,
                 1e-15, 0.0);
}


/* The Browser rear frame as published by BicycleParameters
 * (bicycles/Browser/Parameters/BrowserBenchmark.txt, J. K. Moore): IBxx
 * 0.52962890621, IByy 1.3163960125, IBzz 0.756786895402, IBxz
 * -0.116285607878 with their +/- sigmas.  IByy exceeds IBxx + IBzz (the sum
 * of the x-z principal moments) by 0.0299782 kg m^2, 2.3 % of IByy: more
 * than 3 sigma of the excess (3 x 0.00578), less than 3 % of IByy. */
static void browser_rear_frame(bike_params *p, double sigma[BIKE_NPARAMS])
{
    size_t i;

    bike_params_benchmark(p);
    p->mB = 9.86;
    p->IBxx = 0.52962890621;
    p->IByy = 1.3163960125;
    p->IBzz = 0.756786895402;
    p->IBxz = -0.116285607878;
    for (i = 0; i < BIKE_NPARAMS; i++) {
        sigma[i] = 0.0;
    }
    sigma[bike_params_find("IBxx")] = 0.00247550148476;
    sigma[bike_params_find("IByy")] = 0.00400774617153;
    sigma[bike_params_find("IBzz")] = 0.00330394515109;
    sigma[bike_params_find("IBxz")] = 0.00114783359707;
}

/* bike_params.h, measured data: the excess, its first-order sigma and the
 * tolerance max(3 sigma, 3 % of the largest moment), by hand. */
static void test_measured_rule(void **state)
{
    bike_params p;
    double sigma[BIKE_NPARAMS];
    bike_params_violation v[BIKE_PARAMS_NBODIES];
    size_t n = 99;
    bike_err err;
    double sx, sy, sz, ex;

    (void)state;
    browser_rear_frame(&p, sigma);
    /* Strict: refused. */
    assert_int_equal(bike_params_check(&p, &err), BIKE_EINVAL);
    assert_non_null(strstr(err.msg, "\"IByy\""));
    /* Measured: accepted, reported. */
    assert_int_equal(bike_params_check_measured(&p, sigma, 0, v, &n, &err),
                     BIKE_OK);
    assert_int_equal(n, 1);
    assert_string_equal(v[0].body, "rear frame");
    assert_string_equal(v[0].key, "IByy");
    ex = 1.3163960125 - (0.52962890621 + 0.756786895402);
    assert_close(v[0].excess, ex, 1e-12, 0.0);
    sx = 0.00247550148476;
    sy = 0.00400774617153;
    sz = 0.00330394515109;
    assert_close(v[0].sigma, sqrt(sx * sx + sy * sy + sz * sz), 1e-14, 0.0);
    assert_close(v[0].tolerance, 0.03 * 1.3163960125, 1e-14, 0.0);
    assert_close(v[0].moments[2], 1.3163960125, 0.0, 0.0);
    assert_close(v[0].moments[0] + v[0].moments[1],
                 0.52962890621 + 0.756786895402, 1e-15, 0.0);
    assert_int_equal(v[0].beyond, 0);
    /* Without uncertainties the 3 % branch still admits it. */
    assert_int_equal(bike_params_check_measured(&p, NULL, 0, v, &n, &err),
                     BIKE_OK);
    assert_close(v[0].sigma, 0.0, 0.0, 0.0);
    /* Beyond 3 %: refused, the message names the key and the tolerance;
     * allowed as unphysical it is listed with beyond = 1. */
    p.IByy = 1.3163960125 + 0.02;
    assert_int_equal(bike_params_check_measured(&p, sigma, 0, v, &n, &err),
                     BIKE_EINVAL);
    assert_non_null(strstr(err.msg, "\"IByy\""));
    assert_non_null(strstr(err.msg, "measured-data tolerance"));
    assert_int_equal(bike_params_check_measured(&p, sigma, 1, v, &n, &err),
                     BIKE_OK);
    assert_int_equal(n, 1);
    assert_int_equal(v[0].beyond, 1);
    /* Large sigmas: the 3 sigma branch (sigma of the excess 0.04). */
    sigma[bike_params_find("IByy")] = 0.04;
    assert_int_equal(bike_params_check_measured(&p, sigma, 0, v, &n, &err),
                     BIKE_OK);
    assert_close(v[0].tolerance, 3.0 * sqrt(sx * sx + 0.04 * 0.04 + sz * sz),
                 1e-14, 0.0);
    /* A negative or non-finite sigma is refused, naming the key. */
    sigma[bike_params_find("IBzz")] = -1e-3;
    assert_int_equal(bike_params_check_measured(&p, sigma, 0, v, &n, &err),
                     BIKE_EINVAL);
    assert_non_null(strstr(err.msg, "\"IBzz\""));
}

/* The other excess: the larger x-z principal moment exceeds the sum of the
 * smaller and yy.  Yellow's front frame (BicycleParameters
 * bicycles/Yellow/Parameters/YellowBenchmark.txt): 0.00227 kg m^2 over, 1.5
 * % of the largest, within 3 sigma (0.00786); its gradient is
 * ((xx - zz)/h, -1, -(xx - zz)/h, 4 xz/h), h = hypot(xx - zz, 2 xz). */
static void test_measured_rule_plane(void **state)
{
    bike_params p;
    double sigma[BIKE_NPARAMS] = {0};
    bike_params_violation v[BIKE_PARAMS_NBODIES];
    size_t n = 0;
    bike_err err;
    double xx = 0.145204096638, yy = 0.120010862686, zz = 0.0292310723185;
    double xz = -0.0193850131223, h = hypot(xx - zz, 2.0 * xz), g[4], var;
    double s[4] = {0.000640851479448, 0.00250714868146, 0.00034384832588,
                   0.000517327473538};

    (void)state;
    bike_params_benchmark(&p);
    p.mH = 2.45;
    p.IHxx = xx;
    p.IHyy = yy;
    p.IHzz = zz;
    p.IHxz = xz;
    sigma[bike_params_find("IHxx")] = s[0];
    sigma[bike_params_find("IHyy")] = s[1];
    sigma[bike_params_find("IHzz")] = s[2];
    sigma[bike_params_find("IHxz")] = s[3];
    assert_int_equal(bike_params_check_measured(&p, sigma, 0, v, &n, &err),
                     BIKE_OK);
    assert_int_equal(n, 1);
    assert_string_equal(v[0].body, "front frame");
    assert_string_equal(v[0].key, "IHxx");
    assert_close(v[0].excess, h - yy, 1e-13, 0.0);
    g[0] = (xx - zz) / h;
    g[1] = -1.0;
    g[2] = -g[0];
    g[3] = 4.0 * xz / h;
    var = (g[0] * s[0]) * (g[0] * s[0]) + (g[1] * s[1]) * (g[1] * s[1]) +
          (g[2] * s[2]) * (g[2] * s[2]) + (g[3] * s[3]) * (g[3] * s[3]);
    assert_close(v[0].sigma, sqrt(var), 1e-13, 0.0);
    assert_close(v[0].tolerance, 3.0 * sqrt(var), 1e-13, 0.0);
    assert_close(v[0].excess, 0.00227, 0.01, 0.0);
    /* Strict: refused. */
    assert_int_equal(bike_params_check(&p, &err), BIKE_EINVAL);
    /* The measured rule relaxes only the triangle inequality. */
    p.IHxz = 0.1; /* IHxx IHzz < IHxz^2: not PSD */
    assert_int_equal(bike_params_check_measured(&p, sigma, 1, v, &n, &err),
                     BIKE_EINVAL);
    assert_non_null(strstr(err.msg, "positive semi-definite"));
}

int main(void)
{
    const struct CMUnitTest tests[] = {
        cmocka_unit_test(test_benchmark_values),
        cmocka_unit_test(test_tms_values),
        cmocka_unit_test(test_table),
        cmocka_unit_test(test_negative_mass),
        cmocka_unit_test(test_triangle),
        cmocka_unit_test(test_measured_rule),
        cmocka_unit_test(test_measured_rule_plane),
        cmocka_unit_test(test_not_psd),
        cmocka_unit_test(test_skate_spin),
        cmocka_unit_test(test_lambda),
        cmocka_unit_test(test_w_and_finite),
        cmocka_unit_test(test_massless),
        cmocka_unit_test(test_boundary_and_com),
    };
    return cmocka_run_group_tests(tests, NULL, NULL);
}
