/* bike_report_gallery.h: designs/README.md (a document) and the --json of
 * `bikedesign gallery` from its result (bike_gallery.h). */
#ifndef BIKE_REPORT_GALLERY_H
#define BIKE_REPORT_GALLERY_H

#include "bike_doc.h"
#include "bike_gallery.h"
#include "bike_io_json.h"

/* The README of the designs of folder dir (named in the comment that says
 * it is generated).  NULL when out of memory. */
bike_doc *bike_report_gallery_doc(const char *dir, const bike_gallery *g);

/* {"readme": readme, "designs": [...]}. */
bike_json *bike_report_gallery_json(const char *readme,
                                    const bike_gallery *g);

#endif
