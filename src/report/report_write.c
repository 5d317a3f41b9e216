/* glint report: the documents. index.html is one self-contained page (inline
 * CSS and a small inline script that checks every image loaded and every table
 * has rows, and says so in <div id="selfcheck">); summary.json and summary.csv
 * hold the same numbers for scripts. All links are relative to OUT/. */
#define _POSIX_C_SOURCE 200809L
#include <glob.h>
#include <math.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

#include "report/polar.h"
#include "report/report_internal.h"
#include "report/spd.h"
#include "scene/effects.h"
#include "util/fileio.h"

/* ---- small helpers ---- */

/* A relative URL path segment: unreserved characters kept, the rest %XX. */
void glint_report_url_segment(struct glint_textbuf *b, const char *s)
{
    const unsigned char *p;
    for (p = (const unsigned char *)s; *p; p++) {
        if ((*p >= 'A' && *p <= 'Z') || (*p >= 'a' && *p <= 'z') || (*p >= '0' && *p <= '9') ||
            *p == '-' || *p == '_' || *p == '.' || *p == '~')
            glint_textbuf_append(b, (const char *)p, 1);
        else
            glint_textbuf_printf(b, "%%%02X", *p);
    }
}

/* href/src value "scenes/NAME/FILE" (already HTML-safe: only unreserved and %XX). */
void glint_report_scene_url(struct glint_textbuf *b, const char *name, const char *file)
{
    glint_textbuf_puts(b, "scenes/");
    glint_report_url_segment(b, name);
    glint_textbuf_puts(b, "/");
    glint_report_url_segment(b, file);
}

const char *glint_report_severity_name(enum glint_povray_severity s)
{
    return s == GLINT_POVRAY_APPROX ? "approx" : "note";
}

unsigned long long glint_report_glint_rays(const struct glint_stats *st)
{
    /* the rays POV-Ray's "Rays:" counts: camera, reflected and refracted */
    return (unsigned long long)(st->primary + st->reflected + st->refracted);
}

static void effects_list(struct glint_textbuf *b, unsigned effects, const char *sep)
{
    int k, first = 1;
    for (k = 0; k < GLINT_EFFECT_COUNT; k++) {
        const char *n;
        if (!(effects & (1u << k)) || (n = glint_effect_name(1u << k)) == NULL) continue;
        glint_textbuf_printf(b, "%s%s", first ? "" : sep, n);
        first = 0;
    }
}

int glint_report_all_passed(const struct glint_report *r)
{
    int i;
    for (i = 0; i < r->nscenes; i++)
        if (!r->scenes[i].done || !r->scenes[i].pass) return 0;
    for (i = 0; i < r->nsuites; i++)
        if (!glint_report_suite_passed(&r->suites[i])) return 0;
    return r->curves_error[0] == '\0';
}

int glint_report_suite_passed(const struct glint_report_suite *s)
{
    return s->exit_code == 0 && (!s->is_suite || s->failed == 0);
}

static glint_status write_doc(struct glint_textbuf *b, const struct glint_report *r,
                              const char *file, struct glint_error *err)
{
    char path[GLINT_REPORT_PATH_MAX + 32];
    glint_status st;
    snprintf(path, sizeof path, "%s/%s", r->out_dir, file);
    st = glint_textbuf_write(b, path, err);
    glint_textbuf_free(b);
    return st;
}

/* ---- summary.csv ---- */

static void csv_num(struct glint_textbuf *b, double v)
{
    if (isfinite(v))
        glint_textbuf_printf(b, ",%.17g", v);
    else
        glint_textbuf_puts(b, ",");
}

/* The columns of summary.csv, in the order glint_report_write_csv writes them. */
static const char *const SUMMARY_COLUMNS[] = {
    "scene", "status", "pass", "width", "height", "mean_error", "rms_error", "psnr_db",
    "max_error", "fail_percent", "within_percent", "over_percent", "within_error",
    "min_within_percent", "over_error", "max_over_percent", "glint_seconds", "povray_seconds",
    "glint_rays", "glint_shadow_rays", "povray_rays", "povray_shadow_tests", "povray_source",
    "effects", "deviations", NULL};

glint_status glint_report_write_csv(const struct glint_report *r, struct glint_error *err)
{
    struct glint_textbuf b;
    int i, k;
    glint_textbuf_init(&b);
    for (k = 0; SUMMARY_COLUMNS[k] != NULL; k++)
        glint_textbuf_printf(&b, "%s%s", k ? "," : "", SUMMARY_COLUMNS[k]);
    glint_textbuf_puts(&b, "\n");
    for (i = 0; i < r->nscenes; i++) {
        const struct glint_report_scene *s = &r->scenes[i];
        const int d = s->done;
        char list[2048];
        struct glint_textbuf l;
        glint_textbuf_csv_field(&b, s->name);
        glint_textbuf_printf(&b, ",%s,%d,%d,%d", d ? "ok" : "error", d && s->pass, s->width,
                             s->height);
        csv_num(&b, d ? s->within.mean_error : GLINT_REPORT_NO_NUMBER);
        csv_num(&b, d ? s->within.rms_error : GLINT_REPORT_NO_NUMBER);
        csv_num(&b, d ? s->within.psnr_db : GLINT_REPORT_NO_NUMBER);
        csv_num(&b, d ? s->within.max_error : GLINT_REPORT_NO_NUMBER);
        csv_num(&b, d ? 100.0 - s->within_percent : GLINT_REPORT_NO_NUMBER);
        csv_num(&b, d ? s->within_percent : GLINT_REPORT_NO_NUMBER);
        csv_num(&b, d ? s->over_percent : GLINT_REPORT_NO_NUMBER);
        csv_num(&b, s->thr.within_error);
        csv_num(&b, s->thr.min_within);
        csv_num(&b, s->thr.over_error);
        csv_num(&b, s->thr.max_over);
        csv_num(&b, d ? s->glint.seconds : GLINT_REPORT_NO_NUMBER);
        csv_num(&b, d && s->pov.trace_seconds >= 0 ? s->pov.trace_seconds : GLINT_REPORT_NO_NUMBER);
        glint_textbuf_printf(&b, ",%llu,%llu,%llu,%llu,%s,", glint_report_glint_rays(&s->glint),
                             (unsigned long long)s->glint.shadow, (unsigned long long)s->pov.rays,
                             (unsigned long long)s->pov.shadow_tests,
                             s->pov_from_refs ? "committed" : "rendered");
        glint_textbuf_init(&l);
        effects_list(&l, s->effects, ";");
        glint_textbuf_csv_field(&b, l.data ? l.data : "");
        glint_textbuf_free(&l);
        list[0] = '\0';
        for (k = 0; k < s->dev_count; k++) {
            size_t u = strlen(list);
            /* id@object, or the id alone for a scene-wide deviation */
            if (s->devs[k].dev.object >= 0)
                snprintf(list + u, sizeof list - u, "%s%s@%d", k ? ";" : "", s->devs[k].dev.id,
                         s->devs[k].dev.object);
            else
                snprintf(list + u, sizeof list - u, "%s%s", k ? ";" : "", s->devs[k].dev.id);
        }
        glint_textbuf_puts(&b, ",");
        glint_textbuf_csv_field(&b, list);
        glint_textbuf_puts(&b, "\n");
    }
    return write_doc(&b, r, "summary.csv", err);
}

/* ---- index.html ---- */

static const char *const STYLE =
    "body{font-family:sans-serif;margin:1.5em auto;max-width:1400px;padding:0 1em;color:#222}"
    "h1{margin-bottom:.2em}h2{border-bottom:1px solid #ccc;padding-bottom:.2em;margin-top:2em}"
    "table{border-collapse:collapse;margin:.6em 0}"
    "th,td{border:1px solid #ccc;padding:.25em .6em;text-align:left;vertical-align:top}"
    "th{background:#f0f0f0}td.num{text-align:right;font-variant-numeric:tabular-nums}"
    ".pass{color:#fff;background:#2a7d2a;padding:.05em .5em;border-radius:3px}"
    ".fail{color:#fff;background:#b22222;padding:.05em .5em;border-radius:3px}"
    ".err{color:#fff;background:#8a5a00;padding:.05em .5em;border-radius:3px}"
    ".row{display:flex;flex-wrap:wrap;gap:.8em}"
    "figure{margin:0;flex:1 1 300px;max-width:440px}figure img{width:100%;height:auto;"
    "border:1px solid #999;image-rendering:pixelated}"
    "figcaption{font-size:.85em;color:#444}"
    ".chip{display:inline-block;background:#e8eef8;border:1px solid #b8c8e8;border-radius:3px;"
    "padding:0 .4em;margin:0 .2em .2em 0;font-size:.9em}"
    "pre{background:#f7f7f7;border:1px solid #ddd;padding:.5em;overflow-x:auto;font-size:.8em}"
    ".note{color:#555;font-size:.9em}.curves figure{max-width:660px;flex:1 1 560px}"
    ".curves figure img{image-rendering:auto;border:none}"
    "#selfcheck{margin-top:2em;font-size:.8em;color:#666}";

/* Runs in the page: every image loaded, every table has body rows. */
static const char *const SELFCHECK_SCRIPT =
    "<script>\n"
    "window.addEventListener('load', function () {\n"
    "  var imgs = document.images, bad = [], empty = [], i, k, rows;\n"
    "  for (i = 0; i < imgs.length; i++)\n"
    "    if (!(imgs[i].complete && imgs[i].naturalWidth > 0)) bad.push(imgs[i].getAttribute('src'));\n"
    "  var tables = document.getElementsByTagName('table');\n"
    "  for (i = 0; i < tables.length; i++) {\n"
    "    rows = 0;\n"
    "    for (k = 0; k < tables[i].tBodies.length; k++) rows += tables[i].tBodies[k].rows.length;\n"
    "    if (rows === 0) empty.push(tables[i].id || ('table#' + i));\n"
    "  }\n"
    "  var ok = imgs.length > 0 && tables.length > 0 && bad.length === 0 && empty.length === 0;\n"
    "  var el = document.getElementById('selfcheck');\n"
    "  el.setAttribute('data-images', String(imgs.length));\n"
    "  el.setAttribute('data-tables', String(tables.length));\n"
    "  el.setAttribute('data-bad-images', bad.join(' '));\n"
    "  el.setAttribute('data-empty-tables', empty.join(' '));\n"
    "  el.setAttribute('data-ok', ok ? 'true' : 'false');\n"
    "  el.textContent = 'Page self-check: ' + imgs.length + ' images, ' + tables.length +\n"
    "    ' tables: ' + (ok ? 'all images loaded and every table has rows.' :\n"
    "    ('PROBLEM: images not loaded: [' + bad.join(', ') + '], empty tables: [' + empty.join(', ') + ']'));\n"
    "});\n"
    "</script>\n";

static void badge(struct glint_textbuf *b, int done, int pass)
{
    if (!done)
        glint_textbuf_puts(b, "<span class=\"err\">ERROR</span>");
    else
        glint_textbuf_puts(b, pass ? "<span class=\"pass\">PASS</span>" : "<span class=\"fail\">FAIL</span>");
}

static void td_num(struct glint_textbuf *b, const char *fmt, double v)
{
    glint_textbuf_puts(b, "<td class=\"num\">");
    if (isfinite(v))
        glint_textbuf_printf(b, fmt, v);
    else if (isinf(v))
        glint_textbuf_puts(b, v > 0 ? "inf" : "-inf");
    else
        glint_textbuf_puts(b, "&ndash;");
    glint_textbuf_puts(b, "</td>");
}

/* Trusted markup, text HTML-escaped, trusted markup. */
static void escaped(struct glint_textbuf *b, const char *before, const char *text,
                    const char *after)
{
    glint_textbuf_puts(b, before);
    glint_textbuf_html(b, text);
    glint_textbuf_puts(b, after);
}

static void td_text(struct glint_textbuf *b, const char *s)
{
    escaped(b, "<td>", s, "</td>");
}

/* <a href="PREFIX SEGMENT SUFFIX">LABEL</a>, the segment URL-escaped and the
 * label HTML-escaped. */
static void segment_link(struct glint_textbuf *b, const char *prefix, const char *segment,
                         const char *suffix, const char *label)
{
    glint_textbuf_puts(b, "<a href=\"");
    glint_textbuf_puts(b, prefix);
    glint_report_url_segment(b, segment);
    glint_textbuf_puts(b, suffix);
    escaped(b, "\">", label, "</a>");
}

/* A section of the page: its heading (id and title), then its note paragraph
 * if note is not NULL (both trusted markup). */
static void section_head(struct glint_textbuf *b, const char *id, const char *title,
                         const char *note)
{
    glint_textbuf_printf(b, "<h2 id=\"%s\">%s</h2>\n", id, title);
    if (note != NULL) glint_textbuf_printf(b, "<p class=\"note\">%s</p>\n", note);
}

/* <table id="ID"> (id "ID-INDEX" when index >= 0), its header row of the
 * columns (trusted markup, NULL-terminated), and its body opened. */
static void table_head(struct glint_textbuf *b, const char *id, int index,
                       const char *const *columns)
{
    glint_textbuf_printf(b, "<table id=\"%s", id);
    if (index >= 0) glint_textbuf_printf(b, "-%d", index);
    glint_textbuf_puts(b, "\"><thead><tr>");
    for (; *columns != NULL; columns++) glint_textbuf_printf(b, "<th>%s</th>", *columns);
    glint_textbuf_puts(b, "</tr></thead><tbody>\n");
}

/* <TAG id="PREFIX NAME">NAME: a heading that a segment_link to #PREFIX NAME
 * reaches, left open for what follows the name. */
static void named_heading(struct glint_textbuf *b, const char *tag, const char *prefix,
                          const char *name)
{
    glint_textbuf_printf(b, "<%s id=\"%s", tag, prefix);
    glint_report_url_segment(b, name);
    glint_textbuf_puts(b, "\">");
    glint_textbuf_html(b, name);
}

static void seconds_cell(struct glint_textbuf *b, double s)
{
    if (s >= 0)
        td_num(b, "%.3f s", s);
    else
        glint_textbuf_puts(b, "<td class=\"num\">unknown</td>");
}

/* An SPD scene judged against its own limits: the deviation's name (spd.h). */
static void spd_deviation_name(struct glint_textbuf *b, const struct glint_report_scene *s)
{
    const struct glint_report_spd_limits *lim;
    const struct glint_report_spd_deviation *d;
    if (!s->spd || (d = glint_report_spd_deviation(s->name, &lim)) == NULL) return;
    escaped(b, "<br>named: <code>", d->id, "</code>");
}

static void html_overview(struct glint_textbuf *b, const struct glint_report *r)
{
    static const char *const columns[] = {
        "scene", "verdict", "within 1/255", "over 0.02", "max error", "PSNR", "glint time",
        "POV-Ray time", "deviations", NULL};
    int i;
    section_head(b, "overview", "Scenes against POV-Ray 3.7", NULL);
    table_head(b, "overview-table", -1, columns);
    for (i = 0; i < r->nscenes; i++) {
        const struct glint_report_scene *s = &r->scenes[i];
        glint_textbuf_puts(b, "<tr><td>");
        segment_link(b, "#scene-", s->name, "", s->name);
        if (s->spd) glint_textbuf_puts(b, " <span class=\"chip\">SPD</span>");
        glint_textbuf_puts(b, "</td><td>");
        badge(b, s->done, s->pass);
        glint_textbuf_puts(b, "</td>");
        if (s->done) {
            glint_textbuf_printf(b, "<td class=\"num\">%.4f %% (need &ge; %g %%)</td>",
                                 s->within_percent, s->thr.min_within);
            glint_textbuf_printf(b, "<td class=\"num\">%.4f %% (need &le; %g %%)</td>",
                                 s->over_percent, s->thr.max_over);
            td_num(b, "%.3g", s->within.max_error);
            td_num(b, "%.1f dB", s->within.psnr_db);
            seconds_cell(b, s->glint.seconds);
            seconds_cell(b, s->pov.trace_seconds);
            glint_textbuf_printf(b, "<td class=\"num\">%d (%d approx)", s->dev_count,
                                 s->dev_approx);
            spd_deviation_name(b, s);
            glint_textbuf_puts(b, "</td>");
        } else {
            glint_textbuf_puts(b, "<td colspan=\"7\">");
            glint_textbuf_html(b, s->error);
            glint_textbuf_puts(b, "</td>");
        }
        glint_textbuf_puts(b, "</tr>\n");
    }
    glint_textbuf_puts(b, "</tbody></table>\n");
}

static void figure(struct glint_textbuf *b, const struct glint_report_scene *s, const char *file,
                   const char *alt, const char *caption)
{
    glint_textbuf_puts(b, "<figure><a href=\"");
    glint_report_scene_url(b, s->name, file);
    glint_textbuf_puts(b, "\"><img src=\"");
    glint_report_scene_url(b, s->name, file);
    glint_textbuf_puts(b, "\" alt=\"");
    glint_textbuf_html(b, alt);
    glint_textbuf_puts(b, "\"></a><figcaption>");
    glint_textbuf_puts(b, caption); /* trusted markup built here */
    glint_textbuf_puts(b, "</figcaption></figure>\n");
}

static void link(struct glint_textbuf *b, const struct glint_report_scene *s, const char *file,
                 const char *label)
{
    glint_textbuf_puts(b, "<a href=\"");
    glint_report_scene_url(b, s->name, file);
    escaped(b, "\">", label, "</a>");
}

/* One scene's section: the glint and POV-Ray renders and the two heat maps. */
static void scene_images(struct glint_textbuf *b, const struct glint_report_scene *s)
{
    char cap[512];
    glint_textbuf_puts(b, "<div class=\"row\">\n");
    figure(b, s, "glint.png", "glint render", "glint (sRGB display transform of the linear render)");
    figure(b, s, "povray.png", "POV-Ray render",
           "POV-Ray 3.7 (its 16-bit linear PNG through the same display transform)");
    snprintf(cap, sizeof cap,
             "heat map of the pixel error max|glint &minus; POV-Ray|, scale 0 &ndash; %g "
             "(the &ldquo;over&rdquo; threshold: saturated = visibly different)",
             s->thr.over_error);
    figure(b, s, "heatmap.png", "difference heat map, fixed scale", cap);
    snprintf(cap, sizeof cap, "the same heat map scaled to this scene's max error (%.3g)",
             s->within.max_error > 0 ? s->within.max_error : s->thr.within_error);
    figure(b, s, "heatmap-auto.png", "difference heat map, scaled to the max error", cap);
    glint_textbuf_puts(b, "</div>\n");
}

/* A Stokes scene's closed-form table (polar_table.h). */
static void polar_table(struct glint_textbuf *b, const struct glint_report_scene *s, int index)
{
    static const char *const columns[] = {"quantity (Stokes render, centre pixel)", "closed form",
                                          "measured", "|difference|", "check", "why", NULL};
    int k;
    if (s->polar_rows == 0) return;
    table_head(b, "polar", index, columns);
    for (k = 0; k < s->polar_rows; k++) {
        const struct glint_report_polar_row *row = &s->polar_row[k];
        glint_textbuf_puts(b, "<tr>");
        td_text(b, row->what);
        td_num(b, "%.12g", row->closed_form);
        td_num(b, "%.12g", row->measured);
        td_num(b, "%.3g", fabs(row->measured - row->closed_form));
        if (row->ok < 0)
            glint_textbuf_puts(b, "<td>not checked</td>");
        else
            glint_textbuf_printf(b, "<td>&le; %g %s</td>", row->tolerance,
                                 row->ok ? "&#10003;" : "&#10007;");
        td_text(b, row->note);
        glint_textbuf_puts(b, "</tr>\n");
    }
    glint_textbuf_puts(b, "</tbody></table>\n<p class=\"note\">Shown for the physics; the "
                          "scene's verdict is its comparison with POV-Ray.</p>\n");
}

/* A Stokes scene's DoLP and AoLP images (polar.h), each over its colour bar. */
static void scene_polar(struct glint_textbuf *b, const struct glint_report_scene *s, int index)
{
    char cap[768];
    if (!s->stokes) return;
    glint_textbuf_puts(b, "<h3>Linear polarization (the Stokes render)</h3>\n<p class=\"note\">"
                          "From the Stokes render's channels stokes.S0..S3 as luminance "
                          "(0.2126 R + 0.7152 G + 0.0722 B), before the camera's analyzer; "
                          "the comparison with POV-Ray above used the averaged render.</p>\n"
                          "<div class=\"row\">\n");
    snprintf(cap, sizeof cap,
             "degree of linear polarization &radic;(S1&sup2; + S2&sup2;) / S0, viridis "
             "0 (left) &ndash; 1 (right) on the bar; largest %.9f at pixel %d, %d",
             s->dolp_max, s->dolp_max_x, s->dolp_max_y);
    figure(b, s, "dolp.png", "degree of linear polarization", cap);
    figure(b, s, "dolp-bar.png", "colour bar of the DoLP image, 0 to 1", "DoLP colour bar: 0 &ndash; 0.5 &ndash; 1");
    snprintf(cap, sizeof cap,
             "angle of linear polarization atan2(S2, S1) / 2 from the image's right towards its "
             "bottom, hue wheel &minus;90&deg; (left) &ndash; 90&deg; (right) on the bar, "
             "grey where DoLP &lt; %g (no meaningful angle)",
             GLINT_REPORT_AOLP_MIN_DOLP);
    figure(b, s, "aolp.png", "angle of linear polarization", cap);
    figure(b, s, "aolp-bar.png", "colour bar of the AoLP image, -90 to 90 degrees",
           "AoLP colour bar: &minus;90&deg; &ndash; 0&deg; &ndash; 90&deg; (cyclic: both ends red)");
    glint_textbuf_puts(b, "</div>\n<p class=\"note\">Values: ");
    link(b, s, "polar.exr", "polar.exr");
    glint_textbuf_puts(b, " (DoLP as grey, AoLP in degrees as channel polar.aolp_deg).</p>\n");
    polar_table(b, s, index);
}

/* One scene's section: the comparison against the thresholds. */
static void scene_metrics(struct glint_textbuf *b, const struct glint_report_scene *s, int index)
{
    static const char *const columns[] = {
        "metric (linear values, glint clamped to [0,1])", "value", "threshold", NULL};
    table_head(b, "metrics", index, columns);
    glint_textbuf_printf(b, "<tr><td>pixels with error &le; %.6g (1/255)</td><td class=\"num\">%.4f %%</td>"
                            "<td>&ge; %g %% %s</td></tr>\n",
                         s->thr.within_error, s->within_percent, s->thr.min_within,
                         s->within_percent >= s->thr.min_within - 1e-9 ? "&#10003;" : "&#10007;");
    glint_textbuf_printf(b, "<tr><td>pixels with error &gt; %g</td><td class=\"num\">%.4f %%</td>"
                            "<td>&le; %g %% %s</td></tr>\n",
                         s->thr.over_error, s->over_percent, s->thr.max_over,
                         s->over_percent <= s->thr.max_over + 1e-9 ? "&#10003;" : "&#10007;");
    glint_textbuf_puts(b, "<tr><td>mean error</td>");
    td_num(b, "%.6g", s->within.mean_error);
    glint_textbuf_puts(b, "<td></td></tr>\n<tr><td>RMS error</td>");
    td_num(b, "%.6g", s->within.rms_error);
    glint_textbuf_puts(b, "<td></td></tr>\n<tr><td>PSNR</td>");
    td_num(b, "%.2f dB", s->within.psnr_db);
    glint_textbuf_printf(b, "<td></td></tr>\n<tr><td>max error (at pixel %d, %d, channel %c)</td>",
                         s->within.max_x, s->within.max_y,
                         (s->within.max_c >= 0 && s->within.max_c < 3) ? "RGB"[s->within.max_c] : '?');
    td_num(b, "%.6g", s->within.max_error);
    glint_textbuf_puts(b, "<td></td></tr>\n<tr><td>thresholds from</td><td colspan=\"2\">");
    glint_textbuf_html(b, s->thr.source);
    if (s->thr.reason[0]) {
        glint_textbuf_puts(b, " &mdash; ");
        glint_textbuf_html(b, s->thr.reason);
    }
    glint_textbuf_puts(b, "</td></tr>\n</tbody></table>\n");
}

/* One scene's section: glint and POV-Ray side by side: times and ray counts. */
static void scene_renders(struct glint_textbuf *b, const struct glint_report_scene *s, int index)
{
    static const char *const columns[] = {"", "glint", "POV-Ray", NULL};
    table_head(b, "renders", index, columns);
    glint_textbuf_puts(b, "<tr><td>trace time</td>");
    seconds_cell(b, s->glint.seconds);
    seconds_cell(b, s->pov.trace_seconds);
    glint_textbuf_puts(b, "</tr>\n<tr><td>process wall time</td><td class=\"num\">&ndash;</td>");
    seconds_cell(b, s->pov.wall_seconds);
    glint_textbuf_printf(b, "</tr>\n<tr><td>rays (camera + reflected + refracted)</td>"
                            "<td class=\"num\">%llu</td><td class=\"num\">%llu</td></tr>\n",
                         glint_report_glint_rays(&s->glint), (unsigned long long)s->pov.rays);
    glint_textbuf_printf(b, "<tr><td>reflected / refracted</td><td class=\"num\">%llu / %llu</td>"
                            "<td class=\"num\">%llu / %llu</td></tr>\n",
                         (unsigned long long)s->glint.reflected, (unsigned long long)s->glint.refracted,
                         (unsigned long long)s->pov.reflected, (unsigned long long)s->pov.refracted);
    glint_textbuf_printf(b, "<tr><td>shadow rays</td><td class=\"num\">%llu</td>"
                            "<td class=\"num\">%llu</td></tr>\n",
                         (unsigned long long)s->glint.shadow, (unsigned long long)s->pov.shadow_tests);
    glint_textbuf_printf(b, "<tr><td>deepest level (limit)</td><td class=\"num\">%d (%d)</td>"
                            "<td class=\"num\">%d (%d)</td></tr>\n",
                         s->glint.max_depth_reached, s->max_depth, s->pov.max_level,
                         s->pov.max_level_limit);
    glint_textbuf_printf(b, "<tr><td>rays cut by the adaptive threshold</td><td class=\"num\">%llu</td>"
                            "<td class=\"num\">%llu</td></tr>\n",
                         (unsigned long long)s->glint.saved, (unsigned long long)s->pov.saved);
    glint_textbuf_puts(b, "<tr><td>source</td><td>glint " GLINT_VERSION ", rendered now</td><td>");
    if (s->pov_version[0]) {
        glint_textbuf_puts(b, "POV-Ray ");
        glint_textbuf_html(b, s->pov_version);
        glint_textbuf_puts(b, ". ");
    }
    glint_textbuf_html(b, s->pov_note);
    glint_textbuf_puts(b, "</td></tr>\n</tbody></table>\n");
}

/* One scene's section: the effects the scene calls for. */
static void scene_effects(struct glint_textbuf *b, const struct glint_report_scene *s)
{
    int k;
    glint_textbuf_puts(b, "<p>Effects simulated: ");
    for (k = 0; k < GLINT_EFFECT_COUNT; k++) {
        const char *n;
        if (!(s->effects & (1u << k)) || (n = glint_effect_name(1u << k)) == NULL) continue;
        glint_textbuf_puts(b, "<span class=\"chip\">");
        glint_textbuf_html(b, n);
        glint_textbuf_puts(b, "</span>");
    }
    glint_textbuf_puts(b, "</p>\n");
}

/* One scene's section: the exporter's deviations with their measured size. */
static void scene_deviations(struct glint_textbuf *b, const struct glint_report_scene *s, int index)
{
    static const char *const columns[] = {
        "deviation", "severity", "object", "what differs", "footprint (pixels)",
        "max error there", "mean error there", "over 1/255 there", NULL};
    int k;
    table_head(b, "deviations", index, columns);
    if (s->dev_count == 0)
        glint_textbuf_puts(b, "<tr><td colspan=\"8\">none: the exporter maps this scene exactly</td></tr>\n");
    for (k = 0; k < s->dev_count; k++) {
        const struct glint_report_deviation *d = &s->devs[k];
        glint_textbuf_puts(b, "<tr>");
        td_text(b, d->dev.id);
        td_text(b, glint_report_severity_name(d->dev.severity));
        if (d->dev.object >= 0)
            glint_textbuf_printf(b, "<td class=\"num\">%d</td>", d->dev.object);
        else
            glint_textbuf_puts(b, "<td>whole scene</td>");
        td_text(b, d->dev.text);
        if (d->pixels >= 0) {
            glint_textbuf_printf(b, "<td class=\"num\">%lld</td>", d->pixels);
            td_num(b, "%.3g", d->pixels ? d->max_error : GLINT_REPORT_NO_NUMBER);
            td_num(b, "%.3g", d->pixels ? d->mean_error : GLINT_REPORT_NO_NUMBER);
            td_num(b, "%.3f %%", d->pixels ? d->over_percent : GLINT_REPORT_NO_NUMBER);
        } else {
            glint_textbuf_puts(b, "<td colspan=\"4\">not measured</td>");
        }
        glint_textbuf_puts(b, "</tr>\n");
    }
    if (s->dev_dropped > 0)
        glint_textbuf_printf(b, "<tr><td colspan=\"8\">%d more deviations were not recorded.</td></tr>\n",
                             s->dev_dropped);
    glint_textbuf_puts(b, "</tbody></table>\n");
}

/* One scene's section: links to the files. */
static void scene_files(struct glint_textbuf *b, const struct glint_report_scene *s)
{
    glint_textbuf_puts(b, "<p class=\"note\">Files: ");
    link(b, s, "glint.exr", "glint.exr");
    glint_textbuf_puts(b, " (linear float) &middot; ");
    link(b, s, "glint-linear16.png", "glint-linear16.png");
    glint_textbuf_puts(b, " &middot; ");
    link(b, s, "povray-linear16.png", "povray-linear16.png");
    glint_textbuf_puts(b, " (both 16-bit linear) &middot; ");
    link(b, s, "scene.pov", "scene.pov");
    glint_textbuf_puts(b, " &middot; ");
    link(b, s, s->copy, s->copy);
    glint_textbuf_puts(b, "</p>\n");
}

static void html_scene(struct glint_textbuf *b, const struct glint_report_scene *s, int index)
{
    named_heading(b, "h2", "scene-", s->name);
    glint_textbuf_puts(b, " ");
    badge(b, s->done, s->pass);
    glint_textbuf_puts(b, "</h2>\n<p class=\"note\">");
    glint_textbuf_html(b, s->path);
    if (s->width > 0)
        glint_textbuf_printf(b, " &middot; %d &times; %d, max_depth %d (POV-Ray max_trace_level %d), %d spp",
                             s->width, s->height, s->max_depth, s->max_depth + 1, s->spp);
    glint_textbuf_puts(b, "</p>\n");
    if (!s->done) {
        escaped(b, "<p><b>This scene could not be compared:</b> ", s->error, "</p>\n");
        return;
    }
    scene_images(b, s);
    scene_polar(b, s, index);
    scene_metrics(b, s, index);
    scene_renders(b, s, index);
    scene_effects(b, s);
    scene_deviations(b, s, index);
    glint_report_pov_where_html(b, s);
    glint_report_glsl_html(b, s, index);
    scene_files(b, s);
}

/* The cost section is there when the study ran now or an earlier run is found. */
static int have_cost(const struct glint_report *r)
{
    int i;
    for (i = 0; i < r->nscenes; i++)
        if (r->scenes[i].cost_files) return 1;
    return r->opt->cost;
}

/* Does the file name end in one of the extensions of exts (NULL-terminated)? */
static int has_extension(const char *base, const char *const *exts)
{
    const char *dot = strrchr(base, '.');
    for (; dot != NULL && *exts != NULL; exts++)
        if (strcmp(dot, *exts) == 0) return 1;
    return 0;
}

/* The files of a scene's cost study (g: OUT/scenes/NAME/cost/ *) with one of
 * the extensions exts, as figures (the plots) or as links (the data). */
static void cost_files(struct glint_textbuf *b, const struct glint_report_scene *s,
                       const glob_t *g, const char *const *exts, int as_figures)
{
    size_t k;
    for (k = 0; k < g->gl_pathc; k++) {
        const char *base = strrchr(g->gl_pathv[k], '/') + 1;
        if (!has_extension(base, exts)) continue;
        glint_textbuf_puts(b, as_figures ? "<figure><img src=\"" : "<a href=\"");
        glint_report_scene_url(b, s->name, "cost");
        glint_textbuf_puts(b, "/");
        glint_report_url_segment(b, base);
        if (as_figures) {
            escaped(b, "\" alt=\"", base, "\"><figcaption>");
            glint_textbuf_html(b, base);
            glint_textbuf_puts(b, "</figcaption></figure>\n");
        } else {
            escaped(b, "\">", base, "</a> ");
        }
    }
}

/* The study's own conclusions (OUT/scenes/NAME/cost/conclusions.txt), verbatim. */
static void cost_conclusions(struct glint_textbuf *b, const struct glint_report *r,
                             const struct glint_report_scene *s)
{
    char path[GLINT_REPORT_PATH_MAX * 2];
    char *text = NULL;
    size_t len = 0;
    struct glint_error err;
    snprintf(path, sizeof path, "%s/scenes/%s/cost/conclusions.txt", r->out_dir, s->name);
    if (glint_fileio_read_all(path, &text, &len, &err) == GLINT_OK) {
        escaped(b, "<pre>", text, "</pre>\n");
        free(text);
    }
}

static void html_cost(struct glint_textbuf *b, const struct glint_report *r)
{
    static const char *const plots[] = {".svg", ".png", NULL};
    static const char *const data[] = {".csv", ".log", ".txt", ".json", NULL};
    int i;
    section_head(b, "cost", "Accuracy against time (the cost study)",
                 "Each accuracy knob (recursion depth, adaptive threshold, Fresnel model, "
                 "samples per pixel, offset bias) rendered at every setting, timed, and "
                 "compared with the knob's reference setting, which is named in each plot's "
                 "title and not drawn on its curve. pixels_over_1_255 in cost.csv is a "
                 "percentage of the pixels.");
    for (i = 0; i < r->nscenes; i++) {
        const struct glint_report_scene *s = &r->scenes[i];
        char pattern[GLINT_REPORT_PATH_MAX * 2];
        glob_t g;
        escaped(b, "<h3>", s->name, "</h3>\n");
        escaped(b, "<p class=\"note\">", s->cost_note[0] ? s->cost_note : "not run", "</p>\n");
        snprintf(pattern, sizeof pattern, "%s/scenes/%s/cost/*", r->out_dir, s->name);
        if (glob(pattern, 0, NULL, &g) != 0) continue;
        glint_textbuf_puts(b, "<div class=\"row curves\">\n");
        cost_files(b, s, &g, plots, 1);
        glint_textbuf_puts(b, "</div>\n<p class=\"note\">Data: ");
        cost_files(b, s, &g, data, 0);
        glint_textbuf_puts(b, "</p>\n");
        globfree(&g);
        cost_conclusions(b, r, s);
    }
}

/* One suite's section: its checks as a table and its printed table verbatim. */
static void html_suite(struct glint_textbuf *b, const struct glint_report *r,
                       const struct glint_report_suite *s, int i)
{
    int k;
    char path[GLINT_REPORT_PATH_MAX + 200];
    char *text = NULL;
    size_t len = 0;
    struct glint_error err;
    named_heading(b, "h3", "suite-", s->name);
    glint_textbuf_puts(b, " ");
    badge(b, s->exit_code >= 0, glint_report_suite_passed(s));
    glint_textbuf_puts(b, "</h3>\n");
    if (s->checks > 0) {
        static const char *const columns[] = {
            "check", "", "worst", "tolerance", "unit", "samples", "where", NULL};
        table_head(b, "suite-table", i, columns);
        for (k = 0; k < s->checks; k++) {
            const struct glint_report_check *c = &s->check[k];
            glint_textbuf_puts(b, "<tr>");
            td_text(b, c->name);
            glint_textbuf_puts(b, c->ok ? "<td><span class=\"pass\">ok</span></td>"
                                        : "<td><span class=\"fail\">FAIL</span></td>");
            td_num(b, "%.5g", c->worst);
            td_num(b, "%.5g", c->tolerance);
            td_text(b, c->unit);
            glint_textbuf_printf(b, "<td class=\"num\">%lld</td>", c->samples);
            td_text(b, c->where);
            glint_textbuf_puts(b, "</tr>\n");
        }
        glint_textbuf_puts(b, "</tbody></table>\n");
    }
    if (s->checks_dropped > 0)
        glint_textbuf_printf(b, "<p>%d more checks are in the printed table below (the page's "
                                "table holds %d).</p>\n",
                             s->checks_dropped, GLINT_REPORT_CHECKS_MAX);
    snprintf(path, sizeof path, "%s/validation/%s.txt", r->out_dir, s->name);
    if (glint_fileio_read_all(path, &text, &len, &err) == GLINT_OK) {
        escaped(b, "<details><summary>printed table</summary><pre>", text, "</pre></details>\n");
        free(text);
    }
    if (s->exit_code < 0)
        glint_textbuf_puts(b, "<p>The suite could not be run.</p>\n");
}

static void html_validation(struct glint_textbuf *b, const struct glint_report *r)
{
    static const char *const columns[] = {
        "suite", "kind", "verdict", "checks failed", "time", "files", NULL};
    int i, k;
    section_head(b, "validation", "Validation suites",
                 "Physics checks against closed forms and MPFR references (the ctest label "
                 "<code>validation</code>), run now from the build directory; each suite's "
                 "printed table is kept verbatim below.");
    if (r->validation_note[0]) escaped(b, "<p>", r->validation_note, "</p>\n");
    if (r->nsuites == 0) return;
    table_head(b, "validation-summary", -1, columns);
    for (i = 0; i < r->nsuites; i++) {
        const struct glint_report_suite *s = &r->suites[i];
        glint_textbuf_puts(b, "<tr><td>");
        segment_link(b, "#suite-", s->name, "", s->name);
        glint_textbuf_puts(b, s->is_suite ? "</td><td>suite</td><td>"
                                          : "</td><td>test of the checkers</td><td>");
        badge(b, s->exit_code >= 0, glint_report_suite_passed(s));
        if (!s->is_suite)
            glint_textbuf_printf(b, "</td><td>exit status %d (its FAIL lines are expected: it "
                                    "checks that the checkers reject wrong code)</td>",
                                 s->exit_code);
        else if (s->exit_code > 128)
            glint_textbuf_printf(b, "</td><td class=\"num\">%d of %d (killed by signal %d%s)</td>",
                                 s->failed, s->checks, s->exit_code - 128,
                                 s->timed_out ? ": timed out" : "");
        else
            glint_textbuf_printf(b, "</td><td class=\"num\">%d of %d%s</td>", s->failed, s->checks,
                                 s->exit_code > 0 ? " (non-zero exit)" : "");
        td_num(b, "%.2f s", s->seconds);
        glint_textbuf_puts(b, "<td>");
        segment_link(b, "validation/", s->name, ".txt", "table");
        for (k = 0; k < s->ncsv; k++) {
            glint_textbuf_puts(b, " &middot; ");
            segment_link(b, "validation/", s->csv[k], "", s->csv[k]);
        }
        if (s->csv_dropped > 0)
            glint_textbuf_printf(b, " &middot; %d more CSVs in validation/", s->csv_dropped);
        glint_textbuf_puts(b, "</td></tr>\n");
    }
    glint_textbuf_puts(b, "</tbody></table>\n");

    for (i = 0; i < r->nsuites; i++) html_suite(b, r, &r->suites[i], i);
}

/* A row of figures: each curves entry's DIR/ID.svg with its note and links. */
static void html_figures(struct glint_textbuf *b, const char *dir,
                         const struct glint_report_curve *curves, int n)
{
    int i;
    glint_textbuf_puts(b, "<div class=\"row curves\">\n");
    for (i = 0; i < n; i++) {
        const struct glint_report_curve *c = &curves[i];
        glint_textbuf_printf(b, "<figure><img src=\"%s", dir);
        glint_report_url_segment(b, c->id);
        escaped(b, ".svg\" alt=\"", c->title, "\"><figcaption>");
        glint_textbuf_html(b, c->note);
        glint_textbuf_puts(b, " ");
        segment_link(b, dir, c->id, ".csv", "CSV");
        glint_textbuf_puts(b, " &middot; ");
        segment_link(b, dir, c->id, ".svg", "SVG");
        glint_textbuf_puts(b, "</figcaption></figure>\n");
    }
    glint_textbuf_puts(b, "</div>\n");
}

static void html_curves(struct glint_textbuf *b, const struct glint_report *r)
{
    section_head(b, "curves", "Optics curves",
                 "Computed by the functions of src/optics/ that the renderer calls (exact "
                 "Fresnel, Schlick, Snell, Beer). Numbers in the CSVs are printed with %.17g.");
    if (r->curves_error[0])
        escaped(b, "<p><b>The curves could not be written:</b> ", r->curves_error, "</p>\n");
    html_figures(b, "curves/", r->curves, r->ncurves);
}

static void html_experiments(struct glint_textbuf *b, const struct glint_report *r)
{
    section_head(b, "experiments", "Optics experiments",
                 "Each experiment's rays are traced through the renderer (the probe of "
                 "<code>glint trace-ray</code>) and set beside the closed form; the "
                 "validation suite of the same name checks them to the stated tolerances. "
                 "Numbers in the CSVs are printed with %.17g.");
    if (r->experiments_error[0])
        escaped(b, "<p><b>The experiments could not be drawn:</b> ", r->experiments_error,
                "</p>\n");
    if (r->nexperiments == 0)
        glint_textbuf_puts(b, "<p>No experiment suite wrote its sweep (the validation suites "
                              "were not run).</p>\n");
    html_figures(b, "experiments/", r->experiments, r->nexperiments);
}

glint_status glint_report_write_html(const struct glint_report *r, struct glint_error *err)
{
    struct glint_textbuf b;
    int i, passed = 0, failed = 0, errors = 0, spassed = 0;
    for (i = 0; i < r->nscenes; i++) {
        if (!r->scenes[i].done)
            errors++;
        else if (r->scenes[i].pass)
            passed++;
        else
            failed++;
    }
    for (i = 0; i < r->nsuites; i++) spassed += glint_report_suite_passed(&r->suites[i]);

    glint_textbuf_init(&b);
    glint_textbuf_puts(&b, "<!DOCTYPE html>\n<html lang=\"en\">\n<head>\n<meta charset=\"utf-8\">\n"
                           "<meta name=\"viewport\" content=\"width=device-width, initial-scale=1\">\n"
                           "<title>glint reference report</title>\n<style>");
    glint_textbuf_puts(&b, STYLE);
    glint_textbuf_puts(&b, "</style>\n</head>\n<body>\n<h1>glint reference report ");
    badge(&b, 1, glint_report_all_passed(r));
    glint_textbuf_puts(&b, "</h1>\n<p class=\"note\">");
    glint_textbuf_printf(&b, "glint %s &middot; started %s &middot; took %.1f s &middot; scenes from ",
                         GLINT_VERSION, r->started, r->seconds);
    if (r->contended > 1)
        glint_textbuf_printf(&b, "(times contended: %d processes worked at once on one machine) "
                                 "&middot; ", r->contended);
    glint_textbuf_html(&b, r->scenes_dir);
    glint_textbuf_puts(&b, " &middot; thresholds from ");
    glint_textbuf_html(&b, r->thresholds);
    glint_textbuf_puts(&b, r->opt->use_refs ? " &middot; committed POV-Ray references used where current"
                                            : " &middot; POV-Ray rendered now");
    glint_textbuf_puts(&b, "</p>\n");
    glint_textbuf_printf(&b, "<p><b>%d of %d scenes pass</b> against POV-Ray (%d fail, %d could not "
                             "be compared); <b>%d of %d validation suites pass</b>. "
                             "<a href=\"summary.json\">summary.json</a> &middot; "
                             "<a href=\"summary.csv\">summary.csv</a></p>\n",
                         passed, r->nscenes, failed, errors, spassed, r->nsuites);
    glint_textbuf_puts(&b, "<p class=\"note\">How to read this page: each scene is rendered by glint "
                           "and by POV-Ray 3.7 from the exported .pov. They are compared on linear "
                           "values (glint clamped to [0,1], as POV-Ray's 16-bit PNG is); a pixel's "
                           "error is its largest channel difference. A scene passes when enough "
                           "pixels are within one 8-bit step (1/255) and few exceed 0.02. Where the "
                           "exporter cannot express glint's model exactly it names the deviation; "
                           "its measured size is the error over the pixels whose ray tree reaches "
                           "that object. See docs/report.md.</p>\n");
    glint_textbuf_puts(&b, "<p><a href=\"#overview\">Scenes</a> &middot; <a href=\"#validation\">"
                           "Validation</a> &middot; <a href=\"#experiments\">Experiments</a> &middot; "
                           "<a href=\"#curves\">Curves</a>");
    if (have_cost(r))
        glint_textbuf_puts(&b, " &middot; <a href=\"#cost\">Cost</a>");
    else
        glint_textbuf_puts(&b, " &middot; cost study not run (<code>glint report --cost</code> "
                               "adds it)");
    glint_textbuf_puts(&b, "</p>\n");

    html_overview(&b, r);
    for (i = 0; i < r->nscenes; i++) html_scene(&b, &r->scenes[i], i);
    html_validation(&b, r);
    html_experiments(&b, r);
    html_curves(&b, r);
    if (have_cost(r)) html_cost(&b, r);
    glint_textbuf_puts(&b, "<div id=\"selfcheck\" data-ok=\"pending\">Page self-check has not run "
                           "(scripts disabled?).</div>\n");
    glint_textbuf_puts(&b, SELFCHECK_SCRIPT);
    glint_textbuf_puts(&b, "</body>\n</html>\n");
    return write_doc(&b, r, "index.html", err);
}
