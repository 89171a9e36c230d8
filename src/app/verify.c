/* verify.c: the verification of a search winner and its verdict (see
 * bike_verify.h). */
#include "bike_verify.h"

#include <math.h>
#include <stdio.h>
#include <string.h>

/* Whether v lies strictly inside an interval of s. */
static int in_set(const bike_stable_set *s, double v)
{
    size_t i;

    for (i = 0; i < s->n; i++) {
        if ((v > s->iv[i].lo) && (v < s->iv[i].hi)) {
            return 1;
        }
    }
    return 0;
}

/* "2" -> "2", "2.5" -> "2p5" (file names). */
static void speed_tag(char *buf, size_t cap, double v)
{
    size_t i;

    (void)snprintf(buf, cap, "%g", v);
    for (i = 0; buf[i] != '\0'; i++) {
        if (buf[i] == '.') {
            buf[i] = 'p';
        }
    }
}

static void check_set(bike_check *c, bike_check_kind kind, int passed)
{
    c->kind = kind;
    c->passed = passed;
    c->reason[0] = '\0';
}

static int verify_sim(const bike_model *m, const bike_stable_set *set,
                      double v, const char *name, const char *role,
                      bike_verify *vf, bike_err *err)
{
    bike_verify_sim *s = &vf->sim[vf->nsim++];
    bike_sim_opts o;
    int st;

    bike_sim_defaults(&o);
    o.speed = v;
    (void)snprintf(s->name, sizeof(s->name), "%s", name);
    s->role = role;
    s->expect_stable = in_set(set, v);
    st = bike_response_run(m, &o, &s->r, err);
    if (st != BIKE_OK) {
        return st;
    }
    s->agrees = (s->r.decays && !s->r.failed) == s->expect_stable;
    check_set(&s->check, BIKE_CHECK_LINEAR, s->agrees);
    if (!s->agrees) {
        (void)snprintf(s->check.reason, sizeof(s->check.reason),
                       "the response at %.4g m/s (%s) %s although the "
                       "stable set says %s",
                       s->r.speed, s->role,
                       s->r.decays ? "decays" : "does not decay",
                       s->expect_stable ? "stable" : "unstable");
    }
    return BIKE_OK;
}

/* The time responses of the plan: the listed speeds, or inside the range
 * and just below it. */
static int verify_sims(const bike_search_file *sf, const bike_model *m,
                       const bike_stable_set *set, bike_verify *vf,
                       bike_err *err)
{
    size_t i;
    int st = BIKE_OK;

    if (sf->nsim > 0) {
        for (i = 0; (i < sf->nsim) && (st == BIKE_OK); i++) {
            char tag[32], name[64];
            speed_tag(tag, sizeof(tag), sf->sim_speeds[i]);
            (void)snprintf(name, sizeof(name), "sim_%sms", tag);
            st = verify_sim(m, set, sf->sim_speeds[i], name,
                            "listed in verify.sim_speeds", vf, err);
        }
    } else if (vf->have_range) {
        double top = fmin(vf->hi, sf->cfg.cruise_speed);
        if (!(top > vf->lo)) {
            top = isfinite(vf->hi)
                      ? vf->hi
                      : BIKE_VERIFY_INSIDE_UNBOUNDED_FACTOR * vf->lo;
        }
        st = verify_sim(m, set, 0.5 * (vf->lo + top), "sim_inside",
                        "inside the stable range", vf, err);
        if ((st == BIKE_OK) && (vf->lo > 0.0)) {
            st = verify_sim(m, set, BIKE_VERIFY_BELOW_FACTOR * vf->lo,
                            "sim_below", "just below the lowest stable speed",
                            vf, err);
        }
    }
    return st;
}

static int verify_gain(const bike_search_gain_spec *spec, const bike_model *m,
                       const bike_stable_set *set, bike_verify *vf,
                       bike_err *err)
{
    bike_verify_gain *g = &vf->gain[vf->ngain++];
    bike_rlocus_opts ro;
    char tag[32], fbn[16];
    size_t j, k = 0;
    int st;

    (void)bike_rlocus_feedback_from_string(spec->feedback, &g->fb);
    g->speed = spec->speed;
    for (j = 0; spec->feedback[j] != '\0'; j++) {
        if ((spec->feedback[j] != '-') && (k + 1 < sizeof(fbn))) {
            fbn[k++] = spec->feedback[j];
        }
    }
    fbn[k] = '\0';
    speed_tag(tag, sizeof(tag), g->speed);
    (void)snprintf(g->name, sizeof(g->name), "gains_%s_%sms", fbn, tag);
    g->self_stable = in_set(set, g->speed);
    if (g->self_stable) {
        g->ok = 1;
        check_set(&g->check, BIKE_CHECK_GAIN, 1);
        return BIKE_OK;
    }
    bike_rlocus_defaults(&ro);
    st = bike_gain_run(m, g->speed, g->fb, &ro, BIKE_SIM_DURATION, &g->g,
                       err);
    if (st != BIKE_OK) {
        return st;
    }
    g->ok = (g->g.outcome == BIKE_RLOCUS_CHOSEN) && g->g.have_sim &&
            g->g.sim.decays && !g->g.sim.failed;
    check_set(&g->check, BIKE_CHECK_GAIN, g->ok);
    if (!g->ok) {
        (void)snprintf(g->check.reason, sizeof(g->check.reason),
                       "%s feedback at %g m/s: %s",
                       bike_rlocus_feedback_name(g->fb), g->speed,
                       (g->g.outcome != BIKE_RLOCUS_CHOSEN)
                           ? bike_gain_outcome_text(g->g.outcome)
                           : "the closed loop does not decay");
    }
    return BIKE_OK;
}

int bike_verify_run(const bike_search_file *sf, const bike_search_eval *ev,
                    const bike_model *m, const bike_stable_set *set,
                    bike_verify *vf, bike_err *err)
{
    size_t i;
    int st;

    memset(vf, 0, sizeof(*vf));
    if (ev->feasible) {
        vf->have_range = 1;
        vf->lo = ev->lowest;
        vf->hi = ev->upper;
    } else if (set->n > 0) {
        vf->have_range = 1;
        vf->lo = set->iv[0].lo;
        vf->hi = set->iv[0].hi;
    }
    st = verify_sims(sf, m, set, vf, err);
    for (i = 0; (i < sf->ngains) && (st == BIKE_OK); i++) {
        st = verify_gain(&sf->gains[i], m, set, vf, err);
    }
    if (st != BIKE_OK) {
        return st;
    }
    check_set(&vf->range, BIKE_CHECK_RANGE, vf->have_range || (vf->nsim > 0));
    if (!vf->range.passed) {
        (void)snprintf(vf->range.reason, sizeof(vf->range.reason),
                       "the winner has no self-stable speed to verify");
    }
    vf->passed = 1;
    for (i = 0; i < BIKE_CHECK_NKINDS; i++) {
        vf->passed = vf->passed &&
                     bike_verify_kind_passed(vf, (bike_check_kind)i);
    }
    return BIKE_OK;
}

void bike_verify_free(bike_verify *vf)
{
    size_t i;

    if (vf == NULL) {
        return;
    }
    for (i = 0; i < vf->nsim; i++) {
        bike_response_free(&vf->sim[i].r);
    }
    for (i = 0; i < vf->ngain; i++) {
        bike_gain_free(&vf->gain[i].g);
    }
}

/* Calls fn for every check of v, in order. */
static void each_check(const bike_verify *v,
                       void (*fn)(void *ctx, const bike_check *c), void *ctx)
{
    size_t i;

    fn(ctx, &v->range);
    for (i = 0; i < v->nsim; i++) {
        fn(ctx, &v->sim[i].check);
    }
    for (i = 0; i < v->ngain; i++) {
        fn(ctx, &v->gain[i].check);
    }
}

typedef struct kind_ctx {
    bike_check_kind kind;
    int passed;
} kind_ctx;

static void kind_one(void *ctx, const bike_check *c)
{
    kind_ctx *k = ctx;

    if ((c->kind == k->kind) && !c->passed) {
        k->passed = 0;
    }
}

int bike_verify_kind_passed(const bike_verify *v, bike_check_kind k)
{
    kind_ctx c;

    c.kind = k;
    c.passed = 1;
    each_check(v, kind_one, &c);
    return c.passed;
}

typedef struct fail_ctx {
    void (*fn)(void *ctx, const bike_check *c);
    void *ctx;
} fail_ctx;

static void fail_one(void *ctx, const bike_check *c)
{
    fail_ctx *f = ctx;

    if (!c->passed) {
        f->fn(f->ctx, c);
    }
}

void bike_verify_failures(const bike_verify *v,
                          void (*fn)(void *ctx, const bike_check *c),
                          void *ctx)
{
    fail_ctx f;

    f.fn = fn;
    f.ctx = ctx;
    each_check(v, fail_one, &f);
}
