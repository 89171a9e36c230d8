/* doc_html.c: the HTML back-end of the document model (see bike_doc.h):
 * one self-contained page per document.
 *
 * The page needs nothing but itself: the style sheet is inline, there is
 * no script, and each figure is copied into the page, the SVG file as an
 * <svg> element, or the PNG file as a data: URI when the folder's formats
 * have no SVG.  A Content-Security-Policy forbids every load but data:
 * images, so a browser fetches nothing even if it tried.  cairo names the
 * glyphs and clip paths of every SVG it writes the same way ("glyph0-1",
 * "clip1"); ids are global in an HTML page, so each inline SVG gets its
 * own prefix on every id and every reference to one ("f3-glyph0-1").
 *
 * Headings get ids made from their text (lower case, other characters as
 * '-', numbered when repeated); a table of contents of the level-2 and
 * level-3 headings stands before the first level-2 heading when there are
 * two or more.  Figures are numbered; the caption, or else the alt text,
 * goes below.  Tables scroll sideways inside their own box on a narrow
 * screen; the print style drops the colours of links and keeps figures
 * and table rows in one piece. */
#include "bike_doc.h"

#include "bike_report.h"
#include "bike_text.h"
#include "doc_int.h"

#include <errno.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

/* The style sheet: readable from a phone to a printed page. */
static const char CSS[] =
    "*{box-sizing:border-box}\n"
    "html{-webkit-text-size-adjust:100%;text-size-adjust:100%}\n"
    "body{margin:0;background:#fff;color:#1b1b1b;font:16px/1.55 "
    "system-ui,-apple-system,\"Segoe UI\",Roboto,\"DejaVu Sans\","
    "sans-serif}\n"
    "main{max-width:62rem;margin:0 auto;padding:1rem 1.25rem 3rem}\n"
    "h1{font-size:1.8rem;line-height:1.25;margin:.75rem 0 1rem}\n"
    "h2{font-size:1.4rem;line-height:1.3;margin:2.2rem 0 .8rem;"
    "padding-bottom:.2rem;border-bottom:1px solid #d8d8d8}\n"
    "h3{font-size:1.15rem;line-height:1.3;margin:1.6rem 0 .6rem}\n"
    "h4,h5,h6{font-size:1rem;margin:1.2rem 0 .5rem}\n"
    "p,ul,ol{margin:.65rem 0}\n"
    "a{color:#0a58a8}\n"
    "code,pre{font-family:ui-monospace,\"DejaVu Sans Mono\",Menlo,"
    "Consolas,monospace;font-size:.88em}\n"
    "code{background:#f2f2f2;border-radius:3px;padding:.05em .3em}\n"
    "pre{background:#f5f5f5;border-radius:4px;padding:.75rem;"
    "overflow-x:auto}\n"
    "pre code{background:none;padding:0}\n"
    ".scroll{overflow-x:auto;margin:.8rem 0;max-width:100%}\n"
    "table{border-collapse:collapse;font-size:.92rem}\n"
    "th,td{border:1px solid #d0d0d0;padding:.3rem .6rem;"
    "vertical-align:top}\n"
    "th{background:#f0f0f0;text-align:left}\n"
    "tbody tr:nth-child(even){background:#fafafa}\n"
    ".l{text-align:left}.c{text-align:center}\n"
    ".r{text-align:right;font-variant-numeric:tabular-nums}\n"
    "figure{margin:1.4rem 0}\n"
    ".fig{display:block;width:100%;max-width:100%;height:auto;"
    "background:#fff}\n"
    "td .fig{min-width:14rem}\n"
    "figcaption{color:#444;font-size:.92rem;margin-top:.4rem}\n"
    "nav.toc{background:#f6f6f6;border:1px solid #e0e0e0;"
    "border-radius:4px;margin:1rem 0 1.5rem;padding:.5rem 1.1rem}\n"
    "nav.toc h2{border:0;font-size:1rem;margin:.3rem 0;padding:0}\n"
    "nav.toc ul{list-style:none;margin:.2rem 0;padding-left:0}\n"
    "nav.toc ul ul{padding-left:1.2rem}\n"
    "nav.toc li{margin:.15rem 0}\n"
    "@media (max-width:40rem){body{font-size:15px}"
    "main{padding:.6rem .75rem 2rem}h1{font-size:1.45rem}"
    "h2{font-size:1.25rem}table{width:max-content}"
    "th,td{max-width:14em;padding:.25rem .4rem}}\n"
    "@media print{@page{size:A4;margin:14mm}"
    "body{font-size:10pt;color:#000}main{max-width:none;padding:0}"
    "a{color:inherit;text-decoration:none}"
    "nav.toc{background:none}"
    ".scroll{overflow:visible}table{font-size:8.5pt}"
    "tr,figure,pre{break-inside:avoid}h2,h3,h4{break-after:avoid}"
    "code{background:none}}\n";

typedef struct html {
    bike_text b;
    bike_out *out;     /* where the figure files are (NULL: links) */
    unsigned formats;  /* of the figures in out */
    char **ids;        /* [d->n] the id of each heading (NULL: none) */
    size_t nfig;       /* figures written so far */
    int st;            /* the first failure */
    bike_err *err;
} html;

/* ---- text -------------------------------------------------------------- */

/* Appends the n bytes of s with &, <, > (and in an attribute ", ' and
 * line breaks) escaped. */
static void esc_n(bike_text *b, const char *s, size_t n, int attr)
{
    const char *p = s, *e = s + n;

    for (; s < e; s++) {
        const char *rep = NULL;
        switch (*s) {
        case '&':
            rep = "&amp;";
            break;
        case '<':
            rep = "&lt;";
            break;
        case '>':
            rep = "&gt;";
            break;
        case '"':
            rep = attr ? "&quot;" : NULL;
            break;
        case '\'':
            rep = attr ? "&#39;" : NULL;
            break;
        case '\n':
        case '\r':
            rep = attr ? " " : NULL;
            break;
        default:
            break;
        }
        if (rep != NULL) {
            bike_text_addn(b, p, (size_t)(s - p));
            bike_text_add(b, "%s", rep);
            p = s + 1;
        }
    }
    bike_text_addn(b, p, (size_t)(s - p));
}

static void esc(bike_text *b, const char *s, int attr)
{
    esc_n(b, s, strlen(s), attr);
}

/* Inline code: escaped, with a line break allowed after each '/' (a long
 * path in a narrow table cell). */
static void code_text(bike_text *b, const char *s)
{
    const char *slash;

    while ((slash = strchr(s, '/')) != NULL) {
        esc_n(b, s, (size_t)(slash - s), 0);
        bike_text_add(b, "/<wbr>");
        s = slash + 1;
    }
    esc(b, s, 0);
}

/* The plain text of a run of spans (for ids and labels). */
static void plain(bike_text *b, const bike_doc_inline *t)
{
    size_t i;

    for (i = 0; (t != NULL) && (i < t->n); i++) {
        bike_text_add(b, "%s", t->s[i].text);
    }
}

/* ---- figures ----------------------------------------------------------- */

/* Reads the staged file name of h->out whole; NULL (h->st set) when it
 * cannot be read. */
static unsigned char *read_file(html *h, const char *name, size_t *len)
{
    const char *path = bike_out_path(h->out, name);
    unsigned char *buf = NULL, *nb;
    size_t cap = 0, n = 0, got;
    FILE *f;

    f = (path != NULL) ? fopen(path, "rb") : NULL;
    if (f == NULL) {
        h->st = bike_err_set(h->err, BIKE_EIO, "%s/%s: cannot read the "
                                               "figure: %s",
                             bike_out_dir(h->out), name, strerror(errno));
        return NULL;
    }
    for (;;) {
        if (n == cap) {
            cap = (cap > 0) ? 2 * cap : 65536;
            nb = realloc(buf, cap + 1);
            if (nb == NULL) {
                h->st = bike_err_set(h->err, BIKE_ENOMEM, "out of memory");
                break;
            }
            buf = nb;
        }
        got = fread(buf + n, 1, cap - n, f);
        n += got;
        if (got == 0) {
            if (ferror(f)) {
                h->st = bike_err_set(h->err, BIKE_EIO,
                                     "%s/%s: cannot read the figure",
                                     bike_out_dir(h->out), name);
            }
            break;
        }
    }
    (void)fclose(f);
    if (h->st != BIKE_OK) {
        free(buf);
        return NULL;
    }
    buf[n] = '\0'; /* room kept above: the SVG is read as a string */
    *len = n;
    return buf;
}

/* Whether s starts with the ASCII text w. */
static int starts(const char *s, const char *w)
{
    return strncmp(s, w, strlen(w)) == 0;
}

/* The <svg> element of an SVG file with the ids prefixed by pfx, the
 * width and height attributes of the root left out (the style sheet
 * sizes it; its viewBox keeps the aspect), and class, role and label
 * added. */
static void svg_inline(html *h, const char *svg, const char *pfx,
                       const char *alt, const char *cls)
{
    const char *s = strstr(svg, "<svg"), *end, *p;
    bike_text *b = &h->b;

    if ((s == NULL) || ((end = strchr(s, '>')) == NULL)) {
        h->st = bike_err_set(h->err, BIKE_EIO, "%s: a figure is not an "
                                               "SVG file",
                             bike_out_dir(h->out));
        return;
    }
    /* The opening tag, attribute by attribute. */
    bike_text_add(b, "<svg class=\"%s\" role=\"img\" aria-label=\"", cls);
    esc(b, alt, 1);
    bike_text_add(b, "\"");
    p = s + 4;
    while (p < end) {
        const char *q = p, *v;
        while ((q < end) && (*q == ' ' || *q == '\n' || *q == '\t')) {
            q++;
        }
        v = q;
        while ((v < end) && (*v != '=')) {
            v++;
        }
        if ((v >= end) || (v[1] != '"')) {
            break; /* "/" or the end of the tag */
        }
        v = strchr(v + 2, '"');
        if ((v == NULL) || (v > end)) {
            break;
        }
        if (!starts(q, "width=") && !starts(q, "height=")) {
            bike_text_add(b, " ");
            bike_text_addn(b, q, (size_t)(v + 1 - q));
        }
        p = v + 1;
    }
    bike_text_add(b, ">");
    /* The body: every id and every reference to one gets the prefix. */
    for (p = s = end + 1; *s != '\0'; s++) {
        static const char *const KEYS[] = {" id=\"", "href=\"#", "url(#"};
        size_t k;
        for (k = 0; k < sizeof(KEYS) / sizeof(KEYS[0]); k++) {
            if (starts(s, KEYS[k])) {
                size_t n = strlen(KEYS[k]);
                bike_text_addn(b, p, (size_t)(s - p) + n);
                bike_text_add(b, "%s", pfx);
                s += n - 1;
                p = s + 1;
                break;
            }
        }
    }
    while ((s > p) && ((s[-1] == '\n') || (s[-1] == ' '))) {
        s--;
    }
    bike_text_addn(b, p, (size_t)(s - p));
}

/* Base64 (RFC 4648, section 4) of n bytes. */
static void base64(bike_text *b, const unsigned char *x, size_t n)
{
    static const char A[] =
        "ABCDEFGHIJKLMNOPQRSTUVWXYZabcdefghijklmnopqrstuvwxyz0123456789+/";
    char q[4];
    size_t i;

    for (i = 0; i + 2 < n; i += 3) {
        unsigned long v = ((unsigned long)x[i] << 16) |
                          ((unsigned long)x[i + 1] << 8) | x[i + 2];
        q[0] = A[(v >> 18) & 63];
        q[1] = A[(v >> 12) & 63];
        q[2] = A[(v >> 6) & 63];
        q[3] = A[v & 63];
        bike_text_addn(b, q, 4);
    }
    if (i < n) {
        unsigned long v = (unsigned long)x[i] << 16;
        if (i + 1 < n) {
            v |= (unsigned long)x[i + 1] << 8;
        }
        q[0] = A[(v >> 18) & 63];
        q[1] = A[(v >> 12) & 63];
        q[2] = (i + 1 < n) ? A[(v >> 6) & 63] : '=';
        q[3] = '=';
        bike_text_addn(b, q, 4);
    }
}

/* The width and height of a PNG from its IHDR chunk (0 when not one). */
static unsigned long png_dim(const unsigned char *x, size_t n, int which)
{
    static const unsigned char SIG[8] = {0x89, 'P', 'N', 'G',
                                         '\r', '\n', 0x1a, '\n'};
    size_t o = 16 + 4 * (size_t)which;

    if ((n < 24) || (memcmp(x, SIG, 8) != 0) ||
        (memcmp(x + 12, "IHDR", 4) != 0)) {
        return 0;
    }
    return ((unsigned long)x[o] << 24) | ((unsigned long)x[o + 1] << 16) |
           ((unsigned long)x[o + 2] << 8) | x[o + 3];
}

/* The picture of the figure files base.*: inline SVG, a PNG data: URI, a
 * link to the PDF, or (no folder) an <img> of base.png. */
static void picture(html *h, const char *base, const char *alt,
                    const char *cls)
{
    char name[256], pfx[32];
    unsigned char *x;
    size_t n = 0;

    h->nfig++;
    if (h->out == NULL) {
        bike_text_add(&h->b, "<img class=\"%s\" src=\"", cls);
        esc(&h->b, base, 1);
        bike_text_add(&h->b, ".png\" alt=\"");
        esc(&h->b, alt, 1);
        bike_text_add(&h->b, "\">");
        return;
    }
    if ((h->formats & (BIKE_PLOT_SVG | BIKE_PLOT_PNG)) == 0) {
        bike_text_add(&h->b, "<a href=\"");
        esc(&h->b, base, 1);
        bike_text_add(&h->b, ".pdf\">");
        esc(&h->b, alt, 0);
        bike_text_add(&h->b, " (PDF)</a>");
        return;
    }
    (void)snprintf(name, sizeof(name), "%s.%s", base,
                   (h->formats & BIKE_PLOT_SVG) ? "svg" : "png");
    x = read_file(h, name, &n);
    if (x == NULL) {
        return;
    }
    if (h->formats & BIKE_PLOT_SVG) {
        (void)snprintf(pfx, sizeof(pfx), "f%zu-", h->nfig);
        svg_inline(h, (const char *)x, pfx, alt, cls);
    } else {
        bike_text_add(&h->b, "<img class=\"%s\"", cls);
        if (png_dim(x, n, 0) > 0) {
            bike_text_add(&h->b, " width=\"%lu\" height=\"%lu\"",
                          png_dim(x, n, 0), png_dim(x, n, 1));
        }
        bike_text_add(&h->b, " alt=\"");
        esc(&h->b, alt, 1);
        bike_text_add(&h->b, "\" src=\"data:image/png;base64,");
        base64(&h->b, x, n);
        bike_text_add(&h->b, "\">");
    }
    free(x);
}

/* ---- inline spans and blocks ------------------------------------------- */

static void spans(html *h, const bike_doc_inline *t)
{
    bike_text *b = &h->b;
    size_t i;

    for (i = 0; (t != NULL) && (i < t->n); i++) {
        const span *s = &t->s[i];
        switch (s->kind) {
        case SPAN_TEXT:
            esc(b, s->text, 0);
            break;
        case SPAN_CODE:
            bike_text_add(b, "<code>");
            code_text(b, s->text);
            bike_text_add(b, "</code>");
            break;
        case SPAN_EMPH:
            bike_text_add(b, "<em>");
            esc(b, s->text, 0);
            bike_text_add(b, "</em>");
            break;
        case SPAN_STRONG:
            bike_text_add(b, "<strong>");
            esc(b, s->text, 0);
            bike_text_add(b, "</strong>");
            break;
        case SPAN_LINK:
            bike_text_add(b, "<a href=\"");
            esc(b, s->url, 1);
            bike_text_add(b, "\">");
            esc(b, s->text, 0);
            bike_text_add(b, "</a>");
            break;
        case SPAN_IMAGE:
            picture(h, s->url, s->text, "fig");
            break;
        }
    }
}

static const char *align_class(char a)
{
    return (a == 'l') ? " class=\"l\""
                      : ((a == 'c') ? " class=\"c\""
                                    : ((a == 'r') ? " class=\"r\"" : ""));
}

static void table(html *h, const bike_doc_table *t)
{
    size_t i, j;

    bike_text_add(&h->b, "<div class=\"scroll\"><table>\n");
    for (i = 0; i < t->nrows; i++) {
        const char *cell = (i == 0) ? "th" : "td";
        if (i == 0) {
            bike_text_add(&h->b, "<thead>\n");
        } else if (i == 1) {
            bike_text_add(&h->b, "<tbody>\n");
        }
        bike_text_add(&h->b, "<tr>");
        for (j = 0; j < t->ncols; j++) {
            bike_text_add(&h->b, "<%s%s%s>", cell,
                          (i == 0) ? " scope=\"col\"" : "",
                          align_class(t->align[j]));
            if (j < t->rows[i].n) {
                spans(h, t->rows[i].cell[j]);
            }
            bike_text_add(&h->b, "</%s>", cell);
        }
        bike_text_add(&h->b, "</tr>\n");
        if (i == 0) {
            bike_text_add(&h->b, "</thead>\n");
        }
    }
    bike_text_add(&h->b, "%s</table></div>\n",
                  (t->nrows > 1) ? "</tbody>\n" : "");
}

static void figure(html *h, const block *k)
{
    const char *cap = (k->caption[0] != '\0') ? k->caption : k->alt;

    bike_text_add(&h->b, "<figure id=\"fig-%zu\">\n", h->nfig + 1);
    picture(h, k->base, k->alt, "fig");
    bike_text_add(&h->b, "\n<figcaption>Figure %zu", h->nfig);
    if (cap[0] != '\0') {
        bike_text_add(&h->b, ": ");
        esc(&h->b, cap, 0);
    }
    bike_text_add(&h->b, "</figcaption>\n</figure>\n");
}

/* An HTML comment cannot hold "--": those become "- -". */
static void comment(bike_text *b, const char *s)
{
    bike_text_add(b, "<!-- ");
    for (; *s != '\0'; s++) {
        bike_text_addn(b, s, 1);
        if ((s[0] == '-') && (s[1] == '-')) {
            bike_text_add(b, " ");
        }
    }
    bike_text_add(b, " -->\n");
}

static void html_block(html *h, const bike_doc *d, size_t i)
{
    const block *k = d->b[i];
    size_t j;

    switch (k->kind) {
    case BLOCK_HEADING:
        bike_text_add(&h->b, "<h%d id=\"%s\">", k->level, h->ids[i]);
        spans(h, k->text);
        bike_text_add(&h->b, "</h%d>\n", k->level);
        break;
    case BLOCK_PARA:
        bike_text_add(&h->b, "<p>");
        spans(h, k->text);
        bike_text_add(&h->b, "</p>\n");
        break;
    case BLOCK_LIST:
        bike_text_add(&h->b, "<ul>\n");
        for (j = 0; j < k->list->n; j++) {
            bike_text_add(&h->b, "<li>");
            spans(h, k->list->item[j]);
            bike_text_add(&h->b, "</li>\n");
        }
        bike_text_add(&h->b, "</ul>\n");
        break;
    case BLOCK_TABLE:
        table(h, k->table);
        break;
    case BLOCK_FIGURE:
        figure(h, k);
        break;
    case BLOCK_CODE:
        bike_text_add(&h->b, "<pre><code>");
        esc(&h->b, k->body, 0);
        bike_text_add(&h->b, "</code></pre>\n");
        break;
    case BLOCK_COMMENT:
        comment(&h->b, k->body);
        break;
    }
}

/* ---- headings: ids and the table of contents --------------------------- */

/* An id from the heading's text: ASCII letters and digits in lower case,
 * every other run of characters one '-'; "-2", "-3", ... when taken. */
static char *heading_id(html *h, size_t upto, const bike_doc_inline *t)
{
    bike_text txt = BIKE_TEXT_INIT, id = BIKE_TEXT_INIT;
    const char *s;
    size_t i, n = 1;
    int dash = 0;

    plain(&txt, t);
    for (s = bike_text_str(&txt); *s != '\0'; s++) {
        char c = *s;
        if ((c >= 'A') && (c <= 'Z')) {
            c = (char)(c - 'A' + 'a');
        }
        if (((c >= 'a') && (c <= 'z')) || ((c >= '0') && (c <= '9'))) {
            if (dash && (id.len > 0)) {
                bike_text_add(&id, "-");
            }
            bike_text_addn(&id, &c, 1);
            dash = 0;
        } else {
            dash = 1;
        }
    }
    bike_text_free(&txt);
    if (id.len == 0) {
        bike_text_add(&id, "section");
    }
    for (;;) {
        char try[300];
        int taken = 0;
        if (n == 1) {
            (void)snprintf(try, sizeof(try), "%.280s", bike_text_str(&id));
        } else {
            (void)snprintf(try, sizeof(try), "%.280s-%zu",
                           bike_text_str(&id), n);
        }
        for (i = 0; i < upto; i++) {
            if ((h->ids[i] != NULL) && (strcmp(h->ids[i], try) == 0)) {
                taken = 1;
                break;
            }
        }
        if (!taken) {
            char *r = malloc(strlen(try) + 1);
            if (r != NULL) {
                memcpy(r, try, strlen(try) + 1);
            }
            bike_text_free(&id);
            return r;
        }
        n++;
    }
}

static int make_ids(html *h, const bike_doc *d)
{
    size_t i;

    h->ids = calloc((d->n > 0) ? d->n : 1, sizeof(*h->ids));
    if (h->ids == NULL) {
        return -1;
    }
    for (i = 0; i < d->n; i++) {
        if (d->b[i]->kind == BLOCK_HEADING) {
            h->ids[i] = heading_id(h, i, d->b[i]->text);
            if (h->ids[i] == NULL) {
                return -1;
            }
        }
    }
    return 0;
}

/* The contents: the level-2 headings, each with its level-3 ones. */
static void toc(html *h, const bike_doc *d)
{
    bike_text txt = BIKE_TEXT_INIT;
    size_t i, n2 = 0;
    int in2 = 0, in3 = 0;

    for (i = 0; i < d->n; i++) {
        n2 += (d->b[i]->kind == BLOCK_HEADING) && (d->b[i]->level == 2);
    }
    if (n2 < 2) {
        return;
    }
    bike_text_add(&h->b, "<nav class=\"toc\" aria-label=\"Contents\">\n"
                         "<h2>Contents</h2>\n<ul>\n");
    for (i = 0; i < d->n; i++) {
        const block *k = d->b[i];
        if ((k->kind != BLOCK_HEADING) || (k->level < 2) || (k->level > 3)) {
            continue;
        }
        if (k->level == 2) {
            bike_text_add(&h->b, "%s%s<li>", in3 ? "</ul>" : "",
                          in2 ? "</li>\n" : "");
            in2 = 1;
            in3 = 0;
        } else {
            if (!in3) {
                bike_text_add(&h->b, "%s\n<ul>\n", in2 ? "" : "<li>");
                in2 = 1;
                in3 = 1;
            }
            bike_text_add(&h->b, "<li>");
        }
        plain(&txt, k->text);
        bike_text_add(&h->b, "<a href=\"#%s\">", h->ids[i]);
        esc(&h->b, bike_text_str(&txt), 0);
        bike_text_add(&h->b, "</a>%s", (k->level == 3) ? "</li>\n" : "");
        bike_text_free(&txt);
    }
    bike_text_add(&h->b, "%s%s</ul>\n</nav>\n", in3 ? "</ul>" : "",
                  in2 ? "</li>\n" : "");
}

/* ---- the page ---------------------------------------------------------- */

int bike_doc_html(const bike_doc *d, bike_out *out, char **page,
                  bike_err *err)
{
    html h;
    size_t i;
    int toc_done = 0;

    *page = NULL;
    memset(&h, 0, sizeof(h));
    h.out = out;
    h.formats = (out != NULL) ? bike_plot_formats(out) : 0;
    h.err = err;
    if (bike_doc_status(d) != BIKE_OK) {
        return bike_err_set(err, BIKE_ENOMEM, "out of memory");
    }
    if (make_ids(&h, d) != 0) {
        h.st = bike_err_set(err, BIKE_ENOMEM, "out of memory");
        goto fail;
    }
    bike_text_add(&h.b,
                  "<!DOCTYPE html>\n<html lang=\"en\">\n<head>\n"
                  "<meta charset=\"utf-8\">\n"
                  "<meta name=\"viewport\" content=\"width=device-width, "
                  "initial-scale=1\">\n"
                  "<meta http-equiv=\"Content-Security-Policy\" "
                  "content=\"default-src 'none'; img-src data:; "
                  "style-src 'unsafe-inline'\">\n"
                  "<meta name=\"generator\" content=\"bikedesign\">\n"
                  "<title>");
    esc(&h.b, d->title, 0);
    bike_text_add(&h.b, "</title>\n<style>\n%s</style>\n</head>\n<body>\n"
                        "<main>\n",
                  CSS);
    for (i = 0; (i < d->n) && (h.st == BIKE_OK); i++) {
        const block *k = d->b[i];
        if (!bike_doc_block_shown(k)) {
            continue;
        }
        if (!toc_done && (k->kind == BLOCK_HEADING) && (k->level == 2)) {
            toc(&h, d);
            toc_done = 1;
        }
        html_block(&h, d, i);
    }
    bike_text_add(&h.b, "</main>\n</body>\n</html>\n");
    if (h.st == BIKE_OK) {
        *page = bike_text_take(&h.b);
        if (*page == NULL) {
            h.st = bike_err_set(err, BIKE_ENOMEM, "out of memory");
        }
    }
fail:
    bike_text_free(&h.b);
    if (h.ids != NULL) {
        for (i = 0; i < d->n; i++) {
            free(h.ids[i]);
        }
        free(h.ids);
    }
    return h.st;
}
