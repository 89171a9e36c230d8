/* bike_io_search.h: strict loading of search configs
 * (designs/searches/NAME.json).
 *
 * A config is one JSON object:
 *   "name", "description"  optional strings (name: the file's base name)
 *   "base"                 required: path of the base design, relative to
 *                          the config file's folder
 *   "variables"            required: {"NAME": [lower, upper], ...}, NAME a
 *                          benchmark parameter or a variable of bike_quant.h
 *   "constraints"          optional: the parameters of the core's
 *                          constraint rows (bike_search_constraints;
 *                          `bikedesign search --help` lists them)
 *   "objective"            optional: "type" names a row of
 *                          bike_search_objectives (default: the first);
 *                          the other keys are that row's parameters
 *   "scorer"               optional: "method": "exact" | "sweep", "vmax"
 *                          [m/s], "points", "vtol" [m/s]
 *   "optimizer"            optional: "global", "local" (NLopt names; ""
 *                          no such stage), "screen" (Halton points scored
 *                          before the starts, which begin at the best of
 *                          them; 0 none), "starts", "max_evals" (per
 *                          start), "local_fraction", "xtol_rel",
 *                          "ftol_abs", "seed", "top", "distinct", "threads"
 *   "verify"               optional: "sim_speeds": [v, ...] [m/s] (default:
 *                          inside the stable range and just below it),
 *                          "gains": [["roll-rate", 2], ["roll-angle", 8]]
 *                          (the default; [] for none).  A gain is chosen
 *                          only where the winner is not self-stable.
 *                          "nonlinear": true (the default) | false: the
 *                          nonlinear model's evidence (bike_verify.h).
 * Unknown, duplicate or missing keys, wrong types, non-finite numbers and
 * every rule of bike_search_check_config are errors (BIKE_EINVAL) whose
 * message names the file and the key; an unknown key that is another
 * row's says where it belongs ("objective.min_width": unknown key (it is
 * a constraint: put it under "constraints")).
 */
#ifndef BIKE_IO_SEARCH_H
#define BIKE_IO_SEARCH_H

#include "bike_err.h"
#include "bike_io.h"
#include "bike_search.h"

#define BIKE_IO_SEARCH_MAX_VERIFY 8

/* Default verification gains: roll-rate feedback at 2 m/s and roll-angle
 * feedback at 8 m/s (the speeds of the lab assignment the project grew
 * from), each moved to fit the winner when it does not (see
 * bike_verify_default_gains in bike_verify.h). */
#define BIKE_IO_SEARCH_GAIN_SPEED_RR 2.0
#define BIKE_IO_SEARCH_GAIN_SPEED_RA 8.0

/* The largest side of a load's box a config may give [m]. */
#define BIKE_IO_SEARCH_MAX_BOX 3.0

typedef struct bike_search_gain_spec {
    char feedback[16]; /* "roll-rate" or "roll-angle" */
    double speed;      /* [m/s] */
} bike_search_gain_spec;

typedef struct bike_search_file {
    bike_search_config cfg;
    bike_design base;         /* the loaded base design */
    char name[128];
    char description[512];
    char base_path[1024];     /* as resolved (relative to the cwd) */
    size_t threads;           /* default BIKE_SEARCH_THREADS */
    size_t nsim;              /* 0: default speeds */
    double sim_speeds[BIKE_IO_SEARCH_MAX_VERIFY];
    size_t ngains;            /* default 2: see above */
    int default_gains;        /* no "verify.gains": the default plan,
                                 fitted to the winner */
    bike_search_gain_spec gains[BIKE_IO_SEARCH_MAX_VERIFY];
    int no_nonlinear;         /* "verify": {"nonlinear": false} */
} bike_search_file;

int bike_io_parse_search(const char *text, size_t len, const char *path,
                         bike_search_file *f, bike_err *err);
int bike_io_load_search(const char *path, bike_search_file *f,
                        bike_err *err);

/* bike_io_parse_search with the base design already read (by the caller,
 * from where it decides: the server's designs folder): "base" is still
 * required and resolved into base_path, but not read. */
int bike_io_parse_search_base(const char *text, size_t len, const char *path,
                              const bike_design *base, bike_search_file *f,
                              bike_err *err);

#endif
