/* glint CLI: pieces shared by the commands that take a scene. */
#ifndef GLINT_CLI_COMMON_H
#define GLINT_CLI_COMMON_H

#include "scene/scene.h"

/* Render overrides from the command line; a field < 0 (or NaN for threshold) means
 * "keep the scene's value". */
struct glint_cli_overrides {
    int width, height, depth, spp;
    double threshold;
};

void glint_cli_overrides_init(struct glint_cli_overrides *o);

/* If argv[*i] is one of --width --height --depth --threshold --spp, parses its value,
 * advances *i and returns 1; returns -1 after printing a message for a bad value,
 * and 0 if argv[*i] is not one of them. */
int glint_cli_parse_override(int argc, char **argv, int *i, struct glint_cli_overrides *o);

/* The scene's settings with the overrides applied. */
void glint_cli_apply_overrides(const struct glint_scene *scene,
                               const struct glint_cli_overrides *o,
                               struct glint_render_settings *out);

/* Loads a scene, printing "glint: <message>" on failure. Returns an exit code. */
int glint_cli_load_scene(const char *path, struct glint_scene **scene);

#endif
