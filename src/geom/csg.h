/* glint geometry: constructive solid geometry of closed shapes. One shape
 * behind geom/shape.h (GLINT_SHAPE_CSG): a boolean of member shapes, one solid
 * of one material.
 *   union         inside any member (POV-Ray's merge: no inner surfaces);
 *   intersection  inside every member;
 *   difference    inside the first member and outside all the others.
 * Members are spheres, boxes, cylinders and nested CSG nodes; a plane member
 * (intersection and difference only) is the half-space dot(n, p) < offset, the
 * side opposite its normal (geom/plane.h), so a prism is an intersection of
 * half-spaces with a bounded member. The loader refuses a node that would be
 * unbounded (scene/load_csg.c), so every CSG object in a scene is bounded.
 *
 * Intervals: each member gives the intervals of the ray's line inside it; the
 * node sweeps their ends in increasing t, grouping equal t, and an interval of
 * the result starts or ends where the boolean changes across a group. A group
 * may hold ends of several members (coincident surfaces): the tie rule gives
 * the result's end to the lowest member index among the group's ends that move
 * the same way as the result (entering a member or, for a subtracted member,
 * leaving it, where the result is entered), else to the group's lowest member.
 * A member interval of zero length (a tangent ray) changes nothing and so is
 * no hit of the node; touching intervals of a union merge (no inner surface).
 * An interval with a NaN end is dropped (a NaN ray misses).
 *
 * Surface ids: an end crossing surface s of member m is s * GLINT_CSG_MEMBERS_MAX
 * + m, so nested nodes compose (their ids are the member's s);
 * GLINT_SURFACE_NONE (the infinite end of a half-space) stays NONE. The normal
 * at a subtracted member's surface is that member's normal negated (its
 * inside is the result's outside), so the region normal still points out of
 * the result.
 *
 * Transform: a node may carry one (scene `transform:`); members are then in its
 * object space. Spheres and planes want a unit direction, so the object-space
 * ray d_o = A^-1 d is normalised, d_o = L u, and an object parameter s is the
 * world t = s / L. Without a transform the ray is passed to the members as
 * given, so a CSG of world-space members computes exactly the members' t.
 *
 * Ownership: a record is owned by the scene (glint_scene.csgs) or by the test
 * that built it; a member box's or cylinder's parameters live in the record's
 * own store, a nested node is another record (also the scene's), so the record
 * must outlive every shape that points at it. */
#ifndef GLINT_CSG_H
#define GLINT_CSG_H

#include <stdbool.h>

#include "geom/box.h"
#include "geom/cylinder.h"
#include "geom/shape.h"
#include "geom/transform.h"

/* The most members of one node: with the nesting depth it bounds the surface
 * ids (s * 8^depth stays below 2^31 for any surface count a shape has). */
#define GLINT_CSG_MEMBERS_MAX 8
/* The deepest nesting of CSG nodes (a node of nodes of ... of depth 4): each
 * level's sweep keeps a few hundred bytes on the stack, and the ids of a box
 * face at depth 4 are below 6 * 8^4. */
#define GLINT_CSG_DEPTH_MAX 4
/* The most leaf shapes (non-CSG members, counted through nesting) of one CSG
 * object: a node gives at most as many intervals as its leaves (each interval
 * of a union, intersection or difference starts at a distinct member interval
 * end), and glint_shape_spans has room for GLINT_SPANS_MAX. */
#define GLINT_CSG_LEAVES_MAX GLINT_SPANS_MAX

enum glint_csg_op { GLINT_CSG_UNION = 0, GLINT_CSG_INTERSECTION, GLINT_CSG_DIFFERENCE };

/* A member's own parameters when they are a box or a cylinder. */
union glint_csg_store {
    struct glint_box box;
    struct glint_cylinder cylinder;
};

struct glint_csg {
    enum glint_csg_op op;
    int count;   /* members, 2..GLINT_CSG_MEMBERS_MAX */
    bool has_xf; /* whether xf applies (members in its object space) */
    struct glint_transform xf;
    struct glint_shape members[GLINT_CSG_MEMBERS_MAX];
    union glint_csg_store store[GLINT_CSG_MEMBERS_MAX]; /* members[k].box/.cylinder point here */
};

/* The scene-file name of an op ("union", "intersection", "difference"). */
const char *glint_csg_op_name(enum glint_csg_op op);

/* Whether the node is bounded, and its world box if so (the class's bounds). */
bool glint_csg_bounds(const struct glint_csg *c, struct glint_bounds *b);

/* The leaves of the node (non-CSG members through nesting) and its depth (1 for
 * a node of leaves only), for the loader's limits. */
int glint_csg_leaves(const struct glint_csg *c);
int glint_csg_depth(const struct glint_csg *c);

#endif
