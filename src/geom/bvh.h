/* glint geometry: a bounding volume hierarchy over shapes.
 *
 * Built once per render over the bounded shapes (axis-aligned boxes from
 * glint_shape_bounds, median split along the widest axis of the box centroids,
 * at most GLINT_BVH_LEAF_MAX shapes a leaf), flattened into one array in
 * depth-first order; unbounded shapes (planes) are tested on every ray, outside
 * the tree. Traversal uses a fixed stack: no allocation per ray. Each visited
 * shape's own nearest hit is merged by (t, object index) (glint_hit_merge), so
 * the hierarchy finds the hit of the loop over every shape in index order, bit
 * for bit, whatever order it visits them in.
 *
 * The build keeps no state outside its arguments (reentrant). Ownership:
 * glint_bvh_build fills a caller-owned struct glint_bvh whose arrays (a copy of
 * the shapes included) are malloc'd; glint_bvh_destroy frees them. */
#ifndef GLINT_BVH_H
#define GLINT_BVH_H

#include <stdbool.h>
#include <stddef.h>

#include "geom/hit.h"
#include "geom/shape.h"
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
    struct glint_shape *shapes; /* copy of the shapes, by object index */
    struct glint_bvh_node *nodes;
    int node_count;
    int *prims;          /* shape indices in leaf order */
    int prim_count;
    int *planes;         /* unbounded shapes, tested on every ray, increasing index */
    int plane_count;
    int object_count;    /* number of shapes when built */
};

/* Builds the hierarchy over count shapes, shape k at (const char *)shapes +
 * k * stride (so a scene's objects, which embed their shapes, can be passed
 * directly); k is the object index hits report. GLINT_ENOMEM if memory runs
 * out; on failure bvh is empty (destroying it is still allowed). */
glint_status glint_bvh_build(struct glint_bvh *bvh, const struct glint_shape *shapes,
                             size_t stride, int count, struct glint_error *err);

void glint_bvh_destroy(struct glint_bvh *bvh);

/* Nearest hit with t_min < t < t_max for the unit direction d among the shapes
 * the hierarchy was built over; false (best cleared) if none. */
bool glint_bvh_nearest(const struct glint_bvh *bvh, glint_vec3 o, glint_vec3 d, double t_min,
                       double t_max, struct glint_hit *best);

#endif
