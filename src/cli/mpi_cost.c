/* mpirun -n N glint-mpi cost SCENE --out DIR ...: the settings of one cost study
 * over N ranks.
 *
 * Every rank loads the scene and makes the same plan (study/cost.h): one job per
 * setting. Rank 0 hands the jobs out one at a time, the knobs' references first
 * (the most expensive renders, and each knob's errors need its reference), and
 * runs jobs itself on a second thread as glint-mpi render does. A worker sends a
 * job's row (times, rays) and its image with its next request; rank 0 takes each
 * image's error against its knob's reference as soon as both are in, so at most
 * the images waiting for a reference are held. The rows are those of glint cost
 * but for the times: each job's renders are the same renders.
 *
 * The times: ranks that share a machine render at once, so each time is a
 * render's under that load. The study says so (conclusions.txt, conclusions.json:
 * "contended", with the largest number of ranks on one machine); run one rank per
 * node (docs/cluster.md) for times taken alone. */
#define _POSIX_C_SOURCE 200809L
#include <mpi.h>
#include <pthread.h>
#include <stdint.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

#include "cli/cost_cmd.h"
#include "cli/mpi_cmd.h"
#include "util/fileio.h"

enum { TAG_RESULT = 11, TAG_JOB = 12 };

/* Rank 0's state, shared by its two threads under lock. */
struct cost_pool {
    pthread_mutex_t lock;
    const struct glint_scene *scene;
    const struct glint_cost_plan *plan;
    int order[GLINT_COST_ROWS_MAX]; /* the jobs in hand-out order */
    int next;                       /* the next of order[] to hand out */
    struct glint_cost_row rows[GLINT_COST_ROWS_MAX];
    struct glint_image images[GLINT_COST_ROWS_MAX]; /* waiting for their reference */
    int reference[GLINT_COST_KNOB_COUNT];           /* each knob's reference job */
    int have[GLINT_COST_ROWS_MAX];                  /* the row is in */
    int done;                                       /* rows in */
};

/* The hand-out order: every knob's reference, then the other settings. */
static void pool_order(struct cost_pool *p)
{
    int j, n = 0;
    for (j = 0; j < p->plan->count; j++) {
        if (p->plan->jobs[j].is_reference) {
            p->order[n++] = j;
            p->reference[p->plan->jobs[j].knob] = j;
        }
    }
    for (j = 0; j < p->plan->count; j++)
        if (!p->plan->jobs[j].is_reference) p->order[n++] = j;
}

static int pool_take(struct cost_pool *p)
{
    int j = -1;
    pthread_mutex_lock(&p->lock);
    if (p->next < p->plan->count) j = p->order[p->next++];
    pthread_mutex_unlock(&p->lock);
    return j;
}

/* The error of job j against the reference ref, then j's image is let go. */
static void pool_compare(struct cost_pool *p, int j, const struct glint_image *ref)
{
    glint_cost_row_error(ref, &p->images[j], &p->rows[j]);
    p->have[j] = 1;
    p->done++;
    if (&p->images[j] != ref) glint_image_destroy(&p->images[j]);
}

/* Files job j's row and image (taken over: *img is emptied), and compares what
 * can be compared now. */
static void pool_put(struct cost_pool *p, int j, const struct glint_cost_row *row,
                     struct glint_image *img)
{
    const struct glint_cost_job *job = &p->plan->jobs[j];
    int ref = p->reference[job->knob], k;
    pthread_mutex_lock(&p->lock);
    p->rows[j] = *row;
    p->images[j] = *img;
    memset(img, 0, sizeof *img);
    if (job->is_reference) {
        for (k = 0; k < p->plan->count; k++)
            if (k != j && p->plan->jobs[k].knob == job->knob && p->images[k].rgb && !p->have[k])
                pool_compare(p, k, &p->images[j]);
        pool_compare(p, j, &p->images[j]);
    } else if (p->have[ref]) {
        pool_compare(p, j, &p->images[ref]);
    }
    pthread_mutex_unlock(&p->lock);
}

static void pool_free(struct cost_pool *p)
{
    int j;
    for (j = 0; j < GLINT_COST_ROWS_MAX; j++) glint_image_destroy(&p->images[j]);
    pthread_mutex_destroy(&p->lock);
}

/* ---- the result message: int32 job, the row's bytes, the image's w*h*3 floats
 * (job -1: none, the first request). Same executable on every rank. ------------ */

static size_t result_bytes(const struct glint_cost_plan *plan)
{
    return sizeof(int32_t) + sizeof(struct glint_cost_row) +
           (size_t)plan->opt.width * (size_t)plan->opt.height * 3u * sizeof(float);
}

/* ---- rank 0 ---------------------------------------------------------------------- */

struct cost_thread {
    struct cost_pool *pool;
    struct glint_progress progress; /* disabled: a line per rank would interleave */
    glint_status st;
    struct glint_error err;
};

static void *cost_thread_main(void *arg)
{
    struct cost_thread *t = arg;
    int j;
    glint_error_clear(&t->err);
    t->st = GLINT_OK;
    while (t->st == GLINT_OK && (j = pool_take(t->pool)) >= 0) {
        struct glint_cost_row row;
        struct glint_image img;
        t->st = glint_cost_run_job(t->pool->scene, t->pool->plan, j, &t->progress, &img, &row,
                                   &t->err);
        if (t->st == GLINT_OK) pool_put(t->pool, j, &row, &img);
        glint_image_destroy(&img);
    }
    return NULL;
}

/* One worker's message: its last job's result (if any) in, its next job out. */
static glint_status serve_one(struct cost_pool *p, const MPI_Status *status, unsigned char *buf,
                              int *workers, struct glint_error *err)
{
    const struct glint_cost_plan *plan = p->plan;
    int bytes = 0, reply;
    int32_t j;
    MPI_Get_count(status, MPI_BYTE, &bytes);
    if (bytes < (int)sizeof j || (size_t)bytes > result_bytes(plan))
        return glint_error_set(err, GLINT_EIO, "A worker sent a message of %d bytes, not a "
                                               "result of this study.", bytes);
    MPI_Recv(buf, bytes, MPI_BYTE, status->MPI_SOURCE, TAG_RESULT, MPI_COMM_WORLD,
             MPI_STATUS_IGNORE);
    memcpy(&j, buf, sizeof j);
    if (j >= 0) {
        struct glint_cost_row row;
        struct glint_image img = {0};
        glint_status st;
        if (j >= plan->count || (size_t)bytes != result_bytes(plan))
            return glint_error_set(err, GLINT_EIO, "A worker sent a result of job %d of %d "
                                                   "in %d bytes.", (int)j, plan->count, bytes);
        memcpy(&row, buf + sizeof j, sizeof row);
        st = glint_image_create(&img, plan->opt.width, plan->opt.height, err);
        if (st != GLINT_OK) return st;
        memcpy(img.rgb, buf + sizeof j + sizeof row, result_bytes(plan) - sizeof j - sizeof row);
        pool_put(p, j, &row, &img);
        glint_image_destroy(&img);
    }
    reply = pool_take(p);
    MPI_Send(&reply, 1, MPI_INT, status->MPI_SOURCE, TAG_JOB, MPI_COMM_WORLD);
    if (reply < 0) (*workers)--; /* that worker is done */
    return GLINT_OK;
}

static glint_status cost_rank0(struct cost_pool *p, int ranks, struct glint_error *err)
{
    struct cost_thread t = {.pool = p};
    unsigned char *buf = malloc(result_bytes(p->plan));
    pthread_t thread;
    glint_status st = GLINT_OK;
    int workers = ranks - 1;
    if (buf == NULL) return glint_error_set(err, GLINT_ENOMEM, "Not enough memory for a result.");
    glint_progress_init(&t.progress, "cost", 0, 0);
    if (pthread_create(&thread, NULL, cost_thread_main, &t) != 0) {
        free(buf);
        return glint_error_set(err, GLINT_ENOMEM, "Cannot start rank 0's study thread.");
    }
    while (workers > 0 && st == GLINT_OK) {
        MPI_Status status;
        st = glint_mpi_wait(&status, err);
        if (st == GLINT_OK) st = serve_one(p, &status, buf, &workers, err);
    }
    if (st != GLINT_OK) { /* stop the thread after its job */
        pthread_mutex_lock(&p->lock);
        p->next = p->plan->count;
        pthread_mutex_unlock(&p->lock);
    }
    pthread_join(thread, NULL);
    free(buf);
    if (st == GLINT_OK && t.st != GLINT_OK) {
        st = t.st;
        *err = t.err;
    }
    if (st == GLINT_OK && p->done != p->plan->count)
        st = glint_error_set(err, GLINT_EIO, "Only %d of the %d settings were studied.", p->done,
                             p->plan->count);
    return st;
}

/* ---- a worker ------------------------------------------------------------------ */

static void cost_worker(const struct glint_scene *scene, const struct glint_cost_plan *plan)
{
    unsigned char *buf = malloc(result_bytes(plan));
    struct glint_progress progress;
    struct glint_error err;
    int32_t j = -1;
    int size = (int)sizeof j, next;
    if (buf == NULL) glint_mpi_abort(GLINT_ENOMEM, "not enough memory for a result.");
    glint_progress_init(&progress, "cost", 0, 0);
    glint_error_clear(&err);
    for (;;) {
        struct glint_cost_row row;
        struct glint_image img;
        glint_status st;
        memcpy(buf, &j, sizeof j);
        MPI_Send(buf, size, MPI_BYTE, 0, TAG_RESULT, MPI_COMM_WORLD);
        MPI_Recv(&next, 1, MPI_INT, 0, TAG_JOB, MPI_COMM_WORLD, MPI_STATUS_IGNORE);
        if (next < 0) break;
        st = glint_cost_run_job(scene, plan, next, &progress, &img, &row, &err);
        if (st != GLINT_OK) glint_mpi_abort(st, err.message);
        j = next;
        memcpy(buf + sizeof j, &row, sizeof row);
        memcpy(buf + sizeof j + sizeof row, img.rgb, result_bytes(plan) - sizeof j - sizeof row);
        size = (int)result_bytes(plan);
        glint_image_destroy(&img);
    }
    free(buf);
}

/* ---- the command -------------------------------------------------------------- */

static glint_status setup_cost(int argc, char **argv, int rank0, void *cmd, int *done)
{
    (void)rank0; /* the output directory is made by rank 0 once the plan is good */
    return glint_cost_cmd_setup(argc, argv, cmd, done);
}

/* Rank 0: the study, then the files and the conclusions. */
static glint_status study_rank0(struct glint_cost_cmd *c, struct cost_pool *p, int ranks,
                                int contended)
{
    static struct glint_cost_results res; /* ~70 KB: off the stack */
    struct glint_error err;
    glint_status st;
    glint_error_clear(&err);
    st = cost_rank0(p, ranks, &err);
    if (st != GLINT_OK) { /* the workers may wait for rank 0: end the job */
        fprintf(stderr, "glint-mpi: cost: %s\n", err.message);
        glint_mpi_abort(st, "the cost study stopped before every setting was in; no file was "
                            "written.");
    }
    memset(&res, 0, sizeof res);
    res.contended = contended > 1 ? contended : 0;
    st = glint_cost_finish(c->scene, p->plan, p->rows, c->o.out, &res, &err);
    if (st != GLINT_OK) {
        fprintf(stderr, "glint-mpi: cost: %s\n", err.message);
        return st;
    }
    glint_cost_cmd_print(&res);
    if (res.contended)
        fprintf(stderr, "glint-mpi: cost: the times are contended: %d ranks rendered at once on "
                        "one machine (conclusions.txt says so).\n", res.contended);
    return GLINT_OK;
}

glint_status glint_mpi_cost(int argc, char **argv)
{
    static struct glint_cost_plan plan; /* ~20 KB: off the stack */
    static struct cost_pool pool;
    struct glint_cost_cmd c;
    struct glint_error err;
    glint_status st, own;
    int rank = 0, ranks = 1, done = 0, contended;

    MPI_Comm_rank(MPI_COMM_WORLD, &rank);
    MPI_Comm_size(MPI_COMM_WORLD, &ranks);
    memset(&c, 0, sizeof c);
    st = glint_mpi_setup(argc, argv, setup_cost, &c, &done);
    if (st != GLINT_OK || done) {
        glint_cost_cmd_destroy(&c);
        return st;
    }
    glint_error_clear(&err);
    /* the plan is the same on every rank; rank 0 also makes the output directory */
    own = glint_cost_plan_make(c.scene, &c.o.study, &plan, &err);
    if (own == GLINT_OK && rank == 0) own = glint_fileio_mkdirs(c.o.out, &err);
    st = glint_mpi_agree(own, &done);
    contended = glint_mpi_ranks_per_node();
    if (st != GLINT_OK) {
        if (rank == 0) fprintf(stderr, "glint-mpi: cost: %s\n", err.message);
    } else if (own != GLINT_OK) {
        glint_mpi_abort(own, err.message);
    } else if (rank != 0) {
        cost_worker(c.scene, &plan);
    } else {
        memset(&pool, 0, sizeof pool);
        pthread_mutex_init(&pool.lock, NULL);
        pool.scene = c.scene;
        pool.plan = &plan;
        pool_order(&pool);
        st = study_rank0(&c, &pool, ranks, contended);
        pool_free(&pool);
    }
    glint_cost_cmd_destroy(&c);
    return st;
}
