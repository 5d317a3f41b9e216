/* glint geometry: the open cone (see cone.h): its class, the cold operations. */
#include "geom/cone.h"

#include <math.h>

#include "geom/shape.h"

/* The box of the two rim circles: a circle of radius r about c with unit
 * normal a reaches r sqrt(1 - a_i^2) from c along axis i (exact). */
static bool bounds(const struct glint_shape *s, struct glint_bounds *b)
{
    const struct glint_cone *c = s->cone;
    glint_vec3 a = glint_vec3_normalize(glint_vec3_sub(c->apex, c->base));
    glint_vec3 e = glint_vec3_make(sqrt(fmax(0.0, 1.0 - a.x * a.x)), sqrt(fmax(0.0, 1.0 - a.y * a.y)),
                                   sqrt(fmax(0.0, 1.0 - a.z * a.z)));
    glint_vec3 e0 = glint_vec3_scale(e, c->r0), e1 = glint_vec3_scale(e, c->r1);
    glint_vec3 lo0 = glint_vec3_sub(c->base, e0), hi0 = glint_vec3_add(c->base, e0);
    glint_vec3 lo1 = glint_vec3_sub(c->apex, e1), hi1 = glint_vec3_add(c->apex, e1);
    b->lo = glint_vec3_make(fmin(lo0.x, lo1.x), fmin(lo0.y, lo1.y), fmin(lo0.z, lo1.z));
    b->hi = glint_vec3_make(fmax(hi0.x, hi1.x), fmax(hi0.y, hi1.y), fmax(hi0.z, hi1.z));
    b->centroid = glint_vec3_scale(glint_vec3_add(c->base, c->apex), 0.5);
    b->magnitude = fmax(glint_vec3_max_abs(b->lo), glint_vec3_max_abs(b->hi));
    return true;
}

/* A ball about the midpoint of the axis holding both rims. */
static double extent(const struct glint_shape *s)
{
    const struct glint_cone *c = s->cone;
    double half = 0.5 * glint_vec3_length(glint_vec3_sub(c->apex, c->base));
    return sqrt(half * half + fmax(c->r0, c->r1) * fmax(c->r0, c->r1));
}

static int boundaries(const struct glint_shape *s, struct glint_boundary out[GLINT_BOUNDARIES_MAX])
{
    glint_vec3 m = glint_vec3_scale(glint_vec3_add(s->cone->base, s->cone->apex), 0.5);
    out[0] = glint_boundary_make(GLINT_BOUNDARY_SPHERE, m, extent(s));
    return 1;
}

const struct glint_shape_class glint_cone_class = {
    "cone", false, bounds, extent, boundaries, glint_shape_region_around_none,
    NULL, NULL, NULL, NULL, /* not a convex solid */
};
