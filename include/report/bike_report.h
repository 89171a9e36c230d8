/* bike_report.h: figures (PLplot with its cairo drivers) and the shared
 * pieces of reports.
 *
 * A figure is a draw callback run once per output format: bike_plot_save
 * writes NAME.png, NAME.svg and NAME.pdf into a result folder (bike_out),
 * each with a white background, the palette below and legible fonts.  The
 * callback issues plain PLplot calls (pladv, plvpor, plwind, plbox, ...).
 * Only report_*.c files include plplot.h.
 */
#ifndef BIKE_REPORT_H
#define BIKE_REPORT_H

#include <stddef.h>

#include "bike_err.h"
#include "bike_io.h"

typedef int (*bike_plot_draw_fn)(void *ctx);

/* Output formats of bike_plot_save (bit mask). */
enum { BIKE_PLOT_PNG = 1, BIKE_PLOT_SVG = 2, BIKE_PLOT_PDF = 4 };
#define BIKE_PLOT_ALL (BIKE_PLOT_PNG | BIKE_PLOT_SVG | BIKE_PLOT_PDF)

/* Default figure size [px at 100 dpi]. */
#define BIKE_PLOT_WIDTH 1200
#define BIKE_PLOT_HEIGHT 800

/* Renders draw(ctx) into NAME.png / .svg / .pdf inside out's staging folder.
 * subpages: number of panels (columns x rows) for plssub, 1 x 1 usually. */
int bike_plot_save(bike_out *out, const char *name, int width, int height,
                   int nx, int ny, int formats, bike_plot_draw_fn draw,
                   void *ctx, bike_err *err);

/* Palette (cmap0 indices) set up by bike_plot_save: colour-blind safe
 * (Okabe & Ito 2008) plus greys for shading. */
enum {
    BIKE_COL_BG = 0,     /* white */
    BIKE_COL_FG = 1,     /* black: axes, text */
    BIKE_COL_ORANGE = 2,
    BIKE_COL_SKY = 3,
    BIKE_COL_GREEN = 4,
    BIKE_COL_YELLOW = 5,
    BIKE_COL_BLUE = 6,
    BIKE_COL_VERMILLION = 7,
    BIKE_COL_PURPLE = 8,
    BIKE_COL_GREY = 9,
    BIKE_COL_SHADE = 10, /* light green shading of stable ranges */
    BIKE_COL_LIGHTGREY = 11,
    BIKE_COL_SHADE2 = 12 /* light orange shading */
};
#define BIKE_NCOLORS 13

/* Colour for series i of a multi-series plot (cycles the palette). */
int bike_plot_series_color(size_t i);

/* Shades [x0, x1] x [y0, y1] with colour col (clipped to the window). */
void bike_plot_shade(double x0, double x1, double y0, double y1, int col);

/* A legend entry: a dot/symbol, a line or a filled box in colour col. */
typedef enum bike_legend_kind {
    BIKE_LEGEND_DOT,
    BIKE_LEGEND_LINE,
    BIKE_LEGEND_DASH,
    BIKE_LEGEND_BOX,
    BIKE_LEGEND_CROSS,
    BIKE_LEGEND_CIRCLE
} bike_legend_kind;

typedef struct bike_legend_entry {
    bike_legend_kind kind;
    int col;
    const char *label;
} bike_legend_entry;

/* Draws a framed legend in the normalized viewport box [x0, x1] x [y0, y1]
 * of the current subpage (e.g. 0.80, 0.99, 0.55, 0.90 to the right of a
 * plot); rows from the top.  Leaves the viewport and window changed. */
void bike_plot_legend(double x0, double x1, double y0, double y1,
                      const bike_legend_entry *e, size_t n);

/* Real-part axes of eigenvalue figures stop at -BIKE_PLOT_CLIP_FACTOR times
 * the largest growth rate (at least BIKE_PLOT_CLIP_MIN 1/s), so that the
 * region near Re = 0, where stability is decided, stays readable; the fast
 * caster root beyond is clipped (it is in the CSV). */
#define BIKE_PLOT_CLIP_FACTOR 5.0
#define BIKE_PLOT_CLIP_MIN 5.0

/* Character height scale used for titles and labels (plschr). */
#define BIKE_PLOT_CHR 0.85

/* ---- eigenvalues over speed ------------------------------------------- */

#include "bike_eig.h"

typedef struct bike_eig_table {
    size_t n;              /* speeds */
    const double *v;       /* [n] m/s */
    const double *re;      /* [4 n] 1/s, ordered as bike_eig_sort */
    const double *im;      /* [4 n] rad/s */
    const bike_mode *mode; /* [4 n] */
} bike_eig_table;

/* eigenvalues.csv: speed, then re/im/mode of each eigenvalue. */
int bike_report_eig_csv(bike_out *out, const char *name,
                        const bike_eig_table *t, bike_err *err);

/* Real parts (dots) over imaginary parts against speed, stable range(s)
 * shaded, weave and capsize speeds marked (NAN: none), title with the
 * design name. Writes NAME.png/.svg/.pdf. */
int bike_report_eig_plot(bike_out *out, const char *name,
                         const char *design_name, const bike_eig_table *t,
                         const bike_stable_set *set, double weave_speed,
                         double capsize_speed, bike_err *err);

/* ---- several designs (owned by the integrator; report_eig.c and
 * report_geom.c) -------------------------------------------------------- */

typedef struct bike_eig_series {
    const char *label;     /* design name for the legend */
    bike_eig_table t;      /* eigenvalues over speed */
    bike_stable_set set;   /* its stable speed set (shaded/marked) */
} bike_eig_series;

/* Real parts of the eigenvalues of n designs against speed, one colour per
 * design, each stable range marked as a bar under the axis. */
int bike_report_eig_overlay(bike_out *out, const char *name,
                            const char *title, const bike_eig_series *s,
                            size_t n, bike_err *err);

/* Side view to scale of n designs, one panel each (side by side): wheels,
 * rear frame and fork lines, steer axis to the ground with the trail
 * marked, mass centres as quartered circles with their masses, the total
 * mass centre; metres on both axes, equal aspect. */
int bike_report_geometry(bike_out *out, const char *name, const char *title,
                         const bike_design *d, size_t n, bike_err *err);

#endif
