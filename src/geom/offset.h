/* glint geometry: where a secondary ray starts (self-intersection avoidance). */
#ifndef GLINT_OFFSET_H
#define GLINT_OFFSET_H

#include "util/vec3.h"

/* How secondary rays leave a surface (self-intersection avoidance). */
enum glint_offset_mode {
    GLINT_OFFSET_SCALED = 0, /* offset scales with the hit point's magnitude */
    GLINT_OFFSET_FIXED       /* the course notes' fixed bias along the normal */
};

/* The scaled offset moves the origin by this many units of DBL_EPSILON times the
 * magnitude of the coordinates involved. The hit point after reprojection onto a
 * sphere carries a relative error of a few ulps of max(|p|, |c| + r) (pbrt's
 * gamma(5) bound); 256 ulps keeps a margin of ~50x over that bound and still moves
 * the point by only 5.7e-14 relative, far below a pixel's footprint. */
#define GLINT_OFFSET_SCALED_ULPS 256.0

/* Returns p moved off the surface along the unit vector side (the facing normal for
 * reflected and shadow rays, its negation for refracted rays). magnitude is the
 * size of the coordinates that produced p (max |component| of p, the sphere
 * centre plus radius, or the plane offset), used by GLINT_OFFSET_SCALED. */
glint_vec3 glint_offset_origin(glint_vec3 p, glint_vec3 side, double magnitude,
                               enum glint_offset_mode mode, double fixed_eps);

/* The distance glint_offset_origin moves a point by. */
double glint_offset_distance(glint_vec3 p, double magnitude, enum glint_offset_mode mode,
                             double fixed_eps);

#endif
