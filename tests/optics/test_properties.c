/* glint: property tests of src/optics over random inputs. Every property uses
 * its own fixed seed (printed with the failing input), so a failure reproduces.
 * Inputs mix uniform angles with the hard regions: grazing incidence, the
 * neighbourhood of the critical angle, index-matched pairs. */
#include <float.h>
#include <math.h>
#include <setjmp.h>
#include <stdarg.h>
#include <stddef.h>
#include <stdint.h>
#include <stdio.h>

#include <cmocka.h>

#include "optics/fresnel.h"
#include "optics/snell.h"
#include "ref_mpfr.h"

#define PROP_SAMPLES 200000
/* HARD_CASES tolerances (see validation/check_fresnel.c for their reasons). */
#define PROP_SUM_ULPS 4.0          /* R + T = 1, in units of 2^-53 */
#define PROP_RECIPROCITY_ULPS 8.0  /* in ulps of R plus the 1-ulp input change */
#define PROP_RESIDUAL_EPS 8.0      /* |n_i sin_i - n_t sin_t| in DBL_EPSILON * n_i */
#define PROP_UNIT_EPS 4.0          /* | |T| - 1 | in max(1, eta) DBL_EPSILON */

static uint64_t rng_state;

static uint64_t next_u64(void)
{
    /* splitmix64 */
    uint64_t z = (rng_state += 0x9E3779B97F4A7C15ull);
    z = (z ^ (z >> 30)) * 0xBF58476D1CE4E5B9ull;
    z = (z ^ (z >> 27)) * 0x94D049BB133111EBull;
    return z ^ (z >> 31);
}

static double uniform(void)
{
    return (double)(next_u64() >> 11) * 0x1p-53;
}

/* An index in [1, 2.5]; one draw in 16 repeats the other side exactly. */
static void random_pair(double *n_i, double *n_t)
{
    *n_i = 1.0 + 1.5 * uniform();
    *n_t = (next_u64() % 16 == 0) ? *n_i : 1.0 + 1.5 * uniform();
}

/* A cosine: uniform, grazing (10^-u), near normal, or near the critical cosine. */
static double random_cos(double n_i, double n_t)
{
    switch (next_u64() % 4) {
    case 0:
        return uniform();
    case 1:
        return pow(10.0, -20.0 * uniform());
    case 2:
        return 1.0 - pow(10.0, -16.0 * uniform());
    default:
        if (n_i > n_t) {
            double cc = sqrt((n_i - n_t) * (n_i + n_t)) / n_i, c = cc;
            long k = (long)(next_u64() % 64) - 32, j;
            if (next_u64() % 2) return fmin(1.0, cc * (1.0 + pow(10.0, -16.0 * uniform()) *
                                                          (uniform() - 0.5)));
            for (j = 0; j < (k < 0 ? -k : k); j++) c = nextafter(c, k < 0 ? 0.0 : 2.0);
            return c;
        }
        return uniform();
    }
}

#define REPORT(seed, i, ...)                                                               \
    do {                                                                                   \
        print_error("seed %llu sample %ld: ", (unsigned long long)(seed), (long)(i));      \
        print_error(__VA_ARGS__);                                                          \
        fail();                                                                            \
    } while (0)

static void prop_r_t_range_and_sum(void **state)
{
    const uint64_t seed = 20240101;
    long i;
    (void)state;
    rng_state = seed;
    for (i = 0; i < PROP_SAMPLES; i++) {
        double n_i, n_t, c, sum;
        struct glint_fresnel f;
        random_pair(&n_i, &n_t);
        c = random_cos(n_i, n_t);
        glint_fresnel_exact(n_i, n_t, c, &f);
        if (!(f.r >= 0.0 && f.r <= 1.0 && f.t >= 0.0 && f.t <= 1.0 && f.rs >= 0.0 &&
              f.rs <= 1.0 && f.rp >= 0.0 && f.rp <= 1.0))
            REPORT(seed, i, "n_i=%.17g n_t=%.17g c=%.17g: R=%.17g T=%.17g out of [0,1]\n",
                   n_i, n_t, c, f.r, f.t);
        sum = (double)(fabsl((long double)f.r + (long double)f.t - 1.0L) / 0x1p-53L);
        if (!(sum <= PROP_SUM_ULPS))
            REPORT(seed, i, "n_i=%.17g n_t=%.17g c=%.17g: |R+T-1| = %.3g x 2^-53\n", n_i,
                   n_t, c, sum);
    }
}

static void prop_reciprocity(void **state)
{
    const uint64_t seed = 20240202;
    long i;
    (void)state;
    rng_state = seed;
    for (i = 0; i < PROP_SAMPLES; i++) {
        double n_i, n_t, c, ct, sens, err;
        struct glint_fresnel f, b, lo, hi;
        random_pair(&n_i, &n_t);
        c = random_cos(n_i, n_t);
        glint_fresnel_exact(n_i, n_t, c, &f);
        if (f.tir) continue;
        ct = f.cos_theta_t;
        glint_fresnel_exact(n_t, n_i, ct, &b);
        glint_fresnel_exact(n_t, n_i, nextafter(ct, 0.0), &lo);
        glint_fresnel_exact(n_t, n_i, ct < 1.0 ? nextafter(ct, 2.0) : ct, &hi);
        sens = fmax(fabs(hi.r - b.r), fabs(lo.r - b.r));
        err = fabs(f.r - b.r) / (glint_ref_ulp_of(f.r) + sens);
        if (!(err <= PROP_RECIPROCITY_ULPS))
            REPORT(seed, i, "n_i=%.17g n_t=%.17g c=%.17g: R=%.17g reverse %.17g (%.3g)\n",
                   n_i, n_t, c, f.r, b.r, err);
    }
}

static void prop_snell_residual(void **state)
{
    const uint64_t seed = 20240303;
    long i;
    (void)state;
    rng_state = seed;
    for (i = 0; i < PROP_SAMPLES / 4; i++) {
        double n_i, n_t, th, tt, res;
        random_pair(&n_i, &n_t);
        th = acos(random_cos(n_i, n_t));
        if (!glint_snell_theta_t(n_i, n_t, th, &tt)) continue;
        res = fabs(glint_ref_snell_residual(n_i, n_t, th, tt)) / (n_i * DBL_EPSILON);
        if (!(res <= PROP_RESIDUAL_EPS))
            REPORT(seed, i, "n_i=%.17g n_t=%.17g theta_i=%.17g: residual %.3g eps n_i\n",
                   n_i, n_t, th, res);
    }
}

static void prop_refract_unit_length(void **state)
{
    const uint64_t seed = 20240404;
    long i;
    (void)state;
    rng_state = seed;
    for (i = 0; i < PROP_SAMPLES; i++) {
        double n_i, n_t, eta, err;
        glint_vec3 d, n, t;
        long double dl, tl;
        random_pair(&n_i, &n_t);
        eta = n_i / n_t;
        d = glint_vec3_normalize(glint_vec3_make(uniform() - 0.5, uniform() - 0.5,
                                                 uniform() - 0.5));
        n = glint_vec3_normalize(glint_vec3_make(uniform() - 0.5, uniform() - 0.5,
                                                 uniform() - 0.5));
        if (glint_vec3_length2(d) == 0.0 || glint_vec3_length2(n) == 0.0) continue;
        if (glint_vec3_dot(d, n) > 0.0) n = glint_vec3_neg(n);
        if (!glint_refract(d, n, eta, &t, NULL)) continue;
        dl = sqrtl((long double)d.x * d.x + (long double)d.y * d.y + (long double)d.z * d.z);
        tl = sqrtl((long double)t.x * t.x + (long double)t.y * t.y + (long double)t.z * t.z);
        /* the input's own length error propagates as eta^2 (|d| - 1) */
        err = (double)(fabsl(tl - 1.0L - (long double)(eta * eta) * (dl - 1.0L)) /
                       (long double)(DBL_EPSILON * fmax(1.0, eta)));
        if (!(err <= PROP_UNIT_EPS))
            REPORT(seed, i, "eta=%.17g d=(%.17g,%.17g,%.17g): | |T| - 1 | = %.3g\n", eta,
                   d.x, d.y, d.z, err);
    }
}

static void prop_tir_exactly_when_k_negative(void **state)
{
    const uint64_t seed = 20240505;
    long i;
    (void)state;
    rng_state = seed;
    for (i = 0; i < PROP_SAMPLES / 2; i++) {
        double n_i, n_t, c, ct, eta;
        struct glint_fresnel f;
        struct glint_ref_fresnel r2, re;
        bool tir_eta;
        random_pair(&n_i, &n_t);
        c = random_cos(n_i, n_t);
        eta = n_i / n_t;
        /* two-index form against the exact k of the two indices (MPFR) */
        glint_fresnel_exact(n_i, n_t, c, &f);
        glint_ref_fresnel(n_i, n_t, c, &r2);
        if (f.tir != (r2.k_sign < 0))
            REPORT(seed, i, "n_i=%.17g n_t=%.17g c=%.17g: tir=%d, exact k sign %d\n", n_i, n_t,
                   c, f.tir, r2.k_sign);
        /* eta form against the exact k of that eta */
        tir_eta = !glint_snell_cos_t(eta, c, &ct);
        glint_ref_fresnel(eta, 1.0, c, &re);
        if (tir_eta != (re.k_sign < 0))
            REPORT(seed, i, "eta=%.17g c=%.17g: tir=%d, exact k sign %d\n", eta, c, tir_eta,
                   re.k_sign);
    }
}

int main(void)
{
    const struct CMUnitTest tests[] = {
        cmocka_unit_test(prop_r_t_range_and_sum),
        cmocka_unit_test(prop_reciprocity),
        cmocka_unit_test(prop_snell_residual),
        cmocka_unit_test(prop_refract_unit_length),
        cmocka_unit_test(prop_tir_exactly_when_k_negative),
    };
    return cmocka_run_group_tests(tests, NULL, NULL);
}
