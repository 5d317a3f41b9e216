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
# The four-lane triangle block against the scalar watertight test, and the
# hierarchy's triangle leaves against the loop over shapes (bit for bit, on
# random and adversarial rays). Twice: with the build's AVX and FMA, and with
# neither (the generic vector path, libm's fma).
glint_add_test(NAME nff_tri_block LABELS unit hardcases TIMEOUT 60
  SOURCES ${GLINT_NFF_TEST_DIR}/test_tri_block.c)
glint_add_test(NAME nff_tri_block_generic LABELS unit hardcases TIMEOUT 60
  SOURCES ${GLINT_NFF_TEST_DIR}/test_tri_block.c)
if(CMAKE_C_COMPILER_ID STREQUAL "GNU" AND CMAKE_SYSTEM_PROCESSOR MATCHES "x86_64|AMD64")
  # -Wno-psabi: GCC notes that 256-bit vectors pass differently without AVX;
  # they never cross a call boundary here (static inline functions only). No
  # link-time optimisation for it: the LTO link would compile the test's code
  # again without the option (libglint's fat objects link as machine code).
  target_compile_options(nff_tri_block_generic PRIVATE -mno-avx -mno-fma -Wno-psabi)
  set_property(TARGET nff_tri_block_generic PROPERTY INTERPROCEDURAL_OPTIMIZATION OFF)
endif()
