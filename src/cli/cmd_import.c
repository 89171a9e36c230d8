/* cmd_import.c: `bikedesign import FILE`: a BicycleParameters text file
 * (benchmark parameters or raw measurements, see bike_io_bp.h) as a design
 * JSON with its uncertainties. */
#include "bike_cli.h"
#include "bike_io.h"
#include "bike_io_bp.h"

#include <cjson/cJSON.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

static const char USAGE[] =
    "bikedesign import FILE [-o OUT.json] [--name N] [--source S]\n"
    "                        [--allow-unphysical] [--json]";

static void help(void)
{
    printf("Usage: %s\n\n"
           "Reads a bicycle from a text file of the BicycleParameters "
           "Python package\n(J. K. Moore et al.) and writes it as a design "
           "JSON:\n"
           "  - NAMEBenchmark.txt: the benchmark parameters ('lam' is "
           "lambda), each\n    'name = value' or 'name = value+/-sigma'; "
           "redundant keys (IRzz, IFzz,\n    yB, yH, ...) are checked and "
           "dropped; a handlebar G and fork S measured\n    apart are "
           "combined into the front frame H (or checked against it);\n"
           "  - NAMEMeasured.txt: raw measurements (lengths, angles, masses, "
           "pendulum\n    periods); the 26 parameters are computed as the "
           "package does (Moore\n    et al. 2009, Moore 2012), with "
           "first-order uncertainties.\n"
           "Comma-separated repeated values are averaged; '#' starts a "
           "comment.  The\ndesign keeps the standard deviations "
           "(\"uncertainty\") and is marked\n\"measured\": a principal "
           "moment of inertia may exceed the sum of the\nother two by up to "
           "max(%g sigma, %g%% of the largest) (measurement error),\nwith a "
           "warning.  Notes on what was checked, combined or dropped go to\n"
           "stderr.\n\n"
           "  -o OUT.json         write the design there (atomically); "
           "default: stdout\n"
           "  --name N            the design's name (default: the file's "
           "base name\n                      without '.txt' and a trailing "
           "'Benchmark' or 'Measured')\n"
           "  --source S          the design's \"source\" (default: the "
           "file's name)\n"
           "  --allow-unphysical  accept a triangle-inequality violation "
           "beyond the\n                      tolerance (the design records "
           "\"allow_unphysical\")\n"
           "  --json              print a summary as one JSON object on "
           "stdout\n"
           "  --help              this text\n\n"
           "Exit: 0 ok, 1 the output could not be written, 2 bad usage or "
           "input (the\nmessage names the line and the key).\n",
           USAGE, BIKE_MEASURED_NSIGMA, 100.0 * BIKE_MEASURED_FRAC);
}

/* Default name: base name, without ".txt" and a trailing "Benchmark" or
 * "Measured" (BicycleParameters names its files NAMEBenchmark.txt and
 * NAMEMeasured.txt). */
static void default_name(const char *path, char *name, size_t cap)
{
    static const char *const SUFFIX[2] = {"Benchmark", "Measured"};
    const char *base = strrchr(path, '/');
    size_t n, k;

    base = (base != NULL) ? base + 1 : path;
    (void)snprintf(name, cap, "%s", base);
    n = strlen(name);
    if ((n > 4) && (strcmp(name + n - 4, ".txt") == 0)) {
        name[n - 4] = '\0';
        n -= 4;
    }
    for (k = 0; k < 2; k++) {
        size_t ls = strlen(SUFFIX[k]);
        if ((n > ls) && (strcmp(name + n - ls, SUFFIX[k]) == 0)) {
            name[n - ls] = '\0';
            break;
        }
    }
}

static void fill_design(const bike_io_bp_result *r, const char *path,
                        const char *name, const char *source, bike_design *d)
{
    size_t k;

    memset(d, 0, sizeof(*d));
    d->p = r->p;
    if (name != NULL) {
        (void)snprintf(d->name, sizeof(d->name), "%s", name);
    } else {
        default_name(path, d->name, sizeof(d->name));
    }
    if (source != NULL) {
        (void)snprintf(d->source, sizeof(d->source), "%s", source);
    } else {
        const char *base = strrchr(path, '/');
        base = (base != NULL) ? base + 1 : path;
        (void)snprintf(d->source, sizeof(d->source),
                       "BicycleParameters %s file %s (J. K. Moore et al., "
                       "moorepants/BicycleParameters)",
                       (r->kind == BIKE_IO_BP_RAW) ? "raw measurement"
                                                   : "benchmark parameter",
                       base);
    }
    d->measured = 1;
    d->has_uncertainty = (r->n_uncertain > 0);
    for (k = 0; k < BIKE_NPARAMS; k++) {
        d->sigma[k] = r->sigma[k];
        d->has_sigma[k] = r->has_sigma[k];
    }
    for (k = 0; k < r->nviol; k++) {
        if (r->viol[k].beyond) {
            d->allow_unphysical = 1;
        }
    }
    d->nviol = r->nviol;
    memcpy(d->viol, r->viol, sizeof(d->viol));
}

static void print_summary(const bike_io_bp_result *r, const bike_design *d,
                          const char *path, const char *outpath)
{
    cJSON *o = cJSON_CreateObject();
    cJSON *par = cJSON_CreateObject(), *unc = cJSON_CreateObject();
    cJSON *notes = cJSON_CreateArray(), *warn = cJSON_CreateArray();
    size_t k;

    cJSON_AddStringToObject(o, "file", path);
    if (outpath != NULL) {
        cJSON_AddStringToObject(o, "out", outpath);
    } else {
        cJSON_AddNullToObject(o, "out");
    }
    cJSON_AddStringToObject(o, "name", d->name);
    cJSON_AddStringToObject(o, "kind", (r->kind == BIKE_IO_BP_RAW)
                                           ? "raw measurements"
                                           : "benchmark parameters");
    cJSON_AddNumberToObject(o, "uncertain_parameters",
                            (double)r->n_uncertain);
    for (k = 0; k < BIKE_NPARAMS; k++) {
        const char *key = bike_params_table()[k].name;
        cJSON_AddNumberToObject(par, key, bike_params_get(&d->p, k));
        if (r->has_sigma[k]) {
            cJSON_AddNumberToObject(unc, key, r->sigma[k]);
        }
    }
    cJSON_AddItemToObject(o, "parameters", par);
    cJSON_AddItemToObject(o, "uncertainty", unc);
    for (k = 0; k < r->nnotes; k++) {
        cJSON_AddItemToArray(notes, cJSON_CreateString(r->notes[k]));
    }
    cJSON_AddItemToObject(o, "notes", notes);
    for (k = 0; k < r->nviol; k++) {
        char buf[512];
        cJSON_AddItemToArray(warn, cJSON_CreateString(bike_cli_violation_text(
                                       buf, sizeof(buf), &r->viol[k])));
    }
    cJSON_AddItemToObject(o, "warnings", warn);
    bike_cli_print_json(o);
}

int bike_cmd_import(int argc, char **argv)
{
    const char *path = NULL, *outpath = NULL, *name = NULL, *source = NULL;
    const char *val;
    int json = 0, r, st, i, code = BIKE_EXIT_OK;
    bike_io_bp_opts opts;
    bike_io_bp_result *res = NULL;
    bike_design *d = NULL;
    bike_err err;
    char *text = NULL;
    size_t k;

    bike_io_bp_opts_default(&opts);
    for (i = 1; i < argc; i++) {
        if (strcmp(argv[i], "--help") == 0) {
            help();
            return BIKE_EXIT_OK;
        } else if (strcmp(argv[i], "--json") == 0) {
            json = 1;
        } else if (strcmp(argv[i], "--allow-unphysical") == 0) {
            opts.allow_unphysical = 1;
        } else if (((r = bike_cli_opt(argc, argv, &i, "-o", &val)) != 0) ||
                   ((r = bike_cli_opt(argc, argv, &i, "--out", &val)) != 0)) {
            if ((r < 0) || (val[0] == '\0')) {
                return bike_cli_usage_error("import", USAGE,
                                            "-o: needs a file name");
            }
            outpath = val;
        } else if ((r = bike_cli_opt(argc, argv, &i, "--name", &val)) != 0) {
            if ((r < 0) || (val[0] == '\0') || (strlen(val) >= 128)) {
                return bike_cli_usage_error("import", USAGE,
                                            "--name: needs a name of 1 to "
                                            "127 characters");
            }
            name = val;
        } else if ((r = bike_cli_opt(argc, argv, &i, "--source", &val)) !=
                   0) {
            if ((r < 0) || (val[0] == '\0') || (strlen(val) >= 512)) {
                return bike_cli_usage_error("import", USAGE,
                                            "--source: needs a text of 1 to "
                                            "511 characters");
            }
            source = val;
        } else if (bike_cli_positional("import", USAGE, argv[i], &path,
                                       "input") != 0) {
            return BIKE_EXIT_USAGE;
        }
    }
    if (path == NULL) {
        return bike_cli_usage_error("import", USAGE, "no input file given");
    }
    res = malloc(sizeof(*res));
    d = malloc(sizeof(*d));
    if ((res == NULL) || (d == NULL)) {
        bike_cli_error("import", "out of memory");
        code = BIKE_EXIT_FAIL;
        goto done;
    }
    st = bike_io_bp_read_file(path, &opts, res, &err);
    if (st != BIKE_OK) {
        bike_cli_error("import", "%s", err.msg);
        code = (st == BIKE_ENOMEM) ? BIKE_EXIT_FAIL : BIKE_EXIT_USAGE;
        goto done;
    }
    fill_design(res, path, name, source, d);
    text = bike_io_design_json(d);
    if (text == NULL) {
        bike_cli_error("import", "out of memory");
        code = BIKE_EXIT_FAIL;
        goto done;
    }
    if (outpath != NULL) {
        st = bike_io_write_atomic(outpath, text, strlen(text), &err);
        if (st != BIKE_OK) {
            bike_cli_error("import", "%s", err.msg);
            code = bike_cli_exit_code(st);
            goto done;
        }
    }
    for (k = 0; k < res->nnotes; k++) {
        bike_cli_error("import", "%s: note: %s", path, res->notes[k]);
    }
    bike_cli_warn_violations("import", path, res->viol, res->nviol);
    if (outpath != NULL) {
        fprintf(json ? stderr : stdout, "wrote %s (design \"%s\" from %s)\n",
                outpath, d->name, path);
    } else if (!json) {
        fputs(text, stdout);
    }
    if (json) {
        print_summary(res, d, path, outpath);
    }
done:
    free(text);
    free(res);
    free(d);
    return code;
}
