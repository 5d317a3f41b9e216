/* glint cost, in pieces: parsing and loading, then printing the conclusions. glint
 * cost (cmd_cost.c) runs the whole study between them; glint-mpi (mpi_cost.c)
 * spreads its jobs over MPI ranks between them. */
#ifndef GLINT_CLI_COST_CMD_H
#define GLINT_CLI_COST_CMD_H

#include "scene/scene.h"
#include "study/cost.h"

struct cost_opts {
    struct glint_cost_options study;
    const char *out;
    int quiet;
};

struct glint_cost_cmd {
    struct cost_opts o;
    struct glint_scene *scene;
};

/* Parses `cost`'s arguments (argv[0] is "cost") and loads the scene; messages go
 * to stderr. *done is set when there is nothing more to do (--help, or a status
 * other than GLINT_OK). glint_cost_cmd_destroy frees c in every case. */
glint_status glint_cost_cmd_setup(int argc, char **argv, struct glint_cost_cmd *c, int *done);

/* The warning (stderr) and one conclusion a line (stdout). */
void glint_cost_cmd_print(const struct glint_cost_results *res);

void glint_cost_cmd_destroy(struct glint_cost_cmd *c);

#endif
