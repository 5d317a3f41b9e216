/* glint public API, all of it: the optics functions, scene loading and
 * rendering into an image. Link with -lglint (pkg-config glint, or
 * find_package(glint) and glint::glint). Each header says who frees what. */
#ifndef GLINT_GLINT_H
#define GLINT_GLINT_H

#include "glint/error.h"
#include "glint/vec3.h"
#include "glint/optics.h"
#include "glint/image.h"
#include "glint/scene.h"
#include "glint/render.h"

#endif
