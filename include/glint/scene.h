/* glint public API: scene loading. A scene is opaque to programs outside glint:
 * load it from a YAML file or string (docs/scene-format.md), render it
 * (glint/render.h), free it. */
#ifndef GLINT_PUBLIC_SCENE_H
#define GLINT_PUBLIC_SCENE_H

#include <stddef.h>

#include "glint/error.h"

#ifdef __cplusplus
extern "C" {
#endif

struct glint_scene;

/* Loads and validates a YAML scene file. On success *out owns a new scene (free
 * with glint_scene_destroy). On failure *out is NULL and err holds a message that
 * starts with "file:line:col: ". Status GLINT_EIO if the file cannot be read,
 * GLINT_EINVALID for anything wrong inside it. */
glint_status glint_scene_load(const char *path, struct glint_scene **out,
                              struct glint_error *err);

/* Same, from a string in memory; name is used in messages in place of a path. */
glint_status glint_scene_load_string(const char *text, size_t length,
                                     const char *name, struct glint_scene **out,
                                     struct glint_error *err);

/* Frees a scene from glint_scene_load*; NULL is allowed. */
void glint_scene_destroy(struct glint_scene *scene);

#ifdef __cplusplus
}
#endif

#endif
