/* The committed povray_refs/NAME.pov must equal what the exporter writes now for
 * scenes/NAME.yaml (so a change of the mapping cannot slip in without
 * regenerating and reviewing the references), every scene must have its .pov
 * and .png, and every .pov must belong to a scene. */
#define _POSIX_C_SOURCE 200809L
#include <setjmp.h>
#include <stdarg.h>
#include <stddef.h>
#include <stdint.h>

#include <cmocka.h>
#include <glob.h>
#include <unistd.h>

#include "povray/export.h"
#include "refs_common.h"
#include "scene/scene.h"
#include "util/fileio.h"

static void test_committed_pov_is_current(void **state)
{
    struct refs_list list;
    int i, bad = 0;
    (void)state;
    assert_int_equal(refs_list_scenes(&list), 0);
    assert_true(list.count > 0);
    for (i = 0; i < list.count; i++) {
        char path[4400];
        struct glint_scene *s = NULL;
        struct glint_error err;
        char *want = NULL, *have = NULL;
        size_t want_len = 0, have_len = 0;
        snprintf(path, sizeof path, "%s/scenes/%s.yaml", list.root, list.name[i]);
        if (glint_scene_load(path, &s, &err) != GLINT_OK) {
            fprintf(stderr, "%s\n", err.message);
            bad++;
            continue;
        }
        assert_int_equal(glint_povray_export_string(s, &s->settings, &want, &want_len, NULL,
                                                    &err),
                         GLINT_OK);
        snprintf(path, sizeof path, "%s/povray_refs/%s.pov", list.root, list.name[i]);
        if (glint_fileio_read_all(path, &have, &have_len, &err) != GLINT_OK) {
            fprintf(stderr, "%s: missing; run scripts/regen-povray-refs.sh\n", path);
            bad++;
        } else if (have_len != want_len || memcmp(have, want, want_len) != 0) {
            /* leave the current output beside the test for `diff` */
            char cur[300];
            FILE *f;
            snprintf(cur, sizeof cur, "%s.pov.current", list.name[i]);
            f = fopen(cur, "w");
            if (f != NULL) {
                fwrite(want, 1, want_len, f);
                fclose(f);
            }
            fprintf(stderr, "%s differs from the exporter's output for scenes/%s.yaml (now: "
                            "%s); run scripts/regen-povray-refs.sh and review the diff\n",
                    path, list.name[i], cur);
            bad++;
        }
        snprintf(path, sizeof path, "%s/povray_refs/%s.png", list.root, list.name[i]);
        if (access(path, R_OK) != 0) {
            fprintf(stderr, "%s: missing POV-Ray render\n", path);
            bad++;
        }
        free(want);
        free(have);
        glint_scene_destroy(s);
    }
    assert_int_equal(bad, 0);
}

static void test_no_orphan_references(void **state)
{
    struct refs_list list;
    char pattern[4400];
    glob_t g;
    size_t i;
    int bad = 0;
    (void)state;
    assert_int_equal(refs_list_scenes(&list), 0);
    snprintf(pattern, sizeof pattern, "%s/povray_refs/*.pov", list.root);
    if (glob(pattern, 0, NULL, &g) != 0) return;
    for (i = 0; i < g.gl_pathc; i++) {
        char scene[4400];
        const char *b = strrchr(g.gl_pathv[i], '/') + 1;
        snprintf(scene, sizeof scene, "%s/scenes/%.*s.yaml", list.root,
                 (int)(strlen(b) - 4), b);
        if (access(scene, R_OK) != 0) {
            fprintf(stderr, "%s has no scene %s\n", g.gl_pathv[i], scene);
            bad++;
        }
    }
    globfree(&g);
    assert_int_equal(bad, 0);
}

int main(void)
{
    const struct CMUnitTest tests[] = {
        cmocka_unit_test(test_committed_pov_is_current),
        cmocka_unit_test(test_no_orphan_references),
    };
    return cmocka_run_group_tests(tests, NULL, NULL);
}
