/* glint render --effects-mask (render/effects_mask.h): the mask is read from the ray
 * tree without changing the image (bit for bit), the background has no effect, the
 * course scene shows reflection, refraction entering and leaving, TIR and the depth
 * limit and no absorption, and a scene with Beer shows absorption. The locus bits:
 * a floor seen from eye height is grazing and far near the horizon and neither at the
 * bottom of the image; Snell's window has its rim near the critical angle and its
 * centre not. */
#include <setjmp.h>
#include <stdarg.h>
#include <stddef.h>
#include <stdint.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

#include <cmocka.h>
#include <math.h>

#include "render/effects_mask.h"
#include "render/render.h"
#include "scene/scene.h"

static unsigned render_mask(const char *name, unsigned *first_row, int *identical)
{
    char path[4096];
    struct glint_scene *scene = NULL;
    struct glint_render_options opt;
    struct glint_image plain = {0}, masked = {0};
    struct glint_error err;
    unsigned all = 0;
    size_t k, n;
    int x;
    snprintf(path, sizeof path, "%s/scenes/%s", getenv("GLINT_SOURCE_ROOT"), name);
    assert_int_equal(glint_scene_load(path, &scene, &err), GLINT_OK);
    glint_render_options_init(&opt, scene);
    opt.settings.width = 64;
    opt.settings.height = 48;
    opt.threads = 2;
    assert_int_equal(glint_render(scene, &opt, &plain, NULL, &err), GLINT_OK);
    opt.effects_channel = 1;
    assert_int_equal(glint_render(scene, &opt, &masked, NULL, &err), GLINT_OK);
    assert_int_equal(masked.channel_count, 1);
    assert_string_equal(masked.channels[0].name, "effects.mask");
    n = (size_t)plain.width * (size_t)plain.height;
    *identical = memcmp(plain.rgb, masked.rgb, n * 3 * sizeof(float)) == 0;
    for (k = 0; k < n; k++) {
        float v = masked.channels[0].data[k];
        assert_true(v >= 0.0f && v < (float)(1u << (GLINT_MASK_LOCUS_FIRST + GLINT_MASK_LOCUS_COUNT)));
        /* no bit between the effects' and the loci's */
        assert_int_equal((unsigned)v & ((1u << GLINT_MASK_LOCUS_FIRST) - (1u << GLINT_MASK_EFFECT_COUNT)), 0);
        assert_true(v == (float)(unsigned)v);
        all |= (unsigned)v;
    }
    *first_row = 0;
    for (x = 0; x < plain.width; x++) *first_row |= (unsigned)masked.channels[0].data[x];
    glint_image_destroy(&plain);
    glint_image_destroy(&masked);
    glint_scene_destroy(scene);
    return all;
}

static void test_course_scene(void **state)
{
    unsigned top;
    int identical;
    unsigned all = render_mask("course-spheres.yaml", &top, &identical);
    (void)state;
    assert_true(identical);
    assert_int_equal(top, 0); /* the sky: no ray tree */
    assert_true(all & GLINT_MASK_REFLECTION);
    assert_true(all & GLINT_MASK_REFRACT_ENTER);
    assert_true(all & GLINT_MASK_REFRACT_LEAVE);
    assert_true(all & GLINT_MASK_TIR);
    assert_true(all & GLINT_MASK_DEPTH_LIMIT);
    assert_true(all & GLINT_MASK_SHADOW_BLOCKED);
    assert_false(all & GLINT_MASK_BEER);
    assert_false(all & GLINT_MASK_TRUNCATED);
}

static void test_beer_scene(void **state)
{
    unsigned top;
    int identical;
    unsigned all = render_mask("beer-depth.yaml", &top, &identical);
    (void)state;
    assert_true(identical);
    assert_true(all & GLINT_MASK_BEER);
}

/* The mask of the scene text at 64 x 48 (malloc'ed: the caller frees it). */
static float *mask_of(const char *text)
{
    struct glint_scene *scene = NULL;
    struct glint_render_options opt;
    struct glint_image img = {0};
    struct glint_error err;
    float *mask;
    assert_int_equal(glint_scene_load_string(text, strlen(text), "loci.yaml", &scene, &err), GLINT_OK);
    glint_render_options_init(&opt, scene);
    opt.settings.width = 64;
    opt.settings.height = 48;
    opt.threads = 2;
    opt.effects_channel = 1;
    assert_int_equal(glint_render(scene, &opt, &img, NULL, &err), GLINT_OK);
    mask = malloc(64 * 48 * sizeof *mask);
    assert_non_null(mask);
    memcpy(mask, img.channels[0].data, 64 * 48 * sizeof *mask);
    glint_image_destroy(&img);
    glint_scene_destroy(scene);
    return mask;
}

static unsigned at(const float *mask, int x, int y)
{
    return (unsigned)mask[y * 64 + x];
}

static void test_loci(void **state)
{
    /* the eye 1 above a floor, looking level at look_at 5 away: the bottom row looks
       23 deg down (cos_i 0.39, 2.5 away), the row below the horizon ~0.5 deg (cos_i
       0.008, over 100 away, past 3 x 5) */
    float *floor = mask_of("image: {width: 64, height: 48}\n"
                           "camera: {position: [0, 1, 0], look_at: [0, 1, 5], up: [0, 1, 0], fov_deg: 60}\n"
                           "lights: [{position: [0, 10, 0]}]\n"
                           "materials: {m: {kd: [0.5, 0.5, 0.5]}}\n"
                           "objects: [{plane: {normal: [0, 1, 0], offset: 0}, material: m}]\n");
    float *window;
    (void)state;
    assert_int_equal(at(floor, 32, 47) & (GLINT_MASK_GRAZING | GLINT_MASK_FAR), 0);
    assert_true(at(floor, 32, 24) & GLINT_MASK_GRAZING);
    assert_true(at(floor, 32, 24) & GLINT_MASK_FAR);
    assert_int_equal(at(floor, 32, 24) & GLINT_MASK_NEAR_CRITICAL, 0); /* no interface */
    assert_int_equal(at(floor, 32, 0), 0);                                /* the sky */
    free(floor);
    /* looking up from under water: the window's rim is the critical angle, 48.6 deg off
       the vertical; its centre is normal incidence */
    window = mask_of("image: {width: 64, height: 48}\n"
                     "camera: {position: [0, -1.5, 0], look_at: [0, 0, 0], up: [0, 0, 1], fov_deg: 130}\n"
                     "background: [0.5, 0.7, 1]\n"
                     "materials: {water: {refract: 1, ior: 1.333, ka: [0, 0, 0], kd: [0, 0, 0]}}\n"
                     "objects: [{plane: {normal: [0, 1, 0], offset: 0}, material: water}]\n");
    {
        /* each pixel's angle off the vertical from the pinhole camera (130 deg across,
           square pixels): the bit must be set within 0.3 deg of the critical angle
           and nowhere beyond 2 deg of it */
        const double pi = 3.14159265358979323846, theta_c = asin(1.0 / 1.333);
        double half = tan(65.0 * pi / 180.0);
        int x, y, rim = 0;
        for (y = 0; y < 48; y++)
            for (x = 0; x < 64; x++) {
                double u = (2.0 * (x + 0.5) / 64.0 - 1.0) * half;
                double v = (1.0 - 2.0 * (y + 0.5) / 48.0) * half * 48.0 / 64.0;
                double off = fabs(atan(sqrt(u * u + v * v)) - theta_c) * 180.0 / pi;
                int near = (at(window, x, y) & GLINT_MASK_NEAR_CRITICAL) != 0;
                rim += near;
                if (off < 0.3) assert_true(near);
                if (off > 2.0) assert_false(near);
            }
        assert_true(rim > 0);
    }
    free(window);
}

static void test_names(void **state)
{
    (void)state;
    assert_string_equal(glint_mask_effect_name(GLINT_MASK_TIR), "tir");
    assert_string_equal(glint_mask_effect_name(GLINT_MASK_DEPTH_LIMIT), "depth_limit");
    assert_null(glint_mask_effect_name(3u));
    assert_string_equal(glint_mask_locus_name(GLINT_MASK_FAR), "far");
    assert_string_equal(glint_mask_locus_name(GLINT_MASK_NEAR_CRITICAL), "near_critical");
    assert_null(glint_mask_locus_name(GLINT_MASK_TIR));
}

int main(void)
{
    const struct CMUnitTest tests[] = {
        cmocka_unit_test(test_course_scene),
        cmocka_unit_test(test_beer_scene),
        cmocka_unit_test(test_loci),
        cmocka_unit_test(test_names),
    };
    return cmocka_run_group_tests(tests, NULL, NULL);
}
