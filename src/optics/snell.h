/* glint optics: Snell's law, refraction, reflection, critical angle. The declarations are public, in
 * include/glint/optics.h (one header for every optics function); this internal
 * name is kept so library code includes what it uses by concern. */
#ifndef GLINT_SNELL_H
#define GLINT_SNELL_H

#include "glint/optics.h"

#endif
