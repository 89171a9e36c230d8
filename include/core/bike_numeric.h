/* bike_numeric.h: the shared numeric tools of the core, one implementation
 * of each (prefix bike_num_):
 *  - constants (BIKE_PI) and uniform grids;
 *  - bisection of a bracketed sign change, to a tolerance or to adjacent
 *    doubles (every bisection of the code base: the exact and the swept
 *    stable sets, the weave onset, the gain sets, the sigma margin set);
 *  - golden-section search for a minimum, with an early stop (the narrow
 *    intervals of the sweep, the choice of a feedback gain);
 *  - the Routh-Hurwitz (Lienard-Chipart) conditions of a real quartic, at
 *    a point and as polynomials in a parameter, and its shift s -> s + t
 *    (the stable speed set, the sigma margin set, the stabilizing gain
 *    set);
 *  - the real roots of a polynomial on an interval (the gain set, the
 *    margin set), and the two roots of a quadratic (the fast sweep's
 *    factors, the exact stable set in u = v^2, a transfer function's
 *    zeros);
 *  - splitmix64, the generator of every reproducible random number (the
 *    Monte Carlo samples, the search's start points);
 *  - the Halton low-discrepancy sequence by index (the search's screen,
 *    the atlas of a design space);
 *  - the growth or decay rate and the frequency of a sampled time response
 *    (what `analyze` and the search's verification report as "measured").
 * Callbacks take a void *ctx and return a status, as GSL's root and
 * minimizer drivers do (Galassi et al., GSL Reference Manual, Ch. 34-35).
 * Nothing here allocates, prints or keeps state; tests/test_numeric.c
 * tests each tool once.
 */
#ifndef BIKE_NUMERIC_H
#define BIKE_NUMERIC_H

#include <stddef.h>
#include <stdint.h>

#include "bike_err.h"

/* pi to more digits than a double holds (M_PI is not C11). */
#define BIKE_PI 3.14159265358979323846

/* Point i of n >= 2 evenly spaced points from a to b: a + (b - a) i /
 * (n - 1), and exactly b for i = n - 1. */
double bike_num_grid(double a, double b, size_t i, size_t n);

/* A callback's status besides BIKE_OK and the negative BIKE_E* errors: it
 * found what the search looks for (an exact root, a value of the wanted
 * sign) and the search stops there. */
#define BIKE_NUM_FOUND 1

/* Where an iteration stops: the bracket is narrower than atol + rtol
 * max(|lo|, |hi|) (rtol = 0: atol alone, atol = rtol = 0: adjacent
 * doubles), or after max_iter steps (0: BIKE_NUM_MAX_ITER). */
typedef struct bike_num_tol {
    double atol;     /* absolute width [unit of x] */
    double rtol;     /* width relative to the larger |end| */
    size_t max_iter; /* 0: BIKE_NUM_MAX_ITER */
} bike_num_tol;

/* Halvings that take any finite bracket to adjacent doubles: from
 * 2^1024 down to 2^-1074 is 2098 of them. */
#define BIKE_NUM_MAX_ITER 2200

/* ---- bisection ---------------------------------------------------------- */

/* Which side of a sign change x lies on: *side = 0 or 1, however the
 * caller defines the sides ("max Re < 0", "p(x) > 0", ...).  Returns
 * BIKE_OK, BIKE_NUM_FOUND (x is an exact root: stop) or an error. */
typedef int (*bike_num_side_fn)(double x, void *ctx, int *side);

/* 0.5 lo + 0.5 hi: the midpoint of a bracket, without overflow (the
 * halves are exact; away from the subnormal range the sum rounds to the
 * same double as 0.5 (lo + hi)). */
static inline double bike_num_mid(double lo, double hi)
{
    return 0.5 * lo + 0.5 * hi;
}

/* Bisects the bracket lo < hi, *lo on side side_lo and *hi on the other
 * (the caller has evaluated both), at midpoints bike_num_mid, until tol
 * says stop or lo and hi are adjacent doubles.  On return [*lo, *hi] is
 * the final bracket, still with *lo on side side_lo; both are the root
 * when side returned BIKE_NUM_FOUND.  Returns BIKE_OK, BIKE_NUM_FOUND or
 * the callback's error (the bracket is then the last one).
 *
 * Defined here, inline, so that a call with a constant callback compiles
 * to a loop around the inlined callback: the exact stable set polishes
 * six roots per candidate this way, millions of times per search. */
static inline int bike_num_bisect(bike_num_side_fn side, void *ctx,
                                  int side_lo, double *lo, double *hi,
                                  const bike_num_tol *tol)
{
    double a = *lo, b = *hi;
    size_t it, n = (tol->max_iter > 0) ? tol->max_iter : BIKE_NUM_MAX_ITER;
    int st = BIKE_OK;

    for (it = 0; it < n; it++) {
        double mid, w = tol->atol;
        int s = 0;
        if (tol->rtol > 0.0) {
            double fa = (a < 0.0) ? -a : a, fb = (b < 0.0) ? -b : b;
            w += tol->rtol * ((fa > fb) ? fa : fb);
        }
        if (!(b - a > w)) {
            break;
        }
        mid = bike_num_mid(a, b);
        if ((mid <= a) || (mid >= b)) {
            break; /* adjacent doubles */
        }
        st = side(mid, ctx, &s);
        if (st == BIKE_NUM_FOUND) {
            a = mid;
            b = mid;
            break;
        }
        if (st != BIKE_OK) {
            break;
        }
        if ((s != 0) == (side_lo != 0)) {
            a = mid;
        } else {
            b = mid;
        }
    }
    *lo = a;
    *hi = b;
    return st;
}

/* ---- golden-section search ---------------------------------------------- */

/* f(x) into *f.  Returns BIKE_OK, BIKE_NUM_FOUND (stop the search at x)
 * or an error. */
typedef int (*bike_num_fn)(double x, void *ctx, double *f);

/* Golden-section search for a minimum of a unimodal f on [a, b] (Kiefer
 * 1953, Proc. AMS 4:502-506): interior points c = b - R (b - a) and
 * d = a + R (b - a), R = (sqrt 5 - 1) / 2; the bracket keeps the side of
 * the smaller value (the left one on a tie) until tol says stop or the new
 * point is not strictly inside.  *xbest, *fbest: on entry a point already
 * known (fbest = HUGE_VAL for none), on return the lowest value evaluated
 * (the first of equal ones).  When f returns BIKE_NUM_FOUND the search
 * stops: *xbest is that x, *fbest its value, and BIKE_NUM_FOUND is
 * returned.  Returns BIKE_OK or f's error otherwise. */
int bike_num_golden(bike_num_fn f, void *ctx, double a, double b,
                    const bike_num_tol *tol, double *xbest, double *fbest);

/* ---- Routh-Hurwitz (Lienard-Chipart) conditions of a quartic ------------- */

/* For p(s) = a4 s^4 + a3 s^3 + a2 s^2 + a1 s + a0 with a4 > 0, every root
 * lies in the open left half plane iff
 *     a0 > 0, a1 > 0, a2 > 0, a3 > 0 and D3 = a1 a2 a3 - a4 a1^2 - a0 a3^2 > 0
 * (Lienard & Chipart 1914; Gantmacher 1959, The Theory of Matrices, Vol.
 * 2, Ch. XV, Sec. 13: for n = 4 the Hurwitz minors Delta_1 = a3 and
 * Delta_3 = D3 suffice).  The conditions in this order: */
enum {
    BIKE_NUM_HW_A0,
    BIKE_NUM_HW_A1,
    BIKE_NUM_HW_A2,
    BIKE_NUM_HW_A3,
    BIKE_NUM_HW_D3,
    BIKE_NUM_HW_N
};

/* What a root crossing through the boundary of condition c means: a0 = 0
 * is a real root through s = 0; D3 = 0 (with a1, a3 > 0) is a complex
 * pair through the imaginary axis (a Hopf bifurcation); the others change
 * sign only outside the stable set's interior. */
typedef enum bike_num_crossing {
    BIKE_NUM_CROSS_REAL,
    BIKE_NUM_CROSS_HOPF,
    BIKE_NUM_CROSS_OTHER
} bike_num_crossing;

bike_num_crossing bike_num_hurwitz_crossing(int cond);

/* "a0", "a1", "a2", "a3", "D3". */
const char *bike_num_hurwitz_name(int cond);

/* The condition values of a[0..4] (a[i]: coefficient of s^i). */
void bike_num_hurwitz4(const double a[5], double c[BIKE_NUM_HW_N]);

/* 1 when a4 > 0 and every condition is > 0 (NaN: 0). */
int bike_num_hurwitz4_stable(const double a[5]);

/* In place, the coefficients of p(s + t) (p(s - sigma) for t = -sigma:
 * its roots are those of p moved right by sigma, so p has every root in
 * Re s < -sigma iff the shifted quartic satisfies Routh-Hurwitz).  The
 * Taylor shift by synthetic division, 10 multiply-adds. */
void bike_num_shift4(double a[5], double t);

/* The degrees of the conditions in a parameter when each a_i has degree
 * (at most) d_i in it: a_i has d_i, and D3 = a1 a2 a3 - a4 a1^2 -
 * a0 a3^2 at most BIKE_NUM_HW_D3_DEG; all five together have at most
 * BIKE_NUM_HW_ROOTS real roots (the sum of their degrees): the bound on
 * the breaks of every exact set built from them.  Constant expressions,
 * for array sizes and static assertions. */
#define BIKE_NUM_MAX2(a, b) (((a) > (b)) ? (a) : (b))
#define BIKE_NUM_HW_D3_DEG(d0, d1, d2, d3, d4)                              \
    BIKE_NUM_MAX2(BIKE_NUM_MAX2((d1) + (d2) + (d3), (d4) + 2 * (d1)),      \
                  (d0) + 2 * (d3))
#define BIKE_NUM_HW_ROOTS(d0, d1, d2, d3, d4)                               \
    ((d0) + (d1) + (d2) + (d3) + BIKE_NUM_HW_D3_DEG(d0, d1, d2, d3, d4))

/* A quartic whose coefficients are polynomials in a parameter t:
 * a_i(t) = sum_{j <= deg} a[i][j] t^j (degree 4: the benchmark's
 * coefficients as polynomials in the speed v, a0 = P6 + P7 v^2 + P8 v^4). */
#define BIKE_NUM_HW_MAXDEG 4
typedef struct bike_num_quartic_t {
    size_t deg; /* <= BIKE_NUM_HW_MAXDEG */
    double a[5][BIKE_NUM_HW_MAXDEG + 1];
} bike_num_quartic_t;

/* Its conditions as polynomials in t: c[k][j], j <= deg. */
#define BIKE_NUM_HW_CDEG                                                    \
    BIKE_NUM_HW_D3_DEG(BIKE_NUM_HW_MAXDEG, BIKE_NUM_HW_MAXDEG,              \
                       BIKE_NUM_HW_MAXDEG, BIKE_NUM_HW_MAXDEG,              \
                       BIKE_NUM_HW_MAXDEG)
typedef struct bike_num_hurwitz_t {
    size_t deg; /* <= BIKE_NUM_HW_CDEG */
    double c[BIKE_NUM_HW_N][BIKE_NUM_HW_CDEG + 1];
} bike_num_hurwitz_t;

/* c[A_i] = a_i and D3 = (a1 a2) a3 - a4 (a1 a1) - (a3 a3) a0, products of
 * polynomials in that order; h->deg is the largest true degree of the
 * conditions (<= 3 q->deg: exact zeros at the top of a coefficient are
 * not multiplied, and every c[k][j] above its true degree is 0). */
void bike_num_hurwitz4_poly(const bike_num_quartic_t *q,
                            bike_num_hurwitz_t *h);

/* In place, the quartic in s + t (bike_num_shift4 applied to each power
 * of the parameter: the shift is linear in the coefficients). */
void bike_num_quartic_shift(bike_num_quartic_t *q, double t);

/* ---- real roots of a polynomial ----------------------------------------- */

#define BIKE_NUM_POLY_MAXDEG BIKE_NUM_HW_CDEG

/* The sorted real roots in [a, b] (a < b, either may be infinite) of
 * sum_{i <= deg} c[i] x^i, deg <= BIKE_NUM_POLY_MAXDEG (exact zeros at the
 * top are dropped first): the roots where it changes sign, each bisected
 * (bike_num_bisect) to adjacent doubles and reported as the end of
 * smaller |p|, and the exact zeros at a, b or a critical point.  Method:
 * between consecutive real roots of the derivative (found the same way,
 * recursively) the polynomial is monotone, so each such piece holds at
 * most one root; infinite ends are replaced by the Cauchy bound 1 + max
 * |c_i / c_deg|, beyond which there is none.  A root of even multiplicity
 * without an exact zero is not reported: it does not bound a set where
 * p > 0.  Returns the count (<= deg), written to roots[]. */
size_t bike_num_poly_roots(const double *c, size_t deg, double a, double b,
                           double *roots);

/* The number of sign changes of the Bernstein coefficients of p =
 * sum_{i <= deg} c[i] x^i on [a, b] (finite, a < b): it bounds the number
 * of roots of p in (a, b) and has its parity, so 0 means none and 1
 * exactly one (numeric.c gives the rule and its source); -1 when a
 * coefficient's sign is not certain under rounding (as when p(a) or p(b)
 * is 0 or nearly so) or p is constant. */
int bike_num_poly_sign_changes(const double *c, size_t deg, double a,
                               double b);

/* The root of p in (lo, hi) when it holds exactly one and p(lo), p(hi)
 * are nonzero of opposite signs (bike_num_poly_sign_changes 1), found as
 * bike_num_poly_roots finds each (Newton in the bracket, then bisected to
 * adjacent doubles, the end of smaller |p|), Newton started at the
 * regula falsi point of the bracket rather than its midpoint (the margin
 * set's roots lie near an end of their plain interval).  Where rounding
 * leaves p several sign changes within a few ulps of the root the two may
 * report different ones of them. */
double bike_num_poly_root_between(const double *c, size_t deg, double lo,
                                  double hi);


/* sum_{i <= deg} c[i] t^i by Horner's rule (inline: the bisections of
 * polynomial roots call it in their inner loop). */
static inline double bike_num_poly_eval(const double *c, size_t deg,
                                        double t)
{
    double y = c[deg];
    size_t i;

    for (i = deg; i-- > 0;) {
        y = y * t + c[i];
    }
    return y;
}

/* 1 when every condition of h (Horner) is > 0 at t (inline, as above: the
 * exact stable set tests each piece between roots with it). */
static inline int bike_num_hurwitz_poly_positive(const bike_num_hurwitz_t *h,
                                                 double t)
{
    int k;

    for (k = 0; k < BIKE_NUM_HW_N; k++) {
        if (!(bike_num_poly_eval(h->c[k], h->deg, t) > 0.0)) {
            return 0;
        }
    }
    return 1;
}

/* ---- the roots of a quadratic ------------------------------------------- */

/* The roots of a x^2 + b x + c into re[0..1], im[0..1].  For a != 0 the
 * real roots (b^2 - 4 a c >= 0) are q / a and c / q (0 when q = 0) with
 * q = -(b + sgn(b) sqrt(b^2 - 4 a c)) / 2, sgn(b) = 1 for b >= 0: no
 * cancellation in either (Press et al., Numerical Recipes, 2nd ed., eq.
 * 5.6.4-5.6.5); a complex pair is -b / (2 a) +- i sqrt(4 a c - b^2) /
 * (2 |a|), the + first (im[0] > 0).  For a = 0 the one root -c / b (b !=
 * 0).  Returns the count, 2, 1 or 0; the caller decides when a leading
 * coefficient counts as zero. */
size_t bike_num_quad_roots(double a, double b, double c, double re[2],
                           double im[2]);

/* ---- splitmix64 --------------------------------------------------------- */

/* splitmix64's output function (Steele, Lea & Flood 2014, "Fast
 * splittable pseudorandom number generators", OOPSLA '14: Stafford's
 * Mix13 finalizer): a bijection of 64-bit words that scatters
 * neighbouring inputs. */
static inline uint64_t bike_num_mix64(uint64_t z)
{
    z = (z ^ (z >> 30)) * UINT64_C(0xbf58476d1ce4e5b9);
    z = (z ^ (z >> 27)) * UINT64_C(0x94d049bb133111eb);
    return z ^ (z >> 31);
}

/* The golden gamma, splitmix64's increment (2^64 / phi, odd). */
#define BIKE_NUM_GOLDEN_GAMMA UINT64_C(0x9e3779b97f4a7c15)

/* The next number of the splitmix64 stream *state (the state advanced by
 * the golden gamma, then mixed). */
static inline uint64_t bike_num_splitmix64(uint64_t *state)
{
    *state += BIKE_NUM_GOLDEN_GAMMA;
    return bike_num_mix64(*state);
}

/* ---- the Halton sequence ------------------------------------------------ */

/* Dimensions of bike_num_halton (one prime base each). */
#define BIKE_NUM_HALTON_MAX_DIM 32

/* Coordinate dim of point i of the Halton sequence (Halton 1960,
 * Numerische Mathematik 2, 84-90): the radical inverse of i in the
 * dim-th prime b (2, 3, 5, ...), sum_k d_k b^-(k+1) for i = sum_k d_k b^k,
 * in [0, 1).  Formed as one integer numerator over b^K and one division,
 * so it is the correctly rounded value for i < 2^45 (b^K < 2^53); point i
 * is a function of i alone, so any part of the sequence can be drawn
 * without the points before it (GSL's gsl_qrng_halton draws them in
 * order only).  Point 0 is the origin; dim >= BIKE_NUM_HALTON_MAX_DIM
 * gives NAN. */
double bike_num_halton(uint64_t i, size_t dim);

/* The first d coordinates of point i into u[0 .. d - 1]. */
void bike_num_halton_point(uint64_t i, size_t d, double *u);

/* ---- rate and frequency of a time response ------------------------------- */

/* The measurement.  Samples y[i * stride] at increasing times t[i],
 * i < n (a run from rest: the fast modes die out first, the slowest one
 * is left).  Samples with |y| <= BIKE_NUM_RATE_FLOOR max |y| (over all
 * n) are left out: there the integrator's absolute tolerance, not the
 * dynamics, sets y.  The window is the last three quarters, i > n /
 * BIKE_NUM_RATE_SKIP; its extrema of |y| (local maxima |y_i| > |y_{i-1}|,
 * |y_i| >= |y_{i+1}|, and minima likewise) are moved to the vertex of the
 * parabola through log |y| at their three samples.
 *  - y changes sign in the window and has at least BIKE_NUM_RATE_MIN_PEAKS
 *    maxima (an oscillation): the rate is the least-squares slope of
 *    log |y| at the maxima against their times (for y = A e^(s t) cos(w t
 *    + p) they lie on a line of slope s, pi / w apart), the frequency half
 *    the inverse of their mean spacing.
 *  - y keeps its sign in the window (a real mode has taken over): the
 *    frequency is 0 and the rate is, with a ripple (at least
 *    BIKE_NUM_RATE_MIN_PEAKS maxima and minima), one least-squares slope
 *    through log |y| at the maxima and at the minima, each set with its
 *    own offset (for y = e^(s t) (A + B cos(w t)) both lie on lines of
 *    slope s; a faster-decaying ripple biases the two sets oppositely, so
 *    to first order it cancels); without one, the least-squares slope of
 *    log |y| over the window's samples.
 *  - y changes sign in the window but not in the last quarter, i >= n -
 *    n / BIKE_NUM_RATE_TAIL, and has too few maxima (real modes of both
 *    signs: the slowest has taken over after the crossing): the slope of
 *    log |y| over the last quarter, frequency 0.
 *  - Otherwise (a sign change late in the run and too few maxima to call
 *    it an oscillation): both NAN. */
#define BIKE_NUM_RATE_SKIP 4
#define BIKE_NUM_RATE_TAIL 4
#define BIKE_NUM_RATE_MIN_PEAKS 2
#define BIKE_NUM_RATE_FLOOR 1e-9

typedef enum bike_num_rate_kind {
    BIKE_NUM_RATE_NONE,       /* not measurable: rate and freq NAN */
    BIKE_NUM_RATE_OSCILLATES, /* from the envelope peaks */
    BIKE_NUM_RATE_REAL        /* from the samples; freq 0 */
} bike_num_rate_kind;

typedef struct bike_num_rate {
    double rate;    /* growth (> 0) or decay (< 0) [1 / unit of t] */
    double freq;    /* [cycles / unit of t]: Hz for t in s */
    size_t npeaks;  /* peaks in the window */
    bike_num_rate_kind kind;
} bike_num_rate;

void bike_num_rate_measure(const double *t, const double *y, size_t stride,
                           size_t n, bike_num_rate *r);

/* The method above in one sentence, for reports ("the measured rate is
 * ..."). */
const char *bike_num_rate_method(void);

/* ---- assignment ---------------------------------------------------------- */

#define BIKE_NUM_ASSIGN_MAX 32

/* The assignment of least total cost: p[i] = the column given to row i,
 * a permutation of 0 .. n-1 minimizing sum_i cost[i n + p[i]] over an
 * n x n row-major matrix of finite costs, n <= BIKE_NUM_ASSIGN_MAX (the
 * Hungarian method with row and column potentials, O(n^3): Kuhn 1955,
 * Naval Res. Logist. Q. 2:83-97; Jonker & Volgenant 1987, Computing
 * 38:325-340, for the shortest augmenting path form); the same costs
 * give the same p.  Returns the total cost (NAN and p the identity when n
 * is out of range or a cost is not finite). */
double bike_num_assign(const double *cost, size_t n, size_t *p);

#endif
