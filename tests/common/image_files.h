/* glint test helpers for tests that write and read image files (tests/image/):
 * one temporary directory per cmocka group, paths in it, a file's hash (to see
 * that a failed write left a file as it was), a command's output (OpenImageIO's
 * tools read files independently of glint), and image comparisons. */
#ifndef GLINT_TEST_IMAGE_FILES_H
#define GLINT_TEST_IMAGE_FILES_H

#include <stddef.h>
#include <stdint.h>

#include "util/image.h"

/* cmocka group setup and teardown: a fresh directory /tmp/glint_image_test_XXXXXX
 * and its removal. setup also unsets $OCIO, so sRGB checks are about the shipped
 * config. */
int glint_test_dir_setup(void **state);
int glint_test_dir_teardown(void **state);
/* The directory of the running group. */
const char *glint_test_dir(void);
/* dir/name into out. */
void glint_test_path(char *out, size_t size, const char *name);

/* FNV-1a of a whole file, or 0 if it cannot be read. */
uint64_t glint_test_file_hash(const char *path);
/* Runs a shell command and keeps its output (up to size - 1 bytes); returns
 * pclose's status. */
int glint_test_command_output(const char *cmd, char *out, size_t size);
/* No ".tmp-" file (an atomic write's temporary) is left in the directory. */
void glint_test_assert_no_temporary(void);

/* got has want's size, beauty bits and every extra channel of want, found by
 * name, bit for bit, and no other channel. */
void glint_test_assert_same_image(const struct glint_image *want, const struct glint_image *got);

#endif
