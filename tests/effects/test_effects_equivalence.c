/* Effect-driven tracing: the tracer skips the code of every effect the analysis
 * leaves out, so the analysis must never leave out one that changes a pixel.
 *  - every .yaml scene in scenes/ renders bit-identically with the analysed effect
 *    mask and with every effect forced on;
 *  - a diffuse-only scene does no secondary, medium, Fresnel or Beer work at all;
 *  - the analysis names what small scenes call for, and not more. */
#define _POSIX_C_SOURCE 200809L
#include <setjmp.h>
#include <stdarg.h>
#include <stddef.h>
#include <stdint.h>
#include <cmocka.h>
#include <glob.h>
#include <math.h>

#include "../common/glint_test.h"
#include "fx_util.h"

/* Equivalence renders are small: every scene twice, and each pixel still goes
 * through the full recursion of its scene's depth. */
#define EQ_WIDTH 160
#define EQ_HEIGHT 120

static int render_scene(const struct glint_scene *s, int force_all, struct glint_image *img,
                        struct glint_stats *stats)
{
    struct glint_render_options opt;
    struct glint_error err;
    glint_error_clear(&err);
    glint_render_options_init(&opt, s);
    opt.settings.width = EQ_WIDTH;
    opt.settings.height = EQ_HEIGHT;
    opt.force_all_effects = force_all;
    if (glint_render(s, &opt, img, stats, &err) != GLINT_OK) {
        fprintf(stderr, "%s: %s\n", s->path, err.message);
        return 0;
    }
    return 1;
}

/* First differing pixel of two same-sized images, -1 if they are bit-identical. */
static long first_difference(const struct glint_image *a, const struct glint_image *b)
{
    size_t n = (size_t)a->width * (size_t)a->height * 3u, k;
    if (a->width != b->width || a->height != b->height) return 0;
    if (memcmp(a->rgb, b->rgb, n * sizeof(float)) == 0) return -1;
    for (k = 0; k < n; k++)
        if (memcmp(&a->rgb[k], &b->rgb[k], sizeof(float)) != 0) return (long)(k / 3u);
    return -1;
}

/* Renders s both ways and fails with the first differing pixel. */
static void check_equivalent(const struct glint_scene *s)
{
    struct glint_image analysed, forced;
    struct glint_stats st_a, st_f;
    long px;
    assert_true(render_scene(s, 0, &analysed, &st_a));
    assert_true(render_scene(s, 1, &forced, &st_f));
    assert_int_equal(st_f.effects, GLINT_EFFECT_ALL);
    assert_int_equal(st_a.effects, glint_effects_analyze(s, &s->settings));
    px = first_difference(&analysed, &forced);
    if (px >= 0)
        fail_msg("%s: pixel (%ld, %ld) differs with every effect forced on: analysed "
                 "(%.9g, %.9g, %.9g), forced (%.9g, %.9g, %.9g)",
                 s->path, px % EQ_WIDTH, px / EQ_WIDTH, (double)analysed.rgb[3 * px],
                 (double)analysed.rgb[3 * px + 1], (double)analysed.rgb[3 * px + 2],
                 (double)forced.rgb[3 * px], (double)forced.rgb[3 * px + 1],
                 (double)forced.rgb[3 * px + 2]);
    /* the analysed render never does more work than the forced one */
    assert_true(st_a.reflected <= st_f.reflected);
    assert_true(st_a.refracted <= st_f.refracted);
    assert_true(st_a.fresnel_evals <= st_f.fresnel_evals);
    assert_true(st_a.beer_evals <= st_f.beer_evals);
    assert_true(st_a.medium_ops <= st_f.medium_ops);
    glint_image_destroy(&analysed);
    glint_image_destroy(&forced);
}

static void test_every_scene_file(void **state)
{
    char pattern[GLINT_PATH_MAX];
    glob_t g;
    size_t k;
    (void)state;
    snprintf(pattern, sizeof pattern, "%s/scenes/*.yaml", fx_source_root());
    assert_int_equal(glob(pattern, 0, NULL, &g), 0);
    /* the course scenes and this area's five experiments at least */
    assert_true(g.gl_pathc >= 10);
    for (k = 0; k < g.gl_pathc; k++) {
        struct glint_scene *s = NULL;
        struct glint_error err;
        glint_error_clear(&err);
        if (glint_scene_load(g.gl_pathv[k], &s, &err) != GLINT_OK)
            fail_msg("%s", err.message);
        check_equivalent(s);
        glint_scene_destroy(s);
    }
    globfree(&g);
}

static struct glint_scene *from_string(const char *yaml)
{
    struct glint_scene *s = NULL;
    struct glint_error err;
    glint_error_clear(&err);
    if (glint_scene_load_string(yaml, strlen(yaml), "inline.yaml", &s, &err) != GLINT_OK)
        fail_msg("%s", err.message);
    return s;
}

/* Materials nobody uses (glass, liquid, Fresnel) must not switch anything on. */
static const char diffuse_yaml[] =
    "camera: {position: [0, 1.5, -6], look_at: [0, 0.8, 0], fov_deg: 50}\n"
    "background: [0.2, 0.3, 0.5]\n"
    "lights: [{position: [-4, 8, -6]}]\n"
    "materials:\n"
    "  floor: {checker: {a: [0.9, 0.9, 0.9], b: [0.1, 0.1, 0.1], size: 1}}\n"
    "  red: {kd: [0.8, 0.1, 0.1], ks: [0.5, 0.5, 0.5], shininess: 20}\n"
    "  unused_glass: {refract: 1, ior: 1.5, fresnel: exact, absorption: [1, 1, 1]}\n"
    "  unused_mirror: {reflect: 1}\n"
    "objects:\n"
    "  - {plane: {normal: [0, 1, 0], offset: 0}, material: floor}\n"
    "  - {sphere: {center: [0, 1, 0], radius: 1}, material: red}\n"
    "  - {sphere: {center: [2, 0.5, 1], radius: 0.5}, material: red}\n";

static void test_diffuse_scene_does_no_optics_work(void **state)
{
    struct glint_scene *s = from_string(diffuse_yaml);
    struct glint_image img;
    struct glint_stats st;
    (void)state;
    assert_int_equal(glint_effects_analyze(s, &s->settings),
                     GLINT_EFFECT_DIRECT | GLINT_EFFECT_SHADOWS | GLINT_EFFECT_TEXTURE);
    assert_true(render_scene(s, 0, &img, &st));
    assert_int_equal(st.primary, (uint64_t)EQ_WIDTH * EQ_HEIGHT);
    assert_true(st.shadow > 0);
    assert_int_equal(st.reflected, 0);
    assert_int_equal(st.refracted, 0);
    assert_int_equal(st.tir, 0);
    assert_int_equal(st.medium_ops, 0);
    assert_int_equal(st.fresnel_evals, 0);
    assert_int_equal(st.beer_evals, 0);
    assert_int_equal(st.max_depth_reached, 0);
    glint_image_destroy(&img);
    check_equivalent(s);
    glint_scene_destroy(s);
}

/* The counters the diffuse test reads as zero do count: a filled, absorbing
 * Fresnel shell makes every one of them positive. */
static void test_counters_count(void **state)
{
    struct glint_scene *s = fx_load("absorbing-hollow.yaml");
    struct glint_image img;
    struct glint_stats st;
    (void)state;
    assert_non_null(s);
    assert_true(render_scene(s, 0, &img, &st));
    assert_true(st.reflected > 0);
    assert_true(st.refracted > 0);
    assert_true(st.medium_ops > 0);
    assert_true(st.fresnel_evals > 0);
    assert_true(st.beer_evals > 0);
    glint_image_destroy(&img);
    glint_scene_destroy(s);
}

/* The camera inside an opaque absorbing ball: no ray refracts, but the primary
 * segment runs through the medium, so Beer must apply with the analysed mask
 * exactly as with everything on. */
static void test_camera_in_opaque_absorbing_medium(void **state)
{
    struct glint_scene *s = from_string(
        "camera: {position: [0, 0, 0], look_at: [0, 0, 1]}\n"
        "lights: [{position: [0, 1, 0]}]\n"
        "materials:\n"
        "  fog: {ka: [1, 1, 1], kd: [0, 0, 0], absorption: [0.5, 0.2, 0.1]}\n"
        "  red: {kd: [0.8, 0.1, 0.1]}\n"
        "objects:\n"
        "  - {sphere: {center: [0, 0, 0], radius: 3}, material: fog}\n"
        "  - {sphere: {center: [0, 0, 2], radius: 0.5}, material: red}\n");
    unsigned e = glint_effects_analyze(s, &s->settings);
    struct glint_tracer tr;
    glint_vec3 c;
    (void)state;
    assert_true(e & GLINT_EFFECT_ABSORPTION);
    assert_false(e & GLINT_EFFECT_REFRACTION);
    check_equivalent(s);
    /* a ray missing the red ball sees the fog ball's inside (ka = 1, C = white) from
     * 3 units away: exp(-c 3) */
    assert_true(fx_tracer(s, &s->settings, &tr));
    c = fx_trace(&tr, s->camera.position, glint_vec3_make(0, -1, 0), NULL, NULL, NULL);
    glint_assert_near(c.x, exp(-1.5), 1e-15);
    glint_assert_near(c.y, exp(-0.6), 1e-15);
    glint_assert_near(c.z, exp(-0.3), 1e-15);
    glint_tracer_destroy(&tr);
    glint_scene_destroy(s);
}

/* An absorbing but opaque ball the camera is outside of: no ray is ever inside it,
 * so absorption is not called for. */
static void test_absorption_needs_a_reachable_medium(void **state)
{
    struct glint_scene *s = from_string(
        "camera: {position: [0, 0, -5]}\n"
        "materials:\n"
        "  ink: {kd: [0.2, 0.2, 0.8], absorption: [1, 1, 1]}\n"
        "  liquid: {ior: 1.33, absorption: [1, 1, 1]}\n"
        "  stone: {kd: [0.5, 0.5, 0.5]}\n"
        "objects:\n"
        "  - {sphere: {center: [0, 0, 0], radius: 1}, material: ink}\n"
        "  - {hollow_sphere: {center: [3, 0, 0], radius: 1, thickness: 0.1}, material: stone,"
        " fill: liquid}\n");
    (void)state;
    assert_int_equal(glint_effects_analyze(s, &s->settings), GLINT_EFFECT_DIRECT);
    check_equivalent(s);
    glint_scene_destroy(s);
}

/* Index-matched media: no interface, so no TIR, and Fresnel gives R = 0. */
static void test_index_matched_needs_no_reflection(void **state)
{
    struct glint_scene *s = from_string(
        "camera: {position: [0, 0, -5]}\n"
        "background: [1, 1, 1]\n"
        "ambient_ior: 1.333\n"
        "materials:\n"
        "  a: {refract: 1, ior: 1.333, fresnel: schlick, absorption: [0.5, 0.1, 0.1]}\n"
        "objects:\n"
        "  - {sphere: {center: [0, 0, 0], radius: 1}, material: a}\n"
        "  - {sphere: {center: [2.5, 0, 0], radius: 1}, material: a}\n");
    unsigned e;
    (void)state;
    e = glint_effects_analyze(s, &s->settings);
    assert_int_equal(e, GLINT_EFFECT_REFRACTION | GLINT_EFFECT_ABSORPTION);
    check_equivalent(s);
    /* one index differing from the rest brings reflection (TIR) and Fresnel back */
    s->ambient_ior = 1.0;
    e = glint_effects_analyze(s, &s->settings);
    assert_true(e & GLINT_EFFECT_REFLECTION);
    assert_true(e & GLINT_EFFECT_FRESNEL);
    check_equivalent(s);
    glint_scene_destroy(s);
}

/* nested_media: only for media actually inside media. */
static void test_nested_media_by_containment(void **state)
{
    struct glint_scene *s = from_string(
        "camera: {position: [0, 0, -5]}\n"
        "materials:\n"
        "  glass: {refract: 1, ior: 1.5}\n"
        "  water: {refract: 1, ior: 1.333}\n"
        "objects:\n"
        "  - {sphere: {center: [-1.5, 0, 0], radius: 1}, material: glass}\n"
        "  - {sphere: {center: [1.5, 0, 0], radius: 1}, material: water}\n");
    (void)state;
    /* apart: not nested */
    assert_false(glint_effects_analyze(s, &s->settings) & GLINT_EFFECT_NESTED_MEDIA);
    /* water ball inside the glass ball */
    s->objects[0].shape.sphere.center = glint_vec3_make(0, 0, 0);
    s->objects[0].shape.sphere.radius = 2.0;
    s->objects[1].shape.sphere.center = glint_vec3_make(0.5, 0, 0);
    s->objects[1].shape.sphere.radius = 0.5;
    assert_true(glint_effects_analyze(s, &s->settings) & GLINT_EFFECT_NESTED_MEDIA);
    check_equivalent(s);
    /* camera inside a water ball holding nothing: one medium, not nested */
    s->object_count = 1;
    s->objects[0].material = 1;
    s->objects[0].shape.sphere.radius = 10.0;
    assert_false(glint_effects_analyze(s, &s->settings) & GLINT_EFFECT_NESTED_MEDIA);
    check_equivalent(s);
    glint_scene_destroy(s);
}

int main(void)
{
    const struct CMUnitTest tests[] = {
        cmocka_unit_test(test_every_scene_file),
        cmocka_unit_test(test_diffuse_scene_does_no_optics_work),
        cmocka_unit_test(test_counters_count),
        cmocka_unit_test(test_camera_in_opaque_absorbing_medium),
        cmocka_unit_test(test_absorption_needs_a_reachable_medium),
        cmocka_unit_test(test_index_matched_needs_no_reflection),
        cmocka_unit_test(test_nested_media_by_containment),
    };
    return cmocka_run_group_tests(tests, NULL, NULL);
}
