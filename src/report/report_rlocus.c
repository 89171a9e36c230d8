/* report_rlocus.c: root locus table and figures (PLplot, cairo drivers). */
#include "bike_report_rlocus.h"

#include "bike_numeric.h"
#include "bike_report.h"

#include <math.h>
#include <plplot.h>
#include <stdio.h>
#include <string.h>

int bike_report_rlocus_csv(bike_out *out, const char *name,
                           const bike_rlocus_result *r, bike_err *err)
{
    const bike_rlocus_locus *L = &r->locus;
    FILE *f = bike_out_fopen(out, name, err);
    size_t i, j;

    if (f == NULL) {
        return BIKE_EIO;
    }
    fprintf(f, "k_%s", (r->fb == BIKE_RLOCUS_ROLL_RATE) ? "N_m_s_per_rad"
                                                        : "N_m_per_rad");
    for (j = 0; j < 4; j++) {
        fprintf(f, ",re%zu_per_s,im%zu_rad_per_s", j + 1, j + 1);
    }
    fprintf(f, ",max_re_per_s\n");
    for (i = 0; i < L->n; i++) {
        fprintf(f, "%.17g", L->k[i]);
        for (j = 0; j < 4; j++) {
            fprintf(f, ",%.17g,%.17g", L->re[4 * i + j], L->im[4 * i + j]);
        }
        fprintf(f, ",%.17g\n", L->maxre[i]);
    }
    return bike_out_fclose(out, f, name, err);
}

/* Zeros beyond this times the largest |pole| (or the bandwidth) are left
 * out of the root-locus window. */
static const double ZERO_SCALE = 3.0;

typedef struct rl_ctx {
    const char *design;
    const bike_rlocus_result *r;
} rl_ctx;

/* cmap1: k < 0 from dark blue (most negative) to light blue near 0, k > 0
 * from light orange near 0 to dark red (most positive). */
static void gain_cmap(void)
{
    static const PLFLT POS[4] = {0.0, 0.4999, 0.5001, 1.0};
    static const PLFLT R[4] = {0.0, 0.55, 0.98, 0.55};
    static const PLFLT G[4] = {0.20, 0.78, 0.70, 0.05};
    static const PLFLT B[4] = {0.55, 0.95, 0.40, 0.0};

    plscmap1n(256);
    plscmap1l(1, 4, POS, R, G, B, NULL);
}

/* Position of gain k in cmap1: 0..0.5 for [klo, 0], 0.5..1 for [0, khi]. */
static double gain_pos(const bike_rlocus_result *r, double k)
{
    if (k < 0.0) {
        return (r->klo < 0.0) ? 0.5 * (1.0 - k / r->klo) : 0.5;
    }
    return (r->khi > 0.0) ? 0.5 + 0.5 * k / r->khi : 0.5;
}

static void colorbar(const bike_rlocus_result *r, double x0, double x1,
                     double y0, double y1)
{
    static const int N = 200;
    char label[64];
    int i;

    plvpor(x0, x1, y0, y1);
    plwind(0.0, 1.0, r->klo, r->khi);
    for (i = 0; i < N; i++) {
        double a = r->klo + (r->khi - r->klo) * i / N;
        double b = r->klo + (r->khi - r->klo) * (i + 1) / N;
        PLFLT fx[4] = {0.0, 1.0, 1.0, 0.0}, fy[4] = {a, a, b, b};
        plcol1(gain_pos(r, 0.5 * (a + b)));
        plfill(4, fx, fy);
    }
    plcol0(BIKE_COL_FG);
    plschr(0.0, 0.75);
    plbox("bc", 0.0, 0, "bcmstv", 0.0, 0);
    (void)snprintf(label, sizeof(label), "gain k [%s]",
                   bike_rlocus_gain_unit(r->fb));
    plmtex("r", 5.5, 0.5, 0.5, label);
    plschr(0.0, BIKE_PLOT_CHR);
}

static void hline(double x0, double x1, double y, int col, int dashed)
{
    static const PLINT MARK[1] = {1500}, SPACE[1] = {1500};
    PLFLT lx[2] = {x0, x1}, ly[2] = {y, y};

    plcol0(col);
    if (dashed) {
        plstyl(1, MARK, SPACE);
    }
    plline(2, lx, ly);
    pllsty(1);
    plcol0(BIKE_COL_FG);
}

static void vline(double x, double y0, double y1, int col, int dashed)
{
    static const PLINT MARK[1] = {1500}, SPACE[1] = {1500};
    PLFLT lx[2] = {x, x}, ly[2] = {y0, y1};

    plcol0(col);
    if (dashed) {
        plstyl(1, MARK, SPACE);
    }
    plline(2, lx, ly);
    pllsty(1);
    plcol0(BIKE_COL_FG);
}

/* An x (cross != 0) or an o of radius size_mm millimetres at (x, y),
 * drawn with lines so that it is centred and round whatever the aspect
 * of the window. */
static void marker(double x, double y, int cross, double size_mm)
{
    PLFLT smin, smax, tmin, tmax, vx0, vx1, vy0, vy1, wx0, wx1, wy0, wy1;
    PLFLT sx, sy, px[33], py[33];
    int i;

    plgspa(&smin, &smax, &tmin, &tmax);
    plgvpd(&vx0, &vx1, &vy0, &vy1);
    plgvpw(&wx0, &wx1, &wy0, &wy1);
    sx = size_mm * (wx1 - wx0) / ((smax - smin) * (vx1 - vx0));
    sy = size_mm * (wy1 - wy0) / ((tmax - tmin) * (vy1 - vy0));
    plwidth(2.0);
    if (cross) {
        PLFLT ax[2] = {x - sx, x + sx}, ay[2] = {y - sy, y + sy};
        PLFLT by[2] = {y + sy, y - sy};
        plline(2, ax, ay);
        plline(2, ax, by);
    } else {
        for (i = 0; i <= 32; i++) {
            double t = 2.0 * BIKE_PI * i / 32.0;
            px[i] = x + sx * cos(t);
            py[i] = y + sy * sin(t);
        }
        plline(33, px, py);
    }
    plwidth(1.0);
}

static int draw_locus(void *vctx)
{
    const rl_ctx *c = vctx;
    const bike_rlocus_result *r = c->r;
    const bike_rlocus_locus *L = &r->locus;
    const bike_rlocus_tf *tf = &r->tf;
    double xlo = 0.0, xhi = 0.0, ymax = 1.2 * r->max_freq, pad, pmax = 0.0;
    bike_legend_entry e[6];
    char title[256], chosen[96], band[64], off[96] = "";
    size_t offlen = 0;
    size_t i, j, n = 0;
    int chosen_ok = (r->outcome == BIKE_RLOCUS_CHOSEN);

    /* Window: poles, zeros, chosen eigenvalues and the bandwidth. */
    for (j = 0; j < 4; j++) {
        xlo = fmin(xlo, tf->pole_re[j]);
        xhi = fmax(xhi, tf->pole_re[j]);
        ymax = fmax(ymax, 1.1 * fabs(tf->pole_im[j]));
        if (chosen_ok) {
            xlo = fmin(xlo, r->cl_re[j]);
            ymax = fmax(ymax, 1.1 * fabs(r->cl_im[j]));
        }
    }
    /* Zeros far beyond the poles would squash the picture: they are
     * listed in the legend instead. */
    for (j = 0; j < 4; j++) {
        pmax = fmax(pmax, hypot(tf->pole_re[j], tf->pole_im[j]));
    }
    for (j = 0; j < tf->nzeros; j++) {
        if (hypot(tf->zero_re[j], tf->zero_im[j]) >
            ZERO_SCALE * fmax(pmax, r->max_freq)) {
            int w = snprintf(off + offlen, sizeof(off) - offlen, "%s%.3g",
                             (offlen == 0) ? "" : ", ", tf->zero_re[j]);
            if ((w > 0) && ((size_t)w < sizeof(off) - offlen)) {
                offlen += (size_t)w;
            }
            continue;
        }
        xlo = fmin(xlo, tf->zero_re[j]);
        xhi = fmax(xhi, tf->zero_re[j]);
        ymax = fmax(ymax, 1.1 * fabs(tf->zero_im[j]));
    }
    pad = 0.08 * (xhi - xlo + 1.0);
    xlo -= pad;
    xhi += 2.0 * pad;

    gain_cmap();
    pladv(0);
    plvpor(0.08, 0.74, 0.11, 0.90);
    plwind(xlo, xhi, -ymax, ymax);
    hline(xlo, xhi, 0.0, BIKE_COL_LIGHTGREY, 0);
    vline(0.0, -ymax, ymax, BIKE_COL_GREY, 0);
    hline(xlo, xhi, r->max_freq, BIKE_COL_GREY, 1);
    hline(xlo, xhi, -r->max_freq, BIKE_COL_GREY, 1);
    /* Branches: one segment per pair of neighbouring samples. */
    plwidth(2.0);
    for (i = 0; i + 1 < L->n; i++) {
        plcol1(gain_pos(r, 0.5 * (L->k[i] + L->k[i + 1])));
        for (j = 0; j < 4; j++) {
            PLFLT lx[2] = {L->re[4 * i + j], L->re[4 * (i + 1) + j]};
            PLFLT ly[2] = {L->im[4 * i + j], L->im[4 * (i + 1) + j]};
            plline(2, lx, ly);
        }
    }
    plwidth(1.0);
    plcol0(BIKE_COL_FG);
    for (j = 0; j < 4; j++) {
        marker(tf->pole_re[j], tf->pole_im[j], 1, 2.2);
    }
    for (j = 0; j < tf->nzeros; j++) {
        marker(tf->zero_re[j], tf->zero_im[j], 0, 2.2);
    }
    if (chosen_ok) {
        plcol0(BIKE_COL_GREEN);
        plssym(0.0, 1.6);
        for (j = 0; j < 4; j++) {
            PLFLT x = r->cl_re[j], y = r->cl_im[j];
            plsym(1, &x, &y, 850);
        }
    }
    plssym(0.0, 1.0);
    plcol0(BIKE_COL_FG);
    plbox("bcnst", 0.0, 0, "bcnstv", 0.0, 0);
    (void)snprintf(title, sizeof(title),
                   "Root locus, %s feedback at %g m/s: %s",
                   bike_rlocus_feedback_name(r->fb), r->v, c->design);
    pllab("Re(#gl) [1/s]", "Im(#gl) [rad/s]", title);

    e[n].kind = BIKE_LEGEND_CROSS;
    e[n].col = BIKE_COL_FG;
    e[n++].label = "open-loop poles";
    e[n].kind = BIKE_LEGEND_CIRCLE;
    e[n].col = BIKE_COL_FG;
    e[n++].label = "zeros";
    if (offlen > 0) {
        /* Appended below: "o -94.6 (off scale)". */
        if (strlen(off) + 12 < sizeof(off)) {
            strcat(off, " (off scale)");
        }
        e[n].kind = BIKE_LEGEND_CIRCLE;
        e[n].col = BIKE_COL_FG;
        e[n++].label = off;
    }
    if (chosen_ok) {
        (void)snprintf(chosen, sizeof(chosen), "chosen k = %.4g", r->gain);
        e[n].kind = BIKE_LEGEND_DOT;
        e[n].col = BIKE_COL_GREEN;
        e[n++].label = chosen;
    }
    (void)snprintf(band, sizeof(band), "|Im| = %g rad/s", r->max_freq);
    e[n].kind = BIKE_LEGEND_DASH;
    e[n].col = BIKE_COL_GREY;
    e[n++].label = band;
    bike_plot_legend(0.76, 0.99, 0.60, 0.90, e, n);
    colorbar(r, 0.80, 0.83, 0.11, 0.52);
    return BIKE_OK;
}

int bike_report_rlocus_plot(bike_out *out, const char *name,
                            const char *design, const bike_rlocus_result *r,
                            bike_err *err)
{
    rl_ctx c;

    if (r->locus.n < 2) {
        return bike_err_set(err, BIKE_EINVAL, "root locus: < 2 samples");
    }
    c.design = design;
    c.r = r;
    return bike_plot_save(out, name, BIKE_PLOT_WIDTH, BIKE_PLOT_HEIGHT, 1, 1,
                          BIKE_PLOT_ALL, draw_locus, &c, err);
}

/* Largest |Im| of sample i. */
static double sample_maxim(const bike_rlocus_locus *L, size_t i)
{
    double mi = 0.0;
    size_t j;

    for (j = 0; j < 4; j++) {
        mi = fmax(mi, fabs(L->im[4 * i + j]));
    }
    return mi;
}

/* Shades the stabilizing intervals over [ylo, yhi] orange, and inside
 * them the gains within the bandwidth (runs of admissible samples) green. */
static void shade_gains(const bike_rlocus_result *r, double ylo, double yhi)
{
    const bike_rlocus_locus *L = &r->locus;
    size_t i, k;

    for (k = 0; k < r->exact.n; k++) {
        double a = fmax(r->exact.iv[k].lo, r->klo);
        double b = fmin(r->exact.iv[k].hi, r->khi);
        if (b > a) {
            bike_plot_shade(a, b, ylo, yhi, BIKE_COL_SHADE2);
        }
    }
    for (i = 0; i < L->n; i++) {
        size_t e;
        double a, b;
        if (!((L->maxre[i] < 0.0) && (sample_maxim(L, i) <= r->max_freq))) {
            continue;
        }
        for (e = i; (e + 1 < L->n) && (L->maxre[e + 1] < 0.0) &&
                    (sample_maxim(L, e + 1) <= r->max_freq);
             e++) {
        }
        a = (i > 0) ? 0.5 * (L->k[i - 1] + L->k[i]) : L->k[i];
        b = (e + 1 < L->n) ? 0.5 * (L->k[e] + L->k[e + 1]) : L->k[e];
        for (k = 0; k < r->exact.n; k++) {
            double a2 = fmax(a, r->exact.iv[k].lo);
            double b2 = fmin(b, r->exact.iv[k].hi);
            if (b2 > a2) {
                bike_plot_shade(a2, b2, ylo, yhi, BIKE_COL_SHADE);
            }
        }
        i = e;
    }
}

static void gain_panel(const rl_ctx *c, int imag)
{
    const bike_rlocus_result *r = c->r;
    const bike_rlocus_locus *L = &r->locus;
    double ylo = 0.0, yhi = 0.0, pad;
    char xl[64], title[256];
    size_t i;

    for (i = 0; i < L->n; i++) {
        double y = imag ? sample_maxim(L, i) : L->maxre[i];
        ylo = fmin(ylo, y);
        yhi = fmax(yhi, y);
    }
    if (imag) {
        yhi = fmax(yhi, 1.1 * r->max_freq);
    } else {
        /* Large positive real parts (a branch to +inf) would squash the
         * interesting part: clip at a few times the smallest one. */
        double m0 = HUGE_VAL;
        for (i = 0; i < L->n; i++) {
            m0 = fmin(m0, L->maxre[i]);
        }
        yhi = fmin(yhi, (m0 < 0.0) ? fmax(2.0 * fabs(m0), 1.0)
                                   : fmax(4.0 * m0, 1.0));
    }
    pad = 0.05 * (yhi - ylo + 1e-12);
    ylo -= pad;
    yhi += pad;
    if (imag) {
        plvpor(0.09, 0.78, 0.10, 0.45);
    } else {
        plvpor(0.09, 0.78, 0.54, 0.90);
    }
    plwind(r->klo, r->khi, ylo, yhi);
    shade_gains(r, ylo, yhi);
    if (imag) {
        hline(r->klo, r->khi, r->max_freq, BIKE_COL_GREY, 1);
    } else {
        hline(r->klo, r->khi, 0.0, BIKE_COL_FG, 0);
    }
    if (r->outcome == BIKE_RLOCUS_CHOSEN) {
        vline(r->gain, ylo, yhi, BIKE_COL_GREEN, 1);
    }
    plcol0(imag ? BIKE_COL_VERMILLION : BIKE_COL_BLUE);
    plwidth(2.0);
    for (i = 0; i + 1 < L->n; i++) {
        PLFLT lx[2] = {L->k[i], L->k[i + 1]}, ly[2];
        ly[0] = imag ? sample_maxim(L, i) : L->maxre[i];
        ly[1] = imag ? sample_maxim(L, i + 1) : L->maxre[i + 1];
        plline(2, lx, ly);
    }
    plwidth(1.0);
    if (r->outcome == BIKE_RLOCUS_CHOSEN) {
        PLFLT x = r->gain, y = r->maxre;
        if (imag) {
            size_t j;
            y = 0.0;
            for (j = 0; j < 4; j++) {
                y = fmax(y, fabs(r->cl_im[j]));
            }
        }
        plcol0(BIKE_COL_GREEN);
        plssym(0.0, 1.3);
        plsym(1, &x, &y, 850);
        plssym(0.0, 1.0);
    }
    if (!imag && (r->outcome == BIKE_RLOCUS_NONE_STABLE)) {
        plcol0(BIKE_COL_VERMILLION);
        plptex(0.5 * (r->klo + r->khi), ylo + 0.12 * (yhi - ylo), 1.0, 0.0,
               0.5, "no gain stabilizes");
    }
    plcol0(BIKE_COL_FG);
    plbox("bcnst", 0.0, 0, "bcnstv", 0.0, 0);
    (void)snprintf(xl, sizeof(xl), "gain k [%s]",
                   bike_rlocus_gain_unit(r->fb));
    if (imag) {
        pllab(xl, "max |Im(#gl)| [rad/s]", "");
    } else {
        (void)snprintf(title, sizeof(title),
                       "Closed loop vs gain, %s feedback at %g m/s: %s",
                       bike_rlocus_feedback_name(r->fb), r->v, c->design);
        pllab("", "max Re(#gl) [1/s]", title);
    }
}

static int draw_gain(void *vctx)
{
    const rl_ctx *c = vctx;
    const bike_rlocus_result *r = c->r;
    bike_legend_entry e[6];
    char chosen[96], band[64];
    size_t n = 0;

    pladv(0);
    gain_panel(c, 0);
    gain_panel(c, 1);
    e[n].kind = BIKE_LEGEND_LINE;
    e[n].col = BIKE_COL_BLUE;
    e[n++].label = "max Re";
    e[n].kind = BIKE_LEGEND_LINE;
    e[n].col = BIKE_COL_VERMILLION;
    e[n++].label = "max |Im|";
    e[n].kind = BIKE_LEGEND_BOX;
    e[n].col = BIKE_COL_SHADE;
    e[n++].label = "stable, in band";
    e[n].kind = BIKE_LEGEND_BOX;
    e[n].col = BIKE_COL_SHADE2;
    e[n++].label = "stable, too fast";
    (void)snprintf(band, sizeof(band), "band %g rad/s", r->max_freq);
    e[n].kind = BIKE_LEGEND_DASH;
    e[n].col = BIKE_COL_GREY;
    e[n++].label = band;
    if (r->outcome == BIKE_RLOCUS_CHOSEN) {
        (void)snprintf(chosen, sizeof(chosen), "k = %.4g", r->gain);
        e[n].kind = BIKE_LEGEND_DOT;
        e[n].col = BIKE_COL_GREEN;
        e[n++].label = chosen;
    }
    bike_plot_legend(0.80, 0.99, 0.50, 0.90, e, n);
    return BIKE_OK;
}

int bike_report_rlocus_gain_plot(bike_out *out, const char *name,
                                 const char *design,
                                 const bike_rlocus_result *r, bike_err *err)
{
    rl_ctx c;

    if (r->locus.n < 2) {
        return bike_err_set(err, BIKE_EINVAL, "gain plot: < 2 samples");
    }
    c.design = design;
    c.r = r;
    return bike_plot_save(out, name, BIKE_PLOT_WIDTH, BIKE_PLOT_HEIGHT, 1, 1,
                          BIKE_PLOT_ALL, draw_gain, &c, err);
}
