/* glint optics: Snell's law, refraction, reflection, critical angle.
 * The numerically delicate part, k = cos^2(theta_t), is the compensated kernel of
 * ddouble.h; see HARD_CASES.md H1-H5 for what the naive forms get wrong. */
#include "optics/snell.h"

#include <math.h>

#include "optics/ddouble.h"

/* cos_theta_i outside [0, 1] can only come from rounding in a caller's dot
 * product (or a flipped normal): fold it back so no NaN can appear. */
static double clamp_cos(double c)
{
    c = fabs(c);
    return c > 1.0 ? 1.0 : c;
}

double glint_snell_k(double eta, double cos_theta_i)
{
    /* k = 1 - eta^2 (1 - c^2) is the numerator with n_i = eta, n_t = 1 */
    return glint_dd_k_numerator(eta, 1.0, clamp_cos(cos_theta_i)).hi;
}

bool glint_snell_cos_t(double eta, double cos_theta_i, double *cos_theta_t)
{
    return glint_snell_cos_t_n(eta, 1.0, cos_theta_i, cos_theta_t);
}

bool glint_snell_cos_t_n(double n_i, double n_t, double cos_theta_i,
                         double *cos_theta_t)
{
    double c = clamp_cos(cos_theta_i);
    glint_dd ct;
    /* index matched: no interface, the ray goes straight */
    if (n_i == n_t) {
        *cos_theta_t = c;
        return true;
    }
    if (!glint_dd_cos_t(n_i, n_t, c, &ct)) {
        *cos_theta_t = 0.0;
        return false;
    }
    *cos_theta_t = ct.hi;
    return true;
}

bool glint_snell_theta_t(double n_i, double n_t, double theta_i, double *theta_t)
{
    double s, y;
    glint_dd num;
    if (n_i == n_t) {
        *theta_t = theta_i;
        return true;
    }
    /* n_t sin(theta_t) = n_i sin(theta_i) and n_t cos(theta_t) = sqrt(N) with
     * N = n_t^2 - n_i^2 sin^2(theta_i) compensated; atan2 of the two stays
     * accurate near the critical angle where asin(x ~ 1) loses half the digits */
    s = sin(theta_i);
    num = glint_dd_k_numerator_sin(n_i, n_t, s);
    if (num.hi < 0.0) {
        *theta_t = 0.0;
        return false;
    }
    y = n_i * s;
    *theta_t = atan2(y, glint_dd_sqrt(num).hi);
    return true;
}

bool glint_critical_angle(double n_i, double n_t, double *theta_c)
{
    if (!(n_i > n_t)) {
        *theta_c = 0.0;
        return false;
    }
    /* asin(n_t / n_i) = atan2(n_t, sqrt(n_i^2 - n_t^2)); the difference of squares
     * is factored so that n_i - n_t is exact (Sterbenz) for close indices, where
     * asin of a quotient near 1 would amplify its rounding 40-fold (air/vacuum) */
    *theta_c = atan2(n_t, sqrt((n_i - n_t) * (n_i + n_t)));
    return true;
}

bool glint_critical_cos(double n_i, double n_t, double *cos_theta_c)
{
    if (!(n_i > n_t)) {
        *cos_theta_c = 0.0;
        return false;
    }
    *cos_theta_c = sqrt((n_i - n_t) * (n_i + n_t)) / n_i;
    return true;
}

glint_vec3 glint_reflect(glint_vec3 d, glint_vec3 n)
{
    /* R = D - 2 (D.N) N, the same for either orientation of N */
    return glint_vec3_madd(d, n, -2.0 * glint_vec3_dot(d, n));
}

/* The direction of Snell's law once cos_t is known (or TIR is), shared by both
 * entry points: T = eta D + (eta cos_i - cos_t) N (course notes, N.I = -cos_i). */
static bool refract_with(glint_vec3 d, glint_vec3 n, double eta, double cos_i, bool ok,
                         double cos_t, glint_vec3 *t, double *cos_theta_t)
{
    /* handle total internal reflection: report it, and leave the mirror
     * direction (where all the light goes) rather than a zero vector */
    if (!ok) {
        *t = glint_reflect(d, n);
        if (cos_theta_t) *cos_theta_t = 0.0;
        return false;
    }
    *t = glint_vec3_madd(glint_vec3_scale(d, eta), n, eta * cos_i - cos_t);
    if (cos_theta_t) *cos_theta_t = cos_t;
    return true;
}

bool glint_refract(glint_vec3 d, glint_vec3 n, double eta, glint_vec3 *t,
                   double *cos_theta_t)
{
    double cos_i, cos_t;
    bool ok;
    /* index matched: the direction is d itself, bit for bit */
    if (eta == 1.0) {
        *t = d;
        if (cos_theta_t) *cos_theta_t = clamp_cos(glint_vec3_dot(d, n));
        return true;
    }
    /* a normal on the far side is flipped so the formula sees N.D <= 0 */
    cos_i = glint_vec3_dot(d, n);
    if (cos_i > 0.0) n = glint_vec3_neg(n);
    cos_i = clamp_cos(cos_i);
    ok = glint_snell_cos_t(eta, cos_i, &cos_t);
    return refract_with(d, n, eta, cos_i, ok, cos_t, t, cos_theta_t);
}

/* Refraction from the two indices with cos_t from cos_t_of (compensated or
 * plain): the normal is flipped to face the incident side, n_i == n_t leaves d
 * unchanged bit for bit. */
static inline bool refract_two(glint_vec3 d, glint_vec3 n, double n_i, double n_t,
                               bool (*cos_t_of)(double, double, double, double *),
                               glint_vec3 *t, double *cos_theta_t)
{
    double cos_i, cos_t;
    bool ok;
    if (n_i == n_t) {
        *t = d;
        if (cos_theta_t) *cos_theta_t = clamp_cos(glint_vec3_dot(d, n));
        return true;
    }
    cos_i = glint_vec3_dot(d, n);
    if (cos_i > 0.0) n = glint_vec3_neg(n);
    cos_i = clamp_cos(cos_i);
    ok = cos_t_of(n_i, n_t, cos_i, &cos_t);
    return refract_with(d, n, n_i / n_t, cos_i, ok, cos_t, t, cos_theta_t);
}

bool glint_refract_n(glint_vec3 d, glint_vec3 n, double n_i, double n_t, glint_vec3 *t,
                     double *cos_theta_t)
{
    /* TIR decided from the two indices, as glint_fresnel_exact decides it */
    return refract_two(d, n, n_i, n_t, glint_snell_cos_t_n, t, cos_theta_t);
}

/* ---- textbook forms (render.arithmetic: plain) -------------------------------- */

bool glint_snell_cos_t_plain(double n_i, double n_t, double cos_theta_i, double *cos_theta_t)
{
    double c = clamp_cos(cos_theta_i), eta, k;
    if (n_i == n_t) {
        *cos_theta_t = c;
        return true;
    }
    eta = n_i / n_t;
    k = 1.0 - eta * eta * (1.0 - c * c);
    if (k < 0.0) {
        *cos_theta_t = 0.0;
        return false;
    }
    *cos_theta_t = sqrt(k);
    return true;
}

bool glint_refract_plain(glint_vec3 d, glint_vec3 n, double n_i, double n_t, glint_vec3 *t,
                         double *cos_theta_t)
{
    return refract_two(d, n, n_i, n_t, glint_snell_cos_t_plain, t, cos_theta_t);
}
