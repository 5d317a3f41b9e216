// One invocation per pixel of the dispatch: the pixel centre's primary ray, the
// colour as float RGB, the ray counts added once to the counters.
void main()
{
    ivec2 px = ivec2(gl_GlobalInvocationID.xy) + glint_origin;
    int width = sci(GLINT_SC_WIDTH), height = sci(GLINT_SC_HEIGHT);
    if (px.x >= width || px.y >= height) return;
    for (int k = 0; k < GLINT_GPU_COUNTER_COUNT; k++) g_count[k] = 0u;
    rvec3 d = camera_ray(px.x, px.y, real(0.5), real(0.5));
    g_count[GLINT_GPU_COUNT_PRIMARY]++;
    rvec3 c = GLINT_TRACE_ENTRY(sc3(GLINT_SC_CAM_ORIGIN), d, camera_media());
    if (!finite3(c)) {
        g_count[GLINT_GPU_COUNT_NONFINITE]++;
        c = rvec3(real(0.0));
    }
    int i = 3 * (px.y * width + px.x);
    img[i] = float(c.x);
    img[i + 1] = float(c.y);
    img[i + 2] = float(c.z);
    for (int k = 0; k < GLINT_GPU_COUNTER_COUNT; k++)
        if (g_count[k] != 0u) atomicAdd(counters[k], g_count[k]);
}
