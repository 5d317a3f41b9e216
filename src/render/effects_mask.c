/* glint effects mask (see effects_mask.h). */
#include "render/effects_mask.h"

#include <math.h>
#include <stdlib.h>

#include "util/vec3.h"

glint_status glint_effects_mask_init(struct glint_effects_mask *m, struct glint_error *err)
{
    m->tree.nodes = calloc(GLINT_MASK_TREE_NODES, sizeof *m->tree.nodes);
    m->tree.capacity = GLINT_MASK_TREE_NODES;
    m->tree.count = 0;
    m->path = calloc(GLINT_MASK_TREE_NODES, sizeof *m->path);
    if (m->tree.nodes == NULL || m->path == NULL) {
        glint_effects_mask_destroy(m);
        return glint_error_set(err, GLINT_ENOMEM, "Not enough memory for the effects mask.");
    }
    return GLINT_OK;
}

void glint_effects_mask_destroy(struct glint_effects_mask *m)
{
    free(m->tree.nodes);
    free(m->path);
    m->tree.nodes = NULL;
    m->path = NULL;
}

void glint_effects_mask_start(struct glint_effects_mask *m, struct glint_trace_ctx *ctx)
{
    m->tree.count = 0;
    m->tree.truncated = 0;
    m->beer_evals = ctx->stats.beer_evals;
    m->depth_limited = ctx->stats.depth_limited;
    ctx->tree = &m->tree;
}

/* What the lights did at one hit: a light cast and given 0 was blocked, one given
 * less than 1 in some channel came through glass or an absorbing medium. Lights
 * past the eighth are not recorded (raytree.h). */
static unsigned shadow_bits(const struct glint_raytree_node *n)
{
    unsigned bits = 0;
    int k, lit = 0, recorded = n->shadow_rays < 8 ? n->shadow_rays : 8;
    for (k = 0; k < 8; k++) {
        glint_vec3 s = n->light_transmission[k];
        if (s.x <= 0.0 && s.y <= 0.0 && s.z <= 0.0) continue;
        lit++;
        if (s.x < 1.0 || s.y < 1.0 || s.z < 1.0) bits |= GLINT_MASK_SHADOW_GLASS;
    }
    if (lit < recorded) bits |= GLINT_MASK_SHADOW_BLOCKED;
    return bits;
}

/* The bits one node adds: the ray that reached it, the Fresnel mode at it, its lights. */
static unsigned node_bits(const struct glint_raytree *t, const struct glint_raytree_node *n,
                          const struct glint_scene *scene)
{
    unsigned bits = 0;
    if (n->kind == GLINT_RAY_REFLECTED) bits |= GLINT_MASK_REFLECTION;
    if (n->kind == GLINT_RAY_TIR) bits |= GLINT_MASK_TIR;
    if (n->kind == GLINT_RAY_REFRACTED && n->parent >= 0 && n->parent < t->count)
        bits |= t->nodes[n->parent].entering ? GLINT_MASK_REFRACT_ENTER : GLINT_MASK_REFRACT_LEAVE;
    if (!n->hit || n->object < 0) return bits;
    if (n->fresnel_r > 0.0) {
        enum glint_fresnel_mode mode = scene->materials[scene->objects[n->object].material].fresnel;
        if (mode != GLINT_FRESNEL_NONE)
            bits |= (unsigned)GLINT_MASK_FRESNEL_CONSTANT << (unsigned)(mode - GLINT_FRESNEL_CONSTANT);
    }
    return bits | shadow_bits(n);
}

/* The locus bits of node k, whose parent (recorded before it) has its path in
 * path[]; path[k] is set here. */
static unsigned locus_bits(const struct glint_raytree *t, int k, double *path,
                           const struct glint_scene *scene)
{
    const struct glint_raytree_node *n = &t->nodes[k];
    const struct glint_camera *cam = &scene->camera;
    double before = n->parent >= 0 && n->parent < k ? path[n->parent] : 0.0;
    double cos_i, sin_i;
    unsigned bits = 0;
    path[k] = before + (n->hit ? n->t : 0.0);
    if (!n->hit) return 0;
    cos_i = fabs(n->cos_theta_i);
    sin_i = sqrt(fmax(0.0, 1.0 - cos_i * cos_i));
    if (cos_i < GLINT_MASK_GRAZING_COS) bits |= GLINT_MASK_GRAZING;
    if (n->n_i > n->n_t && fabs(n->n_i * sin_i / n->n_t - 1.0) < GLINT_MASK_NEAR_CRITICAL_REL)
        bits |= GLINT_MASK_NEAR_CRITICAL;
    if (path[k] > GLINT_MASK_FAR_FACTOR * glint_vec3_length(glint_vec3_sub(cam->look_at, cam->position)))
        bits |= GLINT_MASK_FAR;
    return bits;
}

unsigned glint_effects_mask_finish(struct glint_effects_mask *m, const struct glint_scene *scene,
                                   struct glint_trace_ctx *ctx)
{
    unsigned bits = 0;
    int k;
    ctx->tree = NULL;
    for (k = 0; k < m->tree.count; k++)
        bits |= node_bits(&m->tree, &m->tree.nodes[k], scene) | locus_bits(&m->tree, k, m->path, scene);
    if (m->tree.truncated) bits |= GLINT_MASK_TRUNCATED;
    if (ctx->stats.beer_evals > m->beer_evals) bits |= GLINT_MASK_BEER;
    if (ctx->stats.depth_limited > m->depth_limited) bits |= GLINT_MASK_DEPTH_LIMIT;
    return bits;
}

const char *glint_mask_effect_name(unsigned bit)
{
    static const char *const names[GLINT_MASK_EFFECT_COUNT] = {
        "reflection", "refraction_entering", "refraction_leaving", "tir",
        "fresnel_constant", "fresnel_schlick", "fresnel_schlick2", "fresnel_exact",
        "absorption", "shadow_through_glass", "shadow_blocked", "depth_limit", "truncated"};
    int k;
    for (k = 0; k < GLINT_MASK_EFFECT_COUNT; k++)
        if (bit == 1u << k) return names[k];
    return NULL;
}

const char *glint_mask_locus_name(unsigned bit)
{
    if (bit == GLINT_MASK_GRAZING) return "grazing";
    if (bit == GLINT_MASK_NEAR_CRITICAL) return "near_critical";
    if (bit == GLINT_MASK_FAR) return "far";
    return NULL;
}
