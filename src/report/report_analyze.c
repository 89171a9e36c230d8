/* report_analyze.c: report.md of `bikedesign analyze` (see
 * bike_report_analyze.h): the speeds of interest, the eigenvalues and
 * eigenvectors at each simulated speed read as growth or decay rates,
 * oscillation frequencies and roll-steer phase, the gains, the figures and
 * the parameter table. */
#include "bike_report_analyze.h"

#include "bike_numeric.h"
#include "bike_params.h"

#include <math.h>
#include <stdarg.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

/* A rate read off a simulation within this fraction of the dominant
 * eigenvalue's real part is said to agree with it. */
static const double MEASURE_RTOL = 0.10;

/* An imaginary part below this is printed as a real eigenvalue [rad/s]
 * (a double real root computed as a pair with Im ~ 1e-8). */
static const double IM_PRINT_ZERO = 1e-6;

/* |lambda| below this is printed as a zero eigenvalue [1/s]. */
static const double ZERO_EIG = 1e-9;

void bike_report_analyze_mode(const double re[4], const double im[4],
                              const bike_mode mode[4], const double vre[16],
                              const double vim[16], size_t j,
                              bike_analyze_mode *m)
{
    /* Row 0 is phi, row 1 delta of the state [phi, delta, phi', delta']. */
    double pr = vre[0 * 4 + j], pi = vim[0 * 4 + j];
    double dr = vre[1 * 4 + j], di = vim[1 * 4 + j];
    double np = hypot(pr, pi), nd = hypot(dr, di);

    m->re = re[j];
    m->im = im[j];
    m->mode = mode[j];
    if (np > 0.0) {
        /* delta / phi = (dr + i di)(pr - i pi) / |phi|^2 */
        double qr = dr * pr + di * pi, qi = di * pr - dr * pi;
        m->steer_roll = nd / np;
        m->phase_deg = atan2(qi, qr) * 180.0 / BIKE_PI;
        if (m->phase_deg <= -180.0) {
            m->phase_deg += 360.0;
        }
    } else {
        m->steer_roll = HUGE_VAL;
        m->phase_deg = nan("");
    }
}

typedef struct sbuf {
    char *s;
    size_t len, cap;
    int oom;
} sbuf;

static void add(sbuf *b, const char *fmt, ...)
#if defined(__GNUC__)
    __attribute__((format(printf, 2, 3)))
#endif
    ;

static void add(sbuf *b, const char *fmt, ...)
{
    va_list ap;
    int n;

    while (!b->oom) {
        va_start(ap, fmt);
        n = vsnprintf(b->s + b->len, b->cap - b->len, fmt, ap);
        va_end(ap);
        if (n < 0) {
            b->oom = 1;
        } else if ((size_t)n < b->cap - b->len) {
            b->len += (size_t)n;
            return;
        } else {
            size_t nc = 2 * b->cap + (size_t)n + 1;
            char *p = realloc(b->s, nc);
            if (p == NULL) {
                b->oom = 1;
            } else {
                b->s = p;
                b->cap = nc;
            }
        }
    }
}

static void speed(sbuf *b, double v)
{
    if (isfinite(v)) {
        add(b, "%.3f m/s", v);
    } else {
        add(b, "none");
    }
}

static void eigenvalue(sbuf *b, double re, double im)
{
    if (fabs(im) < IM_PRINT_ZERO) {
        add(b, "%.4f", re);
    } else {
        add(b, "%.4f %s %.4fi", re, (im < 0.0) ? "-" : "+", fabs(im));
    }
}

/* "grows at 1.23 1/s (doubles every 0.56 s)" / "decays ..." */
static void rate_text(sbuf *b, double re)
{
    if (fabs(re) < ZERO_EIG) {
        add(b, "neither grows nor decays (Re = 0)");
    } else if (re > 0.0) {
        add(b, "grows at %.3f 1/s (doubles every %.3g s)", re,
            log(2.0) / re);
    } else {
        add(b, "decays at %.3f 1/s (halves every %.3g s)", -re,
            log(2.0) / -re);
    }
}

static void phase_text(sbuf *b, const bike_analyze_mode *m)
{
    if (!isfinite(m->phase_deg)) {
        add(b, "pure steer (no roll in the eigenvector)");
    } else if (m->im == 0.0) {
        add(b, "steer/roll = %.3g, %s", m->steer_roll,
            (fabs(m->phase_deg) < 90.0) ? "steer to the same side as the "
                                          "roll"
                                        : "steer to the side opposite the "
                                          "roll");
    } else {
        add(b, "steer/roll amplitude %.3g, steer %s roll by %.0f deg",
            m->steer_roll, (m->phase_deg >= 0.0) ? "leads" : "lags",
            fabs(m->phase_deg));
    }
}

static void modes_table(sbuf *b, const bike_analyze_mode *m)
{
    size_t j;

    add(b, "| mode | eigenvalue [1/s] | growth (+) / decay (-) rate "
           "[1/s] | frequency [Hz] (period) | eigenvector: steer vs roll "
           "|\n|---|---|---:|---|---|\n");
    for (j = 0; j < 4; j++) {
        if ((j > 0) && (m[j].im < 0.0) && (m[j - 1].im == -m[j].im) &&
            (m[j - 1].re == m[j].re)) {
            continue; /* the conjugate twin says nothing new */
        }
        add(b, "| %s | ", bike_mode_name(m[j].mode));
        eigenvalue(b, m[j].re, m[j].im);
        if (m[j].im != 0.0) {
            add(b, " (and conjugate)");
        }
        add(b, " | %+.4f | ", m[j].re);
        if (m[j].im != 0.0) {
            double f = fabs(m[j].im) / (2.0 * BIKE_PI);
            add(b, "%.4f (%.3f s)", f, 1.0 / f);
        } else {
            add(b, "- (real)");
        }
        add(b, " | ");
        phase_text(b, &m[j]);
        add(b, " |\n");
    }
}

/* The index of the mode with the largest real part (first of a pair). */
static size_t dominant(const bike_analyze_mode *m)
{
    size_t j, best = 0;

    for (j = 1; j < 4; j++) {
        if (m[j].re > m[best].re) {
            best = j;
        }
    }
    return best;
}

static void measured_text(sbuf *b, const bike_analyze_measured *s,
                          const bike_analyze_mode *dom)
{
    if (!s->have) {
        return;
    }
    add(b, "Read off the simulated roll angle: ");
    if (isfinite(s->rate)) {
        add(b, "envelope %s at %.3f 1/s", (s->rate > 0.0) ? "grows" : "decays",
            fabs(s->rate));
    } else {
        add(b, "no envelope rate measurable");
    }
    if (s->freq_hz > 0.0) {
        add(b, ", oscillation %.4f Hz from the envelope peaks", s->freq_hz);
    } else if (s->freq_hz == 0.0) {
        add(b, ", no oscillation");
    }
    add(b, " (dominant eigenvalue: rate %+.3f 1/s", dom->re);
    if (fabs(dom->im) >= IM_PRINT_ZERO) {
        add(b, ", %.4f Hz", fabs(dom->im) / (2.0 * BIKE_PI));
    }
    add(b, ").");
    if (isfinite(s->rate) &&
        (fabs(s->rate - dom->re) > MEASURE_RTOL * fabs(dom->re))) {
        add(b, " The reading differs from the dominant rate by %.0f%%: the "
               "other modes have not died away within the run, so the "
               "envelope is a sum of modes.",
            100.0 * fabs(s->rate - dom->re) / fabs(dom->re));
    }
    if (isfinite(s->t_fall)) {
        add(b, " Roll passes 90 deg at t = %.2f s: the bicycle has fallen "
               "(the linear model holds for small angles only, so the "
               "figure clips the angles at +/-90 deg).",
            s->t_fall);
    }
    if (s->failed) {
        add(b, " The run stopped early: the state grew past the blow-up "
               "bound.");
    } else if (!isfinite(s->t_fall)) {
        add(b, " After %.3g s roll is %.3g deg and steer %.3g deg.", s->t_end,
            s->final_phi * 180.0 / BIKE_PI, s->final_delta * 180.0 / BIKE_PI);
    }
    add(b, "\n\n");
}

static void regime(sbuf *b, const bike_analysis *a, size_t i)
{
    const bike_analyze_regime *r = &a->reg[i];
    const bike_analyze_mode *m = r->m;
    size_t dom = dominant(m), j;
    int stable = (m[dom].re < 0.0);

    add(b, "### %zu. %c%s: v = %.3f m/s\n\n", i + 1,
        ((r->label[0] >= 'a') && (r->label[0] <= 'z'))
            ? (char)(r->label[0] - 'a' + 'A')
            : r->label[0],
        r->label + 1, r->v);
    add(b, "Speed chosen as %s.\n\n", r->why);
    modes_table(b, m);
    add(b, "\n");
    if ((m[0].mode == BIKE_MODE_WEAVE) && (fabs(m[0].im) < IM_PRINT_ZERO)) {
        add(b, "Below the weave onset the weave is not yet an oscillation: "
               "its two eigenvalues are real (they meet and turn into a "
               "complex pair at v_d).\n\n");
    }
    if (stable) {
        add(b, "Every eigenvalue has a negative real part: the bicycle "
               "recovers by itself. The slowest mode, %s, ",
            bike_mode_name(m[dom].mode));
        rate_text(b, m[dom].re);
        if (m[dom].im != 0.0) {
            add(b, " while oscillating at %.3f Hz",
                fabs(m[dom].im) / (2.0 * BIKE_PI));
        }
        add(b, "; it sets how fast the lean and steer die out.\n\n");
    } else {
        add(b, "Unstable:");
        for (j = 0; j < 4; j++) {
            if ((m[j].re > 0.0) && !((j > 0) && (m[j].im < 0.0))) {
                add(b, " the %s mode ", bike_mode_name(m[j].mode));
                rate_text(b, m[j].re);
                if (m[j].im != 0.0) {
                    add(b, " and oscillates at %.3f Hz (",
                        fabs(m[j].im) / (2.0 * BIKE_PI));
                    phase_text(b, &m[j]);
                    add(b, ")");
                } else {
                    add(b, " without oscillating (");
                    phase_text(b, &m[j]);
                    add(b, ")");
                }
                add(b, ";");
            }
        }
        add(b, " left alone the bicycle %s.\n\n",
            (m[dom].im != 0.0) ? "weaves with a growing amplitude"
                               : "falls over to one side");
    }
    measured_text(b, &r->sim, &m[dom]);
    if (r->plot[0] != '\0') {
        add(b, "![simulation at %.3f m/s](%s.png)\n\n", r->v, r->plot);
    }
}

static void gain_section(sbuf *b, const bike_analyze_gain *g)
{
    size_t j;

    add(b, "### %c%s feedback at %.3g m/s\n\n",
        ((g->feedback[0] >= 'a') && (g->feedback[0] <= 'z'))
            ? (char)(g->feedback[0] - 'a' + 'A')
            : g->feedback[0],
        g->feedback + 1, g->v);
    add(b, "Stabilizing gains (exact, Routh-Hurwitz in k): %s.\n\n",
        g->stabilizing);
    if (!g->chosen) {
        add(b, "No gain chosen: %s\n\n", g->outcome);
    } else {
        add(b, "Chosen gain k = %.4g %s: stable with every closed-loop "
               "oscillation within the bandwidth, fastest decay of the "
               "slowest mode. %s\n\n",
            g->k, g->unit, g->sign_meaning);
        add(b, "| closed-loop eigenvalue [1/s] | decay rate [1/s] | "
               "frequency [rad/s] | frequency [Hz] |\n"
               "|---|---:|---:|---:|\n");
        for (j = 0; j < 4; j++) {
            add(b, "| ");
            eigenvalue(b, g->cl_re[j], g->cl_im[j]);
            add(b, " | %.4f | %.4f | %.4f |\n", -g->cl_re[j],
                fabs(g->cl_im[j]), fabs(g->cl_im[j]) / (2.0 * BIKE_PI));
        }
        add(b, "\n");
    }
    if (g->locus_plot[0] != '\0') {
        add(b, "![root locus](%s.png)\n\n", g->locus_plot);
    }
    if (g->sim.have) {
        bike_analyze_mode dom;
        size_t best = 0;
        for (j = 1; j < 4; j++) {
            if (g->cl_re[j] > g->cl_re[best]) {
                best = j;
            }
        }
        dom.re = g->cl_re[best];
        dom.im = g->cl_im[best];
        measured_text(b, &g->sim, &dom);
    }
    if (g->sim_plot[0] != '\0') {
        add(b, "![closed-loop simulation](%s.png)\n\n", g->sim_plot);
    }
}

char *bike_report_analyze_md(const bike_analysis *a)
{
    const bike_param_info *tab = bike_params_table();
    sbuf b = {NULL, 0, 0, 0};
    size_t i;

    b.cap = 16384;
    b.s = malloc(b.cap);
    if (b.s == NULL) {
        return NULL;
    }
    b.s[0] = '\0';
    add(&b, "# Analysis of %s\n\n", a->d->name);
    add(&b, "Design file `%s`.", a->path);
    if (a->d->description[0] != '\0') {
        add(&b, " %s.", a->d->description);
    }
    if (a->d->source[0] != '\0') {
        add(&b, " Source: %s.", a->d->source);
    }
    add(&b, "\n\nLinearized Whipple-Carvallo bicycle (Meijaard, "
            "Papadopoulos, Ruina & Schwab 2007), state [roll phi, steer "
            "delta, roll rate, steer rate], positive to the right. "
            "Generated by `bikedesign analyze`.\n\n");

    add(&b, "## Speeds of interest\n\n");
    add(&b, "| speed | value | what happens |\n|---|---:|---|\n");
    add(&b, "| weave onset v_d | ");
    speed(&b, a->onset);
    add(&b, " | the two real weave roots meet and turn into an oscillatory "
            "pair |\n| weave speed v_w | ");
    speed(&b, a->weave);
    add(&b, " | the weave pair crosses into the left half plane (Hopf): "
            "the oscillation stops growing |\n| capsize speed v_c | ");
    speed(&b, a->capsize);
    add(&b, " | the real capsize root crosses zero: above it the bicycle "
            "slowly falls over |\n\n");
    add(&b, "Self-stable speeds (exact, within %g to %g m/s): ", a->from,
        a->to);
    if (a->set.n == 0) {
        add(&b, "none.\n\n");
    }
    for (i = 0; i < a->set.n; i++) {
        if (isinf(a->set.iv[i].hi)) {
            add(&b, "%s[%.6f, inf) m/s", (i > 0) ? ", " : "",
                a->set.iv[i].lo);
        } else {
            add(&b, "%s[%.6f, %.6f] m/s", (i > 0) ? ", " : "",
                a->set.iv[i].lo, a->set.iv[i].hi);
        }
        add(&b, (i + 1 == a->set.n) ? ".\n\n" : "");
    }
    if (a->eig_plot[0] != '\0') {
        add(&b, "![eigenvalues vs speed](%s.png)\n\n"
                "Real parts (top) and imaginary parts (bottom) of the four "
                "eigenvalues; the green band is the self-stable range.\n\n",
            a->eig_plot);
    }

    add(&b, "## Simulations in each regime\n\n");
    add(&b, "Uncontrolled, %g s from x0 = [%.3g deg, %.3g deg, %.3g deg/s, "
            "%.3g deg/s]. Each table reads the eigenvalues of A(v) and "
            "their eigenvectors: the real part is the growth (+) or decay "
            "(-) rate, the imaginary part the oscillation frequency, and "
            "the eigenvector's steer component relative to its roll "
            "component gives the amplitude ratio and phase between steer "
            "and roll in that mode.\n\n",
        a->sim_duration, a->x0[0] * 180.0 / BIKE_PI, a->x0[1] * 180.0 / BIKE_PI,
        a->x0[2] * 180.0 / BIKE_PI, a->x0[3] * 180.0 / BIKE_PI);
    if (a->nreg == 0) {
        add(&b, "No regime speeds in the range.\n\n");
    }
    for (i = 0; i < a->nreg; i++) {
        regime(&b, a, i);
    }

    if (a->ngain > 0) {
        add(&b, "## Feedback control of steer torque\n\n"
                "T_delta = -k y with y the roll rate or roll angle; the "
                "gain is read from the root locus (closed-loop eigenvalues "
                "over k). A human's arm control bandwidth is about 10 "
                "rad/s, so every closed-loop oscillation must stay below "
                "it.\n\n");
        for (i = 0; i < a->ngain; i++) {
            gain_section(&b, &a->gain[i]);
        }
    }

    add(&b, "## Geometry\n\n");
    if (a->geom_plot[0] != '\0') {
        add(&b, "![geometry](%s.png)\n\n", a->geom_plot);
    } else {
        add(&b, "Not drawn.\n\n");
    }

    add(&b, "## Parameters\n\n| parameter | value | unit | meaning |\n"
            "|---|---:|---|---|\n");
    for (i = 0; i < BIKE_NPARAMS; i++) {
        add(&b, "| %s | %.6g | %s | %s |\n", tab[i].name,
            bike_params_get(&a->d->p, i), tab[i].unit, tab[i].description);
    }
    add(&b, "\nTotal mass %.3f kg.\n", bike_params_total_mass(&a->d->p));
    if (a->missing[0] != '\0') {
        add(&b, "\n## Not in this report\n\n%s\n", a->missing);
    }
    if (b.oom) {
        free(b.s);
        return NULL;
    }
    return b.s;
}

/* ---- reading a simulation --------------------------------------------- */

/* Roll angle past which the bicycle has fallen [rad] (90 deg). */
static const double FALL_ANGLE = BIKE_PI / 2.0;


void bike_report_analyze_measure(const double *t, const double *x, size_t n,
                                 int failed, bike_analyze_measured *s)
{
    bike_num_rate r;
    size_t i;

    memset(s, 0, sizeof(*s));
    s->have = 1;
    s->failed = failed;
    s->rate = nan("");
    s->freq_hz = nan("");
    if (n == 0) {
        return;
    }
    s->final_phi = x[4 * (n - 1)];
    s->final_delta = x[4 * (n - 1) + 1];
    s->t_end = t[n - 1];
    s->t_fall = nan("");
    for (i = 0; i < n; i++) {
        if (fabs(x[4 * i]) > FALL_ANGLE) {
            s->t_fall = t[i];
            break;
        }
    }
    bike_num_rate_measure(t, x, 4, n, &r);
    s->rate = r.rate;
    s->freq_hz = r.freq;
}
