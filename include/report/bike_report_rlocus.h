/* bike_report_rlocus.h: the tables and figures of `bikedesign gains`:
 * the root locus table (rootlocus.csv), the root locus in the complex
 * plane, and the largest real part and largest |Im| against the gain.
 * PLplot only in report_rlocus.c; figures go through bike_plot_save. */
#ifndef BIKE_REPORT_RLOCUS_H
#define BIKE_REPORT_RLOCUS_H

#include "bike_err.h"
#include "bike_io.h"
#include "bike_rlocus.h"

/* NAME (csv): k, then re/im of each branch, then the largest real part;
 * one row per sample of r->locus, full precision, a header row. */
int bike_report_rlocus_csv(bike_out *out, const char *name,
                           const bike_rlocus_result *r, bike_err *err);

/* NAME in the formats of out (bike_plot_formats): the branches as lines
 * coloured by gain (blue k < 0, red k > 0, colour bar), open-loop poles x,
 * zeros o, the chosen gain's eigenvalues, the bandwidth limit |Im| =
 * max_freq dashed; in the legend, sized from its text: the chosen gain or
 * "no gain chosen" and why, zeros outside the window named with their
 * value, and whether branches leave it. */
int bike_report_rlocus_plot(bike_out *out, const char *name,
                            const char *design, const bike_rlocus_result *r,
                            bike_err *err);

/* NAME in the formats of out: max Re(lambda) against k with the exact
 * stabilizing intervals shaded (and the part within the bandwidth), and
 * below it the largest |Im| against k with the limit; the chosen gain
 * marked, or "no gain chosen" and why in the legend. */
int bike_report_rlocus_gain_plot(bike_out *out, const char *name,
                                 const char *design,
                                 const bike_rlocus_result *r, bike_err *err);

#endif
