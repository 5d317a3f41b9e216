/* glint validation: high-precision references (MPFR, GLINT_REF_PRECISION bits).
 * Everything is evaluated on the exact double inputs; results come back as a
 * head and a tail (hi + lo, hi = the correctly rounded double) so that an error
 * of a double result can be measured to a fraction of an ulp. Not thread-safe
 * (the suites are single-threaded; the working variables are static). */
#ifndef GLINT_VALIDATION_REF_MPFR_H
#define GLINT_VALIDATION_REF_MPFR_H

#include <stdbool.h>

/* 256 bits: the exact numerator N = n_t^2 - n_i^2 + n_i^2 c^2 of two doubles
 * needs at most about 2 x 106 bits when c is not tiny, so its sign is exact, and
 * every derived quantity is then correct far beyond double precision. */
#define GLINT_REF_PRECISION 256
/* The angle references (sin, asin) need about 2^-110 relative, the conditioning
 * of asin next to 1 included (1/cos_t <= 2^27 at one ulp from the critical
 * angle): 128 bits give 2^-100 there and make MPFR's sin/asin 3x faster. */
#define GLINT_REF_ANGLE_PRECISION 128

struct glint_ref {
    double hi, lo;
};

struct glint_ref_fresnel {
    int k_sign;                 /* sign of the exact k: -1 TIR, 0 exactly critical, 1 */
    double k;                   /* k = 1 - (n_i/n_t)^2 (1 - c^2), rounded */
    struct glint_ref cos_t;     /* 0 under TIR */
    struct glint_ref rs, rp, r, t;
};

void glint_ref_fresnel(double n_i, double n_t, double cos_i, struct glint_ref_fresnel *out);

/* theta_t = asin((n_i / n_t) sin theta_i); false when the argument exceeds 1. */
bool glint_ref_theta_t(double n_i, double n_t, double theta_i, struct glint_ref *theta_t);

/* n_i sin(theta_i) - n_t sin(theta_t), evaluated exactly on the doubles. */
double glint_ref_snell_residual(double n_i, double n_t, double theta_i, double theta_t);

/* Both at once (one sine of theta_i): the reference theta_t (false under TIR)
 * and the residual of the computed angle theta_t_got. */
bool glint_ref_snell(double n_i, double n_t, double theta_i, double theta_t_got,
                     struct glint_ref *theta_t, double *residual);

/* asin(n_t / n_i) and sqrt(1 - (n_t/n_i)^2), n_i > n_t. */
void glint_ref_critical(double n_i, double n_t, struct glint_ref *theta_c,
                        struct glint_ref *cos_c);

/* exp(-sigma d) and 1 - exp(-sigma d) with the exact product. */
void glint_ref_beer(double sigma, double d, struct glint_ref *t, struct glint_ref *a);

/* Error of x in ulps of the reference: |x - (hi + lo)| / ulp(max(|hi|, floor)).
 * abs_floor > 0 gives an absolute floor for values that are ~0 (see the callers'
 * named constants); abs_floor = 0 measures purely relative error. Infinite if x is
 * NaN or infinite and the reference is finite. */
double glint_ref_ulps(double x, struct glint_ref ref, double abs_floor);

/* ulp(x) for a double: spacing of doubles at |x| (2^-1074 for subnormals and 0). */
double glint_ref_ulp_of(double x);

/* Sign of the exact n_t^2 - n_i^2 s^2 for the double s (= sin theta_i as libm
 * returned it): -1 means total internal reflection for that s. */
int glint_ref_k_sign_sin(double n_i, double n_t, double s);

#endif
