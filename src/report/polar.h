/* glint report: what a Stokes render (render.polarization: stokes) shows of its
 * linear polarization, per pixel, from the render's channels stokes.S0..S3
 * (docs/aov.md) taken as luminance (Rec. 709 weights of glint's linear sRGB
 * primaries, Y = 0.2126 R + 0.7152 G + 0.0722 B: a Stokes vector is linear in
 * the intensities, so the weighted sum is the Stokes vector of the luminance):
 *   DoLP = sqrt(S1^2 + S2^2) / S0, in [0, 1] (0 where S0 <= 0: no light, no
 *          polarization; never NaN),
 *   AoLP = atan2(S2, S1) / 2, in (-90, 90] degrees, measured from the image's
 *          right towards its bottom (the channels' frame).
 * The report writes them as false-colour PNGs (viridis for DoLP over [0, 1], the
 * HSV hue wheel for AoLP over [-90, 90], grey where DoLP is below
 * GLINT_REPORT_AOLP_MIN_DOLP), colour bars for both, and polar.exr with the
 * values (DoLP as a grey beauty, AoLP in degrees in channel polar.aolp_deg).
 * Internal to src/report. */
#ifndef GLINT_REPORT_POLAR_H
#define GLINT_REPORT_POLAR_H

#include <stdint.h>

#include "util/error.h"
#include "util/image.h"

/* Below this degree of linear polarization the AoLP image shows grey: at 1 % an
 * ideal analyzer turned through 180 deg moves the intensity by only +-1 % of S0,
 * under three 8-bit display steps at full scale, so no rendered image shows the
 * angle; and where S0 is 0 or the light is unpolarized the angle is only the
 * rounding of S1 and S2. */
#define GLINT_REPORT_AOLP_MIN_DOLP 0.01

/* The grey of "no angle" in the AoLP image (sRGB code), and of nothing else:
 * the hue wheel is fully saturated everywhere. */
#define GLINT_REPORT_AOLP_GREY 128

/* The luminance weights of glint's linear sRGB (Rec. 709) primaries. */
#define GLINT_REPORT_LUMA_R 0.2126
#define GLINT_REPORT_LUMA_G 0.7152
#define GLINT_REPORT_LUMA_B 0.0722

/* Per pixel, top row first; dolp and aolp_deg are malloc'd (glint_report_polar_destroy). */
struct glint_report_polar {
    int width, height;
    double *dolp;     /* [0, 1] */
    double *aolp_deg; /* (-90, 90]; 0 where dolp is 0 */
};

/* From img's 12 channels stokes.S<k>.<R|G|B>: GLINT_EINVALID when one is missing,
 * GLINT_ENOMEM. Non-finite components count as 0. */
glint_status glint_report_polar_compute(const struct glint_image *img,
                                        struct glint_report_polar *p, struct glint_error *err);

void glint_report_polar_destroy(struct glint_report_polar *p);

/* The luminance Stokes vector (S0..S3) of pixel (x, y) of a Stokes render; -1
 * when img has no Stokes channels or the pixel is outside it. */
int glint_report_polar_pixel(const struct glint_image *img, int x, int y, double s[4]);

/* The sRGB codes of the two colour maps: viridis at t in [0, 1] (clamped), and
 * the hue wheel at an angle in degrees (period 180: -90 and 90 are one colour). */
void glint_report_polar_viridis(double t, uint8_t rgb[3]);
void glint_report_polar_hue(double angle_deg, uint8_t rgb[3]);

/* Writes into dir: dolp.png, aolp.png (the maps, 8-bit sRGB through libpng),
 * dolp-bar.png, aolp-bar.png (their colour bars, 0 .. 1 and -90 .. 90 deg left to
 * right) and polar.exr (the values). Every file atomically. */
glint_status glint_report_polar_write(const struct glint_report_polar *p, const char *dir,
                                      struct glint_error *err);

#endif
