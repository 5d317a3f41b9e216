/* glint GLSL back end: a whole render through the generated shader on OpenGL
 * (gpu/egl.h), into the same image and statistics as glint_render. */
#ifndef GLINT_GPU_GLSL_RENDER_H
#define GLINT_GPU_GLSL_RENDER_H

#include "gpu/glsl_gen.h"
#include "render/render.h"
#include "util/image.h"

/* Time limit of one GLSL render: llvmpipe has no watchdog, so a shader that loops
 * forever would hold the machine; 600 s is ten times the course scene at 1920x1440
 * with fp64 on 2 cores. */
#define GLINT_GPU_TIMEOUT_DEFAULT_S 600.0

struct glint_gpu_render_opts {
    struct glint_render_settings settings;
    enum glint_gpu_precision precision;
    enum glint_gpu_form form;
    double timeout_s;     /* 0: GLINT_GPU_TIMEOUT_DEFAULT_S */
    const char *shader;   /* NULL: the generated one; else this text (check-shader) */
};

/* What the run took, beside the statistics. */
struct glint_gpu_render_info {
    double compile_s, run_s;
    char renderer[256];
};

/* Renders the scene (checked by glint_gpu_glsl_check: GLINT_EINVALID for what the
 * GLSL path lacks) into img (created here; the caller destroys it). stats gets the
 * counts the shader keeps (primary, shadow, reflected, refracted, tir,
 * depth-limited, nonfinite), seconds (the dispatches) and the effect mask.
 * GLINT_EIO starting with GLINT_GPU_NO_GL where OpenGL is missing. */
glint_status glint_gpu_render(const struct glint_scene *scene,
                              const struct glint_gpu_render_opts *opt, struct glint_image *img,
                              struct glint_stats *stats, struct glint_gpu_render_info *info,
                              struct glint_error *err);

#endif
