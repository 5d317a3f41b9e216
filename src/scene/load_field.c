/* glint scene file: sphere_field, a seeded generator of many spheres, so that a
 * scene of a million spheres is a few lines of YAML and loads in memory
 * proportional to its objects only (no document tree of millions of nodes).
 *
 * The algorithm, exactly (docs/scene-format.md repeats it): a 64-bit state starts
 * at the seed; each draw is splitmix64 (Steele, Lea and Flood 2014):
 *     state += 0x9E3779B97F4A7C15
 *     z = state; z = (z ^ (z >> 30)) * 0xBF58476D1CE4E5B9
 *     z = (z ^ (z >> 27)) * 0x94D049BB133111EB;  draw = z ^ (z >> 31)
 * (arithmetic mod 2^64), and u = (draw >> 11) * 2^-53, a double in [0, 1).
 * Sphere i (0-based, in order) takes four draws: x, y, z, r; its centre is
 * min + (max - min) * u per axis (each operation one IEEE double rounding, no
 * fused multiply-add), clamped to max, and its radius r0 + (r1 - r0) * u. Every
 * step is exact integer arithmetic or one correctly rounded double operation, so
 * the same seed gives the same spheres, bit for bit, on every machine. */
#include "scene/load_internal.h"

#include <limits.h>
#include <stddef.h>
#include <stdint.h>

#define COUNT(a) (sizeof(a) / sizeof((a)[0]))

/* 2^-53: a 53-bit integer times this is a double in [0, 1) with no rounding. */
#define UNIT_SCALE 0x1.0p-53

static uint64_t splitmix64(uint64_t *state)
{
    uint64_t z = (*state += UINT64_C(0x9E3779B97F4A7C15));
    z = (z ^ (z >> 30)) * UINT64_C(0xBF58476D1CE4E5B9);
    z = (z ^ (z >> 27)) * UINT64_C(0x94D049BB133111EB);
    return z ^ (z >> 31);
}

static double uniform(uint64_t *state)
{
    return (double)(splitmix64(state) >> 11) * UNIT_SCALE;
}

static double between(double lo, double hi, uint64_t *state)
{
    double v = lo + (hi - lo) * uniform(state);
    return v > hi ? hi : v; /* hi - lo may round up; the centre stays in the box */
}

void glint_load_field_generate(const struct glint_sphere_field *f, int material, int line,
                               int col, struct glint_object *out)
{
    uint64_t state = (uint64_t)f->seed;
    int i;
    for (i = 0; i < f->count; i++) {
        struct glint_object *o = &out[i];
        double x = between(f->min.x, f->max.x, &state);
        double y = between(f->min.y, f->max.y, &state);
        double z = between(f->min.z, f->max.z, &state);
        double r = between(f->radius[0], f->radius[1], &state);
        *o = (struct glint_object){0};
        o->shape.kind = GLINT_SHAPE_SPHERE;
        o->shape.sphere.center = glint_vec3_make(x, y, z);
        o->shape.sphere.radius = r;
        o->material = material;
        o->fill_material = -1;
        o->line = line; /* every sphere of the field is at the field's entry */
        o->col = col;
    }
}

/* min <= max on each axis, and r0 <= r1. */
static glint_status check_field(struct glint_load *ld, uint32_t node, void *base)
{
    const struct glint_sphere_field *f = base;
    static const char axis[] = "xyz";
    const double lo[3] = {f->min.x, f->min.y, f->min.z}, hi[3] = {f->max.x, f->max.y, f->max.z};
    int i;
    for (i = 0; i < 3; i++)
        if (lo[i] > hi[i])
            return glint_load_fail(ld, glint_load_map_get(ld, node, "max", NULL),
                                   "sphere_field max[%d] must be >= min[%d] (%c), got %.17g < "
                                   "%.17g.",
                                   i, i, axis[i], hi[i], lo[i]);
    if (f->radius[0] > f->radius[1])
        return glint_load_fail(ld, glint_load_map_get(ld, node, "radius", NULL),
                               "sphere_field radius must be [smallest, largest], got %.17g > "
                               "%.17g.",
                               f->radius[0], f->radius[1]);
    return GLINT_OK;
}

#define R(r) (&glint_load_ranges[r])
static const struct glint_field field_fields[] = {
    {.key = "count", .type = GLINT_FIELD_INT, .offset = offsetof(struct glint_sphere_field, count),
     .required = 1, .imin = 1, .imax = GLINT_SPHERE_FIELD_MAX, .doc = "number of spheres"},
    {.key = "seed", .type = GLINT_FIELD_INT, .offset = offsetof(struct glint_sphere_field, seed),
     .imin = 0, .imax = INT_MAX, .doc = "the generator's starting state"},
    {.key = "min", .type = GLINT_FIELD_VEC, .offset = offsetof(struct glint_sphere_field, min),
     .required = 1, .range = R(GLINT_RANGE_COORD), .size = 3,
     .doc = "lowest corner of the box of centres"},
    {.key = "max", .type = GLINT_FIELD_VEC, .offset = offsetof(struct glint_sphere_field, max),
     .required = 1, .range = R(GLINT_RANGE_COORD), .size = 3,
     .doc = "highest corner, >= min on each axis"},
    {.key = "radius", .type = GLINT_FIELD_VEC,
     .offset = offsetof(struct glint_sphere_field, radius), .required = 1,
     .range = R(GLINT_RANGE_LENGTH), .size = 2, .doc = "[smallest, largest] radius, r0 <= r1"},
};
const struct glint_section glint_load_sphere_field = {
    "sphere_field", field_fields, COUNT(field_fields), check_field,
    "Spheres at random centres in the box [min, max] with random radii in [r0, r1]; they may "
    "overlap (transparent ones that do are refused by the media check)."};
