/* io_search.c: strict loading of search configs (see bike_io_search.h).
 *
 * Every object is checked for duplicate and unknown keys against a table
 * of the keys it may hold; every value for its type and range.  The
 * objective and the constraints are parsed generically from the
 * parameter descriptors of the core's rows (bike_search.h), so a new row
 * needs nothing here.  Messages read FILE: line N: "section.key": rule
 * (io_strict.h).
 */
#include "bike_io_search.h"

#include "io_strict.h"

#include <cjson/cJSON.h>
#include <math.h>
#include <stddef.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

static const char *const TOP_KEYS[] = {
    "name",       "description", "base",   "variables", "constraints",
    "objective",  "scorer",      "optimizer", "verify", "control", "loads",
    NULL};
/* The keys of "constraints" and "objective" come from the rows of the
 * core's tables (bike_search_constraints, bike_search_objectives). */
#define MAX_ROW_KEYS 32
static const char *const SCO_KEYS[] = {"method", "vmax", "points", "vtol",
                                       NULL};
static const char *const OPT_KEYS[] = {
    "global", "local",    "starts", "max_evals", "local_fraction",
    "xtol_rel", "ftol_abs", "seed", "top",       "distinct",
    "threads", "screen", NULL};
static const char *const VER_KEYS[] = {"sim_speeds", "gains", "nonlinear",
                                       NULL};

/* One parameter of a row, by its descriptor: section.key. */
static int parse_param(const bike_io_strict *s, const cJSON *sec,
                       const bike_search_param *d, bike_search_config *c)
{
    const cJSON *it = cJSON_GetObjectItemCaseSensitive(sec, d->key);
    double v[2];
    bike_err e2;
    int st;

    if (it == NULL) {
        return BIKE_OK; /* optional: keep the default */
    }
    if (d->kind == BIKE_SPARAM_RANGE) {
        st = bike_io_strict_pair(s, it, &v[0], &v[1]);
    } else {
        st = bike_io_strict_number(s, it, -HUGE_VAL, HUGE_VAL, NULL, &v[0]);
        v[1] = v[0];
    }
    if (st != BIKE_OK) {
        return st;
    }
    if (bike_search_param_check(d, v, &e2) != BIKE_OK) {
        return bike_io_strict_fail(s, it, "%s", e2.msg);
    }
    bike_search_param_set(c, d, v);
    return BIKE_OK;
}

/* Whether key is a parameter of some row: of a constraint row
 * (constraint), or of the objective rows but row skip (objective; *name:
 * the first such row). */
static int row_has_key(const char *key, int constraint, int skip,
                       const char **name)
{
    const bike_search_objective_def *o;
    const bike_search_constraint_def *r;
    size_t n, i, k;

    if (constraint) {
        r = bike_search_constraints(&n);
        for (i = 0; i < n; i++) {
            for (k = 0; k < r[i].nparams; k++) {
                if (strcmp(r[i].params[k].key, key) == 0) {
                    *name = r[i].name;
                    return 1;
                }
            }
        }
        return 0;
    }
    o = bike_search_objectives(&n);
    for (i = 0; i < n; i++) {
        for (k = 0; ((int)i != skip) && (k < o[i].nparams); k++) {
            if (strcmp(o[i].params[k].key, key) == 0) {
                *name = o[i].name;
                return 1;
            }
        }
    }
    return 0;
}

/* An unknown key of sec ("objective" of row `row`, or "constraints": row
 * -1) that belongs to another row: the message says where it goes
 * ("objective.min_width": unknown key (it is a constraint: put it under
 * "constraints")).  Other unknown keys are bike_io_strict_keys'. */
static int misplaced(const bike_io_strict *s, const cJSON *sec,
                     const char *const *allowed, int row)
{
    const cJSON *a;
    const char *name = NULL;
    size_t i, nobj;

    for (a = sec->child; a != NULL; a = a->next) {
        int known = 0;
        for (i = 0; allowed[i] != NULL; i++) {
            known |= (strcmp(allowed[i], a->string) == 0);
        }
        if (known) {
            continue;
        }
        if ((row >= 0) && row_has_key(a->string, 1, -1, &name)) {
            return bike_io_strict_fail(s, a,
                                       "unknown key (it is a "
                                       "constraint: put it under "
                                       "\"constraints\")");
        }
        if ((row >= 0) && row_has_key(a->string, 0, row, &name)) {
            return bike_io_strict_fail(
                s, a,
                "unknown key (it is a key of the objective \"%s\", not "
                "of \"%s\")",
                name, bike_search_objectives(&nobj)[row].name);
        }
        if ((row < 0) && row_has_key(a->string, 0, -1, &name)) {
            return bike_io_strict_fail(s, a,
                                       "unknown key (it is a key of "
                                       "the objective \"%s\": put it "
                                       "under \"objective\")",
                                       name);
        }
    }
    return BIKE_OK;
}

/* The keys of a row's section: duplicates, then a key of another row (the
 * message says where it goes), then any other unknown key. */
static int row_keys(const bike_io_strict *s, const cJSON *sec,
                    const char *const *allowed, int row)
{
    int st = bike_io_strict_keys(s, sec, NULL, NULL);

    if (st == BIKE_OK) {
        st = misplaced(s, sec, allowed, row);
    }
    if (st == BIKE_OK) {
        st = bike_io_strict_keys(s, sec, allowed, NULL);
    }
    return st;
}

/* "constraints": the keys are the parameters of the constraint rows. */
static int parse_constraints(const bike_io_strict *s, const cJSON *sec,
                             bike_search_config *c)
{
    const char *keys[MAX_ROW_KEYS + 1];
    size_t nrows, nk = 0, i, k;
    const bike_search_constraint_def *rows = bike_search_constraints(&nrows);
    int st;

    for (i = 0; i < nrows; i++) {
        for (k = 0; (k < rows[i].nparams) && (nk < MAX_ROW_KEYS); k++) {
            keys[nk++] = rows[i].params[k].key;
        }
    }
    keys[nk] = NULL;
    st = row_keys(s, sec, keys, -1);
    for (i = 0; (st == BIKE_OK) && (i < nrows); i++) {
        for (k = 0; (st == BIKE_OK) && (k < rows[i].nparams); k++) {
            st = parse_param(s, sec, &rows[i].params[k], c);
        }
    }
    return st;
}

/* "objective": "type" names a row (default: the first, "cruise"); the
 * other keys are that row's parameters. */
static int parse_objective(const bike_io_strict *s, const cJSON *sec,
                           bike_search_config *c)
{
    const char *keys[MAX_ROW_KEYS + 2];
    const bike_search_objective_def *rows, *o;
    const cJSON *it = cJSON_GetObjectItemCaseSensitive(sec, "type");
    size_t nrows, nk = 0, i, k;
    char type[64] = "";
    int st, row = 0;

    if (!cJSON_IsObject(sec)) {
        return bike_io_strict_fail(s, sec, "must be a JSON object");
    }
    st = bike_io_strict_string(s, it, type, sizeof(type));
    if (st != BIKE_OK) {
        return st;
    }
    rows = bike_search_objectives(&nrows);
    if (type[0] != '\0') {
        row = bike_search_objective_find(type);
    }
    if (row < 0) {
        char rule[256];
        size_t n = 0;
        n += (size_t)snprintf(rule, sizeof(rule), "must be");
        for (i = 0; (i < nrows) && (n < sizeof(rule)); i++) {
            n += (size_t)snprintf(rule + n, sizeof(rule) - n, "%s \"%s\"",
                                  (i == 0) ? ""
                                  : (i + 1 == nrows) ? " or"
                                                     : ",",
                                  rows[i].name);
        }
        return bike_io_strict_fail(s, it, "%s", rule);
    }
    o = &rows[row];
    keys[nk++] = "type";
    for (k = 0; (k < o->nparams) && (nk < MAX_ROW_KEYS); k++) {
        keys[nk++] = o->params[k].key;
    }
    keys[nk] = NULL;
    st = row_keys(s, sec, keys, row);
    for (k = 0; (st == BIKE_OK) && (k < o->nparams); k++) {
        st = parse_param(s, sec, &o->params[k], c);
    }
    c->objective = (bike_objective)row;
    return st;
}

static int parse_verify(const bike_io_strict *s, const cJSON *ver,
                        bike_search_file *f)
{
    const cJSON *it, *e;
    int st = bike_io_strict_keys(s, ver, VER_KEYS, NULL);

    if (st != BIKE_OK) {
        return st;
    }
    it = cJSON_GetObjectItemCaseSensitive(ver, "sim_speeds");
    if (it != NULL) {
        if (!cJSON_IsArray(it) ||
            (cJSON_GetArraySize(it) > BIKE_IO_SEARCH_MAX_VERIFY)) {
            return bike_io_strict_fail(s, it,
                                       "must be an array of at most "
                                       "8 speeds");
        }
        cJSON_ArrayForEach(e, it)
        {
            if (!bike_io_strict_is_number(e, 0.0, HUGE_VAL)) {
                return bike_io_strict_fail(s, it,
                                           "each speed must be a "
                                           "finite number >= 0");
            }
            f->sim_speeds[f->nsim++] = e->valuedouble;
        }
    }
    it = cJSON_GetObjectItemCaseSensitive(ver, "gains");
    if (it != NULL) {
        f->ngains = 0;
        f->default_gains = 0;
        if (!cJSON_IsArray(it) ||
            (cJSON_GetArraySize(it) > BIKE_IO_SEARCH_MAX_VERIFY)) {
            return bike_io_strict_fail(s, it,
                                       "must be an array of at most "
                                       "8 [feedback, speed]");
        }
        cJSON_ArrayForEach(e, it)
        {
            bike_search_gain_spec *g = &f->gains[f->ngains];
            if (!cJSON_IsArray(e) || (cJSON_GetArraySize(e) != 2) ||
                !cJSON_IsString(e->child) ||
                !bike_io_strict_is_number(e->child->next, 0.0, HUGE_VAL) ||
                ((strcmp(e->child->valuestring, "roll-rate") != 0) &&
                 (strcmp(e->child->valuestring, "roll-angle") != 0))) {
                return bike_io_strict_fail(s, it,
                                           "each entry must be "
                                           "[\"roll-rate\" or "
                                           "\"roll-angle\", speed >= 0]");
            }
            strcpy(g->feedback, e->child->valuestring);
            g->speed = e->child->next->valuedouble;
            f->ngains++;
        }
    }
    it = cJSON_GetObjectItemCaseSensitive(ver, "nonlinear");
    if (it != NULL) {
        int nonlinear = 1;
        st = bike_io_strict_bool(s, it, &nonlinear);
        f->no_nonlinear = !nonlinear;
    }
    return st;
}

/* The settings of "scorer". */
static int parse_scorer(const bike_io_strict *s, const cJSON *sec,
                        bike_search_config *c)
{
    const cJSON *it;
    char buf[32] = "";
    int st = bike_io_strict_keys(s, sec, SCO_KEYS, NULL);

    it = cJSON_GetObjectItemCaseSensitive(sec, "method");
    if (st == BIKE_OK) {
        st = bike_io_strict_string(s, it, buf, sizeof(buf));
    }
    if ((st == BIKE_OK) && (buf[0] != '\0') &&
        (bike_search_scorer_from_string(buf, &c->scorer) != BIKE_OK)) {
        st = bike_io_strict_fail(s, it, "must be \"exact\" or \"sweep\"");
    }
    if (st == BIKE_OK) {
        st = bike_io_strict_number(
            s, cJSON_GetObjectItemCaseSensitive(sec, "vmax"), 1e-9, HUGE_VAL,
            NULL, &c->sweep_vmax);
    }
    it = cJSON_GetObjectItemCaseSensitive(sec, "points");
    if (st == BIKE_OK) {
        st = bike_io_strict_count(s, it, 0.0, 1e12, &c->sweep_points);
    }
    if (st == BIKE_OK) {
        st = bike_io_strict_number(
            s, cJSON_GetObjectItemCaseSensitive(sec, "vtol"), 1e-300, HUGE_VAL,
            NULL, &c->sweep_vtol);
    }
    if ((st == BIKE_OK) && (c->sweep_points < 2)) {
        st = bike_io_strict_fail(s, it, "must be >= 2");
    }
    return st;
}

/* The settings of "optimizer". */
static int parse_optimizer(const bike_io_strict *s, const cJSON *sec,
                           bike_search_file *f)
{
    static const struct {
        const char *key;
        size_t offset;
    } COUNTS[] = {
        {"starts", offsetof(bike_search_config, starts)},
        {"max_evals", offsetof(bike_search_config, max_evals)},
        {"top", offsetof(bike_search_config, top)},
        {"screen", offsetof(bike_search_config, screen)},
    };
    static const struct {
        const char *key;
        size_t offset;
    } NUMBERS[] = {
        {"local_fraction", offsetof(bike_search_config, local_fraction)},
        {"xtol_rel", offsetof(bike_search_config, xtol_rel)},
        {"ftol_abs", offsetof(bike_search_config, ftol_abs)},
        {"distinct", offsetof(bike_search_config, distinct)},
    };
    bike_search_config *c = &f->cfg;
    size_t i, seed = 0;
    int st = bike_io_strict_keys(s, sec, OPT_KEYS, NULL);

    if (st == BIKE_OK) {
        st = bike_io_strict_string(
            s, cJSON_GetObjectItemCaseSensitive(sec, "global"), c->global_alg,
            sizeof(c->global_alg));
    }
    if (st == BIKE_OK) {
        st = bike_io_strict_string(
            s, cJSON_GetObjectItemCaseSensitive(sec, "local"), c->local_alg,
            sizeof(c->local_alg));
    }
    for (i = 0; (st == BIKE_OK) && (i < sizeof(COUNTS) / sizeof(COUNTS[0]));
         i++) {
        st = bike_io_strict_count(
            s, cJSON_GetObjectItemCaseSensitive(sec, COUNTS[i].key), 0.0, 1e12,
            (size_t *)(void *)((char *)c + COUNTS[i].offset));
    }
    for (i = 0; (st == BIKE_OK) && (i < sizeof(NUMBERS) / sizeof(NUMBERS[0]));
         i++) {
        st = bike_io_strict_number(
            s, cJSON_GetObjectItemCaseSensitive(sec, NUMBERS[i].key), 0.0,
            HUGE_VAL, NULL, (double *)(void *)((char *)c + NUMBERS[i].offset));
    }
    seed = (size_t)c->seed;
    if (st == BIKE_OK) {
        st = bike_io_strict_count(
            s, cJSON_GetObjectItemCaseSensitive(sec, "seed"), 0.0,
            4294967295.0, &seed);
    }
    c->seed = (unsigned long)seed;
    if (st == BIKE_OK) {
        st = bike_io_strict_count(
            s, cJSON_GetObjectItemCaseSensitive(sec, "threads"), 1.0, 64.0,
            &f->threads);
    }
    return st;
}

/* "loads": {"box": [a, b, h], "front_box": [a, b, h]}: the sides [m]
 * along x, y, z of the boxes of the loads load_mass and front_load_mass
 * add, each > 0 and at most BIKE_IO_SEARCH_MAX_BOX. */
static int parse_loads(const bike_io_strict *s, const cJSON *sec,
                       bike_search_config *c)
{
    static const char *const KEYS[] = {"box", "front_box", NULL};
    size_t k;
    int st = bike_io_strict_keys(s, sec, KEYS,
                                 "\"loads\" has \"box\" and \"front_box\" "
                                 "([a, b, h]: the sides of a load's box along "
                                 "x, y, z, m)");

    for (k = 0; (st == BIKE_OK) && (k < 2); k++) {
        const cJSON *it = cJSON_GetObjectItemCaseSensitive(sec, KEYS[k]);
        const cJSON *e;
        size_t i = 0;
        if (it == NULL) {
            continue;
        }
        if (!cJSON_IsArray(it) || (cJSON_GetArraySize(it) != 3)) {
            return bike_io_strict_fail(s, it,
                                       "must be [a, b, h]: the box's three "
                                       "sides along x, y, z [m]");
        }
        cJSON_ArrayForEach(e, it)
        {
            double v = 0.0;
            st = bike_io_strict_number(s, e, 0.0, BIKE_IO_SEARCH_MAX_BOX, "m",
                                       &v);
            if ((st == BIKE_OK) && !(v > 0.0)) {
                st = bike_io_strict_fail(s, e, "a side must be > 0 m");
            }
            if (st != BIKE_OK) {
                return st;
            }
            c->load_box[k][i++] = v;
        }
    }
    return st;
}

/* "variables": {"NAME": [lower, upper], ...}. */
static int parse_variables(const bike_io_strict *s, const cJSON *sec,
                           bike_search_config *c)
{
    const cJSON *it;
    bike_err e2;
    int st = bike_io_strict_keys(s, sec, NULL, NULL);

    for (it = (st == BIKE_OK) ? sec->child : NULL; it != NULL; it = it->next) {
        bike_search_var *v = &c->var[c->nvars];
        if (c->nvars >= BIKE_SEARCH_MAX_VARS) {
            return bike_io_strict_fail(s, it, "too many variables");
        }
        if (strncmp(it->string, "gain_", 5) == 0) {
            if (!c->has_law) {
                return bike_io_strict_fail(s, it,
                                           "a control law gain needs a "
                                           "\"control\" law in the config");
            }
            if (bike_search_var_gain(it->string, v, &e2) != BIKE_OK) {
                return bike_io_strict_fail(s, it, "%s", e2.msg);
            }
        } else if (bike_search_var_resolve(it->string, v, &e2) != BIKE_OK) {
            return bike_io_strict_fail(s, it, "%s", e2.msg);
        }
        st = bike_io_strict_pair(s, it, &v->lo, &v->hi);
        if (st != BIKE_OK) {
            return st;
        }
        c->nvars++;
    }
    return st;
}

/* base: the base design when the caller read it, else NULL (read by its
 * path). */
static int parse_search(const char *text, size_t len, const char *path,
                        const bike_design *base, bike_search_file *f,
                        bike_err *err)
{
    bike_search_config *c = &f->cfg;
    bike_io_strict s = {path, err, 0, 0, NULL, 0, NULL};
    const cJSON *sec, *it;
    cJSON *root = NULL;
    char base_rel[512] = "";
    bike_err e2;
    int st;

    memset(f, 0, sizeof(*f));
    bike_search_defaults(c);
    f->threads = BIKE_SEARCH_THREADS;
    /* The default verification gains (fitted to the winner by the
     * verification); "verify.gains" replaces them ([] for none). */
    strcpy(f->gains[0].feedback, "roll-rate");
    f->gains[0].speed = BIKE_IO_SEARCH_GAIN_SPEED_RR;
    strcpy(f->gains[1].feedback, "roll-angle");
    f->gains[1].speed = BIKE_IO_SEARCH_GAIN_SPEED_RA;
    f->ngains = 2;
    f->default_gains = 1;
    st = bike_io_strict_parse(&s, text, len, "a search config", &root);
#define TRY(x)                                                                \
    do {                                                                      \
        if ((st == BIKE_OK) && ((st = (x)) != BIKE_OK)) {                     \
            goto done;                                                        \
        }                                                                     \
    } while (0)
#define ITEM(obj, key) cJSON_GetObjectItemCaseSensitive((obj), (key))
    TRY(bike_io_strict_keys(&s, root, TOP_KEYS, NULL));
    it = ITEM(root, "name");
    TRY(bike_io_strict_string(&s, it, f->name, sizeof(f->name)));
    /* The name becomes results/NAME: a plain file name only. */
    if ((strchr(f->name, '/') != NULL) || (f->name[0] == '.')) {
        TRY(bike_io_strict_fail(&s, it,
                                "must be a plain file name (no '/', not "
                                "starting with '.'): it names the result "
                                "folder results/NAME"));
    }
    TRY(bike_io_strict_string(&s, ITEM(root, "description"), f->description,
                              sizeof(f->description)));
    it = ITEM(root, "base");
    if (it == NULL) {
        TRY(bike_io_strict_missing(&s, root, "base",
                                   "missing key (path of the base design)"));
    }
    TRY(bike_io_strict_string(&s, it, base_rel, sizeof(base_rel)));
    if (bike_io_resolve(path, base_rel, f->base_path, sizeof(f->base_path)) !=
        0) {
        TRY(bike_io_strict_fail(&s, it, "path too long"));
    }
    if (base != NULL) {
        f->base = *base;
    } else if (bike_io_load_design(f->base_path, &f->base, &e2) != BIKE_OK) {
        TRY(bike_io_strict_fail(&s, it, "%s", e2.msg));
    }
    c->base = f->base.p;
    bike_io_design_quant_rider(&f->base, &c->rider);

    /* Constraints first: variables are checked against the base. */
    if ((sec = ITEM(root, "constraints")) != NULL) {
        TRY(parse_constraints(&s, sec, c));
    }
    if ((sec = ITEM(root, "objective")) != NULL) {
        TRY(parse_objective(&s, sec, c));
    }
    if ((sec = ITEM(root, "scorer")) != NULL) {
        TRY(parse_scorer(&s, sec, c));
    }
    if ((sec = ITEM(root, "optimizer")) != NULL) {
        TRY(parse_optimizer(&s, sec, f));
    }
    if ((sec = ITEM(root, "verify")) != NULL) {
        TRY(parse_verify(&s, sec, f));
    }
    /* The control law before the variables: its gains may be some. */
    if ((sec = ITEM(root, "control")) != NULL) {
        TRY(bike_io_law_from_json(&s, sec, &c->law));
        c->has_law = 1;
    }
    sec = ITEM(root, "variables");
    if (sec == NULL) {
        TRY(bike_io_strict_missing(&s, root, "variables",
                                   "missing key (\"NAME\": [lower, upper], "
                                   "...)"));
    }
    TRY(parse_variables(&s, sec, c));
    if ((sec = ITEM(root, "loads")) != NULL) {
        TRY(parse_loads(&s, sec, c));
    }
    if (f->name[0] == '\0') {
        bike_io_default_name(path, f->name, sizeof(f->name));
    }
    /* A rule of the search (core) names its key: "variables.w". */
    if (bike_search_check_config(c, &e2) != BIKE_OK) {
        TRY(bike_io_strict_fail_err(&s, root, "", &e2));
    }
#undef ITEM
#undef TRY
done:
    cJSON_Delete(root);
    return st;
}

int bike_io_parse_search(const char *text, size_t len, const char *path,
                         bike_search_file *f, bike_err *err)
{
    return parse_search(text, len, path, NULL, f, err);
}

int bike_io_parse_search_base(const char *text, size_t len, const char *path,
                              const bike_design *base, bike_search_file *f,
                              bike_err *err)
{
    return parse_search(text, len, path, base, f, err);
}

int bike_io_load_search(const char *path, bike_search_file *f,
                        bike_err *err)
{
    char *text;
    size_t len;
    int st = bike_io_read_file(path, &text, &len, err);

    if (st != BIKE_OK) {
        return (st == BIKE_EIO) ? BIKE_EINVAL : st;
    }
    st = bike_io_parse_search(text, len, path, f, err);
    free(text);
    return st;
}
