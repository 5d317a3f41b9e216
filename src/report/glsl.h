/* glint report: the GLSL back end against the C tracer, per scene (`glint report
 * --glsl`): the precision question as a cost. Each scene the GLSL path supports is
 * rendered at the report's size in fp32 and fp64 (the iterative form, which serves
 * every depth) and compared with the C render: pixels over one 8-bit step, largest
 * and mean error, the effects the differing pixels involve (study/attribution.h) and
 * the time of each. Fixed-size data, so a scene's record moves between MPI ranks as
 * bytes (report.h). */
#ifndef GLINT_REPORT_GLSL_H
#define GLINT_REPORT_GLSL_H

#include "render/render.h"
#include "scene/scene.h"
#include "study/attribution.h"
#include "util/error.h"

enum { GLINT_REPORT_GLSL_FP32 = 0, GLINT_REPORT_GLSL_FP64, GLINT_REPORT_GLSL_BACKENDS };

/* The effects named per backend: the attribution's first ones. */
#define GLINT_REPORT_GLSL_WHERE 3

struct glint_report_glsl_row {
    int done;            /* rendered and compared */
    double seconds;      /* the shader's dispatches (its statistics' trace time) */
    double compile_s;    /* the shader's compile (Mesa's disk cache makes repeats fast) */
    long long pixels, differing;
    double max_error, mean_error;
    struct glint_attribution attr;
};

struct glint_report_glsl {
    int requested;       /* the report ran with --glsl */
    int done;            /* both backends rendered */
    char note[512];      /* why not: the scene has what the GLSL path lacks, no OpenGL */
    double c_seconds;    /* the C tracer's trace time of the report's render */
    char renderer[256];  /* GL_RENDERER */
    struct glint_report_glsl_row row[GLINT_REPORT_GLSL_BACKENDS];
};

/* The backend's name as `--backend` spells it: "glsl", "glsl-fp64". */
const char *glint_report_glsl_backend(int k);

/* Whether the GLSL path renders the scene with ro's settings; if not, g says why
 * (g is reset and marked requested either way). */
int glint_report_glsl_supported(const struct glint_scene *scene,
                                const struct glint_render_options *ro,
                                struct glint_report_glsl *g);

/* Renders the scene with ro's settings through both backends and compares each with
 * the C render c, whose effects mask is mask (the report's render with the mask
 * channel; c_seconds, the trace time of its render without it, is the C figure),
 * writing dir/glsl.png, dir/glsl-heat.png and dir/glsl-fp64-heat.png. A machine
 * without OpenGL 4.5 is a note in g, not an error; the return is not GLINT_OK only
 * for a failed write (err). */
glint_status glint_report_glsl_scene(const struct glint_scene *scene,
                                     const struct glint_render_options *ro,
                                     const struct glint_image *c, const float *mask,
                                     double c_seconds, const char *dir,
                                     struct glint_report_glsl *g, struct glint_error *err);

#endif
