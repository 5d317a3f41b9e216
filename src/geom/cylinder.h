/* glint geometry: the finite capped cylinder of POV-Ray's `cylinder { base,
 * apex, r }`: in object space the points within `radius` of the segment's axis
 * whose axial coordinate lies between the base and the apex, mapped to the
 * world by an affine transform (geom/transform.h; the identity when the scene
 * gives none). One shape behind geom/shape.h. Surfaces:
 *   0 the side   1 the base cap   2 the apex cap.
 *
 * In object space, with the unit axis a = (apex - base) / h, h = |apex - base|,
 * f = o_o - base and d_o = A^-1 d (not normalised, so t is the world t):
 *   side: |f_perp + t d_perp| = radius, the perpendicular parts (v - (v.a) a).
 *     This is a ray/sphere problem in the plane through 0 perpendicular to a,
 *     for the unit direction u = d_perp / |d_perp| and parameter s = t |d_perp|:
 *     glint_sphere_intersect solves it with the sphere's care (discriminant as
 *     (r - |f_perp|)(r + |f_perp|), q = -b - sign(b) h, the other root c / q),
 *     so no root cancels; t = s / |d_perp|.
 *   caps: the slab 0 <= f.a + t d_o.a <= h.
 * The solid's chord is the side's chord cut by the slab. Like the box (box.h)
 * it is closed: a ray parallel to the axis (d_perp exactly 0) is inside the
 * side iff |f_perp| <= radius and crosses only the caps; a ray in a cap's plane
 * is inside the slab; a ray tangent to the side touches it at t_in == t_out (a
 * hit, as for the sphere). Ties between the side and a cap (a ray through the
 * rim) go to the lower surface id, the side. */
#ifndef GLINT_CYLINDER_H
#define GLINT_CYLINDER_H

#include <math.h>
#include <stdbool.h>

#include "geom/hit.h"
#include "geom/sphere.h"
#include "geom/transform.h"
#include "util/vec3.h"

/* A cylinder's parameters: 248 bytes, too many for the shape union, which
 * holds a pointer to them (geom/shape.h: the scene owns them, scene/scene.h). */
struct glint_cylinder {
    glint_vec3 base, apex; /* object space, base != apex (the loader checks) */
    double radius;         /* > 0 */
    struct glint_transform xf; /* always set: the identity when the scene gives none */
};

/* The object-space ray relative to the axis: what the chord and the surface
 * need, computed in one place. */
struct glint_cylinder_ray {
    glint_vec3 axis;       /* unit a */
    double height;         /* h = |apex - base| */
    glint_vec3 f_perp, d_perp;
    double f_par, d_par;   /* f.a, d_o.a */
};

static inline struct glint_cylinder_ray glint_cylinder_ray_at(const struct glint_cylinder *c,
                                                              glint_vec3 o_obj, glint_vec3 d_obj)
{
    struct glint_cylinder_ray g;
    glint_vec3 w = glint_vec3_sub(c->apex, c->base), f = glint_vec3_sub(o_obj, c->base);
    g.height = glint_vec3_length(w);
    /* divided, not scaled by 1 / h: an axis along a coordinate direction is
     * then exactly unit, so f_perp has no axial part and a ray reflected
     * along a fibre keeps its axial direction bit for bit */
    g.axis = glint_vec3_make(w.x / g.height, w.y / g.height, w.z / g.height);
    g.f_par = glint_vec3_dot(f, g.axis);
    g.d_par = glint_vec3_dot(d_obj, g.axis);
    g.f_perp = glint_vec3_madd(f, g.axis, -g.f_par);
    g.d_perp = glint_vec3_madd(d_obj, g.axis, -g.d_par);
    return g;
}

/* The side's chord of the infinite cylinder, surfaces 0 (or the whole line,
 * surfaces NONE, for a ray parallel to the axis inside it). */
static inline bool glint_cylinder_side_chord(const struct glint_cylinder *c,
                                             const struct glint_cylinder_ray *g, double *tn,
                                             int *sn, double *tf, int *sf)
{
    double dp = glint_vec3_length(g->d_perp), s0, s1;
    if (dp == 0.0) {
        if (!(glint_vec3_length(g->f_perp) <= c->radius)) return false;
        *tn = -INFINITY, *tf = INFINITY, *sn = *sf = GLINT_SURFACE_NONE;
        return true;
    }
    if (!glint_sphere_intersect(glint_vec3_make(0.0, 0.0, 0.0), c->radius, g->f_perp,
                                glint_vec3_scale(g->d_perp, 1.0 / dp), &s0, &s1))
        return false;
    *tn = s0 / dp, *tf = s1 / dp, *sn = *sf = 0;
    return true;
}

/* The chord of the line o + t d through the closed cylinder: entry t_in through
 * s_in, exit t_out through s_out, t_in <= t_out. False when the line misses. */
static inline bool glint_cylinder_chord(const struct glint_cylinder *c, glint_vec3 o,
                                        glint_vec3 d, double *t_in, int *s_in, double *t_out,
                                        int *s_out)
{
    glint_vec3 oo, dd;
    struct glint_cylinder_ray g;
    double tn, tf;
    int sn, sf;
    glint_transform_ray(&c->xf, o, d, &oo, &dd);
    g = glint_cylinder_ray_at(c, oo, dd);
    if (!glint_cylinder_side_chord(c, &g, &tn, &sn, &tf, &sf)) return false;
    if (isnan(g.d_par) || isnan(g.f_par)) return false;
    if (g.d_par == 0.0) {
        if (g.f_par < 0.0 || g.f_par > g.height) return false;
    } else {
        double t_base = -g.f_par / g.d_par, t_apex = (g.height - g.f_par) / g.d_par;
        /* moving along a the ray enters through the base, against it the apex;
         * strict comparisons: at the rim the side (surface 0) keeps the tie */
        double t_enter = g.d_par > 0.0 ? t_base : t_apex, t_leave = g.d_par > 0.0 ? t_apex : t_base;
        if (t_enter > tn) tn = t_enter, sn = g.d_par > 0.0 ? 1 : 2;
        if (t_leave < tf) tf = t_leave, sf = g.d_par > 0.0 ? 2 : 1;
    }
    if (!(tn <= tf) || sn == GLINT_SURFACE_NONE || sf == GLINT_SURFACE_NONE) return false;
    *t_in = tn, *s_in = sn, *t_out = tf, *s_out = sf;
    return true;
}

static GLINT_OUT_OF_LINE int
glint_cylinder_spans(const struct glint_cylinder *c, glint_vec3 o, glint_vec3 d,
                     struct glint_span sp[GLINT_SPANS_MAX])
{
    double t0, t1;
    int s0, s1;
    if (!glint_cylinder_chord(c, o, d, &t0, &s0, &t1, &s1)) return 0;
    sp[0] = glint_span_make(t0, s0, t1, s1);
    return 1;
}

static GLINT_OUT_OF_LINE void
glint_cylinder_nearest(const struct glint_cylinder *c, int object, glint_vec3 o, glint_vec3 d,
                       double t_min, double t_max, struct glint_hit *best)
{
    double t0, t1;
    int s0, s1;
    if (glint_cylinder_chord(c, o, d, &t0, &s0, &t1, &s1))
        glint_hit_consider_pair(best, t0, s0, t1, s1, t_min, t_max, object);
}

/* A unit vector perpendicular to the unit a (for a point on the axis itself). */
static inline glint_vec3 glint_cylinder_any_perp(glint_vec3 a)
{
    glint_vec3 e = fabs(a.x) < 0.5 ? glint_vec3_make(1, 0, 0) : glint_vec3_make(0, 1, 0);
    return glint_vec3_normalize(glint_vec3_cross(a, e));
}

/* The hit moved onto its surface in object space (radially onto the side, along
 * the axis onto a cap) and mapped back; the outward normal A^-T n_o; the
 * magnitude of the numbers in A p + t. */
static GLINT_OUT_OF_LINE void
glint_cylinder_surface(const struct glint_cylinder *c, int surface, glint_vec3 o, glint_vec3 d,
                       double t, struct glint_surface_point *out)
{
    glint_vec3 po = glint_transform_inv_point(&c->xf, glint_vec3_madd(o, d, t)), n;
    struct glint_cylinder_ray g = glint_cylinder_ray_at(c, po, glint_vec3_make(0, 0, 0));
    double mag = glint_vec3_max_abs(c->base) > glint_vec3_max_abs(c->apex)
                     ? glint_vec3_max_abs(c->base)
                     : glint_vec3_max_abs(c->apex);
    if (surface == 1 || surface == 2) {
        n = surface == 1 ? glint_vec3_neg(g.axis) : g.axis;
        po = glint_vec3_madd(po, g.axis, (surface == 1 ? 0.0 : g.height) - g.f_par);
    } else {
        double rl = glint_vec3_length(g.f_perp);
        n = rl > 0.0 ? glint_vec3_scale(g.f_perp, 1.0 / rl) : glint_cylinder_any_perp(g.axis);
        po = glint_vec3_madd(glint_vec3_madd(c->base, g.axis, g.f_par), n, c->radius);
    }
    out->point = glint_transform_point(&c->xf, po);
    out->normal = glint_transform_normal(&c->xf, n);
    out->magnitude = glint_transform_magnitude(&c->xf, mag + c->radius);
}

/* Inside the open solid: 0 < f.a < h and |f_perp| < radius, in object space. */
static GLINT_OUT_OF_LINE enum glint_region
glint_cylinder_region_at(const struct glint_cylinder *c, glint_vec3 p)
{
    struct glint_cylinder_ray g =
        glint_cylinder_ray_at(c, glint_transform_inv_point(&c->xf, p), glint_vec3_make(0, 0, 0));
    bool in = g.f_par > 0.0 && g.f_par < g.height && glint_vec3_length(g.f_perp) < c->radius;
    return in ? GLINT_REGION_SOLID : GLINT_REGION_OUTSIDE;
}

#endif
