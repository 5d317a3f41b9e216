# Triangles, meshes and NFF scenes (issue 17): the watertight ray/triangle test
# and a closed mesh's watertightness (label `hardcases`: 10^7 rays in Release,
# 10^6 under the sanitizers, see test_triangle.c).
set(GLINT_NFF_TEST_DIR ${CMAKE_CURRENT_LIST_DIR})
glint_add_test(NAME nff_triangle LABELS unit hardcases TIMEOUT 120
  SOURCES ${GLINT_NFF_TEST_DIR}/test_triangle.c)
# The NFF reader: good files into the model, bad ones refused with file:line:col.
glint_add_test(NAME nff_load LABELS unit badinput
  SOURCES ${GLINT_NFF_TEST_DIR}/test_load_nff.c)
# scenes/spd/*.nff rendered by glint and by POV-Ray (the exported .pov) agree
# within 1/255 on 99.9 % of pixels; skips without POV-Ray.
glint_add_script_test(NAME nff_reference LABELS reference external TIMEOUT 300
  SCRIPT tests/nff/nff_reference.sh)
set_tests_properties(nff_reference PROPERTIES SKIP_RETURN_CODE 77)
# glint gen, convert and the NFF path of every SCENE command (label cli).
glint_add_script_test(NAME nff_cli LABELS cli TIMEOUT 120 SCRIPT tests/nff/cli_nff.sh)
# The open cone (NFF `c`).
glint_add_test(NAME nff_cone LABELS unit SOURCES ${GLINT_NFF_TEST_DIR}/test_cone.c)
