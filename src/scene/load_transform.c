/* glint scene file: the `transform:` list of boxes and cylinders, read into a
 * geom/transform.h transform. Each entry is a mapping with exactly one step key,
 * read through the step table below (so unknown keys, types and ranges get the
 * loader's usual messages); the steps compose in the order written. */
#include "scene/load_internal.h"

#include <stddef.h>
#include <stdio.h>

#include "geom/transform.h"

#define COUNT(a) (sizeof(a) / sizeof((a)[0]))

/* One step as read: the key present says which member holds it. */
struct step {
    glint_vec3 translate, rotate, scale;
};

/* scale: one number (uniform) or a list of three. A factor of 0 is read and
 * then refused as a singular transform, with that transform's message. */
static glint_status read_scale(struct glint_load *ld, uint32_t node, void *base)
{
    static const struct glint_field list = {.key = "scale", .type = GLINT_FIELD_VEC,
                                            .range = &glint_load_ranges[GLINT_RANGE_COORD],
                                            .size = 3};
    struct step *s = base;
    double v[3];
    glint_status st;
    if (glint_load_node(ld, node)->type == GLINT_TNODE_SEQUENCE) {
        if ((st = glint_load_vec(ld, node, &list, v)) != GLINT_OK) return st;
        s->scale = glint_vec3_make(v[0], v[1], v[2]);
        return GLINT_OK;
    }
    if ((st = glint_load_number(ld, node, "scale", &v[0])) != GLINT_OK) return st;
    st = glint_load_check_range(ld, node, "scale", v[0], list.range);
    if (st == GLINT_OK) s->scale = glint_vec3_make(v[0], v[0], v[0]);
    return st;
}

static const struct glint_field step_fields[] = {
    {.key = "translate", .type = GLINT_FIELD_VEC, .offset = offsetof(struct step, translate),
     .range = &glint_load_ranges[GLINT_RANGE_COORD], .size = 3,
     .doc = "`{translate: [x, y, z]}` moves the object by (x, y, z)"},
    {.key = "rotate", .type = GLINT_FIELD_VEC, .offset = offsetof(struct step, rotate),
     .range = &glint_load_ranges[GLINT_RANGE_ANY], .size = 3,
     .doc = "`{rotate: [ax, ay, az]}` turns it by ax degrees about x, then ay about y, then az "
            "about z, as POV-Ray's `rotate <ax, ay, az>` (left-hand rule: looking from the "
            "positive axis towards the origin a positive angle turns clockwise)"},
    {.key = "scale", .type = GLINT_FIELD_CUSTOM, .read = read_scale,
     .label = "number or 3 numbers",
     .doc = "`{scale: s}` or `{scale: [sx, sy, sz]}` scales it about the origin; a negative "
            "factor mirrors it, and each factor is between -1e15 and 1e15"},
};
const struct glint_section glint_load_transform_steps = {
    "transform", step_fields, COUNT(step_fields), NULL,
    "`transform` is a list of steps, each a mapping with exactly one of these keys, applied "
    "in the order written (the first step acts on the object first), e.g. `transform: "
    "[{scale: [2, 1, 1]}, {rotate: [0, 45, 0]}, {translate: [0, 1, 0]}]`. The steps compose "
    "into one affine map (rotations by multiples of 90 degrees are exact), which must not be "
    "singular: |det| >= 1e-18 and |det| at least 1e-9 of the product of its column lengths "
    "(a scale of 0, or steps that flatten the object, are refused)."};

static glint_status read_step(struct glint_load *ld, uint32_t node, unsigned idx,
                              struct glint_transform *xf)
{
    const struct glint_tnode *n = glint_load_node(ld, node);
    struct step s;
    char disp[48], got[96];
    glint_status st;
    snprintf(disp, sizeof disp, "transform[%u]", idx);
    if (n->type != GLINT_TNODE_MAPPING || n->count != 2) {
        glint_load_describe(ld, node, got, sizeof got);
        return glint_load_fail(ld, node,
                               "%s must be a mapping with exactly one step (translate, rotate "
                               "or scale), got %s.",
                               disp, got);
    }
    if ((st = glint_load_mapping(ld, node, &glint_load_transform_steps, &s, disp)) != GLINT_OK)
        return st;
    if (glint_load_map_get(ld, node, "translate", NULL)) glint_transform_translate(xf, s.translate);
    if (glint_load_map_get(ld, node, "rotate", NULL)) glint_transform_rotate(xf, s.rotate);
    if (glint_load_map_get(ld, node, "scale", NULL)) glint_transform_scale(xf, s.scale);
    return GLINT_OK;
}

glint_status glint_load_transform(struct glint_load *ld, uint32_t node,
                                  struct glint_transform *xf)
{
    const struct glint_tnode *n = glint_load_node(ld, node);
    char got[96];
    unsigned idx = 0;
    uint32_t c;
    glint_status st;
    glint_transform_identity(xf);
    if (n->type != GLINT_TNODE_SEQUENCE) {
        glint_load_describe(ld, node, got, sizeof got);
        return glint_load_fail(ld, node,
                               "transform must be a list of steps such as [{translate: [x, y, "
                               "z]}, {rotate: [ax, ay, az]}, {scale: s}], got %s.",
                               got);
    }
    for (c = n->first; c != 0; c = glint_load_node(ld, c)->next)
        if ((st = read_step(ld, c, idx++, xf)) != GLINT_OK) return st;
    if (!glint_transform_valid(xf))
        return glint_load_fail(ld, node,
                               "transform is singular or nearly so (determinant %.17g): a scale "
                               "factor of 0, or steps that flatten the object; glint needs "
                               "|det| >= %g and at least %g of the product of the column "
                               "lengths.",
                               glint_transform_det(xf), GLINT_TRANSFORM_DET_MIN,
                               GLINT_TRANSFORM_SHAPE_MIN);
    return GLINT_OK;
}
