/* text.c: the growable string of the report layer and the shared wording
 * of speed and gain sets (see bike_text.h). */
#include "bike_text.h"

#include <math.h>
#include <stdarg.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

/* Makes room for n more bytes and the NUL; 0 on success. */
static int reserve(bike_text *b, size_t n)
{
    size_t need, nc;
    char *p;

    if (b->oom) {
        return -1;
    }
    if (n > ((size_t)-1) / 2 - b->len) {
        b->oom = 1;
        return -1;
    }
    need = b->len + n + 1;
    if (need <= b->cap) {
        return 0;
    }
    nc = (b->cap > 0) ? b->cap : 256;
    while (nc < need) {
        nc *= 2;
    }
    p = realloc(b->s, nc);
    if (p == NULL) {
        b->oom = 1;
        return -1;
    }
    if (b->s == NULL) {
        p[0] = '\0';
    }
    b->s = p;
    b->cap = nc;
    return 0;
}

void bike_text_addn(bike_text *b, const char *s, size_t n)
{
    if (reserve(b, n) != 0) {
        return;
    }
    memcpy(b->s + b->len, s, n);
    b->len += n;
    b->s[b->len] = '\0';
}

void bike_text_add(bike_text *b, const char *fmt, ...)
{
    va_list ap;
    int n;

    if (b->oom) {
        return;
    }
    va_start(ap, fmt);
    n = vsnprintf(NULL, 0, fmt, ap);
    va_end(ap);
    if ((n < 0) || (reserve(b, (size_t)n) != 0)) {
        b->oom = 1;
        return;
    }
    va_start(ap, fmt);
    (void)vsnprintf(b->s + b->len, b->cap - b->len, fmt, ap);
    va_end(ap);
    b->len += (size_t)n;
}

char *bike_text_take(bike_text *b)
{
    char *s;

    if (!b->oom && (b->s == NULL)) {
        (void)reserve(b, 0);
    }
    if (b->oom) {
        bike_text_free(b);
        return NULL;
    }
    s = b->s;
    b->s = NULL;
    b->len = 0;
    b->cap = 0;
    return s;
}

const char *bike_text_str(const bike_text *b)
{
    return ((b->s != NULL) && !b->oom) ? b->s : "";
}

void bike_text_free(bike_text *b)
{
    free(b->s);
    b->s = NULL;
    b->len = 0;
    b->cap = 0;
}

char *bike_text_unsign_zero(char *s)
{
    const char *p;

    if (s[0] != '-') {
        return s;
    }
    for (p = s + 1; (*p != '\0') && (*p != 'e') && (*p != 'E'); p++) {
        if ((*p != '0') && (*p != '.')) {
            return s; /* a non-zero digit, or not a number */
        }
    }
    if (p == s + 1) {
        return s;
    }
    memmove(s, s + 1, strlen(s));
    return s;
}

const char *bike_text_num(char *buf, size_t cap, const char *fmt, double x,
                          const char *none)
{
    if (isfinite(x)) {
        (void)snprintf(buf, cap, fmt, x);
        (void)bike_text_unsign_zero(buf);
    } else {
        (void)snprintf(buf, cap, "%s", none);
    }
    return buf;
}

void bike_text_cell_speed_set(bike_doc_table *t, const bike_stable_set *s,
                              int prec)
{
    bike_text b = BIKE_TEXT_INIT;

    bike_text_speed_set(&b, s, prec, " ", NULL);
    /* Out of memory: the cell's own allocation will fail too and mark the
     * document. */
    bike_doc_cellf(t, "%s", b.oom ? "" : bike_text_str(&b));
    bike_text_free(&b);
}

void bike_text_cell_speed(bike_doc_table *t, double v)
{
    char b[32];

    bike_doc_cellf(t, "%s", bike_text_num(b, sizeof(b), "%.3f", v, "none"));
}

const char *bike_text_unit(const char *unit)
{
    return bike_params_unit_text(unit);
}

const char *bike_text_unit_after(char *buf, size_t cap, const char *unit)
{
    const char *u = bike_text_unit(unit);

    (void)snprintf(buf, cap, "%s%s", (u[0] != '\0') ? " " : "", u);
    return buf;
}

const char *bike_text_unit_bracket(char *buf, size_t cap, const char *unit)
{
    const char *u = bike_text_unit(unit);

    (void)snprintf(buf, cap, "%s%s%s", (u[0] != '\0') ? " [" : "", u,
                   (u[0] != '\0') ? "]" : "");
    return buf;
}

void bike_text_speed_set(bike_text *b, const bike_stable_set *s, int prec,
                         const char *sep, const char *unit)
{
    bike_text_speed_intervals(b, s->iv, s->n, prec, sep, unit);
}

void bike_text_speed_intervals(bike_text *b, const bike_interval *iv,
                               size_t n, int prec, const char *sep,
                               const char *unit)
{
    size_t i;

    if (n == 0) {
        bike_text_add(b, "none");
        return;
    }
    for (i = 0; i < n; i++) {
        const char *u = (unit != NULL) ? unit : "";
        if (isinf(iv[i].hi)) {
            bike_text_add(b, "%s[%.*f, inf)%s", (i > 0) ? sep : "", prec,
                          iv[i].lo, u);
        } else {
            bike_text_add(b, "%s[%.*f, %.*f]%s", (i > 0) ? sep : "", prec,
                          iv[i].lo, prec, iv[i].hi, u);
        }
    }
}

void bike_text_gain_set(bike_text *b, const bike_rlocus_set *s, int prec,
                        const char *sep)
{
    size_t i;

    if (s->n == 0) {
        bike_text_add(b, "none");
        return;
    }
    for (i = 0; i < s->n; i++) {
        bike_text_add(b, "%s", (i > 0) ? sep : "");
        if (isinf(s->iv[i].lo)) {
            bike_text_add(b, "(-inf, ");
        } else {
            bike_text_add(b, "[%.*g, ", prec, s->iv[i].lo);
        }
        if (isinf(s->iv[i].hi)) {
            bike_text_add(b, "inf)");
        } else {
            bike_text_add(b, "%.*g]", prec, s->iv[i].hi);
        }
    }
}

const char *bike_text_count(char *buf, size_t cap, unsigned long long n)
{
    char digits[24];
    int len = snprintf(digits, sizeof(digits), "%llu", n), k;
    size_t o = 0;

    for (k = 0; (k < len) && (o + 1 < cap); k++) {
        if ((k > 0) && ((len - k) % 3 == 0)) {
            buf[o++] = ',';
            if (o + 1 >= cap) {
                break;
            }
        }
        buf[o++] = digits[k];
    }
    if (cap > 0) {
        buf[o] = '\0';
    }
    return buf;
}

void bike_text_path(bike_text *b, const char *path)
{
    const char *s = path;
    size_t *part, nparts = 0, k, nlen = strlen(path), cap = nlen / 2 + 2;
    size_t *plen;
    int absolute = (path[0] == '/'), shown = 0;

    part = malloc(cap * sizeof(*part));
    plen = malloc(cap * sizeof(*plen));
    if ((part == NULL) || (plen == NULL)) {
        free(part);
        free(plen);
        b->oom = 1;
        return;
    }
    /* A stack of the parts kept (offset and length in path). */
    while (*s != '\0') {
        size_t n;
        while (*s == '/') {
            s++;
        }
        n = strcspn(s, "/");
        if ((n == 0) || ((n == 1) && (s[0] == '.'))) {
            /* empty or ".": nothing */
        } else if ((n == 2) && (s[0] == '.') && (s[1] == '.')) {
            if ((nparts > 0) && !((plen[nparts - 1] == 2) &&
                                  (path[part[nparts - 1]] == '.') &&
                                  (path[part[nparts - 1] + 1] == '.'))) {
                nparts--;
            } else if (!absolute) {
                part[nparts] = (size_t)(s - path);
                plen[nparts++] = n;
            }
        } else {
            part[nparts] = (size_t)(s - path);
            plen[nparts++] = n;
        }
        s += n;
    }
    if (absolute) {
        bike_text_add(b, "/");
        shown = 1;
    }
    for (k = 0; k < nparts; k++) {
        if (k > 0) {
            bike_text_add(b, "/");
        }
        bike_text_addn(b, path + part[k], plen[k]);
        shown = 1;
    }
    if (!shown) {
        bike_text_add(b, ".");
    }
    free(part);
    free(plen);
}

const char *bike_text_sig3(char *buf, size_t cap, double x)
{
    (void)snprintf(buf, cap, "%.3g", x);
    if ((strchr(buf, 'e') != NULL) && (fabs(x) >= 1000.0) &&
        (fabs(x) < 1e6)) {
        (void)snprintf(buf, cap, "%.0f", strtod(buf, NULL));
    }
    return buf;
}

const char *bike_text_roundoff(char *buf, size_t cap, double x)
{
    if (!isfinite(x) || (fabs(x) >= 1e-9)) {
        return bike_text_num(buf, cap, "%.2g", x, "n/a");
    }
    if (x == 0.0) {
        (void)snprintf(buf, cap, "0");
        return buf;
    }
    (void)snprintf(buf, cap, "< 1e%d", (int)ceil(log10(fabs(x))));
    return buf;
}

void bike_text_wrap(bike_text *b, const char *text, size_t indent,
                    size_t at, size_t width)
{
    const char *p = text;

    while (*p != '\0') {
        size_t n = strcspn(p, " ");
        if ((at > indent) && (at + 1 + n > width)) {
            bike_text_add(b, "\n%*s", (int)indent, "");
            at = indent;
        } else if (at > indent) {
            bike_text_add(b, " ");
            at++;
        }
        bike_text_addn(b, p, n);
        at += n;
        p += n;
        while (*p == ' ') {
            p++;
        }
    }
    bike_text_add(b, "\n");
}

void bike_text_rider(bike_text *b, const bike_design *d)
{
    const bike_design_rider *r = &d->rider;
    const char *name = (r->name[0] != '\0') ? r->name : "(unnamed)";
    char m[32], mb[32];

    (void)bike_text_num(m, sizeof(m), "%.4g", r->mass, "?");
    (void)bike_text_num(mb, sizeof(mb), "%.4g", d->p.mB, "?");
    switch (bike_io_rider_status(d)) {
    case BIKE_RIDER_RIDDEN:
        bike_text_add(b, "with rider %s (%s kg)", name, m);
        break;
    case BIKE_RIDER_SEPARATE:
        bike_text_add(b, "without rider (rider %s, %s kg, described apart)",
                      name, m);
        break;
    case BIKE_RIDER_LUMPED:
        bike_text_add(b, "rider lumped into B");
        break;
    case BIKE_RIDER_LUMPED_RULE:
        bike_text_add(b, "rider lumped into B (mB = %s kg >= %g kg)", mb,
                      BIKE_RIDER_LUMPED_MB);
        break;
    default:
        bike_text_add(b, "without rider (mB = %s kg < %g kg)", mb,
                      BIKE_RIDER_LUMPED_MB);
        break;
    }
}

void bike_text_rider_short(bike_text *b, const bike_design *d)
{
    const bike_design_rider *r = &d->rider;
    const char *name = (r->name[0] != '\0') ? r->name : "(unnamed)";
    char m[32];

    (void)bike_text_num(m, sizeof(m), "%.4g", r->mass, "?");
    switch (bike_io_rider_status(d)) {
    case BIKE_RIDER_RIDDEN:
        bike_text_add(b, "%s (%s kg)", name, m);
        break;
    case BIKE_RIDER_SEPARATE:
        bike_text_add(b, "none (%s, %s kg, apart)", name, m);
        break;
    case BIKE_RIDER_LUMPED:
        bike_text_add(b, "lumped into B");
        break;
    case BIKE_RIDER_LUMPED_RULE:
        bike_text_add(b, "lumped into B (mB rule)");
        break;
    default:
        bike_text_add(b, "none (mB rule)");
        break;
    }
}

void bike_text_optimizer(bike_text *b, const bike_search_config *c)
{
    int global = (c->global_alg[0] != '\0');
    int local = (c->local_alg[0] != '\0');

    if (c->screen > 0) {
        bike_text_add(b, "Halton screen of %zu points, then ", c->screen);
    }
    bike_text_add(b, "NLopt %s%s%s", global ? c->global_alg : "",
                  (global && local) ? " then " : "",
                  local ? c->local_alg : "");
}
