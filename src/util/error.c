#include "util/error.h"

#include <stdarg.h>
#include <stdio.h>

void glint_error_clear(struct glint_error *err)
{
    if (err == NULL) return;
    err->status = GLINT_OK;
    err->message[0] = '\0';
}

glint_status glint_error_set(struct glint_error *err, glint_status status,
                             const char *fmt, ...)
{
    if (err != NULL) {
        va_list ap;
        va_start(ap, fmt);
        vsnprintf(err->message, sizeof err->message, fmt, ap);
        va_end(ap);
        err->status = status;
    }
    return status;
}

int glint_status_exit_code(glint_status status)
{
    /* 128 + SIGINT (2), as a shell reports a run stopped by Ctrl-C */
    if (status == GLINT_EINTERRUPTED) return 130;
    return status == GLINT_ENOMEM ? (int)GLINT_EIO : (int)status;
}
