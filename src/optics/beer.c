/* glint optics: Beer-Lambert absorption, I = I0 exp(-c x).
 * exp is ill-conditioned in its argument: a relative error e in x = sigma d
 * becomes a relative error x e in exp(-x), 370 ulps at x = 746. So x is kept as
 * the exact product xh + xl (TwoProduct) and exp(-x) = exp(-xh) (1 - xl), the
 * correction being a first-order expansion valid since |xl| <= ulp(xh) / 2. */
#include "optics/beer.h"

#include <math.h>

#include "optics/ddouble.h"

double glint_beer_transmittance(double sigma, double distance)
{
    glint_dd x;
    double e;
    /* no absorption (or no path) transmits everything, even for an infinite
     * distance, where sigma * distance would be 0 * inf = NaN */
    if (sigma == 0.0 || distance == 0.0) return 1.0;
    x = glint_dd_two_prod(sigma, distance);
    if (isinf(x.hi)) return x.hi > 0.0 ? 0.0 : HUGE_VAL;
    e = exp(-x.hi);
    return e - e * x.lo; /* the correction is below an ulp: its rounding is moot */
}

double glint_beer_absorbance(double sigma, double distance)
{
    glint_dd x;
    if (sigma == 0.0 || distance == 0.0) return 0.0;
    x = glint_dd_two_prod(sigma, distance);
    if (isinf(x.hi)) return x.hi > 0.0 ? 1.0 : -HUGE_VAL;
    /* 1 - exp(-x) = -expm1(-xh) + exp(-xh) xl: expm1 keeps tiny depths exact
     * (H11), where 1 - exp(-x) keeps only the digits of exp's rounding */
    return -expm1(-x.hi) + exp(-x.hi) * x.lo;
}

glint_vec3 glint_beer_transmittance3(glint_vec3 sigma, double distance)
{
    return glint_vec3_make(glint_beer_transmittance(sigma.x, distance),
                           glint_beer_transmittance(sigma.y, distance),
                           glint_beer_transmittance(sigma.z, distance));
}
