/* glint report: the closed-form table of a Stokes scene (polar_table.h). The
 * design parameters below are the scenes' own (their header comments derive
 * them); the measured values are read from the Stokes render at the centre
 * pixel, whose ray is the view direction when both sides are odd (161 x 121,
 * the scenes' own size). */
#define _POSIX_C_SOURCE 200809L
#include "report/polar_table.h"

#include <math.h>
#include <stdio.h>
#include <string.h>

#include "glint/optics.h"
#include "report/polar.h"
#include "report/polar_pile.h"
#include "util/vec3.h"

/* The Stokes channels are floats: each component is rounded by 2^-24 (6e-8)
 * relative to S0, and the tracer's doubles add 1e-12 (validation/suite
 * polarization), so a ratio of them is good to a few 1e-7; 1e-6 leaves room for
 * the luminance sum's roundings. */
#define RATIO_TOL 1e-6
/* An angle from atan2 of such components near 90 deg: the linear part there is
 * ~1e-7 of S0, an error of ~1e-5 deg; 1e-4 deg is ten times that. */
#define ANGLE_TOL_DEG 1e-4

/* brewster.yaml: air over glass, seen at Brewster's angle at the centre. */
#define BREWSTER_N 1.5
/* pile-of-plates.yaml: four plates of that glass, Brewster's angle at the centre. */
#define PLATES_N 1.5
#define PLATES_M 4
/* fresnel-rhomb.yaml: n = 1.51, two TIRs at the angle of 45 deg each. */
#define RHOMB_N 1.51
#define RHOMB_THETA_DEG 54.6231

static double deg(double rad) { return rad * (180.0 / GLINT_PI); }

/* The centre pixel's luminance Stokes vector; 0 when there is one whose ray is
 * the view direction, with row->note saying why not otherwise. */
static int centre(const struct glint_image *img, double s[4], struct glint_report_polar_row *row)
{
    if (img->width % 2 == 0 || img->height % 2 == 0) {
        snprintf(row->note, sizeof row->note,
                 "not read: at %d x %d no pixel's ray is the view direction (both sides must be "
                 "odd)",
                 img->width, img->height);
        return -1;
    }
    if (glint_report_polar_pixel(img, img->width / 2, img->height / 2, s) != 0 || !(s[0] > 0.0)) {
        snprintf(row->note, sizeof row->note, "not read: no light at the centre pixel");
        return -1;
    }
    return 0;
}

static void row_init(struct glint_report_polar_row *row, const char *what, double closed)
{
    memset(row, 0, sizeof *row);
    snprintf(row->what, sizeof row->what, "%s", what);
    row->closed_form = closed;
    row->measured = NAN;
    row->ok = -1;
}

/* measured against closed_form within tol, with the tolerance's reason. */
static void judge(struct glint_report_polar_row *row, double measured, double tol,
                  const char *reason)
{
    row->measured = measured;
    row->tolerance = tol;
    row->ok = fabs(measured - row->closed_form) <= tol;
    snprintf(row->note, sizeof row->note, "%s", reason);
}

static double dolp_of(const double s[4])
{
    return hypot(s[1], s[2]) / s[0];
}

/* The degree (Rs - Rp) / (Rs + Rp) unpolarized light gets from one reflection. */
static double reflected_dolp(double n, double theta)
{
    struct glint_fresnel_sp f;
    glint_fresnel_sp(1.0, n, cos(theta), &f);
    return fabs(f.rs - f.rp) / (f.rs + f.rp);
}

static int brewster_rows(const struct glint_image *img, struct glint_report_polar_row *rows)
{
    double s[4];
    row_init(&rows[0], "DoLP of the reflection at Brewster's angle arctan(1.5) = 56.31 deg",
             reflected_dolp(BREWSTER_N, atan(BREWSTER_N)));
    if (centre(img, s, &rows[0]) == 0)
        judge(&rows[0], dolp_of(s), RATIO_TOL, "the float channels' rounding");
    return 1;
}

/* Transmitted DoLP through m plates at Brewster's angle (Rp = 0, so Tp = 1): with
 * every internal reflection summed, Ts = (1 - Rs) / (1 + (2m - 1) Rs) (Stokes);
 * with none, Ts = (1 - Rs)^(2m). The render's adaptive threshold 0.01 weighs a
 * branch by the averaged reflectance, and a path back up through the pile takes
 * two reflections, weight ((Rs + Rp) / 2)^2 = 0.0055 at 56.31 deg: every such
 * path is cut, so the render's centre pixel is checked against the plates
 * without internal reflections, and Stokes' sum against the design ray traced
 * under a uniform sky at a threshold that sums them (polar_pile.h). */
static int plates_rows(const struct glint_image *img, struct glint_report_polar_row *rows)
{
    struct glint_fresnel_sp f;
    struct glint_error err;
    double s[4], ts_all, ts_none, t_s, t_p, theta = atan(PLATES_N);
    char why[256];
    glint_fresnel_sp(1.0, PLATES_N, cos(theta), &f);
    ts_all = (1.0 - f.rs) / (1.0 + (2.0 * PLATES_M - 1.0) * f.rs);
    ts_none = pow(1.0 - f.rs, 2.0 * PLATES_M);
    row_init(&rows[0], "transmitted DoLP, 4 plates at 56.31 deg, no internal reflection "
                       "(T = (1 - R)^8)",
             (1.0 - ts_none) / (1.0 + ts_none));
    row_init(&rows[1], "transmitted DoLP, 4 plates at 56.31 deg, every internal reflection "
                       "(Stokes: T = (1 - R) / (1 + 7 R))",
             (1.0 - ts_all) / (1.0 + ts_all));
    row_init(&rows[2], "transmitted s intensity T_s, the same (Stokes' sum per polarization)",
             ts_all);
    if (centre(img, s, &rows[0]) == 0) {
        snprintf(why, sizeof why,
                 "the float channels' rounding; the render's threshold 0.01 cuts every path "
                 "reflected twice (weight ((Rs + Rp) / 2)^2 = %.4f)",
                 0.25 * (f.rs + f.rp) * (f.rs + f.rp));
        judge(&rows[0], dolp_of(s), RATIO_TOL, why);
    }
    if (glint_report_pile_sum(PLATES_N, PLATES_M, theta, &t_s, &t_p, &err) != GLINT_OK) {
        snprintf(rows[1].note, sizeof rows[1].note, "not read: %.200s", err.message);
        memcpy(rows[2].note, rows[1].note, sizeof rows[2].note);
        return 3;
    }
    snprintf(why, sizeof why,
             "the centre ray under a uniform sky at threshold %g (the picture's checker "
             "would give displaced paths other radiances); the cut drops at most the "
             "series' terms of 4+ pairs of reflections",
             GLINT_REPORT_PILE_THRESHOLD);
    judge(&rows[1], fabs(t_s - t_p) / (t_s + t_p), GLINT_REPORT_PILE_TOL, why);
    judge(&rows[2], t_s, GLINT_REPORT_PILE_TOL, why);
    return 3;
}

/* Two TIRs of retardance d each: +45 deg linear light leaves with S3 = -sin(2d) S0
 * and a linear part |cos(2d)| S0 (optics.h's sign convention). */
static int rhomb_rows(const struct glint_image *img, struct glint_report_polar_row *rows)
{
    double theta = RHOMB_THETA_DEG * (GLINT_PI / 180.0), s[4];
    double d = glint_tir_retardance(RHOMB_N, 1.0, cos(theta));
    row_init(&rows[0], "|S3| / S0 after two TIRs at 54.6231 deg (n = 1.51)", fabs(sin(2.0 * d)));
    row_init(&rows[1], "retardance per TIR, degrees (tan(d/2) = cos t sqrt(sin^2 t - 1/n^2) / "
                       "sin^2 t)",
             deg(d));
    if (centre(img, s, &rows[0]) != 0) {
        memcpy(rows[1].note, rows[0].note, sizeof rows[1].note);
        return 2;
    }
    judge(&rows[0], fabs(s[3]) / s[0], RATIO_TOL, "the float channels' rounding");
    judge(&rows[1], deg(atan2(fabs(s[3]), hypot(s[1], s[2]))) / 2.0, ANGLE_TOL_DEG,
          "atan2(|S3|, sqrt(S1^2 + S2^2)) / 2 of float channels near 90 deg");
    return 2;
}

int glint_report_polar_table(const char *name, const struct glint_image *img,
                             struct glint_report_polar_row *rows)
{
    if (strcmp(name, "brewster") == 0) return brewster_rows(img, rows);
    if (strcmp(name, "pile-of-plates") == 0) return plates_rows(img, rows);
    if (strcmp(name, "fresnel-rhomb") == 0) return rhomb_rows(img, rows);
    return 0;
}
