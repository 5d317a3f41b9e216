/* glint cost study: what each accuracy knob costs in time and buys in error.
 *
 * For each knob the scene is rendered at every setting, timed (median, min and
 * max of `runs` renders) and compared with a converged reference of the same
 * scene at the same resolution:
 *   depth      max_depth 0..16            against depth 32 (threshold off)
 *   threshold  adaptive 1e-1 .. 1e-6      against the fixed-depth reference:
 *              depth 32, threshold 0 (the rays each threshold saves are kept)
 *   fresnel    none/constant/schlick/schlick2/exact on every refractive
 *              material of a copy of the scene, against exact
 *   spp        1, 4, 16, 64               against 256 (stratified, fixed seed)
 *   bias       fixed offsets 1e-2 .. 1e-8 against the scaled offset; the pixels
 *              that differ by more than 1/255 are the acne (or leak) pixels
 * The depth of the fresnel, spp and bias knobs is the scene's own.
 * Errors are taken on the linear float images, per channel d = |a - b|, as idiff
 * and glint compare do: rms over all w*h*3 values, the largest d, psnr_db =
 * 20 log10(1 / rms) (+inf for identical images), and the percentage of pixels
 * with some channel off by more than 1/255.
 *
 * Files written to out_dir (created if missing): cost.csv
 *   knob,value,seconds_median,seconds_min,seconds_max,rays,rms_error,max_error,psnr_db,pixels_over_1_255
 * (numbers with %.17g; pixels_over_1_255 is the percentage of pixels), one gnuplot
 * SVG per knob (cost_<knob>.svg, RMS error against median time, from
 * cost_<knob>.gp), conclusions.txt (one line per knob, computed from the data)
 * and conclusions.json (the same lines plus every row, with rays saved and the
 * number of pixels over 1/255). */
#ifndef GLINT_COST_H
#define GLINT_COST_H

#include <stdint.h>

#include "scene/scene.h"
#include "util/error.h"

enum glint_cost_knob {
    GLINT_COST_DEPTH = 0,
    GLINT_COST_THRESHOLD,
    GLINT_COST_FRESNEL,
    GLINT_COST_SPP,
    GLINT_COST_BIAS,
    GLINT_COST_ARITHMETIC,
    GLINT_COST_POLARIZATION,
    GLINT_COST_KNOB_COUNT
};

#define GLINT_COST_ALL_KNOBS ((1u << GLINT_COST_KNOB_COUNT) - 1u)

/* Default image size: the whole study of the course scene (about 45 settings,
 * 5 runs each, the 256-spp reference the largest) then takes a few minutes on 2
 * cores, well inside the 10 minutes the command promises. */
#define GLINT_COST_DEFAULT_WIDTH 320
#define GLINT_COST_DEFAULT_HEIGHT 240
#define GLINT_COST_DEFAULT_RUNS 5

/* A setting "converges" when at most this percentage of its pixels differ from the
 * reference by more than 1/255: one pixel in a thousand off by one 8-bit level is
 * not visible, and it is the criterion the conclusions use. */
#define GLINT_COST_CONVERGED_PERCENT 0.1

/* Rows of one study: 18 + 7 + 5 + 5 + 8 = 43 settings; 64 leaves room. */
#define GLINT_COST_ROWS_MAX 64
#define GLINT_COST_VALUE_MAX 32
#define GLINT_COST_CONCLUSION_MAX 512

struct glint_cost_options {
    int width, height;    /* 0: GLINT_COST_DEFAULT_WIDTH x _HEIGHT */
    int runs;             /* timed renders per setting, >= 1 (0: default 5) */
    int threads;          /* 0: all online CPUs */
    unsigned knobs;       /* bit mask of 1u << enum glint_cost_knob; 0: all */
    int progress;         /* progress on stderr, only if stderr is a terminal */
};

struct glint_cost_row {
    enum glint_cost_knob knob;
    char value[GLINT_COST_VALUE_MAX]; /* the setting as written in cost.csv */
    double numeric;                   /* the setting as a number (NaN for names) */
    int is_reference;                 /* this row is the knob's reference */
    double seconds_median, seconds_min, seconds_max; /* wall time of glint_render */
    uint64_t rays;                    /* primary + shadow + reflected + refracted */
    uint64_t rays_saved;              /* branches cut by the adaptive threshold */
    double rms_error, max_error, psnr_db;
    long long pixels_over;            /* pixels with a channel off by > 1/255 */
    double pixels_over_percent;
};

struct glint_cost_results {
    int width, height, runs;
    int count;
    struct glint_cost_row rows[GLINT_COST_ROWS_MAX];
    /* one sentence per knob studied ("" for knobs not studied) */
    char conclusions[GLINT_COST_KNOB_COUNT][GLINT_COST_CONCLUSION_MAX];
    char warning[GLINT_ERROR_MESSAGE_MAX]; /* e.g. gnuplot missing: "" if none */
};

void glint_cost_options_init(struct glint_cost_options *opt);

/* Name of a knob as in cost.csv ("depth", "threshold", "fresnel", "spp", "bias",
 * "arithmetic"). */
const char *glint_cost_knob_name(enum glint_cost_knob knob);

/* Runs the study of scene (not modified) and writes its files to out_dir (NULL:
 * no files, results only). res is caller-owned and filled. GLINT_EINVALID for bad
 * options, GLINT_EIO when out_dir or a file cannot be written; a missing gnuplot
 * only sets res->warning. */
glint_status glint_cost_study(const struct glint_scene *scene,
                              const struct glint_cost_options *opt, const char *out_dir,
                              struct glint_cost_results *res, struct glint_error *err);

#endif
