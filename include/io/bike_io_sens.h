/* bike_io_sens.h: the JSON result of `bikedesign sensitivity` (printed
 * with --json and written as summary.json; the same object).
 *
 *   "design", "file"          the design's name and path
 *   "stable_intervals"        [[lo, hi|null], ...] as `eig` (exact, over
 *                             [0, inf)), "weave_speed", "capsize_speed",
 *                             "lowest_stable_speed" (numbers or null)
 *   "units"                   {"w": "m", ...}: unit of each parameter
 *   "values"                  {"w": 1.02, ...}: the design's parameters
 *   "weave", "capsize"        the end objects of the weave and capsize
 *                             speeds (null when there is none)
 *   "ends"                    every end of every interval, lower then
 *                             upper: {"speed" (null: no upper end),
 *                             "interval" (1-based), "side" ("lower" |
 *                             "upper"), "kind" (bike_bound_name),
 *                             "condition" ("D3", "a0", ... or null),
 *                             "status" ("ok", "range", "tangent", ...),
 *                             "reason" (null when ok),
 *                             "dv_dp" {"w": m/s per unit of w, ...},
 *                             "elasticity" {"w": (w / v) dv/dw, ...},
 *                             "dv_per_percent" {"w": m/s for +1 % of w},
 *                             "undefined" {"IRyy": "reason", ...}}
 * Derivatives are null where undefined, each with its reason under
 * "undefined"; all 26 parameters are keys, by their table names. */
#ifndef BIKE_IO_SENS_H
#define BIKE_IO_SENS_H

#include "bike_io.h"
#include "bike_sens.h"

/* The JSON text (indented, numbers to full precision).  The caller frees
 * the string; NULL when out of memory. */
char *bike_io_sens_json(const bike_design *d, const char *path,
                        const bike_sens *s);

#endif
