/* glint image writing (image_io.h): checks an image, turns it into the file's
 * codes and writes it atomically through the format's writer, OpenEXRCore for
 * .exr (exr_write.c) and libpng for .png (png_write.c). No OpenImageIO: a render
 * that writes its images never loads it. The display codes of an sRGB PNG come
 * from OpenColorIO (glint_image_display_transform). */
#include <math.h>
#include <omp.h>
#include <stdint.h>
#include <stdlib.h>
#include <string.h>

#include "image/exr_write.h"
#include "image/image_io.h"
#include "image/png_write.h"
#include "util/bigbuf.h"
#include "util/fileio.h"

/* Largest 8-bit and 16-bit codes; PNG stores code / max as the value. */
#define GLINT_CODE_MAX8 255.0
#define GLINT_CODE_MAX16 65535.0

/* Quantizes v in the way POV-Ray's IntEncode does (POVRAY_FACTS.md section 9):
 * clamp to [0, 1], then code = floor(v * max + 0.5). */
static unsigned quantize(double v, double max)
{
    if (!(v > 0.0)) v = 0.0; /* also maps a NaN to 0, although callers refuse NaN first */
    if (v > 1.0) v = 1.0;
    return (unsigned)floor(v * max + 0.5);
}

/* Refuses non-finite values: a NaN or Inf in a file means the renderer let one
 * through, and a display transform or quantizer would hide it. */
static glint_status check_image(const char *path, const struct glint_image *img,
                                struct glint_error *err)
{
    size_t n, i;
    int k;
    if (img == NULL || img->rgb == NULL || img->width <= 0 || img->height <= 0)
        return glint_error_set(err, GLINT_EINVALID,
                               "%s: the image to write is empty (no pixels).", path);
    n = (size_t)img->width * (size_t)img->height;
    for (i = 0; i < n * 3u; ++i) {
        if (isfinite(img->rgb[i])) continue;
        return glint_error_set(
            err, GLINT_EINVALID,
            "%s: pixel (%d, %d) channel %c is not finite (%g); nothing was written.", path,
            (int)(i / 3u % (size_t)img->width), (int)(i / 3u / (size_t)img->width),
            "RGB"[i % 3u], (double)img->rgb[i]);
    }
    for (k = 0; k < img->channel_count; ++k) {
        const float *data = img->channels[k].data;
        for (i = 0; i < n; ++i) {
            if (isfinite(data[i])) continue;
            return glint_error_set(
                err, GLINT_EINVALID,
                "%s: pixel (%d, %d) of channel %s is not finite (%g); nothing was written.",
                path, (int)(i % (size_t)img->width), (int)(i / (size_t)img->width),
                img->channels[k].name, (double)data[i]);
        }
    }
    return GLINT_OK;
}

/* The path is not empty, has the extension ext (lower case) and holds a finite
 * image. which names the kind of file in the message. */
static glint_status check_output(const char *path, const char *ext, const char *which,
                                 const struct glint_image *img, struct glint_error *err)
{
    char got[16];
    if (path == NULL || path[0] == '\0')
        return glint_error_set(err, GLINT_EUSAGE, "An output image path is empty.");
    glint_fileio_extension(path, got, sizeof got);
    if (strcmp(got, ext) != 0)
        return glint_error_set(err, GLINT_EUSAGE, "%s: %s must be a .%s file.", path, which,
                               ext);
    return check_image(path, img, err);
}

struct exr_job {
    const struct glint_image *img;
    const struct glint_image_attr *attrs;
    int attr_count;
};

static glint_status write_exr(FILE *out, const char *path, const void *ctx,
                              struct glint_error *err)
{
    const struct exr_job *job = ctx;
    return glint_exr_write(out, path, job->img, job->attrs, job->attr_count, err);
}

static glint_status write_png(FILE *out, const char *path, const void *ctx,
                              struct glint_error *err)
{
    return glint_png_write(out, path, ctx, err);
}

/* Rows of the display transform per strip: a strip's transformed floats (1920
 * pixels wide: 369 KB) stay in the cache until they are quantized, and an image
 * has enough strips to share among the threads. */
#define GLINT_DISPLAY_STRIP_ROWS 16

/* Transforms and quantizes rows [y0, y0 + rows) of img into codes through buf. */
static glint_status display_strip(const struct glint_display *d, const struct glint_image *img,
                                  int y0, int rows, float *buf, uint8_t *codes,
                                  struct glint_error *err)
{
    const size_t first = (size_t)y0 * (size_t)img->width * 3u;
    const size_t n = (size_t)rows * (size_t)img->width * 3u;
    size_t i;
    glint_status st = glint_image_display_apply(d, img->rgb + first, buf, img->width, rows, err);
    for (i = 0; st == GLINT_OK && i < n; ++i)
        codes[first + i] = (uint8_t)quantize((double)buf[i], GLINT_CODE_MAX8);
    return st;
}

/* Display-referred 8-bit sRGB codes of img (width*height*3 of them): the
 * OpenColorIO display transform, clamped and rounded, in strips of rows spread
 * over `threads` threads (0: every processor), each strip through a buffer of
 * its thread's. The same codes as one transform of a copy of the whole image:
 * the transform works pixel by pixel. */
static glint_status display_codes(const char *path, const struct glint_image *img, int threads,
                                  uint8_t *codes, struct glint_error *err)
{
    struct glint_display *d = NULL;
    const int strips = (img->height + GLINT_DISPLAY_STRIP_ROWS - 1) / GLINT_DISPLAY_STRIP_ROWS;
    glint_status st = glint_image_display_open(&d, err);
    int k;
    if (st != GLINT_OK) return st;
    if (threads <= 0) threads = omp_get_num_procs();
#pragma omp parallel num_threads(threads)
    {
        float *buf = malloc((size_t)GLINT_DISPLAY_STRIP_ROWS * (size_t)img->width * 3u *
                            sizeof *buf);
        struct glint_error mine;
        glint_status ok = buf != NULL ? GLINT_OK : GLINT_ENOMEM;
        glint_error_clear(&mine);
#pragma omp for schedule(dynamic, 1)
        for (k = 0; k < strips; k++) {
            int y0 = k * GLINT_DISPLAY_STRIP_ROWS;
            int rows = img->height - y0 < GLINT_DISPLAY_STRIP_ROWS ? img->height - y0
                                                                   : GLINT_DISPLAY_STRIP_ROWS;
            if (ok == GLINT_OK) ok = display_strip(d, img, y0, rows, buf, codes, &mine);
        }
        free(buf);
#pragma omp critical(glint_display_codes)
        if (ok != GLINT_OK && st == GLINT_OK) {
            st = ok;
            if (ok == GLINT_ENOMEM)
                glint_error_set(err, GLINT_ENOMEM, "%s: out of memory writing the PNG.", path);
            else
                *err = mine;
        }
    }
    glint_image_display_close(d, err);
    return st;
}

/* Writes the 8-bit sRGB codes of img as path. */
static glint_status write_png8(const char *path, const struct glint_image *img,
                               const uint8_t *codes, const struct glint_image_attr *attrs,
                               int attr_count, struct glint_error *err)
{
    const struct glint_png_spec spec = {.width = img->width, .height = img->height,
                                        .bit_depth = 8, .codes = codes, .srgb = 1,
                                        .attrs = attrs, .attr_count = attr_count};
    return glint_fileio_write_stream(path, write_png, &spec, err);
}

/* The extension of path as a kind: 1 .exr, 2 .png, 0 any other, after the checks
 * every output passes (GLINT_EUSAGE for an empty path or another extension,
 * GLINT_EINVALID for an empty or non-finite image). */
static glint_status output_kind(const char *path, const struct glint_image *img, int *kind,
                                struct glint_error *err)
{
    char ext[16];
    *kind = 0;
    if (path == NULL || path[0] == '\0')
        return glint_error_set(err, GLINT_EUSAGE, "An output image path is empty.");
    glint_fileio_extension(path, ext, sizeof ext);
    if (strcmp(ext, "exr") != 0 && strcmp(ext, "png") != 0)
        return glint_error_set(err, GLINT_EUSAGE,
                               "%s: unknown image format '%s%s'; glint writes .exr "
                               "(scene-linear float) and .png (sRGB display).",
                               path, ext[0] ? "." : "", ext);
    *kind = strcmp(ext, "exr") == 0 ? 1 : 2;
    return check_output(path, ext, "an image", img, err);
}

/* Writes a checked output of the given kind; a PNG from its codes. */
static glint_status write_kind(const char *path, int kind, const struct glint_image *img,
                               const uint8_t *codes, const struct glint_image_attr *attrs,
                               int attr_count, struct glint_error *err)
{
    const struct exr_job job = {img, attrs, attr_count};
    if (kind == 1) return glint_fileio_write_stream(path, write_exr, &job, err);
    return write_png8(path, img, codes, attrs, attr_count, err);
}

glint_status glint_image_write(const char *path, const struct glint_image *img,
                               const struct glint_image_attr *attrs, int attr_count,
                               struct glint_error *err)
{
    glint_status st;
    return glint_image_write_many(&path, 1, img, attrs, attr_count, 0, &st, err);
}

/* The codes of the PNGs among the outputs whose checks passed (NULL when there
 * are none), or the first failure to make them. */
static glint_status png_codes(const char *const *paths, int n, const struct glint_image *img,
                              const int *kind, const glint_status *status, int threads,
                              uint8_t **codes, struct glint_error *err)
{
    int k, first = -1;
    glint_status st;
    *codes = NULL;
    for (k = 0; k < n && first < 0; k++)
        if (kind[k] == 2 && status[k] == GLINT_OK) first = k;
    if (first < 0) return GLINT_OK;
    *codes = glint_bigbuf_malloc((size_t)img->width * (size_t)img->height * 3u);
    if (*codes == NULL)
        return glint_error_set(err, GLINT_ENOMEM, "%s: out of memory writing the PNG.",
                               paths[first]);
    st = display_codes(paths[first], img, threads, *codes, err);
    if (st != GLINT_OK) {
        free(*codes);
        *codes = NULL;
    }
    return st;
}

/* Nested teams for the files' own threads (an EXR's chunks) beside the other
 * files', restored after; not when called inside a parallel region, where the
 * caller's threads already share the processors. */
static int allow_nested(void)
{
    int saved = omp_get_max_active_levels();
    if (saved < 2 && !omp_in_parallel()) omp_set_max_active_levels(2);
    return saved;
}

glint_status glint_image_write_many(const char *const *paths, int n, const struct glint_image *img,
                                    const struct glint_image_attr *attrs, int attr_count,
                                    int threads, glint_status *status, struct glint_error *errs)
{
    int kind[GLINT_IMAGE_WRITE_MAX];
    uint8_t *codes = NULL;
    struct glint_error code_err;
    glint_status code_st;
    int k, team, saved;
    if (n > GLINT_IMAGE_WRITE_MAX)
        return glint_error_set(&errs[0], GLINT_EUSAGE, "At most %d output images at once.",
                               GLINT_IMAGE_WRITE_MAX);
    for (k = 0; k < n; k++) {
        glint_error_clear(&errs[k]);
        status[k] = output_kind(paths[k], img, &kind[k], &errs[k]);
    }
    /* the display codes first, on every thread: then the files take one thread each */
    glint_error_clear(&code_err);
    code_st = png_codes(paths, n, img, kind, status, threads, &codes, &code_err);
    team = threads > 0 ? threads : omp_get_num_procs();
    if (team > n) team = n;
    if (team < 1) team = 1;
    /* one file a thread; an EXR's chunk threads run beside the other files' */
    saved = allow_nested();
#pragma omp parallel for num_threads(team) schedule(dynamic, 1)
    for (k = 0; k < n; k++) {
        if (status[k] != GLINT_OK) continue;
        if (kind[k] == 2 && code_st != GLINT_OK) {
            status[k] = code_st;
            errs[k] = code_err;
            continue;
        }
        status[k] = write_kind(paths[k], kind[k], img, codes, attrs, attr_count, &errs[k]);
    }
    if (omp_get_max_active_levels() != saved) omp_set_max_active_levels(saved);
    free(codes);
    for (k = 0; k < n; k++)
        if (status[k] != GLINT_OK) return status[k];
    return GLINT_OK;
}

glint_status glint_image_write_linear16(const char *path, const struct glint_image *img,
                                        struct glint_error *err)
{
    size_t n, i;
    uint16_t *codes;
    struct glint_png_spec spec = {.bit_depth = 16, .srgb = 0};
    glint_status st = check_output(path, "png", "a linear 16-bit image", img, err);
    if (st != GLINT_OK) return st;
    /* No colour transform: code / 65535 is the linear value, as in POV-Ray's
     * `+FN16 File_Gamma=1.0` output. */
    n = (size_t)img->width * (size_t)img->height * 3u;
    codes = malloc(n * sizeof *codes);
    if (codes == NULL)
        return glint_error_set(err, GLINT_ENOMEM, "%s: out of memory writing the PNG.", path);
    for (i = 0; i < n; ++i) codes[i] = (uint16_t)quantize((double)img->rgb[i], GLINT_CODE_MAX16);
    spec.width = img->width;
    spec.height = img->height;
    spec.codes = codes;
    st = glint_fileio_write_stream(path, write_png, &spec, err);
    free(codes);
    return st;
}
