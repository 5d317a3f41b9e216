/* glint report, in pieces: parsing, then printing the outcome. glint report
 * (cmd_report.c) runs the whole report between them; glint-mpi (mpi_report.c)
 * spreads its scenes over MPI ranks between them. */
#ifndef GLINT_CLI_REPORT_CMD_H
#define GLINT_CLI_REPORT_CMD_H

#include "report/report.h"
#include "scene/scene.h"

struct report_opts {
    struct glint_report_options run;
    int no_validation;
};

struct glint_report_cmd {
    struct report_opts o;
    char exe_dir[GLINT_PATH_MAX]; /* the default validation directory */
};

/* Parses `report`'s arguments (argv[0] is "report"); messages go to stderr. *done
 * is set when there is nothing more to do (--help, or a status other than OK). */
glint_status glint_report_cmd_setup(int argc, char **argv, struct glint_report_cmd *c,
                                   int *done);

/* The one-line summary on stdout; returns the status of the outcome (1 when a
 * scene or suite failed, the worst error when a scene could not be run). */
glint_status glint_report_cmd_print(const struct glint_report_cmd *c,
                                    const struct glint_report_outcome *outcome);

#endif
