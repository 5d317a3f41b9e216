/* A tiny program using glint's public API only (include/glint/), built by
 * tests/install against an installed tree. Prints, one per line:
 *   fresnel R T           exact Fresnel, air to glass 1.5 at 30 degrees (%.17g)
 *   refract_n x y z tir   glint_refract_n of a ray at 60 degrees out of glass 1.5
 * The test compares them with what the glint command prints for the same inputs. */
#include <math.h>
#include <stdio.h>

#include <glint/optics.h>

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
    return 0;
}
