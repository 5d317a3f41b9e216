// the last level of the unrolled recursion (depth @K@, the maximum): local shading
// only; the branches it would have traced are counted as cut by the depth limit.
rvec3 trace@K@(rvec3 o, rvec3 d, Media media, real weight)
{
    Hit h;
    if (!find_hit(o, d, real(0.0), GLINT_INF, h))
        return sc3(GLINT_SC_BACKGROUND) * segment_beer(media, GLINT_INF);
    Frame f = frame_at(h, o, d);
    real c_r, c_t;
    rvec3 color = hit_local(f, d, media, c_r, c_t);
    if (c_r > real(0.0) || c_t > real(0.0)) g_count[GLINT_GPU_COUNT_DEPTH_LIMITED]++;
    return color * segment_beer(media, h.t);
}
