/* glint validation (f): the checkers can fail. A deliberately naive optics
 * implementation, kept here only (naive k = 1 - eta^2 (1 - c^2), the usual
 * sin-based eta formula for Fresnel, T = 1 - R, absorbance 1 - exp(-x)), is fed
 * to the SAME checker functions the suites use; each checker must report the
 * failures that the naive forms are known to have (HARD_CASES.md). */
#include <math.h>
#include <setjmp.h>
#include <stdarg.h>
#include <stddef.h>
#include <stdint.h>
#include <stdlib.h>

#include <cmocka.h>

#include "checker.h"

/* A tenth of each sweep: the naive forms fail on whole regions (near grazing,
 * near the critical angle, index matched), not on isolated samples. */
#define NAIVE_DENSITY 0.1

static double naive_k(double eta, double c)
{
    return 1.0 - eta * eta * (1.0 - c * c);
}

static bool naive_cos_t(double eta, double c, double *cos_t)
{
    double k = naive_k(eta, c);
    if (k < 0.0) {
        *cos_t = 0.0;
        return false;
    }
    *cos_t = sqrt(k);
    return true;
}

static bool naive_theta_t(double n_i, double n_t, double theta_i, double *theta_t)
{
    double x = n_i / n_t * sin(theta_i);
    if (x > 1.0) return false;
    *theta_t = asin(x);
    return true;
}

static bool naive_critical(double n_i, double n_t, double *theta_c)
{
    if (n_i <= n_t) return false;
    *theta_c = asin(n_t / n_i);
    return true;
}

static bool naive_refract(glint_vec3 d, glint_vec3 n, double eta, glint_vec3 *t, double *ct)
{
    double c = -glint_vec3_dot(d, n), k = naive_k(eta, c);
    if (k < 0.0) return false;
    *t = glint_vec3_madd(glint_vec3_scale(d, eta), n, eta * c - sqrt(k));
    if (ct) *ct = sqrt(k);
    return true;
}

/* the two-index forms through the rounded eta, as a hasty port would write them */
static bool naive_cos_t_n(double n_i, double n_t, double c, double *cos_t)
{
    return naive_cos_t(n_i / n_t, c, cos_t);
}

static bool naive_refract_n(glint_vec3 d, glint_vec3 n, double n_i, double n_t, glint_vec3 *t,
                            double *ct)
{
    return naive_refract(d, n, n_i / n_t, t, ct);
}

static glint_vec3 naive_reflect(glint_vec3 d, glint_vec3 n)
{
    return glint_vec3_sub(d, glint_vec3_scale(n, 2.0 * glint_vec3_dot(d, n)));
}

/* the usual eta formula: sin_t = eta sin_i with sin_i = sqrt(1 - c^2), T = 1 - R */
static void naive_fresnel(double n_i, double n_t, double c, struct glint_fresnel *out)
{
    double eta = n_i / n_t, sin_t = eta * sqrt(1.0 - c * c), ct, qs, qp;
    if (sin_t > 1.0) {
        out->rs = out->rp = out->r = 1.0;
        out->t = 0.0;
        out->cos_theta_t = 0.0;
        out->tir = true;
        return;
    }
    ct = sqrt(1.0 - sin_t * sin_t);
    qs = (n_i * c - n_t * ct) / (n_i * c + n_t * ct);
    qp = (n_i * ct - n_t * c) / (n_i * ct + n_t * c);
    out->rs = qs * qs;
    out->rp = qp * qp;
    out->r = 0.5 * (out->rs + out->rp);
    out->t = 1.0 - out->r;
    out->cos_theta_t = ct;
    out->tir = false;
}

static double naive_r0(double n_i, double n_t)
{
    double q = (n_i - n_t) / (n_i + n_t);
    return q * q;
}

static double naive_schlick(double n_i, double n_t, double c)
{
    double r0 = naive_r0(n_i, n_t);
    return r0 + (1.0 - r0) * pow(1.0 - c, 5.0);
}

static double naive_schlick2(double n_i, double n_t, double c)
{
    double ct;
    if (n_i <= n_t) return naive_schlick(n_i, n_t, c);
    if (!naive_cos_t(n_i / n_t, c, &ct)) return 1.0;
    return naive_schlick(n_i, n_t, ct);
}

static double naive_beer_t(double sigma, double d)
{
    return exp(-sigma * d);
}

static double naive_beer_a(double sigma, double d)
{
    return 1.0 - exp(-sigma * d);
}

static glint_vec3 naive_beer_t3(glint_vec3 s, double d)
{
    return glint_vec3_make(naive_beer_t(s.x, d), naive_beer_t(s.y, d), naive_beer_t(s.z, d));
}

static const struct glint_optics_impl naive = {
    "naive", naive_k, naive_cos_t, naive_cos_t_n, naive_theta_t, naive_critical,
    naive_refract, naive_refract_n, naive_reflect, naive_fresnel, naive_r0, naive_schlick, naive_schlick2, naive_beer_t, naive_beer_a,
    naive_beer_t3,
};

static struct glint_val_table table;

static void run(glint_val_checker check, const char *suite)
{
    struct glint_val_opts o = {NAIVE_DENSITY, NULL};
    glint_val_table_init(&table, suite);
    check(&naive, &table, &o);
    glint_val_table_print(&table, stdout);
}

static void expect_fail(const char *prefix)
{
    const struct glint_val_row *r = glint_val_table_find(&table, prefix);
    if (r == NULL) {
        print_error("no check named '%s...' in suite %s\n", prefix, table.suite);
        fail();
        return;
    }
    if (glint_val_row_pass(r)) {
        print_error("suite %s: check '%s' passed the naive implementation (worst %.5g)\n",
                    table.suite, r->check, r->worst);
        fail();
    }
}

static void fresnel_checker_fails(void **state)
{
    (void)state;
    run(glint_val_check_fresnel, "fresnel (naive)");
    expect_fail("T vs MPFR");         /* T = 1 - R near grazing and critical */
    expect_fail("cos_t vs MPFR");     /* naive k near the critical angle */
    expect_fail("TIR exactly");       /* naive k misses TIR (H1) */
    expect_fail("index matched");     /* H5: R = 1 at c = 1e-9, NaN at 0 */
    expect_fail("Rp = 0 at Brewster"); /* double difference */
    expect_fail("no NaN");            /* 0/0 at grazing incidence, index matched */
    expect_fail("snell_cos_t_n cos_t vs MPFR"); /* the rounded eta, the naive k */
    expect_fail("snell_cos_t_n TIR exactly");
}

static void critical_checker_fails(void **state)
{
    (void)state;
    run(glint_val_check_critical, "critical (naive)");
    expect_fail("TIR classification at cos_c");
    expect_fail("sign of snell_k");
}

static void snell_checker_fails(void **state)
{
    (void)state;
    run(glint_val_check_snell, "snell (naive)");
    expect_fail("TIR exactly"); /* the rounded eta moves the TIR boundary */
    /* a refraction through the rounded eta disagrees with Fresnel about TIR */
    expect_fail("refract_n TIR exactly where fresnel_exact");
}

static void beer_checker_fails(void **state)
{
    (void)state;
    run(glint_val_check_beer, "beer (naive)");
    expect_fail("absorbance vs MPFR"); /* 1 - exp(-x) at tiny depths */
    expect_fail("H11:");
    expect_fail("transmittance vs MPFR"); /* the rounding of c x, times x */
}

static void schlick_checker_fails(void **state)
{
    (void)state;
    run(glint_val_check_schlick, "schlick (naive)");
    expect_fail("index matched"); /* (1 - c)^5 where there is no interface */
}

int main(void)
{
    const struct CMUnitTest tests[] = {
        cmocka_unit_test(fresnel_checker_fails), cmocka_unit_test(critical_checker_fails),
        cmocka_unit_test(snell_checker_fails),   cmocka_unit_test(beer_checker_fails),
        cmocka_unit_test(schlick_checker_fails),
    };
    return cmocka_run_group_tests(tests, NULL, NULL);
}
