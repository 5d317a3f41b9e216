/* glint geometry: the cold half of the shape interface (see shape.h): bounds,
 * bounding surfaces and names, through each kind's class. */
#include "geom/shape.h"

#include <math.h>
#include <stddef.h>

const struct glint_shape_class *glint_shape_class_of(enum glint_shape_kind kind)
{
    static const struct glint_shape_class *const classes[GLINT_SHAPE_KIND_COUNT] = {
        [GLINT_SHAPE_SPHERE] = &glint_sphere_class,
        [GLINT_SHAPE_PLANE] = &glint_plane_class,
        [GLINT_SHAPE_HOLLOW_SPHERE] = &glint_shell_class,
    };
    return (int)kind >= 0 && (int)kind < GLINT_SHAPE_KIND_COUNT ? classes[kind] : NULL;
}

bool glint_shape_has_cavity(const struct glint_shape *s)
{
    const struct glint_shape_class *c = glint_shape_class_of(s->kind);
    return c && c->has_cavity;
}

enum glint_region glint_shape_region_around(const struct glint_shape *outer,
                                            const struct glint_boundary *hull)
{
    const struct glint_shape_class *c = glint_shape_class_of(outer->kind);
    return c ? c->region_around(outer, hull) : GLINT_REGION_OUTSIDE;
}

bool glint_shape_bounds(const struct glint_shape *s, struct glint_bounds *b)
{
    const struct glint_shape_class *c = glint_shape_class_of(s->kind);
    return c && c->bounds(s, b);
}

double glint_shape_extent(const struct glint_shape *s)
{
    const struct glint_shape_class *c = glint_shape_class_of(s->kind);
    return c ? c->extent(s) : HUGE_VAL;
}

int glint_shape_boundaries(const struct glint_shape *s,
                           struct glint_boundary out[GLINT_BOUNDARIES_MAX])
{
    const struct glint_shape_class *c = glint_shape_class_of(s->kind);
    return c ? c->boundaries(s, out) : 0;
}

const char *glint_shape_name(enum glint_shape_kind kind)
{
    const struct glint_shape_class *c = glint_shape_class_of(kind);
    return c ? c->name : "object";
}
