/* bike_report_verify.h: verification building blocks shared by `sim`,
 * `gains` and `search`: a time response with its summary numbers and
 * files, and a root-locus gain choice with its figures and the
 * closed-loop time response.
 *
 * Files go into a bike_out under a name prefix P (none when P is NULL or
 * empty):
 *   bike_report_verify_sim:   P.csv (bike_report_sim_csv) and
 *                             P.png/.svg/.pdf (bike_report_sim_plot);
 *   bike_report_verify_gains: P_rootlocus.csv, P_rootlocus.png/.svg/.pdf,
 *                             P_gains.png/.svg/.pdf and, with a chosen
 *                             gain, P_simulation.csv/.png/.svg/.pdf
 *                             (rootlocus.csv, ..., simulation.png when P
 *                             is empty: what `bikedesign gains` writes).
 * With out == NULL nothing is written; the numbers are still computed.
 *
 * The summary reads the response the way the seed lab does (decays: every
 * moving state's peak over the last quarter of the run below its peak over
 * the first quarter) and also measures what the eigenvalues predict: the
 * growth (> 0) or decay (< 0) rate of the roll-angle envelope and its
 * oscillation frequency over the last three quarters of the run (the
 * fast modes have died out by then), when the slowest
 * mode dominates.  A failed integration (blow-up) is an outcome, not an
 * error: the rows before it are kept and written.
 */
#ifndef BIKE_REPORT_VERIFY_H
#define BIKE_REPORT_VERIFY_H

#include <stddef.h>

#include "bike_err.h"
#include "bike_io.h"
#include "bike_model.h"
#include "bike_numeric.h"
#include "bike_rlocus.h"
#include "bike_sim.h"

/* Fewest roll-angle envelope peaks (half cycles) over the last three
 * quarters of the run for a measured oscillation rate and frequency (the
 * core's measurement, bike_num_rate_measure). */
#define BIKE_REPORT_VERIFY_MIN_PEAKS BIKE_NUM_RATE_MIN_PEAKS

typedef struct bike_report_verify_sim {
    double speed;          /* [m/s] */
    bike_control control;  /* law of the run (no custom laws) */
    double gain;           /* its k */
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
} bike_report_verify_sim;

/* Peaks of a result (max |x_i| and max |T_delta|) and whether it decays;
 * stable says what x0 = 0 (nothing moves) counts as. */
void bike_report_verify_response(const bike_sim_result *r, int stable,
                                 double peak[4], double *peak_torque,
                                 int *decays);

/* Envelope rate [1/s] and frequency [Hz] of y[i * stride] at times t[i]:
 * bike_num_rate_measure (bike_numeric.h), the one measurement that
 * `analyze` reports too. */
void bike_report_verify_rate(const double *t, const double *y,
                             size_t stride, size_t n, double *rate,
                             double *freq);

/* The control law for titles and text: "no control", "roll-rate feedback
 * k = -25 N m s/rad" (and ", steer torque limit 5 N m").  Returns buf. */
char *bike_report_verify_control_text(char *buf, size_t cap,
                                      const bike_sim_opts *o);

/* Simulates m with options o (a built-in law), fills s, and with out
 * writes P.csv and P.png/.svg/.pdf titled with design and o's law (the
 * law text is `title_law` when not NULL).  Returns BIKE_OK (also for a
 * failed integration: s->failed), BIKE_EINVAL for bad options, BIKE_EIO
 * or BIKE_ENOMEM; err says why. */
int bike_report_verify_sim_run(bike_out *out, const char *prefix,
                               const char *design, const bike_model *m,
                               const bike_sim_opts *o, const char *title_law,
                               bike_report_verify_sim *s, bike_err *err);

/* A gain choice and its verification. */
typedef struct bike_report_verify_gain {
    bike_rlocus_feedback fb;
    double speed;           /* [m/s] */
    bike_rlocus_outcome outcome;
    double gain;            /* chosen k (NAN unless chosen) */
    int have_sim;           /* the closed loop was simulated */
    bike_report_verify_sim sim; /* its response (valid with have_sim) */
} bike_report_verify_gain;

/* Runs bike_rlocus_run(m, v, fb, o) into *r (the caller frees it with
 * bike_rlocus_result_free, also after an error), simulates the closed
 * loop at the chosen gain from the default x0 (bike_sim_defaults), fills
 * g, and with out writes the files listed above.  "No gain" is an outcome
 * (g->outcome), not an error. */
int bike_report_verify_gains(bike_out *out, const char *prefix,
                             const char *design, const bike_model *m,
                             double v, bike_rlocus_feedback fb,
                             const bike_rlocus_opts *o, bike_rlocus_result *r,
                             bike_report_verify_gain *g, bike_err *err);

/* "chosen", "no gain stabilizes", "no stabilizing gain within the
 * bandwidth". */
const char *bike_report_verify_outcome_text(bike_rlocus_outcome o);

#endif
