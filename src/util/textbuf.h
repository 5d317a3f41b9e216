/* glint text buffer: a growable buffer for the HTML, CSV and scripts glint
 * writes (JSON goes through util/json.h). Each document is built in memory and written with
 * glint_fileio_write_atomic, so a reader never sees a half-written file.
 * glint_textbuf_free releases the memory; a failed allocation is remembered
 * (failed = 1) and later appends are ignored, so callers check once at the end. */
#ifndef GLINT_TEXTBUF_H
#define GLINT_TEXTBUF_H

#include <stddef.h>

#include "util/error.h"

struct glint_textbuf {
    char *data;  /* NUL-terminated */
    size_t len, cap;
    int failed;  /* an allocation failed; the content is incomplete */
};

void glint_textbuf_init(struct glint_textbuf *b);
void glint_textbuf_free(struct glint_textbuf *b);

void glint_textbuf_printf(struct glint_textbuf *b, const char *fmt, ...)
#if defined(__GNUC__)
    __attribute__((format(printf, 2, 3)))
#endif
    ;
void glint_textbuf_append(struct glint_textbuf *b, const char *s, size_t n);
void glint_textbuf_puts(struct glint_textbuf *b, const char *s);

/* s with & < > " ' escaped for HTML text and attribute values. */
void glint_textbuf_html(struct glint_textbuf *b, const char *s);
/* s as one CSV field (quoted when it holds a comma, quote or newline). */
void glint_textbuf_csv_field(struct glint_textbuf *b, const char *s);

/* Writes the buffer to path atomically; GLINT_EIO if the buffer is incomplete
 * (allocation failure) or the write fails. */
glint_status glint_textbuf_write(const struct glint_textbuf *b, const char *path,
                                 struct glint_error *err);

#endif
