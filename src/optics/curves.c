/* glint optics curves (curves.h): the sweeps and their CSV rows. */
#include "optics/curves.h"

#include <math.h>

#include "optics/beer.h"
#include "optics/fresnel.h"
#include "optics/snell.h"

/* 90 / step rounds up to the next whole number of intervals, less this slack
 * (in intervals): a step that divides 90 exactly but not in binary
 * (90 / 0.1 = 900.0000000000001) must not get an extra row. 1e-9 is far above
 * that rounding for the steps one types (about 1e-13 for 0.1, 0.25, 0.37) and far
 * below any real fraction of a step. */
#define CURVES_STEP_SLACK 1e-9

double glint_curves_cos_deg(double deg)
{
    if (deg == 90.0) return 0.0;
    if (deg == 0.0) return 1.0;
    return cos(deg * GLINT_PI / 180.0);
}

double glint_curves_sin_deg(double deg)
{
    if (deg == 90.0) return 1.0;
    return sin(deg * GLINT_PI / 180.0);
}

long glint_curves_angle_rows(double step_deg)
{
    double intervals;
    if (!(step_deg > 0.0 && step_deg <= 90.0)) return 0;
    intervals = ceil(90.0 / step_deg - CURVES_STEP_SLACK);
    /* compare as a double first: 90 / 1e-300 does not fit a long */
    if (!(intervals + 1.0 <= (double)GLINT_CURVES_MAX_ROWS)) return 0;
    return (long)intervals + 1;
}

double glint_curves_sweep_angle(long i, long rows, double step_deg)
{
    double d = (double)i * step_deg;
    return (i == rows - 1 || d > 90.0) ? 90.0 : d;
}

double glint_curves_beer_distance(long i, long steps, double max_distance)
{
    return i == steps ? max_distance : max_distance * (double)i / (double)steps;
}

void glint_curves_fresnel_eval(double n1, double n2, double theta_i_deg, double cos_i,
                               double sin_i, struct glint_curves_fresnel_row *row)
{
    struct glint_fresnel f;
    glint_fresnel_exact(n1, n2, cos_i, &f);
    row->n1 = n1;
    row->n2 = n2;
    row->theta_i_deg = theta_i_deg;
    row->cos_i = cos_i;
    row->theta_t_deg = (double)NAN;
    row->cos_t = (double)NAN;
    if (!f.tir) {
        /* theta_t = atan2(sin_t, cos_t), sin_t = (n1/n2) sin_i: accurate at both
         * ends, where acos(cos_t) or asin(sin_t) would lose digits */
        row->cos_t = f.cos_theta_t;
        row->theta_t_deg =
            (n1 == n2) ? theta_i_deg : atan2(n1 * sin_i / n2, f.cos_theta_t) * 180.0 / GLINT_PI;
    }
    row->tir = f.tir ? 1 : 0;
    row->rs = f.rs;
    row->rp = f.rp;
    row->r = f.r;
    row->t = f.t;
    row->schlick = glint_fresnel_schlick(n1, n2, cos_i);
    row->schlick2 = glint_fresnel_schlick2(n1, n2, cos_i);
}

void glint_curves_snell_eval(double n1, double n2, double theta_i_deg,
                             struct glint_curves_snell_row *row)
{
    double tt = 0.0, theta_c = 0.0;
    bool ok = glint_snell_theta_t(n1, n2, theta_i_deg * GLINT_PI / 180.0, &tt);
    bool has_c = glint_critical_angle(n1, n2, &theta_c);
    row->n1 = n1;
    row->n2 = n2;
    row->theta_i_deg = theta_i_deg;
    row->theta_t_deg = ok ? tt * 180.0 / GLINT_PI : (double)NAN;
    row->tir = ok ? 0 : 1;
    row->critical_deg = has_c ? theta_c * 180.0 / GLINT_PI : (double)NAN;
}

void glint_curves_beer_eval(glint_vec3 sigma, double d, struct glint_curves_beer_row *row)
{
    glint_vec3 t = glint_beer_transmittance3(sigma, d);
    row->distance = d;
    row->t_r = t.x;
    row->t_g = t.y;
    row->t_b = t.z;
}

/* One CSV row: each number with %.17g (it round-trips), an empty field where it
 * does not exist (NaN), commas between and a newline after. A TIR flag travels as
 * 0.0 or 1.0, which %.17g prints as 0 or 1. */
static int print_row(FILE *f, const double *v, size_t n)
{
    size_t i;
    for (i = 0; i < n; i++) {
        char sep = i + 1 < n ? ',' : '\n';
        int bad = isnan(v[i]) ? fputc(sep, f) == EOF : fprintf(f, "%.17g%c", v[i], sep) < 0;
        if (bad) return -1;
    }
    return 0;
}

#define ROW_COUNT(a) (sizeof(a) / sizeof((a)[0]))

int glint_curves_fresnel_print(FILE *f, const struct glint_curves_fresnel_row *row)
{
    const double v[] = {row->n1,          row->n2,     row->theta_i_deg, row->cos_i,
                        row->theta_t_deg, row->cos_t,  (double)row->tir, row->rs,
                        row->rp,          row->r,      row->t,           row->schlick,
                        row->schlick2};
    return print_row(f, v, ROW_COUNT(v));
}

int glint_curves_snell_print(FILE *f, const struct glint_curves_snell_row *row)
{
    const double v[] = {row->n1,          row->n2,          row->theta_i_deg,
                        row->theta_t_deg, (double)row->tir, row->critical_deg};
    return print_row(f, v, ROW_COUNT(v));
}

int glint_curves_beer_print(FILE *f, const struct glint_curves_beer_row *row)
{
    const double v[] = {row->distance, row->t_r, row->t_g, row->t_b};
    return print_row(f, v, ROW_COUNT(v));
}

static glint_status write_failed(const char *what, struct glint_error *err)
{
    return glint_error_set(err, GLINT_EIO, "Cannot write the %s curve CSV.", what);
}

/* One CSV row of an angle sweep at theta_i = d degrees. */
typedef int (*angle_row_fn)(FILE *f, double n1, double n2, double d);

static int fresnel_row(FILE *f, double n1, double n2, double d)
{
    struct glint_curves_fresnel_row row;
    glint_curves_fresnel_eval(n1, n2, d, glint_curves_cos_deg(d), glint_curves_sin_deg(d), &row);
    return glint_curves_fresnel_print(f, &row);
}

static int snell_row(FILE *f, double n1, double n2, double d)
{
    struct glint_curves_snell_row row;
    glint_curves_snell_eval(n1, n2, d, &row);
    return glint_curves_snell_print(f, &row);
}

/* The header, then one row per angle of the sweep from 0 to 90 degrees. */
static glint_status angle_csv(FILE *f, double n1, double n2, double step_deg, const char *header,
                              const char *what, angle_row_fn row, struct glint_error *err)
{
    long i, rows = glint_curves_angle_rows(step_deg);
    if (rows == 0)
        return glint_error_set(err, GLINT_EINVALID,
                               "The angle step %g must be in (0, 90] and give at most %ld rows.",
                               step_deg, GLINT_CURVES_MAX_ROWS);
    if (fputs(header, f) == EOF) return write_failed(what, err);
    for (i = 0; i < rows; i++)
        if (row(f, n1, n2, glint_curves_sweep_angle(i, rows, step_deg)) != 0)
            return write_failed(what, err);
    return ferror(f) ? write_failed(what, err) : GLINT_OK;
}

glint_status glint_curves_fresnel_csv(FILE *f, double n1, double n2, double step_deg,
                                      struct glint_error *err)
{
    return angle_csv(f, n1, n2, step_deg, GLINT_CURVES_FRESNEL_HEADER, "Fresnel", fresnel_row,
                     err);
}

glint_status glint_curves_snell_csv(FILE *f, double n1, double n2, double step_deg,
                                    struct glint_error *err)
{
    return angle_csv(f, n1, n2, step_deg, GLINT_CURVES_SNELL_HEADER, "Snell", snell_row, err);
}

glint_status glint_curves_beer_csv(FILE *f, glint_vec3 sigma, double max_distance, long steps,
                                   struct glint_error *err)
{
    long i;
    if (steps < 1 || steps > GLINT_CURVES_MAX_ROWS)
        return glint_error_set(err, GLINT_EINVALID,
                               "The Beer curve needs 1 to %ld distance steps, got %ld.",
                               GLINT_CURVES_MAX_ROWS, steps);
    if (fputs(GLINT_CURVES_BEER_HEADER, f) == EOF) return write_failed("Beer", err);
    for (i = 0; i <= steps; i++) {
        struct glint_curves_beer_row row;
        glint_curves_beer_eval(sigma, glint_curves_beer_distance(i, steps, max_distance), &row);
        if (glint_curves_beer_print(f, &row) != 0) return write_failed("Beer", err);
    }
    return ferror(f) ? write_failed("Beer", err) : GLINT_OK;
}
