/* mpirun -n N glint-mpi cost SCENE --out DIR ...: the settings of one cost study
 * over N ranks.
 *
 * Every rank loads the scene and makes the same plan (study/cost.h): one job per
 * setting, each timed `--runs` times. Rank 0 hands out one timed render (a
 * setting's repetition) at a time, the knobs' references first (the most
 * expensive renders, and each knob's errors need its reference), and runs them
 * itself on a second thread as glint-mpi render does. A worker sends a render's
 * time and row (rays) with its next request, and the image of repetition 0; rank 0
 * takes each image's error against its knob's reference as soon as both are in,
 * so at most the images waiting for a reference are held, and the median, min and
 * max once every repetition is in. The rows are those of glint cost but for the
 * times: the renders are the same renders.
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

/* A piece of work: one timed render, repetition `run` of setting `job`. Each
 * repetition is a piece of its own, so the longest setting (the 256-spp
 * reference, ~60 % of the course study's time) spreads over `runs` ranks instead
 * of bounding the study's wall time alone. */
struct piece {
    int job, run;
};

/* Rank 0's state, shared by its two threads under lock. */
struct cost_pool {
    pthread_mutex_t lock;
    const struct glint_scene *scene;
    const struct glint_cost_plan *plan;
    struct piece order[GLINT_COST_ROWS_MAX * GLINT_COST_RUNS_MAX]; /* hand-out order */
    int pieces, next;                               /* pieces in all; the next to hand out */
    struct glint_cost_row rows[GLINT_COST_ROWS_MAX];
    double seconds[GLINT_COST_ROWS_MAX][GLINT_COST_RUNS_MAX];
    int runs_in[GLINT_COST_ROWS_MAX];               /* repetitions timed */
    struct glint_image images[GLINT_COST_ROWS_MAX]; /* repetition 0's, until compared */
    int reference[GLINT_COST_KNOB_COUNT];           /* each knob's reference job */
    int compared[GLINT_COST_ROWS_MAX];              /* the error fields are in */
    unsigned char *buf;                             /* one worker's message */
    /* rank 0's own renders (its second thread) */
    struct glint_progress progress;                 /* disabled: lines would interleave */
    glint_status st;
    struct glint_error err;
};

/* The hand-out order: every repetition of every knob's reference, then those of
 * the other settings. */
static void pool_order(struct cost_pool *p)
{
    int pass, j, r;
    for (pass = 1; pass >= 0; pass--)
        for (j = 0; j < p->plan->count; j++) {
            if (p->plan->jobs[j].is_reference != pass) continue;
            if (pass) p->reference[p->plan->jobs[j].knob] = j;
            for (r = 0; r < p->plan->opt.runs; r++)
                p->order[p->pieces++] = (struct piece){j, r};
        }
}

/* The next piece in *pc; 0 when none is left. */
static int pool_take(struct cost_pool *p, struct piece *pc)
{
    int got = 0;
    pthread_mutex_lock(&p->lock);
    if (p->next < p->pieces) {
        *pc = p->order[p->next++];
        got = 1;
    }
    pthread_mutex_unlock(&p->lock);
    return got;
}

/* The error of job j against the reference ref, then j's image is let go. */
static void pool_compare(struct cost_pool *p, int j, const struct glint_image *ref)
{
    glint_cost_row_error(ref, &p->images[j], &p->rows[j]);
    p->compared[j] = 1;
    if (&p->images[j] != ref) glint_image_destroy(&p->images[j]);
}

/* Files one piece's time and, for repetition 0, the row and image (taken over: *img
 * is emptied), and compares what can be compared now. */
static void pool_put(struct cost_pool *p, struct piece pc, const struct glint_cost_row *row,
                     double seconds, struct glint_image *img)
{
    const struct glint_cost_job *job = &p->plan->jobs[pc.job];
    int ref = p->reference[job->knob], k;
    pthread_mutex_lock(&p->lock);
    p->seconds[pc.job][pc.run] = seconds;
    p->runs_in[pc.job]++;
    if (pc.run == 0) {
        p->rows[pc.job] = *row;
        p->images[pc.job] = *img;
        memset(img, 0, sizeof *img);
        if (job->is_reference) {
            for (k = 0; k < p->plan->count; k++)
                if (k != pc.job && p->plan->jobs[k].knob == job->knob && p->images[k].rgb)
                    pool_compare(p, k, &p->images[pc.job]);
            pool_compare(p, pc.job, &p->images[pc.job]);
        } else if (p->compared[ref]) {
            pool_compare(p, pc.job, &p->images[ref]);
        }
    }
    pthread_mutex_unlock(&p->lock);
}

/* Every setting timed and compared: the time fields from its repetitions. */
static int pool_complete(struct cost_pool *p)
{
    int j;
    for (j = 0; j < p->plan->count; j++) {
        if (p->runs_in[j] != p->plan->opt.runs || !p->compared[j]) return 0;
        glint_cost_row_times(&p->rows[j], p->seconds[j], p->plan->opt.runs);
    }
    return 1;
}

static void pool_free(struct cost_pool *p)
{
    int j;
    for (j = 0; j < GLINT_COST_ROWS_MAX; j++) glint_image_destroy(&p->images[j]);
    pthread_mutex_destroy(&p->lock);
}

/* ---- the result message: int32 job, int32 run, double seconds, the row's bytes,
 * and for repetition 0 the image's w*h*3 floats (job -1: none, the first
 * request). Same executable on every rank. -------------------------------------- */

#define RESULT_HEAD (2 * sizeof(int32_t) + sizeof(double) + sizeof(struct glint_cost_row))

static size_t image_bytes(const struct glint_cost_plan *plan)
{
    return (size_t)plan->opt.width * (size_t)plan->opt.height * 3u * sizeof(float);
}

/* Packs a piece's result into buf; returns its size. */
static size_t result_pack(unsigned char *buf, const struct glint_cost_plan *plan, struct piece pc,
                          double seconds, const struct glint_cost_row *row,
                          const struct glint_image *img)
{
    int32_t head[2] = {pc.job, pc.run};
    memcpy(buf, head, sizeof head);
    memcpy(buf + sizeof head, &seconds, sizeof seconds);
    memcpy(buf + sizeof head + sizeof seconds, row, sizeof *row);
    if (pc.run != 0) return RESULT_HEAD;
    memcpy(buf + RESULT_HEAD, img->rgb, image_bytes(plan));
    return RESULT_HEAD + image_bytes(plan);
}

/* ---- rank 0 ---------------------------------------------------------------------- */

static void *cost_thread_main(void *arg)
{
    struct cost_pool *p = arg;
    struct piece pc;
    glint_error_clear(&p->err);
    p->st = GLINT_OK;
    while (p->st == GLINT_OK && pool_take(p, &pc)) {
        struct glint_cost_row row;
        struct glint_image img;
        double seconds = 0.0;
        p->st = glint_cost_run_job(p->scene, p->plan, pc.job, 1, &p->progress, &img, &seconds,
                                   &row, &p->err);
        if (p->st == GLINT_OK) pool_put(p, pc, &row, seconds, &img);
        glint_image_destroy(&img);
    }
    return NULL;
}

/* Unpacks a worker's result (bytes of it in buf) into the pool. */
static glint_status result_unpack(struct cost_pool *p, const unsigned char *buf, int bytes,
                                  struct glint_error *err)
{
    const struct glint_cost_plan *plan = p->plan;
    struct glint_cost_row row;
    struct glint_image img = {0};
    int32_t head[2];
    double seconds;
    glint_status st;
    memcpy(head, buf, sizeof head);
    if (head[0] < 0 || head[0] >= plan->count || head[1] < 0 || head[1] >= plan->opt.runs ||
        (size_t)bytes != RESULT_HEAD + (head[1] == 0 ? image_bytes(plan) : 0))
        return glint_error_set(err, GLINT_EIO, "A worker sent a result of setting %d, run %d "
                                               "in %d bytes, not one of this study.",
                               (int)head[0], (int)head[1], bytes);
    memcpy(&seconds, buf + sizeof head, sizeof seconds);
    memcpy(&row, buf + sizeof head + sizeof seconds, sizeof row);
    if (head[1] == 0) {
        st = glint_image_create(&img, plan->opt.width, plan->opt.height, err);
        if (st != GLINT_OK) return st;
        memcpy(img.rgb, buf + RESULT_HEAD, image_bytes(plan));
    }
    pool_put(p, (struct piece){head[0], head[1]}, &row, seconds, &img);
    glint_image_destroy(&img);
    return GLINT_OK;
}

/* One worker's message: its last piece's result (if any) in, its next piece out. */
static glint_status serve_one(void *ctx, const MPI_Status *status, int *workers,
                              struct glint_error *err)
{
    struct cost_pool *p = ctx;
    unsigned char *buf = p->buf;
    struct piece pc = {-1, 0};
    int bytes = 0, reply[2];
    int32_t job;
    glint_status st = GLINT_OK;
    MPI_Get_count(status, MPI_BYTE, &bytes);
    if (bytes < (int)sizeof job || (size_t)bytes > RESULT_HEAD + image_bytes(p->plan))
        return glint_error_set(err, GLINT_EIO, "A worker sent a message of %d bytes, not a "
                                               "result of this study.", bytes);
    MPI_Recv(buf, bytes, MPI_BYTE, status->MPI_SOURCE, TAG_RESULT, MPI_COMM_WORLD,
             MPI_STATUS_IGNORE);
    memcpy(&job, buf, sizeof job);
    if (job >= 0) st = result_unpack(p, buf, bytes, err);
    if (st != GLINT_OK) return st;
    if (!pool_take(p, &pc)) (*workers)--; /* that worker is done */
    reply[0] = pc.job;
    reply[1] = pc.run;
    MPI_Send(reply, 2, MPI_INT, status->MPI_SOURCE, TAG_JOB, MPI_COMM_WORLD);
    return GLINT_OK;
}

static void pool_stop(void *ctx)
{
    struct cost_pool *p = ctx;
    pthread_mutex_lock(&p->lock);
    p->next = p->pieces;
    pthread_mutex_unlock(&p->lock);
}

static glint_status cost_rank0(struct cost_pool *p, int ranks, struct glint_error *err)
{
    const struct glint_mpi_server sv = {cost_thread_main, serve_one, pool_stop, p};
    glint_status st;
    p->buf = malloc(RESULT_HEAD + image_bytes(p->plan));
    if (p->buf == NULL) return glint_error_set(err, GLINT_ENOMEM, "Not enough memory for a result.");
    glint_progress_init(&p->progress, "cost", 0, 0);
    st = glint_mpi_serve(&sv, ranks - 1, err);
    free(p->buf);
    if (st == GLINT_OK && p->st != GLINT_OK) {
        st = p->st;
        *err = p->err;
    }
    if (st == GLINT_OK && !pool_complete(p))
        st = glint_error_set(err, GLINT_EIO, "Not every setting of the study was timed and "
                                             "compared.");
    return st;
}

/* ---- a worker ------------------------------------------------------------------ */

static void cost_worker(const struct glint_scene *scene, const struct glint_cost_plan *plan)
{
    unsigned char *buf = malloc(RESULT_HEAD + image_bytes(plan));
    struct glint_progress progress;
    struct glint_error err;
    int32_t none = -1;
    size_t size = sizeof none;
    int next[2];
    if (buf == NULL) glint_mpi_abort(GLINT_ENOMEM, "not enough memory for a result.");
    memcpy(buf, &none, sizeof none);
    glint_progress_init(&progress, "cost", 0, 0);
    glint_error_clear(&err);
    for (;;) {
        struct glint_cost_row row;
        struct glint_image img;
        double seconds = 0.0;
        glint_status st;
        MPI_Send(buf, (int)size, MPI_BYTE, 0, TAG_RESULT, MPI_COMM_WORLD);
        MPI_Recv(next, 2, MPI_INT, 0, TAG_JOB, MPI_COMM_WORLD, MPI_STATUS_IGNORE);
        if (next[0] < 0) break;
        st = glint_cost_run_job(scene, plan, next[0], 1, &progress, &img, &seconds, &row, &err);
        if (st != GLINT_OK) glint_mpi_abort(st, err.message);
        size = result_pack(buf, plan, (struct piece){next[0], next[1]}, seconds, &row, &img);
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
