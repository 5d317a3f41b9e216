/* glint report: where a scene's differing pixels are (study/attribution.h), against
 * POV-Ray and against the GLSL back end (glsl.h), in index.html and summary.json. */
#include <jansson.h>
#include <math.h>

#include "report/report_internal.h"
#include "util/json.h"

/* "62 % involve tir (3 % of the others)" for the first GLINT_REPORT_GLSL_WHERE effects
 * the differing pixels hold. */
static void where_html(struct glint_textbuf *b, const struct glint_attribution *a)
{
    int i, shown = 0;
    if (a->differing == 0) {
        glint_textbuf_puts(b, "no pixel differs");
        return;
    }
    for (i = 0; i < GLINT_ATTRIBUTION_CATEGORIES && shown < GLINT_REPORT_GLSL_WHERE; i++) {
        int k = a->order[i];
        if (a->share_diff[k] <= 0.0) continue;
        glint_textbuf_printf(b, "%s%.0f %% involve %s (%.0f %% of the others)",
                             shown ? "; " : "", 100.0 * a->share_diff[k],
                             glint_attribution_category_name(k), 100.0 * a->share_same[k]);
        shown++;
    }
    glint_textbuf_puts(b, ". Where the trees went:");
    for (i = 0; i < GLINT_MASK_LOCUS_COUNT; i++)
        glint_textbuf_printf(b, "%s %.0f %% %s (%.0f %% of the others)", i ? ";" : "",
                             100.0 * a->locus_diff[i], glint_attribution_locus_name(i),
                             100.0 * a->locus_same[i]);
}

static void row_html(struct glint_textbuf *b, const struct glint_report_glsl *g, int k)
{
    const struct glint_report_glsl_row *r = &g->row[k];
    glint_textbuf_printf(b, "<tr><td>%s</td>", glint_report_glsl_backend(k));
    glint_textbuf_printf(b, "<td class=\"num\">%.4f %%</td><td class=\"num\">%lld</td>",
                         r->pixels ? 100.0 * (double)r->differing / (double)r->pixels : 0.0,
                         r->differing);
    glint_textbuf_printf(b, "<td class=\"num\">%.3g</td><td class=\"num\">%.3g</td>",
                         r->max_error, r->mean_error);
    glint_textbuf_printf(b, "<td class=\"num\">%.3f s</td><td class=\"num\">%.3f s</td><td>",
                         r->seconds, r->compile_s);
    where_html(b, &r->attr);
    glint_textbuf_puts(b, "</td></tr>\n");
}

void glint_report_glsl_html(struct glint_textbuf *b, const struct glint_report_scene *s, int index)
{
    const struct glint_report_glsl *g = &s->glsl;
    int k;
    if (!g->requested) return;
    glint_textbuf_puts(b, "<h3>The GLSL back end against the C tracer</h3>\n");
    if (!g->done) {
        glint_textbuf_puts(b, "<p class=\"note\">");
        glint_textbuf_html(b, g->note);
        glint_textbuf_puts(b, "</p>\n");
        return;
    }
    glint_textbuf_puts(b, "<p class=\"note\">The iterative shader on ");
    glint_textbuf_html(b, g->renderer);
    glint_textbuf_printf(b, ", the same size and settings; the C tracer traced in %.3f s. A "
                            "pixel differs when a channel is off by more than 1/255; the "
                            "effects are those of the pixel's C ray tree (effects mask), "
                            "ranked by how much more often the differing pixels hold them "
                            "than the others.</p>\n", g->c_seconds);
    glint_textbuf_printf(b, "<table id=\"glsl-%d\"><thead><tr><th>backend</th><th>pixels over "
                            "1/255</th><th>count</th><th>max error</th><th>mean error</th>"
                            "<th>dispatch</th><th>compile</th><th>where the differing pixels "
                            "are</th></tr></thead><tbody>\n", index);
    for (k = 0; k < GLINT_REPORT_GLSL_BACKENDS; k++) row_html(b, g, k);
    glint_textbuf_puts(b, "</tbody></table>\n<div class=\"row\">");
    for (k = 0; k < GLINT_REPORT_GLSL_BACKENDS; k++) {
        glint_textbuf_puts(b, "<figure><img src=\"");
        glint_report_scene_url(b, s->name, k == GLINT_REPORT_GLSL_FP64 ? "glsl-fp64-heat.png"
                                                                        : "glsl-heat.png");
        glint_textbuf_printf(b, "\" alt=\"%s heat map\"><figcaption>|C &minus; %s| "
                                "(0 to 0.1)</figcaption></figure>",
                             glint_report_glsl_backend(k), glint_report_glsl_backend(k));
    }
    glint_textbuf_puts(b, "</div>\n");
}

/* {"grazing": {"of_differing", "of_others"}, "near_critical": ..., "far": ...} */
static json_t *locus_json(const struct glint_attribution *a)
{
    json_t *o = json_object();
    int i;
    for (i = 0; o != NULL && i < GLINT_MASK_LOCUS_COUNT; i++)
        json_object_set_new(o, glint_attribution_locus_name(i),
                            json_pack("{s:o, s:o}", "of_differing", glint_json_number(a->locus_diff[i]),
                                      "of_others", glint_json_number(a->locus_same[i])));
    return o;
}

static json_t *where_json(const struct glint_attribution *a)
{
    json_t *arr = json_array();
    int i;
    for (i = 0; arr != NULL && i < GLINT_ATTRIBUTION_CATEGORIES; i++) {
        int k = a->order[i];
        if (a->share_diff[k] <= 0.0) continue;
        json_array_append_new(arr, json_pack("{s:s, s:o, s:o}", "effect",
                                             glint_attribution_category_name(k), "of_differing",
                                             glint_json_number(a->share_diff[k]), "of_others",
                                             glint_json_number(a->share_same[k])));
    }
    return arr;
}

void glint_report_pov_where_html(struct glint_textbuf *b, const struct glint_report_scene *s)
{
    if (!s->pov_attributed) return;
    glint_textbuf_printf(b, "<p class=\"note\">Where the %lld pixels that differ from POV-Ray by "
                            "more than 1/255 are, by the effects of their glint ray tree "
                            "(effects mask): ", s->pov_attr.differing);
    where_html(b, &s->pov_attr);
    glint_textbuf_puts(b, ".</p>\n");
}

json_t *glint_report_pov_where_json(const struct glint_report_scene *s)
{
    if (!s->pov_attributed) return json_null();
    return json_pack("{s:I, s:o, s:o}", "differing", (json_int_t)s->pov_attr.differing, "where",
                     where_json(&s->pov_attr), "loci", locus_json(&s->pov_attr));
}

json_t *glint_report_glsl_json(const struct glint_report_scene *s)
{
    const struct glint_report_glsl *g = &s->glsl;
    json_t *o;
    int k;
    if (!g->requested) return json_null();
    o = json_pack("{s:b, s:s, s:o, s:s}", "done", g->done, "note", g->note, "c_seconds",
                  glint_json_number(g->c_seconds), "renderer", g->renderer);
    for (k = 0; o != NULL && g->done && k < GLINT_REPORT_GLSL_BACKENDS; k++) {
        const struct glint_report_glsl_row *r = &g->row[k];
        json_object_set_new(
            o, glint_report_glsl_backend(k),
            json_pack("{s:I, s:I, s:o, s:o, s:o, s:o, s:o, s:o}", "pixels", (json_int_t)r->pixels,
                      "differing", (json_int_t)r->differing, "max_error",
                      glint_json_number(r->max_error), "mean_error",
                      glint_json_number(r->mean_error), "seconds", glint_json_number(r->seconds),
                      "compile_seconds", glint_json_number(r->compile_s), "where",
                      where_json(&r->attr), "loci", locus_json(&r->attr)));
    }
    return o;
}
