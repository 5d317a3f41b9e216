/* glint CLI: `glint fresnel` (one CSV row) and `glint curves fresnel|snell|beer`
 * (a sweep as CSV, optionally plotted with gnuplot as SVG). The rows and their
 * %.17g formatting are optics/curves.h, the plots report/figures.h (the report's figures); this file parses
 * and checks the arguments and chooses where the output goes. */
#define _POSIX_C_SOURCE 200809L
#include <math.h>
#include <stddef.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

#include "cli/opts.h"
#include "cli/commands.h"
#include "optics/curves.h"
#include "optics/snell.h"
#include "report/figures.h"
#include "util/plot.h"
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

/* ---- values */

/* Indices are refused outside [1e-100, 1e100]: the optics kernels square them and
 * multiply the squares by cos^2 (src/optics/), so past ~1e154 n^2 overflows to
 * inf and inf - inf gives NaN (R printed as an empty field), and below ~1e-154 the
 * squares' rounding errors underflow. 1e+-100 keeps every square, product and
 * error term at least 1e100 away from overflow and underflow, and is still far
 * outside any physical index. */
#define OPTICS_INDEX_MIN 1e-100
#define OPTICS_INDEX_MAX 1e100

static glint_status check_index(const char *option, double n)
{
    if (!(n > 0.0) || !isfinite(n)) {
        fprintf(stderr, "glint: %s must be a finite refractive index > 0, got %g.\n", option,
                n);
        return GLINT_EINVALID;
    }
    if (n < OPTICS_INDEX_MIN || n > OPTICS_INDEX_MAX) {
        fprintf(stderr, "glint: %s must be a refractive index between %g and %g, got %g.\n",
                option, OPTICS_INDEX_MIN, OPTICS_INDEX_MAX, n);
        return -1;
    }
    return 0;
}

struct fresnel_opts {
    double n1, n2, theta, c;
};

static const struct glint_opt fresnel_opts[] = {
    {.name = "n1", .kind = GLINT_OPT_REAL, .offset = offsetof(struct fresnel_opts, n1),
     .metavar = "A", .required = 1, .help = "refractive index of the incident side (> 0)"},
    {.name = "n2", .kind = GLINT_OPT_REAL, .offset = offsetof(struct fresnel_opts, n2),
     .metavar = "B", .required = 1, .help = "refractive index of the transmitted side (> 0)"},
    {.name = "theta-i-deg", .kind = GLINT_OPT_REAL,
     .offset = offsetof(struct fresnel_opts, theta), .metavar = "D",
     .help = "angle of incidence in degrees, 0..90"},
    {.name = "cos-i", .kind = GLINT_OPT_REAL, .offset = offsetof(struct fresnel_opts, c),
     .metavar = "C", .help = "cosine of the angle of incidence, 0..1"},
};

static void fresnel_about(FILE *out)
{
    fprintf(out,
            "Prints one CSV row (with its header) of the reflectance of the interface\n"
            "from index A into index B at one angle of incidence:\n"
            "  %s"
            "theta_t_deg and cos_t are empty under total internal reflection (tir = 1).\n"
            "R and T are the exact Fresnel equations (unpolarised, T computed directly),\n"
            "schlick and schlick2 Schlick's approximation with cos_i and with cos_t.\n",
            GLINT_CURVES_FRESNEL_HEADER);
}

static const struct glint_cmd_spec fresnel_spec = {
    .name = "fresnel",
    .synopsis = "usage: glint fresnel --n1 A --n2 B (--theta-i-deg D | --cos-i C)\n",
    .about_fn = fresnel_about,
    .epilogue = "exit codes: 0 success, 2 usage error, 3 invalid value\n",
    GLINT_OPTS_TABLE(fresnel_opts),
    .operands = "no operands",
};

/* The angle of incidence from --theta-i-deg or --cos-i, as theta, cos and sin. */
static glint_status incidence(struct fresnel_opts *o, int by_theta, double *s)
{
    if (by_theta) {
        if (!(o->theta >= 0.0 && o->theta <= 90.0)) {
            fprintf(stderr, "glint: fresnel: --theta-i-deg must be between 0 and 90, got %g.\n",
                    o->theta);
            return GLINT_EINVALID;
        }
        o->c = glint_curves_cos_deg(o->theta);
        *s = glint_curves_sin_deg(o->theta);
    } else {
        if (!(o->c >= 0.0 && o->c <= 1.0)) {
            fprintf(stderr, "glint: fresnel: --cos-i must be between 0 and 1, got %g.\n", o->c);
            return GLINT_EINVALID;
        }
        o->theta = acos(o->c) * 180.0 / GLINT_PI;
        *s = sqrt((1.0 - o->c) * (1.0 + o->c));
    }
    return GLINT_OK;
}

glint_status glint_cmd_fresnel(int argc, char **argv)
{
    struct fresnel_opts o = {0.0, 0.0, 0.0, 0.0};
    struct glint_opts_result args;
    struct glint_curves_fresnel_row row;
    struct membuf m;
    double s;
    int by_theta, bad;
    glint_status st = glint_opts_parse(&fresnel_spec, argc, argv, &o, &args);
    if (st != GLINT_OK || args.help) return st;
    by_theta = glint_opts_given(&fresnel_spec, &args, "theta-i-deg");
    if (by_theta == glint_opts_given(&fresnel_spec, &args, "cos-i"))
        return glint_opts_refuse("fresnel", "give exactly one of --theta-i-deg and --cos-i.");
    if (check_index("--n1", o.n1) || check_index("--n2", o.n2)) return GLINT_EINVALID;
    if ((st = incidence(&o, by_theta, &s)) != GLINT_OK) return st;
    if (membuf_open(&m) != 0) {
        fprintf(stderr, "glint: fresnel: out of memory.\n");
        return GLINT_ENOMEM;
    }
    glint_curves_fresnel_eval(o.n1, o.n2, o.theta, o.c, s, &row);
    bad = fputs(GLINT_CURVES_FRESNEL_HEADER, m.f) == EOF;
    bad |= glint_curves_fresnel_print(m.f, &row) != 0;
    if (membuf_close(&m) != 0 || bad) {
        fprintf(stderr, "glint: fresnel: out of memory.\n");
        free(m.data);
        return GLINT_ENOMEM;
    }
    /* a write larger than stdout's buffer fails in fwrite itself, and the flush
     * of the (then empty) buffer succeeds: both are checked */
    bad = fwrite(m.data, 1, m.len, stdout) != m.len;
    free(m.data);
    if (fflush(stdout) == 0 && !bad) return GLINT_OK;
    fprintf(stderr, "glint: fresnel: writing the row to stdout failed.\n");
    return GLINT_EIO;
}

/* ---- curves */

struct curves_opts {
    const char *kind;
    double n1, n2, step, sigma[3], dmax, steps;
    const char *out, *plot;
    struct glint_opts_result args; /* which options the command line gave */
};

/* --absorption R,G,B: three numbers (nan and inf read here, refused later as
 * invalid values). */
static glint_status parse_absorption(const char *cmd, const struct glint_opt *opt,
                                     const char *value, void *values)
{
    return glint_opts_doubles(cmd, opt, value, 3, 0, ((struct curves_opts *)values)->sigma);
}

static const struct glint_opt curves_opts[] = {
    {.name = "n1", .kind = GLINT_OPT_REAL, .offset = offsetof(struct curves_opts, n1),
     .metavar = "A", .help = "fresnel, snell: refractive index of the incident side"},
    {.name = "n2", .kind = GLINT_OPT_REAL, .offset = offsetof(struct curves_opts, n2),
     .metavar = "B", .help = "fresnel, snell: refractive index of the transmitted side"},
    {.name = "step-deg", .kind = GLINT_OPT_REAL, .offset = offsetof(struct curves_opts, step),
     .metavar = "S", .help = "fresnel, snell: angle step in degrees, in (0, 90]"},
    {.name = "absorption", .kind = GLINT_OPT_CUSTOM, .metavar = "R,G,B",
     .parse = parse_absorption, .help = "beer: absorption per scene unit, each >= 0"},
    {.name = "max-distance", .kind = GLINT_OPT_REAL, .offset = offsetof(struct curves_opts, dmax),
     .metavar = "D", .help = "beer: largest distance, > 0"},
    {.name = "steps", .kind = GLINT_OPT_REAL, .offset = offsetof(struct curves_opts, steps),
     .metavar = "N", .help = "beer: number of distance intervals"},
    {.name = "output", .short_name = 'o', .kind = GLINT_OPT_TEXT,
     .offset = offsetof(struct curves_opts, out), .metavar = "FILE.csv",
     .help = "write the CSV to FILE.csv (atomically) instead of stdout"},
    {.name = "plot", .kind = GLINT_OPT_TEXT, .offset = offsetof(struct curves_opts, plot),
     .metavar = "FILE.svg", .help = "also draw the curves with gnuplot as an SVG"},
};

static void curves_about(FILE *out)
{
    fprintf(out,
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
            "Files are written atomically. Numbers use %%.17g.\n",
            CURVES_DEFAULT_STEP_DEG, GLINT_CURVES_FRESNEL_HEADER, GLINT_CURVES_SNELL_HEADER,
            CURVES_DEFAULT_BEER_STEPS, GLINT_CURVES_BEER_HEADER);
}

static const struct glint_cmd_spec curves_spec = {
    .name = "curves",
    .synopsis =
        "usage: glint curves fresnel --n1 A --n2 B [--step-deg S] [-o FILE.csv] [--plot FILE.svg]\n"
        "       glint curves snell   --n1 A --n2 B [--step-deg S] [-o FILE.csv] [--plot FILE.svg]\n"
        "       glint curves beer    --absorption R,G,B --max-distance D [--steps N]\n"
        "                            [-o FILE.csv] [--plot FILE.svg]\n",
    .about_fn = curves_about,
    .epilogue = "exit codes: 0 success, 2 usage error, 3 invalid value, 4 I/O error\n",
    GLINT_OPTS_TABLE(curves_opts),
    .operands = "a curve: fresnel, snell or beer", .min_operands = 1, .max_operands = 1,
};

static int given(const struct curves_opts *o, const char *name)
{
    return glint_opts_given(&curves_spec, &o->args, name);
}

/* Builds the CSV with write_csv into memory and writes it to -o (atomically) or
 * stdout. */
static glint_status emit(const struct curves_opts *o,
                         glint_status (*write_csv)(FILE *, const void *, struct glint_error *),
                         const void *args)
{
    struct glint_error err;
    struct membuf m;
    glint_status st;
    if (membuf_open(&m) != 0) {
        fprintf(stderr, "glint: curves: out of memory.\n");
        return GLINT_ENOMEM;
    }
    st = write_csv(m.f, args, &err);
    if (membuf_close(&m) != 0 && st == GLINT_OK) {
        /* the memory stream is the only thing that can fail to grow */
        st = glint_error_set(&err, GLINT_ENOMEM, "out of memory.");
    }
    if (st == GLINT_OK && o->out) {
        st = glint_fileio_write_atomic(o->out, m.data, m.len, &err);
    } else if (st == GLINT_OK) {
        /* fwrite fails by itself when the CSV is larger than stdout's buffer
         * (the flush of the empty buffer then succeeds): both are checked */
        int short_write = fwrite(m.data, 1, m.len, stdout) != m.len;
        if (fflush(stdout) != 0 || short_write)
            st = glint_error_set(&err, GLINT_EIO, "writing the CSV to stdout failed.");
    }
    if (st != GLINT_OK) fprintf(stderr, "glint: curves: %s\n", err.message);
    free(m.data);
    return st;
}

/* Fails early when -o cannot be written, before any work. */
static glint_status check_output(const struct curves_opts *o)
{
    struct glint_error err;
    glint_status st = GLINT_OK;
    if (o->out && (st = glint_fileio_check_writable(o->out, &err)) != GLINT_OK)
        fprintf(stderr, "glint: curves: %s\n", err.message);
    return st;
}

static glint_status angle_sweep_args(const struct curves_opts *o, double *n1, double *n2,
                                     double *step, long *rows)
{
    if (!given(o, "n1") || !given(o, "n2"))
        return glint_opts_refuse("curves", "%s: %s is required (see glint curves --help).",
                                 o->kind, given(o, "n1") ? "--n2" : "--n1");
    if (given(o, "absorption") || given(o, "max-distance") || given(o, "steps"))
        return glint_opts_refuse("curves", "%s: --absorption, --max-distance and --steps "
                                 "belong to 'glint curves beer'.", o->kind);
    *n1 = o->n1;
    *n2 = o->n2;
    *step = o->step;
    if (check_index("--n1", *n1) || check_index("--n2", *n2)) return GLINT_EINVALID;
    if (!(*step > 0.0 && *step <= 90.0)) {
        fprintf(stderr, "glint: curves %s: --step-deg must be in (0, 90], got %g.\n", o->kind,
                *step);
        return GLINT_EINVALID;
    }
    *rows = glint_curves_angle_rows(*step);
    if (*rows == 0) {
        fprintf(stderr, "glint: curves %s: --step-deg %g gives more than %ld rows.\n", o->kind,
                *step, GLINT_CURVES_MAX_ROWS);
        return GLINT_EINVALID;
    }
    return GLINT_OK;
}

/* ---- plots (report/figures.h: the same figures as the report's) */

/* Draws a built figure (st: how building it went) into path and frees it. */
static glint_status draw(const char *path, struct glint_figure *fig, glint_status st,
                         struct glint_error *err)
{
    if (st == GLINT_OK) st = glint_plot_write_svg(path, &fig->plot, err);
    glint_figure_destroy(fig);
    if (st != GLINT_OK) fprintf(stderr, "glint: curves: %s\n", err->message);
    return st;
}

/* An angle sweep (fresnel or snell): its CSV and its figure, from the same
 * n1, n2 and step. */
struct angle_sweep {
    glint_status (*csv)(FILE *f, double n1, double n2, double step_deg,
                        struct glint_error *err);
    glint_status (*figure)(struct glint_figure *f, double n1, double n2, double step_deg,
                           const char *media, struct glint_error *err);
};

static const struct angle_sweep fresnel_sweep = {glint_curves_fresnel_csv, glint_figure_fresnel};
static const struct angle_sweep snell_sweep = {glint_curves_snell_csv, glint_figure_snell};

struct angle_args {
    const struct angle_sweep *sweep;
    double n1, n2, step;
};

static glint_status angle_csv(FILE *f, const void *a, struct glint_error *err)
{
    const struct angle_args *x = a;
    return x->sweep->csv(f, x->n1, x->n2, x->step, err);
}

static glint_status curves_angle(const struct curves_opts *o, const struct angle_sweep *sweep)
{
    struct angle_args a = {sweep, 0.0, 0.0, 0.0};
    struct glint_figure fig;
    struct glint_error err;
    long rows;
    glint_status rc = angle_sweep_args(o, &a.n1, &a.n2, &a.step, &rows);
    if (rc != GLINT_OK || (rc = check_output(o)) != GLINT_OK) return rc;
    rc = emit(o, angle_csv, &a);
    if (rc != GLINT_OK || o->plot == NULL) return rc;
    glint_error_clear(&err);
    return draw(o->plot, &fig, sweep->figure(&fig, a.n1, a.n2, a.step, NULL, &err), &err);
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

static glint_status curves_beer(const struct curves_opts *o)
{
    const double *sigma = o->sigma;
    double dmax = o->dmax, steps_d = o->steps;
    struct beer_args a;
    struct glint_figure fig;
    struct glint_error err;
    long i, steps;
    glint_status rc;
    if (!given(o, "absorption") || !given(o, "max-distance"))
        return glint_opts_refuse("curves", "beer: %s is required (see glint curves --help).",
                                 given(o, "absorption") ? "--max-distance" : "--absorption");
    if (given(o, "n1") || given(o, "n2") || given(o, "step-deg"))
        return glint_opts_refuse("curves", "beer: --n1, --n2 and --step-deg belong to 'glint "
                                 "curves fresnel' and 'glint curves snell'.");
    for (i = 0; i < 3; i++)
        if (!(sigma[i] >= 0.0) || !isfinite(sigma[i])) {
            fprintf(stderr, "glint: curves beer: --absorption components must be finite and "
                            ">= 0, got %g.\n", sigma[i]);
            return GLINT_EINVALID;
        }
    if (!(dmax > 0.0) || !isfinite(dmax)) {
        fprintf(stderr, "glint: curves beer: --max-distance must be finite and > 0, got %g.\n",
                dmax);
        return GLINT_EINVALID;
    }
    if (!(steps_d >= 1.0 && steps_d <= (double)GLINT_CURVES_MAX_ROWS) ||
        steps_d != floor(steps_d)) {
        fprintf(stderr, "glint: curves beer: --steps must be a whole number from 1 to %ld, got "
                        "%g.\n", GLINT_CURVES_MAX_ROWS, steps_d);
        return GLINT_EINVALID;
    }
    steps = (long)steps_d;
    if ((rc = check_output(o)) != GLINT_OK) return rc;
    a.sigma = glint_vec3_make(sigma[0], sigma[1], sigma[2]);
    a.dmax = dmax;
    a.steps = steps;
    rc = emit(o, beer_csv, &a);
    if (rc != GLINT_OK || o->plot == NULL) return rc;
    glint_error_clear(&err);
    return draw(o->plot, &fig, glint_figure_beer(&fig, a.sigma, dmax, steps, &err), &err);
}

glint_status glint_cmd_curves(int argc, char **argv)
{
    struct curves_opts o = {.step = CURVES_DEFAULT_STEP_DEG, .steps = CURVES_DEFAULT_BEER_STEPS};
    glint_status st = glint_opts_parse(&curves_spec, argc, argv, &o, &o.args);
    if (st != GLINT_OK || o.args.help) return st;
    o.kind = o.args.operands[0];
    if (strcmp(o.kind, "fresnel") == 0) return curves_angle(&o, &fresnel_sweep);
    if (strcmp(o.kind, "snell") == 0) return curves_angle(&o, &snell_sweep);
    if (strcmp(o.kind, "beer") == 0) return curves_beer(&o);
    return glint_opts_refuse("curves", "unknown curve '%s'; expected fresnel, snell or beer.",
                             o.kind);
}
