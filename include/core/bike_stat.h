/* bike_stat.h: the statistics tools of uncertainty propagation: random
 * normal numbers that depend only on a seed and an index, the normal
 * distribution function, and the factor of a correlation (or covariance)
 * matrix that may be singular.
 *
 * No I/O; every function is reentrant.
 */
#ifndef BIKE_STAT_H
#define BIKE_STAT_H

#include <stddef.h>
#include <stdint.h>

#include "bike_err.h"

/* Standard normal numbers z[0 .. n-1] of stream i of a seed: splitmix64
 * (Steele, Lea & Flood 2014, "Fast splittable pseudorandom number
 * generators", OOPSLA '14) started from the seed's first output mixed
 * with i, its 53-bit uniforms turned into pairs of normal numbers by the
 * polar method (Marsaglia & Bray 1964, SIAM Review 6:260-264).  The
 * numbers of stream i depend on (seed, i) only, so that samples computed
 * in any order (or on any number of threads) are the same. */
void bike_stat_normals(uint64_t seed, size_t i, double *z, size_t n);

/* The standard normal distribution function Phi(x) = erfc(-x / sqrt 2) /
 * 2. */
double bike_stat_phi(double x);

/* A pivot of the factorization below counts as zero when it is within
 * BIKE_STAT_PSD_RTOL of the largest diagonal element: a correlation
 * matrix read back from 17 significant digits, or one of lower rank than
 * its size, factors; one that misses semi-definiteness by more is
 * refused. */
#define BIKE_STAT_PSD_RTOL 1e-9

/* Factors the symmetric positive semi-definite n x n matrix A (row-major;
 * only the lower triangle is read) as A = L L^T, L lower triangular
 * (row-major, n x n; the upper triangle set to 0), by the Cholesky
 * algorithm (Golub & Van Loan, Matrix Computations, 4th ed. 2013,
 * Algorithm 4.2.1) with a pivot within the tolerance above taken as zero
 * and its column of L set to 0 (A of lower rank).  BIKE_EINVAL when A is
 * not semi-definite (a pivot below minus the tolerance) or not finite;
 * *bad (may be NULL) is then the index of the row at fault. */
int bike_stat_cholesky_psd(size_t n, const double *A, double *L,
                           size_t *bad);

#endif
