/* glint CLI: `glint fresnel` (one CSV row) and `glint curves fresnel|snell|beer`
 * (a sweep as CSV, optionally plotted with gnuplot as SVG). Every number comes
 * from the src/optics functions the tracer calls, printed with %.17g. */
#define _POSIX_C_SOURCE 200809L
#include <errno.h>
#include <math.h>
#include <spawn.h>
#include <stdarg.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>
#include <sys/wait.h>
#include <unistd.h>

#include "cli/args.h"
#include "cli/commands.h"
#include "optics/beer.h"
#include "optics/fresnel.h"
#include "optics/snell.h"
#include "util/fileio.h"

extern char **environ;

static const double PI = 3.14159265358979323846;

/* Default sweep step of the angle curves: 0.5 degrees, 181 rows. */
#define CURVES_DEFAULT_STEP_DEG 0.5
/* Default number of distance intervals of the Beer curve. */
#define CURVES_DEFAULT_BEER_STEPS 100
/* Upper bound on rows, so a tiny step cannot ask for gigabytes. */
#define CURVES_MAX_ROWS 10000000L

#define FRESNEL_HEADER "n1,n2,theta_i_deg,cos_i,theta_t_deg,cos_t,tir,rs,rp,r,t,schlick,schlick2\n"
#define SNELL_HEADER "n1,n2,theta_i_deg,theta_t_deg,tir,critical_deg\n"
#define BEER_HEADER "distance,t_r,t_g,t_b\n"

/* ---- a growable text buffer (the CSV is built in memory, then written atomically) */

struct buf {
    char *data;
    size_t len, cap;
    int failed;
};

static void buf_printf(struct buf *b, const char *fmt, ...)
#if defined(__GNUC__)
    __attribute__((format(printf, 2, 3)))
#endif
    ;

static void buf_printf(struct buf *b, const char *fmt, ...)
{
    va_list ap;
    int n;
    if (b->failed) return;
    for (;;) {
        size_t room = b->cap - b->len;
        va_start(ap, fmt);
        n = vsnprintf(b->data ? b->data + b->len : NULL, b->data ? room : 0, fmt, ap);
        va_end(ap);
        if (n < 0) {
            b->failed = 1;
            return;
        }
        if (b->data && (size_t)n < room) {
            b->len += (size_t)n;
            return;
        }
        {
            size_t ncap = b->cap ? b->cap * 2 : 65536;
            char *nd;
            while (ncap < b->len + (size_t)n + 1) ncap *= 2;
            nd = realloc(b->data, ncap);
            if (nd == NULL) {
                b->failed = 1;
                return;
            }
            b->data = nd;
            b->cap = ncap;
        }
    }
}

/* A number, or an empty field when it does not exist (NaN). */
static void buf_num(struct buf *b, double v, const char *sep)
{
    if (isnan(v))
        buf_printf(b, "%s", sep);
    else
        buf_printf(b, "%.17g%s", v, sep);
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

/* cos of an angle in degrees, exact at 0 and 90 (cos(pi/2) is 6e-17, not 0). */
static double cos_deg(double d)
{
    if (d == 90.0) return 0.0;
    if (d == 0.0) return 1.0;
    return cos(d * PI / 180.0);
}

static double sin_deg(double d)
{
    if (d == 90.0) return 1.0;
    return sin(d * PI / 180.0);
}

/* ---- one Fresnel row */

/* Appends the row for incidence theta_i (degrees) with cosine cos_i and sine
 * sin_i (both given so that each input form keeps its precision). */
static void fresnel_row(struct buf *b, double n1, double n2, double theta_i_deg, double cos_i,
                        double sin_i)
{
    struct glint_fresnel f;
    double theta_t_deg = NAN, cos_t = NAN;
    glint_fresnel_exact(n1, n2, cos_i, &f);
    if (!f.tir) {
        /* theta_t = atan2(sin_t, cos_t), sin_t = (n1/n2) sin_i: accurate at both
         * ends, where acos(cos_t) or asin(sin_t) would lose digits */
        cos_t = f.cos_theta_t;
        theta_t_deg = (n1 == n2) ? theta_i_deg : atan2(n1 * sin_i / n2, cos_t) * 180.0 / PI;
    }
    buf_num(b, n1, ",");
    buf_num(b, n2, ",");
    buf_num(b, theta_i_deg, ",");
    buf_num(b, cos_i, ",");
    buf_num(b, theta_t_deg, ",");
    buf_num(b, cos_t, ",");
    buf_printf(b, "%d,", f.tir ? 1 : 0);
    buf_num(b, f.rs, ",");
    buf_num(b, f.rp, ",");
    buf_num(b, f.r, ",");
    buf_num(b, f.t, ",");
    buf_num(b, glint_fresnel_schlick(n1, n2, cos_i), ",");
    buf_num(b, glint_fresnel_schlick2(n1, n2, cos_i), "\n");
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
            FRESNEL_HEADER);
}

int glint_cmd_fresnel(int argc, char **argv)
{
    const char *s_n1 = NULL, *s_n2 = NULL, *s_theta = NULL, *s_cos = NULL;
    double n1, n2, theta = 0.0, c = 0.0, s;
    struct buf b = {NULL, 0, 0, 0};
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
        c = cos_deg(theta);
        s = sin_deg(theta);
    } else {
        if (!(c >= 0.0 && c <= 1.0)) {
            fprintf(stderr, "glint fresnel: --cos-i must be between 0 and 1, got %g.\n", c);
            return 3;
        }
        theta = acos(c) * 180.0 / PI;
        s = sqrt((1.0 - c) * (1.0 + c));
    }
    buf_printf(&b, FRESNEL_HEADER);
    fresnel_row(&b, n1, n2, theta, c, s);
    if (b.failed) {
        fprintf(stderr, "glint fresnel: out of memory.\n");
        free(b.data);
        return 4;
    }
    fwrite(b.data, 1, b.len, stdout);
    free(b.data);
    return fflush(stdout) == 0 ? 0 : 4;
}

/* ---- gnuplot */

/* s quoted for a gnuplot single-quoted string ('' stands for '). */
static void gp_quote(struct buf *b, const char *s)
{
    buf_printf(b, "'");
    for (; *s; s++) {
        if (*s == '\'')
            buf_printf(b, "''");
        else
            buf_printf(b, "%c", *s);
    }
    buf_printf(b, "'");
}

/* Writes data (a CSV with one header line) and the plot commands to temporary
 * files beside plot_path, runs gnuplot on them into a temporary SVG, and renames
 * that onto plot_path. `plot_cmds` uses DATA for the data file and sets
 * everything but the terminal and output. Returns an exit code. */
static int run_gnuplot(const char *plot_path, const struct buf *data, const char *plot_cmds)
{
    char data_path[4200], svg_tmp[4200], script_path[4200], base[4200];
    struct glint_error err;
    struct buf script = {NULL, 0, 0, 0};
    const char *p;
    int rc = 4, status = 0;
    pid_t pid;
    char *args[3];
    if (glint_fileio_check_writable(plot_path, &err) != GLINT_OK) {
        fprintf(stderr, "glint curves: %s\n", err.message);
        return 4;
    }
    snprintf(base, sizeof base, "%s.data.csv", plot_path);
    if (glint_fileio_temp_path(base, data_path, sizeof data_path, &err) != GLINT_OK ||
        glint_fileio_temp_path(plot_path, svg_tmp, sizeof svg_tmp, &err) != GLINT_OK) {
        fprintf(stderr, "glint curves: %s\n", err.message);
        return 4;
    }
    snprintf(base, sizeof base, "%s.gp", plot_path);
    if (glint_fileio_temp_path(base, script_path, sizeof script_path, &err) != GLINT_OK) {
        fprintf(stderr, "glint curves: %s\n", err.message);
        return 4;
    }
    buf_printf(&script, "set terminal svg size 900,560 dynamic enhanced "
                        "font 'Helvetica,13' background rgb 'white'\nset output ");
    gp_quote(&script, svg_tmp);
    buf_printf(&script, "\nset encoding utf8\nset datafile separator ','\nset datafile missing ''\n");
    /* substitute DATA by the quoted data path */
    for (p = plot_cmds; *p;) {
        if (strncmp(p, "DATA", 4) == 0) {
            gp_quote(&script, data_path);
            p += 4;
        } else {
            buf_printf(&script, "%c", *p++);
        }
    }
    buf_printf(&script, "\nset output\n");
    if (script.failed || data->failed) {
        fprintf(stderr, "glint curves: out of memory.\n");
        free(script.data);
        return 4;
    }
    {
        FILE *f = fopen(data_path, "w");
        FILE *g = fopen(script_path, "w");
        int ok = f && g && fwrite(data->data, 1, data->len, f) == data->len &&
                 fwrite(script.data, 1, script.len, g) == script.len;
        if (f && fclose(f) != 0) ok = 0;
        if (g && fclose(g) != 0) ok = 0;
        free(script.data);
        if (!ok) {
            fprintf(stderr, "glint curves: cannot write the temporary plot files beside %s.\n",
                    plot_path);
            remove(data_path);
            remove(script_path);
            return 4;
        }
    }
    args[0] = (char *)"gnuplot";
    args[1] = script_path;
    args[2] = NULL;
    if (posix_spawnp(&pid, "gnuplot", NULL, NULL, args, environ) != 0) {
        fprintf(stderr, "glint curves: cannot run gnuplot (is it installed?) for %s.\n",
                plot_path);
    } else if (waitpid(pid, &status, 0) < 0 || !WIFEXITED(status) ||
               WEXITSTATUS(status) != 0) {
        fprintf(stderr, "glint curves: gnuplot failed drawing %s.\n", plot_path);
    } else if (access(svg_tmp, F_OK) != 0) {
        fprintf(stderr, "glint curves: gnuplot wrote no SVG for %s.\n", plot_path);
    } else if (glint_fileio_commit(svg_tmp, plot_path, &err) != GLINT_OK) {
        fprintf(stderr, "glint curves: %s\n", err.message);
    } else {
        rc = 0;
    }
    remove(data_path);
    remove(script_path);
    if (rc != 0) remove(svg_tmp);
    return rc;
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
            CURVES_DEFAULT_STEP_DEG, FRESNEL_HEADER, SNELL_HEADER, CURVES_DEFAULT_BEER_STEPS,
            BEER_HEADER);
}

/* Writes the CSV to -o or stdout. */
static int emit(const struct curves_opts *o, const struct buf *b)
{
    struct glint_error err;
    if (b->failed) {
        fprintf(stderr, "glint curves: out of memory.\n");
        return 4;
    }
    if (o->out) {
        if (glint_fileio_write_atomic(o->out, b->data, b->len, &err) != GLINT_OK) {
            fprintf(stderr, "glint curves: %s\n", err.message);
            return 4;
        }
        return 0;
    }
    fwrite(b->data, 1, b->len, stdout);
    return fflush(stdout) == 0 ? 0 : 4;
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
    /* compare as a double first: 90 / 1e-300 does not fit a long (undefined
     * conversion, which gave a negative row count and an empty curve) */
    if (!(ceil(90.0 / *step - 1e-9) + 1.0 <= (double)CURVES_MAX_ROWS)) {
        fprintf(stderr, "glint curves %s: --step-deg %g gives more than %ld rows.\n", o->kind,
                *step, CURVES_MAX_ROWS);
        return 3;
    }
    *rows = (long)ceil(90.0 / *step - 1e-9) + 1;
    return 0;
}

/* The i-th angle of the sweep; the last row is exactly 90 degrees. */
static double sweep_angle(long i, long rows, double step)
{
    double d = (double)i * step;
    return (i == rows - 1 || d > 90.0) ? 90.0 : d;
}

static void marker_cmds(struct buf *b, double x, const char *label, double ylab)
{
    buf_printf(b,
               "set arrow from %.17g, graph 0 to %.17g, graph 1 nohead dt 2 lw 1.5 "
               "lc rgb 'gray35'\n"
               "set label sprintf('%s %%.2f°', %.17g) at %.17g, graph %g rotate by 90 "
               "offset 1.2,0 tc rgb 'gray25'\n",
               x, x, label, x, x, ylab);
}

static int curves_fresnel(const struct curves_opts *o)
{
    double n1, n2, step, theta_c = 0.0;
    long i, rows;
    int rc = angle_sweep_args(o, &n1, &n2, &step, &rows);
    struct buf b = {NULL, 0, 0, 0};
    if (rc) return rc;
    if (o->out) {
        struct glint_error err;
        if (glint_fileio_check_writable(o->out, &err) != GLINT_OK) {
            fprintf(stderr, "glint curves: %s\n", err.message);
            return 4;
        }
    }
    buf_printf(&b, FRESNEL_HEADER);
    for (i = 0; i < rows; i++) {
        double d = sweep_angle(i, rows, step);
        fresnel_row(&b, n1, n2, d, cos_deg(d), sin_deg(d));
    }
    rc = emit(o, &b);
    if (rc == 0 && o->plot) {
        struct buf cmds = {NULL, 0, 0, 0};
        buf_printf(&cmds,
                   "set title 'Fresnel reflectance, n_1 = %g to n_2 = %g'\n"
                   "set xlabel 'angle of incidence {/Symbol q}_i (degrees)'\n"
                   "set ylabel 'reflectance'\nset xrange [0:90]\nset yrange [0:1.02]\n"
                   "set xtics 10\nset ytics 0.1\nset grid\nset key top left box opaque\n",
                   n1, n2);
        if (glint_critical_angle(n1, n2, &theta_c))
            marker_cmds(&cmds, theta_c * 180.0 / PI, "critical angle", 0.3);
        if (n1 != n2) marker_cmds(&cmds, atan2(n2, n1) * 180.0 / PI, "Brewster", 0.3);
        buf_printf(&cmds,
                   "plot DATA using 3:8 skip 1 with lines lw 2 lc rgb '#1f77b4' title 'R_s', \\\n"
                   "     DATA using 3:9 skip 1 with lines lw 2 lc rgb '#2ca02c' title 'R_p', \\\n"
                   "     DATA using 3:10 skip 1 with lines lw 3 lc rgb '#d62728' title 'R exact', \\\n"
                   "     DATA using 3:12 skip 1 with lines lw 2 dt 2 lc rgb '#9467bd' title 'Schlick', \\\n"
                   "     DATA using 3:13 skip 1 with lines lw 2 dt 4 lc rgb '#ff7f0e' title 'Schlick2'\n");
        rc = cmds.failed ? 4 : run_gnuplot(o->plot, &b, cmds.data);
        free(cmds.data);
    }
    free(b.data);
    return rc;
}

static int curves_snell(const struct curves_opts *o)
{
    double n1, n2, step, theta_c = 0.0;
    long i, rows;
    int rc = angle_sweep_args(o, &n1, &n2, &step, &rows);
    bool has_c;
    struct buf b = {NULL, 0, 0, 0};
    if (rc) return rc;
    if (o->out) {
        struct glint_error err;
        if (glint_fileio_check_writable(o->out, &err) != GLINT_OK) {
            fprintf(stderr, "glint curves: %s\n", err.message);
            return 4;
        }
    }
    has_c = glint_critical_angle(n1, n2, &theta_c);
    buf_printf(&b, SNELL_HEADER);
    for (i = 0; i < rows; i++) {
        double d = sweep_angle(i, rows, step), tt = 0.0;
        bool ok = glint_snell_theta_t(n1, n2, d * PI / 180.0, &tt);
        buf_num(&b, n1, ",");
        buf_num(&b, n2, ",");
        buf_num(&b, d, ",");
        buf_num(&b, ok ? tt * 180.0 / PI : (double)NAN, ",");
        buf_printf(&b, "%d,", ok ? 0 : 1);
        buf_num(&b, has_c ? theta_c * 180.0 / PI : (double)NAN, "\n");
    }
    rc = emit(o, &b);
    if (rc == 0 && o->plot) {
        struct buf cmds = {NULL, 0, 0, 0};
        buf_printf(&cmds,
                   "set title 'Snell refraction, n_1 = %g to n_2 = %g'\n"
                   "set xlabel 'angle of incidence {/Symbol q}_i (degrees)'\n"
                   "set ylabel 'angle of refraction {/Symbol q}_t (degrees)'\n"
                   "set xrange [0:90]\nset yrange [0:90]\nset xtics 10\nset ytics 10\n"
                   "set grid\nset key top left box opaque\n",
                   n1, n2);
        if (has_c) marker_cmds(&cmds, theta_c * 180.0 / PI, "critical angle", 0.35);
        buf_printf(&cmds,
                   "plot DATA using 3:4 skip 1 with lines lw 3 lc rgb '#1f77b4' title '{/Symbol q}_t', \\\n"
                   "     x with lines dt 2 lc rgb 'gray50' title 'no refraction'\n");
        rc = cmds.failed ? 4 : run_gnuplot(o->plot, &b, cmds.data);
        free(cmds.data);
    }
    free(b.data);
    return rc;
}

static int curves_beer(const struct curves_opts *o)
{
    double sigma[3], dmax, steps_d = CURVES_DEFAULT_BEER_STEPS;
    long i, steps;
    int rc;
    struct buf b = {NULL, 0, 0, 0};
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
        char *p, *save = NULL;
        int n = 0;
        if (strlen(o->s_abs) >= sizeof tmp) {
            fprintf(stderr, "glint curves beer: --absorption expects R,G,B.\n");
            return 2;
        }
        strcpy(tmp, o->s_abs);
        for (p = strtok_r(tmp, ",", &save); p; p = strtok_r(NULL, ",", &save)) {
            if (n >= 3 || parse_number("--absorption", p, &sigma[n])) {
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
    if (!(steps_d >= 1.0 && steps_d <= (double)CURVES_MAX_ROWS) || steps_d != floor(steps_d)) {
        fprintf(stderr, "glint curves beer: --steps must be a whole number from 1 to %ld, got "
                        "%g.\n", CURVES_MAX_ROWS, steps_d);
        return 3;
    }
    steps = (long)steps_d;
    if (o->out) {
        struct glint_error err;
        if (glint_fileio_check_writable(o->out, &err) != GLINT_OK) {
            fprintf(stderr, "glint curves: %s\n", err.message);
            return 4;
        }
    }
    buf_printf(&b, BEER_HEADER);
    for (i = 0; i <= steps; i++) {
        double d = i == steps ? dmax : dmax * (double)i / (double)steps;
        glint_vec3 t = glint_beer_transmittance3(glint_vec3_make(sigma[0], sigma[1], sigma[2]), d);
        buf_num(&b, d, ",");
        buf_num(&b, t.x, ",");
        buf_num(&b, t.y, ",");
        buf_num(&b, t.z, "\n");
    }
    rc = emit(o, &b);
    if (rc == 0 && o->plot) {
        struct buf cmds = {NULL, 0, 0, 0};
        buf_printf(&cmds,
                   "set title 'Beer-Lambert transmittance, c = (%g, %g, %g) per unit'\n"
                   "set xlabel 'distance x'\nset ylabel 'transmittance e^{-c x}'\n"
                   "set xrange [0:%.17g]\nset yrange [0:1.02]\nset grid\n"
                   "set key top right box opaque\n"
                   "plot DATA using 1:2 skip 1 with lines lw 3 lc rgb '#d62728' title 'red', \\\n"
                   "     DATA using 1:3 skip 1 with lines lw 3 lc rgb '#2ca02c' title 'green', \\\n"
                   "     DATA using 1:4 skip 1 with lines lw 3 lc rgb '#1f77b4' title 'blue'\n",
                   sigma[0], sigma[1], sigma[2], dmax);
        rc = cmds.failed ? 4 : run_gnuplot(o->plot, &b, cmds.data);
        free(cmds.data);
    }
    free(b.data);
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
