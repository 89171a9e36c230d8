/* report_geom.c: side-view drawings of designs to scale, and eigenvalue
 * real parts of several designs overlaid.
 *
 * Geometry follows Meijaard et al. 2007, Figure 1: x forward from the rear
 * contact point, z down (drawn as height -z).  The steer axis meets the
 * ground a trail c ahead of the front contact point and leans back by
 * lambda from the vertical.
 */
#include "bike_report.h"
#include "bike_numeric.h"

#include <math.h>
#include <plplot.h>
#include <stdio.h>
#include <string.h>

#define CIRCLE_N 73

static void circle(double cx, double cy, double r, int col)
{
    PLFLT x[CIRCLE_N], y[CIRCLE_N];
    size_t i;

    for (i = 0; i < CIRCLE_N; i++) {
        double a = 2.0 * BIKE_PI * (double)i /
                   (double)(CIRCLE_N - 1);
        x[i] = cx + r * cos(a);
        y[i] = cy + r * sin(a);
    }
    plcol0(col);
    plline(CIRCLE_N, x, y);
    plcol0(BIKE_COL_FG);
}

/* The usual mass-centre symbol: a circle with two opposite quadrants
 * filled. */
static void mass_centre(double cx, double cy, double r)
{
    int q;

    for (q = 0; q < 4; q++) {
        PLFLT x[20], y[20];
        size_t i, n = 0;
        x[n] = cx;
        y[n++] = cy;
        for (i = 0; i <= 16; i++) {
            double a = (BIKE_PI / 2.0) * ((double)q + (double)i / 16.0);
            x[n] = cx + r * cos(a);
            y[n++] = cy + r * sin(a);
        }
        plcol0((q % 2 == 0) ? BIKE_COL_FG : BIKE_COL_BG);
        plfill((PLINT)n, x, y);
    }
    circle(cx, cy, r, BIKE_COL_FG);
}

static void seg(double x0, double y0, double x1, double y1, int col,
                double width)
{
    PLFLT x[2] = {x0, x1}, y[2] = {y0, y1};

    plcol0(col);
    plwidth(width);
    plline(2, x, y);
    plwidth(1.0);
    plcol0(BIKE_COL_FG);
}

typedef struct geom_ctx {
    const char *title;
    const bike_design *d;
    size_t n;
    double xmin, xmax, ymin, ymax;
} geom_ctx;

static double top_height(const bike_params *p)
{
    double h = fmax(2.0 * p->rR, 2.0 * p->rF);

    h = fmax(h, -p->zB);
    h = fmax(h, -p->zH);
    return fmax(h, 0.3);
}

static void draw_one(const geom_ctx *c, const bike_design *d)
{
    const bike_params *p = &d->p;
    double sl = sin(p->lambda), cl = cos(p->lambda);
    double gx = p->w + p->c;          /* steer axis at the ground */
    double htop = top_height(p) + 0.05;
    double hlow = fmax(p->rF, 0.05) + 0.12; /* head tube bottom height */
    double s_low = hlow / cl, s_top = (htop) / cl;
    double h1x = gx - s_low * sl, h1y = hlow;  /* head tube bottom */
    double h2x = gx - s_top * sl, h2y = htop;  /* head tube top */
    double fx = p->w, fy = p->rF;           /* front hub */
    double t, footx, footy, xT, zT, r;
    double mr = 0.025 * (c->xmax - c->xmin) / 1.6;
    char buf[96];

    /* PLplot scales text with the subpage: keep it legible but small
     * enough for side-by-side panels. */
    double chr = (c->n > 1) ? 0.62 : 0.85;

    plschr(0.0, chr);
    plenv(c->xmin, c->xmax, c->ymin, c->ymax, 1, 0);
    pllab("x [m]", "height above ground [m]", d->name);
    /* Ground. */
    seg(c->xmin, 0.0, c->xmax, 0.0, BIKE_COL_GREY, 1.0);
    /* Wheels (a skate, radius 0, as a short blade). */
    if (p->rR > 0.0) {
        circle(0.0, p->rR, p->rR, BIKE_COL_FG);
    } else {
        seg(-0.06, 0.0, 0.06, 0.0, BIKE_COL_FG, 4.0);
    }
    if (p->rF > 0.0) {
        circle(p->w, p->rF, p->rF, BIKE_COL_FG);
    } else {
        seg(p->w - 0.06, 0.0, p->w + 0.06, 0.0, BIKE_COL_FG, 4.0);
    }
    /* Steer axis, dashed, from the ground to above the head tube. */
    {
        static const PLINT MARK[1] = {1200}, SPACE[1] = {1200};
        PLFLT ax[2] = {gx, gx - (s_top + 0.15) * sl};
        PLFLT ay[2] = {0.0, (s_top + 0.15) * cl};
        plcol0(BIKE_COL_GREY);
        plstyl(1, MARK, SPACE);
        plline(2, ax, ay);
        pllsty(1);
        plcol0(BIKE_COL_FG);
    }
    /* Rear frame: hub to head tube, bottom and top. */
    seg(0.0, p->rR, h1x, h1y, BIKE_COL_BLUE, 3.0);
    seg(0.0, p->rR, h2x, h2y, BIKE_COL_BLUE, 3.0);
    seg(h1x, h1y, h2x, h2y, BIKE_COL_BLUE, 3.0);
    /* Fork: hub to its foot on the steer axis (the offset), then up. */
    t = (fx - gx) * (-sl) + fy * cl; /* distance along the axis */
    footx = gx - t * sl;
    footy = t * cl;
    seg(fx, fy, footx, footy, BIKE_COL_VERMILLION, 3.0);
    seg(footx, footy, h2x, h2y, BIKE_COL_VERMILLION, 3.0);
    /* Trail: contact point to the axis' ground point. */
    seg(p->w, -0.03, gx, -0.03, BIKE_COL_GREEN, 3.0);
    plcol0(BIKE_COL_GREEN);
    plschr(0.0, 0.8 * chr);
    (void)snprintf(buf, sizeof(buf), "trail c = %.3f m", p->c);
    plptex(0.5 * (p->w + gx), -0.09, 1.0, 0.0, 0.5, buf);
    plcol0(BIKE_COL_FG);
    /* Mass centres with their masses. */
    {
        const double mx[4] = {0.0, p->xB, p->xH, p->w};
        const double my[4] = {p->rR, -p->zB, -p->zH, p->rF};
        const double mm[4] = {p->mR, p->mB, p->mH, p->mF};
        const char *const nm[4] = {"R", "B", "H", "F"};
        size_t i;
        for (i = 0; i < 4; i++) {
            if (mm[i] <= 0.0) {
                continue;
            }
            r = mr * (0.6 + 0.4 * cbrt(mm[i] / 85.0));
            mass_centre(mx[i], my[i], r);
            (void)snprintf(buf, sizeof(buf), "%s %.3g kg", nm[i], mm[i]);
            plptex(mx[i] + 1.5 * r, my[i] + 1.3 * r, 1.0, 0.0, 0.0, buf);
        }
    }
    bike_params_total_com(p, &xT, &zT);
    mass_centre(xT, -zT, 1.3 * mr);
    circle(xT, -zT, 1.7 * mr, BIKE_COL_VERMILLION);
    (void)snprintf(buf, sizeof(buf), "total %.4g kg", bike_params_total_mass(p));
    plcol0(BIKE_COL_VERMILLION);
    plptex(xT + 2.0 * mr, -zT - 3.2 * mr, 1.0, 0.0, 0.0, buf);
    plcol0(BIKE_COL_FG);
    (void)snprintf(buf, sizeof(buf),
                   "w = %.3f m, #gl = %.1f deg, r#dR#u = %.3f m, "
                   "r#dF#u = %.3f m",
                   p->w, p->lambda * 180.0 / BIKE_PI, p->rR,
                   p->rF);
    plmtex("t", -1.5, 0.02, 0.0, buf);
    plschr(0.0, BIKE_PLOT_CHR);
    (void)chr;
}

static int draw_geom(void *ctx)
{
    const geom_ctx *c = ctx;
    size_t i;

    for (i = 0; i < c->n; i++) {
        draw_one(c, &c->d[i]);
    }
    return BIKE_OK;
}

int bike_report_geometry(bike_out *out, const char *name, const char *title,
                         const bike_design *d, size_t n, bike_err *err)
{
    geom_ctx c;
    size_t i;

    if ((n == 0) || (n > 6)) {
        return bike_err_set(err, BIKE_EINVAL,
                            "geometry drawing: 1 to 6 designs");
    }
    c.title = title;
    c.d = d;
    c.n = n;
    c.xmin = -0.2;
    c.xmax = 1.0;
    c.ymin = -0.15;
    c.ymax = 0.5;
    for (i = 0; i < n; i++) {
        const bike_params *p = &d[i].p;
        c.xmin = fmin(c.xmin, fmin(-p->rR, p->xB) - 0.12);
        c.xmax = fmax(c.xmax, fmax(fmax(p->w + fmax(p->rF, p->c), p->xH),
                                   fmax(p->xB, 0.0)) + 0.55);
        c.ymax = fmax(c.ymax, top_height(p) + 0.30);
    }
    return bike_plot_save(out, name, (int)(760 * n), 500, (int)n, 1,
                          BIKE_PLOT_ALL, draw_geom, &c, err);
}

/* ---- overlaid eigenvalues ----------------------------------------------- */

typedef struct overlay_ctx {
    const char *title;
    const bike_eig_series *s;
    size_t n;
} overlay_ctx;

static int draw_overlay(void *ctx)
{
    const overlay_ctx *c = ctx;
    bike_legend_entry e[8];
    double xmin = HUGE_VAL, xmax = -HUGE_VAL, ylo = 0.0, yhi = 0.0, band;
    size_t i, j, k;

    for (i = 0; i < c->n; i++) {
        const bike_eig_table *t = &c->s[i].t;
        xmin = fmin(xmin, t->v[0]);
        xmax = fmax(xmax, t->v[t->n - 1]);
        for (j = 0; j < 4 * t->n; j++) {
            if (isfinite(t->re[j])) {
                ylo = fmin(ylo, t->re[j]);
                yhi = fmax(yhi, t->re[j]);
            }
        }
    }
    ylo = fmax(ylo, -BIKE_PLOT_CLIP_FACTOR * fmax(yhi, BIKE_PLOT_CLIP_MIN));
    /* Room on top for one bar per design showing its stable range. */
    band = 0.06 * (yhi - ylo + 1e-9);
    yhi += band * ((double)c->n + 1.0);
    ylo -= 0.5 * band;
    pladv(0);
    plvpor(0.10, 0.76, 0.12, 0.90);
    plwind(xmin, xmax, ylo, yhi);
    {
        PLFLT zx[2] = {xmin, xmax}, zy[2] = {0.0, 0.0};
        plcol0(BIKE_COL_GREY);
        plline(2, zx, zy);
    }
    for (i = 0; i < c->n; i++) {
        const bike_eig_table *t = &c->s[i].t;
        int col = bike_plot_series_color(i);
        double ybar = yhi - band * ((double)i + 0.8);
        plcol0(col);
        for (j = 0; j < t->n; j++) {
            for (k = 0; k < 4; k++) {
                PLFLT x = t->v[j], y = t->re[4 * j + k];
                plpoin(1, &x, &y, 1);
            }
        }
        for (k = 0; k < c->s[i].set.n; k++) {
            double a = fmax(c->s[i].set.iv[k].lo, xmin);
            double b = fmin(c->s[i].set.iv[k].hi, xmax);
            if (b > a) {
                seg(a, ybar, b, ybar, col, 6.0);
            }
        }
        if (i < 8) {
            e[i].kind = BIKE_LEGEND_DOT;
            e[i].col = col;
            e[i].label = c->s[i].label;
        }
    }
    plcol0(BIKE_COL_FG);
    plbox("bcnst", 0.0, 0, "bcnstv", 0.0, 0);
    pllab("speed v [m/s]", "Re(#gl) [1/s]", c->title);
    plschr(0.0, 0.7);
    plmtex("t", -1.2, 0.01, 0.0, "bars: self-stable speed range");
    plschr(0.0, BIKE_PLOT_CHR);
    bike_plot_legend(0.78, 0.99, 0.50, 0.90, e, (c->n < 8) ? c->n : 8);
    return BIKE_OK;
}

int bike_report_eig_overlay(bike_out *out, const char *name,
                            const char *title, const bike_eig_series *s,
                            size_t n, bike_err *err)
{
    overlay_ctx c;
    size_t i;

    if (n == 0) {
        return bike_err_set(err, BIKE_EINVAL, "overlay plot: no designs");
    }
    for (i = 0; i < n; i++) {
        if (s[i].t.n < 2) {
            return bike_err_set(err, BIKE_EINVAL,
                                "overlay plot: < 2 speeds");
        }
    }
    c.title = title;
    c.s = s;
    c.n = n;
    return bike_plot_save(out, name, BIKE_PLOT_WIDTH, BIKE_PLOT_HEIGHT, 1, 1,
                          BIKE_PLOT_ALL, draw_overlay, &c, err);
}
