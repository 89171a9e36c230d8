/* cmd_sim.c: `bikedesign sim DESIGN.json --speed V`: the time response of a
 * design from an initial state, with no control or with roll feedback on
 * the steer torque, as a table, a figure and a summary. */
#include "bike_cli.h"
#include "bike_io.h"
#include "bike_model.h"
#include "bike_numeric.h"
#include "bike_report_verify.h"
#include "bike_sim.h"

#include <cjson/cJSON.h>
#include <math.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

static const double DEG = BIKE_PI / 180.0;

static const char USAGE[] =
    "bikedesign sim DESIGN.json --speed V\n"
    "                     [--control none|roll-rate:K|roll-angle:K]\n"
    "                     [--torque-limit N] [--duration 5] [--step 0.01]\n"
    "                     [--x0 5,-2,0,0] [--rtol 1e-8] [--atol 1e-10]\n"
    "                     [--out DIR] [--json]";

static void help(void)
{
    printf("Usage: %s\n\n"
           "Time response of the linearized benchmark bicycle (Meijaard et "
           "al. 2007)\nx' = A(v) x + B u, x = [roll, steer, roll rate, steer "
           "rate], integrated\nwith SUNDIALS ARKODE (explicit Dormand-Prince "
           "5(4), MATLAB ode45's method)\nand reported on a fixed time "
           "grid.  Positive roll and steer are to the\nright.\n\n"
           "  --speed V          forward speed [m/s] (required)\n"
           "  --control LAW      none (default); roll-rate:K, steer torque\n"
           "                     T_delta = -K roll_rate [K in N m s/rad]; or\n"
           "                     roll-angle:K, T_delta = -K roll [N m/rad].\n"
           "                     A negative K steers into the fall.\n"
           "  --torque-limit N   saturate |T_delta| at N > 0 [N m]\n"
           "  --duration T       final time [s] (default 5, > 0)\n"
           "  --step H           output interval [s] (default 0.01, > 0, "
           "<= T)\n"
           "  --x0 A,B,C,D       initial roll [deg], steer [deg], roll rate "
           "[deg/s],\n"
           "                     steer rate [deg/s] (default 5,-2,0,0)\n"
           "  --rtol R, --atol A integrator tolerances (default 1e-8, "
           "1e-10; > 0)\n"
           "  --out DIR          write simulation.csv (SI units), "
           "simulation.png/.svg/\n"
           "                     .pdf and summary.json\n"
           "  --json             print the summary as one JSON object on "
           "stdout\n"
           "  --help             this text\n\n"
           "The summary gives the final state, the peaks, whether the "
           "response\ndecays (every state's peak over the last quarter of "
           "the run below its\npeak over the first quarter), the "
           "closed-loop eigenvalues of the linear\nlaw (without the torque "
           "limit) and the slowest mode's time constant\n1 / |max Re|.  "
           "A response that passes %g rad or rad/s is an integrator\n"
           "failure: the rows before it are still written.  Exit: 0 ok, 1 "
           "the\nintegration failed, 2 bad usage or input.\n",
           USAGE, BIKE_SIM_BLOWUP);
}

static cJSON *vec_json(const double *x, size_t n)
{
    cJSON *a = cJSON_CreateArray();
    size_t i;

    for (i = 0; i < n; i++) {
        cJSON_AddItemToArray(a, bike_cli_json_num(x[i]));
    }
    return a;
}

/* Parses none | roll-rate:K | roll-angle:K. Returns 0 on success. */
static int parse_control(const char *s, bike_control *c, double *k)
{
    static const struct {
        const char *prefix;
        bike_control c;
    } LAWS[] = {{"roll-rate:", BIKE_CONTROL_ROLL_RATE},
                {"roll-angle:", BIKE_CONTROL_ROLL_ANGLE}};
    size_t i;

    if (strcmp(s, "none") == 0) {
        *c = BIKE_CONTROL_NONE;
        *k = 0.0;
        return 0;
    }
    for (i = 0; i < sizeof(LAWS) / sizeof(LAWS[0]); i++) {
        size_t n = strlen(LAWS[i].prefix);
        if (strncmp(s, LAWS[i].prefix, n) == 0) {
            *c = LAWS[i].c;
            return bike_cli_parse_double(s + n, k);
        }
    }
    return -1;
}

int bike_cmd_sim(int argc, char **argv)
{
    const char *path = NULL, *outdir = NULL, *val;
    int json = 0, have_speed = 0, st, r, code = BIKE_EXIT_OK, i, j;
    bike_design d;
    bike_model m;
    bike_err err;
    bike_sim_opts o;
    bike_out *out = NULL;
    bike_report_verify_sim s;
    double x0deg[4];
    char ctl[160], *text = NULL;
    cJSON *js;
    FILE *human;

    bike_sim_defaults(&o);
    for (i = 1; i < argc; i++) {
        int k = i;
        if (strcmp(argv[i], "--help") == 0) {
            help();
            return BIKE_EXIT_OK;
        } else if (strcmp(argv[i], "--json") == 0) {
            json = 1;
        } else if ((r = bike_cli_opt(argc, argv, &k, "--speed", &val)) != 0) {
            if ((r < 0) || (bike_cli_parse_double(val, &o.speed) != 0) ||
                (o.speed < 0.0)) {
                return bike_cli_usage_error("sim", USAGE,
                                            "--speed: needs a finite speed "
                                            ">= 0 [m/s]");
            }
            have_speed = 1;
        } else if ((r = bike_cli_opt(argc, argv, &k, "--control", &val)) !=
                   0) {
            if ((r < 0) || (parse_control(val, &o.control, &o.gain) != 0)) {
                return bike_cli_usage_error("sim", USAGE,
                                            "--control: needs none, "
                                            "roll-rate:K or roll-angle:K "
                                            "with a finite gain K");
            }
        } else if ((r = bike_cli_opt(argc, argv, &k, "--torque-limit",
                                     &val)) != 0) {
            if ((r < 0) ||
                (bike_cli_parse_double(val, &o.torque_limit) != 0) ||
                !(o.torque_limit > 0.0)) {
                return bike_cli_usage_error("sim", USAGE,
                                            "--torque-limit: needs a finite "
                                            "torque > 0 [N m]");
            }
        } else if ((r = bike_cli_opt(argc, argv, &k, "--duration", &val)) !=
                   0) {
            if ((r < 0) || (bike_cli_parse_double(val, &o.duration) != 0) ||
                !(o.duration > 0.0)) {
                return bike_cli_usage_error("sim", USAGE,
                                            "--duration: needs a finite "
                                            "time > 0 [s]");
            }
        } else if ((r = bike_cli_opt(argc, argv, &k, "--step", &val)) != 0) {
            if ((r < 0) || (bike_cli_parse_double(val, &o.step) != 0) ||
                !(o.step > 0.0)) {
                return bike_cli_usage_error("sim", USAGE,
                                            "--step: needs a finite time > 0 "
                                            "[s]");
            }
        } else if ((r = bike_cli_opt(argc, argv, &k, "--x0", &val)) != 0) {
            if ((r < 0) || (bike_cli_parse_list(val, x0deg, 4) != 0)) {
                return bike_cli_usage_error("sim", USAGE,
                                            "--x0: needs 4 finite numbers "
                                            "(deg, deg, deg/s, deg/s)");
            }
            for (j = 0; j < 4; j++) {
                o.x0[j] = x0deg[j] * DEG;
            }
        } else if ((r = bike_cli_opt(argc, argv, &k, "--rtol", &val)) != 0) {
            if ((r < 0) || (bike_cli_parse_double(val, &o.rtol) != 0) ||
                !(o.rtol > 0.0)) {
                return bike_cli_usage_error("sim", USAGE,
                                            "--rtol: needs a finite number "
                                            "> 0");
            }
        } else if ((r = bike_cli_opt(argc, argv, &k, "--atol", &val)) != 0) {
            if ((r < 0) || (bike_cli_parse_double(val, &o.atol) != 0) ||
                !(o.atol > 0.0)) {
                return bike_cli_usage_error("sim", USAGE,
                                            "--atol: needs a finite number "
                                            "> 0");
            }
        } else if ((r = bike_cli_opt(argc, argv, &k, "--out", &val)) != 0) {
            if ((r < 0) || (val[0] == '\0')) {
                return bike_cli_usage_error("sim", USAGE,
                                            "--out: needs a folder");
            }
            outdir = val;
        } else if (bike_cli_positional("sim", USAGE, argv[i], &path,
                                       "design") != 0) {
            return BIKE_EXIT_USAGE;
        }
        i = k;
    }
    if (path == NULL) {
        return bike_cli_usage_error("sim", USAGE, "no design file given");
    }
    if (!have_speed) {
        return bike_cli_usage_error("sim", USAGE, "--speed is required");
    }
    if (o.step > o.duration) {
        return bike_cli_usage_error("sim", USAGE,
                                    "--step (%g s) must not exceed "
                                    "--duration (%g s)",
                                    o.step, o.duration);
    }
    if (bike_cli_load_design("sim", path, &d, &m) != BIKE_EXIT_OK) {
        return BIKE_EXIT_USAGE;
    }

    /* The run, the eigenvalues of the linear closed loop (torque limit
     * ignored), simulation.csv and the figure. */
    if (outdir != NULL) {
        st = bike_out_open(outdir, &out, &err);
        if (st != BIKE_OK) {
            bike_cli_error("sim", "%s", err.msg);
            return bike_cli_exit_code(st);
        }
    }
    st = bike_report_verify_sim_run(out, "simulation", d.name, &m, &o, NULL,
                                    &s, &err);
    if (st != BIKE_OK) {
        if (out != NULL) {
            bike_out_abort(out);
        }
        bike_cli_error("sim", "%s: %s", path, err.msg);
        return bike_cli_exit_code(st);
    }
    if (s.failed) {
        code = BIKE_EXIT_FAIL;
    }

    bike_report_verify_control_text(ctl, sizeof(ctl), &o);
    js = cJSON_CreateObject();
    cJSON_AddStringToObject(js, "design", d.name);
    cJSON_AddStringToObject(js, "file", path);
    cJSON_AddNumberToObject(js, "speed", o.speed);
    cJSON_AddStringToObject(js, "control", bike_sim_control_name(o.control));
    cJSON_AddNumberToObject(js, "gain", o.gain);
    cJSON_AddItemToObject(js, "torque_limit",
                          (o.torque_limit > 0.0)
                              ? bike_cli_json_num(o.torque_limit)
                              : cJSON_CreateNull());
    cJSON_AddNumberToObject(js, "duration", o.duration);
    cJSON_AddNumberToObject(js, "step", o.step);
    cJSON_AddItemToObject(js, "x0", vec_json(o.x0, 4));
    cJSON_AddNumberToObject(js, "rtol", o.rtol);
    cJSON_AddNumberToObject(js, "atol", o.atol);
    cJSON_AddNumberToObject(js, "rows", (double)s.rows);
    cJSON_AddItemToObject(js, "final_time",
                          bike_cli_json_num(s.final_time));
    cJSON_AddItemToObject(js, "final_state",
                          (s.rows > 0) ? vec_json(s.final_state, 4)
                                       : cJSON_CreateNull());
    cJSON_AddNumberToObject(js, "peak_roll", s.peak[0]);
    cJSON_AddNumberToObject(js, "peak_steer", s.peak[1]);
    cJSON_AddNumberToObject(js, "peak_roll_rate", s.peak[2]);
    cJSON_AddNumberToObject(js, "peak_steer_rate", s.peak[3]);
    cJSON_AddNumberToObject(js, "peak_steer_torque", s.peak_torque);
    cJSON_AddBoolToObject(js, "decays", s.decays);
    cJSON_AddBoolToObject(js, "stable", s.stable);
    {
        cJSON *ev = cJSON_CreateArray();
        for (j = 0; j < 4; j++) {
            cJSON *pair = cJSON_CreateArray();
            cJSON_AddItemToArray(pair, cJSON_CreateNumber(s.re[j]));
            cJSON_AddItemToArray(pair, cJSON_CreateNumber(s.im[j]));
            cJSON_AddItemToArray(ev, pair);
        }
        cJSON_AddItemToObject(js, "eigenvalues", ev);
    }
    cJSON_AddNumberToObject(js, "max_real_part", s.max_re);
    cJSON_AddItemToObject(js, "slowest_time_constant", bike_cli_json_num(s.tau));
    cJSON_AddBoolToObject(js, "failed", s.failed);
    cJSON_AddItemToObject(js, "fail_time", s.failed
                                               ? bike_cli_json_num(s.fail_time)
                                               : cJSON_CreateNull());
    cJSON_AddItemToObject(js, "fail_message",
                          s.failed ? cJSON_CreateString(s.fail_msg)
                                     : cJSON_CreateNull());
    if (outdir != NULL) {
        cJSON_AddStringToObject(js, "out", outdir);
    }
    text = cJSON_Print(js);
    cJSON_Delete(js);
    if (text == NULL) {
        bike_cli_error("sim", "out of memory");
        if (out != NULL) {
            bike_out_abort(out);
        }
        return BIKE_EXIT_FAIL;
    }
    if (out != NULL) {
        st = bike_out_write(out, "summary.json", text, &err);
        if (st == BIKE_OK) {
            st = bike_out_commit(out, &err);
        } else {
            bike_out_abort(out);
        }
        if (st != BIKE_OK) {
            bike_cli_error("sim", "%s", err.msg);
            code = bike_cli_exit_code(st);
            goto done;
        }
    }

    human = json ? stderr : stdout;
    fprintf(human, "design: %s (%s)\n", d.name, path);
    fprintf(human, "speed: %.6g m/s, control: %s\n", o.speed, ctl);
    fprintf(human, "closed-loop eigenvalues [1/s]:");
    for (j = 0; j < 4; j++) {
        fprintf(human, " %.6g%+.6gi", s.re[j], s.im[j]);
    }
    fprintf(human, "\n%s; slowest mode: max Re = %.6g 1/s, time constant "
                   "%.6g s\n",
            s.stable ? "stable" : "unstable", s.max_re, s.tau);
    fprintf(human, "rows: %zu (0 to %.6g s every %.6g s)\n", s.rows,
            (s.rows > 0) ? s.final_time : 0.0, o.step);
    fprintf(human, "peaks: roll %.6g deg, steer %.6g deg, roll rate %.6g "
                   "deg/s, steer rate %.6g deg/s, steer torque %.6g N m\n",
            s.peak[0] / DEG, s.peak[1] / DEG, s.peak[2] / DEG,
            s.peak[3] / DEG, s.peak_torque);
    if (s.rows > 0) {
        const double *x = s.final_state;
        fprintf(human, "final state: roll %.6g deg, steer %.6g deg, roll "
                       "rate %.6g deg/s, steer rate %.6g deg/s\n",
                x[0] / DEG, x[1] / DEG, x[2] / DEG, x[3] / DEG);
    }
    fprintf(human, "response %s\n", s.decays ? "decays" : "does not decay");
    if (outdir != NULL) {
        fprintf(human, "wrote %s/simulation.csv, simulation.png/.svg/.pdf, "
                       "summary.json\n",
                outdir);
    }
    if (s.failed) {
        bike_cli_error("sim", "%s: integration failed: %s", path,
                       s.fail_msg);
    }
    if (json) {
        printf("%s\n", text);
    }
done:
    free(text);
    return code;
}
