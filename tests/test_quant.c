/* test_quant.c: the design quantities and the design variables' mapping
 * (src/core/quant.c, quant_tmpl.h) against independent references:
 *  - the values on the benchmark (Meijaard et al. 2007, Table 1) from the
 *    definitions written out here, and the fork offset and uH as the
 *    distances of the front axle and of H's mass centre from the steer
 *    axis, projected on the axis' normal (a different formula);
 *  - the dual-number gradients and Jacobians against complex-step
 *    differentiation (Squire & Trapp 1998, SIAM Review 40:110-112) of the
 *    same template and against central finite differences of the double
 *    instance, on random realizable designs (tests/bike_test_rand.h) and
 *    random sets of variables;
 *  - properties: apply(read(p)) = p, the rules of each variable (kF, the
 *    front inertias that follow mH, xB_frac, uH and hH) and where apply
 *    jumps (mH with a front inertia as variables).
 */
#include "bike_test.h"

#include <complex.h>
#include <string.h>

#include "bike_measure.h"
#include "bike_numeric.h"
#include "bike_params.h"
#include "bike_quant.h"
#include "bike_test_rand.h"

/* glibc defines C11's CMPLX only for GCC >= 4.7; clang has the builtin. */
#ifndef CMPLX
#define CMPLX(x, y) __builtin_complex((double)(x), (double)(y))
#endif

/* Complex step h (no cancellation: any tiny h gives the derivative to
 * rounding); finite-difference step FD_REL |x| (central: truncation ~
 * h^2, rounding ~ 1e-16 |f| / h, both ~1e-8 relative at 1e-5). */
static const double CSTEP = 1e-30;
static const double CS_RTOL = 1e-13;
static const double FD_REL = 1e-5;
static const double FD_RTOL = 1e-7;

static int P(const char *name)
{
    int i = bike_params_find(name);
    assert_true(i >= 0);
    return i;
}

static void test_table(void **state)
{
    const bike_quant_info *t = bike_quant_table();
    bike_quant_var v;
    bike_err err;
    int q, r, nvar = 0;

    (void)state;
    for (q = 0; q < BIKE_NQUANT; q++) {
        assert_int_equal(bike_quant_find(t[q].name), q);
        assert_true(bike_params_find(t[q].name) < 0);
        assert_true(strlen(t[q].unit) > 0);
        assert_true(strlen(t[q].meaning) > 0);
        for (r = 0; r < q; r++) {
            assert_true(strcmp(t[q].name, t[r].name) != 0);
        }
        if (t[q].variable) {
            nvar++;
            assert_true(strlen(t[q].sets) > 0);
            assert_int_equal(bike_quant_var_resolve(t[q].name, &v, &err),
                             BIKE_OK);
            assert_int_equal(v.param, -1);
            assert_int_equal(v.quant, q);
            assert_string_equal(bike_quant_var_name(&v), t[q].name);
            assert_string_equal(bike_quant_var_unit(&v), t[q].unit);
        } else {
            /* Read only: not a variable, and the message lists those. */
            assert_int_equal(bike_quant_var_resolve(t[q].name, &v, &err),
                             BIKE_ENOTFOUND);
            assert_non_null(strstr(err.msg, "xB_frac"));
            assert_null(strstr(err.msg, t[q].name));
        }
    }
    assert_int_equal(nvar, 15);
    assert_int_equal(bike_quant_find("wheelbase"), -1);
    assert_int_equal(bike_quant_var_resolve("lambda", &v, &err), BIKE_OK);
    assert_int_equal(v.param, P("lambda"));
    assert_int_equal(v.quant, -1);
    assert_string_equal(bike_quant_var_unit(&v), "rad");
    assert_int_equal(bike_quant_var_resolve("wheelbase", &v, &err),
                     BIKE_ENOTFOUND);
    assert_string_equal(err.msg, "unknown variable (a benchmark parameter "
                                 "or one of kF, kR, xB_frac, uH, hH, "
                                 "head_angle, fork_offset, load_mass, "
                                 "load_x, load_z, front_load_mass, "
                                 "front_load_x, front_load_z, rider_mass, "
                                 "rider_height)");
}

/* Meijaard et al. 2007, Table 1: w 1.02, c 0.08, lambda pi/10, rR 0.3,
 * rF 0.35, mR 2, mB 85, mH 4, mF 3, (xB, zB) = (0.3, -0.9), (xH, zH) =
 * (0.9, -0.7), IRyy 0.12, IFyy 0.28. */
static void test_benchmark_values(void **state)
{
    bike_params p;
    double l = BIKE_PI / 10.0, xT, zT;

    (void)state;
    bike_params_benchmark(&p);
    assert_close(bike_quant_value(&p, BIKE_QUANT_KF),
                 0.28 / (3.0 * 0.35 * 0.35), 1e-15, 0.0);
    assert_close(bike_quant_value(&p, BIKE_QUANT_KR),
                 0.12 / (2.0 * 0.3 * 0.3), 1e-15, 0.0);
    assert_close(bike_quant_value(&p, BIKE_QUANT_XB_FRAC), 0.3 / 1.02,
                 1e-15, 0.0);
    assert_close(bike_quant_value(&p, BIKE_QUANT_HH), 0.7, 1e-15, 0.0);
    /* The distance from the steer axis (through (w + c, 0), direction
     * (-sin l, -cos l)) along its forward normal (cos l, -sin l). */
    assert_close(bike_quant_value(&p, BIKE_QUANT_UH),
                 (0.9 - 1.02 - 0.08) * cos(l) - (-0.7) * sin(l), 1e-14,
                 0.0);
    assert_close(bike_quant_value(&p, BIKE_QUANT_FORK_OFFSET),
                 (1.02 - 1.02 - 0.08) * cos(l) - (-0.35) * sin(l), 1e-14,
                 0.0);
    assert_close(bike_quant_value(&p, BIKE_QUANT_TOTAL_MASS), 94.0, 1e-15,
                 0.0);
    assert_close(bike_quant_value(&p, BIKE_QUANT_XT),
                 (0.3 * 85.0 + 0.9 * 4.0 + 1.02 * 3.0) / 94.0, 1e-15, 0.0);
    assert_close(bike_quant_value(&p, BIKE_QUANT_ZT),
                 (-0.3 * 2.0 - 0.9 * 85.0 - 0.7 * 4.0 - 0.35 * 3.0) / 94.0,
                 1e-15, 0.0);
    /* The same formula as params.c's (mass_tmpl.h): bit for bit. */
    bike_params_total_com(&p, &xT, &zT);
    assert_true(bike_quant_value(&p, BIKE_QUANT_TOTAL_MASS) ==
                bike_params_total_mass(&p));
    assert_true(bike_quant_value(&p, BIKE_QUANT_XT) == xT);
    assert_true(bike_quant_value(&p, BIKE_QUANT_ZT) == zT);
    /* Undefined: kF of a skate's wheel, the mass centre of nothing. */
    p.rF = 0.0;
    assert_true(isnan(bike_quant_value(&p, BIKE_QUANT_KF)));
    p.mR = p.mB = p.mH = p.mF = 0.0;
    assert_true(isnan(bike_quant_value(&p, BIKE_QUANT_XT)));
    assert_true(isnan(bike_quant_value(&p, -1)));
    assert_true(isnan(bike_quant_value(&p, BIKE_NQUANT)));
}

/* The step of parameter i at p for finite differences. */
static double fd_step(const bike_params *p, size_t i)
{
    double x = fabs(bike_params_get(p, i));
    return FD_REL * ((x > 0.0) ? x : 0.1);
}

/* Every quantity's gradient on random designs: against the complex step
 * along each parameter and against central differences. */
static void test_grad(void **state)
{
    uint64_t seed = 2024u;
    size_t trial, i, checked = 0;
    int q;

    (void)state;
    for (trial = 0; trial < 200; trial++) {
        bike_params p;
        rand_design(&seed, &p);
        assert_int_equal(bike_params_check(&p, NULL), BIKE_OK);
        for (q = 0; q < BIKE_NQUANT; q++) {
            double g[BIKE_NPARAMS], dp[BIKE_NPARAMS] = {0.0};
            double f0 = bike_quant_value(&p, q);
            if (!isfinite(f0)) {
                continue; /* kF of a skate's wheel */
            }
            bike_quant_grad(&p, q, g);
            for (i = 0; i < BIKE_NPARAMS; i++) {
                double h = fd_step(&p, i), fp, fm, fd, cs;
                double xscale = (bike_params_get(&p, i) != 0.0)
                                    ? fabs(bike_params_get(&p, i))
                                    : 0.1;
                bike_params pp = p, pm = p;
                dp[i] = 1.0;
                cs = cimag(bike_quant_cstep(&p, q, dp, CSTEP)) / CSTEP;
                dp[i] = 0.0;
                /* Both to the rounding of the derivative's terms, each
                 * about |f| / |p_i| (a sum that cancels, such as dzT/dmB
                 * = (zB - zT) / mT, keeps their absolute error). */
                assert_close(g[i], cs, CS_RTOL, 1e-15 * fabs(f0) / xscale);
                *bike_params_at(&pp, i) += h;
                *bike_params_at(&pm, i) -= h;
                fp = bike_quant_value(&pp, q);
                fm = bike_quant_value(&pm, q);
                fd = (fp - fm) / (2.0 * h);
                /* Rounding of the difference: ~500 ulps of f over h. */
                assert_close(g[i], fd, FD_RTOL, 1e-13 * fabs(f0) / h);
                checked++;
            }
        }
    }
    printf("quantity gradients: %zu derivatives against the complex step "
           "and finite differences\n",
           checked);
}

/* A random set of n variables: distinct parameters and variable rows in
 * random order. */
static void rand_map(uint64_t *s, size_t n, bike_quant_map *m)
{
    const bike_quant_info *t = bike_quant_table();
    size_t k = 0;

    memset(m, 0, sizeof(*m));
    while (m->n < n) {
        bike_quant_var v;
        size_t j;
        int dup = 0, r = (int)(rng_next(s) % (BIKE_NPARAMS + BIKE_NQUANT));
        v.param = (r < BIKE_NPARAMS) ? r : -1;
        v.quant = (r < BIKE_NPARAMS) ? -1 : r - BIKE_NPARAMS;
        if ((v.quant >= 0) && !t[v.quant].variable) {
            continue;
        }
        for (j = 0; j < m->n; j++) {
            dup |= (m->v[j].param == v.param) && (m->v[j].quant == v.quant);
        }
        if (!dup) {
            m->v[m->n++] = v;
        }
        k++;
        assert_true(k < 10000);
    }
}

/* apply's Jacobian at x against the complex step and central
 * differences of apply, every entry; returns how many. */
static size_t jac_check(const bike_params *b, const bike_quant_map *m,
                        const double x[])
{
    bike_params p;
    bike_quant_jac jac;
    size_t i, j, checked = 0;
    double ra = 0.0;

    /* The rider variables take the rider out of B and put it back: a
     * derivative that is 0 keeps the rounding of those two joins, terms
     * of the size of the masses times the lengths (~ mB + rider [kg m]). */
    for (j = 0; j < m->n; j++) {
        if (m->rider.has && ((m->v[j].quant == BIKE_QUANT_RIDER_MASS) ||
                             (m->v[j].quant == BIKE_QUANT_RIDER_HEIGHT))) {
            ra = 10.0 * (b->mB + m->rider.b.m);
        }
    }
    bike_quant_apply(b, m, x, &p);
    bike_quant_jacobian(b, m, x, &jac);
    assert_int_equal(jac.nvars, m->n);
    for (j = 0; j < m->n; j++) {
        double complex pc[BIKE_NPARAMS];
        double xs = (fabs(x[j]) > 0.0) ? fabs(x[j]) : 0.1;
        double h = FD_REL * xs;
        double xp[BIKE_QUANT_MAX_VARS], xm[BIKE_QUANT_MAX_VARS];
        bike_params pp, pm;
        /* Smooth everywhere (no jumps). */
        assert_true(jac.ok[j]);
        bike_quant_apply_cstep(b, m, x, j, CSTEP, pc);
        memcpy(xp, x, m->n * sizeof(double));
        memcpy(xm, x, m->n * sizeof(double));
        xp[j] += h;
        xm[j] -= h;
        bike_quant_apply(b, m, xp, &pp);
        bike_quant_apply(b, m, xm, &pm);
        for (i = 0; i < BIKE_NPARAMS; i++) {
            double fd = (bike_params_get(&pp, i) - bike_params_get(&pm, i)) /
                        (2.0 * h);
            double scale = fabs(bike_params_get(&p, i)) + 1e-3;
            /* The complex step's value part is apply's (csin, ccos and
             * ctan round their real parts their own way). */
            assert_close(creal(pc[i]), bike_params_get(&p, i), 1e-15,
                         1e-40 + 1e-17 * ra);
            assert_close(jac.J[i][j], cimag(pc[i]) / CSTEP, CS_RTOL,
                         1e-15 * (scale + ra) / xs);
            assert_close(jac.J[i][j], fd, FD_RTOL, 1e-13 * scale / h);
            checked++;
        }
    }
    return checked;
}

/* The Jacobian of apply on random designs and variable sets, at the
 * design's own values and near them: against the complex step and
 * central differences of apply. */
static void test_jacobian(void **state)
{
    uint64_t seed = 77u;
    size_t trial, j, checked = 0;

    (void)state;
    for (trial = 0; trial < 300; trial++) {
        bike_params b;
        bike_quant_map m = {0};
        double x[BIKE_QUANT_MAX_VARS];
        rand_design(&seed, &b);
        rand_map(&seed, 1 + (size_t)(rng_next(&seed) % 20), &m);
        if (trial % 3 != 2) {
            /* A rider in B: part of its mass and inertia, near its
             * centre (the rider variables read it). */
            double f = rng_unif(&seed, 0.3, 0.9);
            m.rider.has = 1;
            m.rider.b.m = f * b.mB;
            m.rider.b.x = b.xB + rng_unif(&seed, -0.05, 0.05);
            m.rider.b.z = b.zB + rng_unif(&seed, -0.05, 0.05);
            m.rider.b.Ixx = f * b.IBxx;
            m.rider.b.Iyy = f * b.IByy;
            m.rider.b.Izz = f * b.IBzz;
            m.rider.b.Ixz = f * b.IBxz;
            m.rider.has_height = (trial % 3 == 0);
            m.rider.height = rng_unif(&seed, 1.0, 1.9);
            m.rider.ox = 0.4 * b.w;
            m.rider.oz = -0.3;
        }
        /* Half of the points are the base design's values, half near
         * them. */
        bike_quant_read(&b, &m, x);
        for (j = 0; (j < m.n) && (trial % 2 == 1); j++) {
            x[j] *= rng_unif(&seed, 0.8, 1.2);
            if ((m.v[j].quant == BIKE_QUANT_LOAD_MASS) ||
                (m.v[j].quant == BIKE_QUANT_FLOAD_MASS)) {
                x[j] = rng_unif(&seed, 0.0, 30.0); /* read as 0 */
            }
        }
        for (j = 0; j < m.n; j++) {
            if (!isfinite(x[j])) {
                x[j] = 0.7;
            }
        }
        checked += jac_check(&b, &m, x);
    }
    printf("apply's Jacobian: %zu entries against the complex step and "
           "finite differences\n",
           checked);
}

/* apply(read(p)) = p: every variable set read from a design gives the
 * design back (to rounding: kF's product, uH's trigonometry), on designs
 * whose wheels are planar (IFxx = IFyy / 2, IRxx = IRyy / 2: kF and kR
 * set the radial inertia so). */
static void test_roundtrip(void **state)
{
    uint64_t seed = 5u;
    size_t trial, i;

    (void)state;
    for (trial = 0; trial < 500; trial++) {
        bike_params b, p;
        bike_quant_map m = {0};
        double x[BIKE_QUANT_MAX_VARS];
        size_t j;
        int defined = 1;
        rand_design(&seed, &b);
        b.IFxx = 0.5 * b.IFyy;
        b.IRxx = 0.5 * b.IRyy;
        rand_map(&seed, 1 + (size_t)(rng_next(&seed) % 25), &m);
        bike_quant_read(&b, &m, x);
        for (j = 0; j < m.n; j++) {
            defined &= isfinite(x[j]);
        }
        if (!defined) {
            continue; /* kF of a skate's wheel */
        }
        bike_quant_apply(&b, &m, x, &p);
        for (i = 0; i < BIKE_NPARAMS; i++) {
            assert_close(bike_params_get(&p, i), bike_params_get(&b, i),
                         4e-15, 1e-15);
        }
        /* With parameters alone the design is the same bit for bit. */
        {
            bike_quant_map mp = {0};
            mp.n = 0;
            for (j = 0; j < m.n; j++) {
                if (m.v[j].param >= 0) {
                    mp.v[mp.n++] = m.v[j];
                }
            }
            bike_quant_read(&b, &mp, x);
            bike_quant_apply(&b, &mp, x, &p);
            assert_memory_equal(&p, &b, sizeof(p));
        }
    }
}

static bike_quant_var var_of(const char *name)
{
    bike_quant_var v;
    assert_int_equal(bike_quant_var_resolve(name, &v, NULL), BIKE_OK);
    return v;
}

/* Each variable's rule on the benchmark. */
static void test_rules(void **state)
{
    bike_params b, p;
    bike_quant_map m = {0};
    bike_quant_jac jac;
    double x[4], l;

    (void)state;
    bike_params_benchmark(&b);
    /* kF with mF and rF: IFyy = kF mF rF^2, IFxx = IFyy / 2. */
    m.n = 3;
    m.v[0] = var_of("kF");
    m.v[1] = var_of("mF");
    m.v[2] = var_of("rF");
    x[0] = 0.75;
    x[1] = 2.5;
    x[2] = 0.3;
    bike_quant_apply(&b, &m, x, &p);
    assert_close(p.IFyy, 0.75 * 2.5 * 0.3 * 0.3, 1e-15, 0.0);
    assert_close(p.IFxx, 0.5 * p.IFyy, 0.0, 0.0);
    assert_close(bike_quant_value(&p, BIKE_QUANT_KF), 0.75, 1e-15, 0.0);
    /* mH alone: the front inertias scale with it. */
    m.n = 1;
    m.v[0] = var_of("mH");
    x[0] = 6.0;
    bike_quant_apply(&b, &m, x, &p);
    assert_close(p.IHxx, b.IHxx * 1.5, 1e-15, 0.0);
    assert_close(p.IHyy, b.IHyy * 1.5, 1e-15, 0.0);
    assert_close(p.IHzz, b.IHzz * 1.5, 1e-15, 0.0);
    assert_close(p.IHxz, b.IHxz * 1.5, 1e-15, 1e-300);
    /* xB_frac with w: xB = xB_frac w. */
    m.n = 2;
    m.v[0] = var_of("xB_frac");
    m.v[1] = var_of("w");
    x[0] = 0.4;
    x[1] = 1.1;
    bike_quant_apply(&b, &m, x, &p);
    assert_close(p.xB, 0.44, 1e-15, 0.0);
    /* uH with lambda: H's mass centre uH ahead of the new axis, at the
     * base's height; the distance measured by projection. */
    m.n = 2;
    m.v[0] = var_of("uH");
    m.v[1] = var_of("lambda");
    x[0] = 0.05;
    x[1] = l = 0.3;
    bike_quant_apply(&b, &m, x, &p);
    assert_close(p.zH, b.zH, 0.0, 0.0);
    assert_close((p.xH - p.w - p.c) * cos(l) - p.zH * sin(l), 0.05, 1e-14,
                 0.0);
    /* hH alone: the base's uH at the new height. */
    m.n = 1;
    m.v[0] = var_of("hH");
    x[0] = 0.9;
    bike_quant_apply(&b, &m, x, &p);
    assert_close(p.zH, -0.9, 0.0, 0.0);
    assert_close(bike_quant_value(&p, BIKE_QUANT_UH),
                 bike_quant_value(&b, BIKE_QUANT_UH), 1e-13, 0.0);
    /* mH and IHxx: IHxx is the variable's, the other three follow mH;
     * smooth everywhere. */
    m.n = 2;
    m.v[0] = var_of("mH");
    m.v[1] = var_of("IHxx");
    x[0] = 5.0;
    x[1] = 0.02;
    bike_quant_apply(&b, &m, x, &p);
    assert_close(p.IHxx, 0.02, 0.0, 0.0);
    assert_close(p.IHzz, b.IHzz * 1.25, 1e-15, 0.0);
    bike_quant_jacobian(&b, &m, x, &jac);
    assert_true(jac.ok[0] && jac.ok[1]);
    assert_true(jac.J[P("IHxx")][0] == 0.0);
    assert_true(jac.J[P("IHxx")][1] == 1.0);
    assert_close(jac.J[P("IHzz")][0], b.IHzz / b.mH, 1e-15, 0.0);
}

/* The x-z block of H's inertia along the unit vector (ex, ez). */
static double along(const bike_params *p, double ex, double ez)
{
    return p->IHxx * ex * ex + 2.0 * p->IHxz * ex * ez + p->IHzz * ez * ez;
}

/* Masses and radii: the inertias follow with the radii of gyration held
 * (a wheel's in proportion to its radius); mass centres moved leave them
 * alone; an inertia that is a variable keeps its value. */
static void test_inertia_follows(void **state)
{
    static const char *const MOVES[] = {"w", "xB", "zB", "xH", "zH",
                                        "xB_frac", "uH", "hH"};
    bike_params b, p;
    bike_quant_map m = {0};
    double x[4];
    size_t i, k;

    (void)state;
    bike_params_benchmark(&b);
    /* mB 21 kg (of 85): every B inertia over mB as the base's. */
    m.n = 1;
    m.v[0] = var_of("mB");
    x[0] = 21.0;
    bike_quant_apply(&b, &m, x, &p);
    assert_close(p.IBxx / p.mB, b.IBxx / b.mB, 1e-15, 0.0);
    assert_close(p.IByy / p.mB, b.IByy / b.mB, 1e-15, 0.0);
    assert_close(p.IBzz / p.mB, b.IBzz / b.mB, 1e-15, 0.0);
    assert_close(p.IBxz / p.mB, b.IBxz / b.mB, 1e-15, 0.0);
    /* rR alone, 0.24 m (a kid's bicycle's wheel): I / (m r^2) held. */
    m.n = 1;
    m.v[0] = var_of("rR");
    x[0] = 0.24;
    bike_quant_apply(&b, &m, x, &p);
    assert_close(bike_quant_value(&p, BIKE_QUANT_KR),
                 bike_quant_value(&b, BIKE_QUANT_KR), 1e-15, 0.0);
    assert_close(p.IRxx / (p.mR * 0.24 * 0.24), b.IRxx / (2.0 * 0.3 * 0.3),
                 1e-15, 0.0);
    /* rR 0.2 m and mR 1.5 kg: I / (m r^2) of both inertias held. */
    m.n = 2;
    m.v[0] = var_of("rR");
    m.v[1] = var_of("mR");
    x[0] = 0.2;
    x[1] = 1.5;
    bike_quant_apply(&b, &m, x, &p);
    assert_close(bike_quant_value(&p, BIKE_QUANT_KR),
                 bike_quant_value(&b, BIKE_QUANT_KR), 1e-15, 0.0);
    assert_close(p.IRxx / (1.5 * 0.2 * 0.2), b.IRxx / (2.0 * 0.3 * 0.3),
                 1e-15, 0.0);
    /* ... unless kR is a variable: kR sets the wheel (planar). */
    m.n = 3;
    m.v[2] = var_of("kR");
    x[2] = 0.8;
    bike_quant_apply(&b, &m, x, &p);
    assert_close(p.IRyy, 0.8 * 1.5 * 0.2 * 0.2, 1e-15, 0.0);
    assert_close(p.IRxx, 0.5 * p.IRyy, 1e-15, 0.0);
    /* ... or the inertia itself: IFyy keeps its value, IFxx follows. */
    m.n = 2;
    m.v[0] = var_of("rF");
    m.v[1] = var_of("IFyy");
    x[0] = 0.25;
    x[1] = 0.2;
    bike_quant_apply(&b, &m, x, &p);
    assert_close(p.IFyy, 0.2, 0.0, 0.0);
    assert_close(p.IFxx, b.IFxx * (0.25 / 0.35) * (0.25 / 0.35), 1e-15,
                 0.0);
    /* A skate's wheel (rF = 0) given a radius: its inertia follows the
     * mass alone, its spin inertia stays 0. */
    p = b;
    p.rF = 0.0;
    p.IFyy = 0.0;
    m.n = 2;
    m.v[0] = var_of("rF");
    m.v[1] = var_of("mF");
    x[0] = 0.3;
    x[1] = 6.0;
    {
        bike_params skate = p;
        bike_quant_apply(&skate, &m, x, &p);
        assert_close(p.IFxx, 2.0 * skate.IFxx, 1e-15, 0.0);
        assert_true(p.IFyy == 0.0);
    }
    /* mH: the front frame's four inertias follow. */
    m.n = 1;
    m.v[0] = var_of("mH");
    x[0] = 2.5;
    bike_quant_apply(&b, &m, x, &p);
    assert_close(p.IHxx / p.mH, b.IHxx / b.mH, 1e-15, 0.0);
    assert_close(p.IHzz / p.mH, b.IHzz / b.mH, 1e-15, 0.0);
    assert_close(p.IHxz / p.mH, b.IHxz / b.mH, 1e-15, 0.0);
    /* Moving a mass centre changes no inertia, bit for bit. */
    for (k = 0; k < sizeof(MOVES) / sizeof(MOVES[0]); k++) {
        m.n = 1;
        m.v[0] = var_of(MOVES[k]);
        bike_quant_read(&b, &m, x);
        x[0] *= 1.1;
        bike_quant_apply(&b, &m, x, &p);
        for (i = (size_t)P("IRxx"); i < BIKE_NPARAMS; i++) {
            assert_true(bike_params_get(&p, i) == bike_params_get(&b, i));
        }
    }
}

/* head_angle and fork_offset: a builder's new head tube and fork. */
static void test_builders(void **state)
{
    bike_params b, p;
    bike_quant_map m = {0};
    double x[2], l, l0, d0, d1, s0, s1, f0;
    bike_err err;

    (void)state;
    bike_params_benchmark(&b);
    l0 = b.lambda;
    f0 = bike_quant_value(&b, BIKE_QUANT_FORK_OFFSET);
    /* head_angle 68 deg (the benchmark: 72): lambda 22 deg, the fork's
     * offset held, H turned about the front axle with the axis. */
    m.n = 1;
    m.v[0] = var_of("head_angle");
    x[0] = 68.0 * BIKE_PI / 180.0;
    bike_quant_apply(&b, &m, x, &p);
    l = 22.0 * BIKE_PI / 180.0;
    assert_close(p.lambda, l, 1e-15, 0.0);
    assert_close(bike_quant_value(&p, BIKE_QUANT_HEAD_ANGLE), x[0], 1e-15,
                 0.0);
    assert_close(bike_quant_value(&p, BIKE_QUANT_FORK_OFFSET), f0, 1e-14,
                 0.0);
    assert_close(p.c, (b.rF * sin(l) - f0) / cos(l), 1e-14, 0.0);
    assert_close(bike_quant_value(&p, BIKE_QUANT_UH),
                 bike_quant_value(&b, BIKE_QUANT_UH), 1e-13, 0.0);
    /* H's distance from the axle and along the axis are held. */
    d0 = hypot(b.xH - b.w, b.zH + b.rF);
    d1 = hypot(p.xH - p.w, p.zH + p.rF);
    assert_close(d1, d0, 1e-15, 0.0);
    s0 = -(b.xH - b.w) * sin(l0) - (b.zH + b.rF) * cos(l0);
    s1 = -(p.xH - p.w) * sin(l) - (p.zH + p.rF) * cos(l);
    assert_close(s1, s0, 1e-14, 0.0);
    /* The inertia turns with it: its moments along the steer axis and
     * across it, its principal moments (trace, determinant) and IHyy are
     * held. */
    assert_close(along(&p, -sin(l), -cos(l)), along(&b, -sin(l0), -cos(l0)),
                 1e-14, 0.0);
    assert_close(along(&p, cos(l), -sin(l)), along(&b, cos(l0), -sin(l0)),
                 1e-14, 0.0);
    assert_close(p.IHxx + p.IHzz, b.IHxx + b.IHzz, 1e-15, 0.0);
    assert_close(p.IHxx * p.IHzz - p.IHxz * p.IHxz,
                 b.IHxx * b.IHzz - b.IHxz * b.IHxz, 1e-14, 0.0);
    assert_true(p.IHyy == b.IHyy);
    assert_true(fabs(p.IHxz - b.IHxz) > 1e-3); /* it did turn */
    assert_int_equal(bike_params_check(&p, &err), BIKE_OK);
    /* fork_offset 60 mm: the trail follows, H keeps its place relative
     * to the steer axis (uH, hH). */
    m.n = 1;
    m.v[0] = var_of("fork_offset");
    x[0] = 0.06;
    bike_quant_apply(&b, &m, x, &p);
    assert_close(bike_quant_value(&p, BIKE_QUANT_FORK_OFFSET), 0.06, 1e-14,
                 0.0);
    assert_true((p.lambda == b.lambda) && (p.rF == b.rF) && (p.w == b.w));
    assert_close(bike_quant_value(&p, BIKE_QUANT_UH),
                 bike_quant_value(&b, BIKE_QUANT_UH), 1e-13, 0.0);
    assert_close(p.zH, b.zH, 1e-15, 0.0);
    assert_close(p.xH - b.xH, p.c - b.c, 1e-13, 0.0);
    /* Both: the head angle's, then the offset's. */
    m.n = 2;
    m.v[0] = var_of("fork_offset");
    m.v[1] = var_of("head_angle");
    x[0] = 0.06;
    x[1] = 68.0 * BIKE_PI / 180.0;
    bike_quant_apply(&b, &m, x, &p);
    assert_close(p.lambda, l, 1e-15, 0.0);
    assert_close(bike_quant_value(&p, BIKE_QUANT_FORK_OFFSET), 0.06, 1e-14,
                 0.0);
    assert_close(bike_quant_value(&p, BIKE_QUANT_UH),
                 bike_quant_value(&b, BIKE_QUANT_UH), 1e-13, 0.0);
}

/* B of p as a body. */
static bike_body body_B(const bike_params *p)
{
    bike_body r;
    r.m = p->mB;
    r.x = p->xB;
    r.z = p->zB;
    r.Ixx = p->IBxx;
    r.Iyy = p->IByy;
    r.Izz = p->IBzz;
    r.Ixz = p->IBxz;
    return r;
}

/* p is b but for the parameters of one body, 'B' (mB, xB, zB and the
 * IB* inertias) or 'H': those bit for bit. */
static void only_body_changed(const bike_params *p, const bike_params *b,
                              char body)
{
    const char m[3] = {'m', body, '\0'}, x[3] = {'x', body, '\0'},
               z[3] = {'z', body, '\0'};
    size_t i;

    for (i = 0; i < BIKE_NPARAMS; i++) {
        const char *n = bike_params_table()[i].name;
        if ((n[0] != 'I' || n[1] != body) && strcmp(n, m) && strcmp(n, x) &&
            strcmp(n, z)) {
            assert_true(bike_params_get(p, i) == bike_params_get(b, i));
        }
    }
}

/* The box load of bike_quant.h: mass m centred at (x, z). */
static bike_body box_load(double m, double x, double z)
{
    const double a = BIKE_QUANT_LOAD_LX, b = BIKE_QUANT_LOAD_LY,
                 h = BIKE_QUANT_LOAD_LZ;
    bike_body r;
    r.m = m;
    r.x = x;
    r.z = z;
    r.Ixx = m * (b * b + h * h) / 12.0;
    r.Iyy = m * (a * a + h * h) / 12.0;
    r.Izz = m * (a * a + b * b) / 12.0;
    r.Ixz = 0.0;
    return r;
}

/* A load added to B: the base's B joined with the box by
 * bike_body_combine (measure.c: a second implementation of the
 * parallel-axis theorem) bit for bit, every other parameter the base's;
 * the total mass centre as the load moves it (mass_tmpl.h, a third
 * formula); the load at B's centre without load_x and load_z; read: 0 and
 * B's centre; on top of mB and xB_frac; the Jacobian against the complex
 * step and central differences at masses 0 and 7.5 kg. */
static void test_load(void **state)
{
    bike_params b, p;
    bike_quant_map m = {0};
    bike_quant_jac jac;
    bike_body bb, lb, ab;
    double x[5], r[3], xT0, zT0, xT, zT;
    size_t i, checked = 0;

    (void)state;
    bike_params_benchmark(&b);
    m.n = 3;
    m.v[0] = var_of("load_mass");
    m.v[1] = var_of("load_x");
    m.v[2] = var_of("load_z");
    bike_quant_read(&b, &m, r);
    assert_true(r[0] == 0.0);
    assert_true(r[1] == b.xB);
    assert_true(r[2] == b.zB);
    x[0] = 7.5;
    x[1] = 0.1; /* a rack behind the saddle */
    x[2] = -0.8;
    bike_quant_apply(&b, &m, x, &p);
    bb = body_B(&b);
    lb = box_load(7.5, 0.1, -0.8);
    bike_body_combine(&bb, &lb, &ab);
    assert_true(p.mB == ab.m);
    assert_true(p.xB == ab.x);
    assert_true(p.zB == ab.z);
    assert_true(p.IBxx == ab.Ixx);
    assert_true(p.IByy == ab.Iyy);
    assert_true(p.IBzz == ab.Izz);
    assert_true(p.IBxz == ab.Ixz);
    assert_close(p.mB, 92.5, 1e-15, 0.0);
    /* Only B changes. */
    only_body_changed(&p, &b, 'B');
    bike_params_total_com(&b, &xT0, &zT0);
    bike_params_total_com(&p, &xT, &zT);
    assert_close(xT, (94.0 * xT0 + 7.5 * 0.1) / 101.5, 1e-15, 0.0);
    assert_close(zT, (94.0 * zT0 + 7.5 * -0.8) / 101.5, 1e-15, 0.0);
    checked += jac_check(&b, &m, x);
    bike_quant_jacobian(&b, &m, x, &jac);
    assert_close(jac.J[P("mB")][0], 1.0, 0.0, 0.0);
    /* dxB/dm = (x - xB) / (mB + m), dxB/dx = m / (mB + m). */
    assert_close(jac.J[P("xB")][0], (0.1 - p.xB) / 92.5, 1e-14, 0.0);
    assert_close(jac.J[P("xB")][1], 7.5 / 92.5, 1e-15, 0.0);
    /* Without a mass the load adds nothing; its place has no effect. */
    x[0] = 0.0;
    checked += jac_check(&b, &m, x);
    bike_quant_apply(&b, &m, x, &p);
    for (i = 0; i < BIKE_NPARAMS; i++) {
        assert_close(bike_params_get(&p, i), bike_params_get(&b, i), 1e-15,
                     1e-300);
    }
    /* load_mass alone: at B's mass centre, B's inertia gains the box's. */
    m.n = 1;
    x[0] = 20.0;
    bike_quant_apply(&b, &m, x, &p);
    assert_close(p.xB, b.xB, 1e-15, 0.0);
    assert_close(p.zB, b.zB, 1e-15, 0.0);
    assert_close(p.IBxx, b.IBxx + 20.0 * (0.09 + 0.04) / 12.0, 1e-15, 0.0);
    assert_close(p.IByy, b.IByy + 20.0 * (0.09 + 0.04) / 12.0, 1e-15, 0.0);
    assert_close(p.IBzz, b.IBzz + 20.0 * (0.09 + 0.09) / 12.0, 1e-15, 0.0);
    assert_close(p.IBxz, b.IBxz, 1e-15, 0.0);
    checked += jac_check(&b, &m, x);
    /* On top of mB (its inertias scaled first) and xB_frac: the load joins
     * B as those left it. */
    m.n = 4;
    m.v[0] = var_of("mB");
    m.v[1] = var_of("load_mass");
    m.v[2] = var_of("xB_frac");
    m.v[3] = var_of("load_z");
    x[0] = 60.0;
    x[1] = 12.0;
    x[2] = 0.25;
    x[3] = -1.1;
    bike_quant_apply(&b, &m, x, &p);
    bb = body_B(&b);
    bb.m = 60.0;
    bb.x = 0.25 * b.w;
    bb.Ixx = b.IBxx * (60.0 / 85.0);
    bb.Iyy = b.IByy * (60.0 / 85.0);
    bb.Izz = b.IBzz * (60.0 / 85.0);
    bb.Ixz = b.IBxz * (60.0 / 85.0);
    lb = box_load(12.0, 0.25 * b.w, -1.1);
    bike_body_combine(&bb, &lb, &ab);
    assert_close(p.mB, ab.m, 1e-15, 0.0);
    assert_close(p.xB, ab.x, 1e-15, 0.0);
    assert_close(p.zB, ab.z, 1e-15, 0.0);
    assert_close(p.IBxx, ab.Ixx, 1e-15, 0.0);
    assert_close(p.IByy, ab.Iyy, 1e-15, 0.0);
    assert_close(p.IBzz, ab.Izz, 1e-15, 0.0);
    assert_close(p.IBxz, ab.Ixz, 1e-15, 0.0);
    checked += jac_check(&b, &m, x);
    assert_true(strstr(bike_quant_var_follows(&m.v[1]), "added on top") !=
                NULL);
    printf("the load: %zu Jacobian entries against the complex step and "
           "finite differences\n",
           checked);
}

/* H of p as a body. */
static bike_body body_H(const bike_params *p)
{
    bike_body r;
    r.m = p->mH;
    r.x = p->xH;
    r.z = p->zH;
    r.Ixx = p->IHxx;
    r.Iyy = p->IHyy;
    r.Izz = p->IHzz;
    r.Ixz = p->IHxz;
    return r;
}

/* A load added to H (a basket): the base's H joined with the box by
 * bike_body_combine bit for bit, everything else the base's; H's load at
 * H's centre without a place; after head_angle turned H, the load joins
 * the turned frame in the benchmark axes; both loads at once; read: 0 and
 * H's centre; below 0 refused; the Jacobian against the complex step and
 * central differences. */
/* The rider of BicycleParameters' Jason placed on its Browser by
 * `bikedesign import --rider` (designs/measured/browser.json: the
 * "rider" and, for the bottom bracket, "fit" and rR), and the Browser's
 * own rear frame there (BicycleParameters' Browser, measured by Moore
 * 2012). */
static const bike_body JASON = {83.50000000000001, 0.3136680242181181,
                                -1.103642213389421, 10.77724951284038,
                                11.037811295947881, 2.2298594191336525,
                                -1.8167733634548908};
static const bike_body BROWSER_B = {9.86,         0.275951285677,
                                    -0.537842424305, 0.52962890621,
                                    1.3163960125, 0.756786895402,
                                    -0.116285607878};
static const double JASON_HEIGHT = 1.731; /* Lj5L + Ls5L + Ls8L [m] */

static void jason_rider(double rR, bike_quant_rider *r)
{
    const double hbb = 0.295, lcs = 0.46;

    memset(r, 0, sizeof(*r));
    r->has = 1;
    r->b = JASON;
    r->has_height = 1;
    r->height = JASON_HEIGHT;
    r->ox = sqrt(lcs * lcs - (rR - hbb) * (rR - hbb));
    r->oz = -hbb;
}

static void set_B(bike_params *p, const bike_body *b)
{
    p->mB = b->m;
    p->xB = b->x;
    p->zB = b->z;
    p->IBxx = b->Ixx;
    p->IByy = b->Iyy;
    p->IBzz = b->Izz;
    p->IBxz = b->Ixz;
}

/* rider_mass and rider_height: the design's B is the Browser's frame
 * joined with Jason (bike_body_combine); with the rider scaled by hand
 * here (mass 70 kg, every length x 1.85 / 1.731 about the bottom
 * bracket, inertia x (70 / 83.5) (1.85 / 1.731)^2) and joined to the
 * frame by bike_body_combine, B must come out the same (the mapping takes
 * the rider out of B and puts the scaled one in); nothing but B moves;
 * the base's values give the base back; without a rider in the map the
 * variables change nothing; the Jacobian against the complex step and
 * differences; bike_quant_rider_at says the same rider. */
static void test_rider(void **state)
{
    bike_params b, p, q;
    bike_quant_map m = {0};
    bike_quant_rider rr;
    bike_body ab, sr, eb;
    double x[2], r[2], sm, sh, fm, fh;
    size_t i;

    (void)state;
    bike_params_benchmark(&b);
    bike_body_combine(&BROWSER_B, &JASON, &ab);
    set_B(&b, &ab);
    memset(&m, 0, sizeof(m));
    m.n = 2;
    m.v[0] = var_of("rider_mass");
    m.v[1] = var_of("rider_height");
    /* No rider: nothing to read, nothing moves. */
    bike_quant_read(&b, &m, r);
    assert_true(isnan(r[0]) && isnan(r[1]));
    x[0] = 70.0;
    x[1] = 1.85;
    bike_quant_apply(&b, &m, x, &p);
    assert_memory_equal(&p, &b, sizeof(p));

    jason_rider(b.rR, &m.rider);
    bike_quant_read(&b, &m, r);
    assert_true(r[0] == JASON.m);
    assert_true(r[1] == JASON_HEIGHT);
    /* The base's own values: the base, to rounding. */
    bike_quant_apply(&b, &m, r, &p);
    for (i = 0; i < BIKE_NPARAMS; i++) {
        assert_close(bike_params_get(&p, i), bike_params_get(&b, i), 1e-13,
                     1e-14);
    }
    bike_quant_apply(&b, &m, x, &p);
    fm = 70.0 / JASON.m;
    fh = 1.85 / JASON_HEIGHT;
    sr.m = 70.0;
    sr.x = m.rider.ox + fh * (JASON.x - m.rider.ox);
    sr.z = m.rider.oz + fh * (JASON.z - m.rider.oz);
    sr.Ixx = fm * fh * fh * JASON.Ixx;
    sr.Iyy = fm * fh * fh * JASON.Iyy;
    sr.Izz = fm * fh * fh * JASON.Izz;
    sr.Ixz = fm * fh * fh * JASON.Ixz;
    bike_body_combine(&BROWSER_B, &sr, &eb);
    print_message("rider 70 kg, 1.85 m: mB %.6g xB %.6g zB %.6g IBxx %.6g "
                  "(Jason: %.6g %.6g %.6g %.6g)\n",
                  p.mB, p.xB, p.zB, p.IBxx, b.mB, b.xB, b.zB, b.IBxx);
    assert_close(p.mB, eb.m, 1e-14, 0.0);
    assert_close(p.xB, eb.x, 1e-13, 0.0);
    assert_close(p.zB, eb.z, 1e-13, 0.0);
    assert_close(p.IBxx, eb.Ixx, 1e-12, 0.0);
    assert_close(p.IByy, eb.Iyy, 1e-12, 0.0);
    assert_close(p.IBzz, eb.Izz, 1e-12, 0.0);
    assert_close(p.IBxz, eb.Ixz, 1e-12, 0.0);
    /* The rider grew: B's centre rose (z more negative). */
    assert_true(p.zB < b.zB);
    only_body_changed(&p, &b, 'B');
    bike_quant_rider_at(&m, x, &rr, &sm, &sh);
    assert_true(sm == fm && sh == fh);
    assert_close(rr.b.m, sr.m, 1e-15, 0.0);
    assert_close(rr.b.x, sr.x, 1e-15, 0.0);
    assert_close(rr.b.z, sr.z, 1e-15, 0.0);
    assert_close(rr.b.Ixx, sr.Ixx, 1e-15, 0.0);
    assert_close(rr.b.Ixz, sr.Ixz, 1e-15, 0.0);
    assert_close(rr.height, 1.85, 1e-15, 0.0);
    (void)jac_check(&b, &m, x);
    /* The mass alone: the centre stays, B = frame + rider of 95 kg. */
    m.n = 1;
    x[0] = 95.0;
    bike_quant_apply(&b, &m, x, &q);
    sr = JASON;
    sr.m = 95.0;
    sr.Ixx *= 95.0 / JASON.m;
    sr.Iyy *= 95.0 / JASON.m;
    sr.Izz *= 95.0 / JASON.m;
    sr.Ixz *= 95.0 / JASON.m;
    bike_body_combine(&BROWSER_B, &sr, &eb);
    assert_close(q.mB, eb.m, 1e-14, 0.0);
    assert_close(q.xB, eb.x, 1e-13, 0.0);
    assert_close(q.zB, eb.z, 1e-13, 0.0);
    assert_close(q.IBxx, eb.Ixx, 1e-12, 0.0);
    assert_close(q.IBxz, eb.Ixz, 1e-12, 0.0);
    (void)jac_check(&b, &m, x);
    /* A rider's mass and height are more than 0. */
    assert_int_equal(bike_quant_var_check(&m.v[0], 0.0, NULL), BIKE_EINVAL);
    {
        bike_quant_var h = var_of("rider_height");
        assert_int_equal(bike_quant_var_check(&h, -1.0, NULL), BIKE_EINVAL);
        assert_int_equal(bike_quant_var_check(&h, 1.7, NULL), BIKE_OK);
    }
}

static void test_front_load(void **state)
{
    bike_params b, p, t;
    bike_quant_map m = {0};
    bike_body hb, lb, ab;
    bike_err err;
    double x[6], r[3];
    size_t i, checked = 0;

    (void)state;
    bike_params_benchmark(&b);
    m.n = 3;
    m.v[0] = var_of("front_load_mass");
    m.v[1] = var_of("front_load_x");
    m.v[2] = var_of("front_load_z");
    bike_quant_read(&b, &m, r);
    assert_true((r[0] == 0.0) && (r[1] == b.xH) && (r[2] == b.zH));
    x[0] = 5.0;
    x[1] = 1.1; /* a basket over the front wheel */
    x[2] = -0.9;
    bike_quant_apply(&b, &m, x, &p);
    hb = body_H(&b);
    lb = box_load(5.0, 1.1, -0.9);
    bike_body_combine(&hb, &lb, &ab);
    assert_true(p.mH == ab.m);
    assert_true(p.xH == ab.x);
    assert_true(p.zH == ab.z);
    assert_true(p.IHxx == ab.Ixx);
    assert_true(p.IHyy == ab.Iyy);
    assert_true(p.IHzz == ab.Izz);
    assert_true(p.IHxz == ab.Ixz);
    assert_close(p.mH, 9.0, 1e-15, 0.0);
    only_body_changed(&p, &b, 'H');
    checked += jac_check(&b, &m, x);
    x[0] = 0.0;
    checked += jac_check(&b, &m, x);
    /* Without a place: at H's centre, H's inertia gains the box's. */
    m.n = 1;
    x[0] = 2.0;
    bike_quant_apply(&b, &m, x, &p);
    assert_close(p.xH, b.xH, 1e-15, 0.0);
    assert_close(p.zH, b.zH, 1e-15, 0.0);
    assert_close(p.IHxx, b.IHxx + 2.0 * (0.09 + 0.04) / 12.0, 1e-15, 0.0);
    assert_close(p.IHzz, b.IHzz + 2.0 * (0.09 + 0.09) / 12.0, 1e-15, 0.0);
    assert_close(p.IHxz, b.IHxz, 1e-15, 0.0);
    /* After head_angle: joined to the turned H (apply with head_angle
     * alone gives it), in the benchmark axes; with the rear load too. */
    m.n = 1;
    m.v[0] = var_of("head_angle");
    x[0] = 1.2;
    bike_quant_apply(&b, &m, x, &t);
    m.n = 5;
    m.v[1] = var_of("front_load_mass");
    m.v[2] = var_of("front_load_z");
    m.v[3] = var_of("load_mass");
    m.v[4] = var_of("load_x");
    x[1] = 3.0;
    x[2] = -1.0;
    x[3] = 10.0;
    x[4] = 0.0;
    bike_quant_apply(&b, &m, x, &p);
    hb = body_H(&t);
    lb = box_load(3.0, t.xH, -1.0);
    bike_body_combine(&hb, &lb, &ab);
    assert_true((p.mH == ab.m) && (p.xH == ab.x) && (p.zH == ab.z));
    assert_true((p.IHxx == ab.Ixx) && (p.IHyy == ab.Iyy));
    assert_true((p.IHzz == ab.Izz) && (p.IHxz == ab.Ixz));
    hb = body_B(&b);
    lb = box_load(10.0, 0.0, b.zB);
    bike_body_combine(&hb, &lb, &ab);
    assert_true((p.mB == ab.m) && (p.xB == ab.x) && (p.zB == ab.z));
    assert_true((p.IBxx == ab.Ixx) && (p.IByy == ab.Iyy));
    assert_true((p.IBzz == ab.Izz) && (p.IBxz == ab.Ixz));
    for (i = 0; i < 5; i++) { /* w c lambda g rR */
        assert_true(bike_params_get(&p, i) == bike_params_get(&t, i));
    }
    checked += jac_check(&b, &m, x);
    assert_int_equal(bike_quant_var_check(&m.v[1], -0.5, &err),
                     BIKE_EINVAL);
    assert_string_equal(err.msg, "an added load's mass is at least 0 kg "
                                 "(got -0.5)");
    assert_int_equal(bike_quant_var_check(&m.v[3], -0.5, NULL),
                     BIKE_EINVAL);
    assert_int_equal(bike_quant_var_check(&m.v[1], 0.0, NULL), BIKE_OK);
    assert_int_equal(bike_quant_var_check(&m.v[4], -0.5, NULL), BIKE_OK);
    printf("the front load: %zu Jacobian entries against the complex step "
           "and finite differences\n",
           checked);
}

int main(void)
{
    const struct CMUnitTest tests[] = {
        cmocka_unit_test(test_table),
        cmocka_unit_test(test_benchmark_values),
        cmocka_unit_test(test_grad),
        cmocka_unit_test(test_jacobian),
        cmocka_unit_test(test_roundtrip),
        cmocka_unit_test(test_rules),
        cmocka_unit_test(test_inertia_follows),
        cmocka_unit_test(test_builders),
        cmocka_unit_test(test_load),
        cmocka_unit_test(test_front_load),
        cmocka_unit_test(test_rider),
    };
    return cmocka_run_group_tests(tests, NULL, NULL);
}
