/* glint public API: the optics functions, the single source of truth for glint's
 * tracer, its GLSL constants, its CSV curves and its validation suites (which check
 * every one of them against MPFR references: validation/README.md). Pure functions:
 * no allocation, no state, safe from any thread. Link with -lglint (pkg-config
 * glint, or find_package(glint) and glint::glint).
 *
 * Conventions (pbrt's scattering.h): n_i is the index on the incident side, n_t on
 * the transmitted side, eta = n_i / n_t; cos_theta_i >= 0 is the cosine between the
 * reversed incident ray and the normal on the incident side. The two-index forms
 * (glint_refract_n, glint_snell_cos_t_n, the Fresnel functions) decide total
 * internal reflection from the indices themselves, as the tracer does. */
#ifndef GLINT_OPTICS_H
#define GLINT_OPTICS_H

#include <stdbool.h>

#include "glint/vec3.h"

#ifdef __cplusplus
extern "C" {
#endif

/* ---- Snell's law, refraction, reflection, critical angle ---- */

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

/* ---- Fresnel reflectance of a dielectric interface ----
 * Indices are passed separately (n_i incident side, n_t transmitted side) so that
 * n_i == n_t is detected exactly (R = 0, T = 1). cos_theta_i in [0,1]. */

struct glint_fresnel {
    double rs, rp;      /* s- and p-polarised reflectances */
    double r;           /* unpolarised (rs + rp) / 2 */
    double t;           /* transmittance 1 - r, computed directly (not as 1 - r) */
    double cos_theta_t; /* 0 under TIR */
    bool tir;           /* total internal reflection: r = rs = rp = 1, t = 0 */
};

/* Exact Fresnel equations of the course notes, numerically careful near
 * grazing incidence and the critical angle. */
void glint_fresnel_exact(double n_i, double n_t, double cos_theta_i,
                         struct glint_fresnel *out);

/* R0 = ((n_i - n_t) / (n_i + n_t))^2, reflectance at normal incidence. */
double glint_fresnel_r0(double n_i, double n_t);

/* Schlick (1994): R0 + (1 - R0)(1 - cos_theta_i)^5. */
double glint_fresnel_schlick(double n_i, double n_t, double cos_theta_i);

/* Schlick with cos_theta_t when n_i > n_t, and 1 under TIR (course notes). */
double glint_fresnel_schlick2(double n_i, double n_t, double cos_theta_i);

/* ---- textbook forms (render.arithmetic: plain) ----
 * The same quantities as the textbooks write them, in plain double: the price
 * of the compensated forms above is measured against these (glint cost, knob
 * arithmetic). They lose digits where the compensated forms keep them: cos_t
 * near the critical angle (1 - eta^2 sin^2 cancels), and so everything built
 * on it. n_i == n_t keeps the exact index-matched shortcuts. */
/* cos_t = sqrt(1 - eta^2 (1 - cos_i^2)), eta = n_i / n_t; false under TIR (the
 * rounded k < 0), leaving *cos_theta_t = 0. */
bool glint_snell_cos_t_plain(double n_i, double n_t, double cos_theta_i,
                             double *cos_theta_t);
/* glint_refract_n with the plain cos_t: T = eta D + (eta cos_i - cos_t) N. */
bool glint_refract_plain(glint_vec3 d, glint_vec3 n, double n_i, double n_t, glint_vec3 *t,
                         double *cos_theta_t);
/* The Fresnel equations with the plain cos_t: R_s = ((n_i c_i - n_t c_t) /
 * (n_i c_i + n_t c_t))^2, R_p = ((n_t c_i - n_i c_t) / (n_t c_i + n_i c_t))^2,
 * R = (R_s + R_p) / 2, T = 1 - R. */
void glint_fresnel_exact_plain(double n_i, double n_t, double cos_theta_i,
                               struct glint_fresnel *out);
/* Schlick with the plain cos_t (glint_fresnel_schlick2 otherwise). Schlick with
 * cos_i and R0 are textbook forms already and serve both arithmetics. */
double glint_fresnel_schlick2_plain(double n_i, double n_t, double cos_theta_i);
/* ---- Beer-Lambert absorption I = I0 exp(-c x) ---- */

/* exp(-sigma * distance); underflows cleanly to 0 (never NaN) for huge depths.
 * sigma >= 0 per scene unit, distance >= 0 (an infinite distance gives 0 for
 * sigma > 0 and 1 for sigma == 0). */
double glint_beer_transmittance(double sigma, double distance);

/* 1 - exp(-sigma * distance), computed as -expm1(-x) so tiny depths keep their
 * relative precision. */
double glint_beer_absorbance(double sigma, double distance);

/* Per-channel transmittance for an absorption colour (c_R, c_G, c_B). */
glint_vec3 glint_beer_transmittance3(glint_vec3 sigma, double distance);

#ifdef __cplusplus
}
#endif

#endif
