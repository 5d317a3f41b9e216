/* glint report: the closed-form table of a Stokes scene. For the scenes built
 * around one ray (brewster, pile-of-plates, fresnel-rhomb: the designed ray is
 * the view direction, the image centre), the values the Stokes render gives at
 * the centre pixel against the closed forms of src/optics/ at the scene's
 * design parameters (its index and angle, named in polar_table.c); the pile's
 * Stokes' sum rows from its design ray traced under a uniform sky at a threshold
 * that sums the internal reflections (polar_pile.h). The rows are
 * shown, not counted in the scene's verdict (that is the comparison with
 * POV-Ray). Internal to src/report. */
#ifndef GLINT_REPORT_POLAR_TABLE_H
#define GLINT_REPORT_POLAR_TABLE_H

#include "util/image.h"

#define GLINT_REPORT_POLAR_ROWS_MAX 3

struct glint_report_polar_row {
    char what[160];     /* what is compared, in words */
    double closed_form; /* the closed form's value */
    double measured;    /* read from the render (NAN: not read, see note) */
    double tolerance;   /* |measured - closed_form| allowed */
    int ok;             /* 1 within, 0 not, -1 not checked */
    char note[256];     /* the tolerance's reason, or why not checked */
};

/* The rows of scene `name` from its Stokes render img (channels stokes.S*), into
 * rows (at most GLINT_REPORT_POLAR_ROWS_MAX); returns their number, 0 for a scene
 * without a table. */
int glint_report_polar_table(const char *name, const struct glint_image *img,
                             struct glint_report_polar_row *rows);

#endif
