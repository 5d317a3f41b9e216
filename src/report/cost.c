/* glint cost study (cost.h): render every setting of every knob, time it, compare
 * it with the knob's reference, and write the CSV, plots and conclusions. */
#define _POSIX_C_SOURCE 200809L
#include "report/cost.h"

#include <errno.h>
#include <math.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>
#include <sys/stat.h>
#include <sys/types.h>
#include <time.h>
#include <unistd.h>

#include "render/render.h"
#include "report/plot.h"
#include "report/textbuf.h"
#include "util/fileio.h"

/* One 8-bit display level: the "visible difference" unit of the study. */
#define GLINT_COST_LEVEL (1.0 / 255.0)

/* The depth whose cost the depth conclusion compares with (course notes: deep
 * enough for every glass path of the course scenes); the reference is deeper. */
#define GLINT_COST_DEPTH_COMPARE 16
#define GLINT_COST_DEPTH_MAX 16
#define GLINT_COST_DEPTH_REFERENCE 32
#define GLINT_COST_SPP_REFERENCE 256

/* The depth conclusion's fallback when no depth converges (paths trapped by total
 * internal reflection can need more than 16 bounces): the first depth within 1/255
 * on 99 % of pixels, the usual "good enough" for a preview. */
#define GLINT_COST_NEAR_PERCENT 1.0

/* RMS errors of exactly 0 are drawn at this height on the log axis of the plots
 * (1e-9 is below any float32 difference of values near 1, ~6e-8). */
#define GLINT_COST_PLOT_FLOOR 1e-9

static const char *const knob_names[GLINT_COST_KNOB_COUNT] = {"depth", "threshold", "fresnel",
                                                              "spp", "bias"};

const char *glint_cost_knob_name(enum glint_cost_knob knob)
{
    return (unsigned)knob < GLINT_COST_KNOB_COUNT ? knob_names[knob] : "unknown";
}

void glint_cost_options_init(struct glint_cost_options *opt)
{
    memset(opt, 0, sizeof *opt);
    opt->width = GLINT_COST_DEFAULT_WIDTH;
    opt->height = GLINT_COST_DEFAULT_HEIGHT;
    opt->runs = GLINT_COST_DEFAULT_RUNS;
    opt->knobs = GLINT_COST_ALL_KNOBS;
}

/* ---- one setting ------------------------------------------------------------- */

/* What a setting changes: render settings, and the Fresnel mode of every
 * refractive material (fresnel < 0: the scene's own). */
struct cost_case {
    char value[GLINT_COST_VALUE_MAX];
    double numeric;
    struct glint_render_settings settings;
    int fresnel;
    int is_reference;
};

struct cost_run {
    const struct glint_scene *scene;
    const struct glint_cost_options *opt;
    int total, done; /* settings, for the progress line */
    int progress;
};

static double now_seconds(void)
{
    struct timespec ts;
    clock_gettime(CLOCK_MONOTONIC, &ts);
    return (double)ts.tv_sec + 1e-9 * (double)ts.tv_nsec;
}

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
        return glint_error_set(err, GLINT_EINVALID, "Not enough memory for a scene copy.");
    for (k = 0; k < scene->material_count; k++) {
        copy->materials[k] = scene->materials[k];
        if (copy->materials[k].refract > 0.0)
            copy->materials[k].fresnel = (enum glint_fresnel_mode)mode;
    }
    return GLINT_OK;
}

/* Renders one setting opt->runs times; keeps the last image in *img (caller
 * destroys) and fills the timing and ray fields of row. */
static glint_status run_case(struct cost_run *cr, const struct cost_case *c,
                             struct glint_image *img, struct glint_cost_row *row,
                             struct glint_error *err)
{
    struct glint_scene copy;
    const struct glint_scene *scene = cr->scene;
    struct glint_render_options ro;
    struct glint_stats stats;
    double times[64];
    int runs = cr->opt->runs < 64 ? cr->opt->runs : 64, r;
    glint_status st = GLINT_OK;

    if (c->fresnel >= 0) {
        st = fresnel_copy(cr->scene, c->fresnel, &copy, err);
        if (st != GLINT_OK) return st;
        scene = &copy;
    }
    if (cr->progress) {
        fprintf(stderr, "\rglint: cost: %-9s %-24s %3d/%d", knob_names[row->knob], c->value,
                cr->done + 1, cr->total);
        fflush(stderr);
    }
    glint_render_options_init(&ro, scene);
    ro.settings = c->settings;
    ro.threads = cr->opt->threads;
    img->rgb = NULL;
    for (r = 0; r < runs && st == GLINT_OK; r++) {
        double t0;
        glint_image_destroy(img);
        t0 = now_seconds();
        st = glint_render(scene, &ro, img, &stats, err);
        times[r] = now_seconds() - t0;
    }
    if (c->fresnel >= 0) free(copy.materials);
    if (st != GLINT_OK) return st;
    qsort(times, (size_t)runs, sizeof times[0], compare_doubles);
    row->seconds_min = times[0];
    row->seconds_max = times[runs - 1];
    row->seconds_median =
        runs % 2 ? times[runs / 2] : 0.5 * (times[runs / 2 - 1] + times[runs / 2]);
    row->rays = stats.primary + stats.shadow + stats.reflected + stats.refracted;
    row->rays_saved = stats.saved;
    snprintf(row->value, sizeof row->value, "%s", c->value);
    row->numeric = c->numeric;
    row->is_reference = c->is_reference;
    cr->done++;
    return GLINT_OK;
}

/* idiff's measures (cost.h) of img against ref. */
static void image_error(const struct glint_image *ref, const struct glint_image *img,
                        struct glint_cost_row *row)
{
    size_t n = (size_t)ref->width * (size_t)ref->height, p;
    double sum2 = 0.0, maxd = 0.0;
    long long over = 0;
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

static void add_case(struct cost_case *cases, int *n, const char *value, double numeric,
                     const struct glint_render_settings *s, int fresnel, int is_reference)
{
    struct cost_case *c = &cases[(*n)++];
    snprintf(c->value, sizeof c->value, "%s", value);
    c->numeric = numeric;
    c->settings = *s;
    c->fresnel = fresnel;
    c->is_reference = is_reference;
}

/* The settings of one knob, reference last. Returns the count. */
static int knob_cases(enum glint_cost_knob knob, const struct glint_render_settings *base,
                      struct cost_case *cases)
{
    static const char *const fresnel_names[] = {"none", "constant", "schlick", "schlick2",
                                                "exact"};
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
        for (k = 1; k <= 6; k++) {
            s.threshold = pow(10.0, -(double)k);
            snprintf(v, sizeof v, "%.17g", s.threshold);
            add_case(cases, &n, v, s.threshold, &s, -1, 0);
        }
        s.threshold = 0.0;
        add_case(cases, &n, "0", 0.0, &s, -1, 1);
        break;
    case GLINT_COST_FRESNEL:
        for (k = GLINT_FRESNEL_NONE; k <= GLINT_FRESNEL_EXACT; k++)
            add_case(cases, &n, fresnel_names[k], NAN, &s, k, k == GLINT_FRESNEL_EXACT);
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
        for (k = 2; k <= 8; k++) {
            s.offset_eps = pow(10.0, -(double)k);
            snprintf(v, sizeof v, "%.17g", s.offset_eps);
            add_case(cases, &n, v, s.offset_eps, &s, -1, 0);
        }
        s.offset = GLINT_OFFSET_SCALED;
        add_case(cases, &n, "scaled", NAN, &s, -1, 1);
        break;
    case GLINT_COST_KNOB_COUNT: break;
    }
    return n;
}

/* Renders a knob's settings (reference first, so each is compared on the fly)
 * and appends their rows. */
static glint_status study_knob(struct cost_run *cr, enum glint_cost_knob knob,
                               const struct glint_render_settings *base,
                               struct glint_cost_results *res, struct glint_error *err)
{
    struct cost_case cases[24];
    struct glint_image ref = {0}, img = {0};
    struct glint_cost_row ref_row;
    int n = knob_cases(knob, base, cases), k, first;
    glint_status st;
    if (res->count + n > GLINT_COST_ROWS_MAX)
        return glint_error_set(err, GLINT_EINVALID, "Too many settings in one cost study.");
    memset(&ref_row, 0, sizeof ref_row);
    ref_row.knob = knob;
    st = run_case(cr, &cases[n - 1], &ref, &ref_row, err);
    if (st != GLINT_OK) return st;
    image_error(&ref, &ref, &ref_row);
    first = res->count;
    for (k = 0; k < n - 1; k++) {
        struct glint_cost_row *row = &res->rows[res->count];
        memset(row, 0, sizeof *row);
        row->knob = knob;
        st = run_case(cr, &cases[k], &img, row, err);
        if (st != GLINT_OK) break;
        image_error(&ref, &img, row);
        glint_image_destroy(&img);
        res->count++;
    }
    glint_image_destroy(&img);
    glint_image_destroy(&ref);
    if (st != GLINT_OK) {
        res->count = first;
        return st;
    }
    res->rows[res->count++] = ref_row;
    return GLINT_OK;
}

/* ---- conclusions --------------------------------------------------------------- */

static const struct glint_cost_row *find_row(const struct glint_cost_results *res,
                                             enum glint_cost_knob knob, const char *value)
{
    int k;
    for (k = 0; k < res->count; k++)
        if (res->rows[k].knob == knob && (value == NULL ? res->rows[k].is_reference
                                                        : !strcmp(res->rows[k].value, value)))
            return &res->rows[k];
    return NULL;
}

static int converged(const struct glint_cost_row *r)
{
    return r->pixels_over_percent <= GLINT_COST_CONVERGED_PERCENT;
}

static double pct(double a, double b)
{
    return b > 0.0 ? 100.0 * a / b : 0.0;
}

static void conclude_depth(const struct glint_cost_results *res, char *out, size_t size)
{
    const struct glint_cost_row *ref = find_row(res, GLINT_COST_DEPTH, NULL), *best = NULL;
    const struct glint_cost_row *cmp, *zero = find_row(res, GLINT_COST_DEPTH, "0");
    char v[16];
    int k;
    snprintf(v, sizeof v, "%d", GLINT_COST_DEPTH_COMPARE);
    cmp = find_row(res, GLINT_COST_DEPTH, v);
    for (k = 0; k < res->count && !best; k++)
        if (res->rows[k].knob == GLINT_COST_DEPTH && !res->rows[k].is_reference &&
            converged(&res->rows[k]))
            best = &res->rows[k];
    if (!ref || !cmp || !zero) return;
    if (!best) {
        const struct glint_cost_row *near = NULL;
        size_t used;
        for (k = 0; k < res->count && !near; k++)
            if (res->rows[k].knob == GLINT_COST_DEPTH && !res->rows[k].is_reference &&
                res->rows[k].pixels_over_percent <= GLINT_COST_NEAR_PERCENT)
                near = &res->rows[k];
        used = (size_t)snprintf(out, size,
                                "no depth up to %d is within 1/255 of converged (depth %s) on "
                                "%.4g %% of pixels; depth %d still differs on %.4g %% of pixels "
                                "(max error %.3g)",
                                GLINT_COST_DEPTH_MAX, ref->value,
                                100.0 - GLINT_COST_CONVERGED_PERCENT, GLINT_COST_DEPTH_COMPARE,
                                cmp->pixels_over_percent, cmp->max_error);
        if (near && used < size)
            snprintf(out + used, size - used,
                     "; depth %s is within 1/255 on %.4g %% of pixels at %.3g %% of the time "
                     "(%.3g %% of the rays) of depth %d",
                     near->value, 100.0 - near->pixels_over_percent,
                     pct(near->seconds_median, cmp->seconds_median),
                     pct((double)near->rays, (double)cmp->rays), GLINT_COST_DEPTH_COMPARE);
        return;
    }
    snprintf(out, size,
             "depth %s is within 1/255 of converged (depth %s) on %.4g %% of pixels at %.3g %% "
             "of the time (%.3g %% of the rays) of depth %d; depth 0 is off on %.4g %% of pixels",
             best->value, ref->value, 100.0 - best->pixels_over_percent,
             pct(best->seconds_median, cmp->seconds_median),
             pct((double)best->rays, (double)cmp->rays), GLINT_COST_DEPTH_COMPARE,
             zero->pixels_over_percent);
}

static void conclude_threshold(const struct glint_cost_results *res, char *out, size_t size)
{
    const struct glint_cost_row *ref = find_row(res, GLINT_COST_THRESHOLD, NULL), *best = NULL;
    int k;
    if (!ref) return;
    /* rows run from the largest threshold down: the first converged is the cheapest */
    for (k = 0; k < res->count && !best; k++)
        if (res->rows[k].knob == GLINT_COST_THRESHOLD && !res->rows[k].is_reference &&
            converged(&res->rows[k]))
            best = &res->rows[k];
    if (!best) {
        snprintf(out, size,
                 "no adaptive threshold down to 1e-6 is within 1/255 of the fixed depth-%d "
                 "render on %.4g %% of pixels",
                 GLINT_COST_DEPTH_REFERENCE, 100.0 - GLINT_COST_CONVERGED_PERCENT);
        return;
    }
    snprintf(out, size,
             "threshold %g is within 1/255 of the fixed depth-%d render on %.4g %% of pixels, "
             "saves %llu branches and traces %.3g %% of its rays in %.3g %% of its time",
             best->numeric, GLINT_COST_DEPTH_REFERENCE, 100.0 - best->pixels_over_percent,
             (unsigned long long)best->rays_saved, pct((double)best->rays, (double)ref->rays),
             pct(best->seconds_median, ref->seconds_median));
}

static void conclude_fresnel(const struct glint_cost_results *res, char *out, size_t size)
{
    const struct glint_cost_row *ref = find_row(res, GLINT_COST_FRESNEL, NULL);
    const struct glint_cost_row *cheapest = NULL;
    size_t used = 0;
    int k;
    if (!ref) return;
    for (k = 0; k < res->count; k++) {
        const struct glint_cost_row *r = &res->rows[k];
        if (r->knob != GLINT_COST_FRESNEL || r->is_reference || !converged(r)) continue;
        if (!cheapest || r->seconds_median < cheapest->seconds_median) cheapest = r;
    }
    if (cheapest)
        used += (size_t)snprintf(out, size,
                                 "%s is within 1/255 of exact Fresnel on %.4g %% of pixels at "
                                 "%.3g %% of its time;",
                                 cheapest->value, 100.0 - cheapest->pixels_over_percent,
                                 pct(cheapest->seconds_median, ref->seconds_median));
    else
        used += (size_t)snprintf(out, size,
                                 "no approximation is within 1/255 of exact Fresnel on %.4g %% "
                                 "of pixels;",
                                 100.0 - GLINT_COST_CONVERGED_PERCENT);
    for (k = 0; k < res->count && used < size; k++) {
        const struct glint_cost_row *r = &res->rows[k];
        if (r->knob != GLINT_COST_FRESNEL || r->is_reference) continue;
        used += (size_t)snprintf(out + used, size - used, " %s: %.3g %% of pixels off, max %.3g;",
                                 r->value, r->pixels_over_percent, r->max_error);
    }
    if (used > 0 && used < size && out[used - 1] == ';') out[used - 1] = '\0';
}

static void conclude_spp(const struct glint_cost_results *res, char *out, size_t size)
{
    const struct glint_cost_row *ref = find_row(res, GLINT_COST_SPP, NULL), *best = NULL;
    const struct glint_cost_row *one = find_row(res, GLINT_COST_SPP, "1");
    int k;
    if (!ref || !one) return;
    for (k = 0; k < res->count && !best; k++)
        if (res->rows[k].knob == GLINT_COST_SPP && !res->rows[k].is_reference &&
            converged(&res->rows[k]))
            best = &res->rows[k];
    if (best)
        snprintf(out, size,
                 "%s spp is within 1/255 of %s spp on %.4g %% of pixels at %.3g %% of its time; "
                 "1 spp is off on %.4g %% of pixels (RMS %.3g)",
                 best->value, ref->value, 100.0 - best->pixels_over_percent,
                 pct(best->seconds_median, ref->seconds_median), one->pixels_over_percent,
                 one->rms_error);
    else
        snprintf(out, size,
                 "no sample count below %s spp is within 1/255 of it on %.4g %% of pixels; "
                 "1 spp is off on %.4g %% of pixels (RMS %.3g)",
                 ref->value, 100.0 - GLINT_COST_CONVERGED_PERCENT, one->pixels_over_percent,
                 one->rms_error);
}

static void conclude_bias(const struct glint_cost_results *res, char *out, size_t size)
{
    const struct glint_cost_row *best = NULL;
    size_t used;
    int k;
    for (k = 0; k < res->count; k++) {
        const struct glint_cost_row *r = &res->rows[k];
        if (r->knob != GLINT_COST_BIAS || r->is_reference) continue;
        if (!best || r->pixels_over < best->pixels_over) best = r;
    }
    if (!best) return;
    used = (size_t)snprintf(out, size,
                            "the fixed bias closest to the scaled offset is %g (%lld pixels "
                            "differ by more than 1/255); pixels off (displaced shadows and "
                            "refractions for large biases, acne for small ones) per bias:",
                            best->numeric, best->pixels_over);
    for (k = 0; k < res->count && used < size; k++) {
        const struct glint_cost_row *r = &res->rows[k];
        if (r->knob != GLINT_COST_BIAS || r->is_reference) continue;
        used += (size_t)snprintf(out + used, size - used, " %g: %lld,", r->numeric,
                                 r->pixels_over);
    }
    if (used > 0 && used < size && out[used - 1] == ',') out[used - 1] = '\0';
}

static void conclude(struct glint_cost_results *res)
{
    conclude_depth(res, res->conclusions[GLINT_COST_DEPTH], GLINT_COST_CONCLUSION_MAX);
    conclude_threshold(res, res->conclusions[GLINT_COST_THRESHOLD], GLINT_COST_CONCLUSION_MAX);
    conclude_fresnel(res, res->conclusions[GLINT_COST_FRESNEL], GLINT_COST_CONCLUSION_MAX);
    conclude_spp(res, res->conclusions[GLINT_COST_SPP], GLINT_COST_CONCLUSION_MAX);
    conclude_bias(res, res->conclusions[GLINT_COST_BIAS], GLINT_COST_CONCLUSION_MAX);
}

/* ---- files --------------------------------------------------------------------- */

/* Opens a temporary file beside path for writing (committed by close_commit). */
static FILE *open_temp(const char *path, char *tmp, size_t tmp_size, struct glint_error *err)
{
    FILE *f;
    if (glint_fileio_temp_path(path, tmp, tmp_size, err) != GLINT_OK) return NULL;
    f = fopen(tmp, "w");
    if (f == NULL)
        glint_error_set(err, GLINT_EIO, "Cannot write %s: %s.", tmp, strerror(errno));
    return f;
}

static glint_status close_commit(FILE *f, const char *tmp, const char *path,
                                 struct glint_error *err)
{
    int bad = ferror(f);
    if (fclose(f) != 0 || bad) {
        remove(tmp);
        return glint_error_set(err, GLINT_EIO, "Cannot write %s.", path);
    }
    return glint_fileio_commit(tmp, path, err);
}

static void print_number(FILE *f, double v)
{
    fprintf(f, "%.17g", v);
}

static glint_status write_csv(const char *dir, const struct glint_cost_results *res,
                              struct glint_error *err)
{
    char path[GLINT_PATH_MAX], tmp[GLINT_PATH_MAX];
    FILE *f;
    int k;
    snprintf(path, sizeof path, "%s/cost.csv", dir);
    if (!(f = open_temp(path, tmp, sizeof tmp, err))) return err->status;
    fprintf(f, "knob,value,seconds_median,seconds_min,seconds_max,rays,rms_error,max_error,"
               "psnr_db,pixels_over_1_255\n");
    for (k = 0; k < res->count; k++) {
        const struct glint_cost_row *r = &res->rows[k];
        fprintf(f, "%s,%s,", knob_names[r->knob], r->value);
        print_number(f, r->seconds_median);
        fputc(',', f);
        print_number(f, r->seconds_min);
        fputc(',', f);
        print_number(f, r->seconds_max);
        fprintf(f, ",%llu,", (unsigned long long)r->rays);
        print_number(f, r->rms_error);
        fputc(',', f);
        print_number(f, r->max_error);
        fputc(',', f);
        print_number(f, r->psnr_db);
        fputc(',', f);
        print_number(f, r->pixels_over_percent);
        fputc('\n', f);
    }
    return close_commit(f, tmp, path, err);
}

static void json_string(FILE *f, const char *s)
{
    fputc('"', f);
    for (; *s; s++) {
        unsigned char ch = (unsigned char)*s;
        if (ch == '"' || ch == '\\')
            fprintf(f, "\\%c", ch);
        else if (ch < 0x20)
            fprintf(f, "\\u%04x", ch);
        else
            fputc(ch, f);
    }
    fputc('"', f);
}

static void json_number(FILE *f, double v)
{
    if (isfinite(v))
        fprintf(f, "%.17g", v);
    else
        fputs("null", f); /* JSON has no infinity (psnr of identical images) */
}

static glint_status write_conclusions(const char *dir, const struct glint_scene *scene,
                                      const struct glint_cost_results *res,
                                      struct glint_error *err)
{
    char path[GLINT_PATH_MAX], tmp[GLINT_PATH_MAX];
    FILE *f;
    int k, first = 1;
    glint_status st;
    snprintf(path, sizeof path, "%s/conclusions.txt", dir);
    if (!(f = open_temp(path, tmp, sizeof tmp, err))) return err->status;
    for (k = 0; k < GLINT_COST_KNOB_COUNT; k++)
        if (res->conclusions[k][0]) fprintf(f, "%s: %s\n", knob_names[k], res->conclusions[k]);
    st = close_commit(f, tmp, path, err);
    if (st != GLINT_OK) return st;

    snprintf(path, sizeof path, "%s/conclusions.json", dir);
    if (!(f = open_temp(path, tmp, sizeof tmp, err))) return err->status;
    fputs("{\n  \"scene\": ", f);
    json_string(f, scene->path);
    fprintf(f, ",\n  \"width\": %d,\n  \"height\": %d,\n  \"runs\": %d,\n", res->width,
            res->height, res->runs);
    fprintf(f, "  \"converged_percent\": %.17g,\n  \"conclusions\": {", 100.0 -
            GLINT_COST_CONVERGED_PERCENT);
    for (k = 0; k < GLINT_COST_KNOB_COUNT; k++) {
        if (!res->conclusions[k][0]) continue;
        fprintf(f, "%s\n    ", first ? "" : ",");
        json_string(f, knob_names[k]);
        fputs(": ", f);
        json_string(f, res->conclusions[k]);
        first = 0;
    }
    fputs("\n  },\n  \"rows\": [", f);
    for (k = 0; k < res->count; k++) {
        const struct glint_cost_row *r = &res->rows[k];
        fprintf(f, "%s\n    {\"knob\": \"%s\", \"value\": ", k ? "," : "", knob_names[r->knob]);
        json_string(f, r->value);
        fprintf(f, ", \"reference\": %s, \"seconds_median\": ", r->is_reference ? "true" : "false");
        json_number(f, r->seconds_median);
        fputs(", \"seconds_min\": ", f);
        json_number(f, r->seconds_min);
        fputs(", \"seconds_max\": ", f);
        json_number(f, r->seconds_max);
        fprintf(f, ", \"rays\": %llu, \"rays_saved\": %llu, \"rms_error\": ",
                (unsigned long long)r->rays, (unsigned long long)r->rays_saved);
        json_number(f, r->rms_error);
        fputs(", \"max_error\": ", f);
        json_number(f, r->max_error);
        fputs(", \"psnr_db\": ", f);
        json_number(f, r->psnr_db);
        fprintf(f, ", \"pixels_over_1_255\": %lld, \"pixels_over_1_255_percent\": ",
                r->pixels_over);
        json_number(f, r->pixels_over_percent);
        fputc('}', f);
    }
    fputs("\n  ]\n}\n", f);
    return close_commit(f, tmp, path, err);
}

/* Draws cost_<knob>.svg with gnuplot (report/plot.h) and keeps the script that
 * draws it as cost_<knob>.gp (data inline; `gnuplot cost_<knob>.gp` in dir redraws
 * it). A missing or failing gnuplot is reported in res->warning. */
static glint_status write_plot(const char *dir, enum glint_cost_knob knob,
                               struct glint_cost_results *res, struct glint_error *err)
{
    static const char *const titles[GLINT_COST_KNOB_COUNT] = {
        "recursion depth (reference: depth 32)",
        "adaptive threshold (reference: fixed depth 32)",
        "Fresnel model (reference: exact)",
        "samples per pixel (reference: 256)",
        "fixed shadow/secondary-ray bias (reference: scaled offset)"};
    double x[GLINT_COST_ROWS_MAX], y[GLINT_COST_ROWS_MAX];
    const char *labels[GLINT_COST_ROWS_MAX];
    char path[GLINT_PATH_MAX], svg[64], title[256], ylabel[96];
    struct glint_plot p;
    struct glint_textbuf script;
    struct glint_error plot_err;
    glint_status st;
    int k, n = 0;
    for (k = 0; k < res->count; k++) {
        const struct glint_cost_row *r = &res->rows[k];
        if (r->knob != knob) continue;
        x[n] = r->seconds_median;
        y[n] = r->rms_error > 0.0 ? r->rms_error : GLINT_COST_PLOT_FLOOR;
        labels[n] = r->value;
        n++;
    }
    snprintf(title, sizeof title, "%s, %d x %d, median of %d runs", titles[knob], res->width,
             res->height, res->runs);
    snprintf(ylabel, sizeof ylabel, "RMS error (linear; exact = %g)", GLINT_COST_PLOT_FLOOR);
    memset(&p, 0, sizeof p);
    p.title = title;
    p.xlabel = "render time (s, median)";
    p.ylabel = ylabel;
    p.xauto = p.yauto = 1;
    p.logy = 1;
    p.key = GLINT_PLOT_KEY_NONE;
    p.width = 720;
    p.height = 480;
    p.nseries = 1;
    p.series[0].label = glint_cost_knob_name(knob);
    p.series[0].x = x;
    p.series[0].y = y;
    p.series[0].n = n;
    p.series[0].color = "#1f77b4";
    p.series[0].points = 1;
    p.series[0].point_labels = labels;

    /* the kept script names the SVG relative to dir, where it is meant to be run */
    snprintf(svg, sizeof svg, "cost_%s.svg", knob_names[knob]);
    snprintf(path, sizeof path, "%s/cost_%s.gp", dir, knob_names[knob]);
    glint_textbuf_init(&script);
    glint_textbuf_printf(&script, "# glint cost study: RMS error against median render time, %s\n",
                         titles[knob]);
    st = glint_plot_script(&script, &p, svg, err);
    if (st == GLINT_OK) st = glint_textbuf_write(&script, path, err);
    glint_textbuf_free(&script);
    if (st != GLINT_OK) return st;

    snprintf(path, sizeof path, "%s/%s", dir, svg);
    if (glint_plot_write_svg(path, &p, &plot_err) != GLINT_OK)
        snprintf(res->warning, sizeof res->warning, "%.1500s The script is %.400s/cost_%s.gp.",
                 plot_err.message, dir, knob_names[knob]);
    return GLINT_OK;
}

static glint_status make_dir(const char *dir, struct glint_error *err)
{
    struct stat sb;
    if (mkdir(dir, 0777) != 0 && errno != EEXIST)
        return glint_error_set(err, GLINT_EIO, "Cannot create the directory %s: %s.", dir,
                               strerror(errno));
    if (stat(dir, &sb) != 0 || !S_ISDIR(sb.st_mode))
        return glint_error_set(err, GLINT_EIO, "%s is not a directory.", dir);
    if (access(dir, W_OK) != 0)
        return glint_error_set(err, GLINT_EIO, "The directory %s is not writable.", dir);
    return GLINT_OK;
}

/* ---- the study ----------------------------------------------------------------- */

glint_status glint_cost_study(const struct glint_scene *scene,
                              const struct glint_cost_options *opt, const char *out_dir,
                              struct glint_cost_results *res, struct glint_error *err)
{
    struct glint_render_settings base = scene->settings;
    struct glint_cost_options o = *opt;
    struct cost_run cr;
    struct cost_case scratch[24];
    glint_status st;
    int k;

    memset(res, 0, sizeof *res);
    if (o.width == 0) o.width = GLINT_COST_DEFAULT_WIDTH;
    if (o.height == 0) o.height = GLINT_COST_DEFAULT_HEIGHT;
    if (o.runs == 0) o.runs = GLINT_COST_DEFAULT_RUNS;
    if (o.knobs == 0) o.knobs = GLINT_COST_ALL_KNOBS;
    if (o.width < 1 || o.height < 1 || o.runs < 1 || o.runs > 64 || o.threads < 0 ||
        (o.knobs & ~GLINT_COST_ALL_KNOBS))
        return glint_error_set(err, GLINT_EINVALID,
                               "Invalid cost study options: size %d x %d, %d runs (1 to 64), "
                               "%d threads.",
                               o.width, o.height, o.runs, o.threads);
    if (out_dir) {
        st = make_dir(out_dir, err);
        if (st != GLINT_OK) return st;
    }
    base.width = o.width;
    base.height = o.height;
    base.spp = 1;
    res->width = o.width;
    res->height = o.height;
    res->runs = o.runs;

    cr.scene = scene;
    cr.opt = &o;
    cr.done = 0;
    cr.total = 0;
    cr.progress = o.progress && isatty(STDERR_FILENO);
    for (k = 0; k < GLINT_COST_KNOB_COUNT; k++)
        if (o.knobs & (1u << k)) cr.total += knob_cases((enum glint_cost_knob)k, &base, scratch);

    for (k = 0; k < GLINT_COST_KNOB_COUNT; k++) {
        if (!(o.knobs & (1u << k))) continue;
        st = study_knob(&cr, (enum glint_cost_knob)k, &base, res, err);
        if (st != GLINT_OK) {
            if (cr.progress) fputc('\n', stderr);
            return st;
        }
    }
    if (cr.progress) fputc('\n', stderr);
    conclude(res);
    if (out_dir == NULL) return GLINT_OK;
    st = write_csv(out_dir, res, err);
    if (st == GLINT_OK) st = write_conclusions(out_dir, scene, res, err);
    for (k = 0; k < GLINT_COST_KNOB_COUNT && st == GLINT_OK; k++)
        if (o.knobs & (1u << k)) st = write_plot(out_dir, (enum glint_cost_knob)k, res, err);
    return st;
}
