/* glint PNG writer through libpng: writing a PNG loads libpng (and the
 * OpenColorIO bridge for the display codes), never OpenImageIO.
 *
 * The chunks are the ones OpenImageIO's writer made for glint (checked with
 * pngcheck): IHDR (8-bit or 16-bit RGB, not interlaced); for display sRGB the
 * sRGB chunk (absolute colorimetric) with its gAMA 1/2.2 and cHRM, for linear
 * codes gAMA 1; oFFs 0 0; tEXt "oiio:ColorSpace" ("sRGB" or "Linear", which
 * OpenImageIO's reader reports), then one tEXt per attribute; IDAT deflated at
 * zlib level 6 with the default strategy, as OpenImageIO asked of libpng, with
 * unfiltered rows in 8-bit files (PNG_FILTERS_8BIT). */
#include "image/png_write.h"

#include <errno.h>
#include <stdint.h>
#include <stdlib.h>
#include <string.h>

#include <png.h>
#include <zlib.h>

/* zlib's level for the PNG's deflate: 3, the last of deflate's fast levels, as for the
 * EXR's zip chunks (exr_write.c). The course render at 1920 x 1440, its rows as libpng
 * gives them to zlib (8.3 MB, unfiltered): level 6, OpenImageIO's default, deflates
 * them in 684 M instructions (callgrind) to 248 KB; level 3 in 224 M to 299 KB (+20 %);
 * level 1 is faster by another third of that and 35 % larger than 6. The PNG is written
 * beside the EXR after the trace, a serial part of every render (bench/README.md). */
#define PNG_ZLIB_LEVEL 3
/* The row filters of 8-bit display PNGs: none. Measured on six scenes' renders
 * (1280 x 960 and 1920 x 1440, level 6): libpng's adaptive choice among all five
 * filters took 1.5 to 2.2 times as long to deflate as no filter, for files from
 * 17 % smaller to 24 % larger than unfiltered ones (rendered images hold flat
 * backgrounds and hard edges, where the filters' residues compress no better).
 * A 16-bit linear PNG keeps libpng's adaptive choice. */
#define PNG_FILTERS_8BIT PNG_FILTER_NONE
/* Room for libpng's message about the first failure. */
#define PNG_MESSAGE_MAX 256

/* Where libpng's bytes go, and what went wrong first. */
struct png_sink {
    FILE *out;
    int write_errno;               /* errno of the first failed write, 0 if none */
    char message[PNG_MESSAGE_MAX]; /* libpng's error message, "" if none */
};

/* libpng's errors end in a longjmp back to glint_png_write; the message is kept. */
static void on_png_error(png_structp png, png_const_charp msg)
{
    struct png_sink *sink = png_get_error_ptr(png);
    if (sink != NULL && sink->message[0] == '\0')
        snprintf(sink->message, sizeof sink->message, "%s", msg ? msg : "libpng error");
    png_longjmp(png, 1);
}

/* Warnings (a chunk libpng would rather not write) do not make the file wrong. */
static void on_png_warning(png_structp png, png_const_charp msg)
{
    (void)png;
    (void)msg;
}

static void sink_write(png_structp png, png_bytep data, size_t length)
{
    struct png_sink *sink = png_get_io_ptr(png);
    errno = 0;
    if (fwrite(data, 1, length, sink->out) != length) {
        if (sink->write_errno == 0) sink->write_errno = errno ? errno : EIO;
        png_error(png, "short write");
    }
}

/* The caller flushes and closes the stream, checking both. */
static void sink_flush(png_structp png)
{
    (void)png;
}

/* The tEXt chunks: OpenImageIO's colour space, then the caller's attributes.
 * NULL if out of memory; *count is how many. */
static png_text *make_text(const struct glint_png_spec *spec, int *count)
{
    png_text *text = calloc((size_t)(spec->attr_count > 0 ? spec->attr_count : 0) + 1u,
                            sizeof *text);
    int k, n = 0;
    if (text == NULL) return NULL;
    text[n].compression = PNG_TEXT_COMPRESSION_NONE;
    text[n].key = (png_charp) "oiio:ColorSpace";
    text[n++].text = (png_charp)(spec->srgb ? "sRGB" : "Linear");
    for (k = 0; spec->attrs != NULL && k < spec->attr_count; k++) {
        if (spec->attrs[k].name == NULL || spec->attrs[k].value == NULL) continue;
        text[n].compression = PNG_TEXT_COMPRESSION_NONE;
        text[n].key = (png_charp)spec->attrs[k].name; /* libpng copies, never writes */
        text[n++].text = (png_charp)spec->attrs[k].value;
    }
    *count = n;
    return text;
}

/* The header chunks, then the rows; libpng's errors longjmp out of here. */
static void write_png(png_structp png, png_infop info, const struct glint_png_spec *spec,
                      png_text *text, int text_count)
{
    const size_t row_bytes = (size_t)spec->width * 3u * (size_t)(spec->bit_depth / 8);
    const uint16_t probe = 1;
    int y;
    png_set_compression_level(png, PNG_ZLIB_LEVEL);
    png_set_compression_strategy(png, Z_DEFAULT_STRATEGY);
    if (spec->bit_depth == 8) png_set_filter(png, PNG_FILTER_TYPE_BASE, PNG_FILTERS_8BIT);
    png_set_IHDR(png, info, (png_uint_32)spec->width, (png_uint_32)spec->height,
                 spec->bit_depth, PNG_COLOR_TYPE_RGB, PNG_INTERLACE_NONE,
                 PNG_COMPRESSION_TYPE_DEFAULT, PNG_FILTER_TYPE_DEFAULT);
    if (spec->srgb)
        png_set_sRGB_gAMA_and_cHRM(png, info, PNG_sRGB_INTENT_ABSOLUTE);
    else
        png_set_gAMA(png, info, 1.0);
    png_set_oFFs(png, info, 0, 0, PNG_OFFSET_PIXEL);
    png_set_text(png, info, text, text_count);
    png_write_info(png, info);
    /* PNG stores 16-bit samples big-endian */
    if (spec->bit_depth == 16 && *(const uint8_t *)&probe == 1) png_set_swap(png);
    for (y = 0; y < spec->height; y++)
        png_write_row(png, (png_const_bytep)spec->codes + (size_t)y * row_bytes);
    png_write_end(png, info);
}

/* Runs write_png under libpng's error jump: 0 when the file was written, -1 when
 * libpng gave up (the sink says why). Nothing here changes after setjmp. */
static int write_guarded(png_structp png, png_infop info, struct png_sink *sink,
                         const struct glint_png_spec *spec, png_text *text, int text_count)
{
    if (setjmp(png_jmpbuf(png))) return -1;
    png_set_write_fn(png, sink, sink_write, sink_flush);
    write_png(png, info, spec, text, text_count);
    return 0;
}

glint_status glint_png_write(FILE *out, const char *path, const struct glint_png_spec *spec,
                             struct glint_error *err)
{
    struct png_sink sink = {.out = out};
    png_structp png;
    png_infop info = NULL;
    png_text *text;
    int text_count = 0, failed;
    if (spec->bit_depth != 8 && spec->bit_depth != 16)
        return glint_error_set(err, GLINT_EINVALID, "%s: a PNG holds 8 or 16 bits, not %d.",
                               path, spec->bit_depth);
    text = make_text(spec, &text_count);
    png = text ? png_create_write_struct(PNG_LIBPNG_VER_STRING, &sink, on_png_error,
                                         on_png_warning)
               : NULL;
    if (png != NULL) info = png_create_info_struct(png);
    if (info == NULL) {
        png_destroy_write_struct(&png, NULL);
        free(text);
        return glint_error_set(err, GLINT_ENOMEM, "%s: out of memory writing the PNG.", path);
    }
    failed = write_guarded(png, info, &sink, spec, text, text_count);
    png_destroy_write_struct(&png, &info);
    free(text);
    if (!failed) return GLINT_OK;
    if (sink.write_errno != 0)
        return glint_error_set(err, GLINT_EIO, "%s: writing failed (%s).", path,
                               strerror(sink.write_errno));
    return glint_error_set(err, GLINT_EIO, "%s: libpng cannot write the file (%s).", path,
                           sink.message);
}
