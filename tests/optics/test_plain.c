/* glint: the textbook forms of render.arithmetic: plain (snell.c, fresnel.c),
 * against the MPFR references of validation/. They must be the textbook
 * formulas: accurate away from the critical angle, and losing digits (and
 * wrong TIR decisions) next to it, where the compensated forms keep every bit. */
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

/* Away from the critical angle (cos_t >= 0.1) the textbook cos_t carries a few
 * roundings amplified by at most 1 / cos_t^2 = 100: 1e-13 relative holds. */
#define PLAIN_FAR_REL_TOL 1e-13

/* Next to the critical angle the cancellation in 1 - eta^2 sin^2 costs about
 * 1 / cos_t^2 ulps: at cos_t ~ 1e-6 that is ~1e12 ulps; asking for 1e6 leaves
 * a huge margin and still fails for any compensated form (<= 1 ulp). */
#define PLAIN_NEAR_ULPS_MIN 1e6

/* Reflectances are checked absolutely: R_p vanishes at Brewster's angle. */
#define PLAIN_R_ABS_TOL 1e-14

static void plain_cos_t_far_from_critical(void **state)
{
    int k;
    (void)state;
    for (k = 0; k <= 1000; k++) {
        double c = 0.1 + 0.9 * (double)k / 1000.0, ct;
        struct glint_ref_fresnel ref;
        struct glint_fresnel f;
        glint_ref_fresnel(1.0, 1.5, c, &ref);
        assert_true(glint_snell_cos_t_plain(1.0, 1.5, c, &ct));
        assert_true(fabs(ct - ref.cos_t.hi) <= PLAIN_FAR_REL_TOL * ref.cos_t.hi);
        glint_fresnel_exact_plain(1.0, 1.5, c, &f);
        assert_false(f.tir);
        assert_true(fabs(f.r - ref.r.hi) <= PLAIN_R_ABS_TOL);
        assert_true(fabs(f.rs - ref.rs.hi) <= PLAIN_R_ABS_TOL);
        assert_true(fabs(f.rp - ref.rp.hi) <= PLAIN_R_ABS_TOL);
    }
}

/* cos_i just above the critical cosine of glass to air: the plain cos_t is off
 * by a million ulps or more somewhere, the compensated one by at most one. */
static void plain_cos_t_loses_digits_near_critical(void **state)
{
    double cos_c, worst_plain = 0.0, worst_comp = 0.0;
    int k, wrong_tir = 0;
    (void)state;
    assert_true(glint_critical_cos(1.5, 1.0, &cos_c));
    for (k = 1; k <= 2000; k++) {
        double c = cos_c + (double)k * 1e-13, ct_plain, ct_comp;
        struct glint_ref_fresnel ref;
        bool ok_plain = glint_snell_cos_t_plain(1.5, 1.0, c, &ct_plain);
        bool ok_comp = glint_snell_cos_t_n(1.5, 1.0, c, &ct_comp);
        glint_ref_fresnel(1.5, 1.0, c, &ref);
        assert_true(ok_comp == (ref.k_sign > 0));
        if (ok_plain != (ref.k_sign > 0)) wrong_tir++;
        if (ref.k_sign <= 0) continue;
        if (ok_plain) worst_plain = fmax(worst_plain, glint_ref_ulps(ct_plain, ref.cos_t, 0.0));
        worst_comp = fmax(worst_comp, glint_ref_ulps(ct_comp, ref.cos_t, 0.0));
    }
    print_message("near critical: plain %.3g ulps, compensated %.3g ulps, %d wrong TIR\n",
                  worst_plain, worst_comp, wrong_tir);
    assert_true(worst_plain >= PLAIN_NEAR_ULPS_MIN);
    assert_true(worst_comp <= 1.0);
}

/* Both forms agree on the index-matched shortcut and on TIR far past critical. */
static void plain_shortcuts(void **state)
{
    struct glint_fresnel f;
    glint_vec3 d = glint_vec3_make(0.6, -0.8, 0.0), n = glint_vec3_make(0.0, 1.0, 0.0), t;
    double ct;
    (void)state;
    assert_true(glint_refract_plain(d, n, 1.33, 1.33, &t, &ct));
    assert_true(t.x == d.x && t.y == d.y && t.z == d.z);
    glint_fresnel_exact_plain(1.5, 1.0, 0.2, &f);
    assert_true(f.tir && f.r == 1.0 && f.t == 0.0);
    d = glint_vec3_make(0.8, -0.6, 0.0);
    assert_false(glint_refract_plain(d, n, 1.5, 1.0, &t, &ct)); /* 1.5 sin = 1.2 > 1 */
    assert_true(glint_fresnel_schlick2_plain(1.5, 1.0, 0.2) == 1.0);
    assert_true(glint_fresnel_schlick2_plain(1.0, 1.5, 0.3) ==
                glint_fresnel_schlick(1.0, 1.5, 0.3));
}

int main(void)
{
    const struct CMUnitTest tests[] = {
        cmocka_unit_test(plain_cos_t_far_from_critical),
        cmocka_unit_test(plain_cos_t_loses_digits_near_critical),
        cmocka_unit_test(plain_shortcuts),
    };
    return cmocka_run_group_tests(tests, NULL, NULL);
}
