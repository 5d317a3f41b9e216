/* glint image I/O: writing EXR and PNG (image_write.c, through OpenEXRCore and
 * libpng, no OpenImageIO), reading any image (image_read.cpp, OpenImageIO), and
 * the OpenColorIO display transform of PNG output (display.cpp). The C++ parts
 * are shared libraries loaded on first use (image_loader.c). Callers own every
 * buffer they pass in. */
#ifndef GLINT_IMAGE_IO_H
#define GLINT_IMAGE_IO_H

#include "util/image.h"
#include "util/error.h"

#ifdef __cplusplus
extern "C" {
#endif

/* One string attribute for the output file's metadata ("glint:scene" = "..."). */
struct glint_image_attr {
    const char *name;
    const char *value;
};

/* Writes img to path; the format follows the extension:
 *   .exr  scene-linear 32-bit float R, G, B, then img's extra channels under their
 *         names (docs/aov.md), zip-compressed, with the attributes as string
 *         attributes (exr_write.h: the header OpenImageIO's writer made);
 *   .png  display-referred 8-bit sRGB through the OpenColorIO display transform
 *         (config: $OCIO, else the config shipped in ocio/ of the source tree),
 *         the beauty only, with the attributes as tEXt chunks (png_write.h);
 *   .png16 is not an extension: use glint_image_write_linear16 for linear PNG.
 * The file is written to a temporary name beside it and renamed, so a failure
 * (including a full disk or a short write, GLINT_EIO naming the path) leaves any
 * existing file untouched. Non-finite pixels are refused (GLINT_EINVALID). */
glint_status glint_image_write(const char *path, const struct glint_image *img,
                               const struct glint_image_attr *attrs, int attr_count,
                               struct glint_error *err);

/* The most paths one glint_image_write_many takes. */
#define GLINT_IMAGE_WRITE_MAX 16

/* Writes one image to n paths (at most GLINT_IMAGE_WRITE_MAX) (each as glint_image_write does), on up to `threads`
 * threads at once (0: every processor), one file a thread: an EXR's deflating and a PNG's display
 * transform and deflating then overlap instead of taking turns. status[k] and
 * errs[k] are the k-th file's; the return value is the first failure's status in
 * path order (GLINT_OK when every file was written). */
glint_status glint_image_write_many(const char *const *paths, int n, const struct glint_image *img,
                                    const struct glint_image_attr *attrs, int attr_count,
                                    int threads, glint_status *status, struct glint_error *errs);

/* Writes a linear 16-bit PNG (code = round(clamp(v) * 65535)), the format of the
 * POV-Ray references, atomically. */
glint_status glint_image_write_linear16(const char *path, const struct glint_image *img,
                                        struct glint_error *err);

/* Reads any image OpenImageIO reads into linear float RGB (no colour conversion:
 * integer codes are divided by their maximum; grey is expanded to RGB). The first
 * three channels are the beauty; later channels named by the scheme of docs/aov.md
 * ("weight.dropped") become img's extra channels, and alpha and other bare names
 * are dropped. Fills img, which the caller frees with glint_image_destroy. GLINT_EIO
 * with the path if the file is missing or not a readable image. */
glint_status glint_image_read(const char *path, struct glint_image *img,
                              struct glint_error *err);

/* Applies the OpenColorIO display transform used for .png output in place:
 * scene-linear (the config's scene_linear role) to the config's default display
 * and view (sRGB / Standard for the shipped config). rgb holds width*height RGB
 * triples; values are not clamped. The config is $OCIO if set, else
 * $GLINT_SOURCE_ROOT/ocio/config.ocio, else the source tree's ocio/config.ocio.
 * GLINT_EIO if the config cannot be loaded or used. */
glint_status glint_image_display_transform(float *rgb, int width, int height,
                                           struct glint_error *err);

/* The same transform prepared once and applied to any number of pixel runs, from
 * any number of threads at once (OpenColorIO's CPU processor is read-only while
 * it applies): open loads the config (GLINT_EIO as above; *out NULL then), apply
 * transforms width*height RGB triples of src into dst (src == dst in place;
 * src is not changed otherwise), close frees it (NULL is allowed). */
struct glint_display;
glint_status glint_image_display_open(struct glint_display **out, struct glint_error *err);
glint_status glint_image_display_apply(const struct glint_display *d, const float *src,
                                       float *dst, int width, int height,
                                       struct glint_error *err);
glint_status glint_image_display_close(struct glint_display *d, struct glint_error *err);

#ifdef __cplusplus
}
#endif

#endif
