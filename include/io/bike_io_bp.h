/* bike_io_bp.h: the plain-text benchmark-parameter format of the
 * BicycleParameters Python package (moorepants/BicycleParameters,
 * data/bicycles/NAME/Parameters/NAMEBenchmark.txt), part of the io module.
 *
 * One parameter a line, `name = value` or `name = value+/-uncertainty`
 * (the `uncertainties` package's text, also `(value+/-u)e-05`); blank lines
 * and lines starting with # are allowed.  Names are the benchmark names of
 * bike_params_table() except `lam` for lambda.  Every parameter must appear
 * exactly once.  Uncertainties are dropped (the count is returned so the
 * caller can say so).
 */
#ifndef BIKE_IO_BP_H
#define BIKE_IO_BP_H

#include <stddef.h>

#include "bike_err.h"
#include "bike_params.h"

/* The format's name of parameter i of bike_params_table() ("lam" for
 * lambda, else the table's name). */
const char *bike_io_bp_name(size_t i);

/* Parses text (text[len] must be NUL).  On success p holds the 26
 * parameters and *n_uncertain (may be NULL) the number of values that came
 * with an uncertainty.  Errors (BIKE_EINVAL) name `path`, the line number
 * and the rule: unknown name, no number, duplicate, non-finite value, a
 * missing parameter; the result must also pass bike_params_check. */
int bike_io_bp_parse(const char *text, size_t len, const char *path,
                     bike_params *p, size_t *n_uncertain, bike_err *err);

/* Reads and parses a file (bike_io_read_file, then bike_io_bp_parse). */
int bike_io_bp_load(const char *path, bike_params *p, size_t *n_uncertain,
                    bike_err *err);

/* The text of p in the same format: an optional `# comment` header line
 * (NULL: none), then one `name = value` line per parameter in table order,
 * each value in the shortest form that reads back exactly.  The caller
 * frees the string; NULL when out of memory. */
char *bike_io_bp_text(const bike_params *p, const char *comment);

#endif
