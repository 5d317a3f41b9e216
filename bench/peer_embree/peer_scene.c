/* peer_embree: glint's scene file -> the peer's flat model. This is the only file
 * of the peer that names glint's scene structs, so a change of glint's scene API
 * is adapted here alone. */
#include <math.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

#include "peer.h"
#include "render/camera.h"
#include "scene/scene.h"

static enum peer_fresnel fresnel_of(enum glint_fresnel_mode m)
{
    switch (m) {
    case GLINT_FRESNEL_CONSTANT: return PEER_FR_CONSTANT;
    case GLINT_FRESNEL_SCHLICK: return PEER_FR_SCHLICK;
    case GLINT_FRESNEL_SCHLICK2: return PEER_FR_SCHLICK2;
    case GLINT_FRESNEL_EXACT: return PEER_FR_EXACT;
    case GLINT_FRESNEL_NONE: break;
    }
    return PEER_FR_NONE;
}

static void copy_material(const struct glint_material *m, struct peer_material *p)
{
    p->ka = m->ka;
    p->kd = m->kd;
    p->ks = m->ks;
    p->shininess = m->shininess;
    p->reflect = m->reflect;
    p->refract = m->refract;
    p->ior = m->ior;
    p->absorption = m->absorption;
    p->absorbs = m->absorption.x > 0.0 || m->absorption.y > 0.0 || m->absorption.z > 0.0;
    p->has_ks = m->ks.x > 0.0 || m->ks.y > 0.0 || m->ks.z > 0.0;
    p->fresnel = fresnel_of(m->fresnel);
    p->has_checker = m->has_checker;
    p->checker_a = m->checker.a;
    p->checker_b = m->checker.b;
    p->checker_size = m->checker.size;
}

static void copy_object(const struct glint_object *o, struct peer_object *p)
{
    const struct glint_shape *sh = &o->shape;
    memset(p, 0, sizeof *p);
    p->material = o->material;
    p->fill = -1;
    switch (sh->kind) {
    case GLINT_SHAPE_PLANE:
        p->kind = PEER_PLANE;
        p->normal = sh->plane.normal;
        p->offset = sh->plane.offset;
        p->magnitude = fabs(sh->plane.offset);
        return;
    case GLINT_SHAPE_HOLLOW_SPHERE:
        p->kind = PEER_SHELL;
        p->center = sh->shell.center;
        p->radius = sh->shell.radius;
        p->radius_in = sh->shell.radius - sh->shell.thickness;
        p->fill = o->fill_material;
        break;
    case GLINT_SHAPE_SPHERE:
        p->kind = PEER_SPHERE;
        p->center = sh->sphere.center;
        p->radius = sh->sphere.radius;
        break;
    }
    p->magnitude = glint_vec3_max_abs(p->center) + p->radius;
}

/* The material whose region holds point q for object o, -1 if none. */
static int region_at(const struct peer_object *o, vec3 q)
{
    double dist;
    if (o->kind == PEER_PLANE) return glint_vec3_dot(o->normal, q) < o->offset ? o->material : -1;
    dist = glint_vec3_length(glint_vec3_sub(q, o->center));
    if (!(dist < o->radius)) return -1;
    return o->kind == PEER_SHELL && !(dist > o->radius_in) ? o->fill : o->material;
}

static double extent(const struct peer_object *o)
{
    return o->kind == PEER_PLANE ? HUGE_VAL : o->radius;
}

/* The camera's media, outermost first: planes, then spheres by decreasing radius
 * (ties keep file order); every region containing the eye is pushed. Only the
 * objects around the eye are sorted (a stable sort keeps their relative order),
 * so a scene of 10^6 spheres costs one pass. */
static void camera_media(struct peer_scene *s)
{
    int order[PEER_MEDIA_MAX], mats[PEER_MEDIA_MAX];
    int k, a, b, n = 0;
    for (k = 0; k < s->object_count && n < PEER_MEDIA_MAX; k++) {
        int mat = region_at(&s->objects[k], s->eye);
        if (mat < 0) continue;
        for (b = n - 1; b >= 0 && extent(&s->objects[order[b]]) < extent(&s->objects[k]); b--) {
            order[b + 1] = order[b];
            mats[b + 1] = mats[b];
        }
        order[b + 1] = k;
        mats[b + 1] = mat;
        n++;
    }
    for (a = 0; a < n; a++) {
        s->media_object[a] = order[a];
        s->media_material[a] = mats[a];
    }
    s->media_count = n;
}

/* The camera is glint's own mapping of the scene's camera to a view basis
 * (render/camera.h: what fov_deg and up mean), so the peer's primary rays are
 * glint's to the bit. */
static int camera_basis(const struct glint_camera *c, struct peer_scene *s)
{
    struct glint_camera_basis b;
    struct glint_error err;
    if (glint_camera_setup(c, s->width, s->height, &b, &err) != GLINT_OK) {
        fprintf(stderr, "peer_embree: %s\n", err.message);
        return 3;
    }
    s->eye = b.origin;
    s->dir = b.dir;
    s->right = b.right;
    s->up = b.up;
    return 0;
}

static int copy_scene(const struct glint_scene *g, struct peer_scene *s)
{
    int k;
    s->material_count = g->material_count;
    s->object_count = g->object_count;
    s->light_count = g->light_count;
    s->materials = calloc((size_t)g->material_count + 1, sizeof *s->materials);
    s->objects = calloc((size_t)g->object_count + 1, sizeof *s->objects);
    s->lights = calloc((size_t)g->light_count + 1, sizeof *s->lights);
    if (!s->materials || !s->objects || !s->lights) return 5;
    for (k = 0; k < g->material_count; k++) copy_material(&g->materials[k], &s->materials[k]);
    for (k = 0; k < g->object_count; k++) copy_object(&g->objects[k], &s->objects[k]);
    for (k = 0; k < g->light_count; k++) {
        s->lights[k].position = g->lights[k].position;
        s->lights[k].color = g->lights[k].color;
    }
    s->background = g->background;
    s->ambient_ior = g->ambient_ior;
    s->threshold = g->settings.threshold;
    s->offset_fixed = g->settings.offset == GLINT_OFFSET_FIXED;
    s->offset_eps = g->settings.offset_eps;
    s->filtered_shadows = g->settings.shadows == GLINT_SHADOW_FILTERED;
    return 0;
}

int peer_scene_load(const char *path, int width, int height, int depth, struct peer_scene *s)
{
    struct glint_scene *g = NULL;
    struct glint_error err;
    glint_status st = glint_scene_load(path, &g, &err);
    int rc;
    if (st != GLINT_OK) {
        fprintf(stderr, "peer_embree: %s\n", err.message);
        return st == GLINT_EIO ? 4 : 3;
    }
    if (g->settings.spp != 1) {
        fprintf(stderr, "peer_embree: %s: the peer traces one sample per pixel (pixel centres); "
                        "the scene asks for %d.\n", path, g->settings.spp);
        glint_scene_destroy(g);
        return 2;
    }
    s->width = width > 0 ? width : g->settings.width;
    s->height = height > 0 ? height : g->settings.height;
    s->max_depth = depth >= 0 ? depth : g->settings.max_depth;
    rc = copy_scene(g, s);
    if (rc == 0) rc = camera_basis(&g->camera, s);
    glint_scene_destroy(g);
    if (rc != 0) {
        fprintf(stderr, "peer_embree: %s: the scene could not be converted.\n", path);
        return rc;
    }
    camera_media(s);
    return 0;
}

void peer_scene_free(struct peer_scene *s)
{
    free(s->materials);
    free(s->objects);
    free(s->lights);
    s->materials = NULL;
    s->objects = NULL;
    s->lights = NULL;
}
