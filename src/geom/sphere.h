/* glint geometry: the solid sphere, and the ray/sphere routines the shell
 * shares. One shape behind geom/shape.h: surface 0 is the sphere itself. */
#ifndef GLINT_SPHERE_H
#define GLINT_SPHERE_H

#include "geom/hit.h"
#include "util/vec3.h"

struct glint_sphere {
    glint_vec3 center;
    double radius; /* > 0 */
};

/* Roots t0 <= t1 of |o + t d - c| = r for a UNIT direction d. Returns the number
 * of real roots (0 or 2; a tangent ray gives t0 == t1).
 *   f = o - c, b = f.d, and the discriminant is taken as r^2 - |f - b d|^2,
 *   factored (r - |f_perp|)(r + |f_perp|): the classic b^2 - (f.f - r^2) cancels
 *   for small or far spheres (a false tangent hit, or t = 1e8 for both roots).
 *   The larger-magnitude root q = -b - sign(b) h is computed first and the other
 *   as c / q with c = (|f| - r)(|f| + r), so neither root suffers cancellation. */
int glint_sphere_intersect(glint_vec3 center, double radius, glint_vec3 o, glint_vec3 d,
                           double *t0, double *t1);

/* Moves p radially onto the sphere (c + r (p - c)/|p - c|): removes most of the
 * error of o + t d, so spawned rays start within a few ulps of the surface. */
glint_vec3 glint_sphere_reproject(glint_vec3 center, double radius, glint_vec3 p);

/* The ball's chord [t0, t1] (surface 0 at both ends); 0 or 1 interval. */
static inline int glint_sphere_spans(const struct glint_sphere *s, glint_vec3 o, glint_vec3 d,
                                     struct glint_span sp[GLINT_SPANS_MAX])
{
    if (!glint_sphere_intersect(s->center, s->radius, o, d, &sp[0].t_in, &sp[0].t_out))
        return 0;
    sp[0].surface_in = sp[0].surface_out = 0;
    return 1;
}

/* The candidates t0, t1 (surface 0), in that order. */
static inline void glint_sphere_nearest(const struct glint_sphere *s, int object, glint_vec3 o,
                                        glint_vec3 d, double t_min, double t_max,
                                        struct glint_hit *best)
{
    double t0, t1;
    if (glint_sphere_intersect(s->center, s->radius, o, d, &t0, &t1)) {
        glint_hit_consider(best, t0, t_min, t_max, object, 0);
        glint_hit_consider(best, t1, t_min, t_max, object, 0);
    }
}

/* Point on a sphere of radius r about c for the hit o + t d: reprojected, with
 * the outward normal (p - c) / r and the magnitude max|c| + outer_radius. Shared
 * by the shell, whose walls are two such spheres. */
static inline void glint_sphere_surface_at(glint_vec3 center, double r, double outer_radius,
                                           glint_vec3 o, glint_vec3 d, double t,
                                           struct glint_surface_point *out)
{
    out->point = glint_sphere_reproject(center, r, glint_vec3_madd(o, d, t));
    out->normal = glint_vec3_scale(glint_vec3_sub(out->point, center), 1.0 / r);
    out->magnitude = glint_vec3_max_abs(center) + outer_radius;
}

static inline void glint_sphere_surface(const struct glint_sphere *s, int surface, glint_vec3 o,
                                        glint_vec3 d, double t, struct glint_surface_point *out)
{
    (void)surface;
    glint_sphere_surface_at(s->center, s->radius, s->radius, o, d, t, out);
}

/* Inside the open ball: |p - c| < r. */
static inline enum glint_region glint_sphere_region_at(const struct glint_sphere *s,
                                                       glint_vec3 p)
{
    return glint_vec3_length(glint_vec3_sub(p, s->center)) < s->radius ? GLINT_REGION_SOLID
                                                                        : GLINT_REGION_OUTSIDE;
}

void glint_sphere_bounds(const struct glint_sphere *s, struct glint_bounds *b);
int glint_sphere_boundaries(const struct glint_sphere *s,
                            struct glint_boundary out[GLINT_BOUNDARIES_MAX]);
enum glint_region glint_sphere_region_around(const struct glint_sphere *s,
                                             const struct glint_boundary *hull);

#endif
