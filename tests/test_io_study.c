/* test_io_study.c: strict loading of study configs (bike_io_study.h):
 * what a good config holds, every rule with the key it names, the levels
 * of a front as searches, and the memory estimate.  Configs are parsed as
 * if they were designs/studies/test.json, so that "../benchmark.json" and
 * "../searches/lowspeed.json" are the repository's files. */
#include "bike_test.h"

#include "bike_io_search.h"
#include "bike_io_study.h"
#include "bike_params.h"

#include <float.h>
#include <glob.h>
#include <stdlib.h>
#include <string.h>

static const char *const PATH = "designs/studies/test.json";

static int parse(const char *text, bike_study_file *f, bike_err *err)
{
    return bike_io_parse_study(text, strlen(text), PATH, f, err);
}

/* A config with one of each: the values as given, the defaults, and the
 * goal found where it lives. */
static void test_good(void **state)
{
    bike_study_file *f = malloc(sizeof(*f));
    bike_err err;
    const bike_study_front *fr;

    (void)state;
    assert_non_null(f);
    assert_int_equal(
        parse("{\"name\": \"t1\", \"base\": \"../benchmark.json\", "
              "\"threads\": 3, \"seed\": 7, "
              "\"sweeps\": [{\"variable\": \"c\", \"range\": [0.0, 0.2], "
              "\"points\": 41, \"vmax\": 12.5}], "
              "\"maps\": [{\"name\": \"m\", \"x\": {\"variable\": \"kF\", "
              "\"range\": [0.6, 0.9], \"points\": 7}, \"y\": {\"variable\": "
              "\"lambda\", \"range\": [0.2, 0.4]}}], "
              "\"fronts\": [{\"search\": \"../searches/lowspeed.json\", "
              "\"goal\": \"cruise_speed\", \"range\": [4, 8], \"points\": 5, "
              "\"optimizer\": {\"starts\": 2, \"max_evals\": 500}}, "
              "{\"name\": \"load\", \"search\": "
              "\"../searches/lowspeed.json\", \"goal\": \"mH\", \"bound\": "
              "\"lower\", \"range\": [2, 12]}, "
              "{\"name\": \"mass\", \"search\": "
              "\"../searches/lowspeed.json\", \"goal\": \"total_mass\", "
              "\"bound\": \"upper\", \"range\": [95, 105], \"points\": 3}]}",
              f, &err),
        BIKE_OK);
    assert_string_equal(f->name, "t1");
    assert_int_equal(f->threads, 3);
    assert_int_equal(f->has_seed, 1);
    assert_int_equal(f->seed, 7);
    assert_int_equal(f->has_base, 1);
    assert_close(f->base.p.w, 1.02, 0.0, 0.0); /* Meijaard 2007, Table 1 */
    assert_int_equal(f->nsweeps, 1);
    assert_string_equal(f->sweep[0].name, "c"); /* default: the variable */
    assert_int_equal(f->sweep[0].x.points, 41);
    assert_close(f->sweep[0].vmax, 12.5, 0.0, 0.0);
    assert_int_equal(f->nmaps, 1);
    assert_int_equal(f->map[0].x.var.quant, BIKE_QUANT_KF);
    assert_int_equal(f->map[0].y.points, 101); /* the default */
    assert_close(f->map[0].vmax, BIKE_STUDY_VMAX, 0.0, 0.0);
    assert_int_equal(f->nfronts, 3);
    fr = &f->front[0];
    assert_string_equal(fr->name, "cruise_speed");
    assert_int_equal(fr->kind, BIKE_GOAL_PARAM);
    assert_int_equal(fr->constraint, 0);
    assert_int_equal(fr->better, 1);
    assert_int_equal(fr->search.cfg.starts, 2);
    assert_int_equal(fr->search.cfg.max_evals, 500);
    assert_int_equal(fr->search.cfg.seed, 7); /* the study's seed */
    assert_int_equal(fr->search.cfg.nvars, 14);
    fr = &f->front[1];
    assert_int_equal(fr->kind, BIKE_GOAL_VARIABLE);
    assert_string_equal(fr->search.cfg.var[fr->var].name, "mH");
    assert_int_equal(fr->bound, 0);
    assert_int_equal(fr->better, 1);
    assert_int_equal(fr->points, 10); /* the default */
    assert_int_equal(fr->search.cfg.starts, 8); /* the search's own */
    fr = &f->front[2];
    assert_int_equal(fr->kind, BIKE_GOAL_PARAM);
    assert_int_equal(fr->constraint, 1);
    assert_int_equal(fr->bound, 1);
    assert_int_equal(fr->better, -1); /* an upper bound: lower is harder */
    free(f);
}

/* Grid values run from lo to hi exactly; levels likewise. */
static void test_grid_values(void **state)
{
    bike_study_grid g;
    bike_study_front f;
    size_t i;

    (void)state;
    memset(&g, 0, sizeof(g));
    g.var.lo = 0.1;
    g.var.hi = 0.7;
    g.points = 7;
    for (i = 0; i < g.points; i++) {
        assert_close(bike_io_study_grid_value(&g, i), 0.1 + 0.1 * (double)i,
                     1e-15, 0.0);
    }
    assert_true(bike_io_study_grid_value(&g, 6) == 0.7);
    assert_true(bike_io_study_grid_value(&g, 0) == 0.1);
    memset(&f, 0, sizeof(f));
    f.lo = 3.0;
    f.hi = 12.5;
    f.points = 20;
    assert_close(bike_io_study_front_level(&f, 7), 6.5, 1e-15, 0.0);
    assert_true(bike_io_study_front_level(&f, 19) == 12.5);
}

/* Holding a goal at a level: a number parameter is set; a range sets its
 * bound and keeps the other end (given) or opens it (not given); a
 * variable's bound moves. */
static void test_front_config(void **state)
{
    bike_study_file *f = malloc(sizeof(*f));
    bike_search_config *c = malloc(sizeof(*c));
    bike_err err;

    (void)state;
    assert_non_null(f);
    assert_non_null(c);
    assert_int_equal(
        parse("{\"fronts\": [{\"search\": \"../searches/lowspeed.json\", "
              "\"goal\": \"cruise_speed\", \"range\": [4, 8]}, "
              "{\"name\": \"o\", \"search\": \"../searches/lowspeed.json\", "
              "\"goal\": \"fork_offset\", \"bound\": \"lower\", "
              "\"range\": [0.0, 0.05]}, "
              "{\"name\": \"m\", \"search\": \"../searches/lowspeed.json\", "
              "\"goal\": \"total_mass\", \"bound\": \"upper\", "
              "\"range\": [95, 105]}, "
              "{\"name\": \"t\", \"search\": \"../searches/lowspeed.json\", "
              "\"goal\": \"c\", \"bound\": \"upper\", "
              "\"range\": [0.04, 0.09]}]}",
              f, &err),
        BIKE_OK);
    assert_int_equal(bike_io_study_front_config(&f->front[0], 7.25, c, &err),
                     BIKE_OK);
    assert_close(c->cruise_speed, 7.25, 0.0, 0.0);
    assert_int_equal(bike_io_study_front_config(&f->front[1], 0.03, c, &err),
                     BIKE_OK);
    assert_int_equal(c->has_offset, 1);
    assert_close(c->offset_lo, 0.03, 0.0, 0.0);
    assert_true(c->offset_hi == DBL_MAX); /* not in lowspeed.json: open */
    assert_int_equal(bike_io_study_front_config(&f->front[2], 99.5, c, &err),
                     BIKE_OK);
    assert_int_equal(c->has_total_mass, 1);
    assert_close(c->total_mass_lo, 0.0, 0.0, 0.0); /* the rule's minimum */
    assert_close(c->total_mass_hi, 99.5, 0.0, 0.0);
    assert_int_equal(bike_io_study_front_config(&f->front[3], 0.07, c, &err),
                     BIKE_OK);
    assert_close(c->var[f->front[3].var].hi, 0.07, 0.0, 0.0);
    assert_close(c->var[f->front[3].var].lo, 0.03, 0.0, 0.0); /* kept */
    /* Below the variable's lower bound: refused with the reason. */
    assert_int_equal(bike_io_study_front_config(&f->front[3], 0.01, c, &err),
                     BIKE_EINVAL);
    assert_non_null(strstr(err.msg, "beyond its lower bound"));
    free(c);
    free(f);
}

/* Every rule names the file and the key. */
static void test_errors(void **state)
{
    static const struct {
        const char *text, *want;
    } bad[] = {
        {"[]", "must be a JSON object"},
        {"{\"base\": \"../benchmark.json\", \"sweep\": []}",
         "\"sweep\": unknown key"},
        {"{\"base\": \"../benchmark.json\", \"sweeps\": [{\"variable\": "
         "\"c\", \"range\": [0, 0.1], \"points\": 5}], \"sweeps\": []}",
         "\"sweeps\": duplicate key"},
        {"{\"base\": \"../benchmark.json\", \"sweeps\": [{\"range\": [0, "
         "0.1]}]}",
         "\"sweeps[0].variable\": missing key"},
        {"{\"base\": \"../benchmark.json\", \"sweeps\": [{\"variable\": "
         "\"c\"}]}",
         "\"sweeps[0].range\": missing key"},
        {"{\"base\": \"../benchmark.json\", \"sweeps\": [{\"variable\": "
         "\"c\", \"range\": [0, 0.1], \"vmax\": 0}]}",
         "\"sweeps[0].vmax\": must be a number from 1e-09 to 200"},
        {"{\"base\": \"../benchmark.json\", \"sweeps\": [{\"variable\": "
         "\"c\", \"range\": [0, \"x\"]}]}",
         "\"sweeps[0].range\": must be [lower, upper]"},
        {"{\"base\": \"../benchmark.json\", \"maps\": [{\"x\": {\"variable\": "
         "\"c\", \"range\": [0, 0.1]}}]}",
         "\"maps[0].y\": missing key"},
        {"{\"base\": \"../benchmark.json\", \"maps\": [{\"x\": {\"variable\": "
         "\"c\", \"range\": [0, 0.1], \"step\": 1}, \"y\": {}}]}",
         "\"maps[0].x.step\": unknown key"},
        {"{\"base\": \"../no_such.json\", \"sweeps\": []}", "\"base\":"},
        {"{\"base\": \"../benchmark.json\", \"threads\": 0, \"sweeps\": "
         "[{\"variable\": \"c\", \"range\": [0, 0.1]}]}",
         "\"threads\": must be a whole number from 1 to 64"},
        {"{\"base\": \"../benchmark.json\", \"seed\": 1.5, \"sweeps\": "
         "[{\"variable\": \"c\", \"range\": [0, 0.1]}]}",
         "\"seed\": must be a whole number"},
        {"{\"name\": \".x\", \"base\": \"../benchmark.json\"}",
         "\"name\": must be a name"},
        {"{\"fronts\": [{\"goal\": \"cruise_speed\", \"range\": [4, 8]}]}",
         "\"fronts[0].search\": missing key"},
        {"{\"fronts\": [{\"search\": \"../searches/lowspeed.json\", "
         "\"range\": [4, 8]}]}",
         "\"fronts[0].goal\": missing key"},
        {"{\"fronts\": [{\"search\": \"../searches/lowspeed.json\", "
         "\"goal\": \"cruise_speed\"}]}",
         "\"fronts[0].range\": missing key"},
        {"{\"fronts\": [{\"search\": \"../searches/lowspeed.json\", "
         "\"goal\": \"cruise_speed\", \"bound\": \"upper\", \"range\": [4, "
         "8]}]}",
         "\"fronts[0].bound\": cruise_speed is a number, not a range"},
        {"{\"fronts\": [{\"search\": \"../searches/lowspeed.json\", "
         "\"goal\": \"mH\", \"bound\": \"up\", \"range\": [4, 8]}]}",
         "\"fronts[0].bound\": must be \"lower\" or \"upper\""},
        {"{\"fronts\": [{\"search\": \"../searches/lowspeed.json\", "
         "\"goal\": \"cruise_speed\", \"better\": \"more\", \"range\": [4, "
         "8]}]}",
         "\"fronts[0].better\": must be \"higher\" or \"lower\""},
        {"{\"fronts\": [{\"search\": \"../searches/lowspeed.json\", "
         "\"goal\": \"mH\", \"bound\": \"lower\", \"range\": [4, 30]}]}",
         "\"fronts[0].range\": level 30 puts the lower bound of mH beyond"},
        {"{\"fronts\": [{\"search\": \"../searches/lowspeed.json\", "
         "\"goal\": \"cruise_speed\", \"range\": [4, 8], \"optimizer\": "
         "{\"threads\": 2}}]}",
         "\"fronts[0].optimizer.threads\": unknown key"},
        {"{\"fronts\": [{\"search\": \"../searches/lowspeed.json\", "
         "\"goal\": \"cruise_speed\", \"range\": [4, 8], \"optimizer\": "
         "{\"starts\": 0}}]}",
         "\"fronts[0].optimizer.starts\": must be a whole number from 1"},
        {"{\"fronts\": [{\"search\": \"../searches/lowspeed.json\", "
         "\"goal\": \"cruise_speed\", \"range\": [4, 8]}, {\"search\": "
         "\"../searches/lowspeed.json\", \"goal\": \"cruise_speed\", "
         "\"range\": [4, 9]}]}",
         "\"fronts[1].name\": duplicate name \"cruise_speed\""},
        {"{\"base\": \"../benchmark.json\", \"sweeps\": [{\"variable\": "
         "\"w\", \"range\": [0.5, 1.0], \"points\": 3000000}]}",
         "\"sweeps[0].points\": 3000000 points need about"},
    };
    bike_study_file *f = malloc(sizeof(*f));
    bike_err err;
    size_t i;

    (void)state;
    assert_non_null(f);
    for (i = 0; i < sizeof(bad) / sizeof(bad[0]); i++) {
        int st = parse(bad[i].text, f, &err);
        if ((st != BIKE_EINVAL) || (strstr(err.msg, bad[i].want) == NULL) ||
            (strncmp(err.msg, PATH, strlen(PATH)) != 0)) {
            print_error("case %zu: status %d, message '%s', want '%s'\n", i,
                        st, err.msg, bad[i].want);
            fail();
        }
    }
    free(f);
}

/* A study config's errors carry the key path as the config writes it and
 * its line (the one strict reader's); the memory rule names its key. */
static void test_error_fields(void **state)
{
    bike_study_file *f = malloc(sizeof(*f));
    bike_err err;

    (void)state;
    assert_non_null(f);
    assert_int_equal(parse("{\"base\": \"../benchmark.json\",\n"
                           " \"maps\": [{\"x\": {\"variable\": \"c\",\n"
                           "   \"range\": [0.1, 0]}, \"y\": {}}]}",
                           f, &err),
                     BIKE_EINVAL);
    assert_int_equal(err.kind, BIKE_ERR_KEY);
    assert_string_equal(err.key, "maps[0].x.range");
    assert_int_equal(err.line, 3);
    assert_int_equal(err.column, 4);
    assert_non_null(strstr(err.msg, "line 3: \"maps[0].x.range\": "
                                    "reversed bounds"));
    assert_int_equal(parse("{\"base\": \"../benchmark.json\", \"sweeps\": "
                           "[{\"variable\": \"c\", \"range\": [0, 0.1]},\n"
                           "{\"variable\": \"c\", \"range\": [0, 0.2]}]}",
                           f, &err),
                     BIKE_EINVAL);
    assert_string_equal(err.key, "sweeps[1].name"); /* not given: no line */
    assert_int_equal(err.line, 0);
    assert_int_equal(parse("{\"base\": \"../benchmark.json\", \"sweeps\": "
                           "[{\"variable\": \"w\", \"range\": [0.5, 1.0], "
                           "\"points\": 3000000}]}",
                           f, &err),
                     BIKE_EINVAL);
    assert_string_equal(err.key, "sweeps[0].points");
    assert_string_equal(err.file, PATH);
    free(f);
}

/* The memory estimate: points times the record sizes, plus the histories
 * and screens of the searches that run at once (2 threads: 2 searches of
 * 8 starts x (2000 + 64) doubles and a screen of 4096 points of 16 bytes
 * for lowspeed.json's budget). */
static void test_memory(void **state)
{
    bike_study_file *f = malloc(sizeof(*f));
    bike_err err;
    double b, hist = 8.0 * (2000.0 + 64.0) * 8.0 + 4096.0 * 16.0;

    (void)state;
    assert_non_null(f);
    assert_int_equal(
        parse("{\"base\": \"../benchmark.json\", \"sweeps\": [{\"variable\": "
              "\"c\", \"range\": [0, 0.1], \"points\": 100}], \"maps\": "
              "[{\"x\": {\"variable\": \"c\", \"range\": [0, 0.1], "
              "\"points\": 30}, \"y\": {\"variable\": \"w\", \"range\": [1, "
              "1.1], \"points\": 20}}], \"fronts\": [{\"search\": "
              "\"../searches/lowspeed.json\", \"goal\": \"cruise_speed\", "
              "\"range\": [4, 8], \"points\": 5}]}",
              f, &err),
        BIKE_OK);
    assert_int_equal(bike_io_study_memory(f, PATH, 2, &b, &err), BIKE_OK);
    assert_close(b,
                 100.0 * BIKE_STUDY_SWEEP_POINT_BYTES +
                     600.0 * BIKE_STUDY_MAP_POINT_BYTES +
                     5.0 * BIKE_STUDY_FRONT_POINT_BYTES + 2.0 * hist,
                 1e-15, 0.0);
    /* 64 threads at once: 5 searches (one per point), not 64. */
    assert_int_equal(bike_io_study_memory(f, PATH, 64, &b, &err), BIKE_OK);
    assert_close(b,
                 100.0 * BIKE_STUDY_SWEEP_POINT_BYTES +
                     600.0 * BIKE_STUDY_MAP_POINT_BYTES +
                     5.0 * BIKE_STUDY_FRONT_POINT_BYTES + 5.0 * hist,
                 1e-15, 0.0);
    f->map[0].x.points = 200000;
    f->map[0].y.points = 100000;
    assert_int_equal(bike_io_study_memory(f, PATH, 2, &b, &err),
                     BIKE_EINVAL);
    assert_non_null(strstr(err.msg, "\"maps[0]\": the grid of 200000 x "
                                    "100000 points needs about"));
    assert_non_null(strstr(err.msg, "limit 1 GiB"));
    free(f);
}

/* Every study and search config the project ships loads (a config of
 * designs/ that its own reader refuses breaks make run: the handling
 * front's description once grew past 511 bytes).  The list is the
 * folders' (glob), so a new config is checked without naming it here. */
static void test_shipped_configs(void **state)
{
    static const char *const PATTERN[] = {
        "designs/studies/*.json", "designs/studies/*/*.json",
        "designs/searches/*.json"};
    size_t k, i, n = 0;

    (void)state;
    for (k = 0; k < sizeof(PATTERN) / sizeof(PATTERN[0]); k++) {
        glob_t g;
        if (glob(PATTERN[k], 0, NULL, &g) != 0) {
            continue;
        }
        for (i = 0; i < g.gl_pathc; i++) {
            const char *path = g.gl_pathv[i];
            bike_err err;
            int st;
            /* A study config or a search config: either reader. */
            bike_err err2;
            bike_study_file *f = malloc(sizeof(*f));
            bike_search_file *sf = malloc(sizeof(*sf));
            assert_non_null(f);
            assert_non_null(sf);
            st = bike_io_load_study(path, f, &err);
            if (st != BIKE_OK) {
                st = bike_io_load_search(path, sf, &err2);
                if (st != BIKE_OK) {
                    print_error("as a search config: %s\n", err2.msg);
                }
            }
            free(f);
            free(sf);
            if (st != BIKE_OK) {
                print_error("as a study config: %s\n", err.msg);
                fail();
            }
            n++;
        }
        globfree(&g);
    }
    print_message("%zu shipped configs load\n", n);
    assert_true(n >= 10);
}

int main(void)
{
    const struct CMUnitTest tests[] = {
        cmocka_unit_test(test_good),
        cmocka_unit_test(test_grid_values),
        cmocka_unit_test(test_front_config),
        cmocka_unit_test(test_errors),
        cmocka_unit_test(test_error_fields),
        cmocka_unit_test(test_memory),
        cmocka_unit_test(test_shipped_configs),
    };
    return cmocka_run_group_tests(tests, NULL, NULL);
}
