# Hard cases (HARD_CASES.md) that must stay numerically stable: geometry rows
# through the library and the CLI, robust offsets at every scale, and the
# NaN/Inf stress test. ctest label `hardcases`.
set(GLINT_HARDCASES_DIR ${CMAKE_CURRENT_LIST_DIR})
glint_add_test(NAME hardcases_geom LABELS hardcases
  SOURCES ${GLINT_HARDCASES_DIR}/test_geom_hardcases.c)
# >= 10^7 random rays, fixed seed (printed); scaled down in sanitizer builds.
glint_add_test(NAME hardcases_nan_stress LABELS hardcases TIMEOUT 300
  SOURCES ${GLINT_HARDCASES_DIR}/test_nan_stress.c)
# scenes/hard/offset-*.yaml: acne and light leaks at scale 1e-4 .. 1e12 and 1e6 from
# the origin, with the scaled offset and the fixed bias.
glint_add_test(NAME hardcases_offsets LABELS hardcases TIMEOUT 300
  SOURCES ${GLINT_HARDCASES_DIR}/test_offset_scenes.c)
# The same rows through `glint raytree` (scenes/hard/h*.yaml) and `glint fresnel`.
glint_add_script_test(NAME hardcases_cli LABELS hardcases
  SCRIPT tests/hardcases/cli_hardcases.sh)
