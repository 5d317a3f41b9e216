/* glint cost SCENE --out DIR: accuracy against time for each accuracy knob. */
#include <stdio.h>
#include <string.h>

#include "cli/args.h"
#include "cli/commands.h"
#include "cli/common.h"
#include "report/cost.h"

static void help(FILE *out)
{
    fprintf(out,
            "usage: glint cost SCENE --out DIR [--width W --height H] [--runs N]\n"
            "                  [--threads N] [--knobs LIST] [--quiet]\n\n"
            "Measures what each accuracy knob costs: renders SCENE at every setting, times\n"
            "it (median, min and max of N runs) and compares it with a converged reference\n"
            "of the same scene (RMS, max, PSNR, percentage of pixels off by more than 1/255):\n"
            "  depth      recursion depth 0..16 against depth 32\n"
            "  threshold  adaptive threshold 1e-1..1e-6 against fixed depth 32\n"
            "  fresnel    none, constant, schlick, schlick2 against exact (every refractive\n"
            "             material of a copy of the scene)\n"
            "  spp        1, 4, 16, 64 samples per pixel against 256\n"
            "  bias       fixed offsets 1e-2..1e-8 against the scaled offset (acne pixels)\n"
            "Writes DIR/cost.csv, DIR/cost_<knob>.svg (gnuplot; script cost_<knob>.gp),\n"
            "DIR/conclusions.txt and DIR/conclusions.json.\n\n"
            "  --out DIR       output directory (created if missing)\n"
            "  --width W, --height H  image size (default %d x %d)\n"
            "  --runs N        timed renders per setting (default %d)\n"
            "  --threads N     worker threads (default: all CPUs)\n"
            "  --knobs LIST    comma-separated subset of depth,threshold,fresnel,spp,bias\n"
            "  --quiet         no progress on stderr (shown only on a terminal anyway)\n",
            GLINT_COST_DEFAULT_WIDTH, GLINT_COST_DEFAULT_HEIGHT, GLINT_COST_DEFAULT_RUNS);
}

static int parse_knobs(const char *text, unsigned *mask)
{
    const char *p = text;
    *mask = 0;
    while (*p) {
        size_t len = strcspn(p, ",");
        int k, found = 0;
        for (k = 0; k < GLINT_COST_KNOB_COUNT; k++) {
            const char *name = glint_cost_knob_name((enum glint_cost_knob)k);
            if (len == strlen(name) && !strncmp(p, name, len)) {
                *mask |= 1u << k;
                found = 1;
            }
        }
        if (!found) {
            fprintf(stderr,
                    "glint: --knobs: unknown knob '%.*s'; use depth, threshold, fresnel, spp "
                    "or bias.\n",
                    (int)len, p);
            return -1;
        }
        p += len;
        if (*p == ',') p++;
    }
    if (*mask == 0) {
        fprintf(stderr, "glint: --knobs needs at least one knob.\n");
        return -1;
    }
    return 0;
}

int glint_cmd_cost(int argc, char **argv)
{
    struct glint_cost_options opt;
    struct glint_cost_results res;
    struct glint_scene *scene = NULL;
    struct glint_error err;
    const char *path = NULL, *out = NULL;
    int quiet = 0, i, rc, k;
    glint_status st;

    glint_cost_options_init(&opt);
    for (i = 1; i < argc; i++) {
        const char *v;
        if (glint_args_is_help(argv[i])) {
            help(stdout);
            return 0;
        }
        if (!strcmp(argv[i], "--out")) {
            if (!(v = glint_args_value(argc, argv, &i))) return 2;
            out = v;
        } else if (!strcmp(argv[i], "--width")) {
            if (!(v = glint_args_value(argc, argv, &i))) return 2;
            if (glint_args_int("--width", v, 1, 16384, &opt.width)) return 2;
        } else if (!strcmp(argv[i], "--height")) {
            if (!(v = glint_args_value(argc, argv, &i))) return 2;
            if (glint_args_int("--height", v, 1, 16384, &opt.height)) return 2;
        } else if (!strcmp(argv[i], "--runs")) {
            if (!(v = glint_args_value(argc, argv, &i))) return 2;
            if (glint_args_int("--runs", v, 1, 64, &opt.runs)) return 2;
        } else if (!strcmp(argv[i], "--threads")) {
            if (!(v = glint_args_value(argc, argv, &i))) return 2;
            if (glint_args_int("--threads", v, 1, 256, &opt.threads)) return 2;
        } else if (!strcmp(argv[i], "--knobs")) {
            if (!(v = glint_args_value(argc, argv, &i))) return 2;
            if (parse_knobs(v, &opt.knobs)) return 2;
        } else if (!strcmp(argv[i], "--quiet")) {
            quiet = 1;
        } else if (argv[i][0] == '-' || path) {
            fprintf(stderr, "glint: cost: unexpected argument '%s'.\n", argv[i]);
            help(stderr);
            return 2;
        } else {
            path = argv[i];
        }
    }
    if (!path || !out) {
        fprintf(stderr, "glint: cost needs a SCENE file and --out DIR.\n");
        help(stderr);
        return 2;
    }
    opt.progress = !quiet;
    rc = glint_cli_load_scene(path, &scene);
    if (rc) return rc;
    glint_error_clear(&err);
    st = glint_cost_study(scene, &opt, out, &res, &err);
    glint_scene_destroy(scene);
    if (st != GLINT_OK) {
        fprintf(stderr, "glint: cost: %s\n", err.message);
        return (int)st;
    }
    if (res.warning[0]) fprintf(stderr, "glint: warning: %s\n", res.warning);
    for (k = 0; k < GLINT_COST_KNOB_COUNT; k++)
        if (res.conclusions[k][0])
            printf("%s: %s\n", glint_cost_knob_name((enum glint_cost_knob)k), res.conclusions[k]);
    return 0;
}
