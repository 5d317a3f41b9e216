/* glint geometry: the plane and its half-space (see plane.h). */
#include "geom/plane.h"

#include <math.h>

#include "geom/shape.h"

static bool bounds(const struct glint_shape *s, struct glint_bounds *b)
{
    (void)s;
    (void)b;
    return false; /* unbounded: the hierarchy tests it on every ray */
}

static double extent(const struct glint_shape *s)
{
    (void)s;
    return HUGE_VAL;
}

static int boundaries(const struct glint_shape *s, struct glint_boundary out[GLINT_BOUNDARIES_MAX])
{
    out[0] = glint_boundary_make(GLINT_BOUNDARY_PLANE, s->plane.normal, s->plane.offset);
    return 1;
}

/* A ball lies below the plane iff its top, n.c + r, is at most the offset (a
 * solid iff its support along n is); a
 * half-space of the same orientation lies in this one iff its offset is lower
 * (the planes are known not to cross, so "same orientation" is n1.n2 > 0). */
static enum glint_region region_around(const struct glint_shape *s,
                                       const struct glint_boundary *hull)
{
    const struct glint_plane *p = &s->plane;
    bool inside = hull->kind == GLINT_BOUNDARY_PLANE
                      ? glint_vec3_dot(p->normal, hull->c) > 0.0 && hull->r < p->offset
                  : hull->kind == GLINT_BOUNDARY_SOLID
                      ? glint_shape_support(hull->solid, p->normal) <= p->offset
                      : glint_vec3_dot(p->normal, hull->c) + hull->r <= p->offset;
    return inside ? GLINT_REGION_SOLID : GLINT_REGION_OUTSIDE;
}

const struct glint_shape_class glint_plane_class = {
    "plane", false, bounds, extent, boundaries, region_around,
    NULL, NULL, NULL, NULL, /* not a convex solid */
};
