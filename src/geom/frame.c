/* glint geometry: the camera frame (see frame.h). */
#include "geom/frame.h"

#include <float.h>
#include <math.h>

/* v / m, normalised: m = max |component| keeps the length finite and nonzero. */
static glint_vec3 unit_scaled(glint_vec3 v, double m)
{
    return glint_vec3_normalize(glint_vec3_make(v.x / m, v.y / m, v.z / m));
}

bool glint_frame_look_at(glint_vec3 position, glint_vec3 look_at, glint_vec3 up,
                         struct glint_frame *out)
{
    glint_vec3 view = glint_vec3_sub(look_at, position);
    double m_view = glint_vec3_max_abs(view), m_up = glint_vec3_max_abs(up), len_r;
    glint_vec3 f, r;

    /* refuse: no direction, or up (anti)parallel to it */
    if (!(m_view > 0.0) || !glint_vec3_isfinite(view)) return false;
    if (!(m_up > 0.0) || !glint_vec3_isfinite(up)) return false;
    if (!(glint_vec3_length(glint_vec3_cross(unit_scaled(view, m_view), unit_scaled(up, m_up))) >=
          GLINT_FRAME_SIN_MIN))
        return false;

    /* the basis, in the arithmetic of v0.1's camera (the primary rays depend on
     * every bit of it) */
    if (!(glint_vec3_length2(view) >= DBL_MIN) || !isfinite(glint_vec3_length2(view)))
        return false;
    f = glint_vec3_normalize(view);
    r = glint_vec3_cross(up, f);
    if (!(glint_vec3_length2(r) >= DBL_MIN) || !isfinite(glint_vec3_length2(r))) return false;
    len_r = glint_vec3_length(r);
    r = glint_vec3_scale(r, 1.0 / len_r);
    out->forward = f;
    out->right = r;
    out->up = glint_vec3_cross(f, r);
    return true;
}
