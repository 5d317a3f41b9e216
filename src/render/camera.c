#include "render/camera.h"

#include <math.h>

/* A view direction and up vector closer to parallel than this (|sin| of the angle
 * between them) give a camera basis with no usable right vector. */
#define GLINT_CAMERA_PARALLEL_EPS 1e-9

glint_status glint_camera_setup(const struct glint_camera *cam, int width, int height,
                                struct glint_camera_basis *basis, struct glint_error *err)
{
    glint_vec3 view = glint_vec3_sub(cam->look_at, cam->position);
    glint_vec3 d, r, u;
    double s, len_r;
    if (!(glint_vec3_length(view) > 0.0))
        return glint_error_set(err, GLINT_EINVALID,
                               "The camera position and look_at are the same point.");
    d = glint_vec3_normalize(view);
    r = glint_vec3_cross(cam->up, d);
    len_r = glint_vec3_length(r);
    if (!(len_r > GLINT_CAMERA_PARALLEL_EPS * glint_vec3_length(cam->up)))
        return glint_error_set(err, GLINT_EINVALID,
                               "The camera up vector is parallel to the view direction.");
    r = glint_vec3_scale(r, 1.0 / len_r);
    u = glint_vec3_cross(d, r);
    s = 2.0 * tan(cam->fov_deg * (GLINT_PI / 360.0));
    basis->origin = cam->position;
    basis->dir = d;
    basis->right = glint_vec3_scale(r, s);
    basis->up = glint_vec3_scale(u, s * (double)height / (double)width);
    basis->width = width;
    basis->height = height;
    return GLINT_OK;
}

glint_vec3 glint_camera_ray(const struct glint_camera_basis *basis, int i, int j, double sx,
                            double sy)
{
    double x0 = ((double)i + sx) / (double)basis->width - 0.5;
    double y0 = 0.5 - ((double)j + sy) / (double)basis->height;
    glint_vec3 v = glint_vec3_madd(basis->dir, basis->right, x0);
    v = glint_vec3_madd(v, basis->up, y0);
    return glint_vec3_normalize(v);
}
