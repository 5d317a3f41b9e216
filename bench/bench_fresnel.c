/* glint benchmark: cost and accuracy of the Fresnel functions (src/optics/fresnel.h)
 * against a naive textbook exact Fresnel, with every result checked against the
 * MPFR reference of validation/ref_mpfr.h.
 *
 * Two regions, where the approximations and the naive form break down:
 *   grazing   entering 1 -> 1.5, cos_i log-spaced in [1e-12, 1e-2]
 *   critical  leaving 1.5 -> 1, cos_i = cos_c (1 + delta), delta log-spaced in
 *             [1e-15, 1e-3] (just on the transmitting side of the critical angle)
 * Output: CSV on stdout, one row per function and region:
 *   function,region,ns_per_eval_median,ns_per_eval_min,ns_per_eval_max,max_abs_err_r,max_rel_err_t
 * where T is the function's own transmittance (direct for the compensated exact
 * form, 1 - R otherwise). Times: median of RUNS runs of REPS passes over the inputs. */
#define _POSIX_C_SOURCE 200809L
#include <math.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>
#include <time.h>

#include "optics/fresnel.h"
#include "ref_mpfr.h"

#define INPUTS 4096
#define RUNS 7
/* ~4 M evaluations a run: long enough (tens of ms) that timer resolution and
 * scheduling noise are below 1 %, short enough for the whole benchmark to take
 * seconds. */
#define REPS 1000

struct input {
    double n_i, n_t, c;
    struct glint_ref r, t;
};

/* Textbook exact Fresnel (course notes, no compensation): cos_t from
 * 1 - eta^2 (1 - c^2), then the two reflectances. Loses every digit of cos_t at
 * the critical angle and of T = 1 - R near grazing. */
static double naive_exact(double n_i, double n_t, double c, double *t)
{
    double eta = n_i / n_t;
    double k = 1.0 - eta * eta * (1.0 - c * c);
    double ct, rs, rp;
    if (k < 0.0) {
        *t = 0.0;
        return 1.0;
    }
    ct = sqrt(k);
    rs = (n_i * c - n_t * ct) / (n_i * c + n_t * ct);
    rp = (n_t * c - n_i * ct) / (n_t * c + n_i * ct);
    *t = 1.0 - 0.5 * (rs * rs + rp * rp);
    return 0.5 * (rs * rs + rp * rp);
}

enum fn { FN_EXACT, FN_NAIVE, FN_SCHLICK, FN_SCHLICK2, FN_COUNT };
static const char *const fn_names[FN_COUNT] = {"exact_compensated", "exact_naive", "schlick",
                                               "schlick2"};

static double eval(enum fn f, double n_i, double n_t, double c, double *t)
{
    struct glint_fresnel fr;
    double r;
    switch (f) {
    case FN_EXACT:
        glint_fresnel_exact(n_i, n_t, c, &fr);
        *t = fr.t;
        return fr.r;
    case FN_NAIVE: return naive_exact(n_i, n_t, c, t);
    case FN_SCHLICK: r = glint_fresnel_schlick(n_i, n_t, c); break;
    case FN_SCHLICK2: r = glint_fresnel_schlick2(n_i, n_t, c); break;
    default: r = 0.0; break;
    }
    *t = 1.0 - r;
    return r;
}

static double now(void)
{
    struct timespec ts;
    clock_gettime(CLOCK_MONOTONIC, &ts);
    return (double)ts.tv_sec + 1e-9 * (double)ts.tv_nsec;
}

static int cmp(const void *a, const void *b)
{
    double x = *(const double *)a, y = *(const double *)b;
    return (x > y) - (x < y);
}

static volatile double g_sink;

static void run(const char *region, const struct input *in)
{
    int f, k, rep, r;
    for (f = 0; f < FN_COUNT; f++) {
        double times[RUNS], max_abs_r = 0.0, max_rel_t = 0.0;
        for (k = 0; k < INPUTS; k++) {
            double t, rr = eval((enum fn)f, in[k].n_i, in[k].n_t, in[k].c, &t);
            double ref_r = in[k].r.hi + in[k].r.lo, ref_t = in[k].t.hi + in[k].t.lo;
            double er = fabs(rr - in[k].r.hi - in[k].r.lo);
            double et = ref_t > 0.0 ? fabs(t - in[k].t.hi - in[k].t.lo) / ref_t : fabs(t);
            (void)ref_r;
            if (!(er <= max_abs_r)) max_abs_r = er; /* NaN propagates as the worst */
            if (!(et <= max_rel_t)) max_rel_t = et;
        }
        for (r = 0; r < RUNS; r++) {
            double t0 = now(), sum = 0.0;
            for (rep = 0; rep < REPS; rep++)
                for (k = 0; k < INPUTS; k++) {
                    double t;
                    sum += eval((enum fn)f, in[k].n_i, in[k].n_t, in[k].c, &t) + t;
                }
            times[r] = (now() - t0) * 1e9 / ((double)REPS * INPUTS);
            g_sink = sum;
        }
        qsort(times, RUNS, sizeof times[0], cmp);
        printf("%s,%s,%.17g,%.17g,%.17g,%.17g,%.17g\n", fn_names[f], region, times[RUNS / 2],
               times[0], times[RUNS - 1], max_abs_r, max_rel_t);
        fflush(stdout);
    }
}

static void fill(struct input *in, double n_i, double n_t, double c)
{
    struct glint_ref_fresnel ref;
    in->n_i = n_i;
    in->n_t = n_t;
    in->c = c;
    glint_ref_fresnel(n_i, n_t, c, &ref);
    in->r = ref.r;
    in->t = ref.t;
}

int main(void)
{
    static struct input in[INPUTS];
    struct glint_ref theta_c, cos_c;
    int k;
    printf("function,region,ns_per_eval_median,ns_per_eval_min,ns_per_eval_max,max_abs_err_r,"
           "max_rel_err_t\n");
    for (k = 0; k < INPUTS; k++)
        fill(&in[k], 1.0, 1.5, pow(10.0, -12.0 + 10.0 * k / (INPUTS - 1.0)));
    run("grazing", in);
    glint_ref_critical(1.5, 1.0, &theta_c, &cos_c);
    for (k = 0; k < INPUTS; k++)
        fill(&in[k], 1.5, 1.0, cos_c.hi * (1.0 + pow(10.0, -15.0 + 12.0 * k / (INPUTS - 1.0))));
    run("critical", in);
    return 0;
}
