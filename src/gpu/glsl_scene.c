/* glint GLSL back end: what the GLSL path supports, and the scene as the shader's
 * buffer (gpu/glsl_layout.h). */
#include <stdlib.h>
#include <string.h>

#include "gpu/glsl_gen.h"
#include "gpu/glsl_layout.h"
#include "render/camera.h"
#include "render/media.h"
#include "scene/effects.h"

/* What the shader does not model beyond the shapes: the light's polarization, the
 * spectrum, and the additive combination of NFF's materials. Each would otherwise
 * render as the averaged, RGB, course-combined image without a word. */
static glint_status check_model(const struct glint_scene *scene,
                                const struct glint_render_settings *settings,
                                struct glint_error *err)
{
    int k;
    if (settings->polarization == GLINT_POLARIZATION_STOKES || scene->polarizer.present)
        return glint_error_set(err, GLINT_EINVALID,
                               "%s: the GLSL back end traces unpolarized light only "
                               "(render.polarization: stokes and camera.polarizer are not "
                               "supported); use --backend c.",
                               scene->path);
    if (settings->dispersion == GLINT_DISPERSION_SPECTRAL && glint_effects_dispersive(scene))
        return glint_error_set(err, GLINT_EINVALID,
                               "%s: the GLSL back end renders in RGB only (a dispersive ior "
                               "needs the spectral render; render.dispersion: rgb takes every "
                               "index at the d line); use --backend c.",
                               scene->path);
    for (k = 0; k < scene->material_count; k++)
        if (scene->materials[k].combine != GLINT_COMBINE_COURSE)
            return glint_error_set(err, GLINT_EINVALID,
                                   "%s: the GLSL back end combines the terms as the course "
                                   "does; material '%s' has combine: additive; use --backend c.",
                                   scene->path, scene->materials[k].name);
    return GLINT_OK;
}

glint_status glint_gpu_glsl_check(const struct glint_scene *scene,
                                  const struct glint_render_settings *settings,
                                  struct glint_error *err)
{
    int k;
    for (k = 0; k < scene->object_count; k++) {
        const struct glint_object *ob = &scene->objects[k];
        enum glint_shape_kind kind = ob->shape.kind;
        if (kind != GLINT_SHAPE_SPHERE && kind != GLINT_SHAPE_PLANE &&
            kind != GLINT_SHAPE_HOLLOW_SPHERE)
            return glint_error_set(err, GLINT_EINVALID,
                                   "%s:%d:%d: the GLSL back end does not support the shape '%s' "
                                   "(only sphere, plane and hollow_sphere); render this scene "
                                   "with --backend c.",
                                   scene->path, ob->line, ob->col, glint_shape_name(kind));
    }
    if (settings->spp != 1)
        return glint_error_set(err, GLINT_EINVALID,
                               "%s: the GLSL back end traces one sample per pixel, the settings "
                               "ask for %d; use --spp 1 or --backend c.",
                               scene->path, settings->spp);
    if (settings->arithmetic != GLINT_ARITHMETIC_COMPENSATED)
        return glint_error_set(err, GLINT_EINVALID,
                               "%s: the GLSL back end mirrors the compensated optics only "
                               "(render.arithmetic: plain is not supported); use --backend c.",
                               scene->path);
    return check_model(scene, settings, err);
}

static void put3(double *b, int at, glint_vec3 v)
{
    b[at] = v.x;
    b[at + 1] = v.y;
    b[at + 2] = v.z;
}

static void pack_object(double *b, const struct glint_object *ob)
{
    const struct glint_shape *s = &ob->shape;
    b[GLINT_OB_KIND] = (double)s->kind;
    b[GLINT_OB_MATERIAL] = (double)ob->material;
    b[GLINT_OB_FILL] = (double)ob->fill_material;
    if (s->kind == GLINT_SHAPE_PLANE) {
        put3(b, GLINT_OB_VEC, s->plane.normal);
        b[GLINT_OB_RADIUS] = s->plane.offset;
    } else if (s->kind == GLINT_SHAPE_HOLLOW_SPHERE) {
        put3(b, GLINT_OB_VEC, s->shell.center);
        b[GLINT_OB_RADIUS] = s->shell.radius;
        b[GLINT_OB_THICKNESS] = s->shell.thickness;
    } else {
        put3(b, GLINT_OB_VEC, s->sphere.center);
        b[GLINT_OB_RADIUS] = s->sphere.radius;
    }
}

static void pack_material(double *b, const struct glint_material *m)
{
    put3(b, GLINT_MA_KA, m->ka);
    put3(b, GLINT_MA_KD, m->kd);
    put3(b, GLINT_MA_KS, m->ks);
    b[GLINT_MA_SHININESS] = m->shininess;
    b[GLINT_MA_REFLECT] = m->reflect;
    b[GLINT_MA_REFRACT] = m->refract;
    b[GLINT_MA_IOR] = m->ior;
    put3(b, GLINT_MA_ABSORPTION, m->absorption);
    b[GLINT_MA_FRESNEL] = (double)m->fresnel;
    b[GLINT_MA_HAS_CHECKER] = m->has_checker ? 1.0 : 0.0;
    put3(b, GLINT_MA_CHECKER_A, m->checker.a);
    put3(b, GLINT_MA_CHECKER_B, m->checker.b);
    b[GLINT_MA_CHECKER_SIZE] = m->checker.size;
}

/* The header: camera basis, settings, counts, the record offsets, the camera's media. */
static glint_status pack_header(const struct glint_scene *scene,
                                const struct glint_render_settings *s, unsigned effects,
                                double *b, struct glint_error *err)
{
    struct glint_camera_basis cam;
    struct glint_medium_stack media;
    glint_status st = glint_camera_setup(&scene->camera, s->width, s->height, &cam, err);
    int k;
    if (st != GLINT_OK) return st;
    media.count = 0;
    if (effects & (GLINT_EFFECT_REFRACTION | GLINT_EFFECT_ABSORPTION)) {
        if ((st = glint_effects_check_depth(scene, err)) != GLINT_OK) return st;
        if ((st = glint_media_at(scene, scene->camera.position, &media, err)) != GLINT_OK)
            return st;
    }
    put3(b, GLINT_SC_CAM_ORIGIN, cam.origin);
    put3(b, GLINT_SC_CAM_DIR, cam.dir);
    put3(b, GLINT_SC_CAM_RIGHT, cam.right);
    put3(b, GLINT_SC_CAM_UP, cam.up);
    b[GLINT_SC_WIDTH] = (double)s->width;
    b[GLINT_SC_HEIGHT] = (double)s->height;
    put3(b, GLINT_SC_BACKGROUND, scene->background);
    b[GLINT_SC_AMBIENT_IOR] = scene->ambient_ior;
    b[GLINT_SC_OFFSET_MODE] = (double)s->offset;
    b[GLINT_SC_OFFSET_EPS] = s->offset_eps;
    b[GLINT_SC_OBJECT_COUNT] = (double)scene->object_count;
    b[GLINT_SC_LIGHT_COUNT] = (double)scene->light_count;
    b[GLINT_SC_THRESHOLD] = s->threshold;
    b[GLINT_SC_EFFECTS] = (double)effects;
    b[GLINT_SC_SHADOW_MODE] = (double)s->shadows;
    b[GLINT_SC_OBJECTS] = GLINT_SC_HEADER_SIZE;
    b[GLINT_SC_MATERIALS] = GLINT_SC_HEADER_SIZE + scene->object_count * GLINT_SC_OBJECT_STRIDE;
    b[GLINT_SC_LIGHTS] = b[GLINT_SC_MATERIALS] + scene->material_count * GLINT_SC_MATERIAL_STRIDE;
    b[GLINT_SC_CAMERA_MEDIA] = (double)media.count;
    for (k = 0; k < media.count; k++) {
        b[GLINT_SC_CAMERA_MEDIA + 1 + 2 * k] = (double)media.e[k].object;
        b[GLINT_SC_CAMERA_MEDIA + 2 + 2 * k] = (double)media.e[k].material;
    }
    return GLINT_OK;
}

glint_status glint_gpu_glsl_pack(const struct glint_scene *scene,
                                 const struct glint_render_settings *settings, double **data,
                                 size_t *count, struct glint_error *err)
{
    unsigned effects = glint_effects_analyze(scene, settings);
    size_t n = GLINT_SC_HEADER_SIZE + (size_t)scene->object_count * GLINT_SC_OBJECT_STRIDE +
               (size_t)scene->material_count * GLINT_SC_MATERIAL_STRIDE +
               (size_t)scene->light_count * GLINT_SC_LIGHT_STRIDE;
    double *b;
    glint_status st;
    int k;
    *data = NULL;
    *count = 0;
    if ((st = glint_gpu_glsl_check(scene, settings, err)) != GLINT_OK) return st;
    b = calloc(n, sizeof *b);
    if (b == NULL) return glint_error_set(err, GLINT_ENOMEM, "Not enough memory for the scene buffer.");
    if ((st = pack_header(scene, settings, effects, b, err)) != GLINT_OK) {
        free(b);
        return st;
    }
    for (k = 0; k < scene->object_count; k++)
        pack_object(b + (size_t)b[GLINT_SC_OBJECTS] + (size_t)k * GLINT_SC_OBJECT_STRIDE,
                    &scene->objects[k]);
    for (k = 0; k < scene->material_count; k++)
        pack_material(b + (size_t)b[GLINT_SC_MATERIALS] + (size_t)k * GLINT_SC_MATERIAL_STRIDE,
                      &scene->materials[k]);
    for (k = 0; k < scene->light_count; k++) {
        double *l = b + (size_t)b[GLINT_SC_LIGHTS] + (size_t)k * GLINT_SC_LIGHT_STRIDE;
        put3(l, 0, scene->lights[k].position);
        put3(l, 3, scene->lights[k].color);
    }
    *data = b;
    *count = n;
    return GLINT_OK;
}
