/* cmd_import.c: `bikedesign import FILE`: a BicycleParameters benchmark
 * text file (see bike_io_bp.h) as a design JSON. */
#include "bike_cli.h"
#include "bike_cli_opt.h"
#include "bike_io.h"
#include "bike_io_bp.h"
#include "bike_report_json.h"

#include <stdio.h>
#include <stdlib.h>
#include <string.h>

static const char USAGE[] =
    "bikedesign import FILE [-o OUT.json] [--name N] [--json]";

static const char ABOUT[] =
    "Reads a bicycle in the plain-text benchmark-parameter format of "
    "the\nBicycleParameters Python package (one 'name = value' or "
    "'name = value+/-u'\na line; '#' comments and blank lines allowed; "
    "'lam' is lambda, the other\nnames are the benchmark names of "
    "Meijaard et al. 2007) and writes it as a\ndesign JSON.  "
    "Uncertainties are dropped with a note on stderr.";

static const char EPILOGUE[] =
    "Exit: 0 ok, 2 bad usage or input (the message names the line).";

/* The longest design name (bike_design.name holds it and its NUL). */
#define NAME_MAX_LEN (sizeof(((bike_design *)0)->name) - 1)

typedef struct import_args {
    const char *path, *outpath, *name;
    int json;
} import_args;

static int parse_name(const char *s, void *target)
{
    size_t n = strlen(s);

    if ((n == 0) || (n > NAME_MAX_LEN)) {
        return -1;
    }
    *(const char **)target = s;
    return 0;
}

static int parse(int argc, char **argv, import_args *a)
{
    char rule[64];
    const bike_opt opts[] = {
        {.name = "-o", .alias = "--out", .kind = BIKE_OPT_STRING,
         .arg = "OUT.json", .show = "stdout", .target = &a->outpath,
         .help = "write the design there (atomically)",
         .rule = "needs a file name"},
        {.name = "--name", .kind = BIKE_OPT_CALL, .arg = "N",
         .show = "the file's base name without '.txt' and a trailing "
                 "'Benchmark'",
         .help = "the design's name", .target = &a->name,
         .parse = parse_name, .rule = rule},
        {.name = "--json", .kind = BIKE_OPT_FLAG,
         .help = "print a summary as one JSON object on stdout",
         .target = &a->json},
    };
    const bike_cli_spec spec = {"import", USAGE, ABOUT, EPILOGUE, opts,
                                sizeof(opts) / sizeof(opts[0]), "input", 1,
                                &a->path, NULL};
    int code;

    (void)snprintf(rule, sizeof(rule),
                   "needs a name of 1 to %zu characters", NAME_MAX_LEN);
    if ((code = bike_cli_parse(&spec, argc, argv)) != BIKE_CLI_RUN) {
        return code;
    }
    return BIKE_CLI_RUN;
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

/* Reads the file into d; prints the error (exit 2) or the note. */
static int load(const import_args *a, bike_design *d, size_t *nunc)
{
    const char *base = strrchr(a->path, '/');
    bike_err err;

    memset(d, 0, sizeof(*d));
    if (bike_io_bp_load(a->path, &d->p, nunc, &err) != BIKE_OK) {
        bike_cli_error("import", "%s", err.msg);
        return BIKE_EXIT_USAGE;
    }
    if (a->name != NULL) {
        (void)snprintf(d->name, sizeof(d->name), "%s", a->name);
    } else {
        default_name(a->path, d->name, sizeof(d->name));
    }
    base = (base != NULL) ? base + 1 : a->path;
    (void)snprintf(d->source, sizeof(d->source),
                   "BicycleParameters benchmark text file %s (nominal "
                   "values)",
                   base);
    if (*nunc > 0) {
        bike_cli_error("import",
                       "%s: note: %zu uncertainties dropped (nominal values "
                       "kept)",
                       a->path, *nunc);
    }
    return BIKE_EXIT_OK;
}

int bike_cmd_import(int argc, char **argv)
{
    import_args a = {NULL, NULL, NULL, 0};
    size_t nunc = 0;
    bike_design d;
    bike_err err;
    char *text;
    int code, st;

    if (((code = parse(argc, argv, &a)) != BIKE_CLI_RUN) ||
        ((code = load(&a, &d, &nunc)) != BIKE_EXIT_OK)) {
        return code;
    }
    text = bike_io_design_json(&d);
    if (text == NULL) {
        bike_cli_error("import", "out of memory");
        return BIKE_EXIT_FAIL;
    }
    if (a.outpath != NULL) {
        st = bike_io_write_atomic(a.outpath, text, strlen(text), &err);
        if (st != BIKE_OK) {
            free(text);
            bike_cli_error("import", "%s", err.msg);
            return bike_cli_exit_code(st);
        }
        fprintf(a.json ? stderr : stdout, "wrote %s (design \"%s\" from %s)\n",
                a.outpath, d.name, a.path);
    } else if (!a.json) {
        fputs(text, stdout);
    }
    free(text);
    return a.json ? bike_cli_print_json(
                        "import", bike_report_json_import(&d, a.path,
                                                          a.outpath, nunc))
                  : BIKE_EXIT_OK;
}
