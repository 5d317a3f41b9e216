/* glint raytree SCENE --pixel X,Y [--format json|dot] [-o FILE]: one pixel's ray tree. */
#define _POSIX_C_SOURCE 200809L
#include <math.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

#include "cli/args.h"
#include "cli/commands.h"
#include "cli/common.h"
#include "render/raytree.h"
#include "util/fileio.h"

/* Room for the full binary tree of depth 16 would be 2^17 nodes; a Whitted tree of
 * a course scene has at most a few hundred. 65536 keeps deep trees whole and the
 * buffer at ~30 MB; deeper trees are marked truncated. */
#define GLINT_RAYTREE_CAPACITY 65536

static void help(FILE *out)
{
    fprintf(out, "usage: glint raytree SCENE --pixel X,Y [--format json|dot] [-o FILE]\n"
                 "                    [--width W --height H] [--depth N] [--threshold T]\n\n"
                 "Traces the centre of pixel (X, Y) (0,0 = top left) and prints its ray tree:\n"
                 "nodes are hits (or the background), edges are primary, reflected, refracted,\n"
                 "total-internal-reflection and shadow rays, with their weights.\n");
}

int glint_cmd_raytree(int argc, char **argv)
{
    struct glint_cli_overrides ov;
    struct glint_render_settings s;
    struct glint_scene *scene = NULL;
    struct glint_raytree tree;
    struct glint_error err;
    const char *path = NULL, *format = "json", *out_path = NULL;
    int px = -1, py = -1, have_pixel = 0, i, rc;
    glint_cli_overrides_init(&ov);
    for (i = 1; i < argc; i++) {
        int r;
        const char *v;
        if (glint_args_is_help(argv[i])) {
            help(stdout);
            return 0;
        }
        r = glint_cli_parse_override(argc, argv, &i, &ov);
        if (r < 0) return 2;
        if (r > 0) continue;
        if (!strcmp(argv[i], "--pixel")) {
            double xy[2];
            if (!(v = glint_args_value(argc, argv, &i))) return 2;
            if (glint_args_doubles("--pixel", v, 2, xy)) return 2;
            /* range first: (int) of a double beyond INT_MAX is undefined behaviour;
             * any coordinate past 2^30 is outside every image glint renders */
            if (!(xy[0] >= 0 && xy[1] >= 0 && xy[0] <= 0x1p30 && xy[1] <= 0x1p30) ||
                xy[0] != floor(xy[0]) || xy[1] != floor(xy[1])) {
                fprintf(stderr, "glint: --pixel expects two non-negative integers X,Y, got '%s'.\n", v);
                return 2;
            }
            px = (int)xy[0];
            py = (int)xy[1];
            have_pixel = 1;
        } else if (!strcmp(argv[i], "--format")) {
            if (!(v = glint_args_value(argc, argv, &i))) return 2;
            if (strcmp(v, "json") && strcmp(v, "dot")) {
                fprintf(stderr, "glint: --format must be json or dot, got '%s'.\n", v);
                return 2;
            }
            format = v;
        } else if (!strcmp(argv[i], "-o")) {
            if (!(out_path = glint_args_value(argc, argv, &i))) return 2;
        } else if (argv[i][0] == '-' || path) {
            fprintf(stderr, "glint: raytree: unexpected argument '%s'.\n", argv[i]);
            help(stderr);
            return 2;
        } else {
            path = argv[i];
        }
    }
    if (!path || !have_pixel) {
        fprintf(stderr, "glint: raytree needs a SCENE and --pixel X,Y.\n");
        help(stderr);
        return 2;
    }
    glint_error_clear(&err);
    if (out_path && glint_fileio_check_writable(out_path, &err) != GLINT_OK) {
        fprintf(stderr, "glint: %s\n", err.message);
        return 4;
    }
    rc = glint_cli_load_scene(path, &scene);
    if (rc) return rc;
    glint_cli_apply_overrides(scene, &ov, &s);
    tree.capacity = GLINT_RAYTREE_CAPACITY;
    tree.count = 0;
    tree.nodes = malloc((size_t)tree.capacity * sizeof *tree.nodes);
    if (!tree.nodes) {
        glint_scene_destroy(scene);
        fprintf(stderr, "glint: not enough memory for the ray tree.\n");
        return 3;
    }
    rc = (int)glint_raytree_trace(scene, &s, px, py, &tree, &err);
    if (rc) {
        fprintf(stderr, "glint: %s\n", err.message);
    } else {
        char *buf = NULL;
        size_t len = 0;
        FILE *mem = out_path ? open_memstream(&buf, &len) : stdout;
        if (!strcmp(format, "dot"))
            glint_raytree_write_dot(mem, scene, &tree, px, py);
        else
            glint_raytree_write_json(mem, scene, &tree, px, py);
        if (out_path) {
            fclose(mem);
            if (glint_fileio_write_atomic(out_path, buf, len, &err) != GLINT_OK) {
                fprintf(stderr, "glint: %s\n", err.message);
                rc = 4;
            }
            free(buf);
        }
    }
    free(tree.nodes);
    glint_scene_destroy(scene);
    return rc;
}
