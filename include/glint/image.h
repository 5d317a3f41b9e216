/* glint public API: the image, the plain pixel buffer the renderer fills and the
 * image bridges (src/image/) write, read and compare. A beauty image of linear scene-referred RGB
 * plus any number of named extra float channels (AOVs: "weight.dropped",
 * "stokes.S0", "effects.mask.refraction"; naming scheme in docs/aov.md).
 *
 * It lives in util/ because both the renderer (below image/ in the layering) and
 * the image bridges use it: a type in render/ made image/ depend on the renderer,
 * a type in image/ would make the renderer include upward (docs/architecture.md).
 *
 * Who frees: an image filled by glint_image_create, glint_render or
 * glint_image_read owns its buffers; glint_image_destroy frees the beauty and every
 * channel. An image built by hand must start zeroed (`struct glint_image img = {0};`)
 * so the writers see no channels. */
#ifndef GLINT_IMAGE_H
#define GLINT_IMAGE_H

#include "glint/error.h"

#ifdef __cplusplus
extern "C" {
#endif

/* Longest channel name, in bytes without the terminator: OpenEXR writes names of
 * up to 31 bytes in its original header format and switches to the long-name
 * format (unreadable by OpenEXR 1.x readers) past that. */
#define GLINT_IMAGE_CHANNEL_NAME_MAX 31

/* One extra per-pixel output: width * height floats, top row first. */
struct glint_image_channel {
    char name[GLINT_IMAGE_CHANNEL_NAME_MAX + 1];
    float *data;
};

struct glint_image {
    int width, height;
    float *rgb;          /* beauty: 3 floats (R, G, B) per pixel, top row first */
    int channel_count;   /* extra channels, in the order they were added */
    struct glint_image_channel *channels;
};

/* Allocates a width x height beauty image (zeroed) with no extra channels.
 * GLINT_EINVALID for an empty size or one whose byte count overflows size_t,
 * GLINT_ENOMEM when the buffer cannot be allocated. The pixel limit of scene
 * files (scene/limits.h) is policy, checked by the loader and the renderer. */
glint_status glint_image_create(struct glint_image *img, int width, int height,
                                struct glint_error *err);

/* Frees the beauty and every channel and leaves img empty. img may be NULL. */
void glint_image_destroy(struct glint_image *img);

/* GLINT_OK if name follows the naming scheme of docs/aov.md: two or more segments
 * joined by '.', each of ASCII letters, digits and '_' ("layer.channel"), at most
 * GLINT_IMAGE_CHANNEL_NAME_MAX bytes. A bare name (R, G, B, A, Z) is refused: those
 * are the beauty's and EXR readers' own. GLINT_EINVALID with the reason otherwise. */
glint_status glint_image_check_channel_name(const char *name, struct glint_error *err);

/* Adds a zeroed channel of width * height floats named name to an image that has
 * pixels, and sets *data (if not NULL) to its buffer, which the image owns.
 * GLINT_EINVALID for a bad name or one the image already has, GLINT_ENOMEM when
 * memory runs out (the image is then unchanged). */
glint_status glint_image_add_channel(struct glint_image *img, const char *name,
                                     float **data, struct glint_error *err);

/* The data of the channel called name, or NULL if the image has none. */
float *glint_image_find_channel(const struct glint_image *img, const char *name);

#ifdef __cplusplus
}
#endif

#endif
