/* peer_embree geometry shared by both back ends: the double-precision shape tests
 * and the Embree device set-up. */
#include <math.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>
#include <time.h>

#include "peer_geom.h"

/* Rays closer to parallel than |n.d| < this miss a plane: the hit would lie ~1e12
 * units away for an origin at unit distance, where t has no significant digits.
 * It is glint's cut, so the same grazing floor rays find nothing. */
#define PEER_PLANE_PARALLEL_EPS 1e-12

int peer_sphere_roots(vec3 c, double r, vec3 o, vec3 d, double *t0, double *t1)
{
    vec3 f = glint_vec3_sub(o, c);
    double b = glint_vec3_dot(f, d);
    /* squared distance of the centre from the ray's line: rejects before any sqrt */
    double l2 = glint_vec3_length2(glint_vec3_madd(f, d, -b));
    double r2 = r * r, h, q;
    if (l2 > r2) return 0;
    h = sqrt(r2 - l2);
    if (h == 0.0) { /* tangent: one double root */
        *t0 = *t1 = -b;
        return 1;
    }
    /* q carries the sign of -b and the larger magnitude: no cancellation; the
     * other root is c / q with c = |f|^2 - r^2 */
    q = b > 0.0 ? -b - h : -b + h;
    *t0 = q;
    *t1 = (glint_vec3_length2(f) - r2) / q;
    if (*t1 < *t0) {
        double t = *t0;
        *t0 = *t1;
        *t1 = t;
    }
    return 1;
}

int peer_plane_t(vec3 n, double offset, vec3 o, vec3 d, double *t)
{
    double dn = glint_vec3_dot(n, d);
    if (fabs(dn) < PEER_PLANE_PARALLEL_EPS) return 0;
    *t = (offset - glint_vec3_dot(n, o)) / dn;
    return 1;
}

void peer_ray_set(struct RTCRay *ray, vec3 o, vec3 d, float tnear, float tfar)
{
    ray->org_x = (float)o.x;
    ray->org_y = (float)o.y;
    ray->org_z = (float)o.z;
    ray->dir_x = (float)d.x;
    ray->dir_y = (float)d.y;
    ray->dir_z = (float)d.z;
    ray->tnear = tnear;
    ray->tfar = tfar;
    ray->time = 0.0f;
    ray->mask = ~0u;
    ray->id = 0;
    ray->flags = 0;
}

float peer_float_up(double t)
{
    float f = (float)t;
    return (double)f < t ? nextafterf(f, INFINITY) : f;
}

double peer_scene_scale(const struct peer_scene *s)
{
    double m = glint_vec3_max_abs(s->eye);
    int k;
    for (k = 0; k < s->object_count; k++)
        if (s->objects[k].kind != PEER_PLANE && s->objects[k].magnitude > m)
            m = s->objects[k].magnitude;
    for (k = 0; k < s->light_count; k++)
        if (glint_vec3_max_abs(s->lights[k].position) > m) m = glint_vec3_max_abs(s->lights[k].position);
    return m > 1.0 ? m : 1.0;
}

enum RTCBuildQuality peer_rtc_quality(enum peer_quality q)
{
    return q == PEER_QUALITY_LOW ? RTC_BUILD_QUALITY_LOW
           : q == PEER_QUALITY_MEDIUM ? RTC_BUILD_QUALITY_MEDIUM : RTC_BUILD_QUALITY_HIGH;
}

static void report_error(void *user, enum RTCError code, const char *message)
{
    (void)user;
    fprintf(stderr, "peer_embree: Embree error %d: %s\n", (int)code, message ? message : "");
}

int peer_geometry_begin(struct peer_geometry *g, const struct peer_scene *s, const char *name,
                        enum peer_quality quality, int threads)
{
    char config[64];
    memset(g, 0, sizeof *g);
    g->name = name;
    g->model = s;
    g->build_seconds = peer_seconds();
    /* Embree's own build threads: as many as the render uses, so a 1-thread run
     * is one thread throughout */
    snprintf(config, sizeof config, "threads=%d", threads);
    g->device = rtcNewDevice(config);
    if (g->device == NULL) {
        fprintf(stderr, "peer_embree: Embree could not create a device (error %d).\n",
                (int)rtcGetDeviceError(NULL));
        return 4;
    }
    rtcSetDeviceErrorFunction(g->device, report_error, NULL);
    g->scene = rtcNewScene(g->device);
    rtcSetSceneBuildQuality(g->scene, peer_rtc_quality(quality));
    return 0;
}

int peer_geometry_commit(struct peer_geometry *g)
{
    rtcCommitScene(g->scene);
    g->build_seconds = peer_seconds() - g->build_seconds;
    return rtcGetDeviceError(g->device) == RTC_ERROR_NONE ? 0 : 4;
}

double peer_seconds(void)
{
    struct timespec ts;
    clock_gettime(CLOCK_MONOTONIC, &ts);
    return (double)ts.tv_sec + 1e-9 * (double)ts.tv_nsec;
}

void peer_geometry_destroy(struct peer_geometry *g)
{
    if (g->release)
        g->release(g);
    else
        free(g->priv);
    g->priv = NULL;
    if (g->scene) rtcReleaseScene(g->scene);
    if (g->device) rtcReleaseDevice(g->device);
    g->scene = NULL;
    g->device = NULL;
}
