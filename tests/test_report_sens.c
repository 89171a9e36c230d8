/* test_report_sens.c: what `bikedesign sensitivity` writes and says
 * (src/report/report_sens.c): the order by size, the names of the ends,
 * the strongest levers in words (for the analyze report), sensitivity.csv
 * and the figure files.  Numbers come from bike_sens (tested in
 * tests/test_sens.c) and are compared with what the writers print. */
#define _POSIX_C_SOURCE 200809L
#include "bike_test.h"

#include <stdlib.h>
#include <string.h>
#include <unistd.h>

#include "bike_report_sens.h"
#include "bike_sens.h"

static void benchmark(bike_params *p, bike_sens *s)
{
    bike_err err;

    bike_params_benchmark(p);
    assert_int_equal(bike_sens_design(p, 0.0, HUGE_VAL, s, &err), BIKE_OK);
    assert_int_equal(s->n, 2);
}

/* Decreasing |elasticity|, every parameter once. */
static void test_order(void **state)
{
    bike_params p;
    bike_sens s;
    size_t order[BIKE_NPARAMS], seen[BIKE_NPARAMS] = {0}, k, r;

    (void)state;
    benchmark(&p, &s);
    for (k = 0; k < s.n; k++) {
        bike_report_sens_order(&p, &s.end[k], order);
        for (r = 0; r < BIKE_NPARAMS; r++) {
            seen[order[r]]++;
            if (r > 0) {
                assert_true(fabs(bike_sens_elasticity(&s.end[k], &p,
                                                      order[r - 1])) >=
                            fabs(bike_sens_elasticity(&s.end[k], &p,
                                                      order[r])));
            }
        }
    }
    for (r = 0; r < BIKE_NPARAMS; r++) {
        assert_int_equal(seen[r], s.n);
    }
    /* The weave speed's strongest is g (elasticity exactly 1/2), the
     * capsize speed's xH (0.759, test_sens: benchmark). */
    bike_report_sens_order(&p, &s.end[0], order);
    assert_int_equal(order[0], (size_t)bike_params_find("g"));
    bike_report_sens_order(&p, &s.end[1], order);
    assert_int_equal(order[0], (size_t)bike_params_find("xH"));
    /* An undefined derivative (a rear skate's IRyy) comes last. */
    p.rR = 0.0;
    p.IRyy = 0.0;
    {
        bike_err err;
        assert_int_equal(bike_sens_design(&p, 0.0, HUGE_VAL, &s, &err),
                         BIKE_OK);
    }
    bike_report_sens_order(&p, &s.end[0], order);
    assert_int_equal(order[BIKE_NPARAMS - 1],
                     (size_t)bike_params_find("IRyy"));
}

static void test_end_names(void **state)
{
    bike_params p;
    bike_sens s;
    char buf[64];

    (void)state;
    benchmark(&p, &s);
    bike_report_sens_end_name(&s, 0, buf, sizeof(buf));
    assert_string_equal(buf, "weave speed");
    bike_report_sens_end_name(&s, 1, buf, sizeof(buf));
    assert_string_equal(buf, "capsize speed");
    /* A set that ends at the range: the upper end is no capsize speed. */
    {
        bike_err err;
        assert_int_equal(bike_sens_design(&p, 0.0, 5.0, &s, &err), BIKE_OK);
    }
    bike_report_sens_end_name(&s, 1, buf, sizeof(buf));
    assert_string_equal(buf, "upper end of stable interval 1");
}

/* The levers: sorted by |dv| per 1 %, g and zero parameters left out,
 * the strongest equal to the largest |0.01 p dv/dp| computed here, the
 * sentence's number, verb and range effect consistent with dv. */
static void test_levers(void **state)
{
    const bike_param_info *T = bike_params_table();
    bike_params p;
    bike_sens s;
    bike_report_lever l[64];
    double best = 0.0;
    size_t n, k, i, best_k = 0, best_i = 0;

    (void)state;
    benchmark(&p, &s);
    for (k = 0; k < s.n; k++) {
        for (i = 0; i < BIKE_NPARAMS; i++) {
            double dv = 0.01 * bike_params_get(&p, i) * s.end[k].dv[i];
            if ((T[i].kind != BIKE_KIND_ACCEL) && (fabs(dv) > best)) {
                best = fabs(dv);
                best_k = k;
                best_i = i;
            }
        }
    }
    n = bike_report_sens_levers(&p, &s, NULL, 5, l);
    assert_int_equal(n, 5);
    assert_int_equal(l[0].end, best_k);
    assert_int_equal(l[0].param, best_i);
    assert_close(fabs(l[0].dv), best, 1e-15, 0.0);
    assert_string_equal(l[0].text,
                        "1 % more front frame mass centre x (xH) raises the "
                        "capsize speed by about 0.0457 m/s (widens the "
                        "stable range).");
    for (k = 1; k < n; k++) {
        assert_true(fabs(l[k - 1].dv) >= fabs(l[k].dv));
    }
    /* Only the weave speed: all 26 minus g, IByy and IHyy (no effect). */
    n = bike_report_sens_levers(&p, &s, bike_sens_weave(&s), 64, l);
    assert_int_equal(n, BIKE_NPARAMS - 3);
    for (k = 0; k < n; k++) {
        char num[32];
        const char *verb = (l[k].dv > 0.0) ? "raises" : "lowers";
        /* The weave speed is a lower end: raising it narrows the range. */
        const char *eff = (l[k].dv > 0.0) ? "narrows" : "widens";
        assert_int_equal(l[k].end, 0);
        assert_true(l[k].param != (size_t)bike_params_find("g"));
        (void)snprintf(num, sizeof(num), "by about %.3g m/s",
                       fabs(l[k].dv));
        assert_non_null(strstr(l[k].text, num));
        assert_non_null(strstr(l[k].text, verb));
        assert_non_null(strstr(l[k].text, eff));
        assert_non_null(strstr(l[k].text, "the weave speed"));
        assert_close(l[k].dv,
                     0.01 * bike_params_get(&p, l[k].param) *
                         s.end[0].dv[l[k].param],
                     0.0, 0.0);
        if (bike_params_get(&p, l[k].param) < 0.0) {
            assert_true(strncmp(l[k].text, "Moving the ", 11) == 0);
            assert_non_null(strstr(l[k].text, "1 % further from zero"));
        } else {
            assert_true(strncmp(l[k].text, "1 % more ", 9) == 0);
        }
    }
    assert_string_equal(l[0].text,
                        "1 % more front wheel radius (rF) raises the weave "
                        "speed by about 0.0177 m/s (narrows the stable "
                        "range).");
    /* zB = -0.9 m: its sentence. */
    for (k = 0; k < n; k++) {
        if (l[k].param == (size_t)bike_params_find("zB")) {
            break;
        }
    }
    assert_true(k < n);
    assert_string_equal(l[k].text,
                        "Moving the rear frame mass centre z (down) (zB = "
                        "-0.9 m) 1 % further from zero raises the weave "
                        "speed by about 0.00237 m/s (narrows the stable "
                        "range).");
    /* No end with a derivative: no lever. */
    {
        bike_err err;
        assert_int_equal(bike_sens_design(&p, 4.5, 5.0, &s, &err), BIKE_OK);
        assert_int_equal(bike_report_sens_levers(&p, &s, NULL, 5, l), 0);
    }
}

/* sensitivity.csv through a result folder.  The figure is drawn in
 * tests/cli/test_sensitivity.sh (PLplot's font caches would count as
 * leaks in this sanitized unit test); here only its refusal to draw
 * nothing. */
static void test_files(void **state)
{
    char tmpl[] = "/tmp/test_report_sens_XXXXXX", dir[512], path[600];
    bike_params p;
    bike_sens s;
    bike_out *out;
    bike_err err;
    char line[1024];
    FILE *f;
    size_t rows = 0;
    int found = 0;

    (void)state;
    benchmark(&p, &s);
    assert_non_null(mkdtemp(tmpl));
    (void)snprintf(dir, sizeof(dir), "%s/res", tmpl);
    assert_int_equal(bike_out_open(dir, "test", 0, &out, &err), BIKE_OK);
    assert_int_equal(bike_report_sens_csv(out, "sensitivity.csv", &p, &s,
                                          &err),
                     BIKE_OK);
    assert_int_equal(bike_out_commit(out, &err), BIKE_OK);
    (void)snprintf(path, sizeof(path), "%s/sensitivity.csv", dir);
    f = fopen(path, "r");
    assert_non_null(f);
    assert_non_null(fgets(line, sizeof(line), f));
    assert_true(strncmp(line, "end,interval,side,kind,condition,", 33) == 0);
    while (fgets(line, sizeof(line), f) != NULL) {
        rows++;
        if (strncmp(line, "capsize speed,1,upper,capsize,a0,", 33) == 0) {
            char *c = strstr(line, ",ok,c,m,");
            if (c != NULL) {
                /* value, then dv_dp */
                char *q = strchr(c + 8, ',');
                assert_non_null(q);
                assert_close(strtod(q + 1, NULL),
                             s.end[1].dv[bike_params_find("c")], 1e-16, 0.0);
                found = 1;
            }
        }
    }
    assert_int_equal(fclose(f), 0);
    assert_int_equal(rows, 2 * BIKE_NPARAMS);
    assert_true(found);
    assert_int_equal(unlink(path), 0);
    (void)snprintf(path, sizeof(path), "%s/.bikedesign", dir);
    (void)unlink(path);
    assert_int_equal(rmdir(dir), 0);
    assert_int_equal(rmdir(tmpl), 0);

    /* No end with a derivative: no figure, an error. */
    assert_int_equal(bike_sens_design(&p, 4.5, 5.0, &s, &err), BIKE_OK);
    assert_int_equal(bike_report_sens_plot(NULL, "x", "benchmark", &p, &s,
                                           &err),
                     BIKE_EINVAL);
    assert_non_null(strstr(err.msg, "no end"));
}

int main(void)
{
    const struct CMUnitTest tests[] = {
        cmocka_unit_test(test_order),
        cmocka_unit_test(test_end_names),
        cmocka_unit_test(test_levers),
        cmocka_unit_test(test_files),
    };
    return cmocka_run_group_tests(tests, NULL, NULL);
}
