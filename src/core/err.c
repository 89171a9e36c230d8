/* err.c: status strings and bike_err formatting. */
#include "bike_err.h"

#include <stdarg.h>
#include <stdio.h>
#include <string.h>

int bike_err_set(bike_err *err, int status, const char *fmt, ...)
{
    if (err != NULL) {
        va_list ap;
        va_start(ap, fmt);
        (void)vsnprintf(err->msg, sizeof(err->msg), fmt, ap);
        va_end(ap);
    }
    return status;
}

void bike_err_prefix(bike_err *err, const char *prefix)
{
    size_t np, nm;

    if ((err == NULL) || (prefix == NULL)) {
        return;
    }
    np = strlen(prefix);
    nm = strlen(err->msg);
    if (np + 2 >= sizeof(err->msg)) {
        return;
    }
    if (np + 2 + nm >= sizeof(err->msg)) {
        nm = sizeof(err->msg) - np - 3;
    }
    memmove(err->msg + np + 2, err->msg, nm);
    memcpy(err->msg, prefix, np);
    err->msg[np] = ':';
    err->msg[np + 1] = ' ';
    err->msg[np + 2 + nm] = '\0';
}

const char *bike_strerror(int status)
{
    switch (status) {
    case BIKE_OK:
        return "success";
    case BIKE_EINVAL:
        return "invalid input";
    case BIKE_EIO:
        return "input/output error";
    case BIKE_ENOMEM:
        return "out of memory";
    case BIKE_EFAIL:
        return "numerical failure";
    case BIKE_ENOTFOUND:
        return "not found";
    default:
        return "unknown error";
    }
}
