/* doc_int.h: the data structures of the document model (bike_doc.h),
 * shared by its builder (doc.c) and its back-ends (doc.c: Markdown,
 * doc_html.c: HTML).  Private to src/report. */
#ifndef BIKE_DOC_INT_H
#define BIKE_DOC_INT_H

#include "bike_doc.h"

#include <stddef.h>

typedef enum span_kind {
    SPAN_TEXT,
    SPAN_CODE,
    SPAN_EMPH,
    SPAN_STRONG,
    SPAN_LINK,
    SPAN_IMAGE
} span_kind;

typedef struct span {
    span_kind kind;
    char *text; /* the text; the alt text of an image */
    char *url;  /* link target; image base name */
} span;

struct bike_doc_inline {
    bike_doc *doc;
    size_t n, cap;
    span *s;
};

struct bike_doc_list {
    bike_doc *doc;
    size_t n, cap;
    bike_doc_inline **item;
};

typedef struct row {
    bike_doc_inline **cell; /* [ncols] */
    size_t n;               /* cells added */
} row;

struct bike_doc_table {
    bike_doc *doc;
    size_t ncols;
    char *align; /* [ncols] 'l', 'c', 'r' or '-' */
    size_t nrows, cap;
    row *rows;
};

typedef enum block_kind {
    BLOCK_HEADING,
    BLOCK_PARA,
    BLOCK_LIST,
    BLOCK_TABLE,
    BLOCK_FIGURE,
    BLOCK_CODE,
    BLOCK_COMMENT
} block_kind;

typedef struct block {
    block_kind kind;
    int level;              /* heading */
    bike_doc_inline *text;  /* heading, paragraph */
    bike_doc_list *list;
    bike_doc_table *table;
    char *base, *alt, *caption; /* figure */
    char *body;             /* code block, comment */
} block;

struct bike_doc {
    char *title;
    size_t n, cap;
    block **b;
    int oom;
};


/* Whether a back-end writes block b (an empty paragraph, list or table
 * writes nothing). */
static inline int bike_doc_block_shown(const block *b)
{
    switch (b->kind) {
    case BLOCK_PARA:
        return (b->text != NULL) && (b->text->n > 0);
    case BLOCK_LIST:
        return (b->list != NULL) && (b->list->n > 0);
    case BLOCK_TABLE:
        return (b->table != NULL) && (b->table->nrows > 0);
    default:
        return 1;
    }
}

#endif
