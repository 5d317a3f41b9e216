/* glint geometry: traversing the bounding volume hierarchy (see bvh.h). */
#include "geom/bvh.h"

#include <math.h>

/* The slab test's t range is widened by this fraction of |t| and of the ray
 * origin's magnitude: the slab subtraction (box - o) and the product with 1/d
 * each round by half an ulp, and the sphere routine rounds o - c; 1e-9 covers
 * those few ulps with the same generous margin as the boxes. A wider range only
 * costs an extra box visit, never a different hit. */
#define GLINT_BVH_T_SLACK_REL 1e-9

/* One ray as the traversal uses it. */
struct bvh_ray {
    glint_vec3 o, d;
    double org[3], dir[3], inv[3];
    double slack_o, t_min, t_max;
};

static void ray_init(struct bvh_ray *r, glint_vec3 o, glint_vec3 d, double t_min, double t_max)
{
    int a;
    r->o = o;
    r->d = d;
    r->org[0] = o.x, r->org[1] = o.y, r->org[2] = o.z;
    r->dir[0] = d.x, r->dir[1] = d.y, r->dir[2] = d.z;
    for (a = 0; a < 3; a++) r->inv[a] = 1.0 / r->dir[a];
    r->slack_o = GLINT_BVH_T_SLACK_REL * glint_vec3_max_abs(o);
    r->t_min = t_min;
    r->t_max = t_max;
}

/* Whether the ray's interval (t_min, limit] meets the node's box, widened by
 * the rounding slack; a box whose entry equals limit is kept (a lower index
 * could tie there). A direction component of 0 constrains by position alone (no
 * 0 * inf = NaN when the origin lies on a slab plane); a NaN ray fails every
 * comparison and meets no box, as it meets no shape. */
static inline bool box_hit(const struct glint_bvh_node *node, const struct bvh_ray *r,
                           double limit)
{
    double t_near = -INFINITY, t_far = INFINITY;
    int a;
    for (a = 0; a < 3; a++) {
        double lo = (double)node->lo[a], hi = (double)node->hi[a], t1, t2;
        if (r->dir[a] == 0.0) {
            if (r->org[a] < lo || r->org[a] > hi) return false;
            continue;
        }
        t1 = (lo - r->org[a]) * r->inv[a];
        t2 = (hi - r->org[a]) * r->inv[a];
        if (t1 > t2) {
            double tmp = t1;
            t1 = t2;
            t2 = tmp;
        }
        if (t1 > t_near) t_near = t1;
        if (t2 < t_far) t_far = t2;
    }
    t_near -= GLINT_BVH_T_SLACK_REL * fabs(t_near) + r->slack_o;
    t_far += GLINT_BVH_T_SLACK_REL * fabs(t_far) + r->slack_o;
    return t_near <= t_far && t_near <= limit && t_far >= r->t_min;
}

/* The candidates of one leaf, offered to best. */
static void leaf_nearest(const struct glint_bvh *bvh, const struct glint_bvh_node *node,
                         const struct bvh_ray *r, struct glint_hit *best)
{
    int k;
    if (node->child >= 0)
        glint_shape_set_block_nearest(&bvh->set, &bvh->set.blocks[node->child], r->o, r->d,
                                      r->t_min, r->t_max, best);
    for (k = node->first; k < node->first + node->count; k++) {
        struct glint_hit h;
        glint_hit_clear(&h);
        glint_shape_nearest(&bvh->others[k].shape, bvh->others[k].object, r->o, r->d, r->t_min,
                            r->t_max, &h);
        glint_hit_merge(best, &h);
    }
}

static bool leaf_occluded(const struct glint_bvh *bvh, const struct glint_bvh_node *node,
                          const struct bvh_ray *r)
{
    struct glint_hit h;
    glint_hit_clear(&h);
    if (node->child >= 0 &&
        glint_shape_set_block_occluded(&bvh->set, &bvh->set.blocks[node->child], r->o, r->d,
                                       r->t_min, r->t_max))
        return true;
    if (node->count > 0) leaf_nearest(bvh, node, r, &h);
    return h.object >= 0;
}

/* Pushes an inner node's children, the near one last (visited first). Returns
 * false when the stack is full, which a tree of bounded depth never reaches
 * (bvh.h); the callers then test every leaf, which is still exact. */
static bool push_children(const struct glint_bvh *bvh, const struct glint_bvh_node *node,
                          const struct bvh_ray *r, int *stack, int *sp)
{
    int left = (int)(node - bvh->nodes) + 1, right = node->child;
    if (*sp + 2 > GLINT_BVH_STACK_MAX) return false;
    if (r->dir[node->axis] < 0.0) {
        stack[(*sp)++] = left;
        stack[(*sp)++] = right;
    } else {
        stack[(*sp)++] = right;
        stack[(*sp)++] = left;
    }
    return true;
}

static void every_leaf(const struct glint_bvh *bvh, const struct bvh_ray *r,
                       struct glint_hit *best)
{
    int k;
    for (k = 0; k < bvh->node_count; k++)
        if (bvh->nodes[k].count >= 0) leaf_nearest(bvh, &bvh->nodes[k], r, best);
}

bool glint_bvh_nearest(const struct glint_bvh *bvh, glint_vec3 o, glint_vec3 d, double t_min,
                       double t_max, struct glint_hit *best)
{
    int stack[GLINT_BVH_STACK_MAX], sp = 0;
    struct bvh_ray r;
    glint_hit_clear(best);
    glint_shape_set_planes_nearest(&bvh->set, o, d, t_min, t_max, best);
    if (bvh->node_count == 0) return best->object >= 0;
    ray_init(&r, o, d, t_min, t_max);
    stack[sp++] = 0;
    while (sp > 0) {
        const struct glint_bvh_node *node = &bvh->nodes[stack[--sp]];
        if (!box_hit(node, &r, best->t < t_max ? best->t : t_max)) continue;
        if (node->count >= 0) {
            leaf_nearest(bvh, node, &r, best);
        } else if (!push_children(bvh, node, &r, stack, &sp)) {
            every_leaf(bvh, &r, best);
            break;
        }
    }
    return best->object >= 0;
}

bool glint_bvh_occluded(const struct glint_bvh *bvh, glint_vec3 o, glint_vec3 d, double t_min,
                        double t_max)
{
    int stack[GLINT_BVH_STACK_MAX], sp = 0;
    struct bvh_ray r;
    struct glint_hit h;
    if (glint_shape_set_planes_occluded(&bvh->set, o, d, t_min, t_max)) return true;
    if (bvh->node_count == 0) return false;
    ray_init(&r, o, d, t_min, t_max);
    stack[sp++] = 0;
    while (sp > 0) {
        const struct glint_bvh_node *node = &bvh->nodes[stack[--sp]];
        if (!box_hit(node, &r, t_max)) continue;
        if (node->count >= 0) {
            if (leaf_occluded(bvh, node, &r)) return true;
        } else if (!push_children(bvh, node, &r, stack, &sp)) {
            glint_hit_clear(&h);
            every_leaf(bvh, &r, &h);
            return h.object >= 0;
        }
    }
    return false;
}
