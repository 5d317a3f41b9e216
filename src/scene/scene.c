/* glint scene model: documented defaults and destruction.
 * The defaults here are the ones docs/scene-format.md promises; the loader starts
 * from them and overwrites only what the file says. */
#include "scene/scene.h"

#include <stdlib.h>
#include <string.h>

void glint_material_defaults(struct glint_material *mat)
{
    memset(mat, 0, sizeof *mat);
    mat->ka = glint_vec3_make(0.1, 0.1, 0.1);
    mat->kd = glint_vec3_make(0.6, 0.6, 0.6);
    mat->ks = glint_vec3_make(0.0, 0.0, 0.0);
    mat->shininess = 40.0;
    mat->reflect = 0.0;
    mat->refract = 0.0;
    mat->ior = 1.0;
    mat->absorption = glint_vec3_make(0.0, 0.0, 0.0);
    mat->fresnel = GLINT_FRESNEL_NONE;
    mat->has_checker = 0;
    mat->checker.a = glint_vec3_make(1.0, 1.0, 1.0);
    mat->checker.b = glint_vec3_make(0.0, 0.0, 0.0);
    mat->checker.size = 1.0;
}

void glint_scene_defaults(struct glint_scene *scene)
{
    memset(scene, 0, sizeof *scene);
    scene->settings.width = 640;
    scene->settings.height = 480;
    scene->settings.max_depth = 5;
    scene->settings.threshold = 0.0;
    scene->settings.spp = 1;
    scene->settings.shadows = GLINT_SHADOW_FILTERED;
    scene->settings.offset = GLINT_OFFSET_SCALED;
    scene->settings.offset_eps = 1e-4;
    scene->camera.position = glint_vec3_make(0.0, 0.0, 0.0);
    scene->camera.look_at = glint_vec3_make(0.0, 0.0, 1.0);
    scene->camera.up = glint_vec3_make(0.0, 1.0, 0.0);
    scene->camera.fov_deg = 60.0;
    scene->background = glint_vec3_make(0.0, 0.0, 0.0);
    scene->ambient_ior = 1.0;
    scene->materials = NULL;
    scene->material_count = 0;
    scene->objects = NULL;
    scene->object_count = 0;
    scene->lights = NULL;
    scene->light_count = 0;
}

void glint_scene_destroy(struct glint_scene *scene)
{
    if (scene == NULL) return;
    free(scene->materials);
    free(scene->objects);
    free(scene->lights);
    free(scene);
}
