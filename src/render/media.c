/* glint media: the medium stack (see media.h). */
#include "render/media.h"

#include <string.h>

#include "scene/effects.h"

static void push(struct glint_medium_stack *m, int object, int material, uint64_t *overflow)
{
    if (m->count >= GLINT_MEDIUM_STACK_MAX) {
        (*overflow)++;
        return;
    }
    m->e[m->count].object = object;
    m->e[m->count].material = material;
    m->count++;
}

void glint_media_cross(const struct glint_scene *scene, const struct glint_medium_stack *in,
                       int object, int surface, bool entering, struct glint_medium_stack *out,
                       uint64_t *medium_ops, uint64_t *overflow)
{
    const struct glint_object *ob = &scene->objects[object];
    int k, material;
    *out = *in;
    (*medium_ops)++;
    /* leave the region of this object the ray was in */
    for (k = out->count - 1; k >= 0; k--) {
        if (out->e[k].object == object) {
            memmove(&out->e[k], &out->e[k + 1],
                    (size_t)(out->count - 1 - k) * sizeof out->e[0]);
            out->count--;
            break;
        }
    }
    /* and enter the one beyond, if a material fills it */
    material = glint_effects_region_material(
        ob, glint_shape_region_beyond(&ob->shape, surface, entering));
    if (material >= 0) push(out, object, material, overflow);
}

glint_status glint_media_at(const struct glint_scene *scene, glint_vec3 p,
                            struct glint_medium_stack *media, struct glint_error *err)
{
    int k, a, b;
    media->count = 0;
    /* the objects whose material regions contain p, in index order */
    for (k = 0; k < scene->object_count; k++) {
        const struct glint_object *ob = &scene->objects[k];
        int material = glint_effects_material_at(ob, p);
        if (material < 0) continue;
        if (media->count == GLINT_MEDIUM_STACK_MAX)
            return glint_error_set(err, GLINT_EINVALID,
                                   "%s:%d:%d: this %s and %d more objects before it contain "
                                   "the point (%.17g, %.17g, %.17g), more than the %d glint's "
                                   "medium stack holds; remove some of the enclosing objects.",
                                   scene->path, ob->line, ob->col,
                                   glint_shape_name(ob->shape.kind), GLINT_MEDIUM_STACK_MAX, p.x,
                                   p.y, p.z, GLINT_MEDIUM_STACK_MAX);
        media->e[media->count].object = k;
        media->e[media->count].material = material;
        media->count++;
    }
    /* outermost first: a stable insertion sort by decreasing extent (planes are
     * unbounded, HUGE_VAL), so equal extents keep index order */
    for (a = 1; a < media->count; a++) {
        struct glint_medium_entry key = media->e[a];
        double ek = glint_shape_extent(&scene->objects[key.object].shape);
        for (b = a - 1; b >= 0; b--) {
            if (glint_shape_extent(&scene->objects[media->e[b].object].shape) >= ek) break;
            media->e[b + 1] = media->e[b];
        }
        media->e[b + 1] = key;
    }
    return GLINT_OK;
}
