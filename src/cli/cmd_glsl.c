/* glint glsl SCENE [--depth N] [--precision fp32|fp64] [--form unrolled|iterative]
 * -o OUT.comp: the scene's model as a GLSL 4.50 compute shader (gpu/glsl_gen.h). */
#include <stddef.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

#include "cli/commands.h"
#include "cli/common.h"
#include "gpu/glsl_gen.h"
#include "util/fileio.h"

struct glsl_opts {
    struct glint_cli_overrides ov;
    const char *out_path, *precision, *form;
};

static const struct glint_opt glsl_opts[] = {
    {.name = "output", .short_name = 'o', .kind = GLINT_OPT_TEXT,
     .offset = offsetof(struct glsl_opts, out_path), .metavar = "OUT.comp",
     .help = "write the shader to this file (atomically; required)"},
    {.name = "depth", .kind = GLINT_OPT_INT, .offset = offsetof(struct glsl_opts, ov.depth),
     .metavar = "N", .min = 0, .max = GLINT_DEPTH_MAX,
     .help = "recursion depth (default: the scene's render.max_depth)"},
    {.name = "precision", .kind = GLINT_OPT_CHOICE,
     .offset = offsetof(struct glsl_opts, precision), .metavar = "P", .choices = "fp32|fp64",
     .help = "float (fp32, default) or double (fp64) arithmetic"},
    {.name = "form", .kind = GLINT_OPT_CHOICE, .offset = offsetof(struct glsl_opts, form),
     .metavar = "F", .choices = "unrolled|iterative",
     .help = "one function per level (the course notes', default) or an explicit stack"},
};

static const struct glint_cmd_spec glsl_spec = {
    .name = "glsl",
    .synopsis = "usage: glint glsl SCENE [--depth N] [--precision fp32|fp64]\n"
                "                  [--form unrolled|iterative] -o OUT.comp\n",
    .about = "Writes the scene's model as a self-contained GLSL 4.50 compute shader, the course\n"
             "notes' method: the recursion unrolled to the depth (trace0 -> trace1 -> ..., the\n"
             "last level shades only), TIR checked by hand, sidedness by the sign of N.I. The\n"
             "scene is data (a storage buffer), so the shader serves every scene of that depth;\n"
             "SCENE is checked for features the GLSL path lacks (docs/glsl.md).\n",
    .epilogue = "exit codes: 0 success, 2 usage error, 3 invalid or unsupported scene, 4 I/O error\n",
    GLINT_OPTS_TABLE(glsl_opts),
    GLINT_CLI_SCENE_OPERAND,
};

glint_status glint_cmd_glsl(int argc, char **argv)
{
    struct glsl_opts o = {.out_path = NULL, .precision = "fp32", .form = "unrolled"};
    struct glint_opts_result args;
    struct glint_scene *scene = NULL;
    struct glint_render_settings settings;
    struct glint_gpu_glsl_opts gen;
    struct glint_error err;
    glint_status st;
    char *text = NULL;
    size_t len = 0;

    glint_cli_overrides_init(&o.ov);
    st = glint_opts_parse(&glsl_spec, argc, argv, &o, &args);
    if (st != GLINT_OK || args.help) return st;
    if (o.out_path == NULL) return glint_opts_refuse("glsl", "-o OUT.comp is required.");
    glint_error_clear(&err);
    if ((st = glint_fileio_check_writable(o.out_path, &err)) != GLINT_OK)
        return glint_cli_fail(st, &err);
    if ((st = glint_cli_load_scene(args.operands[0], &scene)) != GLINT_OK) return st;
    glint_cli_apply_overrides(scene, &o.ov, &settings);
    st = glint_gpu_glsl_check(scene, &settings, &err);
    gen.depth = settings.max_depth;
    gen.precision = strcmp(o.precision, "fp64") == 0 ? GLINT_GPU_FP64 : GLINT_GPU_FP32;
    gen.form = strcmp(o.form, "iterative") == 0 ? GLINT_GPU_ITERATIVE : GLINT_GPU_UNROLLED;
    glint_scene_destroy(scene);
    if (st == GLINT_OK) st = glint_gpu_glsl_generate(&gen, &text, &len, &err);
    if (st == GLINT_OK) st = glint_fileio_write_atomic(o.out_path, text, len, &err);
    free(text);
    return st != GLINT_OK ? glint_cli_fail(st, &err) : GLINT_OK;
}
