/* winner.c: a finished search and its verified winner (see
 * bike_winner.h). */
#include "bike_winner.h"

#include "bike_model.h"

#include <math.h>
#include <stdio.h>
#include <string.h>

/* The exact stable set of p over [0, inf) (what `eig` reports). */
static int exact_set(const bike_params *p, bike_stable_set *s, bike_err *err)
{
    bike_model m;
    int st = bike_model_from_params(p, &m, err);

    if (st == BIKE_OK) {
        st = bike_eig_stable_exact(&m, 0.0, HUGE_VAL, s, err);
    }
    return st;
}

static int grid(const bike_params *p, bike_speeds_grid *g, bike_err *err)
{
    bike_model m;
    int st = bike_model_from_params(p, &m, err);

    if (st == BIKE_OK) {
        st = bike_speeds_grid_run(&m, 0.0, BIKE_WINNER_PLOT_VMAX,
                                  BIKE_WINNER_PLOT_POINTS, g, err);
    }
    return st;
}

/* The base design file scored as the search scores a candidate: the
 * config without variables is the base design itself (its variables'
 * base values applied would not always be: kR sets IRxx = IRyy / 2).
 * The weave frequency at its lowest stable speed is included:
 * bike_search_score computes it when the config bounds it, and an
 * unreachable bound asks for it without adding a constraint. */
static int base_eval(const bike_search_file *sf, const double x[],
                     bike_search_eval *ev, bike_err *err)
{
    bike_search_config cfg = sf->cfg;
    bike_eig_ws *ws = bike_eig_ws_alloc();

    if (ws == NULL) {
        return bike_err_set(err, BIKE_ENOMEM, "out of memory");
    }
    cfg.nvars = 0;
    if (!(cfg.max_weave_freq > 0.0)) {
        cfg.max_weave_freq = HUGE_VAL;
    }
    (void)bike_search_score(&cfg, ws, x, ev);
    bike_eig_ws_free(ws);
    return BIKE_OK;
}

/* The winner as a design file: its name, description and source. */
static void best_design(const bike_search_file *sf, const char *cfg_path,
                        const bike_search_result *r, bike_design *best)
{
    memset(best, 0, sizeof(*best));
    best->p = r->top[0].p;
    (void)snprintf(best->name, sizeof(best->name), "%.100s_best", sf->name);
    (void)snprintf(best->description, sizeof(best->description),
                   "Winner of the design search %.100s (lowest self-stable "
                   "speed)",
                   sf->name);
    (void)snprintf(best->source, sizeof(best->source),
                   "bikedesign search %.300s, seed %lu, base %.100s",
                   cfg_path, sf->cfg.seed, sf->base.name);
}

int bike_winner_run(const bike_search_file *sf, const char *cfg_path,
                    const bike_search_result *r, double seconds,
                    bike_winner *w, bike_err *err)
{
    bike_model m;
    int st;

    memset(w, 0, sizeof(*w));
    w->sf = sf;
    w->cfg_path = cfg_path;
    w->r = r;
    w->seconds = seconds;
    bike_search_base_values(&sf->cfg, w->base_x);
    best_design(sf, cfg_path, r, &w->best);
    st = exact_set(&w->best.p, &w->best_set, err);
    if (st == BIKE_OK) {
        st = exact_set(&sf->base.p, &w->base_set, err);
    }
    if (st == BIKE_OK) {
        st = base_eval(sf, w->base_x, &w->base_ev, err);
    }
    if (st == BIKE_OK) {
        st = bike_model_from_params(&w->best.p, &m, err);
    }
    if (st == BIKE_OK) {
        st = bike_verify_run(sf, &r->top[0].ev, &m, &w->best_set, &w->v,
                             err);
    }
    if (st == BIKE_OK) {
        st = grid(&sf->base.p, &w->base_grid, err);
    }
    if (st == BIKE_OK) {
        st = grid(&w->best.p, &w->best_grid, err);
    }
    return st;
}

void bike_winner_free(bike_winner *w)
{
    if (w != NULL) {
        bike_verify_free(&w->v);
        bike_speeds_grid_free(&w->base_grid);
        bike_speeds_grid_free(&w->best_grid);
    }
}
