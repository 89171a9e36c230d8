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

const bike_param_info *bike_params_table(void)
{
    return TABLE;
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

double bike_params_total_mass(const bike_params *p)
{
    return p->mR + p->mB + p->mH + p->mF;
}

void bike_params_total_com(const bike_params *p, double *xT, double *zT)
{
    double mT = bike_params_total_mass(p);

    *xT = (p->xB * p->mB + p->xH * p->mH + p->w * p->mF) / mT;
    *zT = (-p->rR * p->mR + p->zB * p->mB + p->zH * p->mH - p->rF * p->mF) /
          mT;
}

/* Checks one rigid body with inertia tensor [[xx, 0, xz], [0, yy, 0],
 * [xz, 0, zz]] (the benchmark's bodies are symmetric about the x-z plane).
 * Its principal moments are yy and the eigenvalues of the x-z block; they
 * must be >= 0 and each must not exceed the sum of the other two. */
static int check_body(const char *body, double m, double xx, double yy,
                      double zz, double xz, const char *kxx, const char *kyy,
                      const char *kzz, const char *kxz, bike_err *err)
{
    double mean = 0.5 * (xx + zz);
    double rad = hypot(0.5 * (xx - zz), xz);
    double p1 = mean + rad; /* principal moments of the x-z block */
    double p2 = mean - rad;
    double scale = fabs(xx) + fabs(yy) + fabs(zz) + fabs(xz);
    double tol = BIKE_INERTIA_RTOL * scale;
    const double pm[3] = {p1, p2, yy};
    size_t i;

    if ((xx < 0.0) || (yy < 0.0) || (zz < 0.0)) {
        const char *k = (xx < 0.0) ? kxx : ((yy < 0.0) ? kyy : kzz);
        return bike_err_set(err, BIKE_EINVAL,
                            "\"%s\": moment of inertia of the %s must be "
                            ">= 0",
                            k, body);
    }
    if (p2 < -tol) {
        return bike_err_set(err, BIKE_EINVAL,
                            "\"%s\": the %s inertia tensor is not positive "
                            "semi-definite (%s*%s < %s^2)",
                            kxz, body, kxx, kzz, kxz);
    }
    for (i = 0; i < 3; i++) {
        double others = pm[(i + 1) % 3] + pm[(i + 2) % 3];
        if (pm[i] > others + tol) {
            return bike_err_set(err, BIKE_EINVAL,
                                "\"%s\": the %s principal moments of inertia "
                                "break the triangle inequality (a principal "
                                "moment exceeds the sum of the other two; no "
                                "rigid body has that)",
                                (i == 2) ? kyy : kxx, body);
        }
    }
    if ((m == 0.0) && (scale > 0.0)) {
        return bike_err_set(err, BIKE_EINVAL,
                            "\"%s\": the %s has no mass but has inertia; a "
                            "massless body must have zero inertia",
                            kxx, body);
    }
    return BIKE_OK;
}

int bike_params_check(const bike_params *p, bike_err *err)
{
    static const double HALF_PI = BIKE_PI / 2.0;
    size_t i;
    int st;

    for (i = 0; i < BIKE_NPARAMS; i++) {
        double v = bike_params_get(p, i);
        if (!isfinite(v)) {
            return bike_err_set(err, BIKE_EINVAL,
                                "\"%s\": must be a finite number",
                                TABLE[i].name);
        }
        if ((TABLE[i].kind == BIKE_KIND_MASS) && (v < 0.0)) {
            return bike_err_set(err, BIKE_EINVAL, "\"%s\": mass must be >= 0",
                                TABLE[i].name);
        }
    }
    if (!(p->w > 0.0)) {
        return bike_err_set(err, BIKE_EINVAL, "\"w\": wheelbase must be > 0");
    }
    if (!(p->g > 0.0)) {
        return bike_err_set(err, BIKE_EINVAL,
                            "\"g\": gravity must be > 0 m/s^2");
    }
    if (!(fabs(p->lambda) < HALF_PI)) {
        return bike_err_set(err, BIKE_EINVAL,
                            "\"lambda\": steer axis tilt must be strictly "
                            "between -pi/2 and pi/2 rad");
    }
    if (p->rR < 0.0) {
        return bike_err_set(err, BIKE_EINVAL, "\"rR\": radius must be >= 0");
    }
    if (p->rF < 0.0) {
        return bike_err_set(err, BIKE_EINVAL, "\"rF\": radius must be >= 0");
    }
    if (!(bike_params_total_mass(p) > 0.0)) {
        return bike_err_set(err, BIKE_EINVAL,
                            "\"mB\": the total mass mR + mB + mH + mF must "
                            "be > 0");
    }
    /* Wheels are planar-symmetric: Izz = Ixx (Meijaard et al. 2007, 3.1). */
    st = check_body("rear wheel", p->mR, p->IRxx, p->IRyy, p->IRxx, 0.0,
                    "IRxx", "IRyy", "IRxx", "IRxx", err);
    if (st != BIKE_OK) {
        return st;
    }
    st = check_body("front wheel", p->mF, p->IFxx, p->IFyy, p->IFxx, 0.0,
                    "IFxx", "IFyy", "IFxx", "IFxx", err);
    if (st != BIKE_OK) {
        return st;
    }
    st = check_body("rear frame", p->mB, p->IBxx, p->IByy, p->IBzz, p->IBxz,
                    "IBxx", "IByy", "IBzz", "IBxz", err);
    if (st != BIKE_OK) {
        return st;
    }
    st = check_body("front frame", p->mH, p->IHxx, p->IHyy, p->IHzz,
                    p->IHxz, "IHxx", "IHyy", "IHzz", "IHxz", err);
    if (st != BIKE_OK) {
        return st;
    }
    if ((p->rR == 0.0) && (p->IRyy != 0.0)) {
        return bike_err_set(err, BIKE_EINVAL,
                            "\"IRyy\": a rear wheel of zero radius (a skate) "
                            "cannot have spin inertia");
    }
    if ((p->rF == 0.0) && (p->IFyy != 0.0)) {
        return bike_err_set(err, BIKE_EINVAL,
                            "\"IFyy\": a front wheel of zero radius (a skate) "
                            "cannot have spin inertia");
    }
    return BIKE_OK;
}
