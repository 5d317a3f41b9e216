/* glint validation (b): critical angles and the TIR classification next to them.
 * For every denser-to-lighter pair: theta_c against asin(n2/n1) at 256 bits, and
 * the TIR decision at the double nearest the critical cosine, one ulp below and
 * one ulp above it (and out to CRIT_SWEEP_ULPS ulps), against the exact sign of
 * k. Every entry point is checked: the eta form (snell_cos_t with eta rounded to
 * a double) against the exact k of that eta, and the two-index forms the tracer
 * calls (fresnel_exact, and snell_cos_t_n behind glint_refract_n) against the
 * exact k of the two indices. */
#include <math.h>

#include "checker.h"
#include "ref_mpfr.h"

/* theta_c = atan2(n2, sqrt((n1 - n2)(n1 + n2))): a product, a sqrt and an atan2,
 * each within an ulp, and atan2's condition number in x is below 1/2. */
#define CRIT_ANGLE_ULPS 4.0
#define CRIT_SWEEP_ULPS 64

static const double PI = 3.14159265358979323846;

struct rows {
    int angle, at, sweep, k_sign, theta, none;
};

static void classify(const struct glint_optics_impl *impl, struct glint_val_table *t,
                     const struct rows *r, int a, int b, double c, long off, FILE *csv)
{
    double n1 = glint_val_media_n[a], n2 = glint_val_media_n[b];
    double eta = n1 / n2, ct;
    struct glint_ref_fresnel re, rn;
    struct glint_fresnel f;
    bool tir_eta, tir_n, tir_refract;
    int row = (off >= -1 && off <= 1) ? r->at : r->sweep;
    glint_ref_fresnel(eta, 1.0, c, &re);
    glint_ref_fresnel(n1, n2, c, &rn);
    tir_eta = !impl->snell_cos_t(eta, c, &ct);
    impl->fresnel_exact(n1, n2, c, &f);
    tir_n = f.tir;
    tir_refract = !impl->snell_cos_t_n(n1, n2, c, &ct);
    glint_val_row_note(t, row, (tir_eta != (re.k_sign < 0)) ? 1.0 : 0.0,
                       "%s->%s eta form, cos_c %+ld ulp (cos_i=%.17g)",
                       glint_val_media_name[a], glint_val_media_name[b], off, c);
    glint_val_row_note(t, row, (tir_n != (rn.k_sign < 0)) ? 1.0 : 0.0,
                       "%s->%s two-index form, cos_c %+ld ulp (cos_i=%.17g)",
                       glint_val_media_name[a], glint_val_media_name[b], off, c);
    glint_val_row_note(t, row, (tir_refract != (rn.k_sign < 0)) ? 1.0 : 0.0,
                       "%s->%s snell_cos_t_n, cos_c %+ld ulp (cos_i=%.17g)",
                       glint_val_media_name[a], glint_val_media_name[b], off, c);
    {
        double k = impl->snell_k(eta, c);
        int s = (k > 0.0) - (k < 0.0);
        glint_val_row_note(t, r->k_sign, s != re.k_sign ? 1.0 : 0.0,
                           "%s->%s cos_c %+ld ulp: k=%.3g, exact sign %d",
                           glint_val_media_name[a], glint_val_media_name[b], off, k,
                           re.k_sign);
    }
    if (csv)
        fprintf(csv, "%s,%s,%.17g,%.17g,%ld,%.17g,%d,%d,%d,%d\n", glint_val_media_name[a],
                glint_val_media_name[b], n1, n2, off, c, re.k_sign, tir_eta ? 1 : 0,
                rn.k_sign, tir_n ? 1 : 0);
}

int glint_val_check_critical(const struct glint_optics_impl *impl, struct glint_val_table *t,
                             const struct glint_val_opts *o)
{
    struct rows r;
    int a, b;
    long k;
    r.angle = glint_val_row_add(t, "critical angle vs MPFR asin(n2/n1)", "ulp",
                                GLINT_VAL_AT_MOST, CRIT_ANGLE_ULPS, 0.0);
    r.at = glint_val_row_add(t, "TIR classification at cos_c and 1 ulp either side",
                             "mismatches", GLINT_VAL_AT_MOST, 0.0, 0.0);
    r.sweep = glint_val_row_add(t, "TIR classification within 64 ulps of cos_c",
                                "mismatches", GLINT_VAL_AT_MOST, 0.0, 0.0);
    r.k_sign = glint_val_row_add(t, "sign of snell_k equals the exact sign of k",
                                 "mismatches", GLINT_VAL_AT_MOST, 0.0, 0.0);
    r.theta = glint_val_row_add(t, "TIR from theta at theta_c and 1 ulp either side",
                                "mismatches", GLINT_VAL_AT_MOST, 0.0, 0.0);
    r.none = glint_val_row_add(t, "no critical angle when n1 <= n2", "mismatches",
                               GLINT_VAL_AT_MOST, 0.0, 0.0);
    if (o->csv)
        fprintf(o->csv, "from,to,n1,n2,offset_ulps,cos_i,exact_k_sign_eta,tir_eta,"
                        "exact_k_sign_indices,tir_indices\n");
    for (a = 0; a < GLINT_VAL_MEDIA; a++) {
        for (b = 0; b < GLINT_VAL_MEDIA; b++) {
            double n1 = glint_val_media_n[a], n2 = glint_val_media_n[b], theta_c = 0.0;
            struct glint_ref tc, cc;
            if (a == b) continue;
            if (!(n1 > n2)) {
                bool has = impl->critical_angle(n1, n2, &theta_c);
                glint_val_row_note(t, r.none, has ? 1.0 : 0.0, "%s->%s",
                                   glint_val_media_name[a], glint_val_media_name[b]);
                continue;
            }
            glint_ref_critical(n1, n2, &tc, &cc);
            if (!impl->critical_angle(n1, n2, &theta_c)) theta_c = NAN;
            glint_val_row_note(t, r.angle, glint_ref_ulps(theta_c, tc, 0.0),
                               "%s->%s theta_c=%.17g deg", glint_val_media_name[a],
                               glint_val_media_name[b], theta_c * 180.0 / PI);
            /* on cos_i: the double nearest the exact critical cosine, then ulps away */
            {
                double up = cc.hi, down = cc.hi;
                classify(impl, t, &r, a, b, cc.hi, 0, o->csv);
                for (k = 1; k <= CRIT_SWEEP_ULPS; k++) {
                    up = nextafter(up, 2.0);
                    down = nextafter(down, 0.0);
                    classify(impl, t, &r, a, b, up, k, o->csv);
                    classify(impl, t, &r, a, b, down, -k, o->csv);
                }
            }
            /* on theta_i: the double nearest the exact critical angle, +-1 ulp */
            {
                double th[3];
                int j;
                th[0] = nextafter(tc.hi, 0.0);
                th[1] = tc.hi;
                th[2] = nextafter(tc.hi, 2.0);
                for (j = 0; j < 3; j++) {
                    double tt;
                    bool tir = !impl->snell_theta_t(n1, n2, th[j], &tt);
                    bool ref = glint_ref_k_sign_sin(n1, n2, sin(th[j])) < 0;
                    glint_val_row_note(t, r.theta, tir != ref ? 1.0 : 0.0,
                                       "%s->%s theta_c %+d ulp", glint_val_media_name[a],
                                       glint_val_media_name[b], j - 1);
                }
            }
        }
    }
    /* H1 and H2 of HARD_CASES as rows of their own: eta = 1.5 exactly */
    {
        double ct;
        struct glint_ref_fresnel rf;
        glint_ref_fresnel(1.5, 1.0, 0.7453559924999299, &rf);
        glint_val_row_note(t, r.at,
                           (!impl->snell_cos_t(1.5, 0.7453559924999299, &ct)) != (rf.k_sign < 0)
                               ? 1.0
                               : 0.0,
                           "HARD_CASES H1 (eta 1.5, c = fl(sqrt(5)/3))");
        glint_ref_fresnel(1.5, 1.0, 0.74535599249993, &rf);
        glint_val_row_note(t, r.at,
                           (!impl->snell_cos_t(1.5, 0.74535599249993, &ct)) != (rf.k_sign < 0)
                               ? 1.0
                               : 0.0,
                           "HARD_CASES H2 (eta 1.5, critical + 1 ulp)");
    }
    return glint_val_table_failures(t);
}
