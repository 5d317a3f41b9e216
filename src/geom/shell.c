/* glint geometry: the shell (see shell.h). */
#include "geom/shell.h"

#include <math.h>

void glint_shell_bounds(const struct glint_shell *s, struct glint_bounds *b)
{
    struct glint_sphere outer;
    outer.center = s->center;
    outer.radius = s->radius;
    glint_sphere_bounds(&outer, b);
}

int glint_shell_boundaries(const struct glint_shell *s,
                           struct glint_boundary out[GLINT_BOUNDARIES_MAX])
{
    out[0] = glint_boundary_make(GLINT_BOUNDARY_SPHERE, s->center, s->radius);
    out[1] = glint_boundary_make(GLINT_BOUNDARY_SPHERE, s->center, glint_shell_inner_radius(s));
    return 2;
}

/* A ball at distance d with radius r: in the cavity iff d + r <= the inner
 * radius, else in the solid iff d + r <= the outer radius (the surfaces do not
 * cross, so a ball not in the cavity but within the outer sphere is in the
 * wall). No half-space fits. */
enum glint_region glint_shell_region_around(const struct glint_shell *s,
                                            const struct glint_boundary *hull)
{
    double d;
    if (hull->kind != GLINT_BOUNDARY_SPHERE) return GLINT_REGION_OUTSIDE;
    d = glint_vec3_length(glint_vec3_sub(hull->c, s->center));
    if (d + hull->r > s->radius) return GLINT_REGION_OUTSIDE;
    if (d + hull->r <= glint_shell_inner_radius(s)) return GLINT_REGION_CAVITY;
    return GLINT_REGION_SOLID;
}
