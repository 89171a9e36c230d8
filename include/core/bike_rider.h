/* bike_rider.h: a Yeadon rider (bike_yeadon.h) placed on a bicycle and
 * combined with its rear frame.
 *
 * The placement is that of BicycleParameters (J. K. Moore,
 * moorepants/BicycleParameters, rider.py; Moore 2012, PhD thesis, UC
 * Davis, "Human control of a bicycle", chapter on the rider): the bottom
 * of the pelvis (the body frame's origin) on the top of the seat post,
 * the feet at the bottom bracket, the hands on the grips, the rider
 * symmetric about the bicycle's plane, its somersault (the pelvis's
 * forward lean) and the two sagittal spine joints given, the hips, knees,
 * shoulders and elbows solved.  From the bicycle's fit geometry (the raw
 * measurement file's hbb, lcs, lsp, lst, lamst, whb, LhbR, LhbF) and its
 * benchmark parameters (rR, rF, w), in the benchmark frame (origin at the
 * rear contact point, x forward, y to the right, z down):
 *   rear hub (0, -rR), front hub (w, -rF);
 *   bottom bracket (sqrt(lcs^2 - (rR - hbb)^2), -hbb);
 *   seat = bottom bracket - (lsp + lst) (cos lamst, sin lamst);
 *   grips at y = -+whb / 2, in the plane at distance
 *   sqrt(LhbR^2 - whb^2 / 4) from the rear hub and sqrt(LhbF^2 - whb^2 / 4)
 *   from the front hub, above the line through the hubs.
 * The body frame is turned so that its z is up and its y backwards:
 * x_bike = -y_body, y_bike = -x_body, z_bike = -z_body.
 *
 * The equations are solved in closed form (BicycleParameters solves the
 * same ten with scipy's fsolve from a guess).  The leg is two links in the
 * plane of the hip: the thigh (Lj3L) and the shank with the foot up to the
 * heel (Lj5L + Lj6L - Lj3L), reaching the bottom bracket with the knee
 * flexion in [0, pi]; the arm is two links from the shoulder joint centre:
 * the upper arm (La2L) and the forearm with the hand up to the base of the
 * thumb (La4L + La5L - La2L), reaching the grip with the elbow's
 * extension in [-pi, 0] and the elbow's hinge axis horizontal (the
 * package's tenth equation), on the side of the body's x axis.  When a
 * link pair cannot reach its target, or an input gives no geometry, the
 * placement fails and says which measurement and by how much (where the
 * package's fsolve returns the unconverged posture without a word).
 * No I/O.
 */
#ifndef BIKE_RIDER_H
#define BIKE_RIDER_H

#include <stddef.h>

#include "bike_err.h"
#include "bike_measure.h"
#include "bike_params.h"
#include "bike_yeadon.h"

/* The fit geometry, in the order of bike_rider_fit_table(). */
enum {
    BIKE_RIDER_HBB = 0, /* bottom bracket height [m] */
    BIKE_RIDER_LCS,     /* chain stay length [m] */
    BIKE_RIDER_LSP,     /* seat post length [m] */
    BIKE_RIDER_LST,     /* seat tube length [m] */
    BIKE_RIDER_LAMST,   /* seat tube angle from the horizontal [rad] */
    BIKE_RIDER_WHB,     /* handlebar width (between the grips) [m] */
    BIKE_RIDER_LHBR,    /* rear hub to a grip [m] */
    BIKE_RIDER_LHBF,    /* front hub to a grip [m] */
    BIKE_RIDER_NFIT
};

typedef struct bike_rider_fit_info {
    const char *name; /* as in the package's raw files: "hbb" */
    const char *unit;
    const char *meaning;
} bike_rider_fit_info;

const bike_rider_fit_info *bike_rider_fit_table(void);
int bike_rider_fit_find(const char *name); /* index or -1 */

typedef struct bike_rider_fit {
    double x[BIKE_RIDER_NFIT];
} bike_rider_fit;

/* Largest distance [m] between a hand and its grip or a foot and the
 * bottom bracket that the placed rider may show (the closed form gives
 * rounding, ~1e-15 m; more means the solution is wrong). */
#define BIKE_RIDER_RESIDUAL_TOL 1e-9

/* Where the placement failed (bike_rider.fail). */
typedef enum bike_rider_failure {
    BIKE_RIDER_OK = 0,
    BIKE_RIDER_BAD_INPUT, /* a value out of its domain (key named) */
    BIKE_RIDER_LEGS,      /* the bottom bracket out of the legs' reach */
    BIKE_RIDER_GRIPS,     /* LhbR, LhbF and whb give no grip position */
    BIKE_RIDER_ARMS,      /* the grips out of the arms' reach */
    BIKE_RIDER_JOINT      /* a solved angle outside its range */
} bike_rider_failure;

typedef struct bike_rider {
    bike_yeadon_human human; /* placed; the posture is human.cfg */
    /* The rider in the benchmark frame: the whole 3-d body, and as the
     * benchmark sees it (the plane of symmetry; y, Ixy, Iyz are zero to
     * rounding for the symmetric rider). */
    bike_yeadon_mass body;
    bike_body B;
    /* The part that leans in the leaning-rider model (bike_lean.h): the
     * pelvis, thorax, chest-head and arms (segments P, T, C, A1, A2, B1,
     * B2), on a hinge through the seat (the bottom of the pelvis); the
     * legs (J1, J2, K1, K2) stay with the rear frame.  This is Moore
     * 2012's split: his upper body of 48.816 kg on a hinge 1.0114 m above
     * the ground for Jason on the Browser, which is the Browser's seat
     * height, hbb + (lsp + lst) sin(lamst) (parameter_dicts.py,
     * mooreriderlean2012_browser_jason). */
    bike_yeadon_mass upper_body;
    bike_body upper;
    double hinge[3]; /* a point of the hinge (the seat) [m] */
    /* Targets and what the posture reaches, benchmark frame [m]. */
    double seat[3], bottom_bracket[3], grip[2][3]; /* [0] left, [1] right */
    double hand[2][3], foot[2][3];
    double residual; /* largest hand-grip or foot-bracket distance in the
                        plane the equations hold [m] */
    /* On failure: what failed, the fit key or measurement at fault (-1:
     * none) and by how much the reach falls short [m] (0: not a reach). */
    bike_rider_failure fail;
    int fit_key;
    int meas_key;
    int cfg_key;
    double short_by;
} bike_rider;

/* Places the rider of measurements meas on the bicycle of fit geometry
 * fit and benchmark parameters bike.  cfg: the configuration file's
 * angles (somersault, PTsagittalFlexion and TCsagittalSpinalFlexion are
 * used; tilt, twist, PTbending, TCspinalTorsion, PJ1adduction and
 * PK1abduction must be 0, the rider sitting symmetric; the angles solved
 * for are replaced).  opts NULL: bike_yeadon_opts_default (opts->symmetric
 * must be 1).  Errors: BIKE_EINVAL with r->fail, the key and the
 * shortfall set and a message naming them; BIKE_EFAIL if the posture
 * found does not reach its targets within BIKE_RIDER_RESIDUAL_TOL. */
int bike_rider_place(const bike_yeadon_meas *meas, const double *cfg,
                     const bike_rider_fit *fit, const bike_params *bike,
                     const bike_yeadon_opts *opts, bike_rider *r,
                     bike_err *err);

/* The bicycle with the rider rigidly joined to its rear frame: mB, xB,
 * zB and the IB* of the combination (bike_body_combine), the other
 * parameters as they are. */
void bike_rider_combine(const bike_params *bike, const bike_rider *r,
                        bike_params *out);

/* p with the body b put into its rear frame B (sign > 0) or taken out of
 * it (sign < 0), by the parallel-axis theorem (bike_body_shift); the
 * other parameters as they are.  cov (26 x 26 row-major in table order,
 * may be NULL) is mapped to first order into cov_out (not cov): cov' = J
 * cov J^T with J the derivative of out by p (b exact, as BicycleParameters
 * keeps the rider).  BIKE_EINVAL when taking b out leaves no mass. */
int bike_rider_shift(const bike_params *p, const bike_body *b, int sign,
                     const double *cov, bike_params *out, double *cov_out,
                     bike_err *err);

/* The rider's height from the ankle joints to the top of the head [m]:
 * hip joint centre to ankle joint centre (Lj5L) plus hip joint centre to
 * the top of the head (Ls5L + Ls8L) of Yeadon's measurements as h uses
 * them.  The standing height less the ankles' height above the floor,
 * which the 95 measurements do not give (1.734 m for BicycleParameters'
 * Jason). */
double bike_rider_height(const bike_yeadon_human *h);

/* The bottom bracket of the bicycle of fit geometry fit and rear wheel
 * radius rR, benchmark frame [m]: x = sqrt(lcs^2 - (rR - hbb)^2), y = 0,
 * z = -hbb.  BIKE_EINVAL (and bb untouched) unless lcs > |rR - hbb|. */
int bike_rider_bottom_bracket(const bike_rider_fit *fit, double rR,
                              double bb[3]);

/* BIKE_EINVAL unless b is a rigid body (named what in the message, e.g.
 * "rider"): finite mass > 0 and mass centre, and the inertia rules of
 * bike_params_check_inertia. */
int bike_rider_body_check(const bike_body *b, const char *what,
                          bike_err *err);

/* Both: places the rider and gives the combined parameters.  The entry
 * point for `import --rider`. */
int bike_rider_on_bike(const bike_yeadon_meas *meas, const double *cfg,
                       const bike_rider_fit *fit, const bike_params *bike,
                       const bike_yeadon_opts *opts, bike_rider *r,
                       bike_params *combined, bike_err *err);

#endif
