/* glint validation: what every experiment needs to measure through the tracer:
 * a scene from text, and the path of one traced ray through its ray tree
 * (glint_raytree_trace_ray, the probe behind `glint trace-ray`). */
#ifndef GLINT_VALIDATION_PROBE_H
#define GLINT_VALIDATION_PROBE_H

#include "render/raytree.h"
#include "scene/scene.h"
#include "study/experiment.h"

/* The scene in text (YAML), named name in messages; NULL (with the loader's
 * message on stderr) when it does not load. */
struct glint_scene *glint_val_scene(const char *text, const char *name);

/* Paths through a tree: glint_experiment_follow and glint_experiment_child
 * (study/experiment.h). */

/* A ray tree with room for GLINT_VAL_TREE_NODES nodes (static storage: one
 * tree per checker, used by one thread). */
#define GLINT_VAL_TREE_NODES (1 << 14)
struct glint_raytree glint_val_tree(void);

#endif
