/* glint: the dispersion models (glint/optics.h) against the published indices
 * and Abbe numbers of the catalogue glasses and against the formulas. */
#include <math.h>
#include <setjmp.h>
#include <stdarg.h>
#include <stddef.h>
#include <stdint.h>
#include <stdio.h>

#include <cmocka.h>

#include "optics/dispersion.h"

/* The data sheets give n_d to 5 decimals and V_d to 2: half a unit of the last. */
#define ND_TOL 0.5e-5
#define VD_TOL 0.5e-2
/* refractiveindex.info gives water's n_d to 4 decimals (1.3334) */
#define ND_WATER_TOL 0.5e-4

static void catalogue_matches_published_values(void **state)
{
    const struct {
        const char *name;
        double nd, vd, nd_tol;
    } glass[] = {
        {"BK7", 1.51680, 64.17, ND_TOL},        /* Schott N-BK7 */
        {"F2", 1.62004, 36.37, ND_TOL},         /* Schott F2 */
        {"fused_silica", 1.45846, 67.82, ND_TOL}, /* Malitson 1965 */
        {"water", 1.3334, 55.76, ND_WATER_TOL}, /* Daimon, Masumura 2007, 20 deg C */
    };
    size_t k;
    (void)state;
    for (k = 0; k < sizeof glass / sizeof glass[0]; k++) {
        struct glint_ior_model m;
        double nd, vd;
        assert_true(glint_ior_catalogue(glass[k].name, &m));
        nd = glint_ior_at(&m, GLINT_LAMBDA_D_UM);
        vd = glint_abbe_number(&m);
        printf("# %-12s n_d %.6f (published %.5f)  V_d %.3f (published %.2f)\n", glass[k].name,
               nd, glass[k].nd, vd, glass[k].vd);
        if (fabs(nd - glass[k].nd) > glass[k].nd_tol || fabs(vd - glass[k].vd) > VD_TOL)
            fail_msg("%s: n_d %.7f, V_d %.4f", glass[k].name, nd, vd);
        assert_true(m.n == nd);
        /* normal dispersion: blue bends more than red */
        assert_true(glint_ior_at(&m, 0.4) > glint_ior_at(&m, 0.7));
    }
}

static void unknown_glass_is_refused(void **state)
{
    struct glint_ior_model m = {.kind = GLINT_IOR_CONSTANT, .n = 7.0};
    (void)state;
    assert_false(glint_ior_catalogue("bk7", &m)); /* names are case-sensitive */
    assert_false(glint_ior_catalogue("", &m));
    assert_true(m.kind == GLINT_IOR_CONSTANT && m.n == 7.0);
}

static void cauchy_and_constant(void **state)
{
    struct glint_ior_model c = {.kind = GLINT_IOR_CAUCHY, .cauchy = {1.5, 0.004, 0.0}};
    struct glint_ior_model k = {.kind = GLINT_IOR_CONSTANT, .n = 1.5};
    struct glint_ior_model flat = {.kind = GLINT_IOR_CAUCHY, .cauchy = {1.5, 0.0, 0.0}};
    (void)state;
    struct glint_ior_model c3 = {.kind = GLINT_IOR_CAUCHY, .cauchy = {1.5, 0.004, 0.0002}};
    assert_true(fabs(glint_ior_at(&c, 0.5) - (1.5 + 0.004 / 0.25)) < 1e-15);
    /* the C term is C / lambda^4: 1.5 + 0.016 + 0.0032 at 0.5 um, summed in that
     * order as the formula (each quotient exact but 0.004 / 0.25's rounding) */
    assert_true(glint_ior_at(&c3, 0.5) == 1.5 + 0.004 / 0.25 + 0.0002 / 0.0625);
    assert_true(glint_ior_at(&k, 0.4) == 1.5 && glint_ior_at(&k, 0.7) == 1.5);
    assert_true(isinf(glint_abbe_number(&k)));
    /* B = C = 0: the constant index, exactly, at every wavelength */
    assert_true(glint_ior_at(&flat, 0.43) == 1.5 && isinf(glint_abbe_number(&flat)));
}

/* A model that claims more terms than it holds (terms past the maximum) sums
 * the GLINT_SELLMEIER_TERMS_MAX terms it holds: a fifth would read c[0] = 0.01
 * as its B (the array after b) and a C past the model's end. */
static void sellmeier_terms_past_the_maximum(void **state)
{
    struct glint_ior_model m = {.kind = GLINT_IOR_SELLMEIER,
                                .terms = GLINT_SELLMEIER_TERMS_MAX + 1,
                                .b = {0.25, 0.25, 0.25, 0.25},
                                .c = {0.01, 0.0, 0.0, 0.0}};
    struct glint_ior_model held = m;
    double l2 = 0.25, n2 = 1.0 + 0.25 * l2 / (l2 - 0.01) + 0.25 + 0.25 + 0.25;
    (void)state;
    held.terms = GLINT_SELLMEIER_TERMS_MAX;
    assert_true(glint_ior_at(&m, 0.5) == glint_ior_at(&held, 0.5));
    assert_true(glint_ior_at(&m, 0.5) == sqrt(n2));
}

static void sellmeier_pole_gives_nan(void **state)
{
    /* n^2 = 1 + l^2 / (l^2 - 0.3) is 1 + 0.2 / (0.2 - 0.3) = -1 at l^2 = 0.2 */
    struct glint_ior_model m = {.kind = GLINT_IOR_SELLMEIER, .terms = 1, .b = {1.0}, .c = {0.3}};
    (void)state;
    assert_true(isnan(glint_ior_at(&m, sqrt(0.2))));
    assert_true(glint_ior_at(&m, 1.0) > 1.0);
}

int main(void)
{
    const struct CMUnitTest tests[] = {
        cmocka_unit_test(catalogue_matches_published_values),
        cmocka_unit_test(unknown_glass_is_refused),
        cmocka_unit_test(cauchy_and_constant),
        cmocka_unit_test(sellmeier_pole_gives_nan),
        cmocka_unit_test(sellmeier_terms_past_the_maximum),
    };
    return cmocka_run_group_tests(tests, NULL, NULL);
}
