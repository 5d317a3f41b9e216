/* peer_embree geometry shared by both back ends: the double-precision shape tests
 * and the Embree device set-up. */
#include <math.h>
#include <stdio.h>
#include <stdlib.h>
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

int peer_device_create(struct peer_geometry *g)
{
    g->device = rtcNewDevice(NULL);
    if (g->device == NULL) {
        fprintf(stderr, "peer_embree: Embree could not create a device (error %d).\n",
                (int)rtcGetDeviceError(NULL));
        return 4;
    }
    rtcSetDeviceErrorFunction(g->device, report_error, NULL);
    g->scene = rtcNewScene(g->device);
    return 0;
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
