/* glint cost study internals, shared by cost.c (running the settings),
 * cost_conclude.c (the conclusions) and cost_files.c (the files). */
#ifndef GLINT_COST_INTERNAL_H
#define GLINT_COST_INTERNAL_H

#include "study/cost.h"

/* One 8-bit display level: the "visible difference" unit of the study. */
#define GLINT_COST_LEVEL (1.0 / 255.0)

/* The depth whose cost the depth conclusion compares with (course notes: deep
 * enough for every glass path of the course scenes); the reference is deeper. */
#define GLINT_COST_DEPTH_COMPARE 16
#define GLINT_COST_DEPTH_MAX 16
#define GLINT_COST_DEPTH_REFERENCE 32
#define GLINT_COST_SPP_REFERENCE 256

/* The depth conclusion's fallback when no depth converges (paths trapped by total
 * internal reflection can need more than 16 bounces): the first depth within 1/255
 * on 99 % of pixels, the usual "good enough" for a preview. */
#define GLINT_COST_NEAR_PERCENT 1.0

/* Fills res->conclusions from res->rows (cost_conclude.c). */
void glint_cost_conclude(struct glint_cost_results *res);

/* Writes cost.csv, conclusions.txt, conclusions.json and a plot per studied knob
 * into dir (cost_files.c); a missing gnuplot only sets res->warning. */
glint_status glint_cost_write_files(const char *dir, const struct glint_scene *scene,
                                    unsigned knobs, struct glint_cost_results *res,
                                    struct glint_error *err);

#endif
