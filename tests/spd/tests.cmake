# The SPD race's traversal (issue 17): the four-lane cone block against the
# scalar cone test, the hierarchy's cone leaves against the loop over shapes
# and glint_bvh_occluder's object (bit for bit, random and adversarial rays).
# Twice: with the build's AVX and FMA, and with neither (the generic vector
# path). And the tracer's shadow cache (per light and depth) changes no pixel.
set(GLINT_SPD_TEST_DIR ${CMAKE_CURRENT_LIST_DIR})
glint_add_test(NAME spd_cone_block LABELS unit hardcases TIMEOUT 60
  SOURCES ${GLINT_SPD_TEST_DIR}/test_cone_block.c)
glint_add_test(NAME spd_cone_block_generic LABELS unit hardcases TIMEOUT 60
  SOURCES ${GLINT_SPD_TEST_DIR}/test_cone_block.c)
if(CMAKE_C_COMPILER_ID STREQUAL "GNU" AND CMAKE_SYSTEM_PROCESSOR MATCHES "x86_64|AMD64")
  # as nff_tri_block_generic (tests/nff/tests.cmake): no AVX, no FMA, no LTO
  target_compile_options(spd_cone_block_generic PRIVATE -mno-avx -mno-fma -Wno-psabi)
  set_property(TARGET spd_cone_block_generic PROPERTY INTERPROCEDURAL_OPTIMIZATION OFF)
endif()
glint_add_test(NAME spd_shadow_cache LABELS unit TIMEOUT 60
  SOURCES ${GLINT_SPD_TEST_DIR}/test_shadow_cache.c)
