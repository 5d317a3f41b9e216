/* glint media: the stack of media a ray travels in (nested dielectrics: a glass
 * shell, the air in its cavity and a liquid filling it each give the right pair
 * of indices at every interface), how a surface crossing changes it, and the
 * media containing a point (the camera's, at the start of every primary ray).
 * Stacks are plain values copied per crossing: no allocation per ray. */
#ifndef GLINT_MEDIA_H
#define GLINT_MEDIA_H

#include <stdbool.h>
#include <stdint.h>

#include "scene/effects.h"
#include "scene/scene.h"
#include "util/error.h"
#include "util/vec3.h"

struct glint_medium_entry {
    int object;   /* the object whose region this is */
    int material; /* the material filling it (ior, absorption) */
};

struct glint_medium_stack {
    int count;
    struct glint_medium_entry e[GLINT_MEDIUM_STACK_MAX];
};

/* Index of refraction of the innermost medium (the ambient index outside all). */
static inline double glint_media_ior(const struct glint_scene *scene,
                                     const struct glint_medium_stack *m)
{
    return m->count > 0 ? scene->materials[m->e[m->count - 1].material].ior
                        : scene->ambient_ior;
}

/* Beer coefficients of the innermost medium, NULL outside every object. */
static inline const glint_vec3 *glint_media_absorption(const struct glint_scene *scene,
                                                       const struct glint_medium_stack *m)
{
    return m->count > 0 ? &scene->materials[m->e[m->count - 1].material].absorption : NULL;
}

/* The media on the far side of a crossing of `surface` of object `object`,
 * entering (against the region normal) or leaving its solid: the object's own
 * entry (the region of it the ray was in) is replaced by the region beyond
 * (glint_shape_region_beyond), if a material fills that region. Counts the
 * update in *medium_ops. A push onto a full stack (only a scene whose traced
 * surfaces contradict its geometry can get there) keeps the stack as it is and
 * counts it in *overflow, which the render statistics report. */
void glint_media_cross(const struct glint_scene *scene, const struct glint_medium_stack *in,
                       int object, int surface, bool entering, struct glint_medium_stack *out,
                       uint64_t *medium_ops, uint64_t *overflow);

/* The media containing point p, outermost first: planes (unbounded) enclose
 * everything, then objects by decreasing extent, objects of equal extent in
 * index order. GLINT_EINVALID, naming the point, if more than
 * GLINT_MEDIUM_STACK_MAX objects contain it. */
glint_status glint_media_at(const struct glint_scene *scene, glint_vec3 p,
                            struct glint_medium_stack *media, struct glint_error *err);

#endif
