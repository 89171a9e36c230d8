/* cmd_gains.c: `bikedesign gains DESIGN.json --speed V --feedback F`: a
 * steer-torque feedback gain from the root locus (seed lab deliverable
 * 6), its stabilizing gain set, closed-loop eigenvalues and figures. */
#include "bike_cli.h"
#include "bike_io.h"
#include "bike_model.h"
#include "bike_report_verify.h"
#include "bike_rlocus.h"
#include "bike_sim.h"

#include <cjson/cJSON.h>
#include <math.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

static const char USAGE[] =
    "bikedesign gains DESIGN.json --speed V --feedback roll-rate|roll-angle\n"
    "                     [--max-freq 10] [--k-range LO,HI] [--out DIR] "
    "[--json]";

static void help(void)
{
    printf("Usage: %s\n\n"
           "Chooses a steer-torque feedback gain k from the root locus of "
           "the\nlinearized benchmark bicycle (Meijaard et al. 2007) at one "
           "speed:\n  roll-rate:  T_delta = -k phi_dot  [k in N m s/rad]\n"
           "  roll-angle: T_delta = -k phi      [k in N m/rad]\n"
           "Positive roll and steer are to the right, so k < 0 steers into "
           "the fall.\nThe stabilizing gains are exact (Routh-Hurwitz "
           "conditions, linear and\ncubic in k) and checked against the "
           "sampled root locus.  The chosen gain\nis stabilizing, keeps every "
           "closed-loop |Im(lambda)| <= the bandwidth and,\namong those, has "
           "the most negative largest real part.  The closed loop is then\n"
           "simulated from x0 = [5 deg, -2 deg, 0, 0] for 5 s (peak steer "
           "torque).\n\n"
           "  --speed V       forward speed [m/s] (required, >= 0)\n"
           "  --feedback F    roll-rate or roll-angle (required)\n"
           "  --max-freq W    bandwidth limit on |Im(lambda)| [rad/s] "
           "(default 10)\n"
           "  --k-range LO,HI gains of the root locus and of the choice "
           "(default:\n                  symmetric, twice the largest "
           "stability boundary)\n"
           "  --out DIR       write rootlocus.csv, rootlocus.png/.svg/.pdf, "
           "gains.png/.svg/.pdf\n                  and, at the chosen gain, "
           "simulation.csv and simulation.png/.svg/.pdf\n"
           "  --json          print the result as one JSON object on stdout\n"
           "  --help          this text\n\n"
           "An unbounded end of a stabilizing interval is null in the JSON.  "
           "Exit: 0 a\ngain was chosen, 1 no gain stabilizes (or none within "
           "the bandwidth),\n2 bad usage or input.\n",
           USAGE);
}

static cJSON *set_json(const bike_rlocus_set *s, int with_kinds)
{
    cJSON *arr = cJSON_CreateArray();
    size_t i;

    for (i = 0; i < s->n; i++) {
        cJSON *pair = cJSON_CreateArray();
        cJSON_AddItemToArray(pair, bike_cli_json_num(s->iv[i].lo));
        cJSON_AddItemToArray(pair, bike_cli_json_num(s->iv[i].hi));
        if (with_kinds) {
            cJSON_AddItemToArray(pair, cJSON_CreateString(bike_rlocus_end_name(
                                           s->iv[i].lo_kind)));
            cJSON_AddItemToArray(pair, cJSON_CreateString(bike_rlocus_end_name(
                                           s->iv[i].hi_kind)));
        }
        cJSON_AddItemToArray(arr, pair);
    }
    return arr;
}

static cJSON *complex_json(const double *re, const double *im, size_t n)
{
    cJSON *arr = cJSON_CreateArray();
    size_t i;

    for (i = 0; i < n; i++) {
        cJSON *pair = cJSON_CreateArray();
        cJSON_AddItemToArray(pair, cJSON_CreateNumber(re[i]));
        cJSON_AddItemToArray(pair, cJSON_CreateNumber(im[i]));
        cJSON_AddItemToArray(arr, pair);
    }
    return arr;
}

/* Coefficients in descending powers of s (MATLAB tf order), from the
 * highest nonzero power deg. */
static cJSON *poly_json(const double *c, size_t deg)
{
    cJSON *arr = cJSON_CreateArray();
    size_t i;

    for (i = deg + 1; i-- > 0;) {
        cJSON_AddItemToArray(arr, cJSON_CreateNumber(c[i]));
    }
    return arr;
}

static cJSON *array_json(const double *x, size_t n)
{
    cJSON *arr = cJSON_CreateArray();
    size_t i;

    for (i = 0; i < n; i++) {
        cJSON_AddItemToArray(arr, bike_cli_json_num(x[i]));
    }
    return arr;
}

static void print_set(FILE *f, const char *label, const bike_rlocus_set *s)
{
    size_t i;

    fprintf(f, "%s", label);
    if (s->n == 0) {
        fprintf(f, " none\n");
        return;
    }
    for (i = 0; i < s->n; i++) {
        fprintf(f, " %s%.10g, %.10g%s", isinf(s->iv[i].lo) ? "(" : "[",
                s->iv[i].lo, s->iv[i].hi, isinf(s->iv[i].hi) ? ")" : "]");
    }
    fprintf(f, "\n");
}

static void print_poly(FILE *f, const char *label, const double *c,
                       size_t deg)
{
    size_t i;

    fprintf(f, "%s", label);
    for (i = deg + 1; i-- > 0;) {
        fprintf(f, " %+.10g", c[i]);
        if (i > 1) {
            fprintf(f, " s^%zu", i);
        } else if (i == 1) {
            fprintf(f, " s");
        }
    }
    fprintf(f, "\n");
}

int bike_cmd_gains(int argc, char **argv)
{
    const char *path = NULL, *outdir = NULL, *fbname = NULL, *val;
    double speed = nan(""), krange[2];
    int json = 0, st, r, code = BIKE_EXIT_OK, have_range = 0;
    bike_rlocus_feedback fb = BIKE_RLOCUS_ROLL_RATE;
    bike_rlocus_opts o;
    bike_rlocus_result res;
    bike_design d;
    bike_model m;
    bike_err err;
    double peak = nan("");
    int decays = 0, have_sim = 0;
    bike_out *out = NULL;
    bike_report_verify_gain g;
    const bike_report_verify_sim *sim = &g.sim;
    size_t i;
    FILE *human;

    bike_rlocus_defaults(&o);
    for (i = 1; i < (size_t)argc; i++) {
        int k = (int)i;
        if (strcmp(argv[i], "--help") == 0) {
            help();
            return BIKE_EXIT_OK;
        } else if (strcmp(argv[i], "--json") == 0) {
            json = 1;
        } else if ((r = bike_cli_opt(argc, argv, &k, "--speed", &val)) !=
                   0) {
            if ((r < 0) || (bike_cli_parse_double(val, &speed) != 0) ||
                (speed < 0.0)) {
                return bike_cli_usage_error("gains", USAGE,
                                            "--speed: needs a finite speed "
                                            ">= 0 [m/s]");
            }
        } else if ((r = bike_cli_opt(argc, argv, &k, "--feedback", &val)) !=
                   0) {
            if ((r < 0) ||
                (bike_rlocus_feedback_from_string(val, &fb) != BIKE_OK)) {
                return bike_cli_usage_error("gains", USAGE,
                                            "--feedback: needs roll-rate or "
                                            "roll-angle");
            }
            fbname = val;
        } else if ((r = bike_cli_opt(argc, argv, &k, "--max-freq", &val)) !=
                   0) {
            if ((r < 0) || (bike_cli_parse_double(val, &o.max_freq) != 0) ||
                !(o.max_freq > 0.0)) {
                return bike_cli_usage_error("gains", USAGE,
                                            "--max-freq: needs a finite "
                                            "frequency > 0 [rad/s]");
            }
        } else if ((r = bike_cli_opt(argc, argv, &k, "--k-range", &val)) !=
                   0) {
            if ((r < 0) || (bike_cli_parse_list(val, krange, 2) != 0) ||
                !(krange[1] > krange[0])) {
                return bike_cli_usage_error("gains", USAGE,
                                            "--k-range: needs two finite "
                                            "gains LO,HI with LO < HI");
            }
            have_range = 1;
        } else if ((r = bike_cli_opt(argc, argv, &k, "--out", &val)) != 0) {
            if ((r < 0) || (val[0] == '\0')) {
                return bike_cli_usage_error("gains", USAGE,
                                            "--out: needs a folder");
            }
            outdir = val;
        } else if (bike_cli_positional("gains", USAGE, argv[i], &path,
                                       "design") != 0) {
            return BIKE_EXIT_USAGE;
        }
        i = (size_t)k;
    }
    if (path == NULL) {
        return bike_cli_usage_error("gains", USAGE, "no design file given");
    }
    if (isnan(speed)) {
        return bike_cli_usage_error("gains", USAGE, "--speed is required");
    }
    if (fbname == NULL) {
        return bike_cli_usage_error("gains", USAGE,
                                    "--feedback is required");
    }
    if (have_range) {
        o.klo = krange[0];
        o.khi = krange[1];
    }
    if (bike_cli_load_design("gains", path, &d, &m) != BIKE_EXIT_OK) {
        return BIKE_EXIT_USAGE;
    }
    /* The gain, the closed loop from the seed lab's x0 = [5 deg, -2 deg,
     * 0, 0] at the chosen gain, and the files. */
    if (outdir != NULL) {
        st = bike_out_open(outdir, &out, &err);
        if (st != BIKE_OK) {
            bike_cli_error("gains", "%s", err.msg);
            return bike_cli_exit_code(st);
        }
    }
    st = bike_report_verify_gains(out, "", d.name, &m, speed, fb, &o, &res,
                                  &g, &err);
    if ((st == BIKE_OK) && (out != NULL)) {
        st = bike_out_commit(out, &err);
        out = NULL;
    }
    if (st != BIKE_OK) {
        if (out != NULL) {
            bike_out_abort(out);
        }
        bike_cli_error("gains", "%s: %s", path, err.msg);
        code = bike_cli_exit_code(st);
        goto done;
    }
    if (g.have_sim) {
        have_sim = 1;
        peak = sim->peak_torque;
        decays = sim->decays;
        if (sim->failed) {
            bike_cli_error("gains", "%s: simulation at the chosen gain "
                                    "failed: %s", path, sim->fail_msg);
            code = BIKE_EXIT_FAIL;
        }
    }

    human = json ? stderr : stdout;
    fprintf(human, "design: %s (%s), %s feedback at %g m/s\n", d.name, path,
            bike_rlocus_feedback_name(fb), speed);
    fprintf(human, "transfer function %s(s)/T_delta(s):\n",
            (fb == BIKE_RLOCUS_ROLL_RATE) ? "phi_dot" : "phi");
    print_poly(human, "  numerator:  ", res.tf.num, res.tf.num_deg);
    print_poly(human, "  denominator:", res.tf.den, 4);
    fprintf(human, "  poles:");
    for (i = 0; i < 4; i++) {
        fprintf(human, " %.6g%+.6gi", res.tf.pole_re[i], res.tf.pole_im[i]);
    }
    fprintf(human, "\n  zeros:");
    for (i = 0; i < res.tf.nzeros; i++) {
        fprintf(human, " %.6g%+.6gi", res.tf.zero_re[i], res.tf.zero_im[i]);
    }
    fprintf(human, "\n");
    print_set(human, "stabilizing gains (exact):  ", &res.exact);
    print_set(human, "stabilizing gains (sampled):", &res.sampled);
    fprintf(human, "gain range [%g, %g] %s, %zu root-locus samples\n",
            res.klo, res.khi, bike_rlocus_gain_unit(fb), res.locus.n);
    if (res.outcome == BIKE_RLOCUS_CHOSEN) {
        fprintf(human, "chosen gain: k = %.10g %s (|Im| <= %g rad/s, "
                       "slowest decay %.6g 1/s)\n",
                res.gain, bike_rlocus_gain_unit(fb), o.max_freq, res.maxre);
        fprintf(human, "  %s\n", bike_rlocus_sign_meaning(fb, res.gain));
        fprintf(human, "  closed-loop eigenvalues (damping ratio, natural "
                       "frequency):\n");
        for (i = 0; i < 4; i++) {
            fprintf(human, "    %10.6f %+10.6fi  (zeta %.4f, wn %.4f "
                           "rad/s)\n",
                    res.cl_re[i], res.cl_im[i], res.damping[i], res.freq[i]);
        }
        if (have_sim) {
            fprintf(human, "  simulation from x0 = [5 deg, -2 deg, 0, 0] "
                           "over %g s: peak steer torque %.6g N m, %s\n",
                    sim->duration, peak,
                    decays ? "decays" : "does not decay");
        }
    } else {
        code = BIKE_EXIT_FAIL;
    }
    if (json) {
        cJSON *jo = cJSON_CreateObject(), *tf = cJSON_CreateObject();
        cJSON *kr = cJSON_CreateArray();
        int chosen = (res.outcome == BIKE_RLOCUS_CHOSEN);
        cJSON_AddStringToObject(jo, "design", d.name);
        cJSON_AddStringToObject(jo, "file", path);
        cJSON_AddNumberToObject(jo, "speed", speed);
        cJSON_AddStringToObject(jo, "feedback",
                                bike_rlocus_feedback_name(fb));
        cJSON_AddStringToObject(jo, "gain_unit", bike_rlocus_gain_unit(fb));
        cJSON_AddNumberToObject(jo, "max_freq", o.max_freq);
        cJSON_AddItemToArray(kr, cJSON_CreateNumber(res.klo));
        cJSON_AddItemToArray(kr, cJSON_CreateNumber(res.khi));
        cJSON_AddItemToObject(jo, "k_range", kr);
        cJSON_AddStringToObject(jo, "outcome", bike_report_verify_outcome_text(res.outcome));
        cJSON_AddItemToObject(jo, "gain", bike_cli_json_num(res.gain));
        cJSON_AddItemToObject(jo, "stabilizing_gains",
                              set_json(&res.exact, 0));
        cJSON_AddItemToObject(jo, "stabilizing_gain_kinds",
                              set_json(&res.exact, 1));
        cJSON_AddItemToObject(jo, "sampled_stabilizing_gains",
                              set_json(&res.sampled, 0));
        cJSON_AddItemToObject(jo, "closed_loop_eigenvalues",
                              chosen ? complex_json(res.cl_re, res.cl_im, 4)
                                     : cJSON_CreateArray());
        cJSON_AddItemToObject(jo, "damping",
                              chosen ? array_json(res.damping, 4)
                                     : cJSON_CreateArray());
        cJSON_AddItemToObject(jo, "frequencies",
                              chosen ? array_json(res.freq, 4)
                                     : cJSON_CreateArray());
        cJSON_AddItemToObject(jo, "max_real_part", bike_cli_json_num(res.maxre));
        if (chosen) {
            cJSON_AddStringToObject(jo, "gain_sign",
                                    (res.gain < 0.0) ? "negative"
                                                     : "positive");
            cJSON_AddBoolToObject(jo, "steers_into_fall",
                                  res.steers_into_fall);
            cJSON_AddStringToObject(jo, "sign_meaning",
                                    bike_rlocus_sign_meaning(fb, res.gain));
        } else {
            cJSON_AddNullToObject(jo, "gain_sign");
            cJSON_AddNullToObject(jo, "steers_into_fall");
            cJSON_AddNullToObject(jo, "sign_meaning");
        }
        cJSON_AddItemToObject(jo, "peak_steer_torque", bike_cli_json_num(peak));
        if (have_sim) {
            cJSON *sj = cJSON_CreateObject();
            cJSON_AddItemToObject(sj, "x0", array_json(sim->x0, 4));
            cJSON_AddNumberToObject(sj, "duration", sim->duration);
            cJSON_AddNumberToObject(sj, "rows", (double)sim->rows);
            cJSON_AddItemToObject(sj, "final_state",
                                  (sim->rows > 0)
                                      ? array_json(sim->final_state, 4)
                                      : cJSON_CreateNull());
            cJSON_AddBoolToObject(sj, "decays", decays);
            cJSON_AddBoolToObject(sj, "failed", sim->failed);
            cJSON_AddItemToObject(jo, "simulation", sj);
        } else {
            cJSON_AddNullToObject(jo, "simulation");
        }
        cJSON_AddStringToObject(tf, "output", (fb == BIKE_RLOCUS_ROLL_RATE)
                                                  ? "phi_dot [rad/s]"
                                                  : "phi [rad]");
        cJSON_AddStringToObject(tf, "input", "T_delta [N m]");
        cJSON_AddStringToObject(tf, "order", "descending powers of s");
        cJSON_AddItemToObject(tf, "numerator",
                              poly_json(res.tf.num, res.tf.num_deg));
        cJSON_AddItemToObject(tf, "denominator", poly_json(res.tf.den, 4));
        cJSON_AddItemToObject(tf, "poles",
                              complex_json(res.tf.pole_re, res.tf.pole_im,
                                           4));
        cJSON_AddItemToObject(tf, "zeros",
                              complex_json(res.tf.zero_re, res.tf.zero_im,
                                           res.tf.nzeros));
        cJSON_AddItemToObject(jo, "transfer_function", tf);
        cJSON_AddNumberToObject(jo, "samples", (double)res.locus.n);
        if (outdir != NULL) {
            cJSON_AddStringToObject(jo, "out", outdir);
        }
        bike_cli_print_json(jo);
    }
    if (res.outcome != BIKE_RLOCUS_CHOSEN) {
        if ((res.outcome == BIKE_RLOCUS_NONE_STABLE) && (res.exact.n == 0)) {
            bike_cli_error("gains", "%s: no gain stabilizes %s feedback at "
                                    "%g m/s (Routh-Hurwitz: no real k)",
                           path, bike_rlocus_feedback_name(fb), speed);
        } else if (res.outcome == BIKE_RLOCUS_NONE_STABLE) {
            bike_cli_error("gains", "%s: no gain in [%g, %g] stabilizes %s "
                                    "feedback at %g m/s (see the exact "
                                    "stabilizing gains)",
                           path, res.klo, res.khi,
                           bike_rlocus_feedback_name(fb), speed);
        } else {
            bike_cli_error("gains", "%s: no stabilizing gain keeps every "
                                    "closed-loop |Im| <= %g rad/s",
                           path, o.max_freq);
        }
    }
done:
    bike_rlocus_result_free(&res);
    return code;
}
