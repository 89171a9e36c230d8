/* test_io_rows.c: tables written with their rows formatted on worker
 * threads (bike_out_rows, io_rows.c): the same bytes as one thread for
 * any number of threads and any table length (block edges included),
 * written in the background while the caller writes other files, and a
 * failing row or a failing caller reported as the contract says. */
#define _XOPEN_SOURCE 700
#include "bike_test.h"

#include "bike_io.h"
#include "bike_io_dtoa.h"

#include <dirent.h>
#include <math.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>
#include <unistd.h>

/* Rows of different lengths (what bike_out_line_num prints varies),
 * failing at fail_at when that is below n. */
typedef struct rows_ctx {
    size_t fail_at;
} rows_ctx;

static int row(bike_out_line *l, size_t i, void *ctx)
{
    const rows_ctx *c = ctx;

    if (i == c->fail_at) {
        return -1;
    }
    bike_out_line_num(l, (double)i);
    bike_out_line_str(l, ",");
    bike_out_line_num(l, sin(0.37 * (double)i) * 1e3);
    bike_out_line_str(l, (i % 7 == 0) ? ",weave\n" : ",x\n");
    return 0;
}

/* The table as one thread writes it, by hand. */
static char *expected(const char *header, size_t n)
{
    size_t cap = strlen(header) + 64 * n + 1, len;
    char *s = malloc(cap);
    size_t i;

    assert_non_null(s);
    len = (size_t)snprintf(s, cap, "%s", header);
    for (i = 0; i < n; i++) {
        char num[BIKE_IO_DTOA_MAX];
        (void)bike_io_dtoa(sin(0.37 * (double)i) * 1e3, num);
        len += (size_t)snprintf(s + len, cap - len, "%zu,%s,%s\n", i, num,
                                (i % 7 == 0) ? "weave" : "x");
    }
    return s;
}

static char *slurp(const char *dir, const char *name)
{
    char p[512];
    FILE *f;
    long n;
    char *s;

    (void)snprintf(p, sizeof(p), "%s/%s", dir, name);
    f = fopen(p, "rb");
    assert_non_null(f);
    assert_int_equal(fseek(f, 0, SEEK_END), 0);
    n = ftell(f);
    assert_true(n >= 0);
    rewind(f);
    s = malloc((size_t)n + 1);
    assert_non_null(s);
    assert_int_equal(fread(s, 1, (size_t)n, f), (size_t)n);
    s[n] = '\0';
    fclose(f);
    return s;
}

/* Removes dir (one level of files) and its parent made by mkdtemp. */
static void remove_tree(const char *dir, const char *parent)
{
    DIR *d = opendir(dir);
    struct dirent *e;
    char p[512];

    if (d != NULL) {
        while ((e = readdir(d)) != NULL) {
            if ((strcmp(e->d_name, ".") != 0) &&
                (strcmp(e->d_name, "..") != 0)) {
                (void)snprintf(p, sizeof(p), "%s/%s", dir, e->d_name);
                (void)unlink(p);
            }
        }
        closedir(d);
    }
    (void)rmdir(dir);
    (void)rmdir(parent);
}

static bike_out *open_out(char *parent, char *dir, size_t cap)
{
    bike_out *out = NULL;
    bike_err err;

    strcpy(parent, "/tmp/bike_test_rows.XXXXXX");
    assert_non_null(mkdtemp(parent));
    (void)snprintf(dir, cap, "%s/res", parent);
    assert_int_equal(bike_out_open(dir, "test", 0, &out, &err), BIKE_OK);
    return out;
}

/* 0, 1, 255, 256, 257 and 10,000 rows (the blocks hold 256) on 1, 2, 3
 * and 8 threads and the default: every file equals the hand-made table. */
/* bike_out_line_nums: the numbers' bike_io_dtoa text, a comma between
 * them and before the first when lead, appended after what the line holds
 * and NUL-terminated; n = 0 appends nothing.  Long enough (300 numbers of
 * up to 24 characters) to grow the line past its first 4096 bytes. */
static void test_line_nums(void **state)
{
    double x[300];
    char want[300 * (BIKE_IO_DTOA_MAX + 1) + 16], num[BIKE_IO_DTOA_MAX];
    bike_out_line l = {NULL, 0, 0, 0};
    size_t k, w;
    int lead;

    (void)state;
    for (k = 0; k < 300; k++) {
        x[k] = (k % 5 == 0) ? -(double)k : sin(0.37 * (double)k) * 1e-300;
    }
    x[1] = -0.0; /* printed as it is: the caller drops the sign */
    x[2] = 5e-324;
    for (lead = 0; lead < 2; lead++) {
        l.len = 0;
        bike_out_line_str(&l, "t");
        bike_out_line_nums(&l, x, 0, lead);
        bike_out_line_nums(&l, x, 300, lead);
        w = (size_t)snprintf(want, sizeof(want), "t");
        for (k = 0; k < 300; k++) {
            (void)bike_io_dtoa(x[k], num);
            w += (size_t)snprintf(want + w, sizeof(want) - w, "%s%s",
                                  ((k > 0) || lead) ? "," : "", num);
        }
        assert_int_equal(l.failed, 0);
        assert_int_equal(l.len, w);
        assert_int_equal(l.p[l.len], '\0');
        assert_string_equal(l.p, want);
    }
    free(l.p);
}

static void test_same_bytes(void **state)
{
    static const size_t N[] = {0, 1, 255, 256, 257, 10000};
    static const size_t T[] = {1, 2, 3, 8, 0};
    static const char header[] = "i,value,name\n";
    char parent[64], dir[128], name[64];
    rows_ctx c = {(size_t)-1};
    bike_out *out = open_out(parent, dir, sizeof(dir));
    bike_err err;
    size_t a, b;

    (void)state;
    for (a = 0; a < sizeof(N) / sizeof(N[0]); a++) {
        for (b = 0; b < sizeof(T) / sizeof(T[0]); b++) {
            (void)snprintf(name, sizeof(name), "t_%zu_%zu.csv", N[a], T[b]);
            assert_int_equal(bike_out_rows(out, name, header, N[a], row, &c,
                                           T[b], &err),
                             BIKE_OK);
        }
    }
    assert_int_equal(bike_out_commit(out, &err), BIKE_OK);
    for (a = 0; a < sizeof(N) / sizeof(N[0]); a++) {
        char *want = expected(header, N[a]);
        for (b = 0; b < sizeof(T) / sizeof(T[0]); b++) {
            char *got;
            (void)snprintf(name, sizeof(name), "t_%zu_%zu.csv", N[a], T[b]);
            got = slurp(dir, name);
            assert_string_equal(got, want);
            free(got);
        }
        free(want);
    }
    remove_tree(dir, parent);
}

/* Started, then another file written while its rows are formatted, then
 * joined: both files whole. */
static void test_background(void **state)
{
    static const char header[] = "i,value,name\n";
    char parent[64], dir[128];
    rows_ctx c = {(size_t)-1};
    bike_out *out = open_out(parent, dir, sizeof(dir));
    bike_out_table *t;
    bike_err err, serr;
    char *want, *got;

    (void)state;
    assert_int_equal(bike_out_rows_start(out, "big.csv", header, 50000, row,
                                         &c, 2, &t, &err),
                     BIKE_OK);
    assert_int_equal(bike_out_write(out, "other.txt", "meanwhile\n", &serr),
                     BIKE_OK);
    assert_int_equal(bike_out_rows_join(t, BIKE_OK, &serr, &err), BIKE_OK);
    assert_int_equal(bike_out_commit(out, &err), BIKE_OK);
    want = expected(header, 50000);
    got = slurp(dir, "big.csv");
    assert_string_equal(got, want);
    free(got);
    free(want);
    got = slurp(dir, "other.txt");
    assert_string_equal(got, "meanwhile\n");
    free(got);
    remove_tree(dir, parent);
}

/* A row that fails: an error naming the file, on one thread or several;
 * the caller's failure meanwhile is reported when the table is fine, the
 * table's first when both fail. */
static void test_failures(void **state)
{
    char parent[64], dir[128];
    rows_ctx c = {7000};
    bike_out *out = open_out(parent, dir, sizeof(dir));
    bike_out_table *t;
    bike_err err, serr;
    size_t threads;

    (void)state;
    for (threads = 1; threads <= 3; threads++) {
        char name[32];
        (void)snprintf(name, sizeof(name), "fail_%zu.csv", threads);
        err.msg[0] = '\0';
        assert_int_not_equal(bike_out_rows(out, name, NULL, 10000, row, &c,
                                           threads, &err),
                             BIKE_OK);
        assert_non_null(strstr(err.msg, name));
    }
    c.fail_at = (size_t)-1;
    assert_int_equal(bike_out_rows_start(out, "ok.csv", NULL, 10000, row, &c,
                                         2, &t, &err),
                     BIKE_OK);
    (void)bike_err_set(&serr, BIKE_EIO, "the figure failed");
    assert_int_equal(bike_out_rows_join(t, BIKE_EIO, &serr, &err), BIKE_EIO);
    assert_string_equal(err.msg, "the figure failed");
    c.fail_at = 9000;
    assert_int_equal(bike_out_rows_start(out, "bad.csv", NULL, 10000, row,
                                         &c, 2, &t, &err),
                     BIKE_OK);
    assert_int_not_equal(bike_out_rows_join(t, BIKE_EIO, &serr, &err),
                         BIKE_OK);
    assert_non_null(strstr(err.msg, "bad.csv"));
    bike_out_abort(out);
    remove_tree(dir, parent);
}

int main(void)
{
    const struct CMUnitTest tests[] = {
        cmocka_unit_test(test_line_nums),
        cmocka_unit_test(test_same_bytes),
        cmocka_unit_test(test_background),
        cmocka_unit_test(test_failures),
    };

    return cmocka_run_group_tests(tests, NULL, NULL);
}
