/* glint geometry: the plane and its half-space (see plane.h). */
#include "geom/plane.h"

#include <math.h>

int glint_plane_boundaries(const struct glint_plane *s,
                           struct glint_boundary out[GLINT_BOUNDARIES_MAX])
{
    out[0] = glint_boundary_make(GLINT_BOUNDARY_PLANE, s->normal, s->offset);
    return 1;
}

/* A ball lies below the plane iff its top, n.c + r, is at most the offset; a
 * half-space of the same orientation lies in this one iff its offset is lower
 * (the planes are known not to cross, so "same orientation" is n1.n2 > 0). */
enum glint_region glint_plane_region_around(const struct glint_plane *s,
                                            const struct glint_boundary *hull)
{
    if (hull->kind == GLINT_BOUNDARY_PLANE)
        return glint_vec3_dot(s->normal, hull->c) > 0.0 && hull->r < s->offset
                   ? GLINT_REGION_SOLID
                   : GLINT_REGION_OUTSIDE;
    return glint_vec3_dot(s->normal, hull->c) + hull->r <= s->offset ? GLINT_REGION_SOLID
                                                                     : GLINT_REGION_OUTSIDE;
}
