/* glint geometry: the box (see box.h): its class, the cold operations. */
#include "geom/box.h"

#include <math.h>

#include "geom/shape.h"

/* Corner k of the box (bit a of k set: hi on axis a), in object space. */
static glint_vec3 corner(const struct glint_box *b, int k)
{
    return glint_vec3_make(k & 1 ? b->hi.x : b->lo.x, k & 2 ? b->hi.y : b->lo.y,
                           k & 4 ? b->hi.z : b->lo.z);
}

static glint_vec3 centre(const struct glint_box *b)
{
    return glint_transform_point(&b->xf, glint_vec3_scale(glint_vec3_add(b->lo, b->hi), 0.5));
}

/* The world box of the eight transformed corners: the box is their convex
 * hull, so it is the tightest axis-aligned box. */
static bool bounds(const struct glint_shape *s, struct glint_bounds *bb)
{
    const struct glint_box *b = s->box;
    int k;
    for (k = 0; k < 8; k++) {
        glint_vec3 p = glint_transform_point(&b->xf, corner(b, k));
        if (k == 0) bb->lo = bb->hi = p;
        bb->lo = glint_vec3_make(fmin(bb->lo.x, p.x), fmin(bb->lo.y, p.y), fmin(bb->lo.z, p.z));
        bb->hi = glint_vec3_make(fmax(bb->hi.x, p.x), fmax(bb->hi.y, p.y), fmax(bb->hi.z, p.z));
    }
    bb->centroid = centre(b);
    bb->magnitude = fmax(glint_vec3_max_abs(bb->lo), glint_vec3_max_abs(bb->hi));
    return true;
}

/* The farthest corner from c: the distance function is convex, so its maximum
 * over the box is at a vertex (exact). */
static double reach(const struct glint_shape *s, glint_vec3 c)
{
    double best = 0.0;
    int k;
    for (k = 0; k < 8; k++) {
        glint_vec3 p = glint_transform_point(&s->box->xf, corner(s->box, k));
        best = fmax(best, glint_vec3_length(glint_vec3_sub(p, c)));
    }
    return best;
}

/* max n.p = n.t + sum over axes of max(m_a lo_a, m_a hi_a), m = A^T n: a linear
 * function is largest at a corner, axis by axis. */
static double support(const struct glint_shape *s, glint_vec3 n)
{
    const struct glint_box *b = s->box;
    const double(*m)[4] = b->xf.m;
    double sum = n.x * m[0][3] + n.y * m[1][3] + n.z * m[2][3];
    int a;
    for (a = 0; a < 3; a++) {
        double ma = n.x * m[0][a] + n.y * m[1][a] + n.z * m[2][a];
        sum += fmax(ma * glint_box_axis(b->lo, a), ma * glint_box_axis(b->hi, a));
    }
    return sum;
}

/* The faces on axis a are the world planes g.p + g_3 = lo_a and = hi_a, with g
 * row a of the inverse (its object coordinate); |g| turns that into distances. */
static double face_distance_scale(const struct glint_box *b, int a)
{
    const double *g = b->xf.inv[a];
    return sqrt(g[0] * g[0] + g[1] * g[1] + g[2] * g[2]);
}

/* The box is the intersection of its six face half-spaces: a ball lies in it
 * iff it lies in each, i.e. its centre is at least r inside every face (exact). */
static bool holds_ball(const struct glint_shape *s, glint_vec3 c, double r)
{
    const struct glint_box *b = s->box;
    glint_vec3 q = glint_transform_inv_point(&b->xf, c);
    int a;
    for (a = 0; a < 3; a++) {
        double room = r * face_distance_scale(b, a), x = glint_box_axis(q, a);
        if (!(x - glint_box_axis(b->lo, a) >= room && glint_box_axis(b->hi, a) - x >= room))
            return false;
    }
    return true;
}

static int axes(const struct glint_shape *s, glint_vec3 out[3])
{
    int a;
    for (a = 0; a < 3; a++) {
        const double *g = s->box->xf.inv[a];
        out[a] = glint_vec3_normalize(glint_vec3_make(g[0], g[1], g[2]));
    }
    return 3;
}

/* What holds all of a shape bounded by hull: a ball (holds_ball), or a solid
 * whose support along each face's outward normal stays within that face
 * (exact: the box is the intersection of its face half-spaces), strictly: a
 * face of the solid in the plane of the box's face is a shared surface, where a
 * ray could not tell which medium it enters. No half-space fits in a box. */
static enum glint_region region_around(const struct glint_shape *s,
                                       const struct glint_boundary *hull)
{
    const struct glint_box *b = s->box;
    glint_vec3 n[3];
    int a;
    if (hull->kind == GLINT_BOUNDARY_SPHERE)
        return holds_ball(s, hull->c, hull->r) ? GLINT_REGION_SOLID : GLINT_REGION_OUTSIDE;
    if (hull->kind != GLINT_BOUNDARY_SOLID) return GLINT_REGION_OUTSIDE;
    (void)axes(s, n);
    for (a = 0; a < 3; a++) {
        /* the face planes along the unit normal n_a: n_a.p = (x_a - g_3) / |g| */
        double k = face_distance_scale(b, a), g3 = b->xf.inv[a][3];
        double hi = (glint_box_axis(b->hi, a) - g3) / k, lo = (glint_box_axis(b->lo, a) - g3) / k;
        if (glint_shape_support(hull->solid, n[a]) >= hi ||
            -glint_shape_support(hull->solid, glint_vec3_neg(n[a])) <= lo)
            return GLINT_REGION_OUTSIDE;
    }
    return GLINT_REGION_SOLID;
}

const struct glint_shape_class glint_box_class = {
    "box", false, bounds, glint_shape_solid_extent, glint_shape_solid_boundaries,
    region_around, support, reach, holds_ball, axes,
};
