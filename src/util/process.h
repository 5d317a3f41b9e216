/* glint processes: the one way glint runs another program (POV-Ray, gnuplot, the
 * validation suites). fork + execve with an explicit argv, never a shell, so no
 * path is ever interpreted; the executable is looked up in PATH by the parent, so
 * "not installed" is told apart from "failed". Standard input is /dev/null;
 * standard output and error go to files, to /dev/null, or (stderr) into memory.
 * The child leads a process group of its own: an optional timeout kills that
 * group (SIGKILL) when the child is still running then, and a SIGINT or SIGTERM
 * to glint (util/interrupt.h) stops it (SIGTERM, then SIGKILL). */
#ifndef GLINT_PROCESS_H
#define GLINT_PROCESS_H

#include <stddef.h>

#include "util/error.h"

/* Captured stderr kept when glint_process_options.capture_max is 0: POV-Ray's
 * banner, options and statistics are about 6 kB, so 256 KiB keeps every useful
 * byte; the rest is read (so the child never blocks) and counted as dropped. */
#define GLINT_PROCESS_CAPTURE_DEFAULT ((size_t)256 * 1024)

struct glint_process_options {
    const char *const *argv; /* NULL-terminated; argv[0] a path or a name in PATH */
    const char *cwd;         /* the child's working directory; NULL: the caller's */
    const char *stdout_path; /* created/truncated; NULL: /dev/null */
    const char *stderr_path; /* created/truncated; NULL: /dev/null (or captured) */
    int capture_stderr;      /* 1: stderr is read into the result's output */
    size_t capture_max;      /* bytes of it kept; 0: GLINT_PROCESS_CAPTURE_DEFAULT */
    const char *const *env;  /* NULL-terminated "NAME=VALUE" set in the child; or NULL */
    double timeout_seconds;  /* > 0: killed after this long; 0: no limit */
    /* the whole message of the error when the program is not found (start_errno
     * ENOENT), in the caller's words ("is POV-Ray installed?"); NULL: "Cannot
     * run 'NAME': it is not installed or not on PATH." */
    const char *not_found;
};

struct glint_process_result {
    int exit_code;     /* the exit status; -1 when a signal ended it */
    int signal;        /* the signal that ended it, 0 when it exited */
    int timed_out;     /* 1: killed by the timeout */
    int interrupted;   /* 1: stopped because glint received SIGINT/SIGTERM */
    int start_errno;   /* why it could not start (ENOENT: not found), 0 if it did */
    double seconds;    /* wall time from start to exit */
    char *output;      /* captured stderr, NUL-terminated (malloc'd), or NULL */
    size_t output_len;
    size_t output_dropped; /* captured bytes beyond capture_max, not kept */
};

void glint_process_options_init(struct glint_process_options *opt, const char *const *argv);

/* Runs the program to its end (or the timeout). GLINT_OK when it ran, whatever
 * its exit status (see res); GLINT_EIO when it could not be started (res->start_errno
 * says why; ENOENT: not installed or not on PATH, and err says opt->not_found
 * when set) or an output file cannot be
 * opened; GLINT_ENOMEM; GLINT_EINTERRUPTED when glint received a signal while it
 * ran (the child is stopped and reaped). res is always filled; free it with glint_process_result_free. */
glint_status glint_process_run(const struct glint_process_options *opt,
                               struct glint_process_result *res, struct glint_error *err);

void glint_process_result_free(struct glint_process_result *res);

#endif
