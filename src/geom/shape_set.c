/* glint geometry: the shape set of the hot loop (see shape_set.h). */
#include "geom/shape_set.h"

#include <math.h>
#include <stdlib.h>
#include <string.h>

static const struct glint_shape *shape_at(const struct glint_shape *shapes, size_t stride, int k)
{
    return (const struct glint_shape *)(const void *)((const char *)shapes + (size_t)k * stride);
}

/* The rejection threshold glint_sphere_roots compares |f_perp|^2 and |f|^2 with. */
static double reject_of(double radius)
{
    double rr = radius * radius;
    return rr >= GLINT_SPHERE_REJECT_MIN_R2 ? rr * GLINT_SPHERE_REJECT_SCALE : (double)INFINITY;
}

bool glint_shape_is_ball(const struct glint_shape *s)
{
    return s->kind == GLINT_SHAPE_SPHERE || s->kind == GLINT_SHAPE_HOLLOW_SPHERE;
}

void glint_ball_block_put(struct glint_ball_block *blk, int lane, const struct glint_shape *s,
                          int slot)
{
    glint_vec3 c = s->kind == GLINT_SHAPE_SPHERE ? s->sphere.center : s->shell.center;
    double r = s->kind == GLINT_SHAPE_SPHERE ? s->sphere.radius : s->shell.radius;
    blk->cx[lane] = c.x;
    blk->cy[lane] = c.y;
    blk->cz[lane] = c.z;
    blk->reject[lane] = reject_of(r);
    blk->slot[lane] = slot;
}

glint_status glint_shape_set_reserve(struct glint_shape_set *set, const int n[GLINT_SHAPE_KIND_COUNT],
                                     int blocks, struct glint_error *err)
{
    int k, lane;
    memset(set, 0, sizeof *set);
    /* calloc of 0 elements may return NULL: allocate at least one of each */
    set->spheres = calloc((size_t)n[GLINT_SHAPE_SPHERE] + 1u, sizeof *set->spheres);
    set->shells = calloc((size_t)n[GLINT_SHAPE_HOLLOW_SPHERE] + 1u, sizeof *set->shells);
    set->planes = calloc((size_t)n[GLINT_SHAPE_PLANE] + 1u, sizeof *set->planes);
    set->others = calloc((size_t)n[GLINT_SHAPE_BOX] + (size_t)n[GLINT_SHAPE_CYLINDER] +
                             (size_t)n[GLINT_SHAPE_CSG] + (size_t)n[GLINT_SHAPE_TRIANGLE] +
                             (size_t)n[GLINT_SHAPE_CONE] + 1u,
                         sizeof *set->others);
    set->blocks = aligned_alloc(_Alignof(struct glint_ball_block),
                                ((size_t)blocks + 1u) * sizeof *set->blocks);
    if (!set->spheres || !set->shells || !set->planes || !set->others || !set->blocks) {
        glint_shape_set_destroy(set);
        return glint_error_set(err, GLINT_ENOMEM, "Not enough memory for the shapes of %d blocks.",
                               blocks);
    }
    set->block_count = blocks;
    /* unused lanes: a threshold every distance exceeds, and no shape */
    for (k = 0; k < blocks; k++) {
        for (lane = 0; lane < GLINT_SET_LANES; lane++) {
            set->blocks[k].cx[lane] = set->blocks[k].cy[lane] = set->blocks[k].cz[lane] = 0.0;
            set->blocks[k].reject[lane] = -1.0;
            set->blocks[k].slot[lane] = GLINT_SLOT_NONE;
        }
    }
    return GLINT_OK;
}

int glint_shape_set_add(struct glint_shape_set *set, const struct glint_shape *s, int object)
{
    switch (s->kind) {
    case GLINT_SHAPE_SPHERE:
        set->spheres[set->sphere_count].s = s->sphere;
        set->spheres[set->sphere_count].object = object;
        return set->sphere_count++;
    case GLINT_SHAPE_HOLLOW_SPHERE:
        set->shells[set->shell_count].s = s->shell;
        set->shells[set->shell_count].object = object;
        return -1 - set->shell_count++;
    case GLINT_SHAPE_PLANE:
        set->planes[set->plane_count].s = s->plane;
        set->planes[set->plane_count].object = object;
        return set->plane_count++;
    case GLINT_SHAPE_BOX:
    case GLINT_SHAPE_CYLINDER:
    case GLINT_SHAPE_CSG:
    case GLINT_SHAPE_TRIANGLE:
    case GLINT_SHAPE_CONE:
        set->others[set->other_count].s = *s;
        set->others[set->other_count].object = object;
        return set->other_count++;
    }
    return GLINT_SLOT_NONE;
}

glint_status glint_shape_set_build(struct glint_shape_set *set, const struct glint_shape *shapes,
                                   size_t stride, int count, struct glint_error *err)
{
    int k, balls = 0, n[GLINT_SHAPE_KIND_COUNT] = {0};
    glint_status st;
    for (k = 0; k < count; k++) {
        enum glint_shape_kind kind = shape_at(shapes, stride, k)->kind;
        if ((int)kind >= 0 && (int)kind < GLINT_SHAPE_KIND_COUNT) n[kind]++;
    }
    st = glint_shape_set_reserve(set, n, (n[GLINT_SHAPE_SPHERE] + n[GLINT_SHAPE_HOLLOW_SPHERE] +
                                          GLINT_SET_LANES - 1) / GLINT_SET_LANES, err);
    if (st != GLINT_OK) return st;
    for (k = 0; k < count; k++) {
        const struct glint_shape *s = shape_at(shapes, stride, k);
        int slot = glint_shape_set_add(set, s, k);
        if (!glint_shape_is_ball(s)) continue;
        glint_ball_block_put(&set->blocks[balls / GLINT_SET_LANES], balls % GLINT_SET_LANES, s,
                             slot);
        balls++;
    }
    return GLINT_OK;
}

void glint_shape_set_destroy(struct glint_shape_set *set)
{
    free(set->spheres);
    free(set->shells);
    free(set->planes);
    free(set->others);
    free(set->blocks);
    memset(set, 0, sizeof *set);
}

static bool in_range(double t, double t_min, double t_max)
{
    return t > t_min && t < t_max;
}

bool glint_shape_set_block_occluded(const struct glint_shape_set *set,
                                    const struct glint_ball_block *blk, glint_vec3 o,
                                    glint_vec3 d, double t_min, double t_max)
{
    struct glint_hit h;
    glint_hit_clear(&h);
    return glint_shape_set_block_visit(set, blk, o, d, t_min, t_max, true, &h);
}

bool glint_shape_set_planes_occluded(const struct glint_shape_set *set, glint_vec3 o,
                                     glint_vec3 d, double t_min, double t_max)
{
    int k;
    for (k = 0; k < set->plane_count; k++) {
        const struct glint_plane *s = &set->planes[k].s;
        double t;
        if (glint_plane_intersect(s->normal, s->offset, o, d, &t) && in_range(t, t_min, t_max))
            return true;
    }
    return false;
}

bool glint_shape_set_others_occluded(const struct glint_shape_set *set, glint_vec3 o,
                                     glint_vec3 d, double t_min, double t_max)
{
    int k;
    for (k = 0; k < set->other_count; k++) {
        struct glint_hit h;
        glint_hit_clear(&h);
        glint_shape_nearest(&set->others[k].s, set->others[k].object, o, d, t_min, t_max, &h);
        if (h.object >= 0) return true;
    }
    return false;
}

bool glint_shape_set_occluded(const struct glint_shape_set *set, glint_vec3 o, glint_vec3 d,
                              double t_min, double t_max)
{
    int k;
    for (k = 0; k < set->block_count; k++)
        if (glint_shape_set_block_occluded(set, &set->blocks[k], o, d, t_min, t_max)) return true;
    return glint_shape_set_planes_occluded(set, o, d, t_min, t_max) ||
           glint_shape_set_others_occluded(set, o, d, t_min, t_max);
}
