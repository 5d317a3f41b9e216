/* glint geometry: the solid sphere (see sphere.h). */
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

/* The box [c - r, c + r] per axis, about the centre. */
void glint_sphere_bounds(const struct glint_sphere *s, struct glint_bounds *b)
{
    glint_vec3 c = s->center;
    double r = s->radius;
    b->lo = glint_vec3_make(c.x - r, c.y - r, c.z - r);
    b->hi = glint_vec3_make(c.x + r, c.y + r, c.z + r);
    b->centroid = c;
    b->magnitude = glint_vec3_max_abs(c) + r;
}

int glint_sphere_boundaries(const struct glint_sphere *s,
                            struct glint_boundary out[GLINT_BOUNDARIES_MAX])
{
    out[0] = glint_boundary_make(GLINT_BOUNDARY_SPHERE, s->center, s->radius);
    return 1;
}

/* A ball of radius r at distance d from the centre lies in this ball iff
 * d + r <= radius; no half-space fits in a ball. */
enum glint_region glint_sphere_region_around(const struct glint_sphere *s,
                                             const struct glint_boundary *hull)
{
    double d;
    if (hull->kind != GLINT_BOUNDARY_SPHERE) return GLINT_REGION_OUTSIDE;
    d = glint_vec3_length(glint_vec3_sub(hull->c, s->center));
    return d + hull->r > s->radius ? GLINT_REGION_OUTSIDE : GLINT_REGION_SOLID;
}
