/* glint geometry: the shape set of the hot loop (see shape_set.h). */
#include "geom/shape_set.h"

#include <stdlib.h>
#include <string.h>

static const struct glint_shape *shape_at(const struct glint_shape *shapes, size_t stride, int k)
{
    return (const struct glint_shape *)(const void *)((const char *)shapes + (size_t)k * stride);
}

glint_status glint_shape_set_build(struct glint_shape_set *set, const struct glint_shape *shapes,
                                   size_t stride, int count, struct glint_error *err)
{
    int k, n[GLINT_SHAPE_KIND_COUNT] = {0};
    memset(set, 0, sizeof *set);
    for (k = 0; k < count; k++) {
        enum glint_shape_kind kind = shape_at(shapes, stride, k)->kind;
        if ((int)kind >= 0 && (int)kind < GLINT_SHAPE_KIND_COUNT) n[kind]++;
    }
    /* calloc of 0 elements may return NULL: allocate at least one */
    set->spheres = calloc((size_t)n[GLINT_SHAPE_SPHERE] + 1u, sizeof *set->spheres);
    set->shells = calloc((size_t)n[GLINT_SHAPE_HOLLOW_SPHERE] + 1u, sizeof *set->shells);
    set->planes = calloc((size_t)n[GLINT_SHAPE_PLANE] + 1u, sizeof *set->planes);
    if (!set->spheres || !set->shells || !set->planes) {
        glint_shape_set_destroy(set);
        return glint_error_set(err, GLINT_ENOMEM, "Not enough memory for the shapes of %d objects.",
                               count);
    }
    for (k = 0; k < count; k++) {
        const struct glint_shape *s = shape_at(shapes, stride, k);
        switch (s->kind) {
        case GLINT_SHAPE_SPHERE:
            set->spheres[set->sphere_count].s = s->sphere;
            set->spheres[set->sphere_count++].object = k;
            break;
        case GLINT_SHAPE_HOLLOW_SPHERE:
            set->shells[set->shell_count].s = s->shell;
            set->shells[set->shell_count++].object = k;
            break;
        case GLINT_SHAPE_PLANE:
            set->planes[set->plane_count].s = s->plane;
            set->planes[set->plane_count++].object = k;
            break;
        }
    }
    return GLINT_OK;
}

void glint_shape_set_destroy(struct glint_shape_set *set)
{
    free(set->spheres);
    free(set->shells);
    free(set->planes);
    memset(set, 0, sizeof *set);
}

static bool in_range(double t, double t_min, double t_max)
{
    return t > t_min && t < t_max;
}

bool glint_shape_set_occluded(const struct glint_shape_set *set, glint_vec3 o, glint_vec3 d,
                              double t_min, double t_max)
{
    bool ahead_only = t_min >= 0.0;
    int k;
    for (k = 0; k < set->sphere_count; k++) {
        const struct glint_sphere *s = &set->spheres[k].s;
        double t0, t1;
        if (glint_sphere_roots(s->center, s->radius, o, d, ahead_only, &t0, &t1) &&
            (in_range(t0, t_min, t_max) || in_range(t1, t_min, t_max)))
            return true;
    }
    for (k = 0; k < set->plane_count; k++) {
        const struct glint_plane *s = &set->planes[k].s;
        double t;
        if (glint_plane_intersect(s->normal, s->offset, o, d, &t) && in_range(t, t_min, t_max))
            return true;
    }
    for (k = 0; k < set->shell_count; k++) {
        struct glint_hit h;
        glint_hit_clear(&h);
        glint_shell_nearest(&set->shells[k].s, 0, o, d, t_min, t_max, &h);
        if (h.object >= 0) return true;
    }
    return false;
}
