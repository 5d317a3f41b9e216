/* glint study: the classic optics experiments as sweeps through the renderer.
 * Each experiment builds its scene, traces its rays with the ray probe
 * (glint_raytree_trace_ray, behind `glint trace-ray`) and reads what the traced
 * path shows; `glint experiment NAME` writes the sweep as CSV (%.17g) beside the
 * closed form evaluated in double, and the validation suites (validation/)
 * check the same traced values against the closed forms in MPFR. */
#ifndef GLINT_STUDY_EXPERIMENT_H
#define GLINT_STUDY_EXPERIMENT_H

#include <stdbool.h>
#include <stdio.h>

#include "render/raytree.h"
#include "scene/scene.h"

/* The node reached from the primary ray (node 0) by following one child of
 * each listed kind in turn; NULL when the tree has no such path. */
const struct glint_raytree_node *glint_experiment_follow(const struct glint_raytree *tree,
                                                         const enum glint_ray_kind *kinds,
                                                         int steps);
/* The first child of node `parent` of the given kind, NULL if none. */
const struct glint_raytree_node *glint_experiment_child(const struct glint_raytree *tree,
                                                        int parent, enum glint_ray_kind kind);

/* ---- the prism: apex angle A (radians), faces through the apex (0, H, 0) ---- */

/* A prism of apex angle `apex` and index n in air, traced to `depth`; NULL with
 * the loader's message in err. */
struct glint_scene *glint_experiment_prism_scene(double apex, double n, int depth,
                                                 struct glint_error *err);
/* The ray meeting the first face at angle theta_i (towards the apex side). */
void glint_experiment_prism_ray(double apex, double theta_i, glint_vec3 *o, glint_vec3 *d);
/* The traced deviation (radians, towards the base positive), NaN when no ray
 * emerges from the second face; *tir: the second face reflected it totally. */
double glint_experiment_prism_deviation(const struct glint_scene *s, double apex,
                                        double theta_i, struct glint_raytree *tree, bool *tir);
/* delta = theta_i + asin(n sin(A - asin(sin theta_i / n))) - A in double; NaN
 * under total reflection at the second face. */
double glint_experiment_prism_closed(double apex, double n, double theta_i);

/* ---- the thick lens: front vertex at z = 0, axis z ----------------------------- */

struct glint_experiment_lens {
    double r1, r2, d, n; /* signed radii (biconvex: r1 > 0 > r2), thickness, index */
};

struct glint_scene *glint_experiment_lens_scene(const struct glint_experiment_lens *l, int depth,
                                                struct glint_error *err);
/* The paraxial back focal distance of the lens with index n. */
double glint_experiment_lens_bfd(const struct glint_experiment_lens *l, double n);
/* The height of the rim (the marginal ray). */
double glint_experiment_lens_rim(const struct glint_experiment_lens *l);
/* The traced axis crossing behind the back vertex of the ray parallel to the
 * axis at height h; NaN when no ray leaves the back surface towards the axis. */
double glint_experiment_lens_focus(const struct glint_scene *s, const struct glint_experiment_lens *l,
                                   double h, struct glint_raytree *tree);

/* ---- the CSV of `glint experiment NAME` ----------------------------------------- */

/* Whether NAME is an experiment of `glint experiment`: slab, prism, lens or
 * furnace (the fibre's sweep is its validation suite's). */
bool glint_experiment_known(const char *name);
/* Writes the sweep of experiment NAME to out: closed form beside traced value.
 * The furnace needs a scene (its deficit against depth); the others ignore it.
 * GLINT_EINVALID for an unknown name, GLINT_ENOMEM, or the scene's errors. */
glint_status glint_experiment_csv(const char *name, const struct glint_scene *scene, FILE *out,
                                  struct glint_error *err);

#endif
