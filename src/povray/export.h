/* glint -> POV-Ray 3.7 SDL export.
 * Maps the glint scene model (DESIGN.md "The model") onto POV-Ray's rules
 * (POVRAY_FACTS.md) so that POV-Ray computes the same image wherever an exact
 * mapping exists. Where none exists the exporter writes the nearest equivalent
 * and records a named deviation; the caller decides how to show them (the CLI
 * prints them as warnings, the reference manifest lists them).
 * Nothing here allocates memory that the caller must free, except
 * glint_povray_export_string's *text (caller frees with free()). */
#ifndef GLINT_POVRAY_EXPORT_H
#define GLINT_POVRAY_EXPORT_H

#include <stddef.h>
#include <stdio.h>

#include "scene/scene.h"
#include "util/error.h"

#define GLINT_POVRAY_DEVIATION_MAX 64
#define GLINT_POVRAY_DEVIATION_ID_MAX 32
#define GLINT_POVRAY_DEVIATION_TEXT_MAX 320

enum glint_povray_severity {
    /* The two renderers differ by less than the output precision in every case
     * the exporter can think of (e.g. a phong cut-off below 1e-180). Listed for
     * completeness; does not justify looser reference thresholds. */
    GLINT_POVRAY_NOTE = 0,
    /* POV-Ray computes something else; pixels can differ visibly. */
    GLINT_POVRAY_APPROX
};

struct glint_povray_deviation {
    char id[GLINT_POVRAY_DEVIATION_ID_MAX];     /* short stable name, e.g. "fresnel_schlick" */
    enum glint_povray_severity severity;
    int object;                                 /* object index, or -1 for the whole scene */
    char text[GLINT_POVRAY_DEVIATION_TEXT_MAX]; /* one sentence saying what differs */
};

/* Deviations of one export. Each (id, object) pair is recorded once; when more
 * than GLINT_POVRAY_DEVIATION_MAX arise, the rest are counted in `dropped`. */
struct glint_povray_deviations {
    int count;
    int dropped;
    struct glint_povray_deviation items[GLINT_POVRAY_DEVIATION_MAX];
};

void glint_povray_deviations_clear(struct glint_povray_deviations *dev);

/* Number of recorded deviations of severity GLINT_POVRAY_APPROX. */
int glint_povray_deviations_approx_count(const struct glint_povray_deviations *dev);

/* Writes the scene as POV-Ray 3.7 SDL to out. settings gives the resolution,
 * depth and threshold to map (usually &scene->settings, or a copy with command
 * line overrides). dev may be NULL; if not, it is cleared and filled. Returns
 * GLINT_EINVALID for a scene the exporter cannot express at all (it checks the
 * values it relies on) and GLINT_EIO if writing fails. */
glint_status glint_povray_export(const struct glint_scene *scene,
                                 const struct glint_render_settings *settings, FILE *out,
                                 struct glint_povray_deviations *dev,
                                 struct glint_error *err);

/* Same, into a malloc'd NUL-terminated string (*text, *length); caller frees. */
glint_status glint_povray_export_string(const struct glint_scene *scene,
                                        const struct glint_render_settings *settings,
                                        char **text, size_t *length,
                                        struct glint_povray_deviations *dev,
                                        struct glint_error *err);

/* The POV-Ray pigment/finish numbers the exporter derives from one glint
 * material (exposed so the unit tests can check the formulas directly).
 * With alpha = 1 - filter - transmit (filter is always 0 here), POV-Ray computes
 *   ambient  alpha * P (x) ambient,   diffuse  alpha * diffuse * P * N.L,
 *   highlight phong * (R.L)^phong_size (not scaled by alpha),
 *   reflection reflection_min + F*(reflection_max - reflection_min) (Fresnel)
 *   transmitted  transmit * (1 - reflec if conserve_energy) * T. */
struct glint_povray_material {
    glint_vec3 pigment_scale; /* P = pigment_scale (x) C, C = checker colour or white */
    double transmit;          /* t of rgbt */
    glint_vec3 ambient;       /* finish ambient (a colour) */
    double diffuse;           /* finish diffuse */
    double phong;             /* finish phong */
    double phong_size;        /* finish phong_size */
    double reflection_min;    /* reflection { min, max [fresnel on] } */
    double reflection_max;
    int fresnel;              /* 1: `fresnel on` in the reflection block */
    int conserve_energy;      /* 1: `conserve_energy` in the finish */
};

/* Derives the POV-Ray numbers for material m (see above) on an object that sits
 * in a medium of index outside_ior (for Fresnel `constant`, whose R0 belongs to
 * the interface). Records deviations that depend on the material alone (object
 * index `object`) when dev != NULL. */
void glint_povray_map_material(const struct glint_material *m, double outside_ior,
                               int object, struct glint_povray_material *pm,
                               struct glint_povray_deviations *dev);

/* The camera POV-Ray builds from the exported camera block, as unit basis
 * vectors and lengths (POVRAY_FACTS 1); used by the tests to check that the
 * exported camera reproduces glint's primary rays. */
struct glint_povray_camera {
    glint_vec3 direction, right, up; /* POV's D, R, U after look_at (not unit) */
};
glint_status glint_povray_camera_basis(const struct glint_camera *cam, int width, int height,
                                       struct glint_povray_camera *out,
                                       struct glint_error *err);

#endif
