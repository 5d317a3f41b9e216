/* glint: the four-lane cone block (geom/cone_block.h) against the scalar
 * cone test (geom/cone.h), the hierarchy's cone leaves against the plain loop
 * over shapes, and glint_bvh_occluder's object against its own shape's test.
 *
 * Every ray is tested both ways, and any difference in t (compared bit for
 * bit), object or surface fails:
 *   - one block of four cones against the four scalar tests merged into the
 *     same hit in lane order (nearest and occlusion), and every lane the
 *     block drops has no root in the scalar test;
 *   - glint_bvh_nearest and glint_bvh_occluded over cones, spheres and a
 *     plane (NFF rings' shapes) against the loop over every shape in index
 *     order; glint_bvh_occluder returns -1 exactly when nothing blocks, and
 *     otherwise an object whose own test has a candidate in the interval.
 * Cones: cylinders (r0 = r1), true cones (r0 = 0), frusta, axes along a
 * coordinate and skew, a cone of no height. Rays: random ones, rays aimed at
 * the axis and along it, rays parallel to the side (the linear case), zero
 * and NaN directions. Counters make sure rays reach hits and both cases.
 *
 * Built twice (tests/spd/tests.cmake): with the build's AVX and FMA, and
 * with neither, so the generic vector path is checked as well. */
#include <setjmp.h>
#include <stdarg.h>
#include <stddef.h>
#include <stdint.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

#include <cmocka.h>

#include "geom/bvh.h"
#include "geom/cone.h"
#include "geom/cone_block.h"
#include "geom/shape.h"

#include "../common/test_rng.h"

/* Random rays per case: ~0.5 s in Release, a few under the sanitizers. */
#if defined(__SANITIZE_ADDRESS__)
#define RAYS 20000L
#else
#define RAYS 200000L
#endif

/* Shapes of the hierarchy case: RING_CONES cones and as many spheres. */
#define RING_CONES 96

static double rnd(void)
{
    return glint_test_rnd();
}

static double sym(double s)
{
    return glint_test_sym(s);
}

static glint_vec3 v3(double x, double y, double z)
{
    return glint_vec3_make(x, y, z);
}

static glint_vec3 rnd_dir(void)
{
    return v3(sym(1.0), sym(1.0), sym(1.0));
}

struct counts {
    long hits, misses, linear, dropped;
};

static void assert_same_hit(const struct glint_hit *got, const struct glint_hit *want,
                            const char *what, glint_vec3 o, glint_vec3 d)
{
    if (got->object == want->object && got->surface == want->surface &&
        memcmp(&got->t, &want->t, sizeof got->t) == 0)
        return;
    fail_msg("%s: got object %d t %.17g, want object %d t %.17g (o %.17g %.17g %.17g, "
             "d %.17g %.17g %.17g)",
             what, got->object, got->t, want->object, want->t, o.x, o.y, o.z, d.x, d.y, d.z);
}

/* A cone of kind k (0 cylinder, 1 true cone, 2 frustum, 3 no height) near
 * the origin. */
static struct glint_cone rnd_cone(int k)
{
    struct glint_cone c;
    c.base = v3(sym(1.0), sym(1.0), sym(1.0));
    c.apex = k % 2 ? glint_vec3_add(c.base, v3(0.0, 0.5 + rnd(), 0.0))
                   : glint_vec3_add(c.base, v3(sym(1.0), sym(1.0), sym(1.0)));
    c.r0 = 0.1 + rnd();
    c.r1 = k == 0 ? c.r0 : k == 1 ? 0.0 : 0.1 + rnd();
    if (k == 3) c.apex = c.base;
    return c;
}

/* One block of cones against the four scalar tests. */
static void check_block_ray(const struct glint_cone_block *blk, const struct glint_cone *cones,
                            glint_vec3 o, glint_vec3 d, struct counts *n)
{
    struct glint_hit got, want, any;
    unsigned keep = glint_cone_block_keep(blk, o, d);
    int lane;
    glint_hit_clear(&want);
    for (lane = 0; lane < GLINT_SET_LANES; lane++) {
        struct glint_hit h;
        double t[2];
        glint_hit_clear(&h);
        glint_cone_nearest(&cones[lane], lane, o, d, 0.0, HUGE_VAL, &h);
        glint_hit_merge(&want, &h);
        if (!(keep & (1u << lane))) {
            n->dropped++;
            if (glint_cone_roots(&cones[lane], o, d, t) != 0)
                fail_msg("the block dropped lane %d, whose cone has a root", lane);
        }
    }
    glint_hit_clear(&got);
    (void)glint_cone_block_visit(blk, o, d, 0.0, HUGE_VAL, false, &got);
    assert_same_hit(&got, &want, "cone block nearest", o, d);
    glint_hit_clear(&any);
    if (glint_cone_block_visit(blk, o, d, 0.0, HUGE_VAL, true, &any) != (want.object >= 0))
        fail_msg("cone block occlusion differs from the scalar tests");
    if (want.object >= 0) n->hits++;
    else n->misses++;
}

static void test_block(void **state)
{
    struct glint_cone cones[GLINT_SET_LANES];
    struct glint_cone_block blk;
    struct counts n = {0, 0, 0, 0};
    long i;
    (void)state;
    for (i = 0; i < RAYS; i++) {
        int lane;
        glint_vec3 o = v3(sym(4.0), sym(4.0), sym(4.0)), d = rnd_dir();
        if (i % 64 == 0) {
            glint_cone_block_clear(&blk);
            for (lane = 0; lane < GLINT_SET_LANES; lane++) {
                cones[lane] = rnd_cone((int)(i / 64 + lane) % 4);
                glint_cone_block_put(&blk, lane, &cones[lane], lane);
            }
        }
        switch (i % 5) {
        case 0: d = glint_vec3_sub(cones[i % 4].base, o); break; /* at an axis end */
        case 1: d = glint_vec3_sub(cones[i % 4].apex, cones[i % 4].base); break; /* along it */
        case 2: { /* along the side of a cone (the linear case of a true cone) */
            const struct glint_cone *c = &cones[i % 4];
            glint_vec3 w = glint_vec3_sub(c->apex, c->base);
            glint_vec3 side = glint_vec3_normalize(glint_vec3_cross(w, v3(0.3, 0.2, 0.9)));
            glint_vec3 rim = glint_vec3_madd(c->base, side, c->r0);
            o = glint_vec3_madd(rim, glint_vec3_sub(c->apex, rim), -2.0);
            d = glint_vec3_sub(c->r1 > 0.0 ? glint_vec3_madd(c->apex, side, c->r1) : c->apex,
                               rim);
            n.linear++;
            break;
        }
        default: break;
        }
        if (i % 997 == 0) d = v3(0.0, 0.0, 0.0);
        if (i % 991 == 0) d = v3(NAN, 1.0, 0.0);
        check_block_ray(&blk, cones, o, d, &n);
    }
    printf("cone block: %ld hits, %ld misses, %ld lanes dropped, %ld rays along a side\n",
           n.hits, n.misses, n.dropped, n.linear);
    assert_true(n.hits > RAYS / 10);
    assert_true(n.misses > RAYS / 10);
    assert_true(n.dropped > RAYS);
}

/* Cones and spheres (a ring of NFF rings) on a plane: the hierarchy against
 * the loop over shapes, and the occluder's object against its own test. */
struct ring {
    struct glint_cone cones[RING_CONES];
    struct glint_shape shapes[2 * RING_CONES + 1];
    int count;
};

static void ring_make(struct ring *r)
{
    int k, n = 0;
    for (k = 0; k < RING_CONES; k++) {
        double a0 = 2.0 * GLINT_PI * k / RING_CONES, a1 = 2.0 * GLINT_PI * (k + 1) / RING_CONES;
        double rad = 1.0 + 0.5 * (k % 3);
        r->cones[k].base = v3(rad * cos(a0), 0.3 * (k % 4), rad * sin(a0));
        r->cones[k].apex = v3(rad * cos(a1), 0.3 * ((k + 1) % 4), rad * sin(a1));
        r->cones[k].r0 = 0.05;
        r->cones[k].r1 = k % 5 ? 0.05 : 0.02;
        memset(&r->shapes[n], 0, sizeof r->shapes[n]);
        r->shapes[n].kind = GLINT_SHAPE_CONE;
        r->shapes[n++].cone = &r->cones[k];
        memset(&r->shapes[n], 0, sizeof r->shapes[n]);
        r->shapes[n].kind = GLINT_SHAPE_SPHERE;
        r->shapes[n].sphere.center = r->cones[k].base;
        r->shapes[n++].sphere.radius = 0.05;
    }
    memset(&r->shapes[n], 0, sizeof r->shapes[n]);
    r->shapes[n].kind = GLINT_SHAPE_PLANE;
    r->shapes[n].plane.normal = v3(0.0, 1.0, 0.0);
    r->shapes[n++].plane.offset = -0.5;
    r->count = n;
}

static void check_bvh_ray(const struct glint_bvh *bvh, const struct ring *r, glint_vec3 o,
                          glint_vec3 d, double t_max, struct counts *n)
{
    struct glint_hit got, want, h;
    int k, blocker;
    glint_hit_clear(&want);
    for (k = 0; k < r->count; k++)
        glint_shape_nearest(&r->shapes[k], k, o, d, 1e-9, t_max, &want);
    (void)glint_bvh_nearest(bvh, o, d, 1e-9, t_max, &got);
    assert_same_hit(&got, &want, "hierarchy nearest", o, d);
    if (glint_bvh_occluded(bvh, o, d, 1e-9, t_max) != (want.object >= 0))
        fail_msg("hierarchy occlusion differs from the loop");
    blocker = glint_bvh_occluder(bvh, o, d, 1e-9, t_max);
    if ((blocker >= 0) != (want.object >= 0)) fail_msg("the occluder differs from the loop");
    if (blocker >= 0) {
        assert_true(blocker < r->count);
        glint_hit_clear(&h);
        glint_shape_nearest(&r->shapes[blocker], blocker, o, d, 1e-9, t_max, &h);
        if (h.object != blocker) fail_msg("the occluder %d does not block the ray", blocker);
    }
    if (want.object >= 0) n->hits++;
    else n->misses++;
}

static void test_bvh_ring(void **state)
{
    static struct ring r;
    struct glint_bvh bvh;
    struct glint_error err;
    struct counts n = {0, 0, 0, 0};
    long i;
    (void)state;
    ring_make(&r);
    assert_int_equal(glint_bvh_build(&bvh, r.shapes, sizeof r.shapes[0], r.count, &err), GLINT_OK);
    assert_non_null(bvh.cones);
    assert_int_equal(bvh.other_count, 0);
    for (i = 0; i < RAYS / 4; i++) {
        const struct glint_cone *c = &r.cones[i % RING_CONES];
        glint_vec3 o = v3(sym(3.0), 0.5 + 2.0 * rnd(), sym(3.0));
        glint_vec3 aim = glint_vec3_add(c->base, glint_vec3_scale(glint_vec3_sub(c->apex, c->base),
                                                                  rnd()));
        glint_vec3 d = i % 3 ? glint_vec3_sub(aim, o) : rnd_dir();
        /* shadow-like segments ending before the aim point, and open rays */
        check_bvh_ray(&bvh, &r, o, d, i % 2 ? 0.9 + 0.2 * rnd() : HUGE_VAL, &n);
    }
    printf("hierarchy: %ld hits, %ld misses\n", n.hits, n.misses);
    assert_true(n.hits > RAYS / 40);
    assert_true(n.misses > RAYS / 40);
    glint_bvh_destroy(&bvh);
}

int main(void)
{
    const struct CMUnitTest tests[] = {
        cmocka_unit_test(test_block),
        cmocka_unit_test(test_bvh_ring),
    };
    return cmocka_run_group_tests(tests, NULL, NULL);
}
