/* glint geometry: traversing the bounding volume hierarchy (see bvh.h). */
#include "geom/bvh.h"

#include <math.h>
#include <stdint.h>

#if defined(__AVX__)
#include <immintrin.h>
#endif

/* The slab test's t range is widened by this fraction of |t| and of the ray
 * origin's magnitude: the slab subtraction (box - o) and the product with 1/d
 * each round by half an ulp, and the sphere routine rounds o - c; 1e-9 covers
 * those few ulps with the same generous margin as the boxes. A wider range only
 * costs an extra box visit, never a different hit. */
#define GLINT_BVH_T_SLACK_REL 1e-9

_Static_assert(GLINT_BVH_WIDTH == GLINT_SET_LANES, "a node's boxes are tested in the lanes of a ball block");

/* One ray as the traversal uses it: per axis the origin and 1/d broadcast over
 * the lanes, and the box sides met first and last (near[a] is the lower bound
 * box[a] where d > 0, the upper one box[3 + a] where d < 0). A zero component
 * is tested by position alone (no 0 * inf = NaN when the origin lies on a slab
 * plane), on the slower path of rays with one. */
struct bvh_ray {
    glint_vec3 o, d;
    struct glint_tri_ray tri; /* the ray's half of the triangle test, once tri_ready */
    bool tri_ready;
    glint_lanes org[3], inv[3];
    int near[3], far[3];
    bool zero[3];
    double slack_o, t_min, t_max;
};

/* The ray's vectors by address: passed by value (24 bytes each, in memory)
 * the caller copied them once more on every query. */
static void ray_init(struct bvh_ray *r, const glint_vec3 *o, const glint_vec3 *d, double t_min,
                     double t_max)
{
    double org[3] = {o->x, o->y, o->z}, dir[3] = {d->x, d->y, d->z};
    int a;
    r->o = *o;
    r->d = *d;
    for (a = 0; a < 3; a++) {
        glint_lanes zero = {0.0, 0.0, 0.0, 0.0};
        r->org[a] = zero + org[a];
        r->inv[a] = zero + 1.0 / dir[a];
        r->zero[a] = dir[a] == 0.0;
        r->near[a] = dir[a] < 0.0 ? 3 + a : a;
        r->far[a] = dir[a] < 0.0 ? a : 3 + a;
    }
    r->slack_o = GLINT_BVH_T_SLACK_REL * glint_vec3_max_abs(*o);
    r->tri_ready = false; /* made at the first triangle leaf (tri_ray) */
    r->t_min = t_min;
    r->t_max = t_max;
}

/* The ray's half of the triangle test (three divisions), made once, at the
 * first triangle leaf the ray visits. */
static GLINT_ALWAYS_INLINE const struct glint_tri_ray *tri_ray(struct bvh_ray *r)
{
    if (!r->tri_ready) {
        r->tri = glint_tri_ray_make(r->o, r->d);
        r->tri_ready = true;
    }
    return &r->tri;
}

/* Lane-wise (x > acc ? x : acc) and (x < acc ? x : acc): a NaN x keeps acc.
 * These are exactly AVX's max and min (which return the second operand when
 * either is NaN), and the float-to-double widening of a node's box one
 * instruction; GCC's generic forms take several. */
#if defined(__AVX__)
static inline glint_lanes lanes_max_keep(glint_lanes x, glint_lanes acc)
{
    return (glint_lanes)_mm256_max_pd((__m256d)x, (__m256d)acc);
}

static inline glint_lanes lanes_min_keep(glint_lanes x, glint_lanes acc)
{
    return (glint_lanes)_mm256_min_pd((__m256d)x, (__m256d)acc);
}

static inline glint_lanes lanes_of_floats(glint_bvh_flanes f)
{
    return (glint_lanes)_mm256_cvtps_pd((__m128)f);
}
#else
static inline glint_lanes lanes_pick(glint_lane_mask m, glint_lanes a, glint_lanes b)
{
    return (glint_lanes)((m & (glint_lane_mask)a) | (~m & (glint_lane_mask)b));
}

static inline glint_lanes lanes_max_keep(glint_lanes x, glint_lanes acc)
{
    return lanes_pick(x > acc, x, acc);
}

static inline glint_lanes lanes_min_keep(glint_lanes x, glint_lanes acc)
{
    return lanes_pick(x < acc, x, acc);
}

static inline glint_lanes lanes_of_floats(glint_bvh_flanes f)
{
    return __builtin_convertvector(f, glint_lanes);
}
#endif

/* Bit k set for each lane k of m that is all ones. */
static inline int lanes_bits(glint_lane_mask m)
{
#if defined(__AVX__)
    return _mm256_movemask_pd((__m256d)m);
#else
    int k, bits = 0;
    for (k = 0; k < GLINT_BVH_WIDTH; k++) bits |= (m[k] != 0) << k;
    return bits;
#endif
}

/* The slab of axis a for each lane: entry and exit t folded into near and far
 * (a NaN distance constrains nothing: the comparison keeps the running value),
 * or for a zero direction component the lanes the origin lies outside of. */
static inline void slab(const struct glint_bvh_node *node, const struct bvh_ray *r, int a,
                        glint_lanes *near, glint_lanes *far, glint_lane_mask *out)
{
    glint_lanes n = lanes_of_floats(node->box[r->near[a]]);
    glint_lanes f = lanes_of_floats(node->box[r->far[a]]);
    if (r->zero[a]) {
        *out |= (r->org[a] < n) | (r->org[a] > f);
        return;
    }
    n = (n - r->org[a]) * r->inv[a];
    f = (f - r->org[a]) * r->inv[a];
    *near = lanes_max_keep(n, *near);
    *far = lanes_min_keep(f, *far);
}

/* Which of the node's children's boxes the ray's interval (t_min, limit] meets,
 * widened by the rounding slack, as bits; each lane's entry t in t_near. A box
 * whose entry equals limit is kept (a lower index could tie there). A NaN ray
 * may meet a box, but no shape. */
static inline int node_hits(const struct glint_bvh_node *node, const struct bvh_ray *r,
                            double limit, glint_lanes *t_near)
{
    glint_lanes none = {0.0, 0.0, 0.0, 0.0};
    glint_lanes near = none - INFINITY, far = none + INFINITY;
    glint_lane_mask out = {0, 0, 0, 0}, hit;
    slab(node, r, 0, &near, &far, &out);
    slab(node, r, 1, &near, &far, &out);
    slab(node, r, 2, &near, &far, &out);
    near -= GLINT_BVH_T_SLACK_REL * glint_lanes_abs(near) + r->slack_o;
    far += GLINT_BVH_T_SLACK_REL * glint_lanes_abs(far) + r->slack_o;
    hit = ~out & (near <= far) & (near <= limit) & (far >= r->t_min);
    *t_near = near;
    return lanes_bits(hit) & ((1 << node->count) - 1);
}

/* The candidates of leaf `index` with the given flags, offered to best.
 * Always inlined: as a call from the traversal loop (the vector registers
 * cleared and reloaded around it) it cost teapot-6 2 % more instructions and
 * balls-4 2 % (callgrind, 83.8 M and 123.5 M against 82.1 M and 121.1 M). */
static GLINT_ALWAYS_INLINE void leaf_nearest(const struct glint_bvh *bvh, int index, int flags,
                                             struct bvh_ray *r, struct glint_hit *best)
{
    const struct glint_bvh_leaf *leaf = &bvh->leaves[index];
    int k;
    if (flags & GLINT_BVH_LEAF_BALLS)
        glint_shape_set_block_nearest(&bvh->set, &bvh->set.blocks[index], r->o, r->d, r->t_min,
                                      r->t_max, best);
    if (flags & GLINT_BVH_LEAF_TRIS)
        (void)glint_tri_block_visit(&bvh->tris[leaf->tris], tri_ray(r), r->t_min, r->t_max, false,
                                    best);
    /* one test for both kinds a mesh or ball leaf lacks */
    if (!(flags & (GLINT_BVH_LEAF_CONES | GLINT_BVH_LEAF_OTHERS))) return;
    if (flags & GLINT_BVH_LEAF_CONES)
        (void)glint_cone_block_visit(&bvh->cones[leaf->cones], r->o, r->d, r->t_min, r->t_max,
                                     false, best);
    if (!(flags & GLINT_BVH_LEAF_OTHERS)) return;
    for (k = leaf->first; k < leaf->first + leaf->count; k++) {
        struct glint_hit h;
        glint_hit_clear(&h);
        glint_shape_nearest(&bvh->others[k].shape, bvh->others[k].object, r->o, r->d, r->t_min,
                            r->t_max, &h);
        glint_hit_merge(best, &h);
    }
}

/* The object of a candidate of leaf `code` in the ray's interval (the first
 * one found), -1 if none. */
static int leaf_occluder(const struct glint_bvh *bvh, int code, struct bvh_ray *r)
{
    int index = GLINT_BVH_LEAF_INDEX(code), flags = GLINT_BVH_LEAF_FLAGS(code);
    struct glint_hit h;
    glint_hit_clear(&h);
    if ((flags & GLINT_BVH_LEAF_BALLS) &&
        glint_shape_set_block_visit(&bvh->set, &bvh->set.blocks[index], r->o, r->d, r->t_min,
                                    r->t_max, true, &h))
        return h.object;
    if ((flags & GLINT_BVH_LEAF_TRIS) &&
        glint_tri_block_visit(&bvh->tris[bvh->leaves[index].tris], tri_ray(r), r->t_min, r->t_max,
                              true, &h))
        return h.object;
    if ((flags & GLINT_BVH_LEAF_CONES) &&
        glint_cone_block_visit(&bvh->cones[bvh->leaves[index].cones], r->o, r->d, r->t_min,
                               r->t_max, true, &h))
        return h.object;
    if (!(flags & GLINT_BVH_LEAF_OTHERS)) return -1;
    leaf_nearest(bvh, index, GLINT_BVH_LEAF_OTHERS, r, &h);
    return h.object;
}

/* A child waiting on the traversal stack, with the entry t of its box. */
struct bvh_entry {
    int code;
    double t;
};

/* Asks for the memory of a child while its siblings are visited: at 10^6
 * objects the tree is ~100 MB and most visits would wait on a cache miss. */
static GLINT_ALWAYS_INLINE void prefetch_child(const struct glint_bvh *bvh, int code)
{
    if (code >= 0) {
        __builtin_prefetch(&bvh->nodes[code]);
        __builtin_prefetch((const char *)&bvh->nodes[code] + 64);
    } else if (GLINT_BVH_LEAF_FLAGS(code) & GLINT_BVH_LEAF_BALLS) {
        const char *blk = (const char *)&bvh->set.blocks[GLINT_BVH_LEAF_INDEX(code)];
        __builtin_prefetch(blk);
        __builtin_prefetch(blk + 64);
        __builtin_prefetch(blk + 128);
    }
}

/* The children of `bits` (at least one), nearest first when `sorted`: the
 * first is returned and the others pushed so that the nearer pop first. Returns
 * false when the stack would overflow, which a tree of bounded depth never does
 * (bvh.h); the callers then test every leaf, still exact. */
static inline bool descend(const struct glint_bvh *bvh, const struct glint_bvh_node *node,
                           int bits, const glint_lanes *t_near, bool sorted,
                           struct bvh_entry *stack, int *sp, struct bvh_entry *next)
{
    /* sorted in place on top of the stack: no copy (GCC made the copy of a
     * local array a `rep movsq`, microcoded, on every visit) */
    struct bvh_entry *e = stack + *sp;
    int n = 0, j;
    if (*sp + __builtin_popcount((unsigned)bits) > GLINT_BVH_STACK_MAX) return false;
    while (bits) {
        int k = __builtin_ctz((unsigned)bits);
        bits &= bits - 1;
        /* insertion sort, farthest first */
        for (j = n++; sorted && j > 0 && e[j - 1].t < (*t_near)[k]; j--) e[j] = e[j - 1];
        e[j].code = node->child[k];
        e[j].t = (*t_near)[k];
        prefetch_child(bvh, e[j].code);
    }
    *sp += n - 1;
    *next = e[n - 1];
    return true;
}

static void every_leaf(const struct glint_bvh *bvh, struct bvh_ray *r,
                       struct glint_hit *best)
{
    int k;
    for (k = 0; k < bvh->leaf_count; k++)
        leaf_nearest(bvh, k,
                     (bvh->leaves[k].balls > 0 ? GLINT_BVH_LEAF_BALLS : 0) |
                         (bvh->leaves[k].count > 0 ? GLINT_BVH_LEAF_OTHERS : 0) |
                         (bvh->leaves[k].tris >= 0 ? GLINT_BVH_LEAF_TRIS : 0) |
                         (bvh->leaves[k].cones >= 0 ? GLINT_BVH_LEAF_CONES : 0),
                     r, best);
}

/* The next entry to visit: the top of the stack whose box is not beyond
 * limit (those beyond it lie behind the nearest hit found since they were
 * pushed). False when none is left. */
static inline bool pop_within(struct bvh_entry *stack, int *sp, double limit,
                              struct bvh_entry *next)
{
    while (*sp > 0) {
        *next = stack[--*sp];
        if (next->t <= limit) return true;
    }
    return false;
}

bool glint_bvh_nearest(const struct glint_bvh *bvh, glint_vec3 o, glint_vec3 d, double t_min,
                       double t_max, struct glint_hit *best)
{
    struct bvh_entry stack[GLINT_BVH_STACK_MAX], e;
    struct bvh_ray r;
    int sp = 0;
    glint_hit_clear(best);
    glint_shape_set_planes_nearest(&bvh->set, o, d, t_min, t_max, best);
    if (bvh->leaf_count == 0) return best->object >= 0;
    ray_init(&r, &o, &d, t_min, t_max);
    e.code = bvh->root;
    e.t = -INFINITY;
    for (;;) { /* visit e, then descend into a child or pop the next entry */
        double limit = best->t < t_max ? best->t : t_max;
        glint_lanes t_near;
        int bits;
        if (e.code < 0) {
            leaf_nearest(bvh, GLINT_BVH_LEAF_INDEX(e.code), GLINT_BVH_LEAF_FLAGS(e.code), &r, best);
            limit = best->t < t_max ? best->t : t_max;
        } else if ((bits = node_hits(&bvh->nodes[e.code], &r, limit, &t_near)) != 0) {
            if (descend(bvh, &bvh->nodes[e.code], bits, &t_near, true, stack, &sp, &e)) continue;
            every_leaf(bvh, &r, best);
            break;
        }
        if (!pop_within(stack, &sp, limit, &e)) break;
    }
    return best->object >= 0;
}

/* The object of a plane with a candidate in (t_min, t_max), -1 if none. */
static int plane_occluder(const struct glint_shape_set *set, glint_vec3 o, glint_vec3 d,
                          double t_min, double t_max)
{
    int k;
    for (k = 0; k < set->plane_count; k++) {
        const struct glint_set_plane *e = &set->planes[k];
        double t;
        if (glint_plane_intersect(e->s.normal, e->s.offset, o, d, &t) && t > t_min && t < t_max)
            return e->object;
    }
    return -1;
}

int glint_bvh_occluder(const struct glint_bvh *bvh, glint_vec3 o, glint_vec3 d, double t_min,
                       double t_max)
{
    struct bvh_entry stack[GLINT_BVH_STACK_MAX], e;
    struct bvh_ray r;
    struct glint_hit h;
    int sp = 0, object = plane_occluder(&bvh->set, o, d, t_min, t_max);
    if (object >= 0 || bvh->leaf_count == 0) return object;
    ray_init(&r, &o, &d, t_min, t_max);
    e.code = bvh->root;
    e.t = -INFINITY;
    for (;;) {
        glint_lanes t_near;
        int bits;
        if (e.code < 0) {
            if ((object = leaf_occluder(bvh, e.code, &r)) >= 0) return object;
        } else if ((bits = node_hits(&bvh->nodes[e.code], &r, t_max, &t_near)) != 0) {
            if (descend(bvh, &bvh->nodes[e.code], bits, &t_near, false, stack, &sp, &e)) continue;
            glint_hit_clear(&h);
            every_leaf(bvh, &r, &h);
            return h.object;
        }
        if (!pop_within(stack, &sp, t_max, &e)) return -1;
    }
}

bool glint_bvh_occluded(const struct glint_bvh *bvh, glint_vec3 o, glint_vec3 d, double t_min,
                        double t_max)
{
    return glint_bvh_occluder(bvh, o, d, t_min, t_max) >= 0;
}
