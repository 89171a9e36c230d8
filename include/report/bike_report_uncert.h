/* bike_report_uncert.h: how the uncertainty of the self-stable speeds
 * (bike_uncert.h) is written: the words of a speed +/- sigma, the JSON
 * keys of `eig` and `analyze`, stable_probability.csv, a report section,
 * and the pieces of the eigenvalue figure that show the band's
 * uncertainty (the ends +/- 1 and 2 sigma, the probability of
 * self-stability on a panel of its own).
 *
 * Nothing here computes: every number comes from a bike_uncert.
 */
#ifndef BIKE_REPORT_UNCERT_H
#define BIKE_REPORT_UNCERT_H

#include <stddef.h>

#include "bike_doc.h"
#include "bike_err.h"
#include "bike_io.h"
#include "bike_io_json.h"
#include "bike_text.h"
#include "bike_uncert.h"

/* Whether u has anything to report: some parameter has a sigma > 0. */
int bike_report_uncert_any(const bike_uncert *u);

/* A speed with its uncertainty: "4.19538 +/- 0.0453 m/s (Monte Carlo:
 * 4.1981 +/- 0.0445, 1846 samples)", "4.19538 m/s (+/- undefined: the
 * end is a tangency)", "none"; without a Monte Carlo run the part in
 * parentheses is left out.  Into buf; returns buf. */
const char *bike_report_uncert_value_text(char *buf, size_t cap,
                                          const bike_uncert *u,
                                          const bike_uncert_value *v);

/* The lines after the speeds in `eig`'s text: the method, the Monte Carlo
 * run (samples, seed, rule, rejected samples and why, agreement) and the
 * probability of self-stability (its largest value and where; the speeds
 * asked about).  Each line ends with a newline. */
void bike_report_uncert_lines(bike_text *b, const bike_uncert *u);

/* Adds to o: "weave_speed_sigma", "capsize_speed_sigma",
 * "lowest_stable_speed_sigma" (first order, m/s; null when there is no
 * such speed or no uncertainty), "uncertainty" (the method, the number of
 * uncertain parameters, whether they are correlated, every end with its
 * sigma and Monte Carlo statistics), "monte_carlo" (samples, seed, rule,
 * accepted, rejected and the first rejection's reason, and for
 * weave_speed, capsize_speed, lowest_stable_speed: n, mean, std, their
 * standard errors, the 2.5 % and 97.5 % quantiles, the first-order sigma
 * and whether they agree; null without a run) and "stable_probability"
 * (the grid's speeds, the Monte Carlo fractions and the first-order
 * probabilities, and the speeds asked about).  u NULL: every key null. */
void bike_report_json_uncert(bike_json *o, const bike_uncert *u);

/* The short form for a design among others (compare): the three sigmas,
 * "correlated", and "monte_carlo" with samples, seed, accepted, rejected
 * and the statistics of weave_speed and capsize_speed, and
 * "stable_probability_max" (first order, its speed, the Monte Carlo
 * fraction there); u NULL: the keys null. */
void bike_report_json_uncert_brief(bike_json *o, const bike_uncert *u);

/* stable_probability.csv: v_m_per_s, p_first_order, p_monte_carlo,
 * p_monte_carlo_se (the binomial standard error). */
int bike_report_uncert_csv(bike_out *out, const char *name,
                           const bike_uncert *u, bike_err *err);

/* A section (heading of the given level) "Uncertainty of the self-stable
 * speeds": the method in words, a table of the speeds (nominal, first
 * order, Monte Carlo mean and std, the 95 % range, agreement), the Monte
 * Carlo run and its rejections, the probability of self-stability, and a
 * pointer to the figure (figure NULL: none). */
void bike_report_uncert_section(bike_doc *d, int level, const bike_uncert *u,
                                const char *figure);

/* ---- the eigenvalue figure (called by report_eig.c inside a figure) ---- */

/* cmap0 entries for the shading of an end's +/- 1 and 2 sigma (set up by
 * bike_report_uncert_colors, translucent orange). */
enum { BIKE_COL_SIGMA1 = 13, BIKE_COL_SIGMA2 = 14 };

/* Extends the figure's palette with the two colours above. */
void bike_report_uncert_colors(void);

/* Shades [v - 2 sigma, v + 2 sigma] and [v - sigma, v + sigma] of every
 * finite end within [xmin, xmax] of the intervals that meet u's range,
 * over [ylo, yhi] of the current window. */
void bike_report_uncert_shade_ends(const bike_uncert *u, double xmin,
                                   double xmax, double ylo, double yhi);

/* The probability of self-stability against speed in the viewport
 * [x0, x1] x [y0, y1] (normalized page coordinates): the Monte Carlo
 * fraction and the first-order curve over u's grid, the nominal ends as
 * dotted lines, labelled axes, a title and a legend right of it at
 * legend_x (bike_report_uncert_legend_width wide). */
double bike_report_uncert_legend_width(const bike_uncert *u);

void bike_report_uncert_panel(const bike_uncert *u, double x0, double x1,
                              double y0, double y1, double legend_x);

#endif
