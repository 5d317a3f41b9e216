/* glint validation, experiment 2: prisms, measured through the tracer.
 *
 * A triangular prism of apex angle A (scenes/glass-prism.yaml's shape: the
 * intersection of a box, which gives the base and the ends, with the two
 * half-spaces of the faces through the apex) and index n,
 * in air. A ray in the principal section meets the first face at angle
 * theta_i (on the side towards the apex) and leaves through the second; its
 * deviation, the angle between the incident and the emergent ray, is in closed
 * form (evaluated in 256-bit MPFR)
 *   theta_1' = asin(sin theta_i / n),  theta_2 = A - theta_1',
 *   theta_2' = asin(n sin theta_2),    delta = theta_i + theta_2' - A,
 * and the ray leaves at all only when n sin theta_2 <= 1; otherwise the second
 * face reflects it totally. Checked over theta_i = 1..89 deg:
 *   deviation        the traced emergent ray's angle against delta;
 *   emergence        whether the trace meets TIR at the second face, against
 *                    the prediction (a mismatch count);
 *   minimum          the smallest traced deviation, found by a golden-section
 *                    search over traced rays, gives the index back through
 *                    n = sin((A + delta_min) / 2) / sin(A / 2);
 * and a control that recovers an index off by 1e-9 and must miss.
 *
 * A right-angle prism (45-90-45) met at normal incidence on its hypotenuse
 * sends the ray to a leg at 45 deg, the critical angle for n = sqrt(2): above
 * it the two legs reflect totally and the ray comes back antiparallel
 * (retro-reflected, with weight T0^2: Fresnel at normal incidence twice);
 * below it the first leg lets the ray out with weight T0 T45. Checked at n =
 * 1.5 and 1.7, 1.33 and 1.4, and sqrt(2) (1 +- 1e-9), which must fall on the
 * right sides. */
#include <float.h>
#include <math.h>
#include <mpfr.h>
#include <stdio.h>

#include "checker.h"
#include "probe.h"
#include "ref_mpfr.h"

/* The deviation is the difference of two directions that each carry a few
 * ulps of rounding from two refractions, amplified by the conditioning of the
 * closed form in theta_i and in A (d delta / d theta_i = 1 - cos theta_i cos
 * theta_2 / (cos theta_1' cos theta_2'), which grows without bound at grazing
 * emergence). The error in units of DBL_EPSILON (1 + both sensitivities)
 * stays below this many. */
#define PRISM_DEV_ULPS 64.0

/* The bar for the index recovered from the minimum deviation. What
 * limits it is the rounding of the traced deviation (~1e-15): the minimum is
 * flat, so locating its angle only to ~1e-8 rad (sqrt of the rounding)
 * changes delta_min by ~1e-16. */
#define PRISM_N_REL_TOL 1e-10
#define PRISM_CONTROL_DN 1e-9

/* Rays this close to the critical angle at the second face (in n sin theta_2
 * - 1) are not judged for emergence: the trace rounds directions by a few
 * ulps, so either answer is fair there. */
#define PRISM_TIR_MARGIN 1e-12

/* The golden-section search stops when the bracket is this narrow (rad). */
#define PRISM_SEARCH_TOL 1e-9

/* Weights of the right-angle prism's paths are products of two Fresnel
 * factors, each within a few ulps of MPFR's (the fresnel suite), conditioned
 * near the critical angle by cos theta_t: 1e-12 relative is the slab's bar;
 * at n = sqrt(2) (1 - 1e-9) only the leak itself is checked. */
#define PRISM_W_REL_TOL 1e-12
/* The retro-reflected ray is -d up to the rounding of four direction changes. */
#define PRISM_RETRO_ULPS 16.0

#define PRISM_DEPTH 6

struct prism_case {
    double apex_deg, n;
};
/* Diamond's critical angle (24.4 deg) needs a narrow prism to let any ray out. */
static const struct prism_case prism_cases[] = {{60, 1.33}, {60, 1.5}, {60, 1.7}, {30, 2.42}};

/* The prism of study/experiment.h: a box and the two faces' half-spaces, the
 * ray entering the first face at a height from which it reaches the second. */
static struct glint_scene *prism_scene(double apex, double n)
{
    struct glint_error err;
    struct glint_scene *s = glint_experiment_prism_scene(apex, n, PRISM_DEPTH, &err);
    if (!s) fprintf(stderr, "prism: %s\n", err.message);
    return s;
}

/* The closed form at theta_i for apex A and index n, in MPFR; false when the
 * second face reflects totally (*x = n sin theta_2 - 1 either way). */
static bool prism_delta(double apex, double n, double theta_i, double *delta, double *x)
{
    mpfr_t a, b, t2;
    bool out;
    mpfr_inits2(256, a, b, t2, (mpfr_ptr)0);
    mpfr_set_d(a, theta_i, MPFR_RNDN);
    mpfr_sin(a, a, MPFR_RNDN);
    mpfr_div_d(a, a, n, MPFR_RNDN);
    mpfr_asin(a, a, MPFR_RNDN);       /* theta_1' */
    mpfr_d_sub(t2, apex, a, MPFR_RNDN); /* theta_2 */
    mpfr_sin(b, t2, MPFR_RNDN);
    mpfr_mul_d(b, b, n, MPFR_RNDN);   /* n sin theta_2 */
    mpfr_abs(a, b, MPFR_RNDN);
    mpfr_sub_ui(a, a, 1, MPFR_RNDN);
    *x = mpfr_get_d(a, MPFR_RNDN);
    out = mpfr_sgn(a) <= 0;
    if (out) {
        mpfr_asin(b, b, MPFR_RNDN);   /* theta_2' */
        mpfr_add_d(b, b, theta_i, MPFR_RNDN);
        mpfr_sub_d(b, b, apex, MPFR_RNDN);
        *delta = mpfr_get_d(b, MPFR_RNDN);
    }
    mpfr_clears(a, b, t2, (mpfr_ptr)0);
    return out;
}

/* |d delta / d theta_i| + |d delta / d A| at theta_i (double is enough for a
 * tolerance's scale). */
static double prism_conditioning(double apex, double n, double theta_i)
{
    double t1 = asin(sin(theta_i) / n), t2 = apex - t1, t2o = asin(fmin(1.0, n * sin(t2)));
    double c2o = fmax(cos(t2o), DBL_EPSILON);
    double d_i = 1.0 - cos(theta_i) * cos(t2) / (cos(t1) * c2o);
    double d_a = n * cos(t2) / c2o - 1.0;
    return fabs(d_i) + fabs(d_a);
}

struct prism_rows {
    int dev, emerge, missing, n_rec, theta_min, control;
};

static void prism_rows_add(struct glint_val_table *t, struct prism_rows *r)
{
    r->dev = glint_val_row_add(t, "deviation delta(theta_i) (conditioned)", "eps",
                               GLINT_VAL_AT_MOST, PRISM_DEV_ULPS, 0);
    r->emerge = glint_val_row_add(t, "emergence vs TIR at the second face", "mismatches",
                                  GLINT_VAL_AT_MOST, 0, 0);
    r->missing = glint_val_row_add(t, "emergent rays missing from the trace", "count",
                                   GLINT_VAL_AT_MOST, 0, 0);
    r->n_rec = glint_val_row_add(t, "index from the minimum deviation (relative)", "rel",
                                 GLINT_VAL_AT_MOST, PRISM_N_REL_TOL, 0);
    r->theta_min = glint_val_row_add(t, "theta_i at the minimum vs asin(n sin(A/2))", "rad",
                                     GLINT_VAL_INFO, 0, 0);
    r->control = glint_val_row_add(t, "control: n off by 1e-9 is seen (misses)", "count",
                                   GLINT_VAL_AT_MOST, 0, 0);
}

/* The sweep of one prism: deviation and emergence at every whole degree. */
static void prism_sweep(struct glint_val_table *t, const struct prism_rows *r, FILE *csv,
                        const struct glint_scene *s, const struct prism_case *pc,
                        struct glint_raytree *tree)
{
    double apex = pc->apex_deg * (GLINT_PI / 180.0);
    int deg;
    for (deg = 1; deg <= 89; deg++) {
        double th = deg * (GLINT_PI / 180.0), ref = 0.0, x, got;
        bool tir, out = prism_delta(apex, pc->n, th, &ref, &x);
        got = glint_experiment_prism_deviation(s, apex, th, tree, &tir);
        if (fabs(x) > PRISM_TIR_MARGIN)
            glint_val_row_note(t, r->emerge, out == tir ? 1 : 0, "A=%g n=%g theta_i=%d deg",
                               pc->apex_deg, pc->n, deg);
        if (!out) continue;
        if (isnan(got)) {
            glint_val_row_note(t, r->missing, 1, "A=%g n=%g theta_i=%d deg", pc->apex_deg, pc->n, deg);
            continue;
        }
        glint_val_row_note(t, r->missing, 0, "A=%g n=%g theta_i=%d deg", pc->apex_deg, pc->n, deg);
        glint_val_row_note(t, r->dev,
                           fabs(got - ref) /
                               (DBL_EPSILON * (1.0 + prism_conditioning(apex, pc->n, th))),
                           "A=%g n=%g theta_i=%d deg", pc->apex_deg, pc->n, deg);
        if (csv)
            fprintf(csv, "deviation,%.17g,%.17g,%d,%.17g,%.17g\n", pc->apex_deg, pc->n, deg, ref,
                    got);
    }
}

/* The minimum of the traced deviation by golden-section search over theta_i
 * in [lo, hi] (unimodal there: every ray emerges); *at: where. */
static double prism_min(const struct glint_scene *s, double apex, double lo, double hi,
                        struct glint_raytree *tree, double *at)
{
    const double g = 0.5 * (sqrt(5.0) - 1.0);
    double a = lo, b = hi, c = b - g * (b - a), d = a + g * (b - a);
    bool tir;
    double fc = glint_experiment_prism_deviation(s, apex, c, tree, &tir), fd = glint_experiment_prism_deviation(s, apex, d, tree, &tir);
    while (b - a > PRISM_SEARCH_TOL) {
        if (fc < fd) {
            b = d, d = c, fd = fc;
            c = b - g * (b - a);
            fc = glint_experiment_prism_deviation(s, apex, c, tree, &tir);
        } else {
            a = c, c = d, fc = fd;
            d = a + g * (b - a);
            fd = glint_experiment_prism_deviation(s, apex, d, tree, &tir);
        }
    }
    *at = fc < fd ? c : d;
    return fmin(fc, fd);
}

/* The minimum deviation of one prism and the index it gives back. */
static void prism_minimum(struct glint_val_table *t, const struct prism_rows *r, FILE *csv,
                          const struct glint_scene *s, const struct prism_case *pc,
                          struct glint_raytree *tree)
{
    double apex = pc->apex_deg * (GLINT_PI / 180.0), at, dmin, n_rec;
    /* every ray emerges from the grazing-exit angle up: theta_1' > A - theta_c */
    double lo = asin(pc->n * sin(apex - asin(1.0 / pc->n))) + 1e-3;
    double theta_sym = asin(pc->n * sin(apex / 2));
    dmin = prism_min(s, apex, isnan(lo) ? 1e-3 : fmax(lo, 1e-3), 89.0 * (GLINT_PI / 180.0), tree, &at);
    n_rec = sin((apex + dmin) / 2) / sin(apex / 2);
    glint_val_row_note(t, r->n_rec, fabs(n_rec - pc->n) / pc->n, "A=%g n=%g: n_rec=%.17g",
                       pc->apex_deg, pc->n, n_rec);
    glint_val_row_note(t, r->theta_min, fabs(at - theta_sym), "A=%g n=%g", pc->apex_deg, pc->n);
    glint_val_row_note(t, r->control,
                       fabs(n_rec - (pc->n + PRISM_CONTROL_DN)) <= PRISM_N_REL_TOL * pc->n ? 1 : 0,
                       "A=%g n=%g", pc->apex_deg, pc->n);
    if (csv)
        fprintf(csv, "minimum,%.17g,%.17g,%.17g,%.17g,%.17g\n", pc->apex_deg, pc->n,
                at * (180.0 / GLINT_PI), 2.0 * asin(pc->n * sin(apex / 2)) - apex, dmin);
}

/* ---- the right-angle prism ----------------------------------------------------- */

static struct glint_scene *right_prism_scene(double n)
{
    char text[1536];
    const double h = sqrt(0.5);
    snprintf(text, sizeof text,
             "render: {max_depth: %d, threshold: 0}\n"
             "camera: {position: [0, 0, -10], look_at: [0, 0, 0], up: [0, 1, 0], fov_deg: 40}\n"
             "background: [0, 0, 0]\nlights: []\n"
             "materials:\n  glass: {refract: 1, ior: %.17g, fresnel: exact}\n"
             "objects:\n  - intersection:\n"
             "      - {plane: {normal: [%.17g, 0, %.17g], offset: %.17g}}\n"
             "      - {plane: {normal: [%.17g, 0, %.17g], offset: %.17g}}\n"
             "      - {box: {min: [-2, -1, 0], max: [2, 1, 2]}}\n"
             "    material: glass\n",
             PRISM_DEPTH, n, h, h, h, -h, h, h);
    return glint_val_scene(text, "right-angle prism");
}

struct right_case {
    double n;
    bool guided;
    bool check_weight;
};

static const struct right_case right_cases[] = {
    {1.5, true, true},  {1.7, true, true},  {1.4142135623730951 * (1 + 1e-9), true, true},
    {1.33, false, true}, {1.4, false, true}, {1.4142135623730951 * (1 - 1e-9), false, false}};

struct right_rows {
    int path, retro, w;
};

static void right_one(struct glint_val_table *t, const struct right_rows *r, FILE *csv,
                      const struct right_case *rc, struct glint_raytree *tree)
{
    static const enum glint_ray_kind guided[4] = {GLINT_RAY_REFRACTED, GLINT_RAY_TIR,
                                                  GLINT_RAY_TIR, GLINT_RAY_REFRACTED};
    static const enum glint_ray_kind leak[2] = {GLINT_RAY_REFRACTED, GLINT_RAY_REFRACTED};
    struct glint_scene *s = right_prism_scene(rc->n);
    glint_vec3 o = glint_vec3_make(0.4, 0.0, -1.0), d = glint_vec3_make(0.0, 0.0, 1.0);
    const struct glint_raytree_node *x = NULL, *other = NULL;
    struct glint_ref_fresnel f0, f45;
    struct glint_error e;
    double w_ref;
    if (!s || glint_raytree_trace_ray(s, &s->settings, o, d, tree, &e) != GLINT_OK) {
        glint_val_row_note(t, r->path, 1, "n=%.17g: the scene did not load or trace", rc->n);
        glint_scene_destroy(s);
        return;
    }
    x = glint_experiment_follow(tree, rc->guided ? guided : leak, rc->guided ? 4 : 2);
    other = glint_experiment_follow(tree, rc->guided ? leak : guided, rc->guided ? 2 : 4);
    glint_val_row_note(t, r->path, !x || other ? 1 : 0, "n=%.17g (%s)", rc->n,
                       rc->guided ? "guided" : "leaking");
    glint_ref_fresnel(1.0, rc->n, 1.0, &f0);
    glint_ref_fresnel(rc->n, 1.0, sqrt(0.5), &f45);
    w_ref = rc->guided ? f0.t.hi * f0.t.hi : f0.t.hi * f45.t.hi;
    if (x && rc->guided)
        glint_val_row_note(t, r->retro,
                           glint_vec3_length(glint_vec3_add(x->dir, d)) / DBL_EPSILON,
                           "n=%.17g", rc->n);
    if (x && rc->check_weight)
        glint_val_row_note(t, r->w, fabs(x->weight - w_ref) / w_ref, "n=%.17g", rc->n);
    if (csv && x)
        fprintf(csv, "%s,90,%.17g,0,%.17g,%.17g\n",
                rc->guided ? "right_angle_guided_weight" : "right_angle_leak_weight", rc->n, w_ref,
                x->weight);
    glint_scene_destroy(s);
}

static void right_angle_prisms(struct glint_val_table *t, FILE *csv, struct glint_raytree *tree)
{
    struct right_rows r;
    size_t k;
    r.path = glint_val_row_add(t, "right-angle prism: guided iff n > sqrt(2) (wrong paths)",
                               "count", GLINT_VAL_AT_MOST, 0, 0);
    r.retro = glint_val_row_add(t, "right-angle prism: retro-reflected ray = -d", "eps",
                                GLINT_VAL_AT_MOST, PRISM_RETRO_ULPS, 0);
    r.w = glint_val_row_add(t, "right-angle prism: weight T0^2 or T0 T45 (relative)", "rel",
                            GLINT_VAL_AT_MOST, PRISM_W_REL_TOL, 0);
    for (k = 0; k < sizeof right_cases / sizeof right_cases[0]; k++)
        right_one(t, &r, csv, &right_cases[k], tree);
}

int glint_val_check_prism(const struct glint_optics_impl *impl, struct glint_val_table *t,
                          const struct glint_val_opts *o)
{
    struct glint_raytree tree = glint_val_tree();
    struct prism_rows rows;
    size_t k;
    (void)impl; /* an experiment traces through the renderer, not one function */
    prism_rows_add(t, &rows);
    if (o->csv) fprintf(o->csv, "curve,apex_deg,n,theta_i_deg,closed_form,traced\n");
    for (k = 0; k < sizeof prism_cases / sizeof prism_cases[0]; k++) {
        const struct prism_case *pc = &prism_cases[k];
        struct glint_scene *s = prism_scene(pc->apex_deg * (GLINT_PI / 180.0), pc->n);
        if (!s) {
            glint_val_row_note(t, rows.missing, 1, "A=%g n=%g: the scene did not load",
                               pc->apex_deg, pc->n);
            continue;
        }
        prism_sweep(t, &rows, o->csv, s, pc, &tree);
        prism_minimum(t, &rows, o->csv, s, pc, &tree);
        glint_scene_destroy(s);
    }
    right_angle_prisms(t, o->csv, &tree);
    return glint_val_table_failures(t);
}
