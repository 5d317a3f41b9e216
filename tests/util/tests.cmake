# util: the progress line (rate limit, never backwards), the process runner
# (exit codes, timeout, captured stderr, not-found), names and JSON helpers.
glint_add_test(NAME util_progress LABELS unit SOURCES ${CMAKE_CURRENT_LIST_DIR}/test_progress.c)
glint_add_test(NAME util_process LABELS unit SOURCES ${CMAKE_CURRENT_LIST_DIR}/test_process.c)
glint_add_test(NAME util_names_json LABELS unit SOURCES ${CMAKE_CURRENT_LIST_DIR}/test_names_json.c)
# the directory helpers of the staged outputs: remove a tree, move entries into
# place, the exclusive lock
glint_add_test(NAME util_fileio_dirs LABELS unit SOURCES ${CMAKE_CURRENT_LIST_DIR}/test_fileio_dirs.c)
