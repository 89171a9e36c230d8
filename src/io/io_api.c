/* io_api.c: the requests of the server's API (see bike_io_api.h): strict
 * parsing with the loaders' messages.  The answers are the report
 * layer's (bike_report_json.h, bike_report_api.h). */
#include "bike_io_api.h"
#include "bike_io_law.h"
#include "bike_quant.h"

#include "io_strict.h"

#include <cjson/cJSON.h>
#include <math.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

const char *const BIKE_API_QUANTITIES[BIKE_API_NQUANT] = {
    "w",  "c",  "lambda", "rR",      "rF", "mR", "mB", "mH",
    "mF", "kR", "kF",     "xB_frac", "zB", "uH", "hH"};

/* A request's reader: messages "request: "KEY": rule", no lines (a body
 * is one line as the page sends it), nesting at most BIKE_API_MAX_DEPTH. */
static void request_reader(bike_io_strict *s, bike_err *err)
{
    memset(s, 0, sizeof(*s));
    s->path = "request";
    s->err = err;
    s->flags = BIKE_IO_STRICT_NO_LINES;
    s->max_depth = BIKE_API_MAX_DEPTH;
}

/* Parses a request body: one JSON object with only the allowed keys (an
 * unknown one is named with the known ones). */
static int parse_root(bike_io_strict *s, const char *text, size_t len,
                      const char *const *allowed, cJSON **root)
{
    char known[256];
    size_t i, used = 0;
    int st;

    *root = NULL;
    if (len == 0) {
        return bike_err_file(s->err, BIKE_EINVAL, s->path,
                             "empty body (a JSON object is needed)");
    }
    if (len > BIKE_API_MAX_BODY) {
        return bike_err_file(s->err, BIKE_EINVAL, s->path,
                             "body too large (%zu bytes; the limit is %u)",
                             len, BIKE_API_MAX_BODY);
    }
    st = bike_io_strict_parse(s, text, len, NULL, root);
    if (st != BIKE_OK) {
        return st;
    }
    used = (size_t)snprintf(known, sizeof(known), "known:");
    for (i = 0; (allowed[i] != NULL) && (used < sizeof(known)); i++) {
        used += (size_t)snprintf(known + used, sizeof(known) - used, "%s %s",
                                 (i > 0) ? "," : "", allowed[i]);
    }
    st = bike_io_strict_keys(s, *root, allowed, known);
    if (st != BIKE_OK) {
        cJSON_Delete(*root);
        *root = NULL;
    }
    return st;
}

static const cJSON *item(const cJSON *obj, const char *key)
{
    return cJSON_GetObjectItemCaseSensitive(obj, key);
}

/* An optional whole number in [lo, hi]; *have says whether it was there. */
static int get_size(const bike_io_strict *s, const cJSON *root,
                    const char *key, double lo, double hi, size_t *out,
                    int *have)
{
    const cJSON *it = item(root, key);

    *have = (it != NULL);
    return bike_io_strict_count(s, it, lo, hi, out);
}

/* An optional string (at most cap - 1 characters); "" when absent. */
static int get_str(const bike_io_strict *s, const cJSON *root, const char *key,
                   char *out, size_t cap)
{
    out[0] = '\0';
    return bike_io_strict_string(s, item(root, key), out, cap);
}

/* The design under key (required), read as the design loader reads a file
 * named `label` (its messages are the CLI's: `design: "w": rule`). */
static int get_design(const bike_io_strict *s, const cJSON *root,
                      const char *key, const char *label, bike_design *d)
{
    const cJSON *it = item(root, key);
    bike_io_strict ds;
    int st;

    if (it == NULL) {
        return bike_io_strict_missing(s, root, key,
                                      "missing key (a design object, as in "
                                      "a design file)");
    }
    if (!cJSON_IsObject(it)) {
        return bike_io_strict_fail(s, it,
                                   "must be a JSON object (a design, "
                                   "as in a design file)");
    }
    memset(&ds, 0, sizeof(ds));
    ds.path = label;
    ds.err = s->err;
    ds.flags = BIKE_IO_STRICT_NESTED | BIKE_IO_STRICT_NO_LINES;
    ds.root = it;
    st = bike_io_design_from_json(&ds, it, d);
    if ((st == BIKE_OK) && (d->name[0] == '\0')) {
        bike_io_default_name(label, d->name, sizeof(d->name));
    }
    return st;
}

/* "design" and "speed" (both required) of a sim or gains request. */
static int get_design_speed(const bike_io_strict *s, const cJSON *root,
                            bike_design *d, double *speed)
{
    int st = get_design(s, root, "design", "design", d);

    if ((st == BIKE_OK) && (item(root, "speed") == NULL)) {
        st = bike_io_strict_missing(s, root, "speed",
                                    "missing key (forward speed [m/s])");
    }
    if (st == BIKE_OK) {
        st = bike_io_strict_number(s, item(root, "speed"), 0.0,
                                   BIKE_API_MAX_SPEED, "m/s", speed);
    }
    return st;
}

/* "control": "none" (or absent), or a law as `--control` writes it
 * (FEEDBACK:SCHEDULE, bike_io_law_parse) into *law, *has_law set. */
static int get_law(bike_io_strict *s, const cJSON *root, bike_lin_law *law,
                   int *has_law)
{
    const cJSON *it = item(root, "control");
    bike_err lerr;

    *has_law = 0;
    if ((it == NULL) || cJSON_IsNull(it)) {
        return BIKE_OK;
    }
    if (!cJSON_IsString(it)) {
        return bike_io_strict_fail(s, it,
                                   "must be \"none\" or a law "
                                   "\"roll-rate:SCHEDULE\" or "
                                   "\"roll-angle:SCHEDULE\"");
    }
    if (strcmp(it->valuestring, "none") == 0) {
        return BIKE_OK;
    }
    if (bike_io_law_parse(it->valuestring, law, &lerr) != BIKE_OK) {
        return bike_io_strict_fail(s, it, "%s", lerr.msg);
    }
    *has_law = 1;
    return BIKE_OK;
}

int bike_api_parse_eig(const char *text, size_t len, bike_api_eig_req *r,
                       bike_err *err)
{
    static const char *const KEYS[] = {"design", "from", "to", "points",
                                       "apply", "control", NULL};
    bike_io_strict s;
    cJSON *root;
    const cJSON *ap, *it;
    int have, st;

    memset(r, 0, sizeof(*r));
    r->from = BIKE_API_EIG_FROM;
    r->to = BIKE_API_EIG_TO;
    r->points = BIKE_SWEEP_POINTS;
    request_reader(&s, err);
    st = parse_root(&s, text, len, KEYS, &root);
    if (st != BIKE_OK) {
        return st;
    }
    st = get_design(&s, root, "design", "design", &r->d);
    if (st == BIKE_OK) {
        st = bike_io_strict_number(&s, item(root, "from"), 0.0,
                                   BIKE_API_MAX_SPEED, "m/s", &r->from);
    }
    if (st == BIKE_OK) {
        st = bike_io_strict_number(&s, item(root, "to"), 0.0,
                                   BIKE_API_MAX_SPEED, "m/s", &r->to);
    }
    if ((st == BIKE_OK) && !(r->to > r->from)) {
        st = bike_io_strict_fail_key(&s, "to",
                                     "must be greater than "
                                     "\"from\"");
    }
    if (st == BIKE_OK) {
        st = get_size(&s, root, "points", 2, BIKE_API_MAX_POINTS, &r->points,
                      &have);
    }
    if (st == BIKE_OK) {
        st = get_law(&s, root, &r->law, &r->has_law);
    }
    ap = item(root, "apply");
    if ((st == BIKE_OK) && (ap != NULL)) {
        if (!cJSON_IsObject(ap)) {
            st = bike_io_strict_fail(&s, ap,
                                     "must be an object "
                                     "{\"QUANTITY\": value, ...}");
        } else {
            st = bike_io_strict_keys(&s, ap, NULL, NULL);
        }
        for (it = (st == BIKE_OK) ? ap->child : NULL; it != NULL;
             it = it->next) {
            bike_search_var v;
            if (r->napply == BIKE_API_MAX_APPLY) {
                st = bike_io_strict_fail(&s, ap, "too many quantities");
                break;
            }
            if (bike_search_var_resolve(it->string, &v, NULL) != BIKE_OK) {
                char names[256];
                st = bike_io_strict_fail(
                    &s, it, "not a parameter or a design quantity (%s)",
                    bike_quant_var_list(names, sizeof(names)));
                break;
            }
            st = bike_io_strict_number(&s, it, -HUGE_VAL, HUGE_VAL, NULL,
                                       &r->apply_value[r->napply]);
            if (st != BIKE_OK) {
                break;
            }
            {
                const bike_quant_var qv = {v.param, v.quant};
                bike_err e2;
                if (bike_quant_var_check(&qv, r->apply_value[r->napply],
                                         &e2) != BIKE_OK) {
                    st = bike_io_strict_fail(&s, it, "%s", e2.msg);
                    break;
                }
            }
            (void)snprintf(r->apply_name[r->napply],
                           sizeof(r->apply_name[0]), "%s", it->string);
            r->napply++;
        }
    }
    cJSON_Delete(root);
    return st;
}

int bike_api_parse_sim(const char *text, size_t len, bike_api_sim_req *r,
                       bike_err *err)
{
    static const char *const KEYS[] = {
        "design", "speed", "model",    "hold_speed", "control", "gain",
        "torque_limit", "duration", "step", "x0", NULL};
    bike_io_strict s;
    cJSON *root;
    const cJSON *it;
    char model[32], control[BIKE_API_CONTROL_MAX];
    int st;

    memset(r, 0, sizeof(*r));
    bike_sim_defaults(&r->o);
    r->o.max_rhs = BIKE_API_MAX_RHS; /* every request's work bounded */
    request_reader(&s, err);
    st = parse_root(&s, text, len, KEYS, &root);
    if (st != BIKE_OK) {
        return st;
    }
    st = get_design_speed(&s, root, &r->d, &r->o.speed);
    if (st == BIKE_OK) {
        st = get_str(&s, root, "model", model, sizeof(model));
    }
    if ((st == BIKE_OK) && (strcmp(model, "nonlinear") == 0)) {
        r->nonlinear = 1;
    } else if ((st == BIKE_OK) && (model[0] != '\0') &&
               (strcmp(model, "linear") != 0)) {
        /* The rule of `sim --model`. */
        st = bike_io_strict_fail(&s, item(root, "model"),
                                 "needs \"linear\" or \"nonlinear\"");
    }
    if (st == BIKE_OK) {
        st = bike_io_strict_bool(&s, item(root, "hold_speed"), &r->hold_speed);
    }
    if ((st == BIKE_OK) && r->hold_speed && !r->nonlinear) {
        /* The rule of `sim --hold-speed`. */
        st = bike_io_strict_fail(&s, item(root, "hold_speed"),
                                 "needs \"model\": \"nonlinear\" (the "
                                 "linear model runs at a constant speed)");
    }
    if (st == BIKE_OK) {
        st = get_str(&s, root, "control", control, sizeof(control));
    }
    if ((st == BIKE_OK) && (strchr(control, ':') != NULL)) {
        /* A law as `sim --control` takes it: its gain k(v) follows the
         * bicycle's speed; "gain" is then the law's. */
        st = get_law(&s, root, &r->law, &r->has_law);
        if ((st == BIKE_OK) && (item(root, "gain") != NULL)) {
            st = bike_io_strict_fail(&s, item(root, "gain"),
                                     "not with a law in \"control\" (its "
                                     "gains are the law's)");
        }
        if (st == BIKE_OK) {
            r->o.control = (r->law.feedback == BIKE_RLOCUS_ROLL_RATE)
                               ? BIKE_CONTROL_ROLL_RATE
                               : BIKE_CONTROL_ROLL_ANGLE;
            r->o.gain = r->law.gain.k[0];
        }
    } else if (st == BIKE_OK) {
        if ((control[0] == '\0') || (strcmp(control, "none") == 0)) {
            r->o.control = BIKE_CONTROL_NONE;
        } else if (strcmp(control, "roll-rate") == 0) {
            r->o.control = BIKE_CONTROL_ROLL_RATE;
        } else if (strcmp(control, "roll-angle") == 0) {
            r->o.control = BIKE_CONTROL_ROLL_ANGLE;
        } else {
            st = bike_io_strict_fail(&s, item(root, "control"),
                                     "must be \"none\", \"roll-rate\" or "
                                     "\"roll-angle\"");
        }
    }
    if ((st == BIKE_OK) && !r->has_law) {
        st = bike_io_strict_number(&s, item(root, "gain"), -1e6, 1e6,
                                   "N m s/rad or N m/rad", &r->o.gain);
    }
    it = item(root, "torque_limit");
    if ((st == BIKE_OK) && (it != NULL) && !cJSON_IsNull(it)) {
        st = bike_io_strict_number(&s, it, 1e-9, 1e6, "N m",
                                   &r->o.torque_limit);
    }
    if (st == BIKE_OK) {
        st = bike_io_strict_number(&s, item(root, "duration"), 1e-3,
                                   BIKE_API_MAX_DURATION, "s", &r->o.duration);
    }
    if (st == BIKE_OK) {
        st = bike_io_strict_number(&s, item(root, "step"), BIKE_API_MIN_STEP,
                                   BIKE_API_MAX_DURATION, "s", &r->o.step);
    }
    if ((st == BIKE_OK) && (r->o.step > r->o.duration)) {
        st = bike_io_strict_fail_key(&s, "step",
                                     "must not exceed \"duration\"");
    }
    if ((st == BIKE_OK) &&
        (r->o.duration / r->o.step + 1.0 > (double)BIKE_API_MAX_ROWS)) {
        st = bike_io_strict_fail_key(&s, "step",
                                     "duration / step gives more than %d "
                                     "rows",
                                     BIKE_API_MAX_ROWS);
    }
    it = item(root, "x0");
    if ((st == BIKE_OK) && (it != NULL)) {
        const cJSON *e;
        size_t i = 0;
        if (!cJSON_IsArray(it) || (cJSON_GetArraySize(it) != 4)) {
            st = bike_io_strict_fail(&s, it,
                                     "must be 4 numbers [rad, rad, "
                                     "rad/s, rad/s]");
        }
        for (e = (st == BIKE_OK) ? it->child : NULL; e != NULL;
             e = e->next) {
            if (!cJSON_IsNumber(e)) {
                st = bike_io_strict_fail(&s, it,
                                         "must be 4 numbers [rad, rad, "
                                         "rad/s, rad/s]");
                break;
            }
            r->o.x0[i++] = e->valuedouble;
        }
    }
    if ((st == BIKE_OK) && (it != NULL)) {
        /* The rule of sim --x0 and of every run (bike_sim_check_x0). */
        bike_err e2;
        if (bike_sim_check_x0(r->o.x0, &e2) != BIKE_OK) {
            st = bike_io_strict_fail(&s, it, "%s", bike_err_rule(&e2));
        }
    }
    cJSON_Delete(root);
    return st;
}

int bike_api_parse_gains(const char *text, size_t len, bike_api_gains_req *r,
                         bike_err *err)
{
    static const char *const KEYS[] = {"design", "speed", "feedback",
                                       "max_freq", NULL};
    bike_io_strict s;
    cJSON *root;
    char fb[32];
    int st;

    memset(r, 0, sizeof(*r));
    r->max_freq = BIKE_RLOCUS_MAX_FREQ;
    r->fb = BIKE_RLOCUS_ROLL_RATE;
    request_reader(&s, err);
    st = parse_root(&s, text, len, KEYS, &root);
    if (st != BIKE_OK) {
        return st;
    }
    st = get_design_speed(&s, root, &r->d, &r->speed);
    if (st == BIKE_OK) {
        st = get_str(&s, root, "feedback", fb, sizeof(fb));
    }
    if ((st == BIKE_OK) && (fb[0] != '\0') &&
        (bike_rlocus_feedback_from_string(fb, &r->fb) != BIKE_OK)) {
        st = bike_io_strict_fail(&s, item(root, "feedback"),
                                 "must be \"roll-rate\" or \"roll-angle\"");
    }
    if (st == BIKE_OK) {
        st = bike_io_strict_number(&s, item(root, "max_freq"), 1e-3,
                                   BIKE_API_MAX_FREQ, "rad/s", &r->max_freq);
    }
    cJSON_Delete(root);
    return st;
}

int bike_api_parse_handling(const char *text, size_t len,
                            bike_api_handling_req *r, bike_err *err)
{
    static const char *const KEYS[] = {"design", "speeds", NULL};
    bike_io_strict s;
    const cJSON *a, *e;
    cJSON *root;
    char rule[160];
    int st;

    memset(r, 0, sizeof(*r));
    request_reader(&s, err);
    st = parse_root(&s, text, len, KEYS, &root);
    if (st != BIKE_OK) {
        return st;
    }
    st = get_design(&s, root, "design", "design", &r->d);
    a = item(root, "speeds");
    (void)snprintf(rule, sizeof(rule),
                   "must be an array of 1 to %d speeds from 0 to %g [m/s]",
                   BIKE_API_MAX_HANDLING_SPEEDS, BIKE_API_MAX_SPEED);
    if ((st == BIKE_OK) && (a == NULL)) {
        st = bike_io_strict_missing(&s, root, "speeds",
                                    "missing key (forward speeds [m/s])");
    } else if ((st == BIKE_OK) &&
               (!cJSON_IsArray(a) || (cJSON_GetArraySize(a) < 1) ||
                (cJSON_GetArraySize(a) > BIKE_API_MAX_HANDLING_SPEEDS))) {
        st = bike_io_strict_fail(&s, a, "%s", rule);
    }
    if (st == BIKE_OK) {
        cJSON_ArrayForEach(e, a)
        {
            if (!bike_io_strict_is_number(e, 0.0, BIKE_API_MAX_SPEED)) {
                st = bike_io_strict_fail(&s, a, "%s", rule);
                break;
            }
            r->speeds[r->nspeeds++] = e->valuedouble;
        }
    }
    cJSON_Delete(root);
    return st;
}

int bike_api_parse_save(const char *text, size_t len, bike_api_save_req *r,
                        bike_err *err)
{
    static const char *const KEYS[] = {"file", "design", "overwrite", NULL};
    bike_io_strict s;
    cJSON *root;
    int st;

    memset(r, 0, sizeof(*r));
    request_reader(&s, err);
    st = parse_root(&s, text, len, KEYS, &root);
    if (st != BIKE_OK) {
        return st;
    }
    if (item(root, "file") == NULL) {
        st = bike_io_strict_missing(&s, root, "file",
                                    "missing key (NAME.json in the designs "
                                    "folder)");
    }
    if (st == BIKE_OK) {
        st = get_str(&s, root, "file", r->file, sizeof(r->file));
    }
    if (st == BIKE_OK) {
        st = bike_folder_check_name(r->file, err);
    }
    if (st == BIKE_OK) {
        st = get_design(&s, root, "design", r->file, &r->d);
    }
    if (st == BIKE_OK) {
        st = bike_io_strict_bool(&s, item(root, "overwrite"), &r->overwrite);
    }
    cJSON_Delete(root);
    return st;
}

int bike_api_parse_search(const char *text, size_t len,
                          bike_api_search_req *r, bike_err *err)
{
    static const char *const KEYS[] = {"file",  "config",    "starts",
                                       "max_evals", "seed", "threads",
                                       NULL};
    bike_io_strict s;
    cJSON *root;
    const cJSON *cfg;
    size_t seed = 0;
    int st, have_file;

    memset(r, 0, sizeof(*r));
    request_reader(&s, err);
    st = parse_root(&s, text, len, KEYS, &root);
    if (st != BIKE_OK) {
        return st;
    }
    cfg = item(root, "config");
    have_file = (item(root, "file") != NULL);
    if (have_file == (cfg != NULL)) {
        st = bike_io_strict_fail_key(&s, "file",
                                     "give either \"file\" (a config in the "
                                     "designs folder) or \"config\" (the "
                                     "config itself)");
    }
    if ((st == BIKE_OK) && have_file) {
        st = get_str(&s, root, "file", r->file, sizeof(r->file));
        if (st == BIKE_OK) {
            st = bike_folder_check_name(r->file, err);
        }
    }
    if ((st == BIKE_OK) && (cfg != NULL)) {
        if (!cJSON_IsObject(cfg)) {
            st = bike_io_strict_fail(&s, cfg,
                                     "must be a JSON object (a "
                                     "search config)");
        } else {
            r->config = cJSON_PrintUnformatted(cfg);
            if (r->config == NULL) {
                st = bike_err_set(err, BIKE_ENOMEM, "out of memory");
            }
        }
    }
    if (st == BIKE_OK) {
        st = get_size(&s, root, "starts", 1, BIKE_SEARCH_MAX_STARTS,
                      &r->starts, &r->have_starts);
    }
    if (st == BIKE_OK) {
        st = get_size(&s, root, "max_evals", 10, BIKE_SEARCH_MAX_BUDGET,
                      &r->max_evals, &r->have_max_evals);
    }
    if (st == BIKE_OK) {
        st = get_size(&s, root, "seed", 0, 4294967295.0, &seed, &r->have_seed);
        r->seed = (unsigned long)seed;
    }
    if (st == BIKE_OK) {
        st = get_size(&s, root, "threads", 1, BIKE_API_MAX_SEARCH_THREADS,
                      &r->threads, &r->have_threads);
    }
    if (st != BIKE_OK) {
        free(r->config);
        r->config = NULL;
    }
    cJSON_Delete(root);
    return st;
}

/* A config text parsed for its "base" alone (no message): the tree, or
 * NULL when the text is not a JSON object the readers would take. */
static cJSON *config_tree(const char *text, size_t len)
{
    bike_io_strict s;
    bike_err e;
    cJSON *root = NULL;

    request_reader(&s, &e);
    if ((len == 0) || (text[len] != '\0') ||
        (bike_io_strict_parse(&s, text, len, NULL, &root) != BIKE_OK)) {
        return NULL;
    }
    return root;
}

int bike_api_config_base(const char *text, size_t len, char *base,
                         size_t cap)
{
    cJSON *root = config_tree(text, len);
    const cJSON *it = (root != NULL) ? item(root, "base") : NULL;
    int found = 0;

    base[0] = '\0';
    if (cJSON_IsString(it) && (it->valuestring != NULL) &&
        (strlen(it->valuestring) < cap)) {
        memcpy(base, it->valuestring, strlen(it->valuestring) + 1);
        found = 1;
    }
    cJSON_Delete(root);
    return found;
}
