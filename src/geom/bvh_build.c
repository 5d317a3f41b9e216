/* glint geometry: building the bounding volume hierarchy (see bvh.h). */
#include <math.h>
#include <stdlib.h>
#include <string.h>

#include "geom/bvh.h"

/* Boxes are grown by this fraction of the object's coordinate magnitude
 * (max |centre component| + radius). A hit that glint_sphere_roots reports
 * lies within a few ulps (~1e-15 relative) of that magnitude from the true
 * sphere, including near-tangent rays whose computed distance to the centre
 * rounds down to the radius; 1e-9 is a million times that, so no reported hit
 * can fall outside its box, and it enlarges boxes by a negligible amount. */
#define GLINT_BVH_PAD_REL 1e-9

struct build_item {
    double centre[3];
    double lo[3], hi[3];
    double key; /* centre on the axis of a median split, set before the sort */
    int object;
    int lanes; /* 1 for a ball or triangle (tested four at a time), else 0 */
};

/* A node of the binary tree the build makes before it is collapsed: inner
 * nodes have their left child next and the right one at `child`; leaves keep
 * their item range in first/count, then (place_leaves) their block and leaf
 * index in `child`, the lanes of their ball block in use in `balls`, their
 * triangle block and cone block (-1 for none) in `triangles` and `cones` and
 * their other shapes in first/count. */
struct bin_node {
    float lo[3], hi[3]; /* rounded outwards */
    int child;
    int count; /* inner: -1 */
    int first;
    int balls, triangles, cones;
};

struct build_ctx {
    struct build_item *items;
    struct bin_node *bins;
    int bin_count;
    struct glint_bvh *bvh;
};

/* A box as the union of items, and the extent of their centres. */
struct extent {
    double lo[3], hi[3], clo[3], chi[3];
};

static const struct glint_shape *shape_at(const struct glint_shape *shapes, size_t stride, int k)
{
    return (const struct glint_shape *)(const void *)((const char *)shapes + (size_t)k * stride);
}

static double axis_of(glint_vec3 v, int axis)
{
    return axis == 0 ? v.x : axis == 1 ? v.y : v.z;
}

/* Half the surface area of a box: the heuristic's probability of a hit, up to
 * a factor common to every candidate. */
static double half_area(const double lo[3], const double hi[3])
{
    double dx = hi[0] - lo[0], dy = hi[1] - lo[1], dz = hi[2] - lo[2];
    return dx * dy + dy * dz + dz * dx;
}

static void extent_clear(struct extent *e)
{
    int a;
    for (a = 0; a < 3; a++) {
        e->lo[a] = e->clo[a] = INFINITY;
        e->hi[a] = e->chi[a] = -INFINITY;
    }
}

/* min and max of finite coordinates: a compare each, not a libm call */
static inline double lesser(double a, double b)
{
    return b < a ? b : a;
}

static inline double greater(double a, double b)
{
    return b > a ? b : a;
}

static void extent_add(struct extent *e, const struct build_item *it)
{
    int a;
    for (a = 0; a < 3; a++) {
        e->lo[a] = lesser(e->lo[a], it->lo[a]);
        e->hi[a] = greater(e->hi[a], it->hi[a]);
        e->clo[a] = lesser(e->clo[a], it->centre[a]);
        e->chi[a] = greater(e->chi[a], it->centre[a]);
    }
}

/* The box of a bin grows by an item's box (its centre extent is not needed). */
static void box_add(struct extent *e, const double lo[3], const double hi[3])
{
    int a;
    for (a = 0; a < 3; a++) {
        e->lo[a] = lesser(e->lo[a], lo[a]);
        e->hi[a] = greater(e->hi[a], hi[a]);
    }
}

/* The heuristic's cost of a side of n shapes of which `lanes` are balls or
 * triangles: those are tested GLINT_SET_LANES at a time for the cost of one, so
 * they count by the blocks they fill (as Embree's builders count), the others
 * (boxes, cylinders, cones, CSG, tested one by one) one each. Counting the
 * cylinders of rings-7 by blocks too cost it 10 % more instructions. */
static double side_cost(int n, int lanes)
{
    return (double)((lanes + GLINT_SET_LANES - 1) / GLINT_SET_LANES + (n - lanes));
}

/* The bin of a centre along an axis from clo, scale = GLINT_BVH_BINS / extent. */
static int bin_of(double c, double clo, double scale)
{
    int b = (int)((c - clo) * scale);
    return b < 0 ? 0 : b >= GLINT_BVH_BINS ? GLINT_BVH_BINS - 1 : b;
}

/* The binned heuristic's best plane: sets *axis and *split (items of bin <
 * split go left) and returns true, or false when no plane separates them. */
static bool best_split(const struct build_ctx *bc, int begin, int end, const struct extent *e,
                       int *axis, int *split)
{
    double best = INFINITY;
    int a, k, b;
    for (a = 0; a < 3; a++) {
        struct extent bins[GLINT_BVH_BINS], acc;
        int n[GLINT_BVH_BINS] = {0}, v[GLINT_BVH_BINS] = {0}, left = 0, left_v = 0;
        double left_cost[GLINT_BVH_BINS], ext = e->chi[a] - e->clo[a];
        if (!(ext > 0.0) || !isfinite(ext)) continue;
        for (b = 0; b < GLINT_BVH_BINS; b++) extent_clear(&bins[b]);
        for (k = begin; k < end; k++) {
            b = bin_of(bc->items[k].centre[a], e->clo[a], (double)GLINT_BVH_BINS / ext);
            n[b]++;
            v[b] += bc->items[k].lanes;
            box_add(&bins[b], bc->items[k].lo, bc->items[k].hi);
        }
        extent_clear(&acc);
        for (b = 0; b < GLINT_BVH_BINS - 1; b++) { /* left of plane b + 1 */
            box_add(&acc, bins[b].lo, bins[b].hi);
            left += n[b];
            left_v += v[b];
            left_cost[b] = left > 0 ? side_cost(left, left_v) * half_area(acc.lo, acc.hi) : 0.0;
        }
        extent_clear(&acc);
        for (b = GLINT_BVH_BINS - 1; b > 0; b--) { /* right of plane b */
            int j, right = 0, right_v = 0;
            double cost;
            box_add(&acc, bins[b].lo, bins[b].hi);
            for (j = b; j < GLINT_BVH_BINS; j++) right += n[j], right_v += v[j];
            if (right == 0 || right == end - begin) continue;
            cost = left_cost[b - 1] + side_cost(right, right_v) * half_area(acc.lo, acc.hi);
            if (cost < best) {
                best = cost;
                *axis = a;
                *split = b;
            }
        }
    }
    return best < (double)INFINITY;
}

/* Order by the key (the centre on the split axis), then by object index: a
 * total order, so the tree (and the traversal order) is the same on every run. */
static int compare_items(const void *pa, const void *pb)
{
    const struct build_item *a = pa, *b = pb;
    if (a->key < b->key) return -1;
    if (a->key > b->key) return 1;
    return (a->object > b->object) - (a->object < b->object);
}

/* Splits [begin, end) in two non-empty parts and returns the first index of
 * the second: by the heuristic while the tree is shallow, else at the median of
 * the widest centre extent. */
static int partition(struct build_ctx *bc, int begin, int end, const struct extent *e, int depth)
{
    int split, k, a, i = begin, j = end - 1, axis = 0;
    if (depth < GLINT_BVH_SAH_DEPTH_MAX && best_split(bc, begin, end, e, &axis, &split)) {
        double scale = (double)GLINT_BVH_BINS / (e->chi[axis] - e->clo[axis]);
        while (i <= j) {
            if (bin_of(bc->items[i].centre[axis], e->clo[axis], scale) < split) {
                i++;
            } else {
                struct build_item tmp = bc->items[i];
                bc->items[i] = bc->items[j];
                bc->items[j--] = tmp;
            }
        }
        return i;
    }
    for (a = 1; a < 3; a++)
        if (e->chi[a] - e->clo[a] > e->chi[axis] - e->clo[axis]) axis = a;
    for (k = begin; k < end; k++) bc->items[k].key = bc->items[k].centre[axis];
    qsort(&bc->items[begin], (size_t)(end - begin), sizeof bc->items[0], compare_items);
    return begin + (end - begin) / 2;
}

/* A float not above v (not below it with up): the box stays around its shapes. */
static float round_float(double v, bool up)
{
    float f = (float)v;
    if (up && (double)f < v) f = nextafterf(f, INFINITY);
    if (!up && (double)f > v) f = nextafterf(f, -INFINITY);
    return f;
}

/* Builds the subtree of items [begin, end); leaves keep their item range in
 * first/count until place_leaves gives them their blocks. */
static int build_node(struct build_ctx *bc, int begin, int end, int depth)
{
    int index = bc->bin_count++, a, k, mid;
    struct bin_node *node = &bc->bins[index];
    struct extent e;
    extent_clear(&e);
    for (k = begin; k < end; k++) extent_add(&e, &bc->items[k]);
    for (a = 0; a < 3; a++) {
        node->lo[a] = round_float(e.lo[a], false);
        node->hi[a] = round_float(e.hi[a], true);
    }
    if (end - begin <= GLINT_BVH_LEAF_MAX) {
        node->first = begin;
        node->count = end - begin;
        node->child = -1;
        return index;
    }
    mid = partition(bc, begin, end, &e, depth);
    node->count = -1;
    node->first = 0;
    (void)build_node(bc, begin, mid, depth + 1); /* left child: index + 1 */
    bc->bins[index].child = build_node(bc, mid, end, depth + 1); /* nodes preallocated */
    return index;
}

/* The number of leaves holding a shape of the given kind. */
static int leaves_with(const struct build_ctx *bc, const struct glint_shape *shapes,
                       size_t stride, enum glint_shape_kind kind)
{
    int k, i, leaves = 0;
    for (k = 0; k < bc->bin_count; k++) {
        const struct bin_node *node = &bc->bins[k];
        bool any = false;
        for (i = node->first; node->count >= 0 && i < node->first + node->count; i++)
            any |= shape_at(shapes, stride, bc->items[i].object)->kind == kind;
        leaves += any;
    }
    return leaves;
}

/* Room for one triangle block per leaf with triangles and one cone block per
 * leaf with cones (aligned to cache lines, every lane unused), or none of a
 * kind the scene does not have. */
static glint_status reserve_blocks(struct build_ctx *bc, const struct glint_shape *shapes,
                                   size_t stride)
{
    int k, tris = leaves_with(bc, shapes, stride, GLINT_SHAPE_TRIANGLE);
    int cones = leaves_with(bc, shapes, stride, GLINT_SHAPE_CONE);
    if (tris > 0) {
        bc->bvh->tris = aligned_alloc(64, (size_t)tris * sizeof *bc->bvh->tris);
        if (!bc->bvh->tris) return GLINT_ENOMEM;
        for (k = 0; k < tris; k++) glint_tri_block_clear(&bc->bvh->tris[k]);
    }
    if (cones > 0) {
        bc->bvh->cones = aligned_alloc(64, (size_t)cones * sizeof *bc->bvh->cones);
        if (!bc->bvh->cones) return GLINT_ENOMEM;
        for (k = 0; k < cones; k++) glint_cone_block_clear(&bc->bvh->cones[k]);
    }
    return GLINT_OK;
}

/* Gives each leaf its block of balls, its blocks of triangles and of cones,
 * and its other shapes. */
static glint_status place_leaves(struct build_ctx *bc, const struct glint_shape *shapes,
                                 size_t stride, int count, struct glint_error *err)
{
    struct glint_bvh *bvh = bc->bvh;
    int n[GLINT_SHAPE_KIND_COUNT] = {0}, k, i, blocks = 0;
    glint_status st;
    for (k = 0; k < count; k++) {
        enum glint_shape_kind kind = shape_at(shapes, stride, k)->kind;
        if ((int)kind >= 0 && (int)kind < GLINT_SHAPE_KIND_COUNT) n[kind]++;
    }
    for (k = 0; k < bc->bin_count; k++) blocks += bc->bins[k].count >= 0;
    /* ball blocks only when there are balls (a mesh needs none) */
    st = glint_shape_set_reserve(
        &bvh->set, n, n[GLINT_SHAPE_SPHERE] + n[GLINT_SHAPE_HOLLOW_SPHERE] > 0 ? blocks : 0, err);
    if (st != GLINT_OK) return st;
    if (reserve_blocks(bc, shapes, stride) != GLINT_OK) return GLINT_ENOMEM;
    blocks = 0;
    for (k = 0; k < bc->bin_count; k++) {
        struct bin_node *node = &bc->bins[k];
        int begin = node->first, end = node->first + node->count, lane = 0, tri = 0, cone = 0;
        if (node->count < 0) continue;
        node->triangles = node->cones = -1;
        node->child = blocks;
        node->first = bvh->other_count;
        node->count = 0;
        for (i = begin; i < end; i++) {
            int object = bc->items[i].object;
            const struct glint_shape *s = shape_at(shapes, stride, object);
            if (glint_shape_is_ball(s)) {
                int slot = glint_shape_set_add(&bvh->set, s, object);
                glint_ball_block_put(&bvh->set.blocks[blocks], lane++, s, slot);
            } else if (s->kind == GLINT_SHAPE_TRIANGLE) {
                if (tri == 0) node->triangles = bvh->tri_block_count++;
                glint_tri_block_put(&bvh->tris[node->triangles], tri++, &s->triangle, object);
            } else if (s->kind == GLINT_SHAPE_CONE) {
                if (cone == 0) node->cones = bvh->cone_block_count++;
                glint_cone_block_put(&bvh->cones[node->cones], cone++, s->cone, object);
            } else {
                bvh->others[bvh->other_count].shape = *s;
                bvh->others[bvh->other_count++].object = object;
                node->count++;
            }
        }
        node->balls = lane;
        blocks++;
    }
    return GLINT_OK;
}

/* The item of one bounded shape: its box grown by the padding (see above). */
static void make_item(struct build_item *it, const struct glint_shape *s,
                      const struct glint_bounds *b, int object)
{
    double pad = GLINT_BVH_PAD_REL * b->magnitude;
    int a;
    it->object = object;
    it->lanes = glint_shape_is_ball(s) || s->kind == GLINT_SHAPE_TRIANGLE;
    it->key = 0.0;
    for (a = 0; a < 3; a++) {
        it->centre[a] = axis_of(b->centroid, a);
        it->lo[a] = axis_of(b->lo, a) - pad;
        it->hi[a] = axis_of(b->hi, a) + pad;
    }
}

/* Half the area of a binary node's box, in double. */
static double bin_area(const struct bin_node *b)
{
    double lo[3], hi[3];
    int a;
    for (a = 0; a < 3; a++) {
        lo[a] = (double)b->lo[a];
        hi[a] = (double)b->hi[a];
    }
    return half_area(lo, hi);
}

/* The binary nodes below inner node `bin` that become the children of one wide
 * node: its two children, then the inner one of largest area opened into its
 * two until there are GLINT_BVH_WIDTH (or only leaves). Returns how many. */
static int gather(const struct build_ctx *bc, int bin, int kids[GLINT_BVH_WIDTH])
{
    int n = 2, k;
    kids[0] = bin + 1;
    kids[1] = bc->bins[bin].child;
    while (n < GLINT_BVH_WIDTH) {
        int pick = -1;
        double best = -1.0;
        for (k = 0; k < n; k++) {
            const struct bin_node *c = &bc->bins[kids[k]];
            if (c->count < 0 && bin_area(c) > best) {
                best = bin_area(c);
                pick = k;
            }
        }
        if (pick < 0) break;
        kids[n++] = bc->bins[kids[pick]].child;
        kids[pick] += 1; /* its left child */
    }
    return n;
}

static int leaf_code(struct build_ctx *bc, int bin)
{
    const struct bin_node *b = &bc->bins[bin];
    struct glint_bvh_leaf *leaf = &bc->bvh->leaves[b->child];
    leaf->first = b->first;
    leaf->count = b->count;
    leaf->balls = b->balls;
    leaf->tris = b->triangles;
    leaf->cones = b->cones;
    return GLINT_BVH_LEAF_CODE(b->child, (b->balls > 0 ? GLINT_BVH_LEAF_BALLS : 0) |
                                             (b->count > 0 ? GLINT_BVH_LEAF_OTHERS : 0) |
                                             (b->triangles >= 0 ? GLINT_BVH_LEAF_TRIS : 0) |
                                             (b->cones >= 0 ? GLINT_BVH_LEAF_CONES : 0));
}

/* The wide subtree of binary node `bin`, returned as a child code; wide nodes
 * in depth-first order (a node's first child follows it). Empty lanes keep a
 * zero box: the traversal masks them by the node's count. */
static int collapse(struct build_ctx *bc, int bin)
{
    struct glint_bvh *bvh = bc->bvh;
    int kids[GLINT_BVH_WIDTH], n, k, a, index;
    struct glint_bvh_node *w;
    if (bc->bins[bin].count >= 0) return leaf_code(bc, bin);
    n = gather(bc, bin, kids);
    index = bvh->node_count++;
    w = &bvh->nodes[index]; /* preallocated: stays valid through the recursion */
    memset(w, 0, sizeof *w);
    w->count = n;
    for (k = 0; k < n; k++) {
        for (a = 0; a < 3; a++) {
            w->box[a][k] = bc->bins[kids[k]].lo[a];
            w->box[3 + a][k] = bc->bins[kids[k]].hi[a];
        }
    }
    for (k = 0; k < n; k++) w->child[k] = collapse(bc, kids[k]);
    return index;
}

/* The wide tree of the binary one: at most one node per binary inner node. */
static glint_status make_wide(struct build_ctx *bc)
{
    struct glint_bvh *bvh = bc->bvh;
    int k, leaves = 0;
    size_t inner;
    for (k = 0; k < bc->bin_count; k++) leaves += bc->bins[k].count >= 0;
    inner = (size_t)(bc->bin_count - leaves) + 1u;
    bvh->nodes = aligned_alloc(64, inner * sizeof *bvh->nodes);
    bvh->leaves = malloc(((size_t)leaves + 1u) * sizeof *bvh->leaves);
    if (!bvh->nodes || !bvh->leaves) return GLINT_ENOMEM;
    bvh->leaf_count = leaves;
    bvh->root = collapse(bc, 0);
    return GLINT_OK;
}

static glint_status out_of_memory(struct glint_bvh *bvh, struct build_ctx *bc, int count,
                                  struct glint_error *err)
{
    free(bc->items);
    free(bc->bins);
    glint_bvh_destroy(bvh);
    return glint_error_set(err, GLINT_ENOMEM,
                           "Not enough memory for the bounding hierarchy of %d objects.", count);
}

glint_status glint_bvh_build(struct glint_bvh *bvh, const struct glint_shape *shapes,
                             size_t stride, int count, struct glint_error *err)
{
    struct build_ctx bc;
    struct glint_bounds b;
    int k, f = 0;
    memset(bvh, 0, sizeof *bvh);
    memset(&bc, 0, sizeof bc);
    bvh->object_count = count;
    /* a tree with leaves of >= 1 object has fewer than 2 n nodes */
    bc.bins = malloc((size_t)(2 * count + 1) * sizeof *bc.bins);
    bvh->others = malloc((size_t)(count + 1) * sizeof *bvh->others);
    bc.items = malloc((size_t)(count + 1) * sizeof *bc.items);
    bc.bvh = bvh;
    if (!bc.bins || !bvh->others || !bc.items) return out_of_memory(bvh, &bc, count, err);
    for (k = 0; k < count; k++) {
        if (glint_shape_bounds(shape_at(shapes, stride, k), &b))
            make_item(&bc.items[f++], shape_at(shapes, stride, k), &b, k);
        else
            bvh->plane_count++;
    }
    if (f > 0) (void)build_node(&bc, 0, f, 0);
    if (place_leaves(&bc, shapes, stride, count, err) != GLINT_OK ||
        (f > 0 && make_wide(&bc) != GLINT_OK))
        return out_of_memory(bvh, &bc, count, err);
    for (k = 0; k < count; k++) /* the unbounded shapes, in increasing index */
        if (!glint_shape_bounds(shape_at(shapes, stride, k), &b))
            (void)glint_shape_set_add(&bvh->set, shape_at(shapes, stride, k), k);
    free(bc.items);
    free(bc.bins);
    return GLINT_OK;
}

void glint_bvh_destroy(struct glint_bvh *bvh)
{
    if (bvh == NULL) return;
    free(bvh->nodes);
    free(bvh->leaves);
    free(bvh->tris);
    free(bvh->cones);
    free(bvh->others);
    glint_shape_set_destroy(&bvh->set);
    memset(bvh, 0, sizeof *bvh);
}

size_t glint_bvh_bytes(const struct glint_bvh *bvh)
{
    const struct glint_shape_set *s = &bvh->set;
    return (size_t)bvh->node_count * sizeof *bvh->nodes +
           (size_t)bvh->leaf_count * sizeof *bvh->leaves +
           (size_t)bvh->other_count * sizeof *bvh->others +
           (size_t)s->block_count * sizeof *s->blocks +
           (size_t)bvh->tri_block_count * sizeof *bvh->tris +
           (size_t)bvh->cone_block_count * sizeof *bvh->cones +
           (size_t)s->sphere_count * sizeof *s->spheres +
           (size_t)s->shell_count * sizeof *s->shells + (size_t)s->plane_count * sizeof *s->planes;
}
