/* glint report: the optics curves (Fresnel, Snell, Beer) as CSV and SVG. The CSV
 * is the one of `glint curves` (optics/curves.h, the functions of src/optics/ that
 * the tracer calls) and the plots are gnuplot's (report/plot.h), so the report
 * shows what the renderer computes in the same columns the CLI prints. */
#define _POSIX_C_SOURCE 200809L
#include <math.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

#include "optics/curves.h"
#include "optics/snell.h"
#include "report/plot.h"
#include "report/report_internal.h"
#include "util/fileio.h"

/* Indices of the course notes' media (air 1, water 1.333, crown glass 1.5; the
 * same values as HARD_CASES.md). */
#define CURVE_IOR_AIR 1.0
#define CURVE_IOR_WATER 1.333
#define CURVE_IOR_GLASS 1.5
/* Angle step of the Fresnel and Snell sweeps: 0.25 degrees gives 361 points, fine
 * enough that the line shows the knee at the critical angle. */
#define CURVE_STEP_DEG 0.25
#define CURVE_ANGLE_POINTS 361
/* Beer curve: absorption of a reddish-absorbing liquid (per scene unit, R, G, B)
 * over 0..5 units, the size range of the course scenes' objects, in 200 steps. */
#define CURVE_BEER_SIGMA_R 0.9
#define CURVE_BEER_SIGMA_G 0.35
#define CURVE_BEER_SIGMA_B 0.1
#define CURVE_BEER_MAX_DISTANCE 5.0
#define CURVE_BEER_STEPS 200
#define CURVE_BEER_POINTS (CURVE_BEER_STEPS + 1)

static const char *const COLOR_RS = "#1f77b4";
static const char *const COLOR_RP = "#2ca02c";
static const char *const COLOR_R = "#d62728";
static const char *const COLOR_SCHLICK = "#9467bd";
static const char *const COLOR_SCHLICK2 = "#ff7f0e";

static double deg(double rad) { return rad * 180.0 / GLINT_PI; }

static void curve_path(char *buf, size_t size, const char *out_dir, const char *id,
                       const char *ext)
{
    snprintf(buf, size, "%s/curves/%s.%s", out_dir, id, ext);
}

static void add_curve(struct glint_report *r, const char *id, const char *title,
                      const char *note)
{
    struct glint_report_curve *c;
    if (r->ncurves >= GLINT_REPORT_CURVES_MAX) return;
    c = &r->curves[r->ncurves++];
    snprintf(c->id, sizeof c->id, "%s", id);
    snprintf(c->title, sizeof c->title, "%s", title);
    snprintf(c->note, sizeof c->note, "%s", note);
}

/* The arguments of one CSV: an angle sweep (n1, n2) or the Beer sweep. */
struct csv_args {
    const char *kind; /* "fresnel", "snell" or "beer" */
    double n1, n2;
    glint_vec3 sigma;
};

/* Writes OUT/curves/ID.csv with optics/curves.h, atomically. */
static glint_status write_csv(const char *out_dir, const char *id, const struct csv_args *a,
                              struct glint_error *err)
{
    char path[GLINT_REPORT_PATH_MAX + 64];
    char *data = NULL;
    size_t len = 0;
    glint_status st;
    FILE *f = open_memstream(&data, &len);
    curve_path(path, sizeof path, out_dir, id, "csv");
    if (f == NULL) return glint_error_set(err, GLINT_EIO, "%s: out of memory.", path);
    if (strcmp(a->kind, "fresnel") == 0)
        st = glint_curves_fresnel_csv(f, a->n1, a->n2, CURVE_STEP_DEG, err);
    else if (strcmp(a->kind, "snell") == 0)
        st = glint_curves_snell_csv(f, a->n1, a->n2, CURVE_STEP_DEG, err);
    else
        st = glint_curves_beer_csv(f, a->sigma, CURVE_BEER_MAX_DISTANCE, CURVE_BEER_STEPS, err);
    if (fclose(f) != 0 && st == GLINT_OK)
        st = glint_error_set(err, GLINT_EIO, "%s: out of memory.", path);
    if (st == GLINT_OK) st = glint_fileio_write_atomic(path, data, len, err);
    free(data);
    return st;
}

/* Fresnel reflectance against the angle of incidence: exact Rs, Rp, R and the
 * two Schlick forms, from n_i into n_t. */
static glint_status fresnel_curve(struct glint_report *r, const char *out_dir, const char *id,
                                  const char *title, double n_i, double n_t,
                                  struct glint_error *err)
{
    static double x[CURVE_ANGLE_POINTS], rs[CURVE_ANGLE_POINTS], rp[CURVE_ANGLE_POINTS],
        rr[CURVE_ANGLE_POINTS], s1[CURVE_ANGLE_POINTS], s2[CURVE_ANGLE_POINTS];
    const struct csv_args a = {"fresnel", n_i, n_t, {0, 0, 0}};
    const long rows = glint_curves_angle_rows(CURVE_STEP_DEG);
    struct glint_plot p;
    char path[GLINT_REPORT_PATH_MAX + 64], note[256];
    double theta_c = 0.0;
    int i, has_c;
    glint_status st;

    if (rows != CURVE_ANGLE_POINTS)
        return glint_error_set(err, GLINT_EINVALID, "The curve step gives %ld points, not %d.",
                               rows, CURVE_ANGLE_POINTS);
    if ((st = write_csv(out_dir, id, &a, err)) != GLINT_OK) return st;
    for (i = 0; i < CURVE_ANGLE_POINTS; i++) {
        struct glint_curves_fresnel_row f;
        double th = glint_curves_sweep_angle(i, rows, CURVE_STEP_DEG);
        glint_curves_fresnel_eval(n_i, n_t, th, glint_curves_cos_deg(th),
                                  glint_curves_sin_deg(th), &f);
        x[i] = th;
        rs[i] = f.rs;
        rp[i] = f.rp;
        rr[i] = f.r;
        s1[i] = f.schlick;
        s2[i] = f.schlick2;
    }

    memset(&p, 0, sizeof p);
    p.title = title;
    p.xlabel = "angle of incidence theta_i (degrees)";
    p.ylabel = "reflectance";
    p.xmin = 0;
    p.xmax = 90;
    p.ymin = 0;
    p.ymax = 1;
    p.xtick = 10;
    p.ytick = 0.1;
    glint_plot_add_series(&p, "Rs (s-polarised)", x, rs, CURVE_ANGLE_POINTS, COLOR_RS, 0);
    glint_plot_add_series(&p, "Rp (p-polarised)", x, rp, CURVE_ANGLE_POINTS, COLOR_RP, 0);
    glint_plot_add_series(&p, "R exact (Rs+Rp)/2", x, rr, CURVE_ANGLE_POINTS, COLOR_R, 0);
    glint_plot_add_series(&p, "Schlick (cos_i)", x, s1, CURVE_ANGLE_POINTS, COLOR_SCHLICK, 1);
    glint_plot_add_series(&p, "Schlick2 (cos_t, 1 under TIR)", x, s2, CURVE_ANGLE_POINTS,
                          COLOR_SCHLICK2, 2);
    /* Brewster's angle atan(n_t / n_i), where Rp = 0 */
    p.markers[p.nmarkers++] = (struct glint_plot_marker){deg(atan(n_t / n_i)), "Brewster"};
    has_c = glint_critical_angle(n_i, n_t, &theta_c);
    if (has_c) p.markers[p.nmarkers++] = (struct glint_plot_marker){deg(theta_c), "critical"};
    curve_path(path, sizeof path, out_dir, id, "svg");
    st = glint_plot_write_svg(path, &p, err);
    if (st != GLINT_OK) return st;
    if (has_c)
        snprintf(note, sizeof note,
                 "n_i = %g to n_t = %g: Brewster's angle %.2f deg, critical angle %.2f deg "
                 "(total internal reflection beyond it).",
                 n_i, n_t, deg(atan(n_t / n_i)), deg(theta_c));
    else
        snprintf(note, sizeof note, "n_i = %g to n_t = %g: Brewster's angle %.2f deg.", n_i,
                 n_t, deg(atan(n_t / n_i)));
    add_curve(r, id, title, note);
    return GLINT_OK;
}

/* Transmitted angle against the angle of incidence (Snell's law); no point under
 * total internal reflection. */
static glint_status snell_curve(struct glint_report *r, const char *out_dir, const char *id,
                                const char *title, double n_i, double n_t,
                                struct glint_error *err)
{
    static double x[CURVE_ANGLE_POINTS], y[CURVE_ANGLE_POINTS], ident[CURVE_ANGLE_POINTS];
    const struct csv_args a = {"snell", n_i, n_t, {0, 0, 0}};
    const long rows = glint_curves_angle_rows(CURVE_STEP_DEG);
    struct glint_plot p;
    char path[GLINT_REPORT_PATH_MAX + 64], note[256];
    double theta_c = 0.0;
    int i, has_c;
    glint_status st;

    if (rows != CURVE_ANGLE_POINTS)
        return glint_error_set(err, GLINT_EINVALID, "The curve step gives %ld points, not %d.",
                               rows, CURVE_ANGLE_POINTS);
    if ((st = write_csv(out_dir, id, &a, err)) != GLINT_OK) return st;
    for (i = 0; i < CURVE_ANGLE_POINTS; i++) {
        struct glint_curves_snell_row s;
        glint_curves_snell_eval(n_i, n_t, glint_curves_sweep_angle(i, rows, CURVE_STEP_DEG), &s);
        x[i] = s.theta_i_deg;
        ident[i] = s.theta_i_deg;
        y[i] = s.theta_t_deg; /* NaN under TIR: the line ends there */
    }

    memset(&p, 0, sizeof p);
    p.title = title;
    p.xlabel = "angle of incidence theta_i (degrees)";
    p.ylabel = "transmitted angle theta_t (degrees)";
    p.xmin = 0;
    p.xmax = 90;
    p.ymin = 0;
    p.ymax = 90;
    p.xtick = 10;
    p.ytick = 10;
    glint_plot_add_series(&p, "theta_t (Snell)", x, y, CURVE_ANGLE_POINTS, COLOR_R, 0);
    glint_plot_add_series(&p, "theta_t = theta_i (no refraction)", x, ident,
                          CURVE_ANGLE_POINTS, "#999999", 1);
    has_c = glint_critical_angle(n_i, n_t, &theta_c);
    if (has_c) p.markers[p.nmarkers++] = (struct glint_plot_marker){deg(theta_c), "critical"};
    curve_path(path, sizeof path, out_dir, id, "svg");
    st = glint_plot_write_svg(path, &p, err);
    if (st != GLINT_OK) return st;
    if (has_c)
        snprintf(note, sizeof note,
                 "n_i = %g to n_t = %g: the curve ends at the critical angle %.2f deg; "
                 "beyond it the CSV marks total internal reflection (tir = 1).",
                 n_i, n_t, deg(theta_c));
    else
        snprintf(note, sizeof note,
                 "n_i = %g to n_t = %g: grazing incidence refracts to %.2f deg.", n_i, n_t,
                 y[CURVE_ANGLE_POINTS - 1]);
    add_curve(r, id, title, note);
    return GLINT_OK;
}

static glint_status beer_curve(struct glint_report *r, const char *out_dir,
                               struct glint_error *err)
{
    static double x[CURVE_BEER_POINTS], tr[CURVE_BEER_POINTS], tg[CURVE_BEER_POINTS],
        tb[CURVE_BEER_POINTS];
    const struct csv_args a = {"beer", 0, 0,
                               {CURVE_BEER_SIGMA_R, CURVE_BEER_SIGMA_G, CURVE_BEER_SIGMA_B}};
    struct glint_plot p;
    char path[GLINT_REPORT_PATH_MAX + 64], note[256];
    int i;
    glint_status st;

    if ((st = write_csv(out_dir, "beer", &a, err)) != GLINT_OK) return st;
    for (i = 0; i < CURVE_BEER_POINTS; i++) {
        struct glint_curves_beer_row b;
        glint_curves_beer_eval(
            a.sigma, glint_curves_beer_distance(i, CURVE_BEER_STEPS, CURVE_BEER_MAX_DISTANCE), &b);
        x[i] = b.distance;
        tr[i] = b.t_r;
        tg[i] = b.t_g;
        tb[i] = b.t_b;
    }

    memset(&p, 0, sizeof p);
    p.title = "Beer-Lambert transmittance exp(-c x)";
    p.xlabel = "distance travelled in the medium x (scene units)";
    p.ylabel = "transmittance";
    p.xmin = 0;
    p.xmax = CURVE_BEER_MAX_DISTANCE;
    p.ymin = 0;
    p.ymax = 1;
    p.xtick = 0.5;
    p.ytick = 0.1;
    glint_plot_add_series(&p, "red, c_R = 0.9", x, tr, CURVE_BEER_POINTS, "#d62728", 0);
    glint_plot_add_series(&p, "green, c_G = 0.35", x, tg, CURVE_BEER_POINTS, "#2ca02c", 0);
    glint_plot_add_series(&p, "blue, c_B = 0.1", x, tb, CURVE_BEER_POINTS, "#1f77b4", 0);
    p.key = GLINT_PLOT_KEY_BOTTOM_LEFT;
    curve_path(path, sizeof path, out_dir, "beer", "svg");
    st = glint_plot_write_svg(path, &p, err);
    if (st != GLINT_OK) return st;
    snprintf(note, sizeof note,
             "Absorption (c_R, c_G, c_B) = (%g, %g, %g) per unit over 0..%g units; the CSV "
             "is the one `glint curves beer` prints.",
             CURVE_BEER_SIGMA_R, CURVE_BEER_SIGMA_G, CURVE_BEER_SIGMA_B,
             CURVE_BEER_MAX_DISTANCE);
    add_curve(r, "beer", "Beer-Lambert absorption", note);
    return GLINT_OK;
}

glint_status glint_report_write_curves(struct glint_report *r, const char *out_dir,
                                       struct glint_error *err)
{
    char dir[GLINT_REPORT_PATH_MAX + 16];
    glint_status st;
    snprintf(dir, sizeof dir, "%s/curves", out_dir);
    if ((st = glint_report_mkdirs(dir, err)) != GLINT_OK) return st;
    r->ncurves = 0;
    if ((st = fresnel_curve(r, out_dir, "fresnel-air-glass", "Fresnel reflectance, air to glass (1 to 1.5)",
                            CURVE_IOR_AIR, CURVE_IOR_GLASS, err)) != GLINT_OK)
        return st;
    if ((st = fresnel_curve(r, out_dir, "fresnel-glass-air", "Fresnel reflectance, glass to air (1.5 to 1)",
                            CURVE_IOR_GLASS, CURVE_IOR_AIR, err)) != GLINT_OK)
        return st;
    if ((st = snell_curve(r, out_dir, "snell-air-water", "Snell refraction, air to water (1 to 1.333)",
                          CURVE_IOR_AIR, CURVE_IOR_WATER, err)) != GLINT_OK)
        return st;
    if ((st = snell_curve(r, out_dir, "snell-water-air", "Snell refraction, water to air (1.333 to 1)",
                          CURVE_IOR_WATER, CURVE_IOR_AIR, err)) != GLINT_OK)
        return st;
    return beer_curve(r, out_dir, err);
}
