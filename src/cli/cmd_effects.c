/* glint effects SCENE: the optical effects a scene calls for, one name a line. */
#include <stdio.h>
#include <string.h>

#include "cli/args.h"
#include "cli/commands.h"
#include "cli/common.h"
#include "scene/effects.h"

static void help(FILE *out)
{
    fprintf(out, "usage: glint effects SCENE [--depth N] [--threshold T] [--spp N]\n\n"
                 "Prints the effects the scene calls for, one name a line, from:\n"
                 "direct shadows reflection refraction fresnel absorption nested_media\n"
                 "texture antialiasing adaptive_depth. The renderer does no work for the others.\n");
}

int glint_cmd_effects(int argc, char **argv)
{
    struct glint_cli_overrides ov;
    struct glint_render_settings s;
    struct glint_scene *scene = NULL;
    const char *path = NULL;
    unsigned e;
    int i, rc;
    glint_cli_overrides_init(&ov);
    for (i = 1; i < argc; i++) {
        int r;
        if (glint_args_is_help(argv[i])) {
            help(stdout);
            return 0;
        }
        r = glint_cli_parse_override(argc, argv, &i, &ov);
        if (r < 0) return 2;
        if (r > 0) continue;
        if (argv[i][0] == '-' || path) {
            fprintf(stderr, "glint: effects: unexpected argument '%s'.\n", argv[i]);
            help(stderr);
            return 2;
        }
        path = argv[i];
    }
    if (!path) {
        help(stderr);
        return 2;
    }
    rc = glint_cli_load_scene(path, &scene);
    if (rc) return rc;
    glint_cli_apply_overrides(scene, &ov, &s);
    e = glint_effects_analyze(scene, &s);
    for (i = 0; i < GLINT_EFFECT_COUNT; i++)
        if (e & (1u << i)) printf("%s\n", glint_effect_name(1u << i));
    glint_scene_destroy(scene);
    return 0;
}
