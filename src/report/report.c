/* glint report: the pipeline. Per scene: render with glint, get the POV-Ray
 * render (fresh, or the committed reference when its .pov is still what the
 * exporter writes), compare on linear values against the scene's thresholds,
 * write the heat maps and measure each exporter deviation on the pixels it can
 * touch. Then the validation suites, the optics curves and the three documents
 * (report_write.c). */
#define _POSIX_C_SOURCE 200809L
#include "report/report.h"

#include <dirent.h>
#include <errno.h>
#include <glob.h>
#include <math.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>
#include <sys/stat.h>
#include <time.h>
#include <unistd.h>

#include "image/compare.h"
#include "image/image_io.h"
#include "povray/export.h"
#include "povray/run.h"
#include "render/render.h"
#include "render/raytree.h"
#include "report/report_internal.h"
#include "report/polar.h"
#include "report/spd.h"
#include "scene/effects.h"
#include "scene/scene.h"
#include "study/cost.h"
#include "util/clock.h"
#include "util/fileio.h"
#include "util/interrupt.h"
#include "util/json.h"
#include "util/progress.h"

/* Default pass criteria (also povray_refs/thresholds.txt's `default` line):
 * 1/255 is one step of an 8-bit display, so a pixel within it looks the same;
 * 99.9 % within leaves room for silhouette and shadow-edge pixels only, where
 * glint's origin offset and POV-Ray's hit-distance cut-offs can put a ray on
 * either side of an edge; 0.02 (5 display steps) is a visible difference, and
 * 0.01 % of the pixels over it is a few isolated edge pixels at most. */
#define REPORT_WITHIN_ERROR (1.0 / 255.0)
#define REPORT_MIN_WITHIN 99.9
#define REPORT_OVER_ERROR 0.02
#define REPORT_MAX_OVER 0.01
/* Percentages in the thresholds file are decimal fractions that doubles do not
 * hold exactly (99.9); a measured percentage this close to the limit counts as
 * on it. 1e-9 percent is far below one pixel of any image glint can allocate. */
#define REPORT_PERCENT_SLACK 1e-9

static const struct glint_report_thresholds default_thresholds = {
    .within_error = REPORT_WITHIN_ERROR,
    .min_within = REPORT_MIN_WITHIN,
    .over_error = REPORT_OVER_ERROR,
    .max_over = REPORT_MAX_OVER,
    .source = "built-in default",
};

void glint_report_thresholds_default(struct glint_report_thresholds *t)
{
    *t = default_thresholds;
}

glint_status glint_report_thresholds_load(const char *path, const char *name,
                                          struct glint_report_thresholds *t, int *found,
                                          struct glint_error *err)
{
    char *text = NULL, *line, *next;
    size_t len = 0;
    int lineno = 0, have_default = 0, have_scene = 0;
    struct glint_report_thresholds def, mine;
    struct stat stt;

    glint_report_thresholds_default(t);
    def = mine = *t;
    if (found) *found = 0;
    if (path == NULL || stat(path, &stt) != 0) return GLINT_OK;
    if (glint_fileio_read_all(path, &text, &len, err) != GLINT_OK) return err->status;
    for (line = text; line != NULL; line = next) {
        char *hash, key[128], extra[8];
        const char *reason = "";
        double within, over;
        int n;
        next = strchr(line, '\n');
        if (next != NULL) *next++ = '\0';
        lineno++;
        hash = strchr(line, '#');
        if (hash) {
            *hash = '\0';
            reason = hash + 1;
            while (*reason == ' ') reason++;
        }
        n = sscanf(line, "%127s %lf %lf %7s", key, &within, &over, extra);
        if (n <= 0) continue; /* blank or comment-only */
        if (n != 3 || !(within >= 0.0 && within <= 100.0) || !(over >= 0.0 && over <= 100.0)) {
            free(text);
            return glint_error_set(err, GLINT_EINVALID,
                                   "%s:%d: expected 'SCENE MIN_WITHIN MAX_OVER # reason' with "
                                   "two percentages in [0, 100].",
                                   path, lineno);
        }
        if (strcmp(key, "default") == 0) {
            def.min_within = within;
            def.max_over = over;
            snprintf(def.source, sizeof def.source, "%s: default", path);
            snprintf(def.reason, sizeof def.reason, "%s", reason);
            have_default = 1;
        } else if (strcmp(key, name) == 0) {
            mine.min_within = within;
            mine.max_over = over;
            snprintf(mine.source, sizeof mine.source, "%s: %s", path, name);
            snprintf(mine.reason, sizeof mine.reason, "%s", reason);
            have_scene = 1;
        }
    }
    free(text);
    if (have_scene)
        *t = mine;
    else if (have_default)
        *t = def;
    if (found) *found = have_scene || have_default;
    return GLINT_OK;
}

void glint_report_options_init(struct glint_report_options *opt)
{
    memset(opt, 0, sizeof *opt);
    opt->scenes_dir = "scenes";
}

int glint_report_exit_code(const struct glint_report_outcome *o)
{
    if (o->worst_error != GLINT_OK) return (int)o->worst_error;
    if (o->scenes_failed > 0 || o->suites_failed > 0) return 1;
    return 0;
}

static int is_dir(const char *path)
{
    struct stat st;
    return stat(path, &st) == 0 && S_ISDIR(st.st_mode);
}

static glint_status copy_file(const char *from, const char *to, struct glint_error *err)
{
    char *data = NULL;
    size_t len = 0;
    glint_status st = glint_fileio_read_all(from, &data, &len, err);
    if (st == GLINT_OK) st = glint_fileio_write_atomic(to, data, len, err);
    free(data);
    return st;
}

/* ---- the committed reference's statistics (povray_refs/manifest.json) ---- */

/* The manifest's entry whose "pov" ends in /NAME.pov, or NULL. */
static const json_t *manifest_entry(const json_t *root, const char *name)
{
    const json_t *scenes = json_object_get(root, "scenes"), *e;
    size_t k, n = strlen(name);
    json_array_foreach(scenes, k, e) {
        const char *pov = json_string_value(json_object_get(e, "pov"));
        size_t len = pov ? strlen(pov) : 0;
        if (len >= n + 5 && strcmp(pov + len - 4, ".pov") == 0 &&
            strncmp(pov + len - 4 - n, name, n) == 0 &&
            (len == n + 4 || pov[len - 5 - n] == '/'))
            return e;
    }
    return NULL;
}

/* Fills the statistics of scene `name` from the manifest the reference
 * generator wrote next to the renders; 0 if the entry was found. A number the
 * entry lacks stays 0. */
static int manifest_stats(const char *refs_dir, const char *name, struct glint_povray_stats *ps,
                          char *version, size_t version_size)
{
    char path[GLINT_REPORT_PATH_MAX + 96];
    json_t *root = NULL;
    const json_t *e, *st;
    const char *v;
    struct glint_error err;
    snprintf(path, sizeof path, "%s/manifest.json", refs_dir);
    if (glint_json_read_file(path, &root, &err) != GLINT_OK) return -1;
    if ((e = manifest_entry(root, name)) == NULL) {
        json_decref(root);
        return -1;
    }
    st = json_object_get(e, "stats");
    ps->parse_seconds = glint_json_get_number(e, "parse_seconds", 0.0);
    ps->trace_seconds = glint_json_get_number(e, "render_seconds", 0.0);
    ps->wall_seconds = glint_json_get_number(e, "wall_seconds", 0.0);
    ps->pixels = (uint64_t)glint_json_get_number(st, "pixels", 0.0);
    ps->rays = (uint64_t)glint_json_get_number(st, "rays", 0.0);
    ps->saved = (uint64_t)glint_json_get_number(st, "saved", 0.0);
    ps->max_level = (int)glint_json_get_number(st, "max_level", 0.0);
    ps->max_level_limit = (int)glint_json_get_number(st, "max_level_limit", 0.0);
    ps->shadow_tests = (uint64_t)glint_json_get_number(st, "shadow_tests", 0.0);
    ps->shadow_succeeded = (uint64_t)glint_json_get_number(st, "shadow_succeeded", 0.0);
    ps->reflected = (uint64_t)glint_json_get_number(st, "reflected", 0.0);
    ps->refracted = (uint64_t)glint_json_get_number(st, "refracted", 0.0);
    ps->transmitted = (uint64_t)glint_json_get_number(st, "transmitted", 0.0);
    if ((v = json_string_value(json_object_get(e, "povray_version"))) != NULL)
        snprintf(version, version_size, "%s", v);
    json_decref(root);
    return 0;
}

/* ---- one scene ---- */

/* Pixel error: the largest channel difference (as the thresholds define it). */
static float *pixel_errors(const struct glint_image *a, const struct glint_image *b)
{
    size_t n = (size_t)a->width * (size_t)a->height, i;
    float *e = malloc(n * sizeof *e);
    if (e == NULL) return NULL;
    for (i = 0; i < n; i++) {
        float m = 0.0f;
        int c;
        for (c = 0; c < 3; c++) {
            float d = fabsf(a->rgb[3 * i + (size_t)c] - b->rgb[3 * i + (size_t)c]);
            if (!(d <= m)) m = d; /* a NaN difference wins, as it fails the scene */
        }
        e[i] = m;
    }
    return e;
}

static void measure_deviations(struct glint_report_scene *s, const struct glint_scene *scene,
                               const struct glint_render_settings *settings, const float *e,
                               int threads)
{
    uint64_t *mask = NULL;
    size_t n = (size_t)settings->width * (size_t)settings->height, p;
    int k, need_mask = 0;
    struct glint_error err;
    for (k = 0; k < s->dev_count; k++)
        if (s->devs[k].dev.object >= 0) need_mask = 1;
    if (need_mask && glint_raytree_footprints(scene, settings, threads, &mask, &err) != GLINT_OK)
        mask = NULL; /* the deviations are then reported as not measured */
    for (k = 0; k < s->dev_count; k++) {
        struct glint_report_deviation *d = &s->devs[k];
        int o = d->dev.object;
        long long count = 0, over = 0;
        double sum = 0.0, mx = 0.0;
        if (o >= GLINT_RAYTREE_FOOTPRINT_OBJECTS || (o >= 0 && mask == NULL)) {
            d->pixels = -1; /* not measured */
            continue;
        }
        for (p = 0; p < n; p++) {
            double v;
            if (o >= 0 && !(mask[p] & ((uint64_t)1 << o))) continue;
            v = (double)e[p];
            count++;
            sum += v;
            if (!(v <= mx)) mx = v;
            if (!(v <= s->thr.within_error)) over++;
        }
        d->pixels = count;
        d->max_error = mx;
        d->mean_error = count ? sum / (double)count : 0.0;
        d->over_percent = count ? 100.0 * (double)over / (double)count : 0.0;
    }
    free(mask);
}

/* The cost study of the scene (study/cost.h) into dir, at the report's size and
 * threads; what happened goes to s->cost_note (a failed study does not fail the
 * scene: the comparison with POV-Ray stands on its own). */
static void run_cost(struct glint_report_scene *s, const struct glint_scene *scene,
                     const struct glint_report_options *opt, const char *dir)
{
    struct glint_cost_options co;
    struct glint_cost_results *res = malloc(sizeof *res);
    struct glint_error err;
    glint_error_clear(&err);
    if (res == NULL) {
        snprintf(s->cost_note, sizeof s->cost_note, "Out of memory for the cost study.");
        return;
    }
    glint_cost_options_init(&co);
    if (opt->width > 0 && opt->height > 0) {
        co.width = opt->width;
        co.height = opt->height;
    }
    co.threads = opt->threads;
    if (glint_cost_study(scene, &co, dir, res, &err) != GLINT_OK)
        snprintf(s->cost_note, sizeof s->cost_note, "The cost study failed: %.1900s", err.message);
    else
        snprintf(s->cost_note, sizeof s->cost_note,
                 "The cost study ran now: %d settings at %d x %d, median of %d runs.%s%.1500s",
                 res->count, res->width, res->height, res->runs, res->warning[0] ? " " : "",
                 res->warning);
    free(res);
}

/* The report is built in a staging directory (see glint_report_run): a cost
 * study in the published OUT/scenes/NAME/cost (an earlier `glint report --cost`,
 * or `glint cost SCENE --out` pointed there) is carried over into dir as hard
 * links (a copy where links fail), so publishing the new report keeps it. */
static void keep_cost(const char *out_dir, const char *name, const char *dir)
{
    char from[GLINT_REPORT_PATH_MAX + 300], src[GLINT_REPORT_PATH_MAX + 600],
        dst[GLINT_REPORT_PATH_MAX + 600];
    struct glint_error err;
    struct dirent *e;
    DIR *d;
    snprintf(from, sizeof from, "%s/scenes/%s/cost", out_dir, name);
    if ((d = opendir(from)) == NULL) return;
    if (glint_fileio_mkdirs(dir, &err) == GLINT_OK) {
        while ((e = readdir(d)) != NULL) {
            struct stat st;
            snprintf(src, sizeof src, "%s/%s", from, e->d_name);
            snprintf(dst, sizeof dst, "%s/%s", dir, e->d_name);
            if (stat(src, &st) != 0 || !S_ISREG(st.st_mode)) continue;
            if (link(src, dst) != 0) copy_file(src, dst, &err);
        }
    }
    closedir(d);
}

/* A cost study already in dir (an earlier `glint report --cost`, or `glint cost
 * SCENE --out` pointed there): the report links it and says so. */
static void find_cost(struct glint_report_scene *s, const char *dir)
{
    char path[GLINT_REPORT_PATH_MAX + 400];
    struct stat st;
    snprintf(path, sizeof path, "%s/cost.csv", dir);
    s->cost_files = stat(path, &st) == 0;
    if (s->cost_files && s->cost_note[0] == '\0')
        snprintf(s->cost_note, sizeof s->cost_note,
                 "From an earlier run of the cost study (not rerun: glint report --cost "
                 "reruns it).");
}

/* The POV-Ray image of the scene into pov_png: the committed reference when
 * asked for and still current, otherwise a fresh render. */
static glint_status povray_image(struct glint_report *r, struct glint_report_scene *s,
                                 const char *sdl, size_t len,
                                 const struct glint_render_settings *settings,
                                 const char *pov_png, struct glint_error *err)
{
    struct glint_povray_run run;
    struct glint_povray_run_options ro;
    glint_status st;

    if (r->opt->use_refs) {
        char ref_pov[GLINT_REPORT_PATH_MAX + 256], ref_png[GLINT_REPORT_PATH_MAX + 256];
        char *committed = NULL;
        size_t clen = 0;
        struct glint_error e2;
        struct stat stt;
        snprintf(ref_pov, sizeof ref_pov, "%s/%s.pov", r->refs_dir, s->name);
        snprintf(ref_png, sizeof ref_png, "%s/%s.png", r->refs_dir, s->name);
        if (glint_fileio_read_all(ref_pov, &committed, &clen, &e2) != GLINT_OK) {
            snprintf(s->pov_note, sizeof s->pov_note,
                     "No committed reference %s; rendered with POV-Ray now.", ref_pov);
        } else if (clen != len || memcmp(committed, sdl, len) != 0) {
            snprintf(s->pov_note, sizeof s->pov_note,
                     "The committed %s differs from what the exporter writes now%s; rendered "
                     "with POV-Ray now.",
                     ref_pov,
                     (r->opt->width > 0) ? " (the report's --width/--height change it)" : "");
        } else if (stat(ref_png, &stt) != 0) {
            snprintf(s->pov_note, sizeof s->pov_note,
                     "The committed render %s is missing; rendered with POV-Ray now.", ref_png);
        } else {
            free(committed);
            st = copy_file(ref_png, pov_png, err);
            if (st != GLINT_OK) return st;
            s->pov_from_refs = 1;
            s->pov.trace_seconds = s->pov.wall_seconds = s->pov.parse_seconds = -1.0;
            if (manifest_stats(r->refs_dir, s->name, &s->pov, s->pov_version,
                               sizeof s->pov_version) == 0)
                snprintf(s->pov_note, sizeof s->pov_note,
                         "Committed reference %s (its .pov equals the exporter's output); "
                         "POV-Ray times and ray counts from its manifest.json.",
                         ref_png);
            else
                snprintf(s->pov_note, sizeof s->pov_note,
                         "Committed reference %s (its .pov equals the exporter's output); "
                         "manifest.json has no entry for it, so POV-Ray's times are unknown.",
                         ref_png);
            return GLINT_OK;
        }
        free(committed);
    } else {
        snprintf(s->pov_note, sizeof s->pov_note, "Rendered with POV-Ray now.");
    }

    glint_povray_run_options_init(&ro, settings->width, settings->height);
    ro.threads = r->opt->threads;
    st = glint_povray_run_sdl(sdl, len, &ro, &run, err);
    if (st != GLINT_OK) return st;
    st = copy_file(run.image_path, pov_png, err);
    s->pov = run.stats;
    snprintf(s->pov_version, sizeof s->pov_version, "%s", run.version);
    glint_povray_run_cleanup(&run);
    return st;
}

static void clamp01(struct glint_image *img)
{
    size_t n = (size_t)img->width * (size_t)img->height * 3u, i;
    for (i = 0; i < n; i++) {
        float v = img->rgb[i];
        img->rgb[i] = v < 0.0f ? 0.0f : (v > 1.0f ? 1.0f : v);
    }
}

/* What one scene's work holds while it runs (scene_work_free releases it). */
struct scene_work {
    struct glint_scene *scene;
    struct glint_render_options ro;
    struct glint_image img, clamped, pov; /* glint, glint clamped to [0, 1], POV-Ray */
    struct glint_image masked;            /* glint with its effects mask, when needed */
    char dir[GLINT_REPORT_PATH_MAX + 200]; /* OUT/scenes/NAME */
    char path[GLINT_REPORT_PATH_MAX + 300];
};

static void scene_work_free(struct scene_work *w)
{
    glint_image_destroy(&w->img);
    glint_image_destroy(&w->clamped);
    glint_image_destroy(&w->pov);
    glint_image_destroy(&w->masked);
    glint_scene_destroy(w->scene);
}

/* dir/file into w->path. */
static const char *work_path(struct scene_work *w, const char *file)
{
    snprintf(w->path, sizeof w->path, "%s/%s", w->dir, file);
    return w->path;
}

/* Loads the scene, sets the render options (the report's size and threads) and
 * makes OUT/scenes/NAME with a copy of the scene file. */
static glint_status load_scene(struct glint_report *r, struct glint_report_scene *s,
                               const char *out_dir, struct scene_work *w,
                               struct glint_error *err)
{
    glint_status st = glint_scene_load(s->path, &w->scene, err);
    if (st == GLINT_OK) st = glint_effects_check_media(w->scene, err);
    if (st != GLINT_OK) return st;
    glint_render_options_init(&w->ro, w->scene);
    if (r->opt->width > 0 && r->opt->height > 0) {
        w->ro.settings.width = r->opt->width;
        w->ro.settings.height = r->opt->height;
    } else if (s->spd) {
        w->ro.settings.width = w->ro.settings.height = GLINT_REPORT_SPD_SIZE;
    }
    w->ro.threads = r->opt->threads;
    w->ro.progress = 0;
    s->width = w->ro.settings.width;
    s->height = w->ro.settings.height;
    s->max_depth = w->ro.settings.max_depth;
    s->spp = w->ro.settings.spp;
    s->effects = glint_effects_analyze(w->scene, &w->ro.settings);
    snprintf(w->dir, sizeof w->dir, "%s/scenes/%s", out_dir, s->name);
    if ((st = glint_fileio_mkdirs(w->dir, err)) != GLINT_OK) return st;
    return copy_file(s->path, work_path(w, s->copy), err);
}

/* glint: EXR (linear), PNG (display) and the linear 16-bit PNG. */
static glint_status glint_images(struct glint_report_scene *s, struct scene_work *w,
                                 struct glint_error *err)
{
    struct glint_image_attr attrs[2] = {{"glint:scene", s->path},
                                        {"glint:version", GLINT_VERSION}};
    /* POV-Ray has no polarization: a Stokes scene is compared through its
     * averaged render (the exporter's note "polarization") */
    struct glint_render_options ro = w->ro;
    glint_status st;
    ro.settings.polarization = GLINT_POLARIZATION_AVERAGED;
    st = glint_render(w->scene, &ro, &w->img, &s->glint, err);
    if (st == GLINT_OK) st = glint_image_write(work_path(w, "glint.exr"), &w->img, attrs, 2, err);
    if (st == GLINT_OK) st = glint_image_write(work_path(w, "glint.png"), &w->img, NULL, 0, err);
    if (st == GLINT_OK)
        st = glint_image_write_linear16(work_path(w, "glint-linear16.png"), &w->img, err);
    return st;
}

/* Says that POV-Ray's failure (missing, crashed, timed out) leaves the scene
 * uncompared, keeping POV-Ray's own reason. */
static glint_status pov_failed(glint_status st, struct glint_error *err)
{
    char why[GLINT_ERROR_MESSAGE_MAX];
    snprintf(why, sizeof why, "%s", err->message);
    return glint_error_set(err, st, "POV-Ray gave no image, so the scene could not be "
                                    "compared: %.1900s", why);
}

/* POV-Ray: export (with the deviations), then render or take the committed
 * reference, and show it through the same display transform as glint.png. */
static glint_status povray_images(struct glint_report *r, struct glint_report_scene *s,
                                  struct scene_work *w, struct glint_error *err)
{
    struct glint_povray_deviations dev;
    char pov_png[GLINT_REPORT_PATH_MAX + 300], *sdl = NULL;
    size_t sdl_len = 0;
    int k;
    glint_status st = glint_povray_export_string(w->scene, &w->ro.settings, &sdl, &sdl_len, &dev,
                                                 err);
    if (st != GLINT_OK) return st;
    s->dev_count = dev.count;
    s->dev_dropped = dev.dropped;
    s->dev_approx = glint_povray_deviations_approx_count(&dev);
    for (k = 0; k < dev.count; k++) s->devs[k].dev = dev.items[k];
    st = glint_fileio_write_atomic(work_path(w, "scene.pov"), sdl, sdl_len, err);
    snprintf(pov_png, sizeof pov_png, "%s", work_path(w, "povray-linear16.png"));
    if (st == GLINT_OK) st = povray_image(r, s, sdl, sdl_len, &w->ro.settings, pov_png, err);
    if (st != GLINT_OK && st != GLINT_EINTERRUPTED) st = pov_failed(st, err);
    free(sdl);
    if (st == GLINT_OK) st = glint_image_read(pov_png, &w->pov, err);
    if (st == GLINT_OK && (w->pov.width != w->img.width || w->pov.height != w->img.height))
        st = glint_error_set(err, GLINT_EINVALID, "%s is %d x %d but glint rendered %d x %d.",
                             pov_png, w->pov.width, w->pov.height, w->img.width, w->img.height);
    if (st == GLINT_OK) st = glint_image_write(work_path(w, "povray.png"), &w->pov, NULL, 0, err);
    return st;
}

/* Compares glint, clamped to [0, 1] as POV-Ray's 16-bit PNG is, with POV-Ray at
 * both thresholds, decides the verdict and writes the heat maps: one on the fixed
 * scale of the over threshold (comparable between scenes: saturated = visibly
 * different), one scaled to this scene's max. */
static glint_status compare_scene(struct glint_report *r, struct glint_report_scene *s,
                                  struct scene_work *w, struct glint_error *err)
{
    struct glint_compare_thresholds ct;
    size_t npix = (size_t)w->img.width * (size_t)w->img.height;
    double scale;
    glint_status st = glint_image_create(&w->clamped, w->img.width, w->img.height, err);
    if (st != GLINT_OK) return st;
    memcpy(w->clamped.rgb, w->img.rgb, npix * 3u * sizeof *w->img.rgb);
    clamp01(&w->clamped);
    if ((st = glint_report_thresholds_load(r->thresholds, s->name, &s->thr, NULL, err)) != GLINT_OK)
        return st;
    if (s->spd) glint_report_spd_judge(s, w->img.width == GLINT_REPORT_SPD_SIZE &&
                                              w->img.height == GLINT_REPORT_SPD_SIZE);
    ct.warnthresh = ct.failthresh = s->thr.within_error;
    ct.failpercent = 100.0 - s->thr.min_within;
    ct.hardfail = INFINITY;
    if ((st = glint_compare_images(&w->clamped, &w->pov, &ct, &s->within, err)) != GLINT_OK)
        return st;
    ct.warnthresh = ct.failthresh = s->thr.over_error;
    ct.failpercent = s->thr.max_over;
    if ((st = glint_compare_images(&w->clamped, &w->pov, &ct, &s->over, err)) != GLINT_OK)
        return st;
    s->within_percent = 100.0 * (double)((long long)npix - s->within.nfail) / (double)npix;
    s->over_percent = 100.0 * (double)s->over.nfail / (double)npix;
    s->pass = s->within_percent >= s->thr.min_within - REPORT_PERCENT_SLACK &&
              s->over_percent <= s->thr.max_over + REPORT_PERCENT_SLACK &&
              isfinite(s->within.max_error);
    st = glint_compare_heatmap(&w->clamped, &w->pov, s->thr.over_error,
                               work_path(w, "heatmap.png"), err);
    scale = s->within.max_error;
    if (!(scale > 0.0) || !isfinite(scale)) scale = s->thr.within_error;
    if (st == GLINT_OK)
        st = glint_compare_heatmap(&w->clamped, &w->pov, scale, work_path(w, "heatmap-auto.png"),
                                   err);
    return st;
}

/* The largest DoLP of p and its pixel (the first one, in reading order). */
static void dolp_max(struct glint_report_scene *s, const struct glint_report_polar *p)
{
    size_t n = (size_t)p->width * (size_t)p->height, i, at = 0;
    for (i = 1; i < n; i++)
        if (p->dolp[i] > p->dolp[at]) at = i;
    s->dolp_max = n > 0 ? p->dolp[at] : 0.0;
    s->dolp_max_x = (int)(at % (size_t)p->width);
    s->dolp_max_y = (int)(at / (size_t)p->width);
}

/* A Stokes scene: the Stokes render (the comparison with POV-Ray used the
 * averaged one) and its DoLP and AoLP images (polar.h). */
static glint_status polar_images(struct glint_report_scene *s, struct scene_work *w,
                                 struct glint_error *err)
{
    struct glint_image img = {0};
    struct glint_stats stats;
    struct glint_report_polar p;
    glint_status st;
    if (w->ro.settings.polarization != GLINT_POLARIZATION_STOKES) return GLINT_OK;
    memset(&p, 0, sizeof p);
    st = glint_render(w->scene, &w->ro, &img, &stats, err);
    if (st == GLINT_OK) st = glint_report_polar_compute(&img, &p, err);
    if (st == GLINT_OK) st = glint_report_polar_write(&p, w->dir, err);
    if (st == GLINT_OK) {
        s->stokes = 1;
        dolp_max(s, &p);
        s->polar_rows = glint_report_polar_table(s->name, &img, s->polar_row);
    }
    glint_report_polar_destroy(&p);
    glint_image_destroy(&img);
    return st;
}

/* The glint render once more with its effects mask (render/effects_mask.h: the mask
 * changes no pixel, but recording the ray trees costs time, so the report's own
 * render, whose time is shown, goes without), made once for what needs it. */
static glint_status effects_mask(struct scene_work *w, const float **mask,
                                 struct glint_error *err)
{
    struct glint_render_options ro = w->ro;
    glint_status st;
    if (w->masked.rgb == NULL) {
        ro.effects_channel = 1;
        if ((st = glint_render(w->scene, &ro, &w->masked, NULL, err)) != GLINT_OK) return st;
    }
    *mask = glint_image_find_channel(&w->masked, "effects.mask");
    if (*mask == NULL) return glint_error_set(err, GLINT_EINVALID, "The render has no effects mask.");
    return GLINT_OK;
}

/* The effects the pixels that differ from POV-Ray involve (study/attribution.h), on
 * the clamped values the comparison used; only where some pixel differs. */
static glint_status attribute_pov(struct glint_report_scene *s, struct scene_work *w,
                                  struct glint_error *err)
{
    const float *mask = NULL;
    glint_status st;
    if (s->within.nfail == 0) return GLINT_OK;
    if ((st = effects_mask(w, &mask, err)) != GLINT_OK) return st;
    glint_attribution_compute(&w->clamped, &w->pov, mask, NULL, &s->pov_attr);
    s->pov_attributed = 1;
    return GLINT_OK;
}

/* --glsl: the GLSL back end against the C tracer (glsl.h). */
static glint_status glsl_rows(struct glint_report *r, struct glint_report_scene *s,
                              struct scene_work *w, struct glint_error *err)
{
    const float *mask = NULL;
    glint_status st;
    if (!r->opt->glsl || !glint_report_glsl_supported(w->scene, &w->ro, &s->glsl)) return GLINT_OK;
    if ((st = effects_mask(w, &mask, err)) != GLINT_OK) return st;
    return glint_report_glsl_scene(w->scene, &w->ro, &w->masked, mask, s->glint.seconds, w->dir,
                                   &s->glsl, err);
}

static glint_status process_scene(struct glint_report *r, struct glint_report_scene *s,
                                  const char *out_dir, struct glint_error *err)
{
    struct scene_work w;
    float *e;
    glint_status st;
    memset(&w, 0, sizeof w);
    if ((st = load_scene(r, s, out_dir, &w, err)) == GLINT_OK &&
        (st = glint_images(s, &w, err)) == GLINT_OK &&
        (st = povray_images(r, s, &w, err)) == GLINT_OK &&
        (st = compare_scene(r, s, &w, err)) == GLINT_OK &&
        (st = polar_images(s, &w, err)) == GLINT_OK &&
        (st = attribute_pov(s, &w, err)) == GLINT_OK && (st = glsl_rows(r, s, &w, err)) == GLINT_OK) {
        /* the size of each named deviation, on the pixels it can affect */
        e = pixel_errors(&w.clamped, &w.pov);
        if (e != NULL) measure_deviations(s, w.scene, &w.ro.settings, e, r->opt->threads);
        free(e);
        work_path(&w, "cost");
        if (r->opt->cost) run_cost(s, w.scene, r->opt, w.path);
        else keep_cost(r->opt->out_dir, s->name, w.path);
        find_cost(s, w.path);
        s->done = 1;
    }
    scene_work_free(&w);
    return st;
}

/* ---- the whole report ---- */

static void resolve_dirs(struct glint_report *r, const struct glint_report_options *opt)
{
    const char *root = getenv("GLINT_SOURCE_ROOT");
    char parent[GLINT_REPORT_PATH_MAX];
    char *slash;
    if (root == NULL || root[0] == '\0') root = GLINT_SOURCE_ROOT;
    /* scenes: as given; the default "scenes" falls back to the source tree's */
    if (opt->scenes_dir != NULL && (is_dir(opt->scenes_dir) || strcmp(opt->scenes_dir, "scenes")))
        snprintf(r->scenes_dir, sizeof r->scenes_dir, "%s", opt->scenes_dir);
    else
        snprintf(r->scenes_dir, sizeof r->scenes_dir, "%s/scenes", root);
    /* references: as given, else povray_refs/ beside the scenes, else the source tree's */
    snprintf(parent, sizeof parent, "%s", r->scenes_dir);
    while (strlen(parent) > 1 && parent[strlen(parent) - 1] == '/') parent[strlen(parent) - 1] = '\0';
    slash = strrchr(parent, '/');
    if (slash == NULL)
        snprintf(parent, sizeof parent, ".");
    else if (slash == parent)
        parent[1] = '\0';
    else
        *slash = '\0';
    if (opt->refs_dir != NULL) {
        snprintf(r->refs_dir, sizeof r->refs_dir, "%s", opt->refs_dir);
    } else {
        char beside[GLINT_REPORT_PATH_MAX + 16];
        snprintf(beside, sizeof beside, "%s/povray_refs", parent);
        if (is_dir(beside))
            snprintf(r->refs_dir, sizeof r->refs_dir, "%s", beside);
        else
            snprintf(r->refs_dir, sizeof r->refs_dir, "%s/povray_refs", root);
    }
    if (opt->thresholds != NULL)
        snprintf(r->thresholds, sizeof r->thresholds, "%s", opt->thresholds);
    else
        snprintf(r->thresholds, sizeof r->thresholds, "%s/thresholds.txt", r->refs_dir);
}

/* The scene files matching pattern, sorted (an empty list when none match), into
 * *g; 0 or a glob error. */
static int glob_scenes(const char *dir, const char *pattern, glob_t *g)
{
    char full[GLINT_REPORT_PATH_MAX + 32];
    int rc;
    snprintf(full, sizeof full, "%s/%s", dir, pattern);
    memset(g, 0, sizeof *g);
    rc = glob(full, 0, NULL, g);
    return rc == GLOB_NOMATCH ? 0 : rc;
}

static int have_scene(const struct glint_report *r, const char *name)
{
    int i;
    for (i = 0; i < r->nscenes; i++)
        if (strcmp(r->scenes[i].name, name) == 0) return 1;
    return 0;
}

/* Appends the files of g (named after their base name less ext) to r->scenes; an
 * SPD scene whose name a YAML scene has is called spd-NAME. */
static void add_scenes(struct glint_report *r, const glob_t *g, const char *ext, int spd)
{
    size_t i;
    for (i = 0; i < g->gl_pathc; i++) {
        struct glint_report_scene *s = &r->scenes[r->nscenes];
        const char *base = strrchr(g->gl_pathv[i], '/');
        size_t n;
        base = base ? base + 1 : g->gl_pathv[i];
        n = strlen(base) - strlen(ext);
        if (n == 0 || n + 4 >= sizeof s->name) continue;
        snprintf(s->name, sizeof s->name, "%.*s", (int)n, base);
        if (spd && have_scene(r, s->name))
            snprintf(s->name, sizeof s->name, "spd-%.*s", (int)n, base);
        snprintf(s->path, sizeof s->path, "%s", g->gl_pathv[i]);
        snprintf(s->copy, sizeof s->copy, "scene%s", ext);
        s->spd = spd;
        r->nscenes++;
    }
}

/* SCENES/NAME.yaml, then the SPD scenes SCENES/spd/NAME.nff (spd.h), each set sorted. */
static glint_status list_scenes(struct glint_report *r, struct glint_error *err)
{
    glob_t yaml, nff;
    int rc = glob_scenes(r->scenes_dir, "*.yaml", &yaml);
    if (rc == 0) rc = glob_scenes(r->scenes_dir, GLINT_REPORT_SPD_DIR "/*.nff", &nff);
    else memset(&nff, 0, sizeof nff);
    if (rc == 0 && yaml.gl_pathc + nff.gl_pathc == 0) {
        globfree(&yaml);
        globfree(&nff);
        return glint_error_set(err, is_dir(r->scenes_dir) ? GLINT_EINVALID : GLINT_EIO,
                               "%s: no scene files (*.yaml, or " GLINT_REPORT_SPD_DIR
                               "/*.nff) found%s.",
                               r->scenes_dir, is_dir(r->scenes_dir) ? "" : " (not a directory)");
    }
    if (rc == 0) r->scenes = calloc(yaml.gl_pathc + nff.gl_pathc, sizeof *r->scenes);
    if (rc == 0 && r->scenes != NULL) {
        add_scenes(r, &yaml, ".yaml", 0);
        add_scenes(r, &nff, ".nff", 1);
    }
    globfree(&yaml);
    globfree(&nff);
    if (rc != 0) return glint_error_set(err, GLINT_EIO, "%s: cannot list the scenes.", r->scenes_dir);
    if (r->scenes == NULL) return glint_error_set(err, GLINT_EIO, "Out of memory for the scenes.");
    return GLINT_OK;
}

static glint_status worse(glint_status a, glint_status b)
{
    /* I/O problems outrank invalid input: both make the exit code, the larger wins */
    return (int)b > (int)a ? b : a;
}

/* Scene i's whole work into its record (status, error, seconds); never fails the
 * report: a scene that cannot be done says why in its record. */
static void run_scene(struct glint_report *r, int i)
{
    struct glint_report_scene *s = &r->scenes[i];
    struct glint_error se;
    glint_error_clear(&se);
    s->seconds = glint_clock_now();
    s->status = process_scene(r, s, r->out_dir, &se);
    s->seconds = glint_clock_now() - s->seconds;
    if (s->status != GLINT_OK && s->status != GLINT_EINTERRUPTED)
        snprintf(s->error, sizeof s->error, "%s", se.message);
}

/* Every scene in turn, until a signal. */
static void run_scenes(struct glint_report *r)
{
    struct glint_progress progress;
    int i;
    glint_progress_init(&progress, "report", r->nscenes, r->opt->progress);
    for (i = 0; i < r->nscenes && glint_interrupt_signal() == 0; i++) {
        glint_progress_note(&progress, "%s", r->scenes[i].name);
        run_scene(r, i);
        glint_progress_add(&progress, 1);
        if (r->scenes[i].status == GLINT_EINTERRUPTED) break;
    }
    glint_progress_finish(&progress);
}

/* The verdicts, the suites, the curves and the three documents, into out_dir
 * (the scenes are done). */
static glint_status build_report(struct glint_report *r, const char *out_dir,
                                 struct glint_report_outcome *outcome, struct glint_error *err)
{
    const struct glint_report_options *opt = r->opt;
    glint_status st;
    int i;

    /* the scenes' verdicts (their work is done: run_scenes, or glint-mpi's ranks) */
    for (i = 0; i < r->nscenes; i++) {
        const struct glint_report_scene *sc = &r->scenes[i];
        if (sc->status == GLINT_EINTERRUPTED) break;
        if (sc->status != GLINT_OK) {
            outcome->scenes_error++;
            outcome->worst_error = worse(outcome->worst_error,
                                         sc->status == GLINT_EINVALID ? GLINT_EINVALID : GLINT_EIO);
        } else if (sc->pass) {
            outcome->scenes_passed++;
        } else {
            outcome->scenes_failed++;
        }
    }
    outcome->scenes = r->nscenes;
    if ((st = glint_interrupt_check("the report", err)) != GLINT_OK) return st;

    /* validation suites */
    if (opt->validation_dir != NULL) {
        glint_report_run_validation(r, opt->validation_dir, out_dir);
        for (i = 0; i < r->nsuites; i++)
            if (r->suites[i].exit_code != 0 || (r->suites[i].is_suite && r->suites[i].failed > 0))
                outcome->suites_failed++;
        outcome->suites = r->nsuites;
    } else {
        snprintf(r->validation_note, sizeof r->validation_note,
                 "The validation suites were not run (no build directory given).");
    }

    /* curves, and the experiments' curves from the suites' CSVs */
    {
        struct glint_error ce;
        glint_error_clear(&ce);
        if (glint_report_write_curves(r, out_dir, &ce) != GLINT_OK) {
            snprintf(r->curves_error, sizeof r->curves_error, "%s", ce.message);
            outcome->worst_error = worse(outcome->worst_error, GLINT_EIO);
        }
        glint_error_clear(&ce);
        if (glint_report_write_experiments(r, out_dir, &ce) != GLINT_OK) {
            snprintf(r->experiments_error, sizeof r->experiments_error, "%s", ce.message);
            outcome->worst_error = worse(outcome->worst_error, GLINT_EIO);
        }
    }
    if ((st = glint_interrupt_check("the report", err)) != GLINT_OK) return st;

    /* documents */
    r->seconds = glint_clock_now() - r->seconds;
    outcome->seconds = r->seconds;
    st = glint_report_write_json(r, err);
    if (st == GLINT_OK) st = glint_report_write_csv(r, err);
    if (st == GLINT_OK) st = glint_report_write_html(r, err);
    return st;
}

/* In OUT: the lock that keeps a second report out while this one runs, and the
 * prefix of the staging directory the report is built in. */
#define REPORT_LOCK_NAME ".glint-report.lock"
#define REPORT_STAGING_PREFIX ".glint-report-"

/* Removes the staging directories a killed run (SIGKILL, a power cut) left in
 * out_dir. Called with the lock held, so none belongs to a running report. */
static void remove_stale_staging(const char *out_dir)
{
    char pattern[GLINT_REPORT_PATH_MAX + 32];
    struct glint_error ignored;
    glob_t g;
    size_t i;
    snprintf(pattern, sizeof pattern, "%s/" REPORT_STAGING_PREFIX "*", out_dir);
    if (glob(pattern, GLOB_PERIOD, NULL, &g) != 0) return;
    for (i = 0; i < g.gl_pathc; i++)
        if (is_dir(g.gl_pathv[i])) glint_fileio_remove_tree(g.gl_pathv[i], &ignored);
    globfree(&g);
}

/* A report in steps (report.h). r.opt points at opt, the job's own copy. */
struct glint_report_job {
    struct glint_report r;
    struct glint_report_options opt;
    char staging[GLINT_REPORT_PATH_MAX + 32];
    int lock;   /* the lock on OUT (the starting process's), or -1 */
    int owner;  /* made the staging directory: removes it */
};

static glint_status job_alloc(const struct glint_report_options *opt,
                              struct glint_report_job **out, struct glint_error *err)
{
    struct glint_report_job *job = calloc(1, sizeof *job);
    time_t now = time(NULL);
    struct tm tmv;
    *out = NULL;
    if (job == NULL) return glint_error_set(err, GLINT_ENOMEM, "Not enough memory for a report.");
    job->opt = *opt;
    job->r.opt = &job->opt;
    job->lock = -1;
    job->r.seconds = glint_clock_now();
    if (localtime_r(&now, &tmv) != NULL)
        strftime(job->r.started, sizeof job->r.started, "%Y-%m-%d %H:%M:%S", &tmv);
    resolve_dirs(&job->r, &job->opt);
    *out = job;
    return GLINT_OK;
}

void glint_report_job_destroy(struct glint_report_job *job)
{
    struct glint_error ignored;
    if (job == NULL) return;
    if (job->owner) glint_fileio_remove_tree(job->staging, &ignored);
    glint_fileio_unlock(job->lock);
    free(job->r.scenes);
    free(job->r.suites);
    free(job);
}

/* The report is built in OUT/.glint-report-XXXXXX and its entries are moved into
 * OUT only when it is complete (util/fileio.h: files renamed, directories
 * exchanged in one step), under a lock (OUT/.glint-report.lock) that refuses a
 * second report into the same OUT. A report that fails or is interrupted
 * removes its staging directory and leaves OUT as it was. */
glint_status glint_report_job_start(const struct glint_report_options *opt,
                                    struct glint_report_job **out, struct glint_error *err)
{
    struct glint_report_job *job;
    char path[GLINT_REPORT_PATH_MAX + 64];
    glint_status st = job_alloc(opt, &job, err);
    if (st != GLINT_OK) return st;
    if ((st = glint_fileio_mkdirs(opt->out_dir, err)) == GLINT_OK &&
        (st = list_scenes(&job->r, err)) == GLINT_OK) {
        snprintf(path, sizeof path, "%s/" REPORT_LOCK_NAME, opt->out_dir);
        st = glint_fileio_lock(path, &job->lock, err);
    }
    if (st == GLINT_OK) {
        remove_stale_staging(opt->out_dir);
        snprintf(job->staging, sizeof job->staging, "%s/" REPORT_STAGING_PREFIX "XXXXXX",
                 opt->out_dir);
        if (mkdtemp(job->staging) == NULL)
            st = glint_error_set(err, GLINT_EIO, "%s: cannot create a directory in it (%s).",
                                 opt->out_dir, strerror(errno));
        else
            job->owner = 1;
    }
    if (st == GLINT_OK) {
        job->r.out_dir = job->staging;
        snprintf(path, sizeof path, "%s/scenes", job->staging);
        st = glint_fileio_mkdirs(path, err);
    }
    if (st != GLINT_OK) {
        glint_report_job_destroy(job);
        return st;
    }
    *out = job;
    return GLINT_OK;
}

glint_status glint_report_job_join(const struct glint_report_options *opt, const char *staging,
                                   struct glint_report_job **out, struct glint_error *err)
{
    struct glint_report_job *job;
    glint_status st = job_alloc(opt, &job, err);
    if (st == GLINT_OK) st = list_scenes(&job->r, err);
    if (st != GLINT_OK) {
        glint_report_job_destroy(job);
        return st;
    }
    snprintf(job->staging, sizeof job->staging, "%s", staging);
    job->r.out_dir = job->staging;
    *out = job;
    return GLINT_OK;
}

const char *glint_report_job_staging(const struct glint_report_job *job)
{
    return job->staging;
}

int glint_report_job_scene_count(const struct glint_report_job *job)
{
    return job->r.nscenes;
}

glint_status glint_report_job_scene(struct glint_report_job *job, int i)
{
    run_scene(&job->r, i);
    return job->r.scenes[i].status;
}

size_t glint_report_scene_record_size(void)
{
    return sizeof(struct glint_report_scene);
}

void glint_report_job_get_scene(const struct glint_report_job *job, int i, void *record)
{
    memcpy(record, &job->r.scenes[i], sizeof job->r.scenes[i]);
}

void glint_report_job_put_scene(struct glint_report_job *job, int i, const void *record)
{
    memcpy(&job->r.scenes[i], record, sizeof job->r.scenes[i]);
}

void glint_report_job_set_contended(struct glint_report_job *job, int processes)
{
    job->r.contended = processes > 1 ? processes : 0;
}

glint_status glint_report_job_finish(struct glint_report_job *job,
                                     struct glint_report_outcome *outcome,
                                     struct glint_error *err)
{
    glint_status st;
    memset(outcome, 0, sizeof *outcome);
    st = build_report(&job->r, job->staging, outcome, err);
    if (st == GLINT_OK) st = glint_interrupt_check("the report", err);
    if (st == GLINT_OK) st = glint_fileio_move_entries(job->staging, job->opt.out_dir, err);
    return st;
}

glint_status glint_report_run(const struct glint_report_options *opt,
                              struct glint_report_outcome *outcome, struct glint_error *err)
{
    struct glint_report_job *job;
    glint_status st;
    memset(outcome, 0, sizeof *outcome);
    st = glint_report_job_start(opt, &job, err);
    if (st != GLINT_OK) return st;
    run_scenes(&job->r);
    st = glint_report_job_finish(job, outcome, err);
    glint_report_job_destroy(job);
    return st;
}
