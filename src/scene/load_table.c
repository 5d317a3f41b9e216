/* glint scene file: the field tables. One row per key says its type, where it
 * goes in the model, its default, its range and one line of documentation; the
 * loader's parsing, defaults and range checks and docs/scene-format.md are all
 * driven by these rows, so adding a field is adding a row. */
#include "scene/load_internal.h"

#include <float.h>
#include <math.h>
#include <stddef.h>
#include <string.h>

#include "scene/effects.h"

#define COUNT(a) (sizeof(a) / sizeof((a)[0]))

/* ---- ranges ----------------------------------------------------------------------- */

/* Largest |coordinate| (centers, positions, look_at, plane offset, radius,
 * thickness, checker size): below 2^53 = 9.0e15 every integer coordinate is exact
 * (ulp(1e15) = 0.125), squares and products of differences such as |f|^2 and
 * b^2 - |f|^2 r^2 stay below ~1e62, far from DBL_MAX, and the scaled offset (a
 * multiple of ulp(|p|)) stays a small fraction of any object a scene at that scale
 * can hold. The hard-case scenes reach 1e13. */
#define COORD_MAX 1e15
/* Largest colour channel: the framebuffer is float (FLT_MAX = 3.4e38), and a pixel
 * sums products of a few such factors over many lights and up to 2^64 branches of
 * weight < 1; 1e30 leaves eight orders of magnitude of room below FLT_MAX. */
#define COLOUR_MAX 1e30
/* Largest Beer coefficient, per scene unit: exp(-c d) is already 0 in double for
 * c d > 746, so at 1e30 any path longer than 1e-27 units is black; more is a typo,
 * and c * d stays finite for every distance up to 1e278. */
#define ABSORPTION_MAX 1e30
/* Largest Phong exponent: at h = 1e6 the highlight cos^h(a) falls to 1/2 at
 * a = sqrt(2 ln 2 / h) = 1.2e-3 rad, about one pixel of a 640-pixel 60 degree view;
 * a larger h is a point no pixel grid resolves, and cos^h loses all relative
 * precision as h ulp(1) approaches 1. */
#define SHININESS_MAX 1e6
/* Range of indices of refraction: the ratio eta = n_i / n_t of two of them then
 * lies in [1e-12, 1e12] and eta^2 in [1e-24, 1e24], finite and far from underflow,
 * and R0 = ((n_i - n_t) / (n_i + n_t))^2 keeps relative precision. Real media lie
 * in [1, 4]; the wide range keeps the hard cases expressible. */
#define IOR_MIN 1e-6
#define IOR_MAX 1e6
/* Widest field of view: at 180 degrees tan(fov / 2) is infinite. */
#define FOV_MAX 180.0


const struct glint_range glint_load_ranges[] = {
    [GLINT_RANGE_COORD] = {"coordinates", GLINT_SIGN_ANY, -COORD_MAX, COORD_MAX,
                 "between -1e15 and 1e15 (glint's coordinate limit)", "point",
                 "below 2^53 (ulp(1e15) = 0.125), and squares and products such as \\|f\\|^2 "
                 "stay far below the double range; the scaled ray offset stays small next "
                 "to any object at that scale. The hard-case scenes go to about 1e13"},
    [GLINT_RANGE_DIRECTION] = {NULL, GLINT_SIGN_ANY, -DBL_MAX, DBL_MAX, NULL, "direction", NULL},
    [GLINT_RANGE_LENGTH] = {"lengths", GLINT_SIGN_POSITIVE, 0.0, COORD_MAX,
                  "at most 1e15 (glint's coordinate limit)", "number",
                  "a length is a coordinate difference, so the coordinate limit applies"},
    [GLINT_RANGE_COLOUR] = {"colours", GLINT_SIGN_NONNEG, 0.0, COLOUR_MAX,
                  "at most 1e30 (glint's colour limit)", "colour",
                  "the framebuffer is float (FLT_MAX = 3.4e38); sums of many contributions "
                  "stay far from it"},
    [GLINT_RANGE_ABSORPTION] = {"absorption", GLINT_SIGN_NONNEG, 0.0, ABSORPTION_MAX,
                      "at most 1e30 per scene unit", "3 numbers",
                      "at 1e30 any path longer than 1e-27 units is already black"},
    [GLINT_RANGE_UNIT] = {NULL, GLINT_SIGN_ANY, 0.0, 1.0, "in [0, 1]", "number", NULL},
    [GLINT_RANGE_IOR] = {"indices of refraction", GLINT_SIGN_POSITIVE, IOR_MIN, IOR_MAX,
               "between 1e-6 and 1e6", "number",
               "the ratio of two indices is within [1e-12, 1e12] and its square within "
               "[1e-24, 1e24], finite and well away from underflow; real media are in "
               "[1, 4]"},
    [GLINT_RANGE_SHININESS] = {"shininess", GLINT_SIGN_NONNEG, 0.0, SHININESS_MAX, "at most 1e6",
                     "number",
                     "at 1e6 the highlight is about one pixel wide; a larger exponent is a "
                     "spot no pixel resolves"},
    [GLINT_RANGE_POSITIVE] = {NULL, GLINT_SIGN_POSITIVE, 0.0, DBL_MAX, NULL, "number", NULL},
    /* open at both ends: the check is 0 < fov < 180 */
    [GLINT_RANGE_FOV] = {NULL, GLINT_SIGN_ANY, 0.0, FOV_MAX, "> 0 and < 180", "number", NULL},
    [GLINT_RANGE_ANY] = {NULL, GLINT_SIGN_ANY, -DBL_MAX, DBL_MAX, NULL, "number", NULL},
    [GLINT_RANGE_DISTANCE] = {"distances", GLINT_SIGN_NONNEG, 0.0, COORD_MAX,
                  "at most 1e15 (glint's coordinate limit)", "number",
                  "a distance is a coordinate difference, so the coordinate limit applies"},
};
const size_t glint_load_range_count = COUNT(glint_load_ranges);
#define RANGE(r) (&glint_load_ranges[r])

/* ---- row helpers ---------------------------------------------------------------------- */

#define NUM(k, T, member, d, r, text)                                               \
    {.key = k, .type = GLINT_FIELD_NUMBER, .offset = offsetof(T, member), .def = {d},     \
     .range = RANGE(r), .size = 1, .doc = text}
#define VEC3(k, T, member, req, x, y, z, r, text)                                      \
    {.key = k, .type = GLINT_FIELD_VEC, .offset = offsetof(T, member), .required = req, \
     .def = {x, y, z}, .range = RANGE(r), .size = 3, .doc = text}
#define INT(k, T, member, d, lo, hi, text)                                          \
    {.key = k, .type = GLINT_FIELD_INT, .offset = offsetof(T, member), .def = {d}, \
     .imin = lo, .imax = hi, .doc = text}
#define ENUM(k, T, member, d, list, text)                                            \
    {.key = k, .type = GLINT_FIELD_ENUM, .offset = offsetof(T, member), .def = {d}, \
     .names = list, .doc = text}
#define SECTION(k, req, section, text) \
    {.key = k, .type = GLINT_FIELD_SECTION, .required = req, .sub = section, .doc = text}

/* ---- image and render ------------------------------------------------------------------ */

/* image_huge.yaml: width * height must fit the renderer; each side alone may be
 * up to the pixel limit (a 1e8 x 1 strip is a valid image). */
static glint_status check_image(struct glint_load *ld, uint32_t node, void *base)
{
    const struct glint_render_settings *rs = &((struct glint_scene *)base)->settings;
    long long pixels = (long long)rs->width * rs->height; /* both <= 1e8: fits */
    if (pixels > GLINT_IMAGE_MAX_PIXELS)
        return glint_load_fail(ld, node,
                               "image of %d x %d = %lld pixels is too large (at most %lld "
                               "pixels).",
                               rs->width, rs->height, pixels, GLINT_IMAGE_MAX_PIXELS);
    return GLINT_OK;
}

static const struct glint_field image_fields[] = {
    INT("width", struct glint_scene, settings.width, 640, 1, GLINT_IMAGE_MAX_PIXELS,
        "pixels across"),
    INT("height", struct glint_scene, settings.height, 480, 1, GLINT_IMAGE_MAX_PIXELS,
        "pixels down"),
};
static const struct glint_section image_section = {
    "image", image_fields, COUNT(image_fields), check_image,
    "`width * height` must be at most 100 000 000 pixels (1.2 GB of float RGB "
    "framebuffer); a larger image is refused before anything is allocated."};

static const char *const shadow_names[] = {"filtered", "opaque", NULL};
static const char *const offset_names[] = {"scaled", "fixed", NULL};
static const char *const arithmetic_names[] = {"compensated", "plain", NULL};
static const char *const polarization_names[] = {"averaged", "stokes", NULL};
static const char *const dispersion_names[] = {"spectral", "rgb", NULL};
static const char *const fresnel_names[] = {"none", "constant", "schlick", "schlick2", "exact",
                                            NULL};
static const char *const combine_names[] = {"course", "additive", NULL};

static const struct glint_field render_fields[] = {
    INT("max_depth", struct glint_scene, settings.max_depth, 5, 0, GLINT_DEPTH_MAX,
        "generations of secondary rays; a ray at the limit returns its local shading only"),
    NUM("threshold", struct glint_scene, settings.threshold, 0.0, GLINT_RANGE_UNIT,
        "a branch whose accumulated weight is below it is not traced; 0 turns adaptive "
        "termination off"),
    INT("spp", struct glint_scene, settings.spp, 1, 1, GLINT_SPP_MAX, "samples per pixel"),
    ENUM("shadows", struct glint_scene, settings.shadows, GLINT_SHADOW_FILTERED, shadow_names,
         "`filtered`: a shadow ray passes transparent objects, scaled by c_refract at each "
         "crossing and by Beer absorption inside (POV-Ray's rule); `opaque`: every object "
         "blocks light"),
    ENUM("offset", struct glint_scene, settings.offset, GLINT_OFFSET_SCALED, offset_names,
         "how secondary rays leave a surface: an offset that scales with the hit point's "
         "magnitude, or the course notes' fixed bias"),
    NUM("offset_eps", struct glint_scene, settings.offset_eps, 1e-4, GLINT_RANGE_POSITIVE,
        "the fixed bias (used with `offset: fixed`)"),
    ENUM("arithmetic", struct glint_scene, settings.arithmetic, GLINT_ARITHMETIC_COMPENSATED,
         arithmetic_names,
         "the optics at each interface (cos_t, refraction, Fresnel): `compensated` "
         "(error-free products, exact to the last bit near the critical angle) or `plain` "
         "(the textbook formulas in double, to measure what the care costs)"),
    ENUM("polarization", struct glint_scene, settings.polarization, GLINT_POLARIZATION_AVERAGED,
         polarization_names,
         "`averaged`: unpolarized light, R = (Rs + Rp) / 2 at every interface (the course "
         "notes' simplification); `stokes`: every ray carries a Stokes vector per colour "
         "channel, changed at each interface by the Fresnel Mueller matrices of its plane "
         "of incidence (docs/optics.md, polarization); the image is S0 (after "
         "`camera.polarizer`, if any)"),
    ENUM("dispersion", struct glint_scene, settings.dispersion, GLINT_DISPERSION_SPECTRAL,
         dispersion_names,
         "what a scene with a dispersive `ior` renders: `spectral`, each ray split into "
         "`wavelengths` samples at its first dispersive interface, their colour from the CIE "
         "1931 observer (docs/dispersion.md); `rgb`, every index at the d line. Scenes "
         "without a dispersive medium render RGB either way. The Stokes path has no wavelength "
         "samples: `polarization: stokes` with a dispersive `ior` needs `rgb` (refused "
         "with `spectral`)"),
    INT("wavelengths", struct glint_scene, settings.wavelengths, 16, 1, GLINT_WAVELENGTHS_MAX,
        "wavelength samples of a spectral render, stratified over 380-780 nm (the centre of "
        "each of that many equal bands)"),
};
static const struct glint_section render_section = {"render", render_fields,
                                                    COUNT(render_fields), NULL, NULL};

/* ---- camera -------------------------------------------------------------------------------- */

static glint_status check_polarizer(struct glint_load *ld, uint32_t node, void *base)
{
    (void)ld;
    (void)node;
    ((struct glint_scene *)base)->polarizer.present = 1;
    return GLINT_OK;
}

static const struct glint_field polarizer_fields[] = {
    {.key = "angle_deg", .type = GLINT_FIELD_NUMBER,
     .offset = offsetof(struct glint_scene, polarizer.angle_deg), .required = 1,
     .def = {0}, .range = RANGE(GLINT_RANGE_ANY), .size = 1,
     .doc = "its transmission axis in degrees, from the image's right towards its bottom (the "
            "pixel axes: 90 is vertical, 45 points right and down)"},
};
static const struct glint_section polarizer_section = {"polarizer", polarizer_fields,
                                                       COUNT(polarizer_fields), check_polarizer,
                                                       NULL};

static const struct glint_field camera_fields[] = {
    VEC3("position", struct glint_scene, camera.position, 0, 0, 0, 0, GLINT_RANGE_COORD, "the eye"),
    VEC3("look_at", struct glint_scene, camera.look_at, 0, 0, 0, 1, GLINT_RANGE_COORD,
         "the point at the image centre; must differ from `position`"),
    VEC3("up", struct glint_scene, camera.up, 0, 0, 1, 0, GLINT_RANGE_DIRECTION,
         "nonzero and not parallel to `look_at - position`"),
    {.key = "fov_deg", .type = GLINT_FIELD_NUMBER,
     .offset = offsetof(struct glint_scene, camera.fov_deg), .def = {60},
     .range = RANGE(GLINT_RANGE_FOV), .size = 1, .label = "fov_deg (full horizontal field of view)",
     .doc = "full **horizontal** field of view in degrees (POV-Ray's `angle`)"},
    {.key = "hither", .type = GLINT_FIELD_NUMBER,
     .offset = offsetof(struct glint_scene, camera.hither), .def = {0},
     .range = RANGE(GLINT_RANGE_DISTANCE), .size = 1, .label = "hither (near plane)",
     .doc = "the near plane's distance from the eye along the view direction: a primary "
            "ray ignores every hit before it (NFF's `hither`); 0, the default, clips "
            "nothing. POV-Ray has no near plane (`export-pov` drops it)"},
    SECTION("polarizer", 0, &polarizer_section,
            "a linear analyzer in front of the lens, `{angle_deg: A}`: the image is the "
            "intensity it lets through (needs `render.polarization: stokes`); none by default"),
};
static const struct glint_section camera_section = {
    "camera", camera_fields, COUNT(camera_fields), glint_load_check_camera,
    "`camera: {}` is allowed and gives the default camera."};

/* ---- lights ----------------------------------------------------------------------------------- */

static const struct glint_field light_fields[] = {
    VEC3("position", struct glint_light, position, 1, 0, 0, 0, GLINT_RANGE_COORD, "where the light is"),
    VEC3("color", struct glint_light, color, 0, 1, 1, 1, GLINT_RANGE_COLOUR, "its colour"),
};
const struct glint_section glint_load_light = {"lights", light_fields, COUNT(light_fields),
                                               NULL, "A list of point lights; default none."};

/* ---- materials -------------------------------------------------------------------------------- */

/* reflect + refract may exceed 1 by this much: decimal coefficients such as
 * 0.7 + 0.2 + ... are not exact in binary, and a sum a few ulps above 1 is the
 * user's 1, not an energy-creating material. */
#define COEFF_SUM_TOL (4.0 * DBL_EPSILON)

static glint_status check_material(struct glint_load *ld, uint32_t node, void *base)
{
    const struct glint_material *m = base;
    uint32_t at;
    if (m->reflect + m->refract > 1.0 + COEFF_SUM_TOL) {
        at = glint_load_map_get(ld, node, "refract", NULL);
        return glint_load_fail(ld, at ? at : node,
                               "reflect + refract must be <= 1, got %.17g + %.17g = %.17g.",
                               m->reflect, m->refract, m->reflect + m->refract);
    }
    return GLINT_OK;
}

static glint_status check_checker(struct glint_load *ld, uint32_t node, void *base)
{
    (void)ld;
    (void)node;
    ((struct glint_material *)base)->has_checker = 1;
    return GLINT_OK;
}

static const struct glint_field checker_fields[] = {
    VEC3("a", struct glint_material, checker.a, 1, 1, 1, 1, GLINT_RANGE_COLOUR,
         "the colour of the cell containing [0, size)^3, as POV-Ray"),
    VEC3("b", struct glint_material, checker.b, 1, 0, 0, 0, GLINT_RANGE_COLOUR, "the other colour"),
    {.key = "size", .type = GLINT_FIELD_NUMBER, .offset = offsetof(struct glint_material, checker.size),
     .required = 1, .def = {1}, .range = RANGE(GLINT_RANGE_LENGTH), .size = 1, .doc = "the cell edge"},
};
static const struct glint_section checker_section = {"checker", checker_fields,
                                                     COUNT(checker_fields), check_checker, NULL};

static const struct glint_field material_fields[] = {
    VEC3("ka", struct glint_material, ka, 0, 0.1, 0.1, 0.1, GLINT_RANGE_COLOUR, "ambient k_a"),
    VEC3("kd", struct glint_material, kd, 0, 0.6, 0.6, 0.6, GLINT_RANGE_COLOUR, "diffuse k_d"),
    VEC3("ks", struct glint_material, ks, 0, 0, 0, 0, GLINT_RANGE_COLOUR, "specular k_s"),
    NUM("shininess", struct glint_material, shininess, 40, GLINT_RANGE_SHININESS, "Phong exponent h"),
    NUM("reflect", struct glint_material, reflect, 0, GLINT_RANGE_UNIT, "c_reflect"),
    NUM("refract", struct glint_material, refract, 0, GLINT_RANGE_UNIT, "c_refract"),
    {.key = "ior", .type = GLINT_FIELD_CUSTOM, .read = glint_load_ior,
     .label = "number, glass name or model",
     .doc = "eta of the medium inside the object (default 1): a number, between 1e-6 and 1e6; a "
            "catalogue glass `BK7`, `F2`, `fused_silica`, `water`; `{cauchy: [A, B, C]}` (B in "
            "um^2, C in um^4); or `{sellmeier: {b: [B1, ...], c: [C1, ...]}}` (1 to 4 terms, "
            "C_k in um^2). A model is dispersive (docs/dispersion.md): its index must lie in the "
            "index range from 380 to 780 nm, and an RGB render uses its index at the d line, "
            "587.5618 nm"},
    VEC3("absorption", struct glint_material, absorption, 0, 0, 0, 0, GLINT_RANGE_ABSORPTION,
         "Beer coefficients (c_R, c_G, c_B) per scene unit"),
    ENUM("fresnel", struct glint_material, fresnel, GLINT_FRESNEL_NONE, fresnel_names,
         "how R modulates c_reflect and c_refract"),
    ENUM("combine", struct glint_material, combine, GLINT_COMBINE_COURSE, combine_names,
         "`course`: (1 - reflect - refract) local + reflect R + refract T (the notes); "
         "`additive`: local + reflect R + refract T (NFF, MTV and POV-Ray: docs/nff.md)"),
    SECTION("checker", 0, &checker_section,
            "3-D checker `{a: colour, b: colour, size: number}`, all three keys required; "
            "its colour multiplies ka and kd"),
};
const struct glint_section glint_load_material = {
    "material", material_fields, COUNT(material_fields), check_material,
    "A mapping from a material name to its parameters. Every parameter is optional; "
    "`name: {}` is a material with every default. Names must be unique (1 to 63 bytes). "
    "`reflect + refract` must be at most 1 (a sum a few ulps above 1, from decimal "
    "rounding, is accepted)."};

/* ---- objects ----------------------------------------------------------------------------------- */

static glint_status check_sphere(struct glint_load *ld, uint32_t node, void *base)
{
    (void)ld;
    (void)node;
    (void)base;
    return GLINT_OK; /* the radius row says 0 < radius <= 1e15 */
}

static glint_status check_hollow(struct glint_load *ld, uint32_t node, void *base)
{
    const struct glint_object *o = base;
    uint32_t at = glint_load_map_get(ld, node, "thickness", NULL);
    char got[96];
    /* thickness < radius keeps the inner radius radius - thickness > 0 (exact in
     * binary: a > b implies a - b > 0 with gradual underflow); with radius <= 1e15
     * it also keeps thickness within the coordinate limit */
    if (!(o->shape.shell.thickness > 0.0 && o->shape.shell.thickness < o->shape.shell.radius)) {
        glint_load_describe(ld, at, got, sizeof got);
        return glint_load_fail(ld, at, "thickness must be > 0 and < radius (%.17g), got %s.",
                               o->shape.shell.radius, got);
    }
    return GLINT_OK;
}

/* v / m componentwise: with m = max |v_i| the result lies in [-1, 1]^3, so its
 * length neither underflows nor overflows (v * (1 / m) would overflow for a
 * subnormal m). */
static glint_vec3 unit_of(glint_vec3 v, double m)
{
    return glint_vec3_normalize(glint_vec3_make(v.x / m, v.y / m, v.z / m));
}

static glint_status check_plane(struct glint_load *ld, uint32_t node, void *base)
{
    struct glint_object *o = base;
    double m = glint_vec3_max_abs(o->shape.plane.normal);
    if (!(m > 0.0))
        return glint_load_fail(ld, glint_load_map_get(ld, node, "normal", NULL),
                               "plane normal must be nonzero.");
    o->shape.plane.normal = unit_of(o->shape.plane.normal, m);
    return GLINT_OK;
}

static const struct glint_field sphere_fields[] = {
    VEC3("center", struct glint_object, shape.sphere.center, 1, 0, 0, 0, GLINT_RANGE_COORD, "the centre"),
    {.key = "radius", .type = GLINT_FIELD_NUMBER, .offset = offsetof(struct glint_object, shape.sphere.radius),
     .required = 1, .range = RANGE(GLINT_RANGE_LENGTH), .size = 1, .doc = "the radius"},
};
static const struct glint_section sphere_section = {"sphere", sphere_fields,
                                                    COUNT(sphere_fields), check_sphere, NULL};

static const struct glint_field plane_fields[] = {
    VEC3("normal", struct glint_object, shape.plane.normal, 1, 0, 0, 0, GLINT_RANGE_DIRECTION,
         "nonzero; normalised on loading"),
    NUM("offset", struct glint_object, shape.plane.offset, 0, GLINT_RANGE_COORD,
        "the plane is the points p with dot(normal, p) = offset; the inside (the medium) "
        "is the side opposite the normal"),
};
static const struct glint_section plane_section = {"plane", plane_fields, COUNT(plane_fields),
                                                   check_plane, NULL};

static const struct glint_field hollow_fields[] = {
    VEC3("center", struct glint_object, shape.shell.center, 1, 0, 0, 0, GLINT_RANGE_COORD, "the centre"),
    {.key = "radius", .type = GLINT_FIELD_NUMBER, .offset = offsetof(struct glint_object, shape.shell.radius),
     .required = 1, .range = RANGE(GLINT_RANGE_LENGTH), .size = 1, .doc = "the outer radius"},
    {.key = "thickness", .type = GLINT_FIELD_NUMBER,
     .offset = offsetof(struct glint_object, shape.shell.thickness), .required = 1,
     .range = RANGE(GLINT_RANGE_ANY), .size = 1,
     .doc = "0 < thickness < radius: a glass shell between radius - thickness and radius"},
};
static const struct glint_section hollow_section = {"hollow_sphere", hollow_fields,
                                                    COUNT(hollow_fields), check_hollow, NULL};

/* ---- box and cylinder: object-space shapes with a transform ---------------------------- */

/* Their rows and checks work on the scene's record the object will point at
 * (struct glint_box, struct glint_cylinder: geom/shape.h), not on the object,
 * which holds only the pointer (load.c's read_object chooses the base). */

/* transform: absent means the identity (the record's zeroed transform is not one) */
static glint_status read_transform_into(struct glint_load *ld, uint32_t node,
                                        struct glint_transform *xf)
{
    uint32_t t = glint_load_map_get(ld, node, "transform", NULL);
    if (t == 0) {
        glint_transform_identity(xf);
        return GLINT_OK;
    }
    return glint_load_transform(ld, t, xf);
}

/* The transform row only documents the key (its sub is the step table): the
 * shape's check reads it, after the shape's own keys. */
static glint_status read_later(struct glint_load *ld, uint32_t node, void *base)
{
    (void)ld;
    (void)node;
    (void)base;
    return GLINT_OK;
}

#define TRANSFORM_ROW_AS(steps, text)                                                  \
    {.key = "transform", .type = GLINT_FIELD_CUSTOM, .read = read_later, .sub = steps,   \
     .label = "list", .doc = text}
#define TRANSFORM_ROW                                                                    \
    TRANSFORM_ROW_AS(&glint_load_transform_steps,                                        \
                     "steps from object space to the world (below); default none (the "  \
                     "identity)")

static glint_status check_box(struct glint_load *ld, uint32_t node, void *base)
{
    struct glint_box *b = base;
    uint32_t at = glint_load_map_get(ld, node, "max", NULL);
    const char *axis[3] = {"x", "y", "z"};
    int a;
    for (a = 0; a < 3; a++)
        if (!(glint_box_axis(b->lo, a) < glint_box_axis(b->hi, a)))
            return glint_load_fail(ld, at,
                                   "box max must be greater than min on every axis, got max[%d] "
                                   "= %.17g and min[%d] = %.17g (%s): the box would be empty or "
                                   "flat.",
                                   a, glint_box_axis(b->hi, a), a, glint_box_axis(b->lo, a),
                                   axis[a]);
    return read_transform_into(ld, node, &b->xf);
}

static glint_status check_cylinder(struct glint_load *ld, uint32_t node, void *base)
{
    struct glint_cylinder *c = base;
    uint32_t at = glint_load_map_get(ld, node, "apex", NULL);
    /* the length exactly as the hot path computes it (cylinder.h): positive, and
     * its reciprocal finite, so the unit axis is finite */
    double h = glint_vec3_length(glint_vec3_sub(c->apex, c->base));
    if (!(h > 0.0) || !isfinite(1.0 / h))
        return glint_load_fail(ld, at,
                               "cylinder apex must differ from base (the axis from base to apex "
                               "has length %.17g).",
                               h);
    return read_transform_into(ld, node, &c->xf);
}

static const struct glint_field box_fields[] = {
    VEC3("min", struct glint_box, lo, 1, 0, 0, 0, GLINT_RANGE_COORD,
         "the corner with the least coordinates, in object space"),
    VEC3("max", struct glint_box, hi, 1, 0, 0, 0, GLINT_RANGE_COORD,
         "the opposite corner: greater than `min` on every axis"),
    TRANSFORM_ROW,
};
static const struct glint_section box_section = {
    "box", box_fields, COUNT(box_fields), check_box,
    "POV-Ray's `box { min, max }`: the points with min <= p <= max on every axis, then mapped "
    "by `transform`. Its faces are surfaces 0 to 5: -x, +x, -y, +y, -z, +z. As for every "
    "transparent object, a transparent box or cylinder must be nested in or apart from the "
    "other transparent objects: glint proves a box or cylinder inside a sphere or shell, a "
    "sphere (or any box or cylinder) inside a box, and a sphere inside a cylinder, and refuses "
    "a pair it cannot prove nested or apart (a solid against a plane is decided exactly)."};

static const struct glint_field cylinder_fields[] = {
    VEC3("base", struct glint_cylinder, base, 1, 0, 0, 0, GLINT_RANGE_COORD,
         "the centre of one cap, in object space"),
    VEC3("apex", struct glint_cylinder, apex, 1, 0, 0, 0, GLINT_RANGE_COORD,
         "the centre of the other cap; must differ from `base`"),
    {.key = "radius", .type = GLINT_FIELD_NUMBER,
     .offset = offsetof(struct glint_cylinder, radius), .required = 1,
     .range = RANGE(GLINT_RANGE_LENGTH), .size = 1, .doc = "the radius"},
    TRANSFORM_ROW,
};
static const struct glint_section cylinder_section = {
    "cylinder", cylinder_fields, COUNT(cylinder_fields), check_cylinder,
    "POV-Ray's `cylinder { base, apex, radius }`, closed by its two caps, then mapped by "
    "`transform`. Surfaces: 0 the side, 1 the base cap, 2 the apex cap."};

/* A triangle needs area, and its normals come as all three or none. */
static glint_status check_triangle(struct glint_load *ld, uint32_t node, void *base)
{
    struct glint_load_triangle *t = base;
    static const char *const nk[3] = {"na", "nb", "nc"};
    int k, given = 0;
    glint_vec3 g = glint_vec3_cross(glint_vec3_sub(t->p[1], t->p[0]),
                                    glint_vec3_sub(t->p[2], t->p[0]));
    if (!(glint_vec3_length(g) > 0.0))
        return glint_load_fail(ld, node, "this triangle is degenerate: its corners a, b, c are "
                                         "collinear or coincide.");
    for (k = 0; k < 3; k++) given += glint_load_map_get(ld, node, nk[k], NULL) != 0;
    if (given != 0 && given != 3)
        return glint_load_fail(ld, node, "give the vertex normals na, nb and nc together, or "
                                         "none of them.");
    t->has_normals = given == 3;
    for (k = 0; k < 3 && t->has_normals; k++) {
        if (!(glint_vec3_length(t->n[k]) > 0.0))
            return glint_load_fail(ld, glint_load_map_get(ld, node, nk[k], NULL),
                                   "%s is zero; a vertex normal needs a direction.", nk[k]);
        t->n[k] = glint_vec3_normalize(t->n[k]);
    }
    return GLINT_OK;
}

static const struct glint_field triangle_fields[] = {
    VEC3("a", struct glint_load_triangle, p[0], 1, 0, 0, 0, GLINT_RANGE_COORD, "the first corner"),
    VEC3("b", struct glint_load_triangle, p[1], 1, 0, 0, 0, GLINT_RANGE_COORD, "the second corner"),
    VEC3("c", struct glint_load_triangle, p[2], 1, 0, 0, 0, GLINT_RANGE_COORD, "the third corner"),
    VEC3("na", struct glint_load_triangle, n[0], 0, 0, 0, 0, GLINT_RANGE_DIRECTION,
         "the vertex normal at a (NFF `pp`): with nb and nc, interpolated for shading"),
    VEC3("nb", struct glint_load_triangle, n[1], 0, 0, 0, 0, GLINT_RANGE_DIRECTION,
         "the vertex normal at b"),
    VEC3("nc", struct glint_load_triangle, n[2], 0, 0, 0, 0, GLINT_RANGE_DIRECTION,
         "the vertex normal at c"),
};
const struct glint_section glint_load_triangle_section = {
    "triangle", triangle_fields, COUNT(triangle_fields), check_triangle,
    "One flat face (NFF's polygons are written as triangles by `glint convert`). It bounds "
    "no solid: both sides are outside, so a transparent triangle changes no index. The "
    "geometric normal (b - a) x (c - a) decides sidedness; the vertex normals, when given, "
    "only shade. Surface 0 is the triangle."};

static glint_status check_cone(struct glint_load *ld, uint32_t node, void *base)
{
    const struct glint_cone *c = base;
    if (!(c->r0 >= 0.0 && c->r1 >= 0.0) || !(c->r0 > 0.0 || c->r1 > 0.0))
        return glint_load_fail(ld, node, "a cone's radii r0 and r1 must be >= 0 and not both 0.");
    if (!(glint_vec3_length(glint_vec3_sub(c->apex, c->base)) > 0.0))
        return glint_load_fail(ld, node, "a cone's base and apex must differ.");
    return GLINT_OK;
}

static const struct glint_field cone_fields[] = {
    VEC3("base", struct glint_cone, base, 1, 0, 0, 0, GLINT_RANGE_COORD, "the centre of one end"),
    NUM("r0", struct glint_cone, r0, 0, GLINT_RANGE_COORD, "the radius at base, >= 0"),
    VEC3("apex", struct glint_cone, apex, 1, 0, 0, 0, GLINT_RANGE_COORD,
         "the centre of the other end; must differ from `base`"),
    NUM("r1", struct glint_cone, r1, 0, GLINT_RANGE_COORD, "the radius at apex, >= 0"),
};
static const struct glint_section cone_section = {
    "cone", cone_fields, COUNT(cone_fields), check_cone,
    "NFF's `c`: the side of a truncated cone from `base` (radius r0) to `apex` (radius r1), "
    "open at both ends (a cylinder when r0 = r1, POV-Ray's `cone { ... open }`). It bounds no "
    "solid: both sides are outside. Surface 0 is the side."};

#define SHAPE(k, section, shape_kind, text) \
    {.key = k, .type = GLINT_FIELD_SHAPE, .sub = section, .kind = shape_kind, .doc = text}
#define NAME(k, req, text) {.key = k, .type = GLINT_FIELD_NAME, .required = req, .doc = text}
/* A CSG row: its value is a list of members (scene/load_csg.c reads it); only
 * intersection's row carries the members' table, so the docs print it once. */
#define CSG(k, section, text)                                                          \
    {.key = k, .type = GLINT_FIELD_SHAPE, .sub = section, .kind = GLINT_SHAPE_CSG,     \
     .label = "list", .doc = text}

/* ---- CSG: the members of union, intersection and difference ---------------------------- */

static const struct glint_field csg_member_fields[] = {
    SHAPE("sphere", NULL, GLINT_SHAPE_SPHERE, "a solid sphere (keys as `objects.sphere`)"),
    SHAPE("box", NULL, GLINT_SHAPE_BOX, "a box (keys as `objects.box`, its own `transform` inside it)"),
    SHAPE("cylinder", NULL, GLINT_SHAPE_CYLINDER, "a capped cylinder (keys as `objects.cylinder`)"),
    SHAPE("plane", NULL, GLINT_SHAPE_PLANE,
          "intersection and difference only: the half-space dot(normal, p) < offset, the side "
          "opposite the normal (keys as `objects.plane`)"),
    CSG("intersection", NULL, "a nested CSG node (the same list)"),
    CSG("difference", NULL, "a nested CSG node"),
    CSG("union", NULL, "a nested CSG node"),
    TRANSFORM_ROW_AS(NULL, "nested CSG nodes only: steps from the node's object space to its "
                           "parent's (as `objects.transform`); default none"),
};
const struct glint_section glint_load_csg_member = {
    "CSG member", csg_member_fields, COUNT(csg_member_fields), NULL,
    "Each member of `union`, `intersection` or `difference` is a mapping with exactly one "
    "shape key (read by the objects' own tables), and for a nested node an optional "
    "`transform` (its members are then in its object space). Members have no `material` or "
    "`fill`: the CSG object is one solid of the object's material. `union` is inside any "
    "member (POV-Ray's merge: no inner surfaces), `intersection` inside every member, "
    "`difference` inside the first member and outside all the others (a subtracted member's "
    "surface faces into it). A plane member is a half-space; a union may not hold one, and "
    "every node must be bounded (an intersection needs a bounded member, a difference a "
    "bounded first member). At most 8 members a node, nesting 4 deep and 16 shapes in all "
    "(geom/csg.h). Where surfaces of several members coincide along a ray, the surface of "
    "the member listed first is the one hit. Transparent CSG objects are related to other "
    "media through their bounding box: glint proves one apart from or inside what its box is "
    "apart from or inside, and refuses a transparent object inside a transparent CSG one."};

static const struct glint_field object_fields[] = {
    SHAPE("sphere", &sphere_section, GLINT_SHAPE_SPHERE, "a solid sphere"),
    SHAPE("plane", &plane_section, GLINT_SHAPE_PLANE, "a half-space bounded by a plane"),
    SHAPE("hollow_sphere", &hollow_section, GLINT_SHAPE_HOLLOW_SPHERE,
          "a spherical shell (a glass bowl)"),
    SHAPE("box", &box_section, GLINT_SHAPE_BOX, "a box, optionally transformed (a glass slab, a cube)"),
    SHAPE("cylinder", &cylinder_section, GLINT_SHAPE_CYLINDER,
          "a capped cylinder, optionally transformed (a rod, a fibre)"),
    SHAPE("triangle", &glint_load_triangle_section, GLINT_SHAPE_TRIANGLE,
          "a flat triangle, optionally with vertex normals (NFF polygons)"),
    SHAPE("cone", &cone_section, GLINT_SHAPE_CONE,
          "an open cone or cylinder with two radii (NFF's `c`)"),
    SHAPE("sphere_field", &glint_load_sphere_field, GLINT_SHAPE_FIELD,
          "`count` spheres drawn from a seeded generator (below)"),
    CSG("intersection", &glint_load_csg_member,
        "the common part of its members (a lens: two spheres; a prism: a box and planes)"),
    CSG("difference", NULL, "the first member minus the others (members as for intersection)"),
    CSG("union", NULL, "the part inside any member, without inner surfaces (POV-Ray's merge)"),
    TRANSFORM_ROW_AS(&glint_load_transform_steps,
                     "CSG objects only (a box or cylinder has its own); steps from the CSG's "
                     "object space to the world, as for boxes; default none"),
    NAME("material", 1,
         "required; the name of a material defined under `materials` (the order of the "
         "sections does not matter)"),
    NAME("fill", 0,
         "hollow_sphere only; the name of the material filling the cavity (a liquid in a "
         "glass). Without it the cavity holds the surrounding medium"),
};
const struct glint_section glint_load_object = {
    "objects", object_fields, COUNT(object_fields), NULL,
    "A list; each entry has exactly one shape key, a `material`, for hollow spheres an "
    "optional `fill`, and for CSG objects (`intersection`, `difference`, `union`) an optional "
    "`transform`."};

/* ---- the top level ----------------------------------------------------------------------------- */

/* sub: the section of each entry, for the docs (the reader is fn) */
#define CUSTOM(k, req, fn, entry, text) \
    {.key = k, .type = GLINT_FIELD_CUSTOM, .required = req, .read = fn, .sub = entry, .doc = text}

static const struct glint_field top_fields[] = {
    SECTION("image", 0, &image_section, "the image size"),
    SECTION("render", 0, &render_section, "recursion, sampling, shadows, ray offsets"),
    SECTION("camera", 1, &camera_section, "the pinhole camera"),
    VEC3("background", struct glint_scene, background, 0, 0, 0, 0, GLINT_RANGE_COLOUR,
         "what a ray that hits nothing returns"),
    NUM("ambient_ior", struct glint_scene, ambient_ior, 1, GLINT_RANGE_IOR,
        "the index of refraction of the medium that surrounds every object"),
    CUSTOM("lights", 0, glint_load_lights, &glint_load_light, "point lights"),
    CUSTOM("materials", 0, glint_load_materials, &glint_load_material, "named materials"),
    CUSTOM("objects", 1, glint_load_objects, &glint_load_object, "the objects, at least one"),
};
/* The Stokes path carries one index per medium (render/tracer_stokes.c): a
 * spectral render of a dispersive medium with it would drop the spectrum without
 * a word, so the pair is refused at `render.polarization`, and the scene says
 * `render.dispersion: rgb` to take every index at the d line on purpose. */
static glint_status check_stokes_spectral(struct glint_load *ld, uint32_t node,
                                          const struct glint_scene *scene)
{
    uint32_t render, key = 0;
    if (scene->settings.polarization != GLINT_POLARIZATION_STOKES ||
        scene->settings.dispersion != GLINT_DISPERSION_SPECTRAL || !glint_effects_dispersive(scene))
        return GLINT_OK;
    render = glint_load_map_get(ld, node, "render", NULL);
    if (render) glint_load_map_get(ld, render, "polarization", &key);
    return glint_load_fail(ld, key ? key : node,
                           "render.polarization: stokes cannot render a dispersive ior "
                           "spectrally (the Stokes path has no wavelength samples); add "
                           "`dispersion: rgb` under `render` to take every index at the d line, "
                           "or drop `polarization: stokes` to render the spectrum.");
}

/* An analyzer acts on polarized light: with averaged light there is no Stokes
 * vector for it to act on, so the pair is refused rather than guessed at. */
static glint_status check_top(struct glint_load *ld, uint32_t node, void *base)
{
    const struct glint_scene *scene = base;
    uint32_t camera, key = 0;
    glint_status st = check_stokes_spectral(ld, node, scene);
    if (st != GLINT_OK) return st;
    if (!scene->polarizer.present || scene->settings.polarization == GLINT_POLARIZATION_STOKES)
        return GLINT_OK;
    camera = glint_load_map_get(ld, node, "camera", NULL);
    if (camera) glint_load_map_get(ld, camera, "polarizer", &key);
    return glint_load_fail(ld, key ? key : node,
                           "camera.polarizer needs `render: {polarization: stokes}`: averaged "
                           "light carries no polarization for an analyzer to select.");
}

const struct glint_section glint_load_top = {"the top-level mapping", top_fields,
                                             COUNT(top_fields), check_top, NULL};

/* ---- defaults ----------------------------------------------------------------------------------- */

void glint_load_defaults(const struct glint_section *sec, void *base)
{
    size_t i;
    int k;
    for (i = 0; i < sec->count; i++) {
        const struct glint_field *f = &sec->fields[i];
        char *p = (char *)base + f->offset;
        switch (f->type) {
        case GLINT_FIELD_INT:
        case GLINT_FIELD_ENUM: *(int *)(void *)p = (int)f->def[0]; break;
        case GLINT_FIELD_NUMBER: *(double *)(void *)p = f->def[0]; break;
        case GLINT_FIELD_VEC:
            for (k = 0; k < f->size; k++) ((double *)(void *)p)[k] = f->def[k];
            break;
        case GLINT_FIELD_SECTION: glint_load_defaults(f->sub, base); break;
        default: break;
        }
    }
}

void glint_scene_defaults(struct glint_scene *scene)
{
    memset(scene, 0, sizeof *scene);
    glint_load_defaults(&glint_load_top, scene);
}

void glint_material_defaults(struct glint_material *mat)
{
    memset(mat, 0, sizeof *mat);
    glint_load_defaults(&glint_load_material, mat);
    mat->ior = 1.0; /* the ior row's reader has no table default */
    mat->ior_model.kind = GLINT_IOR_CONSTANT;
    mat->ior_model.n = 1.0;
    mat->has_checker = 0; /* the checker's defaults hold only once it is given */
}
