/* glint-povray-refgen: regenerates the POV-Ray references of povray_refs/.
 * usage: glint-povray-refgen OUT_DIR SCENE.yaml...
 * For each scene NAME.yaml: OUT_DIR/NAME.pov (the exporter's output),
 * OUT_DIR/NAME.png (POV-Ray's 16-bit linear render at the scene's own size),
 * and one entry of OUT_DIR/manifest.json (POV-Ray version, command line,
 * resolution, times, ray statistics, deviations). Run through
 * scripts/regen-povray-refs.sh; the diff is reviewed before committing. */
#define _POSIX_C_SOURCE 200809L
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

#include "image/image_io.h"
#include "povray/export.h"
#include "povray/run.h"
#include "scene/scene.h"
#include "util/fileio.h"

/* POV-Ray threads for the references: its pixels do not depend on the count
 * (POVRAY_FACTS 9); 2 keeps the recorded times comparable between runs. */
#define REFGEN_THREADS 2

static void json_string(FILE *f, const char *s)
{
    fputc('"', f);
    for (; *s; s++) {
        if (*s == '"' || *s == '\\') fprintf(f, "\\%c", *s);
        else if (*s == '\n') fputs("\\n", f);
        else if ((unsigned char)*s < 0x20) fprintf(f, "\\u%04x", (unsigned char)*s);
        else fputc(*s, f);
    }
    fputc('"', f);
}

static void base_name(const char *path, char *name, size_t size)
{
    const char *b = strrchr(path, '/');
    const char *dot;
    b = b ? b + 1 : path;
    dot = strrchr(b, '.');
    snprintf(name, size, "%.*s", (int)(dot ? (size_t)(dot - b) : strlen(b)), b);
}

/* 1 if the images at a and b decode to the same pixels. POV-Ray's PNGs differ
 * byte-wise on every run (tIME and tEXt chunks), so the bytes cannot tell. */
static int same_pixels(const char *a, const char *b)
{
    struct glint_image ia = {0}, ib = {0};
    struct glint_error err;
    int same = 0;
    if (glint_image_read(a, &ia, &err) == GLINT_OK && glint_image_read(b, &ib, &err) == GLINT_OK)
        same = ia.width == ib.width && ia.height == ib.height &&
               memcmp(ia.rgb, ib.rgb, (size_t)ia.width * (size_t)ia.height * 3 * sizeof(float)) == 0;
    free(ia.rgb);
    free(ib.rgb);
    return same;
}

static int copy_file(const char *from, const char *to)
{
    char *data = NULL;
    size_t len = 0;
    struct glint_error err;
    if (glint_fileio_read_all(from, &data, &len, &err) != GLINT_OK ||
        glint_fileio_write_atomic(to, data, len, &err) != GLINT_OK) {
        fprintf(stderr, "glint-povray-refgen: %s\n", err.message);
        free(data);
        return -1;
    }
    free(data);
    return 0;
}

int main(int argc, char **argv)
{
    const char *out_dir;
    char path[GLINT_PATH_MAX + 300], tmp[GLINT_PATH_MAX + 300];
    FILE *man;
    int i, failures = 0, first = 1;
    if (argc < 3) {
        fprintf(stderr, "usage: glint-povray-refgen OUT_DIR SCENE.yaml...\n");
        return 2;
    }
    out_dir = argv[1];
    snprintf(path, sizeof path, "%s/manifest.json", out_dir);
    snprintf(tmp, sizeof tmp, "%s/.manifest.json.tmp", out_dir);
    man = fopen(tmp, "w");
    if (man == NULL) {
        perror(tmp);
        return 4;
    }
    fprintf(man, "{\n  \"generator\": \"scripts/regen-povray-refs.sh\",\n"
                 "  \"format\": \"16-bit PNG of linear values (assumed_gamma 1.0, "
                 "File_Gamma=1.0); code/65535 = POV-Ray's value clamped to [0,1]\",\n"
                 "  \"scenes\": [\n");
    for (i = 2; i < argc; i++) {
        struct glint_scene *scene = NULL;
        struct glint_error err;
        struct glint_povray_deviations dev;
        struct glint_povray_run run;
        struct glint_povray_run_options opt;
        char name[256], *text = NULL;
        size_t len = 0;
        int k;
        base_name(argv[i], name, sizeof name);
        if (glint_scene_load(argv[i], &scene, &err) != GLINT_OK ||
            glint_povray_export_string(scene, &scene->settings, &text, &len, &dev, &err) !=
                GLINT_OK) {
            fprintf(stderr, "glint-povray-refgen: %s\n", err.message);
            glint_scene_destroy(scene);
            failures++;
            continue;
        }
        snprintf(path, sizeof path, "%s/%s.pov", out_dir, name);
        if (glint_fileio_write_atomic(path, text, len, &err) != GLINT_OK) {
            fprintf(stderr, "glint-povray-refgen: %s\n", err.message);
            failures++;
        }
        glint_povray_run_options_init(&opt, scene->settings.width, scene->settings.height);
        opt.threads = REFGEN_THREADS;
        if (glint_povray_run_sdl(text, len, &opt, &run, &err) != GLINT_OK) {
            fprintf(stderr, "glint-povray-refgen: %s: %s\n", argv[i], err.message);
            free(text);
            glint_scene_destroy(scene);
            failures++;
            continue;
        }
        snprintf(path, sizeof path, "%s/%s.png", out_dir, name);
        /* keep the committed file when no pixel changed, so the diff shows only
         * real changes */
        if (!same_pixels(run.image_path, path) && copy_file(run.image_path, path) != 0)
            failures++;
        fprintf(stderr, "glint-povray-refgen: %s: %dx%d, %.3f s trace, %llu rays, %d deviations\n",
                name, scene->settings.width, scene->settings.height, run.stats.trace_seconds,
                (unsigned long long)run.stats.rays, dev.count);

        fprintf(man, "%s    {\n      \"scene\": ", first ? "" : ",\n");
        first = 0;
        snprintf(path, sizeof path, "scenes/%s.yaml", name);
        json_string(man, path);
        fprintf(man, ",\n      \"pov\": \"povray_refs/%s.pov\",\n      \"image\": "
                     "\"povray_refs/%s.png\",\n", name, name);
        fprintf(man, "      \"povray_version\": ");
        json_string(man, run.version);
        fprintf(man, ",\n      \"command\": ");
        {
            char cmd[1200];
            /* the run used scene.pov/scene.png in a temporary directory */
            snprintf(cmd, sizeof cmd, "%s (cwd: a temporary directory holding scene.pov)",
                     run.command);
            json_string(man, cmd);
        }
        fprintf(man,
                ",\n      \"width\": %d,\n      \"height\": %d,\n"
                "      \"max_trace_level\": %d,\n"
                "      \"parse_seconds\": %.17g,\n      \"render_seconds\": %.17g,\n"
                "      \"wall_seconds\": %.17g,\n",
                scene->settings.width, scene->settings.height, scene->settings.max_depth + 1,
                run.stats.parse_seconds, run.stats.trace_seconds, run.stats.wall_seconds);
        fprintf(man,
                "      \"stats\": {\"pixels\": %llu, \"rays\": %llu, \"saved\": %llu, "
                "\"max_level\": %d, \"max_level_limit\": %d, \"shadow_tests\": %llu, "
                "\"shadow_succeeded\": %llu, \"reflected\": %llu, \"refracted\": %llu, "
                "\"transmitted\": %llu},\n",
                (unsigned long long)run.stats.pixels, (unsigned long long)run.stats.rays,
                (unsigned long long)run.stats.saved, run.stats.max_level,
                run.stats.max_level_limit, (unsigned long long)run.stats.shadow_tests,
                (unsigned long long)run.stats.shadow_succeeded,
                (unsigned long long)run.stats.reflected,
                (unsigned long long)run.stats.refracted,
                (unsigned long long)run.stats.transmitted);
        fprintf(man, "      \"deviations\": [");
        for (k = 0; k < dev.count; k++) {
            fprintf(man, "%s\n        {\"id\": ", k ? "," : "");
            json_string(man, dev.items[k].id);
            fprintf(man, ", \"severity\": \"%s\", \"object\": %d, \"text\": ",
                    dev.items[k].severity == GLINT_POVRAY_APPROX ? "approx" : "note",
                    dev.items[k].object);
            json_string(man, dev.items[k].text);
            fprintf(man, "}");
        }
        fprintf(man, "%s]\n    }", dev.count ? "\n      " : "");
        glint_povray_run_cleanup(&run);
        free(text);
        glint_scene_destroy(scene);
    }
    fprintf(man, "\n  ]\n}\n");
    if (fclose(man) != 0) {
        perror(tmp);
        return 4;
    }
    snprintf(path, sizeof path, "%s/manifest.json", out_dir);
    if (rename(tmp, path) != 0) {
        perror(path);
        return 4;
    }
    return failures ? 1 : 0;
}
