/* serve_head.c: the verdict on a connection's first request head, read
 * before libmicrohttpd reads it (bike_serve_head_check, bike_serve.h).
 *
 * libmicrohttpd 0.9.75 reads the request line, the header fields and
 * Content-Length before it calls the server, and answers what it cannot
 * read with an HTML page of its own; for a Content-Length that is not a
 * number (-1, abc, 1e9, 0x10, +5, "5, 5", empty, a trailing space) and
 * for a Cookie header of more cookies than its 64 kB of a connection's
 * memory holds it sends its header block twice.  This reader finds those
 * first, so that the server answers them with its JSON error: it is
 * stricter than libmicrohttpd (whatever it passes, libmicrohttpd reads)
 * and than RFC 9112 where the RFC leaves a choice (a trailing space after
 * a Content-Length, which libmicrohttpd refuses; an empty or a listed
 * value).  Lines end with LF, a CR before it is dropped (RFC 9112, 2.2);
 * empty lines before the request line are skipped, up to LEAD_MAX bytes
 * of them.  The head is read line by line and each complete line decides
 * at once, so that the verdict on a prefix of the bytes is MORE or the
 * verdict on the whole (fuzz/fuzz_head.c checks it). */
#include "bike_serve.h"

#include <stdarg.h>
#include <stdio.h>
#include <string.h>
#include <strings.h>

/* Bytes of empty lines before the request line (RFC 9112, 2.2: at least
 * one should be skipped). */
#define LEAD_MAX 64u

/* The refusal with status; the message printf-style (a part of the
 * request in it as "%.*s" with an int length, at most CITE bytes). */
#define CITE 64

static int cite(size_t n)
{
    return (int)((n > CITE) ? CITE : n);
}

static bike_serve_head_verdict refuse(bike_serve_head *v, int status,
                                      const char *fmt, ...)
{
    va_list ap;

    v->verdict = BIKE_SERVE_HEAD_REFUSE;
    v->status = status;
    v->len = 0;
    va_start(ap, fmt);
    (void)vsnprintf(v->msg, sizeof(v->msg), fmt, ap);
    va_end(ap);
    return v->verdict;
}

/* tchar of RFC 9110, 5.6.2: the characters of a header name. */
static int is_tchar(unsigned char ch)
{
    return ((ch >= 'a') && (ch <= 'z')) || ((ch >= 'A') && (ch <= 'Z')) ||
           ((ch >= '0') && (ch <= '9')) ||
           ((ch != '\0') && (strchr("!#$%&'*+-.^_`|~", ch) != NULL));
}

static int is_ows(char ch)
{
    return (ch == ' ') || (ch == '\t');
}

/* The request line s[0 .. n-1]: METHOD SP TARGET SP HTTP/D.D, at most
 * BIKE_SERVE_HEAD_ARGS query arguments in the target. */
static bike_serve_head_verdict request_line(const char *s, size_t n,
                                            bike_serve_head *v)
{
    const char *sp1 = memchr(s, ' ', n), *sp2 = NULL, *q;
    size_t i, args = 0;

    if (n > BIKE_SERVE_LINE_MAX) {
        return refuse(v, 414, "request: the request line is longer than "
                      "%u bytes", BIKE_SERVE_LINE_MAX);
    }
    for (i = n; (sp1 != NULL) && (i > 0); i--) {
        if (s[i - 1] == ' ') {
            sp2 = s + i - 1;
            break;
        }
    }
    if ((sp1 == NULL) || (sp2 == sp1) || (sp1 == s)) {
        return refuse(v, 400, "request: the request line '%.*s' is not "
                      "METHOD TARGET HTTP/1.1", cite(n), s);
    }
    q = sp2 + 1;
    if ((s + n - q != 8) || (memcmp(q, "HTTP/", 5) != 0) ||
        (q[5] < '0') || (q[5] > '9') || (q[6] != '.') || (q[7] < '0') ||
        (q[7] > '9')) {
        return refuse(v, 400, "request: the request line '%.*s' is not "
                      "METHOD TARGET HTTP/1.1", cite(n), s);
    }
    if (q[5] != '1') {
        return refuse(v, 505, "request: %.8s is not supported (HTTP/1.1 "
                      "is)", q);
    }
    q = memchr(sp1, '?', (size_t)(sp2 - sp1));
    if (q != NULL) {
        for (args = 1; q < sp2; q++) {
            args += (*q == '&');
        }
    }
    if (args > BIKE_SERVE_HEAD_ARGS) {
        return refuse(v, 400, "request: more than %d query arguments",
                      BIKE_SERVE_HEAD_ARGS);
    }
    return BIKE_SERVE_HEAD_MORE;
}

/* A Content-Length value (after the colon): optional spaces or tabs, then
 * decimal digits to the end of the line; its value into *len (saturated
 * past max_body).  -1 when it is not that. */
static int content_length(const char *s, size_t n, size_t max_body,
                          size_t *len)
{
    size_t i = 0;

    while ((i < n) && is_ows(s[i])) {
        i++;
    }
    if (i == n) {
        return -1;
    }
    *len = 0;
    for (; i < n; i++) {
        if ((s[i] < '0') || (s[i] > '9')) {
            return -1;
        }
        if (*len <= max_body) {
            *len = 10 * *len + (size_t)(s[i] - '0');
        }
    }
    return 0;
}

/* The cookies of a Cookie value: its pieces between semicolons that are
 * not only spaces (libmicrohttpd keeps one entry of its memory each). */
static size_t cookies_in(const char *s, size_t n)
{
    size_t i, count = 0;
    int blank = 1;

    for (i = 0; i <= n; i++) {
        if ((i == n) || (s[i] == ';')) {
            count += !blank;
            blank = 1;
        } else if (!is_ows(s[i])) {
            blank = 0;
        }
    }
    return count;
}

/* The state of the reading: what the lines so far held. */
typedef struct head_state {
    int have_line;          /* the request line was read */
    size_t lead;            /* bytes of empty lines before it */
    size_t fields, cookies;
    int have_length;        /* a Content-Length was read */
} head_state;

/* One header line s[0 .. n-1] (not empty, its CR dropped). */
static bike_serve_head_verdict field_line(const char *s, size_t n,
                                          size_t max_body, head_state *st,
                                          bike_serve_head *v)
{
    const char *colon = memchr(s, ':', n);
    size_t i, name, len;

    if (++st->fields > BIKE_SERVE_HEAD_FIELDS) {
        return refuse(v, 431, "request: more than %d header fields",
                      BIKE_SERVE_HEAD_FIELDS);
    }
    if (is_ows(s[0])) {
        return refuse(v, 400, "request: a header line begins with a space "
                      "(a folded line: RFC 9112, 5.2): '%.*s'", cite(n), s);
    }
    if (colon == NULL) {
        return refuse(v, 400, "request: the header line '%.*s' has no "
                      "colon", cite(n), s);
    }
    name = (size_t)(colon - s);
    for (i = 0; i < name; i++) {
        if (!is_tchar((unsigned char)s[i])) {
            break;
        }
    }
    if ((name == 0) || (i < name)) {
        return refuse(v, 400, "request: the header name '%.*s' is not a "
                      "token (no spaces, none before the colon: RFC 9112, "
                      "5.1)", cite(name), s);
    }
    if ((name == 14) && (strncasecmp(s, "Content-Length", 14) == 0)) {
        if (st->have_length) {
            return refuse(v, 400, "request: the Content-Length header is "
                          "given more than once");
        }
        st->have_length = 1;
        if (content_length(colon + 1, n - name - 1, max_body, &len) != 0) {
            const char *val = colon + 1;
            while ((val < s + n) && is_ows(*val)) {
                val++;
            }
            return refuse(v, 400, "request: Content-Length '%.*s' is not "
                          "a number of bytes (decimal digits)",
                          cite((size_t)(s + n - val)), val);
        }
        if (len > max_body) {
            return refuse(v, 413, "request: body too large (the limit is "
                          "%zu bytes)", max_body);
        }
    }
    if ((name == 6) && (strncasecmp(s, "Cookie", 6) == 0)) {
        st->cookies += cookies_in(colon + 1, n - name - 1);
        if (st->cookies > BIKE_SERVE_HEAD_COOKIES) {
            return refuse(v, 431, "request: more than %d cookies",
                          BIKE_SERVE_HEAD_COOKIES);
        }
    }
    return BIKE_SERVE_HEAD_MORE;
}

/* One complete line buf[s .. e-1] (e at its LF). */
static bike_serve_head_verdict one_line(const char *buf, size_t s, size_t e,
                                        size_t max_body, head_state *st,
                                        bike_serve_head *v)
{
    size_t n = e - s - ((e > s) && (buf[e - 1] == '\r'));

    if (!st->have_line) {
        if (n == 0) {
            st->lead += e + 1 - s;
            if (st->lead > LEAD_MAX) {
                return refuse(v, 400, "request: more than %u bytes of empty "
                              "lines before the request line", LEAD_MAX);
            }
            return BIKE_SERVE_HEAD_MORE;
        }
        st->have_line = 1;
        return request_line(buf + s, n, v);
    }
    if (e + 1 > BIKE_SERVE_HEAD_MAX) {
        return refuse(v, 431, "request: the header is longer than %u "
                      "bytes", BIKE_SERVE_HEAD_MAX);
    }
    if (n == 0) {
        v->verdict = BIKE_SERVE_HEAD_OK;
        v->len = e + 1;
        return v->verdict;
    }
    return field_line(buf + s, n, max_body, st, v);
}

bike_serve_head_verdict bike_serve_head_check(const char *buf, size_t n,
                                              size_t max_body,
                                              bike_serve_head *v)
{
    head_state st;
    size_t s = 0;

    memset(v, 0, sizeof(*v));
    memset(&st, 0, sizeof(st));
    while (s < n) {
        const char *lf = memchr(buf + s, '\n', n - s);
        size_t e;
        if (lf == NULL) {
            break;
        }
        e = (size_t)(lf - buf);
        if (one_line(buf, s, e, max_body, &st, v) != BIKE_SERVE_HEAD_MORE) {
            return v->verdict;
        }
        s = e + 1;
    }
    /* The line not yet ended: too long already? (A CR may still end
     * it.) */
    if (st.have_line ? (n >= BIKE_SERVE_HEAD_MAX)
                     : (n - s > BIKE_SERVE_LINE_MAX + 1)) {
        return st.have_line
                   ? refuse(v, 431, "request: the header is longer than "
                            "%u bytes", BIKE_SERVE_HEAD_MAX)
                   : refuse(v, 414, "request: the request line is longer "
                            "than %u bytes", BIKE_SERVE_LINE_MAX);
    }
    v->verdict = BIKE_SERVE_HEAD_MORE;
    return v->verdict;
}
