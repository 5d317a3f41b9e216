#include "cli/common.h"

#include <math.h>
#include <stdio.h>
#include <string.h>

#include "cli/args.h"
#include "scene/effects.h"

void glint_cli_overrides_init(struct glint_cli_overrides *o)
{
    o->width = o->height = o->depth = o->spp = -1;
    o->threshold = NAN;
}

int glint_cli_parse_override(int argc, char **argv, int *i, struct glint_cli_overrides *o)
{
    const char *a = argv[*i];
    const char *v;
    if (strcmp(a, "--width") && strcmp(a, "--height") && strcmp(a, "--depth") &&
        strcmp(a, "--threshold") && strcmp(a, "--spp"))
        return 0;
    v = glint_args_value(argc, argv, i);
    if (v == NULL) return -1;
    if (!strcmp(a, "--width")) return glint_args_int(a, v, 1, 65536, &o->width) ? -1 : 1;
    if (!strcmp(a, "--height")) return glint_args_int(a, v, 1, 65536, &o->height) ? -1 : 1;
    if (!strcmp(a, "--depth")) return glint_args_int(a, v, 0, 64, &o->depth) ? -1 : 1;
    if (!strcmp(a, "--spp")) return glint_args_int(a, v, 1, 4096, &o->spp) ? -1 : 1;
    if (glint_args_double(a, v, &o->threshold)) return -1;
    if (o->threshold < 0.0 || o->threshold > 1.0) {
        fprintf(stderr, "glint: --threshold must be in [0, 1], got %s.\n", v);
        return -1;
    }
    return 1;
}

void glint_cli_apply_overrides(const struct glint_scene *scene,
                               const struct glint_cli_overrides *o,
                               struct glint_render_settings *out)
{
    *out = scene->settings;
    if (o->width > 0) out->width = o->width;
    if (o->height > 0) out->height = o->height;
    if (o->depth >= 0) out->max_depth = o->depth;
    if (o->spp > 0) out->spp = o->spp;
    if (!isnan(o->threshold)) out->threshold = o->threshold;
}

int glint_cli_load_scene(const char *path, struct glint_scene **scene)
{
    struct glint_error err;
    glint_status st;
    glint_error_clear(&err);
    st = glint_scene_load(path, scene, &err);
    if (st != GLINT_OK) {
        fprintf(stderr, "glint: %s\n", err.message);
        return (int)st;
    }
    /* geometry the medium stack cannot represent (crossing transparent surfaces) */
    st = glint_effects_check_media(*scene, &err);
    if (st != GLINT_OK) {
        fprintf(stderr, "glint: %s\n", err.message);
        glint_scene_destroy(*scene);
        *scene = NULL;
        return (int)st;
    }
    return 0;
}
