/* glint public API: 3-vectors of doubles.
 * Header-only and inline: these are on every ray's path, and inlining keeps the
 * tracer free of call overhead. No function here allocates. */
#ifndef GLINT_VEC3_H
#define GLINT_VEC3_H

#include <math.h>

#ifdef __cplusplus
extern "C" {
#endif

/* pi to double precision (C11 has no M_PI without extensions). */
#define GLINT_PI 3.14159265358979323846

typedef struct glint_vec3 {
    double x, y, z;
} glint_vec3;

static inline glint_vec3 glint_vec3_make(double x, double y, double z)
{
    glint_vec3 v = {x, y, z};
    return v;
}
static inline glint_vec3 glint_vec3_add(glint_vec3 a, glint_vec3 b)
{
    return glint_vec3_make(a.x + b.x, a.y + b.y, a.z + b.z);
}
static inline glint_vec3 glint_vec3_sub(glint_vec3 a, glint_vec3 b)
{
    return glint_vec3_make(a.x - b.x, a.y - b.y, a.z - b.z);
}
static inline glint_vec3 glint_vec3_scale(glint_vec3 a, double s)
{
    return glint_vec3_make(a.x * s, a.y * s, a.z * s);
}
/* Per-channel (Hadamard) product, used for colours. */
static inline glint_vec3 glint_vec3_mul(glint_vec3 a, glint_vec3 b)
{
    return glint_vec3_make(a.x * b.x, a.y * b.y, a.z * b.z);
}
/* a + s*b */
static inline glint_vec3 glint_vec3_madd(glint_vec3 a, glint_vec3 b, double s)
{
    return glint_vec3_make(a.x + s * b.x, a.y + s * b.y, a.z + s * b.z);
}
static inline glint_vec3 glint_vec3_neg(glint_vec3 a)
{
    return glint_vec3_make(-a.x, -a.y, -a.z);
}
static inline double glint_vec3_dot(glint_vec3 a, glint_vec3 b)
{
    return a.x * b.x + a.y * b.y + a.z * b.z;
}
static inline glint_vec3 glint_vec3_cross(glint_vec3 a, glint_vec3 b)
{
    return glint_vec3_make(a.y * b.z - a.z * b.y, a.z * b.x - a.x * b.z,
                           a.x * b.y - a.y * b.x);
}
static inline double glint_vec3_length2(glint_vec3 a)
{
    return glint_vec3_dot(a, a);
}
static inline double glint_vec3_length(glint_vec3 a)
{
    return sqrt(glint_vec3_dot(a, a));
}
/* Unit vector along a; the zero vector stays zero (callers check lengths
 * where a zero vector would be an error, e.g. the camera basis). */
static inline glint_vec3 glint_vec3_normalize(glint_vec3 a)
{
    double len = glint_vec3_length(a);
    return len > 0.0 ? glint_vec3_scale(a, 1.0 / len) : a;
}
static inline double glint_vec3_max_abs(glint_vec3 a)
{
    double m = fabs(a.x);
    if (fabs(a.y) > m) m = fabs(a.y);
    if (fabs(a.z) > m) m = fabs(a.z);
    return m;
}
static inline double glint_vec3_max_component(glint_vec3 a)
{
    double m = a.x;
    if (a.y > m) m = a.y;
    if (a.z > m) m = a.z;
    return m;
}
/* All three components finite. x * 0 is 0 for finite x and NaN for an infinite
 * or NaN one, and NaN survives the sum: one branch-free test instead of three
 * branches (it runs on every hit and every traced colour). */
static inline int glint_vec3_isfinite(glint_vec3 a)
{
    return a.x * 0.0 + a.y * 0.0 + a.z * 0.0 == 0.0;
}

#ifdef __cplusplus
}
#endif

#endif
