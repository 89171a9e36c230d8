/* whipple_ode.h: a small fixed-output-grid ARKODE ERKStep loop over a
 * right-hand side callback, for tests/test_whipple.c and
 * bench/bench_whipple.c only.  It stands in for the generic system driver
 * of src/core/sim.c (issue 10), which will replace it: like bike_sim_run it
 * makes every output time a stop time, so rows are integrator steps.
 * Header-only (static functions); ARKODE's messages are discarded. */
#ifndef WHIPPLE_ODE_H
#define WHIPPLE_ODE_H

#include <arkode/arkode_erkstep.h>
#include <nvector/nvector_serial.h>
#include <stddef.h>
#include <string.h>

/* dx = f(t, x); returns 0, or nonzero to stop. */
typedef int (*wode_rhs_fn)(double t, const double *x, double *dx,
                           void *ctx);
/* Called at t = 0 and at every output time; nonzero stops the run. */
typedef int (*wode_out_fn)(double t, const double *x, void *ctx);

typedef struct wode_opts {
    double duration, step; /* output grid t_i = i step, last at duration */
    double rtol, atol;
    int table;             /* ARKODE_DORMAND_PRINCE_7_4_5, ... */
    long max_steps;        /* per output interval */
} wode_opts;

typedef struct wode_stats {
    long steps, rhs_evals;
    double t_end; /* where the run ended [s] */
} wode_stats;

typedef struct wode_ctx {
    wode_rhs_fn f;
    void *ctx;
} wode_ctx;

static int wode_rhs(realtype t, N_Vector y, N_Vector ydot, void *data)
{
    wode_ctx *c = data;

    return (c->f(t, N_VGetArrayPointer(y), N_VGetArrayPointer(ydot),
                 c->ctx) == 0)
               ? 0
               : -1;
}

static void wode_quiet(int code, const char *module, const char *function,
                       char *msg, void *data)
{
    (void)code;
    (void)module;
    (void)function;
    (void)msg;
    (void)data;
}

/* Integrates x[n] in place from t = 0.  Returns 0 when the duration was
 * reached, 1 when out() stopped it, -1 on an integrator failure (the
 * right-hand side refused a state, or too many steps). */
static int wode_run(size_t n, wode_rhs_fn f, void *ctx, double *x,
                    const wode_opts *o, wode_out_fn out, void *out_ctx,
                    wode_stats *stats)
{
    SUNContext sctx = NULL;
    N_Vector y = NULL;
    void *mem = NULL;
    wode_ctx c;
    long i, rows;
    int ret = -1;

    memset(stats, 0, sizeof(*stats));
    c.f = f;
    c.ctx = ctx;
    if ((out != NULL) && (out(0.0, x, out_ctx) != 0)) {
        return 1;
    }
    if (SUNContext_Create(NULL, &sctx) != 0) {
        return -1;
    }
    y = N_VNew_Serial((sunindextype)n, sctx);
    if (y == NULL) {
        goto done;
    }
    memcpy(N_VGetArrayPointer(y), x, n * sizeof(double));
    mem = ERKStepCreate(wode_rhs, 0.0, y, sctx);
    if ((mem == NULL) ||
        (ERKStepSetErrHandlerFn(mem, wode_quiet, NULL) != ARK_SUCCESS) ||
        (ERKStepSetUserData(mem, &c) != ARK_SUCCESS) ||
        (ERKStepSetTableNum(mem, o->table) != ARK_SUCCESS) ||
        (ERKStepSStolerances(mem, o->rtol, o->atol) != ARK_SUCCESS) ||
        (ERKStepSetMaxNumSteps(mem, o->max_steps) != ARK_SUCCESS)) {
        goto done;
    }
    rows = (long)(o->duration / o->step + 0.5);
    ret = 0;
    for (i = 1; i <= rows; i++) {
        double tout = (i == rows) ? o->duration : (double)i * o->step;
        realtype tret = 0.0;
        (void)ERKStepSetStopTime(mem, tout);
        if (ERKStepEvolve(mem, tout, y, &tret, ARK_NORMAL) < 0) {
            (void)ERKStepGetCurrentTime(mem, &tret);
            stats->t_end = tret;
            ret = -1;
            break;
        }
        stats->t_end = tret;
        memcpy(x, N_VGetArrayPointer(y), n * sizeof(double));
        if ((out != NULL) && (out(tret, x, out_ctx) != 0)) {
            ret = 1;
            break;
        }
    }
    (void)ERKStepGetNumSteps(mem, &stats->steps);
    (void)ERKStepGetNumRhsEvals(mem, &stats->rhs_evals);
done:
    ERKStepFree(&mem);
    if (y != NULL) {
        N_VDestroy(y);
    }
    SUNContext_Free(&sctx);
    return ret;
}

#endif
