/* glint report: the SPD scenes (Eric Haines' Standard Procedural Databases,
 * docs/nff.md) beside the YAML scenes. `glint report` takes every
 * SCENES/spd/NAME.nff after SCENES/NAME.yaml, renders each at GLINT_REPORT_SPD_SIZE
 * square (unless --width/--height say otherwise) and compares it with POV-Ray
 * like any other scene. Two families carry a deviation the exporter cannot
 * remove (gears' glass polygons, teapot's interpolated normals), and rings-1
 * shows POV-Ray's non-watertight triangles: the report names the deviation and
 * judges those scenes against their own measured limits (the table in spd.c);
 * every other SPD scene is held to the default bar.
 * Internal to src/report. */
#ifndef GLINT_REPORT_SPD_H
#define GLINT_REPORT_SPD_H

#include "report/report_internal.h"

/* The directory under SCENES that holds the SPD scenes. */
#define GLINT_REPORT_SPD_DIR "spd"

/* The side of the square the SPD scenes are rendered at (their files say 512):
 * 21 scenes at 512 x 512 cost POV-Ray alone ~40 s of a report that takes ~6 min,
 * at 128 x 128 they add ~20 s (most of it POV-Ray's start-up), and every
 * object of the size-1 to size-3 scenes still covers several pixels. */
#define GLINT_REPORT_SPD_SIZE 128

/* A deviation of an SPD family, the scenes it shows in and, per scene, the limits
 * measured at GLINT_REPORT_SPD_SIZE. */
struct glint_report_spd_limits {
    const char *scene;    /* "gears-1" */
    double min_within;    /* percent of pixels within 1/255 the scene must reach */
    double max_over;      /* percent of pixels over 0.02 it may have */
    const char *measured; /* what was measured, for the reason shown */
};

struct glint_report_spd_deviation {
    const char *family; /* "gears": scenes gears-N (those in limits) */
    const char *id;     /* the deviation's name on the page and in summary.json */
    const char *text;   /* one sentence: what differs and why */
    const char *control; /* what proves nothing else differs */
    int count;
    const struct glint_report_spd_limits *limits;
};

/* The deviation of SPD scene `name` and its limits (*limits), or NULL (and
 * *limits NULL) when the table names none for it: the default bar applies. */
const struct glint_report_spd_deviation *
glint_report_spd_deviation(const char *name, const struct glint_report_spd_limits **limits);

/* For an SPD scene with a deviation: records it first in s->devs (a whole-scene
 * deviation, so its size is measured on every pixel) and, when the report renders
 * at GLINT_REPORT_SPD_SIZE, replaces s->thr with the scene's own limits. */
void glint_report_spd_judge(struct glint_report_scene *s, int report_size);

#endif
