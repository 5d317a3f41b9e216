/* glint geometry: the shell (see shell.h). */
#include "geom/shell.h"

#include <math.h>

#include "geom/shape.h"

static bool bounds(const struct glint_shape *s, struct glint_bounds *b)
{
    glint_sphere_box(s->shell.center, s->shell.radius, b);
    return true;
}

static double extent(const struct glint_shape *s)
{
    return s->shell.radius;
}

static int boundaries(const struct glint_shape *s, struct glint_boundary out[GLINT_BOUNDARIES_MAX])
{
    const struct glint_shell *sh = &s->shell;
    out[0] = glint_boundary_make(GLINT_BOUNDARY_SPHERE, sh->center, sh->radius);
    out[1] = glint_boundary_make(GLINT_BOUNDARY_SPHERE, sh->center, glint_shell_inner_radius(sh));
    return 2;
}

/* A ball in the cavity reaches at most the inner radius from the centre; one
 * not in the cavity but within the outer sphere is in the wall (the surfaces
 * do not cross). No half-space fits. */
static enum glint_region region_around(const struct glint_shape *s,
                                       const struct glint_boundary *hull)
{
    double reach = glint_sphere_reach(s->shell.center, hull);
    if (reach > s->shell.radius) return GLINT_REGION_OUTSIDE;
    return reach <= glint_shell_inner_radius(&s->shell) ? GLINT_REGION_CAVITY : GLINT_REGION_SOLID;
}

const struct glint_shape_class glint_shell_class = {
    "hollow_sphere", true, bounds, extent, boundaries, region_around,
    NULL, NULL, NULL, NULL, /* not a convex solid */
};
