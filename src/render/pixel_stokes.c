/* glint render: a Stokes pixel's channels and its analyzed beauty (pixel_stokes.h). */
#include "render/pixel_stokes.h"

#include <float.h>
#include <math.h>
#include <stdio.h>

#include "optics/polarization.h"

glint_status glint_pixel_stokes_channels(struct glint_image *img,
                                         float *ch[GLINT_STOKES_CHANNELS],
                                         struct glint_error *err)
{
    static const char colour[3] = {'R', 'G', 'B'};
    char name[16];
    int k, c;
    for (k = 0; k < 4; k++) {
        for (c = 0; c < 3; c++) {
            glint_status st;
            snprintf(name, sizeof name, "stokes.S%d.%c", k, colour[c]);
            st = glint_image_add_channel(img, name, &ch[3 * k + c], err);
            if (st != GLINT_OK) return st;
        }
    }
    return GLINT_OK;
}

static double component(glint_vec3 a, int c)
{
    return c == 0 ? a.x : c == 1 ? a.y : a.z;
}

/* Channel c (0, 1, 2) of v as one Stokes vector. */
static glint_stokes channel(const struct glint_stokes_rgb *v, int c)
{
    glint_stokes r = {component(v->s0, c), component(v->s1, c), component(v->s2, c),
                      component(v->s3, c)};
    return r;
}

/* A float the image writers accept: NaN as 0, beyond FLT_MAX saturated (the
 * beauty's rule, render.c store_pixel; counted there for S0). */
static float finite_float(double x)
{
    if (x != x) return 0.0f;
    return (float)fmax(-(double)FLT_MAX, fmin(x, (double)FLT_MAX));
}

glint_vec3 glint_pixel_stokes_store(float *const ch[GLINT_STOKES_CHANNELS], size_t idx,
                                    const struct glint_stokes_rgb *v,
                                    const struct glint_polarizer *pol)
{
    double beauty[3];
    int c;
    for (c = 0; c < 3; c++) {
        glint_stokes s = channel(v, c);
        ch[c][idx] = finite_float(s.s0);
        ch[3 + c][idx] = finite_float(s.s1);
        ch[6 + c][idx] = finite_float(s.s2);
        ch[9 + c][idx] = finite_float(s.s3);
        if (pol->present)
            s = glint_polarizer_apply(s, pol->angle_deg * (GLINT_PI / 180.0));
        beauty[c] = s.s0;
    }
    return glint_vec3_make(beauty[0], beauty[1], beauty[2]);
}
