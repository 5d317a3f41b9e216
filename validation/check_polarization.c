/* glint validation: polarization through the tracer (render.polarization:
 * stokes) against closed forms. Every number here comes from
 * glint_tracer_trace_stokes (or a render) on a scene made from text; the
 * references are the Fresnel equations written out here in long double,
 * independently of src/optics:
 *   r_s = (n1 c_i - n2 c_t) / (n1 c_i + n2 c_t),  r_p = (n2 c_i - n1 c_t) / (n2 c_i + n1 c_t).
 * Mirrors are glass spheres with an absorption so strong that the refracted
 * light dies inside (exp(-1e4 t) is 0 in double beyond t = 0.08), so each
 * sphere is one reflecting interface and nothing else.
 *   1. Brewster: reflection at arctan(n2/n1) is fully s-polarized, DoLP = 1, and
 *      the crossed analyzer passes nothing (also in scenes/brewster.yaml's image);
 *      S0 = B cos^2(2 theta_B) / 2.
 *   2. Pile of plates under a uniform sky: T_s, T_p and S1/S0 =
 *      (T_s - T_p) / (T_s + T_p) of light through m plates, against
 *      T = (1 - R)^(2m) (no internal reflections: max_depth 2m, m = 1..5) and
 *      T = (1 - R) / (1 + (2m - 1) R) (Stokes' sum, m = 1..4, every internal
 *      reflection down to a threshold whose cut is bounded: pile_plan).
 *   4. One interface, stokes against averaged: S0 within 1 ulp of the averaged
 *      colour (reflection and transmission, all angles); two reflections in one
 *      plane give B (Rs1 Rs2 + Rp1 Rp2) / 2 where averaging says
 *      B (Rs1 + Rp1)(Rs2 + Rp2) / 4; with the second plane turned by phi,
 *      B/2 [cos^2 phi (Rs1 Rs2 + Rp1 Rp2) + sin^2 phi (Rs1 Rp2 + Rp1 Rs2)].
 *   3. Fresnel rhomb: two total internal reflections at 54.6231 deg (n = 1.51)
 *      turn +45 deg linear light, made by a Brewster reflection, circular. */
#include <float.h>
#include <math.h>
#include <stdio.h>
#include <string.h>

#include "checker.h"
#include "optics/polarization.h"
#include "probe.h"
#include "render/render.h"
#include "render/tracer.h"
#include "report/polar_pile.h"
#include "scene/effects.h"
#include "scene/scene.h"

#ifndef GLINT_SOURCE_DIR
#define GLINT_SOURCE_DIR "."
#endif

/* The issue's bound for Brewster's angle: the traced DoLP is 1 and the crossed
 * analyzer's share 0 to this. At the exact angle Rp is of order (1e-16)^2, so
 * what remains is the rounding of (Rs + Rp)/2 against (Rs - Rp)/2. */
#define POL_BREWSTER_TOL 1e-12
/* Traced against closed-form reflectances, relative: the sphere's normal at the
 * hit carries ~1e-15 rad of rounding (hit point, reprojection), which moves R by
 * ~1e-14 relative; 1e-12 is the margin over that. */
#define POL_CLOSED_TOL 1e-12
/* Two reflections: the second ray leaves the first sphere from an offset origin
 * (geom/offset.h, ~1e-13 for coordinates ~1), so it meets the unit second sphere
 * ~1e-13 from the aimed point and its normal turns by ~1e-13 rad; dR/dtheta / R
 * is up to ~10 away from Brewster's angle: ~1e-12 relative, and 1e-10 the
 * margin over it. Errors are relative to the averaged product
 * (Rs1 + Rp1)(Rs2 + Rp2) / 4, the scale of the pixel: near Brewster's angle the
 * s-p cross terms vanish and their own relative error means nothing. */
#define POL_TWO_TOL 1e-10
/* One interface: S0 of the Stokes path against the averaged colour, in ulps.
 * The Stokes path adds l.s0 a + l.s1 b with l.s1 = 0, the averaged path l a:
 * equal bit for bit by construction; the issue asks for 1 ulp. */
#define POL_SINGLE_ULPS 1.0
/* Pile of plates with every internal reflection (check_pile_sum below): per
 * polarization the traced sum is a subset of the closed form's series, so it
 * errs low by the weight the threshold cuts, bounded by pile_tail(); the
 * thresholds and the named tolerances that bound is derived into are in
 * pile_plan[]. */
/* The rounding of one traced sum, absolute (values ~1): a node adds two children
 * in double along at most GLINT_DEPTH_MAX = 64 levels (64 x 2^-53 = 7e-15
 * relative), and the directions' rounding (~1e-16 rad) moves R by ~1e-15
 * relative; 1e-12 is the margin over both. */
#define POL_PILE_ROUNDING 1e-12
/* The cut's own rounding: a branch weight within this relative distance of the
 * threshold could fall on either side of it, so the bound's kept paths must
 * clear the threshold by this factor. */
#define POL_PILE_CUT_MARGIN 1e-9
/* Deep enough that the threshold, not the depth, ends every branch (the check
 * counts the depth-limited rays, which must be 0): the limit of the format. */
#define POL_PILE_DEPTH 64
/* The straight path through the plates (max_depth 2m): 2m interfaces of
 * rounding each, the closed form in long double. */
#define POL_PILE_DIRECT_TOL 1e-12
/* The rhomb's |S3|/S0: the issue's bound. */
#define POL_RHOMB_TOL 1e-10
/* The solved rhomb angles against the issue's 54.6231 and 48.6244 deg: half a
 * unit of their last quoted digit. */
#define POL_RHOMB_ANGLE_TOL 5e-5
/* The traced phase of two TIRs against 2 d(theta) of the closed form, radians:
 * the rhomb's directions carry ~1e-15 rad of rounding and dd/dtheta stays
 * below ~10 from 1 deg above the critical angle on: ~1e-14; 1e-10 the margin. */
#define POL_RHOMB_PHASE_TOL 1e-10

#define POL_PI 3.141592653589793238462643383279503L

/* ---- closed forms ----------------------------------------------------------- */

struct fresnel_ld {
    long double rs, rp;
};

static struct fresnel_ld fresnel_ld(long double n1, long double n2, long double theta)
{
    struct fresnel_ld f;
    long double ci = cosl(theta), si = sinl(theta), st = n1 / n2 * si;
    long double ct = sqrtl(1.0L - st * st);
    long double a = (n1 * ci - n2 * ct) / (n1 * ci + n2 * ct);
    long double b = (n2 * ci - n1 * ct) / (n2 * ci + n1 * ct);
    f.rs = a * a;
    f.rp = b * b;
    return f;
}

static double rel_err(double got, long double want)
{
    if (want == 0.0L) return fabs(got);
    return (double)fabsl(((long double)got - want) / want);
}

/* ---- scenes ----------------------------------------------------------------- */

/* A reflecting sphere: a glass ball of index n that swallows what enters it. */
struct mirror {
    glint_vec3 centre;
    double n;
};

#define POL_SPHERE_R 1.0
#define POL_BLACK_ABSORPTION 1e4

/* A scene of up to two mirror spheres under background b, camera at eye. */
static struct glint_scene *mirror_scene(const struct mirror *m, int count, glint_vec3 eye,
                                        glint_vec3 look, double b, int depth)
{
    char text[4096];
    int len, k;
    len = snprintf(text, sizeof text,
                   "image: {width: 8, height: 8}\n"
                   "render: {max_depth: %d, polarization: stokes}\n"
                   "camera: {position: [%.17g, %.17g, %.17g], look_at: [%.17g, %.17g, %.17g],"
                   " up: [0.12, 0.97, 0.21]}\n"
                   "background: [%.17g, %.17g, %.17g]\n"
                   "materials:\n",
                   depth, eye.x, eye.y, eye.z, look.x, look.y, look.z, b, b, b);
    for (k = 0; k < count; k++)
        len += snprintf(text + len, sizeof text - (size_t)len,
                        "  g%d: {refract: 1, ior: %.17g, fresnel: exact, ka: [0, 0, 0], "
                        "absorption: [%g, %g, %g]}\n",
                        k, m[k].n, POL_BLACK_ABSORPTION, POL_BLACK_ABSORPTION,
                        POL_BLACK_ABSORPTION);
    len += snprintf(text + len, sizeof text - (size_t)len, "objects:\n");
    for (k = 0; k < count; k++)
        len += snprintf(text + len, sizeof text - (size_t)len,
                        "  - {sphere: {center: [%.17g, %.17g, %.17g], radius: %g}, "
                        "material: g%d}\n",
                        m[k].centre.x, m[k].centre.y, m[k].centre.z, POL_SPHERE_R, k);
    return glint_val_scene(text, "polarization-mirrors");
}

struct probe {
    struct glint_scene *s;
    struct glint_tracer tr;
    struct glint_trace_ctx ctx;
    bool ok;
};

static bool probe_open(struct probe *p, struct glint_scene *s)
{
    struct glint_error err;
    memset(p, 0, sizeof *p);
    p->s = s;
    if (s == NULL) return false;
    if (glint_tracer_init(&p->tr, s, &s->settings, glint_effects_analyze(s, &s->settings),
                          GLINT_TRACER_ACCEL_AUTO, &err) != GLINT_OK) {
        fprintf(stderr, "polarization: %s\n", err.message);
        glint_scene_destroy(s);
        p->s = NULL;
        return false;
    }
    p->ok = true;
    return true;
}

static void probe_close(struct probe *p)
{
    if (p->ok) glint_tracer_destroy(&p->tr);
    if (p->s) glint_scene_destroy(p->s);
    p->ok = false;
    p->s = NULL;
}

/* The red channel's Stokes vector of the ray (o, d) in the frame x. */
static glint_stokes stokes_of(struct probe *p, glint_vec3 o, glint_vec3 d, glint_vec3 x)
{
    struct glint_stokes_rgb v =
        glint_tracer_trace_stokes(&p->tr, &p->ctx, o, d, x, &p->tr.camera_media);
    glint_stokes r = {v.s0.x, v.s1.x, v.s2.x, v.s3.x};
    return r;
}

static double averaged_of(struct probe *p, glint_vec3 o, glint_vec3 d)
{
    return glint_tracer_trace_ray(&p->tr, &p->ctx, o, d, &p->tr.camera_media).x;
}

/* The geometry of a ray in the plane z = 0 meeting a mirror at the origin's
 * sphere point with normal n = (0, 1, 0) at angle theta: the incoming
 * direction, and the sphere centre for a hit at p. */
static glint_vec3 incoming(double theta)
{
    return glint_vec3_make(sin(theta), -cos(theta), 0.0);
}

static glint_vec3 centre_for(glint_vec3 p, glint_vec3 n)
{
    return glint_vec3_sub(p, glint_vec3_scale(n, POL_SPHERE_R));
}

/* ---- 1. Brewster's angle ---------------------------------------------------- */

static const double brewster_n[] = {1.33, 1.5, 1.7, 2.417};

static void check_brewster(struct glint_val_table *t, FILE *csv)
{
    int dolp = glint_val_row_add(t, "1 Brewster: 1 - DoLP of the reflection", "1",
                                 GLINT_VAL_AT_MOST, POL_BREWSTER_TOL, 0);
    int crossed = glint_val_row_add(t, "1 Brewster: crossed analyzer / S0", "1",
                                    GLINT_VAL_AT_MOST, POL_BREWSTER_TOL, 0);
    int s0 = glint_val_row_add(t, "1 Brewster: S0 vs B cos^2(2 theta_B) / 2", "rel",
                               GLINT_VAL_AT_MOST, POL_CLOSED_TOL, 0);
    size_t k;
    for (k = 0; k < sizeof brewster_n / sizeof brewster_n[0]; k++) {
        double n = brewster_n[k], theta = atan(n);
        glint_vec3 d = incoming(theta), hit = glint_vec3_make(0, 0, 0);
        glint_vec3 o = glint_vec3_sub(hit, glint_vec3_scale(d, 5.0));
        glint_vec3 s_axis = glint_vec3_make(0, 0, 1); /* perpendicular to the plane z = 0 */
        struct mirror m = {centre_for(hit, glint_vec3_make(0, 1, 0)), n};
        struct probe p;
        glint_stokes v, x;
        long double want;
        if (!probe_open(&p, mirror_scene(&m, 1, o, hit, 1.0, 4))) {
            glint_val_row_note(t, dolp, 1, "n = %g: the scene did not load", n);
            continue;
        }
        v = stokes_of(&p, o, d, s_axis);
        x = glint_polarizer_apply(v, GLINT_PI / 2.0);
        want = 0.5L * powl(cosl(2.0L * atanl((long double)n)), 2);
        glint_val_row_note(t, dolp, 1.0 - glint_stokes_dolp(v), "n = %g", n);
        glint_val_row_note(t, crossed, v.s0 > 0.0 ? x.s0 / v.s0 : 1.0, "n = %g", n);
        glint_val_row_note(t, s0, rel_err(v.s0, want), "n = %g", n);
        if (csv)
            fprintf(csv, "brewster,%.17g,%.17g,%.17g,%.17g,%.17g\n", n, v.s0, v.s1, v.s2,
                    x.s0);
        probe_close(&p);
    }
}

/* The crossed analyzer in the image of scenes/brewster.yaml: its centre pixel
 * (the camera ray at Brewster's angle) is dark. */
static void check_brewster_image(struct glint_val_table *t)
{
    int row = glint_val_row_add(t, "1 Brewster image: centre R / stokes.S0.R, crossed", "1",
                                GLINT_VAL_AT_MOST, POL_BREWSTER_TOL, 0);
    struct glint_scene *s = NULL;
    struct glint_render_options opt;
    struct glint_image img;
    struct glint_error err;
    const float *s0;
    size_t c;
    if (glint_scene_load(GLINT_SOURCE_DIR "/scenes/brewster.yaml", &s, &err) != GLINT_OK) {
        glint_val_row_note(t, row, 1, "%s", err.message);
        return;
    }
    glint_render_options_init(&opt, s);
    opt.threads = 1;
    if (glint_render(s, &opt, &img, NULL, &err) != GLINT_OK) {
        glint_val_row_note(t, row, 1, "%s", err.message);
        glint_scene_destroy(s);
        return;
    }
    /* odd sizes: the centre pixel's ray is the camera's axis */
    c = (size_t)(img.height / 2) * (size_t)img.width + (size_t)(img.width / 2);
    s0 = glint_image_find_channel(&img, "stokes.S0.R");
    if (s0 == NULL || !(s0[c] > 0.0f) || !s->polarizer.present)
        glint_val_row_note(t, row, 1, "no stokes.S0.R, no light or no analyzer at the centre");
    else
        glint_val_row_note(t, row, (double)img.rgb[3 * c] / (double)s0[c],
                           "pixel %d,%d: R %.9g of S0 %.9g", img.width / 2, img.height / 2,
                           (double)img.rgb[3 * c], (double)s0[c]);
    glint_image_destroy(&img);
    glint_scene_destroy(s);
}

/* ---- 4. one interface; two reflections -------------------------------------- */

static double ulps(double got, double want)
{
    double u = nextafter(fabs(want), INFINITY) - fabs(want);
    return fabs(got - want) / u;
}

/* Reflection off a sphere (unpolarized light in) and transmission out of glass
 * (a camera inside a glass ball looking out), Stokes S0 against averaged. */
static void check_single(struct glint_val_table *t, FILE *csv)
{
    int refl = glint_val_row_add(t, "4 one reflection: S0 vs averaged", "ulp", GLINT_VAL_AT_MOST,
                                 POL_SINGLE_ULPS, 0);
    int trans = glint_val_row_add(t, "4 one transmission (glass to air): S0 vs averaged", "ulp",
                                  GLINT_VAL_AT_MOST, POL_SINGLE_ULPS, 0);
    int deg;
    for (deg = 0; deg < 90; deg += 3) {
        double theta = (deg + 0.5) * GLINT_PI / 180.0;
        glint_vec3 d = incoming(theta), hit = glint_vec3_make(0, 0, 0);
        glint_vec3 o = glint_vec3_sub(hit, glint_vec3_scale(d, 5.0));
        struct mirror m = {centre_for(hit, glint_vec3_make(0, 1, 0)), 1.5};
        struct probe p;
        double a, s;
        if (!probe_open(&p, mirror_scene(&m, 1, o, hit, 0.7, 4))) {
            glint_val_row_note(t, refl, 1e30, "the scene did not load");
            return;
        }
        a = averaged_of(&p, o, d);
        s = stokes_of(&p, o, d, glint_vec3_make(0, 0, 1)).s0;
        glint_val_row_note(t, refl, ulps(s, a), "theta %g deg: %.17g vs %.17g", deg + 0.5, s, a);
        if (csv) fprintf(csv, "single_reflection,%.17g,%.17g,%.17g\n", theta, s, a);
        probe_close(&p);
    }
    /* from the centre of a clear glass ball every ray leaves at normal incidence;
     * off centre at sin(theta) = offset / R: a camera inside, rays from an
     * off-centre point */
    for (deg = 0; deg < 90; deg += 3) {
        char text[1024];
        double off = 0.99 * sin((deg + 0.5) * GLINT_PI / 180.0);
        glint_vec3 o = glint_vec3_make(off, 0, 0), d = glint_vec3_make(0, 1, 0);
        struct probe p;
        double a, s;
        snprintf(text, sizeof text,
                 "render: {max_depth: 1, polarization: stokes}\n"
                 "camera: {position: [%.17g, 0, 0], look_at: [%.17g, 1, 0], up: [0, 0, 1]}\n"
                 "background: [0.7, 0.7, 0.7]\n"
                 "materials: {g: {refract: 1, ior: 1.5, fresnel: exact}}\n"
                 "objects: [{sphere: {center: [0, 0, 0], radius: 1}, material: g}]\n",
                 off, off);
        if (!probe_open(&p, glint_val_scene(text, "polarization-ball"))) {
            glint_val_row_note(t, trans, 1e30, "the scene did not load");
            return;
        }
        a = averaged_of(&p, o, d);
        s = stokes_of(&p, o, d, glint_vec3_make(0, 0, 1)).s0;
        glint_val_row_note(t, trans, ulps(s, a), "offset %g: %.17g vs %.17g", off, s, a);
        if (csv) fprintf(csv, "single_transmission,%.17g,%.17g,%.17g\n", off, s, a);
        probe_close(&p);
    }
    (void)deg;
}

/* Two mirrors: the first at the origin (normal +y, angle theta1 in the plane
 * z = 0), the second 6 units along the reflected ray, its plane of incidence
 * turned by phi about that ray, angle theta2. Returns false if it did not load. */
static bool two_mirrors(double n, double theta1, double theta2, double phi, double *s0_stokes,
                        double *s0_avg)
{
    glint_vec3 d0 = incoming(theta1), n1 = glint_vec3_make(0, 1, 0), p1 = {0, 0, 0};
    glint_vec3 d1 = glint_reflect(d0, n1);
    glint_vec3 u = glint_vec3_normalize(glint_vec3_madd(n1, d1, -glint_vec3_dot(n1, d1)));
    glint_vec3 w = glint_vec3_cross(d1, u);
    glint_vec3 n2 = glint_vec3_add(glint_vec3_scale(d1, -cos(theta2)),
                                   glint_vec3_scale(glint_vec3_add(glint_vec3_scale(u, cos(phi)),
                                                                   glint_vec3_scale(w, sin(phi))),
                                                    sin(theta2)));
    glint_vec3 p2 = glint_vec3_madd(p1, d1, 6.0);
    glint_vec3 o = glint_vec3_madd(p1, d0, -5.0);
    struct mirror m[2] = {{centre_for(p1, n1), n}, {centre_for(p2, n2), n}};
    struct probe p;
    if (!probe_open(&p, mirror_scene(m, 2, o, p1, 1.0, 6))) return false;
    *s0_stokes = stokes_of(&p, o, d0, glint_vec3_make(0, 0, 1)).s0;
    *s0_avg = averaged_of(&p, o, d0);
    probe_close(&p);
    return true;
}

static void check_two_reflections(struct glint_val_table *t, FILE *csv)
{
    int same = glint_val_row_add(t, "4 two reflections, one plane: S0 vs (Rs1Rs2 + Rp1Rp2)/2",
                                 "rel", GLINT_VAL_AT_MOST, POL_TWO_TOL, 0);
    int avg = glint_val_row_add(t, "4 two reflections, averaged vs R1 R2", "rel",
                                GLINT_VAL_AT_MOST, POL_TWO_TOL, 0);
    int turned = glint_val_row_add(t, "4 two reflections, plane turned by phi: cos^2/sin^2 mix",
                                   "rel", GLINT_VAL_AT_MOST, POL_TWO_TOL, 0);
    int gap = glint_val_row_add(t, "4 largest stokes/averaged - 1 (what averaging hides)", "1",
                                GLINT_VAL_INFO, 0, 0);
    static const double pairs[][2] = {{30, 45}, {56.3, 56.3}, {50, 70}, {70, 40}, {65, 60}};
    static const double phis[] = {0, 20, 45, 60, 90};
    size_t a, b;
    for (a = 0; a < sizeof pairs / sizeof pairs[0]; a++) {
        double th1 = pairs[a][0] * GLINT_PI / 180.0, th2 = pairs[a][1] * GLINT_PI / 180.0;
        struct fresnel_ld f1 = fresnel_ld(1.0L, 1.5L, th1), f2 = fresnel_ld(1.0L, 1.5L, th2);
        for (b = 0; b < sizeof phis / sizeof phis[0]; b++) {
            long double phi = phis[b] * POL_PI / 180.0L, c2 = cosl(phi) * cosl(phi);
            long double s2 = sinl(phi) * sinl(phi);
            long double want = 0.5L * (c2 * (f1.rs * f2.rs + f1.rp * f2.rp) +
                                       s2 * (f1.rs * f2.rp + f1.rp * f2.rs));
            long double want_avg = 0.25L * (f1.rs + f1.rp) * (f2.rs + f2.rp);
            double s0, s0_avg;
            if (!two_mirrors(1.5, th1, th2, (double)phi, &s0, &s0_avg)) {
                glint_val_row_note(t, same, 1e30, "the scene did not load");
                return;
            }
            glint_val_row_note(t, b == 0 ? same : turned,
                               (double)(fabsl((long double)s0 - want) / want_avg),
                               "theta %g, %g deg, phi %g deg", pairs[a][0], pairs[a][1], phis[b]);
            glint_val_row_note(t, avg, rel_err(s0_avg, want_avg), "theta %g, %g deg",
                               pairs[a][0], pairs[a][1]);
            glint_val_row_note(t, gap, fabs(s0 / s0_avg - 1.0), "theta %g, %g deg, phi %g deg",
                               pairs[a][0], pairs[a][1], phis[b]);
            if (csv)
                fprintf(csv, "two_reflections,%g,%g,%g,%.17g,%.17g,%.17Lg\n", pairs[a][0],
                        pairs[a][1], phis[b], s0, s0_avg, want);
        }
    }
}

/* ---- 2. pile of plates ------------------------------------------------------ */

#define PILE_N 1.5
#define PILE_MAX 5

/* m plates (boxes 1 thick, 1 apart) under a unit sky box, a camera below: the
 * report's text of the pile (report/polar_pile.h). */
static struct glint_scene *pile_scene(int m, int depth, double threshold)
{
    char text[4096];
    if (glint_report_pile_text(text, sizeof text, PILE_N, m, depth, threshold) != 0) return NULL;
    return glint_val_scene(text, "pile-of-plates");
}

/* The thresholds of the summed piles and the tolerances the cut's bound gives
 * there. The tree of m plates holds ~(m (2m - 1))^j paths of 2j reflections
 * whose weight ~R^(2j) must clear the threshold, so the cost grows with the
 * precision as fast as the series converges; each threshold is the lowest that
 * keeps a pile's rays under ~2e6 (m = 4 at Brewster's angle: 2.0e6 rays). Each
 * tolerance bounds |traced - closed form| of T_s, T_p and the DoLP at 40 deg and
 * at Brewster's angle: the largest of pile_tail()'s bounds over those six
 * (m = 1: 8.2e-11, 2: 3.5e-6, 3: 8.9e-5, 4: 2.43e-3, all at Brewster's angle,
 * where T_s's series converges slowest and the averaged weight the threshold
 * sees is half the s weight per reflection) plus POL_PILE_ROUNDING, rounded up.
 * check_pile_sum recomputes the bound and fails if it outgrows a tolerance. */
static const struct pile_plan {
    double threshold;
    double tol;
} pile_plan[] = {
    {1e-12, 1e-10}, /* m = 1 */
    {1e-12, 4e-6},  /* m = 2 */
    {1e-11, 1e-4},  /* m = 3 */
    /* m = 4: the report's twin of scenes/pile-of-plates.yaml, whose tolerance
     * this check thereby re-derives */
    {GLINT_REPORT_PILE_THRESHOLD, GLINT_REPORT_PILE_TOL}
};
#define PILE_SUM_MAX ((int)(sizeof pile_plan / sizeof pile_plan[0]))
/* Terms of the series in y (one power per reflection) kept: 2j <= 2 * 20. */
#define PILE_SERIES_TERMS 41

/* c = a b, power series in y truncated to PILE_SERIES_TERMS terms. */
static void series_mul(const long double *a, const long double *b, long double *c)
{
    int i, k;
    for (i = 0; i < PILE_SERIES_TERMS; i++) {
        c[i] = 0.0L;
        for (k = 0; k <= i; k++) c[i] += a[k] * b[i - k];
    }
}

/* Stokes' sum expanded by the number of reflections: the transmittance of n
 * interfaces of reflectance r (either side, transmittance 1 - r), each
 * reflection weighted y, as a power series in y. Adding an interface to a
 * stack (T_k, R_k) gives T_k+1 = T_k (1 - r) G and R_k+1 = R_k + T_k^2 r y G,
 * G = 1 / (1 - R_k r y) = sum (R_k r y)^i: the geometric series in r^2 of the
 * light going back and forth between the stack and the new interface. At y = 1
 * it is (1 - r) / (1 + (n - 1) r). tn gets the coefficients. */
static void pile_series(long double r, int n, long double *tn)
{
    long double rk[PILE_SERIES_TERMS] = {0}, g[PILE_SERIES_TERMS], q[PILE_SERIES_TERMS];
    long double pw[PILE_SERIES_TERMS], tmp[PILE_SERIES_TERMS];
    int k, i, e;
    memset(tn, 0, PILE_SERIES_TERMS * sizeof *tn);
    tn[0] = 1.0L - r;
    rk[1] = r;
    for (k = 1; k < n; k++) {
        /* q = R_k r y; g = sum of its powers (q has no constant term) */
        q[0] = 0.0L;
        for (i = 1; i < PILE_SERIES_TERMS; i++) q[i] = rk[i - 1] * r;
        memset(g, 0, sizeof g);
        memset(pw, 0, sizeof pw);
        g[0] = pw[0] = 1.0L;
        for (e = 1; e < PILE_SERIES_TERMS; e++) {
            series_mul(pw, q, tmp);
            memcpy(pw, tmp, sizeof pw);
            for (i = 0; i < PILE_SERIES_TERMS; i++) g[i] += pw[i];
        }
        /* R_k+1 = R_k + T_k^2 r y G */
        series_mul(tn, tn, tmp);
        series_mul(tmp, g, pw);
        for (i = PILE_SERIES_TERMS - 1; i >= 1; i--) rk[i] += pw[i - 1] * r;
        /* T_k+1 = T_k (1 - r) G */
        series_mul(tn, g, tmp);
        for (i = 0; i < PILE_SERIES_TERMS; i++) tn[i] = tmp[i] * (1.0L - r);
    }
}

/* How many reflection pairs every kept path may have: a path through m plates
 * (2m interfaces) with j pairs crosses interfaces at most 2m + 4j(m - 1) times
 * (each pair's down and up run crosses at most the 2m - 2 interfaces between
 * the outer two), so its averaged weight, the product the tracer compares with
 * the threshold, is at least ra^(2j) (1 - ra)^(2m + 4j(m - 1)). Returns the
 * smallest j for which that bound falls under the threshold: every path with
 * fewer pairs is traced. */
static int pile_pairs_kept(long double ra, int m, double threshold)
{
    int j = 0;
    while (j < PILE_SERIES_TERMS / 2 &&
           powl(ra, 2 * j) * powl(1.0L - ra, 2 * m + 4 * j * (m - 1)) >=
               (long double)threshold * (1.0L + POL_PILE_CUT_MARGIN))
        j++;
    return j;
}

/* The bound of what the cut drops from one polarization's transmittance: the
 * series' terms of J or more reflection pairs, J = pile_pairs_kept (the traced
 * sum holds every term below J and a part of the others, all positive). */
static long double pile_tail(long double r, int m, int pairs)
{
    long double tn[PILE_SERIES_TERMS], kept = 0.0L;
    int i;
    pile_series(r, 2 * m, tn);
    for (i = 0; i < 2 * pairs && i < PILE_SERIES_TERMS; i++) kept += tn[i];
    return (1.0L - r) / (1.0L + (2 * m - 1) * r) - kept;
}

/* The DoLP's bound from the intensities': (T_s - T_p) / (T_s + T_p) moves by
 * 2 (T_s d_p - T_p d_s) / ((T_s + T_p)(T_s + T_p - d_s - d_p)) when the traced
 * sums are low by d_s, d_p in [0, b_s], [0, b_p]. */
static long double dolp_bound(long double ts, long double tp, long double bs, long double bp)
{
    return 2.0L * fmaxl(tp * bs, ts * bp) / ((ts + tp) * (ts + tp - bs - bp));
}

/* Transmitted light of the camera ray d through the pile: T_s = S0 + S1 and
 * T_p = S0 - S1 (a unit unpolarized sky brings 1/2 in each; s = x = z). */
struct pile_traced {
    double ts, tp, dolp;
    struct glint_stats stats;
};

static bool trace_pile(int m, int depth, double threshold, glint_vec3 d, struct pile_traced *out)
{
    glint_vec3 o = glint_vec3_make(0, -1, 0), x = glint_vec3_make(0, 0, 1);
    struct probe p;
    glint_stokes v;
    if (!probe_open(&p, pile_scene(m, depth, threshold))) return false;
    v = stokes_of(&p, o, d, x);
    out->stats = p.ctx.stats;
    probe_close(&p);
    out->ts = v.s0 + v.s1;
    out->tp = v.s0 - v.s1;
    out->dolp = v.s1 / v.s0;
    return true;
}

static const double pile_angles[] = {40, 56.309932474020215};

/* 2. without internal reflections: max_depth 2m cuts every reflected path */
static void check_pile_direct(struct glint_val_table *t, FILE *csv)
{
    int row = glint_val_row_add(t, "2 pile, no internal reflections: T_s, T_p, S1/S0 vs (1-R)^2m",
                                "abs", GLINT_VAL_AT_MOST, POL_PILE_DIRECT_TOL, 0);
    size_t a;
    int m;
    for (a = 0; a < sizeof pile_angles / sizeof pile_angles[0]; a++) {
        double theta = pile_angles[a] * GLINT_PI / 180.0;
        struct fresnel_ld f = fresnel_ld(1.0L, PILE_N, theta);
        glint_vec3 d = glint_vec3_make(sin(theta), cos(theta), 0.0);
        for (m = 1; m <= PILE_MAX; m++) {
            long double ts = powl(1.0L - f.rs, 2 * m), tp = powl(1.0L - f.rp, 2 * m);
            long double want = (ts - tp) / (ts + tp);
            struct pile_traced g;
            if (!trace_pile(m, 2 * m, 0.0, d, &g)) {
                glint_val_row_note(t, row, 1, "the scene did not load");
                return;
            }
            glint_val_row_note(t, row,
                               (double)fmaxl(fmaxl(fabsl(g.ts - ts), fabsl(g.tp - tp)),
                                             fabsl(g.dolp - want)),
                               "theta %g deg, m %d: S1/S0 %.17g vs %.17Lg", pile_angles[a], m,
                               g.dolp, want);
            if (csv)
                fprintf(csv, "pile_direct,%g,%d,%.17g,%.17g,%.17g,%.17Lg\n", pile_angles[a], m,
                        g.ts, g.tp, g.dolp, want);
        }
    }
}

/* 2. every internal reflection: the pile traced with pile_plan's threshold
 * against Stokes' sum per polarization, T = (1 - R) / (1 + (2m - 1) R). */
static void check_pile_sum(struct glint_val_table *t, FILE *csv)
{
    int rows[PILE_SUM_MAX], bound, depth, control;
    size_t a;
    int m;
    for (m = 1; m <= PILE_SUM_MAX; m++) {
        char what[96];
        snprintf(what, sizeof what, "2 pile m=%d, all reflections: T_s, T_p, S1/S0 vs Stokes", m);
        rows[m - 1] = glint_val_row_add(t, what, "abs", GLINT_VAL_AT_MOST, pile_plan[m - 1].tol, 0);
    }
    bound = glint_val_row_add(t, "2 pile: cut's bound + rounding / tolerance", "1",
                              GLINT_VAL_AT_MOST, 1.0, 0);
    depth = glint_val_row_add(t, "2 pile: rays cut by the depth limit", "count",
                              GLINT_VAL_AT_MOST, 0.0, 0);
    control = glint_val_row_add(t, "2 pile: tolerance / (Stokes - no internal), T_s and DoLP", "1",
                                GLINT_VAL_AT_MOST, 0.5, 0);
    for (a = 0; a < sizeof pile_angles / sizeof pile_angles[0]; a++) {
        double theta = pile_angles[a] * GLINT_PI / 180.0;
        struct fresnel_ld f = fresnel_ld(1.0L, PILE_N, theta);
        glint_vec3 d = glint_vec3_make(sin(theta), cos(theta), 0.0);
        for (m = 1; m <= PILE_SUM_MAX; m++) {
            const struct pile_plan *pl = &pile_plan[m - 1];
            long double ts = (1.0L - f.rs) / (1.0L + (2 * m - 1) * f.rs);
            long double tp = (1.0L - f.rp) / (1.0L + (2 * m - 1) * f.rp);
            long double want = (ts - tp) / (ts + tp);
            long double ts_n = powl(1.0L - f.rs, 2 * m), tp_n = powl(1.0L - f.rp, 2 * m);
            long double want_n = (ts_n - tp_n) / (ts_n + tp_n);
            int pairs = pile_pairs_kept(0.5L * (f.rs + f.rp), m, pl->threshold);
            long double bs = pile_tail(f.rs, m, pairs), bp = pile_tail(f.rp, m, pairs);
            long double bd = dolp_bound(ts, tp, bs, bp);
            struct pile_traced g;
            if (!trace_pile(m, POL_PILE_DEPTH, pl->threshold, d, &g)) {
                glint_val_row_note(t, rows[m - 1], 1, "the scene did not load");
                return;
            }
            glint_val_row_note(t, rows[m - 1],
                               (double)fmaxl(fmaxl(fabsl(g.ts - ts), fabsl(g.tp - tp)),
                                             fabsl(g.dolp - want)),
                               "theta %g deg: T_s %.12g vs %.12Lg, S1/S0 %.12g vs %.12Lg, "
                               "%llu rays", pile_angles[a], g.ts, ts, g.dolp, want,
                               (unsigned long long)(g.stats.reflected + g.stats.refracted));
            glint_val_row_note(t, bound,
                               (double)((fmaxl(fmaxl(bs, bp), bd) + POL_PILE_ROUNDING) / pl->tol),
                               "theta %g deg, m %d: %d pairs kept, bounds T_s %.3Lg, T_p %.3Lg, "
                               "DoLP %.3Lg", pile_angles[a], m, pairs, bs, bp, bd);
            glint_val_row_note(t, depth, (double)g.stats.depth_limited, "theta %g deg, m %d",
                               pile_angles[a], m);
            glint_val_row_note(t, control,
                               pl->tol / (double)fminl(ts - ts_n, fabsl(want - want_n)),
                               "theta %g deg, m %d: T_s gains %.3Lg, DoLP %.3Lg", pile_angles[a],
                               m, ts - ts_n, want - want_n);
            if (csv)
                fprintf(csv, "pile_sum,%g,%d,%.17g,%.17g,%.17g,%.17Lg,%.17Lg,%.17Lg\n",
                        pile_angles[a], m, g.ts, g.tp, g.dolp, ts, tp, want);
        }
    }
}

/* ---- 3. Fresnel rhomb ------------------------------------------------------- */

#define RHOMB_N 1.51
/* The phase sweep ends here: the rhomb is 2 tan(theta) long, and beyond ~83 deg
 * its long path leaves the fixed mirror and emitter layout of rhomb_scene. */
#define RHOMB_SWEEP_MAX_DEG 80.0L
/* tan(d/2) = cos(theta) sqrt(sin^2(theta) - 1/n^2) / sin^2(theta): the TIR phase
 * difference of glass n to air (Born & Wolf 1.5.4), the issue's formula. */
static long double tir_phase(long double n, long double theta)
{
    long double c = cosl(theta), s2 = sinl(theta) * sinl(theta);
    return 2.0L * atanl(c * sqrtl(s2 - 1.0L / (n * n)) / s2);
}

/* The angle in (lo, hi) where the phase is 45 deg, by bisection (the phase
 * rises from 0 at the critical angle to its maximum, then falls to 0 at
 * grazing: one root on each side). */
static long double rhomb_angle(long double lo, long double hi, bool rising)
{
    int k;
    for (k = 0; k < 200; k++) {
        long double mid = 0.5L * (lo + hi);
        bool above = tir_phase(RHOMB_N, mid) > POL_PI / 4.0L;
        if (above == rising)
            hi = mid;
        else
            lo = mid;
    }
    return 0.5L * (lo + hi);
}

/* A rhomb of index RHOMB_N, 1 high: the ray enters the face normal to d_in =
 * (sin, cos, 0) at mid-height, meets the top and the bottom at theta (TIR) and
 * leaves through the face normal to d_in. The light comes from an emitting ball
 * by a Brewster reflection off an absorbing glass ball whose plane of incidence
 * is turned 45 deg from the rhomb's, so it enters as +45 deg linear light.
 * max_depth 5 is the path: exit face, bottom, top, entry face, mirror, the
 * emitter at the limit (its local shading): every other path (4 % reflections
 * at the end faces, light refracted into the mirror) is cut before it could
 * come back to the camera, or escapes to the black background. */
struct rhomb {
    double theta;
    glint_vec3 camera, dir; /* the camera ray: -d_in, into the exit face */
    char text[4096];
};

static void rhomb_scene(struct rhomb *r, double theta)
{
    double si = sin(theta), co = cos(theta), tb = atan(1.5);
    glint_vec3 d_in = glint_vec3_make(si, co, 0.0), z = glint_vec3_make(0, 0, 1);
    glint_vec3 e = glint_vec3_make(0, 0.5, 0), x = glint_vec3_make(2.0 * si / co, 0.5, 0);
    glint_vec3 q = glint_vec3_normalize(glint_vec3_cross(d_in, z));
    glint_vec3 s_b = glint_vec3_normalize(glint_vec3_add(z, q)); /* 45 deg from z */
    glint_vec3 t = glint_vec3_normalize(glint_vec3_cross(s_b, d_in));
    glint_vec3 n_m = glint_vec3_add(glint_vec3_scale(d_in, cos(tb)), glint_vec3_scale(t, sin(tb)));
    glint_vec3 m = glint_vec3_madd(e, d_in, -4.0);
    glint_vec3 back = glint_vec3_madd(glint_vec3_neg(d_in), n_m, 2.0 * cos(tb));
    glint_vec3 c_m = glint_vec3_madd(m, n_m, -POL_SPHERE_R), c_sky = glint_vec3_madd(m, back, 12.0);
    r->theta = theta;
    r->camera = glint_vec3_madd(x, d_in, 4.0);
    r->dir = glint_vec3_neg(d_in);
    snprintf(r->text, sizeof r->text,
             "render: {max_depth: 5, polarization: stokes}\n"
             "camera: {position: [%.17g, %.17g, %.17g], look_at: [%.17g, %.17g, %.17g], "
             "up: [0, 0, 1]}\n"
             "background: [0, 0, 0]\n"
             "materials:\n"
             "  glass: {refract: 1, ior: %.17g, fresnel: exact, ka: [0, 0, 0]}\n"
             "  mirror: {refract: 1, ior: 1.5, fresnel: exact, ka: [0, 0, 0], "
             "absorption: [%g, %g, %g]}\n"
             "  sky: {ka: [1, 1, 1], kd: [0, 0, 0]}\n"
             "objects:\n"
             "  - intersection:\n"
             "      - {box: {min: [-20, 0, -1], max: [20, 1, 1]}}\n"
             "      - {plane: {normal: [%.17g, %.17g, 0], offset: %.17g}}\n"
             "      - {plane: {normal: [%.17g, %.17g, 0], offset: %.17g}}\n"
             "    material: glass\n"
             "  - {sphere: {center: [%.17g, %.17g, %.17g], radius: %g}, material: mirror}\n"
             "  - {sphere: {center: [%.17g, %.17g, %.17g], radius: 3}, material: sky}\n",
             r->camera.x, r->camera.y, r->camera.z, x.x, x.y, x.z, RHOMB_N,
             POL_BLACK_ABSORPTION, POL_BLACK_ABSORPTION, POL_BLACK_ABSORPTION, d_in.x, d_in.y,
             glint_vec3_dot(d_in, x), -d_in.x, -d_in.y, -glint_vec3_dot(d_in, e), c_m.x, c_m.y,
             c_m.z, POL_SPHERE_R, c_sky.x, c_sky.y, c_sky.z);
}

static void check_rhomb(struct glint_val_table *t, FILE *csv)
{
    int circ = glint_val_row_add(t, "3 Fresnel rhomb: 1 - |S3|/S0 after two TIRs", "1",
                                 GLINT_VAL_AT_MOST, POL_RHOMB_TOL, 0);
    int angle = glint_val_row_add(t, "3 rhomb angles (deg), solved: 54.6231 and 48.6244", "deg",
                                  GLINT_VAL_AT_MOST, POL_RHOMB_ANGLE_TOL, 0);
    int phase = glint_val_row_add(t, "3 two TIRs: traced phase vs 2 d(theta), crit+1..80 deg", "rad",
                                  GLINT_VAL_AT_MOST, POL_RHOMB_PHASE_TOL, 0);
    int lin = glint_val_row_add(t, "3 rhomb: one root off by 1 deg is not circular (1 - |S3|/S0)",
                                "1", GLINT_VAL_INFO, 0, 0);
    long double crit = asinl(1.0L / RHOMB_N), peak = 0, best = -1;
    long double roots[2];
    int k;
    /* the phase's maximum, to split the two roots */
    for (k = 1; k < 2000; k++) {
        long double th = crit + (POL_PI / 2.0L - crit) * (long double)k / 2000.0L;
        if (tir_phase(RHOMB_N, th) > best) {
            best = tir_phase(RHOMB_N, th);
            peak = th;
        }
    }
    roots[0] = rhomb_angle(crit, peak, true);
    roots[1] = rhomb_angle(peak, POL_PI / 2.0L, false);
    glint_val_row_note(t, angle, (double)fabsl(roots[0] * 180.0L / POL_PI - 48.6244L), "%.7Lf deg",
                       roots[0] * 180.0L / POL_PI);
    glint_val_row_note(t, angle, (double)fabsl(roots[1] * 180.0L / POL_PI - 54.6231L), "%.7Lf deg",
                       roots[1] * 180.0L / POL_PI);
    for (k = 0; k < 3; k++) {
        static struct rhomb r;
        struct probe p;
        glint_stokes v;
        double theta = k < 2 ? (double)roots[k] : (double)roots[1] + GLINT_PI / 180.0;
        rhomb_scene(&r, theta);
        if (!probe_open(&p, glint_val_scene(r.text, "fresnel-rhomb"))) {
            glint_val_row_note(t, circ, 1, "the scene did not load");
            return;
        }
        v = stokes_of(&p, r.camera, r.dir, glint_vec3_make(0, 0, 1));
        probe_close(&p);
        glint_val_row_note(t, k < 2 ? circ : lin, v.s0 > 0.0 ? 1.0 - fabs(v.s3) / v.s0 : 1.0,
                           "theta %.7f deg: S = (%.6g, %.3g, %.3g, %.6g)", theta * 180.0 / GLINT_PI,
                           v.s0, v.s1, v.s2, v.s3);
        if (csv)
            fprintf(csv, "rhomb,%.17g,%.17g,%.17g,%.17g,%.17g\n", theta, v.s0, v.s1, v.s2, v.s3);
    }
    /* the phase over angles: linear +-45 deg light in, S2 = +-S0 cos D and
     * |S3| = S0 |sin D| out, D = 2 d(theta); the sign of S2 is the input's */
    for (k = 0; k <= 40; k++) {
        static struct rhomb r;
        struct probe p;
        glint_stokes v;
        long double lo = crit + POL_PI / 180.0L, hi = RHOMB_SWEEP_MAX_DEG * POL_PI / 180.0L;
        long double th = lo + (hi - lo) * (long double)k / 40.0L;
        long double want = 2.0L * tir_phase(RHOMB_N, th);
        double got_p, got_m;
        rhomb_scene(&r, (double)th);
        if (!probe_open(&p, glint_val_scene(r.text, "fresnel-rhomb"))) {
            glint_val_row_note(t, phase, 1, "the scene did not load");
            return;
        }
        v = stokes_of(&p, r.camera, r.dir, glint_vec3_make(0, 0, 1));
        probe_close(&p);
        got_p = atan2(fabs(v.s3), v.s2);
        got_m = atan2(fabs(v.s3), -v.s2);
        glint_val_row_note(t, phase,
                           fmin(fabs(got_p - (double)want), fabs(got_m - (double)want)),
                           "theta %.6Lf deg: traced %.17g or %.17g, closed form %.17Lg",
                           th * 180.0L / POL_PI, got_p, got_m, want);
        if (csv) fprintf(csv, "rhomb_phase,%.17Lg,%.17g,%.17g,%.17Lg\n", th, got_p, got_m, want);
    }
}

int glint_val_check_polarization(const struct glint_optics_impl *impl, struct glint_val_table *t,
                                 const struct glint_val_opts *o)
{
    (void)impl;
    if (o->csv) fprintf(o->csv, "check,a,b,c,d,e,f\n");
    check_brewster(t, o->csv);
    check_brewster_image(t);
    check_single(t, o->csv);
    check_two_reflections(t, o->csv);
    check_pile_direct(t, o->csv);
    check_pile_sum(t, o->csv);
    check_rhomb(t, o->csv);
    return glint_val_table_failures(t);
}
