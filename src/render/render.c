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

/* Colour of pixel (i, j): the centre for spp = 1, else stratified jitter on an
 * n x n grid when spp = n^2, plain jitter otherwise; fixed seed per pixel. */
static glint_vec3 render_pixel(const struct glint_tracer *tr, struct glint_trace_ctx *ctx,
                               int i, int j)
{
    int spp = tr->settings.spp;
    int k, n;
    glint_vec3 sum = glint_vec3_make(0.0, 0.0, 0.0);
    if (spp <= 1) return glint_tracer_pixel_sample(tr, ctx, i, j, 0.5, 0.5);
    n = (int)floor(sqrt((double)spp) + 0.5);
    if (n * n != spp) n = 0;
    for (k = 0; k < spp; k++) {
        uint64_t seed = splitmix64(((uint64_t)(unsigned)j << 40) ^ ((uint64_t)(unsigned)i << 16) ^
                                   (uint64_t)(unsigned)k);
        double u = unit_double(seed), v = unit_double(splitmix64(seed));
        double sx = n ? ((double)(k % n) + u) / (double)n : u;
        double sy = n ? ((double)(k / n) + v) / (double)n : v;
        sum = glint_vec3_add(sum, glint_tracer_pixel_sample(tr, ctx, i, j, sx, sy));
    }
    return glint_vec3_scale(sum, 1.0 / (double)spp);
}

static void stats_add(struct glint_stats *a, const struct glint_stats *b)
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

glint_status glint_render(const struct glint_scene *scene,
                          const struct glint_render_options *opt,
                          struct glint_image *img, struct glint_stats *stats,
                          struct glint_error *err)
{
    struct glint_tracer tr;
    struct padded_ctx *ctxs;
    double *dropped; /* per tile: the weight cut by the depth limit, by the threshold */
    float *cut_px = NULL; /* the weight.dropped channel, when asked for */
    float *mask_px = NULL; /* the effects.mask channel, when asked for */
    struct glint_effects_mask *masks = NULL; /* its recorders, one per thread */
    unsigned effects;
    int tiles_x, tiles_y, tile_count, threads, k;
    double t0;
    glint_status st;
    const struct glint_render_settings *s = &opt->settings;
    struct glint_progress progress;

    memset(img, 0, sizeof *img); /* empty on every failure, so destroying it is safe */
    st = check_settings(s, err);
    if (st != GLINT_OK) return st;
    effects = opt->force_all_effects ? GLINT_EFFECT_ALL : glint_effects_analyze(scene, s);
    st = glint_tracer_init(&tr, scene, s, effects,
                           opt->no_acceleration ? GLINT_TRACER_ACCEL_NONE : GLINT_TRACER_ACCEL_AUTO,
                           err);
    if (st != GLINT_OK) return st;
    st = glint_image_create(img, s->width, s->height, err);
    if (st == GLINT_OK && opt->dropped_channel)
        st = glint_image_add_channel(img, "weight.dropped", &cut_px, err);
    if (st == GLINT_OK && opt->effects_channel)
        st = glint_image_add_channel(img, "effects.mask", &mask_px, err);
    if (st != GLINT_OK) {
        glint_tracer_destroy(&tr);
        glint_image_destroy(img);
        return st;
    }

    threads = opt->threads > 0 ? opt->threads : omp_get_num_procs();
    if (threads > GLINT_MAX_THREADS) threads = GLINT_MAX_THREADS;
    ctxs = aligned_alloc(GLINT_CTX_ALIGN, (size_t)threads * sizeof *ctxs);
    if (ctxs) memset(ctxs, 0, (size_t)threads * sizeof *ctxs);
    if (ctxs == NULL) {
        glint_tracer_destroy(&tr);
        glint_image_destroy(img);
        return glint_error_set(err, GLINT_ENOMEM, "Not enough memory for %d threads.", threads);
    }
    if (mask_px && (st = masks_create(&masks, threads, err)) != GLINT_OK) {
        free(ctxs);
        glint_tracer_destroy(&tr);
        glint_image_destroy(img);
        return st;
    }
    tiles_x = (s->width + GLINT_TILE_SIZE - 1) / GLINT_TILE_SIZE;
    tiles_y = (s->height + GLINT_TILE_SIZE - 1) / GLINT_TILE_SIZE;
    tile_count = tiles_x * tiles_y;
    dropped = calloc(2 * (size_t)tile_count, sizeof *dropped);
    if (dropped == NULL) {
        masks_destroy(masks, threads);
        free(ctxs);
        glint_tracer_destroy(&tr);
        glint_image_destroy(img);
        return glint_error_set(err, GLINT_ENOMEM, "Not enough memory for %d tiles.", tile_count);
    }
    t0 = glint_clock_now();
    glint_progress_init(&progress, "render", tile_count, opt->progress);

#pragma omp parallel for num_threads(threads) schedule(dynamic, 1)
    for (k = 0; k < tile_count; k++) {
        struct glint_trace_ctx *ctx = &ctxs[omp_get_thread_num()].ctx;
        int x0 = (k % tiles_x) * GLINT_TILE_SIZE, y0 = (k / tiles_x) * GLINT_TILE_SIZE;
        int x1 = x0 + GLINT_TILE_SIZE < s->width ? x0 + GLINT_TILE_SIZE : s->width;
        int y1 = y0 + GLINT_TILE_SIZE < s->height ? y0 + GLINT_TILE_SIZE : s->height;
        int x, y;
        double cut_depth = 0.0, cut_threshold = 0.0;
        /* after SIGINT/SIGTERM the remaining rows and tiles are skipped (an OpenMP
         * loop cannot break); a row of a tile is at most 32 pixels' work */
        for (y = y0; y < y1 && glint_interrupt_signal() == 0; y++) {
            for (x = x0; x < x1; x++) {
                /* each pixel's cut counted from zero, then added to its tile's */
                ctx->stats.dropped_depth = ctx->stats.dropped_threshold = 0.0;
                if (mask_px) glint_effects_mask_start(&masks[omp_get_thread_num()], ctx);
                store_pixel(img, x, y, render_pixel(&tr, ctx, x, y), &ctx->stats);
                /* the bits as an integer-valued float: exact below 2^24 */
                if (mask_px)
                    mask_px[(size_t)y * (size_t)s->width + (size_t)x] = (float)
                        glint_effects_mask_finish(&masks[omp_get_thread_num()], scene, ctx);
                cut_depth += ctx->stats.dropped_depth;
                cut_threshold += ctx->stats.dropped_threshold;
                if (cut_px)
                    cut_px[(size_t)y * (size_t)s->width + (size_t)x] =
                        (float)((ctx->stats.dropped_depth + ctx->stats.dropped_threshold) /
                                (double)s->spp);
            }
        }
        dropped[2 * k] = cut_depth;
        dropped[2 * k + 1] = cut_threshold;
        ctx->stats.dropped_depth = ctx->stats.dropped_threshold = 0.0;
        glint_progress_add(&progress, 1);
    }
    glint_progress_finish(&progress);
    masks_destroy(masks, threads);
    st = glint_interrupt_check("the render", err);
    if (st != GLINT_OK) {
        free(dropped);
        free(ctxs);
        glint_tracer_destroy(&tr);
        glint_image_destroy(img);
        return st;
    }

    if (stats) {
        memset(stats, 0, sizeof *stats);
        for (k = 0; k < threads; k++) stats_add(stats, &ctxs[k].ctx.stats);
        for (k = 0; k < tile_count; k++) { /* in tile order: any thread count, same sum */
            stats->dropped_depth += dropped[2 * k] / (double)s->spp;
            stats->dropped_threshold += dropped[2 * k + 1] / (double)s->spp;
        }
        stats->seconds = glint_clock_now() - t0;
        stats->effects = effects;
        if (tr.use_bvh) {
            stats->accel_nodes = tr.bvh.node_count;
            stats->accel_objects = tr.bvh.object_count - tr.bvh.plane_count;
            stats->accel_bytes = glint_bvh_bytes(&tr.bvh);
            stats->accel_seconds = tr.bvh_seconds;
        }
    }
    free(dropped);
    free(ctxs);
    glint_tracer_destroy(&tr);
    return GLINT_OK;
}

glint_status glint_render_scene(const struct glint_scene *scene, int threads,
                                struct glint_image *img, struct glint_error *err)
{
    struct glint_render_options opt;
    glint_render_options_init(&opt, scene);
    opt.threads = threads;
    return glint_render(scene, &opt, img, NULL, err);
}
