/* glint geometry: the cold half of the shape interface (see shape.h): bounds,
 * bounding surfaces and names, dispatched by kind. */
#include "geom/shape.h"

#include <math.h>

bool glint_shape_has_cavity(const struct glint_shape *s)
{
    return s->kind == GLINT_SHAPE_HOLLOW_SPHERE;
}

enum glint_region glint_shape_region_around(const struct glint_shape *outer,
                                            const struct glint_boundary *hull)
{
    switch (outer->kind) {
    case GLINT_SHAPE_SPHERE: return glint_sphere_region_around(&outer->sphere, hull);
    case GLINT_SHAPE_PLANE: return glint_plane_region_around(&outer->plane, hull);
    case GLINT_SHAPE_HOLLOW_SPHERE: return glint_shell_region_around(&outer->shell, hull);
    }
    return GLINT_REGION_OUTSIDE;
}

bool glint_shape_bounds(const struct glint_shape *s, struct glint_bounds *b)
{
    switch (s->kind) {
    case GLINT_SHAPE_SPHERE: glint_sphere_bounds(&s->sphere, b); return true;
    case GLINT_SHAPE_PLANE: return false;
    case GLINT_SHAPE_HOLLOW_SPHERE: glint_shell_bounds(&s->shell, b); return true;
    }
    return false;
}

double glint_shape_extent(const struct glint_shape *s)
{
    switch (s->kind) {
    case GLINT_SHAPE_SPHERE: return s->sphere.radius;
    case GLINT_SHAPE_PLANE: return HUGE_VAL;
    case GLINT_SHAPE_HOLLOW_SPHERE: return s->shell.radius;
    }
    return HUGE_VAL;
}

int glint_shape_boundaries(const struct glint_shape *s,
                           struct glint_boundary out[GLINT_BOUNDARIES_MAX])
{
    switch (s->kind) {
    case GLINT_SHAPE_SPHERE: return glint_sphere_boundaries(&s->sphere, out);
    case GLINT_SHAPE_PLANE: return glint_plane_boundaries(&s->plane, out);
    case GLINT_SHAPE_HOLLOW_SPHERE: return glint_shell_boundaries(&s->shell, out);
    }
    return 0;
}

const char *glint_shape_name(enum glint_shape_kind kind)
{
    switch (kind) {
    case GLINT_SHAPE_SPHERE: return "sphere";
    case GLINT_SHAPE_PLANE: return "plane";
    case GLINT_SHAPE_HOLLOW_SPHERE: return "hollow_sphere";
    }
    return "object";
}
