/* model.c: benchmark parameters -> M, C1, K0, K2; A(v), B; the
 * characteristic polynomial.
 *
 * The matrix formulas are Meijaard, Papadopoulos, Ruina & Schwab (2007),
 * Proc. R. Soc. A 463:1955-1982, Appendix A (eqs. A1-A24), in the form the
 * seed lab gives them (compute_benchmark_bicycle_matrices.m).
 */
#include "bike_model.h"

#include <math.h>
#include <string.h>

int bike_model_from_params(const bike_params *p, bike_model *m,
                           bike_err *err)
{
    double mT, xT, zT, ITxx, ITxz, ITzz, IRzz, IFzz;
    double mA, xA, zA, IAxx, IAxz, IAzz, uA, IAll, IAlx, IAlz;
    double mu, SR, SF, ST, SA, sl, cl, det;

    sl = sin(p->lambda);
    cl = cos(p->lambda);

    /* A1-A3: total mass and mass centre. */
    mT = p->mR + p->mB + p->mH + p->mF;
    if (!(mT > 0.0)) {
        return bike_err_set(err, BIKE_EINVAL,
                            "\"mB\": the total mass must be > 0");
    }
    xT = (p->xB * p->mB + p->xH * p->mH + p->w * p->mF) / mT;
    zT = (-p->rR * p->mR + p->zB * p->mB + p->zH * p->mH - p->rF * p->mF) /
         mT;

    /* A4-A6: total inertia about the rear contact point. Wheels are
     * symmetric: IRzz = IRxx, IFzz = IFxx. */
    IRzz = p->IRxx;
    IFzz = p->IFxx;
    ITxx = p->IRxx + p->IBxx + p->IHxx + p->IFxx + p->mR * p->rR * p->rR +
           p->mB * p->zB * p->zB + p->mH * p->zH * p->zH +
           p->mF * p->rF * p->rF;
    ITxz = p->IBxz + p->IHxz - p->mB * p->xB * p->zB -
           p->mH * p->xH * p->zH + p->mF * p->w * p->rF;
    ITzz = IRzz + p->IBzz + p->IHzz + IFzz + p->mB * p->xB * p->xB +
           p->mH * p->xH * p->xH + p->mF * p->w * p->w;

    /* A7-A12: the front assembly A = H + F. */
    mA = p->mH + p->mF;
    if (mA > 0.0) {
        xA = (p->xH * p->mH + p->w * p->mF) / mA;
        zA = (p->zH * p->mH - p->rF * p->mF) / mA;
    } else {
        xA = p->w; /* massless front: the location does not matter */
        zA = -p->rF;
    }
    IAxx = p->IHxx + p->IFxx + p->mH * (p->zH - zA) * (p->zH - zA) +
           p->mF * (p->rF + zA) * (p->rF + zA);
    IAxz = p->IHxz - p->mH * (p->xH - xA) * (p->zH - zA) +
           p->mF * (p->w - xA) * (p->rF + zA);
    IAzz = p->IHzz + IFzz + p->mH * (p->xH - xA) * (p->xH - xA) +
           p->mF * (p->w - xA) * (p->w - xA);
    /* A13-A16: offset of A's mass centre from the steer axis, and its
     * inertias about the steer axis. */
    uA = (xA - p->w - p->c) * cl - zA * sl;
    IAll = mA * uA * uA + IAxx * sl * sl + 2.0 * IAxz * sl * cl +
           IAzz * cl * cl;
    IAlx = -mA * uA * zA + IAxx * sl + IAxz * cl;
    IAlz = mA * uA * xA + IAxz * sl + IAzz * cl;

    /* A17-A20: trail ratio and gyrostatic coefficients. A skate (zero
     * radius) has no spin inertia, so its gyrostatic term is zero. */
    mu = p->c / p->w * cl;
    SR = (p->rR > 0.0) ? (p->IRyy / p->rR) : 0.0;
    SF = (p->rF > 0.0) ? (p->IFyy / p->rF) : 0.0;
    ST = SR + SF;
    SA = mA * uA + mu * mT * xT;

    /* A21-A24. */
    m->M[0] = ITxx;
    m->M[1] = IAlx + mu * ITxz;
    m->M[2] = m->M[1];
    m->M[3] = IAll + 2.0 * mu * IAlz + mu * mu * ITzz;

    m->K0[0] = mT * zT;
    m->K0[1] = -SA;
    m->K0[2] = -SA;
    m->K0[3] = -SA * sl;

    m->K2[0] = 0.0;
    m->K2[1] = (ST - mT * zT) / p->w * cl;
    m->K2[2] = 0.0;
    m->K2[3] = (SA + SF * sl) / p->w * cl;

    m->C1[0] = 0.0;
    m->C1[1] = mu * ST + SF * cl + ITxz / p->w * cl - mu * mT * zT;
    m->C1[2] = -(mu * ST + SF * cl);
    m->C1[3] = IAlz / p->w * cl + mu * (SA + ITzz / p->w * cl);

    m->g = p->g;

    {
        size_t i;
        for (i = 0; i < 4; i++) {
            if (!isfinite(m->M[i]) || !isfinite(m->C1[i]) ||
                !isfinite(m->K0[i]) || !isfinite(m->K2[i])) {
                return bike_err_set(err, BIKE_EINVAL,
                                    "\"rR\": the model matrices are not "
                                    "finite (a wheel radius too small for "
                                    "its spin inertia, or values too "
                                    "large)");
            }
        }
    }
    det = m->M[0] * m->M[3] - m->M[1] * m->M[2];
    if (!(m->M[0] > 0.0) || !(det > 1e-14 * m->M[0] * m->M[0]) ||
        !isfinite(det)) {
        return bike_err_set(err, BIKE_EINVAL,
                            "\"IHxx\": the mass matrix M is singular or not "
                            "positive definite (det M = %.3g); the front "
                            "frame needs mass or inertia about the steer "
                            "axis",
                            det);
    }
    m->Minv[0] = m->M[3] / det;
    m->Minv[1] = -m->M[1] / det;
    m->Minv[2] = -m->M[2] / det;
    m->Minv[3] = m->M[0] / det;
    return BIKE_OK;
}

void bike_model_A(const bike_model *m, double v, double A[16])
{
    double K[4], C[4];
    size_t i, j, k;

    for (i = 0; i < 4; i++) {
        K[i] = m->g * m->K0[i] + v * v * m->K2[i];
        C[i] = v * m->C1[i];
    }
    memset(A, 0, 16 * sizeof(double));
    A[0 * 4 + 2] = 1.0;
    A[1 * 4 + 3] = 1.0;
    for (i = 0; i < 2; i++) {
        for (j = 0; j < 2; j++) {
            double sk = 0.0, sc = 0.0;
            for (k = 0; k < 2; k++) {
                sk += m->Minv[i * 2 + k] * K[k * 2 + j];
                sc += m->Minv[i * 2 + k] * C[k * 2 + j];
            }
            A[(2 + i) * 4 + j] = -sk;
            A[(2 + i) * 4 + 2 + j] = -sc;
        }
    }
}

void bike_model_B(const bike_model *m, double B[8])
{
    memset(B, 0, 8 * sizeof(double));
    B[2 * 2 + 0] = m->Minv[0];
    B[2 * 2 + 1] = m->Minv[1];
    B[3 * 2 + 0] = m->Minv[2];
    B[3 * 2 + 1] = m->Minv[3];
}

/* det([[a11 s^2 + b11 s + k11, a12 s^2 + b12 s + k12],
 *      [a21 s^2 + b21 s + k21, a22 s^2 + b22 s + k22]]) expanded. */
void bike_model_charpoly_v(const bike_model *m, double P[BIKE_CHARPOLY_NCOEF])
{
    const double *a = m->M, *b = m->C1;
    double k0[4], k2[4];
    size_t i;

    for (i = 0; i < 4; i++) {
        k0[i] = m->g * m->K0[i];
        k2[i] = m->K2[i];
    }
    P[0] = a[0] * a[3] - a[1] * a[2];
    P[1] = a[0] * b[3] + b[0] * a[3] - a[1] * b[2] - b[1] * a[2];
    /* s^2: a11 k22 + b11 b22 + k11 a22 - a12 k21 - b12 b21 - k12 a21 */
    P[2] = a[0] * k0[3] + k0[0] * a[3] - a[1] * k0[2] - k0[1] * a[2];
    P[3] = a[0] * k2[3] + k2[0] * a[3] - a[1] * k2[2] - k2[1] * a[2] +
           b[0] * b[3] - b[1] * b[2];
    /* s^1: b11 k22 + k11 b22 - b12 k21 - k12 b21 */
    P[4] = b[0] * k0[3] + k0[0] * b[3] - b[1] * k0[2] - k0[1] * b[2];
    P[5] = b[0] * k2[3] + k2[0] * b[3] - b[1] * k2[2] - k2[1] * b[2];
    /* s^0: det(k0 + v^2 k2) */
    P[6] = k0[0] * k0[3] - k0[1] * k0[2];
    P[7] = k0[0] * k2[3] + k2[0] * k0[3] - k0[1] * k2[2] - k2[1] * k0[2];
    P[8] = k2[0] * k2[3] - k2[1] * k2[2];
}

void bike_model_charpoly(const bike_model *m, double v, double a[5])
{
    double P[BIKE_CHARPOLY_NCOEF];
    double v2 = v * v;

    bike_model_charpoly_v(m, P);
    a[4] = P[0];
    a[3] = v * P[1];
    a[2] = P[2] + P[3] * v2;
    a[1] = v * (P[4] + P[5] * v2);
    a[0] = P[6] + (P[7] + P[8] * v2) * v2;
}
