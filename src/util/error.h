/* glint util/error.h: the declarations are public, in include/glint/error.h (what an
 * installed program includes); this internal name is kept so library code
 * includes what it uses by module. */
#ifndef GLINT_UTIL_ERROR_WRAPPER_H
#define GLINT_UTIL_ERROR_WRAPPER_H

#include "glint/error.h"

#endif
