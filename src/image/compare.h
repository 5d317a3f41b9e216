/* glint image comparison, built on OpenImageIO's ImageBufAlgo::compare with
 * idiff's thresholds and verdict. */
#ifndef GLINT_COMPARE_H
#define GLINT_COMPARE_H

#include "util/image.h"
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

/* Compares two images of equal size (GLINT_EINVALID otherwise) with
 * ImageBufAlgo::compare, as idiff does: per channel d = |a - b|; mean_error and
 * rms_error over all w*h*3 values; psnr_db = 20 log10(1 / rms) (+inf when equal);
 * the largest d and where it is (max_c: 0 R, 1 G, 2 B); nwarn/nfail count pixels
 * with any channel over warnthresh/failthresh. Verdict (idiff's): fail if
 * nfail > failpercent/100 * w*h or max_error > hardfail (idiff 2.4 ignores a
 * hardfail below failthresh when no pixel is over failthresh; glint does not);
 * glint also fails a
 * non-finite difference (OpenImageIO reports NaN as an infinite max_error but
 * does not count it). t may be NULL for the defaults. Thresholds must be >= 0 and
 * failpercent in [0, 100] (GLINT_EINVALID otherwise). */
glint_status glint_compare_images(const struct glint_image *a, const struct glint_image *b,
                                  const struct glint_compare_thresholds *t,
                                  struct glint_compare_result *res,
                                  struct glint_error *err);

/* Writes a heat map of |a - b| (max over channels, scaled so `scale` maps to the
 * top of the colour map) as an sRGB PNG with a labelled legend. */
glint_status glint_compare_heatmap(const struct glint_image *a, const struct glint_image *b,
                                   double scale, const char *path, struct glint_error *err);

/* The same heat map with a chosen OpenImageIO colour map: "inferno" (the default
 * of glint_compare_heatmap) or "heat" (GLINT_EUSAGE otherwise). The PNG is
 * (max(W, 320)) x (H + 43): the map at the top left, below it a colour bar over
 * [0, scale] with ticks at 0, 1/4, 1/2, 3/4 and 1 of the scale, labelled when a
 * font is found. A non-finite difference shows as the top of the map. The path
 * must end in .png; the file is written atomically. */
glint_status glint_compare_heatmap_map(const struct glint_image *a,
                                       const struct glint_image *b, double scale,
                                       const char *colormap, const char *path,
                                       struct glint_error *err);

/* 1 if OpenImageIO finds a font for the legend labels (DejaVu Sans and others
 * under /usr/share/fonts); 0 means heat maps get ticks without text. */
int glint_compare_heatmap_has_labels(void);

#ifdef __cplusplus
}
#endif

#endif
