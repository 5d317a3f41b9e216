/* glint validation, experiment 5: the white furnace, measured through the tracer.
 *
 * (a) Only dielectric objects (exact Fresnel, no absorption, no local shading,
 * no lights) under a uniform background B: every camera ray's colour c plus
 * the weight its depth limit and adaptive threshold cut (the tracer's
 * dropped-weight counters, glint_stats) times B must give B, at every depth
 * and threshold. Nothing else may lose or make energy. The mean deficit
 * (B - c) / B over the image is what the limits cost; the suite writes it
 * against depth and threshold as CSV.
 *
 * (b) An absorbing sphere of radius r and index n seen at impact parameter b:
 * every internal chord of a sphere has the same angle theta_t to the normal
 * and so the same length, L = 2 r cos(theta_t) = 2 sqrt(r^2 - (b / n)^2) (the
 * refracted chord; 2 sqrt(r^2 - b^2) is the undeviated line's, right only for
 * n = 1, and off by 7 % in the colour at b = 0.5 r for n = 1.5), so the
 * Whitted tree is a chain and the colour is the series
 *     B [R + T^2 e^(-sigma L) / (1 - R e^(-sigma L))]
 * with R, T the unpolarized exact Fresnel values at the entry angle (the same
 * at every internal hit by reciprocity). Closed form in MPFR. */
#include <math.h>
#include <mpfr.h>
#include <stdio.h>
#include <string.h>

#include "checker.h"
#include "probe.h"
#include "glint/scene.h"
#include "ref_mpfr.h"
#include "render/tracer.h"
#include "scene/scene.h"

/* pixel + dropped B = B: both sides are sums of at most a few thousand
 * products of Fresnel factors, each rounded to ~1e-16 relative; a deep tree
 * (depth 64, ~2^10 branches kept) accumulates ~1e-14 at worst. 1e-12 is the
 * issue's bar. */
#define FURNACE_BALANCE_TOL 1e-12

/* The absorbing sphere: the series against MPFR. Each internal chord is
 * traced from an offset origin (256 ulps of the sphere's magnitude, ~1e-13),
 * so sigma L carries ~1e-13 sigma r of error, and R, T ~1e-16: 1e-12. */
#define FURNACE_SPHERE_TOL 1e-12

#define FURNACE_B 0.5
#define FURNACE_W 32
#define FURNACE_H 24

/* (a): scenes/white-furnace.yaml: glass, water and diamond spheres over a
 * glass slab, apart from one another, rendered at FURNACE_W x FURNACE_H. */
#ifndef GLINT_SOURCE_DIR
#define GLINT_SOURCE_DIR "."
#endif
#define FURNACE_SCENE GLINT_SOURCE_DIR "/scenes/white-furnace.yaml"

static struct glint_scene *furnace_load(void)
{
    struct glint_scene *s = NULL;
    struct glint_error err;
    if (glint_scene_load(FURNACE_SCENE, &s, &err) != GLINT_OK) {
        fprintf(stderr, "furnace: %s\n", err.message);
        return NULL;
    }
    s->settings.width = FURNACE_W;
    s->settings.height = FURNACE_H;
    return s;
}

/* (b): one absorbing glass sphere of radius 1 at the origin. */
static const char furnace_absorbing[] =
    "render: {max_depth: 64, threshold: 0}\n"
    "camera: {position: [0, 0, -6], look_at: [0, 0, 0], up: [0, 1, 0], fov_deg: 40}\n"
    "background: [0.5, 0.5, 0.5]\n"
    "lights: []\n"
    "materials:\n"
    "  tinted: {refract: 1, ior: 1.5, fresnel: exact, absorption: [0.05, 0.5, 2]}\n"
    "objects:\n"
    "  - {sphere: {center: [0, 0, 0], radius: 1}, material: tinted}\n";

struct furnace_case {
    int depth;
    double threshold;
};

/* Threshold 0 only where the full binary tree stays small (2^12 leaves); the
 * thresholds prune the deep trees. */
static const struct furnace_case furnace_cases[] = {
    {0, 0}, {1, 0}, {2, 0}, {4, 0}, {8, 0}, {12, 0},
    {16, 1e-2}, {16, 1e-4}, {16, 1e-6}, {32, 1e-4}, {32, 1e-6}, {64, 1e-6},
};

/* One depth and threshold over every pixel: the balance of each, and the mean
 * deficit written to the CSV. */
static void furnace_one(struct glint_val_table *t, int row, int control, FILE *csv,
                        struct glint_scene *s, const struct furnace_case *fc)
{
    double worst_without = 0.0;
    struct glint_tracer tr;
    struct glint_trace_ctx ctx;
    struct glint_error err;
    double deficit = 0.0, cut_depth = 0.0, cut_threshold = 0.0;
    int i, j;
    s->settings.max_depth = fc->depth;
    s->settings.threshold = fc->threshold;
    if (glint_tracer_init(&tr, s, &s->settings, glint_effects_analyze(s, &s->settings),
                          GLINT_TRACER_ACCEL_AUTO, &err) != GLINT_OK) {
        glint_val_row_note(t, row, 1.0, "depth %d: %s", fc->depth, err.message);
        return;
    }
    for (j = 0; j < FURNACE_H; j++) {
        for (i = 0; i < FURNACE_W; i++) {
            glint_vec3 c;
            double cut, e;
            memset(&ctx, 0, sizeof ctx);
            c = glint_tracer_pixel_sample(&tr, &ctx, i, j, 0.5, 0.5);
            cut = ctx.stats.dropped_depth + ctx.stats.dropped_threshold;
            e = fmax(fabs(c.x + cut * FURNACE_B - FURNACE_B),
                     fmax(fabs(c.y + cut * FURNACE_B - FURNACE_B),
                          fabs(c.z + cut * FURNACE_B - FURNACE_B))) / FURNACE_B;
            glint_val_row_note(t, row, e, "depth %d threshold %g pixel %d,%d", fc->depth,
                               fc->threshold, i, j);
            worst_without = fmax(worst_without, fabs(c.x - FURNACE_B) / FURNACE_B);
            deficit += (FURNACE_B - c.x) / FURNACE_B;
            cut_depth += ctx.stats.dropped_depth;
            cut_threshold += ctx.stats.dropped_threshold;
        }
    }
    glint_tracer_destroy(&tr);
    /* the counters matter: without them the shallow renders miss the balance */
    if (fc->depth <= 4)
        glint_val_row_note(t, control, worst_without <= FURNACE_BALANCE_TOL ? 1.0 : 0.0,
                           "depth %d", fc->depth);
    if (csv) {
        const double n = FURNACE_W * FURNACE_H;
        fprintf(csv, "furnace,%d,%.17g,,mean_deficit,%.17g\n", fc->depth, fc->threshold,
                deficit / n);
        fprintf(csv, "furnace,%d,%.17g,,mean_cut_by_depth,%.17g\n", fc->depth, fc->threshold,
                cut_depth / n);
        fprintf(csv, "furnace,%d,%.17g,,mean_cut_by_threshold,%.17g\n", fc->depth,
                fc->threshold, cut_threshold / n);
    }
}

#define FURNACE_SPHERE_N 1.5

/* The series for one channel, in MPFR: B [R + T^2 a / (1 - R a)], a = e^(-sigma L). */
static double sphere_series(double r_fresnel, double t_fresnel, double sigma, double b)
{
    mpfr_t a, l, num, den;
    double out;
    mpfr_inits2(256, a, l, num, den, (mpfr_ptr)0);
    mpfr_set_d(l, b, MPFR_RNDN);
    mpfr_div_d(l, l, FURNACE_SPHERE_N, MPFR_RNDN);
    mpfr_sqr(l, l, MPFR_RNDN);
    mpfr_d_sub(l, 1.0, l, MPFR_RNDN);
    mpfr_sqrt(l, l, MPFR_RNDN);
    mpfr_mul_2ui(l, l, 1, MPFR_RNDN); /* L = 2 sqrt(1 - (b/n)^2), r = 1 */
    mpfr_mul_d(a, l, -sigma, MPFR_RNDN);
    mpfr_exp(a, a, MPFR_RNDN);
    mpfr_mul_d(num, a, t_fresnel, MPFR_RNDN);
    mpfr_mul_d(num, num, t_fresnel, MPFR_RNDN);
    mpfr_mul_d(den, a, r_fresnel, MPFR_RNDN);
    mpfr_d_sub(den, 1.0, den, MPFR_RNDN);
    mpfr_div(num, num, den, MPFR_RNDN);
    mpfr_add_d(num, num, r_fresnel, MPFR_RNDN);
    mpfr_mul_d(num, num, FURNACE_B, MPFR_RNDN);
    out = mpfr_get_d(num, MPFR_RNDN);
    mpfr_clears(a, l, num, den, (mpfr_ptr)0);
    return out;
}

/* (b) at impact parameters b = 0, 0.05, ..., 0.95 and 0.99 of the radius. */
static void furnace_sphere(struct glint_val_table *t, int row, FILE *csv)
{
    struct glint_scene *s = glint_val_scene(furnace_absorbing, "furnace-absorbing");
    struct glint_tracer tr;
    struct glint_trace_ctx ctx;
    struct glint_medium_stack outside = {0};
    struct glint_error err;
    int k;
    if (!s || glint_tracer_init(&tr, s, &s->settings, glint_effects_analyze(s, &s->settings),
                                GLINT_TRACER_ACCEL_AUTO, &err) != GLINT_OK) {
        glint_val_row_note(t, row, 1.0, "the absorbing sphere's scene did not load or init");
        glint_scene_destroy(s);
        return;
    }
    for (k = 0; k <= 20; k++) {
        double b = k < 20 ? 0.05 * k : 0.99, got[3], want[3], e = 0.0;
        const glint_vec3 sigma = s->materials[0].absorption;
        const double sig[3] = {sigma.x, sigma.y, sigma.z};
        struct glint_ref_fresnel f;
        glint_vec3 c;
        int ch;
        glint_ref_fresnel(1.0, FURNACE_SPHERE_N, sqrt(1.0 - b * b), &f);
        memset(&ctx, 0, sizeof ctx);
        c = glint_tracer_trace_ray(&tr, &ctx, glint_vec3_make(b, 0.0, -5.0),
                                   glint_vec3_make(0.0, 0.0, 1.0), &outside);
        got[0] = c.x, got[1] = c.y, got[2] = c.z;
        for (ch = 0; ch < 3; ch++) {
            want[ch] = sphere_series(f.r.hi, f.t.hi, sig[ch], b);
            e = fmax(e, fabs(got[ch] - want[ch]) / want[ch]);
        }
        glint_val_row_note(t, row, e, "b = %g r", b);
        for (ch = 0; csv && ch < 3; ch++) {
            fprintf(csv, "absorbing_sphere,64,0,%g,closed_form_%c,%.17g\n", b, "rgb"[ch],
                    want[ch]);
            fprintf(csv, "absorbing_sphere,64,0,%g,traced_%c,%.17g\n", b, "rgb"[ch], got[ch]);
        }
    }
    glint_tracer_destroy(&tr);
    glint_scene_destroy(s);
}

int glint_val_check_furnace(const struct glint_optics_impl *impl, struct glint_val_table *t,
                            const struct glint_val_opts *o)
{
    struct glint_scene *s = furnace_load();
    int balance, control, sphere;
    size_t k;
    (void)impl; /* an experiment traces through the renderer, not one function */
    balance = glint_val_row_add(t, "pixel + dropped weight x B = B (relative to B)", "rel",
                                GLINT_VAL_AT_MOST, FURNACE_BALANCE_TOL, 0);
    control = glint_val_row_add(t, "control: depth <= 4 misses B without the counters", "count",
                                GLINT_VAL_AT_MOST, 0, 0);
    sphere = glint_val_row_add(t, "absorbing sphere: B [R + T^2 a / (1 - R a)]", "rel",
                               GLINT_VAL_AT_MOST, FURNACE_SPHERE_TOL, 0);
    if (o->csv) fprintf(o->csv, "series,depth,threshold,b_over_r,quantity,value\n");
    if (!s) glint_val_row_note(t, balance, 1.0, "the furnace scene did not load");
    for (k = 0; s && k < sizeof furnace_cases / sizeof furnace_cases[0]; k++)
        furnace_one(t, balance, control, o->csv, s, &furnace_cases[k]);
    glint_scene_destroy(s);
    furnace_sphere(t, sphere, o->csv);
    return glint_val_table_failures(t);
}
