/* report_study.c: the files of `bikedesign study` (see
 * bike_report_study.h): CSV tables, the sweep, map and front figures, the
 * front's designs, report.md and summary.json. */
#include "bike_report_study.h"

#include "bike_numeric.h"
#include "bike_params.h"
#include "bike_quant.h"
#include "bike_report.h"
#include "bike_text.h"

#include <math.h>
#include <plplot.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

static const double RAD2DEG = 180.0 / BIKE_PI;

/* Designs drawn along a front (bike_report_geometry_overlay draws at
 * most 6; 4 keep the overlay readable). */
#define FRONT_DRAWN 4

const char *bike_report_study_status(int status)
{
    switch (status) {
    case BIKE_STUDY_STABLE:
        return "stable";
    case BIKE_STUDY_NONE:
        return "none";
    case BIKE_STUDY_UNREAL:
        return "unrealizable";
    default:
        return "failed";
    }
}

/* ---- variables as shown ---------------------------------------------------- */

/* How a variable is shown: angles in degrees, everything else in SI. */
typedef struct shown {
    double scale;      /* shown = scale * SI */
    char unit[16];     /* "" for a quantity without a unit */
    char after[24];    /* after a number in prose: " deg", "" */
    char bracket[24];  /* in a heading: " [deg]", "" */
    char label[160];   /* for a PLplot axis ("#gl" for lambda) */
    char text[160];    /* for documents */
} shown;

/* s's unit, after and bracket from unit (bike_text_unit: nothing for a
 * quantity without one). */
static void shown_units(shown *s, const char *unit)
{
    char u[sizeof(s->unit)];

    (void)snprintf(u, sizeof(u), "%s", bike_text_unit(unit));
    (void)snprintf(s->unit, sizeof(s->unit), "%s", u);
    (void)bike_text_unit_after(s->after, sizeof(s->after), u);
    (void)bike_text_unit_bracket(s->bracket, sizeof(s->bracket), u);
}

static void var_shown(const bike_search_var *v, shown *s)
{
    const char *meaning = "";

    s->scale = 1.0;
    (void)snprintf(s->unit, sizeof(s->unit), "%s", bike_search_var_unit(v));
    if (v->param >= 0) {
        const bike_param_info *T = bike_params_table();
        meaning = T[v->param].description;
        if (T[v->param].kind == BIKE_KIND_ANGLE) {
            s->scale = RAD2DEG;
            (void)snprintf(s->unit, sizeof(s->unit), "deg");
        }
    } else if (v->quant >= 0) {
        meaning = bike_quant_table()[v->quant].meaning;
        if (strcmp(s->unit, "rad") == 0) {
            s->scale = RAD2DEG;
            (void)snprintf(s->unit, sizeof(s->unit), "deg");
        }
    }
    shown_units(s, s->unit);
    (void)snprintf(s->label, sizeof(s->label), "%s: %s%s",
                   (strcmp(v->name, "lambda") == 0) ? "#gl" : v->name,
                   meaning, s->bracket);
    (void)snprintf(s->text, sizeof(s->text), "%s (%s)", v->name, meaning);
}

/* A front's goal as shown. */
static void goal_shown(const bike_study_front *f, shown *s)
{
    if (f->kind == BIKE_GOAL_VARIABLE) {
        var_shown(&f->search.cfg.var[f->var], s);
        return;
    }
    s->scale = 1.0;
    shown_units(s, f->param->unit);
    (void)snprintf(s->label, sizeof(s->label), "%s%s", f->goal, s->bracket);
    (void)snprintf(s->text, sizeof(s->text), "%s", f->goal);
}

/* The x of a front point on its figure: the achieved value, else the
 * level. */
static double front_x(const bike_study_fpoint *pt)
{
    return isfinite(pt->achieved) ? pt->achieved : pt->level;
}

/* The stability margin of a front's searches [1/s]: the search's sigma,
 * or each point's level when the front holds the margin itself (0: none).
 * With a margin, a winner's lowest stable speed (ev.lowest) is the end of
 * its margin set (every mode decays at least as e^(-sigma t)), and its
 * self-stable speeds (set) are the plain set, which starts lower. */
static double front_margin(const bike_study_front *f,
                           const bike_study_fpoint *pt)
{
    if ((f->kind != BIKE_GOAL_VARIABLE) && (strcmp(f->goal, "sigma") == 0)) {
        return pt->level;
    }
    return f->search.cfg.sigma;
}

static int front_any_margin(const bike_study_front *f,
                            const bike_study_fpoint *pt)
{
    size_t i;

    for (i = 0; i < f->points; i++) {
        if (front_margin(f, &pt[i]) > 0.0) {
            return 1;
        }
    }
    return 0;
}

/* ---- CSV ---------------------------------------------------------------- */

static void csv_num(FILE *f, double x)
{
    if (isfinite(x)) {
        fprintf(f, ",%.17g", x);
    } else if (isinf(x)) {
        fprintf(f, ",%s", (x > 0.0) ? "inf" : "-inf");
    } else {
        fprintf(f, ",");
    }
}

static int sweep_csv(bike_out *out, const bike_study_file *sf, size_t k,
                     const bike_study_result *r, bike_err *err)
{
    const bike_study_sweep *w = &sf->sweep[k];
    char name[96];
    FILE *f;
    size_t i, j;

    (void)snprintf(name, sizeof(name), "sweep_%s.csv", w->name);
    f = bike_out_fopen(out, name, err);
    if (f == NULL) {
        return BIKE_EIO;
    }
    fprintf(f, "%s,status,intervals,weave_speed,capsize_speed,"
               "lowest_stable_speed",
            w->x.var.name);
    for (j = 1; j <= BIKE_EXACT_MAX_INTERVALS; j++) {
        fprintf(f, ",lo%zu,hi%zu", j, j);
    }
    fprintf(f, "\n");
    for (i = 0; i < w->x.points; i++) {
        const bike_study_set *s = &r->sweep[k][i];
        bike_stable_set full;
        bike_study_set_full(s, &full);
        fprintf(f, "%.17g,%s,%zu", bike_io_study_grid_value(&w->x, i),
                bike_report_study_status(s->status), s->n);
        csv_num(f, bike_eig_weave_speed(&full));
        csv_num(f, bike_eig_capsize_speed(&full));
        csv_num(f, bike_eig_lowest_stable(&full));
        for (j = 0; j < BIKE_EXACT_MAX_INTERVALS; j++) {
            csv_num(f, (j < s->n) ? s->iv[j].lo : nan(""));
            csv_num(f, (j < s->n) ? s->iv[j].hi : nan(""));
        }
        fprintf(f, "\n");
    }
    return bike_out_fclose(out, f, name, err);
}

static int map_csv(bike_out *out, const bike_study_file *sf, size_t k,
                   const bike_study_result *r, bike_err *err)
{
    const bike_study_map *m = &sf->map[k];
    char name[96];
    FILE *f;
    size_t i, j;

    (void)snprintf(name, sizeof(name), "map_%s.csv", m->name);
    f = bike_out_fopen(out, name, err);
    if (f == NULL) {
        return BIKE_EIO;
    }
    fprintf(f, "%s,%s,status,lowest_stable_speed,upper,weave_speed,"
               "capsize_speed\n",
            m->x.var.name, m->y.var.name);
    for (j = 0; j < m->y.points; j++) {
        for (i = 0; i < m->x.points; i++) {
            const bike_study_cell *c = &r->map[k][j * m->x.points + i];
            fprintf(f, "%.17g,%.17g,%s", bike_io_study_grid_value(&m->x, i),
                    bike_io_study_grid_value(&m->y, j),
                    bike_report_study_status(c->status));
            csv_num(f, c->lowest);
            csv_num(f, c->upper);
            csv_num(f, c->weave);
            csv_num(f, c->capsize);
            fprintf(f, "\n");
        }
    }
    return bike_out_fclose(out, f, name, err);
}

static int front_csv(bike_out *out, const bike_study_file *sf, size_t k,
                     const bike_study_result *r, bike_err *err)
{
    const bike_study_front *fr = &sf->front[k];
    const bike_search_config *c = &fr->search.cfg;
    char name[96], file[128];
    FILE *f;
    size_t i, j;

    (void)snprintf(name, sizeof(name), "front_%s.csv", fr->name);
    f = bike_out_fopen(out, name, err);
    if (f == NULL) {
        return BIKE_EIO;
    }
    fprintf(f, "point,level,achieved,status,feasible,pareto,"
               "lowest_stable_speed,upper,evaluations,design");
    for (j = 0; j < c->nvars; j++) {
        fprintf(f, ",%s", c->var[j].name);
    }
    fprintf(f, "\n");
    for (i = 0; i < fr->points; i++) {
        const bike_study_fpoint *pt = &r->front[k][i];
        bike_study_front_file(fr, i, file, sizeof(file));
        fprintf(f, "%zu", i);
        csv_num(f, pt->level);
        csv_num(f, pt->achieved);
        fprintf(f, ",%s,%d,%d", (pt->status == BIKE_OK) ? "ok" : "failed",
                pt->feasible, pt->pareto);
        csv_num(f, pt->ev.lowest);
        csv_num(f, pt->ev.upper);
        fprintf(f, ",%zu,%s", pt->evaluations,
                (pt->status == BIKE_OK) ? file : "");
        for (j = 0; j < c->nvars; j++) {
            csv_num(f, (pt->status == BIKE_OK) ? pt->x[j] : nan(""));
        }
        fprintf(f, "\n");
    }
    return bike_out_fclose(out, f, name, err);
}

/* ---- the sweep figure ----------------------------------------------------- */

typedef struct sweep_ctx {
    const bike_study_sweep *w;
    const bike_study_set *s;     /* [points] */
    const bike_study_set *base;  /* the base design's set */
    double base_x;               /* its value of the variable [SI] */
    const char *base_name;
    char title[256];
    double *x, *y;               /* [points] scratch */
} sweep_ctx;

static void quad(double x0, double lo0, double hi0, double x1, double lo1,
                 double hi1, double vmax)
{
    PLFLT fx[4] = {x0, x1, x1, x0};
    PLFLT fy[4] = {fmin(lo0, vmax), fmin(lo1, vmax), fmin(hi1, vmax),
                   fmin(hi0, vmax)};

    bike_plot_fill(fx, fy, 4);
}

static int overlap(const bike_interval *a, const bike_interval *b)
{
    return (a->lo <= b->hi) && (b->lo <= a->hi);
}

/* The stable speeds as a band: neighbouring intervals that overlap are
 * joined by a quadrilateral, an interval without a neighbour ends half
 * a step away. */
static void sweep_band(const sweep_ctx *c, double vmax)
{
    size_t n = c->w->x.points, i, a, b;

    plcol0(BIKE_COL_SHADE);
    for (i = 0; i + 1 < n; i++) {
        const bike_study_set *s0 = &c->s[i], *s1 = &c->s[i + 1];
        double x0 = c->x[i], x1 = c->x[i + 1], xm = 0.5 * (x0 + x1);
        for (a = 0; a < s0->n; a++) {
            int met = 0;
            for (b = 0; b < s1->n; b++) {
                if (overlap(&s0->iv[a], &s1->iv[b])) {
                    quad(x0, s0->iv[a].lo, s0->iv[a].hi, x1, s1->iv[b].lo,
                         s1->iv[b].hi, vmax);
                    met = 1;
                }
            }
            if (!met) {
                quad(x0, s0->iv[a].lo, s0->iv[a].hi, xm, s0->iv[a].lo,
                     s0->iv[a].hi, vmax);
            }
        }
        for (b = 0; b < s1->n; b++) {
            int met = 0;
            for (a = 0; a < s0->n; a++) {
                met = met || overlap(&s0->iv[a], &s1->iv[b]);
            }
            if (!met) {
                quad(xm, s1->iv[b].lo, s1->iv[b].hi, x1, s1->iv[b].lo,
                     s1->iv[b].hi, vmax);
            }
        }
    }
}

static int draw_sweep(void *ctx)
{
    sweep_ctx *c = ctx;
    const bike_study_sweep *w = c->w;
    bike_legend_entry e[6];
    char lab_base[160], lab_unreal[96];
    double vmax = w->vmax, xlo, xhi, lx0;
    size_t n = w->x.points, i, ne = 0, nunreal = 0;
    shown sh;
    bike_stable_set full;

    var_shown(&w->x.var, &sh);
    for (i = 0; i < n; i++) {
        c->x[i] = sh.scale * bike_io_study_grid_value(&w->x, i);
    }
    xlo = c->x[0];
    xhi = c->x[n - 1];
    for (i = 0; i < n; i++) {
        nunreal += (size_t)(c->s[i].status == BIKE_STUDY_UNREAL);
    }
    e[ne++] = (bike_legend_entry){BIKE_LEGEND_BOX, BIKE_COL_SHADE,
                                  "self-stable speeds"};
    e[ne++] = (bike_legend_entry){BIKE_LEGEND_LINE, BIKE_COL_BLUE,
                                  "weave speed (lower end)"};
    e[ne++] = (bike_legend_entry){BIKE_LEGEND_LINE, BIKE_COL_VERMILLION,
                                  "capsize speed (upper end)"};
    if (isfinite(c->base_x)) {
        (void)snprintf(lab_base, sizeof(lab_base), "base: %.40s, %s = %.4g",
                       c->base_name,
                       (strcmp(w->x.var.name, "lambda") == 0) ? "#gl"
                                                              : w->x.var.name,
                       sh.scale * c->base_x);
        e[ne++] = (bike_legend_entry){BIKE_LEGEND_DOTTED, BIKE_COL_FG,
                                      lab_base};
    }
    if (nunreal > 0) {
        (void)snprintf(lab_unreal, sizeof(lab_unreal),
                       "not realizable (%zu points)", nunreal);
        e[ne++] = (bike_legend_entry){BIKE_LEGEND_HATCH, BIKE_COL_GREY,
                                      lab_unreal};
    }
    pladv(0);
    lx0 = 0.99 - bike_plot_legend_width(e, ne);
    plvpor(0.08, fmax(0.5, lx0 - 0.025), 0.12, 0.92);
    plwind(xlo, xhi, 0.0, vmax);
    /* Designs that cannot exist: a hatched column each. */
    for (i = 0; i < n; i++) {
        if (c->s[i].status == BIKE_STUDY_UNREAL) {
            double h = 0.5 * (xhi - xlo) / (double)(n - 1);
            PLFLT fx[4] = {c->x[i] - h, c->x[i] + h, c->x[i] + h,
                           c->x[i] - h};
            PLFLT fy[4] = {0.0, 0.0, vmax, vmax};
            plcol0(BIKE_COL_GREY);
            plpsty(BIKE_PLOT_HATCH);
            bike_plot_fill(fx, fy, 4);
            plpsty(0);
        }
    }
    sweep_band(c, vmax);
    plcol0(BIKE_COL_LIGHTGREY);
    plbox("g", 0.0, 0, "g", 0.0, 0);
    plwidth(2.5);
    for (i = 0; i < n; i++) {
        bike_study_set_full(&c->s[i], &full);
        c->y[i] = bike_eig_weave_speed(&full);
    }
    plcol0(BIKE_COL_BLUE);
    bike_plot_line(c->x, c->y, n);
    for (i = 0; i < n; i++) {
        bike_study_set_full(&c->s[i], &full);
        c->y[i] = bike_eig_capsize_speed(&full);
    }
    plcol0(BIKE_COL_VERMILLION);
    bike_plot_line(c->x, c->y, n);
    plwidth(1.0);
    /* The base design: its value dotted, its speeds circled. */
    if (isfinite(c->base_x)) {
        static const PLINT MARK[1] = {300}, SPACE[1] = {900};
        PLFLT lx[2] = {sh.scale * c->base_x, sh.scale * c->base_x};
        PLFLT ly[2] = {0.0, vmax};
        plcol0(BIKE_COL_FG);
        plwidth(2.0);
        plstyl(1, MARK, SPACE);
        bike_plot_polyline(lx, ly, 2);
        pllsty(1);
        plwidth(1.5);
        bike_study_set_full(c->base, &full);
        if (bike_eig_weave_speed(&full) <= vmax) {
            bike_plot_marker(lx[0], bike_eig_weave_speed(&full),
                             BIKE_MARK_RING, 1.6);
        }
        if (bike_eig_capsize_speed(&full) <= vmax) {
            bike_plot_marker(lx[0], bike_eig_capsize_speed(&full),
                             BIKE_MARK_RING, 1.6);
        }
        plwidth(1.0);
    }
    plcol0(BIKE_COL_FG);
    plbox("bcnst", 0.0, 0, "bcnstv", 0.0, 0);
    pllab(sh.label, "speed [m/s]", c->title);
    bike_plot_legend(lx0, 0.92, e, ne);
    return BIKE_OK;
}

static int sweep_plot(bike_out *out, const bike_study_file *sf, size_t k,
                      const bike_study_result *r, bike_err *err)
{
    const bike_study_sweep *w = &sf->sweep[k];
    sweep_ctx c;
    char name[96];
    shown sh;
    int st;

    memset(&c, 0, sizeof(c));
    c.w = w;
    c.s = r->sweep[k];
    c.base = &r->base_set;
    c.base_x = r->sweep_base[k];
    c.base_name = sf->base.name;
    var_shown(&w->x.var, &sh);
    (void)snprintf(c.title, sizeof(c.title),
                   "Study %.40s: self-stable speeds against %s",
                   sf->name,
                   (strcmp(w->x.var.name, "lambda") == 0) ? "#gl"
                                                          : w->x.var.name);
    c.x = malloc(w->x.points * sizeof(double));
    c.y = malloc(w->x.points * sizeof(double));
    if ((c.x == NULL) || (c.y == NULL)) {
        st = bike_err_set(err, BIKE_ENOMEM, "out of memory");
    } else {
        (void)snprintf(name, sizeof(name), "sweep_%s", w->name);
        st = bike_plot_save(out, name, BIKE_PLOT_WIDTH, BIKE_PLOT_HEIGHT, 1,
                            1, draw_sweep, &c, err);
    }
    free(c.x);
    free(c.y);
    return st;
}

/* ---- the map figure --------------------------------------------------------- */

typedef struct map_ctx {
    const bike_study_map *m;
    const bike_study_cell *cell;  /* [ny][nx] */
    double base_x, base_y;        /* [SI] */
    const char *base_name;
    char title[256];
    PLFLT *z, *ind;               /* [nx][ny] (PLplot's x-major order) */
    PLFLT **zp, **ip;             /* [nx] row pointers */
    PLFLT *xg, *yg;               /* [nx], [ny] shown coordinates */
    size_t *queue;                /* [nx ny] */
    size_t nstable, nnone, nunreal;
    double zmin;                  /* lowest stable speed shown */
} map_ctx;

/* viridis (van der Walt & Smith, matplotlib 2015), five stops: low speeds
 * dark, high speeds light; perceptually uniform and colour-blind safe. */
static void viridis(void)
{
    static const PLFLT POS[5] = {0.0, 0.25, 0.5, 0.75, 1.0};
    static const PLFLT R[5] = {0.267, 0.231, 0.129, 0.369, 0.993};
    static const PLFLT G[5] = {0.005, 0.322, 0.569, 0.789, 0.906};
    static const PLFLT B[5] = {0.329, 0.546, 0.551, 0.383, 0.144};

    plscmap1n(256);
    plscmap1l(1, 5, POS, R, G, B, NULL);
}

/* A step of 1, 2 or 5 times a power of ten that cuts span into about n. */
static double nice_step(double span, double n)
{
    double raw = span / n, p = pow(10.0, floor(log10(raw))), f = raw / p;

    return p * ((f < 1.5) ? 1.0 : (f < 3.5) ? 2.0 : (f < 7.5) ? 5.0 : 10.0);
}

/* The field shown in colour: the lowest stable speed where it is at most
 * vmax, carried into the other cells from the nearest such cell (a
 * breadth-first fill), so that the colours run smoothly up to the edge of
 * the hatched region drawn over them. */
static void map_field(map_ctx *c)
{
    size_t nx = c->m->x.points, ny = c->m->y.points, head = 0, tail = 0;
    size_t i, j;
    unsigned char *seen = calloc(nx * ny, 1);

    c->zmin = HUGE_VAL;
    for (j = 0; j < ny; j++) {
        for (i = 0; i < nx; i++) {
            const bike_study_cell *cl = &c->cell[j * nx + i];
            size_t q = i * ny + j;
            c->ind[q] = (PLFLT)cl->status;
            if (cl->status == BIKE_STUDY_STABLE) {
                c->z[q] = cl->lowest;
                c->zmin = fmin(c->zmin, cl->lowest);
                c->nstable++;
                if (seen != NULL) {
                    seen[q] = 1;
                    c->queue[tail++] = q;
                }
            } else {
                c->z[q] = c->m->vmax;
                if (cl->status == BIKE_STUDY_NONE) {
                    c->nnone++;
                } else {
                    c->nunreal++;
                }
            }
        }
    }
    while ((seen != NULL) && (head < tail)) {
        size_t q = c->queue[head++], qi = q / ny, qj = q % ny, k;
        const long di[4] = {-1, 1, 0, 0}, dj[4] = {0, 0, -1, 1};
        for (k = 0; k < 4; k++) {
            long a = (long)qi + di[k], b = (long)qj + dj[k];
            size_t r;
            if ((a < 0) || (b < 0) || (a >= (long)nx) || (b >= (long)ny)) {
                continue;
            }
            r = (size_t)a * ny + (size_t)b;
            if (!seen[r]) {
                seen[r] = 1;
                c->z[r] = c->z[q];
                c->queue[tail++] = r;
            }
        }
    }
    free(seen);
}

static void hatch_fill(PLINT n, PLFLT_VECTOR x, PLFLT_VECTOR y)
{
    plpsty(BIKE_PLOT_HATCH);
    bike_plot_fill(x, y, n);
    plpsty(0);
}

static int draw_map(void *ctx)
{
    map_ctx *c = ctx;
    const bike_study_map *m = c->m;
    PLINT nx = (PLINT)m->x.points, ny = (PLINT)m->y.points;
    PLFLT lev[64], cl[64];
    double xlo, xhi, ylo, yhi, step, lo, vmax = m->vmax, lx0, bx1;
    bike_legend_entry e[4];
    char lab_none[96], lab_unreal[96], lab_base[160];
    shown sx, sy;
    PLcGrid grid;
    int nlev = 0, ncl = 0, k;
    size_t ne = 0;

    var_shown(&m->x.var, &sx);
    var_shown(&m->y.var, &sy);
    xlo = c->xg[0];
    xhi = c->xg[nx - 1];
    ylo = c->yg[0];
    yhi = c->yg[ny - 1];
    (void)snprintf(lab_none, sizeof(lab_none),
                   "no self-stable speed up to %g m/s", vmax);
    if (c->nnone > 0) {
        e[ne++] = (bike_legend_entry){BIKE_LEGEND_HATCH, BIKE_COL_GREY,
                                      lab_none};
    }
    if (c->nunreal > 0) {
        (void)snprintf(lab_unreal, sizeof(lab_unreal), "not realizable");
        e[ne++] = (bike_legend_entry){BIKE_LEGEND_BOX, BIKE_COL_GREY,
                                      lab_unreal};
    }
    if (isfinite(c->base_x) && isfinite(c->base_y)) {
        (void)snprintf(lab_base, sizeof(lab_base), "base design: %.40s",
                       c->base_name);
        e[ne++] = (bike_legend_entry){BIKE_LEGEND_CROSS,
                                      BIKE_COL_VERMILLION, lab_base};
    }
    viridis();
    pladv(0);
    /* The map, then the colour bar with its numbers and label at the
     * right, the legend below the bar. */
    lx0 = 0.99 - ((ne > 0) ? bike_plot_legend_width(e, ne) : 0.0);
    lx0 = (lx0 < 0.645) ? lx0 : 0.645;
    bx1 = lx0 + 0.022;
    plvpor(0.08, lx0 - 0.03, 0.12, 0.92);
    plwind(xlo, xhi, ylo, yhi);
    if (c->nstable > 0) {
        lo = c->zmin;
        step = nice_step(fmax(vmax - lo, 1e-3), 20.0);
        lo = step * floor(lo / step);
        for (k = 0; (k < 62) && (lo + step * k < vmax - 1e-9 * step); k++) {
            lev[nlev++] = lo + step * k;
        }
        lev[nlev++] = vmax;
        plshades((PLFLT_MATRIX)c->zp, nx, ny, NULL, xlo, xhi, ylo, yhi, lev,
                 nlev, 1.0, 0, 0.0, plfill, 1, NULL, NULL);
        bike_plot_data_area();
        /* Contours every whole (or half) metre per second, labelled. */
        {
            double cstep = (vmax - lo > 3.0) ? 1.0 : 0.5;
            double v0 = cstep * ceil(lev[0] / cstep);
            for (k = 0; (k < 62) && (v0 + cstep * k < vmax); k++) {
                if (v0 + cstep * k > lev[0]) {
                    cl[ncl++] = v0 + cstep * k;
                }
            }
        }
        grid.xg = c->xg;
        grid.yg = c->yg;
        grid.zg = NULL;
        grid.nx = nx;
        grid.ny = ny;
        plcol0(BIKE_COL_FG);
        plwidth(1.0);
        pl_setcontlabelformat(4, 2);
        pl_setcontlabelparam(0.008, 0.45, 0.25, 1);
        if (ncl > 0) {
            plcont((PLFLT_MATRIX)c->zp, nx, ny, 1, nx, 1, ny, cl, ncl, pltr1,
                   &grid);
        }
        pl_setcontlabelparam(0.006, 0.3, 0.1, 0);
    }
    /* No stable speed up to vmax: light grey, hatched; not realizable:
     * grey. */
    if (c->nnone > 0) {
        plshade((PLFLT_MATRIX)c->ip, nx, ny, NULL, xlo, xhi, ylo, yhi, 0.5,
                1.5, 0, BIKE_COL_LIGHTGREY, 1.0, 0, 0.0, 0, 0.0, plfill, 1,
                NULL, NULL);
        plshade((PLFLT_MATRIX)c->ip, nx, ny, NULL, xlo, xhi, ylo, yhi, 0.5,
                1.5, 0, BIKE_COL_GREY, 1.0, 0, 0.0, 0, 0.0, hatch_fill, 1,
                NULL, NULL);
    }
    if (c->nunreal > 0) {
        plshade((PLFLT_MATRIX)c->ip, nx, ny, NULL, xlo, xhi, ylo, yhi, 1.5,
                3.5, 0, BIKE_COL_GREY, 1.0, 0, 0.0, 0, 0.0, plfill, 1, NULL,
                NULL);
    }
    /* The base design. */
    if (isfinite(c->base_x) && isfinite(c->base_y)) {
        double bx = sx.scale * c->base_x, by = sy.scale * c->base_y;
        plcol0(BIKE_COL_BG);
        plwidth(4.0);
        bike_plot_marker(bx, by, BIKE_MARK_RING, 2.2);
        bike_plot_marker(bx, by, BIKE_MARK_CROSS, 2.2);
        plcol0(BIKE_COL_VERMILLION);
        plwidth(2.0);
        bike_plot_marker(bx, by, BIKE_MARK_RING, 2.2);
        bike_plot_marker(bx, by, BIKE_MARK_CROSS, 2.2);
        plwidth(1.0);
    }
    plcol0(BIKE_COL_FG);
    plbox("bcnst", 0.0, 0, "bcnstv", 0.0, 0);
    pllab(sx.label, sy.label, c->title);

    /* The colour bar. */
    if (c->nstable > 0) {
        plvpor(lx0, bx1, (ne > 0) ? 0.40 : 0.12, 0.92);
        plwind(0.0, 1.0, lev[0], vmax);
        bike_plot_key_area();
        for (k = 0; k + 1 < nlev; k++) {
            PLFLT fx[4] = {0.0, 1.0, 1.0, 0.0};
            PLFLT fy[4] = {lev[k], lev[k], lev[k + 1], lev[k + 1]};
            plcol1((nlev > 2) ? (double)k / (double)(nlev - 2) : 0.0);
            bike_plot_key_fill(fx, fy, 4);
        }
        plcol0(BIKE_COL_FG);
        plbox("bc", 0.0, 0, "bcmstv", 0.0, 0);
        plmtex("r", 3.6, 0.5, 0.5, "lowest self-stable speed [m/s]");
    }
    if (ne > 0) {
        bike_plot_legend(lx0, 0.31, e, ne);
    }
    return BIKE_OK;
}

static int map_plot(bike_out *out, const bike_study_file *sf, size_t k,
                    const bike_study_result *r, bike_err *err)
{
    const bike_study_map *m = &sf->map[k];
    size_t nx = m->x.points, ny = m->y.points, i;
    char name[96];
    map_ctx c;
    shown sx, sy;
    int st;

    memset(&c, 0, sizeof(c));
    c.m = m;
    c.cell = r->map[k];
    c.base_x = r->map_base[k][0];
    c.base_y = r->map_base[k][1];
    c.base_name = sf->base.name;
    c.z = malloc(nx * ny * sizeof(PLFLT));
    c.ind = malloc(nx * ny * sizeof(PLFLT));
    c.zp = malloc(nx * sizeof(PLFLT *));
    c.ip = malloc(nx * sizeof(PLFLT *));
    c.xg = malloc(nx * sizeof(PLFLT));
    c.yg = malloc(ny * sizeof(PLFLT));
    c.queue = malloc(nx * ny * sizeof(size_t));
    if ((c.z == NULL) || (c.ind == NULL) || (c.zp == NULL) ||
        (c.ip == NULL) || (c.xg == NULL) || (c.yg == NULL) ||
        (c.queue == NULL)) {
        st = bike_err_set(err, BIKE_ENOMEM, "out of memory");
        goto done;
    }
    var_shown(&m->x.var, &sx);
    var_shown(&m->y.var, &sy);
    for (i = 0; i < nx; i++) {
        c.zp[i] = &c.z[i * ny];
        c.ip[i] = &c.ind[i * ny];
        c.xg[i] = sx.scale * bike_io_study_grid_value(&m->x, i);
    }
    for (i = 0; i < ny; i++) {
        c.yg[i] = sy.scale * bike_io_study_grid_value(&m->y, i);
    }
    map_field(&c);
    (void)snprintf(c.title, sizeof(c.title),
                   "Study %.40s: lowest self-stable speed over %s and %s",
                   sf->name,
                   (strcmp(m->x.var.name, "lambda") == 0) ? "#gl"
                                                          : m->x.var.name,
                   (strcmp(m->y.var.name, "lambda") == 0) ? "#gl"
                                                          : m->y.var.name);
    (void)snprintf(name, sizeof(name), "map_%s", m->name);
    st = bike_plot_save(out, name, BIKE_PLOT_WIDTH, BIKE_PLOT_HEIGHT, 1, 1,
                        draw_map, &c, err);
done:
    free(c.z);
    free(c.ind);
    free(c.zp);
    free(c.ip);
    free(c.xg);
    free(c.yg);
    free(c.queue);
    return st;
}

/* ---- the front figure ---------------------------------------------------- */

typedef struct front_ctx {
    const bike_study_front *f;
    const bike_study_fpoint *pt;  /* [points] */
    const bike_study_set *base;   /* the search's base design */
    double base_achieved;
    const char *base_name;
    char title[256];
    double *x, *y;                /* [points] scratch */
    size_t *order;                /* [points] */
} front_ctx;

static int draw_front(void *ctx)
{
    front_ctx *c = ctx;
    const bike_study_front *f = c->f;
    size_t n = f->points, i, k, np = 0, ne = 0;
    double xlo = HUGE_VAL, xhi = -HUGE_VAL, ytop = 0.0, bar, base_low, lx0;
    double yup;
    int any_dom = 0, any_inf = 0, margin = front_any_margin(f, c->pt);
    bike_legend_entry e[6];
    char lab_base[160];
    bike_stable_set full;
    shown sg;

    goal_shown(f, &sg);
    bike_study_set_full(c->base, &full);
    base_low = bike_eig_lowest_stable(&full);
    for (i = 0; i < n; i++) {
        double gx = sg.scale * front_x(&c->pt[i]);
        xlo = fmin(xlo, gx);
        xhi = fmax(xhi, gx);
        if (isfinite(c->pt[i].ev.lowest)) {
            ytop = fmax(ytop, c->pt[i].ev.lowest);
        }
    }
    if (isfinite(base_low)) {
        ytop = fmax(ytop, base_low);
    }
    /* Room for the winners' stable ranges where they end (not beyond
     * three times the highest lowest speed). */
    for (i = 0, yup = 0.0; i < n; i++) {
        const bike_study_set *s = &c->pt[i].set;
        for (k = 0; k < s->n; k++) {
            if (isfinite(s->iv[k].hi)) {
                yup = fmax(yup, fmin(s->iv[k].hi, 3.0 * ytop));
            }
        }
    }
    if (!(xhi > xlo)) {
        xlo -= 0.5;
        xhi += 0.5;
    }
    bar = 0.3 * (xhi - xlo) / (double)((n > 1) ? n - 1 : 1);
    {
        double pad = 0.04 * (xhi - xlo);
        xlo -= pad + bar;
        xhi += pad + bar;
    }
    ytop = (ytop > 0.0) ? fmax(1.35 * ytop, 1.06 * yup) : 1.0;
    for (i = 0; i < n; i++) {
        any_dom = any_dom || (c->pt[i].feasible && !c->pt[i].pareto &&
                              isfinite(c->pt[i].ev.lowest));
        any_inf = any_inf || (!c->pt[i].feasible &&
                              isfinite(c->pt[i].ev.lowest));
    }
    e[ne++] = (bike_legend_entry){BIKE_LEGEND_DOT, BIKE_COL_BLUE,
                                  "Pareto-optimal winner"};
    if (any_dom) {
        e[ne++] = (bike_legend_entry){BIKE_LEGEND_CIRCLE, BIKE_COL_BLUE,
                                      "dominated winner"};
    }
    if (any_inf) {
        e[ne++] = (bike_legend_entry){BIKE_LEGEND_CROSS, BIKE_COL_GREY,
                                      "no feasible design found"};
    }
    e[ne++] = (bike_legend_entry){BIKE_LEGEND_BOX, BIKE_COL_SHADE,
                                  margin ? "its self-stable speeds (no "
                                           "margin)"
                                         : "its self-stable speeds"};
    if (isfinite(base_low)) {
        (void)snprintf(lab_base, sizeof(lab_base), "base: %.40s (%.3f m/s)",
                       c->base_name, base_low);
        e[ne++] = (bike_legend_entry){BIKE_LEGEND_DOTTED, BIKE_COL_FG,
                                      lab_base};
    }
    pladv(0);
    lx0 = 0.99 - bike_plot_legend_width(e, ne);
    plvpor(0.08, fmax(0.5, lx0 - 0.025), 0.12, 0.92);
    plwind(xlo, xhi, 0.0, ytop);
    /* Each winner's self-stable speeds as a bar (clipped at the top). */
    plcol0(BIKE_COL_SHADE);
    for (i = 0; i < n; i++) {
        const bike_study_set *s = &c->pt[i].set;
        double gx = sg.scale * front_x(&c->pt[i]);
        for (k = 0; k < s->n; k++) {
            PLFLT fx[4] = {gx - bar, gx + bar, gx + bar, gx - bar};
            PLFLT fy[4] = {fmin(s->iv[k].lo, ytop), fmin(s->iv[k].lo, ytop),
                           fmin(s->iv[k].hi, ytop), fmin(s->iv[k].hi, ytop)};
            bike_plot_fill(fx, fy, 4);
        }
    }
    plcol0(BIKE_COL_LIGHTGREY);
    plbox("g", 0.0, 0, "g", 0.0, 0);
    /* The base design's lowest stable speed, dotted. */
    if (isfinite(base_low)) {
        static const PLINT MARK[1] = {300}, SPACE[1] = {900};
        PLFLT lx[2] = {xlo, xhi}, ly[2] = {base_low, base_low};
        plcol0(BIKE_COL_FG);
        plwidth(2.0);
        plstyl(1, MARK, SPACE);
        bike_plot_polyline(lx, ly, 2);
        pllsty(1);
        plwidth(1.0);
        if (isfinite(c->base_achieved)) {
            bike_plot_marker(sg.scale * c->base_achieved, base_low,
                             BIKE_MARK_CROSS, 1.8);
        }
    }
    /* The Pareto points joined in the order of the goal. */
    for (i = 0; i < n; i++) {
        if (c->pt[i].pareto) {
            c->order[np++] = i;
        }
    }
    for (i = 1; i < np; i++) {
        size_t t = c->order[i];
        for (k = i; (k > 0) && (front_x(&c->pt[c->order[k - 1]]) >
                                front_x(&c->pt[t]));
             k--) {
            c->order[k] = c->order[k - 1];
        }
        c->order[k] = t;
    }
    for (i = 0; i < np; i++) {
        c->x[i] = sg.scale * front_x(&c->pt[c->order[i]]);
        c->y[i] = c->pt[c->order[i]].ev.lowest;
    }
    plcol0(BIKE_COL_BLUE);
    plwidth(2.5);
    bike_plot_line(c->x, c->y, np);
    plwidth(1.5);
    for (i = 0; i < n; i++) {
        const bike_study_fpoint *p = &c->pt[i];
        PLFLT px = sg.scale * front_x(p), py = p->ev.lowest;
        if (!isfinite(py)) {
            continue;
        }
        if (p->pareto) {
            plcol0(BIKE_COL_BLUE);
            bike_plot_symbol(px, py, 850, 1.3);
        } else if (p->feasible) {
            plcol0(BIKE_COL_BLUE);
            bike_plot_point(px, py, 4, 1.4);
        } else {
            plcol0(BIKE_COL_GREY);
            bike_plot_point(px, py, 5, 1.4);
        }
    }
    plssym(0.0, 1.0);
    plwidth(1.0);
    plcol0(BIKE_COL_FG);
    plbox("bcnst", 0.0, 0, "bcnstv", 0.0, 0);
    pllab(sg.label,
          margin ? "lowest speed stable with the margin [m/s]"
                 : "lowest self-stable speed [m/s]",
          c->title);
    bike_plot_legend(lx0, 0.92, e, ne);
    return BIKE_OK;
}

static int front_plot(bike_out *out, const bike_study_file *sf, size_t k,
                      const bike_study_result *r, bike_err *err)
{
    const bike_study_front *f = &sf->front[k];
    front_ctx c;
    char name[96];
    int st;

    memset(&c, 0, sizeof(c));
    c.f = f;
    c.pt = r->front[k];
    c.base = &r->front_base_set[k];
    c.base_achieved = r->front_base_achieved[k];
    c.base_name = f->search.base.name;
    (void)snprintf(c.title, sizeof(c.title),
                   "Study %.40s: lowest %s speed against %s", sf->name,
                   front_any_margin(f, c.pt) ? "stable-with-margin"
                                             : "self-stable",
                   f->goal);
    c.x = malloc(f->points * sizeof(double));
    c.y = malloc(f->points * sizeof(double));
    c.order = malloc(f->points * sizeof(size_t));
    if ((c.x == NULL) || (c.y == NULL) || (c.order == NULL)) {
        st = bike_err_set(err, BIKE_ENOMEM, "out of memory");
    } else {
        (void)snprintf(name, sizeof(name), "front_%s", f->name);
        st = bike_plot_save(out, name, BIKE_PLOT_WIDTH, BIKE_PLOT_HEIGHT, 1,
                            1, draw_front, &c, err);
    }
    free(c.x);
    free(c.y);
    free(c.order);
    return st;
}

/* Up to FRONT_DRAWN points spread evenly over the Pareto points (or the
 * feasible ones, or all with a design), in order of the goal. */
static size_t front_picks(const bike_study_front *f,
                          const bike_study_fpoint *pt, size_t *pick)
{
    size_t *cand = malloc(f->points * sizeof(size_t));
    size_t n = 0, i, k, np = 0;
    int pass;

    if (cand == NULL) {
        return 0;
    }
    for (pass = 0; (pass < 3) && (n == 0); pass++) {
        for (i = 0; i < f->points; i++) {
            int take = (pass == 0)   ? pt[i].pareto
                       : (pass == 1) ? pt[i].feasible
                                     : (pt[i].status == BIKE_OK);
            if (take) {
                cand[n++] = i;
            }
        }
    }
    /* In order of the goal's value. */
    for (i = 1; i < n; i++) {
        size_t t = cand[i];
        for (k = i; (k > 0) && (front_x(&pt[cand[k - 1]]) > front_x(&pt[t]));
             k--) {
            cand[k] = cand[k - 1];
        }
        cand[k] = t;
    }
    if (n <= FRONT_DRAWN) {
        for (i = 0; i < n; i++) {
            pick[np++] = cand[i];
        }
    } else {
        for (i = 0; i < FRONT_DRAWN; i++) {
            pick[np++] = cand[(i * (n - 1) + (FRONT_DRAWN - 1) / 2) /
                              (FRONT_DRAWN - 1)];
        }
    }
    free(cand);
    return np;
}

/* The designs of every point, and side views of a few. */
static int front_designs(bike_out *out, const bike_study_file *sf, size_t k,
                         const bike_study_result *r, const char *cfg_path,
                         bike_err *err)
{
    const bike_study_front *f = &sf->front[k];
    bike_design *d = malloc(FRONT_DRAWN * sizeof(*d));
    size_t pick[FRONT_DRAWN], np, i;
    char file[160], title[256];
    int st = bike_out_mkdir(out, "fronts", err);

    if (d == NULL) {
        return bike_err_set(err, BIKE_ENOMEM, "out of memory");
    }
    for (i = 0; (st == BIKE_OK) && (i < f->points); i++) {
        const bike_study_fpoint *pt = &r->front[k][i];
        char *text;
        if (pt->status != BIKE_OK) {
            continue;
        }
        bike_study_front_design(sf, cfg_path, k, i, pt, &d[0]);
        text = bike_io_design_json(&d[0]);
        bike_study_front_file(f, i, file, sizeof(file));
        st = (text == NULL) ? bike_err_set(err, BIKE_ENOMEM, "out of memory")
                            : bike_out_write(out, file, text, err);
        free(text);
    }
    np = (st == BIKE_OK) ? front_picks(f, r->front[k], pick) : 0;
    for (i = 0; i < np; i++) {
        bike_study_front_design(sf, cfg_path, k, pick[i],
                                &r->front[k][pick[i]], &d[i]);
    }
    if ((st == BIKE_OK) && (np > 0)) {
        (void)snprintf(title, sizeof(title), "Front %.48s", f->name);
        (void)snprintf(file, sizeof(file), "front_%s_designs", f->name);
        st = bike_report_geometry_overlay(out, file, title, d, np, err);
    }
    free(d);
    return st;
}

/* The atlases' files and section (below, beside their summary). */
static int atlas_csv(bike_out *out, const bike_study_atlas *a,
                     const bike_study_atlas_counts *c, bike_err *err);
static int atlas_plots(bike_out *out, const bike_study_file *sf, size_t k,
                       const bike_study_result *r, bike_err *err);
static void doc_atlas(bike_doc *d, const bike_study_file *sf, size_t k,
                      const bike_study_result *r);

int bike_report_study_files(bike_out *out, const bike_study_result *r,
                            const char *cfg_path, bike_err *err)
{
    const bike_study_file *sf = r->sf;
    size_t k;
    int st = BIKE_OK;

    for (k = 0; (st == BIKE_OK) && (k < sf->nsweeps); k++) {
        st = sweep_csv(out, sf, k, r, err);
        if (st == BIKE_OK) {
            st = sweep_plot(out, sf, k, r, err);
        }
    }
    for (k = 0; (st == BIKE_OK) && (k < sf->nmaps); k++) {
        st = map_csv(out, sf, k, r, err);
        if (st == BIKE_OK) {
            st = map_plot(out, sf, k, r, err);
        }
    }
    for (k = 0; (st == BIKE_OK) && (k < sf->nfronts); k++) {
        st = front_csv(out, sf, k, r, err);
        if (st == BIKE_OK) {
            st = front_plot(out, sf, k, r, err);
        }
        if (st == BIKE_OK) {
            st = front_designs(out, sf, k, r, cfg_path, err);
        }
    }
    for (k = 0; (st == BIKE_OK) && (k < sf->natlases); k++) {
        st = atlas_csv(out, &sf->atlas[k], r->atlas[k], err);
        if (st == BIKE_OK) {
            st = atlas_plots(out, sf, k, r, err);
        }
    }
    return st;
}

/* ---- what the numbers say ------------------------------------------------ */

/* The variable's values (shown units) where the sweep is self-stable at
 * some speed, as runs "[a, b]" of neighbouring points. */
static void stable_runs(bike_text *b, const bike_study_sweep *w,
                        const bike_study_set *s, const shown *sh)
{
    size_t i = 0, n = w->x.points, runs = 0;

    while (i < n) {
        size_t j;
        if (s[i].status != BIKE_STUDY_STABLE) {
            i++;
            continue;
        }
        for (j = i; (j + 1 < n) && (s[j + 1].status == BIKE_STUDY_STABLE);
             j++) {
        }
        bike_text_add(b, "%s[%.4g, %.4g]", (runs > 0) ? ", " : "",
                      sh->scale * bike_io_study_grid_value(&w->x, i),
                      sh->scale * bike_io_study_grid_value(&w->x, j));
        runs++;
        i = j + 1;
    }
    if (runs == 0) {
        bike_text_add(b, "nowhere");
    }
}

static void doc_sweep(bike_doc *d, const bike_study_file *sf, size_t k,
                      const bike_study_result *r)
{
    const bike_study_sweep *w = &sf->sweep[k];
    const bike_study_set *s = r->sweep[k];
    bike_text b = BIKE_TEXT_INIT;
    bike_doc_inline *p;
    bike_stable_set full;
    double best = HUGE_VAL, at = nan("");
    size_t i, nst = 0;
    char fig[96], cap[320];
    shown sh;

    var_shown(&w->x.var, &sh);
    bike_doc_heading(d, 3, "Sweep %s: %s from %.4g to %.4g%s", w->name,
                     w->x.var.name, sh.scale * w->x.var.lo,
                     sh.scale * w->x.var.hi, sh.after);
    for (i = 0; i < w->x.points; i++) {
        bike_study_set_full(&s[i], &full);
        if (s[i].status == BIKE_STUDY_STABLE) {
            double lo = bike_eig_lowest_stable(&full);
            nst++;
            if (lo < best) {
                best = lo;
                at = bike_io_study_grid_value(&w->x, i);
            }
        }
    }
    p = bike_doc_para(d);
    {
        bike_quant_var qv;
        const char *follows;
        qv.param = w->x.var.param;
        qv.quant = w->x.var.quant;
        follows = bike_quant_var_follows(&qv);
        bike_doc_printf(p, "%zu designs: the base design with %s from "
                           "%.4g to %.4g%s%s%s%s, everything else kept.  ",
                        w->x.points, sh.text, sh.scale * w->x.var.lo,
                        sh.scale * w->x.var.hi, sh.after,
                        (follows[0] != '\0') ? " (" : "", follows,
                        (follows[0] != '\0') ? ")" : "");
    }
    bike_study_set_full(&r->base_set, &full);
    bike_text_speed_set(&b, &full, 3, " ", NULL);
    bike_doc_printf(p, "At the base value (%s = %.4g%s) the design is "
                       "self-stable at %s m/s.  ",
                    w->x.var.name, sh.scale * r->sweep_base[k], sh.after,
                    bike_text_str(&b));
    bike_text_free(&b);
    stable_runs(&b, w, s, &sh);
    bike_doc_printf(p, "Some speed is self-stable at %zu of them, for %s "
                       "in %s%s",
                    nst, w->x.var.name, bike_text_str(&b), sh.after);
    bike_text_free(&b);
    if (isfinite(best)) {
        bike_doc_printf(p, "; the lowest self-stable speed is %.3f m/s, at "
                           "%s = %.4g%s.",
                        best, w->x.var.name, sh.scale * at, sh.after);
    } else {
        bike_doc_printf(p, ".");
    }
    (void)snprintf(fig, sizeof(fig), "sweep_%s", w->name);
    (void)snprintf(cap, sizeof(cap),
                   "Self-stable speeds (shaded) against %s, with the weave "
                   "speed (the lower end of a stable range where the weave "
                   "turns stable) and the capsize speed (the upper end "
                   "where the capsize mode turns unstable); dotted: the "
                   "base design.  Numbers: sweep_%s.csv.",
                   w->x.var.name, w->name);
    bike_doc_figure(d, fig, fig, cap);
}

static void doc_map(bike_doc *d, const bike_study_file *sf, size_t k,
                    const bike_study_result *r)
{
    const bike_study_map *m = &sf->map[k];
    const bike_study_cell *c = r->map[k];
    size_t nx = m->x.points, ny = m->y.points, n = nx * ny, i, j;
    size_t cnt[4] = {0, 0, 0, 0}, bi = 0, bj = 0;
    double best = HUGE_VAL, bx = r->map_base[k][0], by = r->map_base[k][1];
    bike_doc_inline *p;
    bike_stable_set full;
    char fig[96], cap[320];
    shown sx, sy;

    var_shown(&m->x.var, &sx);
    var_shown(&m->y.var, &sy);
    bike_doc_heading(d, 3, "Map %s: %s against %s", m->name, m->x.var.name,
                     m->y.var.name);
    for (j = 0; j < ny; j++) {
        for (i = 0; i < nx; i++) {
            const bike_study_cell *cl = &c[j * nx + i];
            cnt[(cl->status >= 0 && cl->status < 4) ? cl->status : 3]++;
            if ((cl->status == BIKE_STUDY_STABLE) && (cl->lowest < best)) {
                best = cl->lowest;
                bi = i;
                bj = j;
            }
        }
    }
    p = bike_doc_para(d);
    bike_doc_printf(p, "%zu x %zu designs: the base design with %s from "
                       "%.4g to %.4g%s and %s from %.4g to %.4g%s.  ",
                    nx, ny, sx.text, sx.scale * m->x.var.lo,
                    sx.scale * m->x.var.hi, sx.after, sy.text,
                    sy.scale * m->y.var.lo, sy.scale * m->y.var.hi, sy.after);
    bike_doc_printf(p, "%.1f %% of them are self-stable from some speed up "
                       "to %g m/s, %.1f %% are not (hatched)",
                    100.0 * (double)cnt[BIKE_STUDY_STABLE] / (double)n,
                    m->vmax,
                    100.0 * (double)cnt[BIKE_STUDY_NONE] / (double)n);
    if (cnt[BIKE_STUDY_UNREAL] > 0) {
        bike_doc_printf(p, " and %.1f %% cannot exist (grey)",
                        100.0 * (double)cnt[BIKE_STUDY_UNREAL] / (double)n);
    }
    bike_doc_printf(p, ".  ");
    if (isfinite(best)) {
        bike_doc_printf(p, "The lowest self-stable speed on the map is "
                           "%.3f m/s, at %s = %.4g%s and %s = %.4g%s.  ",
                        best, m->x.var.name,
                        sx.scale * bike_io_study_grid_value(&m->x, bi),
                        sx.after, m->y.var.name,
                        sy.scale * bike_io_study_grid_value(&m->y, bj),
                        sy.after);
    }
    bike_study_set_full(&r->base_set, &full);
    bike_doc_printf(p, "The base design (%s = %.4g%s, %s = %.4g%s, the "
                       "cross) is ",
                    m->x.var.name, sx.scale * bx, sx.after, m->y.var.name,
                    sy.scale * by, sy.after);
    if (isfinite(bike_eig_lowest_stable(&full))) {
        bike_doc_printf(p, "self-stable from %.3f m/s.",
                        bike_eig_lowest_stable(&full));
    } else {
        bike_doc_printf(p, "self-stable at no speed.");
    }
    (void)snprintf(fig, sizeof(fig), "map_%s", m->name);
    (void)snprintf(cap, sizeof(cap),
                   "The lowest self-stable speed (colour, contours every "
                   "m/s or half m/s) over %s and %s; hatched: no "
                   "self-stable speed up to %g m/s.  Numbers: map_%s.csv.",
                   m->x.var.name, m->y.var.name, m->vmax, m->name);
    bike_doc_figure(d, fig, fig, cap);
}

/* The winners' variables, a row per point (a failed search: empty), in
 * the units of the figures (angles in degrees). */
static void front_vars_table(bike_doc *d, const bike_study_front *f,
                             const bike_study_fpoint *pt)
{
    const bike_search_config *c = &f->search.cfg;
    char align[BIKE_SEARCH_MAX_VARS + 2], head[BIKE_SEARCH_MAX_VARS][48];
    shown sh[BIKE_SEARCH_MAX_VARS];
    bike_doc_table *t;
    size_t i, j;

    if (c->nvars == 0) {
        return;
    }
    bike_doc_printf(bike_doc_para(d), "The winners' variables (also in "
                                      "front_%s.csv, in SI units):",
                    f->name);
    align[0] = 'r';
    for (j = 0; j < c->nvars; j++) {
        align[j + 1] = 'r';
        var_shown(&c->var[j], &sh[j]);
        (void)snprintf(head[j], sizeof(head[j]), "%s%s", c->var[j].name,
                       sh[j].bracket);
    }
    align[c->nvars + 1] = '\0';
    t = bike_doc_table_new(d, c->nvars + 1, align);
    bike_doc_row(t);
    bike_doc_cellf(t, "point");
    for (j = 0; j < c->nvars; j++) {
        bike_doc_cellf(t, "%s", head[j]);
    }
    for (i = 0; i < f->points; i++) {
        bike_doc_row(t);
        bike_doc_cellf(t, "%zu", i);
        for (j = 0; (j < c->nvars) && (pt[i].status == BIKE_OK); j++) {
            bike_doc_cellf(t, "%.4g", sh[j].scale * pt[i].x[j]);
        }
    }
}

/* The feasible winners whose goal is better than their level by more than
 * a tie (the held constraint slack): said when there are any, and that
 * the front then trades nothing where all are. */
static void front_slack(bike_doc_inline *p, const bike_study_front *f,
                        const bike_study_fpoint *pt, const shown *sg)
{
    size_t i, nf = 0, ns = 0;
    double lo = HUGE_VAL, hi = -HUGE_VAL;

    for (i = 0; i < f->points; i++) {
        double a = pt[i].achieved, l = pt[i].level;
        if (!pt[i].feasible) {
            continue;
        }
        nf++;
        if (isfinite(a) && ((double)f->better * (a - l) >
                            BIKE_STUDY_GOAL_TIE_RTOL * fmax(fabs(l), 1.0))) {
            ns++;
            lo = fmin(lo, a);
            hi = fmax(hi, a);
        }
    }
    if (ns == 0) {
        return;
    }
    if (ns == nf) {
        bike_doc_printf(p,
                        "  At every level the held constraint is slack: "
                        "each winner's %s (%.4g to %.4g%s) is better than "
                        "its level, so in this range the lowest speed "
                        "trades nothing against %s (values within a "
                        "tie, %g of %s and %g of the speed, relative, "
                        "dominate nothing).",
                        f->goal, sg->scale * lo, sg->scale * hi, sg->after,
                        f->goal, BIKE_STUDY_GOAL_TIE_RTOL, f->goal,
                        BIKE_STUDY_TIE_RTOL);
    } else {
        bike_doc_printf(p,
                        "  At %zu of the %zu feasible levels the held "
                        "constraint is slack (the winner's %s, %.4g to "
                        "%.4g%s, better than the level).",
                        ns, nf, f->goal, sg->scale * lo, sg->scale * hi,
                        sg->after);
    }
}

static void doc_front(bike_doc *d, const bike_study_file *sf, size_t k,
                      const bike_study_result *r)
{
    const bike_study_front *f = &sf->front[k];
    const bike_search_config *c = &f->search.cfg;
    const bike_study_fpoint *pt = r->front[k];
    size_t i, nf = 0, np = 0, evals = 0, pick[FRONT_DRAWN], npick;
    bike_doc_inline *p;
    bike_doc_table *t;
    char fig[96], cap[512], file[160], head[96];
    const char *held;
    bike_text opt = BIKE_TEXT_INIT;
    shown sg;
    int margin;

    goal_shown(f, &sg);
    for (i = 0; i < f->points; i++) {
        nf += (size_t)(pt[i].feasible != 0);
        np += (size_t)(pt[i].pareto != 0);
        evals += pt[i].evaluations;
    }
    held = (f->kind == BIKE_GOAL_VARIABLE)
               ? ((f->bound == 0) ? "its lower bound set to"
                                  : "its upper bound set to")
           : (f->param->kind == BIKE_SPARAM_RANGE)
               ? ((f->bound == 0) ? "at least" : "at most")
               : "set to";
    margin = front_any_margin(f, pt);
    bike_doc_heading(d, 3, "Front %s: the lowest %s speed against %s",
                     f->name, margin ? "stable-with-margin" : "self-stable",
                     f->goal);
    p = bike_doc_para(d);
    bike_doc_printf(p, "One search of ");
    bike_doc_code(p, "%s", f->search_path);
    bike_text_optimizer(&opt, c);
    bike_doc_printf(p, " (%s) for each of %zu levels of %s from %.4g to "
                       "%.4g%s, %s held %s the level (a constraint of the "
                       "search: the epsilon-constraint method); a %s "
                       "level is harder.  Each search: %s, %zu "
                       "starts x %zu evaluations, seed %lu; %zu evaluations "
                       "in all.  ",
                    f->search.name, f->points, f->goal, sg.scale * f->lo,
                    sg.scale * f->hi, sg.after, f->goal, held,
                    (f->better > 0) ? "higher" : "lower",
                    bike_text_str(&opt),
                    c->starts, c->max_evals, c->seed, evals);
    bike_text_free(&opt);
    bike_doc_printf(p, "A feasible design was found at %zu of the %zu "
                       "levels; %zu of them are Pareto-optimal (no other "
                       "winner is as good in both the goal and the lowest "
                       "speed and better in one).",
                    nf, f->points, np);
    front_slack(p, f, pt, &sg);
    (void)snprintf(fig, sizeof(fig), "front_%s", f->name);
    (void)snprintf(cap, sizeof(cap),
                   "The lowest %s speed of each search's winner against %s "
                   "(filled: Pareto-optimal, joined), with its self-stable "
                   "speeds%s as a bar; dotted: the base design %s.  "
                   "Numbers: front_%s.csv.",
                   margin ? "stable-with-margin" : "self-stable", f->goal,
                   margin ? " (no margin)" : "", f->search.base.name,
                   f->name);
    bike_doc_figure(d, fig, fig, cap);
    npick = front_picks(f, pt, pick);
    if (npick > 0) {
        bike_text b = BIKE_TEXT_INIT;
        for (i = 0; i < npick; i++) {
            bike_text_add(&b, "%s%zu", (i > 0) ? ", " : "", pick[i]);
        }
        (void)snprintf(fig, sizeof(fig), "front_%s_designs", f->name);
        (void)snprintf(cap, sizeof(cap),
                       "Designs along the front (points %s): side views "
                       "to scale, overlaid, colour by point as in the "
                       "legend (each drawn over the ones before it, "
                       "thinner); rings mark the mass centres of the rear "
                       "frame and the front frame, crosses the total mass "
                       "centre.  Their variables are in the table below.",
                       bike_text_str(&b));
        bike_text_free(&b);
        bike_doc_figure(d, fig, fig, cap);
    }
    (void)snprintf(head, sizeof(head), "level of %s%s", f->goal,
                   sg.bracket);
    t = bike_doc_table_head(d, "rrrrlccl", "point", head, "achieved",
                            margin ? "lowest speed with the margin [m/s]"
                                   : "lowest stable speed [m/s]",
                            margin ? "self-stable speeds, no margin [m/s]"
                                   : "self-stable speeds [m/s]",
                            "feasible", "Pareto", "design",
                            (const char *)NULL);
    for (i = 0; i < f->points; i++) {
        bike_stable_set full;
        bike_doc_row(t);
        bike_doc_cellf(t, "%zu", i);
        bike_doc_cellf(t, "%.4g", sg.scale * pt[i].level);
        bike_doc_cellf(t, "%.4g", sg.scale * pt[i].achieved);
        bike_text_cell_speed(t, pt[i].ev.lowest);
        bike_study_set_full(&pt[i].set, &full);
        bike_text_cell_speed_set(t, &full, 3);
        bike_doc_cellf(t, "%s", pt[i].feasible ? "yes" : "no");
        bike_doc_cellf(t, "%s", pt[i].pareto ? "yes" : "");
        if (pt[i].status == BIKE_OK) {
            bike_study_front_file(f, i, file, sizeof(file));
            bike_doc_link(bike_doc_cell(t), file, "%s", file);
        } else {
            bike_doc_cellf(t, "search failed");
        }
    }
    p = bike_doc_para(d);
    if (sg.unit[0] != '\0') {
        bike_doc_printf(p, "Achieved: the goal's value at the winner, in "
                           "%s.  ",
                        sg.unit);
    } else {
        bike_doc_printf(p, "Achieved: the goal's value at the winner.  ");
    }
    if (margin) {
        if (strcmp(f->goal, "sigma") == 0) {
            bike_doc_printf(p, "Lowest speed with the margin: the lowest "
                               "end of the winner's margin set, the speeds "
                               "where every mode decays at least as "
                               "e^(-sigma t) with sigma its level");
        } else {
            bike_doc_printf(p, "Lowest speed with the margin: the lowest "
                               "end of the winner's margin set, the speeds "
                               "where every mode decays at least as "
                               "e^(-sigma t), sigma = %.4g 1/s",
                            f->search.cfg.sigma);
        }
        bike_doc_printf(p, " (what the search minimises); self-stable "
                           "speeds, no margin: the winner's plain exact "
                           "set (every real part <= 0), which starts "
                           "lower.  ");
    }
    bike_doc_printf(p, "Every design file loads in every command, e.g. ");
    bike_study_front_file(f, 0, file, sizeof(file));
    bike_doc_code(p, "bikedesign analyze %s --out DIR", file);
    bike_doc_printf(p, ".");
    front_vars_table(d, f, pt);
}

bike_doc *bike_report_study_doc(const bike_study_result *r,
                                const char *cfg_path)
{
    const bike_study_file *sf = r->sf;
    bike_doc *d = bike_doc_new(sf->name);
    bike_doc_inline *p;
    size_t k;

    bike_doc_heading(d, 1, "Study: %s", sf->name);
    if (sf->description[0] != '\0') {
        bike_doc_printf(bike_doc_para(d), "%s", sf->description);
    }
    p = bike_doc_para(d);
    bike_doc_printf(p, "Config ");
    bike_doc_code(p, "%s", cfg_path);
    if (sf->has_base) {
        bike_doc_printf(p, ", base design ");
        bike_doc_code(p, "%s", sf->base_path);
        bike_doc_printf(p, " (%s)", sf->base.name);
    }
    bike_doc_printf(p, ": %zu sweep%s, %zu map%s, %zu front%s and %zu "
                       "atlas%s, %zu jobs besides the atlases'.  Every "
                       "stable set is the exact one (Routh-Hurwitz over "
                       "all speeds).",
                    sf->nsweeps, (sf->nsweeps == 1) ? "" : "s", sf->nmaps,
                    (sf->nmaps == 1) ? "" : "s", sf->nfronts,
                    (sf->nfronts == 1) ? "" : "s", sf->natlases,
                    (sf->natlases == 1) ? "" : "es", r->njobs);
    if (sf->nsweeps > 0) {
        bike_doc_heading(d, 2, "Sweeps");
        for (k = 0; k < sf->nsweeps; k++) {
            doc_sweep(d, sf, k, r);
        }
    }
    if (sf->nmaps > 0) {
        bike_doc_heading(d, 2, "Maps");
        for (k = 0; k < sf->nmaps; k++) {
            doc_map(d, sf, k, r);
        }
    }
    if (sf->nfronts > 0) {
        bike_doc_heading(d, 2, "Pareto fronts");
        for (k = 0; k < sf->nfronts; k++) {
            doc_front(d, sf, k, r);
        }
    }
    if (sf->natlases > 0) {
        bike_doc_heading(d, 2, "Atlases");
        for (k = 0; k < sf->natlases; k++) {
            doc_atlas(d, sf, k, r);
        }
    }
    return d;
}

/* ---- summary.json --------------------------------------------------------- */

static bike_json *grid_json(const bike_study_grid *g)
{
    bike_json *o = bike_json_object();
    double range[2] = {g->var.lo, g->var.hi};

    bike_json_put_str(o, "variable", g->var.name);
    bike_json_put_str(o, "unit", bike_search_var_unit(&g->var));
    bike_json_put(o, "range", bike_json_nums(range, 2));
    bike_json_put_size(o, "points", g->points);
    return o;
}

static bike_json *set_json(const bike_study_set *s)
{
    bike_stable_set full;

    bike_study_set_full(s, &full);
    return bike_json_intervals(&full, 0);
}

static bike_json *sweep_json(const bike_study_file *sf, size_t k,
                             const bike_study_result *r)
{
    const bike_study_sweep *w = &sf->sweep[k];
    bike_json *o = grid_json(&w->x), *pts = bike_json_array();
    char buf[96];
    size_t i, nst = 0;

    bike_json_put_str(o, "name", w->name);
    bike_json_put_num(o, "vmax", w->vmax);
    (void)snprintf(buf, sizeof(buf), "sweep_%s.csv", w->name);
    bike_json_put_str(o, "csv", buf);
    (void)snprintf(buf, sizeof(buf), "sweep_%s", w->name);
    bike_json_put_str(o, "figure", buf);
    bike_json_put_num(o, "base_value", r->sweep_base[k]);
    for (i = 0; i < w->x.points; i++) {
        nst += (size_t)(r->sweep[k][i].status == BIKE_STUDY_STABLE);
    }
    bike_json_put_size(o, "stable_points", nst);
    for (i = 0; i < w->x.points; i++) {
        bike_json *pt = bike_json_object();
        bike_stable_set full;
        bike_study_set_full(&r->sweep[k][i], &full);
        bike_json_put_num(pt, "value", bike_io_study_grid_value(&w->x, i));
        bike_json_put_str(pt, "status",
                          bike_report_study_status(r->sweep[k][i].status));
        bike_json_put(pt, "stable_intervals", set_json(&r->sweep[k][i]));
        bike_json_put_num(pt, "weave_speed", bike_eig_weave_speed(&full));
        bike_json_put_num(pt, "capsize_speed", bike_eig_capsize_speed(&full));
        bike_json_push(pts, pt);
    }
    bike_json_put(o, "results", pts);
    return o;
}

static bike_json *map_json(const bike_study_file *sf, size_t k,
                           const bike_study_result *r)
{
    const bike_study_map *m = &sf->map[k];
    const bike_study_cell *c = r->map[k];
    bike_json *o = bike_json_object(), *best = bike_json_object();
    size_t nx = m->x.points, ny = m->y.points, i, j, cnt[4] = {0, 0, 0, 0};
    size_t bi = 0, bj = 0;
    double low = HUGE_VAL;
    char buf[96];

    bike_json_put_str(o, "name", m->name);
    bike_json_put(o, "x", grid_json(&m->x));
    bike_json_put(o, "y", grid_json(&m->y));
    bike_json_put_num(o, "vmax", m->vmax);
    (void)snprintf(buf, sizeof(buf), "map_%s.csv", m->name);
    bike_json_put_str(o, "csv", buf);
    (void)snprintf(buf, sizeof(buf), "map_%s", m->name);
    bike_json_put_str(o, "figure", buf);
    for (j = 0; j < ny; j++) {
        for (i = 0; i < nx; i++) {
            const bike_study_cell *cl = &c[j * nx + i];
            cnt[(cl->status >= 0 && cl->status < 4) ? cl->status : 3]++;
            if ((cl->status == BIKE_STUDY_STABLE) && (cl->lowest < low)) {
                low = cl->lowest;
                bi = i;
                bj = j;
            }
        }
    }
    bike_json_put_size(o, "stable_points", cnt[BIKE_STUDY_STABLE]);
    bike_json_put_size(o, "none_points", cnt[BIKE_STUDY_NONE]);
    bike_json_put_size(o, "unrealizable_points", cnt[BIKE_STUDY_UNREAL]);
    bike_json_put_size(o, "failed_points", cnt[BIKE_STUDY_FAILED]);
    bike_json_put_num(best, "lowest_stable_speed", low);
    bike_json_put_num(best, "x", isfinite(low)
                                     ? bike_io_study_grid_value(&m->x, bi)
                                     : nan(""));
    bike_json_put_num(best, "y", isfinite(low)
                                     ? bike_io_study_grid_value(&m->y, bj)
                                     : nan(""));
    bike_json_put(o, "lowest", best);
    {
        bike_json *b = bike_json_object();
        bike_json_put_num(b, "x", r->map_base[k][0]);
        bike_json_put_num(b, "y", r->map_base[k][1]);
        bike_json_put(o, "base", b);
    }
    return o;
}

static bike_json *front_json(const bike_study_file *sf, size_t k,
                             const bike_study_result *r)
{
    const bike_study_front *f = &sf->front[k];
    const bike_search_config *c = &f->search.cfg;
    bike_json *o = bike_json_object(), *pts = bike_json_array();
    double range[2] = {f->lo, f->hi};
    char buf[160];
    size_t i, j, evals = 0;
    shown sg;

    goal_shown(f, &sg);
    bike_json_put_str(o, "name", f->name);
    bike_json_put_str(o, "search", f->search_path);
    bike_json_put_str(o, "goal", f->goal);
    bike_json_put_str(o, "unit", (f->kind == BIKE_GOAL_VARIABLE)
                                     ? bike_search_var_unit(&c->var[f->var])
                                     : f->param->unit);
    bike_json_put_str(o, "holds", (f->kind == BIKE_GOAL_VARIABLE)
                                      ? "variable bound"
                                  : f->constraint ? "constraint"
                                                  : "objective");
    if ((f->kind == BIKE_GOAL_VARIABLE) ||
        (f->param->kind == BIKE_SPARAM_RANGE)) {
        bike_json_put_str(o, "bound", (f->bound == 0) ? "lower" : "upper");
    }
    bike_json_put_str(o, "better", (f->better > 0) ? "higher" : "lower");
    bike_json_put(o, "range", bike_json_nums(range, 2));
    bike_json_put_size(o, "points", f->points);
    bike_json_put_size(o, "starts", c->starts);
    bike_json_put_size(o, "max_evals", c->max_evals);
    bike_json_put_size(o, "seed", (size_t)c->seed);
    (void)snprintf(buf, sizeof(buf), "front_%s.csv", f->name);
    bike_json_put_str(o, "csv", buf);
    (void)snprintf(buf, sizeof(buf), "front_%s", f->name);
    bike_json_put_str(o, "figure", buf);
    bike_json_put(o, "base_stable_intervals",
                  set_json(&r->front_base_set[k]));
    for (i = 0; i < f->points; i++) {
        const bike_study_fpoint *pt = &r->front[k][i];
        bike_json *q = bike_json_object(), *x = bike_json_object();
        evals += pt->evaluations;
        bike_json_put_num(q, "level", pt->level);
        bike_json_put_num(q, "achieved", pt->achieved);
        bike_json_put_bool(q, "feasible", pt->feasible);
        bike_json_put_bool(q, "pareto", pt->pareto);
        bike_json_put_num(q, "lowest_stable_speed", pt->ev.lowest);
        bike_json_put(q, "stable_intervals", set_json(&pt->set));
        bike_json_put_size(q, "evaluations", pt->evaluations);
        if (pt->status == BIKE_OK) {
            bike_study_front_file(f, i, buf, sizeof(buf));
            bike_json_put_str(q, "design", buf);
            for (j = 0; j < c->nvars; j++) {
                bike_json_put_num(x, c->var[j].name, pt->x[j]);
            }
        } else {
            bike_json_put_null(q, "design");
            bike_json_put_str(q, "error", bike_strerror(pt->status));
        }
        bike_json_put(q, "variables", x);
        bike_json_push(pts, q);
    }
    bike_json_put_size(o, "evaluations", evals);
    bike_json_put(o, "results", pts);
    return o;
}

/* ---- atlases ---------------------------------------------------------------- */

static const char *const ATLAS_Q_KEY[BIKE_ATLAS_NQ] = {
    "lowest_speed", "weave_speed", "capsize_speed", "band_width"};
static const char *const ATLAS_Q_TEXT[BIKE_ATLAS_NQ] = {
    "lowest self-stable speed", "weave speed", "capsize speed",
    "width of the stable band"};

static double ratio(uint64_t a, uint64_t b)
{
    return (b > 0) ? (double)a / (double)b : nan("");
}

/* Buildable designs of an atlas (a count, or of a variable's bin). */
static uint64_t atlas_real(const bike_study_atlas_counts *c)
{
    return c->data[BIKE_ATLAS_DESIGNS] - c->data[BIKE_ATLAS_UNREAL];
}

/* The middle of the range of bin b of variable v, in SI. */
static void atlas_var_bin(const bike_search_var *v, size_t nb, size_t b,
                          double *lo, double *hi)
{
    *lo = v->lo + (v->hi - v->lo) * ((double)b / (double)nb);
    *hi = (b + 1 == nb) ? v->hi
                        : v->lo + (v->hi - v->lo) *
                                      ((double)(b + 1) / (double)nb);
}

static int atlas_csv(bike_out *out, const bike_study_atlas *a,
                     const bike_study_atlas_counts *c, bike_err *err)
{
    char name[96];
    FILE *f;
    size_t k, q, v, b, h = c->bins + 2;
    const uint64_t *sp = bike_study_atlas_speeds(c);
    uint64_t real = atlas_real(c);
    int st;

    /* The four distributions. */
    (void)snprintf(name, sizeof(name), "atlas_%s.csv", a->name);
    f = bike_out_fopen(out, name, err);
    if (f == NULL) {
        return BIKE_EIO;
    }
    fprintf(f, "cell,from,to");
    for (q = 0; q < BIKE_ATLAS_NQ; q++) {
        fprintf(f, ",%s", ATLAS_Q_KEY[q]);
    }
    fprintf(f, "\n");
    for (k = 0; k < h; k++) {
        fprintf(f, "%s", (k < c->bins) ? "bin" : (k == c->bins) ? "above"
                                                                : "none");
        if (k < c->bins) {
            fprintf(f, ",%.17g,%.17g", c->vmax * (double)k / (double)c->bins,
                    c->vmax * (double)(k + 1) / (double)c->bins);
        } else if (k == c->bins) {
            fprintf(f, ",%.17g,inf", c->vmax);
        } else {
            fprintf(f, ",,");
        }
        for (q = 0; q < BIKE_ATLAS_NQ; q++) {
            fprintf(f, ",%llu",
                    (unsigned long long)bike_study_atlas_hist(c, (int)q)[k]);
        }
        fprintf(f, "\n");
    }
    st = bike_out_fclose(out, f, name, err);
    if (st != BIKE_OK) {
        return st;
    }
    /* Self-stable at each speed. */
    (void)snprintf(name, sizeof(name), "atlas_%s_speeds.csv", a->name);
    f = bike_out_fopen(out, name, err);
    if (f == NULL) {
        return BIKE_EIO;
    }
    fprintf(f, "speed,stable,buildable,fraction\n");
    for (k = 0; k <= c->bins; k++) {
        fprintf(f, "%.17g,%llu,%llu", c->vmax * (double)k / (double)c->bins,
                (unsigned long long)sp[k], (unsigned long long)real);
        csv_num(f, ratio(sp[k], real));
        fprintf(f, "\n");
    }
    st = bike_out_fclose(out, f, name, err);
    if (st != BIKE_OK) {
        return st;
    }
    /* Each variable's bins. */
    (void)snprintf(name, sizeof(name), "atlas_%s_variables.csv", a->name);
    f = bike_out_fopen(out, name, err);
    if (f == NULL) {
        return BIKE_EIO;
    }
    fprintf(f, "variable,bin,from,to,designs,buildable,stable,"
               "fraction_stable");
    for (q = 0; q < BIKE_ATLAS_NQ; q++) {
        fprintf(f, ",median_%s", ATLAS_Q_KEY[q]);
    }
    fprintf(f, "\n");
    for (v = 0; v < c->nvars; v++) {
        const bike_search_var *var = &a->search.cfg.var[v];
        for (b = 0; b < c->var_bins; b++) {
            const uint64_t *w = bike_study_atlas_var(c, v, b);
            double lo, hi;
            atlas_var_bin(var, c->var_bins, b, &lo, &hi);
            fprintf(f, "%s,%zu,%.17g,%.17g,%llu,%llu,%llu", var->name, b, lo,
                    hi, (unsigned long long)w[BIKE_ATLAS_VB_DESIGNS],
                    (unsigned long long)w[BIKE_ATLAS_VB_REAL],
                    (unsigned long long)w[BIKE_ATLAS_VB_STABLE]);
            csv_num(f, ratio(w[BIKE_ATLAS_VB_STABLE], w[BIKE_ATLAS_VB_REAL]));
            for (q = 0; q < BIKE_ATLAS_NQ; q++) {
                csv_num(f, bike_study_atlas_quantile(
                               c, w + BIKE_ATLAS_VB_HIST + q * h, 0.5));
            }
            fprintf(f, "\n");
        }
    }
    return bike_out_fclose(out, f, name, err);
}

typedef struct atlas_ctx {
    const bike_study_atlas *a;
    const bike_study_atlas_counts *c;
    const char *study;
    double *x, *y; /* [2 (bins + 2)] */
} atlas_ctx;

/* The distributions (density per m/s among the self-stable designs, as
 * steps) above, the fraction self-stable at each speed below. */
static int draw_atlas(void *ctx)
{
    static const int COL[BIKE_ATLAS_NQ] = {BIKE_COL_GREEN, BIKE_COL_BLUE,
                                           BIKE_COL_VERMILLION,
                                           BIKE_COL_PURPLE};
    static const char *const LAB[BIKE_ATLAS_NQ] = {
        "lowest self-stable speed", "weave speed",
        "capsize speed", "band width (from the lowest)"};
    atlas_ctx *x = ctx;
    const bike_study_atlas_counts *c = x->c;
    uint64_t nst = c->data[BIKE_ATLAS_STABLE], real = atlas_real(c);
    const uint64_t *sp = bike_study_atlas_speeds(c);
    double w = c->vmax / (double)c->bins, ymax = 0.0;
    bike_legend_entry e[BIKE_ATLAS_NQ];
    char title[256], count[32];
    size_t k, q, n;
    double lx0, px1;

    for (q = 0; q < BIKE_ATLAS_NQ; q++) {
        e[q] = (bike_legend_entry){BIKE_LEGEND_LINE, COL[q], LAB[q]};
    }
    pladv(0);
    lx0 = 0.99 - bike_plot_legend_width(e, BIKE_ATLAS_NQ);
    px1 = 0.97;
    /* Top: the densities. */
    for (q = 0; q < BIKE_ATLAS_NQ; q++) {
        const uint64_t *hq = bike_study_atlas_hist(c, (int)q);
        for (k = 0; k < c->bins; k++) {
            ymax = fmax(ymax, ratio(hq[k], nst) / w);
        }
    }
    if (!(ymax > 0.0)) {
        ymax = 1.0;
    }
    plvpor(0.09, px1, 0.56, 0.92);
    plwind(0.0, c->vmax, 0.0, 1.08 * ymax);
    plcol0(BIKE_COL_LIGHTGREY);
    plbox("g", 0.0, 0, "g", 0.0, 0);
    plwidth(2.5);
    for (q = 0; q < BIKE_ATLAS_NQ; q++) {
        const uint64_t *hq = bike_study_atlas_hist(c, (int)q);
        for (k = 0, n = 0; k < c->bins; k++) {
            double d = ratio(hq[k], nst) / w;
            x->x[n] = w * (double)k;
            x->y[n++] = d;
            x->x[n] = w * (double)(k + 1);
            x->y[n++] = d;
        }
        plcol0(COL[q]);
        bike_plot_line(x->x, x->y, n);
    }
    plwidth(1.0);
    plcol0(BIKE_COL_FG);
    plbox("bcst", 0.0, 0, "bcnstv", 0.0, 0);
    (void)snprintf(title, sizeof(title),
                   "Atlas %.40s: %s designs, %.4g %% buildable, of "
                   "those %.4g %% self-stable somewhere",
                   x->a->name,
                   bike_text_count(count, sizeof(count),
                                   c->data[BIKE_ATLAS_DESIGNS]),
                   100.0 * ratio(real, c->data[BIKE_ATLAS_DESIGNS]),
                   100.0 * ratio(nst, real));
    pllab("", "self-stable designs [1/(m/s)]", title);
    if (!bike_plot_legend_inside(e, BIKE_ATLAS_NQ)) {
        bike_plot_legend(lx0, 0.92, e, BIKE_ATLAS_NQ);
    }
    /* Bottom: the fraction at each speed. */
    plvpor(0.09, px1, 0.10, 0.46);
    plwind(0.0, c->vmax, 0.0, 100.0);
    plcol0(BIKE_COL_LIGHTGREY);
    plbox("g", 0.0, 0, "g", 0.0, 0);
    for (k = 0; k <= c->bins; k++) {
        x->x[k] = c->vmax * (double)k / (double)c->bins;
        x->y[k] = 100.0 * ratio(sp[k], real);
    }
    plwidth(2.5);
    plcol0(BIKE_COL_GREEN);
    bike_plot_line(x->x, x->y, c->bins + 1);
    plwidth(1.0);
    plcol0(BIKE_COL_FG);
    plbox("bcnst", 0.0, 0, "bcnstv", 0.0, 0);
    pllab("speed [m/s]", "self-stable [% of buildable]", "");
    return BIKE_OK;
}

/* Colour of a value in [0, 1] on viridis, its text black or white. */
static void atlas_cell(double x0, double x1, double y0, double y1, double t,
                       const char *text)
{
    PLFLT fx[4] = {x0, x1, x1, x0}, fy[4] = {y0, y0, y1, y1};

    if (isfinite(t)) {
        plcol1(fmin(1.0, fmax(0.0, t)));
    } else {
        plcol0(BIKE_COL_LIGHTGREY);
    }
    bike_plot_fill(fx, fy, 4);
    plcol0((isfinite(t) && (t < 0.55)) ? BIKE_COL_BG : BIKE_COL_FG);
    plschr(0.0, 0.55);
    plptex(0.5 * (x0 + x1), 0.5 * (y0 + y1) - 0.15, 1.0, 0.0, 0.5, text);
    plschr(0.0, BIKE_PLOT_CHR);
}

/* Each variable a row, its range's bins the columns: left the fraction of
 * buildable designs self-stable somewhere, right the median lowest
 * self-stable speed (colour over [0, vmax], light where lower). */
static int draw_atlas_vars(void *ctx)
{
    atlas_ctx *x = ctx;
    const bike_study_atlas_counts *c = x->c;
    const bike_search_config *cfg = &x->a->search.cfg;
    size_t v, b, nv = c->nvars, nb = c->var_bins, h = c->bins + 2, panel;
    char buf[64], title[256];
    double fmin_ = 1.0, fmax_ = 0.0, mmin = HUGE_VAL, mmax = -HUGE_VAL;

    viridis();
    pladv(0);
    for (v = 0; v < nv; v++) {
        for (b = 0; b < nb; b++) {
            const uint64_t *w = bike_study_atlas_var(c, v, b);
            double f = ratio(w[BIKE_ATLAS_VB_STABLE], w[BIKE_ATLAS_VB_REAL]);
            double m = bike_study_atlas_quantile(
                c, w + BIKE_ATLAS_VB_HIST + BIKE_ATLAS_LOWEST * h, 0.5);
            if (isfinite(f)) {
                fmin_ = fmin(fmin_, f);
                fmax_ = fmax(fmax_, f);
            }
            if (isfinite(m)) {
                mmin = fmin(mmin, m);
                mmax = fmax(mmax, m);
            }
        }
    }
    if (!(fmax_ > fmin_)) {
        fmin_ = fmax_ - 1e-3;
    }
    if (!(mmax > mmin)) {
        mmin = mmax - 1e-3;
    }
    for (panel = 0; panel < 2; panel++) {
        double x0 = (panel == 0) ? 0.09 : 0.545;
        plvpor(x0, x0 + 0.42, 0.08, 0.86);
        plwind(0.0, (double)nb, 0.0, (double)nv);
        for (v = 0; v < nv; v++) {
            double y0 = (double)(nv - 1 - v);
            for (b = 0; b < nb; b++) {
                const uint64_t *w = bike_study_atlas_var(c, v, b);
                double t;
                if (panel == 0) {
                    double f = ratio(w[BIKE_ATLAS_VB_STABLE],
                                     w[BIKE_ATLAS_VB_REAL]);
                    (void)snprintf(buf, sizeof(buf), "%.3f", f);
                    t = (f - fmin_) / (fmax_ - fmin_);
                } else {
                    double m = bike_study_atlas_quantile(
                        c, w + BIKE_ATLAS_VB_HIST + BIKE_ATLAS_LOWEST * h,
                        0.5);
                    (void)snprintf(buf, sizeof(buf), "%.2f", m);
                    t = (mmax - m) / (mmax - mmin);
                }
                atlas_cell((double)b, (double)b + 1.0, y0, y0 + 1.0, t, buf);
            }
            if (panel == 0) {
                (void)snprintf(buf, sizeof(buf), "%s",
                               (strcmp(cfg->var[v].name, "lambda") == 0)
                                   ? "#gl"
                                   : cfg->var[v].name);
                plcol0(BIKE_COL_FG);
                plmtex("lv", 0.8, (y0 + 0.5) / (double)nv, 1.0, buf);
            }
        }
        plcol0(BIKE_COL_FG);
        plbox("bcnst", 0.0, 0, "bc", 0.0, 0);
        pllab("bin of the variable's range (0: its lower bound)", "",
              (panel == 0) ? "fraction of buildable designs self-stable "
                             "somewhere"
                           : "median lowest self-stable speed [m/s]");
    }
    plvpor(0.0, 1.0, 0.0, 1.0);
    plwind(0.0, 1.0, 0.0, 1.0);
    (void)snprintf(title, sizeof(title),
                   "Atlas %.40s: how each variable shifts self-stability "
                   "(%zu bins of each range)",
                   x->a->name, nb);
    plcol0(BIKE_COL_FG);
    plptex(0.5, 0.955, 1.0, 0.0, 0.5, title);
    return BIKE_OK;
}

static int atlas_plots(bike_out *out, const bike_study_file *sf, size_t k,
                       const bike_study_result *r, bike_err *err)
{
    atlas_ctx x;
    char name[96];
    int st;

    memset(&x, 0, sizeof(x));
    x.a = &sf->atlas[k];
    x.c = r->atlas[k];
    x.study = sf->name;
    x.x = malloc(2 * (x.c->bins + 2) * sizeof(double));
    x.y = malloc(2 * (x.c->bins + 2) * sizeof(double));
    if ((x.x == NULL) || (x.y == NULL)) {
        st = bike_err_set(err, BIKE_ENOMEM, "out of memory");
    } else {
        (void)snprintf(name, sizeof(name), "atlas_%s", x.a->name);
        st = bike_plot_save(out, name, BIKE_PLOT_WIDTH, BIKE_PLOT_HEIGHT, 1,
                            1, draw_atlas, &x, err);
    }
    if (st == BIKE_OK) {
        (void)snprintf(name, sizeof(name), "atlas_%s_variables", x.a->name);
        st = bike_plot_save(out, name, BIKE_PLOT_WIDTH, BIKE_PLOT_HEIGHT, 1,
                            1, draw_atlas_vars, &x, err);
    }
    free(x.x);
    free(x.y);
    return st;
}

/* The bin of variable v with the highest (best > 0) or lowest fraction
 * stable. */
static size_t atlas_extreme_bin(const bike_study_atlas_counts *c, size_t v,
                                int best, double *frac)
{
    size_t b, at = 0;
    double f0 = best ? -1.0 : 2.0;

    for (b = 0; b < c->var_bins; b++) {
        const uint64_t *w = bike_study_atlas_var(c, v, b);
        double f = ratio(w[BIKE_ATLAS_VB_STABLE], w[BIKE_ATLAS_VB_REAL]);
        if (isfinite(f) && (best ? (f > f0) : (f < f0))) {
            f0 = f;
            at = b;
        }
    }
    *frac = f0;
    return at;
}

static void doc_quantiles(bike_doc_inline *p, const bike_study_atlas_counts *c,
                          int q)
{
    const uint64_t *hq = bike_study_atlas_hist(c, q);
    double m[3];
    size_t i;
    char buf[3][32];

    for (i = 0; i < 3; i++) {
        m[i] = bike_study_atlas_quantile(c, hq, 0.25 * (double)(i + 1));
        if (isinf(m[i])) {
            (void)snprintf(buf[i], sizeof(buf[i]), "above %g", c->vmax);
        } else {
            (void)snprintf(buf[i], sizeof(buf[i]), "%.2f", m[i]);
        }
    }
    bike_doc_printf(p, "%s %s m/s (quartiles %s and %s; %.3g %% have "
                       "none)",
                    ATLAS_Q_TEXT[q], buf[1], buf[0], buf[2],
                    100.0 * ratio(hq[c->bins + 1],
                                  c->data[BIKE_ATLAS_STABLE]));
}

static void doc_atlas(bike_doc *d, const bike_study_file *sf, size_t k,
                      const bike_study_result *r)
{
    const bike_study_atlas *a = &sf->atlas[k];
    const bike_study_atlas_counts *c = r->atlas[k];
    const bike_search_config *cfg = &a->search.cfg;
    const uint64_t *sp = bike_study_atlas_speeds(c);
    uint64_t n = c->data[BIKE_ATLAS_DESIGNS], real = atlas_real(c);
    uint64_t nst = c->data[BIKE_ATLAS_STABLE];
    bike_doc_inline *p;
    bike_doc_table *t;
    bike_text bt = BIKE_TEXT_INIT;
    bike_stable_set full;
    size_t i, v, kbest = 0, h = c->bins + 2;
    char fig[96], cap[512], cn[32];
    int q;

    bike_doc_heading(d, 3, "Atlas %s: %s designs over the box of %s",
                     a->name, bike_text_count(cn, sizeof(cn), n),
                     a->search.name);
    p = bike_doc_para(d);
    bike_doc_printf(p, "The first %s points of the Halton sequence over "
                       "the %zu variables and bounds of ",
                    cn, cfg->nvars);
    bike_text_path(&bt, a->search_path);
    bike_doc_code(p, "%s", bike_text_str(&bt));
    bike_text_free(&bt);
    bike_study_set_full(&r->atlas_base_set[k], &full);
    bike_text_speed_set(&bt, &full, 3, " ", NULL);
    bike_doc_printf(p, " on its base design (%s, self-stable at %s m/s), "
                       "each judged by its exact stable set over all "
                       "speeds.  %s of them (%.4g %%) are buildable; ",
                    a->search.base.name, bike_text_str(&bt),
                    bike_text_count(cn, sizeof(cn), real),
                    100.0 * ratio(real, n));
    bike_doc_printf(p, "of those, %s (%.4g %%) are self-stable at some "
                       "speed, ",
                    bike_text_count(cn, sizeof(cn), nst),
                    100.0 * ratio(nst, real));
    bike_doc_printf(p, "%s at none",
                    bike_text_count(cn, sizeof(cn),
                                    c->data[BIKE_ATLAS_NONE]));
    bike_text_free(&bt);
    if (c->data[BIKE_ATLAS_FAILED] > 0) {
        bike_doc_printf(p, ", and for %s the stable set could not be "
                           "computed",
                        bike_text_count(cn, sizeof(cn),
                                        c->data[BIKE_ATLAS_FAILED]));
    }
    bike_doc_printf(p, ".");
    if (nst > 0) {
        p = bike_doc_para(d);
        bike_doc_printf(p, "Of the self-stable designs: median ");
        for (q = 0; q < BIKE_ATLAS_NQ; q++) {
            doc_quantiles(p, c, q);
            bike_doc_printf(p, (q + 1 < BIKE_ATLAS_NQ) ? "; " : ".  ");
        }
        for (i = 0; i <= c->bins; i++) {
            if (sp[i] > sp[kbest]) {
                kbest = i;
            }
        }
        bike_doc_printf(p, "The most designs are self-stable at %.3g m/s: "
                           "%.4g %% of the buildable ones (at %g m/s: "
                           "%.4g %%).",
                        c->vmax * (double)kbest / (double)c->bins,
                        100.0 * ratio(sp[kbest], real), c->vmax,
                        100.0 * ratio(sp[c->bins], real));
    }
    (void)snprintf(fig, sizeof(fig), "atlas_%s", a->name);
    (void)snprintf(cap, sizeof(cap),
                   "Above: how the lowest self-stable speed, the weave and "
                   "capsize speeds and the width of the stable band from "
                   "the lowest speed are distributed over the self-stable "
                   "designs (per m/s; values above %g m/s are counted but "
                   "not drawn).  Below: the fraction of buildable designs "
                   "self-stable at each speed.  Counts: atlas_%s.csv and "
                   "atlas_%s_speeds.csv.",
                   c->vmax, a->name, a->name);
    bike_doc_figure(d, fig, fig, cap);
    p = bike_doc_para(d);
    bike_doc_printf(p, "How each variable shifts them: the fraction of the "
                       "buildable designs self-stable somewhere and the "
                       "median lowest self-stable speed in the lowest and "
                       "the highest %g %% of its range, and its best and "
                       "worst bin by that fraction (all %zu bins: ",
                    100.0 / (double)c->var_bins, c->var_bins);
    bike_doc_code(p, "atlas_%s_variables.csv", a->name);
    bike_doc_printf(p, ").");
    t = bike_doc_table_head(d, "lrrrrll", "variable", "range",
                            "self-stable (low end)", "(high end)",
                            "median lowest speed (low / high end) [m/s]",
                            "best bin", "worst bin", NULL);
    for (v = 0; v < c->nvars; v++) {
        const bike_search_var *var = &cfg->var[v];
        const uint64_t *w0 = bike_study_atlas_var(c, v, 0);
        const uint64_t *w1 = bike_study_atlas_var(c, v, c->var_bins - 1);
        double fb, fw, lo, hi;
        size_t bb = atlas_extreme_bin(c, v, 1, &fb);
        size_t bw = atlas_extreme_bin(c, v, 0, &fw);
        shown sh;
        var_shown(var, &sh);
        bike_doc_row(t);
        bike_doc_cellf(t, "%s", var->name);
        bike_doc_cellf(t, "%.4g to %.4g%s", sh.scale * var->lo,
                       sh.scale * var->hi, sh.after);
        bike_doc_cellf(t, "%.3f", ratio(w0[BIKE_ATLAS_VB_STABLE],
                                        w0[BIKE_ATLAS_VB_REAL]));
        bike_doc_cellf(t, "%.3f", ratio(w1[BIKE_ATLAS_VB_STABLE],
                                        w1[BIKE_ATLAS_VB_REAL]));
        bike_doc_cellf(
            t, "%.2f / %.2f",
            bike_study_atlas_quantile(c, w0 + BIKE_ATLAS_VB_HIST, 0.5),
            bike_study_atlas_quantile(c, w1 + BIKE_ATLAS_VB_HIST, 0.5));
        atlas_var_bin(var, c->var_bins, bb, &lo, &hi);
        bike_doc_cellf(t, "%.4g to %.4g: %.3f", sh.scale * lo, sh.scale * hi,
                       fb);
        atlas_var_bin(var, c->var_bins, bw, &lo, &hi);
        bike_doc_cellf(t, "%.4g to %.4g: %.3f", sh.scale * lo, sh.scale * hi,
                       fw);
    }
    (void)h;
    (void)snprintf(fig, sizeof(fig), "atlas_%s_variables", a->name);
    (void)snprintf(cap, sizeof(cap),
                   "Each variable (a row) cut into %zu bins of its range "
                   "(columns, its lower bound at the left): the fraction of "
                   "buildable designs self-stable somewhere (left; colour "
                   "from the lowest to the highest fraction shown, light: "
                   "high) and the median lowest self-stable speed (right; "
                   "light: low).",
                   c->var_bins);
    bike_doc_figure(d, fig, fig, cap);
}

static bike_json *counts_json(const uint64_t *h, size_t n)
{
    bike_json *a = bike_json_array();
    size_t i;

    for (i = 0; i < n; i++) {
        bike_json_push(a, bike_json_num((double)h[i]));
    }
    return a;
}

static bike_json *atlas_json(const bike_study_file *sf, size_t k,
                             const bike_study_result *r)
{
    const bike_study_atlas *a = &sf->atlas[k];
    const bike_study_atlas_counts *c = r->atlas[k];
    bike_json *o = bike_json_object(), *hs, *vars;
    char buf[96];
    size_t q, v, b, h = c->bins + 2;

    bike_json_put_str(o, "name", a->name);
    bike_json_put_str(o, "search", a->search_path);
    bike_json_put_str(o, "sample", "halton");
    bike_json_put_num(o, "designs", (double)c->data[BIKE_ATLAS_DESIGNS]);
    bike_json_put_num(o, "vmax", c->vmax);
    bike_json_put_size(o, "bins", c->bins);
    bike_json_put_size(o, "var_bins", c->var_bins);
    bike_json_put(o, "base_stable_intervals", set_json(&r->atlas_base_set[k]));
    bike_json_put_num(o, "unrealizable", (double)c->data[BIKE_ATLAS_UNREAL]);
    bike_json_put_num(o, "failed", (double)c->data[BIKE_ATLAS_FAILED]);
    bike_json_put_num(o, "none", (double)c->data[BIKE_ATLAS_NONE]);
    bike_json_put_num(o, "stable", (double)c->data[BIKE_ATLAS_STABLE]);
    (void)snprintf(buf, sizeof(buf), "atlas_%s", a->name);
    bike_json_put_str(o, "figure", buf);
    hs = bike_json_put(o, "histograms", bike_json_object());
    for (q = 0; q < BIKE_ATLAS_NQ; q++) {
        bike_json_put(hs, ATLAS_Q_KEY[q],
                      counts_json(bike_study_atlas_hist(c, (int)q), h));
    }
    bike_json_put(o, "stable_at_speed",
                  counts_json(bike_study_atlas_speeds(c), c->bins + 1));
    vars = bike_json_put(o, "variables", bike_json_array());
    for (v = 0; v < c->nvars; v++) {
        bike_json *vo = bike_json_object(), *bins;
        const bike_search_var *var = &a->search.cfg.var[v];
        double range[2] = {var->lo, var->hi};
        bike_json_put_str(vo, "variable", var->name);
        bike_json_put(vo, "range", bike_json_nums(range, 2));
        bins = bike_json_put(vo, "bins", bike_json_array());
        for (b = 0; b < c->var_bins; b++) {
            const uint64_t *w = bike_study_atlas_var(c, v, b);
            bike_json *bo = bike_json_object();
            bike_json_put_num(bo, "designs", (double)w[BIKE_ATLAS_VB_DESIGNS]);
            bike_json_put_num(bo, "buildable", (double)w[BIKE_ATLAS_VB_REAL]);
            bike_json_put_num(bo, "stable", (double)w[BIKE_ATLAS_VB_STABLE]);
            for (q = 0; q < BIKE_ATLAS_NQ; q++) {
                bike_json_put(bo, ATLAS_Q_KEY[q],
                              counts_json(w + BIKE_ATLAS_VB_HIST + q * h, h));
            }
            bike_json_push(bins, bo);
        }
        bike_json_push(vars, vo);
    }
    return o;
}

bike_json *bike_report_study_json(const bike_study_result *r,
                                  const char *cfg_path, const char *outdir)
{
    const bike_study_file *sf = r->sf;
    bike_json *o = bike_json_object(), *a;
    size_t k;

    bike_json_put_str(o, "name", sf->name);
    bike_json_put_str(o, "config", cfg_path);
    if (sf->has_base) {
        bike_json_put_str(o, "base", sf->base_path);
        bike_json_put(o, "base_stable_intervals", set_json(&r->base_set));
    }
    bike_json_put_size(o, "jobs", r->njobs);
    a = bike_json_put(o, "sweeps", bike_json_array());
    for (k = 0; k < sf->nsweeps; k++) {
        bike_json_push(a, sweep_json(sf, k, r));
    }
    a = bike_json_put(o, "maps", bike_json_array());
    for (k = 0; k < sf->nmaps; k++) {
        bike_json_push(a, map_json(sf, k, r));
    }
    a = bike_json_put(o, "fronts", bike_json_array());
    for (k = 0; k < sf->nfronts; k++) {
        bike_json_push(a, front_json(sf, k, r));
    }
    if (sf->natlases > 0) {
        a = bike_json_put(o, "atlases", bike_json_array());
        for (k = 0; k < sf->natlases; k++) {
            bike_json_push(a, atlas_json(sf, k, r));
        }
    }
    if (outdir != NULL) {
        bike_json_put_str(o, "out", outdir);
    }
    return o;
}
