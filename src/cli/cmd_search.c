/* cmd_search.c: `bikedesign search CONFIG.json`: the buildable bicycle that
 * is self-stable from the lowest speed, and its verification report. */
#define _POSIX_C_SOURCE 200809L
#include "bike_cli.h"
#include "bike_eig.h"
#include "bike_io.h"
#include "bike_io_search.h"
#include "bike_model.h"
#include "bike_numeric.h"
#include "bike_report.h"
#include "bike_report_verify.h"
#include "bike_rlocus.h"
#include "bike_search.h"
#include "bike_sim.h"

#include <cjson/cJSON.h>
#include <math.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>
#include <time.h>
#include <unistd.h>

static const char USAGE[] =
    "bikedesign search CONFIG.json [--out DIR] [--seed N] [--starts N]\n"
    "                         [--max-evals N] [--threads N] [--quiet] "
    "[--json]";

/* Speed grid of the eigenvalue figure [m/s]. */
#define PLOT_VMAX 10.0
#define PLOT_POINTS 1001

static void help(void)
{
    printf("Usage: %s\n\n"
           "Searches the design variables of CONFIG.json (bounds, "
           "constraints,\nobjective, NLopt algorithms: see "
           "designs/searches/lowspeed.json) for\nthe bicycle that is "
           "self-stable from the lowest speed, verifies the winner and "
           "writes\nbest.json, summary.json, history.csv, "
           "eigenvalues.png/.svg/.pdf,\ngeometry.png/.svg/.pdf and "
           "report.md into DIR.  Verification: time\nresponses without "
           "control inside the stable range and just below it\n"
           "(sim_inside.*, sim_below.*, or sim_<v>ms.* for verify."
           "sim_speeds) and the\ngains of verify.gains (default "
           "roll-rate at 2 m/s, roll-angle at 8 m/s)\nwhere the winner "
           "is not self-stable (gains_<feedback>_<v>ms_rootlocus.*,\n"
           "_gains.*, _simulation.*).  A winner that fails verification "
           "is reported\nas such (summary.json \"verification\": "
           "{\"passed\": false}).\n\n"
           "  --out DIR        result folder (default results/<config "
           "name>)\n"
           "  --seed N         seed of the search (overrides the config)\n"
           "  --starts N       number of starts\n"
           "  --max-evals N    evaluations per start\n"
           "  --threads N      worker threads (the result does not depend "
           "on it)\n"
           "  --quiet          no progress line\n"
           "  --json           print the result as one JSON object on "
           "stdout\n"
           "  --help           this text\n\n"
           "Exit: 0 a self-stable design was found and verified, 1 none "
           "was found or\nthe winner failed its verification (the results "
           "are written and report.md\nsays why), 2 bad usage or input "
           "(nothing is written).\n",
           USAGE);
}

typedef struct progress_ctx {
    struct timespec t0;
} progress_ctx;

static double elapsed(const struct timespec *t0)
{
    struct timespec t;
    clock_gettime(CLOCK_MONOTONIC, &t);
    return (double)(t.tv_sec - t0->tv_sec) +
           1e-9 * (double)(t.tv_nsec - t0->tv_nsec);
}

static void progress(void *ctx, size_t evals, size_t budget, double best)
{
    progress_ctx *p = ctx;
    double t = elapsed(&p->t0);
    double eta = (evals > 0) ? t * ((double)budget / (double)evals - 1.0)
                             : 0.0;

    if (best < BIKE_SEARCH_PENALTY) {
        fprintf(stderr, "\r%zu/%zu evaluations, best %.6f m/s, %.1f s, "
                        "ETA %.1f s   ",
                evals, budget, best, t, fmax(eta, 0.0));
    } else {
        fprintf(stderr, "\r%zu/%zu evaluations, no stable design yet, "
                        "%.1f s   ",
                evals, budget, t);
    }
}

static cJSON *num(double x)
{
    return isfinite(x) ? cJSON_CreateNumber(x) : cJSON_CreateNull();
}

static cJSON *variables_json(const bike_search_config *c,
                             const bike_search_result *r,
                             const double *base_x)
{
    cJSON *o = cJSON_CreateObject();
    size_t i;

    for (i = 0; i < c->nvars; i++) {
        cJSON *v = cJSON_CreateObject();
        cJSON_AddNumberToObject(v, "value", r->top[0].x[i]);
        cJSON_AddNumberToObject(v, "base", base_x[i]);
        cJSON_AddNumberToObject(v, "lower", c->var[i].lo);
        cJSON_AddNumberToObject(v, "upper", c->var[i].hi);
        cJSON_AddStringToObject(v, "unit", bike_search_var_unit(&c->var[i]));
        cJSON_AddStringToObject(v, "at_bound",
                                r->at_lower[i]   ? "lower"
                                : r->at_upper[i] ? "upper"
                                                 : "none");
        cJSON_AddItemToObject(o, c->var[i].name, v);
    }
    return o;
}

/* The winner's exact stable set over [0, inf) (what `eig` reports). */
static int exact_set(const bike_params *p, bike_stable_set *s, bike_err *err)
{
    bike_model m;
    int st = bike_model_from_params(p, &m, err);

    if (st == BIKE_OK) {
        st = bike_eig_stable_exact(&m, 0.0, HUGE_VAL, s, err);
    }
    return st;
}

static int eig_series(const bike_params *p, const char *label, double *v,
                      double *re, double *im, bike_mode *mode,
                      bike_eig_series *s, bike_err *err)
{
    bike_model m;
    bike_eig_ws *ws;
    size_t i;
    int st;

    for (i = 0; i < PLOT_POINTS; i++) {
        v[i] = PLOT_VMAX * (double)i / (double)(PLOT_POINTS - 1);
    }
    st = bike_model_from_params(p, &m, err);
    if (st != BIKE_OK) {
        return st;
    }
    ws = bike_eig_ws_alloc();
    if (ws == NULL) {
        return bike_err_set(err, BIKE_ENOMEM, "out of memory");
    }
    st = bike_eig_sweep(ws, &m, v, PLOT_POINTS, re, im, mode);
    bike_eig_ws_free(ws);
    if (st != BIKE_OK) {
        return bike_err_set(err, st, "eigenvalue sweep failed");
    }
    s->label = label;
    s->t.n = PLOT_POINTS;
    s->t.v = v;
    s->t.re = re;
    s->t.im = im;
    s->t.mode = mode;
    return exact_set(p, &s->set, err);
}

static void fmt_set(char *buf, size_t cap, const bike_stable_set *s)
{
    size_t i, used = 0;

    buf[0] = '\0';
    if (s->n == 0) {
        (void)snprintf(buf, cap, "none");
        return;
    }
    for (i = 0; i < s->n && used < cap; i++) {
        int n;
        if (isinf(s->iv[i].hi)) {
            n = snprintf(buf + used, cap - used, "%s[%.6f, inf)",
                         (i > 0) ? " " : "", s->iv[i].lo);
        } else {
            n = snprintf(buf + used, cap - used, "%s[%.6f, %.6f]",
                         (i > 0) ? " " : "", s->iv[i].lo, s->iv[i].hi);
        }
        if (n < 0) {
            break;
        }
        used += (size_t)n;
    }
}

static int write_history(bike_out *out, const bike_search_result *r,
                         bike_err *err)
{
    FILE *f = bike_out_fopen(out, "history.csv", err);
    size_t s, i;

    if (f == NULL) {
        return BIKE_EIO;
    }
    /* Every evaluation that improved its start's best, and each start's
     * last evaluation (the full history is kept in memory only). */
    fprintf(f, "start,evaluation,score,best\n");
    for (s = 0; s < r->nstarts; s++) {
        const bike_search_start *st = &r->starts[s];
        double best = HUGE_VAL;
        for (i = 0; i < st->evals; i++) {
            double sc = st->history[i];
            if ((sc < best) || (i + 1 == st->evals)) {
                best = fmin(best, sc);
                fprintf(f, "%zu,%zu,%.17g,%.17g\n", s, i + 1, sc, best);
            }
        }
    }
    return bike_out_fclose(out, f, "history.csv", err);
}

/* ---- verification of the winner ---------------------------------------
 *
 * Time responses from the seed lab's x0 = [5 deg, -2 deg, 0, 0] with no
 * control: inside the winner's stable range (the middle of [lowest stable
 * speed, min(upper end, cruise speed)]) and just below it (BELOW_FACTOR x
 * the lowest stable speed, where the weave grows), or at the speeds of
 * verify.sim_speeds; and the gains of verify.gains, each chosen only at a
 * speed outside the stable set (inside it the winner needs no control).
 * The winner passes when every response does what its eigenvalues say
 * (decays exactly where the exact stable set says stable) and every gain
 * that was needed exists and its closed loop decays. */

/* "Just below" the lowest stable speed. */
static const double BELOW_FACTOR = 0.9;
/* Inside speed when the stable range does not reach the cruise speed and
 * is unbounded: this factor times its lower end. */
static const double INSIDE_UNBOUNDED_FACTOR = 1.5;

#define VERIFY_MAX_SIMS BIKE_IO_SEARCH_MAX_VERIFY

typedef struct vsim {
    char prefix[64];         /* file prefix: sim_inside, sim_below, ... */
    const char *role;        /* what the speed is */
    int expect_stable;       /* the exact stable set contains the speed */
    int agrees;              /* decays == expect_stable */
    bike_report_verify_sim s;
} vsim;

typedef struct vgain {
    char prefix[64];         /* gains_rollrate_2ms, ... */
    bike_rlocus_feedback fb;
    double speed;            /* [m/s] */
    int self_stable;         /* inside the stable set: not run */
    int ok;                  /* self-stable, or a gain whose loop decays */
    bike_report_verify_gain g;
    bike_rlocus_set exact;   /* stabilizing gains over all k */
    double cl_re[4], cl_im[4], maxre;
    double klo, khi;         /* gain range of the figures */
} vgain;

typedef struct verification {
    int have_range;          /* the winner has a stable interval */
    double lo, hi;           /* the interval verified [m/s] */
    size_t nsim;
    vsim sim[VERIFY_MAX_SIMS];
    size_t ngain;
    vgain gain[BIKE_IO_SEARCH_MAX_VERIFY];
    int passed;
} verification;

/* Whether v lies strictly inside an interval of s. */
static int in_set(const bike_stable_set *s, double v)
{
    size_t i;

    for (i = 0; i < s->n; i++) {
        if ((v > s->iv[i].lo) && (v < s->iv[i].hi)) {
            return 1;
        }
    }
    return 0;
}

/* "2" -> "2", "2.5" -> "2p5" (file names). */
static void speed_tag(char *buf, size_t cap, double v)
{
    size_t i;

    (void)snprintf(buf, cap, "%g", v);
    for (i = 0; buf[i] != '\0'; i++) {
        if (buf[i] == '.') {
            buf[i] = 'p';
        }
    }
}

static int verify_sim(bike_out *out, const bike_design *best,
                      const bike_model *m, const bike_stable_set *set,
                      double v, const char *prefix, const char *role,
                      verification *vf, bike_err *err)
{
    vsim *s = &vf->sim[vf->nsim];
    bike_sim_opts o;
    char law[160];
    int st;

    bike_sim_defaults(&o);
    o.speed = v;
    (void)snprintf(s->prefix, sizeof(s->prefix), "%s", prefix);
    s->role = role;
    s->expect_stable = in_set(set, v);
    (void)snprintf(law, sizeof(law), "no control, %s", role);
    st = bike_report_verify_sim_run(out, s->prefix, best->name, m, &o, law,
                                    &s->s, err);
    if (st != BIKE_OK) {
        return st;
    }
    s->agrees = (s->s.decays && !s->s.failed) == s->expect_stable;
    vf->nsim++;
    return BIKE_OK;
}

static int verify(bike_out *out, const bike_search_file *sf,
                  const bike_search_result *r, const bike_design *best,
                  const bike_stable_set *set, verification *vf,
                  bike_err *err)
{
    const bike_search_candidate *w = &r->top[0];
    bike_model m;
    size_t i;
    int st;

    memset(vf, 0, sizeof(*vf));
    st = bike_model_from_params(&best->p, &m, err);
    if (st != BIKE_OK) {
        return st;
    }
    if (w->ev.feasible) {
        vf->have_range = 1;
        vf->lo = w->ev.lowest;
        vf->hi = w->ev.upper;
    } else if (set->n > 0) {
        vf->have_range = 1;
        vf->lo = set->iv[0].lo;
        vf->hi = set->iv[0].hi;
    }
    if (sf->nsim > 0) {
        for (i = 0; (i < sf->nsim) && (st == BIKE_OK); i++) {
            char tag[32], prefix[64];
            speed_tag(tag, sizeof(tag), sf->sim_speeds[i]);
            (void)snprintf(prefix, sizeof(prefix), "sim_%sms", tag);
            st = verify_sim(out, best, &m, set, sf->sim_speeds[i], prefix,
                            "listed in verify.sim_speeds", vf, err);
        }
    } else if (vf->have_range) {
        double top = fmin(vf->hi, sf->cfg.cruise_speed);
        if (!(top > vf->lo)) {
            top = isfinite(vf->hi) ? vf->hi
                                   : INSIDE_UNBOUNDED_FACTOR * vf->lo;
        }
        st = verify_sim(out, best, &m, set, 0.5 * (vf->lo + top),
                        "sim_inside", "inside the stable range", vf, err);
        if ((st == BIKE_OK) && (vf->lo > 0.0)) {
            st = verify_sim(out, best, &m, set, BELOW_FACTOR * vf->lo,
                            "sim_below", "just below the lowest stable speed",
                            vf, err);
        }
    }
    for (i = 0; (i < sf->ngains) && (st == BIKE_OK); i++) {
        vgain *g = &vf->gain[vf->ngain];
        bike_rlocus_opts ro;
        bike_rlocus_result rr;
        char tag[32], fbn[16];
        size_t j, k = 0;

        (void)bike_rlocus_feedback_from_string(sf->gains[i].feedback, &g->fb);
        g->speed = sf->gains[i].speed;
        for (j = 0; sf->gains[i].feedback[j] != '\0'; j++) {
            if ((sf->gains[i].feedback[j] != '-') && (k + 1 < sizeof(fbn))) {
                fbn[k++] = sf->gains[i].feedback[j];
            }
        }
        fbn[k] = '\0';
        speed_tag(tag, sizeof(tag), g->speed);
        (void)snprintf(g->prefix, sizeof(g->prefix), "gains_%s_%sms", fbn,
                       tag);
        g->self_stable = in_set(set, g->speed);
        vf->ngain++;
        if (g->self_stable) {
            g->ok = 1;
            continue;
        }
        bike_rlocus_defaults(&ro);
        st = bike_report_verify_gains(out, g->prefix, best->name, &m,
                                      g->speed, g->fb, &ro, &rr, &g->g, err);
        if (st == BIKE_OK) {
            g->exact = rr.exact;
            memcpy(g->cl_re, rr.cl_re, sizeof(g->cl_re));
            memcpy(g->cl_im, rr.cl_im, sizeof(g->cl_im));
            g->maxre = rr.maxre;
            g->klo = rr.klo;
            g->khi = rr.khi;
            g->ok = (g->g.outcome == BIKE_RLOCUS_CHOSEN) && g->g.have_sim &&
                    g->g.sim.decays && !g->g.sim.failed;
        }
        bike_rlocus_result_free(&rr);
    }
    if (st != BIKE_OK) {
        return st;
    }
    vf->passed = 1;
    for (i = 0; i < vf->nsim; i++) {
        vf->passed = vf->passed && vf->sim[i].agrees;
    }
    for (i = 0; i < vf->ngain; i++) {
        vf->passed = vf->passed && vf->gain[i].ok;
    }
    if (!vf->have_range && (vf->nsim == 0)) {
        vf->passed = 0; /* nothing self-stable to verify */
    }
    return BIKE_OK;
}

static cJSON *complex_json(const double *re, const double *im, size_t n)
{
    cJSON *arr = cJSON_CreateArray();
    size_t i;

    for (i = 0; i < n; i++) {
        cJSON *pair = cJSON_CreateArray();
        cJSON_AddItemToArray(pair, num(re[i]));
        cJSON_AddItemToArray(pair, num(im[i]));
        cJSON_AddItemToArray(arr, pair);
    }
    return arr;
}

static cJSON *sim_json(const bike_report_verify_sim *s)
{
    cJSON *o = cJSON_CreateObject();

    cJSON_AddNumberToObject(o, "speed", s->speed);
    cJSON_AddStringToObject(o, "control", bike_sim_control_name(s->control));
    cJSON_AddItemToObject(o, "eigenvalues", complex_json(s->re, s->im, 4));
    cJSON_AddItemToObject(o, "max_real_part", num(s->max_re));
    cJSON_AddItemToObject(o, "weave_real_part", num(s->weave_re));
    cJSON_AddItemToObject(o, "weave_frequency_hz", num(s->weave_freq));
    cJSON_AddItemToObject(o, "measured_rate", num(s->sim_rate));
    cJSON_AddItemToObject(o, "measured_frequency_hz", num(s->sim_freq));
    cJSON_AddBoolToObject(o, "stable", s->stable);
    cJSON_AddBoolToObject(o, "decays", s->decays);
    cJSON_AddBoolToObject(o, "failed", s->failed);
    cJSON_AddNumberToObject(o, "peak_roll", s->peak[0]);
    cJSON_AddNumberToObject(o, "peak_steer", s->peak[1]);
    cJSON_AddNumberToObject(o, "peak_steer_torque", s->peak_torque);
    cJSON_AddItemToObject(o, "final_time", num(s->final_time));
    return o;
}

static cJSON *gain_set_json(const bike_rlocus_set *s)
{
    cJSON *arr = cJSON_CreateArray();
    size_t i;

    for (i = 0; i < s->n; i++) {
        cJSON *pair = cJSON_CreateArray();
        cJSON_AddItemToArray(pair, num(s->iv[i].lo));
        cJSON_AddItemToArray(pair, num(s->iv[i].hi));
        cJSON_AddItemToArray(arr, pair);
    }
    return arr;
}

static cJSON *verification_json(const verification *vf)
{
    cJSON *o = cJSON_CreateObject(), *sims = cJSON_CreateArray();
    cJSON *gains = cJSON_CreateArray();
    size_t i;

    cJSON_AddBoolToObject(o, "passed", vf->passed);
    for (i = 0; i < vf->nsim; i++) {
        const vsim *s = &vf->sim[i];
        cJSON *j = sim_json(&s->s);
        cJSON_AddStringToObject(j, "name", s->prefix);
        cJSON_AddStringToObject(j, "role", s->role);
        cJSON_AddBoolToObject(j, "expected_stable", s->expect_stable);
        cJSON_AddBoolToObject(j, "agrees", s->agrees);
        cJSON_AddItemToArray(sims, j);
    }
    cJSON_AddItemToObject(o, "simulations", sims);
    for (i = 0; i < vf->ngain; i++) {
        const vgain *g = &vf->gain[i];
        cJSON *j = cJSON_CreateObject();
        int chosen = !g->self_stable &&
                     (g->g.outcome == BIKE_RLOCUS_CHOSEN);
        cJSON_AddStringToObject(j, "name", g->prefix);
        cJSON_AddStringToObject(j, "feedback",
                                bike_rlocus_feedback_name(g->fb));
        cJSON_AddNumberToObject(j, "speed", g->speed);
        cJSON_AddBoolToObject(j, "self_stable", g->self_stable);
        cJSON_AddStringToObject(j, "outcome",
                                g->self_stable
                                    ? "self-stable: no control needed"
                                    : bike_report_verify_outcome_text(
                                          g->g.outcome));
        cJSON_AddItemToObject(j, "gain", chosen ? num(g->g.gain)
                                                : cJSON_CreateNull());
        cJSON_AddStringToObject(j, "gain_unit", bike_rlocus_gain_unit(g->fb));
        if (g->self_stable) {
            cJSON_AddNullToObject(j, "stabilizing_gains");
        } else {
            cJSON_AddItemToObject(j, "stabilizing_gains",
                                  gain_set_json(&g->exact));
        }
        cJSON_AddItemToObject(j, "closed_loop_eigenvalues",
                              chosen ? complex_json(g->cl_re, g->cl_im, 4)
                                     : cJSON_CreateArray());
        cJSON_AddItemToObject(j, "sign_meaning",
                              chosen ? cJSON_CreateString(
                                           bike_rlocus_sign_meaning(
                                               g->fb, g->g.gain))
                                     : cJSON_CreateNull());
        cJSON_AddItemToObject(j, "simulation",
                              (chosen && g->g.have_sim)
                                  ? sim_json(&g->g.sim)
                                  : cJSON_CreateNull());
        cJSON_AddItemToObject(j, "peak_steer_torque",
                              (chosen && g->g.have_sim)
                                  ? num(g->g.sim.peak_torque)
                                  : cJSON_CreateNull());
        cJSON_AddBoolToObject(j, "ok", g->ok);
        cJSON_AddItemToArray(gains, j);
    }
    cJSON_AddItemToObject(o, "gains", gains);
    return o;
}

/* "-0.1234 ± 4.5678i, -1.2345, -12.3456" (a conjugate pair once). */
static void fmt_eigs(char *buf, size_t cap, const double *re,
                     const double *im)
{
    size_t i, used = 0;

    buf[0] = '\0';
    for (i = 0; (i < 4) && (used < cap); i++) {
        int n;
        if (im[i] < 0.0) {
            continue; /* printed with its partner */
        }
        if (im[i] > 0.0) {
            n = snprintf(buf + used, cap - used, "%s%.4f ± %.4fi",
                         (used > 0) ? ", " : "", re[i], im[i]);
        } else {
            n = snprintf(buf + used, cap - used, "%s%.4f",
                         (used > 0) ? ", " : "", re[i]);
        }
        if (n < 0) {
            break;
        }
        used += (size_t)n;
    }
}

/* "%.4f" or "n/a". */
static const char *fmt_num(char *buf, size_t cap, const char *fmt, double x)
{
    if (isfinite(x)) {
        (void)snprintf(buf, cap, fmt, x);
    } else {
        (void)snprintf(buf, cap, "n/a");
    }
    return buf;
}

static void fmt_gain_set(char *buf, size_t cap, const bike_rlocus_set *s)
{
    size_t i, used = 0;

    buf[0] = '\0';
    if (s->n == 0) {
        (void)snprintf(buf, cap, "none");
        return;
    }
    for (i = 0; (i < s->n) && (used < cap); i++) {
        char a[32], b[32];
        int n;
        if (isinf(s->iv[i].lo)) {
            (void)snprintf(a, sizeof(a), "(-inf");
        } else {
            (void)snprintf(a, sizeof(a), "[%.4g", s->iv[i].lo);
        }
        if (isinf(s->iv[i].hi)) {
            (void)snprintf(b, sizeof(b), "inf)");
        } else {
            (void)snprintf(b, sizeof(b), "%.4g]", s->iv[i].hi);
        }
        n = snprintf(buf + used, cap - used, "%s%s, %s",
                     (i > 0) ? " and " : "", a, b);
        if (n < 0) {
            break;
        }
        used += (size_t)n;
    }
}

static const double RAD2DEG = 180.0 / BIKE_PI;
/* Measured and predicted rates further apart than this (relative) get a
 * note on mixed modes. */
static const double MIX_TOL = 0.2;

/* The predicted (eigenvalues) against the measured (simulation) table. */
static void md_sim_table(FILE *f, const bike_report_verify_sim *s)
{
    char a[32], b[32], c[32], d[32], ev[160];

    fmt_eigs(ev, sizeof(ev), s->re, s->im);
    fprintf(f, "| | eigenvalues at %.4g m/s (predicted) | simulation "
               "(roll angle, t >= %g s) |\n| --- | --- | --- |\n",
            s->speed, 0.25 * s->duration);
    fprintf(f, "| growth (+) / decay (-) rate of the slowest mode [1/s] | "
               "%s (weave %s) | %s |\n",
            fmt_num(a, sizeof(a), "%+.4f", s->max_re),
            fmt_num(b, sizeof(b), "%+.4f", s->weave_re),
            fmt_num(c, sizeof(c), "%+.4f", s->sim_rate));
    fprintf(f, "| its oscillation frequency [Hz] | %s (weave %s) | %s |\n",
            (s->slow_freq > 0.0) ? fmt_num(a, sizeof(a), "%.4f",
                                           s->slow_freq)
                                 : "0, a real mode",
            (s->weave_freq > 0.0) ? fmt_num(b, sizeof(b), "%.4f",
                                            s->weave_freq)
                                  : "real",
            fmt_num(d, sizeof(d), "%.4f", s->sim_freq));
    fprintf(f, "| verdict | %s | %s |\n\n", s->stable ? "stable" : "unstable",
            s->failed ? "blew up" : (s->decays ? "decays" : "does not decay"));
    fprintf(f, "Eigenvalues [1/s]: %s.  Peak roll %.3g deg, peak steer "
               "%.3g deg",
            ev, s->peak[0] * RAD2DEG, s->peak[1] * RAD2DEG);
    if (s->control != BIKE_CONTROL_NONE) {
        fprintf(f, ", peak steer torque %.3g N m", s->peak_torque);
    }
    fprintf(f, ".  ");
    if (isfinite(s->sim_rate) && (s->max_re != 0.0) &&
        (fabs(s->sim_rate - s->max_re) > MIX_TOL * fabs(s->max_re))) {
        fprintf(f, "The measured rate differs from the slowest eigenvalue "
                   "by more than %g%%: the roll angle still mixes modes "
                   "of similar decay rate (slowest %+.4f 1/s, weave %+.4f "
                   "1/s), so its envelope is not one exponential.  ",
                100.0 * MIX_TOL, s->max_re, s->weave_re);
    }
    fprintf(f, "Roll angle %.3g deg at t = %.3g s%s.\n\n",
            s->final_state[0] * RAD2DEG, s->final_time,
            (fabs(s->peak[0]) * RAD2DEG > 90.0)
                ? " (the linear model, far outside its small-angle range: "
                  "the figure clips the angles at +/-90 deg)"
                : "");
}

static void md_verification(FILE *f, const verification *vf,
                            const bike_stable_set *set)
{
    size_t i, nfail = 0;
    char buf[512];

    fprintf(f, "## Verification\n\n"
               "`bikedesign eig best.json` reproduces the stable set above "
               "(best.json is a\nplain design file).  Time responses start "
               "from the seed lab's x0 = [5 deg, -2 deg, 0, 0] and run for "
               "%g s (ARKODE Dormand-Prince 5(4)); the measured rate is the "
               "slope of a least-squares line through the logarithms of the "
               "roll-angle peaks over the last three quarters of the run "
               "(after the fast modes have died out), the "
               "measured frequency half the inverse of their mean "
               "spacing.\n\n",
            BIKE_SIM_DURATION);
    if (vf->passed) {
        fprintf(f, "**Verification passed**: every response does what the "
                   "eigenvalues predict and every gain that is needed "
                   "exists and stabilizes.\n\n");
    } else {
        fprintf(f, "**Verification FAILED**:");
        if (!vf->have_range && (vf->nsim == 0)) {
            fprintf(f, " the winner has no self-stable speed to verify;");
            nfail++;
        }
        for (i = 0; i < vf->nsim; i++) {
            if (!vf->sim[i].agrees) {
                fprintf(f, " the response at %.4g m/s (%s) %s although "
                           "the stable set says %s;",
                        vf->sim[i].s.speed,
                        vf->sim[i].role,
                        vf->sim[i].s.decays ? "decays" : "does not decay",
                        vf->sim[i].expect_stable ? "stable" : "unstable");
                nfail++;
            }
        }
        for (i = 0; i < vf->ngain; i++) {
            const vgain *g = &vf->gain[i];
            if (!g->ok) {
                fprintf(f, " %s feedback at %g m/s: %s;",
                        bike_rlocus_feedback_name(g->fb), g->speed,
                        (g->g.outcome != BIKE_RLOCUS_CHOSEN)
                            ? bike_report_verify_outcome_text(g->g.outcome)
                            : "the closed loop does not decay");
                nfail++;
            }
        }
        fprintf(f, " see below.\n\n");
    }
    if (vf->nsim == 0) {
        fprintf(f, "No time response: the winner has no stable speed "
                   "range.\n\n");
    }
    for (i = 0; i < vf->nsim; i++) {
        const vsim *s = &vf->sim[i];
        fprintf(f, "### No control at %.4f m/s (%s)\n\n", s->s.speed,
                s->role);
        fprintf(f, "![Time response at %.4f m/s without control](%s.png)"
                   "\n\n",
                s->s.speed, s->prefix);
        md_sim_table(f, &s->s);
        fprintf(f, "%s: the exact stable set says %s at %.4f m/s and the "
                   "simulated response %s.\n\n",
                s->agrees ? "**Agrees**" : "**Disagrees (verification "
                                           "failed)**",
                s->expect_stable ? "stable" : "unstable", s->s.speed,
                s->s.failed ? "blew up"
                            : (s->s.decays ? "decays" : "does not decay"));
    }
    for (i = 0; i < vf->ngain; i++) {
        const vgain *g = &vf->gain[i];
        const char *unit = bike_rlocus_gain_unit(g->fb);
        fprintf(f, "### %s feedback at %g m/s\n\n",
                (g->fb == BIKE_RLOCUS_ROLL_RATE) ? "Roll-rate" : "Roll-angle",
                g->speed);
        if (g->self_stable) {
            fmt_set(buf, sizeof(buf), set);
            fprintf(f, "The winner is self-stable at %g m/s (its stable "
                       "speeds are %s m/s): it needs no control there, so "
                       "no gain is chosen.\n\n",
                    g->speed, buf);
            continue;
        }
        fmt_gain_set(buf, sizeof(buf), &g->exact);
        fprintf(f, "The winner is not self-stable at %g m/s.  Steer torque "
                   "T_delta = -k %s; stabilizing gains (exact, "
                   "Routh-Hurwitz): %s%s%s.\n\n",
                g->speed,
                (g->fb == BIKE_RLOCUS_ROLL_RATE) ? "phi_dot" : "phi", buf,
                (g->exact.n > 0) ? " " : "", (g->exact.n > 0) ? unit : "");
        if (g->g.outcome == BIKE_RLOCUS_CHOSEN) {
            char ev[160], a[32];
            fmt_eigs(ev, sizeof(ev), g->cl_re, g->cl_im);
            fprintf(f, "Chosen gain **k = %.4g %s**: %s  Closed-loop "
                       "eigenvalues [1/s]: %s (slowest decay rate %.4f 1/s, "
                       "every |Im| <= %g rad/s).\n\n",
                    g->g.gain, unit,
                    bike_rlocus_sign_meaning(g->fb, g->g.gain), ev,
                    g->maxre, BIKE_RLOCUS_MAX_FREQ);
            if (g->g.have_sim) {
                const bike_report_verify_sim *s = &g->g.sim;
                fprintf(f, "Closed-loop simulation: peak steer torque "
                           "**%.3g N m**; the response %s (measured rate "
                           "%s 1/s against max Re %+.4f 1/s).\n\n",
                        s->peak_torque,
                        s->failed ? "blew up"
                                  : (s->decays ? "decays"
                                               : "does not decay"),
                        fmt_num(a, sizeof(a), "%+.4f", s->sim_rate),
                        s->max_re);
            }
        } else {
            fprintf(f, "**No gain** (verification failed): %s.\n\n",
                    bike_report_verify_outcome_text(g->g.outcome));
        }
        fprintf(f, "![Root locus, %s feedback at %g m/s](%s_rootlocus.png)"
                   "\n\n![Largest real part and |Im| against the gain]"
                   "(%s_gains.png)\n\n",
                bike_rlocus_feedback_name(g->fb), g->speed, g->prefix,
                g->prefix);
        if (g->g.have_sim) {
            fprintf(f, "![Closed-loop time response at the chosen gain]"
                       "(%s_simulation.png)\n\n",
                    g->prefix);
        }
    }
}

static int write_report(bike_out *out, const bike_search_file *sf,
                        const char *cfg_path, const bike_search_result *r,
                        const bike_stable_set *base_set,
                        const bike_stable_set *best_set,
                        const double *base_x, double seconds,
                        const verification *vf, bike_err *err)
{
    const bike_search_config *c = &sf->cfg;
    const bike_search_candidate *w = &r->top[0];
    FILE *f = bike_out_fopen(out, "report.md", err);
    char sb[512], sw[512];
    size_t i;

    if (f == NULL) {
        return BIKE_EIO;
    }
    fmt_set(sb, sizeof(sb), base_set);
    fmt_set(sw, sizeof(sw), best_set);
    fprintf(f, "# Design search: %s\n\n", sf->name);
    if (sf->description[0] != '\0') {
        fprintf(f, "%s\n\n", sf->description);
    }
    fprintf(f, "Config `%s`, base design `%s` (%s).  Objective: %s",
            cfg_path, sf->base_path, sf->base.name,
            (c->objective == BIKE_OBJ_CRUISE)
                ? "the lower end of the self-stable interval that contains "
                  "the cruise speed"
                : "the lowest speed of a self-stable interval at least "
                  "min_width wide");
    fprintf(f, " (cruise speed %g m/s", c->cruise_speed);
    if (c->min_width > 0.0) {
        fprintf(f, ", min_width %g m/s", c->min_width);
    }
    fprintf(f, "), scored with the %s stable set.\n\n",
            (c->scorer == BIKE_SCORER_EXACT) ? "exact (Routh-Hurwitz)"
                                             : "swept");
    fprintf(f, "NLopt %s then %s, %zu starts x %zu evaluations, seed %lu: "
               "%zu evaluations in %.2f s.\n\n",
            c->global_alg, (c->local_alg[0] != '\0') ? c->local_alg : "none",
            c->starts, c->max_evals, c->seed, r->evaluations, seconds);
    fprintf(f, "## Result\n\n");
    if (w->ev.feasible) {
        fprintf(f, "The winner (`best.json`) is self-stable from **%.6f "
                   "m/s**",
                w->ev.lowest);
        if (isfinite(w->ev.upper)) {
            fprintf(f, " to %.6f m/s", w->ev.upper);
        } else {
            fprintf(f, " at every higher speed");
        }
        fprintf(f, "; the base design from %s.\n\n",
                (base_set->n > 0) ? "the table below" : "no speed");
    } else {
        fprintf(f, "**No design met the objective and every constraint.** "
                   "The best candidate is shown (score %.6g).\n\n",
                w->ev.score);
    }
    fprintf(f, "| | base | winner |\n| --- | --- | --- |\n");
    fprintf(f, "| self-stable speeds [m/s] (exact) | %s | %s |\n", sb, sw);
    fprintf(f, "| weave frequency at the lowest stable speed [Hz] | | "
               "%.4f |\n",
            w->ev.weave_freq);
    fprintf(f, "| total mass centre x_T [m] (0 < x_T < w = %.4f) | | "
               "%.4f |\n",
            w->p.w, w->ev.xT);
    fprintf(f, "| fork offset [m] | | %.4f |\n\n", w->ev.fork_offset);
    fprintf(f, "### Variables\n\n| variable | unit | lower | upper | base "
               "| winner | bound |\n| --- | --- | --- | --- | --- | --- | "
               "--- |\n");
    for (i = 0; i < c->nvars; i++) {
        fprintf(f, "| %s | %s | %.6g | %.6g | %.6g | %.6g | %s |\n",
                c->var[i].name, bike_search_var_unit(&c->var[i]),
                c->var[i].lo, c->var[i].hi, base_x[i], w->x[i],
                r->at_lower[i]   ? "**lower**"
                : r->at_upper[i] ? "**upper**"
                                 : "");
    }
    fprintf(f, "\n### Top candidates\n\n| rank | start | lowest stable "
               "speed [m/s] | upper end [m/s] | feasible |\n| --- | --- | "
               "--- | --- | --- |\n");
    for (i = 0; i < r->ntop; i++) {
        fprintf(f, "| %zu | %zu | %.8f | %.6g | %s |\n", i + 1,
                r->top[i].start, r->top[i].ev.lowest, r->top[i].ev.upper,
                r->top[i].ev.feasible ? "yes" : "no");
    }
    fprintf(f, "\n### Starts\n\n| start | seed | evaluations | best score "
               "|\n| --- | --- | --- | --- |\n");
    for (i = 0; i < r->nstarts; i++) {
        fprintf(f, "| %zu | %lu | %zu | %.10g |\n", i, r->starts[i].seed,
                r->starts[i].evals, r->starts[i].best);
    }
    fprintf(f, "\n## Figures\n\n"
               "![Real parts of the eigenvalues against speed, winner and "
               "base](eigenvalues.png)\n\n"
               "![Geometry of the base design and the winner]"
               "(geometry.png)\n\n");
    md_verification(f, vf, best_set);
    return bike_out_fclose(out, f, "report.md", err);
}

static char *summary_text(const bike_search_file *sf, const char *cfg_path,
                          const bike_search_result *r,
                          const bike_stable_set *best_set,
                          const bike_stable_set *base_set,
                          const double *base_x, double seconds,
                          const verification *vf)
{
    const bike_search_config *c = &sf->cfg;
    cJSON *o = cJSON_CreateObject(), *top = cJSON_CreateArray();
    cJSON *starts = cJSON_CreateArray();
    char *s;
    size_t i, j;

    cJSON_AddStringToObject(o, "name", sf->name);
    cJSON_AddStringToObject(o, "config", cfg_path);
    cJSON_AddStringToObject(o, "base", sf->base_path);
    cJSON_AddNumberToObject(o, "seed", (double)c->seed);
    cJSON_AddStringToObject(o, "global", c->global_alg);
    cJSON_AddStringToObject(o, "local", c->local_alg);
    cJSON_AddNumberToObject(o, "starts", (double)c->starts);
    cJSON_AddNumberToObject(o, "max_evals", (double)c->max_evals);
    cJSON_AddStringToObject(o, "scorer", (c->scorer == BIKE_SCORER_EXACT)
                                             ? "exact"
                                             : "sweep");
    cJSON_AddNumberToObject(o, "cruise_speed", c->cruise_speed);
    cJSON_AddNumberToObject(o, "evaluations", (double)r->evaluations);
    cJSON_AddNumberToObject(o, "seconds", seconds);
    cJSON_AddBoolToObject(o, "feasible", r->top[0].ev.feasible);
    cJSON_AddNumberToObject(o, "score", r->top[0].ev.score);
    cJSON_AddItemToObject(o, "lowest_stable_speed",
                          num(r->top[0].ev.feasible ? r->top[0].ev.lowest
                                                    : nan("")));
    cJSON_AddItemToObject(o, "stable_intervals", bike_cli_json_intervals(best_set, 0));
    cJSON_AddItemToObject(o, "base_stable_intervals",
                          bike_cli_json_intervals(base_set, 0));
    cJSON_AddItemToObject(o, "variables", variables_json(c, r, base_x));
    for (i = 0; i < r->ntop; i++) {
        cJSON *t = cJSON_CreateObject(), *x = cJSON_CreateObject();
        for (j = 0; j < c->nvars; j++) {
            cJSON_AddNumberToObject(x, c->var[j].name, r->top[i].x[j]);
        }
        cJSON_AddNumberToObject(t, "score", r->top[i].ev.score);
        cJSON_AddBoolToObject(t, "feasible", r->top[i].ev.feasible);
        cJSON_AddNumberToObject(t, "start", (double)r->top[i].start);
        cJSON_AddItemToObject(t, "variables", x);
        cJSON_AddItemToArray(top, t);
    }
    cJSON_AddItemToObject(o, "top", top);
    for (i = 0; i < r->nstarts; i++) {
        cJSON *t = cJSON_CreateObject();
        cJSON_AddNumberToObject(t, "seed", (double)r->starts[i].seed);
        cJSON_AddNumberToObject(t, "evaluations",
                                (double)r->starts[i].evals);
        cJSON_AddNumberToObject(t, "best", r->starts[i].best);
        cJSON_AddNumberToObject(t, "global_status",
                                r->starts[i].global_status);
        cJSON_AddNumberToObject(t, "local_status",
                                r->starts[i].local_status);
        cJSON_AddItemToArray(starts, t);
    }
    cJSON_AddItemToObject(o, "start_results", starts);
    cJSON_AddItemToObject(o, "verification", verification_json(vf));
    s = cJSON_Print(o);
    cJSON_Delete(o);
    return s;
}

static int write_results(const char *outdir, const bike_search_file *sf,
                         const char *cfg_path, const bike_search_result *r,
                         const bike_design *best, const bike_stable_set *bs,
                         const bike_stable_set *ws, const double *base_x,
                         double seconds, verification *vf, bike_err *err)
{
    bike_out *out = NULL;
    bike_eig_series s[2];
    bike_design both[2];
    double *buf = NULL;
    bike_mode *mode = NULL;
    char *text = NULL, title[256];
    int st;

    buf = malloc(2 * 9 * PLOT_POINTS * sizeof(*buf));
    mode = malloc(2 * 4 * PLOT_POINTS * sizeof(*mode));
    if ((buf == NULL) || (mode == NULL)) {
        free(buf);
        free(mode);
        return bike_err_set(err, BIKE_ENOMEM, "out of memory");
    }
    st = bike_out_open(outdir, &out, err);
    if (st != BIKE_OK) {
        goto done;
    }
    text = bike_io_design_json(best);
    st = (text == NULL) ? bike_err_set(err, BIKE_ENOMEM, "out of memory")
                        : bike_out_write(out, "best.json", text, err);
    free(text);
    text = NULL;
    if (st == BIKE_OK) {
        st = verify(out, sf, r, best, ws, vf, err);
    }
    if (st == BIKE_OK) {
        text = summary_text(sf, cfg_path, r, ws, bs, base_x, seconds, vf);
        st = (text == NULL) ? bike_err_set(err, BIKE_ENOMEM, "out of memory")
                            : bike_out_write(out, "summary.json", text, err);
    }
    if (st == BIKE_OK) {
        st = write_history(out, r, err);
    }
    if (st == BIKE_OK) {
        st = eig_series(&sf->base.p, sf->base.name, buf, buf + PLOT_POINTS,
                        buf + 5 * PLOT_POINTS, mode, &s[0], err);
    }
    if (st == BIKE_OK) {
        double *b2 = buf + 9 * PLOT_POINTS;
        st = eig_series(&best->p, best->name, b2, b2 + PLOT_POINTS,
                        b2 + 5 * PLOT_POINTS, mode + 4 * PLOT_POINTS, &s[1],
                        err);
    }
    if (st == BIKE_OK) {
        (void)snprintf(title, sizeof(title),
                       "Search %s: winner against the base design",
                       sf->name);
        st = bike_report_eig_overlay(out, "eigenvalues", title, s, 2, err);
    }
    if (st == BIKE_OK) {
        both[0] = sf->base;
        both[1] = *best;
        (void)snprintf(title, sizeof(title), "Search %s: base and winner",
                       sf->name);
        st = bike_report_geometry(out, "geometry", title, both, 2, err);
    }
    if (st == BIKE_OK) {
        st = write_report(out, sf, cfg_path, r, bs, ws, base_x, seconds, vf,
                          err);
    }
    if (st == BIKE_OK) {
        st = bike_out_commit(out, err);
    } else {
        bike_out_abort(out);
    }
done:
    free(text);
    free(buf);
    free(mode);
    return st;
}

int bike_cmd_search(int argc, char **argv)
{
    const char *path = NULL, *outdir = NULL, *val;
    char defout[256];
    int json = 0, quiet = 0, r, st, i;
    size_t n;
    bike_search_file *sf = NULL;
    bike_search_result *res = NULL;
    bike_search_run_opts ro;
    bike_stable_set best_set, base_set;
    bike_design best;
    bike_err err;
    progress_ctx pc;
    verification *vf = NULL;
    double base_x[BIKE_SEARCH_MAX_VARS], seconds;
    int have_seed = 0, have_starts = 0, have_evals = 0, have_threads = 0;
    size_t seed = 0, starts = 0, evals = 0, threads = 0;
    int code = BIKE_EXIT_OK;
    FILE *human;

    for (i = 1; i < argc; i++) {
        if (strcmp(argv[i], "--help") == 0) {
            help();
            return BIKE_EXIT_OK;
        } else if (strcmp(argv[i], "--json") == 0) {
            json = 1;
        } else if (strcmp(argv[i], "--quiet") == 0) {
            quiet = 1;
        } else if ((r = bike_cli_opt(argc, argv, &i, "--out", &val)) != 0) {
            if ((r < 0) || (val[0] == '\0')) {
                return bike_cli_usage_error("search", USAGE,
                                            "--out: needs a folder");
            }
            outdir = val;
        } else if ((r = bike_cli_opt(argc, argv, &i, "--seed", &val)) != 0) {
            if ((r < 0) || (bike_cli_parse_size(val, &seed) != 0) ||
                (seed > 4294967295u)) {
                return bike_cli_usage_error("search", USAGE,
                                            "--seed: needs an integer "
                                            "from 0 to 4294967295");
            }
            have_seed = 1;
        } else if ((r = bike_cli_opt(argc, argv, &i, "--starts", &val)) !=
                   0) {
            if ((r < 0) || (bike_cli_parse_size(val, &starts) != 0) ||
                (starts < 1) || (starts > BIKE_SEARCH_MAX_STARTS)) {
                return bike_cli_usage_error("search", USAGE,
                                            "--starts: needs an integer "
                                            "from 1 to %d",
                                            BIKE_SEARCH_MAX_STARTS);
            }
            have_starts = 1;
        } else if ((r = bike_cli_opt(argc, argv, &i, "--max-evals",
                                     &val)) != 0) {
            if ((r < 0) || (bike_cli_parse_size(val, &evals) != 0) ||
                (evals < 10) || (evals > 100000000)) {
                return bike_cli_usage_error("search", USAGE,
                                            "--max-evals: needs an integer "
                                            "from 10 to 100000000");
            }
            have_evals = 1;
        } else if ((r = bike_cli_opt(argc, argv, &i, "--threads", &val)) !=
                   0) {
            if ((r < 0) || (bike_cli_parse_size(val, &threads) != 0) ||
                (threads < 1) || (threads > 64)) {
                return bike_cli_usage_error("search", USAGE,
                                            "--threads: needs an integer "
                                            "from 1 to 64");
            }
            have_threads = 1;
        } else if (bike_cli_positional("search", USAGE, argv[i], &path,
                                       "config") != 0) {
            return BIKE_EXIT_USAGE;
        }
    }
    if (path == NULL) {
        return bike_cli_usage_error("search", USAGE, "no config file given");
    }
    sf = malloc(sizeof(*sf));
    if (sf == NULL) {
        bike_cli_error("search", "out of memory");
        return BIKE_EXIT_FAIL;
    }
    st = bike_io_load_search(path, sf, &err);
    if (st != BIKE_OK) {
        bike_cli_error("search", "%s", err.msg);
        free(sf);
        return BIKE_EXIT_USAGE;
    }
    if (have_seed) {
        sf->cfg.seed = (unsigned long)seed;
    }
    if (have_starts) {
        sf->cfg.starts = starts;
    }
    if (have_evals) {
        sf->cfg.max_evals = evals;
    }
    if (have_threads) {
        sf->threads = threads;
    }
    if (outdir == NULL) {
        int k = snprintf(defout, sizeof(defout), "results/%s", sf->name);
        if ((k < 0) || ((size_t)k >= sizeof(defout))) {
            bike_cli_error("search", "%s: \"name\": too long", path);
            free(sf);
            return BIKE_EXIT_USAGE;
        }
        outdir = defout;
    }

    clock_gettime(CLOCK_MONOTONIC, &pc.t0);
    ro.threads = sf->threads;
    ro.progress = (!quiet && isatty(2)) ? progress : NULL;
    ro.progress_ctx = &pc;
    st = bike_search_run(&sf->cfg, &ro, &res, &err);
    seconds = elapsed(&pc.t0);
    if (ro.progress != NULL) {
        fprintf(stderr, "\n");
    }
    if (st != BIKE_OK) {
        bike_cli_error("search", "%s: %s", path, err.msg);
        free(sf);
        return bike_cli_exit_code(st);
    }
    bike_search_base_values(&sf->cfg, base_x);
    memset(&best, 0, sizeof(best));
    best.p = res->top[0].p;
    (void)snprintf(best.name, sizeof(best.name), "%.100s_best", sf->name);
    (void)snprintf(best.description, sizeof(best.description),
                   "Winner of the design search %.100s (lowest self-stable "
                   "speed)",
                   sf->name);
    (void)snprintf(best.source, sizeof(best.source),
                   "bikedesign search %.300s, seed %lu, base %.100s", path,
                   sf->cfg.seed, sf->base.name);
    st = exact_set(&best.p, &best_set, &err);
    if (st == BIKE_OK) {
        st = exact_set(&sf->base.p, &base_set, &err);
    }
    if (st == BIKE_OK) {
        vf = malloc(sizeof(*vf));
        st = (vf == NULL) ? bike_err_set(&err, BIKE_ENOMEM, "out of memory")
                          : write_results(outdir, sf, path, res, &best,
                                          &base_set, &best_set, base_x,
                                          seconds, vf, &err);
    }
    if (st != BIKE_OK) {
        bike_cli_error("search", "%s", err.msg);
        code = bike_cli_exit_code(st);
        goto done;
    }

    human = json ? stderr : stdout;
    fprintf(human, "search: %s (%s), %zu evaluations in %.2f s\n", sf->name,
            path, res->evaluations, seconds);
    if (res->top[0].ev.feasible) {
        char sw[512];
        fmt_set(sw, sizeof(sw), &best_set);
        fprintf(human, "lowest self-stable speed: %.10g m/s\n",
                res->top[0].ev.lowest);
        fprintf(human, "self-stable speeds [m/s] (exact): %s\n", sw);
    } else {
        fprintf(human, "no design met the objective and the constraints "
                       "(best score %.6g)\n",
                res->top[0].ev.score);
        code = BIKE_EXIT_FAIL;
    }
    for (n = 0; n < sf->cfg.nvars; n++) {
        if (res->at_lower[n] || res->at_upper[n]) {
            fprintf(human, "  %s = %.8g at its %s bound\n",
                    sf->cfg.var[n].name, res->top[0].x[n],
                    res->at_lower[n] ? "lower" : "upper");
        }
    }
    if (vf->passed) {
        fprintf(human, "verification passed (%zu time responses, %zu "
                       "gains: see %s/report.md)\n",
                vf->nsim, vf->ngain, outdir);
    } else {
        bike_cli_error("search", "%s: the winner FAILED verification (see "
                                 "%s/report.md)",
                       path, outdir);
        code = BIKE_EXIT_FAIL; /* the results stay written, with the why */
    }
    fprintf(human, "wrote %s/best.json\n", outdir);
    if (json) {
        cJSON *o = cJSON_CreateObject(), *bound = cJSON_CreateArray();
        char bp[512];
        (void)snprintf(bp, sizeof(bp), "%s/best.json", outdir);
        cJSON_AddStringToObject(o, "best_design", bp);
        cJSON_AddItemToObject(o, "lowest_stable_speed",
                              num(res->top[0].ev.feasible
                                      ? res->top[0].ev.lowest
                                      : nan("")));
        cJSON_AddItemToObject(o, "stable_intervals",
                              bike_cli_json_intervals(&best_set, 0));
        cJSON_AddNumberToObject(o, "evaluations", (double)res->evaluations);
        cJSON_AddNumberToObject(o, "seconds", seconds);
        cJSON_AddNumberToObject(o, "score", res->top[0].ev.score);
        cJSON_AddBoolToObject(o, "feasible", res->top[0].ev.feasible);
        cJSON_AddBoolToObject(o, "verified", vf->passed);
        cJSON_AddNumberToObject(o, "seed", (double)sf->cfg.seed);
        for (n = 0; n < sf->cfg.nvars; n++) {
            if (res->at_lower[n] || res->at_upper[n]) {
                cJSON_AddItemToArray(bound,
                                     cJSON_CreateString(sf->cfg.var[n].name));
            }
        }
        cJSON_AddItemToObject(o, "bound_variables", bound);
        cJSON_AddItemToObject(o, "variables",
                              variables_json(&sf->cfg, res, base_x));
        cJSON_AddStringToObject(o, "out", outdir);
        bike_cli_print_json(o);
    }
done:
    free(vf);
    bike_search_result_free(res);
    free(sf);
    return code;
}
