/* glint render --effects-mask (render/effects_mask.h): the mask is read from the ray
 * tree without changing the image (bit for bit), the background has no effect, the
 * course scene shows reflection, refraction entering and leaving, TIR and the depth
 * limit and no absorption, and a scene with Beer shows absorption. */
#include <setjmp.h>
#include <stdarg.h>
#include <stddef.h>
#include <stdint.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

#include <cmocka.h>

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
        assert_true(v >= 0.0f && v < (float)(1u << GLINT_MASK_EFFECT_COUNT));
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

static void test_names(void **state)
{
    (void)state;
    assert_string_equal(glint_mask_effect_name(GLINT_MASK_TIR), "tir");
    assert_string_equal(glint_mask_effect_name(GLINT_MASK_DEPTH_LIMIT), "depth_limit");
    assert_null(glint_mask_effect_name(3u));
}

int main(void)
{
    const struct CMUnitTest tests[] = {
        cmocka_unit_test(test_course_scene),
        cmocka_unit_test(test_beer_scene),
        cmocka_unit_test(test_names),
    };
    return cmocka_run_group_tests(tests, NULL, NULL);
}
