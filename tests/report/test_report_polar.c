/* The report's DoLP and AoLP images (src/report/polar.h):
 *  - on hand-made Stokes pixels whose degree and angle are known (45 deg light
 *    has S1 = 0: a DoLP without S2 gives 0 there, not 1), with S0 = 0 and NaN
 *    components defined, and the PNGs' colours read back;
 *  - on scenes/brewster.yaml rendered at 41 x 31: the glass floor reflects the
 *    uniform unpolarized background into every pixel (its transmitted light dies
 *    on the black floor), so each pixel's DoLP is the closed form
 *    (Rs - Rp) / (Rs + Rp) at the incidence angle of its camera ray, and 1 at
 *    the image centre, which looks at the floor at Brewster's angle
 *    arctan(1.5). Off the centre column the plane of incidence is turned in the
 *    image, so S2 carries part of the polarization there. */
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

#include "../common/glint_test.h"
#include "glint/optics.h"
#include "image/image_io.h"
#include "render/camera.h"
#include "render/render.h"
#include "report/polar.h"
#include "report/polar_table.h"
#include "scene/scene.h"

/* The render's Stokes channels are floats: each of S0, S1, S2 carries a relative
 * rounding of 2^-24 (6e-8), and the tracer's own double arithmetic 1e-12
 * (validation/suite_polarization), so the degree read from them is good to a few
 * 1e-7; 1e-6 leaves room for the luminance sum's roundings. */
#define DOLP_TOL 1e-6
/* An 8-bit PNG code read back as code / 255: within half a code of the map. */
#define CODE_TOL (0.5 / 255.0)

static const char *root(void)
{
    const char *r = getenv("GLINT_SOURCE_ROOT");
    return r != NULL ? r : ".";
}

/* An image of n x 1 pixels with Stokes channels; s[i] is pixel i's (S0, S1, S2, S3),
 * the same in every colour. */
static void stokes_image(struct glint_image *img, const double (*s)[4], int n)
{
    static const char colour[3] = {'R', 'G', 'B'};
    struct glint_error err;
    int k, c, i;
    memset(img, 0, sizeof *img);
    assert_int_equal(glint_image_create(img, n, 1, &err), GLINT_OK);
    for (k = 0; k < 4; k++)
        for (c = 0; c < 3; c++) {
            char name[16];
            float *ch;
            snprintf(name, sizeof name, "stokes.S%d.%c", k, colour[c]);
            assert_int_equal(glint_image_add_channel(img, name, &ch, &err), GLINT_OK);
            for (i = 0; i < n; i++) ch[i] = (float)s[i][k];
        }
}

static void assert_code(const struct glint_image *png, int i, const uint8_t rgb[3])
{
    int c;
    for (c = 0; c < 3; c++) glint_assert_near(png->rgb[3 * i + c], rgb[c] / 255.0, CODE_TOL);
}

static void test_known_pixels(void **state)
{
    static const double s[6][4] = {
        {1, 0, 1, 0},         /* linear at +45 deg: DoLP 1, AoLP 45 */
        {2, 0, -1, 1},        /* half linear at -45 deg, with a circular part */
        {1, -0.6, 0, 0.8},    /* 0.6 linear, vertical: AoLP 90 */
        {0, 0, 0, 0},         /* no light */
        {0.5, 0.002, 0, 0},   /* 0.4 %: below the AoLP threshold, grey */
        {1, NAN, 0.5, 0},     /* a NaN component counts as 0 */
    };
    struct glint_image img, png;
    struct glint_report_polar p;
    struct glint_error err;
    char dir[] = "/tmp/glint-polar-XXXXXX", path[128];
    uint8_t rgb[3], grey[3] = {GLINT_REPORT_AOLP_GREY, GLINT_REPORT_AOLP_GREY,
                               GLINT_REPORT_AOLP_GREY};
    int i;
    (void)state;
    stokes_image(&img, s, 6);
    assert_int_equal(glint_report_polar_compute(&img, &p, &err), GLINT_OK);
    glint_assert_near(p.dolp[0], 1.0, 1e-7);
    glint_assert_near(p.aolp_deg[0], 45.0, 1e-6);
    glint_assert_near(p.dolp[1], 0.5, 1e-7);
    glint_assert_near(p.aolp_deg[1], -45.0, 1e-6);
    glint_assert_near(p.dolp[2], 0.6, 1e-7);
    glint_assert_near(p.aolp_deg[2], 90.0, 1e-6);
    assert_true(p.dolp[3] == 0.0 && p.aolp_deg[3] == 0.0);
    glint_assert_near(p.dolp[4], 0.004, 1e-7);
    glint_assert_near(p.dolp[5], 0.5, 1e-7);
    for (i = 0; i < 6; i++) assert_true(isfinite(p.dolp[i]) && isfinite(p.aolp_deg[i]));

    /* the PNGs: viridis of the degree, the hue of the angle, grey below threshold */
    assert_non_null(mkdtemp(dir));
    assert_int_equal(glint_report_polar_write(&p, dir, &err), GLINT_OK);
    snprintf(path, sizeof path, "%s/dolp.png", dir);
    assert_int_equal(glint_image_read(path, &png, &err), GLINT_OK);
    assert_int_equal(png.width, 6);
    glint_report_polar_viridis(1.0, rgb);
    assert_true(rgb[0] == 0xfd && rgb[1] == 0xe7 && rgb[2] == 0x25);
    assert_code(&png, 0, rgb);
    glint_report_polar_viridis(0.0, rgb);
    assert_true(rgb[0] == 0x44 && rgb[1] == 0x01 && rgb[2] == 0x54);
    assert_code(&png, 3, rgb);
    glint_image_destroy(&png);
    snprintf(path, sizeof path, "%s/aolp.png", dir);
    assert_int_equal(glint_image_read(path, &png, &err), GLINT_OK);
    glint_report_polar_hue(45.0, rgb);
    assert_code(&png, 0, rgb);
    glint_report_polar_hue(-90.0, rgb); /* cyclic: 90 deg is -90 deg */
    assert_code(&png, 2, rgb);
    assert_true(rgb[0] == 255 && rgb[1] == 0 && rgb[2] == 0);
    assert_code(&png, 3, grey);
    assert_code(&png, 4, grey);
    glint_image_destroy(&png);
    for (i = 0; i < 5; i++) {
        static const char *const files[] = {"dolp.png", "aolp.png", "dolp-bar.png",
                                            "aolp-bar.png", "polar.exr"};
        snprintf(path, sizeof path, "%s/%s", dir, files[i]);
        assert_int_equal(access(path, R_OK), 0);
        unlink(path);
    }
    rmdir(dir);
    glint_report_polar_destroy(&p);
    glint_image_destroy(&img);
}

/* A render without Stokes channels is refused, not read as unpolarized. */
static void test_not_stokes(void **state)
{
    struct glint_image img = {0};
    struct glint_report_polar p;
    struct glint_error err;
    (void)state;
    assert_int_equal(glint_image_create(&img, 2, 2, &err), GLINT_OK);
    assert_int_equal(glint_report_polar_compute(&img, &p, &err), GLINT_EINVALID);
    assert_non_null(strstr(err.message, "stokes.S0.R"));
    glint_image_destroy(&img);
}

/* The closed form at pixel (i, j): the camera ray meets the floor (normal +y)
 * at cos_i = -d.y, and an unpolarized reflection has DoLP |Rs - Rp| / (Rs + Rp). */
static double brewster_closed_form(const struct glint_camera_basis *cam, int i, int j)
{
    glint_vec3 d = glint_camera_ray(cam, i, j, 0.5, 0.5);
    struct glint_fresnel_sp f;
    glint_fresnel_sp(1.0, 1.5, -d.y, &f);
    return fabs(f.rs - f.rp) / (f.rs + f.rp);
}

static void test_brewster(void **state)
{
    enum { W = 41, H = 31 }; /* odd: the centre pixel's ray is the view direction */
    struct glint_scene *scene;
    struct glint_render_options ro;
    struct glint_camera_basis cam;
    struct glint_image img;
    struct glint_report_polar p;
    struct glint_error err;
    char path[4096];
    int i, j, checked = 0;
    double worst = 0.0;
    (void)state;
    snprintf(path, sizeof path, "%s/scenes/brewster.yaml", root());
    assert_int_equal(glint_scene_load(path, &scene, &err), GLINT_OK);
    glint_render_options_init(&ro, scene);
    assert_int_equal(ro.settings.polarization, GLINT_POLARIZATION_STOKES);
    ro.settings.width = W;
    ro.settings.height = H;
    ro.threads = 1;
    assert_int_equal(glint_render(scene, &ro, &img, NULL, &err), GLINT_OK);
    assert_int_equal(glint_report_polar_compute(&img, &p, &err), GLINT_OK);
    assert_int_equal(glint_camera_setup(&scene->camera, W, H, &cam, &err), GLINT_OK);

    /* Brewster's angle at the centre: fully polarized */
    glint_assert_near(brewster_closed_form(&cam, W / 2, H / 2), 1.0, 1e-12);
    glint_assert_near(p.dolp[(H / 2) * W + W / 2], 1.0, DOLP_TOL);
    /* every pixel against the closed form; none NaN */
    for (j = 0; j < H; j++)
        for (i = 0; i < W; i++) {
            size_t k = (size_t)j * W + (size_t)i;
            double want = brewster_closed_form(&cam, i, j);
            assert_true(isfinite(p.dolp[k]) && isfinite(p.aolp_deg[k]));
            if (fabs(p.dolp[k] - want) > worst) worst = fabs(p.dolp[k] - want);
            checked++;
        }
    fprintf(stderr, "brewster %dx%d: %d pixels, worst |DoLP - closed form| %.3g\n", W, H,
            checked, worst);
    assert_true(worst <= DOLP_TOL);
    /* the corners' polarization is turned in the image: S2 matters there */
    assert_true(fabs(p.aolp_deg[0]) > 1.0 && fabs(p.aolp_deg[W - 1]) > 1.0);
    glint_report_polar_destroy(&p);
    glint_image_destroy(&img);
    glint_scene_destroy(scene);
}

/* The closed-form table reads the centre pixel: circular light passes the rhomb's
 * rows, linear light fails them, an even size is not read, other scenes have none. */
static void test_closed_form_table(void **state)
{
    static const double circular[3][4] = {{1, 0, 0, 0}, {2, 0, 0, -2}, {1, 0, 0, 0}};
    static const double linear[3][4] = {{1, 0, 0, 0}, {2, 0, 2, 0}, {1, 0, 0, 0}};
    struct glint_report_polar_row rows[GLINT_REPORT_POLAR_ROWS_MAX];
    struct glint_image img;
    (void)state;
    stokes_image(&img, circular, 3);
    assert_int_equal(glint_report_polar_table("fresnel-rhomb", &img, rows), 2);
    assert_int_equal(rows[0].ok, 1);
    glint_assert_near(rows[0].measured, 1.0, 1e-12);
    assert_int_equal(rows[1].ok, 1);
    glint_assert_near(rows[1].measured, 45.0, 1e-9);
    glint_assert_near(rows[1].closed_form, 45.0, 1e-4);
    assert_int_equal(glint_report_polar_table("course-spheres", &img, rows), 0);
    glint_image_destroy(&img);
    stokes_image(&img, linear, 3);
    assert_int_equal(glint_report_polar_table("fresnel-rhomb", &img, rows), 2);
    assert_int_equal(rows[0].ok, 0);
    assert_int_equal(rows[1].ok, 0);
    assert_int_equal(glint_report_polar_table("brewster", &img, rows), 1);
    assert_int_equal(rows[0].ok, 1); /* fully polarized: Brewster's closed form is 1 */
    /* the pile: the render's row reads the image (fully polarized: not the pile's
     * 0.565), the Stokes' sum rows trace the uniform-sky twin and pass */
    assert_int_equal(glint_report_polar_table("pile-of-plates", &img, rows), 3);
    assert_int_equal(rows[0].ok, 0);
    assert_int_equal(rows[1].ok, 1);
    assert_int_equal(rows[2].ok, 1);
    glint_assert_near(rows[1].closed_form, 0.40983606557377, 1e-12);
    assert_true(fabs(rows[1].measured - rows[1].closed_form) <= rows[1].tolerance);
    assert_true(fabs(rows[1].measured - rows[0].closed_form) > 0.1); /* not the 0.565 without */
    glint_image_destroy(&img);
    stokes_image(&img, linear, 2);
    assert_int_equal(glint_report_polar_table("brewster", &img, rows), 1);
    assert_int_equal(rows[0].ok, -1);
    assert_true(isnan(rows[0].measured));
    assert_non_null(strstr(rows[0].note, "odd"));
    glint_image_destroy(&img);
}

int main(void)
{
    const struct CMUnitTest tests[] = {
        cmocka_unit_test(test_known_pixels),
        cmocka_unit_test(test_not_stokes),
        cmocka_unit_test(test_brewster),
        cmocka_unit_test(test_closed_form_table),
    };
    return cmocka_run_group_tests(tests, NULL, NULL);
}
