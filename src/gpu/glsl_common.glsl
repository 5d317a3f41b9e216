// glint GLSL back end: the common part of every generated shader (src/gpu/glsl_gen.c
// puts the precision defines, the constants of src/optics and src/geom, and the
// layout of the scene buffer before it). Each function mirrors the C function named
// in its comment, operation for operation, so the fp64 shader computes what the C
// tracer computes. Results that must not be contracted into fma (the error-free
// transformations) are `precise`. Literals here are only values exact in float
// (0, 0.5, 1, 2): every other constant comes from the C code through glsl_gen.c.

layout(std430, binding = 0) readonly buffer GlintScene { real sc[]; };
layout(std430, binding = 1) writeonly buffer GlintImage { float img[]; };
layout(std430, binding = 2) buffer GlintCounters { uint counters[]; };
layout(location = 0) uniform ivec2 glint_origin; // first pixel of this dispatch

// per-invocation ray statistics, added to `counters` once at the end
uint g_count[GLINT_GPU_COUNTER_COUNT];

struct Media {
    int count;
    int obj[GLINT_MEDIUM_STACK_MAX];
    int mat[GLINT_MEDIUM_STACK_MAX];
};

struct Hit {
    real t;
    int object;
    int surface;
};

// ---- vectors (include/glint/vec3.h): the same order of operations ----------------

real dot3(rvec3 a, rvec3 b)
{
    precise real r = a.x * b.x + a.y * b.y + a.z * b.z;
    return r;
}

rvec3 madd3(rvec3 a, rvec3 b, real s) // a + s b
{
    precise rvec3 r = a + s * b;
    return r;
}

real max_abs3(rvec3 a)
{
    real m = abs(a.x);
    if (abs(a.y) > m) m = abs(a.y);
    if (abs(a.z) > m) m = abs(a.z);
    return m;
}

bool finite3(rvec3 a)
{
    return !(any(isnan(a)) || any(isinf(a)));
}

rvec3 normalize3(rvec3 a)
{
    real len = sqrt(dot3(a, a));
    return len > real(0.0) ? a * (real(1.0) / len) : a;
}

rvec3 reflect3(rvec3 d, rvec3 n) // glint_reflect: D - 2 (D.N) N
{
    return madd3(d, n, -real(2.0) * dot3(d, n));
}

// ---- scene buffer ----------------------------------------------------------------

rvec3 sc3(int i) { return rvec3(sc[i], sc[i + 1], sc[i + 2]); }
int sci(int i) { return int(sc[i]); }
int obj_at(int k) { return sci(GLINT_SC_OBJECTS) + k * GLINT_SC_OBJECT_STRIDE; }
int mat_at(int m) { return sci(GLINT_SC_MATERIALS) + m * GLINT_SC_MATERIAL_STRIDE; }
int light_at(int l) { return sci(GLINT_SC_LIGHTS) + l * GLINT_SC_LIGHT_STRIDE; }
bool effect(int bit) { return (sci(GLINT_SC_EFFECTS) & bit) != 0; }
int object_material(int k) { return sci(obj_at(k) + GLINT_OB_MATERIAL); }

// ---- double-double (src/optics/ddouble.h) -------------------------------------------

struct DD {
    real hi, lo;
};

DD dd(real hi, real lo) { DD r; r.hi = hi; r.lo = lo; return r; }

DD two_sum(real a, real b)
{
    precise real s = a + b;
    precise real bb = s - a;
    precise real e = (a - (s - bb)) + (b - bb);
    return dd(s, e);
}

DD fast_two_sum(real a, real b)
{
    precise real s = a + b;
    precise real e = b - (s - a);
    return dd(s, e);
}

// TwoProduct by Veltkamp's split and Dekker's product, as glint_dd_two_prod computes
// it without the FMA instruction: Mesa's fma() for doubles rounds twice on llvmpipe
// (tests/gpu/test_gpu_numerics.c measures it), which would make every error term 0.
DD split(real a)
{
    precise real t = GLINT_DD_SPLITTER * a;
    precise real hi = t - (t - a);
    precise real lo = a - hi;
    return dd(hi, lo);
}

DD two_prod(real a, real b)
{
    precise real p = a * b;
    DD x = split(a), y = split(b);
    precise real e = ((x.hi * y.hi - p) + x.hi * y.lo + x.lo * y.hi) + x.lo * y.lo;
    return dd(p, e);
}

real residual(real x, real q, real y) // x - q y to a rounding: (x - p.hi) - p.lo
{
    DD p = two_prod(q, y);
    precise real r = (x - p.hi) - p.lo;
    return r;
}

DD dd_div(DD x, DD y)
{
    precise real q1 = x.hi / y.hi;
    precise real r = residual(x.hi, q1, y.hi) + x.lo - q1 * y.lo;
    precise real q2 = r / y.hi;
    return fast_two_sum(q1, q2);
}

DD dd_sqrt(DD x)
{
    if (x.hi <= real(0.0)) return dd(real(0.0), real(0.0));
    precise real s = sqrt(x.hi);
    precise real e = (residual(x.hi, s, s) + x.lo) / (real(2.0) * s);
    return fast_two_sum(s, e);
}

// glint_dd_k_numerator: N = n_t^2 - n_i^2 + n_i^2 c^2, every product by TwoProduct.
// The C code's exact expansion for |N| < 2^-50 max(n_i^2, n_t^2) (within ~1e-15 of
// the critical cosine) is not mirrored: there the sign of N decides TIR and both
// branches give R within 1e-7 of 1, far below a pixel's 1/255 (docs/glsl.md).
DD k_numerator(real n_i, real n_t, real c)
{
    DD a = two_prod(n_t, n_t), b = two_prod(n_i, n_i), xx = two_prod(c, c);
    DD d = two_prod(b.hi, xx.hi);
    DD s1 = two_sum(a.hi, -b.hi);
    DD s2 = two_sum(s1.hi, d.hi);
    precise real small = s1.lo + s2.lo + a.lo - b.lo + d.lo + b.hi * xx.lo + b.lo * xx.hi +
                         b.lo * xx.lo;
    return two_sum(s2.hi, small);
}

// glint_dd_cos_t: false (cos_t = 0) under total internal reflection
bool dd_cos_t(real n_i, real n_t, real c, out DD cos_t)
{
    DD num = k_numerator(n_i, n_t, c);
    if (num.hi < real(0.0)) {
        cos_t = dd(real(0.0), real(0.0));
        return false;
    }
    DD k = dd_div(num, two_prod(n_t, n_t));
    cos_t = dd_sqrt(k);
    return true;
}

real clamp_cos(real c)
{
    c = abs(c);
    return c > real(1.0) ? real(1.0) : c;
}

// ---- Snell (src/optics/snell.c: glint_refract_n) ------------------------------------

bool refract_n(rvec3 d, rvec3 n, real n_i, real n_t, out rvec3 t, out real cos_theta_t)
{
    if (n_i == n_t) {
        t = d;
        cos_theta_t = clamp_cos(dot3(d, n));
        return true;
    }
    real cos_i = dot3(d, n);
    if (cos_i > real(0.0)) n = -n;
    cos_i = clamp_cos(cos_i);
    DD ct;
    bool ok = dd_cos_t(n_i, n_t, cos_i, ct);
    // the hand-done TIR check: GLSL's refract() would return a zero vector here;
    // the reflected direction (where all the light goes) is returned instead
    if (!ok) {
        t = reflect3(d, n);
        cos_theta_t = real(0.0);
        return false;
    }
    real eta = n_i / n_t;
    t = madd3(d * eta, n, eta * cos_i - ct.hi);
    cos_theta_t = ct.hi;
    return true;
}

// ---- Fresnel (src/optics/fresnel.c) ---------------------------------------------------

// fresnel_pair: ((x - y) / (x + y))^2 for x = x1 x2, y = y1 y2 in double-double
real fresnel_pair_r(real x1, real x2, real y1, DD y2)
{
    DD x = two_prod(x1, x2);
    DD y = two_prod(y1, y2.hi);
    y.lo = y.lo + y1 * y2.lo;
    DD dv = two_sum(x.hi, -y.hi);
    dv = fast_two_sum(dv.hi, dv.lo + (x.lo - y.lo));
    DD s = two_sum(x.hi, y.hi);
    s = fast_two_sum(s.hi, s.lo + (x.lo + y.lo));
    DD s2 = two_prod(s.hi, s.hi);
    s2.lo = s2.lo + real(2.0) * s.hi * s.lo;
    DD d2 = two_prod(dv.hi, dv.hi);
    d2.lo = d2.lo + real(2.0) * dv.hi * dv.lo;
    return dd_div(d2, s2).hi;
}

real fresnel_exact(real n_i, real n_t, real cos_theta_i)
{
    real c = clamp_cos(cos_theta_i);
    DD ct;
    if (n_i == n_t) return real(0.0);
    if (!dd_cos_t(n_i, n_t, c, ct)) return real(1.0);
    real rs = fresnel_pair_r(n_i, c, n_t, ct);
    real rp = fresnel_pair_r(n_t, c, n_i, ct);
    return real(0.5) * (rs + rp);
}

real fresnel_r0(real n_i, real n_t)
{
    real q = (n_i - n_t) / (n_i + n_t);
    return q * q;
}

real schlick_of(real r0, real cos_theta)
{
    real m = real(1.0) - cos_theta;
    real m2 = m * m;
    return r0 + (real(1.0) - r0) * (m2 * m2 * m);
}

real fresnel_schlick(real n_i, real n_t, real cos_theta_i)
{
    if (n_i == n_t) return real(0.0);
    return schlick_of(fresnel_r0(n_i, n_t), clamp_cos(cos_theta_i));
}

real fresnel_schlick2(real n_i, real n_t, real cos_theta_i)
{
    real c = clamp_cos(cos_theta_i);
    DD ct;
    if (n_i == n_t) return real(0.0);
    if (n_i <= n_t) return schlick_of(fresnel_r0(n_i, n_t), c);
    // leaving the denser medium: cos_t instead of cos_i, and 1 under TIR
    if (!dd_cos_t(n_i, n_t, c, ct)) return real(1.0);
    return schlick_of(fresnel_r0(n_i, n_t), ct.hi);
}

real fresnel_factor(int mode, real n_i, real n_t, real cos_i)
{
    if (mode == GLINT_FRESNEL_CONSTANT) return fresnel_r0(n_i, n_t);
    if (mode == GLINT_FRESNEL_SCHLICK) return fresnel_schlick(n_i, n_t, cos_i);
    if (mode == GLINT_FRESNEL_SCHLICK2) return fresnel_schlick2(n_i, n_t, cos_i);
    if (mode == GLINT_FRESNEL_EXACT) return fresnel_exact(n_i, n_t, cos_i);
    return real(0.0);
}

// ---- Beer (src/optics/beer.c: glint_beer_transmittance) ------------------------------

real beer(real sigma, real distance)
{
    if (sigma == real(0.0) || distance == real(0.0)) return real(1.0);
    DD x = two_prod(sigma, distance);
    if (isinf(x.hi)) return x.hi > real(0.0) ? real(0.0) : GLINT_INF;
    real e = glint_exp(-x.hi);
    return e - e * x.lo;
}

rvec3 beer3(rvec3 sigma, real distance)
{
    return rvec3(beer(sigma.x, distance), beer(sigma.y, distance), beer(sigma.z, distance));
}

// ---- shapes (src/geom/sphere.h, shell.h, plane.h) ------------------------------------

// glint_sphere_roots: stable roots of |o + t d - c| = r for a unit d
bool sphere_roots(rvec3 c, real radius, rvec3 o, rvec3 d, bool ahead_only, out real t0,
                  out real t1)
{
    rvec3 f = o - c;
    real b = dot3(f, d);
    real ff = dot3(f, f);
    rvec3 f_perp = madd3(f, d, -b);
    real pp = dot3(f_perp, f_perp);
    real rr = radius * radius;
    t0 = t1 = real(0.0);
    if (rr >= GLINT_SPHERE_REJECT_MIN_R2) {
        real reject = rr * GLINT_SPHERE_REJECT_SCALE;
        if (pp > reject || (ahead_only && b > real(0.0) && ff > reject)) return false;
    }
    real l_perp = sqrt(pp);
    if (l_perp > radius) return false;
    real disc = (radius - l_perp) * (radius + l_perp);
    real h = sqrt(disc);
    real q = (b > real(0.0)) ? -b - h : -b + h;
    real lf = sqrt(ff);
    real cc = (lf - radius) * (lf + radius);
    if (h == real(0.0)) {
        t0 = t1 = q;
        return true;
    }
    real ta = q, tb = cc / q;
    if (ta < tb) {
        t0 = ta;
        t1 = tb;
    } else {
        t0 = tb;
        t1 = ta;
    }
    return true;
}

void consider(inout Hit best, real t, real t_min, real t_max, int object, int surface)
{
    if (t > t_min && t < t_max && t < best.t) {
        best.t = t;
        best.object = object;
        best.surface = surface;
    }
}

// the nearest hit over every object, in index order (the one tie rule: geom/hit.h)
bool find_hit(rvec3 o, rvec3 d, real t_min, real t_max, out Hit best)
{
    best.t = GLINT_INF;
    best.object = -1;
    best.surface = 0;
    int count = sci(GLINT_SC_OBJECT_COUNT);
    bool ahead_only = t_min >= real(0.0);
    for (int k = 0; k < count; k++) {
        int b = obj_at(k);
        int kind = sci(b + GLINT_OB_KIND);
        rvec3 c = sc3(b + GLINT_OB_VEC);
        real r = sc[b + GLINT_OB_RADIUS];
        real t0, t1;
        if (kind == GLINT_SHAPE_PLANE) {
            real dn = dot3(c, d);
            if (abs(dn) < GLINT_PLANE_PARALLEL_EPS) continue;
            consider(best, (r - dot3(c, o)) / dn, t_min, t_max, k, 0);
        } else if (sphere_roots(c, r, o, d, ahead_only, t0, t1)) {
            consider(best, t0, t_min, t_max, k, 0);
            consider(best, t1, t_min, t_max, k, 0);
            if (kind == GLINT_SHAPE_HOLLOW_SPHERE &&
                sphere_roots(c, r - sc[b + GLINT_OB_THICKNESS], o, d, ahead_only, t0, t1)) {
                consider(best, t0, t_min, t_max, k, 1);
                consider(best, t1, t_min, t_max, k, 1);
            }
        }
    }
    return best.object >= 0;
}

// glint_shape_surface: the point (reprojected onto spheres), region normal, magnitude
void surface_at(Hit h, rvec3 o, rvec3 d, out rvec3 p, out rvec3 n, out real magnitude)
{
    int b = obj_at(h.object);
    int kind = sci(b + GLINT_OB_KIND);
    rvec3 c = sc3(b + GLINT_OB_VEC);
    real r = sc[b + GLINT_OB_RADIUS];
    p = madd3(o, d, h.t);
    if (kind == GLINT_SHAPE_PLANE) {
        n = c;
        magnitude = abs(r);
        return;
    }
    real rs = h.surface == 1 ? r - sc[b + GLINT_OB_THICKNESS] : r;
    rvec3 v = p - c;
    real len = sqrt(dot3(v, v));
    if (len > real(0.0)) p = madd3(c, v, rs / len);
    n = (p - c) * (real(1.0) / rs);
    if (h.surface == 1) n = -n;
    magnitude = max_abs3(c) + r;
}

// ---- media (src/render/media.c: glint_media_cross) -----------------------------------

real media_ior(Media m)
{
    return m.count > 0 ? sc[mat_at(m.mat[m.count - 1]) + GLINT_MA_IOR] : sc[GLINT_SC_AMBIENT_IOR];
}

Media media_cross(Media m, int object, int surface, bool entering)
{
    int b = obj_at(object);
    for (int k = m.count - 1; k >= 0; k--) {
        if (m.obj[k] == object) {
            for (int j = k; j < m.count - 1; j++) {
                m.obj[j] = m.obj[j + 1];
                m.mat[j] = m.mat[j + 1];
            }
            m.count--;
            break;
        }
    }
    // the region beyond: the solid when entering, a shell's cavity through its
    // inner wall, else outside (no material)
    int material = entering ? sci(b + GLINT_OB_MATERIAL)
                   : (sci(b + GLINT_OB_KIND) == GLINT_SHAPE_HOLLOW_SPHERE && surface == 1)
                       ? sci(b + GLINT_OB_FILL)
                       : -1;
    if (material >= 0) {
        if (m.count >= GLINT_MEDIUM_STACK_MAX) {
            g_count[GLINT_GPU_COUNT_MEDIUM_OVERFLOW]++;
        } else {
            m.obj[m.count] = object;
            m.mat[m.count] = material;
            m.count++;
        }
    }
    return m;
}

// ---- offsets (src/geom/offset.c) -------------------------------------------------------

rvec3 offset_origin(rvec3 p, rvec3 side, real magnitude)
{
    real dist;
    if (sci(GLINT_SC_OFFSET_MODE) == GLINT_OFFSET_FIXED) {
        dist = sc[GLINT_SC_OFFSET_EPS];
    } else {
        real m = max_abs3(p);
        if (magnitude > m) m = magnitude;
        m *= GLINT_OFFSET_SCALED_ULPS * GLINT_REAL_EPSILON;
        dist = m > GLINT_REAL_MIN ? m : GLINT_REAL_MIN;
    }
    return madd3(p, side, dist);
}

// ---- shading (src/render/tracer.c) -----------------------------------------------------

rvec3 surface_color(int mb, rvec3 p)
{
    if (effect(GLINT_EFFECT_TEXTURE) && sci(mb + GLINT_MA_HAS_CHECKER) != 0) {
        real s = sc[mb + GLINT_MA_CHECKER_SIZE];
        real cells = floor(p.x / s + GLINT_CHECKER_EPS) + floor(p.y / s + GLINT_CHECKER_EPS) +
                     floor(p.z / s + GLINT_CHECKER_EPS);
        real a = abs(cells);
        // cells_even: integer-valued, so a - 2 floor(a / 2) is exact; inf or NaN is odd
        bool even = !(isinf(a) || isnan(a)) && a - real(2.0) * floor(real(0.5) * a) == real(0.0);
        return even ? sc3(mb + GLINT_MA_CHECKER_A) : sc3(mb + GLINT_MA_CHECKER_B);
    }
    return rvec3(real(1.0));
}

// shadow_transmission: filtered (cT at every crossing, Beer inside media) or opaque
rvec3 shadow_transmission(rvec3 o, rvec3 l, real dist, Media media)
{
    rvec3 trans = rvec3(real(1.0));
    real t_prev = real(0.0);
    bool track = effect(GLINT_EFFECT_ABSORPTION);
    Hit h;
    g_count[GLINT_GPU_COUNT_SHADOW]++;
    if (sci(GLINT_SC_SHADOW_MODE) == GLINT_SHADOW_OPAQUE || !effect(GLINT_EFFECT_REFRACTION)) {
        if (find_hit(o, l, real(0.0), dist, h)) return rvec3(real(0.0));
    } else {
        int crossings;
        for (crossings = 0; crossings < GLINT_SHADOW_MAX_CROSSINGS; crossings++) {
            if (!find_hit(o, l, t_prev, dist, h)) break;
            int mb = mat_at(object_material(h.object));
            if (sc[mb + GLINT_MA_REFRACT] <= real(0.0)) return rvec3(real(0.0));
            if (track) {
                if (media.count > 0)
                    trans = trans * beer3(sc3(mat_at(media.mat[media.count - 1]) + GLINT_MA_ABSORPTION),
                                          h.t - t_prev);
                rvec3 sp, sn;
                real mag;
                surface_at(h, o, l, sp, sn, mag);
                media = media_cross(media, h.object, h.surface, dot3(l, sn) < real(0.0));
            }
            trans = trans * sc[mb + GLINT_MA_REFRACT];
            t_prev = h.t;
        }
        if (crossings == GLINT_SHADOW_MAX_CROSSINGS) return rvec3(real(0.0));
    }
    if (track && media.count > 0)
        trans = trans * beer3(sc3(mat_at(media.mat[media.count - 1]) + GLINT_MA_ABSORPTION),
                              dist - t_prev);
    return trans;
}

// local_shading: Phong, ka C + sum_lights S I (kd C (N.L) + ks max(0, Rv.L)^h)
rvec3 local_shading(int mb, rvec3 p, rvec3 n, rvec3 d, real magnitude, Media media)
{
    rvec3 c = surface_color(mb, p);
    rvec3 kd_c = sc3(mb + GLINT_MA_KD) * c;
    rvec3 color = sc3(mb + GLINT_MA_KA) * c;
    rvec3 ks = sc3(mb + GLINT_MA_KS);
    rvec3 rv = reflect3(d, n);
    rvec3 origin = offset_origin(p, n, magnitude);
    int lights = sci(GLINT_SC_LIGHT_COUNT);
    for (int k = 0; k < lights; k++) {
        int lb = light_at(k);
        rvec3 lpos = sc3(lb);
        rvec3 to_light = lpos - p;
        real dist = sqrt(dot3(to_light, to_light));
        if (!(dist > real(0.0))) continue;
        rvec3 l = to_light * (real(1.0) / dist);
        real cos_l = dot3(n, l);
        if (cos_l < GLINT_LIGHT_COS_EPS) continue;
        rvec3 s = rvec3(real(1.0));
        if (effect(GLINT_EFFECT_SHADOWS)) {
            rvec3 to_light_o = lpos - origin;
            real dist_o = sqrt(dot3(to_light_o, to_light_o));
            s = shadow_transmission(origin, to_light_o * (real(1.0) / dist_o), dist_o, media);
            if (s.x <= real(0.0) && s.y <= real(0.0) && s.z <= real(0.0)) continue;
        }
        rvec3 contrib = kd_c * cos_l;
        real spec = dot3(rv, l);
        if (spec > real(0.0) && (ks.x > real(0.0) || ks.y > real(0.0) || ks.z > real(0.0)))
            contrib = madd3(contrib, ks, glint_pow(spec, sc[mb + GLINT_MA_SHININESS]));
        color = color + (s * sc3(lb + 3)) * contrib;
    }
    return color;
}

// ---- one hit of the recursion, shared by every level ----------------------------------

// hit_frame_at: the facing normal, cos_i and sidedness by the sign of N.I
struct Frame {
    Hit h;
    int mb;          // material base in the scene buffer
    rvec3 p, n;      // point and shading normal (facing the incoming ray)
    real magnitude, cos_i;
    bool entering;
};

Frame frame_at(Hit h, rvec3 o, rvec3 d)
{
    Frame f;
    rvec3 n_region;
    f.h = h;
    f.mb = mat_at(object_material(h.object));
    surface_at(h, o, d, f.p, n_region, f.magnitude);
    if (!finite3(f.p) || !finite3(n_region)) g_count[GLINT_GPU_COUNT_NONFINITE]++;
    real d_n = dot3(d, n_region);
    f.entering = d_n < real(0.0) || (d_n == real(0.0) && h.surface == 0);
    f.n = f.entering ? n_region : -n_region;
    f.cos_i = -dot3(d, f.n);
    if (f.cos_i <= real(0.0)) f.cos_i = real(0.0);
    if (f.cos_i > real(1.0)) f.cos_i = real(1.0);
    return f;
}

// the local part of a hit: (1 - cR - cT) * shading, and cR, cT before Fresnel
rvec3 hit_local(Frame f, rvec3 d, Media media, out real c_r, out real c_t)
{
    real reflect = sc[f.mb + GLINT_MA_REFLECT], refract = sc[f.mb + GLINT_MA_REFRACT];
    c_r = effect(GLINT_EFFECT_REFLECTION) ? reflect : real(0.0);
    c_t = effect(GLINT_EFFECT_REFRACTION) ? refract : real(0.0);
    real c_local = real(1.0) - reflect - refract;
    if (!(c_local > real(0.0))) return rvec3(real(0.0));
    return local_shading(f.mb, f.p, f.n, d, f.magnitude, media) * c_local;
}

// the refracted branch (refraction_at) and the TIR transfer: fills the children's
// origins, directions and media; c_r and c_t become cR', cT'
struct Branches {
    rvec3 r_o, r_d, t_o, t_d;
    Media t_media;
    bool tir;
};

Branches branches_at(Frame f, rvec3 d, Media media, inout real c_r, inout real c_t)
{
    Branches br;
    bool matched = false;
    br.tir = false;
    br.t_d = d;
    br.t_media = media;
    if (c_t > real(0.0)) {
        real n_i = media_ior(media), cos_t;
        br.t_media = media_cross(media, f.h.object, f.h.surface, f.entering);
        real n_t = media_ior(br.t_media);
        br.tir = !refract_n(d, f.n, n_i, n_t, br.t_d, cos_t);
        if (n_i == n_t) { // index matched: straight through
            br.t_d = d;
            br.tir = false;
            matched = true;
        }
        int mode = sci(f.mb + GLINT_MA_FRESNEL);
        if (effect(GLINT_EFFECT_FRESNEL) && mode != GLINT_FRESNEL_NONE) {
            real fr = fresnel_factor(mode, n_i, n_t, f.cos_i);
            c_r += fr * c_t;
            c_t -= fr * c_t;
        }
    }
    // total internal reflection: the refracted share is reflected
    if (br.tir) {
        g_count[GLINT_GPU_COUNT_TIR]++;
        c_r += c_t;
        c_t = real(0.0);
    }
    br.r_d = reflect3(d, f.n);
    br.r_o = offset_origin(f.p, f.n, f.magnitude);
    br.t_o = offset_origin(f.p, matched ? d : -f.n, f.magnitude);
    return br;
}

// what a segment of length t in the medium of `media` lets through (Beer)
rvec3 segment_beer(Media media, real t)
{
    if (!effect(GLINT_EFFECT_ABSORPTION) || media.count == 0) return rvec3(real(1.0));
    return beer3(sc3(mat_at(media.mat[media.count - 1]) + GLINT_MA_ABSORPTION), t);
}

// the primary ray of pixel (i, j) at sample position (sx, sy): glint_camera_ray
rvec3 camera_ray(int i, int j, real sx, real sy)
{
    real x0 = (real(i) + sx) / sc[GLINT_SC_WIDTH] - real(0.5);
    real y0 = real(0.5) - (real(j) + sy) / sc[GLINT_SC_HEIGHT];
    rvec3 v = madd3(sc3(GLINT_SC_CAM_DIR), sc3(GLINT_SC_CAM_RIGHT), x0);
    v = madd3(v, sc3(GLINT_SC_CAM_UP), y0);
    return normalize3(v);
}

Media camera_media()
{
    Media m;
    m.count = sci(GLINT_SC_CAMERA_MEDIA);
    for (int k = 0; k < GLINT_MEDIUM_STACK_MAX; k++) {
        m.obj[k] = k < m.count ? sci(GLINT_SC_CAMERA_MEDIA + 1 + 2 * k) : -1;
        m.mat[k] = k < m.count ? sci(GLINT_SC_CAMERA_MEDIA + 2 + 2 * k) : -1;
    }
    return m;
}
