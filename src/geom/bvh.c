/* glint geometry: bounding volume hierarchy (see bvh.h for the contract). */
#include "geom/bvh.h"

#include <math.h>
#include <stdatomic.h>
#include <stdlib.h>
#include <string.h>

#include "geom/plane.h"
#include "geom/sphere.h"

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


/* ---- one object, exactly as the tracer's linear loop tests it ---------------- */

static void consider(struct glint_bvh_hit *best, double t, double t_min, double t_max,
                     int object, int surface)
{
    if (t > t_min && t < t_max && t < best->t) {
        best->t = t;
        best->object = object;
        best->surface = surface;
    }
}

/* The object's own nearest hit (its candidates in the loop's order), then merged
 * into best by (t, object index): the loop keeps the first of equal t, which is
 * the lowest index because it visits objects in index order. */
static void object_hit(const struct glint_scene *scene, int k, glint_vec3 o, glint_vec3 d,
                       double t_min, double t_max, struct glint_bvh_hit *best)
{
    const struct glint_object *ob = &scene->objects[k];
    struct glint_bvh_hit h;
    double t0, t1;
    h.t = INFINITY;
    h.object = -1;
    h.surface = 0;
    switch (ob->kind) {
    case GLINT_SHAPE_SPHERE:
        if (glint_sphere_intersect(ob->center, ob->radius, o, d, &t0, &t1)) {
            consider(&h, t0, t_min, t_max, k, 0);
            consider(&h, t1, t_min, t_max, k, 0);
        }
        break;
    case GLINT_SHAPE_HOLLOW_SPHERE:
        if (glint_sphere_intersect(ob->center, ob->radius, o, d, &t0, &t1)) {
            consider(&h, t0, t_min, t_max, k, 0);
            consider(&h, t1, t_min, t_max, k, 0);
            if (glint_sphere_intersect(ob->center, ob->radius - ob->thickness, o, d, &t0,
                                       &t1)) {
                consider(&h, t0, t_min, t_max, k, 1);
                consider(&h, t1, t_min, t_max, k, 1);
            }
        }
        break;
    case GLINT_SHAPE_PLANE:
        if (glint_plane_intersect(ob->normal, ob->offset, o, d, &t0))
            consider(&h, t0, t_min, t_max, k, 0);
        break;
    }
    if (h.object >= 0 && (h.t < best->t || (h.t == best->t && h.object < best->object)))
        *best = h;
}

/* ---- build ------------------------------------------------------------------- */

struct build_item {
    double centre[3];
    double lo[3], hi[3];
    int object;
};

struct build_ctx {
    struct build_item *items;
    struct glint_bvh *bvh;
    int sort_axis;
};

static double axis_of(glint_vec3 v, int axis)
{
    return axis == 0 ? v.x : axis == 1 ? v.y : v.z;
}

static struct build_ctx *g_sort_ctx; /* qsort has no context argument (C11) */

/* Order by centre on the split axis, then by object index: a total order, so the
 * tree (and the traversal order) is the same on every run. */
static int compare_items(const void *pa, const void *pb)
{
    const struct build_item *a = pa, *b = pb;
    int axis = g_sort_ctx->sort_axis;
    if (a->centre[axis] < b->centre[axis]) return -1;
    if (a->centre[axis] > b->centre[axis]) return 1;
    return (a->object > b->object) - (a->object < b->object);
}

static int build_node(struct build_ctx *bc, int begin, int end)
{
    struct glint_bvh *bvh = bc->bvh;
    int index = bvh->node_count++;
    struct glint_bvh_node *node = &bvh->nodes[index];
    double clo[3] = {INFINITY, INFINITY, INFINITY}, chi[3] = {-INFINITY, -INFINITY, -INFINITY};
    int a, k;
    for (a = 0; a < 3; a++) {
        node->lo[a] = INFINITY;
        node->hi[a] = -INFINITY;
    }
    for (k = begin; k < end; k++) {
        for (a = 0; a < 3; a++) {
            const struct build_item *it = &bc->items[k];
            if (it->lo[a] < node->lo[a]) node->lo[a] = it->lo[a];
            if (it->hi[a] > node->hi[a]) node->hi[a] = it->hi[a];
            if (it->centre[a] < clo[a]) clo[a] = it->centre[a];
            if (it->centre[a] > chi[a]) chi[a] = it->centre[a];
        }
    }
    node->axis = 0;
    if (end - begin <= GLINT_BVH_LEAF_MAX) {
        node->first = bvh->prim_count;
        node->count = end - begin;
        for (k = begin; k < end; k++) bvh->prims[bvh->prim_count++] = bc->items[k].object;
        return index;
    }
    /* split at the median of the widest centre extent */
    {
        int axis = 0, mid = begin + (end - begin) / 2, right;
        for (a = 1; a < 3; a++)
            if (chi[a] - clo[a] > chi[axis] - clo[axis]) axis = a;
        bc->sort_axis = axis;
        g_sort_ctx = bc;
        qsort(&bc->items[begin], (size_t)(end - begin), sizeof bc->items[0], compare_items);
        node->axis = axis;
        node->count = 0;
        (void)build_node(bc, begin, mid);          /* left child: index + 1 */
        right = build_node(bc, mid, end);
        bvh->nodes[index].first = right;           /* nodes did not move: preallocated */
    }
    return index;
}

glint_status glint_bvh_build(struct glint_bvh *bvh, const struct glint_scene *scene,
                             struct glint_error *err)
{
    struct build_ctx bc;
    int finite = 0, k, p = 0, f = 0;
    memset(bvh, 0, sizeof *bvh);
    bvh->object_count = scene->object_count;
    for (k = 0; k < scene->object_count; k++)
        if (scene->objects[k].kind != GLINT_SHAPE_PLANE) finite++;
    bvh->planes = malloc((size_t)(scene->object_count - finite + 1) * sizeof *bvh->planes);
    bvh->prims = malloc((size_t)(finite + 1) * sizeof *bvh->prims);
    /* a tree with leaves of >= 1 object has fewer than 2 n nodes */
    bvh->nodes = malloc((size_t)(2 * finite + 1) * sizeof *bvh->nodes);
    bc.items = malloc((size_t)(finite + 1) * sizeof *bc.items);
    bc.bvh = bvh;
    bc.sort_axis = 0;
    if (!bvh->planes || !bvh->prims || !bvh->nodes || !bc.items) {
        free(bc.items);
        glint_bvh_destroy(bvh);
        return glint_error_set(err, GLINT_EINVALID,
                               "Not enough memory for the bounding hierarchy of %d objects.",
                               scene->object_count);
    }
    for (k = 0; k < scene->object_count; k++) {
        const struct glint_object *ob = &scene->objects[k];
        struct build_item *it;
        double pad;
        int a;
        if (ob->kind == GLINT_SHAPE_PLANE) {
            bvh->planes[p++] = k;
            continue;
        }
        it = &bc.items[f++];
        it->object = k;
        pad = GLINT_BVH_PAD_REL * (glint_vec3_max_abs(ob->center) + ob->radius);
        for (a = 0; a < 3; a++) {
            double c = axis_of(ob->center, a);
            it->centre[a] = c;
            it->lo[a] = c - ob->radius - pad;
            it->hi[a] = c + ob->radius + pad;
        }
    }
    bvh->plane_count = p;
    if (f > 0) (void)build_node(&bc, 0, f);
    free(bc.items);
    return GLINT_OK;
}

void glint_bvh_destroy(struct glint_bvh *bvh)
{
    if (bvh == NULL) return;
    free(bvh->nodes);
    free(bvh->prims);
    free(bvh->planes);
    memset(bvh, 0, sizeof *bvh);
}

/* ---- traversal --------------------------------------------------------------- */

bool glint_bvh_nearest(const struct glint_bvh *bvh, const struct glint_scene *scene,
                       glint_vec3 o, glint_vec3 d, double t_min, double t_max,
                       struct glint_bvh_hit *best)
{
    const double org[3] = {o.x, o.y, o.z}, dir[3] = {d.x, d.y, d.z};
    double inv[3];
    int stack[GLINT_BVH_STACK_MAX];
    int sp = 0, k, a;
    double slack_o = GLINT_BVH_T_SLACK_REL * glint_vec3_max_abs(o);

    best->t = INFINITY;
    best->object = -1;
    best->surface = 0;
    for (k = 0; k < bvh->plane_count; k++)
        object_hit(scene, bvh->planes[k], o, d, t_min, t_max, best);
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
                object_hit(scene, bvh->prims[k], o, d, t_min, t_max, best);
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
                    object_hit(scene, bvh->prims[k], o, d, t_min, t_max, best);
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

/* ---- switch ------------------------------------------------------------------ */

static atomic_bool g_disabled;

void glint_bvh_set_enabled(bool enabled)
{
    atomic_store(&g_disabled, !enabled);
}

bool glint_bvh_enabled(void)
{
    return !atomic_load(&g_disabled);
}
