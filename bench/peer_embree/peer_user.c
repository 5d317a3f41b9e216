/* peer_embree back end (a): every object as one primitive of one Embree user
 * geometry. Embree builds the hierarchy over our boxes and traverses it in float;
 * our callbacks test the shapes in double against the double ray kept beside
 * Embree's context, so hits are those of a double tracer. The float traversal only
 * decides which primitives are tested: boxes are padded so that it never skips one
 * the double ray hits, and tfar is rounded up so that it never cuts off the double
 * nearest hit. */
#include <math.h>

#include "peer_geom.h"

/* Sphere boxes grow by this fraction of the scene's scale. The float ray differs
 * from the double one by the rounding of its origin and direction, about
 * 2^-24 (6e-8) of |origin| + t, and Embree's float box tests add a few ulps more;
 * every ray that can hit a sphere starts and ends within a few scene scales, so
 * 1e-5 leaves a margin of over 30x. */
#define PEER_BOX_PAD_REL 1e-5

/* Half the edge of a plane's box. A plane has no finite bounds; this box holds any
 * hit whose t is representable in the float traversal, and its surface area (used
 * by Embree's SAH) stays far below FLT_MAX. */
#define PEER_PLANE_HALF_EXTENT 1e15f

/* A query: Embree's context first (Embree hands the pointer back to the callbacks),
 * then the double ray and the best hit so far. */
struct user_query {
    struct RTCIntersectContext rtc;
    const struct peer_scene *s;
    vec3 o, d;
    double t_min, t_max;
    struct peer_hit best;
};

/* glint's tie rule: the nearest t wins; on equal t, the lower object, then the
 * outer surface, as in a loop over the objects in file order. */
static int consider(struct user_query *q, double t, int object, int surface)
{
    if (!(t > q->t_min && t < q->t_max)) return 0;
    if (t > q->best.t) return 0;
    if (t == q->best.t && (object > q->best.object ||
                           (object == q->best.object && surface >= q->best.surface)))
        return 0;
    q->best.t = t;
    q->best.object = object;
    q->best.surface = surface;
    return 1;
}

/* Tests object k against the query's double ray; 1 if it improved the best hit. */
static int test_object(struct user_query *q, int k)
{
    const struct peer_object *ob = &q->s->objects[k];
    double t0, t1;
    int better = 0;
    if (ob->kind == PEER_PLANE) return peer_plane_t(ob->normal, ob->offset, q->o, q->d, &t0) &&
                                       consider(q, t0, k, 0);
    if (!peer_sphere_roots(ob->center, ob->radius, q->o, q->d, &t0, &t1)) return 0;
    better |= consider(q, t0, k, 0);
    better |= consider(q, t1, k, 0);
    /* the inner sphere lies inside the outer one: a miss of the outer misses it */
    if (ob->kind == PEER_SHELL && peer_sphere_roots(ob->center, ob->radius_in, q->o, q->d, &t0, &t1)) {
        better |= consider(q, t0, k, 1);
        better |= consider(q, t1, k, 1);
    }
    return better;
}

static void user_bounds(const struct RTCBoundsFunctionArguments *args)
{
    const struct peer_geometry *g = args->geometryUserPtr;
    const struct peer_object *ob = &g->model->objects[args->primID];
    struct RTCBounds *b = args->bounds_o;
    double r;
    if (ob->kind == PEER_PLANE) {
        b->lower_x = b->lower_y = b->lower_z = -PEER_PLANE_HALF_EXTENT;
        b->upper_x = b->upper_y = b->upper_z = PEER_PLANE_HALF_EXTENT;
        return;
    }
    /* the pad dwarfs the half-ulp rounding of the conversion to float */
    r = ob->radius + g->pad;
    b->lower_x = (float)(ob->center.x - r);
    b->lower_y = (float)(ob->center.y - r);
    b->lower_z = (float)(ob->center.z - r);
    b->upper_x = (float)(ob->center.x + r);
    b->upper_y = (float)(ob->center.y + r);
    b->upper_z = (float)(ob->center.z + r);
}

static void user_intersect(const struct RTCIntersectFunctionNArguments *args)
{
    struct user_query *q = (struct user_query *)args->context;
    struct RTCRayHit *rh = (struct RTCRayHit *)args->rayhit; /* N == 1: rtcIntersect1 */
    if (args->N != 1 || !args->valid[0]) return;
    if (!test_object(q, (int)args->primID)) return;
    rh->ray.tfar = peer_float_up(q->best.t);
    rh->hit.geomID = args->geomID;
    rh->hit.primID = args->primID;
}

/* Any hit in (t_min, t_max) blocks: Embree's convention is tfar = -inf. */
static void user_occluded(const struct RTCOccludedFunctionNArguments *args)
{
    struct user_query *q = (struct user_query *)args->context;
    struct RTCRay *ray = (struct RTCRay *)args->ray;
    if (args->N != 1 || !args->valid[0]) return;
    if (test_object(q, (int)args->primID)) ray->tfar = -INFINITY;
}

static void query_init(struct user_query *q, const struct peer_geometry *g, vec3 o, vec3 d,
                       double t_min, double t_max, struct RTCRay *ray)
{
    rtcInitIntersectContext(&q->rtc);
    q->s = g->model;
    q->o = o;
    q->d = d;
    q->t_min = t_min;
    q->t_max = t_max;
    q->best.t = INFINITY;
    q->best.object = -1;
    q->best.surface = 0;
    peer_ray_set(ray, o, d, 0.0f, peer_float_up(t_max)); /* inf stays inf */
}

static int user_nearest(const struct peer_geometry *g, vec3 o, vec3 d, double t_min,
                        double t_max, struct peer_hit *hit)
{
    struct user_query q;
    struct RTCRayHit rh;
    query_init(&q, g, o, d, t_min, t_max, &rh.ray);
    rh.hit.geomID = RTC_INVALID_GEOMETRY_ID;
    rtcIntersect1(g->scene, &q.rtc, &rh);
    *hit = q.best;
    return q.best.object >= 0;
}

static int user_occluded_query(const struct peer_geometry *g, vec3 o, vec3 d, double t_max)
{
    struct user_query q;
    struct RTCRay ray;
    query_init(&q, g, o, d, 0.0, t_max, &ray);
    rtcOccluded1(g->scene, &q.rtc, &ray);
    return ray.tfar == -INFINITY;
}

int peer_user_create(struct peer_geometry *g, const struct peer_scene *s, enum peer_quality quality,
                     int threads)
{
    RTCGeometry geom;
    int rc = peer_geometry_begin(g, s, "user", quality, threads);
    if (rc) return rc;
    g->nearest = user_nearest;
    g->occluded = user_occluded_query;
    g->pad = PEER_BOX_PAD_REL * peer_scene_scale(s);
    geom = rtcNewGeometry(g->device, RTC_GEOMETRY_TYPE_USER);
    rtcSetGeometryUserPrimitiveCount(geom, (unsigned)s->object_count);
    rtcSetGeometryUserData(geom, g);
    rtcSetGeometryBuildQuality(geom, peer_rtc_quality(quality));
    rtcSetGeometryBoundsFunction(geom, user_bounds, NULL);
    rtcSetGeometryIntersectFunction(geom, user_intersect);
    rtcSetGeometryOccludedFunction(geom, user_occluded);
    rtcCommitGeometry(geom);
    rtcAttachGeometry(g->scene, geom);
    rtcReleaseGeometry(geom);
    return peer_geometry_commit(g);
}
