/* glint scene: the pairs of objects whose bounding boxes meet, found by sorting and
 * sweeping instead of trying all n^2 pairs, so checks between objects (media that
 * cut each other, media nested in media) stay O(n log n + k) for k candidate pairs
 * and a scene of 10^6 spheres is checked in seconds. */
#ifndef GLINT_SCENE_PAIRS_H
#define GLINT_SCENE_PAIRS_H

#include "scene/scene.h"

/* Which objects take part, and what to do with each candidate pair (a < b, both
 * selected). visit returns nonzero to stop the sweep early. */
struct glint_pairs_visitor {
    int (*select)(const struct glint_scene *scene, int object, void *ctx);
    int (*visit)(const struct glint_scene *scene, int a, int b, void *ctx);
    void *ctx;
};

/* Calls v->visit for every pair of selected objects whose closed bounding boxes
 * intersect (so every pair that can cross, touch or contain one another), each pair
 * once; an unbounded object (a plane) pairs with every selected object. The order
 * of the pairs is unspecified. GLINT_ENOMEM (with a message in err) if the sort
 * cannot be allocated. */
glint_status glint_scene_pairs(const struct glint_scene *scene,
                               const struct glint_pairs_visitor *v, struct glint_error *err);

#endif
