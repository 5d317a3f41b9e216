/* glint geometry: the triangle, one face of a mesh (NFF's `p` and `pp`
 * polygons are fans of them over a shared vertex array). One shape behind
 * geom/shape.h: surface 0 is the triangle. It bounds no solid: a lone triangle
 * contains nothing, so its region is always the outside and a crossing leaves
 * the medium stack as it was (geom/shape.h: glint_shape_region_beyond).
 *
 * The ray/triangle test is the watertight one of Woop, Benthin and Wald (2013,
 * "Watertight Ray/Triangle Intersection", JCGT 2(1)), as pbrt-v4 computes it:
 * the vertices are moved into a frame where the ray is the +z axis through the
 * origin (translate by -o, permute so the largest |d| component is z, shear x
 * and y by -d_x/d_z, -d_y/d_z), and the three 2D edge functions
 *   e_i = x_j y_k - y_j x_k        (i, j, k a cyclic order)
 * decide the hit by their signs. Each e_i is computed as a difference of
 * products with an fma and its error term (Kahan), so its sign is the sign of
 * the exact e_i of the rounded, sheared vertices: two triangles sharing an edge
 * shear the same two vertices to the same values and see that edge's e with
 * opposite signs, and a zero counts as inside for both. No ray passes between
 * them and none hits both unless it meets the edge itself.
 *
 * Ownership: a triangle points at its mesh without owning it; the scene does
 * (glint_scene.meshes, freed by glint_scene_destroy), or the test that built
 * it. Copies of the shape alias the same mesh. */
#ifndef GLINT_TRIANGLE_H
#define GLINT_TRIANGLE_H

#include <float.h>
#include <math.h>
#include <stdbool.h>

#include "geom/hit.h"
#include "util/vec3.h"

/* A shared vertex array: points, and per-vertex normals (unit, NULL when the
 * mesh has none: NFF `p` faces; `pp` faces carry them). */
struct glint_mesh {
    glint_vec3 *points;
    glint_vec3 *normals;
    int point_count;
};

/* One face: three indices into its mesh's points (24 bytes, so the shape
 * union holds it by value: a million triangles need no record of their own). */
struct glint_triangle {
    const struct glint_mesh *mesh;
    int v[3];
};

/* pbrt's gamma(n) = n u / (1 - n u), u the unit roundoff (DBL_EPSILON / 2): the
 * relative bound of n rounded operations (Higham), which the conservative
 * distance test below is built from. */
static inline double glint_triangle_gamma(int n)
{
    double nu = (double)n * (DBL_EPSILON * 0.5);
    return nu / (1.0 - nu);
}

/* a b - c d with the rounding of c d recovered by a second fma (Kahan's
 * algorithm): within 1.5 ulp of the exact value, so its sign is exact. */
static inline double glint_triangle_dop(double a, double b, double c, double d)
{
    double cd = c * d;
    double dop = fma(a, b, -cd);
    double err = fma(-c, d, cd);
    return dop + err;
}

/* The larger of two magnitudes that are not NaN: fmax's value there (for
 * equal inputs either is the same number, fabs leaves no -0), without the call
 * to libm that fmax costs when NaN must be handled (without -ffinite-math-only
 * GCC does not inline it). glint_triangle_finish only reaches its bounds when
 * no frame value is NaN: a NaN x, y or e makes an edge function or det NaN and
 * a NaN z makes t_scaled NaN, each rejected before. */
static inline double glint_triangle_max(double a, double b)
{
    return a > b ? a : b;
}

static inline double glint_triangle_axis(glint_vec3 v, int a)
{
    return a == 0 ? v.x : a == 1 ? v.y : v.z;
}

/* The ray's half of the watertight test, the same for every triangle: the
 * axis kz of the largest |d| component (kx, ky the next two in cyclic order),
 * the shear (sx, sy) = (-d_kx / d_kz, -d_ky / d_kz) and sz = 1 / d_kz, and
 * the origin. `ok` is false for a zero or NaN direction, which hits nothing.
 * Computed once per ray (geom/tri_block.h) or once per test, the same bits. */
struct glint_tri_ray {
    double o[3];
    double sx, sy, sz;
    int kx, ky, kz;
    bool ok;
};

static inline struct glint_tri_ray glint_tri_ray_make(glint_vec3 o, glint_vec3 d)
{
    struct glint_tri_ray r;
    double ax = fabs(d.x), ay = fabs(d.y), az = fabs(d.z), dz;
    r.kz = ax > ay ? (ax > az ? 0 : 2) : (ay > az ? 1 : 2);
    r.kx = (r.kz + 1) % 3;
    r.ky = (r.kx + 1) % 3;
    r.o[0] = o.x, r.o[1] = o.y, r.o[2] = o.z;
    dz = glint_triangle_axis(d, r.kz);
    r.ok = dz != 0.0; /* false for a zero or NaN direction */
    r.sx = -glint_triangle_axis(d, r.kx) / dz;
    r.sy = -glint_triangle_axis(d, r.ky) / dz;
    r.sz = 1.0 / dz;
    return r;
}

/* A triangle in the ray's frame: the translated, permuted, sheared vertices
 * (z not yet scaled by sz) and the three edge functions. */
struct glint_tri_frame {
    double x[3], y[3], z[3], e[3];
};

/* The second half of the test, from the frame on: the signs of the edge
 * functions, the determinant, the scaled distance and its error bound. The
 * block test of geom/tri_block.h computes the frame in vector lanes and
 * finishes the lanes that pass its sign tests here, so both paths run these
 * very operations. Returns true with *t and the barycentrics b. */
static inline bool glint_triangle_finish(const struct glint_tri_frame *f, double sz, double *t,
                                         double b[3])
{
    double x0 = f->x[0], x1 = f->x[1], x2 = f->x[2], y0 = f->y[0], y1 = f->y[1], y2 = f->y[2];
    double z0 = f->z[0], z1 = f->z[1], z2 = f->z[2], e0 = f->e[0], e1 = f->e[1], e2 = f->e[2];
    double det, t_scaled, inv_det;
    double max_x, max_y, max_z, max_e, delta_x, delta_y, delta_z, delta_e, delta_t;

    /* edge functions: all of one sign (zeros allowed) or the ray misses */
    if ((e0 < 0.0 || e1 < 0.0 || e2 < 0.0) && (e0 > 0.0 || e1 > 0.0 || e2 > 0.0)) return false;
    det = e0 + e1 + e2;
    if (!(det != 0.0)) return false; /* edge-on, degenerate, or NaN */

    /* scaled distance: the sign of t must be that of det (t > 0) */
    z0 *= sz, z1 *= sz, z2 *= sz;
    t_scaled = e0 * z0 + e1 * z1 + e2 * z2;
    if (det < 0.0 ? !(t_scaled < 0.0) : !(t_scaled > 0.0)) return false;
    inv_det = 1.0 / det;
    *t = t_scaled * inv_det;

    /* the conservative bound of t's rounding error (pbrt-v4, 6.5.3): a hit
     * closer than it may lie behind the origin */
    max_z = glint_triangle_max(fabs(z0), glint_triangle_max(fabs(z1), fabs(z2)));
    max_x = glint_triangle_max(fabs(x0), glint_triangle_max(fabs(x1), fabs(x2)));
    max_y = glint_triangle_max(fabs(y0), glint_triangle_max(fabs(y1), fabs(y2)));
    delta_z = glint_triangle_gamma(3) * max_z;
    delta_x = glint_triangle_gamma(5) * (max_x + max_z);
    delta_y = glint_triangle_gamma(5) * (max_y + max_z);
    delta_e = 2.0 * (glint_triangle_gamma(2) * max_x * max_y + delta_y * max_x + delta_x * max_y);
    max_e = glint_triangle_max(fabs(e0), glint_triangle_max(fabs(e1), fabs(e2)));
    delta_t = 3.0 *
              (glint_triangle_gamma(3) * max_e * max_z + delta_e * max_z + delta_z * max_e) *
              fabs(inv_det);
    if (!(*t > delta_t)) return false;
    b[0] = e0 * inv_det;
    b[1] = e1 * inv_det;
    b[2] = e2 * inv_det;
    return true;
}

/* The watertight test of ray r against p0 p1 p2 (the scalar path). */
static inline bool glint_triangle_intersect_ray(glint_vec3 p0, glint_vec3 p1, glint_vec3 p2,
                                                const struct glint_tri_ray *r, double *t,
                                                double b[3])
{
    glint_vec3 o = glint_vec3_make(r->o[0], r->o[1], r->o[2]);
    glint_vec3 q0 = glint_vec3_sub(p0, o), q1 = glint_vec3_sub(p1, o), q2 = glint_vec3_sub(p2, o);
    struct glint_tri_frame f;
    if (!r->ok) return false; /* a zero or NaN direction */

    /* translate, permute (z along the largest |d|), shear so d is +z */
    f.z[0] = glint_triangle_axis(q0, r->kz), f.z[1] = glint_triangle_axis(q1, r->kz),
    f.z[2] = glint_triangle_axis(q2, r->kz);
    f.x[0] = glint_triangle_axis(q0, r->kx) + r->sx * f.z[0];
    f.y[0] = glint_triangle_axis(q0, r->ky) + r->sy * f.z[0];
    f.x[1] = glint_triangle_axis(q1, r->kx) + r->sx * f.z[1];
    f.y[1] = glint_triangle_axis(q1, r->ky) + r->sy * f.z[1];
    f.x[2] = glint_triangle_axis(q2, r->kx) + r->sx * f.z[2];
    f.y[2] = glint_triangle_axis(q2, r->ky) + r->sy * f.z[2];

    /* the edge functions e_i = x_j y_k - y_j x_k */
    f.e[0] = glint_triangle_dop(f.x[1], f.y[2], f.y[1], f.x[2]);
    f.e[1] = glint_triangle_dop(f.x[2], f.y[0], f.y[2], f.x[0]);
    f.e[2] = glint_triangle_dop(f.x[0], f.y[1], f.y[0], f.x[1]);
    return glint_triangle_finish(&f, r->sz, t, b);
}

/* The watertight test of the ray o + t d against p0 p1 p2. Returns true with
 * *t (> 0 by more than its own rounding error bound) and the barycentric b of
 * the hit (b[0] p0 + b[1] p1 + b[2] p2), false on a miss, a ray in the
 * triangle's plane or a degenerate triangle. */
static inline bool glint_triangle_intersect(glint_vec3 p0, glint_vec3 p1, glint_vec3 p2,
                                            glint_vec3 o, glint_vec3 d, double *t, double b[3])
{
    struct glint_tri_ray r = glint_tri_ray_make(o, d);
    return glint_triangle_intersect_ray(p0, p1, p2, &r, t, b);
}

static inline bool glint_triangle_hit(const struct glint_triangle *s, glint_vec3 o, glint_vec3 d,
                                      double *t, double b[3])
{
    const glint_vec3 *p = s->mesh->points;
    return glint_triangle_intersect(p[s->v[0]], p[s->v[1]], p[s->v[2]], o, d, t, b);
}

/* A triangle's solid is the triangle itself: one interval of no length. */
static inline int glint_triangle_spans(const struct glint_triangle *s, glint_vec3 o, glint_vec3 d,
                                       struct glint_span *sp)
{
    double t, b[3];
    if (!glint_triangle_hit(s, o, d, &t, b)) return 0;
    sp[0] = glint_span_make(t, 0, t, 0);
    return 1;
}

static inline void glint_triangle_nearest(const struct glint_triangle *s, int object,
                                          glint_vec3 o, glint_vec3 d, double t_min,
                                          double t_max, struct glint_hit *best)
{
    double t, b[3];
    if (glint_triangle_hit(s, o, d, &t, b)) glint_hit_consider(best, t, t_min, t_max, object, 0);
}

/* The unit geometric normal (p1 - p0) x (p2 - p0): it alone decides sidedness. */
static inline glint_vec3 glint_triangle_normal(const struct glint_triangle *s)
{
    const glint_vec3 *p = s->mesh->points;
    glint_vec3 a = p[s->v[0]];
    return glint_vec3_normalize(
        glint_vec3_cross(glint_vec3_sub(p[s->v[1]], a), glint_vec3_sub(p[s->v[2]], a)));
}

/* The largest |coordinate| of the vertices: the magnitude the hit point's
 * rounding scales with (geom/offset.h). */
static inline double glint_triangle_magnitude(const struct glint_triangle *s)
{
    const glint_vec3 *p = s->mesh->points;
    return fmax(glint_vec3_max_abs(p[s->v[0]]),
                fmax(glint_vec3_max_abs(p[s->v[1]]), glint_vec3_max_abs(p[s->v[2]])));
}

/* o + t d as computed (a flat face needs no reprojection), the geometric
 * normal, the vertices' magnitude. */
static inline void glint_triangle_surface(const struct glint_triangle *s, int surface,
                                          glint_vec3 o, glint_vec3 d, double t,
                                          struct glint_surface_point *out)
{
    (void)surface;
    out->point = glint_vec3_madd(o, d, t);
    out->normal = glint_triangle_normal(s);
    out->magnitude = glint_triangle_magnitude(s);
}

/* The interpolated vertex normal at p (NFF `pp`), turned to the side of
 * `facing` (the geometric normal as it faces the ray), or facing itself when
 * the mesh has no normals or the interpolation vanishes. Barycentrics from the
 * areas of the sub-triangles, measured along the geometric normal. */
glint_vec3 glint_triangle_shading_normal(const struct glint_triangle *s, glint_vec3 p,
                                         glint_vec3 facing);

/* Contains nothing. */
static inline enum glint_region glint_triangle_region_at(const struct glint_triangle *s,
                                                         glint_vec3 p)
{
    (void)s;
    (void)p;
    return GLINT_REGION_OUTSIDE;
}

#endif
