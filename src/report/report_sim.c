/* report_sim.c: simulation.csv and the five-panel time-response figure of
 * `bikedesign sim` (the seed lab's state and output plots).
 *
 * Clipping: PLplot clips every line to the viewport, so an angle axis
 * limited with plwind to +/-90 deg shows the curve leaving the panel
 * instead of rescaling the axis to the blown-up values.
 */
#include "bike_report_sim.h"
#include "bike_text.h"
#include "bike_report.h"
#include "bike_numeric.h"

#include <math.h>
#include <plplot.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

static const double RAD2DEG = 180.0 / BIKE_PI;

/* Row i of simulation.csv. */
static int sim_row(bike_out_line *l, size_t i, void *ctx)
{
    const bike_sim_result *r = ctx;
    const double *x = &r->x[4 * i], *u = &r->u[2 * i];
    const double *y = &r->y[r->nout * i];
    double v[32] = {r->t[i], x[0], x[1], x[2], x[3], u[1], u[0]};
    size_t k, j, m;

    for (k = 0; k < 7; k++) {
        v[k] = bike_text_nz(v[k]);
    }
    bike_out_line_nums(l, v, 7, 0);
    /* The outputs 32 at a time through v. */
    for (k = 0; k < r->nout; k += m) {
        m = (r->nout - k < 32) ? r->nout - k : 32;
        for (j = 0; j < m; j++) {
            v[j] = bike_text_nz(y[k + j]);
        }
        bike_out_line_nums(l, v, m, 1);
    }
    bike_out_line_str(l, "\n");
    return 0;
}

int bike_report_sim_csv_start(bike_out *out, const char *name,
                              const bike_sim_result *r,
                              bike_out_table **table, bike_err *err)
{
    /* One header row (DESIGN.md); SI units: s, rad, rad/s, N m; then the
     * system's extra outputs by name (none for the linear model). */
    static const char base[] = "t,phi,delta,phi_dot,delta_dot,T_delta,T_phi";
    size_t k, len = sizeof(base) + 1;
    char *header;
    int st;

    *table = NULL;
    for (k = 0; k < r->nout; k++) {
        len += strlen(r->out_names[k]) + 1;
    }
    header = malloc(len);
    if (header == NULL) {
        return bike_err_set(err, BIKE_ENOMEM, "%s: out of memory", name);
    }
    memcpy(header, base, sizeof(base));
    for (k = 0; k < r->nout; k++) {
        strcat(header, ",");
        strcat(header, r->out_names[k]);
    }
    strcat(header, "\n");
    st = bike_out_rows_start(out, name, header, r->n, sim_row, (void *)r, 0,
                             table, err);
    free(header);
    return st;
}

int bike_report_sim_csv(bike_out *out, const char *name,
                        const bike_sim_result *r, bike_err *err)
{
    bike_out_table *t;
    int st = bike_report_sim_csv_start(out, name, r, &t, err);

    return (st == BIKE_OK) ? bike_out_rows_finish(t, err) : st;
}

/* Panels top to bottom: name and symbol (right of the panel, in the
 * curve's colour, as its legend), axis unit, colour; the last one only
 * with a forward speed output (the nonlinear model) or, in its place
 * (P_LEAN), the rider's lean (the leaning-rider model). */
enum { NPANEL = 6, P_TORQUE = 4, P_SPEED = 5, P_LEAN = 6 };

static const char *const PANEL_NAME[NPANEL + 1] = {
    "roll angle", "steer angle", "roll rate", "steer rate", "steer torque",
    "forward speed", "rider lean"};
static const char *const PANEL_SYM[NPANEL + 1] = {
    "#gf", "#gd", "d#gf/dt", "d#gd/dt", "T#d#gd#u", "v", "q#d9#u"};
static const char *const PANEL_UNIT[NPANEL + 1] = {
    "[deg]", "[deg]", "[deg/s]", "[deg/s]", "[N m]", "[m/s]", "[deg]"};
static const int PANEL_COL[NPANEL + 1] = {
    BIKE_COL_BLUE,  BIKE_COL_VERMILLION, BIKE_COL_BLUE,  BIKE_COL_VERMILLION,
    BIKE_COL_GREEN, BIKE_COL_PURPLE,     BIKE_COL_PURPLE};
/* The figure is this much taller with the sixth panel. */
static const double SPEED_HEIGHT = 1.2;

/* Layout of the page (normalized subpage coordinates) and text sizes. */
static const double VP_LEFT = 0.095, VP_MARGIN = 0.012;
static const double VP_BOTTOM = 0.095, VP_TOP = 0.900, VP_GAP = 0.016;
static const double CHR_TITLE = 1.15, CHR_LABEL = 1.0, CHR_TICK = 0.85;
static const double CHR_NAME = 0.95, CHR_NOTE = 0.8;

typedef struct sim_ctx {
    const bike_sim_plot_info *info;
    const bike_sim_result *r;
    double *y[NPANEL]; /* panel values in plot units [r->n] */
    int npanel;        /* 5, or 6 with the forward speed or the lean */
    long speed_col;    /* output column of the forward speed, -1 none */
    long lean_col;     /* output column of the rider's lean, -1 none */
    double *tt;        /* time [r->n] */
    size_t nview;      /* rows before the angles pass the clip (all if none) */
    int clipped;       /* some angle passes the clip */
    double right;      /* right edge of the panels, from the names' width */
    double lo[NPANEL], hi[NPANEL]; /* each panel's axis range and note, */
    char note[NPANEL][128];        /* panel_note's, found once for both
                                      formats (a pass over the rows) */
} sim_ctx;

static double value(const sim_ctx *c, size_t i, int p)
{
    const bike_sim_result *r = c->r;

    if (p < 4) {
        return r->x[4 * i + (size_t)p] * RAD2DEG;
    }
    if (p == P_SPEED) {
        return (c->speed_col >= 0)
                   ? r->y[r->nout * i + (size_t)c->speed_col]
                   : r->y[r->nout * i + (size_t)c->lean_col] * RAD2DEG;
    }
    return r->u[2 * i + 1];
}

/* What panel p shows: P_LEAN for the sixth panel of a leaning rider. */
static int kind(const sim_ctx *c, int p)
{
    return ((p == P_SPEED) && (c->speed_col < 0)) ? P_LEAN : p;
}

/* The output column named name, or -1. */
static long out_column(const bike_sim_result *r, const char *name)
{
    size_t k;

    for (k = 0; k < r->nout; k++) {
        if ((r->out_names != NULL) && (strcmp(r->out_names[k], name) == 0)) {
            return (long)k;
        }
    }
    return -1;
}

/* Axis range [lo, hi] of rows [0, n) of y, padded, 0 included unless
 * with_zero is 0 (a speed near 4.6 m/s). */
static void range_z(const double *y, size_t n, int with_zero, double *lo,
                    double *hi)
{
    double a = with_zero ? 0.0 : HUGE_VAL, b = with_zero ? 0.0 : -HUGE_VAL;
    double pad;
    size_t i;

    for (i = 0; i < n; i++) {
        if (isfinite(y[i])) {
            a = fmin(a, y[i]);
            b = fmax(b, y[i]);
        }
    }
    if (!(a <= b)) {
        a = b = 0.0;
    }
    if (b - a < 1e-9 * fmax(1.0, fmax(fabs(a), fabs(b)))) {
        a -= 1.0;
        b += 1.0;
    }
    pad = 0.08 * (b - a);
    *lo = a - pad;
    *hi = b + pad;
}

static void range(const double *y, size_t n, double *lo, double *hi)
{
    range_z(y, n, 1, lo, hi);
}

/* Whether some finite y[i], i < n, lies outside [lo, hi]. */
static int outside(const double *y, size_t n, double lo, double hi)
{
    size_t i;

    for (i = 0; i < n; i++) {
        if (isfinite(y[i]) && ((y[i] < lo) || (y[i] > hi))) {
            return 1;
        }
    }
    return 0;
}

static void hline(double x0, double x1, double y, int col, int style)
{
    PLFLT xs[2], ys[2];

    xs[0] = x0;
    xs[1] = x1;
    ys[0] = y;
    ys[1] = y;
    plcol0(col);
    pllsty(style);
    bike_plot_polyline(xs, ys, 2);
    pllsty(1);
    plcol0(BIKE_COL_FG);
}

static void vline(double x, double y0, double y1, int col, int style)
{
    PLFLT xs[2], ys[2];

    xs[0] = x;
    xs[1] = x;
    ys[0] = y0;
    ys[1] = y1;
    plcol0(col);
    pllsty(style);
    bike_plot_polyline(xs, ys, 2);
    pllsty(1);
    plcol0(BIKE_COL_FG);
}

/* The end of the time axis: the duration asked for, or where a run that
 * ended early (an end, a failure) has its last row. */
static double time_max(const sim_ctx *c)
{
    const bike_sim_result *r = c->r;

    if ((r->ended || r->failed) && (r->n >= 2) && (r->t[r->n - 1] > 0.0)) {
        return r->t[r->n - 1];
    }
    return (c->info->duration > 0.0) ? c->info->duration : r->t[r->n - 1];
}

/* The note of panel p into note (empty if none) and its axis range. */
static void panel_note(const sim_ctx *c, int p, char *note, size_t cap,
                       double *plo, double *phi)
{
    const bike_sim_plot_info *info = c->info;
    const bike_sim_result *r = c->r;
    double lim = info->torque_limit, lo, hi;
    int has_lim = (p == P_TORQUE) && (lim > 0.0) && isfinite(lim);

    note[0] = '\0';
    if (kind(c, p) == P_SPEED) {
        /* The speed's own range (it changes little), not from 0. */
        range_z(c->y[p], r->n, 0, &lo, &hi);
        if (hi - lo < 0.02 * fmax(1.0, fabs(hi))) {
            double mid = 0.5 * (lo + hi), half = 0.01 * fmax(1.0, fabs(hi));
            lo = mid - half;
            hi = mid + half;
        }
    } else if ((p < 2) && info->unstable && (c->speed_col < 0)) {
        range(c->y[p], r->n, &lo, &hi);
        if ((hi > BIKE_REPORT_SIM_CLIP_DEG) ||
            (lo < -BIKE_REPORT_SIM_CLIP_DEG)) {
            lo = -BIKE_REPORT_SIM_CLIP_DEG;
            hi = BIKE_REPORT_SIM_CLIP_DEG;
            (void)snprintf(note, cap, "grows beyond ±%g°",
                           BIKE_REPORT_SIM_CLIP_DEG);
        }
    } else {
        /* Rates and torque of a clipped run: the part before the clip. */
        range(c->y[p], c->clipped ? c->nview : r->n, &lo, &hi);
        if (c->clipped && outside(c->y[p], r->n, lo, hi)) {
            (void)snprintf(note, cap, "grows off the axis");
        }
    }
    if (has_lim) {
        lo = fmin(lo, -1.15 * lim);
        hi = fmax(hi, 1.15 * lim);
        (void)snprintf(note, cap, "- - limit ±%g N m", lim);
    }
    *plo = lo;
    *phi = hi;
}

/* How far left of a panel its unit goes [character heights of the tick
 * labels, the size it is written in]: beyond its widest tick label ("%g"
 * of the ticks, as PLplot writes them with plsyax(4, 0)), at least the
 * usual 4.4.  Called with the tick size set. */
static double unit_offset(double lo, double hi, double step)
{
    double wmax = 0.0, k, k1 = floor(hi / step + 1e-9);
    PLFLT def, ht;
    char lab[32];

    plgchr(&def, &ht);
    for (k = ceil(lo / step - 1e-9); k <= k1; k += 1.0) {
        double v = k * step;
        (void)snprintf(lab, sizeof(lab), "%g", (fabs(v) < 1e-9 * step)
                                                   ? 0.0
                                                   : v);
        wmax = fmax(wmax, bike_plot_text_mm(lab));
    }
    return fmax(4.4, wmax / ht + 2.2);
}

static void panel(const sim_ctx *c, int p)
{
    const bike_sim_plot_info *info = c->info;
    const bike_sim_result *r = c->r;
    int np = c->npanel;
    double h = (VP_TOP - VP_BOTTOM - (np - 1) * VP_GAP) / np;
    double top = VP_TOP - p * (h + VP_GAP), lo, hi, ytick;
    double tmax = time_max(c);
    double lim = info->torque_limit;
    int has_lim = (p == P_TORQUE) && (lim > 0.0) && isfinite(lim);
    double t_end = r->failed ? r->fail_time
                             : (r->ended ? r->end_time : nan(""));
    const char *note;

    plvpor(VP_LEFT, c->right, top - h, top);
    lo = c->lo[p];
    hi = c->hi[p];
    note = c->note[p];
    ytick = bike_plot_tick_step_in(lo, hi);
    plwind(0.0, tmax, lo, hi);
    plcol0(BIKE_COL_LIGHTGREY);
    plbox("g", 0.0, 0, "g", ytick, 0);
    hline(0.0, tmax, 0.0, BIKE_COL_GREY, 1);
    if (has_lim) {
        hline(0.0, tmax, lim, BIKE_COL_GREY, 2);
        hline(0.0, tmax, -lim, BIKE_COL_GREY, 2);
    }
    if (isfinite(t_end) && (t_end < tmax)) {
        vline(t_end, lo, hi, BIKE_COL_VERMILLION, 2);
    }
    plcol0(PANEL_COL[kind(c, p)]);
    plwidth(2.0);
    if (r->n >= 2) {
        (void)bike_plot_line(c->tt, c->y[p], r->n);
    } else {
        bike_plot_symbol(c->tt[0], c->y[p][0], 17, 0.8);
    }
    plwidth(1.0);
    plcol0(BIKE_COL_FG);
    plschr(0.0, CHR_TICK);
    plsyax(4, 0); /* wider numbers get a common exponent */
    plbox((p == np - 1) ? "bcnst" : "bcst", 0.0, 0, "bcnstv", ytick, 0);
    plmtex("l", unit_offset(lo, hi, ytick), 0.5, 0.5,
           PANEL_UNIT[kind(c, p)]);
    /* The panel's name and symbol right of it, in the curve's colour. */
    plschr(0.0, CHR_NAME);
    plcol0(PANEL_COL[kind(c, p)]);
    plmtex("rv", 1.0, 0.70, 0.0, PANEL_NAME[kind(c, p)]);
    plmtex("rv", 1.0, 0.38, 0.0, PANEL_SYM[kind(c, p)]);
    plschr(0.0, CHR_NOTE);
    plcol0(BIKE_COL_GREY);
    if (note[0] != '\0') {
        plmtex("rv", 1.2, 0.08, 0.0, note);
    }
    plcol0(BIKE_COL_FG);
    plschr(0.0, BIKE_PLOT_CHR);
}

static int draw_sim(void *ctx)
{
    sim_ctx *c = ctx; /* c->right is set here */
    const bike_sim_plot_info *info = c->info;
    char title[384];
    int p;

    pladv(0);
    plvpor(0.0, 1.0, 0.0, 1.0);
    {
        /* The names and notes right of the panels set their width. */
        double need = 0.0;
        for (p = 0; p < c->npanel; p++) {
            plschr(0.0, CHR_NAME);
            need = fmax(need, bike_plot_text_width(PANEL_NAME[kind(c, p)]));
            need = fmax(need, bike_plot_text_width(PANEL_SYM[kind(c, p)]));
            plschr(0.0, CHR_NOTE);
            need = fmax(need, 1.2 * bike_plot_text_width("M") +
                                  bike_plot_text_width(c->note[p]));
        }

        plschr(0.0, BIKE_PLOT_CHR);
        c->right = 1.0 - VP_MARGIN - 0.015 - need;
    }
    for (p = 0; p < c->npanel; p++) {
        panel(c, p);
    }
    if (snprintf(title, sizeof(title), "Time response: %s%s, v = %.4g m/s",
                 info->design, (c->lean_col >= 0) ? " (leaning rider)" : "",
                 info->speed) >= (int)sizeof(title)) {
        title[sizeof(title) - 1] = '\0';
    }
    plvpor(VP_LEFT, c->right, VP_BOTTOM, VP_TOP);
    plwind(0.0, 1.0, 0.0, 1.0);
    plschr(0.0, CHR_TITLE);
    plmtex("t", 2.5, 0.5, 0.5, title); /* clear of the law line */
    plschr(0.0, CHR_NAME);
    if ((c->r->failed && isfinite(c->r->fail_time)) ||
        (c->r->ended && isfinite(c->r->end_time))) {
        /* The law line says where a run stopped (the dashed line). */
        char law[512];
        double t_end = c->r->failed ? c->r->fail_time : c->r->end_time;
        const char *where = (t_end < time_max(c)) ? "dashed"
                                                  : "the axis ends there";
        if (c->r->failed) {
            (void)snprintf(law, sizeof(law),
                           "%s; the run stopped at t = %.3f s (%s)",
                           info->control, t_end, where);
        } else {
            (void)snprintf(law, sizeof(law), "%s; %s at t = %.3f s (%s)",
                           info->control,
                           (info->end_note != NULL) ? info->end_note
                                                    : "the run ended",
                           t_end, where);
        }
        plmtex("t", 0.75, 0.5, 0.5, law);
    } else {
        plmtex("t", 0.75, 0.5, 0.5, info->control);
    }
    plschr(0.0, CHR_LABEL);
    plmtex("b", 2.7, 0.5, 0.5, "time t [s]");
    plschr(0.0, BIKE_PLOT_CHR);
    return BIKE_OK;
}

int bike_report_sim_plot(bike_out *out, const char *name,
                         const bike_sim_plot_info *info,
                         const bike_sim_result *r, bike_err *err)
{
    sim_ctx c;
    size_t i;
    int p, st;

    if (r->n < 1) {
        return bike_err_set(err, BIKE_EINVAL, "%s: no rows to plot", name);
    }
    memset(&c, 0, sizeof(c));
    c.info = info;
    c.r = r;
    c.speed_col = out_column(r, "forward_speed");
    c.lean_col = (c.speed_col >= 0) ? -1 : out_column(r, "lean");
    c.npanel = ((c.speed_col >= 0) || (c.lean_col >= 0)) ? NPANEL
                                                         : NPANEL - 1;
    c.tt = malloc(r->n * sizeof(double));
    st = (c.tt == NULL) ? BIKE_ENOMEM : BIKE_OK;
    for (p = 0; p < c.npanel; p++) {
        c.y[p] = malloc(r->n * sizeof(double));
        if (c.y[p] == NULL) {
            st = BIKE_ENOMEM;
        }
    }
    if (st != BIKE_OK) {
        st = bike_err_set(err, st, "%s: out of memory", name);
        goto done;
    }
    c.nview = r->n;
    for (i = 0; i < r->n; i++) {
        c.tt[i] = r->t[i];
        for (p = 0; p < c.npanel; p++) {
            c.y[p][i] = value(&c, i, p);
        }
        /* The linear model's angles far outside its range are clipped;
         * the nonlinear bicycle's are what they are (a handlebar turned
         * through 200 deg). */
        if (info->unstable && !c.clipped && (c.speed_col < 0) &&
            ((fabs(c.y[0][i]) > BIKE_REPORT_SIM_CLIP_DEG) ||
             (fabs(c.y[1][i]) > BIKE_REPORT_SIM_CLIP_DEG))) {
            c.clipped = 1;
            c.nview = i + 1;
        }
    }
    for (p = 0; p < c.npanel; p++) {
        panel_note(&c, p, c.note[p], sizeof(c.note[p]), &c.lo[p], &c.hi[p]);
    }
    st = bike_plot_save(out, name, BIKE_PLOT_WIDTH,
                        (c.npanel == NPANEL)
                            ? (int)(SPEED_HEIGHT * BIKE_PLOT_HEIGHT)
                            : BIKE_PLOT_HEIGHT,
                        1, 1, draw_sim, &c, err);
done:
    free(c.tt);
    for (p = 0; p < NPANEL; p++) {
        free(c.y[p]);
    }
    return st;
}
