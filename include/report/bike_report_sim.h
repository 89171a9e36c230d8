/* bike_report_sim.h: the table and the figure of a time response
 * (bikedesign sim).
 *
 * simulation.csv: a header row with the column names
 * t,phi,delta,phi_dot,delta_dot,T_delta,T_phi (DESIGN.md's names, T_phi
 * added; the system's bicycle view and inputs) and then the system's
 * extra outputs by name (none for the linear model), then one row per
 * output time, 17 significant digits.
 *
 * The figure: five stacked panels (roll and steer angle in deg, roll and
 * steer rate in deg/s, steer torque in N m) over one time axis, and a
 * sixth, the forward speed in m/s, when the system has a "forward_speed"
 * output (the nonlinear model), the title naming design, speed and
 * control law.  For an unstable response the angle axes stop at +/-90 deg
 * and the curves are clipped there (the rate and torque axes show the
 * part of the run before the clip), which the panel's note says in words;
 * a torque limit is drawn dashed; a run that failed or ended early (a
 * fall) is marked where it stopped.
 */
#ifndef BIKE_REPORT_SIM_H
#define BIKE_REPORT_SIM_H

#include "bike_err.h"
#include "bike_io.h"
#include "bike_sim.h"

/* Angle axes of an unstable response are limited to this [deg]. */
#define BIKE_REPORT_SIM_CLIP_DEG 90.0

typedef struct bike_sim_plot_info {
    const char *design;  /* design name */
    double speed;        /* [m/s] */
    const char *control; /* law for the title, e.g. "roll-rate feedback
                            k = -25 N m s/rad" */
    double duration;     /* time axis end [s] (the run may stop earlier) */
    double torque_limit; /* drawn when > 0 and finite [N m] */
    int unstable;        /* 1: angle axes limited to +/-CLIP_DEG */
    const char *end_note; /* what ended a run early (r->ended), e.g. "fell
                             over"; NULL: "the run ended" */
} bike_sim_plot_info;

/* Writes the rows r->t[0 .. r->n - 1] as NAME (e.g. "simulation.csv"). */
int bike_report_sim_csv(bike_out *out, const char *name,
                        const bike_sim_result *r, bike_err *err);

/* The same in the background (bike_out_rows_start): r must stay as it is
 * until bike_out_rows_finish(*table). */
int bike_report_sim_csv_start(bike_out *out, const char *name,
                              const bike_sim_result *r,
                              bike_out_table **table, bike_err *err);

/* Writes NAME in the formats of out (bike_plot_formats); the curves are
 * decimated lines, so the figure does not grow with r->n.  Needs
 * r->n >= 1. */
int bike_report_sim_plot(bike_out *out, const char *name,
                         const bike_sim_plot_info *info,
                         const bike_sim_result *r, bike_err *err);

#endif
