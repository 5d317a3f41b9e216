/* glint: the shadow cache (render/tracer.c, occluded) changes no pixel.
 *
 * Each thread remembers, per light and recursion depth, the object that
 * blocked its last opaque shadow ray and tries it first. Over the SPD scenes of scenes/spd (rings,
 * tetra, balls: the hierarchy, opaque shadows, several lights), every pixel
 * is traced three ways and must agree bit for bit:
 *   - with a context zeroed before each pixel (the cache as good as empty);
 *   - with one context kept across the image (the cache as a render uses it);
 *   - with a context whose cache is filled before each pixel with arbitrary
 *     entries: objects that block nothing, objects behind the light, indices
 *     out of range and negative ones.
 * The kept context must hold a blocker after some pixels, or the scene
 * tests nothing. */
#include <setjmp.h>
#include <stdarg.h>
#include <stddef.h>
#include <stdint.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

#include <cmocka.h>

#include "render/tracer.h"
#include "scene/effects.h"
#include "scene/scene.h"

#include "../common/test_rng.h"

/* Pixels a side: enough for blocked and lit neighbours on every scene. */
#define SIDE 48

static int rnd_int(int n) /* uniform in [0, n) */
{
    return (int)((glint_test_bits() >> 33) % (uint64_t)n);
}

static int same(glint_vec3 a, glint_vec3 b)
{
    return memcmp(&a.x, &b.x, sizeof a.x) == 0 && memcmp(&a.y, &b.y, sizeof a.y) == 0 &&
           memcmp(&a.z, &b.z, sizeof a.z) == 0;
}

static void check_scene(const char *name)
{
    char path[4096];
    const char *root = getenv("GLINT_SOURCE_ROOT");
    struct glint_scene *scene = NULL;
    struct glint_error err;
    struct glint_render_settings st;
    struct glint_tracer tr;
    struct glint_trace_ctx kept, fresh, seeded;
    int i, j, k, remembered = 0;
    glint_error_clear(&err);
    snprintf(path, sizeof path, "%s/scenes/spd/%s", root && *root ? root : ".", name);
    if (glint_scene_load(path, &scene, &err) != GLINT_OK) fail_msg("%s", err.message);
    st = scene->settings;
    st.width = st.height = SIDE;
    if (glint_tracer_init(&tr, scene, &st, glint_effects_analyze(scene, &st),
                          GLINT_TRACER_ACCEL_AUTO, &err) != GLINT_OK)
        fail_msg("%s", err.message);
    assert_true(tr.use_bvh);
    assert_true(tr.do_shadows);
    memset(&kept, 0, sizeof kept);
    for (j = 0; j < SIDE; j++) {
        for (i = 0; i < SIDE; i++) {
            glint_vec3 a, b, c;
            memset(&fresh, 0, sizeof fresh);
            memset(&seeded, 0, sizeof seeded);
            for (k = 0; k < GLINT_SHADOW_CACHE_SLOTS; k++)
                seeded.shadow_blocker[k] = rnd_int(scene->object_count + 10) - 4;
            a = glint_tracer_pixel_sample(&tr, &fresh, i, j, 0.5, 0.5);
            b = glint_tracer_pixel_sample(&tr, &kept, i, j, 0.5, 0.5);
            c = glint_tracer_pixel_sample(&tr, &seeded, i, j, 0.5, 0.5);
            if (!same(a, b) || !same(a, c))
                fail_msg("%s pixel %d,%d: %.17g %.17g %.17g fresh, %.17g %.17g %.17g kept, "
                         "%.17g %.17g %.17g seeded",
                         name, i, j, a.x, a.y, a.z, b.x, b.y, b.z, c.x, c.y, c.z);
            assert_int_equal(fresh.stats.shadow, seeded.stats.shadow);
            for (k = 0; k < GLINT_SHADOW_CACHE_SLOTS; k++)
                remembered += kept.shadow_blocker[k] > 0;
        }
    }
    printf("%s: %ld shadow rays, a blocker remembered %d times after a pixel\n", name,
           (long)kept.stats.shadow, remembered);
    assert_true(remembered > 0);
    glint_tracer_destroy(&tr);
    glint_scene_destroy(scene);
}

static void test_rings(void **state)
{
    (void)state;
    check_scene("rings-2.nff");
}

static void test_tetra(void **state)
{
    (void)state;
    check_scene("tetra-3.nff");
}

static void test_balls(void **state)
{
    (void)state;
    check_scene("balls-2.nff");
}

int main(void)
{
    const struct CMUnitTest tests[] = {
        cmocka_unit_test(test_rings),
        cmocka_unit_test(test_tetra),
        cmocka_unit_test(test_balls),
    };
    return cmocka_run_group_tests(tests, NULL, NULL);
}
