/* glint optics: the exact-sum fallback of ddouble.h. */
#include "optics/ddouble.h"

#define EXACT_SUM_MAX_TERMS 16

glint_dd glint_dd_exact_sum(const double *terms, int n)
{
    /* grow a non-overlapping expansion, components in increasing magnitude */
    double e[EXACT_SUM_MAX_TERMS + 1];
    int m = 0, i, j;
    double tail = 0.0, top;
    glint_dd r;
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
    if (m == 0) return glint_dd_make(0.0, 0.0);
    /* the tail, smallest first, is below one unit of the head's last bit, so
     * head + tail keeps the head's sign; TwoSum renormalises */
    top = e[m - 1];
    for (j = 0; j < m - 1; j++) tail += e[j];
    r = glint_dd_two_sum(top, tail);
    if ((top > 0.0 && !(r.hi > 0.0)) || (top < 0.0 && !(r.hi < 0.0)))
        return glint_dd_make(top, 0.0); /* tie: the tail rounded to minus a one-bit head */
    return r;
}
