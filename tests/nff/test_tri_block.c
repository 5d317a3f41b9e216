/* glint: the four-lane triangle block (geom/tri_block.h) against the scalar
 * watertight test (geom/triangle.h), and the hierarchy's triangle leaves
 * against the plain loop over shapes.
 *
 * Every ray is tested both ways, and any difference in t (compared bit for
 * bit), object or surface fails:
 *   - one block of four triangles against the four scalar tests offered to
 *     the same hit in lane order (nearest and occlusion);
 *   - glint_bvh_nearest and glint_bvh_occluded over a mesh against the loop
 *     over every shape in index order (glint_hit_consider).
 * Rays: random ones, and adversarial ones: aimed exactly at shared vertices
 * and at points of shared edges of a heightfield mesh (where two or more
 * triangles tie on t and the tie rule decides), grazing rays in a triangle's
 * plane and along its edges, degenerate triangles (a repeated vertex, three
 * collinear vertices), directions with zero components, zero and NaN
 * directions, and far-away or huge coordinates. The counters of hits and of
 * ties make sure the rays reach the cases they are meant for.
 *
 * Built twice (tests/nff/tests.cmake): with the build's AVX and FMA, and with
 * neither, so the generic vector path and libm's fma are checked as well. */
#include <setjmp.h>
#include <stdarg.h>
#include <stddef.h>
#include <stdint.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

#include <cmocka.h>

#include "geom/bvh.h"
#include "geom/shape.h"
#include "geom/tri_block.h"
#include "geom/triangle.h"

/* Random rays per block case, and rays at the mesh per kind: ~1 s in
 * Release, a few under the sanitizers (GLINT_TRI_BLOCK_RAYS overrides). */
#if defined(__SANITIZE_ADDRESS__)
#define RAYS 20000L
#else
#define RAYS 200000L
#endif

/* Heightfield mesh: GRID x GRID quads, two triangles each, shared edges. */
#define GRID 24

static uint64_t g_rng = 0x2545f4914f6cdd1dull;

static double rnd(void) /* uniform in [0, 1), xorshift64* */
{
    g_rng ^= g_rng >> 12;
    g_rng ^= g_rng << 25;
    g_rng ^= g_rng >> 27;
    return (double)((g_rng * 0x2545f4914f6cdd1dull) >> 11) * 0x1.0p-53;
}

static double sym(double s)
{
    return (2.0 * rnd() - 1.0) * s;
}

static glint_vec3 v3(double x, double y, double z)
{
    return glint_vec3_make(x, y, z);
}

static long rays_wanted(void)
{
    const char *env = getenv("GLINT_TRI_BLOCK_RAYS");
    return env != NULL ? strtol(env, NULL, 10) : RAYS;
}

/* Same bits (NaN of any payload counts as one value). */
static bool same_double(double a, double b)
{
    return memcmp(&a, &b, sizeof a) == 0 || (isnan(a) && isnan(b));
}

static void assert_same_hit(const struct glint_hit *a, const struct glint_hit *b, const char *what,
                            glint_vec3 o, glint_vec3 d)
{
    if (!same_double(a->t, b->t) || a->object != b->object || a->surface != b->surface)
        fail_msg("%s: t %a object %d surface %d, scalar t %a object %d surface %d; "
                 "ray o (%a, %a, %a) d (%a, %a, %a)",
                 what, a->t, a->object, a->surface, b->t, b->object, b->surface, o.x, o.y, o.z,
                 d.x, d.y, d.z);
}

/* ---- one block against four scalar tests -------------------------------- */

struct block_case {
    struct glint_mesh mesh;
    glint_vec3 pts[12];
    struct glint_triangle tri[4];
    int count; /* lanes used */
    struct glint_tri_block blk;
};

static void case_make(struct block_case *c, int count)
{
    int k, v;
    c->mesh.points = c->pts;
    c->mesh.normals = NULL;
    c->mesh.point_count = 12;
    c->count = count;
    glint_tri_block_clear(&c->blk);
    for (k = 0; k < count; k++) {
        c->tri[k].mesh = &c->mesh;
        for (v = 0; v < 3; v++) c->tri[k].v[v] = 3 * k + v;
        /* objects not in lane order: the tie rule must use the index */
        glint_tri_block_put(&c->blk, k, &c->tri[k], 10 + (k * 7) % 4);
    }
}

struct counts {
    long hits, ties, misses;
};

/* The block and the scalar path on one ray; both hit forms. */
static void check_block_ray(const struct block_case *c, glint_vec3 o, glint_vec3 d, double t_min,
                            double t_max, struct counts *n)
{
    struct glint_tri_ray r = glint_tri_ray_make(o, d);
    struct glint_hit got, want, any;
    int k, found = 0;
    double first_t = NAN;
    glint_hit_clear(&got);
    glint_hit_clear(&want);
    glint_hit_clear(&any);
    (void)glint_tri_block_visit(&c->blk, &r, t_min, t_max, false, &got);
    for (k = 0; k < c->count; k++) {
        double t, b[3];
        if (!glint_triangle_intersect(c->pts[3 * k], c->pts[3 * k + 1], c->pts[3 * k + 2], o, d,
                                      &t, b))
            continue;
        if (!(t > t_min && t < t_max)) continue;
        if (found++ > 0 && t == first_t) n->ties++;
        if (found == 1) first_t = t;
        glint_shape_set_consider(&want, t, t_min, t_max, c->blk.object[k], 0);
    }
    assert_same_hit(&got, &want, "block nearest", o, d);
    if (glint_tri_block_visit(&c->blk, &r, t_min, t_max, true, &any) != (want.object >= 0))
        fail_msg("block occlusion says %d, the scalar tests %d", any.object >= 0,
                 want.object >= 0);
    if (want.object >= 0) n->hits++;
    else n->misses++;
}

/* Four random triangles in the unit cube, random rays through it. */
static void test_block_random(void **state)
{
    struct block_case c;
    struct counts n = {0, 0, 0};
    long i, rays = rays_wanted();
    (void)state;
    for (i = 0; i < rays; i++) {
        int k;
        glint_vec3 o, aim;
        if (i % 64 == 0) {
            for (k = 0; k < 12; k++) c.pts[k] = v3(sym(1.0), sym(1.0), sym(1.0));
            case_make(&c, 1 + (int)(i / 64) % 4);
        }
        o = v3(sym(3.0), sym(3.0), sym(3.0));
        aim = v3(sym(0.5), sym(0.5), sym(0.5));
        check_block_ray(&c, o, glint_vec3_sub(aim, o), i % 2 ? 1e-9 : -HUGE_VAL, HUGE_VAL, &n);
    }
    printf("random: %ld hits, %ld misses\n", n.hits, n.misses);
    assert_true(n.hits > rays / 20);
    assert_true(n.misses > rays / 20);
}

/* A fan of four triangles around one shared vertex, and rays aimed at that
 * vertex, at points of the shared edges, along the edges in the plane, and
 * at degenerate faces. */
static void test_block_adversarial(void **state)
{
    struct block_case c;
    struct counts n = {0, 0, 0};
    long i, rays = rays_wanted();
    glint_vec3 centre = v3(0.1, 0.3, 0.7), rim[4];
    (void)state;
    for (i = 0; i < rays; i++) {
        int k, kind = (int)(i % 6);
        double s;
        glint_vec3 o, aim, d;
        if (i % 256 == 0) { /* a new fan, sometimes far from the origin */
            double scale = (i / 256) % 3 == 0 ? 1e6 : 1.0;
            for (k = 0; k < 4; k++)
                rim[k] = glint_vec3_add(centre, v3(sym(1.0) * scale, sym(1.0) * scale, sym(0.2)));
            for (k = 0; k < 4; k++) {
                c.pts[3 * k] = centre;
                c.pts[3 * k + 1] = rim[k];
                c.pts[3 * k + 2] = rim[(k + 1) % 4];
            }
            if ((i / 256) % 4 == 1) c.pts[11] = c.pts[10]; /* a repeated vertex */
            if ((i / 256) % 4 == 2) /* three collinear vertices */
                c.pts[8] = glint_vec3_scale(glint_vec3_add(c.pts[6], c.pts[7]), 0.5);
            case_make(&c, 4);
        }
        k = (int)(rnd() * 4.0);
        s = rnd();
        o = v3(sym(4.0), sym(4.0), 3.0 + sym(2.0));
        switch (kind) {
        case 0: aim = centre; break;                                     /* shared vertex */
        case 1: aim = glint_vec3_add(centre, glint_vec3_scale(glint_vec3_sub(rim[k], centre), s));
            break;                                                       /* shared edge */
        case 2: aim = rim[k]; break;                                     /* rim vertex */
        case 3: aim = c.pts[3 * k + (int)(rnd() * 3.0)]; break;          /* any vertex */
        default: aim = v3(sym(1.0), sym(1.0), sym(1.0)); break;
        }
        d = glint_vec3_sub(aim, o);
        if (kind == 4) { /* grazing: from a vertex along an edge, in the plane */
            o = c.pts[3 * k];
            d = glint_vec3_sub(c.pts[3 * k + 1 + (int)(rnd() * 2.0)], o);
            o = glint_vec3_sub(o, glint_vec3_scale(d, 1.0 + s));
        }
        if (kind == 5) { /* a direction with zero components, or none at all */
            int z = (int)(rnd() * 5.0);
            d = v3(z == 0 ? 0.0 : d.x, z == 1 ? 0.0 : d.y, z == 2 ? 0.0 : d.z);
            if (z == 3) d = v3(0.0, 0.0, 0.0);
            if (z == 4) d = v3(NAN, d.y, d.z);
        }
        check_block_ray(&c, o, d, i % 3 == 0 ? 0.0 : -HUGE_VAL, HUGE_VAL, &n);
    }
    printf("adversarial: %ld hits, %ld ties, %ld misses\n", n.hits, n.ties, n.misses);
    assert_true(n.hits > rays / 10);
    assert_true(n.ties > rays / 100); /* rays at shared vertices and edges tie */
}

/* ---- the hierarchy over a mesh against the loop ------------------------- */

struct field {
    struct glint_mesh mesh;
    glint_vec3 pts[(GRID + 1) * (GRID + 1)];
    struct glint_shape shapes[2 * GRID * GRID + 1];
    int count;
};

/* A GRID x GRID heightfield over [-1, 1]^2 (random heights, some repeated so
 * neighbours are coplanar), two triangles per quad, then one sphere. */
static void field_make(struct field *f)
{
    int i, j, n = 0;
    f->mesh.points = f->pts;
    f->mesh.normals = NULL;
    f->mesh.point_count = (GRID + 1) * (GRID + 1);
    for (j = 0; j <= GRID; j++)
        for (i = 0; i <= GRID; i++)
            f->pts[j * (GRID + 1) + i] =
                v3(-1.0 + 2.0 * i / GRID, -1.0 + 2.0 * j / GRID, (i + j) % 3 ? sym(0.1) : 0.0);
    for (j = 0; j < GRID; j++) {
        for (i = 0; i < GRID; i++) {
            int a = j * (GRID + 1) + i, b = a + 1, c = a + GRID + 1, d = c + 1, k;
            int tv[2][3] = {{a, b, d}, {a, d, c}};
            for (k = 0; k < 2; k++) {
                memset(&f->shapes[n], 0, sizeof f->shapes[n]);
                f->shapes[n].kind = GLINT_SHAPE_TRIANGLE;
                f->shapes[n].triangle.mesh = &f->mesh;
                memcpy(f->shapes[n].triangle.v, tv[k], sizeof tv[k]);
                n++;
            }
        }
    }
    memset(&f->shapes[n], 0, sizeof f->shapes[n]);
    f->shapes[n].kind = GLINT_SHAPE_SPHERE;
    f->shapes[n].sphere.center = v3(0.2, -0.1, 0.05);
    f->shapes[n].sphere.radius = 0.2;
    f->count = n + 1;
}

static void check_bvh_ray(const struct glint_bvh *bvh, const struct field *f, glint_vec3 o,
                          glint_vec3 d, double t_min, struct counts *n)
{
    struct glint_hit got, want;
    int k, found = 0;
    double first_t = NAN;
    glint_hit_clear(&want);
    for (k = 0; k < f->count; k++) {
        struct glint_hit h;
        glint_hit_clear(&h);
        glint_shape_nearest(&f->shapes[k], k, o, d, t_min, HUGE_VAL, &h);
        if (h.object >= 0 && found++ > 0 && h.t == first_t) n->ties++;
        if (h.object >= 0 && found == 1) first_t = h.t;
        glint_shape_nearest(&f->shapes[k], k, o, d, t_min, HUGE_VAL, &want);
    }
    (void)glint_bvh_nearest(bvh, o, d, t_min, HUGE_VAL, &got);
    assert_same_hit(&got, &want, "hierarchy nearest", o, d);
    if (glint_bvh_occluded(bvh, o, d, t_min, INFINITY) != (want.object >= 0))
        fail_msg("hierarchy occlusion differs from the loop");
    if (want.object >= 0) n->hits++;
    else n->misses++;
}

static void test_bvh_mesh(void **state)
{
    static struct field f;
    struct glint_bvh bvh;
    struct glint_error err;
    struct counts n = {0, 0, 0};
    long i, rays = rays_wanted() / 4;
    (void)state;
    field_make(&f);
    assert_int_equal(glint_bvh_build(&bvh, f.shapes, sizeof f.shapes[0], f.count, &err), GLINT_OK);
    assert_non_null(bvh.tris);
    for (i = 0; i < rays; i++) {
        int v = (int)(rnd() * (double)f.mesh.point_count), w = v + 1 + (int)(rnd() * 2.0);
        glint_vec3 o = v3(sym(2.0), sym(2.0), i % 2 ? 2.0 + rnd() : -2.0 - rnd()), aim;
        if (w >= f.mesh.point_count) w = v;
        switch (i % 4) {
        case 0: aim = f.pts[v]; break; /* a shared vertex */
        case 1: /* a point of an edge between neighbours */
            aim = glint_vec3_add(f.pts[v], glint_vec3_scale(glint_vec3_sub(f.pts[w], f.pts[v]),
                                                            rnd()));
            break;
        case 2: aim = glint_vec3_scale(glint_vec3_add(f.pts[v], f.pts[w]), 0.5); break;
        default: aim = v3(sym(1.2), sym(1.2), sym(0.2)); break;
        }
        check_bvh_ray(&bvh, &f, o, glint_vec3_sub(aim, o), i % 3 ? 1e-9 : -HUGE_VAL, &n);
        /* and a grazing ray along the same line, in the field's mean plane */
        if (i % 8 == 0) check_bvh_ray(&bvh, &f, v3(-3.0, aim.y, 0.0), v3(1.0, 0.0, 0.0), 0.0, &n);
    }
    printf("hierarchy: %ld hits, %ld ties, %ld misses\n", n.hits, n.ties, n.misses);
    assert_true(n.hits > rays / 2);
    assert_true(n.ties > rays / 50);
    glint_bvh_destroy(&bvh);
}

int main(void)
{
    const struct CMUnitTest tests[] = {
        cmocka_unit_test(test_block_random),
        cmocka_unit_test(test_block_adversarial),
        cmocka_unit_test(test_bvh_mesh),
    };
    return cmocka_run_group_tests(tests, NULL, NULL);
}
