/* glint GLSL back end: the EGL/OpenGL bridge (see egl.h). The handful of EGL and GL
 * names used are declared here with the values of the Khronos registry, so the
 * build needs no GL headers and a machine without libEGL still builds glint. */
#define _GNU_SOURCE
#include "gpu/egl.h"

#include <dlfcn.h>
#include <stdbool.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

#include "util/clock.h"
#include "util/interrupt.h"

/* ---- the EGL and GL names (Khronos egl.h, eglext.h, glcorearb.h) ---------------- */

typedef void *EGLDisplay, *EGLContext, *EGLConfig, *EGLSurface;
typedef int32_t EGLint;
typedef unsigned int EGLBoolean, EGLenum;
typedef unsigned int GLenum, GLuint, GLbitfield;
typedef int GLint, GLsizei;
typedef char GLchar;
typedef ptrdiff_t GLsizeiptr, GLintptr;

#define EGL_PLATFORM_SURFACELESS_MESA 0x31DD
#define EGL_OPENGL_API 0x30A2
#define EGL_CONTEXT_MAJOR_VERSION 0x3098
#define EGL_CONTEXT_MINOR_VERSION 0x30FB
#define EGL_CONTEXT_OPENGL_PROFILE_MASK 0x30FD
#define EGL_CONTEXT_OPENGL_CORE_PROFILE_BIT 0x1
#define EGL_NONE 0x3038
#define GL_COMPUTE_SHADER 0x91B9
#define GL_COMPILE_STATUS 0x8B81
#define GL_LINK_STATUS 0x8B82
#define GL_INFO_LOG_LENGTH 0x8B84
#define GL_SHADER_STORAGE_BUFFER 0x90D2
#define GL_STATIC_DRAW 0x88E4
#define GL_DYNAMIC_READ 0x88E9
#define GL_ALL_BARRIER_BITS 0xFFFFFFFFu
#define GL_RENDERER 0x1F01
#define GL_VERSION 0x1F02

/* Rows per dispatch: the timeout and signals are checked between bands, and a band
 * of 16 rows (two workgroup rows) at 800 pixels is ~10 ms of llvmpipe work for the
 * course scene, so a stop takes effect well within a second. */
#define GLINT_GPU_BAND_ROWS 16

#define EGL_FUNCTIONS(X)                                                                   \
    X(void *, eglGetProcAddress, (const char *name))                                      \
    X(EGLDisplay, eglGetPlatformDisplay, (EGLenum platform, void *native, const intptr_t *attrs)) \
    X(EGLBoolean, eglInitialize, (EGLDisplay d, EGLint *major, EGLint *minor))            \
    X(EGLBoolean, eglBindAPI, (EGLenum api))                                              \
    X(EGLContext, eglCreateContext, (EGLDisplay d, EGLConfig c, EGLContext share, const EGLint *attrs)) \
    X(EGLBoolean, eglMakeCurrent, (EGLDisplay d, EGLSurface dr, EGLSurface rd, EGLContext c)) \
    X(EGLBoolean, eglDestroyContext, (EGLDisplay d, EGLContext c))                        \
    X(EGLBoolean, eglTerminate, (EGLDisplay d))                                           \
    X(EGLBoolean, eglReleaseThread, (void))                                               \
    X(EGLint, eglGetError, (void))

#define GL_FUNCTIONS(X)                                                                    \
    X(GLuint, glCreateShader, (GLenum type))                                              \
    X(void, glShaderSource, (GLuint s, GLsizei n, const GLchar *const *src, const GLint *len)) \
    X(void, glCompileShader, (GLuint s))                                                  \
    X(void, glGetShaderiv, (GLuint s, GLenum pname, GLint *v))                            \
    X(void, glGetShaderInfoLog, (GLuint s, GLsizei max, GLsizei *len, GLchar *log))       \
    X(GLuint, glCreateProgram, (void))                                                    \
    X(void, glAttachShader, (GLuint p, GLuint s))                                         \
    X(void, glLinkProgram, (GLuint p))                                                    \
    X(void, glGetProgramiv, (GLuint p, GLenum pname, GLint *v))                           \
    X(void, glGetProgramInfoLog, (GLuint p, GLsizei max, GLsizei *len, GLchar *log))      \
    X(void, glUseProgram, (GLuint p))                                                     \
    X(void, glDeleteShader, (GLuint s))                                                   \
    X(void, glDeleteProgram, (GLuint p))                                                  \
    X(void, glGenBuffers, (GLsizei n, GLuint *b))                                         \
    X(void, glDeleteBuffers, (GLsizei n, const GLuint *b))                                \
    X(void, glBindBuffer, (GLenum target, GLuint b))                                      \
    X(void, glBindBufferBase, (GLenum target, GLuint index, GLuint b))                    \
    X(void, glBufferData, (GLenum target, GLsizeiptr size, const void *data, GLenum usage)) \
    X(void, glGetBufferSubData, (GLenum target, GLintptr off, GLsizeiptr size, void *data)) \
    X(void, glUniform2i, (GLint loc, GLint x, GLint y))                                   \
    X(void, glDispatchCompute, (GLuint x, GLuint y, GLuint z))                            \
    X(void, glMemoryBarrier, (GLbitfield b))                                              \
    X(void, glFinish, (void))                                                             \
    X(const unsigned char *, glGetString, (GLenum name))

struct glint_gpu_gl {
    void *lib;
    EGLDisplay display;
    EGLContext context;
    char description[256];
#define X(ret, name, params) ret(*name) params;
    EGL_FUNCTIONS(X)
    GL_FUNCTIONS(X)
#undef X
};

static glint_status no_gl(struct glint_gpu_gl *gl, struct glint_error *err, const char *why)
{
    glint_error_set(err, GLINT_EIO, GLINT_GPU_NO_GL " (%s); the GLSL back end needs Mesa's EGL "
                                   "and OpenGL drivers (Debian: libegl1 libegl-mesa0 "
                                   "libgl1-mesa-dri).", why);
    glint_gpu_gl_close(gl);
    return GLINT_EIO;
}

/* dlsym into a function pointer without the object-to-function cast warning */
static void load_symbol(void *target, void *symbol)
{
    memcpy(target, &symbol, sizeof symbol);
}

static glint_status load_functions(struct glint_gpu_gl *gl, struct glint_error *err)
{
    char why[160];
#define X(ret, name, params)                                                               \
    load_symbol(&gl->name, dlsym(gl->lib, #name));                                         \
    if (gl->name == NULL) {                                                                \
        snprintf(why, sizeof why, "libEGL has no %s", #name);                              \
        return no_gl(gl, err, why);                                                        \
    }
    EGL_FUNCTIONS(X)
#undef X
    return GLINT_OK;
}

static glint_status load_gl(struct glint_gpu_gl *gl, struct glint_error *err)
{
    char why[160];
#define X(ret, name, params)                                                               \
    load_symbol(&gl->name, gl->eglGetProcAddress(#name));                                  \
    if (gl->name == NULL) {                                                                \
        snprintf(why, sizeof why, "the driver has no %s", #name);                          \
        return no_gl(gl, err, why);                                                        \
    }
    GL_FUNCTIONS(X)
#undef X
    return GLINT_OK;
}

glint_status glint_gpu_gl_open(struct glint_gpu_gl **out, struct glint_error *err)
{
    static const EGLint ctx_attrs[] = {EGL_CONTEXT_MAJOR_VERSION, 4, EGL_CONTEXT_MINOR_VERSION,
                                       5, EGL_CONTEXT_OPENGL_PROFILE_MASK,
                                       EGL_CONTEXT_OPENGL_CORE_PROFILE_BIT, EGL_NONE};
    struct glint_gpu_gl *gl = calloc(1, sizeof *gl);
    glint_status st;
    EGLint major, minor;
    *out = NULL;
    if (gl == NULL) return glint_error_set(err, GLINT_ENOMEM, "Not enough memory for OpenGL.");
    gl->lib = dlopen("libEGL.so.1", RTLD_NOW | RTLD_LOCAL);
    if (gl->lib == NULL) return no_gl(gl, err, "libEGL.so.1 cannot be loaded");
    if ((st = load_functions(gl, err)) != GLINT_OK) return st;
    gl->display = gl->eglGetPlatformDisplay(EGL_PLATFORM_SURFACELESS_MESA, NULL, NULL);
    if (gl->display == NULL || !gl->eglInitialize(gl->display, &major, &minor))
        return no_gl(gl, err, "no EGL_MESA_platform_surfaceless display");
    if (!gl->eglBindAPI(EGL_OPENGL_API)) return no_gl(gl, err, "EGL has no OpenGL API");
    gl->context = gl->eglCreateContext(gl->display, NULL, NULL, ctx_attrs);
    if (gl->context == NULL) return no_gl(gl, err, "no OpenGL 4.5 core context");
    if (!gl->eglMakeCurrent(gl->display, NULL, NULL, gl->context))
        return no_gl(gl, err, "the context cannot be made current without a surface");
    if ((st = load_gl(gl, err)) != GLINT_OK) return st;
    snprintf(gl->description, sizeof gl->description, "%s, %s",
             (const char *)gl->glGetString(GL_RENDERER), (const char *)gl->glGetString(GL_VERSION));
    *out = gl;
    return GLINT_OK;
}

void glint_gpu_gl_close(struct glint_gpu_gl *gl)
{
    if (gl == NULL) return;
    if (gl->context != NULL) {
        gl->eglMakeCurrent(gl->display, NULL, NULL, NULL);
        gl->eglDestroyContext(gl->display, gl->context);
    }
    if (gl->display != NULL) gl->eglTerminate(gl->display);
    if (gl->eglReleaseThread != NULL) gl->eglReleaseThread();
    /* libEGL stays loaded: Mesa registers atexit handlers and thread-local state that
     * an unloaded library would leave dangling */
    free(gl);
}

const char *glint_gpu_gl_describe(const struct glint_gpu_gl *gl)
{
    return gl->description;
}

/* The info log of a shader or program, into err as GLINT_EINVALID. */
static glint_status compile_error(struct glint_gpu_gl *gl, GLuint obj, bool program,
                                  struct glint_error *err)
{
    GLint len = 0;
    char *log;
    if (program)
        gl->glGetProgramiv(obj, GL_INFO_LOG_LENGTH, &len);
    else
        gl->glGetShaderiv(obj, GL_INFO_LOG_LENGTH, &len);
    log = calloc((size_t)(len > 0 ? len : 1) + 1, 1);
    if (log != NULL && len > 0) {
        if (program)
            gl->glGetProgramInfoLog(obj, len, NULL, log);
        else
            gl->glGetShaderInfoLog(obj, len, NULL, log);
    }
    glint_error_set(err, GLINT_EINVALID, "The shader does not %s:\n%s",
                    program ? "link" : "compile", log ? log : "(no log)");
    free(log);
    return GLINT_EINVALID;
}

static glint_status build_program(struct glint_gpu_gl *gl, const char *src, GLuint *prog,
                                  struct glint_error *err)
{
    GLuint sh = gl->glCreateShader(GL_COMPUTE_SHADER);
    GLint ok = 0;
    glint_status st = GLINT_OK;
    gl->glShaderSource(sh, 1, &src, NULL);
    gl->glCompileShader(sh);
    gl->glGetShaderiv(sh, GL_COMPILE_STATUS, &ok);
    *prog = 0;
    if (!ok) {
        st = compile_error(gl, sh, false, err);
        gl->glDeleteShader(sh);
        return st;
    }
    *prog = gl->glCreateProgram();
    gl->glAttachShader(*prog, sh);
    gl->glLinkProgram(*prog);
    gl->glDeleteShader(sh);
    gl->glGetProgramiv(*prog, GL_LINK_STATUS, &ok);
    if (!ok) {
        st = compile_error(gl, *prog, true, err);
        gl->glDeleteProgram(*prog);
        *prog = 0;
    }
    return st;
}

/* The bands of rows, each dispatched and finished before the next is started. */
static glint_status dispatch(struct glint_gpu_gl *gl, const struct glint_gpu_run *run,
                             double start, struct glint_error *err)
{
    GLuint groups_x = (GLuint)((run->width + 7) / 8);
    int y;
    glint_status st;
    for (y = 0; y < run->height; y += GLINT_GPU_BAND_ROWS) {
        int rows = run->height - y < GLINT_GPU_BAND_ROWS ? run->height - y : GLINT_GPU_BAND_ROWS;
        gl->glUniform2i(0, 0, y);
        gl->glDispatchCompute(groups_x, (GLuint)((rows + 7) / 8), 1);
        gl->glFinish();
        if ((st = glint_interrupt_check("the GLSL render", err)) != GLINT_OK) return st;
        if (run->timeout_s > 0.0 && glint_clock_now() - start > run->timeout_s)
            return glint_error_set(err, GLINT_EIO,
                                   "The shader ran longer than %.0f s (rows 0 to %d of %d done) "
                                   "and was stopped: llvmpipe has no watchdog, so glint stops "
                                   "a run at its time limit.",
                                   run->timeout_s, y + rows, run->height);
    }
    return GLINT_OK;
}

glint_status glint_gpu_gl_run(struct glint_gpu_gl *gl, struct glint_gpu_run *run,
                              struct glint_error *err)
{
    GLuint prog, buf[3];
    size_t img_bytes = (size_t)run->width * (size_t)run->height * 3 * sizeof(float);
    size_t cnt_bytes = (size_t)run->counter_count * sizeof(uint32_t);
    double t0 = glint_clock_now(), t1;
    glint_status st = build_program(gl, run->shader, &prog, err);
    int k;
    run->compile_s = glint_clock_now() - t0;
    if (st != GLINT_OK) return st;
    gl->glUseProgram(prog);
    gl->glGenBuffers(3, buf);
    gl->glBindBuffer(GL_SHADER_STORAGE_BUFFER, buf[0]);
    gl->glBufferData(GL_SHADER_STORAGE_BUFFER, (GLsizeiptr)run->scene_bytes, run->scene,
                     GL_STATIC_DRAW);
    gl->glBindBuffer(GL_SHADER_STORAGE_BUFFER, buf[1]);
    gl->glBufferData(GL_SHADER_STORAGE_BUFFER, (GLsizeiptr)img_bytes, NULL, GL_DYNAMIC_READ);
    gl->glBindBuffer(GL_SHADER_STORAGE_BUFFER, buf[2]);
    gl->glBufferData(GL_SHADER_STORAGE_BUFFER, (GLsizeiptr)cnt_bytes, run->counters,
                     GL_DYNAMIC_READ);
    for (k = 0; k < 3; k++) gl->glBindBufferBase(GL_SHADER_STORAGE_BUFFER, (GLuint)k, buf[k]);
    t1 = glint_clock_now();
    st = dispatch(gl, run, t1, err);
    gl->glMemoryBarrier(GL_ALL_BARRIER_BITS);
    run->run_s = glint_clock_now() - t1;
    if (st == GLINT_OK) {
        gl->glBindBuffer(GL_SHADER_STORAGE_BUFFER, buf[1]);
        gl->glGetBufferSubData(GL_SHADER_STORAGE_BUFFER, 0, (GLsizeiptr)img_bytes, run->rgb);
        gl->glBindBuffer(GL_SHADER_STORAGE_BUFFER, buf[2]);
        gl->glGetBufferSubData(GL_SHADER_STORAGE_BUFFER, 0, (GLsizeiptr)cnt_bytes, run->counters);
    }
    gl->glDeleteBuffers(3, buf);
    gl->glUseProgram(0);
    gl->glDeleteProgram(prog);
    return st;
}
