# Cost area: the bounding hierarchy's equivalence with the linear loop, and the
# accuracy-vs-time study's monotonic curves.
glint_add_test(NAME cost_bvh LABELS unit SOURCES ${CMAKE_CURRENT_LIST_DIR}/test_bvh.c TIMEOUT 120)
glint_add_test(NAME cost_study LABELS unit SOURCES ${CMAKE_CURRENT_LIST_DIR}/test_cost.c TIMEOUT 300)
