/* glint geometry: the box, [lo, hi] on each axis of its object space, mapped to
 * the world by an affine transform (geom/transform.h; the identity when the
 * scene gives none). One shape behind geom/shape.h. Surfaces: 2 a for the face
 * at lo on axis a and 2 a + 1 for the face at hi:
 *   0 -x (lo.x)   1 +x (hi.x)   2 -y (lo.y)   3 +y (hi.y)   4 -z (lo.z)   5 +z (hi.z)
 * (object-space axes; a transform turns the faces with the box).
 *
 * The slab test runs in object space on o_o = inv o and d_o = A^-1 d, which is
 * not normalised, so its t is the world t (transform.h). The box is closed:
 *   - a direction component of exactly 0 constrains by position alone, inside
 *     when lo <= o <= hi on that axis (no (lo - o) * inf = NaN): a ray lying in
 *     a face's plane counts as inside that slab, so a ray exactly along a face
 *     enters and leaves through the faces across its path, at the face's edges;
 *   - at an edge or a corner several slabs give the same entry (exit) t: the
 *     face of the lowest axis wins (strict comparisons in axis order), so a ray
 *     through the edge of -x and -y enters through -x (surface 0);
 *   - a ray touching only an edge or corner has t_in == t_out: a hit, as a ray
 *     tangent to a sphere is (geom/sphere.h).
 * A NaN in the object-space ray is a miss. */
#ifndef GLINT_BOX_H
#define GLINT_BOX_H

#include <math.h>
#include <stdbool.h>

#include "geom/hit.h"
#include "geom/transform.h"
#include "util/vec3.h"

/* A box's parameters: 240 bytes, too many for the shape union, which holds a
 * pointer to them (geom/shape.h: the scene owns them, scene/scene.h). */
struct glint_box {
    glint_vec3 lo, hi; /* object space, lo < hi on every axis (the loader checks) */
    struct glint_transform xf; /* always set: the identity when the scene gives none */
};

static inline double glint_box_axis(glint_vec3 v, int a)
{
    return a == 0 ? v.x : a == 1 ? v.y : v.z;
}

/* The chord of the line o + t d through the closed box: entry t_in through
 * surface s_in, exit t_out through s_out, t_in <= t_out (either may be behind the
 * origin). False when the line misses. */
static inline bool glint_box_chord(const struct glint_box *b, glint_vec3 o, glint_vec3 d,
                                   double *t_in, int *s_in, double *t_out, int *s_out)
{
    glint_vec3 oo, dd;
    double tn = -INFINITY, tf = INFINITY;
    int sn = GLINT_SURFACE_NONE, sf = GLINT_SURFACE_NONE, a;
    glint_transform_ray(&b->xf, o, d, &oo, &dd);
    for (a = 0; a < 3; a++) {
        double org = glint_box_axis(oo, a), dir = glint_box_axis(dd, a);
        double lo = glint_box_axis(b->lo, a), hi = glint_box_axis(b->hi, a), t_lo, t_hi;
        if (isnan(org) || isnan(dir)) return false;
        if (dir == 0.0) {
            if (org < lo || org > hi) return false;
            continue;
        }
        t_lo = (lo - org) / dir;
        t_hi = (hi - org) / dir;
        /* moving up the axis the ray enters at lo, moving down at hi */
        if (dir > 0.0) {
            if (t_lo > tn) tn = t_lo, sn = 2 * a;
            if (t_hi < tf) tf = t_hi, sf = 2 * a + 1;
        } else {
            if (t_hi > tn) tn = t_hi, sn = 2 * a + 1;
            if (t_lo < tf) tf = t_lo, sf = 2 * a;
        }
    }
    /* sn is NONE only for a zero object-space direction (an underflowed A^-1 d) */
    if (!(tn <= tf) || sn == GLINT_SURFACE_NONE) return false;
    *t_in = tn, *s_in = sn, *t_out = tf, *s_out = sf;
    return true;
}

/* The box's chord: 0 or 1 interval. */
static GLINT_OUT_OF_LINE int
glint_box_spans(const struct glint_box *b, glint_vec3 o, glint_vec3 d,
                struct glint_span sp[GLINT_SPANS_MAX])
{
    double t0, t1;
    int s0, s1;
    if (!glint_box_chord(b, o, d, &t0, &s0, &t1, &s1)) return 0;
    sp[0] = glint_span_make(t0, s0, t1, s1);
    return 1;
}

static GLINT_OUT_OF_LINE void
glint_box_nearest(const struct glint_box *b, int object, glint_vec3 o, glint_vec3 d, double t_min,
                  double t_max, struct glint_hit *best)
{
    double t0, t1;
    int s0, s1;
    if (glint_box_chord(b, o, d, &t0, &s0, &t1, &s1))
        glint_hit_consider_pair(best, t0, s0, t1, s1, t_min, t_max, object);
}

/* The size of the box's object coordinates, max |lo|, |hi| over the axes. */
static inline double glint_box_object_magnitude(const struct glint_box *b)
{
    double m = glint_vec3_max_abs(b->lo), n = glint_vec3_max_abs(b->hi);
    return m > n ? m : n;
}

/* The hit o + t d moved onto its face (the face coordinate set exactly in
 * object space, then mapped back), the outward normal A^-T (+-e_a), and the
 * magnitude of the numbers in A p + t. */
static GLINT_OUT_OF_LINE void
glint_box_surface(const struct glint_box *b, int surface, glint_vec3 o, glint_vec3 d, double t,
                  struct glint_surface_point *out)
{
    int a = surface >= 0 && surface < 6 ? surface / 2 : 0, at_hi = surface & 1;
    glint_vec3 po = glint_transform_inv_point(&b->xf, glint_vec3_madd(o, d, t));
    glint_vec3 n = glint_vec3_make(0.0, 0.0, 0.0);
    double face = glint_box_axis(at_hi ? b->hi : b->lo, a), sign = at_hi ? 1.0 : -1.0;
    if (a == 0) po.x = face, n.x = sign;
    else if (a == 1) po.y = face, n.y = sign;
    else po.z = face, n.z = sign;
    out->point = glint_transform_point(&b->xf, po);
    out->normal = glint_transform_normal(&b->xf, n);
    out->magnitude = glint_transform_magnitude(&b->xf, glint_box_object_magnitude(b));
}

/* Inside the open box: lo < p < hi on every axis, in object space. */
static GLINT_OUT_OF_LINE enum glint_region
glint_box_region_at(const struct glint_box *b, glint_vec3 p)
{
    glint_vec3 q = glint_transform_inv_point(&b->xf, p);
    bool in = q.x > b->lo.x && q.x < b->hi.x && q.y > b->lo.y && q.y < b->hi.y &&
              q.z > b->lo.z && q.z < b->hi.z;
    return in ? GLINT_REGION_SOLID : GLINT_REGION_OUTSIDE;
}

#endif
