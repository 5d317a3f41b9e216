/* glint scene loading, stage 1: the libcyaml schema of a scene file and the raw
 * structures libcyaml fills from it. Optional scalars are pointers (NULL when the
 * key is absent) so the loader can tell "absent" from "zero". Ranges are not
 * checked here; scene/load.c checks them with positions from libyaml.
 * The `materials` section is a mapping from user-chosen names, which a libcyaml
 * schema cannot describe: the top-level schema ignores it and each material's
 * value is loaded on its own with glint_scene_schema_material. */
#ifndef GLINT_SCENE_LOAD_SCHEMA_H
#define GLINT_SCENE_LOAD_SCHEMA_H

#include <cyaml/cyaml.h>
#include <stdint.h>

#include "scene/scene.h"

struct glint_raw_image {
    int64_t *width, *height;
};

struct glint_raw_render {
    int64_t *max_depth;
    double *threshold;
    int64_t *spp;
    enum glint_shadow_mode *shadows;
    enum glint_offset_mode *offset;
    double *offset_eps;
};

struct glint_raw_camera {
    double *position, *look_at, *up; /* 3 numbers each */
    double *fov_deg;
};

struct glint_raw_light {
    double position[3];
    double *color; /* 3 numbers */
};

struct glint_raw_checker {
    double a[3], b[3];
    double size;
};

struct glint_raw_material {
    double *ka, *kd, *ks;
    double *shininess, *reflect, *refract, *ior;
    double *absorption;
    enum glint_fresnel_mode *fresnel;
    struct glint_raw_checker *checker;
};

struct glint_raw_sphere {
    double center[3];
    double radius;
};

struct glint_raw_plane {
    double normal[3];
    double *offset;
};

struct glint_raw_hollow_sphere {
    double center[3];
    double radius;
    double thickness;
};

struct glint_raw_object {
    struct glint_raw_sphere *sphere;
    struct glint_raw_plane *plane;
    struct glint_raw_hollow_sphere *hollow_sphere;
    char *material;
    char *fill;
};

struct glint_raw_scene {
    struct glint_raw_image *image;
    struct glint_raw_render *render;
    struct glint_raw_camera *camera;
    double *background;
    double *ambient_ior;
    struct glint_raw_light *lights;
    unsigned lights_count;
    struct glint_raw_object *objects;
    unsigned objects_count;
};

/* Top level of a scene file (pointer to struct glint_raw_scene). */
extern const cyaml_schema_value_t glint_scene_schema_top;
/* One material's value (pointer to struct glint_raw_material). */
extern const cyaml_schema_value_t glint_scene_schema_material;

#endif
