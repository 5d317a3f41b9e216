# Triangles, meshes and NFF scenes (issue 17): the watertight ray/triangle test
# and a closed mesh's watertightness (label `hardcases`: 10^7 rays in Release,
# 10^6 under the sanitizers, see test_triangle.c).
set(GLINT_NFF_TEST_DIR ${CMAKE_CURRENT_LIST_DIR})
glint_add_test(NAME nff_triangle LABELS unit hardcases TIMEOUT 120
  SOURCES ${GLINT_NFF_TEST_DIR}/test_triangle.c)
# The NFF reader: good files into the model, bad ones refused with file:line:col.
glint_add_test(NAME nff_load LABELS unit badinput
  SOURCES ${GLINT_NFF_TEST_DIR}/test_load_nff.c)
