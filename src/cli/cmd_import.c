/* cmd_import.c: `bikedesign import FILE`: a BicycleParameters benchmark
 * text file (see bike_io_bp.h) as a design JSON. */
#include "bike_cli.h"
#include "bike_io.h"
#include "bike_io_bp.h"

#include <cjson/cJSON.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

static const char USAGE[] =
    "bikedesign import FILE [-o OUT.json] [--name N] [--json]";

static void help(void)
{
    printf("Usage: %s\n\n"
           "Reads a bicycle in the plain-text benchmark-parameter format of "
           "the\nBicycleParameters Python package (one 'name = value' or "
           "'name = value+/-u'\na line; '#' comments and blank lines allowed; "
           "'lam' is lambda, the other\nnames are the benchmark names of "
           "Meijaard et al. 2007) and writes it as a\ndesign JSON.  "
           "Uncertainties are dropped with a note on stderr.\n\n"
           "  -o OUT.json  write the design there (atomically); default: "
           "stdout\n"
           "  --name N     the design's name (default: the file's base name "
           "without\n               '.txt' and a trailing 'Benchmark')\n"
           "  --json       print a summary as one JSON object on stdout\n"
           "  --help       this text\n\n"
           "Exit: 0 ok, 2 bad usage or input (the message names the line).\n",
           USAGE);
}

/* Default name: base name, without ".txt" and a trailing "Benchmark"
 * (BicycleParameters names its files NAMEBenchmark.txt). */
static void default_name(const char *path, char *name, size_t cap)
{
    const char *base = strrchr(path, '/');
    size_t n;
    static const char SUFFIX[] = "Benchmark";
    size_t ls = sizeof(SUFFIX) - 1;

    base = (base != NULL) ? base + 1 : path;
    (void)snprintf(name, cap, "%s", base);
    n = strlen(name);
    if ((n > 4) && (strcmp(name + n - 4, ".txt") == 0)) {
        name[n - 4] = '\0';
        n -= 4;
    }
    if ((n > ls) && (strcmp(name + n - ls, SUFFIX) == 0)) {
        name[n - ls] = '\0';
    }
}

int bike_cmd_import(int argc, char **argv)
{
    const char *path = NULL, *outpath = NULL, *name = NULL, *val;
    int json = 0, r, st, i;
    size_t nunc = 0, k;
    bike_design d;
    bike_err err;
    char *text;
    FILE *human;

    for (i = 1; i < argc; i++) {
        if (strcmp(argv[i], "--help") == 0) {
            help();
            return BIKE_EXIT_OK;
        } else if (strcmp(argv[i], "--json") == 0) {
            json = 1;
        } else if (((r = bike_cli_opt(argc, argv, &i, "-o", &val)) != 0) ||
                   ((r = bike_cli_opt(argc, argv, &i, "--out", &val)) != 0)) {
            if ((r < 0) || (val[0] == '\0')) {
                return bike_cli_usage_error("import", USAGE,
                                            "-o: needs a file name");
            }
            outpath = val;
        } else if ((r = bike_cli_opt(argc, argv, &i, "--name", &val)) != 0) {
            if ((r < 0) || (val[0] == '\0') ||
                (strlen(val) >= sizeof(d.name))) {
                return bike_cli_usage_error("import", USAGE,
                                            "--name: needs a name of 1 to "
                                            "%zu characters",
                                            sizeof(d.name) - 1);
            }
            name = val;
        } else if (bike_cli_positional("import", USAGE, argv[i], &path,
                                       "input") != 0) {
            return BIKE_EXIT_USAGE;
        }
    }
    if (path == NULL) {
        return bike_cli_usage_error("import", USAGE, "no input file given");
    }
    memset(&d, 0, sizeof(d));
    st = bike_io_bp_load(path, &d.p, &nunc, &err);
    if (st != BIKE_OK) {
        bike_cli_error("import", "%s", err.msg);
        return BIKE_EXIT_USAGE;
    }
    if (name != NULL) {
        (void)snprintf(d.name, sizeof(d.name), "%s", name);
    } else {
        default_name(path, d.name, sizeof(d.name));
    }
    {
        const char *base = strrchr(path, '/');
        base = (base != NULL) ? base + 1 : path;
        (void)snprintf(d.source, sizeof(d.source),
                       "BicycleParameters benchmark text file %s "
                       "(nominal values)",
                       base);
    }
    if (nunc > 0) {
        bike_cli_error("import",
                       "%s: note: %zu uncertainties dropped (nominal values "
                       "kept)",
                       path, nunc);
    }
    text = bike_io_design_json(&d);
    if (text == NULL) {
        bike_cli_error("import", "out of memory");
        return BIKE_EXIT_FAIL;
    }
    if (outpath != NULL) {
        st = bike_io_write_atomic(outpath, text, strlen(text), &err);
        if (st != BIKE_OK) {
            free(text);
            bike_cli_error("import", "%s", err.msg);
            return bike_cli_exit_code(st);
        }
    }
    human = json ? stderr : stdout;
    if (outpath != NULL) {
        fprintf(human, "wrote %s (design \"%s\" from %s)\n", outpath,
                d.name, path);
    } else if (!json) {
        fputs(text, stdout);
    }
    if (json) {
        cJSON *o = cJSON_CreateObject();
        cJSON *par = cJSON_CreateObject();
        char *s;
        cJSON_AddStringToObject(o, "file", path);
        if (outpath != NULL) {
            cJSON_AddStringToObject(o, "out", outpath);
        } else {
            cJSON_AddNullToObject(o, "out");
        }
        cJSON_AddStringToObject(o, "name", d.name);
        cJSON_AddNumberToObject(o, "uncertainties_dropped", (double)nunc);
        for (k = 0; k < BIKE_NPARAMS; k++) {
            cJSON_AddNumberToObject(par, bike_params_table()[k].name,
                                    bike_params_get(&d.p, k));
        }
        cJSON_AddItemToObject(o, "parameters", par);
        s = cJSON_Print(o);
        if (s != NULL) {
            printf("%s\n", s);
        }
        free(s);
        cJSON_Delete(o);
    }
    free(text);
    return BIKE_EXIT_OK;
}
