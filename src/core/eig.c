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

#include "bike_mem.h"
#include "bike_numeric.h"

#include <cblas.h>
#include <float.h>
#include <lapacke.h>
#include <stdatomic.h>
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
    case BIKE_MODE_LEAN:
        return "lean";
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

/* LAPACK's error handler prints to stderr on an infinite or NaN entry
 * ("On entry to DGEBAL parameter number 3 had an illegal value") before
 * dgeev fails: such a matrix fails here, quietly. */
static int finite16(const double A[16])
{
    size_t i;

    for (i = 0; i < 16; i++) {
        if (!isfinite(A[i])) {
            return 0;
        }
    }
    return 1;
}

int bike_eig_values(bike_eig_ws *ws, const double A[16], double re[4],
                    double im[4])
{
    lapack_int info;

    if (!finite16(A)) {
        return BIKE_EFAIL;
    }
    memcpy(ws->a, A, sizeof(ws->a));
    info = LAPACKE_dgeev_work(LAPACK_ROW_MAJOR, 'N', 'N', 4, ws->a, 4, re,
                              im, NULL, 4, NULL, 4, ws->work, ws->lwork);
    if (info != 0) {
        return BIKE_EFAIL;
    }
    bike_eig_sort(re, im, NULL);
    return BIKE_OK;
}

void bike_eig_serial(void)
{
    openblas_set_num_threads(1);
}

/* OpenBLAS takes its work buffer (BIKE_EIG_BLAS_MEMORY) at the first
 * eigenvector computation of the process and keeps it; an allocation that
 * fails there is retried forever (OpenBLAS 0.3.21, blas_memory_alloc).  So
 * the space is checked before that first call. */
static atomic_int blas_buffer_taken;

int bike_eig_blas_headroom(void)
{
    if (!atomic_load(&blas_buffer_taken) &&
        !bike_mem_headroom(BIKE_EIG_BLAS_MEMORY)) {
        return BIKE_ENOMEM;
    }
    atomic_store(&blas_buffer_taken, 1);
    return BIKE_OK;
}

int bike_eig_vectors(bike_eig_ws *ws, const double A[16], double re[4],
                     double im[4], double vre[16], double vim[16])
{
    lapack_int info;
    double wr[4], wi[4];
    size_t j, k, r;
    int used[4] = {0, 0, 0, 0};

    if (!finite16(A)) {
        return BIKE_EFAIL;
    }
    if (!atomic_load(&blas_buffer_taken) &&
        !bike_mem_headroom(BIKE_EIG_BLAS_MEMORY)) {
        return BIKE_ENOMEM;
    }
    memcpy(ws->a, A, sizeof(ws->a));
    info = LAPACKE_dgeev_work(LAPACK_ROW_MAJOR, 'N', 'V', 4, ws->a, 4, wr,
                              wi, NULL, 4, ws->vr, 4, ws->work, ws->lwork);
    atomic_store(&blas_buffer_taken, 1);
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

/* The Routh-Hurwitz conditions (bike_numeric.h, in its order) divided by
 * the positive factors v and v^2: quadratics in u = v^2, q[k][0..2].  This
 * is bike_num_hurwitz4_poly worked out by hand for the benchmark's
 * structure (a3 = v P1, a1 = v r(u): D3 is v^2 times a quadratic in u); it
 * stays written out because every exact stable set, and with it the
 * search's results bit for bit, rests on this rounding.  RH_DEG: their
 * largest degree in u (D3's; bike_model.h gives the a_i's). */
#define DEG_U(i) BIKE_CHARPOLY_DEG_U(i)
#define RH_DEG                                                              \
    BIKE_NUM_HW_D3_DEG(DEG_U(0), DEG_U(1), DEG_U(2), DEG_U(3), DEG_U(4))
_Static_assert((RH_DEG >= DEG_U(0)) && (RH_DEG <= BIKE_NUM_HW_CDEG),
               "the conditions in u fit a bike_num_hurwitz_t of degree "
               "RH_DEG");

/* From the coefficients P of bike_model_charpoly_v. */
static void rh_conditions(const double P[BIKE_CHARPOLY_NCOEF],
                          bike_num_hurwitz_t *h)
{
    double p0, p1, r0, r1, s0, s1;
    double(*q)[BIKE_NUM_HW_CDEG + 1] = h->c;

    p0 = P[0];
    p1 = P[1];
    s0 = P[2];
    s1 = P[3];
    r0 = P[4];
    r1 = P[5];
    /* Every coefficient up to RH_DEG is set (no memset of the whole
     * struct: this runs once per candidate of a search). */
    h->deg = RH_DEG;
    q[BIKE_NUM_HW_A3][0] = p1;
    q[BIKE_NUM_HW_A3][1] = 0.0;
    q[BIKE_NUM_HW_A3][2] = 0.0;
    q[BIKE_NUM_HW_A2][0] = s0;
    q[BIKE_NUM_HW_A2][1] = s1;
    q[BIKE_NUM_HW_A2][2] = 0.0;
    q[BIKE_NUM_HW_A1][0] = r0;
    q[BIKE_NUM_HW_A1][1] = r1;
    q[BIKE_NUM_HW_A1][2] = 0.0;
    q[BIKE_NUM_HW_A0][0] = P[6];
    q[BIKE_NUM_HW_A0][1] = P[7];
    q[BIKE_NUM_HW_A0][2] = P[8];
    q[BIKE_NUM_HW_D3][0] = p1 * r0 * s0 - p0 * r0 * r0 - p1 * p1 * P[6];
    q[BIKE_NUM_HW_D3][1] =
        p1 * (r0 * s1 + r1 * s0) - 2.0 * p0 * r0 * r1 - p1 * p1 * P[7];
    q[BIKE_NUM_HW_D3][2] = p1 * r1 * s1 - p0 * r1 * r1 - p1 * p1 * P[8];
}

/* Side of a root of the quadratic c: c(u) > 0. */
static int quad_side(double u, void *ctx, int *side)
{
    *side = (bike_num_poly_eval(ctx, RH_DEG, u) > 0.0);
    return BIKE_OK;
}

/* Positive real roots of c0 + c1 u + c2 u^2, polished by bisection on
 * the sign of the polynomial to adjacent doubles.  Returns the count
 * (0..2). */
static size_t quad_pos_roots(const double c3[RH_DEG + 1], int polish,
                             double roots[2])
{
    static const bike_num_tol LAST_BIT = {0.0, 0.0, 0};
    double a = c3[2], b = c3[1], c = c3[0];
    double scale = fabs(a) + fabs(b) + fabs(c);
    double cand[2], im[2];
    size_t nc, n = 0, i;

    if (scale == 0.0) {
        return 0;
    }
    if (fabs(a) <= 1e-14 * scale) {
        a = 0.0; /* the linear root alone, if b is not negligible too */
        b = (fabs(b) > 1e-14 * scale) ? b : 0.0;
    }
    nc = bike_num_quad_roots(a, b, c, cand, im);
    for (i = 0; i < nc; i++) {
        double u = cand[i], lo, hi;
        int slo;
        if (!(u > 0.0) || !isfinite(u) || (im[i] != 0.0)) {
            continue;
        }
        if (!polish) {
            roots[n++] = u;
            continue;
        }
        /* Bracket the sign change around u and bisect to the last bit. */
        lo = u * (1.0 - 1e-9);
        hi = u * (1.0 + 1e-9);
        slo = (bike_num_poly_eval(c3, RH_DEG, lo) > 0.0);
        if (slo == (bike_num_poly_eval(c3, RH_DEG, hi) > 0.0)) {
            roots[n++] = u; /* a double root or a tangency: keep as is */
            continue;
        }
        (void)bike_num_bisect(quad_side, (void *)c3, slo, &lo, &hi,
                              &LAST_BIT);
        roots[n++] = bike_num_mid(lo, hi);
    }
    return n;
}

typedef struct breakpoint {
    double v;
    int cond;
} breakpoint;

/* Sorts n breakpoints by speed, ties by condition (an insertion sort:
 * at most 16 of them, and no call per comparison). */
static void sort_breaks(breakpoint *bp, size_t n)
{
    size_t i, j;

    for (i = 1; i < n; i++) {
        breakpoint t = bp[i];
        for (j = i; (j > 0) && ((bp[j - 1].v > t.v) ||
                                ((bp[j - 1].v == t.v) &&
                                 (bp[j - 1].cond > t.cond)));
             j--) {
            bp[j] = bp[j - 1];
        }
        bp[j] = t;
    }
}

static bike_bound cond_kind(int cond)
{
    switch (bike_num_hurwitz_crossing(cond)) {
    case BIKE_NUM_CROSS_HOPF:
        return BIKE_BOUND_WEAVE;
    case BIKE_NUM_CROSS_REAL:
        return BIKE_BOUND_CAPSIZE;
    default:
        return BIKE_BOUND_OTHER;
    }
}

/* The exact set's bound (bike_eig.h): the conditions' roots in u (a0 2,
 * a1 1, a2 1, a3 0, D3 2); pieces = roots + 1, every other one stable. */
#define EXACT_MAX_ROOTS                                                     \
    BIKE_NUM_HW_ROOTS(DEG_U(0), DEG_U(1), DEG_U(2), DEG_U(3), DEG_U(4))
_Static_assert(BIKE_EXACT_MAX_INTERVALS == (EXACT_MAX_ROOTS + 2) / 2,
               "the exact set's interval bound");
_Static_assert(BIKE_MAX_INTERVALS >= BIKE_EXACT_MAX_INTERVALS,
               "a bike_stable_set holds every exact set");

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

/* The margin set's search needs a superset of the stable set only
 * (Re < -sigma < 0 implies stability): the breakpoints from the closed
 * form unpolished, each interval widened by COVER_WIDEN relative, and a
 * piece narrower than that kept whatever its midpoint says. */
static const double COVER_WIDEN = 1e-6;

/* The exact stable set in [vmin, vmax] (bike_eig_stable_exact), or with
 * cover its superset above; P from bike_model_charpoly_v(m). */
static int stable_pieces(const bike_model *m,
                         const double P[BIKE_CHARPOLY_NCOEF], double vmin,
                         double vmax, int cover, bike_stable_set *set,
                         bike_err *err)
{
    bike_num_hurwitz_t q;
    breakpoint bp[2 * BIKE_NUM_HW_N + 2];
    size_t nb = 0, i, k;

    set->n = 0;
    if (!(vmin >= 0.0) || !(vmax > vmin) || isnan(vmax)) {
        return bike_err_set(err, BIKE_EINVAL,
                            "speed range must satisfy 0 <= from < to");
    }
    rh_conditions(P, &q);
    if (!(m->M[0] * m->M[3] - m->M[1] * m->M[2] > 0.0)) {
        return bike_err_set(err, BIKE_EINVAL, "mass matrix not definite");
    }
    bp[nb].v = vmin;
    bp[nb++].cond = -1;
    for (i = 0; i < BIKE_NUM_HW_N; i++) {
        double r[2];
        size_t nr = quad_pos_roots(q.c[i], !cover, r);
        for (k = 0; k < nr; k++) {
            double v = sqrt(r[k]);
            if ((v > vmin) && (v < vmax)) {
                bp[nb].v = v;
                bp[nb++].cond = (int)i;
            }
        }
    }
    sort_breaks(bp + 1, nb - 1);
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
        if (!bike_num_hurwitz_poly_positive(&q, mid * mid) &&
            !(cover && isfinite(b) && (b - a <= COVER_WIDEN * b))) {
            continue;
        }
        lk = (bp[i].cond < 0) ? BIKE_BOUND_RANGE : cond_kind(bp[i].cond);
        if (bp[i + 1].cond >= 0) {
            hk = cond_kind(bp[i + 1].cond);
        } else {
            hk = isinf(b) ? BIKE_BOUND_INF : BIKE_BOUND_RANGE;
        }
        if (cover) {
            /* widened, and merged with the one before when they meet */
            if (bp[i].cond >= 0) {
                a = fmax(vmin, a * (1.0 - COVER_WIDEN));
            }
            if (bp[i + 1].cond >= 0) {
                b = fmin(vmax, b * (1.0 + COVER_WIDEN));
            }
            if ((set->n > 0) && (set->iv[set->n - 1].hi >= a)) {
                set->iv[set->n - 1].hi = b;
                set->iv[set->n - 1].hi_kind = hk;
                continue;
            }
        }
        st = set_push(set, a, lk, b, hk, err);
        if (st != BIKE_OK) {
            return st;
        }
    }
    return BIKE_OK;
}

int bike_eig_stable_exact(const bike_model *m, double vmin, double vmax,
                          bike_stable_set *set, bike_err *err)
{
    double P[BIKE_CHARPOLY_NCOEF];

    bike_model_charpoly_v(m, P);
    return stable_pieces(m, P, vmin, vmax, 0, set, err);
}

/* ---- exact margin set --------------------------------------------------
 *
 * Every root of p(s) has Re s < -sigma iff every root of p(z - sigma) has
 * Re z < 0.  The shifted coefficients are polynomials in v again, but the
 * shift mixes the odd a3 = v P1, a1 = v (P4 + P5 v^2) with the even ones,
 * so they are written in v (not u = v^2): degrees 4, 3, 2, 1, 0 for b0
 * .. b4 and 6 for D3.  A margin set lies inside the plain stable set (Re
 * < -sigma < 0), so each condition's roots are sought only inside the
 * plain intervals (bike_num_poly_roots), and each piece between roots is
 * tested at its midpoint.  The roots of b1 are not needed: with b4 > 0,
 * the conditions b0, b2 > 0 and Delta_1 = b3, Delta_3 = D3 > 0 are
 * already sufficient (the Lienard-Chipart criterion, Gantmacher 1959,
 * Vol. 2, Ch. XV, Sec. 13), so b1 > 0 wherever they hold
 * and a root of b1 never ends a piece where they do. */

#define DEG_V(i) BIKE_CHARPOLY_DEG_V(i)
/* D3's degree in v (6). */
#define MARGIN_D3_DEG                                                       \
    BIKE_NUM_HW_D3_DEG(DEG_V(0), DEG_V(1), DEG_V(2), DEG_V(3), DEG_V(4))

/* out = p q for the fixed degrees dp, dq (ascending coefficients, summed
 * p-major from 0 as bike_num_hurwitz4_poly's products are: the same
 * rounding).  Inline and unrolled: called with constant degrees. */
static inline void mul_fixed(const double *p, size_t dp, const double *q,
                             size_t dq, double *out)
{
    size_t i, j;

#pragma GCC unroll 16
    for (i = 0; i <= dp + dq; i++) {
        out[i] = 0.0;
    }
#pragma GCC unroll 16
    for (i = 0; i <= dp; i++) {
#pragma GCC unroll 16
        for (j = 0; j <= dq; j++) {
            out[i + j] += p[i] * q[j];
        }
    }
}

/* b0's degree in v: the benchmark's K2 has a zero first column, so P8 =
 * det K2 = 0 and a0 has degree 2; b0 = a0 - sigma a1 + ... has degree 3
 * (its v^3 term -sigma P5). */
#define MARGIN_B0_DEG (DEG_V(0) - 1)

/* bike_num_hurwitz4_poly(q, h) for the quartic of p(z - sigma) when b1 ..
 * b4 have their full degrees DEG_V(i) in v and b0 MARGIN_B0_DEG (no exact
 * zero at their tops, which bike_num_hurwitz4_poly would leave out of its
 * products): the same products in the same order at constant degrees, so
 * the same bits (test_eig compares the bytes). */
static void margin_hurwitz_full(const bike_num_quartic_t *q,
                                bike_num_hurwitz_t *h)
{
    enum { D0 = MARGIN_B0_DEG };
    double t2[2 * DEG_V(1) + 1], w[BIKE_NUM_HW_CDEG + 1];
    double *d3 = h->c[BIKE_NUM_HW_D3];
    size_t i, j, n;

    memset(h, 0, sizeof(*h));
    for (j = 0; j <= D0; j++) {
        h->c[0][j] = q->a[0][j];
    }
    for (i = 1; i < 4; i++) {
        for (j = 0; j <= (size_t)DEG_V(i); j++) {
            h->c[i][j] = q->a[i][j];
        }
    }
    mul_fixed(q->a[1], DEG_V(1), q->a[2], DEG_V(2), t2);
    mul_fixed(t2, DEG_V(1) + DEG_V(2), q->a[3], DEG_V(3), d3);
    mul_fixed(q->a[1], DEG_V(1), q->a[1], DEG_V(1), t2);
    mul_fixed(q->a[4], DEG_V(4), t2, 2 * DEG_V(1), w);
    for (j = 0; j <= DEG_V(4) + 2 * DEG_V(1); j++) {
        d3[j] -= w[j];
    }
    mul_fixed(q->a[3], DEG_V(3), q->a[3], DEG_V(3), t2);
    mul_fixed(t2, 2 * DEG_V(3), q->a[0], D0, w);
    for (j = 0; j <= 2 * DEG_V(3) + D0; j++) {
        d3[j] -= w[j];
    }
    n = MARGIN_D3_DEG;
    while ((n > 0) && (d3[n] == 0.0)) {
        n--;
    }
    h->deg = (n > DEG_V(1)) ? n : DEG_V(1); /* b1's degree, the largest */
}

/* The margin conditions from the coefficients P of
 * bike_model_charpoly_v. */
static void margin_conditions(const double P[BIKE_CHARPOLY_NCOEF],
                              double sigma, bike_num_hurwitz_t *h)
{
    double s2 = sigma * sigma, s3 = s2 * sigma;
    bike_num_quartic_t q;

    /* p(z - sigma) written out: b_k = sum_j a_j C(j, k) (-sigma)^(j - k)
     * with a4 = P0, a3 = P1 v, a2 = P2 + P3 v^2, a1 = P4 v + P5 v^3, a0 =
     * P6 + P7 v^2 + P8 v^4 (the generic bike_num_quartic_shift does the
     * same over every power of v, most of them zero: test_eig compares). */
    memset(&q, 0, sizeof(q));
    q.deg = BIKE_CHARPOLY_DEG_V(0);
    q.a[4][0] = P[0];
    q.a[3][0] = -4.0 * sigma * P[0];
    q.a[3][1] = P[1];
    q.a[2][0] = 6.0 * s2 * P[0] + P[2];
    q.a[2][1] = -3.0 * sigma * P[1];
    q.a[2][2] = P[3];
    q.a[1][0] = -4.0 * s3 * P[0] - 2.0 * sigma * P[2];
    q.a[1][1] = 3.0 * s2 * P[1] + P[4];
    q.a[1][2] = -2.0 * sigma * P[3];
    q.a[1][3] = P[5];
    q.a[0][0] = s2 * s2 * P[0] + s2 * P[2] + P[6];
    q.a[0][1] = -s3 * P[1] - sigma * P[4];
    q.a[0][2] = s2 * P[3] + P[7];
    q.a[0][3] = -sigma * P[5];
    q.a[0][4] = P[8];
    if ((P[0] != 0.0) && (P[1] != 0.0) && (P[3] != 0.0) && (P[5] != 0.0) &&
        (q.a[0][MARGIN_B0_DEG] != 0.0) && (q.a[0][DEG_V(0)] == 0.0)) {
        margin_hurwitz_full(&q, h);
    } else {
        bike_num_hurwitz4_poly(&q, h);
    }
}

void bike_eig_margin_conditions(const bike_model *m, double sigma,
                                bike_num_hurwitz_t *h)
{
    double P[BIKE_CHARPOLY_NCOEF];

    bike_model_charpoly_v(m, P);
    margin_conditions(P, sigma, h);
}

/* The bound: b0, b2, b3 and D3 have at most 4 + 2 + 1 + 6 = 13 roots in
 * all (b_i has the degree of a_i in v; b1's roots are never ends); a
 * plain interval with k of them holds at most (k + 2) / 2 margin
 * intervals, so at most (16 + 2 BIKE_EXACT_MAX_INTERVALS) / 2 in all. */
#define MARGIN_MAX_ROOTS                                                    \
    (BIKE_NUM_HW_ROOTS(DEG_V(0), DEG_V(1), DEG_V(2), DEG_V(3), DEG_V(4)) -  \
     DEG_V(1))
_Static_assert(BIKE_MAX_INTERVALS >=
                   (MARGIN_MAX_ROOTS + 2 * BIKE_EXACT_MAX_INTERVALS) / 2,
               "a bike_stable_set holds every exact margin set");

/* The margin set's pieces inside one plain interval iv. */
static int margin_interval(const bike_num_hurwitz_t *h,
                           const bike_interval *iv, bike_stable_set *set,
                           bike_err *err)
{
    breakpoint bp[MARGIN_MAX_ROOTS + 2];
    size_t nb = 0, i, k;

    bp[nb].v = iv->lo;
    bp[nb++].cond = -1;
    for (i = 0; i < BIKE_NUM_HW_N; i++) {
        double r[BIKE_NUM_POLY_MAXDEG];
        size_t nr;
        if (i == BIKE_NUM_HW_A1) {
            continue; /* implied by the others: never an end */
        }
        /* The Bernstein sign changes settle most conditions at once:
         * none, or one root to polish (bike_num_poly_sign_changes). */
        switch (bike_num_poly_sign_changes(h->c[i], h->deg, iv->lo,
                                           iv->hi)) {
        case 0:
            nr = 0;
            break;
        case 1:
            r[0] = bike_num_poly_root_between(h->c[i], h->deg, iv->lo,
                                              iv->hi);
            nr = 1;
            break;
        default:
            nr = bike_num_poly_roots(h->c[i], h->deg, iv->lo, iv->hi, r);
            break;
        }
        for (k = 0; k < nr; k++) {
            if ((r[k] > iv->lo) && (r[k] < iv->hi) &&
                (nb < MARGIN_MAX_ROOTS + 1)) {
                bp[nb].v = r[k];
                bp[nb++].cond = (int)i;
            }
        }
    }
    sort_breaks(bp + 1, nb - 1);
    bp[nb].v = iv->hi;
    bp[nb++].cond = -1;
    for (i = 0; i + 1 < nb; i++) {
        double a = bp[i].v, b = bp[i + 1].v, mid;
        bike_bound lk, hk;
        int st;
        if (!(b > a)) {
            continue;
        }
        mid = isinf(b) ? ((a > 0.0) ? 2.0 * a + 1.0 : 1.0) : 0.5 * (a + b);
        if (!bike_num_hurwitz_poly_positive(h, mid)) {
            continue;
        }
        lk = (bp[i].cond < 0) ? iv->lo_kind : cond_kind(bp[i].cond);
        hk = (bp[i + 1].cond < 0) ? iv->hi_kind : cond_kind(bp[i + 1].cond);
        st = set_push(set, a, lk, b, hk, err);
        if (st != BIKE_OK) {
            return st;
        }
    }
    return BIKE_OK;
}

int bike_eig_stable_exact_margin(const bike_model *m, double sigma,
                                 double vmin, double vmax,
                                 bike_stable_set *set, bike_err *err)
{
    double P[BIKE_CHARPOLY_NCOEF];
    bike_stable_set plain;
    bike_num_hurwitz_t h;
    size_t i;
    int st;

    set->n = 0;
    if (!(sigma >= 0.0) || !isfinite(sigma)) {
        return bike_err_set(err, BIKE_EINVAL,
                            "margin set needs a finite sigma >= 0");
    }
    if (sigma == 0.0) {
        return bike_eig_stable_exact(m, vmin, vmax, set, err);
    }
    bike_model_charpoly_v(m, P);
    st = stable_pieces(m, P, vmin, vmax, 1, &plain, err);
    if ((st != BIKE_OK) || (plain.n == 0)) {
        return st;
    }
    margin_conditions(P, sigma, &h);
    for (i = 0; (st == BIKE_OK) && (i < plain.n); i++) {
        st = margin_interval(&h, &plain.iv[i], set, err);
    }
    return st;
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

/* The constant term e0 of the second factor s^2 + e1 s + e0, given the
 * first (p, q) and e1 = b3 - p.  Matching the s^2 coefficient gives
 * e0 = b2 - q - p e1, whose absolute rounding error is about
 * eps (|b2| + |q| + |p e1|); at high speed the three terms grow as v^2
 * while e0 (capsize times caster) stays of order one, so all its digits
 * cancel and the capsize root e0 / caster came out as a multiple of
 * ~1.8e-8 1/s near 1e8 m/s, flipping the sign of max Re at random.
 * Matching the s^0 coefficient, e0 = b0 / q, is accurate to a few
 * rounding errors relative to e0 whenever q is; that form is taken when
 * the first would lose more than two bits. */
static double fast_e0(double b2, double b0, double p, double q, double e1)
{
    double e0 = b2 - q - p * e1;
    double size = fabs(b2) + fabs(q) + fabs(p * e1);

    if ((q != 0.0) && (4.0 * fabs(e0) < size)) {
        return b0 / q;
    }
    return e0;
}

/* Whether root (ar, ai) comes before (br, bi) in bike_eig_sort's order:
 * complex before real, then the larger real part, then the larger
 * imaginary part (a total order, so every sort by it agrees). */
static int root_before(double ar, double ai, double br, double bi)
{
    int ca = (ai != 0.0), cb = (bi != 0.0);

    if (ca != cb) {
        return ca;
    }
    return (ar != br) ? (ar > br) : (ai > bi);
}

/* The roots of the two factors, (r1, i1) and (r2, i2), into re, im in
 * bike_eig_sort's order: each pair ordered, then merged (at most four
 * comparisons instead of the six of a general sort of four).  The fast
 * path's imaginary parts are +0.0 for real roots (bike_num_quad_roots
 * with a = 1 never underflows a complex pair's to zero), so equal keys
 * are equal roots and the result is bike_eig_sort's, bit for bit. */
static void merge_pairs(const double r1[2], const double i1[2],
                        const double r2[2], const double i2[2],
                        double re[4], double im[4])
{
    size_t a0 = root_before(r1[1], i1[1], r1[0], i1[0]) ? 1 : 0;
    size_t b0 = root_before(r2[1], i2[1], r2[0], i2[0]) ? 1 : 0;
    double ar[2] = {r1[a0], r1[1 - a0]}, ai[2] = {i1[a0], i1[1 - a0]};
    double br[2] = {r2[b0], r2[1 - b0]}, bi[2] = {i2[b0], i2[1 - b0]};
    size_t i = 0, j = 0, k;

    for (k = 0; k < 4; k++) {
        if ((j == 2) ||
            ((i < 2) && !root_before(br[j], bi[j], ar[i], ai[i]))) {
            re[k] = ar[i];
            im[k] = ai[i];
            i++;
        } else {
            re[k] = br[j];
            im[k] = bi[j];
            j++;
        }
    }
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
    e0 = fast_e0(b2, b0, p, q, e1);
    (void)bike_num_quad_roots(1.0, p, q, r1, i1);
    (void)bike_num_quad_roots(1.0, e1, e0, r2, i2);
    sc = p * p + e1 * e1 + fabs(q) + fabs(e0);
    for (i = 0; i < 2; i++) {
        for (j = 0; j < 2; j++) {
            double dr = r1[i] - r2[j], di = i1[i] - i2[j];
            if (dr * dr + di * di < FAST_SEP * FAST_SEP * sc) {
                return fast_dgeev(t, ws, m, v, re, im, update);
            }
        }
    }
    merge_pairs(r1, i1, r2, i2, re, im);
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

double bike_eig_sign_floor(const double re[4], const double im[4])
{
    double big = 0.0;
    size_t j;

    for (j = 0; j < 4; j++) {
        double r = hypot(re[j], im[j]);
        big = (r > big) ? r : big;
    }
    return BIKE_EIG_SIGN_ULPS * DBL_EPSILON * big;
}

/* A bound above bike_eig_sign_floor without its four hypot: |z| <= |re| +
 * |im| (doubled, against the rounding of either side).  When |max Re| is
 * above CONFIRM times the bound, the floor decides nothing: the sign of
 * max Re is beyond it, and no confirmation is needed. */
static double sign_floor_bound(const double re[4], const double im[4])
{
    double big = 0.0;
    size_t j;

    for (j = 0; j < 4; j++) {
        double r = fabs(re[j]) + fabs(im[j]);
        big = (r > big) ? r : big;
    }
    return 2.0 * BIKE_EIG_SIGN_ULPS * DBL_EPSILON * big;
}

/* The fast path is accurate to rounding when its warm start is close (a
 * fine grid), but not always from a far one: with a coarse grid at high
 * speed Newton may settle on a factor holding two nearly equal small
 * roots, whose real parts then carry errors beyond the sign floor (1.8
 * floors for the two-mass-skate at 1.8e8 m/s from a start at 10 m/s).
 * A grid point or golden-section probe whose max Re is within CONFIRM
 * floors of zero, where its sign decides something, is therefore done
 * again by dgeev (backward stable); elsewhere the sign is far from in
 * doubt.  At ordinary speeds this is a rare speed next to a crossing. */
static const double CONFIRM = 1024.0;

/* Eigenvalues of A(v) by dgeev. */
static int dgeev_at(bike_eig_ws *ws, const bike_model *m, double v,
                    double re[4], double im[4])
{
    double A[16];

    bike_model_A(m, v, A);
    return bike_eig_values(ws, A, re, im);
}

/* Largest real part at v, by the fast path (a copy of t, warm start from
 * its history) or by dgeev, and its sign floor (bike_eig_sign_floor;
 * NULL: not wanted, and no confirmation by dgeev either). */
static int sweep_max_real(const fast_track *t, bike_eig_ws *ws,
                          const bike_model *m, double v, int use_dgeev,
                          double *maxre, double *floor_, bike_bound *kind)
{
    double re[4], im[4];
    fast_track c = *t;
    int st;

    if (use_dgeev) {
        st = dgeev_at(ws, m, v, re, im);
    } else {
        st = fast_roots(&c, ws, m, v, re, im, 0);
        if ((st == BIKE_OK) && (floor_ != NULL) &&
            (fabs(max4(re)) <= CONFIRM * bike_eig_sign_floor(re, im))) {
            st = dgeev_at(ws, m, v, re, im);
        }
    }
    if (st != BIKE_OK) {
        return st;
    }
    *maxre = max4(re);
    if (floor_ != NULL) {
        *floor_ = bike_eig_sign_floor(re, im);
    }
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

/* What the sweep's bisection and golden-section search evaluate: max Re
 * at a speed, by the fast path from the warm start t or by dgeev. */
typedef struct sweep_probe {
    const fast_track *t;
    bike_eig_ws *ws;
    const bike_model *m;
    int use_dgeev;
    int want_stable; /* golden: the sign looked for */
} sweep_probe;

/* Bisection side: stable (max Re < 0) or not. */
static int probe_side(double v, void *ctx, int *side)
{
    const sweep_probe *p = ctx;
    double mr;
    int st = sweep_max_real(p->t, p->ws, p->m, v, p->use_dgeev, &mr, NULL,
                            NULL);

    *side = (mr < 0.0);
    return st;
}

/* Bisects the sign change of max Re between lo (stable iff stable_lo) and
 * hi; t holds the warm start at lo. */
static int refine(const fast_track *t, bike_eig_ws *ws, const bike_model *m,
                  double lo, double hi, int stable_lo, int use_dgeev,
                  double vtol, double *root, bike_bound *kind)
{
    sweep_probe p = {t, ws, m, use_dgeev, 0};
    bike_num_tol tol = {vtol, 0.0, 0};
    double mr;
    int st = bike_num_bisect(probe_side, &p, stable_lo, &lo, &hi, &tol);

    if (st != BIKE_OK) {
        return st;
    }
    *root = bike_num_mid(lo, hi);
    return sweep_max_real(t, ws, m, *root, use_dgeev, &mr, NULL, kind);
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

/* The sweep's intervals go to out one by one; the last one is held back
 * (pending) until the next one shows it does not continue there. */
typedef struct sweep_state {
    bike_interval_fn out;
    void *out_ctx;
    bike_err *err;
    double lo;          /* start of the open stable interval */
    bike_bound lk;
    int in;             /* inside a stable interval */
    int have_pending;
    bike_interval pending;
} sweep_state;

static int sweep_emit(sweep_state *S)
{
    int st;

    if (!S->have_pending) {
        return BIKE_OK;
    }
    S->have_pending = 0;
    st = S->out(S->out_ctx, &S->pending);
    if (st != BIKE_OK) {
        return bike_err_set(S->err, st, "stable set: %s",
                            bike_strerror(st));
    }
    return BIKE_OK;
}

/* [lo, hi] is stable: joins the pending interval when it starts where
 * that one ends (as the exact method's set_push does). */
static int sweep_push(sweep_state *S, double lo, bike_bound lk, double hi,
                      bike_bound hk)
{
    int st;

    if (S->have_pending && (S->pending.hi == lo)) {
        S->pending.hi = hi;
        S->pending.hi_kind = hk;
        return BIKE_OK;
    }
    st = sweep_emit(S);
    S->pending.lo = lo;
    S->pending.lo_kind = lk;
    S->pending.hi = hi;
    S->pending.hi_kind = hk;
    S->have_pending = 1;
    return st;
}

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
    return sweep_push(S, S->lo, S->lk, root, kind);
}

/* Golden-section objective: sgn max Re, minimised (the minimum when a
 * stable speed is wanted, else the maximum); a speed of the wanted sign
 * ends the search. */
static int probe_golden(double v, void *ctx, double *f)
{
    const sweep_probe *p = ctx;
    double mr, fl;
    int st = sweep_max_real(p->t, p->ws, p->m, v, p->use_dgeev, &mr, &fl,
                            NULL);

    if (st != BIKE_OK) {
        return st;
    }
    *f = p->want_stable ? mr : -mr;
    /* Only a sign above the floor counts as found. */
    return (*f < -fl) ? BIKE_NUM_FOUND : BIKE_OK;
}

/* Golden-section search over [a, b] for a speed where max Re has the sign
 * of want_stable; *found is set when one turned up, at speed *vx. */
static int golden(const fast_track *t, bike_eig_ws *ws, const bike_model *m,
                  double a, double b, int want_stable, int use_dgeev,
                  double vtol, int *found, double *vx)
{
    sweep_probe p = {t, ws, m, use_dgeev, want_stable};
    bike_num_tol tol = {vtol, 0.0, 0};
    double fbest = HUGE_VAL;
    int st;

    *vx = a;
    st = bike_num_golden(probe_golden, &p, a, b, &tol, vx, &fbest);
    *found = (st == BIKE_NUM_FOUND);
    return (st == BIKE_NUM_FOUND) ? BIKE_OK : st;
}

/* Point i (speed v1, max Re f1) between neighbours (v0, f0) and (v2, f2)
 * of the same sign: looks for a narrow interval of the other sign in
 * [v0, v2] and records its two crossings. */
static int sweep_extremum(sweep_state *S, const fast_track *t,
                          bike_eig_ws *ws, const bike_model *m, double v0,
                          double f0, double f1, int stable1, double v2,
                          double f2, const bike_sweep_opts *o)
{
    int unstable = !stable1, found, st;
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

int bike_eig_stable_sweep_grid(bike_eig_ws *ws, const bike_model *m,
                               double vmin, double vmax,
                               const bike_sweep_opts *opts,
                               bike_interval_fn out, void *out_ctx,
                               double *gre, double *gim, bike_err *err)
{
    size_t n = opts->points, i;
    double vq[3] = {0.0, 0.0, 0.0}, fq[3] = {0.0, 0.0, 0.0};
    int sq[3] = {0, 0, 0}; /* stable (1) or not at the last three points */
    fast_track t, ring[3];
    const fast_track *tq1 = &ring[0], *tq2 = &ring[0];
    size_t newest = 0;
    sweep_state S;
    int st;

    if (!(vmin >= 0.0) || !(vmax > vmin) || !isfinite(vmax) || (n < 2)) {
        return bike_err_set(err, BIKE_EINVAL,
                            "sweep needs 0 <= from < to (finite) and at "
                            "least 2 points");
    }
    memset(&S, 0, sizeof(S));
    S.out = out;
    S.out_ctx = out_ctx;
    S.err = err;
    S.lo = vmin;
    S.lk = BIKE_BOUND_RANGE;
    S.in = 0;
    fast_init(&t, m);
    ring[0] = ring[1] = ring[2] = t;
    /* vq, fq hold the last three grid points (index 2 the newest); tq2 is
     * the warm start for speeds after vq[1] (the state before the newest
     * point), tq1 for speeds after vq[0] (kept in a ring, not copied
     * along). */
    for (i = 0; i < n; i++) {
        double v = bike_num_grid(vmin, vmax, i, n);
        double mr, fl, re[4], im[4];
        int stable;
        newest = (newest + 1) % 3;
        ring[newest] = t;
        tq1 = tq2;
        tq2 = &ring[newest];
        st = opts->use_dgeev ? dgeev_at(ws, m, v, re, im)
                             : fast_roots(&t, ws, m, v, re, im, 1);
        if ((st == BIKE_OK) && (gre != NULL)) {
            memcpy(gre + 4 * i, re, sizeof(re));
            memcpy(gim + 4 * i, im, sizeof(im));
        }
        if (st == BIKE_OK) {
            mr = max4(re);
            fl = sign_floor_bound(re, im);
            if (fabs(mr) <= CONFIRM * fl) {
                /* Only here can the floor's value decide anything. */
                fl = bike_eig_sign_floor(re, im);
                if (!opts->use_dgeev && (fabs(mr) <= CONFIRM * fl)) {
                    st = dgeev_at(ws, m, v, re, im);
                    mr = max4(re);
                    fl = bike_eig_sign_floor(re, im);
                }
            }
        }
        if (st != BIKE_OK) {
            return bike_err_set(err, st, "LAPACK dgeev failed at %g m/s", v);
        }
        /* A sign below the floor is rounding: the point keeps the state
         * of the one before (the first point takes the sign as it is). */
        if (mr < -fl) {
            stable = 1;
        } else if (mr > fl) {
            stable = 0;
        } else {
            stable = (i == 0) ? (mr < 0.0) : sq[2];
        }
        vq[0] = vq[1];
        fq[0] = fq[1];
        sq[0] = sq[1];
        vq[1] = vq[2];
        fq[1] = fq[2];
        sq[1] = sq[2];
        vq[2] = v;
        fq[2] = mr;
        sq[2] = stable;
        if (i == 0) {
            S.in = stable;
            continue;
        }
        if (stable != sq[1]) {
            double root;
            bike_bound kind;
            st = refine(tq2, ws, m, vq[1], v, sq[1], opts->use_dgeev,
                        opts->vtol, &root, &kind);
            if (st != BIKE_OK) {
                return bike_err_set(err, st, "LAPACK dgeev failed");
            }
            st = sweep_cross(&S, root, kind, stable);
        } else if ((i >= 2) && (sq[0] == stable)) {
            st = sweep_extremum(&S, tq1, ws, m, vq[0], fq[0], fq[1],
                                sq[1], v, mr, opts);
        }
        if (st != BIKE_OK) {
            return st;
        }
    }
    if (S.in) {
        st = sweep_push(&S, S.lo, S.lk, vmax, BIKE_BOUND_RANGE);
        if (st != BIKE_OK) {
            return st;
        }
    }
    return sweep_emit(&S);
}

int bike_eig_stable_sweep_each(bike_eig_ws *ws, const bike_model *m,
                               double vmin, double vmax,
                               const bike_sweep_opts *opts,
                               bike_interval_fn out, void *out_ctx,
                               bike_err *err)
{
    return bike_eig_stable_sweep_grid(ws, m, vmin, vmax, opts, out, out_ctx,
                                      NULL, NULL, err);
}

/* ---- collecting a set ---------------------------------------------------- */

void bike_stable_list_free(bike_stable_list *l)
{
    if (l != NULL) {
        free(l->iv);
        l->iv = NULL;
        l->n = 0;
        l->cap = 0;
    }
}

int bike_stable_list_push(void *list, const bike_interval *iv)
{
    bike_stable_list *l = list;

    if (l->n == l->cap) {
        size_t cap = (l->cap > 0) ? 2 * l->cap : 8;
        bike_interval *p = realloc(l->iv, cap * sizeof(*p));
        if (p == NULL) {
            return BIKE_ENOMEM;
        }
        l->iv = p;
        l->cap = cap;
    }
    l->iv[l->n++] = *iv;
    return BIKE_OK;
}

/* Into a fixed set: more than it holds is an error, never a silent drop. */
typedef struct set_fill {
    bike_stable_set *set;
    size_t found;
} set_fill;

static int set_fill_push(void *ctx, const bike_interval *iv)
{
    set_fill *f = ctx;

    f->found++;
    if (f->set->n < BIKE_MAX_INTERVALS) {
        f->set->iv[f->set->n++] = *iv;
    }
    return BIKE_OK;
}

int bike_eig_stable_sweep_list(bike_eig_ws *ws, const bike_model *m,
                               double vmin, double vmax,
                               const bike_sweep_opts *opts,
                               bike_stable_list *list, bike_err *err)
{
    list->n = 0;
    return bike_eig_stable_sweep_each(ws, m, vmin, vmax, opts,
                                      bike_stable_list_push, list, err);
}

int bike_eig_stable_sweep(bike_eig_ws *ws, const bike_model *m, double vmin,
                          double vmax, const bike_sweep_opts *opts,
                          bike_stable_set *set, bike_err *err)
{
    set_fill f = {set, 0};
    int st;

    set->n = 0;
    st = bike_eig_stable_sweep_each(ws, m, vmin, vmax, opts, set_fill_push,
                                    &f, err);
    if ((st == BIKE_OK) && (f.found > BIKE_MAX_INTERVALS)) {
        st = bike_err_set(err, BIKE_EFAIL,
                          "the sweep found %zu stable intervals, more than "
                          "a bike_stable_set holds (%d): use "
                          "bike_eig_stable_sweep_list",
                          f.found, BIKE_MAX_INTERVALS);
    }
    return st;
}

/* ---- the sigma margin set ------------------------------------------------ */

typedef struct margin_probe {
    bike_eig_ws *ws;
    const bike_model *m;
    double sigma;
} margin_probe;

/* max Re + sigma at v into *g. */
static int margin_g(const margin_probe *p, double v, double *g)
{
    if (bike_eig_max_real(p->ws, p->m, v, g) != BIKE_OK) {
        return BIKE_EFAIL;
    }
    *g += p->sigma;
    return BIKE_OK;
}

static int margin_side(double v, void *ctx, int *side)
{
    double g = 0.0;
    int st = margin_g(ctx, v, &g);

    *side = (g <= 0.0);
    return st;
}

static int margin_emit(bike_interval_fn out, void *out_ctx,
                       const bike_interval *iv, bike_err *err)
{
    int st = out(out_ctx, iv);

    return (st == BIKE_OK) ? BIKE_OK
                           : bike_err_set(err, st, "margin set: %s",
                                          bike_strerror(st));
}

int bike_eig_stable_margin_each(bike_eig_ws *ws, const bike_model *m,
                                double sigma, double vmax, size_t points,
                                double vtol, bike_interval_fn out,
                                void *out_ctx, bike_err *err)
{
    margin_probe p = {ws, m, sigma};
    bike_num_tol tol = {vtol, 0.0, 0};
    bike_interval iv = {0.0, 0.0, BIKE_BOUND_RANGE, BIKE_BOUND_RANGE};
    double vprev = 0.0, gprev = 0.0;
    size_t i;
    int open = 0, st;

    if (!(sigma >= 0.0) || !(vmax > 0.0) || !isfinite(vmax) ||
        (points < 2) || !(vtol > 0.0)) {
        return bike_err_set(err, BIKE_EINVAL,
                            "margin set needs sigma >= 0, 0 < vmax "
                            "(finite), at least 2 points and vtol > 0");
    }
    for (i = 0; i < points; i++) {
        double v = bike_num_grid(0.0, vmax, i, points), g;
        if (margin_g(&p, v, &g) != BIKE_OK) {
            return bike_err_set(err, BIKE_EFAIL,
                                "LAPACK dgeev failed at %g m/s", v);
        }
        if (i == 0) {
            if (g <= 0.0) {
                open = 1;
                iv.lo = 0.0;
                iv.lo_kind = BIKE_BOUND_RANGE;
            }
        } else if ((g <= 0.0) != (gprev <= 0.0)) {
            double a = vprev, b = v;
            st = bike_num_bisect(margin_side, &p, gprev <= 0.0, &a, &b,
                                 &tol);
            if (st != BIKE_OK) {
                return bike_err_set(err, st, "LAPACK dgeev failed");
            }
            if (g <= 0.0) {
                open = 1;
                iv.lo = b; /* the ends are on the stable side */
                iv.lo_kind = BIKE_BOUND_OTHER;
            } else {
                open = 0;
                iv.hi = a;
                iv.hi_kind = BIKE_BOUND_OTHER;
                st = margin_emit(out, out_ctx, &iv, err);
                if (st != BIKE_OK) {
                    return st;
                }
            }
        }
        if ((i + 1 == points) && open) {
            iv.hi = vmax;
            iv.hi_kind = BIKE_BOUND_RANGE;
            st = margin_emit(out, out_ctx, &iv, err);
            if (st != BIKE_OK) {
                return st;
            }
        }
        vprev = v;
        gprev = g;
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

/* Side of the weave onset: the discriminant > 0 (four real roots). */
static int disc_side(double v, void *ctx, int *side)
{
    double c[5];

    bike_model_charpoly(ctx, v, c);
    *side = (quartic_disc(c) > 0.0);
    return BIKE_OK;
}

double bike_eig_weave_onset(const bike_model *m, double vmin, double vmax)
{
    static const size_t GRID = 2000;
    static const bike_num_tol LAST_BIT = {0.0, 0.0, 0};
    double c[5], vprev = vmin, dprev;
    size_t i;

    bike_model_charpoly(m, vmin, c);
    dprev = quartic_disc(c);
    for (i = 1; i <= GRID; i++) {
        double v = bike_num_grid(vmin, vmax, i, GRID + 1), d;
        bike_model_charpoly(m, v, c);
        d = quartic_disc(c);
        if ((dprev > 0.0) && (d < 0.0)) {
            double lo = vprev, hi = v;
            (void)bike_num_bisect(disc_side, (void *)m, 1, &lo, &hi,
                                  &LAST_BIT);
            return bike_num_mid(lo, hi);
        }
        dprev = d;
        vprev = v;
    }
    return nan("");
}
