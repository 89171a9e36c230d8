/* test_measure.c: benchmark parameters from raw measurements
 * (src/core/measure.c): the key table, exact first-order derivatives
 * (complex step against central differences), the errors, combining two
 * bodies by the parallel-axis theorem, and the flywheel.
 *
 * Inputs: the raw measurements of two bicycles of the BicycleParameters
 * package (J. K. Moore et al., bicycles/NAME/RawData/NAMEMeasured.txt, BSD
 * licence, copied in tests/data/bp/), repeated values replaced by their
 * mean (sigma = sqrt(sum sigma_i^2) / n) as the package averages them, the
 * rider's dimensions left out.  Browser has the w, gamma, f geometry;
 * Balanceassistv1 the perpendicular-offset geometry (h1-h5, d1-d4, d).
 * The comparison with the package's own Parameters files is in
 * tests/test_io_bp.c (it reads the files). */
#include "bike_test.h"

#include <stdlib.h>
#include <string.h>

#include "bike_measure.h"
#include "bike_params.h"

typedef struct rawval {
    const char *name;
    double x, sigma;
} rawval;

static const rawval BROWSER[] = {
    {"lF", 0.293, 0.001},
    {"lP", 1.05, 0.001},
    {"nF", 13.0, 0.0},
    {"lR", 0.29325, 0.001},
    {"nR", 13.0, 0.0},
    {"aB1", 0.098, 0.003},
    {"aB2", 0.169, 0.003},
    {"aB3", -0.294, 0.003},
    {"aH1", 0.474, 0.003},
    {"aH2", 0.383, 0.003},
    {"aH3", 0.215, 0.003},
    {"mF", 2.02, 0.02},
    {"mP", 5.56, 0.02},
    {"mB", 9.86, 0.02},
    {"mH", 3.22, 0.02},
    {"alphaB1", 3.4, 0.2},
    {"alphaB2", 138.7, 0.2},
    {"alphaB3", 229.8, 0.2},
    {"mR", 3.11, 0.02},
    {"alphaH1", 346.7, 0.2},
    {"alphaH2", 28.1, 0.2},
    {"alphaH3", 287.0, 0.2},
    {"f", 0.0705, 0.001},
    {"dF", 28.06, 0.01},
    {"dP", 0.03, 0.0001},
    {"w", 1.121, 0.002},
    {"dR", 27.85, 0.01},
    {"gamma", 67.1, 0.2},
    {"g", 9.81, 0.01},
    {"TcB1", 1.71730688911, 4.98313880734e-06},
    {"TcF1", 1.4811273727, 7.31000200392e-06},
    {"TcH1", 1.60185105189, 6.90549490599e-06},
    {"TcR1", 1.36108970039, 3.90671672693e-06},
    {"TtB1", 2.09957410356, 8.09275635443e-05},
    {"TtB2", 2.37671750273, 2.4333984297e-05},
    {"TtB3", 1.83976940999, 1.02546435087e-05},
    {"TtF1", 0.787577011406, 1.46269721914e-06},
    {"TtH1", 1.36879552035, 5.95874853641e-06},
    {"TtH2", 1.29527226157, 6.44254076091e-06},
    {"TtH3", 0.760950957261, 2.80094376959e-06},
    {"TtP1", 1.89399317145, 5.93377589066e-06},
    {"TtR1", 0.796564786052, 1.16766813788e-06},
};

static const rawval BALANCE[] = {
    {"aB1", -0.155, 0.001},
    {"aB2", 0.480, 0.001},
    {"aB3", 0.030, 0.001},
    {"aH1", -0.57, 0.001},
    {"aH2", 0.315, 0.001},
    {"aH3", 0.055, 0.001},
    {"alphaB1", 340.5, 0.5},
    {"alphaB2", 65.4, 0.5},
    {"alphaB3", 172.4, 0.5},
    {"alphaH1", 173.6, 0.5},
    {"alphaH2", 46.4, 0.5},
    {"alphaH3", 80.0, 0.5},
    {"d", 1.02, 0.005},
    {"d1", 0.0101, 0.005},
    {"d2", 0.0, 0.005},
    {"d3", 0.0, 0.005},
    {"d4", 0.0286, 0.005},
    {"dF", 8.8545, 0.0035355339059327377},
    {"dP", 0.020, 0.001},
    {"dR", 8.77, 0.0035355339059327377},
    {"g", 9.80665, 0.0},
    {"h1", 1.035, 0.001},
    {"h2", 0.0, 0.001},
    {"h3", 0.0101, 0.001},
    {"h4", 0.132, 0.001},
    {"h5", 0.098, 0.001},
    {"lF", 0.297, 0.001},
    {"lP", 0.836, 0.001},
    {"lR", 0.295, 0.001},
    {"mB", 22.50, 0.01},
    {"mF", 2.235, 0.01},
    {"mH", 4.300, 0.01},
    {"mP", 2.045, 0.01},
    {"mR", 4.085, 0.01},
    {"nF", 4.0, 0.0},
    {"nR", 4.0, 0.0},
    {"TcB1", 1.79887, 5e-05},
    {"TcF1", 1.532598, 2.1e-05},
    {"TcH1", 1.621215, 3.3e-05},
    {"TcR1", 1.348251, 1.1e-05},
    {"TtB1", 3.29557, 0.0002},
    {"TtB2", 3.71436, 0.00019},
    {"TtB3", 3.09933, 0.00015},
    {"TtF1", 0.881810, 1.7e-05},
    {"TtH1", 1.51300, 0.00013},
    {"TtH2", 1.24038, 0.00015},
    {"TtH3", 0.73673, 5e-05},
    {"TtP1", 0.964822, 3.4e-05},
    {"TtR1", 0.893870, 2.1e-05},
};

#define N_OF(a) (sizeof(a) / sizeof((a)[0]))

static void fill(bike_raw *raw, const rawval *rv, size_t n)
{
    size_t i;

    memset(raw, 0, sizeof(*raw));
    for (i = 0; i < n; i++) {
        int k = bike_raw_find(rv[i].name);
        assert_true(k >= 0);
        raw->x[k] = rv[i].x;
        raw->sigma[k] = rv[i].sigma;
        raw->have[k] = 1;
    }
}

static int key(const char *name)
{
    int k = bike_raw_find(name);
    assert_true(k >= 0);
    return k;
}

/* Property: BIKE_RAW_NKEYS distinct names, each found again; hung-body
 * keys carry their body and orientation. */
static void test_table(void **state)
{
    const bike_raw_info *t = bike_raw_table();
    size_t i, j;

    (void)state;
    for (i = 0; i < BIKE_RAW_NKEYS; i++) {
        assert_int_equal(bike_raw_find(t[i].name), (int)i);
        for (j = 0; j < i; j++) {
            assert_true(strcmp(t[i].name, t[j].name) != 0);
        }
    }
    assert_int_equal(t[key("TtB2")].body, 'B');
    assert_int_equal(t[key("TtB2")].orient, 2);
    assert_int_equal(t[key("alphaS6")].body, 'S');
    assert_int_equal(t[key("alphaS6")].orient, 6);
    assert_int_equal(t[key("aG1")].body, 'G');
    assert_int_equal(t[key("TcH1")].body, 'H');
    assert_int_equal(t[key("TcH1")].orient, 0);
    assert_int_equal(t[key("gamma")].body, 0);
    assert_int_equal(bike_raw_find("lam"), -1);
    assert_int_equal(bike_raw_find("alphaB7"), -1);
    assert_int_equal(bike_raw_find(NULL), -1);
}

/* The wheel formulas by hand (Moore 2012; the package's
 * inertia.compound_pendulum_inertia and tor_inertia): Browser's rear
 * wheel radius dR / (2 pi nR), IRyy = mR lR (g TcR^2 / (4 pi^2) - lR),
 * IRxx = IP (TtR / TtP)^2 with the rod's IP = mP (3 (dP/2)^2 + lP^2)/12;
 * lambda = 90 deg - gamma and c = (rF sin(lambda) - f) / cos(lambda). */
static void test_wheels_by_hand(void **state)
{
    static const double PI = 3.14159265358979323846;
    bike_raw raw;
    bike_measure_result r;
    bike_err err;
    double IP, lam, rF;

    (void)state;
    fill(&raw, BROWSER, N_OF(BROWSER));
    assert_int_equal(bike_measure_compute(&raw, BIKE_LAM_SIGMA_EXACT, &r,
                                          &err),
                     BIKE_OK);
    assert_close(r.p.rR, 27.85 / (2.0 * PI * 13.0), 1e-15, 0.0);
    assert_close(r.p.IRyy,
                 3.11 * 0.29325 *
                     (9.81 * 1.36108970039 * 1.36108970039 / (4 * PI * PI) -
                      0.29325),
                 1e-14, 0.0);
    IP = 5.56 * (3.0 * 0.015 * 0.015 + 1.05 * 1.05) / 12.0;
    assert_close(r.p.IRxx,
                 IP * (0.796564786052 / 1.89399317145) *
                     (0.796564786052 / 1.89399317145),
                 1e-14, 0.0);
    lam = (90.0 - 67.1) * PI / 180.0;
    rF = 28.06 / (2.0 * PI * 13.0);
    assert_close(r.p.lambda, lam, 1e-15, 0.0);
    assert_close(r.p.c, (rF * sin(lam) - 0.0705) / cos(lam), 1e-14, 0.0);
    assert_close(r.p.w, 1.121, 0.0, 0.0);
    assert_close(r.p.mB, 9.86, 0.0, 0.0);
    /* sigma of rR: only dR is uncertain (nR is a count). */
    assert_close(r.sigma[4], 0.01 / (2.0 * PI * 13.0), 1e-14, 0.0);
    assert_int_equal(r.geometry_hd, 0);
    assert_int_equal(r.split, 0);
    assert_int_equal(r.flywheel, 0);
    assert_true(r.used[key("TtP1")]);
    assert_false(r.used[key("h1")]);
}

/* Property: the complex-step derivatives are the exact ones.  With only
 * input j uncertain (sigma_j = 1), sigma of parameter i is |dp_i/dx_j|;
 * central differences with step 1e-5 |x_j| agree to their own error
 * (truncation ~ 1e-10, rounding ~ 1e-11 relative), 1e-6 allowed.  This
 * covers the implicit lambda of the offset geometry (Balanceassistv1). */
static void check_derivatives(const rawval *rv, size_t n)
{
    bike_raw raw, lo, hi;
    bike_measure_result r, rl, rh;
    bike_err err;
    size_t i, j, nchecked = 0;

    fill(&raw, rv, n);
    for (j = 0; j < BIKE_RAW_NKEYS; j++) {
        double x = raw.x[j], d;
        if (!raw.have[j] || !(raw.sigma[j] > 0.0)) {
            continue;
        }
        memcpy(&lo, &raw, sizeof(raw));
        for (i = 0; i < BIKE_RAW_NKEYS; i++) {
            lo.sigma[i] = 0.0;
        }
        lo.sigma[j] = 1.0;
        assert_int_equal(bike_measure_compute(&lo, BIKE_LAM_SIGMA_EXACT, &r,
                                              &err),
                         BIKE_OK);
        memcpy(&hi, &lo, sizeof(lo));
        d = 1e-5 * fmax(fabs(x), 1e-2);
        lo.x[j] = x - d;
        hi.x[j] = x + d;
        assert_int_equal(bike_measure_compute(&lo, BIKE_LAM_SIGMA_EXACT, &rl,
                                              &err),
                         BIKE_OK);
        assert_int_equal(bike_measure_compute(&hi, BIKE_LAM_SIGMA_EXACT, &rh,
                                              &err),
                         BIKE_OK);
        for (i = 0; i < BIKE_NPARAMS; i++) {
            double fd = fabs((bike_params_get(&rh.p, i) -
                              bike_params_get(&rl.p, i)) /
                             (2.0 * d));
            double scale = fabs(bike_params_get(&r.p, i)) / fmax(fabs(x), 1e-2);
            assert_close(r.sigma[i], fd, 0.0, 1e-6 * (fd + scale));
            nchecked++;
        }
    }
    assert_true(nchecked >= 26 * 30);
}

static void test_derivatives(void **state)
{
    (void)state;
    check_derivatives(BROWSER, N_OF(BROWSER));
    check_derivatives(BALANCE, N_OF(BALANCE));
}

/* Property: the covariance of the parameters is J diag(sigma_x^2) J^T,
 * J = dp/dx the Jacobian of the computation over the raw inputs (central
 * differences here, as above), exactly symmetric, with sqrt of its
 * diagonal equal to sigma bit for bit; parameters that share measurements
 * are correlated (Browser: the trail and the steer axis tilt share the
 * head tube angle). */
static void check_covariance(const rawval *rv, size_t n)
{
    static double J[BIKE_NPARAMS][BIKE_RAW_NKEYS];
    bike_raw raw, lo, hi;
    bike_measure_result r, rl, rh;
    bike_err err;
    size_t i, j, k;
    int lam = bike_params_find("lambda"), c = bike_params_find("c");

    fill(&raw, rv, n);
    assert_int_equal(bike_measure_compute(&raw, BIKE_LAM_SIGMA_EXACT, &r,
                                          &err),
                     BIKE_OK);
    memset(J, 0, sizeof(J));
    for (j = 0; j < BIKE_RAW_NKEYS; j++) {
        double x = raw.x[j], d = 1e-5 * fmax(fabs(x), 1e-2);
        if (!raw.have[j] || !(raw.sigma[j] > 0.0) || !r.used[j]) {
            continue;
        }
        memcpy(&lo, &raw, sizeof(raw));
        memcpy(&hi, &raw, sizeof(raw));
        lo.x[j] = x - d;
        hi.x[j] = x + d;
        assert_int_equal(bike_measure_compute(&lo, BIKE_LAM_SIGMA_EXACT, &rl,
                                              &err),
                         BIKE_OK);
        assert_int_equal(bike_measure_compute(&hi, BIKE_LAM_SIGMA_EXACT, &rh,
                                              &err),
                         BIKE_OK);
        for (i = 0; i < BIKE_NPARAMS; i++) {
            J[i][j] = (bike_params_get(&rh.p, i) - bike_params_get(&rl.p, i)) /
                      (2.0 * d);
        }
    }
    for (i = 0; i < BIKE_NPARAMS; i++) {
        assert_true(sqrt(r.cov[i][i]) == r.sigma[i]);
        for (k = 0; k < BIKE_NPARAMS; k++) {
            double fd = 0.0;
            assert_true(r.cov[i][k] == r.cov[k][i]);
            for (j = 0; j < BIKE_RAW_NKEYS; j++) {
                fd += J[i][j] * J[k][j] * raw.sigma[j] * raw.sigma[j];
            }
            assert_close(r.cov[i][k], fd, 0.0,
                         1e-6 * r.sigma[i] * r.sigma[k] + 1e-30);
        }
    }
    /* c and lambda both follow the head tube angle. */
    assert_true(fabs(r.cov[c][lam]) > 0.1 * r.sigma[c] * r.sigma[lam]);
}

static void test_covariance(void **state)
{
    (void)state;
    check_covariance(BROWSER, N_OF(BROWSER));
    check_covariance(BALANCE, N_OF(BALANCE));
}

/* bike_measure.h: the package's rule for lambda (the first guess's sigma,
 * as a new independent variable) changes only uncertainties; with the
 * w, gamma, f geometry it changes nothing. */
static void test_lam_rules(void **state)
{
    bike_raw raw;
    bike_measure_result a, b;
    bike_err err;
    size_t i;
    int differ = 0;

    (void)state;
    fill(&raw, BALANCE, N_OF(BALANCE));
    assert_int_equal(bike_measure_compute(&raw, BIKE_LAM_SIGMA_EXACT, &a,
                                          &err),
                     BIKE_OK);
    assert_int_equal(bike_measure_compute(&raw, BIKE_LAM_SIGMA_PACKAGE, &b,
                                          &err),
                     BIKE_OK);
    assert_int_equal(a.geometry_hd, 1);
    assert_memory_equal(&a.p, &b.p, sizeof(a.p));
    for (i = 0; i < BIKE_NPARAMS; i++) {
        differ += (fabs(a.sigma[i] - b.sigma[i]) > 1e-6 * b.sigma[i]);
    }
    assert_true(differ > 10);
    /* lambda itself: the guess's sigma is close to the exact one. */
    assert_close(a.sigma[2], b.sigma[2], 0.01, 0.0);
    fill(&raw, BROWSER, N_OF(BROWSER));
    assert_int_equal(bike_measure_compute(&raw, BIKE_LAM_SIGMA_EXACT, &a,
                                          &err),
                     BIKE_OK);
    assert_int_equal(bike_measure_compute(&raw, BIKE_LAM_SIGMA_PACKAGE, &b,
                                          &err),
                     BIKE_OK);
    assert_memory_equal(&a, &b, sizeof(a));
}

/* Runs the computation on raw with key `drop` removed and `set` = value;
 * expects BIKE_EINVAL naming `name` with bad = `bad` and cause = `cause`. */
static void expect_error(const rawval *rv, size_t n, const char *drop,
                         const char *set, double value, const char *bad,
                         const char *cause, const char *rule)
{
    bike_raw raw;
    bike_measure_result r;
    bike_err err;
    char quoted[32];

    fill(&raw, rv, n);
    if (drop != NULL) {
        raw.have[key(drop)] = 0;
    }
    if (set != NULL) {
        raw.have[key(set)] = 1;
        raw.x[key(set)] = value;
    }
    memset(&err, 0, sizeof(err));
    assert_int_equal(bike_measure_compute(&raw, BIKE_LAM_SIGMA_EXACT, &r,
                                          &err),
                     BIKE_EINVAL);
    assert_int_equal(r.bad, key(bad));
    assert_int_equal(r.cause, (cause != NULL) ? key(cause) : -1);
    (void)snprintf(quoted, sizeof(quoted), "\"%s\"", bad);
    if ((strstr(err.msg, quoted) == NULL) || (strstr(err.msg, rule) == NULL)) {
        print_error("message '%s' lacks %s or '%s'\n", err.msg, quoted, rule);
        fail();
    }
}

/* Every error path names the key (and the key that needs it). */
static void test_errors(void **state)
{
    (void)state;
    expect_error(BROWSER, N_OF(BROWSER), "TtB2", NULL, 0, "TtB2", "alphaB2",
                 "missing");
    expect_error(BROWSER, N_OF(BROWSER), "aH3", NULL, 0, "aH3", "alphaH3",
                 "missing");
    expect_error(BROWSER, N_OF(BROWSER), "TtP1", NULL, 0, "TtP1", NULL,
                 "missing");
    expect_error(BROWSER, N_OF(BROWSER), "gamma", NULL, 0, "gamma", "w",
                 "missing");
    /* A gap in the orientations; too few orientations. */
    expect_error(BROWSER, N_OF(BROWSER), "alphaB2", NULL, 0, "alphaB2",
                 "alphaB3", "missing");
    expect_error(BROWSER, N_OF(BROWSER), "alphaH3", NULL, 0, "alphaH3", NULL,
                 "at least 3");
    /* Parallel pendulum axes: 180 deg apart. */
    expect_error(BROWSER, N_OF(BROWSER), NULL, "alphaB2", 183.4, "alphaB2",
                 NULL, "parallel");
    /* Out of domain. */
    expect_error(BROWSER, N_OF(BROWSER), NULL, "mB", -9.86, "mB", NULL,
                 "must be > 0");
    expect_error(BROWSER, N_OF(BROWSER), NULL, "TtF1", 0.0, "TtF1", NULL,
                 "must be > 0");
    expect_error(BROWSER, N_OF(BROWSER), NULL, "mS", 2.0, "mH", NULL,
                 "measured whole");
    /* Neither geometry; offsets that do not close. */
    expect_error(BALANCE, N_OF(BALANCE), "h1", NULL, 0, "w", NULL,
                 "missing");
    expect_error(BALANCE, N_OF(BALANCE), NULL, "d", 0.1, "d", NULL,
                 "do not close");
}

/* Two point masses m1 = 2 kg at (0, 0) and m2 = 3 kg at (1, 0.5): the
 * joined body has m = 5, centre (0.6, 0.3) and, about it, the reduced mass
 * mu = m1 m2 / m = 1.2 times (dz^2, |d|^2, dx^2, -dx dz) with d = (1, 0.5):
 * Ixx 0.3, Iyy 1.5, Izz 1.2, Ixz -0.6 (parallel-axis theorem). */
static void test_combine(void **state)
{
    bike_body a = {2.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0};
    bike_body b = {3.0, 1.0, 0.5, 0.0, 0.0, 0.0, 0.0};
    bike_body sa = {0.1, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0};
    bike_body zero = {0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0};
    bike_body c, sc, cp, cm;
    double d = 1e-6;

    (void)state;
    bike_body_combine(&a, &b, &c);
    assert_close(c.m, 5.0, 1e-15, 0.0);
    assert_close(c.x, 0.6, 1e-15, 0.0);
    assert_close(c.z, 0.3, 1e-15, 0.0);
    assert_close(c.Ixx, 0.3, 1e-14, 0.0);
    assert_close(c.Iyy, 1.5, 1e-14, 0.0);
    assert_close(c.Izz, 1.2, 1e-14, 0.0);
    assert_close(c.Ixz, -0.6, 1e-14, 0.0);
    /* Own inertias add unchanged. */
    a.Ixx = 0.25;
    a.Iyy = 0.5;
    a.Izz = 0.125;
    a.Ixz = -0.0625;
    bike_body_combine(&a, &b, &c);
    assert_close(c.Ixx, 0.55, 1e-14, 0.0);
    assert_close(c.Iyy, 2.0, 1e-14, 0.0);
    assert_close(c.Izz, 1.325, 1e-14, 0.0);
    assert_close(c.Ixz, -0.6625, 1e-14, 0.0);
    /* A massless part changes nothing. */
    bike_body_combine(&a, &zero, &c);
    assert_close(c.Ixz, a.Ixz, 0.0, 1e-15);
    assert_close(c.x, a.x, 0.0, 0.0);
    /* sigma: only m1 uncertain; central differences. */
    bike_body_combine_sigma(&a, &sa, &b, &zero, &c, &sc);
    a.m += d;
    bike_body_combine(&a, &b, &cp);
    a.m -= 2 * d;
    bike_body_combine(&a, &b, &cm);
    assert_close(sc.m, 0.1, 1e-15, 0.0);
    assert_close(sc.x, 0.1 * fabs(cp.x - cm.x) / (2 * d), 1e-8, 0.0);
    assert_close(sc.Iyy, 0.1 * fabs(cp.Iyy - cm.Iyy) / (2 * d), 1e-8, 0.0);
    assert_close(sc.Ixz, 0.1 * fabs(cp.Ixz - cm.Ixz) / (2 * d), 1e-8, 0.0);
}

/* A flywheel D in the front wheel (as Gyro's raw file has): the wheel with
 * the flywheel measured as a wheel; the flywheel is the difference and the
 * benchmark parameters do not change. */
static void test_flywheel(void **state)
{
    static const double PI = 3.14159265358979323846;
    bike_raw raw;
    bike_measure_result a, b;
    bike_err err;
    double mD = 4.5, TcD = 1.5, TtD = 0.9, IP, k;

    (void)state;
    fill(&raw, BROWSER, N_OF(BROWSER));
    assert_int_equal(bike_measure_compute(&raw, BIKE_LAM_SIGMA_EXACT, &a,
                                          &err),
                     BIKE_OK);
    raw.x[key("mD")] = mD;
    raw.x[key("TcD1")] = TcD;
    raw.x[key("TtD1")] = TtD;
    raw.have[key("mD")] = raw.have[key("TcD1")] = raw.have[key("TtD1")] = 1;
    raw.sigma[key("mD")] = 0.02;
    assert_int_equal(bike_measure_compute(&raw, BIKE_LAM_SIGMA_EXACT, &b,
                                          &err),
                     BIKE_OK);
    assert_memory_equal(&a.p, &b.p, sizeof(a.p));
    assert_int_equal(b.flywheel, 1);
    assert_close(b.mD, mD - 2.02, 1e-15, 0.0);
    assert_close(b.s_mD, sqrt(0.02 * 0.02 + 0.02 * 0.02), 1e-14, 0.0);
    assert_close(b.IDyy,
                 mD * 0.293 * (9.81 * TcD * TcD / (4 * PI * PI) - 0.293) -
                     a.p.IFyy,
                 1e-13, 0.0);
    IP = 5.56 * (3.0 * 0.015 * 0.015 + 1.05 * 1.05) / 12.0;
    k = 4 * PI * PI * IP / (1.89399317145 * 1.89399317145);
    assert_close(b.IDxx, k * TtD * TtD / (4 * PI * PI) - a.p.IFxx, 1e-13,
                 0.0);
    /* Part of it: the rest is missing. */
    raw.have[key("TtD1")] = 0;
    assert_int_equal(bike_measure_compute(&raw, BIKE_LAM_SIGMA_EXACT, &b,
                                          &err),
                     BIKE_EINVAL);
    assert_int_equal(b.bad, key("TtD1"));
    assert_int_equal(b.cause, key("mD"));
}

int main(void)
{
    const struct CMUnitTest tests[] = {
        cmocka_unit_test(test_table),
        cmocka_unit_test(test_wheels_by_hand),
        cmocka_unit_test(test_derivatives),
        cmocka_unit_test(test_covariance),
        cmocka_unit_test(test_lam_rules),
        cmocka_unit_test(test_errors),
        cmocka_unit_test(test_combine),
        cmocka_unit_test(test_flywheel),
    };
    return cmocka_run_group_tests(tests, NULL, NULL);
}
