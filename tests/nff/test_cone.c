/* glint: the open cone of NFF's `c` (geom/cone.h): hits on the side of a
 * cone and of a cylinder at their closed-form distances, misses through the
 * open ends and beyond the ends, the outward normal, bounds that hold the
 * rims, and a region that is always outside. */
#include <setjmp.h>
#include <stdarg.h>
#include <stddef.h>
#include <stdint.h>
#include <stdio.h>

#include <cmocka.h>

#include "../common/glint_test.h"
#include "geom/shape.h"

/* the roots round a few times (a quadratic with products of differences):
 * far below this for coordinates of order 1 */
#define CONE_TOL 1e-14

static glint_vec3 v3(double x, double y, double z)
{
    return glint_vec3_make(x, y, z);
}

static struct glint_shape cone_shape(const struct glint_cone *c)
{
    struct glint_shape s;
    s.kind = GLINT_SHAPE_CONE;
    s.cone = c;
    return s;
}

static void cone_hits(void **state)
{
    /* radius 1 at z = 0 to radius 0 at z = 2: at height z the radius is 1 - z/2 */
    struct glint_cone c = {{0, 0, 0}, {0, 0, 2}, 1.0, 0.0};
    struct glint_shape s = cone_shape(&c);
    struct glint_span sp[GLINT_SPANS_MAX];
    struct glint_surface_point pt;
    struct glint_bounds b;
    struct glint_hit h;
    int n;
    (void)state;
    /* along x at height 1 the side is at |x| = 0.5 */
    n = glint_shape_spans(&s, v3(-5, 0, 1), v3(1, 0, 0), sp);
    assert_int_equal(n, 2);
    glint_assert_near(sp[0].t_in, 4.5, CONE_TOL);
    glint_assert_near(sp[1].t_in, 5.5, CONE_TOL);
    /* the normal at (-0.5, 0, 1): (-1, 0, 0.5) normalised, away from the axis */
    glint_shape_surface(&s, 0, v3(-5, 0, 1), v3(1, 0, 0), 4.5, &pt);
    glint_assert_near(pt.normal.x, -1.0 / sqrt(1.25), CONE_TOL);
    glint_assert_near(pt.normal.z, 0.5 / sqrt(1.25), CONE_TOL);
    /* down the axis: it touches the side only at the apex (a double root),
     * and leaves through the open base */
    assert_int_equal(glint_shape_spans(&s, v3(0, 0, 5), v3(0, 0, -1), sp), 2);
    glint_assert_near(sp[0].t_in, 3.0, CONE_TOL);
    glint_assert_near(sp[1].t_in, 3.0, CONE_TOL);
    /* beyond the apex the mirrored nappe is not part of it */
    assert_int_equal(glint_shape_spans(&s, v3(-5, 0, 3), v3(1, 0, 0), sp), 0);
    /* below the base */
    assert_int_equal(glint_shape_spans(&s, v3(-5, 0, -0.1), v3(1, 0, 0), sp), 0);
    /* from inside, the far wall only */
    glint_hit_clear(&h);
    glint_shape_nearest(&s, 3, v3(0, 0, 1), v3(1, 0, 0), 0.0, INFINITY, &h);
    assert_int_equal(h.object, 3);
    glint_assert_near(h.t, 0.5, CONE_TOL);
    assert_true(glint_shape_bounds(&s, &b));
    glint_assert_near(b.lo.x, -1.0, 0.0);
    glint_assert_near(b.hi.z, 2.0, 0.0);
    assert_int_equal(glint_shape_region_at(&s, v3(0, 0, 1)), GLINT_REGION_OUTSIDE);
    assert_int_equal(glint_shape_region_beyond(&s, 0, true), GLINT_REGION_OUTSIDE);
}

static void cylinder_hits(void **state)
{
    /* an open cylinder of radius 2 along y, with a ray parallel to its side */
    struct glint_cone c = {{0, -1, 0}, {0, 3, 0}, 2.0, 2.0};
    struct glint_shape s = cone_shape(&c);
    struct glint_span sp[GLINT_SPANS_MAX];
    (void)state;
    assert_int_equal(glint_shape_spans(&s, v3(0, 1, -10), v3(0, 0, 1), sp), 2);
    glint_assert_near(sp[0].t_in, 8.0, CONE_TOL);
    glint_assert_near(sp[1].t_in, 12.0, CONE_TOL);
    assert_int_equal(glint_shape_spans(&s, v3(1, -5, 0), v3(0, 1, 0), sp), 0);
    assert_int_equal(glint_shape_spans(&s, v3(0, 1, -10), v3(NAN, 0, 1), sp), 0);
}

int main(void)
{
    const struct CMUnitTest tests[] = {
        cmocka_unit_test(cone_hits),
        cmocka_unit_test(cylinder_hits),
    };
    return cmocka_run_group_tests(tests, NULL, NULL);
}
