/* glint effect analysis: a scene calls for an effect when some object, light or
 * setting can make it change a pixel. The tracer skips every code path whose effect
 * is absent, so this analysis must never leave out an effect that matters: the
 * effects test renders each scene with this mask and with every effect forced on
 * and requires bit-identical images.
 *
 * Which rays can be inside which medium drives most answers:
 *   - a ray enters an object's region only by refraction, so only objects whose
 *     material has refract > 0 (and the fills of such shells) are media a ray can
 *     travel in, plus whatever contains the camera (its initial medium stack);
 *   - total internal reflection and Fresnel reflection need an interface between
 *     two different indices; with one index everywhere R = 0 and no ray bends.
 * The same containment rules give glint_effects_check_media, which refuses media
 * arrangements the medium stack cannot represent. */
#include "scene/effects.h"

#include <math.h>
#include <stdbool.h>
#include <stddef.h>
#include <stdio.h>

#include "geom/shape.h"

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

/* ---- geometry of media ------------------------------------------------------ */

/* Two unit plane normals are treated as parallel when |n1 x n2| is below this:
 * the loader normalises normals to within a few ulps, so planes written with the
 * same (or opposite) normal give a cross product of ~1e-16; 1e-12 keeps a wide
 * margin while any deliberately tilted plane (1e-12 rad is 1 mm at 1000 km) is
 * far above it. */
#define GLINT_MEDIA_PARALLEL_EPS 1e-12

static int is_refractive(const struct glint_scene *scene, const struct glint_object *ob)
{
    return scene->materials[ob->material].refract > 0.0;
}

static int absorbs(const struct glint_material *m)
{
    return m->absorption.x > 0.0 || m->absorption.y > 0.0 || m->absorption.z > 0.0;
}

/* The bounding surfaces of a medium: an object's glint_shape_boundaries. */
struct media_surfaces {
    int count;
    struct glint_boundary b[GLINT_BOUNDARIES_MAX];
};

static void surfaces_of(const struct glint_object *ob, struct media_surfaces *s)
{
    s->count = glint_shape_boundaries(&ob->shape, s->b);
}

enum surface_relation { SURF_APART = 0, SURF_CROSS, SURF_COINCIDE };

/* Whether two surfaces cut each other (so one region is partly inside and partly
 * outside the other), coincide, or stay apart (disjoint, nested, or touching at
 * one point, which no ray of positive measure sees). */
static enum surface_relation surface_relation(const struct glint_boundary *a,
                                              const struct glint_boundary *b)
{
    bool a_plane = a->kind == GLINT_BOUNDARY_PLANE, b_plane = b->kind == GLINT_BOUNDARY_PLANE;
    if (!a_plane && !b_plane) {
        double d = glint_vec3_length(glint_vec3_sub(a->c, b->c));
        if (d == 0.0 && a->r == b->r) return SURF_COINCIDE;
        /* two spheres intersect in a circle iff |r1 - r2| < d < r1 + r2 */
        return (fabs(a->r - b->r) < d && d < a->r + b->r) ? SURF_CROSS : SURF_APART;
    }
    if (a_plane && b_plane) {
        double cr = glint_vec3_length(glint_vec3_cross(a->c, b->c));
        double dt = glint_vec3_dot(a->c, b->c);
        if (cr > GLINT_MEDIA_PARALLEL_EPS) return SURF_CROSS; /* tilted planes meet */
        if (dt > 0.0) /* same orientation: nested half-spaces unless the same plane */
            return a->r == b->r ? SURF_COINCIDE : SURF_APART;
        /* opposite normals: {n.p < a} and {n.p > -b} overlap in a slab if a > -b */
        if (a->r == -b->r) return SURF_COINCIDE;
        return a->r > -b->r ? SURF_CROSS : SURF_APART;
    }
    {
        const struct glint_boundary *pl = a_plane ? a : b, *sp = a_plane ? b : a;
        double h = glint_vec3_dot(pl->c, sp->c) - pl->r; /* signed centre height */
        return fabs(h) < sp->r ? SURF_CROSS : SURF_APART;
    }
}

/* Whether object inner lies inside a stack-holding region of object outer (the two
 * are known not to cross): 1 if the region holds an entry of outer's on the
 * medium stack (its solid, or a filled cavity), else 0. */
static int stack_entry_around(const struct glint_object *outer, const struct glint_object *inner)
{
    struct glint_boundary hull[GLINT_BOUNDARIES_MAX];
    (void)glint_shape_boundaries(&inner->shape, hull);
    return glint_effects_region_material(outer, glint_shape_region_around(&outer->shape, hull)) >=
           0;
}

/* ---- effect analysis -------------------------------------------------------- */

unsigned glint_effects_analyze(const struct glint_scene *scene,
                               const struct glint_render_settings *settings)
{
    unsigned e = 0;
    int k, j, any_refraction = 0, fresnel_modes = 0, nested = 0, distinct_iors = 0;
    double ior0 = scene->ambient_ior;

    /* surfaces: what each object's material does where a ray hits it */
    for (k = 0; k < scene->object_count; k++) {
        const struct glint_material *m = &scene->materials[scene->objects[k].material];
        if (m->reflect + m->refract < 1.0) e |= GLINT_EFFECT_DIRECT;
        if (m->reflect > 0.0) e |= GLINT_EFFECT_REFLECTION;
        if (m->refract > 0.0) {
            any_refraction = 1;
            if (m->fresnel != GLINT_FRESNEL_NONE) fresnel_modes = 1;
        }
        if (m->has_checker) e |= GLINT_EFFECT_TEXTURE;
    }

    /* media a ray can travel in: refractive objects, fills of refractive shells,
     * and every region containing the camera */
    for (k = 0; k < scene->object_count; k++) {
        const struct glint_object *ob = &scene->objects[k];
        int media[3], n = 0, cam = glint_effects_material_at(ob, scene->camera.position);
        if (is_refractive(scene, ob)) {
            media[n++] = ob->material;
            if (glint_shape_has_cavity(&ob->shape) && ob->fill_material >= 0)
                media[n++] = ob->fill_material;
        }
        if (cam >= 0) media[n++] = cam;
        for (j = 0; j < n; j++) {
            const struct glint_material *m = &scene->materials[media[j]];
            if (absorbs(m)) e |= GLINT_EFFECT_ABSORPTION;
            if (m->ior != ior0) distinct_iors = 1;
        }
    }

    if (any_refraction) {
        e |= GLINT_EFFECT_REFRACTION;
        /* with one index everywhere no interface exists: every Fresnel mode gives
         * R = 0 and no ray is totally reflected, so neither changes a pixel */
        if (distinct_iors) {
            e |= GLINT_EFFECT_REFLECTION; /* total internal reflection */
            if (fresnel_modes) e |= GLINT_EFFECT_FRESNEL;
        }
        /* media inside media: a transparent shell (its cavity, air or a fill, is a
         * medium enclosed by the glass: the DESIGN's "glass shell, the air in its
         * cavity, and a liquid filling it"), or a medium region holding another
         * medium object */
        for (k = 0; k < scene->object_count && !nested; k++) {
            const struct glint_object *ob = &scene->objects[k];
            if (!is_refractive(scene, ob)) continue;
            if (glint_shape_has_cavity(&ob->shape)) nested = 1;
            for (j = 0; j < scene->object_count && !nested; j++)
                if (j != k && is_refractive(scene, &scene->objects[j]) &&
                    stack_entry_around(&scene->objects[j], ob))
                    nested = 1;
        }
        if (nested) e |= GLINT_EFFECT_NESTED_MEDIA;
    }
    if (scene->light_count > 0 && (e & GLINT_EFFECT_DIRECT)) e |= GLINT_EFFECT_SHADOWS;
    if (settings->spp > 1) e |= GLINT_EFFECT_ANTIALIASING;
    if (settings->threshold > 0.0 && (e & (GLINT_EFFECT_REFLECTION | GLINT_EFFECT_REFRACTION)))
        e |= GLINT_EFFECT_ADAPTIVE_DEPTH;
    return e;
}

/* ---- media the stack can represent ------------------------------------------ */

static const char *shape_name(const struct glint_object *ob)
{
    return glint_shape_name(ob->shape.kind);
}

/* The first pair of transparent objects whose surfaces cross or coincide, as an
 * error; GLINT_OK if there is none. */
static glint_status check_crossings(const struct glint_scene *scene, struct glint_error *err)
{
    int a, b, i, j;
    for (a = 0; a < scene->object_count; a++) {
        const struct glint_object *oa = &scene->objects[a];
        struct media_surfaces sa;
        if (!is_refractive(scene, oa)) continue;
        surfaces_of(oa, &sa);
        for (b = a + 1; b < scene->object_count; b++) {
            const struct glint_object *ob = &scene->objects[b];
            struct media_surfaces sb;
            if (!is_refractive(scene, ob)) continue;
            surfaces_of(ob, &sb);
            for (i = 0; i < sa.count; i++) {
                for (j = 0; j < sb.count; j++) {
                    enum surface_relation rel = surface_relation(&sa.b[i], &sb.b[j]);
                    if (rel == SURF_APART) continue;
                    return glint_error_set(
                        err, GLINT_EINVALID,
                        "%s:%d:%d: this transparent %s (object %d) and the %s of line %d "
                        "(object %d) %s; glint's medium stack needs transparent objects that "
                        "are nested or apart, so move or resize one of them (a liquid in a "
                        "glass is a hollow_sphere with fill:).",
                        scene->path, ob->line, ob->col, shape_name(ob), b + 1, shape_name(oa),
                        oa->line, a + 1,
                        rel == SURF_COINCIDE
                            ? "share a surface, so no ray can tell which medium it enters"
                            : "partly overlap, so the medium between their surfaces depends on "
                              "the order a ray crosses them");
                }
            }
        }
    }
    return GLINT_OK;
}

glint_status glint_effects_check_depth(const struct glint_scene *scene, struct glint_error *err)
{
    int a, b, deepest = 0, deepest_object = -1, held = 0;
    /* opaque objects around the camera: on every stack, never left (a ray stops
     * at an opaque surface) */
    for (a = 0; a < scene->object_count; a++)
        if (!is_refractive(scene, &scene->objects[a]) &&
            glint_effects_material_at(&scene->objects[a], scene->camera.position) >= 0)
            held++;
    /* nesting depth: a point inside k nested media holds k stack entries */
    for (a = 0; a < scene->object_count; a++) {
        int depth = 1;
        if (!is_refractive(scene, &scene->objects[a])) continue;
        for (b = 0; b < scene->object_count; b++)
            if (b != a && is_refractive(scene, &scene->objects[b]))
                depth += stack_entry_around(&scene->objects[b], &scene->objects[a]);
        if (depth > deepest) {
            deepest = depth;
            deepest_object = a;
        }
    }
    if (held + deepest <= GLINT_MEDIUM_STACK_MAX) return GLINT_OK;
    if (deepest_object < 0)
        return glint_error_set(err, GLINT_EINVALID,
                               "%s: the camera lies inside %d objects, more than the %d "
                               "glint's medium stack holds; move the camera or remove some of "
                               "the objects around it.",
                               scene->path, held, GLINT_MEDIUM_STACK_MAX);
    {
        const struct glint_object *ob = &scene->objects[deepest_object];
        return glint_error_set(err, GLINT_EINVALID,
                               "%s:%d:%d: this %s (object %d) lies inside %d nested transparent "
                               "media%s, more than the %d glint's medium stack holds; remove "
                               "some of the enclosing objects.",
                               scene->path, ob->line, ob->col, shape_name(ob), deepest_object + 1,
                               held + deepest,
                               held > 0 ? " (counting the opaque objects around the camera)" : "",
                               GLINT_MEDIUM_STACK_MAX);
    }
}

glint_status glint_effects_check_media(const struct glint_scene *scene, struct glint_error *err)
{
    glint_status st = check_crossings(scene, err);
    if (st != GLINT_OK) return st;
    return glint_effects_check_depth(scene, err);
}
