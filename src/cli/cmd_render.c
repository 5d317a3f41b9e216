/* glint render SCENE [-o OUT.exr] [-o OUT.png] ...: the main renderer command. */
#define _POSIX_C_SOURCE 200809L
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

#include "cli/args.h"
#include "cli/commands.h"
#include "cli/common.h"
#include "image/image_io.h"
#include "image/image_loader.h"
#include "render/render.h"
#include "scene/effects.h"
#include "util/fileio.h"

#define GLINT_RENDER_MAX_OUTPUTS 8

static void help(FILE *out)
{
    fprintf(out,
            "usage: glint render SCENE [-o OUT.exr] [-o OUT.png] [--width W --height H]\n"
            "                    [--depth N] [--threshold T] [--spp N] [--threads N]\n"
            "                    [--stats] [--quiet] [--all-effects]\n\n"
            "Renders SCENE (YAML). Outputs by extension: .exr is scene-linear float with the\n"
            "scene, settings and ray statistics as metadata; .png is display-referred sRGB\n"
            "through OpenColorIO ($OCIO or the config in ocio/). Without -o, writes\n"
            "SCENE-NAME.png in the current directory. Outputs are written to a temporary\n"
            "file and renamed, so a failed run never damages an existing file.\n\n"
            "  --depth N       recursion depth (scene render.max_depth)\n"
            "  --threshold T   adaptive termination: skip branches weighing less than T\n"
            "  --spp N         samples per pixel (stratified, fixed seed)\n"
            "  --threads N     worker threads (default: all CPUs); the image is identical\n"
            "  --stats         print ray statistics (like POV-Ray's render statistics)\n"
            "  --all-effects   trace with every effect enabled (for checking the analysis)\n"
            "  --quiet         no progress bar\n");
}

static void effects_string(unsigned e, char *buf, size_t size)
{
    int k;
    size_t used = 0;
    buf[0] = '\0';
    for (k = 0; k < GLINT_EFFECT_COUNT; k++) {
        if (!(e & (1u << k))) continue;
        used += (size_t)snprintf(buf + used, used < size ? size - used : 0, "%s%s",
                                 used ? "," : "", glint_effect_name(1u << k));
    }
}

static void print_stats(FILE *out, const struct glint_stats *st, const struct glint_render_settings *s)
{
    char eff[256];
    uint64_t total = st->primary + st->shadow + st->reflected + st->refracted;
    effects_string(st->effects, eff, sizeof eff);
    fprintf(out,
            "Render statistics\n"
            "  Image             %d x %d, %d spp, depth %d, threshold %g\n"
            "  Effects           %s\n"
            "  Primary rays      %llu\n"
            "  Shadow rays       %llu\n"
            "  Reflected rays    %llu\n"
            "  Refracted rays    %llu\n"
            "  Total int. refl.  %llu\n"
            "  Rays saved        %llu (adaptive threshold)\n"
            "  Depth-limited     %llu\n"
            "  Fresnel evals     %llu\n"
            "  Beer evals        %llu\n"
            "  Medium stack ops  %llu\n"
            "  Non-finite values %llu\n"
            "  Total rays        %llu\n"
            "  Max depth reached %d of %d\n"
            "  Trace time        %.3f s (%.2f Mrays/s)\n",
            s->width, s->height, s->spp, s->max_depth, s->threshold, eff,
            (unsigned long long)st->primary, (unsigned long long)st->shadow,
            (unsigned long long)st->reflected, (unsigned long long)st->refracted,
            (unsigned long long)st->tir, (unsigned long long)st->saved,
            (unsigned long long)st->depth_limited, (unsigned long long)st->fresnel_evals,
            (unsigned long long)st->beer_evals, (unsigned long long)st->medium_ops,
            (unsigned long long)st->nonfinite, (unsigned long long)total, st->max_depth_reached,
            s->max_depth, st->seconds, st->seconds > 0 ? (double)total / st->seconds * 1e-6 : 0.0);
}

int glint_cmd_render(int argc, char **argv)
{
    struct glint_cli_overrides ov;
    struct glint_render_options opt;
    struct glint_scene *scene = NULL;
    struct glint_image img = {0};
    struct glint_stats stats;
    struct glint_error err;
    const char *path = NULL, *outputs[GLINT_RENDER_MAX_OUTPUTS];
    char default_out[GLINT_PATH_MAX];
    int n_out = 0, threads = 0, want_stats = 0, quiet = 0, all_effects = 0, i, rc = 0;
    glint_status st;

    glint_cli_overrides_init(&ov);
    for (i = 1; i < argc; i++) {
        int r;
        const char *v;
        if (glint_args_is_help(argv[i])) {
            help(stdout);
            return 0;
        }
        r = glint_cli_parse_override(argc, argv, &i, &ov);
        if (r < 0) return 2;
        if (r > 0) continue;
        if (!strcmp(argv[i], "-o")) {
            if (!(v = glint_args_value(argc, argv, &i))) return 2;
            if (n_out == GLINT_RENDER_MAX_OUTPUTS) {
                fprintf(stderr, "glint: at most %d outputs (-o).\n", GLINT_RENDER_MAX_OUTPUTS);
                return 2;
            }
            outputs[n_out++] = v;
        } else if (!strcmp(argv[i], "--threads")) {
            if (!(v = glint_args_value(argc, argv, &i))) return 2;
            if (glint_args_int("--threads", v, 1, 256, &threads)) return 2;
        } else if (!strcmp(argv[i], "--stats")) {
            want_stats = 1;
        } else if (!strcmp(argv[i], "--quiet")) {
            quiet = 1;
        } else if (!strcmp(argv[i], "--all-effects")) {
            all_effects = 1;
        } else if (argv[i][0] == '-' || path) {
            fprintf(stderr, "glint: render: unexpected argument '%s'.\n", argv[i]);
            help(stderr);
            return 2;
        } else {
            path = argv[i];
        }
    }
    if (!path) {
        fprintf(stderr, "glint: render needs a SCENE file.\n");
        help(stderr);
        return 2;
    }
    if (n_out == 0) {
        const char *base = strrchr(path, '/');
        const char *dot;
        base = base ? base + 1 : path;
        dot = strrchr(base, '.');
        snprintf(default_out, sizeof default_out, "%.*s.png",
                 (int)(dot ? (size_t)(dot - base) : strlen(base)), base);
        outputs[n_out++] = default_out;
    }

    /* check every output before spending time on the render */
    glint_error_clear(&err);
    for (i = 0; i < n_out; i++) {
        char ext[16];
        glint_fileio_extension(outputs[i], ext, sizeof ext);
        if (strcmp(ext, "exr") && strcmp(ext, "png")) {
            fprintf(stderr, "glint: %s: unknown output format; use .exr or .png.\n", outputs[i]);
            return 2;
        }
        if (glint_fileio_check_writable(outputs[i], &err) != GLINT_OK) {
            fprintf(stderr, "glint: %s\n", err.message);
            return 4;
        }
    }

    rc = glint_cli_load_scene(path, &scene);
    if (rc) return rc;
    /* OpenImageIO's start-up (~0.4 s of dynamic loading) overlaps with the trace */
    glint_image_preload();
    glint_render_options_init(&opt, scene);
    glint_cli_apply_overrides(scene, &ov, &opt.settings);
    opt.threads = threads;
    opt.progress = !quiet;
    opt.force_all_effects = all_effects;
    st = glint_render(scene, &opt, &img, &stats, &err);
    if (st != GLINT_OK) {
        fprintf(stderr, "glint: %s: %s\n", path, err.message);
        glint_scene_destroy(scene);
        return (int)st;
    }

    {
        char settings[512], stats_txt[1024], eff[256], size_txt[64];
        struct glint_image_attr attrs[5];
        const struct glint_render_settings *s = &opt.settings;
        effects_string(stats.effects, eff, sizeof eff);
        snprintf(size_txt, sizeof size_txt, "%dx%d", s->width, s->height);
        snprintf(settings, sizeof settings,
                 "width=%d height=%d max_depth=%d threshold=%.17g spp=%d shadows=%s offset=%s "
                 "offset_eps=%.17g",
                 s->width, s->height, s->max_depth, s->threshold, s->spp,
                 s->shadows == GLINT_SHADOW_OPAQUE ? "opaque" : "filtered",
                 s->offset == GLINT_OFFSET_FIXED ? "fixed" : "scaled", s->offset_eps);
        snprintf(stats_txt, sizeof stats_txt,
                 "primary=%llu shadow=%llu reflected=%llu refracted=%llu tir=%llu saved=%llu "
                 "nonfinite=%llu max_depth_reached=%d seconds=%.6f",
                 (unsigned long long)stats.primary, (unsigned long long)stats.shadow,
                 (unsigned long long)stats.reflected, (unsigned long long)stats.refracted,
                 (unsigned long long)stats.tir, (unsigned long long)stats.saved,
                 (unsigned long long)stats.nonfinite, stats.max_depth_reached, stats.seconds);
        attrs[0].name = "glint:scene";
        attrs[0].value = path;
        attrs[1].name = "glint:settings";
        attrs[1].value = settings;
        attrs[2].name = "glint:stats";
        attrs[2].value = stats_txt;
        attrs[3].name = "glint:effects";
        attrs[3].value = eff;
        attrs[4].name = "glint:version";
        attrs[4].value = GLINT_VERSION;
        (void)size_txt;
        /* every output is written to a temporary file beside it first, and renamed
         * into place only when all of them were written: a failure at the second -o
         * must not leave the first one replaced by this (failed) run */
        char staged[GLINT_RENDER_MAX_OUTPUTS][GLINT_PATH_MAX + 64];
        int n_staged = 0;
        for (i = 0; i < n_out && rc == 0; i++) {
            st = glint_fileio_temp_path(outputs[i], staged[i], sizeof staged[i], &err);
            if (st == GLINT_OK) st = glint_image_write(staged[i], &img, attrs, 5, &err);
            if (st != GLINT_OK) {
                fprintf(stderr, "glint: cannot write %s: %s\n", outputs[i], err.message);
                rc = (int)st;
            } else {
                n_staged++;
            }
        }
        for (i = 0; i < n_staged; i++) {
            if (rc != 0) {
                remove(staged[i]);
            } else if (glint_fileio_commit(staged[i], outputs[i], &err) != GLINT_OK) {
                fprintf(stderr, "glint: %s\n", err.message);
                rc = 4;
            }
        }
    }
    if (want_stats) print_stats(stdout, &stats, &opt.settings);
    glint_image_destroy(&img);
    glint_scene_destroy(scene);
    return rc;
}
