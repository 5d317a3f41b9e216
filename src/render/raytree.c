#include "render/raytree.h"

#include <omp.h>
#include <stdlib.h>
#include <string.h>

#include "scene/effects.h"
#include "util/json.h"
#include "util/names.h"

glint_status glint_raytree_trace(const struct glint_scene *scene,
                                 const struct glint_render_settings *settings, int x, int y,
                                 struct glint_raytree *tree, struct glint_error *err)
{
    struct glint_tracer tr;
    struct glint_trace_ctx ctx;
    glint_status st;
    if (x < 0 || y < 0 || x >= settings->width || y >= settings->height)
        return glint_error_set(err, GLINT_EUSAGE,
                               "The pixel %d,%d is outside the %d x %d image.", x, y,
                               settings->width, settings->height);
    st = glint_tracer_init(&tr, scene, settings, glint_effects_analyze(scene, settings),
                           GLINT_TRACER_ACCEL_AUTO, err);
    if (st != GLINT_OK) return st;
    memset(&ctx, 0, sizeof ctx);
    tree->count = 0;
    tree->truncated = 0;
    ctx.tree = tree;
    (void)glint_tracer_pixel_sample(&tr, &ctx, x, y, 0.5, 0.5);
    tree->dropped_depth = ctx.stats.dropped_depth;
    tree->dropped_threshold = ctx.stats.dropped_threshold;
    glint_tracer_destroy(&tr);
    return GLINT_OK;
}

glint_status glint_raytree_trace_ray(const struct glint_scene *scene,
                                     const struct glint_render_settings *settings,
                                     glint_vec3 origin, glint_vec3 dir,
                                     struct glint_raytree *tree, struct glint_error *err)
{
    struct glint_tracer tr;
    struct glint_trace_ctx ctx;
    struct glint_medium_stack media;
    glint_status st = glint_media_at(scene, origin, &media, err);
    if (st != GLINT_OK) return st;
    st = glint_tracer_init(&tr, scene, settings, glint_effects_analyze(scene, settings),
                           GLINT_TRACER_ACCEL_AUTO, err);
    if (st != GLINT_OK) return st;
    memset(&ctx, 0, sizeof ctx);
    tree->count = 0;
    tree->truncated = 0;
    ctx.tree = tree;
    (void)glint_tracer_trace_ray(&tr, &ctx, origin, dir, &media);
    tree->dropped_depth = ctx.stats.dropped_depth;
    tree->dropped_threshold = ctx.stats.dropped_threshold;
    glint_tracer_destroy(&tr);
    return GLINT_OK;
}

/* The ray kinds as the JSON and DOT trees name them. */
static const struct glint_name ray_kinds[] = {{GLINT_RAY_PRIMARY, "primary"},
                                              {GLINT_RAY_REFLECTED, "reflected"},
                                              {GLINT_RAY_REFRACTED, "refracted"},
                                              {GLINT_RAY_TIR, "tir"}};

const char *glint_raytree_kind_name(enum glint_ray_kind kind)
{
    return glint_names_name(ray_kinds, GLINT_NAMES_COUNT(ray_kinds), (int)kind, "unknown");
}

static const char *object_kind(const struct glint_scene *scene, int object)
{
    if (object < 0) return "background";
    return glint_shape_name(scene->objects[object].shape.kind);
}

static json_t *vec_json(glint_vec3 v)
{
    return json_pack("[o, o, o]", glint_json_number(v.x), glint_json_number(v.y),
                     glint_json_number(v.z));
}

/* What a node that hit something adds: the surface, the indices and the Fresnel
 * split, and the shadow rays with their transmission. 0 on success. */
static int hit_json(json_t *o, const struct glint_scene *scene,
                    const struct glint_raytree_node *nd)
{
    const struct glint_material *m = &scene->materials[scene->objects[nd->object].material];
    json_t *shadows = json_array();
    int l, bad = shadows == NULL;
    for (l = 0; l < nd->shadow_rays && l < 8 && !bad; l++)
        bad = json_array_append_new(shadows, json_pack("{s:i, s:o}", "light", l, "transmission",
                                                       vec_json(nd->light_transmission[l])));
    if (bad) {
        json_decref(shadows);
        return -1;
    }
    return json_object_update_new(
        o, json_pack("{s:s, s:o, s:o, s:b, s:o, s:o, s:o, s:o, s:b, s:o, s:o, s:o, s:o}",
                     "material", m->name, "t", glint_json_number(nd->t), "point",
                     vec_json(nd->point), "entering", nd->entering, "n_i",
                     glint_json_number(nd->n_i), "n_t", glint_json_number(nd->n_t),
                     "cos_theta_i", glint_json_number(nd->cos_theta_i), "cos_theta_t",
                     glint_json_number(nd->cos_theta_t), "tir", nd->tir, "fresnel_r",
                     glint_json_number(nd->fresnel_r), "c_reflect",
                     glint_json_number(nd->c_reflect), "c_refract",
                     glint_json_number(nd->c_refract), "shadow_rays", shadows));
}

static json_t *node_json(const struct glint_scene *scene, const struct glint_raytree_node *nd)
{
    json_t *o = json_pack("{s:i, s:i, s:s, s:i, s:o, s:b, s:i, s:s}", "id", nd->id, "parent",
                          nd->parent, "ray", glint_raytree_kind_name(nd->kind), "depth",
                          nd->depth, "weight", glint_json_number(nd->weight), "hit", nd->hit,
                          "object", nd->object, "shape", object_kind(scene, nd->object));
    if (o != NULL && ((nd->hit && hit_json(o, scene, nd) != 0) ||
                      json_object_update_new(o, json_pack("{s:o, s:o, s:o}", "origin",
                                                          vec_json(nd->origin), "direction",
                                                          vec_json(nd->dir), "color",
                                                          vec_json(nd->color))) != 0)) {
        json_decref(o);
        o = NULL;
    }
    return o;
}

glint_status glint_raytree_write_json(FILE *out, const struct glint_scene *scene,
                                      const struct glint_raytree *tree,
                                      const struct glint_raytree_source *src,
                                      struct glint_error *err)
{
    json_t *nodes = json_array(), *root = NULL;
    glint_status st;
    int k, bad = nodes == NULL;
    for (k = 0; k < tree->count && !bad; k++)
        bad = json_array_append_new(nodes, node_json(scene, &tree->nodes[k])) != 0;
    if (!bad && src->is_ray)
        root = json_pack("{s:{s:o, s:o}, s:b, s:{s:o, s:o}, s:O}", "ray", "origin",
                         vec_json(src->origin), "direction", vec_json(src->dir), "truncated",
                         tree->truncated, "dropped_weight", "depth_limit",
                         glint_json_number(tree->dropped_depth), "threshold",
                         glint_json_number(tree->dropped_threshold), "nodes", nodes);
    else if (!bad)
        root = json_pack("{s:[i, i], s:b, s:{s:o, s:o}, s:O}", "pixel", src->x, src->y,
                         "truncated", tree->truncated, "dropped_weight", "depth_limit",
                         glint_json_number(tree->dropped_depth), "threshold",
                         glint_json_number(tree->dropped_threshold), "nodes", nodes);
    st = glint_json_write_stream(out, root, "the ray tree", err);
    json_decref(root);
    json_decref(nodes);
    return st;
}

void glint_raytree_write_dot(FILE *out, const struct glint_scene *scene,
                             const struct glint_raytree *tree,
                             const struct glint_raytree_source *src)
{
    int k, l;
    if (src->is_ray)
        fprintf(out, "digraph raytree {\n  label=\"glint ray tree, ray from %.17g,%.17g,%.17g "
                     "along %.17g,%.17g,%.17g\";\n",
                src->origin.x, src->origin.y, src->origin.z, src->dir.x, src->dir.y, src->dir.z);
    else
        fprintf(out, "digraph raytree {\n  label=\"glint ray tree, pixel %d,%d\";\n", src->x,
                src->y);
    fprintf(out, "  node [shape=box, fontsize=10];\n  eye [shape=circle, label=\"eye\"];\n");
    for (k = 0; k < tree->count; k++) {
        const struct glint_raytree_node *nd = &tree->nodes[k];
        if (nd->hit)
            fprintf(out, "  n%d [label=\"%s #%d (%s)\\ndepth %d  t=%.4g\\ncolor %.4g %.4g %.4g%s\"];\n",
                    nd->id, object_kind(scene, nd->object), nd->object,
                    scene->materials[scene->objects[nd->object].material].name, nd->depth, nd->t,
                    nd->color.x, nd->color.y, nd->color.z, nd->tir ? "\\nTIR" : "");
        else
            fprintf(out, "  n%d [shape=ellipse, label=\"background\\ncolor %.4g %.4g %.4g\"];\n",
                    nd->id, nd->color.x, nd->color.y, nd->color.z);
        {
            char from[32];
            if (nd->parent < 0)
                snprintf(from, sizeof from, "eye");
            else
                snprintf(from, sizeof from, "n%d", nd->parent);
            fprintf(out, "  %s -> n%d [label=\"%s w=%.3g\"%s];\n", from, nd->id,
                    glint_raytree_kind_name(nd->kind), nd->weight,
                    nd->kind == GLINT_RAY_REFRACTED ? ", color=blue"
                    : nd->kind == GLINT_RAY_PRIMARY ? ""
                                                    : ", color=red");
        }
        for (l = 0; l < nd->shadow_rays && l < 8; l++) {
            fprintf(out, "  L%d_%d [shape=diamond, label=\"light %d\"];\n", nd->id, l, l);
            fprintf(out, "  n%d -> L%d_%d [style=dashed, label=\"shadow %.3g\"];\n", nd->id,
                    nd->id, l, glint_vec3_max_component(nd->light_transmission[l]));
        }
    }
    fprintf(out, "}\n");
}

/* Ray-tree nodes per pixel for the footprints: a full binary tree of depth 12
 * (reflection + refraction at every hit); deeper trees are cut, which only shrinks
 * a footprint (the tree says truncated). */
#define RAYTREE_FOOTPRINT_NODES 8192

/* One thread's share of glint_raytree_footprints: rows by dynamic schedule. */
static int footprint_rows(const struct glint_tracer *tr, int w, int h, uint64_t *mask)
{
    struct glint_raytree tree;
    struct glint_trace_ctx ctx;
    int j, ok;
    memset(&ctx, 0, sizeof ctx);
    tree.capacity = RAYTREE_FOOTPRINT_NODES;
    tree.nodes = malloc((size_t)tree.capacity * sizeof *tree.nodes);
    ok = tree.nodes != NULL;
    ctx.tree = &tree;
    /* every thread must reach the worksharing loop, so one without its tree still
     * takes part, doing nothing, and reports failure after it */
#pragma omp for schedule(dynamic, 1)
    for (j = 0; j < h; j++) {
        int i, k;
        for (i = 0; i < w && ok; i++) {
            uint64_t m = 0;
            tree.count = 0;
            tree.truncated = 0;
            (void)glint_tracer_pixel_sample(tr, &ctx, i, j, 0.5, 0.5);
            for (k = 0; k < tree.count; k++) {
                int o = tree.nodes[k].object;
                if (tree.nodes[k].hit && o >= 0 && o < GLINT_RAYTREE_FOOTPRINT_OBJECTS)
                    m |= (uint64_t)1 << o;
            }
            mask[(size_t)j * (size_t)w + (size_t)i] = m;
        }
    }
    free(tree.nodes);
    return ok ? 0 : -1;
}

glint_status glint_raytree_footprints(const struct glint_scene *scene,
                                      const struct glint_render_settings *settings,
                                      int threads, uint64_t **mask, struct glint_error *err)
{
    struct glint_tracer tr;
    const int w = settings->width, h = settings->height;
    int failed = 0;
    glint_status st;
    *mask = NULL;
    st = glint_tracer_init(&tr, scene, settings, glint_effects_analyze(scene, settings),
                           GLINT_TRACER_ACCEL_AUTO, err);
    if (st != GLINT_OK) return st;
    *mask = calloc((size_t)w * (size_t)h, sizeof **mask);
    if (*mask == NULL) {
        glint_tracer_destroy(&tr);
        return glint_error_set(err, GLINT_ENOMEM, "Out of memory for the ray-tree footprints.");
    }
    if (threads <= 0) threads = omp_get_num_procs();
#pragma omp parallel num_threads(threads)
    {
        if (footprint_rows(&tr, w, h, *mask) != 0) {
#pragma omp atomic write
            failed = 1;
        }
    }
    glint_tracer_destroy(&tr);
    if (failed) {
        free(*mask);
        *mask = NULL;
        return glint_error_set(err, GLINT_ENOMEM, "Out of memory for the ray trees of the footprints.");
    }
    return GLINT_OK;
}
