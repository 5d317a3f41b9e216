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
        [GLINT_SHAPE_BOX] = &glint_box_class,
        [GLINT_SHAPE_CYLINDER] = &glint_cylinder_class,
        [GLINT_SHAPE_CSG] = &glint_csg_class,
        [GLINT_SHAPE_TRIANGLE] = &glint_triangle_class,
        [GLINT_SHAPE_CONE] = &glint_cone_class,
    };
    return (int)kind >= 0 && (int)kind < GLINT_SHAPE_KIND_COUNT ? classes[kind] : NULL;
}

enum glint_region glint_shape_region_around_none(const struct glint_shape *outer,
                                                 const struct glint_boundary *hull)
{
    (void)outer;
    (void)hull;
    return GLINT_REGION_OUTSIDE;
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

/* The class of s when s is a convex solid, else NULL. */
static const struct glint_shape_class *solid_class(const struct glint_shape *s)
{
    const struct glint_shape_class *c = glint_shape_class_of(s->kind);
    return c && c->support ? c : NULL;
}

double glint_shape_support(const struct glint_shape *s, glint_vec3 n)
{
    const struct glint_shape_class *c = solid_class(s);
    return c ? c->support(s, n) : -HUGE_VAL;
}

double glint_shape_reach(const struct glint_shape *s, glint_vec3 p)
{
    const struct glint_shape_class *c = solid_class(s);
    return c ? c->reach(s, p) : HUGE_VAL;
}

bool glint_shape_holds_ball(const struct glint_shape *s, glint_vec3 p, double r)
{
    const struct glint_shape_class *c = solid_class(s);
    return c && c->holds_ball(s, p, r);
}

static glint_vec3 solid_centre(const struct glint_shape *s)
{
    struct glint_bounds bb;
    if (!glint_shape_bounds(s, &bb)) return glint_vec3_make(0.0, 0.0, 0.0); /* not a solid */
    return bb.centroid;
}

double glint_shape_solid_extent(const struct glint_shape *s)
{
    return glint_shape_reach(s, solid_centre(s));
}

int glint_shape_solid_boundaries(const struct glint_shape *s,
                                 struct glint_boundary out[GLINT_BOUNDARIES_MAX])
{
    glint_vec3 c = solid_centre(s);
    out[0] = glint_boundary_make(GLINT_BOUNDARY_SOLID, c, glint_shape_reach(s, c));
    out[0].solid = s;
    return 1;
}

/* The least n.p over the region bounded by b along the unit u: u.c - r for a
 * ball, the negated support along -u for a solid. */
static double least_along(const struct glint_boundary *b, glint_vec3 u)
{
    if (b->kind == GLINT_BOUNDARY_SPHERE) return glint_vec3_dot(u, b->c) - b->r;
    return -glint_shape_support(b->solid, glint_vec3_neg(u));
}

/* Separating directions: the one from s's centre to b's, then the face normals
 * of s and of b (if a solid), each tried both ways: s lies wholly on the low
 * side of u and the other region on the high side. */
bool glint_shape_solid_apart(const struct glint_shape *s, const struct glint_boundary *b)
{
    const struct glint_shape_class *c = solid_class(s);
    struct glint_bounds bb;
    glint_vec3 dirs[7];
    int n = 0, k, sign;
    if (c == NULL) return false;
    if (b->kind == GLINT_BOUNDARY_PLANE) /* the least n.p over s at or above the offset */
        return -c->support(s, glint_vec3_neg(b->c)) >= b->r;
    if (b->kind == GLINT_BOUNDARY_SOLID && solid_class(b->solid) == NULL) return false;
    (void)c->bounds(s, &bb);
    dirs[n++] = glint_vec3_sub(b->c, bb.centroid);
    n += c->axes(s, dirs + n);
    if (b->kind == GLINT_BOUNDARY_SOLID) n += solid_class(b->solid)->axes(b->solid, dirs + n);
    for (k = 0; k < n; k++) {
        if (!(glint_vec3_max_abs(dirs[k]) > 0.0)) continue;
        for (sign = -1; sign <= 1; sign += 2) {
            glint_vec3 u = glint_vec3_scale(glint_vec3_normalize(dirs[k]), (double)sign);
            if (c->support(s, u) <= least_along(b, u)) return true;
        }
    }
    return false;
}

const char *glint_shape_name(enum glint_shape_kind kind)
{
    const struct glint_shape_class *c = glint_shape_class_of(kind);
    return c ? c->name : "object";
}
