/* glint effects SCENE: the optical effects a scene calls for, one name a line. */
#include <stddef.h>
#include <stdio.h>

#include "cli/commands.h"
#include "cli/common.h"
#include "scene/effects.h"

struct effects_opts {
    struct glint_cli_overrides ov;
};

static const struct glint_opt effects_opts[] = {
    GLINT_CLI_SIZE_DEPTH_OPTS(struct effects_opts, ov),
    GLINT_CLI_QUALITY_OPTS(struct effects_opts, ov),
};

static const struct glint_cmd_spec effects_spec = {
    .name = "effects",
    .synopsis = "usage: glint effects SCENE [--depth N] [--threshold T] [--spp N]\n",
    .about = "Prints the effects the scene calls for, one name a line, from:\n"
             "direct shadows reflection refraction fresnel absorption nested_media\n"
             "texture antialiasing adaptive_depth. The renderer does no work for the others.\n",
    GLINT_OPTS_TABLE(effects_opts),
    GLINT_CLI_SCENE_OPERAND,
};

glint_status glint_cmd_effects(int argc, char **argv)
{
    struct effects_opts o;
    struct glint_opts_result args;
    struct glint_render_settings s;
    struct glint_scene *scene = NULL;
    glint_status st;
    unsigned e;
    int i;
    glint_cli_overrides_init(&o.ov);
    st = glint_opts_parse(&effects_spec, argc, argv, &o, &args);
    if (st != GLINT_OK || args.help) return st;
    if ((st = glint_cli_load_scene(args.operands[0], &scene)) != GLINT_OK) return st;
    glint_cli_apply_overrides(scene, &o.ov, &s);
    e = glint_effects_analyze(scene, &s);
    for (i = 0; i < GLINT_EFFECT_COUNT; i++)
        if (e & (1u << i)) printf("%s\n", glint_effect_name(1u << i));
    glint_scene_destroy(scene);
    return GLINT_OK;
}
