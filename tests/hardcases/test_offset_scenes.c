/* glint: robust offsets at every scale. The scenes scenes/hard/offset-*.yaml are one
 * scene (floor, a diffuse sphere resting on it, a mirror, a glass sphere, a thin
 * glass shell) at scale 1, 1e-4, 1e6 and 1e12, and at unit scale 1e6 from the
 * origin. Without falloff or absorption its image does not depend on scale or
 * position, so every render is compared pixel by pixel with the scaled-offset
 * render of the unit scene:
 *   - acne: a pixel darker than the reference (a ray that re-hit the surface it
 *     left: self-shadowing, a reflection or refraction of the surface itself);
 *   - leak: a pixel brighter than the reference (a ray started on the wrong side
 *     of a surface: light through a contact point, a shell wall skipped).
 * Each scene is rendered with the scaled offset (render.offset: scaled) and with
 * the course notes' fixed bias (offset: fixed, offset_eps: 1e-4). The scaled
 * offset must give zero defects at every scale; the fixed bias's counts are
 * printed, and it must fail at scale 1e-4, where the bias is a whole radius (which
 * also shows that the comparison sees defects). */
#include <math.h>
#include <setjmp.h>
#include <stdarg.h>
#include <stddef.h>
#include <stdint.h>
#include <stdio.h>
#include <stdlib.h>

#include <cmocka.h>

#include "render/render.h"
#include "scene/scene.h"

/* A pixel is a defect when a channel differs from the reference by more than
 * this: a quarter of one 8-bit display step (1/255). Self-shadowing removes a
 * diffuse term (kd N.L >= 0.8 * 0.02 even at grazing light), a skipped shell wall
 * changes the glass colour by its Fresnel share; the rounding differences between
 * scales are below 1e-9 (the same rays to ~1e-10 relative). */
#define DEFECT_TOL (0.25 / 255.0)

/* The fixed bias of the course notes (and of glint's render.offset_eps default). */
#define FIXED_BIAS 1e-4

struct variant {
    const char *file, *label;
};

static const struct variant variants[] = {
    {"offset-unit.yaml", "scale 1"},
    {"offset-small.yaml", "scale 1e-4"},
    {"offset-large.yaml", "scale 1e6"},
    {"offset-far.yaml", "1e6 from the origin"},
    {"offset-huge.yaml", "scale 1e12"},
};
#define VARIANT_COUNT (sizeof variants / sizeof variants[0])

struct counts {
    long acne, leak;
    double max_diff;
};

static struct glint_scene *load(const char *file)
{
    const char *root = getenv("GLINT_SOURCE_ROOT");
    char path[GLINT_PATH_MAX];
    struct glint_scene *s = NULL;
    struct glint_error err;
    snprintf(path, sizeof path, "%s/scenes/hard/%s", root ? root : GLINT_SOURCE_ROOT, file);
    if (glint_scene_load(path, &s, &err) != GLINT_OK) fail_msg("%s", err.message);
    return s;
}

static void render(const struct glint_scene *s, enum glint_offset_mode mode,
                   struct glint_image *img, struct glint_stats *st)
{
    struct glint_render_options opt;
    struct glint_error err;
    glint_render_options_init(&opt, s);
    opt.settings.offset = mode;
    opt.settings.offset_eps = FIXED_BIAS;
    if (glint_render(s, &opt, img, st, &err) != GLINT_OK) fail_msg("%s", err.message);
}

static struct counts compare(const struct glint_image *ref, const struct glint_image *img)
{
    struct counts c = {0, 0, 0.0};
    long p, n = (long)ref->width * ref->height;
    assert_int_equal(ref->width, img->width);
    assert_int_equal(ref->height, img->height);
    for (p = 0; p < n; p++) {
        double darker = 0.0, brighter = 0.0;
        int k;
        for (k = 0; k < 3; k++) {
            double d = (double)img->rgb[3 * p + k] - (double)ref->rgb[3 * p + k];
            if (-d > darker) darker = -d;
            if (d > brighter) brighter = d;
        }
        if (darker > c.max_diff) c.max_diff = darker;
        if (brighter > c.max_diff) c.max_diff = brighter;
        if (darker > DEFECT_TOL)
            c.acne++;
        else if (brighter > DEFECT_TOL)
            c.leak++;
    }
    return c;
}

static void offsets_at_every_scale(void **state)
{
    struct glint_scene *unit = load(variants[0].file);
    struct glint_image ref;
    struct glint_stats st;
    struct counts scaled[VARIANT_COUNT], fixed[VARIANT_COUNT];
    size_t v;
    long scaled_defects = 0;
    (void)state;
    render(unit, GLINT_OFFSET_SCALED, &ref, &st);
    assert_int_equal(st.nonfinite, 0);
    glint_scene_destroy(unit);

    for (v = 0; v < VARIANT_COUNT; v++) {
        struct glint_scene *s = load(variants[v].file);
        struct glint_image img;
        render(s, GLINT_OFFSET_SCALED, &img, &st);
        assert_int_equal(st.nonfinite, 0);
        scaled[v] = compare(&ref, &img);
        glint_image_destroy(&img);
        render(s, GLINT_OFFSET_FIXED, &img, &st);
        assert_int_equal(st.nonfinite, 0);
        fixed[v] = compare(&ref, &img);
        glint_image_destroy(&img);
        glint_scene_destroy(s);
    }

    print_message("defect pixels of %d (acne = darker, leak = brighter than the unit "
                  "scene by > %.2g)\n",
                  ref.width * ref.height, DEFECT_TOL);
    print_message("%-22s %8s %8s %10s   %8s %8s %10s\n", "scene", "scaled", "", "max diff",
                  "fixed", "1e-4", "max diff");
    print_message("%-22s %8s %8s %10s   %8s %8s %10s\n", "", "acne", "leak", "", "acne",
                  "leak", "");
    for (v = 0; v < VARIANT_COUNT; v++) {
        print_message("%-22s %8ld %8ld %10.3g   %8ld %8ld %10.3g\n", variants[v].label,
                      scaled[v].acne, scaled[v].leak, scaled[v].max_diff, fixed[v].acne,
                      fixed[v].leak, fixed[v].max_diff);
        scaled_defects += scaled[v].acne + scaled[v].leak;
    }
    glint_image_destroy(&ref);
    /* the scaled offset: no acne and no leak at any scale or position */
    assert_int_equal(scaled_defects, 0);
    /* the fixed bias is a whole radius at scale 1e-4: it must break there */
    assert_true(fixed[1].acne + fixed[1].leak > 0);
}

int main(void)
{
    const struct CMUnitTest tests[] = {
        cmocka_unit_test(offsets_at_every_scale),
    };
    return cmocka_run_group_tests(tests, NULL, NULL);
}
