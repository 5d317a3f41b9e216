/* The reference test: each scenes/NAME.yaml rendered by glint (glint_render,
 * the scene's own settings) against povray_refs/NAME.png (POV-Ray 3.7 on the
 * exported scene), with the limits of povray_refs/thresholds.txt. On a failure
 * a heat map reference-NAME-diff.png is written in the working directory. */
#define _POSIX_C_SOURCE 200809L
#include <setjmp.h>
#include <stdarg.h>
#include <stddef.h>
#include <stdint.h>

#include <cmocka.h>

#include "../povray/refs_common.h"
#include "image/compare.h"
#include "image/image_io.h"
#include "povray/export.h"
#include "render/render.h"
#include "scene/scene.h"

/* One step of an 8-bit display code on linear values: below it the two
 * renderers cannot be told apart on screen. */
#define WITHIN_TOL (1.0 / 255.0)
/* A difference of 2 % is visible: such pixels must be rare edge cases. */
#define OVER_TOL 0.02
/* The heat map's top colour (so a 0.05 difference shows as saturated). */
#define HEATMAP_SCALE 0.05

struct limits {
    char scene[128];
    double min_within, max_over;
};

struct limits_file {
    int count;
    struct limits def;
    int have_default;
    struct limits items[REFS_MAX_SCENES];
};

/* Reads thresholds.txt: "NAME MIN_WITHIN MAX_OVER # reason"; a scene line
 * without a reason is an error. */
static int read_limits(const char *root, struct limits_file *lf)
{
    char path[4400], line[1024];
    FILE *f;
    int n = 0;
    memset(lf, 0, sizeof *lf);
    snprintf(path, sizeof path, "%s/povray_refs/thresholds.txt", root);
    f = fopen(path, "r");
    if (f == NULL) {
        fprintf(stderr, "%s: cannot open\n", path);
        return -1;
    }
    while (fgets(line, sizeof line, f) != NULL) {
        struct limits l;
        char *hash = strchr(line, '#');
        n++;
        if (line[0] == '#' || strspn(line, " \t\r\n") == strlen(line)) continue;
        if (sscanf(line, "%127s %lf %lf", l.scene, &l.min_within, &l.max_over) != 3 ||
            hash == NULL || strspn(hash + 1, " \t\r\n") == strlen(hash + 1)) {
            fprintf(stderr, "%s:%d: expected 'NAME MIN_WITHIN MAX_OVER # reason'\n", path, n);
            fclose(f);
            return -1;
        }
        if (strcmp(l.scene, "default") == 0) {
            lf->def = l;
            lf->have_default = 1;
        } else if (lf->count < REFS_MAX_SCENES) {
            lf->items[lf->count++] = l;
        }
    }
    fclose(f);
    if (!lf->have_default) {
        fprintf(stderr, "%s: no 'default' line\n", path);
        return -1;
    }
    return 0;
}

static const struct limits *scene_limits(const struct limits_file *lf, const char *name)
{
    int i;
    for (i = 0; i < lf->count; i++)
        if (strcmp(lf->items[i].scene, name) == 0) return &lf->items[i];
    return NULL;
}

static double clamp01(double v)
{
    return v < 0.0 ? 0.0 : (v > 1.0 ? 1.0 : v);
}

/* 0 pass, 1 fail (after printing why). */
static int check_scene(const char *root, const char *name, const struct limits_file *lf)
{
    char path[4400];
    struct glint_scene *s = NULL;
    struct glint_error err;
    struct glint_povray_deviations dev;
    struct glint_render_options opt;
    struct glint_image mine = {0}, ref = {0};
    struct glint_stats stats;
    const struct limits *own = scene_limits(lf, name), *use;
    char *text = NULL;
    size_t len = 0, i, n, within = 0, over = 0;
    double max_err = 0.0, pct_within, pct_over;
    int approx, failed = 0;

    snprintf(path, sizeof path, "%s/scenes/%s.yaml", root, name);
    if (glint_scene_load(path, &s, &err) != GLINT_OK) {
        fprintf(stderr, "%s: %s\n", name, err.message);
        return 1;
    }
    if (glint_povray_export_string(s, &s->settings, &text, &len, &dev, &err) != GLINT_OK) {
        fprintf(stderr, "%s: export failed: %s\n", name, err.message);
        glint_scene_destroy(s);
        return 1;
    }
    free(text);
    approx = glint_povray_deviations_approx_count(&dev);
    if (approx > 0 && own == NULL) {
        fprintf(stderr, "%s: has %d named deviations (first: %s) but no line in "
                        "povray_refs/thresholds.txt giving its limits and the reason\n",
                name, approx, dev.items[0].id);
        failed = 1;
    }
    if (approx == 0 && own != NULL) {
        fprintf(stderr, "%s: has no deviations, so it must meet the default limits; remove "
                        "its line from povray_refs/thresholds.txt\n", name);
        failed = 1;
    }
    use = own != NULL ? own : &lf->def;

    snprintf(path, sizeof path, "%s/povray_refs/%s.png", root, name);
    if (glint_image_read(path, &ref, &err) != GLINT_OK) {
        fprintf(stderr, "%s: %s (run scripts/regen-povray-refs.sh)\n", name, err.message);
        glint_scene_destroy(s);
        return 1;
    }
    glint_render_options_init(&opt, s);
    /* POV-Ray has no polarization: a Stokes scene is compared through its
     * averaged render (the exporter's deviation "polarization") */
    opt.settings.polarization = GLINT_POLARIZATION_AVERAGED;
    if (glint_render(s, &opt, &mine, &stats, &err) != GLINT_OK) {
        fprintf(stderr, "%s: glint_render failed: %s\n", name, err.message);
        glint_image_destroy(&ref);
        glint_scene_destroy(s);
        return 1;
    }
    if (mine.width != ref.width || mine.height != ref.height) {
        fprintf(stderr, "%s: glint renders %dx%d, the reference is %dx%d\n", name, mine.width,
                mine.height, ref.width, ref.height);
        glint_image_destroy(&mine);
        glint_image_destroy(&ref);
        glint_scene_destroy(s);
        return 1;
    }

    /* per-pixel error: max over channels of |clamp(glint) - POV-Ray| */
    n = (size_t)mine.width * (size_t)mine.height;
    for (i = 0; i < n; i++) {
        double e = 0.0;
        int c;
        for (c = 0; c < 3; c++) {
            double d = fabs(clamp01((double)mine.rgb[3 * i + (size_t)c]) -
                            (double)ref.rgb[3 * i + (size_t)c]);
            if (d > e) e = d;
        }
        if (e <= WITHIN_TOL) within++;
        if (e > OVER_TOL) over++;
        if (e > max_err) max_err = e;
    }
    pct_within = 100.0 * (double)within / (double)n;
    pct_over = 100.0 * (double)over / (double)n;
    fprintf(stderr,
            "%-20s %dx%d  within 1/255: %.4f %% (min %.4g)  over 0.02: %.4f %% (max %.4g)  "
            "max error %.6f  deviations %d  glint %.3f s\n",
            name, mine.width, mine.height, pct_within, use->min_within, pct_over,
            use->max_over, max_err, approx, stats.seconds);
    if (pct_within < use->min_within || pct_over > use->max_over) {
        snprintf(path, sizeof path, "reference-%s-diff.png", name);
        if (glint_compare_heatmap(&mine, &ref, HEATMAP_SCALE, path, &err) == GLINT_OK)
            fprintf(stderr, "%s: FAILED; heat map in %s\n", name, path);
        else
            fprintf(stderr, "%s: FAILED (no heat map: %s)\n", name, err.message);
        failed = 1;
    }
    glint_image_destroy(&mine);
    glint_image_destroy(&ref);
    glint_scene_destroy(s);
    return failed;
}

static void test_every_scene_matches_povray(void **state)
{
    struct refs_list list;
    struct limits_file lf;
    int i, failures = 0;
    (void)state;
    assert_int_equal(refs_list_scenes(&list), 0);
    assert_true(list.count > 0);
    assert_int_equal(read_limits(list.root, &lf), 0);
    for (i = 0; i < lf.count; i++) {
        int k, known = 0;
        for (k = 0; k < list.count; k++)
            if (strcmp(list.name[k], lf.items[i].scene) == 0) known = 1;
        if (!known) {
            fprintf(stderr, "thresholds.txt names '%s', which is not a scene\n",
                    lf.items[i].scene);
            failures++;
        }
    }
    for (i = 0; i < list.count; i++) failures += check_scene(list.root, list.name[i], &lf);
    assert_int_equal(failures, 0);
}

int main(void)
{
    const struct CMUnitTest tests[] = {
        cmocka_unit_test(test_every_scene_matches_povray),
    };
    return cmocka_run_group_tests(tests, NULL, NULL);
}
