/* glint scene: candidate pairs by sort and sweep (see pairs.h). The objects are
 * sorted by the lower end of their boxes on the axis along which the centres
 * spread most; a sweep then meets, for each box, only the boxes whose interval on
 * that axis overlaps it, and the two other axes are compared before visiting. */
#include "scene/pairs.h"

#include <math.h>
#include <stdbool.h>
#include <stdlib.h>

#include "geom/shape.h"

/* Boxes are widened by this fraction of their largest |coordinate| on each side: the exact
 * tests the visitors make (distances through a square root, sums of radii) round
 * by a few ulps, so two spheres whose true boxes just touch must still be paired.
 * 1e-12 is thousands of ulps, and only adds candidates, never drops one. */
#define BOX_PAD_REL 1e-12

struct box {
    double lo[3], hi[3];
    int object;
};

/* Sorting key: the lower end on the sweep axis, the object index breaking ties so
 * the order is the same on every machine. */
static int box_cmp_axis(const struct box *a, const struct box *b, int axis)
{
    if (a->lo[axis] < b->lo[axis]) return -1;
    if (a->lo[axis] > b->lo[axis]) return 1;
    return a->object < b->object ? -1 : a->object > b->object ? 1 : 0;
}
static int box_cmp_x(const void *a, const void *b) { return box_cmp_axis(a, b, 0); }
static int box_cmp_y(const void *a, const void *b) { return box_cmp_axis(a, b, 1); }
static int box_cmp_z(const void *a, const void *b) { return box_cmp_axis(a, b, 2); }

/* The padded box of a bounded object (geom/shape.h); false for an unbounded one
 * (a plane), which pairs with everything. */
static bool box_of(const struct glint_object *o, int k, struct box *b)
{
    struct glint_bounds bb;
    int i;
    if (!glint_shape_bounds(&o->shape, &bb)) return false;
    b->lo[0] = bb.lo.x, b->lo[1] = bb.lo.y, b->lo[2] = bb.lo.z;
    b->hi[0] = bb.hi.x, b->hi[1] = bb.hi.y, b->hi[2] = bb.hi.z;
    for (i = 0; i < 3; i++) {
        double pad = BOX_PAD_REL * (fabs(b->lo[i]) > fabs(b->hi[i]) ? fabs(b->lo[i])
                                                                    : fabs(b->hi[i]));
        b->lo[i] -= pad;
        b->hi[i] += pad;
    }
    b->object = k;
    return true;
}

/* The axis along which the box centres spread most (largest range). */
static int sweep_axis(const struct box *b, size_t n)
{
    double lo[3], hi[3], best = -1.0;
    size_t k;
    int i, axis = 0;
    for (i = 0; i < 3; i++) lo[i] = hi[i] = n ? b[0].lo[i] + b[0].hi[i] : 0.0;
    for (k = 1; k < n; k++)
        for (i = 0; i < 3; i++) {
            double c = b[k].lo[i] + b[k].hi[i];
            if (c < lo[i]) lo[i] = c;
            if (c > hi[i]) hi[i] = c;
        }
    for (i = 0; i < 3; i++)
        if (hi[i] - lo[i] > best) {
            best = hi[i] - lo[i];
            axis = i;
        }
    return axis;
}

static int boxes_meet(const struct box *a, const struct box *b)
{
    int i;
    for (i = 0; i < 3; i++)
        if (a->hi[i] < b->lo[i] || b->hi[i] < a->lo[i]) return 0;
    return 1;
}

static void visit_sorted(const struct glint_scene *s, const struct glint_pairs_visitor *v,
                         const struct box *b, size_t n, int axis, int *stop)
{
    size_t i, j;
    for (i = 0; i < n && !*stop; i++)
        for (j = i + 1; j < n && b[j].lo[axis] <= b[i].hi[axis] && !*stop; j++) {
            int a = b[i].object, c = b[j].object;
            if (boxes_meet(&b[i], &b[j]))
                *stop = v->visit(s, a < c ? a : c, a < c ? c : a, v->ctx);
        }
}

glint_status glint_scene_pairs(const struct glint_scene *s, const struct glint_pairs_visitor *v,
                               struct glint_error *err)
{
    static int (*const cmp[3])(const void *, const void *) = {box_cmp_x, box_cmp_y, box_cmp_z};
    struct box *boxes = malloc(((size_t)s->object_count + 1) * sizeof *boxes);
    int *planes = malloc(((size_t)s->object_count + 1) * sizeof *planes);
    size_t nb = 0, np = 0, i, j;
    int k, axis, stop = 0;
    if (boxes == NULL || planes == NULL) {
        free(boxes);
        free(planes);
        return glint_error_set(err, GLINT_ENOMEM,
                               "%s:1:1: out of memory checking the objects against each other.",
                               s->path);
    }
    for (k = 0; k < s->object_count; k++) {
        if (!v->select(s, k, v->ctx)) continue;
        if (box_of(&s->objects[k], k, &boxes[nb]))
            nb++;
        else
            planes[np++] = k;
    }
    /* unbounded objects: each plane with every other selected object */
    for (i = 0; i < np && !stop; i++) {
        for (j = i + 1; j < np && !stop; j++) stop = v->visit(s, planes[i], planes[j], v->ctx);
        for (j = 0; j < nb && !stop; j++) {
            int a = planes[i], c = boxes[j].object;
            stop = v->visit(s, a < c ? a : c, a < c ? c : a, v->ctx);
        }
    }
    axis = sweep_axis(boxes, nb);
    qsort(boxes, nb, sizeof *boxes, cmp[axis]);
    visit_sorted(s, v, boxes, nb, axis, &stop);
    free(boxes);
    free(planes);
    return GLINT_OK;
}
