/* Nested media: the medium stack gives every interface the indices of the two media
 * it separates (glass next to a liquid is n_glass / n_liquid), and
 * glint_effects_check_media refuses arrangements the stack cannot represent. */
#include <setjmp.h>
#include <stdarg.h>
#include <stddef.h>
#include <stdint.h>
#include <cmocka.h>
#include <math.h>

#include "../common/glint_test.h"
#include "fx_util.h"
#include "optics/snell.h"

/* Snell residual n_i sin(theta_i) - n_t sin(theta_t) from the ray tree's cosines:
 * each cosine carries a few ulps (reprojected hit, normalised direction), and
 * sin = sqrt(1 - cos^2) amplifies that by cos/sin <= 2 here: 1e-14 is ~50 ulps. */
#define SNELL_TOL 1e-14

static struct glint_raytree_node tree_nodes[FX_TREE_CAPACITY];

static struct glint_scene *from_string(const char *yaml)
{
    struct glint_scene *s = NULL;
    struct glint_error err;
    glint_error_clear(&err);
    if (glint_scene_load_string(yaml, strlen(yaml), "media.yaml", &s, &err) != GLINT_OK)
        fail_msg("%s", err.message);
    return s;
}

static double sin_of(double c) { return sqrt(fmax(0.0, 1.0 - c * c)); }

/* A ray through the filled shell off its axis: at every refracting hit the tree's
 * indices are those of the two media, and Snell's law holds with them. */
static void test_glass_next_to_liquid(void **state)
{
    struct glint_scene *s = from_string(
        "camera: {position: [0, 0, -6]}\n"
        "materials:\n"
        "  glass:  {refract: 1, ior: 1.5}\n"
        "  liquid: {ior: 1.333}\n"
        "objects:\n"
        "  - {hollow_sphere: {center: [0, 0, 0], radius: 1, thickness: 0.2}, material: glass,"
        " fill: liquid}\n");
    struct glint_tracer tr;
    struct glint_raytree tree;
    const double want[4][2] = {{1.0, 1.5}, {1.5, 1.333}, {1.333, 1.5}, {1.5, 1.0}};
    int k, n = 0;
    (void)state;
    assert_true(fx_tracer(s, &s->settings, &tr));
    fx_trace(&tr, glint_vec3_make(0.0, 0.45, -6.0), glint_vec3_make(0, 0, 1), &tree, tree_nodes,
             NULL);
    /* follow the straight-through chain: primary, then the refracted child each time */
    for (k = 0; k < tree.count && n < 4; k++) {
        const struct glint_raytree_node *nd = &tree_nodes[k];
        if (!nd->hit || nd->depth != n) continue;
        if (n > 0 && nd->kind != GLINT_RAY_REFRACTED) continue;
        glint_assert_near(nd->n_i, want[n][0], 0.0);
        glint_assert_near(nd->n_t, want[n][1], 0.0);
        assert_false(nd->tir);
        glint_assert_near(nd->n_i * sin_of(nd->cos_theta_i), nd->n_t * sin_of(nd->cos_theta_t),
                          SNELL_TOL);
        n++;
    }
    assert_int_equal(n, 4);
    glint_tracer_destroy(&tr);
    glint_scene_destroy(s);
}

/* HARD_CASES H8: inside glass (1.5) at 45 deg reaching water (1.333) transmits at
 * 52.72 deg; assuming air outside would wrongly give total internal reflection. A
 * water ball sits inside a glass ball and a ray starts inside the glass. */
static void test_glass_to_water_at_45_degrees(void **state)
{
    struct glint_scene *s = from_string(
        "camera: {position: [0, 0, -9]}\n"
        "materials:\n"
        "  glass: {refract: 1, ior: 1.5}\n"
        "  water: {refract: 1, ior: 1.333}\n"
        "objects:\n"
        "  - {sphere: {center: [0, 0, 0], radius: 5}, material: glass}\n"
        "  - {sphere: {center: [0, 0, 0], radius: 1}, material: water}\n");
    struct glint_tracer tr;
    struct glint_raytree tree;
    double b = sqrt(0.5); /* impact parameter for 45 deg on the unit water ball */
    double theta_t;
    (void)state;
    assert_true(fx_tracer(s, &s->settings, &tr));
    fx_trace(&tr, glint_vec3_make(0.0, b, -3.0), glint_vec3_make(0, 0, 1), &tree, tree_nodes,
             NULL);
    glint_assert_near(tree_nodes[0].n_i, 1.5, 0.0);
    glint_assert_near(tree_nodes[0].n_t, 1.333, 0.0);
    assert_false(tree_nodes[0].tir);
    glint_assert_near(acos(tree_nodes[0].cos_theta_i), GLINT_PI / 4.0, 1e-14);
    assert_true(glint_snell_theta_t(1.5, 1.333, GLINT_PI / 4.0, &theta_t));
    glint_assert_near(acos(tree_nodes[0].cos_theta_t), theta_t, 1e-13);
    glint_assert_near(theta_t * 180.0 / GLINT_PI, 52.72085986551343, 1e-10);
    /* and back out of the water into the glass: 1.333 -> 1.5 */
    assert_int_equal(tree_nodes[1].kind, GLINT_RAY_REFRACTED);
    glint_assert_near(tree_nodes[1].n_i, 1.333, 0.0);
    glint_assert_near(tree_nodes[1].n_t, 1.5, 0.0);
    glint_tracer_destroy(&tr);
    glint_scene_destroy(s);
}

static glint_status check(const char *yaml, struct glint_error *err)
{
    struct glint_scene *s = from_string(yaml);
    glint_status st;
    glint_error_clear(err);
    st = glint_effects_check_media(s, err);
    glint_scene_destroy(s);
    return st;
}

#define HEAD                                                                               \
    "camera: {position: [0, 0, -9]}\n"                                                     \
    "materials:\n"                                                                         \
    "  glass: {refract: 1, ior: 1.5}\n"                                                    \
    "  water: {refract: 0.9, ior: 1.333}\n"                                                \
    "  stone: {kd: [0.5, 0.5, 0.5]}\n"                                                     \
    "objects:\n"

static void expect_error(const char *objects, const char *fragment)
{
    struct glint_error err;
    char yaml[4096];
    snprintf(yaml, sizeof yaml, "%s%s", HEAD, objects);
    assert_int_equal(check(yaml, &err), GLINT_EINVALID);
    /* file:line:col of the second object first, then the reason */
    if (strncmp(err.message, "media.yaml:", 11) != 0 || strstr(err.message, fragment) == NULL)
        fail_msg("message '%s' lacks 'media.yaml:' or '%s'", err.message, fragment);
}

static void expect_ok(const char *objects)
{
    struct glint_error err;
    char yaml[4096];
    snprintf(yaml, sizeof yaml, "%s%s", HEAD, objects);
    if (check(yaml, &err) != GLINT_OK) fail_msg("unexpected: %s", err.message);
}

static void test_check_media_accepts_nested_and_apart(void **state)
{
    (void)state;
    /* apart, nested, in a filled cavity, in a glass wall, under a water plane */
    expect_ok("  - {sphere: {center: [-2, 0, 0], radius: 1}, material: glass}\n"
              "  - {sphere: {center: [2, 0, 0], radius: 1}, material: water}\n");
    expect_ok("  - {sphere: {center: [0, 0, 0], radius: 2}, material: glass}\n"
              "  - {sphere: {center: [0.5, 0, 0], radius: 1}, material: water}\n");
    expect_ok("  - {hollow_sphere: {center: [0, 0, 0], radius: 2, thickness: 0.5}, material: "
              "glass, fill: water}\n"
              "  - {sphere: {center: [0.2, 0, 0], radius: 1}, material: glass}\n");
    expect_ok("  - {hollow_sphere: {center: [0, 0, 0], radius: 3, thickness: 1}, material: "
              "glass}\n"
              "  - {sphere: {center: [2.5, 0, 0], radius: 0.25}, material: water}\n");
    expect_ok("  - {plane: {normal: [0, 1, 0], offset: 0}, material: water}\n"
              "  - {sphere: {center: [0, -2, 0], radius: 1}, material: glass}\n"
              "  - {sphere: {center: [0, 2, 0], radius: 1}, material: glass}\n");
    /* touching at one point (no ray of positive measure sees it) */
    expect_ok("  - {sphere: {center: [-1, 0, 0], radius: 1}, material: glass}\n"
              "  - {sphere: {center: [1, 0, 0], radius: 1}, material: glass}\n");
    /* opaque objects may overlap anything: no ray enters them */
    expect_ok("  - {sphere: {center: [0, 0, 0], radius: 1}, material: glass}\n"
              "  - {sphere: {center: [1, 0, 0], radius: 1}, material: stone}\n"
              "  - {plane: {normal: [0, 1, 0], offset: 0.5}, material: stone}\n");
    /* parallel planes with the same orientation nest (a layer of water on glass) */
    expect_ok("  - {plane: {normal: [0, 1, 0], offset: 0}, material: water}\n"
              "  - {plane: {normal: [0, 1, 0], offset: -1}, material: glass}\n");
}

static void test_check_media_refuses_overlap(void **state)
{
    (void)state;
    expect_error("  - {sphere: {center: [-0.5, 0, 0], radius: 1}, material: glass}\n"
                 "  - {sphere: {center: [0.5, 0, 0], radius: 1}, material: water}\n",
                 "partly overlap");
    /* the error points at the second object: line 7, column 5 of the file */
    {
        struct glint_error err;
        assert_int_equal(check(HEAD "  - {sphere: {center: [0, 0, 0], radius: 1}, material: glass}\n"
                                    "  - {sphere: {center: [0, 1, 0], radius: 1}, material: glass}\n",
                               &err),
                         GLINT_EINVALID);
        if (strncmp(err.message, "media.yaml:8:", 13) != 0) fail_msg("%s", err.message);
    }
    /* a glass ball sticking out of the water */
    expect_error("  - {plane: {normal: [0, 1, 0], offset: 0}, material: water}\n"
                 "  - {sphere: {center: [0, 0.5, 0], radius: 1}, material: glass}\n",
                 "partly overlap");
    /* a ball cutting a shell's cavity wall */
    expect_error("  - {hollow_sphere: {center: [0, 0, 0], radius: 2, thickness: 0.5}, "
                 "material: glass, fill: water}\n"
                 "  - {sphere: {center: [1.5, 0, 0], radius: 0.3}, material: water}\n",
                 "partly overlap");
    /* a liquid ball exactly the size of the cavity: use fill instead */
    expect_error("  - {hollow_sphere: {center: [0, 0, 0], radius: 2, thickness: 0.5}, "
                 "material: glass}\n"
                 "  - {sphere: {center: [0, 0, 0], radius: 1.5}, material: water}\n",
                 "share a surface");
    /* two tilted media planes meet along a line */
    expect_error("  - {plane: {normal: [0, 1, 0], offset: 0}, material: water}\n"
                 "  - {plane: {normal: [1, 1, 0], offset: 0}, material: glass}\n",
                 "partly overlap");
    /* facing half-spaces overlapping in a slab */
    expect_error("  - {plane: {normal: [0, 1, 0], offset: 0}, material: water}\n"
                 "  - {plane: {normal: [0, -1, 0], offset: 1}, material: glass}\n",
                 "partly overlap");
}

/* Deeper nesting than the stack holds is refused; exactly as deep is fine. */
static void test_check_media_depth(void **state)
{
    char yaml[8192];
    size_t len;
    int k;
    struct glint_error err;
    (void)state;
    len = (size_t)snprintf(yaml, sizeof yaml, "%s", HEAD);
    for (k = 0; k < GLINT_MEDIUM_STACK_MAX; k++)
        len += (size_t)snprintf(yaml + len, sizeof yaml - len,
                                "  - {sphere: {center: [0, 0, 0], radius: %d}, material: %s}\n",
                                k + 1, k % 2 ? "glass" : "water");
    assert_int_equal(check(yaml, &err), GLINT_OK);
    snprintf(yaml + len, sizeof yaml - len,
             "  - {sphere: {center: [0, 0, 0], radius: 0.5}, material: glass}\n");
    assert_int_equal(check(yaml, &err), GLINT_EINVALID);
    assert_non_null(strstr(err.message, "nested"));
}

/* The opaque objects around the camera stay on every medium stack: they count
 * towards the depth, and more enclosing objects than the stack holds are refused
 * by glint_media_at and by the tracer, never dropped. */
static void test_depth_counts_camera_containers(void **state)
{
    char yaml[8192];
    size_t len;
    int k;
    struct glint_error err;
    struct glint_scene *s;
    struct glint_medium_stack media;
    struct glint_tracer tr;
    (void)state;
    /* 8 opaque spheres around the camera, 8 nested glass spheres elsewhere: 16 */
    len = (size_t)snprintf(yaml, sizeof yaml, "%s", HEAD);
    for (k = 0; k < 8; k++)
        len += (size_t)snprintf(yaml + len, sizeof yaml - len,
                                "  - {sphere: {center: [0, 0, -9], radius: %d}, material: stone}\n",
                                k + 1);
    for (k = 0; k < 8; k++)
        len += (size_t)snprintf(yaml + len, sizeof yaml - len,
                                "  - {sphere: {center: [100, 0, 0], radius: %d}, material: %s}\n",
                                k + 1, k % 2 ? "glass" : "water");
    assert_int_equal(check(yaml, &err), GLINT_OK);
    /* one more opaque sphere around the camera: 17 */
    snprintf(yaml + len, sizeof yaml - len,
             "  - {sphere: {center: [0, 0, -9], radius: 20}, material: stone}\n");
    assert_int_equal(check(yaml, &err), GLINT_EINVALID);
    assert_non_null(strstr(err.message, "around the camera"));
    s = from_string(yaml);
    assert_int_equal(glint_tracer_init(&tr, s, &s->settings, GLINT_EFFECT_ALL,
                                       GLINT_TRACER_ACCEL_AUTO, &err),
                     GLINT_EINVALID);
    glint_scene_destroy(s);
    /* 17 opaque spheres around one point: glint_media_at refuses, naming it */
    len = (size_t)snprintf(yaml, sizeof yaml, "%s", HEAD);
    for (k = 0; k <= GLINT_MEDIUM_STACK_MAX; k++)
        len += (size_t)snprintf(yaml + len, sizeof yaml - len,
                                "  - {sphere: {center: [0, 0, 0], radius: %d}, material: stone}\n",
                                k + 1);
    s = from_string(yaml);
    assert_int_equal(glint_media_at(s, glint_vec3_make(0, 0, 0), &media, &err), GLINT_EINVALID);
    assert_non_null(strstr(err.message, "medium stack"));
    assert_int_equal(glint_media_at(s, glint_vec3_make(0, 0, 16.5), &media, &err), GLINT_OK);
    assert_int_equal(media.count, 1);
    assert_int_equal(media.e[0].object, GLINT_MEDIUM_STACK_MAX);
    glint_scene_destroy(s);
}

/* Every scene this area ships passes the check (they are meant to render). */
static void test_check_media_shipped_scenes(void **state)
{
    const char *names[] = {"absorbing-hollow.yaml", "fresnel-vs-r0.yaml",
                           "schlick-variants.yaml", "snells-window.yaml", "beer-depth.yaml",
                           "course-spheres.yaml"};
    int k;
    (void)state;
    for (k = 0; k < (int)(sizeof names / sizeof names[0]); k++) {
        struct glint_scene *s = fx_load(names[k]);
        struct glint_error err;
        assert_non_null(s);
        glint_error_clear(&err);
        if (glint_effects_check_media(s, &err) != GLINT_OK) fail_msg("%s", err.message);
        glint_scene_destroy(s);
    }
}

int main(void)
{
    const struct CMUnitTest tests[] = {
        cmocka_unit_test(test_glass_next_to_liquid),
        cmocka_unit_test(test_glass_to_water_at_45_degrees),
        cmocka_unit_test(test_check_media_accepts_nested_and_apart),
        cmocka_unit_test(test_check_media_refuses_overlap),
        cmocka_unit_test(test_check_media_depth),
        cmocka_unit_test(test_depth_counts_camera_containers),
        cmocka_unit_test(test_check_media_shipped_scenes),
    };
    return cmocka_run_group_tests(tests, NULL, NULL);
}
