/* glint scene: generators of Eric Haines' Standard Procedural Databases
 * (see spd.h), written from their published definitions. Numbers are
 * written with %.9g: the SPD's own files print %g (6 digits); 9 digits keep
 * the geometry within 1e-9 of the definition and the files small. */
#include "scene/spd.h"

#include <math.h>
#include <stdio.h>
#include <string.h>

#include "util/textbuf.h"

/* The SPD's sky blue background (UNC's) and 512 x 512 view of every scene. */
#define SPD_RESOLUTION 512

#define SPD_PI 3.14159265358979323846

/* The sphereflake's child radius, a third of its parent's (balls.c's
 * size_factor). */
#define BALLS_SIZE_FACTOR (1.0 / 3.0)

static void put_view(struct glint_textbuf *b, const double from[3], const double at[3],
                     const double up[3], double angle)
{
    glint_textbuf_printf(b,
                         "v\nfrom %.9g %.9g %.9g\nat %.9g %.9g %.9g\nup %.9g %.9g %.9g\n"
                         "angle %.9g\nhither 1\nresolution %d %d\n",
                         from[0], from[1], from[2], at[0], at[1], at[2], up[0], up[1], up[2],
                         angle, SPD_RESOLUTION, SPD_RESOLUTION);
    glint_textbuf_printf(b, "b 0.078 0.361 0.753\n");
}

/* ---- vectors and rotations ------------------------------------------------------- */

static void normalize(double v[3])
{
    double l = sqrt(v[0] * v[0] + v[1] * v[1] + v[2] * v[2]);
    v[0] /= l, v[1] /= l, v[2] /= l;
}

/* Rodrigues' rotation of v about the unit axis a by angle (right-handed). */
static void rotate(double out[3], const double v[3], const double a[3], double angle)
{
    double c = cos(angle), s = sin(angle), d = a[0] * v[0] + a[1] * v[1] + a[2] * v[2];
    double x[3] = {a[1] * v[2] - a[2] * v[1], a[2] * v[0] - a[0] * v[2],
                   a[0] * v[1] - a[1] * v[0]};
    int k;
    for (k = 0; k < 3; k++) out[k] = v[k] * c + x[k] * s + a[k] * d * (1.0 - c);
}

/* ---- balls: the sphereflake --------------------------------------------------------- */

/* The nine child directions about +z (balls.c's objset): a trio (1,1,0),
 * (1,0,-1), (0,1,-1) over sqrt 2, tilted about (1,-1,0) by asin(2/sqrt 6) so
 * the first points along (1,1,2)/sqrt 6, and turned about z by 0, 120 and
 * 240 degrees. */
static void balls_objset(double set[9][3])
{
    const double r = 1.0 / sqrt(2.0), z[3] = {0.0, 0.0, 1.0};
    double trio[3][3] = {{r, r, 0.0}, {r, 0.0, -r}, {0.0, r, -r}}, axis[3] = {1.0, -1.0, 0.0};
    int k, j;
    normalize(axis);
    for (k = 0; k < 3; k++) rotate(trio[k], trio[k], axis, asin(2.0 / sqrt(6.0)));
    for (j = 0; j < 3; j++)
        for (k = 0; k < 3; k++) rotate(set[3 * j + k], trio[k], z, j * 2.0 * SPD_PI / 3.0);
}

/* A sphere, and below depth its nine children on it, each about its own
 * direction (the rotation taking +z to dir). */
static void balls_sphere(struct glint_textbuf *b, const double set[9][3], int depth,
                         const double c[3], const double dir[3], double radius)
{
    double axis[3], angle = 0.0, scale = radius * (1.0 + BALLS_SIZE_FACTOR);
    int k, j;
    glint_textbuf_printf(b, "s %.9g %.9g %.9g %.9g\n", c[0], c[1], c[2], radius);
    if (depth == 0) return;
    /* the axis z x dir, the angle acos(z.dir); none (or a half turn) on the axis */
    axis[0] = -dir[1], axis[1] = dir[0], axis[2] = 0.0;
    if (dir[2] >= 1.0) {
        axis[0] = 1.0, axis[1] = 0.0;
    } else if (dir[2] <= -1.0) {
        axis[0] = 0.0, axis[1] = 1.0, angle = SPD_PI;
    } else {
        normalize(axis);
        angle = acos(dir[2]);
    }
    for (k = 0; k < 9; k++) {
        double child[3], child_dir[3];
        rotate(child_dir, set[k], axis, angle);
        for (j = 0; j < 3; j++) child[j] = child_dir[j] * scale + c[j];
        balls_sphere(b, set, depth - 1, child, child_dir, radius * BALLS_SIZE_FACTOR);
    }
}

/* No comment line heads the files: Tachyon's NFF reader (bench/spd.sh) stops
 * at a `#`, as readers older than the format's version 3 do. */
static void gen_balls(struct glint_textbuf *b, int size)
{
    static const double from[3] = {2.1, 1.3, 1.7}, at[3] = {0, 0, 0}, up[3] = {0, 0, 1};
    static const double origin[3] = {0, 0, 0}, zdir[3] = {0, 0, 1};
    double set[9][3];
    put_view(b, from, at, up, 45.0);
    glint_textbuf_printf(b, "l 4 3 2\nl 1 -4 4\nl -3 1 5\n");
    /* the floor: beige, a square of side 24 half a unit below the centre */
    glint_textbuf_printf(b, "f 1 0.75 0.33 0.8 0 0 0 0\n"
                            "p 4\n12 12 -0.5\n-12 12 -0.5\n-12 -12 -0.5\n12 -12 -0.5\n");
    /* the flake: shiny steel */
    glint_textbuf_printf(b, "f 1 0.9 0.7 0.5 0.5 3.0827 0 0\n");
    balls_objset(set);
    balls_sphere(b, set, size, origin, zdir, 0.5);
}

/* ---- tetra: the recursive tetrahedron ------------------------------------------------- */

/* The four faces of the tetrahedron with corners c[0..3], each turned outwards. */
static void tetra_faces(struct glint_textbuf *b, const double c[4][3])
{
    static const int face[4][3] = {{0, 1, 2}, {0, 3, 1}, {0, 2, 3}, {1, 3, 2}};
    int f, k;
    for (f = 0; f < 4; f++) {
        glint_textbuf_printf(b, "p 3\n");
        for (k = 0; k < 3; k++) {
            const double *p = c[face[f][k]];
            glint_textbuf_printf(b, "%.9g %.9g %.9g\n", p[0], p[1], p[2]);
        }
    }
}

/* Sierpinski's tetrahedron: at depth 0 the solid, else the four half-size
 * copies at its corners (the octahedron between them is left empty). */
static void tetra_level(struct glint_textbuf *b, int depth, const double c[4][3])
{
    double sub[4][3];
    int k, j, a;
    if (depth == 0) {
        tetra_faces(b, c);
        return;
    }
    for (k = 0; k < 4; k++) {
        for (j = 0; j < 4; j++)
            for (a = 0; a < 3; a++) sub[j][a] = 0.5 * (c[k][a] + c[j][a]);
        tetra_level(b, depth - 1, sub);
    }
}

static void gen_tetra(struct glint_textbuf *b, int size)
{
    /* the view and lights are glint's own (docs/nff.md): the tetrahedron
     * seen from above one edge, lit from both sides of the eye */
    static const double from[3] = {2.5, -3.5, 2.0}, at[3] = {0, 0, 0}, up[3] = {0, 0, 1};
    /* a regular tetrahedron of edge 2 sqrt 2 about the origin */
    static const double corners[4][3] = {{1, 1, 1}, {-1, -1, 1}, {-1, 1, -1}, {1, -1, -1}};
    put_view(b, from, at, up, 45.0);
    glint_textbuf_printf(b, "l 4 -3 5\nl -3 -4 2\n");
    glint_textbuf_printf(b, "f 1 0.2 0.2 0.7 0.3 100 0 1\n");
    tetra_level(b, size, corners);
}

/* ---- the table -------------------------------------------------------------------- */

struct spd_entry {
    const char *name;
    int size_max; /* beyond it the scene would pass glint's object limit */
    void (*gen)(struct glint_textbuf *b, int size);
};

static const struct spd_entry spd_table[] = {
    {"balls", 7, gen_balls}, /* 9^8 / 8 = 5.4e6 spheres at 7 */
    {"tetra", 10, gen_tetra}, /* 4^11 = 4.2e6 triangles at 10 */
};

const char *glint_spd_names(void)
{
    return "balls|tetra";
}

int glint_spd_size_max(const char *name)
{
    size_t k;
    for (k = 0; k < sizeof spd_table / sizeof spd_table[0]; k++)
        if (strcmp(name, spd_table[k].name) == 0) return spd_table[k].size_max;
    return -1;
}

glint_status glint_spd_generate(const char *name, int size, struct glint_textbuf *out,
                                struct glint_error *err)
{
    size_t k;
    for (k = 0; k < sizeof spd_table / sizeof spd_table[0]; k++) {
        if (strcmp(name, spd_table[k].name) != 0) continue;
        if (size < 1 || size > spd_table[k].size_max)
            return glint_error_set(err, GLINT_EINVALID,
                                   "SPD %s takes a size from 1 to %d, got %d.", name,
                                   spd_table[k].size_max, size);
        spd_table[k].gen(out, size);
        if (out->failed)
            return glint_error_set(err, GLINT_ENOMEM, "Out of memory writing SPD %s.", name);
        return GLINT_OK;
    }
    return glint_error_set(err, GLINT_EINVALID, "No SPD scene is called '%s' (glint writes %s).",
                           name, glint_spd_names());
}
