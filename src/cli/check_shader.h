/* glint check-shader: a user's GLSL ray tracer against the C tracer, scene by
 * scene (cmd_check_shader.c drives it; docs/glsl.md, "Checking your own shader").
 * This header holds what the driver, the attribution (check_shader_attr.c) and the
 * report (check_shader_report.c) share. */
#ifndef GLINT_CLI_CHECK_SHADER_H
#define GLINT_CLI_CHECK_SHADER_H

#include "image/compare.h"
#include "render/effects_mask.h"
#include "study/attribution.h"
#include "util/error.h"
#include "util/fileio.h"
#include "util/image.h"

enum glint_check_outcome { GLINT_CHECK_PASS, GLINT_CHECK_FAIL, GLINT_CHECK_TIMEOUT };

struct glint_check_scene {
    char name[128];
    char path[GLINT_PATH_MAX];
    enum glint_check_outcome outcome;
    struct glint_compare_result cmp;
    double measured_percent;  /* the correct port's share over GLINT_ATTRIBUTION_DIFF (table) */
    double threshold_percent; /* the share allowed */
    int in_table;             /* 0: a scene without a measured threshold */
    struct glint_attribution attr;
    double c_seconds, glsl_seconds;
    char message[512];        /* the timeout's message */
};

/* The scene's threshold (percent of pixels over GLINT_ATTRIBUTION_DIFF) from the table of
 * measured errors (check_shader_attr.c) into s: measured, allowed, in_table. */
void glint_check_threshold(struct glint_check_scene *s);

/* OUT/summary.json and OUT/index.html for the scenes checked. */
struct glint_check_run {
    const char *user_path, *out_dir;
    int width, height, depth;
    double timeout_s;
    const struct glint_check_scene *scenes;
    int count;
};
glint_status glint_check_write_report(const struct glint_check_run *run, struct glint_error *err);

#endif
