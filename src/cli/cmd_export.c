/* cmd_export.c: `bikedesign export DESIGN.json`: a design as a
 * BicycleParameters benchmark text file (see bike_io_bp.h). */
#include "bike_cli.h"
#include "bike_io.h"
#include "bike_io_bp.h"

#include <cjson/cJSON.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

static const char USAGE[] =
    "bikedesign export DESIGN.json [-o OUT.txt] [--json]";

static void help(void)
{
    printf("Usage: %s\n\n"
           "Writes a design in the plain-text benchmark-parameter format of "
           "the\nBicycleParameters Python package: one 'name = value' line "
           "per parameter\n('lam' for lambda), every number in the shortest "
           "form that reads back\nexactly, so that import -> export -> "
           "import gives the same design.\n\n"
           "  -o OUT.txt   write the text there (atomically); default: "
           "stdout\n"
           "  --json       print a summary (with the text) as one JSON "
           "object\n"
           "  --help       this text\n\n"
           "Exit: 0 ok, 2 bad usage or input.\n",
           USAGE);
}

int bike_cmd_export(int argc, char **argv)
{
    const char *path = NULL, *outpath = NULL, *val;
    int json = 0, r, st, i;
    bike_design d;
    bike_err err;
    char *text, comment[sizeof(d.name) + 64];

    for (i = 1; i < argc; i++) {
        if (strcmp(argv[i], "--help") == 0) {
            help();
            return BIKE_EXIT_OK;
        } else if (strcmp(argv[i], "--json") == 0) {
            json = 1;
        } else if (((r = bike_cli_opt(argc, argv, &i, "-o", &val)) != 0) ||
                   ((r = bike_cli_opt(argc, argv, &i, "--out", &val)) != 0)) {
            if ((r < 0) || (val[0] == '\0')) {
                return bike_cli_usage_error("export", USAGE,
                                            "-o: needs a file name");
            }
            outpath = val;
        } else if (bike_cli_positional("export", USAGE, argv[i], &path,
                                       "design") != 0) {
            return BIKE_EXIT_USAGE;
        }
    }
    if (path == NULL) {
        return bike_cli_usage_error("export", USAGE, "no design file given");
    }
    st = bike_io_load_design(path, &d, &err);
    if (st != BIKE_OK) {
        bike_cli_error("export", "%s", err.msg);
        return BIKE_EXIT_USAGE;
    }
    (void)snprintf(comment, sizeof(comment),
                   "%s: benchmark parameters (SI units), bikedesign export",
                   d.name);
    /* Standard deviations go with their values (value+/-sigma), so that
     * import reads back the same design. */
    text = d.has_uncertainty
               ? bike_io_bp_text_sigma(&d.p, d.sigma, d.has_sigma, comment)
               : bike_io_bp_text(&d.p, comment);
    if (text == NULL) {
        bike_cli_error("export", "out of memory");
        return BIKE_EXIT_FAIL;
    }
    if (outpath != NULL) {
        st = bike_io_write_atomic(outpath, text, strlen(text), &err);
        if (st != BIKE_OK) {
            free(text);
            bike_cli_error("export", "%s", err.msg);
            return bike_cli_exit_code(st);
        }
        fprintf(json ? stderr : stdout, "wrote %s (design \"%s\")\n",
                outpath, d.name);
    } else if (!json) {
        fputs(text, stdout);
    }
    if (json) {
        cJSON *o = cJSON_CreateObject();
        char *s;
        cJSON_AddStringToObject(o, "file", path);
        cJSON_AddStringToObject(o, "name", d.name);
        if (outpath != NULL) {
            cJSON_AddStringToObject(o, "out", outpath);
        } else {
            cJSON_AddNullToObject(o, "out");
        }
        cJSON_AddStringToObject(o, "text", text);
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
