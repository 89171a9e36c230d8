/* cmd_eig.c: `bikedesign eig DESIGN.json`: eigenvalues over speed and the
 * self-stable speed intervals. */
#include "bike_cli.h"
#include "bike_cli_opt.h"
#include "bike_eig.h"
#include "bike_io.h"
#include "bike_model.h"
#include "bike_report.h"
#include "bike_report_json.h"
#include "bike_report_uncert.h"
#include "bike_speeds.h"
#include "bike_text.h"
#include "bike_uncert.h"

#include <math.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

static const char USAGE[] =
    "bikedesign eig DESIGN.json [--from 0] [--to 10] [--points 1001]\n"
    "                     [--samples 2000] [--seed 1] [--stable-at V,...]\n"
    "                     [--eigenvalues] [--out DIR] [--json]";

static const char ABOUT[] =
    "Eigenvalues of the linearized benchmark bicycle (Meijaard et al. "
    "2007)\nover a speed range, and the self-stable speed intervals.  "
    "The intervals\nare exact (Routh-Hurwitz conditions of the "
    "characteristic polynomial)\nand checked against an eigenvalue "
    "sweep refined by bisection.";

static const char EPILOGUE[] =
    "The intervals are those of the exact stable set that meet the "
    "range, with\ntheir true ends (which may lie outside it); an "
    "upper end is null when the\nbicycle stays stable at every "
    "higher speed (the capsize condition never\nfails).  When the "
    "sweep disagrees with the exact set (it misses an interval\n"
    "narrower than its grid, or meets speeds where max Re is below "
    "the rounding\nlevel of the eigenvalues), a warning says so and "
    "why; the exact set is the\nresult.  Exit: 0 ok (also when no "
    "speed is stable), 1 the computation\nfailed, 2 bad usage or "
    "input.";

/* A bound against a mistyped --points, and what a point costs (measured
 * on the benchmark bicycle: 10^6 points take 132 MB, write 166 MB of
 * eigenvalues.csv and run 15 s on one core of the test machine). */
#define EIG_POINTS_BOUND 100000
#define EIG_BYTES_MEMORY 132.0
#define EIG_BYTES_CSV 166.0
#define EIG_SECONDS 15e-6

typedef struct eig_args {
    unsigned formats; /* figure formats (BIKE_PLOT_*) */
    const char *path, *outdir;
    double from, to;
    size_t points;
    bike_cli_uncert unc;
    int json, eigenvalues, force;
} eig_args;

static int parse(int argc, char **argv, eig_args *a)
{
    const bike_opt opts[] = {
        bike_cli_opt_from(&a->from),
        bike_cli_opt_to(&a->to),
        {.name = "--points", .kind = BIKE_OPT_SIZE, .arg = "N",
         .def = BIKE_STR(BIKE_SWEEP_POINTS),
         .help = "speeds in the sweep and the table", .target = &a->points,
         .lo = 2, .hi = 1000000},
        {.name = "--eigenvalues", .kind = BIKE_OPT_FLAG,
         .help = "also print the eigenvalues at every speed (with --json: "
                 "\"speeds\", \"real\", \"imag\", \"modes\", "
                 "\"mode_names\", about 200 bytes a speed)",
         .target = &a->eigenvalues},
        bike_cli_opt_samples(&a->unc),
        bike_cli_opt_seed(&a->unc),
        bike_cli_opt_stable_at(&a->unc),
        bike_cli_opt_out("write eigenvalues.csv, "
                         "eigenvalues.png/.svg/.pdf, summary.json (the "
                         "--json object) and, with an uncertainty, "
                         "stable_probability.csv",
                         &a->outdir),
        bike_cli_opt_formats(&a->formats),
        bike_cli_opt_force(BIKE_CLI_FORCE_OUT "; and allow more than "
                           BIKE_STR(EIG_POINTS_BOUND) " --points",
                           &a->force),
        bike_cli_opt_json("print the result as one JSON object on stdout",
                          &a->json),
    };
    const bike_cli_spec spec = {"eig", USAGE, ABOUT, EPILOGUE, opts,
                                sizeof(opts) / sizeof(opts[0]), "design",
                                1, &a->path, NULL};
    int code = bike_cli_parse(&spec, argc, argv);

    if (code != BIKE_CLI_RUN) {
        return code;
    }
    if (!(a->to > a->from)) {
        return bike_cli_usage_error("eig", USAGE,
                                    "--to must be greater than --from");
    }
    if ((a->points > EIG_POINTS_BOUND) && !a->force) {
        return bike_cli_usage_error(
            "eig", USAGE,
            "--points %zu: about %.0f MB of memory and %.0f MB in "
            "eigenvalues.csv, %.0f s; more than %d points needs --force",
            a->points, (double)a->points * EIG_BYTES_MEMORY / 1e6,
            (double)a->points * EIG_BYTES_CSV / 1e6,
            (double)a->points * EIG_SECONDS, EIG_POINTS_BOUND);
    }
    return BIKE_CLI_RUN;
}

static void print_set(FILE *f, const char *label, const bike_interval *iv,
                      size_t n)
{
    bike_text b = BIKE_TEXT_INIT;

    bike_text_speed_intervals(&b, iv, n, 6, " ", NULL);
    fprintf(f, "%s %s\n", label, bike_text_str(&b));
    bike_text_free(&b);
}

/* One eigenvalue as "re+imi" (never "-0"). */
static void print_root(FILE *f, double re, double im)
{
    char a[40], b[40];

    (void)bike_text_num(a, sizeof(a), "%.6g", re, "nan");
    (void)bike_text_num(b, sizeof(b), "%+.6g", im, "nan");
    fprintf(f, " %s%si", a, (strcmp(b, "0") == 0) ? "+0" : b);
}

static void print_human(FILE *f, const bike_design *d, const char *path,
                        const bike_speeds *sp, const bike_stable_list *sweep,
                        const bike_speeds_grid *g, const bike_uncert *u,
                        int eigenvalues)
{
    char buf[512];
    size_t i, j;

    fprintf(f, "design: %s (%s)\n", d->name, path);
    print_set(f, "self-stable speeds [m/s] (exact):", sp->set.iv, sp->set.n);
    print_set(f, "self-stable speeds [m/s] (sweep):", sweep->iv, sweep->n);
    if (bike_report_uncert_any(u)) {
        bike_text t = BIKE_TEXT_INIT;
        fprintf(f, "weave speed:   %s\n",
                bike_report_uncert_value_text(buf, sizeof(buf), u,
                                              &u->weave));
        fprintf(f, "capsize speed: %s\n",
                bike_report_uncert_value_text(buf, sizeof(buf), u,
                                              &u->capsize));
        bike_report_uncert_lines(&t, u);
        fputs(bike_text_str(&t), f);
        bike_text_free(&t);
    } else if (isfinite(sp->weave)) {
        fprintf(f, "weave speed:   %.14g m/s\n", sp->weave);
    } else {
        fprintf(f, "weave speed:   none in range\n");
    }
    if (bike_report_uncert_any(u)) {
        /* printed above */
    } else if (isfinite(sp->capsize)) {
        fprintf(f, "capsize speed: %.14g m/s\n", sp->capsize);
    } else if ((sp->set.n == 0) || isfinite(sp->set.iv[sp->set.n - 1].hi)) {
        fprintf(f, "capsize speed: none in range\n");
    } else {
        fprintf(f, "capsize speed: none (stable at every higher speed)\n");
    }
    if ((u != NULL) && !bike_report_uncert_any(u)) {
        fprintf(f, "uncertainty: every standard deviation of the design is "
                   "0, nothing to propagate\n");
    }
    if (isfinite(sp->onset)) {
        fprintf(f, "weave turns oscillatory at %.8g m/s\n", sp->onset);
    }
    if (g->modes.ambiguous) {
        fprintf(f, "mode names: ambiguous from %.6g m/s: %s\n",
                g->modes.ambiguous_from, g->modes.reason);
    }
    if (!eigenvalues) {
        return;
    }
    fprintf(f, "eigenvalues [1/s] (speed [m/s]: roots named as the "
               "columns of eigenvalues.csv):\n");
    for (i = 0; i < g->n; i++) {
        fprintf(f, "  %.10g:", g->v[i]);
        for (j = 0; j < 4; j++) {
            print_root(f, g->re[4 * i + j], g->im[4 * i + j]);
        }
        fputc('\n', f);
    }
}

/* The warning when the sweep and the exact set disagree (c), into b. */
static void sweep_warning(bike_text *b, const bike_speeds *sp,
                          const bike_stable_list *sweep, size_t points,
                          const bike_speeds_check *c)
{
    bike_text ex = BIKE_TEXT_INIT, sw = BIKE_TEXT_INIT;

    bike_text_speed_intervals(&ex, sp->set.iv, sp->set.n, 6, " ", NULL);
    bike_text_speed_intervals(&sw, sweep->iv, sweep->n, 6, " ", NULL);
    bike_text_add(b, "the eigenvalue sweep (%zu points, one every %.6g m/s) "
                     "finds %s, but the exact set is %s (",
                  points, c->spacing,
                  (sweep->n == 0) ? "no stable speed" : bike_text_str(&sw),
                  (sp->set.n == 0) ? "empty" : bike_text_str(&ex));
    bike_text_free(&ex);
    bike_text_free(&sw);
    if (c->missed > 0) {
        bike_text_add(b, "%zu interval%s missed", c->missed,
                      (c->missed == 1) ? "" : "s");
    }
    if (c->extra > 0) {
        bike_text_add(b, "%s%zu interval%s not in the exact set",
                      (c->missed > 0) ? ", " : "", c->extra,
                      (c->extra == 1) ? "" : "s");
    }
    if (c->moved > 0) {
        bike_text_add(b, "%s%zu with ends %.3g m/s apart",
                      ((c->missed > 0) || (c->extra > 0)) ? ", " : "",
                      c->moved, c->worst);
    }
    bike_text_add(b, ").  Trust the exact set: it solves the Routh-Hurwitz "
                     "conditions of the characteristic polynomial in closed "
                     "form, exact up to rounding.  The sweep only samples "
                     "the largest real part on its grid: it misses an "
                     "interval narrower than about two grid cells or inside "
                     "the first or last cell%s",
                  (c->extra > 0) ? ", and can take a sign change of "
                                   "rounding size for a crossing" : "");
    if (isfinite(c->floor_from)) {
        bike_text_add(b, ", and from %.6g m/s on the largest real part is "
                         "below the rounding level of the eigenvalues "
                         "(%g ulps of the largest), where no eigenvalue "
                         "method can tell its sign",
                      c->floor_from, BIKE_EIG_SIGN_ULPS);
    }
    bike_text_add(b, ".  More --points or a narrower --from/--to range "
                     "lets the sweep resolve it.");
}

/* The exact speeds, the eigenvalue table and the swept set. */
static int run(const bike_model *m, const eig_args *a, bike_speeds *sp,
               bike_speeds_grid *g, bike_stable_list *sweep, bike_err *err)
{
    bike_sweep_opts so;
    bike_eig_ws *ws;
    int st;

    st = bike_speeds_grid_run(m, a->from, a->to, a->points, g, err);
    if (st == BIKE_OK) {
        st = bike_speeds_run(m, a->from, a->to, sp, err);
    }
    if (st != BIKE_OK) {
        return st;
    }
    ws = bike_eig_ws_alloc();
    if (ws == NULL) {
        return bike_err_set(err, BIKE_ENOMEM, "out of memory");
    }
    bike_eig_sweep_defaults(&so);
    so.points = a->points;
    st = bike_eig_stable_sweep_list(ws, m, a->from, a->to, &so, sweep, err);
    bike_eig_ws_free(ws);
    return st;
}

static int write_files(bike_out *out, const bike_design *d,
                       const bike_speeds *sp, const bike_speeds_grid *g,
                       const bike_uncert *u, const char *summary,
                       bike_err *err)
{
    bike_eig_table t;
    bike_out_table *csv;
    bike_err perr = {""}; /* the figure's */
    int st;

    t.n = g->n;
    t.v = g->v;
    t.re = g->re;
    t.im = g->im;
    t.mode = g->mode;
    /* The table is written while the figure is drawn. */
    st = bike_report_eig_csv_start(out, "eigenvalues.csv", &t, &csv, err);
    if (st == BIKE_OK) {
        st = bike_report_eig_plot_uncert(out, "eigenvalues", d->name, &t,
                                         &sp->set, sp->weave, sp->capsize, u,
                                         &perr);
        st = bike_out_rows_join(csv, st, &perr, err);
    }
    if ((st == BIKE_OK) && bike_report_uncert_any(u)) {
        st = bike_report_uncert_csv(out, "stable_probability.csv", u, err);
    }
    if (st == BIKE_OK) {
        st = bike_out_write(out, "summary.json", summary, err);
    }
    return st;
}

/* The uncertainty of a design that has one (*u NULL otherwise). */
static int run_uncert(const bike_design *d, const eig_args *a,
                      bike_uncert **u, bike_err *err)
{
    bike_uncert_opts o;

    *u = NULL;
    if (!d->has_uncertainty) {
        if (a->unc.given) {
            bike_cli_warn("eig", "%s: note: the design has no "
                                 "\"uncertainty\": --samples, --seed and "
                                 "--stable-at do nothing",
                          a->path);
        }
        return BIKE_OK;
    }
    bike_uncert_defaults(&o);
    o.from = a->from;
    o.to = a->to;
    o.samples = a->unc.samples;
    o.seed = a->unc.seed;
    o.at = a->unc.at;
    o.nat = a->unc.nat;
    *u = malloc(sizeof(**u));
    if (*u == NULL) {
        return bike_err_set(err, BIKE_ENOMEM, "out of memory");
    }
    return bike_uncert_design(d, &o, *u, err);
}

/* The --json object (and summary.json): the result, the cross-check and
 * its warnings, the eigenvalues when asked for. */
static char *summary_text(const eig_args *a, const bike_design *d,
                          const bike_speeds *sp, const bike_stable_list *sw,
                          const bike_speeds_grid *g, const bike_uncert *u,
                          int agree, const char *warning)
{
    bike_json *o = bike_report_json_eig(d, a->path, sp, a->points, sw,
                                        &g->modes, a->outdir);
    bike_json *w = bike_json_array();

    bike_report_json_uncert(o, u);
    bike_json_put_bool(o, "sweep_agrees", agree);
    if (warning != NULL) {
        bike_json_push(w, bike_json_str(warning));
    }
    bike_json_put(o, "warnings", w);
    if (a->eigenvalues) {
        bike_report_json_eig_grid(o, g);
    }
    return bike_json_finish(o);
}

int bike_cmd_eig(int argc, char **argv)
{
    eig_args a = {0};
    bike_design d;
    bike_model m;
    bike_out *out = NULL;
    bike_speeds sp;
    bike_speeds_grid g = {0};
    bike_stable_list sweep = {0, 0, NULL};
    bike_speeds_check chk;
    bike_text warn = BIKE_TEXT_INIT;
    bike_uncert *u = NULL;
    bike_err err;
    char *text = NULL;
    int code = parse(argc, argv, &a), st, agree = 1;

    if (code != BIKE_CLI_RUN) {
        return code;
    }
    if ((code = bike_cli_start("eig", a.path, a.outdir, a.formats, a.force, &d,
                               &m, &out)) !=
        BIKE_EXIT_OK) {
        return code;
    }
    st = run(&m, &a, &sp, &g, &sweep, &err);
    if (st == BIKE_OK) {
        st = run_uncert(&d, &a, &u, &err);
    }
    if (st == BIKE_OK) {
        agree = bike_speeds_check_sweep(&sp, sweep.iv, sweep.n, a.points, &g,
                                        &chk);
        if (!agree) {
            sweep_warning(&warn, &sp, &sweep, a.points, &chk);
        }
        text = summary_text(&a, &d, &sp, &sweep, &g, u, agree,
                            agree ? NULL : bike_text_str(&warn));
        if ((text == NULL) || warn.oom) {
            st = bike_err_set(&err, BIKE_ENOMEM, "out of memory");
        }
    }
    if (st != BIKE_OK) {
        bike_cli_error("eig", "%s: %s", a.path, err.msg);
        code = BIKE_EXIT_FAIL;
    } else if ((out != NULL) &&
               ((st = write_files(out, &d, &sp, &g, u, text, &err)) !=
                BIKE_OK)) {
        bike_cli_error("eig", "%s", err.msg);
        code = bike_cli_exit_code(st);
    } else {
        code = bike_cli_commit("eig", out);
        out = NULL;
    }
    bike_out_abort(out);
    if (code == BIKE_EXIT_OK) {
        print_human(a.json ? stderr : stdout, &d, a.path, &sp, &sweep, &g, u,
                    a.eigenvalues && !a.json);
        if (!agree) {
            bike_cli_warn("eig", "%s: warning: %s", a.path,
                          bike_text_str(&warn));
        }
        if (a.json) {
            bike_cli_print_text(text);
        }
    }
    free(text);
    bike_text_free(&warn);
    bike_speeds_grid_free(&g);
    bike_stable_list_free(&sweep);
    bike_uncert_free(u);
    free(u);
    return code;
}
