/* glint test helpers for image files: image_files.h. */
#define _POSIX_C_SOURCE 200809L
#include <setjmp.h>
#include <stdarg.h>
#include <stddef.h>
#include <stdint.h>
#include <cmocka.h>

#include <stdio.h>
#include <stdlib.h>
#include <string.h>

#include "image_files.h"

static char g_dir[256];

int glint_test_dir_setup(void **state)
{
    (void)state;
    unsetenv("OCIO");
    snprintf(g_dir, sizeof g_dir, "/tmp/glint_image_test_XXXXXX");
    return mkdtemp(g_dir) == NULL ? -1 : 0;
}

int glint_test_dir_teardown(void **state)
{
    char cmd[512];
    (void)state;
    snprintf(cmd, sizeof cmd, "rm -rf '%s'", g_dir);
    return system(cmd) == 0 ? 0 : -1;
}

const char *glint_test_dir(void)
{
    return g_dir;
}

void glint_test_path(char *out, size_t size, const char *name)
{
    snprintf(out, size, "%s/%s", g_dir, name);
}

uint64_t glint_test_file_hash(const char *path)
{
    FILE *f = fopen(path, "rb");
    uint64_t h = 1469598103934665603ull;
    int c;
    if (f == NULL) return 0;
    while ((c = fgetc(f)) != EOF) {
        h ^= (uint64_t)(unsigned char)c;
        h *= 1099511628211ull;
    }
    fclose(f);
    return h;
}

int glint_test_command_output(const char *cmd, char *out, size_t size)
{
    FILE *p = popen(cmd, "r");
    size_t n;
    if (p == NULL) return -1;
    n = fread(out, 1, size - 1, p);
    out[n] = '\0';
    return pclose(p);
}

void glint_test_assert_no_temporary(void)
{
    char cmd[512], out[64];
    snprintf(cmd, sizeof cmd, "ls -A '%s' | grep -c '\\.tmp-' || true", g_dir);
    assert_int_equal(glint_test_command_output(cmd, out, sizeof out), 0);
    assert_int_equal(atoi(out), 0);
}

void glint_test_assert_same_image(const struct glint_image *want, const struct glint_image *got)
{
    const size_t plane = sizeof(float) * (size_t)want->width * (size_t)want->height;
    int k;
    assert_int_equal(got->width, want->width);
    assert_int_equal(got->height, want->height);
    assert_memory_equal(got->rgb, want->rgb, plane * 3u);
    /* by name: EXR stores channels sorted by name, not in the order they were added */
    assert_int_equal(got->channel_count, want->channel_count);
    for (k = 0; k < want->channel_count; k++) {
        const float *d = glint_image_find_channel(got, want->channels[k].name);
        assert_non_null(d);
        assert_memory_equal(d, want->channels[k].data, plane);
    }
}
