/* glint public API: rendering a scene into an image (glint/image.h), as
 * `glint render` does. */
#ifndef GLINT_PUBLIC_RENDER_H
#define GLINT_PUBLIC_RENDER_H

#include "glint/error.h"
#include "glint/image.h"
#include "glint/scene.h"

#ifdef __cplusplus
extern "C" {
#endif

/* Renders scene with the settings of its file (image size, depth, threshold,
 * samples per pixel) on `threads` threads (0: every online CPU) into img, which
 * is created here: the caller frees it with glint_image_destroy (img is empty on
 * failure). The pixels are those `glint render` writes, bit for bit, for every
 * thread count. */
glint_status glint_render_scene(const struct glint_scene *scene, int threads,
                                struct glint_image *img, struct glint_error *err);

#ifdef __cplusplus
}
#endif

#endif
