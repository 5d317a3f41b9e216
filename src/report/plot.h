/* glint report: line plots as self-contained SVG files (no scripts, no external
 * fonts or styles), so the report works offline and the plots scale in a browser.
 * Nothing here allocates memory that the caller must free. */
#ifndef GLINT_PLOT_H
#define GLINT_PLOT_H

#include "util/error.h"

#define GLINT_PLOT_SERIES_MAX 8
#define GLINT_PLOT_MARKERS_MAX 4

/* One curve. A non-finite y (NaN) breaks the line there, e.g. where a transmitted
 * angle does not exist (total internal reflection). */
struct glint_plot_series {
    const char *label;
    const double *x, *y;
    int n;
    const char *color; /* any SVG colour, e.g. "#1f77b4" */
    int dashed;
};

/* A labelled vertical line, e.g. the critical angle or Brewster's angle. */
struct glint_plot_marker {
    double x;
    const char *label;
};

struct glint_plot {
    const char *title, *xlabel, *ylabel;
    double xmin, xmax, ymin, ymax; /* axis ranges (data outside is clipped) */
    double xtick, ytick;           /* tick spacing, > 0 */
    int nseries;
    struct glint_plot_series series[GLINT_PLOT_SERIES_MAX];
    int nmarkers;
    struct glint_plot_marker markers[GLINT_PLOT_MARKERS_MAX];
    int legend_bottom; /* legend at the bottom left instead of the top left */
};

/* Writes p as an SVG of fixed pixel size (width and height attributes are set, so
 * an <img> of it has a natural size) to path, atomically. GLINT_EINVALID for an
 * empty axis range or a tick spacing <= 0. */
glint_status glint_plot_write_svg(const char *path, const struct glint_plot *p,
                                  struct glint_error *err);

#endif
