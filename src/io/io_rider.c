/* io_rider.c: a design's "rider" and "fit" objects, read strictly and
 * written back unchanged, and the design with its rider taken out or put
 * in (see bike_io.h). */
#include "bike_io.h"
#include "io_rider.h"
#include "io_strict.h"

#include "bike_model.h"
#include "bike_params.h"
#include "bike_rider.h"

#include <math.h>
#include <stdarg.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

/* An off-plane part of a rider (its y, Ixy, Iyz) is rounding below this,
 * relative to the body's largest inertia or 1 m: the placed Yeadon rider
 * is symmetric to about 1e-16. */
#define PLANE_RTOL 1e-9

static const char *const RULE_NAME[2] = {"exact", "package"};
static const char *const DENSITY_NAME[3] = {"Dempster", "Chandler",
                                            "Clauser"};

/* [x, y, z]: three finite numbers. */
static int read_vec3(const bike_io_strict *s, const cJSON *it, double *v)
{
    const cJSON *e;
    size_t n = 0;

    if (!cJSON_IsArray(it) || (cJSON_GetArraySize(it) != 3)) {
        return bike_io_strict_fail(s, it, "must be [x, y, z] in metres "
                                          "(benchmark axes: x forward, z "
                                          "down, from the rear contact)");
    }
    cJSON_ArrayForEach(e, it)
    {
        int st = bike_io_strict_number(s, e, -HUGE_VAL, HUGE_VAL, "m",
                                       &v[n++]);
        if (st != BIKE_OK) {
            return st;
        }
    }
    return BIKE_OK;
}

/* "inertia": [[xx, xy, xz], [yx, yy, yz], [zx, zy, zz]] (symmetric) or
 * {"xx", "yy", "zz", "xz"} (the benchmark's plane), about the mass
 * centre [kg m^2]; *full says which was written. */
static int read_inertia(const bike_io_strict *s, const cJSON *it, double *I,
                        int *full)
{
    static const char *const KEYS[5] = {"xx", "yy", "zz", "xz", NULL};
    double scale = 0.0;
    size_t i, j;
    int st;

    memset(I, 0, 9 * sizeof(double));
    if (cJSON_IsObject(it)) {
        double v[4];
        st = bike_io_strict_keys(s, it, KEYS,
                                 "the benchmark's xx, yy, zz and xz");
        for (i = 0; (st == BIKE_OK) && (i < 4); i++) {
            const cJSON *e = cJSON_GetObjectItemCaseSensitive(it, KEYS[i]);
            if (e == NULL) {
                return bike_io_strict_missing(s, it, KEYS[i],
                                              "missing key (the inertia "
                                              "needs xx, yy, zz and xz)");
            }
            st = bike_io_strict_number(s, e, -HUGE_VAL, HUGE_VAL, "kg m^2",
                                       &v[i]);
        }
        if (st != BIKE_OK) {
            return st;
        }
        I[0] = v[0];
        I[4] = v[1];
        I[8] = v[2];
        I[2] = I[6] = v[3];
        *full = 0;
        return BIKE_OK;
    }
    if (!cJSON_IsArray(it) || (cJSON_GetArraySize(it) != 3)) {
        return bike_io_strict_fail(s, it,
                                   "must be a 3 x 3 array [[xx, xy, xz], "
                                   "[yx, yy, yz], [zx, zy, zz]] or {\"xx\", "
                                   "\"yy\", \"zz\", \"xz\"} [kg m^2]");
    }
    for (i = 0; i < 3; i++) {
        const cJSON *row = cJSON_GetArrayItem(it, (int)i), *e;
        if (!cJSON_IsArray(row) || (cJSON_GetArraySize(row) != 3)) {
            return bike_io_strict_fail(s, row, "must be a row of three "
                                               "numbers [kg m^2]");
        }
        j = 0;
        cJSON_ArrayForEach(e, row)
        {
            st = bike_io_strict_number(s, e, -HUGE_VAL, HUGE_VAL, "kg m^2",
                                       &I[3 * i + j++]);
            if (st != BIKE_OK) {
                return st;
            }
        }
    }
    for (i = 0; i < 9; i++) {
        scale = fmax(scale, fabs(I[i]));
    }
    for (i = 0; i < 3; i++) {
        for (j = i + 1; j < 3; j++) {
            if (fabs(I[3 * i + j] - I[3 * j + i]) > PLANE_RTOL * scale) {
                return bike_io_strict_fail(s, it,
                                           "must be symmetric (entries "
                                           "%zu,%zu and %zu,%zu differ)",
                                           i + 1, j + 1, j + 1, i + 1);
            }
        }
    }
    *full = 1;
    return BIKE_OK;
}

/* A body: "mass", "mass_centre", "inertia" of obj (all three needed),
 * in the plane of symmetry (y, Ixy, Iyz rounding) and physical. */
static int read_body(const bike_io_strict *s, const cJSON *obj,
                     const char *what, double *m, double *c, double *I,
                     int *full)
{
    static const char *const NEED[3] = {"mass", "mass_centre", "inertia"};
    const cJSON *it[3];
    double scale = 0.0;
    bike_body b;
    bike_err e2;
    size_t i;
    int st;

    for (i = 0; i < 3; i++) {
        it[i] = cJSON_GetObjectItemCaseSensitive(obj, NEED[i]);
        if (it[i] == NULL) {
            return bike_io_strict_missing(s, obj, NEED[i],
                                          "missing key (the %s needs "
                                          "\"mass\", "
                                          "\"mass_centre\" and "
                                          "\"inertia\")",
                                          what);
        }
    }
    st = bike_io_strict_number(s, it[0], 0.0, HUGE_VAL, "kg", m);
    if ((st == BIKE_OK) && !(*m > 0.0)) {
        st = bike_io_strict_fail(s, it[0], "must be > 0 [kg]");
    }
    if (st == BIKE_OK) {
        st = read_vec3(s, it[1], c);
    }
    if (st == BIKE_OK) {
        st = read_inertia(s, it[2], I, full);
    }
    if (st != BIKE_OK) {
        return st;
    }
    for (i = 0; i < 9; i++) {
        scale = fmax(scale, fabs(I[i]));
    }
    if (fabs(c[1]) > PLANE_RTOL) {
        return bike_io_strict_fail(s, it[1],
                                   "y = %g m: the benchmark model needs the %s "
                                   "in the bicycle's plane of symmetry "
                                   "(y = 0)",
                                   c[1], what);
    }
    if ((fabs(I[1]) > PLANE_RTOL * scale) ||
        (fabs(I[5]) > PLANE_RTOL * scale)) {
        return bike_io_strict_fail(s, it[2],
                                   "xy and yz must be 0: the benchmark "
                                   "model needs the %s symmetric about the "
                                   "bicycle's plane",
                                   what);
    }
    b.m = *m;
    b.x = c[0];
    b.z = c[2];
    b.Ixx = I[0];
    b.Iyy = I[4];
    b.Izz = I[8];
    b.Ixz = I[2];
    st = bike_rider_body_check(&b, what, &e2);
    return (st == BIKE_OK) ? BIKE_OK
                           : bike_io_strict_fail(s, it[2], "%s", e2.msg);
}

/* "posture": the 21 joint angles of bike_yeadon_cfg_table() [rad], each
 * within the yeadon package's bounds. */
static int read_posture(const bike_io_strict *s, const cJSON *obj,
                        double *q)
{
    const bike_yeadon_cfg_info *tab = bike_yeadon_cfg_table();
    const char *keys[BIKE_YEADON_NCFG + 1];
    size_t i;
    int st;

    for (i = 0; i < BIKE_YEADON_NCFG; i++) {
        keys[i] = tab[i].name;
    }
    keys[BIKE_YEADON_NCFG] = NULL;
    st = bike_io_strict_keys(s, obj, keys,
                             "the 21 joint angles of the yeadon package, "
                             "somersault to K1K2flexion");
    for (i = 0; (st == BIKE_OK) && (i < BIKE_YEADON_NCFG); i++) {
        const cJSON *e = cJSON_GetObjectItemCaseSensitive(obj, tab[i].name);
        if (e == NULL) {
            return bike_io_strict_missing(s, obj, tab[i].name,
                                          "missing key (a posture has all "
                                          "21 joint angles)");
        }
        st = bike_io_strict_number(s, e, tab[i].lo, tab[i].hi, "rad", &q[i]);
    }
    return st;
}

/* "upper_body": the part that leans (bike_lean.h): a body and its
 * "hinge" [x, y, z]. */
static int read_upper(const bike_io_strict *s, const cJSON *obj,
                      bike_design_rider *r)
{
    static const char *const KEYS[5] = {"mass", "mass_centre", "inertia",
                                        "hinge", NULL};
    const cJSON *h;
    int st = bike_io_strict_keys(s, obj, KEYS,
                                 "the upper body has \"mass\", "
                                 "\"mass_centre\", \"inertia\" and "
                                 "\"hinge\"");

    if (st == BIKE_OK) {
        st = read_body(s, obj, "upper body", &r->upper_mass, r->upper_c,
                       r->upper_inertia, &r->upper_I_full);
    }
    if (st != BIKE_OK) {
        return st;
    }
    h = cJSON_GetObjectItemCaseSensitive(obj, "hinge");
    if (h == NULL) {
        return bike_io_strict_missing(s, obj, "hinge",
                                      "missing key (where the upper body "
                                      "leans: [x, y, z] of a point on the "
                                      "hinge, m)");
    }
    st = read_vec3(s, h, r->hinge);
    if ((st == BIKE_OK) && (fabs(r->hinge[1]) > PLANE_RTOL)) {
        st = bike_io_strict_fail(s, h, "y must be 0: the hinge lies in the "
                                       "bicycle's plane");
    }
    if ((st == BIKE_OK) && !(r->upper_mass < r->mass)) {
        st = bike_io_strict_fail_in(s, obj, "mass",
                                    "the upper body (%g kg) must be lighter "
                                    "than the rider (%g kg)",
                                    r->upper_mass, r->mass);
    }
    r->has_upper = (st == BIKE_OK);
    return st;
}

static int read_choice(const bike_io_strict *s, const cJSON *it,
                       const char *const *names, size_t n, int *out)
{
    size_t i;

    if (cJSON_IsString(it)) {
        for (i = 0; i < n; i++) {
            if (strcmp(it->valuestring, names[i]) == 0) {
                *out = (int)i;
                return BIKE_OK;
            }
        }
    }
    return (n == 2) ? bike_io_strict_fail(s, it, "must be \"%s\" or \"%s\"",
                                          names[0], names[1])
                    : bike_io_strict_fail(s, it,
                                          "must be \"%s\", \"%s\" or \"%s\"",
                                          names[0], names[1], names[2]);
}

int bike_io_rider_from_json(const bike_io_strict *s, const cJSON *obj,
                            bike_design *d)
{
    static const char *const KEYS[] = {
        "included", "name",    "source",  "measurements", "configuration",
        "rule",     "density", "mass",    "mass_centre",  "inertia",
        "height",   "posture",  "upper_body", NULL};
    bike_design_rider *r = &d->rider;
    const cJSON *inc, *it;
    int st = bike_io_strict_keys(s, obj, KEYS,
                                 "a rider has \"included\" and optional "
                                 "\"name\", \"source\", \"measurements\", "
                                 "\"configuration\", \"rule\", \"density\", "
                                 "\"mass\", \"mass_centre\", \"inertia\", "
                                 "\"height\", \"posture\", "
                                 "\"upper_body\"");

    if (st != BIKE_OK) {
        return st;
    }
    memset(r, 0, sizeof(*r));
    inc = cJSON_GetObjectItemCaseSensitive(obj, "included");
    if (inc == NULL) {
        return bike_io_strict_missing(s, obj, "included",
                                      "missing key (true: the 26 "
                                      "parameters hold this rider; false: "
                                      "they are the bicycle alone; "
                                      "\"lumped\": the rear frame holds a "
                                      "rider not described apart)");
    }
    if (cJSON_IsTrue(inc)) {
        r->kind = BIKE_DESIGN_RIDER_IN;
    } else if (cJSON_IsFalse(inc)) {
        r->kind = BIKE_DESIGN_RIDER_APART;
    } else if (cJSON_IsString(inc) &&
               (strcmp(inc->valuestring, "lumped") == 0)) {
        r->kind = BIKE_DESIGN_RIDER_LUMPED;
    } else {
        return bike_io_strict_fail(s, inc, "must be true, false or "
                                           "\"lumped\"");
    }
    st = bike_io_strict_string(
        s, cJSON_GetObjectItemCaseSensitive(obj, "name"), r->name,
        sizeof(r->name));
    if (st == BIKE_OK) {
        st = bike_io_strict_string(
            s, cJSON_GetObjectItemCaseSensitive(obj, "source"), r->source,
            sizeof(r->source));
    }
    if (st == BIKE_OK) {
        st = bike_io_strict_string(
            s, cJSON_GetObjectItemCaseSensitive(obj, "measurements"),
            r->measurements, sizeof(r->measurements));
    }
    if (st == BIKE_OK) {
        st = bike_io_strict_string(
            s, cJSON_GetObjectItemCaseSensitive(obj, "configuration"),
            r->configuration, sizeof(r->configuration));
    }
    if ((st == BIKE_OK) &&
        ((it = cJSON_GetObjectItemCaseSensitive(obj, "rule")) != NULL)) {
        int k = 0;
        st = read_choice(s, it, RULE_NAME, 2, &k);
        r->has_rule = 1;
        r->rule = (bike_yeadon_rule)k;
    }
    if ((st == BIKE_OK) &&
        ((it = cJSON_GetObjectItemCaseSensitive(obj, "density")) != NULL)) {
        int k = 0;
        st = read_choice(s, it, DENSITY_NAME, 3, &k);
        r->has_density = 1;
        r->density = (bike_yeadon_density)k;
    }
    if (st != BIKE_OK) {
        return st;
    }
    if (r->kind == BIKE_DESIGN_RIDER_LUMPED) {
        static const char *const BODY[] = {
            "measurements", "configuration", "rule", "density", "mass",
            "mass_centre", "inertia", "height", "posture", "upper_body",
            NULL};
        size_t i;
        for (i = 0; BODY[i] != NULL; i++) {
            it = cJSON_GetObjectItemCaseSensitive(obj, BODY[i]);
            if (it != NULL) {
                return bike_io_strict_fail(s, it,
                                           "a rider lumped into the rear "
                                           "frame has only \"name\" and "
                                           "\"source\" (give its body with "
                                           "\"included\": true or false)");
            }
        }
        return BIKE_OK;
    }
    st = read_body(s, obj, "rider", &r->mass, r->c, r->inertia, &r->I_full);
    if ((st == BIKE_OK) &&
        ((it = cJSON_GetObjectItemCaseSensitive(obj, "height")) != NULL)) {
        st = bike_io_strict_number(s, it, 0.0, HUGE_VAL, "m", &r->height);
        if ((st == BIKE_OK) && !(r->height > 0.0)) {
            st = bike_io_strict_fail(s, it,
                                     "must be > 0 [m] (the rider's height "
                                     "from the ankles to the top of the "
                                     "head)");
        }
        r->has_height = (st == BIKE_OK);
    }
    if ((st == BIKE_OK) &&
        ((it = cJSON_GetObjectItemCaseSensitive(obj, "posture")) != NULL)) {
        st = read_posture(s, it, r->posture);
        r->has_posture = (st == BIKE_OK);
    }
    if ((st == BIKE_OK) &&
        ((it = cJSON_GetObjectItemCaseSensitive(obj, "upper_body")) !=
         NULL)) {
        st = read_upper(s, it, r);
    }
    return st;
}

int bike_io_fit_from_json(const bike_io_strict *s, const cJSON *obj,
                          bike_design *d)
{
    const bike_rider_fit_info *tab = bike_rider_fit_table();
    const char *keys[BIKE_RIDER_NFIT + 1];
    size_t i;
    int st;

    for (i = 0; i < BIKE_RIDER_NFIT; i++) {
        keys[i] = tab[i].name;
    }
    keys[BIKE_RIDER_NFIT] = NULL;
    st = bike_io_strict_keys(s, obj, keys,
                             "the fit geometry of BicycleParameters' raw "
                             "files: hbb lcs lsp lst lamst whb LhbR LhbF");
    for (i = 0; (st == BIKE_OK) && (i < BIKE_RIDER_NFIT); i++) {
        const cJSON *e = cJSON_GetObjectItemCaseSensitive(obj, tab[i].name);
        if (e == NULL) {
            return bike_io_strict_missing(s, obj, tab[i].name,
                                          "missing key (%s, %s: the fit "
                                          "has all eight)",
                                          tab[i].meaning, tab[i].unit);
        }
        st = bike_io_strict_number(s, e, 0.0, HUGE_VAL, tab[i].unit,
                                   &d->fit.x[i]);
        if ((st == BIKE_OK) && !(d->fit.x[i] > 0.0)) {
            st = bike_io_strict_fail(s, e, "must be > 0 [%s]", tab[i].unit);
        }
    }
    d->has_fit = (st == BIKE_OK);
    return st;
}

/* ---- consistency with the 26 parameters ---------------------------------- */

void bike_io_design_quant_rider(const bike_design *d, bike_quant_rider *q)
{
    bike_body b;
    double bb[3];

    memset(q, 0, sizeof(*q));
    if (d->rider.kind != BIKE_DESIGN_RIDER_IN) {
        return;
    }
    bike_io_design_rider_body(d, &b);
    q->has = 1;
    q->b = b;
    if (d->rider.has_height && d->has_fit &&
        (bike_rider_bottom_bracket(&d->fit, d->p.rR, bb) == BIKE_OK)) {
        q->has_height = 1;
        q->height = d->rider.height;
        q->ox = bb[0];
        q->oz = bb[2];
    }
}

/* A body's mass, centre and inertia scaled (bike_io_rider_scale). */
static void scale_body(double *m, double c[3], double I[9], double sm,
                       double sh, double ox, double oz)
{
    double fi = sm * (sh * sh);
    size_t i;

    *m = sm * *m;
    if (sh != 1.0) {
        c[0] = ox + sh * (c[0] - ox);
        c[1] = sh * c[1];
        c[2] = oz + sh * (c[2] - oz);
    }
    for (i = 0; i < 9; i++) {
        I[i] = fi * I[i];
    }
}

void bike_io_rider_scale(bike_design_rider *r, double sm, double sh,
                         double ox, double oz)
{
    scale_body(&r->mass, r->c, r->inertia, sm, sh, ox, oz);
    if (r->has_upper) {
        scale_body(&r->upper_mass, r->upper_c, r->upper_inertia, sm, sh, ox,
                   oz);
        if (sh != 1.0) {
            r->hinge[0] = ox + sh * (r->hinge[0] - ox);
            r->hinge[1] = sh * r->hinge[1];
            r->hinge[2] = oz + sh * (r->hinge[2] - oz);
        }
    }
    if (r->has_height) {
        r->height = sh * r->height;
    }
}

void bike_io_design_rider_body(const bike_design *d, bike_body *b)
{
    const bike_design_rider *r = &d->rider;

    b->m = r->mass;
    b->x = r->c[0];
    b->z = r->c[2];
    b->Ixx = r->inertia[0];
    b->Iyy = r->inertia[4];
    b->Izz = r->inertia[8];
    b->Ixz = r->inertia[2];
}

int bike_io_design_rider_pair(const bike_design *d, bike_err *err)
{
    bike_params other;
    bike_body b;
    int st;

    if ((d->rider.kind != BIKE_DESIGN_RIDER_IN) &&
        (d->rider.kind != BIKE_DESIGN_RIDER_APART)) {
        return BIKE_OK;
    }
    bike_io_design_rider_body(d, &b);
    st = bike_rider_shift(&d->p, &b,
                          (d->rider.kind == BIKE_DESIGN_RIDER_IN) ? -1 : 1,
                          NULL, &other, NULL, err);
    if ((st == BIKE_OK) && (d->measured || d->allow_unphysical)) {
        bike_params_violation viol[BIKE_PARAMS_NBODIES];
        size_t nviol = 0;
        st = bike_params_check_measured(&other, NULL, d->allow_unphysical,
                                        viol, &nviol, err);
    } else if (st == BIKE_OK) {
        st = bike_params_check(&other, err);
    }
    if (st == BIKE_OK) {
        bike_model m;
        st = bike_model_from_params(&other, &m, err);
    }
    return st;
}

int bike_io_rider_check(const bike_io_strict *s, const cJSON *obj,
                        const bike_design *d)
{
    bike_err e2;

    if (bike_io_design_rider_pair(d, &e2) != BIKE_OK) {
        return bike_io_strict_fail_in(
            s, obj, "mass",
            (d->rider.kind == BIKE_DESIGN_RIDER_IN)
                ? "the bicycle without this rider (the 26 parameters with "
                  "the rider taken out of the rear frame) is not a bicycle: "
                  "%s"
                : "the bicycle with this rider (put into the rear frame) "
                  "is not a bicycle: %s",
            e2.msg);
    }
    return BIKE_OK;
}

/* ---- writing ------------------------------------------------------------- */

/* A growing text; failed when memory ran out. */
typedef struct wbuf {
    char *p;
    size_t len, cap;
    int failed;
} wbuf;

static void w_add(wbuf *w, const char *fmt, ...)
#if defined(__GNUC__)
    __attribute__((format(printf, 2, 3)))
#endif
    ;

static void w_add(wbuf *w, const char *fmt, ...)
{
    va_list ap;
    int n;

    if (w->failed) {
        return;
    }
    va_start(ap, fmt);
    n = vsnprintf(NULL, 0, fmt, ap);
    va_end(ap);
    if (n < 0) {
        w->failed = 1;
        return;
    }
    if (w->len + (size_t)n + 1 > w->cap) {
        size_t cap = 2 * (w->len + (size_t)n + 1);
        char *q = realloc(w->p, cap);
        if (q == NULL) {
            w->failed = 1;
            return;
        }
        w->p = q;
        w->cap = cap;
    }
    va_start(ap, fmt);
    (void)vsnprintf(w->p + w->len, w->cap - w->len, fmt, ap);
    va_end(ap);
    w->len += (size_t)n;
}

static void w_num(wbuf *w, double v)
{
    char num[32];

    bike_io_json_number(num, sizeof(num), v);
    w_add(w, "%s", num);
}

static void w_str(wbuf *w, const char *key, const char *text, size_t max)
{
    char *lit;

    if (text[0] == '\0') {
        return;
    }
    lit = bike_io_json_literal(text, max);
    if (lit == NULL) {
        w->failed = 1;
        return;
    }
    w_add(w, ",\n    \"%s\": %s", key, lit);
    free(lit);
}

static void w_vec3(wbuf *w, const double *v)
{
    w_add(w, "[");
    w_num(w, v[0]);
    w_add(w, ", ");
    w_num(w, v[1]);
    w_add(w, ", ");
    w_num(w, v[2]);
    w_add(w, "]");
}

static void w_inertia(wbuf *w, const double *I, int full)
{
    size_t i;

    if (!full) {
        w_add(w, "{\"xx\": ");
        w_num(w, I[0]);
        w_add(w, ", \"yy\": ");
        w_num(w, I[4]);
        w_add(w, ", \"zz\": ");
        w_num(w, I[8]);
        w_add(w, ", \"xz\": ");
        w_num(w, I[2]);
        w_add(w, "}");
        return;
    }
    w_add(w, "[");
    for (i = 0; i < 3; i++) {
        w_add(w, "%s", (i > 0) ? ", " : "");
        w_vec3(w, I + 3 * i);
    }
    w_add(w, "]");
}

/* "mass", "mass_centre", "inertia" at indent. */
static void w_body(wbuf *w, const char *indent, double m, const double *c,
                   const double *I, int full)
{
    w_add(w, ",\n%s\"mass\": ", indent);
    w_num(w, m);
    w_add(w, ",\n%s\"mass_centre\": ", indent);
    w_vec3(w, c);
    w_add(w, ",\n%s\"inertia\": ", indent);
    w_inertia(w, I, full);
}

char *bike_io_rider_json(const bike_design *d)
{
    const bike_design_rider *r = &d->rider;
    wbuf w = {NULL, 0, 0, 0};
    size_t i;

    w_add(&w, "%s", "");
    if (r->kind != BIKE_DESIGN_NO_RIDER_KEY) {
        w_add(&w, "  \"rider\": {\n    \"included\": %s",
              (r->kind == BIKE_DESIGN_RIDER_IN)      ? "true"
              : (r->kind == BIKE_DESIGN_RIDER_APART) ? "false"
                                                     : "\"lumped\"");
        w_str(&w, "name", r->name, sizeof(r->name) - 1);
        w_str(&w, "source", r->source, sizeof(r->source) - 1);
        w_str(&w, "measurements", r->measurements, sizeof(r->measurements) - 1);
        w_str(&w, "configuration", r->configuration, sizeof(r->configuration) - 1);
        if (r->has_rule) {
            w_add(&w, ",\n    \"rule\": \"%s\"", RULE_NAME[r->rule]);
        }
        if (r->has_density) {
            w_add(&w, ",\n    \"density\": \"%s\"",
                  DENSITY_NAME[r->density]);
        }
        if (r->kind != BIKE_DESIGN_RIDER_LUMPED) {
            w_body(&w, "    ", r->mass, r->c, r->inertia, r->I_full);
        }
        if (r->has_height) {
            w_add(&w, ",\n    \"height\": ");
            w_num(&w, r->height);
        }
        if (r->has_posture) {
            const bike_yeadon_cfg_info *tab = bike_yeadon_cfg_table();
            w_add(&w, ",\n    \"posture\": {");
            for (i = 0; i < BIKE_YEADON_NCFG; i++) {
                w_add(&w, "%s\n      \"%s\": ", (i > 0) ? "," : "",
                      tab[i].name);
                w_num(&w, r->posture[i]);
            }
            w_add(&w, "\n    }");
        }
        if (r->has_upper) {
            w_add(&w, ",\n    \"upper_body\": {\n      \"hinge\": ");
            w_vec3(&w, r->hinge);
            w_body(&w, "      ", r->upper_mass, r->upper_c, r->upper_inertia,
                   r->upper_I_full);
            w_add(&w, "\n    }");
        }
        w_add(&w, "\n  }");
    }
    if (d->has_fit) {
        const bike_rider_fit_info *tab = bike_rider_fit_table();
        w_add(&w, "%s  \"fit\": {",
              (r->kind != BIKE_DESIGN_NO_RIDER_KEY) ? ",\n" : "");
        for (i = 0; i < BIKE_RIDER_NFIT; i++) {
            w_add(&w, "%s\"%s\": ", (i > 0) ? ", " : "", tab[i].name);
            w_num(&w, d->fit.x[i]);
        }
        w_add(&w, "}");
    }
    if (w.failed) {
        free(w.p);
        return NULL;
    }
    return w.p;
}

/* ---- status and the pair -------------------------------------------------- */

bike_rider_status bike_io_rider_status(const bike_design *d)
{
    switch (d->rider.kind) {
    case BIKE_DESIGN_RIDER_IN:
        return BIKE_RIDER_RIDDEN;
    case BIKE_DESIGN_RIDER_APART:
        return BIKE_RIDER_SEPARATE;
    case BIKE_DESIGN_RIDER_LUMPED:
        return BIKE_RIDER_LUMPED;
    default:
        return (d->p.mB >= BIKE_RIDER_LUMPED_MB) ? BIKE_RIDER_LUMPED_RULE
                                                 : BIKE_RIDER_NONE_RULE;
    }
}

/* The rear frame's fields in the table. */
static int is_rear_frame(size_t k)
{
    static const size_t B[7] = {
        offsetof(bike_params, mB) / sizeof(double),
        offsetof(bike_params, xB) / sizeof(double),
        offsetof(bike_params, zB) / sizeof(double),
        offsetof(bike_params, IBxx) / sizeof(double),
        offsetof(bike_params, IByy) / sizeof(double),
        offsetof(bike_params, IBzz) / sizeof(double),
        offsetof(bike_params, IBxz) / sizeof(double)};
    size_t i;

    for (i = 0; i < 7; i++) {
        if (B[i] == k) {
            return 1;
        }
    }
    return 0;
}

int bike_io_design_swap_rider(const bike_design *d, bike_design *out,
                              bike_err *err)
{
    enum { N = BIKE_NPARAMS };
    double *cov = NULL, *cov2 = NULL;
    int in = (d->rider.kind == BIKE_DESIGN_RIDER_IN), any_b = 0, st;
    bike_body b;
    size_t i, j;

    if (!in && (d->rider.kind != BIKE_DESIGN_RIDER_APART)) {
        return bike_err_set(err, BIKE_EINVAL,
                            "the design has no rider described apart from "
                            "its rear frame");
    }
    *out = *d;
    bike_io_design_rider_body(d, &b);
    if (d->has_uncertainty) {
        cov = malloc(2 * N * N * sizeof(double));
        if (cov == NULL) {
            return bike_err_set(err, BIKE_ENOMEM, "out of memory");
        }
        cov2 = cov + N * N;
        for (i = 0; i < N; i++) {
            for (j = 0; j < N; j++) {
                double r = (i == j) ? 1.0
                           : d->has_correlation ? d->corr[i][j]
                                                : 0.0;
                cov[i * N + j] = d->sigma[i] * d->sigma[j] * r;
            }
        }
    }
    st = bike_rider_shift(&d->p, &b, in ? -1 : 1, cov, &out->p, cov2, err);
    if (st != BIKE_OK) {
        free(cov);
        return st;
    }
    out->rider.kind = in ? BIKE_DESIGN_RIDER_APART : BIKE_DESIGN_RIDER_IN;
    if (d->has_uncertainty) {
        for (i = 0; i < N; i++) {
            any_b = any_b || (is_rear_frame(i) && d->has_sigma[i]);
        }
        for (i = 0; i < N; i++) {
            out->sigma[i] = sqrt(fmax(cov2[i * N + i], 0.0));
            out->has_sigma[i] =
                d->has_sigma[i] || (is_rear_frame(i) && any_b);
        }
        out->has_correlation = 0;
        memset(out->corr, 0, sizeof(out->corr));
        for (i = 0; i < N; i++) {
            out->corr[i][i] = 1.0;
            for (j = 0; j < N; j++) {
                double r;
                if ((i == j) || !(out->sigma[i] > 0.0) ||
                    !(out->sigma[j] > 0.0)) {
                    continue;
                }
                r = cov2[i * N + j] / (out->sigma[i] * out->sigma[j]);
                r = fmax(-1.0, fmin(1.0, r));
                out->corr[i][j] = r;
                out->has_correlation = out->has_correlation || (r != 0.0);
            }
        }
    }
    free(cov);
    out->nviol = 0;
    if (out->measured || out->allow_unphysical) {
        st = bike_params_check_measured(
            &out->p, out->has_uncertainty ? out->sigma : NULL,
            out->allow_unphysical, out->viol, &out->nviol, err);
    } else {
        st = bike_params_check(&out->p, err);
    }
    return st;
}

/* The base name of path. */
static const char *base_name(const char *path)
{
    const char *b = strrchr(path, '/');

    return (b != NULL) ? b + 1 : path;
}

void bike_io_design_rider_from(bike_design *d, const bike_rider *r,
                               const char *name, const char *meas_path,
                               const char *cfg_path)
{
    bike_design_rider *o = &d->rider;

    memset(o, 0, sizeof(*o));
    o->kind = BIKE_DESIGN_RIDER_APART;
    (void)snprintf(o->name, sizeof(o->name), "%s", name);
    (void)snprintf(o->source, sizeof(o->source),
                   "Yeadon's inertia model (Yeadon 1990) of the "
                   "measurements, placed on the bicycle's fit geometry as "
                   "BicycleParameters' rider_on_bike places it (bikedesign "
                   "import --rider)");
    (void)snprintf(o->measurements, sizeof(o->measurements), "%s",
                   base_name(meas_path));
    (void)snprintf(o->configuration, sizeof(o->configuration), "%s",
                   base_name(cfg_path));
    o->has_rule = 1;
    o->rule = r->human.opts.rule;
    o->has_density = 1;
    o->density = r->human.opts.density;
    o->mass = r->body.m;
    memcpy(o->c, r->body.c, sizeof(o->c));
    memcpy(o->inertia, r->body.Ic, sizeof(o->inertia));
    o->I_full = 1;
    o->has_height = 1;
    o->height = bike_rider_height(&r->human);
    o->has_posture = 1;
    memcpy(o->posture, r->human.cfg, sizeof(o->posture));
    o->has_upper = 1;
    o->upper_mass = r->upper_body.m;
    memcpy(o->upper_c, r->upper_body.c, sizeof(o->upper_c));
    memcpy(o->upper_inertia, r->upper_body.Ic, sizeof(o->upper_inertia));
    o->upper_I_full = 1;
    memcpy(o->hinge, r->hinge, sizeof(o->hinge));
}
