/* glint optics curves: the Fresnel, Snell and Beer sweeps as CSV, the one
 * implementation behind `glint fresnel`, `glint curves fresnel|snell|beer` and the
 * report's curves. Every number comes from the src/optics functions the tracer
 * calls and is printed with %.17g; a value that does not exist (the transmitted
 * angle under total internal reflection, the critical angle when n1 <= n2) is an
 * empty field. Columns:
 *   fresnel: n1,n2,theta_i_deg,cos_i,theta_t_deg,cos_t,tir,rs,rp,r,t,schlick,schlick2
 *   snell:   n1,n2,theta_i_deg,theta_t_deg,tir,critical_deg
 *   beer:    distance,t_r,t_g,t_b
 * Nothing here allocates; the caller owns the FILE* (a file, stdout or an
 * open_memstream buffer) and the validation of the arguments. */
#ifndef GLINT_OPTICS_CURVES_H
#define GLINT_OPTICS_CURVES_H

#include <stdio.h>

#include "util/error.h"
#include "util/vec3.h"

#define GLINT_CURVES_FRESNEL_HEADER \
    "n1,n2,theta_i_deg,cos_i,theta_t_deg,cos_t,tir,rs,rp,r,t,schlick,schlick2\n"
#define GLINT_CURVES_SNELL_HEADER "n1,n2,theta_i_deg,theta_t_deg,tir,critical_deg\n"
#define GLINT_CURVES_BEER_HEADER "distance,t_r,t_g,t_b\n"

/* Upper bound on the rows of a sweep, so a tiny step cannot ask for gigabytes. */
#define GLINT_CURVES_MAX_ROWS 10000000L

/* One Fresnel row; theta_t_deg and cos_t are NaN under total internal reflection. */
struct glint_curves_fresnel_row {
    double n1, n2, theta_i_deg, cos_i, theta_t_deg, cos_t;
    int tir;
    double rs, rp, r, t, schlick, schlick2;
};

/* One Snell row; theta_t_deg is NaN under TIR, critical_deg NaN when n1 <= n2. */
struct glint_curves_snell_row {
    double n1, n2, theta_i_deg, theta_t_deg;
    int tir;
    double critical_deg;
};

struct glint_curves_beer_row {
    double distance, t_r, t_g, t_b;
};

/* cos and sin of an angle in degrees, exact at 0 and 90 (cos(pi/2) is 6e-17). */
double glint_curves_cos_deg(double deg);
double glint_curves_sin_deg(double deg);

/* Rows of the angle sweep 0..90 in steps of step_deg, the last row exactly 90:
 * ceil(90 / step) + 1. 0 when step_deg is not in (0, 90] or the sweep would
 * have more than GLINT_CURVES_MAX_ROWS rows. */
long glint_curves_angle_rows(double step_deg);
/* The i-th angle (degrees) of a sweep of `rows` rows. */
double glint_curves_sweep_angle(long i, long rows, double step_deg);
/* The i-th distance of the Beer sweep 0..max_distance in `steps` intervals (the
 * last one exactly max_distance). */
double glint_curves_beer_distance(long i, long steps, double max_distance);

/* The Fresnel row at incidence theta_i_deg with cosine cos_i and sine sin_i
 * (all three given, so that each input form, angle or cosine, keeps its precision). */
void glint_curves_fresnel_eval(double n1, double n2, double theta_i_deg, double cos_i,
                               double sin_i, struct glint_curves_fresnel_row *row);
/* The Snell row at incidence theta_i_deg. */
void glint_curves_snell_eval(double n1, double n2, double theta_i_deg,
                             struct glint_curves_snell_row *row);
/* The Beer row at distance d for the absorption sigma (per unit, R, G, B). */
void glint_curves_beer_eval(glint_vec3 sigma, double d, struct glint_curves_beer_row *row);

/* One CSV line (with its newline) of a row. 0 on success, -1 on a write error. */
int glint_curves_fresnel_print(FILE *f, const struct glint_curves_fresnel_row *row);
int glint_curves_snell_print(FILE *f, const struct glint_curves_snell_row *row);
int glint_curves_beer_print(FILE *f, const struct glint_curves_beer_row *row);

/* The whole CSV, header included: the angle sweeps with step_deg (see
 * glint_curves_angle_rows), the Beer sweep with `steps` intervals (1 to
 * GLINT_CURVES_MAX_ROWS). GLINT_EINVALID for a step or interval count out of
 * range, GLINT_EIO when writing to f fails. The indices must be finite and > 0,
 * sigma finite and >= 0, max_distance finite and > 0 (callers check them and
 * print their own messages). */
glint_status glint_curves_fresnel_csv(FILE *f, double n1, double n2, double step_deg,
                                      struct glint_error *err);
glint_status glint_curves_snell_csv(FILE *f, double n1, double n2, double step_deg,
                                    struct glint_error *err);
glint_status glint_curves_beer_csv(FILE *f, glint_vec3 sigma, double max_distance, long steps,
                                   struct glint_error *err);

#endif
