/* glint check-shader: OUT/summary.json and OUT/index.html (see check_shader.h). */
#include <stdio.h>

#include "cli/check_shader.h"
#include "util/json.h"
#include "util/textbuf.h"

static const char *outcome_name(enum glint_check_outcome o)
{
    return o == GLINT_CHECK_PASS ? "pass" : o == GLINT_CHECK_FAIL ? "fail" : "timeout";
}

/* The attribution, most telling category first. */
static json_t *attribution_json(const struct glint_attribution *a)
{
    json_t *list = json_array();
    int i;
    for (i = 0; i < GLINT_ATTRIBUTION_CATEGORIES; i++) {
        int k = a->order[i];
        json_t *e = json_object();
        json_object_set_new(e, "effect", json_string(glint_attribution_category_name(k)));
        json_object_set_new(e, "share_of_differing", glint_json_number(a->share_diff[k]));
        json_object_set_new(e, "share_of_others", glint_json_number(a->share_same[k]));
        json_array_append_new(list, e);
    }
    return list;
}

static json_t *scene_json(const struct glint_check_scene *s)
{
    json_t *o = json_object();
    json_object_set_new(o, "scene", json_string(s->name));
    json_object_set_new(o, "file", json_string(s->path));
    json_object_set_new(o, "outcome", json_string(outcome_name(s->outcome)));
    json_object_set_new(o, "threshold_percent", glint_json_number(s->threshold_percent));
    json_object_set_new(o, "correct_port_percent", glint_json_number(s->measured_percent));
    json_object_set_new(o, "threshold_measured", json_boolean(s->in_table));
    json_object_set_new(o, "c_seconds", glint_json_number(s->c_seconds));
    json_object_set_new(o, "glsl_seconds", glint_json_number(s->glsl_seconds));
    if (s->outcome == GLINT_CHECK_TIMEOUT) {
        json_object_set_new(o, "message", json_string(s->message));
        return o;
    }
    json_object_set_new(o, "percent_over", glint_json_number(s->cmp.fail_percent));
    json_object_set_new(o, "pixels_over", json_integer(s->cmp.nfail));
    json_object_set_new(o, "max_error", glint_json_number(s->cmp.max_error));
    json_object_set_new(o, "mean_error", glint_json_number(s->cmp.mean_error));
    json_object_set_new(o, "attribution", attribution_json(&s->attr));
    return o;
}

static glint_status write_json(const struct glint_check_run *run, struct glint_error *err)
{
    char path[GLINT_PATH_MAX];
    json_t *root = json_object(), *list = json_array();
    glint_status st;
    int k, pass = 1;
    for (k = 0; k < run->count; k++) {
        json_array_append_new(list, scene_json(&run->scenes[k]));
        pass &= run->scenes[k].outcome == GLINT_CHECK_PASS;
    }
    json_object_set_new(root, "shader", json_string(run->user_path));
    json_object_set_new(root, "width", json_integer(run->width));
    json_object_set_new(root, "height", json_integer(run->height));
    json_object_set_new(root, "depth", json_integer(run->depth));
    json_object_set_new(root, "pixel_difference", glint_json_number(GLINT_ATTRIBUTION_DIFF));
    json_object_set_new(root, "pass", json_boolean(pass));
    json_object_set_new(root, "scenes", list);
    snprintf(path, sizeof path, "%s/summary.json", run->out_dir);
    st = glint_json_write_file(path, root, err);
    json_decref(root);
    return st;
}

/* "62 % of the differing pixels involve tir (0 % of the others)", for each category
 * either set holds. */
static void attribution_html(struct glint_textbuf *b, const struct glint_attribution *a)
{
    int i;
    if (a->differing == 0) {
        glint_textbuf_puts(b, "<p>No pixel differs by more than 1/255.</p>\n");
        return;
    }
    glint_textbuf_puts(b, "<table><tr><th>effect in the C ray tree</th><th>of the differing "
                          "pixels</th><th>of the others</th></tr>\n");
    for (i = 0; i < GLINT_ATTRIBUTION_CATEGORIES; i++) {
        int k = a->order[i];
        if (a->share_diff[k] == 0.0 && a->share_same[k] == 0.0) continue;
        glint_textbuf_printf(b, "<tr><td>%s</td><td>%.1f %%</td><td>%.1f %%</td></tr>\n",
                             glint_attribution_category_name(k), 100.0 * a->share_diff[k],
                             100.0 * a->share_same[k]);
    }
    glint_textbuf_printf(b, "</table>\n<p>%.0f %% of the differing pixels involve %s.</p>\n",
                         100.0 * a->share_diff[a->order[0]],
                         glint_attribution_category_name(a->order[0]));
}

static void scene_html(struct glint_textbuf *b, const struct glint_check_scene *s)
{
    glint_textbuf_puts(b, "<h2>");
    glint_textbuf_html(b, s->name);
    glint_textbuf_printf(b, ": %s</h2>\n", outcome_name(s->outcome));
    if (s->outcome == GLINT_CHECK_TIMEOUT) {
        glint_textbuf_puts(b, "<p>");
        glint_textbuf_html(b, s->message);
        glint_textbuf_puts(b, "</p>\n");
        return;
    }
    glint_textbuf_printf(b, "<p>%.2f %% of the pixels (%lld) differ by more than 1/255; allowed "
                            "%.2f %% (the correct fp32 port: %.2f %%%s). Max error %.3g, mean "
                            "%.3g.</p>\n",
                         s->cmp.fail_percent, s->cmp.nfail, s->threshold_percent,
                         s->measured_percent,
                         s->in_table ? "" : ", the largest of the course scenes'",
                         s->cmp.max_error, s->cmp.mean_error);
    glint_textbuf_puts(b, "<p>");
    glint_textbuf_printf(b, "<figure><img src=\"%s/c.png\"><figcaption>C tracer</figcaption>"
                            "</figure>", s->name);
    glint_textbuf_printf(b, "<figure><img src=\"%s/glsl.png\"><figcaption>your shader"
                            "</figcaption></figure>", s->name);
    glint_textbuf_printf(b, "<figure><img src=\"%s/heat.png\"><figcaption>|difference|"
                            "</figcaption></figure></p>\n", s->name);
    attribution_html(b, &s->attr);
}

static glint_status write_html(const struct glint_check_run *run, struct glint_error *err)
{
    struct glint_textbuf b;
    char path[GLINT_PATH_MAX];
    glint_status st;
    int k;
    glint_textbuf_init(&b);
    glint_textbuf_puts(&b, "<!DOCTYPE html>\n<html><head><meta charset=\"utf-8\"><title>glint "
                           "check-shader</title><style>figure{display:inline-block;margin:4px}"
                           "img{image-rendering:pixelated;width:240px}td,th{padding:2px 8px}"
                           "</style></head><body>\n<h1>glint check-shader: ");
    glint_textbuf_html(&b, run->user_path);
    glint_textbuf_printf(&b, "</h1>\n<p>Against the C tracer at %d x %d, depth %d, fp32. A pixel "
                             "differs when a channel differs by more than 1/255. The effects "
                             "are those of the pixel's ray tree in the C tracer (glint render "
                             "--effects-mask); shadow_rays: local shading and shadow rays "
                             "only.</p>\n", run->width, run->height, run->depth);
    for (k = 0; k < run->count; k++) scene_html(&b, &run->scenes[k]);
    glint_textbuf_puts(&b, "</body></html>\n");
    snprintf(path, sizeof path, "%s/index.html", run->out_dir);
    st = glint_textbuf_write(&b, path, err);
    glint_textbuf_free(&b);
    return st;
}

glint_status glint_check_write_report(const struct glint_check_run *run, struct glint_error *err)
{
    glint_status st = write_json(run, err);
    return st == GLINT_OK ? write_html(run, err) : st;
}
