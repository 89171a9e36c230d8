/* cmd_sim.c: `bikedesign sim DESIGN.json --speed V`: the time response of a
 * design from an initial state, with no control or with roll feedback on
 * the steer torque, as a table, a figure and a summary. */
#define _POSIX_C_SOURCE 200809L

#include "bike_cli.h"
#include "bike_cli_opt.h"
#include "bike_io.h"
#include "bike_io_law.h"
#include "bike_io_json.h"
#include "bike_model.h"
#include "bike_numeric.h"
#include "bike_report_json.h"
#include "bike_report_response.h"
#include "bike_response.h"
#include "bike_run.h"
#include "bike_sim.h"
#include "bike_text.h"

#include <math.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>
#include <unistd.h>

static const double DEG = BIKE_PI / 180.0;
/* The bound of each value of --x0 [deg, deg/s] (bike_sim_check_x0). */
static const double X0_MAX_DEG = BIKE_SIM_BLOWUP / (BIKE_PI / 180.0);

static const char USAGE[] =
    "bikedesign sim DESIGN.json --speed V\n"
    "                     [--model linear|nonlinear|rider-lean]\n"
    "                     [--hold-speed] [--k9 N] [--c9 N]\n"
    "                     [--control none|roll-rate:K|roll-angle:K]\n"
    "                     [--torque-limit N] [--duration 5] [--step 0.01]\n"
    "                     [--x0 5,-2,0,0] [--rtol 1e-8] [--atol 1e-10]\n"
    "                     [--out DIR] [--json]";

static const char ABOUT[] =
    "Time response of a bicycle from an initial state, integrated "
    "with\nSUNDIALS ARKODE (explicit Dormand-Prince 5(4), MATLAB "
    "ode45's method) and\nreported on a fixed time grid.  --model "
    "linear (the default): the\nlinearized benchmark (Meijaard et "
    "al. 2007) x' = A(v) x + B u, x = [roll,\nsteer, roll rate, "
    "steer rate], at the constant speed V.  --model\nnonlinear: "
    "the nonlinear Whipple-Carvallo bicycle (knife-edge wheels\n"
    "rolling on level ground, Kane's equations), started upright "
    "at speed V\nwith the roll, steer and rates of --x0; its forward "
    "speed is a state\n(free) unless --hold-speed lets a rear drive "
    "keep it.  --model rider-lean:\nthe linear leaning rider of Moore 2012 "
    "(as eig --model rider-lean: the\nrider's upper body leans on the rear "
    "frame through a joint of stiffness\nk9 and damping c9; a design with "
    "its rider described), x = [roll, steer,\nlean, their rates], the lean "
    "starting at 0; the table has the lean and\nits rate as columns \"lean\", "
    "\"lean_rate\" and the summary \"final_lean\",\n\"peak_lean\"; the "
    "figure shows the bicycle's states.  Positive roll\nand steer are to "
    "the right.";

/* With the blow-up bound filled in by help_epilogue. */
static const char EPILOGUE[] =
    "The summary gives the final state, the peaks, whether the "
    "response\ndecays (every state's peak over the last quarter of "
    "the run below its\npeak over the first quarter), the "
    "eigenvalues of the linear (closed-loop)\nmodel without the "
    "torque limit (\"linear_stable\") and the slowest\nmode's time "
    "constant 1 / |max Re|; \"stable\" is the run's own verdict\n"
    "(decays, and did not diverge, fall or fail).  A linear "
    "response that\ngrows is a result: a warning says from when "
    "the small-angle model is\nfar outside its range (|roll| or "
    "|steer| past 90 deg), and the run stops\nwhere a state passes "
    "%g [rad, rad/s]; a start (--x0, and the page's x0)\nis below it: "
    "each value of magnitude below %.8g [deg, deg/s].\nA nonlinear "
    "run ends, a result too, where a part of the bicycle reaches\n"
    "the ground (\"fell\": |roll| at the roll where a grip of the "
    "handlebar\ntouches it), a wheel leaves it (its normal force "
    "reaches zero) or the\nmodel reaches a limit (\"ended\", "
    "\"end_reason\", \"end_time\": the last row).\nThe nonlinear "
    "summary also gives the energy drift (max |E - W -\nE(0)| / E(0), W "
    "the work of the inputs; above 1e-6 a warning) and the\nlargest "
    "front contact residual.\nExit: 0 ok (also "
    "for a fall, an end or a divergence), 1 the\nintegration failed, "
    "2 bad usage or input (a --model unknown, a start\nthe nonlinear "
    "model cannot make).";

typedef struct sim_args {
    unsigned formats; /* figure formats (BIKE_PLOT_*) */
    const char *path, *outdir, *control_file;
    bike_run_sim_req rq; /* the run asked for (rq.m, rq.p set on load) */
    bike_lin_law law;    /* a schedule of --control, or --control-file */
    double x0deg[4];
    int json, force, have_speed, have_x0, have_schedule, have_limit;
    int model;           /* 0 linear, 1 nonlinear, 2 rider-lean */
    double k9, c9;       /* rider-lean: its joint */
    int have_k9, have_c9;
    bike_lean lean;      /* the leaning-rider model, after load */
    size_t max_work; /* --max-work: rq.o.max_rhs */
    int have_work;   /* --max-work given, else bike_sim_work_bound */
} sim_args;

/* linear | nonlinear | rider-lean into *(int *)target (0, 1, 2). */
static int parse_model(const char *s, void *target)
{
    static const char *const NAME[3] = {"linear", "nonlinear",
                                        "rider-lean"};
    int k;

    for (k = 0; k < 3; k++) {
        if (strcmp(s, NAME[k]) == 0) {
            *(int *)target = k;
            return 0;
        }
    }
    return -1;
}

/* none | roll-rate:SCHEDULE | roll-angle:SCHEDULE (bike_io_law.h): a
 * constant gain into o->control and o->gain, a schedule of several knots
 * into a->law (the run's gain then follows the speed). */
static int parse_control(const char *value, void *target, char *msg,
                         size_t cap)
{
    sim_args *a = target;
    bike_sim_opts *o = &a->rq.o;
    bike_err err;

    a->have_schedule = 0;
    if (strcmp(value, "none") == 0) {
        o->control = BIKE_CONTROL_NONE;
        o->gain = 0.0;
        return 0;
    }
    if (bike_io_law_parse(value, &a->law, &err) != BIKE_OK) {
        (void)snprintf(msg, cap, "%s", err.msg);
        return -1;
    }
    o->control = (a->law.feedback == BIKE_RLOCUS_ROLL_RATE)
                     ? BIKE_CONTROL_ROLL_RATE
                     : BIKE_CONTROL_ROLL_ANGLE;
    o->gain = a->law.gain.k[0];
    a->have_schedule = (a->law.gain.n > 1);
    return 0;
}

/* The rules between options, after the table's: --speed given,
 * --hold-speed with the nonlinear model, --step within --duration, the
 * rows within the simulator's bound (BIKE_SIM_MAX_ROWS) and within the
 * budget (bike_run_sim_budget) unless --force; x0 into
 * radians. */
static int check_args(sim_args *a)
{
    bike_sim_opts *o = &a->rq.o;
    bike_run_budget b;
    int j;

    if (!a->have_speed) {
        return bike_cli_option_error("sim", USAGE, "--speed",
                                     "--speed is required");
    }
    a->rq.nonlinear = (a->model == 1);
    if ((a->model != 2) && (a->have_k9 || a->have_c9)) {
        return bike_cli_option_error("sim", USAGE,
                                     a->have_k9 ? "--k9" : "--c9",
                                     "%s is the lean joint's: it needs "
                                     "--model rider-lean",
                                     a->have_k9 ? "--k9" : "--c9");
    }
    if (a->rq.hold_speed && !a->rq.nonlinear) {
        return bike_cli_option_error("sim", USAGE, "--hold-speed",
                                     "--hold-speed needs --model nonlinear "
                                     "(the linear model runs at a constant "
                                     "speed)");
    }
    if ((a->control_file != NULL) && (o->control != BIKE_CONTROL_NONE)) {
        return bike_cli_option_error("sim", USAGE, "--control-file",
                                     "--control and --control-file: one "
                                     "control law at a time");
    }
    if (o->step > o->duration) {
        return bike_cli_option_error("sim", USAGE, "--step",
                                     "--step (%g s) must not exceed "
                                     "--duration (%g s)",
                                     o->step, o->duration);
    }
    if (o->duration / o->step > (double)BIKE_SIM_MAX_ROWS) {
        /* The simulator's own bound: refused here, with --force too,
         * naming the options rather than the design file. */
        return bike_cli_usage_error("sim", USAGE,
                                    "--duration %g / --step %g: %.3g rows, "
                                    "more than the %d the simulator writes",
                                    o->duration, o->step,
                                    o->duration / o->step,
                                    BIKE_SIM_MAX_ROWS);
    }
    if (!bike_run_sim_budget(&a->rq, &b) && !a->force) {
        return bike_cli_option_error("sim", USAGE, "--duration",
                                     "--duration %g / --step %g: %.3g rows, "
                                     "about %.0f MB of memory and %.0f MB in "
                                     "simulation.csv; more than %.0e rows "
                                     "needs --force",
                                     o->duration, o->step, b.need,
                                     b.memory / 1e6, b.file / 1e6, b.bound);
    }
    for (j = 0; a->have_x0 && (j < 4); j++) {
        o->x0[j] = a->x0deg[j] * DEG;
    }
    o->max_rhs = a->have_work ? a->max_work : bike_sim_work_bound(o);
    return BIKE_CLI_RUN;
}

/* --max-work N: the run's work bound (bike_sim_opts.max_rhs). */
static bike_opt opt_max_work(size_t *target, int *given)
{
    const bike_opt o = {
        .name = "--max-work", .kind = BIKE_OPT_SIZE, .arg = "N",
        .show = BIKE_STR(BIKE_SIM_WORK_BOUND) " + "
                BIKE_STR(BIKE_SIM_WORK_PER_ROW) " a row",
        .help = "the integration's work bound: right-hand-side "
                "evaluations (about 1 us each for the nonlinear model); "
                "a run that needs more fails there with a message (a "
                "motion too fast for the tolerances); a terminal shows "
                "the progress of a long run on stderr",
        .target = target, .given = given, .lo = 1, .hi = SIZE_MAX};

    return o;
}

static int parse(int argc, char **argv, sim_args *a, char *epi, size_t cap)
{
    bike_sim_opts *o = &a->rq.o;
    bike_opt opts[] = {
        bike_cli_opt_speed("--speed", NULL,
                           "forward speed [m/s] (required; the nonlinear "
                           "model's initial speed)",
                           BIKE_RANGE_GE0, &o->speed),
        {.name = "--model", .kind = BIKE_OPT_CALL, .arg = "MODEL",
         .def = "linear", .target = &a->model, .parse = parse_model,
         .help = "linear (the benchmark), nonlinear (the Whipple "
                 "bicycle) or rider-lean (Moore 2012's leaning rider)",
         .rule = "needs linear, nonlinear or rider-lean"},
        bike_cli_opt_k9(&a->k9, &a->have_k9),
        bike_cli_opt_c9(&a->c9, &a->have_c9),
        {.name = "--hold-speed", .kind = BIKE_OPT_FLAG,
         .help = "nonlinear model: a rear drive torque holds the forward "
                 "speed (else it is free)",
         .target = &a->rq.hold_speed},
        {.name = "--control", .kind = BIKE_OPT_CALL, .arg = "LAW",
         .show = "none", .target = a, .parse_why = parse_control,
         .help = "none; roll-rate:K, steer torque T_delta = -K roll_rate "
                 "[K in N m s/rad]; or roll-angle:K, T_delta = -K roll "
                 "[N m/rad].  A negative K steers into the fall.  K may be "
                 "a schedule V1=K1/V2=K2/... of the speed [m/s] (linear "
                 "between, constant beyond its ends): the gain follows the "
                 "bicycle's current speed (the nonlinear model's changes)"},
        {.name = "--control-file", .kind = BIKE_OPT_STRING, .arg = "LAW.json",
         .help = "the control law from a file: {\"feedback\", \"gain\": "
                 "K or [[v, k], ...], \"torque_limit\": N} (as eig "
                 "--control-file; no motor lag here)",
         .target = &a->control_file},
        {.name = "--torque-limit", .kind = BIKE_OPT_DOUBLE, .arg = "N",
         .help = "saturate |T_delta| at N > 0 [N m] (a law file's own "
                 "limit otherwise)",
         .target = &o->torque_limit, .range = BIKE_RANGE_GT0,
         .given = &a->have_limit, .what = "torque", .unit = "N m"},
        {.name = "--duration", .kind = BIKE_OPT_DOUBLE, .arg = "T",
         .def = BIKE_STR(BIKE_SIM_DURATION),
         .help = "final time [s], > 0, at most "
                 BIKE_STR(BIKE_SIM_MAX_DURATION),
         .target = &o->duration, .range = BIKE_RANGE_GT0,
         .max = BIKE_SIM_MAX_DURATION, .what = "time", .unit = "s"},
        {.name = "--step", .kind = BIKE_OPT_DOUBLE, .arg = "H",
         .def = BIKE_STR(BIKE_SIM_STEP),
         .help = "output interval [s], > 0, <= T; from 0.001 up every row "
                 "is an integrator step, below it the rows are interpolated "
                 "between the steps (as accurate; a fine grid costs rows, "
                 "not steps)",
         .target = &o->step,
         .range = BIKE_RANGE_GT0, .what = "time", .unit = "s"},
        {.name = "--x0", .kind = BIKE_OPT_LIST, .arg = "A,B,C,D",
         .show = "5,-2,0,0", .target = a->x0deg, .given = &a->have_x0,
         .n = 4, .n_min = 1,
         .help = "initial roll [deg], steer [deg], roll rate [deg/s], "
                 "steer rate [deg/s]; the values not given are 0 (5,-2 and "
                 "'5, -2' are 5,-2,0,0, as the page's field)",
         .rule = "needs 1 to 4 finite numbers (deg, deg, deg/s, deg/s; "
                 "the values not given are 0)"},
        {.name = "--rtol", .kind = BIKE_OPT_DOUBLE, .arg = "R",
         .def = BIKE_STR(BIKE_SIM_RTOL),
         .help = "relative tolerance of the integrator, from "
                 BIKE_STR(BIKE_CLI_RTOL_MIN) " (a few rounding errors) to "
                 BIKE_STR(BIKE_CLI_RTOL_MAX),
         .target = &o->rtol, .range = BIKE_RANGE_IN,
         .min = BIKE_CLI_RTOL_MIN, .max = BIKE_CLI_RTOL_MAX,
         .what = "relative tolerance"},
        {.name = "--atol", .kind = BIKE_OPT_DOUBLE, .arg = "A",
         .def = BIKE_STR(BIKE_SIM_ATOL),
         .help = "absolute tolerance of the integrator [rad, rad/s], from "
                 BIKE_STR(BIKE_CLI_ATOL_MIN) " to " BIKE_STR(BIKE_CLI_ATOL_MAX),
         .target = &o->atol, .range = BIKE_RANGE_IN,
         .min = BIKE_CLI_ATOL_MIN, .max = BIKE_CLI_ATOL_MAX,
         .what = "absolute tolerance", .unit = "rad, rad/s"},
        opt_max_work(&a->max_work, &a->have_work),
        bike_cli_opt_out("write simulation.csv (SI units), "
                         "simulation.png/.svg/.pdf, for the nonlinear "
                         "model simulation_path.png/.svg/.pdf (the contact "
                         "paths from above), and summary.json",
                         &a->outdir),
        bike_cli_opt_formats(&a->formats),
        bike_cli_opt_force(BIKE_CLI_FORCE_OUT "; and allow more than "
                           BIKE_STR(BIKE_RUN_SIM_ROWS_BOUND) " rows "
                           "(--duration / --step)",
                           &a->force),
        bike_cli_opt_json("print the summary as one JSON object on stdout",
                          &a->json),
    };
    const bike_cli_spec spec = {"sim", USAGE, ABOUT, epi, opts,
                                sizeof(opts) / sizeof(opts[0]), "design",
                                1, &a->path, NULL};
    int code;

    (void)snprintf(epi, cap, EPILOGUE, BIKE_SIM_BLOWUP, X0_MAX_DEG);
    opts[0].given = &a->have_speed;
    if ((code = bike_cli_parse(&spec, argc, argv)) != BIKE_CLI_RUN) {
        return code;
    }
    return check_args(a);
}

/* The final values of a linear model's states beyond the bicycle's
 * (radians and rad/s in degrees, a torque in N m). */
static void print_extra(FILE *f, const bike_sim_result *r)
{
    size_t k;

    fprintf(f, "final, the model's other states:");
    for (k = 0; k < r->nout; k++) {
        double y = r->y[r->nout * (r->n - 1) + k];
        int torque = (strcmp(r->out_units[k], "N m") == 0);
        fprintf(f, " %s %.6g %s", r->out_names[k], torque ? y : y / DEG,
                torque ? "N m"
                       : (strcmp(r->out_units[k], "rad/s") == 0) ? "deg/s"
                                                                 : "deg");
    }
    fputc('\n', f);
}

static void print_human(FILE *f, const bike_design *d, const sim_args *a,
                        const bike_response *s)
{
    const double *x = s->final_state;
    char ctl[160];
    int j;

    {
        bike_text who = BIKE_TEXT_INIT;
        bike_text_rider(&who, d);
        fprintf(f, "design: %s (%s), %s\n", d->name, a->path,
                bike_text_str(&who));
        bike_text_free(&who);
    }
    if (s->nonlinear) {
        fprintf(f, "model: nonlinear Whipple bicycle, forward speed %s\n",
                s->hold_speed ? "held by the rear drive" : "free");
    } else if (a->model == 2) {
        fprintf(f, "model: linear leaning rider (Moore 2012), joint k9 = "
                   "%.6g N m/rad, c9 = %.6g N m s/rad\n",
                a->lean.k9, a->lean.c9);
    } else {
        fprintf(f, "model: linear benchmark (Meijaard et al. 2007)\n");
    }
    fprintf(f, "speed: %.6g m/s, control: %s\n", a->rq.o.speed,
            bike_report_law_text(ctl, sizeof(ctl), s));
    fprintf(f, "%s [1/s]:",
            (a->rq.o.control == BIKE_CONTROL_NONE)
                ? "eigenvalues of the linear model"
                : "closed-loop eigenvalues of the linear model");
    for (j = 0; j < ((s->order > 0) ? (int)s->order : 4); j++) {
        fprintf(f, " %.6g%+.6gi", bike_text_nz(s->re[j]),
                bike_text_nz(s->im[j]));
    }
    fprintf(f, "\nlinear model %s; slowest mode: max Re = %.6g 1/s, time "
               "constant %.6g s\n",
            s->stable ? "stable" : "unstable", s->max_re, s->tau);
    fprintf(f, "rows: %zu (0 to %.6g s every %.6g s)\n", s->rows,
            (s->rows > 0) ? s->final_time : 0.0, a->rq.o.step);
    fprintf(f, "peaks: roll %.6g deg, steer %.6g deg, roll rate %.6g "
               "deg/s, steer rate %.6g deg/s, steer torque %.6g N m\n",
            s->peak[0] / DEG, s->peak[1] / DEG, s->peak[2] / DEG,
            s->peak[3] / DEG, s->peak_torque);
    if (s->rows > 0) {
        fprintf(f, "final state: roll %.6g deg, steer %.6g deg, roll "
                   "rate %.6g deg/s, steer rate %.6g deg/s\n",
                x[0] / DEG, x[1] / DEG, x[2] / DEG, x[3] / DEG);
    }
    if ((s->lin_sim != NULL) && (s->rows > 0)) {
        print_extra(f, &s->run);
    }
    if (s->nonlinear && (s->rows > 0)) {
        fprintf(f, "forward speed: %.6g to %.6g m/s, %.6g m/s at the end; "
                   "energy drift %.3g (relative), front contact residual "
                   "%.3g m\n",
                s->speed_min, s->speed_max, s->final_speed, s->energy_drift,
                s->max_residual);
    }
    if (s->nonlinear && s->ended) {
        fprintf(f, "run: %s\n", s->end_msg);
    } else if (s->diverged) {
        fprintf(f, "run: the response diverges (see the warning)\n");
    } else {
        fprintf(f, "run: the response %s\n",
                s->decays ? "decays" : "does not decay");
    }
    if (a->outdir != NULL) {
        fprintf(f, "wrote %s/simulation.csv, simulation.png/.svg%s, "
                   "summary.json\n",
                a->outdir,
                s->nonlinear ? ", simulation_path.png/.svg" : "");
    }
}

/* The warnings of s on stderr. */
static void print_warnings(const sim_args *a, const bike_response *s)
{
    char w[BIKE_REPORT_MAX_WARNINGS][BIKE_REPORT_WARN_LEN];
    size_t k, n = bike_report_response_warnings(s, w,
                                                BIKE_REPORT_MAX_WARNINGS);

    for (k = 0; k < n; k++) {
        bike_cli_error_in("sim", a->path, "warning: %s", w[k]);
    }
}

/* The design of the run; a design or a start of a->rq.o the nonlinear
 * model cannot take (bike_run_sim_check) is bad input (exit 2), found
 * before any folder is made. */
static int take_design(sim_args *a, const bike_design *d,
                           const bike_model *m)
{
    bike_err err;

    a->rq.m = m;
    a->rq.p = &d->p;
    if (a->model == 2) {
        /* Refused as eig --model rider-lean refuses it. */
        int st = bike_run_lean_model(d, a->have_k9 ? a->k9
                                                   : BIKE_LEAN_K9_DEFAULT,
                                     a->have_c9 ? a->c9
                                                : BIKE_LEAN_C9_DEFAULT,
                                     &a->lean, &err);
        if (st != BIKE_OK) {
            bike_cli_fail("sim", a->path, &err);
            return bike_cli_exit_code(st);
        }
        a->rq.lean = &a->lean;
    }
    if (bike_run_sim_check(&a->rq, &err) == BIKE_OK) {
        return BIKE_EXIT_OK;
    }
    /* A start the model refuses (at its key "x0") is --x0's fault. */
    if ((err.kind == BIKE_ERR_KEY) && (strcmp(err.key, "x0") == 0)) {
        char rule[BIKE_ERR_MSG];
        (void)snprintf(rule, sizeof(rule), "%s", bike_err_rule(&err));
        (void)bike_err_option(&err, BIKE_EINVAL, "--x0",
                              "--x0 %g,%g,%g,%g: %s", a->x0deg[0], a->x0deg[1],
                              a->x0deg[2], a->x0deg[3], rule);
    }
    bike_cli_fail("sim", a->path, &err);
    return BIKE_EXIT_USAGE;
}

/* simulation.csv, the figure and summary.json (text) into out. */
static int write_files(bike_out *out, const bike_design *d,
                       const bike_response *s, const char *text,
                       bike_err *err)
{
    int st = bike_report_response_files(out, "simulation", d->name, NULL,
                                        bike_report_response_unstable(s), s,
                                        err);
    return (st == BIKE_OK) ? bike_out_write(out, "summary.json", text, err)
                           : st;
}

int bike_cmd_sim(int argc, char **argv)
{
    sim_args a;
    char epi[sizeof(EPILOGUE) + 32], *text = NULL;
    bike_design d;
    bike_model m;
    bike_out *out = NULL;
    bike_response s;
    bike_err err;
    bike_cli_sim_progress prog;
    int code, st;

    memset(&a, 0, sizeof(a));
    memset(&s, 0, sizeof(s));
    memset(&prog, 0, sizeof(prog));
    bike_run_sim_defaults(&a.rq);
    a.x0deg[0] = a.rq.o.x0[0] / DEG;
    a.x0deg[1] = a.rq.o.x0[1] / DEG;
    if ((code = parse(argc, argv, &a, epi, sizeof(epi))) != BIKE_CLI_RUN) {
        return code;
    }
    if (a.control_file != NULL) {
        if (bike_io_law_load(a.control_file, &a.law, &err) != BIKE_OK) {
            bike_cli_error("sim", "--control-file: %s", err.msg);
            return BIKE_EXIT_USAGE;
        }
        if (a.have_limit && (a.law.torque_limit > 0.0)) {
            return bike_cli_option_error("sim", USAGE, "--torque-limit",
                                         "--torque-limit and the law "
                                         "file's torque_limit: one limit at "
                                         "a time");
        }
        a.have_schedule = 1;
    }
    a.rq.law = a.have_schedule ? &a.law : NULL;
    if (((code = bike_cli_load_design("sim", a.path, &d, &m)) !=
         BIKE_EXIT_OK) ||
        ((code = take_design(&a, &d, &m)) != BIKE_EXIT_OK) ||
        ((code = bike_cli_open_out("sim", a.outdir, a.formats, a.force,
                                     &out)) !=
         BIKE_EXIT_OK)) {
        return code;
    }
    /* The run, the eigenvalues of the linear closed loop (torque limit
     * ignored), the table, the figure and the summary; a long run's
     * progress on a terminal. */
    if (isatty(2)) {
        bike_cli_progress_start(&prog.clock);
        prog.duration = a.rq.o.duration;
        prog.bound = a.rq.o.max_rhs;
        a.rq.o.progress = bike_cli_progress_sim;
        a.rq.o.progress_ctx = &prog;
    }
    st = bike_run_sim(&a.rq, &s, &err);
    if (prog.shown) {
        fputc('\n', stderr);
    }
    if (st != BIKE_OK) {
        bike_cli_fail("sim", a.path, &err);
        code = bike_cli_exit_code(st);
        goto done;
    }
    text = bike_json_finish(
        bike_report_json_sim(&d, a.path, &a.rq.o, &s, a.outdir));
    if (text == NULL) {
        bike_cli_error("sim", "out of memory");
        code = BIKE_EXIT_FAIL;
    } else if ((out != NULL) &&
               ((st = write_files(out, &d, &s, text, &err)) != BIKE_OK)) {
        bike_cli_fail("sim", NULL, &err);
        code = bike_cli_exit_code(st);
    } else {
        code = bike_cli_commit("sim", out);
        out = NULL;
    }
    if (code == BIKE_EXIT_OK) {
        print_human(a.json ? stderr : stdout, &d, &a, &s);
        print_warnings(&a, &s);
        if (s.failed) {
            bike_cli_error_in("sim", a.path, "integration failed: %s%s",
                              s.fail_msg,
                              s.run.work_bound
                                  ? " (--max-work raises the bound)"
                                  : "");
            code = BIKE_EXIT_FAIL;
        }
        if (a.json) {
            bike_cli_print_text(text);
        }
    }
done:
    bike_out_abort(out);
    bike_response_free(&s);
    free(text);
    return code;
}
