/* glint report: the GLSL back end against the C tracer (glsl.h). */
#include "report/glsl.h"

#include <math.h>
#include <stdio.h>
#include <string.h>

#include "gpu/glsl_gen.h"
#include "gpu/glsl_render.h"
#include "image/compare.h"
#include "image/image_io.h"

/* The heat maps' top: differences of a tenth and above saturate; fp32's far checker
 * edges are whole colour steps (0.4-0.6), one 8-bit step shows as a tint. */
#define REPORT_GLSL_HEAT_SCALE 0.1

const char *glint_report_glsl_backend(int k)
{
    return k == GLINT_REPORT_GLSL_FP64 ? "glsl-fp64" : "glsl";
}

/* Largest and mean channel difference and the pixels with a channel over one 8-bit
 * step (NaN counts as over), as the attribution counts them. */
static void differences(const struct glint_image *c, const struct glint_image *g,
                        struct glint_report_glsl_row *row)
{
    size_t n = (size_t)c->width * (size_t)c->height, i;
    double sum = 0.0;
    row->pixels = (long long)n;
    row->differing = 0;
    row->max_error = 0.0;
    for (i = 0; i < n; i++) {
        int ch, over = 0;
        for (ch = 0; ch < 3; ch++) {
            double d = fabs((double)c->rgb[3 * i + (size_t)ch] - (double)g->rgb[3 * i + (size_t)ch]);
            if (!(d <= GLINT_ATTRIBUTION_DIFF)) over = 1;
            if (!(d <= row->max_error)) row->max_error = d; /* NaN is kept as the largest */
            sum += d;
        }
        row->differing += over;
    }
    row->mean_error = n > 0 ? sum / (3.0 * (double)n) : 0.0;
}

/* One backend: render, compare, attribute, heat map. A render that fails is a note
 * (returns 1: stop, the other backend would fail the same way when GL is missing). */
static int one_backend(const struct glint_scene *scene, const struct glint_render_options *ro,
                       int k, const struct glint_image *c, const float *mask, const char *dir,
                       struct glint_report_glsl *g, glint_status *st, struct glint_error *err)
{
    struct glint_gpu_render_opts o;
    struct glint_gpu_render_info info;
    struct glint_image img = {0};
    struct glint_stats stats;
    struct glint_error gerr;
    struct glint_report_glsl_row *row = &g->row[k];
    char path[1400];
    memset(&o, 0, sizeof o);
    o.settings = ro->settings;
    o.precision = k == GLINT_REPORT_GLSL_FP64 ? GLINT_GPU_FP64 : GLINT_GPU_FP32;
    o.form = GLINT_GPU_ITERATIVE;
    if (glint_gpu_render(scene, &o, &img, &stats, &info, &gerr) != GLINT_OK) {
        snprintf(g->note, sizeof g->note, "%s: %.480s", glint_report_glsl_backend(k), gerr.message);
        return 1;
    }
    snprintf(g->renderer, sizeof g->renderer, "%s", info.renderer);
    row->seconds = stats.seconds;
    row->compile_s = info.compile_s;
    differences(c, &img, row);
    glint_attribution_compute(c, &img, mask, NULL, &row->attr);
    if (k == GLINT_REPORT_GLSL_FP32) {
        snprintf(path, sizeof path, "%s/glsl.png", dir);
        *st = glint_image_write(path, &img, NULL, 0, err);
    }
    snprintf(path, sizeof path, "%s/%s-heat.png", dir, glint_report_glsl_backend(k));
    if (*st == GLINT_OK) *st = glint_compare_heatmap(c, &img, REPORT_GLSL_HEAT_SCALE, path, err);
    row->done = *st == GLINT_OK;
    glint_image_destroy(&img);
    return *st != GLINT_OK;
}

int glint_report_glsl_supported(const struct glint_scene *scene,
                                const struct glint_render_options *ro,
                                struct glint_report_glsl *g)
{
    struct glint_error why;
    memset(g, 0, sizeof *g);
    g->requested = 1;
    if (glint_gpu_glsl_check(scene, &ro->settings, &why) == GLINT_OK) return 1;
    snprintf(g->note, sizeof g->note, "not rendered: %.490s", why.message);
    return 0;
}

glint_status glint_report_glsl_scene(const struct glint_scene *scene,
                                     const struct glint_render_options *ro,
                                     const struct glint_image *c, const float *mask,
                                     double c_seconds, const char *dir,
                                     struct glint_report_glsl *g, struct glint_error *err)
{
    glint_status st = GLINT_OK;
    int k;
    g->c_seconds = c_seconds;
    for (k = 0; k < GLINT_REPORT_GLSL_BACKENDS; k++)
        if (one_backend(scene, ro, k, c, mask, dir, g, &st, err)) break;
    g->done = k == GLINT_REPORT_GLSL_BACKENDS;
    return st;
}
