/* modes.c: the modes of the benchmark bicycle named by following the
 * roots in speed (see bike_modes.h for the rule and its source).
 *
 * A tracker holds the four roots at its speed and the group of each (0:
 * weave, 1: capsize and caster).  It starts at v = 0 from dgeev's roots of
 * A(0) and moves up in speed by steps that it halves until the matching of
 * the roots is unambiguous between the groups.  Nothing in the tracking
 * depends on the speeds asked for: they only are stops on the way, so the
 * names do not depend on the grid of a sweep.
 */
#include "bike_modes.h"

#include <math.h>
#include <stdlib.h>
#include <string.h>

enum { WEAVE = 0, OTHER = 1 };

typedef struct tracker {
    bike_eig_ws *ws;
    const bike_model *m;
    double v;
    double re[4], im[4];
    int group[4];
    int ambiguous;
    double amb_from;
    const char *reason;
    double onset; /* first real -> complex change of the weave, or NAN */
    double h;     /* the next step [m/s] */
} tracker;

static double dist(double ar, double ai, double br, double bi)
{
    return hypot(ar - br, ai - bi);
}

/* The permutation p (root i of a goes to root p[i] of b) of least total
 * distance among the 24, and the largest single distance. */
static void match(const double are[4], const double aim[4],
                  const double bre[4], const double bim[4], size_t p[4],
                  double *maxmove)
{
    double best = HUGE_VAL;
    size_t q[4], i;

    for (q[0] = 0; q[0] < 4; q[0]++) {
        for (q[1] = 0; q[1] < 4; q[1]++) {
            for (q[2] = 0; q[2] < 4; q[2]++) {
                double s = 0.0;
                if ((q[1] == q[0]) || (q[2] == q[0]) || (q[2] == q[1])) {
                    continue;
                }
                q[3] = 6 - q[0] - q[1] - q[2];
                for (i = 0; i < 4; i++) {
                    s += dist(are[i], aim[i], bre[q[i]], bim[q[i]]);
                }
                if (s < best) {
                    best = s;
                    memcpy(p, q, sizeof(q));
                }
            }
        }
    }
    *maxmove = 0.0;
    for (i = 0; i < 4; i++) {
        *maxmove = fmax(*maxmove, dist(are[i], aim[i], bre[p[i]], bim[p[i]]));
    }
}

/* Smallest distance between roots of different groups. */
static double separation(const double re[4], const double im[4],
                         const int group[4])
{
    double s = HUGE_VAL;
    size_t i, j;

    for (i = 0; i < 4; i++) {
        for (j = i + 1; j < 4; j++) {
            if (group[i] != group[j]) {
                s = fmin(s, dist(re[i], im[i], re[j], im[j]));
            }
        }
    }
    return s;
}

static int roots(tracker *t, double v, double re[4], double im[4])
{
    double A[16];

    bike_model_A(t->m, v, A);
    return bike_eig_values(t->ws, A, re, im);
}

/* 1 when both roots of the weave group are real. */
static int weave_real(const double im[4], const int group[4])
{
    size_t i;

    for (i = 0; i < 4; i++) {
        if ((group[i] == WEAVE) && (im[i] != 0.0)) {
            return 0;
        }
    }
    return 1;
}

static void set_ambiguous(tracker *t, double v, const char *why)
{
    if (!t->ambiguous) {
        t->ambiguous = 1;
        t->amb_from = v;
        t->reason = why;
    }
}

static int tracker_init(tracker *t, bike_eig_ws *ws, const bike_model *m)
{
    size_t i, npos = 0, nneg = 0;
    int st;

    memset(t, 0, sizeof(*t));
    t->ws = ws;
    t->m = m;
    t->v = 0.0;
    t->amb_from = nan("");
    t->onset = nan("");
    t->h = BIKE_MODES_HMAX;
    st = roots(t, 0.0, t->re, t->im);
    if (st != BIKE_OK) {
        return st;
    }
    for (i = 0; i < 4; i++) {
        if ((t->im[i] == 0.0) && (t->re[i] > 0.0)) {
            t->group[i] = WEAVE;
            npos++;
        } else if ((t->im[i] == 0.0) && (t->re[i] < 0.0)) {
            t->group[i] = OTHER;
            nneg++;
        }
    }
    if ((npos != 2) || (nneg != 2)) {
        set_ambiguous(t, 0.0,
                      "at v = 0 the roots are not two real pairs +-a, +-b "
                      "(the bicycle does not fall over like the benchmark "
                      "when standing still), so no root is the weave by "
                      "continuity");
    }
    return BIKE_OK;
}

/* Refines a weave onset in [lo, hi]: at lo (roots rl, il) the weave's
 * roots are real, at hi complex. */
static int refine_onset(tracker *t, double lo, double hi, const double rl[4],
                        const double il[4], const int gl[4], double *vd)
{
    double re[4], im[4], r0[4], i0[4], move;
    int g0[4], g1[4];
    size_t p[4], i;
    int st, it;

    memcpy(r0, rl, sizeof(r0));
    memcpy(i0, il, sizeof(i0));
    memcpy(g0, gl, sizeof(g0));
    for (it = 0; it < 200; it++) {
        double mid = 0.5 * (lo + hi);
        if ((mid <= lo) || (mid >= hi)) {
            break;
        }
        st = roots(t, mid, re, im);
        if (st != BIKE_OK) {
            return st;
        }
        match(r0, i0, re, im, p, &move);
        for (i = 0; i < 4; i++) {
            g1[p[i]] = g0[i];
        }
        if (weave_real(im, g1)) {
            lo = mid;
            memcpy(r0, re, sizeof(r0));
            memcpy(i0, im, sizeof(i0));
            memcpy(g0, g1, sizeof(g0));
        } else {
            hi = mid;
        }
    }
    *vd = 0.5 * (lo + hi);
    return BIKE_OK;
}

/* Moves the tracker up to speed target (>= t->v).  The roots at target,
 * when the caller has them (tre, tim; else NULL), are taken as they are
 * instead of being computed again. */
static int tracker_to(tracker *t, double target, const double *tre,
                      const double *tim)
{
    double h = t->h;
    int st;

    while ((t->v < target) && !t->ambiguous) {
        double v1, re[4], im[4], move, sep0, sep1;
        int g1[4];
        size_t p[4], i;
        h = fmin(h, BIKE_MODES_HMAX * fmax(1.0, t->v));
        v1 = (t->v + h >= target) ? target : t->v + h;
        if ((v1 == target) && (tre != NULL)) {
            memcpy(re, tre, sizeof(re));
            memcpy(im, tim, sizeof(im));
        } else {
            st = roots(t, v1, re, im);
            if (st != BIKE_OK) {
                return st;
            }
        }
        match(t->re, t->im, re, im, p, &move);
        for (i = 0; i < 4; i++) {
            g1[p[i]] = t->group[i];
        }
        sep0 = separation(t->re, t->im, t->group);
        sep1 = separation(re, im, g1);
        if (!(move < BIKE_MODES_MATCH_FRAC * fmin(sep0, sep1))) {
            if (v1 - t->v > BIKE_MODES_HMIN * fmax(1.0, t->v)) {
                h = 0.5 * (v1 - t->v);
                continue;
            }
            set_ambiguous(t, t->v,
                          "a root of the weave meets a root of capsize or "
                          "caster, so which pair is the weave beyond that "
                          "speed is not defined by continuity");
            return BIKE_OK;
        }
        if (isnan(t->onset) && weave_real(t->im, t->group) &&
            !weave_real(im, g1)) {
            st = refine_onset(t, t->v, v1, t->re, t->im, t->group,
                              &t->onset);
            if (st != BIKE_OK) {
                return st;
            }
        }
        t->v = v1;
        memcpy(t->re, re, sizeof(re));
        memcpy(t->im, im, sizeof(im));
        memcpy(t->group, g1, sizeof(g1));
        h = 2.0 * h;
        t->h = h;
    }
    return BIKE_OK;
}

/* Orders roots re, im (the tracker's speed) by the tracker's groups:
 * order[k] = index of the k-th of weave, weave, capsize, caster. */
static void name_roots(const tracker *t, const double re[4],
                       const double im[4], size_t order[4],
                       bike_mode mode[4])
{
    size_t p[4], i, w[2], o[2], nw = 0, no = 0;
    double move;

    if (t->ambiguous) {
        double r[4], s[4];
        bike_mode dummy[4];
        size_t used[4] = {0, 0, 0, 0}, k;
        /* The bike_eig_sort order, every root "other". */
        memcpy(r, re, sizeof(r));
        memcpy(s, im, sizeof(s));
        bike_eig_sort(r, s, dummy);
        for (k = 0; k < 4; k++) {
            for (i = 0; i < 4; i++) {
                if (!used[i] && (re[i] == r[k]) && (im[i] == s[k])) {
                    used[i] = 1;
                    order[k] = i;
                    break;
                }
            }
            mode[k] = BIKE_MODE_OTHER;
        }
        return;
    }
    match(t->re, t->im, re, im, p, &move);
    for (i = 0; i < 4; i++) {
        if (t->group[i] == WEAVE) {
            w[nw++] = p[i];
        } else {
            o[no++] = p[i];
        }
    }
    /* Weave: +Im first, else the larger first; capsize: +Im, else the
     * larger. */
    if ((im[w[1]] > im[w[0]]) ||
        ((im[w[1]] == im[w[0]]) && (re[w[1]] > re[w[0]]))) {
        size_t x = w[0];
        w[0] = w[1];
        w[1] = x;
    }
    if ((im[o[1]] > im[o[0]]) ||
        ((im[o[1]] == im[o[0]]) && (re[o[1]] > re[o[0]]))) {
        size_t x = o[0];
        o[0] = o[1];
        o[1] = x;
    }
    order[0] = w[0];
    order[1] = w[1];
    order[2] = o[0];
    order[3] = o[1];
    mode[0] = BIKE_MODE_WEAVE;
    mode[1] = BIKE_MODE_WEAVE;
    mode[2] = BIKE_MODE_CAPSIZE;
    mode[3] = BIKE_MODE_CASTER;
}

static void fill_info(const tracker *t, bike_modes_info *info)
{
    if (info != NULL) {
        info->ambiguous = t->ambiguous;
        info->ambiguous_from = t->amb_from;
        info->reason = t->reason;
        info->weave_onset = t->onset;
    }
}

int bike_modes_name(bike_eig_ws *ws, const bike_model *m, const double *v,
                    size_t n, double *re, double *im, bike_mode *mode,
                    bike_modes_info *info)
{
    tracker t;
    size_t i, k;
    int st;

    for (i = 0; i < n; i++) {
        if (!(v[i] >= 0.0) || ((i > 0) && !(v[i] >= v[i - 1]))) {
            return BIKE_EINVAL;
        }
    }
    st = tracker_init(&t, ws, m);
    for (i = 0; (i < n) && (st == BIKE_OK); i++) {
        double r[4], s[4];
        size_t order[4];
        st = tracker_to(&t, v[i], re + 4 * i, im + 4 * i);
        if (st != BIKE_OK) {
            break;
        }
        name_roots(&t, re + 4 * i, im + 4 * i, order, mode + 4 * i);
        for (k = 0; k < 4; k++) {
            r[k] = re[4 * i + order[k]];
            s[k] = im[4 * i + order[k]];
        }
        memcpy(re + 4 * i, r, sizeof(r));
        memcpy(im + 4 * i, s, sizeof(s));
    }
    fill_info(&t, info);
    return st;
}

int bike_modes_at(bike_eig_ws *ws, const bike_model *m, double v,
                  const double re[4], const double im[4], size_t order[4],
                  bike_mode mode[4], bike_modes_info *info)
{
    tracker t;
    int st;

    if (!(v >= 0.0)) {
        return BIKE_EINVAL;
    }
    st = tracker_init(&t, ws, m);
    if (st == BIKE_OK) {
        st = tracker_to(&t, v, re, im);
    }
    if (st == BIKE_OK) {
        name_roots(&t, re, im, order, mode);
    }
    fill_info(&t, info);
    return st;
}

double bike_modes_weave_onset(bike_eig_ws *ws, const bike_model *m,
                              double vmin, double vmax)
{
    tracker t;

    if (!(vmin >= 0.0) || !(vmax > vmin)) {
        return nan("");
    }
    if ((tracker_init(&t, ws, m) != BIKE_OK) ||
        (tracker_to(&t, vmax, NULL, NULL) != BIKE_OK)) {
        return nan("");
    }
    if (isnan(t.onset) || (t.onset < vmin) || (t.onset > vmax)) {
        return nan("");
    }
    return t.onset;
}
