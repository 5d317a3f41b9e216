glint_add_test(NAME render_tracer LABELS unit SOURCES ${CMAKE_CURRENT_LIST_DIR}/test_tracer.c)
