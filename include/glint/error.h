/* glint public API: status codes and error reports.
 * Library functions return a glint_status and, on failure, fill a caller-owned
 * struct glint_error with a complete sentence (file:line:col first for scene
 * files). Only main() turns a status into an exit code (glint_status_exit_code);
 * the numeric values 0-4 are the exit codes of DESIGN.md so the mapping cannot
 * drift, and GLINT_ENOMEM maps to 4. */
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
    GLINT_EIO = 4,      /* a file could not be read or written */
    GLINT_ENOMEM = 5,   /* out of memory: the one status for a failed allocation,
                           reported as an I/O-class failure (exit code 4) by
                           glint_status_exit_code, as DESIGN.md has no code of its own
                           for it */
    GLINT_EINTERRUPTED = 6 /* stopped by SIGINT or SIGTERM (util/interrupt.h): glint's
                              main() exits 128 + the signal, 130 or 143 */
} glint_status;

/* The process exit code of a status (DESIGN.md: 0 success, 1 comparison failed,
 * 2 usage, 3 invalid input, 4 I/O or resources; GLINT_EINTERRUPTED gives 130, the
 * code of SIGINT, and glint's main() the code of the signal actually received).
 * Only main() calls it. */
int glint_status_exit_code(glint_status status);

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
