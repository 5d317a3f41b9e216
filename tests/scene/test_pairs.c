/* Candidate pairs (scene/pairs.h): on random scenes of spheres and planes, the
 * sweep visits exactly the pairs of selected objects whose boxes meet (every plane
 * with every selected object), each once, as an all-pairs loop finds them. */
#include <setjmp.h>
#include <stdarg.h>
#include <stddef.h>
#include <stdint.h>
#include <cmocka.h>

#include <stdlib.h>
#include <string.h>

#include "scene/pairs.h"

#define OBJECTS 300
#define SCENES 20

struct seen {
    unsigned char *hit; /* OBJECTS x OBJECTS */
    int visits;
};

static int select_odd_materials(const struct glint_scene *s, int k, void *ctx)
{
    (void)ctx;
    return s->objects[k].material % 2 == 1;
}

static int record(const struct glint_scene *s, int a, int b, void *ctx)
{
    struct seen *v = ctx;
    (void)s;
    assert_true(a < b);
    assert_int_equal(v->hit[a * OBJECTS + b], 0); /* once */
    v->hit[a * OBJECTS + b] = 1;
    v->visits++;
    return 0;
}

static int meet(const struct glint_object *a, const struct glint_object *b)
{
    const double ca[3] = {a->shape.sphere.center.x, a->shape.sphere.center.y, a->shape.sphere.center.z};
    const double cb[3] = {b->shape.sphere.center.x, b->shape.sphere.center.y, b->shape.sphere.center.z};
    int i;
    if (a->shape.kind == GLINT_SHAPE_PLANE || b->shape.kind == GLINT_SHAPE_PLANE) return 1;
    for (i = 0; i < 3; i++)
        if (ca[i] + a->shape.sphere.radius < cb[i] - b->shape.sphere.radius || cb[i] + b->shape.sphere.radius < ca[i] - a->shape.sphere.radius)
            return 0;
    return 1;
}

static void test_sweep_matches_all_pairs(void **state)
{
    struct glint_object objects[OBJECTS];
    struct glint_scene s;
    struct seen v;
    struct glint_error err;
    const struct glint_pairs_visitor visitor = {select_odd_materials, record, &v};
    int scene, a, b, expected;
    unsigned seed = 12345;
    (void)state;
    v.hit = calloc(OBJECTS * OBJECTS, 1);
    assert_non_null(v.hit);
    for (scene = 0; scene < SCENES; scene++) {
        memset(&s, 0, sizeof s);
        s.objects = objects;
        s.object_count = OBJECTS;
        for (a = 0; a < OBJECTS; a++) {
            struct glint_object *o = &objects[a];
            memset(o, 0, sizeof *o);
            seed = seed * 1103515245u + 12345u; /* any fixed sequence will do here */
            o->shape.kind = seed % 50 == 0 ? GLINT_SHAPE_PLANE : GLINT_SHAPE_SPHERE;
            o->shape.sphere.center = glint_vec3_make((seed >> 8) % 100, (seed >> 12) % 20, (seed >> 16) % 50);
            o->shape.sphere.radius = 0.5 + (double)((seed >> 20) % 8) * (scene % 3);
            o->material = (int)((seed >> 24) % 4);
        }
        memset(v.hit, 0, OBJECTS * OBJECTS);
        v.visits = 0;
        assert_int_equal(glint_scene_pairs(&s, &visitor, &err), GLINT_OK);
        expected = 0;
        for (a = 0; a < OBJECTS; a++)
            for (b = a + 1; b < OBJECTS; b++) {
                int want = objects[a].material % 2 == 1 && objects[b].material % 2 == 1 &&
                           meet(&objects[a], &objects[b]);
                assert_int_equal(v.hit[a * OBJECTS + b], want);
                expected += want;
            }
        assert_int_equal(v.visits, expected);
    }
    free(v.hit);
}

int main(void)
{
    const struct CMUnitTest tests[] = {cmocka_unit_test(test_sweep_matches_all_pairs)};
    return cmocka_run_group_tests(tests, NULL, NULL);
}
