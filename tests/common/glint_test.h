/* glint test helpers on top of cmocka. cmocka 1.1.5's assert_float_equal works in
 * single precision (its arguments are floats), which would hide any error below
 * ~1e-7; glint's checks are in double precision, so use these instead. */
#ifndef GLINT_TEST_H
#define GLINT_TEST_H

#include <math.h>

/* |a - b| <= tol in double precision, printing both values to 17 digits. */
#define glint_assert_near(a, b, tol)                                                      \
    do {                                                                                  \
        double glint_a_ = (a), glint_b_ = (b), glint_t_ = (tol);                          \
        if (!(fabs(glint_a_ - glint_b_) <= glint_t_))                                     \
            fail_msg("%s = %.17g, expected %s = %.17g within %.3g (off by %.3g)", #a,     \
                     glint_a_, #b, glint_b_, glint_t_, fabs(glint_a_ - glint_b_));        \
    } while (0)

#endif
