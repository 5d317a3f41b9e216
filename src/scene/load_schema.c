/* glint scene file schema for libcyaml (see load_schema.h). The key lists here are
 * also what error messages print as "expected ...", so they are the one source of
 * truth for which keys exist. */
#include "scene/load_schema.h"

#include <stddef.h>

/* Longest material name, in bytes, without the NUL. */
#define NAME_LEN_MAX (GLINT_NAME_MAX - 1)

#define ARRAY_LEN(a) ((uint32_t)(sizeof(a) / sizeof((a)[0])))

static const cyaml_schema_value_t number_entry = {
    CYAML_VALUE_FLOAT(CYAML_FLAG_DEFAULT, double),
};

/* [x, y, z] or [r, g, b]: exactly three numbers. */
#define FIELD_VEC3(key, flags, type, member) \
    CYAML_FIELD_SEQUENCE_FIXED(key, flags, type, member, &number_entry, 3)

static const cyaml_strval_t shadow_strings[] = {
    {"filtered", GLINT_SHADOW_FILTERED},
    {"opaque", GLINT_SHADOW_OPAQUE},
};
static const cyaml_strval_t offset_strings[] = {
    {"scaled", GLINT_OFFSET_SCALED},
    {"fixed", GLINT_OFFSET_FIXED},
};
static const cyaml_strval_t fresnel_strings[] = {
    {"none", GLINT_FRESNEL_NONE},         {"constant", GLINT_FRESNEL_CONSTANT},
    {"schlick", GLINT_FRESNEL_SCHLICK},   {"schlick2", GLINT_FRESNEL_SCHLICK2},
    {"exact", GLINT_FRESNEL_EXACT},
};

#define OPT (CYAML_FLAG_OPTIONAL | CYAML_FLAG_POINTER)
#define ENUM_FLAGS (CYAML_FLAG_OPTIONAL | CYAML_FLAG_POINTER | CYAML_FLAG_STRICT)

static const cyaml_schema_field_t image_fields[] = {
    CYAML_FIELD_INT_PTR("width", OPT, struct glint_raw_image, width),
    CYAML_FIELD_INT_PTR("height", OPT, struct glint_raw_image, height),
    CYAML_FIELD_END,
};

static const cyaml_schema_field_t render_fields[] = {
    CYAML_FIELD_INT_PTR("max_depth", OPT, struct glint_raw_render, max_depth),
    CYAML_FIELD_FLOAT_PTR("threshold", OPT, struct glint_raw_render, threshold),
    CYAML_FIELD_INT_PTR("spp", OPT, struct glint_raw_render, spp),
    CYAML_FIELD_ENUM_PTR("shadows", ENUM_FLAGS, struct glint_raw_render, shadows,
                         shadow_strings, ARRAY_LEN(shadow_strings)),
    CYAML_FIELD_ENUM_PTR("offset", ENUM_FLAGS, struct glint_raw_render, offset,
                         offset_strings, ARRAY_LEN(offset_strings)),
    CYAML_FIELD_FLOAT_PTR("offset_eps", OPT, struct glint_raw_render, offset_eps),
    CYAML_FIELD_END,
};

static const cyaml_schema_field_t camera_fields[] = {
    FIELD_VEC3("position", OPT, struct glint_raw_camera, position),
    FIELD_VEC3("look_at", OPT, struct glint_raw_camera, look_at),
    FIELD_VEC3("up", OPT, struct glint_raw_camera, up),
    CYAML_FIELD_FLOAT_PTR("fov_deg", OPT, struct glint_raw_camera, fov_deg),
    CYAML_FIELD_END,
};

static const cyaml_schema_field_t light_fields[] = {
    FIELD_VEC3("position", CYAML_FLAG_DEFAULT, struct glint_raw_light, position),
    FIELD_VEC3("color", OPT, struct glint_raw_light, color),
    CYAML_FIELD_END,
};
static const cyaml_schema_value_t light_entry = {
    CYAML_VALUE_MAPPING(CYAML_FLAG_DEFAULT, struct glint_raw_light, light_fields),
};

static const cyaml_schema_field_t checker_fields[] = {
    FIELD_VEC3("a", CYAML_FLAG_DEFAULT, struct glint_raw_checker, a),
    FIELD_VEC3("b", CYAML_FLAG_DEFAULT, struct glint_raw_checker, b),
    CYAML_FIELD_FLOAT("size", CYAML_FLAG_DEFAULT, struct glint_raw_checker, size),
    CYAML_FIELD_END,
};

static const cyaml_schema_field_t material_fields[] = {
    FIELD_VEC3("ka", OPT, struct glint_raw_material, ka),
    FIELD_VEC3("kd", OPT, struct glint_raw_material, kd),
    FIELD_VEC3("ks", OPT, struct glint_raw_material, ks),
    CYAML_FIELD_FLOAT_PTR("shininess", OPT, struct glint_raw_material, shininess),
    CYAML_FIELD_FLOAT_PTR("reflect", OPT, struct glint_raw_material, reflect),
    CYAML_FIELD_FLOAT_PTR("refract", OPT, struct glint_raw_material, refract),
    CYAML_FIELD_FLOAT_PTR("ior", OPT, struct glint_raw_material, ior),
    FIELD_VEC3("absorption", OPT, struct glint_raw_material, absorption),
    CYAML_FIELD_ENUM_PTR("fresnel", ENUM_FLAGS, struct glint_raw_material, fresnel,
                         fresnel_strings, ARRAY_LEN(fresnel_strings)),
    CYAML_FIELD_MAPPING_PTR("checker", OPT, struct glint_raw_material, checker,
                            checker_fields),
    CYAML_FIELD_END,
};

const cyaml_schema_value_t glint_scene_schema_material = {
    CYAML_VALUE_MAPPING(CYAML_FLAG_POINTER, struct glint_raw_material, material_fields),
};

static const cyaml_schema_field_t sphere_fields[] = {
    FIELD_VEC3("center", CYAML_FLAG_DEFAULT, struct glint_raw_sphere, center),
    CYAML_FIELD_FLOAT("radius", CYAML_FLAG_DEFAULT, struct glint_raw_sphere, radius),
    CYAML_FIELD_END,
};

static const cyaml_schema_field_t plane_fields[] = {
    FIELD_VEC3("normal", CYAML_FLAG_DEFAULT, struct glint_raw_plane, normal),
    CYAML_FIELD_FLOAT_PTR("offset", OPT, struct glint_raw_plane, offset),
    CYAML_FIELD_END,
};

static const cyaml_schema_field_t hollow_fields[] = {
    FIELD_VEC3("center", CYAML_FLAG_DEFAULT, struct glint_raw_hollow_sphere, center),
    CYAML_FIELD_FLOAT("radius", CYAML_FLAG_DEFAULT, struct glint_raw_hollow_sphere, radius),
    CYAML_FIELD_FLOAT("thickness", CYAML_FLAG_DEFAULT, struct glint_raw_hollow_sphere,
                      thickness),
    CYAML_FIELD_END,
};

static const cyaml_schema_field_t object_fields[] = {
    CYAML_FIELD_MAPPING_PTR("sphere", OPT, struct glint_raw_object, sphere, sphere_fields),
    CYAML_FIELD_MAPPING_PTR("plane", OPT, struct glint_raw_object, plane, plane_fields),
    CYAML_FIELD_MAPPING_PTR("hollow_sphere", OPT, struct glint_raw_object, hollow_sphere,
                            hollow_fields),
    CYAML_FIELD_STRING_PTR("material", CYAML_FLAG_POINTER, struct glint_raw_object,
                           material, 0, NAME_LEN_MAX),
    CYAML_FIELD_STRING_PTR("fill", OPT, struct glint_raw_object, fill, 0, NAME_LEN_MAX),
    CYAML_FIELD_END,
};
static const cyaml_schema_value_t object_entry = {
    CYAML_VALUE_MAPPING(CYAML_FLAG_DEFAULT, struct glint_raw_object, object_fields),
};

static const cyaml_schema_field_t top_fields[] = {
    CYAML_FIELD_MAPPING_PTR("image", OPT, struct glint_raw_scene, image, image_fields),
    CYAML_FIELD_MAPPING_PTR("render", OPT, struct glint_raw_scene, render, render_fields),
    CYAML_FIELD_MAPPING_PTR("camera", CYAML_FLAG_POINTER, struct glint_raw_scene, camera,
                            camera_fields),
    FIELD_VEC3("background", OPT, struct glint_raw_scene, background),
    CYAML_FIELD_FLOAT_PTR("ambient_ior", OPT, struct glint_raw_scene, ambient_ior),
    CYAML_FIELD_SEQUENCE("lights", OPT, struct glint_raw_scene, lights, &light_entry, 0,
                         CYAML_UNLIMITED),
    CYAML_FIELD_IGNORE("materials", CYAML_FLAG_OPTIONAL),
    /* The count of objects is checked by the loader, which can say "no objects"
     * at the right place; libcyaml only checks the shape of each entry. */
    CYAML_FIELD_SEQUENCE("objects", CYAML_FLAG_POINTER, struct glint_raw_scene, objects,
                         &object_entry, 0, CYAML_UNLIMITED),
    CYAML_FIELD_END,
};

const cyaml_schema_value_t glint_scene_schema_top = {
    CYAML_VALUE_MAPPING(CYAML_FLAG_POINTER, struct glint_raw_scene, top_fields),
};
