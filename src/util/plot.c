/* glint plots (plot.h): a gnuplot script with the data inline, run by gnuplot. */
#define _POSIX_C_SOURCE 200809L
#include "util/plot.h"

#include <fcntl.h>
#include <math.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>
#include <sys/stat.h>
#include <unistd.h>

#include "util/fileio.h"
#include "util/process.h"

/* At most this many ticks per axis; finer spacings are doubled until they fit,
 * so tick labels never overlap. */
#define PLOT_MAX_TICKS 20
/* Longest gnuplot error line quoted in a message (the first line names the
 * problem; the rest is context). */
#define PLOT_ERROR_QUOTE_MAX 300

/* s as a gnuplot single-quoted string ('' stands for '). */
static void gp_quote(struct glint_textbuf *b, const char *s)
{
    glint_textbuf_puts(b, "'");
    for (; s && *s; s++) {
        if (*s == '\'')
            glint_textbuf_puts(b, "''");
        else if (*s == '\n')
            glint_textbuf_puts(b, " ");
        else
            glint_textbuf_append(b, s, 1);
    }
    glint_textbuf_puts(b, "'");
}

/* s as a double-quoted field of a datablock (no quotes or newlines inside). */
static void data_text(struct glint_textbuf *b, const char *s)
{
    glint_textbuf_puts(b, "\"");
    for (; s && *s; s++) glint_textbuf_append(b, (*s == '"' || *s == '\n') ? "'" : s, 1);
    glint_textbuf_puts(b, "\"");
}

static double thin_ticks(double step, double range)
{
    while (range / step > PLOT_MAX_TICKS) step *= 2.0;
    return step;
}

static glint_status check(const struct glint_plot *p, const char *what, struct glint_error *err)
{
    int k;
    if ((!p->xauto && !(p->xmax > p->xmin)) || (!p->yauto && !(p->ymax > p->ymin)))
        return glint_error_set(err, GLINT_EINVALID, "%s: the plot needs non-empty axis ranges.",
                               what);
    if (!(p->xtick >= 0.0) || !(p->ytick >= 0.0) || isinf(p->xtick) || isinf(p->ytick))
        return glint_error_set(err, GLINT_EINVALID,
                               "%s: the plot's tick spacings must be finite and >= 0.", what);
    if (p->logy && !p->yauto && !(p->ymin > 0.0))
        return glint_error_set(err, GLINT_EINVALID,
                               "%s: a logarithmic y axis needs ymin > 0, got %g.", what, p->ymin);
    if (p->nseries < 0 || p->nseries > GLINT_PLOT_SERIES_MAX || p->nmarkers < 0 ||
        p->nmarkers > GLINT_PLOT_MARKERS_MAX || p->width < 0 || p->height < 0)
        return glint_error_set(err, GLINT_EINVALID,
                               "%s: at most %d series and %d markers, and a size >= 0.", what,
                               GLINT_PLOT_SERIES_MAX, GLINT_PLOT_MARKERS_MAX);
    for (k = 0; k < p->nseries; k++)
        if (p->series[k].n < 0 || (p->series[k].n > 0 && (!p->series[k].x || !p->series[k].y)))
            return glint_error_set(err, GLINT_EINVALID, "%s: series %d has no data arrays.",
                                   what, k + 1);
    return GLINT_OK;
}

struct glint_plot_series *glint_plot_add_series(struct glint_plot *p, const char *label,
                                                const double *x, const double *y, int n,
                                                const char *color, int dashed)
{
    struct glint_plot_series *s;
    if (p->nseries < 0 || p->nseries >= GLINT_PLOT_SERIES_MAX) return NULL;
    s = &p->series[p->nseries++];
    memset(s, 0, sizeof *s);
    s->label = label;
    s->x = x;
    s->y = y;
    s->n = n;
    s->color = color;
    s->dashed = dashed;
    return s;
}

/* The data: one datablock per series, a blank line where the curve breaks. */
static void script_data(struct glint_textbuf *b, const struct glint_plot *p)
{
    int k, i;
    for (k = 0; k < p->nseries; k++) {
        const struct glint_plot_series *s = &p->series[k];
        glint_textbuf_printf(b, "$d%d << EOD\n", k);
        for (i = 0; i < s->n; i++) {
            if (!isfinite(s->x[i]) || !isfinite(s->y[i])) {
                glint_textbuf_puts(b, "\n");
                continue;
            }
            glint_textbuf_printf(b, "%.17g %.17g", s->x[i], s->y[i]);
            if (s->point_labels) {
                glint_textbuf_puts(b, " ");
                data_text(b, s->point_labels[i]);
            }
            glint_textbuf_puts(b, "\n");
        }
        glint_textbuf_puts(b, "EOD\n");
    }
}

/* The terminal, texts, legend and axes. */
static void script_axes(struct glint_textbuf *b, const struct glint_plot *p, const char *svg_path)
{
    static const char *const keys[] = {"set key top left box opaque\n",
                                       "set key bottom left box opaque\n",
                                       "set key top right box opaque\n",
                                       "set key left center box opaque\n", "set key off\n"};
    glint_textbuf_printf(b,
                         "set terminal svg size %d,%d fixed %s font 'sans,12' "
                         "background rgb 'white'\nset encoding utf8\nset output ",
                         p->width ? p->width : GLINT_PLOT_DEFAULT_WIDTH,
                         p->height ? p->height : GLINT_PLOT_DEFAULT_HEIGHT,
                         p->enhanced ? "enhanced" : "noenhanced");
    gp_quote(b, svg_path);
    glint_textbuf_puts(b, "\nset title ");
    gp_quote(b, p->title ? p->title : "");
    glint_textbuf_puts(b, "\nset xlabel ");
    gp_quote(b, p->xlabel ? p->xlabel : "");
    glint_textbuf_puts(b, "\nset ylabel ");
    gp_quote(b, p->ylabel ? p->ylabel : "");
    glint_textbuf_puts(b, "\nset grid\n");
    glint_textbuf_puts(b, keys[(unsigned)p->key <= GLINT_PLOT_KEY_NONE ? p->key : 0]);
    if (p->logy) glint_textbuf_puts(b, "set logscale y\n");
    /* autoscaled data get a margin so the end points and their labels stay inside */
    if (p->xauto || p->yauto)
        glint_textbuf_puts(b, "set offsets graph 0.05, graph 0.1, graph 0.05, graph 0.05\n");
    if (p->xauto)
        glint_textbuf_puts(b, "set autoscale x\n");
    else
        glint_textbuf_printf(b, "set xrange [%.17g:%.17g]\n", p->xmin, p->xmax);
    if (p->yauto)
        glint_textbuf_puts(b, "set autoscale y\n");
    else
        glint_textbuf_printf(b, "set yrange [%.17g:%.17g]\n", p->ymin, p->ymax);
    if (p->xtick > 0.0)
        glint_textbuf_printf(b, "set xtics %.17g\n",
                             p->xauto ? p->xtick : thin_ticks(p->xtick, p->xmax - p->xmin));
    if (p->ytick > 0.0 && !p->logy)
        glint_textbuf_printf(b, "set ytics %.17g\n",
                             p->yauto ? p->ytick : thin_ticks(p->ytick, p->ymax - p->ymin));
}

/* Markers: dashed vertical lines, the label along the line from the top. */
static void script_markers(struct glint_textbuf *b, const struct glint_plot *p)
{
    int k;
    for (k = 0; k < p->nmarkers; k++) {
        double x = p->markers[k].x;
        if (!isfinite(x) || (!p->xauto && !(x >= p->xmin && x <= p->xmax))) continue;
        glint_textbuf_printf(b,
                             "set arrow from %.17g, graph 0 to %.17g, graph 1 nohead dt 2 "
                             "lw 1.5 lc rgb '#595959' front\nset label ",
                             x, x);
        gp_quote(b, p->markers[k].label ? p->markers[k].label : "");
        glint_textbuf_printf(b,
                             " at %.17g, graph 0.97 right rotate by 90 offset -0.8,0 "
                             "tc rgb '#404040' front\n",
                             x);
    }
}

/* The plot command: one line (and its point labels) per series. */
static void script_plot(struct glint_textbuf *b, const struct glint_plot *p)
{
    int k, first = 1;
    for (k = 0; k < p->nseries; k++) {
        const struct glint_plot_series *s = &p->series[k];
        /* gnuplot dash types: 1 solid, 2 dashed, 4 dash-dot */
        int dt = s->dashed == 2 ? 4 : s->dashed ? 2 : 1;
        glint_textbuf_printf(b, "%s$d%d using 1:2 with %s lw 2 dt %d lc rgb ",
                             first ? "plot " : ", \\\n     ", k,
                             s->points ? "linespoints pt 7 ps 0.6" : "lines", dt);
        gp_quote(b, s->color ? s->color : "black");
        glint_textbuf_puts(b, " title ");
        gp_quote(b, s->label ? s->label : "");
        first = 0;
        if (s->point_labels)
            glint_textbuf_printf(b, ", \\\n     $d%d using 1:2:3 with labels offset 0.8,0.8 left "
                                    "font ',10' notitle", k);
    }
    /* a plot without series still draws its axes */
    if (first) glint_textbuf_puts(b, "plot NaN notitle");
    glint_textbuf_puts(b, "\nset output\n");
}

glint_status glint_plot_script(struct glint_textbuf *b, const struct glint_plot *p,
                               const char *svg_path, struct glint_error *err)
{
    glint_status st = check(p, svg_path, err);
    if (st != GLINT_OK) return st;
    script_data(b, p);
    script_axes(b, p, svg_path);
    script_markers(b, p);
    script_plot(b, p);
    return b->failed ? glint_error_set(err, GLINT_ENOMEM, "%s: out of memory for the plot.",
                                       svg_path)
                     : GLINT_OK;
}

/* The first line of gnuplot's error output (in path), for the message. */
static void first_error_line(const char *path, char *out, size_t size)
{
    struct glint_error ignored;
    char *text = NULL, *line;
    size_t len = 0;
    out[0] = '\0';
    if (glint_fileio_read_all(path, &text, &len, &ignored) != GLINT_OK) return;
    /* gnuplot echoes the script line, then a caret line, then the error: take the
     * first line that is neither empty nor only blanks and a caret */
    for (line = strtok(text, "\n"); line; line = strtok(NULL, "\n")) {
        const char *c = line;
        while (*c == ' ' || *c == '^' || *c == '\t') c++;
        if (*c == '\0') continue;
        snprintf(out, size, "%.*s", PLOT_ERROR_QUOTE_MAX, c);
        if (strstr(c, "line") || strstr(c, "rror") || strstr(c, "arning")) break;
    }
    free(text);
}

glint_status glint_plot_write_svg(const char *path, const struct glint_plot *p,
                                  struct glint_error *err)
{
    char base[4200], script_path[4200], svg_tmp[4200], err_path[4200], why[PLOT_ERROR_QUOTE_MAX + 8];
    char not_found[GLINT_ERROR_MESSAGE_MAX];
    struct glint_textbuf script;
    struct glint_process_options po;
    struct glint_process_result pr;
    struct stat sb;
    const char *args[3];
    glint_status st;

    if ((st = check(p, path, err)) != GLINT_OK) return st;
    if ((st = glint_fileio_check_writable(path, err)) != GLINT_OK) return st;
    snprintf(base, sizeof base, "%s.gp", path);
    if ((st = glint_fileio_temp_path(path, svg_tmp, sizeof svg_tmp, err)) != GLINT_OK ||
        (st = glint_fileio_temp_path(base, script_path, sizeof script_path, err)) != GLINT_OK)
        return st;
    snprintf(base, sizeof base, "%s.gnuplot-err", path);
    if ((st = glint_fileio_temp_path(base, err_path, sizeof err_path, err)) != GLINT_OK) return st;

    glint_textbuf_init(&script);
    st = glint_plot_script(&script, p, svg_tmp, err);
    if (st == GLINT_OK) st = glint_textbuf_write(&script, script_path, err);
    glint_textbuf_free(&script);
    if (st != GLINT_OK) return st;
    args[0] = "gnuplot";
    args[1] = script_path;
    args[2] = NULL;

    /* gnuplot SCRIPT, stdout to /dev/null, stderr kept for the message; no shell */
    glint_process_options_init(&po, args);
    po.stderr_path = err_path;
    snprintf(not_found, sizeof not_found,
             "Cannot draw %s: gnuplot is not installed or not on PATH "
             "(scripts/install-deps.sh installs gnuplot-nox).",
             path);
    po.not_found = not_found;
    st = glint_process_run(&po, &pr, err);
    if (st == GLINT_OK && pr.exit_code != 0) {
        first_error_line(err_path, why, sizeof why);
        st = glint_error_set(err, GLINT_EIO, "gnuplot failed drawing %s%s%s", path,
                             why[0] ? ": " : ".", why);
    } else if (st == GLINT_OK && (stat(svg_tmp, &sb) != 0 || sb.st_size == 0)) {
        st = glint_error_set(err, GLINT_EIO, "gnuplot wrote no SVG for %s.", path);
    } else if (st == GLINT_OK) {
        st = glint_fileio_commit(svg_tmp, path, err);
    }
    remove(script_path);
    remove(err_path);
    if (st != GLINT_OK) remove(svg_tmp);
    return st;
}
