/* glint: status codes and error reports.
 * Library functions return a glint_status and, on failure, fill a caller-owned
 * struct glint_error with a complete sentence (file:line:col first for scene
 * files). Only main() turns a status into an exit code; the numeric values ARE
 * the exit codes of DESIGN.md so the mapping cannot drift. */
#ifndef GLINT_ERROR_H
#define GLINT_ERROR_H

#include <stddef.h>

#ifdef __cplusplus
extern "C" {
#endif

typedef enum glint_status {
    GLINT_OK = 0,
    GLINT_ECOMPARE = 1, /* an image comparison failed its thresholds */
    GLINT_EUSAGE = 2,   /* bad command line */
    GLINT_EINVALID = 3, /* invalid input: scene file, values, sizes */
    GLINT_EIO = 4       /* a file could not be read or written */
} glint_status;

#define GLINT_ERROR_MESSAGE_MAX 2048

struct glint_error {
    glint_status status;
    char message[GLINT_ERROR_MESSAGE_MAX];
};

/* Clears err (status GLINT_OK, empty message). err may be NULL. */
void glint_error_clear(struct glint_error *err);

/* Formats the message into err (if not NULL) and returns status, so callers can
 * write `return glint_error_set(err, GLINT_EIO, "...", ...);`. */
glint_status glint_error_set(struct glint_error *err, glint_status status,
                             const char *fmt, ...)
#if defined(__GNUC__)
    __attribute__((format(printf, 3, 4)))
#endif
    ;

#ifdef __cplusplus
}
#endif

#endif
