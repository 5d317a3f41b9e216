/* glint report: the optics experiments' curves. The validation suites of the
 * experiments (slab, prism, lens, fibre, furnace) trace their rays through the
 * renderer and write each sweep as CSV (closed form beside traced value, %.17g)
 * into OUT/validation/; this draws those CSVs, closed form as a line and the
 * traced values as points, into OUT/experiments/NAME.svg next to a copy of the
 * CSV. A suite that did not run leaves no CSV and its figure out. */
#define _POSIX_C_SOURCE 200809L
#include <math.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

#include "report/report_internal.h"
#include "util/fileio.h"
#include "util/plot.h"

#define EXP_COLS_MAX 16
#define EXP_CELL 48

/* A CSV of the suites: a header row and rows of at most EXP_COLS_MAX cells. */
struct exp_table {
    int ncols, nrows;
    char head[EXP_COLS_MAX][EXP_CELL];
    char (*cell)[EXP_COLS_MAX][EXP_CELL]; /* malloc'd, nrows */
};

static void split_line(char *line, char out[EXP_COLS_MAX][EXP_CELL], int *n)
{
    char *p = line, *c;
    *n = 0;
    while (*n < EXP_COLS_MAX) {
        c = strchr(p, ',');
        if (c) *c = '\0';
        snprintf(out[(*n)++], EXP_CELL, "%s", p);
        if (!c) break;
        p = c + 1;
    }
}

static glint_status table_load(const char *path, struct exp_table *t, struct glint_error *err)
{
    char *data = NULL, *line, *save = NULL;
    size_t len = 0;
    int cap = 0, n;
    glint_status st = glint_fileio_read_all(path, &data, &len, err);
    memset(t, 0, sizeof *t);
    if (st != GLINT_OK) return st;
    for (line = strtok_r(data, "\n", &save); line; line = strtok_r(NULL, "\n", &save)) {
        if (t->ncols == 0) {
            split_line(line, t->head, &t->ncols);
            continue;
        }
        if (t->nrows == cap) {
            void *grown = realloc(t->cell, (size_t)(cap = cap ? 2 * cap : 256) * sizeof *t->cell);
            if (!grown) {
                st = glint_error_set(err, GLINT_ENOMEM, "%s: out of memory.", path);
                break;
            }
            t->cell = grown;
        }
        split_line(line, t->cell[t->nrows], &n);
        if (n == t->ncols) t->nrows++;
    }
    free(data);
    return st;
}

static int col(const struct exp_table *t, const char *name)
{
    int k;
    for (k = 0; k < t->ncols; k++)
        if (strcmp(t->head[k], name) == 0) return k;
    return -1;
}

/* What one figure draws: the rows whose column `where` reads `is` (all rows
 * when where is NULL), one group per distinct value of the key columns, and
 * in each group the closed form (a line, when `closed` is set) and the traced
 * value (points) against x. */
struct exp_spec {
    const char *file, *id, *title, *xlabel, *ylabel, *note;
    const char *where, *is;
    const char *key[3];
    const char *x, *closed, *traced;
    double y_scale; /* 0: 1 */
    int logy;
    int none_below_zero; /* a negative value means "none" (the fibre's -1 counts) */
};

static const char *const exp_colors[] = {"#1f77b4", "#d62728", "#2ca02c", "#9467bd"};
#define EXP_GROUPS_MAX 4

/* The series data of one figure, freed after drawing. */
struct exp_series_data {
    double *x, *y[2];
    char label[2][96]; /* [1]: the group's key, labelling its traced points */
};

static bool row_selected(const struct exp_table *t, const struct exp_spec *s, int r)
{
    int w = s->where ? col(t, s->where) : -1;
    return !s->where || (w >= 0 && strcmp(t->cell[r][w], s->is) == 0);
}

static void group_key(const struct exp_table *t, const struct exp_spec *s, int r, char *out,
                      size_t size)
{
    size_t used = 0;
    int k;
    out[0] = '\0';
    for (k = 0; k < 3 && s->key[k]; k++) {
        int c = col(t, s->key[k]);
        used += (size_t)snprintf(out + used, size > used ? size - used : 0, "%s%s=%g",
                                 k ? " " : "", s->key[k], c >= 0 ? strtod(t->cell[r][c], NULL) : (double)NAN);
        if (used >= size) break;
    }
}

/* A value of the CSV, NaN where the trace had none ("nan", or a -1 count). */
static double value(const struct exp_table *t, const struct exp_spec *s, int r, int c)
{
    double v = strtod(t->cell[r][c], NULL);
    if (s->none_below_zero && v < 0.0) return NAN;
    return v * (s->y_scale != 0.0 ? s->y_scale : 1.0);
}

/* Fills the series of the group whose key is `key`; returns its point count. */
static int group_fill(const struct exp_table *t, const struct exp_spec *s, const char *key,
                      struct exp_series_data *d)
{
    int r, n = 0, cx = col(t, s->x), cc = s->closed ? col(t, s->closed) : -1, ct = col(t, s->traced);
    char k[96];
    d->x = malloc((size_t)t->nrows * sizeof *d->x);
    d->y[0] = malloc((size_t)t->nrows * sizeof *d->y[0]);
    d->y[1] = malloc((size_t)t->nrows * sizeof *d->y[1]);
    if (!d->x || !d->y[0] || !d->y[1] || cx < 0 || ct < 0) return 0;
    for (r = 0; r < t->nrows; r++) {
        if (!row_selected(t, s, r)) continue;
        group_key(t, s, r, k, sizeof k);
        if (strcmp(k, key) != 0) continue;
        d->x[n] = strtod(t->cell[r][cx], NULL);
        d->y[0][n] = cc >= 0 ? value(t, s, r, cc) : (double)NAN;
        d->y[1][n] = value(t, s, r, ct);
        if (s->logy && !(d->y[1][n] > 0.0)) d->y[1][n] = NAN;
        n++;
    }
    snprintf(d->label[1], sizeof d->label[1], "%.80s", key);
    return n;
}

static glint_status draw(const struct exp_table *t, const struct exp_spec *s, const char *svg,
                         struct glint_error *err)
{
    struct glint_plot p;
    struct exp_series_data d[EXP_GROUPS_MAX];
    char keys[EXP_GROUPS_MAX][96];
    int ng = 0, g, r;
    glint_status st;
    memset(&p, 0, sizeof p);
    memset(d, 0, sizeof d);
    p.title = s->title, p.xlabel = s->xlabel, p.ylabel = s->ylabel;
    p.xauto = p.yauto = 1, p.logy = s->logy, p.key = GLINT_PLOT_KEY_TOP_LEFT;
    for (r = 0; r < t->nrows && ng < EXP_GROUPS_MAX; r++) {
        char k[96];
        if (!row_selected(t, s, r)) continue;
        group_key(t, s, r, k, sizeof k);
        for (g = 0; g < ng && strcmp(keys[g], k) != 0; g++) continue;
        if (g == ng) snprintf(keys[ng++], sizeof keys[0], "%s", k);
    }
    for (g = 0; g < ng; g++) {
        int n = group_fill(t, s, keys[g], &d[g]);
        struct glint_plot_series *ser;
        if (n == 0) continue;
        /* one key entry for the lines (closed form), one per group's points */
        if (s->closed)
            glint_plot_add_series(&p, g == 0 ? "closed form (lines)" : "", d[g].x, d[g].y[0], n,
                                  exp_colors[g], 0);
        ser = glint_plot_add_series(&p, d[g].label[1], d[g].x, d[g].y[1], n, exp_colors[g], 0);
        if (ser) ser->points = 1, ser->dashed = s->closed ? 1 : 0; /* traced: points */
    }
    st = glint_plot_write_svg(svg, &p, err);
    for (g = 0; g < EXP_GROUPS_MAX; g++) free(d[g].x), free(d[g].y[0]), free(d[g].y[1]);
    return st;
}

static const struct exp_spec exp_specs[] = {
    {"validation_slab.csv", "slab", "Glass slab: lateral displacement (t = 1)", "theta_i (deg)",
     "d / t", "Glass slab: d = t sin(theta_i - theta_t) / cos(theta_t) (line) against the "
     "displacement of the ray the tracer sends through a box (points); suite slab.",
     NULL, NULL, {"n", NULL, NULL}, "theta_i_deg", "d_closed_form", "d_traced", 0, 0, 0},
    {"validation_prism.csv", "prism", "Prism: deviation against the angle of incidence",
     "theta_i (deg)", "deviation (deg)",
     "Prism: delta = theta_i + asin(n sin(A - asin(sin(theta_i) / n))) - A (line) against the "
     "traced emergent ray (points), where a ray emerges; suite prism (also the minimum "
     "deviation and the right-angle prism).",
     "curve", "deviation", {"apex_deg", "n", NULL}, "theta_i_deg", "closed_form", "traced",
     180.0 / 3.14159265358979323846, 0, 0},
    {"validation_lens.csv", "lens", "Thick lens: axis crossing against ray height",
     "ray height h", "focus behind the back vertex",
     "Thick lens: the paraxial back focal distance BFD = f (1 - (n - 1) d / (n R1)) (line) and "
     "the traced axis crossings out to the rim (points): spherical aberration pulls the "
     "focus in as h grows; suite lens.",
     NULL, NULL, {"r1", "r2", "n"}, "h", "bfd_closed_form", "focus_traced", 0, 0, 0},
    {"validation_fibre.csv", "fibre", "Optical fibre: total reflections over its length",
     "theta_0 (deg)", "reflections",
     "Optical fibre: the count of wall reflections from the geometry, floor((y1 + Lc tan "
     "theta_a + r) / 2r) (line, none beyond the acceptance angle asin(NA / n0)), against the "
     "traced count (points); suite fibre.",
     "ray", "meridional", {"n_core", "n_clad", "n0"}, "theta_0_deg", "predicted_reflections",
     "traced_reflections", 0, 0, 1},
    {"validation_furnace.csv", "furnace", "White furnace: energy deficit against depth",
     "max depth", "mean 1 - pixel / B",
     "White furnace: the mean deficit of the pixels against B = 0.5 (points), which is what the "
     "depth limit and the adaptive threshold cut (pixel + dropped x B = B to 1e-12); "
     "suite furnace.",
     "quantity", "mean_deficit", {"threshold", NULL, NULL}, "depth", NULL, "value", 0, 1, 0},
};

static void add_experiment(struct glint_report *r, const struct exp_spec *s)
{
    struct glint_report_curve *c;
    if (r->nexperiments >= GLINT_REPORT_CURVES_MAX) return;
    c = &r->experiments[r->nexperiments++];
    snprintf(c->id, sizeof c->id, "%s", s->id);
    snprintf(c->title, sizeof c->title, "%s", s->title);
    snprintf(c->note, sizeof c->note, "%s", s->note);
}

/* One figure: the CSV copied, the SVG drawn. A missing CSV is no error. */
static glint_status experiment(struct glint_report *r, const char *out_dir,
                               const struct exp_spec *s, struct glint_error *err)
{
    char in[GLINT_REPORT_PATH_MAX + 96], path[GLINT_REPORT_PATH_MAX + 96];
    struct exp_table t;
    char *data = NULL;
    size_t len = 0;
    glint_status st;
    snprintf(in, sizeof in, "%s/validation/%s", out_dir, s->file);
    if (glint_fileio_read_all(in, &data, &len, NULL) != GLINT_OK) return GLINT_OK;
    snprintf(path, sizeof path, "%s/experiments/%s.csv", out_dir, s->id);
    st = glint_fileio_write_atomic(path, data, len, err);
    free(data);
    if (st == GLINT_OK) st = table_load(in, &t, err);
    if (st != GLINT_OK) return st;
    snprintf(path, sizeof path, "%s/experiments/%s.svg", out_dir, s->id);
    st = draw(&t, s, path, err);
    free(t.cell);
    if (st == GLINT_OK) add_experiment(r, s);
    return st;
}

glint_status glint_report_write_experiments(struct glint_report *r, const char *out_dir,
                                            struct glint_error *err)
{
    char dir[GLINT_REPORT_PATH_MAX + 16];
    size_t k;
    glint_status st;
    snprintf(dir, sizeof dir, "%s/experiments", out_dir);
    if ((st = glint_fileio_mkdirs(dir, err)) != GLINT_OK) return st;
    r->nexperiments = 0;
    for (k = 0; k < sizeof exp_specs / sizeof exp_specs[0]; k++)
        if ((st = experiment(r, out_dir, &exp_specs[k], err)) != GLINT_OK) return st;
    return GLINT_OK;
}
