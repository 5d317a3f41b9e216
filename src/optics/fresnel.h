/* glint optics: Fresnel reflectance. The declarations are public, in
 * include/glint/optics.h (one header for every optics function); this internal
 * name is kept so library code includes what it uses by concern. */
#ifndef GLINT_FRESNEL_H
#define GLINT_FRESNEL_H

#include "glint/optics.h"

#endif
