/* io_bp.c: read and write the benchmark-parameter text files of the
 * BicycleParameters Python package (see bike_io_bp.h).
 *
 * Grammar of a line, after stripping leading and trailing white space:
 *   empty | '#' anything | NAME ws* '=' ws* VALUE
 *   VALUE = NUMBER [ws* '+/-' ws* NUMBER]
 *         | '(' NUMBER ws* '+/-' ws* NUMBER ')' EXPONENT   (uncertainties'
 *           shared-exponent form, e.g. "(1.2+/-0.1)e-05")
 * NUMBER is what strtod reads (finite).  Anything else is an error that
 * names the line.
 */
#include "bike_io_bp.h"
#include "bike_io.h"

#include <ctype.h>
#include <errno.h>
#include <math.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

/* Longest line kept for parsing; longer lines are an error. */
#define BP_LINE_MAX 1024

const char *bike_io_bp_name(size_t i)
{
    const bike_param_info *tab = bike_params_table();

    if (i >= BIKE_NPARAMS) {
        return NULL;
    }
    if (strcmp(tab[i].name, "lambda") == 0) {
        return "lam";
    }
    return tab[i].name;
}

static int find_bp_name(const char *name)
{
    size_t i;

    for (i = 0; i < BIKE_NPARAMS; i++) {
        if (strcmp(bike_io_bp_name(i), name) == 0) {
            return (int)i;
        }
    }
    return -1;
}

static const char *skip_ws(const char *s)
{
    while ((*s != '\0') && isspace((unsigned char)*s)) {
        s++;
    }
    return s;
}

/* Reads a number at *s (strtod), advancing *s; 0 on success.  Sets
 * *nonfinite when the text is a number that is not finite. */
static int read_number(const char **s, double *x, int *nonfinite)
{
    char *end;

    *nonfinite = 0;
    if ((**s == '\0') || isspace((unsigned char)**s)) {
        return -1;
    }
    errno = 0;
    *x = strtod(*s, &end);
    if (end == *s) {
        return -1;
    }
    *s = end;
    if (!isfinite(*x) || (errno == ERANGE && fabs(*x) > 1.0)) {
        *nonfinite = 1;
        return -1;
    }
    return 0;
}

/* Parses VALUE (s is the text after '=', trailing space removed). */
static int parse_value(const char *s, double *x, int *uncertain,
                       int *nonfinite)
{
    double u;

    *uncertain = 0;
    s = skip_ws(s);
    if (*s == '(') {
        const char *num0;
        size_t numlen;
        s = skip_ws(s + 1);
        num0 = s;
        if (read_number(&s, x, nonfinite) != 0) {
            return -1;
        }
        numlen = (size_t)(s - num0);
        s = skip_ws(s);
        if (strncmp(s, "+/-", 3) != 0) {
            return -1;
        }
        s = skip_ws(s + 3);
        if (read_number(&s, &u, nonfinite) != 0) {
            return -1;
        }
        s = skip_ws(s);
        if (*s != ')') {
            return -1;
        }
        s++;
        if ((*s == 'e') || (*s == 'E')) {
            /* Re-read mantissa and exponent as one literal so the value is
             * the correctly rounded one, as if written "1.2e-05". */
            char buf[128];
            const char *b = buf;
            int n = snprintf(buf, sizeof(buf), "%.*s%s", (int)numlen, num0,
                             s);
            if ((n < 0) || ((size_t)n >= sizeof(buf)) ||
                (read_number(&b, x, nonfinite) != 0) || (*b != '\0')) {
                return -1;
            }
        } else if (*s != '\0') {
            return -1;
        }
        *uncertain = 1;
        return 0;
    }
    if (read_number(&s, x, nonfinite) != 0) {
        return -1;
    }
    s = skip_ws(s);
    if (*s == '\0') {
        return 0;
    }
    if (strncmp(s, "+/-", 3) != 0) {
        return -1;
    }
    s = skip_ws(s + 3);
    if (read_number(&s, &u, nonfinite) != 0) {
        return -1;
    }
    s = skip_ws(s);
    if (*s != '\0') {
        return -1;
    }
    *uncertain = 1;
    return 0;
}

int bike_io_bp_parse(const char *text, size_t len, const char *path,
                     bike_params *p, size_t *n_uncertain, bike_err *err)
{
    size_t seen_line[BIKE_NPARAMS] = {0};
    size_t lineno = 0, pos = 0, nunc = 0, i;
    bike_params q;
    char line[BP_LINE_MAX];
    int st;

    memset(&q, 0, sizeof(q));
    while (pos < len) {
        size_t start = pos, n;
        char *name, *eq, *end, *val;
        double x;
        int idx, uncertain, nonfinite;

        while ((pos < len) && (text[pos] != '\n')) {
            pos++;
        }
        n = pos - start;
        if (pos < len) {
            pos++; /* the newline */
        }
        lineno++;
        if (memchr(text + start, '\0', n) != NULL) {
            return bike_err_set(err, BIKE_EINVAL,
                                "%s: line %zu: contains a NUL byte", path,
                                lineno);
        }
        if (n >= sizeof(line)) {
            return bike_err_set(err, BIKE_EINVAL,
                                "%s: line %zu: longer than %d characters",
                                path, lineno, BP_LINE_MAX - 1);
        }
        memcpy(line, text + start, n);
        line[n] = '\0';
        /* Trim (this also drops a '\r' of CRLF files). */
        end = line + n;
        while ((end > line) && isspace((unsigned char)end[-1])) {
            *--end = '\0';
        }
        name = (char *)skip_ws(line);
        if ((*name == '\0') || (*name == '#')) {
            continue;
        }
        eq = strchr(name, '=');
        if (eq == NULL) {
            return bike_err_set(err, BIKE_EINVAL,
                                "%s: line %zu: expected 'name = value'",
                                path, lineno);
        }
        val = eq + 1;
        end = eq;
        while ((end > name) && isspace((unsigned char)end[-1])) {
            end--;
        }
        *end = '\0';
        idx = find_bp_name(name);
        if (idx < 0) {
            return bike_err_set(err, BIKE_EINVAL,
                                "%s: line %zu: \"%s\": unknown parameter "
                                "name",
                                path, lineno, name);
        }
        if (seen_line[idx] != 0) {
            return bike_err_set(err, BIKE_EINVAL,
                                "%s: line %zu: \"%s\": duplicate (first on "
                                "line %zu)",
                                path, lineno, name, seen_line[idx]);
        }
        if (parse_value(val, &x, &uncertain, &nonfinite) != 0) {
            return bike_err_set(err, BIKE_EINVAL,
                                "%s: line %zu: \"%s\": %s", path, lineno,
                                name,
                                nonfinite ? "must be a finite number"
                                          : "expected a number, optionally "
                                            "with +/-uncertainty");
        }
        seen_line[idx] = lineno;
        *bike_params_at(&q, (size_t)idx) = x;
        if (uncertain) {
            nunc++;
        }
    }
    for (i = 0; i < BIKE_NPARAMS; i++) {
        if (seen_line[i] == 0) {
            return bike_err_set(err, BIKE_EINVAL,
                                "%s: line %zu: \"%s\": missing parameter "
                                "(end of file)",
                                path, lineno, bike_io_bp_name(i));
        }
    }
    st = bike_params_check(&q, err);
    if (st != BIKE_OK) {
        bike_err_prefix(err, path);
        return st;
    }
    *p = q;
    if (n_uncertain != NULL) {
        *n_uncertain = nunc;
    }
    return BIKE_OK;
}

int bike_io_bp_load(const char *path, bike_params *p, size_t *n_uncertain,
                    bike_err *err)
{
    char *text = NULL;
    size_t len = 0;
    int st = bike_io_read_file(path, &text, &len, err);

    if (st != BIKE_OK) {
        return st;
    }
    st = bike_io_bp_parse(text, len, path, p, n_uncertain, err);
    free(text);
    return st;
}

/* Shortest %g form of x that strtod reads back as x. */
static void exact_number(char *buf, size_t cap, double x)
{
    int prec;

    if (x == 0.0) {
        (void)snprintf(buf, cap, "%s", signbit(x) ? "-0.0" : "0.0");
        return;
    }
    for (prec = 1; prec <= 17; prec++) {
        (void)snprintf(buf, cap, "%.*g", prec, x);
        if (strtod(buf, NULL) == x) {
            break;
        }
    }
}

char *bike_io_bp_text(const bike_params *p, const char *comment)
{
    size_t cap = 64 * (BIKE_NPARAMS + 1) + 16, pos = 0, i;
    char *buf;
    int n;

    if (comment != NULL) {
        cap += strlen(comment);
    }
    buf = malloc(cap);
    if (buf == NULL) {
        return NULL;
    }
    buf[0] = '\0';
    if (comment != NULL) {
        /* One line: newlines in the comment would start non-comment lines. */
        n = snprintf(buf, cap, "# ");
        pos = (size_t)n;
        for (i = 0; comment[i] != '\0'; i++) {
            buf[pos++] = ((comment[i] == '\n') || (comment[i] == '\r'))
                             ? ' '
                             : comment[i];
        }
        buf[pos++] = '\n';
        buf[pos] = '\0';
    }
    for (i = 0; i < BIKE_NPARAMS; i++) {
        char num[40];
        exact_number(num, sizeof(num), bike_params_get(p, i));
        n = snprintf(buf + pos, cap - pos, "%s = %s\n", bike_io_bp_name(i),
                     num);
        if ((n < 0) || ((size_t)n >= cap - pos)) {
            free(buf);
            return NULL;
        }
        pos += (size_t)n;
    }
    return buf;
}
