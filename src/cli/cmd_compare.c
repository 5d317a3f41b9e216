/* glint compare: idiff's comparison of two images (OpenImageIO's
 * ImageBufAlgo::compare), its report lines and verdict, an optional heat map of
 * the differences and a JSON form of the metrics. */
#include <math.h>
#include <stddef.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

#include "cli/common.h"
#include "cli/commands.h"
#include "image/compare.h"
#include "image/image_io.h"
#include "util/json.h"
#include "util/fileio.h"

/* Heat-map scale when none is given and the images are identical (max error 0),
 * so the map is all black and the legend still reads 0 .. 1. */
#define DEFAULT_EMPTY_SCALE 1.0

struct compare_opts {
    struct glint_compare_thresholds t;
    const char *diff, *map;
    double scale; /* 0: the max error */
    int json;
};

/* --hardfail X: a difference >= 0, or inf (never fail outright, idiff's default). */
static glint_status parse_hardfail(const char *cmd, const struct glint_opt *opt,
                                   const char *value, void *values)
{
    struct compare_opts *o = values;
    double x;
    if (strcmp(value, "inf") == 0 || strcmp(value, "infinity") == 0) {
        o->t.hardfail = INFINITY;
        return GLINT_OK;
    }
    if (glint_opts_number(cmd, opt, value, 1, &x) != GLINT_OK) return GLINT_EUSAGE;
    if (x < 0.0) return glint_opts_refuse(cmd, "--hardfail must be >= 0, got '%s'.", value);
    o->t.hardfail = x;
    return GLINT_OK;
}

/* --diff-scale S: the top of the heat map's scale, > 0. */
static glint_status parse_scale(const char *cmd, const struct glint_opt *opt, const char *value,
                                void *values)
{
    struct compare_opts *o = values;
    double x;
    if (glint_opts_number(cmd, opt, value, 1, &x) != GLINT_OK) return GLINT_EUSAGE;
    if (!(x > 0.0)) return glint_opts_refuse(cmd, "--diff-scale must be > 0, got '%s'.", value);
    o->scale = x;
    return GLINT_OK;
}

static const struct glint_opt compare_opts[] = {
    {.name = "warnthresh", .kind = GLINT_OPT_NUMBER,
     .offset = offsetof(struct compare_opts, t.warnthresh), .metavar = "X", .min = 0,
     .max = INFINITY, .help = "a channel difference above X warns (default 1e-6)"},
    {.name = "failthresh", .kind = GLINT_OPT_NUMBER,
     .offset = offsetof(struct compare_opts, t.failthresh), .metavar = "X", .min = 0,
     .max = INFINITY, .help = "a channel difference above X fails (default 1e-6)"},
    {.name = "failpercent", .kind = GLINT_OPT_NUMBER,
     .offset = offsetof(struct compare_opts, t.failpercent), .metavar = "P", .min = 0,
     .max = 100, .help = "percent of pixels allowed over failthresh (default 0)"},
    {.name = "hardfail", .kind = GLINT_OPT_CUSTOM, .metavar = "X", .parse = parse_hardfail,
     .help = "any difference above X fails outright (default inf)"},
    {.name = "diff", .kind = GLINT_OPT_TEXT, .offset = offsetof(struct compare_opts, diff),
     .metavar = "OUT.png", .help = "write a heat map of max over RGB of |A - B| with a legend"},
    {.name = "diff-scale", .kind = GLINT_OPT_CUSTOM, .metavar = "S", .parse = parse_scale,
     .help = "difference at the top of the map (default: the max error)"},
    {.name = "diff-map", .kind = GLINT_OPT_CHOICE, .offset = offsetof(struct compare_opts, map),
     .metavar = "M", .choices = "inferno|heat", .help = "colour map: inferno (default) or heat"},
    {.name = "json", .kind = GLINT_OPT_FLAG, .offset = offsetof(struct compare_opts, json),
     .help = "print the metrics as one JSON object instead of text"},
};

static const struct glint_cmd_spec compare_spec = {
    .name = "compare",
    .synopsis = "usage: glint compare A B [--warnthresh X] [--failthresh X] [--failpercent P]\n"
                "                     [--hardfail X] [--diff OUT.png] [--diff-scale S]\n"
                "                     [--diff-map inferno|heat] [--json]\n",
    .about = "Compares two images of the same size channel by channel, as idiff does\n"
             "(OpenImageIO's ImageBufAlgo::compare), on their stored values: EXR floats\n"
             "as they are, integer codes divided by their maximum, no colour conversion.\n",
    .epilogue = "The verdict is idiff's: FAIL if more than P% of the pixels differ by more\n"
                "than failthresh in any channel, or any difference exceeds hardfail; a\n"
                "non-finite difference (NaN or Inf in one image) also fails.\n"
                "Exit status: 0 pass, 1 fail, 2 usage error, 3 sizes differ, 4 an image\n"
                "cannot be read or the heat map cannot be written.\n",
    GLINT_OPTS_TABLE(compare_opts),
    .operands = "two images A and B", .min_operands = 2, .max_operands = 2,
};

/* The shortest decimal that reads back as the same float (as idiff prints
 * pixel values), into buf. */
static const char *short_float(float v, char *buf, size_t size)
{
    int digits;
    for (digits = 1; digits < 9; ++digits) {
        snprintf(buf, size, "%.*g", digits, (double)v);
        if (strtof(buf, NULL) == v) return buf;
    }
    snprintf(buf, size, "%.9g", (double)v);
    return buf;
}

static void print_text(const char *a_path, const char *b_path, const struct glint_image *a,
                       const struct glint_image *b, const struct glint_compare_thresholds *t,
                       const struct glint_compare_result *r)
{
    printf("Comparing \"%s\" and \"%s\"\n", a_path, b_path);
    printf("  Mean error = %g\n", r->mean_error);
    printf("  RMS error = %g\n", r->rms_error);
    printf("  Peak SNR = %g\n", r->psnr_db);
    printf("  Max error  = %g", r->max_error);
    if (r->max_error != 0.0 && r->max_x >= 0 && r->max_x < a->width && r->max_y >= 0 &&
        r->max_y < a->height && r->max_c >= 0 && r->max_c < 3) {
        const size_t i = ((size_t)r->max_y * (size_t)a->width + (size_t)r->max_x) * 3u;
        char v[6][32];
        int k;
        for (k = 0; k < 3; ++k) {
            short_float(a->rgb[i + (size_t)k], v[k], sizeof v[k]);
            short_float(b->rgb[i + (size_t)k], v[3 + k], sizeof v[3 + k]);
        }
        printf(" @ (%d, %d, %c)  values are %s, %s, %s vs %s, %s, %s", r->max_x, r->max_y,
               "RGB"[r->max_c], v[0], v[1], v[2], v[3], v[4], v[5]);
    }
    printf("\n");
    printf("  %lld pixels (%.3g%%) over %g\n", r->nwarn, r->warn_percent, t->warnthresh);
    printf("  %lld pixels (%.3g%%) over %g\n", r->nfail, r->fail_percent, t->failthresh);
    printf("%s\n", r->pass ? "PASS" : "FAIL");
}

/* The metrics as one JSON object on stdout (util/json.h: non-finite numbers are
 * null, doubles round-trip). GLINT_ENOMEM or GLINT_EIO when it cannot be written. */
static glint_status print_json(const char *a_path, const char *b_path,
                               const struct glint_image *a,
                               const struct glint_compare_thresholds *t,
                               const struct glint_compare_result *r, const char *diff,
                               double scale)
{
    char channel[2] = {(r->max_c >= 0 && r->max_c < 3) ? "RGB"[r->max_c] : '?', '\0'};
    struct glint_error err;
    json_t *o = json_pack(
        "{s:s, s:s, s:i, s:i, s:o, s:o, s:o, s:o, s:o, s:o, s:o, s:o, s:i, s:i, s:s, s:I, s:I,"
        " s:o, s:o, s:s?, s:o, s:b}",
        "a", a_path, "b", b_path, "width", a->width, "height", a->height, "warnthresh",
        glint_json_number(t->warnthresh), "failthresh", glint_json_number(t->failthresh),
        "failpercent", glint_json_number(t->failpercent), "hardfail",
        glint_json_number(t->hardfail), "mean_error", glint_json_number(r->mean_error),
        "rms_error", glint_json_number(r->rms_error), "psnr_db", glint_json_number(r->psnr_db),
        "max_error", glint_json_number(r->max_error), "max_x", r->max_x, "max_y", r->max_y,
        "max_channel", channel, "nwarn", (json_int_t)r->nwarn, "nfail", (json_int_t)r->nfail,
        "warn_percent", glint_json_number(r->warn_percent), "fail_percent",
        glint_json_number(r->fail_percent), "diff", diff, "diff_scale",
        glint_json_number(diff ? scale : (double)NAN), "pass", r->pass);
    glint_status st = glint_json_write_stream(stdout, o, "glint compare --json", &err);
    json_decref(o);
    if (st != GLINT_OK) fprintf(stderr, "glint: %s\n", err.message);
    return st;
}

/* Reads A and B; on failure neither is left allocated. */
static glint_status read_pair(const char *const paths[2], struct glint_image *a,
                              struct glint_image *b)
{
    struct glint_error err;
    glint_status st = glint_image_read(paths[0], a, &err);
    if (st != GLINT_OK) return glint_cli_fail(st, &err);
    st = glint_image_read(paths[1], b, &err);
    if (st != GLINT_OK) {
        glint_image_destroy(a);
        return glint_cli_fail(st, &err);
    }
    return GLINT_OK;
}

/* Draws the heat map: GLINT_OK, or the status of the failure (after a message). */
static glint_status draw_heatmap(struct compare_opts *o, const struct glint_image *a,
                                 const struct glint_image *b, const struct glint_compare_result *r)
{
    struct glint_error err;
    glint_status st;
    if (o->scale == 0.0)
        o->scale = (isfinite(r->max_error) && r->max_error > 0.0) ? r->max_error
                                                                 : DEFAULT_EMPTY_SCALE;
    st = glint_compare_heatmap_map(a, b, o->scale, o->map, o->diff, &err);
    if (st != GLINT_OK) return glint_cli_fail(st, &err);
    if (!glint_compare_heatmap_has_labels())
        fprintf(stderr, "glint: note: no font was found for the heat-map legend; its "
                        "ticks are drawn without labels.\n");
    return GLINT_OK;
}

/* idiff's defaults for the thresholds the command line did not give. They are
 * asked for only after parsing: they live in the OpenImageIO bridge, which is
 * loaded on first use (~0.4 s, seconds on a busy machine), and a refused
 * command line should not wait for it. */
static void set_defaults(struct compare_opts *o, const struct glint_opts_result *args)
{
    struct glint_compare_thresholds d;
    glint_compare_thresholds_default(&d);
    if (!glint_opts_given(&compare_spec, args, "warnthresh")) o->t.warnthresh = d.warnthresh;
    if (!glint_opts_given(&compare_spec, args, "failthresh")) o->t.failthresh = d.failthresh;
    if (!glint_opts_given(&compare_spec, args, "failpercent")) o->t.failpercent = d.failpercent;
    if (!glint_opts_given(&compare_spec, args, "hardfail")) o->t.hardfail = d.hardfail;
}

glint_status glint_cmd_compare(int argc, char **argv)
{
    struct compare_opts o = {.map = "inferno"};
    struct glint_opts_result args;
    struct glint_compare_result r;
    struct glint_error err;
    struct glint_image a = {0}, b = {0};
    const char *const *paths = args.operands;
    glint_status st, drawn = GLINT_OK;

    st = glint_opts_parse(&compare_spec, argc, argv, &o, &args);
    if (st != GLINT_OK || args.help) return st;
    set_defaults(&o, &args);
    if ((o.scale > 0.0 || strcmp(o.map, "inferno") != 0) && o.diff == NULL)
        return glint_opts_refuse("compare", "--diff-scale and --diff-map need --diff OUT.png.");
    /* a heat map that cannot be written is refused before any image is read */
    glint_error_clear(&err);
    if (o.diff != NULL && (st = glint_fileio_check_writable(o.diff, &err)) != GLINT_OK)
        return glint_cli_fail(st, &err);
    if ((st = read_pair(paths, &a, &b)) != GLINT_OK) return st;

    /* compare, then draw the heat map if asked */
    st = glint_compare_images(&a, &b, &o.t, &r, &err);
    if (st != GLINT_OK) {
        fprintf(stderr, "glint: %s: %s\n", paths[1], err.message);
    } else {
        if (o.diff != NULL) drawn = draw_heatmap(&o, &a, &b, &r);
        if (o.json) {
            glint_status js = print_json(paths[0], paths[1], &a, &o.t, &r,
                                         drawn == GLINT_OK ? o.diff : NULL, o.scale);
            if (js != GLINT_OK && drawn == GLINT_OK) drawn = js;
        } else {
            print_text(paths[0], paths[1], &a, &b, &o.t, &r);
            if (o.diff != NULL && drawn == GLINT_OK)
                printf("Heat map: %s (max over RGB of |A - B|, %s, top of the scale %g)\n",
                       o.diff, o.map, o.scale);
        }
        st = drawn != GLINT_OK ? drawn : r.pass ? GLINT_OK : GLINT_ECOMPARE;
    }
    glint_image_destroy(&a);
    glint_image_destroy(&b);
    return st;
}
