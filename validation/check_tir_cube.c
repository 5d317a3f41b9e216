/* glint validation, experiment 6: total internal reflection in a glass cube,
 * measured through the tracer.
 *
 * scenes/glass-cube.yaml: a cube of index 1.5 turned 30 deg about the vertical.
 * For every pixel whose camera ray enters the cube, the tracer's ray tree says
 * whether the refracted ray meets total internal reflection at the first face
 * it reaches from inside. The prediction is made here, independently of the
 * tracer's geometry and optics, in long double from that ray's own origin and
 * direction: the entry face by the slab test in the cube's frame, the refracted
 * direction by the vector form of Snell's law, the face it reaches next, and
 * TIR exactly when n sin(theta) > 1 there (theta_c = asin(1/n) = 41.81 deg).
 * The cube rests 0.01 deep in the floor plane y = 0, so the prediction also
 * knows the floor: a ray meeting the cube below y = 0 meets the floor first,
 * and a refracted ray reaching y = 0 before a face sees the floor inside the
 * glass (no face, no TIR decision).
 * Rays within GLINT_TIR_MARGIN of the critical angle or of an edge are left
 * out (counted): there the double-precision trace may fairly decide either way. */
#include <math.h>
#include <stdio.h>
#include <string.h>

#include "checker.h"
#include "glint/scene.h"
#include "render/tracer.h"
#include "scene/scene.h"

#ifndef GLINT_SOURCE_DIR
#define GLINT_SOURCE_DIR "."
#endif

/* The cube as scenes/glass-cube.yaml defines it: box min/max, index, turn. */
static const long double cube_lo[3] = {-1.0L, -0.01L, -1.0L};
static const long double cube_hi[3] = {1.0L, 1.99L, 1.0L};
#define CUBE_N 1.5L
#define CUBE_TURN_DEG 30.0L
#define CUBE_OBJECT 1 /* its index in the scene's objects */

/* A ray this close (in sin theta, or in distance from an edge, in scene units
 * ~1) to the critical angle or to a cube edge is not judged: the trace rounds
 * hit points and directions by ~1e-15 relative and offsets its origins by
 * ~1e-13, so 1e-9 leaves a margin of 1e4 over what could flip its decision. */
#define GLINT_TIR_MARGIN 1e-9L

/* Rendered at this size (a quarter of the scene's own: 76,800 rays). */
#define TIR_W 320
#define TIR_H 240

struct tir_prediction {
    bool enters, judged;
    int tir; /* 1 TIR, 0 refracted out, -1 the floor first */
};

/* World to the cube's frame: the inverse of the turn about y (Ry(a) takes z
 * towards x, geom/transform.h), i.e. Ry(-a). */
static void to_cube(const long double w[3], long double out[3])
{
    long double a = CUBE_TURN_DEG * 3.141592653589793238462643383279503L / 180.0L;
    long double c = cosl(a), s = sinl(a);
    out[0] = c * w[0] - s * w[2];
    out[1] = w[1];
    out[2] = s * w[0] + c * w[2];
}

/* Slab test: entry t and axis of the entry face; false on a miss. */
static bool cube_entry(const long double o[3], const long double d[3], long double *t_in,
                       int *axis, long double *edge)
{
    long double near = -INFINITY, far = INFINITY, second = -INFINITY;
    int a;
    for (a = 0; a < 3; a++) {
        long double t1 = (cube_lo[a] - o[a]) / d[a], t2 = (cube_hi[a] - o[a]) / d[a];
        long double lo = fminl(t1, t2), hi = fmaxl(t1, t2);
        if (lo > near) {
            second = near;
            near = lo;
            *axis = a;
        } else if (lo > second) {
            second = lo;
        }
        if (hi < far) far = hi;
    }
    *t_in = near;
    *edge = fminl(near - second, far - near); /* how close to another face's plane */
    return near < far && near > 0.0L;
}

static struct tir_prediction predict(glint_vec3 ow, glint_vec3 dw)
{
    struct tir_prediction p = {false, true, 0};
    long double o[3], d[3], w[3], t_in, edge, cos_i, k, eta = 1.0L / CUBE_N, t[3], x[3];
    long double exit_t = INFINITY, exit_second = INFINITY, sin_exit;
    int axis, a, exit_axis = 0;
    w[0] = ow.x, w[1] = ow.y, w[2] = ow.z;
    to_cube(w, o);
    w[0] = dw.x, w[1] = dw.y, w[2] = dw.z;
    to_cube(w, d);
    if (!cube_entry(o, d, &t_in, &axis, &edge)) return p;
    if (o[1] + t_in * d[1] < 0.0L) return p; /* below the floor: the floor is met first */
    p.enters = true;
    p.judged = edge * fabsl(d[axis]) > GLINT_TIR_MARGIN;
    /* Snell, vector form, with the outward normal of the entry face */
    cos_i = fabsl(d[axis]);
    k = 1.0L - eta * eta * (1.0L - cos_i * cos_i);
    for (a = 0; a < 3; a++) t[a] = eta * d[a];
    t[axis] = (d[axis] > 0 ? 1.0L : -1.0L) * sqrtl(k);
    for (a = 0; a < 3; a++) x[a] = o[a] + t_in * d[a];
    /* the first face the refracted ray reaches from inside */
    for (a = 0; a < 3; a++) {
        long double tt;
        if (t[a] == 0.0L) continue;
        tt = ((t[a] > 0 ? cube_hi[a] : cube_lo[a]) - x[a]) / t[a];
        if (a == axis && tt <= 0.0L) continue;
        if (tt < exit_t) {
            exit_second = exit_t;
            exit_t = tt;
            exit_axis = a;
        } else if (tt < exit_second) {
            exit_second = tt;
        }
    }
    if (t[1] < 0.0L) { /* the floor plane y = 0, inside the glass */
        long double t_floor = -x[1] / t[1];
        if (fabsl(t_floor - exit_t) < GLINT_TIR_MARGIN) p.judged = false;
        if (t_floor < exit_t) {
            p.tir = -1;
            return p;
        }
    }
    sin_exit = sqrtl(1.0L - t[exit_axis] * t[exit_axis]);
    p.tir = CUBE_N * sin_exit > 1.0L;
    if (fabsl(CUBE_N * sin_exit - 1.0L) < GLINT_TIR_MARGIN ||
        (exit_second - exit_t) < GLINT_TIR_MARGIN)
        p.judged = false;
    return p;
}

/* The tracer's decision: node 0 enters the cube, and its refracted child hits
 * the cube from inside with or without TIR. */
static int traced_tir(const struct glint_raytree *tree, bool *enters)
{
    const struct glint_raytree_node *n0 = &tree->nodes[0];
    int k;
    *enters = tree->count > 0 && n0->hit && n0->object == CUBE_OBJECT && n0->entering;
    if (!*enters) return -1;
    for (k = 1; k < tree->count; k++) {
        const struct glint_raytree_node *c = &tree->nodes[k];
        if (c->parent == 0 && c->kind == GLINT_RAY_REFRACTED)
            return c->hit && c->object == CUBE_OBJECT && !c->entering ? c->tir : -1;
    }
    return -1;
}

int glint_val_check_tir_cube(const struct glint_optics_impl *impl, struct glint_val_table *t,
                             const struct glint_val_opts *o)
{
    static struct glint_raytree_node nodes[1 << 12];
    struct glint_raytree tree = {.nodes = nodes, .capacity = (int)(sizeof nodes / sizeof nodes[0])};
    struct glint_scene *s = NULL;
    struct glint_tracer tr;
    struct glint_trace_ctx ctx;
    struct glint_error err;
    int wrong, enter, tir_count, skipped, i, j;
    long tir_seen = 0, judged = 0, left_out = 0;
    (void)impl;
    wrong = glint_val_row_add(t, "TIR decision against the prediction (mismatches)", "count",
                              GLINT_VAL_AT_MOST, 0, 0);
    enter = glint_val_row_add(t, "rays entering the cube, traced vs predicted (mismatches)",
                              "count", GLINT_VAL_AT_MOST, 0, 0);
    tir_count = glint_val_row_add(t, "judged pixels with TIR", "pixels", GLINT_VAL_INFO, 0, 0);
    skipped = glint_val_row_add(t, "pixels left out (near critical or an edge)", "pixels",
                                GLINT_VAL_INFO, 0, 0);
    if (o->csv) fprintf(o->csv, "x,y,traced_tir,predicted_tir\n");
    if (glint_scene_load(GLINT_SOURCE_DIR "/scenes/glass-cube.yaml", &s, &err) != GLINT_OK) {
        glint_val_row_note(t, wrong, 1, "%s", err.message);
        return glint_val_table_failures(t);
    }
    s->settings.width = TIR_W;
    s->settings.height = TIR_H;
    if (glint_tracer_init(&tr, s, &s->settings, glint_effects_analyze(s, &s->settings),
                          GLINT_TRACER_ACCEL_AUTO, &err) != GLINT_OK) {
        glint_val_row_note(t, wrong, 1, "%s", err.message);
        glint_scene_destroy(s);
        return glint_val_table_failures(t);
    }
    for (j = 0; j < TIR_H; j++) {
        for (i = 0; i < TIR_W; i++) {
            struct tir_prediction p;
            bool enters;
            int got;
            memset(&ctx, 0, sizeof ctx);
            tree.count = tree.truncated = 0;
            ctx.tree = &tree;
            (void)glint_tracer_pixel_sample(&tr, &ctx, i, j, 0.5, 0.5);
            got = traced_tir(&tree, &enters);
            p = predict(nodes[0].origin, nodes[0].dir);
            if (!p.judged) {
                left_out++;
                continue;
            }
            glint_val_row_note(t, enter, enters != p.enters, "pixel %d,%d", i, j);
            if (!p.enters || !enters) continue;
            judged++;
            tir_seen += p.tir == 1;
            glint_val_row_note(t, wrong, got != p.tir, "pixel %d,%d: traced %d, predicted %d", i,
                               j, got, p.tir);
            if (o->csv) fprintf(o->csv, "%d,%d,%d,%d\n", i, j, got, p.tir);
        }
    }
    glint_tracer_destroy(&tr);
    glint_scene_destroy(s);
    glint_val_row_note(t, tir_count, (double)tir_seen, "of %ld judged", judged);
    glint_val_row_note(t, skipped, (double)left_out, "of %d", TIR_W * TIR_H);
    /* a prediction that never says TIR would agree with a tracer that never does */
    if (tir_seen == 0) glint_val_row_note(t, wrong, 1, "no pixel meets TIR: the check is empty");
    return glint_val_table_failures(t);
}
