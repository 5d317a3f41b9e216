/* glint report: the pile of plates with every internal reflection summed, for
 * the closed-form table of scenes/pile-of-plates.yaml (polar_table.c). The
 * picture's checker sky gives the laterally displaced internal paths other
 * radiances than the direct one, and its threshold 0.01 cuts every path
 * reflected twice, so the Stokes' sum row is read from a twin traced here: the
 * scene's plates under a uniform unit sky, its design ray alone, at a threshold
 * low enough to sum the reflections. Internal to src/report. */
#ifndef GLINT_REPORT_POLAR_PILE_H
#define GLINT_REPORT_POLAR_PILE_H

#include <stddef.h>

#include "util/error.h"

/* The twin's adaptive threshold: a path of 2j reflections through 4 plates at
 * Brewster's angle weighs at least 0.074^(2j) 0.926^(8 + 12 j) (averaged), so
 * at 1e-10 every path with up to 3 pairs of reflections is summed, in 2.0e6 rays
 * (~1 s). */
#define GLINT_REPORT_PILE_THRESHOLD 1e-10
/* |traced - Stokes' sum| of T_s and of the DoLP at that threshold: the series'
 * terms of 4 or more pairs of reflections, which the cut may drop, sum to
 * 2.43e-3 for T_s (2.42e-3 for the DoLP; T_p has Rp = 0 and none), plus 1e-12 of
 * rounding, rounded up. validation/check_polarization.c recomputes that bound
 * for this threshold and fails if it outgrows this tolerance. */
#define GLINT_REPORT_PILE_TOL 2.5e-3

/* The pile as scene text into text (size bytes): m glass plates of index n,
 * y in [2k, 2k + 1], under a uniform unit sky box y in [2m, 2m + 1] (ka 1, no
 * lights: every path that leaves the top sees radiance 1), black below, the
 * Stokes path at max_depth depth and the given threshold. Returns 0, or -1 if
 * it does not fit. */
int glint_report_pile_text(char *text, size_t size, double n, int m, int depth, double threshold);

/* The transmittances t_s, t_p (each polarization's share of a unit unpolarized
 * sky, T = S0 +- S1 in the s/p frame) of the ray through m plates of index n
 * (1 thick, 1 apart, normal +y) at incidence theta, traced with the Stokes path
 * at GLINT_REPORT_PILE_THRESHOLD and the deepest recursion the format allows. */
glint_status glint_report_pile_sum(double n, int m, double theta, double *t_s, double *t_p,
                                   struct glint_error *err);

#endif
