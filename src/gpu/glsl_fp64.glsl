// Double exp, log and pow for the fp64 shader: GLSL has sqrt, floor, frexp and ldexp
// for doubles, but no exp, log or pow (GL_ARB_gpu_shader_fp64). Beer needs exp and
// Phong needs pow to double accuracy: ~2 ulps of the C libm over the ranges the
// tracer uses (tests/gpu: test_gpu_fp64_math).

// exp(x) = 2^k exp(r), x = k ln2 + r with |r| <= ln2 / 2 (ln2 split in two so k ln2
// is exact), exp(r) by its Taylor series to r^17 / 17! (< 2^-60 for |r| <= 0.35)
double glint_exp(double x)
{
    if (isnan(x)) return x;
    if (x > GLINT_EXP_OVERFLOW) return GLINT_INF;
    if (x < GLINT_EXP_UNDERFLOW) return 0.0lf;
    double k = floor(x * GLINT_LOG2E + 0.5lf);
    precise double r = (x - k * GLINT_LN2_HI) - k * GLINT_LN2_LO;
    precise double t = 1.0lf;
    for (int n = 17; n >= 1; n--) t = 1.0lf + (r / double(n)) * t;
    int ki = int(k), half_k = ki / 2;
    // two steps, so 2^k itself never over- or underflows before the product
    return ldexp(ldexp(t, half_k), ki - half_k);
}

// log(x) for x > 0: x = m 2^e with m in [sqrt(1/2), sqrt(2)), log(m) = 2 atanh(s),
// s = (m - 1) / (m + 1), |s| <= 0.172: the odd series to s^27 (< 2^-66)
double glint_log(double x)
{
    if (!(x > 0.0lf)) return x == 0.0lf ? -GLINT_INF : (x - x) / (x - x);
    if (isinf(x)) return x;
    int e;
    double m = frexp(x, e);
    if (m < GLINT_SQRT_HALF) {
        m = 2.0lf * m;
        e = e - 1;
    }
    precise double s = (m - 1.0lf) / (m + 1.0lf);
    precise double s2 = s * s;
    precise double t = 1.0lf / 27.0lf;
    for (int n = 25; n >= 1; n -= 2) t = 1.0lf / double(n) + s2 * t;
    precise double de = double(e);
    return de * GLINT_LN2_HI + (de * GLINT_LN2_LO + 2.0lf * s * t);
}

// pow(x, y) for x > 0 (Phong's (R.V)^h, R.V > 0): exp(y log x)
double glint_pow(double x, double y)
{
    if (y == 0.0lf) return 1.0lf;
    return glint_exp(y * glint_log(x));
}
