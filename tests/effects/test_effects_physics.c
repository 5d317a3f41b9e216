/* The course notes' Fresnel and Beer experiments, checked physically from the
 * scene files themselves (the .yaml files in scenes/, loaded with glint_scene_load):
 *  - Snell's window: its angular radius measured in the rendered image equals the
 *    critical angle of water, asin(1 / 1.333) = 48.6 deg, within one pixel;
 *  - absorbing hollow sphere: the central ray's colour is the background times
 *    exp(-c x) through liquid and glass times the normal-incidence Fresnel
 *    transmittances of the four interfaces (plus the two reflected paths that
 *    reach the background);
 *  - Fresnel vs constant R0: equal at normal incidence, and towards the rim the
 *    Fresnel sphere reflects more by exactly R(theta) - R0;
 *  - Schlick variants: each sphere uses its own curve with the indices of the
 *    medium stack, entering and leaving;
 *  - Beer: a ray through an index-matched absorbing ball at impact parameter b is
 *    attenuated by exp(-c 2 sqrt(R^2 - b^2)) per channel.
 * Measured numbers are printed (one "measured:" line each) for the report. */
#include <setjmp.h>
#include <stdarg.h>
#include <stddef.h>
#include <stdint.h>
#include <cmocka.h>
#include <float.h>
#include <math.h>

#include "../common/glint_test.h"
#include "fx_util.h"
#include "geom/offset.h"
#include "optics/fresnel.h"
#include "optics/snell.h"
#include "render/camera.h"

#define RAD2DEG (180.0 / GLINT_PI)

/* Traced colours are products and sums of ~20 double operations on exact inputs
 * (each rounding 1.1e-16), and every segment inside a medium is shorter than the
 * geometric chord by the scaled offset of its start point (256 ulps of a ~3-unit
 * coordinate, 2e-13), which changes exp(-c x) by c * 2e-13 <= 4e-13 relative for
 * the absorptions used here: 1e-12 relative covers both with margin, and is far
 * below any modelling error (a missing Fresnel factor is 4e-2, a wrong chord 1e-2). */
#define COLOR_REL_TOL 1e-12

/* Fresnel factors in the ray tree are checked against the same optics functions at
 * the geometric cosine. The tracer's cosine differs from it: a refracted ray starts
 * off the surface by the scaled offset delta (256 ulps of the hit's coordinates),
 * which shifts the internal chord sideways by up to delta and so changes the cosine
 * at the next hit by up to (delta / R) tan(theta), plus a few ulps from the
 * reprojected hit point. fresnel_tol turns twice that bound into a bound on R
 * through the curve's slope (a central difference; the angles tested stay over a
 * degree away from the critical angle, where the slope is smooth). */
#define FRESNEL_COS_ULPS 16.0

/* R of a Fresnel mode (an int, for fresnel_tol's function pointer). */
static double curve(int mode, double n_i, double n_t, double c)
{
    struct glint_fresnel f;
    switch ((enum glint_fresnel_mode)mode) {
    case GLINT_FRESNEL_SCHLICK: return glint_fresnel_schlick(n_i, n_t, c);
    case GLINT_FRESNEL_SCHLICK2: return glint_fresnel_schlick2(n_i, n_t, c);
    case GLINT_FRESNEL_CONSTANT: return glint_fresnel_r0(n_i, n_t);
    default: glint_fresnel_exact(n_i, n_t, c, &f); return f.r;
    }
}


static double fresnel_tol(double (*curve_fn)(int, double, double, double), int mode,
                          double n_i, double n_t, double c, const struct glint_object *ob)
{
    double m = glint_vec3_max_abs(ob->shape.sphere.center) + ob->shape.sphere.radius;
    double delta = GLINT_OFFSET_SCALED_ULPS * DBL_EPSILON * m;
    double sin_c = sqrt(fmax(0.0, 1.0 - c * c));
    double cos_err = delta / ob->shape.sphere.radius * (sin_c / c) + FRESNEL_COS_ULPS * DBL_EPSILON;
    double h = 1e-6;
    double slope = fabs(curve_fn(mode, n_i, n_t, fmin(1.0, c + h)) -
                        curve_fn(mode, n_i, n_t, c - h)) / (fmin(1.0, c + h) - (c - h));
    return 2.0 * slope * cos_err + FRESNEL_COS_ULPS * DBL_EPSILON;
}

/* Pixels are stored as 32-bit floats: a rounded value is within 2^-24 relative of
 * the double colour, so two pixels of equal doubles agree to FLT_EPSILON relative. */
#define PIXEL_REL_TOL ((double)FLT_EPSILON)

static struct glint_raytree_node tree_nodes[FX_TREE_CAPACITY];

static double rel_err(double got, double want)
{
    return want == 0.0 ? fabs(got) : fabs(got - want) / fabs(want);
}

static void assert_color_rel(glint_vec3 got, glint_vec3 want, double tol, const char *what)
{
    double e = fmax(rel_err(got.x, want.x), fmax(rel_err(got.y, want.y), rel_err(got.z, want.z)));
    if (!(e <= tol))
        fail_msg("%s: got (%.17g, %.17g, %.17g), expected (%.17g, %.17g, %.17g): relative "
                 "error %.3g > %.3g",
                 what, got.x, got.y, got.z, want.x, want.y, want.z, e, tol);
}

static glint_vec3 pixel(const struct glint_image *img, int i, int j)
{
    const float *p = &img->rgb[((size_t)j * (size_t)img->width + (size_t)i) * 3u];
    return glint_vec3_make((double)p[0], (double)p[1], (double)p[2]);
}

static int is_background(const struct glint_image *img, int i, int j, glint_vec3 bg)
{
    const float *p = &img->rgb[((size_t)j * (size_t)img->width + (size_t)i) * 3u];
    return p[0] == (float)bg.x && p[1] == (float)bg.y && p[2] == (float)bg.z;
}

static glint_vec3 v3(double x, double y, double z) { return glint_vec3_make(x, y, z); }

/* The child of node parent reached by a ray of the given kind, or NULL. */
static const struct glint_raytree_node *child(const struct glint_raytree *tree, int parent,
                                              enum glint_ray_kind kind)
{
    int k;
    for (k = 0; k < tree->count; k++)
        if (tree->nodes[k].parent == parent && tree->nodes[k].kind == kind) return &tree->nodes[k];
    return NULL;
}

/* ---- Snell's window ----------------------------------------------------------- */

/* Walks from the image centre (ci, cj) in steps (di, dj) while the pixels show the
 * sky (the background, exactly: inside the window the water passes it unchanged),
 * and returns the angles from the view axis of the last window pixel and of the
 * first pixel past it. */
static void window_edge(const struct glint_image *img, const struct glint_camera_basis *cam,
                        glint_vec3 bg, int ci, int cj, int di, int dj, double *inside,
                        double *outside)
{
    int i = ci, j = cj, k;
    assert_true(is_background(img, i, j, bg));
    while (is_background(img, i + di, j + dj, bg)) {
        i += di;
        j += dj;
        assert_true(i + di >= 0 && i + di < img->width && j + dj >= 0 && j + dj < img->height);
    }
    *inside = acos(glint_vec3_dot(glint_camera_ray(cam, i, j, 0.5, 0.5), cam->dir));
    *outside = acos(glint_vec3_dot(glint_camera_ray(cam, i + di, j + dj, 0.5, 0.5), cam->dir));
    /* past the edge the mirror shows the pool: no sky pixel comes back for 20 pixels */
    for (k = 1; k <= 20; k++)
        assert_false(is_background(img, i + k * di, j + k * dj, bg));
}

static void test_snells_window_radius(void **state)
{
    struct glint_scene *s = fx_load("snells-window.yaml");
    struct glint_render_options opt;
    struct glint_image img;
    struct glint_camera_basis cam;
    struct glint_error err;
    double theta_c, n_water = 0.0;
    const char *names[4] = {"right", "left", "down", "up"};
    int dirs[4][2] = {{1, 0}, {-1, 0}, {0, 1}, {0, -1}};
    int k, w, h;
    (void)state;
    assert_non_null(s);
    for (k = 0; k < s->object_count; k++)
        if (s->materials[s->objects[k].material].refract > 0.0)
            n_water = s->materials[s->objects[k].material].ior;
    glint_assert_near(n_water, 1.333, 0.0);
    theta_c = asin(s->ambient_ior / n_water);
    glint_render_options_init(&opt, s);
    glint_error_clear(&err);
    assert_int_equal(glint_render(s, &opt, &img, NULL, &err), GLINT_OK);
    w = img.width;
    h = img.height;
    assert_int_equal(glint_camera_setup(&s->camera, w, h, &cam, &err), GLINT_OK);
    /* the camera looks along the surface normal, so angle from the view axis is the
     * angle of incidence on the surface (from below) */
    glint_assert_near(glint_vec3_dot(cam.dir, s->objects[0].shape.plane.normal), 1.0, 1e-15);
    for (k = 0; k < 4; k++) {
        double in, out, mid, pix;
        window_edge(&img, &cam, s->background, w / 2, h / 2, dirs[k][0], dirs[k][1], &in, &out);
        mid = 0.5 * (in + out);
        pix = out - in;
        printf("measured: snell window %-5s radius %.4f deg (edge between %.4f and %.4f), "
               "critical angle %.4f deg, residual %+.4f deg, one pixel %.4f deg\n",
               names[k], mid * RAD2DEG, in * RAD2DEG, out * RAD2DEG, theta_c * RAD2DEG,
               (mid - theta_c) * RAD2DEG, pix * RAD2DEG);
        /* the critical angle lies between the two pixel centres either side of the
         * edge, so the measured radius is within one pixel's angle of it */
        assert_true(in < theta_c && theta_c <= out);
        assert_true(fabs(mid - theta_c) <= pix);
    }
    glint_image_destroy(&img);
    glint_scene_destroy(s);
}

/* ---- absorbing hollow sphere -------------------------------------------------- */

/* The shell's central ray at normal incidence, on a horizontal line that misses the
 * floor, with nothing behind the camera. Depth 4 and threshold 0 (instead of the
 * file's 8 and 0.004): 4 is the shortest depth that lets the straight path out
 * (four interfaces), every other path that returns to the background has at most
 * one reflection, and any path with two or more reflections forward needs six hits
 * and is cut (a glass hit at the limit returns its zero local share); the threshold
 * would otherwise drop the glass/liquid reflection (weight 0.0033). */
static void test_absorbing_hollow_central_ray(void **state)
{
    struct glint_scene *s = fx_load("absorbing-hollow.yaml");
    const struct glint_object *shell = NULL;
    const struct glint_material *glass, *liquid;
    struct glint_render_settings st;
    struct glint_tracer tr;
    struct glint_raytree tree;
    struct glint_fresnel f_ag, f_gl, f_lg, f_ga;
    glint_vec3 c, want, straight, bg, o, d, sg, sl;
    double th, r_in, main_term[3];
    int k, found = 0;
    (void)state;
    assert_non_null(s);
    for (k = 0; k < s->object_count; k++)
        if (s->objects[k].shape.kind == GLINT_SHAPE_HOLLOW_SPHERE) shell = &s->objects[k];
    assert_non_null(shell);
    assert_true(shell->fill_material >= 0);
    glass = &s->materials[shell->material];
    liquid = &s->materials[shell->fill_material];
    th = shell->shape.shell.thickness;
    r_in = shell->shape.shell.radius - shell->shape.shell.thickness;
    sg = glass->absorption;
    sl = liquid->absorption;
    bg = s->background;
    assert_true(glass->fresnel == GLINT_FRESNEL_EXACT && glass->refract == 1.0 &&
                glass->reflect == 0.0);

    st = s->settings;
    st.max_depth = 4;
    st.threshold = 0.0;
    assert_true(fx_tracer(s, &st, &tr));
    o = s->camera.position;
    d = glint_vec3_normalize(glint_vec3_sub(shell->shape.shell.center, o));
    assert_true(d.x == 0.0 && d.y == 0.0 && d.z == 1.0); /* exactly along the axis */
    c = fx_trace(&tr, o, d, &tree, tree_nodes, NULL);

    /* closed form at normal incidence: R and T of each interface, Beer per segment */
    glint_fresnel_exact(s->ambient_ior, glass->ior, 1.0, &f_ag);
    glint_fresnel_exact(glass->ior, liquid->ior, 1.0, &f_gl);
    glint_fresnel_exact(liquid->ior, glass->ior, 1.0, &f_lg);
    glint_fresnel_exact(glass->ior, s->ambient_ior, 1.0, &f_ga);
    {
        double sig_g[3] = {sg.x, sg.y, sg.z}, sig_l[3] = {sl.x, sl.y, sl.z};
        double b[3] = {bg.x, bg.y, bg.z}, out[3], str[3];
        for (k = 0; k < 3; k++) {
            double eg = exp(-sig_g[k] * th);
            double el = exp(-sig_l[k] * 2.0 * r_in);
            /* straight through: T T T T exp(-c_l 2 r_in) exp(-c_g 2 th) */
            main_term[k] = f_ag.t * eg * f_gl.t * el * f_lg.t * eg * f_ga.t * b[k];
            /* what the liquid ray returns: its Beer, then glass and the last exit */
            str[k] = el * f_lg.t * eg * f_ga.t * b[k];
            /* plus the front reflection, and the glass/liquid reflection that leaves
             * back through the front (both see the background behind the camera) */
            out[k] = f_ag.r * b[k] + f_ag.t * eg * f_gl.r * eg * f_ga.t * b[k] + main_term[k];
        }
        want = v3(out[0], out[1], out[2]);
        straight = v3(str[0], str[1], str[2]);
    }
    assert_color_rel(c, want, COLOR_REL_TOL, "central ray of the filled shell");
    printf("measured: absorbing hollow central ray (%.17g, %.17g, %.17g), closed form "
           "(%.17g, %.17g, %.17g), straight-through term (%.17g, %.17g, %.17g), "
           "exp(-c x) through the liquid (%.17g, %.17g, %.17g)\n",
           c.x, c.y, c.z, want.x, want.y, want.z, main_term[0], main_term[1], main_term[2],
           exp(-sl.x * 2 * r_in), exp(-sl.y * 2 * r_in), exp(-sl.z * 2 * r_in));

    /* the ray tree: the four interfaces with the medium stack's indices (the glass
     * wall next to the liquid uses n_glass / n_liquid, not n_glass / 1), and the
     * liquid segment's colour alone */
    {
        double zs[4] = {-shell->shape.shell.radius, -r_in, r_in, shell->shape.shell.radius};
        double ns[4][2] = {{s->ambient_ior, glass->ior}, {glass->ior, liquid->ior},
                           {liquid->ior, glass->ior}, {glass->ior, s->ambient_ior}};
        int n = 0;
        for (k = 0; k < tree.count; k++) {
            const struct glint_raytree_node *nd = &tree_nodes[k];
            if (!nd->hit || nd->kind != (n == 0 ? GLINT_RAY_PRIMARY : GLINT_RAY_REFRACTED))
                continue;
            if (n < 4 && nd->depth == n) {
                glint_assert_near(nd->point.z - shell->shape.shell.center.z, zs[n], 1e-14);
                glint_assert_near(nd->n_i, ns[n][0], 0.0);
                glint_assert_near(nd->n_t, ns[n][1], 0.0);
                glint_assert_near(nd->cos_theta_i, 1.0, 1e-15);
                if (n == 2) {
                    assert_color_rel(nd->color, straight, COLOR_REL_TOL,
                                     "liquid segment of the central ray");
                    found = 1;
                }
                n++;
            }
        }
        assert_int_equal(n, 4);
        assert_true(found);
    }
    glint_tracer_destroy(&tr);
    glint_scene_destroy(s);
}

/* ---- Fresnel vs constant R0 ---------------------------------------------------- */

static void find_spheres(const struct glint_scene *s, enum glint_fresnel_mode mode, int *k_out)
{
    int k;
    *k_out = -1;
    for (k = 0; k < s->object_count; k++)
        if (s->objects[k].shape.kind == GLINT_SHAPE_SPHERE &&
            s->materials[s->objects[k].material].fresnel == mode)
            *k_out = k;
    assert_true(*k_out >= 0);
}

static void test_fresnel_vs_r0(void **state)
{
    struct glint_scene *s = fx_load("fresnel-vs-r0.yaml");
    struct glint_tracer tr;
    struct glint_raytree tree;
    const struct glint_object *fr, *cst;
    const double bs[] = {0.0, 0.5, 0.8, 0.9, 0.95, 0.99};
    double n, r0, prev = -1.0;
    int kf, kc, k;
    glint_vec3 cf, cc;
    (void)state;
    assert_non_null(s);
    find_spheres(s, GLINT_FRESNEL_EXACT, &kf);
    find_spheres(s, GLINT_FRESNEL_CONSTANT, &kc);
    fr = &s->objects[kf];
    cst = &s->objects[kc];
    n = s->materials[fr->material].ior;
    glint_assert_near(s->materials[cst->material].ior, n, 0.0);
    glint_assert_near(fr->shape.sphere.radius, cst->shape.sphere.radius, 0.0);
    r0 = glint_fresnel_r0(s->ambient_ior, n);
    assert_true(fx_tracer(s, &s->settings, &tr));

    /* normal incidence: the camera ray through each centre; same colour */
    cf = fx_trace(&tr, s->camera.position,
                  glint_vec3_normalize(glint_vec3_sub(fr->shape.sphere.center, s->camera.position)), &tree,
                  tree_nodes, NULL);
    glint_assert_near(tree_nodes[0].fresnel_r, r0,
                      fresnel_tol(curve, GLINT_FRESNEL_EXACT, s->ambient_ior, n, 1.0, fr));
    cc = fx_trace(&tr, s->camera.position,
                  glint_vec3_normalize(glint_vec3_sub(cst->shape.sphere.center, s->camera.position)), &tree,
                  tree_nodes, NULL);
    glint_assert_near(tree_nodes[0].fresnel_r, r0, 0.0);
    assert_color_rel(cf, cc, COLOR_REL_TOL, "normal incidence, Fresnel vs constant R0");
    printf("measured: fresnel-vs-r0 normal incidence: exact (%.17g, %.17g, %.17g), constant "
           "(%.17g, %.17g, %.17g)\n", cf.x, cf.y, cf.z, cc.x, cc.y, cc.z);

    /* the same in the rendered image: the pixel nearest the Fresnel sphere's centre,
     * rendered once as it is and once with the two spheres' materials swapped, so
     * the same ray meets the same geometry with either curve (the lens-like sphere
     * sends near-axis rays to the distant floor, so only the weights may differ) */
    {
        struct glint_render_options opt;
        struct glint_image img_f, img_c;
        struct glint_camera_basis cam;
        struct glint_error err;
        glint_vec3 pc = glint_vec3_normalize(glint_vec3_sub(fr->shape.sphere.center, s->camera.position));
        glint_vec3 pa, pb, dir;
        int i, j, best_i = 0, best_j = 0, mf = fr->material;
        double best = -1.0, off, b, th_i, th_t, dr, tol;
        struct glint_fresnel fi, ft;
        glint_render_options_init(&opt, s);
        glint_error_clear(&err);
        assert_int_equal(glint_render(s, &opt, &img_f, NULL, &err), GLINT_OK);
        s->objects[kf].material = cst->material;
        s->objects[kc].material = mf;
        assert_int_equal(glint_render(s, &opt, &img_c, NULL, &err), GLINT_OK);
        s->objects[kc].material = s->objects[kf].material;
        s->objects[kf].material = mf;
        assert_int_equal(glint_camera_setup(&s->camera, img_f.width, img_f.height, &cam, &err),
                         GLINT_OK);
        for (j = 0; j < img_f.height; j++)
            for (i = 0; i < img_f.width; i++) {
                double dd = glint_vec3_dot(glint_camera_ray(&cam, i, j, 0.5, 0.5), pc);
                if (dd > best) {
                    best = dd;
                    best_i = i;
                    best_j = j;
                }
            }
        /* incidence of that pixel's ray: impact parameter b of the ray line, theta_i
         * outside, theta_t at every hit inside (a sphere's chords keep their angle) */
        dir = glint_camera_ray(&cam, best_i, best_j, 0.5, 0.5);
        {
            glint_vec3 oc = glint_vec3_sub(fr->shape.sphere.center, s->camera.position);
            glint_vec3 perp = glint_vec3_sub(oc, glint_vec3_scale(dir, glint_vec3_dot(oc, dir)));
            b = glint_vec3_length(perp);
        }
        off = acos(fmin(best, 1.0));
        th_i = asin(b / fr->shape.sphere.radius);
        th_t = asin(b / (fr->shape.sphere.radius * n));
        glint_fresnel_exact(s->ambient_ior, n, cos(th_i), &fi);
        glint_fresnel_exact(n, s->ambient_ior, cos(th_t), &ft);
        dr = fmax(fabs(fi.r - r0), fabs(ft.r - r0));
        pa = pixel(&img_f, best_i, best_j);
        pb = pixel(&img_c, best_i, best_j);
        /* every path weight is a product of at most max_depth + 1 factors R or 1 - R;
         * each factor moves by at most dr, relatively dr / R0 (R0 < 1 - R0), so the
         * pixel moves by at most (max_depth + 1) dr / R0 of its value, plus the float
         * rounding of both pixels */
        tol = ((double)(s->settings.max_depth + 1) * dr / r0 + 2.0 * PIXEL_REL_TOL) *
              fmax(pa.x, fmax(pa.y, pa.z));
        printf("measured: fresnel-vs-r0 pixel (%d,%d), %.4f deg off the centre ray, theta_i "
               "%.4f deg: exact (%.9g, %.9g, %.9g), constant (%.9g, %.9g, %.9g), |R - R0| <= "
               "%.3g, tolerance %.3g\n",
               best_i, best_j, off * RAD2DEG, th_i * RAD2DEG, pa.x, pa.y, pa.z, pb.x, pb.y,
               pb.z, dr, tol);
        glint_assert_near(pa.x, pb.x, tol);
        glint_assert_near(pa.y, pb.y, tol);
        glint_assert_near(pa.z, pb.z, tol);
        glint_image_destroy(&img_f);
        glint_image_destroy(&img_c);
    }

    /* towards the rim: rays parallel to the axis at impact b (towards the outside of
     * the pair), cos_i = sqrt(1 - (b/R)^2); the Fresnel sphere's reflected share is
     * cR' = R(theta) (cR = 0, cT = 1), the constant one's R0 */
    for (k = 0; k < (int)(sizeof bs / sizeof bs[0]); k++) {
        double b = bs[k] * fr->shape.sphere.radius, cos_i = sqrt(1.0 - bs[k] * bs[k]);
        struct glint_fresnel want;
        double rf, rc, crf, crc, tol, sign_f = fr->shape.sphere.center.x < 0 ? -1.0 : 1.0;
        glint_fresnel_exact(s->ambient_ior, n, cos_i, &want);
        fx_trace(&tr, v3(fr->shape.sphere.center.x + sign_f * b, fr->shape.sphere.center.y, fr->shape.sphere.center.z - 5.0),
                 v3(0, 0, 1), &tree, tree_nodes, NULL);
        rf = tree_nodes[0].fresnel_r;
        crf = tree_nodes[0].c_reflect;
        fx_trace(&tr, v3(cst->shape.sphere.center.x - sign_f * b, cst->shape.sphere.center.y, cst->shape.sphere.center.z - 5.0),
                 v3(0, 0, 1), &tree, tree_nodes, NULL);
        rc = tree_nodes[0].fresnel_r;
        crc = tree_nodes[0].c_reflect;
        printf("measured: fresnel-vs-r0 b/R %.2f theta_i %.3f deg: R_fresnel %.17g (exact "
               "curve %.17g), R_constant %.17g, extra reflection %.17g\n",
               bs[k], acos(cos_i) * RAD2DEG, rf, want.r, rc, crf - crc);
        tol = fresnel_tol(curve, GLINT_FRESNEL_EXACT, s->ambient_ior, n, cos_i, fr);
        glint_assert_near(rf, want.r, tol);
        glint_assert_near(rc, r0, 0.0);
        glint_assert_near(crf - crc, want.r - r0, tol);
        if (k > 0) assert_true(crf - crc > prev); /* grows towards the rim */
        prev = crf - crc;
    }
    /* at b = 0.99 R (81.9 deg) the Fresnel sphere reflects ten times R0 more */
    assert_true(prev > 5.0 * r0);
    glint_tracer_destroy(&tr);
    glint_scene_destroy(s);
}

/* ---- Schlick variants ---------------------------------------------------------- */

static void test_schlick_variants(void **state)
{
    struct glint_scene *s = fx_load("schlick-variants.yaml");
    struct glint_tracer tr;
    struct glint_raytree tree;
    enum glint_fresnel_mode modes[3] = {GLINT_FRESNEL_EXACT, GLINT_FRESNEL_SCHLICK,
                                        GLINT_FRESNEL_SCHLICK2};
    const char *names[3] = {"exact", "schlick", "schlick2"};
    double exit_r[3], enter_r[3], recip_tol[3];
    const double b_rel = 0.98; /* sin(theta_t) = 0.653, 2.3 deg below the critical angle */
    int m;
    (void)state;
    assert_non_null(s);
    assert_true(fx_tracer(s, &s->settings, &tr));
    for (m = 0; m < 3; m++) {
        int k;
        const struct glint_object *ob;
        const struct glint_raytree_node *inner;
        double n, cos_i, cos_t, tol_in, tol_out;
        find_spheres(s, modes[m], &k);
        ob = &s->objects[k];
        n = s->materials[ob->material].ior;
        cos_i = sqrt(1.0 - b_rel * b_rel);
        cos_t = sqrt(1.0 - (b_rel / n) * (b_rel / n)); /* inside, at both ends of the chord */
        fx_trace(&tr, v3(ob->shape.sphere.center.x + b_rel * ob->shape.sphere.radius, ob->shape.sphere.center.y, ob->shape.sphere.center.z - 5.0),
                 v3(0, 0, 1), &tree, tree_nodes, NULL);
        inner = child(&tree, 0, GLINT_RAY_REFRACTED);
        assert_non_null(inner);
        assert_true(inner->hit);
        /* entering 1 -> n, then leaving n -> 1: the indices come from the stack */
        glint_assert_near(tree_nodes[0].n_i, 1.0, 0.0);
        glint_assert_near(tree_nodes[0].n_t, n, 0.0);
        glint_assert_near(inner->n_i, n, 0.0);
        glint_assert_near(inner->n_t, 1.0, 0.0);
        tol_in = fresnel_tol(curve, (int)modes[m], 1.0, n, cos_i, ob);
        tol_out = fresnel_tol(curve, (int)modes[m], n, 1.0, cos_t, ob);
        recip_tol[m] = tol_in + tol_out;
        glint_assert_near(tree_nodes[0].fresnel_r, curve((int)modes[m], 1.0, n, cos_i), tol_in);
        glint_assert_near(inner->fresnel_r, curve((int)modes[m], n, 1.0, cos_t), tol_out);
        exit_r[m] = inner->fresnel_r;
        enter_r[m] = tree_nodes[0].fresnel_r;
        printf("measured: schlick-variants %-8s b/R %.2f: R entering %.6f, R leaving %.6f\n",
               names[m], b_rel, tree_nodes[0].fresnel_r, exit_r[m]);
    }
    /* reciprocity (Stokes): the exact R leaving at theta_t equals R entering at
     * theta_i; Schlick2 keeps that by using cos_t on the way out; plain Schlick with
     * the inside cos_i stays near R0 and misses most of the reflection there (0.30
     * of 0.34 here; HARD_CASES: up to 0.96 at the critical angle) */
    glint_assert_near(exit_r[0], enter_r[0], recip_tol[0]);
    glint_assert_near(exit_r[2], enter_r[2], recip_tol[2]);
    assert_true(exit_r[0] - exit_r[1] > 0.25);
    glint_tracer_destroy(&tr);
    glint_scene_destroy(s);
}

/* ---- Beer through the renderer ------------------------------------------------- */

static void test_beer_chords(void **state)
{
    struct glint_scene *s = fx_load("beer-depth.yaml");
    struct glint_tracer tr;
    const double bs[] = {0.0, 0.25, 0.5, 0.75, 0.9, 0.99, 0.999};
    int k, j, balls = 0;
    double worst = 0.0;
    (void)state;
    assert_non_null(s);
    assert_true(fx_tracer(s, &s->settings, &tr));
    for (k = 0; k < s->object_count; k++) {
        const struct glint_object *ob = &s->objects[k];
        const struct glint_material *m = &s->materials[ob->material];
        if (ob->shape.kind != GLINT_SHAPE_SPHERE) continue;
        /* index matched to the surrounding: straight rays, no reflection */
        glint_assert_near(m->ior, s->ambient_ior, 0.0);
        assert_true(m->refract == 1.0 && m->reflect == 0.0);
        balls++;
        for (j = 0; j < (int)(sizeof bs / sizeof bs[0]); j++) {
            double R = ob->shape.sphere.radius, b = bs[j] * R;
            double x = 2.0 * sqrt((R - b) * (R + b)); /* chord at impact parameter b */
            struct glint_stats st;
            glint_vec3 c, want, t;
            t = glint_vec3_make(exp(-m->absorption.x * x), exp(-m->absorption.y * x),
                                exp(-m->absorption.z * x));
            want = glint_vec3_mul(s->background, t);
            c = fx_trace(&tr, v3(ob->shape.sphere.center.x + b, ob->shape.sphere.center.y, ob->shape.sphere.center.z - 10.0),
                         v3(0, 0, 1), NULL, NULL, &st);
            assert_color_rel(c, want, COLOR_REL_TOL, "Beer through an index-matched ball");
            worst = fmax(worst, fmax(rel_err(c.x, want.x),
                                     fmax(rel_err(c.y, want.y), rel_err(c.z, want.z))));
            assert_int_equal(st.refracted, 2); /* in and out */
            assert_int_equal(st.reflected, 0);
        }
    }
    assert_int_equal(balls, 4);
    printf("measured: beer-depth worst relative error over %d balls x %d impact parameters: "
           "%.3g\n", balls, (int)(sizeof bs / sizeof bs[0]), worst);
    glint_tracer_destroy(&tr);
    glint_scene_destroy(s);
}

int main(void)
{
    const struct CMUnitTest tests[] = {
        cmocka_unit_test(test_snells_window_radius),
        cmocka_unit_test(test_absorbing_hollow_central_ray),
        cmocka_unit_test(test_fresnel_vs_r0),
        cmocka_unit_test(test_schlick_variants),
        cmocka_unit_test(test_beer_chords),
    };
    return cmocka_run_group_tests(tests, NULL, NULL);
}
