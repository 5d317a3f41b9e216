#include "geom/sphere.h"

#include <math.h>

int glint_sphere_intersect(glint_vec3 center, double radius, glint_vec3 o, glint_vec3 d,
                           double *t0, double *t1)
{
    glint_vec3 f = glint_vec3_sub(o, center);
    double b = glint_vec3_dot(f, d);
    /* distance from the centre to the ray's line: f minus its component along d */
    glint_vec3 f_perp = glint_vec3_madd(f, d, -b);
    double l_perp = glint_vec3_length(f_perp);
    double disc, h, q, c, lf, ta, tb;

    if (l_perp > radius) return 0;
    disc = (radius - l_perp) * (radius + l_perp);
    h = sqrt(disc);
    /* q has the sign of -b and the larger magnitude: no cancellation */
    q = (b > 0.0) ? -b - h : -b + h;
    lf = glint_vec3_length(f);
    c = (lf - radius) * (lf + radius);
    if (h == 0.0) {
        /* tangent (discriminant exactly 0): one double root q = -b. c / q would round
         * differently from q (c carries the rounding of |f|), giving two "roots" an
         * ulp apart and a hit with cos_i = 1e-16 instead of 0; b == 0 gives +0 (the
         * origin on the sphere, the ray tangent) */
        *t0 = *t1 = q;
        return 2;
    }
    ta = q;
    tb = c / q;
    if (ta < tb) {
        *t0 = ta;
        *t1 = tb;
    } else {
        *t0 = tb;
        *t1 = ta;
    }
    return 2;
}

glint_vec3 glint_sphere_reproject(glint_vec3 center, double radius, glint_vec3 p)
{
    glint_vec3 v = glint_vec3_sub(p, center);
    double len = glint_vec3_length(v);
    if (!(len > 0.0)) return p;
    return glint_vec3_madd(center, v, radius / len);
}
