/* glint optics: Beer-Lambert absorption. The declarations are public, in
 * include/glint/optics.h (one header for every optics function); this internal
 * name is kept so library code includes what it uses by concern. */
#ifndef GLINT_BEER_H
#define GLINT_BEER_H

#include "glint/optics.h"

#endif
