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
int bike_cmd_handling(int argc, char **argv);
int bike_cmd_experiments(int argc, char **argv);
int bike_cmd_search(int argc, char **argv);
int bike_cmd_analyze(int argc, char **argv);
int bike_cmd_compare(int argc, char **argv);
int bike_cmd_import(int argc, char **argv);
int bike_cmd_export(int argc, char **argv);
int bike_cmd_new(int argc, char **argv);
int bike_cmd_parts(int argc, char **argv);
int bike_cmd_gallery(int argc, char **argv);
int bike_cmd_validate(int argc, char **argv);
int bike_cmd_sensitivity(int argc, char **argv);
int bike_cmd_study(int argc, char **argv);

/* "bikedesign 0.1.0" or "bikedesign 0.1.0 (git e98a2c1-dirty)": the
 * VERSION file and, when the build ran in a git checkout, git describe.
 * `bikedesign --version` and `bikedesign CMD --version` print it. */
const char *bike_cli_version(void);

/* The installed data: `make install` puts the designs folder
 * in PREFIX/share/bikedesign beside PREFIX/bin/bikedesign.  An input file
 * or folder named by a relative path that does not exist from the current
 * folder (and holds no "..") is looked up, in this order, as ROOT/PATH and
 * ROOT/designs/PATH for ROOT = $BIKEDESIGN_DATA (when set), then the
 * binary's own ../share/bikedesign (found from /proc/self/exe, so a
 * staged install under DESTDIR works too).  Returns the first that
 * exists (kept for the life of the process), else path itself, so that
 * the message names what the user typed. */
#define BIKE_DATA_ENV "BIKEDESIGN_DATA"
const char *bike_cli_data_path(const char *path);

/* The roots searched, in order (at most 2, each up to BIKE_CLI_PATH
 * bytes); their number. */
#define BIKE_CLI_PATH 4096

/* The most numbers a comma-separated list option takes. */
#define BIKE_CLI_LIST_MAX 16
size_t bike_cli_data_roots(char roots[2][BIKE_CLI_PATH]);

/* Where bike_cli_data_path looked for path (which it did not find), as a
 * clause for a message: "looked for x.json here, as designs/x.json and in
 * /usr/local/share/bikedesign"; into buf (always terminated). */
void bike_cli_data_where(const char *path, char *buf, size_t cap);

/* Prints "bikedesign: CMD: MSG" to stderr; the first such message is the
 * error --json reports (bike_cli_print_error). */
void bike_cli_error(const char *cmd, const char *fmt, ...)
#if defined(__GNUC__)
    __attribute__((format(printf, 2, 3)))
#endif
    ;

/* Prints "bikedesign: CMD: MSG" to stderr as a warning: the command goes
 * on, and MSG is not the error that --json reports. */
void bike_cli_warn(const char *cmd, const char *fmt, ...)
#if defined(__GNUC__)
    __attribute__((format(printf, 2, 3)))
#endif
    ;

/* Prints "bikedesign: CMD: MSG" for err (after bike_err_in_file(err, file)
 * when file is not NULL: the message is then about that file); the first
 * error of the run is the one --json reports, with err's kind and place. */
void bike_cli_fail(const char *cmd, const char *file, bike_err *err);

/* Prints "bikedesign: CMD: FILE: MSG" (printf-style MSG) as an error about
 * FILE. */
void bike_cli_error_in(const char *cmd, const char *file, const char *fmt, ...)
#if defined(__GNUC__)
    __attribute__((format(printf, 3, 4)))
#endif
    ;

/* With --json, a command that fails (exit code != 0) before printing its
 * result prints one JSON object on stdout instead (bike_cli_main calls
 * this): {"command", "error" (the message after "bikedesign: CMD: "),
 * "file", "option", "key", "line", "column" (null when not known),
 * "rule" (the message after the place it names), "exit_code"}, from the
 * first error of the run: its fields are the error's (bike_err.h), never
 * read back from the message.  The human message stays on stderr. */
void bike_cli_print_error(int code);

/* Prints a misuse message and the hint to stderr; returns BIKE_EXIT_USAGE. */
int bike_cli_usage_error(const char *cmd, const char *usage, const char *fmt,
                         ...)
#if defined(__GNUC__)
    __attribute__((format(printf, 3, 4)))
#endif
    ;

/* The same for a misuse of the option OPTION ("--to"): the message (which
 * names it itself) is an error of kind BIKE_ERR_OPTION. */
int bike_cli_option_error(const char *cmd, const char *usage,
                          const char *option, const char *fmt, ...)
#if defined(__GNUC__)
    __attribute__((format(printf, 4, 5)))
#endif
    ;

/* Maps a status to an exit code: BIKE_EINVAL/BIKE_ENOTFOUND (bad usage or
 * input) -> 2; BIKE_EFAIL, BIKE_ENOMEM (the work failed) and BIKE_EIO (a
 * file could not be written) -> 1.  A command that reads its input maps
 * a failure to read it to 2 itself (the input is bad). */
int bike_cli_exit_code(int status);

/* Strict number parsing: the whole string, finite.  Return 0 on success. */
int bike_cli_parse_double(const char *s, double *out);
int bike_cli_parse_size(const char *s, size_t *out);

/* Parses a comma-separated list of exactly n numbers, each as
 * bike_cli_parse_double takes it once the white space around it (spaces,
 * tabs) is dropped: "5, -2" is "5,-2" (the page's x0 field's rule). */
int bike_cli_parse_list(const char *s, double *out, size_t n);

/* Parses a comma-separated list of lo to n numbers into out[0..n-1], the
 * values not given 0; out is left alone when the list is refused. */
int bike_cli_parse_list_min(const char *s, double *out, size_t lo,
                            size_t n);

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

/* Opens the result folder dir for command cmd (bike_out_open: force
 * replaces another command's folder) before any work is done, so that a
 * destination that cannot be written is found at once, sets its figure
 * formats (BIKE_PLOT_* bits, bike_cli_opt_formats) and catches SIGINT,
 * SIGTERM and SIGHUP to remove the staging folder; NULL dir: *out = NULL.
 * On failure prints "bikedesign: CMD: MSG" and returns the exit code;
 * BIKE_EXIT_OK otherwise. */
struct bike_out;
int bike_cli_open_out(const char *cmd, const char *dir, unsigned formats,
                      int force, struct bike_out **out);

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
                   unsigned formats, int force, struct bike_design *d,
                   struct bike_model *m, struct bike_out **out);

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

/* A simulation's progress line (bike_sim_progress_fn, ctx: this):
 * "\rsim: t = T of D s, N right-hand sides (bound B), S s". */
typedef struct bike_cli_sim_progress {
    bike_cli_progress clock;
    double duration; /* [s] */
    size_t bound;    /* the run's work bound */
    int shown;       /* a line was printed (end it with a newline) */
} bike_cli_sim_progress;

void bike_cli_progress_sim(double t, size_t nrhs, void *ctx);

#endif
