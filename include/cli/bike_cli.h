/* bike_cli.h: the subcommands of `bikedesign` and the helpers they share
 * for argument parsing and output.  Only this layer prints and chooses exit
 * codes: 0 ok, 1 the work failed, 2 bad usage or bad input. */
#ifndef BIKE_CLI_H
#define BIKE_CLI_H

#include <stdio.h>

#include "bike_eig.h"
#include "bike_err.h"

struct bike_json;

enum { BIKE_EXIT_OK = 0, BIKE_EXIT_FAIL = 1, BIKE_EXIT_USAGE = 2 };

typedef int (*bike_cmd_fn)(int argc, char **argv);

typedef struct bike_cmd {
    const char *name;
    bike_cmd_fn fn;
    const char *summary;
} bike_cmd;

/* Subcommands; each parses its own argv (argv[0] is the command name). */
int bike_cmd_eig(int argc, char **argv);
int bike_cmd_sim(int argc, char **argv);
int bike_cmd_gains(int argc, char **argv);
int bike_cmd_search(int argc, char **argv);
int bike_cmd_analyze(int argc, char **argv);
int bike_cmd_compare(int argc, char **argv);
int bike_cmd_import(int argc, char **argv);
int bike_cmd_export(int argc, char **argv);
int bike_cmd_gallery(int argc, char **argv);
int bike_cmd_sensitivity(int argc, char **argv);
int bike_cmd_study(int argc, char **argv);

/* Prints "bikedesign: CMD: MSG" to stderr. */
void bike_cli_error(const char *cmd, const char *fmt, ...)
#if defined(__GNUC__)
    __attribute__((format(printf, 2, 3)))
#endif
    ;

/* Prints a misuse message and the hint to stderr; returns BIKE_EXIT_USAGE. */
int bike_cli_usage_error(const char *cmd, const char *usage, const char *fmt,
                         ...)
#if defined(__GNUC__)
    __attribute__((format(printf, 3, 4)))
#endif
    ;

/* Maps a status to an exit code: BIKE_EINVAL/BIKE_ENOTFOUND -> 2, an output
 * folder that cannot be written (BIKE_EIO) -> 2, BIKE_EFAIL and
 * BIKE_ENOMEM (the work failed) -> 1. */
int bike_cli_exit_code(int status);

/* Strict number parsing: the whole string, finite.  Return 0 on success. */
int bike_cli_parse_double(const char *s, double *out);
int bike_cli_parse_size(const char *s, size_t *out);

/* Parses a comma-separated list of exactly n numbers. */
int bike_cli_parse_list(const char *s, double *out, size_t n);

/* Matches argv[*i] against option `name` ("--from"): as "--from VALUE"
 * (advancing *i) or "--from=VALUE".  Returns 1 and sets *val when it
 * matches with a value, -1 when it matches but the value is missing, 0 when
 * it does not match. */
int bike_cli_opt(int argc, char **argv, int *i, const char *name,
                 const char **val);

/* Prints the text of o and a newline on stdout, then frees o.  Returns
 * BIKE_EXIT_OK, or BIKE_EXIT_FAIL after "out of memory" on stderr. */
int bike_cli_print_json(const char *cmd, struct bike_json *o);

/* Prints text (the JSON of a result) and a newline on stdout. */
void bike_cli_print_text(const char *text);

/* Opens the result folder dir (bike_out_open) before any work is done, so
 * that a destination that cannot be written is found at once, and sets
 * its figure formats (BIKE_PLOT_* bits, bike_cli_opt_formats); NULL dir:
 * *out = NULL.  On failure prints "bikedesign: CMD: MSG" and returns the
 * exit code; BIKE_EXIT_OK otherwise. */
struct bike_out;
int bike_cli_open_out(const char *cmd, const char *dir, unsigned formats,
                      struct bike_out **out);

/* Publishes out (bike_out_commit; nothing when out is NULL).  Returns the
 * exit code after printing the message of a failure. */
int bike_cli_commit(const char *cmd, struct bike_out *out);

/* Loads the design at path and builds its model; on failure prints
 * "bikedesign: CMD: FILE: "KEY": rule" and returns BIKE_EXIT_USAGE. */
struct bike_design;
struct bike_model;
int bike_cli_load_design(const char *cmd, const char *path,
                         struct bike_design *d, struct bike_model *m);

/* Prints "bikedesign: CMD: FILE: warning: ..." for each of n accepted
 * measured-data violations (bike_params_violation_text). */
struct bike_params_violation;
void bike_cli_warn_violations(const char *cmd, const char *path,
                              const struct bike_params_violation *v,
                              size_t n);

/* The start of a command on one design: loads path (as
 * bike_cli_load_design), then opens the result folder outdir (NULL: none;
 * bike_cli_open_out) before any work.  Returns the exit code of a failure
 * (its message printed) or BIKE_EXIT_OK. */
int bike_cli_start(const char *cmd, const char *path, const char *outdir,
                   unsigned formats, struct bike_design *d, struct bike_model *m,
                   struct bike_out **out);

/* A command-line word that is not a known option: an unknown option
 * ("-x", "--x") is a usage error; otherwise it becomes *path, unless a
 * WHAT file was given already ("one WHAT file only").  Prints the usage
 * error and returns BIKE_EXIT_USAGE, or returns 0. */
int bike_cli_positional(const char *cmd, const char *usage, const char *arg,
                        const char **path, const char *what);

/* A progress line on stderr for long runs, and their wall time. */
typedef struct bike_cli_progress {
    double t0; /* monotonic clock at the start [s] */
} bike_cli_progress;

void bike_cli_progress_start(bike_cli_progress *p);

/* Seconds since bike_cli_progress_start. */
double bike_cli_progress_seconds(const bike_cli_progress *p);

/* A bike_search_progress_fn (ctx: a bike_cli_progress): "\rN/M
 * evaluations, best V m/s, T s, ETA E s". */
void bike_cli_progress_search(void *ctx, size_t evals, size_t budget,
                              double best);

#endif
