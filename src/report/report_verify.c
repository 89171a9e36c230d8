/* report_verify.c: a time response or a gain choice with the numbers that
 * verify it and its files (shared by `sim`, `gains` and `search`).
 *
 * The eigenvalues of the linear (closed-loop) system predict the response:
 * after the fast modes have died out, x(t) ~ e^(max Re t) times an
 * oscillation at the slowest pair's |Im|.  The measured rate and frequency
 * of the roll angle over the last three quarters of the run are set
 * beside them,
 * so that a reader sees the simulation and the eigenvalues agree (or not).
 */
#include "bike_report_verify.h"
#include "bike_eig.h"
#include "bike_numeric.h"
#include "bike_report_rlocus.h"
#include "bike_report_sim.h"

#include <math.h>
#include <stdio.h>
#include <string.h>

static const double TWO_PI = 2.0 * BIKE_PI;

void bike_report_verify_response(const bike_sim_result *r, int stable,
                                 double peak[4], double *peak_torque,
                                 int *decays)
{
    size_t i, j, q = (r->n >= 4) ? r->n / 4 : 1;
    int any = 0;

    *decays = !r->failed;
    *peak_torque = 0.0;
    for (j = 0; j < 4; j++) {
        double first = 0.0, last = 0.0;
        peak[j] = 0.0;
        for (i = 0; i < r->n; i++) {
            double a = fabs(r->x[4 * i + j]);
            peak[j] = fmax(peak[j], a);
            if (i < q) {
                first = fmax(first, a);
            }
            if (i + q >= r->n) {
                last = fmax(last, a);
            }
        }
        if (peak[j] > 0.0) {
            any = 1;
            if (!(last < first)) {
                *decays = 0;
            }
        }
    }
    for (i = 0; i < r->n; i++) {
        *peak_torque = fmax(*peak_torque, fabs(r->u[2 * i + 1]));
    }
    if (!any) {
        *decays = stable; /* x0 = 0: nothing moves */
    }
}

void bike_report_verify_rate(const double *t, const double *y,
                             size_t stride, size_t n, double *rate,
                             double *freq)
{
    bike_num_rate r;

    bike_num_rate_measure(t, y, stride, n, &r);
    *rate = r.rate;
    *freq = r.freq;
}

char *bike_report_verify_control_text(char *buf, size_t cap,
                                      const bike_sim_opts *o)
{
    int n;

    if (o->control == BIKE_CONTROL_ROLL_RATE) {
        n = snprintf(buf, cap, "roll-rate feedback k = %g N m s/rad",
                     o->gain);
    } else if (o->control == BIKE_CONTROL_ROLL_ANGLE) {
        n = snprintf(buf, cap, "roll-angle feedback k = %g N m/rad",
                     o->gain);
    } else {
        n = snprintf(buf, cap, "no control");
    }
    if ((n > 0) && ((size_t)n < cap) && (o->torque_limit > 0.0) &&
        isfinite(o->torque_limit)) {
        (void)snprintf(buf + n, cap - (size_t)n, ", steer torque limit %g N m",
                       o->torque_limit);
    }
    return buf;
}

/* prefix + suffix ("P.csv", "P_gains") into buf; suffix alone (without a
 * leading '_' or '.') when prefix is empty. */
static int file_name(char *buf, size_t cap, const char *prefix,
                     const char *suffix, bike_err *err)
{
    int n;

    if ((prefix == NULL) || (prefix[0] == '\0')) {
        n = snprintf(buf, cap, "%s", suffix + 1);
    } else {
        n = snprintf(buf, cap, "%s%s", prefix, suffix);
    }
    if ((n < 0) || ((size_t)n >= cap)) {
        return bike_err_set(err, BIKE_EINVAL, "file prefix too long");
    }
    return BIKE_OK;
}

/* Eigenvalues of the linear law of o into s. */
static int eig_summary(const bike_model *m, const bike_sim_opts *o,
                       bike_report_verify_sim *s, bike_err *err)
{
    bike_eig_ws *ws;
    bike_mode mode[4];
    double A[16];
    int st, j;

    st = bike_sim_closed_loop(m, o, A, err);
    if (st != BIKE_OK) {
        return st;
    }
    ws = bike_eig_ws_alloc();
    if (ws == NULL) {
        return bike_err_set(err, BIKE_ENOMEM, "out of memory");
    }
    st = bike_eig_values(ws, A, s->re, s->im);
    bike_eig_ws_free(ws);
    if (st != BIKE_OK) {
        return bike_err_set(err, st, "eigenvalues did not converge");
    }
    bike_eig_sort(s->re, s->im, mode);
    s->max_re = -HUGE_VAL;
    for (j = 0; j < 4; j++) {
        if (s->re[j] > s->max_re) {
            s->max_re = s->re[j];
            s->slow_freq = fabs(s->im[j]) / TWO_PI;
        }
    }
    s->stable = (s->max_re < 0.0);
    s->tau = (s->max_re != 0.0) ? 1.0 / fabs(s->max_re) : HUGE_VAL;
    /* bike_eig_sort puts the weave pair first. */
    s->weave_re = fmax(s->re[0], s->re[1]);
    s->weave_freq = fabs(s->im[0]) / TWO_PI;
    return BIKE_OK;
}

/* Fills s from the result r of options o. */
static void fill(bike_report_verify_sim *s, const bike_sim_opts *o,
                 const bike_sim_result *r)
{
    size_t j;

    s->speed = o->speed;
    s->control = o->control;
    s->gain = o->gain;
    s->rows = r->n;
    s->duration = o->duration;
    s->final_time = (r->n > 0) ? r->t[r->n - 1] : nan("");
    for (j = 0; j < 4; j++) {
        s->x0[j] = o->x0[j];
        s->final_state[j] = (r->n > 0) ? r->x[4 * (r->n - 1) + j] : nan("");
    }
    s->failed = r->failed;
    s->fail_time = r->failed ? r->fail_time : nan("");
    (void)snprintf(s->fail_msg, sizeof(s->fail_msg), "%s",
                   r->failed ? r->fail_msg : "");
    bike_report_verify_response(r, s->stable, s->peak, &s->peak_torque,
                                &s->decays);
    bike_report_verify_rate(r->t, r->x, 4, r->n, &s->sim_rate,
                            &s->sim_freq);
}

/* Writes the table and the figure of r as P.csv, P.png (suffix "" and
 * "") or P_simulation.csv, ... (suffix "_simulation"). */
static int write_sim(bike_out *out, const char *prefix, const char *suffix,
                     const char *design, const bike_sim_opts *o,
                     const char *law, const bike_sim_result *r,
                     const bike_report_verify_sim *s, bike_err *err)
{
    bike_sim_plot_info info;
    char base[256], name[272];
    int st, n;

    if ((prefix == NULL) || (prefix[0] == '\0')) {
        n = snprintf(base, sizeof(base), "%s",
                     (suffix[0] != '\0') ? suffix + 1 : "simulation");
    } else {
        n = snprintf(base, sizeof(base), "%s%s", prefix, suffix);
    }
    if ((n < 0) || ((size_t)n >= sizeof(base))) {
        return bike_err_set(err, BIKE_EINVAL, "file prefix too long");
    }
    (void)snprintf(name, sizeof(name), "%s.csv", base);
    st = bike_report_sim_csv(out, name, r, err);
    if ((st != BIKE_OK) || (r->n < 1)) {
        return st;
    }
    info.design = design;
    info.speed = o->speed;
    info.control = law;
    info.duration = o->duration;
    info.torque_limit = o->torque_limit;
    info.unstable = r->failed || !s->decays || !s->stable;
    return bike_report_sim_plot(out, base, &info, r, err);
}

int bike_report_verify_sim_run(bike_out *out, const char *prefix,
                               const char *design, const bike_model *m,
                               const bike_sim_opts *o, const char *title_law,
                               bike_report_verify_sim *s, bike_err *err)
{
    bike_sim_result r;
    char law[160];
    int st;

    memset(s, 0, sizeof(*s));
    st = eig_summary(m, o, s, err);
    if (st != BIKE_OK) {
        return st;
    }
    st = bike_sim_run(m, o, &r, err);
    if ((st != BIKE_OK) && (st != BIKE_EFAIL)) {
        bike_sim_result_free(&r);
        return st;
    }
    fill(s, o, &r);
    if (out != NULL) {
        if (title_law == NULL) {
            title_law = bike_report_verify_control_text(law, sizeof(law), o);
        }
        st = write_sim(out, prefix, "", design, o, title_law, &r, s, err);
    } else {
        st = BIKE_OK;
    }
    bike_sim_result_free(&r);
    return st;
}

const char *bike_report_verify_outcome_text(bike_rlocus_outcome o)
{
    switch (o) {
    case BIKE_RLOCUS_CHOSEN:
        return "chosen";
    case BIKE_RLOCUS_NONE_STABLE:
        return "no gain stabilizes";
    case BIKE_RLOCUS_NONE_IN_BAND:
        return "no stabilizing gain within the bandwidth";
    }
    return "unknown";
}

int bike_report_verify_gains(bike_out *out, const char *prefix,
                             const char *design, const bike_model *m,
                             double v, bike_rlocus_feedback fb,
                             const bike_rlocus_opts *o, bike_rlocus_result *r,
                             bike_report_verify_gain *g, bike_err *err)
{
    char name[272], law[160];
    bike_sim_opts so;
    int st;

    memset(g, 0, sizeof(*g));
    memset(r, 0, sizeof(*r));
    g->fb = fb;
    g->speed = v;
    g->gain = nan("");
    st = bike_rlocus_run(m, v, fb, o, r, err);
    if (st != BIKE_OK) {
        return st;
    }
    g->outcome = r->outcome;
    g->gain = r->gain;
    if (out != NULL) {
        st = file_name(name, sizeof(name), prefix, "_rootlocus.csv", err);
        if (st == BIKE_OK) {
            st = bike_report_rlocus_csv(out, name, r, err);
        }
        if (st == BIKE_OK) {
            name[strlen(name) - 4] = '\0'; /* drop ".csv" */
            st = bike_report_rlocus_plot(out, name, design, r, err);
        }
        if (st == BIKE_OK) {
            st = file_name(name, sizeof(name), prefix, "_gains", err);
        }
        if (st == BIKE_OK) {
            st = bike_report_rlocus_gain_plot(out, name, design, r, err);
        }
        if (st != BIKE_OK) {
            return st;
        }
    }
    if (r->outcome != BIKE_RLOCUS_CHOSEN) {
        return BIKE_OK;
    }
    /* The closed loop from the seed lab's x0 = [5 deg, -2 deg, 0, 0]. */
    bike_sim_defaults(&so);
    so.speed = v;
    so.control = (fb == BIKE_RLOCUS_ROLL_RATE) ? BIKE_CONTROL_ROLL_RATE
                                               : BIKE_CONTROL_ROLL_ANGLE;
    so.gain = r->gain;
    (void)snprintf(law, sizeof(law), "%s feedback k = %.4g %s (chosen)",
                   bike_rlocus_feedback_name(fb), r->gain,
                   bike_rlocus_gain_unit(fb));
    {
        bike_sim_result sr;
        memset(&g->sim, 0, sizeof(g->sim));
        st = eig_summary(m, &so, &g->sim, err);
        if (st != BIKE_OK) {
            return st;
        }
        st = bike_sim_run(m, &so, &sr, err);
        if ((st != BIKE_OK) && (st != BIKE_EFAIL)) {
            bike_sim_result_free(&sr);
            return st;
        }
        fill(&g->sim, &so, &sr);
        g->have_sim = 1;
        st = (out != NULL) ? write_sim(out, prefix, "_simulation", design,
                                       &so, law, &sr, &g->sim, err)
                           : BIKE_OK;
        bike_sim_result_free(&sr);
    }
    return st;
}
