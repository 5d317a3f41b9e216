/* glint validation, experiment 4: the optical fibre, measured through the tracer.
 *
 * A core cylinder (index n_core, radius r) inside a cladding cylinder (n_clad
 * < n_core), along x, entered from a medium of index n0 (air, or a water box
 * around the fibre): scenes/glass-fibre.yaml's shape. The core's end faces are
 * set FIBRE_GAP inside the cladding's (end faces in one plane would be one
 * surface shared by two media, which glint refuses), so a ray crosses a thin
 * layer of cladding at each end; parallel faces do not change its angle.
 *
 * A meridional ray (in a plane through the axis) entering at angle theta_0 to
 * the axis travels in the core at theta_a, n0 sin theta_0 = n_core sin theta_a,
 * and meets the core's wall at 90 deg - theta_a. It is guided by total
 * internal reflection iff n_core cos theta_a > n_clad, that is iff
 *   n0 sin theta_0 < NA = sqrt(n_core^2 - n_clad^2)
 * (the acceptance angle asin(NA / n0); every angle when NA >= n0); otherwise
 * the first wall it meets lets it out. Checked through the traced ray tree:
 *   guided or leaking   against the prediction, over theta_0 = 1..89 deg;
 *   reflections         a guided ray entering on the axis crosses the core's
 *                       length L_c at slope tan theta_a, meeting a wall each
 *                       time the unfolded line y = y_1 + x tan theta_a passes
 *                       an odd multiple of r: N = floor((y_1 + L_c tan
 *                       theta_a + r) / 2r), about L tan(theta_a) / D; the
 *                       traced count of total reflections must equal it;
 *   exit                a guided ray leaves at its entry angle (mirrored when
 *                       N is odd), with weight T01^2 T12^2 (the four end-face
 *                       crossings; total reflection loses nothing).
 * Skew rays (entering off the axis, out of any plane through it) meet the wall
 * at a larger angle than a meridional ray of the same theta_a, so some are
 * guided beyond the acceptance angle: counted and shown, not tested.
 * Depth and threshold: guided rays are traced to depth FIBRE_GUIDED_DEPTH with
 * threshold FIBRE_THRESHOLD (the Fresnel echoes between the end faces are a
 * chain of small weights); leaking rays only to FIBRE_LEAK_DEPTH, which reaches
 * the first wall: their trees double at every later wall. */
#include <float.h>
#include <math.h>
#include <stdio.h>

#include "checker.h"
#include "probe.h"
#include "ref_mpfr.h"

/* The fibre: cladding x in [-FIBRE_HALF, FIBRE_HALF], radius FIBRE_CLAD_R; the
 * core radius FIBRE_CORE_R, its ends FIBRE_GAP inside. */
#define FIBRE_HALF 10.0
#define FIBRE_CLAD_R 0.3
#define FIBRE_CORE_R 0.2
#define FIBRE_GAP 0.01
#define FIBRE_GUIDED_DEPTH 48 /* >= N + 6 for the steepest guided ray (N = 33) */
#define FIBRE_LEAK_DEPTH 4    /* entry, core entry, first wall, its children */
#define FIBRE_THRESHOLD 1e-3

/* Rays whose guidance is decided within this much of the acceptance angle (in
 * n0 sin theta_0 - NA), or whose last wall hit falls within this much of the
 * core's end (in the unfolded count), are not judged: there the trace's
 * rounding may fairly decide either way. */
#define FIBRE_MARGIN 1e-9

/* The exit direction of a guided ray is its entry direction, mirrored, up to
 * the rounding of N + 4 direction changes, a few ulps each (measured: 0.06 of
 * this). The wall reflections are exact for an axis along x (the wall's
 * normal has no axial part); before the cylinder's axis was divided by its
 * length instead of scaled by the reciprocal, a 1-ulp axial part in the normal
 * turned the ray by ~2e-14 per bounce and the exit by 9e-11 after 33. */
#define FIBRE_EXIT_ULPS_PER_BOUNCE 4.0
/* Weights are products of four Fresnel factors (the slab's bar). */
#define FIBRE_W_REL_TOL 1e-12

struct fibre_case {
    double n_core, n_clad, n0;
};
static const struct fibre_case fibre_cases[] = {
    {1.50, 1.46, 1.0}, {1.62, 1.40, 1.0}, {1.50, 1.46, 1.33}, {1.80, 1.20, 1.0}};

static struct glint_scene *fibre_scene(const struct fibre_case *fc)
{
    char text[1536], water[256] = "";
    if (fc->n0 != 1.0)
        snprintf(water, sizeof water,
                 "  - {box: {min: [-20, -5, -5], max: [20, 5, 5]}, material: outside}\n");
    snprintf(text, sizeof text,
             "render: {max_depth: %d, threshold: %.17g}\n"
             "camera: {position: [0, 2, -60], look_at: [0, 0, 0], up: [0, 1, 0], fov_deg: 30}\n"
             "background: [0, 0, 0]\nlights: []\n"
             "materials:\n"
             "  clad: {refract: 1, ior: %.17g, fresnel: exact}\n"
             "  core: {refract: 1, ior: %.17g, fresnel: exact}\n"
             "  outside: {refract: 1, ior: %.17g, fresnel: exact}\n"
             "objects:\n%s"
             "  - {cylinder: {base: [%.17g, 0, 0], apex: [%.17g, 0, 0], radius: %.17g}, material: clad}\n"
             "  - {cylinder: {base: [%.17g, 0, 0], apex: [%.17g, 0, 0], radius: %.17g}, material: core}\n",
             FIBRE_GUIDED_DEPTH, FIBRE_THRESHOLD, fc->n_clad, fc->n_core, fc->n0, water,
             -FIBRE_HALF, FIBRE_HALF, FIBRE_CLAD_R, -FIBRE_HALF + FIBRE_GAP, FIBRE_HALF - FIBRE_GAP,
             FIBRE_CORE_R);
    return glint_val_scene(text, "fibre");
}

/* The meridional ray entering the cladding's end face on the axis at angle
 * theta_0 to it, in the xy plane. */
static void fibre_ray(double theta0, glint_vec3 *o, glint_vec3 *d)
{
    *d = glint_vec3_make(cos(theta0), sin(theta0), 0.0);
    *o = glint_vec3_madd(glint_vec3_make(-FIBRE_HALF, 0.0, 0.0), *d, -1.0);
}

/* What the trace did in the core: total reflections in a row after the core
 * entry, and how the chain ended. */
struct fibre_path {
    int tir;                             /* total reflections in the core */
    bool leaked;                         /* a wall let the ray out (refracted) */
    const struct glint_raytree_node *out; /* the ray leaving the far end face */
};

static bool fibre_trace(const struct glint_scene *s, int depth, glint_vec3 o, glint_vec3 d,
                        struct glint_raytree *tree, struct fibre_path *p)
{
    static const enum glint_ray_kind in[2] = {GLINT_RAY_REFRACTED, GLINT_RAY_REFRACTED};
    struct glint_render_settings st = s->settings;
    const struct glint_raytree_node *at, *next, *end;
    struct glint_error e;
    st.max_depth = depth;
    p->tir = 0, p->leaked = false, p->out = NULL;
    if (glint_raytree_trace_ray(s, &st, o, d, tree, &e) != GLINT_OK || tree->truncated)
        return false;
    at = glint_experiment_follow(tree, in, 2); /* the ray in the core */
    if (!at || !at->hit) return false;
    while ((next = glint_experiment_child(tree, at->id, GLINT_RAY_TIR)) != NULL) {
        p->tir++;
        at = next;
    }
    next = glint_experiment_child(tree, at->id, GLINT_RAY_REFRACTED);
    if (!next) return false;
    /* through a wall (into the cladding, far from the end) or the core's end face */
    p->leaked = fabs(at->point.x) < FIBRE_HALF - 2.0 * FIBRE_GAP;
    end = p->leaked ? NULL : glint_experiment_child(tree, next->id, GLINT_RAY_REFRACTED);
    p->out = end; /* it escapes, or meets the water box around the fibre */
    return true;
}

/* The count of wall hits from the geometry, and how close the last one lies
 * to the core's end (in units of the count). */
static int fibre_count(const struct fibre_case *fc, double theta0, double *frac)
{
    double sa = fc->n0 * sin(theta0) / fc->n_core, ta = sa / sqrt(1.0 - sa * sa);
    double s_clad = fc->n0 * sin(theta0) / fc->n_clad, t_clad = s_clad / sqrt(1.0 - s_clad * s_clad);
    double y1 = FIBRE_GAP * t_clad, lc = 2.0 * (FIBRE_HALF - FIBRE_GAP);
    double u = (y1 + lc * ta + FIBRE_CORE_R) / (2.0 * FIBRE_CORE_R);
    *frac = u - floor(u);
    return (int)floor(u);
}

/* T01^2 T12^2: in and out through the end face and the cladding layer. */
static double fibre_weight(const struct fibre_case *fc, double theta0)
{
    struct glint_ref_fresnel a, b;
    double s_clad = fc->n0 * sin(theta0) / fc->n_clad;
    glint_ref_fresnel(fc->n0, fc->n_clad, cos(theta0), &a);
    glint_ref_fresnel(fc->n_clad, fc->n_core, sqrt(1.0 - s_clad * s_clad), &b);
    return a.t.hi * a.t.hi * b.t.hi * b.t.hi;
}

struct fibre_rows {
    int guided, count, exit, weight, traced, skew;
};

static void fibre_meridional(struct glint_val_table *t, const struct fibre_rows *r, FILE *csv,
                             const struct glint_scene *s, const struct fibre_case *fc,
                             struct glint_raytree *tree)
{
    double na = sqrt(fc->n_core * fc->n_core - fc->n_clad * fc->n_clad);
    int deg;
    for (deg = 1; deg <= 89; deg++) {
        double th = deg * (GLINT_PI / 180.0), x = fc->n0 * sin(th) - na, frac, w;
        bool guided = x < 0.0;
        struct fibre_path p;
        glint_vec3 o, d, want;
        int n = fibre_count(fc, th, &frac);
        fibre_ray(th, &o, &d);
        if (fabs(x) <= FIBRE_MARGIN) continue;
        if (!fibre_trace(s, guided ? FIBRE_GUIDED_DEPTH : FIBRE_LEAK_DEPTH, o, d, tree, &p)) {
            glint_val_row_note(t, r->traced, 1, "n0=%g NA=%g theta_0=%d deg", fc->n0, na, deg);
            continue;
        }
        glint_val_row_note(t, r->traced, 0, "n0=%g NA=%g theta_0=%d deg", fc->n0, na, deg);
        glint_val_row_note(t, r->guided, p.leaked == guided ? 1 : 0,
                           "n0=%g NA=%g theta_0=%d deg: %s", fc->n0, na, deg,
                           guided ? "should be guided" : "should leak");
        if (csv)
            fprintf(csv, "meridional,%.17g,%.17g,%.17g,%d,%d,%d,%d\n", fc->n_core, fc->n_clad,
                    fc->n0, deg, guided ? 1 : 0, guided ? n : -1, p.leaked ? -1 : p.tir);
        if (!guided || p.leaked) continue;
        if (frac > FIBRE_MARGIN && frac < 1.0 - FIBRE_MARGIN)
            glint_val_row_note(t, r->count, p.tir != n ? 1 : 0, "n0=%g NA=%g theta_0=%d: %d vs %d",
                               fc->n0, na, deg, p.tir, n);
        if (!p.out) {
            glint_val_row_note(t, r->traced, 1, "n0=%g theta_0=%d deg: no exit ray", fc->n0, deg);
            continue;
        }
        want = glint_vec3_make(d.x, (p.tir % 2 ? -1.0 : 1.0) * d.y, d.z);
        glint_val_row_note(t, r->exit,
                           glint_vec3_length(glint_vec3_sub(p.out->dir, want)) /
                               (DBL_EPSILON * FIBRE_EXIT_ULPS_PER_BOUNCE * (p.tir + 4)),
                           "n0=%g NA=%g theta_0=%d deg", fc->n0, na, deg);
        w = fibre_weight(fc, th);
        glint_val_row_note(t, r->weight, fabs(p.out->weight - w) / w, "n0=%g NA=%g theta_0=%d deg",
                           fc->n0, na, deg);
    }
}

/* Skew rays: entering FIBRE_SKEW_OFFSET r off the axis (at y > 0), travelling
 * in the plane y = const (which misses the axis), at angles beyond
 * acceptance: the number the trace guides to the far end. */
#define FIBRE_SKEW_OFFSET 0.6
static void fibre_skew(struct glint_val_table *t, const struct fibre_rows *r, FILE *csv,
                       const struct glint_scene *s, const struct fibre_case *fc,
                       struct glint_raytree *tree)
{
    double na = sqrt(fc->n_core * fc->n_core - fc->n_clad * fc->n_clad);
    int deg;
    if (na >= fc->n0) return; /* every angle is accepted: nothing lies beyond */
    for (deg = (int)ceil(asin(na / fc->n0) * (180.0 / GLINT_PI)); deg <= 89; deg++) {
        double th = deg * (GLINT_PI / 180.0);
        struct fibre_path p;
        glint_vec3 o, d;
        bool guided;
        d = glint_vec3_make(cos(th), 0.0, sin(th));
        o = glint_vec3_madd(glint_vec3_make(-FIBRE_HALF, FIBRE_SKEW_OFFSET * FIBRE_CORE_R, 0.0), d,
                            -1.0);
        guided = fibre_trace(s, FIBRE_GUIDED_DEPTH, o, d, tree, &p) && !p.leaked && p.out;
        glint_val_row_note(t, r->skew, guided ? 1 : 0, "n0=%g NA=%g theta_0=%d deg", fc->n0, na,
                           deg);
        if (csv)
            fprintf(csv, "skew,%.17g,%.17g,%.17g,%d,0,-1,%d\n", fc->n_core, fc->n_clad, fc->n0, deg,
                    guided ? p.tir : -1);
    }
}

int glint_val_check_fibre(const struct glint_optics_impl *impl, struct glint_val_table *t,
                          const struct glint_val_opts *o)
{
    struct glint_raytree tree = glint_val_tree();
    struct fibre_rows r;
    size_t k;
    (void)impl; /* an experiment traces through the renderer, not one function */
    r.guided = glint_val_row_add(t, "meridional: guided iff n0 sin theta_0 < NA", "mismatches",
                                 GLINT_VAL_AT_MOST, 0, 0);
    r.count = glint_val_row_add(t, "total reflections = floor((y1 + Lc tan + r) / 2r)",
                                "mismatches", GLINT_VAL_AT_MOST, 0, 0);
    r.exit = glint_val_row_add(t, "guided exit at the entry angle (per bounce)", "ulps",
                               GLINT_VAL_AT_MOST, 1.0, 0);
    r.weight = glint_val_row_add(t, "guided exit weight T01^2 T12^2 (relative)", "rel",
                                 GLINT_VAL_AT_MOST, FIBRE_W_REL_TOL, 0);
    r.traced = glint_val_row_add(t, "rays the probe could not follow", "count",
                                 GLINT_VAL_AT_MOST, 0, 0);
    r.skew = glint_val_row_add(t, "skew rays beyond acceptance that are guided (shown)", "count",
                               GLINT_VAL_INFO, 0, 0);
    if (o->csv)
        fprintf(o->csv, "ray,n_core,n_clad,n0,theta_0_deg,predicted_guided,predicted_reflections,"
                        "traced_reflections\n");
    for (k = 0; k < sizeof fibre_cases / sizeof fibre_cases[0]; k++) {
        struct glint_scene *s = fibre_scene(&fibre_cases[k]);
        if (!s) {
            glint_val_row_note(t, r.traced, 1, "n_core=%g: the scene did not load",
                               fibre_cases[k].n_core);
            continue;
        }
        fibre_meridional(t, &r, o->csv, s, &fibre_cases[k], &tree);
        fibre_skew(t, &r, o->csv, s, &fibre_cases[k], &tree);
        glint_scene_destroy(s);
    }
    return glint_val_table_failures(t);
}
