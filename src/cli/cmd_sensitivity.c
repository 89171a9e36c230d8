/* cmd_sensitivity.c: `bikedesign sensitivity DESIGN.json`: exact
 * derivatives of the weave and capsize speeds (every end of the stable
 * set) with respect to the 26 parameters, sorted by size. */
#include "bike_cli.h"
#include "bike_io.h"
#include "bike_io_sens.h"
#include "bike_model.h"
#include "bike_report_sens.h"
#include "bike_sens.h"

#include <math.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

static const char USAGE[] =
    "bikedesign sensitivity DESIGN.json [--out DIR] [--json]";

static void help(void)
{
    printf("Usage: %s\n\n"
           "Exact derivatives of the ends of the self-stable speed range "
           "(the weave\nspeed, the capsize speed and any other end) with "
           "respect to each of the\n26 parameters, by implicit "
           "differentiation of the Routh-Hurwitz condition\nthat vanishes "
           "there, and their elasticities (p/v) dv/dp: the change of the\n"
           "speed in %% per +1 %% of the parameter.  For each end, a table "
           "sorted by\n|elasticity|: dv/dp [m/s per unit], the elasticity "
           "and the change in m/s\nfor +1 %% (first order).\n\n"
           "  --out DIR    write sensitivity.csv, summary.json (the --json "
           "object) and\n"
           "               sensitivity.png/.svg/.pdf\n"
           "  --json       print the result as one JSON object on stdout\n"
           "  --help       this text\n\n"
           "An end has no derivative (null in JSON, with the reason) where "
           "it is not a\nboundary of the model (no upper end), where its "
           "condition only touches zero\n(a tangency) or where two "
           "conditions vanish together.  Exit: 0 ok (also\nwhen no speed "
           "is stable: there is nothing to differentiate), 1 the\n"
           "computation or the output failed, 2 bad usage or input.\n",
           USAGE);
}

static void print_end(FILE *f, const bike_params *p, const bike_sens *s,
                      size_t k)
{
    const bike_param_info *T = bike_params_table();
    const bike_sens_end *e = &s->end[k];
    size_t order[BIKE_NPARAMS], r;
    char name[64];

    bike_report_sens_end_name(s, k, name, sizeof(name));
    if (isinf(e->v)) {
        fprintf(f, "\n%s: none (stable at every higher speed)\n", name);
        return;
    }
    {
        const bike_interval *iv = &s->set.iv[e->interval];
        char hi[32];
        if (isinf(iv->hi)) {
            (void)snprintf(hi, sizeof(hi), "inf)");
        } else {
            (void)snprintf(hi, sizeof(hi), "%.6f]", iv->hi);
        }
        fprintf(f, "\n%s: %.14g m/s (%s end of [%.6f, %s, where %s = 0)\n",
                name, e->v, e->upper ? "upper" : "lower", iv->lo, hi,
                (e->cond >= 0) ? bike_sens_cond_name(e->cond)
                               : "no condition");
    }
    if (e->status != BIKE_SENS_OK) {
        fprintf(f, "  no derivative: %s\n", bike_sens_reason(e->status));
        return;
    }
    fprintf(f, "  %-4s %-7s %14s %-7s %18s %12s %14s\n", "rank", "param",
            "value", "unit", "dv/dp [m/s/unit]", "elasticity",
            "+1 % [m/s]");
    bike_report_sens_order(p, e, order);
    for (r = 0; r < BIKE_NPARAMS; r++) {
        size_t i = order[r];
        double x = bike_params_get(p, i);
        if (e->why[i] != BIKE_SENS_OK) {
            fprintf(f, "  %4zu %-7s %14.8g %-7s  undefined: %s\n", r + 1,
                    T[i].name, x, T[i].unit, bike_sens_reason(e->why[i]));
            continue;
        }
        fprintf(f, "  %4zu %-7s %14.8g %-7s %18.10g %12.6f %+14.6g\n", r + 1,
                T[i].name, x, T[i].unit, e->dv[i],
                bike_sens_elasticity(e, p, i), 0.01 * x * e->dv[i] + 0.0);
    }
}

int bike_cmd_sensitivity(int argc, char **argv)
{
    const char *path = NULL, *outdir = NULL, *val;
    int json = 0, r, st, code = BIKE_EXIT_OK;
    bike_design d;
    bike_model m;
    bike_sens *s = NULL;
    bike_err err;
    char *text = NULL;
    size_t i, k;
    int any = 0;
    FILE *human;

    for (i = 1; i < (size_t)argc; i++) {
        int j = (int)i;
        if (strcmp(argv[i], "--help") == 0) {
            help();
            return BIKE_EXIT_OK;
        } else if (strcmp(argv[i], "--json") == 0) {
            json = 1;
        } else if ((r = bike_cli_opt(argc, argv, &j, "--out", &val)) != 0) {
            if ((r < 0) || (val[0] == '\0')) {
                return bike_cli_usage_error("sensitivity", USAGE,
                                            "--out: needs a folder");
            }
            outdir = val;
        } else if (bike_cli_positional("sensitivity", USAGE, argv[i], &path,
                                       "design") != 0) {
            return BIKE_EXIT_USAGE;
        }
        i = (size_t)j;
    }
    if (path == NULL) {
        return bike_cli_usage_error("sensitivity", USAGE,
                                    "no design file given");
    }
    if (bike_cli_load_design("sensitivity", path, &d, &m) != BIKE_EXIT_OK) {
        return BIKE_EXIT_USAGE;
    }
    s = malloc(sizeof(*s));
    if (s == NULL) {
        bike_cli_error("sensitivity", "out of memory");
        return BIKE_EXIT_FAIL;
    }
    st = bike_sens_design(&d.p, 0.0, HUGE_VAL, s, &err);
    if (st != BIKE_OK) {
        bike_cli_error("sensitivity", "%s: %s", path, err.msg);
        code = BIKE_EXIT_FAIL;
        goto done;
    }
    text = bike_io_sens_json(&d, path, s);
    if (text == NULL) {
        bike_cli_error("sensitivity", "out of memory");
        code = BIKE_EXIT_FAIL;
        goto done;
    }
    if (outdir != NULL) {
        bike_out *out;
        for (k = 0; k < s->n; k++) {
            any = any || (s->end[k].status == BIKE_SENS_OK);
        }
        st = bike_out_open(outdir, &out, &err);
        if (st == BIKE_OK) {
            st = bike_report_sens_csv(out, "sensitivity.csv", &d.p, s, &err);
            if ((st == BIKE_OK) && any) {
                st = bike_report_sens_plot(out, "sensitivity", d.name, &d.p,
                                           s, &err);
            }
            if (st == BIKE_OK) {
                st = bike_out_write(out, "summary.json", text, &err);
            }
            if (st == BIKE_OK) {
                st = bike_out_commit(out, &err);
            } else {
                bike_out_abort(out);
            }
        }
        if (st != BIKE_OK) {
            bike_cli_error("sensitivity", "%s", err.msg);
            code = bike_cli_exit_code(st);
            goto done;
        }
    }

    human = json ? stderr : stdout;
    fprintf(human, "design: %s (%s)\n", d.name, path);
    if (s->set.n == 0) {
        fprintf(human, "no self-stable speed: no end to differentiate\n");
    }
    for (k = 0; k < s->n; k++) {
        if (s->end[k].kind != BIKE_BOUND_RANGE) {
            print_end(human, &d.p, s, k);
        }
    }
    if (outdir != NULL) {
        fprintf(human, "\nwrote %s/sensitivity.csv, summary.json%s\n",
                outdir,
                any ? ", sensitivity.png/.svg/.pdf" : "");
    }
    if (json) {
        printf("%s\n", text);
    }
done:
    free(text);
    free(s);
    return code;
}
