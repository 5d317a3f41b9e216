/* Unit tests of the report's pieces: the thresholds file, the parser of the
 * validation suites' tables, the escaping of HTML and CSV text, and the
 * plots (argument checks, the gnuplot script, the SVG gnuplot draws, and the
 * message when gnuplot is missing). */
#define _POSIX_C_SOURCE 200809L
#include <setjmp.h>
#include <stdarg.h>
#include <stddef.h>
#include <stdint.h>

#include <cmocka.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>
#include <sys/stat.h>
#include <unistd.h>

#include "../common/glint_test.h"
#include "util/plot.h"
#include "report/report.h"
#include "report/report_internal.h"
#include "report/spd.h"
#include "util/textbuf.h"
#include "util/fileio.h"

static char tmpdir[256];

static void write_text(const char *path, const char *text)
{
    FILE *f = fopen(path, "w");
    assert_non_null(f);
    fputs(text, f);
    fclose(f);
}

static void test_thresholds(void **state)
{
    char path[512];
    struct glint_report_thresholds t;
    struct glint_error err;
    int found = -1;
    (void)state;
    snprintf(path, sizeof path, "%s/thresholds.txt", tmpdir);
    write_text(path, "# comment\n\n"
                     "default   99.5  0.05   # edges\n"
                     "glassy    90    2      # fresnel_schlick (measured 91 %)\n");
    assert_int_equal(glint_report_thresholds_load(path, "glassy", &t, &found, &err), GLINT_OK);
    assert_int_equal(found, 1);
    glint_assert_near(t.min_within, 90.0, 0.0);
    glint_assert_near(t.max_over, 2.0, 0.0);
    glint_assert_near(t.within_error, 1.0 / 255.0, 0.0);
    glint_assert_near(t.over_error, 0.02, 0.0);
    assert_string_equal(t.reason, "fresnel_schlick (measured 91 %)");
    assert_int_equal(glint_report_thresholds_load(path, "other", &t, &found, &err), GLINT_OK);
    glint_assert_near(t.min_within, 99.5, 0.0);
    glint_assert_near(t.max_over, 0.05, 0.0);
    assert_string_equal(t.reason, "edges");

    /* a missing file: the built-in defaults */
    snprintf(path, sizeof path, "%s/none.txt", tmpdir);
    assert_int_equal(glint_report_thresholds_load(path, "x", &t, &found, &err), GLINT_OK);
    assert_int_equal(found, 0);
    glint_assert_near(t.min_within, 99.9, 0.0);
    glint_assert_near(t.max_over, 0.01, 0.0);
    assert_string_equal(t.source, "built-in default");

    /* malformed lines name their line number */
    snprintf(path, sizeof path, "%s/bad.txt", tmpdir);
    write_text(path, "# header\n\ndefault 99.9 0.01\nscene 101 0\n");
    assert_int_equal(glint_report_thresholds_load(path, "scene", &t, NULL, &err), GLINT_EINVALID);
    assert_non_null(strstr(err.message, "bad.txt:4:"));
    write_text(path, "default 99.9\n");
    assert_int_equal(glint_report_thresholds_load(path, "x", &t, NULL, &err), GLINT_EINVALID);
    assert_non_null(strstr(err.message, "bad.txt:1:"));
}

static const char *const SUITE_TEXT =
    "\nvalidation suite: fresnel\n"
    "check                                                                   worst tolerance          samples  where\n"
    "Rs vs MPFR                                                 ok             0.5 <= 8               3000000  air->water cos_i=0.73065996722214654\n"
    "                                                                          ulp\n"
    "T vs MPFR                                                  FAIL        799.26 <= 8               3000000  air->vacuum cos_i=0.024077952519274793\n"
    "                                                                          ulp\n"
    "TIR exactly when the exact k < 0                           ok               0 <= 0               3000000  -\n"
    "                                                                   mismatches\n"
    "fresnel: 1 of 3 checks failed\n"
    "fresnel: 12.80 s; sweep written to /tmp/rv/validation_fresnel.csv\n";

static const char *const SUITE_TEXT_UNIT_INLINE =
    "validation suite: critical\n"
    "check                                                                  worst unit                     tolerance         samples  where\n"
    "critical angle vs MPFR asin(n2/n1)                         ok        0.80936 ulp                      <= 4                   15  glass1.5->air theta_c=41.825178222197778 deg\n"
    "theta_t vs MPFR                                            FAIL          12.5 ulp + sin(theta_i) cond  <= 8                481468  -\n"
    "critical: 1 of 2 checks failed\n";

static void test_suite_table(void **state)
{
    struct glint_report_suite *s = calloc(1, sizeof *s);
    (void)state;
    assert_non_null(s);
    glint_report_parse_suite_table(SUITE_TEXT, s);
    assert_int_equal(s->checks, 3);
    assert_int_equal(s->failed, 1);
    assert_string_equal(s->check[0].name, "Rs vs MPFR");
    assert_true(s->check[0].ok);
    glint_assert_near(s->check[0].worst, 0.5, 0.0);
    glint_assert_near(s->check[0].tolerance, 8.0, 0.0);
    assert_true(s->check[0].samples == 3000000);
    assert_string_equal(s->check[0].unit, "ulp");
    assert_string_equal(s->check[0].where, "air->water cos_i=0.73065996722214654");
    assert_false(s->check[1].ok);
    glint_assert_near(s->check[1].worst, 799.26, 0.0);
    assert_string_equal(s->check[2].name, "TIR exactly when the exact k < 0");
    assert_string_equal(s->check[2].unit, "mismatches");
    assert_string_equal(s->summary, "fresnel: 1 of 3 checks failed");

    /* the layout with the unit beside the worst value */
    glint_report_parse_suite_table(SUITE_TEXT_UNIT_INLINE, s);
    assert_int_equal(s->checks, 2);
    assert_int_equal(s->failed, 1);
    assert_string_equal(s->check[0].name, "critical angle vs MPFR asin(n2/n1)");
    glint_assert_near(s->check[0].worst, 0.80936, 0.0);
    assert_string_equal(s->check[0].unit, "ulp");
    glint_assert_near(s->check[0].tolerance, 4.0, 0.0);
    assert_true(s->check[0].samples == 15);
    assert_string_equal(s->check[0].where, "glass1.5->air theta_c=41.825178222197778 deg");
    assert_string_equal(s->check[1].unit, "ulp + sin(theta_i) cond");
    assert_false(s->check[1].ok);
    assert_string_equal(s->check[1].where, "-");
    free(s);
}

static void test_escaping(void **state)
{
    struct glint_textbuf b;
    (void)state;
    glint_textbuf_init(&b);
    glint_textbuf_html(&b, "a<b & \"c\" 'd'>");
    assert_string_equal(b.data, "a&lt;b &amp; &quot;c&quot; &#39;d&#39;&gt;");
    glint_textbuf_free(&b);
    /* JSON escaping and numbers: util/json.h, tests/util/test_names_json.c */
    glint_textbuf_csv_field(&b, "plain");
    glint_textbuf_puts(&b, "|");
    glint_textbuf_csv_field(&b, "a,\"b\"");
    assert_string_equal(b.data, "plain|\"a,\"\"b\"\"\"");
    glint_textbuf_free(&b);
}

/* The SPD deviations: a scene of the table gets its deviation and limits (and its
 * judgement replaces the default bar only at the SPD size); a name outside it,
 * another family's or a look-alike, gets none. */
static void test_spd_deviations(void **state)
{
    const struct glint_report_spd_limits *lim;
    const struct glint_report_spd_deviation *d;
    struct glint_report_scene s;
    static const char *const none[] = {"balls-1", "gears-10", "gears-", "gearsx-1", "teapot",
                                       "rings-2", "tetra-3", ""};
    size_t k;
    (void)state;
    d = glint_report_spd_deviation("gears-2", &lim);
    assert_non_null(d);
    assert_string_equal(d->id, "transparent_polygons");
    assert_non_null(lim);
    assert_string_equal(lim->scene, "gears-2");
    assert_true(lim->min_within > 0.0 && lim->min_within < 99.9);
    d = glint_report_spd_deviation("teapot-3", &lim);
    assert_non_null(d);
    assert_string_equal(d->id, "interpolated_normals");
    assert_non_null(glint_report_spd_deviation("rings-1", &lim));
    for (k = 0; k < sizeof none / sizeof none[0]; k++) {
        assert_null(glint_report_spd_deviation(none[k], &lim));
        assert_null(lim);
    }
    /* judged: the deviation first, the own limits at the SPD size only */
    memset(&s, 0, sizeof s);
    snprintf(s.name, sizeof s.name, "gears-1");
    s.spd = 1;
    s.dev_count = 1;
    snprintf(s.devs[0].dev.id, sizeof s.devs[0].dev.id, "ior_matched");
    glint_report_thresholds_default(&s.thr);
    glint_report_spd_judge(&s, 0);
    assert_int_equal(s.dev_count, 2);
    assert_string_equal(s.devs[0].dev.id, "transparent_polygons");
    assert_string_equal(s.devs[1].dev.id, "ior_matched");
    assert_true(s.thr.min_within == 99.9);
    s.dev_count = 0;
    glint_report_spd_judge(&s, 1);
    assert_true(s.thr.min_within < 99.9);
    assert_non_null(strstr(s.thr.source, "spd.c"));
    /* a full list keeps its length and counts the one that dropped out */
    s.dev_count = GLINT_POVRAY_DEVIATION_MAX;
    s.dev_dropped = 0;
    glint_report_spd_judge(&s, 1);
    assert_int_equal(s.dev_count, GLINT_POVRAY_DEVIATION_MAX);
    assert_int_equal(s.dev_dropped, 1);
    /* a YAML scene of that name is not judged as an SPD scene */
    memset(&s, 0, sizeof s);
    snprintf(s.name, sizeof s.name, "gears-1");
    glint_report_thresholds_default(&s.thr);
    glint_report_spd_judge(&s, 1);
    assert_int_equal(s.dev_count, 0);
    assert_true(s.thr.min_within == 99.9);
}

static void test_plot_arguments(void **state)
{
    struct glint_plot p;
    struct glint_error err;
    char path[512];
    (void)state;
    memset(&p, 0, sizeof p);
    snprintf(path, sizeof path, "%s/p.svg", tmpdir);
    p.xmin = 0;
    p.xmax = 0; /* empty range */
    p.ymax = 1;
    p.xtick = p.ytick = 0.5;
    assert_int_equal(glint_plot_write_svg(path, &p, &err), GLINT_EINVALID);
    p.xmax = 2;
    p.xtick = -1; /* negative tick spacing */
    assert_int_equal(glint_plot_write_svg(path, &p, &err), GLINT_EINVALID);
    p.xtick = 0.5;
    p.logy = 1; /* log axis from 0 */
    assert_int_equal(glint_plot_write_svg(path, &p, &err), GLINT_EINVALID);
    p.yauto = 1; /* ... is fine when the range comes from the data */
    p.nseries = GLINT_PLOT_SERIES_MAX + 1;
    assert_int_equal(glint_plot_write_svg(path, &p, &err), GLINT_EINVALID);
    assert_int_equal(access(path, F_OK), -1);
}

static const double plot_x[4] = {0, 1, 1.5, 2}, plot_y[4] = {0.25, 0.5, (double)NAN, 1};

static void sample_plot(struct glint_plot *p)
{
    memset(p, 0, sizeof *p);
    p->title = "a < b";
    p->xlabel = "incidence (degrees)";
    p->ylabel = "reflectance";
    p->xmax = 2;
    p->ymax = 1;
    p->xtick = p->ytick = 0.5;
    p->series[0] = (struct glint_plot_series){"y & x", plot_x, plot_y, 4, "#ff0000", 0, 0, NULL};
    p->series[1] = (struct glint_plot_series){"second", plot_x, plot_x, 4, "#0000ff", 1, 0, NULL};
    p->nseries = 2;
    p->markers[0] = (struct glint_plot_marker){1.25, "critical"};
    p->nmarkers = 1;
}

/* The script carries every point inline, breaks the line at the NaN, and sets
 * the labels and the marker. */
static void test_plot_script(void **state)
{
    struct glint_plot p;
    struct glint_textbuf b;
    struct glint_error err;
    (void)state;
    sample_plot(&p);
    glint_textbuf_init(&b);
    assert_int_equal(glint_plot_script(&b, &p, "out.svg", &err), GLINT_OK);
    assert_non_null(strstr(b.data, "$d0 << EOD\n0 0.25\n1 0.5\n\n2 1\nEOD\n"));
    assert_non_null(strstr(b.data, "$d1 << EOD\n0 0\n1 1\n1.5 1.5\n2 2\nEOD\n"));
    assert_non_null(strstr(b.data, "set output 'out.svg'"));
    assert_non_null(strstr(b.data, "set xlabel 'incidence (degrees)'"));
    assert_non_null(strstr(b.data, "set arrow from 1.25, graph 0 to 1.25, graph 1"));
    assert_non_null(strstr(b.data, "title 'y & x'"));
    assert_null(strstr(b.data, "logscale"));
    glint_textbuf_free(&b);
    /* a quote in a label is doubled for gnuplot, and log axes are passed on */
    p.title = "it's";
    p.logy = 1;
    p.ymin = 1e-3;
    glint_textbuf_init(&b);
    assert_int_equal(glint_plot_script(&b, &p, "out.svg", &err), GLINT_OK);
    assert_non_null(strstr(b.data, "set title 'it''s'"));
    assert_non_null(strstr(b.data, "set logscale y"));
    glint_textbuf_free(&b);
}

/* gnuplot draws the SVG: fixed size, both series, the escaped labels, the
 * marker, and no temporary files left beside it. */
static void test_plot_svg(void **state)
{
    struct glint_plot p;
    struct glint_error err;
    char path[512], cmd[600];
    char *text = NULL;
    size_t len = 0;
    glint_status st;
    (void)state;
    sample_plot(&p);
    snprintf(path, sizeof path, "%s/plot/p.svg", tmpdir);
    snprintf(cmd, sizeof cmd, "%s/plot", tmpdir);
    assert_int_equal(mkdir(cmd, 0700), 0);
    st = glint_plot_write_svg(path, &p, &err);
    if (st != GLINT_OK && strstr(err.message, "not installed")) {
        print_message("gnuplot is not installed: %s\n", err.message);
        skip();
    }
    assert_int_equal(st, GLINT_OK);
    assert_int_equal(glint_fileio_read_all(path, &text, &len, &err), GLINT_OK);
    assert_non_null(strstr(text, "<svg"));
    assert_non_null(strstr(text, "width=\"640\" height=\"400\""));
    assert_non_null(strstr(text, "a &lt; b"));
    assert_non_null(strstr(text, "y &amp; x"));
    assert_non_null(strstr(text, "second"));
    assert_non_null(strstr(text, "incidence (degrees)"));
    assert_non_null(strstr(text, "reflectance"));
    assert_non_null(strstr(text, "critical"));
    assert_non_null(strstr(text, "rgb(255,   0,   0)")); /* the first series' colour */
    assert_non_null(strstr(text, "rgb(  0,   0, 255)")); /* the second's */
    free(text);
    /* only p.svg in the directory: the script, error log and temporary SVG are gone */
    snprintf(cmd, sizeof cmd, "test \"$(ls -A %s/plot)\" = p.svg", tmpdir);
    assert_int_equal(system(cmd), 0);
}

/* Without gnuplot on PATH the plot fails with GLINT_EIO and says why. */
static void test_plot_without_gnuplot(void **state)
{
    struct glint_plot p;
    struct glint_error err;
    char path[512], *old = getenv("PATH"), *saved = old ? strdup(old) : NULL;
    glint_status st;
    (void)state;
    sample_plot(&p);
    snprintf(path, sizeof path, "%s/nognuplot.svg", tmpdir);
    setenv("PATH", tmpdir, 1);
    st = glint_plot_write_svg(path, &p, &err);
    if (saved) {
        setenv("PATH", saved, 1);
        free(saved);
    }
    assert_int_equal(st, GLINT_EIO);
    assert_non_null(strstr(err.message, "gnuplot"));
    assert_non_null(strstr(err.message, "not installed"));
    assert_int_equal(access(path, F_OK), -1);
}

int main(void)
{
    const struct CMUnitTest tests[] = {
        cmocka_unit_test(test_thresholds),
        cmocka_unit_test(test_suite_table),
        cmocka_unit_test(test_escaping),
        cmocka_unit_test(test_spd_deviations),
        cmocka_unit_test(test_plot_arguments),
        cmocka_unit_test(test_plot_script),
        cmocka_unit_test(test_plot_svg),
        cmocka_unit_test(test_plot_without_gnuplot),
    };
    int rc;
    snprintf(tmpdir, sizeof tmpdir, "/tmp/glint-report-unit-XXXXXX");
    if (mkdtemp(tmpdir) == NULL) return 1;
    rc = cmocka_run_group_tests(tests, NULL, NULL);
    {
        char cmd[300];
        snprintf(cmd, sizeof cmd, "rm -rf '%s'", tmpdir);
        if (system(cmd) != 0) fprintf(stderr, "could not remove %s\n", tmpdir);
    }
    return rc;
}
