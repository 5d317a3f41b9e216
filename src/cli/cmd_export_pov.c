/* glint export-pov: writes a scene as POV-Ray 3.7 SDL (stdout, or a file
 * written atomically), with every deviation from glint's model on stderr. */
#include <stddef.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

#include "cli/common.h"
#include "cli/commands.h"
#include "povray/export.h"
#include "scene/scene.h"
#include "util/fileio.h"

struct export_opts {
    struct glint_cli_overrides ov;
    const char *out_path;
};

static const struct glint_opt export_opts[] = {
    {.name = "output", .short_name = 'o', .kind = GLINT_OPT_TEXT,
     .offset = offsetof(struct export_opts, out_path), .metavar = "OUT.pov",
     .help = "write to this file (atomically) instead of stdout"},
    GLINT_CLI_SIZE_DEPTH_OPTS(struct export_opts, ov),
};

static const struct glint_cmd_spec export_spec = {
    .name = "export-pov",
    .synopsis = "usage: glint export-pov SCENE [-o OUT.pov] [--width W --height H] [--depth N]\n",
    .about = "Writes SCENE as a POV-Ray 3.7 scene that computes glint's model: linear colours\n"
             "(assumed_gamma 1), max_trace_level = depth + 1, the same camera rays, and the\n"
             "material mapping of docs/povray-mapping.md. Where POV-Ray cannot compute what\n"
             "glint does, the nearest equivalent is written and a warning names the deviation.\n"
             "Render the result with:\n"
             "  povray +IOUT.pov +OOUT.png +WW +HH -D -A +FN16 File_Gamma=1.0\n",
    .epilogue = "exit codes: 0 success, 2 usage error, 3 invalid scene, 4 I/O error\n",
    GLINT_OPTS_TABLE(export_opts),
    GLINT_CLI_SCENE_OPERAND,
};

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

/* The POV-Ray text, to stdout or (atomically) to out_path. */
static glint_status write_text(const char *out_path, const char *text, size_t len)
{
    struct glint_error err;
    glint_status st = GLINT_OK;
    glint_error_clear(&err);
    if (out_path != NULL)
        st = glint_fileio_write_atomic(out_path, text, len, &err);
    else if (fwrite(text, 1, len, stdout) != len || fflush(stdout) != 0)
        st = glint_error_set(&err, GLINT_EIO, "Writing the POV-Ray scene to stdout failed.");
    return st != GLINT_OK ? glint_cli_fail(st, &err) : GLINT_OK;
}

glint_status glint_cmd_export_pov(int argc, char **argv)
{
    struct export_opts o = {.out_path = NULL};
    struct glint_opts_result args;
    struct glint_scene *scene = NULL;
    struct glint_render_settings settings;
    struct glint_povray_deviations dev;
    struct glint_error err;
    glint_status st;
    char *text = NULL;
    size_t len = 0;

    glint_cli_overrides_init(&o.ov);
    st = glint_opts_parse(&export_spec, argc, argv, &o, &args);
    if (st != GLINT_OK || args.help) return st;
    if ((o.ov.width > 0) != (o.ov.height > 0))
        return glint_opts_refuse("export-pov", "--width and --height go together.");
    /* fail before any work if the output cannot be written */
    glint_error_clear(&err);
    if (o.out_path != NULL && (st = glint_fileio_check_writable(o.out_path, &err)) != GLINT_OK)
        return glint_cli_fail(st, &err);

    st = glint_scene_load(args.operands[0], &scene, &err);
    if (st != GLINT_OK) return glint_cli_fail(st, &err);
    glint_cli_apply_overrides(scene, &o.ov, &settings);
    st = glint_povray_export_string(scene, &settings, &text, &len, &dev, &err);
    if (st != GLINT_OK) {
        glint_scene_destroy(scene);
        return glint_cli_fail(st, &err);
    }
    print_deviations(&dev);
    st = write_text(o.out_path, text, len);
    free(text);
    glint_scene_destroy(scene);
    return st;
}
