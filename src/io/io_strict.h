/* io_strict.h (private to src/io): the checks of a strict JSON reader.
 *
 * Every check takes the item (NULL: the key is absent) and its full key as
 * the config writes it ("sweeps[0].range"); a failure is BIKE_EINVAL with
 * the message FILE: "KEY": RULE in s->err.  An absent optional item leaves
 * *out unchanged and passes.
 */
#ifndef BIKE_IO_STRICT_H
#define BIKE_IO_STRICT_H

#include <cjson/cJSON.h>
#include <stddef.h>

#include "bike_err.h"

typedef struct bike_io_strict {
    const char *path; /* the file, for messages */
    bike_err *err;
} bike_io_strict;

/* Sets the message FILE: "KEY": RULE (printf-style rule); BIKE_EINVAL. */
int bike_io_strict_fail(const bike_io_strict *s, const char *key,
                        const char *fmt, ...)
#if defined(__GNUC__)
    __attribute__((format(printf, 3, 4)))
#endif
    ;

/* Parses text (len bytes, text[len] == NUL) into *root: a NUL inside or
 * malformed JSON is "FILE: not valid JSON (error near byte N)". */
int bike_io_strict_parse(const bike_io_strict *s, const char *text,
                         size_t len, cJSON **root);

/* obj must be an object without duplicate keys whose keys are all in the
 * NULL-terminated allowed (key names obj: "" for the top level). */
int bike_io_strict_keys(const bike_io_strict *s, const cJSON *obj,
                        const char *key, const char *const *allowed);

/* A finite number in [lo, hi]. */
int bike_io_strict_number(const bike_io_strict *s, const cJSON *it,
                          const char *key, double lo, double hi,
                          double *out);

/* A whole number in [lo, hi] (hi <= 1e15). */
int bike_io_strict_count(const bike_io_strict *s, const cJSON *it,
                         const char *key, double lo, double hi,
                         size_t *out);

/* A string shorter than cap bytes. */
int bike_io_strict_string(const bike_io_strict *s, const cJSON *it,
                          const char *key, char *dst, size_t cap);

/* [lower, upper]: two finite numbers, lower <= upper. */
int bike_io_strict_pair(const bike_io_strict *s, const cJSON *it,
                        const char *key, double *lo, double *hi);

/* The name of a result file: letters, digits, '_' and '-' only, 1 to cap-1
 * characters. */
int bike_io_strict_name(const bike_io_strict *s, const cJSON *it,
                        const char *key, char *dst, size_t cap);

#endif
