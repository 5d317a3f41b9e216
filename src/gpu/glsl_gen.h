/* glint GLSL back end: the course notes' method as a GLSL 4.50 compute shader.
 * glint_gpu_glsl_generate writes a self-contained shader for a recursion depth,
 * a precision and a form (the recursion unrolled one function per level, or the
 * iterative walk with an explicit stack); the scene itself is data
 * (glint_gpu_glsl_pack), so one shader serves every scene of that depth.
 * Supported: spheres, planes and hollow spheres, every material of the course's
 * combination (not NFF's additive one), unpolarized light in RGB, every Fresnel mode,
 * Beer, nested media, checker texture, filtered and opaque shadows, both offset
 * modes, the adaptive threshold; one sample per pixel. Everything else is refused
 * by glint_gpu_glsl_check with GLINT_EINVALID (exit 3) naming it. */
#ifndef GLINT_GPU_GLSL_GEN_H
#define GLINT_GPU_GLSL_GEN_H

#include <stddef.h>

#include "scene/scene.h"
#include "util/error.h"

enum glint_gpu_precision { GLINT_GPU_FP32 = 0, GLINT_GPU_FP64 };
enum glint_gpu_form { GLINT_GPU_UNROLLED = 0, GLINT_GPU_ITERATIVE };

/* The workgroup is GLINT_GPU_LOCAL_SIZE^2 invocations, one per pixel: 8 x 8 = 64 is
 * the size Mesa's llvmpipe runs as one 8-wide (256-bit) SIMD pass per row. */
#define GLINT_GPU_LOCAL_SIZE 8

/* The deepest unrolled shader generated: Mesa inlines every function, so the
 * unrolled code grows as 2^depth (docs/glsl.md has the compile times); beyond this
 * the iterative form is the one to use. */
#define GLINT_GPU_UNROLLED_DEPTH_MAX 10

struct glint_gpu_glsl_opts {
    int depth; /* 0 .. GLINT_DEPTH_MAX (unrolled: .. GLINT_GPU_UNROLLED_DEPTH_MAX) */
    enum glint_gpu_precision precision;
    enum glint_gpu_form form;
};

/* The shader text (malloc'ed, NUL-terminated; the caller frees it) and its length.
 * GLINT_EINVALID for a depth out of range, GLINT_ENOMEM. */
glint_status glint_gpu_glsl_generate(const struct glint_gpu_glsl_opts *opt, char **text,
                                     size_t *len, struct glint_error *err);

/* The shader without its recursion and main(): the defines, the constants, the
 * buffers and every helper (the fp64 exp, log and pow included), for shaders that
 * bring their own main (the numerics tests, a user's trace for check-shader). Same
 * ownership and errors as glint_gpu_glsl_generate. */
glint_status glint_gpu_glsl_preamble(const struct glint_gpu_glsl_opts *opt, char **text,
                                     size_t *len, struct glint_error *err);

/* Whether the GLSL path renders this scene with these settings: GLINT_EINVALID with
 * "file:line:col: " naming the first object (or the setting) it does not support. */
glint_status glint_gpu_glsl_check(const struct glint_scene *scene,
                                  const struct glint_render_settings *settings,
                                  struct glint_error *err);

/* The scene buffer (gpu/glsl_layout.h) for these settings, as doubles (the bridge
 * converts to float for fp32): *data malloc'ed, the caller frees it; *count reals.
 * Checks the scene first (glint_gpu_glsl_check); GLINT_EINVALID, GLINT_ENOMEM. */
glint_status glint_gpu_glsl_pack(const struct glint_scene *scene,
                                 const struct glint_render_settings *settings, double **data,
                                 size_t *count, struct glint_error *err);

#endif
