/* A full disk without mount rights: an LD_PRELOAD library that makes writes to
 * chosen files fail with ENOSPC, as a file system that has run out of space
 * does. Used by tests/faults/faults_enospc.sh.
 *
 *   GLINT_ENOSPC_MATCH  fnmatch(3) pattern of the paths it affects (a star
 *                       crosses '/'), e.g. a directory followed by a star
 *   GLINT_ENOSPC_AFTER  bytes the affected files may take in all; the write that
 *                       would go past it writes what fits, the next one fails
 *   GLINT_ENOSPC_CLOSE  "1": writes succeed, and close() of an affected file
 *                       fails with ENOSPC (space reserved late, as on NFS)
 *
 * It covers every way glint and its libraries write a file: open/openat/creat
 * (then write, pwrite, writev on that descriptor) and fopen (the stream is
 * rebuilt with fopencookie on such a descriptor, so fwrite, fputs, fprintf,
 * fflush and fclose inside glibc go through the counting write as well: glibc's
 * stdio calls its internal write, which an interposed write() never sees).
 * Reads and unaffected paths go to the real functions. */
#define _GNU_SOURCE
#include <dlfcn.h>
#include <errno.h>
#include <fcntl.h>
#include <fnmatch.h>
#include <pthread.h>
#include <stdarg.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>
#include <sys/types.h>
#include <sys/uio.h>
#include <unistd.h>

/* Descriptors the shim follows: more than glint ever has open at once. */
#define SHIM_FDS 1024

static char tracked[SHIM_FDS];
static long long used; /* bytes written to affected files so far */
static pthread_mutex_t lock = PTHREAD_MUTEX_INITIALIZER;

static int (*real_openat)(int, const char *, int, ...);
static ssize_t (*real_write)(int, const void *, size_t);
static ssize_t (*real_pwrite)(int, const void *, size_t, off_t);
static int (*real_close)(int);
static FILE *(*real_fopen)(const char *, const char *);

static void resolve(void)
{
    if (real_openat) return;
    real_openat = (int (*)(int, const char *, int, ...))dlsym(RTLD_NEXT, "openat");
    real_write = (ssize_t(*)(int, const void *, size_t))dlsym(RTLD_NEXT, "write");
    real_pwrite = (ssize_t(*)(int, const void *, size_t, off_t))dlsym(RTLD_NEXT, "pwrite");
    real_close = (int (*)(int))dlsym(RTLD_NEXT, "close");
    real_fopen = (FILE * (*)(const char *, const char *)) dlsym(RTLD_NEXT, "fopen");
}

static int affected(const char *path, int flags)
{
    const char *pattern = getenv("GLINT_ENOSPC_MATCH");
    if (pattern == NULL || path == NULL || (flags & O_ACCMODE) == O_RDONLY) return 0;
    return fnmatch(pattern, path, 0) == 0;
}

static long long budget(void)
{
    const char *v = getenv("GLINT_ENOSPC_AFTER");
    return v ? atoll(v) : 0;
}

static void track(int fd, const char *path, int flags)
{
    if (fd >= 0 && fd < SHIM_FDS) tracked[fd] = (char)affected(path, flags);
}

/* How many of n bytes may be written to fd now (-1: none, errno ENOSPC). */
static ssize_t allowance(int fd, size_t n)
{
    long long room;
    if (fd < 0 || fd >= SHIM_FDS || !tracked[fd]) return (ssize_t)n;
    if (getenv("GLINT_ENOSPC_CLOSE") && strcmp(getenv("GLINT_ENOSPC_CLOSE"), "1") == 0)
        return (ssize_t)n;
    pthread_mutex_lock(&lock);
    room = budget() - used;
    if (room <= 0) {
        pthread_mutex_unlock(&lock);
        errno = ENOSPC;
        return -1;
    }
    if ((long long)n > room) n = (size_t)room;
    used += (long long)n;
    pthread_mutex_unlock(&lock);
    return (ssize_t)n;
}

/* The mode argument of an open that creates (O_CREAT, O_TMPFILE), else 0. */
#define SHIM_MODE_ARG(flags, mode)                                                         \
    do {                                                                                   \
        va_list ap;                                                                        \
        va_start(ap, flags);                                                               \
        mode = (flags & (O_CREAT | O_TMPFILE)) ? va_arg(ap, mode_t) : 0;                   \
        va_end(ap);                                                                        \
    } while (0)

int openat(int dirfd, const char *path, int flags, ...)
{
    mode_t mode;
    int fd;
    SHIM_MODE_ARG(flags, mode);
    resolve();
    fd = real_openat(dirfd, path, flags, mode);
    track(fd, path, flags);
    return fd;
}

int open(const char *path, int flags, ...)
{
    mode_t mode;
    SHIM_MODE_ARG(flags, mode);
    return openat(AT_FDCWD, path, flags, mode);
}

int open64(const char *path, int flags, ...) __attribute__((alias("open")));

int openat64(int dirfd, const char *path, int flags, ...) __attribute__((alias("openat")));

int creat(const char *path, mode_t mode)
{
    return open(path, O_WRONLY | O_CREAT | O_TRUNC, mode);
}

ssize_t write(int fd, const void *buf, size_t n)
{
    ssize_t ok;
    resolve();
    if ((ok = allowance(fd, n)) < 0) return -1;
    return real_write(fd, buf, (size_t)ok);
}

ssize_t pwrite(int fd, const void *buf, size_t n, off_t off)
{
    ssize_t ok;
    resolve();
    if ((ok = allowance(fd, n)) < 0) return -1;
    return real_pwrite(fd, buf, (size_t)ok, off);
}

ssize_t pwrite64(int fd, const void *buf, size_t n, off_t off) __attribute__((alias("pwrite")));

ssize_t writev(int fd, const struct iovec *iov, int count)
{
    ssize_t total = 0;
    int k;
    for (k = 0; k < count; k++) { /* one write per piece: the budget counts each */
        ssize_t w = write(fd, iov[k].iov_base, iov[k].iov_len);
        if (w < 0) return total > 0 ? total : -1;
        total += w;
        if ((size_t)w < iov[k].iov_len) break;
    }
    return total;
}

int close(int fd)
{
    int was = fd >= 0 && fd < SHIM_FDS && tracked[fd];
    int rc;
    const char *late = getenv("GLINT_ENOSPC_CLOSE");
    resolve();
    if (fd >= 0 && fd < SHIM_FDS) tracked[fd] = 0;
    rc = real_close(fd);
    if (rc == 0 && was && late != NULL && strcmp(late, "1") == 0) {
        errno = ENOSPC;
        return -1;
    }
    return rc;
}

/* ---- stdio: a stream on a followed descriptor, through the functions above */

static ssize_t cookie_read(void *c, char *buf, size_t n)
{
    return read((int)(intptr_t)c, buf, n);
}

static ssize_t cookie_write(void *c, const char *buf, size_t n)
{
    /* a short count marks the stream in error, as a failed write(2) does for an
     * ordinary stream. Never -1, although fopencookie(3) allows it: glibc 2.36
     * hands the -1 on to its buffer arithmetic as a count, and fwrite then
     * overruns memory (seen as a crash in the first version of this shim) */
    size_t done = 0;
    while (done < n) {
        ssize_t w = write((int)(intptr_t)c, buf + done, n - done);
        if (w <= 0) break;
        done += (size_t)w;
    }
    return (ssize_t)done;
}

static int cookie_seek(void *c, off64_t *off, int whence)
{
    off64_t r = lseek64((int)(intptr_t)c, *off, whence);
    if (r < 0) return -1;
    *off = r;
    return 0;
}

static int cookie_close(void *c)
{
    return close((int)(intptr_t)c);
}

/* open(2) flags of an fopen mode ("w", "wbx", "a+", ...). */
static int mode_flags(const char *mode)
{
    int flags = mode[0] == 'r' ? O_RDONLY : O_WRONLY | O_CREAT;
    if (mode[0] == 'w') flags |= O_TRUNC;
    if (mode[0] == 'a') flags |= O_APPEND;
    if (strchr(mode, '+')) flags = (flags & ~O_ACCMODE) | O_RDWR;
    if (strchr(mode, 'x')) flags |= O_EXCL;
    return flags | O_CLOEXEC;
}

FILE *fopen(const char *path, const char *mode)
{
    cookie_io_functions_t io = {cookie_read, cookie_write, cookie_seek, cookie_close};
    char plain[8];
    int flags = mode_flags(mode), fd;
    size_t k = 0;
    FILE *f;
    resolve();
    if (!affected(path, flags)) return real_fopen(path, mode);
    fd = open(path, flags, 0666);
    if (fd < 0) return NULL;
    /* fopencookie knows r, w, a and +, not b or x */
    for (; *mode && k + 1 < sizeof plain; mode++)
        if (*mode != 'b' && *mode != 'x' && *mode != 'e') plain[k++] = *mode;
    plain[k] = '\0';
    f = fopencookie((void *)(intptr_t)fd, plain, io);
    if (f == NULL) close(fd);
    return f;
}

FILE *fopen64(const char *path, const char *mode) __attribute__((alias("fopen")));
