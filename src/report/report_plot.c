/* report_plot.c: figure output through PLplot's cairo drivers (pngcairo,
 * svgcairo, pdfcairo), one stream per format, atomically staged. */
#define _POSIX_C_SOURCE 200809L
#include "bike_report.h"

#include <math.h>
#include <plplot.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>
#include <time.h>

/* Okabe & Ito (2008) colour-blind safe palette, and shading greys. */
static const PLINT RED[BIKE_NCOLORS] = {255, 0, 230, 86, 0, 240, 0,
                                         213, 204, 120, 214, 225, 253};
static const PLINT GRN[BIKE_NCOLORS] = {255, 0, 159, 180, 158, 228, 114,
                                         94, 121, 120, 240, 225, 226};
static const PLINT BLU[BIKE_NCOLORS] = {255, 0, 0, 233, 115, 66, 178,
                                         0, 167, 120, 214, 225, 200};

int bike_plot_series_color(size_t i)
{
    static const int CYCLE[] = {BIKE_COL_BLUE, BIKE_COL_VERMILLION,
                                BIKE_COL_GREEN, BIKE_COL_ORANGE,
                                BIKE_COL_PURPLE, BIKE_COL_SKY,
                                BIKE_COL_FG, BIKE_COL_YELLOW};
    return CYCLE[i % (sizeof(CYCLE) / sizeof(CYCLE[0]))];
}

void bike_plot_shade(double x0, double x1, double y0, double y1, int col)
{
    PLFLT xs[4], ys[4];

    xs[0] = x0;
    xs[1] = x1;
    xs[2] = x1;
    xs[3] = x0;
    ys[0] = y0;
    ys[1] = y0;
    ys[2] = y1;
    ys[3] = y1;
    plcol0(col);
    plfill(4, xs, ys);
    plcol0(BIKE_COL_FG);
}

void bike_plot_legend(double x0, double x1, double y0, double y1,
                      const bike_legend_entry *e, size_t n)
{
    static const PLINT DASH_MARK[1] = {1500}, DASH_SPACE[1] = {1500};
    PLFLT row = 1.0 / ((double)n + 0.6);
    PLFLT bx[4] = {0.0, 1.0, 1.0, 0.0}, by[4] = {0.0, 0.0, 1.0, 1.0};
    size_t i;

    if (n == 0) {
        return;
    }
    /* Height follows the number of rows; keep the box at the top. */
    {
        double h = fmin(y1 - y0, 0.055 * ((double)n + 0.6));
        y0 = y1 - h;
    }
    plvpor(x0, x1, y0, y1);
    plwind(0.0, 1.0, 0.0, 1.0);
    plcol0(BIKE_COL_BG);
    plfill(4, bx, by);
    plcol0(BIKE_COL_FG);
    plbox("bc", 0.0, 0, "bc", 0.0, 0);
    plschr(0.0, 0.8);
    for (i = 0; i < n; i++) {
        PLFLT y = 1.0 - row * ((double)i + 0.8);
        PLFLT lx[2] = {0.05, 0.22}, ly[2] = {y, y};
        PLFLT px = 0.135, py = y;
        plcol0(e[i].col);
        switch (e[i].kind) {
        case BIKE_LEGEND_DOT:
            plssym(0.0, 1.0);
            plsym(1, &px, &py, 850);
            break;
        case BIKE_LEGEND_LINE:
            plwidth(2.0);
            plline(2, lx, ly);
            plwidth(1.0);
            break;
        case BIKE_LEGEND_DASH:
            plstyl(1, DASH_MARK, DASH_SPACE);
            plline(2, lx, ly);
            pllsty(1);
            break;
        case BIKE_LEGEND_BOX: {
            PLFLT fx[4] = {0.05, 0.22, 0.22, 0.05};
            PLFLT fy[4] = {y - 0.3 * row, y - 0.3 * row, y + 0.3 * row,
                           y + 0.3 * row};
            plfill(4, fx, fy);
            break;
        }
        case BIKE_LEGEND_CROSS:
            /* plpoin codes: 5 is an x, 4 a circle (plsym's Hershey codes
             * 5 and 4 are letters). */
            plssym(0.0, 1.2);
            plpoin(1, &px, &py, 5);
            break;
        default:
            plssym(0.0, 1.2);
            plpoin(1, &px, &py, 4);
            break;
        }
        plcol0(BIKE_COL_FG);
        plptex(0.27, y, 1.0, 0.0, 0.0, e[i].label);
    }
    plschr(0.0, BIKE_PLOT_CHR);
    plssym(0.0, 1.0);
}

/* cairo 1.16 (Debian 12) stamps each PDF with the current time and ignores
 * SOURCE_DATE_EPOCH.  To keep results bit for bit reproducible, the
 * 14-digit date after "/CreationDate (D:" is overwritten in place (same
 * length, so the cross-reference offsets stay valid) with
 * SOURCE_DATE_EPOCH when it is set, else with 2000-01-01 00:00:00 UTC. */
static int pdf_fix_date(const char *path)
{
    static const char KEY[] = "/CreationDate (D:";
    char stamp[16] = "20000101000000";
    const char *sde = getenv("SOURCE_DATE_EPOCH");
    FILE *f = fopen(path, "r+b");
    char *buf, *hit;
    long size;
    int st = BIKE_OK;

    if (f == NULL) {
        return BIKE_EIO;
    }
    if (sde != NULL) {
        char *end;
        long long t = strtoll(sde, &end, 10);
        time_t tt = (time_t)t;
        struct tm tmv;
        if ((*end == '\0') && (t >= 0) && (gmtime_r(&tt, &tmv) != NULL)) {
            (void)strftime(stamp, sizeof(stamp), "%Y%m%d%H%M%S", &tmv);
        }
    }
    if ((fseek(f, 0, SEEK_END) != 0) || ((size = ftell(f)) <= 0) ||
        (fseek(f, 0, SEEK_SET) != 0)) {
        fclose(f);
        return BIKE_EIO;
    }
    buf = malloc((size_t)size + 1);
    if (buf == NULL) {
        fclose(f);
        return BIKE_ENOMEM;
    }
    if (fread(buf, 1, (size_t)size, f) != (size_t)size) {
        st = BIKE_EIO;
    } else {
        buf[size] = '\0';
        /* The info dictionary is plain text near the end of the file. */
        hit = NULL;
        {
            long i;
            for (i = size - (long)sizeof(KEY); i >= 0; i--) {
                if (memcmp(buf + i, KEY, sizeof(KEY) - 1) == 0) {
                    hit = buf + i + sizeof(KEY) - 1;
                    break;
                }
            }
        }
        if ((hit != NULL) && (hit + 14 <= buf + size)) {
            long off = (long)(hit - buf);
            if ((fseek(f, off, SEEK_SET) != 0) ||
                (fwrite(stamp, 1, 14, f) != 14)) {
                st = BIKE_EIO;
            }
        }
    }
    free(buf);
    if (fclose(f) != 0) {
        st = BIKE_EIO;
    }
    return st;
}

/* PLplot ends the process on an internal error (plexit calls exit after
 * the handler).  The handler below at least keeps the promise that nothing
 * half-written is left: it removes the staging folder of the result being
 * written and names the figure.  PLplot itself is one global state, not
 * thread-safe, so figures are drawn from one thread and one static
 * pointer is enough. */
static bike_out *plot_out = NULL;
static const char *plot_file = NULL;

static int plot_exit_handler(const char *msg)
{
    fprintf(stderr, "bikedesign: figure %s: PLplot error: %s; nothing was "
                    "written\n",
            (plot_file != NULL) ? plot_file : "?", msg);
    if (plot_out != NULL) {
        bike_out_abort(plot_out);
        plot_out = NULL;
    }
    return 1; /* exit status: the work failed */
}

/* 1 if PLplot has the output device dev (its cairo driver is installed). */
static int have_device(const char *dev)
{
    enum { MAXDEV = 128 };
    const char *menu[MAXDEV], *names[MAXDEV];
    const char **pm = menu, **pn = names;
    int n = MAXDEV, i;

    plgDevs(&pm, &pn, &n);
    for (i = 0; i < n; i++) {
        if ((pn[i] != NULL) && (strcmp(pn[i], dev) == 0)) {
            return 1;
        }
    }
    return 0;
}

int bike_plot_save(bike_out *out, const char *name, int width, int height,
                   int nx, int ny, int formats, bike_plot_draw_fn draw,
                   void *ctx, bike_err *err)
{
    static const struct {
        int flag;
        const char *dev;
        const char *ext;
    } FMT[] = {{BIKE_PLOT_PNG, "pngcairo", "png"},
               {BIKE_PLOT_SVG, "svgcairo", "svg"},
               {BIKE_PLOT_PDF, "pdfcairo", "pdf"}};
    size_t i;

    for (i = 0; i < sizeof(FMT) / sizeof(FMT[0]); i++) {
        char file[256];
        PLINT strm;
        int st;
        if ((formats & FMT[i].flag) == 0) {
            continue;
        }
        (void)snprintf(file, sizeof(file), "%s.%s", name, FMT[i].ext);
        plot_out = out;
        plot_file = file;
        plsexit(plot_exit_handler);
        if (!have_device(FMT[i].dev)) {
            plot_out = NULL;
            return bike_err_set(err, BIKE_EFAIL,
                                "%s: PLplot has no %s device (is "
                                "plplot-driver-cairo installed?)",
                                file, FMT[i].dev);
        }
        plmkstrm(&strm);
        if (strm < 0) {
            return bike_err_set(err, BIKE_EIO, "PLplot: no free stream");
        }
        plsdev(FMT[i].dev);
        plsfnam(bike_out_path(out, file));
        plscmap0(RED, GRN, BLU, BIKE_NCOLORS);
        if (FMT[i].flag == BIKE_PLOT_PNG) {
            plspage(0.0, 0.0, width, height, 0, 0);
        } else {
            /* Vector formats: same aspect, in points (72 per inch). */
            plspage(72.0, 72.0, (PLINT)(width * 0.72),
                    (PLINT)(height * 0.72), 0, 0);
        }
        plssub(nx, ny);
        plinit();
        plfontld(1);
        plschr(0.0, BIKE_PLOT_CHR);
        plcol0(BIKE_COL_FG);
        st = draw(ctx);
        plend1();
        plot_out = NULL;
        plot_file = NULL;
        if (st != BIKE_OK) {
            return bike_err_set(err, st, "%s: figure could not be drawn",
                                file);
        }
        if ((FMT[i].flag == BIKE_PLOT_PDF) &&
            (pdf_fix_date(bike_out_path(out, file)) != BIKE_OK)) {
            return bike_err_set(err, BIKE_EIO, "%s: cannot write", file);
        }
    }
    return BIKE_OK;
}
