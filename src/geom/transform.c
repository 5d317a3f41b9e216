/* glint geometry: affine transforms (see transform.h). */
#include "geom/transform.h"

#include <math.h>
#include <string.h>

static const double PI = 3.14159265358979323846;

void glint_transform_identity(struct glint_transform *xf)
{
    int i;
    memset(xf, 0, sizeof *xf);
    for (i = 0; i < 3; i++) xf->m[i][i] = xf->inv[i][i] = 1.0;
}

/* out = b a for 3x4 affine matrices (the implied fourth row is 0 0 0 1). */
static void mul(const double b[3][4], const double a[3][4], double out[3][4])
{
    double r[3][4];
    int i, j;
    for (i = 0; i < 3; i++) {
        for (j = 0; j < 4; j++)
            r[i][j] = b[i][0] * a[0][j] + b[i][1] * a[1][j] + b[i][2] * a[2][j];
        r[i][3] += b[i][3];
    }
    memcpy(out, r, sizeof r);
}

/* Appends the step s (and its inverse s_inv): m = s m, inv = inv s_inv. */
static void append(struct glint_transform *xf, const double s[3][4], const double s_inv[3][4])
{
    mul(s, xf->m, xf->m);
    mul(xf->inv, s_inv, xf->inv);
}

void glint_transform_compose(const struct glint_transform *b, const struct glint_transform *a,
                             struct glint_transform *out)
{
    struct glint_transform r;
    mul(b->m, a->m, r.m);
    mul(a->inv, b->inv, r.inv);
    *out = r;
}

void glint_transform_translate(struct glint_transform *xf, glint_vec3 t)
{
    double s[3][4] = {{1, 0, 0, t.x}, {0, 1, 0, t.y}, {0, 0, 1, t.z}};
    double s_inv[3][4] = {{1, 0, 0, -t.x}, {0, 1, 0, -t.y}, {0, 0, 1, -t.z}};
    append(xf, s, s_inv);
}

void glint_transform_scale(struct glint_transform *xf, glint_vec3 f)
{
    double s[3][4] = {{f.x, 0, 0, 0}, {0, f.y, 0, 0}, {0, 0, f.z, 0}};
    double s_inv[3][4] = {{1.0 / f.x, 0, 0, 0}, {0, 1.0 / f.y, 0, 0}, {0, 0, 1.0 / f.z, 0}};
    append(xf, s, s_inv);
}

/* sin and cos of deg degrees: reduced exactly to r = deg - 360 k - 90 q with
 * |r| <= 45 (fmod is exact, and so is the subtraction of 90 q, which is within a
 * factor of two of the reduced angle: Sterbenz), then sin/cos of r in radians
 * turned by q quarter turns. r = 0 gives exactly (0, 1), so multiples of 90
 * degrees give entries of exactly 0 and +-1. */
static void sin_cos_deg(double deg, double *s, double *c)
{
    double a = fmod(deg, 360.0), r, sr, cr;
    int q;
    if (!isfinite(a)) { /* the loader refuses such angles; no int conversion of NaN */
        *s = *c = NAN;
        return;
    }
    if (a < 0.0) a += 360.0; /* in [0, 360]; rounds only for |a| below ulp(360) */
    q = (int)nearbyint(a / 90.0);
    r = a - 90.0 * q;
    sr = r == 0.0 ? 0.0 : sin(r * (PI / 180.0));
    cr = r == 0.0 ? 1.0 : cos(r * (PI / 180.0));
    switch (q & 3) {
    case 0: *s = sr, *c = cr; break;
    case 1: *s = cr, *c = -sr; break;
    case 2: *s = -sr, *c = -cr; break;
    default: *s = -cr, *c = sr; break;
    }
}

/* One rotation about axis (0 x, 1 y, 2 z): POV-Ray's matrices, in the order of
 * the cyclic axes (u, v) = (y, z), (z, x), (x, y): u' = c u - s v, v' = s u + c v. */
static void rotate_axis(struct glint_transform *xf, int axis, double deg)
{
    double s, c, r[3][4] = {{0}}, r_inv[3][4] = {{0}};
    int u = (axis + 1) % 3, v = (axis + 2) % 3;
    sin_cos_deg(deg, &s, &c);
    r[axis][axis] = r_inv[axis][axis] = 1.0;
    r[u][u] = r[v][v] = r_inv[u][u] = r_inv[v][v] = c;
    r[u][v] = -s;
    r[v][u] = s;
    r_inv[u][v] = s; /* the transpose */
    r_inv[v][u] = -s;
    append(xf, r, r_inv);
}

void glint_transform_rotate(struct glint_transform *xf, glint_vec3 deg)
{
    rotate_axis(xf, 0, deg.x);
    rotate_axis(xf, 1, deg.y);
    rotate_axis(xf, 2, deg.z);
}

double glint_transform_det(const struct glint_transform *xf)
{
    const double(*a)[4] = xf->m;
    return a[0][0] * (a[1][1] * a[2][2] - a[1][2] * a[2][1]) -
           a[0][1] * (a[1][0] * a[2][2] - a[1][2] * a[2][0]) +
           a[0][2] * (a[1][0] * a[2][1] - a[1][1] * a[2][0]);
}

static double column_length(const double a[3][4], int j)
{
    return sqrt(a[0][j] * a[0][j] + a[1][j] * a[1][j] + a[2][j] * a[2][j]);
}

bool glint_transform_valid(const struct glint_transform *xf)
{
    double det, cols;
    int i, j;
    for (i = 0; i < 3; i++)
        for (j = 0; j < 4; j++)
            if (!isfinite(xf->m[i][j]) || !isfinite(xf->inv[i][j])) return false;
    det = fabs(glint_transform_det(xf));
    cols = column_length(xf->m, 0) * column_length(xf->m, 1) * column_length(xf->m, 2);
    return det >= GLINT_TRANSFORM_DET_MIN && isfinite(cols) && det >= GLINT_TRANSFORM_SHAPE_MIN * cols;
}

bool glint_transform_is_identity(const struct glint_transform *xf)
{
    int i, j;
    for (i = 0; i < 3; i++)
        for (j = 0; j < 4; j++)
            if (xf->m[i][j] != (i == j ? 1.0 : 0.0)) return false;
    return true;
}

double glint_transform_magnitude(const struct glint_transform *xf, double r)
{
    double best = 0.0;
    int i;
    for (i = 0; i < 3; i++) {
        const double *row = xf->m[i];
        double v = fabs(row[3]) + r * (fabs(row[0]) + fabs(row[1]) + fabs(row[2]));
        if (v > best) best = v;
    }
    return best;
}
