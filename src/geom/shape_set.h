/* glint geometry: a set of shapes laid out for the hot loop.
 *
 * The objects of a scene sit in one array of scene objects (materials and all),
 * one kind after another in no order. For the nearest-hit loop the set keeps
 * each kind in a flat array of its own parameters, and every shape bounded by
 * a sphere (spheres, and shells by their outer wall) once more as a "ball" in
 * structure-of-arrays form, GLINT_SET_LANES balls to a block. The loop tests a
 * block's balls at once (one vector operation per step, GCC vector extensions:
 * AVX where the build has it, pairs of SSE2 operations otherwise) with the
 * sphere's own fast rejection (glint_sphere_roots), and only the balls that
 * pass go on to the shape's exact intersection. Each lane computes the very
 * operations of the scalar test, in the same order, so the rejection is the
 * same bit for bit and the hit is the one of the loop over objects.
 *
 * Kinds are visited one after another, so objects are offered out of index
 * order: candidates are kept by the one tie rule in its any-order form over
 * objects (glint_shape_set_consider below).
 *
 * Bounded shapes that are not balls (boxes, cylinders) are kept whole in an
 * "others" list and tested one by one after the planes, as the bounding
 * hierarchy keeps them beside its leaves' blocks (geom/bvh.h).
 *
 * Occlusion (any hit in an interval, for opaque shadows) stops at the first
 * candidate it finds: the answer does not depend on which one. */
#ifndef GLINT_SHAPE_SET_H
#define GLINT_SHAPE_SET_H

#include <stdbool.h>
#include <stddef.h>
#include <stdint.h>
#if defined(__AVX__)
#include <immintrin.h>
#endif

#include "geom/hit.h"
#include "geom/shape.h"
#include "util/error.h"
#include "util/vec3.h"

/* Balls per block: four doubles fill one 256-bit AVX register. */
#define GLINT_SET_LANES 4

typedef double glint_lanes __attribute__((vector_size(GLINT_SET_LANES * sizeof(double))));
typedef long long glint_lane_mask
    __attribute__((vector_size(GLINT_SET_LANES * sizeof(long long))));

/* One block of balls: centres, the rejection threshold of each (r^2 scaled as
 * in glint_sphere_roots, +inf where the sphere skips the fast test, -1 in the
 * unused lanes of the last block so they always fail), and the shape behind
 * each lane: slot >= 0 is spheres[slot], GLINT_SLOT_NONE an unused lane, any
 * other negative slot shells[-1 - slot]. */
#define GLINT_SLOT_NONE (-2147483647 - 1)

struct glint_ball_block {
    glint_lanes cx, cy, cz, reject;
    int slot[GLINT_SET_LANES];
};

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

/* A bounded shape that is not a ball, whole (its kind's hot operations through
 * the switches of geom/shape.h). The copy points at the box's or cylinder's
 * record as the original does, without owning it (geom/shape.h): the set must
 * not outlive the scene, or the test's storage, that holds the records. */
struct glint_set_other {
    struct glint_shape s;
    int object;
};

struct glint_shape_set {
    struct glint_set_sphere *spheres;
    struct glint_set_shell *shells;
    struct glint_set_plane *planes;
    struct glint_set_other *others;  /* boxes, cylinders, in increasing object index */
    struct glint_ball_block *blocks; /* balls in increasing object index */
    int sphere_count, shell_count, plane_count, other_count, block_count;
};

/* Building a set piece by piece (the bounding hierarchy lays its leaves' balls
 * out as blocks in its own order): room for the given numbers of each kind and
 * of blocks, every block empty (GLINT_ENOMEM, the set empty, if memory runs
 * out); then each shape added, by object index, returning its slot (a plane's
 * slot is its index in planes, another shape's its index in others); then each
 * ball put into a lane. */
glint_status glint_shape_set_reserve(struct glint_shape_set *set, const int n[GLINT_SHAPE_KIND_COUNT],
                                     int blocks, struct glint_error *err);
int glint_shape_set_add(struct glint_shape_set *set, const struct glint_shape *s, int object);
void glint_ball_block_put(struct glint_ball_block *blk, int lane, const struct glint_shape *s,
                          int slot);

/* Whether a shape is a ball of the set (bounded by its outer sphere). */
bool glint_shape_is_ball(const struct glint_shape *s);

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

/* The ray's relation to each lane's centre (struct glint_sphere_ray, by lane). */
struct glint_ball_lanes {
    glint_lanes b, ff, pp;
};

/* The lanes of block blk whose ball the ray may hit: the vector form of
 * glint_sphere_ray_at and glint_sphere_rejects (f = o - c, b = f.d, |f|^2,
 * |f - b d|^2, in the same order of operations), which it leaves in *g. */
static inline glint_lane_mask glint_ball_block_keep(const struct glint_ball_block *blk,
                                                    glint_vec3 o, glint_vec3 d, bool ahead_only,
                                                    struct glint_ball_lanes *g)
{
    glint_lanes fx = o.x - blk->cx, fy = o.y - blk->cy, fz = o.z - blk->cz, px, py, pz;
    glint_lane_mask out;
    g->b = fx * d.x + fy * d.y + fz * d.z;
    g->ff = fx * fx + fy * fy + fz * fz;
    px = fx + -g->b * d.x;
    py = fy + -g->b * d.y;
    pz = fz + -g->b * d.z;
    g->pp = px * px + py * py + pz * pz;
    out = g->pp > blk->reject;
    if (ahead_only) out |= (g->b > 0.0) & (g->ff > blk->reject);
    return ~out;
}

/* The lanes of a mask as bits (lane k is bit k): one instruction with AVX, where
 * reading the lanes one by one costs a store and four loads. */
static inline unsigned glint_lane_bits(glint_lane_mask m)
{
#if defined(__AVX__)
    return (unsigned)_mm256_movemask_pd((__m256d)m);
#else
    unsigned bits = 0u;
    int lane;
    for (lane = 0; lane < GLINT_SET_LANES; lane++) bits |= (m[lane] != 0 ? 1u : 0u) << lane;
    return bits;
#endif
}

/* Lane-wise |x| (the sign bits cleared). */
static inline glint_lanes glint_lanes_abs(glint_lanes x)
{
    const glint_lane_mask sign = {INT64_MIN, INT64_MIN, INT64_MIN, INT64_MIN};
    return (glint_lanes)((glint_lane_mask)x & ~sign);
}

static inline struct glint_sphere_ray glint_ball_lane(const struct glint_ball_lanes *g, int lane)
{
    struct glint_sphere_ray r;
    r.b = g->b[lane];
    r.ff = g->ff[lane];
    r.pp = g->pp[lane];
    return r;
}

/* The candidates of the ball in `slot` (a sphere or a shell) that passed the
 * fast tests, from the ray's relation g to its centre. */
static GLINT_ALWAYS_INLINE void glint_ball_nearest(const struct glint_shape_set *set, int slot,
                                      const struct glint_sphere_ray *g, double t_min,
                                      double t_max, struct glint_hit *best)
{
    if (slot >= 0) {
        const struct glint_set_sphere *e = &set->spheres[slot];
        double t0, t1;
        if (!glint_sphere_roots_of(g, e->s.radius, &t0, &t1)) return;
        glint_shape_set_consider(best, t0, t_min, t_max, e->object, 0);
        glint_shape_set_consider(best, t1, t_min, t_max, e->object, 0);
    } else {
        const struct glint_set_shell *e = &set->shells[-1 - slot];
        struct glint_hit h;
        glint_hit_clear(&h);
        glint_shell_nearest_from(&e->s, g, e->object, t_min, t_max, &h);
        glint_hit_merge(best, &h);
    }
}

/* Offers the candidates of the balls of one block to best; with `any`, stops
 * at the first candidate accepted (an occlusion query on a cleared best).
 * Returns whether best holds a hit. */
static inline bool glint_shape_set_block_visit(const struct glint_shape_set *set,
                                               const struct glint_ball_block *blk, glint_vec3 o,
                                               glint_vec3 d, double t_min, double t_max,
                                               bool any, struct glint_hit *best)
{
    struct glint_ball_lanes g;
    unsigned keep = glint_lane_bits(glint_ball_block_keep(blk, o, d, t_min >= 0.0, &g));
    /* the kept lanes in increasing order, as a loop over all four visits them */
    while (keep != 0u) {
        int lane = __builtin_ctz(keep);
        keep &= keep - 1u;
        if (blk->slot[lane] != GLINT_SLOT_NONE) {
            struct glint_sphere_ray r = glint_ball_lane(&g, lane);
            glint_ball_nearest(set, blk->slot[lane], &r, t_min, t_max, best);
            if (any && best->object >= 0) return true;
        }
    }
    return best->object >= 0;
}

static inline void glint_shape_set_block_nearest(const struct glint_shape_set *set,
                                                 const struct glint_ball_block *blk, glint_vec3 o,
                                                 glint_vec3 d, double t_min, double t_max,
                                                 struct glint_hit *best)
{
    (void)glint_shape_set_block_visit(set, blk, o, d, t_min, t_max, false, best);
}

/* Offers the candidates of the set's planes to best. */
static inline void glint_shape_set_planes_nearest(const struct glint_shape_set *set,
                                                  glint_vec3 o, glint_vec3 d, double t_min,
                                                  double t_max, struct glint_hit *best)
{
    int k;
    for (k = 0; k < set->plane_count; k++) {
        const struct glint_set_plane *e = &set->planes[k];
        double t;
        if (glint_plane_intersect(e->s.normal, e->s.offset, o, d, &t))
            glint_shape_set_consider(best, t, t_min, t_max, e->object, 0);
    }
}

/* Offers the candidates of the set's other shapes to best, each shape's best
 * merged by the any-order rule. */
static inline void glint_shape_set_others_nearest(const struct glint_shape_set *set,
                                                  glint_vec3 o, glint_vec3 d, double t_min,
                                                  double t_max, struct glint_hit *best)
{
    int k;
    for (k = 0; k < set->other_count; k++) {
        struct glint_hit h;
        glint_hit_clear(&h);
        glint_shape_nearest(&set->others[k].s, set->others[k].object, o, d, t_min, t_max, &h);
        glint_hit_merge(best, &h);
    }
}

/* Nearest hit with t_min < t < t_max over the set; false if none. */
static inline bool glint_shape_set_nearest(const struct glint_shape_set *set, glint_vec3 o,
                                           glint_vec3 d, double t_min, double t_max,
                                           struct glint_hit *best)
{
    int k;
    glint_hit_clear(best);
    for (k = 0; k < set->block_count; k++)
        glint_shape_set_block_nearest(set, &set->blocks[k], o, d, t_min, t_max, best);
    glint_shape_set_planes_nearest(set, o, d, t_min, t_max, best);
    if (set->other_count > 0) glint_shape_set_others_nearest(set, o, d, t_min, t_max, best);
    return best->object >= 0;
}

/* Whether some candidate lies in t_min < t < t_max (strictly, as for the
 * nearest hit): the first one found ends the search. The block form tests one
 * block's balls only, the plane form the set's planes only. */
bool glint_shape_set_block_occluded(const struct glint_shape_set *set,
                                    const struct glint_ball_block *blk, glint_vec3 o,
                                    glint_vec3 d, double t_min, double t_max);
bool glint_shape_set_planes_occluded(const struct glint_shape_set *set, glint_vec3 o,
                                     glint_vec3 d, double t_min, double t_max);
bool glint_shape_set_others_occluded(const struct glint_shape_set *set, glint_vec3 o,
                                     glint_vec3 d, double t_min, double t_max);
bool glint_shape_set_occluded(const struct glint_shape_set *set, glint_vec3 o, glint_vec3 d,
                              double t_min, double t_max);

#endif
