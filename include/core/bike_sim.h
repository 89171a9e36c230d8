/* bike_sim.h: time responses with SUNDIALS ARKODE ERKStep and the
 * Dormand-Prince 5(4) table (MATLAB ode45's method), output on a fixed
 * time grid.
 *
 * The integrator advances a system (bike_sim_system): a state of any
 * dimension n, a right-hand side x' = f(t, x, u, params), event functions
 * whose zeros stop the run, named extra outputs, and the bicycle view of
 * its state, [phi, delta, phi_dot, delta_dot] (rad, rad/s), that input
 * laws, tables and figures read.  Every system takes the two bicycle
 * inputs u = [T_phi, T_delta] (N m).  The linearized benchmark x' = A(v) x
 * + B u, whose state is the bicycle view itself, is one instance
 * (bike_sim_linear_system, and bike_sim_run for short); a nonlinear model
 * is another, with no change to the driver.  Sign convention of the seed
 * lab: positive roll and steer are to the right.
 */
#ifndef BIKE_SIM_H
#define BIKE_SIM_H

#include <stddef.h>

#include "bike_err.h"
#include "bike_model.h"

/* An input law: writes u[2] = [T_phi, T_delta] for time t and the bicycle
 * view x = [phi, delta, phi_dot, delta_dot] of the state (so a law works
 * on any system).  Returns BIKE_OK or a negative status (the integration
 * then stops). */
typedef int (*bike_sim_law_fn)(double t, const double x[4], double u[2],
                               void *params);

/* The built-in law's gain at forward speed v [m/s] (a gain schedule, e.g.
 * bike_lin_sched_eval), for a system whose speed changes (the nonlinear
 * bicycle's, bike_sim_system.speed). */
typedef double (*bike_sim_gain_fn)(double v, void *params);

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
#define BIKE_SIM_BLOWUP 1e6 /* |x_i| beyond this [rad, rad/s] ends a run */
#define BIKE_SIM_MAX_ROWS 10000000 /* duration / step above this: EINVAL */
#define BIKE_SIM_MAX_STEPS 1000000 /* integrator steps per output interval */
/* Output steps below this [s] are interpolated between the integrator's
 * steps; from it up, every output time is a stop time (sim.c). */
#define BIKE_SIM_DENSE_STEP 1e-3

/* A run's progress, for a front end that shows it: called from the
 * integration every BIKE_SIM_PROGRESS_RHS right-hand sides with the time
 * it reached [s] and their count (work, not wall time: the same calls on
 * any machine). */
typedef void (*bike_sim_progress_fn)(double t, size_t nrhs, void *ctx);
#define BIKE_SIM_PROGRESS_RHS 1048576

/* The work bound the front ends give a run unless asked for more (sim
 * --max-work): right-hand sides, about 5 s of the nonlinear bicycle's
 * (0.7 us each, bench_whipple), where a 5 s run needs a few thousand. */
#define BIKE_SIM_WORK_BOUND 5000000
/* ... and this many more for each output row: a row ends a step, of a
 * few stages (the linear benchmark at 1 ms rows takes 8 a row), so that
 * a long run of a calm motion is not stopped by its rows alone. */
#define BIKE_SIM_WORK_PER_ROW 16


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
    bike_sim_gain_fn gain_at; /* the built-in law's gain at the system's
                                 current speed instead of gain (NULL:
                                 gain); the saturation applies the same */
    void *gain_params;
    size_t max_rhs;      /* the run's work bound: right-hand-side
                            evaluations (0: none but BIKE_SIM_MAX_STEPS
                            steps per output interval); beyond it the run
                            fails with a message saying so (the page's
                            API bounds every request's work this way) */
    bike_sim_progress_fn progress; /* NULL: none */
    void *progress_ctx;
} bike_sim_opts;

/* Defaults: v = 0, 5 s every 0.01 s, x0 = [5 deg, -2 deg, 0, 0], no
 * control, no torque limit, BIKE_SIM_RTOL/ATOL. */
void bike_sim_defaults(bike_sim_opts *o);

/* The one rule of a start x0 = [roll, steer, roll rate, steer rate]
 * [rad, rad, rad/s, rad/s], whoever gives it (sim --x0 in degrees, the
 * page's /api/sim "x0", a run's options): each value finite and of
 * magnitude below BIKE_SIM_BLOWUP, the bound at which every run ends as
 * blown up (a start there would end at once).  Every model takes such a
 * start; the nonlinear bicycle refuses besides one it cannot reach (a
 * wheel that cannot touch the ground: bike_sim_whipple_start), and its
 * run may end at once (a part on the ground).  BIKE_OK, or BIKE_EINVAL at
 * key "x0" with the rule (its bound also in degrees, as --x0 takes it). */
int bike_sim_check_x0(const double x0[4], bike_err *err);

/* BIKE_SIM_WORK_BOUND + BIKE_SIM_WORK_PER_ROW for each row of o's
 * duration and step (at most SIZE_MAX): the front ends' default bound. */
size_t bike_sim_work_bound(const bike_sim_opts *o);

/* ---- systems ------------------------------------------------------------- */

/* Inputs of every system: u = [T_phi, T_delta] [N m]. */
#define BIKE_SIM_NINPUT 2

/* Most event functions a system may have. */
#define BIKE_SIM_MAX_EVENTS 64

/* dxdt = f(t, x, u) for a state x of the system's dimension.  Returns
 * BIKE_OK, BIKE_SIM_REFUSED for a state outside the system's domain (see
 * below) or a negative status (the integration then fails). */
typedef int (*bike_sim_rhs_fn)(double t, const double *x,
                               const double u[BIKE_SIM_NINPUT], double *dxdt,
                               void *params);

/* The status of a right-hand side that refuses a state: the state lies
 * outside the system's domain (a bicycle whose front wheel cannot touch
 * the ground).  Not an error: the run ends as an outcome where the
 * trajectory leaves the domain.  The explicit integrator evaluates trial
 * stages ahead of the accepted solution, so the driver restarts from the
 * last accepted state with halved step limits until the accepted solution
 * is within BIKE_SIM_REFUSE_TOL * step of the boundary (or
 * BIKE_SIM_REFUSE_HALVINGS restarts), and ends the run there (res->ended,
 * res->refused).  An event found on the way ends the run as events do. */
#define BIKE_SIM_REFUSED 2
#define BIKE_SIM_REFUSE_TOL 1e-6
#define BIKE_SIM_REFUSE_HALVINGS 60

/* The reason of the last refusal (e.g. the model's message) into msg
 * (cap bytes). */
typedef void (*bike_sim_refusal_fn)(char *msg, size_t cap, void *params);

/* The bicycle view of a state: view = [phi, delta, phi_dot, delta_dot]. */
typedef void (*bike_sim_view_fn)(const double *x, double view[4],
                                 void *params);

/* The initial state x0 (dimension n) of a run with options o (o->x0 is
 * the initial bicycle view, o->speed the speed).  Returns BIKE_OK or
 * BIKE_EINVAL (err says why). */
typedef int (*bike_sim_init_fn)(const bike_sim_opts *o, double *x0,
                                void *params, bike_err *err);

/* The named extra outputs y[0 .. nout - 1] at a row (its time, state and
 * inputs).  On a long run it is called on a thread of its own while the
 * right-hand side runs (bike_sim_integrate): it must only read params. */
typedef int (*bike_sim_output_fn)(double t, const double *x,
                                  const double u[BIKE_SIM_NINPUT], double *y,
                                  void *params);

/* Event functions g[0 .. nevent - 1] at a state x and its inputs u (the
 * law's at t, after the torque limit): the run stops where one of them
 * crosses zero (ARKODE's root finding locates the time on the path, to
 * rounding), or, for an event that switches, changes coordinates there
 * and goes on. */
typedef int (*bike_sim_event_fn)(double t, const double *x,
                                 const double u[BIKE_SIM_NINPUT], double *g,
                                 void *params);

typedef struct bike_sim_event_def {
    const char *what; /* a sentence: "the response blew up: ..."; the
                         driver adds " at t = T s" */
    int fails;        /* 1: the run fails (BIKE_EFAIL, res->failed); 0: it
                         ends there as an outcome (BIKE_OK) */
    int switches;     /* 1: not an end: the system rewrites its state
                         there (bike_sim_system.change: other coordinates
                         of the same motion), the integrator restarts from
                         it and the run goes on (fails is then unused);
                         its function must be positive at the start and
                         after each change (the system's init and change
                         pick coordinates for which it is) */
} bike_sim_event_def;

/* At a switching event k fired at t: rewrites the state x in place.
 * Returns BIKE_OK or a negative status (the run then fails). */
typedef int (*bike_sim_change_fn)(double t, double *x, int event,
                                  void *params);

typedef struct bike_sim_system {
    const char *name;           /* e.g. "linear benchmark" */
    size_t n;                   /* state dimension (>= 1) */
    bike_sim_rhs_fn rhs;
    bike_sim_view_fn view;      /* NULL: the state's first four entries */
    bike_sim_init_fn init;      /* NULL: x0 = [o->x0, 0, ...] (n >= 4) */
    size_t nout;                /* named extra outputs */
    const char *const *out_names; /* [nout], e.g. "forward_speed" */
    const char *const *out_units; /* [nout], e.g. "m/s" */
    bike_sim_output_fn outputs;
    size_t nevent;
    const bike_sim_event_def *event_defs; /* [nevent] */
    bike_sim_event_fn events;
    bike_sim_change_fn change;  /* NULL unless an event switches */
    bike_sim_refusal_fn refusal; /* NULL: "the system refused the state" */
    /* The forward speed [m/s] of a state, for a scheduled gain
     * (bike_sim_opts.gain_at); NULL: the run's speed o->speed. */
    double (*speed)(const double *x, void *params);
    void *params;               /* passed to every callback */
} bike_sim_system;

/* The result: rows at t_i = i * step (the last row at duration).  x holds
 * the bicycle view of every row, whatever the system; state the full
 * state (the same array as x when the state is the view: the linear
 * benchmark). */
typedef struct bike_sim_result {
    size_t n;        /* rows computed (all of them unless the run ended
                        early) */
    size_t cap;      /* rows allocated */
    double *t;       /* [cap] s */
    double *x;       /* [4 cap] bicycle view rows */
    double *u;       /* [2 cap] input rows [T_phi, T_delta] */
    size_t nstate;   /* the system's state dimension */
    double *state;   /* [nstate cap] state rows (== x when the same) */
    size_t nout;     /* extra outputs */
    const char *const *out_names; /* the system's names [nout] */
    const char *const *out_units;
    double *y;       /* [nout cap] output rows (NULL when nout = 0) */
    int event;       /* the event that ended the run, -1 none */
    size_t switches; /* switching events the run went through */
    double event_time; /* [s] when it did (NAN: none) */
    int ended;       /* 1 if the run ended early as an outcome: an event
                        that does not fail, or a refused state */
    int refused;     /* 1 if a refused state ended it */
    double end_time; /* [s] when it ended (NAN: it did not) */
    char end_msg[256]; /* why, a sentence ending in " at t = T s" */
    int failed;      /* 1 if the integration stopped early */
    int work_bound;  /* 1 if o->max_rhs stopped it */
    double fail_time;/* time it stopped at [s] */
    char fail_msg[256];
} bike_sim_result;

/* Integrates sys from t = 0 under the options o (grid, tolerances, input
 * law; o->speed is for the system's init).  Returns BIKE_OK (also when an
 * event that does not fail or a refused state ended the run: res->ended),
 * BIKE_EINVAL for bad options, a start the system's init refuses or
 * a bad system (err names the option) or BIKE_EFAIL when the integration
 * fails, the law fails or a failing event fires (res->n rows are still
 * valid, res->fail_time says when).  The caller frees res with
 * bike_sim_result_free. */
int bike_sim_integrate(const bike_sim_system *sys, const bike_sim_opts *o,
                       bike_sim_result *res, bike_err *err);

void bike_sim_result_free(bike_sim_result *res);

/* The linearized benchmark at speed v as a system: state = the bicycle
 * view, x' = A(v) x + B u, events: |x_i| reaching BIKE_SIM_BLOWUP.  That
 * ends the run as an outcome (res->ended), not a failure: a linear
 * response that grows is a result (it has long left the small-angle range
 * of the model; the caller says so), and the bound only keeps the numbers
 * finite.  lin holds the parameters and must outlive sys. */
typedef struct bike_sim_linear {
    double A[16];                  /* A(v) */
    double B[8];                   /* B */
    char blowup_what[128];
    bike_sim_event_def blowup[4];
} bike_sim_linear;

void bike_sim_linear_system(const bike_model *m, double v,
                            bike_sim_linear *lin, bike_sim_system *sys);

/* bike_sim_integrate of the linear benchmark at o->speed. */
int bike_sim_run(const bike_model *m, const bike_sim_opts *o,
                 bike_sim_result *res, bike_err *err);

/* "none", "roll-rate", "roll-angle" ("custom" for other values). */
const char *bike_sim_control_name(bike_control c);

/* The closed-loop matrix A(v) - B[:, T_delta] k C of a built-in law without
 * torque limit (C picks phi_dot or phi; A(v) itself for no control), the
 * matrix of the linear response x(t) = exp(A_cl t) x0.  BIKE_EINVAL when o
 * has a custom law (err says so). */
int bike_sim_closed_loop(const bike_model *m, const bike_sim_opts *o,
                         double A[16], bike_err *err);

#endif
