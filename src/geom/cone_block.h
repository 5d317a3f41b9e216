/* glint geometry: four cones tested at once.
 *
 * The bounding hierarchy keeps the cones of a leaf (NFF's `c`, geom/cone.h)
 * in one block, laid out as structure of arrays, with what glint_cone_roots
 * derives from the record on every call computed once, by the same
 * operations: the unit axis a = w (1 / h) of w = apex - base, h = |w| and the
 * slope k = (r1 - r0) / h. For a ray the block computes in vector lanes, each
 * lane the scalar path's operations in the same order (the build keeps
 * -ffp-contract=off; a - b, a * b, a + b are IEEE operations lane by lane),
 * the quadratic's coefficients and discriminant, and hands the lanes the
 * scalar test does not reject there (a linear case, or disc >= 0) to
 * glint_cone_nearest on the lane's record. The lanes it drops are exactly
 * those whose scalar test returns no root, so a block finds the candidates of
 * the four scalar tests, bit for bit; ties are resolved by glint_hit_merge, as
 * for any shapes visited out of index order.
 *
 * Unused lanes, and cones of no height (whose scalar test never finds a
 * root), hold object -1 and are skipped. Ownership: a lane points at its
 * cone's record without owning it (the scene does, geom/cone.h). */
#ifndef GLINT_CONE_BLOCK_H
#define GLINT_CONE_BLOCK_H

#include <stdbool.h>

#include "geom/cone.h"
#include "geom/hit.h"
#include "geom/shape_set.h"
#include "util/vec3.h"

struct glint_cone_block {
    glint_lanes base[3], axis[3]; /* by coordinate: the base centre, the unit axis a */
    glint_lanes k, k2, r0;        /* the slope k, k * k, the base radius */
    const struct glint_cone *cone[GLINT_SET_LANES]; /* the record of each lane */
    int object[GLINT_SET_LANES];                    /* -1 in an unused lane */
    int pad_[12];
};

/* Six cache lines: the hierarchy's aligned_alloc(64, n * size) needs a size
 * that is a multiple of 64 (C11), and no block straddles a line more. */
_Static_assert(sizeof(struct glint_cone_block) == 384, "a cone block fills six cache lines");

/* An empty block: every lane unused. */
void glint_cone_block_clear(struct glint_cone_block *blk);

/* Puts cone c (object index `object`) into lane `lane`. */
void glint_cone_block_put(struct glint_cone_block *blk, int lane, const struct glint_cone *c,
                          int object);

/* The lanes whose scalar test (glint_cone_roots) may find a root: those in
 * the linear case or with a discriminant >= 0, computed as it computes them. */
static inline unsigned glint_cone_block_keep(const struct glint_cone_block *blk, glint_vec3 o,
                                             glint_vec3 d)
{
    glint_lanes fx = o.x - blk->base[0], fy = o.y - blk->base[1], fz_ = o.z - blk->base[2];
    glint_lanes ax = blk->axis[0], ay = blk->axis[1], az = blk->axis[2];
    glint_lanes fz = fx * ax + fy * ay + fz_ * az;
    glint_lanes dz = d.x * ax + d.y * ay + d.z * az;
    glint_lanes fpx = fx + -fz * ax, fpy = fy + -fz * ay, fpz = fz_ + -fz * az;
    glint_lanes dpx = d.x + -dz * ax, dpy = d.y + -dz * ay, dpz = d.z + -dz * az;
    glint_lanes c0 = blk->r0 + blk->k * fz, c1 = blk->k * dz;
    glint_lanes qa = (dpx * dpx + dpy * dpy + dpz * dpz) - c1 * c1;
    glint_lanes qb = (fpx * dpx + fpy * dpy + fpz * dpz) - c0 * c1;
    glint_lanes qc = (fpx * fpx + fpy * fpy + fpz * fpz) - c0 * c0;
    glint_lanes disc = qb * qb - qa * qc;
    double dd = glint_vec3_dot(d, d);
    glint_lane_mask linear = glint_lanes_abs(qa) <= GLINT_CONE_LINEAR_EPS * (dd + blk->k2);
    return glint_lane_bits(linear | (disc >= 0.0));
}

/* Offers the candidates of the block's cones to best (each cone's own best
 * merged by the any-order rule); with `any`, stops at the first one accepted
 * (an occlusion query on a cleared best). Returns whether best holds a hit. */
static GLINT_ALWAYS_INLINE bool glint_cone_block_visit(const struct glint_cone_block *blk,
                                                       glint_vec3 o, glint_vec3 d, double t_min,
                                                       double t_max, bool any,
                                                       struct glint_hit *best)
{
    unsigned keep = glint_cone_block_keep(blk, o, d);
    while (keep != 0u) {
        int lane = __builtin_ctz(keep);
        struct glint_hit h;
        keep &= keep - 1u;
        if (blk->object[lane] < 0) continue;
        glint_hit_clear(&h);
        glint_cone_nearest(blk->cone[lane], blk->object[lane], o, d, t_min, t_max, &h);
        glint_hit_merge(best, &h);
        if (any && best->object >= 0) return true;
    }
    return best->object >= 0;
}

#endif
