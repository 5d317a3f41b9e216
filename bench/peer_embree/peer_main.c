/* peer_embree: renders a glint scene file with the Embree peer and prints one line
 * of statistics that bench/run.sh parses:
 *
 *   peer_embree SCENE [--variant user|builtin] [--threads N] [--width W --height H]
 *               [--depth N] [--quality low|medium|high] [-o OUT.pfm]
 *   peer_embree SCENE --info     prints "width height depth" of the scene and exits
 *
 * Output (one line on stdout, key=value):
 *   peer variant=user threads=2 width=1920 height=1440 depth=10 objects=5
 *        build_seconds=... trace_seconds=... primary=... shadow=... reflected=...
 *        refracted=... tir=... saved=... nonfinite=... rays=... mrays_per_s=...
 * trace_seconds is the wall time of the tiled render alone (after the hierarchy is
 * built), the figure glint's --stats calls "Trace time". -o writes the linear image
 * as PFM, which glint compare (OpenImageIO) reads. */
#define _POSIX_C_SOURCE 200809L
#include <pthread.h>
#include <stdalign.h>
#include <stdatomic.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

#include "peer_geom.h"

/* Square tiles handed out one at a time: glint's and POV-Ray's block size, ~1000
 * primary rays per task, enough to amortise the atomic, small enough to balance. */
#define PEER_TILE 32
#define PEER_MAX_THREADS 64

/* Each thread's counters on their own cache lines (64 bytes on x86-64): shared
 * lines would serialise the two cores on every ray count. */
struct worker {
    alignas(64) struct peer_stats st;
    const struct peer_geometry *g;
    float *rgb;
    atomic_int *next_tile;
};

struct options {
    const char *scene, *out;
    int builtin, threads, width, height, depth, info;
    enum peer_quality quality;
};

static void *render_tiles(void *arg)
{
    struct worker *w = arg;
    const struct peer_scene *s = w->g->model;
    int tiles_x = (s->width + PEER_TILE - 1) / PEER_TILE;
    int tiles = tiles_x * ((s->height + PEER_TILE - 1) / PEER_TILE);
    int k;
    while ((k = atomic_fetch_add(w->next_tile, 1)) < tiles) {
        int x0 = (k % tiles_x) * PEER_TILE, y0 = (k / tiles_x) * PEER_TILE, x, y;
        int x1 = x0 + PEER_TILE < s->width ? x0 + PEER_TILE : s->width;
        int y1 = y0 + PEER_TILE < s->height ? y0 + PEER_TILE : s->height;
        for (y = y0; y < y1; y++)
            for (x = x0; x < x1; x++) {
                vec3 c = peer_trace_pixel(w->g, x, y, &w->st);
                float *px = &w->rgb[((size_t)y * (size_t)s->width + (size_t)x) * 3u];
                px[0] = (float)c.x;
                px[1] = (float)c.y;
                px[2] = (float)c.z;
            }
    }
    return NULL;
}

static int write_pfm(const char *path, const float *rgb, int w, int h)
{
    FILE *f = fopen(path, "wb");
    int y, ok;
    if (f == NULL) {
        fprintf(stderr, "peer_embree: cannot write %s.\n", path);
        return 4;
    }
    /* PFM: "PF", size, scale (negative: little-endian), rows bottom to top */
    ok = fprintf(f, "PF\n%d %d\n-1.0\n", w, h) > 0;
    for (y = h - 1; y >= 0 && ok; y--)
        ok = fwrite(&rgb[(size_t)y * (size_t)w * 3u], sizeof(float), (size_t)w * 3u, f) ==
             (size_t)w * 3u;
    if (fclose(f) != 0) ok = 0;
    if (!ok) fprintf(stderr, "peer_embree: writing %s failed.\n", path);
    return ok ? 0 : 4;
}

/* Runs the threads over the tiles; sums their counters into *st. */
static int render(const struct peer_geometry *g, int threads, float *rgb, struct peer_stats *st)
{
    struct worker *w = aligned_alloc(64, sizeof(struct worker) * (size_t)threads);
    pthread_t tid[PEER_MAX_THREADS];
    atomic_int next = 0;
    int k, started = 0;
    if (w == NULL) return 5;
    memset(w, 0, sizeof(struct worker) * (size_t)threads);
    for (k = 0; k < threads; k++) {
        w[k].g = g;
        w[k].rgb = rgb;
        w[k].next_tile = &next;
    }
    for (k = 1; k < threads; k++)
        if (pthread_create(&tid[k], NULL, render_tiles, &w[k]) == 0) started = k;
    render_tiles(&w[0]);
    for (k = 1; k <= started; k++) pthread_join(tid[k], NULL);
    memset(st, 0, sizeof *st);
    for (k = 0; k < threads; k++) {
        st->primary += w[k].st.primary;
        st->shadow += w[k].st.shadow;
        st->reflected += w[k].st.reflected;
        st->refracted += w[k].st.refracted;
        st->tir += w[k].st.tir;
        st->saved += w[k].st.saved;
        st->nonfinite += w[k].st.nonfinite;
    }
    free(w);
    return 0;
}

static int usage(void)
{
    fprintf(stderr, "usage: peer_embree SCENE [--variant user|builtin] [--threads N] "
                    "[--width W --height H] [--depth N] [--quality low|medium|high] "
                    "[-o OUT.pfm]\n       peer_embree SCENE --info\n");
    return 2;
}

static int parse_int(const char *v, int lo, int hi, int *out)
{
    char *end;
    long x = v ? strtol(v, &end, 10) : 0;
    if (v == NULL || *end != '\0' || x < lo || x > hi) return 0;
    *out = (int)x;
    return 1;
}

static int parse(int argc, char **argv, struct options *o)
{
    int i;
    memset(o, 0, sizeof *o);
    o->threads = 1;
    o->depth = -1;
    o->quality = PEER_QUALITY_HIGH;
    for (i = 1; i < argc; i++) {
        const char *a = argv[i], *v = i + 1 < argc ? argv[i + 1] : NULL;
        int ok = 1;
        if (a[0] != '-' && o->scene == NULL) { o->scene = a; continue; }
        if (!strcmp(a, "--info")) { o->info = 1; continue; }
        if (!strcmp(a, "--variant") && v)
            ok = (o->builtin = !strcmp(v, "builtin")) || !strcmp(v, "user");
        else if (!strcmp(a, "--threads")) ok = parse_int(v, 1, PEER_MAX_THREADS, &o->threads);
        else if (!strcmp(a, "--width")) ok = parse_int(v, 1, 1 << 16, &o->width);
        else if (!strcmp(a, "--height")) ok = parse_int(v, 1, 1 << 16, &o->height);
        else if (!strcmp(a, "--depth")) ok = parse_int(v, 0, 1000, &o->depth);
        else if (!strcmp(a, "-o") && v) o->out = v;
        else if (!strcmp(a, "--quality") && v)
            o->quality = !strcmp(v, "low") ? PEER_QUALITY_LOW
                         : !strcmp(v, "medium") ? PEER_QUALITY_MEDIUM : PEER_QUALITY_HIGH;
        else ok = 0;
        if (!ok) {
            fprintf(stderr, "peer_embree: bad argument '%s'.\n", a);
            return 0;
        }
        i++;
    }
    return o->scene != NULL;
}

static void print_line(const struct options *o, const struct peer_geometry *g,
                       const struct peer_stats *st, double trace_s)
{
    const struct peer_scene *s = g->model;
    unsigned long long rays = st->primary + st->shadow + st->reflected + st->refracted;
    printf("peer variant=%s threads=%d width=%d height=%d depth=%d objects=%d build_seconds=%.6f "
           "trace_seconds=%.6f primary=%llu shadow=%llu reflected=%llu refracted=%llu tir=%llu "
           "saved=%llu nonfinite=%llu rays=%llu mrays_per_s=%.3f\n",
           g->name, o->threads, s->width, s->height, s->max_depth, s->object_count,
           g->build_seconds, trace_s, (unsigned long long)st->primary,
           (unsigned long long)st->shadow, (unsigned long long)st->reflected,
           (unsigned long long)st->refracted, (unsigned long long)st->tir,
           (unsigned long long)st->saved, (unsigned long long)st->nonfinite, rays,
           trace_s > 0.0 ? 1e-6 * (double)rays / trace_s : 0.0);
}

int main(int argc, char **argv)
{
    struct options o;
    struct peer_scene s;
    struct peer_geometry g;
    struct peer_stats st;
    float *rgb;
    double t0, trace_s;
    int rc;
    if (!parse(argc, argv, &o)) return usage();
    memset(&s, 0, sizeof s);
    rc = peer_scene_load(o.scene, o.width, o.height, o.depth, &s);
    if (rc) return rc;
    if (o.info) {
        printf("%d %d %d\n", s.width, s.height, s.max_depth);
        peer_scene_free(&s);
        return 0;
    }
    if (s.filtered_shadows)
        fprintf(stderr, "peer_embree: note: %s asks for filtered shadows; the peer traces opaque "
                        "ones (the ray counts are the same).\n", o.scene);
    rc = o.builtin ? peer_builtin_create(&g, &s, o.quality, o.threads)
                   : peer_user_create(&g, &s, o.quality, o.threads);
    rgb = calloc((size_t)s.width * (size_t)s.height * 3u, sizeof(float));
    if (rc == 0 && rgb == NULL) rc = 5;
    if (rc == 0) {
        t0 = peer_seconds();
        rc = render(&g, o.threads, rgb, &st);
        trace_s = peer_seconds() - t0;
        if (rc == 0) print_line(&o, &g, &st, trace_s);
    }
    if (rc == 0 && o.out) rc = write_pfm(o.out, rgb, s.width, s.height);
    free(rgb);
    peer_geometry_destroy(&g);
    peer_scene_free(&s);
    return rc;
}
