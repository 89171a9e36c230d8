/* io.c: strict design JSON (cJSON) and whole-file reads (result folders
 * and atomic writes: io_out.c). */
#define _GNU_SOURCE
#include "bike_io.h"
#include "bike_io_dtoa.h"
#include "bike_io_json.h"
#include "bike_model.h"
#include "io_rider.h"
#include "io_strict.h"

#include "bike_stat.h"

#include <cjson/cJSON.h>
#include <dirent.h>
#include <errno.h>
#include <fcntl.h>
#include <limits.h>
#include <math.h>
#include <signal.h>
#include <stdarg.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>
#include <sys/stat.h>
#include <sys/types.h>
#include <unistd.h>

/* What a file that is not a regular one is, for a message. */
static const char *file_kind(mode_t mode)
{
    if (S_ISDIR(mode)) {
        return "a folder";
    }
    if (S_ISFIFO(mode)) {
        return "a named pipe";
    }
    if (S_ISCHR(mode)) {
        return "a character device";
    }
    if (S_ISBLK(mode)) {
        return "a block device";
    }
    if (S_ISSOCK(mode)) {
        return "a socket";
    }
    return "a special file";
}

int bike_io_read_fd(int fd, const char *name, char **text, size_t *len,
                    bike_err *err)
{
    struct stat sb;
    char *buf;
    size_t n = 0;

    *text = NULL;
    *len = 0;
    if (fstat(fd, &sb) != 0) {
        int e = errno;
        close(fd);
        return bike_err_file(err, BIKE_EIO, name, "cannot read: %s",
                             strerror(e));
    }
    if (!S_ISREG(sb.st_mode)) {
        close(fd);
        return bike_err_file(err, BIKE_EINVAL, name,
                             "not a regular file (%s); inputs are read from "
                             "regular files only",
                             file_kind(sb.st_mode));
    }
    if ((size_t)sb.st_size > BIKE_IO_MAX_FILE) {
        close(fd);
        return bike_err_file(err, BIKE_EINVAL, name,
                             "file too large (%lld bytes; the limit is %u)",
                             (long long)sb.st_size, BIKE_IO_MAX_FILE);
    }
    buf = malloc((size_t)sb.st_size + 1);
    if (buf == NULL) {
        close(fd);
        return bike_err_file(err, BIKE_ENOMEM, name, "out of memory");
    }
    while (n < (size_t)sb.st_size) {
        ssize_t r = read(fd, buf + n, (size_t)sb.st_size - n);
        if ((r < 0) && (errno == EINTR)) {
            continue;
        }
        if (r < 0) {
            free(buf);
            close(fd);
            return bike_err_file(err, BIKE_EIO, name, "read error: %s",
                                 strerror(errno));
        }
        if (r == 0) {
            break; /* the file shrank: keep what was there */
        }
        n += (size_t)r;
    }
    close(fd);
    buf[n] = '\0';
    *text = buf;
    *len = n;
    return BIKE_OK;
}

int bike_io_read_file(const char *path, char **text, size_t *len,
                      bike_err *err)
{
    /* O_NONBLOCK: the open of a named pipe (or a device) returns at once
     * instead of waiting for a writer, and bike_io_read_fd then refuses
     * it; a regular file reads the same with it. */
    int fd = open(path, O_RDONLY | O_NONBLOCK | O_CLOEXEC);

    *text = NULL;
    *len = 0;
    if (fd < 0) {
        int e = errno;
        (void)bike_err_file(err, BIKE_EIO, path, "cannot open: %s%s",
                            strerror(e),
                            ((e == ENOENT) && (strcmp(path, "-") == 0))
                                ? " (standard input is not read: give a "
                                  "file)"
                                : "");
        if ((err != NULL) && (e == ENOENT)) {
            err->kind = BIKE_ERR_NO_FILE;
        }
        return BIKE_EIO;
    }
    return bike_io_read_fd(fd, path, text, len, err);
}

int bike_io_fail_line(bike_err *err, int status, const char *path, size_t line,
                      const char *key, const char *fmt, ...)
{
    bike_err_place at = {(key != NULL) ? BIKE_ERR_KEY : BIKE_ERR_NONE, path,
                         key, line, 0};
    char where[BIKE_ERR_MSG], rule[BIKE_ERR_MSG];
    int n = snprintf(where, sizeof(where), "%s: ", path);
    size_t used = ((n > 0) && ((size_t)n < sizeof(where))) ? (size_t)n : 0;
    va_list ap;

    if ((line > 0) && (used < sizeof(where))) {
        n = snprintf(where + used, sizeof(where) - used, "line %zu: ", line);
        used +=
            ((n > 0) && ((size_t)n < sizeof(where) - used)) ? (size_t)n : 0;
    }
    if ((key != NULL) && (used < sizeof(where))) {
        (void)snprintf(where + used, sizeof(where) - used, "\"%.64s\": ", key);
    }
    va_start(ap, fmt);
    (void)vsnprintf(rule, sizeof(rule), fmt, ap);
    va_end(ap);
    return bike_err_at(err, status, &at, where, "%s", rule);
}

/* The 26 parameter names, then extra (NULL-terminated), into keys. */
static void param_keys(const char **keys, const char *const *extra)
{
    const bike_param_info *tab = bike_params_table();
    size_t i, n = 0;

    for (i = 0; i < BIKE_NPARAMS; i++) {
        keys[n++] = tab[i].name;
    }
    for (i = 0; (extra != NULL) && (extra[i] != NULL); i++) {
        keys[n++] = extra[i];
    }
    keys[n] = NULL;
}

/* "uncertainty": {"KEY": sigma, ...}, KEY a parameter name, sigma a
 * finite number >= 0. */
static int parse_uncertainty(const bike_io_strict *s, const cJSON *obj,
                             bike_design *d)
{
    const char *keys[BIKE_NPARAMS + 1];
    const cJSON *item;
    int st;

    if (!cJSON_IsObject(obj)) {
        return bike_io_strict_fail(s, obj,
                                   "must be an object of standard "
                                   "deviations by parameter name");
    }
    param_keys(keys, NULL);
    st = bike_io_strict_keys(s, obj, keys,
                             "standard deviations are given by the 26 "
                             "benchmark parameter names");
    if (st != BIKE_OK) {
        return st;
    }
    d->has_uncertainty = 1;
    for (item = obj->child; item != NULL; item = item->next) {
        int k = bike_params_find(item->string);
        if (!bike_io_strict_is_number(item, 0.0, HUGE_VAL)) {
            return bike_io_strict_fail(s, item,
                                       "must be a finite standard "
                                       "deviation >= 0 (%s)",
                                       bike_params_table()[k].unit);
        }
        d->sigma[k] = item->valuedouble;
        d->has_sigma[k] = 1;
    }
    return BIKE_OK;
}

/* "correlation": {"KEY": {"KEY2": r, ...}, ...} (see bike_io.h); parsed
 * after "uncertainty", whose sigmas it needs. */
static int parse_correlation(const bike_io_strict *s, const cJSON *obj,
                             bike_design *d)
{
    double L[BIKE_NPARAMS * BIKE_NPARAMS];
    const bike_param_info *tab = bike_params_table();
    const char *keys[BIKE_NPARAMS + 1];
    unsigned char given[BIKE_NPARAMS][BIKE_NPARAMS];
    const cJSON *row, *item;
    size_t i, bad = 0;
    int st;

    if (!cJSON_IsObject(obj)) {
        return bike_io_strict_fail(s, obj,
                                   "must be an object of objects of "
                                   "correlation coefficients by "
                                   "parameter name");
    }
    param_keys(keys, NULL);
    st = bike_io_strict_keys(s, obj, keys,
                             "correlations are given by the 26 benchmark "
                             "parameter names");
    if (st != BIKE_OK) {
        return st;
    }
    memset(given, 0, sizeof(given));
    memset(d->corr, 0, sizeof(d->corr));
    for (row = obj->child; row != NULL; row = row->next) {
        int a = bike_params_find(row->string);
        if (!cJSON_IsObject(row)) {
            return bike_io_strict_fail(s, row,
                                       "must be an object of "
                                       "coefficients by parameter "
                                       "name");
        }
        st = bike_io_strict_keys(s, row, keys, NULL);
        if (st != BIKE_OK) {
            return st;
        }
        for (item = row->child; item != NULL; item = item->next) {
            int b = bike_params_find(item->string);
            if (a == b) {
                return bike_io_strict_fail(s, item,
                                           "a parameter's correlation with "
                                           "itself is 1 and is not given");
            }
            if (given[a][b]) {
                return bike_io_strict_fail(s, item,
                                           "the pair is given twice (also "
                                           "as \"%s\": \"%s\")",
                                           item->string, row->string);
            }
            if (!bike_io_strict_is_number(item, -1.0, 1.0)) {
                return bike_io_strict_fail(s, item,
                                           "must be a number in [-1, 1]");
            }
            if (!(d->sigma[a] > 0.0) || !(d->sigma[b] > 0.0)) {
                return bike_io_strict_fail(s, item,
                                           "both parameters need a "
                                           "standard deviation > 0 in "
                                           "\"uncertainty\"");
            }
            given[a][b] = given[b][a] = 1;
            d->corr[a][b] = d->corr[b][a] = item->valuedouble;
        }
    }
    for (i = 0; i < BIKE_NPARAMS; i++) {
        d->corr[i][i] = 1.0;
    }
    if (bike_stat_cholesky_psd(BIKE_NPARAMS, &d->corr[0][0], L, &bad) !=
        BIKE_OK) {
        char key[64];
        (void)snprintf(key, sizeof(key), "correlation.%s", tab[bad].name);
        return bike_io_strict_fail_key(s, key,
                                       "the correlation matrix is not "
                                       "positive semi-definite (no joint "
                                       "distribution has these "
                                       "coefficients; found at this "
                                       "parameter's row, in table order)");
    }
    d->has_correlation = 1;
    return BIKE_OK;
}

/* Every parameter missing from obj, named at once: the first with its
 * meaning, then the others. */
static int missing_params(const bike_io_strict *s, const cJSON *obj,
                          const int seen[BIKE_NPARAMS])
{
    const bike_param_info *tab = bike_params_table();
    char more[BIKE_ERR_MSG] = "";
    size_t i, first = BIKE_NPARAMS, nmore = 0, used = 0;

    for (i = 0; i < BIKE_NPARAMS; i++) {
        if (seen[i]) {
            continue;
        }
        if (first == BIKE_NPARAMS) {
            first = i;
            continue;
        }
        nmore++;
    }
    if (first == BIKE_NPARAMS) {
        return BIKE_OK;
    }
    if (nmore > 0) {
        int n =
            snprintf(more, sizeof(more), "; %zu more key%s missing:", nmore,
                     (nmore == 1) ? " is" : "s are");
        used = (n > 0) ? (size_t)n : 0;
        for (i = first + 1; (i < BIKE_NPARAMS) && (used < sizeof(more)); i++) {
            if (!seen[i]) {
                n = snprintf(more + used, sizeof(more) - used, "%s \"%s\"",
                             (more[used - 1] == ':') ? "" : ",", tab[i].name);
                used += (n > 0) ? (size_t)n : 0;
            }
        }
    }
    return bike_io_strict_missing(
        s, obj, tab[first].name, "missing key (%s, %s)%s",
        tab[first].description, tab[first].unit, more);
}

int bike_io_design_from_json(const bike_io_strict *s, const cJSON *obj,
                             bike_design *d)
{
    static const char *const EXTRA[] = {
        "name",        "description", "source", "measured", "allow_unphysical",
        "uncertainty", "correlation", "rider",  "fit",      NULL};
    const bike_param_info *tab = bike_params_table();
    const char *keys[BIKE_NPARAMS + 10];
    int seen[BIKE_NPARAMS] = {0};
    const cJSON *item, *corr = NULL, *rider = NULL;
    bike_err e2;
    int st;

    memset(d, 0, sizeof(*d));
    param_keys(keys, EXTRA);
    st = bike_io_strict_keys(s, obj, keys,
                             "a design has the 26 benchmark parameters and "
                             "optional \"name\", \"description\", "
                             "\"source\", \"measured\", "
                             "\"allow_unphysical\", \"uncertainty\", "
                             "\"correlation\", \"rider\", \"fit\"");
    for (item = obj->child; (st == BIKE_OK) && (item != NULL);
         item = item->next) {
        const char *key = item->string;
        int k = bike_params_find(key);
        if (k >= 0) {
            double v = 0.0;
            if (!cJSON_IsNumber(item)) {
                st = bike_io_strict_fail(s, item, "must be a number (%s)",
                                         tab[k].unit);
            } else {
                st = bike_io_strict_number(s, item, -HUGE_VAL, HUGE_VAL, NULL,
                                           &v);
            }
            *bike_params_at(&d->p, (size_t)k) = v;
            seen[k] = 1;
        } else if (strcmp(key, "name") == 0) {
            st = bike_io_strict_string(s, item, d->name, sizeof(d->name));
        } else if (strcmp(key, "description") == 0) {
            st = bike_io_strict_string(s, item, d->description,
                                       sizeof(d->description));
        } else if (strcmp(key, "source") == 0) {
            st = bike_io_strict_string(s, item, d->source, sizeof(d->source));
        } else if (strcmp(key, "measured") == 0) {
            st = bike_io_strict_bool(s, item, &d->measured);
        } else if (strcmp(key, "allow_unphysical") == 0) {
            st = bike_io_strict_bool(s, item, &d->allow_unphysical);
        } else if (strcmp(key, "uncertainty") == 0) {
            st = parse_uncertainty(s, item, d);
        } else if (strcmp(key, "rider") == 0) {
            rider = item;
            st = bike_io_rider_from_json(s, item, d);
        } else if (strcmp(key, "fit") == 0) {
            st = bike_io_fit_from_json(s, item, d);
        } else {
            corr = item; /* "correlation" (strict_keys knows no other) */
        }
    }
    if ((st == BIKE_OK) && (corr != NULL)) {
        st = parse_correlation(s, corr, d);
    }
    if (st == BIKE_OK) {
        st = missing_params(s, obj, seen);
    }
    if (st != BIKE_OK) {
        return st;
    }
    if (d->measured || d->allow_unphysical) {
        st = bike_params_check_measured(
            &d->p, d->has_uncertainty ? d->sigma : NULL, d->allow_unphysical,
            d->viol, &d->nviol, &e2);
    } else {
        st = bike_params_check(&d->p, &e2);
    }
    if (st == BIKE_OK) {
        /* A design the model cannot be built from (a singular mass
         * matrix, values that overflow) is refused here, where the
         * message can say on which line the key is. */
        bike_model m;
        st = bike_model_from_params(&d->p, &m, &e2);
    }
    if (st != BIKE_OK) {
        return bike_io_strict_fail_err(s, obj, "", &e2);
    }
    return (rider != NULL) ? bike_io_rider_check(s, rider, d) : BIKE_OK;
}

int bike_io_resolve(const char *path, const char *rel, char *dst, size_t cap)
{
    const char *slash = strrchr(path, '/');
    int n;

    if ((rel[0] == '/') || (slash == NULL)) {
        n = snprintf(dst, cap, "%s", rel);
    } else {
        n = snprintf(dst, cap, "%.*s/%s", (int)(slash - path), path, rel);
    }
    return ((n < 0) || ((size_t)n >= cap)) ? -1 : 0;
}

/* The name of a design or config without one: its file name up to the
 * first '.'. */
void bike_io_default_name(const char *path, char *name, size_t cap)
{
    const char *base = strrchr(path, '/');
    size_t n;

    base = (base != NULL) ? base + 1 : path;
    n = strcspn(base, ".");
    n = (n < cap) ? n : cap - 1;
    memcpy(name, base, n);
    name[n] = '\0';
}

int bike_io_parse_design(const char *text, size_t len, const char *path,
                         bike_design *d, bike_err *err)
{
    bike_io_strict s = {path, err, BIKE_IO_STRICT_NESTED, 0, NULL, 0, NULL};
    cJSON *root = NULL;
    int st;

    memset(d, 0, sizeof(*d));
    st = bike_io_strict_parse(&s, text, len, "a design", &root);
    if (st == BIKE_OK) {
        st = bike_io_design_from_json(&s, root, d);
    }
    if ((st == BIKE_OK) && (d->name[0] == '\0')) {
        bike_io_default_name(path, d->name, sizeof(d->name));
    }
    cJSON_Delete(root);
    return st;
}

int bike_io_load_design(const char *path, bike_design *d, bike_err *err)
{
    char *text;
    size_t len;
    int st = bike_io_read_file(path, &text, &len, err);

    if (st != BIKE_OK) {
        return st;
    }
    st = bike_io_parse_design(text, len, path, d, err);
    free(text);
    return st;
}

/* The JSON literal of text (escaped by cJSON), or NULL: bytes that are not
 * UTF-8 become U+FFFD and the string is cut to whole characters within
 * max bytes (bike_json_utf8_fit), so that the reader, which holds max
 * bytes and refuses what is not UTF-8, reads the design back. */
char *bike_io_json_literal(const char *text, size_t max)
{
    char *fixed = bike_json_utf8_fit(text, max);
    cJSON *sj = (fixed != NULL) ? cJSON_CreateString(fixed) : NULL;
    char *q = (sj != NULL) ? cJSON_PrintUnformatted(sj) : NULL;

    cJSON_Delete(sj);
    free(fixed);
    return q;
}

/* The shortest text of v that reads back exactly, laid out as "%.17g"
 * (bike_io_dtoa: 60, not the 6e+01 of "%.1g"); "0" for either zero. */
void bike_io_json_number(char *num, size_t cap, double v)
{
    char buf[BIKE_IO_DTOA_MAX];

    (void)bike_io_dtoa(v, buf);
    (void)snprintf(num, cap, "%s", (v == 0.0) ? "0" : buf);
}

char *bike_io_design_json(const bike_design *d)
{
    static const char *const SKEYS[3] = {"name", "description", "source"};
    const bike_param_info *tab = bike_params_table();
    const char *svals[3] = {d->name, d->description, d->source};
    const size_t smax[3] = {sizeof(d->name) - 1, sizeof(d->description) - 1,
                            sizeof(d->source) - 1};
    char *lit[3] = {NULL, NULL, NULL};
    char *rider = bike_io_rider_json(d);
    size_t cap = 64, pos = 0, i;
    char *buf = NULL;
    int more;

    if (rider == NULL) {
        goto done;
    }

    /* Size first: each escaped string, and 26 numbers of at most 24
     * characters with their keys, twice (values and uncertainties). */
    for (i = 0; i < 3; i++) {
        if (svals[i][0] != '\0') {
            lit[i] = bike_io_json_literal(svals[i], smax[i]);
            if (lit[i] == NULL) {
                goto done;
            }
            cap += strlen(SKEYS[i]) + strlen(lit[i]) + 8;
        }
    }
    cap += 2 * BIKE_NPARAMS * 48 + 128 + strlen(rider);
    if (d->has_correlation) {
        /* A row per key, a pair at most 8 + 24 + 6 characters. */
        cap += BIKE_NPARAMS * (16 + BIKE_NPARAMS * 40);
    }
    buf = malloc(cap);
    if (buf == NULL) {
        goto done;
    }
    pos += (size_t)snprintf(buf + pos, cap - pos, "{\n");
    for (i = 0; i < 3; i++) {
        if (lit[i] != NULL) {
            pos += (size_t)snprintf(buf + pos, cap - pos, "  \"%s\": %s,\n",
                                    SKEYS[i], lit[i]);
        }
    }
    if (d->measured) {
        pos += (size_t)snprintf(buf + pos, cap - pos, "  \"measured\": true,\n");
    }
    if (d->allow_unphysical) {
        pos += (size_t)snprintf(buf + pos, cap - pos,
                                "  \"allow_unphysical\": true,\n");
    }
    more = d->has_uncertainty || d->has_correlation;
    for (i = 0; i < BIKE_NPARAMS; i++) {
        char num[32];
        bike_io_json_number(num, sizeof(num), bike_params_get(&d->p, i));
        pos += (size_t)snprintf(buf + pos, cap - pos, "  \"%s\": %s%s\n",
                                tab[i].name, num,
                                ((i + 1 < BIKE_NPARAMS) || more ||
                                 (rider[0] != '\0'))
                                    ? ","
                                    : "");
    }
    if (rider[0] != '\0') {
        pos += (size_t)snprintf(buf + pos, cap - pos, "%s%s\n", rider,
                                more ? "," : "");
    }
    if (d->has_uncertainty) {
        const char *sep = "";
        pos += (size_t)snprintf(buf + pos, cap - pos, "  \"uncertainty\": {");
        for (i = 0; i < BIKE_NPARAMS; i++) {
            char num[32];
            if (!d->has_sigma[i]) {
                continue;
            }
            bike_io_json_number(num, sizeof(num), d->sigma[i]);
            pos += (size_t)snprintf(buf + pos, cap - pos, "%s\n    \"%s\": %s",
                                    sep, tab[i].name, num);
            sep = ",";
        }
        pos += (size_t)snprintf(buf + pos, cap - pos, "%s}%s\n",
                                (sep[0] != '\0') ? "\n  " : "",
                                d->has_correlation ? "," : "");
    }
    if (d->has_correlation) {
        const char *rsep = "";
        size_t j;
        pos += (size_t)snprintf(buf + pos, cap - pos, "  \"correlation\": {");
        for (i = 0; i < BIKE_NPARAMS; i++) {
            const char *sep = "";
            for (j = i + 1; j < BIKE_NPARAMS; j++) {
                char num[32];
                if (d->corr[i][j] == 0.0) {
                    continue;
                }
                if (sep[0] == '\0') {
                    pos += (size_t)snprintf(buf + pos, cap - pos,
                                            "%s\n    \"%s\": {", rsep,
                                            tab[i].name);
                }
                bike_io_json_number(num, sizeof(num), d->corr[i][j]);
                pos += (size_t)snprintf(buf + pos, cap - pos, "%s\"%s\": %s",
                                        sep, tab[j].name, num);
                sep = ", ";
            }
            if (sep[0] != '\0') {
                pos += (size_t)snprintf(buf + pos, cap - pos, "}");
                rsep = ",";
            }
        }
        pos += (size_t)snprintf(buf + pos, cap - pos, "%s}\n",
                                (rsep[0] != '\0') ? "\n  " : "");
    }
    (void)snprintf(buf + pos, cap - pos, "}\n");
done:
    for (i = 0; i < 3; i++) {
        free(lit[i]);
    }
    free(rider);
    return buf;
}
