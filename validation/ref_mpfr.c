/* glint validation: MPFR references. See ref_mpfr.h. */
#include "ref_mpfr.h"

#include <float.h>
#include <math.h>
#include <mpfr.h>

static bool ready = false;
static mpfr_t w[12];
static mpfr_t wa[3]; /* angle work variables, GLINT_REF_ANGLE_PRECISION bits */

static void init(void)
{
    int i;
    if (ready) return;
    for (i = 0; i < 12; i++) mpfr_init2(w[i], GLINT_REF_PRECISION);
    for (i = 0; i < 3; i++) mpfr_init2(wa[i], GLINT_REF_ANGLE_PRECISION);
    ready = true;
}

static struct glint_ref to_ref(mpfr_t x)
{
    struct glint_ref r;
    r.hi = mpfr_get_d(x, MPFR_RNDN);
    if (!isfinite(r.hi)) {
        r.lo = 0.0;
        return r;
    }
    mpfr_sub_d(w[11], x, r.hi, MPFR_RNDN);
    r.lo = mpfr_get_d(w[11], MPFR_RNDN);
    return r;
}

static struct glint_ref ref_d(double v)
{
    struct glint_ref r = {v, 0.0};
    return r;
}

/* rs or t of a pair: x = x1 x2, y = y1 y2 (mpfr). r = ((x-y)/(x+y))^2, t = 4xy/(x+y)^2 */
static void pair(mpfr_t x, mpfr_t y, mpfr_t r, mpfr_t t)
{
    mpfr_add(w[8], x, y, MPFR_RNDN);
    mpfr_sqr(w[8], w[8], MPFR_RNDN);
    mpfr_sub(w[9], x, y, MPFR_RNDN);
    mpfr_sqr(w[9], w[9], MPFR_RNDN);
    mpfr_div(r, w[9], w[8], MPFR_RNDN);
    mpfr_mul(w[9], x, y, MPFR_RNDN);
    mpfr_mul_ui(w[9], w[9], 4, MPFR_RNDN);
    mpfr_div(t, w[9], w[8], MPFR_RNDN);
}

void glint_ref_fresnel(double n_i, double n_t, double cos_i, struct glint_ref_fresnel *out)
{
    mpfr_t *ni = &w[0], *nt = &w[1], *c = &w[2], *k = &w[3], *ct = &w[4];
    init();
    mpfr_set_d(*ni, n_i, MPFR_RNDN);
    mpfr_set_d(*nt, n_t, MPFR_RNDN);
    mpfr_set_d(*c, cos_i, MPFR_RNDN);
    /* N = n_t^2 - n_i^2 (1 - c^2), k = N / n_t^2 */
    mpfr_sqr(w[5], *c, MPFR_RNDN);
    mpfr_ui_sub(w[5], 1, w[5], MPFR_RNDN);
    mpfr_sqr(w[6], *ni, MPFR_RNDN);
    mpfr_mul(w[5], w[5], w[6], MPFR_RNDN);
    mpfr_sqr(w[6], *nt, MPFR_RNDN);
    mpfr_sub(*k, w[6], w[5], MPFR_RNDN);
    out->k_sign = mpfr_sgn(*k);
    mpfr_div(*k, *k, w[6], MPFR_RNDN);
    out->k = mpfr_get_d(*k, MPFR_RNDN);
    if (n_i == n_t) {
        /* no interface */
        out->cos_t = ref_d(cos_i);
        out->rs = out->rp = out->r = ref_d(0.0);
        out->t = ref_d(1.0);
        return;
    }
    if (out->k_sign < 0) {
        out->cos_t = ref_d(0.0);
        out->rs = out->rp = out->r = ref_d(1.0);
        out->t = ref_d(0.0);
        return;
    }
    mpfr_sqrt(*ct, *k, MPFR_RNDN);
    out->cos_t = to_ref(*ct);
    /* s: x = n_i c, y = n_t ct */
    mpfr_mul(w[5], *ni, *c, MPFR_RNDN);
    mpfr_mul(w[6], *nt, *ct, MPFR_RNDN);
    pair(w[5], w[6], w[7], w[10]);
    out->rs = to_ref(w[7]);
    mpfr_set(*k, w[7], MPFR_RNDN);  /* keep rs */
    mpfr_set(w[2], w[10], MPFR_RNDN); /* keep ts (c no longer needed after p terms) */
    /* p: x = n_i ct, y = n_t c */
    mpfr_set_d(w[7], cos_i, MPFR_RNDN);
    mpfr_mul(w[5], *ni, *ct, MPFR_RNDN);
    mpfr_mul(w[6], *nt, w[7], MPFR_RNDN);
    pair(w[5], w[6], w[7], w[10]);
    out->rp = to_ref(w[7]);
    mpfr_add(w[7], w[7], *k, MPFR_RNDN);
    mpfr_div_2ui(w[7], w[7], 1, MPFR_RNDN);
    out->r = to_ref(w[7]);
    mpfr_add(w[10], w[10], w[2], MPFR_RNDN);
    mpfr_div_2ui(w[10], w[10], 1, MPFR_RNDN);
    out->t = to_ref(w[10]);
}

bool glint_ref_theta_t(double n_i, double n_t, double theta_i, struct glint_ref *theta_t)
{
    init();
    mpfr_set_d(wa[0], theta_i, MPFR_RNDN);
    mpfr_sin(wa[0], wa[0], MPFR_RNDN);
    mpfr_mul_d(wa[0], wa[0], n_i, MPFR_RNDN);
    mpfr_div_d(wa[0], wa[0], n_t, MPFR_RNDN);
    if (mpfr_cmp_ui(wa[0], 1) > 0) {
        theta_t->hi = theta_t->lo = 0.0;
        return false;
    }
    mpfr_asin(wa[0], wa[0], MPFR_RNDN);
    *theta_t = to_ref(wa[0]);
    return true;
}

double glint_ref_snell_residual(double n_i, double n_t, double theta_i, double theta_t)
{
    init();
    mpfr_set_d(wa[0], theta_i, MPFR_RNDN);
    mpfr_sin(wa[0], wa[0], MPFR_RNDN);
    mpfr_mul_d(wa[0], wa[0], n_i, MPFR_RNDN);
    mpfr_set_d(wa[1], theta_t, MPFR_RNDN);
    mpfr_sin(wa[1], wa[1], MPFR_RNDN);
    mpfr_mul_d(wa[1], wa[1], n_t, MPFR_RNDN);
    mpfr_sub(wa[0], wa[0], wa[1], MPFR_RNDN);
    return mpfr_get_d(wa[0], MPFR_RNDN);
}

bool glint_ref_snell(double n_i, double n_t, double theta_i, double theta_t_got,
                     struct glint_ref *theta_t, double *residual)
{
    init();
    mpfr_set_d(wa[0], theta_i, MPFR_RNDN);
    mpfr_sin(wa[0], wa[0], MPFR_RNDN);
    mpfr_mul_d(wa[0], wa[0], n_i, MPFR_RNDN); /* n_i sin theta_i */
    mpfr_set_d(wa[1], theta_t_got, MPFR_RNDN);
    mpfr_sin(wa[1], wa[1], MPFR_RNDN);
    mpfr_mul_d(wa[1], wa[1], n_t, MPFR_RNDN);
    mpfr_sub(wa[1], wa[0], wa[1], MPFR_RNDN);
    *residual = mpfr_get_d(wa[1], MPFR_RNDN);
    mpfr_div_d(wa[0], wa[0], n_t, MPFR_RNDN);
    if (mpfr_cmp_ui(wa[0], 1) > 0) {
        theta_t->hi = theta_t->lo = 0.0;
        return false;
    }
    mpfr_asin(wa[0], wa[0], MPFR_RNDN);
    *theta_t = to_ref(wa[0]);
    return true;
}

void glint_ref_critical(double n_i, double n_t, struct glint_ref *theta_c,
                        struct glint_ref *cos_c)
{
    init();
    mpfr_set_d(w[0], n_t, MPFR_RNDN);
    mpfr_div_d(w[0], w[0], n_i, MPFR_RNDN);
    mpfr_asin(w[1], w[0], MPFR_RNDN);
    *theta_c = to_ref(w[1]);
    mpfr_sqr(w[0], w[0], MPFR_RNDN);
    mpfr_ui_sub(w[0], 1, w[0], MPFR_RNDN);
    mpfr_sqrt(w[0], w[0], MPFR_RNDN);
    *cos_c = to_ref(w[0]);
}

void glint_ref_beer(double sigma, double d, struct glint_ref *t, struct glint_ref *a)
{
    init();
    mpfr_set_d(w[0], sigma, MPFR_RNDN);
    mpfr_mul_d(w[0], w[0], d, MPFR_RNDN);
    mpfr_neg(w[0], w[0], MPFR_RNDN);
    mpfr_exp(w[1], w[0], MPFR_RNDN);
    *t = to_ref(w[1]);
    mpfr_expm1(w[1], w[0], MPFR_RNDN);
    mpfr_neg(w[1], w[1], MPFR_RNDN);
    *a = to_ref(w[1]);
}

double glint_ref_ulp_of(double x)
{
    int e;
    x = fabs(x);
    if (!(x >= DBL_MIN)) return 0x1p-1074;
    if (isinf(x)) return INFINITY;
    frexp(x, &e); /* x = m 2^e, m in [0.5, 1) */
    return ldexp(1.0, e - DBL_MANT_DIG);
}

double glint_ref_ulps(double x, struct glint_ref ref, double abs_floor)
{
    double scale;
    if (isnan(x)) return INFINITY;
    if (isinf(x) || isinf(ref.hi)) return (x == ref.hi) ? 0.0 : (double)INFINITY;
    scale = fabs(ref.hi);
    if (scale < abs_floor) scale = abs_floor;
    return fabs((x - ref.hi) - ref.lo) / glint_ref_ulp_of(scale);
}

int glint_ref_k_sign_sin(double n_i, double n_t, double s)
{
    init();
    mpfr_set_d(w[0], n_i, MPFR_RNDN);
    mpfr_mul_d(w[0], w[0], s, MPFR_RNDN);
    mpfr_sqr(w[0], w[0], MPFR_RNDN);
    mpfr_set_d(w[1], n_t, MPFR_RNDN);
    mpfr_sqr(w[1], w[1], MPFR_RNDN);
    mpfr_sub(w[0], w[1], w[0], MPFR_RNDN);
    return mpfr_sgn(w[0]);
}
