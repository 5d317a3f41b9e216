/* glint PNG writer: RGB codes as a PNG file through libpng, with the chunks
 * OpenImageIO's writer gave glint's files. */
#ifndef GLINT_PNG_WRITE_H
#define GLINT_PNG_WRITE_H

#include <stdio.h>

#include "image/image_io.h"
#include "util/error.h"

/* What a PNG holds: width x height RGB codes, row after row, of 8 bits
 * (uint8_t) or 16 bits (uint16_t in the machine's byte order), and how they are
 * meant: display sRGB (sRGB, gAMA and cHRM chunks) or linear (gAMA 1). */
struct glint_png_spec {
    int width, height;
    int bit_depth; /* 8 or 16 */
    const void *codes;
    int srgb;      /* 1: display sRGB; 0: linear */
    const struct glint_image_attr *attrs; /* tEXt chunks after OpenImageIO's */
    int attr_count;
};

/* Writes spec to out. Errors (libpng's, a short write) are GLINT_EIO naming path
 * (what the user asked for; out may be its temporary). */
glint_status glint_png_write(FILE *out, const char *path, const struct glint_png_spec *spec,
                             struct glint_error *err);

#endif
