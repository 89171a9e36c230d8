/* quant.c: the design quantities and the design variables' mapping (see
 * bike_quant.h).
 *
 * The formulas are in quant_tmpl.h (and the total mass and mass centre,
 * Meijaard et al. 2007 eqs. A1-A3, in mass_tmpl.h); this file holds the
 * table and three instances of the template: double (the values and the
 * designs), dual numbers (their exact derivatives: forward mode, one pass
 * per direction; dual.h) and double complex (the complex step, Squire &
 * Trapp 1998, SIAM Review 40:110-112, for the tests).
 */
#include "bike_quant.h"

#include "bike_numeric.h"
#include "dual.h"

#include <complex.h>
#include <math.h>
#include <stddef.h>
#include <stdio.h>
#include <string.h>

/* The table index of parameter f (the order of bike_params). */
#define QIX(f) ((int)(offsetof(bike_params, f) / sizeof(double)))

/* ---- the table --------------------------------------------------------- */

static const bike_quant_info TABLE[BIKE_NQUANT] = {
    {"kF", "1", "front wheel spin-inertia ratio IFyy / (mF rF^2)", 1,
     "IFyy = kF mF rF^2 and IFxx = IFyy / 2 (a planar wheel), with mF and "
     "rF as they are"},
    {"kR", "1", "rear wheel spin-inertia ratio IRyy / (mR rR^2)", 1,
     "IRyy = kR mR rR^2 and IRxx = IRyy / 2 (a planar wheel), with mR and "
     "rR as they are"},
    {"xB_frac", "1", "rear frame mass centre xB / w", 1,
     "xB = xB_frac w"},
    {"uH", "m", "front frame mass centre ahead of the steer axis", 1,
     "xH = w + c - hH tan(lambda) + uH / cos(lambda) and zH = -hH, hH as "
     "it is unless it is a variable"},
    {"hH", "m", "front frame mass centre height", 1,
     "zH = -hH and xH = w + c - hH tan(lambda) + uH / cos(lambda), uH as "
     "it is unless it is a variable"},
    {"head_angle", "rad", "head tube angle from the ground, pi/2 - lambda",
     1,
     "lambda = pi/2 - head_angle with the fork offset held (the trail "
     "follows) and the front frame turned with the fork about the front "
     "axle (its mass centre and inertia rotate)"},
    {"fork_offset", "m",
     "fork offset rF sin(lambda) - c cos(lambda): the front axle ahead of "
     "the steer axis",
     1,
     "c = (rF sin(lambda) - fork_offset) / cos(lambda) (the trail follows), "
     "the front frame's mass centre kept where it is relative to the steer "
     "axis"},
    {"load_mass", "kg",
     "a load added to the rear frame: its mass (a design reads 0: a load "
     "of its own is part of B)",
     1,
     "a box (0.3 x 0.3 x 0.2 m along x, y, z, or a search's loads.box) of "
     "that mass added on top of the rear frame as it is (B with any load it has) at (load_x, load_z), "
     "or at B's mass centre: mB, xB, zB and B's inertias follow by the "
     "parallel-axis theorem"},
    {"load_x", "m", "the added load's mass centre x (read: xB)", 1,
     "the load of load_mass centred at x = load_x (without load_mass a "
     "variable it has no mass), B's mass centre and inertias follow"},
    {"load_z", "m", "the added load's mass centre z, down (read: zB)", 1,
     "the load of load_mass centred at z = load_z (without load_mass a "
     "variable it has no mass), B's mass centre and inertias follow"},
    {"front_load_mass", "kg",
     "a load added to the front frame (a basket): its mass (a design reads "
     "0: a load of its own is part of H)",
     1,
     "a box (0.3 x 0.3 x 0.2 m along x, y, z, or a search's "
     "loads.front_box) of that mass added on top of the front frame as it "
     "is (H with any load it has) at (front_load_x, "
     "front_load_z), or at H's mass centre: mH, xH, zH and H's inertias "
     "follow by the parallel-axis theorem"},
    {"front_load_x", "m", "the added front load's mass centre x (read: xH)",
     1,
     "the load of front_load_mass centred at x = front_load_x (without "
     "front_load_mass a variable it has no mass), H's mass centre and "
     "inertias follow"},
    {"front_load_z", "m",
     "the added front load's mass centre z, down (read: zH)", 1,
     "the load of front_load_mass centred at z = front_load_z (without "
     "front_load_mass a variable it has no mass), H's mass centre and "
     "inertias follow"},
    {"rider_mass", "kg",
     "the mass of the rider the rear frame holds (a design with its "
     "\"rider\" included)",
     1,
     "the rider taken out of the rear frame and put back with this mass, "
     "its radii of gyration and place held: mB, xB, zB and B's inertias "
     "follow"},
    {"rider_height", "m",
     "the rider's height from the ankle joints to the top of the head "
     "(Yeadon's Lj5L + Ls5L + Ls8L: the standing height less the ankles' "
     "height above the floor)",
     1,
     "every length of the rider scaled by rider_height / its height about "
     "the bottom bracket (feet on the pedals; saddle and grips set for "
     "the rider), its mass held unless rider_mass is a variable, its "
     "inertia by the square of the scale: mB, xB, zB and B's inertias "
     "follow"},
    {"total_mass", "kg", "total mass mR + mB + mH + mF", 0, ""},
    {"xT", "m", "total mass centre x", 0, ""},
    {"zT", "m", "total mass centre z (down)", 0, ""},
};

_Static_assert(sizeof(TABLE) / sizeof(TABLE[0]) == BIKE_NQUANT,
               "one row per bike_quant_id");

const bike_quant_info *bike_quant_table(void)
{
    return TABLE;
}

int bike_quant_find(const char *name)
{
    int q;

    for (q = 0; q < BIKE_NQUANT; q++) {
        if (strcmp(name, TABLE[q].name) == 0) {
            return q;
        }
    }
    return -1;
}

/* ---- the instances ------------------------------------------------------ */

#define TS double
#define TP bike_params
#define TFN(name) quant_##name##_d
#define T_ADD(a, b) ((a) + (b))
#define T_SUB(a, b) ((a) - (b))
#define T_MUL(a, b) ((a) * (b))
#define T_DIV(a, b) ((a) / (b))
#define T_NEG(a) (-(a))
#define T_SIN(a) sin(a)
#define T_COS(a) cos(a)
#define T_TAN(a) tan(a)
#define T_K(x) (x)
#define T_VAL(a) (a)
#define T_AT(p, i) bike_params_at((p), (size_t)(i))
#include "quant_tmpl.h"

#define TS dual
#define TP dual_params
#define TFN(name) quant_##name##_dual
#define T_ADD(a, b) d_add((a), (b))
#define T_SUB(a, b) d_sub((a), (b))
#define T_MUL(a, b) d_mul((a), (b))
#define T_DIV(a, b) d_div((a), (b))
#define T_NEG(a) d_neg(a)
#define T_SIN(a) d_sin(a)
#define T_COS(a) d_cos(a)
#define T_TAN(a) d_tan(a)
#define T_K(x) d_make((x), 0.0)
#define T_VAL(a) ((a).v)
#define T_AT(p, i) dual_at((p), (size_t)(i))
#include "quant_tmpl.h"

#define TS double complex
#define TP cplx_params
#define TFN(name) quant_##name##_cplx
#define T_ADD(a, b) ((a) + (b))
#define T_SUB(a, b) ((a) - (b))
#define T_MUL(a, b) ((a) * (b))
#define T_DIV(a, b) ((a) / (b))
#define T_NEG(a) (-(a))
#define T_SIN(a) csin(a)
#define T_COS(a) ccos(a)
#define T_TAN(a) ctan(a)
#define T_K(x) CMPLX((x), 0.0)
#define T_VAL(a) creal(a)
#define T_AT(p, i) cplx_at((p), (size_t)(i))
#include "quant_tmpl.h"

/* ---- values and derivatives -------------------------------------------- */

double bike_quant_value(const bike_params *p, int q)
{
    double v = quant_value_d(p, q);

    return isfinite(v) ? v : (double)NAN;
}

void bike_quant_grad(const bike_params *p, int q, double g[BIKE_NPARAMS])
{
    double dp[BIKE_NPARAMS] = {0.0};
    dual_params x;
    size_t i;

    for (i = 0; i < BIKE_NPARAMS; i++) {
        dp[i] = 1.0;
        dual_seed(p, dp, &x);
        g[i] = quant_value_dual(&x, q).d + 0.0; /* no -0 */
        dp[i] = 0.0;
    }
}

double _Complex bike_quant_cstep(const bike_params *p, int q,
                                 const double dp[BIKE_NPARAMS], double h)
{
    cplx_params x;

    cplx_seed(p, dp, h, &x);
    return quant_value_cplx(&x, q);
}

/* ---- design variables -------------------------------------------------- */

const char *bike_quant_var_list(char *buf, size_t cap)
{
    size_t len = 0;
    int q;

    if (cap > 0) {
        buf[0] = '\0';
    }
    for (q = 0; q < BIKE_NQUANT; q++) {
        if (TABLE[q].variable && (len < cap)) {
            int k = snprintf(buf + len, cap - len, "%s%s",
                             (len > 0) ? ", " : "", TABLE[q].name);
            len += (k > 0) ? (size_t)k : 0;
        }
    }
    return buf;
}

int bike_quant_var_resolve(const char *name, bike_quant_var *v,
                           bike_err *err)
{
    char list[256];
    int q;

    v->param = bike_params_find(name);
    v->quant = -1;
    if (v->param >= 0) {
        return BIKE_OK;
    }
    q = bike_quant_find(name);
    if ((q >= 0) && TABLE[q].variable) {
        v->quant = q;
        return BIKE_OK;
    }
    return bike_err_set(err, BIKE_ENOTFOUND,
                        "unknown variable (a benchmark parameter or one of "
                        "%s)",
                        bike_quant_var_list(list, sizeof(list)));
}

const char *bike_quant_var_name(const bike_quant_var *v)
{
    if ((v->param >= 0) && (v->param < BIKE_NPARAMS)) {
        return bike_params_table()[v->param].name;
    }
    if ((v->quant >= 0) && (v->quant < BIKE_NQUANT)) {
        return TABLE[v->quant].name;
    }
    return "";
}

const char *bike_quant_var_follows(const bike_quant_var *v)
{
    if ((v->quant >= 0) && (v->quant < BIKE_NQUANT)) {
        return TABLE[v->quant].sets;
    }
    if ((v->param == QIX(mR)) || (v->param == QIX(rR))) {
        return "the rear wheel's inertias follow, its I / (m r^2) held";
    }
    if ((v->param == QIX(mF)) || (v->param == QIX(rF))) {
        return "the front wheel's inertias follow, its I / (m r^2) held";
    }
    if (v->param == QIX(mB)) {
        return "the rear frame's inertias follow, its radii of gyration "
               "held";
    }
    if (v->param == QIX(mH)) {
        return "the front frame's inertias follow, its radii of gyration "
               "held";
    }
    return "";
}

int bike_quant_var_check(const bike_quant_var *v, double x, bike_err *err)
{
    if (((v->quant == BIKE_QUANT_LOAD_MASS) ||
         (v->quant == BIKE_QUANT_FLOAD_MASS)) &&
        !(x >= 0.0)) {
        return bike_err_set(err, BIKE_EINVAL,
                            "an added load's mass is at least 0 kg (got "
                            "%.17g)",
                            x);
    }
    if (((v->quant == BIKE_QUANT_RIDER_MASS) ||
         (v->quant == BIKE_QUANT_RIDER_HEIGHT)) &&
        !(isfinite(x) && (x > 0.0))) {
        return bike_err_set(err, BIKE_EINVAL,
                            "a rider's %s is more than 0 %s (got %.17g)",
                            (v->quant == BIKE_QUANT_RIDER_MASS) ? "mass"
                                                                : "height",
                            (v->quant == BIKE_QUANT_RIDER_MASS) ? "kg" : "m",
                            x);
    }
    return BIKE_OK;
}

const char *bike_quant_var_unit(const bike_quant_var *v)
{
    if ((v->param >= 0) && (v->param < BIKE_NPARAMS)) {
        return bike_params_table()[v->param].unit;
    }
    if ((v->quant >= 0) && (v->quant < BIKE_NQUANT)) {
        return TABLE[v->quant].unit;
    }
    return "";
}

void bike_quant_read(const bike_params *p, const bike_quant_map *m,
                     double x[])
{
    size_t j;

    for (j = 0; j < m->n; j++) {
        const bike_quant_var *v = &m->v[j];
        const bike_quant_rider *r = &m->rider;
        if (v->quant == BIKE_QUANT_RIDER_MASS) {
            x[j] = r->has ? r->b.m : (double)NAN;
        } else if (v->quant == BIKE_QUANT_RIDER_HEIGHT) {
            x[j] = (r->has && r->has_height) ? r->height : (double)NAN;
        } else {
            x[j] = (v->param >= 0) ? bike_params_get(p, (size_t)v->param)
                                   : bike_quant_value(p, v->quant);
        }
    }
}

void bike_quant_rider_at(const bike_quant_map *m, const double x[],
                         bike_quant_rider *out, double *sm, double *sh)
{
    double f[2] = {1.0, 1.0}, sb[7];

    *out = m->rider;
    if (m->rider.has) {
        /* The rider bike_quant_apply joins to B (quant_tmpl.h). */
        quant_scaled_rider_d(m, x, f, sb);
        bike_body_set(&out->b, sb);
        out->height = f[1] * m->rider.height;
    }
    *sm = f[0];
    *sh = f[1];
}

void bike_quant_apply(const bike_params *base, const bike_quant_map *m,
                      const double x[], bike_params *p)
{
    quant_apply_d(base, m, x, p);
}

void bike_quant_jacobian(const bike_params *base, const bike_quant_map *m,
                         const double x[], bike_quant_jac *jac)
{
    static const double ZERO[BIKE_NPARAMS];
    dual_params b, p;
    dual xd[BIKE_QUANT_MAX_VARS];
    size_t i, j, n = m->n;

    memset(jac, 0, sizeof(*jac));
    jac->nvars = n;
    for (j = 0; j < BIKE_QUANT_MAX_VARS; j++) {
        jac->ok[j] = 1;
    }
    dual_seed(base, ZERO, &b);
    b.sin_lambda = b.cos_lambda = d_make(0.0, 0.0);
    for (j = 0; j < n; j++) {
        xd[j] = d_make(x[j], 0.0);
    }
    for (j = 0; j < n; j++) {
        xd[j].d = 1.0;
        quant_apply_dual(&b, m, xd, &p);
        for (i = 0; i < BIKE_NPARAMS; i++) {
            jac->J[i][j] = dual_at(&p, i)->d + 0.0; /* no -0 */
            jac->ok[j] = jac->ok[j] && isfinite(jac->J[i][j]);
        }
        xd[j].d = 0.0;
    }
}

void bike_quant_apply_cstep(const bike_params *base, const bike_quant_map *m,
                            const double x[], size_t j, double h,
                            double _Complex p[BIKE_NPARAMS])
{
    static const double ZERO[BIKE_NPARAMS];
    cplx_params b, out;
    double complex xc[BIKE_QUANT_MAX_VARS];
    size_t i;

    cplx_seed(base, ZERO, 0.0, &b);
    for (i = 0; i < m->n; i++) {
        xc[i] = CMPLX(x[i], (i == j) ? h : 0.0);
    }
    quant_apply_cplx(&b, m, xc, &out);
    for (i = 0; i < BIKE_NPARAMS; i++) {
        p[i] = *cplx_at(&out, i);
    }
}
