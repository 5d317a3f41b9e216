/* glint: the triangle shape (geom/triangle.h). Unit checks of the watertight
 * test (a hit's t and barycentrics, misses beside an edge, rays in the plane,
 * degenerate faces, NaN rays, the interpolated shading normal), the memory a
 * triangle costs in the hierarchy, and the watertightness of a closed mesh:
 * WATERTIGHT_RAYS rays aimed at the shared edges and vertices of a subdivided
 * icosahedron (from outside it and from its centre) all hit it, and none
 * gives a NaN distance. A mesh with one face removed must let rays through at
 * that face: the test can see a hole. */
#include <setjmp.h>
#include <stdarg.h>
#include <stddef.h>
#include <stdint.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

#include <cmocka.h>

#include "../common/glint_test.h"
#include "geom/bvh.h"
#include "geom/shape.h"
#include "geom/triangle.h"

/* 10^7 rays take ~4 s in Release on these machines; AddressSanitizer makes
 * each ray ~10x slower, so the sanitizer build aims 10^6 (the same edges and
 * vertices, a tenth of the samples). GLINT_WATERTIGHT_RAYS overrides both. */
#if defined(__SANITIZE_ADDRESS__)
#define WATERTIGHT_RAYS 1000000L
#else
#define WATERTIGHT_RAYS 10000000L
#endif

/* Subdivision levels of the icosahedron: 20 * 4^4 = 5120 faces, 7680 shared
 * edges, 2562 vertices, every one of them aimed at many times. */
#define ICO_LEVELS 4

#define TWO_PI 6.283185307179586476925

/* Radius of a ball inside every level of the mesh (the icosahedron's inradius
 * is 0.795, subdivision only grows it): origins in it are inside the mesh, and
 * lines through it cross the mesh rather than graze it. */
#define CORE_RADIUS 0.75

/* A hit's t and barycentrics, against values computed by hand: the shear and
 * the edge functions round a few times (pbrt's bound), 1e-14 is far above. */
#define TRI_TOL 1e-14

struct mesh_build {
    struct glint_mesh mesh;
    int (*faces)[3];
    int face_count;
};

static glint_vec3 v3(double x, double y, double z)
{
    return glint_vec3_make(x, y, z);
}

static uint64_t g_rng = 0x9e3779b97f4a7c15ull;
static double rnd(void)
{
    uint64_t x = (g_rng += 0x9e3779b97f4a7c15ull);
    x = (x ^ (x >> 30)) * 0xbf58476d1ce4e5b9ull;
    x = (x ^ (x >> 27)) * 0x94d049bb133111ebull;
    x ^= x >> 31;
    return (double)(x >> 11) * (1.0 / 9007199254740992.0);
}

static struct glint_shape tri_shape(const struct glint_mesh *m, int a, int b, int c)
{
    struct glint_shape s;
    memset(&s, 0, sizeof s);
    s.kind = GLINT_SHAPE_TRIANGLE;
    s.triangle.mesh = m;
    s.triangle.v[0] = a;
    s.triangle.v[1] = b;
    s.triangle.v[2] = c;
    return s;
}

/* ---- unit checks ---------------------------------------------------------- */

static void hit_values(void **state)
{
    glint_vec3 pts[3] = {{0, 0, 0}, {2, 0, 0}, {0, 2, 0}};
    struct glint_mesh m = {pts, NULL, 3};
    struct glint_shape s = tri_shape(&m, 0, 1, 2);
    struct glint_hit h;
    struct glint_surface_point sp;
    double t, b[3];
    (void)state;
    assert_true(glint_triangle_intersect(pts[0], pts[1], pts[2], v3(0.5, 0.25, 3),
                                         v3(0, 0, -1), &t, b));
    glint_assert_near(t, 3.0, TRI_TOL);
    glint_assert_near(b[0], 1.0 - 0.25 - 0.125, TRI_TOL);
    glint_assert_near(b[1], 0.25, TRI_TOL);
    glint_assert_near(b[2], 0.125, TRI_TOL);
    /* the same from below: the other side of the face */
    assert_true(glint_triangle_intersect(pts[0], pts[1], pts[2], v3(0.5, 0.25, -1),
                                         v3(0, 0, 1), &t, b));
    glint_assert_near(t, 1.0, TRI_TOL);
    /* beside the hypotenuse x + y = 2, behind the origin, in the plane */
    assert_false(glint_triangle_intersect(pts[0], pts[1], pts[2], v3(1.01, 1, 3), v3(0, 0, -1),
                                          &t, b));
    assert_false(glint_triangle_intersect(pts[0], pts[1], pts[2], v3(0.5, 0.25, -1),
                                          v3(0, 0, -1), &t, b));
    assert_false(glint_triangle_intersect(pts[0], pts[1], pts[2], v3(-1, 0.5, 0), v3(1, 0, 0),
                                          &t, b));
    assert_false(glint_triangle_intersect(pts[0], pts[1], pts[2], v3(0.5, 0.25, 3),
                                          v3(NAN, 0, -1), &t, b));
    assert_false(glint_triangle_intersect(pts[0], pts[1], pts[1], v3(0.5, 0, 3), v3(0, 0, -1),
                                          &t, b));
    /* the shape interface: nearest under the tie rule, surface, bounds, region */
    glint_hit_clear(&h);
    glint_shape_nearest(&s, 7, v3(0.5, 0.25, 3), v3(0, 0, -1), 0.0, INFINITY, &h);
    assert_int_equal(h.object, 7);
    glint_hit_clear(&h);
    glint_shape_nearest(&s, 7, v3(0.5, 0.25, 3), v3(0, 0, -1), 0.0, 2.5, &h);
    assert_int_equal(h.object, -1);
    glint_shape_surface(&s, 0, v3(0.5, 0.25, 3), v3(0, 0, -1), 3.0, &sp);
    glint_assert_near(sp.normal.z, 1.0, TRI_TOL);
    glint_assert_near(sp.magnitude, 2.0, 0.0);
    assert_int_equal(glint_shape_region_at(&s, v3(0.5, 0.25, 0)), GLINT_REGION_OUTSIDE);
    assert_int_equal(glint_shape_region_beyond(&s, 0, true), GLINT_REGION_OUTSIDE);
    assert_false(glint_shape_has_cavity(&s));
    assert_string_equal(glint_shape_name(GLINT_SHAPE_TRIANGLE), "triangle");
}

/* pp: the vertex normals interpolated at the hit, turned to the ray's side */
static void shading_normal(void **state)
{
    glint_vec3 pts[3] = {{0, 0, 0}, {1, 0, 0}, {0, 1, 0}};
    glint_vec3 nrm[3] = {{0, 0, 1}, {1, 0, 0}, {0, 1, 0}};
    struct glint_mesh m = {pts, nrm, 3};
    struct glint_shape s = tri_shape(&m, 0, 1, 2);
    glint_vec3 n;
    (void)state;
    n = glint_triangle_shading_normal(&s.triangle, v3(1, 0, 0), v3(0, 0, 1));
    glint_assert_near(n.x, 1.0, TRI_TOL);
    n = glint_triangle_shading_normal(&s.triangle, v3(0.25, 0.25, 0), v3(0, 0, -1));
    /* weights 0.5, 0.25, 0.25: (0.25, 0.25, 0.5) normalised, flipped to -z */
    glint_assert_near(n.z, -0.5 / sqrt(0.375), TRI_TOL);
    glint_assert_near(n.x, -0.25 / sqrt(0.375), TRI_TOL);
    m.normals = NULL;
    n = glint_triangle_shading_normal(&s.triangle, v3(0.25, 0.25, 0), v3(0, 0, -1));
    glint_assert_near(n.z, -1.0, 0.0);
}

/* ---- a closed mesh: the subdivided icosahedron ---------------------------- */

/* The midpoint of edge (a, b), created once and shared by both faces. */
static int midpoint(struct mesh_build *mb, int *keys, int *vals, int cap, int a, int b)
{
    int lo = a < b ? a : b, hi = a < b ? b : a, k;
    unsigned hsh = ((unsigned)lo * 73856093u) ^ ((unsigned)hi * 19349663u);
    for (k = (int)(hsh % (unsigned)cap);; k = (k + 1) % cap) {
        if (keys[2 * k] < 0) {
            glint_vec3 p = glint_vec3_scale(
                glint_vec3_add(mb->mesh.points[a], mb->mesh.points[b]), 0.5);
            keys[2 * k] = lo;
            keys[2 * k + 1] = hi;
            vals[k] = mb->mesh.point_count;
            mb->mesh.points[mb->mesh.point_count++] = glint_vec3_normalize(p);
            return vals[k];
        }
        if (keys[2 * k] == lo && keys[2 * k + 1] == hi) return vals[k];
    }
}

static void icosphere(struct mesh_build *mb, int levels)
{
    static const int ico[20][3] = {
        {0, 11, 5}, {0, 5, 1},  {0, 1, 7},   {0, 7, 10}, {0, 10, 11}, {1, 5, 9}, {5, 11, 4},
        {11, 10, 2}, {10, 7, 6}, {7, 1, 8},  {3, 9, 4},  {3, 4, 2},   {3, 2, 6}, {3, 6, 8},
        {3, 8, 9},  {4, 9, 5},  {2, 4, 11},  {6, 2, 10}, {8, 6, 7},   {9, 8, 1}};
    double g = (1.0 + sqrt(5.0)) / 2.0;
    glint_vec3 base[12] = {{-1, g, 0}, {1, g, 0}, {-1, -g, 0}, {1, -g, 0},
                           {0, -1, g}, {0, 1, g}, {0, -1, -g}, {0, 1, -g},
                           {g, 0, -1}, {g, 0, 1}, {-g, 0, -1}, {-g, 0, 1}};
    int faces = 20 << (2 * levels), points = 10 * (1 << (2 * levels)) + 2, k, l;
    mb->mesh.points = malloc((size_t)points * sizeof *mb->mesh.points);
    mb->mesh.normals = NULL;
    mb->faces = malloc((size_t)faces * sizeof *mb->faces);
    assert_non_null(mb->mesh.points);
    assert_non_null(mb->faces);
    for (k = 0; k < 12; k++) mb->mesh.points[k] = glint_vec3_normalize(base[k]);
    mb->mesh.point_count = 12;
    memcpy(mb->faces, ico, sizeof ico);
    mb->face_count = 20;
    for (l = 0; l < levels; l++) {
        int cap = 4 * mb->face_count, n = mb->face_count;
        int *keys = malloc((size_t)cap * 2 * sizeof *keys), *vals = malloc((size_t)cap * sizeof *vals);
        int (*next)[3] = malloc((size_t)n * 4 * sizeof *next);
        assert_non_null(keys);
        assert_non_null(vals);
        assert_non_null(next);
        for (k = 0; k < 2 * cap; k++) keys[k] = -1;
        for (k = 0; k < n; k++) {
            int a = mb->faces[k][0], b = mb->faces[k][1], c = mb->faces[k][2];
            int ab = midpoint(mb, keys, vals, cap, a, b), bc = midpoint(mb, keys, vals, cap, b, c),
                ca = midpoint(mb, keys, vals, cap, c, a);
            int f[4][3] = {{a, ab, ca}, {b, bc, ab}, {c, ca, bc}, {ab, bc, ca}};
            memcpy(next[4 * k], f, sizeof f);
        }
        free(mb->faces);
        mb->faces = next;
        mb->face_count = 4 * n;
        free(keys);
        free(vals);
    }
    assert_int_equal(mb->mesh.point_count, points);
}

static struct glint_shape *mesh_shapes(const struct mesh_build *mb, int skip)
{
    struct glint_shape *s = calloc((size_t)mb->face_count, sizeof *s);
    int k, n = 0;
    assert_non_null(s);
    for (k = 0; k < mb->face_count; k++) {
        if (k == skip) continue;
        s[n++] = tri_shape(&mb->mesh, mb->faces[k][0], mb->faces[k][1], mb->faces[k][2]);
    }
    return s;
}

static long rays_wanted(void)
{
    const char *env = getenv("GLINT_WATERTIGHT_RAYS");
    long n = env ? strtol(env, NULL, 10) : WATERTIGHT_RAYS;
    return n > 0 ? n : WATERTIGHT_RAYS;
}

/* A point of the mesh's edges or vertices: a vertex one time in eight, else a
 * random point of a random face's edge (each interior edge is shared). */
static glint_vec3 aim_point(const struct mesh_build *mb)
{
    int f = (int)(rnd() * mb->face_count), e = (int)(rnd() * 3.0);
    glint_vec3 a = mb->mesh.points[mb->faces[f][e]], b = mb->mesh.points[mb->faces[f][(e + 1) % 3]];
    double u = rnd();
    if (rnd() < 0.125) return a;
    return glint_vec3_add(a, glint_vec3_scale(glint_vec3_sub(b, a), u));
}

/* A random origin: a point of the ball of radius CORE_RADIUS about the centre
 * (inside the closed mesh) half the time, else a point on a sphere of radius
 * 3 about it. */
static glint_vec3 origin_point(void)
{
    double z = 2.0 * rnd() - 1.0, phi = TWO_PI * rnd(), r = sqrt(1.0 - z * z);
    glint_vec3 u = v3(r * cos(phi), r * sin(phi), z);
    if (rnd() < 0.5) return glint_vec3_scale(u, CORE_RADIUS * cbrt(rnd()));
    return glint_vec3_scale(u, 3.0);
}

/* Whether the line o + t d passes within CORE_RADIUS of the centre: it then
 * crosses the mesh where it meets it. A line through a silhouette edge only
 * touches the convex mesh there, and a rounding may put it just outside: such
 * a miss is right, not a leak, so those rays are drawn again. */
static bool crosses_core(glint_vec3 o, glint_vec3 d)
{
    glint_vec3 perp = glint_vec3_madd(o, d, -glint_vec3_dot(o, d));
    return glint_vec3_length(perp) < CORE_RADIUS;
}

struct aim_result {
    long rays, misses, nans;
};

static struct aim_result aim(const struct glint_bvh *bvh, const struct mesh_build *mb, long rays)
{
    struct aim_result r = {0, 0, 0};
    long k;
    for (k = 0; k < rays; k++) {
        glint_vec3 o, d;
        struct glint_hit h;
        do {
            o = origin_point();
            d = glint_vec3_normalize(glint_vec3_sub(aim_point(mb), o));
        } while (!crosses_core(o, d));
        r.rays++;
        if (!glint_bvh_nearest(bvh, o, d, 0.0, INFINITY, &h)) {
            r.misses++;
            continue;
        }
        if (!isfinite(h.t)) r.nans++;
    }
    return r;
}

static void watertight(void **state)
{
    struct mesh_build mb;
    struct glint_shape *shapes;
    struct glint_bvh bvh;
    struct glint_error err;
    struct aim_result r;
    long rays = rays_wanted();
    (void)state;
    icosphere(&mb, ICO_LEVELS);
    shapes = mesh_shapes(&mb, -1);
    assert_int_equal(glint_bvh_build(&bvh, shapes, sizeof *shapes, mb.face_count, &err), GLINT_OK);
    r = aim(&bvh, &mb, rays);
    print_message("watertight: %ld rays at the edges and vertices of %d faces: %ld misses, "
                  "%ld NaN\n",
                  r.rays, mb.face_count, r.misses, r.nans);
    assert_int_equal(r.misses, 0);
    assert_int_equal(r.nans, 0);
    glint_bvh_destroy(&bvh);
    free(shapes);
    free(mb.mesh.points);
    free(mb.faces);
}

/* The same aim at a mesh with a hole: rays from the centre towards the
 * missing face's edges escape, so the counter above can see a leak. */
static void hole_is_seen(void **state)
{
    struct mesh_build mb;
    struct glint_shape *shapes;
    struct glint_bvh bvh;
    struct glint_error err;
    int k, misses = 0;
    (void)state;
    icosphere(&mb, 1);
    shapes = mesh_shapes(&mb, 0);
    assert_int_equal(glint_bvh_build(&bvh, shapes, sizeof *shapes, mb.face_count - 1, &err),
                     GLINT_OK);
    for (k = 0; k < 1000; k++) {
        glint_vec3 *p = mb.mesh.points;
        double u = rnd() * 0.5, w = rnd() * 0.5;
        glint_vec3 q = glint_vec3_add(
            glint_vec3_scale(p[mb.faces[0][0]], 1.0 - u - w),
            glint_vec3_add(glint_vec3_scale(p[mb.faces[0][1]], u),
                           glint_vec3_scale(p[mb.faces[0][2]], w)));
        struct glint_hit h;
        if (!glint_bvh_nearest(&bvh, v3(0, 0, 0), glint_vec3_normalize(q), 0.0, INFINITY, &h))
            misses++;
    }
    assert_int_equal(misses, 1000);
    glint_bvh_destroy(&bvh);
    free(shapes);
    free(mb.mesh.points);
    free(mb.faces);
}

/* Memory per triangle in the hierarchy, printed for the report; bounded so a
 * layout change that doubles it fails here. A scene object (64 bytes) and the
 * shared vertices (~12 bytes a face for a closed mesh) come on top. */
#define BVH_BYTES_PER_TRIANGLE_MAX 160.0

static void memory_per_triangle(void **state)
{
    struct mesh_build mb;
    struct glint_shape *shapes;
    struct glint_bvh bvh;
    struct glint_error err;
    double per;
    (void)state;
    icosphere(&mb, 5);
    shapes = mesh_shapes(&mb, -1);
    assert_int_equal(glint_bvh_build(&bvh, shapes, sizeof *shapes, mb.face_count, &err), GLINT_OK);
    per = (double)glint_bvh_bytes(&bvh) / mb.face_count;
    print_message("hierarchy: %zu bytes for %d triangles, %.1f bytes a triangle (%zu a shape, "
                  "%zu a scene object not counted)\n",
                  glint_bvh_bytes(&bvh), mb.face_count, per, sizeof(struct glint_shape),
                  (size_t)64);
    assert_true(per <= BVH_BYTES_PER_TRIANGLE_MAX);
    glint_bvh_destroy(&bvh);
    free(shapes);
    free(mb.mesh.points);
    free(mb.faces);
}

int main(void)
{
    const struct CMUnitTest tests[] = {
        cmocka_unit_test(hit_values),
        cmocka_unit_test(shading_normal),
        cmocka_unit_test(hole_is_seen),
        cmocka_unit_test(memory_per_triangle),
        cmocka_unit_test(watertight),
    };
    return cmocka_run_group_tests(tests, NULL, NULL);
}
