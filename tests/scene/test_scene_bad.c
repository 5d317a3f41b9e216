/* Bad-input tests of the scene loader: every file in scenes/bad/ is listed here
 * with the status, line, column and message fragment it must produce, loaded
 * both from the file and from memory. A file in scenes/bad/ that is not listed
 * fails the test, so no bad file goes unchecked. */
#include <setjmp.h>
#include <stdarg.h>
#include <stddef.h>
#include <stdint.h>
#include <cmocka.h>

#include <dirent.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

#include "scene/scene.h"
#include "util/fileio.h"

struct bad_case {
    const char *file; /* under scenes/bad/ */
    glint_status status;
    int line, col;    /* col 0: not checked */
    const char *fragment;
};

static const struct bad_case cases[] = {
    /* YAML itself */
    {"malformed_yaml.yaml", GLINT_EINVALID, 4, 5, "malformed YAML: did not find expected ','"},
    {"tab_indent.yaml", GLINT_EINVALID, 5, 1, "malformed YAML: found character that cannot start"},
    {"utf16.yaml", GLINT_EINVALID, 1, 1, "the scene file is UTF-16; save it as UTF-8"},
    {"invalid_utf8.yaml", GLINT_EINVALID, 4, 58, "malformed YAML: invalid leading UTF-8 octet"},
    /* columns count characters: three 3-byte characters on line 2 and two
     * 2-byte ones before the value on line 3 */
    {"utf8_column.yaml", GLINT_EINVALID, 3, 38, "ior must be > 0, got -1."},
    {"empty.yaml", GLINT_EINVALID, 1, 1, "the scene file is empty"},
    {"comments_only.yaml", GLINT_EINVALID, 1, 1, "the scene file is empty"},
    {"top_level_list.yaml", GLINT_EINVALID, 1, 1, "the top level must be a mapping"},
    {"two_documents.yaml", GLINT_EINVALID, 6, 1, "holds one YAML document"},
    {"alias.yaml", GLINT_EINVALID, 5, 16, "aliases (*name) are not supported"},
    {"duplicate_key.yaml", GLINT_EINVALID, 5, 45, "duplicate key 'radius' (first given at line 5)"},
    {"duplicate_material.yaml", GLINT_EINVALID, 4, 3, "duplicate key 'red' (first given at line 3)"},
    /* keys */
    {"unknown_key_top.yaml", GLINT_EINVALID, 4, 1,
     "unknown key 'backgrund' in the top-level mapping (expected image, render, camera, "
     "background, ambient_ior, lights, materials, objects)"},
    {"unknown_key_material.yaml", GLINT_EINVALID, 3, 30,
     "unknown key 'shinyness' in material 'red' (expected ka, kd, ks, shininess,"},
    {"unknown_key_object.yaml", GLINT_EINVALID, 5, 34,
     "unknown key 'radus' in sphere (expected center, radius)"},
    {"unknown_key_object_level.yaml", GLINT_EINVALID, 7, 5,
     "unknown key 'colour' in objects[0] (expected sphere, plane, hollow_sphere, box, "
     "cylinder, triangle, cone, sphere_field, intersection, difference, union, transform, material, fill)"},
    {"missing_camera.yaml", GLINT_EINVALID, 1, 1, "missing required key 'camera'"},
    {"missing_objects.yaml", GLINT_EINVALID, 1, 1, "missing required key 'objects'"},
    {"missing_radius.yaml", GLINT_EINVALID, 5, 14,
     "missing required key 'radius' in sphere (required: center, radius)"},
    /* types */
    {"radius_string.yaml", GLINT_EINVALID, 5, 42, "radius must be a number, got 'big'"},
    {"colour_scalar.yaml", GLINT_EINVALID, 3, 13, "kd must be a list of 3 numbers, got 0.8"},
    {"colour_two_numbers.yaml", GLINT_EINVALID, 3, 13,
     "kd must be a list of exactly 3 numbers, got 2"},
    {"depth_fraction.yaml", GLINT_EINVALID, 1, 21, "max_depth must be an integer, got 2.5"},
    {"unknown_fresnel.yaml", GLINT_EINVALID, 3, 42,
     "fresnel must be one of none, constant, schlick, schlick2, exact, got 'fancy'"},
    {"shadows_mode.yaml", GLINT_EINVALID, 1, 19, "shadows must be one of filtered, opaque"},
    /* numbers */
    {"nan.yaml", GLINT_EINVALID, 5, 27, "center[1] must be a finite number, got '.nan'"},
    {"nan_plain.yaml", GLINT_EINVALID, 5, 42, "radius must be a finite number, got nan"},
    {"inf.yaml", GLINT_EINVALID, 5, 42, "radius must be a finite number, got '.inf'"},
    {"overflow.yaml", GLINT_EINVALID, 5, 42, "radius must be a finite number, got 1e999"},
    {"radius_negative.yaml", GLINT_EINVALID, 5, 42, "radius must be > 0, got -1."},
    {"radius_zero.yaml", GLINT_EINVALID, 7, 15, "radius must be > 0, got 0."},
    {"ior_zero.yaml", GLINT_EINVALID, 3, 28, "ior must be > 0, got 0."},
    {"ior_negative.yaml", GLINT_EINVALID, 5, 10, "ior must be > 0, got -1.5."},
    {"reflect_refract_sum.yaml", GLINT_EINVALID, 3, 34, "reflect + refract must be <= 1"},
    {"thickness_ge_radius.yaml", GLINT_EINVALID, 5, 63,
     "thickness must be > 0 and < radius (1), got 1."},
    {"radius_in_block_material.yaml", GLINT_EINVALID, 8, 13, "size must be > 0, got -2."},
    {"negative_colour.yaml", GLINT_EINVALID, 5, 39, "color[1] must be >= 0, got -1."},
    /* a number is a whole plain scalar: strtod alone reads '1 2' as 1 */
    {"number_trailing_text.yaml", GLINT_EINVALID, 5, 42, "radius must be a number, got '1 2'."},
    {"number_hex_float.yaml", GLINT_EINVALID, 5, 42, "radius must be a number, got 0x1p0."},
    {"number_unit_suffix.yaml", GLINT_EINVALID, 1, 16, "width must be an integer, got '640px'."},
    {"vector_trailing_text.yaml", GLINT_EINVALID, 5, 27, "center[1] must be a number, got '1x'."},
    {"colour_trailing_text.yaml", GLINT_EINVALID, 2, 47, "color[2] must be a number, got '1 1'."},
    {"number_quoted.yaml", GLINT_EINVALID, 3, 28, "ior must be a number, got the quoted text '1.5' (write numbers without quotes)."},
    {"integer_quoted.yaml", GLINT_EINVALID, 1, 15, "spp must be an integer, got the quoted text '4' (write numbers without quotes)."},
    {"number_underscore.yaml", GLINT_EINVALID, 3, 41, "shininess must be a number, got '1_000'."},
    /* magnitude limits (COORD_MAX, COLOUR_MAX, ABSORPTION_MAX, SHININESS_MAX,
     * IOR_MIN/IOR_MAX in scene/load.c) */
    {"ior_huge.yaml", GLINT_EINVALID, 3, 28, "ior must be between 1e-6 and 1e6, got 1e200."},
    {"ior_tiny.yaml", GLINT_EINVALID, 3, 28, "ior must be between 1e-6 and 1e6, got 1e-200."},
    /* dispersive indices (docs/dispersion.md) */
    {"ior_unknown_glass.yaml", GLINT_EINVALID, 3, 28, "ior 'BK8' is not a catalogue glass: ior must be a number, a catalogue glass (BK7, F2, fused_silica, water)"},
    {"ior_cauchy_long.yaml", GLINT_EINVALID, 3, 37, "cauchy must be a list of 1 to 3 numbers, got a list."},
    {"ior_cauchy_string.yaml", GLINT_EINVALID, 3, 43, "cauchy must be a number, got 'x'."},
    {"ior_sellmeier_mismatch.yaml", GLINT_EINVALID, 3, 67, "sellmeier c must have as many terms as b (3), got 2."},
    {"ior_sellmeier_pole.yaml", GLINT_EINVALID, 3, 28, "ior gives n = nan at 380 nm; a dispersive index must be finite and between 1e-6 and 1e6"},
    {"ior_sellmeier_keys.yaml", GLINT_EINVALID, 3, 40, "sellmeier must be a mapping {b: [B1, ...], c: [C1, ...]}"},
    {"ior_model_unknown.yaml", GLINT_EINVALID, 3, 29, "unknown index model 'abbe'"},
    {"ior_model_list.yaml", GLINT_EINVALID, 3, 28, "{sellmeier: {b: [B1, ...], c: [C1, ...]}}, got a list."},
    {"ior_cauchy_negative.yaml", GLINT_EINVALID, 3, 28, "ior gives n = -0.97229916897506929 at 380 nm"},
    {"wavelengths_zero.yaml", GLINT_EINVALID, 1, 23, "wavelengths must be between 1 and 256, got 0."},
    {"wavelengths_huge.yaml", GLINT_EINVALID, 1, 23, "wavelengths must be between 1 and 256, got 257."},
    {"dispersion_mode.yaml", GLINT_EINVALID, 1, 22, "dispersion must be one of spectral, rgb, got 'yes'."},
    {"stokes_dispersive.yaml", GLINT_EINVALID, 1, 24, "render.polarization: stokes cannot render a dispersive ior spectrally"},
    {"ambient_ior_huge.yaml", GLINT_EINVALID, 2, 14, "ambient_ior must be between 1e-6 and 1e6, got 1.1e6."},
    {"light_colour_huge.yaml", GLINT_EINVALID, 2, 41, "color[0] must be at most 1e30 (glint's colour limit), got 1e300."},
    {"background_huge.yaml", GLINT_EINVALID, 2, 20, "background[2] must be at most 1e30 (glint's colour limit), got 2e30."},
    {"checker_colour_huge.yaml", GLINT_EINVALID, 3, 42, "b[1] must be at most 1e30 (glint's colour limit), got 1e31."},
    {"absorption_huge.yaml", GLINT_EINVALID, 3, 44, "absorption[0] must be at most 1e30 per scene unit, got 1e31."},
    {"shininess_huge.yaml", GLINT_EINVALID, 3, 56, "shininess must be at most 1e6, got 1e7."},
    {"light_position_huge.yaml", GLINT_EINVALID, 2, 25, "position[1] must be between -1e15 and 1e15 (glint's coordinate limit), got 1e300."},
    {"camera_position_huge.yaml", GLINT_EINVALID, 1, 27, "position[2] must be between -1e15 and 1e15 (glint's coordinate limit), got -2e15."},
    {"center_huge.yaml", GLINT_EINVALID, 5, 31, "center[0] must be between -1e15 and 1e15 (glint's coordinate limit), got -1.5e15."},
    {"radius_huge.yaml", GLINT_EINVALID, 5, 42, "radius must be at most 1e15 (glint's coordinate limit), got 1e300."},
    {"plane_offset_huge.yaml", GLINT_EINVALID, 5, 41, "offset must be between -1e15 and 1e15 (glint's coordinate limit), got -1e16."},
    {"checker_size_huge.yaml", GLINT_EINVALID, 3, 55, "size must be at most 1e15 (glint's coordinate limit), got 1e16."},
    {"plane_zero_normal.yaml", GLINT_EINVALID, 5, 22, "plane normal must be nonzero"},
    {"fov_180.yaml", GLINT_EINVALID, 1, 61, "fov_deg (full horizontal field of view) must be > 0 and < 180, got 180."},
    {"camera_same_point.yaml", GLINT_EINVALID, 1, 40, "camera look_at must differ from position"},
    {"camera_up_parallel.yaml", GLINT_EINVALID, 1, 40, "camera up must not be zero or parallel"},
    {"threshold_range.yaml", GLINT_EINVALID, 1, 21, "threshold must be in [0, 1], got 1.5."},
    {"spp_zero.yaml", GLINT_EINVALID, 1, 15, "spp must be between 1 and 4096, got 0."},
    {"depth_negative.yaml", GLINT_EINVALID, 1, 21, "max_depth must be between 0 and 64, got -1."},
    {"image_zero.yaml", GLINT_EINVALID, 1, 16, "width must be between 1 and 100000000, got 0."},
    {"image_huge.yaml", GLINT_EINVALID, 1, 8,
     "image of 100000 x 100000 = 10000000000 pixels is too large (at most 100000000 pixels)"},
    {"image_overflow.yaml", GLINT_EINVALID, 1, 16,
     "width must be between 1 and 100000000, got 3000000000."},
    /* objects and references */
    {"empty_objects.yaml", GLINT_EINVALID, 4, 10, "objects is empty; a scene needs at least one object"},
    {"two_shapes.yaml", GLINT_EINVALID, 5, 46, "objects[0] has two shapes (sphere and plane); give exactly one of sphere, plane, "
     "hollow_sphere, box, cylinder, triangle, cone, sphere_field, intersection, difference, union."},
    {"no_shape.yaml", GLINT_EINVALID, 5, 5, "objects[0] has no shape; give exactly one of sphere, plane, hollow_sphere, box, cylinder, triangle, cone, sphere_field, intersection, difference, union."},
    {"unknown_material.yaml", GLINT_EINVALID, 5, 56, "unknown material 'blue' (defined: red)"},
    {"unknown_fill.yaml", GLINT_EINVALID, 5, 92, "unknown fill material 'water' (defined: glass)"},
    {"fill_on_sphere.yaml", GLINT_EINVALID, 5, 69, "fill is only allowed on hollow_sphere objects"},
    /* boxes, cylinders and their transforms */
    {"box_flat.yaml", GLINT_EINVALID, 5, 35,
     "box max must be greater than min on every axis, got max[1] = 0 and min[1] = 0 (y)"},
    {"box_min_gt_max.yaml", GLINT_EINVALID, 5, 34,
     "box max must be greater than min on every axis, got max[0] = -1 and min[0] = 1 (x)"},
    {"cylinder_radius_zero.yaml", GLINT_EINVALID, 5, 59, "radius must be > 0, got 0."},
    {"cylinder_radius_negative.yaml", GLINT_EINVALID, 5, 59, "radius must be > 0, got -0.5."},
    {"cylinder_radius_inf.yaml", GLINT_EINVALID, 5, 59, "radius must be a finite number, got '.inf'."},
    {"cylinder_base_is_apex.yaml", GLINT_EINVALID, 5, 40, "cylinder apex must differ from base"},
    {"transform_singular.yaml", GLINT_EINVALID, 8, 18,
     "transform is singular or nearly so (determinant 0)"},
    {"transform_near_singular.yaml", GLINT_EINVALID, 8, 18,
     "transform is singular or nearly so (determinant 9.99"},
    {"transform_unknown_step.yaml", GLINT_EINVALID, 9, 44,
     "unknown key 'shear' in transform[1] (expected translate, rotate, scale)."},
    {"transform_two_steps.yaml", GLINT_EINVALID, 5, 58,
     "transform[0] must be a mapping with exactly one step (translate, rotate or scale)"},
    {"transform_not_list.yaml", GLINT_EINVALID, 5, 57, "transform must be a list of steps"},
    {"transform_rotate_nan.yaml", GLINT_EINVALID, 5, 71, "rotate[1] must be a finite number, got '.nan'."},
    /* CSG: at the list, the member, or the op's key for the whole node */
    {"csg_empty.yaml", GLINT_EINVALID, 5, 20, "intersection has no members; give at least two"},
    {"csg_one_member.yaml", GLINT_EINVALID, 6, 7, "intersection has only one member"},
    {"csg_not_list.yaml", GLINT_EINVALID, 5, 20,
     "intersection must be a list of member shapes, got a mapping."},
    {"csg_member_material.yaml", GLINT_EINVALID, 7, 50,
     "intersection[1] has a material of its own"},
    {"csg_open_member.yaml", GLINT_EINVALID, 7, 10,
     "union[1] is a hollow_sphere, which is not a CSG member"},
    {"csg_union_plane.yaml", GLINT_EINVALID, 7, 10,
     "union[1] is a plane, an unbounded half-space"},
    {"csg_unbounded.yaml", GLINT_EINVALID, 5, 5,
     "this intersection is unbounded: it holds only plane half-spaces"},
    {"csg_difference_unbounded.yaml", GLINT_EINVALID, 5, 5,
     "this difference is unbounded: its first member is a half-space"},
    {"csg_transform_on_sphere.yaml", GLINT_EINVALID, 5, 57,
     "transform beside the shape is for CSG objects"},
    {"csg_too_deep.yaml", GLINT_EINVALID, 13, 21, "CSG nodes are nested more than 4 deep"},
    {"csg_too_many_members.yaml", GLINT_EINVALID, 6, 7,
     "union has 9 members, more than the 8 of one CSG node"},
    {"csg_too_many_shapes.yaml", GLINT_EINVALID, 5, 5,
     "this CSG object has 18 shapes in all, more than the 16"},
};

/* Files that are not scene text: checked through glint_scene_load only. */
static const struct bad_case io_cases[] = {
    {"does_not_exist.yaml", GLINT_EIO, 1, 1, "No such file or directory"},
    {"", GLINT_EIO, 1, 1, "is a directory"}, /* scenes/bad/ itself */
};

static void bad_path(char *buf, size_t size, const char *file)
{
    snprintf(buf, size, "%s/scenes/bad/%s", GLINT_SOURCE_ROOT, file);
}

/* The message starts with "name:line:col: " (col unchecked when 0) and holds
 * the fragment. */
static void check_message(const struct bad_case *c, const char *name, const char *msg)
{
    char prefix[4200];
    if (c->col > 0)
        snprintf(prefix, sizeof prefix, "%s:%d:%d: ", name, c->line, c->col);
    else
        snprintf(prefix, sizeof prefix, "%s:%d:", name, c->line);
    if (strncmp(msg, prefix, strlen(prefix)) != 0 || strstr(msg, c->fragment) == NULL) {
        fprintf(stderr, "%s\n  expected prefix: %s\n  expected fragment: %s\n  got: %s\n",
                c->file, prefix, c->fragment, msg);
        fail();
    }
}

static void test_bad_files(void **state)
{
    size_t i;
    (void)state;
    for (i = 0; i < sizeof cases / sizeof cases[0]; i++) {
        const struct bad_case *c = &cases[i];
        char path[4096], *text;
        size_t len;
        struct glint_scene *s = (struct glint_scene *)&s; /* must be reset to NULL */
        struct glint_error err;
        glint_status st;
        bad_path(path, sizeof path, c->file);

        st = glint_scene_load(path, &s, &err);
        assert_int_equal(st, c->status);
        assert_int_equal(err.status, c->status);
        assert_null(s);
        check_message(c, path, err.message);

        /* the same text from memory gives the same message under its name */
        assert_int_equal(glint_fileio_read_all(path, &text, &len, &err), GLINT_OK);
        s = (struct glint_scene *)&s;
        st = glint_scene_load_string(text, len, c->file, &s, &err);
        assert_int_equal(st, c->status);
        assert_null(s);
        check_message(c, c->file, err.message);
        free(text);
    }
}

static void test_io_errors(void **state)
{
    size_t i;
    (void)state;
    for (i = 0; i < sizeof io_cases / sizeof io_cases[0]; i++) {
        char path[4096];
        struct glint_scene *s = NULL;
        struct glint_error err;
        bad_path(path, sizeof path, io_cases[i].file);
        assert_int_equal(glint_scene_load(path, &s, &err), io_cases[i].status);
        assert_null(s);
        check_message(&io_cases[i], path, err.message);
    }
}

/* Every *.yaml in scenes/bad/ is a listed case; at least 20 are. */
static void test_every_bad_file_is_listed(void **state)
{
    char dir[4096];
    DIR *d;
    struct dirent *e;
    int files = 0;
    (void)state;
    bad_path(dir, sizeof dir, "");
    d = opendir(dir);
    assert_non_null(d);
    while ((e = readdir(d)) != NULL) {
        size_t i, n = strlen(e->d_name);
        int listed = 0;
        if (n < 5 || strcmp(e->d_name + n - 5, ".yaml") != 0) continue;
        for (i = 0; i < sizeof cases / sizeof cases[0]; i++)
            if (strcmp(cases[i].file, e->d_name) == 0) listed = 1;
        if (!listed) fprintf(stderr, "scenes/bad/%s has no expected message\n", e->d_name);
        assert_true(listed);
        files++;
    }
    closedir(d);
    assert_int_equal(files, (int)(sizeof cases / sizeof cases[0]));
    assert_true(files >= 20);
}

int main(void)
{
    const struct CMUnitTest tests[] = {
        cmocka_unit_test(test_bad_files),
        cmocka_unit_test(test_io_errors),
        cmocka_unit_test(test_every_bad_file_is_listed),
    };
    return cmocka_run_group_tests(tests, NULL, NULL);
}
