/* peer_embree: shape tests in double and Embree set-up shared by the back ends. */
#ifndef PEER_GEOM_H
#define PEER_GEOM_H

#include "peer.h"

/* Both roots t0 <= t1 of the ray o + t d (unit d) on the sphere (c, r); 0 on a miss.
 * The discriminant is r^2 - |f - (f.d) d|^2 (f = o - c), stable for far rays. */
int peer_sphere_roots(vec3 c, double r, vec3 o, vec3 d, double *t0, double *t1);

/* t of the ray on the plane dot(n, p) == offset; 0 when the ray is parallel. */
int peer_plane_t(vec3 n, double offset, vec3 o, vec3 d, double *t);

/* Embree's float ray for the double ray o + t d, t in [tnear, tfar]. */
void peer_ray_set(struct RTCRay *ray, vec3 o, vec3 d, float tnear, float tfar);

/* The smallest float >= t: a ray's tfar that never cuts off the double hit. */
float peer_float_up(double t);

/* Largest coordinate magnitude of the eye, the lights and the finite objects
 * (at least 1): the size against which float tolerances are set. */
double peer_scene_scale(const struct peer_scene *s);

/* Clears g, starts its build clock, creates g->device (with that many build
 * threads) and an empty g->scene of the given build quality; 0 or an exit code. */
int peer_geometry_begin(struct peer_geometry *g, const struct peer_scene *s, const char *name,
                        enum peer_quality quality, int threads);

/* Commits g->scene (Embree builds the hierarchy) and stops the build clock. */
int peer_geometry_commit(struct peer_geometry *g);

/* Monotonic wall clock in seconds. */
double peer_seconds(void);

#endif
