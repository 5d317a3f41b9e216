/* glint tracer: Whitted recursion (course notes, "Raytracer with Fresnel and Beer").
 *
 *   color = (1 - cR - cT) * local
 *         + cR' * trace(reflected) + cT' * trace(refracted)
 *   with Fresnel R at the hit: cR' = cR + R cT, cT' = cT - R cT,
 *   and Beer: color *= exp(-c t) for a segment of length t inside an absorbing medium.
 *
 * Everything a render does not call for is switched off in glint_tracer_init (see
 * scene/effects.h), and each switch guards its whole code path here. */
#include "render/tracer.h"
#include "render/tracer_internal.h"

#include <float.h>
#include <math.h>
#include <stdint.h>
#include <string.h>

#include "geom/bvh.h"
#include "geom/offset.h"
#include "geom/shape.h"
#include "geom/shape_set.h"
#include "optics/beer.h"
#include "optics/fresnel.h"
#include "optics/snell.h"
#include "render/spectral.h"
#include "scene/effects.h"
#include "util/clock.h"

/* ---- intersection ----------------------------------------------------------- */

/* Nearest hit with t_min < t < t_max over every object: through the tracer's
 * bounding hierarchy when it has one, else the flat loop over the shape set
 * (the same hit, bit for bit: geom/bvh.h, geom/shape_set.h). */
static bool find_hit(const struct glint_tracer *tr, glint_vec3 o, glint_vec3 d, double t_min,
                     double t_max, struct glint_hit *best)
{
    if (!tr->use_bvh) return glint_shape_set_nearest(&tr->shapes, o, d, t_min, t_max, best);
    return glint_bvh_nearest(&tr->bvh, o, d, t_min, t_max, best);
}

/* Whether any surface lies in 0 < t < dist along the shadow ray (o, l) toward
 * a light, through its shadow cache entry `slot` (-1 for none: render/tracer.h,
 * one per light and depth). Neighbouring hits mostly see a light blocked by
 * the same object, so the object that blocked this thread's last shadow ray
 * of the slot is tried alone first, and the hierarchy only when it does not
 * block (the shadow cache of Haines and Greenberg 1986; Rayshade keeps one
 * per light and depth). Whether the segment is blocked does not depend on which
 * object blocks it, and a shape's own test finds the candidates the
 * hierarchy's blocks find for it (geom/bvh.h), so the answer, and the image,
 * is the same bit for bit; only the work changes. */
static bool occluded(const struct glint_tracer *tr, struct glint_trace_ctx *ctx, int slot,
                     glint_vec3 o, glint_vec3 l, double dist)
{
    const struct glint_scene *scene = tr->scene;
    int *cached = slot >= 0 ? &ctx->shadow_blocker[slot] : NULL;
    int object;
    if (!tr->use_bvh) return glint_shape_set_occluded(&tr->shapes, o, l, 0.0, dist);
    if (cached != NULL && *cached > 0 && *cached <= scene->object_count) {
        struct glint_hit h;
        glint_hit_clear(&h);
        glint_shape_nearest(&scene->objects[*cached - 1].shape, *cached - 1, o, l, 0.0, dist, &h);
        if (h.object >= 0) return true;
    }
    /* remember this ray's blocker, or forget the light's: a lit neighbour
     * is likely lit too, and an empty entry costs it no test */
    object = glint_bvh_occluder(&tr->bvh, o, l, 0.0, dist);
    if (cached != NULL) *cached = object + 1;
    return object >= 0;
}

/* The media on the far side of the crossing of hit h. */
static void cross(const struct glint_tracer *tr, struct glint_trace_ctx *ctx,
                  const struct glint_medium_stack *in, const struct glint_hit *h, bool entering,
                  struct glint_medium_stack *out)
{
    glint_media_cross(tr->scene, in, h->object, h->surface, entering, out, &ctx->stats.medium_ops,
                      &ctx->stats.medium_overflow);
}

/* ---- shading ---------------------------------------------------------------- */

/* Whether the integer-valued cell sum is even: fmod(|cells|, 2) < 0.5 without
 * the libm call. Every double from 2^53 up is an even integer; an infinite or
 * NaN sum is odd, as fmod's NaN made it. */
static bool cells_even(double cells)
{
    double a = fabs(cells);
    if (a < 0x1p53) return ((uint64_t)a & 1u) == 0;
    return isfinite(a);
}

static GLINT_ALWAYS_INLINE glint_vec3 surface_color(const struct glint_tracer *tr,
                                                    const struct glint_material *m, glint_vec3 p)
{
    if (tr->do_texture && m->has_checker) {
        double s = m->checker.size;
        double cells = floor(p.x / s + GLINT_CHECKER_EPS) + floor(p.y / s + GLINT_CHECKER_EPS) +
                       floor(p.z / s + GLINT_CHECKER_EPS);
        return cells_even(cells) ? m->checker.a : m->checker.b;
    }
    return glint_vec3_make(1.0, 1.0, 1.0);
}

/* The filtered crossings of a shadow ray (POV-Ray's rule), nearest first:
 * trans is multiplied by cT at every crossing and by Beer inside media (st,
 * when track); *t_prev ends at the last crossing. Returns the number of
 * crossings, -1 when an opaque object blocks the ray. */
static int shadow_crossings(const struct glint_tracer *tr, struct glint_trace_ctx *ctx,
                            glint_vec3 o, glint_vec3 l, double dist, bool track,
                            struct glint_medium_stack *st, glint_vec3 *trans, double *t_prev)
{
    const struct glint_scene *scene = tr->scene;
    struct glint_hit h;
    int crossings;
    for (crossings = 0; crossings < GLINT_SHADOW_MAX_CROSSINGS; crossings++) {
        const struct glint_material *m;
        if (!find_hit(tr, o, l, *t_prev, dist, &h)) break;
        m = &scene->materials[scene->objects[h.object].material];
        if (m->refract <= 0.0) return -1;
        if (track) {
            const glint_vec3 *sigma = glint_media_absorption(scene, st);
            struct glint_surface_point sp;
            struct glint_medium_stack next;
            if (sigma) {
                ctx->stats.beer_evals++;
                *trans = glint_vec3_mul(*trans, glint_beer_transmittance3(*sigma, h.t - *t_prev));
            }
            glint_shape_surface(&scene->objects[h.object].shape, h.surface, o, l, h.t, &sp);
            cross(tr, ctx, st, &h, glint_vec3_dot(l, sp.normal) < 0.0, &next);
            *st = next;
        }
        *trans = glint_vec3_scale(*trans, m->refract);
        *t_prev = h.t;
    }
    return crossings;
}

/* What reaches p from a light at distance dist along unit l: 0 if an opaque object
 * is in the way; through transparent objects (filtered mode, POV-Ray's rule) the
 * light is multiplied by cT at every crossing and by Beer inside media. Out of
 * line: inlined, its medium stacks grow the frame of every level of the
 * recursion (callgrind, course scene: 1.1 % more instructions inlined). */
static GLINT_OUT_OF_LINE glint_vec3 shadow_transmission(const struct glint_tracer *tr,
                                                        struct glint_trace_ctx *ctx, int slot,
                                                        glint_vec3 o, glint_vec3 l, double dist,
                                                        const struct glint_medium_stack *media)
{
    glint_vec3 trans = glint_vec3_make(1.0, 1.0, 1.0);
    struct glint_medium_stack st;
    double t_prev = 0.0;
    bool track = tr->do_absorption && media != NULL;
    ctx->stats.shadow++;
    if (track) st = *media;
    /* every crossing blocks (opaque shadows, or no refraction): whether the
     * segment is blocked is the whole question, not which surface blocks it */
    if (tr->settings.shadows == GLINT_SHADOW_OPAQUE || !tr->do_refraction) {
        if (occluded(tr, ctx, slot, o, l, dist)) return glint_vec3_make(0.0, 0.0, 0.0);
    } else {
        int crossings = shadow_crossings(tr, ctx, o, l, dist, track, &st, &trans, &t_prev);
        if (crossings < 0 || crossings == GLINT_SHADOW_MAX_CROSSINGS)
            return glint_vec3_make(0.0, 0.0, 0.0);
    }
    if (track) {
        const glint_vec3 *sigma = glint_media_absorption(tr->scene, &st);
        if (sigma) {
            ctx->stats.beer_evals++;
            trans = glint_vec3_mul(trans, glint_beer_transmittance3(*sigma, dist - t_prev));
        }
    }
    return trans;
}

/* Phong: ka C + sum_lights S I (kd C (N.L) + ks max(0, Rv.L)^h). */
static GLINT_ALWAYS_INLINE glint_vec3 local_shading(const struct glint_tracer *tr,
                                                    struct glint_trace_ctx *ctx,
                                                    const struct glint_material *m, glint_vec3 p,
                                                    glint_vec3 n, glint_vec3 d, double magnitude,
                                                    const struct glint_medium_stack *media,
                                                    int depth, struct glint_raytree_node *node)
{
    const struct glint_scene *scene = tr->scene;
    int level = depth < GLINT_SHADOW_CACHE_DEPTHS ? depth : GLINT_SHADOW_CACHE_DEPTHS - 1;
    glint_vec3 c = surface_color(tr, m, p);
    glint_vec3 kd_c = glint_vec3_mul(m->kd, c);
    glint_vec3 color = glint_vec3_mul(m->ka, c);
    glint_vec3 rv = glint_reflect(d, n);
    glint_vec3 origin = glint_offset_origin(p, n, magnitude, tr->settings.offset,
                                            tr->settings.offset_eps);
    int k;
    for (k = 0; k < scene->light_count; k++) {
        const struct glint_light *light = &scene->lights[k];
        glint_vec3 to_light = glint_vec3_sub(light->position, p);
        double dist = glint_vec3_length(to_light);
        glint_vec3 l, s, contrib;
        double cos_l, spec;
        if (!(dist > 0.0)) continue;
        l = glint_vec3_scale(to_light, 1.0 / dist);
        cos_l = glint_vec3_dot(n, l);
        if (cos_l < GLINT_LIGHT_COS_EPS) continue;
        if (tr->do_shadows) {
            glint_vec3 to_light_o = glint_vec3_sub(light->position, origin);
            double dist_o = glint_vec3_length(to_light_o);
            int slot = k < GLINT_SHADOW_CACHE_LIGHTS ? k * GLINT_SHADOW_CACHE_DEPTHS + level : -1;
            s = shadow_transmission(tr, ctx, slot, origin,
                                    glint_vec3_scale(to_light_o, 1.0 / dist_o), dist_o, media);
            if (node) {
                if (k < 8) node->light_transmission[k] = s;
                node->shadow_rays++;
            }
            if (s.x <= 0.0 && s.y <= 0.0 && s.z <= 0.0) continue;
        } else {
            s = glint_vec3_make(1.0, 1.0, 1.0);
        }
        contrib = glint_vec3_scale(kd_c, cos_l);
        spec = glint_vec3_dot(rv, l);
        if (spec > 0.0 && (m->ks.x > 0.0 || m->ks.y > 0.0 || m->ks.z > 0.0))
            contrib = glint_vec3_madd(contrib, m->ks, pow(spec, m->shininess));
        color = glint_vec3_add(color, glint_vec3_mul(glint_vec3_mul(s, light->color), contrib));
    }
    return color;
}

/* Fresnel factor R of the material's mode at an interface n_i -> n_t, in the
 * render's arithmetic (the forms that use cos_t have a plain twin). */
static double fresnel_factor(enum glint_fresnel_mode mode, bool plain, double n_i, double n_t,
                             double cos_i)
{
    struct glint_fresnel f;
    switch (mode) {
    case GLINT_FRESNEL_CONSTANT: return glint_fresnel_r0(n_i, n_t);
    case GLINT_FRESNEL_SCHLICK: return glint_fresnel_schlick(n_i, n_t, cos_i);
    case GLINT_FRESNEL_SCHLICK2:
        return plain ? glint_fresnel_schlick2_plain(n_i, n_t, cos_i)
                     : glint_fresnel_schlick2(n_i, n_t, cos_i);
    case GLINT_FRESNEL_EXACT:
        if (plain)
            glint_fresnel_exact_plain(n_i, n_t, cos_i, &f);
        else
            glint_fresnel_exact(n_i, n_t, cos_i, &f);
        return f.r;
    case GLINT_FRESNEL_NONE: break;
    }
    return 0.0;
}

/* ---- recursion -------------------------------------------------------------- */

static glint_vec3 trace(const struct glint_tracer *tr, struct glint_trace_ctx *ctx,
                        glint_vec3 o, glint_vec3 d, const struct glint_medium_stack *media,
                        int depth, double weight, enum glint_ray_kind kind, int parent);

static glint_vec3 trace_child(const struct glint_tracer *tr, struct glint_trace_ctx *ctx,
                              glint_vec3 o, glint_vec3 d, const struct glint_medium_stack *media,
                              int depth, double weight, enum glint_ray_kind kind, int parent)
{
    glint_vec3 c;
    if (tr->settings.threshold > 0.0 && weight < tr->settings.threshold) {
        ctx->stats.saved++;
        ctx->stats.dropped_threshold += weight;
        return glint_vec3_make(0.0, 0.0, 0.0);
    }
    if (kind == GLINT_RAY_REFRACTED)
        ctx->stats.refracted++;
    else
        ctx->stats.reflected++;
    c = trace(tr, ctx, o, d, media, depth, weight, kind, parent);
    if (!glint_vec3_isfinite(c)) {
        ctx->stats.nonfinite++;
        c = glint_vec3_make(0.0, 0.0, 0.0);
    }
    return c;
}

static struct glint_raytree_node *tree_node(struct glint_trace_ctx *ctx, int parent,
                                            enum glint_ray_kind kind, int depth, double weight,
                                            glint_vec3 o, glint_vec3 d)
{
    struct glint_raytree *tree = ctx->tree;
    struct glint_raytree_node *node;
    if (tree == NULL) return NULL;
    if (tree->count >= tree->capacity) {
        tree->truncated = 1;
        return NULL;
    }
    node = &tree->nodes[tree->count];
    memset(node, 0, sizeof *node);
    node->id = tree->count++;
    node->parent = parent;
    node->kind = kind;
    node->depth = depth;
    node->weight = weight;
    node->object = -1;
    node->origin = o;
    node->dir = d;
    return node;
}

static GLINT_ALWAYS_INLINE void hit_frame_at(const struct glint_tracer *tr,
                                             struct glint_trace_ctx *ctx,
                                             const struct glint_hit *h, glint_vec3 o,
                                             glint_vec3 d, struct hit_frame *f)
{
    struct glint_surface_point sp;
    double d_n;
    glint_shape_surface(&tr->scene->objects[h->object].shape, h->surface, o, d, h->t, &sp);
    f->p = sp.point;
    f->n_region = sp.normal;
    f->magnitude = sp.magnitude;
    /* a NaN point or normal would not propagate to the colour everywhere (a NaN
     * direction finds no hit and returns the background): count it here */
    if (!glint_vec3_isfinite(f->p) || !glint_vec3_isfinite(f->n_region)) ctx->stats.nonfinite++;

    /* shading normal faces the incoming ray; entering <=> d against the region normal.
     * A grazing ray (d.n == 0 exactly: a tangent hit; planes never give one) lies
     * outside the sphere it touches, so N is that sphere's outward normal: the region
     * normal on an outer surface, its negation on a shell's inner one. Taking it as
     * leaving would flip N inwards and start the secondary rays inside the sphere,
     * where they creep along the surface hit after hit. */
    d_n = glint_vec3_dot(d, f->n_region);
    f->entering = d_n < 0.0 || (d_n == 0.0 && h->surface == 0);
    f->n = f->entering ? f->n_region : glint_vec3_neg(f->n_region);
    f->cos_i = -glint_vec3_dot(d, f->n);
    if (f->cos_i <= 0.0) f->cos_i = 0.0; /* also -0 (grazing) to +0 */
    if (f->cos_i > 1.0) f->cos_i = 1.0;
}

/* The normal local shading uses: f->n, or for a triangle with vertex normals
 * (NFF `pp`) their interpolation turned to f->n's side; f->n still decides
 * sidedness and the secondary rays. */
static glint_vec3 shading_normal(const struct glint_tracer *tr, const struct glint_hit *h,
                                 const struct hit_frame *f)
{
    const struct glint_shape *s = &tr->scene->objects[h->object].shape;
    if (s->kind != GLINT_SHAPE_TRIANGLE || s->triangle.mesh->normals == NULL) return f->n;
    return glint_triangle_shading_normal(&s->triangle, f->p, f->n);
}

/* Indices of this interface from the medium stack, then Snell; moves the
 * Fresnel share of c_t to c_r (cR' = cR + R cT, cT' = cT - R cT). */
static GLINT_ALWAYS_INLINE void refraction_at(const struct glint_tracer *tr,
                                              struct glint_trace_ctx *ctx,
                                              const struct glint_material *m,
                                              const struct glint_hit *h, const struct hit_frame *f,
                                              glint_vec3 d, const struct glint_medium_stack *media,
                                              double *c_r, double *c_t, struct refraction *rf,
                                              struct glint_raytree_node *node)
{
    const struct glint_scene *scene = tr->scene;
    double n_i = glint_media_ior(scene, media), n_t, fr = 0.0;
    bool plain = tr->settings.arithmetic == GLINT_ARITHMETIC_PLAIN;
    cross(tr, ctx, media, h, f->entering, &rf->next);
    n_t = glint_media_ior(scene, &rf->next);
    rf->tir = plain ? !glint_refract_plain(d, f->n, n_i, n_t, &rf->t_dir, &rf->cos_t)
                    : !glint_refract_n(d, f->n, n_i, n_t, &rf->t_dir, &rf->cos_t);
    if (n_i == n_t) { /* index matched: straight through, bit for bit */
        rf->t_dir = d;
        rf->cos_t = f->cos_i;
        rf->tir = false;
        rf->matched = true;
    }
    if (tr->do_fresnel && m->fresnel != GLINT_FRESNEL_NONE) {
        ctx->stats.fresnel_evals++;
        fr = fresnel_factor(m->fresnel, plain, n_i, n_t, f->cos_i);
        *c_r += fr * *c_t;
        *c_t -= fr * *c_t;
    }
    if (node) {
        node->n_t = n_t;
        node->cos_theta_t = rf->tir ? 0.0 : rf->cos_t;
        node->tir = rf->tir;
        node->fresnel_r = fr;
    }
}

/* color + cR' trace(reflected) + cT' trace(refracted), below the depth limit. */
static glint_vec3 secondary_rays(const struct glint_tracer *tr, struct glint_trace_ctx *ctx,
                                 const struct glint_material *m, const struct glint_hit *h,
                                 const struct hit_frame *f, glint_vec3 d,
                                 const struct glint_medium_stack *media, int depth, double weight,
                                 double c_r, double c_t, glint_vec3 color,
                                 struct glint_raytree_node *node)
{
    int node_id = node ? node->id : -1;
    struct refraction rf;
    rf.t_dir = d;
    rf.cos_t = 0.0;
    rf.tir = rf.matched = false;
    if (c_t > 0.0) refraction_at(tr, ctx, m, h, f, d, media, &c_r, &c_t, &rf, node);

    /* total internal reflection: the refracted share is reflected */
    if (rf.tir) {
        ctx->stats.tir++;
        c_r += c_t;
        c_t = 0.0;
    }
    if (node) {
        node->c_reflect = c_r;
        node->c_refract = c_t;
    }
    /* a NaN weight would skip its branch silently (NaN > 0 is false): count it */
    if (!(isfinite(c_r) && isfinite(c_t) && isfinite(rf.cos_t) && glint_vec3_isfinite(rf.t_dir)))
        ctx->stats.nonfinite++;
    if (c_r > 0.0) {
        glint_vec3 r_dir = glint_reflect(d, f->n);
        glint_vec3 r_o = glint_offset_origin(f->p, f->n, f->magnitude, tr->settings.offset,
                                             tr->settings.offset_eps);
        glint_vec3 lr = trace_child(tr, ctx, r_o, r_dir, media, depth + 1, weight * c_r,
                                    rf.tir ? GLINT_RAY_TIR : GLINT_RAY_REFLECTED, node_id);
        color = glint_vec3_madd(color, lr, c_r);
    }
    if (c_t > 0.0) {
        /* an index-matched crossing continues the same line (offset along d):
         * an offset along -n would shift the ray sideways by eps sin(theta_i)
         * and lengthen its Beer chord by eps sin^2/cos near the rim */
        glint_vec3 t_o = glint_offset_origin(f->p, rf.matched ? d : glint_vec3_neg(f->n),
                                             f->magnitude, tr->settings.offset,
                                             tr->settings.offset_eps);
        glint_vec3 lt = trace_child(tr, ctx, t_o, rf.t_dir, &rf.next, depth + 1, weight * c_t,
                                    GLINT_RAY_REFRACTED, node_id);
        color = glint_vec3_madd(color, lt, c_t);
    }
    return color;
}

static void record_hit(struct glint_raytree_node *node, const struct glint_hit *h,
                       const struct hit_frame *f, double n_i)
{
    node->hit = 1;
    node->object = h->object;
    node->point = f->p;
    node->t = h->t;
    node->entering = f->entering;
    node->cos_theta_i = f->cos_i;
    node->n_i = node->n_t = n_i;
}

static glint_vec3 trace(const struct glint_tracer *tr, struct glint_trace_ctx *ctx,
                        glint_vec3 o, glint_vec3 d, const struct glint_medium_stack *media,
                        int depth, double weight, enum glint_ray_kind kind, int parent)
{
    const struct glint_scene *scene = tr->scene;
    struct glint_raytree_node *node = tree_node(ctx, parent, kind, depth, weight, o, d);
    const glint_vec3 *sigma = tr->do_absorption ? glint_media_absorption(scene, media) : NULL;
    const struct glint_material *m;
    glint_vec3 local, color;
    double c_r, c_t, c_local;
    struct hit_frame f;
    struct glint_hit h;

    if (depth > ctx->stats.max_depth_reached) ctx->stats.max_depth_reached = depth;

    /* find the nearest hit; escaping rays see the background */
    if (!find_hit(tr, o, d, 0.0, INFINITY, &h)) {
        color = scene->background;
        if (sigma) { /* an infinite path through an absorbing medium */
            ctx->stats.beer_evals++;
            color = glint_vec3_mul(color, glint_beer_transmittance3(*sigma, INFINITY));
        }
        if (node) node->color = color;
        return color;
    }
    m = &scene->materials[scene->objects[h.object].material];
    hit_frame_at(tr, ctx, &h, o, d, &f);
    if (node) record_hit(node, &h, &f, glint_media_ior(scene, media));

    /* local shading, then the secondary rays (course notes' combination) */
    c_r = tr->do_reflection ? m->reflect : 0.0;
    c_t = tr->do_refraction ? m->refract : 0.0;
    c_local = m->combine == GLINT_COMBINE_ADDITIVE ? 1.0 : 1.0 - m->reflect - m->refract;
    local = c_local > 0.0 ? local_shading(tr, ctx, m, f.p,
                                          tr->vertex_normals ? shading_normal(tr, &h, &f) : f.n,
                                          d, f.magnitude, media, depth, node)
                          : glint_vec3_make(0.0, 0.0, 0.0);
    color = glint_vec3_scale(local, c_local > 0.0 ? c_local : 0.0);
    if (c_r > 0.0 || c_t > 0.0) {
        if (depth >= tr->settings.max_depth) {
            /* the children would share weight (c_r + c_t): Fresnel and total
             * internal reflection move weight between them, never change it */
            ctx->stats.depth_limited++;
            ctx->stats.dropped_depth += weight * (c_r + c_t);
        } else
            color = secondary_rays(tr, ctx, m, &h, &f, d, media, depth, weight, c_r, c_t, color,
                                   node);
    }

    /* Beer: everything arriving along this segment crossed the medium for h.t */
    if (sigma) {
        ctx->stats.beer_evals++;
        color = glint_vec3_mul(color, glint_beer_transmittance3(*sigma, h.t));
    }
    if (node) node->color = color;
    return color;
}

/* ---- entry points ----------------------------------------------------------- */

/* Whether a triangle of the scene interpolates vertex normals: without one, the
 * shading normal is the hit's normal and no hit looks up its shape's kind. */
static bool has_vertex_normals(const struct glint_scene *scene)
{
    int k;
    for (k = 0; k < scene->object_count; k++) {
        const struct glint_shape *s = &scene->objects[k].shape;
        if (s->kind == GLINT_SHAPE_TRIANGLE && s->triangle.mesh->normals != NULL) return true;
    }
    return false;
}

/* The bounding hierarchy, when asked for and enough shapes are bounded to pay. */
static glint_status init_hierarchy(struct glint_tracer *tr, enum glint_tracer_accel accel,
                                   struct glint_error *err)
{
    const struct glint_scene *scene = tr->scene;
    struct glint_bounds b;
    int k, bounded = 0;
    glint_status st;
    for (k = 0; k < scene->object_count; k++)
        if (glint_shape_bounds(&scene->objects[k].shape, &b)) bounded++;
    if (accel != GLINT_TRACER_ACCEL_AUTO || bounded < GLINT_BVH_MIN_OBJECTS) return GLINT_OK;
    tr->bvh_seconds = glint_clock_now();
    st = glint_bvh_build(&tr->bvh, &scene->objects[0].shape, sizeof scene->objects[0],
                         scene->object_count, err);
    tr->bvh_seconds = glint_clock_now() - tr->bvh_seconds;
    if (st != GLINT_OK) return st;
    tr->use_bvh = true;
    return GLINT_OK;
}

glint_status glint_tracer_init(struct glint_tracer *tr, const struct glint_scene *scene,
                               const struct glint_render_settings *settings,
                               unsigned effects, enum glint_tracer_accel accel,
                               struct glint_error *err)
{
    glint_status st;
    memset(tr, 0, sizeof *tr);
    tr->scene = scene;
    tr->settings = *settings;
    tr->do_shadows = (effects & GLINT_EFFECT_SHADOWS) != 0;
    tr->do_reflection = (effects & GLINT_EFFECT_REFLECTION) != 0;
    tr->do_refraction = (effects & GLINT_EFFECT_REFRACTION) != 0;
    tr->do_fresnel = (effects & GLINT_EFFECT_FRESNEL) != 0;
    tr->do_absorption = (effects & GLINT_EFFECT_ABSORPTION) != 0;
    tr->do_texture = (effects & GLINT_EFFECT_TEXTURE) != 0;
    tr->stokes = (effects & GLINT_EFFECT_POLARIZATION) != 0 &&
                 settings->polarization == GLINT_POLARIZATION_STOKES;
    st = glint_camera_setup(&scene->camera, settings->width, settings->height, &tr->camera, err);
    if (st != GLINT_OK) return st;
    /* the camera's media decide n_i (refraction) and Beer on the primary segment
     * (absorption: a camera inside an absorbing, even opaque, object); refuse
     * media nested deeper than the stack holds rather than drop entries */
    if (tr->do_refraction || tr->do_absorption) {
        if ((st = glint_effects_check_depth(scene, err)) != GLINT_OK) return st;
        st = glint_media_at(scene, scene->camera.position, &tr->camera_media, err);
        if (st != GLINT_OK) return st;
    }
    /* the hierarchy, or else the flat set: each holds its own copy of the shapes */
    st = init_hierarchy(tr, accel, err);
    if (st == GLINT_OK && !tr->use_bvh)
        st = glint_shape_set_build(&tr->shapes,
                                   scene->object_count > 0 ? &scene->objects[0].shape : NULL,
                                   sizeof scene->objects[0], scene->object_count, err);
    /* wavelength samples for a dispersive medium (tracer_spectral.c) */
    if (st == GLINT_OK && (effects & GLINT_EFFECT_DISPERSION) && !tr->stokes &&
        settings->dispersion == GLINT_DISPERSION_SPECTRAL && glint_effects_dispersive(scene)) {
        st = glint_spectral_create(settings->wavelengths, &tr->spectral, err);
        if (st != GLINT_OK) glint_tracer_destroy(tr);
    }
    tr->other_path = tr->stokes || tr->spectral != NULL;
    tr->vertex_normals = has_vertex_normals(scene);
    return st;
}

void glint_tracer_destroy(struct glint_tracer *tr)
{
    if (tr->use_bvh) glint_bvh_destroy(&tr->bvh);
    tr->use_bvh = false;
    glint_shape_set_destroy(&tr->shapes);
    glint_spectral_destroy(tr->spectral);
    tr->spectral = NULL;
}

glint_vec3 glint_tracer_trace_ray(const struct glint_tracer *tr, struct glint_trace_ctx *ctx,
                                  glint_vec3 origin, glint_vec3 dir,
                                  const struct glint_medium_stack *media)
{
    glint_vec3 c = trace(tr, ctx, origin, dir, media, 0, 1.0, GLINT_RAY_PRIMARY, -1);
    if (!glint_vec3_isfinite(c)) {
        ctx->stats.nonfinite++;
        c = glint_vec3_make(0.0, 0.0, 0.0);
    }
    return c;
}

glint_vec3 glint_tracer_pixel_sample(const struct glint_tracer *tr, struct glint_trace_ctx *ctx,
                                     int i, int j, double sx, double sy)
{
    glint_vec3 d = glint_camera_ray(&tr->camera, i, j, sx, sy);
    ctx->stats.primary++;
    return glint_tracer_trace_ray(tr, ctx, glint_camera_origin(&tr->camera, d), d,
                                  &tr->camera_media);
}

/* ---- shared with the Stokes path (render/tracer_internal.h) ------------------ */

void glint_tracer_hit_frame(const struct glint_tracer *tr, struct glint_trace_ctx *ctx,
                            const struct glint_hit *h, glint_vec3 o, glint_vec3 d,
                            struct hit_frame *f)
{
    hit_frame_at(tr, ctx, h, o, d, f);
}

glint_vec3 glint_tracer_local_shading(const struct glint_tracer *tr, struct glint_trace_ctx *ctx,
                                      const struct glint_material *m, const struct glint_hit *h,
                                      const struct hit_frame *f, glint_vec3 d,
                                      const struct glint_medium_stack *media)
{
    return local_shading(tr, ctx, m, f->p, tr->vertex_normals ? shading_normal(tr, h, f) : f->n,
                         d, f->magnitude, media, 0, NULL);
}

void glint_tracer_refraction(const struct glint_tracer *tr, struct glint_trace_ctx *ctx,
                             const struct glint_material *m, const struct glint_hit *h,
                             const struct hit_frame *f, glint_vec3 d,
                             const struct glint_medium_stack *media, double *c_r, double *c_t,
                             struct refraction *rf)
{
    refraction_at(tr, ctx, m, h, f, d, media, c_r, c_t, rf, NULL);
}

double glint_tracer_fresnel_factor(enum glint_fresnel_mode mode, bool plain, double n_i,
                                   double n_t, double cos_i)
{
    return fresnel_factor(mode, plain, n_i, n_t, cos_i);
}
