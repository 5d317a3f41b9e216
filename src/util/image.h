/* glint util/image.h: the declarations are public, in include/glint/image.h (what an
 * installed program includes); this internal name is kept so library code
 * includes what it uses by module. */
#ifndef GLINT_UTIL_IMAGE_WRAPPER_H
#define GLINT_UTIL_IMAGE_WRAPPER_H

#include "glint/image.h"

#endif
