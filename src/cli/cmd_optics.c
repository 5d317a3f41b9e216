/* glint CLI: `glint fresnel` (one CSV row) and `glint curves fresnel|snell|beer`
 * (a sweep as CSV, optionally plotted with gnuplot as SVG). The rows and their
 * %.17g formatting are optics/curves.h, the plots report/plot.h; this file parses
 * and checks the arguments and chooses where the output goes. */
#define _POSIX_C_SOURCE 200809L
#include <errno.h>
#include <math.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

#include "cli/args.h"
#include "cli/commands.h"
#include "optics/curves.h"
#include "optics/snell.h"
#include "report/plot.h"
#include "util/fileio.h"

/* Default sweep step of the angle curves: 0.5 degrees, 181 rows. */
#define CURVES_DEFAULT_STEP_DEG 0.5
/* Default number of distance intervals of the Beer curve. */
#define CURVES_DEFAULT_BEER_STEPS 100

/* ---- the CSV is built in memory (open_memstream), then written atomically */

struct membuf {
    FILE *f;
    char *data;
    size_t len;
};

static int membuf_open(struct membuf *m)
{
    m->data = NULL;
    m->len = 0;
    m->f = open_memstream(&m->data, &m->len);
    return m->f ? 0 : -1;
}

/* Closes the stream (data and len are then final); -1 if any write failed. */
static int membuf_close(struct membuf *m)
{
    int bad = ferror(m->f) != 0;
    if (fclose(m->f) != 0) bad = 1;
    m->f = NULL;
    return bad ? -1 : 0;
}

/* ---- argument parsing */

/* Parses a whole string as a number. "nan" and "inf" parse (they are invalid
 * values, exit 3, not usage errors); anything else that is not a number is a
 * usage error (exit 2). */
static int parse_number(const char *option, const char *text, double *out)
{
    char *end = NULL;
    if (text == NULL || text[0] == '\0') {
        fprintf(stderr, "glint: %s expects a number, got an empty value.\n", option);
        return -1;
    }
    errno = 0;
    *out = strtod(text, &end);
    if (end == text || *end != '\0') {
        fprintf(stderr, "glint: %s expects a number, got '%s'.\n", option, text);
        return -1;
    }
    return 0;
}

/* Indices are refused outside [1e-100, 1e100]: the optics kernels square them and
 * multiply the squares by cos^2 (src/optics/), so past ~1e154 n^2 overflows to
 * inf and inf - inf gives NaN (R printed as an empty field), and below ~1e-154 the
 * squares' rounding errors underflow. 1e+-100 keeps every square, product and
 * error term at least 1e100 away from overflow and underflow, and is still far
 * outside any physical index. */
#define OPTICS_INDEX_MIN 1e-100
#define OPTICS_INDEX_MAX 1e100

static int check_index(const char *option, double n)
{
    if (!(n > 0.0) || !isfinite(n)) {
        fprintf(stderr, "glint: %s must be a finite refractive index > 0, got %g.\n", option,
                n);
        return -1;
    }
    if (n < OPTICS_INDEX_MIN || n > OPTICS_INDEX_MAX) {
        fprintf(stderr, "glint: %s must be a refractive index between %g and %g, got %g.\n",
                option, OPTICS_INDEX_MIN, OPTICS_INDEX_MAX, n);
        return -1;
    }
    return 0;
}

static void fresnel_usage(FILE *out)
{
    fprintf(out,
            "usage: glint fresnel --n1 A --n2 B (--theta-i-deg D | --cos-i C)\n\n"
            "Prints one CSV row (with its header) of the reflectance of the interface\n"
            "from index A into index B at one angle of incidence:\n"
            "  %s"
            "theta_t_deg and cos_t are empty under total internal reflection (tir = 1).\n"
            "R and T are the exact Fresnel equations (unpolarised, T computed directly),\n"
            "schlick and schlick2 Schlick's approximation with cos_i and with cos_t.\n\n"
            "  --n1 A            refractive index of the incident side (> 0)\n"
            "  --n2 B            refractive index of the transmitted side (> 0)\n"
            "  --theta-i-deg D   angle of incidence in degrees, 0..90\n"
            "  --cos-i C         cosine of the angle of incidence, 0..1\n\n"
            "exit codes: 0 success, 2 usage error, 3 invalid value\n",
            GLINT_CURVES_FRESNEL_HEADER);
}

int glint_cmd_fresnel(int argc, char **argv)
{
    const char *s_n1 = NULL, *s_n2 = NULL, *s_theta = NULL, *s_cos = NULL;
    double n1, n2, theta = 0.0, c = 0.0, s;
    int i;
    for (i = 1; i < argc; i++) {
        const char **slot = NULL;
        if (glint_args_is_help(argv[i])) {
            fresnel_usage(stdout);
            return 0;
        }
        if (strcmp(argv[i], "--n1") == 0) slot = &s_n1;
        else if (strcmp(argv[i], "--n2") == 0) slot = &s_n2;
        else if (strcmp(argv[i], "--theta-i-deg") == 0) slot = &s_theta;
        else if (strcmp(argv[i], "--cos-i") == 0) slot = &s_cos;
        else {
            fprintf(stderr, "glint fresnel: unknown argument '%s' (see glint fresnel --help).\n",
                    argv[i]);
            return 2;
        }
        if ((*slot = glint_args_value(argc, argv, &i)) == NULL) return 2;
    }
    if (s_n1 == NULL || s_n2 == NULL) {
        fprintf(stderr, "glint fresnel: %s is required (see glint fresnel --help).\n",
                s_n1 == NULL ? "--n1" : "--n2");
        return 2;
    }
    if ((s_theta == NULL) == (s_cos == NULL)) {
        fprintf(stderr, "glint fresnel: give exactly one of --theta-i-deg and --cos-i.\n");
        return 2;
    }
    if (parse_number("--n1", s_n1, &n1) || parse_number("--n2", s_n2, &n2)) return 2;
    if (s_theta && parse_number("--theta-i-deg", s_theta, &theta)) return 2;
    if (s_cos && parse_number("--cos-i", s_cos, &c)) return 2;
    if (check_index("--n1", n1) || check_index("--n2", n2)) return 3;
    if (s_theta) {
        if (!(theta >= 0.0 && theta <= 90.0)) {
            fprintf(stderr, "glint fresnel: --theta-i-deg must be between 0 and 90, got %g.\n",
                    theta);
            return 3;
        }
        c = glint_curves_cos_deg(theta);
        s = glint_curves_sin_deg(theta);
    } else {
        if (!(c >= 0.0 && c <= 1.0)) {
            fprintf(stderr, "glint fresnel: --cos-i must be between 0 and 1, got %g.\n", c);
            return 3;
        }
        theta = acos(c) * 180.0 / GLINT_PI;
        s = sqrt((1.0 - c) * (1.0 + c));
    }
    {
        struct glint_curves_fresnel_row row;
        struct membuf m;
        int bad;
        if (membuf_open(&m) != 0) {
            fprintf(stderr, "glint fresnel: out of memory.\n");
            return 4;
        }
        glint_curves_fresnel_eval(n1, n2, theta, c, s, &row);
        bad = fputs(GLINT_CURVES_FRESNEL_HEADER, m.f) == EOF;
        bad |= glint_curves_fresnel_print(m.f, &row) != 0;
        if (membuf_close(&m) != 0 || bad) {
            fprintf(stderr, "glint fresnel: out of memory.\n");
            free(m.data);
            return 4;
        }
        fwrite(m.data, 1, m.len, stdout);
        free(m.data);
    }
    return fflush(stdout) == 0 ? 0 : 4;
}

/* ---- curves */

struct curves_opts {
    const char *kind;
    const char *s_n1, *s_n2, *s_step, *s_abs, *s_max, *s_steps, *out, *plot;
};

static void curves_usage(FILE *out)
{
    fprintf(out,
            "usage: glint curves fresnel --n1 A --n2 B [--step-deg S] [-o FILE.csv] [--plot FILE.svg]\n"
            "       glint curves snell   --n1 A --n2 B [--step-deg S] [-o FILE.csv] [--plot FILE.svg]\n"
            "       glint curves beer    --absorption R,G,B --max-distance D [--steps N]\n"
            "                            [-o FILE.csv] [--plot FILE.svg]\n\n"
            "Sweeps one optical effect and prints CSV (to FILE.csv with -o, else stdout):\n"
            "  fresnel: theta_i from 0 to 90 degrees in steps of S (default %g), columns\n"
            "           %s"
            "           (theta_t_deg and cos_t empty under total internal reflection)\n"
            "  snell:   the same sweep, columns\n"
            "           %s"
            "           (theta_t_deg empty under TIR, critical_deg empty when A <= B)\n"
            "  beer:    distance from 0 to D in N steps (default %d), columns\n"
            "           %s"
            "           transmittance exp(-c x) for the absorption c = (R, G, B) per unit.\n"
            "--plot draws the curves with gnuplot as an SVG (Fresnel: Rs, Rp, R, Schlick,\n"
            "Schlick2 against theta_i with the critical and Brewster angles marked).\n"
            "Files are written atomically. Numbers use %%.17g.\n\n"
            "exit codes: 0 success, 2 usage error, 3 invalid value, 4 I/O error\n",
            CURVES_DEFAULT_STEP_DEG, GLINT_CURVES_FRESNEL_HEADER, GLINT_CURVES_SNELL_HEADER,
            CURVES_DEFAULT_BEER_STEPS, GLINT_CURVES_BEER_HEADER);
}

/* Builds the CSV with write_csv into memory and writes it to -o (atomically) or
 * stdout. */
static int emit(const struct curves_opts *o, glint_status (*write_csv)(FILE *, const void *,
                                                                       struct glint_error *),
                const void *args)
{
    struct glint_error err;
    struct membuf m;
    glint_status st;
    int rc = 0;
    if (membuf_open(&m) != 0) {
        fprintf(stderr, "glint curves: out of memory.\n");
        return 4;
    }
    st = write_csv(m.f, args, &err);
    if (membuf_close(&m) != 0 || st != GLINT_OK) {
        fprintf(stderr, "glint curves: %s\n",
                st != GLINT_OK ? err.message : "out of memory.");
        free(m.data);
        return st == GLINT_EINVALID ? 3 : 4;
    }
    if (o->out) {
        if (glint_fileio_write_atomic(o->out, m.data, m.len, &err) != GLINT_OK) {
            fprintf(stderr, "glint curves: %s\n", err.message);
            rc = 4;
        }
    } else {
        fwrite(m.data, 1, m.len, stdout);
        rc = fflush(stdout) == 0 ? 0 : 4;
    }
    free(m.data);
    return rc;
}

/* Fails early (exit 4) when -o cannot be written, before any work. */
static int check_output(const struct curves_opts *o)
{
    struct glint_error err;
    if (o->out && glint_fileio_check_writable(o->out, &err) != GLINT_OK) {
        fprintf(stderr, "glint curves: %s\n", err.message);
        return 4;
    }
    return 0;
}

static int angle_sweep_args(const struct curves_opts *o, double *n1, double *n2, double *step,
                            long *rows)
{
    if (o->s_n1 == NULL || o->s_n2 == NULL) {
        fprintf(stderr, "glint curves %s: %s is required (see glint curves --help).\n",
                o->kind, o->s_n1 == NULL ? "--n1" : "--n2");
        return 2;
    }
    if (o->s_abs || o->s_max || o->s_steps) {
        fprintf(stderr, "glint curves %s: --absorption, --max-distance and --steps belong to "
                        "'glint curves beer'.\n", o->kind);
        return 2;
    }
    *step = CURVES_DEFAULT_STEP_DEG;
    if (parse_number("--n1", o->s_n1, n1) || parse_number("--n2", o->s_n2, n2)) return 2;
    if (o->s_step && parse_number("--step-deg", o->s_step, step)) return 2;
    if (check_index("--n1", *n1) || check_index("--n2", *n2)) return 3;
    if (!(*step > 0.0 && *step <= 90.0)) {
        fprintf(stderr, "glint curves %s: --step-deg must be in (0, 90], got %g.\n", o->kind,
                *step);
        return 3;
    }
    *rows = glint_curves_angle_rows(*step);
    if (*rows == 0) {
        fprintf(stderr, "glint curves %s: --step-deg %g gives more than %ld rows.\n", o->kind,
                *step, GLINT_CURVES_MAX_ROWS);
        return 3;
    }
    return 0;
}

/* ---- plots (report/plot.h, gnuplot) */

/* nseries + 1 arrays of n doubles (x first) in one allocation; NULL (and a
 * message) if out of memory. */
static double *plot_arrays(long n, int nseries, double **cols)
{
    double *all = malloc((size_t)n * (size_t)(nseries + 1) * sizeof *all);
    int k;
    if (all == NULL) {
        fprintf(stderr, "glint curves: out of memory for the plot.\n");
        return NULL;
    }
    for (k = 0; k <= nseries; k++) cols[k] = all + (size_t)k * (size_t)n;
    return all;
}

static int draw(const char *path, const struct glint_plot *p)
{
    struct glint_error err;
    if (glint_plot_write_svg(path, p, &err) != GLINT_OK) {
        fprintf(stderr, "glint curves: %s\n", err.message);
        return 4;
    }
    return 0;
}

static void add_marker(struct glint_plot *p, double x_deg, const char *name, char *text,
                       size_t size)
{
    snprintf(text, size, "%s %.2f°", name, x_deg);
    p->markers[p->nmarkers].x = x_deg;
    p->markers[p->nmarkers].label = text;
    p->nmarkers++;
}

static void angle_plot(struct glint_plot *p, char *title, size_t size, const char *what,
                       double n1, double n2, const char *ylabel, double ymax, double ytick)
{
    memset(p, 0, sizeof *p);
    snprintf(title, size, "%s, n_1 = %g to n_2 = %g", what, n1, n2);
    p->title = title;
    p->xlabel = "angle of incidence θ_i (degrees)";
    p->ylabel = ylabel;
    p->xmax = 90;
    p->ymax = ymax;
    p->xtick = 10;
    p->ytick = ytick;
    p->enhanced = 1;
    p->width = 900;
    p->height = 560;
}

struct angle_args {
    double n1, n2, step;
};

static glint_status fresnel_csv(FILE *f, const void *a, struct glint_error *err)
{
    const struct angle_args *x = a;
    return glint_curves_fresnel_csv(f, x->n1, x->n2, x->step, err);
}

static glint_status snell_csv(FILE *f, const void *a, struct glint_error *err)
{
    const struct angle_args *x = a;
    return glint_curves_snell_csv(f, x->n1, x->n2, x->step, err);
}

static int curves_fresnel(const struct curves_opts *o)
{
    struct angle_args a;
    double theta_c = 0.0, *col[6], *all;
    char title[160], mark[2][64];
    struct glint_plot p;
    long i, rows;
    int rc = angle_sweep_args(o, &a.n1, &a.n2, &a.step, &rows);
    if (rc || (rc = check_output(o)) != 0) return rc;
    rc = emit(o, fresnel_csv, &a);
    if (rc != 0 || o->plot == NULL) return rc;

    if ((all = plot_arrays(rows, 5, col)) == NULL) return 4;
    for (i = 0; i < rows; i++) {
        struct glint_curves_fresnel_row r;
        double d = glint_curves_sweep_angle(i, rows, a.step);
        glint_curves_fresnel_eval(a.n1, a.n2, d, glint_curves_cos_deg(d),
                                  glint_curves_sin_deg(d), &r);
        col[0][i] = d;
        col[1][i] = r.rs;
        col[2][i] = r.rp;
        col[3][i] = r.r;
        col[4][i] = r.schlick;
        col[5][i] = r.schlick2;
    }
    angle_plot(&p, title, sizeof title, "Fresnel reflectance", a.n1, a.n2, "reflectance", 1.02,
               0.1);
    if (glint_critical_angle(a.n1, a.n2, &theta_c))
        add_marker(&p, theta_c * 180.0 / GLINT_PI, "critical angle", mark[0], sizeof mark[0]);
    if (a.n1 != a.n2)
        add_marker(&p, atan2(a.n2, a.n1) * 180.0 / GLINT_PI, "Brewster", mark[1], sizeof mark[1]);
    glint_plot_add_series(&p, "R_s", col[0], col[1], (int)rows, "#1f77b4", 0);
    glint_plot_add_series(&p, "R_p", col[0], col[2], (int)rows, "#2ca02c", 0);
    glint_plot_add_series(&p, "R exact", col[0], col[3], (int)rows, "#d62728", 0);
    glint_plot_add_series(&p, "Schlick", col[0], col[4], (int)rows, "#9467bd", 1);
    glint_plot_add_series(&p, "Schlick2", col[0], col[5], (int)rows, "#ff7f0e", 2);
    rc = draw(o->plot, &p);
    free(all);
    return rc;
}

static int curves_snell(const struct curves_opts *o)
{
    struct angle_args a;
    double theta_c = 0.0, *col[3], *all;
    char title[160], mark[64];
    struct glint_plot p;
    long i, rows;
    int rc = angle_sweep_args(o, &a.n1, &a.n2, &a.step, &rows);
    if (rc || (rc = check_output(o)) != 0) return rc;
    rc = emit(o, snell_csv, &a);
    if (rc != 0 || o->plot == NULL) return rc;

    if ((all = plot_arrays(rows, 2, col)) == NULL) return 4;
    for (i = 0; i < rows; i++) {
        struct glint_curves_snell_row r;
        glint_curves_snell_eval(a.n1, a.n2, glint_curves_sweep_angle(i, rows, a.step), &r);
        col[0][i] = r.theta_i_deg;
        col[1][i] = r.theta_t_deg; /* NaN under TIR: the line ends there */
        col[2][i] = r.theta_i_deg;
    }
    angle_plot(&p, title, sizeof title, "Snell refraction", a.n1, a.n2,
               "angle of refraction θ_t (degrees)", 90, 10);
    if (glint_critical_angle(a.n1, a.n2, &theta_c))
        add_marker(&p, theta_c * 180.0 / GLINT_PI, "critical angle", mark, sizeof mark);
    glint_plot_add_series(&p, "θ_t", col[0], col[1], (int)rows, "#1f77b4", 0);
    glint_plot_add_series(&p, "no refraction", col[0], col[2], (int)rows, "gray50", 1);
    rc = draw(o->plot, &p);
    free(all);
    return rc;
}

struct beer_args {
    glint_vec3 sigma;
    double dmax;
    long steps;
};

static glint_status beer_csv(FILE *f, const void *a, struct glint_error *err)
{
    const struct beer_args *x = a;
    return glint_curves_beer_csv(f, x->sigma, x->dmax, x->steps, err);
}

static int curves_beer(const struct curves_opts *o)
{
    double sigma[3], dmax, steps_d = CURVES_DEFAULT_BEER_STEPS, *col[4], *all;
    struct beer_args a;
    struct glint_plot p;
    char title[200];
    long i, steps;
    int rc;
    if (o->s_abs == NULL || o->s_max == NULL) {
        fprintf(stderr, "glint curves beer: %s is required (see glint curves --help).\n",
                o->s_abs == NULL ? "--absorption" : "--max-distance");
        return 2;
    }
    if (o->s_n1 || o->s_n2 || o->s_step) {
        fprintf(stderr, "glint curves beer: --n1, --n2 and --step-deg belong to 'glint curves "
                        "fresnel' and 'glint curves snell'.\n");
        return 2;
    }
    {
        /* R,G,B: exactly three comma-separated numbers */
        char tmp[256];
        char *q, *save = NULL;
        int n = 0;
        if (strlen(o->s_abs) >= sizeof tmp) {
            fprintf(stderr, "glint curves beer: --absorption expects R,G,B.\n");
            return 2;
        }
        strcpy(tmp, o->s_abs);
        for (q = strtok_r(tmp, ",", &save); q; q = strtok_r(NULL, ",", &save)) {
            if (n >= 3 || parse_number("--absorption", q, &sigma[n])) {
                fprintf(stderr, "glint curves beer: --absorption expects three numbers R,G,B, "
                                "got '%s'.\n", o->s_abs);
                return 2;
            }
            n++;
        }
        if (n != 3) {
            fprintf(stderr, "glint curves beer: --absorption expects three numbers R,G,B, got "
                            "'%s'.\n", o->s_abs);
            return 2;
        }
    }
    if (parse_number("--max-distance", o->s_max, &dmax)) return 2;
    if (o->s_steps && parse_number("--steps", o->s_steps, &steps_d)) return 2;
    for (i = 0; i < 3; i++)
        if (!(sigma[i] >= 0.0) || !isfinite(sigma[i])) {
            fprintf(stderr, "glint curves beer: --absorption components must be finite and "
                            ">= 0, got %g.\n", sigma[i]);
            return 3;
        }
    if (!(dmax > 0.0) || !isfinite(dmax)) {
        fprintf(stderr, "glint curves beer: --max-distance must be finite and > 0, got %g.\n",
                dmax);
        return 3;
    }
    if (!(steps_d >= 1.0 && steps_d <= (double)GLINT_CURVES_MAX_ROWS) ||
        steps_d != floor(steps_d)) {
        fprintf(stderr, "glint curves beer: --steps must be a whole number from 1 to %ld, got "
                        "%g.\n", GLINT_CURVES_MAX_ROWS, steps_d);
        return 3;
    }
    steps = (long)steps_d;
    if ((rc = check_output(o)) != 0) return rc;
    a.sigma = glint_vec3_make(sigma[0], sigma[1], sigma[2]);
    a.dmax = dmax;
    a.steps = steps;
    rc = emit(o, beer_csv, &a);
    if (rc != 0 || o->plot == NULL) return rc;

    if ((all = plot_arrays(steps + 1, 3, col)) == NULL) return 4;
    for (i = 0; i <= steps; i++) {
        struct glint_curves_beer_row r;
        glint_curves_beer_eval(a.sigma, glint_curves_beer_distance(i, steps, dmax), &r);
        col[0][i] = r.distance;
        col[1][i] = r.t_r;
        col[2][i] = r.t_g;
        col[3][i] = r.t_b;
    }
    memset(&p, 0, sizeof p);
    snprintf(title, sizeof title, "Beer-Lambert transmittance, c = (%g, %g, %g) per unit",
             sigma[0], sigma[1], sigma[2]);
    p.title = title;
    p.xlabel = "distance x";
    p.ylabel = "transmittance e^{-c x}";
    p.xmax = dmax;
    p.ymax = 1.02;
    p.ytick = 0.1;
    p.enhanced = 1;
    p.key = GLINT_PLOT_KEY_TOP_RIGHT;
    p.width = 900;
    p.height = 560;
    glint_plot_add_series(&p, "red", col[0], col[1], (int)(steps + 1), "#d62728", 0);
    glint_plot_add_series(&p, "green", col[0], col[2], (int)(steps + 1), "#2ca02c", 0);
    glint_plot_add_series(&p, "blue", col[0], col[3], (int)(steps + 1), "#1f77b4", 0);
    rc = draw(o->plot, &p);
    free(all);
    return rc;
}

int glint_cmd_curves(int argc, char **argv)
{
    struct curves_opts o;
    int i;
    memset(&o, 0, sizeof o);
    if (argc < 2) {
        curves_usage(stderr);
        return 2;
    }
    if (glint_args_is_help(argv[1])) {
        curves_usage(stdout);
        return 0;
    }
    o.kind = argv[1];
    if (strcmp(o.kind, "fresnel") != 0 && strcmp(o.kind, "snell") != 0 &&
        strcmp(o.kind, "beer") != 0) {
        fprintf(stderr, "glint curves: unknown curve '%s'; expected fresnel, snell or beer.\n",
                o.kind);
        return 2;
    }
    for (i = 2; i < argc; i++) {
        const char **slot = NULL;
        if (glint_args_is_help(argv[i])) {
            curves_usage(stdout);
            return 0;
        }
        if (strcmp(argv[i], "--n1") == 0) slot = &o.s_n1;
        else if (strcmp(argv[i], "--n2") == 0) slot = &o.s_n2;
        else if (strcmp(argv[i], "--step-deg") == 0) slot = &o.s_step;
        else if (strcmp(argv[i], "--absorption") == 0) slot = &o.s_abs;
        else if (strcmp(argv[i], "--max-distance") == 0) slot = &o.s_max;
        else if (strcmp(argv[i], "--steps") == 0) slot = &o.s_steps;
        else if (strcmp(argv[i], "-o") == 0 || strcmp(argv[i], "--output") == 0) slot = &o.out;
        else if (strcmp(argv[i], "--plot") == 0) slot = &o.plot;
        else {
            fprintf(stderr, "glint curves %s: unknown argument '%s' (see glint curves --help).\n",
                    o.kind, argv[i]);
            return 2;
        }
        if ((*slot = glint_args_value(argc, argv, &i)) == NULL) return 2;
    }
    if (strcmp(o.kind, "fresnel") == 0) return curves_fresnel(&o);
    if (strcmp(o.kind, "snell") == 0) return curves_snell(&o);
    return curves_beer(&o);
}
