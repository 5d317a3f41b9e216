/* glint optics: Fresnel reflectance of a dielectric interface.
 * Indices are passed separately (n_i incident side, n_t transmitted side) so that
 * n_i == n_t is detected exactly (R = 0, T = 1). cos_theta_i in [0,1]. */
#ifndef GLINT_FRESNEL_H
#define GLINT_FRESNEL_H

#include <stdbool.h>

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

#endif
