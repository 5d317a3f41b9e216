/* glint convert: reads a scene (an NFF file, or YAML) and writes the
 * equivalent YAML scene (scene/save_yaml.h), to stdout or a file written
 * atomically. */
#include <stddef.h>
#include <stdio.h>

#include "cli/common.h"
#include "cli/commands.h"
#include "scene/save_yaml.h"
#include "scene/scene.h"
#include "util/fileio.h"
#include "util/textbuf.h"

struct convert_opts {
    const char *out_path;
};

static const struct glint_opt convert_opts[] = {
    {.name = "output", .short_name = 'o', .kind = GLINT_OPT_TEXT,
     .offset = offsetof(struct convert_opts, out_path), .metavar = "OUT.yaml",
     .help = "write to this file (atomically) instead of stdout"},
};

static const struct glint_cmd_spec convert_spec = {
    .name = "convert",
    .synopsis = "usage: glint convert SCENE [-o OUT.yaml]\n",
    .about = "Writes SCENE (NFF when its name ends in .nff, else YAML) as a YAML scene that\n"
             "loads into the same model and renders the same pixels: NFF's polygons as\n"
             "triangles, its fills as materials with combine: additive (docs/nff.md).\n",
    .epilogue = "exit codes: 0 success, 2 usage error, 3 invalid scene, 4 I/O error\n",
    GLINT_OPTS_TABLE(convert_opts),
    GLINT_CLI_SCENE_OPERAND,
};

glint_status glint_cmd_convert(int argc, char **argv)
{
    struct convert_opts o = {.out_path = NULL};
    struct glint_opts_result args;
    struct glint_scene *scene = NULL;
    struct glint_textbuf b;
    struct glint_error err;
    glint_status st = glint_opts_parse(&convert_spec, argc, argv, &o, &args);
    if (st != GLINT_OK || args.help) return st;
    glint_error_clear(&err);
    if (o.out_path != NULL && (st = glint_fileio_check_writable(o.out_path, &err)) != GLINT_OK)
        return glint_cli_fail(st, &err);
    if ((st = glint_scene_load(args.operands[0], &scene, &err)) != GLINT_OK)
        return glint_cli_fail(st, &err);
    glint_textbuf_init(&b);
    st = glint_scene_write_yaml(scene, &b, &err);
    if (st == GLINT_OK) st = glint_cli_write_textbuf(&b, o.out_path, &err);
    glint_textbuf_free(&b);
    glint_scene_destroy(scene);
    return st != GLINT_OK ? glint_cli_fail(st, &err) : GLINT_OK;
}
