/* bike_winner.h: a finished search and its verified winner, what the
 * search report, summary.json and --json are made from.
 *
 * bike_winner_run takes the search result, makes the winner a design
 * (NAME_best), computes the exact stable sets of the winner and the base
 * design over [0, inf), their eigenvalues over BIKE_WINNER_PLOT_VMAX m/s
 * for the figure, and verifies the winner (bike_verify.h).  It writes
 * nothing.  Ownership: the config, the path and the search result are the
 * caller's (they must outlive w); the rest is w's: free it with
 * bike_winner_free, also after an error.
 */
#ifndef BIKE_WINNER_H
#define BIKE_WINNER_H

#include "bike_err.h"
#include "bike_io.h"
#include "bike_io_search.h"
#include "bike_search.h"
#include "bike_speeds.h"
#include "bike_verify.h"

/* Speed grid of the eigenvalue figure [m/s]. */
#define BIKE_WINNER_PLOT_VMAX 10.0
#define BIKE_WINNER_PLOT_POINTS 1001

/* What an infeasible winner fails (issue 16 item 16): one sentence per
 * constraint row it violates or for the objective it misses. */
#define BIKE_WINNER_MAX_UNMET 8

typedef struct bike_winner {
    const bike_search_file *sf;     /* the config (not owned) */
    const char *cfg_path;           /* its file (not owned) */
    const bike_search_result *r;    /* the search (not owned) */
    double seconds;                 /* wall time of the search [s] */
    bike_design best;               /* the winner as a design */
    bike_stable_set best_set;       /* exact, [0, inf) */
    bike_stable_set base_set;       /* the base design's */
    double base_x[BIKE_SEARCH_MAX_VARS]; /* the base design's variables */
    bike_speeds_grid base_grid;     /* eigenvalues for the figure */
    bike_speeds_grid best_grid;
    bike_verify v;                  /* the verification and its verdict */
    size_t nunmet;                  /* when no design met the objective and
                                       every constraint: what the winner
                                       (the best candidate) fails */
    char unmet[BIKE_WINNER_MAX_UNMET][512]; /* e.g. "mass_centre: x_T =
                                       1.18 m > w = 1 m (0 < x_T < w)" */
} bike_winner;

int bike_winner_run(const bike_search_file *sf, const char *cfg_path,
                    const bike_search_result *r, double seconds,
                    bike_winner *w, bike_err *err);

void bike_winner_free(bike_winner *w);

#endif
