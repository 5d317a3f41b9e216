/* glint-mpi: the driver on MPI. `mpirun -n N glint-mpi render|cost|report ...`
 * takes glint's options and writes what glint writes; the other commands are
 * glint's own (run them with glint). A separate executable, so that glint itself
 * never links or loads MPI. */
#include <mpi.h>
#include <stdio.h>
#include <string.h>

#include "cli/mpi_cmd.h"
#include "util/interrupt.h"

struct mpi_command {
    const char *name;
    glint_status (*run)(int argc, char **argv);
};

static const struct mpi_command mpi_commands[] = {
    {"render", glint_mpi_render},
    {"cost", glint_mpi_cost},
    {"report", glint_mpi_report},
};

static void mpi_usage(FILE *out)
{
    fprintf(out, "usage: mpirun -n N glint-mpi render SCENE [glint render's options]\n"
                 "       mpirun -n N glint-mpi cost SCENE --out DIR [glint cost's options]\n"
                 "       mpirun -n N glint-mpi report --out DIR [glint report's options]\n"
                 "glint-mpi spreads a render's tiles, a cost study's timed renders or a\n"
                 "report's scenes over the MPI ranks (docs/cluster.md); every other\n"
                 "command is glint's.\n");
}

static glint_status mpi_dispatch(int argc, char **argv, int rank)
{
    size_t i;
    int help = argc >= 2 && (strcmp(argv[1], "--help") == 0 || strcmp(argv[1], "-h") == 0);
    if (argc >= 2)
        for (i = 0; i < sizeof mpi_commands / sizeof mpi_commands[0]; i++)
            if (strcmp(argv[1], mpi_commands[i].name) == 0)
                return mpi_commands[i].run(argc - 1, argv + 1);
    if (rank != 0) return help ? GLINT_OK : GLINT_EUSAGE;
    if (help) {
        mpi_usage(stdout);
        return GLINT_OK;
    }
    if (argc >= 2) fprintf(stderr, "glint-mpi: unknown command '%s'.\n\n", argv[1]);
    mpi_usage(stderr);
    return GLINT_EUSAGE;
}

int main(int argc, char **argv)
{
    int provided = 0, rank = 0;
    glint_status st;
    /* only the main thread calls MPI (rank 0 renders on a second thread) */
    if (MPI_Init_thread(&argc, &argv, MPI_THREAD_FUNNELED, &provided) != MPI_SUCCESS) {
        fprintf(stderr, "glint-mpi: MPI_Init_thread failed; run it under mpirun or srun.\n");
        return glint_status_exit_code(GLINT_EIO);
    }
    MPI_Comm_rank(MPI_COMM_WORLD, &rank);
    if (provided < MPI_THREAD_FUNNELED)
        glint_mpi_abort(GLINT_EIO, "this MPI library cannot run MPI beside other threads "
                                   "(MPI_THREAD_FUNNELED).");
    glint_interrupt_install();
    st = mpi_dispatch(argc, argv, rank);
    /* stopped by a signal while other ranks may wait for this one: end the job */
    if (st == GLINT_EINTERRUPTED) glint_mpi_abort(st, "interrupted; no output was written.");
    MPI_Finalize();
    return glint_status_exit_code(st);
}
