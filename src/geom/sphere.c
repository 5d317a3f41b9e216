/* glint geometry: the solid sphere (see sphere.h). */
#include "geom/sphere.h"

#include <math.h>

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
