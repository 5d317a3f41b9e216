/* glint geometry: a bounding volume hierarchy over shapes.
 *
 * Built once per render over the bounded shapes (axis-aligned boxes from
 * glint_shape_bounds) with the surface area heuristic, binned (pbrt's and
 * Wald's build: GLINT_BVH_BINS candidate planes per axis, the split of least
 * expected cost nL area(L) + nR area(R)), at most GLINT_BVH_LEAF_MAX shapes a
 * leaf, flattened into one array in depth-first order. A leaf's balls (spheres,
 * shells) are one block of the vector test of geom/shape_set.h; other bounded
 * shapes are kept beside them and tested one by one. Unbounded shapes (planes)
 * are tested on every ray, outside the tree. Node boxes are floats rounded
 * outwards, so they still hold every shape, in half the memory.
 *
 * Traversal uses a fixed stack: no allocation per ray. Each visited shape's
 * candidates are kept by (t, object index) (glint_shape_set_consider), so the
 * hierarchy finds the hit of the loop over every shape in index order, bit for
 * bit, whatever order it visits them in. Occlusion stops at the first hit.
 *
 * The build keeps no state outside its arguments (reentrant). Ownership:
 * glint_bvh_build fills a caller-owned struct glint_bvh whose arrays are
 * malloc'd; glint_bvh_destroy frees them. */
#ifndef GLINT_BVH_H
#define GLINT_BVH_H

#include <stdbool.h>
#include <stddef.h>

#include "geom/hit.h"
#include "geom/shape.h"
#include "geom/shape_set.h"
#include "util/error.h"
#include "util/vec3.h"

/* Shapes per leaf: one block of the vector ball test (GLINT_SET_LANES). */
#define GLINT_BVH_LEAF_MAX GLINT_SET_LANES

/* Candidate split planes per axis. 16 bins find splits within a few percent of
 * the full sweep's cost (Wald 2007) at a fraction of its sorting. */
#define GLINT_BVH_BINS 16

/* Below this depth the build splits by the heuristic; from it on at the median
 * (which halves the count), so no tree is deeper than this plus log2(n). */
#define GLINT_BVH_SAH_DEPTH_MAX 64

/* Traversal stack depth: the depth bound above plus 32 halvings (an int's worth
 * of objects), plus one. */
#define GLINT_BVH_STACK_MAX (GLINT_BVH_SAH_DEPTH_MAX + 33)

/* Scenes with fewer finite objects than this are traced with the plain loop: for
 * a handful of spheres the box tests cost more than they save. Measured with
 * bench_render spheres (bench/README.md): at 10 spheres the loop is ~15 % faster,
 * at 100 the tree is ~3 x faster; 16 sits at the crossover. */
#define GLINT_BVH_MIN_OBJECTS 16

struct glint_bvh_node {
    float lo[3], hi[3]; /* box, rounded outwards (see bvh.c) */
    int child;          /* inner: right child (the left one is next); leaf: block or -1 */
    int count;          /* leaf: number of other shapes (>= 0); inner: -1 */
    int first;          /* leaf: first of them in glint_bvh.others */
    int axis;           /* inner: split axis, for front-to-back order */
};

struct glint_bvh_other {
    struct glint_shape shape;
    int object;
};

struct glint_bvh {
    struct glint_bvh_node *nodes;
    int node_count;
    struct glint_shape_set set;     /* balls in leaf blocks, and the planes */
    struct glint_bvh_other *others; /* bounded shapes that are not balls, in leaf order */
    int other_count;
    int plane_count;                /* unbounded shapes, tested on every ray */
    int object_count;               /* number of shapes when built */
};

/* Builds the hierarchy over count shapes, the k-th at (char *)shapes + k * stride
 * (the shape embedded in each scene object, or a plain array). GLINT_ENOMEM if
 * memory runs out; the bvh is then empty and destroying it is allowed. */
glint_status glint_bvh_build(struct glint_bvh *bvh, const struct glint_shape *shapes,
                             size_t stride, int count, struct glint_error *err);

void glint_bvh_destroy(struct glint_bvh *bvh);

/* Bytes the hierarchy holds (nodes, blocks, shapes), for the statistics. */
size_t glint_bvh_bytes(const struct glint_bvh *bvh);

/* Nearest hit with t_min < t < t_max; false if none. Exactly the hit of the plain
 * loop over all shapes with the same ray and interval. */
bool glint_bvh_nearest(const struct glint_bvh *bvh, glint_vec3 o, glint_vec3 d, double t_min,
                       double t_max, struct glint_hit *best);

/* Whether any shape has a candidate in t_min < t < t_max. */
bool glint_bvh_occluded(const struct glint_bvh *bvh, glint_vec3 o, glint_vec3 d, double t_min,
                        double t_max);

#endif
