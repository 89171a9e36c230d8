/* bike_response.h: a time response and what it shows, set beside what the
 * eigenvalues predict (used by `sim`, `gains`, `search`'s verification).
 *
 * bike_response_run simulates a design with a built-in control law, keeps
 * the rows (for the table and the figure, written by the report layer) and
 * reads them the way the seed lab does (decays: every moving state's peak
 * over the last quarter of the run below its peak over the first
 * quarter); it also measures what the eigenvalues predict: the growth
 * (> 0) or decay (< 0) rate of the roll-angle envelope and its
 * oscillation frequency over the last three quarters of the run (the fast
 * modes have died out by then), when the slowest mode dominates.  A
 * failed integration (blow-up) is an outcome, not an error: the rows
 * before it are kept.
 *
 * Ownership: a bike_response owns its rows (run); free it with
 * bike_response_free, also after an error.  Nothing here writes files.
 */
#ifndef BIKE_RESPONSE_H
#define BIKE_RESPONSE_H

#include <stddef.h>

#include "bike_err.h"
#include "bike_model.h"
#include "bike_numeric.h"
#include "bike_sim.h"

/* Fewest roll-angle envelope peaks (half cycles) over the last three
 * quarters of the run for a measured oscillation rate and frequency (the
 * core's measurement, bike_num_rate_measure). */
#define BIKE_RESPONSE_MIN_PEAKS BIKE_NUM_RATE_MIN_PEAKS

typedef struct bike_response {
    double speed;          /* [m/s] */
    bike_control control;  /* law of the run (no custom laws) */
    double gain;           /* its k */
    double torque_limit;   /* [N m], <= 0 or inf: none */
    /* From the eigenvalues of the linear (closed-loop) system: */
    double re[4], im[4];   /* eigenvalues, bike_eig_sort order [1/s] */
    double max_re;         /* slowest mode: growth > 0, decay < 0 [1/s] */
    int stable;            /* max_re < 0 */
    double tau;            /* 1 / |max_re| [s] (HUGE_VAL for 0) */
    double weave_re;       /* real part of the weave pair [1/s] */
    double weave_freq;     /* |Im| / 2 pi of the weave pair [Hz]; 0 when
                              the pair is real */
    double slow_freq;      /* |Im| / 2 pi of the slowest mode [Hz] (0:
                              real), what the simulation should show */
    /* From the simulation: */
    double x0[4];          /* initial state [rad, rad/s] */
    size_t rows;           /* rows computed */
    double duration;       /* asked final time [s] */
    double step;           /* output interval [s] */
    double final_time;     /* time of the last row [s] (NAN: no rows) */
    double final_state[4]; /* last row [rad, rad/s] */
    double peak[4];        /* max |x_i| [rad, rad/s] */
    double peak_torque;    /* max |T_delta| [N m] */
    int decays;            /* see the file comment */
    int failed;            /* the integration stopped early */
    double fail_time;      /* [s] when failed */
    char fail_msg[256];
    double sim_rate;       /* measured envelope rate [1/s]; NAN when too
                              few peaks */
    double sim_freq;       /* measured oscillation frequency [Hz]; NAN
                              when too few peaks */
    bike_sim_result run;   /* the rows (owned) */
} bike_response;

/* Simulates m with options o (a built-in law) and fills s.  Returns
 * BIKE_OK (also for a failed integration: s->failed), BIKE_EINVAL for bad
 * options, BIKE_ENOMEM or BIKE_EFAIL (eigenvalues); err says why. */
int bike_response_run(const bike_model *m, const bike_sim_opts *o,
                      bike_response *s, bike_err *err);

void bike_response_free(bike_response *s);

/* Peaks of a result (max |x_i| and max |T_delta|) and whether it decays;
 * stable says what x0 = 0 (nothing moves) counts as. */
void bike_response_peaks(const bike_sim_result *r, int stable,
                         double peak[4], double *peak_torque, int *decays);

/* Envelope rate [1/s] and frequency [Hz] of y[i * stride] at times t[i]:
 * bike_num_rate_measure (bike_numeric.h), the one measurement that
 * `analyze` (bike_analyze_measure) reports too. */
void bike_response_rate(const double *t, const double *y, size_t stride,
                        size_t n, double *rate, double *freq);

#endif
