/* glint geometry: constructive solid geometry (see csg.h): the sweep that
 * combines the members' intervals, the hot operations built on it, and the
 * class (bounds; the media relations see a CSG object through its bounding box). */
#include "geom/csg.h"

#include <math.h>
#include <stddef.h>

/* One end of a member interval: where the ray enters (step +1) or leaves
 * (step -1) member `member` through its surface `surface`. */
struct csg_event {
    double t;
    int member, surface, step;
};

/* The most interval ends one node sweeps: two per interval, and all members'
 * intervals together are at most the node's leaves. */
#define CSG_EVENTS_MAX (2 * GLINT_CSG_LEAVES_MAX)

const char *glint_csg_op_name(enum glint_csg_op op)
{
    switch (op) {
    case GLINT_CSG_UNION: return "union";
    case GLINT_CSG_INTERSECTION: return "intersection";
    case GLINT_CSG_DIFFERENCE: return "difference";
    }
    return "csg";
}

/* The boolean of the node over how many times the ray is inside each member. */
static bool inside_of(const struct glint_csg *c, const int depth[GLINT_CSG_MEMBERS_MAX])
{
    int k;
    switch (c->op) {
    case GLINT_CSG_UNION:
        for (k = 0; k < c->count; k++)
            if (depth[k] > 0) return true;
        return false;
    case GLINT_CSG_INTERSECTION:
        for (k = 0; k < c->count; k++)
            if (depth[k] <= 0) return false;
        return true;
    case GLINT_CSG_DIFFERENCE:
        if (depth[0] <= 0) return false;
        for (k = 1; k < c->count; k++)
            if (depth[k] > 0) return false;
        return true;
    }
    return false;
}

/* The members' interval ends, sorted by t (insertion sort: at most
 * CSG_EVENTS_MAX, and stable, so equal t keep member order). Returns how many;
 * depth[k] starts at 1 for a member whose interval begins at -inf (a
 * half-space the origin side of which is inside). */
static int gather(const struct glint_csg *c, glint_vec3 o, glint_vec3 d,
                  struct csg_event ev[CSG_EVENTS_MAX])
{
    struct glint_span sp[GLINT_SPANS_MAX];
    int n = 0, k, i, m;
    for (k = 0; k < c->count; k++) {
        m = glint_shape_spans(&c->members[k], o, d, sp);
        for (i = 0; i < m && n + 2 <= CSG_EVENTS_MAX; i++) {
            if (isnan(sp[i].t_in) || isnan(sp[i].t_out)) continue; /* a NaN ray misses */
            ev[n].t = sp[i].t_in, ev[n].member = k, ev[n].surface = sp[i].surface_in;
            ev[n++].step = 1;
            ev[n].t = sp[i].t_out, ev[n].member = k, ev[n].surface = sp[i].surface_out;
            ev[n++].step = -1;
        }
    }
    for (i = 1; i < n; i++) {
        struct csg_event e = ev[i];
        int j = i;
        for (; j > 0 && ev[j - 1].t > e.t; j--) ev[j] = ev[j - 1];
        ev[j] = e;
    }
    return n;
}

/* The surface id of member k's surface s in the node (csg.h). */
static int encode(int k, int s)
{
    return s == GLINT_SURFACE_NONE ? GLINT_SURFACE_NONE : s * GLINT_CSG_MEMBERS_MAX + k;
}

/* Whether an event moves the way the result does: entering a member the
 * result is entered with (for a subtracted member, leaving it). */
static bool agrees(const struct glint_csg *c, const struct csg_event *e, bool entering)
{
    bool subtracted = c->op == GLINT_CSG_DIFFERENCE && e->member > 0;
    return (e->step > 0) == (entering != subtracted);
}

/* The node's intervals in its own space (the members' parameter). */
static int node_spans(const struct glint_csg *c, glint_vec3 o, glint_vec3 d,
                      struct glint_span sp[GLINT_SPANS_MAX])
{
    struct csg_event ev[CSG_EVENTS_MAX];
    int depth[GLINT_CSG_MEMBERS_MAX] = {0};
    int n = gather(c, o, d, ev), count = 0, i = 0, j, k;
    bool inside = inside_of(c, depth);
    double t_open = -INFINITY;
    int s_open = GLINT_SURFACE_NONE;
    while (i < n) {
        /* one group of equal t: apply all its steps, then compare */
        const struct csg_event *pick = NULL;
        bool now;
        for (j = i; j < n && ev[j].t == ev[i].t; j++) depth[ev[j].member] += ev[j].step;
        now = inside_of(c, depth);
        if (now != inside) {
            /* the tie rule: the lowest member agreeing with the result's move */
            for (k = i; k < j; k++)
                if (agrees(c, &ev[k], now) && (pick == NULL || ev[k].member < pick->member))
                    pick = &ev[k];
            if (pick == NULL) pick = &ev[i]; /* the group's lowest member (stable sort) */
            if (now) {
                t_open = ev[i].t;
                s_open = encode(pick->member, pick->surface);
            } else if (count < GLINT_SPANS_MAX) {
                sp[count++] = glint_span_make(t_open, s_open, ev[i].t,
                                              encode(pick->member, pick->surface));
            }
            inside = now;
        }
        i = j;
    }
    /* still inside after the last end: only half-spaces, which the loader
     * bounds; kept as an interval to +inf for a node built in code */
    if (inside && count < GLINT_SPANS_MAX)
        sp[count++] = glint_span_make(t_open, s_open, INFINITY, GLINT_SURFACE_NONE);
    return count;
}

/* The object-space ray with a unit direction, and 1 / L (world t = s / L). */
static bool object_ray(const struct glint_csg *c, glint_vec3 o, glint_vec3 d, glint_vec3 *oo,
                       glint_vec3 *uu, double *len)
{
    glint_vec3 dd;
    glint_transform_ray(&c->xf, o, d, oo, &dd);
    *len = glint_vec3_length(dd);
    if (!(*len > 0.0) || !isfinite(*len)) return false;
    *uu = glint_vec3_scale(dd, 1.0 / *len);
    return true;
}

int glint_csg_spans(const struct glint_csg *c, glint_vec3 o, glint_vec3 d,
                    struct glint_span sp[GLINT_SPANS_MAX])
{
    glint_vec3 oo, uu;
    double len;
    int n, k;
    if (!c->has_xf) return node_spans(c, o, d, sp);
    if (!object_ray(c, o, d, &oo, &uu, &len)) return 0;
    n = node_spans(c, oo, uu, sp);
    for (k = 0; k < n; k++) {
        sp[k].t_in /= len;
        sp[k].t_out /= len;
    }
    return n;
}

void glint_csg_nearest(const struct glint_csg *c, int object, glint_vec3 o, glint_vec3 d,
                       double t_min, double t_max, struct glint_hit *best)
{
    struct glint_span sp[GLINT_SPANS_MAX];
    int n = glint_csg_spans(c, o, d, sp);
    glint_hit_consider_spans(best, sp, n, t_min, t_max, object);
}

void glint_csg_surface(const struct glint_csg *c, int surface, glint_vec3 o, glint_vec3 d,
                       double t, struct glint_surface_point *out)
{
    int k = surface >= 0 ? surface % GLINT_CSG_MEMBERS_MAX : -1;
    int s = surface >= 0 ? surface / GLINT_CSG_MEMBERS_MAX : 0;
    glint_vec3 oo, uu;
    double len;
    if (k < 0 || k >= c->count) {
        /* not a surface of this node: the unmoved point, a NaN normal the tracer counts */
        out->point = glint_vec3_madd(o, d, t);
        out->normal = glint_vec3_make(NAN, NAN, NAN);
        out->magnitude = 0.0;
        return;
    }
    if (!c->has_xf) {
        glint_shape_surface(&c->members[k], s, o, d, t, out);
    } else if (!object_ray(c, o, d, &oo, &uu, &len)) {
        out->point = glint_vec3_madd(o, d, t);
        out->normal = glint_vec3_make(NAN, NAN, NAN);
        out->magnitude = 0.0;
        return;
    } else {
        glint_shape_surface(&c->members[k], s, oo, uu, t * len, out);
        out->point = glint_transform_point(&c->xf, out->point);
        out->normal = glint_transform_normal(&c->xf, out->normal);
        out->magnitude = glint_transform_magnitude(&c->xf, out->magnitude);
    }
    /* a subtracted member's inside is the result's outside */
    if (c->op == GLINT_CSG_DIFFERENCE && k > 0) out->normal = glint_vec3_neg(out->normal);
}

enum glint_region glint_csg_region_at(const struct glint_csg *c, glint_vec3 p)
{
    int depth[GLINT_CSG_MEMBERS_MAX] = {0}, k;
    glint_vec3 q = c->has_xf ? glint_transform_inv_point(&c->xf, p) : p;
    for (k = 0; k < c->count; k++)
        depth[k] = glint_shape_region_at(&c->members[k], q) != GLINT_REGION_OUTSIDE;
    return inside_of(c, depth) ? GLINT_REGION_SOLID : GLINT_REGION_OUTSIDE;
}

/* ---- cold ---------------------------------------------------------------------------- */

int glint_csg_leaves(const struct glint_csg *c)
{
    int k, n = 0;
    for (k = 0; k < c->count; k++)
        n += c->members[k].kind == GLINT_SHAPE_CSG ? glint_csg_leaves(c->members[k].csg) : 1;
    return n;
}

int glint_csg_depth(const struct glint_csg *c)
{
    int k, deepest = 0;
    for (k = 0; k < c->count; k++)
        if (c->members[k].kind == GLINT_SHAPE_CSG) {
            int d = glint_csg_depth(c->members[k].csg);
            if (d > deepest) deepest = d;
        }
    return 1 + deepest;
}

static void bounds_finish(struct glint_bounds *b)
{
    b->centroid = glint_vec3_scale(glint_vec3_add(b->lo, b->hi), 0.5);
    b->magnitude = fmax(glint_vec3_max_abs(b->lo), glint_vec3_max_abs(b->hi));
}

/* The object-space box of the node: the intersection of the bounded members'
 * boxes (an intersection lies in each member), the first member's (a
 * difference lies in it), the union of all (a union, bounded only if every
 * member is). */
static bool object_bounds(const struct glint_csg *c, struct glint_bounds *b)
{
    struct glint_bounds m;
    bool any = false;
    int k;
    if (c->op == GLINT_CSG_DIFFERENCE) return glint_shape_bounds(&c->members[0], b);
    for (k = 0; k < c->count; k++) {
        if (!glint_shape_bounds(&c->members[k], &m)) {
            if (c->op == GLINT_CSG_UNION) return false;
            continue;
        }
        if (!any) {
            *b = m;
            any = true;
        } else if (c->op == GLINT_CSG_UNION) {
            b->lo = glint_vec3_make(fmin(b->lo.x, m.lo.x), fmin(b->lo.y, m.lo.y),
                                    fmin(b->lo.z, m.lo.z));
            b->hi = glint_vec3_make(fmax(b->hi.x, m.hi.x), fmax(b->hi.y, m.hi.y),
                                    fmax(b->hi.z, m.hi.z));
        } else {
            b->lo = glint_vec3_make(fmax(b->lo.x, m.lo.x), fmax(b->lo.y, m.lo.y),
                                    fmax(b->lo.z, m.lo.z));
            b->hi = glint_vec3_make(fmin(b->hi.x, m.hi.x), fmin(b->hi.y, m.hi.y),
                                    fmin(b->hi.z, m.hi.z));
        }
    }
    /* an empty intersection of boxes keeps a valid (degenerate) box at its lo */
    if (any) {
        b->hi = glint_vec3_make(fmax(b->lo.x, b->hi.x), fmax(b->lo.y, b->hi.y),
                                fmax(b->lo.z, b->hi.z));
        bounds_finish(b);
    }
    return any;
}

bool glint_csg_bounds(const struct glint_csg *c, struct glint_bounds *b)
{
    struct glint_bounds ob;
    int k;
    if (!object_bounds(c, &ob)) return false;
    if (!c->has_xf) {
        *b = ob;
        return true;
    }
    /* the world box of the object box's eight transformed corners */
    for (k = 0; k < 8; k++) {
        glint_vec3 p = glint_transform_point(
            &c->xf, glint_vec3_make(k & 1 ? ob.hi.x : ob.lo.x, k & 2 ? ob.hi.y : ob.lo.y,
                                    k & 4 ? ob.hi.z : ob.lo.z));
        if (k == 0) b->lo = b->hi = p;
        b->lo = glint_vec3_make(fmin(b->lo.x, p.x), fmin(b->lo.y, p.y), fmin(b->lo.z, p.z));
        b->hi = glint_vec3_make(fmax(b->hi.x, p.x), fmax(b->hi.y, p.y), fmax(b->hi.z, p.z));
    }
    bounds_finish(b);
    return true;
}

static bool bounds(const struct glint_shape *s, struct glint_bounds *b)
{
    return glint_csg_bounds(s->csg, b);
}

/* The media relations (scene/effects.c) see a CSG object as its world bounding
 * box, a convex solid holding it: max n.p over the box (an upper bound of the
 * CSG's), the farthest corner, never "holds a ball" (a CSG may be hollow or
 * concave anywhere in its box), and the world axes for separating directions.
 * So a CSG object is proved apart from what its box is apart from, and inside
 * what holds its box; nothing is proved inside a CSG object (a transparent
 * object in a transparent CSG one is refused: conservative). */
static glint_vec3 box_corner(const struct glint_bounds *b, int k)
{
    return glint_vec3_make(k & 1 ? b->hi.x : b->lo.x, k & 2 ? b->hi.y : b->lo.y,
                           k & 4 ? b->hi.z : b->lo.z);
}

static double support(const struct glint_shape *s, glint_vec3 n)
{
    struct glint_bounds b;
    double best = -HUGE_VAL;
    int k;
    if (!glint_csg_bounds(s->csg, &b)) return HUGE_VAL;
    for (k = 0; k < 8; k++) best = fmax(best, glint_vec3_dot(n, box_corner(&b, k)));
    return best;
}

static double reach(const struct glint_shape *s, glint_vec3 c)
{
    struct glint_bounds b;
    double best = 0.0;
    int k;
    if (!glint_csg_bounds(s->csg, &b)) return HUGE_VAL;
    for (k = 0; k < 8; k++)
        best = fmax(best, glint_vec3_length(glint_vec3_sub(box_corner(&b, k), c)));
    return best;
}

static bool holds_ball(const struct glint_shape *s, glint_vec3 c, double r)
{
    (void)s;
    (void)c;
    (void)r;
    return false;
}

static int axes(const struct glint_shape *s, glint_vec3 out[3])
{
    (void)s;
    out[0] = glint_vec3_make(1.0, 0.0, 0.0);
    out[1] = glint_vec3_make(0.0, 1.0, 0.0);
    out[2] = glint_vec3_make(0.0, 0.0, 1.0);
    return 3;
}

static enum glint_region region_around(const struct glint_shape *s,
                                       const struct glint_boundary *hull)
{
    (void)s;
    (void)hull;
    return GLINT_REGION_OUTSIDE;
}

const struct glint_shape_class glint_csg_class = {
    "csg", false, bounds, glint_shape_solid_extent, glint_shape_solid_boundaries,
    region_around, support, reach, holds_ball, axes,
};
