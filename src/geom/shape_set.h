/* glint geometry: a set of shapes laid out for the hot loop.
 *
 * The objects of a scene sit in one array of scene objects (materials and all),
 * one kind after another in no order. For the nearest-hit loop the set keeps
 * each kind in a flat array of its own parameters, in increasing object index,
 * so the loop over one kind is a tight loop over small contiguous records with
 * the kind's inline intersection (geom/sphere.h, shell.h, plane.h) and no
 * dispatch per object. Kinds are visited one after another, so objects are
 * offered out of index order: candidates are kept by the one tie rule in its
 * any-order form over objects (glint_shape_set_consider below).
 *
 * Occlusion (any hit in an interval, for opaque shadows) stops at the first
 * candidate it finds: the answer does not depend on which one. */
#ifndef GLINT_SHAPE_SET_H
#define GLINT_SHAPE_SET_H

#include <stdbool.h>
#include <stddef.h>

#include "geom/hit.h"
#include "geom/shape.h"
#include "util/error.h"
#include "util/vec3.h"

struct glint_set_sphere {
    struct glint_sphere s;
    int object;
};

struct glint_set_shell {
    struct glint_shell s;
    int object;
};

struct glint_set_plane {
    struct glint_plane s;
    int object;
};

struct glint_shape_set {
    struct glint_set_sphere *spheres;
    struct glint_set_shell *shells;
    struct glint_set_plane *planes;
    int sphere_count, shell_count, plane_count;
};

/* Builds the set from count shapes, the k-th at (char *)shapes + k * stride (the
 * shape embedded in each scene object). GLINT_ENOMEM if memory runs out (the
 * set is then empty and destroying it is allowed). */
glint_status glint_shape_set_build(struct glint_shape_set *set, const struct glint_shape *shapes,
                                   size_t stride, int count, struct glint_error *err);
void glint_shape_set_destroy(struct glint_shape_set *set);

/* glint_hit_consider for candidates of objects visited in any order: the
 * nearest t wins, equal t goes to the lower object index, and an object's own
 * surfaces, offered in increasing id, keep the first of equal t. The same hit
 * as the loop over objects in index order (geom/hit.h). */
static inline void glint_shape_set_consider(struct glint_hit *best, double t, double t_min,
                                            double t_max, int object, int surface)
{
    if (t > t_min && t < t_max &&
        (t < best->t || (t == best->t && object < best->object))) {
        best->t = t;
        best->object = object;
        best->surface = surface;
    }
}

/* Nearest hit with t_min < t < t_max over the set; false if none. */
static inline bool glint_shape_set_nearest(const struct glint_shape_set *set, glint_vec3 o,
                                           glint_vec3 d, double t_min, double t_max,
                                           struct glint_hit *best)
{
    bool ahead_only = t_min >= 0.0;
    int k;
    glint_hit_clear(best);
    for (k = 0; k < set->sphere_count; k++) {
        const struct glint_set_sphere *e = &set->spheres[k];
        double t0, t1;
        if (!glint_sphere_roots(e->s.center, e->s.radius, o, d, ahead_only, &t0, &t1)) continue;
        glint_shape_set_consider(best, t0, t_min, t_max, e->object, 0);
        glint_shape_set_consider(best, t1, t_min, t_max, e->object, 0);
    }
    for (k = 0; k < set->plane_count; k++) {
        const struct glint_set_plane *e = &set->planes[k];
        double t;
        if (glint_plane_intersect(e->s.normal, e->s.offset, o, d, &t))
            glint_shape_set_consider(best, t, t_min, t_max, e->object, 0);
    }
    for (k = 0; k < set->shell_count; k++) {
        const struct glint_set_shell *e = &set->shells[k];
        struct glint_hit h;
        glint_hit_clear(&h);
        glint_shell_nearest(&e->s, e->object, o, d, t_min, t_max, &h);
        glint_hit_merge(best, &h);
    }
    return best->object >= 0;
}

/* Whether some candidate lies in t_min < t < t_max (strictly, as for the
 * nearest hit): the first one found ends the search. */
bool glint_shape_set_occluded(const struct glint_shape_set *set, glint_vec3 o, glint_vec3 d,
                              double t_min, double t_max);

#endif
