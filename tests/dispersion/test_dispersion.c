/* Dispersion (docs/dispersion.md): what the loader reads for `ior`, when a
 * scene calls for the effect, the colour of the wavelength samples, and
 * renders whose answer is known without the closed forms of validation/
 * (those are suite_dispersion.c): a Cauchy glass with B = C = 0 renders as the
 * constant glass to the uplift's round trip, and `render.dispersion: rgb`
 * renders a dispersive glass as the constant glass of its n_d, bit for bit. */
#include <setjmp.h>
#include <stdarg.h>
#include <stddef.h>
#include <stdint.h>
#include <stdio.h>
#include <string.h>
#include <cmocka.h>
#include <math.h>

#include "glint/scene.h"
#include "optics/cie.h"
#include "optics/dispersion.h"
#include "render/render.h"
#include "render/spectral.h"
#include "scene/effects.h"
#include "scene/scene.h"
#include "study/cost.h"
#include "study/cost_internal.h"
#include "util/image.h"

/* A glass sphere over a lit checker floor under a coloured sky: refraction,
 * Fresnel, total internal reflection, texture, shadows and a background of
 * three different channels all meet the split. */
#define GLASS_SCENE(render, ior)                                                        \
    "image: {width: 40, height: 30}\n"                                                  \
    "render: {max_depth: 5" render "}\n"                                                \
    "camera: {position: [0, 2, -6], look_at: [0, 1, 0], up: [0, 1, 0], fov_deg: 45}\n"  \
    "background: [0.25, 0.35, 0.55]\n"                                                  \
    "lights: [{position: [-5, 9, -7], color: [1, 1, 1]}]\n"                             \
    "materials:\n"                                                                      \
    "  floor: {checker: {a: [0.9, 0.9, 0.9], b: [0.1, 0.1, 0.1], size: 1}}\n"          \
    "  glass: {refract: 0.9, ior: " ior ", fresnel: exact, ks: [0.5, 0.5, 0.5]}\n"      \
    "objects:\n"                                                                        \
    "  - {plane: {normal: [0, 1, 0], offset: 0}, material: floor}\n"                    \
    "  - {sphere: {center: [0, 1, 0], radius: 1}, material: glass}\n"

/* The Cauchy glass of B = C = 0 against the constant one: the sky and the
 * floor's grey cells seen through the glass come back through Smits'
 * uplift and the CIE observer. A grey is exact (the samples' white is
 * normalized to (1, 1, 1)); the sky (0.25, 0.35, 0.55) comes back within
 * Smits' round trip, which misses his own primaries by a few per cent (his
 * basis spectra are fitted to an equal-energy white, not to sRGB's). Measured:
 * 0.0129 at 16 samples; the bound leaves room for other sample counts. */
#define CAUCHY_FLAT_TOL 0.02

static struct glint_scene *load(const char *text, struct glint_error *err)
{
    struct glint_scene *s = NULL;
    if (glint_scene_load_string(text, strlen(text), "test.yaml", &s, err) != GLINT_OK)
        return NULL;
    return s;
}

static void render(const struct glint_scene *s, struct glint_image *img)
{
    struct glint_render_options opt;
    struct glint_error err;
    glint_render_options_init(&opt, s);
    opt.threads = 1;
    assert_int_equal(glint_render(s, &opt, img, NULL, &err), GLINT_OK);
}

static const struct glint_material *glass(const struct glint_scene *s)
{
    int k;
    for (k = 0; k < s->material_count; k++)
        if (strcmp(s->materials[k].name, "glass") == 0) return &s->materials[k];
    fail_msg("no glass");
    return NULL;
}

static void test_loader_forms(void **state)
{
    struct glint_error err;
    struct glint_scene *s;
    struct glint_ior_model bk7;
    double l2 = GLINT_LAMBDA_D_UM * GLINT_LAMBDA_D_UM;
    (void)state;
    s = load(GLASS_SCENE("", "1.5"), &err);
    assert_non_null(s);
    assert_int_equal(glass(s)->ior_model.kind, GLINT_IOR_CONSTANT);
    assert_true(glass(s)->ior == 1.5);
    glint_scene_destroy(s);

    s = load(GLASS_SCENE("", "BK7"), &err);
    assert_non_null(s);
    assert_true(glint_ior_catalogue("BK7", &bk7));
    assert_int_equal(glass(s)->ior_model.kind, GLINT_IOR_SELLMEIER);
    assert_int_equal(glass(s)->ior_model.terms, 3);
    assert_true(glass(s)->ior == glint_ior_at(&bk7, GLINT_LAMBDA_D_UM));
    assert_true(fabs(glass(s)->ior - 1.5168) < 5e-5);
    glint_scene_destroy(s);

    s = load(GLASS_SCENE("", "{cauchy: [1.5, 0.0042]}"), &err);
    assert_non_null(s);
    assert_int_equal(glass(s)->ior_model.kind, GLINT_IOR_CAUCHY);
    assert_true(glass(s)->ior == 1.5 + 0.0042 / l2 + 0.0 / (l2 * l2));
    glint_scene_destroy(s);

    s = load(GLASS_SCENE("", "{sellmeier: {b: [1.03961212, 0.231792344, 1.01046945], c: "
                             "[0.00600069867, 0.0200179144, 103.560653]}}"),
             &err);
    assert_non_null(s);
    assert_true(glass(s)->ior == glint_ior_at(&bk7, GLINT_LAMBDA_D_UM));
    glint_scene_destroy(s);

    s = load(GLASS_SCENE(", wavelengths: 64, dispersion: rgb", "water"), &err);
    assert_non_null(s);
    assert_int_equal(s->settings.wavelengths, 64);
    assert_int_equal(s->settings.dispersion, GLINT_DISPERSION_RGB);
    glint_scene_destroy(s);
}

static void test_effect(void **state)
{
    struct glint_error err;
    struct glint_scene *s;
    (void)state;
    s = load(GLASS_SCENE("", "F2"), &err);
    assert_non_null(s);
    assert_true(glint_effects_analyze(s, &s->settings) & GLINT_EFFECT_DISPERSION);
    assert_string_equal(glint_effect_name(GLINT_EFFECT_DISPERSION), "dispersion");
    s->settings.dispersion = GLINT_DISPERSION_RGB; /* asked for RGB */
    assert_false(glint_effects_analyze(s, &s->settings) & GLINT_EFFECT_DISPERSION);
    s->settings.dispersion = GLINT_DISPERSION_SPECTRAL;
    s->settings.polarization = GLINT_POLARIZATION_STOKES; /* Stokes renders are RGB */
    assert_false(glint_effects_analyze(s, &s->settings) & GLINT_EFFECT_DISPERSION);
    glint_scene_destroy(s);
    s = load(GLASS_SCENE("", "1.62"), &err); /* a constant index: no dispersion */
    assert_non_null(s);
    assert_false(glint_effects_analyze(s, &s->settings) & GLINT_EFFECT_DISPERSION);
    glint_scene_destroy(s);
}

/* The samples' colours: the white spectrum sums to (1, 1, 1) for any count,
 * the table is CIE's, and the uplift is Smits' (white is his white). */
static void test_colour(void **state)
{
    static const int counts[] = {1, 3, 16, 256};
    struct glint_error err;
    glint_vec3 c;
    size_t j;
    int k;
    (void)state;
    for (j = 0; j < sizeof counts / sizeof counts[0]; j++) {
        struct glint_spectral *sp;
        double white[256];
        assert_int_equal(glint_spectral_create(counts[j], &sp, &err), GLINT_OK);
        for (k = 0; k < sp->n; k++) {
            white[k] = glint_smits_uplift(glint_vec3_make(1, 1, 1), sp->lambda_nm[k]);
            assert_true(sp->lambda_nm[k] > GLINT_SPECTRUM_MIN_NM &&
                        sp->lambda_nm[k] < GLINT_SPECTRUM_MAX_NM);
        }
        c = glint_spectral_colour(sp, white);
        assert_true(fabs(c.x - 1.0) < 1e-12 && fabs(c.y - 1.0) < 1e-12 && fabs(c.z - 1.0) < 1e-12);
        glint_spectral_destroy(sp);
    }
    c = glint_cie_cmf(555.0);
    assert_true(c.x == 0.512050 && c.y == 1.0 && c.z == 0.005750);
    c = glint_cie_cmf(557.5); /* halfway to 560 nm's (0.5945, 0.995, 0.0039) */
    assert_true(fabs(c.x - 0.5532750) < 1e-15 && fabs(c.y - 0.9975) < 1e-15);
    c = glint_cie_cmf(379.0);
    assert_true(c.x == 0.0 && c.y == 0.0 && c.z == 0.0);
    /* D65's white point (0.95047, 1, 1.08883) is sRGB's white to the matrix's
     * four decimals */
    c = glint_cie_xyz_to_srgb(glint_vec3_make(0.95047, 1.0, 1.08883));
    assert_true(fabs(c.x - 1.0) < 1e-3 && fabs(c.y - 1.0) < 1e-3 && fabs(c.z - 1.0) < 1e-3);
    /* Smits: white is his white spectrum, a pure red his red, and grey scales */
    assert_true(fabs(glint_smits_uplift(glint_vec3_make(1, 1, 1), 380.0 + 3.0 * 340.0 / 9.0) -
                     0.9993) < 1e-12);
    assert_true(fabs(glint_smits_uplift(glint_vec3_make(1, 0, 0), 700.0) - 1.0149) < 1e-15);
    assert_true(glint_smits_uplift(glint_vec3_make(1, 0, 0), 500.0) == 0.0);
    assert_true(fabs(glint_smits_uplift(glint_vec3_make(0.3, 0.3, 0.3), 600.0) -
                     0.3 * glint_smits_uplift(glint_vec3_make(1, 1, 1), 600.0)) < 1e-16);
}

/* The largest channel difference of two renders. */
static double max_diff(const struct glint_image *a, const struct glint_image *b)
{
    size_t k, n = (size_t)a->width * (size_t)a->height * 3;
    double worst = 0.0;
    for (k = 0; k < n; k++) worst = fmax(worst, fabs((double)a->rgb[k] - (double)b->rgb[k]));
    return worst;
}

/* Smits' uplift in each of its six orders of the components: the smallest
 * component times white, plus the two differences times the secondary and the
 * primary it names, each basis spectrum read back as the uplift of a pure colour
 * (cyan (0, 1, 1) is his cyan alone, and so on). */
static double smits_parts(glint_vec3 c, double lambda)
{
    double w = glint_smits_uplift(glint_vec3_make(1, 1, 1), lambda);
    double cy = glint_smits_uplift(glint_vec3_make(0, 1, 1), lambda);
    double mg = glint_smits_uplift(glint_vec3_make(1, 0, 1), lambda);
    double ye = glint_smits_uplift(glint_vec3_make(1, 1, 0), lambda);
    double re = glint_smits_uplift(glint_vec3_make(1, 0, 0), lambda);
    double gr = glint_smits_uplift(glint_vec3_make(0, 1, 0), lambda);
    double bl = glint_smits_uplift(glint_vec3_make(0, 0, 1), lambda);
    if (c.x <= c.y && c.x <= c.z)
        return c.y <= c.z ? c.x * w + (c.y - c.x) * cy + (c.z - c.y) * bl
                          : c.x * w + (c.z - c.x) * cy + (c.y - c.z) * gr;
    if (c.y <= c.x && c.y <= c.z)
        return c.x <= c.z ? c.y * w + (c.x - c.y) * mg + (c.z - c.x) * bl
                          : c.y * w + (c.z - c.y) * mg + (c.x - c.z) * re;
    return c.x <= c.y ? c.z * w + (c.x - c.z) * ye + (c.y - c.x) * gr
                      : c.z * w + (c.y - c.z) * ye + (c.x - c.y) * re;
}

static void test_uplift_orders(void **state)
{
    static const double rgb[6][3] = {{0.2, 0.5, 0.7}, {0.2, 0.7, 0.5}, {0.5, 0.2, 0.7},
                                     {0.7, 0.2, 0.5}, {0.5, 0.7, 0.2}, {0.7, 0.5, 0.2}};
    int k, j;
    (void)state;
    for (k = 0; k < 6; k++)
        for (j = 0; j <= 40; j++) {
            double lambda = 380.0 + 10.0 * j;
            glint_vec3 c = glint_vec3_make(rgb[k][0], rgb[k][1], rgb[k][2]);
            /* the same operations in the same order: equal to the last bit */
            assert_true(glint_smits_uplift(c, lambda) == smits_parts(c, lambda));
        }
}

static void test_cauchy_flat_is_constant(void **state)
{
    struct glint_error err;
    struct glint_scene *c = load(GLASS_SCENE("", "1.5"), &err);
    struct glint_scene *f = load(GLASS_SCENE("", "{cauchy: [1.5, 0, 0]}"), &err);
    struct glint_image ic, i_f;
    double d;
    (void)state;
    assert_non_null(c);
    assert_non_null(f);
    assert_true(glint_effects_analyze(f, &f->settings) & GLINT_EFFECT_DISPERSION);
    render(c, &ic);
    render(f, &i_f);
    d = max_diff(&ic, &i_f);
    printf("cauchy B = C = 0 against n = 1.5: largest channel difference %.3g (tolerance %g)\n",
           d, CAUCHY_FLAT_TOL);
    assert_true(d <= CAUCHY_FLAT_TOL);
    assert_true(d > 0.0); /* the spectral path did run: the uplift is not exact */
    glint_image_destroy(&ic);
    glint_image_destroy(&i_f);
    glint_scene_destroy(c);
    glint_scene_destroy(f);
}

/* render.dispersion: rgb takes the RGB path with n_d, bit for bit. */
static void test_rgb_mode_is_n_d(void **state)
{
    struct glint_error err;
    struct glint_scene *r = load(GLASS_SCENE(", dispersion: rgb", "F2"), &err);
    struct glint_scene *c;
    struct glint_image ir, ic;
    char text[2048], ior[64];
    (void)state;
    assert_non_null(r);
    snprintf(ior, sizeof ior, "%.17g", glass(r)->ior);
    snprintf(text, sizeof text, GLASS_SCENE("", "%s"), ior);
    c = load(text, &err);
    assert_non_null(c);
    render(r, &ir);
    render(c, &ic);
    assert_memory_equal(ir.rgb, ic.rgb, (size_t)ir.width * (size_t)ir.height * 3 * sizeof(float));
    glint_image_destroy(&ir);
    glint_image_destroy(&ic);
    glint_scene_destroy(r);
    glint_scene_destroy(c);
}

/* glint cost's wavelengths knob: no settings for a scene without dispersion
 * (the course-scene study keeps its renders), 4..64 against 256 for one with
 * it, and a conclusion drawn from the rows. */
static void test_cost_knob(void **state)
{
    static const int counts[] = {4, 8, 16, 32, 64, 256};
    static struct glint_cost_plan plan;
    static struct glint_cost_results res;
    struct glint_cost_options opt;
    struct glint_error err;
    struct glint_scene *s;
    int k, n = 0;
    (void)state;
    glint_cost_options_init(&opt);
    s = load(GLASS_SCENE("", "1.5"), &err);
    assert_non_null(s);
    assert_int_equal(glint_cost_plan_make(s, &opt, &plan, &err), GLINT_OK);
    for (k = 0; k < plan.count; k++) assert_int_not_equal(plan.jobs[k].knob, GLINT_COST_WAVELENGTHS);
    glint_scene_destroy(s);
    s = load(GLASS_SCENE("", "F2"), &err);
    assert_non_null(s);
    assert_int_equal(glint_cost_plan_make(s, &opt, &plan, &err), GLINT_OK);
    memset(&res, 0, sizeof res);
    for (k = 0; k < plan.count; k++) {
        const struct glint_cost_job *j = &plan.jobs[k];
        if (j->knob != GLINT_COST_WAVELENGTHS) continue;
        assert_int_equal(j->settings.wavelengths, counts[n]);
        assert_int_equal(j->is_reference, counts[n] == 256);
        /* rows as a study would give them: 16 and more converged */
        res.rows[res.count].knob = GLINT_COST_WAVELENGTHS;
        snprintf(res.rows[res.count].value, sizeof res.rows[0].value, "%d", counts[n]);
        res.rows[res.count].is_reference = j->is_reference;
        res.rows[res.count].pixels_over_percent = counts[n] < 16 ? 5.0 : 0.0;
        res.rows[res.count].seconds_median = counts[n];
        res.count++;
        n++;
    }
    assert_int_equal(n, 6);
    glint_cost_conclude(&res);
    printf("wavelengths: %s\n", res.conclusions[GLINT_COST_WAVELENGTHS]);
    assert_non_null(strstr(res.conclusions[GLINT_COST_WAVELENGTHS],
                           "16 wavelengths are within 1/255 of 256 on 100 % of pixels in 6.25 %"));
    glint_scene_destroy(s);
}

int main(void)
{
    const struct CMUnitTest tests[] = {
        cmocka_unit_test(test_loader_forms),
        cmocka_unit_test(test_effect),
        cmocka_unit_test(test_colour),
        cmocka_unit_test(test_uplift_orders),
        cmocka_unit_test(test_cauchy_flat_is_constant),
        cmocka_unit_test(test_rgb_mode_is_n_d),
        cmocka_unit_test(test_cost_knob),
    };
    return cmocka_run_group_tests(tests, NULL, NULL);
}
