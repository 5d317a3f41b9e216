/* glint renderer: Whitted recursion over a scene into a linear float image.
 * Owns nothing of the scene; the caller owns the image it fills (util/image.h)
 * and frees it with glint_image_destroy. */
#ifndef GLINT_RENDER_H
#define GLINT_RENDER_H

#include <stdint.h>

#include "scene/scene.h"
#include "util/image.h"
#include "glint/render.h"

#ifdef __cplusplus
extern "C" {
#endif

/* Ray statistics, summed over threads in a fixed order (deterministic). */
struct glint_stats {
    uint64_t primary;         /* camera rays */
    uint64_t shadow;          /* shadow rays */
    uint64_t reflected;       /* reflected rays (including TIR reflections) */
    uint64_t refracted;       /* refracted rays */
    uint64_t tir;             /* total internal reflections */
    uint64_t saved;           /* branches cut by the adaptive threshold */
    uint64_t depth_limited;   /* branches cut by the depth limit */
    /* Weight of the branches cut (what they would have carried of their pixel,
     * as the adaptive threshold weighs them: before Beer absorption), summed
     * over pixels, each pixel the average over its samples; summed tile by tile
     * in tile order, so the same for any thread count. Under a uniform
     * background B with no local shading and no absorption, pixel + dropped B
     * = B: the energy the limits cost. */
    double dropped_depth;     /* ... by the depth limit */
    double dropped_threshold; /* ... by the adaptive threshold */
    uint64_t fresnel_evals;   /* Fresnel factor evaluations */
    uint64_t beer_evals;      /* Beer attenuation evaluations */
    uint64_t medium_ops;      /* medium stack updates */
    uint64_t medium_overflow; /* media nested deeper than the stack holds */
    uint64_t nonfinite;       /* non-finite values caught (and replaced) */
    int max_depth_reached;    /* deepest recursion level reached */
    double seconds;           /* wall time of the trace */
    int accel_nodes;          /* bounding hierarchy: nodes (0: the flat loop) */
    int accel_objects;        /* ... objects it holds */
    size_t accel_bytes;       /* ... memory it holds */
    double accel_seconds;     /* ... wall time of its build (before the trace) */
    unsigned effects;         /* effect mask the tracer was configured with */
};

struct glint_render_options {
    struct glint_render_settings settings; /* usually scene->settings + overrides */
    int threads;          /* 0 = all online CPUs */
    int force_all_effects;/* trace with every effect enabled (for the equivalence test) */
    int no_acceleration;  /* test every object on every ray, no bounding hierarchy (the
                             hierarchy's equivalence test and benchmark) */
    int progress;         /* draw a progress bar on stderr */
    int dropped_channel;  /* add the channel "weight.dropped" (docs/aov.md): per pixel
                             the weight cut by the depth limit and the threshold,
                             over the samples and divided by spp */
    int effects_channel;  /* add the channel "effects.mask" (docs/aov.md): per pixel the
                             glint_path_effect bits (render/tracer.h) of its ray tree,
                             over every sample, as an integer-valued float */
};

/* Fills options from the scene's own settings, threads 0, no forcing. */
void glint_render_options_init(struct glint_render_options *opt,
                               const struct glint_scene *scene);

/* Renders the scene into img (created here; the caller destroys it). stats may be
 * NULL. The image is bit-identical for every thread count. After SIGINT or
 * SIGTERM (util/interrupt.h) it stops within a tile row and returns
 * GLINT_EINTERRUPTED with img empty. */
glint_status glint_render(const struct glint_scene *scene,
                          const struct glint_render_options *opt,
                          struct glint_image *img, struct glint_stats *stats,
                          struct glint_error *err);

/* Adds b's counters to a (sums, and the larger max_depth_reached): the counts of
 * threads or processes that rendered parts of one image. Integer sums, so any order
 * gives the same total; the cut weights (doubles) are summed per tile in tile order
 * by glint_render_job_finish instead, and the times and the hierarchy's figures
 * are not counters: a's stay. */
void glint_render_stats_merge(struct glint_stats *a, const struct glint_stats *b);

/* ---- a render in tiles, for drivers that spread tiles over processes ----------
 * glint_render is create, run (every tile), counts, finish, destroy. glint-mpi
 * (src/cli/mpi_render.c) runs the same job in every process, each rendering the
 * tiles its source hands it; the tiles rendered elsewhere arrive packed (pack_tile
 * there, unpack_tile here) with their cut weights, so the image and the tile-order
 * sums are those of one process. Every pixel depends only on its coordinates. */
struct glint_render_job;

/* Hands out tile indices (0 .. tile_count - 1, row-major over 32 x 32 tiles), each
 * once: next returns the next tile, or -1 when there are none left. The render's
 * threads call it concurrently: it must be thread-safe. */
struct glint_tile_source {
    int (*next)(void *user);
    void *user;
};

/* The tiles next .. end - 1 as a source (user points at the range): the source of
 * glint_render (all of them) and of a batch. */
struct glint_tile_range {
    int next, end;
};
int glint_tile_range_next(void *user);

/* Checks the settings, builds the tracer and allocates the image (zeroed) and its
 * buffers. *job is NULL on failure; glint_render_job_destroy frees it. */
glint_status glint_render_job_create(const struct glint_scene *scene,
                                     const struct glint_render_options *opt,
                                     struct glint_render_job **job, struct glint_error *err);
void glint_render_job_destroy(struct glint_render_job *job);

int glint_render_job_tile_count(const struct glint_render_job *job);

/* Renders the tiles src hands out on the job's threads (OpenMP), until it has none
 * left; may be called again with another source. GLINT_EINTERRUPTED after SIGINT
 * or SIGTERM (util/interrupt.h). */
glint_status glint_render_job_run(struct glint_render_job *job,
                                  const struct glint_tile_source *src, struct glint_error *err);

/* Floats of tile k packed: its pixels' R, G, B (row by row), then each extra
 * channel's value (row by row, in channel order). */
size_t glint_render_job_tile_floats(const struct glint_render_job *job, int k);

/* Copies tile k out of the image into pixels (tile_floats floats) with its two cut
 * weights (depth limit, threshold), and back in. */
void glint_render_job_pack_tile(const struct glint_render_job *job, int k, float *pixels,
                                double dropped[2]);
void glint_render_job_unpack_tile(struct glint_render_job *job, int k, const float *pixels,
                                  const double dropped[2]);

/* The counters this process's threads gathered (merge other processes' into it). */
void glint_render_job_counts(const struct glint_render_job *job, struct glint_stats *counts);

/* Moves the image into img (the caller destroys it) and, if stats is not NULL,
 * fills it: the counters of counts, the cut weights summed in tile order, the wall
 * time since create, the effects and the hierarchy's figures. */
void glint_render_job_finish(struct glint_render_job *job, const struct glint_stats *counts,
                             struct glint_image *img, struct glint_stats *stats);

#ifdef __cplusplus
}
#endif

#endif
