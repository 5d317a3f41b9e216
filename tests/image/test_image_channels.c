/* Unit tests of the extra per-pixel outputs (AOVs) of an image (util/image.h,
 * docs/aov.md): the naming scheme, adding and finding channels, and a
 * multi-channel EXR written and read back through OpenImageIO with every value
 * exact, while the beauty stays the same bits as an RGB-only file and a PNG
 * keeps the beauty only. */
#define _POSIX_C_SOURCE 200809L
#include <setjmp.h>
#include <stdarg.h>
#include <stddef.h>
#include <stdint.h>
#include <cmocka.h>

#include <math.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>
#include <unistd.h>

#include "image/image_io.h"
#include "util/image.h"

#define W 7
#define H 5

static char g_dir[256];

static int setup_dir(void **state)
{
    (void)state;
    snprintf(g_dir, sizeof g_dir, "/tmp/glint_image_channels_XXXXXX");
    return mkdtemp(g_dir) == NULL ? -1 : 0;
}

static int teardown_dir(void **state)
{
    char cmd[512];
    (void)state;
    snprintf(cmd, sizeof cmd, "rm -rf '%s'", g_dir);
    return system(cmd) == 0 ? 0 : -1;
}

static void test_channel_names(void **state)
{
    static const char *const good[] = {"weight.dropped", "stokes.S0", "stokes.S3",
                                       "effects.mask.refraction", "a.b",
                                       "l_2.c_3.D", "abcdefghijklmnopqrstuvwxyz.1234"};
    static const char *const bad[] = {"", "R", "G", "B", "A", "weight", ".a", "a.", "a..b",
                                      "a b.c", "a.b-c", "stokes.S\xc3\xa9",
                                      "abcdefghijklmnopqrstuvwxyz.12345"};
    struct glint_error err;
    size_t i;
    (void)state;
    for (i = 0; i < sizeof good / sizeof good[0]; i++)
        assert_int_equal(glint_image_check_channel_name(good[i], &err), GLINT_OK);
    for (i = 0; i < sizeof bad / sizeof bad[0]; i++) {
        assert_int_equal(glint_image_check_channel_name(bad[i], &err), GLINT_EINVALID);
        assert_true(strlen(err.message) > 0);
    }
    assert_int_equal(glint_image_check_channel_name(NULL, NULL), GLINT_EINVALID);
}

static void test_add_and_find(void **state)
{
    struct glint_error err;
    struct glint_image img = {0};
    float *a = NULL, *b = NULL;
    int i;
    (void)state;
    /* an image without pixels takes no channel */
    assert_int_equal(glint_image_add_channel(&img, "weight.dropped", &a, &err), GLINT_EINVALID);
    assert_int_equal(glint_image_create(&img, W, H, &err), GLINT_OK);
    assert_int_equal(img.channel_count, 0);
    assert_null(glint_image_find_channel(&img, "weight.dropped"));
    assert_int_equal(glint_image_add_channel(&img, "weight.dropped", &a, &err), GLINT_OK);
    assert_int_equal(glint_image_add_channel(&img, "stokes.S0", &b, &err), GLINT_OK);
    assert_int_equal(glint_image_add_channel(&img, "weight.dropped", NULL, &err), GLINT_EINVALID);
    assert_non_null(strstr(err.message, "already has"));
    assert_int_equal(glint_image_add_channel(&img, "R", NULL, &err), GLINT_EINVALID);
    assert_int_equal(img.channel_count, 2);
    assert_ptr_equal(glint_image_find_channel(&img, "weight.dropped"), a);
    assert_ptr_equal(glint_image_find_channel(&img, "stokes.S0"), b);
    assert_string_equal(img.channels[0].name, "weight.dropped");
    for (i = 0; i < W * H; i++) assert_true(a[i] == 0.0f && b[i] == 0.0f);
    glint_image_destroy(&img);
    assert_int_equal(img.channel_count, 0);
    assert_null(img.channels);
    assert_null(img.rgb);
    glint_image_destroy(&img); /* destroying an empty image is harmless */
}

/* A beauty with non-dyadic values and five named channels, each with values of
 * its own (large, tiny, negative), so a swapped or shifted channel shows. */
static const char *const names[] = {"weight.dropped", "stokes.S0", "stokes.S1", "stokes.S2",
                                    "effects.mask.refraction"};
#define NAMES ((int)(sizeof names / sizeof names[0]))

static void make_image(struct glint_image *img)
{
    struct glint_error err;
    int k, i;
    assert_int_equal(glint_image_create(img, W, H, &err), GLINT_OK);
    for (i = 0; i < W * H * 3; i++) img->rgb[i] = (float)((double)(i % 11) / 7.0);
    for (k = 0; k < NAMES; k++) {
        float *d = NULL;
        assert_int_equal(glint_image_add_channel(img, names[k], &d, &err), GLINT_OK);
        for (i = 0; i < W * H; i++)
            d[i] = (float)((double)(k + 1) * ((double)i - 12.5) / 3.0) * (k == 3 ? 1e-30f : 1.0f);
    }
}

static void test_exr_round_trip(void **state)
{
    struct glint_error err;
    struct glint_image img = {0}, back = {0}, plain = {0};
    char path[512], plain_path[512];
    int k;
    (void)state;
    make_image(&img);
    snprintf(path, sizeof path, "%s/aov.exr", g_dir);
    assert_int_equal(glint_image_write(path, &img, NULL, 0, &err), GLINT_OK);
    assert_int_equal(glint_image_read(path, &back, &err), GLINT_OK);
    assert_int_equal(back.width, W);
    assert_int_equal(back.height, H);
    assert_memory_equal(back.rgb, img.rgb, sizeof(float) * W * H * 3);
    /* every channel comes back under its name, bit for bit (EXR stores channels
     * sorted by name, so the order is not the order they were added in) */
    assert_int_equal(back.channel_count, NAMES);
    for (k = 0; k < NAMES; k++) {
        const float *d = glint_image_find_channel(&back, names[k]);
        assert_non_null(d);
        assert_memory_equal(d, glint_image_find_channel(&img, names[k]), sizeof(float) * W * H);
    }

    /* the beauty of a file with extra channels is the beauty of an RGB-only file */
    plain.width = W;
    plain.height = H;
    plain.rgb = img.rgb;
    snprintf(plain_path, sizeof plain_path, "%s/plain.exr", g_dir);
    assert_int_equal(glint_image_write(plain_path, &plain, NULL, 0, &err), GLINT_OK);
    glint_image_destroy(&back);
    assert_int_equal(glint_image_read(plain_path, &back, &err), GLINT_OK);
    assert_int_equal(back.channel_count, 0);
    assert_memory_equal(back.rgb, img.rgb, sizeof(float) * W * H * 3);
    glint_image_destroy(&back);

    /* a PNG holds the beauty only */
    snprintf(path, sizeof path, "%s/aov.png", g_dir);
    assert_int_equal(glint_image_write(path, &img, NULL, 0, &err), GLINT_OK);
    assert_int_equal(glint_image_read(path, &back, &err), GLINT_OK);
    assert_int_equal(back.channel_count, 0);
    glint_image_destroy(&back);

    /* a non-finite value in a channel is refused, naming the channel and pixel */
    glint_image_find_channel(&img, "stokes.S1")[W + 2] = NAN;
    snprintf(path, sizeof path, "%s/nan.exr", g_dir);
    assert_int_equal(glint_image_write(path, &img, NULL, 0, &err), GLINT_EINVALID);
    assert_non_null(strstr(err.message, "stokes.S1"));
    assert_non_null(strstr(err.message, "(2, 1)"));
    assert_int_equal(access(path, F_OK), -1);
    glint_image_destroy(&img);
}

int main(void)
{
    const struct CMUnitTest tests[] = {
        cmocka_unit_test(test_channel_names),
        cmocka_unit_test(test_add_and_find),
        cmocka_unit_test(test_exr_round_trip),
    };
    return cmocka_run_group_tests(tests, setup_dir, teardown_dir);
}
