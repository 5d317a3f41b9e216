/* glint GLSL back end: the EGL/OpenGL bridge. libEGL is opened with dlopen on first
 * use (and every GL function found through eglGetProcAddress), so only the GLSL
 * commands load Mesa and `glint render` with the C back end starts as before; a
 * machine without libEGL builds and runs everything else. The context is OpenGL
 * 4.5 core on EGL_MESA_platform_surfaceless: no display, no window. */
#ifndef GLINT_GPU_EGL_H
#define GLINT_GPU_EGL_H

#include <stddef.h>
#include <stdint.h>

#include "util/error.h"

/* The text every "no usable OpenGL" error starts with, so tests can tell a machine
 * without GL (they skip) from a failure. */
#define GLINT_GPU_NO_GL "OpenGL 4.5 is not available"

struct glint_gpu_gl;

/* Opens libEGL, a surfaceless display and an OpenGL 4.5 core context, current on
 * the calling thread. GLINT_EIO with a message starting GLINT_GPU_NO_GL when any
 * step fails. *gl is freed by glint_gpu_gl_close. */
glint_status glint_gpu_gl_open(struct glint_gpu_gl **gl, struct glint_error *err);
void glint_gpu_gl_close(struct glint_gpu_gl *gl);

/* "renderer, version" of the context (static storage of the bridge). */
const char *glint_gpu_gl_describe(const struct glint_gpu_gl *gl);

/* One compute run of the generated shader: binding 0 the scene buffer (scene_bytes),
 * 1 the image (width x height float RGB into rgb), 2 the counters (count uints, in
 * and out). The image is dispatched in bands of rows, and a run longer than
 * timeout_s (llvmpipe has no watchdog) stops at the next band with GLINT_EIO and a
 * message saying so. Compile errors are GLINT_EINVALID with Mesa's log, whose
 * "0:LINE(COL)" positions are lines of the shader text. compile_s and run_s (may
 * be NULL) receive the wall time of the compile and link and of the dispatches. */
struct glint_gpu_run {
    const char *shader;
    const void *scene;
    size_t scene_bytes;
    int width, height;
    float *rgb;
    uint32_t *counters;
    int counter_count;
    double timeout_s;
    double compile_s, run_s;
};

glint_status glint_gpu_gl_run(struct glint_gpu_gl *gl, struct glint_gpu_run *run,
                              struct glint_error *err);

#endif
