/* glint: every optics row of HARD_CASES.md (H1-H8, H11, H11b) against its
 * expected value. Expected values were computed with 50-digit arithmetic on the
 * same double inputs; those printed with 17 digits are checked in ulps, those
 * printed with fewer digits to half a unit of their last printed digit. */
#include <math.h>
#include <setjmp.h>
#include <stdarg.h>
#include <stddef.h>
#include <stdint.h>
#include <stdio.h>

#include <cmocka.h>

#include "optics/beer.h"
#include "optics/fresnel.h"
#include "optics/snell.h"

/* "A robust implementation reproduces them to a few ulps": 4 ulps allows the
 * one or two roundings after the compensated kernel plus the 17-digit rounding
 * of the expected value itself. */
#define HC_ULPS 4.0

/* Values quoted with p significant digits are known to 0.5 * 10^(1-p) relative. */
static double digits_tol(int digits)
{
    return 0.5 * pow(10.0, 1.0 - digits);
}

static double ulp_of(double x)
{
    double a = fabs(x);
    return nextafter(a, INFINITY) - a;
}

static void expect_ulps(const char *what, double got, double expected, double ulps)
{
    double err = fabs(got - expected) / ulp_of(expected);
    if (!(err <= ulps)) {
        print_error("%s: got %.17g, expected %.17g (%.3g ulps, tolerance %.3g)\n", what,
                    got, expected, err, ulps);
        fail();
    }
}

static void expect_digits(const char *what, double got, double expected, int digits)
{
    double rel = fabs(got - expected) / fabs(expected);
    if (!(rel <= digits_tol(digits))) {
        print_error("%s: got %.17g, expected %.*g (relative error %.3g > %.3g)\n", what,
                    got, digits, expected, rel, digits_tol(digits));
        fail();
    }
}

static void expect_exact(const char *what, double got, double expected)
{
    if (!(got == expected)) {
        print_error("%s: got %.17g, expected exactly %.17g\n", what, got, expected);
        fail();
    }
}

static const double PI = 3.14159265358979323846;
static const double ETA_GLASS_OUT = 1.5;               /* glass -> air */
static const double ETA_GLASS_IN = 0.6666666666666666; /* air -> glass, fl(1/1.5) */

static void h1_exactly_critical(void **state)
{
    const double c = 0.7453559924999299;
    struct glint_fresnel f;
    double ct = -1.0;
    (void)state;
    /* exact k = -2.66e-18 < 0: TIR, although the naive k is 0 */
    expect_digits("H1 k", glint_snell_k(ETA_GLASS_OUT, c), -2.66e-18, 3);
    assert_false(glint_snell_cos_t(ETA_GLASS_OUT, c, &ct));
    expect_exact("H1 cos_t", ct, 0.0);
    glint_fresnel_exact(ETA_GLASS_OUT, 1.0, c, &f);
    assert_true(f.tir);
    expect_exact("H1 R", f.r, 1.0);
    expect_exact("H1 T", f.t, 0.0);
    expect_exact("H1 schlick2", glint_fresnel_schlick2(ETA_GLASS_OUT, 1.0, c), 1.0);
}

static void h2_critical_plus_one_ulp(void **state)
{
    const double c = 0.74535599249993;
    struct glint_fresnel f;
    double ct;
    (void)state;
    expect_digits("H2 k", glint_snell_k(ETA_GLASS_OUT, c), 3.697192e-16, 7);
    assert_true(glint_snell_cos_t(ETA_GLASS_OUT, c, &ct));
    expect_digits("H2 cos_t", ct, 1.9228084e-8, 8);
    glint_fresnel_exact(ETA_GLASS_OUT, 1.0, c, &f);
    assert_false(f.tir);
    expect_digits("H2 fresnel cos_t", f.cos_theta_t, 1.9228084e-8, 8);
    expect_ulps("H2 R", f.r, 0.9999998882122212, HC_ULPS);
    expect_digits("H2 T", f.t, 1.1178778e-7, 8);
}

static void h3_grazing_entry(void **state)
{
    struct glint_fresnel f;
    (void)state;
    glint_fresnel_exact(ETA_GLASS_IN, 1.0, 1e-12, &f);
    assert_false(f.tir);
    expect_ulps("H3 R", f.r, 0.99999999999418622, HC_ULPS);
    expect_digits("H3 T", f.t, 5.8137767e-12, 8);
    expect_ulps("H3 cos_t", f.cos_theta_t, 0.74535599249992993, HC_ULPS);
}

static void h4_exact_grazing(void **state)
{
    struct glint_fresnel f;
    double ct;
    (void)state;
    glint_fresnel_exact(ETA_GLASS_IN, 1.0, 0.0, &f);
    assert_false(f.tir);
    expect_exact("H4 R", f.r, 1.0);
    expect_exact("H4 Rs", f.rs, 1.0);
    expect_exact("H4 Rp", f.rp, 1.0);
    expect_exact("H4 T", f.t, 0.0);
    expect_ulps("H4 cos_t", f.cos_theta_t, 0.74535599249992993, HC_ULPS);
    assert_true(glint_snell_cos_t(ETA_GLASS_IN, 0.0, &ct));
    expect_ulps("H4 snell cos_t", ct, 0.74535599249992993, HC_ULPS);
}

static void h5_index_matched(void **state)
{
    static const double cs[] = {0.0, 1e-9, 1e-8, 0.3};
    size_t i;
    (void)state;
    for (i = 0; i < sizeof cs / sizeof cs[0]; i++) {
        struct glint_fresnel f;
        double ct, s = sqrt(1.0 - cs[i] * cs[i]);
        glint_vec3 n = glint_vec3_make(0.0, 1.0, 0.0);
        glint_vec3 d = glint_vec3_make(s, -cs[i], 0.0), t;
        glint_fresnel_exact(1.333, 1.333, cs[i], &f);
        expect_exact("H5 R", f.r, 0.0);
        expect_exact("H5 Rs", f.rs, 0.0);
        expect_exact("H5 Rp", f.rp, 0.0);
        expect_exact("H5 T", f.t, 1.0);
        expect_exact("H5 cos_t", f.cos_theta_t, cs[i]);
        assert_true(glint_snell_cos_t(1.0, cs[i], &ct));
        expect_exact("H5 snell cos_t", ct, cs[i]);
        assert_true(glint_refract(d, n, 1.0, &t, NULL));
        expect_exact("H5 direction x", t.x, d.x);
        expect_exact("H5 direction y", t.y, d.y);
        expect_exact("H5 direction z", t.z, d.z);
        expect_exact("H5 schlick", glint_fresnel_schlick(1.5, 1.5, cs[i]), 0.0);
        expect_exact("H5 schlick2", glint_fresnel_schlick2(1.5, 1.5, cs[i]), 0.0);
    }
}

static void h6_normal_incidence(void **state)
{
    struct glint_fresnel f;
    (void)state;
    glint_fresnel_exact(ETA_GLASS_IN, 1.0, 1.0, &f);
    expect_ulps("H6 R", f.r, 0.040000000000000010658, HC_ULPS);
    expect_ulps("H6 Rs", f.rs, 0.040000000000000010658, HC_ULPS);
    expect_ulps("H6 Rp", f.rp, 0.040000000000000010658, HC_ULPS);
    expect_ulps("H6 T", f.t, 0.95999999999999998934, HC_ULPS);
    expect_exact("H6 cos_t", f.cos_theta_t, 1.0);
}

static void h7_brewster(void **state)
{
    struct glint_fresnel f;
    (void)state;
    glint_fresnel_exact(ETA_GLASS_IN, 1.0, 0.5547001962252291, &f);
    expect_ulps("H7 Rs", f.rs, 0.14792899408284025, HC_ULPS);
    /* Rp ~ 1e-33: checked absolutely, to the 3 digits it is quoted with, which is
     * only possible because the difference n_i cos_t - n_t cos_i is formed in
     * double-double (a double difference alone is off by ~1e-33 itself) */
    expect_digits("H7 Rp", f.rp, 1.14e-33, 3);
    expect_ulps("H7 R", f.r, 0.073964497041420125, HC_ULPS);
    expect_ulps("H7 cos_t", f.cos_theta_t, 0.83205029433784371, HC_ULPS);
}

static void h8_nested_media(void **state)
{
    double theta_t, theta_c, theta_c_air, theta_wrong;
    (void)state;
    /* glass (1.5) to water (1.333) at 45 degrees transmits */
    assert_true(glint_snell_theta_t(1.5, 1.333, PI / 4.0, &theta_t));
    expect_ulps("H8 theta_t (deg)", theta_t * 180.0 / PI, 52.72085986551343, HC_ULPS);
    assert_true(glint_critical_angle(1.5, 1.333, &theta_c));
    expect_ulps("H8 critical (deg)", theta_c * 180.0 / PI, 62.70617607933243, HC_ULPS);
    /* assuming air outside wrongly gives TIR, critical angle 41.81 degrees */
    assert_false(glint_snell_theta_t(1.5, 1.0, PI / 4.0, &theta_wrong));
    assert_true(glint_critical_angle(1.5, 1.0, &theta_c_air));
    expect_digits("H8 glass-air critical (deg)", theta_c_air * 180.0 / PI, 41.81, 4);
}

static void h11_beer_tiny_depth(void **state)
{
    (void)state;
    expect_ulps("H11 absorbance", glint_beer_absorbance(1e-12, 1.0),
                9.9999999999949998e-13, HC_ULPS);
    expect_ulps("H11 absorbance (split)", glint_beer_absorbance(1e-6, 1e-6),
                9.9999999999949998e-13, HC_ULPS);
}

static void h11b_beer_huge_depth(void **state)
{
    double t = glint_beer_transmittance(746.0, 1.0);
    double a = glint_beer_absorbance(746.0, 1.0);
    glint_vec3 t3 = glint_beer_transmittance3(glint_vec3_make(746.0, 1.0, 0.0), 1.0);
    (void)state;
    assert_false(isnan(t));
    assert_true(t >= 0.0 && t < 1e-300);
    expect_exact("H11b absorbance", a, 1.0);
    assert_true(t3.x >= 0.0 && t3.x < 1e-300);
    expect_ulps("H11b green channel", t3.y, exp(-1.0), 1.0);
    expect_exact("H11b blue channel", t3.z, 1.0);
    expect_exact("H11b infinite depth", glint_beer_transmittance(1.0, INFINITY), 0.0);
    expect_exact("H11b no absorption, infinite depth",
                 glint_beer_transmittance(0.0, INFINITY), 1.0);
    /* the shortest positive path (or the weakest positive absorption) still
     * attenuates when the other factor is huge: sigma d = 4.9e-16 is above half an
     * ulp of 1, so exp(-sigma d) rounds below 1; only an exact 0 is the shortcut */
    expect_exact("H11b denormal depth", glint_beer_transmittance(1e308, 4.9406564584124654e-324),
                 exp(-1e308 * 4.9406564584124654e-324));
    expect_exact("H11b denormal absorption",
                 glint_beer_transmittance(4.9406564584124654e-324, 1e308),
                 exp(-1e308 * 4.9406564584124654e-324));
    assert_true(glint_beer_transmittance(1e308, 4.9406564584124654e-324) < 1.0);
}

int main(void)
{
    const struct CMUnitTest tests[] = {
        cmocka_unit_test(h1_exactly_critical),  cmocka_unit_test(h2_critical_plus_one_ulp),
        cmocka_unit_test(h3_grazing_entry),     cmocka_unit_test(h4_exact_grazing),
        cmocka_unit_test(h5_index_matched),     cmocka_unit_test(h6_normal_incidence),
        cmocka_unit_test(h7_brewster),          cmocka_unit_test(h8_nested_media),
        cmocka_unit_test(h11_beer_tiny_depth),  cmocka_unit_test(h11b_beer_huge_depth),
    };
    return cmocka_run_group_tests(tests, NULL, NULL);
}
