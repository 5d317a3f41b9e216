/* glint image loader: the C++ bridges to OpenImageIO and OpenColorIO live in a
 * shared library (libglint_image.so) that is loaded on first use, or in the
 * background as soon as a command knows it will need it (glint_image_preload).
 *
 * Why: Debian's OpenImageIO pulls in ~260 shared libraries; mapping and relocating
 * them costs 0.3-0.6 s of process start-up, more than a whole render of the course
 * scene. Loading them on a second thread while the scene is parsed and traced
 * hides that cost, and commands that write no image (effects, fresnel, curves,
 * raytree, export-pov) never pay it. The functions here have the names and
 * contracts of image_io.h and compare.h and forward to the library's. */
#define _GNU_SOURCE
#include <dlfcn.h>
#include <math.h>
#include <pthread.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>
#include <unistd.h>

#include "image/compare.h"
#include "image/image_io.h"
#include "image/image_loader.h"

#define API_FUNCTIONS(X)                                                                   \
    X(glint_status, glint_image_write,                                                     \
      (const char *path, const struct glint_image *img, const struct glint_image_attr *attrs, \
       int attr_count, struct glint_error *err),                                           \
      (path, img, attrs, attr_count, err))                                                 \
    X(glint_status, glint_image_write_linear16,                                            \
      (const char *path, const struct glint_image *img, struct glint_error *err),          \
      (path, img, err))                                                                    \
    X(glint_status, glint_image_read,                                                      \
      (const char *path, struct glint_image *img, struct glint_error *err), (path, img, err)) \
    X(glint_status, glint_image_display_transform,                                         \
      (float *rgb, int width, int height, struct glint_error *err), (rgb, width, height, err)) \
    X(glint_status, glint_compare_images,                                                  \
      (const struct glint_image *a, const struct glint_image *b,                           \
       const struct glint_compare_thresholds *t, struct glint_compare_result *res,         \
       struct glint_error *err),                                                           \
      (a, b, t, res, err))                                                                 \
    X(glint_status, glint_compare_heatmap,                                                 \
      (const struct glint_image *a, const struct glint_image *b, double scale,             \
       const char *path, struct glint_error *err),                                         \
      (a, b, scale, path, err))                                                            \
    X(glint_status, glint_compare_heatmap_map,                                             \
      (const struct glint_image *a, const struct glint_image *b, double scale,             \
       const char *colormap, const char *path, struct glint_error *err),                   \
      (a, b, scale, colormap, path, err))

struct api {
#define X(ret, name, params, args) ret(*name) params;
    API_FUNCTIONS(X)
#undef X
    void (*thresholds_default)(struct glint_compare_thresholds *t);
    int (*has_labels)(void);
};

static struct api api;
static int loaded = 0;            /* 1 loaded, -1 failed */
static char load_message[1024];
static pthread_mutex_t load_lock = PTHREAD_MUTEX_INITIALIZER;
static pthread_t preload_thread;
static int preload_started = 0;

/* Candidate paths: $GLINT_IMAGE_LIB, the build tree's library, the installed one
 * (cmake --install to the configured prefix), then beside the executable. */
static void *open_library(void)
{
    const char *env = getenv("GLINT_IMAGE_LIB");
    char path[4096];
    void *h;
    ssize_t n;
    if (env && env[0]) {
        h = dlopen(env, RTLD_NOW | RTLD_LOCAL);
        if (h) return h;
    }
#ifdef GLINT_IMAGE_LIB_PATH
    h = dlopen(GLINT_IMAGE_LIB_PATH, RTLD_NOW | RTLD_LOCAL);
    if (h) return h;
#endif
#ifdef GLINT_IMAGE_LIB_INSTALLED
    h = dlopen(GLINT_IMAGE_LIB_INSTALLED, RTLD_NOW | RTLD_LOCAL);
    if (h) return h;
#endif
    n = readlink("/proc/self/exe", path, sizeof path - 32);
    if (n > 0) {
        char *slash;
        path[n] = '\0';
        slash = strrchr(path, '/');
        if (slash) {
            strcpy(slash + 1, "libglint_image.so");
            h = dlopen(path, RTLD_NOW | RTLD_LOCAL);
            if (h) return h;
        }
    }
    return dlopen("libglint_image.so", RTLD_NOW | RTLD_LOCAL);
}

static void load_now(void)
{
    void *h = open_library();
    if (h == NULL) {
        const char *why = dlerror();
        snprintf(load_message, sizeof load_message,
                 "The image library libglint_image.so could not be loaded (%s); it is built "
                 "beside the glint executable.",
                 why ? why : "not found");
        loaded = -1;
        return;
    }
#define X(ret, name, params, args) *(void **)(&api.name) = dlsym(h, #name);
    API_FUNCTIONS(X)
#undef X
    *(void **)(&api.thresholds_default) = dlsym(h, "glint_compare_thresholds_default");
    *(void **)(&api.has_labels) = dlsym(h, "glint_compare_heatmap_has_labels");
    if (!api.glint_image_write || !api.glint_compare_images || !api.thresholds_default ||
        !api.has_labels) {
        snprintf(load_message, sizeof load_message,
                 "The image library libglint_image.so lacks glint's functions; rebuild glint.");
        loaded = -1;
        return;
    }
    loaded = 1;
}

static void *preload_main(void *arg)
{
    (void)arg;
    pthread_mutex_lock(&load_lock);
    if (loaded == 0) load_now();
    pthread_mutex_unlock(&load_lock);
    return NULL;
}

/* A program that returns from main while the loading thread is still inside
 * dlopen would tear the libraries down under it (and LeakSanitizer crashes on the
 * half-loaded TLS): exit waits for the thread. */
static void join_preload(void)
{
    int started;
    pthread_mutex_lock(&load_lock);
    started = preload_started;
    preload_started = 0;
    pthread_mutex_unlock(&load_lock);
    if (started) pthread_join(preload_thread, NULL);
}

void glint_image_preload(void)
{
    const char *env = getenv("GLINT_IMAGE_PRELOAD"); /* "0": load on first use only */
    if (env && strcmp(env, "0") == 0) return;
    pthread_mutex_lock(&load_lock);
    if (loaded == 0 && !preload_started &&
        pthread_create(&preload_thread, NULL, preload_main, NULL) == 0) {
        static int registered = 0;
        preload_started = 1;
        if (!registered) registered = atexit(join_preload) == 0;
    }
    pthread_mutex_unlock(&load_lock);
}

static int ensure(struct glint_error *err)
{
    join_preload();
    pthread_mutex_lock(&load_lock);
    if (loaded == 0) load_now();
    pthread_mutex_unlock(&load_lock);
    if (loaded < 0) {
        glint_error_set(err, GLINT_EIO, "%s", load_message);
        return -1;
    }
    return 0;
}

#define X(ret, name, params, args)                                                         \
    ret name params                                                                        \
    {                                                                                      \
        if (ensure(err) != 0) return GLINT_EIO;                                            \
        return api.name args;                                                              \
    }
API_FUNCTIONS(X)
#undef X

void glint_compare_thresholds_default(struct glint_compare_thresholds *t)
{
    /* idiff's defaults; kept here too so no library load is needed for them */
    if (ensure(NULL) == 0) {
        api.thresholds_default(t);
        return;
    }
    t->warnthresh = 1e-6;
    t->failthresh = 1e-6;
    t->failpercent = 0.0;
    t->hardfail = HUGE_VAL;
}

int glint_compare_heatmap_has_labels(void)
{
    return ensure(NULL) == 0 ? api.has_labels() : 0;
}
