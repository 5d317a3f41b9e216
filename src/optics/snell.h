/* glint optics: Snell's law, refraction, reflection, critical angle.
 * Pure functions, the single source of truth for the tracer, the CSV export and
 * the validation suites. Conventions (pbrt's scattering.h):
 *   eta = n_i / n_t (incident index over transmitted index);
 *   cos_theta_i >= 0 is the cosine between the incident ray reversed and the
 *   normal on the incident side. */
#ifndef GLINT_SNELL_H
#define GLINT_SNELL_H

#include <stdbool.h>

#include "util/vec3.h"

/* k = 1 - eta^2 (1 - cos_theta_i^2) = cos^2(theta_t), computed in a compensated
 * form (error-free products) so that its sign is right to the last bit near the
 * critical angle, where the naive and single-fma forms cancel catastrophically. */
double glint_snell_k(double eta, double cos_theta_i);

/* cos(theta_t) for the given eta and cos_theta_i in [0,1]. Returns false under
 * total internal reflection (k < 0), leaving *cos_theta_t = 0. eta == 1 gives
 * cos_theta_t == cos_theta_i exactly. Never NaN for inputs in range. */
bool glint_snell_cos_t(double eta, double cos_theta_i, double *cos_theta_t);

/* Transmitted angle in radians for theta_i in radians; false under TIR. */
bool glint_snell_theta_t(double n_i, double n_t, double theta_i, double *theta_t);

/* Critical angle asin(n_t / n_i) in radians; false when n_i <= n_t (none). */
bool glint_critical_angle(double n_i, double n_t, double *theta_c);

/* Perfect mirror direction R = D - 2 (D.N) N for unit incident direction d and
 * unit normal n (either orientation). */
glint_vec3 glint_reflect(glint_vec3 d, glint_vec3 n);

/* Refracted direction for unit incident direction d and unit normal n facing the
 * incident side (dot(d, n) <= 0), with eta = n_i / n_t:
 *   T = eta d + (eta cos_i - cos_t) n.
 * Returns false under total internal reflection (no zero-length vector is ever
 * produced). When eta == 1 the direction is d unchanged, bit for bit.
 * *cos_theta_t may be NULL. */
bool glint_refract(glint_vec3 d, glint_vec3 n, double eta, glint_vec3 *t,
                   double *cos_theta_t);

/* glint_refract with the two indices instead of their rounded ratio: total internal
 * reflection and cos_t are decided exactly as the Fresnel functions decide them
 * (glint_snell_cos_t_n), so the tracer never refracts where exact Fresnel says TIR.
 * n_i == n_t leaves d unchanged, bit for bit. */
bool glint_refract_n(glint_vec3 d, glint_vec3 n, double n_i, double n_t, glint_vec3 *t,
                     double *cos_theta_t);

/* cos(theta_t) from the two indices themselves (no rounded eta): what the Fresnel
 * functions use. false under total internal reflection (exactly when the exact
 * k = 1 - (n_i/n_t)^2 (1 - cos_theta_i^2) is negative), leaving *cos_theta_t = 0;
 * n_i == n_t gives cos_theta_t == cos_theta_i exactly. */
bool glint_snell_cos_t_n(double n_i, double n_t, double cos_theta_i,
                         double *cos_theta_t);

/* Cosine of the critical angle, sqrt(n_i^2 - n_t^2) / n_i, without going through
 * an angle; false when n_i <= n_t (no critical angle). */
bool glint_critical_cos(double n_i, double n_t, double *cos_theta_c);

#endif
