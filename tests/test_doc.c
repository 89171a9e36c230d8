/* test_doc.c: the document model and its Markdown back-end (bike_doc.h):
 * every block and span kind written as expected (GitHub-flavoured
 * Markdown: tables with an alignment row, '|' escaped in cells), text
 * never cut, and a failure reported instead of a partial document. */
#include "bike_test.h"

#include "bike_doc.h"
#include "bike_text.h"

#include <stdlib.h>
#include <string.h>

/* Every kind of block and span; the expected text byte for byte. */
static void test_markdown_blocks(void **state)
{
    static const char WANT[] =
        "# Title 1\n"
        "\n"
        "<!-- generated; do not edit -->\n"
        "\n"
        "Plain, `code`, *emph*, **strong**, [a link](x.md).\n"
        "\n"
        "- one\n"
        "- two\n"
        "\n"
        "| name | value | note |\n"
        "|:---|---:|---|\n"
        "| a\\|b c | `x\\|y` | ![alt \\] text](fig.png) |\n"
        "| short |  |  |\n"
        "\n"
        "![eigenvalues](eigenvalues.png)\n"
        "\n"
        "The caption.\n"
        "\n"
        "```\n"
        "raw | text\n"
        "```\n";
    bike_doc *d = bike_doc_new("t");
    bike_doc_inline *p;
    bike_doc_list *l;
    bike_doc_table *t;
    bike_err err;
    char *md;

    (void)state;
    bike_doc_heading(d, 1, "Title %d", 1);
    bike_doc_comment(d, "generated; do not edit");
    p = bike_doc_para(d);
    bike_doc_printf(p, "Plain, ");
    bike_doc_code(p, "code");
    bike_doc_printf(p, ", ");
    bike_doc_emph(p, "emph");
    bike_doc_printf(p, ", ");
    bike_doc_strong(p, "strong");
    bike_doc_printf(p, ", ");
    bike_doc_link(p, "x.md", "a %s", "link");
    bike_doc_printf(p, ".");
    (void)bike_doc_para(d); /* empty: not written */
    l = bike_doc_list_new(d);
    bike_doc_printf(bike_doc_item(l), "one");
    bike_doc_printf(bike_doc_item(l), "two");
    t = bike_doc_table_new(d, 3, "lr");
    bike_doc_row(t);
    bike_doc_cellf(t, "name");
    bike_doc_cellf(t, "value");
    bike_doc_cellf(t, "note");
    bike_doc_row(t);
    bike_doc_cellf(t, "a|b\nc");
    bike_doc_code(bike_doc_cell(t), "x|y");
    bike_doc_image(bike_doc_cell(t), "fig", "alt ] text");
    assert_null(bike_doc_cell(t)); /* a fourth cell is refused */
    bike_doc_row(t);
    bike_doc_cellf(t, "short"); /* the missing cells are empty */
    bike_doc_figure(d, "eigenvalues", "eigenvalues", "The caption.");
    bike_doc_code_block(d, "raw | text");
    assert_int_equal(bike_doc_status(d), BIKE_OK);
    md = bike_doc_markdown(d, &err);
    assert_non_null(md);
    assert_string_equal(md, WANT);
    free(md);
    bike_doc_free(d);
}

/* Inline code holding backticks gets a longer fence. */
static void test_code_fence(void **state)
{
    bike_doc *d = bike_doc_new("t");
    bike_err err;
    char *md;

    (void)state;
    bike_doc_code(bike_doc_para(d), "a `b` c");
    md = bike_doc_markdown(d, &err);
    assert_non_null(md);
    assert_string_equal(md, "`` a `b` c ``\n");
    free(md);
    bike_doc_free(d);
}

/* Nothing is cut: a paragraph of 1 MB and a table of 10000 rows come out
 * whole (the old compare.md buffer dropped text once it was full). */
static void test_no_truncation(void **state)
{
    enum { BIG = 1 << 20, ROWS = 10000 };
    bike_doc *d = bike_doc_new("t");
    bike_doc_table *t;
    char *big = malloc(BIG + 1), *md;
    bike_err err;
    size_t i, lines = 0;

    (void)state;
    assert_non_null(big);
    memset(big, 'x', BIG);
    big[BIG] = '\0';
    bike_doc_printf(bike_doc_para(d), "%s", big);
    t = bike_doc_table_new(d, 2, NULL);
    for (i = 0; i < ROWS; i++) {
        bike_doc_row(t);
        bike_doc_cellf(t, "%zu", i);
        bike_doc_cellf(t, "row %zu", i);
    }
    md = bike_doc_markdown(d, &err);
    assert_non_null(md);
    assert_int_equal(strspn(md, "x"), BIG);
    for (i = 0; md[i] != '\0'; i++) {
        lines += (md[i] == '\n');
    }
    /* paragraph, blank, header, alignment, ROWS - 1 body rows */
    assert_int_equal(lines, 3 + ROWS);
    assert_non_null(strstr(md, "| 9999 | row 9999 |\n"));
    free(md);
    free(big);
    bike_doc_free(d);
}

/* A document that could not be made is an error, never a partial text;
 * every builder call accepts NULL. */
static void test_failure_reported(void **state)
{
    bike_err err;

    (void)state;
    assert_int_equal(bike_doc_status(NULL), BIKE_ENOMEM);
    bike_doc_printf(bike_doc_para(NULL), "ignored");
    bike_doc_cellf(bike_doc_table_new(NULL, 2, NULL), "ignored");
    bike_doc_row(NULL);
    bike_doc_printf(bike_doc_item(bike_doc_list_new(NULL)), "ignored");
    bike_doc_figure(NULL, "a", "b", "c");
    err.msg[0] = '\0';
    assert_null(bike_doc_markdown(NULL, &err));
    assert_string_equal(err.msg, "out of memory");
    assert_int_equal(bike_doc_write(NULL, "report", NULL, &err),
                     BIKE_ENOMEM);
}

/* The shared wording of speed and gain sets. */
static void test_set_text(void **state)
{
    bike_stable_set s;
    bike_rlocus_set g;
    bike_text b = BIKE_TEXT_INIT;
    char *out;

    (void)state;
    s.n = 2;
    s.iv[0].lo = 4.2923825;
    s.iv[0].hi = 6.0242620;
    s.iv[1].lo = 9.5;
    s.iv[1].hi = HUGE_VAL;
    bike_text_speed_set(&b, &s, 3, ", ", " m/s");
    bike_text_add(&b, "; ");
    s.n = 0;
    bike_text_speed_set(&b, &s, 6, " ", NULL);
    bike_text_add(&b, "; ");
    g.n = 2;
    g.iv[0].lo = -HUGE_VAL;
    g.iv[0].hi = -0.123456;
    g.iv[1].lo = 3.0;
    g.iv[1].hi = HUGE_VAL;
    bike_text_gain_set(&b, &g, 4, " and ");
    out = bike_text_take(&b);
    assert_non_null(out);
    assert_string_equal(out, "[4.292, 6.024] m/s, [9.500, inf) m/s; none; "
                             "(-inf, -0.1235] and [3, inf)");
    free(out);
}

int main(void)
{
    const struct CMUnitTest tests[] = {
        cmocka_unit_test(test_markdown_blocks),
        cmocka_unit_test(test_code_fence),
        cmocka_unit_test(test_no_truncation),
        cmocka_unit_test(test_failure_reported),
        cmocka_unit_test(test_set_text),
    };
    return cmocka_run_group_tests(tests, NULL, NULL);
}
