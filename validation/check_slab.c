/* glint validation, experiment 1: the glass slab, measured through the tracer.
 *
 * A ray meets a parallel slab of thickness t (a `box` much wider than thick)
 * at angle theta_i. The tracer's own ray tree (glint_raytree_trace_ray: the
 * probe of `glint trace-ray`) gives the path; nothing here calls the optics
 * functions. Checked against closed forms evaluated in 256-bit MPFR:
 *   lateral displacement  d = t sin(theta_i - theta_t) / cos(theta_t), the
 *       distance between the incident line and the line of the ray leaving
 *       the far face (taken from the traced exit ray's origin and direction);
 *   ghost weights         the exit ray after 2k internal reflections carries
 *       T1 (R2)^(2k) T2 of the pixel (exact Fresnel, unpolarized: R2 at the
 *       internal angle, T1 = 1 - R1 at entry, T2 = 1 - R2 at exit), the
 *       weight the tracer gives the branch;
 *   exit direction        parallel to the incident one (sin of the angle).
 * Over theta_i = 0..89 deg and the indices 1.33, 1.5, 2.42. A control row
 * compares the same traces against the closed form for an index off by 1e-9
 * and must find errors far above the tolerance: the check can fail. */
#include <float.h>
#include <math.h>
#include <mpfr.h>
#include <stdio.h>
#include <string.h>

#include "checker.h"
#include "probe.h"
#include "ref_mpfr.h"
#include "render/raytree.h"
#include "scene/scene.h"
#include "glint/scene.h"

/* The bar for d. What the trace misses by is the ray offset: each
 * secondary ray starts off its surface by the scaled offset, eps = 256 ulps of
 * the box's coordinate magnitude (2 here) = 1.1e-13, along the normal, which
 * moves the traced line sideways by about eps sin(theta_t) / n per crossing
 * against d ~ t theta (1 - 1/n) at small angles: a relative bias of about
 * 2 eps / (t (n - 1)), 6.8e-13 for n = 1.33 (measured: 8.1e-13 at every small
 * angle, falling to 1.7e-13 at 80 deg), plus hit points rounded by a few ulps
 * of 2 (~1e-15). So 1e-12 holds relative at every angle above 0 and 1e-12 t
 * absolute everywhere, with little margin at n = 1.33. */
#define SLAB_D_REL_TOL 1e-12
#define SLAB_D_ABS_TOL 1e-12 /* times t, where d < 1 t (it vanishes at 0 deg) */

/* The ghost weights are products of at most six Fresnel factors, each within a
 * few ulps of MPFR's (the fresnel suite: <= 1.1e-16 absolute in R, 1.8e-16
 * relative in T), times the tracer's products cT' = cT - F cT: ~1e-15 relative
 * at worst; 1e-12 is the bar. */
#define SLAB_W_REL_TOL 1e-12

/* The exit ray is parallel to the incident one up to the rounding of the
 * refractions and reflections on its way: a few ulps each, amplified at the
 * exit by the refraction's conditioning d(theta_i)/d(theta_t) = n cos(theta_t)
 * / cos(theta_i) (130 at 89 deg for n = 2.42). The sine of the angle between
 * the two rays, in units of DBL_EPSILON times (1 + that factor), stays below
 * this many. */
#define SLAB_PARALLEL_ULPS 64.0

/* The slab: x and z in [-SLAB_HALF, SLAB_HALF], y in [-t/2, t/2], t = 1. The
 * ray meets the top face at x = SLAB_ENTRY_X; the k-th ghost leaves the far
 * face at x = SLAB_ENTRY_X + (2k + 1) t tan(theta_t), and is checked where
 * that lies inside the face (a ghost that reaches the side face leaves through
 * it, where the slab's closed form does not hold). The direct ray and the
 * first ghost always fit (3 tan(theta_t) <= 3.4 t at 89 deg for n = 1.33);
 * the second fits up to theta_t = 38 deg. A wider slab would let every ghost
 * fit, but the scaled offset grows with the box's coordinates and would eat
 * the displacement's tolerance. */
#define SLAB_T 1.0
#define SLAB_HALF 2.0
#define SLAB_ENTRY_X (-1.9)
#define SLAB_DEPTH 8 /* ghosts k = 0, 1, 2: 2k + 2 crossings */
#define SLAB_GHOSTS 3
#define SLAB_CONTROL_DN 1e-9

static const double slab_n[] = {1.33, 1.5, 2.42};

/* The scene: the slab alone, no lights, black background, no local shading. */
static struct glint_scene *slab_scene(double n)
{
    char text[1024];
    snprintf(text, sizeof text,
             "render: {max_depth: %d, threshold: 0}\n"
             "camera: {position: [0, 5, -10], look_at: [0, 0, 0], up: [0, 1, 0], fov_deg: 40}\n"
             "background: [0, 0, 0]\n"
             "lights: []\n"
             "materials:\n  glass: {refract: 1, ior: %.17g, fresnel: exact}\n"
             "objects:\n  - {box: {min: [%g, %g, %g], max: [%g, %g, %g]}, material: glass}\n",
             SLAB_DEPTH, n, -SLAB_HALF, -SLAB_T / 2, -SLAB_HALF, SLAB_HALF, SLAB_T / 2, SLAB_HALF);
    return glint_val_scene(text, "slab");
}

/* Closed forms at theta_i (radians) for index n, in MPFR: d, and R at the
 * internal angle and T1 = 1 - R at entry, rounded to double at the end. */
struct slab_ref {
    double d, r_in, t1, t2, tan_t, cos_t;
};

static void slab_reference(double n, double theta_i, struct slab_ref *out)
{
    struct glint_ref theta_t;
    struct glint_ref_fresnel f_out, f_in;
    mpfr_t a, b, c;
    mpfr_inits2(256, a, b, c, (mpfr_ptr)0);
    (void)glint_ref_theta_t(1.0, n, theta_i, &theta_t);
    mpfr_set_d(a, theta_i, MPFR_RNDN);
    mpfr_set_d(b, theta_t.hi, MPFR_RNDN);
    mpfr_add_d(b, b, theta_t.lo, MPFR_RNDN); /* theta_t to ~106 bits */
    mpfr_sub(c, a, b, MPFR_RNDN);
    mpfr_sin(c, c, MPFR_RNDN);
    mpfr_cos(a, b, MPFR_RNDN);
    mpfr_div(c, c, a, MPFR_RNDN);
    mpfr_mul_d(c, c, SLAB_T, MPFR_RNDN);
    out->d = mpfr_get_d(c, MPFR_RNDN);
    mpfr_tan(c, b, MPFR_RNDN);
    out->tan_t = mpfr_get_d(c, MPFR_RNDN);
    glint_ref_fresnel(1.0, n, cos(theta_i), &f_out);
    out->cos_t = mpfr_get_d(a, MPFR_RNDN);
    glint_ref_fresnel(n, 1.0, out->cos_t, &f_in);
    out->t1 = f_out.t.hi;
    out->r_in = f_in.r.hi;
    out->t2 = f_in.t.hi;
    mpfr_clears(a, b, c, (mpfr_ptr)0);
}

/* The exit rays of a traced slab path: the k-th leaves the far face after 2k
 * internal reflections. Follows refracted (entry), then k times reflected,
 * reflected, then refracted; the node reached is the escaping ray. */
static const struct glint_raytree_node *exit_ray(const struct glint_raytree *tree, int k)
{
    enum glint_ray_kind want[2 * SLAB_GHOSTS + 2];
    int steps = 0, j;
    want[steps++] = GLINT_RAY_REFRACTED;
    for (j = 0; j < 2 * k; j++) want[steps++] = GLINT_RAY_REFLECTED;
    want[steps++] = GLINT_RAY_REFRACTED;
    return glint_experiment_follow(tree, want, steps);
}

/* Distance of point p from the line o + s d (d unit). */
static double line_distance(glint_vec3 p, glint_vec3 o, glint_vec3 d)
{
    return glint_vec3_length(glint_vec3_cross(glint_vec3_sub(p, o), d));
}

struct slab_rows {
    int d_rel, d_abs, w, parallel, control, found;
};

static void slab_rows_add(struct glint_val_table *t, struct slab_rows *r)
{
    r->d_rel = glint_val_row_add(t, "displacement d, theta_i > 0 (relative)", "rel",
                                 GLINT_VAL_AT_MOST, SLAB_D_REL_TOL, 0);
    r->d_abs = glint_val_row_add(t, "displacement d, all angles (absolute, per t)", "abs",
                                 GLINT_VAL_AT_MOST, SLAB_D_ABS_TOL, 0);
    r->w = glint_val_row_add(t, "ghost weights T1 R^2k T2, k <= 2 (relative)", "rel", GLINT_VAL_AT_MOST,
                             SLAB_W_REL_TOL, 0);
    r->parallel = glint_val_row_add(t, "exit ray parallel to the incident (sin, conditioned)",
                                    "eps", GLINT_VAL_AT_MOST, SLAB_PARALLEL_ULPS, 0);
    r->found = glint_val_row_add(t, "traced paths missing an exit ray", "count",
                                 GLINT_VAL_AT_MOST, 0, 0);
    r->control = glint_val_row_add(t, "control: n off by 1e-9 is seen (misses)", "count",
                                   GLINT_VAL_AT_MOST, 0, 0);
}

/* One angle of one index: trace, compare, write the CSV row. */
static void slab_one(struct glint_val_table *t, const struct slab_rows *rows, FILE *csv,
                     const struct glint_scene *s, double n, double deg,
                     struct glint_raytree *tree)
{
    double th = deg * (GLINT_PI / 180.0), w_ref, err;
    glint_vec3 d = glint_vec3_make(sin(th), -cos(th), 0.0);
    glint_vec3 p0 = glint_vec3_make(SLAB_ENTRY_X, SLAB_T / 2, 0.0);
    glint_vec3 o = glint_vec3_madd(p0, d, -1.0);
    struct slab_ref ref, ctl;
    struct glint_error e;
    int k;
    slab_reference(n, th, &ref);
    slab_reference(n + SLAB_CONTROL_DN, th, &ctl);
    if (glint_raytree_trace_ray(s, &s->settings, o, d, tree, &e) != GLINT_OK) {
        glint_val_row_note(t, rows->found, 1, "n=%g theta_i=%g: %s", n, deg, e.message);
        return;
    }
    for (k = 0; k < SLAB_GHOSTS; k++) {
        const struct glint_raytree_node *x;
        double dm;
        if (SLAB_ENTRY_X + (2 * k + 1) * SLAB_T * ref.tan_t >= SLAB_HALF) continue;
        x = exit_ray(tree, k);
        if (!x) {
            glint_val_row_note(t, rows->found, 1, "n=%g theta_i=%g ghost %d", n, deg, k);
            continue;
        }
        glint_val_row_note(t, rows->found, 0, "n=%g theta_i=%g", n, deg);
        w_ref = ref.t1 * pow(ref.r_in, 2 * k) * ref.t2;
        err = fabs(x->weight - w_ref) / w_ref;
        glint_val_row_note(t, rows->w, err, "n=%g theta_i=%g ghost %d", n, deg, k);
        glint_val_row_note(t, rows->parallel,
                           glint_vec3_length(glint_vec3_cross(x->dir, d)) /
                               (DBL_EPSILON * (1.0 + n * ref.cos_t / cos(th))),
                           "n=%g theta_i=%g ghost %d", n, deg, k);
        if (k > 0) continue;
        dm = line_distance(x->origin, o, d);
        glint_val_row_note(t, rows->d_abs, fabs(dm - ref.d) / SLAB_T, "n=%g theta_i=%g", n, deg);
        if (deg > 0.0)
            glint_val_row_note(t, rows->d_rel, fabs(dm - ref.d) / ref.d, "n=%g theta_i=%g", n,
                               deg);
        if (deg > 0.0)
            glint_val_row_note(t, rows->control,
                               fabs(dm - ctl.d) <= SLAB_D_REL_TOL * ctl.d ? 1 : 0,
                               "n=%g theta_i=%g", n, deg);
        if (csv)
            fprintf(csv, "%.17g,%.17g,%.17g,%.17g,%.17g,%.17g\n", n, deg, ref.d, dm, w_ref,
                    x->weight);
    }
}

int glint_val_check_slab(const struct glint_optics_impl *impl, struct glint_val_table *t,
                         const struct glint_val_opts *o)
{
    struct glint_raytree tree = glint_val_tree();
    struct slab_rows rows;
    size_t m;
    (void)impl; /* an experiment traces through the renderer, not one function */
    slab_rows_add(t, &rows);
    if (o->csv) fprintf(o->csv, "n,theta_i_deg,d_closed_form,d_traced,w_direct_closed_form,w_direct_traced\n");
    for (m = 0; m < sizeof slab_n / sizeof slab_n[0]; m++) {
        struct glint_scene *s = slab_scene(slab_n[m]);
        int deg;
        if (!s) {
            glint_val_row_note(t, rows.found, 1, "n=%g: the scene did not load", slab_n[m]);
            continue;
        }
        for (deg = 0; deg <= 89; deg++) slab_one(t, &rows, o->csv, s, slab_n[m], deg, &tree);
        glint_scene_destroy(s);
    }
    return glint_val_table_failures(t);
}
