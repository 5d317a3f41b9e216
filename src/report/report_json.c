/* glint report: summary.json, built with jansson (util/json.h). Key order,
 * names and numbers are the page's contract with scripts (docs/report.md): a
 * missing number (a scene that failed, POV-Ray times of a committed reference
 * without a manifest entry) is null. */
#define _POSIX_C_SOURCE 200809L
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

#include "report/polar.h"
#include "report/report_internal.h"
#include "report/spd.h"
#include "scene/effects.h"
#include "util/json.h"

/* A number of a scene that is only there when the scene was done. */
static json_t *done_number(const struct glint_report_scene *s, double v)
{
    return glint_json_number(s->done ? v : GLINT_REPORT_NO_NUMBER);
}

/* "scenes/NAME/FILE" as the page links it. */
static json_t *scene_url(const char *name, const char *file)
{
    struct glint_textbuf b;
    json_t *v;
    glint_textbuf_init(&b);
    glint_report_scene_url(&b, name, file);
    v = b.failed ? NULL : json_string(b.data);
    glint_textbuf_free(&b);
    return v;
}

static json_t *effects_array(unsigned effects)
{
    json_t *a = json_array();
    int k;
    for (k = 0; k < GLINT_EFFECT_COUNT && a != NULL; k++) {
        const char *n;
        if (!(effects & (1u << k)) || (n = glint_effect_name(1u << k)) == NULL) continue;
        if (json_array_append_new(a, json_string(n)) != 0) {
            json_decref(a);
            a = NULL;
        }
    }
    return a;
}

static json_t *deviations_array(const struct glint_report_scene *s)
{
    json_t *a = json_array();
    int k;
    for (k = 0; k < s->dev_count && a != NULL; k++) {
        const struct glint_report_deviation *d = &s->devs[k];
        const double none = GLINT_REPORT_NO_NUMBER;
        json_t *o = json_pack("{s:s, s:s, s:i, s:s, s:I, s:o, s:o, s:o}", "id", d->dev.id,
                              "severity", glint_report_severity_name(d->dev.severity), "object",
                              d->dev.object, "text", d->dev.text, "footprint_pixels",
                              (json_int_t)d->pixels, "max_error",
                              glint_json_number(d->pixels >= 0 ? d->max_error : none),
                              "mean_error", glint_json_number(d->pixels >= 0 ? d->mean_error : none),
                              "over_within_percent",
                              glint_json_number(d->pixels >= 0 ? d->over_percent : none));
        if (json_array_append_new(a, o) != 0) {
            json_decref(a);
            a = NULL;
        }
    }
    return a;
}

/* The comparison with POV-Ray: errors, where the largest is, the thresholds. */
static int scene_errors(json_t *o, const struct glint_report_scene *s)
{
    char channel[2] = {(s->within.max_c >= 0 && s->within.max_c < 3) ? "RGB"[s->within.max_c]
                                                                      : '?',
                       '\0'};
    int bad = json_object_update_new(o, json_pack("{s:o, s:o, s:o, s:o}", "mean_error",
                                 done_number(s, s->within.mean_error), "rms_error",
                                 done_number(s, s->within.rms_error), "psnr_db",
                                 done_number(s, s->within.psnr_db), "max_error",
                                 done_number(s, s->within.max_error)));
    if (s->done)
        bad |= json_object_set_new(o, "max_error_at",
                                   json_pack("{s:i, s:i, s:s}", "x", s->within.max_x, "y",
                                             s->within.max_y, "channel", channel));
    /* fail_percent: pixels over the within error (idiff's "over failthresh") */
    bad |= json_object_update_new(o, json_pack("{s:o, s:o, s:o}", "fail_percent",
                              done_number(s, 100.0 - s->within_percent), "within_percent",
                              done_number(s, s->within_percent), "over_percent",
                              done_number(s, s->over_percent)));
    bad |= json_object_set_new(
        o, "thresholds",
        json_pack("{s:o, s:o, s:o, s:o, s:s, s:s}", "within_error",
                  glint_json_number(s->thr.within_error), "min_within_percent",
                  glint_json_number(s->thr.min_within), "over_error",
                  glint_json_number(s->thr.over_error), "max_over_percent",
                  glint_json_number(s->thr.max_over), "source", s->thr.source, "reason",
                  s->thr.reason));
    return bad;
}

/* Times, where POV-Ray's image came from, and both renderers' ray counts. */
static int scene_renders(json_t *o, const struct glint_report_scene *s)
{
    const struct glint_stats *g = &s->glint;
    const struct glint_povray_stats *p = &s->pov;
    int bad = json_object_update_new(
        o, json_pack("{s:o, s:o, s:o, s:o, s:s, s:s, s:s}", "glint_seconds",
                     done_number(s, g->seconds), "povray_seconds",
                     done_number(s, p->trace_seconds >= 0 ? p->trace_seconds
                                                          : GLINT_REPORT_NO_NUMBER),
                     "povray_wall_seconds",
                     done_number(s, p->wall_seconds >= 0 ? p->wall_seconds
                                                         : GLINT_REPORT_NO_NUMBER),
                     "report_seconds", glint_json_number(s->seconds), "povray_source",
                     s->pov_from_refs ? "committed" : "rendered", "povray_note", s->pov_note,
                     "povray_version", s->pov_version));
    bad |= json_object_set_new(
        o, "glint_rays",
        json_pack("{s:I, s:I, s:I, s:I, s:I, s:I, s:I, s:i}", "rays",
                  (json_int_t)glint_report_glint_rays(g), "primary", (json_int_t)g->primary,
                  "reflected", (json_int_t)g->reflected, "refracted", (json_int_t)g->refracted,
                  "shadow", (json_int_t)g->shadow, "tir", (json_int_t)g->tir, "saved",
                  (json_int_t)g->saved, "max_depth_reached", g->max_depth_reached));
    bad |= json_object_set_new(
        o, "povray_rays",
        json_pack("{s:I, s:I, s:I, s:I, s:I, s:i, s:i}", "rays", (json_int_t)p->rays,
                  "reflected", (json_int_t)p->reflected, "refracted", (json_int_t)p->refracted,
                  "shadow_tests", (json_int_t)p->shadow_tests, "saved", (json_int_t)p->saved,
                  "max_level", p->max_level, "max_level_limit", p->max_level_limit));
    return bad;
}

/* A Stokes scene's closed-form rows (polar_table.h). */
static json_t *polar_rows(const struct glint_report_scene *s)
{
    json_t *a = json_array();
    int k;
    for (k = 0; k < s->polar_rows && a != NULL; k++) {
        const struct glint_report_polar_row *row = &s->polar_row[k];
        json_t *o = json_pack("{s:s, s:o, s:o, s:o, s:o, s:s}", "what", row->what,
                              "closed_form", glint_json_number(row->closed_form), "measured",
                              glint_json_number(row->measured), "tolerance",
                              glint_json_number(row->ok < 0 ? GLINT_REPORT_NO_NUMBER
                                                            : row->tolerance),
                              "ok", row->ok < 0 ? json_null() : json_boolean(row->ok), "note",
                              row->note);
        if (json_array_append_new(a, o) != 0) {
            json_decref(a);
            a = NULL;
        }
    }
    return a;
}

/* A Stokes scene's DoLP and AoLP images, its largest DoLP, its closed-form table. */
static json_t *polar_json(const struct glint_report_scene *s)
{
    return json_pack("{s:o, s:o, s:o, s:o, s:o, s:o, s:{s:i, s:i}, s:s, s:o, s:o}", "dolp_png",
                     scene_url(s->name, "dolp.png"), "aolp_png", scene_url(s->name, "aolp.png"),
                     "dolp_bar_png", scene_url(s->name, "dolp-bar.png"), "aolp_bar_png",
                     scene_url(s->name, "aolp-bar.png"), "polar_exr",
                     scene_url(s->name, "polar.exr"), "dolp_max", glint_json_number(s->dolp_max),
                     "dolp_max_at", "x", s->dolp_max_x, "y", s->dolp_max_y, "channel",
                     "luminance 0.2126 R + 0.7152 G + 0.0722 B", "aolp_min_dolp",
                     glint_json_number(GLINT_REPORT_AOLP_MIN_DOLP), "closed_form",
                     polar_rows(s));
}

/* An SPD scene's deviation judged by its own limits (spd.h), or null. */
static json_t *spd_deviation(const struct glint_report_scene *s)
{
    const struct glint_report_spd_limits *lim;
    const struct glint_report_spd_deviation *d;
    if (!s->spd || (d = glint_report_spd_deviation(s->name, &lim)) == NULL) return json_null();
    return json_string(d->id);
}

static json_t *scene_json(const struct glint_report_scene *s)
{
    json_t *o = json_pack("{s:s, s:s, s:s, s:s}", "scene", s->name, "file", s->path, "set",
                          s->spd ? "spd" : "yaml", "status", s->done ? "ok" : "error");
    int bad = o == NULL;
    if (!bad && !s->done) bad |= json_object_set_new(o, "error", json_string(s->error));
    bad = bad || json_object_update_new(o, json_pack("{s:b, s:i, s:i, s:i, s:o}", "pass", s->done && s->pass,
                                    "width", s->width, "height", s->height, "max_depth",
                                    s->max_depth, "effects", effects_array(s->effects)));
    bad = bad || scene_errors(o, s) || scene_renders(o, s);
    bad = bad || json_object_update_new(o, json_pack("{s:o, s:i}", "deviations", deviations_array(s),
                                    "deviations_dropped", s->dev_dropped));
    bad = bad || json_object_set_new(o, "named_deviation", spd_deviation(s));
    if (!bad && s->stokes) bad = json_object_set_new(o, "polarization", polar_json(s));
    bad = bad || json_object_set_new(o, "povray_where", glint_report_pov_where_json(s));
    bad = bad || json_object_set_new(o, "glsl", glint_report_glsl_json(s));
    bad = bad || json_object_set_new(
                     o, "images",
                     json_pack("{s:o, s:o, s:o, s:o, s:o}", "glint_png",
                               scene_url(s->name, "glint.png"), "glint_exr",
                               scene_url(s->name, "glint.exr"), "povray_png",
                               scene_url(s->name, "povray.png"), "povray_linear16",
                               scene_url(s->name, "povray-linear16.png"), "heatmap",
                               scene_url(s->name, "heatmap.png")));
    if (bad) {
        json_decref(o);
        return NULL;
    }
    return o;
}

static json_t *suite_json(const struct glint_report_suite *s)
{
    char table[GLINT_REPORT_NAME_MAX * 3 + 32];
    struct glint_textbuf b;
    json_t *results = json_array();
    int k;
    for (k = 0; k < s->checks && results != NULL; k++) {
        const struct glint_report_check *c = &s->check[k];
        if (json_array_append_new(
                results, json_pack("{s:s, s:b, s:o, s:o, s:s, s:I, s:s}", "check", c->name,
                                   "ok", c->ok, "worst", glint_json_number(c->worst),
                                   "tolerance", glint_json_number(c->tolerance), "unit",
                                   c->unit, "samples", (json_int_t)c->samples, "where",
                                   c->where)) != 0) {
            json_decref(results);
            results = NULL;
        }
    }
    glint_textbuf_init(&b);
    glint_textbuf_puts(&b, "validation/");
    glint_report_url_segment(&b, s->name);
    glint_textbuf_puts(&b, ".txt");
    snprintf(table, sizeof table, "%s", b.failed ? "" : b.data);
    glint_textbuf_free(&b);
    return json_pack("{s:s, s:s, s:b, s:i, s:o, s:i, s:i, s:s, s:s, s:o}", "suite", s->name,
                     "kind", s->is_suite ? "suite" : "checker_test", "passed",
                     glint_report_suite_passed(s), "exit_code", s->exit_code, "seconds",
                     glint_json_number(s->seconds), "checks", s->checks, "failed", s->failed,
                     "summary", s->summary, "table", table, "results", results);
}

/* A figure of the report, its files under dir ("curves" or "experiments"). */
static json_t *figure_json(const struct glint_report_curve *c, const char *dir)
{
    return json_pack("{s:s, s:s, s:o, s:o, s:s}", "id", c->id, "title", c->title, "csv",
                     json_sprintf("%s/%s.csv", dir, c->id), "svg",
                     json_sprintf("%s/%s.svg", dir, c->id), "note", c->note);
}

/* An array of n items made by one of the functions above (NULL if any failed). */
static json_t *array_of(const void *items, size_t size, int n, json_t *(*one)(const void *))
{
    json_t *a = json_array();
    int k;
    for (k = 0; k < n && a != NULL; k++)
        if (json_array_append_new(a, one((const char *)items + (size_t)k * size)) != 0) {
            json_decref(a);
            a = NULL;
        }
    return a;
}

static json_t *one_scene(const void *p) { return scene_json(p); }
static json_t *one_suite(const void *p) { return suite_json(p); }
static json_t *one_curve(const void *p) { return figure_json(p, "curves"); }
static json_t *one_experiment(const void *p) { return figure_json(p, "experiments"); }

glint_status glint_report_write_json(const struct glint_report *r, struct glint_error *err)
{
    char path[GLINT_REPORT_PATH_MAX + 32];
    json_t *root = json_pack(
        "{s:s, s:s, s:s, s:o, s:s, s:s, s:s, s:b, s:b, s:o, s:{s:s, s:o}, s:o}", "generator",
        "glint report", "glint_version", GLINT_VERSION, "started", r->started, "seconds",
        glint_json_number(r->seconds), "scenes_dir", r->scenes_dir, "refs_dir", r->refs_dir,
        "thresholds_file", r->thresholds, "use_refs", r->opt->use_refs, "all_passed",
        glint_report_all_passed(r), "scenes",
        array_of(r->scenes, sizeof *r->scenes, r->nscenes, one_scene), "validation", "note",
        r->validation_note, "suites", array_of(r->suites, sizeof *r->suites, r->nsuites, one_suite),
        "curves", array_of(r->curves, sizeof *r->curves, r->ncurves, one_curve));
    glint_status st;
    if (root != NULL &&
        json_object_set_new(root, "experiments",
                            array_of(r->experiments, sizeof *r->experiments, r->nexperiments,
                                     one_experiment)) != 0) {
        json_decref(root);
        root = NULL;
    }
    /* only a contended report has the key: a report alone writes what it always did */
    if (root != NULL && r->contended > 1 &&
        json_object_set_new(root, "timing_contended_processes", json_integer(r->contended)) != 0) {
        json_decref(root);
        root = NULL;
    }
    if (root != NULL && r->curves_error[0] &&
        json_object_set_new(root, "curves_error", json_string(r->curves_error)) != 0) {
        json_decref(root);
        root = NULL;
    }
    snprintf(path, sizeof path, "%s/summary.json", r->out_dir);
    st = glint_json_write_file(path, root, err);
    json_decref(root);
    return st;
}
