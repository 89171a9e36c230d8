/* bike_gallery.h: every design of a folder with its exact self-stable
 * speeds (`bikedesign gallery`, designs/README.md).  Files are taken in
 * byte order of their names, so the result depends only on the designs.
 *
 * Ownership: a bike_gallery owns its entries; free it with
 * bike_gallery_free, also after an error.
 */
#ifndef BIKE_GALLERY_H
#define BIKE_GALLERY_H

#include <stddef.h>

#include "bike_err.h"
#include "bike_io.h"
#include "bike_speeds.h"

/* At most this many designs are listed (a folder of designs, not a
 * database). */
#define BIKE_GALLERY_MAX 4096

typedef struct bike_gallery_entry {
    char *file;          /* name inside the folder */
    bike_design d;
    bike_speeds sp;      /* over [0, inf) */
} bike_gallery_entry;

typedef struct bike_gallery {
    size_t n;
    bike_gallery_entry *e;
} bike_gallery;

/* Lists and analyzes the designs of dir.  A folder that cannot be read,
 * too many designs, or a design that does not load are BIKE_EIO or
 * BIKE_EINVAL (the message names the folder or the file); a design whose
 * speeds cannot be computed is BIKE_EFAIL. */
int bike_gallery_run(const char *dir, bike_gallery *g, bike_err *err);

void bike_gallery_free(bike_gallery *g);

#endif
