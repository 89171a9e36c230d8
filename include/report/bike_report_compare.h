/* bike_report_compare.h: the files of `bikedesign compare` from its result
 * (bike_compare.h): the overlaid eigenvalue figure, one geometry drawing
 * per design, compare.md (a document) and compare.json. */
#ifndef BIKE_REPORT_COMPARE_H
#define BIKE_REPORT_COMPARE_H

#include "bike_compare.h"
#include "bike_doc.h"
#include "bike_err.h"
#include "bike_io.h"
#include "bike_io_json.h"

/* What the figures came to: a figure that cannot be drawn is said so in
 * compare.md (and by the command on stderr); the numbers are still
 * written. */
typedef struct bike_compare_figures {
    char overlay_error[BIKE_ERR_MSG]; /* "" when drawn */
    char geom_error[BIKE_ERR_MSG];    /* "" when every drawing was made */
} bike_compare_figures;

/* eigenvalues_overlay.* and geometry_N.* (N from 1) into out; never
 * fails: what could not be drawn goes to *f. */
void bike_report_compare_figures(bike_out *out, const bike_compare *c,
                                 bike_compare_figures *f);

/* compare.md: the table, the differing parameters, the figures (f NULL:
 * no figures were made).  NULL when out of memory. */
bike_doc *bike_report_compare_doc(const bike_compare *c,
                                  const bike_compare_figures *f);

/* compare.json and --json; outdir recorded as "out" when not NULL. */
bike_json *bike_report_compare_json(const bike_compare *c,
                                    const char *outdir);

#endif
