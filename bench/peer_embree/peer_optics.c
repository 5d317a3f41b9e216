/* peer_embree optics: the textbook formulas an Embree user would write (plain
 * double arithmetic, no compensation). They decide total internal reflection
 * as glint does up to rounding at the critical angle, which moves a ray count only
 * for the rare ray within an ulp of it. */
#include <math.h>

#include "peer.h"

vec3 peer_reflect(vec3 d, vec3 n)
{
    return glint_vec3_madd(d, n, -2.0 * glint_vec3_dot(d, n));
}

static double clamp01(double c)
{
    return c < 0.0 ? 0.0 : (c > 1.0 ? 1.0 : c);
}

/* cos^2 of the transmitted angle, 1 - eta^2 (1 - cos_i^2); negative under TIR. */
static double cos2_t(double n_i, double n_t, double cos_i)
{
    double eta = n_i / n_t;
    return 1.0 - eta * eta * (1.0 - cos_i * cos_i);
}

int peer_refract(vec3 d, vec3 n, double n_i, double n_t, vec3 *t)
{
    double eta = n_i / n_t, cos_i, k;
    if (n_i == n_t) { /* no interface: straight on, bit for bit */
        *t = d;
        return 1;
    }
    cos_i = clamp01(-glint_vec3_dot(d, n));
    k = cos2_t(n_i, n_t, cos_i);
    if (k < 0.0) return 0;
    /* T = eta D + (eta cos_i - cos_t) N */
    *t = glint_vec3_madd(glint_vec3_scale(d, eta), n, eta * cos_i - sqrt(k));
    return 1;
}

static double schlick(double r0, double c)
{
    double m = 1.0 - c, m2 = m * m;
    return r0 + (1.0 - r0) * m2 * m2 * m;
}

/* R of the material's Fresnel mode at n_i -> n_t; 0 at an index-matched crossing,
 * 1 under total internal reflection for the modes that know about it. */
double peer_fresnel_r(enum peer_fresnel mode, double n_i, double n_t, double cos_i)
{
    double q = (n_i - n_t) / (n_i + n_t), r0 = q * q, k, cos_t, rs, rp;
    if (mode == PEER_FR_NONE || n_i == n_t) return 0.0;
    cos_i = clamp01(cos_i);
    if (mode == PEER_FR_CONSTANT) return r0;
    if (mode == PEER_FR_SCHLICK || (mode == PEER_FR_SCHLICK2 && n_i <= n_t))
        return schlick(r0, cos_i);
    k = cos2_t(n_i, n_t, cos_i);
    if (k < 0.0) return 1.0;
    cos_t = sqrt(k);
    if (mode == PEER_FR_SCHLICK2) return schlick(r0, cos_t);
    rs = (n_i * cos_i - n_t * cos_t) / (n_i * cos_i + n_t * cos_t);
    rp = (n_i * cos_t - n_t * cos_i) / (n_i * cos_t + n_t * cos_i);
    return 0.5 * (rs * rs + rp * rp);
}

static double beer1(double sigma, double distance)
{
    /* no absorber transmits everything, even over an infinite path (0 * inf) */
    if (sigma == 0.0 || distance == 0.0) return 1.0;
    return exp(-sigma * distance);
}

vec3 peer_beer(vec3 sigma, double distance)
{
    return glint_vec3_make(beer1(sigma.x, distance), beer1(sigma.y, distance),
                           beer1(sigma.z, distance));
}
