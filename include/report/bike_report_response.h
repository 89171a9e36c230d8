/* bike_report_response.h: the files of a time response (bike_response.h)
 * and of a gain choice (bike_gain.h), shared by `sim`, `gains`, `analyze`
 * and `search`.
 *
 * Files go into a bike_out:
 *   bike_report_response_files: BASE.csv (bike_report_sim_csv) and, with
 *                               rows, BASE.png/.svg/.pdf
 *                               (bike_report_sim_plot) and, for the
 *                               nonlinear model, the top view of the
 *                               contact paths BASE_path.png/.svg/.pdf
 *                               (bike_report_nonlinear.h);
 *   bike_report_gain_files:     P_rootlocus.csv, P_rootlocus.png/.svg/.pdf,
 *                               P_gains.png/.svg/.pdf and, with a chosen
 *                               gain, P_simulation.csv/.png/.svg/.pdf
 *                               (rootlocus.csv, ..., simulation.png when P
 *                               is empty: what `bikedesign gains` writes).
 */
#ifndef BIKE_REPORT_RESPONSE_H
#define BIKE_REPORT_RESPONSE_H

#include <stddef.h>

#include "bike_err.h"
#include "bike_gain.h"
#include "bike_io.h"
#include "bike_response.h"

/* The control law of s for titles and text: "no control", "roll-rate
 * feedback k = -25 N m s/rad" (and ", steer torque limit 5 N m").
 * Returns buf. */
char *bike_report_law_text(char *buf, size_t cap, const bike_response *s);

/* Whether the figure of s limits its angle axes (bike_report_sim.h): the
 * run blew up, does not decay or its eigenvalues say unstable. */
int bike_report_response_unstable(const bike_response *s);

/* The warnings a reader of s needs, each one sentence without a final
 * period, into w[0 .. cap - 1]: a linear response that diverges (the
 * small-angle model far outside its range, from when, and where the run
 * stopped), a torque limit that makes a stable closed loop diverge.
 * Returns their number. */
#define BIKE_REPORT_WARN_LEN 384
#define BIKE_REPORT_MAX_WARNINGS 4
size_t bike_report_response_warnings(const bike_response *s,
                                     char w[][BIKE_REPORT_WARN_LEN],
                                     size_t cap);

/* BASE.csv and the figure BASE.* of s, titled with the design name and
 * law (bike_report_law_text when NULL); unstable limits the angle axes. */
int bike_report_response_files(bike_out *out, const char *base,
                               const char *design, const char *law,
                               int unstable, const bike_response *s,
                               bike_err *err);

/* The root locus table and figures of g and, when a gain was chosen, the
 * closed-loop response as P_simulation.* (see above). */
int bike_report_gain_files(bike_out *out, const char *prefix,
                           const char *design, const bike_gain *g,
                           bike_err *err);

#endif
