/* cmd_analyze.c: `bikedesign analyze DESIGN.json --out DIR`: the whole
 * story of one design, the seed lab's report generated: eigenvalues over
 * speed with the speeds of interest found automatically, a simulation in
 * each regime explained by the eigenvalues and eigenvectors at its speed,
 * feedback gains from the root locus with closed-loop simulations, the
 * geometry drawing and report.md with the parameter table. */
#include "bike_cli.h"
#include "bike_eig.h"
#include "bike_io.h"
#include "bike_model.h"
#include "bike_numeric.h"
#include "bike_params.h"
#include "bike_report.h"
#include "bike_report_analyze.h"
#include "bike_report_rlocus.h"
#include "bike_report_sim.h"
#include "bike_rlocus.h"
#include "bike_sim.h"

#include <cjson/cJSON.h>
#include <math.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

static const char USAGE[] =
    "bikedesign analyze DESIGN.json --out DIR [--from 0] [--to 10]\n"
    "                          [--rate-speed 2] [--angle-speed 8] "
    "[--json]";

/* The seed lab's choices: eigenvalues over 0-10 m/s, roll-rate feedback at
 * 2 m/s and roll-angle feedback at 8 m/s, 5 s simulations from
 * x0 = [5 deg, -2 deg, 0, 0]. */
#define ANALYZE_POINTS 1001
#define ANALYZE_RATE_SPEED 2.0
#define ANALYZE_ANGLE_SPEED 8.0
#define ANALYZE_DURATION 5.0

static void help(void)
{
    printf("Usage: %s\n\n"
           "Analyzes one design with the linearized benchmark model "
           "(Meijaard et al.\n2007) and writes a report folder: "
           "eigenvalues over speed with the\nspeeds of interest (weave "
           "onset, weave speed, capsize speed), an\nuncontrolled simulation "
           "in each regime with the growth or decay rates,\nfrequencies and "
           "roll-steer phase read from the eigenvalues and\neigenvectors, "
           "steer-torque feedback gains from the root locus\n(roll rate at "
           "--rate-speed, roll angle at --angle-speed) with\nclosed-loop "
           "simulations, the geometry drawing, and report.md.\n\n"
           "  --out DIR          the report folder (required)\n"
           "  --from V, --to V   speed range [m/s] (default 0 to 10)\n"
           "  --rate-speed V     roll-rate feedback speed (default 2)\n"
           "  --angle-speed V    roll-angle feedback speed (default 8)\n"
           "  --json             print the summary as one JSON object\n"
           "  --help             this text\n\n"
           "Exit: 0 ok, 1 the work failed, 2 bad usage or input.\n",
           USAGE);
}

static void add_missing(bike_analysis *a, const char *what)
{
    size_t n = strlen(a->missing);
    (void)snprintf(a->missing + n, sizeof(a->missing) - n, "%s- %s\n",
                   (n > 0) ? "" : "", what);
}

static void add_regime(bike_analysis *a, const char *label, const char *slug,
                       const char *why, double v)
{
    bike_analyze_regime *r;

    if ((a->nreg == BIKE_ANALYZE_MAX_REGIMES) || !isfinite(v) ||
        (v < a->from) || (v > a->to)) {
        return;
    }
    r = &a->reg[a->nreg++];
    memset(r, 0, sizeof(*r));
    (void)snprintf(r->label, sizeof(r->label), "%s", label);
    (void)snprintf(r->slug, sizeof(r->slug), "%s", slug);
    (void)snprintf(r->why, sizeof(r->why), "%s", why);
    r->v = v;
}

/* Regime speeds, each the middle of the speed band it stands for, so the
 * behaviour shown is typical of the band and not of its ends. */
static void choose_regimes(bike_analysis *a)
{
    double lo_band = a->from;
    size_t i;

    a->nreg = 0;
    if (isfinite(a->onset) && isfinite(a->weave) && (a->onset < a->weave)) {
        add_regime(a, "below the weave onset", "below_onset",
                   "the middle of [from, v_d]: all four eigenvalues real",
                   0.5 * (a->from + a->onset));
        lo_band = a->onset;
    }
    if (isfinite(a->weave)) {
        add_regime(a, "below the weave speed", "below_weave",
                   (lo_band == a->from)
                       ? "the middle of [from, v_w]"
                       : "the middle of [v_d, v_w]: the weave oscillates "
                         "and grows",
                   0.5 * (lo_band + a->weave));
    }
    for (i = 0; i < a->set.n; i++) {
        double lo = fmax(a->set.iv[i].lo, a->from);
        double hi = fmin(a->set.iv[i].hi, a->to);
        if (hi > lo) {
            add_regime(a, "inside the self-stable range", "stable",
                       "the middle of the first self-stable interval "
                       "(within the range)",
                       0.5 * (lo + hi));
            break;
        }
    }
    if (isfinite(a->capsize) && (a->capsize < a->to)) {
        add_regime(a, "above the capsize speed", "above_capsize",
                   "the middle of [v_c, to]: the capsize root is positive",
                   0.5 * (a->capsize + a->to));
    }
    if (a->nreg == 0) {
        add_regime(a, "in the middle of the range", "middle",
                   "the middle of [from, to] (no speed of interest in the "
                   "range)",
                   0.5 * (a->from + a->to));
    }
}

/* Eigenvalues and eigenvector readings at the regime speed. */
static int eig_at(bike_eig_ws *ws, const bike_model *m, double v,
                  bike_analyze_mode out[4])
{
    double A[16], re[4], im[4], vre[16], vim[16];
    bike_mode mode[4], dummy[4];
    double sre[4], sim_[4];
    size_t j;
    int st;

    bike_model_A(m, v, A);
    st = bike_eig_vectors(ws, A, re, im, vre, vim);
    if (st != BIKE_OK) {
        return st;
    }
    /* bike_eig_vectors orders as bike_eig_values (sorted); name them. */
    memcpy(sre, re, sizeof(re));
    memcpy(sim_, im, sizeof(im));
    bike_eig_sort(sre, sim_, dummy);
    for (j = 0; j < 4; j++) {
        mode[j] = dummy[j];
    }
    for (j = 0; j < 4; j++) {
        bike_report_analyze_mode(re, im, mode, vre, vim, j, &out[j]);
    }
    return BIKE_OK;
}

static cJSON *modes_json(const bike_analyze_mode *m)
{
    cJSON *arr = cJSON_CreateArray();
    size_t j;

    for (j = 0; j < 4; j++) {
        cJSON *o = cJSON_CreateObject();
        cJSON_AddStringToObject(o, "mode", bike_mode_name(m[j].mode));
        cJSON_AddNumberToObject(o, "re", m[j].re);
        cJSON_AddNumberToObject(o, "im", m[j].im);
        cJSON_AddNumberToObject(o, "frequency_hz",
                                fabs(m[j].im) / (2.0 * BIKE_PI));
        cJSON_AddItemToObject(o, "steer_roll_ratio",
                              bike_cli_json_num(m[j].steer_roll));
        cJSON_AddItemToObject(o, "steer_roll_phase_deg",
                              bike_cli_json_num(m[j].phase_deg));
        cJSON_AddItemToArray(arr, o);
    }
    return arr;
}

static cJSON *measured_json(const bike_analyze_measured *s)
{
    cJSON *o;

    if (!s->have) {
        return cJSON_CreateNull();
    }
    o = cJSON_CreateObject();
    cJSON_AddBoolToObject(o, "failed", s->failed);
    cJSON_AddItemToObject(o, "roll_envelope_rate", bike_cli_json_num(s->rate));
    cJSON_AddItemToObject(o, "roll_frequency_hz", bike_cli_json_num(s->freq_hz));
    cJSON_AddNumberToObject(o, "final_phi", s->final_phi);
    cJSON_AddNumberToObject(o, "final_delta", s->final_delta);
    return o;
}

static cJSON *summary_json(const bike_analysis *a, const char *outdir)
{
    cJSON *o = cJSON_CreateObject(), *arr, *soi;
    size_t i;

    cJSON_AddStringToObject(o, "design", a->d->name);
    cJSON_AddStringToObject(o, "file", a->path);
    cJSON_AddNumberToObject(o, "from", a->from);
    cJSON_AddNumberToObject(o, "to", a->to);
    arr = cJSON_CreateArray();
    for (i = 0; i < a->set.n; i++) {
        cJSON *pair = cJSON_CreateArray();
        cJSON_AddItemToArray(pair, cJSON_CreateNumber(a->set.iv[i].lo));
        cJSON_AddItemToArray(pair, bike_cli_json_num(a->set.iv[i].hi));
        cJSON_AddItemToArray(arr, pair);
    }
    cJSON_AddItemToObject(o, "stable_intervals", arr);
    cJSON_AddItemToObject(o, "weave_speed", bike_cli_json_num(a->weave));
    cJSON_AddItemToObject(o, "capsize_speed", bike_cli_json_num(a->capsize));
    cJSON_AddItemToObject(o, "lowest_stable_speed", bike_cli_json_num(a->lowest));
    cJSON_AddItemToObject(o, "weave_onset_speed", bike_cli_json_num(a->onset));
    soi = cJSON_CreateArray();
    if (isfinite(a->onset)) {
        cJSON_AddItemToArray(soi, cJSON_CreateNumber(a->onset));
    }
    if (isfinite(a->weave)) {
        cJSON_AddItemToArray(soi, cJSON_CreateNumber(a->weave));
    }
    if (isfinite(a->capsize)) {
        cJSON_AddItemToArray(soi, cJSON_CreateNumber(a->capsize));
    }
    cJSON_AddItemToObject(o, "speeds_of_interest", soi);
    arr = cJSON_CreateArray();
    for (i = 0; i < a->nreg; i++) {
        cJSON *r = cJSON_CreateObject();
        cJSON_AddStringToObject(r, "regime", a->reg[i].label);
        cJSON_AddNumberToObject(r, "speed", a->reg[i].v);
        cJSON_AddItemToObject(r, "modes", modes_json(a->reg[i].m));
        cJSON_AddItemToObject(r, "simulation", measured_json(&a->reg[i].sim));
        if (a->reg[i].plot[0] != '\0') {
            cJSON_AddStringToObject(r, "plot", a->reg[i].plot);
        }
        cJSON_AddItemToArray(arr, r);
    }
    cJSON_AddItemToObject(o, "regimes", arr);
    arr = cJSON_CreateArray();
    for (i = 0; i < a->ngain; i++) {
        const bike_analyze_gain *g = &a->gain[i];
        cJSON *r = cJSON_CreateObject(), *cl = cJSON_CreateArray();
        size_t j;
        cJSON_AddStringToObject(r, "feedback", g->feedback);
        cJSON_AddNumberToObject(r, "speed", g->v);
        cJSON_AddItemToObject(r, "gain",
                              g->chosen ? cJSON_CreateNumber(g->k)
                                        : cJSON_CreateNull());
        cJSON_AddStringToObject(r, "unit", g->unit);
        cJSON_AddStringToObject(r, "stabilizing_gains", g->stabilizing);
        for (j = 0; g->chosen && (j < 4); j++) {
            cJSON *pair = cJSON_CreateArray();
            cJSON_AddItemToArray(pair, cJSON_CreateNumber(g->cl_re[j]));
            cJSON_AddItemToArray(pair, cJSON_CreateNumber(g->cl_im[j]));
            cJSON_AddItemToArray(cl, pair);
        }
        cJSON_AddItemToObject(r, "closed_loop_eigenvalues", cl);
        cJSON_AddItemToObject(r, "simulation", measured_json(&g->sim));
        cJSON_AddItemToArray(arr, r);
    }
    cJSON_AddItemToObject(o, "gains", arr);
    if (a->missing[0] != '\0') {
        cJSON_AddStringToObject(o, "missing", a->missing);
    }
    if (outdir != NULL) {
        cJSON_AddStringToObject(o, "out", outdir);
    }
    return o;
}

/* One simulation: CSV, figure, and what it showed.  The figure's angle
 * axes are clipped at +/-90 deg when the eigenvalues say it is unstable. */
static int simulate(const bike_model *m, bike_out *out, const char *design,
                    double v, bike_control c, double k, int unstable,
                    const char *name, const char *law_text,
                    bike_analyze_measured *meas, bike_err *err)
{
    bike_sim_opts o;
    bike_sim_result r;
    bike_sim_plot_info info;
    char csv[96];
    int st;

    memset(&r, 0, sizeof(r));
    bike_sim_defaults(&o);
    o.speed = v;
    o.duration = ANALYZE_DURATION;
    o.control = c;
    o.gain = k;
    st = bike_sim_run(m, &o, &r, err);
    if ((st != BIKE_OK) && (st != BIKE_EFAIL)) {
        bike_sim_result_free(&r);
        return st;
    }
    if (r.n == 0) {
        bike_sim_result_free(&r);
        return bike_err_set(err, BIKE_EFAIL,
                            "simulation at %g m/s produced no rows", v);
    }
    bike_report_analyze_measure(r.t, r.x, r.n, (st == BIKE_EFAIL) || r.failed,
                                meas);
    info.design = design;
    info.speed = v;
    info.control = law_text;
    info.duration = o.duration;
    info.torque_limit = 0.0;
    info.unstable = unstable || meas->failed;
    (void)snprintf(csv, sizeof(csv), "%s.csv", name);
    st = bike_report_sim_csv(out, csv, &r, err);
    if (st == BIKE_OK) {
        st = bike_report_sim_plot(out, name, &info, &r, err);
    }
    bike_sim_result_free(&r);
    return st;
}

static void set_text(const bike_rlocus_set *set, char *buf, size_t cap)
{
    size_t i, pos = 0;

    buf[0] = '\0';
    if (set->n == 0) {
        (void)snprintf(buf, cap, "none");
        return;
    }
    for (i = 0; i < set->n; i++) {
        char lo[32], hi[32];
        int n;
        if (isinf(set->iv[i].lo)) {
            (void)snprintf(lo, sizeof(lo), "(-inf");
        } else {
            (void)snprintf(lo, sizeof(lo), "[%.6g", set->iv[i].lo);
        }
        if (isinf(set->iv[i].hi)) {
            (void)snprintf(hi, sizeof(hi), "inf)");
        } else {
            (void)snprintf(hi, sizeof(hi), "%.6g]", set->iv[i].hi);
        }
        n = snprintf(buf + pos, cap - pos, "%s%s, %s", (i > 0) ? " and " : "",
                     lo, hi);
        if ((n < 0) || ((size_t)n >= cap - pos)) {
            break;
        }
        pos += (size_t)n;
    }
}

/* Gain from the root locus at speed v, its figures and the closed-loop
 * simulation. */
static int gain_at(bike_analysis *a, const bike_model *m, bike_out *out,
                   bike_rlocus_feedback fb, double v, bike_analyze_gain *g,
                   bike_err *err)
{
    bike_rlocus_opts o;
    bike_rlocus_result r;
    const char *fbname = bike_rlocus_feedback_name(fb);
    char name[64], law[128];
    size_t j;
    int st;

    memset(g, 0, sizeof(*g));
    memset(&r, 0, sizeof(r));
    (void)snprintf(g->feedback, sizeof(g->feedback), "%s", fbname);
    (void)snprintf(g->unit, sizeof(g->unit), "%s",
                   bike_rlocus_gain_unit(fb));
    g->v = v;
    bike_rlocus_defaults(&o);
    st = bike_rlocus_run(m, v, fb, &o, &r, err);
    if (st != BIKE_OK) {
        bike_rlocus_result_free(&r);
        return st;
    }
    set_text(&r.exact, g->stabilizing, sizeof(g->stabilizing));
    (void)snprintf(name, sizeof(name), "rootlocus_%s",
                   (fb == BIKE_RLOCUS_ROLL_RATE) ? "roll_rate" : "roll_angle");
    st = bike_report_rlocus_plot(out, name, a->d->name, &r, err);
    if (st != BIKE_OK) {
        bike_rlocus_result_free(&r);
        return st;
    }
    (void)snprintf(g->locus_plot, sizeof(g->locus_plot), "%s", name);
    if (r.outcome != BIKE_RLOCUS_CHOSEN) {
        (void)snprintf(g->outcome, sizeof(g->outcome), "%s",
                       (r.outcome == BIKE_RLOCUS_NONE_STABLE)
                           ? "no gain of this feedback stabilizes the "
                             "bicycle at this speed."
                           : "stabilizing gains exist, but none keeps every "
                             "closed-loop oscillation within the "
                             "bandwidth.");
        bike_rlocus_result_free(&r);
        return BIKE_OK;
    }
    g->chosen = 1;
    g->k = r.gain;
    for (j = 0; j < 4; j++) {
        g->cl_re[j] = r.cl_re[j];
        g->cl_im[j] = r.cl_im[j];
    }
    (void)snprintf(g->sign_meaning, sizeof(g->sign_meaning), "%s",
                   bike_rlocus_sign_meaning(fb, r.gain));
    bike_rlocus_result_free(&r);
    (void)snprintf(name, sizeof(name), "sim_%s",
                   (fb == BIKE_RLOCUS_ROLL_RATE) ? "roll_rate" : "roll_angle");
    (void)snprintf(law, sizeof(law), "%s feedback k = %.4g %s", fbname,
                   g->k, g->unit);
    st = simulate(m, out, a->d->name, v,
                  (fb == BIKE_RLOCUS_ROLL_RATE) ? BIKE_CONTROL_ROLL_RATE
                                                : BIKE_CONTROL_ROLL_ANGLE,
                  g->k, 0, name, law, &g->sim, err);
    if (st == BIKE_OK) {
        (void)snprintf(g->sim_plot, sizeof(g->sim_plot), "%s", name);
    }
    return st;
}

/* Runs the simulations in each regime and the two gains. */
static int dynamics(bike_analysis *a, const bike_model *m, bike_out *out,
                    double rate_speed, double angle_speed, bike_err *err)
{
    size_t i, j;
    int st;

    for (i = 0; i < a->nreg; i++) {
        bike_analyze_regime *r = &a->reg[i];
        char name[64];
        int unstable = 0;
        for (j = 0; j < 4; j++) {
            unstable |= (r->m[j].re >= 0.0);
        }
        (void)snprintf(name, sizeof(name), "sim_%zu_%s", i + 1, r->slug);
        st = simulate(m, out, a->d->name, r->v, BIKE_CONTROL_NONE, 0.0,
                      unstable, name, "no control", &r->sim, err);
        if (st != BIKE_OK) {
            return st;
        }
        (void)snprintf(r->plot, sizeof(r->plot), "%s", name);
    }
    a->ngain = 0;
    st = gain_at(a, m, out, BIKE_RLOCUS_ROLL_RATE, rate_speed,
                 &a->gain[a->ngain], err);
    if (st != BIKE_OK) {
        return st;
    }
    a->ngain++;
    st = gain_at(a, m, out, BIKE_RLOCUS_ROLL_ANGLE, angle_speed,
                 &a->gain[a->ngain], err);
    if (st != BIKE_OK) {
        return st;
    }
    a->ngain++;
    return BIKE_OK;
}

int bike_cmd_analyze(int argc, char **argv)
{
    const char *path = NULL, *outdir = NULL, *val;
    double from = 0.0, to = 10.0, rate_speed = ANALYZE_RATE_SPEED;
    double angle_speed = ANALYZE_ANGLE_SPEED;
    int json = 0, r, st, i, code = BIKE_EXIT_OK;
    size_t points = ANALYZE_POINTS, k;
    bike_design d;
    bike_model m;
    bike_err err;
    bike_stable_set full;
    bike_analysis *a = NULL;
    bike_eig_ws *ws = NULL;
    bike_out *out = NULL;
    double *v = NULL, *re = NULL, *im = NULL;
    bike_mode *mode = NULL;
    char *md = NULL, *js = NULL;
    cJSON *o;

    for (i = 1; i < argc; i++) {
        double *dst = NULL;
        const char *opt = NULL;
        if (strcmp(argv[i], "--help") == 0) {
            help();
            return BIKE_EXIT_OK;
        } else if (strcmp(argv[i], "--json") == 0) {
            json = 1;
            continue;
        } else if ((r = bike_cli_opt(argc, argv, &i, "--out", &val)) != 0) {
            if ((r < 0) || (val[0] == '\0')) {
                return bike_cli_usage_error("analyze", USAGE,
                                            "--out: needs a folder");
            }
            outdir = val;
            continue;
        } else if ((r = bike_cli_opt(argc, argv, &i, "--from", &val)) != 0) {
            dst = &from;
            opt = "--from";
        } else if ((r = bike_cli_opt(argc, argv, &i, "--to", &val)) != 0) {
            dst = &to;
            opt = "--to";
        } else if ((r = bike_cli_opt(argc, argv, &i, "--rate-speed",
                                     &val)) != 0) {
            dst = &rate_speed;
            opt = "--rate-speed";
        } else if ((r = bike_cli_opt(argc, argv, &i, "--angle-speed",
                                     &val)) != 0) {
            dst = &angle_speed;
            opt = "--angle-speed";
        } else if ((argv[i][0] == '-') && (argv[i][1] != '\0')) {
            return bike_cli_usage_error("analyze", USAGE,
                                        "unknown option '%s'", argv[i]);
        } else if (path == NULL) {
            path = argv[i];
            continue;
        } else {
            return bike_cli_usage_error("analyze", USAGE,
                                        "one design file only ('%s')",
                                        argv[i]);
        }
        if ((r < 0) || (bike_cli_parse_double(val, dst) != 0) ||
            (*dst < 0.0) || ((dst != &from) && !(*dst > 0.0))) {
            return bike_cli_usage_error("analyze", USAGE,
                                        "%s: needs a finite speed %s "
                                        "[m/s]",
                                        opt, (dst == &from) ? ">= 0" : "> 0");
        }
    }
    if (path == NULL) {
        return bike_cli_usage_error("analyze", USAGE, "no design file given");
    }
    if (outdir == NULL) {
        return bike_cli_usage_error("analyze", USAGE,
                                    "--out DIR is required");
    }
    if (!(to > from)) {
        return bike_cli_usage_error("analyze", USAGE,
                                    "--to must be greater than --from");
    }
    if (bike_cli_load_design("analyze", path, &d, &m) != BIKE_EXIT_OK) {
        return BIKE_EXIT_USAGE;
    }
    a = calloc(1, sizeof(*a));
    ws = bike_eig_ws_alloc();
    v = malloc(points * sizeof(*v));
    re = malloc(4 * points * sizeof(*re));
    im = malloc(4 * points * sizeof(*im));
    mode = malloc(4 * points * sizeof(*mode));
    if ((a == NULL) || (ws == NULL) || (v == NULL) || (re == NULL) ||
        (im == NULL) || (mode == NULL)) {
        bike_cli_error("analyze", "out of memory");
        code = BIKE_EXIT_FAIL;
        goto done;
    }
    a->d = &d;
    a->path = path;
    a->from = from;
    a->to = to;
    a->sim_duration = ANALYZE_DURATION;
    a->x0[0] = 5.0 * BIKE_PI / 180.0;
    a->x0[1] = -2.0 * BIKE_PI / 180.0;

    /* Speeds of interest: the exact set (as `bikedesign eig`). */
    st = bike_eig_stable_exact(&m, 0.0, HUGE_VAL, &full, &err);
    if (st != BIKE_OK) {
        bike_cli_error("analyze", "%s: %s", path, err.msg);
        code = BIKE_EXIT_FAIL;
        goto done;
    }
    a->set.n = 0;
    for (k = 0; k < full.n; k++) {
        if ((full.iv[k].hi > from) && (full.iv[k].lo < to)) {
            a->set.iv[a->set.n++] = full.iv[k];
        }
    }
    a->weave = bike_eig_weave_speed(&a->set);
    a->capsize = bike_eig_capsize_speed(&a->set);
    a->lowest = bike_eig_lowest_stable(&a->set);
    a->onset = bike_eig_weave_onset(&m, from, to);
    choose_regimes(a);
    for (k = 0; k < a->nreg; k++) {
        st = eig_at(ws, &m, a->reg[k].v, a->reg[k].m);
        if (st != BIKE_OK) {
            bike_cli_error("analyze", "%s: eigenvectors at %g m/s failed",
                           path, a->reg[k].v);
            code = BIKE_EXIT_FAIL;
            goto done;
        }
    }
    for (k = 0; k < points; k++) {
        v[k] = (k + 1 == points)
                   ? to
                   : from + (to - from) * (double)k / (double)(points - 1);
    }
    st = bike_eig_sweep(ws, &m, v, points, re, im, mode);
    if (st != BIKE_OK) {
        bike_cli_error("analyze", "%s: eigenvalue sweep failed", path);
        code = BIKE_EXIT_FAIL;
        goto done;
    }

    st = bike_out_open(outdir, &out, &err);
    if (st != BIKE_OK) {
        bike_cli_error("analyze", "%s", err.msg);
        code = bike_cli_exit_code(st);
        goto done;
    }
    {
        bike_eig_table t;
        t.n = points;
        t.v = v;
        t.re = re;
        t.im = im;
        t.mode = mode;
        st = bike_report_eig_csv(out, "eigenvalues.csv", &t, &err);
        if (st == BIKE_OK) {
            st = bike_report_eig_plot(out, "eigenvalues", d.name, &t,
                                      &a->set, a->weave, a->capsize, &err);
        }
        if (st != BIKE_OK) {
            goto fail_out;
        }
        (void)snprintf(a->eig_plot, sizeof(a->eig_plot), "eigenvalues");
    }
    st = dynamics(a, &m, out, rate_speed, angle_speed, &err);
    if (st != BIKE_OK) {
        goto fail_out;
    }
    {
        bike_err gerr;
        char title[256];
        (void)snprintf(title, sizeof(title), "Geometry of %s", d.name);
        if (bike_report_geometry(out, "geometry", title, &d, 1, &gerr) ==
            BIKE_OK) {
            (void)snprintf(a->geom_plot, sizeof(a->geom_plot), "geometry");
        } else {
            char msg[BIKE_ERR_MSG + 32];
            (void)snprintf(msg, sizeof(msg), "Geometry drawing: %s.",
                           gerr.msg);
            add_missing(a, msg);
        }
    }
    md = bike_report_analyze_md(a);
    o = summary_json(a, NULL);
    js = (o != NULL) ? cJSON_Print(o) : NULL;
    cJSON_Delete(o);
    if ((md == NULL) || (js == NULL)) {
        st = bike_err_set(&err, BIKE_ENOMEM, "out of memory");
        goto fail_out;
    }
    st = bike_out_write(out, "report.md", md, &err);
    if (st == BIKE_OK) {
        st = bike_out_write(out, "summary.json", js, &err);
    }
    if (st != BIKE_OK) {
        goto fail_out;
    }
    st = bike_out_commit(out, &err);
    out = NULL;
    if (st != BIKE_OK) {
        bike_cli_error("analyze", "%s", err.msg);
        code = bike_cli_exit_code(st);
        goto done;
    }

    {
        FILE *h = json ? stderr : stdout;
        fprintf(h, "design: %s (%s)\n", d.name, path);
        const double sp[3] = {a->onset, a->weave, a->capsize};
        static const char *const SPN[3] = {"weave onset", "weave speed",
                                           "capsize speed"};
        for (k = 0; k < 3; k++) {
            if (isfinite(sp[k])) {
                fprintf(h, "%s: %.6g m/s\n", SPN[k], sp[k]);
            } else {
                fprintf(h, "%s: none in range\n", SPN[k]);
            }
        }
        for (k = 0; k < a->nreg; k++) {
            fprintf(h, "regime %zu: %s at %.4g m/s\n", k + 1,
                    a->reg[k].label, a->reg[k].v);
        }
        if (a->missing[0] != '\0') {
            fprintf(h, "not done:\n%s", a->missing);
        }
        fprintf(h, "wrote %s/report.md\n", outdir);
    }
    if (json) {
        char *s;
        o = summary_json(a, outdir);
        s = (o != NULL) ? cJSON_Print(o) : NULL;
        if (s != NULL) {
            printf("%s\n", s);
        }
        free(s);
        cJSON_Delete(o);
    }
    goto done;
fail_out:
    bike_cli_error("analyze", "%s", err.msg);
    code = bike_cli_exit_code(st);
    bike_out_abort(out);
done:
    free(md);
    free(js);
    free(v);
    free(re);
    free(im);
    free(mode);
    free(a);
    bike_eig_ws_free(ws);
    return code;
}
