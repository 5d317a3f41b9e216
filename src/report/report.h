/* glint report: the reference-diff report. For every scene of a directory it
 * renders with glint, renders the exported scene with POV-Ray 3.7 (or takes the
 * committed reference when it is still current), compares the two on linear
 * values against the scene's thresholds and writes a heat map; it then runs the
 * validation suites and draws the optics curves, and writes
 *   OUT/index.html    one offline page (relative links, no external JS or CSS),
 *   OUT/summary.json  per scene metrics and verdicts, validation results,
 *   OUT/summary.csv   one row per scene,
 * plus the images, the .pov files, the suites' tables and CSVs and the curves.
 * Every file is written atomically. Nothing here allocates memory the caller
 * must free. */
#ifndef GLINT_REPORT_H
#define GLINT_REPORT_H

#include <stddef.h>
#include <stdint.h>

#include "util/error.h"

/* Pass criteria of one scene (povray_refs/thresholds.txt). A pixel's error is the
 * largest |glint - POV-Ray| over its channels on linear values, glint's value
 * clamped to [0, 1] as the 16-bit PNG is. The scene passes when at least
 * min_within percent of the pixels have an error <= within_error and at most
 * max_over percent have an error > over_error. */
struct glint_report_thresholds {
    double within_error; /* 1/255: one 8-bit display step */
    double min_within;   /* percent, default 99.9 */
    double over_error;   /* 0.02 */
    double max_over;     /* percent, default 0.01 */
    char source[160];    /* "povray_refs/thresholds.txt: default" or "built-in default" */
    char reason[256];    /* the comment after '#' on the line used */
};

/* The defaults above (used when the thresholds file has no line for a scene
 * and no `default` line). */
void glint_report_thresholds_default(struct glint_report_thresholds *t);

/* Reads the thresholds for scene `name` from a thresholds file
 * ("NAME MIN_WITHIN MAX_OVER # reason" lines, `default` for the rest, '#'
 * comments). A missing file gives the built-in defaults (and *found = 0);
 * a malformed line is GLINT_EINVALID with file:line. found may be NULL. */
glint_status glint_report_thresholds_load(const char *path, const char *name,
                                          struct glint_report_thresholds *t, int *found,
                                          struct glint_error *err);

struct glint_report_options {
    const char *scenes_dir;     /* directory of *.yaml scenes */
    const char *out_dir;        /* created if missing */
    const char *refs_dir;       /* committed references (povray_refs/) */
    const char *thresholds;     /* thresholds file (refs_dir/thresholds.txt if NULL) */
    int use_refs;               /* take a committed render when its .pov is current */
    int width, height;          /* 0: each scene's own size */
    int threads;                /* glint and POV-Ray worker threads; 0 = all CPUs */
    const char *validation_dir; /* where the validation_* executables are; NULL: skip */
    int cost;                   /* also run the cost study (study/cost.h) on every scene */
    int glsl;                   /* also render every scene the GLSL path supports in fp32
                                   and fp64 and compare with the C tracer (glsl.h) */
    int progress;               /* a progress line on stderr (only on a terminal) */
};

void glint_report_options_init(struct glint_report_options *opt);

/* What a run found, for the exit code. */
struct glint_report_outcome {
    int scenes, scenes_passed, scenes_failed, scenes_error;
    int suites, suites_failed;
    glint_status worst_error; /* GLINT_OK, or the worst EINVALID / EIO met */
    double seconds;           /* wall time of the whole report */
};

/* Builds the report. Scenes that fail to load or render are recorded in the
 * report (and in outcome->worst_error) and the others still run; the return
 * value is not GLINT_OK only when the report itself could not be written (err
 * says why). The exit code of `glint report` follows from the outcome:
 * glint_report_exit_code. */
glint_status glint_report_run(const struct glint_report_options *opt,
                              struct glint_report_outcome *outcome, struct glint_error *err);

/* ---- the report in steps, for drivers that spread the scenes over processes ----
 * glint_report_run is job_start, job_scene for every scene in turn, job_finish,
 * job_destroy. glint-mpi (src/cli/mpi_report.c) starts the job on rank 0, the
 * other ranks join it (the same scene list, writing into rank 0's staging
 * directory: a file system all ranks share), each scene's record moves to rank 0
 * as bytes (same executable everywhere), and rank 0 finishes: the suites, the
 * curves, the documents, the move into OUT. */
struct glint_report_job;

/* Makes OUT, lists the scenes, takes OUT's lock and makes the staging directory
 * (removed by job_destroy unless job_finish moved its entries into OUT). */
glint_status glint_report_job_start(const struct glint_report_options *opt,
                                    struct glint_report_job **job, struct glint_error *err);

/* The same scene list as job_start's, building into staging (another process's). */
glint_status glint_report_job_join(const struct glint_report_options *opt, const char *staging,
                                   struct glint_report_job **job, struct glint_error *err);

const char *glint_report_job_staging(const struct glint_report_job *job);
int glint_report_job_scene_count(const struct glint_report_job *job);

/* Renders, exports, compares scene i and writes its files; its record keeps the
 * verdict (a scene that fails is recorded, not fatal). Returns the scene's status
 * (GLINT_EINTERRUPTED after a signal). */
glint_status glint_report_job_scene(struct glint_report_job *job, int i);

/* Scene i's record as bytes (glint_report_scene_record_size of them), and back. */
size_t glint_report_scene_record_size(void);
void glint_report_job_get_scene(const struct glint_report_job *job, int i, void *record);
void glint_report_job_put_scene(struct glint_report_job *job, int i, const void *record);

/* processes > 1: the scenes' times were taken while that many processes worked at
 * once on one machine; summary.json and index.html say so. */
void glint_report_job_set_contended(struct glint_report_job *job, int processes);

/* The verdicts, the suites, the curves, the documents, and the move into OUT. */
glint_status glint_report_job_finish(struct glint_report_job *job,
                                     struct glint_report_outcome *outcome,
                                     struct glint_error *err);

void glint_report_job_destroy(struct glint_report_job *job);

/* 0 when every scene and suite passed, 1 when one failed its thresholds (or a
 * suite failed), 3/4 when a scene could not be loaded / rendered / read. */
int glint_report_exit_code(const struct glint_report_outcome *outcome);

#endif
