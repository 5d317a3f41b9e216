/* glint: running POV-Ray 3.7 (see run.h), through util/process.h: an explicit
 * argv, no shell ever sees a path. */
#define _POSIX_C_SOURCE 200809L
#include "povray/run.h"

#include <dirent.h>
#include <errno.h>
#include <fcntl.h>
#include <inttypes.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>
#include <sys/stat.h>
#include <sys/types.h>
#include <unistd.h>

#include "util/fileio.h"
#include "util/process.h"

/* The largest $GLINT_POVRAY_TIMEOUT taken, in seconds: 10^9 s is 31 years, so a
 * larger value is a typing error, not a limit (and inf or 1e400 is no number). */
#define POVRAY_TIMEOUT_MAX 1e9

/* How many bytes of POV-Ray's messages an error report quotes. */
#define ERROR_TAIL_CHARS 600

void glint_povray_run_options_init(struct glint_povray_run_options *opt, int width, int height)
{
    opt->width = width;
    opt->height = height;
    opt->threads = 0;
    opt->executable = NULL;
    opt->timeout_seconds = 0.0; /* 0: $GLINT_POVRAY_TIMEOUT or the default, read at the run */
}

/* The timeout of a run: the option, else $GLINT_POVRAY_TIMEOUT, else the default. */
static glint_status povray_timeout(const struct glint_povray_run_options *opt, double *seconds,
                                   struct glint_error *err)
{
    const char *env = getenv("GLINT_POVRAY_TIMEOUT");
    char *end;
    *seconds = opt->timeout_seconds > 0.0 ? opt->timeout_seconds : GLINT_POVRAY_TIMEOUT_DEFAULT;
    if (opt->timeout_seconds > 0.0 || env == NULL || env[0] == '\0') return GLINT_OK;
    *seconds = strtod(env, &end);
    if (*end != '\0' || !(*seconds > 0.0) || !(*seconds <= POVRAY_TIMEOUT_MAX))
        return glint_error_set(err, GLINT_EINVALID,
                               "GLINT_POVRAY_TIMEOUT='%s' is not a number of seconds > 0.", env);
    return GLINT_OK;
}

/* Why POV-Ray gave no image: a crash, the timeout, or its exit status. */
static void failure_reason(const struct glint_process_result *pr, double timeout, char *buf,
                           size_t size)
{
    if (pr->timed_out)
        snprintf(buf, size, "POV-Ray did not finish within %g s and was stopped "
                            "(GLINT_POVRAY_TIMEOUT sets the limit)", timeout);
    else if (pr->signal != 0)
        snprintf(buf, size, "POV-Ray crashed (killed by signal %d, %s)", pr->signal,
                 strsignal(pr->signal));
    else if (pr->exit_code != 0)
        snprintf(buf, size, "POV-Ray failed on the exported scene (status %d)", pr->exit_code);
    else
        snprintf(buf, size, "POV-Ray exited without writing its image");
}

static void remove_tree(const char *dir)
{
    DIR *d = opendir(dir);
    struct dirent *e;
    char path[GLINT_PATH_MAX + 260];
    if (d == NULL) return;
    while ((e = readdir(d)) != NULL) {
        if (strcmp(e->d_name, ".") == 0 || strcmp(e->d_name, "..") == 0) continue;
        snprintf(path, sizeof path, "%s/%s", dir, e->d_name);
        unlink(path); /* POV-Ray writes only plain files here */
    }
    closedir(d);
    rmdir(dir);
}

void glint_povray_run_cleanup(struct glint_povray_run *run)
{
    if (run == NULL || run->dir[0] == '\0') return;
    remove_tree(run->dir);
    run->dir[0] = '\0';
}

static uint64_t number_after(const char *text, const char *label)
{
    const char *p = strstr(text, label);
    if (p == NULL) return 0;
    p += strlen(label);
    return (uint64_t)strtoull(p, NULL, 10);
}

/* "Trace Time:       0 hours  0 minutes  0 seconds (0.007 seconds)" */
static double seconds_after(const char *text, const char *label)
{
    const char *p = strstr(text, label);
    if (p == NULL) return -1.0;
    p = strchr(p, '(');
    if (p == NULL) return -1.0;
    return strtod(p + 1, NULL);
}

void glint_povray_parse_stats(const char *text, struct glint_povray_stats *s, char *version,
                              size_t version_size)
{
    const char *p;
    double wall = s->wall_seconds;
    memset(s, 0, sizeof *s);
    s->wall_seconds = wall;
    s->pixels = number_after(text, "\nPixels:");
    s->rays = number_after(text, "\nRays:");
    s->saved = number_after(text, "Saved:");
    p = strstr(text, "Max Level:");
    if (p != NULL && sscanf(p, "Max Level: %d/%d", &s->max_level, &s->max_level_limit) != 2)
        s->max_level = s->max_level_limit = 0;
    s->shadow_tests = number_after(text, "Shadow Ray Tests:");
    p = strstr(text, "Shadow Ray Tests:");
    if (p != NULL) s->shadow_succeeded = number_after(p, "Succeeded:");
    s->reflected = number_after(text, "Reflected Rays:");
    s->refracted = number_after(text, "Refracted Rays:");
    s->transmitted = number_after(text, "Transmitted Rays:");
    s->parse_seconds = seconds_after(text, "Parse Time:");
    s->trace_seconds = seconds_after(text, "Trace Time:");
    if (version != NULL && version_size > 0) {
        version[0] = '\0';
        p = strstr(text, "Ray Tracer Version ");
        if (p != NULL) {
            size_t n = 0;
            p += strlen("Ray Tracer Version ");
            while (p[n] != '\0' && p[n] != ' ' && p[n] != '\n' && n + 1 < version_size) n++;
            memcpy(version, p, n);
            version[n] = '\0';
        }
    }
}

/* POV-Ray's command line (POVRAY_FACTS 9, the statistics stream left on for
 * parsing) and the buffers its arguments live in. */
struct povray_argv {
    char w[32], h[32], wt[32];
    const char *argv[GLINT_POVRAY_ARG_MAX];
};

static void make_argv(const struct glint_povray_run_options *opt, const char *exe,
                      struct povray_argv *a, struct glint_povray_run *run)
{
    int argc = 0, i;
    snprintf(a->w, sizeof a->w, "+W%d", opt->width);
    snprintf(a->h, sizeof a->h, "+H%d", opt->height);
    a->argv[argc++] = exe;
    a->argv[argc++] = "+Iscene.pov";
    a->argv[argc++] = "+Oscene.png";
    a->argv[argc++] = a->w;
    a->argv[argc++] = a->h;
    a->argv[argc++] = "-D";
    a->argv[argc++] = "-A";
    a->argv[argc++] = "+FN16";
    a->argv[argc++] = "File_Gamma=1.0";
    if (opt->threads > 0) {
        snprintf(a->wt, sizeof a->wt, "+WT%d", opt->threads);
        a->argv[argc++] = a->wt;
    }
    a->argv[argc] = NULL;
    /* the command as manifests record it: "povray", whatever the executable's path */
    run->command[0] = '\0';
    for (i = 0; i < argc; i++) {
        size_t used = strlen(run->command);
        snprintf(run->command + used, sizeof run->command - used, "%s%s", i ? " " : "",
                 i == 0 ? "povray" : a->argv[i]);
    }
}

glint_status glint_povray_run_sdl(const char *sdl, size_t length,
                                  const struct glint_povray_run_options *opt,
                                  struct glint_povray_run *run, struct glint_error *err)
{
    struct povray_argv a;
    const char *exe = opt->executable;
    const char *tmp = getenv("TMPDIR");
    const char *text;
    struct glint_process_options po;
    struct glint_process_result pr;
    char not_found[GLINT_ERROR_MESSAGE_MAX], why[256];
    double timeout;
    glint_status st;

    memset(run, 0, sizeof *run);
    if (opt->width <= 0 || opt->height <= 0)
        return glint_error_set(err, GLINT_EINVALID, "The POV-Ray image size %dx%d is invalid.",
                               opt->width, opt->height);
    if ((st = povray_timeout(opt, &timeout, err)) != GLINT_OK) return st;
    if (exe == NULL) exe = getenv("GLINT_POVRAY");
    if (exe == NULL || exe[0] == '\0') exe = "povray";

    /* a fresh working directory: POV-Ray may only write below its cwd */
    snprintf(run->dir, sizeof run->dir, "%s/glint-povray-XXXXXX",
             tmp != NULL && tmp[0] != '\0' ? tmp : "/tmp");
    if (mkdtemp(run->dir) == NULL) {
        st = glint_error_set(err, GLINT_EIO, "Cannot create a temporary directory '%s': %s.",
                             run->dir, strerror(errno));
        run->dir[0] = '\0';
        return st;
    }
    snprintf(run->scene_path, sizeof run->scene_path, "%s/scene.pov", run->dir);
    snprintf(run->image_path, sizeof run->image_path, "%s/scene.png", run->dir);
    if ((st = glint_fileio_write_atomic(run->scene_path, sdl, length, err)) != GLINT_OK) {
        glint_povray_run_cleanup(run);
        return st;
    }

    make_argv(opt, exe, &a, run);

    /* POV-Ray runs in the work directory, its statistics read from stderr */
    glint_process_options_init(&po, a.argv);
    po.cwd = run->dir;
    po.capture_stderr = 1;
    snprintf(not_found, sizeof not_found,
             "Cannot run '%s': is POV-Ray 3.7 installed (or $GLINT_POVRAY set)?", exe);
    po.not_found = not_found;
    po.timeout_seconds = timeout;
    if ((st = glint_process_run(&po, &pr, err)) != GLINT_OK) {
        glint_process_result_free(&pr);
        glint_povray_run_cleanup(run);
        return st;
    }
    run->stats.wall_seconds = pr.seconds;
    text = pr.output;
    if (pr.exit_code != 0 || access(run->image_path, R_OK) != 0) {
        const char *tail = text ? text : "";
        size_t tl = strlen(tail);
        if (tl > ERROR_TAIL_CHARS) tail += tl - ERROR_TAIL_CHARS;
        failure_reason(&pr, timeout, why, sizeof why);
        st = glint_error_set(err, GLINT_EIO, "%s; its last messages:\n%s", why, tail);
        glint_process_result_free(&pr);
        glint_povray_run_cleanup(run);
        return st;
    }
    glint_povray_parse_stats(text ? text : "", &run->stats, run->version, sizeof run->version);
    glint_process_result_free(&pr);
    return GLINT_OK;
}
