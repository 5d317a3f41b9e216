// level @K@ of the unrolled recursion (course notes: trace -> trace1 -> trace2 ...):
// the tracer's trace() at depth @K@; its children are traced by trace@N@.
rvec3 trace@N@(rvec3 o, rvec3 d, Media media, real weight);

// trace_child: the adaptive threshold, the ray counts, non-finite colours to 0
rvec3 child@N@(rvec3 o, rvec3 d, Media media, real weight, bool refracted)
{
    real threshold = sc[GLINT_SC_THRESHOLD];
    if (threshold > real(0.0) && weight < threshold) return rvec3(real(0.0));
    g_count[refracted ? GLINT_GPU_COUNT_REFRACTED : GLINT_GPU_COUNT_REFLECTED]++;
    rvec3 c = trace@N@(o, d, media, weight);
    if (!finite3(c)) {
        g_count[GLINT_GPU_COUNT_NONFINITE]++;
        c = rvec3(real(0.0));
    }
    return c;
}

rvec3 trace@K@(rvec3 o, rvec3 d, Media media, real weight)
{
    Hit h;
    // find the nearest hit; escaping rays see the background
    if (!find_hit(o, d, real(0.0), GLINT_INF, h))
        return sc3(GLINT_SC_BACKGROUND) * segment_beer(media, GLINT_INF);
    Frame f = frame_at(h, o, d);
    real c_r, c_t;
    rvec3 color = hit_local(f, d, media, c_r, c_t);
    // the secondary rays (course notes' combination)
    if (c_r > real(0.0) || c_t > real(0.0)) {
        Branches br = branches_at(f, d, media, c_r, c_t);
        if (c_r > real(0.0))
            color = madd3(color, child@N@(br.r_o, br.r_d, media, weight * c_r, false), c_r);
        if (c_t > real(0.0))
            color = madd3(color, child@N@(br.t_o, br.t_d, br.t_media, weight * c_t, true), c_t);
    }
    // Beer: everything arriving along this segment crossed the medium for h.t
    return color * segment_beer(media, h.t);
}
