/* glint geometry: the shell (scene files' hollow_sphere), the solid between an
 * outer sphere of radius `radius` (surface 0) and an inner one of radius
 * radius - thickness (surface 1) about the same centre. The cavity inside the
 * inner sphere is its own region, which the object may fill with a material. */
#ifndef GLINT_SHELL_H
#define GLINT_SHELL_H

#include "geom/hit.h"
#include "geom/sphere.h"
#include "util/vec3.h"

struct glint_shell {
    glint_vec3 center;
    double radius;    /* outer radius, > 0 */
    double thickness; /* wall thickness, 0 < thickness < radius */
};

/* The inner radius, always computed by this one subtraction. */
static inline double glint_shell_inner_radius(const struct glint_shell *s)
{
    return s->radius - s->thickness;
}

/* The outer chord minus the inner one: [o0, i0] (0 -> 1) and [i1, o1] (1 -> 0),
 * or the whole outer chord when the ray misses the cavity. The inner sphere is
 * intersected only when the outer one is hit, as v0.1 did. */
static inline int glint_shell_spans(const struct glint_shell *s, glint_vec3 o, glint_vec3 d,
                                    struct glint_span sp[GLINT_SPANS_MAX])
{
    double o0, o1, i0, i1;
    if (!glint_sphere_intersect(s->center, s->radius, o, d, &o0, &o1)) return 0;
    if (!glint_sphere_intersect(s->center, glint_shell_inner_radius(s), o, d, &i0, &i1)) {
        sp[0] = glint_span_make(o0, 0, o1, 0);
        return 1;
    }
    sp[0] = glint_span_make(o0, 0, i0, 1);
    sp[1] = glint_span_make(i1, 1, o1, 0);
    return 2;
}

/* glint_shell_nearest from the ray's relation to the centre, which both walls
 * share (concentric spheres); the vector ball test (geom/shape_set.h) has it. */
static inline void glint_shell_nearest_from(const struct glint_shell *s,
                                            const struct glint_sphere_ray *g, int object,
                                            double t_min, double t_max, struct glint_hit *best)
{
    /* the inner sphere is concentric and smaller: when the outer one lies wholly
     * behind the origin (the ahead_only skip), so does the inner one */
    bool ahead_only = t_min >= 0.0;
    double r_in = glint_shell_inner_radius(s), t0, t1;
    if (glint_sphere_rejects(g, s->radius, ahead_only) ||
        !glint_sphere_roots_of(g, s->radius, &t0, &t1))
        return;
    glint_hit_consider(best, t0, t_min, t_max, object, 0);
    glint_hit_consider(best, t1, t_min, t_max, object, 0);
    if (!glint_sphere_rejects(g, r_in, ahead_only) && glint_sphere_roots_of(g, r_in, &t0, &t1)) {
        glint_hit_consider(best, t0, t_min, t_max, object, 1);
        glint_hit_consider(best, t1, t_min, t_max, object, 1);
    }
}

/* The candidates in surface order: outer t0, t1 (surface 0), then inner t0, t1
 * (surface 1), the inner sphere only when the outer one is hit. */
static inline void glint_shell_nearest(const struct glint_shell *s, int object, glint_vec3 o,
                                       glint_vec3 d, double t_min, double t_max,
                                       struct glint_hit *best)
{
    struct glint_sphere_ray g = glint_sphere_ray_at(s->center, o, d);
    glint_shell_nearest_from(s, &g, object, t_min, t_max, best);
}

/* The inner wall bounds the solid from inside: its normal points to the centre. */
static inline void glint_shell_surface(const struct glint_shell *s, int surface, glint_vec3 o,
                                       glint_vec3 d, double t, struct glint_surface_point *out)
{
    double r = surface == 1 ? glint_shell_inner_radius(s) : s->radius;
    glint_sphere_surface_at(s->center, r, s->radius, o, d, t, out);
    if (surface == 1) out->normal = glint_vec3_neg(out->normal);
}

static inline enum glint_region glint_shell_region_at(const struct glint_shell *s, glint_vec3 p)
{
    double dist = glint_vec3_length(glint_vec3_sub(p, s->center));
    if (!(dist < s->radius)) return GLINT_REGION_OUTSIDE;
    return dist > glint_shell_inner_radius(s) ? GLINT_REGION_SOLID : GLINT_REGION_CAVITY;
}

/* Leaving the solid through the inner wall (surface 1) enters the cavity. */
static inline enum glint_region glint_shell_region_leaving(int surface)
{
    return surface == 1 ? GLINT_REGION_CAVITY : GLINT_REGION_OUTSIDE;
}


#endif
