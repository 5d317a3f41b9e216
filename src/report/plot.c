#include "report/plot.h"

#include <math.h>
#include <stdio.h>

#include "report/textbuf.h"

/* Canvas and margins in SVG pixels: room for the tick labels on the left and
 * below, the title above and the legend inside the plot area. */
#define PLOT_WIDTH 640
#define PLOT_HEIGHT 400
#define PLOT_MARGIN_LEFT 64
#define PLOT_MARGIN_RIGHT 16
#define PLOT_MARGIN_TOP 36
#define PLOT_MARGIN_BOTTOM 48
/* At most this many ticks per axis; finer spacings are thinned so labels never
 * overlap. */
#define PLOT_MAX_TICKS 20

struct frame {
    double x0, x1, y0, y1; /* plot area in pixels */
    const struct glint_plot *p;
};

static double px(const struct frame *f, double x)
{
    return f->x0 + (x - f->p->xmin) / (f->p->xmax - f->p->xmin) * (f->x1 - f->x0);
}

static double py(const struct frame *f, double y)
{
    return f->y1 - (y - f->p->ymin) / (f->p->ymax - f->p->ymin) * (f->y1 - f->y0);
}

/* Tick labels with as few digits as the spacing needs ("0.25", "30"). */
static void tick_label(char *buf, size_t size, double v, double step)
{
    int digits = 0;
    double s = step;
    while (digits < 6 && fabs(s - floor(s + 0.5)) > 1e-9 * fabs(step) + 1e-12) {
        s *= 10.0;
        digits++;
    }
    if (fabs(v) < 1e-12 * fabs(step)) v = 0.0;
    snprintf(buf, size, "%.*f", digits, v);
}

static void axes(struct glint_textbuf *b, const struct frame *f)
{
    const struct glint_plot *p = f->p;
    double step, v;
    char label[64];
    int k;

    /* grid and ticks: x */
    step = p->xtick;
    while ((p->xmax - p->xmin) / step > PLOT_MAX_TICKS) step *= 2.0;
    for (k = 0;; k++) {
        v = ceil(p->xmin / step - 1e-9) * step + k * step;
        if (v > p->xmax + 1e-9 * step) break;
        tick_label(label, sizeof label, v, step);
        glint_textbuf_printf(b,
                             "<line x1=\"%.2f\" y1=\"%.2f\" x2=\"%.2f\" y2=\"%.2f\" "
                             "stroke=\"#dddddd\"/>\n"
                             "<text x=\"%.2f\" y=\"%.2f\" text-anchor=\"middle\">%s</text>\n",
                             px(f, v), f->y0, px(f, v), f->y1, px(f, v), f->y1 + 16, label);
    }
    /* grid and ticks: y */
    step = p->ytick;
    while ((p->ymax - p->ymin) / step > PLOT_MAX_TICKS) step *= 2.0;
    for (k = 0;; k++) {
        v = ceil(p->ymin / step - 1e-9) * step + k * step;
        if (v > p->ymax + 1e-9 * step) break;
        tick_label(label, sizeof label, v, step);
        glint_textbuf_printf(b,
                             "<line x1=\"%.2f\" y1=\"%.2f\" x2=\"%.2f\" y2=\"%.2f\" "
                             "stroke=\"#dddddd\"/>\n"
                             "<text x=\"%.2f\" y=\"%.2f\" text-anchor=\"end\">%s</text>\n",
                             f->x0, py(f, v), f->x1, py(f, v), f->x0 - 6, py(f, v) + 4, label);
    }
    /* frame, title, axis labels */
    glint_textbuf_printf(b,
                         "<rect x=\"%.2f\" y=\"%.2f\" width=\"%.2f\" height=\"%.2f\" "
                         "fill=\"none\" stroke=\"#333333\"/>\n",
                         f->x0, f->y0, f->x1 - f->x0, f->y1 - f->y0);
    glint_textbuf_printf(b, "<text x=\"%.2f\" y=\"22\" text-anchor=\"middle\" "
                            "font-size=\"15\" font-weight=\"bold\">",
                         (f->x0 + f->x1) / 2);
    glint_textbuf_html(b, p->title ? p->title : "");
    glint_textbuf_printf(b, "</text>\n<text x=\"%.2f\" y=\"%d\" text-anchor=\"middle\">",
                         (f->x0 + f->x1) / 2, PLOT_HEIGHT - 10);
    glint_textbuf_html(b, p->xlabel ? p->xlabel : "");
    glint_textbuf_printf(b,
                         "</text>\n<text x=\"16\" y=\"%.2f\" text-anchor=\"middle\" "
                         "transform=\"rotate(-90 16 %.2f)\">",
                         (f->y0 + f->y1) / 2, (f->y0 + f->y1) / 2);
    glint_textbuf_html(b, p->ylabel ? p->ylabel : "");
    glint_textbuf_puts(b, "</text>\n");
}

static void curve(struct glint_textbuf *b, const struct frame *f,
                  const struct glint_plot_series *s)
{
    int i, open = 0;
    for (i = 0; i < s->n; i++) {
        double x = s->x[i], y = s->y[i];
        if (!isfinite(x) || !isfinite(y)) {
            if (open) glint_textbuf_puts(b, "\"/>\n");
            open = 0;
            continue;
        }
        /* clip to the axis range so a curve never draws over the labels */
        if (y > f->p->ymax) y = f->p->ymax;
        if (y < f->p->ymin) y = f->p->ymin;
        if (!open) {
            glint_textbuf_printf(b,
                                 "<polyline fill=\"none\" stroke=\"%s\" stroke-width=\"2\"%s "
                                 "points=\"",
                                 s->color, s->dashed ? " stroke-dasharray=\"6 4\"" : "");
            open = 1;
        }
        glint_textbuf_printf(b, "%.2f,%.2f ", px(f, x), py(f, y));
    }
    if (open) glint_textbuf_puts(b, "\"/>\n");
}

glint_status glint_plot_write_svg(const char *path, const struct glint_plot *p,
                                  struct glint_error *err)
{
    struct glint_textbuf b;
    struct frame f;
    glint_status st;
    int k;

    if (!(p->xmax > p->xmin) || !(p->ymax > p->ymin) || !(p->xtick > 0) || !(p->ytick > 0))
        return glint_error_set(err, GLINT_EINVALID,
                               "%s: the plot needs non-empty axis ranges and positive tick "
                               "spacings.", path);
    f.p = p;
    f.x0 = PLOT_MARGIN_LEFT;
    f.x1 = PLOT_WIDTH - PLOT_MARGIN_RIGHT;
    f.y0 = PLOT_MARGIN_TOP;
    f.y1 = PLOT_HEIGHT - PLOT_MARGIN_BOTTOM;

    glint_textbuf_init(&b);
    glint_textbuf_printf(&b,
                         "<?xml version=\"1.0\" encoding=\"UTF-8\"?>\n"
                         "<svg xmlns=\"http://www.w3.org/2000/svg\" width=\"%d\" height=\"%d\" "
                         "viewBox=\"0 0 %d %d\" font-family=\"sans-serif\" font-size=\"12\">\n"
                         "<rect width=\"100%%\" height=\"100%%\" fill=\"white\"/>\n",
                         PLOT_WIDTH, PLOT_HEIGHT, PLOT_WIDTH, PLOT_HEIGHT);
    axes(&b, &f);

    /* markers: dotted vertical lines with their label at the top */
    for (k = 0; k < p->nmarkers && k < GLINT_PLOT_MARKERS_MAX; k++) {
        double x = p->markers[k].x;
        if (!(x >= p->xmin && x <= p->xmax)) continue;
        glint_textbuf_printf(&b,
                             "<line x1=\"%.2f\" y1=\"%.2f\" x2=\"%.2f\" y2=\"%.2f\" "
                             "stroke=\"#777777\" stroke-dasharray=\"2 3\"/>\n"
                             "<text x=\"%.2f\" y=\"%.2f\" text-anchor=\"end\" fill=\"#555555\">",
                             px(&f, x), f.y0, px(&f, x), f.y1, px(&f, x) - 4,
                             f.y0 + 14 + 14 * k);
        glint_textbuf_html(&b, p->markers[k].label ? p->markers[k].label : "");
        glint_textbuf_puts(&b, "</text>\n");
    }

    for (k = 0; k < p->nseries && k < GLINT_PLOT_SERIES_MAX; k++) curve(&b, &f, &p->series[k]);

    /* legend, top (or bottom) left inside the plot area */
    for (k = 0; k < p->nseries && k < GLINT_PLOT_SERIES_MAX; k++) {
        int nshown = p->nseries < GLINT_PLOT_SERIES_MAX ? p->nseries : GLINT_PLOT_SERIES_MAX;
        double y = p->legend_bottom ? f.y1 - 12 - 18 * (nshown - 1 - k) : f.y0 + 16 + 18 * k;
        glint_textbuf_printf(&b,
                             "<line x1=\"%.2f\" y1=\"%.2f\" x2=\"%.2f\" y2=\"%.2f\" "
                             "stroke=\"%s\" stroke-width=\"2\"%s/>\n"
                             "<text x=\"%.2f\" y=\"%.2f\">",
                             f.x0 + 10, y, f.x0 + 36, y, p->series[k].color,
                             p->series[k].dashed ? " stroke-dasharray=\"6 4\"" : "", f.x0 + 42,
                             y + 4);
        glint_textbuf_html(&b, p->series[k].label ? p->series[k].label : "");
        glint_textbuf_puts(&b, "</text>\n");
    }
    glint_textbuf_puts(&b, "</svg>\n");
    st = glint_textbuf_write(&b, path, err);
    glint_textbuf_free(&b);
    return st;
}
