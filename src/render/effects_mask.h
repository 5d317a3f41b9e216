/* glint effects mask: per pixel, which effects carried weight in its ray tree
 * (glint render --effects-mask, docs/aov.md), so a difference between two images can
 * be put down to an effect. Read from the ray tree the tracer records anyway for
 * `glint raytree` (render/raytree.h) and from the pixel's statistics, so the tracer
 * does no extra work and a render without the mask runs exactly as before. */
#ifndef GLINT_EFFECTS_MASK_H
#define GLINT_EFFECTS_MASK_H

#include "render/tracer.h"

/* The bits of the mask (an integer-valued float in the EXR channel effects.mask). */
enum glint_mask_effect {
    GLINT_MASK_REFLECTION = 1u << 0,       /* a reflected ray (not TIR) */
    GLINT_MASK_REFRACT_ENTER = 1u << 1,    /* a refracted ray entering a region */
    GLINT_MASK_REFRACT_LEAVE = 1u << 2,    /* a refracted ray leaving a region */
    GLINT_MASK_TIR = 1u << 3,              /* total internal reflection */
    GLINT_MASK_FRESNEL_CONSTANT = 1u << 4, /* a Fresnel factor of each mode */
    GLINT_MASK_FRESNEL_SCHLICK = 1u << 5,
    GLINT_MASK_FRESNEL_SCHLICK2 = 1u << 6,
    GLINT_MASK_FRESNEL_EXACT = 1u << 7,
    GLINT_MASK_BEER = 1u << 8,             /* Beer absorption on a segment */
    GLINT_MASK_SHADOW_GLASS = 1u << 9,     /* light reaching a hit through transparent
                                              objects (or an absorbing medium) */
    GLINT_MASK_SHADOW_BLOCKED = 1u << 10,  /* a light blocked at a hit */
    GLINT_MASK_DEPTH_LIMIT = 1u << 11,     /* branches cut by the depth limit */
    GLINT_MASK_TRUNCATED = 1u << 12        /* the tree outgrew the recorder: bits 0-7
                                              and 9-10 may be incomplete */
};
#define GLINT_MASK_EFFECT_COUNT 13

/* Where the tree went, in bits above the effects' (the attribution keeps them apart:
 * they are not effects but the places where a port in lower precision loses it). */
enum glint_mask_locus {
    GLINT_MASK_GRAZING = 1u << 16,       /* a hit at grazing incidence */
    GLINT_MASK_NEAR_CRITICAL = 1u << 17, /* a hit leaving a denser medium near the
                                            critical angle, on either side of it */
    GLINT_MASK_FAR = 1u << 18            /* a hit far along the path from the camera */
};
#define GLINT_MASK_LOCUS_FIRST 16
#define GLINT_MASK_LOCUS_COUNT 3

/* Grazing: cos(theta_i) below 0.1, incidence beyond 84.26 deg, where Fresnel's factor
 * rises steeply and the hit point moves by 10 times the ray's own error along the
 * surface. */
#define GLINT_MASK_GRAZING_COS 0.1

/* Near critical: n_i sin(theta_i) / n_t within 1 % of 1, about half a degree either
 * side of the critical angle for glass, where cos(theta_t) = sqrt(1 - that^2) changes
 * fastest (0.14 at 1 % below) and a rounding decides between refraction and TIR. */
#define GLINT_MASK_NEAR_CRITICAL_REL 0.01

/* Far: a hit whose path from the camera is longer than three times the camera's
 * distance to look_at, the part of the view beyond the framed subject (the far floor
 * and what a mirror shows of it), where a pixel covers a patch three times as wide
 * and a hit point's float error grows with its distance. */
#define GLINT_MASK_FAR_FACTOR 3.0

/* Nodes recorded per pixel: a depth-10 tree of the course scene has ~200. */
#define GLINT_MASK_TREE_NODES 4096

/* One thread's recorder: glint_effects_mask_init allocates it,
 * glint_effects_mask_destroy frees it. */
struct glint_effects_mask {
    struct glint_raytree tree;
    double *path; /* per node, the length of its path from the camera to its hit */
    uint64_t beer_evals, depth_limited; /* the thread's counts when the pixel began */
};

glint_status glint_effects_mask_init(struct glint_effects_mask *m, struct glint_error *err);
void glint_effects_mask_destroy(struct glint_effects_mask *m);

/* Around one pixel's samples: start attaches the recorder to ctx, finish detaches it
 * and returns the pixel's mask. */
void glint_effects_mask_start(struct glint_effects_mask *m, struct glint_trace_ctx *ctx);
unsigned glint_effects_mask_finish(struct glint_effects_mask *m, const struct glint_scene *scene,
                                   struct glint_trace_ctx *ctx);

/* The name of one bit ("reflection", "refraction_entering", ...), NULL for others;
 * of one locus bit ("grazing", "near_critical", "far"), NULL for others. */
const char *glint_mask_effect_name(unsigned bit);
const char *glint_mask_locus_name(unsigned bit);

#endif
