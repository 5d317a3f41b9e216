/* glint GLSL back end: one render through OpenGL (see glsl_render.h). */
#include "gpu/glsl_render.h"

#include <stdio.h>
#include <stdlib.h>
#include <string.h>

#include "gpu/egl.h"
#include "gpu/glsl_layout.h"
#include "scene/effects.h"

/* The scene buffer in the shader's precision: doubles as they are, or floats. */
static void *scene_buffer(const double *data, size_t count, bool fp64, size_t *bytes)
{
    size_t k;
    float *f;
    if (fp64) {
        void *d = malloc(count * sizeof(double));
        if (d) memcpy(d, data, count * sizeof(double));
        *bytes = count * sizeof(double);
        return d;
    }
    f = malloc(count * sizeof(float));
    if (f)
        for (k = 0; k < count; k++) f[k] = (float)data[k];
    *bytes = count * sizeof(float);
    return f;
}

static void fill_stats(const uint32_t *c, const struct glint_gpu_render_opts *opt,
                       unsigned effects, double seconds, struct glint_stats *stats)
{
    memset(stats, 0, sizeof *stats);
    stats->primary = c[GLINT_GPU_COUNT_PRIMARY];
    stats->shadow = c[GLINT_GPU_COUNT_SHADOW];
    stats->reflected = c[GLINT_GPU_COUNT_REFLECTED];
    stats->refracted = c[GLINT_GPU_COUNT_REFRACTED];
    stats->tir = c[GLINT_GPU_COUNT_TIR];
    stats->depth_limited = c[GLINT_GPU_COUNT_DEPTH_LIMITED];
    stats->medium_overflow = c[GLINT_GPU_COUNT_MEDIUM_OVERFLOW];
    stats->nonfinite = c[GLINT_GPU_COUNT_NONFINITE];
    stats->max_depth_reached = opt->settings.max_depth; /* not tracked by the shader */
    stats->seconds = seconds;
    stats->effects = effects;
}

/* Generates the shader (unless given) and runs it. */
static glint_status run_shader(const struct glint_gpu_render_opts *opt, const void *buf,
                               size_t bytes, struct glint_image *img, uint32_t *counters,
                               struct glint_gpu_render_info *info, struct glint_error *err)
{
    struct glint_gpu_glsl_opts gen = {opt->settings.max_depth, opt->precision, opt->form};
    struct glint_gpu_run run;
    struct glint_gpu_gl *gl = NULL;
    char *text = NULL;
    size_t len;
    glint_status st = GLINT_OK;
    if (opt->shader == NULL) st = glint_gpu_glsl_generate(&gen, &text, &len, err);
    if (st == GLINT_OK) st = glint_gpu_gl_open(&gl, err);
    if (st == GLINT_OK) {
        memset(&run, 0, sizeof run);
        run.shader = opt->shader ? opt->shader : text;
        run.scene = buf;
        run.scene_bytes = bytes;
        run.width = img->width;
        run.height = img->height;
        run.rgb = img->rgb;
        run.counters = counters;
        run.counter_count = GLINT_GPU_COUNTER_COUNT;
        run.timeout_s = opt->timeout_s > 0.0 ? opt->timeout_s : GLINT_GPU_TIMEOUT_DEFAULT_S;
        st = glint_gpu_gl_run(gl, &run, err);
        info->compile_s = run.compile_s;
        info->run_s = run.run_s;
        snprintf(info->renderer, sizeof info->renderer, "%s", glint_gpu_gl_describe(gl));
    }
    glint_gpu_gl_close(gl);
    free(text);
    return st;
}

glint_status glint_gpu_render(const struct glint_scene *scene,
                              const struct glint_gpu_render_opts *opt, struct glint_image *img,
                              struct glint_stats *stats, struct glint_gpu_render_info *info,
                              struct glint_error *err)
{
    const struct glint_render_settings *s = &opt->settings;
    uint32_t counters[GLINT_GPU_COUNTER_COUNT] = {0};
    double *data = NULL;
    void *buf = NULL;
    size_t count = 0, bytes = 0;
    glint_status st;
    memset(info, 0, sizeof *info);
    memset(img, 0, sizeof *img);
    if ((st = glint_gpu_glsl_pack(scene, s, &data, &count, err)) != GLINT_OK) return st;
    buf = scene_buffer(data, count, opt->precision == GLINT_GPU_FP64, &bytes);
    free(data);
    if (buf == NULL) return glint_error_set(err, GLINT_ENOMEM, "Not enough memory for the scene.");
    if ((st = glint_image_create(img, s->width, s->height, err)) == GLINT_OK)
        st = run_shader(opt, buf, bytes, img, counters, info, err);
    free(buf);
    if (st != GLINT_OK) {
        glint_image_destroy(img);
        return st;
    }
    fill_stats(counters, opt, glint_effects_analyze(scene, s), info->run_s, stats);
    return GLINT_OK;
}
