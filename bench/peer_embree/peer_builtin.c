/* peer_embree back end (b): Embree's own primitives. Spheres are
 * RTC_GEOMETRY_TYPE_SPHERE_POINT (a shell is two of them, outer and inner), each
 * plane is two large triangles, and Embree intersects them in float. The nearest
 * primitive Embree reports is then re-intersected in double (the root nearest
 * Embree's t), so that shading starts from the same hit points as a double tracer;
 * the choice of primitive, and hit or miss, stay Embree's float decisions. */
#include <float.h>
#include <math.h>
#include <stdlib.h>

#include "peer_geom.h"

/* Float self-intersection guard: a ray leaving a surface re-finds it at a float t
 * of a few ulps of its coordinates (Embree computes in float relative to the
 * sphere centre), so hits closer than this many FLT_EPSILON of the scene scale are
 * ignored. 64 ulps is ~10x the error seen; legitimate hits nearer than ~1e-5
 * scene scales (a chord inside a shell's wall at grazing) are that rare. */
#define PEER_FLOAT_TNEAR_ULPS 64.0f

/* Half the edge of a plane's two triangles, in scene scales: far enough that the
 * plane's edge lies beyond the horizon of any view (a grazing floor ray at 1e-4
 * slope meets the floor within 1e4 scene scales), close enough that the float
 * vertices keep ~7 digits relative to the scene. */
#define PEER_PLANE_HALF_SCALES 1e5

enum { GEOM_SPHERES = 0, GEOM_PLANES = 1 };

/* primitive -> (object, surface): spheres in geometry 0, planes' triangles in 1 */
struct builtin_priv {
    int *sphere_object, *sphere_surface, *plane_object;
    float tnear;
};

static int build_spheres(struct peer_geometry *g, struct builtin_priv *p, enum RTCBuildQuality q)
{
    const struct peer_scene *s = g->model;
    int k, n = 0;
    float *v;
    RTCGeometry geom;
    for (k = 0; k < s->object_count; k++)
        n += s->objects[k].kind == PEER_SHELL ? 2 : s->objects[k].kind == PEER_SPHERE;
    if (n == 0) return 0;
    p->sphere_object = malloc((size_t)n * sizeof(int));
    p->sphere_surface = malloc((size_t)n * sizeof(int));
    if (!p->sphere_object || !p->sphere_surface) return 5;
    geom = rtcNewGeometry(g->device, RTC_GEOMETRY_TYPE_SPHERE_POINT);
    v = rtcSetNewGeometryBuffer(geom, RTC_BUFFER_TYPE_VERTEX, 0, RTC_FORMAT_FLOAT4,
                                4 * sizeof(float), (size_t)n);
    if (v == NULL) return 5;
    n = 0;
    for (k = 0; k < s->object_count; k++) {
        const struct peer_object *ob = &s->objects[k];
        int surf, surfaces = ob->kind == PEER_SHELL ? 2 : ob->kind == PEER_SPHERE;
        for (surf = 0; surf < surfaces; surf++, n++) {
            v[4 * n + 0] = (float)ob->center.x;
            v[4 * n + 1] = (float)ob->center.y;
            v[4 * n + 2] = (float)ob->center.z;
            v[4 * n + 3] = (float)(surf ? ob->radius_in : ob->radius);
            p->sphere_object[n] = k;
            p->sphere_surface[n] = surf;
        }
    }
    rtcSetGeometryBuildQuality(geom, q);
    rtcCommitGeometry(geom);
    rtcAttachGeometryByID(g->scene, geom, GEOM_SPHERES);
    rtcReleaseGeometry(geom);
    return 0;
}

/* Two unit vectors spanning the plane with normal n. */
static void plane_axes(vec3 n, vec3 *u, vec3 *w)
{
    vec3 a = fabs(n.x) < 0.5 ? glint_vec3_make(1, 0, 0) : glint_vec3_make(0, 1, 0);
    *u = glint_vec3_normalize(glint_vec3_cross(n, a));
    *w = glint_vec3_cross(n, *u);
}

static int build_planes(struct peer_geometry *g, struct builtin_priv *p, enum RTCBuildQuality q)
{
    const struct peer_scene *s = g->model;
    double half = PEER_PLANE_HALF_SCALES * peer_scene_scale(s);
    int k, n = 0, i;
    float *v;
    unsigned *tri;
    RTCGeometry geom;
    for (k = 0; k < s->object_count; k++) n += s->objects[k].kind == PEER_PLANE;
    if (n == 0) return 0;
    p->plane_object = malloc((size_t)n * 2 * sizeof(int));
    if (!p->plane_object) return 5;
    geom = rtcNewGeometry(g->device, RTC_GEOMETRY_TYPE_TRIANGLE);
    v = rtcSetNewGeometryBuffer(geom, RTC_BUFFER_TYPE_VERTEX, 0, RTC_FORMAT_FLOAT3,
                                3 * sizeof(float), (size_t)n * 4);
    tri = rtcSetNewGeometryBuffer(geom, RTC_BUFFER_TYPE_INDEX, 0, RTC_FORMAT_UINT3,
                                  3 * sizeof(unsigned), (size_t)n * 2);
    if (v == NULL || tri == NULL) return 5;
    n = 0;
    for (k = 0; k < s->object_count; k++) {
        const struct peer_object *ob = &s->objects[k];
        vec3 u, w, c;
        static const double corner[4][2] = {{-1, -1}, {1, -1}, {1, 1}, {-1, 1}};
        static const unsigned quad[6] = {0, 1, 2, 0, 2, 3};
        if (ob->kind != PEER_PLANE) continue;
        plane_axes(ob->normal, &u, &w);
        c = glint_vec3_scale(ob->normal, ob->offset);
        for (i = 0; i < 4; i++) {
            vec3 q3 = glint_vec3_madd(glint_vec3_madd(c, u, half * corner[i][0]), w, half * corner[i][1]);
            v[12 * n + 3 * i + 0] = (float)q3.x;
            v[12 * n + 3 * i + 1] = (float)q3.y;
            v[12 * n + 3 * i + 2] = (float)q3.z;
        }
        for (i = 0; i < 6; i++) tri[6 * n + i] = (unsigned)(4 * n) + quad[i];
        p->plane_object[2 * n] = p->plane_object[2 * n + 1] = k;
        n++;
    }
    rtcSetGeometryBuildQuality(geom, q);
    rtcCommitGeometry(geom);
    rtcAttachGeometryByID(g->scene, geom, GEOM_PLANES);
    rtcReleaseGeometry(geom);
    return 0;
}

/* The double t of the surface Embree found: the root nearest its float t (Embree's
 * own t if the double test disagrees, a grazing ray). */
static double refine(const struct peer_object *ob, int surface, vec3 o, vec3 d, double tf)
{
    double t0, t1;
    if (ob->kind == PEER_PLANE) return peer_plane_t(ob->normal, ob->offset, o, d, &t0) && t0 > 0.0 ? t0 : tf;
    if (!peer_sphere_roots(ob->center, surface ? ob->radius_in : ob->radius, o, d, &t0, &t1))
        return tf;
    t0 = fabs(t0 - tf) <= fabs(t1 - tf) ? t0 : t1;
    return t0 > 0.0 ? t0 : tf;
}

static int builtin_nearest(const struct peer_geometry *g, vec3 o, vec3 d, double t_min,
                           double t_max, struct peer_hit *hit)
{
    const struct builtin_priv *p = g->priv;
    struct RTCIntersectContext ctx;
    struct RTCRayHit rh;
    float tnear = (float)t_min > p->tnear ? (float)t_min : p->tnear;
    rtcInitIntersectContext(&ctx);
    peer_ray_set(&rh.ray, o, d, tnear, (float)t_max);
    rh.hit.geomID = RTC_INVALID_GEOMETRY_ID;
    rtcIntersect1(g->scene, &ctx, &rh);
    if (rh.hit.geomID == RTC_INVALID_GEOMETRY_ID) return 0;
    if (rh.hit.geomID == GEOM_SPHERES) {
        hit->object = p->sphere_object[rh.hit.primID];
        hit->surface = p->sphere_surface[rh.hit.primID];
    } else {
        hit->object = p->plane_object[rh.hit.primID];
        hit->surface = 0;
    }
    hit->t = refine(&g->model->objects[hit->object], hit->surface, o, d, (double)rh.ray.tfar);
    return 1;
}

static int builtin_occluded(const struct peer_geometry *g, vec3 o, vec3 d, double t_max)
{
    const struct builtin_priv *p = g->priv;
    struct RTCIntersectContext ctx;
    struct RTCRay ray;
    rtcInitIntersectContext(&ctx);
    peer_ray_set(&ray, o, d, p->tnear, (float)t_max);
    rtcOccluded1(g->scene, &ctx, &ray);
    return ray.tfar == -INFINITY;
}

static void builtin_release(struct peer_geometry *g)
{
    struct builtin_priv *p = g->priv;
    if (p == NULL) return;
    free(p->sphere_object);
    free(p->sphere_surface);
    free(p->plane_object);
    free(p);
}

int peer_builtin_create(struct peer_geometry *g, const struct peer_scene *s,
                        enum peer_quality quality, int threads)
{
    enum RTCBuildQuality q = peer_rtc_quality(quality);
    struct builtin_priv *p;
    int rc = peer_geometry_begin(g, s, "builtin", quality, threads);
    if (rc) return rc;
    g->nearest = builtin_nearest;
    g->occluded = builtin_occluded;
    g->release = builtin_release;
    g->priv = p = calloc(1, sizeof *p);
    if (p == NULL) return 5;
    p->tnear = PEER_FLOAT_TNEAR_ULPS * FLT_EPSILON * (float)peer_scene_scale(s);
    g->pad = (double)p->tnear;
    rc = build_spheres(g, p, q);
    if (rc == 0) rc = build_planes(g, p, q);
    return rc ? rc : peer_geometry_commit(g);
}
