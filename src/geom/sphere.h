/* glint geometry: ray/sphere intersection in a numerically stable form. */
#ifndef GLINT_SPHERE_H
#define GLINT_SPHERE_H

#include "util/vec3.h"

/* Roots t0 <= t1 of |o + t d - c| = r for a UNIT direction d. Returns the number
 * of real roots (0 or 2; a tangent ray gives t0 == t1).
 *   f = o - c, b = f.d, and the discriminant is taken as r^2 - |f - b d|^2,
 *   factored (r - |f_perp|)(r + |f_perp|): the classic b^2 - (f.f - r^2) cancels
 *   for small or far spheres (a false tangent hit, or t = 1e8 for both roots).
 *   The larger-magnitude root q = -b - sign(b) h is computed first and the other
 *   as c / q with c = (|f| - r)(|f| + r), so neither root suffers cancellation. */
int glint_sphere_intersect(glint_vec3 center, double radius, glint_vec3 o, glint_vec3 d,
                           double *t0, double *t1);

/* Moves p radially onto the sphere (c + r (p - c)/|p - c|): removes most of the
 * error of o + t d, so spawned rays start within a few ulps of the surface. */
glint_vec3 glint_sphere_reproject(glint_vec3 center, double radius, glint_vec3 p);

#endif
