/* Test helper: scenes built in code (no YAML), freed with glint_scene_destroy.
 * Boxes and cylinders take their records from the scene's boxes and cylinders
 * (room for max_objects of each), as the loader's do; tsb_xf gives the
 * transform of one to change. */
#ifndef GLINT_TEST_SCENE_BUILDER_H
#define GLINT_TEST_SCENE_BUILDER_H

#include <stdlib.h>
#include <string.h>

#include "scene/scene.h"

static inline struct glint_scene *tsb_new(int max_materials, int max_objects, int max_lights)
{
    struct glint_scene *s = calloc(1, sizeof *s);
    glint_scene_defaults(s);
    s->materials = calloc((size_t)max_materials, sizeof *s->materials);
    s->objects = calloc((size_t)max_objects, sizeof *s->objects);
    s->boxes = calloc((size_t)max_objects, sizeof *s->boxes);
    s->cylinders = calloc((size_t)max_objects, sizeof *s->cylinders);
    s->lights = calloc((size_t)(max_lights > 0 ? max_lights : 1), sizeof *s->lights);
    return s;
}

static inline int tsb_material(struct glint_scene *s, const char *name)
{
    struct glint_material *m = &s->materials[s->material_count];
    glint_material_defaults(m);
    snprintf(m->name, sizeof m->name, "%s", name);
    return s->material_count++;
}

static inline int tsb_sphere(struct glint_scene *s, glint_vec3 c, double r, int material)
{
    struct glint_object *o = &s->objects[s->object_count];
    memset(o, 0, sizeof *o);
    o->shape.kind = GLINT_SHAPE_SPHERE;
    o->shape.sphere.center = c;
    o->shape.sphere.radius = r;
    o->material = material;
    o->fill_material = -1;
    return s->object_count++;
}

static inline int tsb_hollow(struct glint_scene *s, glint_vec3 c, double r, double thickness,
                             int material, int fill)
{
    int k = tsb_sphere(s, c, r, material);
    struct glint_shell *sh = &s->objects[k].shape.shell;
    s->objects[k].shape.kind = GLINT_SHAPE_HOLLOW_SPHERE;
    sh->center = c;
    sh->radius = r;
    sh->thickness = thickness;
    s->objects[k].fill_material = fill;
    return k;
}

static inline int tsb_plane(struct glint_scene *s, glint_vec3 n, double offset, int material)
{
    struct glint_object *o = &s->objects[s->object_count];
    memset(o, 0, sizeof *o);
    o->shape.kind = GLINT_SHAPE_PLANE;
    o->shape.plane.normal = n;
    o->shape.plane.offset = offset;
    o->material = material;
    o->fill_material = -1;
    return s->object_count++;
}

static inline int tsb_box(struct glint_scene *s, glint_vec3 lo, glint_vec3 hi, int material)
{
    struct glint_object *o = &s->objects[s->object_count];
    struct glint_box *b = &s->boxes[s->box_count++];
    memset(o, 0, sizeof *o);
    b->lo = lo;
    b->hi = hi;
    glint_transform_identity(&b->xf);
    o->shape.kind = GLINT_SHAPE_BOX;
    o->shape.box = b;
    o->material = material;
    o->fill_material = -1;
    return s->object_count++;
}

static inline int tsb_cylinder(struct glint_scene *s, glint_vec3 base, glint_vec3 apex,
                               double r, int material)
{
    struct glint_object *o = &s->objects[s->object_count];
    struct glint_cylinder *c = &s->cylinders[s->cylinder_count++];
    memset(o, 0, sizeof *o);
    c->base = base;
    c->apex = apex;
    c->radius = r;
    glint_transform_identity(&c->xf);
    o->shape.kind = GLINT_SHAPE_CYLINDER;
    o->shape.cylinder = c;
    o->material = material;
    o->fill_material = -1;
    return s->object_count++;
}

/* The transform of box or cylinder object k, to compose steps onto (the
 * object's own pointer is const: shapes only read their records). */
static inline struct glint_transform *tsb_xf(struct glint_scene *s, int k)
{
    const struct glint_shape *sh = &s->objects[k].shape;
    if (sh->kind == GLINT_SHAPE_BOX) return &s->boxes[sh->box - s->boxes].xf;
    return &s->cylinders[sh->cylinder - s->cylinders].xf;
}

static inline void tsb_light(struct glint_scene *s, glint_vec3 p, glint_vec3 c)
{
    s->lights[s->light_count].position = p;
    s->lights[s->light_count].color = c;
    s->light_count++;
}

#endif
