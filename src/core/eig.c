/* eig.c: eigenvalues over speed (LAPACKE_dgeev) and the stable speed set.
 *
 * Exact method.  The characteristic polynomial of the benchmark bicycle is
 * p(s) = a4 s^4 + a3 s^3 + a2 s^2 + a1 s + a0 with (bike_model_charpoly_v)
 * a4 = P0, a3 = v P1, a2 = P2 + P3 u, a1 = v (P4 + P5 u),
 * a0 = P6 + P7 u + P8 u^2 and u = v^2.  For a4 > 0 and v > 0 all roots lie
 * in the open left half plane iff (Routh-Hurwitz; Lienard-Chipart for
 * n = 4) a3, a2, a1, a0 > 0 and D3 = a1 a2 a3 - a4 a1^2 - a0 a3^2 > 0.
 * Divided by the positive factors v and v^2, every condition is a
 * polynomial of degree <= 2 in u:
 *   c_a3 = P1,  c_a2 = P2 + P3 u,  c_a1 = P4 + P5 u,  c_a0 = a0(u),
 *   c_D3 = P1 r a2 - P0 r^2 - P1^2 a0,  with r = P4 + P5 u,
 * so the stable set is bounded by their positive real roots.  The weave
 * speed is a root of c_D3 (Meijaard et al. 2007, Section 6: a Hopf
 * bifurcation), the capsize speed a root of c_a0 (det K = 0).  Each root
 * is polished by bisection on the same polynomial to full precision.
 */
#include "bike_eig.h"

#include <float.h>
#include <lapacke.h>
#include <math.h>
#include <stdlib.h>
#include <string.h>

struct bike_eig_ws {
    double a[16];
    double wr[4], wi[4];
    double vr[16];
    double work[256];
    lapack_int lwork;
};

bike_eig_ws *bike_eig_ws_alloc(void)
{
    bike_eig_ws *ws = calloc(1, sizeof(*ws));
    double query = 0.0;
    lapack_int info;

    if (ws == NULL) {
        return NULL;
    }
    info = LAPACKE_dgeev_work(LAPACK_ROW_MAJOR, 'N', 'V', 4, ws->a, 4,
                              ws->wr, ws->wi, NULL, 4, ws->vr, 4, &query,
                              -1);
    ws->lwork = (lapack_int)(sizeof(ws->work) / sizeof(ws->work[0]));
    if ((info == 0) && (query > 0.0) && (query < (double)ws->lwork)) {
        ws->lwork = (lapack_int)query;
    }
    return ws;
}

void bike_eig_ws_free(bike_eig_ws *ws)
{
    free(ws);
}

const char *bike_mode_name(bike_mode mode)
{
    switch (mode) {
    case BIKE_MODE_WEAVE:
        return "weave";
    case BIKE_MODE_CAPSIZE:
        return "capsize";
    case BIKE_MODE_CASTER:
        return "caster";
    default:
        return "other";
    }
}

const char *bike_bound_name(bike_bound b)
{
    switch (b) {
    case BIKE_BOUND_RANGE:
        return "range";
    case BIKE_BOUND_WEAVE:
        return "weave";
    case BIKE_BOUND_CAPSIZE:
        return "capsize";
    case BIKE_BOUND_OTHER:
        return "other";
    default:
        return "none";
    }
}

static void swap2(double *re, double *im, size_t i, size_t j)
{
    double t = re[i];
    re[i] = re[j];
    re[j] = t;
    t = im[i];
    im[i] = im[j];
    im[j] = t;
}

void bike_eig_sort(double re[4], double im[4], bike_mode mode[4])
{
    size_t i, j, ncplx = 0;
    bike_mode dummy[4];

    if (mode == NULL) {
        mode = dummy;
    }
    for (i = 0; i < 4; i++) {
        if (im[i] != 0.0) {
            ncplx++;
        }
    }
    if (ncplx == 0) {
        /* Descending: r3, r2 (weave), r1 (capsize), r0 (caster). */
        for (i = 0; i < 4; i++) {
            for (j = i + 1; j < 4; j++) {
                if (re[j] > re[i]) {
                    swap2(re, im, i, j);
                }
            }
        }
        mode[0] = BIKE_MODE_WEAVE;
        mode[1] = BIKE_MODE_WEAVE;
        mode[2] = BIKE_MODE_CAPSIZE;
        mode[3] = BIKE_MODE_CASTER;
        return;
    }
    /* Put complex ones first, ordered by real part (descending), +Im
     * before -Im; then the real ones descending. */
    for (i = 0; i < 4; i++) {
        for (j = i + 1; j < 4; j++) {
            int ci = (im[i] != 0.0), cj = (im[j] != 0.0);
            int better;
            if (ci != cj) {
                better = cj;
            } else if (re[j] != re[i]) {
                better = re[j] > re[i];
            } else {
                better = im[j] > im[i];
            }
            if (better) {
                swap2(re, im, i, j);
            }
        }
    }
    mode[0] = BIKE_MODE_WEAVE;
    mode[1] = BIKE_MODE_WEAVE;
    if (ncplx == 2) {
        mode[2] = BIKE_MODE_CAPSIZE;
        mode[3] = BIKE_MODE_CASTER;
    } else {
        mode[2] = BIKE_MODE_OTHER;
        mode[3] = BIKE_MODE_OTHER;
    }
}

int bike_eig_values(bike_eig_ws *ws, const double A[16], double re[4],
                    double im[4])
{
    lapack_int info;

    memcpy(ws->a, A, sizeof(ws->a));
    info = LAPACKE_dgeev_work(LAPACK_ROW_MAJOR, 'N', 'N', 4, ws->a, 4, re,
                              im, NULL, 4, NULL, 4, ws->work, ws->lwork);
    if (info != 0) {
        return BIKE_EFAIL;
    }
    bike_eig_sort(re, im, NULL);
    return BIKE_OK;
}

int bike_eig_vectors(bike_eig_ws *ws, const double A[16], double re[4],
                     double im[4], double vre[16], double vim[16])
{
    lapack_int info;
    double wr[4], wi[4];
    size_t j, k, r;
    int used[4] = {0, 0, 0, 0};

    memcpy(ws->a, A, sizeof(ws->a));
    info = LAPACKE_dgeev_work(LAPACK_ROW_MAJOR, 'N', 'V', 4, ws->a, 4, wr,
                              wi, NULL, 4, ws->vr, 4, ws->work, ws->lwork);
    if (info != 0) {
        return BIKE_EFAIL;
    }
    memcpy(re, wr, sizeof(wr));
    memcpy(im, wi, sizeof(wi));
    bike_eig_sort(re, im, NULL);
    /* Match each sorted eigenvalue to LAPACK's column(s). LAPACK stores a
     * conjugate pair as columns j (real part) and j+1 (imaginary part). */
    for (k = 0; k < 4; k++) {
        size_t best = 0;
        double bd = HUGE_VAL;
        for (j = 0; j < 4; j++) {
            double d = hypot(wr[j] - re[k], wi[j] - im[k]);
            if (!used[j] && (d < bd)) {
                bd = d;
                best = j;
            }
        }
        used[best] = 1;
        j = best;
        for (r = 0; r < 4; r++) {
            if (wi[j] == 0.0) {
                vre[r * 4 + k] = ws->vr[r * 4 + j];
                vim[r * 4 + k] = 0.0;
            } else if (wi[j] > 0.0) {
                vre[r * 4 + k] = ws->vr[r * 4 + j];
                vim[r * 4 + k] = ws->vr[r * 4 + j + 1];
            } else {
                vre[r * 4 + k] = ws->vr[r * 4 + j - 1];
                vim[r * 4 + k] = -ws->vr[r * 4 + j];
            }
        }
    }
    return BIKE_OK;
}

int bike_eig_max_real(bike_eig_ws *ws, const bike_model *m, double v,
                      double *maxre)
{
    double A[16], re[4], im[4];
    int st;
    size_t j;

    bike_model_A(m, v, A);
    st = bike_eig_values(ws, A, re, im);
    if (st != BIKE_OK) {
        return st;
    }
    *maxre = re[0];
    for (j = 1; j < 4; j++) {
        if (re[j] > *maxre) {
            *maxre = re[j];
        }
    }
    return BIKE_OK;
}

/* ---- exact stable set ------------------------------------------------ */

/* The five Routh-Hurwitz conditions as quadratics in u = v^2. */
enum { RH_A3, RH_A2, RH_A1, RH_A0, RH_D3, RH_N };

typedef struct quad {
    double c[3]; /* c0 + c1 u + c2 u^2 */
} quad;

static double quad_eval(const quad *q, double u)
{
    return q->c[0] + (q->c[1] + q->c[2] * u) * u;
}

static void rh_conditions(const bike_model *m, quad q[RH_N])
{
    double P[BIKE_CHARPOLY_NCOEF];
    double p0, p1, r0, r1, s0, s1;

    bike_model_charpoly_v(m, P);
    p0 = P[0];
    p1 = P[1];
    s0 = P[2];
    s1 = P[3];
    r0 = P[4];
    r1 = P[5];
    memset(q, 0, RH_N * sizeof(q[0]));
    q[RH_A3].c[0] = p1;
    q[RH_A2].c[0] = s0;
    q[RH_A2].c[1] = s1;
    q[RH_A1].c[0] = r0;
    q[RH_A1].c[1] = r1;
    q[RH_A0].c[0] = P[6];
    q[RH_A0].c[1] = P[7];
    q[RH_A0].c[2] = P[8];
    q[RH_D3].c[0] = p1 * r0 * s0 - p0 * r0 * r0 - p1 * p1 * P[6];
    q[RH_D3].c[1] =
        p1 * (r0 * s1 + r1 * s0) - 2.0 * p0 * r0 * r1 - p1 * p1 * P[7];
    q[RH_D3].c[2] = p1 * r1 * s1 - p0 * r1 * r1 - p1 * p1 * P[8];
}

/* Positive real roots of a quadratic in u, polished by bisection on the
 * sign of the polynomial.  Returns the count (0..2). */
static size_t quad_pos_roots(const quad *q, double roots[2])
{
    double a = q->c[2], b = q->c[1], c = q->c[0];
    double scale = fabs(a) + fabs(b) + fabs(c);
    double cand[2];
    size_t nc = 0, n = 0, i;

    if (scale == 0.0) {
        return 0;
    }
    if (fabs(a) <= 1e-14 * scale) {
        if (fabs(b) > 1e-14 * scale) {
            cand[nc++] = -c / b;
        }
    } else {
        double disc = b * b - 4.0 * a * c;
        if (disc >= 0.0) {
            double sq = sqrt(disc);
            double t = -0.5 * (b + ((b >= 0.0) ? sq : -sq));
            if (t != 0.0) {
                cand[nc++] = t / a;
                cand[nc++] = c / t;
            } else {
                cand[nc++] = 0.0;
            }
        }
    }
    for (i = 0; i < nc; i++) {
        double u = cand[i], lo, hi, flo;
        size_t it;
        if (!(u > 0.0) || !isfinite(u)) {
            continue;
        }
        /* Bracket the sign change around u and bisect to the last bit. */
        lo = u * (1.0 - 1e-9);
        hi = u * (1.0 + 1e-9);
        flo = quad_eval(q, lo);
        if ((flo > 0.0) == (quad_eval(q, hi) > 0.0)) {
            roots[n++] = u; /* a double root or a tangency: keep as is */
            continue;
        }
        for (it = 0; it < 200; it++) {
            double mid = 0.5 * (lo + hi);
            double fm;
            if ((mid <= lo) || (mid >= hi)) {
                break;
            }
            fm = quad_eval(q, mid);
            if ((fm > 0.0) == (flo > 0.0)) {
                lo = mid;
            } else {
                hi = mid;
            }
        }
        roots[n++] = 0.5 * (lo + hi);
    }
    return n;
}

static int rh_stable(const quad q[RH_N], double u)
{
    size_t i;

    for (i = 0; i < RH_N; i++) {
        if (!(quad_eval(&q[i], u) > 0.0)) {
            return 0;
        }
    }
    return 1;
}

typedef struct breakpoint {
    double v;
    int cond;
} breakpoint;

static int cmp_break(const void *a, const void *b)
{
    double x = ((const breakpoint *)a)->v, y = ((const breakpoint *)b)->v;
    return (x > y) - (x < y);
}

static bike_bound cond_kind(int cond)
{
    if (cond == RH_D3) {
        return BIKE_BOUND_WEAVE;
    }
    if (cond == RH_A0) {
        return BIKE_BOUND_CAPSIZE;
    }
    return BIKE_BOUND_OTHER;
}

static int set_push(bike_stable_set *set, double lo, bike_bound lk,
                    double hi, bike_bound hk, bike_err *err)
{
    if ((set->n > 0) && (set->iv[set->n - 1].hi == lo)) {
        set->iv[set->n - 1].hi = hi;
        set->iv[set->n - 1].hi_kind = hk;
        return BIKE_OK;
    }
    if (set->n >= BIKE_MAX_INTERVALS) {
        return bike_err_set(err, BIKE_EFAIL,
                            "more than %d stable intervals",
                            BIKE_MAX_INTERVALS);
    }
    set->iv[set->n].lo = lo;
    set->iv[set->n].lo_kind = lk;
    set->iv[set->n].hi = hi;
    set->iv[set->n].hi_kind = hk;
    set->n++;
    return BIKE_OK;
}

int bike_eig_stable_exact(const bike_model *m, double vmin, double vmax,
                          bike_stable_set *set, bike_err *err)
{
    quad q[RH_N];
    breakpoint bp[2 * RH_N + 2];
    size_t nb = 0, i, k;

    set->n = 0;
    if (!(vmin >= 0.0) || !(vmax > vmin) || isnan(vmax)) {
        return bike_err_set(err, BIKE_EINVAL,
                            "speed range must satisfy 0 <= from < to");
    }
    rh_conditions(m, q);
    if (!(m->M[0] * m->M[3] - m->M[1] * m->M[2] > 0.0)) {
        return bike_err_set(err, BIKE_EINVAL, "mass matrix not definite");
    }
    bp[nb].v = vmin;
    bp[nb++].cond = -1;
    for (i = 0; i < RH_N; i++) {
        double r[2];
        size_t nr = quad_pos_roots(&q[i], r);
        for (k = 0; k < nr; k++) {
            double v = sqrt(r[k]);
            if ((v > vmin) && (v < vmax)) {
                bp[nb].v = v;
                bp[nb++].cond = (int)i;
            }
        }
    }
    qsort(bp + 1, nb - 1, sizeof(bp[0]), cmp_break);
    bp[nb].v = vmax;
    bp[nb++].cond = -1;

    for (i = 0; i + 1 < nb; i++) {
        double a = bp[i].v, b = bp[i + 1].v, mid;
        bike_bound lk, hk;
        int st;
        if (!(b > a)) {
            continue;
        }
        mid = isinf(b) ? ((a > 0.0) ? 2.0 * a + 1.0 : 1.0) : 0.5 * (a + b);
        if (!rh_stable(q, mid * mid)) {
            continue;
        }
        lk = (bp[i].cond < 0) ? BIKE_BOUND_RANGE : cond_kind(bp[i].cond);
        if (bp[i + 1].cond >= 0) {
            hk = cond_kind(bp[i + 1].cond);
        } else {
            hk = isinf(b) ? BIKE_BOUND_INF : BIKE_BOUND_RANGE;
        }
        st = set_push(set, a, lk, b, hk, err);
        if (st != BIKE_OK) {
            return st;
        }
    }
    return BIKE_OK;
}

/* ---- sweep ------------------------------------------------------------ */

void bike_eig_sweep_defaults(bike_sweep_opts *o)
{
    o->points = BIKE_SWEEP_POINTS;
    o->vtol = BIKE_SWEEP_VTOL;
    o->use_dgeev = 0;
}

/* ---- fast eigenvalues along a sweep ------------------------------------
 *
 * The eigenvalues of A(v) are the roots of the characteristic quartic
 * p(s) = a4 s^4 + ... + a0, whose coefficients are closed form in v
 * (bike_model_charpoly_v).  Along a sweep the quartic is factored into two
 * real quadratics,
 *     p(s) / a4 = (s^2 + p s + q) (s^2 + e1 s + e0),
 * by Bairstow's method: Newton's method on (p, q) for the remainder
 * R s + T of the division by s^2 + p s + q (Bairstow 1914; e.g. Press et
 * al., Numerical Recipes, 2nd ed., Section 9.5).  The first factor holds
 * the weave pair, the second capsize and caster.  A factor is smooth in v
 * even where its two roots meet (the weave pair at v_d), so the warm start
 * from the previous two speeds, extrapolated linearly, is close and one or
 * two Newton steps in real arithmetic polish it to full precision (Newton
 * stops after a step below FAST_STEP relative: the error left is of the
 * order of its square).  The Jacobian is singular only when the two factors share a
 * root; there, or when Newton does not converge in FAST_MAXIT steps, or
 * when a root of one factor comes within FAST_SEP (relative) of a root of
 * the other, the speed is done by LAPACKE_dgeev instead and the factors
 * are seeded again from its eigenvalues. */

static const int FAST_MAXIT = 12;       /* Newton steps per speed */
static const double FAST_STEP = 1e-9;   /* relative step that ends Newton */
static const double FAST_SEP = 1e-3;    /* relative cross-factor distance */

typedef struct fast_track {
    double P[BIKE_CHARPOLY_NCOEF]; /* bike_model_charpoly_v */
    double p, q;   /* factor 1 (weave pair) at speed v */
    double pp, qp; /* factor 1 at speed vp (the speed before v) */
    double v, vp;
    int n;         /* valid history points: 0, 1 or 2 */
    size_t nfallback; /* speeds done by dgeev */
} fast_track;

static void fast_init(fast_track *t, const bike_model *m)
{
    bike_model_charpoly_v(m, t->P);
    t->p = t->q = t->pp = t->qp = 0.0;
    t->v = t->vp = 0.0;
    t->n = 0;
    t->nfallback = 0;
}

/* Roots of s^2 + p s + q into re[0..1], im[0..1] (+Im first). */
static void quad_roots(double p, double q, double re[2], double im[2])
{
    double h = -0.5 * p, disc = h * h - q;

    if (disc >= 0.0) {
        double sq = sqrt(disc);
        double r1 = (h >= 0.0) ? h + sq : h - sq; /* the larger modulus */
        re[0] = r1;
        re[1] = (r1 != 0.0) ? q / r1 : 0.0;
        im[0] = im[1] = 0.0;
    } else {
        re[0] = re[1] = h;
        im[0] = sqrt(-disc);
        im[1] = -im[0];
    }
}

/* Seeds factor 1 from dgeev's sorted eigenvalues (weave pair first). */
static void fast_seed(fast_track *t, double v, const double re[4],
                      const double im[4])
{
    int pair = ((im[0] == 0.0) && (im[1] == 0.0)) ||
               ((re[0] == re[1]) && (im[0] == -im[1]));

    if (!pair) {
        t->n = 0;
        return;
    }
    t->p = -(re[0] + re[1]);
    t->q = re[0] * re[1] - im[0] * im[1];
    t->v = v;
    t->n = 1;
}

static int fast_dgeev(fast_track *t, bike_eig_ws *ws, const bike_model *m,
                      double v, double re[4], double im[4], int update)
{
    double A[16];
    int st;

    bike_model_A(m, v, A);
    st = bike_eig_values(ws, A, re, im);
    if ((st == BIKE_OK) && update) {
        t->nfallback++;
        fast_seed(t, v, re, im);
    }
    return st;
}

/* Eigenvalues at speed v, sorted as bike_eig_sort.  With update, v
 * becomes the newest history point of t. */
static int fast_roots(fast_track *t, bike_eig_ws *ws, const bike_model *m,
                      double v, double re[4], double im[4], int update)
{
    const double *P = t->P;
    double u = v * v, inv, b3, b2, b1, b0, p, q, e1 = 0.0, e0 = 0.0, sc;
    double r1[2], i1[2], r2[2], i2[2];
    int it, done = 0;
    size_t i, j;

    if ((t->n == 0) || !(P[0] > 0.0)) {
        return fast_dgeev(t, ws, m, v, re, im, update);
    }
    inv = 1.0 / P[0];
    b3 = v * P[1] * inv;
    b2 = (P[2] + P[3] * u) * inv;
    b1 = v * (P[4] + P[5] * u) * inv;
    b0 = (P[6] + (P[7] + P[8] * u) * u) * inv;
    p = t->p;
    q = t->q;
    if ((t->n == 2) && (t->v != t->vp)) {
        double f = (v - t->v) / (t->v - t->vp);
        p += f * (t->p - t->pp);
        q += f * (t->q - t->qp);
    }
    for (it = 0; it < FAST_MAXIT; it++) {
        double R, T, Rp, Rq, Tp, Tq, det, dp, dq, sc2;
        e1 = b3 - p;
        e0 = b2 - q - p * e1;
        R = b1 - q * e1 - p * e0;
        T = b0 - q * e0;
        Rp = q - e0 - p * (p - e1);
        Rq = p - e1;
        Tp = -q * (p - e1);
        Tq = q - e0;
        det = Rp * Tq - Rq * Tp;
        if (!(det != 0.0) || !isfinite(det)) {
            break;
        }
        dp = -(R * Tq - Rq * T) / det;
        dq = -(Rp * T - Tp * R) / det;
        p += dp;
        q += dq;
        /* sc2 ~ (size of the roots)^2.  Newton's error after a step of
         * relative size FAST_STEP is ~ FAST_STEP^2 (quadratic
         * convergence; FAST_SEP bounds the constant), i.e. rounding. */
        sc2 = p * p + e1 * e1 + fabs(q) + fabs(e0);
        if ((dp * dp <= FAST_STEP * FAST_STEP * sc2) &&
            (dq * dq <= FAST_STEP * FAST_STEP * sc2 * sc2)) {
            done = 1;
            break;
        }
    }
    if (!done || !isfinite(p) || !isfinite(q)) {
        return fast_dgeev(t, ws, m, v, re, im, update);
    }
    e1 = b3 - p;
    e0 = b2 - q - p * e1;
    quad_roots(p, q, r1, i1);
    quad_roots(e1, e0, r2, i2);
    sc = p * p + e1 * e1 + fabs(q) + fabs(e0);
    for (i = 0; i < 2; i++) {
        for (j = 0; j < 2; j++) {
            double dr = r1[i] - r2[j], di = i1[i] - i2[j];
            if (dr * dr + di * di < FAST_SEP * FAST_SEP * sc) {
                return fast_dgeev(t, ws, m, v, re, im, update);
            }
        }
    }
    re[0] = r1[0];
    re[1] = r1[1];
    re[2] = r2[0];
    re[3] = r2[1];
    im[0] = i1[0];
    im[1] = i1[1];
    im[2] = i2[0];
    im[3] = i2[1];
    bike_eig_sort(re, im, NULL);
    if (update) {
        t->pp = t->p;
        t->qp = t->q;
        t->vp = t->v;
        t->p = p;
        t->q = q;
        t->v = v;
        t->n = 2;
    }
    return BIKE_OK;
}

static double max4(const double re[4])
{
    double r = re[0];
    size_t j;

    for (j = 1; j < 4; j++) {
        if (re[j] > r) {
            r = re[j];
        }
    }
    return r;
}

static void store_modes(const double *re, const double *im, bike_mode *mode)
{
    double r[4], s[4];

    memcpy(r, re, sizeof(r));
    memcpy(s, im, sizeof(s));
    bike_eig_sort(r, s, mode);
}

int bike_eig_sweep_dgeev(bike_eig_ws *ws, const bike_model *m,
                         const double *v, size_t n, double *re, double *im,
                         bike_mode *mode)
{
    size_t i;

    for (i = 0; i < n; i++) {
        double A[16];
        int st;
        bike_model_A(m, v[i], A);
        st = bike_eig_values(ws, A, re + 4 * i, im + 4 * i);
        if (st != BIKE_OK) {
            return st;
        }
        if (mode != NULL) {
            store_modes(re + 4 * i, im + 4 * i, mode + 4 * i);
        }
    }
    return BIKE_OK;
}

int bike_eig_sweep_fast(bike_eig_ws *ws, const bike_model *m,
                        const double *v, size_t n, double *re, double *im,
                        bike_mode *mode, size_t *nfallback)
{
    fast_track t;
    size_t i;

    fast_init(&t, m);
    for (i = 0; i < n; i++) {
        int st = fast_roots(&t, ws, m, v[i], re + 4 * i, im + 4 * i, 1);
        if (st != BIKE_OK) {
            return st;
        }
        if (mode != NULL) {
            store_modes(re + 4 * i, im + 4 * i, mode + 4 * i);
        }
    }
    if (nfallback != NULL) {
        *nfallback = t.nfallback;
    }
    return BIKE_OK;
}

int bike_eig_sweep(bike_eig_ws *ws, const bike_model *m, const double *v,
                   size_t n, double *re, double *im, bike_mode *mode)
{
    return bike_eig_sweep_fast(ws, m, v, n, re, im, mode, NULL);
}

/* Largest real part at v, by the fast path (a copy of t, warm start from
 * its history) or by dgeev. */
static int sweep_max_real(const fast_track *t, bike_eig_ws *ws,
                          const bike_model *m, double v, int use_dgeev,
                          double *maxre, bike_bound *kind)
{
    double re[4], im[4];
    fast_track c = *t;
    int st;

    if (use_dgeev) {
        double A[16];
        bike_model_A(m, v, A);
        st = bike_eig_values(ws, A, re, im);
    } else {
        st = fast_roots(&c, ws, m, v, re, im, 0);
    }
    if (st != BIKE_OK) {
        return st;
    }
    *maxre = max4(re);
    if (kind != NULL) {
        size_t j, best = 0;
        for (j = 1; j < 4; j++) {
            if (re[j] > re[best]) {
                best = j;
            }
        }
        *kind = (im[best] != 0.0) ? BIKE_BOUND_WEAVE : BIKE_BOUND_CAPSIZE;
    }
    return BIKE_OK;
}

/* Bisects the sign change of max Re between lo (stable iff stable_lo) and
 * hi; t holds the warm start at lo. */
static int refine(const fast_track *t, bike_eig_ws *ws, const bike_model *m,
                  double lo, double hi, int stable_lo, int use_dgeev,
                  double vtol, double *root, bike_bound *kind)
{
    while (hi - lo > vtol) {
        double mid = 0.5 * (lo + hi), mr;
        int st;
        if ((mid <= lo) || (mid >= hi)) {
            break;
        }
        st = sweep_max_real(t, ws, m, mid, use_dgeev, &mr, NULL);
        if (st != BIKE_OK) {
            return st;
        }
        if ((mr < 0.0) == stable_lo) {
            lo = mid;
        } else {
            hi = mid;
        }
    }
    *root = 0.5 * (lo + hi);
    {
        double mr;
        return sweep_max_real(t, ws, m, *root, use_dgeev, &mr, kind);
    }
}

/* Narrow intervals.  A stable interval narrower than the grid spacing has
 * unstable grid points on both sides, so no sign change of max Re shows
 * it; likewise a narrow unstable gap.  It shows as a grid point where max
 * Re has a discrete local minimum above zero (maximum below zero) and is
 * small compared with its differences to the neighbours: a parabola or a
 * V (the kink where the largest root changes) through the three points
 * can then reach zero.  For each such point the extremum of max Re in the
 * two cells around it is located by golden-section search (Kiefer 1953),
 * which stops as soon as it finds the other sign; the two sign changes
 * around that speed are then bisected as usual.  EXT_NEAR is the "small":
 * a parabola's minimum lies at most (differences)/4 below its lowest
 * sample and a V's at most one difference, so 16 leaves a wide margin
 * while flat stretches of max Re (differences at rounding level) are not
 * searched. */
static const double EXT_NEAR = 16.0;
static const double GOLDEN = 0.38196601125010515; /* (3 - sqrt 5) / 2 */

typedef struct sweep_state {
    bike_stable_set *set;
    bike_err *err;
    double lo;          /* start of the open stable interval */
    bike_bound lk;
    int in;             /* inside a stable interval */
} sweep_state;

/* A crossing at speed root: becomes stable (stable = 1) or unstable. */
static int sweep_cross(sweep_state *S, double root, bike_bound kind,
                       int stable)
{
    if (stable) {
        S->in = 1;
        S->lo = root;
        S->lk = kind;
        return BIKE_OK;
    }
    S->in = 0;
    return set_push(S->set, S->lo, S->lk, root, kind, S->err);
}

/* Golden-section search for the extremum of max Re over [a, b]: the
 * minimum when want_stable (stops at the first value < 0), else the
 * maximum (stops at the first value >= 0).  *found is set when a value
 * of the other sign turned up, at speed *vx. */
static int golden(const fast_track *t, bike_eig_ws *ws, const bike_model *m,
                  double a, double b, int want_stable, int use_dgeev,
                  double vtol, int *found, double *vx)
{
    double sgn = want_stable ? 1.0 : -1.0; /* minimise sgn * maxre */
    double x1 = a + GOLDEN * (b - a), x2 = b - GOLDEN * (b - a), f1, f2;
    int st;

    *found = 0;
    st = sweep_max_real(t, ws, m, x1, use_dgeev, &f1, NULL);
    if (st == BIKE_OK) {
        st = sweep_max_real(t, ws, m, x2, use_dgeev, &f2, NULL);
    }
    while (st == BIKE_OK) {
        if ((f1 < 0.0) == want_stable) {
            *found = 1;
            *vx = x1;
            return BIKE_OK;
        }
        if ((f2 < 0.0) == want_stable) {
            *found = 1;
            *vx = x2;
            return BIKE_OK;
        }
        if ((b - a <= vtol) || !((a < x1) && (x1 < x2) && (x2 < b))) {
            return BIKE_OK; /* converged, or down to adjacent doubles */
        }
        if (sgn * f1 < sgn * f2) {
            b = x2;
            x2 = x1;
            f2 = f1;
            x1 = a + GOLDEN * (b - a);
            st = sweep_max_real(t, ws, m, x1, use_dgeev, &f1, NULL);
        } else {
            a = x1;
            x1 = x2;
            f1 = f2;
            x2 = b - GOLDEN * (b - a);
            st = sweep_max_real(t, ws, m, x2, use_dgeev, &f2, NULL);
        }
    }
    return st;
}

/* Point i (speed v1, max Re f1) between neighbours (v0, f0) and (v2, f2)
 * of the same sign: looks for a narrow interval of the other sign in
 * [v0, v2] and records its two crossings. */
static int sweep_extremum(sweep_state *S, const fast_track *t,
                          bike_eig_ws *ws, const bike_model *m, double v0,
                          double f0, double f1, double v2, double f2,
                          const bike_sweep_opts *o)
{
    int unstable = !(f1 < 0.0), found, st;
    double vx, r1, r2;
    bike_bound k1, k2;

    if (unstable ? !((f1 < f0) && (f1 <= f2))
                 : !((f1 > f0) && (f1 >= f2))) {
        return BIKE_OK;
    }
    if (fabs(f1) > EXT_NEAR * (fabs(f0 - f1) + fabs(f2 - f1))) {
        return BIKE_OK;
    }
    st = golden(t, ws, m, v0, v2, unstable, o->use_dgeev, o->vtol, &found,
                &vx);
    if ((st != BIKE_OK) || !found) {
        return st;
    }
    st = refine(t, ws, m, v0, vx, !unstable, o->use_dgeev, o->vtol, &r1,
                &k1);
    if (st == BIKE_OK) {
        st = refine(t, ws, m, vx, v2, unstable, o->use_dgeev, o->vtol, &r2,
                    &k2);
    }
    if (st != BIKE_OK) {
        return bike_err_set(S->err, st, "LAPACK dgeev failed");
    }
    st = sweep_cross(S, r1, k1, unstable);
    if (st == BIKE_OK) {
        st = sweep_cross(S, r2, k2, !unstable);
    }
    return st;
}

int bike_eig_stable_sweep(bike_eig_ws *ws, const bike_model *m, double vmin,
                          double vmax, const bike_sweep_opts *opts,
                          bike_stable_set *set, bike_err *err)
{
    size_t n = opts->points, i;
    double vq[3] = {0.0, 0.0, 0.0}, fq[3] = {0.0, 0.0, 0.0};
    fast_track t, tq[3];
    sweep_state S;
    int st;

    set->n = 0;
    if (!(vmin >= 0.0) || !(vmax > vmin) || !isfinite(vmax) || (n < 2)) {
        return bike_err_set(err, BIKE_EINVAL,
                            "sweep needs 0 <= from < to (finite) and at "
                            "least 2 points");
    }
    S.set = set;
    S.err = err;
    S.lo = vmin;
    S.lk = BIKE_BOUND_RANGE;
    S.in = 0;
    fast_init(&t, m);
    tq[0] = tq[1] = tq[2] = t;
    /* vq, fq, tq hold the last three grid points (index 2 the newest);
     * tq[k] is the warm start for speeds after vq[k - 1]. */
    for (i = 0; i < n; i++) {
        double v = (i + 1 == n) ? vmax
                                : vmin + (vmax - vmin) * (double)i /
                                             (double)(n - 1);
        double mr, re[4], im[4];
        tq[0] = tq[1];
        tq[1] = tq[2];
        tq[2] = t;
        if (opts->use_dgeev) {
            st = sweep_max_real(&t, ws, m, v, 1, &mr, NULL);
        } else {
            st = fast_roots(&t, ws, m, v, re, im, 1);
            mr = max4(re);
        }
        if (st != BIKE_OK) {
            return bike_err_set(err, st, "LAPACK dgeev failed at %g m/s", v);
        }
        vq[0] = vq[1];
        fq[0] = fq[1];
        vq[1] = vq[2];
        fq[1] = fq[2];
        vq[2] = v;
        fq[2] = mr;
        if (i == 0) {
            S.in = (mr < 0.0);
            continue;
        }
        if ((mr < 0.0) != (fq[1] < 0.0)) {
            double root;
            bike_bound kind;
            st = refine(&tq[2], ws, m, vq[1], v, fq[1] < 0.0,
                        opts->use_dgeev, opts->vtol, &root, &kind);
            if (st != BIKE_OK) {
                return bike_err_set(err, st, "LAPACK dgeev failed");
            }
            st = sweep_cross(&S, root, kind, mr < 0.0);
        } else if ((i >= 2) && ((fq[0] < 0.0) == (mr < 0.0))) {
            st = sweep_extremum(&S, &tq[1], ws, m, vq[0], fq[0], fq[1], v,
                                mr, opts);
        }
        if (st != BIKE_OK) {
            return st;
        }
    }
    if (S.in) {
        st = set_push(set, S.lo, S.lk, vmax, BIKE_BOUND_RANGE, err);
        if (st != BIKE_OK) {
            return st;
        }
    }
    return BIKE_OK;
}

double bike_eig_lowest_stable(const bike_stable_set *set)
{
    return (set->n > 0) ? set->iv[0].lo : nan("");
}

double bike_eig_weave_speed(const bike_stable_set *set)
{
    size_t i;

    for (i = 0; i < set->n; i++) {
        if (set->iv[i].lo_kind == BIKE_BOUND_WEAVE) {
            return set->iv[i].lo;
        }
    }
    return nan("");
}

double bike_eig_capsize_speed(const bike_stable_set *set)
{
    size_t i;

    for (i = 0; i < set->n; i++) {
        if (set->iv[i].hi_kind == BIKE_BOUND_CAPSIZE) {
            return set->iv[i].hi;
        }
    }
    return nan("");
}

/* Discriminant of a4 s^4 + a3 s^3 + a2 s^2 + a1 s + a0, scaled so that
 * a4 = 1 (its sign is what matters: > 0 four real roots or two pairs,
 * < 0 two real roots and one pair). */
static double quartic_disc(const double c[5])
{
    double a = 1.0, b = c[3] / c[4], cc = c[2] / c[4], d = c[1] / c[4];
    double e = c[0] / c[4];

    return 256 * a * a * a * e * e * e - 192 * a * a * b * d * e * e -
           128 * a * a * cc * cc * e * e + 144 * a * a * cc * d * d * e -
           27 * a * a * d * d * d * d + 144 * a * b * b * cc * e * e -
           6 * a * b * b * d * d * e - 80 * a * b * cc * cc * d * e +
           18 * a * b * cc * d * d * d + 16 * a * cc * cc * cc * cc * e -
           4 * a * cc * cc * cc * d * d - 27 * b * b * b * b * e * e +
           18 * b * b * b * cc * d * e - 4 * b * b * b * d * d * d -
           4 * b * b * cc * cc * cc * e + b * b * cc * cc * d * d;
}

double bike_eig_weave_onset(const bike_model *m, double vmin, double vmax)
{
    static const size_t GRID = 2000;
    double c[5], vprev = vmin, dprev;
    size_t i;

    bike_model_charpoly(m, vmin, c);
    dprev = quartic_disc(c);
    for (i = 1; i <= GRID; i++) {
        double v = vmin + (vmax - vmin) * (double)i / (double)GRID, d;
        bike_model_charpoly(m, v, c);
        d = quartic_disc(c);
        if ((dprev > 0.0) && (d < 0.0)) {
            double lo = vprev, hi = v;
            while (1) {
                double mid = 0.5 * (lo + hi);
                if ((mid <= lo) || (mid >= hi)) {
                    break;
                }
                bike_model_charpoly(m, mid, c);
                if (quartic_disc(c) > 0.0) {
                    lo = mid;
                } else {
                    hi = mid;
                }
            }
            return 0.5 * (lo + hi);
        }
        dprev = d;
        vprev = v;
    }
    return nan("");
}
