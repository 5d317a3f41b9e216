/* glint study: which effects the differing pixels of two renders of a scene involve,
 * from the C tracer's per-pixel effects mask (render/effects_mask.h): the attribution
 * `glint check-shader` and `glint report --glsl` give ("62 % of the differing pixels
 * involve total internal reflection"). */
#ifndef GLINT_STUDY_ATTRIBUTION_H
#define GLINT_STUDY_ATTRIBUTION_H

#include "render/effects_mask.h"
#include "util/image.h"

/* A pixel differs when a channel differs by more than one 8-bit step of a PNG. */
#define GLINT_ATTRIBUTION_DIFF (1.0 / 255.0)

/* The categories of the attribution: one per bit of the effects mask; one for pixels
 * whose ray tree holds no effect but shadow rays (local shading and its shadow rays
 * only: where surface acne shows); and one for pixels where the deepest level of the
 * recursion carries weight (the C tracer one level shallower differs there by more
 * than GLINT_ATTRIBUTION_DIFF: where a recursion one level short shows). */
#define GLINT_ATTRIBUTION_SHADOW_RAYS GLINT_MASK_EFFECT_COUNT
#define GLINT_ATTRIBUTION_LAST_LEVEL (GLINT_MASK_EFFECT_COUNT + 1)
#define GLINT_ATTRIBUTION_CATEGORIES (GLINT_MASK_EFFECT_COUNT + 2)

/* Two categories whose excess (below) is this close explain the differing pixels
 * equally well (an effect inside glass, TIR or Beer, comes with the refraction that
 * brought the ray in); the rarer one in the whole image is then named first, being
 * the more specific: 5 % of the differing pixels. */
#define GLINT_ATTRIBUTION_TIE_EXCESS 0.05

/* Below this excess no effect is concentrated among the differing pixels (a tenth of
 * them more than of the others): the differences are spread like the effects
 * themselves (surface acne speckles every lit surface), and the categories are
 * ranked by their share of the differing pixels instead. */
#define GLINT_ATTRIBUTION_MIN_EXCESS 0.1

/* Which effects the differing pixels involve. share_diff[k]: the fraction of the
 * differing pixels whose C ray tree holds category k; share_same[k]: the same
 * fraction of the other pixels. The ranking (order, most telling first) is by the
 * excess share_diff - share_same: an effect every pixel holds explains nothing. */
struct glint_attribution {
    long long pixels, differing;
    long long with[GLINT_ATTRIBUTION_CATEGORIES]; /* pixels of the image holding category k */
    double share_diff[GLINT_ATTRIBUTION_CATEGORIES], share_same[GLINT_ATTRIBUTION_CATEGORIES];
    int order[GLINT_ATTRIBUTION_CATEGORIES];
    /* the same shares for where the trees went (the mask's locus bits: grazing, near
       critical, far; GLINT_MASK_LOCUS_FIRST on), kept apart from the effects' ranking */
    double locus_diff[GLINT_MASK_LOCUS_COUNT], locus_same[GLINT_MASK_LOCUS_COUNT];
};

/* The category's name: the mask bit's (render/effects_mask.h) or "shadow_rays"; the
 * k-th locus's ("grazing", "near_critical", "far"). */
const char *glint_attribution_category_name(int k);
const char *glint_attribution_locus_name(int k);

/* Fills a from the C image c, the image g it is compared with (a GLSL render,
 * POV-Ray's), the C tracer's mask of c (one float of bits per pixel) and the C image
 * one level shallower (c1; NULL: no pixel holds GLINT_ATTRIBUTION_LAST_LEVEL); the
 * images are of equal size. */
void glint_attribution_compute(const struct glint_image *c, const struct glint_image *g,
                               const float *mask, const struct glint_image *c1,
                               struct glint_attribution *a);

#endif
