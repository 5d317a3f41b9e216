/* glint: the geometry rows of HARD_CASES.md (H9, H9b, H10, H10b, H10c) through the
 * library: the roots of glint_sphere_intersect against the 50-digit values, the
 * tracer's behaviour on the tangent ray, and the self-intersection test of H10c
 * (a secondary ray from a hit on a sphere of radius 1e9 must not hit that sphere
 * again next to where it started). */
#include <math.h>
#include <setjmp.h>
#include <stdarg.h>
#include <stddef.h>
#include <stdint.h>
#include <stdio.h>
#include <string.h>

#include <cmocka.h>

#include "../render/scene_builder.h"
#include "geom/offset.h"
#include "geom/sphere.h"
#include "render/tracer.h"
#include "scene/effects.h"

/* "A robust implementation reproduces them to a few ulps": the stable quadratic
 * rounds four times on the way to a root (|f_perp|, the square root of the
 * factored discriminant, q = -b -+ h, and c / q), and c = (|f| - r)(|f| + r)
 * carries the rounding of |f| once more; 4 ulps covers those with no slack for a
 * formula that cancels (the naive ones are off by 10^7 ulps or more). */
#define GEOM_ULPS 4.0

/* Directions sampled per hit point in the self-intersection test: enough that a
 * re-hit rate of 1e-4 would show up about 20 times. */
#define SELF_HIT_SAMPLES 200000

/* A fixed bias well below the rounding error of a hit point on the H10c sphere
 * (ulp(1e9) = 1.2e-7): it must fail, which shows the test can see a re-hit. */
#define TOO_SMALL_FIXED_BIAS 1e-9

static double ulp_of(double x)
{
    double a = fabs(x);
    return nextafter(a, INFINITY) - a;
}

static void expect_ulps(const char *what, double got, double expected, double ulps)
{
    double err = fabs(got - expected) / ulp_of(expected);
    print_message("%s: got %.20g, expected %.20g (%.3g ulps)\n", what, got, expected, err);
    if (!(err <= ulps)) {
        print_error("%s: got %.17g, expected %.17g (%.3g ulps, tolerance %.3g)\n", what,
                    got, expected, err, ulps);
        fail();
    }
}

static const glint_vec3 ORIGIN = {0.0, 0.0, 0.0};
static const glint_vec3 X_AXIS = {1.0, 0.0, 0.0};
static const glint_vec3 Z_AXIS = {0.0, 0.0, 1.0};

/* H9: tangent ray, discriminant exactly 0: both roots are t = 5 (a hit with
 * cos_i = 0), never two different values or NaN. */
static void h9_tangent(void **state)
{
    double t0 = NAN, t1 = NAN;
    int n;
    (void)state;
    n = glint_sphere_intersect(ORIGIN, 1.0, glint_vec3_make(-5.0, 1.0, 0.0), X_AXIS, &t0, &t1);
    if (n == 0) return; /* a consistent miss is allowed */
    assert_int_equal(n, 2);
    assert_true(isfinite(t0) && isfinite(t1));
    /* sphere.h: "a tangent ray gives t0 == t1" */
    if (!(t0 == t1)) fail_msg("H9: tangent roots differ: %.17g and %.17g", t0, t1);
    expect_ulps("H9 t", t0, 5.0, GEOM_ULPS);
}

/* H9b: one ulp inside the tangent: two roots 1.49e-8 apart (naive b^2 - c = 0). */
static void h9b_near_tangent(void **state)
{
    double t0 = NAN, t1 = NAN;
    (void)state;
    assert_int_equal(glint_sphere_intersect(ORIGIN, 1.0,
                                            glint_vec3_make(-5.0, 1.0 - 0x1p-53, 0.0), X_AXIS,
                                            &t0, &t1),
                     2);
    expect_ulps("H9b t0", t0, 4.9999999850988388062, GEOM_ULPS);
    expect_ulps("H9b t1", t1, 5.0000000149011611938, GEOM_ULPS);
}

/* H10: a unit sphere 1e8 away (naive: both roots 1e8). */
static void h10_small_far_sphere(void **state)
{
    double t0 = NAN, t1 = NAN;
    (void)state;
    assert_int_equal(glint_sphere_intersect(glint_vec3_make(0.0, 0.0, 1e8), 1.0,
                                            glint_vec3_make(0.0, 0.5, 0.0), Z_AXIS, &t0, &t1),
                     2);
    expect_ulps("H10 t0", t0, 99999999.133974596216, GEOM_ULPS);
    expect_ulps("H10 t1", t1, 100000000.86602540378, GEOM_ULPS);
}

/* H10b: the same sphere, the ray 1.2 off its axis: a miss (naive: tangent hit). */
static void h10b_small_far_miss(void **state)
{
    double t0 = NAN, t1 = NAN;
    (void)state;
    assert_int_equal(glint_sphere_intersect(glint_vec3_make(0.0, 0.0, 1e8), 1.0,
                                            glint_vec3_make(0.0, 1.2, 0.0), Z_AXIS, &t0, &t1),
                     0);
}

/* H10c geometry */
static const glint_vec3 H10C_CENTER = {0.0, 0.0, -(1e9 + 1.0)};
static const double H10C_RADIUS = 1e9;

/* H10c: exact t0 = 1.00000000015625. The root is checked against the error bound
 * the offset rule promises: it must be within glint_offset_distance (the scaled
 * offset at this hit) of the exact value, so a ray spawned there starts on the
 * right side of the surface. */
static void h10c_huge_near_sphere(void **state)
{
    const double exact_t0 = 1.00000000015625;
    glint_vec3 o = glint_vec3_make(0.25, 0.5, 0.0), d = glint_vec3_make(0.0, 0.0, -1.0);
    double t0 = NAN, t1 = NAN, bound;
    glint_vec3 p;
    (void)state;
    assert_int_equal(glint_sphere_intersect(H10C_CENTER, H10C_RADIUS, o, d, &t0, &t1), 2);
    p = glint_sphere_reproject(H10C_CENTER, H10C_RADIUS, glint_vec3_madd(o, d, t0));
    bound = glint_offset_distance(p, glint_vec3_max_abs(H10C_CENTER) + H10C_RADIUS,
                                  GLINT_OFFSET_SCALED, 0.0);
    print_message("H10c: t0 = %.17g (exact %.17g, error %.3g), scaled offset %.3g\n", t0,
                  exact_t0, fabs(t0 - exact_t0), bound);
    if (!(fabs(t0 - exact_t0) < bound))
        fail_msg("H10c: t0 = %.17g is %.3g from the exact root, beyond the offset %.3g", t0,
                 fabs(t0 - exact_t0), bound);
    expect_ulps("H10c t1", t1, 2000000000.9999999998, GEOM_ULPS);
}

/* xorshift64: a fixed-seed generator for the sampled directions. */
static uint64_t rng_state;
static double rng_unit(void)
{
    rng_state ^= rng_state << 13;
    rng_state ^= rng_state >> 7;
    rng_state ^= rng_state << 17;
    return (double)(rng_state >> 11) * (1.0 / 9007199254740992.0);
}

/* A unit direction with cosine cz to n, around it at angle phi. */
static glint_vec3 around(glint_vec3 n, double cz, double phi)
{
    glint_vec3 a = fabs(n.x) < 0.9 ? X_AXIS : glint_vec3_make(0.0, 1.0, 0.0);
    glint_vec3 u = glint_vec3_normalize(glint_vec3_cross(n, a));
    glint_vec3 v = glint_vec3_cross(n, u);
    double st = sqrt(fmax(0.0, 1.0 - cz * cz));
    return glint_vec3_normalize(glint_vec3_add(
        glint_vec3_scale(n, cz),
        glint_vec3_add(glint_vec3_scale(u, st * cos(phi)), glint_vec3_scale(v, st * sin(phi)))));
}

/* Hit points on the H10c sphere from rays parallel to its axis over a 2000 x 2000
 * patch, each spawning one outgoing ray (reflected or shadow side: it must find
 * no root t > 0) and one ingoing ray (refracted side: its first root must be the
 * far side of the sphere, t > 1, not the surface it left). Returns the number of
 * wrong hits. */
static long self_hits(enum glint_offset_mode mode, double fixed_eps, long *samples)
{
    long bad = 0;
    int k;
    rng_state = 0x9e3779b97f4a7c15ull;
    *samples = 0;
    for (k = 0; k < SELF_HIT_SAMPLES; k++) {
        glint_vec3 o = glint_vec3_make((rng_unit() - 0.5) * 2000.0, (rng_unit() - 0.5) * 2000.0,
                                       0.0);
        glint_vec3 d = glint_vec3_make(0.0, 0.0, -1.0), p, n, dir, ro;
        double t0, t1, cz, phi, mag = glint_vec3_max_abs(H10C_CENTER) + H10C_RADIUS;
        if (!glint_sphere_intersect(H10C_CENTER, H10C_RADIUS, o, d, &t0, &t1)) continue;
        p = glint_sphere_reproject(H10C_CENTER, H10C_RADIUS, glint_vec3_madd(o, d, t0));
        n = glint_vec3_scale(glint_vec3_sub(p, H10C_CENTER), 1.0 / H10C_RADIUS);
        cz = fmax(rng_unit(), 1e-6); /* down to 1e-6: nearly grazing rays */
        phi = rng_unit() * 2.0 * GLINT_PI;
        dir = around(n, cz, phi);
        (*samples)++;
        ro = glint_offset_origin(p, n, mag, mode, fixed_eps);
        if (glint_sphere_intersect(H10C_CENTER, H10C_RADIUS, ro, dir, &t0, &t1) &&
            (t0 > 0.0 || t1 > 0.0))
            bad++;
        ro = glint_offset_origin(p, glint_vec3_neg(n), mag, mode, fixed_eps);
        if (!glint_sphere_intersect(H10C_CENTER, H10C_RADIUS, ro, glint_vec3_neg(dir), &t0,
                                    &t1) ||
            !((t0 > 0.0 ? t0 : t1) > 1.0))
            bad++;
    }
    return bad;
}

static void h10c_secondary_rays_do_not_rehit(void **state)
{
    long samples = 0, scaled, small_fixed;
    (void)state;
    scaled = self_hits(GLINT_OFFSET_SCALED, 0.0, &samples);
    small_fixed = self_hits(GLINT_OFFSET_FIXED, TOO_SMALL_FIXED_BIAS, &samples);
    print_message("H10c: %ld hit points x 2 secondary rays: scaled offset %ld re-hits, "
                  "fixed bias %g %ld re-hits\n",
                  samples, scaled, TOO_SMALL_FIXED_BIAS, small_fixed);
    assert_true(samples > SELF_HIT_SAMPLES / 2);
    assert_int_equal(scaled, 0);
    /* the check itself works: a bias below the rounding error does re-hit */
    assert_true(small_fixed > 0);
}

/* The on-axis H10c hit, secondary rays exactly along and against the normal
 * and at grazing angles, through the same rule the tracer uses. */
static void h10c_axis_hit_secondary(void **state)
{
    glint_vec3 o = glint_vec3_make(0.25, 0.5, 0.0), d = glint_vec3_make(0.0, 0.0, -1.0);
    double t0, t1, mag = glint_vec3_max_abs(H10C_CENTER) + H10C_RADIUS;
    const double cosines[] = {1.0, 0.5, 1e-3, 1e-6};
    glint_vec3 p, n;
    size_t k;
    (void)state;
    assert_int_equal(glint_sphere_intersect(H10C_CENTER, H10C_RADIUS, o, d, &t0, &t1), 2);
    p = glint_sphere_reproject(H10C_CENTER, H10C_RADIUS, glint_vec3_madd(o, d, t0));
    n = glint_vec3_scale(glint_vec3_sub(p, H10C_CENTER), 1.0 / H10C_RADIUS);
    for (k = 0; k < sizeof cosines / sizeof cosines[0]; k++) {
        glint_vec3 dir = around(n, cosines[k], 1.0);
        glint_vec3 ro = glint_offset_origin(p, n, mag, GLINT_OFFSET_SCALED, 0.0);
        if (glint_sphere_intersect(H10C_CENTER, H10C_RADIUS, ro, dir, &t0, &t1))
            if (t0 > 0.0 || t1 > 0.0)
                fail_msg("H10c: outgoing ray at cos %g re-hits at t = %.17g, %.17g",
                         cosines[k], t0, t1);
        ro = glint_offset_origin(p, glint_vec3_neg(n), mag, GLINT_OFFSET_SCALED, 0.0);
        assert_int_equal(glint_sphere_intersect(H10C_CENTER, H10C_RADIUS, ro,
                                                glint_vec3_neg(dir), &t0, &t1),
                         2);
        if (!((t0 > 0.0 ? t0 : t1) > 1.0))
            fail_msg("H10c: ingoing ray at cos %g re-hits its own surface at t = %.17g",
                     cosines[k], t0 > 0.0 ? t0 : t1);
    }
}

/* H9 through the tracer: the tangent ray on a mirror, a glass and a diffuse
 * sphere. The hit (if any) has cos_i = 0 exactly, and nothing non-finite appears
 * anywhere in the recorded tree. */
static void h9_tangent_through_tracer(void **state)
{
    const char *names[] = {"mirror", "glass", "diffuse"};
    int k;
    (void)state;
    for (k = 0; k < 3; k++) {
        struct glint_scene *s = tsb_new(1, 1, 1);
        int m = tsb_material(s, names[k]);
        struct glint_tracer tr;
        struct glint_trace_ctx ctx;
        struct glint_raytree_node nodes[64];
        struct glint_raytree tree;
        struct glint_medium_stack air;
        struct glint_error err;
        glint_vec3 c;
        int i;
        if (k == 0) s->materials[m].reflect = 1.0;
        if (k == 1) {
            s->materials[m].refract = 1.0;
            s->materials[m].ior = 1.5;
            s->materials[m].fresnel = GLINT_FRESNEL_EXACT;
        }
        tsb_sphere(s, ORIGIN, 1.0, m);
        tsb_light(s, glint_vec3_make(0.0, 10.0, -10.0), glint_vec3_make(1.0, 1.0, 1.0));
        s->camera.position = glint_vec3_make(-5.0, 1.0, 0.0);
        s->camera.look_at = glint_vec3_make(0.0, 1.0, 0.0);
        s->settings.width = s->settings.height = 1;
        assert_int_equal(glint_tracer_init(&tr, s, &s->settings, GLINT_EFFECT_ALL, GLINT_TRACER_ACCEL_AUTO, &err),
                         GLINT_OK);
        memset(&ctx, 0, sizeof ctx);
        tree.nodes = nodes;
        tree.capacity = 64;
        tree.count = 0;
        tree.truncated = 0;
        ctx.tree = &tree;
        air.count = 0;
        c = glint_tracer_trace_ray(&tr, &ctx, s->camera.position, X_AXIS, &air);
        assert_true(glint_vec3_isfinite(c));
        assert_int_equal(ctx.stats.nonfinite, 0);
        assert_true(tree.count >= 1);
        if (nodes[0].hit) {
            print_message("H9 %s: hit at t = %.17g, cos_i = %.17g, %d nodes\n", names[k],
                          nodes[0].t, nodes[0].cos_theta_i, tree.count);
            if (!(nodes[0].cos_theta_i == 0.0))
                fail_msg("H9 %s: cos_i = %.17g at the tangent point, expected 0", names[k],
                         nodes[0].cos_theta_i);
        }
        for (i = 0; i < tree.count; i++) {
            const struct glint_raytree_node *nd = &nodes[i];
            /* a secondary ray from the tangent point leaves the sphere: a child that
             * hits it again started on the wrong side of the surface */
            if (nd->parent >= 0 && nd->hit)
                fail_msg("H9 %s: node %d (%s, depth %d) re-hits the sphere at t = %.17g",
                         names[k], nd->id, nd->kind == GLINT_RAY_REFRACTED ? "refracted"
                                                                          : "reflected",
                         nd->depth, nd->t);
            assert_true(glint_vec3_isfinite(nd->color));
            assert_true(glint_vec3_isfinite(nd->origin) && glint_vec3_isfinite(nd->dir));
            if (nd->hit)
                assert_true(isfinite(nd->t) && glint_vec3_isfinite(nd->point) &&
                            isfinite(nd->cos_theta_i) && isfinite(nd->cos_theta_t) &&
                            isfinite(nd->fresnel_r));
        }
        glint_tracer_destroy(&tr);
        glint_scene_destroy(s);
    }
}

int main(void)
{
    const struct CMUnitTest tests[] = {
        cmocka_unit_test(h9_tangent),
        cmocka_unit_test(h9b_near_tangent),
        cmocka_unit_test(h10_small_far_sphere),
        cmocka_unit_test(h10b_small_far_miss),
        cmocka_unit_test(h10c_huge_near_sphere),
        cmocka_unit_test(h10c_secondary_rays_do_not_rehit),
        cmocka_unit_test(h10c_axis_hit_secondary),
        cmocka_unit_test(h9_tangent_through_tracer),
    };
    return cmocka_run_group_tests(tests, NULL, NULL);
}
