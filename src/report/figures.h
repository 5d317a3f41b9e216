/* glint figures: the optics figures (Fresnel reflectance, Snell refraction, Beer
 * absorption) built once, for `glint curves ... --plot` and for the report's
 * curves, from the same src/optics functions the tracer calls (through
 * optics/curves.h). A figure owns its data; glint_figure_destroy frees it. Draw it
 * with glint_plot_write_svg(path, &figure.plot, err). */
#ifndef GLINT_FIGURES_H
#define GLINT_FIGURES_H

#include "util/error.h"
#include "util/plot.h"
#include "util/vec3.h"

#define GLINT_FIGURE_TEXT_MAX 256

struct glint_figure {
    struct glint_plot plot;          /* points into the arrays and texts below */
    double *data;                    /* malloc'd columns: x first, then one per series */
    char title[GLINT_FIGURE_TEXT_MAX];
    char marks[GLINT_PLOT_MARKERS_MAX][64];
    char labels[GLINT_PLOT_SERIES_MAX][96];
    char note[GLINT_FIGURE_TEXT_MAX]; /* one sentence: what is plotted, its angles */
};

/* Rs, Rp, exact R and the two Schlick forms against theta_i from n1 into n2, with
 * the critical angle (n1 > n2) and Brewster's angle (n1 != n2) marked. media, if
 * not NULL, names the interface in the title ("air to glass"). step_deg as
 * glint_curves_angle_rows accepts it. GLINT_EINVALID, GLINT_ENOMEM. */
glint_status glint_figure_fresnel(struct glint_figure *f, double n1, double n2, double step_deg,
                                  const char *media, struct glint_error *err);

/* theta_t against theta_i (the line ends at the critical angle) and theta_t = theta_i. */
glint_status glint_figure_snell(struct glint_figure *f, double n1, double n2, double step_deg,
                                const char *media, struct glint_error *err);

/* Transmittance exp(-c x) per channel over 0..max_distance in `steps` intervals. */
glint_status glint_figure_beer(struct glint_figure *f, glint_vec3 sigma, double max_distance,
                               long steps, struct glint_error *err);

void glint_figure_destroy(struct glint_figure *f);

#endif
