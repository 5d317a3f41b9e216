/* glint experiment NAME [SCENE] [-o FILE.csv]: an optics experiment's sweep
 * through the renderer as CSV (study/experiment.h). */
#define _POSIX_C_SOURCE 200809L
#include <stddef.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

#include "cli/commands.h"
#include "cli/common.h"
#include "study/experiment.h"
#include "util/fileio.h"

struct experiment_opts {
    const char *out;
};

static const struct glint_opt experiment_opts[] = {
    {.name = "output", .short_name = 'o', .kind = GLINT_OPT_TEXT,
     .offset = offsetof(struct experiment_opts, out), .metavar = "FILE.csv",
     .help = "write the CSV to FILE.csv (atomically) instead of stdout"},
};

static const struct glint_cmd_spec experiment_spec = {
    .name = "experiment",
    .synopsis = "usage: glint experiment slab|prism|lens [-o FILE.csv]\n"
                "       glint experiment furnace SCENE [-o FILE.csv]\n",
    .about = "Traces an optics experiment's rays through the renderer (the probe of\n"
             "glint trace-ray) and prints its sweep as CSV (%.17g), the closed form beside\n"
             "the traced value: slab (lateral displacement against theta_i, n = 1.33, 1.5,\n"
             "2.42), prism (deviation against theta_i), lens (axis crossing against ray\n"
             "height, with the paraxial back focal distance), furnace (SCENE's mean\n"
             "deficit 1 - pixel / background against depth 0..16, beside the mean weight\n"
             "the limits cut). The validation suites check these values to tolerance.\n",
    GLINT_OPTS_TABLE(experiment_opts),
    .operands = "an experiment: slab, prism, lens or furnace", .min_operands = 1,
    .max_operands = 2,
};

/* The sweep into memory, then to -o (atomically) or stdout. */
static glint_status emit(const char *name, const struct glint_scene *scene, const char *out)
{
    struct glint_error err;
    char *data = NULL;
    size_t len = 0;
    FILE *f = open_memstream(&data, &len);
    glint_status st;
    glint_error_clear(&err);
    if (!f) {
        fprintf(stderr, "glint: experiment: out of memory.\n");
        return GLINT_ENOMEM;
    }
    st = glint_experiment_csv(name, scene, f, &err);
    if (fclose(f) != 0 && st == GLINT_OK) st = glint_error_set(&err, GLINT_ENOMEM, "out of memory.");
    if (st == GLINT_OK && out) {
        st = glint_fileio_write_atomic(out, data, len, &err);
    } else if (st == GLINT_OK) {
        fwrite(data, 1, len, stdout);
        if (fflush(stdout) != 0)
            st = glint_error_set(&err, GLINT_EIO, "writing the CSV to stdout failed.");
    }
    if (st != GLINT_OK) fprintf(stderr, "glint: experiment: %s\n", err.message);
    free(data);
    return st;
}

glint_status glint_cmd_experiment(int argc, char **argv)
{
    struct experiment_opts o = {NULL};
    struct glint_opts_result args;
    struct glint_scene *scene = NULL;
    struct glint_error err;
    const char *name;
    glint_status st = glint_opts_parse(&experiment_spec, argc, argv, &o, &args);
    if (st != GLINT_OK || args.help) return st;
    name = args.operands[0];
    if (strcmp(name, "furnace") != 0 && !glint_experiment_known(name))
        return glint_opts_refuse("experiment", "unknown experiment '%s': slab, prism, lens or furnace.",
                                 name);
    if ((strcmp(name, "furnace") == 0) != (args.noperands == 2))
        return glint_opts_refuse("experiment", "%s", strcmp(name, "furnace") == 0
                                                         ? "furnace takes a SCENE to measure."
                                                         : "only furnace takes a SCENE.");
    if (o.out && (st = glint_fileio_check_writable(o.out, &err)) != GLINT_OK) {
        fprintf(stderr, "glint: experiment: %s\n", err.message);
        return st;
    }
    if (args.noperands == 2 && (st = glint_cli_load_scene(args.operands[1], &scene)) != GLINT_OK)
        return st;
    st = emit(name, scene, o.out);
    glint_scene_destroy(scene);
    return st;
}
