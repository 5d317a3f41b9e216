/* The extent of a stretched cylinder (geom/shape.h glint_shape_extent: the radius
 * of a ball about its centre holding it, which orders nested media) is the exact
 * distance to its farthest rim point, not only a bound: a cylinder of radius 1
 * from z = -1 to z = 1 scaled by 2 along x reaches the rim points (+-2, 0, +-1),
 * at sqrt(5). The rim's ellipse has unequal axes here, so the semi-major axis
 * (the larger eigenvalue of its Gram matrix) decides the answer; for a round rim
 * any estimate of it that is right for equal axes would pass. */
#include <setjmp.h>
#include <stdarg.h>
#include <stddef.h>
#include <stdint.h>
#include <string.h>
#include <cmocka.h>
#include <math.h>

#include "geom/cylinder.h"
#include "geom/shape.h"
#include "geom/transform.h"
#include "../common/glint_test.h"

/* sqrt(5) through a few dot products and one sqrt of exact small integers:
 * 4 ulps of it is room for their rounding and nothing else. */
#define EXTENT_TOL (4.0 * 2.2204460492503131e-16 * 2.2360679774997898)

static void test_stretched_cylinder_extent(void **state)
{
    struct glint_cylinder c;
    struct glint_shape s;
    (void)state;
    memset(&s, 0, sizeof s);
    c.base = glint_vec3_make(0, 0, -1);
    c.apex = glint_vec3_make(0, 0, 1);
    c.radius = 1.0;
    glint_transform_identity(&c.xf);
    s.kind = GLINT_SHAPE_CYLINDER;
    s.cylinder = &c;
    glint_assert_near(glint_shape_extent(&s), sqrt(2.0), EXTENT_TOL); /* round: (1, 0, 1) */
    glint_transform_scale(&c.xf, glint_vec3_make(2, 1, 1));
    glint_assert_near(glint_shape_extent(&s), sqrt(5.0), EXTENT_TOL);
}

int main(void)
{
    const struct CMUnitTest tests[] = {
        cmocka_unit_test(test_stretched_cylinder_extent),
    };
    return cmocka_run_group_tests(tests, NULL, NULL);
}
