/* glint-mpi: what every distributed command shares: agreeing on rank 0's status
 * and ending the job after a failure only one rank sees. */
#define _POSIX_C_SOURCE 200809L
#include <mpi.h>
#include <pthread.h>
#include <stdio.h>
#include <stdlib.h>
#include <time.h>

#include "cli/mpi_cmd.h"
#include "util/interrupt.h"

glint_status glint_mpi_agree(glint_status status, int *done)
{
    int word[2] = {(int)status, *done};
    MPI_Bcast(word, 2, MPI_INT, 0, MPI_COMM_WORLD);
    *done = word[1];
    return (glint_status)word[0];
}

glint_status glint_mpi_setup(int argc, char **argv, glint_mpi_setup_fn setup, void *cmd,
                             int *done)
{
    glint_status st = GLINT_OK, own;
    int rank = 0;
    MPI_Comm_rank(MPI_COMM_WORLD, &rank);
    *done = 0;
    if (rank == 0) st = setup(argc, argv, 1, cmd, done);
    st = glint_mpi_agree(st, done);
    if (rank == 0 || st != GLINT_OK || *done) return st;
    own = setup(argc, argv, 0, cmd, done);
    if (own != GLINT_OK) glint_mpi_abort(own, "cannot load the scene rank 0 loaded.");
    return own;
}

glint_status glint_mpi_wait(MPI_Status *status, struct glint_error *err)
{
    const struct timespec pause = {0, GLINT_MPI_POLL_NS};
    int flag = 0;
    for (;;) {
        MPI_Iprobe(MPI_ANY_SOURCE, MPI_ANY_TAG, MPI_COMM_WORLD, &flag, status);
        if (flag) return GLINT_OK;
        if (glint_interrupt_signal()) return glint_interrupt_check("the run", err);
        nanosleep(&pause, NULL);
    }
}

glint_status glint_mpi_serve(const struct glint_mpi_server *sv, int workers,
                             struct glint_error *err)
{
    pthread_t thread;
    glint_status st = GLINT_OK;
    if (pthread_create(&thread, NULL, sv->work, sv->ctx) != 0)
        return glint_error_set(err, GLINT_ENOMEM, "Cannot start rank 0's work thread.");
    while (workers > 0 && st == GLINT_OK) {
        MPI_Status status;
        st = glint_mpi_wait(&status, err);
        if (st == GLINT_OK) st = sv->serve(sv->ctx, &status, &workers, err);
    }
    if (st != GLINT_OK) sv->stop(sv->ctx); /* the thread ends after its piece */
    pthread_join(thread, NULL);
    return st;
}

int glint_mpi_node_ranks(void)
{
    MPI_Comm node;
    int here = 1;
    MPI_Comm_split_type(MPI_COMM_WORLD, MPI_COMM_TYPE_SHARED, 0, MPI_INFO_NULL, &node);
    MPI_Comm_size(node, &here);
    MPI_Comm_free(&node);
    return here;
}

/* The most ranks on one machine (a collective). */
int glint_mpi_ranks_per_node(void)
{
    int here = glint_mpi_node_ranks(), most = 1;
    MPI_Allreduce(&here, &most, 1, MPI_INT, MPI_MAX, MPI_COMM_WORLD);
    return most;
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
