/* glint report: the pile of plates with every internal reflection (polar_pile.h). */
#define _POSIX_C_SOURCE 200809L
#include "report/polar_pile.h"

#include <math.h>
#include <stdio.h>
#include <string.h>

#include "render/tracer.h"
#include "scene/effects.h"
#include "scene/limits.h"
#include "scene/scene.h"
#include "util/vec3.h"

/* The plates reach 1000 to each side, far beyond the displacement of any path
 * the threshold keeps (2.0e6 rays of at most 64 segments of length < 4). */
int glint_report_pile_text(char *text, size_t size, double n, int m, int depth, double threshold)
{
    int len, k;
    len = snprintf(text, size,
                   "render: {max_depth: %d, threshold: %.17g, polarization: stokes}\n"
                   "camera: {position: [0, -1, 0], look_at: [0, 0, 1]}\n"
                   "background: [0, 0, 0]\n"
                   "materials:\n"
                   "  glass: {refract: 1, ior: %.17g, fresnel: exact}\n"
                   "  sky: {ka: [1, 1, 1], kd: [0, 0, 0]}\n"
                   "objects:\n"
                   "  - {box: {min: [-1000, %d, -1000], max: [1000, %d, 1000]}, material: sky}\n",
                   depth, threshold, n, 2 * m, 2 * m + 1);
    for (k = 0; k < m && len > 0 && (size_t)len < size; k++)
        len += snprintf(text + len, size - (size_t)len,
                        "  - {box: {min: [-1000, %d, -1000], max: [1000, %d, 1000]}, "
                        "material: glass}\n",
                        2 * k, 2 * k + 1);
    return len > 0 && (size_t)len < size ? 0 : -1;
}

glint_status glint_report_pile_sum(double n, int m, double theta, double *t_s, double *t_p,
                                   struct glint_error *err)
{
    char text[2048];
    struct glint_scene *s = NULL;
    struct glint_tracer tr;
    struct glint_trace_ctx ctx;
    struct glint_stokes_rgb v;
    glint_status st;
    /* the design ray from below, in the plane z = 0; s = z is its s axis */
    glint_vec3 o = glint_vec3_make(0, -1, 0), d = glint_vec3_make(sin(theta), cos(theta), 0);
    glint_vec3 x = glint_vec3_make(0, 0, 1);
    if (glint_report_pile_text(text, sizeof text, n, m, GLINT_DEPTH_MAX,
                               GLINT_REPORT_PILE_THRESHOLD) != 0)
        return glint_error_set(err, GLINT_EINVALID, "a pile of %d plates does not fit the text", m);
    st = glint_scene_load_string(text, strlen(text), "pile-of-plates (uniform sky)", &s, err);
    if (st != GLINT_OK) return st;
    st = glint_tracer_init(&tr, s, &s->settings, glint_effects_analyze(s, &s->settings),
                           GLINT_TRACER_ACCEL_AUTO, err);
    if (st == GLINT_OK) {
        memset(&ctx, 0, sizeof ctx);
        v = glint_tracer_trace_stokes(&tr, &ctx, o, d, x, &tr.camera_media);
        /* the luminance of a grey sky is any channel's value: red */
        *t_s = v.s0.x + v.s1.x;
        *t_p = v.s0.x - v.s1.x;
        glint_tracer_destroy(&tr);
    }
    glint_scene_destroy(s);
    return st;
}
