/* End to end: export small scenes, render them with POV-Ray 3.7 through
 * glint_povray_run_sdl, read the 16-bit linear PNG, and check every pixel
 * against closed-form values computed here from glint's model:
 *  - two diffuse spheres lit from the camera: colour ka C + kd C (N.L) at each
 *    pixel, red on the left and green on the right (not mirrored);
 *  - a checker plane seen from above: the cell colour from glint's parity rule
 *    floor(p/size + 1e-10), first colour on [0,size)^3 (POV-Ray's phase). */
#define _POSIX_C_SOURCE 200809L
#include <setjmp.h>
#include <stdarg.h>
#include <stddef.h>
#include <stdint.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

#include <cmocka.h>

#include "../common/glint_test.h"
#include "image/image_io.h"
#include "povray/export.h"
#include "povray/run.h"
#include "scene/scene.h"

/* POV-Ray keeps colours in 32-bit floats (relative error ~6e-8) and writes
 * round(v * 65535): half a code (7.6e-6) plus float rounding is below 1 code;
 * 1.5 codes leaves room for both and catches any real formula error. */
#define PIXEL_TOL (1.5 / 65535.0)
/* Pixels whose ray passes within this (scene units) of a silhouette or a
 * checker edge are skipped: the two renderers' float/double rounding may put
 * them on either side. */
#define EDGE_MARGIN 1e-3

static const double PI = 3.14159265358979323846;

static struct glint_scene *load(const char *text)
{
    struct glint_scene *s = NULL;
    struct glint_error err;
    if (glint_scene_load_string(text, strlen(text), "e2e.yaml", &s, &err) != GLINT_OK)
        fail_msg("scene did not load: %s", err.message);
    return s;
}

/* Exports and renders s with POV-Ray; fills img (caller destroys). Returns 0, or
 * -1 if POV-Ray is not installed (the test is skipped then). */
static int pov_render(const struct glint_scene *s, struct glint_image *img,
                      struct glint_povray_stats *stats)
{
    char *text = NULL;
    size_t len = 0;
    struct glint_error err;
    struct glint_povray_run run;
    struct glint_povray_run_options opt;
    struct glint_povray_deviations dev;
    glint_status st;
    assert_int_equal(glint_povray_export_string(s, &s->settings, &text, &len, &dev, &err),
                     GLINT_OK);
    assert_int_equal(glint_povray_deviations_approx_count(&dev), 0);
    glint_povray_run_options_init(&opt, s->settings.width, s->settings.height);
    opt.threads = 2;
    st = glint_povray_run_sdl(text, len, &opt, &run, &err);
    free(text);
    if (st != GLINT_OK && strstr(err.message, "is POV-Ray 3.7 installed") != NULL) return -1;
    if (st != GLINT_OK) fail_msg("POV-Ray run failed: %s", err.message);
    assert_int_equal(strncmp(run.version, "3.7", 3), 0);
    if (glint_image_read(run.image_path, img, &err) != GLINT_OK)
        fail_msg("cannot read POV-Ray's image: %s", err.message);
    *stats = run.stats;
    glint_povray_run_cleanup(&run);
    return 0;
}

static glint_vec3 primary(const struct glint_camera *c, int w, int h, int i, int j)
{
    glint_vec3 d = glint_vec3_normalize(glint_vec3_sub(c->look_at, c->position));
    glint_vec3 r = glint_vec3_normalize(glint_vec3_cross(c->up, d));
    glint_vec3 u = glint_vec3_cross(d, r);
    double x0 = (i + 0.5) / w - 0.5, y0 = 0.5 - (j + 0.5) / h;
    double s = 2.0 * tan(c->fov_deg * PI / 360.0);
    glint_vec3 v = glint_vec3_madd(d, r, s * x0);
    return glint_vec3_normalize(glint_vec3_madd(v, u, s * ((double)h / w) * y0));
}

static void check_pixel(const struct glint_image *img, int i, int j, glint_vec3 want)
{
    const float *p = img->rgb + 3 * ((size_t)j * (size_t)img->width + (size_t)i);
    glint_vec3 have = {p[0], p[1], p[2]};
    if (fabs(have.x - want.x) > PIXEL_TOL || fabs(have.y - want.y) > PIXEL_TOL ||
        fabs(have.z - want.z) > PIXEL_TOL)
        fail_msg("pixel (%d, %d): POV-Ray %.9g %.9g %.9g, closed form %.9g %.9g %.9g", i, j,
                 have.x, have.y, have.z, want.x, want.y, want.z);
}

static void test_diffuse_spheres(void **state)
{
    struct glint_scene *s =
        load("image: {width: 64, height: 48}\n"
             "render: {max_depth: 2, threshold: 0}\n"
             "camera: {position: [0, 0, -5], look_at: [0, 0, 0], up: [0, 1, 0], fov_deg: 60}\n"
             "background: [0.2, 0.3, 0.5]\n"
             "lights: [{position: [0, 0, -5], color: [1, 1, 1]}]\n"
             "materials:\n"
             "  red:   {ka: [0.1, 0.1, 0.1], kd: [0.8, 0.1, 0.05], ks: [0, 0, 0]}\n"
             "  green: {ka: [0.05, 0.05, 0.05], kd: [0.6, 0.6, 0.6], ks: [0, 0, 0], "
             "checker: {a: [0.1, 0.9, 0.2], b: [0.1, 0.9, 0.2], size: 1}}\n"
             "objects:\n"
             "  - {sphere: {center: [-1.5, 0, 0], radius: 1}, material: red}\n"
             "  - {sphere: {center: [1.5, 0, 0], radius: 1}, material: green}\n");
    struct glint_image img = {0};
    struct glint_povray_stats stats;
    int i, j, k, checked = 0, left_red = 0, right_green = 0;
    (void)state;
    if (pov_render(s, &img, &stats) != 0) {
        glint_scene_destroy(s);
        skip();
    }
    assert_int_equal(img.width, 64);
    assert_int_equal(img.height, 48);
    assert_int_equal((int)stats.pixels, 64 * 48);
    assert_true(stats.rays >= stats.pixels);
    assert_true(stats.trace_seconds >= 0.0);
    for (j = 0; j < img.height; j++)
        for (i = 0; i < img.width; i++) {
            glint_vec3 d = primary(&s->camera, 64, 48, i, j), o = s->camera.position;
            glint_vec3 want = s->background;
            double best = INFINITY, margin = INFINITY;
            for (k = 0; k < s->object_count; k++) {
                const struct glint_object *ob = &s->objects[k];
                const struct glint_material *m = &s->materials[ob->material];
                glint_vec3 f = glint_vec3_sub(o, ob->shape.sphere.center);
                double b = glint_vec3_dot(f, d);
                /* distance of the ray from the centre, against the radius */
                double miss2 = glint_vec3_length2(glint_vec3_madd(f, d, -b));
                double gap = ob->shape.sphere.radius - sqrt(miss2), t;
                if (fabs(gap) < margin) margin = fabs(gap);
                if (gap <= 0.0) continue;
                t = -b - sqrt(ob->shape.sphere.radius * ob->shape.sphere.radius - miss2);
                if (t > 0.0 && t < best) {
                    glint_vec3 p = glint_vec3_madd(o, d, t);
                    glint_vec3 n = glint_vec3_normalize(glint_vec3_sub(p, ob->shape.sphere.center));
                    glint_vec3 l = glint_vec3_normalize(glint_vec3_sub(s->lights[0].position, p));
                    glint_vec3 c = m->has_checker ? m->checker.a : glint_vec3_make(1, 1, 1);
                    double nl = fmax(0.0, glint_vec3_dot(n, l));
                    best = t;
                    /* ka C + kd C (N.L), light colour 1, no shadow (light at the eye) */
                    want = glint_vec3_add(glint_vec3_mul(m->ka, c),
                                          glint_vec3_scale(glint_vec3_mul(m->kd, c), nl));
                }
            }
            if (margin < EDGE_MARGIN) continue;
            check_pixel(&img, i, j, want);
            checked++;
            if (isfinite(best)) {
                const float *p = img.rgb + 3 * ((size_t)j * 64 + (size_t)i);
                if (i < 32 && (double)p[0] > (double)p[1]) left_red++;
                if (i >= 32 && (double)p[1] > (double)p[0]) right_green++;
            }
        }
    assert_true(checked > 64 * 48 * 9 / 10);
    assert_true(left_red > 100);
    assert_true(right_green > 100);
    glint_image_destroy(&img);
    glint_scene_destroy(s);
}

static void test_checker_phase(void **state)
{
    struct glint_scene *s =
        load("image: {width: 40, height: 40}\n"
             "render: {max_depth: 1, threshold: 0}\n"
             "camera: {position: [0.3, 10, 0.2], look_at: [0.3, 0, 0.2], up: [0, 0, 1], fov_deg: 90}\n"
             "background: [0, 0, 0]\n"
             "lights: [{position: [0, 20, 0], color: [1, 1, 1]}]\n"
             "materials:\n"
             "  floor: {checker: {a: [0.9, 0.6, 0.3], b: [0.1, 0.2, 0.4], size: 1.5}, "
             "ka: [1, 1, 1], kd: [0, 0, 0], ks: [0, 0, 0]}\n"
             "objects:\n"
             "  - {plane: {normal: [0, 1, 0], offset: 0}, material: floor}\n");
    struct glint_image img = {0};
    struct glint_povray_stats stats;
    const struct glint_checker *ck = &s->materials[0].checker;
    int i, j, checked = 0, seen_a = 0, seen_b = 0;
    (void)state;
    if (pov_render(s, &img, &stats) != 0) {
        glint_scene_destroy(s);
        skip();
    }
    for (j = 0; j < img.height; j++)
        for (i = 0; i < img.width; i++) {
            glint_vec3 d = primary(&s->camera, 40, 40, i, j), o = s->camera.position;
            double t = -o.y / d.y;
            glint_vec3 p = glint_vec3_madd(o, d, t);
            double u = p.x / ck->size + 1e-10, v = 0.0 / ck->size + 1e-10,
                   w = p.z / ck->size + 1e-10;
            long parity = ((long)floor(u) + (long)floor(v) + (long)floor(w)) & 1L;
            if (fabs(u - floor(u + 0.5)) * ck->size < EDGE_MARGIN ||
                fabs(w - floor(w + 0.5)) * ck->size < EDGE_MARGIN)
                continue;
            check_pixel(&img, i, j, parity ? ck->b : ck->a);
            if (parity) seen_b++;
            else seen_a++;
            checked++;
        }
    assert_true(checked > 40 * 40 * 9 / 10);
    assert_true(seen_a > 100 && seen_b > 100);
    glint_image_destroy(&img);
    glint_scene_destroy(s);
}

int main(void)
{
    const struct CMUnitTest tests[] = {
        cmocka_unit_test(test_diffuse_spheres),
        cmocka_unit_test(test_checker_phase),
    };
    return cmocka_run_group_tests(tests, NULL, NULL);
}
