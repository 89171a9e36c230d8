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

static const char USAGE[] =
    "bikedesign eig DESIGN.json [--from 0] [--to 10] [--points 1001]\n"
    "                     [--samples 2000] [--seed 1] [--stable-at V,...]\n"
    "                     [--out DIR] [--json]";

static const char ABOUT[] =
    "Eigenvalues of the linearized benchmark bicycle (Meijaard et al. "
    "2007)\nover a speed range, and the self-stable speed intervals.  "
    "The intervals\nare exact (Routh-Hurwitz conditions of the "
    "characteristic polynomial)\nand checked against an eigenvalue "
    "sweep refined by bisection.  For a design\nwith an \"uncertainty\" "
    "(standard deviations of its parameters, and\ntheir \"correlation\" "
    "when given), the weave and capsize speeds come as\nvalue +/- sigma "
    "(first order, from the exact derivatives of the ends),\nchecked by a "
    "Monte Carlo run, with the probability that a speed is\nself-stable.";

static const char EPILOGUE[] =
    "The intervals are those of the exact stable set that meet the "
    "range, with\ntheir true ends (which may lie outside it); an "
    "upper end is null when the\nbicycle stays stable at every "
    "higher speed (the capsize condition never\nfails).  Exit: 0 "
    "ok (also when no speed is stable), 1 the computation\nfailed, "
    "2 bad usage or input.";

typedef struct eig_args {
    unsigned formats; /* figure formats (BIKE_PLOT_*) */
    const char *path, *outdir;
    double from, to;
    size_t points;
    bike_cli_uncert unc;
    int json;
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
        bike_cli_opt_samples(&a->unc),
        bike_cli_opt_seed(&a->unc),
        bike_cli_opt_stable_at(&a->unc),
        bike_cli_opt_out("write eigenvalues.csv and "
                         "eigenvalues.png/.svg/.pdf (and, with an "
                         "uncertainty, stable_probability.csv)",
                         &a->outdir),
        bike_cli_opt_formats(&a->formats),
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
    return BIKE_CLI_RUN;
}

static void print_set(FILE *f, const char *label, const bike_stable_set *s)
{
    bike_text b = BIKE_TEXT_INIT;

    bike_text_speed_set(&b, s, 6, " ", NULL);
    fprintf(f, "%s %s\n", label, bike_text_str(&b));
    bike_text_free(&b);
}

static void print_human(FILE *f, const bike_design *d, const char *path,
                        const bike_speeds *sp, const bike_stable_set *sweep,
                        const bike_modes_info *modes, const bike_uncert *u)
{
    char buf[512];

    fprintf(f, "design: %s (%s)\n", d->name, path);
    print_set(f, "self-stable speeds [m/s] (exact):", &sp->set);
    print_set(f, "self-stable speeds [m/s] (sweep):", sweep);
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
    if (modes->ambiguous) {
        fprintf(f, "mode names: ambiguous from %.6g m/s: %s\n",
                modes->ambiguous_from, modes->reason);
    }
}

/* The exact speeds, the eigenvalue table and the swept set. */
static int run(const bike_model *m, const eig_args *a, bike_speeds *sp,
               bike_speeds_grid *g, bike_stable_set *sweep, bike_err *err)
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
    st = bike_eig_stable_sweep(ws, m, a->from, a->to, &so, sweep, err);
    bike_eig_ws_free(ws);
    return st;
}

static int write_files(bike_out *out, const bike_design *d,
                       const bike_speeds *sp, const bike_speeds_grid *g,
                       const bike_uncert *u, bike_err *err)
{
    bike_eig_table t;
    int st;

    t.n = g->n;
    t.v = g->v;
    t.re = g->re;
    t.im = g->im;
    t.mode = g->mode;
    st = bike_report_eig_csv(out, "eigenvalues.csv", &t, err);
    if (st == BIKE_OK) {
        st = bike_report_eig_plot_uncert(out, "eigenvalues", d->name, &t,
                                         &sp->set, sp->weave, sp->capsize, u,
                                         err);
    }
    if ((st == BIKE_OK) && bike_report_uncert_any(u)) {
        st = bike_report_uncert_csv(out, "stable_probability.csv", u, err);
    }
    return st;
}

/* The uncertainty of a design that has one (*u NULL otherwise). */
static int run_uncert(const bike_design *d, const eig_args *a,
                      bike_uncert **u, bike_err *err)
{
    bike_uncert_opts o;
    int st;

    *u = NULL;
    if (!d->has_uncertainty) {
        if (a->unc.given) {
            bike_cli_error("eig", "%s: note: the design has no "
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
    st = bike_uncert_design(d, &o, *u, err);
    return st;
}

int bike_cmd_eig(int argc, char **argv)
{
    eig_args a = {0};
    bike_design d;
    bike_model m;
    bike_out *out = NULL;
    bike_speeds sp;
    bike_speeds_grid g = {0};
    bike_stable_set sweep;
    bike_modes_info modes;
    bike_uncert *u = NULL;
    bike_err err;
    int code = parse(argc, argv, &a), st;

    if (code != BIKE_CLI_RUN) {
        return code;
    }
    if ((code = bike_cli_start("eig", a.path, a.outdir, a.formats, &d, &m, &out)) !=
        BIKE_EXIT_OK) {
        return code;
    }
    st = run(&m, &a, &sp, &g, &sweep, &err);
    if (st == BIKE_OK) {
        st = run_uncert(&d, &a, &u, &err);
    }
    if (st != BIKE_OK) {
        bike_cli_error("eig", "%s: %s", a.path, err.msg);
        code = BIKE_EXIT_FAIL;
    } else if ((out != NULL) &&
               ((st = write_files(out, &d, &sp, &g, u, &err)) != BIKE_OK)) {
        bike_cli_error("eig", "%s", err.msg);
        code = bike_cli_exit_code(st);
    } else {
        code = bike_cli_commit("eig", out);
        out = NULL;
    }
    bike_out_abort(out);
    modes = g.modes;
    bike_speeds_grid_free(&g);
    if (code == BIKE_EXIT_OK) {
        print_human(a.json ? stderr : stdout, &d, a.path, &sp, &sweep, &modes,
                    u);
    }
    if ((code == BIKE_EXIT_OK) && a.json) {
        bike_json *o = bike_report_json_eig(&d, a.path, &sp, a.points, &sweep,
                                            &modes, a.outdir);
        bike_report_json_uncert(o, u);
        code = bike_cli_print_json("eig", o);
    }
    bike_uncert_free(u);
    free(u);
    return code;
}
