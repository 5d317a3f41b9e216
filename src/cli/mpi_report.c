/* mpirun -n N glint-mpi report --out DIR ...: the scenes of one report over N
 * ranks.
 *
 * Rank 0 starts the report (report/report.h: OUT's lock, the scene list, the
 * staging directory in OUT) and sends the staging directory's path to the other
 * ranks, which join it: the same scene list, each scene's files written into that
 * directory, so the ranks must share OUT's file system (one machine, or a cluster
 * file system: docs/cluster.md). Rank 0 hands the scenes out one at a time and
 * runs scenes itself on a second thread, as glint-mpi render does; a worker sends
 * a scene's record (verdict, metrics, statistics) with its next request. Rank 0
 * then finishes alone: the validation suites, the curves, the documents, and the
 * move into OUT. The verdicts are glint report's; the times, when ranks share a
 * machine, are contended, and summary.json and index.html say so. */
#define _POSIX_C_SOURCE 200809L
#include <mpi.h>
#include <pthread.h>
#include <stdint.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

#include "cli/mpi_cmd.h"
#include "cli/report_cmd.h"
#include "util/interrupt.h"

enum { TAG_RESULT = 21, TAG_SCENE = 22 };

/* The scenes not handed out yet (rank 0), shared by its two threads. */
struct scene_pool {
    pthread_mutex_t lock;
    struct glint_report_job *job;
    int next, count, done;
    unsigned char *buf;  /* one worker's message */
};

static int pool_take(struct scene_pool *p)
{
    int i = -1;
    pthread_mutex_lock(&p->lock);
    if (p->next < p->count) i = p->next++;
    pthread_mutex_unlock(&p->lock);
    return i;
}

static void pool_done(struct scene_pool *p)
{
    pthread_mutex_lock(&p->lock);
    p->done++;
    pthread_mutex_unlock(&p->lock);
}

/* Rank 0's second thread: scenes from the pool until none are left or a signal. */
static void *scene_thread_main(void *arg)
{
    struct scene_pool *p = arg;
    int i;
    while ((i = pool_take(p)) >= 0) {
        if (glint_report_job_scene(p->job, i) == GLINT_EINTERRUPTED) break;
        pool_done(p);
    }
    return NULL;
}

/* ---- the message: int32 scene, then its record (scene -1: none yet) ---------- */

static size_t message_bytes(void)
{
    return sizeof(int32_t) + glint_report_scene_record_size();
}

/* One worker's message: its last scene's record in, its next scene out. */
static glint_status serve_one(void *ctx, const MPI_Status *status, int *workers,
                              struct glint_error *err)
{
    struct scene_pool *p = ctx;
    unsigned char *buf = p->buf;
    int bytes = 0, reply;
    int32_t i;
    MPI_Get_count(status, MPI_BYTE, &bytes);
    if (bytes != (int)sizeof i && (size_t)bytes != message_bytes())
        return glint_error_set(err, GLINT_EIO, "A worker sent a message of %d bytes, not a "
                                               "scene of this report.", bytes);
    MPI_Recv(buf, bytes, MPI_BYTE, status->MPI_SOURCE, TAG_RESULT, MPI_COMM_WORLD,
             MPI_STATUS_IGNORE);
    memcpy(&i, buf, sizeof i);
    if (i >= p->count || (i >= 0 && (size_t)bytes != message_bytes()))
        return glint_error_set(err, GLINT_EIO, "A worker sent scene %d of %d in %d bytes.",
                               (int)i, p->count, bytes);
    if (i >= 0) {
        glint_report_job_put_scene(p->job, i, buf + sizeof i);
        pool_done(p);
    }
    reply = pool_take(p);
    MPI_Send(&reply, 1, MPI_INT, status->MPI_SOURCE, TAG_SCENE, MPI_COMM_WORLD);
    if (reply < 0) (*workers)--; /* that worker is done */
    return GLINT_OK;
}

static void pool_stop(void *ctx)
{
    struct scene_pool *p = ctx;
    pthread_mutex_lock(&p->lock);
    p->next = p->count;
    pthread_mutex_unlock(&p->lock);
}

static glint_status report_rank0(struct scene_pool *p, int ranks, struct glint_error *err)
{
    const struct glint_mpi_server sv = {scene_thread_main, serve_one, pool_stop, p};
    glint_status st;
    p->buf = malloc(message_bytes());
    if (p->buf == NULL) return glint_error_set(err, GLINT_ENOMEM, "Not enough memory for a scene.");
    st = glint_mpi_serve(&sv, ranks - 1, err);
    free(p->buf);
    if (st == GLINT_OK) st = glint_interrupt_check("the report", err);
    if (st == GLINT_OK && p->done != p->count)
        st = glint_error_set(err, GLINT_EIO, "Only %d of the %d scenes were done.", p->done,
                             p->count);
    return st;
}

/* ---- a worker ------------------------------------------------------------------ */

static void report_worker(struct glint_report_job *job)
{
    unsigned char *buf = malloc(message_bytes());
    int32_t i = -1;
    int size = (int)sizeof i, next;
    if (buf == NULL) glint_mpi_abort(GLINT_ENOMEM, "not enough memory for a scene.");
    for (;;) {
        memcpy(buf, &i, sizeof i);
        MPI_Send(buf, size, MPI_BYTE, 0, TAG_RESULT, MPI_COMM_WORLD);
        MPI_Recv(&next, 1, MPI_INT, 0, TAG_SCENE, MPI_COMM_WORLD, MPI_STATUS_IGNORE);
        if (next < 0) break;
        if (glint_report_job_scene(job, next) == GLINT_EINTERRUPTED)
            glint_mpi_abort(GLINT_EINTERRUPTED, "interrupted; the report stopped.");
        i = next;
        glint_report_job_get_scene(job, next, buf + sizeof i);
        size = (int)message_bytes();
    }
    free(buf);
}

/* ---- the command -------------------------------------------------------------- */

static glint_status setup_report(int argc, char **argv, int rank0, void *cmd, int *done)
{
    glint_status st = glint_report_cmd_setup(argc, argv, cmd, done);
    struct glint_report_cmd *c = cmd;
    if (!rank0) c->o.run.progress = 0;
    return st;
}

/* Rank 0 starts the job and tells the others its staging directory and scene
 * count ("" when it failed); they join it. A collective. */
static glint_status start_all(struct glint_report_cmd *c, int rank, struct glint_report_job **job,
                              struct glint_error *err)
{
    char staging[GLINT_PATH_MAX + 64] = "";
    int count = -1, done = 0;
    glint_status st = GLINT_OK;
    if (rank == 0) {
        c->o.run.progress = 0; /* a line for rank 0's scenes alone would mislead */
        st = glint_report_job_start(&c->o.run, job, err);
        if (st == GLINT_OK) {
            snprintf(staging, sizeof staging, "%s", glint_report_job_staging(*job));
            count = glint_report_job_scene_count(*job);
        }
    }
    st = glint_mpi_agree(st, &done);
    if (st != GLINT_OK) return st;
    MPI_Bcast(staging, (int)sizeof staging, MPI_CHAR, 0, MPI_COMM_WORLD);
    MPI_Bcast(&count, 1, MPI_INT, 0, MPI_COMM_WORLD);
    if (rank == 0) return GLINT_OK;
    st = glint_report_job_join(&c->o.run, staging, job, err);
    if (st != GLINT_OK) glint_mpi_abort(st, err->message);
    if (glint_report_job_scene_count(*job) != count)
        glint_mpi_abort(GLINT_EIO, "this rank sees another list of scenes than rank 0 (the "
                                   "ranks must share the scene directory).");
    return GLINT_OK;
}

glint_status glint_mpi_report(int argc, char **argv)
{
    static struct glint_report_cmd c; /* ~4 KB of paths: off the stack */
    struct glint_report_job *job = NULL;
    struct glint_error err;
    glint_status st;
    int rank = 0, ranks = 1, done = 0, contended;

    MPI_Comm_rank(MPI_COMM_WORLD, &rank);
    MPI_Comm_size(MPI_COMM_WORLD, &ranks);
    st = glint_mpi_setup(argc, argv, setup_report, &c, &done);
    if (st != GLINT_OK || done) return st;
    glint_error_clear(&err);
    st = start_all(&c, rank, &job, &err);
    contended = glint_mpi_ranks_per_node();
    if (st != GLINT_OK) {
        if (rank == 0) fprintf(stderr, "glint-mpi: report: %s\n", err.message);
    } else if (rank != 0) {
        report_worker(job);
    } else {
        struct scene_pool pool = {.job = job};
        struct glint_report_outcome outcome;
        pool.count = glint_report_job_scene_count(job);
        pthread_mutex_init(&pool.lock, NULL);
        st = report_rank0(&pool, ranks, &err);
        pthread_mutex_destroy(&pool.lock);
        if (st != GLINT_OK) { /* the workers may wait for rank 0: end the job */
            fprintf(stderr, "glint-mpi: report: %s\n", err.message);
            glint_report_job_destroy(job); /* the staging directory goes, OUT stays */
            glint_mpi_abort(st, "the report stopped before every scene was in; OUT was left "
                                "as it was.");
        }
        glint_report_job_set_contended(job, contended);
        st = glint_report_job_finish(job, &outcome, &err);
        if (st != GLINT_OK) {
            fprintf(stderr, "glint-mpi: report: %s\n", err.message);
        } else {
            st = glint_report_cmd_print(&c, &outcome);
            if (contended > 1)
                fprintf(stderr, "glint-mpi: report: the times are contended: %d ranks worked at "
                                "once on one machine (summary.json says so).\n", contended);
        }
    }
    glint_report_job_destroy(job);
    return st;
}
