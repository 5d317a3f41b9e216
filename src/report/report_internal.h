/* glint report internals: the results one run collects (report.c) and hands to
 * the writers (report_write.c), the validation runner (validation.c) and the
 * curves (curves.c). Not part of the public interface. */
#ifndef GLINT_REPORT_INTERNAL_H
#define GLINT_REPORT_INTERNAL_H

#include <jansson.h>
#include <math.h>

#include "image/compare.h"
#include "povray/export.h"
#include "povray/run.h"
#include "render/render.h"
#include "report/glsl.h"
#include "report/polar_table.h"
#include "report/report.h"
#include "util/textbuf.h"

/* A missing number (JSON null, empty CSV field); NAN itself is a float. */
#define GLINT_REPORT_NO_NUMBER ((double)NAN)

#define GLINT_REPORT_NAME_MAX 128
#define GLINT_REPORT_PATH_MAX 1024

/* One exporter deviation with its measured size: the comparison restricted to
 * the pixels whose ray tree (pixel centre) reaches the object, or to the whole
 * image for a scene-wide deviation. */
struct glint_report_deviation {
    struct glint_povray_deviation dev;
    long long pixels;       /* pixels in the footprint */
    double max_error;       /* largest pixel error there */
    double mean_error;      /* mean pixel error there (max over channels) */
    double over_percent;    /* percent of the footprint over the within error */
};

struct glint_report_scene {
    char name[GLINT_REPORT_NAME_MAX];       /* file name without .yaml or .nff */
    char path[GLINT_REPORT_PATH_MAX];       /* the scene file */
    int spd;                                /* 1: an SPD scene (SCENES/spd/NAME.nff, spd.h) */
    char copy[16];                          /* its copy in OUT/scenes/NAME: scene.yaml, scene.nff */
    int done;                               /* rendered, compared, images written */
    glint_status status;                    /* GLINT_OK or why not done */
    char error[GLINT_ERROR_MESSAGE_MAX];
    int width, height, max_depth, spp;
    unsigned effects;
    struct glint_stats glint;
    /* POV-Ray: its statistics, where the render came from */
    struct glint_povray_stats pov;
    char pov_version[128];
    int pov_from_refs;                      /* 1: the committed render was used */
    char pov_note[2 * GLINT_REPORT_PATH_MAX + 1024];                     /* why it was (re-)rendered */
    struct glint_report_thresholds thr;
    struct glint_compare_result within;     /* compare at thr.within_error */
    struct glint_compare_result over;       /* compare at thr.over_error */
    double within_percent, over_percent;
    int pass;
    int dev_count, dev_dropped, dev_approx;
    struct glint_report_deviation devs[GLINT_POVRAY_DEVIATION_MAX];
    /* a Stokes scene (render.polarization: stokes): its DoLP and AoLP images
       (polar.h) from a second, Stokes render; the largest DoLP and where */
    int stokes;
    double dolp_max;
    int dolp_max_x, dolp_max_y;
    int polar_rows; /* its closed-form table (polar_table.h), 0 rows for most */
    struct glint_report_polar_row polar_row[GLINT_REPORT_POLAR_ROWS_MAX];
    int pov_attributed;                     /* 1: some pixel differs from POV-Ray and */
    struct glint_attribution pov_attr;      /* these are the effects they involve */
    struct glint_report_glsl glsl;          /* --glsl: the GLSL back end against the C tracer */
    double seconds;                         /* wall time of this scene's whole work */
    char cost_note[GLINT_ERROR_MESSAGE_MAX]; /* the cost study: run now, found, or why not */
    int cost_files;                          /* 1: OUT/scenes/NAME/cost holds a study */
};

#define GLINT_REPORT_CHECKS_MAX 64

/* One line of a validation suite's table. */
struct glint_report_check {
    char name[128];
    int ok;
    double worst, tolerance;
    char unit[64];
    long long samples;
    char where[192];
};

struct glint_report_suite {
    char name[GLINT_REPORT_NAME_MAX];  /* "snell" (from validation_snell) */
    int is_suite;                      /* built from validation/suite_NAME.c; 0 for a
                                          test of the checkers themselves, whose verdict
                                          is its exit status (its FAIL lines are expected) */
    int exit_code;                     /* the suite's exit status; -1 if it could not run */
    int timed_out;                     /* 1: stopped after the suite timeout */
    double seconds;
    int checks, failed;
    int checks_dropped;                /* lines past GLINT_REPORT_CHECKS_MAX: counted, and
                                          named on the page, not kept */
    struct glint_report_check check[GLINT_REPORT_CHECKS_MAX];
    char summary[1024];                /* its last line ("snell: 0 of 6 checks failed") */
    char csv[8][GLINT_REPORT_NAME_MAX]; /* CSVs it wrote into OUT/validation */
    int ncsv, csv_dropped;             /* csv_dropped: more CSVs than csv holds (named
                                          as a count on the page) */
};

#define GLINT_REPORT_CURVES_MAX 8

struct glint_report_curve {
    char id[64];      /* file stem: "fresnel-air-glass" */
    char title[160];
    char note[256];   /* one sentence: what is plotted */
};

struct glint_report {
    const struct glint_report_options *opt;
    const char *out_dir; /* where the files are written: the staging directory in
                            opt->out_dir that is moved into place when complete */
    char scenes_dir[GLINT_REPORT_PATH_MAX];
    char refs_dir[GLINT_REPORT_PATH_MAX + 64];
    char thresholds[GLINT_REPORT_PATH_MAX + 96];
    int nscenes;
    struct glint_report_scene *scenes; /* malloc'd, nscenes entries */
    int nsuites;
    struct glint_report_suite *suites; /* malloc'd */
    char validation_note[GLINT_ERROR_MESSAGE_MAX + GLINT_REPORT_PATH_MAX];
    int ncurves;
    struct glint_report_curve curves[GLINT_REPORT_CURVES_MAX];
    char curves_error[GLINT_ERROR_MESSAGE_MAX];
    int nexperiments;
    struct glint_report_curve experiments[GLINT_REPORT_CURVES_MAX];
    char experiments_error[GLINT_ERROR_MESSAGE_MAX];
    double seconds;
    char started[64]; /* local time the report started, for the page header */
    int contended;    /* > 1: the scenes' times were taken while this many processes
                         worked at once on one machine (glint-mpi); 0: alone */
};

/* report_write.c: index.html and summary.csv; report_json.c: summary.json. */
glint_status glint_report_write_html(const struct glint_report *r, struct glint_error *err);
glint_status glint_report_write_json(const struct glint_report *r, struct glint_error *err);
glint_status glint_report_write_csv(const struct glint_report *r, struct glint_error *err);

/* report_write.c: what the documents share. A relative URL path segment
 * (unreserved characters kept, the rest %XX); the link "scenes/NAME/FILE"; the
 * name of a deviation's severity; the rays POV-Ray's "Rays:" counts (camera,
 * reflected, refracted); the verdicts of a suite and of the whole report. */
void glint_report_url_segment(struct glint_textbuf *b, const char *s);
void glint_report_scene_url(struct glint_textbuf *b, const char *name, const char *file);
const char *glint_report_severity_name(enum glint_povray_severity s);
unsigned long long glint_report_glint_rays(const struct glint_stats *st);
int glint_report_suite_passed(const struct glint_report_suite *s);
int glint_report_all_passed(const struct glint_report *r);

/* report_attr.c: where the pixels that differ from POV-Ray are (a note; nothing, JSON
 * null, when none differs), and the scene's GLSL rows (glsl.h) as an HTML section
 * (nothing when the report ran without --glsl) and as JSON (null then). */
void glint_report_pov_where_html(struct glint_textbuf *b, const struct glint_report_scene *s);
json_t *glint_report_pov_where_json(const struct glint_report_scene *s);
void glint_report_glsl_html(struct glint_textbuf *b, const struct glint_report_scene *s, int index);
json_t *glint_report_glsl_json(const struct glint_report_scene *s);

/* validation.c: runs every validation_* executable of dir with its output in
 * out_dir/validation; fills r->suites. Never fails the report: a suite that
 * cannot run is recorded with exit_code -1. */
void glint_report_run_validation(struct glint_report *r, const char *dir, const char *out_dir);

/* Parses a suite's printed table into s->check (exposed for the tests). */
void glint_report_parse_suite_table(const char *text, struct glint_report_suite *s);

/* experiments.c: OUT/experiments/ID.csv and ID.svg for each experiment whose
 * validation suite wrote its sweep into OUT/validation/ (closed form against
 * traced values); the suites must have run first. */
glint_status glint_report_write_experiments(struct glint_report *r, const char *out_dir,
                                            struct glint_error *err);

/* curves.c: writes OUT/curves/ID.csv and ID.svg for the Fresnel, Snell and Beer
 * curves, computed by the same optics functions as the renderer. */
glint_status glint_report_write_curves(struct glint_report *r, const char *out_dir,
                                       struct glint_error *err);

#endif
