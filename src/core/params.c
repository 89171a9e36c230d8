/* params.c: the benchmark parameter table and physical realizability rules.
 *
 * Values: Meijaard, Papadopoulos, Ruina & Schwab (2007), Proc. R. Soc. A
 * 463:1955-1982, Table 1; two-mass-skate: Kooijman, Meijaard, Papadopoulos,
 * Ruina & Schwab (2011), Science 332:339-342, supplementary Table S1.
 */
#include "bike_params.h"
#include "bike_numeric.h"

#include <math.h>
#include <stddef.h>
#include <stdio.h>
#include <string.h>

#define ROW(field, kind, unit, desc) \
    { #field, offsetof(bike_params, field), kind, unit, desc }

static const bike_param_info TABLE[BIKE_NPARAMS] = {
    ROW(w, BIKE_KIND_LENGTH, "m", "wheelbase"),
    ROW(c, BIKE_KIND_LENGTH, "m", "trail"),
    ROW(lambda, BIKE_KIND_ANGLE, "rad", "steer axis tilt (from vertical)"),
    ROW(g, BIKE_KIND_ACCEL, "m/s^2", "gravitational acceleration"),
    ROW(rR, BIKE_KIND_LENGTH, "m", "rear wheel radius"),
    ROW(rF, BIKE_KIND_LENGTH, "m", "front wheel radius"),
    ROW(mR, BIKE_KIND_MASS, "kg", "rear wheel mass"),
    ROW(mB, BIKE_KIND_MASS, "kg", "rear frame and rider mass"),
    ROW(mH, BIKE_KIND_MASS, "kg", "front frame (handlebar and fork) mass"),
    ROW(mF, BIKE_KIND_MASS, "kg", "front wheel mass"),
    ROW(xB, BIKE_KIND_LENGTH, "m", "rear frame mass centre x"),
    ROW(zB, BIKE_KIND_LENGTH, "m", "rear frame mass centre z (down)"),
    ROW(xH, BIKE_KIND_LENGTH, "m", "front frame mass centre x"),
    ROW(zH, BIKE_KIND_LENGTH, "m", "front frame mass centre z (down)"),
    ROW(IRxx, BIKE_KIND_INERTIA, "kg m^2", "rear wheel radial inertia"),
    ROW(IRyy, BIKE_KIND_INERTIA, "kg m^2", "rear wheel spin inertia"),
    ROW(IBxx, BIKE_KIND_INERTIA, "kg m^2", "rear frame inertia xx"),
    ROW(IByy, BIKE_KIND_INERTIA, "kg m^2", "rear frame inertia yy"),
    ROW(IBzz, BIKE_KIND_INERTIA, "kg m^2", "rear frame inertia zz"),
    ROW(IBxz, BIKE_KIND_INERTIA, "kg m^2", "rear frame product of inertia xz"),
    ROW(IHxx, BIKE_KIND_INERTIA, "kg m^2", "front frame inertia xx"),
    ROW(IHyy, BIKE_KIND_INERTIA, "kg m^2", "front frame inertia yy"),
    ROW(IHzz, BIKE_KIND_INERTIA, "kg m^2", "front frame inertia zz"),
    ROW(IHxz, BIKE_KIND_INERTIA, "kg m^2", "front frame product of inertia xz"),
    ROW(IFxx, BIKE_KIND_INERTIA, "kg m^2", "front wheel radial inertia"),
    ROW(IFyy, BIKE_KIND_INERTIA, "kg m^2", "front wheel spin inertia"),
};

#undef ROW

/* BIKE_PARAMS_FIELDS lists every member once, in the struct's order. */
#define FIELD_INDEX(f) FIELD_##f,
enum { BIKE_PARAMS_FIELDS(FIELD_INDEX) FIELD_COUNT };
#undef FIELD_INDEX
_Static_assert(FIELD_COUNT == BIKE_NPARAMS,
               "BIKE_PARAMS_FIELDS lists the 26 members");
#define FIELD_AT(f)                                                          \
    _Static_assert(offsetof(bike_params, f) == FIELD_##f * sizeof(double),   \
                   "BIKE_PARAMS_FIELDS in the order of bike_params: " #f);
BIKE_PARAMS_FIELDS(FIELD_AT)
#undef FIELD_AT

const bike_param_info *bike_params_table(void)
{
    return TABLE;
}

const char *bike_params_unit_text(const char *unit)
{
    return ((unit == NULL) || (strcmp(unit, "1") == 0)) ? "" : unit;
}

int bike_params_find(const char *name)
{
    size_t i;

    if (name == NULL) {
        return -1;
    }
    for (i = 0; i < BIKE_NPARAMS; i++) {
        if (strcmp(TABLE[i].name, name) == 0) {
            return (int)i;
        }
    }
    return -1;
}

double *bike_params_at(bike_params *p, size_t i)
{
    return (double *)(void *)((char *)p + TABLE[i].offset);
}

double bike_params_get(const bike_params *p, size_t i)
{
    const double *d =
        (const double *)(const void *)((const char *)p + TABLE[i].offset);
    return *d;
}

void bike_params_benchmark(bike_params *p)
{

    memset(p, 0, sizeof(*p));
    p->w = 1.02;
    p->c = 0.08;
    p->lambda = BIKE_PI / 10.0;
    p->g = 9.81;
    p->rR = 0.3;
    p->mR = 2.0;
    p->IRxx = 0.0603;
    p->IRyy = 0.12;
    p->xB = 0.3;
    p->zB = -0.9;
    p->mB = 85.0;
    p->IBxx = 9.2;
    p->IByy = 11.0;
    p->IBzz = 2.8;
    p->IBxz = 2.4;
    p->xH = 0.9;
    p->zH = -0.7;
    p->mH = 4.0;
    p->IHxx = 0.05892;
    p->IHyy = 0.06;
    p->IHzz = 0.00708;
    p->IHxz = -0.00756;
    p->rF = 0.35;
    p->mF = 3.0;
    p->IFxx = 0.1405;
    p->IFyy = 0.28;
}

void bike_params_tms(bike_params *p)
{
    memset(p, 0, sizeof(*p));
    p->w = 1.0;
    p->c = 0.0;
    p->lambda = 0.0872664626; /* 5 deg, as printed in Table S1 */
    p->g = 9.81;
    p->mB = 10.0;
    p->xB = 1.2;
    p->zB = -0.4;
    p->mH = 1.0;
    p->xH = 1.02;
    p->zH = -0.2;
}

/* The double instance of mass_tmpl.h (Meijaard et al. 2007, eqs. A1-A3),
 * the formulas the model and the design quantities use too. */
#define TS double
#define TP bike_params
#define TFN(name) params_##name
#define T_ADD(a, b) ((a) + (b))
#define T_SUB(a, b) ((a) - (b))
#define T_MUL(a, b) ((a) * (b))
#define T_DIV(a, b) ((a) / (b))
#define T_NEG(a) (-(a))
#include "mass_tmpl.h"
#undef TS
#undef TP
#undef TFN
#undef T_ADD
#undef T_SUB
#undef T_MUL
#undef T_DIV
#undef T_NEG

double bike_params_total_mass(const bike_params *p)
{
    return params_total_mass(p);
}

void bike_params_total_com(const bike_params *p, double *xT, double *zT)
{
    params_mass_centre(p, params_total_mass(p), xT, zT);
}

/* One body of the check: its name, its parameters' table indices (the
 * wheels' zz is their xx and their xz is none) and the messages' keys. */
typedef struct body_spec {
    const char *body;
    size_t m, xx, yy, zz, xz; /* table indices; xz = BIKE_NPARAMS: none */
} body_spec;

/* The measured-data rule of bike_params_check_measured (NULL: strict). */
typedef struct measured_rule {
    const double *sigma; /* [BIKE_NPARAMS] or NULL */
    int allow_unphysical;
    bike_params_violation *viol; /* room for BIKE_PARAMS_NBODIES */
    size_t *nviol;
} measured_rule;

static double get_or0(const bike_params *p, size_t i)
{
    return (i < BIKE_NPARAMS) ? bike_params_get(p, i) : 0.0;
}

static double sig_or0(const double *sigma, size_t i)
{
    return ((sigma != NULL) && (i < BIKE_NPARAMS)) ? sigma[i] : 0.0;
}

/* Checks one rigid body with inertia tensor [[xx, 0, xz], [0, yy, 0],
 * [xz, 0, zz]] (the benchmark's bodies are symmetric about the x-z plane).
 * Its principal moments are yy and the eigenvalues of the x-z block; they
 * must be >= 0 and each must not exceed the sum of the other two.  Only
 * two excesses are possible: yy - (xx + zz) (the x-z moments sum to the
 * trace xx + zz), and p1 - p2 - yy = hypot(xx - zz, 2 xz) - yy. */
static int check_body(const body_spec *b, const bike_params *p,
                      const measured_rule *rule, bike_err *err)
{
    const bike_param_info *tab = bike_params_table();
    const char *kxx = tab[b->xx].name, *kyy = tab[b->yy].name;
    const char *kxz = (b->xz < BIKE_NPARAMS) ? tab[b->xz].name : kxx;
    double m = get_or0(p, b->m), xx = get_or0(p, b->xx);
    double yy = get_or0(p, b->yy), zz = get_or0(p, b->zz);
    double xz = get_or0(p, b->xz);
    double mean = 0.5 * (xx + zz);
    double h = hypot(xx - zz, 2.0 * xz); /* p1 - p2 */
    double p1 = mean + 0.5 * h; /* principal moments of the x-z block */
    double p2 = mean - 0.5 * h;
    double scale = fabs(xx) + fabs(yy) + fabs(zz) + fabs(xz);
    double tol = BIKE_INERTIA_RTOL * scale;
    double ex[2], grad[2][4];
    size_t i, k;

    if ((xx < 0.0) || (yy < 0.0) || (zz < 0.0)) {
        const char *key =
            (xx < 0.0) ? kxx : ((yy < 0.0) ? kyy : tab[b->zz].name);
        return bike_err_key(err, BIKE_EINVAL, key,
                            "moment of inertia of the %s must be "
                            ">= 0",
                            b->body);
    }
    if (p2 < -tol) {
        return bike_err_key(err, BIKE_EINVAL, kxz,
                            "the %s inertia tensor is not positive "
                            "semi-definite (%s*%s < %s^2)",
                            b->body, kxx, tab[b->zz].name, kxz);
    }
    /* The two possible excesses and their gradients with respect to
     * (xx, yy, zz, xz). */
    ex[0] = yy - (xx + zz);
    grad[0][0] = -1.0;
    grad[0][1] = 1.0;
    grad[0][2] = -1.0;
    grad[0][3] = 0.0;
    ex[1] = h - yy;
    grad[1][0] = (h > 0.0) ? (xx - zz) / h : 0.0;
    grad[1][1] = -1.0;
    grad[1][2] = -grad[1][0];
    grad[1][3] = (h > 0.0) ? 4.0 * xz / h : 0.0;
    for (k = 0; k < 2; k++) {
        const size_t idx[4] = {b->xx, b->yy, b->zz, b->xz};
        bike_params_violation *v;
        double var = 0.0, largest = fmax(p1, yy);
        if (!(ex[k] > tol)) {
            continue;
        }
        if (rule == NULL) {
            return bike_err_key(err, BIKE_EINVAL, (k == 0) ? kyy : kxx,
                                "the %s principal moments of inertia "
                                "break the triangle inequality (a principal "
                                "moment exceeds the sum of the other two; no "
                                "rigid body has that)",
                                b->body);
        }
        for (i = 0; i < 4; i++) {
            /* A wheel's zz is its xx: the gradients add. */
            double s = sig_or0(rule->sigma, idx[i]);
            double gi = grad[k][i];
            if ((i == 0) && (b->zz == b->xx)) {
                gi += grad[k][2];
            } else if ((i == 2) && (b->zz == b->xx)) {
                continue;
            }
            var += (gi * s) * (gi * s);
        }
        v = &rule->viol[*rule->nviol];
        v->body = b->body;
        v->key = (k == 0) ? kyy : kxx;
        v->moments[0] = p1;
        v->moments[1] = p2;
        v->moments[2] = yy;
        v->excess = ex[k];
        v->sigma = sqrt(var);
        v->tolerance = fmax(BIKE_MEASURED_NSIGMA * v->sigma,
                            BIKE_MEASURED_FRAC * largest);
        v->beyond = (ex[k] > v->tolerance);
        if (v->beyond && !rule->allow_unphysical) {
            return bike_err_key(
                err, BIKE_EINVAL, v->key,
                "the %s principal moments of inertia (%.6g, %.6g, "
                "%.6g kg m^2) break the triangle inequality by %.3g kg m^2, "
                "beyond the measured-data tolerance %.3g kg m^2 (the larger "
                "of %g sigma = %.3g and %g%% of the largest moment); no "
                "rigid body has that",
                b->body, p1, p2, yy, ex[k], v->tolerance, BIKE_MEASURED_NSIGMA,
                BIKE_MEASURED_NSIGMA * v->sigma, 100.0 * BIKE_MEASURED_FRAC);
        }
        (*rule->nviol)++;
        break; /* at most one excess per body (they exclude each other) */
    }
    if ((m == 0.0) && (scale > 0.0)) {
        return bike_err_key(err, BIKE_EINVAL, kxx,
                            "the %s has no mass but has inertia; a "
                            "massless body must have zero inertia",
                            b->body);
    }
    return BIKE_OK;
}

/* Index of a field in the table (offsetof order). */
#define IX(field) (offsetof(bike_params, field) / sizeof(double))

/* Wheels are planar-symmetric: Izz = Ixx (Meijaard et al. 2007, 3.1). */
static const body_spec BODIES[BIKE_PARAMS_NBODIES] = {
    {"rear wheel", IX(mR), IX(IRxx), IX(IRyy), IX(IRxx), BIKE_NPARAMS},
    {"front wheel", IX(mF), IX(IFxx), IX(IFyy), IX(IFxx), BIKE_NPARAMS},
    {"rear frame", IX(mB), IX(IBxx), IX(IByy), IX(IBzz), IX(IBxz)},
    {"front frame", IX(mH), IX(IHxx), IX(IHyy), IX(IHzz), IX(IHxz)},
};

int bike_params_check_inertia(const char *body, double m, double xx,
                              double yy, double zz, double xz,
                              bike_err *err)
{
    const body_spec spec = {body, IX(mB), IX(IBxx), IX(IByy), IX(IBzz),
                            IX(IBxz)};
    bike_params p;
    bike_err e2;

    memset(&p, 0, sizeof(p));
    p.mB = m;
    p.IBxx = xx;
    p.IByy = yy;
    p.IBzz = zz;
    p.IBxz = xz;
    if (!isfinite(m) || !isfinite(xx) || !isfinite(yy) || !isfinite(zz) ||
        !isfinite(xz)) {
        return bike_err_set(err, BIKE_EINVAL,
                            "the inertia of %s must be finite", body);
    }
    if (check_body(&spec, &p, NULL, &e2) != BIKE_OK) {
        /* The rule without the rear frame's key names. */
        return bike_err_set(err, BIKE_EINVAL, "%s", bike_err_rule(&e2));
    }
    return BIKE_OK;
}

static int check(const bike_params *p, const measured_rule *rule,
                 bike_err *err)
{
    static const double HALF_PI = BIKE_PI / 2.0;
    size_t i;
    int st;

    for (i = 0; i < BIKE_NPARAMS; i++) {
        double v = bike_params_get(p, i);
        if (!isfinite(v)) {
            return bike_err_key(err, BIKE_EINVAL, TABLE[i].name,
                                "must be a finite number");
        }
        if ((TABLE[i].kind == BIKE_KIND_MASS) && (v < 0.0)) {
            return bike_err_key(err, BIKE_EINVAL, TABLE[i].name,
                                "mass must be >= 0");
        }
    }
    if (!(p->w > 0.0)) {
        return bike_err_key(err, BIKE_EINVAL, "w", "wheelbase must be > 0");
    }
    if (!(p->g > 0.0)) {
        return bike_err_key(err, BIKE_EINVAL, "g",
                            "gravity must be > 0 m/s^2");
    }
    if (!(fabs(p->lambda) < HALF_PI)) {
        /* Beyond pi most often degrees by mistake: 18 for 0.314 rad. */
        if ((fabs(p->lambda) > BIKE_PI) && (fabs(p->lambda) < 90.0)) {
            return bike_err_key(err, BIKE_EINVAL, "lambda",
                                "steer axis tilt must be "
                                "strictly between -pi/2 and pi/2 rad; files "
                                "use radians: %g rad is %g degrees (did you "
                                "mean %g degrees = %.6g rad?)",
                                p->lambda, p->lambda * 180.0 / BIKE_PI,
                                p->lambda, p->lambda * BIKE_PI / 180.0);
        }
        return bike_err_key(err, BIKE_EINVAL, "lambda",
                            "steer axis tilt must be strictly "
                            "between -pi/2 and pi/2 rad (files use radians: "
                            "%g rad is %g degrees)",
                            p->lambda, p->lambda * 180.0 / BIKE_PI);
    }
    /* z points down (Meijaard et al. 2007, Section 2: the rear contact
     * point is the origin, z downward), so a mass centre above the ground
     * has z < 0; z > 0 puts it under the road, which no bicycle has. */
    if ((p->mB > 0.0) && (p->zB > 0.0)) {
        return bike_err_key(err, BIKE_EINVAL, "zB",
                            "the rear frame mass centre would be "
                            "%g m below the ground; z points down, so "
                            "heights are negative (did you mean %g?)",
                            p->zB, -p->zB);
    }
    if ((p->mH > 0.0) && (p->zH > 0.0)) {
        return bike_err_key(err, BIKE_EINVAL, "zH",
                            "the front frame mass centre would be "
                            "%g m below the ground; z points down, so "
                            "heights are negative (did you mean %g?)",
                            p->zH, -p->zH);
    }
    if (p->rR < 0.0) {
        return bike_err_key(err, BIKE_EINVAL, "rR", "radius must be >= 0");
    }
    if (p->rF < 0.0) {
        return bike_err_key(err, BIKE_EINVAL, "rF", "radius must be >= 0");
    }
    if (!(bike_params_total_mass(p) > 0.0)) {
        return bike_err_key(err, BIKE_EINVAL, "mB",
                            "the total mass mR + mB + mH + mF must "
                            "be > 0");
    }
    for (i = 0; i < BIKE_PARAMS_NBODIES; i++) {
        st = check_body(&BODIES[i], p, rule, err);
        if (st != BIKE_OK) {
            return st;
        }
    }
    if ((p->rR == 0.0) && (p->IRyy != 0.0)) {
        return bike_err_key(err, BIKE_EINVAL, "IRyy",
                            "a rear wheel of zero radius (a skate) "
                            "cannot have spin inertia");
    }
    if ((p->rF == 0.0) && (p->IFyy != 0.0)) {
        return bike_err_key(err, BIKE_EINVAL, "IFyy",
                            "a front wheel of zero radius (a skate) "
                            "cannot have spin inertia");
    }
    return BIKE_OK;
}

int bike_params_check(const bike_params *p, bike_err *err)
{
    return check(p, NULL, err);
}

int bike_params_check_measured(const bike_params *p, const double *sigma,
                               int allow_unphysical,
                               bike_params_violation viol[BIKE_PARAMS_NBODIES],
                               size_t *nviol, bike_err *err)
{
    measured_rule rule;
    size_t i;

    *nviol = 0;
    if (sigma != NULL) {
        for (i = 0; i < BIKE_NPARAMS; i++) {
            if (!isfinite(sigma[i]) || (sigma[i] < 0.0)) {
                return bike_err_key(err, BIKE_EINVAL, TABLE[i].name,
                                    "the standard deviation must be "
                                    "a finite number >= 0");
            }
        }
    }
    rule.sigma = sigma;
    rule.allow_unphysical = allow_unphysical;
    rule.viol = viol;
    rule.nviol = nviol;
    return check(p, &rule, err);
}

const char *bike_params_violation_text(char *buf, size_t cap,
                                       const bike_params_violation *v)
{
    double largest = fmax(v->moments[0], v->moments[2]);
    size_t nk = strlen(v->key);
    char sig[64] = "", what[96];

    if (v->sigma > 0.0) {
        (void)snprintf(sig, sizeof(sig), "%g sigma = %.3g, ",
                       BIKE_MEASURED_NSIGMA, BIKE_MEASURED_NSIGMA * v->sigma);
    }
    if ((nk >= 2) && (strcmp(v->key + nk - 2, "yy") == 0)) {
        (void)snprintf(what, sizeof(what), "%s", v->key);
    } else {
        (void)snprintf(what, sizeof(what),
                       "the larger principal moment in the x-z plane");
    }
    (void)snprintf(buf, cap,
                   "the %s's principal moments of inertia (%.6g, %.6g, "
                   "%.6g kg m^2) break the triangle inequality: %s exceeds "
                   "the sum of the other two by %.3g kg m^2 (%.2g%% of the "
                   "largest); %s the measured-data tolerance %.3g kg m^2 (the "
                   "larger of %s%g%% of the largest): %s",
                   v->body, v->moments[0], v->moments[1], v->moments[2],
                   what, v->excess,
                   (largest > 0.0) ? 100.0 * v->excess / largest : 0.0,
                   v->beyond ? "beyond" : "within", v->tolerance, sig,
                   100.0 * BIKE_MEASURED_FRAC,
                   v->beyond ? "accepted only because unphysical data are "
                               "allowed (--allow-unphysical)"
                             : "accepted as measurement error");
    return buf;
}
