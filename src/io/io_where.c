/* io_where.c: lines and columns in JSON texts (see bike_io_where.h). */
#include "bike_io_where.h"

#include <stdio.h>
#include <string.h>

/* Nesting the key scanner follows; deeper keys are not located (a design
 * or config nests two levels, the loaders refuse much deeper texts). */
#define WHERE_DEPTH 64

void bike_io_line_col(const char *text, size_t len, size_t off,
                      size_t *line, size_t *col)
{
    size_t i;

    *line = 1;
    *col = 1;
    off = (off > len) ? len : off;
    for (i = 0; i < off; i++) {
        unsigned char c = (unsigned char)text[i];
        if (c == '\n') {
            (*line)++;
            *col = 1;
        } else if ((c & 0xC0) != 0x80) {
            (*col)++;
        }
    }
}

int bike_io_json_syntax_error(bike_err *err, const char *path,
                              const char *text, size_t len, size_t off)
{
    size_t line, col;
    char what[48];

    /* cJSON sometimes stops past the offending character, on the space
     * after it ("{"a": 1,\n}\n" stops after the '}'): the character shown
     * is then the last one before the spaces. */
    while ((off < len) && (off > 0) &&
           ((text[off] == ' ') || (text[off] == '\t') ||
            (text[off] == '\n') || (text[off] == '\r'))) {
        off--;
    }
    bike_io_line_col(text, len, off, &line, &col);
    if (off >= len) {
        (void)snprintf(what, sizeof(what), "the text ends too early");
    } else {
        unsigned char c = (unsigned char)text[off];
        if ((c > ' ') && (c < 0x7F)) {
            (void)snprintf(what, sizeof(what), "at '%c'", c);
        } else if ((c == ' ') || (c == '\t') || (c == '\n') || (c == '\r')) {
            (void)snprintf(what, sizeof(what), "at a space"); /* offset 0 */
        } else {
            (void)snprintf(what, sizeof(what), "at byte 0x%02X", c);
        }
    }
    return bike_err_set(err, BIKE_EINVAL,
                        "%s: line %zu, column %zu: not valid JSON (%s)", path,
                        line, col, what);
}

/* Does the JSON string body s[0 .. n - 1] (between the quotes, escapes
 * not decoded) spell key? */
static int key_equal(const char *s, size_t n, const char *key)
{
    size_t i = 0, k = 0;

    while (i < n) {
        unsigned c = (unsigned char)s[i];
        if (c == '\\') {
            static const char FROM[] = "\"\\/bfnrt", TO[] = "\"\\/\b\f\n\r\t";
            const char *e;
            if (i + 1 >= n) {
                return 0;
            }
            e = strchr(FROM, s[i + 1]);
            if (s[i + 1] == 'u') {
                unsigned v = 0;
                size_t j;
                if (i + 6 > n) {
                    return 0;
                }
                for (j = 2; j < 6; j++) {
                    char h = s[i + j];
                    v <<= 4;
                    if ((h >= '0') && (h <= '9')) {
                        v |= (unsigned)(h - '0');
                    } else if ((h >= 'a') && (h <= 'f')) {
                        v |= (unsigned)(h - 'a' + 10);
                    } else if ((h >= 'A') && (h <= 'F')) {
                        v |= (unsigned)(h - 'A' + 10);
                    } else {
                        return 0;
                    }
                }
                if ((v == 0) || (v >= 0x80)) {
                    return 0;
                }
                c = v;
                i += 6;
            } else if ((e != NULL) && (*e != '\0')) {
                c = (unsigned char)TO[e - FROM];
                i += 2;
            } else {
                return 0;
            }
        } else {
            i++;
        }
        if ((unsigned char)key[k] != c) {
            return 0;
        }
        k++;
    }
    return key[k] == '\0';
}

/* Skips the string starting at text[i] == '"'; returns the index after
 * its closing quote (len when it does not close). */
static size_t skip_string(const char *text, size_t len, size_t i)
{
    for (i++; i < len; i++) {
        if (text[i] == '\\') {
            i++;
        } else if (text[i] == '"') {
            return i + 1;
        }
    }
    return len;
}

size_t bike_io_json_key_line(const char *text, size_t len,
                             const char *const *keys, size_t nkeys,
                             size_t n)
{
    /* For each open container: 1 object, 0 array; and whether the path
     * matches down to it (the keys of the enclosing members). */
    unsigned char obj[WHERE_DEPTH];
    unsigned char match[WHERE_DEPTH + 1];
    size_t depth = 0, line = 1, i = 0, seen = 0;
    size_t pending = 0; /* 1 + index of the key just read, or 0 */
    int pending_match = 0, expect_key = 0;

    if ((nkeys == 0) || (n == 0)) {
        return 0;
    }
    match[0] = 1;
    while (i < len) {
        char c = text[i];
        if (c == '\n') {
            line++;
            i++;
        } else if (c == '"') {
            size_t end = skip_string(text, len, i);
            size_t j = end;
            int is_key = 0;
            while ((j < len) && ((text[j] == ' ') || (text[j] == '\t') ||
                                 (text[j] == '\r') || (text[j] == '\n'))) {
                j++;
            }
            is_key = (depth > 0) && obj[depth - 1] && expect_key &&
                     (j < len) && (text[j] == ':');
            if (is_key) {
                size_t d = depth - 1; /* the key's level in the path */
                int m = match[depth] && (d < nkeys) && (end >= i + 2) &&
                        key_equal(text + i + 1, end - i - 2, keys[d]);
                if (m && (d + 1 == nkeys) && (++seen == n)) {
                    return line;
                }
                pending = 1;
                pending_match = m;
                expect_key = 0;
            }
            for (; i < end; i++) {
                if (text[i] == '\n') {
                    line++;
                }
            }
        } else if ((c == '{') || (c == '[')) {
            if (depth == WHERE_DEPTH) {
                return 0;
            }
            /* The container is the value of the key just read (if any). */
            match[depth + 1] = (unsigned char)(pending ? pending_match
                                                       : (depth == 0));
            if ((depth > 0) && !obj[depth - 1]) {
                match[depth + 1] = 0; /* inside an array: not a path */
            }
            obj[depth++] = (c == '{');
            expect_key = (c == '{');
            pending = 0;
            i++;
        } else if ((c == '}') || (c == ']')) {
            if (depth > 0) {
                depth--;
            }
            pending = 0;
            expect_key = 0;
            i++;
        } else if (c == ',') {
            expect_key = (depth > 0) && obj[depth - 1];
            pending = 0;
            i++;
        } else {
            i++;
        }
    }
    return 0;
}

void bike_io_json_locate(bike_err *err, const char *path, const char *text,
                         size_t len)
{
    char keys[8][96];
    const char *kp[16];
    size_t nk = 0, np = strlen(path), line, i;
    const char *p;
    char out[BIKE_ERR_MSG];
    int n;

    if ((err == NULL) || (strncmp(err->msg, path, np) != 0) ||
        (strncmp(err->msg + np, ": \"", 3) != 0)) {
        return;
    }
    p = err->msg + np + 2;
    /* The quoted keys one after the other: "K1": "K2": rule. */
    while ((*p == '"') && (nk < 8)) {
        const char *q = strchr(p + 1, '"');
        size_t kl;
        if ((q == NULL) || (strncmp(q, "\": ", 3) != 0)) {
            break;
        }
        kl = (size_t)(q - p - 1);
        if (kl >= sizeof(keys[0])) {
            return; /* a long key, cut in the message: not located */
        }
        memcpy(keys[nk], p + 1, kl);
        keys[nk][kl] = '\0';
        nk++;
        p = q + 3;
    }
    if ((nk == 0) || (strncmp(p, "missing", 7) == 0)) {
        return;
    }
    /* Split each key at its dots: "variables.w" is variables, then w.  The
     * last quoted key is the one the rule is about; the ones before it
     * (or its dotted parts) are the objects it is in. */
    {
        size_t m = 0;
        for (i = 0; (i < nk) && (m < 16); i++) {
            char *s = keys[i], *dot;
            while (((dot = strchr(s, '.')) != NULL) && (m < 16)) {
                *dot = '\0';
                kp[m++] = s;
                s = dot + 1;
            }
            if (m < 16) {
                kp[m++] = s;
            }
        }
        line = bike_io_json_key_line(text, len, kp, m,
                                     (strstr(p, "duplicate key") == p) ? 2
                                                                       : 1);
    }
    if (line == 0) {
        return;
    }
    n = snprintf(out, sizeof(out), "%s: line %zu: %s", path, line,
                 err->msg + np + 2);
    if ((n > 0) && ((size_t)n < sizeof(out))) {
        memcpy(err->msg, out, (size_t)n + 1);
    }
}
