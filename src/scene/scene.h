/* glint scene model: what a scene file describes, after loading and validation.
 * The loader (scene/load.c) creates a struct glint_scene; glint_scene_destroy
 * frees it and everything it points to. All other modules only read it. */
#ifndef GLINT_SCENE_H
#define GLINT_SCENE_H

#include "geom/offset.h"
#include "geom/shape.h"
#include "scene/limits.h"
#include "util/error.h"
#include "util/vec3.h"
#include "glint/optics.h"
#include "glint/scene.h"

#ifdef __cplusplus
extern "C" {
#endif

#define GLINT_NAME_MAX 64
#define GLINT_PATH_MAX 4096


/* How Fresnel reflectance modulates a refractive material (course notes:
 * R computed per hit, cR += R cT, cT -= R cT). */
enum glint_fresnel_mode {
    GLINT_FRESNEL_NONE = 0, /* constant cR, cT as given */
    GLINT_FRESNEL_CONSTANT, /* R = R0 of the interface at every angle */
    GLINT_FRESNEL_SCHLICK,  /* R0 + (1 - R0)(1 - cos_i)^5 */
    GLINT_FRESNEL_SCHLICK2, /* Schlick with cos_t when n_i > n_t, 1 under TIR */
    GLINT_FRESNEL_EXACT     /* (Rs + Rp) / 2 */
};

/* What a shadow ray does at a transparent object. */
/* The arithmetic of the optics at each interface (cos_t, refraction, Fresnel):
 * the compensated forms of src/optics/ (default), or the textbook formulas in
 * plain double, whose price and error the cost study measures. */
enum glint_arithmetic {
    GLINT_ARITHMETIC_COMPENSATED = 0,
    GLINT_ARITHMETIC_PLAIN
};

/* How the tracer treats polarization (render.polarization). */
enum glint_polarization {
    GLINT_POLARIZATION_AVERAGED = 0, /* unpolarized light, R = (Rs + Rp) / 2 (the
                                        course notes' averaging; bit for bit as before) */
    GLINT_POLARIZATION_STOKES        /* a Stokes vector per colour channel along every
                                        ray, Mueller matrices at every interface */
};

/* What a scene with a dispersive material renders (render.dispersion). */
enum glint_dispersion_mode {
    GLINT_DISPERSION_SPECTRAL = 0, /* wavelength samples from the first dispersive
                                      interface on (render/tracer_spectral.c) */
    GLINT_DISPERSION_RGB           /* every index at the d line: the RGB path */
};

/* Wavelength samples of a spectral render (render.wavelengths): 1 to 256. */
#define GLINT_WAVELENGTHS_MAX 256

enum glint_shadow_mode {
    GLINT_SHADOW_FILTERED = 0, /* POV-Ray's rule: straight ray, light *= cT at every
                                  crossing (entry and exit), Beer inside media */
    GLINT_SHADOW_OPAQUE        /* every object blocks light fully */
};

/* How the local term and the secondary rays add up at a hit (docs/nff.md):
 * the course notes' (1 - cR - cT) local + cR reflected + cT refracted, or
 * the additive reading of MTV and POV-Ray, local + cR reflected + cT
 * refracted, in which the local term keeps its full weight (NFF scenes). */
enum glint_combine_mode {
    GLINT_COMBINE_COURSE = 0,
    GLINT_COMBINE_ADDITIVE
};

struct glint_checker {
    glint_vec3 a, b; /* a on the cell containing [0,size)^3, as POV-Ray */
    double size;     /* cell edge, > 0 */
};

struct glint_material {
    char name[GLINT_NAME_MAX];
    glint_vec3 ka, kd, ks;   /* ambient, diffuse, specular colours */
    double shininess;        /* Phong exponent h */
    double reflect;          /* c_reflect in [0,1] */
    double refract;          /* c_refract in [0,1], reflect + refract <= 1 */
    double ior;              /* eta of the medium inside the object, > 0; for a
                                dispersive model its index at the d line (587.5618
                                nm), which every RGB path uses */
    struct glint_ior_model ior_model; /* the index as a function of wavelength:
                                kind GLINT_IOR_CONSTANT (and unused) for a plain
                                number, else Cauchy or Sellmeier (spectral renders) */
    glint_vec3 absorption;   /* Beer coefficients (c_R, c_G, c_B) per scene unit, >= 0 */
    enum glint_fresnel_mode fresnel;
    enum glint_combine_mode combine;
    int has_checker;         /* if set, the checker colour multiplies ka and kd */
    struct glint_checker checker;
};

/* An object is a shape (geom/shape.h: shape.kind, and shape.sphere.center,
 * .radius; shape.shell.center, .radius, .thickness; shape.plane.normal,
 * .offset; shape.box and shape.cylinder point into the scene's boxes and
 * cylinders) and the materials filling its regions. 64 bytes on x86-64. */
struct glint_object {
    struct glint_shape shape;
    int material;        /* index into glint_scene.materials: the shape's solid */
    int fill_material;   /* hollow sphere: medium filling the cavity, or -1 for
                            the medium surrounding the shell (air) */
    int line, col;       /* position of the object in the scene file (1-based) */
};

struct glint_light {
    glint_vec3 position;
    glint_vec3 color;
};

struct glint_camera {
    glint_vec3 position, look_at, up;
    double fov_deg; /* full HORIZONTAL field of view, as POV-Ray's `angle` */
    double hither;  /* the near plane's distance along the view direction (0: none) */
};

/* camera.polarizer: a linear analyzer in front of the lens (Stokes renders). */
struct glint_polarizer {
    int present;
    double angle_deg; /* its transmission axis, from the image's right towards its
                         bottom (the pixel axes; render/tracer.h) */
};

struct glint_render_settings {
    int width, height;
    int max_depth;      /* secondary generations; a ray at max_depth returns
                           (1 - cR - cT) * local shading only */
    double threshold;   /* adaptive termination: a branch whose accumulated
                           weight is below this is not traced; 0 = off */
    int spp;            /* samples per pixel; 1 = pixel centre */
    enum glint_shadow_mode shadows;
    enum glint_offset_mode offset;
    double offset_eps;  /* fixed bias (GLINT_OFFSET_FIXED) */
    enum glint_arithmetic arithmetic;
    enum glint_polarization polarization;
    enum glint_dispersion_mode dispersion;
    int wavelengths;    /* samples per split ray, stratified over the visible range */
};

struct glint_scene {
    char path[GLINT_PATH_MAX]; /* file it was loaded from */
    struct glint_render_settings settings;
    struct glint_camera camera;
    struct glint_polarizer polarizer; /* read from camera.polarizer */
    glint_vec3 background;
    double ambient_ior;        /* index of the medium outside every object (1) */
    struct glint_material *materials;
    int material_count;
    struct glint_object *objects;
    int object_count;
    /* The parameters (and transforms) of the box and cylinder objects, which
     * point at them (geom/shape.h): the scene owns them, each array allocated
     * once at its final size before any object points into it (the loader
     * counts the entries first), so no pointer is ever left dangling by a
     * realloc; glint_scene_destroy frees them. NULL when there are none. */
    struct glint_box *boxes;
    int box_count;
    struct glint_cylinder *cylinders;
    int cylinder_count;
    /* The CSG records (geom/csg.h), the objects' and their nested nodes', each
     * allocated on its own so that growing this array of pointers moves none
     * of them; glint_scene_destroy frees each and the array. */
    struct glint_csg **csgs;
    int csg_count, csg_cap;
    /* The vertex arrays the triangle objects index (geom/triangle.h), each
     * allocated on its own so that the triangles' pointers to it stay valid
     * while its points grow; glint_scene_destroy frees each, its arrays and
     * this array. */
    struct glint_mesh **meshes;
    int mesh_count;
    /* The open cones' records (geom/cone.h), each allocated on its own as a
     * CSG record; glint_scene_destroy frees each and the array. */
    struct glint_cone **cones;
    int cone_count;
    struct glint_light *lights;
    int light_count;
};

/* Whether m's index depends on the wavelength (a Cauchy or Sellmeier model). */
static inline int glint_material_dispersive(const struct glint_material *m)
{
    return m->ior_model.kind != GLINT_IOR_CONSTANT;
}

/* Fills the documented defaults (used by the loader before it reads a file, and
 * by tests that build scenes in code). Does not allocate. */
void glint_scene_defaults(struct glint_scene *scene);

/* Whether two settings are equal field by field (padding bytes aside, which
 * struct assignment need not copy, so memcmp cannot tell). */
bool glint_render_settings_equal(const struct glint_render_settings *a,
                                 const struct glint_render_settings *b);
void glint_material_defaults(struct glint_material *mat);

/* Loading and freeing (glint_scene_load, glint_scene_load_string,
 * glint_scene_destroy) are public: include/glint/scene.h. */

#ifdef __cplusplus
}
#endif

#endif
