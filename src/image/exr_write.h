/* glint EXR writer: a glint_image as an OpenEXR file through OpenEXR's C library
 * (OpenEXRCore), with the header OpenImageIO's writer gave glint's files. */
#ifndef GLINT_EXR_WRITE_H
#define GLINT_EXR_WRITE_H

#include <stdio.h>

#include "image/image_io.h"
#include "util/error.h"
#include "util/image.h"

/* Writes img to out as one scanline part, zip-compressed: 32-bit float R, G, B and
 * every extra channel under its name (docs/aov.md; OpenEXR keeps them sorted by
 * name), the attributes as string attributes, and capDate (the write time in
 * local time), which OpenImageIO's writer added. img is finite and not empty (the
 * caller checked). Errors are GLINT_EIO naming path (what the user asked for; out
 * may be its temporary). */
glint_status glint_exr_write(FILE *out, const char *path, const struct glint_image *img,
                             const struct glint_image_attr *attrs, int attr_count,
                             struct glint_error *err);

#endif
