/* glint plots: line plots drawn by gnuplot (SVG terminal), the one plotting code
 * of `glint curves --plot`, the report's optics curves and the cost study. The
 * data go inline into a gnuplot script (datablocks), gnuplot writes the SVG to a
 * temporary file beside the target, and the file is renamed into place, so a
 * reader never sees a half-written plot. The SVG has fixed width and height
 * attributes (an <img> of it has a natural size) and no scripts or external files.
 * gnuplot must be on PATH (scripts/install-deps.sh installs gnuplot-nox); when it
 * is missing the write fails with GLINT_EIO and says so. */
#ifndef GLINT_PLOT_H
#define GLINT_PLOT_H

#include "util/textbuf.h"
#include "util/error.h"

#define GLINT_PLOT_SERIES_MAX 8
#define GLINT_PLOT_MARKERS_MAX 4

/* Size of the SVG when glint_plot.width / height are 0. */
#define GLINT_PLOT_DEFAULT_WIDTH 640
#define GLINT_PLOT_DEFAULT_HEIGHT 400

/* One curve. A non-finite x or y (NaN) breaks the line there, e.g. where a
 * transmitted angle does not exist (total internal reflection). */
struct glint_plot_series {
    const char *label;
    const double *x, *y;
    int n;
    const char *color;               /* "#rrggbb" or a gnuplot colour name */
    int dashed;                      /* 0 solid, 1 dashed, 2 dash-dot */
    int points;                      /* 1: a dot at every point as well */
    const char *const *point_labels; /* NULL, or n texts written beside the points */
};

/* A labelled vertical line, e.g. the critical angle or Brewster's angle. */
struct glint_plot_marker {
    double x;
    const char *label;
};

enum glint_plot_key {
    GLINT_PLOT_KEY_TOP_LEFT = 0,
    GLINT_PLOT_KEY_BOTTOM_LEFT,
    GLINT_PLOT_KEY_TOP_RIGHT,
    GLINT_PLOT_KEY_CENTER_LEFT,
    GLINT_PLOT_KEY_NONE
};

struct glint_plot {
    const char *title, *xlabel, *ylabel;
    double xmin, xmax, ymin, ymax; /* axis ranges (data outside is clipped) */
    int xauto, yauto;              /* 1: that range comes from the data instead */
    double xtick, ytick;           /* tick spacing; 0: gnuplot chooses */
    int logy;                      /* 1: logarithmic y axis (ymin > 0 if given) */
    int enhanced;                  /* 1: gnuplot enhanced text (n_1, {/Symbol q}) */
    enum glint_plot_key key;       /* where the legend goes */
    int width, height;             /* SVG size in pixels; 0: the defaults */
    int nseries;
    struct glint_plot_series series[GLINT_PLOT_SERIES_MAX];
    int nmarkers;
    struct glint_plot_marker markers[GLINT_PLOT_MARKERS_MAX];
};

/* Appends a series (solid or dashed, no point marks or labels) to p and returns
 * it, or NULL when p already has GLINT_PLOT_SERIES_MAX series. */
struct glint_plot_series *glint_plot_add_series(struct glint_plot *p, const char *label,
                                                const double *x, const double *y, int n,
                                                const char *color, int dashed);

/* Appends the gnuplot script that draws p into svg_path (as written in the
 * script's `set output`) to b. GLINT_EINVALID for an empty axis range, a negative
 * tick spacing, a non-positive ymin on a log axis, or too many series/markers. */
glint_status glint_plot_script(struct glint_textbuf *b, const struct glint_plot *p,
                               const char *svg_path, struct glint_error *err);

/* Draws p with gnuplot into path, atomically. GLINT_EINVALID as above; GLINT_EIO
 * when path cannot be written, gnuplot is not installed or gnuplot fails (its
 * first error line is in the message). */
glint_status glint_plot_write_svg(const char *path, const struct glint_plot *p,
                                  struct glint_error *err);

#endif
