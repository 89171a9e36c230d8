/* bike_quant.h: the design quantities: what a designer reads from a
 * design and sets on it beside the 26 parameters (a wheel's spin-inertia
 * ratio, the fork offset, the total mass, ...), as the rows of one table.
 *
 * Each row has a name, a unit and a meaning, its value (read from the
 * parameters) and, for a design variable, what setting it changes and
 * what it holds.  A set of variables (parameters of bike_params.h and
 * variable rows of the table) maps values onto a design with
 * bike_quant_apply; a search's candidates, the page's sliders and the
 * studies' grids are made that way.  The values and the mapping are
 * written once (quant_tmpl.h) and compiled for double, for dual numbers
 * (the exact derivatives: bike_quant_grad, bike_quant_jacobian) and for
 * double complex (the complex step the tests compare them with).
 *
 * This module does no I/O.  Every function is reentrant.
 */
#ifndef BIKE_QUANT_H
#define BIKE_QUANT_H

#include <stddef.h>

#include "bike_err.h"
#include "bike_measure.h"
#include "bike_params.h"

/* The load of load_mass, load_x and load_z (and of front_load_*): a
 * uniform box of these sides [m] along x, y and z unless the map gives
 * others (bike_quant_map.load_box; a search's "loads"), its
 * inertia about its centre m (b^2 + h^2) / 12, m (a^2 + h^2) / 12 and
 * m (a^2 + b^2) / 12, no product of inertia. */
#define BIKE_QUANT_LOAD_LX 0.3
#define BIKE_QUANT_LOAD_LY 0.3
#define BIKE_QUANT_LOAD_LZ 0.2

/* The rows of the table, in its order. */
typedef enum bike_quant_id {
    BIKE_QUANT_KF,          /* IFyy / (mF rF^2) */
    BIKE_QUANT_KR,          /* IRyy / (mR rR^2) */
    BIKE_QUANT_XB_FRAC,     /* xB / w */
    BIKE_QUANT_UH,          /* H's mass centre ahead of the steer axis */
    BIKE_QUANT_HH,          /* H's mass centre above the ground */
    BIKE_QUANT_HEAD_ANGLE,  /* pi/2 - lambda */
    BIKE_QUANT_FORK_OFFSET, /* rF sin(lambda) - c cos(lambda) */
    BIKE_QUANT_LOAD_MASS,   /* a load added to B: its mass (0 read) */
    BIKE_QUANT_LOAD_X,      /* its mass centre, x (xB read) */
    BIKE_QUANT_LOAD_Z,      /* its mass centre, z (zB read) */
    BIKE_QUANT_FLOAD_MASS,  /* a load added to H: its mass (0 read) */
    BIKE_QUANT_FLOAD_X,     /* its mass centre, x (xH read) */
    BIKE_QUANT_FLOAD_Z,     /* its mass centre, z (zH read) */
    BIKE_QUANT_RIDER_MASS,  /* the rider's mass (the map's rider) */
    BIKE_QUANT_RIDER_HEIGHT,/* the rider's height, ankle to crown */
    BIKE_QUANT_TOTAL_MASS,  /* mR + mB + mH + mF */
    BIKE_QUANT_XT,          /* total mass centre, x */
    BIKE_QUANT_ZT,          /* total mass centre, z */
    BIKE_NQUANT
} bike_quant_id;

typedef struct bike_quant_info {
    const char *name;    /* as in configs, studies and the API: "kF" */
    const char *unit;    /* SI, as text: "1", "m", "kg" */
    const char *meaning; /* one line: what it measures */
    int variable;        /* 1: a design variable (bike_quant_apply sets
                            it); 0: read only */
    const char *sets;    /* a variable's mapping: what setting it changes
                            and what it holds ("" when read only) */
} bike_quant_info;

/* The table: BIKE_NQUANT rows in the order of bike_quant_id. */
const bike_quant_info *bike_quant_table(void);

/* Row of the quantity called name, or -1. */
int bike_quant_find(const char *name);

/* The value of quantity q (a bike_quant_id) of p; NAN where it is not
 * defined (kF of a massless or zero-radius wheel, the mass centre of a
 * massless bicycle). */
double bike_quant_value(const bike_params *p, int q);

/* Its gradient: g[i] = dq/dp_i over the parameters (table order), exact
 * (dual numbers, the value's own formula). */
void bike_quant_grad(const bike_params *p, int q, double g[BIKE_NPARAMS]);

/* The complex step: quantity q at the complex parameters p + i h dp (for
 * h ~ 1e-30, Im / h is the derivative along dp to rounding).  For tests:
 * an independent check of bike_quant_grad. */
double _Complex bike_quant_cstep(const bike_params *p, int q,
                                 const double dp[BIKE_NPARAMS], double h);

/* ---- design variables -------------------------------------------------- */

/* A variable: one parameter, or one variable row of the table. */
typedef struct bike_quant_var {
    int param;  /* parameter index (bike_params_table), or -1 */
    int quant;  /* bike_quant_id, or -1 */
} bike_quant_var;

/* The variable called name: a parameter of the table or a variable row.
 * BIKE_ENOTFOUND otherwise, with a message that lists the rows ("unknown
 * variable (a benchmark parameter or one of kF, kR, ...)"). */
int bike_quant_var_resolve(const char *name, bike_quant_var *v,
                           bike_err *err);

/* The names of the variable rows, "kF, kR, ..." (table order), into buf
 * (always terminated); returns buf. */
const char *bike_quant_var_list(char *buf, size_t cap);

/* What else moves when v does, as a clause for documents: for a wheel's
 * mass or radius "the rear wheel's inertias follow, its I / (m r^2)
 * held", for a frame's mass its radii of gyration held, for a variable
 * row its `sets` text; "" for a parameter that moves alone. */
const char *bike_quant_var_follows(const bike_quant_var *v);

/* Whether x is a value of v: BIKE_EINVAL for load_mass or
 * front_load_mass < 0 (an added load; err's message "an added load's
 * mass is at least 0 kg") and for rider_mass or rider_height not > 0
 * ("a rider's mass is more than 0 kg"), BIKE_OK for any other value and
 * variable (their limits are the design's, bike_params_check). */
int bike_quant_var_check(const bike_quant_var *v, double x, bike_err *err);

/* Name and unit of a variable ("" for neither). */
const char *bike_quant_var_name(const bike_quant_var *v);
const char *bike_quant_var_unit(const bike_quant_var *v);

#define BIKE_QUANT_MAX_VARS 32

/* The rider a design's rear frame holds, for the variables rider_mass
 * and rider_height (the 26 parameters do not tell it apart from the
 * frame: whoever builds the map from a design with its "rider" puts it
 * here).  Benchmark frame, about the rider's mass centre. */
typedef struct bike_quant_rider {
    int has;        /* 1: B holds this rider; 0: none described (the
                       rider variables then change nothing) */
    bike_body b;    /* its mass [kg], mass centre [m] and inertia about it
                       [kg m^2] */
    int has_height; /* 1: height and the origin are known */
    double height;  /* ankle to crown [m] (bike_rider_height) */
    double ox, oz;  /* the point the rider grows about: the bottom
                       bracket [m] (the feet stay on the pedals) */
} bike_quant_rider;

/* The variables a design is set by, in order, the rider of the design
 * they are applied to (rider.has 0 for none) and the loads' boxes:
 * clear the whole map (memset) whenever one is built. */
typedef struct bike_quant_map {
    size_t n;
    bike_quant_var v[BIKE_QUANT_MAX_VARS];
    bike_quant_rider rider;
    /* The sides [m] along x, y, z of the box of the load added to B
     * ([0]) and to H ([1]); a side of 0: BIKE_QUANT_LOAD_LX, LY, LZ (set
     * them to 0, e.g. by memset, for the default box). */
    double load_box[2][3];
} bike_quant_map;

/* The rider of the design at x: the map's rider with rider_mass and
 * rider_height of x applied (bike_quant_apply's step 5); *sm and *sh the
 * factors of its mass and of its lengths (1 for a variable not in m).
 * out->has 0 when the map has no rider. */
void bike_quant_rider_at(const bike_quant_map *m, const double x[],
                         bike_quant_rider *out, double *sm, double *sh);

/* The values of m's variables at the design p: x[j] (NAN where a
 * quantity is not defined; rider_mass and rider_height are the map's
 * rider's, NAN without one).  bike_quant_apply(p, m, x) gives p back, to
 * rounding (bit for bit with parameters alone), except that kF (kR) makes
 * the wheel planar: IFxx = IFyy / 2. */
void bike_quant_read(const bike_params *p, const bike_quant_map *m,
                     double x[]);

/* The design with the variables of m at x: base with its parameter
 * variables set, then, in this order (quant_tmpl.h):
 *  1. each body's inertias follow its mass, a wheel's also its radius:
 *     when mR or rR is a variable, IRxx and IRyy scale with (mR / mR0)
 *     (rR / rR0)^2 (the wheel's I / (m r^2) held; a skate's wheel, rR0 =
 *     0, with mR / mR0 alone), the front wheel the same; when mB (mH) is
 *     a variable the rear (front) frame's four inertias scale with mB /
 *     mB0 (mH / mH0): its radii of gyration held.  An inertia that is a
 *     variable itself keeps the variable's value.  Moving a mass centre
 *     (w, xB, zB, xH, zH) leaves the inertia about it as it is;
 *  2. head_angle: lambda = pi/2 - head_angle, the fork offset held (the
 *     trail follows), the front frame turned with the fork about the
 *     front axle (its mass centre and inertia rotate with the axis);
 *  3. fork_offset: c = (rF sin(lambda) - fork_offset) / cos(lambda), the
 *     front frame's mass centre kept where it is relative to the steer
 *     axis (uH and hH held);
 *  4. in the order of m: kF: IFyy = kF mF rF^2, IFxx = IFyy / 2 (a
 *     planar wheel; kR the same for the rear wheel); xB_frac: xB =
 *     xB_frac w; uH, hH: the front frame's mass centre, uH [m] its
 *     perpendicular distance ahead of the steer axis and hH [m] its
 *     height above the ground: zH = -hH, xH = w + c - hH tan(lambda) + uH
 *     / cos(lambda), the one that is not a variable as the steps before
 *     left it (the base's unless head_angle or fork_offset moved H).
 *  5. rider_mass, rider_height: the map's rider (m->rider, the one the
 *     base's B holds) taken out of B as the steps before left it and the
 *     rider scaled put in: its mass rider_mass (its inertia in
 *     proportion: radii of gyration held), every length of it by
 *     rider_height / height about the bottom bracket (m->rider.ox, oz:
 *     the feet stay on the pedals; the saddle and the grips are taken
 *     to move with the rider, as a seat post and a stem are set), its
 *     inertia by the square of that, the posture's angles held.  Both
 *     joins are bike_body_combine's operations.  Without m->rider.has
 *     (m->rider.has_height for rider_height) the step changes nothing;
 *     a search refuses such a map (bike_search_config_check);
 *  6. load_mass, load_x, load_z: a load ADDED to the rear frame as the
 *     steps before left it (a base's B, which may hold a load of its
 *     own, cannot be taken apart: load_mass is what is added on top):
 *     a box of BIKE_QUANT_LOAD_LX x LY x LZ (or m->load_box[0]) with its
 *     centre at (load_x,
 *     load_z), or at B's mass centre for the one not a variable, joined
 *     to B by the parallel-axis theorem in the operations of
 *     bike_body_combine (the double instance gives its doubles).  A
 *     design reads load_mass 0 (a load of its own is part of B) and its
 *     place as B's mass centre; without load_mass a variable the load
 *     has no mass and load_x, load_z do nothing.  front_load_mass,
 *     front_load_x, front_load_z: the same box added to the front frame
 *     H as the steps before left it (placed in the benchmark axes after
 *     head_angle and the rest moved H: it does not turn with the fork),
 *     at H's mass centre for the place not given.
 * A later step overwrites what an earlier one set (kF sets IFyy also
 * when IFyy is a variable, which then has no effect).  p must not be
 * base. */
void bike_quant_apply(const bike_params *base, const bike_quant_map *m,
                      const double x[], bike_params *p);

/* The Jacobian of bike_quant_apply at x: J[i][j] = dp_i/dx_j (dual
 * numbers through the same code: one pass per variable).  The mapping is
 * smooth wherever it is defined; ok[j] = 0 where a derivative along x_j is
 * not finite (lambda at +-pi/2, a wheel scaled from a radius of 0 ...). */
typedef struct bike_quant_jac {
    size_t nvars;
    double J[BIKE_NPARAMS][BIKE_QUANT_MAX_VARS];
    int ok[BIKE_QUANT_MAX_VARS];
} bike_quant_jac;

void bike_quant_jacobian(const bike_params *base, const bike_quant_map *m,
                         const double x[], bike_quant_jac *jac);

/* The complex step of bike_quant_apply along the variable j: the
 * parameters (table order) of the design at x + i h e_j.  For tests. */
void bike_quant_apply_cstep(const bike_params *base, const bike_quant_map *m,
                            const double x[], size_t j, double h,
                            double _Complex p[BIKE_NPARAMS]);

#endif
