/* util/names.h both ways, and util/json.h: escaping, 17-digit numbers that read
 * back bit for bit, null for non-finite values, and a parse error with its
 * line and column. */
#define _POSIX_C_SOURCE 200809L
#include <setjmp.h>
#include <stdarg.h>
#include <stddef.h>
#include <stdint.h>

#include <cmocka.h>
#include <math.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

#include "util/fileio.h"
#include "util/json.h"
#include "util/names.h"

enum colour { RED = 2, GREEN = 5, BLUE = 7 };
static const struct glint_name colours[] = {{RED, "red"}, {GREEN, "green"}, {BLUE, "blue"}};

static void test_names(void **state)
{
    char list[32];
    int v = -1;
    (void)state;
    assert_string_equal(glint_names_name(colours, GLINT_NAMES_COUNT(colours), GREEN, "?"),
                        "green");
    assert_string_equal(glint_names_name(colours, GLINT_NAMES_COUNT(colours), 3, "?"), "?");
    assert_true(glint_names_value(colours, GLINT_NAMES_COUNT(colours), "blue", (size_t)-1, &v));
    assert_int_equal(v, BLUE);
    /* a prefix of a longer string, as in "red,green" */
    assert_true(glint_names_value(colours, GLINT_NAMES_COUNT(colours), "red,green", 3, &v));
    assert_int_equal(v, RED);
    assert_false(glint_names_value(colours, GLINT_NAMES_COUNT(colours), "re", (size_t)-1, &v));
    glint_names_list(colours, GLINT_NAMES_COUNT(colours), ", ", list, sizeof list);
    assert_string_equal(list, "red, green, blue");
    glint_names_list(colours, GLINT_NAMES_COUNT(colours), ", ", list, 6);
    assert_string_equal(list, "red, ");
}

static void test_json_text(void **state)
{
    json_t *o = json_pack("{s:s, s:o, s:o, s:o}", "s", "q\"\\\n\x01", "tenth",
                          glint_json_number(0.1), "inf", glint_json_number((double)INFINITY),
                          "nan", glint_json_number((double)NAN));
    char *text;
    (void)state;
    assert_non_null(o);
    text = json_dumps(o, GLINT_JSON_FLAGS & ~(size_t)JSON_INDENT(2));
    assert_string_equal(text, "{\"s\": \"q\\\"\\\\\\n\\u0001\", \"tenth\": 0.10000000000000001, "
                              "\"inf\": null, \"nan\": null}");
    free(text);
    json_decref(o);
}

static void test_json_round_trip(void **state)
{
    char path[] = "/tmp/glint_json_XXXXXX";
    const double values[] = {0.1, 1.0 / 3.0, 1e-300, 6.02214076e23, 78.0, -0.0};
    json_t *a = json_array(), *back = NULL;
    struct glint_error err;
    size_t k;
    int fd = mkstemp(path);
    (void)state;
    assert_true(fd >= 0);
    for (k = 0; k < sizeof values / sizeof values[0]; k++)
        json_array_append_new(a, glint_json_number(values[k]));
    assert_int_equal(glint_json_write_file(path, a, &err), GLINT_OK);
    assert_int_equal(glint_json_read_file(path, &back, &err), GLINT_OK);
    for (k = 0; k < sizeof values / sizeof values[0]; k++) {
        double v = json_number_value(json_array_get(back, k));
        assert_memory_equal(&v, &values[k], sizeof v); /* bit for bit, -0 included */
    }
    json_decref(a);
    json_decref(back);
    remove(path);
}

static void test_json_parse_error(void **state)
{
    char path[] = "/tmp/glint_json_XXXXXX";
    json_t *root = NULL;
    struct glint_error err;
    int fd = mkstemp(path);
    FILE *f = fdopen(fd, "w");
    (void)state;
    assert_non_null(f);
    fputs("{\n  \"a\": 1,\n  \"b\": ]\n}\n", f);
    fclose(f);
    assert_int_equal(glint_json_read_file(path, &root, &err), GLINT_EINVALID);
    assert_null(root);
    assert_non_null(strstr(err.message, ":3:"));
    remove(path);
    assert_int_equal(glint_json_read_file(path, &root, &err), GLINT_EIO);
}

int main(void)
{
    const struct CMUnitTest tests[] = {
        cmocka_unit_test(test_names),
        cmocka_unit_test(test_json_text),
        cmocka_unit_test(test_json_round_trip),
        cmocka_unit_test(test_json_parse_error),
    };
    return cmocka_run_group_tests(tests, NULL, NULL);
}
