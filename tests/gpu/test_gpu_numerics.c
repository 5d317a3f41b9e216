/* The GLSL back end's arithmetic on Mesa, measured against the C library:
 *   - the fp64 shader's own exp and pow (GLSL has none for doubles) against libm,
 *     over Beer's and Phong's ranges: within GLINT_GPU_MATH_MAX_ULPS;
 *   - whether Mesa contracts a*b + c into one fma without `precise` (printed; the
 *     `precise` form must round twice: asserted), and whether fma() of doubles is
 *     fused (printed: on llvmpipe it is not, so glsl_common.glsl splits products);
 *   - sqrt's rounding in double (asserted correctly rounded, as the C tracer's) and
 *     in float (printed: how many results differ from the correctly rounded one).
 * Exit 77 (skip) where OpenGL 4.5 is not available. */
#include <float.h>
#include <math.h>
#include <stdint.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

#include "gpu/egl.h"
#include "gpu/glsl_gen.h"
#include "gpu/glsl_layout.h"

/* exp(-x) and log(x) reach 1-2 ulps with 17 Taylor terms and the atanh series
 * (glsl_fp64.glsl); pow = exp(y log x) turns log's error into a relative error of
 * y |log x| 2 ulps, 14 ulps for the values a pixel can show (pow above
 * GLINT_GPU_POW_VISIBLE: y |log x| < 7; 15 measured): 32 ulps bounds those... */
#define GLINT_GPU_MATH_MAX_ULPS 32.0
/* ... and below 2^-10 (under a quarter of an 8-bit step even at ks = 1) pow is held
 * to an absolute error of GLINT_GPU_POW_ABS: there the relative error grows to
 * ~800 ulps at pow = 1e-237, which no pixel can show. */
#define GLINT_GPU_POW_VISIBLE 0x1p-10
#define GLINT_GPU_POW_ABS 1e-15

#define N 4096       /* inputs per function */
#define OUTS 8       /* results per input */
#define WIDTH 128
#define HEIGHT 172   /* WIDTH * HEIGHT * 3 floats hold N * OUTS doubles (2 floats each) */

static const char *shader_main =
    "void put(int i, int k, double v)\n"
    "{\n"
    "    uvec2 u = unpackDouble2x32(v);\n"
    "    img[2 * (i * 8 + k)] = uintBitsToFloat(u.x);\n"
    "    img[2 * (i * 8 + k) + 1] = uintBitsToFloat(u.y);\n"
    "}\n"
    "void main()\n"
    "{\n"
    "    int i = int(gl_GlobalInvocationID.y + uint(glint_origin.y)) * 128 +\n"
    "            int(gl_GlobalInvocationID.x);\n"
    "    if (i >= 4096) return;\n"
    "    double a = sc[4 * i], b = sc[4 * i + 1], c = sc[4 * i + 2], h = sc[4 * i + 3];\n"
    "    put(i, 0, glint_exp(-a));\n"
    "    put(i, 1, glint_pow(b, h));\n"
    "    double plain = a * b + c;\n"
    "    put(i, 2, plain);\n"
    "    precise double twice = a * b + c;\n"
    "    put(i, 3, twice);\n"
    "    precise double fused = fma(a, b, c);\n"
    "    put(i, 4, fused);\n"
    "    put(i, 5, sqrt(b));\n"
    "    put(i, 6, double(sqrt(float(b))));\n"
    "    float fa = float(a), fb = float(b), fc = float(c);\n"
    "    float fplain = fa * fb + fc;\n"
    "    put(i, 7, double(fplain));\n"
    "}\n";

/* |got - want| in ulps of want; two subnormals (or zeros) count as equal: Mesa
 * flushes subnormals to 0, and a value below 1e-308 weighs nothing in a pixel */
static double ulps(double got, double want)
{
    double u = nextafter(fabs(want), INFINITY) - fabs(want);
    if (fabs(want) < DBL_MIN && fabs(got) < DBL_MIN) return 0.0;
    if (got == want) return 0.0;
    return fabs(got - want) / u;
}

/* Inputs: a in [0, 40] (Beer's optical depths), b in (0, 1] (Phong's R.V), c chosen
 * so that a*b + c cancels (fma and two roundings differ there), h a shininess. */
static void inputs(double *in)
{
    static const double shininess[] = {1, 5, 20, 50, 200, 1000};
    int i;
    srand(12345);
    for (i = 0; i < N; i++) {
        double a = 40.0 * (double)rand() / RAND_MAX;
        double b = ((double)rand() + 1.0) / ((double)RAND_MAX + 1.0);
        in[4 * i] = a;
        in[4 * i + 1] = b;
        in[4 * i + 2] = -(a * b) * (1.0 + 1e-9 * (double)(i % 7));
        in[4 * i + 3] = shininess[i % 6];
    }
}

static int check(const double *in, const double *out)
{
    double max_exp = 0, max_pow = 0;
    int contracted = 0, fma_wrong = 0, twice_wrong = 0, dsqrt_wrong = 0, fsqrt_wrong = 0;
    int fcontracted = 0, differ = 0, i, worst = 0, pow_abs_bad = 0;
    for (i = 0; i < N; i++) {
        const double *o = out + OUTS * i;
        double a = in[4 * i], b = in[4 * i + 1], c = in[4 * i + 2], h = in[4 * i + 3];
        volatile double p = a * b; /* rounded: -ffp-contract=off */
        double twice = p + c, fused = fma(a, b, c);
        float fa = (float)a, fb = (float)b, fc = (float)c;
        volatile float fp = fa * fb;
        float ftwice = fp + fc, ffused = fmaf(fa, fb, fc);
        double want = pow(b, h), e = ulps(o[0], exp(-a)), w = ulps(o[1], want);
        if (want < GLINT_GPU_POW_VISIBLE) {
            w = 0.0;
            if (fabs(o[1] - want) > GLINT_GPU_POW_ABS) pow_abs_bad++;
        }
        if (e > max_exp) max_exp = e;
        if (w > max_pow) {
            max_pow = w;
            worst = i;
        }
        if (twice != fused) {
            differ++;
            if (o[2] == fused) contracted++;
        }
        if ((double)ftwice != (double)ffused && o[7] == (double)ffused) fcontracted++;
        if (o[3] != twice) twice_wrong++;
        if (o[4] != fused) fma_wrong++;
        if (o[5] != sqrt(b)) dsqrt_wrong++;
        if (o[6] != (double)sqrtf(fb)) fsqrt_wrong++;
    }
    printf("fp64 exp(-x), x in [0, 40]: max %.2f ulps against libm\n", max_exp);
    printf("fp64 pow(x, h), x in (0, 1], h 1..1000: %d values below 2^-10 off by more than "
           "%g\n", pow_abs_bad, GLINT_GPU_POW_ABS);
    printf("fp64 pow(x, h) above 2^-10: max %.2f ulps against libm (pow(%.17g, "
           "%g) = %.17g, libm %.17g)\n", max_pow, in[4 * worst + 1], in[4 * worst + 3],
           out[OUTS * worst + 1], pow(in[4 * worst + 1], in[4 * worst + 3]));
    printf("a*b + c without precise: %d of the %d inputs where fma and two roundings differ "
           "gave the fma (double); float: %d contracted\n", contracted, differ, fcontracted);
    printf("precise a*b + c rounded twice: %d wrong; fma() of doubles: %d of %d not the "
           "fused result\n", twice_wrong, fma_wrong, N);
    printf("sqrt: double %d of %d not correctly rounded, float %d of %d\n", dsqrt_wrong, N,
           fsqrt_wrong, N);
    if (max_exp > GLINT_GPU_MATH_MAX_ULPS || max_pow > GLINT_GPU_MATH_MAX_ULPS || pow_abs_bad) {
        printf("FAIL: the fp64 exp or pow is beyond %.0f ulps\n", GLINT_GPU_MATH_MAX_ULPS);
        return 1;
    }
    if (differ == 0 || twice_wrong || dsqrt_wrong) {
        printf("FAIL: precise a*b + c or double sqrt do not compute what C does\n");
        return 1;
    }
    return 0;
}

static int run(struct glint_gpu_gl *gl, const double *in, double *out)
{
    struct glint_gpu_glsl_opts opt = {0, GLINT_GPU_FP64, GLINT_GPU_ITERATIVE};
    struct glint_gpu_run r;
    struct glint_error err;
    uint32_t counters[GLINT_GPU_COUNTER_COUNT] = {0};
    float *rgb = calloc((size_t)WIDTH * HEIGHT * 3, sizeof *rgb);
    char *pre = NULL, *src;
    size_t len;
    int rc = 1;
    glint_error_clear(&err);
    if (rgb == NULL || glint_gpu_glsl_preamble(&opt, &pre, &len, &err) != GLINT_OK) goto done;
    src = malloc(len + strlen(shader_main) + 1);
    if (src == NULL) goto done;
    memcpy(src, pre, len);
    strcpy(src + len, shader_main);
    memset(&r, 0, sizeof r);
    r.shader = src;
    r.scene = in;
    r.scene_bytes = 4 * N * sizeof(double);
    r.width = WIDTH;
    r.height = HEIGHT;
    r.rgb = rgb;
    r.counters = counters;
    r.counter_count = GLINT_GPU_COUNTER_COUNT;
    r.timeout_s = 300;
    if (glint_gpu_gl_run(gl, &r, &err) != GLINT_OK) {
        printf("FAIL: %s\n", err.message);
    } else {
        memcpy(out, rgb, (size_t)N * OUTS * sizeof(double));
        rc = 0;
    }
    free(src);
done:
    free(pre);
    free(rgb);
    return rc;
}

int main(void)
{
    struct glint_gpu_gl *gl = NULL;
    struct glint_error err;
    static double in[4 * N], out[N * OUTS];
    int rc;
    const char *san = getenv("GLINT_SANITIZE");
    if (san && strcmp(san, "ON") == 0) {
        printf("SKIP: the GL-running tests do not run under the sanitizers (tests/gpu/tests.cmake)\n");
        return 77;
    }
    glint_error_clear(&err);
    if (glint_gpu_gl_open(&gl, &err) != GLINT_OK) {
        printf("SKIP: %s\n", err.message);
        return 77;
    }
    printf("%s\n", glint_gpu_gl_describe(gl));
    inputs(in);
    rc = run(gl, in, out);
    if (rc == 0) rc = check(in, out);
    glint_gpu_gl_close(gl);
    if (rc == 0) printf("PASS\n");
    return rc;
}
