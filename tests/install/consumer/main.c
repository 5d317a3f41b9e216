/* A tiny program using glint's public API only (include/glint/), built by
 * tests/install against an installed tree. Prints, one per line:
 *   fresnel R T           exact Fresnel, air to glass 1.5 at 30 degrees (%.17g)
 *   refract_n x y z tir   glint_refract_n of a ray at 60 degrees out of glass 1.5
 *   render W H corner centre   a 4 x 3 render of a scene loaded from a string: the
 *                         corner pixel's RGB (the background) and the centre's
 * The test compares them with what the glint command prints for the same inputs. */
#include <math.h>
#include <stdio.h>
#include <string.h>

#include <glint/glint.h>

static const char scene_text[] =
    "image: {width: 4, height: 3}\n"
    "camera: {position: [0, 0, -5], look_at: [0, 0, 0], up: [0, 1, 0], fov_deg: 30}\n"
    "background: [0.25, 0.5, 0.75]\n"
    "lights: [{position: [-5, 5, -5], color: [1, 1, 1]}]\n"
    "materials: {red: {kd: [0.8, 0.1, 0.1], ka: [0.1, 0.1, 0.1]}}\n"
    "objects: [{sphere: {center: [0, 0, 0], radius: 1}, material: red}]\n";

static int render_tiny(void)
{
    struct glint_error err;
    struct glint_scene *scene = NULL;
    struct glint_image img = {0};
    const float *c, *m;
    if (glint_scene_load_string(scene_text, strlen(scene_text), "tiny.yaml", &scene, &err) !=
            GLINT_OK ||
        glint_render_scene(scene, 1, &img, &err) != GLINT_OK) {
        fprintf(stderr, "consumer: %s\n", err.message);
        glint_scene_destroy(scene);
        return 1;
    }
    c = &img.rgb[0];
    m = &img.rgb[((size_t)(img.height / 2) * (size_t)img.width + (size_t)(img.width / 2)) * 3u];
    printf("render %d %d %.9g %.9g %.9g %.9g %.9g %.9g\n", img.width, img.height, (double)c[0],
           (double)c[1], (double)c[2], (double)m[0], (double)m[1], (double)m[2]);
    glint_image_destroy(&img);
    glint_scene_destroy(scene);
    return 0;
}

int main(void)
{
    struct glint_fresnel f;
    glint_vec3 d = glint_vec3_make(sin(GLINT_PI / 3.0), -cos(GLINT_PI / 3.0), 0.0), t;
    double cos_t;
    int tir;

    glint_fresnel_exact(1.0, 1.5, cos(GLINT_PI / 6.0), &f);
    printf("fresnel %.17g %.17g\n", f.r, f.t);
    tir = !glint_refract_n(d, glint_vec3_make(0.0, 1.0, 0.0), 1.5, 1.0, &t, &cos_t);
    printf("refract_n %.17g %.17g %.17g %d\n", t.x, t.y, t.z, tir);
    return render_tiny();
}
