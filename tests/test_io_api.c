/* test_io_api.c: the JSON of the server's API (bike_io_api.h): each
 * request parser's defaults, limits and messages (a known-answer table of
 * bad bodies), the nesting limit at its edge, a design inside a request
 * giving the design loader's own message, and the answers' number arrays
 * reading back exactly (17 significant digits; non-finite as null). */
#include "bike_test.h"

#include "bike_io_api.h"

#include <cjson/cJSON.h>
#include <stdlib.h>
#include <string.h>

/* The benchmark as a design object (Meijaard et al. 2007, Table 1). */
static const char BENCH[] =
    "{\"w\": 1.02, \"c\": 0.08, \"lambda\": 0.31415926535897931, "
    "\"g\": 9.81, \"rR\": 0.3, \"rF\": 0.35, \"mR\": 2, \"mB\": 85, "
    "\"mH\": 4, \"mF\": 3, \"xB\": 0.3, \"zB\": -0.9, \"xH\": 0.9, "
    "\"zH\": -0.7, \"IRxx\": 0.0603, \"IRyy\": 0.12, \"IBxx\": 9.2, "
    "\"IByy\": 11, \"IBzz\": 2.8, \"IBxz\": 2.4, \"IHxx\": 0.05892, "
    "\"IHyy\": 0.06, \"IHzz\": 0.00708, \"IHxz\": -0.00756, "
    "\"IFxx\": 0.1405, \"IFyy\": 0.28}";

/* {"design": BENCH<extra>}, allocated. */
static char *with(const char *extra)
{
    size_t n = strlen(BENCH) + strlen(extra) + 16;
    char *s = malloc(n);
    assert_non_null(s);
    (void)snprintf(s, n, "{\"design\": %s%s}", BENCH, extra);
    return s;
}

static void test_eig_defaults(void **state)
{
    bike_api_eig_req r;
    bike_err err;
    char *b = with(", \"apply\": {\"kF\": 0.7, \"c\": 0.06}");

    (void)state;
    assert_int_equal(bike_api_parse_eig(b, strlen(b), &r, &err), BIKE_OK);
    assert_close(r.from, 0.0, 0, 0);
    assert_close(r.to, 10.0, 0, 0);
    assert_int_equal(r.points, 1001);
    assert_close(r.d.p.lambda, 0.31415926535897931, 0, 0);
    assert_int_equal(r.napply, 2);
    assert_string_equal(r.apply_name[0], "kF");
    assert_close(r.apply_value[1], 0.06, 0, 0);
    free(b);
    /* The longest variable name (15 characters) is kept whole. */
    b = with(", \"apply\": {\"front_load_mass\": 2.5}");
    assert_int_equal(bike_api_parse_eig(b, strlen(b), &r, &err), BIKE_OK);
    assert_string_equal(r.apply_name[0], "front_load_mass");
    assert_close(r.apply_value[0], 2.5, 0, 0);
    free(b);
}

typedef int (*parse_fn)(const char *text, size_t len, void *req,
                        bike_err *err);

static int p_eig(const char *t, size_t n, void *r, bike_err *e)
{
    return bike_api_parse_eig(t, n, r, e);
}
static int p_sim(const char *t, size_t n, void *r, bike_err *e)
{
    return bike_api_parse_sim(t, n, r, e);
}
static int p_gains(const char *t, size_t n, void *r, bike_err *e)
{
    return bike_api_parse_gains(t, n, r, e);
}
static int p_save(const char *t, size_t n, void *r, bike_err *e)
{
    return bike_api_parse_save(t, n, r, e);
}
static int p_search(const char *t, size_t n, void *r, bike_err *e)
{
    int st = bike_api_parse_search(t, n, r, e);
    if (st == BIKE_OK) {
        free(((bike_api_search_req *)r)->config);
    }
    return st;
}

/* Bad bodies: parser, body (a "%s" is replaced by BENCH), the message. */
static const struct {
    parse_fn fn;
    const char *body, *want;
} BAD[] = {
    {p_eig, "", "request: empty body"},
    {p_eig, "[1]", "request: must be a JSON object"},
    {p_eig, "{\"design\": ", "request: not valid JSON (error near byte"},
    {p_eig, "{}", "request: \"design\": missing key"},
    {p_eig, "{\"design\": 1}", "request: \"design\": must be a JSON object"},
    {p_eig, "{\"design\": {\"w\": 1}}", "design: \"c\": missing key"},
    {p_eig, "{\"design\": %s, \"x\": 1}", "request: \"x\": unknown key "
                                          "(known: design, from,"},
    {p_eig, "{\"design\": %s, \"to\": 1, \"to\": 2}",
     "request: \"to\": duplicate key"},
    {p_eig, "{\"design\": %s, \"points\": 1}",
     "request: \"points\": must be a whole number from 2 to 10001"},
    {p_eig, "{\"design\": %s, \"points\": 2.5}", "\"points\": must be a "
                                                 "whole number"},
    {p_eig, "{\"design\": %s, \"to\": 101}",
     "request: \"to\": must be a number from 0 to 100 [m/s]"},
    {p_eig, "{\"design\": %s, \"from\": 4, \"to\": 3}",
     "request: \"to\": must be greater than \"from\""},
    {p_eig, "{\"design\": %s, \"apply\": {\"zz\": 1}}",
     "request: \"apply.zz\": not a parameter or a design quantity"},
    {p_eig, "{\"design\": %s, \"apply\": [1]}",
     "request: \"apply\": must be an object"},
    {p_eig, "{\"design\": %s, \"apply\": {\"c\": \"x\"}}",
     "request: \"apply.c\": must be a finite number"},
    {p_eig, "{\"design\": %s, \"apply\": {\"load_mass\": -1}}",
     "request: \"apply.load_mass\": an added load's mass is at least 0 "
     "kg (got -1)"},
    {p_eig, "{\"design\": %s, \"apply\": {\"front_load_mass\": -1}}",
     "request: \"apply.front_load_mass\": an added load's mass is at "
     "least 0 kg (got -1)"},
    {p_sim, "{\"design\": %s}", "request: \"speed\": missing key"},
    {p_sim, "{\"design\": %s, \"speed\": 2, \"model\": \"whipple\"}",
     "request: \"model\": needs \"linear\" or \"nonlinear\""},
    {p_sim, "{\"design\": %s, \"speed\": 2, \"hold_speed\": true}",
     "request: \"hold_speed\": needs \"model\": \"nonlinear\""},
    {p_sim, "{\"design\": %s, \"speed\": 2, \"model\": \"nonlinear\", "
            "\"hold_speed\": 1}",
     "request: \"hold_speed\": must be true or false"},
    {p_sim, "{\"design\": %s, \"speed\": 2, \"control\": \"yaw\"}",
     "request: \"control\": must be \"none\", \"roll-rate\" or "
     "\"roll-angle\""},
    {p_sim, "{\"design\": %s, \"speed\": 2, \"duration\": 61}",
     "request: \"duration\": must be a number from 0.001 to 60 [s]"},
    {p_sim, "{\"design\": %s, \"speed\": 2, \"duration\": 1, \"step\": 2}",
     "request: \"step\": must not exceed \"duration\""},
    {p_sim, "{\"design\": %s, \"speed\": 2, \"duration\": 60, "
            "\"step\": 0.002}",
     "request: \"step\": duration / step gives more than 20001 rows"},
    {p_sim, "{\"design\": %s, \"speed\": 2, \"x0\": [1, 2, 3]}",
     "request: \"x0\": must be 4 numbers"},
    /* x0: the rule of sim --x0 and of every run (bike_sim_check_x0):
     * finite, each of magnitude below 1e6 rad or rad/s. */
    {p_sim, "{\"design\": %s, \"speed\": 2, \"x0\": [1, 2, 3, 1e6]}",
     "request: \"x0\": its steer rate must be finite and of magnitude "
     "below 1e+06 rad/s (57295780 deg/s)"},
    {p_sim, "{\"design\": %s, \"speed\": 2, \"x0\": [-1e6, 0, 0, 0]}",
     "request: \"x0\": its roll must be finite and of magnitude below "
     "1e+06 rad (57295780 deg)"},
    {p_sim, "{\"design\": %s, \"speed\": 2, \"x0\": [0, 1e400, 0, 0]}",
     "request: \"x0\": its steer must be finite"},
    {p_sim, "{\"design\": %s, \"speed\": 2, \"x0\": [0, \"1\", 0, 0]}",
     "request: \"x0\": must be 4 numbers"},
    {p_gains, "{\"design\": %s, \"speed\": 2, \"feedback\": \"yaw\"}",
     "request: \"feedback\": must be \"roll-rate\" or \"roll-angle\""},
    {p_gains, "{\"design\": %s, \"speed\": 2, \"max_freq\": 0}",
     "request: \"max_freq\": must be a number from 0.001 to 1000"},
    {p_save, "{\"design\": %s}", "request: \"file\": missing key"},
    {p_save, "{\"file\": \"../x.json\", \"design\": %s}",
     "'../x.json': not a valid name"},
    {p_save, "{\"file\": \"x.json\", \"design\": {\"w\": -1}}",
     "x.json: \"c\": missing key"},
    {p_save, "{\"file\": \"x.json\", \"design\": %s, \"overwrite\": 1}",
     "request: \"overwrite\": must be true or false"},
    {p_search, "{}", "request: \"file\": give either \"file\""},
    {p_search, "{\"file\": \"a.json\", \"config\": {}}",
     "request: \"file\": give either"},
    {p_search, "{\"config\": 1}", "request: \"config\": must be a JSON "
                                  "object"},
    {p_search, "{\"file\": \"a.json\", \"starts\": 0}",
     "request: \"starts\": must be a whole number from 1 to 1024"},
    {p_search, "{\"file\": \"a.json\", \"threads\": 5}",
     "request: \"threads\": must be a whole number from 1 to 4"},
    {p_search, "{\"file\": \"a.json\", \"seed\": -1}",
     "request: \"seed\": must be a whole number from 0 to 4294967295"},
};

static void test_bad_bodies(void **state)
{
    static union {
        bike_api_eig_req e;
        bike_api_sim_req s;
        bike_api_gains_req g;
        bike_api_save_req v;
        bike_api_search_req q;
    } req;
    char body[4096];
    bike_err err;
    size_t i;

    (void)state;
    for (i = 0; i < sizeof(BAD) / sizeof(BAD[0]); i++) {
        const char *pct = strstr(BAD[i].body, "%s");
        if (pct != NULL) {
            (void)snprintf(body, sizeof(body), "%.*s%s%s",
                           (int)(pct - BAD[i].body), BAD[i].body, BENCH,
                           pct + 2);
        } else {
            (void)snprintf(body, sizeof(body), "%s", BAD[i].body);
        }
        err.msg[0] = '\0';
        if ((BAD[i].fn(body, strlen(body), &req, &err) != BIKE_EINVAL) ||
            (strstr(err.msg, BAD[i].want) == NULL)) {
            print_error("case %zu: %s\n  got: %s\n  want: %s\n", i, body,
                        err.msg, BAD[i].want);
            fail();
        }
    }
}

/* x0 beyond the old bound of [-10, 10] rad is taken, as sim --x0 takes
 * it (1145.9 deg/s is 20 rad/s), up to just below the blow-up bound. */
static void test_sim_x0(void **state)
{
    bike_api_sim_req r;
    bike_err err;
    char *b = with(", \"speed\": 2, \"x0\": [-11, 0.5, 20, -999999.9]");

    (void)state;
    assert_int_equal(bike_api_parse_sim(b, strlen(b), &r, &err), BIKE_OK);
    assert_true(r.o.x0[0] == -11.0 && r.o.x0[1] == 0.5 &&
                r.o.x0[2] == 20.0 && r.o.x0[3] == -999999.9);
    free(b);
}

/* A request's error carries its kind and key path (a request is read by
 * the one strict reader, without lines); a design inside it is the design
 * reader's, under the design's label. */
static void test_error_fields(void **state)
{
    bike_api_eig_req r;
    bike_api_save_req v;
    bike_err err;
    char *b = with(", \"to\": 1, \"to\": 2");

    (void)state;
    assert_int_equal(bike_api_parse_eig(b, strlen(b), &r, &err), BIKE_EINVAL);
    assert_int_equal(err.kind, BIKE_ERR_KEY_DUPLICATE);
    assert_string_equal(err.key, "to");
    assert_string_equal(err.file, "request");
    assert_int_equal(err.line, 0);
    free(b);
    b = with(", \"apply\": {\"c\": 0.1, \"c\": 0.2}");
    assert_int_equal(bike_api_parse_eig(b, strlen(b), &r, &err), BIKE_EINVAL);
    assert_string_equal(err.msg, "request: \"apply.c\": duplicate key");
    assert_string_equal(err.key, "apply.c");
    free(b);
    b = with(", \"speed\": 1");
    assert_int_equal(bike_api_parse_eig(b, strlen(b), &r, &err), BIKE_EINVAL);
    assert_int_equal(err.kind, BIKE_ERR_KEY);
    assert_string_equal(bike_err_rule(&err),
                        "unknown key (known: design, from, to, points, "
                        "apply, control)");
    free(b);
    b = with("");
    memcpy(strstr(b, "\"w\": 1.02"), "\"w\": -1.0", 9);
    assert_int_equal(bike_api_parse_eig(b, strlen(b), &r, &err), BIKE_EINVAL);
    assert_string_equal(err.msg, "design: \"w\": wheelbase must be > 0");
    assert_string_equal(err.file, "design");
    assert_string_equal(err.key, "w");
    assert_int_equal(err.line, 0);
    free(b);
    {
        static const char SAVE[] =
            "{\"file\": \"x.json\", \"design\": {\"w\": 1}}";
        assert_int_equal(bike_api_parse_save(SAVE, strlen(SAVE), &v, &err),
                         BIKE_EINVAL);
    }
    assert_int_equal(err.kind, BIKE_ERR_KEY_MISSING);
    assert_string_equal(err.file, "x.json");
    assert_string_equal(err.key, "c");
}

/* The nesting limit at its edge: BIKE_API_MAX_DEPTH levels pass the
 * depth check (and fail later as a bad design), one more is refused. */
static void test_depth(void **state)
{
    bike_api_eig_req r;
    bike_err err;
    char body[256];
    size_t d, i;

    (void)state;
    for (d = BIKE_API_MAX_DEPTH - 1; d <= BIKE_API_MAX_DEPTH; d++) {
        size_t n = (size_t)snprintf(body, sizeof(body), "{\"design\": ");
        for (i = 0; i < d; i++) {
            body[n++] = '[';
        }
        for (i = 0; i < d; i++) {
            body[n++] = ']';
        }
        body[n++] = '}';
        body[n] = '\0';
        assert_int_equal(bike_api_parse_eig(body, n, &r, &err), BIKE_EINVAL);
        if (d + 1 <= BIKE_API_MAX_DEPTH) {
            assert_non_null(strstr(err.msg, "must be a JSON object"));
        } else {
            assert_non_null(strstr(err.msg, "nested deeper than 32"));
        }
    }
    /* Brackets inside strings do not count. */
    (void)snprintf(body, sizeof(body), "{\"design\": {\"name\": \"%s\"}}",
                   "[[[[[[[[[[[[[[[[[[[[[[[[[[[[[[[[[[[[[[[[");
    assert_int_equal(bike_api_parse_eig(body, strlen(body), &r, &err),
                     BIKE_EINVAL);
    assert_non_null(strstr(err.msg, "missing key"));
}

static void test_config_base(void **state)
{
    static const char CFG[] = "{\"name\": \"x\", \"base\": \"../b.json\", "
                              "\"variables\": {}}";
    char base[64];

    (void)state;
    assert_int_equal(bike_api_config_base(CFG, strlen(CFG), base,
                                          sizeof(base)),
                     1);
    assert_string_equal(base, "../b.json");
    assert_int_equal(bike_api_config_base("{\"base\": 1}", 11, base,
                                          sizeof(base)),
                     0);
    assert_int_equal(bike_api_config_base("{", 1, base, sizeof(base)), 0);
}

int main(void)
{
    const struct CMUnitTest tests[] = {
        cmocka_unit_test(test_eig_defaults),
        cmocka_unit_test(test_bad_bodies),
        cmocka_unit_test(test_sim_x0),
        cmocka_unit_test(test_error_fields),
        cmocka_unit_test(test_depth),
        cmocka_unit_test(test_config_base),
    };
    return cmocka_run_group_tests(tests, NULL, NULL);
}
