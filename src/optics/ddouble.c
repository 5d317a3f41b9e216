/* glint optics: the exact-sum fallback of ddouble.h. */
#include "optics/ddouble.h"

#define EXACT_SUM_MAX_TERMS 16

double glint_dd_exact_sum(const double *terms, int n)
{
    /* grow a non-overlapping expansion, components in increasing magnitude */
    double e[EXACT_SUM_MAX_TERMS + 1];
    int m = 0, i, j;
    double sum = 0.0, top = 0.0;
    if (n > EXACT_SUM_MAX_TERMS) n = EXACT_SUM_MAX_TERMS;
    for (i = 0; i < n; i++) {
        double q = terms[i];
        int out = 0;
        for (j = 0; j < m; j++) {
            glint_dd s = glint_dd_two_sum(q, e[j]);
            q = s.hi;
            if (s.lo != 0.0) e[out++] = s.lo; /* zero elimination keeps m <= n */
        }
        if (q != 0.0) e[out++] = q;
        m = out;
    }
    /* smallest first, so the rounding of the tail cannot cancel the head... */
    for (j = 0; j < m; j++) sum += e[j];
    /* ...except in the tie where the tail rounds to minus a one-bit head: the
     * largest component alone then still carries the exact sign */
    if (m > 0) top = e[m - 1];
    if ((top > 0.0 && !(sum > 0.0)) || (top < 0.0 && !(sum < 0.0))) return top;
    return sum;
}
