/* glint geometry: ray/plane intersection. */
#ifndef GLINT_PLANE_H
#define GLINT_PLANE_H

#include <stdbool.h>

#include "util/vec3.h"

/* Rays closer to parallel than this (|n.d| below it, unit vectors) miss the plane:
 * the hit would be farther than ~1e12 units for an origin at unit distance, beyond
 * any scene glint renders, and t would carry no significant digits. */
#define GLINT_PLANE_PARALLEL_EPS 1e-12

/* Plane dot(n, p) = offset with unit n. Sets *t (may be negative) and returns true
 * unless the ray is parallel to the plane. */
bool glint_plane_intersect(glint_vec3 n, double offset, glint_vec3 o, glint_vec3 d,
                           double *t);

#endif
