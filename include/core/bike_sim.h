/* bike_sim.h: time response of x' = A(v) x + B u(t, x) with SUNDIALS
 * ARKODE ERKStep and the Dormand-Prince 5(4) table (MATLAB ode45's
 * method), output on a fixed time grid.
 *
 * x = [phi, delta, phi_dot, delta_dot] (rad, rad/s), u = [T_phi, T_delta]
 * (N m).  Sign convention of the seed lab: positive roll and steer are to
 * the right.
 */
#ifndef BIKE_SIM_H
#define BIKE_SIM_H

#include <stddef.h>

#include "bike_err.h"
#include "bike_model.h"

/* An input law: writes u[2] = [T_phi, T_delta] for time t and state x.
 * Returns BIKE_OK or a negative status (the integration then stops). */
typedef int (*bike_sim_law_fn)(double t, const double x[4], double u[2],
                               void *params);

/* The built-in laws. */
typedef enum bike_control {
    BIKE_CONTROL_NONE,       /* T_phi = T_delta = 0 */
    BIKE_CONTROL_ROLL_RATE,  /* T_delta = -k phi_dot  [k in N m s/rad] */
    BIKE_CONTROL_ROLL_ANGLE  /* T_delta = -k phi      [k in N m/rad] */
} bike_control;

/* Default options of the seed lab (0 to 5 s every 0.01 s) and tolerances. */
#define BIKE_SIM_DURATION 5.0
#define BIKE_SIM_STEP 0.01
#define BIKE_SIM_RTOL 1e-8
#define BIKE_SIM_ATOL 1e-10
#define BIKE_SIM_MAX_DURATION 1e4 /* [s]: bounds the integrator's work */
#define BIKE_SIM_BLOWUP 1e6 /* |x_i| beyond this [rad, rad/s] is failure */
#define BIKE_SIM_MAX_ROWS 10000000 /* duration / step above this: EINVAL */
#define BIKE_SIM_MAX_STEPS 1000000 /* integrator steps per output interval */

typedef struct bike_sim_opts {
    double speed;        /* forward speed v [m/s] */
    double duration;     /* final time [s] */
    double step;         /* output interval [s] */
    double x0[4];        /* initial state [rad, rad, rad/s, rad/s] */
    double rtol, atol;   /* integrator tolerances */
    bike_control control;
    double gain;         /* k of the feedback law */
    double torque_limit; /* |T_delta| saturation [N m]; <= 0 or inf: none */
    bike_sim_law_fn law; /* custom law (overrides control) or NULL */
    void *law_params;
} bike_sim_opts;

/* Defaults: v = 0, 5 s every 0.01 s, x0 = [5 deg, -2 deg, 0, 0], no
 * control, no torque limit, BIKE_SIM_RTOL/ATOL. */
void bike_sim_defaults(bike_sim_opts *o);

/* The result: rows at t_i = i * step (the last row at duration). */
typedef struct bike_sim_result {
    size_t n;        /* rows computed (all of them unless failed) */
    size_t cap;      /* rows allocated */
    double *t;       /* [cap] s */
    double *x;       /* [4 cap] state rows */
    double *u;       /* [2 cap] input rows [T_phi, T_delta] */
    int failed;      /* 1 if the integration stopped early */
    double fail_time;/* time it stopped at [s] */
    char fail_msg[256];
} bike_sim_result;

/* Runs the simulation.  Returns BIKE_OK, BIKE_EINVAL for bad options (err
 * names the option) or BIKE_EFAIL when the integration fails or the state
 * blows up (res->n rows are still valid, res->fail_time says when).  The
 * caller frees res with bike_sim_result_free. */
int bike_sim_run(const bike_model *m, const bike_sim_opts *o,
                 bike_sim_result *res, bike_err *err);

void bike_sim_result_free(bike_sim_result *res);

/* "none", "roll-rate", "roll-angle" ("custom" for other values). */
const char *bike_sim_control_name(bike_control c);

/* The closed-loop matrix A(v) - B[:, T_delta] k C of a built-in law without
 * torque limit (C picks phi_dot or phi; A(v) itself for no control), the
 * matrix of the linear response x(t) = exp(A_cl t) x0.  BIKE_EINVAL when o
 * has a custom law (err says so). */
int bike_sim_closed_loop(const bike_model *m, const bike_sim_opts *o,
                         double A[16], bike_err *err);

#endif
