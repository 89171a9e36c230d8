/* cmd_eig.c: `bikedesign eig DESIGN.json`: eigenvalues over speed and the
 * self-stable speed intervals. */
#include "bike_cli.h"
#include "bike_eig.h"
#include "bike_io.h"
#include "bike_model.h"
#include "bike_report.h"

#include <cjson/cJSON.h>
#include <math.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

static const char USAGE[] =
    "bikedesign eig DESIGN.json [--from 0] [--to 10] [--points 1001]\n"
    "                     [--out DIR] [--json]";

static void help(void)
{
    printf("Usage: %s\n\n"
           "Eigenvalues of the linearized benchmark bicycle (Meijaard et al. "
           "2007)\nover a speed range, and the self-stable speed intervals.  "
           "The intervals\nare exact (Routh-Hurwitz conditions of the "
           "characteristic polynomial)\nand checked against an eigenvalue "
           "sweep refined by bisection.\n\n"
           "  --from V     lowest speed [m/s] (default 0, >= 0)\n"
           "  --to V       highest speed [m/s] (default 10)\n"
           "  --points N   speeds in the sweep and the table (default 1001)\n"
           "  --out DIR    write eigenvalues.csv and eigenvalues.png/.svg/"
           ".pdf\n"
           "  --json       print the result as one JSON object on stdout\n"
           "  --help       this text\n\n"
           "The intervals are those of the exact stable set that meet the "
           "range, with\ntheir true ends (which may lie outside it); an "
           "upper end is null when the\nbicycle stays stable at every "
           "higher speed (the capsize condition never\nfails).  Exit: 0 "
           "ok (also when no speed is stable), 1 the computation\nfailed, "
           "2 bad usage or input.\n",
           USAGE);
}

/* The exact set over [0, inf) restricted to the intervals that meet
 * [from, to], with their true ends. */
static void clip_set(const bike_stable_set *full, double from, double to,
                     bike_stable_set *out)
{
    size_t i;

    out->n = 0;
    for (i = 0; i < full->n; i++) {
        if ((full->iv[i].hi > from) && (full->iv[i].lo < to)) {
            out->iv[out->n++] = full->iv[i];
        }
    }
}

static void print_set(FILE *f, const char *label, const bike_interval *iv,
                      size_t n)
{
    size_t i;

    fprintf(f, "%s", label);
    if (n == 0) {
        fprintf(f, " none\n");
        return;
    }
    for (i = 0; i < n; i++) {
        if (isinf(iv[i].hi)) {
            fprintf(f, " [%.6f, inf)", iv[i].lo);
        } else {
            fprintf(f, " [%.6f, %.6f]", iv[i].lo, iv[i].hi);
        }
    }
    fprintf(f, "\n");
}

int bike_cmd_eig(int argc, char **argv)
{
    const char *path = NULL, *outdir = NULL, *val;
    double from = 0.0, to = 10.0;
    size_t points = BIKE_SWEEP_POINTS, i;
    int json = 0, st, r, code = BIKE_EXIT_OK;
    bike_design d;
    bike_model m;
    bike_err err;
    bike_stable_set full, exact;
    bike_stable_list sweep = {0, 0, NULL};
    bike_sweep_opts so;
    bike_eig_ws *ws = NULL;
    double *v = NULL, *re = NULL, *im = NULL;
    bike_mode *mode = NULL;
    double weave, capsize, lowest, onset;
    FILE *human;

    for (i = 1; i < (size_t)argc; i++) {
        int k = (int)i;
        if (strcmp(argv[i], "--help") == 0) {
            help();
            return BIKE_EXIT_OK;
        } else if (strcmp(argv[i], "--json") == 0) {
            json = 1;
        } else if ((r = bike_cli_opt(argc, argv, &k, "--from", &val)) != 0) {
            if ((r < 0) || (bike_cli_parse_double(val, &from) != 0) ||
                (from < 0.0)) {
                return bike_cli_usage_error("eig", USAGE,
                                            "--from: needs a finite speed "
                                            ">= 0 [m/s]");
            }
        } else if ((r = bike_cli_opt(argc, argv, &k, "--to", &val)) != 0) {
            if ((r < 0) || (bike_cli_parse_double(val, &to) != 0) ||
                (to <= 0.0)) {
                return bike_cli_usage_error("eig", USAGE,
                                            "--to: needs a finite speed > 0 "
                                            "[m/s]");
            }
        } else if ((r = bike_cli_opt(argc, argv, &k, "--points", &val)) !=
                   0) {
            if ((r < 0) || (bike_cli_parse_size(val, &points) != 0) ||
                (points < 2) || (points > 1000000)) {
                return bike_cli_usage_error("eig", USAGE,
                                            "--points: needs an integer "
                                            "from 2 to 1000000");
            }
        } else if ((r = bike_cli_opt(argc, argv, &k, "--out", &val)) != 0) {
            if ((r < 0) || (val[0] == '\0')) {
                return bike_cli_usage_error("eig", USAGE,
                                            "--out: needs a folder");
            }
            outdir = val;
        } else if (bike_cli_positional("eig", USAGE, argv[i], &path,
                                       "design") != 0) {
            return BIKE_EXIT_USAGE;
        }
        i = (size_t)k;
    }
    if (path == NULL) {
        return bike_cli_usage_error("eig", USAGE, "no design file given");
    }
    if (!(to > from)) {
        return bike_cli_usage_error("eig", USAGE,
                                    "--to must be greater than --from");
    }
    if (bike_cli_load_design("eig", path, &d, &m) != BIKE_EXIT_OK) {
        return BIKE_EXIT_USAGE;
    }
    ws = bike_eig_ws_alloc();
    v = malloc(points * sizeof(*v));
    re = malloc(4 * points * sizeof(*re));
    im = malloc(4 * points * sizeof(*im));
    mode = malloc(4 * points * sizeof(*mode));
    if ((ws == NULL) || (v == NULL) || (re == NULL) || (im == NULL) ||
        (mode == NULL)) {
        bike_cli_error("eig", "out of memory");
        code = BIKE_EXIT_FAIL;
        goto done;
    }
    for (i = 0; i < points; i++) {
        v[i] = (i + 1 == points)
                   ? to
                   : from + (to - from) * (double)i / (double)(points - 1);
    }
    st = bike_eig_sweep(ws, &m, v, points, re, im, mode);
    if (st != BIKE_OK) {
        bike_err_set(&err, st, "the eigenvalues could not be computed "
                               "(LAPACK dgeev did not converge)");
    }
    if (st == BIKE_OK) {
        st = bike_eig_stable_exact(&m, 0.0, HUGE_VAL, &full, &err);
    }
    bike_eig_sweep_defaults(&so);
    so.points = points;
    if (st == BIKE_OK) {
        st = bike_eig_stable_sweep_list(ws, &m, from, to, &so, &sweep, &err);
    }
    if (st != BIKE_OK) {
        bike_cli_error("eig", "%s: %s", path, err.msg);
        code = BIKE_EXIT_FAIL;
        goto done;
    }
    clip_set(&full, from, to, &exact);
    weave = bike_eig_weave_speed(&exact);
    capsize = bike_eig_capsize_speed(&exact);
    lowest = bike_eig_lowest_stable(&exact);
    onset = bike_eig_weave_onset(&m, from, to);

    if (outdir != NULL) {
        bike_out *out;
        bike_eig_table t;
        t.n = points;
        t.v = v;
        t.re = re;
        t.im = im;
        t.mode = mode;
        st = bike_out_open(outdir, &out, &err);
        if (st == BIKE_OK) {
            st = bike_report_eig_csv(out, "eigenvalues.csv", &t, &err);
            if (st == BIKE_OK) {
                st = bike_report_eig_plot(out, "eigenvalues", d.name, &t,
                                          &exact, weave, capsize, &err);
            }
            if (st == BIKE_OK) {
                st = bike_out_commit(out, &err);
            } else {
                bike_out_abort(out);
            }
        }
        if (st != BIKE_OK) {
            bike_cli_error("eig", "%s", err.msg);
            code = bike_cli_exit_code(st);
            goto done;
        }
    }

    human = json ? stderr : stdout;
    fprintf(human, "design: %s (%s)\n", d.name, path);
    print_set(human, "self-stable speeds [m/s] (exact):", exact.iv, exact.n);
    print_set(human, "self-stable speeds [m/s] (sweep):", sweep.iv, sweep.n);
    if (isfinite(weave)) {
        fprintf(human, "weave speed:   %.14g m/s\n", weave);
    } else {
        fprintf(human, "weave speed:   none in range\n");
    }
    if (isfinite(capsize)) {
        fprintf(human, "capsize speed: %.14g m/s\n", capsize);
    } else {
        fprintf(human, "capsize speed: none (stable at every higher "
                       "speed)\n");
    }
    if (isfinite(onset)) {
        fprintf(human, "weave turns oscillatory at %.8g m/s\n", onset);
    }
    if (json) {
        cJSON *o = cJSON_CreateObject();
        cJSON_AddStringToObject(o, "design", d.name);
        cJSON_AddStringToObject(o, "file", path);
        cJSON_AddNumberToObject(o, "from", from);
        cJSON_AddNumberToObject(o, "to", to);
        cJSON_AddNumberToObject(o, "points", (double)points);
        cJSON_AddItemToObject(o, "stable_intervals",
                              bike_cli_json_intervals(&exact, 0));
        cJSON_AddItemToObject(o, "stable_interval_kinds",
                              bike_cli_json_intervals(&exact, 1));
        cJSON_AddItemToObject(o, "sweep_intervals",
                              bike_cli_json_interval_array(sweep.iv,
                                                           sweep.n, 0));
        cJSON_AddItemToObject(o, "weave_speed", bike_cli_json_num(weave));
        cJSON_AddItemToObject(o, "capsize_speed", bike_cli_json_num(capsize));
        cJSON_AddItemToObject(o, "lowest_stable_speed", bike_cli_json_num(lowest));
        cJSON_AddItemToObject(o, "weave_onset_speed", bike_cli_json_num(onset));
        if (outdir != NULL) {
            cJSON_AddStringToObject(o, "out", outdir);
        }
        bike_cli_print_json(o);
    }
done:
    bike_stable_list_free(&sweep);
    free(v);
    free(re);
    free(im);
    free(mode);
    bike_eig_ws_free(ws);
    return code;
}
