/* test_io_rider.c: a design's "rider" and "fit" objects (src/io/
 * io_rider.c): read strictly, written back unchanged, the bicycle without
 * its rider recovered (with its uncertainty and correlations), the status
 * rule of a design without "rider".
 *
 * Inputs: BicycleParameters' Browser raw measurements and Jason's rider
 * files (tests/data/bp/, tests/data/riders/, BSD). */
#include "bike_test.h"

#include <stdlib.h>
#include <string.h>

#include "bike_io.h"
#include "bike_io_bp.h"
#include "bike_io_yeadon.h"
#include "bike_params.h"
#include "bike_rider.h"

#define BROWSER "tests/data/bp/bicycles/Browser/RawData/BrowserMeasured.txt"
#define JASON "tests/data/riders/Jason/RawData/JasonYeadonMeas.txt"
#define JASON_CFG "tests/data/riders/Jason/RawData/JasonBrowserYeadonCFG.txt"
#define N_OF(a) (sizeof(a) / sizeof((a)[0]))

/* The bicycle alone (as import writes it) and with Jason (import
 * --rider), and the placement. */
typedef struct pair {
    bike_io_rider rr;
    bike_design bare, ridden;
} pair;

static pair *make_pair(void)
{
    pair *p = calloc(1, sizeof(*p));
    const bike_io_bp_result *b;
    bike_err err;
    size_t k;

    assert_non_null(p);
    if (bike_io_rider_load(BROWSER, JASON, JASON_CFG, NULL, NULL, &p->rr,
                           &err) != BIKE_OK) {
        print_error("%s (run the tests from the repository root)\n",
                    err.msg);
        fail();
    }
    b = &p->rr.bike;
    p->bare.p = b->p;
    (void)snprintf(p->bare.name, sizeof(p->bare.name), "browser");
    p->bare.measured = 1;
    p->bare.has_uncertainty = 1;
    for (k = 0; k < BIKE_NPARAMS; k++) {
        p->bare.sigma[k] = b->sigma[k];
        p->bare.has_sigma[k] = b->has_sigma[k];
    }
    p->bare.has_correlation = b->has_corr;
    memcpy(p->bare.corr, b->corr, sizeof(p->bare.corr));
    p->bare.has_fit = 1;
    p->bare.fit = b->fit;
    bike_io_design_rider_from(&p->bare, &p->rr.rider, "Jason", JASON,
                              JASON_CFG);
    assert_int_equal(bike_io_design_swap_rider(&p->bare, &p->ridden, &err),
                     BIKE_OK);
    return p;
}

/* The ridden design's 26 parameters are bike_rider_combine's (the path
 * test_rider.c checks against add_rider) to rounding. */
static void test_combination(void **state)
{
    pair *p = make_pair();
    size_t k;

    (void)state;
    assert_int_equal(p->ridden.rider.kind, BIKE_DESIGN_RIDER_IN);
    assert_int_equal(bike_io_rider_status(&p->ridden), BIKE_RIDER_RIDDEN);
    for (k = 0; k < BIKE_NPARAMS; k++) {
        assert_close(bike_params_get(&p->ridden.p, k),
                     bike_params_get(&p->rr.combined, k), 1e-14, 1e-15);
    }
    free(p);
}

/* Written, read and written again: the same text, the same design. */
static void test_round_trip(void **state)
{
    pair *p = make_pair();
    bike_design *b = malloc(sizeof(*b));
    char *t1, *t2;
    bike_err err;

    (void)state;
    assert_non_null(b);
    t1 = bike_io_design_json(&p->ridden);
    assert_non_null(t1);
    assert_non_null(strstr(t1, "\"rider\": {\n    \"included\": true"));
    assert_non_null(strstr(t1, "\"fit\": {\"hbb\": 0.295"));
    /* Jason's height, ankles to the crown: Lj5L + Ls5L + Ls8L of
     * JasonYeadonMeas.txt, the legs' averaged (Lj5L 88.1 and Lk5L 87.5 cm: 87.8)
     * + 54.5 + 30.8 cm. */
    assert_int_equal(p->ridden.rider.has_height, 1);
    assert_close(p->ridden.rider.height, 0.878 + 0.545 + 0.308, 1e-15, 0.0);
    assert_non_null(strstr(t1, "\"height\": 1.73"));
    if (bike_io_parse_design(t1, strlen(t1), "r.json", b, &err) !=
        BIKE_OK) {
        print_error("%s\n", err.msg);
        fail();
    }
    assert_memory_equal(&b->rider, &p->ridden.rider, sizeof(b->rider));
    assert_memory_equal(&b->fit, &p->ridden.fit, sizeof(b->fit));
    assert_memory_equal(&b->p, &p->ridden.p, sizeof(b->p));
    assert_int_equal(b->has_fit, 1);
    t2 = bike_io_design_json(b);
    assert_non_null(t2);
    assert_string_equal(t1, t2);
    free(t1);
    free(t2);
    free(b);
    free(p);
}

/* Taking the rider out gives the bicycle back: its parameters to 1e-13,
 * its standard deviations and correlations to 1e-9 (the first-order map
 * and its inverse). */
static void test_riderless_recovered(void **state)
{
    pair *p = make_pair();
    bike_design *back = malloc(sizeof(*back));
    bike_err err;
    size_t i, j;

    (void)state;
    assert_non_null(back);
    assert_int_equal(bike_io_design_swap_rider(&p->ridden, back, &err),
                     BIKE_OK);
    assert_int_equal(back->rider.kind, BIKE_DESIGN_RIDER_APART);
    assert_int_equal(bike_io_rider_status(back), BIKE_RIDER_SEPARATE);
    for (i = 0; i < BIKE_NPARAMS; i++) {
        assert_close(bike_params_get(&back->p, i),
                     bike_params_get(&p->bare.p, i), 1e-13, 1e-15);
        assert_close(back->sigma[i], p->bare.sigma[i], 1e-9, 1e-15);
        for (j = 0; j < BIKE_NPARAMS; j++) {
            assert_close(back->corr[i][j], p->bare.corr[i][j], 0.0, 1e-9);
        }
    }
    /* The combination's rear frame is heavier by the rider and its mass
     * centre's sigma follows the bicycle's mB (Browser: 0.02 kg). */
    assert_close(p->ridden.p.mB, p->bare.p.mB + 83.5, 1e-12, 0.0);
    assert_close(p->ridden.sigma[7], p->bare.sigma[7], 1e-12, 0.0);
    free(back);
    free(p);
}

/* A design without "rider": the rule on mB. */
static void test_status_rule(void **state)
{
    bike_design d;

    (void)state;
    memset(&d, 0, sizeof(d));
    bike_params_benchmark(&d.p);
    assert_int_equal(bike_io_rider_status(&d), BIKE_RIDER_LUMPED_RULE);
    d.p.mB = BIKE_RIDER_LUMPED_MB;
    assert_int_equal(bike_io_rider_status(&d), BIKE_RIDER_LUMPED_RULE);
    bike_params_tms(&d.p);
    assert_int_equal(bike_io_rider_status(&d), BIKE_RIDER_NONE_RULE);
    d.rider.kind = BIKE_DESIGN_RIDER_LUMPED;
    assert_int_equal(bike_io_rider_status(&d), BIKE_RIDER_LUMPED);
}

/* The benchmark with a rider object added before its first key. */
static char *with_rider(const char *obj)
{
    static const char BENCH[] =
        "\"w\": 1.02, \"c\": 0.08, \"lambda\": 0.31415926535897931, "
        "\"g\": 9.81, \"rR\": 0.3, \"rF\": 0.35, \"mR\": 2, \"mB\": 85, "
        "\"mH\": 4, \"mF\": 3, \"xB\": 0.3, \"zB\": -0.9, \"xH\": 0.9, "
        "\"zH\": -0.7, \"IRxx\": 0.0603, \"IRyy\": 0.12, \"IBxx\": 9.2, "
        "\"IByy\": 11, \"IBzz\": 2.8, \"IBxz\": 2.4, \"IHxx\": 0.05892, "
        "\"IHyy\": 0.06, \"IHzz\": 0.00708, \"IHxz\": -0.00756, "
        "\"IFxx\": 0.1405, \"IFyy\": 0.28}";
    size_t n = strlen(obj) + sizeof(BENCH) + 8;
    char *s = malloc(n);

    assert_non_null(s);
    (void)snprintf(s, n, "{%s, %s", obj, BENCH);
    return s;
}

/* A rider of the benchmark's B: 72 kg of its 85, an inertia that leaves
 * the rest (13 kg) a rigid body too. */
#define RIDER72                                                           \
    "\"mass\": 72, \"mass_centre\": [0.3, 0, -1.0], \"inertia\": "      \
    "{\"xx\": 3, \"yy\": 3.7, \"zz\": 1, \"xz\": 1.5}"

/* Every rule of the objects is an error naming the key (and the file). */
static void test_strict(void **state)
{
    static const struct {
        const char *obj, *want1, *want2;
    } CASES[] = {
        {"\"rider\": {\"name\": \"x\"}", "\"included\"", "missing key"},
        {"\"rider\": {\"included\": 1}", "\"included\"",
         "true, false or \"lumped\""},
        {"\"rider\": {\"included\": true, \"colour\": 1}", "\"colour\"",
         "unknown key"},
        {"\"rider\": {\"included\": \"lumped\", \"mass\": 72}", "\"mass\"",
         "lumped"},
        {"\"rider\": {\"included\": true}", "\"mass\"", "missing key"},
        {"\"rider\": {\"included\": true, \"mass\": 0, \"mass_centre\": "
         "[0, 0, -1], \"inertia\": {\"xx\": 1, \"yy\": 1, \"zz\": 1, "
         "\"xz\": 0}}",
         "\"mass\"", "> 0"},
        {"\"rider\": {\"included\": true, \"mass\": 72, \"mass_centre\": "
         "[0, -1], \"inertia\": {\"xx\": 1, \"yy\": 1, \"zz\": 1, "
         "\"xz\": 0}}",
         "\"mass_centre\"", "[x, y, z]"},
        {"\"rider\": {\"included\": true, \"mass\": 72, \"mass_centre\": "
         "[0, 0.1, -1], \"inertia\": {\"xx\": 1, \"yy\": 1, \"zz\": 1, "
         "\"xz\": 0}}",
         "\"mass_centre\"", "plane of symmetry"},
        {"\"rider\": {\"included\": true, \"mass\": 72, \"mass_centre\": "
         "[0, 0, -1], \"inertia\": [[1, 0, 0.5], [0, 1, 0], [0.4, 0, 1]]}",
         "\"inertia\"", "symmetric"},
        {"\"rider\": {\"included\": true, \"mass\": 72, \"mass_centre\": "
         "[0, 0, -1], \"inertia\": [[1, 0.2, 0], [0.2, 1, 0], [0, 0, 1]]}",
         "\"inertia\"", "xy and yz"},
        {"\"rider\": {\"included\": true, \"mass\": 72, \"mass_centre\": "
         "[0, 0, -1], \"inertia\": {\"xx\": 1, \"yy\": 5, \"zz\": 1, "
         "\"xz\": 0}}",
         "\"inertia\"", "triangle inequality"},
        {"\"rider\": {\"included\": true, \"mass\": 72, \"mass_centre\": "
         "[0, 0, -1], \"inertia\": {\"xx\": 1, \"yy\": 1, \"zz\": 1}}",
         "\"xz\"", "missing key"},
        {"\"rider\": {\"included\": true, \"rule\": \"yeadon\", " RIDER72
         "}",
         "\"rule\"", "\"exact\" or \"package\""},
        {"\"rider\": {\"included\": true, \"posture\": {\"somersault\": "
         "0.1}, " RIDER72 "}",
         "\"posture\"", "missing key"},
        {"\"rider\": {\"included\": true, \"upper_body\": {\"mass\": 80, "
         "\"mass_centre\": [0.3, 0, -1.2], \"inertia\": {\"xx\": 2, "
         "\"yy\": 2, \"zz\": 1, \"xz\": 0}, \"hinge\": [0, 0, -1]}, " RIDER72
         "}",
         "\"upper_body\"", "lighter than the rider"},
        {"\"rider\": {\"included\": true, \"upper_body\": {\"mass\": 40, "
         "\"mass_centre\": [0.3, 0, -1.2], \"inertia\": {\"xx\": 2, "
         "\"yy\": 2, \"zz\": 1, \"xz\": 0}}, " RIDER72 "}",
         "\"hinge\"", "missing key"},
        /* The bicycle without a rider of 90 kg has no rear frame. */
        {"\"rider\": {\"included\": true, \"mass\": 90, \"mass_centre\": "
         "[0.3, 0, -1.0], \"inertia\": {\"xx\": 7.0, \"yy\": 8.0, \"zz\": "
         "2.0, \"xz\": 1.5}}",
         "\"mass\"", "not lighter than the rear frame"},
        {"\"rider\": {\"included\": true, \"height\": 0, " RIDER72 "}",
         "\"height\"", "> 0"},
        {"\"rider\": {\"included\": true, \"height\": \"tall\", " RIDER72
         "}",
         "\"height\"", "number"},
        {"\"rider\": {\"included\": \"lumped\", \"height\": 1.8}",
         "\"height\"", "lumped"},
        {"\"fit\": {\"hbb\": 0.3}", "\"lcs\"", "missing key"},
        {"\"fit\": {\"hbb\": 0, \"lcs\": 0.46, \"lsp\": 0.24, \"lst\": "
         "0.53, \"lamst\": 1.2, \"whb\": 0.58, \"LhbR\": 0.92, \"LhbF\": "
         "0.89}",
         "\"hbb\"", "> 0"},
    };
    size_t i;

    (void)state;
    for (i = 0; i < N_OF(CASES); i++) {
        char *t = with_rider(CASES[i].obj);
        bike_design d;
        bike_err err;
        memset(&err, 0, sizeof(err));
        assert_int_equal(bike_io_parse_design(t, strlen(t), "x.json", &d,
                                              &err),
                         BIKE_EINVAL);
        if ((strstr(err.msg, "x.json") == NULL) ||
            (strstr(err.msg, CASES[i].want1) == NULL) ||
            (strstr(err.msg, CASES[i].want2) == NULL)) {
            print_error("case %zu: message '%s' lacks '%s' or '%s'\n", i,
                        err.msg, CASES[i].want1, CASES[i].want2);
            fail();
        }
        free(t);
    }
}

/* The benchmark's xx, yy, zz, xz form and "lumped" read and write back
 * as given. */
static void test_short_forms(void **state)
{
    static const char *const OBJ[2] = {
        "\"rider\": {\"included\": true, \"name\": \"rigid 72 kg\", " RIDER72
        "}",
        "\"rider\": {\"included\": \"lumped\", \"source\": \"Meijaard et "
        "al. 2007: B with a rigid rider\"}"};
    size_t i;

    (void)state;
    for (i = 0; i < 2; i++) {
        char *t = with_rider(OBJ[i]), *w1, *w2;
        bike_design a, b;
        bike_err err;
        if (bike_io_parse_design(t, strlen(t), "s.json", &a, &err) !=
            BIKE_OK) {
            print_error("%s\n", err.msg);
            fail();
        }
        w1 = bike_io_design_json(&a);
        assert_non_null(w1);
        assert_int_equal(bike_io_parse_design(w1, strlen(w1), "s.json", &b,
                                              &err),
                         BIKE_OK);
        w2 = bike_io_design_json(&b);
        assert_non_null(w2);
        assert_string_equal(w1, w2);
        if (i == 0) {
            assert_int_equal(a.rider.I_full, 0);
            assert_non_null(strstr(w1, "\"inertia\": {\"xx\": 3, \"yy\": "
                                       "3.7, \"zz\": 1, \"xz\": 1.5}"));
            assert_close(a.rider.mass, 72.0, 0.0, 0.0);
        } else {
            assert_int_equal(bike_io_rider_status(&a), BIKE_RIDER_LUMPED);
            assert_non_null(strstr(w1, "\"included\": \"lumped\""));
        }
        free(t);
        free(w1);
        free(w2);
    }
}

int main(void)
{
    const struct CMUnitTest tests[] = {
        cmocka_unit_test(test_combination),
        cmocka_unit_test(test_round_trip),
        cmocka_unit_test(test_riderless_recovered),
        cmocka_unit_test(test_status_rule),
        cmocka_unit_test(test_strict),
        cmocka_unit_test(test_short_forms),
    };
    return cmocka_run_group_tests(tests, NULL, NULL);
}
