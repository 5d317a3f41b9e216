/* glint validation (c): exact Fresnel Rs, Rp, R, T and cos_t against MPFR.
 * FRESNEL_SAMPLES_PER_PAIR values of cos_i for every ordered pair of the notes'
 * media: uniform in angle, log-spaced towards grazing incidence (down to 1e-300),
 * towards normal incidence, around Brewster's angle and, for denser-to-lighter
 * pairs, around the critical angle (relative offsets 10^-1..10^-16 and 1..2000
 * ulps). Errors are relative, in ulps of the 256-bit reference. The same samples
 * check glint_snell_cos_t_n, through which the tracer's glint_refract_n decides
 * total internal reflection and cos_t, against the same reference. */
#include <float.h>
#include <math.h>
#include <stdlib.h>

#include "checker.h"
#include "ref_mpfr.h"

#define FRESNEL_SAMPLES_PER_PAIR 100000
/* Target of the suite: every value within 8 ulps of the reference. */
#define FRESNEL_ULPS 8.0
/* Rp vanishes at Brewster's angle. Below FRESNEL_RP_ABS_FLOOR it is measured in
 * ulps of the floor instead of its own: there (within ~1e-15 rad of Brewster)
 * the 2^-104 error of the double-double difference n_i cos_t - n_t cos_i, not
 * any flaw of the method, sets the relative error. Rp is the only quantity with
 * a zero crossing; everything else is measured purely relatively. */
#define FRESNEL_RP_ABS_FLOOR 1e-30
/* At normal incidence R = ((n1 - n2)/(n1 + n2))^2 is a difference, a quotient
 * and a square: 4 ulps. */
#define FRESNEL_NORMAL_ULPS 4.0
/* Rp at the double nearest Brewster's cosine: the true value there is
 * (dRp/dcos * 2^-53)^2 ~ 1e-32; a double difference would leave an error of the
 * same size, the double-double one about 1e-47. 1e-36 sits in between. */
#define FRESNEL_BREWSTER_RP_ABS 1e-36
/* R + T - 1 in units of 2^-53 (the ulp of numbers just below 1): each of R and T
 * is within about an ulp, so 4. */
#define FRESNEL_SUM_ULPS 4.0
/* R(theta_i, n1->n2) against R(theta_t, n2->n1) fed with the computed cos_t:
 * 8 ulps of R plus the change of the reverse R over one ulp of its input (the
 * reverse problem is ill-conditioned where the forward one is grazing). */
#define FRESNEL_RECIPROCITY_ULPS 8.0
#define FRESNEL_CSV_STRIDE 200

static const double PI = 3.14159265358979323846;

struct rows {
    int rs, rp, r, t, ct, tir, ct_n, tir_n, normal, r0, brewster, sum, recip, matched, range, nan;
};

static double *fill_samples(double n1, double n2, long total, long *count)
{
    double *c = malloc((size_t)total * sizeof *c);
    long n = 0, i, uni = total * 55 / 100, graz = total / 10, norm = total / 10;
    long brew = total / 20, crit = total - uni - graz - norm - brew;
    double cb = n1 / sqrt(n1 * n1 + n2 * n2); /* cos of Brewster's angle atan(n2/n1) */
    if (c == NULL) return NULL;
    for (i = 0; i < uni; i++) c[n++] = cos((PI / 2.0) * (double)i / (double)(uni - 1));
    for (i = 0; i < graz; i++) c[n++] = pow(10.0, -1.0 - 299.0 * (double)i / (double)graz);
    for (i = 0; i < norm; i++) c[n++] = 1.0 - pow(10.0, -1.0 - 15.5 * (double)i / (double)norm);
    for (i = 0; i < brew; i++) {
        double rel = pow(10.0, -2.0 - 14.0 * (double)(i / 2) / (double)(brew / 2));
        c[n++] = cb * (i % 2 ? 1.0 + rel : 1.0 - rel);
    }
    if (n1 > n2) {
        double cc = sqrt((n1 - n2) * (n1 + n2)) / n1;
        long half = crit / 2, j;
        double up = cc, down = cc;
        for (j = 0; j < half && n < total; j++) {
            double rel = pow(10.0, -1.0 - 15.0 * (double)j / (double)half);
            c[n++] = cc * (j % 2 ? 1.0 + rel : 1.0 - rel);
        }
        while (n + 1 < total) {
            up = nextafter(up, 2.0);
            down = nextafter(down, 0.0);
            c[n++] = up;
            c[n++] = down;
        }
        if (n < total) c[n++] = cc;
    } else {
        /* no critical angle: more of the uniform sweep, offset by half a step */
        long rest = total - n, j;
        for (j = 0; j < rest; j++)
            c[n++] = cos((PI / 2.0) * ((double)j + 0.5) / (double)rest);
    }
    for (i = 0; i < n; i++)
        if (c[i] > 1.0) c[i] = 1.0;
    *count = n;
    return c;
}

static void check_one(const struct glint_optics_impl *impl, struct glint_val_table *t,
                      const struct rows *r, int a, int b, double c, FILE *csv)
{
    double n1 = glint_val_media_n[a], n2 = glint_val_media_n[b];
    const char *pa = glint_val_media_name[a], *pb = glint_val_media_name[b];
    struct glint_fresnel f;
    struct glint_ref_fresnel ref;
    double ers, erp, er, et, ect;
    impl->fresnel_exact(n1, n2, c, &f);
    glint_ref_fresnel(n1, n2, c, &ref);
    ers = glint_ref_ulps(f.rs, ref.rs, 0.0);
    erp = glint_ref_ulps(f.rp, ref.rp, FRESNEL_RP_ABS_FLOOR);
    er = glint_ref_ulps(f.r, ref.r, 0.0);
    et = glint_ref_ulps(f.t, ref.t, 0.0);
    ect = glint_ref_ulps(f.cos_theta_t, ref.cos_t, 0.0);
    glint_val_row_note(t, r->rs, ers, "%s->%s cos_i=%.17g", pa, pb, c);
    glint_val_row_note(t, r->rp, erp, "%s->%s cos_i=%.17g", pa, pb, c);
    glint_val_row_note(t, r->r, er, "%s->%s cos_i=%.17g", pa, pb, c);
    glint_val_row_note(t, r->t, et, "%s->%s cos_i=%.17g", pa, pb, c);
    glint_val_row_note(t, r->ct, ect, "%s->%s cos_i=%.17g", pa, pb, c);
    glint_val_row_note(t, r->tir, f.tir != (ref.k_sign < 0), "%s->%s cos_i=%.17g", pa, pb, c);
    /* the refraction the tracer does (glint_refract_n -> snell_cos_t_n) */
    {
        double ct_n = 0.0;
        bool tir_n = !impl->snell_cos_t_n(n1, n2, c, &ct_n);
        glint_val_row_note(t, r->tir_n, tir_n != (ref.k_sign < 0), "%s->%s cos_i=%.17g", pa,
                           pb, c);
        glint_val_row_note(t, r->ct_n, glint_ref_ulps(ct_n, ref.cos_t, 0.0),
                           "%s->%s cos_i=%.17g", pa, pb, c);
    }
    glint_val_row_note(t, r->nan,
                       !(isfinite(f.rs) && isfinite(f.rp) && isfinite(f.r) && isfinite(f.t) &&
                         isfinite(f.cos_theta_t)),
                       "%s->%s cos_i=%.17g", pa, pb, c);
    glint_val_row_note(t, r->range, !(f.r >= 0.0 && f.r <= 1.0 && f.t >= 0.0 && f.t <= 1.0),
                       "%s->%s cos_i=%.17g", pa, pb, c);
    /* R + T = 1, measured exactly (long double holds the sum of two doubles in
     * [0,1] to 2^-64) */
    glint_val_row_note(t, r->sum,
                       (double)(fabsl((long double)f.r + (long double)f.t - 1.0L) /
                                0x1p-53L),
                       "%s->%s cos_i=%.17g", pa, pb, c);
    /* reciprocity through the computed cos_t */
    if (!f.tir) {
        struct glint_fresnel back, lo, hi;
        double ct = f.cos_theta_t, sens, err;
        impl->fresnel_exact(n2, n1, ct, &back);
        impl->fresnel_exact(n2, n1, nextafter(ct, 0.0), &lo);
        impl->fresnel_exact(n2, n1, ct < 1.0 ? nextafter(ct, 2.0) : ct, &hi);
        sens = fmax(fabs(hi.r - back.r), fabs(lo.r - back.r));
        err = fabs(f.r - back.r) / (glint_ref_ulp_of(f.r) + sens);
        glint_val_row_note(t, r->recip, err, "%s->%s cos_i=%.17g", pa, pb, c);
    }
    if (csv)
        fprintf(csv, "%s,%s,%.17g,%.17g,%.17g,%.17g,%d,%.17g,%.17g,%.17g,%.17g,%.3g,%.3g,%.3g,%.3g\n",
                pa, pb, n1, n2, c, acos(c) * 180.0 / PI, f.tir ? 1 : 0, f.rs, f.rp, f.r, f.t,
                ers, erp, er, et);
}

int glint_val_check_fresnel(const struct glint_optics_impl *impl, struct glint_val_table *t,
                            const struct glint_val_opts *o)
{
    struct rows r;
    int a, b;
    long total = glint_val_scaled(FRESNEL_SAMPLES_PER_PAIR, o->density);
    r.rs = glint_val_row_add(t, "Rs vs MPFR", "ulp", GLINT_VAL_AT_MOST, FRESNEL_ULPS, 0.0);
    r.rp = glint_val_row_add(t, "Rp vs MPFR (abs floor 1e-30)", "ulp", GLINT_VAL_AT_MOST,
                             FRESNEL_ULPS, 0.0);
    r.r = glint_val_row_add(t, "R vs MPFR", "ulp", GLINT_VAL_AT_MOST, FRESNEL_ULPS, 0.0);
    r.t = glint_val_row_add(t, "T vs MPFR", "ulp", GLINT_VAL_AT_MOST, FRESNEL_ULPS, 0.0);
    r.ct = glint_val_row_add(t, "cos_t vs MPFR", "ulp", GLINT_VAL_AT_MOST, FRESNEL_ULPS, 0.0);
    r.tir = glint_val_row_add(t, "TIR exactly when the exact k < 0", "mismatches",
                              GLINT_VAL_AT_MOST, 0.0, 0.0);
    r.ct_n = glint_val_row_add(t, "snell_cos_t_n cos_t vs MPFR", "ulp", GLINT_VAL_AT_MOST,
                               FRESNEL_ULPS, 0.0);
    r.tir_n = glint_val_row_add(t, "snell_cos_t_n TIR exactly when the exact k < 0",
                                "mismatches", GLINT_VAL_AT_MOST, 0.0, 0.0);
    r.normal = glint_val_row_add(t, "normal incidence R vs ((n1-n2)/(n1+n2))^2", "ulp",
                                 GLINT_VAL_AT_MOST, FRESNEL_NORMAL_ULPS, 0.0);
    r.r0 = glint_val_row_add(t, "R0 function vs ((n1-n2)/(n1+n2))^2", "ulp",
                             GLINT_VAL_AT_MOST, FRESNEL_NORMAL_ULPS, 0.0);
    r.brewster = glint_val_row_add(t, "Rp = 0 at Brewster (vs MPFR at fl(cos theta_B))",
                                   "absolute", GLINT_VAL_AT_MOST, FRESNEL_BREWSTER_RP_ABS, 0.0);
    r.sum = glint_val_row_add(t, "R + T = 1", "2^-53", GLINT_VAL_AT_MOST, FRESNEL_SUM_ULPS,
                              0.0);
    r.recip = glint_val_row_add(t, "reciprocity R(th_i,n1->n2) = R(th_t,n2->n1)",
                                "ulp + 1-ulp input change", GLINT_VAL_AT_MOST,
                                FRESNEL_RECIPROCITY_ULPS, 0.0);
    r.matched = glint_val_row_add(t, "index matched: R = 0, T = 1, cos_t = cos_i exactly",
                                  "mismatches", GLINT_VAL_AT_MOST, 0.0, 0.0);
    r.range = glint_val_row_add(t, "R and T in [0, 1]", "mismatches", GLINT_VAL_AT_MOST, 0.0,
                                0.0);
    r.nan = glint_val_row_add(t, "no NaN or Inf", "count", GLINT_VAL_AT_MOST, 0.0, 0.0);
    if (o->csv)
        fprintf(o->csv, "from,to,n1,n2,cos_i,theta_i_deg,tir,rs,rp,r,t,rs_err_ulps,"
                        "rp_err_ulps,r_err_ulps,t_err_ulps\n");
    for (a = 0; a < GLINT_VAL_MEDIA; a++) {
        double n = glint_val_media_n[a];
        long i, m = glint_val_scaled(2000, o->density);
        /* index matched: the same medium on both sides */
        for (i = 0; i <= m; i++) {
            double c = i == 0 ? 0.0 : pow(10.0, -12.0 * (double)(m - i) / (double)m);
            struct glint_fresnel f;
            impl->fresnel_exact(n, n, c, &f);
            glint_val_row_note(t, r.matched,
                               !(f.r == 0.0 && f.rs == 0.0 && f.rp == 0.0 && f.t == 1.0 &&
                                 f.cos_theta_t == c),
                               "%s->%s cos_i=%.17g: R=%.3g", glint_val_media_name[a],
                               glint_val_media_name[a], c, f.r);
            glint_val_row_note(t, r.nan,
                               !(isfinite(f.rs) && isfinite(f.rp) && isfinite(f.r) &&
                                 isfinite(f.t) && isfinite(f.cos_theta_t)),
                               "%s->%s cos_i=%.17g", glint_val_media_name[a],
                               glint_val_media_name[a], c);
        }
        for (b = 0; b < GLINT_VAL_MEDIA; b++) {
            double n1 = glint_val_media_n[a], n2 = glint_val_media_n[b];
            long count = 0;
            double *cs;
            if (a == b) continue;
            cs = fill_samples(n1, n2, total, &count);
            if (cs == NULL) return -1;
            for (i = 0; i < count; i++)
                check_one(impl, t, &r, a, b, cs[i],
                          (o->csv && i % FRESNEL_CSV_STRIDE == 0) ? o->csv : NULL);
            free(cs);
            /* normal incidence */
            {
                struct glint_fresnel f;
                struct glint_ref_fresnel ref;
                impl->fresnel_exact(n1, n2, 1.0, &f);
                glint_ref_fresnel(n1, n2, 1.0, &ref); /* rs at c = 1 is the closed form */
                glint_val_row_note(t, r.normal, glint_ref_ulps(f.r, ref.rs, 0.0), "%s->%s",
                                   glint_val_media_name[a], glint_val_media_name[b]);
                glint_val_row_note(t, r.r0, glint_ref_ulps(impl->fresnel_r0(n1, n2), ref.rs, 0.0),
                                   "%s->%s", glint_val_media_name[a], glint_val_media_name[b]);
            }
            /* Brewster: cos theta_B = n1 / sqrt(n1^2 + n2^2) */
            {
                struct glint_fresnel f;
                struct glint_ref_fresnel ref;
                double cb = n1 / sqrt(n1 * n1 + n2 * n2);
                impl->fresnel_exact(n1, n2, cb, &f);
                glint_ref_fresnel(n1, n2, cb, &ref);
                glint_val_row_note(t, r.brewster, fabs((f.rp - ref.rp.hi) - ref.rp.lo),
                                   "%s->%s cos_B=%.17g Rp=%.3g (exact %.3g)",
                                   glint_val_media_name[a], glint_val_media_name[b], cb, f.rp,
                                   ref.rp.hi);
            }
        }
    }
    return glint_val_table_failures(t);
}
