/* glint ray tree: the course notes' tree for one pixel (nodes = hits, edges =
 * reflected, refracted and shadow rays, with their weights), as JSON or DOT. */
#ifndef GLINT_RAYTREE_H
#define GLINT_RAYTREE_H

#include <stdio.h>

#include "render/tracer.h"

/* Traces the centre of pixel (x, y) with recording on. tree->nodes must have room
 * for tree->capacity nodes (the caller allocates once). */
glint_status glint_raytree_trace(const struct glint_scene *scene,
                                 const struct glint_render_settings *settings, int x, int y,
                                 struct glint_raytree *tree, struct glint_error *err);

/* Name of a ray kind: "primary", "reflected", "refracted", "tir". */
const char *glint_raytree_kind_name(enum glint_ray_kind kind);

void glint_raytree_write_json(FILE *out, const struct glint_scene *scene,
                              const struct glint_raytree *tree, int x, int y);
void glint_raytree_write_dot(FILE *out, const struct glint_scene *scene,
                             const struct glint_raytree *tree, int x, int y);

#endif
