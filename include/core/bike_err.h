/* bike_err.h: status codes and the caller-owned error message buffer.
 *
 * Every fallible function of bikedesign returns an int status (BIKE_OK or a
 * negative BIKE_E* code) and, on failure, fills a caller-provided bike_err
 * with a complete sentence that names the file, key and rule where there is
 * one.  There is no global error state.
 */
#ifndef BIKE_ERR_H
#define BIKE_ERR_H

#include <stddef.h>

enum {
    BIKE_OK = 0,
    BIKE_EINVAL = -1,  /* bad input: a value or file that breaks a rule */
    BIKE_EIO = -2,     /* a file could not be read or written */
    BIKE_ENOMEM = -3,  /* out of memory */
    BIKE_EFAIL = -4,   /* the numerical work failed (e.g. integrator) */
    BIKE_ENOTFOUND = -5 /* a name that is not known */
};

#define BIKE_ERR_MSG 512

typedef struct bike_err {
    char msg[BIKE_ERR_MSG];
} bike_err;

/* Sets err->msg printf-style (err may be NULL); returns status unchanged so
 * callers can write `return bike_err_set(err, BIKE_EINVAL, ...)`. */
int bike_err_set(bike_err *err, int status, const char *fmt, ...)
#if defined(__GNUC__)
    __attribute__((format(printf, 3, 4)))
#endif
    ;

/* Prepends "prefix: " to an existing message (e.g. a file name). */
void bike_err_prefix(bike_err *err, const char *prefix);

/* A short constant string for a status code. */
const char *bike_strerror(int status);

#endif
