/* glint geometry: a bounding volume hierarchy over shapes.
 *
 * Built once per render over the bounded shapes (axis-aligned boxes from
 * glint_shape_bounds) with the surface area heuristic, binned (pbrt's and
 * Wald's build: GLINT_BVH_BINS candidate planes per axis, the split of least
 * expected cost nL area(L) + nR area(R)), at most GLINT_BVH_LEAF_MAX shapes a
 * leaf. The binary tree is then collapsed into a 4-wide one (each node holds
 * the boxes of up to four children, found by opening the largest inner child
 * of the binary tree until there are four: Wald et al. 2008, pbrt's and
 * Embree's wide trees), laid out in depth-first order, so one vector operation
 * per slab tests four boxes. A leaf's balls (spheres, shells) are one block of
 * the vector test of geom/shape_set.h, its triangles one block of the vector
 * test of geom/tri_block.h (the ray's half of the watertight test computed
 * once per ray), its cones one block of geom/cone_block.h; other bounded
 * shapes are kept beside them and tested one by one. Unbounded shapes (planes) are tested on every
 * ray, outside the tree. Node boxes are floats rounded outwards, so they still
 * hold every shape, in half the memory; the slab test converts them to double.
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

#include "geom/cone_block.h"
#include "geom/hit.h"
#include "geom/shape.h"
#include "geom/shape_set.h"
#include "geom/tri_block.h"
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

/* Depth bound of the binary tree: the bound above plus 32 halvings (an int's
 * worth of objects), plus one. The wide tree is no deeper. */
#define GLINT_BVH_DEPTH_MAX (GLINT_BVH_SAH_DEPTH_MAX + 33)

/* Traversal stack: each visited node leaves at most three more children on the
 * stack than it took off, at most once per level of the wide tree. */
#define GLINT_BVH_STACK_MAX ((GLINT_BVH_WIDTH - 1) * GLINT_BVH_DEPTH_MAX + 1)

/* Scenes with fewer finite objects than this are traced with the plain loop: for
 * a handful of spheres the box tests cost more than they save. Measured with
 * bench_render spheres (bench/README.md): at 10 spheres the loop is ~15 % faster,
 * at 100 the tree is ~3 x faster; 16 sits at the crossover. */
#define GLINT_BVH_MIN_OBJECTS 16

/* Children per node of the wide tree: four boxes in double fill one 256-bit
 * AVX register per slab. */
#define GLINT_BVH_WIDTH 4

typedef float glint_bvh_flanes __attribute__((vector_size(GLINT_BVH_WIDTH * sizeof(float))));

/* A child code names a wide node (>= 0) or a leaf: -1 - (index * 16 + flags),
 * where index is both the leaf's and its ball block's, and the flags say which
 * of balls, other shapes, triangles and cones it has, so a visit reads only
 * what the leaf holds. */
#define GLINT_BVH_LEAF_BALLS 1
#define GLINT_BVH_LEAF_OTHERS 2
#define GLINT_BVH_LEAF_TRIS 4
#define GLINT_BVH_LEAF_CONES 8
#define GLINT_BVH_LEAF_CODE(index, flags) (-1 - ((index) * 16 + (flags)))
#define GLINT_BVH_LEAF_INDEX(code) ((-1 - (code)) >> 4)
#define GLINT_BVH_LEAF_FLAGS(code) ((-1 - (code)) & 15)

/* One node of the wide tree: the boxes of its children by side, box[a] the
 * lower and box[3 + a] the upper bound on axis a (lane k is child k), rounded
 * outwards (see bvh_build.c), and their codes; lanes from `count` on are
 * empty. 128 bytes: two cache lines. */
struct glint_bvh_node {
    glint_bvh_flanes box[6];
    int child[GLINT_BVH_WIDTH];
    int count;
    int pad_[3];
};

/* A leaf (glint_bvh.leaves[i] beside glint_bvh.set.blocks[i]): its other
 * shapes, how many lanes of its ball block are in use, and its triangle block
 * and cone block (glint_bvh.tris and .cones hold blocks only for the leaves
 * with triangles, with cones: a scene of spheres on a ground polygon pays for
 * two, not for one per leaf). */
struct glint_bvh_leaf {
    int first; /* first of them in glint_bvh.others */
    int count;
    int balls;
    int tris;  /* index in glint_bvh.tris, -1 without triangles */
    int cones; /* index in glint_bvh.cones, -1 without cones */
};

/* A copy of a box, cylinder or CSG shape: it aliases the record the original points
 * at (geom/shape.h), so the hierarchy must not outlive what holds the records. */
struct glint_bvh_other {
    struct glint_shape shape;
    int object;
};

struct glint_bvh {
    struct glint_bvh_node *nodes; /* the wide tree, root first */
    struct glint_bvh_leaf *leaves;
    int node_count, leaf_count;
    int root;                       /* child code of the root; unused when no leaves */
    struct glint_shape_set set;     /* balls in leaf blocks, and the planes */
    struct glint_tri_block *tris;   /* the leaves' triangles; NULL when the scene has none */
    int tri_block_count;
    struct glint_cone_block *cones; /* the leaves' cones; NULL when the scene has none */
    int cone_block_count;
    struct glint_bvh_other *others; /* bounded shapes not balls, triangles or cones */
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

/* The object of a shape with a candidate in t_min < t < t_max, the first one
 * the traversal meets (which one depends on the tree; whether there is one
 * does not), or -1 when there is none. */
int glint_bvh_occluder(const struct glint_bvh *bvh, glint_vec3 o, glint_vec3 d, double t_min,
                       double t_max);

/* Whether any shape has a candidate in t_min < t < t_max. */
bool glint_bvh_occluded(const struct glint_bvh *bvh, glint_vec3 o, glint_vec3 d, double t_min,
                        double t_max);

#endif
