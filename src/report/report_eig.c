/* report_eig.c: the eigenvalue-versus-speed table and figure. */
#include "bike_report.h"

#include <math.h>
#include <plplot.h>
#include <stdio.h>
#include <string.h>

int bike_report_eig_csv(bike_out *out, const char *name,
                        const bike_eig_table *t, bike_err *err)
{
    FILE *f = bike_out_fopen(out, name, err);
    size_t i, j;

    if (f == NULL) {
        return BIKE_EIO;
    }
    fprintf(f, "v_m_per_s");
    for (j = 0; j < 4; j++) {
        fprintf(f, ",re%zu_per_s,im%zu_rad_per_s,mode%zu", j + 1, j + 1,
                j + 1);
    }
    fprintf(f, "\n");
    for (i = 0; i < t->n; i++) {
        fprintf(f, "%.17g", t->v[i]);
        for (j = 0; j < 4; j++) {
            fprintf(f, ",%.17g,%.17g,%s", t->re[4 * i + j], t->im[4 * i + j],
                    bike_mode_name(t->mode[4 * i + j]));
        }
        fprintf(f, "\n");
    }
    return bike_out_fclose(out, f, name, err);
}

typedef struct eig_ctx {
    const char *design;
    const bike_eig_table *t;
    const bike_stable_set *set;
    double weave, capsize;
} eig_ctx;

static const int MODE_COLOR[4] = {BIKE_COL_BLUE, BIKE_COL_VERMILLION,
                                  BIKE_COL_GREEN, BIKE_COL_PURPLE};
static const char *const MODE_LABEL[4] = {"weave", "capsize", "caster",
                                          "other"};

static void range_of(const bike_eig_table *t, const double *vals, int skip0,
                     double *lo, double *hi)
{
    size_t i;

    *lo = 0.0;
    *hi = 0.0;
    for (i = 0; i < 4 * t->n; i++) {
        double x = vals[i];
        if (skip0 && (x == 0.0)) {
            continue;
        }
        if (isfinite(x)) {
            *lo = fmin(*lo, x);
            *hi = fmax(*hi, x);
        }
    }
}

static void mark_speeds(const eig_ctx *c, double ylo, double yhi,
                        int labels)
{
    const double xs[2] = {c->weave, c->capsize};
    const char *const names[2] = {"v#dw#u", "v#dc#u"};
    size_t k;

    for (k = 0; k < 2; k++) {
        PLFLT lx[2], ly[2];
        char buf[64];
        if (!isfinite(xs[k])) {
            continue;
        }
        lx[0] = xs[k];
        lx[1] = xs[k];
        ly[0] = ylo;
        ly[1] = yhi;
        plcol0(BIKE_COL_GREY);
        pllsty(2);
        plline(2, lx, ly);
        pllsty(1);
        if (labels) {
            plcol0(BIKE_COL_FG);
            (void)snprintf(buf, sizeof(buf), " %s ", names[k]);
            plschr(0.0, 0.8);
            plptex(xs[k], yhi - 0.09 * (yhi - ylo), 1.0, 0.0,
                   (k == 0) ? 1.0 : 0.0, buf);
            plschr(0.0, BIKE_PLOT_CHR);
        }
    }
    plcol0(BIKE_COL_FG);
}

static void shade_stable(const eig_ctx *c, double xmin, double xmax,
                         double ylo, double yhi)
{
    size_t k;

    for (k = 0; k < c->set->n; k++) {
        double a = fmax(c->set->iv[k].lo, xmin);
        double b = fmin(c->set->iv[k].hi, xmax);
        if (b > a) {
            bike_plot_shade(a, b, ylo, yhi, BIKE_COL_SHADE);
        }
    }
}

static void panel(const eig_ctx *c, int imag)
{
    const bike_eig_table *t = c->t;
    double xmin = t->v[0], xmax = t->v[t->n - 1], ylo, yhi, pad;
    const double *vals = imag ? t->im : t->re;
    size_t i, j;
    int m, clipped = 0;

    range_of(t, vals, 0, &ylo, &yhi);
    if (imag) {
        ylo = 0.0; /* plot the non-negative frequencies */
    } else if (ylo < -BIKE_PLOT_CLIP_FACTOR * fmax(yhi, BIKE_PLOT_CLIP_MIN)) {
        /* Keep the region near Re = 0, where stability is decided,
         * readable: the fast caster root is clipped (it is in the CSV). */
        ylo = -BIKE_PLOT_CLIP_FACTOR * fmax(yhi, BIKE_PLOT_CLIP_MIN);
        clipped = 1;
    }
    pad = 0.05 * (yhi - ylo + 1e-12);
    ylo -= pad;
    yhi += pad;
    if (imag) {
        plvpor(0.10, 0.76, 0.10, 0.45);
    } else {
        plvpor(0.10, 0.76, 0.54, 0.90);
    }
    plwind(xmin, xmax, ylo, yhi);
    shade_stable(c, xmin, xmax, ylo, yhi);
    if (!imag) {
        PLFLT zx[2] = {xmin, xmax}, zy[2] = {0.0, 0.0};
        plcol0(BIKE_COL_FG);
        plline(2, zx, zy);
    }
    mark_speeds(c, ylo, yhi, !imag);
    for (m = 0; m < 4; m++) {
        plcol0(MODE_COLOR[m]);
        for (i = 0; i < t->n; i++) {
            for (j = 0; j < 4; j++) {
                PLFLT x = t->v[i], y = vals[4 * i + j];
                if ((int)t->mode[4 * i + j] != m) {
                    continue;
                }
                if (imag && !(y > 0.0)) {
                    continue; /* real roots and the -Im twin: not shown */
                }
                plpoin(1, &x, &y, 1); /* a dot, as the seed lab asks */
            }
        }
    }
    plcol0(BIKE_COL_FG);
    plbox("bcnst", 0.0, 0, "bcnstv", 0.0, 0);
    if (imag) {
        pllab("speed v [m/s]", "Im(#gl) [rad/s]", "");
    } else {
        char title[256];
        (void)snprintf(title, sizeof(title),
                       "Eigenvalues vs speed: %s", c->design);
        pllab("", "Re(#gl) [1/s]", title);
        if (clipped) {
            char note[96];
            (void)snprintf(note, sizeof(note),
                           "axis clipped at %.0f 1/s (fast caster root)",
                           ylo + pad);
            plschr(0.0, 0.65);
            plmtex("t", 0.4, 1.0, 1.0, note);
            plschr(0.0, BIKE_PLOT_CHR);
        }
    }
}

static int draw_eig(void *ctx)
{
    const eig_ctx *c = ctx;
    bike_legend_entry e[7];
    char vw[48], vc[48];
    size_t n = 0;
    int k;

    pladv(0);
    panel(c, 0);
    panel(c, 1);
    for (k = 0; k < 4; k++) {
        size_t q, seen = 0;
        for (q = 0; q < 4 * c->t->n; q++) {
            seen += ((int)c->t->mode[q] == k);
        }
        if (seen > 0) {
            e[n].kind = BIKE_LEGEND_DOT;
            e[n].col = MODE_COLOR[k];
            e[n].label = MODE_LABEL[k];
            n++;
        }
    }
    e[n].kind = BIKE_LEGEND_BOX;
    e[n].col = BIKE_COL_SHADE;
    e[n].label = "self-stable";
    n++;
    if (isfinite(c->weave)) {
        (void)snprintf(vw, sizeof(vw), "v#dw#u = %.3f m/s", c->weave);
        e[n].kind = BIKE_LEGEND_DASH;
        e[n].col = BIKE_COL_GREY;
        e[n].label = vw;
        n++;
    }
    if (isfinite(c->capsize)) {
        (void)snprintf(vc, sizeof(vc), "v#dc#u = %.3f m/s", c->capsize);
        e[n].kind = BIKE_LEGEND_DASH;
        e[n].col = BIKE_COL_GREY;
        e[n].label = vc;
        n++;
    }
    bike_plot_legend(0.78, 0.995, 0.47, 0.90, e, n);
    return BIKE_OK;
}

int bike_report_eig_plot(bike_out *out, const char *name,
                         const char *design_name, const bike_eig_table *t,
                         const bike_stable_set *set, double weave_speed,
                         double capsize_speed, bike_err *err)
{
    eig_ctx c;

    if (t->n < 2) {
        return bike_err_set(err, BIKE_EINVAL, "eigenvalue plot: < 2 speeds");
    }
    c.design = design_name;
    c.t = t;
    c.set = set;
    c.weave = weave_speed;
    c.capsize = capsize_speed;
    return bike_plot_save(out, name, BIKE_PLOT_WIDTH, BIKE_PLOT_HEIGHT, 1, 1,
                          BIKE_PLOT_ALL, draw_eig, &c, err);
}
