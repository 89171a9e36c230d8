/* test_serve_head.c: the verdict on a connection's first head
 * (bike_serve_head_check, src/cli/serve_head.c), a known-answer table:
 * each case is a head and the verdict and status it must get.  The
 * Content-Length values are those libmicrohttpd 0.9.75 answered itself
 * with its header block twice (-1, abc, 1e9, 0x10, +5, "5, 5", empty, a
 * trailing space or tab); the limits are bike_serve.h's.  Every prefix of
 * every case is MORE or the case's own verdict (the property
 * fuzz/fuzz_head.c checks on any bytes). */
#include "bike_test.h"

#include "bike_serve.h"

#include <stdlib.h>
#include <string.h>

#define MAX_BODY 262144u /* BIKE_API_MAX_BODY */
#define GET "GET /api/params HTTP/1.1\r\nHost: 127.0.0.1:8000\r\n"
#define POST "POST /api/eig HTTP/1.1\r\nHost: 127.0.0.1:8000\r\n"

typedef struct head_case {
    const char *head;
    bike_serve_head_verdict verdict;
    int status;
    const char *msg; /* a part of the message, or NULL */
} head_case;

static const head_case CASES[] = {
    {GET "\r\n", BIKE_SERVE_HEAD_OK, 0, NULL},
    {"GET / HTTP/1.0\n\n", BIKE_SERVE_HEAD_OK, 0, NULL},   /* bare LF */
    {"\r\n" GET "\r\n", BIKE_SERVE_HEAD_OK, 0, NULL},     /* an empty line */
    {"GET / HTTP/1.2\r\n\r\n", BIKE_SERVE_HEAD_OK, 0, NULL},
    {GET, BIKE_SERVE_HEAD_MORE, 0, NULL},
    {"GET /api/par", BIKE_SERVE_HEAD_MORE, 0, NULL},
    {"", BIKE_SERVE_HEAD_MORE, 0, NULL},
    {POST "Content-Length: 2\r\n\r\n{}", BIKE_SERVE_HEAD_OK, 0, NULL},
    {POST "content-length:\t007\r\n\r\n", BIKE_SERVE_HEAD_OK, 0, NULL},
    {POST "Content-Length: 262144\r\n\r\n", BIKE_SERVE_HEAD_OK, 0, NULL},
    {POST "Content-Length: -1\r\n\r\n", BIKE_SERVE_HEAD_REFUSE, 400,
     "Content-Length '-1' is not a number of bytes"},
    {POST "Content-Length: abc\r\n\r\n", BIKE_SERVE_HEAD_REFUSE, 400, NULL},
    {POST "Content-Length: 1e9\r\n\r\n", BIKE_SERVE_HEAD_REFUSE, 400, NULL},
    {POST "Content-Length: 0x10\r\n\r\n", BIKE_SERVE_HEAD_REFUSE, 400, NULL},
    {POST "Content-Length: +5\r\n\r\n", BIKE_SERVE_HEAD_REFUSE, 400, NULL},
    {POST "Content-Length: 5, 5\r\n\r\n", BIKE_SERVE_HEAD_REFUSE, 400, NULL},
    {POST "Content-Length:\r\n\r\n", BIKE_SERVE_HEAD_REFUSE, 400, NULL},
    {POST "Content-Length: 2 \r\n\r\n", BIKE_SERVE_HEAD_REFUSE, 400, NULL},
    {POST "Content-Length: 2\t\r\n\r\n", BIKE_SERVE_HEAD_REFUSE, 400, NULL},
    /* Refused as soon as its line ends, before the blank line. */
    {POST "Content-Length: abc\r\n", BIKE_SERVE_HEAD_REFUSE, 400, NULL},
    {POST "Content-Length: 262145\r\n\r\n", BIKE_SERVE_HEAD_REFUSE, 413,
     "body too large (the limit is 262144 bytes)"},
    {POST "Content-Length: 99999999999999999999999\r\n\r\n",
     BIKE_SERVE_HEAD_REFUSE, 413, NULL},
    {POST "Content-Length: 2\r\nContent-length: 2\r\n\r\n",
     BIKE_SERVE_HEAD_REFUSE, 400, "given more than once"},
    {POST "Content-Length : 2\r\n\r\n", BIKE_SERVE_HEAD_REFUSE, 400,
     "is not a token"},
    {POST "Content-Length: 2\r\n 3\r\n\r\n", BIKE_SERVE_HEAD_REFUSE, 400,
     "folded"},
    {GET ": x\r\n\r\n", BIKE_SERVE_HEAD_REFUSE, 400, "is not a token"},
    {GET "NoColon\r\n\r\n", BIKE_SERVE_HEAD_REFUSE, 400, "has no colon"},
    {"GARBAGE\r\n\r\n", BIKE_SERVE_HEAD_REFUSE, 400, "METHOD TARGET"},
    {"GET /api/params\r\n\r\n", BIKE_SERVE_HEAD_REFUSE, 400, NULL},
    {"GET / FOO/1.1\r\n\r\n", BIKE_SERVE_HEAD_REFUSE, 400, NULL},
    {"GET / http/1.1\r\n\r\n", BIKE_SERVE_HEAD_REFUSE, 400, NULL},
    {"GET / HTTP/1\r\n\r\n", BIKE_SERVE_HEAD_REFUSE, 400, NULL},
    {"GET / HTTP/2.0\r\n\r\n", BIKE_SERVE_HEAD_REFUSE, 505,
     "HTTP/2.0 is not supported"},
    {"GET / HTTP/0.9\r\n\r\n", BIKE_SERVE_HEAD_REFUSE, 505, NULL},
    {"\r\n\r\n\r\n\r\n\r\n\r\n\r\n\r\n\r\n\r\n\r\n\r\n\r\n\r\n\r\n\r\n"
     "\r\n\r\n\r\n\r\n\r\n\r\n\r\n\r\n\r\n\r\n\r\n\r\n\r\n\r\n\r\n\r\n\r\n",
     BIKE_SERVE_HEAD_REFUSE, 400, "empty lines"},
    {GET "Cookie: a=b; c=d;; ;\r\n\r\n", BIKE_SERVE_HEAD_OK, 0, NULL},
};

/* A head of generated parts: the request line with `args` query
 * arguments, `fields` header fields in all (Host, a Cookie of `cookies`
 * cookies, then X-N: y), padded by an X-Pad field to `len` bytes (when it
 * is larger), ended by a blank line or not.  Owned by the caller. */
static char *make_head(size_t args, size_t fields, size_t cookies,
                       size_t len, int end, size_t *n)
{
    size_t cap = 64 * 1024 + 16 * (args + fields + cookies), i, k = 0;
    char *s = malloc(cap);

    assert_non_null(s);
    k += (size_t)sprintf(s + k, "GET /api/params%s", args ? "?a" : "");
    for (i = 1; i < args; i++) {
        k += (size_t)sprintf(s + k, "&a");
    }
    k += (size_t)sprintf(s + k, " HTTP/1.1\r\nHost: x\r\nCookie: ");
    for (i = 0; i < cookies; i++) {
        k += (size_t)sprintf(s + k, "c%zu=v; ", i);
    }
    k += (size_t)sprintf(s + k, "\r\n");
    for (i = 3; i < fields; i++) {
        k += (size_t)sprintf(s + k, "X-%zu: y\r\n", i);
    }
    k += (size_t)sprintf(s + k, "X-Pad: ");
    while (k + 2 + 2 * end < len) {
        s[k++] = 'p';
    }
    k += (size_t)sprintf(s + k, "\r\n%s", end ? "\r\n" : "");
    *n = k;
    return s;
}

static void check(const char *buf, size_t n, bike_serve_head_verdict want,
                  int status, const char *msg)
{
    bike_serve_head v;
    size_t k;

    assert_int_equal(bike_serve_head_check(buf, n, MAX_BODY, &v), want);
    assert_int_equal(v.verdict, want);
    assert_int_equal(v.status, status);
    if (want == BIKE_SERVE_HEAD_REFUSE) {
        assert_true(strncmp(v.msg, "request: ", 9) == 0);
    }
    if (msg != NULL) {
        if (strstr(v.msg, msg) == NULL) {
            print_error("message '%s' lacks '%s'\n", v.msg, msg);
            fail();
        }
    }
    if (want == BIKE_SERVE_HEAD_OK) {
        assert_true((v.len <= n) && (buf[v.len - 1] == '\n'));
    }
    for (k = 0; k < n; k++) {
        bike_serve_head_verdict p = bike_serve_head_check(buf, k, MAX_BODY,
                                                          &v);
        assert_true((p == BIKE_SERVE_HEAD_MORE) ||
                    ((p == want) && (v.status == status)));
    }
}

static void test_table(void **state)
{
    size_t i;

    (void)state;
    for (i = 0; i < sizeof(CASES) / sizeof(CASES[0]); i++) {
        const head_case *c = &CASES[i];
        check(c->head, strlen(c->head), c->verdict, c->status, c->msg);
    }
}

/* At each limit and one past it. */
static void test_limits(void **state)
{
    static const struct {
        size_t args, fields, cookies, len;
        int end;
        bike_serve_head_verdict want;
        int status;
    } L[] = {
        {64, 100, 200, BIKE_SERVE_HEAD_MAX, 1, BIKE_SERVE_HEAD_OK, 0},
        {65, 10, 0, 0, 1, BIKE_SERVE_HEAD_REFUSE, 400},
        {0, 101, 0, 0, 1, BIKE_SERVE_HEAD_REFUSE, 431},
        {0, 10, 201, 0, 1, BIKE_SERVE_HEAD_REFUSE, 431},
        {0, 10, 0, BIKE_SERVE_HEAD_MAX + 1, 1, BIKE_SERVE_HEAD_REFUSE, 431},
        /* No end within the limit: refused without waiting for more. */
        {0, 10, 0, BIKE_SERVE_HEAD_MAX, 0, BIKE_SERVE_HEAD_REFUSE, 431},
        {0, 10, 0, BIKE_SERVE_HEAD_MAX - 3, 0, BIKE_SERVE_HEAD_MORE, 0},
    };
    size_t i, n;

    (void)state;
    for (i = 0; i < sizeof(L) / sizeof(L[0]); i++) {
        char *s = make_head(L[i].args, L[i].fields, L[i].cookies, L[i].len,
                            L[i].end, &n);
        bike_serve_head v;
        if (L[i].len > 0) {
            assert_int_equal(n, L[i].len);
        }
        assert_int_equal(bike_serve_head_check(s, n, MAX_BODY, &v),
                         L[i].want);
        assert_int_equal(v.status, L[i].status);
        free(s);
    }
}

/* The request line: 8192 bytes pass, 8193 are 414, also unfinished. */
static void test_line_limit(void **state)
{
    char *s = malloc(BIKE_SERVE_LINE_MAX + 16);
    size_t n = BIKE_SERVE_LINE_MAX - 13; /* "GET /" and " HTTP/1.1" */
    bike_serve_head v;

    (void)state;
    assert_non_null(s);
    memcpy(s, "GET /", 5);
    memset(s + 5, 'a', n - 1);
    memcpy(s + 4 + n, " HTTP/1.1\r\n\r\n", 13);
    assert_int_equal(bike_serve_head_check(s, BIKE_SERVE_LINE_MAX + 4,
                                           MAX_BODY, &v),
                     BIKE_SERVE_HEAD_OK);
    memcpy(s + 5, "aa", 2);
    memmove(s + 5 + 1, s + 5, BIKE_SERVE_LINE_MAX + 4 - 5);
    assert_int_equal(bike_serve_head_check(s, BIKE_SERVE_LINE_MAX + 5,
                                           MAX_BODY, &v),
                     BIKE_SERVE_HEAD_REFUSE);
    assert_int_equal(v.status, 414);
    assert_int_equal(bike_serve_head_check(s, BIKE_SERVE_LINE_MAX + 2,
                                           MAX_BODY, &v),
                     BIKE_SERVE_HEAD_REFUSE);
    assert_int_equal(v.status, 414);
    free(s);
}

int main(void)
{
    const struct CMUnitTest tests[] = {
        cmocka_unit_test(test_table),
        cmocka_unit_test(test_limits),
        cmocka_unit_test(test_line_limit),
    };
    return cmocka_run_group_tests(tests, NULL, NULL);
}
