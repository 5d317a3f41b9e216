/* glint validation (d): Schlick's approximation and Schlick2 against the exact
 * Fresnel R (256-bit reference), for every ordered pair of the notes' media and
 * for the n = 2.0 case quoted in HARD_CASES.md. The worst absolute error of each
 * curve and its angle are printed (info rows), and bounded where a bound exists. */
#include <math.h>
#include <stdio.h>
#include <string.h>

#include "checker.h"
#include "ref_mpfr.h"

/* Sweep step in theta_i: 0.005 deg, fine enough that the worst error of these
 * smooth curves is found to ~1e-6 (it sits at a maximum, so the grid error is
 * second order in the step). */
#define SCHLICK_STEP_DEG 0.005
/* Entering a medium at least 1.3 times denser (the regime of HARD_CASES: air
 * into water, glass or diamond, or water/glass into diamond), Schlick is off by
 * at most 0.0757 (vacuum -> diamond, the largest contrast); 0.08 bounds that. */
#define SCHLICK_ENTER_MAX 0.08
#define SCHLICK_HIGH_CONTRAST 1.3
/* HARD_CASES quotes "about" values to two digits: matched within 3 %. Values
 * quoted without "about" must match to half a unit of their last digit. */
#define SCHLICK_ABOUT_REL 0.03
/* Schlick2 on exit evaluates Schlick at cos_t, so its error curve is the
 * entering curve of the reverse pair sampled on another grid: the two worst
 * values agree to the curves' change over one grid step. */
#define SCHLICK2_RESTORE_TOL 1e-3

static const double PI = 3.14159265358979323846;

struct curve {
    double worst, at_deg;
};

struct pair_result {
    struct curve schlick, schlick2;
};

/* Sweeps theta_i over [0, 90] deg; counts Schlick2 identities on the way. */
static struct pair_result sweep(const struct glint_optics_impl *impl, double n1, double n2,
                                double step, long *id_bad, long *tir_bad, long *n_id,
                                FILE *csv, const char *pa, const char *pb)
{
    struct pair_result pr;
    long i, steps = (long)floor(90.0 / step + 0.5);
    memset(&pr, 0, sizeof pr);
    for (i = 0; i <= steps; i++) {
        double deg = (double)i * step, c = cos(deg * PI / 180.0);
        struct glint_ref_fresnel ref;
        double s, s2, e, e2;
        if (i == steps) c = 0.0;
        glint_ref_fresnel(n1, n2, c, &ref);
        s = impl->schlick(n1, n2, c);
        s2 = impl->schlick2(n1, n2, c);
        e = fabs(s - ref.r.hi);
        e2 = fabs(s2 - ref.r.hi);
        if (!(e <= pr.schlick.worst)) {
            pr.schlick.worst = e;
            pr.schlick.at_deg = deg;
        }
        if (!(e2 <= pr.schlick2.worst)) {
            pr.schlick2.worst = e2;
            pr.schlick2.at_deg = deg;
        }
        (*n_id)++;
        if (n1 <= n2 && s2 != s) (*id_bad)++;
        if (ref.k_sign < 0 && s2 != 1.0) (*tir_bad)++;
        if (csv && i % 20 == 0)
            fprintf(csv, "%s,%s,%.17g,%.17g,%.17g,%.17g,%.17g,%.17g\n", pa, pb, n1, n2, deg,
                    ref.r.hi, s, s2);
    }
    return pr;
}

static int near_row(struct glint_val_table *t, const char *check, double expected, double tol,
                    struct curve c, const char *pair)
{
    int row = glint_val_row_add(t, check, "absolute", GLINT_VAL_NEAR, tol, expected);
    glint_val_row_note(t, row, c.worst, "%s at %.3f deg", pair, c.at_deg);
    return row;
}

int glint_val_check_schlick(const struct glint_optics_impl *impl, struct glint_val_table *t,
                            const struct glint_val_opts *o)
{
    struct pair_result res[GLINT_VAL_MEDIA][GLINT_VAL_MEDIA];
    double step = SCHLICK_STEP_DEG / (o->density < 1.0 ? o->density : 1.0);
    long id_bad = 0, tir_bad = 0, n_id = 0;
    int a, b, enter, exit2, restore, ident, tir, r0row;
    char name[96];
    struct pair_result two_in, two_out;
    if (o->csv) fprintf(o->csv, "from,to,n1,n2,theta_i_deg,exact_r,schlick,schlick2\n");
    for (a = 0; a < GLINT_VAL_MEDIA; a++)
        for (b = 0; b < GLINT_VAL_MEDIA; b++)
            if (a != b)
                res[a][b] = sweep(impl, glint_val_media_n[a], glint_val_media_n[b], step,
                                  &id_bad, &tir_bad, &n_id, o->csv, glint_val_media_name[a],
                                  glint_val_media_name[b]);
    two_in = sweep(impl, 1.0, 2.0, step, &id_bad, &tir_bad, &n_id, o->csv, "vacuum", "n2.0");
    two_out = sweep(impl, 2.0, 1.0, step, &id_bad, &tir_bad, &n_id, o->csv, "n2.0", "vacuum");

    /* the numbers HARD_CASES quotes */
    near_row(t, "Schlick vacuum->water (HARD_CASES: about 0.060)", 0.060,
             0.060 * SCHLICK_ABOUT_REL, res[0][2].schlick, "vacuum->water");
    near_row(t, "Schlick vacuum->glass1.5 (HARD_CASES: 0.0357)", 0.0357, 0.00005,
             res[0][3].schlick, "vacuum->glass1.5");
    {
        int row = glint_val_row_add(t, "angle of that worst (HARD_CASES: near 85 deg)", "deg",
                                    GLINT_VAL_NEAR, 0.5, 85.0);
        glint_val_row_note(t, row, res[0][3].schlick.at_deg, "vacuum->glass1.5");
    }
    near_row(t, "Schlick vacuum->n2.0 (HARD_CASES: 0.044)", 0.044, 0.0005, two_in.schlick,
             "vacuum->n2.0");
    near_row(t, "Schlick vacuum->diamond (HARD_CASES: about 0.074)", 0.074,
             0.074 * SCHLICK_ABOUT_REL, res[0][5].schlick, "vacuum->diamond");
    near_row(t, "plain Schlick on exit glass1.5->vacuum (HARD_CASES: ~0.96)", 0.96, 0.005,
             res[3][0].schlick, "glass1.5->vacuum");
    {
        double tc = asin(1.0 / 1.5) * 180.0 / PI;
        int row = glint_val_row_add(t, "angle of that worst - critical angle", "deg",
                                    GLINT_VAL_AT_MOST, 0.25, 0.0);
        glint_val_row_note(t, row, fabs(res[3][0].schlick.at_deg - tc),
                           "glass1.5->vacuum at %.3f deg, critical %.3f deg",
                           res[3][0].schlick.at_deg, tc);
    }

    /* bounds */
    enter = glint_val_row_add(t, "Schlick entering, n2/n1 >= 1.3", "absolute",
                              GLINT_VAL_AT_MOST, SCHLICK_ENTER_MAX, 0.0);
    exit2 = glint_val_row_add(t, "Schlick2 exiting, n1/n2 >= 1.3", "absolute",
                              GLINT_VAL_AT_MOST, SCHLICK_ENTER_MAX, 0.0);
    restore = glint_val_row_add(t, "Schlick2 exit worst = reverse Schlick entering worst",
                                "absolute", GLINT_VAL_AT_MOST, SCHLICK2_RESTORE_TOL, 0.0);
    ident = glint_val_row_add(t, "Schlick2 == Schlick when n1 <= n2", "mismatches",
                              GLINT_VAL_AT_MOST, 0.0, 0.0);
    tir = glint_val_row_add(t, "Schlick2 == 1 under TIR", "mismatches", GLINT_VAL_AT_MOST, 0.0,
                            0.0);
    r0row = glint_val_row_add(t, "Schlick at normal incidence == R0", "mismatches",
                              GLINT_VAL_AT_MOST, 0.0, 0.0);
    /* index matched: there is no interface, so no reflection at any angle (the
     * polynomial alone would give (1 - cos)^5 near grazing incidence) */
    {
        int row = glint_val_row_add(t, "index matched: Schlick = Schlick2 = 0", "mismatches",
                                    GLINT_VAL_AT_MOST, 0.0, 0.0);
        long i;
        for (a = 0; a < GLINT_VAL_MEDIA; a++)
            for (i = 0; i <= 900; i++) {
                double n = glint_val_media_n[a], c = cos((double)i * 0.1 * PI / 180.0);
                if (i == 900) c = 0.0;
                glint_val_row_note(t, row,
                                   !(impl->schlick(n, n, c) == 0.0 &&
                                     impl->schlick2(n, n, c) == 0.0),
                                   "%s->%s cos_i=%.17g", glint_val_media_name[a],
                                   glint_val_media_name[a], c);
            }
    }
    for (a = 0; a < GLINT_VAL_MEDIA; a++) {
        for (b = 0; b < GLINT_VAL_MEDIA; b++) {
            double n1 = glint_val_media_n[a], n2 = glint_val_media_n[b];
            const char *pa = glint_val_media_name[a], *pb = glint_val_media_name[b];
            if (a == b) continue;
            if (n2 / n1 >= SCHLICK_HIGH_CONTRAST)
                glint_val_row_note(t, enter, res[a][b].schlick.worst, "%s->%s at %.3f deg", pa,
                                   pb, res[a][b].schlick.at_deg);
            if (n1 / n2 >= SCHLICK_HIGH_CONTRAST)
                glint_val_row_note(t, exit2, res[a][b].schlick2.worst, "%s->%s at %.3f deg",
                                   pa, pb, res[a][b].schlick2.at_deg);
            if (n1 > n2)
                glint_val_row_note(t, restore,
                                   fabs(res[a][b].schlick2.worst - res[b][a].schlick.worst),
                                   "%s->%s: %.5f vs %.5f", pa, pb, res[a][b].schlick2.worst,
                                   res[b][a].schlick.worst);
            glint_val_row_note(t, r0row, impl->schlick(n1, n2, 1.0) != impl->fresnel_r0(n1, n2),
                               "%s->%s", pa, pb);
        }
    }
    glint_val_row_note(t, exit2, two_out.schlick2.worst, "n2.0->vacuum at %.3f deg",
                       two_out.schlick2.at_deg);
    glint_val_row_note(t, enter, two_in.schlick.worst, "vacuum->n2.0 at %.3f deg",
                       two_in.schlick.at_deg);
    t->rows[ident].samples = t->rows[tir].samples = n_id;
    t->rows[ident].worst = (double)id_bad;
    t->rows[tir].worst = (double)tir_bad;

    /* every curve's worst, for the record */
    for (a = 0; a < GLINT_VAL_MEDIA; a++) {
        for (b = 0; b < GLINT_VAL_MEDIA; b++) {
            int row;
            if (a == b) continue;
            snprintf(name, sizeof name, "Schlick  %s->%s", glint_val_media_name[a],
                     glint_val_media_name[b]);
            row = glint_val_row_add(t, name, "absolute", GLINT_VAL_INFO, 0.0, 0.0);
            glint_val_row_note(t, row, res[a][b].schlick.worst, "at %.3f deg",
                               res[a][b].schlick.at_deg);
            snprintf(name, sizeof name, "Schlick2 %s->%s", glint_val_media_name[a],
                     glint_val_media_name[b]);
            row = glint_val_row_add(t, name, "absolute", GLINT_VAL_INFO, 0.0, 0.0);
            glint_val_row_note(t, row, res[a][b].schlick2.worst, "at %.3f deg",
                               res[a][b].schlick2.at_deg);
        }
    }
    return glint_val_table_failures(t);
}
