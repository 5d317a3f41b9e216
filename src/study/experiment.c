/* glint study: the optics experiments' scenes, probes and CSV sweeps (see
 * experiment.h). The closed forms here are in double, for the CSV; the
 * validation suites check the traced values against MPFR. */
#define _POSIX_C_SOURCE 200809L
#include "study/experiment.h"

#include <math.h>
#include <stdlib.h>
#include <string.h>

#include "glint/scene.h"
#include "render/render.h"

/* The prism's apex height and the height where every ray enters the first
 * face: from there every ray, emergent or not, reaches the second face above
 * the base (the validation's prism suite relies on it). */
#define XP_PRISM_H 2.0
#define XP_PRISM_ENTRY_Y 1.2
/* The slab: x and z in [-2, 2], y in [-t/2, t/2], t = 1; rays enter its top
 * face at x = -1.9, so even the most displaced exit (89 deg, n = 1.33) stays
 * on the far face. */
#define XP_SLAB_ENTRY_X (-1.9)
/* Ray tree capacity of the sweeps: the deepest of them (depth 8, the slab)
 * keeps a few hundred nodes. */
#define XP_TREE_NODES 4096

const struct glint_raytree_node *glint_experiment_child(const struct glint_raytree *tree,
                                                        int parent, enum glint_ray_kind kind)
{
    int j;
    for (j = 0; j < tree->count; j++)
        if (tree->nodes[j].parent == parent && tree->nodes[j].kind == kind) return &tree->nodes[j];
    return NULL;
}

const struct glint_raytree_node *glint_experiment_follow(const struct glint_raytree *tree,
                                                         const enum glint_ray_kind *kinds,
                                                         int steps)
{
    const struct glint_raytree_node *at = tree->count > 0 ? &tree->nodes[0] : NULL;
    int s;
    for (s = 0; s < steps && at; s++) at = glint_experiment_child(tree, at->id, kinds[s]);
    return at;
}

static struct glint_scene *load_text(const char *text, const char *name, struct glint_error *err)
{
    struct glint_scene *s = NULL;
    if (glint_scene_load_string(text, strlen(text), name, &s, err) != GLINT_OK) return NULL;
    return s;
}

/* ---- prism ---------------------------------------------------------------------- */

struct glint_scene *glint_experiment_prism_scene(double apex, double n, int depth,
                                                 struct glint_error *err)
{
    char text[1536];
    double c = cos(apex / 2), s = sin(apex / 2);
    snprintf(text, sizeof text,
             "render: {max_depth: %d, threshold: 0}\n"
             "camera: {position: [0, 1, -10], look_at: [0, 1, 0], up: [0, 1, 0], fov_deg: 40}\n"
             "background: [0, 0, 0]\nlights: []\n"
             "materials:\n  glass: {refract: 1, ior: %.17g, fresnel: exact}\n"
             "objects:\n  - intersection:\n"
             "      - {plane: {normal: [%.17g, %.17g, 0], offset: %.17g}}\n"
             "      - {plane: {normal: [%.17g, %.17g, 0], offset: %.17g}}\n"
             "      - {box: {min: [-3, 0, -2], max: [3, %.17g, 2]}}\n"
             "    material: glass\n",
             depth, n, -c, s, s * XP_PRISM_H, c, s, s * XP_PRISM_H, XP_PRISM_H + 1.0);
    return load_text(text, "prism", err);
}

void glint_experiment_prism_ray(double apex, double theta_i, glint_vec3 *o, glint_vec3 *d)
{
    double c = cos(apex / 2), s = sin(apex / 2);
    glint_vec3 into = glint_vec3_make(c, -s, 0.0), up = glint_vec3_make(s, c, 0.0);
    glint_vec3 p = glint_vec3_make(-s / c * (XP_PRISM_H - XP_PRISM_ENTRY_Y), XP_PRISM_ENTRY_Y, 0.0);
    *d = glint_vec3_normalize(
        glint_vec3_add(glint_vec3_scale(into, cos(theta_i)), glint_vec3_scale(up, sin(theta_i))));
    *o = glint_vec3_madd(p, *d, -1.0);
}

double glint_experiment_prism_deviation(const struct glint_scene *s, double apex,
                                        double theta_i, struct glint_raytree *tree, bool *tir)
{
    static const enum glint_ray_kind path[2] = {GLINT_RAY_REFRACTED, GLINT_RAY_REFRACTED};
    const struct glint_raytree_node *inside, *x;
    glint_vec3 o, d, cr;
    struct glint_error e;
    glint_experiment_prism_ray(apex, theta_i, &o, &d);
    *tir = false;
    if (glint_raytree_trace_ray(s, &s->settings, o, d, tree, &e) != GLINT_OK) return NAN;
    inside = glint_experiment_follow(tree, path, 1);
    *tir = inside && glint_experiment_child(tree, inside->id, GLINT_RAY_TIR) != NULL;
    x = glint_experiment_follow(tree, path, 2);
    if (!x) return NAN;
    cr = glint_vec3_cross(d, x->dir);
    return atan2(-cr.z, glint_vec3_dot(d, x->dir));
}

double glint_experiment_prism_closed(double apex, double n, double theta_i)
{
    double t2 = apex - asin(sin(theta_i) / n), x = n * sin(t2);
    return fabs(x) > 1.0 ? (double)NAN : theta_i + asin(x) - apex;
}

/* ---- thick lens ------------------------------------------------------------------ */

struct glint_scene *glint_experiment_lens_scene(const struct glint_experiment_lens *l, int depth,
                                                struct glint_error *err)
{
    char text[1024];
    snprintf(text, sizeof text,
             "render: {max_depth: %d, threshold: 0}\n"
             "camera: {position: [0, 0, -30], look_at: [0, 0, 0], up: [0, 1, 0], fov_deg: 20}\n"
             "background: [0, 0, 0]\nlights: []\n"
             "materials:\n  glass: {refract: 1, ior: %.17g, fresnel: exact}\n"
             "objects:\n  - intersection:\n"
             "      - {sphere: {center: [0, 0, %.17g], radius: %.17g}}\n"
             "      - {sphere: {center: [0, 0, %.17g], radius: %.17g}}\n"
             "    material: glass\n",
             depth, l->n, l->r1, l->r1, l->d + l->r2, -l->r2);
    return load_text(text, "lens", err);
}

double glint_experiment_lens_bfd(const struct glint_experiment_lens *l, double n)
{
    /* 1/f = (n - 1)[1/R1 - 1/R2 + (n - 1) d / (n R1 R2)], BFD = f (1 - (n - 1) d / (n R1)) */
    double inv_f = (n - 1.0) * (1.0 / l->r1 - 1.0 / l->r2 + (n - 1.0) * l->d / (n * l->r1 * l->r2));
    return (1.0 - (n - 1.0) * l->d / (n * l->r1)) / inv_f;
}

double glint_experiment_lens_rim(const struct glint_experiment_lens *l)
{
    /* spheres about z = r1 and z = c2 = d + r2: the rim plane from
     * r1^2 - (z - r1)^2 = r2^2 - (z - c2)^2 */
    double c2 = l->d + l->r2;
    double z = (c2 * c2 - l->r2 * l->r2) / (2.0 * (c2 - l->r1));
    return sqrt(l->r1 * l->r1 - (z - l->r1) * (z - l->r1));
}

double glint_experiment_lens_focus(const struct glint_scene *s, const struct glint_experiment_lens *l,
                                   double h, struct glint_raytree *tree)
{
    static const enum glint_ray_kind path[2] = {GLINT_RAY_REFRACTED, GLINT_RAY_REFRACTED};
    const struct glint_raytree_node *x;
    struct glint_error e;
    glint_vec3 o = glint_vec3_make(0.0, h, -1.0), d = glint_vec3_make(0.0, 0.0, 1.0);
    if (glint_raytree_trace_ray(s, &s->settings, o, d, tree, &e) != GLINT_OK) return NAN;
    x = glint_experiment_follow(tree, path, 2);
    if (!x || x->hit || !(x->dir.y < 0.0)) return NAN;
    return x->origin.z - x->origin.y * (x->dir.z / x->dir.y) - l->d;
}

/* ---- the sweeps -------------------------------------------------------------------- */

/* The slab: t = 1, n = 1.5; d = t sin(theta_i - theta_t) / cos(theta_t) against
 * the distance between the incident line and the traced exit ray's. */
static glint_status slab_csv(FILE *out, struct glint_raytree *tree, struct glint_error *err)
{
    static const double ns[] = {1.33, 1.5, 2.42};
    static const enum glint_ray_kind path[2] = {GLINT_RAY_REFRACTED, GLINT_RAY_REFRACTED};
    size_t m;
    fprintf(out, "n,theta_i_deg,d_closed_form,d_traced\n");
    for (m = 0; m < sizeof ns / sizeof ns[0]; m++) {
        char text[1024];
        struct glint_scene *s;
        int deg;
        snprintf(text, sizeof text,
                 "render: {max_depth: 4, threshold: 0}\n"
                 "camera: {position: [0, 5, -10], look_at: [0, 0, 0], up: [0, 1, 0], fov_deg: 40}\n"
                 "background: [0, 0, 0]\nlights: []\n"
                 "materials:\n  glass: {refract: 1, ior: %.17g, fresnel: exact}\n"
                 "objects:\n  - {box: {min: [-2, -0.5, -2], max: [2, 0.5, 2]}, material: glass}\n",
                 ns[m]);
        if ((s = load_text(text, "slab", err)) == NULL) return GLINT_EINVALID;
        for (deg = 0; deg <= 89; deg++) {
            double th = deg * (GLINT_PI / 180.0), tt = asin(sin(th) / ns[m]), dm = NAN;
            glint_vec3 d = glint_vec3_make(sin(th), -cos(th), 0.0);
            glint_vec3 o = glint_vec3_madd(glint_vec3_make(XP_SLAB_ENTRY_X, 0.5, 0.0), d, -1.0);
            const struct glint_raytree_node *x = NULL;
            struct glint_error e;
            if (glint_raytree_trace_ray(s, &s->settings, o, d, tree, &e) == GLINT_OK)
                x = glint_experiment_follow(tree, path, 2);
            if (x) dm = glint_vec3_length(glint_vec3_cross(glint_vec3_sub(x->origin, o), d));
            fprintf(out, "%.17g,%d,%.17g,%.17g\n", ns[m], deg, sin(th - tt) / cos(tt), dm);
        }
        glint_scene_destroy(s);
    }
    return GLINT_OK;
}

static glint_status prism_csv(FILE *out, struct glint_raytree *tree, struct glint_error *err)
{
    static const double cases[][2] = {{60, 1.33}, {60, 1.5}, {60, 1.7}, {30, 2.42}};
    size_t k;
    fprintf(out, "apex_deg,n,theta_i_deg,deviation_closed_form_deg,deviation_traced_deg\n");
    for (k = 0; k < sizeof cases / sizeof cases[0]; k++) {
        double apex = cases[k][0] * (GLINT_PI / 180.0);
        struct glint_scene *s = glint_experiment_prism_scene(apex, cases[k][1], 6, err);
        int deg;
        if (!s) return GLINT_EINVALID;
        for (deg = 1; deg <= 89; deg++) {
            double th = deg * (GLINT_PI / 180.0);
            bool tir;
            double got = glint_experiment_prism_deviation(s, apex, th, tree, &tir);
            fprintf(out, "%.17g,%.17g,%d,%.17g,%.17g\n", cases[k][0], cases[k][1], deg,
                    glint_experiment_prism_closed(apex, cases[k][1], th) * (180.0 / GLINT_PI),
                    got * (180.0 / GLINT_PI));
        }
        glint_scene_destroy(s);
    }
    return GLINT_OK;
}

static glint_status lens_csv(FILE *out, struct glint_raytree *tree, struct glint_error *err)
{
    static const struct glint_experiment_lens lenses[] = {
        {10.0, -10.0, 2.0, 1.5}, {5.0, -20.0, 1.5, 1.7}, {8.0, -12.0, 2.5, 1.33}};
    size_t k;
    fprintf(out, "r1,r2,d,n,h,bfd_paraxial,focus_traced\n");
    for (k = 0; k < sizeof lenses / sizeof lenses[0]; k++) {
        const struct glint_experiment_lens *l = &lenses[k];
        struct glint_scene *s = glint_experiment_lens_scene(l, 4, err);
        double rim = glint_experiment_lens_rim(l);
        int j;
        if (!s) return GLINT_EINVALID;
        for (j = 1; j <= 64; j++) {
            double h = rim * (1.0 - 1e-6) * j / 64.0; /* to just inside the rim */
            fprintf(out, "%.17g,%.17g,%.17g,%.17g,%.17g,%.17g,%.17g\n", l->r1, l->r2, l->d, l->n, h,
                    glint_experiment_lens_bfd(l, l->n), glint_experiment_lens_focus(s, l, h, tree));
        }
        glint_scene_destroy(s);
    }
    return GLINT_OK;
}

/* The scene's energy deficit against depth: the mean of 1 - pixel / B (B its
 * background's red) and the mean weight the depth limit cut, at depths 0..16
 * and the scene's own threshold. In a white furnace the two agree. */
static glint_status furnace_csv(FILE *out, const struct glint_scene *scene,
                                struct glint_error *err)
{
    struct glint_render_options opt;
    int depth;
    double b = scene ? scene->background.x : 0.0;
    if (!scene || !(b > 0.0))
        return glint_error_set(err, GLINT_EINVALID,
                               "the furnace experiment needs a scene with a background "
                               "brighter than 0 (glint experiment furnace SCENE).");
    fprintf(out, "depth,threshold,mean_deficit,mean_dropped_weight\n");
    for (depth = 0; depth <= 16; depth++) {
        struct glint_image img;
        struct glint_stats st;
        double sum = 0.0, n;
        size_t k;
        glint_render_options_init(&opt, scene);
        opt.settings.max_depth = depth;
        glint_status rs = glint_render(scene, &opt, &img, &st, err);
        if (rs != GLINT_OK) return rs;
        n = (double)img.width * img.height;
        for (k = 0; k < (size_t)n; k++) sum += 1.0 - (double)img.rgb[3 * k] / b;
        fprintf(out, "%d,%.17g,%.17g,%.17g\n", depth, opt.settings.threshold, sum / n,
                (st.dropped_depth + st.dropped_threshold) / n);
        glint_image_destroy(&img);
    }
    return GLINT_OK;
}

bool glint_experiment_known(const char *name)
{
    return strcmp(name, "slab") == 0 || strcmp(name, "prism") == 0 || strcmp(name, "lens") == 0 ||
           strcmp(name, "furnace") == 0;
}

glint_status glint_experiment_csv(const char *name, const struct glint_scene *scene, FILE *out,
                                  struct glint_error *err)
{
    struct glint_raytree tree;
    glint_status st;
    if (strcmp(name, "furnace") == 0) return furnace_csv(out, scene, err);
    if (!glint_experiment_known(name))
        return glint_error_set(err, GLINT_EINVALID,
                               "unknown experiment '%s' (slab, prism, lens or furnace).", name);
    tree.capacity = XP_TREE_NODES;
    tree.count = 0;
    tree.nodes = malloc(XP_TREE_NODES * sizeof *tree.nodes);
    if (!tree.nodes) return glint_error_set(err, GLINT_ENOMEM, "out of memory.");
    st = strcmp(name, "slab") == 0    ? slab_csv(out, &tree, err)
         : strcmp(name, "prism") == 0 ? prism_csv(out, &tree, err)
                                      : lens_csv(out, &tree, err);
    free(tree.nodes);
    return st;
}
