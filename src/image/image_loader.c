/* glint image loader: the C++ bridges live in two shared libraries that are
 * loaded on first use, each only by what needs it:
 *
 *   libglint_image.so    OpenImageIO: reading images, comparisons, heat maps
 *   libglint_display.so  OpenColorIO: the display transform of an sRGB PNG
 *
 * Why: Debian's OpenImageIO pulls in ~260 shared libraries; mapping and relocating
 * them costs ~0.7 s of CPU, more than a whole render of the course scene. Writing
 * images does not need it (image_write.c writes EXR and PNG through OpenEXRCore
 * and libpng), so `glint render` never loads it, and commands that read no image
 * never pay for it. OpenColorIO costs ~10 ms to load: only a PNG output pays that,
 * not every start of glint. The functions here have the names and contracts of
 * image_io.h and compare.h and forward to the libraries'. */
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

/* The functions of libglint_image.so (OpenImageIO). */
#define IMAGE_FUNCTIONS(X)                                                                 \
    X(glint_status, glint_image_read,                                                      \
      (const char *path, struct glint_image *img, struct glint_error *err), (path, img, err)) \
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

/* The functions of libglint_display.so (OpenColorIO). */
#define DISPLAY_FUNCTIONS(X)                                                               \
    X(glint_status, glint_image_display_transform,                                         \
      (float *rgb, int width, int height, struct glint_error *err), (rgb, width, height, err)) \
    X(glint_status, glint_image_display_open, (struct glint_display **out, struct glint_error *err), \
      (out, err))                                                                          \
    X(glint_status, glint_image_display_apply,                                             \
      (const struct glint_display *d, const float *src, float *dst, int width, int height, \
       struct glint_error *err),                                                           \
      (d, src, dst, width, height, err))                                                   \
    X(glint_status, glint_image_display_close, (struct glint_display *d, struct glint_error *err), \
      (d, err))

struct api {
#define X(ret, name, params, args) ret(*name) params;
    IMAGE_FUNCTIONS(X)
    DISPLAY_FUNCTIONS(X)
#undef X
    void (*thresholds_default)(struct glint_compare_thresholds *t);
    int (*has_labels)(void);
};

/* One bridge library: where it is looked for and whether it was loaded. */
struct bridge {
    const char *file;      /* its file name, also looked for beside the executable */
    const char *env;       /* the variable naming it explicitly */
    const char *build;     /* the build tree's copy (NULL if not configured) */
    const char *installed; /* the installed copy (NULL if not configured) */
    int (*bind)(void *handle);
    int loaded;            /* 1 loaded, -1 failed, 0 not tried */
    char message[1024];
};

static struct api api;
static pthread_mutex_t load_lock = PTHREAD_MUTEX_INITIALIZER;

static int bind_image(void *h)
{
#define X(ret, name, params, args) *(void **)(&api.name) = dlsym(h, #name);
    IMAGE_FUNCTIONS(X)
#undef X
    *(void **)(&api.thresholds_default) = dlsym(h, "glint_compare_thresholds_default");
    *(void **)(&api.has_labels) = dlsym(h, "glint_compare_heatmap_has_labels");
    return api.glint_image_read && api.glint_compare_images && api.glint_compare_heatmap &&
                   api.glint_compare_heatmap_map && api.thresholds_default && api.has_labels
               ? 0
               : -1;
}

static int bind_display(void *h)
{
#define X(ret, name, params, args) *(void **)(&api.name) = dlsym(h, #name);
    DISPLAY_FUNCTIONS(X)
#undef X
    return api.glint_image_display_transform && api.glint_image_display_open &&
                   api.glint_image_display_apply && api.glint_image_display_close
               ? 0
               : -1;
}

#ifndef GLINT_IMAGE_LIB_PATH
#define GLINT_IMAGE_LIB_PATH NULL
#endif
#ifndef GLINT_IMAGE_LIB_INSTALLED
#define GLINT_IMAGE_LIB_INSTALLED NULL
#endif
#ifndef GLINT_DISPLAY_LIB_PATH
#define GLINT_DISPLAY_LIB_PATH NULL
#endif
#ifndef GLINT_DISPLAY_LIB_INSTALLED
#define GLINT_DISPLAY_LIB_INSTALLED NULL
#endif

static struct bridge image_lib = {"libglint_image.so", "GLINT_IMAGE_LIB", GLINT_IMAGE_LIB_PATH,
                                  GLINT_IMAGE_LIB_INSTALLED, bind_image, 0, ""};
static struct bridge display_lib = {"libglint_display.so", "GLINT_DISPLAY_LIB",
                                    GLINT_DISPLAY_LIB_PATH, GLINT_DISPLAY_LIB_INSTALLED,
                                    bind_display, 0, ""};

/* Candidate paths: $<env>, the build tree's library, the installed one (cmake
 * --install to the configured prefix), beside the executable, then the loader's
 * search path. */
static void *open_library(const struct bridge *b)
{
    const char *candidates[3] = {getenv(b->env), b->build, b->installed};
    char path[4096];
    void *h;
    ssize_t n;
    int i;
    for (i = 0; i < 3; i++) {
        if (candidates[i] == NULL || candidates[i][0] == '\0') continue;
        if ((h = dlopen(candidates[i], RTLD_NOW | RTLD_LOCAL)) != NULL) return h;
    }
    n = readlink("/proc/self/exe", path, sizeof path - 64);
    if (n > 0) {
        char *slash;
        path[n] = '\0';
        slash = strrchr(path, '/');
        if (slash) {
            snprintf(slash + 1, sizeof path - (size_t)(slash + 1 - path), "%s", b->file);
            if ((h = dlopen(path, RTLD_NOW | RTLD_LOCAL)) != NULL) return h;
        }
    }
    return dlopen(b->file, RTLD_NOW | RTLD_LOCAL);
}

static void load_now(struct bridge *b)
{
    void *h = open_library(b);
    if (h == NULL) {
        const char *why = dlerror();
        snprintf(b->message, sizeof b->message,
                 "The image library %s could not be loaded (%s); it is built beside the "
                 "glint executable.",
                 b->file, why ? why : "not found");
        b->loaded = -1;
        return;
    }
    if (b->bind(h) != 0) {
        snprintf(b->message, sizeof b->message,
                 "The image library %s lacks glint's functions; rebuild glint.", b->file);
        b->loaded = -1;
        return;
    }
    b->loaded = 1;
}

static int ensure(struct bridge *b, struct glint_error *err)
{
    pthread_mutex_lock(&load_lock);
    if (b->loaded == 0) load_now(b);
    pthread_mutex_unlock(&load_lock);
    if (b->loaded < 0) {
        glint_error_set(err, GLINT_EIO, "%s", b->message);
        return -1;
    }
    return 0;
}

#define FORWARD(bridge, ret, name, params, args)                                           \
    ret name params                                                                        \
    {                                                                                      \
        if (ensure(&bridge, err) != 0) return GLINT_EIO;                                   \
        return api.name args;                                                              \
    }
#define X(ret, name, params, args) FORWARD(image_lib, ret, name, params, args)
IMAGE_FUNCTIONS(X)
#undef X
#define X(ret, name, params, args) FORWARD(display_lib, ret, name, params, args)
DISPLAY_FUNCTIONS(X)
#undef X

void glint_compare_thresholds_default(struct glint_compare_thresholds *t)
{
    /* idiff's defaults; kept here too so no library load is needed for them */
    if (ensure(&image_lib, NULL) == 0) {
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
    return ensure(&image_lib, NULL) == 0 ? api.has_labels() : 0;
}
