/* Unit tests of the scene loader: good files load with the values they say,
 * defaults fill what they leave out, plane normals are normalised, materials
 * are resolved by name, and no prefix or one-byte mutation of a good file
 * crashes the loader or yields an error without file:line:col. */
#include <setjmp.h>
#include <stdarg.h>
#include <stddef.h>
#include <stdint.h>
#include <cmocka.h>

#include <float.h>
#include <math.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

#include "scene/scene.h"
#include "util/fileio.h"

/* Normalising a vector rounds a division and a square root and a product:
 * a few ulps of 1 is the most an exact normalisation can be off. */
#define NORMAL_TOL (4.0 * DBL_EPSILON)

static void good_path(char *buf, size_t size, const char *file)
{
    snprintf(buf, size, "%s/tests/scene/good/%s", GLINT_SOURCE_ROOT, file);
}

static struct glint_scene *load_good(const char *file)
{
    char path[4096];
    struct glint_scene *s = NULL;
    struct glint_error err;
    glint_status st;
    good_path(path, sizeof path, file);
    st = glint_scene_load(path, &s, &err);
    if (st != GLINT_OK) fprintf(stderr, "%s\n", err.message);
    assert_int_equal(st, GLINT_OK);
    assert_non_null(s);
    return s;
}

static int material_named(const struct glint_scene *s, const char *name)
{
    int i;
    for (i = 0; i < s->material_count; i++)
        if (strcmp(s->materials[i].name, name) == 0) return i;
    return -1;
}

static void assert_vec(glint_vec3 v, double x, double y, double z)
{
    assert_true(v.x == x);
    assert_true(v.y == y);
    assert_true(v.z == z);
}

static void test_full_file_values(void **state)
{
    struct glint_scene *s = load_good("full.yaml");
    const struct glint_material *glass, *floor_m;
    (void)state;
    assert_int_equal(s->settings.width, 800);
    assert_int_equal(s->settings.height, 600);
    assert_int_equal(s->settings.max_depth, 7);
    assert_true(s->settings.threshold == 0.01);
    assert_int_equal(s->settings.spp, 4);
    assert_int_equal(s->settings.shadows, GLINT_SHADOW_OPAQUE);
    assert_int_equal(s->settings.offset, GLINT_OFFSET_FIXED);
    assert_true(s->settings.offset_eps == 1e-5);
    assert_vec(s->camera.position, 0, 2, -8);
    assert_vec(s->camera.look_at, 0, 1, 0);
    assert_vec(s->camera.up, 0, 1, 0);
    assert_true(s->camera.fov_deg == 55.0);
    assert_vec(s->background, 0.2, 0.3, 0.5);
    assert_true(s->ambient_ior == 1.0003);

    assert_int_equal(s->light_count, 2);
    assert_vec(s->lights[0].position, -5, 10, -10);
    assert_vec(s->lights[0].color, 1, 0.9, 0.8);
    assert_vec(s->lights[1].color, 1, 1, 1); /* documented default */

    assert_int_equal(s->material_count, 4);
    assert_int_equal(material_named(s, "mirror"), 1);
    glass = &s->materials[material_named(s, "glass")];
    assert_true(glass->refract == 0.9);
    assert_true(glass->reflect == 0.1);
    assert_true(glass->ior == 1.5);
    assert_vec(glass->ks, 1, 1, 1);
    assert_true(glass->shininess == 50.0);
    assert_int_equal(glass->fresnel, GLINT_FRESNEL_SCHLICK2);
    assert_vec(glass->absorption, 0.1, 0.2, 0.3);
    assert_vec(glass->ka, 0.1, 0.1, 0.1); /* not given: default */
    assert_vec(glass->kd, 0.6, 0.6, 0.6);
    assert_false(glass->has_checker);
    floor_m = &s->materials[material_named(s, "floor")];
    assert_true(floor_m->has_checker);
    assert_vec(floor_m->checker.a, 0.9, 0.9, 0.9);
    assert_vec(floor_m->checker.b, 0.1, 0.1, 0.1);
    assert_true(floor_m->checker.size == 2.0);
    assert_vec(floor_m->kd, 0.9, 0.9, 0.9);

    assert_int_equal(s->object_count, 3);
    assert_int_equal(s->objects[0].shape.kind, GLINT_SHAPE_PLANE);
    assert_vec(s->objects[0].shape.plane.normal, 0, 1, 0); /* [0, 2, 0] normalised */
    assert_true(s->objects[0].shape.plane.offset == -1.0);
    assert_int_equal(s->objects[0].material, material_named(s, "floor"));
    assert_int_equal(s->objects[0].fill_material, -1);
    assert_int_equal(s->objects[0].line, 23);
    assert_int_equal(s->objects[0].col, 5);
    assert_int_equal(s->objects[1].shape.kind, GLINT_SHAPE_SPHERE);
    assert_vec(s->objects[1].shape.sphere.center, -3, 1, 0);
    assert_true(s->objects[1].shape.sphere.radius == 1.0);
    assert_int_equal(s->objects[1].material, material_named(s, "mirror"));
    assert_int_equal(s->objects[2].shape.kind, GLINT_SHAPE_HOLLOW_SPHERE);
    assert_true(s->objects[2].shape.shell.radius == 1.0);
    assert_true(s->objects[2].shape.shell.thickness == 0.1);
    assert_int_equal(s->objects[2].material, material_named(s, "glass"));
    assert_int_equal(s->objects[2].fill_material, material_named(s, "liquid"));
    assert_int_equal(s->objects[2].line, 25);
    assert_int_equal(s->objects[2].col, 5);
    assert_non_null(strstr(s->path, "full.yaml"));
    glint_scene_destroy(s);
}

static void test_defaults_applied(void **state)
{
    struct glint_scene *s = load_good("minimal.yaml");
    struct glint_scene d;
    struct glint_material md;
    (void)state;
    glint_scene_defaults(&d);
    glint_material_defaults(&md);
    assert_int_equal(s->settings.width, 640);
    assert_int_equal(s->settings.height, 480);
    assert_memory_equal(&s->settings, &d.settings, sizeof d.settings);
    assert_memory_equal(&s->camera, &d.camera, sizeof d.camera);
    assert_vec(s->camera.look_at, 0, 0, 1);
    assert_true(s->camera.fov_deg == 60.0);
    assert_vec(s->background, 0, 0, 0);
    assert_true(s->ambient_ior == 1.0);
    assert_int_equal(s->light_count, 0);
    assert_null(s->lights);
    assert_int_equal(s->material_count, 1);
    assert_string_equal(s->materials[0].name, "plain");
    strcpy(md.name, "plain");
    assert_memory_equal(&s->materials[0], &md, sizeof md);
    assert_int_equal(s->object_count, 1);
    glint_scene_destroy(s);
}

static void test_documented_defaults(void **state)
{
    struct glint_scene d;
    struct glint_material m;
    (void)state;
    glint_scene_defaults(&d);
    assert_int_equal(d.settings.max_depth, 5);
    assert_true(d.settings.threshold == 0.0);
    assert_int_equal(d.settings.spp, 1);
    assert_int_equal(d.settings.shadows, GLINT_SHADOW_FILTERED);
    assert_int_equal(d.settings.offset, GLINT_OFFSET_SCALED);
    assert_true(d.settings.offset_eps == 1e-4);
    assert_vec(d.camera.position, 0, 0, 0);
    assert_vec(d.camera.up, 0, 1, 0);
    assert_null(d.materials);
    assert_null(d.objects);
    glint_material_defaults(&m);
    assert_vec(m.ka, 0.1, 0.1, 0.1);
    assert_vec(m.kd, 0.6, 0.6, 0.6);
    assert_vec(m.ks, 0, 0, 0);
    assert_true(m.shininess == 40.0);
    assert_true(m.reflect == 0.0 && m.refract == 0.0);
    assert_true(m.ior == 1.0);
    assert_vec(m.absorption, 0, 0, 0);
    assert_int_equal(m.fresnel, GLINT_FRESNEL_NONE);
    assert_false(m.has_checker);
}

static void test_block_style_and_late_materials(void **state)
{
    struct glint_scene *s = load_good("block_style.yaml");
    const struct glint_object *pl;
    int chrome;
    (void)state;
    assert_true(s->camera.fov_deg == 45.0);
    assert_int_equal(s->object_count, 2);
    pl = &s->objects[0];
    assert_int_equal(pl->shape.kind, GLINT_SHAPE_PLANE);
    /* [3, 4, 0] normalised is (0.6, 0.8, 0) */
    assert_true(fabs(pl->shape.plane.normal.x - 0.6) <= NORMAL_TOL);
    assert_true(fabs(pl->shape.plane.normal.y - 0.8) <= NORMAL_TOL);
    assert_true(pl->shape.plane.normal.z == 0.0);
    assert_true(fabs(glint_vec3_length(pl->shape.plane.normal) - 1.0) <= NORMAL_TOL);
    assert_true(pl->shape.plane.offset == 0.0); /* default */
    assert_int_equal(s->objects[0].material, material_named(s, "floor"));
    chrome = material_named(s, "chrome");
    assert_true(chrome >= 0);
    assert_int_equal(s->objects[1].material, chrome);
    assert_true(s->materials[chrome].reflect == 0.8);
    assert_int_equal(s->materials[chrome].fresnel, GLINT_FRESNEL_CONSTANT);
    assert_true(s->materials[material_named(s, "floor")].checker.size == 0.5);
    assert_int_equal(s->objects[1].line, 14);
    assert_int_equal(s->objects[1].col, 5);
    glint_scene_destroy(s);
}

/* An error message starts with "name:line:col: " with positive numbers. */
static int has_position(const char *msg, const char *name)
{
    size_t n = strlen(name);
    unsigned long line = 0, col = 0;
    int used = 0;
    if (strncmp(msg, name, n) != 0 || msg[n] != ':') return 0;
    if (sscanf(msg + n, ":%lu:%lu: %n", &line, &col, &used) != 2 || used == 0) return 0;
    return line >= 1 && col >= 1;
}

static void test_utf8_and_byte_order_mark(void **state)
{
    struct glint_scene *s = load_good("utf8.yaml");
    int ete, rod;
    (void)state;
    assert_true(s->camera.fov_deg == 40.0);
    ete = material_named(s, "\xc3\xa9t\xc3\xa9");
    rod = material_named(s, "r\xc3\xb6" "d");
    assert_true(ete >= 0 && rod >= 0);
    assert_true(s->materials[ete].ior == 1.25);
    assert_true(s->materials[ete].refract == 1.0);
    assert_vec(s->materials[rod].kd, 0.5, 0.25, 0.125);
    assert_int_equal(s->objects[0].material, ete);
    assert_int_equal(s->objects[1].material, rod);
    glint_scene_destroy(s);
}

static glint_status load_text(const char *text, struct glint_scene **s,
                              struct glint_error *err)
{
    return glint_scene_load_string(text, strlen(text), "mem.yaml", s, err);
}

static void test_tiny_and_huge_normals(void **state)
{
    /* Scaling by the largest component before normalising keeps subnormal and
     * huge normals from underflowing to zero or overflowing to infinity. */
    static const char *const texts[] = {
        "camera: {}\nmaterials: {m: {}}\n"
        "objects: [{plane: {normal: [4e-320, 0, 0]}, material: m}]\n",
        "camera: {}\nmaterials: {m: {}}\n"
        "objects: [{plane: {normal: [1e308, 0, 1e308]}, material: m}]\n",
    };
    struct glint_scene *s;
    struct glint_error err;
    (void)state;
    assert_int_equal(load_text(texts[0], &s, &err), GLINT_OK);
    assert_vec(s->objects[0].shape.plane.normal, 1, 0, 0);
    glint_scene_destroy(s);
    assert_int_equal(load_text(texts[1], &s, &err), GLINT_OK);
    assert_true(fabs(s->objects[0].shape.plane.normal.x - sqrt(0.5)) <= NORMAL_TOL);
    assert_true(fabs(s->objects[0].shape.plane.normal.z - sqrt(0.5)) <= NORMAL_TOL);
    glint_scene_destroy(s);
}

/* Values exactly at every magnitude limit load unchanged (the limits are
 * inclusive and compared on the double the text rounds to). */
static void test_values_at_the_limits(void **state)
{
    struct glint_scene *s = load_good("limits.yaml");
    const struct glint_material *m;
    (void)state;
    assert_vec(s->camera.position, 1e15, -1e15, 1e15);
    assert_vec(s->camera.look_at, -1e15, 1e15, -1e15);
    assert_vec(s->background, 1e30, 0, 1e30);
    assert_true(s->ambient_ior == 1e-6);
    assert_int_equal(s->light_count, 1);
    assert_vec(s->lights[0].position, -1e15, 1e15, 0);
    assert_vec(s->lights[0].color, 1e30, 1e30, 1e30);
    m = &s->materials[material_named(s, "bright")];
    assert_vec(m->ka, 1e30, 0, 0);
    assert_vec(m->kd, 0, 1e30, 0);
    assert_vec(m->ks, 0, 0, 1e30);
    assert_true(m->shininess == 1e6);
    m = &s->materials[material_named(s, "dense")];
    assert_true(m->ior == 1e6);
    assert_vec(m->absorption, 1e30, 0, 1e30);
    assert_true(s->materials[material_named(s, "thin")].ior == 1e-6);
    m = &s->materials[material_named(s, "floor")];
    assert_true(m->has_checker);
    assert_vec(m->checker.a, 1e30, 1e30, 1e30);
    assert_true(m->checker.size == 1e15);
    assert_int_equal(s->object_count, 3);
    assert_vec(s->objects[0].shape.sphere.center, 1e15, 0, -1e15);
    assert_true(s->objects[0].shape.sphere.radius == 1e15);
    assert_vec(s->objects[1].shape.shell.center, 0, -1e15, 0);
    assert_true(s->objects[1].shape.shell.radius == 1e15);
    assert_true(s->objects[1].shape.shell.thickness == 9.99e14);
    assert_true(s->objects[2].shape.plane.offset == -1e15);
    glint_scene_destroy(s);
}

/* One ulp past each limit is refused: the next double above 1e15 is
 * 1e15 + 0.125, above 1e30 it is 1e30 + 2^47, and so on. Each text is a scene
 * with one value changed; each must fail at that value's line. */
static void test_one_ulp_past_the_limits(void **state)
{
    static const char *const values[][2] = {
        /* material keys; radius and center follow below */
        {"m: {ior: %.17g}", "ior"},
        {"m: {shininess: %.17g}", "shininess"},
        {"m: {kd: [0, %.17g, 0]}", "kd[1]"},
        {"m: {absorption: [%.17g, 0, 0]}", "absorption[0]"},
    };
    static const double limits[] = {1e6, 1e6, 1e30, 1e30};
    char text[512], frag[64];
    struct glint_scene *s;
    struct glint_error err;
    size_t i;
    (void)state;
    for (i = 0; i < sizeof limits / sizeof limits[0]; i++) {
        char mat[128];
        snprintf(mat, sizeof mat, values[i][0], nextafter(limits[i], INFINITY));
        snprintf(text, sizeof text,
                 "camera: {}\nmaterials: {%s}\n"
                 "objects: [{sphere: {center: [0, 0, 5], radius: 1}, material: m}]\n",
                 mat);
        s = (struct glint_scene *)&s;
        assert_int_equal(load_text(text, &s, &err), GLINT_EINVALID);
        assert_null(s);
        snprintf(frag, sizeof frag, "mem.yaml:2:");
        assert_true(strncmp(err.message, frag, strlen(frag)) == 0);
        snprintf(frag, sizeof frag, "%s must be", values[i][1]);
        assert_non_null(strstr(err.message, frag));
    }
    /* ior just below IOR_MIN, and coordinates just past COORD_MAX */
    snprintf(text, sizeof text,
             "camera: {}\nmaterials: {m: {ior: %.17g}}\n"
             "objects: [{sphere: {center: [0, 0, 5], radius: 1}, material: m}]\n",
             nextafter(1e-6, 0.0));
    assert_int_equal(load_text(text, &s, &err), GLINT_EINVALID);
    assert_non_null(strstr(err.message, "ior must be between 1e-6 and 1e6"));
    snprintf(text, sizeof text,
             "camera: {}\nmaterials: {m: {}}\n"
             "objects: [{sphere: {center: [0, 0, 5], radius: %.17g}, material: m}]\n",
             nextafter(1e15, INFINITY));
    assert_int_equal(load_text(text, &s, &err), GLINT_EINVALID);
    assert_non_null(strstr(err.message, "radius must be at most 1e15"));
    snprintf(text, sizeof text,
             "camera: {}\nmaterials: {m: {}}\n"
             "objects: [{sphere: {center: [0, %.17g, 5], radius: 1}, material: m}]\n",
             -nextafter(1e15, INFINITY));
    assert_int_equal(load_text(text, &s, &err), GLINT_EINVALID);
    assert_non_null(strstr(err.message, "center[1] must be between -1e15 and 1e15"));
}

/* The number forms YAML and strtod share load with their values; text after a
 * number, or a number in quotes, is refused at that value. */
static void test_number_forms(void **state)
{
    static const struct {
        const char *text;
        double value;
    } good[] = {{"1", 1.0},     {"-0.5", -0.5}, {".5", 0.5},      {"+2", 2.0},
                {"3.", 3.0},    {"1e-4", 1e-4}, {"2.5E+3", 2500.0}, {"-0", 0.0}};
    static const char *const bad[] = {"1 2", "1x", "12%", "1_0", "0.5.1", "'1'", "\"1\"",
                                      "1e", "1 e3"};
    char text[256], want[96];
    struct glint_scene *s;
    struct glint_error err;
    size_t i;
    (void)state;
    for (i = 0; i < sizeof good / sizeof good[0]; i++) {
        snprintf(text, sizeof text,
                 "camera: {}\nmaterials: {m: {}}\n"
                 "objects: [{plane: {normal: [0, 1, 0], offset: %s}, material: m}]\n",
                 good[i].text);
        if (load_text(text, &s, &err) != GLINT_OK) fprintf(stderr, "%s\n", err.message);
        assert_non_null(s);
        assert_true(s->objects[0].shape.plane.offset == good[i].value);
        glint_scene_destroy(s);
    }
    for (i = 0; i < sizeof bad / sizeof bad[0]; i++) {
        snprintf(text, sizeof text,
                 "camera: {}\nmaterials: {m: {}}\n"
                 "objects: [{plane: {normal: [0, 1, 0], offset: %s}, material: m}]\n",
                 bad[i]);
        s = (struct glint_scene *)&s;
        assert_int_equal(load_text(text, &s, &err), GLINT_EINVALID);
        assert_null(s);
        /* at the value: line 3, column of the value's first character */
        snprintf(want, sizeof want, "mem.yaml:3:%d: offset must be a number",
                 (int)(strstr(text, bad[i]) - strstr(text, "objects:")) + 1);
        if (strncmp(err.message, want, strlen(want)) != 0)
            fprintf(stderr, "[%s] %s\n  expected %s\n", bad[i], err.message, want);
        assert_true(strncmp(err.message, want, strlen(want)) == 0);
    }
}

static void test_string_matches_file(void **state)
{
    char path[4096], *text;
    size_t len;
    struct glint_scene *a = load_good("full.yaml"), *b = NULL;
    struct glint_error err;
    (void)state;
    good_path(path, sizeof path, "full.yaml");
    assert_int_equal(glint_fileio_read_all(path, &text, &len, &err), GLINT_OK);
    assert_int_equal(glint_scene_load_string(text, len, path, &b, &err), GLINT_OK);
    assert_int_equal(a->object_count, b->object_count);
    assert_memory_equal(a->objects, b->objects, sizeof *a->objects * (size_t)a->object_count);
    assert_memory_equal(a->materials, b->materials,
                        sizeof *a->materials * (size_t)a->material_count);
    assert_memory_equal(&a->settings, &b->settings, sizeof a->settings);
    glint_scene_destroy(a);
    glint_scene_destroy(b);
    free(text);
}

static void test_length_bounds_the_text(void **state)
{
    /* bytes past length are not part of the scene */
    static const char text[] =
        "camera: {}\nmaterials: {m: {}}\n"
        "objects: [{sphere: {center: [0, 0, 5], radius: 1}, material: m}]\n"
        "garbage: [[[";
    struct glint_scene *s = NULL;
    struct glint_error err;
    (void)state;
    assert_int_equal(glint_scene_load_string(text, strlen(text) - strlen("garbage: [[["),
                                             "mem.yaml", &s, &err),
                     GLINT_OK);
    glint_scene_destroy(s);
    assert_int_equal(glint_scene_load_string(text, strlen(text), "mem.yaml", &s, &err),
                     GLINT_EINVALID);
    assert_null(s);
    assert_true(has_position(err.message, "mem.yaml"));
    assert_non_null(strstr(err.message, "malformed YAML"));
    glint_scene_destroy(NULL);
}

static void try_load(const char *text, size_t len)
{
    struct glint_scene *s = NULL;
    struct glint_error err;
    glint_status st = glint_scene_load_string(text, len, "m.yaml", &s, &err);
    if (st == GLINT_OK) {
        assert_non_null(s);
        assert_true(s->object_count >= 1);
        glint_scene_destroy(s);
    } else {
        assert_int_equal(st, GLINT_EINVALID);
        assert_null(s);
        if (!has_position(err.message, "m.yaml")) fprintf(stderr, "%s\n", err.message);
        assert_true(has_position(err.message, "m.yaml"));
    }
}

static void test_prefixes_and_mutations(void **state)
{
    static const char repl[] = {'\0', '[', ']', '{', ':', '-', ' ', 'x', '\n', '&', '*',
                                '\t', '"', '9', '.', (char)0xff};
    char path[4096], *text, *copy;
    size_t len, i, r;
    struct glint_error err;
    (void)state;
    good_path(path, sizeof path, "full.yaml");
    assert_int_equal(glint_fileio_read_all(path, &text, &len, &err), GLINT_OK);
    copy = malloc(len + 1);
    assert_non_null(copy);
    for (i = 0; i <= len; i++) {
        memcpy(copy, text, i); /* exactly i bytes: no terminator to lean on */
        try_load(copy, i);
    }
    for (i = 0; i < len; i++) {
        for (r = 0; r < sizeof repl; r++) {
            memcpy(copy, text, len);
            copy[i] = repl[r];
            try_load(copy, len);
        }
    }
    free(copy);
    free(text);
}

/* The documented generator (docs/scene-format.md), written out again here so the
 * test checks the loader against the text, not against itself. */
static uint64_t doc_splitmix64(uint64_t *state)
{
    uint64_t z = (*state += 0x9E3779B97F4A7C15u);
    z = (z ^ (z >> 30)) * 0xBF58476D1CE4E5B9u;
    z = (z ^ (z >> 27)) * 0x94D049BB133111EBu;
    return z ^ (z >> 31);
}

static double doc_draw(double lo, double hi, uint64_t *state)
{
    double u = (double)(doc_splitmix64(state) >> 11) * 0x1.0p-53;
    double v = lo + (hi - lo) * u;
    return v > hi ? hi : v;
}

/* Stokes and a dispersive ior: refused with the default spectral dispersion (the
 * Stokes path would drop the spectrum), loaded with `dispersion: rgb` (every
 * index at the d line, asked for), and a constant index never refused. */
static void test_stokes_dispersive(void **state)
{
    static const char *const cases[][2] = {
        {"polarization: stokes", "BK7"},
        {"polarization: stokes, dispersion: rgb", "BK7"},
        {"polarization: stokes", "1.5"},
        {"dispersion: spectral", "BK7"},
    };
    static const glint_status want[] = {GLINT_EINVALID, GLINT_OK, GLINT_OK, GLINT_OK};
    size_t i;
    (void)state;
    for (i = 0; i < sizeof want / sizeof want[0]; i++) {
        struct glint_scene *s = NULL;
        struct glint_error err;
        char t[512];
        snprintf(t, sizeof t,
                 "render: {%s}\ncamera: {}\nmaterials: {g: {refract: 1, ior: %s}}\n"
                 "objects: [{sphere: {center: [0, 0, 3], radius: 1}, material: g}]\n",
                 cases[i][0], cases[i][1]);
        assert_int_equal(load_text(t, &s, &err), want[i]);
        if (want[i] != GLINT_OK) {
            assert_non_null(strstr(err.message, "mem.yaml:1:10: render.polarization: stokes"));
            assert_non_null(strstr(err.message, "dispersion: rgb"));
        }
        glint_scene_destroy(s);
    }
}

static void test_sphere_field(void **state)
{
    static const char text[] =
        "camera: {}\nmaterials: {m: {}, glass: {refract: 1, ior: 1.5}}\n"
        "objects:\n"
        "  - {plane: {normal: [0, 1, 0]}, material: glass}\n"
        "  - {sphere_field: {count: 5, seed: 7, min: [-1, 0, 2], max: [1, 2, 3], "
        "radius: [0.1, 0.2]}, material: m}\n";
    static const char *const bad[][2] = {
        {"{count: 0, min: [0, 0, 0], max: [1, 1, 1], radius: [1, 1]}", "count must be between 1 and 10000000"},
        {"{count: 2, min: [0, 0, 0], max: [1, -1, 1], radius: [1, 1]}", "sphere_field max[1] must be >= min[1] (y)"},
        {"{count: 2, min: [0, 0, 0], max: [1, 1, 1], radius: [2, 1]}", "sphere_field radius must be [smallest, largest]"},
        {"{count: 2, min: [0, 0, 0], max: [1, 1, 1], radius: [0, 1]}", "radius[0] must be > 0, got 0."},
        {"{count: 2, min: [0, 0, 0], max: [1, 1, 1]}", "missing required key 'radius' in sphere_field"},
    };
    struct glint_scene *s = NULL;
    struct glint_error err;
    uint64_t st = 7;
    char t[512];
    size_t i;
    (void)state;
    assert_int_equal(load_text(text, &s, &err), GLINT_OK);
    assert_int_equal(s->object_count, 6);
    for (i = 1; i < 6; i++) {
        const struct glint_object *o = &s->objects[i];
        double x = doc_draw(-1, 1, &st), y = doc_draw(0, 2, &st), z = doc_draw(2, 3, &st);
        double r = doc_draw(0.1, 0.2, &st);
        assert_int_equal(o->shape.kind, GLINT_SHAPE_SPHERE);
        assert_true(o->shape.sphere.center.x == x && o->shape.sphere.center.y == y &&
                    o->shape.sphere.center.z == z && o->shape.sphere.radius == r);
        assert_int_equal(o->material, 0);
        assert_int_equal(o->fill_material, -1);
        assert_int_equal(o->line, 5);
        assert_int_equal(o->col, 5);
    }
    glint_scene_destroy(s);
    for (i = 0; i < sizeof bad / sizeof bad[0]; i++) {
        snprintf(t, sizeof t, "camera: {}\nmaterials: {m: {}}\nobjects: [{sphere_field: %s, material: m}]\n",
                 bad[i][0]);
        assert_int_equal(load_text(t, &s, &err), GLINT_EINVALID);
        if (strstr(err.message, bad[i][1]) == NULL) fprintf(stderr, "%s\n", err.message);
        assert_non_null(strstr(err.message, bad[i][1]));
    }
}

int main(void)
{
    const struct CMUnitTest tests[] = {
        cmocka_unit_test(test_full_file_values),
        cmocka_unit_test(test_defaults_applied),
        cmocka_unit_test(test_documented_defaults),
        cmocka_unit_test(test_block_style_and_late_materials),
        cmocka_unit_test(test_utf8_and_byte_order_mark),
        cmocka_unit_test(test_tiny_and_huge_normals),
        cmocka_unit_test(test_values_at_the_limits),
        cmocka_unit_test(test_one_ulp_past_the_limits),
        cmocka_unit_test(test_number_forms),
        cmocka_unit_test(test_string_matches_file),
        cmocka_unit_test(test_length_bounds_the_text),
        cmocka_unit_test(test_prefixes_and_mutations),
        cmocka_unit_test(test_sphere_field),
        cmocka_unit_test(test_stokes_dispersive),
    };
    return cmocka_run_group_tests(tests, NULL, NULL);
}
