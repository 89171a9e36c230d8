/* report_response.c: the table and figure of a time response and the
 * tables and figures of a gain choice (see bike_report_response.h). */
#include "bike_report_response.h"
#include "bike_report_rlocus.h"
#include "bike_report_sim.h"

#include <math.h>
#include <stdio.h>
#include <string.h>

char *bike_report_law_text(char *buf, size_t cap, const bike_response *s)
{
    int n;

    if (s->control == BIKE_CONTROL_ROLL_RATE) {
        n = snprintf(buf, cap, "roll-rate feedback k = %g N m s/rad",
                     s->gain);
    } else if (s->control == BIKE_CONTROL_ROLL_ANGLE) {
        n = snprintf(buf, cap, "roll-angle feedback k = %g N m/rad",
                     s->gain);
    } else {
        n = snprintf(buf, cap, "no control");
    }
    if ((n > 0) && ((size_t)n < cap) && (s->torque_limit > 0.0) &&
        isfinite(s->torque_limit)) {
        (void)snprintf(buf + n, cap - (size_t)n, ", steer torque limit %g N m",
                       s->torque_limit);
    }
    return buf;
}

int bike_report_response_unstable(const bike_response *s)
{
    return s->failed || !s->decays || !s->stable;
}

int bike_report_response_files(bike_out *out, const char *base,
                               const char *design, const char *law,
                               int unstable, const bike_response *s,
                               bike_err *err)
{
    bike_sim_plot_info info;
    char name[272], lawbuf[160];
    int st, n;

    n = snprintf(name, sizeof(name), "%s.csv", base);
    if ((n < 0) || ((size_t)n >= sizeof(name))) {
        return bike_err_set(err, BIKE_EINVAL, "file prefix too long");
    }
    st = bike_report_sim_csv(out, name, &s->run, err);
    if ((st != BIKE_OK) || (s->run.n < 1)) {
        return st;
    }
    info.design = design;
    info.speed = s->speed;
    info.control = (law != NULL)
                       ? law
                       : bike_report_law_text(lawbuf, sizeof(lawbuf), s);
    info.duration = s->duration;
    info.torque_limit = s->torque_limit;
    info.unstable = unstable;
    return bike_report_sim_plot(out, base, &info, &s->run, err);
}

/* prefix + suffix ("P_gains") into buf; suffix alone (without its
 * leading '_') when prefix is empty. */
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

int bike_report_gain_files(bike_out *out, const char *prefix,
                           const char *design, const bike_gain *g,
                           bike_err *err)
{
    char name[272], law[160];
    int st;

    st = file_name(name, sizeof(name), prefix, "_rootlocus.csv", err);
    if (st == BIKE_OK) {
        st = bike_report_rlocus_csv(out, name, &g->rl, err);
    }
    if (st == BIKE_OK) {
        name[strlen(name) - 4] = '\0'; /* drop ".csv" */
        st = bike_report_rlocus_plot(out, name, design, &g->rl, err);
    }
    if (st == BIKE_OK) {
        st = file_name(name, sizeof(name), prefix, "_gains", err);
    }
    if (st == BIKE_OK) {
        st = bike_report_rlocus_gain_plot(out, name, design, &g->rl, err);
    }
    if ((st != BIKE_OK) || !g->have_sim) {
        return st;
    }
    (void)snprintf(law, sizeof(law), "%s feedback k = %.4g %s (chosen)",
                   bike_rlocus_feedback_name(g->fb), g->gain,
                   bike_rlocus_gain_unit(g->fb));
    st = file_name(name, sizeof(name), prefix, "_simulation", err);
    if (st == BIKE_OK) {
        st = bike_report_response_files(
            out, name, design, law, bike_report_response_unstable(&g->sim),
            &g->sim, err);
    }
    return st;
}
