glint_add_test(NAME unit_vec_geom LABELS unit SOURCES ${CMAKE_CURRENT_LIST_DIR}/test_vec_geom.c)
