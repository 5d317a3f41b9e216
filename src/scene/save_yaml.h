/* glint scene: a loaded scene written back as a YAML scene file
 * (docs/scene-format.md), for `glint convert SCENE.nff -o SCENE.yaml`. The
 * file loads into the same model (every number with %.17g), so it renders
 * the same pixels. It writes what NFF produces (spheres, planes, triangles;
 * every material parameter but checkers; the image, camera, lights, and the
 * render's depth, threshold and samples) and refuses the rest. */
#ifndef GLINT_SAVE_YAML_H
#define GLINT_SAVE_YAML_H

#include "util/error.h"

struct glint_scene;
struct glint_textbuf;

/* Appends the YAML text of s to out. GLINT_EINVALID (with the object's
 * file:line:col) for a shape or material it does not write, GLINT_ENOMEM
 * when the buffer cannot grow. */
glint_status glint_scene_write_yaml(const struct glint_scene *s, struct glint_textbuf *out,
                                    struct glint_error *err);

#endif
