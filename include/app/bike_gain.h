/* bike_gain.h: a steer-torque feedback gain from the root locus and its
 * closed-loop time response (used by `gains`, `analyze` and `search`'s
 * verification).
 *
 * bike_gain_run runs bike_rlocus_run at one speed and, when a gain is
 * chosen, simulates the closed loop from the seed lab's x0 = [5 deg,
 * -2 deg, 0, 0] (bike_sim_defaults) for duration seconds.  "No gain" is an
 * outcome (outcome), not an error.
 *
 * Ownership: a bike_gain owns its root locus (rl) and its response (sim);
 * free it with bike_gain_free, also after an error.
 */
#ifndef BIKE_GAIN_H
#define BIKE_GAIN_H

#include "bike_err.h"
#include "bike_model.h"
#include "bike_response.h"
#include "bike_rlocus.h"

typedef struct bike_gain {
    bike_rlocus_feedback fb;
    double speed;                /* [m/s] */
    bike_rlocus_result rl;       /* transfer function, sets, locus, choice */
    bike_rlocus_outcome outcome; /* = rl.outcome */
    double gain;                 /* chosen k (NAN unless chosen) */
    int have_sim;                /* the closed loop was simulated */
    bike_response sim;           /* its response (valid with have_sim) */
} bike_gain;

/* The root locus of feedback fb at speed v with options o, and the closed
 * loop at the chosen gain over duration seconds. */
int bike_gain_run(const bike_model *m, double v, bike_rlocus_feedback fb,
                  const bike_rlocus_opts *o, double duration, bike_gain *g,
                  bike_err *err);

void bike_gain_free(bike_gain *g);

/* The law of the closed loop: roll-rate -> BIKE_CONTROL_ROLL_RATE, ... */
bike_control bike_gain_control(bike_rlocus_feedback fb);

/* "chosen", "no gain stabilizes", "no stabilizing gain within the
 * bandwidth". */
const char *bike_gain_outcome_text(bike_rlocus_outcome o);

#endif
