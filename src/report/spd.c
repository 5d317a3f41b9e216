/* glint report: the SPD scenes' named deviations and their own limits (spd.h).
 * Each limit is the fraction measured by `glint report` at GLINT_REPORT_SPD_SIZE
 * (POV-Ray 3.7, 128 x 128), rounded outwards to a whole percent with at least
 * half a percent to spare (both renderers are deterministic: the margin covers a
 * POV-Ray build that rounds differently, not noise), so a change beyond the
 * deviation's size still fails the scene. A family's deviation is
 * proved to be the only difference by its control in tests/nff/nff_reference.sh:
 * the same files without it match POV-Ray on every pixel. */
#define _POSIX_C_SOURCE 200809L
#include "report/spd.h"

#include <stdio.h>
#include <string.h>

/* gears: every fifth gear is glass (T 0.8, index 1.1) built of polygons. */
static const struct glint_report_spd_limits GEARS_LIMITS[] = {
    {"gears-1", 63.0, 28.0, "measured 64.05 % within 1/255, 26.61 % over 0.02"},
    {"gears-2", 79.0, 13.0, "measured 80.31 % within 1/255, 12.50 % over 0.02"},
    {"gears-3", 86.0, 11.0, "measured 87.12 % within 1/255, 9.89 % over 0.02"},
};

/* teapot: the Bezier patches cut into `pp` triangles with the patches' normals. */
static const struct glint_report_spd_limits TEAPOT_LIMITS[] = {
    {"teapot-1", 86.0, 14.0, "measured 86.73 % within 1/255, 12.52 % over 0.02"},
    {"teapot-2", 87.0, 12.0, "measured 87.56 % within 1/255, 10.96 % over 0.02"},
    {"teapot-3", 88.0, 9.0, "measured 89.33 % within 1/255, 8.00 % over 0.02"},
};

/* rings-1: the wall is a square of two triangles whose shared diagonal crosses
 * the image; at 128 x 128 13 pixel centres lie on it within POV-Ray's
 * rounding. The deviation is 13 pixels (0.079 %), so the limit is a tenth of a
 * percent, not a whole one. */
static const struct glint_report_spd_limits RINGS_LIMITS[] = {
    {"rings-1", 99.9, 0.1, "measured 99.92 % within 1/255, 0.079 % over 0.02 (13 pixels)"},
};

#define COUNT(a) ((int)(sizeof(a) / sizeof((a)[0])))

static const struct glint_report_spd_deviation DEVIATIONS[] = {
    {"gears", "transparent_polygons",
     "A glint triangle bounds no solid, so rays cross the glass gears' polygons unbent and "
     "each crossing costs a trace level; POV-Ray bends the ray at every triangle and does "
     "not count unbent crossings.",
     "the same files with the glass made opaque (T 0) match POV-Ray on every pixel "
     "(tests/nff/nff_reference.sh)",
     COUNT(GEARS_LIMITS), GEARS_LIMITS},
    {"teapot", "interpolated_normals",
     "Where a pp triangle's interpolated normal and its face disagree about a light "
     "(silhouettes, the shadow terminator, the spout against the body) glint and POV-Ray "
     "light the point differently.",
     "the same mesh with flat triangles (p) matches POV-Ray on every pixel "
     "(tests/nff/nff_reference.sh)",
     COUNT(TEAPOT_LIMITS), TEAPOT_LIMITS},
    {"rings", "povray_triangle_leak",
     "POV-Ray's ray/triangle test is not watertight: its rays pass between the wall's two "
     "triangles on their shared diagonal and see the background; glint's watertight test "
     "hits the wall there.",
     "tests/nff/test_triangle.c aims 10^7 rays at the shared edges of a closed mesh: none "
     "passes",
     COUNT(RINGS_LIMITS), RINGS_LIMITS},
};

const struct glint_report_spd_deviation *
glint_report_spd_deviation(const char *name, const struct glint_report_spd_limits **limits)
{
    int k, i;
    *limits = NULL;
    for (k = 0; k < COUNT(DEVIATIONS); k++) {
        const struct glint_report_spd_deviation *d = &DEVIATIONS[k];
        size_t n = strlen(d->family);
        if (strncmp(name, d->family, n) != 0 || name[n] != '-') continue;
        for (i = 0; i < d->count; i++)
            if (strcmp(d->limits[i].scene, name) == 0) {
                *limits = &d->limits[i];
                return d;
            }
    }
    return NULL;
}

/* Puts the deviation first in s->devs (the exporter's own follow; the last one
 * drops out when the list is full, and is counted). */
static void record_deviation(struct glint_report_scene *s,
                             const struct glint_report_spd_deviation *d)
{
    struct glint_report_deviation *first = &s->devs[0];
    if (s->dev_count == GLINT_POVRAY_DEVIATION_MAX) {
        s->dev_count--;
        s->dev_dropped++;
    }
    memmove(&s->devs[1], &s->devs[0], (size_t)s->dev_count * sizeof s->devs[0]);
    memset(first, 0, sizeof *first);
    snprintf(first->dev.id, sizeof first->dev.id, "%s", d->id);
    first->dev.severity = GLINT_POVRAY_APPROX;
    first->dev.object = -1;
    snprintf(first->dev.text, sizeof first->dev.text, "%s", d->text);
    s->dev_count++;
    s->dev_approx++;
}

void glint_report_spd_judge(struct glint_report_scene *s, int report_size)
{
    const struct glint_report_spd_limits *lim;
    const struct glint_report_spd_deviation *d = glint_report_spd_deviation(s->name, &lim);
    if (!s->spd || d == NULL) return;
    record_deviation(s, d);
    if (!report_size) {
        snprintf(s->thr.reason, sizeof s->thr.reason,
                 "%s: its limits were measured at %d x %d, not this size, so the default "
                 "bar applies",
                 d->id, GLINT_REPORT_SPD_SIZE, GLINT_REPORT_SPD_SIZE);
        return;
    }
    s->thr.min_within = lim->min_within;
    s->thr.max_over = lim->max_over;
    snprintf(s->thr.source, sizeof s->thr.source, "src/report/spd.c: %s (%s)", d->id, lim->scene);
    snprintf(s->thr.reason, sizeof s->thr.reason, "%s; %s; control: %s", d->id, lim->measured,
             d->control);
}
