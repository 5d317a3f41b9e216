/* glint compare: idiff's comparison of two images (OpenImageIO's
 * ImageBufAlgo::compare), its report lines and verdict, an optional heat map of
 * the differences and a JSON form of the metrics. */
#include <math.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

#include "cli/args.h"
#include "cli/commands.h"
#include "image/compare.h"
#include "image/image_io.h"

/* Heat-map scale when none is given and the images are identical (max error 0),
 * so the map is all black and the legend still reads 0 .. 1. */
#define DEFAULT_EMPTY_SCALE 1.0

static void usage(FILE *f)
{
    fprintf(f,
            "usage: glint compare A B [--warnthresh X] [--failthresh X] [--failpercent P]\n"
            "                     [--hardfail X] [--diff OUT.png] [--diff-scale S]\n"
            "                     [--diff-map inferno|heat] [--json]\n"
            "\n"
            "Compares two images of the same size channel by channel, as idiff does\n"
            "(OpenImageIO's ImageBufAlgo::compare), on their stored values: EXR floats\n"
            "as they are, integer codes divided by their maximum, no colour conversion.\n"
            "\n"
            "  --warnthresh X   a channel difference above X warns (default 1e-6)\n"
            "  --failthresh X   a channel difference above X fails (default 1e-6)\n"
            "  --failpercent P  percent of pixels allowed over failthresh (default 0)\n"
            "  --hardfail X     any difference above X fails outright (default inf)\n"
            "  --diff OUT.png   write a heat map of max over RGB of |A - B| with a legend\n"
            "  --diff-scale S   difference shown at the top of the map (default: the\n"
            "                   max error)\n"
            "  --diff-map M     colour map: inferno (default) or heat\n"
            "  --json           print the metrics as one JSON object instead of text\n"
            "\n"
            "The verdict is idiff's: FAIL if more than P%% of the pixels differ by more\n"
            "than failthresh in any channel, or any difference exceeds hardfail; a\n"
            "non-finite difference (NaN or Inf in one image) also fails.\n"
            "Exit status: 0 pass, 1 fail, 2 usage error, 3 sizes differ, 4 an image\n"
            "cannot be read or the heat map cannot be written.\n");
}

/* A threshold: a finite number >= 0, or "inf" (only where infinity makes sense). */
static int parse_threshold(const char *option, const char *text, int allow_inf, double *out)
{
    if (text != NULL && allow_inf && (strcmp(text, "inf") == 0 || strcmp(text, "infinity") == 0)) {
        *out = INFINITY;
        return 0;
    }
    if (glint_args_double(option, text, out) != 0) return -1;
    if (*out < 0.0) {
        fprintf(stderr, "glint: %s must be >= 0, got '%s'.\n", option, text);
        return -1;
    }
    return 0;
}

/* JSON has no infinity: non-finite numbers become null. */
static void json_number(const char *key, double v, int last)
{
    if (isfinite(v))
        printf("  \"%s\": %.17g%s\n", key, v, last ? "" : ",");
    else
        printf("  \"%s\": null%s\n", key, last ? "" : ",");
}

static void json_string(const char *key, const char *s)
{
    const unsigned char *p;
    printf("  \"%s\": ", key);
    if (s == NULL) {
        printf("null,\n");
        return;
    }
    putchar('"');
    for (p = (const unsigned char *)s; *p; ++p) {
        if (*p == '"' || *p == '\\')
            printf("\\%c", *p);
        else if (*p < 0x20)
            printf("\\u%04x", *p);
        else
            putchar(*p);
    }
    printf("\",\n");
}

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

static void print_json(const char *a_path, const char *b_path, const struct glint_image *a,
                       const struct glint_compare_thresholds *t,
                       const struct glint_compare_result *r, const char *diff, double scale)
{
    printf("{\n");
    json_string("a", a_path);
    json_string("b", b_path);
    printf("  \"width\": %d,\n  \"height\": %d,\n", a->width, a->height);
    json_number("warnthresh", t->warnthresh, 0);
    json_number("failthresh", t->failthresh, 0);
    json_number("failpercent", t->failpercent, 0);
    json_number("hardfail", t->hardfail, 0);
    json_number("mean_error", r->mean_error, 0);
    json_number("rms_error", r->rms_error, 0);
    json_number("psnr_db", r->psnr_db, 0);
    json_number("max_error", r->max_error, 0);
    printf("  \"max_x\": %d,\n  \"max_y\": %d,\n  \"max_channel\": \"%c\",\n", r->max_x,
           r->max_y, (r->max_c >= 0 && r->max_c < 3) ? "RGB"[r->max_c] : '?');
    printf("  \"nwarn\": %lld,\n  \"nfail\": %lld,\n", r->nwarn, r->nfail);
    json_number("warn_percent", r->warn_percent, 0);
    json_number("fail_percent", r->fail_percent, 0);
    json_string("diff", diff);
    json_number("diff_scale", diff ? scale : (double)NAN, 0);
    printf("  \"pass\": %s\n}\n", r->pass ? "true" : "false");
}

int glint_cmd_compare(int argc, char **argv)
{
    struct glint_compare_thresholds t;
    struct glint_compare_result r;
    struct glint_error err;
    struct glint_image a = {0}, b = {0};
    const char *paths[2] = {NULL, NULL};
    const char *diff = NULL, *map = "inferno";
    double scale = 0.0;
    int have_scale = 0, json = 0, npaths = 0, i, code;
    glint_status st;

    glint_compare_thresholds_default(&t);

    /* parse the command line */
    for (i = 1; i < argc; ++i) {
        const char *arg = argv[i];
        const char *v;
        if (glint_args_is_help(arg)) {
            usage(stdout);
            return 0;
        } else if (strcmp(arg, "--json") == 0) {
            json = 1;
        } else if (strcmp(arg, "--warnthresh") == 0 || strcmp(arg, "--failthresh") == 0 ||
                   strcmp(arg, "--failpercent") == 0 || strcmp(arg, "--hardfail") == 0 ||
                   strcmp(arg, "--diff-scale") == 0) {
            double x;
            if ((v = glint_args_value(argc, argv, &i)) == NULL) return 2;
            if (parse_threshold(arg, v, strcmp(arg, "--hardfail") == 0, &x) != 0) return 2;
            if (strcmp(arg, "--warnthresh") == 0) {
                t.warnthresh = x;
            } else if (strcmp(arg, "--failthresh") == 0) {
                t.failthresh = x;
            } else if (strcmp(arg, "--hardfail") == 0) {
                t.hardfail = x;
            } else if (strcmp(arg, "--failpercent") == 0) {
                if (x > 100.0) {
                    fprintf(stderr, "glint: --failpercent must be between 0 and 100, got '%s'.\n",
                            v);
                    return 2;
                }
                t.failpercent = x;
            } else {
                if (!(x > 0.0)) {
                    fprintf(stderr, "glint: --diff-scale must be > 0, got '%s'.\n", v);
                    return 2;
                }
                scale = x;
                have_scale = 1;
            }
        } else if (strcmp(arg, "--diff") == 0) {
            if ((diff = glint_args_value(argc, argv, &i)) == NULL) return 2;
        } else if (strcmp(arg, "--diff-map") == 0) {
            if ((map = glint_args_value(argc, argv, &i)) == NULL) return 2;
            if (strcmp(map, "inferno") != 0 && strcmp(map, "heat") != 0) {
                fprintf(stderr, "glint: --diff-map expects inferno or heat, got '%s'.\n", map);
                return 2;
            }
        } else if (arg[0] == '-' && arg[1] != '\0') {
            fprintf(stderr, "glint: compare: unknown option '%s' (see glint compare --help).\n",
                    arg);
            return 2;
        } else {
            if (npaths == 2) {
                fprintf(stderr, "glint: compare takes two images; '%s' is a third.\n", arg);
                return 2;
            }
            paths[npaths++] = arg;
        }
    }
    if (npaths != 2) {
        fprintf(stderr, "glint: compare needs two images A and B (see glint compare --help).\n");
        return 2;
    }
    if ((have_scale || strcmp(map, "inferno") != 0) && diff == NULL) {
        fprintf(stderr, "glint: --diff-scale and --diff-map need --diff OUT.png.\n");
        return 2;
    }

    /* read both images */
    if (glint_image_read(paths[0], &a, &err) != GLINT_OK) {
        fprintf(stderr, "glint: %s\n", err.message);
        return 4;
    }
    if (glint_image_read(paths[1], &b, &err) != GLINT_OK) {
        fprintf(stderr, "glint: %s\n", err.message);
        free(a.rgb);
        return 4;
    }

    /* compare, then draw the heat map if asked */
    st = glint_compare_images(&a, &b, &t, &r, &err);
    if (st != GLINT_OK) {
        fprintf(stderr, "glint: %s: %s\n", paths[1], err.message);
        free(a.rgb);
        free(b.rgb);
        return (int)st;
    }
    code = r.pass ? 0 : 1;
    if (diff != NULL) {
        if (!have_scale)
            scale = (isfinite(r.max_error) && r.max_error > 0.0) ? r.max_error
                                                                  : DEFAULT_EMPTY_SCALE;
        st = glint_compare_heatmap_map(&a, &b, scale, map, diff, &err);
        if (st != GLINT_OK) {
            fprintf(stderr, "glint: %s\n", err.message);
            code = (int)st;
        } else if (!glint_compare_heatmap_has_labels()) {
            fprintf(stderr, "glint: note: no font was found for the heat-map legend; its "
                            "ticks are drawn without labels.\n");
        }
    }
    if (json)
        print_json(paths[0], paths[1], &a, &t, &r, (diff && code <= 1) ? diff : NULL, scale);
    else {
        print_text(paths[0], paths[1], &a, &b, &t, &r);
        if (diff != NULL && code <= 1)
            printf("Heat map: %s (max over RGB of |A - B|, %s, top of the scale %g)\n", diff,
                   map, scale);
    }
    free(a.rgb);
    free(b.rgb);
    return code;
}
