/* Helpers shared by the effects tests: scene files by name, a tracer configured
 * like a render, single rays with a recorded ray tree. */
#ifndef GLINT_TEST_FX_UTIL_H
#define GLINT_TEST_FX_UTIL_H

#include <stdio.h>
#include <stdlib.h>
#include <string.h>

#include "render/render.h"
#include "render/tracer.h"
#include "scene/effects.h"
#include "scene/scene.h"

#define FX_TREE_CAPACITY 4096

/* The source tree: $GLINT_SOURCE_ROOT (set by ctest) or the configured root. */
static inline const char *fx_source_root(void)
{
    const char *r = getenv("GLINT_SOURCE_ROOT");
    return r && *r ? r : GLINT_SOURCE_ROOT;
}

/* Loads scenes/<name>; fails the test with the loader's message otherwise. */
static inline struct glint_scene *fx_load(const char *name)
{
    char path[GLINT_PATH_MAX];
    struct glint_scene *s = NULL;
    struct glint_error err;
    glint_error_clear(&err);
    snprintf(path, sizeof path, "%s/scenes/%s", fx_source_root(), name);
    if (glint_scene_load(path, &s, &err) != GLINT_OK) {
        fprintf(stderr, "%s\n", err.message);
        return NULL;
    }
    return s;
}

/* A tracer for the scene's own settings (size and depth as in the file) with the
 * analysed effect mask, as glint_render builds it. */
static inline int fx_tracer(const struct glint_scene *s, const struct glint_render_settings *st,
                            struct glint_tracer *tr)
{
    struct glint_error err;
    glint_error_clear(&err);
    if (glint_tracer_init(tr, s, st, glint_effects_analyze(s, st), GLINT_TRACER_ACCEL_AUTO, &err) != GLINT_OK) {
        fprintf(stderr, "%s\n", err.message);
        return 0;
    }
    return 1;
}

/* Traces one ray from o along unit d, starting in the media at o, recording the ray
 * tree into tree (nodes owned by the caller, FX_TREE_CAPACITY of them). */
static inline glint_vec3 fx_trace(const struct glint_tracer *tr, glint_vec3 o, glint_vec3 d,
                                  struct glint_raytree *tree, struct glint_raytree_node *nodes,
                                  struct glint_stats *stats)
{
    struct glint_trace_ctx ctx;
    struct glint_medium_stack media;
    glint_vec3 c;
    memset(&ctx, 0, sizeof ctx);
    if (tree) {
        tree->nodes = nodes;
        tree->capacity = FX_TREE_CAPACITY;
        tree->count = 0;
        tree->truncated = 0;
        ctx.tree = tree;
    }
    if (glint_media_at(tr->scene, o, &media, NULL) != GLINT_OK) media.count = 0;
    c = glint_tracer_trace_ray(tr, &ctx, o, d, &media);
    if (stats) *stats = ctx.stats;
    return c;
}

#endif
