/* glint processes (process.h). Between fork and execve the child only calls
 * async-signal-safe functions (dup2, chdir, execve, write, _exit): glint runs
 * OpenMP threads, and a forked child of a threaded process may do nothing else.
 * Everything that allocates (the environment, the executable's path, the output
 * files) is prepared in the parent. */
#define _GNU_SOURCE /* pipe2, O_CLOEXEC */
#include "util/process.h"

#include <errno.h>
#include <fcntl.h>
#include <poll.h>
#include <signal.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>
#include <sys/stat.h>
#include <sys/types.h>
#include <sys/wait.h>
#include <time.h>
#include <unistd.h>

#include "util/clock.h"
#include "util/interrupt.h"

extern char **environ;

/* How often a running child is checked (its deadline, a signal to glint): 10 ms
 * is invisible next to the programs glint runs (a suite, a plot, POV-Ray) and
 * costs nothing, and keeps an interrupted glint well inside its one second. */
#define PROCESS_POLL_MS 10

/* After SIGTERM, how long an interrupted glint waits for its child's group
 * before SIGKILL: POV-Ray and gnuplot exit at once on SIGTERM; 0.3 s leaves the
 * rest of glint's one second for its own cleanup. */
#define PROCESS_STOP_GRACE_SECONDS 0.3

/* Reads of the capture pipe after the child ended: 64 of 4 KiB is the capture's
 * default size, and a bound if something the child left behind keeps writing. */
#define PROCESS_DRAIN_READS 64

void glint_process_options_init(struct glint_process_options *opt, const char *const *argv)
{
    memset(opt, 0, sizeof *opt);
    opt->argv = argv;
}

void glint_process_result_free(struct glint_process_result *res)
{
    if (res == NULL) return;
    free(res->output);
    res->output = NULL;
    res->output_len = 0;
}

/* The executable's path: argv[0] itself when it has a '/', else the first
 * executable file of that name in PATH. malloc'd; NULL (errno set) if none. */
static char *find_executable(const char *name)
{
    const char *path = getenv("PATH"), *p;
    if (strchr(name, '/') != NULL) {
        char *copy = strdup(name);
        if (copy != NULL && access(copy, X_OK) != 0) {
            free(copy);
            return NULL;
        }
        return copy;
    }
    if (path == NULL || path[0] == '\0') path = "/usr/local/bin:/usr/bin:/bin";
    for (p = path; *p;) {
        size_t len = strcspn(p, ":");
        char *full = malloc(len + strlen(name) + 2);
        struct stat sb;
        if (full == NULL) return NULL;
        sprintf(full, "%.*s/%s", (int)(len ? len : 1), len ? p : ".", name);
        if (stat(full, &sb) == 0 && S_ISREG(sb.st_mode) && access(full, X_OK) == 0)
            return full;
        free(full);
        p += len;
        if (*p == ':') p++;
    }
    errno = ENOENT;
    return NULL;
}

/* The caller's environment with opt->env's entries set (replacing same names). */
static char **child_environment(const char *const *extra)
{
    size_t n = 0, m = 0, k, j, out = 0;
    char **envp;
    while (environ[n]) n++;
    while (extra && extra[m]) m++;
    envp = malloc((n + m + 1) * sizeof *envp);
    if (envp == NULL) return NULL;
    for (k = 0; k < n; k++) {
        int replaced = 0;
        for (j = 0; j < m && !replaced; j++) {
            size_t nl = strcspn(extra[j], "=");
            replaced = strncmp(environ[k], extra[j], nl) == 0 && environ[k][nl] == '=';
        }
        if (!replaced) envp[out++] = environ[k];
    }
    for (j = 0; j < m; j++) envp[out++] = (char *)extra[j];
    envp[out] = NULL;
    return envp;
}

/* Opens an output of the child (O_CLOEXEC: only the dup2'ed copy survives exec). */
static int open_output(const char *path)
{
    return open(path ? path : "/dev/null", O_WRONLY | O_CREAT | O_TRUNC | O_CLOEXEC, 0644);
}

/* Appends n bytes to the capture, keeping at most max. */
static void keep(struct glint_process_result *res, size_t *cap, size_t max, const char *buf,
                 size_t n)
{
    size_t room = max > res->output_len ? max - res->output_len : 0, take = n < room ? n : room;
    res->output_dropped += n - take;
    if (take == 0) return;
    if (res->output_len + take + 1 > *cap) {
        size_t ncap = *cap ? *cap : 8192;
        char *bigger;
        while (ncap < res->output_len + take + 1) ncap *= 2;
        bigger = realloc(res->output, ncap);
        if (bigger == NULL) {
            res->output_dropped += take;
            return;
        }
        res->output = bigger;
        *cap = ncap;
    }
    memcpy(res->output + res->output_len, buf, take);
    res->output_len += take;
    res->output[res->output_len] = '\0';
}

/* Sends sig to the child's process group (the child leads it: see child()), so
 * a program it started itself (a shell script's children) gets it too. */
static void signal_group(pid_t pid, int sig)
{
    if (kill(-pid, sig) != 0) kill(pid, sig);
}

/* Reads what the capture pipe has (fd >= 0), waiting at most ms. Returns the fd,
 * or -1 once the child closed its end. */
static int read_capture(int fd, int ms, size_t *cap, size_t max, struct glint_process_result *res)
{
    struct pollfd pfd = {fd, POLLIN, 0};
    char buf[4096];
    int rc = poll(&pfd, 1, ms);
    ssize_t n;
    if (rc <= 0) return fd; /* nothing yet, or a signal (checked by the caller) */
    n = read(fd, buf, sizeof buf);
    if (n < 0) return errno == EINTR || errno == EAGAIN ? fd : -1;
    if (n == 0) return -1;
    keep(res, cap, max, buf, (size_t)n);
    return fd;
}

/* What the wait does to the child now: at the deadline it is killed (timeout);
 * when glint itself is interrupted its group gets SIGTERM, and SIGKILL after
 * PROCESS_STOP_GRACE_SECONDS if it is still there. */
static void police_child(pid_t pid, double deadline, double *kill_at,
                         struct glint_process_result *res)
{
    double now = glint_clock_now();
    if (!res->interrupted && glint_interrupt_signal() != 0) {
        signal_group(pid, SIGTERM);
        res->interrupted = 1;
        *kill_at = now + PROCESS_STOP_GRACE_SECONDS;
    } else if (res->interrupted && *kill_at > 0.0 && now >= *kill_at) {
        signal_group(pid, SIGKILL);
        *kill_at = 0.0;
    }
    if (deadline > 0.0 && now >= deadline && !res->timed_out && !res->interrupted) {
        signal_group(pid, SIGKILL);
        res->timed_out = 1;
    }
}

/* Reads the capture pipe (fd >= 0) and reaps the child, checking every
 * PROCESS_POLL_MS for the deadline (deadline <= 0: none) and for a signal to
 * glint. Returns the wait status. */
static int wait_child(pid_t pid, int fd, double deadline, size_t max,
                      struct glint_process_result *res)
{
    size_t cap = 0;
    int status = 0;
    double kill_at = 0.0;
    for (;;) {
        pid_t w;
        police_child(pid, deadline, &kill_at, res);
        if (fd >= 0) fd = read_capture(fd, PROCESS_POLL_MS, &cap, max, res);
        w = waitpid(pid, &status, WNOHANG);
        if (w == pid || (w < 0 && errno != EINTR)) {
            /* what the child wrote before it ended: only what is there now (its
             * own children may hold the pipe open, and write on) */
            int reads = 0;
            while (fd >= 0 && reads++ < PROCESS_DRAIN_READS) {
                struct pollfd pfd = {fd, POLLIN, 0};
                if (poll(&pfd, 1, 0) <= 0) break;
                fd = read_capture(fd, 0, &cap, max, res);
            }
            return status;
        }
        if (fd < 0) {
            struct timespec ts = {0, PROCESS_POLL_MS * 1000000L};
            nanosleep(&ts, NULL);
        }
    }
}

/* The child: outputs in place, then exec; on failure its errno goes to report. */
static void child(int out, int errfd, int report, const char *cwd, const char *exe,
                  char *const *argv, char *const *envp)
{
    int in = open("/dev/null", O_RDONLY), e;
    /* a process group of its own, so glint can stop it with everything it started */
    setpgid(0, 0);
    if (in >= 0) dup2(in, STDIN_FILENO);
    dup2(out, STDOUT_FILENO);
    dup2(errfd, STDERR_FILENO);
    if (cwd == NULL || chdir(cwd) == 0) execve(exe, argv, envp);
    e = errno;
    if (write(report, &e, sizeof e) < 0) _exit(126);
    _exit(127);
}

/* The executable's absolute or PATH-found path into *exe (malloc'd). */
static glint_status resolve(const struct glint_process_options *opt,
                            struct glint_process_result *res, char **exe,
                            struct glint_error *err)
{
    if ((*exe = find_executable(opt->argv[0])) == NULL) {
        res->start_errno = errno ? errno : ENOENT;
        return glint_error_set(err, GLINT_EIO, "Cannot run '%s': %s.", opt->argv[0],
                               res->start_errno == ENOENT ? "it is not installed or not on PATH"
                                                          : strerror(res->start_errno));
    }
    if (opt->cwd != NULL && (*exe)[0] != '/') {
        /* the child changes directory first: a relative path would no longer resolve */
        char *abs = realpath(*exe, NULL);
        free(*exe);
        if ((*exe = abs) == NULL) {
            res->start_errno = errno;
            return glint_error_set(err, GLINT_EIO, "Cannot run '%s': %s.", opt->argv[0],
                                   strerror(errno));
        }
    }
    return GLINT_OK;
}

static void set_status(struct glint_process_result *res, int status)
{
    res->exit_code = WIFEXITED(status) ? WEXITSTATUS(status) : -1;
    res->signal = WIFSIGNALED(status) ? WTERMSIG(status) : 0;
}

static glint_status run(const struct glint_process_options *opt,
                        struct glint_process_result *res, struct glint_error *err)
{
    int out = -1, errfd = -1, cap[2] = {-1, -1}, report[2] = {-1, -1}, e = 0;
    char *exe = NULL, **envp = NULL;
    glint_status st = GLINT_OK;
    double t0;
    pid_t pid;
    ssize_t got;

    memset(res, 0, sizeof *res);
    res->exit_code = -1;
    /* prepare everything the child needs */
    if ((st = resolve(opt, res, &exe, err)) != GLINT_OK) return st;
    if ((envp = child_environment(opt->env)) == NULL) {
        free(exe);
        return glint_error_set(err, GLINT_ENOMEM, "Out of memory starting '%s'.", opt->argv[0]);
    }
    out = open_output(opt->stdout_path);
    if (opt->capture_stderr) {
        if (pipe2(cap, O_CLOEXEC) == 0) errfd = cap[1];
    } else {
        errfd = open_output(opt->stderr_path);
    }
    if (out < 0 || errfd < 0 || pipe2(report, O_CLOEXEC) != 0) {
        st = glint_error_set(err, GLINT_EIO, "Cannot start '%s': %s (%s).", opt->argv[0],
                             "its output files cannot be opened", strerror(errno));
        goto done;
    }

    fflush(NULL); /* the child must not write out the parent's buffered output */
    t0 = glint_clock_now();
    pid = fork();
    if (pid < 0) {
        st = glint_error_set(err, GLINT_EIO, "Cannot start '%s': fork failed (%s).",
                             opt->argv[0], strerror(errno));
        goto done;
    }
    if (pid == 0) child(out, errfd, report[1], opt->cwd, exe, (char *const *)opt->argv, envp);

    /* the parent: the child's ends closed, so end of file means it is done; the
     * group is set here too, so a signal right after fork finds it */
    setpgid(pid, pid);
    close(report[1]);
    report[1] = -1;
    if (opt->capture_stderr) {
        close(cap[1]);
        cap[1] = errfd = -1;
    }
    set_status(res, wait_child(pid, opt->capture_stderr ? cap[0] : -1,
                               opt->timeout_seconds > 0.0 ? t0 + opt->timeout_seconds : 0.0,
                               opt->capture_max ? opt->capture_max : GLINT_PROCESS_CAPTURE_DEFAULT,
                               res));
    res->seconds = glint_clock_now() - t0;
    while ((got = read(report[0], &e, sizeof e)) < 0 && errno == EINTR) {
    }
    if (got == (ssize_t)sizeof e) {
        res->start_errno = e;
        st = glint_error_set(err, GLINT_EIO, "Cannot run '%s': %s.", exe, strerror(e));
    } else if (res->interrupted) {
        char what[256];
        snprintf(what, sizeof what, "'%s' was", opt->argv[0]);
        st = glint_interrupt_check(what, err);
    }
done:
    if (out >= 0) close(out);
    if (errfd >= 0) close(errfd);
    if (cap[0] >= 0) close(cap[0]);
    if (report[0] >= 0) close(report[0]);
    if (report[1] >= 0) close(report[1]);
    free(envp);
    free(exe);
    return st;
}

glint_status glint_process_run(const struct glint_process_options *opt,
                               struct glint_process_result *res, struct glint_error *err)
{
    glint_status st = run(opt, res, err);
    if (st != GLINT_OK && res->start_errno == ENOENT && opt->not_found != NULL)
        st = glint_error_set(err, GLINT_EIO, "%s", opt->not_found);
    return st;
}
