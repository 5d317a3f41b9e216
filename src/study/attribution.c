/* glint study: the attribution of differing pixels to effects (attribution.h). */
#include "study/attribution.h"

#include <math.h>
#include <string.h>

const char *glint_attribution_category_name(int k)
{
    if (k == GLINT_ATTRIBUTION_SHADOW_RAYS) return "shadow_rays";
    if (k == GLINT_ATTRIBUTION_LAST_LEVEL) return "last_level";
    return glint_mask_effect_name(1u << k);
}

static int pixel_differs(const struct glint_image *c, const struct glint_image *g, size_t i)
{
    int ch;
    for (ch = 0; ch < 3; ch++) {
        double d = fabs((double)c->rgb[3 * i + (size_t)ch] - (double)g->rgb[3 * i + (size_t)ch]);
        if (!(d <= GLINT_ATTRIBUTION_DIFF)) return 1; /* NaN differs too */
    }
    return 0;
}

/* The categories pixel i holds, as bits of GLINT_ATTRIBUTION_CATEGORIES. */
static unsigned categories(float mask, const struct glint_image *c, const struct glint_image *c1,
                           size_t i)
{
    unsigned bits = (mask >= 0.0f ? (unsigned)mask : 0u) & ((1u << GLINT_MASK_EFFECT_COUNT) - 1u);
    unsigned shadow = GLINT_MASK_SHADOW_GLASS | GLINT_MASK_SHADOW_BLOCKED;
    if ((bits & ~shadow) == 0u) bits |= 1u << GLINT_ATTRIBUTION_SHADOW_RAYS;
    if (c1 != NULL && pixel_differs(c, c1, i)) bits |= 1u << GLINT_ATTRIBUTION_LAST_LEVEL;
    return bits;
}

/* The categories from the most specific to the most general, for ties: an effect
 * inside glass (TIR, Fresnel on exit, Beer) comes with the refractions that brought
 * the ray in, and reflection and refraction into glass come with almost everything. */
static const int specificity[GLINT_ATTRIBUTION_CATEGORIES] = {
    3,  /* tir */
    6,  /* fresnel_schlick2 */
    5,  /* fresnel_schlick */
    7,  /* fresnel_exact */
    4,  /* fresnel_constant */
    8,  /* absorption */
    2,  /* refraction_leaving */
    9,  /* shadow_through_glass */
    10, /* shadow_blocked */
    GLINT_ATTRIBUTION_SHADOW_RAYS,
    GLINT_ATTRIBUTION_LAST_LEVEL,
    11, /* depth_limit */
    1,  /* refraction_entering */
    0,  /* reflection */
    12, /* truncated */
};

/* The position of category k in the specificity order. */
static int specificity_rank(int k)
{
    int i;
    for (i = 0; i < GLINT_ATTRIBUTION_CATEGORIES; i++)
        if (specificity[i] == k) return i;
    return GLINT_ATTRIBUTION_CATEGORIES;
}

static double excess(const struct glint_attribution *a, int k)
{
    return a->share_diff[k] - a->share_same[k];
}

/* Whether category k is named first rather than the one at `best`: rarer in the
 * image, or as rare and more specific. */
static int more_specific(const struct glint_attribution *a, int k, int best)
{
    if (a->with[k] != a->with[best]) return a->with[k] < a->with[best];
    return specificity_rank(k) < specificity_rank(best);
}

/* The sort key: the excess, or when no category reaches GLINT_ATTRIBUTION_MIN_EXCESS (the
 * differences are spread over the image like the effects: acne) the share of the
 * differing pixels. */
static double key(const struct glint_attribution *a, int k, int spread)
{
    return spread ? a->share_diff[k] : excess(a, k);
}

/* Sorts by key (a stable insertion sort over the specificity order), then names
 * first, among the categories some differing pixel holds within
 * GLINT_ATTRIBUTION_TIE_EXCESS of the largest key, the most specific (more_specific). */
static void rank(struct glint_attribution *a)
{
    int i, j, best = 0, t, spread = 1;
    for (i = 0; i < GLINT_ATTRIBUTION_CATEGORIES; i++) {
        a->order[i] = specificity[i];
        if (excess(a, i) >= GLINT_ATTRIBUTION_MIN_EXCESS) spread = 0;
    }
    for (i = 1; i < GLINT_ATTRIBUTION_CATEGORIES; i++)
        for (j = i; j > 0 && key(a, a->order[j], spread) > key(a, a->order[j - 1], spread); j--) {
            t = a->order[j - 1];
            a->order[j - 1] = a->order[j];
            a->order[j] = t;
        }
    for (i = 1; i < GLINT_ATTRIBUTION_CATEGORIES; i++) {
        int k = a->order[i];
        if (key(a, a->order[0], spread) - key(a, k, spread) > GLINT_ATTRIBUTION_TIE_EXCESS) break;
        if (a->share_diff[k] > 0.0 && more_specific(a, k, a->order[best])) best = i;
    }
    for (i = best; i > 0; i--) {
        t = a->order[i - 1];
        a->order[i - 1] = a->order[i];
        a->order[i] = t;
    }
}

const char *glint_attribution_locus_name(int k)
{
    return glint_mask_locus_name(1u << (GLINT_MASK_LOCUS_FIRST + k));
}

void glint_attribution_compute(const struct glint_image *c, const struct glint_image *g,
                               const float *mask, const struct glint_image *c1,
                               struct glint_attribution *a)
{
    long long diff[GLINT_ATTRIBUTION_CATEGORIES] = {0}, same[GLINT_ATTRIBUTION_CATEGORIES] = {0};
    long long ldiff[GLINT_MASK_LOCUS_COUNT] = {0}, lsame[GLINT_MASK_LOCUS_COUNT] = {0};
    size_t n = (size_t)c->width * (size_t)c->height, i;
    int k;
    memset(a, 0, sizeof *a);
    a->pixels = (long long)n;
    for (i = 0; i < n; i++) {
        int d = pixel_differs(c, g, i);
        unsigned cats = categories(mask[i], c, c1, i);
        a->differing += d;
        for (k = 0; k < GLINT_MASK_LOCUS_COUNT; k++)
            if (mask[i] >= 0.0f && ((unsigned)mask[i] >> (GLINT_MASK_LOCUS_FIRST + k)) & 1u)
                (d ? ldiff : lsame)[k]++;
        for (k = 0; k < GLINT_ATTRIBUTION_CATEGORIES; k++)
            if (cats & (1u << k)) {
                (d ? diff : same)[k]++;
                a->with[k]++;
            }
    }
    for (k = 0; k < GLINT_ATTRIBUTION_CATEGORIES; k++) {
        long long others = a->pixels - a->differing;
        a->share_diff[k] = a->differing ? (double)diff[k] / (double)a->differing : 0.0;
        a->share_same[k] = others ? (double)same[k] / (double)others : 0.0;
    }
    for (k = 0; k < GLINT_MASK_LOCUS_COUNT; k++) {
        long long others = a->pixels - a->differing;
        a->locus_diff[k] = a->differing ? (double)ldiff[k] / (double)a->differing : 0.0;
        a->locus_same[k] = others ? (double)lsame[k] / (double)others : 0.0;
    }
    rank(a);
}
