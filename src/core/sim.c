/* sim.c: time responses of a system (bike_sim.h) under an input law,
 * integrated with SUNDIALS ARKODE's explicit stepper ERKStep and the
 * Dormand-Prince 5(4) pair (Dormand & Prince 1980, J. Comput. Appl. Math.
 * 6:19-26; MATLAB ode45's method), the seed lab's integrator; and the
 * linearized bicycle x' = A(v) x + B u as one system.
 *
 * Method.  The output grid is t_i = i * step, its last point moved onto
 * the duration.  With a step of at least BIKE_SIM_DENSE_STEP (1 ms; the
 * default is 10 ms) each output time is also the integrator's stop time,
 * so rows are integrator steps, not interpolants: a row's accuracy is the
 * step's, and the rows do not move with the step-size controller's
 * choices (last-bit changes of the inputs or of the CPU change them in
 * the last bits only).  A finer grid would cost a whole step (six
 * right-hand sides) a row; there the integrator takes the steps its
 * tolerances ask for, one at a time, the duration its stop time, and the
 * rows are ARKODE's Hermite interpolant of degree 5 of each step, built
 * once a step from its derivatives at the step's end (ERKStepGetDky;
 * ARKODE's own evaluation at each output time rebuilds it, two more
 * right-hand sides a row), as accurate as the steps (tests/test_sim.c,
 * test_interpolated_rows).  The system's events are ARKODE root
 * functions, which give the time they cross zero; the run stops there and
 * the rows before it are kept.  The input law reads the system's bicycle
 * view of the state, so the same law drives every system.  ARKODE's
 * messages go to a buffer, never to stderr.
 *
 * Refused states.  ERKStep (SUNDIALS 6.4) stops at any failure of the
 * right-hand side, recoverable or not, and a Runge-Kutta step evaluates
 * trial stages beyond the solution it accepts.  A system whose domain
 * ends (the nonlinear bicycle has no front contact past 90 deg of roll)
 * therefore refuses trial states before its trajectory reaches the
 * boundary.  evolve() restarts from the last accepted step (ERKStepReset),
 * again and again, with the step limit halved each time: an
 * attempt that reaches the output time shows that only a trial stage was
 * outside; otherwise the accepted solution closes in on the boundary,
 * geometrically, and the run ends as an outcome within BIKE_SIM_REFUSE_TOL
 * output steps of it.  A run without refusals never takes this path, so
 * its rows do not depend on it.
 */
#include "bike_sim.h"

#include "bike_numeric.h"

#include <arkode/arkode_erkstep.h>
#include <math.h>
#include <nvector/nvector_serial.h>
#include <pthread.h>
#include <stdint.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>
#include <unistd.h>

/* The degree of ARKODE's Hermite interpolant between steps (its
 * default for the Dormand-Prince pair; ERKStepGetDky gives the
 * derivatives up to it). */
enum { DENSE_DEGREE = 5 };

/* Degrees to radians. */
static const double DEG = BIKE_PI / 180.0;

/* What the right-hand side needs; one per run (no global state). */
typedef struct sim_ctx {
    const bike_sim_system *sys;
    const bike_sim_opts *o;
    double limit;          /* torque limit [N m], HUGE_VAL when none */
    int law_status;        /* last failing status of the law, else 0 */
    int rhs_failed;        /* the system's right-hand side failed */
    int rhs_refused;       /* it refused a state (BIKE_SIM_REFUSED) */
    size_t nrhs;           /* right-hand sides evaluated */
    int over_budget;       /* more than o->max_rhs of them */
    double t_acc;          /* the last accepted step's time */
    int dense;             /* rows interpolated (BIKE_SIM_DENSE_STEP) */
    double law_time;       /* when it failed [s] */
    char msg[256];         /* last ARKODE error message */
    /* Dense rows (dense_evolve): the last step taken, its interpolant as
     * the derivatives at its end, and a root found in it. */
    size_t switches;       /* switching events passed */
    double tn;             /* where the last step ended (0: none yet) */
    double root;           /* the root in it (NAN: none) */
    N_Vector *dky;         /* [DENSE_DEGREE + 1] the interpolant's
                              derivatives */
    N_Vector row;          /* the state of a dense row */
} sim_ctx;

size_t bike_sim_work_bound(const bike_sim_opts *o)
{
    double rows = 1.0, w;

    if ((o->step > 0.0) && (o->duration > 0.0) &&
        isfinite(o->duration / o->step)) {
        rows = floor(o->duration / o->step) + 1.0;
    } else if (o->step > 0.0) {
        return SIZE_MAX;
    }
    w = (double)BIKE_SIM_WORK_BOUND + (double)BIKE_SIM_WORK_PER_ROW * rows;
    return (w < (double)SIZE_MAX) ? (size_t)w : SIZE_MAX;
}

void bike_sim_defaults(bike_sim_opts *o)
{
    memset(o, 0, sizeof(*o));
    o->speed = 0.0;
    o->duration = BIKE_SIM_DURATION;
    o->step = BIKE_SIM_STEP;
    o->x0[0] = 5.0 * DEG;
    o->x0[1] = -2.0 * DEG;
    o->x0[2] = 0.0;
    o->x0[3] = 0.0;
    o->rtol = BIKE_SIM_RTOL;
    o->atol = BIKE_SIM_ATOL;
    o->control = BIKE_CONTROL_NONE;
    o->gain = 0.0;
    o->torque_limit = 0.0;
    o->law = NULL;
    o->law_params = NULL;
    o->gain_at = NULL;
    o->gain_params = NULL;
}

const char *bike_sim_control_name(bike_control c)
{
    switch (c) {
    case BIKE_CONTROL_NONE:
        return "none";
    case BIKE_CONTROL_ROLL_RATE:
        return "roll-rate";
    case BIKE_CONTROL_ROLL_ANGLE:
        return "roll-angle";
    }
    return "custom";
}

int bike_sim_closed_loop(const bike_model *m, const bike_sim_opts *o,
                         double A[16], bike_err *err)
{
    double B[8];
    int col, i;

    if (o->law != NULL) {
        return bike_err_set(err, BIKE_EINVAL,
                            "closed loop: a custom law has no matrix");
    }
    bike_model_A(m, o->speed, A);
    bike_model_B(m, B);
    switch (o->control) {
    case BIKE_CONTROL_NONE:
        return BIKE_OK;
    case BIKE_CONTROL_ROLL_RATE:
        col = 2; /* T_delta = -k phi_dot */
        break;
    case BIKE_CONTROL_ROLL_ANGLE:
        col = 0; /* T_delta = -k phi */
        break;
    default:
        return bike_err_set(err, BIKE_EINVAL, "control: unknown law %d",
                            (int)o->control);
    }
    for (i = 0; i < 4; i++) {
        A[4 * i + col] -= B[2 * i + 1] *
                          ((o->gain_at != NULL)
                               ? o->gain_at(o->speed, o->gain_params)
                               : o->gain);
    }
    return BIKE_OK;
}

/* The built-in law's gain at the full state s (its speed). */
static double gain_now(const sim_ctx *c, const double *s)
{
    const bike_sim_opts *o = c->o;
    double v;

    if (o->gain_at == NULL) {
        return o->gain;
    }
    v = (c->sys->speed != NULL) ? c->sys->speed(s, c->sys->params)
                                : o->speed;
    return o->gain_at(v, o->gain_params);
}

/* u = law(t, x), then the torque limit; x is the bicycle view of the full
 * state s.  Returns 0 or the law's status. */
static int inputs(sim_ctx *c, double t, const double x[4], const double *s,
                  double u[2])
{
    const bike_sim_opts *o = c->o;
    int st;

    u[0] = 0.0;
    u[1] = 0.0;
    if (o->law != NULL) {
        st = o->law(t, x, u, o->law_params);
        if (st != BIKE_OK) {
            c->law_status = (st < 0) ? st : BIKE_EFAIL;
            c->law_time = t;
            return c->law_status;
        }
        if (!isfinite(u[0]) || !isfinite(u[1])) {
            c->law_status = BIKE_EFAIL;
            c->law_time = t;
            return c->law_status;
        }
    } else if (o->control == BIKE_CONTROL_ROLL_RATE) {
        u[1] = -gain_now(c, s) * x[2];
    } else if (o->control == BIKE_CONTROL_ROLL_ANGLE) {
        u[1] = -gain_now(c, s) * x[0];
    }
    if (u[1] > c->limit) {
        u[1] = c->limit;
    } else if (u[1] < -c->limit) {
        u[1] = -c->limit;
    }
    return BIKE_OK;
}

/* The bicycle view of state x into v (x itself when the system has no
 * view function: then v may alias x). */
static const double *view_of(const bike_sim_system *sys, const double *x,
                             double v[4])
{
    if (sys->view == NULL) {
        return x;
    }
    sys->view(x, v, sys->params);
    return v;
}

static int rhs(realtype t, N_Vector y, N_Vector ydot, void *data)
{
    sim_ctx *c = data;
    const double *x = N_VGetArrayPointer(y);
    double *dx = N_VGetArrayPointer(ydot);
    double u[2], v[4];
    int st;

    ++c->nrhs;
    if ((c->o->max_rhs > 0) && (c->nrhs > c->o->max_rhs)) {
        c->over_budget = 1;
        return -1; /* unrecoverable: the run's work bound */
    }
    if ((c->o->progress != NULL) && (c->nrhs % BIKE_SIM_PROGRESS_RHS == 0)) {
        c->o->progress(t, c->nrhs, c->o->progress_ctx);
    }
    if (inputs(c, t, view_of(c->sys, x, v), x, u) != BIKE_OK) {
        return -1; /* unrecoverable: the integration stops */
    }
    st = c->sys->rhs(t, x, u, dx, c->sys->params);
    if (st == BIKE_SIM_REFUSED) {
        c->rhs_refused = 1;
        return -1; /* ERKStep stops on any failure; see evolve() */
    }
    if (st != BIKE_OK) {
        c->rhs_failed = 1;
        return -1;
    }
    return 0;
}

static int events(realtype t, N_Vector y, realtype *g, void *data)
{
    sim_ctx *c = data;
    const bike_sim_system *sys = c->sys;
    const double *x = N_VGetArrayPointer(y);
    double u[2], v[4];

    if (inputs(c, t, view_of(sys, x, v), x, u) != BIKE_OK) {
        return -1; /* the law failed: the integration stops */
    }
    return (sys->events(t, x, u, g, sys->params) == BIKE_OK) ? 0 : -1;
}

static void on_error(int code, const char *module, const char *function,
                     char *msg, void *data)
{
    sim_ctx *c = data;

    (void)code;
    (void)module;
    (void)snprintf(c->msg, sizeof(c->msg), "%s: %s", function, msg);
}

int bike_sim_check_x0(const double x0[4], bike_err *err)
{
    static const char *const NAME[4] = {"roll", "steer", "roll rate",
                                        "steer rate"};
    int i;

    for (i = 0; i < 4; i++) {
        if (!isfinite(x0[i]) || !(fabs(x0[i]) < BIKE_SIM_BLOWUP)) {
            const char *per = (i < 2) ? "" : "/s";
            return bike_err_key(err, BIKE_EINVAL, "x0",
                                "its %s must be finite and of magnitude "
                                "below %g rad%s (%.8g deg%s), the bound at "
                                "which a run ends as blown up",
                                NAME[i], BIKE_SIM_BLOWUP, per,
                                BIKE_SIM_BLOWUP * 180.0 / BIKE_PI, per);
        }
    }
    return BIKE_OK;
}

static int check_opts(const bike_sim_opts *o, size_t *rows, bike_err *err)
{
    double r;

    if (!isfinite(o->speed)) {
        return bike_err_set(err, BIKE_EINVAL, "speed: must be finite");
    }
    if (!isfinite(o->duration) || !(o->duration > 0.0) ||
        (o->duration > BIKE_SIM_MAX_DURATION)) {
        return bike_err_set(err, BIKE_EINVAL,
                            "duration: must be > 0 and at most %g s",
                            BIKE_SIM_MAX_DURATION);
    }
    if (!isfinite(o->step) || !(o->step > 0.0)) {
        return bike_err_set(err, BIKE_EINVAL,
                            "step: must be finite and > 0 [s]");
    }
    if (o->step > o->duration) {
        return bike_err_set(err, BIKE_EINVAL,
                            "step: must not exceed the duration (%g s)",
                            o->duration);
    }
    r = o->duration / o->step;
    if (r > (double)BIKE_SIM_MAX_ROWS) {
        return bike_err_set(err, BIKE_EINVAL,
                            "step: duration / step must be <= %d",
                            BIKE_SIM_MAX_ROWS);
    }
    if (bike_sim_check_x0(o->x0, err) != BIKE_OK) {
        return BIKE_EINVAL;
    }
    if (!isfinite(o->rtol) || !(o->rtol > 0.0)) {
        return bike_err_set(err, BIKE_EINVAL, "rtol: must be finite and > 0");
    }
    if (!isfinite(o->atol) || !(o->atol > 0.0)) {
        return bike_err_set(err, BIKE_EINVAL, "atol: must be finite and > 0");
    }
    if (o->law == NULL) {
        if ((o->control != BIKE_CONTROL_NONE) &&
            (o->control != BIKE_CONTROL_ROLL_RATE) &&
            (o->control != BIKE_CONTROL_ROLL_ANGLE)) {
            return bike_err_set(err, BIKE_EINVAL,
                                "control: unknown law %d", (int)o->control);
        }
        if (!isfinite(o->gain)) {
            return bike_err_set(err, BIKE_EINVAL, "gain: must be finite");
        }
    }
    if (isnan(o->torque_limit)) {
        return bike_err_set(err, BIKE_EINVAL,
                            "torque_limit: must be a number (<= 0 or inf: "
                            "none)");
    }
    /* Rows t_i = i step, i < k, and the last at the duration; the slack
     * keeps 5 / 0.01 = 500.00000000000006 at 500 intervals. */
    *rows = (size_t)ceil(r - 1e-9 * r) + 1;
    return BIKE_OK;
}

/* ---- outputs beside the integration ------------------------------------ */

/* A run of at least OUT_THREAD_ROWS rows with outputs, on a machine with
 * a second CPU, computes them on a thread of its own while the
 * integration goes on: a row's outputs depend on its stored time, state
 * and inputs only, so they are the same numbers as computed in line
 * (tests/test_sim.c, test_outputs_beside).  The integrator hands rows over
 * OUT_BLOCK at a time.  The outputs can cost more than the integration
 * (the nonlinear bicycle's: a solve of its dynamics and normal forces a
 * row, four times the integration at a step of 1e-4 s), so when the
 * integration ends the integrating thread computes the rows left beside
 * the worker: each takes the next OUT_BLOCK rows not yet taken
 * (outputs_take).  The first row whose outputs fail ends the run there,
 * as in line (outputs_finish): a block is taken only while no row has
 * failed, so every row before the first failure has its outputs. */
enum { OUT_THREAD_ROWS = 4096, OUT_BLOCK = 256 };

typedef struct out_worker {
    const bike_sim_system *sys;
    bike_sim_result *res;
    pthread_mutex_t mu;
    pthread_cond_t cv;
    size_t ready;      /* rows stored and handed over (mu) */
    size_t next;       /* the first row no thread has taken (mu) */
    int last;          /* no more rows will come (mu) */
    size_t failed_row; /* the first row whose outputs failed, else
                          SIZE_MAX (mu) */
    pthread_t tid;
    int on;            /* the thread runs */
} out_worker;

/* Takes the next rows [*i, *end) under w->mu, waiting for them when wait
 * (the worker) while more may come; 0 when none are left to take. */
static int outputs_take(out_worker *w, int wait, size_t *i, size_t *end)
{
    int got = 0;

    pthread_mutex_lock(&w->mu);
    while (wait && (w->ready == w->next) && !w->last &&
           (w->failed_row == SIZE_MAX)) {
        pthread_cond_wait(&w->cv, &w->mu);
    }
    if ((w->next < w->ready) && (w->failed_row == SIZE_MAX)) {
        *i = w->next;
        *end = (w->ready - w->next > OUT_BLOCK) ? w->next + OUT_BLOCK
                                                : w->ready;
        w->next = *end;
        got = 1;
    }
    pthread_mutex_unlock(&w->mu);
    return got;
}

/* The outputs of the rows taken until none are left. */
static void outputs_rows(out_worker *w, int wait)
{
    const bike_sim_system *sys = w->sys;
    bike_sim_result *res = w->res;
    size_t i, end;

    while (outputs_take(w, wait, &i, &end)) {
        for (; i < end; i++) {
            if (sys->outputs(res->t[i], &res->state[sys->n * i],
                             &res->u[2 * i], &res->y[sys->nout * i],
                             sys->params) != BIKE_OK) {
                pthread_mutex_lock(&w->mu);
                if (i < w->failed_row) {
                    w->failed_row = i;
                }
                pthread_mutex_unlock(&w->mu);
                break;
            }
        }
    }
}

static void *outputs_work(void *arg)
{
    outputs_rows(arg, 1);
    return NULL;
}

/* Starts the thread when the run is worth it; w->on says whether it did
 * (without it the outputs are computed in line). */
static void outputs_start(out_worker *w, const bike_sim_system *sys,
                          bike_sim_result *res, size_t rows)
{
    memset(w, 0, sizeof(*w));
    w->failed_row = SIZE_MAX;
    if ((sys->nout == 0) || (rows < OUT_THREAD_ROWS) ||
        (sysconf(_SC_NPROCESSORS_ONLN) < 2)) {
        return;
    }
    w->sys = sys;
    w->res = res;
    w->ready = res->n;
    w->next = res->n; /* row 0 is done in line */
    if (pthread_mutex_init(&w->mu, NULL) != 0) {
        return;
    }
    if (pthread_cond_init(&w->cv, NULL) != 0) {
        pthread_mutex_destroy(&w->mu);
        return;
    }
    if (pthread_create(&w->tid, NULL, outputs_work, w) != 0) {
        pthread_cond_destroy(&w->cv);
        pthread_mutex_destroy(&w->mu);
        return;
    }
    w->on = 1;
}

/* Hands the rows stored so far to the thread (all of them when last). */
static void outputs_hand(out_worker *w, size_t n, int last)
{
    pthread_mutex_lock(&w->mu);
    w->ready = n;
    w->last = last;
    pthread_cond_signal(&w->cv);
    pthread_mutex_unlock(&w->mu);
}

/* Row res->n: time, bicycle view, inputs, state (when kept apart from the
 * view) and outputs (unless the outputs' thread w computes them).
 * Returns the outputs' status. */
static int store(const bike_sim_system *sys, bike_sim_result *res,
                 out_worker *w, double t, const double *x, const double u[2])
{
    size_t i = res->n;
    double v[4];

    res->t[i] = t;
    memcpy(&res->x[4 * i], view_of(sys, x, v), 4 * sizeof(double));
    memcpy(&res->u[2 * i], u, 2 * sizeof(double));
    if (res->state != res->x) {
        memcpy(&res->state[sys->n * i], x, sys->n * sizeof(double));
    }
    res->n = i + 1;
    if ((w != NULL) && w->on) {
        if (res->n % OUT_BLOCK == 0) {
            outputs_hand(w, res->n, 0);
        }
        return BIKE_OK;
    }
    if (sys->nout > 0) {
        return sys->outputs(t, x, u, &res->y[sys->nout * i], sys->params);
    }
    return BIKE_OK;
}

static void fail(bike_sim_result *res, double t, const char *what)
{
    res->failed = 1;
    res->fail_time = t;
    (void)snprintf(res->fail_msg, sizeof(res->fail_msg), "%s", what);
}

/* Joins the thread; a row whose outputs failed ends the run at that row,
 * whatever came after it (an event, a refusal or a failure of the
 * integration), as the outputs computed in line would have. */
static void outputs_finish(out_worker *w, bike_sim_result *res)
{
    char what[256];
    size_t k;

    if (!w->on) {
        return;
    }
    outputs_hand(w, res->n, 1);
    outputs_rows(w, 0); /* beside the worker, the rows it has not taken */
    pthread_join(w->tid, NULL);
    pthread_cond_destroy(&w->cv);
    pthread_mutex_destroy(&w->mu);
    w->on = 0;
    k = w->failed_row;
    if ((k == SIZE_MAX) || (k >= res->n)) {
        return;
    }
    res->n = k + 1;
    res->event = -1;
    res->event_time = nan("");
    res->ended = 0;
    res->refused = 0;
    res->end_time = nan("");
    res->end_msg[0] = '\0';
    (void)snprintf(what, sizeof(what), "the outputs failed at t = %.6g s",
                   res->t[k]);
    fail(res, res->t[k], what);
}

static int check_system(const bike_sim_system *sys, bike_err *err)
{
    size_t k;

    if ((sys->n < 1) || (sys->rhs == NULL)) {
        return bike_err_set(err, BIKE_EINVAL,
                            "system: needs a state dimension >= 1 and a "
                            "right-hand side");
    }
    if ((sys->n < 4) && ((sys->view == NULL) || (sys->init == NULL))) {
        return bike_err_set(err, BIKE_EINVAL,
                            "system %s: a state of dimension %zu < 4 needs "
                            "a bicycle view and an initial state function",
                            (sys->name != NULL) ? sys->name : "", sys->n);
    }
    if (sys->nevent > BIKE_SIM_MAX_EVENTS) {
        return bike_err_set(err, BIKE_EINVAL,
                            "system %s: more than %d events",
                            (sys->name != NULL) ? sys->name : "",
                            BIKE_SIM_MAX_EVENTS);
    }
    for (k = 0; (k < sys->nevent) && (sys->event_defs != NULL); k++) {
        if (sys->event_defs[k].switches && (sys->change == NULL)) {
            return bike_err_set(err, BIKE_EINVAL,
                                "system %s: event %zu switches without a "
                                "change function",
                                (sys->name != NULL) ? sys->name : "", k);
        }
    }
    if (((sys->nout > 0) && (sys->outputs == NULL)) ||
        ((sys->nevent > 0) &&
         ((sys->events == NULL) || (sys->event_defs == NULL)))) {
        return bike_err_set(err, BIKE_EINVAL,
                            "system %s: outputs or events without their "
                            "function",
                            (sys->name != NULL) ? sys->name : "");
    }
    return BIKE_OK;
}

/* The rows' arrays; the state shares x when it is the bicycle view. */
static int alloc_rows(const bike_sim_system *sys, size_t rows,
                      bike_sim_result *res)
{
    res->t = malloc(rows * sizeof(*res->t));
    res->x = malloc(4 * rows * sizeof(*res->x));
    res->u = malloc(2 * rows * sizeof(*res->u));
    res->state = ((sys->view == NULL) && (sys->n == 4))
                     ? res->x
                     : malloc(sys->n * rows * sizeof(*res->state));
    res->y = (sys->nout > 0) ? malloc(sys->nout * rows * sizeof(*res->y))
                             : NULL;
    if ((res->t == NULL) || (res->x == NULL) || (res->u == NULL) ||
        (res->state == NULL) || ((sys->nout > 0) && (res->y == NULL))) {
        return BIKE_ENOMEM;
    }
    res->cap = rows;
    return BIKE_OK;
}

/* The first event that fired and ends the run (ARKODE's root
 * information; a switching event found with it does not), else 0. */
static int which_event(void *mem, const bike_sim_system *sys)
{
    int found[BIKE_SIM_MAX_EVENTS];
    size_t k;

    if ((sys->nevent > BIKE_SIM_MAX_EVENTS) ||
        (ERKStepGetRootInfo(mem, found) != ARK_SUCCESS)) {
        return 0;
    }
    for (k = 0; k < sys->nevent; k++) {
        if ((found[k] != 0) && !sys->event_defs[k].switches) {
            return (int)k;
        }
    }
    return 0;
}

/* Whether the root ARKODE returned at t is a switching event (every
 * event found there switches): then the system rewrites the state y
 * (sys->change), the integrator restarts from it and *switched = 1.
 * Returns ARK_SUCCESS, or a negative flag when the change or the restart
 * fails (c->rhs_failed for a failed change). */
static int switch_at(void *mem, sim_ctx *c, N_Vector y, realtype t,
                     int *switched)
{
    const bike_sim_system *sys = c->sys;
    int found[BIKE_SIM_MAX_EVENTS];
    int k, first = -1;

    *switched = 0;
    if ((sys->change == NULL) ||
        (ERKStepGetRootInfo(mem, found) != ARK_SUCCESS)) {
        return ARK_SUCCESS;
    }
    for (k = 0; k < (int)sys->nevent; k++) {
        if (found[k] != 0) {
            if (!sys->event_defs[k].switches) {
                return ARK_SUCCESS; /* an end */
            }
            if (first < 0) {
                first = k;
            }
        }
    }
    if (first < 0) {
        return ARK_SUCCESS;
    }
    if (sys->change(t, N_VGetArrayPointer(y), first, sys->params) !=
        BIKE_OK) {
        c->rhs_failed = 1;
        return ARK_RHSFUNC_FAIL;
    }
    if (ERKStepReset(mem, t, y) != ARK_SUCCESS) {
        return ARK_MEM_FAIL;
    }
    c->t_acc = t;
    c->switches++;
    *switched = 1;
    return ARK_SUCCESS;
}

/* After each accepted step: its time (ERKStep reports the time of a
 * failing stage, not of the accepted solution it leaves in y). */
static int accepted(realtype t, N_Vector y, void *data)
{
    (void)y;
    ((sim_ctx *)data)->t_acc = t;
    return 0;
}

/* Whether flag is a refusal and nothing else went wrong. */
static int only_refused(const sim_ctx *c, int flag)
{
    return (flag < 0) && c->rhs_refused && (c->law_status == 0) &&
           !c->rhs_failed;
}

/* After the right-hand side refused a trial state: y holds the last
 * accepted solution (at c->t_acc, at or after the last row; ERKStep's own
 * current time is the failed stage's).  Restarts from there with the step
 * limited to half the failed one and tout a stop time, then from each
 * last accepted state with the limit halved again, until an attempt
 * reaches tout (the refusal came from a trial stage only), an event fires
 * or the limit is below BIKE_SIM_REFUSE_TOL * step: then *refused = 1,
 * *tret is the last accepted time and y its state.  Returns
 * ERKStepEvolve's flag (ARK_SUCCESS when refused). */
static int restart_refused(void *mem, sim_ctx *c, N_Vector y, double tout,
                           realtype *tret, int *refused)
{
    double h = c->o->step, hmin = BIKE_SIM_REFUSE_TOL * c->o->step;
    realtype t0, hcur = 0.0;
    int flag, k;

    (void)ERKStepGetCurrentStep(mem, &hcur);
    if ((hcur > 0.0) && (hcur < h)) {
        h = hcur;
    }
    t0 = c->t_acc;
    for (k = 0;; k++) {
        h *= 0.5;
        if ((h < hmin) || (k >= BIKE_SIM_REFUSE_HALVINGS)) {
            *refused = 1;
            *tret = t0;
            flag = ARK_SUCCESS;
            break;
        }
        c->rhs_refused = 0;
        c->msg[0] = '\0';
        if ((ERKStepReset(mem, t0, y) != ARK_SUCCESS) ||
            (ERKStepSetInitStep(mem, h) != ARK_SUCCESS) ||
            (ERKStepSetMaxStep(mem, h) != ARK_SUCCESS) ||
            (ERKStepSetStopTime(mem, tout) != ARK_SUCCESS)) {
            flag = ARK_MEM_FAIL;
            break;
        }
        flag = ERKStepEvolve(mem, tout, y, tret, ARK_NORMAL);
        if (!only_refused(c, flag)) {
            break;
        }
        t0 = c->t_acc; /* y holds the state accepted there */
    }
    (void)ERKStepSetMaxStep(mem, 0.0); /* no limit again */
    if (c->dense) {
        (void)ERKStepSetStopTime(mem, c->o->duration);
    }
    return flag;
}

/* One row of the default grid: ERKStepEvolve to tout, a stop time (see
 * restart_refused for a refused state), on through the switching events
 * on the way (switch_at).  Returns ERKStepEvolve's flag. */
static int evolve(void *mem, sim_ctx *c, N_Vector y, double tout,
                  realtype *tret, int *refused)
{
    int flag, switched;

    for (;;) {
        *refused = 0;
        (void)ERKStepSetStopTime(mem, tout);
        flag = ERKStepEvolve(mem, tout, y, tret, ARK_NORMAL);
        if (only_refused(c, flag)) {
            flag = restart_refused(mem, c, y, tout, tret, refused);
        }
        if (flag != ARK_ROOT_RETURN) {
            return flag;
        }
        flag = switch_at(mem, c, y, *tret, &switched);
        if (flag != ARK_SUCCESS) {
            return flag;
        }
        if (!switched) {
            return ARK_ROOT_RETURN;
        }
    }
}

/* The derivatives of the last step's interpolant at its end c->tn (the
 * integrator's current time): 2 (DENSE_DEGREE + 1) right-hand sides, once
 * a step, where ARKODE's own evaluation at an output time costs 2 at
 * every row (it rebuilds the quintic each time). */
static int dense_taylor(void *mem, sim_ctx *c)
{
    realtype tcur = 0.0;
    int k;

    if (ERKStepGetCurrentTime(mem, &tcur) != ARK_SUCCESS) {
        return ARK_MEM_FAIL;
    }
    c->tn = tcur;
    for (k = 0; k <= DENSE_DEGREE; k++) {
        int flag = ERKStepGetDky(mem, tcur, k, c->dky[k]);
        if (flag != ARK_SUCCESS) {
            return flag;
        }
    }
    return ARK_SUCCESS;
}

/* The step's interpolant at tn + s into c->row by Horner's rule: row =
 * dky[5], then row = dky[k] + s / (k + 1) row for k = 4 .. 0.  In plain
 * loops over the vectors' data: N_VScale and N_VLinearSum through the
 * vector's operations cost 440 instructions a call for 13 numbers, 2,300
 * a row, as much as the rest of the integration at a step of 1e-4 s.
 * Each element is N_VLinearSum_Serial's for a = 1 (its VLin1, Vaxpy or
 * VDiff, whichever b it meets: the same one addition of dky[k] and the
 * product b row), so the rows are the same bits. */
static void dense_row(sim_ctx *c, double s)
{
    double *row = N_VGetArrayPointer(c->row);
    sunindextype n = N_VGetLength(c->row), i;
    int k;

    memcpy(row, N_VGetArrayPointer(c->dky[DENSE_DEGREE]),
           (size_t)n * sizeof(double));
    for (k = DENSE_DEGREE - 1; k >= 0; k--) {
        const double *d = N_VGetArrayPointer(c->dky[k]);
        double b = s / (double)(k + 1);
        for (i = 0; i < n; i++) {
            row[i] = d[i] + b * row[i];
        }
    }
}

/* A dense row at tout (below BIKE_SIM_DENSE_STEP): one integrator step at
 * a time (ARKODE's one-step mode, the duration its stop time) until a step
 * ends at or after tout, then the step's interpolant at tout into c->row,
 * from its derivatives at the step's end (Horner's rule on the Taylor
 * polynomial: ARKODE's quintic, to rounding).  A root in a step ends the
 * rows at it (ARK_ROOT_RETURN, *tret the root) once tout passes it; a
 * refused state is handled by restart_refused() towards tout.
 * Returns an ERKStepEvolve flag as evolve(). */
static int dense_evolve(void *mem, sim_ctx *c, N_Vector y, double tout,
                        realtype *tret, int *refused)
{
    double s;
    int flag;

    *refused = 0;
    for (;;) {
        int switched;
        while ((tout > c->tn) && isnan(c->root)) {
            flag = ERKStepEvolve(mem, c->o->duration, y, tret,
                                 ARK_ONE_STEP);
            if (only_refused(c, flag)) {
                flag = restart_refused(mem, c, y, tout, tret, refused);
                if ((flag != ARK_SUCCESS) || *refused) {
                    return flag;
                }
                /* at tout, where the last step ended */
            } else if (flag == ARK_ROOT_RETURN) {
                c->root = *tret; /* y holds the state there */
            } else if (flag < 0) {
                return flag;
            }
            flag = dense_taylor(mem, c);
            if (flag != ARK_SUCCESS) {
                return flag;
            }
        }
        if (isnan(c->root) || !(tout > c->root)) {
            break;
        }
        /* The rows up to the root came from the step that found it; a
         * switching event restarts there, an end ends the rows. */
        flag = switch_at(mem, c, y, c->root, &switched);
        if (flag != ARK_SUCCESS) {
            return flag;
        }
        if (!switched) {
            *tret = c->root;
            return ARK_ROOT_RETURN;
        }
        c->tn = c->root;
        c->root = nan("");
    }
    s = tout - c->tn;
    dense_row(c, s);
    *tret = tout;
    return ARK_SUCCESS;
}

/* The last row of a run that an event or a refused state ended at t,
 * state x (ARKODE's solution there): the rows end where the run does.
 * None when t is the last row's time; a failing row (its inputs or
 * outputs) is left out, the run's end is already said. */
static void store_end(sim_ctx *c, bike_sim_result *res, out_worker *w,
                      double t, const double *x)
{
    const bike_sim_system *sys = c->sys;
    double u[2], v[4];

    if ((res->n == 0) || !(t > res->t[res->n - 1]) || (res->n >= res->cap)) {
        return;
    }
    if (inputs(c, t, view_of(sys, x, v), x, u) != BIKE_OK) {
        c->law_status = 0;
        return;
    }
    if (store(sys, res, w, t, x, u) != BIKE_OK) {
        res->n--; /* its outputs failed: not a row */
    }
}

/* The end of a run by an event (failing or not) or a refused state. */
static void end_run(bike_sim_result *res, double t, const char *what,
                    int fails)
{
    if (fails) {
        fail(res, t, what);
        return;
    }
    res->ended = 1;
    res->end_time = t;
    (void)snprintf(res->end_msg, sizeof(res->end_msg), "%s", what);
}

/* An event already past at the start (its function below zero at t = 0,
 * where root finding sees no crossing: a state that the event would have
 * ended at once) ends the run there, on its only row, as it would have
 * at its crossing.  Returns 1 when one did. */
static int start_events(const bike_sim_system *sys, const double *x,
                        const double u[2], bike_sim_result *res)
{
    double g[BIKE_SIM_MAX_EVENTS];
    char what[256];
    size_t k;

    if ((sys->nevent == 0) ||
        (sys->events(0.0, x, u, g, sys->params) != BIKE_OK)) {
        return 0;
    }
    for (k = 0; k < sys->nevent; k++) {
        if (!sys->event_defs[k].switches && (g[k] < 0.0)) {
            res->event = (int)k;
            res->event_time = 0.0;
            (void)snprintf(what, sizeof(what), "%s at t = 0 s",
                           sys->event_defs[k].what);
            end_run(res, 0.0, what, sys->event_defs[k].fails);
            return 1;
        }
    }
    return 0;
}

int bike_sim_integrate(const bike_sim_system *sys, const bike_sim_opts *o,
                       bike_sim_result *res, bike_err *err)
{
    SUNContext sctx = NULL;
    N_Vector y = NULL;
    void *mem = NULL;
    sim_ctx c;
    out_worker ow;
    size_t rows = 0, i;
    double u[2], v[4], *x, *xr;
    char what[256];
    int st;

    memset(res, 0, sizeof(*res));
    res->fail_time = nan("");
    res->event = -1;
    res->event_time = nan("");
    res->end_time = nan("");
    st = check_system(sys, err);
    if (st == BIKE_OK) {
        st = check_opts(o, &rows, err);
    }
    if (st != BIKE_OK) {
        return st;
    }
    memset(&c, 0, sizeof(c));
    c.sys = sys;
    c.o = o;
    c.limit = (o->torque_limit > 0.0) ? o->torque_limit : HUGE_VAL;
    c.dense = (o->step < BIKE_SIM_DENSE_STEP);
    res->nstate = sys->n;
    res->nout = sys->nout;
    res->out_names = sys->out_names;
    res->out_units = sys->out_units;
    if (alloc_rows(sys, rows, res) != BIKE_OK) {
        bike_sim_result_free(res);
        return bike_err_set(err, BIKE_ENOMEM, "sim: out of memory (%zu rows)",
                            rows);
    }

    if (SUNContext_Create(NULL, &sctx) != 0) {
        st = bike_err_set(err, BIKE_ENOMEM, "sim: SUNContext_Create failed");
        goto cleanup;
    }
    y = N_VNew_Serial((sunindextype)sys->n, sctx);
    if (y == NULL) {
        st = bike_err_set(err, BIKE_ENOMEM, "sim: N_VNew_Serial failed");
        goto cleanup;
    }
    x = N_VGetArrayPointer(y);
    xr = x;
    c.root = nan("");
    if (c.dense) {
        c.dky = N_VCloneVectorArray(DENSE_DEGREE + 1, y);
        c.row = N_VClone(y);
        if ((c.dky == NULL) || (c.row == NULL)) {
            st = bike_err_set(err, BIKE_ENOMEM, "sim: N_VClone failed");
            goto cleanup;
        }
        xr = N_VGetArrayPointer(c.row);
    }
    if (sys->init != NULL) {
        st = sys->init(o, x, sys->params, err);
        if (st != BIKE_OK) {
            goto cleanup;
        }
    } else {
        memset(x, 0, sys->n * sizeof(double));
        memcpy(x, o->x0, 4 * sizeof(double));
    }
    if (inputs(&c, 0.0, view_of(sys, x, v), x, u) != BIKE_OK) {
        fail(res, 0.0, "the input law failed at t = 0 s");
        goto done;
    }
    if (store(sys, res, NULL, 0.0, x, u) != BIKE_OK) {
        fail(res, 0.0, "the outputs failed at t = 0 s");
        goto done;
    }
    if (start_events(sys, x, u, res)) {
        goto done;
    }

    mem = ERKStepCreate(rhs, 0.0, y, sctx);
    if (mem == NULL) {
        st = bike_err_set(err, BIKE_ENOMEM, "sim: ERKStepCreate failed");
        goto cleanup;
    }
    if ((ERKStepSetErrHandlerFn(mem, on_error, &c) != ARK_SUCCESS) ||
        (ERKStepSetUserData(mem, &c) != ARK_SUCCESS) ||
        (ERKStepSetTableNum(mem, ARKODE_DORMAND_PRINCE_7_4_5) !=
         ARK_SUCCESS) ||
        (ERKStepSStolerances(mem, o->rtol, o->atol) != ARK_SUCCESS) ||
        (ERKStepSetMaxNumSteps(mem, BIKE_SIM_MAX_STEPS) != ARK_SUCCESS) ||
        (ERKStepSetStopTime(mem, o->duration) != ARK_SUCCESS) ||
        (ERKStepSetPostprocessStepFn(mem, accepted) != ARK_SUCCESS) ||
        ((sys->nevent > 0) &&
         ((ERKStepRootInit(mem, (int)sys->nevent, events) != ARK_SUCCESS) ||
          (ERKStepSetNoInactiveRootWarn(mem) != ARK_SUCCESS)))) {
        st = bike_err_set(err, BIKE_EFAIL, "sim: ARKODE setup failed: %s",
                          c.msg);
        goto cleanup;
    }

    outputs_start(&ow, sys, res, rows);
    for (i = 1; i < rows; i++) {
        double tout = (i + 1 == rows) ? o->duration : (double)i * o->step;
        realtype tret = 0.0;
        int flag, refused = 0;

        flag = c.dense ? dense_evolve(mem, &c, y, tout, &tret, &refused)
                       : evolve(mem, &c, y, tout, &tret, &refused);
        if (flag == ARK_ROOT_RETURN) {
            int k = which_event(mem, sys);
            res->event = k;
            res->event_time = tret;
            (void)snprintf(what, sizeof(what), "%s at t = %.6g s",
                           sys->event_defs[k].what, tret);
            end_run(res, tret, what, sys->event_defs[k].fails);
            store_end(&c, res, &ow, tret, x);
            break;
        }
        if (refused) {
            char why[192];
            if (sys->refusal != NULL) {
                why[0] = '\0';
                sys->refusal(why, sizeof(why), sys->params);
            } else {
                (void)snprintf(why, sizeof(why), "%s refused the state",
                               (sys->name != NULL) ? sys->name
                                                   : "the system");
            }
            if (snprintf(what, sizeof(what), "%s at t = %.6g s", why,
                         tret) >= (int)sizeof(what)) {
                what[sizeof(what) - 1] = '\0'; /* truncated */
            }
            res->refused = 1;
            end_run(res, tret, what, 0);
            store_end(&c, res, &ow, tret, x);
            break;
        }
        if (flag < 0) {
            realtype tcur = tret;
            (void)ERKStepGetCurrentTime(mem, &tcur);
            if (c.over_budget) {
                res->work_bound = 1;
                (void)snprintf(what, sizeof(what),
                               "the integration needed more than %zu "
                               "right-hand-side evaluations (the work bound "
                               "of this run) by t = %.6g s: the motion is "
                               "too fast for the tolerances",
                               o->max_rhs, tcur);
                fail(res, tcur, what);
            } else if (c.law_status != 0) {
                (void)snprintf(what, sizeof(what),
                               "the input law failed (%s) at t = %.6g s",
                               bike_strerror(c.law_status), c.law_time);
                fail(res, c.law_time, what);
            } else if (c.rhs_failed) {
                (void)snprintf(what, sizeof(what),
                               "the right-hand side of %s failed at t = "
                               "%.6g s",
                               (sys->name != NULL) ? sys->name : "the system",
                               tcur);
                fail(res, tcur, what);
            } else {
                char *name = ERKStepGetReturnFlagName(flag);
                if (snprintf(what, sizeof(what),
                             "ARKODE failed at t = %.6g s: %s%s%s", tcur,
                             (name != NULL) ? name : "error",
                             (c.msg[0] != '\0') ? ": " : "",
                             c.msg) >= (int)sizeof(what)) {
                    what[sizeof(what) - 1] = '\0'; /* truncated */
                }
                free(name);
                fail(res, tcur, what);
            }
            break;
        }
        if (inputs(&c, tout, view_of(sys, xr, v), xr, u) != BIKE_OK) {
            (void)snprintf(what, sizeof(what),
                           "the input law failed (%s) at t = %.6g s",
                           bike_strerror(c.law_status), tout);
            fail(res, tout, what);
            break;
        }
        if (store(sys, res, &ow, tout, xr, u) != BIKE_OK) {
            (void)snprintf(what, sizeof(what),
                           "the outputs failed at t = %.6g s", tout);
            fail(res, tout, what);
            break;
        }
    }
    outputs_finish(&ow, res);
    res->switches = c.switches;

done:
    st = BIKE_OK;
    if (res->failed) {
        st = bike_err_set(err, BIKE_EFAIL, "%s", res->fail_msg);
    }
cleanup:
    ERKStepFree(&mem);
    if (c.dky != NULL) {
        N_VDestroyVectorArray(c.dky, DENSE_DEGREE + 1);
    }
    if (c.row != NULL) {
        N_VDestroy(c.row);
    }
    if (y != NULL) {
        N_VDestroy(y);
    }
    if (sctx != NULL) {
        SUNContext_Free(&sctx);
    }
    if ((st != BIKE_OK) && (st != BIKE_EFAIL)) {
        bike_sim_result_free(res);
    }
    return st;
}

/* ---- the linear benchmark as a system ----------------------------------- */

static int linear_rhs(double t, const double *x, const double u[2],
                      double *dx, void *params)
{
    const bike_sim_linear *lin = params;
    int i, j;

    (void)t;
    for (i = 0; i < 4; i++) {
        double s = lin->B[2 * i] * u[0] + lin->B[2 * i + 1] * u[1];
        for (j = 0; j < 4; j++) {
            s += lin->A[4 * i + j] * x[j];
        }
        dx[i] = s;
    }
    return BIKE_OK;
}

/* Zero when a state reaches the blow-up bound. */
static int linear_blowup(double t, const double *x, const double u[2],
                         double *g, void *params)
{
    int i;

    (void)t;
    (void)u;
    (void)params;
    for (i = 0; i < 4; i++) {
        g[i] = BIKE_SIM_BLOWUP - fabs(x[i]);
    }
    return BIKE_OK;
}

void bike_sim_linear_system(const bike_model *m, double v,
                            bike_sim_linear *lin, bike_sim_system *sys)
{
    int i;

    memset(lin, 0, sizeof(*lin));
    bike_model_A(m, v, lin->A);
    bike_model_B(m, lin->B);
    (void)snprintf(lin->blowup_what, sizeof(lin->blowup_what),
                   "the response diverged: a state passed %g (rad, rad/s)",
                   BIKE_SIM_BLOWUP);
    for (i = 0; i < 4; i++) {
        lin->blowup[i].what = lin->blowup_what;
        lin->blowup[i].fails = 0; /* an outcome: see bike_sim.h */
    }
    memset(sys, 0, sizeof(*sys));
    sys->name = "linear benchmark";
    sys->n = 4;
    sys->rhs = linear_rhs;
    sys->nevent = 4;
    sys->event_defs = lin->blowup;
    sys->events = linear_blowup;
    sys->params = lin;
}

int bike_sim_run(const bike_model *m, const bike_sim_opts *o,
                 bike_sim_result *res, bike_err *err)
{
    bike_sim_linear lin;
    bike_sim_system sys;

    bike_sim_linear_system(m, o->speed, &lin, &sys);
    return bike_sim_integrate(&sys, o, res, err);
}

void bike_sim_result_free(bike_sim_result *res)
{
    if (res == NULL) {
        return;
    }
    if (res->state != res->x) {
        free(res->state);
    }
    free(res->t);
    free(res->x);
    free(res->u);
    free(res->y);
    res->t = NULL;
    res->x = NULL;
    res->u = NULL;
    res->state = NULL;
    res->y = NULL;
    res->n = 0;
    res->cap = 0;
}
