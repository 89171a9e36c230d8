/* cmd_compare.c: `bikedesign compare A.json B.json ...`: the self-stable
 * speeds, weave frequency, mass and mass centre of several designs side by
 * side, the parameters that differ from the first design, and with --out
 * an overlaid eigenvalue plot, geometry drawings and compare.md. */
#include "bike_cli.h"
#include "bike_eig.h"
#include "bike_io.h"
#include "bike_model.h"
#include "bike_numeric.h"
#include "bike_params.h"
#include "bike_report.h"

#include <cjson/cJSON.h>
#include <math.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

static const char USAGE[] =
    "bikedesign compare A.json B.json... [--from 0] [--to 10]\n"
    "                         [--points 1001] [--out DIR] [--json]";

static const double TWO_PI = 2.0 * BIKE_PI;

static void help(void)
{
    printf("Usage: %s\n\n"
           "Compares designs: for each one the exact self-stable speed "
           "intervals\n(as `bikedesign eig`), weave and capsize speeds, the "
           "weave frequency at\nthe lowest stable speed, total mass and mass "
           "centre (xT, zT; z down),\nand the parameters that differ from "
           "the first design.\n\n"
           "  --from V     lowest speed [m/s] (default 0, >= 0)\n"
           "  --to V       highest speed [m/s] (default 10)\n"
           "  --points N   speeds of the eigenvalue plot (default 1001)\n"
           "  --out DIR    write compare.md, compare.json, "
           "eigenvalues_overlay.png\n"
           "               and geometry_N.png, one per design (also .svg, .pdf)\n"
           "  --json       print the result as one JSON object on stdout\n"
           "  --help       this text\n\n"
           "Exit: 0 ok, 2 bad usage or input.\n",
           USAGE);
}

typedef struct item {
    const char *path;
    bike_design d;
    bike_model m;
    bike_stable_set set; /* exact set, intervals meeting [from, to] */
    double weave, capsize, lowest;
    double weave_im;     /* |Im| of the weave pair at `lowest` [rad/s] */
    double mass, xT, zT;
    double *re, *im;     /* [4 points] for the overlay */
    bike_mode *mode;
} item;

/* Intervals as text, "[0.684, 4.292]" style, into buf. */
static const char *intervals_text(char *buf, size_t cap,
                                  const bike_stable_set *s)
{
    size_t i, pos = 0;
    int n;

    buf[0] = '\0';
    if (s->n == 0) {
        (void)snprintf(buf, cap, "none");
        return buf;
    }
    for (i = 0; i < s->n; i++) {
        if (isinf(s->iv[i].hi)) {
            n = snprintf(buf + pos, cap - pos, "%s[%.3f, inf)",
                         (i > 0) ? " " : "", s->iv[i].lo);
        } else {
            n = snprintf(buf + pos, cap - pos, "%s[%.3f, %.3f]",
                         (i > 0) ? " " : "", s->iv[i].lo, s->iv[i].hi);
        }
        if ((n < 0) || ((size_t)n >= cap - pos)) {
            break;
        }
        pos += (size_t)n;
    }
    return buf;
}

static const char *fmt_speed(char *buf, size_t cap, double x)
{
    if (isfinite(x)) {
        (void)snprintf(buf, cap, "%.3f", x);
    } else {
        (void)snprintf(buf, cap, "none");
    }
    return buf;
}

/* The same set as `bikedesign eig`: exact over [0, inf), the intervals
 * that meet [from, to] kept with their true ends. */
static int analyse(item *it, bike_eig_ws *ws, double from, double to,
                   bike_err *err)
{
    bike_stable_set full;
    double A[16], re[4], im[4];
    bike_mode mode[4];
    size_t i;
    int st;

    st = bike_eig_stable_exact(&it->m, 0.0, HUGE_VAL, &full, err);
    if (st != BIKE_OK) {
        return st;
    }
    it->set.n = 0;
    for (i = 0; i < full.n; i++) {
        if ((full.iv[i].hi > from) && (full.iv[i].lo < to)) {
            it->set.iv[it->set.n++] = full.iv[i];
        }
    }
    it->weave = bike_eig_weave_speed(&it->set);
    it->capsize = bike_eig_capsize_speed(&it->set);
    it->lowest = bike_eig_lowest_stable(&it->set);
    it->weave_im = nan("");
    if (isfinite(it->lowest)) {
        bike_model_A(&it->m, it->lowest, A);
        st = bike_eig_values(ws, A, re, im);
        if (st != BIKE_OK) {
            return bike_err_set(err, st, "eigenvalues at %g m/s failed",
                                it->lowest);
        }
        bike_eig_sort(re, im, mode);
        it->weave_im = (mode[0] == BIKE_MODE_WEAVE) ? fabs(im[0]) : 0.0;
    }
    it->mass = bike_params_total_mass(&it->d.p);
    bike_params_total_com(&it->d.p, &it->xT, &it->zT);
    return BIKE_OK;
}

static int differs(const item *a, const item *b, size_t k)
{
    return bike_params_get(&a->d.p, k) != bike_params_get(&b->d.p, k);
}

static void print_table(FILE *f, const item *it, size_t n)
{
    const bike_param_info *tab = bike_params_table();
    char b1[256], b2[32], b3[32], b4[32];
    size_t i, k;

    fprintf(f, "%-16s %-26s %8s %8s %8s %9s %8s %7s %7s\n", "design",
            "self-stable [m/s]", "weave", "capsize", "lowest", "f_w [Hz]",
            "m [kg]", "xT [m]", "zT [m]");
    for (i = 0; i < n; i++) {
        fprintf(f, "%-16s %-26s %8s %8s %8s ", it[i].d.name,
                intervals_text(b1, sizeof(b1), &it[i].set),
                fmt_speed(b2, sizeof(b2), it[i].weave),
                fmt_speed(b3, sizeof(b3), it[i].capsize),
                fmt_speed(b4, sizeof(b4), it[i].lowest));
        if (isfinite(it[i].weave_im)) {
            fprintf(f, "%9.4f ", it[i].weave_im / TWO_PI);
        } else {
            fprintf(f, "%9s ", "-");
        }
        fprintf(f, "%8.3f %7.4f %7.4f\n", it[i].mass, it[i].xT, it[i].zT);
    }
    for (i = 1; i < n; i++) {
        int any = 0;
        fprintf(f, "%s differs from %s in:", it[i].d.name, it[0].d.name);
        for (k = 0; k < BIKE_NPARAMS; k++) {
            if (differs(&it[0], &it[i], k)) {
                fprintf(f, "%s %s %.6g -> %.6g %s", any ? "," : "",
                        tab[k].name, bike_params_get(&it[0].d.p, k),
                        bike_params_get(&it[i].d.p, k), tab[k].unit);
                any = 1;
            }
        }
        fprintf(f, "%s\n", any ? "" : " nothing");
    }
}

static cJSON *result_json(const item *it, size_t n, double from, double to)
{
    const bike_param_info *tab = bike_params_table();
    cJSON *o = cJSON_CreateObject(), *arr = cJSON_CreateArray();
    size_t i, k;

    cJSON_AddNumberToObject(o, "from", from);
    cJSON_AddNumberToObject(o, "to", to);
    for (i = 0; i < n; i++) {
        cJSON *d = cJSON_CreateObject(), *diff = cJSON_CreateObject();
        cJSON_AddStringToObject(d, "design", it[i].d.name);
        cJSON_AddStringToObject(d, "file", it[i].path);
        cJSON_AddItemToObject(d, "stable_intervals",
                              bike_cli_json_intervals(&it[i].set, 0));
        cJSON_AddItemToObject(d, "weave_speed", bike_cli_json_num(it[i].weave));
        cJSON_AddItemToObject(d, "capsize_speed",
                              bike_cli_json_num(it[i].capsize));
        cJSON_AddItemToObject(d, "lowest_stable_speed",
                              bike_cli_json_num(it[i].lowest));
        cJSON_AddItemToObject(d, "weave_frequency_at_lowest",
                              bike_cli_json_num(it[i].weave_im));
        cJSON_AddItemToObject(d, "weave_frequency_at_lowest_hz",
                              bike_cli_json_num(it[i].weave_im / TWO_PI));
        cJSON_AddNumberToObject(d, "total_mass", it[i].mass);
        cJSON_AddNumberToObject(d, "xT", it[i].xT);
        cJSON_AddNumberToObject(d, "zT", it[i].zT);
        for (k = 0; k < BIKE_NPARAMS; k++) {
            if (differs(&it[0], &it[i], k)) {
                cJSON_AddNumberToObject(diff, tab[k].name,
                                        bike_params_get(&it[i].d.p, k));
            }
        }
        cJSON_AddItemToObject(d, "differs_from_first", diff);
        cJSON_AddItemToArray(arr, d);
    }
    cJSON_AddItemToObject(o, "designs", arr);
    return o;
}

/* compare.md: the table, the differing parameters, the figures. */
static char *markdown(const item *it, size_t n, double from, double to,
                      const char *overlay_note, size_t ngeom,
                      const char *geom_note)
{
    const bike_param_info *tab = bike_params_table();
    size_t cap = 8192 + n * 2048 + BIKE_NPARAMS * (n + 1) * 48, pos = 0;
    size_t i, k;
    char *s = malloc(cap), b1[256], b2[32], b3[32], b4[32];
    int any = 0;

    if (s == NULL) {
        return NULL;
    }
#define OUT(...)                                                       \
    do {                                                               \
        int n_ = snprintf(s + pos, cap - pos, __VA_ARGS__);            \
        if ((n_ > 0) && ((size_t)n_ < cap - pos)) {                    \
            pos += (size_t)n_;                                         \
        }                                                              \
    } while (0)
    OUT("# Comparison of %zu designs\n\n", n);
    OUT("Linearized Whipple-Carvallo model (Meijaard et al. 2007). "
        "Self-stable speeds are exact (Routh-Hurwitz conditions of the "
        "characteristic polynomial), listed where they meet %g to %g m/s. "
        "f_w is the weave frequency |Im(lambda)|/(2 pi) at the lowest "
        "stable speed; the mass centre is in the benchmark frame (x forward "
        "from the rear contact, z down).\n\n",
        from, to);
    OUT("| design | file | self-stable [m/s] | weave [m/s] | capsize [m/s] "
        "| lowest [m/s] | f_w [Hz] | mass [kg] | xT [m] | zT [m] |\n");
    OUT("|---|---|---|---|---|---|---|---|---|---|\n");
    for (i = 0; i < n; i++) {
        OUT("| %s | `%s` | %s | %s | %s | %s | ", it[i].d.name, it[i].path,
            intervals_text(b1, sizeof(b1), &it[i].set),
            fmt_speed(b2, sizeof(b2), it[i].weave),
            fmt_speed(b3, sizeof(b3), it[i].capsize),
            fmt_speed(b4, sizeof(b4), it[i].lowest));
        if (isfinite(it[i].weave_im)) {
            OUT("%.4f | ", it[i].weave_im / TWO_PI);
        } else {
            OUT("- | ");
        }
        OUT("%.3f | %.4f | %.4f |\n", it[i].mass, it[i].xT, it[i].zT);
    }
    OUT("\n## Parameters that differ from %s\n\n", it[0].d.name);
    for (k = 0; k < BIKE_NPARAMS; k++) {
        for (i = 1; i < n; i++) {
            if (differs(&it[0], &it[i], k)) {
                break;
            }
        }
        if (i == n) {
            continue;
        }
        if (!any) {
            OUT("| parameter | unit |");
            for (i = 0; i < n; i++) {
                OUT(" %s |", it[i].d.name);
            }
            OUT("\n|---|---|");
            for (i = 0; i < n; i++) {
                OUT("---:|");
            }
            OUT("\n");
            any = 1;
        }
        OUT("| %s | %s |", tab[k].name, tab[k].unit);
        for (i = 0; i < n; i++) {
            OUT(" %.6g%s |", bike_params_get(&it[i].d.p, k),
                (i > 0) && differs(&it[0], &it[i], k) ? " *" : "");
        }
        OUT("\n");
    }
    if (!any) {
        OUT("None: all designs have the same parameters.\n");
    } else {
        OUT("\n`*`: differs from %s.\n", it[0].d.name);
    }
    OUT("\n## Eigenvalues\n\n");
    if (overlay_note == NULL) {
        OUT("Real parts of the eigenvalues against speed, one colour per "
            "design; the bars under the axis mark each design's "
            "self-stable range.\n\n"
            "![eigenvalues](eigenvalues_overlay.png)\n");
    } else {
        OUT("Figure not available: %s\n", overlay_note);
    }
    OUT("\n## Geometry\n\n");
    if (geom_note == NULL) {
        OUT("Side views to scale: wheels, rear frame and fork, steer axis "
            "with the trail, mass centres with their masses.\n\n");
        for (i = 0; i < ngeom; i++) {
            OUT("| %s ", it[i].d.name);
        }
        OUT("|\n");
        for (i = 0; i < ngeom; i++) {
            OUT("|---");
        }
        OUT("|\n");
        for (i = 0; i < ngeom; i++) {
            OUT("| ![geometry of %s](geometry_%zu.png) ", it[i].d.name,
                i + 1);
        }
        OUT("|\n");
    } else {
        OUT("Figure not available: %s\n", geom_note);
    }
#undef OUT
    return s;
}

static int write_out(const char *outdir, item *it, size_t n, double from,
                     double to, size_t points, const double *v,
                     bike_err *err)
{
    bike_out *out = NULL;
    bike_eig_series *ser = NULL;
    bike_design *ds = NULL;
    char overlay_msg[BIKE_ERR_MSG], geom_msg[BIKE_ERR_MSG];
    const char *overlay_note = NULL, *geom_note = NULL;
    size_t i, ngeom = n;
    char *md = NULL, *js = NULL;
    cJSON *o;
    bike_err ferr;
    int st;

    st = bike_out_open(outdir, &out, err);
    if (st != BIKE_OK) {
        return st;
    }
    ser = calloc(n, sizeof(*ser));
    ds = calloc(n, sizeof(*ds));
    if ((ser == NULL) || (ds == NULL)) {
        st = bike_err_set(err, BIKE_ENOMEM, "out of memory");
        goto fail;
    }
    for (i = 0; i < n; i++) {
        ser[i].label = it[i].d.name;
        ser[i].t.n = points;
        ser[i].t.v = v;
        ser[i].t.re = it[i].re;
        ser[i].t.im = it[i].im;
        ser[i].t.mode = it[i].mode;
        ser[i].set = it[i].set;
        ds[i] = it[i].d;
    }
    /* A figure the report module cannot draw is said so in compare.md and
     * on stderr; the numbers are still written. */
    if (bike_report_eig_overlay(out, "eigenvalues_overlay",
                                "Real parts of the eigenvalues vs speed",
                                ser, n, &ferr) != BIKE_OK) {
        (void)snprintf(overlay_msg, sizeof(overlay_msg), "%s", ferr.msg);
        overlay_note = overlay_msg;
        bike_cli_error("compare", "warning: overlay plot: %s", ferr.msg);
    }
    /* One figure per design: the multi-panel figure of the report module
     * gets cramped beyond one panel; compare.md sets them side by side. */
    for (i = 0; (i < n) && (geom_note == NULL); i++) {
        char name[32], title[192];
        (void)snprintf(name, sizeof(name), "geometry_%zu", i + 1);
        (void)snprintf(title, sizeof(title), "Geometry of %s", ds[i].name);
        if (bike_report_geometry(out, name, title, ds + i, 1, &ferr) !=
            BIKE_OK) {
            (void)snprintf(geom_msg, sizeof(geom_msg), "%s", ferr.msg);
            geom_note = geom_msg;
            bike_cli_error("compare", "warning: geometry drawing: %s",
                           ferr.msg);
        }
    }
    md = markdown(it, n, from, to, overlay_note, ngeom, geom_note);
    o = result_json(it, n, from, to);
    js = (o != NULL) ? cJSON_Print(o) : NULL;
    cJSON_Delete(o);
    if ((md == NULL) || (js == NULL)) {
        st = bike_err_set(err, BIKE_ENOMEM, "out of memory");
        goto fail;
    }
    st = bike_out_write(out, "compare.md", md, err);
    if (st == BIKE_OK) {
        st = bike_out_write(out, "compare.json", js, err);
    }
    if (st != BIKE_OK) {
        goto fail;
    }
    free(md);
    free(js);
    free(ser);
    free(ds);
    return bike_out_commit(out, err);
fail:
    free(md);
    free(js);
    free(ser);
    free(ds);
    bike_out_abort(out);
    return st;
}

int bike_cmd_compare(int argc, char **argv)
{
    const char *outdir = NULL, *val;
    double from = 0.0, to = 10.0, *v = NULL;
    size_t points = BIKE_SWEEP_POINTS, n = 0, i;
    int json = 0, r, st, code = BIKE_EXIT_OK, a;
    item *it = NULL;
    bike_eig_ws *ws = NULL;
    bike_err err;

    it = calloc((size_t)argc, sizeof(*it));
    if (it == NULL) {
        bike_cli_error("compare", "out of memory");
        return BIKE_EXIT_FAIL;
    }
    for (a = 1; a < argc; a++) {
        if (strcmp(argv[a], "--help") == 0) {
            help();
            free(it);
            return BIKE_EXIT_OK;
        } else if (strcmp(argv[a], "--json") == 0) {
            json = 1;
        } else if ((r = bike_cli_opt(argc, argv, &a, "--from", &val)) != 0) {
            if ((r < 0) || (bike_cli_parse_double(val, &from) != 0) ||
                (from < 0.0)) {
                free(it);
                return bike_cli_usage_error("compare", USAGE,
                                            "--from: needs a finite speed "
                                            ">= 0 [m/s]");
            }
        } else if ((r = bike_cli_opt(argc, argv, &a, "--to", &val)) != 0) {
            if ((r < 0) || (bike_cli_parse_double(val, &to) != 0) ||
                (to <= 0.0)) {
                free(it);
                return bike_cli_usage_error("compare", USAGE,
                                            "--to: needs a finite speed > 0 "
                                            "[m/s]");
            }
        } else if ((r = bike_cli_opt(argc, argv, &a, "--points", &val)) !=
                   0) {
            if ((r < 0) || (bike_cli_parse_size(val, &points) != 0) ||
                (points < 2) || (points > 100000)) {
                free(it);
                return bike_cli_usage_error("compare", USAGE,
                                            "--points: needs an integer "
                                            "from 2 to 100000");
            }
        } else if ((r = bike_cli_opt(argc, argv, &a, "--out", &val)) != 0) {
            if ((r < 0) || (val[0] == '\0')) {
                free(it);
                return bike_cli_usage_error("compare", USAGE,
                                            "--out: needs a folder");
            }
            outdir = val;
        } else if ((argv[a][0] == '-') && (argv[a][1] != '\0')) {
            free(it);
            return bike_cli_usage_error("compare", USAGE,
                                        "unknown option '%s'", argv[a]);
        } else {
            it[n++].path = argv[a];
        }
    }
    if (n == 0) {
        free(it);
        return bike_cli_usage_error("compare", USAGE,
                                    "no design files given");
    }
    if (!(to > from)) {
        free(it);
        return bike_cli_usage_error("compare", USAGE,
                                    "--to must be greater than --from");
    }
    for (i = 0; i < n; i++) {
        st = bike_io_load_design(it[i].path, &it[i].d, &err);
        if (st == BIKE_OK) {
            st = bike_model_from_params(&it[i].d.p, &it[i].m, &err);
            if (st != BIKE_OK) {
                bike_err_prefix(&err, it[i].path);
            }
        }
        if (st != BIKE_OK) {
            bike_cli_error("compare", "%s", err.msg);
            code = BIKE_EXIT_USAGE;
            goto done;
        }
    }
    ws = bike_eig_ws_alloc();
    if (ws == NULL) {
        bike_cli_error("compare", "out of memory");
        code = BIKE_EXIT_FAIL;
        goto done;
    }
    for (i = 0; i < n; i++) {
        st = analyse(&it[i], ws, from, to, &err);
        if (st != BIKE_OK) {
            bike_cli_error("compare", "%s: %s", it[i].path, err.msg);
            code = BIKE_EXIT_FAIL;
            goto done;
        }
    }
    if (outdir != NULL) {
        v = malloc(points * sizeof(*v));
        if (v == NULL) {
            bike_cli_error("compare", "out of memory");
            code = BIKE_EXIT_FAIL;
            goto done;
        }
        for (i = 0; i < points; i++) {
            v[i] = (i + 1 == points)
                       ? to
                       : from + (to - from) * (double)i /
                                    (double)(points - 1);
        }
        for (i = 0; i < n; i++) {
            it[i].re = malloc(4 * points * sizeof(double));
            it[i].im = malloc(4 * points * sizeof(double));
            it[i].mode = malloc(4 * points * sizeof(bike_mode));
            if ((it[i].re == NULL) || (it[i].im == NULL) ||
                (it[i].mode == NULL)) {
                bike_cli_error("compare", "out of memory");
                code = BIKE_EXIT_FAIL;
                goto done;
            }
            st = bike_eig_sweep(ws, &it[i].m, v, points, it[i].re, it[i].im,
                                it[i].mode);
            if (st != BIKE_OK) {
                bike_cli_error("compare", "%s: eigenvalue sweep failed",
                               it[i].path);
                code = BIKE_EXIT_FAIL;
                goto done;
            }
        }
        st = write_out(outdir, it, n, from, to, points, v, &err);
        if (st != BIKE_OK) {
            bike_cli_error("compare", "%s", err.msg);
            code = bike_cli_exit_code(st);
            goto done;
        }
    }
    print_table(json ? stderr : stdout, it, n);
    if (json) {
        cJSON *o = result_json(it, n, from, to);
        if (outdir != NULL) {
            cJSON_AddStringToObject(o, "out", outdir);
        }
        bike_cli_print_json(o);
    }
done:
    for (i = 0; i < n; i++) {
        free(it[i].re);
        free(it[i].im);
        free(it[i].mode);
    }
    free(it);
    free(v);
    bike_eig_ws_free(ws);
    return code;
}
