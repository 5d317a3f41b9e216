/* glint camera: the pinhole camera's primary rays (see camera.h). */
#include "render/camera.h"

#include <math.h>

#include "geom/frame.h"

glint_status glint_camera_setup(const struct glint_camera *cam, int width, int height,
                                struct glint_camera_basis *basis, struct glint_error *err)
{
    struct glint_frame frame;
    double s;
    if (!(glint_vec3_length(glint_vec3_sub(cam->look_at, cam->position)) > 0.0))
        return glint_error_set(err, GLINT_EINVALID,
                               "The camera position and look_at are the same point.");
    if (!glint_frame_look_at(cam->position, cam->look_at, cam->up, &frame))
        return glint_error_set(err, GLINT_EINVALID,
                               "The camera up vector is parallel to the view direction.");
    /* s = 2 tan(fov/2): x0 in [-0.5, 0.5] spans the horizontal field of view */
    s = 2.0 * tan(cam->fov_deg * (GLINT_PI / 360.0));
    basis->origin = cam->position;
    basis->dir = frame.forward;
    basis->right = glint_vec3_scale(frame.right, s);
    basis->up = glint_vec3_scale(frame.up, s * (double)height / (double)width);
    basis->width = width;
    basis->height = height;
    basis->hither = cam->hither;
    return GLINT_OK;
}
