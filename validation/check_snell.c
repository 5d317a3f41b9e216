/* glint validation (a): Snell angles, the Snell residual, refracted directions.
 * For every ordered pair of the course notes' media, theta_t is swept densely
 * over [0, pi/2] (plus tiny angles, near-grazing angles and a cluster around the
 * critical angle) and compared with asin((n1/n2) sin theta_i) at 256 bits. */
#include <float.h>
#include <math.h>

#include "checker.h"
#include "ref_mpfr.h"

/* theta_t is compared in units of (1 ulp of theta_t + what a 1-ulp error in
 * sin(theta_i) becomes, (n1/n2) ulp(sin) / cos_t). Every implementation starts
 * from libm's sin(theta_i), and near the critical angle theta_t(sin) has an
 * unbounded derivative, so no double algorithm can do better than this there;
 * 8 such units leave room for the atan2/sqrt roundings. */
#define SNELL_THETA_TOL 8.0
/* HARD_CASES: |n_i sin_i - n_t sin_t| <= 8 ulp * n_i, ulp meaning DBL_EPSILON. */
#define SNELL_RESIDUAL_TOL 8.0
/* | |T| - 1 | after removing the propagated length error of the input direction
 * (eta^2 (|d| - 1)), in units of max(1, eta) DBL_EPSILON: T = eta d +
 * (eta c - cos_t) n adds terms of size eta that cancel to a unit vector, with
 * ~4 roundings of that size per component. */
#define SNELL_UNIT_TOL 4.0
/* |(d x n) . T| / (|d x n| |T|): T is a combination of d and n, so only the
 * roundings of that combination (~2 DBL_EPSILON) leave the plane. */
#define SNELL_COPLANAR_TOL 4.0
/* |n_i sin_i - n_t sin_t| with both sines measured on the vectors (|x cross n|, in
 * long double): the tangential part of T is eta times that of d plus the ~4
 * roundings of eta d + (eta c - cos_t) n, each up to eta DBL_EPSILON. */
#define SNELL_DIRECTION_RESIDUAL_TOL 8.0
/* R = d - 2 (d.n) n: the dot product's 5 roundings and each component's 2, each
 * up to DBL_EPSILON |d| (3.3 measured on the sweep). */
#define SNELL_REFLECT_TOL 8.0

#define SNELL_UNIFORM 10000
#define SNELL_TINY 500
#define SNELL_GRAZING 500
#define SNELL_CRITICAL_POW 60
#define SNELL_CRITICAL_ULPS 200
/* one CSV row every SNELL_CSV_STRIDE samples of the uniform sweep */
#define SNELL_CSV_STRIDE 50

static const double PI = 3.14159265358979323846;

/* The rows of one refracted direction (the eta form or the two-index form). */
struct direction_rows {
    int unit, coplanar, residual, nan;
};

struct rows {
    int theta, tir, residual, nan, tir_fresnel, reflect_angle, reflect_unit;
    struct direction_rows eta, two;
};

/* Checks one refracted direction tv of unit d through the unit normal n, n1 -> n2:
 * unit length (after the propagated length error of d), coplanarity with d and n,
 * and Snell's law on the directions themselves. Returns the length error. */
static double check_direction(struct glint_val_table *t, const struct direction_rows *r,
                              glint_vec3 d, glint_vec3 n, double n1, double n2, glint_vec3 tv,
                              const char *pa, const char *pb, double deg)
{
    double eta = n1 / n2, len_err;
    long double dl = sqrtl((long double)d.x * d.x + (long double)d.y * d.y +
                           (long double)d.z * d.z);
    long double tl = sqrtl((long double)tv.x * tv.x + (long double)tv.y * tv.y +
                           (long double)tv.z * tv.z);
    long double cx = (long double)d.y * n.z - (long double)d.z * n.y;
    long double cy = (long double)d.z * n.x - (long double)d.x * n.z;
    long double cz = (long double)d.x * n.y - (long double)d.y * n.x;
    long double cl = sqrtl(cx * cx + cy * cy + cz * cz);
    long double tx = (long double)tv.y * n.z - (long double)tv.z * n.y;
    long double ty = (long double)tv.z * n.x - (long double)tv.x * n.z;
    long double tz = (long double)tv.x * n.y - (long double)tv.y * n.x;
    long double sin_t = sqrtl(tx * tx + ty * ty + tz * tz) / tl;
    len_err = (double)(fabsl(tl - 1.0L - (long double)(eta * eta) * (dl - 1.0L)) /
                       (long double)(DBL_EPSILON * fmax(1.0, eta)));
    glint_val_row_note(t, r->unit, len_err, "%s->%s theta_i=%.17g deg", pa, pb, deg);
    glint_val_row_note(t, r->nan, glint_vec3_isfinite(tv) ? 0.0 : 1.0,
                       "%s->%s refract theta_i=%.17g deg", pa, pb, deg);
    /* n1 sin_i = n2 sin_t with both sines taken from the vectors (|x cross n|) */
    glint_val_row_note(t, r->residual,
                       (double)(fabsl((long double)n1 * cl / dl - (long double)n2 * sin_t) /
                                (long double)(n1 * DBL_EPSILON)),
                       "%s->%s theta_i=%.17g deg", pa, pb, deg);
    if (cl > 1e-3L)
        glint_val_row_note(t, r->coplanar,
                           (double)(fabsl(cx * tv.x + cy * tv.y + cz * tv.z) / (cl * tl) /
                                    (long double)DBL_EPSILON),
                           "%s->%s theta_i=%.17g deg", pa, pb, deg);
    return len_err;
}

/* The mirror direction R = d - 2 (d.n) n: R.n = -(d.n) (angle of reflection equals
 * angle of incidence) and |R| = |d|, both in DBL_EPSILON. */
static void check_reflect(const struct glint_optics_impl *impl, struct glint_val_table *t,
                          const struct rows *r, glint_vec3 d, glint_vec3 n, const char *pa,
                          const char *pb, double deg)
{
    glint_vec3 rv = impl->reflect(d, n);
    long double dn = (long double)d.x * n.x + (long double)d.y * n.y + (long double)d.z * n.z;
    long double rn = (long double)rv.x * n.x + (long double)rv.y * n.y + (long double)rv.z * n.z;
    long double dl = sqrtl((long double)d.x * d.x + (long double)d.y * d.y +
                           (long double)d.z * d.z);
    long double rl = sqrtl((long double)rv.x * rv.x + (long double)rv.y * rv.y +
                           (long double)rv.z * rv.z);
    glint_val_row_note(t, r->reflect_angle,
                       (double)(fabsl(rn + dn) / (long double)DBL_EPSILON),
                       "%s->%s theta_i=%.17g deg", pa, pb, deg);
    glint_val_row_note(t, r->reflect_unit, (double)(fabsl(rl - dl) / (long double)DBL_EPSILON),
                       "%s->%s theta_i=%.17g deg", pa, pb, deg);
}

static void check_one(const struct glint_optics_impl *impl, struct glint_val_table *t,
                      const struct rows *r, int a, int b, double theta_i, FILE *csv)
{
    double n1 = glint_val_media_n[a], n2 = glint_val_media_n[b];
    double s = sin(theta_i);
    double tt = 0.0;
    bool tir = !impl->snell_theta_t(n1, n2, theta_i, &tt);
    bool ref_tir = glint_ref_k_sign_sin(n1, n2, s) < 0;
    struct glint_ref ref;
    double deg = theta_i * 180.0 / PI;
    double err = 0.0, plain = 0.0, res = 0.0, len_err = 0.0;
    const char *pa = glint_val_media_name[a], *pb = glint_val_media_name[b];

    glint_val_row_note(t, r->tir, tir != ref_tir ? 1.0 : 0.0,
                       "%s->%s theta_i=%.17g deg", pa, pb, deg);
    glint_val_row_note(t, r->nan, isfinite(tt) ? 0.0 : 1.0, "%s->%s theta_i=%.17g deg",
                       pa, pb, deg);
    if (!tir && glint_ref_snell(n1, n2, theta_i, tt, &ref, &res)) {
        double cos_t = cos(ref.hi);
        double unit = glint_ref_ulp_of(ref.hi) + (n1 / n2) * glint_ref_ulp_of(s) / cos_t;
        double e = fabs((tt - ref.hi) - ref.lo);
        err = e / unit;
        glint_val_row_note(t, r->theta, err, "%s->%s theta_i=%.17g deg", pa, pb, deg);
        plain = glint_ref_ulps(tt, ref, 0.0);
        res = fabs(res) / (n1 * DBL_EPSILON);
        glint_val_row_note(t, r->residual, res, "%s->%s theta_i=%.17g deg", pa, pb, deg);
    }
    /* the refracted and reflected directions, in a plane that is not a
     * coordinate plane: through the eta form and the two-index form the tracer
     * calls (glint_refract_n), and the mirror direction (glint_reflect) */
    {
        glint_vec3 n = glint_vec3_normalize(glint_vec3_make(0.3, 0.8, -0.52));
        glint_vec3 u = glint_vec3_normalize(glint_vec3_cross(n, glint_vec3_make(1, 0, 0)));
        glint_vec3 d = glint_vec3_add(glint_vec3_scale(n, -cos(theta_i)),
                                      glint_vec3_scale(u, s));
        glint_vec3 tv, tn;
        double ct, ctn;
        struct glint_fresnel f;
        const char *where = "%s->%s theta_i=%.17g deg";
        bool ok = impl->refract(d, n, n1 / n2, &tv, &ct);
        bool ok_n = impl->refract_n(d, n, n1, n2, &tn, &ctn);
        if (ok) len_err = check_direction(t, &r->eta, d, n, n1, n2, tv, pa, pb, deg);
        if (ok_n) check_direction(t, &r->two, d, n, n1, n2, tn, pa, pb, deg);
        /* glint_refract_n refracts exactly where exact Fresnel transmits, for the
         * cos_i it computes from d and n (the tracer's promise) */
        impl->fresnel_exact(n1, n2, fmin(fabs(glint_vec3_dot(d, n)), 1.0), &f);
        glint_val_row_note(t, r->tir_fresnel, ok_n == f.tir ? 1.0 : 0.0, where, pa, pb, deg);
        check_reflect(impl, t, r, d, n, pa, pb, deg);
    }
    if (csv)
        fprintf(csv, "%s,%s,%.17g,%.17g,%.17g,%d,%.17g,%.17g,%.17g,%.17g,%.17g\n", pa, pb, n1,
                n2, deg, tir ? 1 : 0, tir ? (double)NAN : tt * 180.0 / PI, err, plain, res, len_err);
}

/* Adds the rows of one refracted direction, named after the function. */
static void direction_rows(struct glint_val_table *t, struct direction_rows *r,
                           const char *fn, int nan_row)
{
    char name[96];
    snprintf(name, sizeof name, "%s direction unit length", fn);
    r->unit = glint_val_row_add(t, name, "max(1,eta) DBL_EPSILON", GLINT_VAL_AT_MOST,
                                SNELL_UNIT_TOL, 0.0);
    snprintf(name, sizeof name, "%s direction coplanar with d and n", fn);
    r->coplanar = glint_val_row_add(t, name, "DBL_EPSILON (sine)", GLINT_VAL_AT_MOST,
                                    SNELL_COPLANAR_TOL, 0.0);
    snprintf(name, sizeof name, "%s direction Snell residual", fn);
    r->residual = glint_val_row_add(t, name, "DBL_EPSILON * n_i", GLINT_VAL_AT_MOST,
                                    SNELL_DIRECTION_RESIDUAL_TOL, 0.0);
    r->nan = nan_row;
}

int glint_val_check_snell(const struct glint_optics_impl *impl, struct glint_val_table *t,
                          const struct glint_val_opts *o)
{
    struct rows r;
    int a, b;
    long i, nu = glint_val_scaled(SNELL_UNIFORM, o->density);
    long nt = glint_val_scaled(SNELL_TINY, o->density);
    long ng = glint_val_scaled(SNELL_GRAZING, o->density);
    r.theta = glint_val_row_add(t, "theta_t vs MPFR asin((n1/n2) sin theta_i)",
                                "ulp + sin(theta_i) condition", GLINT_VAL_AT_MOST,
                                SNELL_THETA_TOL, 0.0);
    r.tir = glint_val_row_add(t, "TIR exactly when n_t^2 - n_i^2 sin^2 < 0 (exact)",
                              "mismatches", GLINT_VAL_AT_MOST, 0.0, 0.0);
    r.residual = glint_val_row_add(t, "Snell residual |n_i sin_i - n_t sin_t|",
                                   "DBL_EPSILON * n_i", GLINT_VAL_AT_MOST, SNELL_RESIDUAL_TOL,
                                   0.0);
    r.nan = glint_val_row_add(t, "no NaN or Inf", "count", GLINT_VAL_AT_MOST, 0.0, 0.0);
    direction_rows(t, &r.eta, "refract (eta)", r.nan);
    direction_rows(t, &r.two, "refract_n (two indices, the tracer's)", r.nan);
    r.tir_fresnel = glint_val_row_add(t, "refract_n TIR exactly where fresnel_exact says TIR",
                                      "mismatches", GLINT_VAL_AT_MOST, 0.0, 0.0);
    r.reflect_angle = glint_val_row_add(t, "reflect: R.n = -(d.n)", "DBL_EPSILON",
                                        GLINT_VAL_AT_MOST, SNELL_REFLECT_TOL, 0.0);
    r.reflect_unit = glint_val_row_add(t, "reflect: |R| = |d|", "DBL_EPSILON",
                                       GLINT_VAL_AT_MOST, SNELL_REFLECT_TOL, 0.0);
    if (o->csv)
        fprintf(o->csv, "from,to,n1,n2,theta_i_deg,tir,theta_t_deg,theta_err_units,"
                        "theta_err_ulps,residual_eps_n1,unit_len_err_eps\n");
    for (a = 0; a < GLINT_VAL_MEDIA; a++) {
        for (b = 0; b < GLINT_VAL_MEDIA; b++) {
            double n1 = glint_val_media_n[a], n2 = glint_val_media_n[b], theta_c;
            if (a == b) continue;
            /* dense uniform sweep, both ends included */
            for (i = 0; i <= nu; i++)
                check_one(impl, t, &r, a, b, (PI / 2.0) * (double)i / (double)nu,
                          (o->csv && i % SNELL_CSV_STRIDE == 0) ? o->csv : NULL);
            /* tiny angles down to 1e-300 and angles within 1e-300 of grazing */
            for (i = 0; i < nt; i++)
                check_one(impl, t, &r, a, b, pow(10.0, -1.0 - 299.0 * (double)i / (double)nt),
                          NULL);
            for (i = 0; i < ng; i++)
                check_one(impl, t, &r, a, b,
                          PI / 2.0 - pow(10.0, -1.0 - 15.0 * (double)i / (double)ng), NULL);
            /* around the critical angle: 2^-m away, and k ulps away */
            if (n1 > n2) {
                struct glint_ref tc, cc;
                glint_ref_critical(n1, n2, &tc, &cc);
                theta_c = tc.hi;
                for (i = 1; i <= SNELL_CRITICAL_POW; i++) {
                    check_one(impl, t, &r, a, b, theta_c + ldexp(1.0, -(int)i), NULL);
                    check_one(impl, t, &r, a, b, theta_c - ldexp(1.0, -(int)i), NULL);
                }
                {
                    double up = theta_c, down = theta_c;
                    check_one(impl, t, &r, a, b, theta_c, NULL);
                    for (i = 0; i < SNELL_CRITICAL_ULPS; i++) {
                        up = nextafter(up, 2.0);
                        down = nextafter(down, 0.0);
                        check_one(impl, t, &r, a, b, up, NULL);
                        check_one(impl, t, &r, a, b, down, NULL);
                    }
                }
            }
        }
    }
    return glint_val_table_failures(t);
}
