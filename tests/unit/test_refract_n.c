/* glint_refract_n decides total internal reflection exactly as the exact Fresnel
 * function does, so the tracer never sends a refracted ray where Fresnel says R = 1
 * (or reflects everything where Fresnel lets light through). */
#include <setjmp.h>
#include <stdarg.h>
#include <stddef.h>
#include <stdint.h>
#include <stdio.h>
#include <cmocka.h>
#include <math.h>

#include "../common/glint_test.h"
#include "optics/fresnel.h"
#include "optics/snell.h"

/* Samples per index pair around the critical angle: enough to land within a few
 * ulps of it on both sides many times (the step below is a few ulps of cos). */
#define SAMPLES 20000

static void test_tir_agrees_with_exact_fresnel(void **state)
{
    static const double indices[][2] = {{1.5, 1.0}, {1.333, 1.00029}, {2.42, 1.333},
                                        {1.6, 1.5}, {1.00029, 1.0}, {1.5, 1.333}};
    size_t k;
    int i, tir_seen = 0, pass_seen = 0;
    (void)state;
    for (k = 0; k < sizeof indices / sizeof indices[0]; k++) {
        double n_i = indices[k][0], n_t = indices[k][1], c0;
        assert_true(glint_critical_cos(n_i, n_t, &c0));
        for (i = -SAMPLES / 2; i < SAMPLES / 2; i++) {
            /* cos_i stepping through the critical cosine a few ulps at a time */
            double c = c0 + (double)i * 4.0 * ldexp(1.0, -53);
            double s = sqrt(fmax(0.0, 1.0 - c * c));
            glint_vec3 d = glint_vec3_make(s, -c, 0.0), n = glint_vec3_make(0, 1, 0), t;
            double cos_t;
            struct glint_fresnel f;
            bool ok = glint_refract_n(d, n, n_i, n_t, &t, &cos_t);
            glint_fresnel_exact(n_i, n_t, -glint_vec3_dot(d, n), &f);
            if (ok == f.tir)
                fail_msg("n %.17g -> %.17g, cos_i %.17g: refract says %s, Fresnel says %s", n_i,
                         n_t, -glint_vec3_dot(d, n), ok ? "transmit" : "TIR",
                         f.tir ? "TIR" : "transmit");
            assert_true(glint_vec3_isfinite(t));
            if (ok) {
                pass_seen++;
                glint_assert_near(glint_vec3_length(t), 1.0, 1e-6); /* ~1 near grazing exit */
            } else {
                tir_seen++;
            }
        }
    }
    assert_true(tir_seen > 0 && pass_seen > 0);
}

static void test_index_matched_is_identity(void **state)
{
    glint_vec3 d = glint_vec3_normalize(glint_vec3_make(0.3, -0.9, 0.1)), t;
    double cos_t;
    (void)state;
    assert_true(glint_refract_n(d, glint_vec3_make(0, 1, 0), 1.333, 1.333, &t, &cos_t));
    assert_memory_equal(&t, &d, sizeof d);
}

int main(void)
{
    const struct CMUnitTest tests[] = {
        cmocka_unit_test(test_tir_agrees_with_exact_fresnel),
        cmocka_unit_test(test_index_matched_is_identity),
    };
    return cmocka_run_group_tests(tests, NULL, NULL);
}
