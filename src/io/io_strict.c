/* io_strict.c: the checks of a strict JSON reader (see io_strict.h). */
#include "io_strict.h"

#include <math.h>
#include <stdarg.h>
#include <stdio.h>
#include <string.h>

int bike_io_strict_fail(const bike_io_strict *s, const char *key,
                        const char *fmt, ...)
{
    char rule[BIKE_ERR_MSG];
    va_list ap;

    va_start(ap, fmt);
    (void)vsnprintf(rule, sizeof(rule), fmt, ap);
    va_end(ap);
    return bike_err_set(s->err, BIKE_EINVAL, "%s: \"%s\": %s", s->path, key,
                        rule);
}

int bike_io_strict_parse(const bike_io_strict *s, const char *text,
                         size_t len, cJSON **root)
{
    const char *end = NULL;

    *root = NULL;
    if (memchr(text, '\0', len) != NULL) {
        return bike_err_set(s->err, BIKE_EINVAL, "%s: not valid JSON",
                            s->path);
    }
    *root = cJSON_ParseWithLengthOpts(text, len + 1, &end, 1);
    if (*root == NULL) {
        return bike_err_set(s->err, BIKE_EINVAL,
                            "%s: not valid JSON (error near byte %zu)",
                            s->path,
                            (end != NULL) ? (size_t)(end - text) : 0);
    }
    return BIKE_OK;
}

int bike_io_strict_keys(const bike_io_strict *s, const cJSON *obj,
                        const char *key, const char *const *allowed)
{
    const cJSON *a, *b;
    char full[256];
    size_t i;

    if (!cJSON_IsObject(obj)) {
        return bike_io_strict_fail(s, (key[0] != '\0') ? key : "(top)",
                                   "must be a JSON object");
    }
    for (a = obj->child; a != NULL; a = a->next) {
        int known = 0;
        (void)snprintf(full, sizeof(full), "%s%s%.160s", key,
                       (key[0] != '\0') ? "." : "", a->string);
        for (b = a->next; b != NULL; b = b->next) {
            if (strcmp(a->string, b->string) == 0) {
                return bike_io_strict_fail(s, full, "duplicate key");
            }
        }
        for (i = 0; allowed[i] != NULL; i++) {
            known = known || (strcmp(allowed[i], a->string) == 0);
        }
        if (!known) {
            return bike_io_strict_fail(s, full, "unknown key");
        }
    }
    return BIKE_OK;
}

int bike_io_strict_number(const bike_io_strict *s, const cJSON *it,
                          const char *key, double lo, double hi,
                          double *out)
{
    if (it == NULL) {
        return BIKE_OK;
    }
    if (!cJSON_IsNumber(it) || !isfinite(it->valuedouble)) {
        return bike_io_strict_fail(s, key, "must be a finite number");
    }
    if (!(it->valuedouble >= lo)) {
        return bike_io_strict_fail(s, key, "must be >= %g", lo);
    }
    if (!(it->valuedouble <= hi)) {
        return bike_io_strict_fail(s, key, "must be <= %g", hi);
    }
    *out = it->valuedouble;
    return BIKE_OK;
}

int bike_io_strict_count(const bike_io_strict *s, const cJSON *it,
                         const char *key, double lo, double hi,
                         size_t *out)
{
    double v;

    if (it == NULL) {
        return BIKE_OK;
    }
    v = cJSON_IsNumber(it) ? it->valuedouble : nan("");
    if (!isfinite(v) || (v != floor(v))) {
        return bike_io_strict_fail(s, key, "must be a whole number");
    }
    if ((v < lo) || (v > hi)) {
        return bike_io_strict_fail(s, key, "must be a whole number from %.0f "
                                           "to %.0f",
                                   lo, hi);
    }
    *out = (size_t)v;
    return BIKE_OK;
}

int bike_io_strict_string(const bike_io_strict *s, const cJSON *it,
                          const char *key, char *dst, size_t cap)
{
    if (it == NULL) {
        return BIKE_OK;
    }
    if (!cJSON_IsString(it) || (it->valuestring == NULL)) {
        return bike_io_strict_fail(s, key, "must be a string");
    }
    if (strlen(it->valuestring) >= cap) {
        return bike_io_strict_fail(s, key, "too long (at most %zu "
                                           "characters)",
                                   cap - 1);
    }
    strcpy(dst, it->valuestring);
    return BIKE_OK;
}

int bike_io_strict_pair(const bike_io_strict *s, const cJSON *it,
                        const char *key, double *lo, double *hi)
{
    if (it == NULL) {
        return BIKE_OK;
    }
    if (!cJSON_IsArray(it) || (cJSON_GetArraySize(it) != 2) ||
        !cJSON_IsNumber(it->child) || !cJSON_IsNumber(it->child->next) ||
        !isfinite(it->child->valuedouble) ||
        !isfinite(it->child->next->valuedouble)) {
        return bike_io_strict_fail(s, key, "must be [lower, upper] (two "
                                           "finite numbers)");
    }
    if (it->child->valuedouble > it->child->next->valuedouble) {
        return bike_io_strict_fail(s, key, "reversed bounds: lower %.17g > "
                                           "upper %.17g",
                                   it->child->valuedouble,
                                   it->child->next->valuedouble);
    }
    *lo = it->child->valuedouble;
    *hi = it->child->next->valuedouble;
    return BIKE_OK;
}

int bike_io_strict_name(const bike_io_strict *s, const cJSON *it,
                        const char *key, char *dst, size_t cap)
{
    size_t i;
    int st = bike_io_strict_string(s, it, key, dst, cap);

    if ((st != BIKE_OK) || (it == NULL)) {
        return st;
    }
    for (i = 0; dst[i] != '\0'; i++) {
        char c = dst[i];
        if (!(((c >= 'a') && (c <= 'z')) || ((c >= 'A') && (c <= 'Z')) ||
              ((c >= '0') && (c <= '9')) || (c == '_') || (c == '-'))) {
            break;
        }
    }
    if ((i == 0) || (dst[i] != '\0')) {
        return bike_io_strict_fail(s, key, "must be a name of letters, "
                                           "digits, '_' and '-' (it names "
                                           "result files)");
    }
    return BIKE_OK;
}
