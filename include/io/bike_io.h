/* bike_io.h: files. Strict loading and saving of design JSON, whole-file
 * reading, and atomic result output.
 *
 * Loading is strict (cJSON): malformed JSON, an unknown, duplicate or
 * missing key, a wrong type or a non-finite or unphysical value is an
 * error whose message names the file, the key and the rule.
 *
 * Output is atomic: a result folder is published whole (bike_out, below);
 * a single file is written to a temporary sibling, flushed and renamed.
 */
#ifndef BIKE_IO_H
#define BIKE_IO_H

#include <stddef.h>
#include <stdio.h>

#include "bike_err.h"
#include "bike_params.h"
#include "bike_quant.h"
#include "bike_rider.h"

/* Files larger than this are refused (a design is a few hundred bytes). */
#define BIKE_IO_MAX_FILE (4u * 1024u * 1024u)

/* Reads a whole regular file (NUL-terminated, *len excludes it). The caller
 * frees *text.  Every reader of an input file (designs, search and study
 * configs, BicycleParameters and rider files) goes through here: anything
 * but a regular file (a folder, a named pipe, a device; "-" is a file
 * name, standard input is not read) is refused with BIKE_EINVAL, without
 * waiting on it (the open does not block); so is one larger than
 * BIKE_IO_MAX_FILE. */
int bike_io_read_file(const char *path, char **text, size_t *len,
                      bike_err *err);

/* The same for fd, open for reading (with O_NONBLOCK, so that the open
 * itself did not wait on a pipe), named `name` in messages; closes fd.
 * Not a regular file and too large are BIKE_EINVAL (bad input), a failed
 * read BIKE_EIO. */
int bike_io_read_fd(int fd, const char *name, char **text, size_t *len,
                    bike_err *err);

/* A design's "rider" (README, "Designs"): what its 26 parameters say of
 * the rider. */
typedef enum bike_design_rider_kind {
    BIKE_DESIGN_NO_RIDER_KEY = 0, /* no "rider": bike_io_rider_status's
                                     rule on mB decides */
    BIKE_DESIGN_RIDER_IN,         /* "included": true: the 26 parameters
                                     are the bicycle with this rider in B */
    BIKE_DESIGN_RIDER_APART,      /* "included": false: they are the
                                     bicycle alone; the rider is described */
    BIKE_DESIGN_RIDER_LUMPED      /* "included": "lumped": B holds a rider
                                     that is not described apart */
} bike_design_rider_kind;

typedef struct bike_design_rider {
    bike_design_rider_kind kind;
    char name[64];            /* optional */
    char source[512];         /* optional, free text */
    char measurements[256];   /* optional: the measurement file */
    char configuration[256];  /* optional: the configuration file */
    int has_rule;             /* "rule": the Yeadon rule it was built by */
    bike_yeadon_rule rule;
    int has_density;          /* "density": the density set */
    bike_yeadon_density density;
    /* The body (IN and APART; benchmark frame, about the mass centre):
     * "mass" [kg], "mass_centre" [m], "inertia" [kg m^2], I_full 1 when it
     * was written as 3 x 3 (else as xx, yy, zz, xz). */
    double mass, c[3], inertia[9];
    int I_full;
    int has_height;           /* "height": ankle to crown [m], > 0
                                 (bike_rider_height) */
    double height;
    int has_posture;          /* "posture": the joint angles [rad] */
    double posture[BIKE_YEADON_NCFG];
    /* "upper_body": the part that leans (bike_lean.h) and its "hinge". */
    int has_upper;
    double upper_mass, upper_c[3], upper_inertia[9], hinge[3];
    int upper_I_full;
} bike_design_rider;

/* What the reports say of a design's rider. */
typedef enum bike_rider_status {
    BIKE_RIDER_RIDDEN,       /* "included": true */
    BIKE_RIDER_SEPARATE,     /* "included": false */
    BIKE_RIDER_LUMPED,       /* "included": "lumped" */
    BIKE_RIDER_LUMPED_RULE,  /* no "rider", mB >= BIKE_RIDER_LUMPED_MB */
    BIKE_RIDER_NONE_RULE     /* no "rider", mB < BIKE_RIDER_LUMPED_MB */
} bike_rider_status;

/* The rule for a design without "rider": a rear frame of at least this
 * mass holds a rider (the riderless bicycles of BicycleParameters weigh
 * up to 23 kg in B, Rigidcl's; the benchmark's B of 85 kg holds one). */
#define BIKE_RIDER_LUMPED_MB 25.0 /* [kg] */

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
    /* Optional "correlation": {"KEY": {"KEY2": r, ...}, ...}: correlation
     * coefficients of pairs of parameters that both have sigma > 0 in
     * "uncertainty" (import of raw measurements fills it: parameters
     * computed from the same measurements are correlated).  Each pair at
     * most once (either order), never a key with itself, |r| <= 1, and
     * the whole matrix positive semi-definite (bike_stat_cholesky_psd);
     * pairs not given are uncorrelated.  corr is the full symmetric
     * matrix with 1 on the diagonal (table order), valid when
     * has_correlation is set. */
    int has_correlation;
    double corr[BIKE_NPARAMS][BIKE_NPARAMS];
    /* Optional "measured": true: measured data, checked with the
     * measured-data rule (bike_params_check_measured) instead of
     * bike_params_check; "allow_unphysical": true also accepts a
     * triangle-inequality violation beyond its tolerance. */
    int measured;
    int allow_unphysical;
    /* Violations the measured-data rule accepted (set by the loader). */
    size_t nviol;
    bike_params_violation viol[BIKE_PARAMS_NBODIES];
    /* Optional "rider" (see above) and "fit": the bicycle's fit geometry
     * (bike_rider_fit_table(): hbb lcs lsp lst lamst whb LhbR LhbF, each
     * > 0), read strictly and written back unchanged. */
    bike_design_rider rider;
    int has_fit;
    bike_rider_fit fit;
} bike_design;

/* The status of d's rider. */
bike_rider_status bike_io_rider_status(const bike_design *d);

/* The rider of d (kind IN or APART) as a body of the benchmark's plane. */
void bike_io_design_rider_body(const bike_design *d, bike_body *b);

/* Whether d's rider and its 26 parameters make a pair (the loader's
 * rule): for "included": true the bicycle with the rider taken out of B,
 * for false the bicycle with it put in, is a bicycle (d's measured rule
 * when it is measured) whose model builds.  BIKE_OK also without a
 * described rider; else the rule's error in err. */
int bike_io_design_rider_pair(const bike_design *d, bike_err *err);

/* The rider d's rear frame holds, for the variables rider_mass and
 * rider_height (bike_quant.h): has 1 for kind IN, has_height 1 when the
 * rider has its "height" and d its "fit" (the bottom bracket the rider
 * grows about); all 0 otherwise. */
void bike_io_design_quant_rider(const bike_design *d, bike_quant_rider *q);

/* The rider r scaled: its mass (and the upper body's) by sm, every
 * length (mass centres, the hinge, the height) by sh about the point o
 * (x, z: benchmark frame [m]), inertias by sm sh^2; the posture held. */
void bike_io_rider_scale(bike_design_rider *r, double sm, double sh,
                         double ox, double oz);

/* d's "rider" from a rider placed on its bicycle (bike_rider.h): kind
 * APART (d's parameters stay the bicycle's; bike_io_design_swap_rider
 * puts it in), the name, the files it came from (their base names), the
 * rule and density it was built with, the body, the posture and the
 * upper body with its hinge. */
void bike_io_design_rider_from(bike_design *d, const bike_rider *r,
                               const char *name, const char *meas_path,
                               const char *cfg_path);

/* The other design of the pair: d with its rider taken out (kind IN:
 * out's 26 parameters are the bicycle alone, its rider APART) or put in
 * (APART: out is the bicycle with the rider, IN), by bike_rider_shift;
 * the uncertainty and the correlations mapped to first order (the rider
 * exact), the accepted violations found again.  BIKE_EINVAL for another
 * kind or a rider that cannot be taken out. */
int bike_io_design_swap_rider(const bike_design *d, bike_design *out,
                              bike_err *err);

/* Parses and checks a design from JSON text (text[len] must be NUL); `path`
 * is used in messages.  "uncertainty" must be an object of benchmark
 * parameter names with finite numbers >= 0 (an unknown or duplicate key,
 * a negative or non-finite sigma is an error naming the key);
 * "correlation" follows the rules above (the message names both keys). */
int bike_io_parse_design(const char *text, size_t len, const char *path,
                         bike_design *d, bike_err *err);

int bike_io_load_design(const char *path, bike_design *d, bike_err *err);

/* The name of an input without one: its file name up to the first '.'
 * (at most cap - 1 bytes): "designs/kid16.json" is "kid16". */
void bike_io_default_name(const char *path, char *name, size_t cap);

/* The JSON text of a design (keys in table order, the shortest digits that
 * round-trip exactly; "measured" and "allow_unphysical" when set, then
 * "uncertainty" when present, then "correlation" when set: for each key in
 * table order its nonzero coefficients with the keys after it).  The
 * caller frees the string. */
char *bike_io_design_json(const bike_design *d);

/* Writes text to path atomically (temporary file in the same folder, fsync,
 * rename), replacing what is there. */
int bike_io_write_atomic(const char *path, const char *text, size_t len,
                         bike_err *err);

/* The output file of a command (import -o, export -o), checked before the
 * command works: refused (BIKE_EINVAL) when it is a folder, the same file
 * as input (st_dev and st_ino; input may be NULL), not a regular file, or
 * exists and force is 0; when its folder does not exist; BIKE_EIO when
 * the folder cannot be written. */
int bike_io_check_output(const char *path, const char *input, int force,
                         bike_err *err);

/* Checks path (bike_io_check_output) and writes text there atomically;
 * without force an existing file is never replaced, even one created
 * while this writes (renameat2 RENAME_NOREPLACE). */
/* Writes all len bytes of text to fd (again after EINTR and short
 * writes); 0, or -1 with errno set. */
int bike_io_write_all(int fd, const char *text, size_t len);

int bike_io_write_output(const char *path, const char *input,
                         const char *text, size_t len, int force,
                         bike_err *err);

/* ---- result folders ----------------------------------------------------
 *
 * A result folder is published whole, and bikedesign never overwrites,
 * deletes or mixes with a file it did not write.  --out DIR may be
 *   - a path that does not exist (its parents are created), or an empty
 *     folder;
 *   - a folder bikedesign wrote for the same command: replaced whole;
 *   - a folder bikedesign wrote for another command: refused unless
 *     force (--force), then replaced whole.
 * Refused before any work (BIKE_EINVAL, the message says why and what to
 * do): any other folder that holds something (no marker, or a file or
 * folder its marker does not list, whatever force says), a file, a
 * symbolic link, ".", "..", "/", a name longer than NAME_MAX (255) bytes
 * or a path longer than BIKE_OUT_PATH_MAX bytes.
 *
 * The folder is written by bikedesign when it holds the marker .bikedesign:
 * a header line, "command: CMD", "file: NAME" for each file, "end" (the
 * same text for the same command and files).
 *
 * What a reader sees.  Each file is complete, old or new.  A reader that
 * opens the folder first (cd into it, or openat relative to an O_DIRECTORY
 * descriptor) reads the files of one run; when a newer run replaces the
 * folder meanwhile, a file it has not opened yet is gone (ENOENT): it
 * starts again.  A reader that opens files one by one by path may read
 * some from the previous run and some from the next.
 *
 * Staging, publishing, killed runs and signals: io_out.c.  A kill before
 * the publish leaves the destination as it was; SIGINT, SIGTERM and
 * SIGHUP remove the staging folder when the program's handler calls
 * bike_out_signal_cleanup.
 */

typedef struct bike_out bike_out;

/* The longest file name in a result folder, and the longest --out path
 * (so that every file's path stays below PATH_MAX, 4096). */
#define BIKE_OUT_NAME_MAX 64
#define BIKE_OUT_PATH_MAX (4096 - 2 - BIKE_OUT_NAME_MAX)

/* Starts the result folder dir for command (a word: "eig"), checked as
 * above: BIKE_EINVAL for a destination that cannot be used, BIKE_EIO when
 * the file system fails (the parent cannot be created or written, too
 * many open files).  Creates the staging folder. */
int bike_out_open(const char *dir, const char *command, int force,
                  bike_out **out, bike_err *err);

/* Opens name (a plain name of at most BIKE_OUT_NAME_MAX bytes, not
 * starting with '.') in the staging folder for writing.  A write or close
 * error on the stream is recorded with its errno, even when a library
 * writes through it and ignores the error (cairo through PLplot). */
FILE *bike_out_fopen(bike_out *out, const char *name, bike_err *err);

/* Closes a file opened with bike_out_fopen: BIKE_EIO naming DIR/name and
 * the system's reason (e.g. "No space left on device") on a failure. */
int bike_out_fclose(bike_out *out, FILE *f, const char *name, bike_err *err);

/* The recorded status of name when someone else closed its stream
 * (PLplot closes the stream it was given). */
int bike_out_file_status(bike_out *out, const char *name, bike_err *err);

/* The text of rows being formatted (bike_out_rows): appended to with
 * bike_out_line_num (the shortest text that reads back to the double,
 * bike_io_dtoa.h), bike_out_line_nums and bike_out_line_str;
 * failed is set when the memory ran out. */
typedef struct bike_out_line {
    char *p;
    size_t len, cap;
    int failed;
} bike_out_line;

void bike_out_line_num(bike_out_line *l, double x);
void bike_out_line_str(bike_out_line *l, const char *s);

/* x[0 .. n-1] as bike_out_line_num's text, separated by commas, with a
 * comma before the first too when lead: one room check for them all (a
 * row of 20 numbers and their commas a call, instead of 40). */
void bike_out_line_nums(bike_out_line *l, const double *x, size_t n,
                        int lead);

/* One row of a table for bike_out_rows: row i appended to l (its text
 * and its newline); 0, or nonzero to fail the table.  Called from worker
 * threads at once, for different rows. */
typedef int (*bike_out_row_fn)(bike_out_line *l, size_t i, void *ctx);

/* Writes the table name: header (NULL: none) and rows 0 .. n-1, each
 * printed by row(f, i, ctx), the rows formatted in blocks on up to threads
 * worker threads (0: the CPUs online, at most 8) and written in order, so
 * that the file is the same bytes for any number of threads (io_rows.c).
 * BIKE_ENOMEM or BIKE_EIO (naming the file) on a failure. */
int bike_out_rows(bike_out *out, const char *name, const char *header,
                  size_t n, bike_out_row_fn row, void *ctx, size_t threads,
                  bike_err *err);

/* bike_out_rows in two halves, so that the caller can draw figures while
 * the rows are formatted and written: start opens the file and returns at
 * once (the threads work on; ctx must stay valid and unchanged, and name
 * must not be written otherwise, until finish); finish waits for them,
 * closes the file and frees *table, with bike_out_rows' status.  Every
 * started table must be finished (also when the caller fails meanwhile),
 * before bike_out_commit or bike_out_abort. */
typedef struct bike_out_table bike_out_table;
int bike_out_rows_start(bike_out *out, const char *name, const char *header,
                        size_t n, bike_out_row_fn row, void *ctx,
                        size_t threads, bike_out_table **table,
                        bike_err *err);
int bike_out_rows_finish(bike_out_table *table, bike_err *err);

/* bike_out_rows_finish(table) after the caller's own work meanwhile,
 * which returned st with its message in *serr: the table's failure first
 * (it was started first, as if written first), else st with *serr copied
 * to err (serr NULL: err as it is, e.g. a failed start's message; table
 * may be NULL then). */
int bike_out_rows_join(bike_out_table *table, int st, const bike_err *serr,
                       bike_err *err);

/* Opens a staged file again for reading and writing ("r+b"). */
FILE *bike_out_reopen(bike_out *out, const char *name, bike_err *err);

/* Writes a whole text file into the staging folder. */
int bike_out_write(bike_out *out, const char *name, const char *text,
                   bike_err *err);

/* Creates the folder name (one level, e.g. "fronts") in the staging
 * folder, for files opened as "name/FILE"; an existing one is fine.  The
 * marker lists it ("dir: name"), so that the folder is replaced or
 * cleaned up whole like the files. */
int bike_out_mkdir(bike_out *out, const char *name, bike_err *err);

/* Writes the marker, flushes every file to the disk (a late write error
 * names its file) and publishes the folder (see above), then frees out.
 * A destination that changed meanwhile is checked again; a publish racing
 * other processes is retried as a replace, and gives up (BIKE_EIO: another
 * process kept writing it) only after many tries. */
int bike_out_commit(bike_out *out, bike_err *err);

/* Removes the staging folder and frees out; nothing is published. */
void bike_out_abort(bike_out *out);

/* For a handler of SIGINT, SIGTERM, SIGHUP (async-signal-safe): removes
 * the staging folders of the open result folders and returns 0, after
 * which the handler ends the process; or returns 1 when a publish is in
 * progress: the handler returns, and bike_out_commit raises sig again
 * when the publish is complete. */
int bike_out_signal_cleanup(int sig);

/* Final folder name given at open. */
const char *bike_out_dir(const bike_out *out);

/* The path of name inside the staging folder, for a program that needs a
 * path (Chromium printing report.html): valid until the next call; NULL
 * when it does not fit PATH_MAX.  bikedesign's own writers use the
 * streams above. */
const char *bike_out_path(bike_out *out, const char *name);

/* The figure formats of the folder: a bit mask that io stores and never
 * reads (the report layer defines it: bike_plot_set_formats); 0 at open. */
void bike_out_set_figure_formats(bike_out *out, unsigned formats);
unsigned bike_out_figure_formats(const bike_out *out);

/* Creates dir and its parents (mkdir -p). */
int bike_io_mkdirs(const char *dir, bike_err *err);

#endif
