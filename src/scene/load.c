/* glint scene loading and validation, in one pass over the text:
 *   1. load_tree.c parses the YAML into a tree of nodes with positions (malformed
 *      YAML, aliases, several documents, duplicate keys are refused there);
 *   2. the tree is read through the field tables of load_table.c: each mapping's
 *      keys must be its table's, required keys present, every value of its type
 *      and in its range, and each section's cross-field check holds;
 *   3. names are resolved (materials of objects) and sphere fields generated.
 * Every error is "file:line:col: sentence" with the position of the node it is
 * about, from libyaml's marks. */
#include "scene/scene.h"

#include <errno.h>
#include <math.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

#include "geom/frame.h"
#include "scene/load_internal.h"
#include "util/fileio.h"
#include "scene/load_nff.h"

/* Most objects in one scene, sphere fields expanded: an object is
 * sizeof(struct glint_object) bytes (64 on x86-64; a box or cylinder points at
 * its 240-byte record in the scene's boxes or cylinders, geom/shape.h), so 1e7
 * objects are 640 MB. Boxes and cylinders are written out, at least 15 tree
 * nodes each (an entry with min, max and material), so the tree's node limit
 * (load_internal.h) keeps their records below 2^22 / 15 * 248 bytes = 70 MB. */
#define OBJECTS_MAX GLINT_LOAD_OBJECTS_MAX

/* ---- numbers ------------------------------------------------------------------------- */

/* A scalar spelled as YAML's or C's infinity or NaN (.inf, -.Inf, .nan). */
static int looks_nonfinite(const char *t, size_t n)
{
    char low[16];
    size_t i;
    if (n == 0 || n >= sizeof low) return 0;
    for (i = 0; i < n; i++) low[i] = (char)(t[i] >= 'A' && t[i] <= 'Z' ? t[i] - 'A' + 'a' : t[i]);
    low[n] = '\0';
    return strstr(low, "inf") != NULL || strstr(low, "nan") != NULL;
}

/* A number is a whole plain (unquoted) scalar that strtod reads to its last byte:
 * "1 2" and "1x" are refused, and so are C's hexadecimal floats ("0x1p2"), which
 * strtod reads but YAML has no such numbers; finite. Text strtod cannot start on
 * is "not a number" (or "not finite" for .inf and .nan); a quoted number gets its
 * own hint. */
glint_status glint_load_number(struct glint_load *ld, uint32_t node, const char *label,
                               double *out)
{
    const struct glint_tnode *n = glint_load_node(ld, node);
    const char *t = glint_load_text(ld, node);
    char got[96], *end;
    double v;
    glint_load_describe(ld, node, got, sizeof got);
    if (n->type != GLINT_TNODE_SCALAR)
        return glint_load_fail(ld, node, "%s must be a number, got %s.", label, got);
    v = strtod(t, &end);
    if (end == t)
        return glint_load_fail(ld, node, "%s must be a %snumber, got %s.", label,
                               looks_nonfinite(t, n->len) ? "finite " : "", got);
    if (!n->plain)
        return glint_load_fail(ld, node,
                               "%s must be a number, got the quoted text %s (write numbers "
                               "without quotes).",
                               label, got);
    if (end != t + n->len || strpbrk(t, "xX") != NULL)
        return glint_load_fail(ld, node, "%s must be a number, got %s.", label, got);
    if (!isfinite(v))
        return glint_load_fail(ld, node, "%s must be a finite number, got %s.", label, got);
    *out = v;
    return GLINT_OK;
}

/* A scalar whose text strtod can start reading a number from. */
static int starts_number(const struct glint_load *ld, uint32_t node)
{
    const char *t = glint_load_text(ld, node);
    char *end;
    if (glint_load_node(ld, node)->type != GLINT_TNODE_SCALAR) return 0;
    (void)strtod(t, &end);
    return end != t;
}

glint_status glint_load_check_range(struct glint_load *ld, uint32_t node, const char *label,
                                     double v, const struct glint_range *r)
{
    char got[96];
    glint_load_describe(ld, node, got, sizeof got);
    if (r->sign == GLINT_SIGN_NONNEG && v < 0.0)
        return glint_load_fail(ld, node, "%s must be >= 0, got %s.", label, got);
    if (r->sign == GLINT_SIGN_POSITIVE && !(v > 0.0))
        return glint_load_fail(ld, node, "%s must be > 0, got %s.", label, got);
    /* an interval whose text starts with '>' is open at both ends (fov_deg) */
    if (r->text != NULL && (r->text[0] == '>' ? !(v > r->lo && v < r->hi)
                                              : (v < r->lo || v > r->hi)))
        return glint_load_fail(ld, node, "%s must be %s, got %s.", label, r->text, got);
    return GLINT_OK;
}

/* An integer: unquoted digits with an optional sign, in [lo, hi]. */
static glint_status read_int(struct glint_load *ld, uint32_t node, const struct glint_field *f,
                             int *out)
{
    const struct glint_tnode *n = glint_load_node(ld, node);
    const char *t = glint_load_text(ld, node);
    char got[96], *end;
    size_t i = 0;
    long long v;
    glint_load_describe(ld, node, got, sizeof got);
    if (n->type != GLINT_TNODE_SCALAR)
        return glint_load_fail(ld, node, "%s must be an integer, got %s.", f->key, got);
    errno = 0;
    v = strtoll(t, &end, 10);
    if (end != t && !n->plain)
        return glint_load_fail(ld, node,
                               "%s must be an integer, got the quoted text %s (write numbers "
                               "without quotes).",
                               f->key, got);
    if (i < n->len && (t[i] == '-' || t[i] == '+')) i++;
    if (i == n->len || end != t + n->len || errno == ERANGE)
        return glint_load_fail(ld, node, "%s must be an integer, got %s.", f->key, got);
    for (; i < n->len; i++)
        if (t[i] < '0' || t[i] > '9')
            return glint_load_fail(ld, node, "%s must be an integer, got %s.", f->key, got);
    if (v < f->imin || v > f->imax)
        return glint_load_fail(ld, node, "%s must be between %lld and %lld, got %lld.", f->key,
                               f->imin, f->imax, v);
    *out = (int)v;
    return GLINT_OK;
}

/* ---- values through the table -------------------------------------------------------------- */

glint_status glint_load_vec(struct glint_load *ld, uint32_t node, const struct glint_field *f,
                            double *out)
{
    const struct glint_tnode *n = glint_load_node(ld, node);
    double v[3];
    uint32_t c;
    int i = 0;
    char got[96], label[80];
    glint_status st;
    if (n->type != GLINT_TNODE_SEQUENCE) {
        glint_load_describe(ld, node, got, sizeof got);
        return glint_load_fail(ld, node, "%s must be a list of %d numbers, got %s.", f->key,
                               f->size, got);
    }
    /* an entry that is no number at all is named before a wrong count, and the
     * count before the finer rules (whole text, range) */
    for (c = n->first; c != 0 && i < f->size; c = glint_load_node(ld, c)->next, i++) {
        snprintf(label, sizeof label, "%s[%d]", f->key, i);
        if (!starts_number(ld, c)) return glint_load_number(ld, c, label, &v[i]);
    }
    if (n->count != (uint32_t)f->size)
        return glint_load_fail(ld, node, "%s must be a list of exactly %d numbers, got %u.",
                               f->key, f->size, (unsigned)n->count);
    for (c = n->first, i = 0; c != 0; c = glint_load_node(ld, c)->next, i++) {
        snprintf(label, sizeof label, "%s[%d]", f->key, i);
        if ((st = glint_load_number(ld, c, label, &v[i])) != GLINT_OK) return st;
        if ((st = glint_load_check_range(ld, c, label, v[i], f->range)) != GLINT_OK) return st;
    }
    memcpy(out, v, (size_t)f->size * sizeof *v);
    return GLINT_OK;
}

static glint_status read_enum(struct glint_load *ld, uint32_t node, const struct glint_field *f,
                              int *out)
{
    const struct glint_tnode *n = glint_load_node(ld, node);
    char names[256], got[96];
    size_t o = 0;
    int i;
    for (i = 0; f->names[i] != NULL; i++) {
        if (n->type == GLINT_TNODE_SCALAR && strlen(f->names[i]) == n->len &&
            memcmp(f->names[i], glint_load_text(ld, node), n->len) == 0) {
            *out = i;
            return GLINT_OK;
        }
        o += (size_t)snprintf(names + o, sizeof names - o, "%s%s", i ? ", " : "", f->names[i]);
    }
    glint_load_describe(ld, node, got, sizeof got);
    return glint_load_fail(ld, node, "%s must be one of %s, got %s.", f->key, names, got);
}

/* "a, b, c" of a section's keys (only the required ones if required_only). */
static void key_list(const struct glint_section *sec, int required_only, char *buf, size_t size)
{
    size_t i, o = 0;
    buf[0] = '\0';
    for (i = 0; i < sec->count && o < size; i++)
        if (!required_only || sec->fields[i].required)
            o += (size_t)snprintf(buf + o, size - o, "%s%s", o ? ", " : "", sec->fields[i].key);
}

static glint_status read_field(struct glint_load *ld, uint32_t node, const struct glint_field *f,
                               void *base)
{
    /* the field's storage, for the types that store into base; a section read
     * only for its shape keys (a CSG member's) passes no base, and NULL + offset
     * is undefined */
    char *p = base ? (char *)base + f->offset : NULL;
    glint_status st;
    double v;
    if (!base && f->type != GLINT_FIELD_SHAPE && f->type != GLINT_FIELD_NAME &&
        f->type != GLINT_FIELD_CUSTOM && f->type != GLINT_FIELD_SECTION)
        return GLINT_OK;
    switch (f->type) {
    case GLINT_FIELD_INT: return read_int(ld, node, f, (int *)(void *)p);
    case GLINT_FIELD_NUMBER:
        st = glint_load_number(ld, node, f->key, &v);
        if (st == GLINT_OK) st = glint_load_check_range(ld, node, f->label ? f->label : f->key, v, f->range);
        if (st == GLINT_OK) *(double *)(void *)p = v;
        return st;
    case GLINT_FIELD_VEC: return glint_load_vec(ld, node, f, (double *)(void *)p);
    case GLINT_FIELD_ENUM: return read_enum(ld, node, f, (int *)(void *)p);
    case GLINT_FIELD_SECTION: return glint_load_mapping(ld, node, f->sub, base, f->key);
    case GLINT_FIELD_CUSTOM: return f->read(ld, node, base);
    case GLINT_FIELD_SHAPE:
    case GLINT_FIELD_NAME: return GLINT_OK; /* the object reader's */
    }
    return GLINT_OK;
}

glint_status glint_load_mapping(struct glint_load *ld, uint32_t node,
                                const struct glint_section *sec, void *base, const char *disp)
{
    const struct glint_tnode *n = glint_load_node(ld, node);
    char keys[512], got[96], q[64];
    uint32_t k, v;
    size_t i;
    glint_status st;
    if (n->type != GLINT_TNODE_MAPPING) {
        key_list(sec, 0, keys, sizeof keys);
        glint_load_describe(ld, node, got, sizeof got);
        return glint_load_fail(ld, node, "%s must be a mapping (keys: %s), got %s.", disp, keys,
                               got);
    }
    /* every key is one of the table's (keys are scalars: load_tree.c) */
    for (k = n->first; k != 0; k = glint_load_node(ld, glint_load_node(ld, k)->next)->next) {
        const struct glint_tnode *kn = glint_load_node(ld, k);
        for (i = 0; i < sec->count; i++)
            if (strlen(sec->fields[i].key) == kn->len &&
                memcmp(sec->fields[i].key, glint_load_text(ld, k), kn->len) == 0)
                break;
        if (i == sec->count) {
            glint_load_quote(glint_load_text(ld, k), kn->len, q, sizeof q);
            key_list(sec, 0, keys, sizeof keys);
            return glint_load_fail(ld, k, "unknown key '%s' in %s (expected %s).", q, disp, keys);
        }
    }
    /* values in table order, so sections that refer to others (objects to
     * materials) find them whatever order the file has */
    for (i = 0; i < sec->count; i++) {
        v = glint_load_map_get(ld, node, sec->fields[i].key, NULL);
        if (v != 0 && (st = read_field(ld, v, &sec->fields[i], base)) != GLINT_OK) return st;
    }
    /* missing keys after the values, as a reader meets them (a file cut short
     * is reported where it was cut) */
    for (i = 0; i < sec->count; i++)
        if (sec->fields[i].required && glint_load_map_get(ld, node, sec->fields[i].key, NULL) == 0) {
            key_list(sec, 1, keys, sizeof keys);
            return glint_load_fail(ld, node, "missing required key '%s' in %s (required: %s).",
                                   sec->fields[i].key, disp, keys);
        }
    return sec->check ? sec->check(ld, node, base) : GLINT_OK;
}

/* ---- camera ------------------------------------------------------------------------------------ */

glint_status glint_load_check_camera(struct glint_load *ld, uint32_t node, void *base)
{
    const struct glint_camera *cam = &((struct glint_scene *)base)->camera;
    uint32_t look = glint_load_map_get(ld, node, "look_at", NULL);
    uint32_t pos = glint_load_map_get(ld, node, "position", NULL);
    uint32_t up_node = glint_load_map_get(ld, node, "up", NULL);
    glint_vec3 dir = glint_vec3_sub(cam->look_at, cam->position);
    struct glint_frame frame;
    /* view direction: nonzero and finite (look_at - position can overflow) */
    if (!(glint_vec3_max_abs(dir) > 0.0) || !glint_vec3_isfinite(dir))
        return glint_load_fail(ld, look ? look : pos ? pos : node,
                               "camera look_at must differ from position (and be a finite "
                               "distance from it).");
    /* up: nonzero and not parallel to the view direction (geom/frame.h, the one
     * frame and tolerance the renderer and the exporter use) */
    if (!glint_frame_look_at(cam->position, cam->look_at, cam->up, &frame))
        return glint_load_fail(ld, up_node ? up_node : look ? look : node,
                               "camera up must not be zero or parallel to the view direction "
                               "(look_at - position).");
    return GLINT_OK;
}

/* ---- lights and materials -------------------------------------------------------------------------- */

glint_status glint_load_lights(struct glint_load *ld, uint32_t node, void *base)
{
    struct glint_scene *s = base;
    const struct glint_tnode *n = glint_load_node(ld, node);
    char got[96], disp[32];
    uint32_t c;
    glint_status st;
    if (n->type != GLINT_TNODE_SEQUENCE) {
        glint_load_describe(ld, node, got, sizeof got);
        return glint_load_fail(ld, node, "lights must be a list, got %s.", got);
    }
    if (n->count == 0) return GLINT_OK;
    s->lights = calloc(n->count, sizeof *s->lights);
    if (s->lights == NULL) return glint_load_nomem(ld, node, "loading the lights");
    for (c = n->first; c != 0; c = glint_load_node(ld, c)->next) {
        struct glint_light *l = &s->lights[s->light_count];
        snprintf(disp, sizeof disp, "lights[%d]", s->light_count);
        glint_load_defaults(&glint_load_light, l);
        if ((st = glint_load_mapping(ld, c, &glint_load_light, l, disp)) != GLINT_OK) return st;
        s->light_count++;
    }
    return GLINT_OK;
}

glint_status glint_load_materials(struct glint_load *ld, uint32_t node, void *base)
{
    struct glint_scene *s = base;
    const struct glint_tnode *n = glint_load_node(ld, node);
    char got[96], q[64], disp[96];
    uint32_t k, v;
    glint_status st;
    if (n->type != GLINT_TNODE_MAPPING) {
        glint_load_describe(ld, node, got, sizeof got);
        return glint_load_fail(ld, node,
                               "materials must be a mapping from names to materials, got %s.", got);
    }
    if (n->count == 0) return GLINT_OK;
    s->materials = calloc(n->count / 2, sizeof *s->materials);
    if (s->materials == NULL) return glint_load_nomem(ld, node, "loading the materials");
    for (k = n->first; k != 0; k = glint_load_node(ld, v)->next) {
        const struct glint_tnode *kn = glint_load_node(ld, k);
        const char *name = glint_load_text(ld, k);
        struct glint_material *m = &s->materials[s->material_count];
        v = kn->next;
        glint_load_quote(name, kn->len, q, sizeof q);
        if (kn->len == 0) return glint_load_fail(ld, k, "a material name must not be empty.");
        if (kn->len >= GLINT_NAME_MAX)
            return glint_load_fail(ld, k, "material name '%s' is too long (at most %d bytes).", q,
                                   GLINT_NAME_MAX - 1);
        if (memchr(name, '\0', kn->len) != NULL)
            return glint_load_fail(ld, k, "material name '%s' contains a NUL byte.", q);
        snprintf(disp, sizeof disp, "material '%s'", q);
        if (glint_load_node(ld, v)->type != GLINT_TNODE_MAPPING) {
            glint_load_describe(ld, v, got, sizeof got);
            return glint_load_fail(ld, v, "%s must be a mapping of material keys, got %s.", disp,
                                   got);
        }
        glint_material_defaults(m);
        memcpy(m->name, name, kn->len + 1);
        s->material_count++;
        if ((st = glint_load_mapping(ld, v, &glint_load_material, m, disp)) != GLINT_OK) return st;
    }
    return GLINT_OK;
}

/* ---- objects ------------------------------------------------------------------------------------- */

/* Material names in sorted order, so each object's name is found in log time. */
struct name_ref {
    const char *name;
    int index;
};

static int name_ref_cmp(const void *a, const void *b)
{
    return strcmp(((const struct name_ref *)a)->name, ((const struct name_ref *)b)->name);
}

struct objects_ctx {
    struct glint_scene *s;
    struct name_ref *names; /* sorted */
    size_t cap;             /* of s->objects */
};

/* "defined: a, b, c" of the materials, for unknown-name messages. */
static void material_names(const struct glint_scene *s, char *buf, size_t size)
{
    size_t o;
    int i;
    if (s->material_count == 0) {
        snprintf(buf, size, "no materials are defined");
        return;
    }
    o = (size_t)snprintf(buf, size, "defined: ");
    for (i = 0; i < s->material_count && o < size; i++) {
        char q[64];
        glint_load_quote(s->materials[i].name, strlen(s->materials[i].name), q, sizeof q);
        o += (size_t)snprintf(buf + o, size - o, "%s%s", i ? ", " : "", q);
    }
}

/* The material named by the scalar at node (what says "material" or "fill"). */
static glint_status resolve(struct glint_load *ld, const struct objects_ctx *oc, uint32_t node,
                            const char *key, const char *what, int *out)
{
    const struct glint_tnode *n = glint_load_node(ld, node);
    struct name_ref probe, *hit = NULL;
    char got[96], names[512], q[64];
    if (n->type != GLINT_TNODE_SCALAR) {
        glint_load_describe(ld, node, got, sizeof got);
        return glint_load_fail(ld, node, "%s must be a name, got %s.", key, got);
    }
    if (n->len >= GLINT_NAME_MAX)
        return glint_load_fail(ld, node, "%s is too long (names have at most %d bytes).", key,
                               GLINT_NAME_MAX - 1);
    probe.name = glint_load_text(ld, node);
    if (oc->names != NULL && strlen(probe.name) == n->len)
        hit = bsearch(&probe, oc->names, (size_t)oc->s->material_count, sizeof probe,
                      name_ref_cmp);
    if (hit == NULL) {
        glint_load_quote(probe.name, n->len, q, sizeof q);
        material_names(oc->s, names, sizeof names);
        return glint_load_fail(ld, node, "unknown %s '%s' (%s).", what, q, names);
    }
    *out = hit->index;
    return GLINT_OK;
}

glint_status glint_load_shaped_mapping(struct glint_load *ld, uint32_t node,
                                       const struct glint_section *sec, void *base,
                                       const char *disp, const char *give,
                                       const struct glint_field **shape, uint32_t *key,
                                       uint32_t *value)
{
    uint32_t k;
    size_t i;
    glint_status st = glint_load_mapping(ld, node, sec, base, disp);
    *shape = NULL;
    if (st != GLINT_OK) return st;
    for (k = glint_load_node(ld, node)->first; k != 0;
         k = glint_load_node(ld, glint_load_node(ld, k)->next)->next) {
        const struct glint_tnode *kn = glint_load_node(ld, k);
        for (i = 0; i < sec->count; i++) {
            const struct glint_field *f = &sec->fields[i];
            if (f->type != GLINT_FIELD_SHAPE || strlen(f->key) != kn->len ||
                memcmp(f->key, glint_load_text(ld, k), kn->len) != 0)
                continue;
            if (*shape != NULL)
                return glint_load_fail(ld, k, "%s has two shapes (%s and %s); %s", disp,
                                       (*shape)->key, f->key, give);
            *shape = f;
            *key = k;
            *value = kn->next;
        }
    }
    if (*shape == NULL) return glint_load_fail(ld, node, "%s has no shape; %s", disp, give);
    return GLINT_OK;
}

/* Room for need objects in total (exactly: a sphere field of 1e6 is not doubled). */
static glint_status reserve(struct glint_load *ld, struct objects_ctx *oc, uint32_t node,
                            size_t need)
{
    struct glint_object *p;
    if (need > OBJECTS_MAX)
        return glint_load_fail(ld, node,
                               "the scene has more than %d objects (sphere fields included), "
                               "more than glint loads.",
                               OBJECTS_MAX);
    if (need <= oc->cap) return GLINT_OK;
    p = realloc(oc->s->objects, need * sizeof *p);
    if (p == NULL) return glint_load_nomem(ld, node, "loading the objects");
    oc->s->objects = p;
    oc->cap = need;
    return GLINT_OK;
}

/* A triangle's corners (and normals) go to the end of the scene's mesh of
 * its kind (meshes[0] without normals, meshes[1] with: count_solids made
 * room for every triangle entry in both). */
static glint_status read_triangle(struct glint_load *ld, struct glint_scene *s, uint32_t value,
                                  struct glint_object *o)
{
    struct glint_load_triangle t;
    struct glint_mesh *m;
    glint_status st;
    int k;
    glint_load_defaults(&glint_load_triangle_section, &t);
    t.has_normals = 0;
    st = glint_load_mapping(ld, value, &glint_load_triangle_section, &t, "triangle");
    if (st != GLINT_OK) return st;
    m = s->meshes[t.has_normals];
    o->shape.kind = GLINT_SHAPE_TRIANGLE;
    o->shape.triangle.mesh = m;
    for (k = 0; k < 3; k++) {
        o->shape.triangle.v[k] = m->point_count;
        if (t.has_normals) m->normals[m->point_count] = t.n[k];
        m->points[m->point_count++] = t.p[k];
    }
    s->objects[s->object_count++] = *o;
    return GLINT_OK;
}

/* A cone's record is allocated on its own (scene.cones), so growing the
 * array of pointers moves none that objects point at. */
static glint_status read_cone(struct glint_load *ld, struct glint_scene *s,
                              const struct glint_field *shape, uint32_t value,
                              struct glint_object *o)
{
    struct glint_cone **list, *c;
    glint_status st;
    list = realloc(s->cones, (size_t)(s->cone_count + 1) * sizeof *list);
    if (list == NULL) return glint_load_nomem(ld, value, "loading the cones");
    s->cones = list;
    if ((c = calloc(1, sizeof *c)) == NULL) return glint_load_nomem(ld, value, "loading the cones");
    list[s->cone_count++] = c;
    glint_load_defaults(shape->sub, c);
    if ((st = glint_load_mapping(ld, value, shape->sub, c, shape->key)) != GLINT_OK) return st;
    o->shape.kind = GLINT_SHAPE_CONE;
    o->shape.cone = c;
    s->objects[s->object_count++] = *o;
    return GLINT_OK;
}

static glint_status read_object(struct glint_load *ld, struct objects_ctx *oc, uint32_t node,
                                unsigned idx, uint32_t entries_left)
{
    struct glint_scene *s = oc->s;
    struct glint_object o;
    struct glint_sphere_field field;
    const struct glint_field *shape;
    uint32_t value = 0, key = 0, mat, fill, xf;
    char disp[32];
    void *base;
    glint_status st;
    memset(&o, 0, sizeof o);
    o.line = (int)glint_load_node(ld, node)->line + 1;
    o.col = (int)glint_load_node(ld, node)->col + 1;
    o.fill_material = -1;
    snprintf(disp, sizeof disp, "objects[%u]", idx);
    st = glint_load_shaped_mapping(ld, node, &glint_load_object, &o, disp,
                                   "give exactly one of sphere, plane, hollow_sphere, box, "
                                   "cylinder, triangle, cone, sphere_field, intersection, difference, "
                                   "union.",
                                   &shape, &key, &value);
    if (st != GLINT_OK) return st;
    mat = glint_load_map_get(ld, node, "material", NULL);
    if ((st = resolve(ld, oc, mat, "material", "material", &o.material)) != GLINT_OK) return st;
    if ((fill = glint_load_map_get(ld, node, "fill", NULL)) != 0) {
        if (shape->kind != GLINT_SHAPE_HOLLOW_SPHERE)
            return glint_load_fail(ld, fill, "fill is only allowed on hollow_sphere objects (it "
                                             "names the medium in the cavity).");
        if ((st = resolve(ld, oc, fill, "fill", "fill material", &o.fill_material)) != GLINT_OK)
            return st;
    }
    if (shape->kind == GLINT_SHAPE_FIELD) {
        glint_load_defaults(shape->sub, &field);
        if ((st = glint_load_mapping(ld, value, shape->sub, &field, shape->key)) != GLINT_OK)
            return st;
        st = reserve(ld, oc, value, (size_t)s->object_count + (size_t)field.count + entries_left);
        if (st != GLINT_OK) return st;
        glint_load_field_generate(&field, o.material, o.line, o.col, s->objects + s->object_count);
        s->object_count += field.count;
        return GLINT_OK;
    }
    /* transform: beside the shape is the CSG node's (a box or cylinder has its own) */
    if ((xf = glint_load_map_get(ld, node, "transform", NULL)) != 0 &&
        shape->kind != GLINT_SHAPE_CSG)
        return glint_load_fail(ld, xf,
                               "transform beside the shape is for CSG objects (intersection, "
                               "difference, union), not a %s; a box or cylinder takes transform: "
                               "inside its own mapping.",
                               shape->key);
    if (shape->kind == GLINT_SHAPE_CSG) {
        o.shape.kind = GLINT_SHAPE_CSG;
        st = glint_load_csg(ld, s, key, value, xf, &o.shape.csg);
        if (st != GLINT_OK) return st;
        s->objects[s->object_count++] = o;
        return GLINT_OK;
    }
    /* a box's or cylinder's keys go to the scene's next record of its kind
     * (room for every one was made before the first object: count_solids),
     * the other shapes' to the object itself */
    if (shape->kind == GLINT_SHAPE_TRIANGLE) return read_triangle(ld, s, value, &o);
    if (shape->kind == GLINT_SHAPE_CONE) return read_cone(ld, s, shape, value, &o);
    base = &o;
    if (shape->kind == GLINT_SHAPE_BOX) base = &s->boxes[s->box_count];
    if (shape->kind == GLINT_SHAPE_CYLINDER) base = &s->cylinders[s->cylinder_count];
    glint_load_defaults(shape->sub, base);
    if ((st = glint_load_mapping(ld, value, shape->sub, base, shape->key)) != GLINT_OK) return st;
    o.shape.kind = (enum glint_shape_kind)shape->kind;
    if (shape->kind == GLINT_SHAPE_BOX) o.shape.box = &s->boxes[s->box_count++];
    if (shape->kind == GLINT_SHAPE_CYLINDER) o.shape.cylinder = &s->cylinders[s->cylinder_count++];
    s->objects[s->object_count++] = o;
    return GLINT_OK;
}

/* Allocates the scene's box and cylinder records at their final size before any
 * object points into them, so no realloc moves them: one for each entry with a
 * box (cylinder) key. An entry with two shapes is counted for both and refused
 * later; the arrays are then only a little too long, and freed with the scene. */
static glint_status count_solids(struct glint_load *ld, struct glint_scene *s, uint32_t node)
{
    size_t boxes = 0, cylinders = 0, triangles = 0;
    uint32_t c;
    int k;
    for (c = glint_load_node(ld, node)->first; c != 0; c = glint_load_node(ld, c)->next) {
        if (glint_load_node(ld, c)->type != GLINT_TNODE_MAPPING) continue;
        boxes += glint_load_map_get(ld, c, "box", NULL) != 0;
        cylinders += glint_load_map_get(ld, c, "cylinder", NULL) != 0;
        triangles += glint_load_map_get(ld, c, "triangle", NULL) != 0;
    }
    if (triangles > 0) { /* meshes[0] plain, meshes[1] with normals */
        if ((s->meshes = calloc(2, sizeof *s->meshes)) == NULL)
            return glint_load_nomem(ld, node, "loading the triangles");
        for (k = 0; k < 2; k++) {
            struct glint_mesh *m = calloc(1, sizeof *m);
            if (m == NULL) return glint_load_nomem(ld, node, "loading the triangles");
            s->meshes[s->mesh_count++] = m;
            m->points = malloc(3 * triangles * sizeof *m->points);
            if (k == 1) m->normals = malloc(3 * triangles * sizeof *m->normals);
            if (m->points == NULL || (k == 1 && m->normals == NULL))
                return glint_load_nomem(ld, node, "loading the triangles");
        }
    }
    if (boxes > 0 && (s->boxes = calloc(boxes, sizeof *s->boxes)) == NULL)
        return glint_load_nomem(ld, node, "loading the boxes");
    if (cylinders > 0 && (s->cylinders = calloc(cylinders, sizeof *s->cylinders)) == NULL)
        return glint_load_nomem(ld, node, "loading the cylinders");
    return GLINT_OK;
}

glint_status glint_load_objects(struct glint_load *ld, uint32_t node, void *base)
{
    struct objects_ctx oc = {base, NULL, 0};
    const struct glint_tnode *n = glint_load_node(ld, node);
    char got[96];
    uint32_t c, left = n->count;
    unsigned idx = 0;
    glint_status st = GLINT_OK;
    int i;
    if (n->type != GLINT_TNODE_SEQUENCE) {
        glint_load_describe(ld, node, got, sizeof got);
        return glint_load_fail(ld, node, "objects must be a list, got %s.", got);
    }
    if (n->count == 0)
        return glint_load_fail(ld, node, "objects is empty; a scene needs at least one object.");
    if ((st = count_solids(ld, oc.s, node)) != GLINT_OK) return st;
    if (oc.s->material_count > 0) {
        oc.names = malloc((size_t)oc.s->material_count * sizeof *oc.names);
        if (oc.names == NULL) return glint_load_nomem(ld, node, "loading the objects");
        for (i = 0; i < oc.s->material_count; i++) {
            oc.names[i].name = oc.s->materials[i].name;
            oc.names[i].index = i;
        }
        qsort(oc.names, (size_t)oc.s->material_count, sizeof *oc.names, name_ref_cmp);
    }
    st = reserve(ld, &oc, node, n->count);
    for (c = n->first; c != 0 && st == GLINT_OK; c = glint_load_node(ld, c)->next)
        st = read_object(ld, &oc, c, idx++, --left);
    free(oc.names);
    return st;
}

/* ---- entry points ------------------------------------------------------------------------------------ */

glint_status glint_scene_load_string(const char *text, size_t length, const char *name,
                                     struct glint_scene **out, struct glint_error *err)
{
    struct glint_load ld;
    struct glint_scene *s = NULL;
    glint_status st;
    *out = NULL;
    glint_error_clear(err);
    memset(&ld, 0, sizeof ld);
    ld.name = name ? name : "<string>";
    ld.err = err;
    if (text == NULL) length = 0;
    st = glint_load_tree_build(&ld, text ? text : "", length);
    if (st == GLINT_OK) {
        s = malloc(sizeof *s);
        if (s == NULL) st = glint_load_nomem(&ld, 0, "loading the scene");
    }
    if (st == GLINT_OK) {
        glint_scene_defaults(s);
        snprintf(s->path, sizeof s->path, "%s", ld.name);
        st = glint_load_mapping(&ld, ld.tree.root, &glint_load_top, s, glint_load_top.name);
    }
    glint_load_tree_free(&ld.tree);
    if (st != GLINT_OK) {
        glint_scene_destroy(s);
        return st;
    }
    *out = s;
    return GLINT_OK;
}

glint_status glint_scene_load(const char *path, struct glint_scene **out,
                              struct glint_error *err)
{
    char *text = NULL;
    size_t len = 0, plen;
    struct glint_error io;
    const char *reason;
    glint_status st;
    *out = NULL;
    glint_error_clear(err);
    if (path == NULL || path[0] == '\0')
        return glint_error_set(err, GLINT_EIO, "<none>:1:1: no scene file was given.");
    glint_error_clear(&io);
    st = glint_fileio_read_all(path, &text, &len, &io);
    if (st != GLINT_OK) {
        /* fileio says "path: reason"; scene errors say "path:1:1: reason" */
        plen = strlen(path);
        reason = io.message;
        if (strncmp(reason, path, plen) == 0 && strncmp(reason + plen, ": ", 2) == 0)
            reason += plen + 2;
        return glint_error_set(err, st, "%s:1:1: %s", path, reason);
    }
    st = glint_load_is_nff(path) ? glint_scene_load_nff_string(text, len, path, out, err)
                                 : glint_scene_load_string(text, len, path, out, err);
    free(text);
    return st;
}
