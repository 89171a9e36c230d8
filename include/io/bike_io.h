/* bike_io.h: files. Strict loading and saving of design JSON, whole-file
 * reading, and atomic result output.
 *
 * Loading is strict (cJSON): malformed JSON, an unknown, duplicate or
 * missing key, a wrong type or a non-finite or unphysical value is an
 * error whose message names the file, the key and the rule.
 *
 * Output is atomic.  A bike_out stages every file of a result folder in a
 * hidden sibling folder; bike_out_commit publishes them: a folder that does
 * not exist yet, or that bikedesign made before (it holds the marker file
 * .bikedesign), is swapped in whole with renameat2(RENAME_EXCHANGE), so a
 * reader sees either the old or the new complete set; into any other
 * existing folder each file is renamed on its own (each file atomic).  On
 * an error or a kill before the commit, nothing is published.
 */
#ifndef BIKE_IO_H
#define BIKE_IO_H

#include <stddef.h>
#include <stdio.h>

#include "bike_err.h"
#include "bike_params.h"

/* Files larger than this are refused (a design is a few hundred bytes). */
#define BIKE_IO_MAX_FILE (4u * 1024u * 1024u)

/* Reads a whole regular file (NUL-terminated, *len excludes it). The caller
 * frees *text. */
int bike_io_read_file(const char *path, char **text, size_t *len,
                      bike_err *err);

typedef struct bike_design {
    bike_params p;
    char name[128];        /* "name", or the file's base name */
    char description[512]; /* optional */
    char source[512];      /* optional */
    /* Optional "uncertainty": {"KEY": sigma, ...}: standard deviations by
     * parameter name (table order here), finite and >= 0. */
    int has_uncertainty;                    /* the object is present */
    double sigma[BIKE_NPARAMS];             /* 0 where not given */
    unsigned char has_sigma[BIKE_NPARAMS];  /* 1: the key is given */
    /* Optional "measured": true: measured data, checked with the
     * measured-data rule (bike_params_check_measured) instead of
     * bike_params_check; "allow_unphysical": true also accepts a
     * triangle-inequality violation beyond its tolerance. */
    int measured;
    int allow_unphysical;
    /* Violations the measured-data rule accepted (set by the loader). */
    size_t nviol;
    bike_params_violation viol[BIKE_PARAMS_NBODIES];
} bike_design;

/* Parses and checks a design from JSON text (text[len] must be NUL); `path`
 * is used in messages.  "uncertainty" must be an object of benchmark
 * parameter names with finite numbers >= 0 (an unknown or duplicate key,
 * a negative or non-finite sigma is an error naming the key). */
int bike_io_parse_design(const char *text, size_t len, const char *path,
                         bike_design *d, bike_err *err);
int bike_io_load_design(const char *path, bike_design *d, bike_err *err);

/* The JSON text of a design (keys in table order, the shortest digits that
 * round-trip exactly; "measured" and "allow_unphysical" when set, then
 * "uncertainty" when present).  The caller frees the string. */
char *bike_io_design_json(const bike_design *d);

/* Writes text to path atomically (temporary file in the same folder, fsync,
 * rename). */
int bike_io_write_atomic(const char *path, const char *text, size_t len,
                         bike_err *err);

/* ---- result folders ---------------------------------------------------- */

typedef struct bike_out bike_out;

/* Starts a result folder that will become `dir`.  Creates the staging
 * folder; fails (BIKE_EIO) if the parent of dir cannot be written or dir
 * exists and is not a folder, so that commands open their folder before
 * they compute. */
int bike_out_open(const char *dir, bike_out **out, bike_err *err);

/* Path of a file called name inside the staging folder (valid until the
 * out is closed).  Writers write there directly. */
const char *bike_out_path(bike_out *out, const char *name);

/* Opens name in the staging folder for writing text. */
FILE *bike_out_fopen(bike_out *out, const char *name, bike_err *err);

/* Closes a file opened with bike_out_fopen; a write error on the stream
 * (ferror) or at the close is BIKE_EIO naming DIR/name. */
int bike_out_fclose(bike_out *out, FILE *f, const char *name, bike_err *err);

/* Writes a whole text file into the staging folder. */
int bike_out_write(bike_out *out, const char *name, const char *text,
                   bike_err *err);

/* Creates the folder name (one level, e.g. "fronts") in the staging
 * folder, for files written as "name/FILE"; an existing folder is fine. */
int bike_out_mkdir(bike_out *out, const char *name, bike_err *err);

/* Publishes the staged files (see above) and frees out. */
int bike_out_commit(bike_out *out, bike_err *err);

/* Removes the staging folder and frees out; nothing is published. */
void bike_out_abort(bike_out *out);

/* Final folder name given at open. */
const char *bike_out_dir(const bike_out *out);

/* The figure formats of the folder: a bit mask that io stores and never
 * reads (the report layer defines it: bike_plot_set_formats); 0 at open. */
void bike_out_set_figure_formats(bike_out *out, unsigned formats);
unsigned bike_out_figure_formats(const bike_out *out);

/* Creates dir and its parents (mkdir -p). */
int bike_io_mkdirs(const char *dir, bike_err *err);

#endif
