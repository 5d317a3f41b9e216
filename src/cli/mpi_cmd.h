/* glint-mpi: the commands that spread their work over MPI ranks (mpi_*.c, linked
 * into glint-mpi only, never into libglint or glint). Each runs on every rank;
 * rank 0 parses first and tells the others whether to go on, hands out the work,
 * gathers it and writes every output; a worker rank writes nothing. */
#ifndef GLINT_CLI_MPI_CMD_H
#define GLINT_CLI_MPI_CMD_H

#include "util/error.h"

/* mpirun -n N glint-mpi render ...: argv[0] is "render". */
glint_status glint_mpi_render(int argc, char **argv);

/* Rank 0's status and done flag of a step every rank takes (parsing, loading),
 * broadcast (a collective: every rank calls it), so all ranks go on or stop
 * together. Returns rank 0's status and sets *done to rank 0's flag. */
glint_status glint_mpi_agree(glint_status status, int *done);

/* Stops every rank after a failure no other rank can see (a worker's render
 * failed, rank 0 was interrupted while workers wait): prints
 * "glint-mpi: rank R: MESSAGE" and aborts the job with st's exit code. */
_Noreturn void glint_mpi_abort(glint_status st, const char *message);

#endif
