/* test_io_where.c: lines and columns in JSON texts (bike_io_where.h):
 * issue 16, case 18 ("error near byte 88": give line and column, and the
 * line of a key a message names). */
#include "bike_test.h"

#include "bike_io_where.h"

#include <string.h>

/* Line and column count from 1; a UTF-8 character is one column; a
 * newline starts the next line; offsets past the end are clamped. */
static void test_line_col(void **state)
{
    static const char T[] = "ab\n\xc3\xa9x\n\nz"; /* "ab", "éx", "", "z" */
    size_t n = sizeof(T) - 1, line, col;

    (void)state;
    bike_io_line_col(T, n, 0, &line, &col);
    assert_int_equal(line, 1);
    assert_int_equal(col, 1);
    bike_io_line_col(T, n, 2, &line, &col); /* the first newline */
    assert_int_equal(line, 1);
    assert_int_equal(col, 3);
    bike_io_line_col(T, n, 5, &line, &col); /* 'x', after the 2-byte é */
    assert_int_equal(line, 2);
    assert_int_equal(col, 2);
    bike_io_line_col(T, n, 8, &line, &col); /* 'z' */
    assert_int_equal(line, 4);
    assert_int_equal(col, 1);
    bike_io_line_col(T, n, 100, &line, &col);
    assert_int_equal(line, 4);
    assert_int_equal(col, 2);
}

/* The message names the line, the column and what is there; an offset on
 * spaces moves back to the character before them. */
static void test_syntax_error(void **state)
{
    static const char A[] = "{\n  \"w\": 1.0.2\n}\n";
    static const char B[] = "{\"a\": 1,\n}\n";
    static const char C[] = "{\"a\": ";
    static const char D[] = "\x01";
    bike_err err;

    (void)state;
    assert_int_equal(bike_io_json_syntax_error(&err, "f.json", A,
                                               sizeof(A) - 1, 12),
                     BIKE_EINVAL);
    assert_string_equal(err.msg,
                        "f.json: line 2, column 11: not valid JSON (at '.')");
    /* cJSON stops on the newline after the '}' here. */
    (void)bike_io_json_syntax_error(&err, "f.json", B, sizeof(B) - 1, 10);
    assert_string_equal(err.msg,
                        "f.json: line 2, column 1: not valid JSON (at '}')");
    (void)bike_io_json_syntax_error(&err, "f.json", C, sizeof(C) - 1,
                                    sizeof(C) - 1);
    assert_string_equal(err.msg, "f.json: line 1, column 7: not valid JSON "
                                 "(the text ends too early)");
    (void)bike_io_json_syntax_error(&err, "f.json", D, 1, 0);
    assert_string_equal(err.msg, "f.json: line 1, column 1: not valid JSON "
                                 "(at byte 0x01)");
}

static const char DOC[] =
    "{\n"                                     /* 1 */
    "  \"w\": 1,\n"                           /* 2 */
    "  \"note\": \"\\\"w\\\": not a key\",\n" /* 3 */
    "  \"list\": [{\"w\": 2}],\n"             /* 4 */
    "  \"uncertainty\": {\n"                  /* 5 */
    "    \"c\": 0.1,\n"                       /* 6 */
    "    \"w\": 0.2\n"                        /* 7 */
    "  },\n"                                  /* 8 */
    "  \"\\u0077\": 3,\n"                     /* 9: "w" again, escaped */
    "  \"\": 4,\n"                            /* 10 */
    "  \"c\": {\"w\": 5}\n"                   /* 11 */
    "}\n";

static size_t line_of(const char *k1, const char *k2, size_t n)
{
    const char *keys[2] = {k1, k2};

    return bike_io_json_key_line(DOC, sizeof(DOC) - 1, keys,
                                 (k2 != NULL) ? 2 : 1, n);
}

/* A key is found at its level only: not inside a string, an array or
 * another object; duplicates by occurrence; escapes decoded. */
static void test_key_line(void **state)
{
    (void)state;
    assert_int_equal(line_of("w", NULL, 1), 2);
    assert_int_equal(line_of("w", NULL, 2), 9);
    assert_int_equal(line_of("w", NULL, 3), 0);
    assert_int_equal(line_of("uncertainty", "w", 1), 7);
    assert_int_equal(line_of("uncertainty", "c", 1), 6);
    assert_int_equal(line_of("c", "w", 1), 11);
    assert_int_equal(line_of("c", NULL, 1), 11);
    assert_int_equal(line_of("list", "w", 1), 0);
    assert_int_equal(line_of("", NULL, 1), 10);
    assert_int_equal(line_of("note", NULL, 1), 3);
    assert_int_equal(line_of("nope", NULL, 1), 0);
    assert_int_equal(line_of("uncertainty", "nope", 1), 0);
}

/* A loader's message gets "line N: " after its path when its key is in the
 * text; missing keys and messages without a key stay as they are. */
static void test_locate(void **state)
{
    static const struct {
        const char *in, *out;
    } CASES[] = {
        {"d.json: \"w\": wheelbase must be > 0",
         "d.json: line 2: \"w\": wheelbase must be > 0"},
        {"d.json: \"w\": duplicate key", "d.json: line 9: \"w\": duplicate key"},
        {"d.json: \"uncertainty\": \"w\": must be >= 0",
         "d.json: line 7: \"uncertainty\": \"w\": must be >= 0"},
        {"d.json: \"uncertainty.c\": bad", "d.json: line 6: "
                                          "\"uncertainty.c\": bad"},
        {"d.json: \"zz\": missing key", "d.json: \"zz\": missing key"},
        {"d.json: \"w\": missing key (wheelbase)",
         "d.json: \"w\": missing key (wheelbase)"},
        {"d.json: a design must be a JSON object",
         "d.json: a design must be a JSON object"},
        {"other.json: \"w\": x", "other.json: \"w\": x"},
    };
    bike_err err;
    size_t i;

    (void)state;
    for (i = 0; i < sizeof(CASES) / sizeof(CASES[0]); i++) {
        (void)snprintf(err.msg, sizeof(err.msg), "%s", CASES[i].in);
        bike_io_json_locate(&err, "d.json", DOC, sizeof(DOC) - 1);
        assert_string_equal(err.msg, CASES[i].out);
    }
}

int main(void)
{
    const struct CMUnitTest tests[] = {
        cmocka_unit_test(test_line_col),
        cmocka_unit_test(test_syntax_error),
        cmocka_unit_test(test_key_line),
        cmocka_unit_test(test_locate),
    };
    return cmocka_run_group_tests(tests, NULL, NULL);
}
