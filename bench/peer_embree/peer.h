/* peer_embree: a small Whitted tracer of glint's model on Embree 3, for the speed
 * benchmark (bench/run.sh). It reads glint's scene files through libglint's loader
 * and nothing else of glint: the tracer, the optics and the geometry are its own,
 * written the way a user of Embree would write them, so that the benchmark compares
 * glint against a fair outside implementation of the same work.
 *
 * Files: peer_scene.c (glint scene -> the flat model below, the only file that
 * reads glint's structs), peer_optics.c (textbook formulas), peer_user.c and
 * peer_builtin.c (the two Embree back ends), peer_trace.c (the recursion),
 * peer_main.c (threads, tiles, output). */
#ifndef PEER_H
#define PEER_H

#include <stdint.h>

#include <embree3/rtcore.h>

#include "util/vec3.h"

typedef glint_vec3 vec3;

/* Deepest nesting of media a ray carries; glint uses the same depth (16). */
#define PEER_MEDIA_MAX 16

enum peer_fresnel { PEER_FR_NONE, PEER_FR_CONSTANT, PEER_FR_SCHLICK, PEER_FR_SCHLICK2, PEER_FR_EXACT };
enum peer_shape { PEER_SPHERE, PEER_SHELL, PEER_PLANE };

struct peer_material {
    vec3 ka, kd, ks, absorption, checker_a, checker_b;
    double shininess, reflect, refract, ior, checker_size;
    int has_checker, absorbs, has_ks;
    enum peer_fresnel fresnel;
};

/* One object; a shell has two surfaces (0: outer, 1: inner at radius_in). */
struct peer_object {
    enum peer_shape kind;
    vec3 center, normal; /* sphere/shell centre; plane unit normal */
    double radius, radius_in, offset; /* plane: dot(normal, p) == offset */
    double magnitude;    /* coordinate size for the scaled offset */
    int material, fill;  /* fill: shell cavity medium, -1 for the surrounding one */
};

struct peer_light {
    vec3 position, color;
};

struct peer_scene {
    struct peer_material *materials;
    struct peer_object *objects;
    struct peer_light *lights;
    int material_count, object_count, light_count;
    vec3 background;
    double ambient_ior;
    /* camera basis: primary ray through pixel centre (i, j) is
     * normalize(dir + right ((i + 0.5)/w - 0.5) + up (0.5 - (j + 0.5)/h)) */
    vec3 eye, dir, right, up;
    int width, height, max_depth;
    double threshold;
    int offset_fixed;     /* 1: fixed bias offset_eps along the normal */
    double offset_eps;
    int filtered_shadows; /* the scene asks for filtered shadows (the peer traces opaque) */
    int media_count;      /* the media containing the camera */
    int media_object[PEER_MEDIA_MAX], media_material[PEER_MEDIA_MAX];
};

/* Loads a glint scene file into *s, with optional overrides (> 0 replaces the
 * scene's value; depth >= 0 replaces). Returns 0, or prints a message and
 * returns the glint exit code (3 invalid, 4 I/O, 2 unsupported). */
int peer_scene_load(const char *path, int width, int height, int depth, struct peer_scene *s);
void peer_scene_free(struct peer_scene *s);

/* ---- optics (peer_optics.c): textbook double-precision formulas ---------------- */
vec3 peer_reflect(vec3 d, vec3 n);
/* Refracts unit d at unit n facing d; 0 under total internal reflection. */
int peer_refract(vec3 d, vec3 n, double n_i, double n_t, vec3 *t);
double peer_fresnel_r(enum peer_fresnel mode, double n_i, double n_t, double cos_i);
vec3 peer_beer(vec3 sigma, double distance);

/* ---- geometry back ends ------------------------------------------------------ */
struct peer_hit {
    double t;
    int object, surface;
};

/* Both back ends answer the two queries of a Whitted tracer in double: the nearest
 * hit with t_min < t < t_max, and whether anything lies in (0, t_max). */
struct peer_geometry {
    const char *name;
    RTCDevice device;
    RTCScene scene;
    const struct peer_scene *model;
    double build_seconds;
    double pad;      /* float tolerance of the back end (scene units) */
    int (*nearest)(const struct peer_geometry *g, vec3 o, vec3 d, double t_min, double t_max,
                   struct peer_hit *hit);
    int (*occluded)(const struct peer_geometry *g, vec3 o, vec3 d, double t_max);
    void *priv;      /* the back end's own tables */
    void (*release)(struct peer_geometry *g); /* frees priv; NULL: free(priv) */
};

enum peer_quality { PEER_QUALITY_LOW, PEER_QUALITY_MEDIUM, PEER_QUALITY_HIGH };

/* Build the scene for one back end with Embree using `threads` threads. */
int peer_user_create(struct peer_geometry *g, const struct peer_scene *s, enum peer_quality q,
                     int threads);
int peer_builtin_create(struct peer_geometry *g, const struct peer_scene *s, enum peer_quality q,
                        int threads);
void peer_geometry_destroy(struct peer_geometry *g);
enum RTCBuildQuality peer_rtc_quality(enum peer_quality q);

/* ---- tracer (peer_trace.c) ---------------------------------------------------- */
struct peer_stats {
    uint64_t primary, shadow, reflected, refracted, tir, saved, nonfinite;
};

/* Colour of pixel (i, j) (its centre), counting rays into st. */
vec3 peer_trace_pixel(const struct peer_geometry *g, int i, int j, struct peer_stats *st);

#endif
