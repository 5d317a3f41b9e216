/* peer_embree tracer: glint's Whitted model (DESIGN.md "The model") written anew.
 *
 *   colour = (1 - cR - cT) * local + cR' trace(reflected) + cT' trace(refracted)
 *   Fresnel: cR' = cR + R cT, cT' = cT - R cT; total internal reflection moves the
 *   whole cT' to the reflected ray; Beer multiplies by exp(-sigma t) per segment.
 *
 * Rays are counted as glint counts them: one primary ray per pixel, one shadow ray
 * per light whose N.L passes the grazing cut at every hit with local shading, a
 * secondary ray whenever its weight is positive, below the depth limit and (with an
 * adaptive threshold) at or above the threshold. Shadows are opaque: every object
 * blocks light, as `render.shadows: opaque` does in glint. */
#include <float.h>
#include <math.h>
#include <string.h>

#include "peer.h"

/* A light is skipped when N.L is below this (grazing light contributes nothing
 * measurable); it is glint's cut, so the shadow ray counts agree. */
#define PEER_LIGHT_COS_EPS 1e-10

/* Checker cells come from floor(p / size + eps), so that a floor hit computed as
 * y = -1e-17 on the plane y = 0 lands in the cell of y = 0 (glint's rule). */
#define PEER_CHECKER_EPS 1e-10

/* Secondary rays start this many DBL_EPSILON units of the coordinate magnitude
 * off the surface: glint's scaled offset, which keeps a wide margin over the few
 * ulps of error of a hit point reprojected onto its sphere. */
#define PEER_OFFSET_ULPS 256.0

struct media {
    int count;
    int object[PEER_MEDIA_MAX], material[PEER_MEDIA_MAX];
};

struct ray_ctx {
    const struct peer_geometry *g;
    const struct peer_scene *s;
    struct peer_stats *st;
};

/* ---- media ------------------------------------------------------------------ */

static double media_ior(const struct peer_scene *s, const struct media *m)
{
    return m->count ? s->materials[m->material[m->count - 1]].ior : s->ambient_ior;
}

static const struct peer_material *media_absorber(const struct peer_scene *s,
                                                  const struct media *m)
{
    const struct peer_material *mat;
    if (!m->count) return NULL;
    mat = &s->materials[m->material[m->count - 1]];
    return mat->absorbs ? mat : NULL;
}

/* Crossing a surface of object k: the ray leaves whatever region of k it was in;
 * entering the object's material pushes it, leaving a shell's glass through its
 * inner surface pushes the cavity's fill (if any). */
static void media_cross(const struct peer_scene *s, const struct media *in, int k, int surface,
                        int entering, struct media *out)
{
    int i, mat = -1;
    *out = *in;
    for (i = out->count - 1; i >= 0; i--) {
        if (out->object[i] != k) continue;
        memmove(&out->object[i], &out->object[i + 1], (size_t)(out->count - 1 - i) * sizeof(int));
        memmove(&out->material[i], &out->material[i + 1],
                (size_t)(out->count - 1 - i) * sizeof(int));
        out->count--;
        break;
    }
    if (entering)
        mat = s->objects[k].material;
    else if (surface == 1)
        mat = s->objects[k].fill;
    if (mat >= 0 && out->count < PEER_MEDIA_MAX) {
        out->object[out->count] = k;
        out->material[out->count] = mat;
        out->count++;
    }
}

/* ---- surfaces --------------------------------------------------------------- */

/* Hit point (reprojected onto a sphere), outward normal of the material region and
 * the coordinate magnitude for the offset. */
static void surface_at(const struct peer_object *ob, int surface, vec3 o, vec3 d, double t,
                       vec3 *p, vec3 *n)
{
    vec3 q = glint_vec3_madd(o, d, t), v;
    double r, len;
    if (ob->kind == PEER_PLANE) {
        *p = q;
        *n = ob->normal;
        return;
    }
    r = surface == 1 ? ob->radius_in : ob->radius;
    v = glint_vec3_sub(q, ob->center);
    len = glint_vec3_length(v);
    *p = len > 0.0 ? glint_vec3_madd(ob->center, v, r / len) : q;
    *n = glint_vec3_scale(glint_vec3_sub(*p, ob->center), 1.0 / r);
    if (surface == 1) *n = glint_vec3_neg(*n); /* the glass lies outside the cavity */
}

static vec3 offset_origin(const struct peer_scene *s, vec3 p, vec3 side, double magnitude)
{
    double m = glint_vec3_max_abs(p), dist;
    if (s->offset_fixed) return glint_vec3_madd(p, side, s->offset_eps);
    if (magnitude > m) m = magnitude;
    dist = fmax(PEER_OFFSET_ULPS * DBL_EPSILON * m, DBL_MIN);
    return glint_vec3_madd(p, side, dist);
}

static vec3 surface_color(const struct peer_material *m, vec3 p)
{
    double c, sz = m->checker_size;
    if (!m->has_checker) return glint_vec3_make(1.0, 1.0, 1.0);
    c = floor(p.x / sz + PEER_CHECKER_EPS) + floor(p.y / sz + PEER_CHECKER_EPS) +
        floor(p.z / sz + PEER_CHECKER_EPS);
    return fmod(fabs(c), 2.0) < 0.5 ? m->checker_a : m->checker_b;
}

/* Phong: ka C + sum over unblocked lights I (kd C (N.L) + ks max(0, R.L)^h). */
static vec3 local_shading(const struct ray_ctx *rc, const struct peer_material *m, vec3 p,
                          vec3 n, vec3 d, double magnitude)
{
    const struct peer_scene *s = rc->s;
    vec3 c = surface_color(m, p);
    vec3 kd_c = glint_vec3_mul(m->kd, c), color = glint_vec3_mul(m->ka, c);
    vec3 rv = peer_reflect(d, n), origin = offset_origin(s, p, n, magnitude);
    int k;
    for (k = 0; k < s->light_count; k++) {
        const struct peer_light *light = &s->lights[k];
        vec3 to_light = glint_vec3_sub(light->position, p), l, to_o, contrib;
        double dist = glint_vec3_length(to_light), dist_o, spec;
        if (!(dist > 0.0)) continue;
        l = glint_vec3_scale(to_light, 1.0 / dist);
        if (glint_vec3_dot(n, l) < PEER_LIGHT_COS_EPS) continue;
        to_o = glint_vec3_sub(light->position, origin);
        dist_o = glint_vec3_length(to_o);
        rc->st->shadow++;
        if (rc->g->occluded(rc->g, origin, glint_vec3_scale(to_o, 1.0 / dist_o), dist_o))
            continue;
        contrib = glint_vec3_scale(kd_c, glint_vec3_dot(n, l));
        spec = glint_vec3_dot(rv, l);
        if (spec > 0.0 && m->has_ks) contrib = glint_vec3_madd(contrib, m->ks, pow(spec, m->shininess));
        color = glint_vec3_add(color, glint_vec3_mul(light->color, contrib));
    }
    return color;
}

/* ---- recursion -------------------------------------------------------------- */

static vec3 trace(const struct ray_ctx *rc, vec3 o, vec3 d, const struct media *media, int depth,
                  double weight);

static vec3 trace_child(const struct ray_ctx *rc, vec3 o, vec3 d, const struct media *media,
                        int depth, double weight, int refracted)
{
    vec3 c;
    if (rc->s->threshold > 0.0 && weight < rc->s->threshold) {
        rc->st->saved++;
        return glint_vec3_make(0.0, 0.0, 0.0);
    }
    if (refracted)
        rc->st->refracted++;
    else
        rc->st->reflected++;
    c = trace(rc, o, d, media, depth, weight);
    if (!glint_vec3_isfinite(c)) {
        rc->st->nonfinite++;
        c = glint_vec3_make(0.0, 0.0, 0.0);
    }
    return c;
}

/* What a hit on a reflective or refractive material adds: the interface's indices
 * from the medium stack, Snell, Fresnel, total internal reflection, then the two
 * secondary rays weighted by cR' and cT'. */
struct surface_hit {
    const struct peer_object *ob;
    const struct peer_material *m;
    int object, surface;
    vec3 p, n;
    double cos_i;
    int entering;
};

static vec3 secondary(const struct ray_ctx *rc, const struct surface_hit *h, vec3 d,
                      const struct media *media, int depth, double weight, vec3 color)
{
    double c_r = h->m->reflect, c_t = h->m->refract;
    struct media next;
    vec3 t_dir = d;
    int tir = 0, matched = 0;
    if (c_t > 0.0) {
        double n_i = media_ior(rc->s, media), n_t, fr;
        media_cross(rc->s, media, h->object, h->surface, h->entering, &next);
        n_t = media_ior(rc->s, &next);
        matched = n_i == n_t;
        tir = !peer_refract(d, h->n, n_i, n_t, &t_dir);
        fr = peer_fresnel_r(h->m->fresnel, n_i, n_t, h->cos_i);
        c_r += fr * c_t;
        c_t -= fr * c_t;
    }
    if (tir) { /* the refracted share goes to the mirror direction */
        rc->st->tir++;
        c_r += c_t;
        c_t = 0.0;
    }
    if (c_r > 0.0) {
        vec3 r_o = offset_origin(rc->s, h->p, h->n, h->ob->magnitude);
        vec3 lr = trace_child(rc, r_o, peer_reflect(d, h->n), media, depth + 1, weight * c_r, 0);
        color = glint_vec3_madd(color, lr, c_r);
    }
    if (c_t > 0.0) { /* an index-matched crossing continues on the same line */
        vec3 t_o = offset_origin(rc->s, h->p, matched ? d : glint_vec3_neg(h->n), h->ob->magnitude);
        vec3 lt = trace_child(rc, t_o, t_dir, &next, depth + 1, weight * c_t, 1);
        color = glint_vec3_madd(color, lt, c_t);
    }
    return color;
}

static vec3 trace(const struct ray_ctx *rc, vec3 o, vec3 d, const struct media *media, int depth,
                  double weight)
{
    const struct peer_scene *s = rc->s;
    const struct peer_material *sigma = media_absorber(s, media);
    struct peer_hit ph;
    struct surface_hit h;
    vec3 n_region, color;
    double d_n, c_local;

    /* escaping rays see the background (through an absorber: an infinite path) */
    if (!rc->g->nearest(rc->g, o, d, 0.0, INFINITY, &ph))
        return sigma ? glint_vec3_mul(s->background, peer_beer(sigma->absorption, INFINITY))
                     : s->background;
    h.object = ph.object;
    h.surface = ph.surface;
    h.ob = &s->objects[ph.object];
    h.m = &s->materials[h.ob->material];
    surface_at(h.ob, ph.surface, o, d, ph.t, &h.p, &n_region);

    /* the shading normal faces the ray; a tangent ray (d.n == 0) lies outside the
     * sphere it touches, so it counts as entering an outer surface */
    d_n = glint_vec3_dot(d, n_region);
    h.entering = d_n < 0.0 || (d_n == 0.0 && ph.surface == 0);
    h.n = h.entering ? n_region : glint_vec3_neg(n_region);
    h.cos_i = -glint_vec3_dot(d, h.n);
    h.cos_i = h.cos_i <= 0.0 ? 0.0 : (h.cos_i > 1.0 ? 1.0 : h.cos_i);

    c_local = 1.0 - h.m->reflect - h.m->refract;
    color = c_local > 0.0
                ? glint_vec3_scale(local_shading(rc, h.m, h.p, h.n, d, h.ob->magnitude), c_local)
                : glint_vec3_make(0.0, 0.0, 0.0);
    if ((h.m->reflect > 0.0 || h.m->refract > 0.0) && depth < s->max_depth)
        color = secondary(rc, &h, d, media, depth, weight, color);
    if (sigma) color = glint_vec3_mul(color, peer_beer(sigma->absorption, ph.t));
    return color;
}

vec3 peer_trace_pixel(const struct peer_geometry *g, int i, int j, struct peer_stats *st)
{
    const struct peer_scene *s = g->model;
    struct ray_ctx rc;
    struct media m;
    double x0 = ((double)i + 0.5) / (double)s->width - 0.5;
    double y0 = 0.5 - ((double)j + 0.5) / (double)s->height;
    vec3 d = glint_vec3_madd(glint_vec3_madd(s->dir, s->right, x0), s->up, y0), c;
    rc.g = g;
    rc.s = s;
    rc.st = st;
    m.count = s->media_count;
    memcpy(m.object, s->media_object, sizeof m.object);
    memcpy(m.material, s->media_material, sizeof m.material);
    st->primary++;
    c = trace(&rc, s->eye, glint_vec3_normalize(d), &m, 0, 1.0);
    if (!glint_vec3_isfinite(c)) {
        st->nonfinite++;
        c = glint_vec3_make(0.0, 0.0, 0.0);
    }
    return c;
}
