/* glint scene file: CSG objects (`union`, `intersection`, `difference`), read
 * into records of geom/csg.h held by the scene. The member rows are
 * load_table.c's glint_load_csg_member; each member reuses its shape's own
 * table (a sphere member reads like a sphere object). */
#include "scene/load_internal.h"

#include <stdlib.h>
#include <string.h>

#include "geom/csg.h"

static const char members_hint[] =
    "CSG members are closed shapes (sphere, box, cylinder, a nested union, intersection or "
    "difference) and, in intersection and difference, plane half-spaces";

/* The op a row's key names (its kind is GLINT_SHAPE_CSG). */
static enum glint_csg_op op_of(const char *key)
{
    if (strcmp(key, "union") == 0) return GLINT_CSG_UNION;
    if (strcmp(key, "difference") == 0) return GLINT_CSG_DIFFERENCE;
    return GLINT_CSG_INTERSECTION;
}

/* A new zeroed record, already the scene's (freed with it on any error). */
static glint_status new_record(struct glint_load *ld, struct glint_scene *s, uint32_t node,
                               struct glint_csg **out)
{
    if (s->csg_count == s->csg_cap) {
        int cap = s->csg_cap ? 2 * s->csg_cap : 4;
        struct glint_csg **p = realloc(s->csgs, (size_t)cap * sizeof *p);
        if (p == NULL) return glint_load_nomem(ld, node, "loading a CSG object");
        s->csgs = p;
        s->csg_cap = cap;
    }
    if ((*out = calloc(1, sizeof **out)) == NULL)
        return glint_load_nomem(ld, node, "loading a CSG object");
    s->csgs[s->csg_count++] = *out;
    return GLINT_OK;
}

/* Keys a member must not have, refused with their reason before the table's
 * generic "unknown key". */
static glint_status refuse_member_keys(struct glint_load *ld, uint32_t node, const char *disp)
{
    static const char *const own[] = {"material", "fill"};
    static const char *const open_shapes[] = {"hollow_sphere", "sphere_field"};
    uint32_t k;
    size_t i;
    for (i = 0; i < 2; i++) {
        if (glint_load_map_get(ld, node, own[i], &k) != 0)
            return glint_load_fail(ld, k,
                                   "%s has a %s of its own; the members of a CSG object are one "
                                   "solid of the object's material (give material: on the "
                                   "object).",
                                   disp, own[i]);
        if (glint_load_map_get(ld, node, open_shapes[i], &k) != 0)
            return glint_load_fail(ld, k, "%s is a %s, which is not a CSG member; %s.", disp,
                                   open_shapes[i], members_hint);
    }
    return GLINT_OK;
}

static glint_status read_node(struct glint_load *ld, struct glint_scene *s, uint32_t key,
                              uint32_t value, uint32_t transform, int depth,
                              const struct glint_csg **out);

/* The table an object of this shape key is read with (a member reads as the
 * object would); NULL for the CSG keys, which have no mapping. */
static const struct glint_section *object_section(const char *key)
{
    size_t i;
    for (i = 0; i < glint_load_object.count; i++)
        if (glint_load_object.fields[i].type == GLINT_FIELD_SHAPE &&
            strcmp(glint_load_object.fields[i].key, key) == 0 &&
            glint_load_object.fields[i].kind != GLINT_SHAPE_CSG)
            return glint_load_object.fields[i].sub;
    return NULL;
}

static glint_status read_member(struct glint_load *ld, struct glint_scene *s,
                                struct glint_csg *c, int k, uint32_t node, const char *disp,
                                int depth)
{
    const struct glint_field *shape;
    const struct glint_section *sec;
    struct glint_object tmp;
    uint32_t key = 0, value = 0, xf;
    glint_status st;
    char got[96];
    if (glint_load_node(ld, node)->type != GLINT_TNODE_MAPPING) {
        glint_load_describe(ld, node, got, sizeof got);
        return glint_load_fail(ld, node, "%s must be a mapping with one shape key, got %s.", disp,
                               got);
    }
    if ((st = refuse_member_keys(ld, node, disp)) != GLINT_OK) return st;
    st = glint_load_shaped_mapping(ld, node, &glint_load_csg_member, NULL, disp,
                                   "give exactly one of sphere, box, cylinder, plane, "
                                   "intersection, difference, union (nest a union for more).",
                                   &shape, &key, &value);
    if (st != GLINT_OK) return st;
    xf = glint_load_map_get(ld, node, "transform", NULL);
    if (xf != 0 && shape->kind != GLINT_SHAPE_CSG)
        return glint_load_fail(ld, xf,
                               "%s: transform beside a %s is for nested CSG nodes only (a box "
                               "or cylinder takes transform: inside its own mapping).",
                               disp, shape->key);
    c->members[k].kind = (enum glint_shape_kind)shape->kind;
    sec = object_section(shape->key);
    switch (shape->kind) {
    case GLINT_SHAPE_CSG:
        return read_node(ld, s, key, value, xf, depth + 1, &c->members[k].csg);
    case GLINT_SHAPE_PLANE:
        if (c->op == GLINT_CSG_UNION)
            return glint_load_fail(ld, key,
                                   "%s is a plane, an unbounded half-space: a union holding it "
                                   "would be unbounded; use planes in intersection or "
                                   "difference.",
                                   disp);
        /* read like a sphere, into an object */
        /* fall through */
    case GLINT_SHAPE_SPHERE:
        memset(&tmp, 0, sizeof tmp);
        glint_load_defaults(sec, &tmp);
        st = glint_load_mapping(ld, value, sec, &tmp, shape->key);
        c->members[k] = tmp.shape;
        c->members[k].kind = (enum glint_shape_kind)shape->kind;
        return st;
    case GLINT_SHAPE_BOX:
        glint_load_defaults(sec, &c->store[k].box);
        c->members[k].box = &c->store[k].box;
        return glint_load_mapping(ld, value, sec, &c->store[k].box, shape->key);
    case GLINT_SHAPE_CYLINDER:
        glint_load_defaults(sec, &c->store[k].cylinder);
        c->members[k].cylinder = &c->store[k].cylinder;
        return glint_load_mapping(ld, value, sec, &c->store[k].cylinder, shape->key);
    default: break;
    }
    return glint_load_fail(ld, key, "%s: %s.", disp, members_hint);
}

static glint_status read_node(struct glint_load *ld, struct glint_scene *s, uint32_t key,
                              uint32_t value, uint32_t transform, int depth,
                              const struct glint_csg **out)
{
    const char *name = glint_load_text(ld, key);
    const struct glint_tnode *n = glint_load_node(ld, value);
    struct glint_csg *c;
    struct glint_bounds bb;
    char got[96], disp[48];
    uint32_t m;
    int k = 0;
    glint_status st;
    if (depth > GLINT_CSG_DEPTH_MAX)
        return glint_load_fail(ld, key,
                               "CSG nodes are nested more than %d deep; flatten the nesting "
                               "(a union of unions is one union).",
                               GLINT_CSG_DEPTH_MAX);
    if (n->type != GLINT_TNODE_SEQUENCE) {
        glint_load_describe(ld, value, got, sizeof got);
        return glint_load_fail(ld, value, "%s must be a list of member shapes, got %s.", name,
                               got);
    }
    if (n->count == 0)
        return glint_load_fail(ld, value, "%s has no members; give at least two shapes.", name);
    if (n->count == 1)
        return glint_load_fail(ld, value,
                               "%s has only one member; give at least two shapes (one shape "
                               "needs no CSG: write it as an object).",
                               name);
    if (n->count > GLINT_CSG_MEMBERS_MAX)
        return glint_load_fail(ld, value,
                               "%s has %u members, more than the %d of one CSG node; nest them "
                               "(a union of unions).",
                               name, n->count, GLINT_CSG_MEMBERS_MAX);
    if ((st = new_record(ld, s, key, &c)) != GLINT_OK) return st;
    c->op = op_of(name);
    c->count = (int)n->count;
    glint_transform_identity(&c->xf);
    for (m = n->first; m != 0; m = glint_load_node(ld, m)->next, k++) {
        snprintf(disp, sizeof disp, "%s[%d]", name, k);
        if ((st = read_member(ld, s, c, k, m, disp, depth)) != GLINT_OK) return st;
    }
    if (transform != 0) {
        if ((st = glint_load_transform(ld, transform, &c->xf)) != GLINT_OK) return st;
        c->has_xf = true;
    }
    if (depth == 1 && glint_csg_leaves(c) > GLINT_CSG_LEAVES_MAX)
        return glint_load_fail(ld, key,
                               "this CSG object has %d shapes in all, more than the %d glint "
                               "combines; split it into several objects.",
                               glint_csg_leaves(c), GLINT_CSG_LEAVES_MAX);
    if (!glint_csg_bounds(c, &bb)) {
        if (c->op == GLINT_CSG_DIFFERENCE)
            return glint_load_fail(ld, key, "this difference is unbounded: its first member is "
                                            "a half-space; start it with a bounded shape.");
        return glint_load_fail(ld, key,
                               "this %s is unbounded: it holds only plane half-spaces; add a "
                               "bounded member (a box, a sphere, a cylinder).",
                               name);
    }
    *out = c;
    return GLINT_OK;
}

glint_status glint_load_csg(struct glint_load *ld, struct glint_scene *s, uint32_t key,
                            uint32_t value, uint32_t transform, const struct glint_csg **out)
{
    return read_node(ld, s, key, value, transform, 1, out);
}
