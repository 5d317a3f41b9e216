/* glint: running POV-Ray 3.7 on an exported scene.
 * POV-Ray restricts file I/O to its working directory (povray.conf), so each run
 * happens in a fresh temporary directory: the scene is written there as
 * scene.pov, POV-Ray runs with that directory as cwd and writes scene.png, a
 * 16-bit PNG of linear values (assumed_gamma 1.0 + File_Gamma=1.0). The caller
 * reads or copies the image and calls glint_povray_run_cleanup. */
#ifndef GLINT_POVRAY_RUN_H
#define GLINT_POVRAY_RUN_H

#include <stddef.h>
#include <stdint.h>

#include "scene/scene.h"
#include "util/error.h"

#define GLINT_POVRAY_ARG_MAX 16

struct glint_povray_run_options {
    int width, height;
    int threads;            /* +WTn; 0 = POV-Ray's default (all online CPUs) */
    const char *executable; /* NULL: $GLINT_POVRAY, else "povray" from PATH */
    double timeout_seconds; /* POV-Ray is stopped after this long: $GLINT_POVRAY_TIMEOUT,
                               else GLINT_POVRAY_TIMEOUT_DEFAULT */
};

/* Seconds a POV-Ray render may take before glint stops it as hung: the scenes of
 * scenes/ render in a few seconds each on a 2-core machine, so ten minutes is a
 * hang, not a slow scene; $GLINT_POVRAY_TIMEOUT (seconds > 0) changes it. */
#define GLINT_POVRAY_TIMEOUT_DEFAULT 600.0

/* POV-Ray's own statistics (its "Render Statistics" block on stderr); a field
 * POV-Ray did not print stays 0 (times: -1). */
struct glint_povray_stats {
    uint64_t pixels;
    uint64_t rays;            /* "Rays:" all rays traced by TraceRay */
    uint64_t saved;           /* "Saved:" rays cut by adc_bailout */
    int max_level, max_level_limit; /* "Max Level: a/b" */
    uint64_t shadow_tests, shadow_succeeded;
    uint64_t reflected, refracted, transmitted; /* "Reflected Rays:" etc. */
    double parse_seconds;     /* "Parse Time" */
    double trace_seconds;     /* "Trace Time" (the render proper) */
    double wall_seconds;      /* the whole povray process, measured by glint */
};

struct glint_povray_run {
    char dir[GLINT_PATH_MAX - 64];   /* the temporary working directory */
    char scene_path[GLINT_PATH_MAX]; /* dir/scene.pov */
    char image_path[GLINT_PATH_MAX]; /* dir/scene.png: 16-bit linear PNG */
    char command[1024];              /* the command line, for manifests */
    char version[128];               /* "3.7.0.10.unofficial" */
    struct glint_povray_stats stats;
};

void glint_povray_run_options_init(struct glint_povray_run_options *opt, int width,
                                   int height);

/* Writes sdl (length bytes) as dir/scene.pov in a new temporary directory and
 * renders it:
 *   povray +Iscene.pov +Oscene.png +W<w> +H<h> -D -A +FN16 File_Gamma=1.0 +WT<n>
 * (util/process.h: no shell; stdout to /dev/null, stderr captured and parsed).
 * On success run->image_path exists. On failure (POV-Ray missing: GLINT_EIO;
 * POV-Ray failed, crashed or ran past opt->timeout_seconds: GLINT_EIO with the
 * reason and the tail of its messages; $GLINT_POVRAY_TIMEOUT not a number of
 * seconds > 0: GLINT_EINVALID; glint interrupted: GLINT_EINTERRUPTED) the
 * directory is already removed. Always call glint_povray_run_cleanup after success. */
glint_status glint_povray_run_sdl(const char *sdl, size_t length,
                                  const struct glint_povray_run_options *opt,
                                  struct glint_povray_run *run, struct glint_error *err);

/* Removes run->dir and everything POV-Ray wrote there. */
void glint_povray_run_cleanup(struct glint_povray_run *run);

/* Parses POV-Ray's statistics text (exposed for tests). */
void glint_povray_parse_stats(const char *text, struct glint_povray_stats *stats,
                              char *version, size_t version_size);

#endif
