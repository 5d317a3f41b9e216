/* glint geometry: bounding volume hierarchy (see bvh.h for the contract). */
#include "geom/bvh.h"

#include <math.h>
#include <stdlib.h>
#include <string.h>


/* Boxes are grown by this fraction of the object's coordinate magnitude
 * (max |centre component| + radius). A hit that glint_sphere_intersect reports
 * lies within a few ulps (~1e-15 relative) of that magnitude from the true
 * sphere, including near-tangent rays whose computed distance to the centre
 * rounds down to the radius; 1e-9 is a million times that, so no reported hit
 * can fall outside its box, and it enlarges boxes by a negligible amount. */
#define GLINT_BVH_PAD_REL 1e-9

/* The slab test's t range is widened by this fraction of |t| and of the ray
 * origin's magnitude: the slab subtraction (box - o) and the product with 1/d
 * each round by half an ulp, and the sphere routine rounds o - c; 1e-9 covers
 * those few ulps with the same generous margin as the boxes. A wider range only
 * costs an extra box visit, never a different hit. */
#define GLINT_BVH_T_SLACK_REL 1e-9


/* ---- one shape -------------------------------------------------------------- */

/* Shape k's own nearest hit, merged into best by (t, object index): the tree
 * visits objects out of index order (geom/hit.h, glint_hit_merge). */
static inline void shape_hit(const struct glint_shape *shapes, int k, glint_vec3 o, glint_vec3 d,
                             double t_min, double t_max, struct glint_hit *best)
{
    struct glint_hit h;
    glint_hit_clear(&h);
    glint_shape_nearest(&shapes[k], k, o, d, t_min, t_max, &h);
    glint_hit_merge(best, &h);
}

/* ---- build ------------------------------------------------------------------- */

struct build_item {
    double centre[3];
    double lo[3], hi[3];
    double key;  /* centre on the axis being split, set before each sort */
    int object;
};

struct build_ctx {
    struct build_item *items;
    struct glint_bvh *bvh;
};

static double axis_of(glint_vec3 v, int axis)
{
    return axis == 0 ? v.x : axis == 1 ? v.y : v.z;
}

/* Order by the key (the centre on the split axis), then by object index: a
 * total order, so the tree (and the traversal order) is the same on every run.
 * The key lives in the items, so the comparison needs no context. */
static int compare_items(const void *pa, const void *pb)
{
    const struct build_item *a = pa, *b = pb;
    if (a->key < b->key) return -1;
    if (a->key > b->key) return 1;
    return (a->object > b->object) - (a->object < b->object);
}

/* Box of items [begin, end) into node, and the extent of their centres. */
static void node_box(const struct build_ctx *bc, int begin, int end, struct glint_bvh_node *node,
                     double clo[3], double chi[3])
{
    int a, k;
    for (a = 0; a < 3; a++) {
        node->lo[a] = clo[a] = INFINITY;
        node->hi[a] = chi[a] = -INFINITY;
    }
    for (k = begin; k < end; k++) {
        const struct build_item *it = &bc->items[k];
        for (a = 0; a < 3; a++) {
            if (it->lo[a] < node->lo[a]) node->lo[a] = it->lo[a];
            if (it->hi[a] > node->hi[a]) node->hi[a] = it->hi[a];
            if (it->centre[a] < clo[a]) clo[a] = it->centre[a];
            if (it->centre[a] > chi[a]) chi[a] = it->centre[a];
        }
    }
}

static int build_node(struct build_ctx *bc, int begin, int end)
{
    struct glint_bvh *bvh = bc->bvh;
    int index = bvh->node_count++;
    struct glint_bvh_node *node = &bvh->nodes[index];
    double clo[3], chi[3];
    int a, k, axis = 0, mid = begin + (end - begin) / 2, right;
    node_box(bc, begin, end, node, clo, chi);
    node->axis = 0;
    if (end - begin <= GLINT_BVH_LEAF_MAX) {
        node->first = bvh->prim_count;
        node->count = end - begin;
        for (k = begin; k < end; k++) bvh->prims[bvh->prim_count++] = bc->items[k].object;
        return index;
    }
    /* split at the median of the widest centre extent */
    for (a = 1; a < 3; a++)
        if (chi[a] - clo[a] > chi[axis] - clo[axis]) axis = a;
    for (k = begin; k < end; k++) bc->items[k].key = bc->items[k].centre[axis];
    qsort(&bc->items[begin], (size_t)(end - begin), sizeof bc->items[0], compare_items);
    node->axis = axis;
    node->count = 0;
    (void)build_node(bc, begin, mid);          /* left child: index + 1 */
    right = build_node(bc, mid, end);
    bvh->nodes[index].first = right;           /* nodes did not move: preallocated */
    return index;
}

/* The item of one bounded shape: its box grown by the padding (see above). */
static void make_item(struct build_item *it, const struct glint_bounds *b, int object)
{
    double pad = GLINT_BVH_PAD_REL * b->magnitude;
    int a;
    it->object = object;
    it->key = 0.0;
    for (a = 0; a < 3; a++) {
        it->centre[a] = axis_of(b->centroid, a);
        it->lo[a] = axis_of(b->lo, a) - pad;
        it->hi[a] = axis_of(b->hi, a) + pad;
    }
}

glint_status glint_bvh_build(struct glint_bvh *bvh, const struct glint_shape *shapes,
                             size_t stride, int count, struct glint_error *err)
{
    struct build_ctx bc;
    struct glint_bounds b;
    int k, p = 0, f = 0;
    memset(bvh, 0, sizeof *bvh);
    bvh->object_count = count;
    bvh->shapes = malloc((size_t)(count + 1) * sizeof *bvh->shapes);
    bvh->planes = malloc((size_t)(count + 1) * sizeof *bvh->planes);
    bvh->prims = malloc((size_t)(count + 1) * sizeof *bvh->prims);
    /* a tree with leaves of >= 1 object has fewer than 2 n nodes */
    bvh->nodes = malloc((size_t)(2 * count + 1) * sizeof *bvh->nodes);
    bc.items = malloc((size_t)(count + 1) * sizeof *bc.items);
    bc.bvh = bvh;
    if (!bvh->shapes || !bvh->planes || !bvh->prims || !bvh->nodes || !bc.items) {
        free(bc.items);
        glint_bvh_destroy(bvh);
        return glint_error_set(err, GLINT_ENOMEM,
                               "Not enough memory for the bounding hierarchy of %d objects.",
                               count);
    }
    for (k = 0; k < count; k++) {
        bvh->shapes[k] = *(const struct glint_shape *)((const char *)shapes + (size_t)k * stride);
        if (glint_shape_bounds(&bvh->shapes[k], &b))
            make_item(&bc.items[f++], &b, k);
        else
            bvh->planes[p++] = k;
    }
    bvh->plane_count = p;
    if (f > 0) (void)build_node(&bc, 0, f);
    free(bc.items);
    return GLINT_OK;
}

void glint_bvh_destroy(struct glint_bvh *bvh)
{
    if (bvh == NULL) return;
    free(bvh->shapes);
    free(bvh->nodes);
    free(bvh->prims);
    free(bvh->planes);
    memset(bvh, 0, sizeof *bvh);
}

/* ---- traversal --------------------------------------------------------------- */

bool glint_bvh_nearest(const struct glint_bvh *bvh, glint_vec3 o, glint_vec3 d, double t_min,
                       double t_max, struct glint_hit *best)
{
    const struct glint_shape *shapes = bvh->shapes;
    const double org[3] = {o.x, o.y, o.z}, dir[3] = {d.x, d.y, d.z};
    double inv[3];
    int stack[GLINT_BVH_STACK_MAX];
    int sp = 0, k, a;
    double slack_o = GLINT_BVH_T_SLACK_REL * glint_vec3_max_abs(o);

    glint_hit_clear(best);
    for (k = 0; k < bvh->plane_count; k++)
        shape_hit(shapes, bvh->planes[k], o, d, t_min, t_max, best);
    if (bvh->node_count == 0) return best->object >= 0;
    for (a = 0; a < 3; a++) inv[a] = 1.0 / dir[a];

    stack[sp++] = 0;
    while (sp > 0) {
        const struct glint_bvh_node *node = &bvh->nodes[stack[--sp]];
        double t_near = -INFINITY, t_far = INFINITY, limit;
        bool miss = false;
        /* slab test; a direction component of 0 constrains by position alone (no
         * 0 * inf = NaN when the origin lies on a slab plane) */
        for (a = 0; a < 3 && !miss; a++) {
            if (dir[a] == 0.0) {
                if (org[a] < node->lo[a] || org[a] > node->hi[a]) miss = true;
                continue;
            }
            {
                double t1 = (node->lo[a] - org[a]) * inv[a];
                double t2 = (node->hi[a] - org[a]) * inv[a];
                if (t1 > t2) {
                    double tmp = t1;
                    t1 = t2;
                    t2 = tmp;
                }
                if (t1 > t_near) t_near = t1;
                if (t2 < t_far) t_far = t2;
            }
        }
        if (miss) continue;
        /* widen by the rounding slack; keep boxes whose entry equals the best t, a
         * lower index could tie there */
        t_near -= GLINT_BVH_T_SLACK_REL * fabs(t_near) + slack_o;
        t_far += GLINT_BVH_T_SLACK_REL * fabs(t_far) + slack_o;
        limit = best->t < t_max ? best->t : t_max;
        /* NaN (a NaN ray) fails every comparison below and is skipped: the loop
         * finds no hit for such a ray either */
        if (!(t_near <= t_far) || !(t_near <= limit) || !(t_far >= t_min)) continue;
        if (node->count > 0) {
            for (k = node->first; k < node->first + node->count; k++)
                shape_hit(shapes, bvh->prims[k], o, d, t_min, t_max, best);
            continue;
        }
        /* inner: push the far child first so the near one is visited first */
        {
            int left = (int)(node - bvh->nodes) + 1, right = node->first;
            if (sp + 2 > GLINT_BVH_STACK_MAX) {
                /* cannot happen for a median-split tree (bvh.h). Testing every
                 * object is still exact: the merge by (t, index) makes the result
                 * the minimum over whatever superset of objects is tested. */
                for (k = 0; k < bvh->prim_count; k++)
                    shape_hit(shapes, bvh->prims[k], o, d, t_min, t_max, best);
                continue;
            }
            if (dir[node->axis] < 0.0) {
                stack[sp++] = left;
                stack[sp++] = right;
            } else {
                stack[sp++] = right;
                stack[sp++] = left;
            }
        }
    }
    return best->object >= 0;
}
