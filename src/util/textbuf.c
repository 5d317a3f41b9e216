#include "util/textbuf.h"

#include <stdarg.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

#include "util/fileio.h"

/* First allocation; the buffer doubles from there, so appends are amortised O(1). */
#define TEXTBUF_INITIAL_CAPACITY 4096

void glint_textbuf_init(struct glint_textbuf *b)
{
    b->data = NULL;
    b->len = b->cap = 0;
    b->failed = 0;
}

void glint_textbuf_free(struct glint_textbuf *b)
{
    free(b->data);
    glint_textbuf_init(b);
}

/* Makes room for n more bytes plus the terminating NUL. */
static int reserve(struct glint_textbuf *b, size_t n)
{
    size_t need, cap;
    char *p;
    if (b->failed) return -1;
    need = b->len + n + 1;
    if (need <= b->cap) return 0;
    cap = b->cap ? b->cap : TEXTBUF_INITIAL_CAPACITY;
    while (cap < need) cap *= 2;
    p = realloc(b->data, cap);
    if (p == NULL) {
        b->failed = 1;
        return -1;
    }
    b->data = p;
    b->cap = cap;
    return 0;
}

void glint_textbuf_append(struct glint_textbuf *b, const char *s, size_t n)
{
    if (reserve(b, n) != 0) return;
    memcpy(b->data + b->len, s, n);
    b->len += n;
    b->data[b->len] = '\0';
}

void glint_textbuf_puts(struct glint_textbuf *b, const char *s)
{
    glint_textbuf_append(b, s, strlen(s));
}

void glint_textbuf_printf(struct glint_textbuf *b, const char *fmt, ...)
{
    va_list ap;
    int n;
    va_start(ap, fmt);
    n = vsnprintf(NULL, 0, fmt, ap);
    va_end(ap);
    if (n < 0) {
        b->failed = 1;
        return;
    }
    if (reserve(b, (size_t)n) != 0) return;
    va_start(ap, fmt);
    vsnprintf(b->data + b->len, (size_t)n + 1, fmt, ap);
    va_end(ap);
    b->len += (size_t)n;
}

void glint_textbuf_html(struct glint_textbuf *b, const char *s)
{
    const char *run = s;
    for (; *s; s++) {
        const char *rep = NULL;
        switch (*s) {
        case '&': rep = "&amp;"; break;
        case '<': rep = "&lt;"; break;
        case '>': rep = "&gt;"; break;
        case '"': rep = "&quot;"; break;
        case '\'': rep = "&#39;"; break;
        default: break;
        }
        if (rep != NULL) {
            glint_textbuf_append(b, run, (size_t)(s - run));
            glint_textbuf_puts(b, rep);
            run = s + 1;
        }
    }
    glint_textbuf_append(b, run, (size_t)(s - run));
}

void glint_textbuf_csv_field(struct glint_textbuf *b, const char *s)
{
    const char *p;
    if (strpbrk(s, ",\"\n\r") == NULL) {
        glint_textbuf_puts(b, s);
        return;
    }
    glint_textbuf_puts(b, "\"");
    for (p = s; *p; p++) {
        if (*p == '"') glint_textbuf_puts(b, "\"");
        glint_textbuf_append(b, p, 1);
    }
    glint_textbuf_puts(b, "\"");
}

glint_status glint_textbuf_write(const struct glint_textbuf *b, const char *path,
                                 struct glint_error *err)
{
    if (b->failed)
        return glint_error_set(err, GLINT_ENOMEM, "%s: out of memory while building the file.",
                               path);
    return glint_fileio_write_atomic(path, b->data ? b->data : "", b->len, err);
}
