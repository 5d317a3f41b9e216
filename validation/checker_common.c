/* glint validation: tables, CSV output, the media, the implementation table. */
#define _POSIX_C_SOURCE 200809L
#include "checker.h"

#include <math.h>
#include <stdarg.h>
#include <stdlib.h>
#include <string.h>
#include <time.h>

#include "optics/beer.h"
#include "optics/snell.h"
#include "util/fileio.h"

const struct glint_optics_impl glint_val_glint_impl = {
    "glint src/optics",
    glint_snell_k,
    glint_snell_cos_t,
    glint_snell_cos_t_n,
    glint_snell_theta_t,
    glint_critical_angle,
    glint_refract,
    glint_refract_n,
    glint_reflect,
    glint_fresnel_exact,
    glint_fresnel_r0,
    glint_fresnel_schlick,
    glint_fresnel_schlick2,
    glint_beer_transmittance,
    glint_beer_absorbance,
    glint_beer_transmittance3,
};

const double glint_val_media_n[GLINT_VAL_MEDIA] = {1.0, 1.00029, 1.333, 1.5, 1.6, 2.42};
const char *const glint_val_media_name[GLINT_VAL_MEDIA] = {
    "vacuum", "air", "water", "glass1.5", "glass1.6", "diamond"};

void glint_val_table_init(struct glint_val_table *t, const char *suite)
{
    memset(t, 0, sizeof *t);
    t->suite = suite;
}

int glint_val_row_add(struct glint_val_table *t, const char *check, const char *unit,
                      enum glint_val_kind kind, double tol, double expected)
{
    struct glint_val_row *r;
    if (t->n >= GLINT_VAL_MAX_ROWS) {
        fprintf(stderr, "validation: too many rows in suite %s.\n", t->suite);
        abort();
    }
    r = &t->rows[t->n];
    memset(r, 0, sizeof *r);
    snprintf(r->check, sizeof r->check, "%s", check);
    snprintf(r->unit, sizeof r->unit, "%s", unit);
    r->kind = kind;
    r->tol = tol;
    r->expected = expected;
    r->worst = 0.0;
    snprintf(r->where, sizeof r->where, "-");
    r->counting = strcmp(unit, "mismatches") == 0 || strcmp(unit, "count") == 0;
    return t->n++;
}

void glint_val_row_note(struct glint_val_table *t, int row, double err, const char *fmt, ...)
{
    struct glint_val_row *r = &t->rows[row];
    bool worse;
    r->samples++;
    if (r->counting) {
        if (err != 0.0) {
            if (r->worst == 0.0) {
                va_list ap;
                va_start(ap, fmt);
                vsnprintf(r->where, sizeof r->where, fmt, ap);
                va_end(ap);
            }
            r->worst += 1.0;
        }
        return;
    }
    if (r->bad) return; /* the first NaN stays the reported place */
    worse = isnan(err) || err > r->worst || r->samples == 1;
    if (isnan(err) || isinf(err)) r->bad = true;
    if (worse) {
        va_list ap;
        r->worst = err;
        va_start(ap, fmt);
        vsnprintf(r->where, sizeof r->where, fmt, ap);
        va_end(ap);
    }
}

bool glint_val_row_pass(const struct glint_val_row *r)
{
    if (r->kind == GLINT_VAL_INFO) return true;
    if (r->bad || isnan(r->worst)) return false;
    if (r->kind == GLINT_VAL_NEAR) return fabs(r->worst - r->expected) <= r->tol;
    return r->worst <= r->tol;
}

int glint_val_table_failures(const struct glint_val_table *t)
{
    int i, n = 0;
    for (i = 0; i < t->n; i++)
        if (!glint_val_row_pass(&t->rows[i])) n++;
    return n;
}

const struct glint_val_row *glint_val_table_find(const struct glint_val_table *t,
                                                 const char *prefix)
{
    int i;
    for (i = 0; i < t->n; i++)
        if (strncmp(t->rows[i].check, prefix, strlen(prefix)) == 0) return &t->rows[i];
    return NULL;
}

void glint_val_table_print(const struct glint_val_table *t, FILE *out)
{
    int i;
    fprintf(out, "\nvalidation suite: %s\n", t->suite);
    fprintf(out, "%-58s %-4s %12s %-24s %-16s %8s  %s\n", "check", "", "worst", "unit",
            "tolerance", "samples", "where");
    for (i = 0; i < t->n; i++) {
        const struct glint_val_row *r = &t->rows[i];
        char tol[48];
        const char *verdict = r->kind == GLINT_VAL_INFO ? "info"
                              : glint_val_row_pass(r)   ? "ok"
                                                        : "FAIL";
        if (r->kind == GLINT_VAL_NEAR)
            snprintf(tol, sizeof tol, "%.4g +- %.2g", r->expected, r->tol);
        else if (r->kind == GLINT_VAL_INFO)
            snprintf(tol, sizeof tol, "-");
        else
            snprintf(tol, sizeof tol, "<= %.3g", r->tol);
        fprintf(out, "%-58s %-4s %12.5g %-24s %-16s %8ld  %s%s\n", r->check, verdict,
                r->worst, r->unit, tol, r->samples, r->bad ? "NaN/Inf first at " : "",
                r->where);
    }
    fprintf(out, "%s: %d of %d checks failed\n", t->suite, glint_val_table_failures(t), t->n);
}

int glint_val_csv_open(struct glint_val_csv *c, const char *name)
{
    const char *dir = getenv("GLINT_VALIDATION_OUT");
    struct glint_error err;
    if (dir == NULL || dir[0] == '\0') dir = ".";
    snprintf(c->path, sizeof c->path, "%s/%s", dir, name);
    c->f = NULL;
    if (glint_fileio_check_writable(c->path, &err) != GLINT_OK ||
        glint_fileio_temp_path(c->path, c->tmp, sizeof c->tmp, &err) != GLINT_OK) {
        fprintf(stderr, "validation: %s\n", err.message);
        return -1;
    }
    c->f = fopen(c->tmp, "w");
    if (c->f == NULL) {
        fprintf(stderr, "validation: %s: cannot create the file.\n", c->tmp);
        return -1;
    }
    return 0;
}

int glint_val_csv_close(struct glint_val_csv *c)
{
    struct glint_error err;
    if (c->f == NULL) return -1;
    if (fclose(c->f) != 0) {
        remove(c->tmp);
        return -1;
    }
    c->f = NULL;
    if (glint_fileio_commit(c->tmp, c->path, &err) != GLINT_OK) {
        fprintf(stderr, "validation: %s\n", err.message);
        return -1;
    }
    return 0;
}

long glint_val_scaled(long n, double density)
{
    long m = (long)((double)n * density);
    return m < 1 ? 1 : m;
}

int glint_val_suite_main(const char *suite, glint_val_checker check, const char *csv_name)
{
    struct glint_val_table *t = malloc(sizeof *t);
    struct glint_val_csv csv;
    struct glint_val_opts o;
    struct timespec t0, t1;
    int fails, rc = 0;
    if (t == NULL) return 1;
    glint_val_table_init(t, suite);
    o.density = 1.0;
    o.csv = NULL;
    if (glint_val_csv_open(&csv, csv_name) == 0) o.csv = csv.f;
    else rc = 1;
    clock_gettime(CLOCK_MONOTONIC, &t0);
    fails = check(&glint_val_glint_impl, t, &o);
    clock_gettime(CLOCK_MONOTONIC, &t1);
    glint_val_table_print(t, stdout);
    printf("%s: %.2f s; sweep written to %s\n", suite,
           (double)(t1.tv_sec - t0.tv_sec) + 1e-9 * (double)(t1.tv_nsec - t0.tv_nsec),
           csv.path);
    if (o.csv != NULL && glint_val_csv_close(&csv) != 0) rc = 1;
    free(t);
    return fails > 0 || rc != 0 ? 1 : 0;
}
