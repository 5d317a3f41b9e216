/* glint cost study (cost.h): render every setting of every knob, time it and
 * compare it with the knob's reference; cost_conclude.c draws the conclusions,
 * cost_files.c writes the CSV, JSON and plots. */
#define _POSIX_C_SOURCE 200809L
#include "study/cost.h"

#include <errno.h>
#include <math.h>
#include <stdbool.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

#include "gpu/egl.h"
#include "gpu/glsl_render.h"
#include "render/render.h"
#include "scene/effects.h"
#include "study/cost_internal.h"
#include "util/clock.h"
#include "util/fileio.h"
#include "util/interrupt.h"
#include "util/names.h"
#include "util/progress.h"

/* The knobs in cost.csv's order, as cost.csv and --knobs name them. */
static const struct glint_name knob_table[] = {
    {GLINT_COST_DEPTH, "depth"}, {GLINT_COST_THRESHOLD, "threshold"},
    {GLINT_COST_FRESNEL, "fresnel"}, {GLINT_COST_SPP, "spp"}, {GLINT_COST_BIAS, "bias"},
    {GLINT_COST_ARITHMETIC, "arithmetic"}, {GLINT_COST_POLARIZATION, "polarization"},
    {GLINT_COST_WAVELENGTHS, "wavelengths"}, {GLINT_COST_BACKEND, "backend"}};

/* The wavelength counts the wavelengths knob sweeps, and its reference: 256
 * samples put one in every 1.6 nm of 380-780 nm, finer than the 5 nm of the
 * CIE table they are weighted by. */
static const int wavelength_counts[] = {4, 8, 16, 32, 64};
#define GLINT_COST_WAVELENGTHS_REFERENCE 256

/* The Fresnel modes the fresnel knob sweeps, as cost.csv names them. */
static const struct glint_name fresnel_table[] = {
    {GLINT_FRESNEL_NONE, "none"},         {GLINT_FRESNEL_CONSTANT, "constant"},
    {GLINT_FRESNEL_SCHLICK, "schlick"},   {GLINT_FRESNEL_SCHLICK2, "schlick2"},
    {GLINT_FRESNEL_EXACT, "exact"}};

const char *glint_cost_knob_name(enum glint_cost_knob knob)
{
    return glint_names_name(knob_table, GLINT_NAMES_COUNT(knob_table), (int)knob, "unknown");
}

void glint_cost_options_init(struct glint_cost_options *opt)
{
    memset(opt, 0, sizeof *opt);
    opt->width = GLINT_COST_DEFAULT_WIDTH;
    opt->height = GLINT_COST_DEFAULT_HEIGHT;
    opt->runs = GLINT_COST_DEFAULT_RUNS;
    opt->knobs = GLINT_COST_DEFAULT_KNOBS;
}

/* ---- one setting ------------------------------------------------------------- */

static int compare_doubles(const void *pa, const void *pb)
{
    double a = *(const double *)pa, b = *(const double *)pb;
    return (a > b) - (a < b);
}

/* A copy of the scene whose refractive materials use Fresnel mode `mode`; the
 * copy shares everything but the material array (freed by free_fresnel_copy). */
static glint_status fresnel_copy(const struct glint_scene *scene, int mode,
                                 struct glint_scene *copy, struct glint_error *err)
{
    int k;
    *copy = *scene;
    copy->materials = malloc((size_t)(scene->material_count > 0 ? scene->material_count : 1) *
                             sizeof *copy->materials);
    if (copy->materials == NULL)
        return glint_error_set(err, GLINT_ENOMEM, "Not enough memory for a scene copy.");
    for (k = 0; k < scene->material_count; k++) {
        copy->materials[k] = scene->materials[k];
        if (copy->materials[k].refract > 0.0)
            copy->materials[k].fresnel = (enum glint_fresnel_mode)mode;
    }
    return GLINT_OK;
}

/* One render of job c: the C tracer, or for the backend knob's "glsl" and
 * "glsl-fp64" the GLSL port on OpenGL (gpu/glsl_render.h, the iterative form). */
static glint_status render_once(const struct glint_scene *scene, const struct glint_cost_job *c,
                                const struct glint_render_options *ro, struct glint_image *img,
                                struct glint_stats *stats, struct glint_error *err)
{
    struct glint_gpu_render_opts g;
    struct glint_gpu_render_info info;
    if (c->knob != GLINT_COST_BACKEND || strcmp(c->value, "c") == 0)
        return glint_render(scene, ro, img, stats, err);
    memset(&g, 0, sizeof g);
    g.settings = ro->settings;
    g.precision = strcmp(c->value, "glsl-fp64") == 0 ? GLINT_GPU_FP64 : GLINT_GPU_FP32;
    g.form = GLINT_GPU_ITERATIVE;
    return glint_gpu_render(scene, &g, img, stats, &info, err);
}

/* A GLSL setting that cannot run here (no OpenGL 4.5, or a scene feature the GLSL
 * path lacks) is a row without measurements saying why, not a failed study. */
static int absent_here(const struct glint_cost_job *c, glint_status st,
                       const struct glint_error *err, struct glint_cost_row *row)
{
    if (c->knob != GLINT_COST_BACKEND || strcmp(c->value, "c") == 0) return 0;
    if (!(st == GLINT_EINVALID ||
          (st == GLINT_EIO && strncmp(err->message, GLINT_GPU_NO_GL, strlen(GLINT_GPU_NO_GL)) == 0)))
        return 0;
    snprintf(row->absent, sizeof row->absent, "%.250s", err->message);
    return 1;
}

glint_status glint_cost_run_job(const struct glint_scene *scene,
                                const struct glint_cost_plan *plan, int j, int runs,
                                struct glint_progress *progress, struct glint_image *img,
                                double *seconds, struct glint_cost_row *row,
                                struct glint_error *err)
{
    const struct glint_cost_job *c = &plan->jobs[j];
    struct glint_scene copy;
    struct glint_render_options ro;
    struct glint_stats stats;
    int r;
    glint_status st = GLINT_OK;

    memset(row, 0, sizeof *row);
    memset(img, 0, sizeof *img);
    row->knob = c->knob;
    if (c->fresnel >= 0) {
        st = fresnel_copy(scene, c->fresnel, &copy, err);
        if (st != GLINT_OK) return st;
    }
    glint_progress_note(progress, "%s %s", glint_cost_knob_name(row->knob), c->value);
    glint_render_options_init(&ro, c->fresnel >= 0 ? &copy : scene);
    ro.settings = c->settings;
    ro.threads = plan->opt.threads;
    for (r = 0; r < runs && st == GLINT_OK; r++) {
        double t0;
        glint_image_destroy(img);
        t0 = glint_clock_now();
        st = render_once(c->fresnel >= 0 ? &copy : scene, c, &ro, img, &stats, err);
        seconds[r] = glint_clock_now() - t0;
        glint_progress_add(progress, 1);
    }
    if (c->fresnel >= 0) free(copy.materials);
    if (st != GLINT_OK && absent_here(c, st, err, row)) {
        for (r = 0; r < runs; r++) seconds[r] = NAN;
        memset(img, 0, sizeof *img);
        memset(&stats, 0, sizeof stats);
        st = GLINT_OK;
    }
    if (st != GLINT_OK) return st;
    row->rays = stats.primary + stats.shadow + stats.reflected + stats.refracted;
    row->rays_saved = stats.saved;
    snprintf(row->value, sizeof row->value, "%s", c->value);
    row->numeric = c->numeric;
    row->is_reference = c->is_reference;
    return GLINT_OK;
}

void glint_cost_row_times(struct glint_cost_row *row, const double *seconds, int runs)
{
    double times[GLINT_COST_RUNS_MAX];
    memcpy(times, seconds, (size_t)runs * sizeof times[0]);
    qsort(times, (size_t)runs, sizeof times[0], compare_doubles);
    row->seconds_min = times[0];
    row->seconds_max = times[runs - 1];
    row->seconds_median =
        runs % 2 ? times[runs / 2] : 0.5 * (times[runs / 2 - 1] + times[runs / 2]);
}

/* All plan->opt.runs renders of job j, timed, into row and img. */
static glint_status run_timed(const struct glint_scene *scene, const struct glint_cost_plan *plan,
                              int j, struct glint_progress *progress, struct glint_image *img,
                              struct glint_cost_row *row, struct glint_error *err)
{
    double seconds[GLINT_COST_RUNS_MAX];
    glint_status st = glint_cost_run_job(scene, plan, j, plan->opt.runs, progress, img, seconds,
                                         row, err);
    if (st == GLINT_OK) glint_cost_row_times(row, seconds, plan->opt.runs);
    return st;
}

void glint_cost_row_error(const struct glint_image *ref, const struct glint_image *img,
                          struct glint_cost_row *row)
{
    size_t n = (size_t)ref->width * (size_t)ref->height, p;
    double sum2 = 0.0, maxd = 0.0;
    long long over = 0;
    if (img->rgb == NULL) { /* an absent row (glint_cost_row.absent) */
        row->rms_error = row->max_error = row->psnr_db = row->pixels_over_percent = NAN;
        row->pixels_over = -1;
        return;
    }
    for (p = 0; p < n; p++) {
        int ch, off = 0;
        for (ch = 0; ch < 3; ch++) {
            double d = fabs((double)ref->rgb[3 * p + (size_t)ch] - (double)img->rgb[3 * p + (size_t)ch]);
            sum2 += d * d;
            if (d > maxd) maxd = d;
            if (d > GLINT_COST_LEVEL) off = 1;
        }
        over += off;
    }
    row->rms_error = sqrt(sum2 / (3.0 * (double)n));
    row->max_error = maxd;
    row->psnr_db = row->rms_error > 0.0 ? 20.0 * log10(1.0 / row->rms_error) : HUGE_VAL;
    row->pixels_over = over;
    row->pixels_over_percent = 100.0 * (double)over / (double)n;
}

/* ---- the knobs --------------------------------------------------------------- */

static void add_case(struct glint_cost_job *cases, int *n, const char *value, double numeric,
                     const struct glint_render_settings *s, int fresnel, int is_reference)
{
    struct glint_cost_job *c = &cases[(*n)++];
    snprintf(c->value, sizeof c->value, "%s", value);
    c->numeric = numeric;
    c->settings = *s;
    c->fresnel = fresnel;
    c->is_reference = is_reference;
}

/* Settings 10^-from .. 10^-to of the field of s (a member of s), named with %.17g. */
static void add_powers(struct glint_cost_job *cases, int *n, struct glint_render_settings *s,
                       double *field, int from, int to)
{
    char v[GLINT_COST_VALUE_MAX];
    int k;
    for (k = from; k <= to; k++) {
        *field = pow(10.0, -(double)k);
        snprintf(v, sizeof v, "%.17g", *field);
        add_case(cases, n, v, *field, s, -1, 0);
    }
}

/* The settings of one knob, reference last. Returns the count: 0 for the
 * wavelengths knob of a scene that renders no spectrum (spectral false). */
static int knob_cases(enum glint_cost_knob knob, const struct glint_render_settings *base,
                      bool spectral, struct glint_cost_job *cases)
{
    struct glint_render_settings s = *base;
    char v[GLINT_COST_VALUE_MAX];
    int n = 0, k;
    switch (knob) {
    case GLINT_COST_DEPTH:
        s.threshold = 0.0;
        for (k = 0; k <= GLINT_COST_DEPTH_MAX; k++) {
            s.max_depth = k;
            snprintf(v, sizeof v, "%d", k);
            add_case(cases, &n, v, k, &s, -1, 0);
        }
        s.max_depth = GLINT_COST_DEPTH_REFERENCE;
        snprintf(v, sizeof v, "%d", GLINT_COST_DEPTH_REFERENCE);
        add_case(cases, &n, v, GLINT_COST_DEPTH_REFERENCE, &s, -1, 1);
        break;
    case GLINT_COST_THRESHOLD:
        s.max_depth = GLINT_COST_DEPTH_REFERENCE;
        add_powers(cases, &n, &s, &s.threshold, 1, 6);
        s.threshold = 0.0;
        add_case(cases, &n, "0", 0.0, &s, -1, 1);
        break;
    case GLINT_COST_FRESNEL:
        for (k = GLINT_FRESNEL_NONE; k <= GLINT_FRESNEL_EXACT; k++)
            add_case(cases, &n,
                     glint_names_name(fresnel_table, GLINT_NAMES_COUNT(fresnel_table), k, "?"),
                     NAN, &s, k, k == GLINT_FRESNEL_EXACT);
        break;
    case GLINT_COST_SPP:
        for (k = 1; k <= GLINT_COST_SPP_REFERENCE; k *= 4) {
            s.spp = k;
            snprintf(v, sizeof v, "%d", k);
            add_case(cases, &n, v, k, &s, -1, k == GLINT_COST_SPP_REFERENCE);
        }
        break;
    case GLINT_COST_BIAS:
        s.offset = GLINT_OFFSET_FIXED;
        add_powers(cases, &n, &s, &s.offset_eps, 2, 8);
        s.offset = GLINT_OFFSET_SCALED;
        add_case(cases, &n, "scaled", NAN, &s, -1, 1);
        break;
    case GLINT_COST_ARITHMETIC:
        /* exact Fresnel on every refractive material, so that both the compensated
         * cos_t and the compensated Fresnel equations are priced */
        s.arithmetic = GLINT_ARITHMETIC_PLAIN;
        add_case(cases, &n, "plain", NAN, &s, GLINT_FRESNEL_EXACT, 0);
        s.arithmetic = GLINT_ARITHMETIC_COMPENSATED;
        add_case(cases, &n, "compensated", NAN, &s, GLINT_FRESNEL_EXACT, 1);
        break;
    case GLINT_COST_POLARIZATION:
        /* exact Fresnel on every refractive material, as for arithmetic: the
         * Stokes path polarizes only through the exact s and p reflectances;
         * both in RGB (a Stokes render takes every index at the d line), so a
         * dispersive scene compares polarization, not the spectrum */
        s.dispersion = GLINT_DISPERSION_RGB;
        s.polarization = GLINT_POLARIZATION_AVERAGED;
        add_case(cases, &n, "averaged", NAN, &s, GLINT_FRESNEL_EXACT, 0);
        s.polarization = GLINT_POLARIZATION_STOKES;
        add_case(cases, &n, "stokes", NAN, &s, GLINT_FRESNEL_EXACT, 1);
        break;
    case GLINT_COST_WAVELENGTHS:
        if (!spectral) break;
        for (k = 0; k < (int)(sizeof wavelength_counts / sizeof wavelength_counts[0]); k++) {
            s.wavelengths = wavelength_counts[k];
            snprintf(v, sizeof v, "%d", s.wavelengths);
            add_case(cases, &n, v, s.wavelengths, &s, -1, 0);
        }
        s.wavelengths = GLINT_COST_WAVELENGTHS_REFERENCE;
        snprintf(v, sizeof v, "%d", s.wavelengths);
        add_case(cases, &n, v, s.wavelengths, &s, -1, 1);
        break;
    case GLINT_COST_BACKEND:
        /* the GLSL port in float and in double against the C tracer it mirrors */
        add_case(cases, &n, "glsl", NAN, &s, -1, 0);
        add_case(cases, &n, "glsl-fp64", NAN, &s, -1, 0);
        add_case(cases, &n, "c", NAN, &s, -1, 1);
        break;
    case GLINT_COST_KNOB_COUNT: break;
    }
    return n;
}

/* ---- settings rendered once ---------------------------------------------------- */

/* Knobs share settings: the depth knob's reference is the threshold knob's, depth
 * 5 at threshold 0 is spp 1 and the scaled bias, exact Fresnel is arithmetic's
 * compensated setting. A setting the study has rendered and timed already is
 * not rendered again: its row takes that render's times, rays and image (its
 * error against its own knob's reference is computed as for any row). What is
 * timed is the same render with the same settings, once instead of twice. */
struct study {
    const struct glint_scene *scene;
    const struct glint_cost_plan *plan;
    struct glint_progress *progress;
    struct glint_cost_row *rows;
    int same_as[GLINT_COST_ROWS_MAX]; /* an earlier-rendered job of the same render, or -1 */
    bool kept[GLINT_COST_ROWS_MAX];   /* a later job takes this job's image */
    struct glint_image images[GLINT_COST_ROWS_MAX]; /* the kept images */
};

/* The Fresnel override of a job as it acts: -1 when it changes no material. */
static int acting_fresnel(const struct glint_scene *scene, int fresnel)
{
    int k;
    if (fresnel < 0) return -1;
    for (k = 0; k < scene->material_count; k++)
        if (scene->materials[k].refract > 0.0 && (int)scene->materials[k].fresnel != fresnel)
            return fresnel;
    return -1;
}

/* Whether jobs a and b are one render: the C tracer, the same materials and
 * equal settings. */
static bool same_render(const struct glint_scene *scene, const struct glint_cost_job *a,
                        const struct glint_cost_job *b)
{
    if ((a->knob == GLINT_COST_BACKEND && strcmp(a->value, "c") != 0) ||
        (b->knob == GLINT_COST_BACKEND && strcmp(b->value, "c") != 0))
        return false;
    return acting_fresnel(scene, a->fresnel) == acting_fresnel(scene, b->fresnel) &&
           glint_render_settings_equal(&a->settings, &b->settings);
}

/* The jobs in the order the study renders them (knob by knob, each knob's
 * reference first), and for each the first one before it of the same render. */
static void study_plan_reuse(struct study *s)
{
    const struct glint_cost_plan *plan = s->plan;
    int order[GLINT_COST_ROWS_MAX], count = 0, first, n, k, a, b;
    for (first = 0; first < plan->count; first += n) {
        for (n = 1; first + n < plan->count && plan->jobs[first + n].knob == plan->jobs[first].knob;)
            n++;
        order[count++] = first + n - 1;
        for (k = first; k < first + n - 1; k++) order[count++] = k;
    }
    for (a = 0; a < count; a++) {
        s->same_as[order[a]] = -1;
        for (b = 0; b < a && s->same_as[order[a]] < 0; b++)
            if (s->same_as[order[b]] < 0 &&
                same_render(s->scene, &plan->jobs[order[a]], &plan->jobs[order[b]])) {
                s->same_as[order[a]] = order[b];
                s->kept[order[b]] = true;
            }
    }
}

/* Job j's row (all but its error), and in *use the image to compare: rendered
 * into *img (kept by s if a later job takes it), or an earlier render's. */
static glint_status study_job(struct study *s, int j, struct glint_image *img,
                              const struct glint_image **use, struct glint_error *err)
{
    const struct glint_cost_job *c = &s->plan->jobs[j];
    struct glint_cost_row *row = &s->rows[j];
    int i = s->same_as[j];
    glint_status st;
    if (i >= 0) {
        *row = s->rows[i];
        row->knob = c->knob;
        snprintf(row->value, sizeof row->value, "%s", c->value);
        row->numeric = c->numeric;
        row->is_reference = c->is_reference;
        glint_progress_add(s->progress, s->plan->opt.runs);
        *use = &s->images[i];
        return GLINT_OK;
    }
    st = run_timed(s->scene, s->plan, j, s->progress, img, row, err);
    *use = img;
    if (st == GLINT_OK && s->kept[j]) {
        s->images[j] = *img;
        memset(img, 0, sizeof *img);
        *use = &s->images[j];
    }
    return st;
}

/* Renders the settings jobs[first .. first + n - 1] of one knob (its reference,
 * the last, first, so each is compared on the fly) into rows[first ..]. */
static glint_status study_knob(struct study *s, int first, int n, struct glint_error *err)
{
    struct glint_image ref = {0}, img = {0};
    const struct glint_image *ref_use, *use;
    int k;
    glint_status st = study_job(s, first + n - 1, &ref, &ref_use, err);
    if (st != GLINT_OK) return st;
    glint_cost_row_error(ref_use, ref_use, &s->rows[first + n - 1]);
    for (k = first; k < first + n - 1 && st == GLINT_OK; k++) {
        st = study_job(s, k, &img, &use, err);
        if (st == GLINT_OK) glint_cost_row_error(ref_use, use, &s->rows[k]);
        glint_image_destroy(&img);
    }
    glint_image_destroy(&ref);
    return st;
}

/* ---- the study ----------------------------------------------------------------- */

/* The files are written into a staging directory in out_dir and renamed into
 * out_dir only when all of them are there, so a study that fails or is
 * interrupted (SIGINT, SIGTERM) while gnuplot draws leaves the previous files
 * as they were. */
static glint_status write_files(const char *out_dir, const struct glint_scene *scene,
                                unsigned knobs, struct glint_cost_results *res,
                                struct glint_error *err)
{
    char staging[GLINT_PATH_MAX + 32];
    struct glint_error ignored;
    glint_status st;
    snprintf(staging, sizeof staging, "%s/.glint-cost-XXXXXX", out_dir);
    if (mkdtemp(staging) == NULL)
        return glint_error_set(err, GLINT_EIO, "%s: cannot create a directory in it (%s).",
                               out_dir, strerror(errno));
    st = glint_cost_write_files(staging, scene, knobs, res, err);
    if (st == GLINT_OK) st = glint_interrupt_check("the cost study", err);
    if (st == GLINT_OK) st = glint_fileio_move_entries(staging, out_dir, err);
    glint_fileio_remove_tree(staging, &ignored);
    return st;
}

glint_status glint_cost_plan_make(const struct glint_scene *scene,
                                  const struct glint_cost_options *opt,
                                  struct glint_cost_plan *plan, struct glint_error *err)
{
    struct glint_render_settings base = scene->settings;
    struct glint_cost_options *o = &plan->opt;
    bool spectral;
    int k;

    memset(plan, 0, sizeof *plan);
    *o = *opt;
    if (o->width == 0) o->width = GLINT_COST_DEFAULT_WIDTH;
    if (o->height == 0) o->height = GLINT_COST_DEFAULT_HEIGHT;
    if (o->runs == 0) o->runs = GLINT_COST_DEFAULT_RUNS;
    if (o->knobs == 0) o->knobs = GLINT_COST_DEFAULT_KNOBS;
    if (o->width < 1 || o->height < 1 || o->runs < 1 || o->runs > GLINT_COST_RUNS_MAX || o->threads < 0 ||
        (o->knobs & ~GLINT_COST_ALL_KNOBS))
        return glint_error_set(err, GLINT_EINVALID,
                               "Invalid cost study options: size %d x %d, %d runs (1 to %d), "
                               "%d threads.",
                               o->width, o->height, o->runs, GLINT_COST_RUNS_MAX, o->threads);
    base.width = o->width;
    base.height = o->height;
    base.spp = 1;
    /* the wavelengths knob only where the scene renders a spectrum */
    spectral = base.dispersion == GLINT_DISPERSION_SPECTRAL &&
               base.polarization != GLINT_POLARIZATION_STOKES && glint_effects_dispersive(scene);
    for (k = 0; k < GLINT_COST_KNOB_COUNT; k++) {
        struct glint_cost_job cases[24];
        int n, c;
        if (!(o->knobs & (1u << k))) continue;
        n = knob_cases((enum glint_cost_knob)k, &base, spectral, cases);
        if (plan->count + n > GLINT_COST_ROWS_MAX)
            return glint_error_set(err, GLINT_EINVALID, "Too many settings in one cost study.");
        for (c = 0; c < n; c++) {
            cases[c].knob = (enum glint_cost_knob)k;
            plan->jobs[plan->count++] = cases[c];
        }
    }
    return GLINT_OK;
}

glint_status glint_cost_finish(const struct glint_scene *scene,
                               const struct glint_cost_plan *plan,
                               const struct glint_cost_row *rows, const char *out_dir,
                               struct glint_cost_results *res, struct glint_error *err)
{
    int k;
    for (k = 0; k < plan->count; k++) res->rows[k] = rows[k];
    res->count = plan->count;
    res->width = plan->opt.width;
    res->height = plan->opt.height;
    res->runs = plan->opt.runs;
    glint_cost_conclude(res);
    if (out_dir == NULL) return GLINT_OK;
    return write_files(out_dir, scene, plan->opt.knobs, res, err);
}

glint_status glint_cost_study(const struct glint_scene *scene,
                              const struct glint_cost_options *opt, const char *out_dir,
                              struct glint_cost_results *res, struct glint_error *err)
{
    struct glint_cost_plan *plan;
    struct glint_cost_row *rows;
    struct glint_progress progress;
    struct study *s;
    glint_status st;
    int first, n, k;

    memset(res, 0, sizeof *res);
    plan = malloc(sizeof *plan);
    rows = calloc(GLINT_COST_ROWS_MAX, sizeof *rows);
    s = calloc(1, sizeof *s);
    if (plan == NULL || rows == NULL || s == NULL) {
        free(plan);
        free(rows);
        free(s);
        return glint_error_set(err, GLINT_ENOMEM, "Not enough memory for a cost study.");
    }
    st = glint_cost_plan_make(scene, opt, plan, err);
    if (st == GLINT_OK && out_dir) st = glint_fileio_mkdirs(out_dir, err);
    if (st == GLINT_OK) {
        *s = (struct study){.scene = scene, .plan = plan, .progress = &progress, .rows = rows};
        study_plan_reuse(s);
        glint_progress_init(&progress, "cost", (long long)plan->count * plan->opt.runs,
                            plan->opt.progress);
        /* knob by knob: each knob's settings follow one another in the plan */
        for (first = 0; first < plan->count && st == GLINT_OK; first += n) {
            for (n = 1; first + n < plan->count && plan->jobs[first + n].knob == plan->jobs[first].knob;)
                n++;
            st = study_knob(s, first, n, err);
        }
        glint_progress_finish(&progress);
        for (k = 0; k < plan->count; k++) glint_image_destroy(&s->images[k]);
    }
    if (st == GLINT_OK) st = glint_cost_finish(scene, plan, rows, out_dir, res, err);
    free(s);
    free(rows);
    free(plan);
    return st;
}
