/* report_template.c: what the keys of designs, search configs and study
 * configs mean (`bikedesign new --explain`), and new's JSON object (see
 * bike_report_template.h). */
#include "bike_report_template.h"

#include "bike_params.h"
#include "bike_quant.h"
#include "bike_report_search.h"
#include "bike_text.h"

#include <stdio.h>
#include <stdlib.h>
#include <string.h>

#define WIDTH 78

typedef struct key_words {
    const char *key;     /* as in the file: "optimizer.seed" */
    const char *meaning; /* one sentence */
} key_words;

static const key_words DESIGN_KEYS[] = {
    {"name", "the design's name, as reports and comparisons show it "
             "(default: the file's name)"},
    {"description", "what the bicycle is, one sentence (optional)"},
    {"source", "where its numbers come from: a paper and table, a "
               "measurement (optional)"},
};

static const key_words DESIGN_OPTIONAL[] = {
    {"uncertainty", "{\"KEY\": sigma, ...}: standard deviations of "
                    "parameters, in their units (optional; import of "
                    "measured bicycles writes it)"},
    {"correlation", "{\"KEY\": {\"KEY2\": r, ...}, ...}: correlation "
                    "coefficients of pairs of parameters with a standard "
                    "deviation (optional)"},
    {"measured", "true: measured data, checked with the measured-data "
                 "rule (the triangle inequality of the inertias within "
                 "its tolerance) instead of the strict one"},
    {"allow_unphysical", "true: a measured design that breaks the "
                         "triangle inequality beyond its tolerance is "
                         "accepted (with a warning)"},
};

static const key_words SEARCH_KEYS[] = {
    {"name", "the search's name (default: the file's name)"},
    {"description", "what the search is for, one sentence (optional)"},
    {"base", "the base design's path, relative to this file (required): "
             "every parameter that is not a variable keeps its value"},
    {"variables", "{\"KEY\": [lower, upper], ...} (required): the design "
                  "variables and their bounds; KEY is a parameter or a "
                  "design quantity (below)"},
    {"objective", "{\"type\": NAME, KEY: VALUE, ...}: what is minimised "
                  "(below)"},
    {"constraints", "{KEY: VALUE, ...}: what a winner must meet (below)"},
    {"control", "a steer-torque control law to design with the bicycle "
                "(the file format of eig --control-file); its gains may "
                "be variables gain_N (optional)"},
    {"scorer", "{\"method\", ...}: how a candidate's stable set is "
               "found"},
    {"optimizer", "{\"global\", \"local\", \"starts\", ...}: NLopt's "
                  "stages, the budget and the seed"},
    {"verify", "{\"sim_speeds\", \"gains\", \"nonlinear\"}: the checks "
               "of the winner (default: a plan that fits the design)"},
    {"loads", "{\"box\": [a, b, h], \"front_box\": [a, b, h]}: the sides "
              "[m] along x, y, z of the boxes load_mass and "
              "front_load_mass add (default 0.3 x 0.3 x 0.2 m; optional)"},
    {"scorer.method", "\"exact\": the stable set by Routh-Hurwitz "
                      "(default), or \"sweep\": sampled speeds and "
                      "bisection"},
    {"scorer.vmax", "the top speed of the sweep scorer [m/s]"},
    {"scorer.points", "the speeds of the sweep scorer"},
    {"scorer.vtol", "the bisection tolerance of the sweep scorer [m/s]"},
    {"optimizer.global", "NLopt's global algorithm (e.g. GN_CRS2_LM; \"\" "
                         "for none)"},
    {"optimizer.local", "NLopt's local algorithm (e.g. LN_BOBYQA, "
                        "LD_SLSQP; \"\" for none)"},
    {"optimizer.starts", "the number of starts"},
    {"optimizer.max_evals", "evaluations per start"},
    {"optimizer.local_fraction", "the share of max_evals for the local "
                                 "stage"},
    {"optimizer.xtol_rel", "the local stage stops when the variables move "
                           "less than this, relatively"},
    {"optimizer.ftol_abs", "the local stage stops when the score moves "
                           "less than this"},
    {"optimizer.seed", "the seed: the same config and seed give the same "
                       "winner bit for bit, whatever the threads"},
    {"optimizer.top", "the distinct candidates the report lists"},
    {"optimizer.distinct", "how far apart (relative, in the scaled "
                           "variables) two candidates must be to count as "
                           "distinct"},
    {"optimizer.threads", "worker threads (the result does not depend on "
                          "them)"},
    {"verify.sim_speeds", "[V, ...]: the speeds of the winner's time "
                          "responses [m/s] (default: inside its stable "
                          "range and just below it)"},
    {"verify.gains", "[[FEEDBACK, V], ...]: a stabilizing gain the winner "
                     "must have at each speed where it is not self-stable "
                     "(FEEDBACK roll-rate or roll-angle)"},
    {"verify.nonlinear", "false: no runs of the nonlinear bicycle "
                         "(default true)"},
};

static const key_words STUDY_KEYS[] = {
    {"name", "the study's name (default: the file's name)"},
    {"description", "what the study is for, one sentence (optional)"},
    {"base", "the base design's path, relative to this file (required)"},
    {"threads", "worker threads (the result does not depend on them)"},
    {"seed", "the seed of the fronts' searches"},
    {"sweeps", "[{...}, ...]: one variable changed at a time"},
    {"sweeps[].name", "the sweep's name (its files are named by it)"},
    {"sweeps[].variable", "a parameter or a design quantity (as a search's "
                          "variables)"},
    {"sweeps[].range", "[lower, upper]: the variable's values"},
    {"sweeps[].points", "the number of values, at least 2"},
    {"sweeps[].vmax", "the top speed shown [m/s] (default 10)"},
    {"maps", "[{...}, ...]: the lowest self-stable speed over the plane of "
             "two variables"},
    {"maps[].name", "the map's name"},
    {"maps[].x", "{\"variable\", \"range\", \"points\"}: the first axis"},
    {"maps[].y", "{\"variable\", \"range\", \"points\"}: the second axis"},
    {"maps[].vmax", "the top speed shown [m/s] (default 10)"},
    {"fronts", "[{...}, ...]: Pareto fronts: a search's objective against "
               "a goal set to a grid of levels"},
    {"fronts[].name", "the front's name"},
    {"fronts[].search", "the search config's path, relative to this file"},
    {"fronts[].goal", "a parameter of the search's objective or of a "
                      "constraint row, or one of its variables"},
    {"fronts[].range", "[lower, upper]: the goal's levels"},
    {"fronts[].points", "the number of levels"},
    {"fronts[].bound", "for a range or a variable: lower or upper, the end "
                       "set to the level"},
    {"fronts[].better", "higher or lower: the direction in which the goal "
                        "is harder"},
    {"fronts[].optimizer", "overrides the search's global, local, starts, "
                           "max_evals, local_fraction, xtol_rel and "
                           "ftol_abs for every point"},
};

static void entry(bike_text *b, const char *key, const char *unit,
                  const char *meaning)
{
    char head[160], ub[32];

    (void)snprintf(head, sizeof(head), "  \"%s\"%s:", key,
                   bike_text_unit_bracket(ub, sizeof(ub), unit));
    bike_text_add(b, "%s", head);
    bike_text_wrap(b, meaning, 6, strlen(head), WIDTH);
}

static void entries(bike_text *b, const key_words *w, size_t n)
{
    size_t i;

    for (i = 0; i < n; i++) {
        entry(b, w[i].key, NULL, w[i].meaning);
    }
}

#define N(a) (sizeof(a) / sizeof((a)[0]))

static void params_list(bike_text *b)
{
    const bike_param_info *t = bike_params_table();
    size_t i;

    for (i = 0; i < BIKE_NPARAMS; i++) {
        entry(b, t[i].name, t[i].unit, t[i].description);
    }
}

static void quant_list(bike_text *b)
{
    const bike_quant_info *q = bike_quant_table();
    char line[512];
    size_t i;

    for (i = 0; i < BIKE_NQUANT; i++) {
        if (q[i].variable) {
            (void)snprintf(line, sizeof(line), "%s; setting it %s",
                           q[i].meaning, q[i].sets);
            entry(b, q[i].name, q[i].unit, line);
        }
    }
}

static void design_explain(bike_text *b)
{
    bike_text_add(b, "A design (designs/NAME.json): one JSON object.\n");
    entries(b, DESIGN_KEYS, N(DESIGN_KEYS));
    bike_text_add(b, "The 26 parameters of Meijaard et al. (2007) Table 1 "
                     "(all required, SI units;\nthe body-fixed axes: x "
                     "forward, z down, origin at the rear contact):\n");
    params_list(b);
    bike_text_add(b, "Optional:\n");
    entries(b, DESIGN_OPTIONAL, N(DESIGN_OPTIONAL));
}

static void search_explain(bike_text *b)
{
    char *goals;

    bike_text_add(b, "A search config (designs/searches/NAME.json): one "
                     "JSON object.\n");
    entries(b, SEARCH_KEYS, 6);
    bike_text_add(b, "Variables: any of the 26 parameters,\n");
    params_list(b);
    bike_text_add(b, "or a design quantity:\n");
    quant_list(b);
    goals = bike_report_search_goals_help();
    if (goals != NULL) {
        bike_text_add(b, "%s", goals);
        free(goals);
    }
    bike_text_add(b, "Control, scorer, optimizer and verification:\n");
    entries(b, SEARCH_KEYS + 6, N(SEARCH_KEYS) - 6);
}

static void study_explain(bike_text *b)
{
    bike_text_add(b, "A study config (designs/studies/NAME.json): one "
                     "JSON object.\n");
    entries(b, STUDY_KEYS, N(STUDY_KEYS));
}

char *bike_report_template_explain(bike_template_kind k)
{
    bike_text b = BIKE_TEXT_INIT;

    switch (k) {
    case BIKE_TEMPLATE_DESIGN:
        design_explain(&b);
        break;
    case BIKE_TEMPLATE_SEARCH:
        search_explain(&b);
        break;
    case BIKE_TEMPLATE_STUDY:
        study_explain(&b);
        break;
    }
    return bike_text_take(&b);
}

bike_json *bike_report_template_json(bike_template_kind k, const char *base,
                                     const char *out, const char *text,
                                     const char *explain)
{
    bike_json *o = bike_json_object();

    bike_json_put_str(o, "kind", bike_io_template_word(k));
    bike_json_put_str(o, "base", base);
    bike_json_put_str(o, "out", out);
    bike_json_put_str(o, "text", text);
    bike_json_put_str(o, "explain", explain);
    return o;
}
