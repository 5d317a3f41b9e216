/* glint geometry: the capped cylinder (see cylinder.h): its class, the cold
 * operations. In the world a transformed cylinder is the convex hull of its two
 * rims, the images of the cap circles: ellipses C + U cos(th) + V sin(th) with
 * U = A u1 r, V = A u2 r for an orthonormal pair u1, u2 perpendicular to the
 * axis. */
#include "geom/cylinder.h"

#include <math.h>

#include "geom/shape.h"

/* The object-space axis frame: unit a, height h, and u1, u2 with (u1, u2, a)
 * orthonormal. */
struct axis_frame {
    glint_vec3 a, u1, u2;
    double h;
};

static struct axis_frame frame_of(const struct glint_cylinder *c)
{
    struct axis_frame f;
    glint_vec3 w = glint_vec3_sub(c->apex, c->base);
    f.h = glint_vec3_length(w);
    f.a = glint_vec3_make(w.x / f.h, w.y / f.h, w.z / f.h); /* as glint_cylinder_ray_at */
    f.u1 = glint_cylinder_any_perp(f.a);
    f.u2 = glint_vec3_cross(f.a, f.u1);
    return f;
}

/* The larger eigenvalue of the Gram matrix of U and V, [[U.U, U.V], [U.V, V.V]]:
 * the largest |U cos + V sin|^2 over the angle (the squared semi-major axis of
 * the ellipse they span). */
static double gram_max(glint_vec3 u, glint_vec3 v)
{
    double a = glint_vec3_dot(u, u), b = glint_vec3_dot(v, v), c = glint_vec3_dot(u, v);
    return 0.5 * (a + b) + sqrt(0.25 * (a - b) * (a - b) + c * c);
}

static glint_vec3 centre(const struct glint_cylinder *c)
{
    return glint_transform_point(&c->xf, glint_vec3_scale(glint_vec3_add(c->base, c->apex), 0.5));
}

/* max n.p = n.t + max over the solid of m.y with m = A^T n; over the object
 * cylinder that is max(m.base, m.apex) + r |m_perp| (the axial part is largest
 * at a cap, the radial part on the rim). Exact for any affine map. */
static double support(const struct glint_shape *s, glint_vec3 n)
{
    const struct glint_cylinder *c = s->cylinder;
    const double(*m)[4] = c->xf.m;
    struct axis_frame f = frame_of(c);
    glint_vec3 mm = glint_vec3_make(n.x * m[0][0] + n.y * m[1][0] + n.z * m[2][0],
                                    n.x * m[0][1] + n.y * m[1][1] + n.z * m[2][1],
                                    n.x * m[0][2] + n.y * m[1][2] + n.z * m[2][2]);
    glint_vec3 perp = glint_vec3_madd(mm, f.a, -glint_vec3_dot(mm, f.a));
    return n.x * m[0][3] + n.y * m[1][3] + n.z * m[2][3] +
           fmax(glint_vec3_dot(mm, c->base), glint_vec3_dot(mm, c->apex)) +
           c->radius * glint_vec3_length(perp);
}

/* The world box from the support along each axis, both ways (exact). */
static bool bounds(const struct glint_shape *s, struct glint_bounds *b)
{
    glint_vec3 e[3] = {{1, 0, 0}, {0, 1, 0}, {0, 0, 1}};
    b->hi = glint_vec3_make(support(s, e[0]), support(s, e[1]), support(s, e[2]));
    b->lo = glint_vec3_make(-support(s, glint_vec3_neg(e[0])), -support(s, glint_vec3_neg(e[1])),
                            -support(s, glint_vec3_neg(e[2])));
    b->centroid = centre(s->cylinder);
    b->magnitude = fmax(glint_vec3_max_abs(b->lo), glint_vec3_max_abs(b->hi));
    return true;
}

/* The farthest point of a convex hull from c lies on the rims. On the rim about
 * C, |W + U cos + V sin|^2 with W = C - c is at most |W|^2 + 2 |(W.U, W.V)| +
 * gram_max(U, V): each term at its own maximum. Exact when U and V are
 * orthogonal and of one length (a similarity), an upper bound otherwise. */
static double reach(const struct glint_shape *s, glint_vec3 p)
{
    const struct glint_cylinder *c = s->cylinder;
    struct axis_frame f = frame_of(c);
    glint_vec3 u = glint_transform_vector(&c->xf, glint_vec3_scale(f.u1, c->radius));
    glint_vec3 v = glint_transform_vector(&c->xf, glint_vec3_scale(f.u2, c->radius));
    double g = gram_max(u, v), best = 0.0;
    int k;
    for (k = 0; k < 2; k++) {
        glint_vec3 w = glint_vec3_sub(glint_transform_point(&c->xf, k ? c->apex : c->base), p);
        double wu = glint_vec3_dot(w, u), wv = glint_vec3_dot(w, v);
        best = fmax(best, glint_vec3_dot(w, w) + 2.0 * sqrt(wu * wu + wv * wv) + g);
    }
    return sqrt(best);
}

/* In object space the ball is the ellipsoid q + A^-1 (r u), |u| <= 1, whose
 * support along a unit v is v.q + r |A^-T v|. It lies in the slab iff its
 * support along a and -a does, and within the radius if |f_perp| + r sigma
 * <= radius, with sigma^2 = gram_max(A^-T u1, A^-T u2) the largest squared
 * stretch of A^-1 across the axis: exact for a similarity, sufficient always. */
static bool holds_ball(const struct glint_shape *s, glint_vec3 p, double r)
{
    const struct glint_cylinder *c = s->cylinder;
    struct axis_frame f = frame_of(c);
    struct glint_cylinder_ray g = glint_cylinder_ray_at(
        c, glint_transform_inv_point(&c->xf, p), glint_vec3_make(0.0, 0.0, 0.0));
    double axial = r * glint_vec3_length(glint_transform_covector(&c->xf, f.a));
    double across = r * sqrt(gram_max(glint_transform_covector(&c->xf, f.u1),
                                      glint_transform_covector(&c->xf, f.u2)));
    return g.f_par >= axial && g.height - g.f_par >= axial &&
           glint_vec3_length(g.f_perp) + across <= c->radius;
}

static int axes(const struct glint_shape *s, glint_vec3 out[3])
{
    out[0] = glint_transform_normal(&s->cylinder->xf, frame_of(s->cylinder).a);
    return 1;
}

/* Sides of the regular polygon inscribed in the cylinder's cross-section that
 * stands in for the circle when a solid is tested against the side: a convex
 * solid whose projection lies in the polygon lies in the circle. Its sides are
 * R cos(pi / n) from the axis, so a solid within 0.9988 R of the axis passes
 * (a fibre's core inside its cladding, a rod inside a tube); one further out,
 * but inside, is refused as unsure, never accepted wrongly. */
#define GLINT_CYLINDER_HOLD_SIDES 64

/* max m.q over the hull's solid in the cylinder's object space, q = A^-1 (p - t):
 * m.q = (A^-T m).p - (A^-T m).t, the world support along the covector. */
static double hull_support_obj(const struct glint_cylinder *c, const struct glint_boundary *hull,
                               glint_vec3 m)
{
    glint_vec3 w = glint_transform_covector(&c->xf, m);
    glint_vec3 t = glint_vec3_make(c->xf.m[0][3], c->xf.m[1][3], c->xf.m[2][3]);
    return glint_shape_support(hull->solid, w) - glint_vec3_dot(w, t);
}

/* Whether the closed convex solid of hull lies in the closed cylinder: in
 * object space its support along the axis stays between the caps and along
 * each outward normal of the inscribed polygon within that side. Sufficient,
 * exact for the slab; any affine map, since the test runs in object space.
 * Strictly inside along the axis: a cap in the plane of the solid's face is a
 * shared surface, where a ray could not tell which medium it enters. */
static bool holds_solid(const struct glint_cylinder *c, const struct glint_boundary *hull)
{
    struct axis_frame f = frame_of(c);
    double side = c->radius * cos(GLINT_PI / GLINT_CYLINDER_HOLD_SIDES);
    int k;
    if (hull_support_obj(c, hull, f.a) >= glint_vec3_dot(f.a, c->apex) ||
        -hull_support_obj(c, hull, glint_vec3_neg(f.a)) <= glint_vec3_dot(f.a, c->base))
        return false;
    for (k = 0; k < GLINT_CYLINDER_HOLD_SIDES; k++) {
        double th = (2.0 * GLINT_PI / GLINT_CYLINDER_HOLD_SIDES) * k;
        glint_vec3 u = glint_vec3_add(glint_vec3_scale(f.u1, cos(th)), glint_vec3_scale(f.u2, sin(th)));
        if (hull_support_obj(c, hull, u) - glint_vec3_dot(u, c->base) > side) return false;
    }
    return true;
}

/* A ball or a convex solid it surely holds; no half-space fits in a cylinder. */
static enum glint_region region_around(const struct glint_shape *s,
                                       const struct glint_boundary *hull)
{
    if (hull->kind == GLINT_BOUNDARY_SPHERE && holds_ball(s, hull->c, hull->r))
        return GLINT_REGION_SOLID;
    if (hull->kind == GLINT_BOUNDARY_SOLID && holds_solid(s->cylinder, hull))
        return GLINT_REGION_SOLID;
    return GLINT_REGION_OUTSIDE;
}

const struct glint_shape_class glint_cylinder_class = {
    "cylinder", false, bounds, glint_shape_solid_extent, glint_shape_solid_boundaries,
    region_around,
    support,    reach, holds_ball, axes,
};
