/* glint geometry: the camera's orthonormal frame, computed in one place for the
 * loader (which refuses a degenerate camera), the renderer's camera and the
 * POV-Ray exporter. */
#ifndef GLINT_FRAME_H
#define GLINT_FRAME_H

#include <stdbool.h>

#include "util/vec3.h"

/* A view direction and up vector closer to parallel than this (the sine of the
 * angle between them) are refused. At 1e-6 the right vector up x forward still
 * has about ten significant digits after normalisation (its length, the sine,
 * carries an absolute error of a few 1e-16); POV-Ray's own look_at needs less.
 * The loader has refused such cameras with this value since v0.1, so every
 * scene that loads renders with the same frame. */
#define GLINT_FRAME_SIN_MIN 1e-6

struct glint_frame {
    glint_vec3 forward, right, up; /* unit; left-handed: right = up x forward */
};

/* forward = normalize(look_at - position), right = normalize(up x forward),
 * up = forward x right (POV-Ray's look_at with sky = up). Returns false, out
 * untouched, when look_at - position or up is zero or not finite, or when the
 * sine of the angle between them (computed on both scaled by their largest
 * component first, so tiny or huge values neither under- nor overflow) is
 * below GLINT_FRAME_SIN_MIN. The basis itself is computed unscaled, in v0.1's
 * arithmetic (the primary rays depend on every bit of it), so it is also refused
 * when |look_at - position|^2 or |up x forward|^2 is not a normal finite double
 * (lengths below about 1e-154 or above 1e154), where it would lose its digits. */
bool glint_frame_look_at(glint_vec3 position, glint_vec3 look_at, glint_vec3 up,
                         struct glint_frame *out);

#endif
