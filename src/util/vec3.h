/* glint: 3-vectors of doubles. The type and its inline operations are public
 * (include/glint/vec3.h: the optics functions take and return them); this
 * internal name is kept so library code includes what it uses by module. */
#ifndef GLINT_UTIL_VEC3_H
#define GLINT_UTIL_VEC3_H

#include "glint/vec3.h"

#endif
