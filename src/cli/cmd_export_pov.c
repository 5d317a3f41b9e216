/* glint export-pov: writes a scene as POV-Ray 3.7 SDL (stdout, or a file
 * written atomically), with every deviation from glint's model on stderr. */
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

#include "cli/args.h"
#include "cli/commands.h"
#include "povray/export.h"
#include "scene/scene.h"
#include "util/fileio.h"

static void usage(FILE *out)
{
    fprintf(out,
            "usage: glint export-pov SCENE [-o OUT.pov] [--width W --height H] [--depth N]\n"
            "\n"
            "Writes SCENE as a POV-Ray 3.7 scene that computes glint's model: linear colours\n"
            "(assumed_gamma 1), max_trace_level = depth + 1, the same camera rays, and the\n"
            "material mapping of docs/povray-mapping.md. Where POV-Ray cannot compute what\n"
            "glint does, the nearest equivalent is written and a warning names the deviation.\n"
            "Render the result with:\n"
            "  povray +IOUT.pov +OOUT.png +WW +HH -D -A +FN16 File_Gamma=1.0\n"
            "\n"
            "options:\n"
            "  -o OUT.pov        write to this file (atomically) instead of stdout\n"
            "  --width W         image width (default: the scene's)\n"
            "  --height H        image height (default: the scene's)\n"
            "  --depth N         glint max_depth (default: the scene's)\n"
            "  -h, --help        this text\n"
            "\n"
            "exit codes: 0 success, 2 usage error, 3 invalid scene, 4 I/O error\n");
}

static void print_deviations(const struct glint_povray_deviations *dev)
{
    int i;
    for (i = 0; i < dev->count; i++)
        fprintf(stderr, "glint: %s: %s: %s\n",
                dev->items[i].severity == GLINT_POVRAY_APPROX ? "warning" : "note",
                dev->items[i].id, dev->items[i].text);
    if (dev->dropped > 0)
        fprintf(stderr, "glint: warning: %d more deviations were not listed.\n", dev->dropped);
}

int glint_cmd_export_pov(int argc, char **argv)
{
    const char *scene_path = NULL, *out_path = NULL;
    int width = 0, height = 0, depth = -1, i;
    struct glint_scene *scene = NULL;
    struct glint_render_settings settings;
    struct glint_povray_deviations dev;
    struct glint_error err;
    glint_status st;
    char *text = NULL;
    size_t len = 0;

    glint_error_clear(&err);
    for (i = 1; i < argc; i++) {
        const char *a = argv[i], *v;
        if (glint_args_is_help(a)) {
            usage(stdout);
            return 0;
        } else if (strcmp(a, "-o") == 0 || strcmp(a, "--output") == 0) {
            if ((v = glint_args_value(argc, argv, &i)) == NULL) return 2;
            if (out_path != NULL) {
                fprintf(stderr, "glint: export-pov takes one -o.\n");
                return 2;
            }
            out_path = v;
        } else if (strcmp(a, "--width") == 0) {
            if ((v = glint_args_value(argc, argv, &i)) == NULL ||
                glint_args_int(a, v, 1, 100000, &width) != 0)
                return 2;
        } else if (strcmp(a, "--height") == 0) {
            if ((v = glint_args_value(argc, argv, &i)) == NULL ||
                glint_args_int(a, v, 1, 100000, &height) != 0)
                return 2;
        } else if (strcmp(a, "--depth") == 0) {
            if ((v = glint_args_value(argc, argv, &i)) == NULL ||
                glint_args_int(a, v, 0, 255, &depth) != 0)
                return 2;
        } else if (a[0] == '-' && a[1] != '\0') {
            fprintf(stderr, "glint: export-pov: unknown option '%s'.\n", a);
            usage(stderr);
            return 2;
        } else if (scene_path == NULL) {
            scene_path = a;
        } else {
            fprintf(stderr, "glint: export-pov takes one scene file, got '%s' too.\n", a);
            return 2;
        }
    }
    if (scene_path == NULL) {
        fprintf(stderr, "glint: export-pov needs a scene file.\n");
        usage(stderr);
        return 2;
    }
    if ((width > 0) != (height > 0)) {
        fprintf(stderr, "glint: --width and --height go together.\n");
        return 2;
    }
    /* fail before any work if the output cannot be written */
    if (out_path != NULL && glint_fileio_check_writable(out_path, &err) != GLINT_OK) {
        fprintf(stderr, "glint: %s\n", err.message);
        return err.status;
    }

    st = glint_scene_load(scene_path, &scene, &err);
    if (st != GLINT_OK) {
        fprintf(stderr, "glint: %s\n", err.message);
        return st == GLINT_EIO ? 4 : 3;
    }
    settings = scene->settings;
    if (width > 0) {
        settings.width = width;
        settings.height = height;
    }
    if (depth >= 0) settings.max_depth = depth;

    st = glint_povray_export_string(scene, &settings, &text, &len, &dev, &err);
    if (st != GLINT_OK) {
        fprintf(stderr, "glint: %s\n", err.message);
        glint_scene_destroy(scene);
        return st;
    }
    print_deviations(&dev);
    if (out_path != NULL) {
        st = glint_fileio_write_atomic(out_path, text, len, &err);
    } else if (fwrite(text, 1, len, stdout) != len || fflush(stdout) != 0) {
        st = glint_error_set(&err, GLINT_EIO, "Writing the POV-Ray scene to stdout failed.");
    }
    if (st != GLINT_OK) fprintf(stderr, "glint: %s\n", err.message);
    free(text);
    glint_scene_destroy(scene);
    return st;
}
