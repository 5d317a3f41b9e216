/* The cost study's curves behave as the model says they must, on the course scene
 * at 64 x 48 with 3 runs per setting:
 *  - depth: every term of the recursion is non-negative (weights cR', cT', the
 *    local share 1 - cR - cT and the shading are >= 0), so cutting at depth d only
 *    removes light, and a deeper render is pointwise between it and the depth-32
 *    reference. The error can therefore never increase with depth; float rounding
 *    is monotone, so this holds exactly, not just within a tolerance.
 *  - time: wall-clock medians on a shared machine are noisy, so time growth is
 *    checked through the ray counts, which are deterministic and are what the
 *    time is spent on (they must not decrease with depth and must grow with spp).
 *    The only wall-clock check compares 64 spp with 1 spp: 64 times the rays, a
 *    ratio no scheduling noise on a 64 x 48 render comes close to.
 *  - the files the study promises exist, with the documented CSV header, and the
 *    plots leave each knob's reference off the curve and name it in the title. */
#define _POSIX_C_SOURCE 200809L
#include <setjmp.h>
#include <stdarg.h>
#include <stddef.h>
#include <stdint.h>
#include <stdio.h>
#include <cmocka.h>
#include <stdlib.h>
#include <string.h>
#include <unistd.h>

#include "study/cost.h"
#include "scene/scene.h"

static struct glint_scene *load_course_scene(void)
{
    const char *root = getenv("GLINT_SOURCE_ROOT");
    char path[4096];
    struct glint_scene *scene = NULL;
    struct glint_error err;
    snprintf(path, sizeof path, "%s/scenes/course-spheres.yaml", root ? root : GLINT_SOURCE_ROOT);
    if (glint_scene_load(path, &scene, &err) != GLINT_OK) fail_msg("%s", err.message);
    return scene;
}

static const struct glint_cost_row *row_of(const struct glint_cost_results *res,
                                           enum glint_cost_knob knob, const char *value)
{
    int k;
    for (k = 0; k < res->count; k++)
        if (res->rows[k].knob == knob && !strcmp(res->rows[k].value, value)) return &res->rows[k];
    fail_msg("no row %s=%s", glint_cost_knob_name(knob), value);
    return NULL;
}

/* The plot tells no fiction: the reference is not a point of the curve (its
 * error against itself is 0, which a log axis cannot show), no made-up "exact"
 * floor stands in for it, and the title says what the reference is. */
static void check_plot_script(const char *dir, const char *knob, const char *ref_label,
                              const char *title_part)
{
    char path[256], *text;
    long n;
    FILE *f;
    snprintf(path, sizeof path, "%s/cost_%s.gp", dir, knob);
    f = fopen(path, "r");
    assert_non_null(f);
    fseek(f, 0, SEEK_END);
    n = ftell(f);
    rewind(f);
    text = calloc((size_t)n + 1, 1);
    assert_non_null(text);
    assert_int_equal(fread(text, 1, (size_t)n, f), (size_t)n);
    fclose(f);
    if (strstr(text, ref_label) != NULL) fail_msg("%s: the reference %s is on the curve", path, ref_label);
    if (strstr(text, "1e-09") != NULL || strstr(text, "exact =") != NULL)
        fail_msg("%s: a made-up error stands in for the reference", path);
    if (strstr(text, title_part) == NULL) fail_msg("%s: the title does not name the reference", path);
    free(text);
}

static void test_depth_and_spp_curves(void **state)
{
    struct glint_scene *scene = load_course_scene();
    struct glint_cost_options opt;
    static struct glint_cost_results res;
    struct glint_error err;
    char dir[] = "/tmp/glint_cost_test_XXXXXX", path[256], line[256];
    const struct glint_cost_row *prev = NULL, *r;
    FILE *f;
    int d, spp;
    (void)state;
    assert_non_null(mkdtemp(dir));
    glint_cost_options_init(&opt);
    opt.width = 64;
    opt.height = 48;
    opt.runs = 3;
    opt.threads = 2;
    opt.knobs = (1u << GLINT_COST_DEPTH) | (1u << GLINT_COST_SPP);
    if (glint_cost_study(scene, &opt, dir, &res, &err) != GLINT_OK) fail_msg("%s", err.message);

    /* depth 0..16, then the depth-32 reference: error never increases */
    for (d = 0; d <= 16; d++) {
        char v[8];
        snprintf(v, sizeof v, "%d", d);
        r = row_of(&res, GLINT_COST_DEPTH, v);
        assert_true(r->seconds_min <= r->seconds_median && r->seconds_median <= r->seconds_max);
        if (prev) {
            if (!(r->rms_error <= prev->rms_error) || !(r->max_error <= prev->max_error) ||
                r->pixels_over > prev->pixels_over)
                fail_msg("depth %d is worse than depth %d: rms %.17g > %.17g or max %.17g > "
                         "%.17g or %lld > %lld pixels over",
                         d, d - 1, r->rms_error, prev->rms_error, r->max_error, prev->max_error,
                         r->pixels_over, prev->pixels_over);
            assert_true(r->rays >= prev->rays);
        }
        prev = r;
    }
    r = row_of(&res, GLINT_COST_DEPTH, "32");
    assert_true(r->is_reference);
    assert_true(r->rms_error == 0.0 && r->rays >= prev->rays);
    /* the curve is not flat: depth 0 misses every reflection and refraction */
    assert_true(row_of(&res, GLINT_COST_DEPTH, "0")->rms_error > 10.0 * prev->rms_error);
    assert_true(row_of(&res, GLINT_COST_DEPTH, "16")->rays >
                2 * row_of(&res, GLINT_COST_DEPTH, "0")->rays);

    /* spp: rays grow with the sample count, and so does the time (64 vs 1) */
    prev = NULL;
    for (spp = 1; spp <= 256; spp *= 4) {
        char v[8];
        snprintf(v, sizeof v, "%d", spp);
        r = row_of(&res, GLINT_COST_SPP, v);
        if (prev) assert_true(r->rays > prev->rays);
        prev = r;
    }
    assert_true(row_of(&res, GLINT_COST_SPP, "64")->seconds_median >
                row_of(&res, GLINT_COST_SPP, "1")->seconds_median);
    assert_true(row_of(&res, GLINT_COST_SPP, "64")->rms_error <
                row_of(&res, GLINT_COST_SPP, "1")->rms_error);
    assert_true(res.conclusions[GLINT_COST_DEPTH][0] != '\0');
    assert_true(res.conclusions[GLINT_COST_SPP][0] != '\0');
    assert_true(res.conclusions[GLINT_COST_FRESNEL][0] == '\0'); /* not studied */

    /* the files */
    snprintf(path, sizeof path, "%s/cost.csv", dir);
    f = fopen(path, "r");
    assert_non_null(f);
    assert_non_null(fgets(line, sizeof line, f));
    assert_string_equal(line, "knob,value,seconds_median,seconds_min,seconds_max,rays,"
                              "rms_error,max_error,psnr_db,pixels_over_1_255\n");
    fclose(f);
    snprintf(path, sizeof path, "%s/conclusions.txt", dir);
    assert_int_equal(access(path, R_OK), 0);
    snprintf(path, sizeof path, "%s/conclusions.json", dir);
    assert_int_equal(access(path, R_OK), 0);
    check_plot_script(dir, "depth", "\"32\"", "reference depth 32 (not drawn)");
    check_plot_script(dir, "spp", "\"256\"", "reference 256 spp (not drawn)");
    snprintf(path, sizeof path, "rm -rf '%s'", dir);
    assert_int_equal(system(path), 0);
    glint_scene_destroy(scene);
}

/* Settings shared by knobs are rendered once: the depth knob's reference is the
 * threshold knob's, depth 5 (the scene's) is spp 1 and Fresnel "none" on this
 * scene (whose glass has no Fresnel). A shared row carries the very times of
 * the render it shares (three wall-clock medians never agree to the bit by
 * chance), while its error is against its own knob's reference: the same as in
 * a study of that knob alone, where the setting is rendered for itself. */
static void test_shared_settings_rendered_once(void **state)
{
    struct glint_scene *scene = load_course_scene();
    struct glint_cost_options opt;
    static struct glint_cost_results all, alone;
    struct glint_error err;
    const struct glint_cost_row *a, *b;
    (void)state;
    glint_cost_options_init(&opt);
    opt.width = 48;
    opt.height = 36;
    opt.runs = 3;
    opt.threads = 2;
    opt.knobs = (1u << GLINT_COST_DEPTH) | (1u << GLINT_COST_THRESHOLD) |
                (1u << GLINT_COST_FRESNEL) | (1u << GLINT_COST_SPP);
    if (glint_cost_study(scene, &opt, NULL, &all, &err) != GLINT_OK) fail_msg("%s", err.message);
    a = row_of(&all, GLINT_COST_DEPTH, "32");
    b = row_of(&all, GLINT_COST_THRESHOLD, "0");
    assert_true(a->seconds_median == b->seconds_median && a->seconds_min == b->seconds_min &&
                a->seconds_max == b->seconds_max && a->rays == b->rays);
    assert_true(b->is_reference && b->knob == GLINT_COST_THRESHOLD);
    a = row_of(&all, GLINT_COST_DEPTH, "5");
    b = row_of(&all, GLINT_COST_SPP, "1");
    assert_true(a->seconds_median == b->seconds_median && a->rays == b->rays);
    assert_true(row_of(&all, GLINT_COST_FRESNEL, "none")->seconds_median == a->seconds_median);
    /* a different setting is its own render */
    assert_true(row_of(&all, GLINT_COST_DEPTH, "4")->seconds_median != a->seconds_median);
    /* each shared row's error is against its own knob's reference */
    assert_true(a->rms_error > 0.0 && b->rms_error > 0.0 && a->rms_error != b->rms_error);
    opt.knobs = 1u << GLINT_COST_SPP;
    if (glint_cost_study(scene, &opt, NULL, &alone, &err) != GLINT_OK) fail_msg("%s", err.message);
    a = row_of(&alone, GLINT_COST_SPP, "1");
    assert_true(a->rms_error == b->rms_error && a->max_error == b->max_error &&
                a->pixels_over == b->pixels_over);
    assert_true(a->seconds_median != b->seconds_median);
    glint_scene_destroy(scene);
}

int main(void)
{
    const struct CMUnitTest tests[] = {
        cmocka_unit_test(test_depth_and_spp_curves),
        cmocka_unit_test(test_shared_settings_rendered_once),
    };
    return cmocka_run_group_tests(tests, NULL, NULL);
}
