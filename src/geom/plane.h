/* glint geometry: the plane, bounding the half-space dot(n, p) < offset (the
 * side opposite the normal is the solid). One shape behind geom/shape.h:
 * surface 0 is the plane. */
#ifndef GLINT_PLANE_H
#define GLINT_PLANE_H

#include <math.h>
#include <stdbool.h>

#include "geom/hit.h"
#include "util/vec3.h"

/* Rays closer to parallel than this (|n.d| below it, unit vectors) miss the plane:
 * the hit would be farther than ~1e12 units for an origin at unit distance, beyond
 * any scene glint renders, and t would carry no significant digits. */
#define GLINT_PLANE_PARALLEL_EPS 1e-12

struct glint_plane {
    glint_vec3 normal; /* unit (normalised by the loader) */
    double offset;     /* points p with dot(normal, p) == offset */
};

/* Plane dot(n, p) = offset with unit n. Sets *t (may be negative) and returns true
 * unless the ray is parallel to the plane. */
static inline bool glint_plane_intersect(glint_vec3 n, double offset, glint_vec3 o,
                                         glint_vec3 d, double *t)
{
    double dn = glint_vec3_dot(n, d);
    if (fabs(dn) < GLINT_PLANE_PARALLEL_EPS) return false;
    *t = (offset - glint_vec3_dot(n, o)) / dn;
    return true;
}

/* The half-space's part of the line: [t, inf) for a ray going against the
 * normal (entering), (-inf, t] otherwise; none for a parallel ray. */
static inline int glint_plane_spans(const struct glint_plane *s, glint_vec3 o, glint_vec3 d,
                                    struct glint_span sp[GLINT_SPANS_MAX])
{
    double t;
    if (!glint_plane_intersect(s->normal, s->offset, o, d, &t)) return 0;
    sp[0] = glint_vec3_dot(s->normal, d) < 0.0
                ? glint_span_make(t, 0, INFINITY, GLINT_SURFACE_NONE)
                : glint_span_make(-INFINITY, GLINT_SURFACE_NONE, t, 0);
    return 1;
}

static inline void glint_plane_nearest(const struct glint_plane *s, int object, glint_vec3 o,
                                       glint_vec3 d, double t_min, double t_max,
                                       struct glint_hit *best)
{
    double t;
    if (glint_plane_intersect(s->normal, s->offset, o, d, &t))
        glint_hit_consider(best, t, t_min, t_max, object, 0);
}

/* o + t d as computed (a plane needs no reprojection), the normal, |offset|. */
static inline void glint_plane_surface(const struct glint_plane *s, int surface, glint_vec3 o,
                                       glint_vec3 d, double t, struct glint_surface_point *out)
{
    (void)surface;
    out->point = glint_vec3_madd(o, d, t);
    out->normal = s->normal;
    out->magnitude = fabs(s->offset);
}

static inline enum glint_region glint_plane_region_at(const struct glint_plane *s, glint_vec3 p)
{
    return glint_vec3_dot(s->normal, p) < s->offset ? GLINT_REGION_SOLID : GLINT_REGION_OUTSIDE;
}


#endif
