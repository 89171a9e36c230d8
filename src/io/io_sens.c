/* io_sens.c: the JSON object of `bikedesign sensitivity` (see
 * bike_io_sens.h). */
#include "bike_io_sens.h"

#include <cjson/cJSON.h>
#include <math.h>
#include <stdlib.h>

static cJSON *num_or_null(double x)
{
    return isfinite(x) ? cJSON_CreateNumber(x) : cJSON_CreateNull();
}

static cJSON *end_json(const bike_params *p, const bike_sens_end *e)
{
    const bike_param_info *T = bike_params_table();
    cJSON *o = cJSON_CreateObject();
    cJSON *dv = cJSON_CreateObject(), *el = cJSON_CreateObject();
    cJSON *pc = cJSON_CreateObject(), *un = cJSON_CreateObject();
    size_t i;

    cJSON_AddItemToObject(o, "speed", num_or_null(e->v));
    cJSON_AddNumberToObject(o, "interval", (double)(e->interval + 1));
    cJSON_AddStringToObject(o, "side", e->upper ? "upper" : "lower");
    cJSON_AddStringToObject(o, "kind", bike_bound_name(e->kind));
    cJSON_AddItemToObject(o, "condition",
                          (e->cond >= 0)
                              ? cJSON_CreateString(bike_sens_cond_name(
                                    e->cond))
                              : cJSON_CreateNull());
    cJSON_AddStringToObject(o, "status", bike_sens_status_name(e->status));
    cJSON_AddItemToObject(o, "reason",
                          (e->status == BIKE_SENS_OK)
                              ? cJSON_CreateNull()
                              : cJSON_CreateString(
                                    bike_sens_reason(e->status)));
    for (i = 0; i < BIKE_NPARAMS; i++) {
        double x = bike_params_get(p, i);
        int ok = (e->why[i] == BIKE_SENS_OK);
        cJSON_AddItemToObject(dv, T[i].name,
                              num_or_null(ok ? e->dv[i] : nan("")));
        cJSON_AddItemToObject(
            el, T[i].name,
            num_or_null(ok ? bike_sens_elasticity(e, p, i) : nan("")));
        cJSON_AddItemToObject(pc, T[i].name,
                              num_or_null(ok ? 0.01 * x * e->dv[i] + 0.0
                                             : nan("")));
        if (!ok) {
            cJSON_AddStringToObject(un, T[i].name,
                                    bike_sens_reason(e->why[i]));
        }
    }
    cJSON_AddItemToObject(o, "dv_dp", dv);
    cJSON_AddItemToObject(o, "elasticity", el);
    cJSON_AddItemToObject(o, "dv_per_percent", pc);
    cJSON_AddItemToObject(o, "undefined", un);
    return o;
}

char *bike_io_sens_json(const bike_design *d, const char *path,
                        const bike_sens *s)
{
    const bike_param_info *T = bike_params_table();
    const bike_sens_end *we = bike_sens_weave(s), *ce = bike_sens_capsize(s);
    cJSON *o = cJSON_CreateObject(), *iv = cJSON_CreateArray();
    cJSON *units = cJSON_CreateObject(), *vals = cJSON_CreateObject();
    cJSON *ends = cJSON_CreateArray();
    char *text;
    size_t i, k;

    cJSON_AddStringToObject(o, "design", d->name);
    cJSON_AddStringToObject(o, "file", path);
    for (k = 0; k < s->set.n; k++) {
        cJSON *pair = cJSON_CreateArray();
        cJSON_AddItemToArray(pair, cJSON_CreateNumber(s->set.iv[k].lo));
        cJSON_AddItemToArray(pair, num_or_null(s->set.iv[k].hi));
        cJSON_AddItemToArray(iv, pair);
    }
    cJSON_AddItemToObject(o, "stable_intervals", iv);
    cJSON_AddItemToObject(o, "weave_speed",
                          num_or_null(bike_eig_weave_speed(&s->set)));
    cJSON_AddItemToObject(o, "capsize_speed",
                          num_or_null(bike_eig_capsize_speed(&s->set)));
    cJSON_AddItemToObject(o, "lowest_stable_speed",
                          num_or_null(bike_eig_lowest_stable(&s->set)));
    for (i = 0; i < BIKE_NPARAMS; i++) {
        cJSON_AddStringToObject(units, T[i].name, T[i].unit);
        cJSON_AddNumberToObject(vals, T[i].name, bike_params_get(&d->p, i));
    }
    cJSON_AddItemToObject(o, "units", units);
    cJSON_AddItemToObject(o, "values", vals);
    cJSON_AddItemToObject(o, "weave", (we != NULL) ? end_json(&d->p, we)
                                                   : cJSON_CreateNull());
    cJSON_AddItemToObject(o, "capsize", (ce != NULL) ? end_json(&d->p, ce)
                                                     : cJSON_CreateNull());
    for (k = 0; k < s->n; k++) {
        cJSON_AddItemToArray(ends, end_json(&d->p, &s->end[k]));
    }
    cJSON_AddItemToObject(o, "ends", ends);
    text = cJSON_Print(o);
    cJSON_Delete(o);
    return text;
}
