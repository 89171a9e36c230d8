/* cmd_search.c: `bikedesign search CONFIG.json`: the buildable bicycle that
 * is self-stable from the lowest speed, and its verification report (the
 * search is core/search, the verification app/verify and app/winner, the
 * files report/report_search). */
#define _POSIX_C_SOURCE 200809L
#include "bike_cli.h"
#include "bike_cli_opt.h"
#include "bike_doc.h"
#include "bike_io.h"
#include "bike_io_json.h"
#include "bike_io_search.h"
#include "bike_report_search.h"
#include "bike_run.h"
#include "bike_search.h"
#include "bike_text.h"
#include "bike_winner.h"

#include <math.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>
#include <unistd.h>

static const char USAGE[] =
    "bikedesign search CONFIG.json [--out DIR] [--seed N] [--starts N]\n"
    "                         [--max-evals N] [--threads N] [--quiet] "
    "[--json]";

static const char ABOUT[] =
    "Searches the design variables of CONFIG.json (bounds, "
    "constraints,\nobjective, NLopt algorithms: see "
    "designs/searches/lowspeed.json) for\nthe bicycle that is "
    "self-stable from the lowest speed, verifies the winner and "
    "writes\nbest.json, summary.json, history.csv, "
    "eigenvalues.png/.svg/.pdf,\ngeometry.png/.svg/.pdf and "
    "report.md into DIR.  Verification: time\nresponses without "
    "control inside the stable range and just below it\n"
    "(sim_inside.*, sim_below.*, or sim_<v>ms.* for verify."
    "sim_speeds) and the\ngains of verify.gains (default: "
    "roll-rate feedback at 2 m/s, or at half\nthe winner's weave "
    "speed if lower, and roll-angle feedback at 8 m/s, or\n2 m/s "
    "above its capsize speed if lower) where the winner is not\n"
    "self-stable (gains_<feedback>_<v>ms_rootlocus.*,\n"
    "_gains.*, _simulation.*); the nonlinear bicycle from the "
    "start\nx0 = [5 deg, -2 deg, 0, 0] inside the range and just below and "
    "above it\n"
    "(nl_inside.*, nl_below.*,\nnl_above.*, each with _path.*) and "
    "the largest roll-rate kick it recovers\nfrom, beside the base "
    "design's.  A winner that fails verification is\nreported as "
    "such (summary.json \"verification\": {\"passed\": false}).";

static const char EPILOGUE[] =
    "Exit: 0 a self-stable design was found and verified (a "
    "requirement it\ndoes not meet, e.g. no gain within the "
    "bandwidth at a listed speed, is a\nwarning: a property of the "
    "design, not a failed verification), 1 none\nwas found (the "
    "constraint or objective the best candidate fails is\nnamed) or "
    "the winner failed its verification (the results are written\n"
    "and report.md says why), 2 bad usage or input (nothing is "
    "written).";

typedef struct search_args {
    unsigned formats; /* figure formats (BIKE_PLOT_*) */
    const char *path, *outdir;
    size_t seed;
    bike_run_search_req rq; /* the overrides of the config */
    int json, quiet, force;
    char defout[256];
} search_args;

static int parse(int argc, char **argv, search_args *a)
{
    const bike_opt opts[] = {
        {.name = "--out", .kind = BIKE_OPT_STRING, .arg = "DIR",
         .show = "results/<config name>", .help = "result folder",
         .target = &a->outdir, .rule = "needs a folder"},
        bike_cli_opt_formats(&a->formats),
        bike_cli_opt_force(BIKE_CLI_FORCE_OUT "; and allow more than "
                           BIKE_STR(BIKE_RUN_SEARCH_EVALS_BOUND)
                           " evaluations in all (starts x max_evals)",
                           &a->force),
        {.name = "--seed", .kind = BIKE_OPT_SIZE, .arg = "N",
         .help = "seed of the search (overrides the config)",
         .target = &a->seed, .given = &a->rq.have_seed, .lo = 0,
         .hi = 4294967295u},
        {.name = "--starts", .kind = BIKE_OPT_SIZE, .arg = "N",
         .help = "number of starts", .target = &a->rq.starts,
         .given = &a->rq.have_starts, .lo = 1, .hi = BIKE_SEARCH_MAX_STARTS},
        {.name = "--max-evals", .kind = BIKE_OPT_SIZE, .arg = "N",
         .help = "evaluations per start", .target = &a->rq.max_evals,
         .given = &a->rq.have_evals, .lo = 10, .hi = BIKE_SEARCH_MAX_BUDGET},
        {.name = "--threads", .kind = BIKE_OPT_SIZE, .arg = "N",
         .help = "worker threads (the result does not depend on it)",
         .target = &a->rq.threads, .given = &a->rq.have_threads, .lo = 1,
         .hi = 64},
        {.name = "--quiet", .kind = BIKE_OPT_FLAG, .help = "no progress line",
         .target = &a->quiet},
        bike_cli_opt_json("print the result as one JSON object on stdout",
                          &a->json),
    };
    /* The objectives and constraints from their tables (the report
     * layer words them). */
    char *goals = bike_report_search_goals_help();
    bike_text epi = BIKE_TEXT_INIT;
    bike_cli_spec spec = {"search", USAGE, ABOUT, EPILOGUE, opts,
                          sizeof(opts) / sizeof(opts[0]), "config", 1,
                          &a->path, NULL};
    int code;

    bike_text_add(&epi, "%s\n\n%s", EPILOGUE, (goals != NULL) ? goals : "");
    if ((goals != NULL) && !epi.oom) {
        spec.epilogue = bike_text_str(&epi);
    }
    code = bike_cli_parse(&spec, argc, argv);
    free(goals);
    bike_text_free(&epi);

    a->rq.seed = (unsigned long)a->seed;
    return code;
}

/* Loads the config and applies the options; the default folder is
 * results/<name>. */
static int load(search_args *a, bike_search_file *sf)
{
    bike_run_budget b;
    bike_err err;

    if (bike_io_load_search(a->path, sf, &err) != BIKE_OK) {
        bike_cli_fail("search", NULL, &err);
        return BIKE_EXIT_USAGE;
    }
    if (bike_run_search_prepare(&a->rq, sf, &b, &err) != BIKE_OK) {
        bike_cli_fail("search", a->path, &err);
        return BIKE_EXIT_USAGE;
    }
    if (!bike_run_search_within(&b) && !a->force) {
        char cost[96] = "";
        if (bike_run_search_eval_cost(&sf->cfg) != 1.0) {
            (void)snprintf(cost, sizeof(cost),
                           " x %.0f points of the sweep scorer",
                           bike_run_search_eval_cost(&sf->cfg));
        }
        bike_cli_error_in("search", a->path,
                          "%zu starts x %zu evaluations%s = %.3g "
                          "evaluations: up to %.3g GB of memory for their "
                          "scores and about %.3g s at 10^6 a second; more "
                          "than %.0e in all needs --force (or lower "
                          "optimizer.starts or optimizer.max_evals)",
                          sf->cfg.starts, sf->cfg.max_evals, cost, b.need,
                          b.memory / 1e9, b.seconds, b.bound);
        return BIKE_EXIT_USAGE;
    }
    if (a->outdir == NULL) {
        int k = snprintf(a->defout, sizeof(a->defout), "results/%s",
                         sf->name);
        if ((k < 0) || ((size_t)k >= sizeof(a->defout))) {
            bike_err e;
            (void)bike_err_key(&e, BIKE_EINVAL, "name", "too long");
            bike_cli_fail("search", a->path, &e);
            return BIKE_EXIT_USAGE;
        }
        a->outdir = a->defout;
    }
    return BIKE_EXIT_OK;
}

/* The search itself, with a progress line on a terminal. */
static int run_search(const search_args *a, const bike_search_file *sf,
                      bike_search_result **res, double *seconds)
{
    bike_search_run_opts ro;
    bike_cli_progress pc;
    bike_err err;
    int st;

    bike_cli_progress_start(&pc);
    memset(&ro, 0, sizeof(ro)); /* no stop hook */
    ro.threads = sf->threads;
    ro.progress = (!a->quiet && isatty(2)) ? bike_cli_progress_search : NULL;
    ro.progress_ctx = &pc;
    st = bike_search_run(&sf->cfg, &ro, res, &err);
    *seconds = bike_cli_progress_seconds(&pc);
    if (ro.progress != NULL) {
        fprintf(stderr, "\n");
    }
    if (st != BIKE_OK) {
        bike_cli_fail("search", a->path, &err);
        return bike_cli_exit_code(st);
    }
    return BIKE_EXIT_OK;
}

/* Every file of the result folder. */
static int write_all(bike_out *out, const bike_winner *w, bike_err *err)
{
    bike_doc *doc;
    char *text;
    int st = bike_report_search_files(out, w, err);

    if (st != BIKE_OK) {
        return st;
    }
    doc = bike_report_search_doc(w);
    text = bike_json_finish(bike_report_search_json(w, NULL));
    st = ((doc == NULL) || (text == NULL))
             ? bike_err_set(err, BIKE_ENOMEM, "out of memory")
             : bike_out_write(out, "summary.json", text, err);
    free(text);
    if (st == BIKE_OK) {
        st = bike_doc_write(out, "report", doc, err);
    }
    bike_doc_free(doc);
    return st;
}

/* One reason of the verdict on stderr. */
/* What a price is per: the variable's unit, "unit" for a variable without
 * one (bike_text_unit). */
static const char *per_unit(const char *unit)
{
    const char *u = bike_text_unit(unit);

    return (u[0] != '\0') ? u : "unit";
}

static void print_reason(void *ctx, const bike_check *c)
{
    (void)ctx;
    fprintf(stderr, "  %s\n", c->reason);
}

/* The lines on the terminal; the exit code of the result (README "Search
 * verdicts"): 0 a feasible winner that passed verification, also when it
 * misses a requirement (a warning), 1 no feasible design or a failed
 * verification. */
static int print_human(FILE *h, const search_args *a, const bike_winner *w)
{
    const bike_search_result *r = w->r;
    const bike_search_config *c = &w->sf->cfg;
    int code = BIKE_EXIT_OK;
    size_t n;

    fprintf(h, "search: %s (%s), %zu evaluations in %.2f s\n", w->sf->name,
            a->path, r->evaluations, w->seconds);
    if (r->top[0].ev.feasible) {
        bike_text b = BIKE_TEXT_INIT;
        if (w->sigma_scored) {
            bike_text_speed_set(&b, &w->best_margin, 6, " ", NULL);
            fprintf(h, "lowest speed of the margin set (every Re < -%g "
                       "1/s): %.10g m/s\n",
                    w->sigma, r->top[0].ev.lowest);
            fprintf(h, "margin set [m/s] (exact, sigma %g 1/s): %s\n",
                    w->sigma, bike_text_str(&b));
            bike_text_free(&b);
            bike_text_speed_set(&b, &w->best_set, 6, " ", NULL);
            fprintf(h, "self-stable speeds [m/s] (exact, no margin): %s\n",
                    bike_text_str(&b));
        } else {
            bike_text_speed_set(&b, &w->best_set, 6, " ", NULL);
            fprintf(h, "lowest self-stable speed: %.10g m/s\n",
                    r->top[0].ev.lowest);
            fprintf(h, "self-stable speeds [m/s] (exact): %s\n",
                    bike_text_str(&b));
        }
        bike_text_free(&b);
    } else {
        fprintf(h, "no design met the objective and the constraints (best "
                   "score %.6g)\n",
                r->top[0].ev.score);
        for (n = 0; n < w->nunmet; n++) {
            fprintf(h, "  it fails %s\n", w->unmet[n]);
        }
        code = BIKE_EXIT_FAIL;
    }
    for (n = 0; n < c->nvars; n++) {
        if (r->at_lower[n] || r->at_upper[n]) {
            size_t k;
            fprintf(h, "  %s = %.8g at its %s bound", c->var[n].name,
                    r->top[0].x[n], r->at_lower[n] ? "lower" : "upper");
            for (k = 0; k < w->prices.n; k++) {
                if (w->prices.p[k].var == n) {
                    fprintf(h, " (price %.4g m/s per %s)",
                            w->prices.p[k].price,
                            per_unit(bike_search_var_unit(&c->var[n])));
                }
            }
            fprintf(h, "\n");
        }
    }
    if (w->v.passed) {
        fprintf(h, "verification passed (%zu time response%s, %zu gain%s%s: "
                   "see %s/report.md)\n",
                w->v.nsim, (w->v.nsim == 1) ? "" : "s", w->v.ngain,
                (w->v.ngain == 1) ? "" : "s",
                w->v.nonlinear ? ", the nonlinear bicycle" : "", a->outdir);
    } else {
        bike_cli_error_in("search", a->path,
                          "the winner FAILED verification (see "
                          "%s/report.md)",
                          a->outdir);
        bike_verify_failures_of(&w->v, 0, print_reason, NULL);
        code = BIKE_EXIT_FAIL; /* the results stay written, with the why */
    }
    if (!w->v.requirements_met) {
        /* A property of the design, not a failed verification: exit 0. */
        bike_cli_error_in("search", a->path,
                          "warning: requirements not met (see "
                          "%s/report.md)",
                          a->outdir);
        bike_verify_failures_of(&w->v, 1, print_reason, NULL);
    }
    fprintf(h, "wrote %s/best.json\n", a->outdir);
    return code;
}

/* Verification and files of a finished search. */
static int finish(const search_args *a, const bike_search_file *sf,
                  const bike_search_result *res, double seconds,
                  bike_out *out)
{
    bike_winner *w = malloc(sizeof(*w));
    bike_err err;
    int st, code;

    st = (w == NULL) ? bike_err_set(&err, BIKE_ENOMEM, "out of memory")
                     : bike_winner_run(sf, a->path, res, seconds, w, &err);
    if (st == BIKE_OK) {
        st = write_all(out, w, &err);
    }
    if (st != BIKE_OK) {
        bike_cli_fail("search", NULL, &err);
        bike_out_abort(out);
        code = bike_cli_exit_code(st);
    } else if ((code = bike_cli_commit("search", out)) == BIKE_EXIT_OK) {
        code = print_human(a->json ? stderr : stdout, a, w);
        if (a->json && (bike_cli_print_json(
                            "search", bike_report_search_json(
                                          w, a->outdir)) != BIKE_EXIT_OK)) {
            code = BIKE_EXIT_FAIL;
        }
    }
    bike_winner_free(w);
    free(w);
    return code;
}

int bike_cmd_search(int argc, char **argv)
{
    search_args a;
    bike_search_file *sf = NULL;
    bike_search_result *res = NULL;
    bike_out *out = NULL;
    double seconds = 0.0;
    int code;

    memset(&a, 0, sizeof(a));
    if ((code = parse(argc, argv, &a)) != BIKE_CLI_RUN) {
        return code;
    }
    sf = malloc(sizeof(*sf));
    if (sf == NULL) {
        bike_cli_error("search", "out of memory");
        return BIKE_EXIT_FAIL;
    }
    if (((code = load(&a, sf)) == BIKE_EXIT_OK) &&
        ((code = bike_cli_open_out("search", a.outdir, a.formats, a.force,
                                   &out)) ==
         BIKE_EXIT_OK)) {
        code = run_search(&a, sf, &res, &seconds);
        if (code == BIKE_EXIT_OK) {
            code = finish(&a, sf, res, seconds, out);
        } else {
            bike_out_abort(out);
        }
    }
    bike_search_result_free(res);
    free(sf);
    return code;
}
