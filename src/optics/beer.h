/* glint optics: Beer-Lambert absorption I = I0 exp(-c x). */
#ifndef GLINT_BEER_H
#define GLINT_BEER_H

#include "util/vec3.h"

/* exp(-sigma * distance); underflows cleanly to 0 (never NaN) for huge depths.
 * sigma >= 0 per scene unit, distance >= 0 (an infinite distance gives 0 for
 * sigma > 0 and 1 for sigma == 0). */
double glint_beer_transmittance(double sigma, double distance);

/* 1 - exp(-sigma * distance), computed as -expm1(-x) so tiny depths keep their
 * relative precision. */
double glint_beer_absorbance(double sigma, double distance);

/* Per-channel transmittance for an absorption colour (c_R, c_G, c_B). */
glint_vec3 glint_beer_transmittance3(glint_vec3 sigma, double distance);

#endif
