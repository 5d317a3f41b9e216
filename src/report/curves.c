/* glint report: the optics curves (Fresnel, Snell, Beer) as CSV and SVG. They
 * come from the functions of src/optics/ that the tracer calls, so the plot
 * shows what the renderer computes. */
#define _POSIX_C_SOURCE 200809L
#include <math.h>
#include <stdio.h>
#include <string.h>

#include "optics/beer.h"
#include "optics/fresnel.h"
#include "optics/snell.h"
#include "report/plot.h"
#include "report/report_internal.h"

/* Indices of the course notes' media (air 1, water 1.333, crown glass 1.5; the
 * same values as HARD_CASES.md). */
#define CURVE_IOR_AIR 1.0
#define CURVE_IOR_WATER 1.333
#define CURVE_IOR_GLASS 1.5
/* Angle step of the Fresnel and Snell sweeps: 0.25 degrees gives 361 points, fine
 * enough that the polyline shows the knee at the critical angle. */
#define CURVE_STEP_DEG 0.25
#define CURVE_ANGLE_POINTS 361
/* Beer curve: absorption of a reddish-absorbing liquid (per scene unit, R, G, B)
 * over 0..5 units, the size range of the course scenes' objects. */
#define CURVE_BEER_SIGMA_R 0.9
#define CURVE_BEER_SIGMA_G 0.35
#define CURVE_BEER_SIGMA_B 0.1
#define CURVE_BEER_MAX_DISTANCE 5.0
#define CURVE_BEER_POINTS 201

static const char *const COLOR_RS = "#1f77b4";
static const char *const COLOR_RP = "#2ca02c";
static const char *const COLOR_R = "#d62728";
static const char *const COLOR_SCHLICK = "#9467bd";
static const char *const COLOR_SCHLICK2 = "#ff7f0e";

static double deg(double rad) { return rad * 180.0 / GLINT_PI; }
static double rad(double d) { return d * GLINT_PI / 180.0; }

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

/* Fresnel reflectance against the angle of incidence: exact Rs, Rp, R and the
 * two Schlick forms, from n_i into n_t. */
static glint_status fresnel_curve(struct glint_report *r, const char *out_dir, const char *id,
                                  const char *title, double n_i, double n_t,
                                  struct glint_error *err)
{
    static double x[CURVE_ANGLE_POINTS], rs[CURVE_ANGLE_POINTS], rp[CURVE_ANGLE_POINTS],
        rr[CURVE_ANGLE_POINTS], s1[CURVE_ANGLE_POINTS], s2[CURVE_ANGLE_POINTS];
    struct glint_textbuf b;
    struct glint_plot p;
    char path[GLINT_REPORT_PATH_MAX + 64], note[256];
    double theta_c = 0.0;
    int i, has_c;
    glint_status st;

    glint_textbuf_init(&b);
    glint_textbuf_puts(&b, "theta_i_deg,cos_theta_i,rs,rp,r,t,schlick,schlick2,tir\n");
    for (i = 0; i < CURVE_ANGLE_POINTS; i++) {
        struct glint_fresnel f;
        double th = CURVE_STEP_DEG * i, c = cos(rad(th));
        if (c < 0.0) c = 0.0; /* cos(pi/2) rounds to 6e-17; keep the range [0, 1] */
        glint_fresnel_exact(n_i, n_t, c, &f);
        x[i] = th;
        rs[i] = f.rs;
        rp[i] = f.rp;
        rr[i] = f.r;
        s1[i] = glint_fresnel_schlick(n_i, n_t, c);
        s2[i] = glint_fresnel_schlick2(n_i, n_t, c);
        glint_textbuf_printf(&b, "%.17g,%.17g,%.17g,%.17g,%.17g,%.17g,%.17g,%.17g,%d\n", th, c,
                             f.rs, f.rp, f.r, f.t, s1[i], s2[i], f.tir ? 1 : 0);
    }
    curve_path(path, sizeof path, out_dir, id, "csv");
    st = glint_textbuf_write(&b, path, err);
    glint_textbuf_free(&b);
    if (st != GLINT_OK) return st;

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
    p.series[0] = (struct glint_plot_series){"Rs (s-polarised)", x, rs, CURVE_ANGLE_POINTS, COLOR_RS, 0};
    p.series[1] = (struct glint_plot_series){"Rp (p-polarised)", x, rp, CURVE_ANGLE_POINTS, COLOR_RP, 0};
    p.series[2] = (struct glint_plot_series){"R exact (Rs+Rp)/2", x, rr, CURVE_ANGLE_POINTS, COLOR_R, 0};
    p.series[3] = (struct glint_plot_series){"Schlick (cos_i)", x, s1, CURVE_ANGLE_POINTS, COLOR_SCHLICK, 1};
    p.series[4] = (struct glint_plot_series){"Schlick2 (cos_t, 1 under TIR)", x, s2, CURVE_ANGLE_POINTS, COLOR_SCHLICK2, 1};
    p.nseries = 5;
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
    struct glint_textbuf b;
    struct glint_plot p;
    char path[GLINT_REPORT_PATH_MAX + 64], note[256];
    double theta_c = 0.0;
    int i, has_c;
    glint_status st;

    glint_textbuf_init(&b);
    glint_textbuf_puts(&b, "theta_i_deg,theta_t_deg,tir\n");
    for (i = 0; i < CURVE_ANGLE_POINTS; i++) {
        double th = CURVE_STEP_DEG * i, t = 0.0;
        int ok = glint_snell_theta_t(n_i, n_t, rad(th), &t);
        x[i] = th;
        ident[i] = th;
        y[i] = ok ? deg(t) : GLINT_REPORT_NO_NUMBER;
        if (ok)
            glint_textbuf_printf(&b, "%.17g,%.17g,0\n", th, deg(t));
        else
            glint_textbuf_printf(&b, "%.17g,,1\n", th);
    }
    curve_path(path, sizeof path, out_dir, id, "csv");
    st = glint_textbuf_write(&b, path, err);
    glint_textbuf_free(&b);
    if (st != GLINT_OK) return st;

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
    p.series[0] = (struct glint_plot_series){"theta_t (Snell)", x, y, CURVE_ANGLE_POINTS, COLOR_R, 0};
    p.series[1] = (struct glint_plot_series){"theta_t = theta_i (no refraction)", x, ident, CURVE_ANGLE_POINTS, "#999999", 1};
    p.nseries = 2;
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
    const glint_vec3 sigma = glint_vec3_make(CURVE_BEER_SIGMA_R, CURVE_BEER_SIGMA_G,
                                             CURVE_BEER_SIGMA_B);
    struct glint_textbuf b;
    struct glint_plot p;
    char path[GLINT_REPORT_PATH_MAX + 64], note[256];
    int i;
    glint_status st;

    glint_textbuf_init(&b);
    glint_textbuf_puts(&b, "distance,t_r,t_g,t_b,absorbance_r,absorbance_g,absorbance_b\n");
    for (i = 0; i < CURVE_BEER_POINTS; i++) {
        double d = CURVE_BEER_MAX_DISTANCE * i / (CURVE_BEER_POINTS - 1);
        glint_vec3 t = glint_beer_transmittance3(sigma, d);
        x[i] = d;
        tr[i] = t.x;
        tg[i] = t.y;
        tb[i] = t.z;
        glint_textbuf_printf(&b, "%.17g,%.17g,%.17g,%.17g,%.17g,%.17g,%.17g\n", d, t.x, t.y, t.z,
                             glint_beer_absorbance(sigma.x, d), glint_beer_absorbance(sigma.y, d),
                             glint_beer_absorbance(sigma.z, d));
    }
    curve_path(path, sizeof path, out_dir, "beer", "csv");
    st = glint_textbuf_write(&b, path, err);
    glint_textbuf_free(&b);
    if (st != GLINT_OK) return st;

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
    p.series[0] = (struct glint_plot_series){"red, c_R = 0.9", x, tr, CURVE_BEER_POINTS, "#d62728", 0};
    p.series[1] = (struct glint_plot_series){"green, c_G = 0.35", x, tg, CURVE_BEER_POINTS, "#2ca02c", 0};
    p.series[2] = (struct glint_plot_series){"blue, c_B = 0.1", x, tb, CURVE_BEER_POINTS, "#1f77b4", 0};
    p.nseries = 3;
    p.legend_bottom = 1;
    curve_path(path, sizeof path, out_dir, "beer", "svg");
    st = glint_plot_write_svg(path, &p, err);
    if (st != GLINT_OK) return st;
    snprintf(note, sizeof note,
             "Absorption (c_R, c_G, c_B) = (%g, %g, %g) per unit over 0..%g units; the "
             "absorbance columns are -expm1(-c x).",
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
