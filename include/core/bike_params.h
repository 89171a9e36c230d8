/* bike_params.h: the benchmark bicycle's 26 parameters (25 of the bicycle
 * and g) and the one table that names them.
 *
 * Names, units and meanings follow Meijaard, Papadopoulos, Ruina & Schwab
 * (2007), Proc. R. Soc. A 463:1955-1982, Table 1 and Section 3.  JSON keys,
 * search variables, bounds and report tables all come from this table.
 * Coordinates: x forward, z down (so heights above the ground are -z).
 */
#ifndef BIKE_PARAMS_H
#define BIKE_PARAMS_H

#include <stddef.h>

#include "bike_err.h"

typedef struct bike_params {
    double w;      /* wheelbase [m] */
    double c;      /* trail [m] */
    double lambda; /* steer axis tilt from vertical [rad] */
    double g;      /* gravitational acceleration [m/s^2] */
    double rR;     /* rear wheel radius [m] */
    double rF;     /* front wheel radius [m] */
    double mR;     /* rear wheel mass [kg] */
    double mB;     /* rear frame and rider mass [kg] */
    double mH;     /* front frame (handlebar and fork) mass [kg] */
    double mF;     /* front wheel mass [kg] */
    double xB;     /* rear frame mass centre, x [m] */
    double zB;     /* rear frame mass centre, z [m] (negative: up) */
    double xH;     /* front frame mass centre, x [m] */
    double zH;     /* front frame mass centre, z [m] */
    double IRxx;   /* rear wheel radial (diametral) inertia [kg m^2] */
    double IRyy;   /* rear wheel spin inertia [kg m^2] */
    double IBxx;   /* rear frame inertia about x [kg m^2] */
    double IByy;   /* rear frame inertia about y [kg m^2] */
    double IBzz;   /* rear frame inertia about z [kg m^2] */
    double IBxz;   /* rear frame product of inertia xz [kg m^2] */
    double IHxx;   /* front frame inertia about x [kg m^2] */
    double IHyy;   /* front frame inertia about y [kg m^2] */
    double IHzz;   /* front frame inertia about z [kg m^2] */
    double IHxz;   /* front frame product of inertia xz [kg m^2] */
    double IFxx;   /* front wheel radial (diametral) inertia [kg m^2] */
    double IFyy;   /* front wheel spin inertia [kg m^2] */
} bike_params;

#define BIKE_NPARAMS 26

/* The members of bike_params in order (the order of bike_params_table), as
 * an X-macro: X(name) once per member.  The core's templates (model_tmpl.h,
 * quant_tmpl.h) build their dual-number and complex parameter structs from
 * it. */
#define BIKE_PARAMS_FIELDS(X)                                                \
    X(w) X(c) X(lambda) X(g) X(rR) X(rF) X(mR) X(mB) X(mH) X(mF) X(xB)     \
    X(zB) X(xH) X(zH) X(IRxx) X(IRyy) X(IBxx) X(IByy) X(IBzz) X(IBxz)      \
    X(IHxx) X(IHyy) X(IHzz) X(IHxz) X(IFxx) X(IFyy)

/* What a parameter measures; used for units, plots and sanity rules. */
typedef enum bike_param_kind {
    BIKE_KIND_LENGTH,
    BIKE_KIND_ANGLE,
    BIKE_KIND_ACCEL,
    BIKE_KIND_MASS,
    BIKE_KIND_INERTIA
} bike_param_kind;

typedef struct bike_param_info {
    const char *name;        /* JSON key, as in Meijaard et al. 2007 */
    size_t offset;           /* offsetof(bike_params, field) */
    bike_param_kind kind;
    const char *unit;        /* SI unit as text, e.g. "kg m^2" */
    const char *description; /* one line */
} bike_param_info;

/* The table, in the order of the struct (and of Table 1 grouped by body). */
const bike_param_info *bike_params_table(void);

/* Index of the parameter called name, or -1. */
int bike_params_find(const char *name);

/* A unit as words write it: "" for a quantity without one (NULL, "" or
 * "1", the tables' unit of a ratio or a probability), else unit (reports
 * then write nothing after the number, an empty unit cell). */
const char *bike_params_unit_text(const char *unit);

/* Pointer to parameter i (0 <= i < BIKE_NPARAMS) of p. */
double *bike_params_at(bike_params *p, size_t i);
double bike_params_get(const bike_params *p, size_t i);

/* Meijaard et al. 2007, Table 1. */
void bike_params_benchmark(bike_params *p);

/* The two-mass-skate bicycle, Kooijman et al. 2011, Science 332:339-342,
 * Table S1 of the supplement. */
void bike_params_tms(bike_params *p);

/* Relative slack allowed in the inertia rules for rounding in input files. */
#define BIKE_INERTIA_RTOL 1e-9

/* Checks that p describes bodies that can exist: every value finite, w > 0,
 * g > 0, |lambda| < pi/2 (with a hint when the value reads as degrees),
 * the frames' mass centres not below the ground (zB, zH <= 0 for a body
 * with mass: z points down), radii >= 0, masses >= 0 with a positive total,
 * each body's inertia tensor positive semi-definite with its principal
 * moments obeying the triangle inequality (within BIKE_INERTIA_RTOL), a
 * massless body without inertia, and a zero-radius wheel (a skate) without
 * spin inertia.  On failure err names the parameter and the rule. */
int bike_params_check(const bike_params *p, bike_err *err);

/* The inertia rules of bike_params_check for one rigid body named body
 * ("the rider"): mass m, inertia [[xx, 0, xz], [0, yy, 0], [xz, 0, zz]]
 * positive semi-definite with its principal moments obeying the triangle
 * inequality (within BIKE_INERTIA_RTOL), no inertia without mass.
 * BIKE_EINVAL with the rule. */
int bike_params_check_inertia(const char *body, double m, double xx,
                              double yy, double zz, double xz,
                              bike_err *err);

/* ---- measured data ------------------------------------------------------
 * Measured inertia tensors are imperfect: the bicycles measured by Moore
 * (BicycleParameters package; Moore 2012, PhD thesis, UC Davis) miss the
 * triangle inequality by up to 2.3 % of the largest principal moment, more
 * than the stated uncertainties (the compound-pendulum yy and the
 * torsional-pendulum xx, zz come from different rigs).  The measured-data
 * rule accepts a body whose excess (the largest principal moment minus the
 * sum of the other two) is at most
 *     max(BIKE_MEASURED_NSIGMA * sigma, BIKE_MEASURED_FRAC * largest),
 * sigma being the first-order standard deviation of the excess from the
 * parameters' standard deviations (taken as independent), and reports it.
 * Every other rule stays as strict as bike_params_check.  Candidates made
 * by the search are always checked strictly. */
#define BIKE_MEASURED_NSIGMA 3.0
#define BIKE_MEASURED_FRAC 0.03

/* The four bodies: rear wheel, front wheel, rear frame, front frame. */
#define BIKE_PARAMS_NBODIES 4

typedef struct bike_params_violation {
    const char *body;  /* "rear frame", ... (static text) */
    const char *key;   /* the moment that is too large: IByy, or IBxx for the
                          x-z plane's larger principal moment */
    double moments[3]; /* principal moments: x-z larger, x-z smaller, yy
                          [kg m^2] */
    double excess;     /* largest minus the sum of the other two, > 0 */
    double sigma;      /* its standard deviation (0: no uncertainties) */
    double tolerance;  /* the rule's bound [kg m^2] */
    int beyond;        /* 1: excess > tolerance (allowed as unphysical) */
} bike_params_violation;

/* bike_params_check with the measured-data rule for the triangle
 * inequality.  sigma (may be NULL) holds the standard deviations in table
 * order (finite, >= 0).  A body within the rule is accepted and listed in
 * viol[0 .. *nviol - 1]; beyond it the check fails (BIKE_EINVAL naming the
 * key, the moments, the excess and the tolerance), unless
 * allow_unphysical is set, when it is listed too with beyond = 1. */
int bike_params_check_measured(const bike_params *p, const double *sigma,
                               int allow_unphysical,
                               bike_params_violation viol[BIKE_PARAMS_NBODIES],
                               size_t *nviol, bike_err *err);

/* The text of an accepted violation v: the body, its principal moments,
 * the excess and the tolerance, and why it was accepted, into buf;
 * returns buf. */
const char *bike_params_violation_text(char *buf, size_t cap,
                                       const bike_params_violation *v);

/* Total mass and mass centre (Meijaard et al. 2007, eq. A1-A3). */
double bike_params_total_mass(const bike_params *p);
void bike_params_total_com(const bike_params *p, double *xT, double *zT);

#endif
