/* glint geometry: a bounding volume hierarchy over a scene's finite objects.
 *
 * Built once per render over the spheres and hollow spheres (axis-aligned boxes,
 * median split along the widest axis of the box centres, at most
 * GLINT_BVH_LEAF_MAX objects a leaf), flattened into one array in depth-first
 * order; planes are infinite and are tested on every ray, outside the tree.
 * Traversal uses a fixed stack: no allocation per ray. The result is the one the
 * tracer's linear loop over every object gives, bit for bit: the nearest t with
 * t_min < t < t_max, ties going to the lowest object index, and inside one object
 * the first of (outer t0, outer t1, inner t0, inner t1) -- the order in which the
 * loop considers them with a strict `<`.
 *
 * Ownership: glint_bvh_build fills a caller-owned struct glint_bvh whose arrays
 * are malloc'd; glint_bvh_destroy frees them. */
#ifndef GLINT_BVH_H
#define GLINT_BVH_H

#include <stdbool.h>

#include "scene/scene.h"
#include "util/error.h"
#include "util/vec3.h"

/* Objects per leaf: testing 4 spheres costs about as much as descending two more
 * levels of boxes, so smaller leaves would not pay for their extra nodes. */
#define GLINT_BVH_LEAF_MAX 4

/* Traversal stack depth. The median split halves every node, so the depth is at
 * most ceil(log2(n / GLINT_BVH_LEAF_MAX)) + 1; 64 levels hold any object count an
 * int can index. */
#define GLINT_BVH_STACK_MAX 64

/* Scenes with fewer finite objects than this are traced with the plain loop: for
 * a handful of spheres the box tests cost more than they save. Measured with
 * bench_render spheres (bench/README.md): at 10 spheres the loop is ~15 % faster,
 * at 100 the tree is ~3 x faster; 16 sits at the crossover. */
#define GLINT_BVH_MIN_OBJECTS 16

struct glint_bvh_node {
    double lo[3], hi[3]; /* box (padded, see bvh.c) */
    int first;           /* leaf: first slot in glint_bvh.prims; inner: right child */
    int count;           /* leaf: number of objects (> 0); inner: 0, left child is next */
    int axis;            /* inner: split axis, for front-to-back order */
};

struct glint_bvh {
    struct glint_bvh_node *nodes;
    int node_count;
    int *prims;          /* object indices in leaf order */
    int prim_count;
    int *planes;         /* infinite objects, tested on every ray, increasing index */
    int plane_count;
    int object_count;    /* scene->object_count when built */
};

/* Nearest hit found by the tree (same meaning as the tracer's). */
struct glint_bvh_hit {
    double t;
    int object;  /* -1 if none */
    int surface; /* 0 outer sphere or plane, 1 inner sphere of a hollow shell */
};

/* Builds the hierarchy over scene's objects. GLINT_EINVALID if memory runs out;
 * on failure bvh is empty (destroying it is still allowed). */
glint_status glint_bvh_build(struct glint_bvh *bvh, const struct glint_scene *scene,
                             struct glint_error *err);

void glint_bvh_destroy(struct glint_bvh *bvh);

/* Nearest hit with t_min < t < t_max for the unit direction d; false if none. */
bool glint_bvh_nearest(const struct glint_bvh *bvh, const struct glint_scene *scene,
                       glint_vec3 o, glint_vec3 d, double t_min, double t_max,
                       struct glint_bvh_hit *best);

/* Switches acceleration on (default) or off for tracers initialised later, process-wide;
 * for the equivalence test and the before/after benchmark. */
void glint_bvh_set_enabled(bool enabled);
bool glint_bvh_enabled(void);

#endif
