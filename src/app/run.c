/* run.c: the analyses both front ends run (see bike_run.h). */
#include "bike_run.h"

#include "bike_compare.h"

#include "bike_sim.h"
#include "bike_sim_whipple.h"

#include <math.h>
#include <stdlib.h>
#include <string.h>

void bike_run_eig_defaults(bike_run_eig_req *rq)
{
    memset(rq, 0, sizeof(*rq));
    rq->from = BIKE_RUN_EIG_FROM;
    rq->to = BIKE_RUN_EIG_TO;
    rq->points = BIKE_SWEEP_POINTS;
    bike_uncert_defaults(&rq->uo);
}

int bike_run_eig_budget(const bike_run_eig_req *rq, bike_run_budget *b)
{
    b->need = (double)rq->points;
    b->bound = BIKE_RUN_EIG_POINTS_BOUND;
    b->memory = b->need * BIKE_RUN_EIG_POINT_MEMORY;
    b->file = b->need * BIKE_RUN_EIG_POINT_FILE;
    b->seconds = b->need * BIKE_RUN_EIG_POINT_SECONDS;
    return !(b->need > b->bound);
}

int bike_run_lean_model(const bike_design *d, double k9, double c9,
                        bike_lean *L, bike_err *err)
{
    const bike_design_rider *r = &d->rider;
    bike_rider_status rs = bike_io_rider_status(d);
    int st = BIKE_OK;

    memset(L, 0, sizeof(*L));
    if ((rs != BIKE_RIDER_RIDDEN) && (rs != BIKE_RIDER_SEPARATE)) {
        return bike_err_set(err, BIKE_EINVAL,
                            "the leaning-rider model needs the design's "
                            "rider described (\"rider\" with its body and "
                            "\"upper_body\", as import --rider writes it); "
                            "this design is %s",
                            (rs == BIKE_RIDER_NONE_RULE) ? "without rider"
                                                         : "with its rider "
                                                           "lumped into B");
    }
    if (!r->has_upper) {
        return bike_err_set(err, BIKE_EINVAL,
                            "\"rider\": the leaning-rider model needs its "
                            "\"upper_body\" (the part that leans and its "
                            "\"hinge\")");
    }
    if (rs == BIKE_RIDER_RIDDEN) {
        L->p = d->p;
    } else {
        bike_design *q = malloc(sizeof(*q));
        if (q == NULL) {
            return bike_err_set(err, BIKE_ENOMEM, "out of memory");
        }
        st = bike_io_design_swap_rider(d, q, err);
        L->p = q->p;
        free(q);
    }
    L->upper.m = r->upper_mass;
    L->upper.x = r->upper_c[0];
    L->upper.z = r->upper_c[2];
    L->upper.Ixx = r->upper_inertia[0];
    L->upper.Iyy = r->upper_inertia[4];
    L->upper.Izz = r->upper_inertia[8];
    L->upper.Ixz = r->upper_inertia[2];
    L->hinge_z = r->hinge[2];
    L->k9 = k9;
    L->c9 = c9;
    return (st == BIKE_OK) ? bike_lean_check(L, err) : st;
}

/* The model of the request: the bicycle (or the leaning-rider model), or
 * its closed loop. */
static int eig_model(const bike_run_eig_req *rq, bike_lin *L, bike_err *err)
{
    bike_lin plant;
    int st;

    if (rq->lean != NULL) {
        return bike_lean_model(rq->lean, L, err);
    }
    st = bike_lin_from_whipple(rq->m, (rq->law != NULL) ? &plant : L, err);

    if ((st == BIKE_OK) && (rq->law != NULL)) {
        st = bike_lin_closed(&plant, rq->law, L, err);
    }
    return st;
}

int bike_run_eig(const bike_run_eig_req *rq, bike_run_eig_res *e,
                 bike_err *err)
{
    bike_lin *L = malloc(sizeof(*L));
    int st;

    memset(e, 0, sizeof(*e));
    e->agree = 1;
    if (L == NULL) {
        return bike_err_set(err, BIKE_ENOMEM, "out of memory");
    }
    st = eig_model(rq, L, err);
    if ((st == BIKE_OK) && (rq->speeds != NULL)) {
        st = bike_speeds_lin_grid_at(L, rq->speeds, rq->nspeeds, &e->g, err);
        if (st == BIKE_OK) {
            st = bike_speeds_lin_sweep(L, rq->from, rq->to, rq->points,
                                       &e->sweep, err);
        }
    } else if (st == BIKE_OK) {
        /* The grid and the sweep on the same points: one pass. */
        st = bike_speeds_lin_grid_sweep(L, rq->from, rq->to, rq->points,
                                        &e->g, &e->sweep, err);
    }
    if (st == BIKE_OK) {
        st = bike_speeds_lin_run(L, rq->from, rq->to, &e->sp, err);
    }
    free(L);
    if (st != BIKE_OK) {
        return st;
    }
    e->agree = bike_speeds_check_sweep(&e->sp, e->sweep.iv, e->sweep.n,
                                       rq->points,
                                       (rq->speeds != NULL) ? NULL : &e->g,
                                       &e->chk);
    if ((rq->law == NULL) && (rq->lean == NULL) && (rq->d != NULL)) {
        st = bike_compare_pair(rq->d, rq->from, rq->to, &e->pair,
                               &e->pair_sp, err);
        if (st != BIKE_OK) {
            return st;
        }
    }
    if (rq->uncertainty && (rq->law == NULL) && (rq->lean == NULL) &&
        (rq->d != NULL) && rq->d->has_uncertainty) {
        bike_uncert_opts o = rq->uo;
        o.from = rq->from;
        o.to = rq->to;
        e->u = calloc(1, sizeof(*e->u));
        if (e->u == NULL) {
            return bike_err_set(err, BIKE_ENOMEM, "out of memory");
        }
        st = bike_uncert_design(rq->d, &o, e->u, err);
    }
    return st;
}

void bike_run_eig_free(bike_run_eig_res *e)
{
    if (e != NULL) {
        bike_speeds_grid_free(&e->g);
        bike_stable_list_free(&e->sweep);
        bike_uncert_free(e->u);
        free(e->u);
        e->u = NULL;
        free(e->pair);
        e->pair = NULL;
    }
}

void bike_run_gains_defaults(bike_run_gains_req *rq)
{
    memset(rq, 0, sizeof(*rq));
    rq->fb = BIKE_RLOCUS_ROLL_RATE;
    bike_rlocus_defaults(&rq->o);
}

int bike_run_gains(const bike_run_gains_req *rq, bike_gain *g,
                   bike_err *err)
{
    return bike_gain_run(rq->m, rq->speed, rq->fb, &rq->o,
                         BIKE_SIM_DURATION, g, err);
}

int bike_run_lean_gains(const bike_lean *lean, double v,
                        bike_rlocus_feedback fb, bike_rlocus_set *set,
                        bike_err *err)
{
    bike_lin *L = malloc(sizeof(*L));
    bike_lin_ws *ws = bike_lin_ws_alloc();
    double c[BIKE_LIN_MAX_ORDER];
    int st;

    memset(set, 0, sizeof(*set));
    if ((L == NULL) || (ws == NULL)) {
        st = bike_err_set(err, BIKE_ENOMEM, "out of memory");
    } else {
        st = bike_lean_model(lean, L, err);
    }
    if (st == BIKE_OK) {
        st = bike_lin_output(L, fb, c, err);
    }
    if (st == BIKE_OK) {
        st = bike_lin_gain_set(ws, L, v,
                               (size_t)L->input_view[BIKE_LIN_T_DELTA], c,
                               set, err);
    }
    bike_lin_ws_free(ws);
    free(L);
    return st;
}

void bike_run_sim_defaults(bike_run_sim_req *rq)
{
    memset(rq, 0, sizeof(*rq));
    bike_sim_defaults(&rq->o);
}

int bike_run_sim_budget(const bike_run_sim_req *rq, bike_run_budget *b)
{
    double q = rq->o.duration / rq->o.step;

    b->need = floor(q) + 1.0;
    b->bound = BIKE_RUN_SIM_ROWS_BOUND;
    b->memory = b->need * BIKE_RUN_SIM_ROW_MEMORY;
    b->file = b->need * BIKE_RUN_SIM_ROW_FILE;
    b->seconds = b->need * BIKE_RUN_SIM_ROW_SECONDS;
    return !(q + 1.0 > b->bound);
}

int bike_run_sim_check(const bike_run_sim_req *rq, bike_err *err)
{
    bike_sim_whipple ws;
    bike_sim_system sys;
    double x[BIKE_SIM_WHIPPLE_NX];
    int st;

    /* The rule of x0 every model takes, then the nonlinear bicycle's. */
    if (bike_sim_check_x0(rq->o.x0, err) != BIKE_OK) {
        return BIKE_EINVAL;
    }
    if (!rq->nonlinear) {
        return BIKE_OK;
    }
    st = bike_sim_whipple_system(rq->p, rq->hold_speed, &ws, &sys, err);
    if (st == BIKE_OK) {
        st = bike_sim_whipple_start(&ws, &rq->o, x, err);
    }
    return (st == BIKE_OK) ? BIKE_OK : BIKE_EINVAL;
}

/* The leaning-rider model of rq with options o into s. */
static int sim_lean(const bike_run_sim_req *rq, const bike_sim_opts *o,
                    bike_response *s, bike_err *err)
{
    bike_lin *L;
    int st;

    memset(s, 0, sizeof(*s));
    if (rq->nonlinear) {
        return bike_err_set(err, BIKE_EINVAL,
                            "the leaning-rider model is linear");
    }
    L = malloc(sizeof(*L));
    if (L == NULL) {
        return bike_err_set(err, BIKE_ENOMEM, "out of memory");
    }
    st = bike_lean_model(rq->lean, L, err);
    if (st == BIKE_OK) {
        st = bike_response_run_lin(L, o, s, err);
    }
    free(L);
    s->model = "rider-lean";
    return st;
}

int bike_run_sim(const bike_run_sim_req *rq, bike_response *s,
                 bike_err *err)
{
    bike_sim_opts o = rq->o;
    int st;

    if (rq->law != NULL) {
        if ((st = bike_lin_law_check(rq->law, err)) != BIKE_OK) {
            return st;
        }
        if (rq->law->lag > 0.0) {
            return bike_err_set(err, BIKE_EINVAL,
                                "the control law's motor lag is not "
                                "simulated (eig --control-file gives the "
                                "eigenvalues with it)");
        }
        bike_response_apply_law(&o, rq->law);
    }
    if (rq->lean != NULL) {
        st = sim_lean(rq, &o, s, err);
    } else {
        st = rq->nonlinear
                 ? bike_response_run_nonlinear(rq->m, rq->p, rq->hold_speed,
                                               &o, s, err)
                 : bike_response_run(rq->m, &o, s, err);
    }
    if (rq->law != NULL) {
        s->scheduled = 1;
        s->sched = rq->law->gain;
    }
    return st;
}

double bike_run_search_eval_cost(const bike_search_config *c)
{
    return (c->scorer == BIKE_SCORER_SWEEP) ? (double)c->sweep_points : 1.0;
}

int bike_run_search_prepare(const bike_run_search_req *rq,
                            bike_search_file *sf, bike_run_budget *b,
                            bike_err *err)
{
    double evals;

    bike_search_config *c = &sf->cfg;

    if (rq->have_seed) {
        c->seed = rq->seed;
    }
    if (rq->have_starts) {
        c->starts = rq->starts;
    }
    if (rq->have_evals) {
        c->max_evals = rq->max_evals;
    }
    if (rq->have_threads) {
        sf->threads = rq->threads;
    }
    if ((rq->max_threads > 0) && (sf->threads > rq->max_threads)) {
        sf->threads = rq->max_threads;
    }
    evals = (double)c->starts * (double)c->max_evals;
    b->need = evals * bike_run_search_eval_cost(c);
    b->bound = ((rq->bound > 0.0) && (rq->bound < BIKE_RUN_SEARCH_EVALS_BOUND))
                   ? rq->bound
                   : BIKE_RUN_SEARCH_EVALS_BOUND;
    b->memory = evals * BIKE_RUN_SEARCH_EVAL_MEMORY;
    b->file = 0.0;
    b->seconds = b->need * BIKE_RUN_SEARCH_EVAL_SECONDS;
    return bike_search_check_config(c, err);
}

int bike_run_search_within(const bike_run_budget *b)
{
    return !(b->need > b->bound);
}

double bike_run_search_best(double score)
{
    return (score < BIKE_SEARCH_PENALTY) ? score : nan("");
}
