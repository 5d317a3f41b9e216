/* glint figures (figures.h). One look for both users: gnuplot enhanced text
 * (subscripts, θ), the y axis a little above 1 so total internal reflection's
 * R = 1 is not hidden in the frame, the legend where the curves are not, and each
 * marker labelled with its angle. */
#define _POSIX_C_SOURCE 200809L
#include "report/figures.h"

#include <math.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

#include "optics/curves.h"
#include "optics/snell.h"

/* Headroom of the reflectance and transmittance axes: 2 % above 1 keeps a curve at
 * exactly 1 (R under TIR, T at distance 0) visible above the frame line. */
#define FIGURE_YMAX 1.02
#define FIGURE_WIDTH 900
#define FIGURE_HEIGHT 560

static const char *const COLOR_RS = "#1f77b4";
static const char *const COLOR_RP = "#2ca02c";
static const char *const COLOR_R = "#d62728";
static const char *const COLOR_SCHLICK = "#9467bd";
static const char *const COLOR_SCHLICK2 = "#ff7f0e";
static const char *const COLOR_IDENTITY = "#999999";

static double deg(double rad) { return rad * 180.0 / GLINT_PI; }

void glint_figure_destroy(struct glint_figure *f)
{
    if (f == NULL) return;
    free(f->data);
    f->data = NULL;
}

/* Zeroes f and allocates nseries + 1 columns of n doubles (col[0] is x). */
static glint_status start(struct glint_figure *f, long n, int nseries, double **col,
                          struct glint_error *err)
{
    int k;
    memset(f, 0, sizeof *f);
    f->data = malloc((size_t)n * (size_t)(nseries + 1) * sizeof *f->data);
    if (f->data == NULL)
        return glint_error_set(err, GLINT_ENOMEM, "Out of memory for a figure of %ld points.", n);
    for (k = 0; k <= nseries; k++) col[k] = f->data + (size_t)k * (size_t)n;
    f->plot.title = f->title;
    f->plot.enhanced = 1;
    f->plot.width = FIGURE_WIDTH;
    f->plot.height = FIGURE_HEIGHT;
    return GLINT_OK;
}

static void series(struct glint_figure *f, const char *label, const double *x, const double *y,
                   long n, const char *color, int dashed)
{
    int k = f->plot.nseries;
    snprintf(f->labels[k], sizeof f->labels[k], "%s", label);
    glint_plot_add_series(&f->plot, f->labels[k], x, y, (int)n, color, dashed);
}

static void marker(struct glint_figure *f, double x_deg, const char *name)
{
    int k = f->plot.nmarkers++;
    snprintf(f->marks[k], sizeof f->marks[k], "%s %.2f°", name, x_deg);
    f->plot.markers[k].x = x_deg;
    f->plot.markers[k].label = f->marks[k];
}

/* The axes of an angle sweep, and the title "WHAT, MEDIA (n_1 = A to n_2 = B)". */
static glint_status angle_axes(struct glint_figure *f, const char *what, const char *media,
                               double n1, double n2, double step_deg, long *rows,
                               struct glint_error *err)
{
    *rows = glint_curves_angle_rows(step_deg);
    if (*rows == 0)
        return glint_error_set(err, GLINT_EINVALID,
                               "The angle step %g degrees is not in (0, 90] or gives more than "
                               "%ld points.",
                               step_deg, GLINT_CURVES_MAX_ROWS);
    if (media != NULL)
        snprintf(f->title, sizeof f->title, "%s, %s (n_1 = %g to n_2 = %g)", what, media, n1, n2);
    else
        snprintf(f->title, sizeof f->title, "%s, n_1 = %g to n_2 = %g", what, n1, n2);
    f->plot.xlabel = "angle of incidence θ_i (degrees)";
    f->plot.xmax = 90;
    f->plot.xtick = 10;
    return GLINT_OK;
}

glint_status glint_figure_fresnel(struct glint_figure *f, double n1, double n2, double step_deg,
                                  const char *media, struct glint_error *err)
{
    double *col[6], theta_c = 0.0, brewster = deg(atan2(n2, n1));
    long i, rows = glint_curves_angle_rows(step_deg);
    int has_c;
    glint_status st = start(f, rows > 0 ? rows : 1, 5, col, err);
    if (st == GLINT_OK)
        st = angle_axes(f, "Fresnel reflectance", media, n1, n2, step_deg, &rows, err);
    if (st != GLINT_OK) return st;
    for (i = 0; i < rows; i++) {
        struct glint_curves_fresnel_row r;
        double d = glint_curves_sweep_angle(i, rows, step_deg);
        glint_curves_fresnel_eval(n1, n2, d, glint_curves_cos_deg(d), glint_curves_sin_deg(d), &r);
        col[0][i] = d;
        col[1][i] = r.rs;
        col[2][i] = r.rp;
        col[3][i] = r.r;
        col[4][i] = r.schlick;
        col[5][i] = r.schlick2;
    }
    f->plot.ylabel = "reflectance";
    f->plot.ymax = FIGURE_YMAX;
    f->plot.ytick = 0.1;
    /* the markers' labels hang from the top and every curve starts near R0 at the
     * bottom left: the legend goes between them */
    f->plot.key = GLINT_PLOT_KEY_CENTER_LEFT;
    series(f, "R_s (s-polarised)", col[0], col[1], rows, COLOR_RS, 0);
    series(f, "R_p (p-polarised)", col[0], col[2], rows, COLOR_RP, 0);
    series(f, "R exact (R_s + R_p)/2", col[0], col[3], rows, COLOR_R, 0);
    series(f, "Schlick (cos θ_i)", col[0], col[4], rows, COLOR_SCHLICK, 1);
    series(f, "Schlick2 (cos θ_t, 1 under TIR)", col[0], col[5], rows, COLOR_SCHLICK2, 2);
    has_c = glint_critical_angle(n1, n2, &theta_c);
    if (has_c) marker(f, deg(theta_c), "critical angle");
    /* Brewster's angle atan(n2 / n1), where Rp = 0; with n1 = n2 nothing reflects */
    if (n1 != n2) marker(f, brewster, "Brewster");
    if (has_c)
        snprintf(f->note, sizeof f->note,
                 "n_i = %g to n_t = %g: Brewster's angle %.2f deg, critical angle %.2f deg "
                 "(total internal reflection beyond it).",
                 n1, n2, brewster, deg(theta_c));
    else
        snprintf(f->note, sizeof f->note, "n_i = %g to n_t = %g: Brewster's angle %.2f deg.", n1,
                 n2, brewster);
    return GLINT_OK;
}

glint_status glint_figure_snell(struct glint_figure *f, double n1, double n2, double step_deg,
                                const char *media, struct glint_error *err)
{
    double *col[3], theta_c = 0.0;
    long i, rows = glint_curves_angle_rows(step_deg);
    int has_c;
    glint_status st = start(f, rows > 0 ? rows : 1, 2, col, err);
    if (st == GLINT_OK) st = angle_axes(f, "Snell refraction", media, n1, n2, step_deg, &rows, err);
    if (st != GLINT_OK) return st;
    for (i = 0; i < rows; i++) {
        struct glint_curves_snell_row r;
        glint_curves_snell_eval(n1, n2, glint_curves_sweep_angle(i, rows, step_deg), &r);
        col[0][i] = r.theta_i_deg;
        col[1][i] = r.theta_t_deg; /* NaN under TIR: the line ends there */
        col[2][i] = r.theta_i_deg;
    }
    f->plot.ylabel = "angle of refraction θ_t (degrees)";
    f->plot.ymax = 90;
    f->plot.ytick = 10;
    series(f, "θ_t (Snell's law)", col[0], col[1], rows, COLOR_R, 0);
    series(f, "θ_t = θ_i (no refraction)", col[0], col[2], rows, COLOR_IDENTITY, 1);
    has_c = glint_critical_angle(n1, n2, &theta_c);
    if (has_c) marker(f, deg(theta_c), "critical angle");
    if (has_c)
        snprintf(f->note, sizeof f->note,
                 "n_i = %g to n_t = %g: the curve ends at the critical angle %.2f deg; "
                 "beyond it the CSV marks total internal reflection (tir = 1).",
                 n1, n2, deg(theta_c));
    else
        snprintf(f->note, sizeof f->note,
                 "n_i = %g to n_t = %g: grazing incidence refracts to %.2f deg.", n1, n2,
                 col[1][rows - 1]);
    return GLINT_OK;
}

glint_status glint_figure_beer(struct glint_figure *f, glint_vec3 sigma, double max_distance,
                               long steps, struct glint_error *err)
{
    double *col[4];
    long i;
    char label[96];
    glint_status st;
    if (steps < 1 || steps > GLINT_CURVES_MAX_ROWS)
        return glint_error_set(err, GLINT_EINVALID,
                               "The Beer figure needs 1 to %ld intervals, got %ld.",
                               GLINT_CURVES_MAX_ROWS, steps);
    if ((st = start(f, steps + 1, 3, col, err)) != GLINT_OK) return st;
    for (i = 0; i <= steps; i++) {
        struct glint_curves_beer_row r;
        glint_curves_beer_eval(sigma, glint_curves_beer_distance(i, steps, max_distance), &r);
        col[0][i] = r.distance;
        col[1][i] = r.t_r;
        col[2][i] = r.t_g;
        col[3][i] = r.t_b;
    }
    snprintf(f->title, sizeof f->title, "Beer-Lambert transmittance, c = (%g, %g, %g) per unit",
             sigma.x, sigma.y, sigma.z);
    f->plot.xlabel = "distance travelled in the medium x (scene units)";
    f->plot.ylabel = "transmittance e^{-c x}";
    f->plot.xmax = max_distance;
    f->plot.ymax = FIGURE_YMAX;
    f->plot.ytick = 0.1;
    /* every curve starts at 1 and falls: the lower left stays empty */
    f->plot.key = GLINT_PLOT_KEY_BOTTOM_LEFT;
    snprintf(label, sizeof label, "red, c_R = %g", sigma.x);
    series(f, label, col[0], col[1], steps + 1, COLOR_R, 0);
    snprintf(label, sizeof label, "green, c_G = %g", sigma.y);
    series(f, label, col[0], col[2], steps + 1, COLOR_RP, 0);
    snprintf(label, sizeof label, "blue, c_B = %g", sigma.z);
    series(f, label, col[0], col[3], steps + 1, COLOR_RS, 0);
    snprintf(f->note, sizeof f->note,
             "Absorption (c_R, c_G, c_B) = (%g, %g, %g) per unit over 0..%g units; the CSV "
             "is the one `glint curves beer` prints.",
             sigma.x, sigma.y, sigma.z, max_distance);
    return GLINT_OK;
}
