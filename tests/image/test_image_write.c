/* Unit tests of glint's image writers (src/image/image_write.c, exr_write.c,
 * png_write.c: OpenEXRCore and libpng, no OpenImageIO), read back through
 * OpenImageIO (glint_image_read and its iinfo tool), so writer and reader are
 * independent: an EXR with extra channels and attributes comes back with the
 * same names, values and bits; PNG keeps its chunks and attributes; and a write
 * that fails (a missing directory, a full disk, a name the format refuses)
 * leaves an existing file as it was, with a message naming the path. */
#define _POSIX_C_SOURCE 200809L
#include <setjmp.h>
#include <stdarg.h>
#include <stddef.h>
#include <stdint.h>
#include <cmocka.h>

#include <math.h>
#include <signal.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>
#include <sys/resource.h>
#include <unistd.h>

#include "../common/image_files.h"
#include "image/image_io.h"
#include "util/image.h"

/* 37 x 41: three zip blocks of 16 lines, the last one 9 lines, so a block
 * boundary or a short last block that went wrong shows in the pixels. */
#define W 37
#define H 41
/* A file size limit below every file written in the full-disk test (the smallest,
 * a PNG of 37 x 41 noise codes that deflate does not shrink, is ~4.6 kB) and above
 * the header of each, so the write fails part of the way through. */
#define FULL_DISK_BYTES 1500

/* What OpenImageIO's iinfo -v says of the file at path (it must read it). */
static void iinfo(const char *path, char *out, size_t size)
{
    char cmd[1024];
    snprintf(cmd, sizeof cmd, "iinfo -v '%s' 2>&1", path);
    assert_int_equal(glint_test_command_output(cmd, out, size), 0);
}

static const char *const names[] = {"weight.dropped", "stokes.S0", "effects.mask.refraction"};
#define NAMES ((int)(sizeof names / sizeof names[0]))

/* A beauty with non-dyadic, large, tiny and negative values and three extra
 * channels, each with values of its own, so a swapped or shifted plane shows. */
static void make_image(struct glint_image *img)
{
    struct glint_error err;
    int i, k;
    assert_int_equal(glint_image_create(img, W, H, &err), GLINT_OK);
    for (i = 0; i < W * H * 3; i++)
        img->rgb[i] = (float)((double)((i * 7919) % 1009) / 97.0 - 2.0) * (i % 13 ? 1.0f : 1e-30f);
    img->rgb[3] = 12345.678f;
    for (k = 0; k < NAMES; k++) {
        float *d = NULL;
        assert_int_equal(glint_image_add_channel(img, names[k], &d, &err), GLINT_OK);
        for (i = 0; i < W * H; i++) d[i] = (float)((double)(k + 1) * ((double)i - 700.5) / 3.0);
    }
}

static void test_exr_round_trip_channels_and_attributes(void **state)
{
    static const struct glint_image_attr attrs[3] = {
        {"glint:scene", "scenes/four spheres.yaml"},
        {"glint:settings", "width=37 height=41 threshold=0.001"},
        {"glint:version", "0.1.0"},
    };
    struct glint_error err;
    struct glint_image img = {0}, back = {0};
    char path[512], out[8192], want[256];
    int k;
    (void)state;
    make_image(&img);
    glint_test_path(path, sizeof path, "aov.exr");
    assert_int_equal(glint_image_write(path, &img, attrs, 3, &err), GLINT_OK);

    /* pixels and channels through OpenImageIO's reader, bit for bit */
    assert_int_equal(glint_image_read(path, &back, &err), GLINT_OK);
    glint_test_assert_same_image(&img, &back);
    glint_image_destroy(&back);

    /* the header as OpenImageIO's iinfo reads it: 32-bit float channels in
     * OpenEXR's sorted order after R, G, B, zip, and every attribute's value */
    iinfo(path, out, sizeof out);
    assert_non_null(strstr(out, "37 x   41, 6 channel, float openexr"));
    assert_non_null(
        strstr(out, "channel list: R, G, B, effects.mask.refraction, stokes.S0, weight.dropped"));
    assert_non_null(strstr(out, "compression: \"zip\""));
    assert_non_null(strstr(out, "DateTime: \"")); /* capDate, as OpenImageIO wrote it */
    for (k = 0; k < 3; k++) {
        snprintf(want, sizeof want, "%s: \"%s\"", attrs[k].name, attrs[k].value);
        assert_non_null(strstr(out, want));
    }
    glint_image_destroy(&img);
}

static void test_png_chunks_and_attributes(void **state)
{
    static const struct glint_image_attr attrs[1] = {{"glint:scene", "scenes/course.yaml"}};
    struct glint_error err;
    struct glint_image img = {0}, back = {0};
    char path[512], out[8192];
    (void)state;
    assert_int_equal(glint_image_create(&img, 2, 1, &err), GLINT_OK);
    img.rgb[0] = 0.5f; /* sRGB code 188 (IEC 61966-2-1) */
    img.rgb[4] = 1.0f;
    glint_test_path(path, sizeof path, "chunks.png");
    assert_int_equal(glint_image_write(path, &img, attrs, 1, &err), GLINT_OK);
    assert_int_equal(glint_image_read(path, &back, &err), GLINT_OK);
    assert_int_equal((int)lround((double)back.rgb[0] * 255.0), 188);
    assert_int_equal((int)lround((double)back.rgb[4] * 255.0), 255);
    glint_image_destroy(&back);
    iinfo(path, out, sizeof out);
    assert_non_null(strstr(out, "3 channel, uint8 png"));
    assert_non_null(strstr(out, "glint:scene: \"scenes/course.yaml\""));
    assert_non_null(strstr(out, "oiio:ColorSpace: \"sRGB\""));

    glint_test_path(path, sizeof path, "lin16.png");
    assert_int_equal(glint_image_write_linear16(path, &img, &err), GLINT_OK);
    assert_int_equal(glint_image_read(path, &back, &err), GLINT_OK);
    assert_int_equal((int)lround((double)back.rgb[0] * 65535.0), 32768);
    glint_image_destroy(&back);
    iinfo(path, out, sizeof out);
    assert_non_null(strstr(out, "3 channel, uint16 png"));
    assert_non_null(strstr(out, "oiio:ColorSpace: \"Linear\""));
    glint_image_destroy(&img);
}

/* Writes img over an existing file at path with one of the three writers while
 * the process may write at most FULL_DISK_BYTES per file (RLIMIT_FSIZE, the
 * kernel's short write, as a full disk gives): the write must fail naming path,
 * and the existing file and directory must be as they were. */
static void write_on_full_disk(const char *path, const struct glint_image *img, int linear16)
{
    struct glint_error err;
    struct rlimit saved, small;
    uint64_t before;
    glint_status st;
    assert_int_equal(linear16 ? glint_image_write_linear16(path, img, &err)
                              : glint_image_write(path, img, NULL, 0, &err),
                     GLINT_OK);
    before = glint_test_file_hash(path);
    assert_true(before != 0);
    assert_int_equal(getrlimit(RLIMIT_FSIZE, &saved), 0);
    small = saved;
    small.rlim_cur = FULL_DISK_BYTES;
    assert_int_equal(setrlimit(RLIMIT_FSIZE, &small), 0);
    st = linear16 ? glint_image_write_linear16(path, img, &err)
                  : glint_image_write(path, img, NULL, 0, &err);
    assert_int_equal(setrlimit(RLIMIT_FSIZE, &saved), 0);
    assert_int_equal(st, GLINT_EIO);
    assert_non_null(strstr(err.message, path));
    assert_non_null(strstr(err.message, "writing failed"));
    assert_true(glint_test_file_hash(path) == before);
    glint_test_assert_no_temporary();
}

static void test_full_disk_keeps_existing_file(void **state)
{
    struct glint_image img = {0};
    char path[512];
    uint32_t seed = 12345u;
    int i;
    void (*old)(int) = signal(SIGXFSZ, SIG_IGN); /* EFBIG instead of the signal */
    (void)state;
    make_image(&img);
    /* noise in [0, 1): the display codes of a PNG do not deflate much */
    for (i = 0; i < W * H * 3; i++) {
        seed = seed * 1664525u + 1013904223u; /* Numerical Recipes' LCG */
        img.rgb[i] = (float)((double)(seed >> 8) / 16777216.0);
    }
    glint_test_path(path, sizeof path, "full.exr");
    write_on_full_disk(path, &img, 0);
    glint_test_path(path, sizeof path, "full.png");
    write_on_full_disk(path, &img, 0);
    write_on_full_disk(path, &img, 1);
    signal(SIGXFSZ, old);
    glint_image_destroy(&img);
}

/* Writes img to dir/name, then again with an empty attribute name, which neither
 * format takes: the second write fails with a message naming the path and the
 * library (who), and the first file keeps its bytes. */
static void assert_bad_name_refused(const char *name, const struct glint_image *img,
                                    const char *who)
{
    static const struct glint_image_attr bad = {"", "an empty attribute name"};
    struct glint_error err;
    char path[512];
    uint64_t before;
    glint_test_path(path, sizeof path, name);
    assert_int_equal(glint_image_write(path, img, NULL, 0, &err), GLINT_OK);
    before = glint_test_file_hash(path);
    assert_int_equal(glint_image_write(path, img, &bad, 1, &err), GLINT_EIO);
    assert_non_null(strstr(err.message, path));
    assert_non_null(strstr(err.message, who));
    assert_true(glint_test_file_hash(path) == before);
}

static void test_refused_writes_keep_existing_file(void **state)
{
    struct glint_error err;
    struct glint_image img = {0};
    char path[512];
    (void)state;
    make_image(&img);

    /* a directory that does not exist: nothing is created, the message says so */
    glint_test_path(path, sizeof path, "no/such/dir/x.exr");
    assert_int_equal(glint_image_write(path, &img, NULL, 0, &err), GLINT_EIO);
    assert_non_null(strstr(err.message, path));
    assert_non_null(strstr(err.message, "does not exist"));

    /* OpenEXR refuses the attribute; PNG takes no empty tEXt keyword (libpng
     * truncates one that is too long, with a warning, so that is no error) */
    assert_bad_name_refused("keep.exr", &img, "OpenEXR");
    assert_bad_name_refused("keep.png", &img, "libpng");
    glint_test_assert_no_temporary();
    glint_image_destroy(&img);
}

int main(void)
{
    const struct CMUnitTest tests[] = {
        cmocka_unit_test(test_exr_round_trip_channels_and_attributes),
        cmocka_unit_test(test_png_chunks_and_attributes),
        cmocka_unit_test(test_full_disk_keeps_existing_file),
        cmocka_unit_test(test_refused_writes_keep_existing_file),
    };
    return cmocka_run_group_tests(tests, glint_test_dir_setup, glint_test_dir_teardown);
}
