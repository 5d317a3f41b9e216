/* glint geometry: filling the cone blocks of the hierarchy (see
 * cone_block.h). */
#include "geom/cone_block.h"

#include <stddef.h>

void glint_cone_block_clear(struct glint_cone_block *blk)
{
    int a, lane;
    for (lane = 0; lane < GLINT_SET_LANES; lane++) {
        for (a = 0; a < 3; a++) blk->base[a][lane] = blk->axis[a][lane] = 0.0;
        blk->k[lane] = blk->k2[lane] = blk->r0[lane] = 0.0;
        blk->cone[lane] = NULL;
        blk->object[lane] = -1;
    }
}

/* The axis, height and slope as glint_cone_roots computes them, so the lanes
 * see the very bits the scalar test derives on each call. */
void glint_cone_block_put(struct glint_cone_block *blk, int lane, const struct glint_cone *c,
                          int object)
{
    glint_vec3 w = glint_vec3_sub(c->apex, c->base);
    double h = glint_vec3_length(w), k;
    glint_vec3 a;
    if (!(h > 0.0)) return; /* the scalar test finds no root: the lane stays unused */
    a = glint_vec3_scale(w, 1.0 / h);
    k = (c->r1 - c->r0) / h;
    blk->base[0][lane] = c->base.x;
    blk->base[1][lane] = c->base.y;
    blk->base[2][lane] = c->base.z;
    blk->axis[0][lane] = a.x;
    blk->axis[1][lane] = a.y;
    blk->axis[2][lane] = a.z;
    blk->k[lane] = k;
    blk->k2[lane] = k * k;
    blk->r0[lane] = c->r0;
    blk->cone[lane] = c;
    blk->object[lane] = object;
}
