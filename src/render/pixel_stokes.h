/* glint render: what a Stokes render makes of a pixel's Stokes vectors: the
 * extra channels stokes.S0.R .. stokes.S3.B (docs/aov.md) and the beauty, the
 * intensity the camera's analyzer lets through (S0 without one). Internal. */
#ifndef GLINT_PIXEL_STOKES_H
#define GLINT_PIXEL_STOKES_H

#include "render/tracer.h"
#include "util/image.h"

/* Four Stokes components times three colours. */
#define GLINT_STOKES_CHANNELS 12

/* Adds the channels stokes.S<k>.<R|G|B> to img, in the order k, then colour;
 * ch[3 k + c] gets each one's plane (owned by img). */
glint_status glint_pixel_stokes_channels(struct glint_image *img,
                                         float *ch[GLINT_STOKES_CHANNELS],
                                         struct glint_error *err);

/* Stores v at pixel index idx of the channels (as floats; a non-finite or huge
 * value is left to the caller's beauty checks: the components are bounded by
 * S0) and returns the beauty: S0 through pol->angle_deg, measured
 * from the image's right towards its bottom (the pixel frame of
 * glint_tracer_pixel_stokes), when pol->present. */
glint_vec3 glint_pixel_stokes_store(float *const ch[GLINT_STOKES_CHANNELS], size_t idx,
                                    const struct glint_stokes_rgb *v,
                                    const struct glint_polarizer *pol);

#endif
