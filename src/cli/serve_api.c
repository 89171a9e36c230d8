/* serve_api.c: the requests of `bikedesign serve` (see bike_serve.h):
 * checks every request shares, the route table, one handler per route,
 * and the one search that may run in the background.
 *
 * A handler is a recipe as a command is: it parses the request (io,
 * bike_io_api.h), calls the app entry the command of the same name calls
 * (bike_run.h: eig, sim, gains, the search's settings; bike_winner_run
 * for a finished search) and answers with the report layer's object of
 * that command (bike_report_json.h, bike_report_search.h) and the page's
 * keys beside it (bike_report_api.h).  The search runs in the core
 * (bike_search) on a thread of its own, cancellable.  Files go through
 * the io layer (bike_io_folder.h).  No handler keeps state between
 * requests except the designs this server wrote (so that saving again
 * replaces them) and the search. */
#define _POSIX_C_SOURCE 200809L
#include "bike_serve.h"

#include "bike_eig.h"
#include "bike_gain.h"
#include "bike_io.h"
#include "bike_io_api.h"
#include "bike_io_folder.h"
#include "bike_io_json.h"
#include "bike_io_search.h"
#include "bike_model.h"
#include "bike_quant.h"
#include "bike_report_api.h"
#include "bike_report_json.h"
#include "bike_report_search.h"
#include "bike_response.h"
#include "bike_speeds.h"
#include "bike_rlocus.h"
#include "bike_run.h"
#include "bike_search.h"
#include "bike_sim.h"
#include "bike_winner.h"

#include <limits.h>
#include <math.h>
#include <pthread.h>
#include <stdatomic.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>
#include <strings.h>
#include <time.h>

/* Designs this server wrote, remembered with what it wrote (the file's
 * stamp: device, inode, size, modification time) so that a second save of
 * the same name replaces it without "overwrite" while nobody else changed
 * the file. */
#define MAX_WRITTEN 4096

typedef struct written_file {
    char *name;
    bike_folder_stamp stamp;
} written_file;

/* Folders of the designs folder that hold configs, not designs. */
static const char *const CONFIG_DIRS[] = {"searches/", "studies/"};
#define NCONFIG_DIRS (sizeof(CONFIG_DIRS) / sizeof(CONFIG_DIRS[0]))

static const char JSON_TYPE[] = "application/json";

typedef enum search_state {
    SEARCH_IDLE,
    SEARCH_RUNNING,
    SEARCH_DONE,
    SEARCH_CANCELLED,
    SEARCH_FAILED
} search_state;

static const char *const STATE_NAMES[] = {"idle", "running", "done",
                                          "cancelled", "failed"};

typedef struct search_slot {
    search_state state;
    unsigned long run;           /* searches started so far */
    int have_thread;
    pthread_t tid;
    atomic_int stop;             /* the cancel flag the stop hook reads */
    bike_search_file *sf;
    char file[BIKE_FOLDER_MAX_NAME + 1];
    size_t evals, budget;
    double best;
    struct timespec t0;
    double seconds;
    char error[BIKE_ERR_MSG];
    bike_search_result *res;     /* with SEARCH_DONE: the search */
    bike_winner *w;              /* and its verified winner, as `bikedesign
                                    search` makes it (bike_winner_run) */
} search_slot;

/* The config's name in a winner's source when it was posted. */
static const char POSTED[] = "(posted config)";

struct bike_serve {
    bike_folder *folder;
    bike_serve_opts opts;
    char folder_abs[PATH_MAX];   /* realpath of the folder, for configs */
    size_t nhosts;               /* the hosts of opts, copied */
    char **hosts;
    char host_rule[512];         /* the 403 of a foreign Host */
    pthread_mutex_t lock;        /* written[] and the search slot */
    size_t nwritten;
    written_file written[MAX_WRITTEN];
    search_slot search;
};

/* ---- responses --------------------------------------------------------- */

static void reply(bike_serve_response *r, int status, char *body)
{
    r->status = status;
    r->type = JSON_TYPE;
    r->is_static = 0;
    r->allow = NULL;
    if (body == NULL) {
        /* Out of memory while building the answer: a constant one. */
        static const char OOM[] =
            "{\"error\":\"out of memory\",\"status\":500}";
        r->status = 500;
        r->body = (char *)OOM;
        r->len = sizeof(OOM) - 1;
        r->is_static = 1;
        return;
    }
    r->body = body;
    r->len = strlen(body);
}

/* The answer o (a report layer's object) on one line; frees o. */
static void reply_json(bike_serve_response *r, int status, bike_json *o)
{
    char *text = bike_json_line(o);

    bike_json_free(o);
    reply(r, status, text);
}

static void reply_error(bike_serve_response *r, int status, const char *msg)
{
    reply_json(r, status, bike_report_api_error(status, msg));
}

/* HTTP status of a failed call: bad input 400, a file that is not there
 * 404, the numerical work failed 422, the file system or memory 500. */
static int http_status(int st)
{
    switch (st) {
    case BIKE_ENOTFOUND:
        return 404;
    case BIKE_EFAIL:
        return 422;
    case BIKE_EIO:
    case BIKE_ENOMEM:
        return 500;
    default:
        return 400;
    }
}

static void reply_status(bike_serve_response *r, int st, const bike_err *e)
{
    reply_error(r, http_status(st), e->msg);
}

void bike_serve_response_free(bike_serve_response *r)
{
    if (!r->is_static) {
        free(r->body);
    }
    r->body = NULL;
    r->len = 0;
}

static const char *arg(const bike_serve_request *q, const char *key)
{
    size_t i;

    for (i = 0; i < q->nargs; i++) {
        if (strcmp(q->args[i].key, key) == 0) {
            return (q->args[i].value != NULL) ? q->args[i].value : "";
        }
    }
    return NULL;
}

static double now_s(void)
{
    struct timespec t;
    clock_gettime(CLOCK_MONOTONIC, &t);
    return (double)t.tv_sec + 1e-9 * (double)t.tv_nsec;
}

static double since(const struct timespec *t0)
{
    struct timespec t;
    clock_gettime(CLOCK_MONOTONIC, &t);
    return (double)(t.tv_sec - t0->tv_sec) +
           1e-9 * (double)(t.tv_nsec - t0->tv_nsec);
}

/* Replaces every "PREFIX/" in msg by "" (absolute folder paths out of the
 * config loader's messages). */
static void strip_prefix(char *msg, const char *prefix)
{
    size_t n = strlen(prefix);
    char *at;

    if (n == 0) {
        return;
    }
    while ((at = strstr(msg, prefix)) != NULL) {
        if (at[n] != '/') {
            break;
        }
        memmove(at, at + n + 1, strlen(at + n + 1) + 1);
    }
}

static int is_config_name(const char *name)
{
    size_t i;

    for (i = 0; i < NCONFIG_DIRS; i++) {
        if (strncmp(name, CONFIG_DIRS[i], strlen(CONFIG_DIRS[i])) == 0) {
            return 1;
        }
    }
    return 0;
}

/* ---- designs and configs ------------------------------------------------ */

static int load_design(bike_serve *s, const char *file, bike_design *d,
                       bike_err *err)
{
    char *text;
    size_t len;
    int st = bike_folder_read(s->folder, file, &text, &len, err);

    if (st == BIKE_OK) {
        st = bike_io_parse_design(text, len, file, d, err);
        free(text);
    }
    return st;
}

/* Loads a search config (text, named `label` in messages; file is its
 * name in the folder, or NULL when posted) whose base design must be a
 * file of the folder: "base" is resolved lexically against the config's
 * folder, checked by the folder's rules (no "..", no links), read through
 * the folder's descriptor as the config was (so both come from the same
 * folder, wherever it has been moved since) and handed to the config
 * loader.  base_file gets the base's name in the folder. */
static int load_config(bike_serve *s, const char *file, const char *label,
                       const char *text, size_t len, bike_search_file *sf,
                       char *base_file, size_t cap, bike_err *err)
{
    char base[512];
    bike_design *bd = NULL;
    int st;

    base_file[0] = '\0';
    if (bike_api_config_base(text, len, base, sizeof(base))) {
        bike_err e2;
        bd = malloc(sizeof(*bd));
        if (bd == NULL) {
            return bike_err_set(err, BIKE_ENOMEM, "out of memory");
        }
        st = bike_folder_resolve((file != NULL) ? file : "config.json", base,
                                 base_file, cap, &e2);
        if (st == BIKE_OK) {
            st = load_design(s, base_file, bd, &e2);
        }
        if (st != BIKE_OK) {
            free(bd);
            return bike_err_set(err, (st == BIKE_ENOMEM) ? st : BIKE_EINVAL,
                                "%s: \"base\": %s (the base design must be "
                                "a file of the designs folder)",
                                label, e2.msg);
        }
    }
    /* Without "base" the loader says it is missing. */
    st = (bd != NULL)
             ? bike_io_parse_search_base(text, len, label, bd, sf, err)
             : bike_io_parse_search(text, len, label, sf, err);
    free(bd);
    if (st != BIKE_OK) {
        strip_prefix(err->msg, s->folder_abs);
        st = (st == BIKE_ENOMEM) ? st : BIKE_EINVAL;
    } else if (base_file[0] != '\0') {
        /* The base by its name in the folder, not the absolute path the
         * loader read it from (a result's "base"). */
        (void)snprintf(sf->base_path, sizeof(sf->base_path), "%s",
                       base_file);
    }
    return st;
}

static void h_designs(bike_serve *s, const bike_serve_request *q,
                      bike_serve_response *r)
{
    char **names = NULL;
    size_t n = 0, i, k = 0;
    bike_report_api_entry *e = NULL;
    bike_design *d = NULL;
    char (*msg)[BIKE_ERR_MSG] = NULL;
    bike_search_file *sf = NULL;
    bike_err err;
    int st;

    (void)q;
    st = bike_folder_list(s->folder, &names, &n, &err);
    if (st != BIKE_OK) {
        reply_status(r, st, &err);
        return;
    }
    e = calloc(n + 1, sizeof(*e));
    d = calloc(n + 1, sizeof(*d));
    msg = calloc(n + 1, sizeof(*msg));
    sf = malloc(sizeof(*sf));
    if ((e == NULL) || (d == NULL) || (msg == NULL) || (sf == NULL)) {
        reply_error(r, 500, "out of memory");
        goto done;
    }
    for (i = 0; i < n; i++) {
        char *text;
        size_t len;
        char base_file[BIKE_FOLDER_MAX_NAME + 1];
        if ((strncmp(names[i], "studies/", 8) == 0) ||
            (strncmp(names[i], "parts/", 6) == 0)) {
            continue; /* study configs and parts files: not for the page */
        }
        e[k].file = names[i];
        e[k].error = "";
        st = bike_folder_read(s->folder, names[i], &text, &len, &err);
        if ((st == BIKE_OK) && is_config_name(names[i])) {
            st = load_config(s, names[i], names[i], text, len, sf,
                             base_file, sizeof(base_file), &err);
            if (st == BIKE_OK) {
                (void)snprintf(d[k].name, sizeof(d[k].name), "%s",
                               sf->name);
                (void)snprintf(d[k].description, sizeof(d[k].description),
                               "%s", sf->description);
            }
            e[k].kind = "config";
        } else if (st == BIKE_OK) {
            st = bike_io_parse_design(text, len, names[i], &d[k], &err);
            e[k].kind = "design";
        }
        free(text);
        if (st == BIKE_OK) {
            e[k].name = d[k].name;
            e[k].description = d[k].description;
        } else {
            (void)snprintf(msg[k], sizeof(msg[k]), "%s", err.msg);
            e[k].kind = "invalid";
            e[k].error = msg[k];
        }
        k++;
    }
    reply_json(r, 200, bike_report_api_list(e, k));
done:
    free(e);
    free(d);
    free(msg);
    free(sf);
    bike_folder_list_free(names, n);
}

/* The "file" argument, checked; replies 400 and returns NULL when it is
 * missing or bad. */
static const char *file_arg(const bike_serve_request *q,
                            bike_serve_response *r)
{
    const char *f = arg(q, "file");
    bike_err err;

    if (f == NULL) {
        reply_error(r, 400, "request: \"file\": missing query argument "
                            "(?file=NAME.json)");
        return NULL;
    }
    if (bike_folder_check_name(f, &err) != BIKE_OK) {
        reply_error(r, 400, err.msg);
        return NULL;
    }
    return f;
}

static void h_design_get(bike_serve *s, const bike_serve_request *q,
                         bike_serve_response *r)
{
    const char *f = file_arg(q, r);
    bike_design d;
    bike_err err;
    int st;

    if (f == NULL) {
        return;
    }
    st = load_design(s, f, &d, &err);
    if (st != BIKE_OK) {
        reply_status(r, st, &err);
        return;
    }
    reply_json(r, 200, bike_report_api_design(f, &d));
}

/* What this server wrote as file, or NULL. */
static written_file *was_written(bike_serve *s, const char *file)
{
    size_t i;

    for (i = 0; i < s->nwritten; i++) {
        if (strcmp(s->written[i].name, file) == 0) {
            return &s->written[i];
        }
    }
    return NULL;
}

/* Remembers that this server wrote file as stamp (w: its entry, or NULL
 * for a new one; beyond MAX_WRITTEN names it is forgotten: saving again
 * then needs "overwrite"). */
static void remember_written(bike_serve *s, written_file *w, const char *file,
                             const bike_folder_stamp *stamp)
{
    if ((w == NULL) && (s->nwritten < MAX_WRITTEN)) {
        char *name = malloc(strlen(file) + 1);
        if (name == NULL) {
            return;
        }
        strcpy(name, file);
        w = &s->written[s->nwritten++];
        w->name = name;
    }
    if (w != NULL) {
        w->stamp = *stamp;
    }
}

/* Whether a save may go on onto what is there (cur): 0, or the 409 of a
 * name that is a folder, or that exists and is not this server's file as
 * it wrote it (unless overwrite). */
static int save_refused(const bike_folder_stamp *cur, const written_file *w,
                        int overwrite, const char *file, bike_err *err)
{
    if (cur->kind == BIKE_FOLDER_NONE) {
        return 0;
    }
    if (cur->kind == BIKE_FOLDER_DIR) {
        (void)bike_err_exists(err, BIKE_EINVAL, file,
                              "is a folder, not a design file (not "
                              "replaced)");
        return 1;
    }
    if (overwrite || ((w != NULL) && bike_folder_stamp_same(&w->stamp, cur))) {
        return 0;
    }
    if (w != NULL) {
        (void)bike_err_exists(err, BIKE_EINVAL, file,
                              "changed since this server wrote it (edited, "
                              "or replaced%s): send \"overwrite\": true to "
                              "replace it",
                              (cur->kind == BIKE_FOLDER_LINK) ? " by a link"
                                                              : "");
    } else {
        (void)bike_err_exists(err, BIKE_EINVAL, file,
                              "exists already and was not written by this "
                              "server (send \"overwrite\": true to replace "
                              "it)");
    }
    return 1;
}

static void h_design_save(bike_serve *s, const bike_serve_request *q,
                          bike_serve_response *r)
{
    bike_api_save_req rq;
    bike_folder_stamp cur, now;
    written_file *w;
    bike_err err;
    char *text;
    int st;

    st = bike_api_parse_save(q->body, q->body_len, &rq, &err);
    if (st != BIKE_OK) {
        reply_status(r, st, &err);
        return;
    }
    if (is_config_name(rq.file)) {
        (void)bike_err_file(&err, BIKE_EINVAL, rq.file,
                            "designs are not saved in searches/ or studies/ "
                            "(those folders hold configs)");
        reply_error(r, 400, err.msg);
        return;
    }
    text = bike_io_design_json(&rq.d);
    if (text == NULL) {
        reply_error(r, 500, "out of memory");
        return;
    }
    pthread_mutex_lock(&s->lock);
    st = bike_folder_stat(s->folder, rq.file, &cur, &err);
    if (st != BIKE_OK) {
        pthread_mutex_unlock(&s->lock);
        free(text);
        reply_status(r, st, &err);
        return;
    }
    w = was_written(s, rq.file);
    if (save_refused(&cur, w, rq.overwrite, rq.file, &err)) {
        pthread_mutex_unlock(&s->lock);
        free(text);
        reply_error(r, 409, err.msg);
        return;
    }
    st = bike_folder_write_stamped(s->folder, rq.file, text, strlen(text),
                                   cur.kind != BIKE_FOLDER_NONE, &now, &err);
    if (st == BIKE_OK) {
        remember_written(s, w, rq.file, &now);
    }
    pthread_mutex_unlock(&s->lock);
    free(text);
    if (st != BIKE_OK) {
        /* EINVAL here: someone made the file since the check above. */
        reply_error(r, (err.kind == BIKE_ERR_EXISTS) ? 409 : http_status(st),
                    err.msg);
        return;
    }
    reply_json(r, 200,
               bike_report_api_saved(rq.file, cur.kind != BIKE_FOLDER_NONE));
}

static void h_config_get(bike_serve *s, const bike_serve_request *q,
                         bike_serve_response *r)
{
    const char *f = file_arg(q, r);
    char base_file[BIKE_FOLDER_MAX_NAME + 1];
    bike_search_file *sf;
    bike_err err;
    char *text;
    size_t len;
    int st;

    if (f == NULL) {
        return;
    }
    st = bike_folder_read(s->folder, f, &text, &len, &err);
    if (st != BIKE_OK) {
        reply_status(r, st, &err);
        return;
    }
    sf = malloc(sizeof(*sf));
    if (sf == NULL) {
        free(text);
        reply_error(r, 500, "out of memory");
        return;
    }
    st = load_config(s, f, f, text, len, sf, base_file, sizeof(base_file),
                     &err);
    free(text);
    if (st != BIKE_OK) {
        reply_status(r, st, &err);
    } else {
        reply_json(r, 200, bike_report_api_config(f, base_file, sf));
    }
    free(sf);
}

static void h_params(bike_serve *s, const bike_serve_request *q,
                     bike_serve_response *r)
{
    (void)s;
    (void)q;
    reply_json(r, 200,
               bike_report_api_params(BIKE_API_QUANTITIES, BIKE_API_NQUANT));
}

/* ---- eig, sim, gains ------------------------------------------------- */

_Static_assert((BIKE_API_MAX_APPLY <= BIKE_QUANT_MAX_VARS) &&
                   (BIKE_API_NQUANT <= BIKE_QUANT_MAX_VARS),
               "the request's quantities fit a bike_quant_map");

/* Sets the quantities of the request on the design, as a search would
 * (bike_quant_apply), and checks the result. */
static int apply_quantities(bike_api_eig_req *rq, bike_err *err)
{
    bike_quant_map m;
    bike_params base = rq->d.p;
    size_t i;
    int st;

    if (rq->napply == 0) {
        return BIKE_OK;
    }
    memset(&m, 0, sizeof(m));
    bike_io_design_quant_rider(&rq->d, &m.rider);
    m.n = rq->napply;
    for (i = 0; i < rq->napply; i++) {
        st = bike_quant_var_resolve(rq->apply_name[i], &m.v[i], err);
        if (st != BIKE_OK) {
            return st;
        }
    }
    bike_quant_apply(&base, &m, rq->apply_value, &rq->d.p);
    st = bike_params_check(&rq->d.p, err);
    if (st != BIKE_OK) {
        bike_err_prefix(err, "design (after \"apply\")");
    }
    return st;
}

/* The values of the page's quantities (NAN where undefined). */
static void quantities(const bike_params *p, double q[BIKE_API_NQUANT])
{
    bike_quant_map m;
    size_t i;

    memset(&m, 0, sizeof(m));
    m.n = BIKE_API_NQUANT;
    for (i = 0; i < BIKE_API_NQUANT; i++) {
        (void)bike_quant_var_resolve(BIKE_API_QUANTITIES[i], &m.v[i], NULL);
    }
    bike_quant_read(p, &m, q);
}

/* As `bikedesign eig --eigenvalues` (the same app entry, bike_run_eig,
 * with the sweep's cross-check): its --json object and, for the page, the
 * design after "apply", its quantities and totals, the time taken. */
static void h_eig(bike_serve *s, const bike_serve_request *q,
                  bike_serve_response *r)
{
    bike_api_eig_req rq;
    bike_run_eig_req er;
    bike_run_eig_res e;
    double quant[BIKE_API_NQUANT], t0 = now_s(), ms = 0.0;
    bike_model m;
    bike_err err;
    int st;

    (void)s;
    memset(&e, 0, sizeof(e));
    st = bike_api_parse_eig(q->body, q->body_len, &rq, &err);
    if (st == BIKE_OK) {
        st = apply_quantities(&rq, &err);
    }
    if (st == BIKE_OK) {
        st = bike_model_from_params(&rq.d.p, &m, &err);
        if (st != BIKE_OK) {
            bike_err_prefix(&err, "design");
        }
    }
    if (st == BIKE_OK) {
        bike_run_eig_defaults(&er);
        er.m = &m;
        er.d = &rq.d;
        er.from = rq.from;
        er.to = rq.to;
        er.points = rq.points;
        er.law = rq.has_law ? &rq.law : NULL;
        st = bike_run_eig(&er, &e, &err);
        ms = 1e3 * (now_s() - t0);
        if (st == BIKE_EFAIL) {
            bike_err_prefix(&err, "design");
        }
    }
    if (st != BIKE_OK) {
        reply_status(r, st, &err);
    } else {
        bike_json *o = bike_report_json_eig(&rq.d, NULL, &er, &e, 1, NULL);
        quantities(&rq.d.p, quant);
        bike_report_json_eig_page(o, &rq.d, BIKE_API_QUANTITIES, quant,
                                  BIKE_API_NQUANT,
                                  bike_quant_value(&rq.d.p,
                                                   BIKE_QUANT_FORK_OFFSET),
                                  ms);
        reply_json(r, 200, o);
    }
    bike_run_eig_free(&e);
}

/* The error of a nonlinear run that could not start: one at the model's
 * key "x0" (bike_sim_whipple_start) is the request's key, anything else (a
 * design the model cannot take) the design's. */
static void nonlinear_error(bike_err *err)
{
    if ((err->kind == BIKE_ERR_KEY) && (strcmp(err->key, "x0") == 0)) {
        char rule[BIKE_ERR_MSG];
        (void)snprintf(rule, sizeof(rule), "%s", bike_err_rule(err));
        (void)bike_err_key(err, BIKE_EINVAL, "x0", "%s", rule);
        bike_err_prefix(err, "request");
    } else {
        bike_err_prefix(err, "design");
    }
}

/* As `bikedesign sim` (the same app entry, bike_run_sim, linear or
 * nonlinear): its --json object and the rows. */
static void h_sim(bike_serve *s, const bike_serve_request *q,
                  bike_serve_response *r)
{
    bike_api_sim_req *rq = malloc(sizeof(*rq));
    bike_response *res = calloc(1, sizeof(*res));
    bike_run_sim_req sr;
    bike_model m;
    bike_err err;
    int st;

    (void)s;
    if ((rq == NULL) || (res == NULL)) {
        reply_error(r, 500, "out of memory");
        free(rq);
        free(res);
        return;
    }
    st = bike_api_parse_sim(q->body, q->body_len, rq, &err);
    if (st == BIKE_OK) {
        st = bike_model_from_params(&rq->d.p, &m, &err);
        if (st != BIKE_OK) {
            bike_err_prefix(&err, "design");
        }
    }
    if (st == BIKE_OK) {
        bike_run_sim_defaults(&sr);
        sr.m = &m;
        sr.p = &rq->d.p;
        sr.nonlinear = rq->nonlinear;
        sr.hold_speed = rq->hold_speed;
        sr.o = rq->o;
        sr.law = (rq->has_law && (rq->law.gain.n > 1)) ? &rq->law : NULL;
        st = bike_run_sim(&sr, res, &err);
        if (rq->nonlinear && (st == BIKE_EINVAL)) {
            nonlinear_error(&err);
        }
    }
    if (st != BIKE_OK) {
        reply_status(r, st, &err);
    } else {
        /* A failed integration is shown too ("failed", its rows). */
        bike_json *o = bike_report_json_sim(&rq->d, NULL, &sr.o, res, NULL);
        bike_report_json_sim_rows(o, &res->run);
        reply_json(r, 200, o);
    }
    bike_response_free(res);
    free(res);
    free(rq);
}

/* As `bikedesign gains` (the same app entry, bike_run_gains): its --json
 * object and, for the page's figure, the root locus. */
static void h_gains(bike_serve *s, const bike_serve_request *q,
                    bike_serve_response *r)
{
    bike_api_gains_req rq;
    bike_run_gains_req gr;
    bike_gain *g = calloc(1, sizeof(*g));
    bike_model m;
    bike_err err;
    int st;

    (void)s;
    if (g == NULL) {
        reply_error(r, 500, "out of memory");
        return;
    }
    st = bike_api_parse_gains(q->body, q->body_len, &rq, &err);
    if (st == BIKE_OK) {
        st = bike_model_from_params(&rq.d.p, &m, &err);
        if (st != BIKE_OK) {
            bike_err_prefix(&err, "design");
        }
    }
    if (st == BIKE_OK) {
        bike_run_gains_defaults(&gr);
        gr.m = &m;
        gr.speed = rq.speed;
        gr.fb = rq.fb;
        gr.o.max_freq = rq.max_freq;
        st = bike_run_gains(&gr, g, &err);
    }
    if (st != BIKE_OK) {
        reply_status(r, st, &err);
    } else {
        bike_json *o = bike_report_json_gains(&rq.d, NULL, g, NULL);
        bike_report_json_gains_locus(o, &g->rl, BIKE_API_MAX_LOCUS);
        reply_json(r, 200, o);
    }
    bike_gain_free(g);
    free(g);
}

static void h_handling(bike_serve *s, const bike_serve_request *q,
                       bike_serve_response *r)
{
    bike_api_handling_req *rq = calloc(1, sizeof(*rq));
    bike_run_handling_req *hr = calloc(1, sizeof(*hr));
    bike_run_handling_res res;
    bike_model m;
    bike_err err;
    int st;

    (void)s;
    memset(&res, 0, sizeof(res));
    if ((rq == NULL) || (hr == NULL)) {
        free(rq);
        free(hr);
        reply_error(r, 500, "out of memory");
        return;
    }
    st = bike_api_parse_handling(q->body, q->body_len, rq, &err);
    if (st == BIKE_OK) {
        st = bike_model_from_params(&rq->d.p, &m, &err);
        if (st != BIKE_OK) {
            bike_err_prefix(&err, "design");
        }
    }
    if (st == BIKE_OK) {
        bike_run_handling_defaults(hr);
        hr->m = &m;
        hr->p = &rq->d.p;
        memcpy(hr->speeds, rq->speeds, rq->nspeeds * sizeof(double));
        hr->nspeeds = rq->nspeeds;
        st = bike_run_handling(hr, &res, &err);
    }
    if (st != BIKE_OK) {
        reply_status(r, st, &err);
    } else {
        reply_json(r, 200,
                   bike_report_json_handling(&rq->d, NULL, hr, &res, NULL));
    }
    bike_run_handling_free(&res);
    free(rq);
    free(hr);
}

/* ---- the search --------------------------------------------------------- */

static void on_progress(void *ctx, size_t evals, size_t budget, double best)
{
    bike_serve *s = ctx;

    pthread_mutex_lock(&s->lock);
    s->search.evals = evals;
    s->search.budget = budget;
    s->search.best = best;
    pthread_mutex_unlock(&s->lock);
}

static int on_stop(void *ctx)
{
    bike_serve *s = ctx;
    return atomic_load(&s->search.stop);
}

/* The search of the slot, then its winner as `bikedesign search` makes
 * it (bike_winner_run: named, its exact sets, verified), both kept in the
 * slot for the result. */
static void *search_thread(void *arg)
{
    bike_serve *s = arg;
    search_slot *ss = &s->search;
    bike_search_run_opts ro;
    bike_search_result *res = NULL;
    bike_winner *w = NULL;
    bike_err err;
    int st;

    memset(&ro, 0, sizeof(ro));
    ro.threads = ss->sf->threads;
    ro.progress = on_progress;
    ro.progress_ctx = s;
    ro.stop = on_stop;
    ro.stop_ctx = s;
    /* sf, file and t0 are not changed while the search runs (start
     * refuses). */
    st = bike_search_run(&ss->sf->cfg, &ro, &res, &err);
    if ((st == BIKE_OK) && atomic_load(&ss->stop)) {
        /* Cancelled (or the server stopping) as the search ended: no
         * winner is made (its verification takes seconds). */
        st = bike_err_set(&err, BIKE_EFAIL, "the search was stopped");
    }
    if (st == BIKE_OK) {
        w = malloc(sizeof(*w));
        st = (w == NULL)
                 ? bike_err_set(&err, BIKE_ENOMEM, "out of memory")
                 : bike_winner_run(ss->sf,
                                   (ss->file[0] != '\0') ? ss->file : POSTED,
                                   res, since(&ss->t0), w, &err);
    }
    if (res != NULL) {
        /* The score of every evaluation (8 bytes each: 351 MB after 40
         * million) is for the CLI's history.csv; the page's result is the
         * winner's (w), so it goes now, before the result is read. */
        size_t i;
        for (i = 0; i < res->nstarts; i++) {
            free(res->starts[i].history);
            res->starts[i].history = NULL;
        }
    }
    pthread_mutex_lock(&s->lock);
    ss->seconds = since(&ss->t0);
    if (st == BIKE_OK) {
        ss->res = res;
        ss->w = w;
        res = NULL;
        w = NULL;
        ss->evals = ss->res->evaluations;
        ss->state = SEARCH_DONE;
    } else if (atomic_load(&ss->stop)) {
        ss->state = SEARCH_CANCELLED;
    } else {
        ss->state = SEARCH_FAILED;
        (void)snprintf(ss->error, sizeof(ss->error), "%s", err.msg);
    }
    pthread_mutex_unlock(&s->lock);
    bike_winner_free(w);
    free(w);
    bike_search_result_free(res);
    return NULL;
}

/* Joins a finished search thread and frees its result; with the lock
 * held and the state not RUNNING. */
static void search_clear(search_slot *ss)
{
    if (ss->have_thread) {
        pthread_join(ss->tid, NULL);
        ss->have_thread = 0;
    }
    bike_winner_free(ss->w);
    free(ss->w);
    ss->w = NULL;
    bike_search_result_free(ss->res);
    ss->res = NULL;
}

static void status_of(const search_slot *ss,
                      bike_report_api_status *st)
{
    st->state = STATE_NAMES[ss->state];
    st->run = ss->run;
    st->name = (ss->sf != NULL) ? ss->sf->name : "";
    st->file = ss->file;
    st->evaluations = ss->evals;
    st->budget = ss->budget;
    st->best = bike_run_search_best(ss->best);
    st->seconds = (ss->state == SEARCH_RUNNING) ? since(&ss->t0)
                                                : ss->seconds;
    st->error = ss->error;
}

static void h_search_status(bike_serve *s, const bike_serve_request *q,
                            bike_serve_response *r)
{
    bike_report_api_status st;

    (void)q;
    pthread_mutex_lock(&s->lock);
    status_of(&s->search, &st);
    reply_json(r, 200, bike_report_api_search_status(&st));
    pthread_mutex_unlock(&s->lock);
}

/* The config of a start request (posted, or a file of the folder) with
 * the request's overrides, checked, and within the budget
 * (bike_run_search_prepare: the server's threads bounded, no --force);
 * *budget gets its evaluations. */
static int search_config(bike_serve *s, const bike_api_search_req *rq,
                         bike_search_file *sf, size_t *budget,
                         bike_err *err)
{
    char base_file[BIKE_FOLDER_MAX_NAME + 1];
    bike_run_search_req sr;
    bike_run_budget b;
    char *text = NULL;
    size_t len = 0;
    int st;

    if (rq->config != NULL) {
        st = load_config(s, NULL, "config", rq->config, strlen(rq->config),
                         sf, base_file, sizeof(base_file), err);
    } else {
        st = bike_folder_read(s->folder, rq->file, &text, &len, err);
        if (st == BIKE_OK) {
            st = load_config(s, rq->file, rq->file, text, len, sf, base_file,
                             sizeof(base_file), err);
        }
    }
    free(text);
    if (st != BIKE_OK) {
        return st;
    }
    memset(&sr, 0, sizeof(sr));
    sr.have_seed = rq->have_seed;
    sr.seed = rq->seed;
    sr.have_starts = rq->have_starts;
    sr.starts = rq->starts;
    sr.have_evals = rq->have_max_evals;
    sr.max_evals = rq->max_evals;
    sr.have_threads = rq->have_threads;
    sr.threads = rq->threads;
    sr.max_threads = BIKE_API_MAX_SEARCH_THREADS;
    st = bike_run_search_prepare(&sr, sf, &b, err);
    if ((st == BIKE_OK) && !bike_run_search_within(&b)) {
        double cost = bike_run_search_eval_cost(&sf->cfg);
        char how[96] = "";
        if (cost != 1.0) {
            (void)snprintf(how, sizeof(how),
                           " x %.0f points of the sweep scorer", cost);
        }
        st = bike_err_set(err, BIKE_EINVAL,
                          "request: the search needs %.0f evaluations "
                          "(starts x max_evals%s); the server runs at most "
                          "%.0f (use bikedesign search for more)",
                          b.need, how, b.bound);
    }
    *budget = (size_t)b.need;
    return st;
}

/* Starts the search of sf (handed over) on its thread, unless one runs:
 * 202 and its status, or 409. */
static void search_launch(bike_serve *s, bike_search_file *sf,
                          const char *file, size_t budget,
                          bike_serve_response *r)
{
    search_slot *ss = &s->search;
    bike_report_api_status stat;

    pthread_mutex_lock(&s->lock);
    if (ss->state == SEARCH_RUNNING) {
        pthread_mutex_unlock(&s->lock);
        free(sf);
        reply_error(r, 409, "a search is running (one at a time): cancel "
                            "it first (POST /api/search/cancel)");
        return;
    }
    search_clear(ss);
    free(ss->sf);
    ss->sf = sf;
    (void)snprintf(ss->file, sizeof(ss->file), "%s", file);
    ss->evals = 0;
    ss->budget = budget;
    ss->best = (double)NAN;
    ss->error[0] = '\0';
    ss->seconds = 0.0;
    atomic_store(&ss->stop, 0);
    clock_gettime(CLOCK_MONOTONIC, &ss->t0);
    ss->state = SEARCH_RUNNING;
    ss->run++;
    if (pthread_create(&ss->tid, NULL, search_thread, s) != 0) {
        ss->state = SEARCH_FAILED;
        (void)snprintf(ss->error, sizeof(ss->error),
                       "could not start a thread");
        pthread_mutex_unlock(&s->lock);
        reply_error(r, 500, "could not start a thread for the search");
        return;
    }
    ss->have_thread = 1;
    status_of(ss, &stat);
    reply_json(r, 202, bike_report_api_search_status(&stat));
    pthread_mutex_unlock(&s->lock);
}

static void h_search_start(bike_serve *s, const bike_serve_request *q,
                           bike_serve_response *r)
{
    bike_api_search_req rq;
    bike_search_file *sf;
    size_t budget = 0;
    bike_err err;
    int st;

    st = bike_api_parse_search(q->body, q->body_len, &rq, &err);
    if (st != BIKE_OK) {
        reply_status(r, st, &err);
        return;
    }
    sf = malloc(sizeof(*sf));
    st = (sf == NULL) ? bike_err_set(&err, BIKE_ENOMEM, "out of memory")
                      : search_config(s, &rq, sf, &budget, &err);
    if (st != BIKE_OK) {
        free(rq.config);
        free(sf);
        reply_status(r, st, &err);
        return;
    }
    search_launch(s, sf, (rq.config != NULL) ? "" : rq.file, budget, r);
    free(rq.config);
}

static void h_search_cancel(bike_serve *s, const bike_serve_request *q,
                            bike_serve_response *r)
{
    bike_report_api_status st;

    (void)q;
    pthread_mutex_lock(&s->lock);
    if (s->search.state != SEARCH_RUNNING) {
        pthread_mutex_unlock(&s->lock);
        reply_error(r, 409, "no search is running");
        return;
    }
    atomic_store(&s->search.stop, 1);
    status_of(&s->search, &st);
    st.state = "cancelling";
    reply_json(r, 202, bike_report_api_search_status(&st));
    pthread_mutex_unlock(&s->lock);
}

/* The object of `bikedesign search --json` (without the result folder's
 * keys) and the page's keys beside it. */
static void h_search_result(bike_serve *s, const bike_serve_request *q,
                            bike_serve_response *r)
{
    search_slot *ss = &s->search;
    bike_report_api_status st;
    char msg[BIKE_ERR_MSG + 64];
    bike_json *o;

    (void)q;
    pthread_mutex_lock(&s->lock);
    status_of(ss, &st);
    if (ss->state != SEARCH_DONE) {
        pthread_mutex_unlock(&s->lock);
        (void)snprintf(msg, sizeof(msg), "no result: the search is %s%s%s",
                       (st.run == 0) ? "not started" : st.state,
                       (st.error[0] != '\0') ? ": " : "", st.error);
        reply_error(r, 409, msg);
        return;
    }
    o = bike_report_search_json(ss->w, NULL);
    bike_report_api_search_page(o, ss->w, &st);
    reply_json(r, 200, o);
    pthread_mutex_unlock(&s->lock);
}

void bike_serve_search_stop(bike_serve *s)
{
    int running;

    pthread_mutex_lock(&s->lock);
    running = (s->search.state == SEARCH_RUNNING);
    atomic_store(&s->search.stop, running ? 1 : 0);
    pthread_mutex_unlock(&s->lock);
    if (s->search.have_thread) {
        pthread_join(s->search.tid, NULL);
        pthread_mutex_lock(&s->lock);
        s->search.have_thread = 0;
        pthread_mutex_unlock(&s->lock);
    }
}

/* ---- routing ------------------------------------------------------------ */

typedef void (*handler_fn)(bike_serve *s, const bike_serve_request *q,
                           bike_serve_response *r);

typedef struct route {
    const char *path;
    const char *method;
    handler_fn fn;
} route;

static const route ROUTES[] = {
    {"/api/params", "GET", h_params},
    {"/api/designs", "GET", h_designs},
    {"/api/design", "GET", h_design_get},
    {"/api/design", "POST", h_design_save},
    {"/api/config", "GET", h_config_get},
    {"/api/eig", "POST", h_eig},
    {"/api/sim", "POST", h_sim},
    {"/api/gains", "POST", h_gains},
    {"/api/handling", "POST", h_handling},
    {"/api/search", "GET", h_search_status},
    {"/api/search/start", "POST", h_search_start},
    {"/api/search/cancel", "POST", h_search_cancel},
    {"/api/search/result", "GET", h_search_result},
};
#define NROUTES (sizeof(ROUTES) / sizeof(ROUTES[0]))

/* The Host header names one of the server's hosts and its port (which
 * it may leave out when it is 80, as browsers do). */
static int host_ok(const bike_serve *s, const char *host)
{
    char name[BIKE_SERVE_HOST_MAX + 1];
    long port;
    size_t i;

    if ((host == NULL) ||
        (bike_serve_host_split(host, name, sizeof(name), &port) != 0) ||
        ((port < 0) ? (s->opts.port != 80) : ((unsigned long)port !=
                                              s->opts.port))) {
        return 0;
    }
    for (i = 0; i < s->nhosts; i++) {
        if (strcmp(s->hosts[i], name) == 0) {
            return 1;
        }
    }
    return 0;
}

/* No Origin (not a browser's cross-origin request), or "http://" and the
 * host and port of the Host header (which host_ok accepted). */
static int origin_ok(const char *origin, const char *host)
{
    char a[BIKE_SERVE_HOST_MAX + 1], b[BIKE_SERVE_HOST_MAX + 1];
    long pa, pb;

    if (origin == NULL) {
        return 1;
    }
    if ((host == NULL) || (strncasecmp(origin, "http://", 7) != 0) ||
        (bike_serve_host_split(origin + 7, a, sizeof(a), &pa) != 0) ||
        (bike_serve_host_split(host, b, sizeof(b), &pb) != 0)) {
        return 0;
    }
    return (strcmp(a, b) == 0) &&
           (((pa < 0) ? 80 : pa) == ((pb < 0) ? 80 : pb));
}

static void serve_asset(const char *path, bike_serve_response *r)
{
    size_t i;

    if (strcmp(path, "/") == 0) {
        path = "/index.html";
    }
    for (i = 0; i < bike_serve_nassets; i++) {
        if (strcmp(bike_serve_assets[i].path, path) == 0) {
            r->status = 200;
            r->type = bike_serve_assets[i].type;
            r->body = (char *)bike_serve_assets[i].data;
            r->len = bike_serve_assets[i].len;
            r->is_static = 1;
            r->allow = NULL;
            return;
        }
    }
    reply_error(r, 404, "no such page");
}

/* The route of (path, method): a HEAD is a GET; NULL when none.
 * *known is 1 when the path has a route for another method. */
static const route *find_route(const char *path, const char *method,
                               int *known)
{
    int is_get = (strcmp(method, "GET") == 0) || (strcmp(method, "HEAD") == 0);
    size_t i;

    *known = 0;
    for (i = 0; i < NROUTES; i++) {
        if (strcmp(ROUTES[i].path, path) != 0) {
            continue;
        }
        *known = 1;
        if ((strcmp(ROUTES[i].method, method) == 0) ||
            (is_get && (strcmp(ROUTES[i].method, "GET") == 0))) {
            return &ROUTES[i];
        }
    }
    return NULL;
}

int bike_serve_heavy(const bike_serve_request *q)
{
    return (q->method != NULL) && (q->path != NULL) &&
           (strcmp(q->method, "POST") == 0) &&
           ((strcmp(q->path, "/api/sim") == 0) ||
            (strcmp(q->path, "/api/handling") == 0));
}

int bike_serve_precheck(bike_serve *s, const bike_serve_request *q,
                        bike_serve_response *r)
{
    const route *rt;
    int known;

    memset(r, 0, sizeof(*r));
    if ((q->method == NULL) || (q->path == NULL)) {
        reply_error(r, 400, "request: no method or path");
        return 1;
    }
    if (!host_ok(s, q->host)) {
        reply_error(r, 403, s->host_rule);
        return 1;
    }
    if (!origin_ok(q->origin, q->host)) {
        reply_error(r, 403, "request: cross-origin requests are refused");
        return 1;
    }
    rt = find_route(q->path, q->method, &known);
    if ((rt != NULL) && (strcmp(rt->method, "POST") == 0) &&
        ((q->content_type == NULL) ||
         (strncasecmp(q->content_type, JSON_TYPE, sizeof(JSON_TYPE) - 1) !=
          0))) {
        reply_error(r, 415, "request: the body must be JSON "
                            "(Content-Type: application/json)");
        return 1;
    }
    return 0;
}

void bike_serve_handle(bike_serve *s, const bike_serve_request *q,
                       bike_serve_response *r)
{
    const char *method = q->method, *path = q->path;
    const route *rt;
    char msg[256];
    size_t i;
    int path_known = 0, is_get;

    if (bike_serve_precheck(s, q, r)) {
        return;
    }
    is_get = (strcmp(method, "GET") == 0) || (strcmp(method, "HEAD") == 0);
    if (q->too_many_args) {
        (void)snprintf(msg, sizeof(msg),
                       "request: more than %d query arguments",
                       BIKE_SERVE_MAX_ARGS);
        reply_error(r, 400, msg);
        return;
    }
    if (strncmp(path, "/api/", 5) != 0) {
        if (!is_get) {
            reply_error(r, 405, "request: pages are read with GET");
            r->allow = "GET, HEAD";
            return;
        }
        serve_asset(path, r);
        return;
    }
    rt = find_route(path, method, &path_known);
    if (rt != NULL) {
        rt->fn(s, q, r);
        return;
    }
    if (path_known) {
        int get = 0, post = 0;
        for (i = 0; i < NROUTES; i++) {
            if (strcmp(ROUTES[i].path, path) == 0) {
                get = get || (strcmp(ROUTES[i].method, "GET") == 0);
                post = post || (strcmp(ROUTES[i].method, "POST") == 0);
            }
        }
        (void)snprintf(msg, sizeof(msg), "request: %.16s is not allowed on "
                                         "%.64s (allowed: %s)",
                       method, path,
                       (get && post) ? "GET, POST" : (get ? "GET" : "POST"));
        reply_error(r, 405, msg);
        r->allow = (get && post) ? "GET, HEAD, POST"
                                 : (get ? "GET, HEAD" : "POST");
        return;
    }
    (void)snprintf(msg, sizeof(msg), "request: no such route: %.16s %.96s",
                   method, path);
    reply_error(r, 404, msg);
}

/* ---- life cycle --------------------------------------------------------- */

static void bike_serve_free_hosts(bike_serve *s)
{
    size_t i;

    for (i = 0; i < s->nhosts; i++) {
        free(s->hosts[i]);
    }
    free(s->hosts);
    s->hosts = NULL;
    s->nhosts = 0;
}

/* The hosts of o into s, and the rule a foreign Host is told: the hosts
 * themselves when they are few. */
static int copy_hosts(bike_serve *s, const bike_serve_opts *o,
                      bike_err *err)
{
    char *at = s->host_rule, *end = s->host_rule + sizeof(s->host_rule);
    size_t i;

    s->hosts = calloc(o->nhosts + 1, sizeof(*s->hosts));
    if (s->hosts == NULL) {
        return bike_err_set(err, BIKE_ENOMEM, "out of memory");
    }
    for (i = 0; i < o->nhosts; i++) {
        s->hosts[i] = malloc(strlen(o->hosts[i]) + 1);
        if (s->hosts[i] == NULL) {
            return bike_err_set(err, BIKE_ENOMEM, "out of memory");
        }
        strcpy(s->hosts[i], o->hosts[i]);
        s->nhosts++;
    }
    at += snprintf(at, (size_t)(end - at),
                   "request: the Host header must name this server");
    if ((o->nhosts == 0) || (o->nhosts > 4)) {
        (void)snprintf(at, (size_t)(end - at),
                       " (one of this machine's addresses, localhost or a "
                       "name given with --allow-host) and its port %u%s",
                       o->port, (o->port == 80) ? " (or no port)" : "");
        return BIKE_OK;
    }
    for (i = 0; (i < o->nhosts) && (at < end); i++) {
        int v6 = (strchr(o->hosts[i], ':') != NULL);
        at += snprintf(at, (size_t)(end - at), "%s%s%s%s:%u",
                       (i == 0) ? ": " : " or ", v6 ? "[" : "", o->hosts[i],
                       v6 ? "]" : "", o->port);
    }
    if ((o->port == 80) && (at < end)) {
        (void)snprintf(at, (size_t)(end - at), " (the port may be left out)");
    }
    return BIKE_OK;
}

int bike_serve_new(bike_folder *folder, const bike_serve_opts *o,
                   bike_serve **out, bike_err *err)
{
    bike_serve *s = calloc(1, sizeof(*s));
    int st;

    *out = NULL;
    if (s == NULL) {
        return bike_err_set(err, BIKE_ENOMEM, "out of memory");
    }
    s->folder = folder;
    s->opts = *o;
    s->opts.hosts = NULL;
    st = bike_folder_abspath(folder, s->folder_abs, sizeof(s->folder_abs),
                             err);
    if (st == BIKE_OK) {
        st = copy_hosts(s, o, err);
    }
    if (st != BIKE_OK) {
        bike_serve_free_hosts(s);
        free(s);
        return st;
    }
    pthread_mutex_init(&s->lock, NULL);
    atomic_init(&s->search.stop, 0);
    s->search.best = (double)NAN;
    *out = s;
    return BIKE_OK;
}

void bike_serve_free(bike_serve *s)
{
    size_t i;

    if (s == NULL) {
        return;
    }
    bike_serve_search_stop(s);
    bike_winner_free(s->search.w);
    free(s->search.w);
    bike_search_result_free(s->search.res);
    free(s->search.sf);
    for (i = 0; i < s->nwritten; i++) {
        free(s->written[i].name);
    }
    bike_serve_free_hosts(s);
    pthread_mutex_destroy(&s->lock);
    free(s);
}
