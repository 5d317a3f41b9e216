/* glint tracer: the Whitted recursion for one ray, configured once per render for
 * exactly the effects the scene calls for. Used by render.c (every pixel) and
 * raytree.c (one pixel, recorded). Internal to libglint. */
#ifndef GLINT_TRACER_H
#define GLINT_TRACER_H

#include <stdbool.h>

#include "geom/bvh.h"
#include "geom/shape_set.h"
#include "geom/shape.h"
#include "render/camera.h"
#include "render/media.h"
#include "render/render.h"
#include "scene/scene.h"

/* The tracer's constants (here so the GLSL generator, gpu/glsl_gen.c, writes the
 * same values into its shaders). */
/* A light is skipped when dot(N, L) is below this, as in POV-Ray: grazing light
 * contributes nothing measurable and the test keeps the shadow ray count equal. */
#define GLINT_LIGHT_COS_EPS 1e-10

/* A filtered shadow ray crossing more surfaces than this is treated as blocked;
 * every course scene needs at most 8 (two hollow shells), so 64 only guards against
 * a pathological scene looping on coincident surfaces. */
#define GLINT_SHADOW_MAX_CROSSINGS 64

/* Checker cells are found from floor(p / size + eps): a hit computed as y = -1e-17
 * on the plane y = 0 then falls in the same cell as y = 0, as in POV-Ray. */
#define GLINT_CHECKER_EPS 1e-10

enum glint_ray_kind {
    GLINT_RAY_PRIMARY = 0,
    GLINT_RAY_REFLECTED,
    GLINT_RAY_REFRACTED,
    GLINT_RAY_TIR /* the reflected ray of a total internal reflection */
};

/* One node of a recorded ray tree (a hit, or an escape to the background). */
struct glint_raytree_node {
    int id, parent;            /* parent -1 for the primary ray */
    enum glint_ray_kind kind;  /* the ray that reached this node */
    int depth;
    double weight;             /* accumulated contribution to the pixel */
    int hit;                   /* 0 = escaped to the background */
    int object;                /* index into scene objects, -1 if none */
    glint_vec3 origin, dir, point;
    double t;
    int entering;              /* the ray crosses into the object's region */
    double n_i, n_t, cos_theta_i, cos_theta_t; /* at this hit (n_t = n_i if opaque) */
    int tir;
    double fresnel_r;          /* Fresnel factor used (0 if none) */
    double c_reflect, c_refract; /* cR', cT' after Fresnel */
    int shadow_rays;           /* shadow rays cast from this hit */
    glint_vec3 light_transmission[8]; /* per light (first 8), what the shadow ray let through */
    glint_vec3 color;          /* what this node returned */
};

struct glint_raytree {
    struct glint_raytree_node *nodes; /* caller-allocated, capacity entries */
    int capacity, count;
    int truncated;             /* more nodes than capacity */
    double dropped_depth;      /* weight cut by the depth limit (glint_stats) */
    double dropped_threshold;  /* ... by the adaptive threshold */
};

/* The tracer configuration: built once per render, read-only while tracing. */
struct glint_tracer {
    const struct glint_scene *scene;
    struct glint_render_settings settings;
    bool do_shadows, do_reflection, do_refraction, do_fresnel, do_absorption, do_texture;
    bool stokes;               /* render.polarization: stokes (tracer_stokes.c) */
    bool vertex_normals;       /* some triangle interpolates vertex normals (NFF pp) */
    struct glint_spectral *spectral; /* the wavelength samples of a spectral render
                                  (tracer_spectral.c), NULL for RGB; owned */
    bool other_path;           /* stokes or spectral: render.c's one per-pixel test
                                  (a second test there costs the course scene ~1 %) */
    struct glint_camera_basis camera;
    struct glint_medium_stack camera_media; /* media containing the camera */
    struct glint_shape_set shapes; /* every shape, by kind, for the flat loop */
    struct glint_bvh bvh;      /* over the shapes, when use_bvh */
    bool use_bvh;              /* enough objects for the hierarchy to pay (geom/bvh.h) */
    double bvh_seconds;        /* wall time of its build */
};

/* How the tracer finds the nearest hit. */
enum glint_tracer_accel {
    GLINT_TRACER_ACCEL_AUTO = 0, /* the hierarchy for GLINT_BVH_MIN_OBJECTS bounded
                                    shapes or more, else the loop over every object */
    GLINT_TRACER_ACCEL_NONE      /* always the loop: the equivalence test, the benchmark */
};

/* Lights for which a thread remembers the object that blocked the last
 * opaque shadow ray (render/tracer.c): a scene's first 8; the rest go
 * straight to the hierarchy. Each light has one entry per recursion depth
 * below GLINT_SHADOW_CACHE_DEPTHS (deeper hits share the last): the hits of
 * reflected rays lie elsewhere than their neighbours' primary hits. */
#define GLINT_SHADOW_CACHE_LIGHTS 8
#define GLINT_SHADOW_CACHE_DEPTHS 4
#define GLINT_SHADOW_CACHE_SLOTS (GLINT_SHADOW_CACHE_LIGHTS * GLINT_SHADOW_CACHE_DEPTHS)

/* Per-thread mutable state: statistics (and the ray tree when recording). */
struct glint_trace_ctx {
    struct glint_stats stats;
    struct glint_raytree *tree; /* NULL when not recording */
    /* per light and depth, 1 + the object that blocked its last opaque
     * shadow ray, 0 when that ray was not blocked: a zeroed context starts
     * empty */
    int shadow_blocker[GLINT_SHADOW_CACHE_SLOTS];
};

/* Configures tr for one render. It owns a copy of the scene's shapes laid out
 * for the hot loop (geom/shape_set.h) and, with GLINT_TRACER_ACCEL_AUTO, a
 * bounding hierarchy for scenes of GLINT_BVH_MIN_OBJECTS bounded shapes or more:
 * free them with glint_tracer_destroy; a scene whose objects change afterwards
 * needs a new init. A failed init leaves nothing to free (destroying is still
 * allowed). GLINT_EINVALID for a degenerate camera or media nested deeper
 * than the medium stack holds, GLINT_ENOMEM if memory runs out. */
glint_status glint_tracer_init(struct glint_tracer *tr, const struct glint_scene *scene,
                               const struct glint_render_settings *settings,
                               unsigned effects, enum glint_tracer_accel accel,
                               struct glint_error *err);
void glint_tracer_destroy(struct glint_tracer *tr);

/* Colour of one camera ray through (i + sx, j + sy). */
glint_vec3 glint_tracer_pixel_sample(const struct glint_tracer *tr, struct glint_trace_ctx *ctx,
                                     int i, int j, double sx, double sy);

/* Traces an arbitrary ray (unit direction) from origin with the given media; used
 * by tests and the stress suite. */
glint_vec3 glint_tracer_trace_ray(const struct glint_tracer *tr, struct glint_trace_ctx *ctx,
                                  glint_vec3 origin, glint_vec3 dir,
                                  const struct glint_medium_stack *media);

/* ---- the Stokes path (tracer_stokes.c), chosen once per render by tr->stokes ----
 * The light arriving along a ray as a Stokes vector per colour channel: s0 is the
 * colour the averaged path computes, s1, s2, s3 its polarized parts, all in a
 * frame given by a unit axis x perpendicular to the ray and y = k x x, k = -dir
 * the direction the light travels (glint/optics.h, polarization). */
struct glint_stokes_rgb {
    glint_vec3 s0, s1, s2, s3;
};

/* The Stokes vectors of the light the ray (origin, dir) receives, in the frame
 * of axis x (unit, perpendicular to dir). Ray trees are not recorded. */
struct glint_stokes_rgb glint_tracer_trace_stokes(const struct glint_tracer *tr,
                                                  struct glint_trace_ctx *ctx, glint_vec3 origin,
                                                  glint_vec3 dir, glint_vec3 x,
                                                  const struct glint_medium_stack *media);

/* One camera sample through (i + sx, j + sy) in the image's frame: x along the
 * camera's right (made perpendicular to the ray), y = k x x towards the image's
 * bottom (the pixel axes i, j). */
struct glint_stokes_rgb glint_tracer_pixel_stokes(const struct glint_tracer *tr,
                                                  struct glint_trace_ctx *ctx, int i, int j,
                                                  double sx, double sy);

/* ---- the spectral path (tracer_spectral.c), chosen once per render by
 * tr->spectral: RGB until the first dispersive interface, then one path per
 * wavelength sample, their radiances turned into linear sRGB. ---- */
glint_vec3 glint_tracer_trace_spectral(const struct glint_tracer *tr, struct glint_trace_ctx *ctx,
                                       glint_vec3 origin, glint_vec3 dir,
                                       const struct glint_medium_stack *media);
glint_vec3 glint_tracer_pixel_spectral(const struct glint_tracer *tr, struct glint_trace_ctx *ctx,
                                       int i, int j, double sx, double sy);

/* Follows one ray at lambda_nm through len(steps) hits, each with the indices
 * at that wavelength the spectral path uses: 'T' takes the refracted ray (and
 * fails under total internal reflection), 'R' the reflected one. Returns the
 * hits followed, or -1 when the ray escapes or cannot refract; *out_dir gets
 * the last direction, *out_point the last hit point. Works on any tracer. */
int glint_tracer_spectral_path(const struct glint_tracer *tr, struct glint_trace_ctx *ctx,
                               glint_vec3 origin, glint_vec3 dir,
                               const struct glint_medium_stack *media, double lambda_nm,
                               const char *steps, glint_vec3 *out_dir, glint_vec3 *out_point);

#endif
