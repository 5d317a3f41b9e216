/* glint report [--scenes DIR] --out DIR ...: the reference-diff report
 * (src/report/report.h). Progress goes to stderr only when it is a terminal. */
#define _POSIX_C_SOURCE 200809L
#include <limits.h>
#include <stddef.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>
#include <unistd.h>

#include "cli/common.h"
#include "cli/commands.h"
#include "cli/report_cmd.h"
#include "report/report.h"
#include "scene/scene.h"

static const struct glint_opt report_opts[] = {
    {.name = "scenes", .kind = GLINT_OPT_TEXT,
     .offset = offsetof(struct report_opts, run.scenes_dir), .metavar = "DIR",
     .help = "scene directory (default: scenes)"},
    GLINT_CLI_OUT_DIR_OPT(struct report_opts, run.out_dir),
    {.name = "use-refs", .kind = GLINT_OPT_FLAG,
     .offset = offsetof(struct report_opts, run.use_refs),
     .help = "use the committed POV-Ray render of povray_refs/ when its .pov equals what "
             "the exporter writes now (else render)"},
    {.name = "refs", .kind = GLINT_OPT_TEXT, .offset = offsetof(struct report_opts, run.refs_dir),
     .metavar = "DIR",
     .help = "committed references (default: povray_refs beside the scene directory, else "
             "the source tree's)"},
    {.name = "thresholds", .kind = GLINT_OPT_TEXT,
     .offset = offsetof(struct report_opts, run.thresholds), .metavar = "FILE",
     .help = "pass criteria (default: REFS/thresholds.txt)"},
    GLINT_CLI_SIZE_OPTS(struct report_opts, run.width, run.height,
                        "render every scene at this width (with --height)",
                        "render every scene at this height (with --width)"),
    GLINT_CLI_THREADS_OPT(struct report_opts, run.threads),
    {.name = "validation-dir", .kind = GLINT_OPT_TEXT,
     .offset = offsetof(struct report_opts, run.validation_dir), .metavar = "DIR",
     .help = "where the validation_* suites are (default: the directory of this glint "
             "executable)"},
    {.name = "no-validation", .kind = GLINT_OPT_FLAG,
     .offset = offsetof(struct report_opts, no_validation),
     .help = "do not run the validation suites"},
    {.name = "cost", .kind = GLINT_OPT_FLAG, .offset = offsetof(struct report_opts, run.cost),
     .help = "also run `glint cost` on every scene"},
    {.name = "glsl", .kind = GLINT_OPT_FLAG, .offset = offsetof(struct report_opts, run.glsl),
     .help = "also render every scene the GLSL back end supports in fp32 and fp64 and "
             "compare each with the C tracer (needs OpenGL 4.5; docs/glsl.md)"},
};

static const struct glint_cmd_spec report_spec = {
    .name = "report",
    .synopsis = "usage: glint report [--scenes DIR] --out DIR [--use-refs] [--width W --height H]\n"
                "                    [--threads N] [--validation-dir DIR | --no-validation]\n"
                "                    [--refs DIR] [--thresholds FILE] [--cost] [--glsl]\n",
    .about = "For every scene DIR/*.yaml (sorted; default scenes/): renders it with glint,\n"
             "renders the exported .pov with POV-Ray 3.7, compares the two on linear values\n"
             "against the scene's thresholds and draws a heat map of the differences; then\n"
             "runs the validation suites and draws the Fresnel, Snell and Beer curves.\n"
             "Writes OUT/index.html (offline, relative links), OUT/summary.json and\n"
             "OUT/summary.csv, with the images under OUT/scenes/NAME/.\n",
    .epilogue = "exit codes: 0 everything passed, 1 a scene failed its thresholds or a suite\n"
                "failed (the report is still written), 2 usage error, 3 invalid scene,\n"
                "4 I/O error, or a scene could not be compared (POV-Ray missing, crashed or\n"
                "past $GLINT_POVRAY_TIMEOUT seconds, default 600), or another glint report\n"
                "is writing into DIR; 130 SIGINT, 143 SIGTERM (DIR is left as it was)\n",
    GLINT_OPTS_TABLE(report_opts),
    .operands = "no operands", .min_operands = 0, .max_operands = 0,
};

glint_status glint_report_cmd_setup(int argc, char **argv, struct glint_report_cmd *c,
                                   int *done)
{
    struct report_opts *o = &c->o;
    struct glint_opts_result args;
    char exe[GLINT_PATH_MAX];
    int have_exe;
    glint_status st;

    memset(c, 0, sizeof *c);
    *done = 1;
    glint_report_options_init(&o->run);
    st = glint_opts_parse(&report_spec, argc, argv, o, &args);
    if (st != GLINT_OK || args.help) return st;
    if ((o->run.width > 0) != (o->run.height > 0))
        return glint_opts_refuse("report", "--width and --height go together.");
    if (o->no_validation && o->run.validation_dir != NULL)
        return glint_opts_refuse("report",
                                 "--validation-dir and --no-validation exclude each other.");

    have_exe = glint_cli_exe_path(exe, sizeof exe) == 0;
    if (have_exe) {
        char *slash;
        snprintf(c->exe_dir, sizeof c->exe_dir, "%s", exe);
        slash = strrchr(c->exe_dir, '/');
        if (slash != NULL) *slash = '\0';
    }
    if (!o->no_validation && o->run.validation_dir == NULL && have_exe)
        o->run.validation_dir = c->exe_dir;
    o->run.progress = isatty(STDERR_FILENO);
    *done = 0;
    return GLINT_OK;
}

glint_status glint_report_cmd_print(const struct glint_report_cmd *c,
                                    const struct glint_report_outcome *outcome)
{
    printf("glint report: %s/index.html: %d of %d scenes pass (%d fail, %d errors), "
           "%d of %d validation suites pass, %.1f s\n",
           c->o.run.out_dir, outcome->scenes_passed, outcome->scenes, outcome->scenes_failed,
           outcome->scenes_error, outcome->suites - outcome->suites_failed, outcome->suites,
           outcome->seconds);
    /* a scene that could not be run outweighs one that failed its thresholds */
    if (outcome->worst_error != GLINT_OK) return outcome->worst_error;
    return outcome->scenes_failed > 0 || outcome->suites_failed > 0 ? GLINT_ECOMPARE : GLINT_OK;
}

glint_status glint_cmd_report(int argc, char **argv)
{
    struct glint_report_cmd c;
    struct glint_report_outcome outcome;
    struct glint_error err;
    glint_status st;
    int done;

    st = glint_report_cmd_setup(argc, argv, &c, &done);
    if (st != GLINT_OK || done) return st;
    glint_error_clear(&err);
    st = glint_report_run(&c.o.run, &outcome, &err);
    if (st != GLINT_OK) return glint_cli_fail(st, &err);
    return glint_report_cmd_print(&c, &outcome);
}
