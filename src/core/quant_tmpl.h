/* quant_tmpl.h: the design quantities' values and the mapping of design
 * variables onto a design (bike_quant.h), written once for any scalar
 * type (a private template of the core, as model_tmpl.h is).
 *
 * quant.c includes it with TS = double (bike_quant_value,
 * bike_quant_apply), with dual numbers (bike_quant_grad,
 * bike_quant_jacobian) and with double complex (the complex step of the
 * tests).  Every operation is written through the macros in the order of
 * evaluation of the plain C expression it stands for, so that the double
 * instance rounds as that expression; branches test the value (real
 * part).
 *
 * Define before including (all but QIX are #undef'd at the end):
 *   TS, TP, TFN(name), T_ADD, T_SUB, T_MUL, T_DIV, T_NEG  as model_tmpl.h
 *   T_SIN(a), T_COS(a), T_TAN(a)  of a TS
 *   T_K(x)       the double constant x as a TS
 *   T_VAL(a)     the value (real part) of a, a double
 *   T_AT(p, i)   pointer to parameter i (table order) of the TP *p
 *   QIX(f)       the table index of the parameter named f (an int)
 */

#include "mass_tmpl.h"

/* A wheel's spin inertia Iyy over m r^2 (1/2 for a uniform disc, 1 for a
 * thin ring). */
static TS TFN(spin_ratio)(TS Iyy, TS m, TS r)
{
    return T_DIV(Iyy, T_MUL(T_MUL(m, r), r));
}

/* uH of p, the front frame's mass centre at height hH: its perpendicular
 * distance ahead of the steer axis, which meets the ground at x = w + c.
 * The point (xH, -hH) lies uH / cos(lambda) ahead of the axis along x at
 * that height, where the axis is at w + c - hH tan(lambda). */
static TS TFN(front_u)(const TP *p, TS hH)
{
    TS t = T_ADD(T_SUB(T_SUB(p->xH, p->w), p->c),
                 T_MUL(hH, T_TAN(p->lambda)));
    return T_MUL(t, T_COS(p->lambda));
}

/* Quantity q of p (bike_quant_id). */
static TS TFN(value)(const TP *p, int q)
{
    TS xT, zT;

    switch (q) {
    case BIKE_QUANT_KF:
        return TFN(spin_ratio)(p->IFyy, p->mF, p->rF);
    case BIKE_QUANT_KR:
        return TFN(spin_ratio)(p->IRyy, p->mR, p->rR);
    case BIKE_QUANT_XB_FRAC:
        return T_DIV(p->xB, p->w);
    case BIKE_QUANT_UH:
        return TFN(front_u)(p, T_NEG(p->zH));
    case BIKE_QUANT_HH:
        return T_NEG(p->zH);
    case BIKE_QUANT_HEAD_ANGLE:
        /* The head tube's angle from the ground. */
        return T_SUB(T_K(0.5 * BIKE_PI), p->lambda);
    case BIKE_QUANT_FORK_OFFSET:
        /* The front axle's distance from the steer axis. */
        return T_SUB(T_MUL(p->rF, T_SIN(p->lambda)),
                     T_MUL(p->c, T_COS(p->lambda)));
    case BIKE_QUANT_LOAD_MASS:
        /* A load the design has is part of B: none added. */
        return T_K(0.0);
    case BIKE_QUANT_LOAD_X:
        return p->xB;
    case BIKE_QUANT_LOAD_Z:
        return p->zB;
    case BIKE_QUANT_FLOAD_MASS:
        return T_K(0.0);
    case BIKE_QUANT_FLOAD_X:
        return p->xH;
    case BIKE_QUANT_FLOAD_Z:
        return p->zH;
    case BIKE_QUANT_TOTAL_MASS:
        return TFN(total_mass)(p);
    case BIKE_QUANT_XT:
    case BIKE_QUANT_ZT:
        TFN(mass_centre)(p, TFN(total_mass)(p), &xT, &zT);
        return (q == BIKE_QUANT_XT) ? xT : zT;
    default:
        return T_K(nan(""));
    }
}

/* The trail that gives p the fork offset f at its rF and lambda:
 * f = rF sin(lambda) - c cos(lambda) solved for c. */
static TS TFN(trail_for)(const TP *p, TS f)
{
    return T_DIV(T_SUB(T_MUL(p->rF, T_SIN(p->lambda)), f),
                 T_COS(p->lambda));
}

/* Multiplies the inertias ix[0 .. n-1] of one body by s, but those that
 * are variables themselves (var[k]). */
static void TFN(scale_inertia)(TP *p, const int ix[], size_t n, TS s,
                               const unsigned char var[BIKE_NPARAMS])
{
    size_t i;

    for (i = 0; i < n; i++) {
        if (!var[ix[i]]) {
            *T_AT(p, ix[i]) = T_MUL(*T_AT(p, ix[i]), s);
        }
    }
}

/* A wheel's inertia scale when its mass m0 -> m and radius r0 -> r: its
 * radii of gyration in proportion to its radius (I / (m r^2) held), or,
 * for a skate's wheel (r0 = 0), held as lengths. */
static TS TFN(wheel_scale)(TS m, TS m0, TS r, TS r0)
{
    TS s = T_DIV(m, m0);

    if (T_VAL(r0) > 0.0) {
        TS q = T_DIV(r, r0);
        s = T_MUL(s, T_MUL(q, q));
    }
    return s;
}

/* head_angle: the steer axis tilted to lambda with the fork and the front
 * frame turned with it about the front axle (w, -rF) by t = lambda -
 * lambda(p): H's mass centre and the x-z block of its inertia rotate by
 * R = [[cos t, sin t], [-sin t, cos t]] (x forward, z down: R turns the
 * axis' upward direction (-sin l, -cos l) to the new one), I -> R I R^T;
 * IHyy is about the axis of the turn.  The fork offset is held, so the
 * trail follows. */
static void TFN(turn_front)(TP *p, TS lambda)
{
    TS f = TFN(value)(p, BIKE_QUANT_FORK_OFFSET);
    TS t = T_SUB(lambda, p->lambda), st = T_SIN(t), ct = T_COS(t);
    TS dx = T_SUB(p->xH, p->w), dz = T_ADD(p->zH, p->rF);
    TS ixx = p->IHxx, ixz = p->IHxz, izz = p->IHzz;
    TS cc = T_MUL(ct, ct), ss = T_MUL(st, st), sc = T_MUL(st, ct);

    p->xH = T_ADD(p->w, T_ADD(T_MUL(ct, dx), T_MUL(st, dz)));
    p->zH = T_SUB(T_SUB(T_MUL(ct, dz), T_MUL(st, dx)), p->rF);
    p->IHxx = T_ADD(T_ADD(T_MUL(cc, ixx), T_MUL(T_MUL(T_K(2.0), sc), ixz)),
                    T_MUL(ss, izz));
    p->IHxz = T_ADD(T_ADD(T_NEG(T_MUL(sc, ixx)),
                          T_MUL(T_SUB(cc, ss), ixz)),
                    T_MUL(sc, izz));
    p->IHzz = T_ADD(T_SUB(T_MUL(ss, ixx), T_MUL(T_MUL(T_K(2.0), sc), ixz)),
                    T_MUL(cc, izz));
    p->lambda = lambda;
    p->c = TFN(trail_for)(p, f);
}

/* The body of mass m centred at (x, z) with inertia J (xx, yy, zz, xz
 * about its centre) joined to the body whose mass, mass centre x and z
 * and inertias xx, yy, zz, xz are *f[0] .. *f[6] (the rear frame's or the
 * front frame's): the operations of bike_body_combine (measure.c,
 * combine_c: the mass centre, then each part's inertia about it by the
 * parallel-axis theorem, the body's terms first), so that the double
 * instance gives its doubles.  A negative m with -J takes a part out. */
static void TFN(join)(TS *const f[7], TS m, TS x, TS z, const TS J[4])
{
    TS mb = *f[0], M = T_ADD(mb, m);
    TS xc, zc, bx, bz, lx, lz;

    if (!(T_VAL(M) > 0.0)) {
        return; /* nothing to place: a massless body and no load */
    }
    xc = T_DIV(T_ADD(T_MUL(mb, *f[1]), T_MUL(m, x)), M);
    zc = T_DIV(T_ADD(T_MUL(mb, *f[2]), T_MUL(m, z)), M);
    bx = T_SUB(*f[1], xc);
    bz = T_SUB(*f[2], zc);
    lx = T_SUB(x, xc);
    lz = T_SUB(z, zc);
    *f[3] = T_ADD(T_ADD(*f[3], T_MUL(T_MUL(mb, bz), bz)),
                  T_ADD(J[0], T_MUL(T_MUL(m, lz), lz)));
    *f[4] = T_ADD(
        T_ADD(*f[4], T_MUL(mb, T_ADD(T_MUL(bx, bx), T_MUL(bz, bz)))),
        T_ADD(J[1], T_MUL(m, T_ADD(T_MUL(lx, lx), T_MUL(lz, lz)))));
    *f[5] = T_ADD(T_ADD(*f[5], T_MUL(T_MUL(mb, bx), bx)),
                  T_ADD(J[2], T_MUL(T_MUL(m, lx), lx)));
    *f[6] = T_ADD(T_SUB(*f[6], T_MUL(T_MUL(mb, bx), bz)),
                  T_SUB(J[3], T_MUL(T_MUL(m, lx), lz)));
    *f[0] = M;
    *f[1] = xc;
    *f[2] = zc;
}

/* The load of mass m centred at (x, z) joined to the body *f (join): a
 * uniform box of sides box[0] x box[1] x box[2] [m] along x, y, z. */
static void TFN(add_load)(TS *const f[7], TS m, TS x, TS z,
                          const double box[3])
{
    const double LX = box[0], LY = box[1], LZ = box[2];
    TS J[4];

    J[0] = T_DIV(T_MUL(m, T_K(LY * LY + LZ * LZ)), T_K(12.0));
    J[1] = T_DIV(T_MUL(m, T_K(LX * LX + LZ * LZ)), T_K(12.0));
    J[2] = T_DIV(T_MUL(m, T_K(LX * LX + LY * LY)), T_K(12.0));
    J[3] = T_K(0.0);
    TFN(join)(f, m, x, z, J);
}

/* The rider of m scaled by rider_mass and rider_height of x: f[0] its
 * mass factor, f[1] its length factor (1 for a variable not in m), and
 * its body sb (mass, mass centre x, z about the bottom bracket, inertias
 * xx, yy, zz, xz by f[0] f[1]^2).  m->rider.has must be set. */
static void TFN(scaled_rider)(const bike_quant_map *m, const TS x[],
                              TS f[2], TS sb[7])
{
    const bike_quant_rider *r = &m->rider;
    TS fi;
    size_t i;

    f[0] = T_K(1.0);
    f[1] = T_K(1.0);
    for (i = 0; i < m->n; i++) {
        if (m->v[i].quant == BIKE_QUANT_RIDER_MASS) {
            f[0] = T_DIV(x[i], T_K(r->b.m));
        } else if ((m->v[i].quant == BIKE_QUANT_RIDER_HEIGHT) &&
                   r->has_height) {
            f[1] = T_DIV(x[i], T_K(r->height));
        }
    }
    fi = T_MUL(f[0], T_MUL(f[1], f[1]));
    sb[0] = T_MUL(f[0], T_K(r->b.m));
    sb[1] = T_ADD(T_K(r->ox), T_MUL(f[1], T_K(r->b.x - r->ox)));
    sb[2] = T_ADD(T_K(r->oz), T_MUL(f[1], T_K(r->b.z - r->oz)));
    sb[3] = T_MUL(fi, T_K(r->b.Ixx));
    sb[4] = T_MUL(fi, T_K(r->b.Iyy));
    sb[5] = T_MUL(fi, T_K(r->b.Izz));
    sb[6] = T_MUL(fi, T_K(r->b.Ixz));
}

/* rider_mass and rider_height of m at x: the map's rider taken out of
 * B and the rider scaled (scaled_rider) put in. */
static void TFN(swap_rider)(TP *p, const bike_quant_map *m, const TS x[])
{
    const bike_quant_rider *r = &m->rider;
    TS *const body[7] = {&p->mB,   &p->xB,   &p->zB,  &p->IBxx,
                         &p->IByy, &p->IBzz, &p->IBxz};
    TS f[2], sb[7], J[4];
    int any = 0;
    size_t i;

    for (i = 0; i < m->n; i++) {
        any |= (m->v[i].quant == BIKE_QUANT_RIDER_MASS) ||
               (m->v[i].quant == BIKE_QUANT_RIDER_HEIGHT);
    }
    if (!any || !r->has) {
        return; /* (the rider is read only for a rider variable) */
    }
    J[0] = T_K(-r->b.Ixx);
    J[1] = T_K(-r->b.Iyy);
    J[2] = T_K(-r->b.Izz);
    J[3] = T_K(-r->b.Ixz);
    TFN(join)(body, T_K(-r->b.m), T_K(r->b.x), T_K(r->b.z), J);
    TFN(scaled_rider)(m, x, f, sb);
    TFN(join)(body, sb[0], sb[1], sb[2], &sb[3]);
}

/* The loads of m at x added to B (load_mass, load_x, load_z) and to H
 * (front_load_*) of p, each at its body's mass centre for a place not
 * given. */
static void TFN(add_loads)(TP *p, const bike_quant_map *m, const TS x[])
{
    static const int ROW[2][3] = {
        {BIKE_QUANT_LOAD_MASS, BIKE_QUANT_LOAD_X, BIKE_QUANT_LOAD_Z},
        {BIKE_QUANT_FLOAD_MASS, BIKE_QUANT_FLOAD_X, BIKE_QUANT_FLOAD_Z}};
    TS *const body[2][7] = {
        {&p->mB, &p->xB, &p->zB, &p->IBxx, &p->IByy, &p->IBzz, &p->IBxz},
        {&p->mH, &p->xH, &p->zH, &p->IHxx, &p->IHyy, &p->IHzz, &p->IHxz}};
    size_t i, k, r;

    for (k = 0; k < 2; k++) {
        TS v[3];
        int any = 0;
        v[0] = T_K(0.0);
        v[1] = *body[k][1];
        v[2] = *body[k][2];
        for (i = 0; i < m->n; i++) {
            for (r = 0; r < 3; r++) {
                if (m->v[i].quant == ROW[k][r]) {
                    v[r] = x[i];
                    any = 1;
                }
            }
        }
        if (any) {
            static const double BOX[3] = {BIKE_QUANT_LOAD_LX,
                                          BIKE_QUANT_LOAD_LY,
                                          BIKE_QUANT_LOAD_LZ};
            const double *box = (m->load_box[k][0] > 0.0 &&
                                 m->load_box[k][1] > 0.0 &&
                                 m->load_box[k][2] > 0.0)
                                    ? m->load_box[k]
                                    : BOX;
            TFN(add_load)(body[k], v[0], v[1], v[2], box);
        }
    }
}

/* The design p with the variables of m at x, from the design b
 * (bike_quant_apply documents the rules), in six steps: the parameter
 * variables; each body's inertias following its mass and a wheel's its
 * radius; the builders' geometry (head_angle, then fork_offset); the
 * other quantities in the order of m, the front frame placed last; the
 * rider B holds scaled; the added loads joined to B and H. */
static void TFN(apply)(const TP *b, const bike_quant_map *m, const TS x[],
                       TP *p)
{
    static const int R[2] = {QIX(IRxx), QIX(IRyy)};
    static const int F[2] = {QIX(IFxx), QIX(IFyy)};
    static const int B[4] = {QIX(IBxx), QIX(IByy), QIX(IBzz), QIX(IBxz)};
    static const int H[4] = {QIX(IHxx), QIX(IHyy), QIX(IHzz), QIX(IHxz)};
    unsigned char var[BIKE_NPARAMS] = {0};
    TS uH, hH;
    int front = 0;
    size_t i;

    *p = *b;
    /* uH and hH held when only the other is a variable: the base's, or
     * as head_angle and fork_offset leave them. */
    hH = T_NEG(b->zH);
    uH = TFN(front_u)(b, hH);
    for (i = 0; i < m->n; i++) {
        int k = m->v[i].param;
        if (k >= 0) {
            *T_AT(p, k) = x[i];
            var[k] = 1;
        }
    }
    /* Inertias follow the mass (the same shape, the density scaled) and a
     * wheel's radius; at the base's values the scale is 1 exactly. */
    if ((var[QIX(mR)] || var[QIX(rR)]) && (T_VAL(b->mR) > 0.0)) {
        TFN(scale_inertia)(p, R, 2,
                           TFN(wheel_scale)(p->mR, b->mR, p->rR, b->rR),
                           var);
    }
    if ((var[QIX(mF)] || var[QIX(rF)]) && (T_VAL(b->mF) > 0.0)) {
        TFN(scale_inertia)(p, F, 2,
                           TFN(wheel_scale)(p->mF, b->mF, p->rF, b->rF),
                           var);
    }
    if (var[QIX(mB)] && (T_VAL(b->mB) > 0.0)) {
        TFN(scale_inertia)(p, B, 4, T_DIV(p->mB, b->mB), var);
    }
    if (var[QIX(mH)] && (T_VAL(b->mH) > 0.0)) {
        TFN(scale_inertia)(p, H, 4, T_DIV(p->mH, b->mH), var);
    }
    /* The builders' geometry: the head angle, then the fork offset (the
     * front frame keeps its place relative to the steer axis). */
    for (i = 0; i < m->n; i++) {
        if (m->v[i].quant == BIKE_QUANT_HEAD_ANGLE) {
            TFN(turn_front)(p, T_SUB(T_K(0.5 * BIKE_PI), x[i]));
            hH = T_NEG(p->zH);
            uH = TFN(front_u)(p, hH);
        }
    }
    for (i = 0; i < m->n; i++) {
        if (m->v[i].quant == BIKE_QUANT_FORK_OFFSET) {
            hH = T_NEG(p->zH);
            uH = TFN(front_u)(p, hH);
            p->c = TFN(trail_for)(p, x[i]);
            front = 1;
        }
    }
    for (i = 0; i < m->n; i++) {
        switch (m->v[i].quant) {
        case BIKE_QUANT_KF:
            p->IFyy = T_MUL(T_MUL(T_MUL(x[i], p->mF), p->rF), p->rF);
            p->IFxx = T_MUL(T_K(0.5), p->IFyy);
            break;
        case BIKE_QUANT_KR:
            p->IRyy = T_MUL(T_MUL(T_MUL(x[i], p->mR), p->rR), p->rR);
            p->IRxx = T_MUL(T_K(0.5), p->IRyy);
            break;
        case BIKE_QUANT_XB_FRAC:
            p->xB = T_MUL(x[i], p->w);
            break;
        case BIKE_QUANT_UH:
            uH = x[i];
            front = 1;
            break;
        case BIKE_QUANT_HH:
            hH = x[i];
            front = 1;
            break;
        default:
            break;
        }
    }
    if (front) {
        p->zH = T_NEG(hH);
        p->xH = T_ADD(T_SUB(T_ADD(p->w, p->c), T_MUL(hH, T_TAN(p->lambda))),
                      T_DIV(uH, T_COS(p->lambda)));
    }
    /* The rider B holds scaled, then loads added to B and H as the steps
     * before left them. */
    TFN(swap_rider)(p, m, x);
    TFN(add_loads)(p, m, x);
}

#undef TS
#undef TP
#undef TFN
#undef T_ADD
#undef T_SUB
#undef T_MUL
#undef T_DIV
#undef T_NEG
#undef T_SIN
#undef T_COS
#undef T_TAN
#undef T_K
#undef T_VAL
#undef T_AT
