/* Unit tests of glint's image I/O (src/image/: the EXR and PNG writers, the OpenImageIO
 * reader, the OpenColorIO display transform): EXR round trip and metadata, extra named
 * channels (AOVs), the sRGB PNG display transform, the linear 16-bit PNG, atomic writes
 * and refused inputs. Images are generated here; nothing binary is kept. */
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
#include <sys/stat.h>
#include <unistd.h>

#include "../common/image_files.h"
#include "image/image_io.h"
#include "util/image.h"
#include "util/fileio.h"

/* Half a 16-bit code step: the largest error round-to-nearest may make. */
#define LINEAR16_TOLERANCE (0.5 / 65535.0)
/* float32 arithmetic in the check below: code/65535 computed in float can differ
 * from the double quotient by one float ulp of a value <= 1. */
#define FLOAT_ULP_AT_ONE 1.2e-7

/* |got - want| <= tol, in double (cmocka's float assertion works in float). */
#define assert_near(got, want, tol) \
    assert_true(fabs((double)(got) - (double)(want)) <= (double)(tol))

/* A w x h image with values that exercise the float format: fractions that are
 * not dyadic, values above 1, tiny values and zero. */
static struct glint_image make_image(int w, int h)
{
    struct glint_image img = {0};
    size_t i, n = (size_t)w * (size_t)h * 3u;
    img.width = w;
    img.height = h;
    img.rgb = malloc(n * sizeof(float));
    assert_non_null(img.rgb);
    for (i = 0; i < n; ++i)
        img.rgb[i] = (float)((double)(i % 97) / 7.0 + 1e-6 * (double)(i % 5));
    img.rgb[0] = 0.0f;
    img.rgb[1] = 1e-30f;
    img.rgb[2] = 12345.678f;
    return img;
}

static void test_exr_round_trip_bit_exact(void **state)
{
    struct glint_error err;
    char path[512];
    struct glint_image img = make_image(37, 23), back = {0};
    (void)state;
    glint_test_path(path, sizeof path, "round.exr");
    assert_int_equal(glint_image_write(path, &img, NULL, 0, &err), GLINT_OK);
    assert_int_equal(glint_image_read(path, &back, &err), GLINT_OK);
    assert_int_equal(back.width, 37);
    assert_int_equal(back.height, 23);
    assert_memory_equal(back.rgb, img.rgb, 37u * 23u * 3u * sizeof(float));
    free(back.rgb);
    free(img.rgb);
}

static void test_exr_attributes(void **state)
{
    struct glint_error err;
    char path[512], cmd[1024], out[8192];
    struct glint_image img = make_image(8, 4);
    const struct glint_image_attr attrs[2] = {
        {"glint:scene", "scenes/four_spheres.yaml"},
        {"glint:stats", "primary=32 shadow=64"},
    };
    (void)state;
    glint_test_path(path, sizeof path, "attrs.exr");
    assert_int_equal(glint_image_write(path, &img, attrs, 2, &err), GLINT_OK);
    /* Read the header back with OpenImageIO's own tool, independently of glint. */
    snprintf(cmd, sizeof cmd, "oiiotool --info -v '%s' 2>&1", path);
    assert_int_equal(glint_test_command_output(cmd, out, sizeof out), 0);
    assert_non_null(strstr(out, "glint:scene: \"scenes/four_spheres.yaml\""));
    assert_non_null(strstr(out, "glint:stats: \"primary=32 shadow=64\""));
    assert_non_null(strstr(out, "compression: \"zip\""));
    assert_non_null(strstr(out, "float"));
    free(img.rgb);
}

static void test_png_srgb_half_is_188(void **state)
{
    struct glint_error err;
    char path[512];
    struct glint_image img = {0}, back = {0};
    /* Linear values and their sRGB 8-bit codes from the IEC 61966-2-1 curve:
     * 0.5 -> 1.055 * 0.5^(1/2.4) - 0.055 = 0.735357 -> 188;
     * 0.001 -> 12.92 * 0.001 = 0.01292 -> 3; 0 -> 0; 1 -> 255; 2 clamps to 255;
     * -1 clamps to 0. */
    const float in[6] = {0.5f, 0.001f, 0.0f, 1.0f, 2.0f, -1.0f};
    const int code[6] = {188, 3, 0, 255, 255, 0};
    int i;
    (void)state;
    img.width = 2;
    img.height = 1;
    img.rgb = malloc(sizeof in);
    assert_non_null(img.rgb);
    memcpy(img.rgb, in, sizeof in);
    glint_test_path(path, sizeof path, "srgb.png");
    assert_int_equal(glint_image_write(path, &img, NULL, 0, &err), GLINT_OK);
    assert_int_equal(glint_image_read(path, &back, &err), GLINT_OK);
    assert_int_equal(back.width, 2);
    for (i = 0; i < 6; ++i)
        assert_int_equal((int)lround((double)back.rgb[i] * 255.0), code[i]);
    free(back.rgb);
    free(img.rgb);
}

/* The display codes are made in strips of rows on several threads; every code of
 * a PNG must be the one the transform of the whole image gives at once (here on
 * 37 rows: strips of 16, 16 and a short one), in every PNG of one write. The
 * values sweep [-0.1, 1.2] finely, so a strip put in the wrong rows or a wrong
 * pixel count would change codes. */
static void test_png_strips_match_whole_transform(void **state)
{
    struct glint_error err, errs[3];
    glint_status status[3];
    char p0[512], p1[512], p2[512];
    const char *paths[3] = {p0, p1, p2};
    struct glint_image img = {0}, back = {0};
    const int w = 53, h = 37;
    const size_t n = (size_t)w * (size_t)h * 3u;
    float *whole;
    size_t i;
    int k;
    (void)state;
    img.width = w;
    img.height = h;
    img.rgb = malloc(n * sizeof(float));
    whole = malloc(n * sizeof(float));
    assert_non_null(img.rgb);
    assert_non_null(whole);
    for (i = 0; i < n; ++i) img.rgb[i] = (float)(-0.1 + 1.3 * (double)i / (double)n);
    memcpy(whole, img.rgb, n * sizeof(float));
    assert_int_equal(glint_image_display_transform(whole, w, h, &err), GLINT_OK);
    glint_test_path(p0, sizeof p0, "strips0.png");
    glint_test_path(p1, sizeof p1, "strips.exr");
    glint_test_path(p2, sizeof p2, "strips2.png");
    assert_int_equal(glint_image_write_many(paths, 3, &img, NULL, 0, 2, status, errs), GLINT_OK);
    for (k = 0; k < 3; k += 2) {
        assert_int_equal(glint_image_read(paths[k], &back, &err), GLINT_OK);
        assert_int_equal(back.width, w);
        assert_int_equal(back.height, h);
        for (i = 0; i < n; ++i) {
            double v = whole[i] > 0.0f ? (whole[i] < 1.0f ? (double)whole[i] : 1.0) : 0.0;
            assert_int_equal((int)lround((double)back.rgb[i] * 255.0), (int)floor(v * 255.0 + 0.5));
        }
        free(back.rgb);
        back.rgb = NULL;
    }
    free(whole);
    free(img.rgb);
}

static void test_linear16_round_trip(void **state)
{
    struct glint_error err;
    char path[512];
    struct glint_image img = {0}, back = {0};
    size_t i, n;
    (void)state;
    img.width = 64;
    img.height = 16;
    n = (size_t)img.width * (size_t)img.height * 3u;
    img.rgb = malloc(n * sizeof(float));
    assert_non_null(img.rgb);
    for (i = 0; i < n; ++i) img.rgb[i] = (float)((double)i / (double)(n - 1));
    glint_test_path(path, sizeof path, "lin16.png");
    assert_int_equal(glint_image_write_linear16(path, &img, &err), GLINT_OK);
    assert_int_equal(glint_image_read(path, &back, &err), GLINT_OK);
    for (i = 0; i < n; ++i) {
        double e = fabs((double)back.rgb[i] - (double)img.rgb[i]);
        assert_true(e <= LINEAR16_TOLERANCE + FLOAT_ULP_AT_ONE);
    }
    /* The code of 0.5 is floor(0.5 * 65535 + 0.5) = 32768, POV-Ray's value. */
    img.rgb[0] = 0.5f;
    assert_int_equal(glint_image_write_linear16(path, &img, &err), GLINT_OK);
    free(back.rgb);
    assert_int_equal(glint_image_read(path, &back, &err), GLINT_OK);
    assert_int_equal((int)lround((double)back.rgb[0] * 65535.0), 32768);
    free(back.rgb);
    free(img.rgb);
}

static void test_failed_write_keeps_existing_file(void **state)
{
    struct glint_error err;
    char path[512], sub[512], subfile[1024];
    struct glint_image img = make_image(5, 5), other = make_image(6, 6);
    uint64_t before;
    (void)state;
    glint_test_path(path, sizeof path, "keep.exr");
    assert_int_equal(glint_image_write(path, &img, NULL, 0, &err), GLINT_OK);
    before = glint_test_file_hash(path);
    assert_true(before != 0);

    /* Non-finite pixel: refused, the existing file is unchanged. */
    other.rgb[7] = NAN;
    assert_int_equal(glint_image_write(path, &other, NULL, 0, &err), GLINT_EINVALID);
    assert_non_null(strstr(err.message, "not finite"));
    assert_true(glint_test_file_hash(path) == before);
    other.rgb[7] = INFINITY;
    assert_int_equal(glint_image_write(path, &other, NULL, 0, &err), GLINT_EINVALID);
    assert_true(glint_test_file_hash(path) == before);
    other.rgb[7] = 0.25f;

    /* A directory given as the output path is refused and left alone. */
    glint_test_path(sub, sizeof sub, "adir.exr");
    assert_int_equal(mkdir(sub, 0755), 0);
    assert_int_equal(glint_image_write(sub, &other, NULL, 0, &err), GLINT_EIO);

    /* An unwritable directory: the existing file in it stays as it was. Root
     * ignores permission bits, so as root the directory is made immutable
     * (chattr +i, which binds root too) instead. */
    {
        char cmd[1200];
        int locked;
        glint_test_path(sub, sizeof sub, "ro");
        assert_int_equal(mkdir(sub, 0755), 0);
        snprintf(subfile, sizeof subfile, "%s/keep.png", sub);
        assert_int_equal(glint_image_write(subfile, &img, NULL, 0, &err), GLINT_OK);
        before = glint_test_file_hash(subfile);
        if (geteuid() != 0) {
            locked = chmod(sub, 0555) == 0;
        } else {
            snprintf(cmd, sizeof cmd, "chattr +i '%s' 2>/dev/null", sub);
            locked = system(cmd) == 0;
        }
        if (locked) {
            assert_int_equal(glint_image_write(subfile, &other, NULL, 0, &err), GLINT_EIO);
            assert_non_null(strstr(err.message, subfile));
            assert_true(glint_test_file_hash(subfile) == before);
            assert_int_equal(glint_image_write_linear16(subfile, &other, &err), GLINT_EIO);
            assert_true(glint_test_file_hash(subfile) == before);
        } else {
            print_message("the unwritable-directory case was skipped: cannot lock %s\n", sub);
        }
        if (geteuid() != 0) {
            assert_int_equal(chmod(sub, 0755), 0);
        } else if (locked) {
            snprintf(cmd, sizeof cmd, "chattr -i '%s'", sub);
            assert_int_equal(system(cmd), 0);
        }
    }

    /* A missing directory. */
    glint_test_path(sub, sizeof sub, "no/such/dir/x.png");
    assert_int_equal(glint_image_write(sub, &other, NULL, 0, &err), GLINT_EIO);

    /* A successful write does replace the file. */
    assert_int_equal(glint_image_write(path, &other, NULL, 0, &err), GLINT_OK);
    assert_true(glint_test_file_hash(path) != before);
    free(img.rgb);
    free(other.rgb);
}

static void test_no_temporary_left_behind(void **state)
{
    struct glint_error err;
    char path[512];
    struct glint_image img = make_image(3, 3);
    (void)state;
    img.rgb[4] = NAN;
    glint_test_path(path, sizeof path, "nan.png");
    assert_int_equal(glint_image_write(path, &img, NULL, 0, &err), GLINT_EINVALID);
    glint_test_assert_no_temporary();
    free(img.rgb);
}

static void test_unknown_extension_and_bad_reads(void **state)
{
    struct glint_error err;
    char path[512];
    struct glint_image img = make_image(2, 2), back = {0};
    FILE *f;
    (void)state;
    glint_test_path(path, sizeof path, "x.tiff");
    assert_int_equal(glint_image_write(path, &img, NULL, 0, &err), GLINT_EUSAGE);
    assert_non_null(strstr(err.message, ".exr"));
    assert_non_null(strstr(err.message, ".png"));
    glint_test_path(path, sizeof path, "noext");
    assert_int_equal(glint_image_write(path, &img, NULL, 0, &err), GLINT_EUSAGE);

    glint_test_path(path, sizeof path, "missing.exr");
    assert_int_equal(glint_image_read(path, &back, &err), GLINT_EIO);
    assert_non_null(strstr(err.message, path));
    assert_null(back.rgb);

    glint_test_path(path, sizeof path, "garbage.png");
    f = fopen(path, "wb");
    assert_non_null(f);
    fputs("this is not a PNG file\n", f);
    fclose(f);
    assert_int_equal(glint_image_read(path, &back, &err), GLINT_EIO);
    assert_non_null(strstr(err.message, path));
    assert_int_equal(glint_image_read(glint_test_dir(), &back, &err), GLINT_EIO);
    free(img.rgb);
}

static void test_read_grey_and_alpha(void **state)
{
    struct glint_error err;
    char path[512], cmd[1024], out[1024];
    struct glint_image back = {0};
    (void)state;
    /* A grey 8-bit image of code 51 (0.2) and an RGBA 16-bit image made by
     * OpenImageIO's tool: grey expands to RGB, alpha is dropped. */
    glint_test_path(path, sizeof path, "grey.png");
    snprintf(cmd, sizeof cmd,
             "oiiotool --pattern constant:color=0.2 4x3 1 -d uint8 -o '%s' 2>&1", path);
    assert_int_equal(glint_test_command_output(cmd, out, sizeof out), 0);
    assert_int_equal(glint_image_read(path, &back, &err), GLINT_OK);
    assert_int_equal(back.width, 4);
    assert_int_equal(back.height, 3);
    assert_near(back.rgb[0], 51.0 / 255.0, FLOAT_ULP_AT_ONE);
    assert_near(back.rgb[1], 51.0 / 255.0, FLOAT_ULP_AT_ONE);
    assert_near(back.rgb[35], 51.0 / 255.0, FLOAT_ULP_AT_ONE);
    free(back.rgb);

    glint_test_path(path, sizeof path, "rgba.tif");
    snprintf(cmd, sizeof cmd,
             "oiiotool --pattern constant:color=0.25,0.5,0.75,0.125 2x2 4 -d uint16 -o '%s' "
             "2>&1",
             path);
    assert_int_equal(glint_test_command_output(cmd, out, sizeof out), 0);
    assert_int_equal(glint_image_read(path, &back, &err), GLINT_OK);
    /* TIFF keeps the (associated) colour as given; 16-bit codes are
     * round(v * 65535): 0.25 -> 16384, 0.75 -> 49151. */
    assert_near(back.rgb[0], 16384.0 / 65535.0, FLOAT_ULP_AT_ONE);
    assert_near(back.rgb[2], 49151.0 / 65535.0, FLOAT_ULP_AT_ONE);
    assert_near(back.rgb[3], back.rgb[0], 0.0);
    free(back.rgb);
}

/* $OCIO replaces the shipped config: a config whose default view is the
 * identity writes linear 0.5 as code 128 (floor(0.5 * 255 + 0.5)); a missing
 * config is an error that leaves the existing file alone. */
static void test_ocio_environment(void **state)
{
    struct glint_error err;
    char path[512], cfg[512];
    struct glint_image img = make_image(2, 2), back = {0};
    uint64_t before;
    FILE *f;
    (void)state;
    img.rgb[0] = 0.5f;
    glint_test_path(path, sizeof path, "ocio.png");
    glint_test_path(cfg, sizeof cfg, "identity.ocio");
    f = fopen(cfg, "w");
    assert_non_null(f);
    fputs("ocio_profile_version: 2\n"
          "roles: {default: lin, scene_linear: lin}\n"
          "file_rules: [!<Rule> {name: Default, colorspace: default}]\n"
          "displays: {Identity: [!<View> {name: Raw, colorspace: lin}]}\n"
          "colorspaces:\n"
          "  - !<ColorSpace> {name: lin, isdata: false}\n",
          f);
    fclose(f);
    assert_int_equal(setenv("OCIO", cfg, 1), 0);
    assert_int_equal(glint_image_write(path, &img, NULL, 0, &err), GLINT_OK);
    assert_int_equal(glint_image_read(path, &back, &err), GLINT_OK);
    assert_int_equal((int)lround((double)back.rgb[0] * 255.0), 128);
    free(back.rgb);
    before = glint_test_file_hash(path);

    glint_test_path(cfg, sizeof cfg, "missing.ocio");
    assert_int_equal(setenv("OCIO", cfg, 1), 0);
    assert_int_equal(glint_image_write(path, &img, NULL, 0, &err), GLINT_EIO);
    assert_non_null(strstr(err.message, "missing.ocio"));
    assert_true(glint_test_file_hash(path) == before);
    /* EXR output does not use OpenColorIO. */
    glint_test_path(path, sizeof path, "ocio.exr");
    assert_int_equal(glint_image_write(path, &img, NULL, 0, &err), GLINT_OK);
    assert_int_equal(unsetenv("OCIO"), 0);

    /* Back to the shipped config: 188 again. */
    glint_test_path(path, sizeof path, "ocio.png");
    assert_int_equal(glint_image_write(path, &img, NULL, 0, &err), GLINT_OK);
    assert_int_equal(glint_image_read(path, &back, &err), GLINT_OK);
    assert_int_equal((int)lround((double)back.rgb[0] * 255.0), 188);
    free(back.rgb);
    free(img.rgb);
}

/* ---- extra per-pixel outputs (AOVs): util/image.h, docs/aov.md ----
 * The naming scheme, adding and finding channels, and a multi-channel EXR
 * written and read back with every value exact, while the beauty stays the same
 * bits as an RGB-only file and a PNG keeps the beauty only. */
#define AOV_W 7
#define AOV_H 5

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
    assert_int_equal(glint_image_create(&img, AOV_W, AOV_H, &err), GLINT_OK);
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
    for (i = 0; i < AOV_W * AOV_H; i++) assert_true(a[i] == 0.0f && b[i] == 0.0f);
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

static void make_aov_image(struct glint_image *img)
{
    struct glint_error err;
    int k, i;
    assert_int_equal(glint_image_create(img, AOV_W, AOV_H, &err), GLINT_OK);
    for (i = 0; i < AOV_W * AOV_H * 3; i++) img->rgb[i] = (float)((double)(i % 11) / 7.0);
    for (k = 0; k < NAMES; k++) {
        float *d = NULL;
        assert_int_equal(glint_image_add_channel(img, names[k], &d, &err), GLINT_OK);
        for (i = 0; i < AOV_W * AOV_H; i++)
            d[i] = (float)((double)(k + 1) * ((double)i - 12.5) / 3.0) * (k == 3 ? 1e-30f : 1.0f);
    }
}

static void test_exr_channels_round_trip(void **state)
{
    struct glint_error err;
    struct glint_image img = {0}, back = {0}, plain = {0};
    char path[512], plain_path[512];
    (void)state;
    make_aov_image(&img);
    glint_test_path(path, sizeof path, "aov.exr");
    assert_int_equal(glint_image_write(path, &img, NULL, 0, &err), GLINT_OK);
    assert_int_equal(glint_image_read(path, &back, &err), GLINT_OK);
    /* every channel comes back under its name, bit for bit */
    glint_test_assert_same_image(&img, &back);

    /* the beauty of a file with extra channels is the beauty of an RGB-only file */
    plain.width = AOV_W;
    plain.height = AOV_H;
    plain.rgb = img.rgb;
    glint_test_path(plain_path, sizeof plain_path, "plain.exr");
    assert_int_equal(glint_image_write(plain_path, &plain, NULL, 0, &err), GLINT_OK);
    glint_image_destroy(&back);
    assert_int_equal(glint_image_read(plain_path, &back, &err), GLINT_OK);
    assert_int_equal(back.channel_count, 0);
    assert_memory_equal(back.rgb, img.rgb, sizeof(float) * AOV_W * AOV_H * 3);
    glint_image_destroy(&back);

    /* a PNG holds the beauty only */
    glint_test_path(path, sizeof path, "aov.png");
    assert_int_equal(glint_image_write(path, &img, NULL, 0, &err), GLINT_OK);
    assert_int_equal(glint_image_read(path, &back, &err), GLINT_OK);
    assert_int_equal(back.channel_count, 0);
    glint_image_destroy(&back);

    /* a non-finite value in a channel is refused, naming the channel and pixel */
    glint_image_find_channel(&img, "stokes.S1")[AOV_W + 2] = NAN;
    glint_test_path(path, sizeof path, "nan.exr");
    assert_int_equal(glint_image_write(path, &img, NULL, 0, &err), GLINT_EINVALID);
    assert_non_null(strstr(err.message, "stokes.S1"));
    assert_non_null(strstr(err.message, "(2, 1)"));
    assert_int_equal(access(path, F_OK), -1);
    glint_image_destroy(&img);
}

int main(void)
{
    const struct CMUnitTest tests[] = {
        cmocka_unit_test(test_exr_round_trip_bit_exact),
        cmocka_unit_test(test_exr_attributes),
        cmocka_unit_test(test_png_srgb_half_is_188),
        cmocka_unit_test(test_png_strips_match_whole_transform),
        cmocka_unit_test(test_linear16_round_trip),
        cmocka_unit_test(test_failed_write_keeps_existing_file),
        cmocka_unit_test(test_no_temporary_left_behind),
        cmocka_unit_test(test_unknown_extension_and_bad_reads),
        cmocka_unit_test(test_read_grey_and_alpha),
        cmocka_unit_test(test_ocio_environment),
        cmocka_unit_test(test_channel_names),
        cmocka_unit_test(test_add_and_find),
        cmocka_unit_test(test_exr_channels_round_trip),
    };
    return cmocka_run_group_tests(tests, glint_test_dir_setup, glint_test_dir_teardown);
}
