/* glint report [--scenes DIR] --out DIR ...: the reference-diff report
 * (src/report/report.h). Progress goes to stderr only when it is a terminal. */
#define _POSIX_C_SOURCE 200809L
#include <limits.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>
#include <unistd.h>

#include "cli/args.h"
#include "cli/commands.h"
#include "report/report.h"
#include "scene/scene.h"

static void usage(FILE *out)
{
    fprintf(out,
            "usage: glint report [--scenes DIR] --out DIR [--use-refs] [--width W --height H]\n"
            "                    [--threads N] [--validation-dir DIR | --no-validation]\n"
            "                    [--refs DIR] [--thresholds FILE] [--cost]\n"
            "\n"
            "For every scene DIR/*.yaml (sorted; default scenes/): renders it with glint,\n"
            "renders the exported .pov with POV-Ray 3.7, compares the two on linear values\n"
            "against the scene's thresholds and draws a heat map of the differences; then\n"
            "runs the validation suites and draws the Fresnel, Snell and Beer curves.\n"
            "Writes OUT/index.html (offline, relative links), OUT/summary.json and\n"
            "OUT/summary.csv, with the images under OUT/scenes/NAME/.\n"
            "\n"
            "  --scenes DIR          scene directory (default: scenes)\n"
            "  --out DIR             output directory (created if missing)\n"
            "  --use-refs            use the committed POV-Ray render of povray_refs/ when its\n"
            "                        .pov equals what the exporter writes now (else render)\n"
            "  --refs DIR            committed references (default: povray_refs beside the\n"
            "                        scene directory, else the source tree's)\n"
            "  --thresholds FILE     pass criteria (default: REFS/thresholds.txt)\n"
            "  --width W --height H  render every scene at this size\n"
            "  --threads N           glint and POV-Ray threads (default: all CPUs)\n"
            "  --validation-dir DIR  where the validation_* suites are (default: the\n"
            "                        directory of this glint executable)\n"
            "  --no-validation       do not run the validation suites\n"
            "  --cost                also run `glint cost` on every scene\n"
            "\n"
            "exit codes: 0 everything passed, 1 a scene failed its thresholds or a suite\n"
            "failed (the report is still written), 2 usage error, 3 invalid scene,\n"
            "4 I/O error (including POV-Ray missing)\n");
}

/* The directory of the running executable (from /proc/self/exe) into dir. */
static int exe_path(char *path, size_t size)
{
    ssize_t n = readlink("/proc/self/exe", path, size - 1);
    if (n <= 0) return -1;
    path[n] = '\0';
    return 0;
}

int glint_cmd_report(int argc, char **argv)
{
    struct glint_report_options opt;
    struct glint_report_outcome outcome;
    struct glint_error err;
    char exe[GLINT_PATH_MAX], exe_dir[GLINT_PATH_MAX];
    int i, no_validation = 0, have_exe;
    glint_status st;

    glint_report_options_init(&opt);
    for (i = 1; i < argc; i++) {
        const char *a = argv[i], *v;
        if (glint_args_is_help(a)) {
            usage(stdout);
            return 0;
        } else if (!strcmp(a, "--scenes")) {
            if (!(v = glint_args_value(argc, argv, &i))) return 2;
            opt.scenes_dir = v;
        } else if (!strcmp(a, "--out")) {
            if (!(v = glint_args_value(argc, argv, &i))) return 2;
            opt.out_dir = v;
        } else if (!strcmp(a, "--refs")) {
            if (!(v = glint_args_value(argc, argv, &i))) return 2;
            opt.refs_dir = v;
        } else if (!strcmp(a, "--thresholds")) {
            if (!(v = glint_args_value(argc, argv, &i))) return 2;
            opt.thresholds = v;
        } else if (!strcmp(a, "--use-refs")) {
            opt.use_refs = 1;
        } else if (!strcmp(a, "--width")) {
            if (!(v = glint_args_value(argc, argv, &i)) ||
                glint_args_int(a, v, 1, 100000, &opt.width))
                return 2;
        } else if (!strcmp(a, "--height")) {
            if (!(v = glint_args_value(argc, argv, &i)) ||
                glint_args_int(a, v, 1, 100000, &opt.height))
                return 2;
        } else if (!strcmp(a, "--threads")) {
            if (!(v = glint_args_value(argc, argv, &i)) ||
                glint_args_int(a, v, 1, 256, &opt.threads))
                return 2;
        } else if (!strcmp(a, "--validation-dir")) {
            if (!(v = glint_args_value(argc, argv, &i))) return 2;
            opt.validation_dir = v;
        } else if (!strcmp(a, "--no-validation")) {
            no_validation = 1;
        } else if (!strcmp(a, "--cost")) {
            opt.cost = 1;
        } else {
            fprintf(stderr, "glint: report: unexpected argument '%s' (see glint report --help).\n",
                    a);
            return 2;
        }
    }
    if (opt.out_dir == NULL) {
        fprintf(stderr, "glint: report needs --out DIR.\n");
        usage(stderr);
        return 2;
    }
    if ((opt.width > 0) != (opt.height > 0)) {
        fprintf(stderr, "glint: --width and --height go together.\n");
        return 2;
    }
    if (no_validation && opt.validation_dir != NULL) {
        fprintf(stderr, "glint: --validation-dir and --no-validation exclude each other.\n");
        return 2;
    }

    have_exe = exe_path(exe, sizeof exe) == 0;
    if (have_exe) {
        char *slash;
        snprintf(exe_dir, sizeof exe_dir, "%s", exe);
        slash = strrchr(exe_dir, '/');
        if (slash != NULL) *slash = '\0';
        opt.glint_exe = exe;
    }
    if (!no_validation && opt.validation_dir == NULL && have_exe) opt.validation_dir = exe_dir;
    opt.progress = isatty(STDERR_FILENO);

    glint_error_clear(&err);
    st = glint_report_run(&opt, &outcome, &err);
    if (st != GLINT_OK) {
        fprintf(stderr, "glint: %s\n", err.message);
        return (int)st;
    }
    printf("glint report: %s/index.html: %d of %d scenes pass (%d fail, %d errors), "
           "%d of %d validation suites pass, %.1f s\n",
           opt.out_dir, outcome.scenes_passed, outcome.scenes, outcome.scenes_failed,
           outcome.scenes_error, outcome.suites - outcome.suites_failed, outcome.suites,
           outcome.seconds);
    return glint_report_exit_code(&outcome);
}
