/* glint camera: pinhole, pixel-exact with POV-Ray 3.7's perspective camera so the
 * two renderers sample the same rays (POVRAY_FACTS section 1). */
#ifndef GLINT_CAMERA_H
#define GLINT_CAMERA_H

#include "scene/scene.h"
#include "util/vec3.h"

struct glint_camera_basis {
    glint_vec3 origin;
    glint_vec3 dir;   /* unit view direction D */
    glint_vec3 right; /* R scaled by s = 2 tan(fov/2): x0 in [-0.5, 0.5] spans the width */
    glint_vec3 up;    /* U scaled by s * H / W (square pixels) */
    int width, height;
    double hither; /* the near plane's distance along dir (0: none) */
};

/* Builds the basis: D = normalize(look_at - position), R = normalize(up x D),
 * U = D x R (left-handed: +x right, +y up, +z into the screen). GLINT_EINVALID if
 * position == look_at or up is (nearly) parallel to the view direction: the frame
 * is geom/frame.h's, with its one tolerance, as the loader and the exporter use. */
glint_status glint_camera_setup(const struct glint_camera *cam, int width, int height,
                                struct glint_camera_basis *basis, struct glint_error *err);

/* Inline (as the two below are): called once a primary ray from three tracers,
 * out of line they cost the course render 1.3 % more instructions. */

/* Unit direction through image position (i + sx, j + sy), i left to right, j top to
 * bottom, (sx, sy) in [0,1): x0 = (i + sx)/W - 0.5, y0 = 0.5 - (j + sy)/H,
 * dir = normalize(D + x0 R + y0 U). */
static inline glint_vec3 glint_camera_ray(const struct glint_camera_basis *basis, int i, int j,
                                          double sx, double sy)
{
    double x0 = ((double)i + sx) / (double)basis->width - 0.5;
    double y0 = 0.5 - ((double)j + sy) / (double)basis->height;
    glint_vec3 v = glint_vec3_madd(basis->dir, basis->right, x0);
    v = glint_vec3_madd(v, basis->up, y0);
    return glint_vec3_normalize(v);
}

/* Where the primary ray along unit direction d starts: the eye, or with a near
 * plane at distance h along the view direction D the ray's point on it,
 * eye + d h / (d.D), so every hit before the plane is ignored (NFF's hither;
 * d.D >= cos(fov/2) > 0 for every ray of the image). */
static inline glint_vec3 glint_camera_origin(const struct glint_camera_basis *basis, glint_vec3 d)
{
    if (!(basis->hither > 0.0)) return basis->origin;
    return glint_vec3_madd(basis->origin, d, basis->hither / glint_vec3_dot(d, basis->dir));
}

#endif
