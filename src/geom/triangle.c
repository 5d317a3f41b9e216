/* glint geometry: the triangle (see triangle.h): its class, the cold
 * operations, and the interpolated shading normal of NFF's `pp`. */
#include "geom/triangle.h"

#include <math.h>

#include "geom/shape.h"

static glint_vec3 vertex(const struct glint_triangle *s, int k)
{
    return s->mesh->points[s->v[k]];
}

/* The box of the three vertices (exact: a triangle is their convex hull). */
static bool bounds(const struct glint_shape *s, struct glint_bounds *b)
{
    const struct glint_triangle *t = &s->triangle;
    glint_vec3 a = vertex(t, 0), c = vertex(t, 1), e = vertex(t, 2);
    b->lo = glint_vec3_make(fmin(a.x, fmin(c.x, e.x)), fmin(a.y, fmin(c.y, e.y)),
                            fmin(a.z, fmin(c.z, e.z)));
    b->hi = glint_vec3_make(fmax(a.x, fmax(c.x, e.x)), fmax(a.y, fmax(c.y, e.y)),
                            fmax(a.z, fmax(c.z, e.z)));
    b->centroid = glint_vec3_scale(glint_vec3_add(a, glint_vec3_add(c, e)), 1.0 / 3.0);
    b->magnitude = glint_triangle_magnitude(t);
    return true;
}

/* The ball about the box centre through its corners holds the triangle. */
static double extent(const struct glint_shape *s)
{
    struct glint_bounds b;
    (void)bounds(s, &b);
    return 0.5 * glint_vec3_length(glint_vec3_sub(b.hi, b.lo));
}

static int boundaries(const struct glint_shape *s, struct glint_boundary out[GLINT_BOUNDARIES_MAX])
{
    struct glint_bounds b;
    (void)bounds(s, &b);
    out[0] = glint_boundary_make(GLINT_BOUNDARY_SPHERE,
                                 glint_vec3_scale(glint_vec3_add(b.lo, b.hi), 0.5), extent(s));
    return 1;
}

const struct glint_shape_class glint_triangle_class = {
    "triangle", false, bounds, extent, boundaries, glint_shape_region_around_none,
    NULL, NULL, NULL, NULL, /* not a convex solid */
};

glint_vec3 glint_triangle_shading_normal(const struct glint_triangle *s, glint_vec3 p,
                                         glint_vec3 facing)
{
    const glint_vec3 *n = s->mesh->normals;
    glint_vec3 a = vertex(s, 0), c = vertex(s, 1), e = vertex(s, 2), g, m;
    double w0, w1, w2, area;
    if (n == NULL) return facing;
    /* twice the signed areas of (p, p1, p2), (p0, p, p2), (p0, p1, p) along g */
    g = glint_vec3_cross(glint_vec3_sub(c, a), glint_vec3_sub(e, a));
    area = glint_vec3_dot(g, g);
    if (!(area > 0.0)) return facing;
    w0 = glint_vec3_dot(g, glint_vec3_cross(glint_vec3_sub(c, p), glint_vec3_sub(e, p))) / area;
    w1 = glint_vec3_dot(g, glint_vec3_cross(glint_vec3_sub(e, p), glint_vec3_sub(a, p))) / area;
    w2 = 1.0 - w0 - w1;
    m = glint_vec3_add(glint_vec3_scale(n[s->v[0]], w0),
                       glint_vec3_add(glint_vec3_scale(n[s->v[1]], w1),
                                      glint_vec3_scale(n[s->v[2]], w2)));
    if (!(glint_vec3_length2(m) > 0.0) || !glint_vec3_isfinite(m)) return facing;
    m = glint_vec3_normalize(m);
    /* the vertex normals may point to either side: take the one the ray sees */
    return glint_vec3_dot(m, facing) < 0.0 ? glint_vec3_neg(m) : m;
}
