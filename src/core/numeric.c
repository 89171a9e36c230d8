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

void bike_num_hurwitz4(const double a[5], double c[BIKE_NUM_HW_N])
{
    c[BIKE_NUM_HW_A0] = a[0];
    c[BIKE_NUM_HW_A1] = a[1];
    c[BIKE_NUM_HW_A2] = a[2];
    c[BIKE_NUM_HW_A3] = a[3];
    c[BIKE_NUM_HW_D3] = a[1] * a[2] * a[3] - a[4] * a[1] * a[1] -
                        a[0] * a[3] * a[3];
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

void bike_num_hurwitz4_poly(const bike_num_quartic_t *q,
                            bike_num_hurwitz_t *h)
{
    double t2[2 * BIKE_NUM_HW_MAXDEG + 1], w[BIKE_NUM_HW_CDEG + 1];
    size_t i, j, deg = q->deg;

    if (deg > BIKE_NUM_HW_MAXDEG) {
        deg = BIKE_NUM_HW_MAXDEG;
    }
    memset(h, 0, sizeof(*h));
    h->deg = 3 * deg;
    for (i = 0; i < 4; i++) {
        for (j = 0; j <= deg; j++) {
            h->c[i][j] = q->a[i][j];
        }
    }
    poly_mul(q->a[1], deg, q->a[2], deg, t2);
    poly_mul(t2, 2 * deg, q->a[3], deg, h->c[BIKE_NUM_HW_D3]);
    poly_mul(q->a[1], deg, q->a[1], deg, t2);
    poly_mul(q->a[4], deg, t2, 2 * deg, w);
    for (j = 0; j <= 3 * deg; j++) {
        h->c[BIKE_NUM_HW_D3][j] -= w[j];
    }
    poly_mul(q->a[3], deg, q->a[3], deg, t2);
    poly_mul(t2, 2 * deg, q->a[0], deg, w);
    for (j = 0; j <= 3 * deg; j++) {
        h->c[BIKE_NUM_HW_D3][j] -= w[j];
    }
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
