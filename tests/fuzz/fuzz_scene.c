/* libFuzzer harness for the scene loader: glint_scene_load_string on arbitrary
 * bytes (not NUL-terminated, so an over-read shows under AddressSanitizer).
 * Beyond "does not crash", it checks the loader's contract (scene/scene.h):
 *   - failure: *out is NULL and the message starts with "NAME:LINE:COL: ";
 *   - success: every index is in range and every value the tracer relies on is
 *     finite and in its documented range;
 * and then uses the scene the way the CLI does: effect analysis, the media check,
 * the POV-Ray export (to memory), and a render of at most 4 x 3 pixels, depth 3,
 * whose image must be finite (and, with GLINT_FUZZ_STRICT=1, in which the tracer
 * must not have replaced any non-finite value: stats.nonfinite == 0).
 * Any violation aborts, which libFuzzer reports as a crash.
 * The same file builds without libFuzzer into the regression driver (see
 * fuzz_main.c), which replays every input kept in tests/fuzz/regress/. */
#include <math.h>
#include <stdint.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

#include "geom/csg.h"
#include "povray/export.h"
#include "render/render.h"
#include "scene/effects.h"
#include "scene/scene.h"

/* The loader under test and the name it is given: the YAML loader here;
 * fuzz_nff.c defines both for the NFF reader and includes this file. */
#ifndef FUZZ_LOAD
#define FUZZ_LOAD glint_scene_load_string
#define FUZZ_NAME "fuzz.yaml"
#endif

/* The render of each accepted scene: small enough for thousands of inputs per
 * second, big enough that the camera rays leave the centre (4 x 3 pixels). */
#define FUZZ_RENDER_WIDTH 4
#define FUZZ_RENDER_HEIGHT 3
/* Recursion capped at 3 generations: 2^3 branches per pixel at most. */
#define FUZZ_RENDER_MAX_DEPTH 3

static void violation(const char *what, const char *detail)
{
    fprintf(stderr, "glint fuzz_scene: contract violated: %s%s%s\n", what,
            detail ? ": " : "", detail ? detail : "");
    abort();
}

static int finite3(glint_vec3 v)
{
    return isfinite(v.x) && isfinite(v.y) && isfinite(v.z);
}

static int nonneg3(glint_vec3 v)
{
    return v.x >= 0.0 && v.y >= 0.0 && v.z >= 0.0;
}

/* "NAME:LINE:COL: " with LINE, COL >= 1 */
static void check_message(const char *name, const char *msg)
{
    size_t n = strlen(name);
    const char *p;
    long line, col;
    char *end;
    if (strncmp(msg, name, n) != 0 || msg[n] != ':') violation("message without the file name", msg);
    p = msg + n + 1;
    line = strtol(p, &end, 10);
    if (end == p || *end != ':' || line < 1) violation("message without a line", msg);
    p = end + 1;
    col = strtol(p, &end, 10);
    if (end == p || *end != ':' || col < 1) violation("message without a column", msg);
    if (end[1] != ' ' || end[2] == '\0') violation("message without text", msg);
}

/* A CSG node as the loader may leave it (geom/csg.h): 2..8 members of closed
 * kinds (planes outside unions), each nested node held by the scene, within
 * the depth limit, transforms valid. */
static void check_csg(const struct glint_scene *s, const struct glint_csg *c, int depth)
{
    int k, i, held;
    if (depth > GLINT_CSG_DEPTH_MAX) violation("CSG nested too deep", NULL);
    if (c->count < 2 || c->count > GLINT_CSG_MEMBERS_MAX) violation("CSG member count", NULL);
    if (c->has_xf && !glint_transform_valid(&c->xf)) violation("CSG transform not valid", NULL);
    for (k = 0; k < c->count; k++) {
        const struct glint_shape *m = &c->members[k];
        switch (m->kind) {
        case GLINT_SHAPE_SPHERE:
            if (!(m->sphere.radius > 0.0) || !finite3(m->sphere.center))
                violation("bad CSG sphere", NULL);
            break;
        case GLINT_SHAPE_PLANE:
            if (c->op == GLINT_CSG_UNION) violation("plane in a CSG union", NULL);
            break;
        case GLINT_SHAPE_BOX:
            if (m->box != &c->store[k].box || !glint_transform_valid(&m->box->xf))
                violation("bad CSG box", NULL);
            break;
        case GLINT_SHAPE_CYLINDER:
            if (m->cylinder != &c->store[k].cylinder || !glint_transform_valid(&m->cylinder->xf))
                violation("bad CSG cylinder", NULL);
            break;
        case GLINT_SHAPE_CSG:
            for (i = 0, held = 0; i < s->csg_count; i++) held |= s->csgs[i] == m->csg;
            if (!held) violation("nested CSG record not held by the scene", NULL);
            check_csg(s, m->csg, depth + 1);
            break;
        default: violation("open shape in a CSG node", NULL);
        }
    }
}

static void check_scene(const struct glint_scene *s)
{
    int k, boxes = 0, cylinders = 0;
    const struct glint_render_settings *st = &s->settings;
    if (st->width < 1 || st->height < 1) violation("empty image accepted", NULL);
    if (st->max_depth < 0 || st->spp < 1) violation("depth or spp out of range", NULL);
    if (!(st->threshold >= 0.0 && st->threshold <= 1.0)) violation("threshold out of range", NULL);
    if (st->offset == GLINT_OFFSET_FIXED && !(st->offset_eps > 0.0 && isfinite(st->offset_eps)))
        violation("offset_eps out of range", NULL);
    if (!finite3(s->camera.position) || !finite3(s->camera.look_at) || !finite3(s->camera.up))
        violation("non-finite camera", NULL);
    if (!(s->camera.fov_deg > 0.0 && s->camera.fov_deg < 180.0)) violation("fov out of range", NULL);
    if (!finite3(s->background) || !nonneg3(s->background)) violation("bad background", NULL);
    if (s->object_count < 1 || s->objects == NULL) violation("scene without objects", NULL);
    if (s->material_count < 0 || s->light_count < 0) violation("negative counts", NULL);
    for (k = 0; k < s->material_count; k++) {
        const struct glint_material *m = &s->materials[k];
        if (!finite3(m->ka) || !finite3(m->kd) || !finite3(m->ks) || !nonneg3(m->ka) ||
            !nonneg3(m->kd) || !nonneg3(m->ks))
            violation("bad material colour", m->name);
        if (!(m->reflect >= 0.0 && m->refract >= 0.0 && m->reflect + m->refract <= 1.0 + 1e-12))
            violation("reflect/refract out of range", m->name);
        if (!(m->ior > 0.0) || !isfinite(m->ior)) violation("ior out of range", m->name);
        if (!finite3(m->absorption) || !nonneg3(m->absorption))
            violation("bad absorption", m->name);
        if (!isfinite(m->shininess) || m->shininess < 0.0) violation("bad shininess", m->name);
        if (m->has_checker && !(m->checker.size > 0.0 && isfinite(m->checker.size)))
            violation("bad checker size", m->name);
        if (memchr(m->name, '\0', sizeof m->name) == NULL) violation("unterminated name", NULL);
    }
    for (k = 0; k < s->object_count; k++) {
        const struct glint_object *o = &s->objects[k];
        if (o->material < 0 || o->material >= s->material_count)
            violation("object material index out of range", NULL);
        if (o->fill_material < -1 || o->fill_material >= s->material_count)
            violation("fill material index out of range", NULL);
        if (o->line < 1 || o->col < 1) violation("object without a position", NULL);
        switch (o->shape.kind) {
        case GLINT_SHAPE_HOLLOW_SPHERE: {
            const struct glint_shell *sh = &o->shape.shell;
            if (!(sh->thickness > 0.0 && sh->thickness < sh->radius))
                violation("thickness out of range", NULL);
            if (!finite3(sh->center) || !(sh->radius > 0.0) || !isfinite(sh->radius))
                violation("bad sphere", NULL);
            break;
        }
        case GLINT_SHAPE_SPHERE:
            if (!finite3(o->shape.sphere.center) || !(o->shape.sphere.radius > 0.0) ||
                !isfinite(o->shape.sphere.radius))
                violation("bad sphere", NULL);
            break;
        case GLINT_SHAPE_PLANE:
            if (!finite3(o->shape.plane.normal) || !isfinite(o->shape.plane.offset) ||
                fabs(glint_vec3_length(o->shape.plane.normal) - 1.0) > 1e-12)
                violation("bad plane", NULL);
            break;
        case GLINT_SHAPE_BOX: {
            const struct glint_box *b = o->shape.box;
            /* the scene's records, one per box object, in object order */
            if (boxes >= s->box_count || b != &s->boxes[boxes++])
                violation("box not held by the scene", NULL);
            if (!finite3(b->lo) || !finite3(b->hi) || !(b->lo.x < b->hi.x) ||
                !(b->lo.y < b->hi.y) || !(b->lo.z < b->hi.z))
                violation("bad box", NULL);
            if (!glint_transform_valid(&b->xf)) violation("box transform not valid", NULL);
            break;
        }
        case GLINT_SHAPE_CYLINDER: {
            const struct glint_cylinder *c = o->shape.cylinder;
            if (cylinders >= s->cylinder_count || c != &s->cylinders[cylinders++])
                violation("cylinder not held by the scene", NULL);
            if (!finite3(c->base) || !finite3(c->apex) || !(c->radius > 0.0) ||
                !isfinite(c->radius) ||
                !(glint_vec3_length(glint_vec3_sub(c->apex, c->base)) > 0.0))
                violation("bad cylinder", NULL);
            if (!glint_transform_valid(&c->xf)) violation("cylinder transform not valid", NULL);
            break;
        }
        case GLINT_SHAPE_CSG: {
            struct glint_bounds bb;
            int i, held = 0;
            for (i = 0; i < s->csg_count; i++) held |= s->csgs[i] == o->shape.csg;
            if (!held) violation("CSG record not held by the scene", NULL);
            check_csg(s, o->shape.csg, 1);
            if (!glint_shape_bounds(&o->shape, &bb)) violation("unbounded CSG object", NULL);
            break;
        }
        case GLINT_SHAPE_TRIANGLE: {
            const struct glint_triangle *t = &o->shape.triangle;
            int i, held = 0;
            for (i = 0; i < s->mesh_count; i++) held |= s->meshes[i] == t->mesh;
            if (!held) violation("triangle mesh not held by the scene", NULL);
            for (i = 0; i < 3; i++) {
                if (t->v[i] < 0 || t->v[i] >= t->mesh->point_count)
                    violation("triangle vertex index out of range", NULL);
                if (!finite3(t->mesh->points[t->v[i]])) violation("bad triangle vertex", NULL);
                if (t->mesh->normals && !finite3(t->mesh->normals[t->v[i]]))
                    violation("bad vertex normal", NULL);
            }
            break;
        }
        case GLINT_SHAPE_CONE: {
            const struct glint_cone *c = o->shape.cone;
            int i, held = 0;
            for (i = 0; i < s->cone_count; i++) held |= s->cones[i] == c;
            if (!held) violation("cone not held by the scene", NULL);
            if (!finite3(c->base) || !finite3(c->apex) || !(c->r0 >= 0.0 && c->r1 >= 0.0) ||
                !(c->r0 > 0.0 || c->r1 > 0.0) ||
                !(glint_vec3_length(glint_vec3_sub(c->apex, c->base)) > 0.0))
                violation("bad cone", NULL);
            break;
        }
        default: violation("unknown shape kind", NULL);
        }
    }
    if (boxes != s->box_count || cylinders != s->cylinder_count)
        violation("box or cylinder records without an object", NULL);
    for (k = 0; k < s->light_count; k++)
        if (!finite3(s->lights[k].position) || !finite3(s->lights[k].color) ||
            !nonneg3(s->lights[k].color))
            violation("bad light", NULL);
}

static void use_scene(const struct glint_scene *s)
{
    struct glint_render_options opt;
    struct glint_image img;
    struct glint_stats stats;
    struct glint_error err;
    char *pov = NULL;
    size_t pov_len = 0;
    long long i;

    (void)glint_effects_analyze(s, &s->settings);
    glint_error_clear(&err);
    if (glint_effects_check_media(s, &err) != GLINT_OK) {
        check_message(FUZZ_NAME, err.message);
        return; /* the CLI refuses such a scene before rendering */
    }
    glint_error_clear(&err);
    if (glint_povray_export_string(s, &s->settings, &pov, &pov_len, NULL, &err) == GLINT_OK) {
        if (pov == NULL || strlen(pov) != pov_len) violation("export length mismatch", NULL);
    }
    free(pov);

    glint_render_options_init(&opt, s);
    opt.settings.width = FUZZ_RENDER_WIDTH;
    opt.settings.height = FUZZ_RENDER_HEIGHT;
    if (opt.settings.max_depth > FUZZ_RENDER_MAX_DEPTH) opt.settings.max_depth = FUZZ_RENDER_MAX_DEPTH;
    opt.settings.spp = 1;
    opt.threads = 1;
    glint_error_clear(&err);
    if (glint_render(s, &opt, &img, &stats, &err) != GLINT_OK) return;
    for (i = 0; i < (long long)FUZZ_RENDER_WIDTH * FUZZ_RENDER_HEIGHT * 3; i++)
        if (!isfinite(img.rgb[i])) violation("non-finite pixel", NULL);
    glint_image_destroy(&img);
    /* Values the tracer had to replace (a NaN weight, a colour beyond FLT_MAX) came
     * from scenes whose numbers were finite but absurd (ior 1e200, a colour of 1e51);
     * the loader now refuses those (magnitude limits), so any left are new findings.
     * Counted, and fatal with GLINT_FUZZ_STRICT=1, which is how such inputs are
     * hunted (docs/hard-cases.md lists them). */
    if (stats.nonfinite != 0) {
        static int strict = -1;
        if (strict < 0) {
            const char *e = getenv("GLINT_FUZZ_STRICT");
            strict = e != NULL && strcmp(e, "1") == 0;
        }
        if (strict) {
            char n[64];
            snprintf(n, sizeof n, "%llu values", (unsigned long long)stats.nonfinite);
            violation("non-finite values while rendering", n);
        }
    }
}

int LLVMFuzzerTestOneInput(const uint8_t *data, size_t size);

int LLVMFuzzerTestOneInput(const uint8_t *data, size_t size)
{
    struct glint_scene *s = (struct glint_scene *)&s; /* must be overwritten */
    struct glint_error err;
    glint_status st;
    glint_error_clear(&err);
    st = FUZZ_LOAD((const char *)data, size, FUZZ_NAME, &s, &err);
    if (st == GLINT_OK) {
        if (s == NULL) violation("success without a scene", NULL);
        check_scene(s);
        use_scene(s);
        glint_scene_destroy(s);
    } else {
        if (s != NULL) violation("failure with a scene", err.message);
        if (st != GLINT_EINVALID && st != GLINT_EIO) violation("unexpected status", err.message);
        if (memchr(err.message, '\0', sizeof err.message) == NULL)
            violation("unterminated message", NULL);
        check_message(FUZZ_NAME, err.message);
    }
    return 0;
}
