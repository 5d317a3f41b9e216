/* glint ray tree: the course notes' tree for one pixel (nodes = hits, edges =
 * reflected, refracted and shadow rays, with their weights), as JSON or DOT. */
#ifndef GLINT_RAYTREE_H
#define GLINT_RAYTREE_H

#include <stdbool.h>
#include <stdint.h>
#include <stdio.h>

#include "render/tracer.h"

/* Traces the centre of pixel (x, y) with recording on. tree->nodes must have room
 * for tree->capacity nodes (the caller allocates once). */
glint_status glint_raytree_trace(const struct glint_scene *scene,
                                 const struct glint_render_settings *settings, int x, int y,
                                 struct glint_raytree *tree, struct glint_error *err);

/* Traces one ray from origin along dir (unit length) with recording on: the
 * ray probe of the experiments. The ray starts in the media that contain its
 * origin (glint_media_at), as a primary ray of weight 1. GLINT_EINVALID for
 * an origin inside more nested media than the stack holds. */
glint_status glint_raytree_trace_ray(const struct glint_scene *scene,
                                     const struct glint_render_settings *settings,
                                     glint_vec3 origin, glint_vec3 dir,
                                     struct glint_raytree *tree, struct glint_error *err);

/* Where a recorded tree started: a pixel's centre, or a probe ray. */
struct glint_raytree_source {
    bool is_ray;
    int x, y;              /* the pixel, when !is_ray */
    glint_vec3 origin, dir; /* the probe ray, when is_ray */
};

/* Name of a ray kind: "primary", "reflected", "refracted", "tir". */
const char *glint_raytree_kind_name(enum glint_ray_kind kind);

/* Objects a footprint can tell apart: bit o of a pixel's 64-bit mask is object o. */
#define GLINT_RAYTREE_FOOTPRINT_OBJECTS 64

/* For every pixel, the set of objects its ray tree (pixel centre) reaches: bit o
 * of (*mask)[y * width + x] for each object o < GLINT_RAYTREE_FOOTPRINT_OBJECTS
 * hit anywhere in the tree. *mask is malloc'd (the caller frees). The report uses
 * it to measure each exporter deviation on the pixels it can touch. threads 0:
 * all CPUs. */
glint_status glint_raytree_footprints(const struct glint_scene *scene,
                                      const struct glint_render_settings *settings,
                                      int threads, uint64_t **mask, struct glint_error *err);

/* The tree as JSON (util/json.h: numbers round-trip, keys in a fixed order).
 * GLINT_ENOMEM, or GLINT_EIO when writing to out fails. */
glint_status glint_raytree_write_json(FILE *out, const struct glint_scene *scene,
                                      const struct glint_raytree *tree,
                                      const struct glint_raytree_source *src,
                                      struct glint_error *err);
void glint_raytree_write_dot(FILE *out, const struct glint_scene *scene,
                             const struct glint_raytree *tree,
                             const struct glint_raytree_source *src);

#endif
