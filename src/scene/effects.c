/* glint effect analysis: a scene calls for an effect when some object, light or
 * setting can make it change a pixel. The tracer skips every code path whose effect
 * is absent, so this analysis must never leave out an effect that matters: the
 * effects test renders each scene with this mask and with every effect forced on
 * and requires bit-identical images. */
#include "scene/effects.h"

#include <stddef.h>

static const char *const effect_names[GLINT_EFFECT_COUNT] = {
    "direct",  "shadows",      "reflection", "refraction",   "fresnel",
    "absorption", "nested_media", "texture",  "antialiasing", "adaptive_depth"};

const char *glint_effect_name(unsigned effect_bit)
{
    int k;
    for (k = 0; k < GLINT_EFFECT_COUNT; k++)
        if (effect_bit == (1u << k)) return effect_names[k];
    return NULL;
}

static int is_used(const struct glint_scene *scene, int material)
{
    int k;
    for (k = 0; k < scene->object_count; k++)
        if (scene->objects[k].material == material || scene->objects[k].fill_material == material)
            return 1;
    return 0;
}

unsigned glint_effects_analyze(const struct glint_scene *scene,
                               const struct glint_render_settings *settings)
{
    unsigned e = 0;
    int k, refractive_objects = 0, has_fill = 0, camera_in_medium = 0;
    for (k = 0; k < scene->material_count; k++) {
        const struct glint_material *m = &scene->materials[k];
        if (!is_used(scene, k)) continue;
        if (m->reflect + m->refract < 1.0) e |= GLINT_EFFECT_DIRECT;
        if (m->reflect > 0.0) e |= GLINT_EFFECT_REFLECTION;
        if (m->refract > 0.0) {
            /* refraction brings reflection with it: total internal reflection */
            e |= GLINT_EFFECT_REFRACTION | GLINT_EFFECT_REFLECTION;
            if (m->fresnel != GLINT_FRESNEL_NONE) e |= GLINT_EFFECT_FRESNEL;
        }
        if (m->absorption.x > 0.0 || m->absorption.y > 0.0 || m->absorption.z > 0.0)
            e |= GLINT_EFFECT_ABSORPTION;
        if (m->has_checker) e |= GLINT_EFFECT_TEXTURE;
    }
    for (k = 0; k < scene->object_count; k++) {
        const struct glint_object *ob = &scene->objects[k];
        if (scene->materials[ob->material].refract > 0.0) refractive_objects++;
        if (ob->kind == GLINT_SHAPE_HOLLOW_SPHERE && ob->fill_material >= 0) has_fill = 1;
    }
    (void)camera_in_medium;
    /* media inside media: a filled shell, or two refractive objects (one may sit in
     * the other or the camera may look through both) */
    if ((e & GLINT_EFFECT_REFRACTION) && (has_fill || refractive_objects > 1))
        e |= GLINT_EFFECT_NESTED_MEDIA;
    if (scene->light_count > 0 && (e & GLINT_EFFECT_DIRECT)) e |= GLINT_EFFECT_SHADOWS;
    if (settings->spp > 1) e |= GLINT_EFFECT_ANTIALIASING;
    if (settings->threshold > 0.0 && (e & (GLINT_EFFECT_REFLECTION | GLINT_EFFECT_REFRACTION)))
        e |= GLINT_EFFECT_ADAPTIVE_DEPTH;
    return e;
}
