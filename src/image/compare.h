/* glint image comparison, built on OpenImageIO's ImageBufAlgo::compare with
 * idiff's thresholds and verdict. */
#ifndef GLINT_COMPARE_H
#define GLINT_COMPARE_H

#include "render/render.h"
#include "util/error.h"

#ifdef __cplusplus
extern "C" {
#endif

struct glint_compare_thresholds {
    double warnthresh;  /* per-channel difference that counts as a warning (idiff 1e-6) */
    double failthresh;  /* per-channel difference that counts as a failure (idiff 1e-6) */
    double failpercent; /* percent of pixels allowed over failthresh (idiff 0) */
    double hardfail;    /* any difference above this fails outright (idiff inf) */
};

struct glint_compare_result {
    double mean_error, rms_error, psnr_db, max_error;
    int max_x, max_y, max_c;   /* where max_error occurred */
    long long nwarn, nfail;    /* pixels over warnthresh / failthresh */
    double warn_percent, fail_percent;
    int pass;                  /* idiff's verdict */
};

void glint_compare_thresholds_default(struct glint_compare_thresholds *t);

/* Compares two images of equal size (GLINT_EINVALID otherwise). */
glint_status glint_compare_images(const struct glint_image *a, const struct glint_image *b,
                                  const struct glint_compare_thresholds *t,
                                  struct glint_compare_result *res,
                                  struct glint_error *err);

/* Writes a heat map of |a - b| (max over channels, scaled so `scale` maps to the
 * top of the colour map) as an sRGB PNG with a labelled legend. */
glint_status glint_compare_heatmap(const struct glint_image *a, const struct glint_image *b,
                                   double scale, const char *path, struct glint_error *err);

#ifdef __cplusplus
}
#endif

#endif
