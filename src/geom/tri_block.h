/* glint geometry: four triangles tested at once.
 *
 * The bounding hierarchy keeps the triangles of a leaf in one block, laid out
 * as structure of arrays: coordinate a of vertex v of the triangle in lane k
 * is p[v][a][k], copied from the mesh, so a test reads one block and no
 * vertex index. The watertight test (geom/triangle.h) splits in two halves:
 * the ray's (axis permutation, shear), computed once per ray
 * (glint_tri_ray_make), and the triangle's. The block computes the triangle's
 * frame (translate, permute, shear) and its three edge functions in vector
 * lanes, each lane the very operations of the scalar path in the same order
 * (a - b, a * b, a + b are IEEE operations lane by lane; the edge functions'
 * fma is one correctly rounded operation either way; the build keeps
 * -ffp-contract=off), and hands the lanes whose edge functions do not differ
 * in sign to glint_triangle_finish, the scalar path's own second half. So a
 * block finds the candidates of the four scalar tests, bit for bit; ties are
 * resolved by glint_shape_set_consider (t, then object index), as for any
 * shapes visited out of index order.
 *
 * Unused lanes hold a triangle of three zero vertices (every edge function is
 * exactly zero or NaN, so it never hits) and object -1, which is skipped. */
#ifndef GLINT_TRI_BLOCK_H
#define GLINT_TRI_BLOCK_H

#include <math.h>
#include <stdbool.h>
#if defined(__AVX__)
#include <immintrin.h>
#endif

#include "geom/hit.h"
#include "geom/shape_set.h"
#include "geom/triangle.h"
#include "util/vec3.h"

/* p[vertex][axis]: the lanes of one coordinate of one vertex of the four
 * triangles; object[k] the index of triangle k, -1 in an unused lane. Padded
 * to 320 bytes, five cache lines, so blocks in an aligned array never
 * straddle one more line than they fill. */
struct glint_tri_block {
    glint_lanes p[3][3];
    int object[GLINT_SET_LANES];
    int pad_[4];
};

_Static_assert(sizeof(struct glint_tri_block) == 320, "a triangle block fills five cache lines");

/* An empty block: every lane unused. */
void glint_tri_block_clear(struct glint_tri_block *blk);

/* Puts triangle t (object index `object`) into lane `lane`. */
void glint_tri_block_put(struct glint_tri_block *blk, int lane, const struct glint_triangle *t,
                         int object);

/* Lane-wise fma(a, b, c): one rounding per lane, as the scalar fma. */
static inline glint_lanes glint_lanes_fma(glint_lanes a, glint_lanes b, glint_lanes c)
{
#if defined(__AVX__) && defined(__FMA__)
    return (glint_lanes)_mm256_fmadd_pd((__m256d)a, (__m256d)b, (__m256d)c);
#else
    glint_lanes r;
    int k;
    for (k = 0; k < GLINT_SET_LANES; k++) r[k] = fma(a[k], b[k], c[k]);
    return r;
#endif
}

/* glint_triangle_dop lane by lane: a b - c d, the rounding of c d recovered. */
static inline glint_lanes glint_lanes_dop(glint_lanes a, glint_lanes b, glint_lanes c,
                                          glint_lanes d)
{
    glint_lanes cd = c * d;
    glint_lanes dop = glint_lanes_fma(a, b, -cd);
    glint_lanes err = glint_lanes_fma(-c, d, cd);
    return dop + err;
}

/* The frames of the four triangles (struct glint_tri_frame, by lane). */
struct glint_tri_lanes {
    glint_lanes x[3], y[3], z[3], e[3];
};

/* Computes the lanes' frames into *g and returns the lanes whose edge
 * functions are not of both signs (zeros and NaN kept: the finish decides). */
static inline unsigned glint_tri_block_keep(const struct glint_tri_block *blk,
                                            const struct glint_tri_ray *r,
                                            struct glint_tri_lanes *g)
{
    glint_lane_mask neg, pos;
    int v;
    /* translate, permute (z along the largest |d|), shear so d is +z */
    for (v = 0; v < 3; v++) {
        g->z[v] = blk->p[v][r->kz] - r->o[r->kz];
        g->x[v] = (blk->p[v][r->kx] - r->o[r->kx]) + r->sx * g->z[v];
        g->y[v] = (blk->p[v][r->ky] - r->o[r->ky]) + r->sy * g->z[v];
    }
    /* the edge functions e_i = x_j y_k - y_j x_k */
    g->e[0] = glint_lanes_dop(g->x[1], g->y[2], g->y[1], g->x[2]);
    g->e[1] = glint_lanes_dop(g->x[2], g->y[0], g->y[2], g->x[0]);
    g->e[2] = glint_lanes_dop(g->x[0], g->y[1], g->y[0], g->x[1]);
    neg = (g->e[0] < 0.0) | (g->e[1] < 0.0) | (g->e[2] < 0.0);
    pos = (g->e[0] > 0.0) | (g->e[1] > 0.0) | (g->e[2] > 0.0);
    return glint_lane_bits(~(neg & pos));
}

static inline void glint_tri_lane(const struct glint_tri_lanes *g, int lane,
                                  struct glint_tri_frame *f)
{
    int v;
    for (v = 0; v < 3; v++) {
        f->x[v] = g->x[v][lane];
        f->y[v] = g->y[v][lane];
        f->z[v] = g->z[v][lane];
        f->e[v] = g->e[v][lane];
    }
}

/* Offers the candidates of the block's triangles to best (any order: ties
 * go to the lower object index); with `any`, stops at the first one accepted
 * (an occlusion query on a cleared best). Returns whether best holds a hit.
 * Always inlined: as a call from the hierarchy's leaf visit it cost teapot-6
 * 3 % more instructions (callgrind, 86.3 M against 83.8 M). */
static GLINT_ALWAYS_INLINE bool glint_tri_block_visit(const struct glint_tri_block *blk,
                                                      const struct glint_tri_ray *r,
                                                      double t_min, double t_max, bool any,
                                                      struct glint_hit *best)
{
    struct glint_tri_lanes g;
    unsigned keep;
    if (!r->ok) return best->object >= 0; /* a zero or NaN direction hits nothing */
    keep = glint_tri_block_keep(blk, r, &g);
    while (keep != 0u) {
        int lane = __builtin_ctz(keep);
        struct glint_tri_frame f;
        double t, b[3];
        keep &= keep - 1u;
        if (blk->object[lane] < 0) continue;
        glint_tri_lane(&g, lane, &f);
        if (!glint_triangle_finish(&f, r->sz, &t, b)) continue;
        glint_shape_set_consider(best, t, t_min, t_max, blk->object[lane], 0);
        if (any && best->object >= 0) return true;
    }
    return best->object >= 0;
}

#endif
