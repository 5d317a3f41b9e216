/* glint: no NaN or Inf ever reaches an image. Traces >= 10^7 random rays (fixed,
 * printed seed) through
 *   - the course scene (scenes/course-spheres.yaml), as written and with exact
 *     Fresnel and absorption switched on for its glass,
 *   - thin glass shells (inner radius 1 - 1e-6), empty and filled, nested,
 *   - rays starting exactly on a surface (sphere, shell wall, plane),
 *   - boxes and cylinders, and CSG objects (a lens, a bitten sphere, a thin
 *     prism of half-spaces, a union with coincident surfaces),
 * with every effect enabled, and renders a camera inside a sphere and inside a
 * thin shell's wall; asserts stats.nonfinite == 0 (the tracer counts non-finite
 * hit points, normals, weights, directions and colours) and that every returned
 * colour is finite.
 * The ray count is GLINT_STRESS_RAYS (environment) or STRESS_RAYS; builds with
 * AddressSanitizer trace STRESS_RAYS_ASAN rays by default (__SANITIZE_ADDRESS__).
 * Usage: test_nan_stress [SEED] */
#include <math.h>
#include <setjmp.h>
#include <stdarg.h>
#include <stddef.h>
#include <stdint.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>
#include <time.h>

#include <cmocka.h>
#include <omp.h>

#include "../render/scene_builder.h"
#include "geom/sphere.h"
#include "render/render.h"
#include "render/tracer.h"
#include "scene/effects.h"

/* 10^7 rays: the count the stress requirement names; ~9 s on 2 idle cores. */
#define STRESS_RAYS 10000000LL
/* Under ASan+UBSan every ray costs ~3x more (measured: 2.7 us against 0.9 us) and
 * the suite runs everything twice over; 2 * 10^6 keeps this test near 6 s and still
 * gives each family hundreds of thousands of rays. */
#define STRESS_RAYS_ASAN 2000000LL

#if defined(__SANITIZE_ADDRESS__)
#define STRESS_DEFAULT STRESS_RAYS_ASAN
#else
#define STRESS_DEFAULT STRESS_RAYS
#endif

/* Rays per work chunk: each chunk has its own generator state derived from the
 * seed and its index, so the rays are the same for any thread count. */
#define STRESS_CHUNK 4096

#define DEFAULT_SEED 0x676c696e74ull /* "glint" */

static uint64_t stress_seed = DEFAULT_SEED;
static long long stress_rays = STRESS_DEFAULT;

static uint64_t splitmix64(uint64_t *s)
{
    uint64_t x = (*s += 0x9e3779b97f4a7c15ull);
    x = (x ^ (x >> 30)) * 0xbf58476d1ce4e5b9ull;
    x = (x ^ (x >> 27)) * 0x94d049bb133111ebull;
    return x ^ (x >> 31);
}

static double unit(uint64_t *s)
{
    return (double)(splitmix64(s) >> 11) * (1.0 / 9007199254740992.0);
}

static glint_vec3 random_dir(uint64_t *s)
{
    double z = 2.0 * unit(s) - 1.0, phi = 2.0 * GLINT_PI * unit(s);
    double r = sqrt(fmax(0.0, 1.0 - z * z));
    return glint_vec3_make(r * cos(phi), r * sin(phi), z);
}

/* Some rays get exactly axis-aligned or exactly grazing directions, which
 * random sampling never produces. */
static glint_vec3 special_dir(uint64_t *s)
{
    static const glint_vec3 axes[6] = {{1, 0, 0}, {-1, 0, 0}, {0, 1, 0},
                                       {0, -1, 0}, {0, 0, 1}, {0, 0, -1}};
    return axes[splitmix64(s) % 6u];
}

static glint_vec3 random_in_box(uint64_t *s, double half)
{
    return glint_vec3_make((2.0 * unit(s) - 1.0) * half, (2.0 * unit(s) - 1.0) * half,
                           (2.0 * unit(s) - 1.0) * half);
}

/* A point exactly on object k's surface (reprojected onto spheres; planes:
 * dot(n, p) == offset up to one rounding; boxes and cylinders: moved onto the
 * face or side by the shape's own surface routine). */
static glint_vec3 point_on(const struct glint_object *ob, uint64_t *s, int inner)
{
    struct glint_boundary b[GLINT_BOUNDARIES_MAX];
    int n = glint_shape_boundaries(&ob->shape, b);
    const struct glint_boundary *sf = &b[inner && n > 1 ? 1 : 0];
    if (sf->kind == GLINT_BOUNDARY_SOLID) { /* where a ray from the centre leaves it */
        glint_vec3 d = random_dir(s);
        struct glint_span sp[GLINT_SPANS_MAX];
        struct glint_surface_point pt;
        if (glint_shape_spans(&ob->shape, sf->c, d, sp) != 1) return sf->c;
        glint_shape_surface(&ob->shape, sp[0].surface_out, sf->c, d, sp[0].t_out, &pt);
        return pt.point;
    }
    if (sf->kind == GLINT_BOUNDARY_PLANE) {
        glint_vec3 p = random_in_box(s, 10.0);
        double off = glint_vec3_dot(sf->c, p) - sf->r;
        return glint_vec3_madd(p, sf->c, -off);
    }
    return glint_sphere_reproject(sf->c, sf->r, glint_vec3_madd(sf->c, random_dir(s), sf->r));
}

struct family_result {
    long long rays;
    struct glint_stats stats;
    long long nonfinite_returned;
    double seconds;
};

static void stats_sum(struct glint_stats *a, const struct glint_stats *b)
{
    a->primary += b->primary;
    a->shadow += b->shadow;
    a->reflected += b->reflected;
    a->refracted += b->refracted;
    a->tir += b->tir;
    a->nonfinite += b->nonfinite;
    a->medium_overflow += b->medium_overflow;
}

static double now(void)
{
    struct timespec ts;
    clock_gettime(CLOCK_MONOTONIC, &ts);
    return (double)ts.tv_sec + 1e-9 * (double)ts.tv_nsec;
}

/* Traces `rays` rays through scene with every effect on. Ray kinds, in turn:
 * 0 random origin and direction, 1 random origin aimed at an object's surface,
 * 2 origin exactly on a surface leaving along a random direction, 3 as 2 with an
 * axis direction, 4 aimed along an axis from a random origin. The media of each
 * origin come from glint_media_at, as for a camera placed there. */
static void stress_family(const char *name, const struct glint_scene *scene, long long rays,
                          uint64_t family_seed, struct family_result *res)
{
    struct glint_tracer tr;
    struct glint_error err;
    long long chunks = (rays + STRESS_CHUNK - 1) / STRESS_CHUNK, c;
    int threads = omp_get_max_threads(), k;
    struct glint_trace_ctx *ctxs = calloc((size_t)threads, sizeof *ctxs);
    long long bad_returned = 0;
    double t0 = now();
    assert_non_null(ctxs);
    assert_int_equal(glint_tracer_init(&tr, scene, &scene->settings, GLINT_EFFECT_ALL, GLINT_TRACER_ACCEL_AUTO, &err),
                     GLINT_OK);
#pragma omp parallel for schedule(dynamic, 1) reduction(+ : bad_returned)
    for (c = 0; c < chunks; c++) {
        struct glint_trace_ctx *ctx = &ctxs[omp_get_thread_num()];
        uint64_t s = stress_seed ^ (family_seed * 0x100000001b3ull) ^ ((uint64_t)c << 20);
        long long i, end = (c + 1) * STRESS_CHUNK < rays ? (c + 1) * STRESS_CHUNK : rays;
        for (i = c * STRESS_CHUNK; i < end; i++) {
            const struct glint_object *ob =
                &scene->objects[splitmix64(&s) % (uint64_t)scene->object_count];
            glint_vec3 o, d, col;
            struct glint_medium_stack media;
            switch (i % 5) {
            case 0:
                o = random_in_box(&s, 8.0);
                d = random_dir(&s);
                break;
            case 1:
                o = random_in_box(&s, 8.0);
                d = glint_vec3_normalize(glint_vec3_sub(point_on(ob, &s, (int)(i & 8)), o));
                if (!(glint_vec3_length2(d) > 0.5)) d = random_dir(&s);
                break;
            case 2:
                o = point_on(ob, &s, (int)(i & 8));
                d = random_dir(&s);
                break;
            case 3:
                o = point_on(ob, &s, (int)(i & 8));
                d = special_dir(&s);
                break;
            default:
                o = random_in_box(&s, 8.0);
                d = special_dir(&s);
                break;
            }
            /* a scene the stress builds never nests deeper than the stack */
            if (glint_media_at(scene, o, &media, NULL) != GLINT_OK) {
                bad_returned++;
                continue;
            }
            ctx->stats.primary++;
            col = glint_tracer_trace_ray(&tr, ctx, o, d, &media);
            if (!glint_vec3_isfinite(col)) bad_returned++;
        }
    }
    glint_tracer_destroy(&tr);
    memset(res, 0, sizeof *res);
    for (k = 0; k < threads; k++) stats_sum(&res->stats, &ctxs[k].stats);
    res->rays = rays;
    res->nonfinite_returned = bad_returned;
    res->seconds = now() - t0;
    free(ctxs);
    print_message("%-28s %10lld rays %11llu shadow %11llu refl %11llu refr %9llu tir "
                  "nonfinite %llu returned-nonfinite %lld  %.2f s\n",
                  name, rays, (unsigned long long)res->stats.shadow,
                  (unsigned long long)res->stats.reflected,
                  (unsigned long long)res->stats.refracted,
                  (unsigned long long)res->stats.tir,
                  (unsigned long long)res->stats.nonfinite, bad_returned, res->seconds);
    if (res->stats.nonfinite != 0 || bad_returned != 0)
        fail_msg("%s: %llu non-finite values in the tracer, %lld non-finite colours returned "
                 "(seed %#llx)",
                 name, (unsigned long long)res->stats.nonfinite, bad_returned,
                 (unsigned long long)stress_seed);
}

static struct glint_scene *load_course(void)
{
    const char *root = getenv("GLINT_SOURCE_ROOT");
    char path[GLINT_PATH_MAX];
    struct glint_scene *s = NULL;
    struct glint_error err;
    snprintf(path, sizeof path, "%s/scenes/course-spheres.yaml", root ? root : GLINT_SOURCE_ROOT);
    if (glint_scene_load(path, &s, &err) != GLINT_OK) fail_msg("%s", err.message);
    return s;
}

/* Share of the ray budget per family, in tenths: the course scene 4 + 3, thin
 * shells 1 (each of their rays spawns ~40 more), surfaces 2, and boxes and
 * cylinders 1 and CSG objects 1 on top of the 10^7. */
static long long share(int parts)
{
    return stress_rays * parts / 10;
}

static void course_scene(void **state)
{
    struct glint_scene *s = load_course();
    struct family_result r;
    (void)state;
    stress_family("course-spheres", s, share(4), 1, &r);
    glint_scene_destroy(s);
}

/* The course scene with exact Fresnel, Schlick2 and absorption on its glass: TIR,
 * Fresnel and Beer paths on every refractive sphere. */
static void course_scene_fresnel_beer(void **state)
{
    struct glint_scene *s = load_course();
    struct family_result r;
    int k;
    (void)state;
    for (k = 0; k < s->material_count; k++) {
        struct glint_material *m = &s->materials[k];
        if (m->refract > 0.0) {
            m->fresnel = (k % 2) ? GLINT_FRESNEL_EXACT : GLINT_FRESNEL_SCHLICK2;
            m->absorption = glint_vec3_make(0.5, 0.0, 40.0);
        }
    }
    stress_family("course-spheres fresnel+beer", s, share(3), 2, &r);
    glint_scene_destroy(s);
}

/* Thin shells: inner radius 1 - 1e-6, empty (air cavity), filled with water, and
 * a thin shell nested inside another one; a floor plane. */
static struct glint_scene *thin_shells(void)
{
    struct glint_scene *s = tsb_new(4, 5, 2);
    int glass = tsb_material(s, "glass"), water = tsb_material(s, "water");
    int floor_m = tsb_material(s, "floor"), mirror = tsb_material(s, "mirror");
    s->materials[glass].refract = 0.9;
    s->materials[glass].reflect = 0.1;
    s->materials[glass].ior = 1.5;
    s->materials[glass].fresnel = GLINT_FRESNEL_EXACT;
    s->materials[glass].absorption = glint_vec3_make(0.0, 2.0, 1e6);
    s->materials[glass].ks = glint_vec3_make(1.0, 1.0, 1.0);
    s->materials[water].refract = 1.0;
    s->materials[water].ior = 1.333;
    s->materials[water].fresnel = GLINT_FRESNEL_SCHLICK2;
    s->materials[water].absorption = glint_vec3_make(0.3, 0.05, 0.0);
    s->materials[floor_m].has_checker = 1;
    s->materials[mirror].reflect = 1.0;
    tsb_plane(s, glint_vec3_make(0.0, 1.0, 0.0), -1.5, floor_m);
    tsb_hollow(s, glint_vec3_make(0.0, 0.0, 0.0), 1.0, 1e-6, glass, -1);
    tsb_hollow(s, glint_vec3_make(2.5, 0.0, 0.0), 1.0, 1e-6, glass, water);
    tsb_hollow(s, glint_vec3_make(-2.5, 0.0, 0.0), 1.0, 1e-6, glass, -1);
    tsb_hollow(s, glint_vec3_make(-2.5, 0.0, 0.0), 0.5, 1e-6, glass, water);
    tsb_light(s, glint_vec3_make(-5.0, 8.0, -6.0), glint_vec3_make(1.0, 1.0, 1.0));
    tsb_light(s, glint_vec3_make(0.0, 0.0, 0.0), glint_vec3_make(0.5, 0.5, 0.5));
    s->settings.max_depth = 6;
    return s;
}

static void thin_shell_scene(void **state)
{
    struct glint_scene *s = thin_shells();
    struct family_result r;
    (void)state;
    stress_family("thin shells (1 - 1e-6)", s, share(1), 3, &r);
    glint_scene_destroy(s);
}

/* Surfaces at 1e-4 and 1e6 scale, and 1e6 from the origin, in one scene: rays of
 * family 2 and 3 start exactly on them. */
static void surface_origins(void **state)
{
    struct glint_scene *s = tsb_new(2, 5, 1);
    int glass = tsb_material(s, "glass"), mirror = tsb_material(s, "mirror");
    struct family_result r;
    (void)state;
    s->materials[glass].refract = 1.0;
    s->materials[glass].ior = 2.42;
    s->materials[glass].fresnel = GLINT_FRESNEL_SCHLICK;
    s->materials[mirror].reflect = 0.7;
    tsb_sphere(s, glint_vec3_make(0.0, 0.0, 0.0), 1e-4, glass);
    tsb_sphere(s, glint_vec3_make(0.0, -1e6 - 2.0, 0.0), 1e6, mirror);
    tsb_sphere(s, glint_vec3_make(1e6, 0.0, 0.0), 1.0, glass);
    tsb_hollow(s, glint_vec3_make(3.0, 0.0, 0.0), 1.0, 1e-6, glass, -1);
    tsb_plane(s, glint_vec3_make(0.0, 0.0, 1.0), 7.0, mirror);
    tsb_light(s, glint_vec3_make(0.0, 5.0, -5.0), glint_vec3_make(1.0, 1.0, 1.0));
    stress_family("surfaces, 1e-4 and 1e6", s, share(2), 4, &r);
    glint_scene_destroy(s);
}

/* Boxes and cylinders: a rotated glass cube, a slab 1e-6 thick, a thin
 * non-uniformly scaled rod, a cylinder standing exactly on the floor (a cap in
 * the floor's plane), a tiny and a far box; rays of families 2 and 3 start on
 * their faces, edges included. */
static void boxes_and_cylinders(void **state)
{
    struct glint_scene *s = tsb_new(3, 8, 1);
    int glass = tsb_material(s, "glass"), floor_m = tsb_material(s, "floor");
    int mirror = tsb_material(s, "mirror"), k;
    struct family_result r;
    (void)state;
    s->materials[glass].refract = 0.95;
    s->materials[glass].reflect = 0.05;
    s->materials[glass].ior = 1.5;
    s->materials[glass].fresnel = GLINT_FRESNEL_EXACT;
    s->materials[glass].absorption = glint_vec3_make(0.2, 0.0, 3.0);
    s->materials[floor_m].has_checker = 1;
    s->materials[mirror].reflect = 0.8;
    tsb_plane(s, glint_vec3_make(0.0, 1.0, 0.0), -1.0, floor_m);
    k = tsb_box(s, glint_vec3_make(-0.5, -0.5, -0.5), glint_vec3_make(0.5, 0.5, 0.5), glass);
    glint_transform_rotate(tsb_xf(s, k), glint_vec3_make(35.0, 45.0, 0.0));
    k = tsb_box(s, glint_vec3_make(-1.0, -1.0, 0.0), glint_vec3_make(1.0, 1.0, 1e-6), glass);
    glint_transform_translate(tsb_xf(s, k), glint_vec3_make(0.0, 0.0, -2.0));
    k = tsb_cylinder(s, glint_vec3_make(0, 0, 0), glint_vec3_make(0, 0, 1), 0.5, glass);
    glint_transform_scale(tsb_xf(s, k), glint_vec3_make(0.01, 1.0, 4.0));
    glint_transform_rotate(tsb_xf(s, k), glint_vec3_make(0.0, 90.0, 30.0));
    glint_transform_translate(tsb_xf(s, k), glint_vec3_make(2.0, 0.0, 0.0));
    tsb_cylinder(s, glint_vec3_make(-2.5, -1.0, 0.0), glint_vec3_make(-2.5, 1.0, 0.0), 0.7, glass);
    tsb_box(s, glint_vec3_make(3.0, 3.0, 3.0), glint_vec3_make(3.0001, 3.0001, 3.0001), glass);
    tsb_box(s, glint_vec3_make(1e6, -1.0, 0.0), glint_vec3_make(1e6 + 1.0, 1.0, 1.0), mirror);
    tsb_light(s, glint_vec3_make(-3.0, 6.0, -5.0), glint_vec3_make(1.0, 1.0, 1.0));
    s->settings.max_depth = 8;
    stress_family("boxes and cylinders", s, share(1), 5, &r);
    glint_scene_destroy(s);
}

/* CSG objects: a biconvex lens, a sphere with a slot bitten out (difference
 * with a box whose faces meet the sphere at grazing angles), a transformed
 * prism (a box cut by two half-spaces), a union of overlapping spheres with
 * coincident surfaces, and a nested node; rays of families 2 and 3 start on
 * their surfaces (where a ray from the bounds' centre leaves them). */
static void csg_objects(void **state)
{
    static const char yaml[] =
        "camera: {position: [0, 1, -6], look_at: [0, 0.5, 0]}\n"
        "lights: [{position: [-3, 6, -4]}]\n"
        "materials:\n"
        "  glass: {refract: 0.95, reflect: 0.05, ior: 1.5, fresnel: exact, absorption: [0.2, 0, 3]}\n"
        "  floor: {checker: {a: [1, 1, 1], b: [0, 0, 0], size: 1}}\n"
        "objects:\n"
        "  - {plane: {normal: [0, 1, 0], offset: -1}, material: floor}\n"
        "  - intersection:\n"
        "      - {sphere: {center: [0, 0, -1.7], radius: 2}}\n"
        "      - {sphere: {center: [0, 0, 1.7], radius: 2}}\n"
        "    transform: [{rotate: [10, 20, 0]}]\n"
        "    material: glass\n"
        "  - difference:\n"
        "      - {sphere: {center: [3, 0, 0], radius: 1}}\n"
        "      - {box: {min: [3.5, -0.25, -2], max: [4.5, 0.25, 2]}}\n"
        "      - {box: {min: [2, 1 , -1], max: [4, 2, 1]}}\n"
        "    material: glass\n"
        "  - intersection:\n"
        "      - {box: {min: [-1, -1, -1], max: [1, 1, 1]}}\n"
        "      - {plane: {normal: [1, 1, 0], offset: 0.5}}\n"
        "      - {plane: {normal: [-1, 1, 0], offset: 0.5}}\n"
        "    transform: [{scale: [1, 1e-3, 2]}, {rotate: [0, 45, 0]}, {translate: [-3, 0, 0]}]\n"
        "    material: glass\n"
        "  - union:\n"
        "      - {sphere: {center: [-0.5, 0, 4], radius: 1}}\n"
        "      - {sphere: {center: [0.5, 0, 4], radius: 1}}\n"
        "      - {sphere: {center: [0.5, 0, 4], radius: 1}}\n"
        "      - difference:\n"
        "          - {cylinder: {base: [0, -1, 4], apex: [0, 1, 4], radius: 0.3}}\n"
        "          - {box: {min: [-0.3, -1, 3.7], max: [0.3, 1, 4.3]}}\n"
        "    material: glass\n";
    struct glint_scene *s = NULL;
    struct glint_error err;
    struct family_result r;
    (void)state;
    if (glint_scene_load_string(yaml, sizeof yaml - 1, "csg.yaml", &s, &err) != GLINT_OK)
        fail_msg("%s", err.message);
    s->settings.max_depth = 8;
    stress_family("csg objects", s, share(1), 6, &r);
    glint_scene_destroy(s);
}

/* A camera inside a glass sphere and a camera inside a thin shell's wall (between
 * radius 1 - 1e-6 and 1): whole renders, every pixel finite, nothing counted. */
static void camera_inside(void **state)
{
    const glint_vec3 positions[2] = {{2.5, 0.0, 0.0}, {0.0, 0.0, -(1.0 - 0.5e-6)}};
    const char *names[2] = {"camera inside water-filled shell", "camera inside a 1e-6 wall"};
    int k;
    (void)state;
    for (k = 0; k < 2; k++) {
        struct glint_scene *s = thin_shells();
        struct glint_render_options opt;
        struct glint_image img;
        struct glint_stats st;
        struct glint_error err;
        long long bad = 0, i;
        s->camera.position = positions[k];
        s->camera.look_at = glint_vec3_make(0.0, 0.2, 3.0);
        glint_render_options_init(&opt, s);
        opt.settings.width = 160;
        opt.settings.height = 120;
        opt.force_all_effects = 1;
        assert_int_equal(glint_render(s, &opt, &img, &st, &err), GLINT_OK);
        for (i = 0; i < 160LL * 120 * 3; i++)
            if (!isfinite(img.rgb[i])) bad++;
        print_message("%-34s %llu primary %llu refracted nonfinite %llu, bad pixels %lld\n",
                      names[k], (unsigned long long)st.primary,
                      (unsigned long long)st.refracted, (unsigned long long)st.nonfinite, bad);
        assert_int_equal(st.nonfinite, 0);
        assert_int_equal(bad, 0);
        glint_image_destroy(&img);
        glint_scene_destroy(s);
    }
}

/* The assertions above can fail: a scene built in code (bypassing the loader's
 * checks) with a NaN diffuse colour, and one with a NaN index of refraction, must
 * both be counted. The second one only shows up in the counters: a NaN weight
 * fails every "> 0" test and would silently drop the refracted branch. */
static void nonfinite_is_counted(void **state)
{
    int k;
    (void)state;
    for (k = 0; k < 2; k++) {
        struct glint_scene *s = tsb_new(1, 1, 1);
        int m = tsb_material(s, "bad");
        struct glint_tracer tr;
        struct glint_trace_ctx ctx;
        struct glint_medium_stack air;
        struct glint_error err;
        glint_vec3 c;
        if (k == 0) {
            s->materials[m].kd = glint_vec3_make(NAN, 0.5, 0.5);
        } else {
            s->materials[m].refract = 1.0;
            s->materials[m].ior = NAN;
        }
        tsb_sphere(s, glint_vec3_make(0.0, 0.0, 5.0), 1.0, m);
        tsb_light(s, glint_vec3_make(0.0, 5.0, 0.0), glint_vec3_make(1.0, 1.0, 1.0));
        assert_int_equal(glint_tracer_init(&tr, s, &s->settings, GLINT_EFFECT_ALL, GLINT_TRACER_ACCEL_AUTO, &err),
                         GLINT_OK);
        memset(&ctx, 0, sizeof ctx);
        air.count = 0;
        c = glint_tracer_trace_ray(&tr, &ctx, glint_vec3_make(0.0, 0.0, 0.0),
                                   glint_vec3_make(0.0, 0.0, 1.0), &air);
        print_message("NaN %s: colour %g %g %g, nonfinite %llu\n", k ? "ior" : "kd", c.x, c.y,
                      c.z, (unsigned long long)ctx.stats.nonfinite);
        assert_true(glint_vec3_isfinite(c));
        assert_true(ctx.stats.nonfinite > 0);
        glint_tracer_destroy(&tr);
        glint_scene_destroy(s);
    }
}

int main(int argc, char **argv)
{
    const struct CMUnitTest tests[] = {
        cmocka_unit_test(course_scene),   cmocka_unit_test(course_scene_fresnel_beer),
        cmocka_unit_test(thin_shell_scene), cmocka_unit_test(surface_origins),
        cmocka_unit_test(boxes_and_cylinders),
        cmocka_unit_test(csg_objects),
        cmocka_unit_test(camera_inside),  cmocka_unit_test(nonfinite_is_counted),
    };
    const char *env = getenv("GLINT_STRESS_RAYS");
    if (argc > 1) stress_seed = strtoull(argv[1], NULL, 0);
    if (env && *env) stress_rays = atoll(env);
    if (stress_rays < 10) stress_rays = 10;
    printf("NaN stress: seed %#llx, %lld rays (%s), %d threads\n",
           (unsigned long long)stress_seed, stress_rays,
           env && *env ? "GLINT_STRESS_RAYS" :
#if defined(__SANITIZE_ADDRESS__)
                       "sanitizer build default",
#else
                       "default",
#endif
           omp_get_max_threads());
    return cmocka_run_group_tests(tests, NULL, NULL);
}
