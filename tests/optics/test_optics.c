/* glint: unit tests of every function of src/optics (snell.h, fresnel.h, beer.h). */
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

/* Closed forms evaluated in double here carry a few roundings of their own:
 * agreement to 8 ulps (relative 1e-15 for values near 1) is what we can ask. */
#define UNIT_REL_TOL 2e-15

static const double PI = 3.14159265358979323846;

static void expect_near(const char *what, double got, double want)
{
    double tol = UNIT_REL_TOL * fmax(fabs(want), 1e-300);
    if (!(fabs(got - want) <= tol)) {
        print_error("%s: got %.17g, expected %.17g\n", what, got, want);
        fail();
    }
}

static void snell_k_values(void **state)
{
    (void)state;
    expect_near("k at normal incidence", glint_snell_k(1.5, 1.0), 1.0);
    expect_near("k at grazing, eta 1.5", glint_snell_k(1.5, 0.0), 1.0 - 2.25);
    expect_near("k at grazing, eta 0.5", glint_snell_k(0.5, 0.0), 0.75);
    /* exact in binary: 1 - 1.5625 * 0.75 = -0.171875 */
    assert_true(glint_snell_k(1.25, 0.5) == -0.171875);
    /* 0.6 is not: the exact k of the doubles is -4.16e-17, not 0 (and TIR) */
    assert_true(glint_snell_k(1.25, 0.6) < 0.0);
    assert_true(glint_snell_k(1.0, 0.3) == 0.09);
}

static void snell_cos_t_values(void **state)
{
    double ct = -1.0;
    (void)state;
    assert_true(glint_snell_cos_t(1.0 / 1.5, 1.0, &ct));
    expect_near("cos_t at normal incidence", ct, 1.0);
    assert_true(glint_snell_cos_t(0.5, 0.6, &ct));
    expect_near("cos_t eta 0.5 cos 0.6", ct, sqrt(1.0 - 0.25 * 0.64));
    assert_false(glint_snell_cos_t(1.5, 0.5, &ct)); /* 60 degrees out of glass */
    assert_true(ct == 0.0);
    assert_true(glint_snell_cos_t(1.0, 0.123, &ct));
    assert_true(ct == 0.123);
    /* out-of-range cosines from a caller's rounding are folded back, never NaN */
    assert_true(glint_snell_cos_t(0.5, 1.0000000000000002, &ct));
    assert_true(ct == 1.0);
    assert_true(glint_snell_cos_t(0.5, -0.6, &ct));
    expect_near("cos_t of a negative cosine", ct, sqrt(1.0 - 0.25 * 0.64));
}

static void snell_cos_t_two_indices(void **state)
{
    double a, b;
    (void)state;
    /* with n_t = 1 the two forms are the same function */
    assert_true(glint_snell_cos_t_n(1.25, 1.0, 0.9, &a));
    assert_true(glint_snell_cos_t(1.25, 0.9, &b));
    assert_true(a == b);
    /* 1.333 -> 1.5 needs no rounded eta */
    assert_true(glint_snell_cos_t_n(1.333, 1.5, 0.0, &a));
    expect_near("cos_t water->glass grazing", a, sqrt(1.0 - (1.333 * 1.333) / 2.25));
    assert_false(glint_snell_cos_t_n(1.5, 1.333, 0.0, &a));
    assert_true(glint_snell_cos_t_n(2.0, 2.0, 0.25, &a));
    assert_true(a == 0.25);
}

static void snell_theta_t_values(void **state)
{
    double tt = -1.0;
    (void)state;
    assert_true(glint_snell_theta_t(1.0, 1.5, PI / 6.0, &tt));
    expect_near("theta_t air->glass 30 deg", tt, asin(0.5 / 1.5));
    assert_true(glint_snell_theta_t(1.0, 1.5, 0.0, &tt));
    assert_true(tt == 0.0);
    assert_true(glint_snell_theta_t(1.0, 1.5, PI / 2.0, &tt));
    expect_near("theta_t at grazing = critical angle of the reverse", tt, asin(1.0 / 1.5));
    assert_false(glint_snell_theta_t(1.5, 1.0, PI / 3.0, &tt));
    assert_true(glint_snell_theta_t(1.333, 1.333, 0.7, &tt));
    assert_true(tt == 0.7);
}

static void critical_angle_values(void **state)
{
    double tc = -1.0, cc = -1.0;
    (void)state;
    assert_true(glint_critical_angle(1.5, 1.0, &tc));
    expect_near("critical glass->air", tc, asin(1.0 / 1.5));
    assert_true(glint_critical_angle(2.42, 1.333, &tc));
    expect_near("critical diamond->water", tc, asin(1.333 / 2.42));
    assert_false(glint_critical_angle(1.0, 1.5, &tc));
    assert_false(glint_critical_angle(1.5, 1.5, &tc));
    assert_true(glint_critical_cos(1.5, 1.0, &cc));
    expect_near("critical cosine glass->air", cc, sqrt(5.0) / 3.0);
    assert_false(glint_critical_cos(1.0, 1.5, &cc));
}

static void reflect_values(void **state)
{
    glint_vec3 d = glint_vec3_normalize(glint_vec3_make(1.0, -1.0, 0.0));
    glint_vec3 n = glint_vec3_make(0.0, 1.0, 0.0);
    glint_vec3 r = glint_reflect(d, n), r2 = glint_reflect(d, glint_vec3_neg(n));
    (void)state;
    expect_near("reflect x", r.x, sqrt(0.5));
    expect_near("reflect y", r.y, sqrt(0.5));
    assert_true(r.z == 0.0);
    assert_true(r.x == r2.x && r.y == r2.y && r.z == r2.z);
}

static void refract_values(void **state)
{
    glint_vec3 n = glint_vec3_make(0.0, 1.0, 0.0), t;
    glint_vec3 d45 = glint_vec3_normalize(glint_vec3_make(1.0, -1.0, 0.0));
    double ct;
    (void)state;
    /* normal incidence goes straight */
    assert_true(glint_refract(glint_vec3_make(0, -1, 0), n, 1.0 / 1.5, &t, &ct));
    expect_near("normal incidence y", t.y, -1.0);
    assert_true(t.x == 0.0 && t.z == 0.0);
    /* 45 degrees into glass: sin_t = sin 45 / 1.5, unit length, below the surface */
    assert_true(glint_refract(d45, n, 1.0 / 1.5, &t, &ct));
    expect_near("refract sin_t", t.x, sqrt(0.5) / 1.5);
    expect_near("refract length", glint_vec3_length(t), 1.0);
    expect_near("refract cos_t", -t.y, ct);
    assert_true(t.y < 0.0);
    /* a normal given on the far side is flipped: same answer */
    {
        glint_vec3 t2;
        assert_true(glint_refract(d45, glint_vec3_neg(n), 1.0 / 1.5, &t2, NULL));
        expect_near("flipped normal x", t2.x, t.x);
        expect_near("flipped normal y", t2.y, t.y);
    }
    /* TIR: false, and the mirror direction rather than a zero vector */
    {
        glint_vec3 d60 = glint_vec3_make(sin(PI / 3.0), -cos(PI / 3.0), 0.0);
        assert_false(glint_refract(d60, n, 1.5, &t, &ct));
        assert_true(ct == 0.0);
        expect_near("TIR mirror y", t.y, cos(PI / 3.0));
    }
    /* eta == 1: d itself */
    assert_true(glint_refract(d45, n, 1.0, &t, NULL));
    assert_true(t.x == d45.x && t.y == d45.y && t.z == d45.z);
}

static void fresnel_exact_values(void **state)
{
    struct glint_fresnel f;
    double c = cos(PI / 4.0), ct = sqrt(1.0 - 0.5 / 2.25);
    double rs = pow((c - 1.5 * ct) / (c + 1.5 * ct), 2.0);
    double rp = pow((ct - 1.5 * c) / (ct + 1.5 * c), 2.0);
    (void)state;
    glint_fresnel_exact(1.0, 1.5, 1.0, &f);
    expect_near("R at normal incidence", f.r, 0.04);
    expect_near("T at normal incidence", f.t, 0.96);
    assert_false(f.tir);
    glint_fresnel_exact(1.0, 1.5, c, &f);
    expect_near("Rs at 45 deg", f.rs, rs);
    expect_near("Rp at 45 deg", f.rp, rp);
    expect_near("R at 45 deg", f.r, 0.5 * (rs + rp));
    expect_near("T at 45 deg", f.t, 1.0 - 0.5 * (rs + rp));
    expect_near("cos_t at 45 deg", f.cos_theta_t, ct);
    assert_true(f.rs > f.rp);
    glint_fresnel_exact(1.5, 1.0, 0.5, &f);
    assert_true(f.tir && f.r == 1.0 && f.t == 0.0 && f.cos_theta_t == 0.0);
    glint_fresnel_exact(1.0, 1.5, 0.0, &f);
    assert_true(f.r == 1.0 && f.t == 0.0 && !f.tir);
}

static void fresnel_r0_and_schlick(void **state)
{
    double ct;
    (void)state;
    expect_near("R0 air glass", glint_fresnel_r0(1.0, 1.5), 0.04);
    expect_near("R0 symmetric", glint_fresnel_r0(1.5, 1.0), 0.04);
    assert_true(glint_fresnel_schlick(1.0, 1.5, 1.0) == glint_fresnel_r0(1.0, 1.5));
    expect_near("Schlick at grazing", glint_fresnel_schlick(1.0, 1.5, 0.0), 1.0);
    expect_near("Schlick at cos 0.5", glint_fresnel_schlick(1.0, 1.5, 0.5),
                0.04 + 0.96 * pow(0.5, 5.0));
    /* Schlick2: entering it is Schlick; leaving it uses cos_t; under TIR 1 */
    assert_true(glint_fresnel_schlick2(1.0, 1.5, 0.3) == glint_fresnel_schlick(1.0, 1.5, 0.3));
    assert_true(glint_snell_cos_t_n(1.5, 1.0, 0.9, &ct));
    expect_near("Schlick2 on exit", glint_fresnel_schlick2(1.5, 1.0, 0.9),
                0.04 + 0.96 * pow(1.0 - ct, 5.0));
    assert_true(glint_fresnel_schlick2(1.5, 1.0, 0.5) == 1.0);
    assert_true(glint_fresnel_schlick(1.2, 1.2, 0.0) == 0.0);
    assert_true(glint_fresnel_schlick2(1.2, 1.2, 0.0) == 0.0);
}

static void beer_values(void **state)
{
    glint_vec3 t;
    (void)state;
    expect_near("T(0.5, 2)", glint_beer_transmittance(0.5, 2.0), exp(-1.0));
    expect_near("A(0.5, 2)", glint_beer_absorbance(0.5, 2.0), 1.0 - exp(-1.0));
    assert_true(glint_beer_transmittance(0.0, 5.0) == 1.0);
    assert_true(glint_beer_transmittance(2.0, 0.0) == 1.0);
    assert_true(glint_beer_absorbance(0.0, INFINITY) == 0.0);
    assert_true(glint_beer_transmittance(1.0, INFINITY) == 0.0);
    t = glint_beer_transmittance3(glint_vec3_make(1.0, 0.0, 2.0), 0.5);
    expect_near("T3 red", t.x, exp(-0.5));
    assert_true(t.y == 1.0);
    expect_near("T3 blue", t.z, exp(-1.0));
}

int main(void)
{
    const struct CMUnitTest tests[] = {
        cmocka_unit_test(snell_k_values),         cmocka_unit_test(snell_cos_t_values),
        cmocka_unit_test(snell_cos_t_two_indices), cmocka_unit_test(snell_theta_t_values),
        cmocka_unit_test(critical_angle_values),  cmocka_unit_test(reflect_values),
        cmocka_unit_test(refract_values),         cmocka_unit_test(fresnel_exact_values),
        cmocka_unit_test(fresnel_r0_and_schlick), cmocka_unit_test(beer_values),
    };
    return cmocka_run_group_tests(tests, NULL, NULL);
}
