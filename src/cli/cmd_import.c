/* cmd_import.c: `bikedesign import FILE`: a BicycleParameters text file
 * (benchmark parameters or raw measurements, see bike_io_bp.h) as a design
 * JSON with its uncertainties. */
#include "bike_cli.h"
#include "bike_cli_opt.h"
#include "bike_io.h"
#include "bike_io_bp.h"
#include "bike_io_json.h"
#include "bike_io_yeadon.h"
#include "bike_report_json.h"
#include "bike_text.h"

#include <stdio.h>
#include <stdlib.h>
#include <string.h>

static const char USAGE[] =
    "bikedesign import FILE [-o OUT.json] [--name N] [--source S]\n"
    "                        [--description D] [--allow-unphysical]\n"
    "                        [--allow-spread] [--json]\n"
    "       bikedesign import BIKE_MEASURED.txt --rider MEAS.txt "
    "--rider-config CFG.txt\n"
    "                        [--rider-rule exact|package] [--rider-name N] "
    "[-o OUT.json] ...";

static const char ABOUT[] =
    "Reads a bicycle from a text file of the BicycleParameters Python "
    "package\n(J. K. Moore et al.) and writes it as a design JSON:\n"
    "  - NAMEBenchmark.txt: the benchmark parameters ('lam' is lambda), "
    "each\n    'name = value' or 'name = value+/-sigma'; redundant keys "
    "(IRzz, IFzz,\n    yB, yH, ...) are checked and dropped; a handlebar G "
    "and fork S measured\n    apart are combined into the front frame H "
    "(or checked against it);\n"
    "  - NAMEMeasured.txt: raw measurements (lengths, angles, masses, "
    "pendulum\n    periods); the 26 parameters are computed as the package "
    "does (Moore\n    et al. 2009, Moore 2012), with first-order "
    "uncertainties.\n"
    "Comma-separated repeated values are averaged, each such line noted; "
    "two\nvalues of a line that differ by more than 3 standard deviations "
    "(their\n+/- sigma, or 10% of each value without one) and by more than "
    "10% refuse\nthe file (a decimal comma, 'c = 0,0686', reads as two "
    "values), unless\n--allow-spread.  A line without +/- has no "
    "uncertainty (noted).  '#' starts\na comment.  The design keeps the "
    "standard deviations (\"uncertainty\") and is\nmarked \"measured\": "
    "a principal moment of inertia may exceed the sum of the\nother two "
    "by up to max(" BIKE_STR(BIKE_MEASURED_NSIGMA)
    " sigma, 3% of the largest) (measurement\nerror), with a warning.  The "
    "design must be one every command accepts (the\nmodel can be built "
    "from it).  Notes on what was checked, combined or\ndropped go to "
    "stderr.  FILE must be a regular file (not standard input).\n"
    "With --rider the bicycle (a raw measurement file with its fit "
    "geometry,\nhbb lcs lsp lst lamst whb LhbR LhbF) gets the rider of a "
    "yeadon measurement\nfile placed on it with the configuration file "
    "(BicycleParameters' rider\nfiles, riders/NAME/RawData/): the rider "
    "sits on the saddle, hands on the\ngrips, feet at the bottom bracket "
    "(a posture it cannot reach is refused,\nnaming the measurement).  The "
    "design's 26 parameters are then those of the\nbicycle with the rider "
    "rigid in its rear frame (as BicycleParameters'\nadd_rider gives "
    "them), its \"rider\" object holds the rider (mass, mass centre,\n"
    "inertia, posture, the upper body that leans), its \"fit\" the "
    "geometry;\nthe uncertainties are the bicycle's, the rider taken as "
    "exact.  --rider-rule\npackage reproduces the yeadon package's "
    "inertias (with its three defects,\nbike_yeadon.h) to compare with "
    "BicycleParameters.";

static const char EPILOGUE[] =
    "An existing OUT.json is replaced only with --force, and never when it "
    "is the\ninput file.  Exit: 0 ok, 1 the output could not be written, "
    "2 bad usage or\ninput (the message names the line and the key; "
    "nothing is written).";

/* The longest design name and source (bike_design holds them and a
 * NUL). */
#define NAME_MAX_LEN (sizeof(((bike_design *)0)->name) - 1)
#define SOURCE_MAX_LEN (sizeof(((bike_design *)0)->source) - 1)
#define DESCRIPTION_MAX_LEN (sizeof(((bike_design *)0)->description) - 1)

typedef struct import_args {
    const char *path, *outpath, *name, *source, *description;
    const char *rider, *rider_config, *rider_name;
    int json, allow_unphysical, allow_spread, force;
    int rider_rule, rider_rule_given; /* bike_yeadon_rule */
} import_args;


/* A text of 1 to max bytes of UTF-8 (a design JSON must be UTF-8). */
static int parse_text(const char *s, size_t max, void *target)
{
    size_t n = strlen(s);

    if ((n == 0) || (n > max) || !bike_json_utf8_valid(s, NULL)) {
        return -1;
    }
    *(const char **)target = s;
    return 0;
}

static int parse_name(const char *s, void *target)
{
    return parse_text(s, NAME_MAX_LEN, target);
}

static int parse_source(const char *s, void *target)
{
    return parse_text(s, SOURCE_MAX_LEN, target);
}

static int parse_description(const char *s, void *target)
{
    return parse_text(s, DESCRIPTION_MAX_LEN, target);
}

static int parse_rule(const char *s, void *target)
{
    if (strcmp(s, "exact") == 0) {
        *(int *)target = BIKE_YEADON_EXACT;
    } else if (strcmp(s, "package") == 0) {
        *(int *)target = BIKE_YEADON_PACKAGE;
    } else {
        return -1;
    }
    return 0;
}

static int parse_rider_name(const char *s, void *target)
{
    return parse_text(s, sizeof(((bike_design_rider *)0)->name) - 1,
                      target);
}

static int parse(int argc, char **argv, import_args *a)
{
    char rule[64], srule[64], drule[64];
    const bike_opt opts[] = {
        {.name = "-o", .alias = "--out", .kind = BIKE_OPT_STRING,
         .arg = "OUT.json", .show = "stdout", .target = &a->outpath,
         .help = "write the design there (atomically)",
         .rule = "needs a file name"},
        {.name = "--name", .kind = BIKE_OPT_CALL, .arg = "N",
         .show = "the file's base name without '.txt' and a trailing "
                 "'Benchmark' or 'Measured'",
         .help = "the design's name", .target = &a->name,
         .parse = parse_name, .rule = rule},
        {.name = "--source", .kind = BIKE_OPT_CALL, .arg = "S",
         .show = "the file's name",
         .help = "the design's \"source\"", .target = &a->source,
         .parse = parse_source, .rule = srule},
        {.name = "--description", .kind = BIKE_OPT_CALL, .arg = "D",
         .show = "none", .target = &a->description,
         .help = "the design's \"description\": what the bicycle is",
         .parse = parse_description, .rule = drule},
        {.name = "--allow-unphysical", .kind = BIKE_OPT_FLAG,
         .help = "accept a triangle-inequality violation beyond the "
                 "tolerance (the design records \"allow_unphysical\")",
         .target = &a->allow_unphysical},
        {.name = "--allow-spread", .kind = BIKE_OPT_FLAG,
         .help = "average repeated values of a line that differ by more "
                 "than 3 sigma and 10% (noted)",
         .target = &a->allow_spread},
        {.name = "--rider", .kind = BIKE_OPT_STRING, .arg = "MEAS.txt",
         .target = &a->rider,
         .help = "put the rider of this yeadon measurement file on the "
                 "bicycle (needs --rider-config)",
         .rule = "needs a file name"},
        {.name = "--rider-config", .kind = BIKE_OPT_STRING, .arg = "CFG.txt",
         .target = &a->rider_config,
         .help = "the rider's yeadon configuration file on this bicycle",
         .rule = "needs a file name"},
        {.name = "--rider-rule", .kind = BIKE_OPT_CALL,
         .arg = "exact|package", .show = "exact",
         .help = "Yeadon's model as defined (exact) or as the yeadon "
                 "package computes it (package)",
         .target = &a->rider_rule, .given = &a->rider_rule_given,
         .parse = parse_rule, .rule = "must be exact or package"},
        {.name = "--rider-name", .kind = BIKE_OPT_CALL, .arg = "N",
         .show = "the measurement file's name before 'YeadonMeas.txt'",
         .help = "the rider's name", .target = &a->rider_name,
         .parse = parse_rider_name,
         .rule = "needs a name of 1 to 63 bytes of UTF-8"},
        bike_cli_opt_force("replace an existing OUT.json (never the input "
                           "itself)",
                           &a->force),
        {.name = "--json", .kind = BIKE_OPT_FLAG,
         .help = "print a summary as one JSON object on stdout",
         .target = &a->json},
    };
    const bike_cli_spec spec = {"import", USAGE, ABOUT, EPILOGUE, opts,
                                sizeof(opts) / sizeof(opts[0]), "input", 1,
                                &a->path, NULL};

    (void)snprintf(rule, sizeof(rule),
                   "needs a name of 1 to %zu bytes of UTF-8", NAME_MAX_LEN);
    (void)snprintf(srule, sizeof(srule),
                   "needs a text of 1 to %zu bytes of UTF-8", SOURCE_MAX_LEN);
    (void)snprintf(drule, sizeof(drule),
                   "needs a text of 1 to %zu bytes of UTF-8",
                   DESCRIPTION_MAX_LEN);
    return bike_cli_parse(&spec, argc, argv);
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

/* The design of an imported file: its parameters, uncertainties and
 * accepted violations, marked as measured data. */
static void fill_design(const bike_io_bp_result *r, const import_args *a,
                        bike_design *d)
{
    size_t k;

    memset(d, 0, sizeof(*d));
    d->p = r->p;
    if (a->name != NULL) {
        (void)snprintf(d->name, sizeof(d->name), "%s", a->name);
    } else {
        default_name(a->path, d->name, sizeof(d->name));
    }
    if (a->source != NULL) {
        (void)snprintf(d->source, sizeof(d->source), "%s", a->source);
    } else {
        const char *base = strrchr(a->path, '/');
        base = (base != NULL) ? base + 1 : a->path;
        (void)snprintf(d->source, sizeof(d->source),
                       "BicycleParameters %s file %s (J. K. Moore et al., "
                       "moorepants/BicycleParameters)",
                       (r->kind == BIKE_IO_BP_RAW) ? "raw measurement"
                                                   : "benchmark parameter",
                       base);
    }
    if (a->description != NULL) {
        (void)snprintf(d->description, sizeof(d->description), "%s",
                       a->description);
    }
    d->measured = 1;
    d->has_uncertainty = (r->n_uncertain > 0);
    for (k = 0; k < BIKE_NPARAMS; k++) {
        d->sigma[k] = r->sigma[k];
        d->has_sigma[k] = r->has_sigma[k];
    }
    d->has_correlation = r->has_corr;
    if (r->has_corr) {
        memcpy(d->corr, r->corr, sizeof(d->corr));
    }
    for (k = 0; k < r->nviol; k++) {
        if (r->viol[k].beyond) {
            d->allow_unphysical = 1;
        }
    }
    d->nviol = r->nviol;
    memcpy(d->viol, r->viol, sizeof(d->viol));
    d->has_fit = (r->kind == BIKE_IO_BP_RAW);
    for (k = 0; k < BIKE_RIDER_NFIT; k++) {
        d->has_fit = d->has_fit && r->has_fit[k];
    }
    if (d->has_fit) {
        d->fit = r->fit;
    }
}

/* Reads the file into r and d; prints the error (exit 2, 1 out of
 * memory). */
static int load(const import_args *a, bike_io_bp_result *r, bike_design *d)
{
    bike_io_bp_opts opts;
    bike_err err;
    int st;

    bike_io_bp_opts_default(&opts);
    opts.allow_unphysical = a->allow_unphysical;
    opts.allow_spread = a->allow_spread;
    st = bike_io_bp_read_file(a->path, &opts, r, &err);
    if (st != BIKE_OK) {
        bike_cli_fail("import", NULL, &err);
        return (st == BIKE_ENOMEM) ? BIKE_EXIT_FAIL : BIKE_EXIT_USAGE;
    }
    fill_design(r, a, d);
    return BIKE_EXIT_OK;
}

/* The rider's name: --rider-name, or the measurement file's base name
 * before "YeadonMeas.txt" (else before ".txt"). */
static void rider_name(const import_args *a, char *name, size_t cap)
{
    static const char *const SUFFIX[2] = {"YeadonMeas.txt", ".txt"};
    const char *base = strrchr(a->rider, '/');
    size_t n, k;

    if (a->rider_name != NULL) {
        (void)snprintf(name, cap, "%s", a->rider_name);
        return;
    }
    base = (base != NULL) ? base + 1 : a->rider;
    (void)snprintf(name, cap, "%s", base);
    n = strlen(name);
    for (k = 0; k < 2; k++) {
        size_t ls = strlen(SUFFIX[k]);
        if ((n > ls) && (strcmp(name + n - ls, SUFFIX[k]) == 0)) {
            name[n - ls] = '\0';
            break;
        }
    }
}

/* The bicycle of a raw file with the rider placed on it (bike_io_rider_
 * load) into rr, its design (the combination, with the "rider" and "fit"
 * objects) into d; prints the error (exit 2, 1 out of memory). */
static int load_ridden(const import_args *a, bike_io_rider *rr,
                       bike_design *d)
{
    bike_design *bare = malloc(sizeof(*bare));
    bike_io_bp_opts opts;
    bike_yeadon_opts yo;
    char name[64];
    bike_err err;
    int st;

    if (bare == NULL) {
        bike_cli_error("import", "out of memory");
        return BIKE_EXIT_FAIL;
    }
    bike_io_bp_opts_default(&opts);
    opts.allow_unphysical = a->allow_unphysical;
    opts.allow_spread = a->allow_spread;
    bike_yeadon_opts_default(&yo);
    yo.rule = (bike_yeadon_rule)a->rider_rule;
    st = bike_io_rider_load(a->path, a->rider, a->rider_config, &opts, &yo,
                            rr, &err);
    if (st == BIKE_OK) {
        fill_design(&rr->bike, a, bare);
        rider_name(a, name, sizeof(name));
        bike_io_design_rider_from(bare, &rr->rider, name, a->rider,
                                  a->rider_config);
        st = bike_io_design_swap_rider(bare, d, &err);
    }
    free(bare);
    if (st != BIKE_OK) {
        bike_cli_fail("import", NULL, &err);
        return (st == BIKE_ENOMEM) ? BIKE_EXIT_FAIL : BIKE_EXIT_USAGE;
    }
    return BIKE_EXIT_OK;
}

/* The rider options need each other. */
static int check_rider_opts(const import_args *a)
{
    if ((a->rider == NULL) && (a->rider_config != NULL)) {
        return bike_cli_option_error("import", USAGE, "--rider-config",
                                     "--rider-config: needs --rider "
                                     "MEAS.txt");
    }
    if ((a->rider == NULL) &&
        ((a->rider_name != NULL) || a->rider_rule_given)) {
        return bike_cli_option_error(
            "import", USAGE,
            (a->rider_name != NULL) ? "--rider-name" : "--rider-rule",
            "%s: needs --rider MEAS.txt",
            (a->rider_name != NULL) ? "--rider-name" : "--rider-rule");
    }
    if ((a->rider != NULL) && (a->rider_config == NULL)) {
        return bike_cli_option_error("import", USAGE, "--rider",
                                     "--rider: needs --rider-config "
                                     "CFG.txt (the rider's joint angles on "
                                     "this bicycle)");
    }
    return BIKE_CLI_RUN;
}

/* Writes text to the output file or stdout, then the notes and
 * warnings. */
static int write_out(const import_args *a, const bike_io_bp_result *r,
                     const bike_design *d, const char *text)
{
    bike_err err;
    size_t k;
    int st;

    if (a->outpath != NULL) {
        st = bike_io_write_output(a->outpath, a->path, text, strlen(text),
                                  a->force, &err);
        if (st != BIKE_OK) {
            bike_cli_fail("import", NULL, &err);
            return bike_cli_exit_code(st);
        }
    }
    for (k = 0; k < r->nnotes; k++) {
        bike_cli_warn("import", "%s: note: %s", a->path, r->notes[k]);
    }
    bike_cli_warn_violations("import", a->path, r->viol, r->nviol);
    if (a->outpath != NULL) {
        bike_text t = BIKE_TEXT_INIT;
        bike_text_rider(&t, d);
        fprintf(a->json ? stderr : stdout,
                "wrote %s (design \"%s\" from %s, %s)\n", a->outpath,
                d->name, a->path, bike_text_str(&t));
        bike_text_free(&t);
    } else if (!a->json) {
        fputs(text, stdout);
    }
    return BIKE_EXIT_OK;
}

int bike_cmd_import(int argc, char **argv)
{
    import_args a = {NULL, NULL, NULL, NULL, NULL, NULL, NULL, NULL,
                     0,    0,    0,    0,    BIKE_YEADON_EXACT, 0};
    bike_io_rider *rr = NULL;
    bike_design *d = NULL;
    char *text = NULL;
    int code;

    if (((code = parse(argc, argv, &a)) != BIKE_CLI_RUN) ||
        ((code = check_rider_opts(&a)) != BIKE_CLI_RUN)) {
        return code;
    }
    /* The output is checked before the work: not an input, not a folder,
     * not an existing file without --force. */
    if (a.outpath != NULL) {
        const char *in[3] = {a.path, a.rider, a.rider_config};
        size_t k;
        for (k = 0; k < 3; k++) {
            bike_err err;
            int st;
            if ((k > 0) && (in[k] == NULL)) {
                continue;
            }
            st = bike_io_check_output(a.outpath, in[k], a.force, &err);
            if (st != BIKE_OK) {
                bike_cli_fail("import", NULL, &err);
                return bike_cli_exit_code(st);
            }
        }
    }
    rr = malloc(sizeof(*rr));
    d = malloc(sizeof(*d));
    if ((rr == NULL) || (d == NULL)) {
        bike_cli_error("import", "out of memory");
        code = BIKE_EXIT_FAIL;
    } else if ((code = (a.rider != NULL) ? load_ridden(&a, rr, d)
                                         : load(&a, &rr->bike, d)) ==
               BIKE_EXIT_OK) {
        text = bike_io_design_json(d);
        if (text == NULL) {
            bike_cli_error("import", "out of memory");
            code = BIKE_EXIT_FAIL;
        } else {
            code = write_out(&a, &rr->bike, d, text);
        }
    }
    if ((code == BIKE_EXIT_OK) && a.json) {
        code = bike_cli_print_json(
            "import",
            bike_report_json_import(d, &rr->bike, a.path, a.outpath));
    }
    free(text);
    free(rr);
    free(d);
    return code;
}
