/* glint check-shader USER.glsl [--scenes DIR] --out DIR [--depth N] [--timeout S]:
 * renders each scene with the user's trace() (fp32, through glint render
 * --backend glsl --glsl-shader in a child process, so a shader that never ends is
 * killed) and with the C tracer, compares them, attributes the differing pixels to
 * effects with the C tracer's effects mask, and writes OUT/index.html and
 * OUT/summary.json (docs/glsl.md, "Checking your own shader"). */
#define _POSIX_C_SOURCE 200809L
#include <glob.h>
#include <stddef.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

#include "cli/check_shader.h"
#include "cli/commands.h"
#include "cli/common.h"
#include "gpu/egl.h"
#include "gpu/glsl_gen.h"
#include "gpu/glsl_user.h"
#include "image/image_io.h"
#include "render/render.h"
#include "util/interrupt.h"
#include "util/process.h"
#include "util/textbuf.h"

/* The course notes' own depth: trace -> trace1 -> trace2, the last level shading. */
#define GLINT_CHECK_DEPTH_DEFAULT 2
/* Small enough that a scene's fp32 render takes a fraction of a second on llvmpipe
 * (the first compile of the shader is most of the time), large enough that one
 * differing pixel is 0.02 % of the image. */
#define GLINT_CHECK_WIDTH_DEFAULT 80
#define GLINT_CHECK_HEIGHT_DEFAULT 60
/* --timeout's default. The time counts from the first dispatch, which on a cold
 * Mesa cache includes LLVM's compile of the shader (up to a minute under load);
 * the course scenes then take well under a second each at the default size. */
#define GLINT_CHECK_TIMEOUT_DEFAULT_S 120.0
/* The child render is killed --timeout plus this long after it started: Mesa's
 * first compile of a shader (glCompileShader, LLVM at the first dispatch) cannot be
 * interrupted and takes up to a minute under load (docs/glsl.md); the dispatches
 * themselves stop after --timeout. */
#define GLINT_CHECK_COMPILE_GRACE_S 240.0

/* The course scenes the GLSL path supports, the default set (under --scenes DIR). */
static const char *const course_scenes[] = {"course-spheres", "absorbing-hollow", "beer-depth",
                                            "fresnel-vs-r0", "schlick-variants", "snells-window"};

struct check_opts {
    const char *scenes_dir, *out_dir;
    int depth, width, height, quiet;
    double timeout;
};

static const struct glint_opt check_opts_table[] = {
    {.name = "scenes", .kind = GLINT_OPT_TEXT, .offset = offsetof(struct check_opts, scenes_dir),
     .metavar = "DIR",
     .help = "check every DIR/*.yaml (default: the six course scenes of scenes/)"},
    GLINT_CLI_OUT_DIR_OPT(struct check_opts, out_dir),
    {.name = "depth", .kind = GLINT_OPT_INT, .offset = offsetof(struct check_opts, depth),
     .metavar = "N", .min = 0, .max = GLINT_DEPTH_MAX,
     .help = "recursion depth, GLINT_GPU_MAX_DEPTH in the shader (default 2)"},
    GLINT_CLI_SIZE_OPTS(struct check_opts, width, height, "image width (default 80)",
                        "image height (default 60)"),
    {.name = "timeout", .kind = GLINT_OPT_NUMBER, .offset = offsetof(struct check_opts, timeout),
     .metavar = "S", .min = 0.1, .max = 86400,
     .help = "stop a scene's shader after S seconds of running (default 120)"},
    GLINT_CLI_QUIET_OPT(struct check_opts, quiet, "no line per scene (the summary line stays)"),
};

static const struct glint_cmd_spec check_spec = {
    .name = "check-shader",
    .synopsis = "usage: glint check-shader USER.glsl [--scenes DIR] --out DIR [--depth N]\n"
                "                          [--width W --height H] [--timeout S] [--quiet]\n",
    .about = "Checks a GLSL ray tracer against glint's C tracer. USER.glsl defines\n"
             "  vec3 trace(vec3 origin, vec3 direction, Media media)\n"
             "against the preamble glint supplies (scene buffers and helpers, fp32;\n"
             "docs/glsl.md); glint renders every scene with it on OpenGL and with the C\n"
             "tracer, compares them, and breaks the differing pixels down by effect.\n"
             "Writes DIR/index.html, DIR/summary.json, DIR/shader.comp (the assembled\n"
             "shader) and per scene DIR/NAME/{c,glsl,heat}.png.\n",
    .epilogue = "exit codes: 0 every scene passes, 1 a scene fails (or its shader ran past the\n"
                "timeout), 2 usage error, 3 the shader does not compile (messages as\n"
                "USER.glsl:LINE:COL) or a scene needs what the GLSL path lacks, 4 I/O error\n"
                "or no OpenGL 4.5\n",
    GLINT_OPTS_TABLE(check_opts_table),
    .operands = "a USER.glsl file", .min_operands = 1, .max_operands = 1,
};

/* The scene files to check, malloc'ed paths (free_list frees them). */
static glint_status scene_list(const struct check_opts *o, char ***paths, int *count)
{
    glob_t g;
    char pattern[GLINT_PATH_MAX];
    size_t k, n;
    *count = 0;
    if (o->scenes_dir == NULL) {
        n = sizeof course_scenes / sizeof course_scenes[0];
        *paths = calloc(n, sizeof **paths);
        for (k = 0; *paths && k < n; k++) {
            (*paths)[k] = malloc(GLINT_PATH_MAX);
            if ((*paths)[k]) snprintf((*paths)[k], GLINT_PATH_MAX, "scenes/%s.yaml", course_scenes[k]);
        }
        *count = (int)n;
        return GLINT_OK;
    }
    snprintf(pattern, sizeof pattern, "%s/*.yaml", o->scenes_dir);
    if (glob(pattern, 0, NULL, &g) != 0) {
        fprintf(stderr, "glint: %s: no scene files (*.yaml) in this directory.\n", o->scenes_dir);
        return GLINT_EIO;
    }
    *paths = calloc(g.gl_pathc, sizeof **paths);
    for (k = 0; *paths && k < g.gl_pathc; k++) (*paths)[k] = strdup(g.gl_pathv[k]);
    *count = (int)g.gl_pathc;
    globfree(&g);
    return GLINT_OK;
}

static void free_list(char **paths, int count)
{
    int k;
    for (k = 0; paths && k < count; k++) free(paths[k]);
    free(paths);
}

static void scene_name(const char *path, char *name, size_t size)
{
    const char *base = strrchr(path, '/');
    size_t n;
    base = base ? base + 1 : path;
    n = strcspn(base, ".");
    snprintf(name, size, "%.*s", (int)n, base);
}

/* The scene's settings for the check (size and depth from the command line). */
static void check_settings(const struct glint_scene *scene, const struct check_opts *o,
                           struct glint_render_settings *s)
{
    struct glint_cli_overrides ov;
    glint_cli_overrides_init(&ov);
    ov.width = o->width;
    ov.height = o->height;
    ov.depth = o->depth;
    glint_cli_apply_overrides(scene, &ov, s);
}

/* Every scene must be one the GLSL path renders: exit 3 naming what it lacks. */
static glint_status check_scenes(char **paths, int count, const struct check_opts *o)
{
    int k;
    for (k = 0; k < count; k++) {
        struct glint_scene *scene = NULL;
        struct glint_render_settings s;
        struct glint_error err;
        glint_status st;
        if ((st = glint_cli_load_scene(paths[k], &scene)) != GLINT_OK) return st;
        check_settings(scene, o, &s);
        st = glint_gpu_glsl_check(scene, &s, &err);
        glint_scene_destroy(scene);
        if (st != GLINT_OK) {
            fprintf(stderr, "glint: %s: the GLSL path cannot check this scene: %s\n", paths[k],
                    err.message);
            return st;
        }
    }
    return GLINT_OK;
}

/* The C tracer's image with its effects mask (channel effects.mask), and at depth
 * - 1 without (c1; left empty at depth 0). */
static glint_status render_c(const struct glint_scene *scene, const struct check_opts *o,
                             struct glint_image *img, struct glint_image *c1, double *seconds,
                             struct glint_error *err)
{
    struct glint_render_options opt;
    struct glint_stats stats;
    glint_status st;
    glint_render_options_init(&opt, scene);
    check_settings(scene, o, &opt.settings);
    opt.effects_channel = 1;
    st = glint_render(scene, &opt, img, &stats, err);
    *seconds = stats.seconds;
    if (st != GLINT_OK || opt.settings.max_depth == 0) return st;
    opt.effects_channel = 0;
    opt.settings.max_depth--;
    return glint_render(scene, &opt, c1, NULL, err);
}

/* The child `glint render --backend glsl --glsl-shader`: its argv. */
struct child_args {
    char width[16], height[16], depth[16], timeout[32];
    const char *argv[24];
};

static void child_argv(struct child_args *a, const char *exe, const char *scene,
                       const char *shader, const char *exr, const struct check_opts *o)
{
    int n = 0;
    snprintf(a->width, sizeof a->width, "%d", o->width);
    snprintf(a->height, sizeof a->height, "%d", o->height);
    snprintf(a->depth, sizeof a->depth, "%d", o->depth);
    snprintf(a->timeout, sizeof a->timeout, "%.17g", o->timeout);
    a->argv[n++] = exe;
    a->argv[n++] = "render";
    a->argv[n++] = scene;
    a->argv[n++] = "--backend";
    a->argv[n++] = "glsl";
    a->argv[n++] = "--glsl-shader";
    a->argv[n++] = shader;
    a->argv[n++] = "--width";
    a->argv[n++] = a->width;
    a->argv[n++] = "--height";
    a->argv[n++] = a->height;
    a->argv[n++] = "--depth";
    a->argv[n++] = a->depth;
    a->argv[n++] = "--glsl-timeout";
    a->argv[n++] = a->timeout;
    a->argv[n++] = "--quiet";
    a->argv[n++] = "-o";
    a->argv[n++] = exr;
    a->argv[n] = NULL;
}

/* A failed child: the compile log mapped to USER.glsl lines (3), no OpenGL (4), the
 * timeout (a failed scene: GLINT_OK with s->outcome set), anything else (4). */
static glint_status child_failed(const struct glint_process_result *res, const char *user,
                                 struct glint_check_scene *s, const struct check_opts *o)
{
    const char *out = res->output ? res->output : "";
    if (res->timed_out || strstr(out, "ran longer than") != NULL) {
        s->outcome = GLINT_CHECK_TIMEOUT;
        snprintf(s->message, sizeof s->message,
                 "%s ran longer than %g s on %s and was stopped (llvmpipe has no watchdog): "
                 "look for a loop that runs too long (llvmpipe ends any loop after 65535 "
                 "iterations; a GPU does not).", user, o->timeout, s->name);
        fprintf(stderr, "glint: %s\n", s->message);
        return GLINT_OK;
    }
    if (res->exit_code == 3 && (strstr(out, "does not compile") || strstr(out, "does not link"))) {
        struct glint_textbuf b;
        const char *log = strstr(out, ":\n"); /* after the child's "...does not compile:" */
        glint_textbuf_init(&b);
        glint_gpu_user_map_log(log ? log + 2 : out, user, &b);
        fprintf(stderr, "glint: %s does not compile:\n%s", user, b.failed ? out : b.data);
        glint_textbuf_free(&b);
        return GLINT_EINVALID;
    }
    fprintf(stderr, "glint: the GLSL render of %s failed: %s", s->path, out);
    return strstr(out, GLINT_GPU_NO_GL) ? GLINT_EIO : (res->exit_code == 3 ? GLINT_EINVALID : GLINT_EIO);
}

/* The user's shader on one scene, in a child process killed past the time limit. */
static glint_status render_user(const char *exe, const char *shader, const char *user,
                                const char *exr, const struct check_opts *o,
                                struct glint_check_scene *s)
{
    struct child_args a;
    struct glint_process_options po;
    struct glint_process_result res;
    struct glint_error err;
    glint_status st;
    child_argv(&a, exe, s->path, shader, exr, o);
    glint_process_options_init(&po, a.argv);
    po.capture_stderr = 1;
    po.timeout_seconds = o->timeout + GLINT_CHECK_COMPILE_GRACE_S;
    st = glint_process_run(&po, &res, &err);
    s->glsl_seconds = res.seconds;
    if (st != GLINT_OK) fprintf(stderr, "glint: %s\n", err.message);
    else if (res.exit_code != 0) st = child_failed(&res, user, s, o);
    glint_process_result_free(&res);
    return st;
}

/* The heat maps' top: differences of a tenth and above saturate (a mistake's are
 * tenths, fp32's far checker edges whole colour steps), 1/255 shows as a tint. */
#define GLINT_CHECK_HEAT_SCALE 0.1

/* Compares the two images, writes the PNGs and the heat map, attributes. */
static glint_status compare_scene(const struct glint_image *c, const struct glint_image *g,
                                  const struct glint_image *c1, const char *dir,
                                  struct glint_check_scene *s, struct glint_error *err)
{
    struct glint_compare_thresholds t;
    char path[GLINT_PATH_MAX + 16];
    const float *mask = glint_image_find_channel(c, "effects.mask");
    glint_status st;
    glint_compare_thresholds_default(&t);
    t.warnthresh = t.failthresh = GLINT_ATTRIBUTION_DIFF;
    t.failpercent = s->threshold_percent;
    if ((st = glint_compare_images(c, g, &t, &s->cmp, err)) != GLINT_OK) return st;
    s->outcome = s->cmp.pass ? GLINT_CHECK_PASS : GLINT_CHECK_FAIL;
    if (mask == NULL) return glint_error_set(err, GLINT_EINVALID, "The C render has no effects mask.");
    glint_attribution_compute(c, g, mask, c1->rgb ? c1 : NULL, &s->attr);
    snprintf(path, sizeof path, "%s/c.png", dir);
    if ((st = glint_image_write(path, c, NULL, 0, err)) != GLINT_OK) return st;
    snprintf(path, sizeof path, "%s/glsl.png", dir);
    if ((st = glint_image_write(path, g, NULL, 0, err)) != GLINT_OK) return st;
    snprintf(path, sizeof path, "%s/heat.png", dir);
    return glint_compare_heatmap(c, g, GLINT_CHECK_HEAT_SCALE, path, err);
}

/* One scene: the C render, the user's, the comparison. */
static glint_status check_one(const char *exe, const char *shader, const char *user,
                              const struct check_opts *o, struct glint_check_scene *s)
{
    struct glint_scene *scene = NULL;
    struct glint_image c = {0}, g = {0}, c1 = {0};
    struct glint_error err;
    char dir[GLINT_PATH_MAX], exr[GLINT_PATH_MAX + 16];
    glint_status st;
    scene_name(s->path, s->name, sizeof s->name);
    glint_check_threshold(s);
    snprintf(dir, sizeof dir, "%s/%s", o->out_dir, s->name);
    snprintf(exr, sizeof exr, "%s/glsl.exr", dir);
    if ((st = glint_fileio_mkdirs(dir, &err)) != GLINT_OK) return glint_cli_fail(st, &err);
    if ((st = glint_cli_load_scene(s->path, &scene)) != GLINT_OK) return st;
    st = render_c(scene, o, &c, &c1, &s->c_seconds, &err);
    glint_scene_destroy(scene);
    if (st != GLINT_OK) return glint_cli_fail(st, &err);
    st = render_user(exe, shader, user, exr, o, s);
    if (st == GLINT_OK && s->outcome != GLINT_CHECK_TIMEOUT) {
        if ((st = glint_image_read(exr, &g, &err)) == GLINT_OK)
            st = compare_scene(&c, &g, &c1, dir, s, &err);
        if (st != GLINT_OK) glint_cli_fail(st, &err);
    }
    glint_image_destroy(&c);
    glint_image_destroy(&c1);
    glint_image_destroy(&g);
    return st;
}

static void print_scene(const struct glint_check_scene *s)
{
    const struct glint_attribution *a = &s->attr;
    int top = a->order[0];
    if (s->outcome == GLINT_CHECK_TIMEOUT) {
        printf("%-18s TIMEOUT\n", s->name);
        return;
    }
    printf("%-18s %s  %.2f %% of the pixels over 1/255 (allowed %.2f %%), max error %.3g", s->name,
           s->outcome == GLINT_CHECK_PASS ? "pass" : "FAIL", s->cmp.fail_percent,
           s->threshold_percent, s->cmp.max_error);
    if (a->differing > 0)
        printf("; %.0f %% of the differing pixels involve %s (%.0f %% of the others)",
               100.0 * a->share_diff[top], glint_attribution_category_name(top),
               100.0 * a->share_same[top]);
    printf("\n");
}

/* Assembles USER.glsl with glint's preamble and main into OUT/shader.comp. */
static glint_status assemble(const char *user, const struct check_opts *o, char *shader,
                             size_t size)
{
    struct glint_error err;
    char *text = NULL, *out = NULL;
    size_t len = 0, out_len = 0;
    glint_status st = glint_fileio_read_all(user, &text, &len, &err);
    if (st == GLINT_OK) st = glint_gpu_user_assemble(text, len, o->depth, &out, &out_len, &err);
    if (st == GLINT_OK) st = glint_fileio_mkdirs(o->out_dir, &err);
    snprintf(shader, size, "%s/shader.comp", o->out_dir);
    if (st == GLINT_OK) st = glint_fileio_write_atomic(shader, out, out_len, &err);
    free(text);
    free(out);
    return st == GLINT_OK ? st : glint_cli_fail(st, &err);
}

static glint_status check_all(const char *user, const struct check_opts *o, char **paths,
                              int count)
{
    struct glint_check_scene *scenes = calloc((size_t)count, sizeof *scenes);
    struct glint_check_run run = {user, o->out_dir, o->width, o->height, o->depth, o->timeout,
                                  scenes, 0};
    char exe[GLINT_PATH_MAX], shader[GLINT_PATH_MAX];
    struct glint_error err;
    glint_status st = GLINT_OK;
    int k, failed = 0;
    if (scenes == NULL) return GLINT_ENOMEM;
    if (glint_cli_exe_path(exe, sizeof exe) != 0) snprintf(exe, sizeof exe, "glint");
    if ((st = assemble(user, o, shader, sizeof shader)) != GLINT_OK) count = 0;
    for (k = 0; k < count && st == GLINT_OK; k++) {
        snprintf(scenes[k].path, sizeof scenes[k].path, "%s", paths[k]);
        if ((st = check_one(exe, shader, user, o, &scenes[k])) != GLINT_OK) break;
        run.count = k + 1;
        failed |= scenes[k].outcome != GLINT_CHECK_PASS;
        if (!o->quiet) print_scene(&scenes[k]);
    }
    if (st == GLINT_OK && (st = glint_check_write_report(&run, &err)) != GLINT_OK)
        glint_cli_fail(st, &err);
    if (st == GLINT_OK)
        printf("glint check-shader: %s/index.html: %s on %d scenes\n", o->out_dir,
               failed ? "FAIL" : "pass", run.count);
    free(scenes);
    return st != GLINT_OK ? st : (failed ? GLINT_ECOMPARE : GLINT_OK);
}

glint_status glint_cmd_check_shader(int argc, char **argv)
{
    struct check_opts o = {NULL, NULL, GLINT_CHECK_DEPTH_DEFAULT, GLINT_CHECK_WIDTH_DEFAULT,
                           GLINT_CHECK_HEIGHT_DEFAULT, 0, GLINT_CHECK_TIMEOUT_DEFAULT_S};
    struct glint_opts_result args;
    char **paths = NULL;
    int count = 0;
    glint_status st = glint_opts_parse(&check_spec, argc, argv, &o, &args);
    if (st != GLINT_OK || args.help) return st;
    if ((st = scene_list(&o, &paths, &count)) == GLINT_OK && paths == NULL) st = GLINT_ENOMEM;
    if (st == GLINT_OK) st = check_scenes(paths, count, &o);
    if (st == GLINT_OK) st = check_all(args.operands[0], &o, paths, count);
    free_list(paths, count);
    return st;
}
