/* hurwitz_tmpl.h: the Routh-Hurwitz (Lienard-Chipart) conditions of a real
 * quartic and its shift s -> s + t, written once for any scalar type (a
 * private template of the core, as model_tmpl.h is).
 *
 * numeric.c includes it with TS = double (bike_num_hurwitz4,
 * bike_num_shift4, and through them the polynomial conditions of the
 * exact margin set in eig.c); sens.c includes it with its dual numbers
 * (the derivatives of the margin set's ends).  Every operation is written
 * through the macros in the order of evaluation of the plain C expression
 * it stands for, so that the double instance rounds as the expression
 * written with operators.
 *
 * Define before including (all are #undef'd at the end):
 *   TS           the scalar type
 *   TFN(name)    the name of an instantiated function
 *   T_ADD(a, b), T_SUB(a, b), T_MUL(a, b)
 */

/* The conditions of a[0..4] (a[i]: coefficient of s^i) in the order of
 * bike_numeric.h: a0, a1, a2, a3 and
 *     D3 = a1 a2 a3 - a4 a1^2 - a0 a3^2
 * (Gantmacher 1959, The Theory of Matrices, Vol. 2, Ch. XV, Sec. 13). */
static void TFN(hurwitz4)(const TS a[5], TS c[5])
{
    c[0] = a[0];
    c[1] = a[1];
    c[2] = a[2];
    c[3] = a[3];
    c[4] = T_SUB(T_SUB(T_MUL(T_MUL(a[1], a[2]), a[3]),
                       T_MUL(T_MUL(a[4], a[1]), a[1])),
                 T_MUL(T_MUL(a[0], a[3]), a[3]));
}

/* In place, the coefficients of p(s + t): the Taylor shift by repeated
 * synthetic division (Horner; Knuth, TAOCP Vol. 2, 3rd ed., Sec. 4.6.4):
 * for i = 0 .. 3, for j = 3 down to i, a[j] += t a[j + 1]. */
static void TFN(shift4)(TS a[5], TS t)
{
    int i, j;

    for (i = 0; i < 4; i++) {
        for (j = 3; j >= i; j--) {
            a[j] = T_ADD(a[j], T_MUL(t, a[j + 1]));
        }
    }
}

#undef TS
#undef TFN
#undef T_ADD
#undef T_SUB
#undef T_MUL
