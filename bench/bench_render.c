/* glint benchmark: renderer throughput, in process (libglint), medians of runs.
 *
 *   bench_render mrays   SCENE W H DEPTH THREADS RUNS
 *       rays per second, all kinds and per kind (primary, shadow, reflected,
 *       refracted), over the trace time of glint_render's statistics
 *   bench_render effects SCENE W H DEPTH THREADS RUNS
 *       the analysed effect set against every effect on (--all-effects),
 *       measured alternately
 *   bench_render size    SCENE DEPTH THREADS RUNS
 *       time against image size (160x120 .. 1920x1440)
 *   bench_render spheres W H THREADS RUNS
 *       time against the number of spheres (1 .. 10^4 on a grid), with the
 *       bounding hierarchy and with the plain loop, measured alternately; the two
 *       images are checked to be bit-identical
 * CSV on stdout, with a header line. Times are seconds of wall time. */
#define _POSIX_C_SOURCE 200809L
#include <math.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>
#include <time.h>

#include "geom/bvh.h"
#include "render/render.h"
#include "scene/scene.h"

#define MAX_RUNS 64

static double now(void)
{
    struct timespec ts;
    clock_gettime(CLOCK_MONOTONIC, &ts);
    return (double)ts.tv_sec + 1e-9 * (double)ts.tv_nsec;
}

static int cmp(const void *a, const void *b)
{
    double x = *(const double *)a, y = *(const double *)b;
    return (x > y) - (x < y);
}

static double median(double *v, int n)
{
    qsort(v, (size_t)n, sizeof v[0], cmp);
    return n % 2 ? v[n / 2] : 0.5 * (v[n / 2 - 1] + v[n / 2]);
}

static int arg_int(const char *s)
{
    return atoi(s);
}

static struct glint_scene *load(const char *path)
{
    struct glint_scene *s = NULL;
    struct glint_error err;
    if (glint_scene_load(path, &s, &err) != GLINT_OK) {
        fprintf(stderr, "bench_render: %s\n", err.message);
        exit(3);
    }
    return s;
}

/* Flags of render(): every effect on (the analysis's cost), or the plain loop
 * over every object instead of the bounding hierarchy (the hierarchy's gain). */
#define BENCH_ALL_EFFECTS 1
#define BENCH_NO_BVH 2

/* One render; returns the wall time of glint_render and fills stats. img is
 * destroyed unless keep is set. */
static double render(const struct glint_scene *s, int w, int h, int depth, int threads,
                     int flags, struct glint_stats *st, struct glint_image *keep)
{
    struct glint_render_options opt;
    struct glint_image img;
    struct glint_error err;
    double t0, t;
    glint_render_options_init(&opt, s);
    opt.settings.width = w;
    opt.settings.height = h;
    if (depth >= 0) opt.settings.max_depth = depth;
    opt.threads = threads;
    opt.force_all_effects = (flags & BENCH_ALL_EFFECTS) != 0;
    opt.no_acceleration = (flags & BENCH_NO_BVH) != 0;
    t0 = now();
    if (glint_render(s, &opt, &img, st, &err) != GLINT_OK) {
        fprintf(stderr, "bench_render: %s\n", err.message);
        exit(3);
    }
    t = now() - t0;
    if (keep)
        *keep = img;
    else
        glint_image_destroy(&img);
    return t;
}

static uint64_t total_rays(const struct glint_stats *st)
{
    return st->primary + st->shadow + st->reflected + st->refracted;
}

static int mode_mrays(char **a)
{
    struct glint_scene *s = load(a[0]);
    int w = arg_int(a[1]), h = arg_int(a[2]), depth = arg_int(a[3]), threads = arg_int(a[4]);
    int runs = arg_int(a[5]), r;
    double trace[MAX_RUNS], wall[MAX_RUNS], tm;
    struct glint_stats st;
    printf("threads,width,height,depth,runs,trace_seconds_median,trace_seconds_min,"
           "trace_seconds_max,render_seconds_median,rays,mrays_per_s,primary_mrays_per_s,"
           "shadow_mrays_per_s,reflected_mrays_per_s,refracted_mrays_per_s\n");
    for (r = 0; r < runs; r++) {
        wall[r] = render(s, w, h, depth, threads, 0, &st, NULL);
        trace[r] = st.seconds;
    }
    tm = median(trace, runs);
    printf("%d,%d,%d,%d,%d,%.17g,%.17g,%.17g,%.17g,%llu,%.17g,%.17g,%.17g,%.17g,%.17g\n",
           threads, w, h, depth, runs, tm, trace[0], trace[runs - 1], median(wall, runs),
           (unsigned long long)total_rays(&st), 1e-6 * (double)total_rays(&st) / tm,
           1e-6 * (double)st.primary / tm, 1e-6 * (double)st.shadow / tm,
           1e-6 * (double)st.reflected / tm, 1e-6 * (double)st.refracted / tm);
    glint_scene_destroy(s);
    return 0;
}

static int mode_effects(char **a)
{
    struct glint_scene *s = load(a[0]);
    int w = arg_int(a[1]), h = arg_int(a[2]), depth = arg_int(a[3]), threads = arg_int(a[4]);
    int runs = arg_int(a[5]), r;
    double t_an[MAX_RUNS], t_all[MAX_RUNS], m_an, m_all;
    struct glint_stats st_an, st_all;
    printf("scene,width,height,depth,threads,runs,analysed_seconds_median,"
           "all_effects_seconds_median,all_over_analysed,analysed_rays,all_effects_rays\n");
    for (r = 0; r < runs; r++) { /* alternately, so load changes hit both alike */
        t_an[r] = render(s, w, h, depth, threads, 0, &st_an, NULL);
        t_all[r] = render(s, w, h, depth, threads, BENCH_ALL_EFFECTS, &st_all, NULL);
    }
    m_an = median(t_an, runs);
    m_all = median(t_all, runs);
    printf("%s,%d,%d,%d,%d,%d,%.17g,%.17g,%.17g,%llu,%llu\n", a[0], w, h, depth, threads, runs,
           m_an, m_all, m_all / m_an, (unsigned long long)total_rays(&st_an),
           (unsigned long long)total_rays(&st_all));
    glint_scene_destroy(s);
    return 0;
}

static int mode_size(char **a)
{
    static const int sizes[][2] = {{160, 120}, {320, 240}, {640, 480},
                                   {960, 720}, {1280, 960}, {1920, 1440}};
    struct glint_scene *s = load(a[0]);
    int depth = arg_int(a[1]), threads = arg_int(a[2]), runs = arg_int(a[3]), k, r;
    printf("width,height,pixels,depth,threads,runs,seconds_median,seconds_min,seconds_max,"
           "ns_per_pixel,rays\n");
    for (k = 0; k < (int)(sizeof sizes / sizeof sizes[0]); k++) {
        double t[MAX_RUNS], m;
        struct glint_stats st;
        long long px = (long long)sizes[k][0] * sizes[k][1];
        for (r = 0; r < runs; r++) t[r] = render(s, sizes[k][0], sizes[k][1], depth, threads, 0, &st, NULL);
        m = median(t, runs);
        printf("%d,%d,%lld,%d,%d,%d,%.17g,%.17g,%.17g,%.17g,%llu\n", sizes[k][0], sizes[k][1],
               px, depth, threads, runs, m, t[0], t[runs - 1], 1e9 * m / (double)px,
               (unsigned long long)total_rays(&st));
        fflush(stdout);
    }
    glint_scene_destroy(s);
    return 0;
}

/* n spheres of radius 0.4 on a k x k grid of unit spacing (k = ceil(sqrt n)) over a
 * checkered floor, every 5th a mirror, seen from above at 45 degrees so that the
 * whole grid fills the view. */
static struct glint_scene *grid_scene(int n)
{
    struct glint_scene *s = calloc(1, sizeof *s);
    int k = (int)ceil(sqrt((double)n)), i;
    double half = 0.5 * (double)k;
    glint_scene_defaults(s);
    s->materials = calloc(3, sizeof *s->materials);
    s->objects = calloc((size_t)n + 1, sizeof *s->objects);
    s->lights = calloc(1, sizeof *s->lights);
    for (i = 0; i < 3; i++) glint_material_defaults(&s->materials[i]);
    s->material_count = 3;
    s->materials[0].has_checker = 1;
    s->materials[0].checker.a = glint_vec3_make(0.9, 0.9, 0.9);
    s->materials[0].checker.b = glint_vec3_make(0.15, 0.15, 0.15);
    s->materials[1].kd = glint_vec3_make(0.7, 0.3, 0.2);
    s->materials[1].ks = glint_vec3_make(0.4, 0.4, 0.4);
    s->materials[2].reflect = 0.8;
    s->objects[0].shape.kind = GLINT_SHAPE_PLANE;
    s->objects[0].shape.plane.normal = glint_vec3_make(0, 1, 0);
    s->objects[0].shape.plane.offset = 0.0;
    s->objects[0].material = 0;
    s->objects[0].fill_material = -1;
    for (i = 0; i < n; i++) {
        struct glint_object *o = &s->objects[i + 1];
        o->shape.kind = GLINT_SHAPE_SPHERE;
        o->shape.sphere.center =
            glint_vec3_make(-half + 0.5 + (double)(i % k), 0.4, -half + 0.5 + (double)(i / k));
        o->shape.sphere.radius = 0.4;
        o->material = i % 5 == 4 ? 2 : 1;
        o->fill_material = -1;
    }
    s->object_count = n + 1;
    s->lights[0].position = glint_vec3_make(-half, 2.0 * half + 5.0, -2.0 * half - 5.0);
    s->lights[0].color = glint_vec3_make(1, 1, 1);
    s->light_count = 1;
    s->camera.position = glint_vec3_make(0, 1.1 * half + 1.5, -1.1 * half - 1.5);
    s->camera.look_at = glint_vec3_make(0, 0, 0);
    s->camera.fov_deg = 70.0;
    s->background = glint_vec3_make(0.25, 0.35, 0.55);
    s->settings.max_depth = 3;
    return s;
}

static int mode_spheres(char **a)
{
    static const int counts[] = {1, 10, 100, 1000, 10000};
    int w = arg_int(a[0]), h = arg_int(a[1]), threads = arg_int(a[2]), runs = arg_int(a[3]);
    int k, r;
    printf("spheres,width,height,depth,threads,runs,bvh_seconds_median,linear_seconds_median,"
           "linear_over_bvh,rays,bit_identical\n");
    for (k = 0; k < (int)(sizeof counts / sizeof counts[0]); k++) {
        struct glint_scene *s = grid_scene(counts[k]);
        double tb[MAX_RUNS], tl[MAX_RUNS], mb, ml;
        struct glint_stats st;
        struct glint_image ib, il;
        int same;
        /* the plain loop at 10^4 spheres takes ~100 x longer: fewer runs there */
        int n = counts[k] >= 10000 && runs > 3 ? 3 : runs;
        for (r = 0; r < n; r++) {
            tb[r] = render(s, w, h, -1, threads, 0, &st, r == 0 ? &ib : NULL);
            tl[r] = render(s, w, h, -1, threads, BENCH_NO_BVH, &st, r == 0 ? &il : NULL);
        }
        same = !memcmp(ib.rgb, il.rgb, (size_t)w * (size_t)h * 3u * sizeof(float));
        mb = median(tb, n);
        ml = median(tl, n);
        printf("%d,%d,%d,%d,%d,%d,%.17g,%.17g,%.17g,%llu,%s\n", counts[k], w, h,
               s->settings.max_depth, threads, n, mb, ml, ml / mb,
               (unsigned long long)total_rays(&st), same ? "yes" : "NO");
        fflush(stdout);
        glint_image_destroy(&ib);
        glint_image_destroy(&il);
        glint_scene_destroy(s);
        if (!same) return 1;
    }
    return 0;
}

int main(int argc, char **argv)
{
    if (argc >= 8 && !strcmp(argv[1], "mrays")) return mode_mrays(argv + 2);
    if (argc >= 8 && !strcmp(argv[1], "effects")) return mode_effects(argv + 2);
    if (argc >= 6 && !strcmp(argv[1], "size")) return mode_size(argv + 2);
    if (argc >= 6 && !strcmp(argv[1], "spheres")) return mode_spheres(argv + 2);
    fprintf(stderr,
            "usage: bench_render mrays|effects SCENE W H DEPTH THREADS RUNS\n"
            "       bench_render size SCENE DEPTH THREADS RUNS\n"
            "       bench_render spheres W H THREADS RUNS\n");
    return 2;
}
