/* glint geometry: affine transforms of shapes (box, cylinder).
 *
 * A transform maps object space to world space, p_w = A p_o + t, held as a 3x4
 * matrix m (A in columns 0..2, t in column 3) with its inverse inv, both in
 * double. A scene builds one from its `transform:` list, the steps applied in
 * the order written (the first step acts on the object first):
 *   translate [x, y, z]   p + (x, y, z)
 *   rotate [ax, ay, az]   degrees, about x first, then y, then z: Rz Ry Rx p
 *   scale s | [sx,sy,sz]  diag(sx, sy, sz) p (negative factors mirror)
 * Handedness: glint's world axes are POV-Ray's (x right, y up, z into the
 * screen for the default camera: a left-handed frame, geom/frame.h), and each
 * rotation is POV-Ray's matrix for `rotate` (Rx(a) takes y towards z, Ry(a) z
 * towards x, Rz(a) x towards y: the left-hand rule, a positive angle turning
 * clockwise when looking from the positive axis towards the origin), so the
 * exported `rotate <ax, ay, az>` turns the object the same way.
 *
 * Each step's inverse is exact in form (translate by -t, the transposed
 * rotation, 1/s), so inv is composed step by step rather than by inverting m.
 * Plain values: nothing here allocates. */
#ifndef GLINT_TRANSFORM_H
#define GLINT_TRANSFORM_H

#include <stdbool.h>

#include "util/vec3.h"

/* A transform is refused (singular or near it) when |det A| is below this:
 * (1e-6)^3, a unit cube squashed to a 1e-6 sliver (or smaller on every axis).
 * With entries of order 1 the inverse's entries are cofactors / det, so its
 * condition number is then above ~1e6 and the round trip inv (m p) = p keeps
 * fewer than ten digits; a scene needing thinner objects scales its
 * coordinates instead. */
#define GLINT_TRANSFORM_DET_MIN 1e-18

/* ... or when |det A| over the product of A's column lengths is below this
 * (Hadamard's ratio: 1 for any rotation and axis scale, the product of the
 * sines between the columns otherwise): columns within 1e-9 rad of lying in
 * one plane are a shear that flattens the object whatever its scale, and leave
 * the inverse with about half of double's digits. */
#define GLINT_TRANSFORM_SHAPE_MIN 1e-9

struct glint_transform {
    double m[3][4];   /* world from object */
    double inv[3][4]; /* object from world */
};

void glint_transform_identity(struct glint_transform *xf);

/* Appends a step (applied after the steps already in xf). */
void glint_transform_translate(struct glint_transform *xf, glint_vec3 t);
/* Angles in degrees, reduced modulo 360 and to the nearest multiple of 90
 * first, so rotations by multiples of 90 degrees have entries exactly 0 and
 * +-1 (never sin(pi) = 1.2e-16). */
void glint_transform_rotate(struct glint_transform *xf, glint_vec3 deg);
/* Factors must be nonzero for the result to be invertible (glint_transform_valid
 * refuses it otherwise; the inverse then holds infinities, never read). */
void glint_transform_scale(struct glint_transform *xf, glint_vec3 s);

/* b after a: (b o a)(p) = b(a(p)). */
void glint_transform_compose(const struct glint_transform *b, const struct glint_transform *a,
                             struct glint_transform *out);

/* det A of the world-from-object matrix. */
double glint_transform_det(const struct glint_transform *xf);

/* Whether every entry of m and inv is finite and A is far enough from
 * singular (GLINT_TRANSFORM_DET_MIN, GLINT_TRANSFORM_SHAPE_MIN). */
bool glint_transform_valid(const struct glint_transform *xf);

/* Whether m is exactly the identity (its inverse then is too). */
bool glint_transform_is_identity(const struct glint_transform *xf);

/* One row of a 3x4 matrix applied to (x, y, z, w). */
static inline double glint_transform_row(const double r[4], glint_vec3 v, double w)
{
    return r[0] * v.x + r[1] * v.y + r[2] * v.z + r[3] * w;
}

static inline glint_vec3 glint_transform_apply(const double a[3][4], glint_vec3 v, double w)
{
    return glint_vec3_make(glint_transform_row(a[0], v, w), glint_transform_row(a[1], v, w),
                           glint_transform_row(a[2], v, w));
}

/* World point of an object point, A p + t. */
static inline glint_vec3 glint_transform_point(const struct glint_transform *xf, glint_vec3 p)
{
    return glint_transform_apply(xf->m, p, 1.0);
}

/* World vector of an object vector (a difference of points), A v. */
static inline glint_vec3 glint_transform_vector(const struct glint_transform *xf, glint_vec3 v)
{
    return glint_transform_apply(xf->m, v, 0.0);
}

/* Object point and vector of world ones. */
static inline glint_vec3 glint_transform_inv_point(const struct glint_transform *xf, glint_vec3 p)
{
    return glint_transform_apply(xf->inv, p, 1.0);
}

static inline glint_vec3 glint_transform_inv_vector(const struct glint_transform *xf,
                                                    glint_vec3 v)
{
    return glint_transform_apply(xf->inv, v, 0.0);
}

/* A^-T n, unnormalised: the world covector of an object one (the gradient of
 * an object coordinate function becomes A^-T of it). */
static inline glint_vec3 glint_transform_covector(const struct glint_transform *xf, glint_vec3 n)
{
    const double(*i)[4] = xf->inv;
    return glint_vec3_make(i[0][0] * n.x + i[1][0] * n.y + i[2][0] * n.z,
                           i[0][1] * n.x + i[1][1] * n.y + i[2][1] * n.z,
                           i[0][2] * n.x + i[1][2] * n.y + i[2][2] * n.z);
}

/* World normal of an object normal: A^-T n (normals are covectors: n.v = 0 for
 * every tangent v must survive, and (A^-T n).(A v) = n.v), normalised. It keeps
 * the side: an outward object normal gives an outward world normal, mirrors
 * included. */
static inline glint_vec3 glint_transform_normal(const struct glint_transform *xf, glint_vec3 n)
{
    return glint_vec3_normalize(glint_transform_covector(xf, n));
}

/* The ray o + t d in object space: o_o = inv o, d_o = A^-1 d, NOT normalised,
 * so a point at parameter t is the same point in both spaces (the map is
 * affine) and every t a shape computes in object space is the world t. */
static inline void glint_transform_ray(const struct glint_transform *xf, glint_vec3 o,
                                       glint_vec3 d, glint_vec3 *o_obj, glint_vec3 *d_obj)
{
    *o_obj = glint_transform_inv_point(xf, o);
    *d_obj = glint_transform_inv_vector(xf, d);
}

/* The largest |coordinate| the map produces for object points of magnitude at
 * most r: max over rows of |t_i| + r sum_j |A_ij|, the size of the numbers in
 * A p + t (for the scaled ray offset, geom/offset.h). */
double glint_transform_magnitude(const struct glint_transform *xf, double r);

#endif
