/* Vectors, ray/sphere and ray/plane intersections, spawn offsets. */
#include <setjmp.h>
#include <stdarg.h>
#include <stddef.h>
#include <stdint.h>
#include <stdio.h>
#include <cmocka.h>
#include <float.h>
#include <math.h>

#include "../common/glint_test.h"
#include "geom/offset.h"
#include "geom/plane.h"
#include "geom/sphere.h"
#include "util/vec3.h"

/* Results of a few exact-input double operations: a couple of ulps of 1. */
#define TIGHT 4e-16

static glint_vec3 v3(double x, double y, double z) { return glint_vec3_make(x, y, z); }

static void test_vec3_algebra(void **state)
{
    glint_vec3 a = v3(1, 2, 3), b = v3(-4, 5, 0.5), c;
    (void)state;
    c = glint_vec3_add(a, b);
    glint_assert_near(c.x, -3, 0);
    glint_assert_near(c.z, 3.5, 0);
    c = glint_vec3_sub(a, b);
    glint_assert_near(c.y, -3, 0);
    glint_assert_near(glint_vec3_dot(a, b), -4 + 10 + 1.5, 0);
    c = glint_vec3_cross(v3(1, 0, 0), v3(0, 1, 0)); /* x cross y = z */
    glint_assert_near(c.z, 1, 0);
    c = glint_vec3_cross(a, b); /* orthogonal to both */
    glint_assert_near(glint_vec3_dot(c, a), 0, TIGHT * 100);
    glint_assert_near(glint_vec3_dot(c, b), 0, TIGHT * 100);
    c = glint_vec3_normalize(v3(3, 4, 0));
    glint_assert_near(c.x, 0.6, TIGHT);
    glint_assert_near(glint_vec3_length(c), 1, TIGHT);
    c = glint_vec3_normalize(v3(0, 0, 0)); /* stays zero, no NaN */
    assert_true(glint_vec3_isfinite(c));
    glint_assert_near(glint_vec3_length(c), 0, 0);
    c = glint_vec3_mul(a, b);
    glint_assert_near(c.z, 1.5, 0);
    c = glint_vec3_madd(a, b, 2);
    glint_assert_near(c.x, -7, 0);
    glint_assert_near(glint_vec3_max_abs(b), 5, 0);
    glint_assert_near(glint_vec3_max_component(b), 5, 0);
    assert_false(glint_vec3_isfinite(v3(NAN, 0, 0)));
    assert_false(glint_vec3_isfinite(v3(0, INFINITY, 0)));
}

static void test_sphere_hits_and_misses(void **state)
{
    double t0, t1;
    (void)state;
    /* straight through the centre of a unit sphere at the origin from z = -5 */
    assert_int_equal(glint_sphere_intersect(v3(0, 0, 0), 1, v3(0, 0, -5), v3(0, 0, 1), &t0, &t1), 2);
    glint_assert_near(t0, 4, TIGHT * 4);
    glint_assert_near(t1, 6, TIGHT * 6);
    /* from inside: one root behind, one ahead */
    assert_int_equal(glint_sphere_intersect(v3(0, 0, 0), 2, v3(0, 0, 0), v3(1, 0, 0), &t0, &t1), 2);
    glint_assert_near(t0, -2, TIGHT * 2);
    glint_assert_near(t1, 2, TIGHT * 2);
    /* at impact parameter 0.6: chord half-length 0.8 */
    assert_int_equal(glint_sphere_intersect(v3(0, 0, 0), 1, v3(0, 0.6, -5), v3(0, 0, 1), &t0, &t1), 2);
    glint_assert_near(t0, 4.2, TIGHT * 8);
    glint_assert_near(t1, 5.8, TIGHT * 8);
    /* a miss */
    assert_int_equal(glint_sphere_intersect(v3(0, 0, 0), 1, v3(0, 1.01, -5), v3(0, 0, 1), &t0, &t1), 0);
    /* behind the ray: both roots negative */
    assert_int_equal(glint_sphere_intersect(v3(0, 0, 0), 1, v3(0, 0, 5), v3(0, 0, 1), &t0, &t1), 2);
    assert_true(t0 < 0 && t1 < 0);
    /* reprojection puts a point back on the sphere */
    {
        glint_vec3 p = glint_sphere_reproject(v3(1, 2, 3), 2.5, v3(1, 2, 3 + 2.5000001));
        glint_assert_near(glint_vec3_length(glint_vec3_sub(p, v3(1, 2, 3))), 2.5, TIGHT * 4);
    }
}

static void test_plane(void **state)
{
    double t;
    (void)state;
    assert_true(glint_plane_intersect(v3(0, 1, 0), 0, v3(0, 2, 0), v3(0, -1, 0), &t));
    glint_assert_near(t, 2, 0);
    assert_true(glint_plane_intersect(v3(0, 1, 0), 1, v3(0, 3, -1), glint_vec3_normalize(v3(0, -1, 1)), &t));
    glint_assert_near(t, 2 * sqrt(2.0), TIGHT * 4);
    /* parallel: no hit, never a division by zero */
    assert_false(glint_plane_intersect(v3(0, 1, 0), 0, v3(0, 2, 0), v3(1, 0, 0), &t));
}

static void test_offsets(void **state)
{
    glint_vec3 p = v3(1e6, 0, 0), n = v3(0, 1, 0), q;
    double d;
    (void)state;
    /* fixed: exactly eps along the side vector */
    q = glint_offset_origin(v3(0, 0, 0), n, 1, GLINT_OFFSET_FIXED, 1e-4);
    glint_assert_near(q.y, 1e-4, 0);
    /* scaled: grows with the coordinates, stays far below them */
    d = glint_offset_distance(p, 1, GLINT_OFFSET_SCALED, 0);
    glint_assert_near(d, GLINT_OFFSET_SCALED_ULPS * DBL_EPSILON * 1e6, 0);
    assert_true(d > 8 * DBL_EPSILON * 1e6);
    assert_true(glint_offset_distance(v3(1e-4, 0, 0), 1e-4, GLINT_OFFSET_SCALED, 0) < 1e-15);
    /* never zero, even at the origin of a point-sized scene */
    assert_true(glint_offset_distance(v3(0, 0, 0), 0, GLINT_OFFSET_SCALED, 0) > 0);
}

int main(void)
{
    const struct CMUnitTest tests[] = {
        cmocka_unit_test(test_vec3_algebra),
        cmocka_unit_test(test_sphere_hits_and_misses),
        cmocka_unit_test(test_plane),
        cmocka_unit_test(test_offsets),
    };
    return cmocka_run_group_tests(tests, NULL, NULL);
}
