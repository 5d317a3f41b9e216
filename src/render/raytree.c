#include "render/raytree.h"

#include <string.h>

#include "scene/effects.h"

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
    glint_tracer_destroy(&tr);
    return GLINT_OK;
}

const char *glint_raytree_kind_name(enum glint_ray_kind kind)
{
    switch (kind) {
    case GLINT_RAY_PRIMARY: return "primary";
    case GLINT_RAY_REFLECTED: return "reflected";
    case GLINT_RAY_REFRACTED: return "refracted";
    case GLINT_RAY_TIR: return "tir";
    }
    return "unknown";
}

static const char *object_kind(const struct glint_scene *scene, int object)
{
    if (object < 0) return "background";
    return glint_shape_name(scene->objects[object].shape.kind);
}

static void vec_json(FILE *out, const char *name, glint_vec3 v)
{
    fprintf(out, "\"%s\": [%.17g, %.17g, %.17g]", name, v.x, v.y, v.z);
}

void glint_raytree_write_json(FILE *out, const struct glint_scene *scene,
                              const struct glint_raytree *tree, int x, int y)
{
    int k, l;
    fprintf(out, "{\n  \"pixel\": [%d, %d],\n  \"truncated\": %s,\n  \"nodes\": [\n", x, y,
            tree->truncated ? "true" : "false");
    for (k = 0; k < tree->count; k++) {
        const struct glint_raytree_node *nd = &tree->nodes[k];
        fprintf(out, "    {\"id\": %d, \"parent\": %d, \"ray\": \"%s\", \"depth\": %d, "
                     "\"weight\": %.17g, \"hit\": %s, \"object\": %d, \"shape\": \"%s\", ",
                nd->id, nd->parent, glint_raytree_kind_name(nd->kind), nd->depth, nd->weight,
                nd->hit ? "true" : "false", nd->object, object_kind(scene, nd->object));
        if (nd->hit) {
            const struct glint_material *m =
                &scene->materials[scene->objects[nd->object].material];
            fprintf(out, "\"material\": \"%s\", \"t\": %.17g, ", m->name, nd->t);
            vec_json(out, "point", nd->point);
            fprintf(out, ", \"entering\": %s, \"n_i\": %.17g, \"n_t\": %.17g, "
                         "\"cos_theta_i\": %.17g, \"cos_theta_t\": %.17g, \"tir\": %s, "
                         "\"fresnel_r\": %.17g, \"c_reflect\": %.17g, \"c_refract\": %.17g, ",
                    nd->entering ? "true" : "false", nd->n_i, nd->n_t, nd->cos_theta_i,
                    nd->cos_theta_t, nd->tir ? "true" : "false", nd->fresnel_r, nd->c_reflect,
                    nd->c_refract);
            fprintf(out, "\"shadow_rays\": [");
            for (l = 0; l < nd->shadow_rays && l < 8; l++) {
                fprintf(out, "%s{\"light\": %d, ", l ? ", " : "", l);
                vec_json(out, "transmission", nd->light_transmission[l]);
                fprintf(out, "}");
            }
            fprintf(out, "], ");
        }
        vec_json(out, "origin", nd->origin);
        fprintf(out, ", ");
        vec_json(out, "direction", nd->dir);
        fprintf(out, ", ");
        vec_json(out, "color", nd->color);
        fprintf(out, "}%s\n", k + 1 < tree->count ? "," : "");
    }
    fprintf(out, "  ]\n}\n");
}

void glint_raytree_write_dot(FILE *out, const struct glint_scene *scene,
                             const struct glint_raytree *tree, int x, int y)
{
    int k, l;
    fprintf(out, "digraph raytree {\n  label=\"glint ray tree, pixel %d,%d\";\n"
                 "  node [shape=box, fontsize=10];\n  eye [shape=circle, label=\"eye\"];\n",
            x, y);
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
