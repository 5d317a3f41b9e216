// The iterative form: the same ray tree walked depth first with an explicit stack
// (what production GPU tracers do), so the code does not grow with the depth.
// The combination is linear: color(node) = B(t) (local + cR' child_r + cT' child_t),
// so every node adds throughput * B(t) * local to the pixel and hands its children
// throughput * B(t) * cR' (cT'). Depth first, at most one pending sibling per level
// waits on the stack: GLINT_GPU_MAX_DEPTH + 2 entries suffice.
struct Pending {
    rvec3 o, d, throughput;
    Media media;
    real weight;
    int depth;
    bool refracted;
};

Pending pending_stack[GLINT_GPU_MAX_DEPTH + 2];

rvec3 trace_iterative(rvec3 o0, rvec3 d0, Media media0)
{
    rvec3 pixel = rvec3(real(0.0));
    int top = 0;
    real threshold = sc[GLINT_SC_THRESHOLD];
    pending_stack[0].o = o0;
    pending_stack[0].d = d0;
    pending_stack[0].throughput = rvec3(real(1.0));
    pending_stack[0].media = media0;
    pending_stack[0].weight = real(1.0);
    pending_stack[0].depth = 0;
    pending_stack[0].refracted = false;
    top = 1;
    while (top > 0) {
        Pending e = pending_stack[--top];
        Hit h;
        if (e.depth > 0) {
            if (threshold > real(0.0) && e.weight < threshold) continue;
            g_count[e.refracted ? GLINT_GPU_COUNT_REFRACTED : GLINT_GPU_COUNT_REFLECTED]++;
        }
        if (!find_hit(e.o, e.d, real(0.0), GLINT_INF, h)) {
            pixel += e.throughput * sc3(GLINT_SC_BACKGROUND) * segment_beer(e.media, GLINT_INF);
            continue;
        }
        Frame f = frame_at(h, e.o, e.d);
        real c_r, c_t;
        rvec3 local = hit_local(f, e.d, e.media, c_r, c_t);
        rvec3 through = e.throughput * segment_beer(e.media, h.t);
        pixel += through * local;
        if (!(c_r > real(0.0) || c_t > real(0.0))) continue;
        if (e.depth >= GLINT_GPU_MAX_DEPTH) {
            g_count[GLINT_GPU_COUNT_DEPTH_LIMITED]++;
            continue;
        }
        Branches br = branches_at(f, e.d, e.media, c_r, c_t);
        // refraction pushed first so the reflection is traced first, as the recursion does
        if (c_t > real(0.0)) {
            pending_stack[top].o = br.t_o;
            pending_stack[top].d = br.t_d;
            pending_stack[top].throughput = through * c_t;
            pending_stack[top].media = br.t_media;
            pending_stack[top].weight = e.weight * c_t;
            pending_stack[top].depth = e.depth + 1;
            pending_stack[top].refracted = true;
            top++;
        }
        if (c_r > real(0.0)) {
            pending_stack[top].o = br.r_o;
            pending_stack[top].d = br.r_d;
            pending_stack[top].throughput = through * c_r;
            pending_stack[top].media = e.media;
            pending_stack[top].weight = e.weight * c_r;
            pending_stack[top].depth = e.depth + 1;
            pending_stack[top].refracted = false;
            top++;
        }
    }
    return pixel;
}
