/* glint scene model: destruction. The documented defaults (glint_scene_defaults,
 * glint_material_defaults) are written from the loader's field tables
 * (scene/load_table.c), so the defaults the loader applies, the ones tests build
 * scenes from and the ones docs/scene-format.md states are the same rows. */
#include "scene/scene.h"

#include <stdlib.h>

void glint_scene_destroy(struct glint_scene *scene)
{
    int k;
    if (scene == NULL) return;
    for (k = 0; k < scene->csg_count; k++) free(scene->csgs[k]);
    free(scene->csgs);
    for (k = 0; k < scene->mesh_count; k++) {
        free(scene->meshes[k]->points);
        free(scene->meshes[k]->normals);
        free(scene->meshes[k]);
    }
    free(scene->meshes);
    for (k = 0; k < scene->cone_count; k++) free(scene->cones[k]);
    free(scene->cones);
    free(scene->materials);
    free(scene->objects);
    free(scene->boxes);
    free(scene->cylinders);
    free(scene->lights);
    free(scene);
}

bool glint_render_settings_equal(const struct glint_render_settings *a,
                                 const struct glint_render_settings *b)
{
    /* a new field changes the size: compare it here too, then update the size */
    _Static_assert(sizeof(struct glint_render_settings) == 64,
                   "glint_render_settings_equal compares every field");
    return a->width == b->width && a->height == b->height && a->max_depth == b->max_depth &&
           a->threshold == b->threshold && a->spp == b->spp && a->shadows == b->shadows &&
           a->offset == b->offset && a->offset_eps == b->offset_eps &&
           a->arithmetic == b->arithmetic && a->polarization == b->polarization &&
           a->dispersion == b->dispersion && a->wavelengths == b->wavelengths;
}
