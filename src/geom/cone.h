/* glint geometry: the open cone of NFF's `c` (a cylinder when both radii
 * are equal): the side of the truncated cone from a base disc (centre base,
 * radius r0) to an apex disc (centre apex, radius r1), without caps. One
 * shape behind geom/shape.h: surface 0 is the side. Like the triangle it
 * bounds no solid (open ends): both sides are outside.
 *
 * With a the unit axis, h = |apex - base| and k = (r1 - r0) / h, a point p
 * with q = p - base lies on the side when z = q.a is in [0, h] and
 * |q - z a| = r0 + k z. Along the ray q = f + t d this is the quadratic
 *   (dp.dp - c1^2) t^2 + 2 (fp.dp - c0 c1) t + (fp.fp - c0^2) = 0
 * with fp, dp the parts of f and d across the axis, c0 = r0 + k f.a and
 * c1 = k d.a; roots where r0 + k z < 0 lie on the mirrored nappe and are
 * dropped.
 *
 * Ownership: the shape points at its record, which the scene owns
 * (glint_scene.cones, freed by glint_scene_destroy), as a cylinder's. */
#ifndef GLINT_CONE_H
#define GLINT_CONE_H

#include <math.h>
#include <stdbool.h>

#include "geom/hit.h"
#include "util/vec3.h"

/* A quadratic coefficient below this fraction of the others' scale is taken
 * as zero (a ray parallel to the side, one root): the leading term's
 * cancellation leaves ~1e-16 relative, so 1e-12 is far above its noise and
 * far below any slope a scene draws. */
#define GLINT_CONE_LINEAR_EPS 1e-12

struct glint_cone {
    glint_vec3 base, apex;
    double r0, r1; /* >= 0, not both 0 */
};

/* The roots of the side along o + t d (0, 1 or 2, in increasing t) with z in
 * [0, h] on the right nappe. */
static inline int glint_cone_roots(const struct glint_cone *c, glint_vec3 o, glint_vec3 d,
                                   double t[2])
{
    glint_vec3 w = glint_vec3_sub(c->apex, c->base), f = glint_vec3_sub(o, c->base), a, fp, dp;
    double h = glint_vec3_length(w), k, fz, dz, c0, c1, qa, qb, qc, disc, roots[2];
    int n = 0, m = 0, j;
    if (!(h > 0.0)) return 0;
    a = glint_vec3_scale(w, 1.0 / h);
    k = (c->r1 - c->r0) / h;
    fz = glint_vec3_dot(f, a);
    dz = glint_vec3_dot(d, a);
    fp = glint_vec3_madd(f, a, -fz);
    dp = glint_vec3_madd(d, a, -dz);
    c0 = c->r0 + k * fz;
    c1 = k * dz;
    qa = glint_vec3_dot(dp, dp) - c1 * c1;
    qb = glint_vec3_dot(fp, dp) - c0 * c1;
    qc = glint_vec3_dot(fp, fp) - c0 * c0;
    if (fabs(qa) <= GLINT_CONE_LINEAR_EPS * (glint_vec3_dot(d, d) + k * k)) {
        if (!(qb != 0.0)) return 0;
        roots[m++] = -qc / (2.0 * qb);
    } else {
        double q;
        disc = qb * qb - qa * qc;
        if (!(disc >= 0.0)) return 0;
        /* the larger-magnitude root first, the other as qc / q (no cancellation) */
        q = -(qb + copysign(sqrt(disc), qb));
        roots[m++] = q / qa;
        if (q != 0.0) roots[m++] = qc / q;
        if (m == 2 && roots[1] < roots[0]) {
            double s = roots[0];
            roots[0] = roots[1];
            roots[1] = s;
        }
    }
    for (j = 0; j < m; j++) {
        double z = fz + roots[j] * dz;
        if (!(z >= 0.0 && z <= h && c->r0 + k * z >= 0.0)) continue;
        t[n++] = roots[j];
    }
    return n;
}

/* The side is its own solid: an interval of no length at each crossing. */
static inline int glint_cone_spans(const struct glint_cone *c, glint_vec3 o, glint_vec3 d,
                                   struct glint_span *sp)
{
    double t[2];
    int n = glint_cone_roots(c, o, d, t), j;
    for (j = 0; j < n; j++) sp[j] = glint_span_make(t[j], 0, t[j], 0);
    return n;
}

static inline void glint_cone_nearest(const struct glint_cone *c, int object, glint_vec3 o,
                                      glint_vec3 d, double t_min, double t_max,
                                      struct glint_hit *best)
{
    double t[2];
    int n = glint_cone_roots(c, o, d, t), j;
    for (j = 0; j < n; j++) glint_hit_consider(best, t[j], t_min, t_max, object, 0);
}

/* o + t d, the normal of |q_perp| - (r0 + k z) (away from the axis: radial
 * minus k a, normalised), and the magnitude of the coordinates. */
static inline void glint_cone_surface(const struct glint_cone *c, int surface, glint_vec3 o,
                                      glint_vec3 d, double t, struct glint_surface_point *out)
{
    glint_vec3 w = glint_vec3_sub(c->apex, c->base), a, q, qp;
    double h = glint_vec3_length(w), k = (c->r1 - c->r0) / h, l;
    (void)surface;
    a = glint_vec3_scale(w, 1.0 / h);
    out->point = glint_vec3_madd(o, d, t);
    q = glint_vec3_sub(out->point, c->base);
    qp = glint_vec3_madd(q, a, -glint_vec3_dot(q, a));
    l = glint_vec3_length(qp);
    out->normal = l > 0.0 ? glint_vec3_normalize(glint_vec3_madd(glint_vec3_scale(qp, 1.0 / l), a, -k))
                          : a;
    out->magnitude = fmax(glint_vec3_max_abs(c->base), glint_vec3_max_abs(c->apex)) +
                     fmax(c->r0, c->r1);
}

static inline enum glint_region glint_cone_region_at(const struct glint_cone *c, glint_vec3 p)
{
    (void)c;
    (void)p;
    return GLINT_REGION_OUTSIDE;
}

#endif
