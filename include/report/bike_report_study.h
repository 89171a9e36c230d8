/* bike_report_study.h: the result folder of `bikedesign study` from a
 * study's results (bike_study.h):
 *   sweep_NAME.csv and sweep_NAME.*   the self-stable speeds (shaded) with
 *                                     the weave and capsize speeds against
 *                                     the variable, the base design marked;
 *   map_NAME.csv and map_NAME.*       the lowest self-stable speed in
 *                                     colour with contours, hatched where
 *                                     no speed up to vmax is stable;
 *   front_NAME.csv, front_NAME.*      the lowest self-stable speed against
 *                                     the goal, Pareto points joined;
 *   front_NAME_designs.*              side views of designs along it;
 *   fronts/NAME_NN.json               every point's design;
 *   report.md (a document) and summary.json, which is also what --json
 *   prints (one serializer; --json adds where the folder is).
 * CSV tables hold every number to full precision; the document rounds
 * them to the digits that mean something (3 decimals of a speed), so that
 * it reads the same on every machine.
 */
#ifndef BIKE_REPORT_STUDY_H
#define BIKE_REPORT_STUDY_H

#include "bike_doc.h"
#include "bike_err.h"
#include "bike_io.h"
#include "bike_io_json.h"
#include "bike_study.h"

/* Every file but report.md and summary.json into out (cfg_path: the
 * config as given, for the designs' source). */
int bike_report_study_files(bike_out *out, const bike_study_result *r,
                            const char *cfg_path, bike_err *err);

/* report.md.  NULL when out of memory. */
bike_doc *bike_report_study_doc(const bike_study_result *r,
                                const char *cfg_path);

/* summary.json and --json (with outdir: also "out"). */
bike_json *bike_report_study_json(const bike_study_result *r,
                                  const char *cfg_path, const char *outdir);

/* The word of a bike_study_status: "stable", "none", "unrealizable",
 * "failed". */
const char *bike_report_study_status(int status);

#endif
