/* bike_doc.h: the document model of every report (report.md of analyze
 * and search, compare.md, the designs gallery), and its back-ends.
 *
 * A document is a list of blocks: headings (levels 1-6), paragraphs,
 * bullet lists, tables (a header row, column alignment, cells), figures
 * (a file base name, alt text and caption), code blocks and comments (not
 * shown).  Paragraphs, headings, list items and table cells hold inline
 * spans: plain text, inline code, emphasis, strong text, links and small
 * inline images.  Math is written as text ("x_T", "|Im| <= 10 rad/s").
 *
 * A report builder adds blocks and spans; it never writes markup: the
 * back-end escapes what its format needs (a '|' or a newline inside a
 * Markdown table cell, for example).  The Markdown back-end writes blocks
 * separated by a blank line; a figure is NAME.png.  Another back-end (an
 * HTML page with the figures inline) reads the same document, so adding
 * one changes neither a command nor a builder: bike_doc_write writes every
 * format there is (Markdown and HTML).
 *
 * Text is copied into the document; nothing is cut.  Memory: the first
 * allocation failure marks the document; every later call does nothing
 * and returns NULL (the adders accept NULL), and bike_doc_status,
 * bike_doc_markdown and bike_doc_write report BIKE_ENOMEM.  So a builder
 * adds without checking each call.
 */
#ifndef BIKE_DOC_H
#define BIKE_DOC_H

#include <stddef.h>

#include "bike_err.h"
#include "bike_io.h"

typedef struct bike_doc bike_doc;
typedef struct bike_doc_inline bike_doc_inline; /* a run of spans */
typedef struct bike_doc_table bike_doc_table;
typedef struct bike_doc_list bike_doc_list;

/* A new empty document; title names it (an HTML page's <title>), the
 * headings are the builder's.  NULL when out of memory (the other
 * functions accept NULL). */
bike_doc *bike_doc_new(const char *title);
void bike_doc_free(bike_doc *d);

/* BIKE_OK, or BIKE_ENOMEM when an allocation failed (d NULL included). */
int bike_doc_status(const bike_doc *d);

/* ---- blocks ------------------------------------------------------------ */

/* A heading of level 1 (the title) to 6 with printf-style plain text;
 * more spans may be added to the result. */
bike_doc_inline *bike_doc_heading(bike_doc *d, int level, const char *fmt,
                                  ...)
#if defined(__GNUC__)
    __attribute__((format(printf, 3, 4)))
#endif
    ;

/* An empty paragraph. */
bike_doc_inline *bike_doc_para(bike_doc *d);

/* A bullet list and its items. */
bike_doc_list *bike_doc_list_new(bike_doc *d);
bike_doc_inline *bike_doc_item(bike_doc_list *l);

/* A table of ncols columns; align holds one letter per column, 'l', 'c'
 * or 'r', or '-' (the format's default), or align is NULL (all '-').
 * bike_doc_row starts a row (the first row is the header), bike_doc_cell
 * adds the next cell of the current row; missing cells are empty. */
bike_doc_table *bike_doc_table_new(bike_doc *d, size_t ncols,
                                   const char *align);
void bike_doc_row(bike_doc_table *t);
bike_doc_inline *bike_doc_cell(bike_doc_table *t);

/* A table whose header row holds the plain texts first, ... (a NULL
 * ends them; their number is the number of columns). */
bike_doc_table *bike_doc_table_head(bike_doc *d, const char *align,
                                    const char *first, ...);

/* A cell with printf-style plain text. */
bike_doc_inline *bike_doc_cellf(bike_doc_table *t, const char *fmt, ...)
#if defined(__GNUC__)
    __attribute__((format(printf, 2, 3)))
#endif
    ;

/* A figure: the files base.png (and base.svg, base.pdf) in the result
 * folder, its alt text, and a caption shown below it (NULL or "": none). */
void bike_doc_figure(bike_doc *d, const char *base, const char *alt,
                     const char *caption);

/* A block of preformatted text. */
void bike_doc_code_block(bike_doc *d, const char *text);

/* A comment for those who read the file, not shown by a viewer (e.g. "do
 * not edit by hand"). */
void bike_doc_comment(bike_doc *d, const char *fmt, ...)
#if defined(__GNUC__)
    __attribute__((format(printf, 2, 3)))
#endif
    ;

/* ---- inline spans (t may be NULL: nothing happens) --------------------- */

void bike_doc_printf(bike_doc_inline *t, const char *fmt, ...)
#if defined(__GNUC__)
    __attribute__((format(printf, 2, 3)))
#endif
    ;
void bike_doc_code(bike_doc_inline *t, const char *fmt, ...)
#if defined(__GNUC__)
    __attribute__((format(printf, 2, 3)))
#endif
    ;
void bike_doc_emph(bike_doc_inline *t, const char *fmt, ...)
#if defined(__GNUC__)
    __attribute__((format(printf, 2, 3)))
#endif
    ;
void bike_doc_strong(bike_doc_inline *t, const char *fmt, ...)
#if defined(__GNUC__)
    __attribute__((format(printf, 2, 3)))
#endif
    ;
/* A link to url with printf-style text. */
void bike_doc_link(bike_doc_inline *t, const char *url, const char *fmt, ...)
#if defined(__GNUC__)
    __attribute__((format(printf, 3, 4)))
#endif
    ;
/* An inline image of the figure files base.* (e.g. in a table cell). */
void bike_doc_image(bike_doc_inline *t, const char *base, const char *alt);

/* ---- back-ends ---------------------------------------------------------- */

/* The document as Markdown (GitHub flavour); the caller frees it.  NULL
 * with BIKE_ENOMEM in err when out of memory. */
char *bike_doc_markdown(const bike_doc *d, bike_err *err);

/* The document as one self-contained HTML5 page (UTF-8) in *page; the
 * caller frees it.  Nothing in it is loaded from elsewhere: the style
 * sheet is inline (responsive, with a print style), there is no script,
 * and a Content-Security-Policy allows data: images only.  Headings get
 * ids and a table of contents (two or more level-2 headings); figures
 * are numbered, with the caption (or the alt text) below.  The figures and
 * images are read from the staging folder of out: NAME.svg inline when
 * the folder's figure formats (bike_plot_formats) include SVG, else
 * NAME.png as a data: URI, else a link to NAME.pdf; out NULL: an <img> of
 * NAME.png beside the page.  Returns BIKE_OK, BIKE_ENOMEM, or BIKE_EIO
 * when a figure file cannot be read (err names it); *page is NULL then. */
int bike_doc_html(const bike_doc *d, bike_out *out, char **page,
                  bike_err *err);

/* Prints base.html of the staging folder of out into base.pdf there with
 * a headless browser (Debian's /usr/bin/chromium, or $BIKE_CHROMIUM): its
 * print style, A4; its own process group, a fresh profile, a time limit;
 * untagged, the PDF's two dates set as in the figures
 * (bike_plot_pdf_fix_date), so that the same page gives the same bytes.
 * BIKE_EFAIL (err says why) when there is no browser, it fails or takes
 * too long; BIKE_EIO when a file cannot be read or written. */
int bike_doc_pdf(bike_out *out, const char *base, bike_err *err);

/* Writes the document into the result folder in every format: base.md
 * (Markdown), base.html (bike_doc_html, its figures read from out), and
 * base.pdf (bike_doc_pdf) when the folder's figure formats include PDF.
 * Returns BIKE_OK, BIKE_ENOMEM, BIKE_EIO or (the PDF) BIKE_EFAIL. */
int bike_doc_write(bike_out *out, const char *base, const bike_doc *d,
                   bike_err *err);

#endif
