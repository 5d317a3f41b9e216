/* glint validation, experiment 3: the thick lens, measured through the tracer.
 *
 * A biconvex lens of radii R1 > 0 and R2 < 0 (signed: centre of curvature
 * behind the surface is positive), thickness d on the axis and index n, in
 * air: the intersection of two spheres (scenes/glass-lens.yaml's shape), its
 * front vertex at z = 0, axis along z. Paraxial optics gives
 *   1/f = (n - 1) [1/R1 - 1/R2 + (n - 1) d / (n R1 R2)],
 *   BFD = f (1 - (n - 1) d / (n R1)),
 * the back focal distance from the back vertex. Real rays carry spherical
 * aberration: a ray parallel to the axis at height h crosses it at focus(h) =
 * BFD + c h^2 + e h^4 + ... behind the back vertex. The rays are traced at
 * small heights (to 1 % of the smaller radius), their axis crossings taken
 * from the traced exit rays, and focus(h) fitted by least squares in h^2 (three
 * terms); the intercept is checked against BFD. Out to the marginal ray (the
 * lens's rim) the focus is written as a curve. A control checks the same fit
 * against the BFD of an index off by 1e-8 and must miss. */
#include <float.h>
#include <math.h>
#include <stdio.h>

#include "checker.h"
#include "probe.h"

/* The bar. What limits the intercept is the fit's truncation: with
 * heights up to h_max = 0.01 |R|, the first term left out, g h^6, is ~(h/R)^6
 * ~ 1e-12 of f, and the least-squares intercept moves by a small multiple of
 * it; each traced crossing is good to ~1e-14 relative (the exit direction's
 * rounding over a slope of h/f). */
#define LENS_REL_TOL 1e-9
#define LENS_CONTROL_DN 1e-8

/* The fit: LENS_FIT_RAYS heights h_k = k h_max / LENS_FIT_RAYS, h_max =
 * LENS_FIT_REACH min(|R1|, |R2|), three terms in h^2. */
#define LENS_FIT_RAYS 12
#define LENS_FIT_REACH 0.01
#define LENS_FIT_TERMS 3
/* Points of the curve written out to the marginal ray. */
#define LENS_CURVE_POINTS 64
#define LENS_DEPTH 4

static const struct glint_experiment_lens lens_cases[] = {
    {10.0, -10.0, 2.0, 1.5}, {5.0, -20.0, 1.5, 1.7}, {8.0, -12.0, 2.5, 1.33}};

static struct glint_scene *lens_scene(const struct glint_experiment_lens *lc)
{
    struct glint_error err;
    struct glint_scene *s = glint_experiment_lens_scene(lc, LENS_DEPTH, &err);
    if (!s) fprintf(stderr, "lens: %s\n", err.message);
    return s;
}

/* Least squares of f(h) = sum_j a_j h^(2j), j < LENS_FIT_TERMS, by the normal
 * equations in long double (12 points, 3 terms: well conditioned enough in
 * the scaled variable u = (h / h_max)^2). Returns a_0. */
static double lens_fit(const double *h, const double *f, int m, double h_max)
{
    long double a[LENS_FIT_TERMS][LENS_FIT_TERMS + 1] = {{0}};
    int i, j, k;
    for (k = 0; k < m; k++) {
        long double u = (long double)(h[k] / h_max) * (h[k] / h_max), p[LENS_FIT_TERMS];
        p[0] = 1.0L;
        for (j = 1; j < LENS_FIT_TERMS; j++) p[j] = p[j - 1] * u;
        for (i = 0; i < LENS_FIT_TERMS; i++) {
            for (j = 0; j < LENS_FIT_TERMS; j++) a[i][j] += p[i] * p[j];
            a[i][LENS_FIT_TERMS] += p[i] * f[k];
        }
    }
    for (i = 0; i < LENS_FIT_TERMS; i++) /* Gauss-Jordan; the matrix is SPD */
        for (j = 0; j < LENS_FIT_TERMS; j++) {
            long double q;
            if (j == i) continue;
            q = a[j][i] / a[i][i];
            for (k = i; k <= LENS_FIT_TERMS; k++) a[j][k] -= q * a[i][k];
        }
    return (double)(a[0][LENS_FIT_TERMS] / a[0][0]);
}

struct lens_rows {
    int bfd, control, missing, curve;
};

static void lens_one(struct glint_val_table *t, const struct lens_rows *r, FILE *csv,
                     const struct glint_experiment_lens *lc, struct glint_raytree *tree)
{
    struct glint_scene *s = lens_scene(lc);
    double h[LENS_FIT_RAYS], f[LENS_FIT_RAYS], h_max, bfd, fit, rim;
    int k;
    if (!s) {
        glint_val_row_note(t, r->missing, 1, "R1=%g R2=%g: the scene did not load", lc->r1, lc->r2);
        return;
    }
    h_max = LENS_FIT_REACH * fmin(fabs(lc->r1), fabs(lc->r2));
    for (k = 0; k < LENS_FIT_RAYS; k++) {
        h[k] = h_max * (k + 1) / LENS_FIT_RAYS;
        f[k] = glint_experiment_lens_focus(s, lc, h[k], tree);
        glint_val_row_note(t, r->missing, isnan(f[k]) ? 1 : 0, "R1=%g R2=%g h=%g", lc->r1, lc->r2,
                           h[k]);
    }
    bfd = glint_experiment_lens_bfd(lc, lc->n);
    fit = lens_fit(h, f, LENS_FIT_RAYS, h_max);
    glint_val_row_note(t, r->bfd, fabs(fit - bfd) / bfd, "R1=%g R2=%g d=%g n=%g: %.17g vs %.17g",
                       lc->r1, lc->r2, lc->d, lc->n, fit, bfd);
    glint_val_row_note(t, r->control,
                       fabs(fit - glint_experiment_lens_bfd(lc, lc->n + LENS_CONTROL_DN)) <=
                               LENS_REL_TOL * bfd ? 1 : 0,
                       "R1=%g R2=%g", lc->r1, lc->r2);
    rim = glint_experiment_lens_rim(lc);
    for (k = 1; k <= LENS_CURVE_POINTS; k++) {
        /* to just inside the rim, where the marginal ray still meets both faces */
        double hk = rim * (1.0 - 1e-6) * k / LENS_CURVE_POINTS, fk = glint_experiment_lens_focus(s, lc, hk, tree);
        glint_val_row_note(t, r->curve, isnan(fk) ? 1 : 0, "R1=%g R2=%g h=%g", lc->r1, lc->r2, hk);
        if (csv)
            fprintf(csv, "%.17g,%.17g,%.17g,%.17g,%.17g,%.17g,%.17g,%.17g\n", lc->r1, lc->r2,
                    lc->d, lc->n, hk, bfd, fit, fk);
    }
    glint_scene_destroy(s);
}

int glint_val_check_lens(const struct glint_optics_impl *impl, struct glint_val_table *t,
                         const struct glint_val_opts *o)
{
    struct glint_raytree tree = glint_val_tree();
    struct lens_rows r;
    size_t k;
    (void)impl; /* an experiment traces through the renderer, not one function */
    r.bfd = glint_val_row_add(t, "back focal distance: fit intercept vs BFD (relative)", "rel",
                              GLINT_VAL_AT_MOST, LENS_REL_TOL, 0);
    r.missing = glint_val_row_add(t, "fit rays that did not cross the axis", "count",
                                  GLINT_VAL_AT_MOST, 0, 0);
    r.curve = glint_val_row_add(t, "curve rays out to the rim that did not cross the axis",
                                "count", GLINT_VAL_AT_MOST, 0, 0);
    r.control = glint_val_row_add(t, "control: n off by 1e-8 is seen (misses)", "count",
                                  GLINT_VAL_AT_MOST, 0, 0);
    if (o->csv) fprintf(o->csv, "r1,r2,d,n,h,bfd_closed_form,bfd_fit,focus_traced\n");
    for (k = 0; k < sizeof lens_cases / sizeof lens_cases[0]; k++)
        lens_one(t, &r, o->csv, &lens_cases[k], &tree);
    return glint_val_table_failures(t);
}
