/* glint check-shader: the thresholds of the differing pixels per scene (see
 * check_shader.h; the attribution to effects is study/attribution.c). */
#include "cli/check_shader.h"

#include <math.h>
#include <string.h>

/* The share of pixels over GLINT_ATTRIBUTION_DIFF that examples/shaders/correct.glsl (the
 * correct fp32 port) shows against the C tracer, per course scene, at check-shader's
 * default size and depth (80 x 60, depth 2); measured on llvmpipe (Mesa 22.3.6) and
 * checked by tests/gpu/test_check_shader.sh, which fails when the correct port
 * exceeds a threshold or a threshold is looser than the margin allows. Every
 * difference is fp32's: a far hit on the other side of a checker edge
 * (docs/glsl.md, "Accuracy against the C tracer"). */
static const struct {
    const char *scene;
    double percent;
} measured[] = {
    {"course-spheres", 0.7708},   /* 37 of 4800 pixels */
    {"absorbing-hollow", 1.1875}, /* 57 */
    {"beer-depth", 2.2292},       /* 107 */
    {"fresnel-vs-r0", 0.9583},    /* 46 */
    {"schlick-variants", 4.0833}, /* 196 */
    {"snells-window", 4.9375},    /* 237 */
    {"check-mistakes", 0.0},      /* examples/shaders/scenes: no pixel */
    {"check-exit", 0.0},          /* examples/shaders/scenes: no pixel */
};

/* The margin over the measured share: another correct fp32 port rounds differently
 * (GLSL's own refract, k without compensation, another order of the sums) and so
 * moves other far checker edges; twice the measured share plus half a percent of the
 * pixels (24 of 80 x 60) leaves room for that, and every classic mistake of
 * examples/shaders differs on several times more. */
#define GLINT_CHECK_MARGIN_FACTOR 2.0
#define GLINT_CHECK_MARGIN_PERCENT 0.5

void glint_check_threshold(struct glint_check_scene *s)
{
    size_t k;
    double largest = 0.0;
    s->in_table = 0;
    s->measured_percent = 0.0;
    for (k = 0; k < sizeof measured / sizeof measured[0]; k++) {
        if (measured[k].percent > largest) largest = measured[k].percent;
        if (strcmp(measured[k].scene, s->name) == 0) {
            s->in_table = 1;
            s->measured_percent = measured[k].percent;
        }
    }
    /* a scene of the user's own: the largest measured share of the course scenes */
    if (!s->in_table) s->measured_percent = largest;
    s->threshold_percent =
        GLINT_CHECK_MARGIN_FACTOR * s->measured_percent + GLINT_CHECK_MARGIN_PERCENT;
}
