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

#ifdef __cplusplus
}
#endif

#endif
