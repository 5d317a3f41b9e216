/* The directory helpers the report and the cost study publish with
 * (util/fileio.h): removing a tree, moving a staging directory's entries into
 * place (a file replaces a file, a directory is exchanged with a directory, a
 * kind mismatch is refused), and the lock a second holder cannot take. */
#define _POSIX_C_SOURCE 200809L
#include <setjmp.h>
#include <stdarg.h>
#include <stddef.h>
#include <stdint.h>

#include <cmocka.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>
#include <sys/stat.h>
#include <unistd.h>

#include "util/fileio.h"

/* dir/name into buf */
static const char *at(char *buf, size_t size, const char *dir, const char *name)
{
    snprintf(buf, size, "%s/%s", dir, name);
    return buf;
}

static void put(const char *dir, const char *name, const char *text)
{
    char path[512];
    struct glint_error err;
    assert_int_equal(glint_fileio_write_atomic(at(path, sizeof path, dir, name), text,
                                               strlen(text), &err), GLINT_OK);
}

/* the contents of dir/name, "" when it is missing (static buffer) */
static const char *get(const char *dir, const char *name)
{
    static char text[256];
    char path[512], *data = NULL;
    struct glint_error err;
    text[0] = '\0';
    if (glint_fileio_read_all(at(path, sizeof path, dir, name), &data, NULL, &err) == GLINT_OK)
        snprintf(text, sizeof text, "%s", data);
    free(data);
    return text;
}

static int exists(const char *dir, const char *name)
{
    char path[512];
    struct stat st;
    return lstat(at(path, sizeof path, dir, name), &st) == 0;
}

/* a fresh directory in $TMPDIR (or /tmp); each test removes it */
static char *make_root(void)
{
    const char *tmp = getenv("TMPDIR");
    char *root = malloc(128);
    snprintf(root, 128, "%.90s/glint-fileio-XXXXXX", tmp != NULL && tmp[0] ? tmp : "/tmp");
    assert_non_null(mkdtemp(root));
    return root;
}

static void test_move_entries(void **state)
{
    char *root = make_root(), stage[160], out[160], path[512];
    struct glint_error err;
    (void)state;
    at(stage, sizeof stage, root, "stage");
    at(out, sizeof out, root, "out");
    assert_int_equal(glint_fileio_mkdirs(at(path, sizeof path, stage, "scenes/a"), &err), GLINT_OK);
    assert_int_equal(glint_fileio_mkdirs(at(path, sizeof path, out, "scenes/old"), &err), GLINT_OK);
    put(stage, "index.html", "new page");
    put(stage, "scenes/a/img", "new image");
    put(stage, "fresh", "only in the new");
    put(out, "index.html", "old page");
    put(out, "scenes/old/img", "old image");
    put(out, "mine", "the user's own file");
    assert_int_equal(glint_fileio_move_entries(stage, out, &err), GLINT_OK);
    assert_string_equal(get(out, "index.html"), "new page");
    assert_string_equal(get(out, "scenes/a/img"), "new image");
    assert_string_equal(get(out, "fresh"), "only in the new");
    assert_false(exists(out, "scenes/old")); /* the old directory went with the exchange */
    assert_string_equal(get(out, "mine"), "the user's own file"); /* not glint's: kept */
    assert_false(exists(stage, "index.html"));
    assert_false(exists(stage, "scenes"));
    /* a directory where a file is refused, naming it, and the file stays */
    assert_int_equal(glint_fileio_mkdirs(at(path, sizeof path, stage, "mine"), &err), GLINT_OK);
    assert_int_equal(glint_fileio_move_entries(stage, out, &err), GLINT_EIO);
    assert_non_null(strstr(err.message, "exists and is not a directory"));
    assert_string_equal(get(out, "mine"), "the user's own file");
    assert_int_equal(glint_fileio_remove_tree(root, &err), GLINT_OK);
    assert_false(exists(root, ""));
    free(root);
}

static void test_remove_tree_keeps_link_targets(void **state)
{
    char *root = make_root(), tree[160], keep[160], path[512], link_path[512];
    struct glint_error err;
    (void)state;
    at(tree, sizeof tree, root, "tree");
    at(keep, sizeof keep, root, "keep");
    assert_int_equal(glint_fileio_mkdirs(at(path, sizeof path, tree, "a/b"), &err), GLINT_OK);
    assert_int_equal(glint_fileio_mkdirs(keep, &err), GLINT_OK);
    put(tree, "a/b/f", "x");
    put(keep, "precious", "y");
    assert_int_equal(symlink(keep, at(link_path, sizeof link_path, tree, "a/link")), 0);
    assert_int_equal(glint_fileio_remove_tree(tree, &err), GLINT_OK);
    assert_false(exists(root, "tree"));
    assert_string_equal(get(keep, "precious"), "y"); /* the link went, not what it named */
    assert_int_equal(glint_fileio_remove_tree(tree, &err), GLINT_OK); /* nothing there: fine */
    assert_int_equal(glint_fileio_remove_tree(root, &err), GLINT_OK);
    free(root);
}

static void test_lock_is_exclusive(void **state)
{
    char *root = make_root(), path[512];
    struct glint_error err;
    int a = -1, b = -1;
    (void)state;
    at(path, sizeof path, root, "x.lock");
    assert_int_equal(glint_fileio_lock(path, &a, &err), GLINT_OK);
    /* a second open of the file is a second holder, even in one process */
    assert_int_equal(glint_fileio_lock(path, &b, &err), GLINT_EIO);
    assert_int_equal(b, -1);
    assert_non_null(strstr(err.message, "is held by another glint run"));
    glint_fileio_unlock(a);
    assert_int_equal(glint_fileio_lock(path, &b, &err), GLINT_OK);
    glint_fileio_unlock(b);
    assert_int_equal(glint_fileio_remove_tree(root, &err), GLINT_OK);
    free(root);
}

int main(void)
{
    const struct CMUnitTest tests[] = {
        cmocka_unit_test(test_move_entries),
        cmocka_unit_test(test_remove_tree_keeps_link_targets),
        cmocka_unit_test(test_lock_is_exclusive),
    };
    return cmocka_run_group_tests(tests, NULL, NULL);
}
