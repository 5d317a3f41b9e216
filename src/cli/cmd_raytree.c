/* glint raytree SCENE --pixel X,Y [--format json|dot] [-o FILE]: one pixel's ray tree;
 * glint trace-ray SCENE --origin X,Y,Z --dir X,Y,Z [...]: the tree of any one ray
 * (the probe the optics experiments measure the renderer with). */
#define _POSIX_C_SOURCE 200809L
#include <math.h>
#include <stddef.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

#include "cli/commands.h"
#include "cli/common.h"
#include "render/raytree.h"
#include "util/fileio.h"

/* Room for the full binary tree of depth 16 would be 2^17 nodes; a Whitted tree of
 * a course scene has at most a few hundred. 65536 keeps deep trees whole and the
 * buffer at ~30 MB; deeper trees are marked truncated. */
#define GLINT_RAYTREE_CAPACITY 65536

struct raytree_opts {
    struct glint_cli_overrides ov;
    struct glint_raytree_source src;
    const char *format, *out_path;
};

/* X,Y: two whole numbers >= 0; whether they lie inside the image is checked
 * when the image size is known (glint_raytree_trace). */
static glint_status parse_pixel(const char *cmd, const struct glint_opt *opt, const char *value,
                                void *values)
{
    struct raytree_opts *o = values;
    double xy[2];
    if (glint_opts_doubles(cmd, opt, value, 2, 1, xy) != GLINT_OK) return GLINT_EUSAGE;
    /* range first: (int) of a double beyond INT_MAX is undefined behaviour;
     * any coordinate past 2^30 is outside every image glint renders */
    if (!(xy[0] >= 0 && xy[1] >= 0 && xy[0] <= 0x1p30 && xy[1] <= 0x1p30) ||
        xy[0] != floor(xy[0]) || xy[1] != floor(xy[1]))
        return glint_opts_refuse(cmd, "--pixel expects two non-negative integers X,Y, got '%s'.",
                                 value);
    o->src.x = (int)xy[0];
    o->src.y = (int)xy[1];
    return GLINT_OK;
}

/* X,Y,Z: three finite numbers. */
static glint_status parse_origin(const char *cmd, const struct glint_opt *opt, const char *value,
                                 void *values)
{
    struct raytree_opts *o = values;
    double v[3];
    if (glint_opts_doubles(cmd, opt, value, 3, 1, v) != GLINT_OK) return GLINT_EUSAGE;
    o->src.origin = glint_vec3_make(v[0], v[1], v[2]);
    return GLINT_OK;
}

/* X,Y,Z: three finite numbers, not all zero, scaled to unit length (the tracer
 * takes unit directions; the JSON gives the direction traced). */
static glint_status parse_dir(const char *cmd, const struct glint_opt *opt, const char *value,
                              void *values)
{
    struct raytree_opts *o = values;
    double v[3], len;
    if (glint_opts_doubles(cmd, opt, value, 3, 1, v) != GLINT_OK) return GLINT_EUSAGE;
    len = glint_vec3_length(glint_vec3_make(v[0], v[1], v[2]));
    if (!(len > 0.0) || !isfinite(len))
        return glint_opts_refuse(cmd, "--dir expects a direction of finite non-zero length, got '%s'.",
                                 value);
    o->src.dir = glint_vec3_normalize(glint_vec3_make(v[0], v[1], v[2]));
    return GLINT_OK;
}

/* The rows both commands share: format, output, size and quality overrides. */
#define RAYTREE_COMMON_OPTS                                                                 \
    {.name = "format", .kind = GLINT_OPT_CHOICE, .offset = offsetof(struct raytree_opts, format), \
     .choices = "json|dot", .help = "JSON (default) or Graphviz DOT"},                     \
    {.name = "output", .short_name = 'o', .kind = GLINT_OPT_TEXT,                          \
     .offset = offsetof(struct raytree_opts, out_path), .metavar = "FILE",                 \
     .help = "write to FILE (atomically) instead of stdout"},                              \
    GLINT_CLI_SIZE_DEPTH_OPTS(struct raytree_opts, ov),                                    \
    GLINT_CLI_QUALITY_OPTS(struct raytree_opts, ov)

static const struct glint_opt raytree_opts[] = {
    {.name = "pixel", .kind = GLINT_OPT_CUSTOM, .metavar = "X,Y", .parse = parse_pixel,
     .required = 1, .help = "the pixel to trace, 0,0 = top left"},
    RAYTREE_COMMON_OPTS,
};

static const struct glint_opt trace_ray_opts[] = {
    {.name = "origin", .kind = GLINT_OPT_CUSTOM, .metavar = "X,Y,Z", .parse = parse_origin,
     .required = 1, .help = "where the ray starts (in the media that contain it)"},
    {.name = "dir", .kind = GLINT_OPT_CUSTOM, .metavar = "X,Y,Z", .parse = parse_dir,
     .required = 1, .help = "its direction (scaled to unit length)"},
    RAYTREE_COMMON_OPTS,
};
static const struct glint_cmd_spec raytree_spec = {
    .name = "raytree",
    .synopsis = "usage: glint raytree SCENE --pixel X,Y [--format json|dot] [-o FILE]\n"
                "                    [--width W --height H] [--depth N] [--threshold T]\n",
    .about = "Traces the centre of pixel (X, Y) (0,0 = top left) and prints its ray tree:\n"
             "nodes are hits (or the background), edges are primary, reflected, refracted,\n"
             "total-internal-reflection and shadow rays, with their weights.\n",
    GLINT_OPTS_TABLE(raytree_opts),
    GLINT_CLI_SCENE_OPERAND,
};

static const struct glint_cmd_spec trace_ray_spec = {
    .name = "trace-ray",
    .synopsis = "usage: glint trace-ray SCENE --origin X,Y,Z --dir X,Y,Z [--format json|dot]\n"
                "                      [-o FILE] [--depth N] [--threshold T]\n",
    .about = "Traces one ray from X,Y,Z along the direction given and prints its whole\n"
             "path as a ray tree: every hit with its point, indices, angles, Fresnel split\n"
             "and weight, and the reflected, refracted, total-internal-reflection and\n"
             "shadow rays it spawned. The ray starts in the media that contain its origin.\n",
    GLINT_OPTS_TABLE(trace_ray_opts),
    GLINT_CLI_SCENE_OPERAND,
};

/* Prints the tree as JSON or DOT to stdout, or writes it to out_path atomically. */
static glint_status write_tree(const struct raytree_opts *o, const struct glint_scene *scene,
                               const struct glint_raytree *tree)
{
    struct glint_error err;
    glint_status st = GLINT_OK;
    char *buf = NULL;
    size_t len = 0;
    FILE *mem = o->out_path ? open_memstream(&buf, &len) : stdout;
    if (mem == NULL) {
        fprintf(stderr, "glint: %s: out of memory for the ray tree's text.\n", o->src.is_ray ? "trace-ray" : "raytree");
        return GLINT_ENOMEM;
    }
    if (!strcmp(o->format, "dot"))
        glint_raytree_write_dot(mem, scene, tree, &o->src);
    else if ((st = glint_raytree_write_json(mem, scene, tree, &o->src, &err)) != GLINT_OK)
        glint_cli_fail(st, &err);
    if (o->out_path) {
        if (ferror(mem) | fclose(mem)) {
            fprintf(stderr, "glint: %s: out of memory for the ray tree's text.\n", o->src.is_ray ? "trace-ray" : "raytree");
            st = GLINT_ENOMEM;
        } else if ((st = glint_fileio_write_atomic(o->out_path, buf, len, &err)) != GLINT_OK) {
            glint_cli_fail(st, &err);
        }
        free(buf);
    }
    return st;
}

/* Both commands: parse, load, trace the pixel or the ray, write the tree. */
static glint_status run(const struct glint_cmd_spec *spec, bool is_ray, int argc, char **argv)
{
    struct raytree_opts o = {.format = "json", .src = {.is_ray = is_ray}};
    struct glint_opts_result args;
    struct glint_render_settings s;
    struct glint_scene *scene = NULL;
    struct glint_raytree tree;
    struct glint_error err;
    glint_status st;

    glint_cli_overrides_init(&o.ov);
    st = glint_opts_parse(spec, argc, argv, &o, &args);
    if (st != GLINT_OK || args.help) return st;
    glint_error_clear(&err);
    if (o.out_path && (st = glint_fileio_check_writable(o.out_path, &err)) != GLINT_OK)
        return glint_cli_fail(st, &err);
    if ((st = glint_cli_load_scene(args.operands[0], &scene)) != GLINT_OK) return st;
    glint_cli_apply_overrides(scene, &o.ov, &s);
    tree.capacity = GLINT_RAYTREE_CAPACITY;
    tree.count = 0;
    tree.nodes = malloc((size_t)tree.capacity * sizeof *tree.nodes);
    if (!tree.nodes) {
        glint_scene_destroy(scene);
        fprintf(stderr, "glint: %s: out of memory for the ray tree.\n", spec->name);
        return GLINT_ENOMEM;
    }
    st = is_ray ? glint_raytree_trace_ray(scene, &s, o.src.origin, o.src.dir, &tree, &err)
                : glint_raytree_trace(scene, &s, o.src.x, o.src.y, &tree, &err);
    if (st != GLINT_OK)
        glint_cli_fail(st, &err);
    else
        st = write_tree(&o, scene, &tree);
    free(tree.nodes);
    glint_scene_destroy(scene);
    return st;
}

glint_status glint_cmd_raytree(int argc, char **argv)
{
    return run(&raytree_spec, false, argc, argv);
}

glint_status glint_cmd_trace_ray(int argc, char **argv)
{
    return run(&trace_ray_spec, true, argc, argv);
}
