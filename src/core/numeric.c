/* numeric.c: the shared numeric tools of the core (see bike_numeric.h).
 *
 * Bisection and golden-section search are drivers over a callback, as
 * GSL's gsl_root_fsolver and gsl_min_fminimizer are: the caller owns the
 * function, its context and the meaning of a "side"; the driver owns the
 * iteration, the midpoint formula and the stopping rule, so that every
 * search of the code base stops the same way.
 *
 * The bisection driver (and Horner's rule) are inline in bike_numeric.h,
 * so that the exact stable set's root polishing costs no call per step.
 *
 * The rate measurement fits lines by Welford's one-pass updates of the
 * centred sums (Welford 1962, Technometrics 4:419-420), which do not lose
 * the slope to cancellation when t is large compared with its spread.
 */
#include "bike_numeric.h"

#include <float.h>
#include <math.h>
#include <string.h>

double bike_num_grid(double a, double b, size_t i, size_t n)
{
    if (i + 1 >= n) {
        return b;
    }
    return a + (b - a) * (double)i / (double)(n - 1);
}

/* The stopping width of a bracket [a, b]. */
static double width(const bike_num_tol *tol, double a, double b)
{
    double w = tol->atol;

    if (tol->rtol > 0.0) {
        w += tol->rtol * fmax(fabs(a), fabs(b));
    }
    return w;
}

static size_t max_iter(const bike_num_tol *tol)
{
    return (tol->max_iter > 0) ? tol->max_iter : BIKE_NUM_MAX_ITER;
}

/* ---- the roots of a quadratic ------------------------------------------- */

size_t bike_num_quad_roots(double a, double b, double c, double re[2],
                           double im[2])
{
    double disc;

    if (a == 0.0) {
        if (b == 0.0) {
            return 0;
        }
        re[0] = -c / b;
        im[0] = 0.0;
        return 1;
    }
    disc = b * b - 4.0 * a * c;
    if (disc >= 0.0) {
        double sq = sqrt(disc);
        double q = -0.5 * (b + ((b >= 0.0) ? sq : -sq));
        re[0] = q / a;
        re[1] = (q != 0.0) ? c / q : 0.0;
        im[0] = im[1] = 0.0;
    } else {
        re[0] = re[1] = -b / (2.0 * a);
        im[0] = sqrt(-disc) / (2.0 * fabs(a));
        im[1] = -im[0];
    }
    return 2;
}

/* ---- golden-section search ---------------------------------------------- */

/* f at x into *fx; the best point so far follows the lowest value. */
static int golden_eval(bike_num_fn f, void *ctx, double x, double *fx,
                       double *xbest, double *fbest)
{
    int st = f(x, ctx, fx);

    if (st == BIKE_NUM_FOUND) {
        *xbest = x;
        *fbest = *fx;
        return st;
    }
    if ((st == BIKE_OK) && (*fx < *fbest)) {
        *xbest = x;
        *fbest = *fx;
    }
    return st;
}

int bike_num_golden(bike_num_fn f, void *ctx, double a, double b,
                    const bike_num_tol *tol, double *xbest, double *fbest)
{
    static const double R = 0.61803398874989484820; /* (sqrt 5 - 1) / 2 */
    double c = b - R * (b - a), d = a + R * (b - a), fc = 0.0, fd = 0.0;
    size_t it, n = max_iter(tol);
    int st;

    st = golden_eval(f, ctx, c, &fc, xbest, fbest);
    if (st == BIKE_OK) {
        st = golden_eval(f, ctx, d, &fd, xbest, fbest);
    }
    for (it = 0; (st == BIKE_OK) && (it < n); it++) {
        double x;
        if (!(b - a > width(tol, a, b))) {
            break;
        }
        if (fc <= fd) {
            b = d;
            d = c;
            fd = fc;
            x = b - R * (b - a);
            if (!(x > a) || !(x < d)) {
                break;
            }
            c = x;
            st = golden_eval(f, ctx, c, &fc, xbest, fbest);
        } else {
            a = c;
            c = d;
            fc = fd;
            x = a + R * (b - a);
            if (!(x < b) || !(x > c)) {
                break;
            }
            d = x;
            st = golden_eval(f, ctx, d, &fd, xbest, fbest);
        }
    }
    return st;
}

/* ---- Routh-Hurwitz ------------------------------------------------------- */

bike_num_crossing bike_num_hurwitz_crossing(int cond)
{
    switch (cond) {
    case BIKE_NUM_HW_A0:
        return BIKE_NUM_CROSS_REAL;
    case BIKE_NUM_HW_D3:
        return BIKE_NUM_CROSS_HOPF;
    default:
        return BIKE_NUM_CROSS_OTHER;
    }
}

const char *bike_num_hurwitz_name(int cond)
{
    static const char *const NAMES[BIKE_NUM_HW_N] = {"a0", "a1", "a2", "a3",
                                                      "D3"};

    return ((cond >= 0) && (cond < BIKE_NUM_HW_N)) ? NAMES[cond] : "?";
}

/* The double instance of the template: bike_num_hurwitz4 and
 * bike_num_shift4 (sens.c has the dual-number one). */
#define TS double
#define TFN(name) hw_##name##_d
#define T_ADD(a, b) ((a) + (b))
#define T_SUB(a, b) ((a) - (b))
#define T_MUL(a, b) ((a) * (b))
#include "hurwitz_tmpl.h"

_Static_assert(BIKE_NUM_HW_N == 5 && BIKE_NUM_HW_D3 == 4,
               "hurwitz_tmpl.h writes the conditions in this order");

void bike_num_hurwitz4(const double a[5], double c[BIKE_NUM_HW_N])
{
    hw_hurwitz4_d(a, c);
}

void bike_num_shift4(double a[5], double t)
{
    hw_shift4_d(a, t);
}

void bike_num_quartic_shift(bike_num_quartic_t *q, double t)
{
    size_t j, deg = (q->deg < BIKE_NUM_HW_MAXDEG) ? q->deg
                                                  : BIKE_NUM_HW_MAXDEG;

    for (j = 0; j <= deg; j++) {
        double col[5] = {q->a[0][j], q->a[1][j], q->a[2][j], q->a[3][j],
                         q->a[4][j]};
        hw_shift4_d(col, t);
        q->a[0][j] = col[0];
        q->a[1][j] = col[1];
        q->a[2][j] = col[2];
        q->a[3][j] = col[3];
        q->a[4][j] = col[4];
    }
}

int bike_num_hurwitz4_stable(const double a[5])
{
    double c[BIKE_NUM_HW_N];
    int k;

    if (!(a[4] > 0.0)) {
        return 0;
    }
    bike_num_hurwitz4(a, c);
    for (k = 0; k < BIKE_NUM_HW_N; k++) {
        if (!(c[k] > 0.0)) {
            return 0;
        }
    }
    return 1;
}

/* out = p q (ascending coefficients), accumulated p-major. */
static void poly_mul(const double *p, size_t dp, const double *q, size_t dq,
                     double *out)
{
    size_t i, j;

    for (i = 0; i <= dp + dq; i++) {
        out[i] = 0.0;
    }
    for (i = 0; i <= dp; i++) {
        for (j = 0; j <= dq; j++) {
            out[i + j] += p[i] * q[j];
        }
    }
}

/* The degree of a[0..deg] without the exact zeros at the top. */
static size_t true_deg(const double *a, size_t deg)
{
    while ((deg > 0) && (a[deg] == 0.0)) {
        deg--;
    }
    return deg;
}

void bike_num_hurwitz4_poly(const bike_num_quartic_t *q,
                            bike_num_hurwitz_t *h)
{
    double t2[2 * BIKE_NUM_HW_MAXDEG + 1], w[BIKE_NUM_HW_CDEG + 1];
    double *d3 = h->c[BIKE_NUM_HW_D3];
    size_t i, j, d[5], deg = q->deg, top = 0, n;

    if (deg > BIKE_NUM_HW_MAXDEG) {
        deg = BIKE_NUM_HW_MAXDEG;
    }
    memset(h, 0, sizeof(*h));
    /* Products of the coefficients at their true degrees (the terms they
     * leave out are exact zeros). */
    for (i = 0; i < 5; i++) {
        d[i] = true_deg(q->a[i], deg);
    }
    for (i = 0; i < 4; i++) {
        for (j = 0; j <= d[i]; j++) {
            h->c[i][j] = q->a[i][j];
        }
        top = (d[i] > top) ? d[i] : top;
    }
    poly_mul(q->a[1], d[1], q->a[2], d[2], t2);
    poly_mul(t2, d[1] + d[2], q->a[3], d[3], d3);
    poly_mul(q->a[1], d[1], q->a[1], d[1], t2);
    n = d[4] + 2 * d[1];
    poly_mul(q->a[4], d[4], t2, 2 * d[1], w);
    for (j = 0; j <= n; j++) {
        d3[j] -= w[j];
    }
    poly_mul(q->a[3], d[3], q->a[3], d[3], t2);
    n = 2 * d[3] + d[0];
    poly_mul(t2, 2 * d[3], q->a[0], d[0], w);
    for (j = 0; j <= n; j++) {
        d3[j] -= w[j];
    }
    n = true_deg(d3, 3 * deg);
    h->deg = (n > top) ? n : top;
}

/* ---- rate and frequency -------------------------------------------------- */

/* Running least-squares line (Welford's centred updates). */
typedef struct lsq {
    size_t n;
    double mx, my, sxx, sxy;
} lsq;

static void lsq_add(lsq *s, double x, double y)
{
    double dx;

    s->n++;
    dx = x - s->mx;
    s->mx += dx / (double)s->n;
    s->my += (y - s->my) / (double)s->n;
    s->sxx += dx * (x - s->mx);
    s->sxy += dx * (y - s->my);
}

static double lsq_slope(const lsq *s)
{
    return ((s->n >= 2) && (s->sxx > 0.0)) ? s->sxy / s->sxx : nan("");
}

/* The vertex of the parabola through (t0, l0), (t1, l1), (t2, l2) when it
 * opens the way sgn says (-1: down, a maximum; +1: up, a minimum) and lies
 * in [t0, t2]; else (t1, l1).  Newton's divided differences: p(t) = l0 +
 * f01 (t - t0) + f012 (t - t0) (t - t1). */
static void vertex(double t0, double l0, double t1, double l1, double t2,
                   double l2, double sgn, double *tp, double *lp)
{
    double f01 = (l1 - l0) / (t1 - t0), f12 = (l2 - l1) / (t2 - t1);
    double f012 = (f12 - f01) / (t2 - t0), tv;

    *tp = t1;
    *lp = l1;
    if (!(sgn * f012 > 0.0)) {
        return;
    }
    tv = 0.5 * (t0 + t1) - f01 / (2.0 * f012);
    if (!(tv >= t0) || !(tv <= t2)) {
        return;
    }
    *tp = tv;
    *lp = l0 + f01 * (tv - t0) + f012 * (tv - t0) * (tv - t1);
}

/* Whether y changes sign in samples [i0, n) (zeros do not hide one). */
static int sign_change(const double *y, size_t stride, size_t i0, size_t n)
{
    int last = 0;
    size_t i;

    for (i = i0; i < n; i++) {
        double v = y[i * stride];
        int sg = (v > 0.0) - (v < 0.0);
        if ((sg != 0) && (last != 0) && (sg != last)) {
            return 1;
        }
        if (sg != 0) {
            last = sg;
        }
    }
    return 0;
}

/* The extrema of |y| in samples (i0, n - 1), refined, into two lines:
 * maxima (peaks) and minima above the floor (troughs of a ripple; at a
 * sign change |y| has its minima at zero, below any floor). */
typedef struct extrema {
    lsq max, min;
    double tfirst, tlast; /* first and last maximum */
} extrema;

static void find_extrema(const double *t, const double *y, size_t stride,
                         size_t i0, size_t n, double tiny, extrema *e)
{
    size_t i;

    memset(e, 0, sizeof(*e));
    for (i = i0 + 1; i + 1 < n; i++) {
        double a = fabs(y[i * stride]);
        double am = fabs(y[(i - 1) * stride]), ap = fabs(y[(i + 1) * stride]);
        double tp = t[i], lp;
        int is_max = (a > am) && (a >= ap), is_min = (a < am) && (a <= ap);
        if (!(a > tiny) || !(is_max || is_min) || !(am > 0.0) ||
            !(ap > 0.0)) {
            continue;
        }
        lp = log(a);
        vertex(t[i - 1], log(am), t[i], lp, t[i + 1], log(ap),
               is_max ? -1.0 : 1.0, &tp, &lp);
        if (is_max) {
            if (e->max.n == 0) {
                e->tfirst = tp;
            }
            e->tlast = tp;
            lsq_add(&e->max, tp, lp);
        } else {
            lsq_add(&e->min, tp, lp);
        }
    }
}

void bike_num_rate_measure(const double *t, const double *y, size_t stride,
                           size_t n, bike_num_rate *r)
{
    size_t i, i0 = n / BIKE_NUM_RATE_SKIP, i1 = n - n / BIKE_NUM_RATE_TAIL;
    double tiny = 0.0;
    extrema e;
    lsq tail;

    memset(r, 0, sizeof(*r));
    r->rate = nan("");
    r->freq = nan("");
    r->kind = BIKE_NUM_RATE_NONE;
    if (n < 3) {
        return;
    }
    for (i = 0; i < n; i++) {
        tiny = fmax(tiny, fabs(y[i * stride]));
    }
    tiny *= BIKE_NUM_RATE_FLOOR;
    find_extrema(t, y, stride, i0, n, tiny, &e);
    r->npeaks = e.max.n;
    if (sign_change(y, stride, i0, n)) {
        if ((e.max.n >= BIKE_NUM_RATE_MIN_PEAKS) && (e.tlast > e.tfirst)) {
            r->kind = BIKE_NUM_RATE_OSCILLATES;
            r->rate = lsq_slope(&e.max);
            r->freq = 0.5 * (double)(e.max.n - 1) / (e.tlast - e.tfirst);
            return;
        }
        if (sign_change(y, stride, i1, n)) {
            return; /* too few half cycles to measure */
        }
        i0 = i1; /* real modes of both signs: after the crossing */
    } else if ((e.max.n >= BIKE_NUM_RATE_MIN_PEAKS) &&
               (e.min.n >= BIKE_NUM_RATE_MIN_PEAKS) &&
               (e.max.sxx + e.min.sxx > 0.0)) {
        /* A real mode with a ripple: one slope through the maxima and the
         * minima, each with its own offset; the ripple's first-order
         * terms cancel between the two. */
        r->kind = BIKE_NUM_RATE_REAL;
        r->rate = (e.max.sxy + e.min.sxy) / (e.max.sxx + e.min.sxx);
        r->freq = 0.0;
        return;
    }
    memset(&tail, 0, sizeof(tail));
    for (i = i0; i < n; i++) {
        double a = fabs(y[i * stride]);
        if (a > tiny) {
            lsq_add(&tail, t[i], log(a));
        }
    }
    if (tail.n >= 2) {
        r->kind = BIKE_NUM_RATE_REAL;
        r->rate = lsq_slope(&tail);
        r->freq = 0.0;
    }
}

const char *bike_num_rate_method(void)
{
    return "the measured rate is the slope of a least-squares line through "
           "the logarithms of the peaks of |y| over the last three quarters "
           "of the run (after the fast modes have died out) and the "
           "measured frequency half the inverse of their mean spacing; "
           "when y does not change sign there, the rate is one "
           "least-squares slope through the logarithms of its maxima and "
           "of its minima (a ripple on a real mode), or of all its samples "
           "(no ripple), and the frequency 0";
}

/* ---- real roots of a polynomial ----------------------------------------- */

/* Bisection side of a sign change of p: p(x) < 0; an exact zero is the
 * root.  Each evaluation is kept as the last one on its side (x[1], f[1]:
 * p < 0; x[0], f[0]: p > 0): a bracket's end is the last point evaluated
 * on its side, so the final comparison of |p| at the two ends reads them
 * there instead of evaluating p again. */
typedef struct poly_ref {
    const double *c;
    size_t deg;
    double x[2], f[2]; /* the last point on each side and p there */
} poly_ref;

/* p(x), kept as the last point on its side. */
static double poly_at(poly_ref *p, double x)
{
    double f = bike_num_poly_eval(p->c, p->deg, x);
    int s = (f < 0.0);

    p->x[s] = x;
    p->f[s] = f;
    return f;
}

/* p at an end of the bracket, on side s: the kept value when the end is
 * the last point evaluated there (the same Horner sum, so the same bits),
 * else evaluated. */
static double poly_end(const poly_ref *p, double x, int s)
{
    return (p->x[s] == x) ? p->f[s] : bike_num_poly_eval(p->c, p->deg, x);
}

static int poly_side(double x, void *ctx, int *side)
{
    double f = poly_at(ctx, x);

    *side = (f < 0.0);
    return (f == 0.0) ? BIKE_NUM_FOUND : BIKE_OK;
}

/* Newton steps that shrink the bracket before the bisection, and the
 * relative step after which one more is taken and they end (Newton
 * converges quadratically at a simple root: the error left after a step
 * of 1e-9 is of the order of its square). */
#define ROOT_NEWTON_MAX 30
#define ROOT_NEWTON_STEP 1e-9

/* p(x) and p'(x) by Horner's rule. */
static void poly_eval2(const double *c, size_t deg, double x, double *f,
                       double *df)
{
    double y = c[deg], dy = 0.0;
    size_t i;

    for (i = deg; i-- > 0;) {
        dy = dy * x + y;
        y = y * x + c[i];
    }
    *f = y;
    *df = dy;
}

/* The root of p in the bracket [lo, hi] (flo = p(lo), p(hi) of the other
 * sign, p monotone on it, or holding one root), from x in it.  Newton's
 * method safeguarded by the bracket (each iterate's sign moves one end, a
 * step outside is a bisection; Press et al., Numerical Recipes, 2nd ed.,
 * Sec. 9.4, rtsafe) brings the bracket close, and ends after a step
 * below ROOT_NEWTON_STEP or one that leaves the iterate where it is (once
 * counted as a step outside, a bisection, and repeated to the last of
 * ROOT_NEWTON_MAX iterations); then the root is bracketed by the nearest
 * doubles of the Newton point that change sign, and bisected
 * (bike_num_bisect) to adjacent doubles; the end of smaller |p|. */
static double poly_root(const double *c, size_t deg, double lo, double hi,
                        double flo, double x)
{
    static const bike_num_tol LAST_BIT = {0.0, 0.0, 0};
    poly_ref p = {c, deg, {(double)NAN, (double)NAN}, {0.0, 0.0}};
    int slo = (flo < 0.0);
    double f, df, fhi, h;
    int it;

    for (it = 0; it < ROOT_NEWTON_MAX; it++) {
        double xn;
        poly_eval2(c, deg, x, &f, &df);
        if (f == 0.0) {
            return x;
        }
        xn = x - f / df;
        if (xn == x) {
            break; /* x stays inside the bracket */
        }
        if ((f < 0.0) == slo) {
            lo = x;
        } else {
            hi = x;
        }
        if (!(xn > lo) || !(xn < hi)) {
            xn = bike_num_mid(lo, hi);
        } else if (!(fabs(xn - x) > ROOT_NEWTON_STEP * fabs(x))) {
            x = xn - bike_num_poly_eval(c, deg, xn) / df; /* the last */
            if (!(x > lo) || !(x < hi)) {
                x = xn;
            }
            break;
        }
        x = xn;
    }
    /* Doubling steps from x towards each end until the sign changes. */
    if ((x > lo) && (x < hi)) {
        f = poly_at(&p, x);
        if (f == 0.0) {
            return x;
        }
        h = 2.0 * DBL_EPSILON * ((fabs(x) > DBL_MIN) ? fabs(x) : DBL_MIN);
        if ((f < 0.0) == slo) {
            lo = x;
            for (it = 0; (it < 8) && (x + h < hi); it++, h *= 4.0) {
                double g = poly_at(&p, x + h);
                if ((g < 0.0) != slo) {
                    hi = x + h;
                    break;
                }
                lo = x + h;
            }
        } else {
            hi = x;
            for (it = 0; (it < 8) && (x - h > lo); it++, h *= 4.0) {
                double g = poly_at(&p, x - h);
                if ((g < 0.0) == slo) {
                    lo = x - h;
                    break;
                }
                hi = x - h;
            }
        }
    }
    if (bike_num_bisect(poly_side, &p, slo, &lo, &hi, &LAST_BIT) ==
        BIKE_NUM_FOUND) {
        return lo;
    }
    flo = poly_end(&p, lo, slo);
    fhi = poly_end(&p, hi, !slo);
    return (fabs(flo) <= fabs(fhi)) ? lo : hi;
}

/* The Taylor coefficients t[0..deg] of p at m (repeated synthetic
 * division). */
static void poly_taylor(const double *c, size_t deg, double m, double *t)
{
    size_t i, j;

    for (i = 0; i <= deg; i++) {
        t[i] = c[i];
    }
    for (i = 0; i < deg; i++) {
        for (j = deg; j-- > i;) {
            t[j] += m * t[j + 1];
        }
    }
}

/* The Taylor coefficients t[0..deg] of p at the midpoint of [a, b] and,
 * with r = (b - a) / 2, the bounds s0 = sum_{k >= 1} |t_k| r^k of
 * |p - t_0| and s1 = sum_{k >= 2} k |t_k| r^(k-1) of |p' - t_1| on it:
 * p has no root there for certain when |t_0| > 2 s0, p' none when
 * |t_1| > 2 s1 (the factor 2 covers the rounding of the shift). */
static void taylor_bounds(const double *c, size_t deg, double a, double b,
                          double *t, double *s0, double *s1)
{
    double r = 0.5 * b - 0.5 * a, rk = 1.0;
    size_t i;

    poly_taylor(c, deg, bike_num_mid(a, b), t);
    *s0 = 0.0;
    *s1 = 0.0;
    for (i = 1; i <= deg; i++) {
        if (i >= 2) {
            *s1 += (double)i * fabs(t[i]) * rk;
        }
        rk *= r;
        *s0 += fabs(t[i]) * rk;
    }
}

/* 1 when p has no root in [a, b] for certain (taylor_bounds).  A cheap
 * exclusion before the search for roots. */
static int poly_no_root(const double *c, size_t deg, double a, double b)
{
    double t[BIKE_NUM_POLY_MAXDEG + 1], s0, s1;

    taylor_bounds(c, deg, a, b, t, &s0, &s1);
    return isfinite(s0) && (fabs(t[0]) > 2.0 * s0);
}

/* Halvings of the interval before a piece is done by the derivative's
 * roots (poly_roots_deriv): only near a multiple or clustered root. */
#define ROOT_SPLIT_DEPTH 24

static size_t poly_roots_deriv(const double *c, size_t deg, double a,
                               double b, double *roots);

/* The roots of p (degree deg >= 2, derivative d) in [a, b), fa = p(a), fb
 * = p(b), appended to roots[n ..]: an exact zero at a, and one root per
 * sign change.  A piece where p has no root for certain is left; where p'
 * has none, p is monotone and holds at most one; else the piece is
 * halved, down to ROOT_SPLIT_DEPTH, then done by the derivative's roots.
 * Returns the new count. */
static size_t poly_roots_split(const double *c, size_t deg, double a,
                               double b, double fa, double fb, int depth,
                               double *roots, size_t n)
{
    double t[BIKE_NUM_POLY_MAXDEG + 1], m = bike_num_mid(a, b), s0, s1;

    /* No root of p on the piece, or none of p' (taylor_bounds); t_0 =
     * p(m) for the halves. */
    taylor_bounds(c, deg, a, b, t, &s0, &s1);
    if ((fa != 0.0) && isfinite(s0) && (fabs(t[0]) > 2.0 * s0)) {
        return n;
    }
    if (isfinite(s1) && (fabs(t[1]) > 2.0 * s1)) {
        if (fa == 0.0) {
            roots[n++] = a;
        } else if ((fb != 0.0) && ((fa < 0.0) != (fb < 0.0))) {
            roots[n++] = poly_root(c, deg, a, b, fa, bike_num_mid(a, b));
        }
        return n;
    }
    if ((depth == 0) || !(m > a) || !(m < b)) {
        double rr[BIKE_NUM_POLY_MAXDEG];
        size_t k, nr = poly_roots_deriv(c, deg, a, b, rr);
        for (k = 0; k < nr; k++) {
            if (rr[k] < b) { /* b belongs to the next piece */
                roots[n++] = rr[k];
            }
        }
        return n;
    }
    n = poly_roots_split(c, deg, a, m, fa, t[0], depth - 1, roots, n);
    return poly_roots_split(c, deg, m, b, t[0], fb, depth - 1, roots, n);
}

size_t bike_num_poly_roots(const double *c, size_t deg, double a, double b,
                           double *roots)
{
    double bound = 0.0, fa, fb;
    size_t n, i;

    deg = (deg > BIKE_NUM_POLY_MAXDEG) ? 0 : true_deg(c, deg);
    if ((deg == 0) || !(a < b)) {
        return 0;
    }
    if (isinf(a) || isinf(b)) {
        /* Cauchy bound: every root has |x| < 1 + max |c_i / c_deg|. */
        for (i = 0; i < deg; i++) {
            double r = fabs(c[i] / c[deg]);
            bound = (r > bound) ? r : bound;
        }
        bound = 1.0 + bound;
        if (!isfinite(bound) || (bound > 1e150)) {
            bound = 1e150;
        }
        a = (a > -bound) ? a : -bound;
        b = (b < bound) ? b : bound;
        if (!(a < b)) {
            return 0;
        }
    }
    if (deg <= 2) {
        return poly_roots_deriv(c, deg, a, b, roots);
    }
    fa = bike_num_poly_eval(c, deg, a);
    fb = bike_num_poly_eval(c, deg, b);
    n = poly_roots_split(c, deg, a, b, fa, fb, ROOT_SPLIT_DEPTH, roots, 0);
    if ((fb == 0.0) && ((n == 0) || (roots[n - 1] != b))) {
        roots[n++] = b;
    }
    return n;
}

/* The roots in [a, b] (finite) by the derivative's: between its real
 * roots (found by bike_num_poly_roots) p is monotone. */
static size_t poly_roots_deriv(const double *c, size_t deg, double a,
                               double b, double *roots)
{
    double d[BIKE_NUM_POLY_MAXDEG], crit[BIKE_NUM_POLY_MAXDEG];
    double pts[BIKE_NUM_POLY_MAXDEG + 2], fp[BIKE_NUM_POLY_MAXDEG + 2];
    size_t nc, np = 0, n = 0, i, j;

    if (poly_no_root(c, deg, a, b)) {
        return 0;
    }
    if (deg == 1) {
        double x = -c[0] / c[1];
        if ((x >= a) && (x <= b)) {
            roots[n++] = x;
        }
        return n;
    }
    /* Between the critical points inside (a, b) the polynomial is
     * monotone: at most one root on each piece. */
    for (i = 1; i <= deg; i++) {
        d[i - 1] = (double)i * c[i];
    }
    nc = bike_num_poly_roots(d, deg - 1, a, b, crit);
    pts[np++] = a;
    for (j = 0; j < nc; j++) {
        if ((crit[j] > a) && (crit[j] < b)) {
            pts[np++] = crit[j];
        }
    }
    pts[np++] = b;
    for (j = 0; j < np; j++) {
        fp[j] = bike_num_poly_eval(c, deg, pts[j]);
    }
    for (j = 0; j < np; j++) {
        if ((fp[j] == 0.0) && ((n == 0) || (roots[n - 1] != pts[j]))) {
            roots[n++] = pts[j];
        }
        if ((j + 1 < np) && (fp[j] != 0.0) && (fp[j + 1] != 0.0) &&
            ((fp[j] < 0.0) != (fp[j + 1] < 0.0))) {
            roots[n++] = poly_root(c, deg, pts[j], pts[j + 1], fp[j],
                                   bike_num_mid(pts[j], pts[j + 1]));
        }
    }
    return n;
}

/* ---- assignment ---------------------------------------------------------- */

double bike_num_assign(const double *cost, size_t n, size_t *p)
{
    /* 1-based as in the usual statement: column 0 and row 0 are the
     * virtual start of each augmenting path. */
    double u[BIKE_NUM_ASSIGN_MAX + 1], v[BIKE_NUM_ASSIGN_MAX + 1];
    double minv[BIKE_NUM_ASSIGN_MAX + 1], total = 0.0;
    size_t row[BIKE_NUM_ASSIGN_MAX + 1], way[BIKE_NUM_ASSIGN_MAX + 1];
    int used[BIKE_NUM_ASSIGN_MAX + 1];
    size_t i, j;

    for (i = 0; i < n; i++) {
        p[i] = i;
    }
    if ((n == 0) || (n > BIKE_NUM_ASSIGN_MAX)) {
        return (n == 0) ? 0.0 : nan("");
    }
    for (i = 0; i < n * n; i++) {
        if (!isfinite(cost[i])) {
            return nan("");
        }
    }
    for (j = 0; j <= n; j++) {
        u[j] = 0.0;
        v[j] = 0.0;
        row[j] = 0;
        way[j] = 0;
    }
    for (i = 1; i <= n; i++) {
        size_t j0 = 0;
        row[0] = i;
        for (j = 0; j <= n; j++) {
            minv[j] = HUGE_VAL;
            used[j] = 0;
        }
        do {
            size_t i0 = row[j0], j1 = 0;
            double delta = HUGE_VAL;
            used[j0] = 1;
            for (j = 1; j <= n; j++) {
                if (!used[j]) {
                    double cur = cost[(i0 - 1) * n + (j - 1)] - u[i0] - v[j];
                    if (cur < minv[j]) {
                        minv[j] = cur;
                        way[j] = j0;
                    }
                    if (minv[j] < delta) {
                        delta = minv[j];
                        j1 = j;
                    }
                }
            }
            for (j = 0; j <= n; j++) {
                if (used[j]) {
                    u[row[j]] += delta;
                    v[j] -= delta;
                } else {
                    minv[j] -= delta;
                }
            }
            j0 = j1;
        } while (row[j0] != 0);
        do {
            size_t j1 = way[j0];
            row[j0] = row[j1];
            j0 = j1;
        } while (j0 != 0);
    }
    for (j = 1; j <= n; j++) {
        p[row[j] - 1] = j - 1;
    }
    for (i = 0; i < n; i++) {
        total += cost[i * n + p[i]];
    }
    return total;
}

/* ---- roots by the Bernstein coefficients ---------------------------------
 *
 * On [a, b] write p(x) = sum_j b_j C(n, j) t^j (1 - t)^(n - j), t = (x -
 * a) / (b - a).  The number of sign changes V of b_0 .. b_n bounds the
 * number of roots of p in (a, b) and has its parity (Descartes' rule of
 * signs in the Bernstein basis: Basu, Pollack and Roy, Algorithms in Real
 * Algebraic Geometry, 2nd ed., 2006, Prop. 10.39 and Thm. 10.41), so V = 0
 * means no root and V = 1 exactly one; b_0 = p(a), b_n = p(b).  With q_k
 * = t_k (b - a)^k from the Taylor coefficients t_k of p at a (poly_taylor),
 * b_j = sum_{k <= j} C(j, k) / C(n, k) q_k. */

/* Rounding allowance of a Bernstein coefficient, relative to the same sum
 * over absolute values (|c_i| shifted by |a|, which bounds every
 * intermediate of the shift): the Taylor shift adds at most 2n roundings,
 * the powers of b - a n, the weights 2n and the sum n + 1, about 6n + 1
 * units of DBL_EPSILON; 32 (n + 1) leaves a factor of five.  A
 * coefficient within it has no certain sign. */
#define BERN_ROUND(n) (32.0 * (double)((n) + 1) * DBL_EPSILON)

/* 1 / k for k = 1 .. BIKE_NUM_POLY_MAXDEG (the weights' divisions; each
 * constant is the rounded quotient, as the division would give). */
static const double BERN_INV[BIKE_NUM_POLY_MAXDEG + 1] = {
    0.0,        1.0,        1.0 / 2.0,  1.0 / 3.0, 1.0 / 4.0,
    1.0 / 5.0,  1.0 / 6.0,  1.0 / 7.0,  1.0 / 8.0, 1.0 / 9.0,
    1.0 / 10.0, 1.0 / 11.0, 1.0 / 12.0};
_Static_assert(BIKE_NUM_POLY_MAXDEG == 12, "BERN_INV lists 1 / k to 12");

/* b_j = sum_{k <= j} C(j, k) / C(n, k) x[k] for j = 0 .. n into y. */
static void bern_sums(const double *x, size_t n, double *y)
{
    size_t j, k;

    for (j = 0; j <= n; j++) {
        double s = 0.0, wk = 1.0; /* wk = C(j, k) / C(n, k) */
        for (k = 0; k < j; k++) {
            s += wk * x[k];
            wk *= (double)(j - k) * BERN_INV[n - k];
        }
        y[j] = s + wk * x[j];
    }
}

/* The sum over absolute values of each coefficient (bern_sums of the
 * Taylor coefficients of |c| at |a| times h^k) scales its allowance
 * (BERN_ROUND).  Its weights are at most 1 and its terms positive, so
 * every one of these sums is at most sum_k |t|_k h^k = sum_i |c_i| (|a| +
 * h)^i, one Horner evaluation: when every coefficient clears the
 * allowance at that bound, made larger by BERN_BOUND_SLACK relative (far
 * above the rounding of either, under 200 DBL_EPSILON), each clears its
 * own, and the count is the one the sums would give; only when one does
 * not are the sums formed.  An allowance below DBL_MIN (where relative
 * rounding bounds fail) forms them too. */
static const double BERN_BOUND_SLACK = 1e-12;

int bike_num_poly_sign_changes(const double *c, size_t deg, double a,
                               double b)
{
    double t[BIKE_NUM_POLY_MAXDEG + 1], bj[BIKE_NUM_POLY_MAXDEG + 1];
    double sa[BIKE_NUM_POLY_MAXDEG + 1], h = b - a, hk = 1.0, ua, bound;
    size_t n, j, k;
    int v = 0, prev = 0, sure = 1;

    n = (deg > BIKE_NUM_POLY_MAXDEG) ? 0 : true_deg(c, deg);
    if ((n == 0) || !(a < b) || !isfinite(a) || !isfinite(b) ||
        !isfinite(h)) {
        return -1;
    }
    poly_taylor(c, n, a, t);
    for (k = 0; k <= n; k++) {
        t[k] *= hk;
        hk *= h;
    }
    bern_sums(t, n, bj);
    ua = fabs(a) + h;
    bound = fabs(c[n]);
    for (k = n; k-- > 0;) {
        bound = bound * ua + fabs(c[k]);
    }
    bound = BERN_ROUND(n) * (bound * (1.0 + BERN_BOUND_SLACK));
    if (!(bound >= DBL_MIN) || !isfinite(bound)) {
        sure = 0;
    }
    for (j = 0; sure && (j <= n); j++) {
        sure = isfinite(bj[j]) && (fabs(bj[j]) > bound);
    }
    if (!sure) {
        /* each coefficient against its own allowance */
        double ca[BIKE_NUM_POLY_MAXDEG + 1];
        for (k = 0; k <= n; k++) {
            ca[k] = fabs(c[k]);
        }
        poly_taylor(ca, n, fabs(a), t);
        for (k = 0, hk = 1.0; k <= n; k++) {
            t[k] *= hk;
            hk *= h;
        }
        bern_sums(t, n, sa);
        for (j = 0; j <= n; j++) {
            if (!isfinite(bj[j]) || !(fabs(bj[j]) > BERN_ROUND(n) * sa[j])) {
                return -1;
            }
        }
    }
    for (j = 0; j <= n; j++) {
        int sg = (bj[j] > 0.0) ? 1 : -1;
        v += (prev != 0) && (sg != prev);
        prev = sg;
    }
    return v;
}

double bike_num_poly_root_between(const double *c, size_t deg, double lo,
                                  double hi)
{
    size_t n = (deg > BIKE_NUM_POLY_MAXDEG) ? 0 : true_deg(c, deg);
    double flo = bike_num_poly_eval(c, n, lo);
    double fhi = bike_num_poly_eval(c, n, hi);
    double x = lo + (hi - lo) * (flo / (flo - fhi)); /* regula falsi */

    if (!(x > lo) || !(x < hi)) {
        x = bike_num_mid(lo, hi);
    }
    return poly_root(c, n, lo, hi, flo, x);
}

/* ---- the Halton sequence ------------------------------------------------ */

/* The digits of i in base b reversed: num / den with den = b^K > i.
 * Inlined with b a constant at each call below, so that the divisions by
 * b are multiplications (the atlas draws 13 coordinates a design). */
static inline double radical_inverse(uint64_t i, uint64_t b)
{
    uint64_t num = 0, den = 1;

    while (i > 0) {
        uint64_t q = i / b;
        num = num * b + (i - q * b);
        den *= b;
        i = q;
    }
    return (double)num / (double)den;
}

#define HALTON_CASE(k, b)                                                   \
    case k:                                                                 \
        return radical_inverse(i, b)

double bike_num_halton(uint64_t i, size_t dim)
{
    _Static_assert(BIKE_NUM_HALTON_MAX_DIM == 32, "one case a prime");
    switch (dim) {
        HALTON_CASE(0, 2);
        HALTON_CASE(1, 3);
        HALTON_CASE(2, 5);
        HALTON_CASE(3, 7);
        HALTON_CASE(4, 11);
        HALTON_CASE(5, 13);
        HALTON_CASE(6, 17);
        HALTON_CASE(7, 19);
        HALTON_CASE(8, 23);
        HALTON_CASE(9, 29);
        HALTON_CASE(10, 31);
        HALTON_CASE(11, 37);
        HALTON_CASE(12, 41);
        HALTON_CASE(13, 43);
        HALTON_CASE(14, 47);
        HALTON_CASE(15, 53);
        HALTON_CASE(16, 59);
        HALTON_CASE(17, 61);
        HALTON_CASE(18, 67);
        HALTON_CASE(19, 71);
        HALTON_CASE(20, 73);
        HALTON_CASE(21, 79);
        HALTON_CASE(22, 83);
        HALTON_CASE(23, 89);
        HALTON_CASE(24, 97);
        HALTON_CASE(25, 101);
        HALTON_CASE(26, 103);
        HALTON_CASE(27, 107);
        HALTON_CASE(28, 109);
        HALTON_CASE(29, 113);
        HALTON_CASE(30, 127);
        HALTON_CASE(31, 131);
    default:
        return nan("");
    }
}

#undef HALTON_CASE

void bike_num_halton_point(uint64_t i, size_t d, double *u)
{
    size_t k;

    for (k = 0; k < d; k++) {
        u[k] = bike_num_halton(i, k);
    }
}
