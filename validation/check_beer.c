/* glint validation (e): Beer-Lambert transmittance exp(-c x) and absorbance
 * 1 - exp(-c x) against the closed form at 256 bits (on the exact product c x),
 * over a grid of absorption coefficients and distances, tiny optical depths
 * (H11) and huge ones (H11b). */
#include <float.h>
#include <math.h>

#include "checker.h"
#include "ref_mpfr.h"

/* exp and expm1 of glibc are within 1 ulp, the first-order correction of the
 * product's rounding adds half an ulp: 2 ulps. */
#define BEER_ULPS 2.0
/* T + A - 1 in units of 2^-53: both within about an ulp. */
#define BEER_SUM_ULPS 4.0
#define BEER_SIGMAS 100
#define BEER_DISTANCES 200
#define BEER_EXTREME 1000

struct rows {
    int t, a, h11, h11b, sum, t3, mono, range, nan, zero;
};

static void check_one(const struct glint_optics_impl *impl, struct glint_val_table *tab,
                      const struct rows *r, double sigma, double d, FILE *csv)
{
    struct glint_ref rt, ra;
    double tv = impl->beer_transmittance(sigma, d);
    double av = impl->beer_absorbance(sigma, d);
    double et, ea;
    glint_ref_beer(sigma, d, &rt, &ra);
    et = glint_ref_ulps(tv, rt, 0.0);
    ea = glint_ref_ulps(av, ra, 0.0);
    glint_val_row_note(tab, r->t, et, "sigma=%.17g d=%.17g", sigma, d);
    glint_val_row_note(tab, r->a, ea, "sigma=%.17g d=%.17g", sigma, d);
    glint_val_row_note(tab, r->nan, !(isfinite(tv) && isfinite(av)), "sigma=%.17g d=%.17g",
                       sigma, d);
    glint_val_row_note(tab, r->range, !(tv >= 0.0 && tv <= 1.0 && av >= 0.0 && av <= 1.0),
                       "sigma=%.17g d=%.17g", sigma, d);
    glint_val_row_note(tab, r->sum,
                       (double)(fabsl((long double)tv + (long double)av - 1.0L) / 0x1p-53L),
                       "sigma=%.17g d=%.17g", sigma, d);
    if (csv)
        fprintf(csv, "%.17g,%.17g,%.17g,%.17g,%.17g,%.17g,%.17g,%.3g,%.3g\n", sigma, d,
                sigma * d, tv, rt.hi, av, ra.hi, et, ea);
}

int glint_val_check_beer(const struct glint_optics_impl *impl, struct glint_val_table *tab,
                         const struct glint_val_opts *o)
{
    struct rows r;
    long i, j, ns = glint_val_scaled(BEER_SIGMAS, o->density);
    long nd = glint_val_scaled(BEER_DISTANCES, o->density);
    long ne = glint_val_scaled(BEER_EXTREME, o->density);
    r.t = glint_val_row_add(tab, "transmittance vs MPFR exp(-c x)", "ulp", GLINT_VAL_AT_MOST,
                            BEER_ULPS, 0.0);
    r.a = glint_val_row_add(tab, "absorbance vs MPFR -expm1(-c x)", "ulp", GLINT_VAL_AT_MOST,
                            BEER_ULPS, 0.0);
    r.h11 = glint_val_row_add(tab, "H11: absorbance at c x = 1e-12 (9.99999999999499e-13)",
                              "ulp", GLINT_VAL_AT_MOST, BEER_ULPS, 0.0);
    r.h11b = glint_val_row_add(tab, "H11b: c x = 746: T in [0, denormal], A = 1, no NaN",
                               "mismatches", GLINT_VAL_AT_MOST, 0.0, 0.0);
    r.sum = glint_val_row_add(tab, "T + A = 1", "2^-53", GLINT_VAL_AT_MOST, BEER_SUM_ULPS, 0.0);
    r.t3 = glint_val_row_add(tab, "transmittance3 == per-channel transmittance", "mismatches",
                             GLINT_VAL_AT_MOST, 0.0, 0.0);
    r.mono = glint_val_row_add(tab, "T non-increasing in distance", "mismatches",
                               GLINT_VAL_AT_MOST, 0.0, 0.0);
    r.zero = glint_val_row_add(tab, "c = 0 or x = 0: T = 1, A = 0 (also at d = inf)",
                               "mismatches", GLINT_VAL_AT_MOST, 0.0, 0.0);
    r.range = glint_val_row_add(tab, "T and A in [0, 1]", "mismatches", GLINT_VAL_AT_MOST, 0.0,
                                0.0);
    r.nan = glint_val_row_add(tab, "no NaN or Inf", "count", GLINT_VAL_AT_MOST, 0.0, 0.0);
    if (o->csv)
        fprintf(o->csv, "sigma,distance,optical_depth,t,t_ref,absorbance,absorbance_ref,"
                        "t_err_ulps,absorbance_err_ulps\n");
    /* grid: c in [1e-6, 1e3] per unit, d in [1e-6, 1e4] */
    for (i = 0; i < ns; i++) {
        double sigma = pow(10.0, -6.0 + 9.0 * (double)i / (double)(ns - 1 > 0 ? ns - 1 : 1));
        double prev = 1.0;
        for (j = 0; j < nd; j++) {
            double d = pow(10.0, -6.0 + 10.0 * (double)j / (double)(nd - 1 > 0 ? nd - 1 : 1));
            double tv;
            check_one(impl, tab, &r, sigma, d, o->csv);
            tv = impl->beer_transmittance(sigma, d);
            glint_val_row_note(tab, r.mono, tv > prev, "sigma=%.17g d=%.17g", sigma, d);
            prev = tv;
            {
                glint_vec3 s3 = glint_vec3_make(sigma, 0.5 * sigma, 2.0 * sigma);
                glint_vec3 t3 = impl->beer_transmittance3(s3, d);
                glint_val_row_note(tab, r.t3,
                                   !(t3.x == impl->beer_transmittance(s3.x, d) &&
                                     t3.y == impl->beer_transmittance(s3.y, d) &&
                                     t3.z == impl->beer_transmittance(s3.z, d)),
                                   "sigma=%.17g d=%.17g", sigma, d);
            }
        }
    }
    /* tiny optical depths, 1e-300 .. 1e-8, split between c and d */
    for (i = 0; i < ne; i++) {
        double x = pow(10.0, -300.0 + 292.0 * (double)i / (double)ne);
        check_one(impl, tab, &r, sqrt(x), sqrt(x), NULL);
        check_one(impl, tab, &r, x, 1.0, NULL);
    }
    /* huge optical depths around the underflow of exp: 700 .. 760, and beyond */
    for (i = 0; i < ne; i++) {
        double x = 700.0 + 60.0 * (double)i / (double)ne;
        check_one(impl, tab, &r, x, 1.0, NULL);
        check_one(impl, tab, &r, 2.0, x / 2.0, NULL);
    }
    check_one(impl, tab, &r, 1e5, 1e5, NULL);
    /* H11 and H11b */
    {
        struct glint_ref rt, ra;
        double av = impl->beer_absorbance(1e-12, 1.0), tv, a2;
        glint_ref_beer(1e-12, 1.0, &rt, &ra);
        glint_val_row_note(tab, r.h11, glint_ref_ulps(av, ra, 0.0), "c=1e-12 d=1: %.17g", av);
        tv = impl->beer_transmittance(746.0, 1.0);
        a2 = impl->beer_absorbance(746.0, 1.0);
        glint_val_row_note(tab, r.h11b, !(tv >= 0.0 && tv < DBL_MIN && a2 == 1.0),
                           "c x = 746: T=%.3g A=%.17g", tv, a2);
        tv = impl->beer_transmittance(1.0, 746.0);
        glint_val_row_note(tab, r.h11b, !(tv >= 0.0 && tv < DBL_MIN), "c=1 d=746: T=%.3g", tv);
    }
    /* no absorption, no distance, infinite distance */
    {
        static const double ds[] = {0.0, 1.0, 1e300, INFINITY};
        size_t k;
        for (k = 0; k < sizeof ds / sizeof ds[0]; k++)
            glint_val_row_note(tab, r.zero,
                               !(impl->beer_transmittance(0.0, ds[k]) == 1.0 &&
                                 impl->beer_absorbance(0.0, ds[k]) == 0.0),
                               "c=0 d=%g", ds[k]);
        glint_val_row_note(tab, r.zero,
                           !(impl->beer_transmittance(3.0, 0.0) == 1.0 &&
                             impl->beer_absorbance(3.0, 0.0) == 0.0),
                           "c=3 d=0");
        glint_val_row_note(tab, r.zero,
                           !(impl->beer_transmittance(3.0, INFINITY) == 0.0 &&
                             impl->beer_absorbance(3.0, INFINITY) == 1.0),
                           "c=3 d=inf: T must be 0 and A 1");
    }
    return glint_val_table_failures(tab);
}
