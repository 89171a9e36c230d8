/* cli.c: the subcommand table, top-level usage and shared CLI helpers. */
#define _GNU_SOURCE
#include "bike_cli.h"
#include "bike_eig.h"
#include "bike_io.h"
#include "bike_io_json.h"
#include "bike_mem.h"
#include "bike_model.h"
#include "bike_report.h"
#include "bike_serve.h"

#include <errno.h>
#include <malloc.h>
#include <math.h>
#include <signal.h>
#include <stdarg.h>
#include <stdint.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

int bike_cli_main(int argc, char **argv);

/* What --json reports when a command fails before printing its result:
 * the first error (bike_cli_error, bike_cli_fail, bike_cli_usage_error,
 * bike_cli_option_error) with its kind and place, and whether stdout
 * already holds the result.  One process runs one command, so this is the
 * process's state (set up by bike_cli_main). */
static struct {
    int json;             /* --json among the words */
    int printed;          /* bike_cli_print_text wrote the result */
    const char *cmd;      /* the command word (or NULL) */
    int have;             /* err holds the first error */
    bike_err err;
} g_cli;

/* Keeps the first error of the command. */
static void record(const bike_err *e)
{
    if (!g_cli.have) {
        g_cli.err = *e;
        g_cli.have = 1;
    }
}

/* A message of the CLI's own (printf-style), with no kind or place. */
static void record_text(const char *fmt, va_list ap)
{
    char text[BIKE_ERR_MSG];
    bike_err e;

    (void)vsnprintf(text, sizeof(text), fmt, ap);
    (void)bike_err_set(&e, BIKE_EINVAL, "%s", text);
    record(&e);
}

static const bike_cmd COMMANDS[] = {
    {"eig", bike_cmd_eig, "eigenvalues over speed and the self-stable speeds"},
    {"sim", bike_cmd_sim, "time response with no control or with feedback"},
    {"gains", bike_cmd_gains, "feedback gain from the root locus"},
    {"handling", bike_cmd_handling,
     "the rider as a controller: loop gains and handling quality"},
    {"experiments", bike_cmd_experiments,
     "the balance-assist bicycle against its measured weave"},
    {"search", bike_cmd_search, "search designs self-stable from low speed"},
    {"analyze", bike_cmd_analyze, "the whole report on one design"},
    {"compare", bike_cmd_compare, "compare designs side by side"},
    {"sensitivity", bike_cmd_sensitivity,
     "exact derivatives of the weave and capsize speeds"},
    {"study", bike_cmd_study, "sweeps, maps and Pareto fronts of a design"},
    {"import", bike_cmd_import, "read a BicycleParameters text file"},
    {"export", bike_cmd_export, "write a design as BicycleParameters text"},
    {"new", bike_cmd_new, "a template design, search or study to start from"},
    {"parts", bike_cmd_parts, "a bicycle's parameters from its parts"},
    {"gallery", bike_cmd_gallery, "list designs/ in designs/README.md"},
    {"validate", bike_cmd_validate,
     "every published number computed again, in one report"},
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
    fprintf(f, "\nEvery command takes --help, --version and --json; "
               "'bikedesign help CMD'\nprints CMD's --help (and man "
               "bikedesign-CMD, once installed).\n"
               "Exit status: 0 ok, 1 the work failed (e.g. no "
               "stable design) or a\nfile could not be written, 2 bad usage or bad "
               "input.  A file or folder named by a relative path that does\nnot exist here is looked "
               "up in $BIKEDESIGN_DATA, then in the installed\ndata "
               "PREFIX/share/bikedesign, as PATH and as designs/PATH "
               "(bikedesign(1)).\n");
}

/* The process, before any command: OpenBLAS on the calling thread only;
 * under an address-space limit one malloc arena for every thread (glibc
 * reserves 64 MB of address space for each thread's arena); a file-size
 * limit (ulimit -f) makes a write fail with EFBIG, reported with its
 * file, instead of killing the process (SIGXFSZ). */
static void process_init(void)
{
    bike_eig_serial();
    if (bike_mem_limited()) {
        (void)mallopt(M_ARENA_MAX, 1);
    }
    (void)signal(SIGXFSZ, SIG_IGN);
}

/* `bikedesign help CMD`: CMD's own --help (what `bikedesign CMD --help`
 * prints, from its option table). */
static int help_command(int argc, char **argv)
{
    char *words[3];
    size_t i;

    if (argc > 3) {
        bike_err e;
        (void)bike_err_set(&e, BIKE_EINVAL,
                           "help takes one command, got %d words", argc - 2);
        record(&e);
        fprintf(stderr, "bikedesign: %s\nTry 'bikedesign --help'.\n", e.msg);
        return BIKE_EXIT_USAGE;
    }
    for (i = 0; i < NCOMMANDS; i++) {
        if (strcmp(argv[2], COMMANDS[i].name) == 0) {
            words[0] = argv[2];
            words[1] = (char *)"--help";
            words[2] = NULL;
            g_cli.cmd = COMMANDS[i].name;
            return COMMANDS[i].fn(2, words);
        }
    }
    {
        bike_err e;
        (void)bike_err_set(&e, BIKE_EINVAL, "help: unknown command '%s'",
                           argv[2]);
        record(&e);
    }
    fprintf(stderr, "bikedesign: help: unknown command '%s'\n"
                    "Try 'bikedesign --help'.\n",
            argv[2]);
    return BIKE_EXIT_USAGE;
}

/* The command's words up to the chosen one. */
static int dispatch(int argc, char **argv)
{
    size_t i;

    process_init();
    if (argc < 2) {
        usage(stderr);
        return BIKE_EXIT_USAGE;
    }
    if ((strcmp(argv[1], "--help") == 0) || (strcmp(argv[1], "-h") == 0) ||
        ((strcmp(argv[1], "help") == 0) && (argc == 2))) {
        usage(stdout);
        return BIKE_EXIT_OK;
    }
    if (strcmp(argv[1], "help") == 0) {
        return help_command(argc, argv);
    }
    if (strcmp(argv[1], "--version") == 0) {
        printf("%s\n", bike_cli_version());
        return BIKE_EXIT_OK;
    }
    for (i = 0; i < NCOMMANDS; i++) {
        if (strcmp(argv[1], COMMANDS[i].name) == 0) {
            g_cli.cmd = COMMANDS[i].name;
            return COMMANDS[i].fn(argc - 1, argv + 1);
        }
    }
    {
        bike_err e;
        (void)bike_err_set(&e, BIKE_EINVAL, "unknown command '%s'", argv[1]);
        record(&e);
    }
    fprintf(stderr, "bikedesign: unknown command '%s'\n"
                    "Try 'bikedesign --help'.\n",
            argv[1]);
    return BIKE_EXIT_USAGE;
}

int bike_cli_main(int argc, char **argv)
{
    int code, i;

    memset(&g_cli, 0, sizeof(g_cli));
    for (i = 1; i < argc; i++) {
        if (strcmp(argv[i], "--json") == 0) {
            g_cli.json = 1;
        }
    }
    code = dispatch(argc, argv);
    if (g_cli.json && (code != BIKE_EXIT_OK) && !g_cli.printed) {
        bike_cli_print_error(code);
    }
    return code;
}

void bike_cli_print_error(int code)
{
    const bike_err *e = &g_cli.err;
    bike_json *o;
    char *s;

    if (!g_cli.have) {
        bike_err none;
        (void)bike_err_set(&none, BIKE_EFAIL, "failed with exit code %d",
                           code);
        record(&none);
    }
    o = bike_json_object();
    bike_json_put_str(o, "command", g_cli.cmd);
    bike_json_put_str(o, "error", e->msg);
    bike_json_put_str(o, "file", (e->file[0] != '\0') ? e->file : NULL);
    bike_json_put_str(o, "option", (e->option[0] != '\0') ? e->option : NULL);
    bike_json_put_str(o, "key", (e->key[0] != '\0') ? e->key : NULL);
    bike_json_put_num(o, "line", (e->line > 0) ? (double)e->line : nan(""));
    bike_json_put_num(o, "column",
                      (e->column > 0) ? (double)e->column : nan(""));
    bike_json_put_str(o, "rule", bike_err_rule(e));
    bike_json_put_num(o, "exit_code", (double)code);
    s = bike_json_finish(o);
    if (s != NULL) {
        printf("%s\n", s);
        free(s);
    }
}

void bike_cli_fail(const char *cmd, const char *file, bike_err *err)
{
    bike_err_in_file(err, file);
    fprintf(stderr, "bikedesign: %s: %s\n", cmd, err->msg);
    /* A relative input that is nowhere: say where it was looked for. */
    if ((err->kind == BIKE_ERR_NO_FILE) && (err->file[0] != '\0') &&
        (err->file[0] != '/')) {
        char where[2 * BIKE_CLI_PATH + 256];
        bike_cli_data_where(err->file, where, sizeof(where));
        fprintf(stderr, "bikedesign: %s: (%s)\n", cmd, where);
    }
    record(err);
}

void bike_cli_error_in(const char *cmd, const char *file, const char *fmt, ...)
{
    char text[BIKE_ERR_MSG];
    bike_err e;
    va_list ap;

    va_start(ap, fmt);
    (void)vsnprintf(text, sizeof(text), fmt, ap);
    va_end(ap);
    (void)bike_err_file(&e, BIKE_EINVAL, file, "%s", text);
    bike_cli_fail(cmd, NULL, &e);
}

void bike_cli_error(const char *cmd, const char *fmt, ...)
{
    va_list ap;

    fprintf(stderr, "bikedesign: %s: ", cmd);
    va_start(ap, fmt);
    vfprintf(stderr, fmt, ap);
    va_end(ap);
    fputc('\n', stderr);
    va_start(ap, fmt);
    record_text(fmt, ap);
    va_end(ap);
}

void bike_cli_warn(const char *cmd, const char *fmt, ...)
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
    va_start(ap, fmt);
    record_text(fmt, ap);
    va_end(ap);
    return BIKE_EXIT_USAGE;
}

int bike_cli_option_error(const char *cmd, const char *usage_text,
                          const char *option, const char *fmt, ...)
{
    char text[BIKE_ERR_MSG];
    bike_err e;
    va_list ap;

    va_start(ap, fmt);
    (void)vsnprintf(text, sizeof(text), fmt, ap);
    va_end(ap);
    (void)bike_err_option(&e, BIKE_EINVAL, option, "%s", text);
    fprintf(stderr,
            "bikedesign: %s: %s\nUsage: %s\nTry 'bikedesign %s "
            "--help'.\n",
            cmd, e.msg, usage_text, cmd);
    record(&e);
    return BIKE_EXIT_USAGE;
}

int bike_cli_exit_code(int status)
{
    switch (status) {
    case BIKE_OK:
        return BIKE_EXIT_OK;
    case BIKE_EFAIL:
    case BIKE_ENOMEM:
    case BIKE_EIO:
        return BIKE_EXIT_FAIL;
    default:
        return BIKE_EXIT_USAGE;
    }
}

/* Is s a decimal number: [+-] digits [. digits] [(e|E) [+-] digits], at
 * least one digit in the mantissa?  strtod alone also takes hexadecimal
 * ("0x10" is 16), "inf", "nan" and leading spaces. */
static int decimal(const char *s)
{
    size_t digits = 0;

    if ((*s == '+') || (*s == '-')) {
        s++;
    }
    for (; (*s >= '0') && (*s <= '9'); s++) {
        digits++;
    }
    if (*s == '.') {
        for (s++; (*s >= '0') && (*s <= '9'); s++) {
            digits++;
        }
    }
    if (digits == 0) {
        return 0;
    }
    if ((*s == 'e') || (*s == 'E')) {
        s++;
        if ((*s == '+') || (*s == '-')) {
            s++;
        }
        if ((*s < '0') || (*s > '9')) {
            return 0;
        }
        while ((*s >= '0') && (*s <= '9')) {
            s++;
        }
    }
    return *s == '\0';
}

int bike_cli_parse_double(const char *s, double *out)
{
    char *end;
    double v;

    if ((s == NULL) || !decimal(s)) {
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

/* s without the white space (space, tab, line ends, vertical tab, form
 * feed) at its two ends: the page's x0 field trims each value so. */
static char *trim(char *s)
{
    static const char SPACE[] = " \t\n\v\f\r";
    size_t n;

    s += strspn(s, SPACE);
    n = strlen(s);
    while ((n > 0) && (strchr(SPACE, s[n - 1]) != NULL)) {
        s[--n] = '\0';
    }
    return s;
}

int bike_cli_parse_list(const char *s, double *out, size_t n)
{
    return bike_cli_parse_list_min(s, out, n, n);
}

int bike_cli_parse_list_min(const char *s, double *out, size_t lo,
                            size_t n)
{
    char buf[256];
    double v[BIKE_CLI_LIST_MAX];
    char *tok;
    size_t i = 0, len;

    if ((s == NULL) || (n > BIKE_CLI_LIST_MAX)) {
        return -1;
    }
    len = strlen(s);
    if (len >= sizeof(buf)) {
        return -1;
    }
    memcpy(buf, s, len + 1);
    /* strtok_r is POSIX; split by hand to stay in C11. */
    tok = buf;
    while (tok != NULL) {
        char *comma = strchr(tok, ',');
        if (comma != NULL) {
            *comma = '\0';
        }
        if ((i >= n) || (bike_cli_parse_double(trim(tok), &v[i]) != 0)) {
            return -1;
        }
        i++;
        tok = (comma != NULL) ? comma + 1 : NULL;
    }
    if (i < lo) {
        return -1;
    }
    memcpy(out, v, i * sizeof(v[0]));
    for (; i < n; i++) {
        out[i] = 0.0;
    }
    return 0;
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
    g_cli.printed = 1;
}

/* SIGINT, SIGTERM, SIGHUP while a result folder is open: its staging
 * folder is removed, then the process ends by the signal (the shell's
 * status 130, 143, 129); during the publish the signal waits for its end
 * (bike_out_signal_cleanup). */
static void on_signal(int sig)
{
    if (bike_out_signal_cleanup(sig) != 0) {
        return;
    }
    (void)signal(sig, SIG_DFL);
    (void)raise(sig);
}

static void catch_signals(void)
{
    static const int SIGS[] = {SIGINT, SIGTERM, SIGHUP};
    static int done = 0;
    size_t i;

    if (done) {
        return;
    }
    done = 1;
    for (i = 0; i < sizeof(SIGS) / sizeof(SIGS[0]); i++) {
        struct sigaction sa, old;
        if ((sigaction(SIGS[i], NULL, &old) == 0) &&
            (old.sa_handler == SIG_IGN)) {
            continue; /* ignored by the parent (nohup): keep it so */
        }
        memset(&sa, 0, sizeof(sa));
        sa.sa_handler = on_signal;
        sa.sa_flags = SA_RESTART;
        sigemptyset(&sa.sa_mask);
        (void)sigaction(SIGS[i], &sa, NULL);
    }
}

int bike_cli_open_out(const char *cmd, const char *dir, unsigned formats,
                      int force, bike_out **out)
{
    bike_err err;
    int st;

    *out = NULL;
    if (dir == NULL) {
        return BIKE_EXIT_OK;
    }
    catch_signals();
    st = bike_out_open(dir, cmd, force, out, &err);
    if (st != BIKE_OK) {
        bike_cli_fail(cmd, NULL, &err);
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
        bike_cli_fail(cmd, NULL, &err);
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
        bike_cli_warn(cmd, "%s: warning: %s", path,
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
            bike_err_in_file(&err, path);
        }
    }
    if (st != BIKE_OK) {
        bike_cli_fail(cmd, NULL, &err);
        return BIKE_EXIT_USAGE;
    }
    return BIKE_EXIT_OK;
}

int bike_cli_start(const char *cmd, const char *path, const char *outdir,
                   unsigned formats, int force, bike_design *d, bike_model *m,
                   bike_out **out)
{
    *out = NULL;
    if (bike_cli_load_design(cmd, path, d, m) != BIKE_EXIT_OK) {
        return BIKE_EXIT_USAGE;
    }
    return bike_cli_open_out(cmd, outdir, formats, force, out);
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
