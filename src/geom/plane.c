#include "geom/plane.h"

#include <math.h>

bool glint_plane_intersect(glint_vec3 n, double offset, glint_vec3 o, glint_vec3 d,
                           double *t)
{
    double dn = glint_vec3_dot(n, d);
    if (fabs(dn) < GLINT_PLANE_PARALLEL_EPS) return false;
    *t = (offset - glint_vec3_dot(n, o)) / dn;
    return true;
}
