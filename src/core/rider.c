/* rider.c: a Yeadon rider placed on a bicycle and combined with its rear
 * frame (see bike_rider.h for the geometry and the sources).
 *
 * Leg.  In the plane of the hip (the body's y-z plane; the hips and the
 * knees turn about the body's x axis), a link at angle phi points along
 * u(phi) = (sin phi, -cos phi) (phi = 0: straight down).  The thigh of
 * length L1 at phi1 = somersault + PJ1extension and the shank of length L2
 * at phi1 + J1J2flexion reach T from the hip when
 * cos(J1J2flexion) = (|T|^2 - L1^2 - L2^2) / (2 L1 L2) (the law of
 * cosines; the flexion in [0, pi]) and phi1 = atan2(Tz, Ty) + pi/2 -
 * atan2(L2 sin f, L1 + L2 cos f).
 *
 * Arm.  In the chest frame C, with h the vector from the shoulder joint
 * centre to the grip, the upper arm (La2L) and the forearm-hand (Lf) reach
 * it when R v = -h, v = (0, -Lf sin e, La2L + Lf cos e), e the elbow's
 * extension: cos e = (|h|^2 - La2L^2 - Lf^2) / (2 La2L Lf), e in [-pi, 0].
 * R = E123(CA1extension, CA1adduction, CA1rotation) has one more degree of
 * freedom, fixed by the elbow's hinge axis a = R e_x being horizontal: a is
 * perpendicular to h (the arm bends in a plane through h) and to the
 * vertical, a = +-(h x up) / |h x up|, the sign that keeps a on the side of
 * the body's x axis (as the arm hangs when every angle is 0).  With
 * n = -h / |h| and b = n x a, R's columns are a, vy n + vz b and
 * vz n - vy b (v / |v| = (0, vy, vz)); the angles are read back from R.
 * The right arm and leg are the mirror images (the rider is symmetric).
 */
#include "bike_rider.h"
#include "bike_numeric.h"

#include <math.h>
#include <stddef.h>
#include <string.h>

static const double PI = BIKE_PI;

/* Below this |h x up| / |h| the hinge axis has no direction (the grip
 * straight above or below the shoulder). */
static const double HINGE_MIN = 1e-9;

static const bike_rider_fit_info FIT[BIKE_RIDER_NFIT] = {
    {"hbb", "m", "bottom bracket height"},
    {"lcs", "m", "chain stay length (rear hub to bottom bracket)"},
    {"lsp", "m", "seat post length"},
    {"lst", "m", "seat tube length"},
    {"lamst", "rad", "seat tube angle from the horizontal"},
    {"whb", "m", "handlebar width between the grips"},
    {"LhbR", "m", "rear hub to a grip"},
    {"LhbF", "m", "front hub to a grip"},
};

const bike_rider_fit_info *bike_rider_fit_table(void)
{
    return FIT;
}

int bike_rider_fit_find(const char *name)
{
    size_t i;

    if (name == NULL) {
        return -1;
    }
    for (i = 0; i < BIKE_RIDER_NFIT; i++) {
        if (strcmp(FIT[i].name, name) == 0) {
            return (int)i;
        }
    }
    return -1;
}

/* The body frame in the benchmark frame: x_b = -y, y_b = -x, z_b = -z. */
static const double Q[9] = {0, -1, 0, -1, 0, 0, 0, 0, -1};

static void q_apply(const double v[3], double out[3])
{
    double t[3] = {-v[1], -v[0], -v[2]};
    memcpy(out, t, sizeof(t));
}

/* Body-frame point p to the benchmark frame (seat + Q p) and back. */
static void to_bike(const double seat[3], const double p[3], double out[3])
{
    size_t i;

    q_apply(p, out);
    for (i = 0; i < 3; i++) {
        out[i] += seat[i];
    }
}

static void to_body(const double seat[3], const double p[3], double out[3])
{
    double d[3];
    size_t i;

    for (i = 0; i < 3; i++) {
        d[i] = p[i] - seat[i];
    }
    q_apply(d, out); /* Q is its own inverse */
}

static void cross(const double a[3], const double b[3], double c[3])
{
    double t[3] = {a[1] * b[2] - a[2] * b[1], a[2] * b[0] - a[0] * b[2],
                   a[0] * b[1] - a[1] * b[0]};
    memcpy(c, t, sizeof(t));
}

static double norm(const double a[3])
{
    return sqrt(a[0] * a[0] + a[1] * a[1] + a[2] * a[2]);
}

/* R^T v for row-major R. */
static void mat_tvec(const double R[9], const double v[3], double out[3])
{
    double t[3];
    size_t i;

    for (i = 0; i < 3; i++) {
        t[i] = R[i] * v[0] + R[3 + i] * v[1] + R[6 + i] * v[2];
    }
    memcpy(out, t, sizeof(t));
}

/* base + R v. */
static void point(const double base[3], const double R[9], const double v[3],
                  double out[3])
{
    size_t i;

    for (i = 0; i < 3; i++) {
        out[i] = base[i] + R[3 * i] * v[0] + R[3 * i + 1] * v[1] +
                 R[3 * i + 2] * v[2];
    }
}

/* Angle in (-pi, pi]. */
static double wrap(double a)
{
    while (a > PI) {
        a -= 2.0 * PI;
    }
    while (a <= -PI) {
        a += 2.0 * PI;
    }
    return a;
}

static double meas_of(const bike_yeadon_human *h, const char *name)
{
    return h->meas[bike_yeadon_meas_find(name)];
}

double bike_rider_height(const bike_yeadon_human *h)
{
    return meas_of(h, "Lj5L") + (meas_of(h, "Ls5L") + meas_of(h, "Ls8L"));
}

int bike_rider_bottom_bracket(const bike_rider_fit *fit, double rR,
                              double bb[3])
{
    const double *x = fit->x;
    double dz = rR - x[BIKE_RIDER_HBB];

    if (!(x[BIKE_RIDER_LCS] > fabs(dz))) {
        return BIKE_EINVAL;
    }
    bb[0] = sqrt(x[BIKE_RIDER_LCS] * x[BIKE_RIDER_LCS] - dz * dz);
    bb[1] = 0.0;
    bb[2] = -x[BIKE_RIDER_HBB];
    return BIKE_OK;
}

static int failed(bike_rider *r, bike_rider_failure kind, int fit_key,
                  int meas_key, int cfg_key, double short_by)
{
    r->fail = kind;
    r->fit_key = fit_key;
    r->meas_key = meas_key;
    r->cfg_key = cfg_key;
    r->short_by = short_by;
    return BIKE_EINVAL;
}

/* The targets in the benchmark frame. */
static int targets(const bike_rider_fit *fit, const bike_params *bike,
                   bike_rider *r, bike_err *err)
{
    const double *x = fit->x;
    double dz, lseat, rhoR, rhoF, D, ex, ez, a, hgt;
    size_t i;

    for (i = 0; i < BIKE_RIDER_NFIT; i++) {
        int ok = isfinite(x[i]) && (x[i] > 0.0);
        if ((i == BIKE_RIDER_LAMST) && !(x[i] < PI)) {
            ok = 0;
        }
        if (!ok) {
            (void)failed(r, BIKE_RIDER_BAD_INPUT, (int)i, -1, -1, 0.0);
            return bike_err_set(err, BIKE_EINVAL,
                                "\"%s\" = %.6g %s: must be %s (%s)",
                                FIT[i].name, x[i], FIT[i].unit,
                                (i == BIKE_RIDER_LAMST) ? "in (0, pi)"
                                                        : "a length > 0",
                                FIT[i].meaning);
        }
    }
    dz = bike->rR - x[BIKE_RIDER_HBB];
    if (bike_rider_bottom_bracket(fit, bike->rR, r->bottom_bracket) !=
        BIKE_OK) {
        (void)failed(r, BIKE_RIDER_BAD_INPUT, BIKE_RIDER_LCS, -1, -1, 0.0);
        return bike_err_set(err, BIKE_EINVAL,
                            "\"lcs\" = %.6g m: the chain stay must be longer "
                            "than the height of the rear axle above the "
                            "bottom bracket, |rR - hbb| = %.6g m",
                            x[BIKE_RIDER_LCS], fabs(dz));
    }
    lseat = x[BIKE_RIDER_LSP] + x[BIKE_RIDER_LST];
    r->seat[0] = r->bottom_bracket[0] - lseat * cos(x[BIKE_RIDER_LAMST]);
    r->seat[1] = 0.0;
    r->seat[2] = r->bottom_bracket[2] - lseat * sin(x[BIKE_RIDER_LAMST]);

    for (i = BIKE_RIDER_LHBR; i <= BIKE_RIDER_LHBF; i++) {
        if (!(x[i] > 0.5 * x[BIKE_RIDER_WHB])) {
            (void)failed(r, BIKE_RIDER_GRIPS, (int)i, -1, -1, 0.0);
            return bike_err_set(err, BIKE_EINVAL,
                                "\"%s\" = %.6g m: a hub to a grip must be "
                                "longer than half the handlebar width, "
                                "whb / 2 = %.6g m",
                                FIT[i].name, x[i], 0.5 * x[BIKE_RIDER_WHB]);
        }
    }
    rhoR = sqrt(x[BIKE_RIDER_LHBR] * x[BIKE_RIDER_LHBR] -
                0.25 * x[BIKE_RIDER_WHB] * x[BIKE_RIDER_WHB]);
    rhoF = sqrt(x[BIKE_RIDER_LHBF] * x[BIKE_RIDER_LHBF] -
                0.25 * x[BIKE_RIDER_WHB] * x[BIKE_RIDER_WHB]);
    ex = bike->w;
    ez = bike->rR - bike->rF; /* front hub minus rear hub, z down */
    D = sqrt(ex * ex + ez * ez);
    if ((D > rhoR + rhoF) || (D < fabs(rhoR - rhoF))) {
        double gap = (D > rhoR + rhoF) ? D - (rhoR + rhoF)
                                       : fabs(rhoR - rhoF) - D;
        (void)failed(r, BIKE_RIDER_GRIPS, BIKE_RIDER_LHBF, -1, -1, gap);
        return bike_err_set(err, BIKE_EINVAL,
                            "\"LhbR\" = %.6g m, \"LhbF\" = %.6g m and "
                            "\"whb\" = %.6g m give no grip position: the "
                            "hubs are %.6g m apart, the distances in the "
                            "plane %.6g and %.6g m %s by %.1f mm",
                            x[BIKE_RIDER_LHBR], x[BIKE_RIDER_LHBF],
                            x[BIKE_RIDER_WHB], D, rhoR, rhoF,
                            (D > rhoR + rhoF) ? "fall short"
                                              : "differ by too much",
                            1e3 * gap);
    }
    ex /= D;
    ez /= D;
    a = (rhoR * rhoR - rhoF * rhoF + D * D) / (2.0 * D);
    hgt = sqrt(fmax(rhoR * rhoR - a * a, 0.0));
    /* Above the line through the hubs: the normal (ez, -ex) points up. */
    for (i = 0; i < 2; i++) {
        r->grip[i][0] = a * ex + hgt * ez;
        r->grip[i][1] = (i == 0) ? -0.5 * x[BIKE_RIDER_WHB]
                                 : 0.5 * x[BIKE_RIDER_WHB];
        r->grip[i][2] = -bike->rR + a * ez - hgt * ex;
    }
    return BIKE_OK;
}

static int check_joint(bike_rider *r, int k, double v, bike_err *err)
{
    const bike_yeadon_cfg_info *c = &bike_yeadon_cfg_table()[k];

    if (!(v >= c->lo) || !(v <= c->hi)) {
        (void)failed(r, BIKE_RIDER_JOINT, -1, -1, k, 0.0);
        return bike_err_set(err, BIKE_EINVAL,
                            "the posture on this bicycle needs \"%s\" = "
                            "%.6g rad, outside its range [%.6g, %.6g] (%s)",
                            c->name, v, c->lo, c->hi, c->meaning);
    }
    return BIKE_OK;
}

/* The leg: PJ1extension and J1J2flexion. */
static int solve_leg(const bike_yeadon_human *h, bike_rider *r, double *ext,
                     double *flex, bike_err *err)
{
    double L1 = meas_of(h, "Lj3L");
    double L2 = meas_of(h, "Lj5L") + meas_of(h, "Lj6L") - L1;
    const double *hip = h->pos[BIKE_YEADON_J1];
    double bb[3], Ty, Tz, d, c, f, phi1;

    to_body(r->seat, r->bottom_bracket, bb);
    Ty = bb[1] - hip[1];
    Tz = bb[2] - hip[2];
    d = sqrt(Ty * Ty + Tz * Tz);
    if ((d > L1 + L2) || (d < fabs(L1 - L2))) {
        double gap = (d > L1 + L2) ? d - (L1 + L2) : fabs(L1 - L2) - d;
        (void)failed(r, BIKE_RIDER_LEGS, BIKE_RIDER_LST,
                     bike_yeadon_meas_find("Lj5L"), -1, gap);
        return bike_err_set(
            err, BIKE_EINVAL,
            "the bottom bracket is %s the legs by %.1f mm: hip joint to "
            "bottom bracket %.4f m (from \"lsp\" + \"lst\" and the seat tube "
            "angle \"lamst\"), thigh \"Lj3L\" %.4f m and shank to the heel "
            "\"Lj5L\" + \"Lj6L\" - \"Lj3L\" %.4f m",
            (d > L1 + L2) ? "out of reach of" : "too close for", 1e3 * gap, d,
            L1, L2);
    }
    c = (d * d - L1 * L1 - L2 * L2) / (2.0 * L1 * L2);
    f = acos(fmin(fmax(c, -1.0), 1.0));
    phi1 = atan2(Tz, Ty) + 0.5 * PI - atan2(L2 * sin(f), L1 + L2 * cos(f));
    *ext = wrap(phi1 - h->cfg[BIKE_YEADON_SOMERSAULT]);
    *flex = f;
    if (check_joint(r, BIKE_YEADON_PJ1_EXTENSION, *ext, err) != BIKE_OK) {
        return BIKE_EINVAL;
    }
    return check_joint(r, BIKE_YEADON_J1J2_FLEXION, *flex, err);
}

/* The left arm: CA1extension, CA1adduction, CA1rotation, A1A2extension. */
static int solve_arm(const bike_yeadon_human *h, bike_rider *r,
                     double ang[4], bike_err *err)
{
    static const double UP[3] = {0.0, 0.0, 1.0};
    double L1 = meas_of(h, "La2L");
    double L2 = meas_of(h, "La4L") + meas_of(h, "La5L") - L1;
    const double *S = h->pos[BIKE_YEADON_A1], *RC = h->R[BIKE_YEADON_C];
    double g[3], hw[3], hc[3], up[3], a[3], n[3], b[3], d, c, e, vy, vz, vn;
    double R[9], s;
    size_t i;

    to_body(r->seat, r->grip[0], g);
    for (i = 0; i < 3; i++) {
        hw[i] = g[i] - S[i];
    }
    mat_tvec(RC, hw, hc);
    mat_tvec(RC, UP, up);
    d = norm(hc);
    if ((d > L1 + L2) || (d < fabs(L1 - L2))) {
        double gap = (d > L1 + L2) ? d - (L1 + L2) : fabs(L1 - L2) - d;
        (void)failed(r, BIKE_RIDER_ARMS, BIKE_RIDER_LHBR,
                     bike_yeadon_meas_find("La4L"), -1, gap);
        return bike_err_set(
            err, BIKE_EINVAL,
            "the grips are %s the arms by %.1f mm: shoulder joint centre to "
            "grip %.4f m (from \"LhbR\", \"LhbF\", \"whb\", the seat and the "
            "torso's lean \"somersault\"), upper arm \"La2L\" %.4f m and "
            "forearm to the base of the thumb \"La4L\" + \"La5L\" - \"La2L\" "
            "%.4f m",
            (d > L1 + L2) ? "out of reach of" : "too close for", 1e3 * gap, d,
            L1, L2);
    }
    c = (d * d - L1 * L1 - L2 * L2) / (2.0 * L1 * L2);
    e = -acos(fmin(fmax(c, -1.0), 1.0));
    cross(hc, up, a);
    s = norm(a);
    if (!(s > HINGE_MIN * d)) {
        (void)failed(r, BIKE_RIDER_ARMS, BIKE_RIDER_LHBR, -1, -1, 0.0);
        return bike_err_set(err, BIKE_EINVAL,
                            "the grip is straight above or below the "
                            "shoulder: the elbow's hinge has no direction");
    }
    if (a[0] < 0.0) {
        s = -s;
    }
    for (i = 0; i < 3; i++) {
        a[i] /= s;
        n[i] = -hc[i] / d;
    }
    cross(n, a, b);
    vy = -L2 * sin(e);
    vz = L1 + L2 * cos(e);
    vn = sqrt(vy * vy + vz * vz);
    vy /= vn;
    vz /= vn;
    for (i = 0; i < 3; i++) {
        R[3 * i] = a[i];
        R[3 * i + 1] = vy * n[i] + vz * b[i];
        R[3 * i + 2] = vz * n[i] - vy * b[i];
    }
    /* R = Rx(p) Ry(t) Rz(q): R02 = sin t, R12 = -sin p cos t,
     * R22 = cos p cos t, R01 = -cos t sin q, R00 = cos t cos q. */
    ang[1] = asin(fmin(fmax(R[2], -1.0), 1.0));
    ang[0] = atan2(-R[5], R[8]);
    ang[2] = atan2(-R[1], R[0]);
    ang[3] = e;
    if ((check_joint(r, BIKE_YEADON_CA1_EXTENSION, ang[0], err) != BIKE_OK) ||
        (check_joint(r, BIKE_YEADON_CA1_ADDUCTION, ang[1], err) != BIKE_OK) ||
        (check_joint(r, BIKE_YEADON_CA1_ROTATION, ang[2], err) != BIKE_OK) ||
        (check_joint(r, BIKE_YEADON_A1A2_EXTENSION, ang[3], err) != BIKE_OK)) {
        return BIKE_EINVAL;
    }
    return BIKE_OK;
}

/* The hands and feet the posture reaches, and the residual. */
static void reached(bike_rider *r)
{
    const bike_yeadon_human *h = &r->human;
    double La = meas_of(h, "La4L") + meas_of(h, "La5L") - meas_of(h, "La2L");
    double Ll = meas_of(h, "Lj5L") + meas_of(h, "Lj6L") - meas_of(h, "Lj3L");
    const double va[3] = {0.0, 0.0, -La}, vl[3] = {0.0, 0.0, -Ll};
    static const int ARM[2] = {BIKE_YEADON_A2, BIKE_YEADON_B2};
    static const int LEG[2] = {BIKE_YEADON_J2, BIKE_YEADON_K2};
    double p[3], res = 0.0;
    size_t s, i;

    for (s = 0; s < 2; s++) {
        double dh = 0.0, df = 0.0;
        point(h->pos[ARM[s]], h->R[ARM[s]], va, p);
        to_bike(r->seat, p, r->hand[s]);
        point(h->pos[LEG[s]], h->R[LEG[s]], vl, p);
        to_bike(r->seat, p, r->foot[s]);
        for (i = 0; i < 3; i++) {
            double t = r->hand[s][i] - r->grip[s][i];
            dh += t * t;
        }
        /* The feet: in the bicycle's plane (the bracket has no side). */
        for (i = 0; i < 3; i += 2) {
            double t = r->foot[s][i] - r->bottom_bracket[i];
            df += t * t;
        }
        res = fmax(res, fmax(sqrt(dh), sqrt(df)));
    }
    r->residual = res;
}

int bike_rider_place(const bike_yeadon_meas *meas, const double *cfg,
                     const bike_rider_fit *fit, const bike_params *bike,
                     const bike_yeadon_opts *opts, bike_rider *r,
                     bike_err *err)
{
    static const int FIXED_ZERO[6] = {
        BIKE_YEADON_TILT,         BIKE_YEADON_TWIST,
        BIKE_YEADON_PT_BENDING,   BIKE_YEADON_TC_SPINAL_TORSION,
        BIKE_YEADON_PJ1_ADDUCTION, BIKE_YEADON_PK1_ABDUCTION};
    static const int SOLVED[13] = {
        BIKE_YEADON_CA1_EXTENSION, BIKE_YEADON_CA1_ADDUCTION,
        BIKE_YEADON_CA1_ROTATION,  BIKE_YEADON_CB1_EXTENSION,
        BIKE_YEADON_CB1_ABDUCTION, BIKE_YEADON_CB1_ROTATION,
        BIKE_YEADON_A1A2_EXTENSION, BIKE_YEADON_B1B2_EXTENSION,
        BIKE_YEADON_PJ1_EXTENSION, BIKE_YEADON_PK1_EXTENSION,
        BIKE_YEADON_J1J2_FLEXION,  BIKE_YEADON_K1K2_FLEXION,
        BIKE_YEADON_SOMERSAULT};
    bike_yeadon_opts o;
    double q[BIKE_YEADON_NCFG], ext = 0.0, flex = 0.0;
    double arm[4] = {0.0, 0.0, 0.0, 0.0};
    const bike_yeadon_cfg_info *ct = bike_yeadon_cfg_table();
    size_t i;
    int st;

    memset(r, 0, sizeof(*r));
    r->fit_key = -1;
    r->meas_key = -1;
    r->cfg_key = -1;
    if (opts != NULL) {
        o = *opts;
    } else {
        bike_yeadon_opts_default(&o);
    }
    if (!o.symmetric) {
        (void)failed(r, BIKE_RIDER_BAD_INPUT, -1, -1, -1, 0.0);
        return bike_err_set(err, BIKE_EINVAL,
                            "the rider is placed symmetric about the "
                            "bicycle's plane: its limbs must be averaged "
                            "(symmetric)");
    }
    if (cfg != NULL) {
        memcpy(q, cfg, sizeof(q));
    } else {
        memset(q, 0, sizeof(q));
    }
    for (i = 0; i < 6; i++) {
        int k = FIXED_ZERO[i];
        if (q[k] != 0.0) {
            (void)failed(r, BIKE_RIDER_BAD_INPUT, -1, -1, k, 0.0);
            return bike_err_set(err, BIKE_EINVAL,
                                "\"%s\" = %.6g rad: must be 0 for a rider "
                                "placed on a bicycle (the rider sits "
                                "symmetric about the bicycle's plane)",
                                ct[k].name, q[k]);
        }
    }
    /* The solved angles start at 0 (the somersault is an input). */
    for (i = 0; i + 1 < 13; i++) {
        q[SOLVED[i]] = 0.0;
    }
    st = bike_yeadon_build(meas, q, &o, &r->human, err);
    if (st != BIKE_OK) {
        (void)failed(r, BIKE_RIDER_BAD_INPUT, -1, -1, -1, 0.0);
        return st;
    }
    st = targets(fit, bike, r, err);
    if (st == BIKE_OK) {
        st = solve_leg(&r->human, r, &ext, &flex, err);
    }
    if (st == BIKE_OK) {
        st = solve_arm(&r->human, r, arm, err);
    }
    if (st != BIKE_OK) {
        return st;
    }
    q[BIKE_YEADON_PJ1_EXTENSION] = ext;
    q[BIKE_YEADON_PK1_EXTENSION] = ext;
    q[BIKE_YEADON_J1J2_FLEXION] = flex;
    q[BIKE_YEADON_K1K2_FLEXION] = flex;
    q[BIKE_YEADON_CA1_EXTENSION] = arm[0];
    q[BIKE_YEADON_CB1_EXTENSION] = arm[0];
    q[BIKE_YEADON_CA1_ADDUCTION] = arm[1];
    q[BIKE_YEADON_CB1_ABDUCTION] = -arm[1];
    q[BIKE_YEADON_CA1_ROTATION] = arm[2];
    q[BIKE_YEADON_CB1_ROTATION] = -arm[2];
    q[BIKE_YEADON_A1A2_EXTENSION] = arm[3];
    q[BIKE_YEADON_B1B2_EXTENSION] = arm[3];
    st = bike_yeadon_configure(&r->human, q, err);
    if (st != BIKE_OK) {
        return st;
    }
    reached(r);
    if (!(r->residual <= BIKE_RIDER_RESIDUAL_TOL)) {
        return bike_err_set(err, BIKE_EFAIL,
                            "the posture found misses its targets by %.3g m "
                            "(at most %.3g m allowed)",
                            r->residual, BIKE_RIDER_RESIDUAL_TOL);
    }
    /* The whole body in the benchmark frame: c = seat + Q c_body,
     * I = Q I_body Q^T. */
    {
        double o3[3];
        q_apply(r->seat, o3);
        for (i = 0; i < 3; i++) {
            o3[i] = -o3[i];
        }
        bike_yeadon_mass_transform(&r->human.whole, o3, Q, &r->body);
    }
    r->B.m = r->body.m;
    r->B.x = r->body.c[0];
    r->B.z = r->body.c[2];
    r->B.Ixx = r->body.Ic[0];
    r->B.Iyy = r->body.Ic[4];
    r->B.Izz = r->body.Ic[8];
    r->B.Ixz = r->body.Ic[2];
    /* The upper body, in the benchmark frame as the whole. */
    {
        static const size_t UP[7] = {BIKE_YEADON_P,  BIKE_YEADON_T,
                                     BIKE_YEADON_C,  BIKE_YEADON_A1,
                                     BIKE_YEADON_A2, BIKE_YEADON_B1,
                                     BIKE_YEADON_B2};
        bike_yeadon_mass parts[7], ub;
        double o3[3];
        for (i = 0; i < 7; i++) {
            parts[i] = r->human.segment[UP[i]];
        }
        bike_yeadon_mass_combine(parts, 7, &ub);
        q_apply(r->seat, o3);
        for (i = 0; i < 3; i++) {
            o3[i] = -o3[i];
            r->hinge[i] = r->seat[i];
        }
        bike_yeadon_mass_transform(&ub, o3, Q, &r->upper_body);
        r->upper.m = r->upper_body.m;
        r->upper.x = r->upper_body.c[0];
        r->upper.z = r->upper_body.c[2];
        r->upper.Ixx = r->upper_body.Ic[0];
        r->upper.Iyy = r->upper_body.Ic[4];
        r->upper.Izz = r->upper_body.Ic[8];
        r->upper.Ixz = r->upper_body.Ic[2];
    }
    return BIKE_OK;
}

void bike_rider_combine(const bike_params *bike, const bike_rider *r,
                        bike_params *out)
{
    bike_body b, ab;

    b.m = bike->mB;
    b.x = bike->xB;
    b.z = bike->zB;
    b.Ixx = bike->IBxx;
    b.Iyy = bike->IByy;
    b.Izz = bike->IBzz;
    b.Ixz = bike->IBxz;
    bike_body_combine(&b, &r->B, &ab);
    *out = *bike;
    out->mB = ab.m;
    out->xB = ab.x;
    out->zB = ab.z;
    out->IBxx = ab.Ixx;
    out->IByy = ab.Iyy;
    out->IBzz = ab.Izz;
    out->IBxz = ab.Ixz;
}

int bike_rider_on_bike(const bike_yeadon_meas *meas, const double *cfg,
                       const bike_rider_fit *fit, const bike_params *bike,
                       const bike_yeadon_opts *opts, bike_rider *r,
                       bike_params *combined, bike_err *err)
{
    int st = bike_rider_place(meas, cfg, fit, bike, opts, r, err);

    if (st == BIKE_OK) {
        bike_rider_combine(bike, r, combined);
    }
    return st;
}

/* ---- the rider put into or taken out of the rear frame ------------------ */

/* The rear frame's fields in the table, in bike_body_get's order. */
static const size_t B_IDX[7] = {
    offsetof(bike_params, mB) / sizeof(double),
    offsetof(bike_params, xB) / sizeof(double),
    offsetof(bike_params, zB) / sizeof(double),
    offsetof(bike_params, IBxx) / sizeof(double),
    offsetof(bike_params, IByy) / sizeof(double),
    offsetof(bike_params, IBzz) / sizeof(double),
    offsetof(bike_params, IBxz) / sizeof(double)};

int bike_rider_shift(const bike_params *p, const bike_body *b, int sign,
                     const double *cov, bike_params *out, double *cov_out,
                     bike_err *err)
{
    double jac[49], v[7];
    bike_body B, nb;
    size_t i, j, k;

    for (k = 0; k < 7; k++) {
        v[k] = bike_params_get(p, B_IDX[k]);
    }
    bike_body_set(&B, v);
    bike_body_shift(&B, b, (sign >= 0) ? 1.0 : -1.0, &nb,
                    (cov != NULL) ? jac : NULL);
    if ((sign < 0) && !(nb.m > 0.0)) {
        return bike_err_set(err, BIKE_EINVAL,
                            "the rider (%g kg) is not lighter than the rear "
                            "frame that holds it (mB = %g kg)",
                            b->m, p->mB);
    }
    *out = *p;
    bike_body_get(&nb, v);
    for (k = 0; k < 7; k++) {
        *bike_params_at(out, B_IDX[k]) = v[k];
    }
    if (cov == NULL) {
        return BIKE_OK;
    }
    /* cov' = J cov J^T, J the identity but for the rear frame's rows. */
    {
        double T[BIKE_NPARAMS * BIKE_NPARAMS];
        size_t N = BIKE_NPARAMS;
        int row[BIKE_NPARAMS];
        for (i = 0; i < N; i++) {
            row[i] = -1;
        }
        for (k = 0; k < 7; k++) {
            row[B_IDX[k]] = (int)k;
        }
        /* T = J cov (rows of J: a rear-frame field or the identity). */
        for (i = 0; i < N; i++) {
            for (j = 0; j < N; j++) {
                double s = 0.0;
                if (row[i] < 0) {
                    s = cov[i * N + j];
                } else {
                    for (k = 0; k < 7; k++) {
                        s += jac[7 * (size_t)row[i] + k] *
                             cov[B_IDX[k] * N + j];
                    }
                }
                T[i * N + j] = s;
            }
        }
        /* cov' = T J^T. */
        for (i = 0; i < N; i++) {
            for (j = 0; j < N; j++) {
                double s = 0.0;
                if (row[j] < 0) {
                    s = T[i * N + j];
                } else {
                    for (k = 0; k < 7; k++) {
                        s += T[i * N + B_IDX[k]] *
                             jac[7 * (size_t)row[j] + k];
                    }
                }
                cov_out[i * N + j] = s;
            }
        }
    }
    return BIKE_OK;
}

int bike_rider_body_check(const bike_body *b, const char *what,
                          bike_err *err)
{
    if (!isfinite(b->m) || !(b->m > 0.0) || !isfinite(b->x) ||
        !isfinite(b->z)) {
        return bike_err_set(err, BIKE_EINVAL,
                            "%s needs a finite mass > 0 and a finite mass "
                            "centre",
                            what);
    }
    return bike_params_check_inertia(what, b->m, b->Ixx, b->Iyy, b->Izz,
                                     b->Ixz, err);
}
