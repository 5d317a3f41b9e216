/* glint geometry: filling the triangle blocks of the hierarchy (see
 * tri_block.h). */
#include "geom/tri_block.h"

void glint_tri_block_clear(struct glint_tri_block *blk)
{
    int v, a, lane;
    for (v = 0; v < 3; v++)
        for (a = 0; a < 3; a++)
            for (lane = 0; lane < GLINT_SET_LANES; lane++) blk->p[v][a][lane] = 0.0;
    for (lane = 0; lane < GLINT_SET_LANES; lane++) blk->object[lane] = -1;
}

void glint_tri_block_put(struct glint_tri_block *blk, int lane, const struct glint_triangle *t,
                         int object)
{
    int v;
    for (v = 0; v < 3; v++) {
        glint_vec3 p = t->mesh->points[t->v[v]];
        blk->p[v][0][lane] = p.x;
        blk->p[v][1][lane] = p.y;
        blk->p[v][2][lane] = p.z;
    }
    blk->object[lane] = object;
}
