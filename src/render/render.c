/* glint render: tiles over threads (OpenMP), samples per pixel, statistics.
 * Every pixel depends only on its coordinates and the scene, and per-thread
 * statistics are sums, so the image is bit-identical for any thread count. */
#define _POSIX_C_SOURCE 200809L
#include "render/render.h"

#include <float.h>
#include <math.h>
#include <omp.h>
#include <stdint.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

#include "render/pixel_stokes.h"
#include "render/effects_mask.h"
#include "render/tracer.h"
#include "scene/effects.h"
#include "util/clock.h"
#include "util/interrupt.h"
#include "util/progress.h"

/* Square tiles like POV-Ray's render blocks: 32 x 32 keeps ~1000 primary rays per
 * task, enough to amortise scheduling, small enough to balance 2 threads. */
#define GLINT_TILE_SIZE 32


/* Per-thread stats slots; more threads than this share nothing but are refused. */
#define GLINT_MAX_THREADS 256

/* Each thread's trace context (its counters, written on every ray) sits on
 * cache lines of its own: in one packed array two threads' counters share a
 * line, and the line ping-pongs between cores on every increment (measured:
 * 1.2x scaling on 2 threads packed, 1.9x padded). 128 bytes, as the
 * adjacent-line prefetcher moves lines in pairs. */
#define GLINT_CTX_ALIGN 128

struct padded_ctx {
    _Alignas(GLINT_CTX_ALIGN) struct glint_trace_ctx ctx;
};

void glint_render_options_init(struct glint_render_options *opt,
                               const struct glint_scene *scene)
{
    memset(opt, 0, sizeof *opt);
    opt->settings = scene->settings;
}

/* splitmix64: a counter-based generator, so sample k of pixel (i, j) gets the
 * same jitter whichever thread draws it. */
static uint64_t splitmix64(uint64_t x)
{
    x += 0x9e3779b97f4a7c15ull;
    x = (x ^ (x >> 30)) * 0xbf58476d1ce4e5b9ull;
    x = (x ^ (x >> 27)) * 0x94d049bb133111ebull;
    return x ^ (x >> 31);
}

static double unit_double(uint64_t bits)
{
    return (double)(bits >> 11) * (1.0 / 9007199254740992.0); /* [0, 1) */
}

/* The side n of the stratified grid when spp = n^2, else 0 (plain jitter). */
static int sample_grid(int spp)
{
    int n = (int)floor(sqrt((double)spp) + 0.5);
    return n * n == spp ? n : 0;
}

/* Where sample k of pixel (i, j) falls in the pixel: stratified jitter in cell k
 * of the n x n grid, or plain jitter when n = 0; a fixed seed per pixel and sample. */
static GLINT_ALWAYS_INLINE void sample_position(int i, int j, int k, int n, double *sx,
                                                double *sy)
{
    uint64_t seed = splitmix64(((uint64_t)(unsigned)j << 40) ^ ((uint64_t)(unsigned)i << 16) ^
                               (uint64_t)(unsigned)k);
    double u = unit_double(seed), v = unit_double(splitmix64(seed));
    *sx = n ? ((double)(k % n) + u) / (double)n : u;
    *sy = n ? ((double)(k / n) + v) / (double)n : v;
}

/* Colour of pixel (i, j): the centre for spp = 1, else the samples of
 * sample_position averaged. */
static GLINT_ALWAYS_INLINE glint_vec3 render_pixel(const struct glint_tracer *tr,
                                                   struct glint_trace_ctx *ctx, int i, int j)
{
    int spp = tr->settings.spp;
    int k, n;
    double sx, sy;
    glint_vec3 sum = glint_vec3_make(0.0, 0.0, 0.0);
    if (spp <= 1) return glint_tracer_pixel_sample(tr, ctx, i, j, 0.5, 0.5);
    n = sample_grid(spp);
    for (k = 0; k < spp; k++) {
        sample_position(i, j, k, n, &sx, &sy);
        sum = glint_vec3_add(sum, glint_tracer_pixel_sample(tr, ctx, i, j, sx, sy));
    }
    return glint_vec3_scale(sum, 1.0 / (double)spp);
}

/* The spectral twin of render_pixel (the same samples, in the same order). */
static glint_vec3 render_pixel_spectral(const struct glint_tracer *tr,
                                        struct glint_trace_ctx *ctx, int i, int j)
{
    int spp = tr->settings.spp;
    int k, n;
    double sx, sy;
    glint_vec3 sum = glint_vec3_make(0.0, 0.0, 0.0);
    if (spp <= 1) return glint_tracer_pixel_spectral(tr, ctx, i, j, 0.5, 0.5);
    n = sample_grid(spp);
    for (k = 0; k < spp; k++) {
        sample_position(i, j, k, n, &sx, &sy);
        sum = glint_vec3_add(sum, glint_tracer_pixel_spectral(tr, ctx, i, j, sx, sy));
    }
    return glint_vec3_scale(sum, 1.0 / (double)spp);
}

/* The Stokes twin of render_pixel (the same samples, in the same order). */
static struct glint_stokes_rgb render_pixel_stokes(const struct glint_tracer *tr,
                                                   struct glint_trace_ctx *ctx, int i, int j)
{
    int spp = tr->settings.spp;
    int k, n;
    struct glint_stokes_rgb sum = {{0, 0, 0}, {0, 0, 0}, {0, 0, 0}, {0, 0, 0}};
    double w = 1.0 / (double)spp, sx, sy;
    if (spp <= 1) return glint_tracer_pixel_stokes(tr, ctx, i, j, 0.5, 0.5);
    n = sample_grid(spp);
    for (k = 0; k < spp; k++) {
        struct glint_stokes_rgb c;
        sample_position(i, j, k, n, &sx, &sy);
        c = glint_tracer_pixel_stokes(tr, ctx, i, j, sx, sy);
        sum.s0 = glint_vec3_add(sum.s0, c.s0);
        sum.s1 = glint_vec3_add(sum.s1, c.s1);
        sum.s2 = glint_vec3_add(sum.s2, c.s2);
        sum.s3 = glint_vec3_add(sum.s3, c.s3);
    }
    sum.s0 = glint_vec3_scale(sum.s0, w);
    sum.s1 = glint_vec3_scale(sum.s1, w);
    sum.s2 = glint_vec3_scale(sum.s2, w);
    sum.s3 = glint_vec3_scale(sum.s3, w);
    return sum;
}

void glint_render_stats_merge(struct glint_stats *a, const struct glint_stats *b)
{
    a->primary += b->primary;
    a->shadow += b->shadow;
    a->reflected += b->reflected;
    a->refracted += b->refracted;
    a->tir += b->tir;
    a->saved += b->saved;
    a->depth_limited += b->depth_limited;
    a->fresnel_evals += b->fresnel_evals;
    a->beer_evals += b->beer_evals;
    a->medium_ops += b->medium_ops;
    a->medium_overflow += b->medium_overflow;
    a->nonfinite += b->nonfinite;
    if (b->max_depth_reached > a->max_depth_reached) a->max_depth_reached = b->max_depth_reached;
}

/* Stores one pixel's colour in the float framebuffer, never NaN or Inf: a
 * non-finite colour becomes black and a finite one beyond FLT_MAX (a colour of
 * 1e51 in a scene, which would round to Inf as a float) saturates; both are
 * counted in stats->nonfinite. */
static void store_pixel(struct glint_image *img, int x, int y, glint_vec3 c,
                        struct glint_stats *stats)
{
    float *px = &img->rgb[((size_t)y * (size_t)img->width + (size_t)x) * 3u];
    if (!glint_vec3_isfinite(c)) {
        stats->nonfinite++;
        c = glint_vec3_make(0.0, 0.0, 0.0);
    }
    if (glint_vec3_max_abs(c) > (double)FLT_MAX) {
        stats->nonfinite++;
        c = glint_vec3_make(fmax(-(double)FLT_MAX, fmin(c.x, (double)FLT_MAX)),
                            fmax(-(double)FLT_MAX, fmin(c.y, (double)FLT_MAX)),
                            fmax(-(double)FLT_MAX, fmin(c.z, (double)FLT_MAX)));
    }
    px[0] = (float)c.x;
    px[1] = (float)c.y;
    px[2] = (float)c.z;
}

/* One effects-mask recorder per thread (render/effects_mask.h). */
static void masks_destroy(struct glint_effects_mask *masks, int threads)
{
    int k;
    if (masks == NULL) return;
    for (k = 0; k < threads; k++) glint_effects_mask_destroy(&masks[k]);
    free(masks);
}

static glint_status masks_create(struct glint_effects_mask **out, int threads,
                                 struct glint_error *err)
{
    struct glint_effects_mask *masks = calloc((size_t)threads, sizeof *masks);
    glint_status st = GLINT_OK;
    int k;
    *out = NULL;
    if (masks == NULL) return glint_error_set(err, GLINT_ENOMEM, "Not enough memory for the mask.");
    for (k = 0; k < threads && st == GLINT_OK; k++) st = glint_effects_mask_init(&masks[k], err);
    if (st != GLINT_OK) {
        masks_destroy(masks, threads);
        return st;
    }
    *out = masks;
    return GLINT_OK;
}

/* The settings a render needs, checked before anything is allocated. */
static glint_status check_settings(const struct glint_render_settings *s,
                                   struct glint_error *err)
{
    if (s->max_depth < 0)
        return glint_error_set(err, GLINT_EINVALID, "The recursion depth must be >= 0, got %d.",
                               s->max_depth);
    if (s->spp < 1)
        return glint_error_set(err, GLINT_EINVALID,
                               "The number of samples per pixel must be >= 1, got %d.", s->spp);
    if (!(s->threshold >= 0.0) || !(s->threshold <= 1.0))
        return glint_error_set(err, GLINT_EINVALID,
                               "The adaptive threshold must be in [0, 1], got %g.", s->threshold);
    /* the pixel limit is policy (scene/limits.h), checked before allocating */
    if ((long long)s->width * (long long)s->height > GLINT_IMAGE_MAX_PIXELS)
        return glint_error_set(err, GLINT_EINVALID,
                               "The image size %d x %d (%lld pixels) is larger than glint's "
                               "limit of %lld pixels.",
                               s->width, s->height, (long long)s->width * (long long)s->height,
                               (long long)GLINT_IMAGE_MAX_PIXELS);
    return GLINT_OK;
}

/* A render in tiles: the tracer, each thread's counters, the image and each tile's
 * cut weight. glint_render runs all of it in this process; a driver that spreads
 * tiles over processes (glint-mpi) renders some tiles in each and moves the others'
 * pixels in with glint_render_job_unpack_tile. */
struct glint_render_job {
    struct glint_render_settings s;
    struct glint_tracer tr;
    struct padded_ctx *ctxs;
    double *dropped;      /* per tile: the weight cut by the depth limit, by the threshold */
    struct glint_image img;
    float *cut_px;        /* the weight.dropped channel (owned by img), when asked for */
    float *stokes_px[GLINT_STOKES_CHANNELS]; /* stokes.S0.R ... (owned by img), Stokes renders */
    float *mask_px;       /* the effects.mask channel (owned by img), when asked for */
    struct glint_effects_mask *masks; /* its recorders, one per thread */
    unsigned effects;
    int tiles_x, tiles_y, tile_count, threads, progress;
    double t0;
};

void glint_render_job_destroy(struct glint_render_job *job)
{
    if (job == NULL) return;
    masks_destroy(job->masks, job->threads);
    free(job->dropped);
    free(job->ctxs);
    glint_tracer_destroy(&job->tr);
    glint_image_destroy(&job->img);
    free(job);
}

/* The image, its channels and the per-thread and per-tile buffers. */
static glint_status job_allocate(struct glint_render_job *job, const struct glint_render_options *opt,
                                 struct glint_error *err)
{
    const struct glint_render_settings *s = &job->s;
    glint_status st = glint_image_create(&job->img, s->width, s->height, err);
    if (st == GLINT_OK && opt->dropped_channel)
        st = glint_image_add_channel(&job->img, "weight.dropped", &job->cut_px, err);
    if (st == GLINT_OK && job->tr.stokes)
        st = glint_pixel_stokes_channels(&job->img, job->stokes_px, err);
    if (st == GLINT_OK && opt->effects_channel)
        st = glint_image_add_channel(&job->img, "effects.mask", &job->mask_px, err);
    if (st != GLINT_OK) return st;
    job->threads = opt->threads > 0 ? opt->threads : omp_get_num_procs();
    if (job->threads > GLINT_MAX_THREADS) job->threads = GLINT_MAX_THREADS;
    job->ctxs = aligned_alloc(GLINT_CTX_ALIGN, (size_t)job->threads * sizeof *job->ctxs);
    if (job->ctxs == NULL)
        return glint_error_set(err, GLINT_ENOMEM, "Not enough memory for %d threads.",
                               job->threads);
    memset(job->ctxs, 0, (size_t)job->threads * sizeof *job->ctxs);
    if (job->mask_px && (st = masks_create(&job->masks, job->threads, err)) != GLINT_OK)
        return st;
    job->tiles_x = (s->width + GLINT_TILE_SIZE - 1) / GLINT_TILE_SIZE;
    job->tiles_y = (s->height + GLINT_TILE_SIZE - 1) / GLINT_TILE_SIZE;
    job->tile_count = job->tiles_x * job->tiles_y;
    job->dropped = calloc(2 * (size_t)job->tile_count, sizeof *job->dropped);
    if (job->dropped == NULL)
        return glint_error_set(err, GLINT_ENOMEM, "Not enough memory for %d tiles.",
                               job->tile_count);
    return GLINT_OK;
}

glint_status glint_render_job_create(const struct glint_scene *scene,
                                     const struct glint_render_options *opt,
                                     struct glint_render_job **out, struct glint_error *err)
{
    struct glint_render_job *job;
    glint_status st;

    *out = NULL;
    st = check_settings(&opt->settings, err);
    if (st != GLINT_OK) return st;
    job = calloc(1, sizeof *job);
    if (job == NULL) return glint_error_set(err, GLINT_ENOMEM, "Not enough memory for a render.");
    job->s = opt->settings;
    job->progress = opt->progress;
    job->effects = opt->force_all_effects ? GLINT_EFFECT_ALL
                                          : glint_effects_analyze(scene, &job->s);
    st = glint_tracer_init(&job->tr, scene, &job->s, job->effects,
                           opt->no_acceleration ? GLINT_TRACER_ACCEL_NONE
                                                : GLINT_TRACER_ACCEL_AUTO,
                           err);
    if (st != GLINT_OK) {
        free(job);
        return st;
    }
    st = job_allocate(job, opt, err);
    if (st != GLINT_OK) {
        glint_render_job_destroy(job);
        return st;
    }
    job->t0 = glint_clock_now();
    *out = job;
    return GLINT_OK;
}

int glint_render_job_tile_count(const struct glint_render_job *job)
{
    return job->tile_count;
}

/* The pixel rectangle [x0, x1) x [y0, y1) of tile k (row-major over the tiles). */
static void tile_rect(const struct glint_render_job *job, int k, int *x0, int *y0, int *x1,
                      int *y1)
{
    *x0 = (k % job->tiles_x) * GLINT_TILE_SIZE;
    *y0 = (k / job->tiles_x) * GLINT_TILE_SIZE;
    *x1 = *x0 + GLINT_TILE_SIZE < job->s.width ? *x0 + GLINT_TILE_SIZE : job->s.width;
    *y1 = *y0 + GLINT_TILE_SIZE < job->s.height ? *y0 + GLINT_TILE_SIZE : job->s.height;
}

/* Renders tile k with the counters of ctx, into the beauty and the extra
 * channels: weight.dropped when asked for, the Stokes components of a Stokes
 * render (the beauty then what the camera's analyzer lets through). */
static void render_tile(struct glint_render_job *job, int thread, int k)
{
    struct glint_trace_ctx *ctx = &job->ctxs[thread].ctx;
    struct glint_effects_mask *mask = job->mask_px ? &job->masks[thread] : NULL;
    const struct glint_render_settings *s = &job->s;
    float *cut_px = job->cut_px;
    int x0, y0, x1, y1, x, y;
    double cut_depth = 0.0, cut_threshold = 0.0;
    tile_rect(job, k, &x0, &y0, &x1, &y1);
    /* after SIGINT/SIGTERM the remaining rows and tiles are skipped (an OpenMP
     * loop cannot break); a row of a tile is at most 32 pixels' work */
    for (y = y0; y < y1 && glint_interrupt_signal() == 0; y++) {
        for (x = x0; x < x1; x++) {
            /* each pixel's cut counted from zero, then added to its tile's */
            ctx->stats.dropped_depth = ctx->stats.dropped_threshold = 0.0;
            glint_vec3 c;
            if (mask) glint_effects_mask_start(mask, ctx);
            if (job->tr.other_path) { /* Stokes or spectral: one test for RGB pixels */
                if (job->tr.stokes) {
                    struct glint_stokes_rgb v = render_pixel_stokes(&job->tr, ctx, x, y);
                    c = glint_pixel_stokes_store(job->stokes_px,
                                                 (size_t)y * (size_t)s->width + (size_t)x, &v,
                                                 &job->tr.scene->polarizer);
                } else
                    c = render_pixel_spectral(&job->tr, ctx, x, y);
            } else
                c = render_pixel(&job->tr, ctx, x, y);
            store_pixel(&job->img, x, y, c, &ctx->stats);
            /* the bits as an integer-valued float: exact below 2^24 */
            if (mask)
                job->mask_px[(size_t)y * (size_t)s->width + (size_t)x] =
                    (float)glint_effects_mask_finish(mask, job->tr.scene, ctx);
            cut_depth += ctx->stats.dropped_depth;
            cut_threshold += ctx->stats.dropped_threshold;
            if (cut_px)
                cut_px[(size_t)y * (size_t)s->width + (size_t)x] =
                    (float)((ctx->stats.dropped_depth + ctx->stats.dropped_threshold) /
                            (double)s->spp);
        }
    }
    job->dropped[2 * k] = cut_depth;
    job->dropped[2 * k + 1] = cut_threshold;
    ctx->stats.dropped_depth = ctx->stats.dropped_threshold = 0.0;
}

glint_status glint_render_job_run(struct glint_render_job *job,
                                  const struct glint_tile_source *src, struct glint_error *err)
{
    struct glint_progress progress;
    glint_progress_init(&progress, "render", job->tile_count, job->progress);
    /* each thread takes the next tile from the source until it has none left: the
     * dynamic schedule of one tile at a time, whoever else takes tiles from it */
#pragma omp parallel num_threads(job->threads)
    {
        int thread = omp_get_thread_num(), k;
        while ((k = src->next(src->user)) >= 0 && glint_interrupt_signal() == 0) {
            render_tile(job, thread, k);
            glint_progress_add(&progress, 1);
        }
    }
    glint_progress_finish(&progress);
    return glint_interrupt_check("the render", err);
}

/* Floats per pixel in a packed tile: the beauty's three, then one per extra channel. */
static size_t job_pixel_floats(const struct glint_render_job *job)
{
    return 3u + (size_t)job->img.channel_count;
}

size_t glint_render_job_tile_floats(const struct glint_render_job *job, int k)
{
    int x0, y0, x1, y1;
    tile_rect(job, k, &x0, &y0, &x1, &y1);
    return (size_t)(x1 - x0) * (size_t)(y1 - y0) * job_pixel_floats(job);
}

/* Copies tile k between the image and a packed buffer, row by row: the beauty's
 * rows, then each extra channel's. to_image picks the direction. */
static void tile_copy(struct glint_render_job *job, int k, float *packed, int to_image)
{
    struct glint_image *img = &job->img;
    int x0, y0, x1, y1, y, c;
    size_t w, row = 0;
    tile_rect(job, k, &x0, &y0, &x1, &y1);
    w = (size_t)(x1 - x0);
    for (y = y0; y < y1; y++, row++) {
        float *px = &img->rgb[((size_t)y * (size_t)img->width + (size_t)x0) * 3u];
        float *pk = packed + row * w * 3u;
        if (to_image) memcpy(px, pk, w * 3u * sizeof *px);
        else memcpy(pk, px, w * 3u * sizeof *px);
    }
    packed += w * (size_t)(y1 - y0) * 3u;
    for (c = 0; c < img->channel_count; c++) {
        for (y = y0, row = 0; y < y1; y++, row++) {
            float *px = &img->channels[c].data[(size_t)y * (size_t)img->width + (size_t)x0];
            if (to_image) memcpy(px, packed + row * w, w * sizeof *px);
            else memcpy(packed + row * w, px, w * sizeof *px);
        }
        packed += w * (size_t)(y1 - y0);
    }
}

void glint_render_job_pack_tile(const struct glint_render_job *job, int k, float *pixels,
                                double dropped[2])
{
    /* tile_copy only reads the image in this direction */
    tile_copy((struct glint_render_job *)job, k, pixels, 0);
    dropped[0] = job->dropped[2 * k];
    dropped[1] = job->dropped[2 * k + 1];
}

void glint_render_job_unpack_tile(struct glint_render_job *job, int k, const float *pixels,
                                  const double dropped[2])
{
    /* tile_copy only reads the buffer in this direction */
    tile_copy(job, k, (float *)pixels, 1);
    job->dropped[2 * k] = dropped[0];
    job->dropped[2 * k + 1] = dropped[1];
}

void glint_render_job_counts(const struct glint_render_job *job, struct glint_stats *stats)
{
    int k;
    memset(stats, 0, sizeof *stats);
    for (k = 0; k < job->threads; k++) glint_render_stats_merge(stats, &job->ctxs[k].ctx.stats);
}

void glint_render_job_finish(struct glint_render_job *job, const struct glint_stats *counts,
                             struct glint_image *img, struct glint_stats *stats)
{
    int k;
    if (stats) {
        *stats = *counts;
        stats->dropped_depth = stats->dropped_threshold = 0.0;
        for (k = 0; k < job->tile_count; k++) { /* in tile order: any thread count, same sum */
            stats->dropped_depth += job->dropped[2 * k] / (double)job->s.spp;
            stats->dropped_threshold += job->dropped[2 * k + 1] / (double)job->s.spp;
        }
        stats->seconds = glint_clock_now() - job->t0;
        stats->effects = job->effects;
        if (job->tr.use_bvh) {
            stats->accel_nodes = job->tr.bvh.node_count;
            stats->accel_objects = job->tr.bvh.object_count - job->tr.bvh.plane_count;
            stats->accel_bytes = glint_bvh_bytes(&job->tr.bvh);
            stats->accel_seconds = job->tr.bvh_seconds;
        }
    }
    *img = job->img; /* the caller owns the pixels now */
    memset(&job->img, 0, sizeof job->img);
}

int glint_tile_range_next(void *user)
{
    struct glint_tile_range *range = user;
    int k;
#pragma omp atomic capture
    k = range->next++;
    return k < range->end ? k : -1;
}

glint_status glint_render(const struct glint_scene *scene,
                          const struct glint_render_options *opt,
                          struct glint_image *img, struct glint_stats *stats,
                          struct glint_error *err)
{
    struct glint_render_job *job;
    struct glint_stats counts;
    struct glint_tile_range range = {0, 0}; /* every tile: 0, 1, 2, ... */
    struct glint_tile_source src = {glint_tile_range_next, &range};
    glint_status st;

    memset(img, 0, sizeof *img); /* empty on every failure, so destroying it is safe */
    st = glint_render_job_create(scene, opt, &job, err);
    if (st != GLINT_OK) return st;
    range.end = job->tile_count;
    st = glint_render_job_run(job, &src, err);
    if (st == GLINT_OK) {
        glint_render_job_counts(job, &counts);
        glint_render_job_finish(job, &counts, img, stats);
    }
    glint_render_job_destroy(job);
    return st;
}

glint_status glint_render_scene(const struct glint_scene *scene, int threads,
                                struct glint_image *img, struct glint_error *err)
{
    struct glint_render_options opt;
    glint_render_options_init(&opt, scene);
    opt.threads = threads;
    return glint_render(scene, &opt, img, NULL, err);
}
