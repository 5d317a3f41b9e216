/* Unit tests of glint's image comparison (src/image/compare.cpp): the metrics of
 * ImageBufAlgo::compare, idiff's verdict (failpercent, hardfail), refusals, and
 * the heat map. Images are built in memory. */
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

#include "image/compare.h"
#include "image/image_io.h"

/* Relative tolerance on mean and RMS: OpenImageIO sums the w*h*3 differences in
 * double, so for images of a few hundred values the sums carry only a few ulps
 * of rounding error; 1e-12 allows that and nothing more. */
#define SUM_REL_TOLERANCE 1e-12
/* One 8-bit code, for heat-map pixels read back from the sRGB PNG. */
#define ONE_CODE (1.0 / 255.0)

#define assert_near(got, want, tol) \
    assert_true(fabs((double)(got) - (double)(want)) <= (double)(tol))

static struct glint_image make_const(int w, int h, float v)
{
    struct glint_image img = {0};
    size_t i, n = (size_t)w * (size_t)h * 3u;
    img.width = w;
    img.height = h;
    img.rgb = malloc(n * sizeof(float));
    assert_non_null(img.rgb);
    for (i = 0; i < n; ++i) img.rgb[i] = v;
    return img;
}

static float *at(struct glint_image *img, int x, int y, int c)
{
    return &img->rgb[((size_t)y * (size_t)img->width + (size_t)x) * 3u + (size_t)c];
}

static void test_identical_pass_with_zero_error(void **state)
{
    struct glint_compare_thresholds t;
    struct glint_compare_result r;
    struct glint_error err;
    struct glint_image a = make_const(16, 8, 0.3f), b = make_const(16, 8, 0.3f);
    (void)state;
    *at(&a, 3, 4, 1) = *at(&b, 3, 4, 1) = 7.5f;
    glint_compare_thresholds_default(&t);
    assert_near(t.warnthresh, 1e-6, 0.0);
    assert_near(t.failthresh, 1e-6, 0.0);
    assert_near(t.failpercent, 0.0, 0.0);
    assert_true(isinf(t.hardfail) && t.hardfail > 0.0);
    assert_int_equal(glint_compare_images(&a, &b, &t, &r, &err), GLINT_OK);
    assert_true(r.pass);
    assert_near(r.mean_error, 0.0, 0.0);
    assert_near(r.rms_error, 0.0, 0.0);
    assert_near(r.max_error, 0.0, 0.0);
    assert_true(r.nwarn == 0 && r.nfail == 0);
    assert_near(r.warn_percent, 0.0, 0.0);
    assert_true(isinf(r.psnr_db));
    /* NULL thresholds mean the defaults. */
    assert_int_equal(glint_compare_images(&a, &b, NULL, &r, &err), GLINT_OK);
    assert_true(r.pass);
    free(a.rgb);
    free(b.rgb);
}

static void test_one_pixel_change_located(void **state)
{
    struct glint_compare_result r;
    struct glint_error err;
    const int w = 16, h = 8;
    /* 0.625 - 0.5 = 0.125 exactly in float. */
    struct glint_image a = make_const(w, h, 0.5f), b = make_const(w, h, 0.5f);
    const double d = 0.125, nvalues = (double)w * h * 3.0;
    (void)state;
    *at(&b, 5, 3, 2) = 0.625f;
    assert_int_equal(glint_compare_images(&a, &b, NULL, &r, &err), GLINT_OK);
    assert_false(r.pass);
    assert_near(r.max_error, d, 0.0);
    assert_int_equal(r.max_x, 5);
    assert_int_equal(r.max_y, 3);
    assert_int_equal(r.max_c, 2);
    assert_true(r.nwarn == 1 && r.nfail == 1);
    assert_near(r.fail_percent, 100.0 / (w * h), 1e-12);
    /* mean = d / (w h 3), rms = sqrt(d^2 / (w h 3)), PSNR = 20 log10(1 / rms) */
    assert_near(r.mean_error, d / nvalues, SUM_REL_TOLERANCE * d / nvalues);
    assert_near(r.rms_error, sqrt(d * d / nvalues), SUM_REL_TOLERANCE * sqrt(d * d / nvalues));
    assert_near(r.psnr_db, 20.0 * log10(1.0 / sqrt(d * d / nvalues)), 1e-9);

    /* The same change in the other direction and in another channel. */
    *at(&b, 5, 3, 2) = 0.5f;
    *at(&a, 15, 7, 0) = 0.625f;
    assert_int_equal(glint_compare_images(&a, &b, NULL, &r, &err), GLINT_OK);
    assert_int_equal(r.max_x, 15);
    assert_int_equal(r.max_y, 7);
    assert_int_equal(r.max_c, 0);
    assert_near(r.max_error, d, 0.0);
    free(a.rgb);
    free(b.rgb);
}

static void test_failpercent_and_hardfail(void **state)
{
    struct glint_compare_thresholds t;
    struct glint_compare_result r;
    struct glint_error err;
    /* 10 x 10 pixels; 10 of them differ by 0.25 in G (exact in float). */
    struct glint_image a = make_const(10, 10, 0.5f), b = make_const(10, 10, 0.5f);
    int i;
    (void)state;
    for (i = 0; i < 10; ++i) *at(&b, i, i, 1) = 0.75f;
    glint_compare_thresholds_default(&t);

    t.failpercent = 10.0; /* 10 failing pixels are allowed: 10 > 10 is false */
    assert_int_equal(glint_compare_images(&a, &b, &t, &r, &err), GLINT_OK);
    assert_true(r.nfail == 10);
    assert_near(r.fail_percent, 10.0, 1e-12);
    assert_true(r.pass);

    t.failpercent = 9.99; /* 10 > 9.99 fails */
    assert_int_equal(glint_compare_images(&a, &b, &t, &r, &err), GLINT_OK);
    assert_false(r.pass);

    t.failpercent = 100.0; /* any number of pixels, but hardfail is below 0.25 */
    t.hardfail = 0.2;
    assert_int_equal(glint_compare_images(&a, &b, &t, &r, &err), GLINT_OK);
    assert_false(r.pass);
    t.hardfail = 0.25; /* max error 0.25 is not above 0.25 */
    assert_int_equal(glint_compare_images(&a, &b, &t, &r, &err), GLINT_OK);
    assert_true(r.pass);

    /* Over warnthresh but not failthresh: warnings only, a pass at 0 %. */
    glint_compare_thresholds_default(&t);
    t.warnthresh = 0.1;
    t.failthresh = 0.3;
    assert_int_equal(glint_compare_images(&a, &b, &t, &r, &err), GLINT_OK);
    assert_true(r.nwarn == 10 && r.nfail == 0);
    assert_near(r.warn_percent, 10.0, 1e-12);
    assert_true(r.pass);
    t.warnthresh = 0.3;
    assert_int_equal(glint_compare_images(&a, &b, &t, &r, &err), GLINT_OK);
    assert_true(r.nwarn == 0);

    /* A pixel with two channels over the threshold counts once. */
    glint_compare_thresholds_default(&t);
    *at(&b, 0, 0, 2) = 0.75f;
    assert_int_equal(glint_compare_images(&a, &b, &t, &r, &err), GLINT_OK);
    assert_true(r.nfail == 10);
    free(a.rgb);
    free(b.rgb);
}

static void test_nonfinite_fails(void **state)
{
    struct glint_compare_thresholds t;
    struct glint_compare_result r;
    struct glint_error err;
    struct glint_image a = make_const(4, 4, 0.5f), b = make_const(4, 4, 0.5f);
    (void)state;
    glint_compare_thresholds_default(&t);
    t.failpercent = 100.0; /* even when every pixel may fail */
    *at(&b, 2, 1, 0) = NAN;
    assert_int_equal(glint_compare_images(&a, &b, &t, &r, &err), GLINT_OK);
    assert_false(r.pass);
    *at(&b, 2, 1, 0) = INFINITY;
    assert_int_equal(glint_compare_images(&a, &b, &t, &r, &err), GLINT_OK);
    assert_false(r.pass);
    free(a.rgb);
    free(b.rgb);
}

static void test_refusals(void **state)
{
    struct glint_compare_thresholds t;
    struct glint_compare_result r;
    struct glint_error err;
    struct glint_image a = make_const(4, 4, 0.5f), b = make_const(4, 5, 0.5f);
    (void)state;
    assert_int_equal(glint_compare_images(&a, &b, NULL, &r, &err), GLINT_EINVALID);
    assert_non_null(strstr(err.message, "4 x 4"));
    assert_non_null(strstr(err.message, "4 x 5"));
    b.height = 4;
    glint_compare_thresholds_default(&t);
    t.failthresh = -1.0;
    assert_int_equal(glint_compare_images(&a, &b, &t, &r, &err), GLINT_EINVALID);
    glint_compare_thresholds_default(&t);
    t.failpercent = 101.0;
    assert_int_equal(glint_compare_images(&a, &b, &t, &r, &err), GLINT_EINVALID);
    glint_compare_thresholds_default(&t);
    t.warnthresh = NAN;
    assert_int_equal(glint_compare_images(&a, &b, &t, &r, &err), GLINT_EINVALID);
    free(a.rgb);
    free(b.rgb);
}

static void test_heatmap(void **state)
{
    struct glint_error err;
    char dir[] = "/tmp/glint_heatmap_XXXXXX", path[256], cmd[512];
    struct glint_image a = make_const(40, 20, 0.5f), b = make_const(40, 20, 0.5f), m;
    const float *hot, *cold, *bar_lo, *bar_hi;
    int bar_y;
    (void)state;
    assert_non_null(mkdtemp(dir));
    *at(&b, 7, 9, 1) = 0.625f; /* the only difference: 0.125 = the scale */
    *at(&b, 30, 2, 0) = 0.5625f; /* half the scale */
    snprintf(path, sizeof path, "%s/diff.png", dir);
    assert_int_equal(glint_compare_heatmap(&a, &b, 0.125, path, &err), GLINT_OK);
    assert_int_equal(glint_image_read(path, &m, &err), GLINT_OK);
    /* The legend widens small maps to 320 pixels and adds a 43-pixel strip. */
    assert_int_equal(m.width, 320);
    assert_int_equal(m.height, 20 + 43);
    /* inferno at 1 is pale yellow (sRGB 252, 255, 164); at 0 near black. */
    hot = at(&m, 7, 9, 0);
    cold = at(&m, 0, 0, 0);
    assert_true(hot[0] > 0.95f && hot[1] > 0.95f && hot[2] > 0.5f && hot[2] < 0.75f);
    assert_true((double)cold[0] <= ONE_CODE && (double)cold[1] <= ONE_CODE &&
                (double)cold[2] <= 8 * ONE_CODE);
    /* half the scale: inferno(0.5) is sRGB (188, 55, 84), a red. */
    hot = at(&m, 30, 2, 0);
    assert_near(hot[0], 188.0 / 255.0, 3 * ONE_CODE);
    assert_near(hot[1], 55.0 / 255.0, 3 * ONE_CODE);
    assert_near(hot[2], 84.0 / 255.0, 3 * ONE_CODE);
    /* The colour bar runs from dark (left) to bright (right). */
    bar_y = 20 + 6 + 7;
    bar_lo = at(&m, 10, bar_y, 0);
    bar_hi = at(&m, 309, bar_y, 0);
    assert_true(bar_lo[0] + bar_lo[1] < 0.1f);
    assert_true(bar_hi[0] > 0.95f && bar_hi[1] > 0.95f);
    free(m.rgb);

    /* The "heat" map at the top is white. */
    assert_int_equal(glint_compare_heatmap_map(&a, &b, 0.125, "heat", path, &err), GLINT_OK);
    assert_int_equal(glint_image_read(path, &m, &err), GLINT_OK);
    hot = at(&m, 7, 9, 0);
    assert_true(hot[0] > 0.99f && hot[1] > 0.99f && hot[2] > 0.99f);
    free(m.rgb);

    /* Refusals: unknown map, bad scale, wrong extension, a directory. */
    assert_int_equal(glint_compare_heatmap_map(&a, &b, 0.125, "rainbow", path, &err),
                     GLINT_EUSAGE);
    assert_int_equal(glint_compare_heatmap(&a, &b, 0.0, path, &err), GLINT_EINVALID);
    assert_int_equal(glint_compare_heatmap(&a, &b, NAN, path, &err), GLINT_EINVALID);
    snprintf(path, sizeof path, "%s/diff.exr", dir);
    assert_int_equal(glint_compare_heatmap(&a, &b, 1.0, path, &err), GLINT_EUSAGE);
    snprintf(path, sizeof path, "%s/sub.png", dir);
    assert_int_equal(mkdir(path, 0755), 0);
    assert_int_equal(glint_compare_heatmap(&a, &b, 1.0, path, &err), GLINT_EIO);

    snprintf(cmd, sizeof cmd, "rm -rf '%s'", dir);
    assert_int_equal(system(cmd), 0);
    free(a.rgb);
    free(b.rgb);
}

static void test_heatmap_labels_found(void **state)
{
    (void)state;
    /* The legend labels need a font OpenImageIO can find (Debian's
     * fonts-dejavu-core gives DejaVu Sans); without one the legend has ticks but
     * no numbers, and this test says so by failing. */
    assert_true(glint_compare_heatmap_has_labels());
}

int main(void)
{
    const struct CMUnitTest tests[] = {
        cmocka_unit_test(test_identical_pass_with_zero_error),
        cmocka_unit_test(test_one_pixel_change_located),
        cmocka_unit_test(test_failpercent_and_hardfail),
        cmocka_unit_test(test_nonfinite_fails),
        cmocka_unit_test(test_refusals),
        cmocka_unit_test(test_heatmap),
        cmocka_unit_test(test_heatmap_labels_found),
    };
    return cmocka_run_group_tests(tests, NULL, NULL);
}
