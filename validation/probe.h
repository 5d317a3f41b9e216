/* glint validation: what every experiment needs to measure through the tracer:
 * a scene from text, and the path of one traced ray through its ray tree
 * (glint_raytree_trace_ray, the probe behind `glint trace-ray`). */
#ifndef GLINT_VALIDATION_PROBE_H
#define GLINT_VALIDATION_PROBE_H

#include "render/raytree.h"
#include "scene/scene.h"

/* The scene in text (YAML), named name in messages; NULL (with the loader's
 * message on stderr) when it does not load. */
struct glint_scene *glint_val_scene(const char *text, const char *name);

/* The node reached from the primary ray (node 0) by following one child of
 * each listed kind in turn, NULL when the tree has no such path. */
const struct glint_raytree_node *glint_val_follow(const struct glint_raytree *tree,
                                                  const enum glint_ray_kind *kinds, int steps);

/* The first child of node `parent` of the given kind, NULL if none. */
const struct glint_raytree_node *glint_val_child(const struct glint_raytree *tree, int parent,
                                                 enum glint_ray_kind kind);

/* A ray tree with room for GLINT_VAL_TREE_NODES nodes (static storage: one
 * tree per checker, used by one thread). */
#define GLINT_VAL_TREE_NODES (1 << 14)
struct glint_raytree glint_val_tree(void);

#endif
