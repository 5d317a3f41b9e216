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

#include <float.h>
#include <math.h>
#include <string.h>

#include "geom/bvh.h"
#include "geom/offset.h"
#include "geom/plane.h"
#include "geom/sphere.h"
#include "optics/beer.h"
#include "optics/fresnel.h"
#include "optics/snell.h"
#include "scene/effects.h"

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

struct hit {
    double t;
    int object;
    int surface; /* 0: outer sphere, plane; 1: inner sphere of a hollow shell */
};

/* ---- intersection ----------------------------------------------------------- */

static void consider(struct hit *best, double t, double t_min, double t_max, int object,
                     int surface)
{
    if (t > t_min && t < t_max && t < best->t) {
        best->t = t;
        best->object = object;
        best->surface = surface;
    }
}

/* Nearest hit with t_min < t < t_max; false if none. */
static bool nearest_hit(const struct glint_scene *scene, glint_vec3 o, glint_vec3 d,
                        double t_min, double t_max, struct hit *best)
{
    int k;
    best->t = INFINITY;
    best->object = -1;
    best->surface = 0;
    for (k = 0; k < scene->object_count; k++) {
        const struct glint_object *ob = &scene->objects[k];
        double t0, t1;
        switch (ob->kind) {
        case GLINT_SHAPE_SPHERE:
            if (glint_sphere_intersect(ob->center, ob->radius, o, d, &t0, &t1)) {
                consider(best, t0, t_min, t_max, k, 0);
                consider(best, t1, t_min, t_max, k, 0);
            }
            break;
        case GLINT_SHAPE_HOLLOW_SPHERE:
            if (glint_sphere_intersect(ob->center, ob->radius, o, d, &t0, &t1)) {
                consider(best, t0, t_min, t_max, k, 0);
                consider(best, t1, t_min, t_max, k, 0);
                if (glint_sphere_intersect(ob->center, ob->radius - ob->thickness, o, d,
                                           &t0, &t1)) {
                    consider(best, t0, t_min, t_max, k, 1);
                    consider(best, t1, t_min, t_max, k, 1);
                }
            }
            break;
        case GLINT_SHAPE_PLANE:
            if (glint_plane_intersect(ob->normal, ob->offset, o, d, &t0))
                consider(best, t0, t_min, t_max, k, 0);
            break;
        }
    }
    return best->object >= 0;
}

/* nearest_hit through the tracer's bounding hierarchy when it has one (same hit,
 * bit for bit: geom/bvh.h), else the loop above. */
static bool find_hit(const struct glint_tracer *tr, glint_vec3 o, glint_vec3 d, double t_min,
                     double t_max, struct hit *best)
{
    struct glint_bvh_hit h;
    if (!tr->use_bvh) return nearest_hit(tr->scene, o, d, t_min, t_max, best);
    if (!glint_bvh_nearest(&tr->bvh, tr->scene, o, d, t_min, t_max, &h)) {
        best->t = INFINITY;
        best->object = -1;
        best->surface = 0;
        return false;
    }
    best->t = h.t;
    best->object = h.object;
    best->surface = h.surface;
    return true;
}

/* Hit point (reprojected onto spheres), outward normal of the object's material
 * region, and the coordinate magnitude for the scaled offset. */
static void surface_at(const struct glint_object *ob, int surface, glint_vec3 o, glint_vec3 d,
                       double t, glint_vec3 *p, glint_vec3 *n, double *magnitude)
{
    if (ob->kind == GLINT_SHAPE_PLANE) {
        *p = glint_vec3_madd(o, d, t);
        *n = ob->normal;
        *magnitude = fabs(ob->offset);
        return;
    }
    {
        double r = surface == 1 ? ob->radius - ob->thickness : ob->radius;
        *p = glint_sphere_reproject(ob->center, r, glint_vec3_madd(o, d, t));
        *n = glint_vec3_scale(glint_vec3_sub(*p, ob->center), 1.0 / r);
        /* the inner surface bounds the glass from inside: its region normal points in */
        if (surface == 1) *n = glint_vec3_neg(*n);
        *magnitude = glint_vec3_max_abs(ob->center) + ob->radius;
    }
}

/* ---- media ------------------------------------------------------------------ */

static double medium_ior(const struct glint_scene *scene, const struct glint_medium_stack *m)
{
    return m->count > 0 ? scene->materials[m->e[m->count - 1].material].ior
                        : scene->ambient_ior;
}

static const glint_vec3 *medium_absorption(const struct glint_scene *scene,
                                           const struct glint_medium_stack *m)
{
    return m->count > 0 ? &scene->materials[m->e[m->count - 1].material].absorption : NULL;
}

static void medium_push(struct glint_medium_stack *m, int object, int material,
                        struct glint_stats *stats)
{
    if (m->count >= GLINT_MEDIUM_STACK_MAX) {
        stats->medium_overflow++;
        return;
    }
    m->e[m->count].object = object;
    m->e[m->count].material = material;
    m->count++;
}

/* The media on the far side of a surface crossing. Entering the object's material
 * region replaces whatever region of that object the ray was in (the cavity of a
 * shell) by the material; leaving it removes the object's entry, and leaving a
 * shell's glass through its inner surface enters the cavity's fill if it has one. */
static void medium_cross(const struct glint_scene *scene, const struct glint_medium_stack *in,
                         int object, int surface, bool entering, struct glint_medium_stack *out,
                         struct glint_stats *stats)
{
    const struct glint_object *ob = &scene->objects[object];
    int k;
    *out = *in;
    stats->medium_ops++;
    for (k = out->count - 1; k >= 0; k--) {
        if (out->e[k].object == object) {
            memmove(&out->e[k], &out->e[k + 1],
                    (size_t)(out->count - 1 - k) * sizeof out->e[0]);
            out->count--;
            break;
        }
    }
    if (entering)
        medium_push(out, object, ob->material, stats);
    else if (surface == 1 && ob->fill_material >= 0)
        medium_push(out, object, ob->fill_material, stats);
}

void glint_tracer_media_at(const struct glint_scene *scene, glint_vec3 p,
                           struct glint_medium_stack *media)
{
    /* planes (infinite) enclose everything, then spheres from the largest down */
    int order[1024];
    int n = 0, k, a, b;
    media->count = 0;
    for (k = 0; k < scene->object_count && n < 1024; k++) order[n++] = k;
    for (a = 1; a < n; a++) { /* insertion sort by decreasing extent; planes first */
        int key = order[a];
        const struct glint_object *ok = &scene->objects[key];
        double ek = ok->kind == GLINT_SHAPE_PLANE ? HUGE_VAL : ok->radius;
        for (b = a - 1; b >= 0; b--) {
            const struct glint_object *ob = &scene->objects[order[b]];
            double eb = ob->kind == GLINT_SHAPE_PLANE ? HUGE_VAL : ob->radius;
            if (eb >= ek) break;
            order[b + 1] = order[b];
        }
        order[b + 1] = key;
    }
    for (a = 0; a < n; a++) {
        const struct glint_object *ob = &scene->objects[order[a]];
        int material = -1;
        if (ob->kind == GLINT_SHAPE_PLANE) {
            if (glint_vec3_dot(ob->normal, p) < ob->offset) material = ob->material;
        } else {
            double dist = glint_vec3_length(glint_vec3_sub(p, ob->center));
            if (dist < ob->radius) {
                if (ob->kind == GLINT_SHAPE_SPHERE || dist > ob->radius - ob->thickness)
                    material = ob->material;
                else
                    material = ob->fill_material;
            }
        }
        if (material >= 0 && media->count < GLINT_MEDIUM_STACK_MAX) {
            media->e[media->count].object = order[a];
            media->e[media->count].material = material;
            media->count++;
        }
    }
}

/* ---- shading ---------------------------------------------------------------- */

static glint_vec3 surface_color(const struct glint_tracer *tr, const struct glint_material *m,
                                glint_vec3 p)
{
    if (tr->do_texture && m->has_checker) {
        double s = m->checker.size;
        double cells = floor(p.x / s + GLINT_CHECKER_EPS) + floor(p.y / s + GLINT_CHECKER_EPS) +
                       floor(p.z / s + GLINT_CHECKER_EPS);
        return fmod(fabs(cells), 2.0) < 0.5 ? m->checker.a : m->checker.b;
    }
    return glint_vec3_make(1.0, 1.0, 1.0);
}

/* What reaches p from a light at distance dist along unit l: 0 if an opaque object
 * is in the way; through transparent objects (filtered mode, POV-Ray's rule) the
 * light is multiplied by cT at every crossing and by Beer inside media. */
static glint_vec3 shadow_transmission(const struct glint_tracer *tr, struct glint_trace_ctx *ctx,
                                      glint_vec3 o, glint_vec3 l, double dist,
                                      const struct glint_medium_stack *media)
{
    const struct glint_scene *scene = tr->scene;
    glint_vec3 trans = glint_vec3_make(1.0, 1.0, 1.0);
    struct glint_medium_stack st;
    double t_prev = 0.0;
    int crossings;
    struct hit h;
    bool track = tr->do_absorption && media != NULL;
    ctx->stats.shadow++;
    if (track) st = *media;
    for (crossings = 0; crossings < GLINT_SHADOW_MAX_CROSSINGS; crossings++) {
        const struct glint_material *m;
        if (!find_hit(tr, o, l, t_prev, dist, &h)) break;
        m = &scene->materials[scene->objects[h.object].material];
        if (tr->settings.shadows == GLINT_SHADOW_OPAQUE || m->refract <= 0.0 ||
            !tr->do_refraction)
            return glint_vec3_make(0.0, 0.0, 0.0);
        if (track) {
            const glint_vec3 *sigma = medium_absorption(scene, &st);
            glint_vec3 p, n;
            double mag;
            struct glint_medium_stack next;
            if (sigma) {
                ctx->stats.beer_evals++;
                trans = glint_vec3_mul(trans, glint_beer_transmittance3(*sigma, h.t - t_prev));
            }
            surface_at(&scene->objects[h.object], h.surface, o, l, h.t, &p, &n, &mag);
            medium_cross(scene, &st, h.object, h.surface, glint_vec3_dot(l, n) < 0.0, &next,
                         &ctx->stats);
            st = next;
        }
        trans = glint_vec3_scale(trans, m->refract);
        t_prev = h.t;
    }
    if (crossings == GLINT_SHADOW_MAX_CROSSINGS) return glint_vec3_make(0.0, 0.0, 0.0);
    if (track) {
        const glint_vec3 *sigma = medium_absorption(scene, &st);
        if (sigma) {
            ctx->stats.beer_evals++;
            trans = glint_vec3_mul(trans, glint_beer_transmittance3(*sigma, dist - t_prev));
        }
    }
    return trans;
}

/* Phong: ka C + sum_lights S I (kd C (N.L) + ks max(0, Rv.L)^h). */
static glint_vec3 local_shading(const struct glint_tracer *tr, struct glint_trace_ctx *ctx,
                                const struct glint_material *m, glint_vec3 p, glint_vec3 n,
                                glint_vec3 d, double magnitude,
                                const struct glint_medium_stack *media,
                                struct glint_raytree_node *node)
{
    const struct glint_scene *scene = tr->scene;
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
            s = shadow_transmission(tr, ctx, origin, glint_vec3_scale(to_light_o, 1.0 / dist_o),
                                    dist_o, media);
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

/* Fresnel factor R of the material's mode at an interface n_i -> n_t. */
static double fresnel_factor(enum glint_fresnel_mode mode, double n_i, double n_t,
                             double cos_i)
{
    struct glint_fresnel f;
    switch (mode) {
    case GLINT_FRESNEL_CONSTANT: return glint_fresnel_r0(n_i, n_t);
    case GLINT_FRESNEL_SCHLICK: return glint_fresnel_schlick(n_i, n_t, cos_i);
    case GLINT_FRESNEL_SCHLICK2: return glint_fresnel_schlick2(n_i, n_t, cos_i);
    case GLINT_FRESNEL_EXACT: glint_fresnel_exact(n_i, n_t, cos_i, &f); return f.r;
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

static glint_vec3 trace(const struct glint_tracer *tr, struct glint_trace_ctx *ctx,
                        glint_vec3 o, glint_vec3 d, const struct glint_medium_stack *media,
                        int depth, double weight, enum glint_ray_kind kind, int parent)
{
    const struct glint_scene *scene = tr->scene;
    struct glint_raytree_node *node = tree_node(ctx, parent, kind, depth, weight, o, d);
    int node_id = node ? node->id : -1;
    const glint_vec3 *sigma = tr->do_absorption ? medium_absorption(scene, media) : NULL;
    const struct glint_object *ob;
    const struct glint_material *m;
    glint_vec3 p, n_region, n, local, color;
    double magnitude, cos_i, c_r, c_t, c_local;
    bool entering;
    struct hit h;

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
    ob = &scene->objects[h.object];
    m = &scene->materials[ob->material];
    surface_at(ob, h.surface, o, d, h.t, &p, &n_region, &magnitude);
    /* a NaN point or normal would not propagate to the colour everywhere (a NaN
     * direction finds no hit and returns the background): count it here */
    if (!glint_vec3_isfinite(p) || !glint_vec3_isfinite(n_region)) ctx->stats.nonfinite++;

    /* shading normal faces the incoming ray; entering <=> d against the region normal.
     * A grazing ray (d.n == 0 exactly: a tangent hit; planes never give one) lies
     * outside the sphere it touches, so N is that sphere's outward normal: the region
     * normal on an outer surface, its negation on a shell's inner one. Taking it as
     * leaving would flip N inwards and start the secondary rays inside the sphere,
     * where they creep along the surface hit after hit. */
    {
        double d_n = glint_vec3_dot(d, n_region);
        entering = d_n < 0.0 || (d_n == 0.0 && h.surface == 0);
    }
    n = entering ? n_region : glint_vec3_neg(n_region);
    cos_i = -glint_vec3_dot(d, n);
    if (cos_i <= 0.0) cos_i = 0.0; /* also -0 (grazing) to +0 */
    if (cos_i > 1.0) cos_i = 1.0;
    if (node) {
        node->hit = 1;
        node->object = h.object;
        node->point = p;
        node->t = h.t;
        node->entering = entering;
        node->cos_theta_i = cos_i;
        node->n_i = node->n_t = medium_ior(scene, media);
    }

    c_r = tr->do_reflection ? m->reflect : 0.0;
    c_t = tr->do_refraction ? m->refract : 0.0;
    c_local = 1.0 - m->reflect - m->refract;
    local = c_local > 0.0 ? local_shading(tr, ctx, m, p, n, d, magnitude, media, node)
                          : glint_vec3_make(0.0, 0.0, 0.0);
    color = glint_vec3_scale(local, c_local > 0.0 ? c_local : 0.0);

    if (c_r > 0.0 || c_t > 0.0) {
        if (depth >= tr->settings.max_depth) {
            ctx->stats.depth_limited++;
        } else {
            struct glint_medium_stack next;
            glint_vec3 t_dir = d;
            double cos_t = 0.0, fr = 0.0;
            bool tir = false, matched = false;

            /* indices of this interface from the medium stack, then Snell */
            if (c_t > 0.0) {
                double n_i = medium_ior(scene, media), n_t;
                medium_cross(scene, media, h.object, h.surface, entering, &next, &ctx->stats);
                n_t = medium_ior(scene, &next);
                tir = !glint_refract_n(d, n, n_i, n_t, &t_dir, &cos_t);
                if (n_i == n_t) { /* index matched: straight through, bit for bit */
                    t_dir = d;
                    cos_t = cos_i;
                    tir = false;
                    matched = true;
                }
                if (tr->do_fresnel && m->fresnel != GLINT_FRESNEL_NONE) {
                    ctx->stats.fresnel_evals++;
                    fr = fresnel_factor(m->fresnel, n_i, n_t, cos_i);
                    c_r += fr * c_t;
                    c_t -= fr * c_t;
                }
                if (node) {
                    node->n_t = n_t;
                    node->cos_theta_t = tir ? 0.0 : cos_t;
                    node->tir = tir;
                    node->fresnel_r = fr;
                }
            }

            /* total internal reflection: the refracted share is reflected */
            if (tir) {
                ctx->stats.tir++;
                c_r += c_t;
                c_t = 0.0;
            }
            if (node) {
                node->c_reflect = c_r;
                node->c_refract = c_t;
            }
            /* a NaN weight would skip its branch silently (NaN > 0 is false): count it */
            if (!(isfinite(c_r) && isfinite(c_t) && isfinite(cos_t) &&
                  glint_vec3_isfinite(t_dir)))
                ctx->stats.nonfinite++;
            if (c_r > 0.0) {
                glint_vec3 r_dir = glint_reflect(d, n);
                glint_vec3 r_o = glint_offset_origin(p, n, magnitude, tr->settings.offset,
                                                     tr->settings.offset_eps);
                glint_vec3 lr = trace_child(tr, ctx, r_o, r_dir, media, depth + 1,
                                            weight * c_r,
                                            tir ? GLINT_RAY_TIR : GLINT_RAY_REFLECTED, node_id);
                color = glint_vec3_madd(color, lr, c_r);
            }
            if (c_t > 0.0) {
                /* an index-matched crossing continues the same line (offset along d):
                 * an offset along -n would shift the ray sideways by eps sin(theta_i)
                 * and lengthen its Beer chord by eps sin^2/cos near the rim */
                glint_vec3 t_o = glint_offset_origin(p, matched ? d : glint_vec3_neg(n),
                                                     magnitude, tr->settings.offset,
                                                     tr->settings.offset_eps);
                glint_vec3 lt = trace_child(tr, ctx, t_o, t_dir, &next, depth + 1,
                                            weight * c_t, GLINT_RAY_REFRACTED, node_id);
                color = glint_vec3_madd(color, lt, c_t);
            }
        }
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

glint_status glint_tracer_init(struct glint_tracer *tr, const struct glint_scene *scene,
                               const struct glint_render_settings *settings,
                               unsigned effects, struct glint_error *err)
{
    glint_status st;
    memset(tr, 0, sizeof *tr);
    tr->scene = scene;
    tr->settings = *settings;
    tr->effects = effects;
    tr->do_shadows = (effects & GLINT_EFFECT_SHADOWS) != 0;
    tr->do_reflection = (effects & GLINT_EFFECT_REFLECTION) != 0;
    tr->do_refraction = (effects & GLINT_EFFECT_REFRACTION) != 0;
    tr->do_fresnel = (effects & GLINT_EFFECT_FRESNEL) != 0;
    tr->do_absorption = (effects & GLINT_EFFECT_ABSORPTION) != 0;
    tr->do_texture = (effects & GLINT_EFFECT_TEXTURE) != 0;
    st = glint_camera_setup(&scene->camera, settings->width, settings->height, &tr->camera, err);
    if (st != GLINT_OK) return st;
    /* the camera's media decide n_i (refraction) and Beer on the primary segment
     * (absorption: a camera inside an absorbing, even opaque, object) */
    if (tr->do_refraction || tr->do_absorption)
        glint_tracer_media_at(scene, scene->camera.position, &tr->camera_media);
    /* bounding hierarchy over the finite objects, for find_hit */
    {
        int k, finite = 0;
        for (k = 0; k < scene->object_count; k++)
            if (scene->objects[k].kind != GLINT_SHAPE_PLANE) finite++;
        if (glint_bvh_enabled() && finite >= GLINT_BVH_MIN_OBJECTS) {
            st = glint_bvh_build(&tr->bvh, scene, err);
            if (st != GLINT_OK) return st;
            tr->use_bvh = true;
        }
    }
    return GLINT_OK;
}

void glint_tracer_destroy(struct glint_tracer *tr)
{
    if (tr->use_bvh) glint_bvh_destroy(&tr->bvh);
    tr->use_bvh = false;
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
    return glint_tracer_trace_ray(tr, ctx, tr->camera.origin, d, &tr->camera_media);
}
