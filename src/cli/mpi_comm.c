/* glint-mpi: what every distributed command shares: agreeing on rank 0's status
 * and ending the job after a failure only one rank sees. */
#include <mpi.h>
#include <stdio.h>
#include <stdlib.h>

#include "cli/mpi_cmd.h"
#include "util/interrupt.h"

glint_status glint_mpi_agree(glint_status status, int *done)
{
    int word[2] = {(int)status, *done};
    MPI_Bcast(word, 2, MPI_INT, 0, MPI_COMM_WORLD);
    *done = word[1];
    return (glint_status)word[0];
}

_Noreturn void glint_mpi_abort(glint_status st, const char *message)
{
    int rank = -1;
    MPI_Comm_rank(MPI_COMM_WORLD, &rank);
    fprintf(stderr, "glint-mpi: rank %d: %s\n", rank, message);
    fflush(NULL);
    /* MPI_Abort ends every rank of the job; mpirun reports which one called it */
    MPI_Abort(MPI_COMM_WORLD, st == GLINT_EINTERRUPTED ? glint_interrupt_exit_code()
                                                       : glint_status_exit_code(st));
    abort(); /* MPI_Abort does not return; this is for the compiler */
}
