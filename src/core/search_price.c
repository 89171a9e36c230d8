/* search_price.c: the price of each bound a search winner sits on (see
 * bike_search_prices in bike_search.h).
 *
 * At a local minimum x of the objective value f (the lowest stable speed)
 * subject to the active constraints s_a(x) >= 0 and the binding bounds,
 * the KKT conditions (Karush 1939, Kuhn & Tucker 1951) read
 *     grad f = sum_a lambda_a grad s_a + sum_j mu_j sigma_j e_j,
 * lambda, mu >= 0, sigma_j = +1 for a lower bound (x_j - lo_j >= 0) and -1
 * for an upper one (hi_j - x_j >= 0).  The multiplier of a constraint is
 * the rate at which the optimum falls when the constraint is relaxed
 * (Nocedal & Wright 2006, Numerical Optimization, 2nd ed., Sec. 12.8):
 * mu_j m/s per unit the bound moves outward.  On the free variables the
 * bounds do not enter, so lambda is the least-squares solution of
 * grad_F f = sum_a lambda_a grad_F s_a; then each bound's mu_j follows
 * from its own component.  Everything is in unit coordinates (each range
 * is 1) for the least squares, so that no variable's unit weighs more. */
#include "bike_search.h"

#include <math.h>
#include <string.h>

/* Solves the n x n system A y = b (n <= BIKE_SEARCH_MAX_ACTIVE) by
 * Gaussian elimination with partial pivoting; 0 when singular (a pivot
 * below rtol times the largest entry). */
static int solve(size_t n, double A[BIKE_SEARCH_MAX_ACTIVE]
                                   [BIKE_SEARCH_MAX_ACTIVE],
                 double b[BIKE_SEARCH_MAX_ACTIVE], double y[])
{
    static const double RTOL = 1e-12;
    double scale = 0.0;
    size_t i, j, k;

    for (i = 0; i < n; i++) {
        for (j = 0; j < n; j++) {
            scale = fmax(scale, fabs(A[i][j]));
        }
    }
    for (k = 0; k < n; k++) {
        size_t piv = k;
        for (i = k + 1; i < n; i++) {
            if (fabs(A[i][k]) > fabs(A[piv][k])) {
                piv = i;
            }
        }
        if (!(fabs(A[piv][k]) > RTOL * scale)) {
            return 0;
        }
        if (piv != k) {
            double t = b[k];
            b[k] = b[piv];
            b[piv] = t;
            for (j = 0; j < n; j++) {
                t = A[k][j];
                A[k][j] = A[piv][j];
                A[piv][j] = t;
            }
        }
        for (i = k + 1; i < n; i++) {
            double f = A[i][k] / A[k][k];
            for (j = k; j < n; j++) {
                A[i][j] -= f * A[k][j];
            }
            b[i] -= f * b[k];
        }
    }
    for (k = n; k-- > 0;) {
        double sum = b[k];
        for (j = k + 1; j < n; j++) {
            sum -= A[k][j] * y[j];
        }
        y[k] = sum / A[k][k];
    }
    return 1;
}

int bike_search_bound_prices(const bike_search_config *cfg, bike_eig_ws *ws,
                             const double x[], const int at_lower[],
                             const int at_upper[], bike_search_prices *pr)
{
    bike_search_grad g;
    bike_search_eval ev;
    double r[BIKE_SEARCH_MAX_VARS], f[BIKE_SEARCH_MAX_VARS];
    double S[BIKE_SEARCH_MAX_ACTIVE][BIKE_SEARCH_MAX_VARS];
    double A[BIKE_SEARCH_MAX_ACTIVE][BIKE_SEARCH_MAX_ACTIVE];
    double b[BIKE_SEARCH_MAX_ACTIVE], lam[BIKE_SEARCH_MAX_ACTIVE];
    double dsig[BIKE_SEARCH_MAX_ACTIVE];
    size_t n = cfg->nvars, na = 0, nfree = 0, a, c, j;

    memset(pr, 0, sizeof(*pr));
    pr->dsigma = nan("");
    bike_search_score_grad(cfg, ws, x, &ev, &g);
    pr->status = g.status;
    if ((g.status != BIKE_SEARCH_GRAD_OK) || !ev.realizable ||
        !isfinite(ev.lowest)) {
        if (pr->status == BIKE_SEARCH_GRAD_OK) {
            pr->status = BIKE_SEARCH_GRAD_NO_INTERVAL;
        }
        return BIKE_OK;
    }
    /* unit coordinates: d/du_j = r_j d/dx_j */
    for (j = 0; j < n; j++) {
        r[j] = cfg->var[j].hi - cfg->var[j].lo;
        f[j] = g.value[j] * r[j];
        pr->gscale = fmax(pr->gscale, fabs(f[j]));
        nfree += !at_lower[j] && !at_upper[j];
    }
    for (a = 0; (a < g.nslack) && (na < BIKE_SEARCH_MAX_ACTIVE); a++) {
        if (fabs(g.slack[a].s) <= BIKE_SEARCH_ACTIVE_TOL) {
            pr->active_row[na] = g.slack[a].row;
            pr->active_k[na] = g.slack[a].k;
            pr->active_objective[na] = g.slack[a].objective;
            dsig[na] = isfinite(g.slack[a].dsigma) ? g.slack[a].dsigma : 0.0;
            for (j = 0; j < n; j++) {
                S[na][j] = g.slack[a].ds[j] * r[j];
            }
            na++;
        }
    }
    /* lambda: normal equations over the free variables (none when there
     * are fewer free variables than active slacks, or they are
     * dependent: then the bounds alone carry the gradient). */
    for (a = 0; a < na; a++) {
        lam[a] = 0.0;
    }
    if ((na > 0) && (nfree >= na)) {
        for (a = 0; a < na; a++) {
            b[a] = 0.0;
            for (c = 0; c < na; c++) {
                A[a][c] = 0.0;
            }
            for (j = 0; j < n; j++) {
                if (at_lower[j] || at_upper[j]) {
                    continue;
                }
                b[a] += S[a][j] * f[j];
                for (c = 0; c < na; c++) {
                    A[a][c] += S[a][j] * S[c][j];
                }
            }
        }
        if (!solve(na, A, b, lam)) {
            for (a = 0; a < na; a++) {
                lam[a] = 0.0;
            }
        }
    }
    pr->nactive = na;
    for (a = 0; a < na; a++) {
        pr->multiplier[a] = lam[a];
    }
    for (j = 0; j < n; j++) {
        double res = f[j];
        for (a = 0; a < na; a++) {
            res -= lam[a] * S[a][j];
        }
        if (at_lower[j] || at_upper[j]) {
            bike_search_price *p = &pr->p[pr->n++];
            double sg = at_lower[j] ? 1.0 : -1.0;
            p->var = j;
            p->upper = !at_lower[j];
            p->bound = at_lower[j] ? cfg->var[j].lo : cfg->var[j].hi;
            p->per_percent = 0.01 * sg * res + 0.0;
            p->price = (r[j] > 0.0) ? sg * res / r[j] + 0.0 : 0.0;
        } else {
            pr->residual = fmax(pr->residual, fabs(res));
        }
    }
    /* The optimum's rate in sigma: the Lagrangian's partial derivative,
     * d f / d sigma - sum_a lambda_a d s_a / d sigma. */
    if (isfinite(g.dsigma[0])) {
        double ds = g.dsigma[0];
        for (a = 0; a < na; a++) {
            ds -= lam[a] * dsig[a];
        }
        pr->dsigma = ds;
    }
    return BIKE_OK;
}
