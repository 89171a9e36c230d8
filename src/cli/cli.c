/* cli.c: the subcommand table, top-level usage and shared CLI helpers. */
#include "bike_cli.h"
#include "bike_io.h"
#include "bike_io_json.h"
#include "bike_model.h"
#include "bike_report.h"
#include "bike_serve.h"

#include <errno.h>
#include <math.h>
#include <stdarg.h>
#include <stdint.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

int bike_cli_main(int argc, char **argv);

static const bike_cmd COMMANDS[] = {
    {"eig", bike_cmd_eig, "eigenvalues over speed and the self-stable speeds"},
    {"sim", bike_cmd_sim, "time response with no control or with feedback"},
    {"gains", bike_cmd_gains, "feedback gain from the root locus"},
    {"search", bike_cmd_search, "search designs self-stable from low speed"},
    {"analyze", bike_cmd_analyze, "the whole report on one design"},
    {"compare", bike_cmd_compare, "compare designs side by side"},
    {"sensitivity", bike_cmd_sensitivity,
     "exact derivatives of the weave and capsize speeds"},
    {"study", bike_cmd_study, "sweeps, maps and Pareto fronts of a design"},
    {"import", bike_cmd_import, "read a BicycleParameters text file"},
    {"export", bike_cmd_export, "write a design as BicycleParameters text"},
    {"gallery", bike_cmd_gallery, "list designs/ in designs/README.md"},
    {"serve", bike_cmd_serve, "the design page in the browser (and its API)"},
};

#define NCOMMANDS (sizeof(COMMANDS) / sizeof(COMMANDS[0]))

static void usage(FILE *f)
{
    size_t i;

    fprintf(f, "Usage: bikedesign <command> [options] [files]\n\n"
               "Designs self-stable bicycles with the linearized "
               "Whipple-Carvallo\nbenchmark model (Meijaard et al. 2007).\n\n"
               "Commands:\n");
    for (i = 0; i < NCOMMANDS; i++) {
        fprintf(f, "  %-11s %s\n", COMMANDS[i].name, COMMANDS[i].summary);
    }
    fprintf(f, "\nEvery command takes --help and --json.  Exit status: 0 ok, "
               "1 the work\nfailed (e.g. no stable design), 2 bad usage or "
               "bad input.\n");
}

int bike_cli_main(int argc, char **argv)
{
    size_t i;

    if (argc < 2) {
        usage(stderr);
        return BIKE_EXIT_USAGE;
    }
    if ((strcmp(argv[1], "--help") == 0) || (strcmp(argv[1], "-h") == 0) ||
        (strcmp(argv[1], "help") == 0)) {
        usage(stdout);
        return BIKE_EXIT_OK;
    }
    for (i = 0; i < NCOMMANDS; i++) {
        if (strcmp(argv[1], COMMANDS[i].name) == 0) {
            return COMMANDS[i].fn(argc - 1, argv + 1);
        }
    }
    fprintf(stderr, "bikedesign: unknown command '%s'\n"
                    "Try 'bikedesign --help'.\n",
            argv[1]);
    return BIKE_EXIT_USAGE;
}

void bike_cli_error(const char *cmd, const char *fmt, ...)
{
    va_list ap;

    fprintf(stderr, "bikedesign: %s: ", cmd);
    va_start(ap, fmt);
    vfprintf(stderr, fmt, ap);
    va_end(ap);
    fputc('\n', stderr);
}

int bike_cli_usage_error(const char *cmd, const char *usage_text,
                         const char *fmt, ...)
{
    va_list ap;

    fprintf(stderr, "bikedesign: %s: ", cmd);
    va_start(ap, fmt);
    vfprintf(stderr, fmt, ap);
    va_end(ap);
    fprintf(stderr, "\nUsage: %s\nTry 'bikedesign %s --help'.\n", usage_text,
            cmd);
    return BIKE_EXIT_USAGE;
}

int bike_cli_exit_code(int status)
{
    switch (status) {
    case BIKE_OK:
        return BIKE_EXIT_OK;
    case BIKE_EFAIL:
    case BIKE_ENOMEM:
        return BIKE_EXIT_FAIL;
    default:
        return BIKE_EXIT_USAGE;
    }
}

int bike_cli_parse_double(const char *s, double *out)
{
    char *end;
    double v;

    if ((s == NULL) || (*s == '\0')) {
        return -1;
    }
    errno = 0;
    v = strtod(s, &end);
    if ((*end != '\0') || (errno == ERANGE && fabs(v) > 1.0) ||
        !isfinite(v)) {
        return -1;
    }
    *out = v;
    return 0;
}

int bike_cli_parse_size(const char *s, size_t *out)
{
    char *end;
    unsigned long long v;

    if ((s == NULL) || (*s < '0') || (*s > '9')) {
        return -1;
    }
    errno = 0;
    v = strtoull(s, &end, 10);
    if ((*end != '\0') || (errno != 0) || (v > SIZE_MAX)) {
        return -1;
    }
    *out = (size_t)v;
    return 0;
}

int bike_cli_parse_list(const char *s, double *out, size_t n)
{
    char buf[256];
    char *tok, *save = NULL;
    size_t i = 0, len;

    if (s == NULL) {
        return -1;
    }
    len = strlen(s);
    if (len >= sizeof(buf)) {
        return -1;
    }
    memcpy(buf, s, len + 1);
    /* strtok_r is POSIX; split by hand to stay in C11. */
    tok = buf;
    (void)save;
    while (tok != NULL) {
        char *comma = strchr(tok, ',');
        if (comma != NULL) {
            *comma = '\0';
        }
        if ((i >= n) || (bike_cli_parse_double(tok, &out[i]) != 0)) {
            return -1;
        }
        i++;
        tok = (comma != NULL) ? comma + 1 : NULL;
    }
    return (i == n) ? 0 : -1;
}

int bike_cli_opt(int argc, char **argv, int *i, const char *name,
                 const char **val)
{
    const char *a = argv[*i];
    size_t n = strlen(name);

    if (strncmp(a, name, n) != 0) {
        return 0;
    }
    if (a[n] == '=') {
        *val = a + n + 1;
        return 1;
    }
    if (a[n] != '\0') {
        return 0;
    }
    if (*i + 1 >= argc) {
        return -1;
    }
    *i += 1;
    *val = argv[*i];
    return 1;
}

int bike_cli_print_json(const char *cmd, bike_json *o)
{
    char *s = bike_json_text(o);

    bike_json_free(o);
    if (s == NULL) {
        bike_cli_error(cmd, "out of memory");
        return BIKE_EXIT_FAIL;
    }
    bike_cli_print_text(s);
    free(s);
    return BIKE_EXIT_OK;
}

void bike_cli_print_text(const char *text)
{
    printf("%s\n", text);
}

int bike_cli_open_out(const char *cmd, const char *dir, unsigned formats,
                      bike_out **out)
{
    bike_err err;
    int st;

    *out = NULL;
    if (dir == NULL) {
        return BIKE_EXIT_OK;
    }
    st = bike_out_open(dir, out, &err);
    if (st != BIKE_OK) {
        bike_cli_error(cmd, "%s", err.msg);
        return bike_cli_exit_code(st);
    }
    bike_plot_set_formats(*out, formats);
    return BIKE_EXIT_OK;
}

int bike_cli_commit(const char *cmd, bike_out *out)
{
    bike_err err;
    int st;

    if (out == NULL) {
        return BIKE_EXIT_OK;
    }
    st = bike_out_commit(out, &err);
    if (st != BIKE_OK) {
        bike_cli_error(cmd, "%s", err.msg);
        return bike_cli_exit_code(st);
    }
    return BIKE_EXIT_OK;
}

void bike_cli_warn_violations(const char *cmd, const char *path,
                              const bike_params_violation *v, size_t n)
{
    size_t i;

    for (i = 0; i < n; i++) {
        char buf[512];
        bike_cli_error(cmd, "%s: warning: %s", path,
                       bike_params_violation_text(buf, sizeof(buf), &v[i]));
    }
}

int bike_cli_load_design(const char *cmd, const char *path,
                         struct bike_design *d, struct bike_model *m)
{
    bike_err err;
    int st = bike_io_load_design(path, d, &err);

    if (st == BIKE_OK) {
        bike_cli_warn_violations(cmd, path, d->viol, d->nviol);
    }

    if (st == BIKE_OK) {
        st = bike_model_from_params(&d->p, m, &err);
        if (st != BIKE_OK) {
            bike_err_prefix(&err, path);
        }
    }
    if (st != BIKE_OK) {
        bike_cli_error(cmd, "%s", err.msg);
        return BIKE_EXIT_USAGE;
    }
    return BIKE_EXIT_OK;
}

int bike_cli_start(const char *cmd, const char *path, const char *outdir,
                   unsigned formats, bike_design *d, bike_model *m, bike_out **out)
{
    *out = NULL;
    if (bike_cli_load_design(cmd, path, d, m) != BIKE_EXIT_OK) {
        return BIKE_EXIT_USAGE;
    }
    return bike_cli_open_out(cmd, outdir, formats, out);
}

int bike_cli_positional(const char *cmd, const char *usage, const char *arg,
                        const char **path, const char *what)
{
    if ((arg[0] == '-') && (arg[1] != '\0')) {
        return bike_cli_usage_error(cmd, usage, "unknown option '%s'", arg);
    }
    if (*path != NULL) {
        return bike_cli_usage_error(cmd, usage, "one %s file only ('%s')",
                                    what, arg);
    }
    *path = arg;
    return 0;
}
