/* serve.c: `bikedesign serve`: options, the listening socket and the glue
 * between libmicrohttpd and bike_serve_handle (serve_api.c).
 *
 * libmicrohttpd (GNU, Debian's libmicrohttpd-dev) parses HTTP/1.1, runs
 * its threads and bounds each connection's memory; the server accepts the
 * connections itself and reads each one's first head before handing it
 * over, answering with its JSON error what libmicrohttpd would answer
 * itself as HTML (accept_loop; docs/page.md lists them); here a request
 * whose body has no one clear end is refused when its headers arrive,
 * each request's body is gathered (refused beyond BIKE_API_MAX_BODY: a 413
 * when Content-Length says so up front, the connection closed when a
 * chunked body grows past it), handed over with the decoded path, the query
 * arguments and three headers, and the answer is sent with headers that
 * keep the page to itself (Content-Security-Policy 'self', no framing,
 * nosniff).  The main thread waits for SIGINT or SIGTERM, then stops the
 * daemon and the search. */
#define _GNU_SOURCE /* accept4 */
#include "bike_cli.h"
#include "bike_cli_opt.h"
#include "bike_io_api.h"
#include "bike_io_folder.h"
#include "bike_io_json.h"
#include "bike_report_api.h"
#include "bike_serve.h"

#include <arpa/inet.h>
#include <errno.h>
#include <ifaddrs.h>
#include <microhttpd.h>
#include <netdb.h>
#include <netinet/in.h>
#include <poll.h>
#include <signal.h>
#include <stdatomic.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>
#include <strings.h>
#include <sys/socket.h>
#include <time.h>
#include <unistd.h>

static const char USAGE[] =
    "bikedesign serve [--port 8000] [--host 127.0.0.1] [--allow-host "
    "NAME[,...]]\n"
    "                        [--designs DIR] [--log] [--json]";

/* Daemons (of one thread each), connections in all (a daemon's share,
 * and waiting for their heads), idle timeout [s] and the memory of one
 * connection [bytes]. */
#define SERVE_THREADS 4
#define SERVE_MAX_CONNECTIONS 64
#define SERVE_TIMEOUT 30
#define SERVE_CONN_MEMORY (64u * 1024u)

static const char CSP[] =
    "default-src 'self'; script-src 'self'; style-src 'self'; "
    "img-src 'self' data:; connect-src 'self'; frame-ancestors 'none'; "
    "base-uri 'none'; form-action 'none'";

/* The headers of every answer besides its type and Cache-Control, those
 * libmicrohttpd sends and those the server writes itself
 * (write_refusal). */
static const char *const HEADERS[][2] = {
    {"X-Content-Type-Options", "nosniff"},
    {"X-Frame-Options", "DENY"},
    {"Referrer-Policy", "no-referrer"},
    {"Content-Security-Policy", CSP},
};
#define NHEADERS (sizeof(HEADERS) / sizeof(HEADERS[0]))

static const char ABOUT[] =
    "Serves the design page and its JSON API: edit a design in the "
    "browser and\nsee its eigenvalues over speed, its stable speeds "
    "and its drawing change\nas you type; simulate it, choose a "
    "feedback gain, run a design search\nand compare designs.  "
    "README.md (\"serve\") documents the API.";

static const char EPILOGUE[] =
    "The first line on stdout is the page's address; with --json it "
    "is one JSON\nobject {\"url\", \"host\", \"port\", \"designs\", "
    "\"loopback\"} (port: the one bound,\nalso for --port 0), and a "
    "server that cannot start prints the error object\nof every "
    "command instead.  A request's Host header must name the server "
    "(the\naddress listened on, and see --allow-host) and its port (which "
    "it may leave\nout for port 80); a server reachable from the network "
    "says so on stderr.\nStop with Ctrl-C.  Exit: 0 stopped by a signal, "
    "1 the server could not start,\n2 bad usage (also a --host name that "
    "does not resolve or a --designs folder\nthat does not exist).";

/* --host H: an IPv4 or IPv6 address (brackets allowed) or a host name. */
static int parse_host(const char *s, void *target, char *msg, size_t cap)
{
    char canon[BIKE_SERVE_HOST_MAX + 1];

    if (bike_serve_host_canon(s, strlen(s), canon, sizeof(canon)) != 0) {
        (void)snprintf(msg, cap,
                       "needs an IPv4 address (four numbers 0 to 255), an "
                       "IPv6 address or a host name");
        return -1;
    }
    *(const char **)target = s;
    return 0;
}

/* --allow-host NAME[,NAME...]: host names (or addresses) the Host header
 * may also give. */
#define SERVE_MAX_ALLOW 16

typedef struct allow_list {
    size_t n;
    char name[SERVE_MAX_ALLOW][BIKE_SERVE_HOST_MAX + 1];
} allow_list;

static int parse_allow(const char *s, void *target, char *msg, size_t cap)
{
    allow_list *a = target;
    const char *p = s;

    a->n = 0;
    while (1) {
        const char *comma = strchr(p, ',');
        size_t n = (comma != NULL) ? (size_t)(comma - p) : strlen(p);
        if (a->n == SERVE_MAX_ALLOW) {
            (void)snprintf(msg, cap, "at most %d names", SERVE_MAX_ALLOW);
            return -1;
        }
        if (bike_serve_host_canon(p, n, a->name[a->n],
                                  sizeof(a->name[a->n])) != 0) {
            (void)snprintf(msg, cap,
                           "needs host names or addresses separated by "
                           "commas, not '%.*s'",
                           (int)((n > 64) ? 64 : n), p);
            return -1;
        }
        a->n++;
        if (comma == NULL) {
            return 0;
        }
        p = comma + 1;
    }
}

/* The signal handler writes the signal number here; the main thread
 * reads it.  A handler (not sigwait) because threads that libraries start
 * before main (OpenBLAS) do not block the signals. */
static int stop_pipe[2] = {-1, -1};

static void on_signal(int sig)
{
    unsigned char b = (unsigned char)sig;
    ssize_t n = write(stop_pipe[1], &b, 1);
    (void)n;
}

/* The queue of heavy requests (bike_serve_heavy): its threads, and the
 * requests running or waiting at most (beyond them 503: a client that
 * loops simulations cannot make the queue, and its memory, grow without
 * bound). */
#define SERVE_HEAVY_WORKERS 2
#define SERVE_HEAVY_BOUND 16

typedef struct serve_ctx {
    bike_serve *srv;
    bike_serve_queue *heavy;
    int log;
} serve_ctx;

/* One request's body, gathered over the upload calls; for a heavy one
 * also the request and, once answered (done), the answer. */
typedef struct conn_state {
    char *body;
    size_t len, cap;
    struct timespec t0;
    struct MHD_Connection *c;
    serve_ctx *ctx;
    bike_serve_request q;
    bike_serve_response r;
    int done;
} conn_state;

static enum MHD_Result on_arg(void *cls, enum MHD_ValueKind kind,
                              const char *key, const char *value)
{
    bike_serve_request *q = cls;

    (void)kind;
    if (q->nargs == BIKE_SERVE_MAX_ARGS) {
        q->too_many_args = 1;
        return MHD_NO;
    }
    q->args[q->nargs].key = key;
    q->args[q->nargs].value = value;
    q->nargs++;
    return MHD_YES;
}

/* Counts the headers named as cls's name says (case-insensitively). */
typedef struct header_count {
    const char *name;
    int n;
} header_count;

static enum MHD_Result count_header(void *cls, enum MHD_ValueKind kind,
                                    const char *key, const char *value)
{
    header_count *h = cls;

    (void)kind;
    (void)value;
    if (strcasecmp(key, h->name) == 0) {
        h->n++;
    }
    return MHD_YES;
}

/* The header named more than once among Host, Content-Length and
 * Transfer-Encoding (two answers to "which host, where does the body
 * end": RFC 9112, 6.3 and 3.2), or NULL. */
static const char *duplicate_header(struct MHD_Connection *c)
{
    static const char *const ONCE[] = {MHD_HTTP_HEADER_HOST,
                                       MHD_HTTP_HEADER_CONTENT_LENGTH,
                                       MHD_HTTP_HEADER_TRANSFER_ENCODING};
    size_t i;

    for (i = 0; i < sizeof(ONCE) / sizeof(ONCE[0]); i++) {
        header_count h = {ONCE[i], 0};
        (void)MHD_get_connection_values(c, MHD_HEADER_KIND, count_header, &h);
        if (h.n > 1) {
            return ONCE[i];
        }
    }
    return NULL;
}

/* Where the body ends (RFC 9112, 6).  libmicrohttpd 0.9.75 has read
 * Content-Length before this (decimal digits, below 2^64; it answers a
 * bad one itself, docs/page.md says how) unless Transfer-Encoding is
 * given: then it reads a chunked body and ignores Content-Length, and for
 * any other coding it waits for the connection to end the body (until the
 * idle timeout).  Both headers are 400 (a request smuggled past a proxy
 * that reads the other one: 6.3, which also says to close the connection,
 * as libmicrohttpd does after an answer that leaves the body unread), a
 * coding other than chunked 501 (6.1).  Returns the status (msg says why)
 * or 0. */
static int framing_error(struct MHD_Connection *c, char *msg, size_t cap)
{
    const char *dup = duplicate_header(c);
    const char *te = MHD_lookup_connection_value(
        c, MHD_HEADER_KIND, MHD_HTTP_HEADER_TRANSFER_ENCODING);

    if (dup != NULL) {
        (void)snprintf(msg, cap,
                       "request: the %s header is given more than once", dup);
        return 400;
    }
    if (te == NULL) {
        return 0;
    }
    if (MHD_lookup_connection_value(c, MHD_HEADER_KIND,
                                    MHD_HTTP_HEADER_CONTENT_LENGTH) != NULL) {
        (void)snprintf(msg, cap,
                       "request: both Transfer-Encoding and Content-Length "
                       "are given (one of them ends the body)");
        return 400;
    }
    if (strcasecmp(te, "chunked") != 0) {
        (void)snprintf(msg, cap,
                       "request: Transfer-Encoding '%.64s' is not supported "
                       "(chunked is)",
                       te);
        return 501;
    }
    return 0;
}

/* Decodes %XX in the path and the query arguments in place, as
 * libmicrohttpd's own decoder does, except %00: a NUL byte would end the
 * string there ("benchmark.json%00.txt" read as "benchmark.json"), so it
 * is kept as the three characters, which no route and no file name
 * takes. */
static int hex_digit(char ch)
{
    if ((ch >= '0') && (ch <= '9')) {
        return ch - '0';
    }
    if ((ch >= 'a') && (ch <= 'f')) {
        return ch - 'a' + 10;
    }
    if ((ch >= 'A') && (ch <= 'F')) {
        return ch - 'A' + 10;
    }
    return -1;
}

static size_t unescape(void *cls, struct MHD_Connection *c, char *s)
{
    char *rd = s, *wr = s;

    (void)cls;
    (void)c;
    while (*rd != '\0') {
        int hi = (rd[0] == '%') ? hex_digit(rd[1]) : -1;
        int lo = (hi >= 0) ? hex_digit(rd[2]) : -1;
        if ((lo >= 0) && ((hi | lo) != 0)) {
            *wr++ = (char)(16 * hi + lo);
            rd += 3;
        } else {
            *wr++ = *rd++;
        }
    }
    *wr = '\0';
    return (size_t)(wr - s);
}

/* A JSON error answer {"error", "status"} (bike_report_api_error). */
static enum MHD_Result send_error(struct MHD_Connection *c, int status,
                                  const char *msg);

static enum MHD_Result send_response(struct MHD_Connection *c,
                                     bike_serve_response *r, int api)
{
    struct MHD_Response *resp;
    enum MHD_Result ok;
    size_t i;

    if (r->is_static) {
        resp = MHD_create_response_from_buffer(r->len, r->body,
                                               MHD_RESPMEM_PERSISTENT);
    } else {
        resp = MHD_create_response_from_buffer(r->len, r->body,
                                               MHD_RESPMEM_MUST_FREE);
        if (resp != NULL) {
            r->body = NULL; /* MHD frees it */
        }
    }
    if (resp == NULL) {
        bike_serve_response_free(r);
        return MHD_NO;
    }
    (void)MHD_add_response_header(resp, MHD_HTTP_HEADER_CONTENT_TYPE,
                                  r->type);
    for (i = 0; i < NHEADERS; i++) {
        (void)MHD_add_response_header(resp, HEADERS[i][0], HEADERS[i][1]);
    }
    (void)MHD_add_response_header(resp, MHD_HTTP_HEADER_CACHE_CONTROL,
                                  api ? "no-store" : "no-cache");
    if (r->allow != NULL) {
        (void)MHD_add_response_header(resp, MHD_HTTP_HEADER_ALLOW, r->allow);
    }
    ok = MHD_queue_response(c, (unsigned int)r->status, resp);
    MHD_destroy_response(resp);
    return ok;
}

static enum MHD_Result send_error(struct MHD_Connection *c, int status,
                                  const char *msg)
{
    bike_serve_response r;
    bike_json *e = bike_report_api_error(status, msg);

    memset(&r, 0, sizeof(r));
    r.status = status;
    r.type = "application/json";
    r.body = bike_json_line(e);
    bike_json_free(e);
    if (r.body == NULL) {
        return MHD_NO;
    }
    r.len = strlen(r.body);
    return send_response(c, &r, 1);
}

/* The request's method, path and the three headers bike_serve reads. */
static void headers_of(struct MHD_Connection *c, const char *method,
                       const char *url, bike_serve_request *q)
{
    memset(q, 0, sizeof(*q));
    q->method = method;
    q->path = url;
    q->host = MHD_lookup_connection_value(c, MHD_HEADER_KIND,
                                          MHD_HTTP_HEADER_HOST);
    q->origin = MHD_lookup_connection_value(c, MHD_HEADER_KIND, "Origin");
    q->content_type = MHD_lookup_connection_value(
        c, MHD_HEADER_KIND, MHD_HTTP_HEADER_CONTENT_TYPE);
}

/* The answer of a JSON error into *r (a constant one when memory runs
 * out). */
static void error_response(bike_serve_response *r, int status,
                           const char *msg)
{
    static const char OOM[] = "{\"error\":\"out of memory\",\"status\":500}";
    bike_json *e = bike_report_api_error(status, msg);

    memset(r, 0, sizeof(*r));
    r->status = status;
    r->type = "application/json";
    r->body = bike_json_line(e);
    bike_json_free(e);
    if (r->body == NULL) {
        r->status = 500;
        r->body = (char *)OOM;
        r->is_static = 1;
    }
    r->len = strlen(r->body);
}

/* A job of the heavy queue: answers the request of the suspended
 * connection, then resumes it (libmicrohttpd calls on_request again,
 * which sends the answer); cs is not touched after the resume. */
static void heavy_job(void *arg, int cancelled)
{
    conn_state *cs = arg;

    if (cancelled) {
        error_response(&cs->r, 503, "the server is stopping");
    } else {
        bike_serve_handle(cs->ctx->srv, &cs->q, &cs->r);
    }
    cs->done = 1;
    MHD_resume_connection(cs->c);
}

/* Hands a heavy request to the queue and suspends its connection (first,
 * so that the job cannot resume it before): MHD_YES; with the queue full,
 * the connection is resumed at once to answer 503. */
static enum MHD_Result queue_heavy(serve_ctx *ctx, struct MHD_Connection *c,
                                   conn_state *cs,
                                   const bike_serve_request *q)
{
    cs->q = *q;
    cs->c = c;
    cs->ctx = ctx;
    MHD_suspend_connection(c);
    if (bike_serve_queue_submit(ctx->heavy, heavy_job, cs) != 0) {
        char msg[160];
        (void)snprintf(msg, sizeof(msg),
                       "the server is busy: %d simulations (or handling "
                       "requests) are running or waiting; try again later",
                       SERVE_HEAVY_BOUND);
        error_response(&cs->r, 503, msg);
        cs->done = 1;
        MHD_resume_connection(c);
    }
    return MHD_YES;
}

/* The first call for a request, when its headers have arrived: the
 * framing, Host, Origin and the body's type and length decide here,
 * before a byte of the body is read (MHD_YES, or the answer sent). */
static enum MHD_Result first_call(serve_ctx *ctx, struct MHD_Connection *c,
                                  const char *url, const char *method,
                                  void **con_cls)
{
    const char *cl = MHD_lookup_connection_value(
        c, MHD_HEADER_KIND, MHD_HTTP_HEADER_CONTENT_LENGTH);
    conn_state *cs = calloc(1, sizeof(*cs));
    bike_serve_request q;
    bike_serve_response r;
    char msg[160];
    int status;

    if (cs == NULL) {
        return MHD_NO;
    }
    clock_gettime(CLOCK_MONOTONIC, &cs->t0);
    *con_cls = cs;
    if ((status = framing_error(c, msg, sizeof(msg))) != 0) {
        return send_error(c, status, msg);
    }
    headers_of(c, method, url, &q);
    if (bike_serve_precheck(ctx->srv, &q, &r)) {
        return send_response(c, &r, 1);
    }
    /* All digits (libmicrohttpd checked them). */
    if ((cl != NULL) && (strtod(cl, NULL) > (double)BIKE_API_MAX_BODY)) {
        (void)snprintf(msg, sizeof(msg),
                       "request: body too large (the limit is %u bytes)",
                       BIKE_API_MAX_BODY);
        return send_error(c, 413, msg);
    }
    return MHD_YES;
}

static enum MHD_Result on_request(void *cls, struct MHD_Connection *c,
                                  const char *url, const char *method,
                                  const char *version,
                                  const char *upload_data,
                                  size_t *upload_data_size, void **con_cls)
{
    serve_ctx *ctx = cls;
    conn_state *cs = *con_cls;
    bike_serve_request q;
    bike_serve_response r;
    enum MHD_Result ok;

    (void)version;
    if (cs == NULL) {
        return first_call(ctx, c, url, method, con_cls);
    }
    if (*upload_data_size > 0) {
        size_t n = *upload_data_size;
        if (cs->len + n > BIKE_API_MAX_BODY) {
            return MHD_NO; /* a chunked body past the limit: close */
        }
        if (cs->len + n + 1 > cs->cap) {
            size_t cap = 2 * (cs->len + n + 1);
            char *b;
            if (cap > BIKE_API_MAX_BODY + 1) {
                cap = BIKE_API_MAX_BODY + 1;
            }
            b = realloc(cs->body, cap);
            if (b == NULL) {
                return MHD_NO;
            }
            cs->body = b;
            cs->cap = cap;
        }
        memcpy(cs->body + cs->len, upload_data, n);
        cs->len += n;
        cs->body[cs->len] = '\0';
        *upload_data_size = 0;
        return MHD_YES;
    }
    if (cs->done) {
        /* A heavy request, answered by the queue (the connection was
         * suspended until then). */
        r = cs->r;
        memset(&cs->r, 0, sizeof(cs->r));
    } else {
        headers_of(c, method, url, &q);
        (void)MHD_get_connection_values(c, MHD_GET_ARGUMENT_KIND, on_arg,
                                        &q);
        q.body = (cs->body != NULL) ? cs->body : "";
        q.body_len = cs->len;
        if (bike_serve_heavy(&q)) {
            return queue_heavy(ctx, c, cs, &q);
        }
        bike_serve_handle(ctx->srv, &q, &r);
    }
    if (ctx->log) {
        struct timespec t;
        clock_gettime(CLOCK_MONOTONIC, &t);
        fprintf(stderr, "%s %.200s %d %.1f ms\n", method, url, r.status,
                1e3 * (double)(t.tv_sec - cs->t0.tv_sec) +
                    1e-6 * (double)(t.tv_nsec - cs->t0.tv_nsec));
    }
    ok = send_response(c, &r, strncmp(url, "/api/", 5) == 0);
    return ok;
}

static void on_completed(void *cls, struct MHD_Connection *c, void **con_cls,
                         enum MHD_RequestTerminationCode toe)
{
    conn_state *cs = *con_cls;

    (void)cls;
    (void)c;
    (void)toe;
    if (cs != NULL) {
        bike_serve_response_free(&cs->r); /* an answer never sent */
        free(cs->body);
        free(cs);
        *con_cls = NULL;
    }
}

/* 127.0.0.0/8, ::1 and ::ffff:127.0.0.0/104 (the IPv4 loopback as an
 * IPv6 socket sees it). */
static int is_loopback(const struct sockaddr *sa)
{
    if (sa->sa_family == AF_INET) {
        const struct sockaddr_in *in = (const struct sockaddr_in *)sa;
        return (ntohl(in->sin_addr.s_addr) >> 24) == 127;
    }
    if (sa->sa_family == AF_INET6) {
        const struct sockaddr_in6 *in6 = (const struct sockaddr_in6 *)sa;
        return IN6_IS_ADDR_LOOPBACK(&in6->sin6_addr) ||
               (IN6_IS_ADDR_V4MAPPED(&in6->sin6_addr) &&
                (in6->sin6_addr.s6_addr[12] == 127));
    }
    return 0;
}

/* 0.0.0.0 or :: (every address of the machine). */
static int is_wildcard(const struct sockaddr *sa)
{
    if (sa->sa_family == AF_INET) {
        const struct sockaddr_in *in = (const struct sockaddr_in *)sa;
        return in->sin_addr.s_addr == htonl(INADDR_ANY);
    }
    if (sa->sa_family == AF_INET6) {
        const struct sockaddr_in6 *in6 = (const struct sockaddr_in6 *)sa;
        return IN6_IS_ADDR_UNSPECIFIED(&in6->sin6_addr);
    }
    return 0;
}

/* The address of sa as bike_serve_host_canon spells it ("" for another
 * family); for an IPv4 address mapped into IPv6, v4 gets its IPv4
 * spelling (else ""). */
static void address_text(const struct sockaddr *sa, char *out, size_t cap,
                         char *v4, size_t v4cap)
{
    out[0] = '\0';
    if (v4 != NULL) {
        v4[0] = '\0';
    }
    if (sa->sa_family == AF_INET) {
        const struct sockaddr_in *in = (const struct sockaddr_in *)sa;
        (void)inet_ntop(AF_INET, &in->sin_addr, out, (socklen_t)cap);
    } else if (sa->sa_family == AF_INET6) {
        const struct sockaddr_in6 *in6 = (const struct sockaddr_in6 *)sa;
        (void)inet_ntop(AF_INET6, &in6->sin6_addr, out, (socklen_t)cap);
        if ((v4 != NULL) && IN6_IS_ADDR_V4MAPPED(&in6->sin6_addr)) {
            (void)inet_ntop(AF_INET, in6->sin6_addr.s6_addr + 12, v4,
                            (socklen_t)v4cap);
        }
    }
}

/* The hosts a Host header may name (bike_serve.h): a list of strings. */
typedef struct host_list {
    size_t n, cap;
    char **name;
} host_list;

static int host_add(host_list *h, const char *name)
{
    size_t i;

    if (name[0] == '\0') {
        return 0;
    }
    for (i = 0; i < h->n; i++) {
        if (strcmp(h->name[i], name) == 0) {
            return 0;
        }
    }
    if (h->n == h->cap) {
        size_t cap = (h->cap == 0) ? 16 : 2 * h->cap;
        char **g = realloc(h->name, cap * sizeof(*g));
        if (g == NULL) {
            return -1;
        }
        h->name = g;
        h->cap = cap;
    }
    h->name[h->n] = malloc(strlen(name) + 1);
    if (h->name[h->n] == NULL) {
        return -1;
    }
    strcpy(h->name[h->n++], name);
    return 0;
}

static void host_list_free(host_list *h)
{
    size_t i;

    for (i = 0; i < h->n; i++) {
        free(h->name[i]);
    }
    free(h->name);
    memset(h, 0, sizeof(*h));
}

/* The hosts of a server bound to sa: its address (and the IPv4 spelling
 * of a mapped one); localhost on a loopback address; on a wildcard one
 * also every address of the machine's interfaces (getifaddrs) and
 * localhost; the names of --allow-host.  -1 when memory runs out or the
 * interfaces cannot be listed (errno). */
static int hosts_of(const struct sockaddr *sa, const allow_list *allow,
                    host_list *h)
{
    char a[INET6_ADDRSTRLEN], v4[INET_ADDRSTRLEN];
    size_t i;
    int rc = 0;

    address_text(sa, a, sizeof(a), v4, sizeof(v4));
    rc |= host_add(h, a);
    rc |= host_add(h, v4);
    if (is_loopback(sa) || is_wildcard(sa)) {
        rc |= host_add(h, "localhost");
    }
    if (is_wildcard(sa)) {
        struct ifaddrs *ifa = NULL, *it;
        if (getifaddrs(&ifa) != 0) {
            return -1;
        }
        for (it = ifa; it != NULL; it = it->ifa_next) {
            if ((it->ifa_addr != NULL) &&
                ((it->ifa_addr->sa_family == AF_INET) ||
                 (it->ifa_addr->sa_family == AF_INET6))) {
                address_text(it->ifa_addr, a, sizeof(a), NULL, 0);
                rc |= host_add(h, a);
            }
        }
        freeifaddrs(ifa);
    }
    for (i = 0; i < allow->n; i++) {
        rc |= host_add(h, allow->name[i]);
    }
    return rc;
}

static unsigned bound_port(const struct sockaddr_storage *ss)
{
    return (ss->ss_family == AF_INET6)
               ? ntohs(((const struct sockaddr_in6 *)ss)->sin6_port)
               : ntohs(((const struct sockaddr_in *)ss)->sin_port);
}

/* Binds and listens on host:port; returns the socket or -1 (message in
 * err; *usage 1 when the address itself is bad: a name that does not
 * resolve).  *bound gets the address and port bound, the URL that
 * reaches it. */
static int listen_on(const char *host, unsigned port,
                     struct sockaddr_storage *bound, char *url, size_t cap,
                     int *usage, bike_err *err)
{
    struct addrinfo hints, *ai = NULL;
    socklen_t sl = sizeof(*bound);
    char ports[16], name[INET6_ADDRSTRLEN], bare[BIKE_SERVE_HOST_MAX + 1];
    size_t n = strlen(host);
    int fd, one = 1, rc;

    *usage = 0;
    /* getaddrinfo takes an IPv6 address without its brackets. */
    if ((n >= 2) && (host[0] == '[') && (host[n - 1] == ']') &&
        (n - 2 < sizeof(bare))) {
        memcpy(bare, host + 1, n - 2);
        bare[n - 2] = '\0';
        host = bare;
    }
    memset(&hints, 0, sizeof(hints));
    hints.ai_family = AF_UNSPEC;
    hints.ai_socktype = SOCK_STREAM;
    hints.ai_flags = AI_PASSIVE | AI_NUMERICSERV;
    (void)snprintf(ports, sizeof(ports), "%u", port);
    rc = getaddrinfo(host, ports, &hints, &ai);
    if ((rc != 0) || (ai == NULL)) {
        *usage = 1;
        (void)bike_err_option(err, BIKE_EINVAL, "--host",
                              "--host %s: no address of that name: %s", host,
                              (rc != 0) ? gai_strerror(rc) : "none");
        return -1;
    }
    fd = socket(ai->ai_family,
                ai->ai_socktype | SOCK_CLOEXEC | SOCK_NONBLOCK,
                ai->ai_protocol);
    if (fd < 0) {
        bike_err_set(err, BIKE_EIO, "socket: %s", strerror(errno));
        freeaddrinfo(ai);
        return -1;
    }
    (void)setsockopt(fd, SOL_SOCKET, SO_REUSEADDR, &one, sizeof(one));
    if ((bind(fd, ai->ai_addr, ai->ai_addrlen) != 0) ||
        (listen(fd, SERVE_MAX_CONNECTIONS) != 0)) {
        bike_err_set(err, BIKE_EIO, "%s port %u: cannot listen: %s", host,
                     port, strerror(errno));
        close(fd);
        freeaddrinfo(ai);
        return -1;
    }
    freeaddrinfo(ai);
    if (getsockname(fd, (struct sockaddr *)bound, &sl) != 0) {
        bike_err_set(err, BIKE_EIO, "getsockname: %s", strerror(errno));
        close(fd);
        return -1;
    }
    address_text((const struct sockaddr *)bound, name, sizeof(name), NULL,
                 0);
    (void)snprintf(url, cap, (bound->ss_family == AF_INET6)
                                 ? "http://[%s]:%u/"
                                 : "http://%s:%u/",
                   name, bound_port(bound));
    return fd;
}

typedef struct serve_args {
    const char *host, *dir;
    size_t port;
    int json, log, dir_given;
    allow_list allow;
} serve_args;

static int parse(int argc, char **argv, serve_args *a)
{
    const bike_opt opts[] = {
        {.name = "--port", .kind = BIKE_OPT_SIZE, .arg = "N",
         .def = BIKE_STR(BIKE_SERVE_PORT),
         .help = "TCP port (0 picks a free one)", .target = &a->port,
         .lo = 0, .hi = 65535, .rule = "needs a port from 0 to 65535"},
        {.name = "--host", .kind = BIKE_OPT_CALL, .arg = "H",
         .show = BIKE_SERVE_HOST,
         .help = "address (or host name) to listen on (this machine only "
                 "by default; another address makes the page reachable "
                 "from the network, with no login: take care; 0.0.0.0 or "
                 ":: listens on every address)",
         .target = &a->host, .parse_why = parse_host,
         .rule = "needs an address"},
        {.name = "--allow-host", .kind = BIKE_OPT_CALL, .arg = "NAME[,...]",
         .help = "host names (or addresses) the Host header may also give "
                 "(the address listened on, localhost on a loopback or "
                 "wildcard address and the machine's addresses on a "
                 "wildcard one are always allowed)",
         .target = &a->allow, .parse_why = parse_allow,
         .rule = "needs host names separated by commas"},
        {.name = "--designs", .kind = BIKE_OPT_STRING, .arg = "DIR",
         .show = "designs",
         .help = "the folder the page reads and writes designs in; "
                 "nothing outside it is read or written",
         .target = &a->dir, .given = &a->dir_given,
         .rule = "needs a folder"},
        {.name = "--log", .kind = BIKE_OPT_FLAG,
         .help = "one line per request on stderr", .target = &a->log},
        bike_cli_opt_json("print the address as one JSON object on "
                          "stdout (see below)",
                          &a->json),
    };
    const bike_cli_spec spec = {"serve", USAGE, ABOUT, EPILOGUE, opts,
                                sizeof(opts) / sizeof(opts[0]), NULL,
                                0, NULL, NULL};
    int code;

    a->host = BIKE_SERVE_HOST;
    a->dir = "designs";
    a->port = BIKE_SERVE_PORT;
    if ((code = bike_cli_parse(&spec, argc, argv)) == BIKE_CLI_RUN) {
        a->dir = bike_cli_data_path(a->dir); /* the installed designs */
    }
    return code;
}

/* ---- the first head of a connection, read before libmicrohttpd's ----
 * The server accepts each connection itself and peeks at the head of its
 * first request (recv MSG_PEEK: the bytes stay for libmicrohttpd), so
 * that what libmicrohttpd 0.9.75 would answer by itself as HTML (a bad
 * Content-Length and too many cookies with its header block twice; too
 * long a URI or head) is answered with the server's JSON error
 * (bike_serve_head_check) and the connection closed; any other head goes
 * to libmicrohttpd (MHD_add_connection) with its bytes unread.  One poll()
 * loop on the main thread waits for every such connection at once, so a
 * slow client holds up no other: after a peek of n bytes of an unfinished
 * head the socket's SO_RCVLOWAT is n + 1 (poll wakes when more came, or at
 * the end of the stream: a peek that finds nothing new), and one that has
 * not sent its head within SERVE_TIMEOUT is closed, as libmicrohttpd
 * closes an idle one.  A refused one is answered, its sending side shut,
 * and what the client still sends is read and dropped for at most
 * SERVE_LINGER_MS (closing with unread bytes would reset the connection,
 * and the client could lose the answer). */
#define SERVE_LINGER_MS 2000
#define SERVE_RETRY_MS 10 /* a ready connection's next try for a daemon */
/* Out of descriptors (accept4: EMFILE, ENFILE; ENOBUFS, ENOMEM): the
 * connection stays in the listening socket's queue, which stays readable,
 * so the listening socket is left out of poll() for this long [ms], or
 * until the server closes a connection, and accept4 is tried again
 * (what a program holding many connections, or a low ulimit -n, would
 * otherwise turn into a loop at full speed). */
#define SERVE_FD_BACKOFF_MS 100
#define SERVE_DRAIN_MAX (1024u * 1024u) /* bytes read and dropped */

typedef struct pending_conn {
    int fd;
    int ready;                   /* its head passed: for a daemon */
    int draining;                /* refused: reading to its end */
    size_t seen;                 /* bytes peeked at, or drained */
    struct timespec until;       /* closed then, unanswered */
    struct sockaddr_storage addr;
    socklen_t addrlen;
} pending_conn;

typedef struct acceptor {
    int lfd;
    struct MHD_Daemon *d[SERVE_THREADS];
    atomic_int open[SERVE_THREADS]; /* each daemon's connections */
    size_t nready;                  /* pending ready ones */
    int log;
    int starved;                    /* accept4 out of descriptors */
    struct timespec resume;         /* then, accept4 is tried again */
    size_t n;
    pending_conn c[SERVE_MAX_CONNECTIONS];
    char buf[BIKE_SERVE_HEAD_MAX];
} acceptor;

static struct timespec after_ms(long ms)
{
    struct timespec t;

    clock_gettime(CLOCK_MONOTONIC, &t);
    t.tv_sec += ms / 1000;
    t.tv_nsec += (ms % 1000) * 1000000L;
    if (t.tv_nsec >= 1000000000L) {
        t.tv_sec++;
        t.tv_nsec -= 1000000000L;
    }
    return t;
}

/* Milliseconds from now until t (0 when past). */
static long ms_until(const struct timespec *t)
{
    struct timespec now;
    long ms;

    clock_gettime(CLOCK_MONOTONIC, &now);
    ms = (long)(t->tv_sec - now.tv_sec) * 1000L +
         (t->tv_nsec - now.tv_nsec) / 1000000L;
    return (ms > 0) ? ms : 0;
}

/* Removes the i-th connection (closing its socket when close_it). */
static void pending_drop(acceptor *a, size_t i, int close_it)
{
    if (close_it) {
        close(a->c[i].fd);
        a->nready -= (size_t)a->c[i].ready;
        a->resume.tv_sec = 0; /* a descriptor is free: accept again */
        a->resume.tv_nsec = 0;
    }
    a->c[i] = a->c[--a->n];
}

static void set_lowat(int fd, size_t n)
{
    int v = (int)n;

    (void)setsockopt(fd, SOL_SOCKET, SO_RCVLOWAT, &v, sizeof(v));
}

/* The server's JSON error for a refused head (bike_report_api_error), with
 * the headers of every answer, one header block and Connection: close,
 * written on the non-blocking socket (the few hundred bytes fit in its
 * empty send buffer).  The Date in RFC 9110's IMF-fixdate, its names
 * spelled out (no locale). */
static void write_refusal(int fd, const bike_serve_head *v)
{
    static const char *const DAY[] = {"Sun", "Mon", "Tue", "Wed",
                                      "Thu", "Fri", "Sat"};
    static const char *const MON[] = {"Jan", "Feb", "Mar", "Apr",
                                      "May", "Jun", "Jul", "Aug",
                                      "Sep", "Oct", "Nov", "Dec"};
    bike_json *e = bike_report_api_error(v->status, v->msg);
    char *body = bike_json_line(e);
    char head[2048];
    time_t now = time(NULL);
    struct tm tm;
    size_t i, len;

    bike_json_free(e);
    if (body == NULL) {
        return;
    }
    (void)gmtime_r(&now, &tm);
    len = (size_t)snprintf(
        head, sizeof(head),
        "HTTP/1.1 %d %s\r\nConnection: close\r\nContent-Length: %zu\r\n"
        "Date: %s, %02d %s %04d %02d:%02d:%02d GMT\r\n"
        "Content-Type: application/json\r\nCache-Control: no-store\r\n",
        v->status, MHD_get_reason_phrase_for((unsigned)v->status),
        strlen(body), DAY[tm.tm_wday], tm.tm_mday, MON[tm.tm_mon],
        tm.tm_year + 1900, tm.tm_hour, tm.tm_min, tm.tm_sec);
    for (i = 0; (i < NHEADERS) && (len < sizeof(head)); i++) {
        len += (size_t)snprintf(head + len, sizeof(head) - len,
                                "%s: %s\r\n", HEADERS[i][0], HEADERS[i][1]);
    }
    if (len + 2 < sizeof(head)) {
        memcpy(head + len, "\r\n", 2);
        (void)send(fd, head, len + 2, MSG_NOSIGNAL);
        (void)send(fd, body, strlen(body), MSG_NOSIGNAL);
    }
    free(body);
}

/* A refused head: the answer, then drained until the client closes. */
static void pending_refuse(acceptor *a, pending_conn *c,
                           const bike_serve_head *v)
{
    if (a->log) {
        fprintf(stderr, "(head) %d %s\n", v->status, v->msg);
    }
    write_refusal(c->fd, v);
    (void)shutdown(c->fd, SHUT_WR);
    set_lowat(c->fd, 1);
    c->draining = 1;
    c->seen = 0;
    c->until = after_ms(SERVE_LINGER_MS);
}

/* To the daemon with the fewest connections, which owns (and on failure
 * closes) the socket from then on: 1, or 0 when each daemon has its
 * share of SERVE_MAX_CONNECTIONS (the connection waits, as it waited in
 * the listening socket's queue before; the daemons' own limit, 4 times
 * that, is never reached: libmicrohttpd 0.9.75 leaves a lock held when it
 * refuses a connection added over its limit, and the daemon's thread
 * waits on it for ever). */
static int hand_over(acceptor *a, pending_conn *c)
{
    size_t k, best = 0;

    for (k = 1; k < SERVE_THREADS; k++) {
        if (atomic_load(&a->open[k]) < atomic_load(&a->open[best])) {
            best = k;
        }
    }
    if (atomic_load(&a->open[best]) >= SERVE_MAX_CONNECTIONS / SERVE_THREADS) {
        return 0;
    }
    (void)atomic_fetch_add(&a->open[best], 1);
    if (MHD_add_connection(a->d[best], c->fd, (struct sockaddr *)&c->addr,
                           c->addrlen) != MHD_YES) {
        (void)atomic_fetch_sub(&a->open[best], 1);
    }
    return 1;
}

/* Hands over the connections whose head passed, while there is room. */
static void hand_over_ready(acceptor *a)
{
    size_t i;

    for (i = a->n; (a->nready > 0) && (i-- > 0);) {
        if (a->c[i].ready && hand_over(a, &a->c[i])) {
            a->nready--;
            pending_drop(a, i, 0);
        }
    }
}

/* The i-th connection can be read: its head peeked at again (or, drained,
 * read and dropped); handed over, refused or kept waiting. */
static void pending_step(acceptor *a, size_t i)
{
    pending_conn *c = &a->c[i];
    bike_serve_head v;
    ssize_t n;

    n = recv(c->fd, a->buf, sizeof(a->buf), c->draining ? 0 : MSG_PEEK);
    if ((n < 0) && ((errno == EAGAIN) || (errno == EINTR))) {
        return;
    }
    if (c->draining) {
        c->seen += (n > 0) ? (size_t)n : 0;
        if ((n <= 0) || (c->seen > SERVE_DRAIN_MAX)) {
            pending_drop(a, i, 1);
        }
        return;
    }
    if ((n <= 0) || ((size_t)n == c->seen)) {
        pending_drop(a, i, 1); /* closed before its head ended */
        return;
    }
    c->seen = (size_t)n;
    switch (bike_serve_head_check(a->buf, c->seen, BIKE_API_MAX_BODY, &v)) {
    case BIKE_SERVE_HEAD_MORE:
        set_lowat(c->fd, c->seen + 1);
        break;
    case BIKE_SERVE_HEAD_OK:
        set_lowat(c->fd, 1);
        c->ready = 1;
        a->nready++;
        hand_over_ready(a);
        break;
    case BIKE_SERVE_HEAD_REFUSE:
        pending_refuse(a, c, &v);
        break;
    }
}

/* accept4 failed (errno): 1 to try again at once, 0 to stop for now (none
 * left; or out of descriptors, the listening socket then left alone for
 * SERVE_FD_BACKOFF_MS, said once under --log until the queue has been
 * emptied again).  A client gone before its turn (ECONNABORTED), a
 * signal, or an error of the network the connection came over (accept(2),
 * Linux: "treat them like EAGAIN by retrying") is tried again. */
static int accept_failed(acceptor *a)
{
    int e = errno;

    if ((e == EAGAIN) || (e == EWOULDBLOCK)) {
        a->starved = 0; /* the queue is empty: caught up */
        return 0;
    }
    if ((e == EINTR) || (e == ECONNABORTED) || (e == EPROTO) ||
        (e == ENETDOWN) || (e == ENOPROTOOPT) || (e == EHOSTDOWN) ||
        (e == ENONET) || (e == EHOSTUNREACH) || (e == EOPNOTSUPP) ||
        (e == ENETUNREACH) || (e == ETIMEDOUT)) {
        return 1;
    }
    if (a->log && !a->starved) {
        fprintf(stderr,
                "(accept) %s: no new connection for %d ms at a time, until "
                "one closes\n",
                strerror(e), SERVE_FD_BACKOFF_MS);
    }
    a->starved = 1;
    a->resume = after_ms(SERVE_FD_BACKOFF_MS);
    return 0;
}

/* Accepts what the listening socket holds, while there is room. */
static void accept_new(acceptor *a)
{
    while (a->n < SERVE_MAX_CONNECTIONS) {
        pending_conn *c = &a->c[a->n];
        c->addrlen = sizeof(c->addr);
        c->fd = accept4(a->lfd, (struct sockaddr *)&c->addr, &c->addrlen,
                        SOCK_NONBLOCK | SOCK_CLOEXEC);
        if (c->fd < 0) {
            if (accept_failed(a)) {
                continue;
            }
            return;
        }
        c->ready = 0;
        c->draining = 0;
        c->seen = 0;
        c->until = after_ms(1000L * SERVE_TIMEOUT);
        a->n++;
    }
}

/* Until SIGINT or SIGTERM (the handler writes to stop_pipe): accepts,
 * reads first heads and hands connections over.  Returns the signal's
 * number. */
static int accept_loop(acceptor *a)
{
    struct pollfd p[2 + SERVE_MAX_CONNECTIONS];
    unsigned char sigbyte = 0;

    while (1) {
        size_t i;
        long wait = -1, backoff = ms_until(&a->resume);
        p[0].fd = stop_pipe[0];
        p[1].fd = ((a->n < SERVE_MAX_CONNECTIONS) && (backoff == 0)) ? a->lfd
                                                                   : -1;
        wait = (backoff > 0) ? backoff : wait;
        for (i = 0; i < a->n; i++) {
            long ms = a->c[i].ready ? SERVE_RETRY_MS
                                    : ms_until(&a->c[i].until);
            p[2 + i].fd = a->c[i].ready ? -1 : a->c[i].fd;
            wait = ((wait < 0) || (ms < wait)) ? ms : wait;
        }
        for (i = 0; i < 2 + a->n; i++) {
            p[i].events = POLLIN;
            p[i].revents = 0;
        }
        if ((poll(p, 2 + a->n, (int)wait) < 0) && (errno != EINTR)) {
            return 0;
        }
        if ((p[0].revents != 0) && (read(stop_pipe[0], &sigbyte, 1) == 1)) {
            return sigbyte;
        }
        for (i = a->n; i-- > 0;) {
            if (p[2 + i].revents != 0) {
                pending_step(a, i);
            }
        }
        hand_over_ready(a);
        for (i = a->n; i-- > 0;) {
            if (ms_until(&a->c[i].until) == 0) {
                pending_drop(a, i, 1);
            }
        }
        if ((p[1].revents & POLLIN) != 0) {
            accept_new(a);
        }
    }
}

/* Counts a daemon's connections down as they close (cls: its counter in
 * the acceptor, counted up by hand_over). */
static void on_connection(void *cls, struct MHD_Connection *c,
                          void **socket_context,
                          enum MHD_ConnectionNotificationCode toe)
{
    (void)c;
    (void)socket_context;
    if (toe == MHD_CONNECTION_NOTIFY_CLOSED) {
        (void)atomic_fetch_sub((atomic_int *)cls, 1);
    }
}

/* One of the SERVE_THREADS daemons, each with one thread and no
 * listening socket of its own: the server accepts the connections and
 * hands them over (accept_loop).  Daemons, not one daemon's thread pool:
 * libmicrohttpd 0.9.75's pool deadlocks under MHD_add_connection (its
 * four workers waiting on a lock after 100 uploads closed at once, seen
 * on the first try; SERVE_THREADS daemons of one thread each served
 * 3,000 of them).  poll(), not the epoll libmicrohttpd picks by itself on
 * Linux: its epoll is edge-triggered, and libmicrohttpd 0.9.75 does not
 * read a socket again after a short read, so a client that sends headers
 * and part of a body and closes in one go leaves its end of file unseen
 * (the connection in CLOSE-WAIT until the idle timeout, 64 of them filled
 * the connection limit); poll() reports it. */
static struct MHD_Daemon *start_daemon(serve_ctx *ctx, atomic_int *open)
{
    return MHD_start_daemon(
        MHD_USE_POLL_INTERNAL_THREAD | MHD_USE_ERROR_LOG |
            MHD_ALLOW_SUSPEND_RESUME | MHD_USE_NO_LISTEN_SOCKET,
        0, NULL, NULL, on_request, ctx, MHD_OPTION_CONNECTION_LIMIT,
        (unsigned int)SERVE_MAX_CONNECTIONS,
        MHD_OPTION_CONNECTION_TIMEOUT, (unsigned int)SERVE_TIMEOUT,
        MHD_OPTION_CONNECTION_MEMORY_LIMIT, (size_t)SERVE_CONN_MEMORY,
        MHD_OPTION_NOTIFY_COMPLETED, on_completed, NULL,
        MHD_OPTION_NOTIFY_CONNECTION, on_connection, open,
        MHD_OPTION_UNESCAPE_CALLBACK, unescape, NULL, MHD_OPTION_END);
}

/* The page's address on stdout: a line for people, or with --json one
 * object for scripts; on stderr, in both modes, a warning when it is
 * reachable from the network.  Returns 0, or -1 when memory runs out. */
static int print_address(const serve_args *a, const char *url,
                         const bike_serve_opts *so)
{
    if (!so->loopback) {
        fprintf(stderr,
                "bikedesign: serve: warning: %s is reachable from the "
                "network and has no login: whoever reaches it reads and "
                "writes the designs folder\n",
                url);
    }
    if (a->json) {
        bike_json *o = bike_json_object();
        char *line;
        bike_json_put_str(o, "url", url);
        bike_json_put_str(o, "host", a->host);
        bike_json_put_num(o, "port", (double)so->port);
        bike_json_put_str(o, "designs", a->dir);
        bike_json_put_bool(o, "loopback", so->loopback);
        line = bike_json_line(o); /* one line: scripts read the first */
        bike_json_free(o);
        if (line == NULL) {
            return -1;
        }
        bike_cli_print_text(line);
        free(line);
    } else {
        printf("bikedesign serve: %s (designs: %s)%s\n", url, a->dir,
               so->loopback ? "" : " -- reachable from the network, no login");
    }
    fflush(stdout);
    return 0;
}

/* The designs folder: one named on the command line that is not there is
 * bad usage (2); the installed one missing, or a folder that cannot be
 * opened, is a failure (1). */
static int open_designs(const serve_args *a, bike_folder **folder)
{
    bike_err err;
    int st = bike_folder_open(a->dir, folder, &err);

    if (st == BIKE_OK) {
        return BIKE_EXIT_OK;
    }
    bike_cli_fail("serve", NULL, &err);
    return (a->dir_given && ((st == BIKE_ENOTFOUND) || (st == BIKE_EINVAL)))
               ? BIKE_EXIT_USAGE
               : BIKE_EXIT_FAIL;
}

/* Listens as the options say and fills so (the port, loopback, the
 * hosts, in h) and url; returns the socket, or -1 with *code the exit
 * code (the error printed). */
static int start_listening(const serve_args *a, bike_serve_opts *so,
                           host_list *h, char *url, size_t cap, int *code)
{
    struct sockaddr_storage ss;
    bike_err err;
    int fd, usage;

    fd = listen_on(a->host, (unsigned)a->port, &ss, url, cap, &usage, &err);
    if (fd < 0) {
        bike_cli_fail("serve", NULL, &err);
        *code = usage ? BIKE_EXIT_USAGE : BIKE_EXIT_FAIL;
        return -1;
    }
    if (hosts_of((const struct sockaddr *)&ss, &a->allow, h) != 0) {
        bike_cli_error("serve", "the machine's addresses: %s",
                       strerror(errno));
        close(fd);
        *code = BIKE_EXIT_FAIL;
        return -1;
    }
    memset(so, 0, sizeof(*so));
    so->port = bound_port(&ss);
    so->loopback = is_loopback((const struct sockaddr *)&ss);
    so->hosts = (const char *const *)h->name;
    so->nhosts = h->n;
    return fd;
}

/* Serves until a signal: accepts on fd (taken over) and hands the
 * connections to the daemon; then stops the queue (its jobs resume their
 * connections, which the daemon must still hold; a request queued
 * meanwhile is 503) and the daemon.  Returns the exit code. */
static int run(int fd, const serve_args *a, const char *url,
               const bike_serve_opts *so, serve_ctx *ctx)
{
    acceptor *acc = calloc(1, sizeof(*acc));
    int code = BIKE_EXIT_OK, started = (acc != NULL);
    size_t i;

    for (i = 0; started && (i < SERVE_THREADS); i++) {
        atomic_init(&acc->open[i], 0);
        acc->d[i] = start_daemon(ctx, &acc->open[i]);
        started = (acc->d[i] != NULL);
    }
    if (!started) {
        bike_cli_error("serve", "libmicrohttpd could not start on %s", url);
        code = BIKE_EXIT_FAIL;
    } else if (print_address(a, url, so) != 0) {
        bike_cli_error("serve", "out of memory");
        code = BIKE_EXIT_FAIL;
    } else {
        acc->lfd = fd;
        acc->log = a->log;
        fprintf(stderr, "bikedesign: serve: stopping (signal %d)\n",
                accept_loop(acc));
        for (i = 0; i < acc->n; i++) {
            close(acc->c[i].fd);
        }
    }
    close(fd);
    bike_serve_queue_stop(ctx->heavy);
    for (i = 0; (acc != NULL) && (i < SERVE_THREADS); i++) {
        if (acc->d[i] != NULL) {
            MHD_stop_daemon(acc->d[i]);
        }
    }
    free(acc);
    return code;
}

int bike_cmd_serve(int argc, char **argv)
{
    serve_args a;
    bike_folder *folder = NULL;
    bike_serve_opts so;
    host_list hosts;
    serve_ctx ctx;
    struct sigaction sa;
    bike_err err;
    char url[128];
    int fd, code = BIKE_EXIT_OK;

    memset(&a, 0, sizeof(a));
    memset(&ctx, 0, sizeof(ctx));
    memset(&hosts, 0, sizeof(hosts));
    if ((code = parse(argc, argv, &a)) != BIKE_CLI_RUN) {
        return code;
    }
    ctx.log = a.log;
    if ((code = open_designs(&a, &folder)) != BIKE_EXIT_OK) {
        return code;
    }
    fd = start_listening(&a, &so, &hosts, url, sizeof(url), &code);
    if (fd < 0) {
        bike_folder_close(folder);
        return code;
    }
    if (bike_serve_new(folder, &so, &ctx.srv, &err) != BIKE_OK) {
        bike_cli_fail("serve", NULL, &err);
        close(fd);
        code = BIKE_EXIT_FAIL;
        goto done;
    }
    if (bike_serve_queue_new(SERVE_HEAVY_WORKERS, SERVE_HEAVY_BOUND,
                             &ctx.heavy) != 0) {
        bike_cli_error("serve", "could not start the threads of the queue");
        close(fd);
        code = BIKE_EXIT_FAIL;
        goto done;
    }
    if (pipe(stop_pipe) != 0) {
        bike_cli_error("serve", "pipe: %s", strerror(errno));
        close(fd);
        code = BIKE_EXIT_FAIL;
        goto done;
    }
    memset(&sa, 0, sizeof(sa));
    sa.sa_handler = on_signal;
    sigemptyset(&sa.sa_mask);
    (void)sigaction(SIGINT, &sa, NULL);
    (void)sigaction(SIGTERM, &sa, NULL);
    signal(SIGPIPE, SIG_IGN);
    code = run(fd, &a, url, &so, &ctx);
done:
    bike_serve_queue_free(ctx.heavy);
    bike_serve_free(ctx.srv);
    bike_folder_close(folder);
    host_list_free(&hosts);
    if (stop_pipe[0] >= 0) {
        close(stop_pipe[0]);
        close(stop_pipe[1]);
        stop_pipe[0] = stop_pipe[1] = -1;
    }
    return code;
}
