# Effect analysis and the course notes' Fresnel / Beer experiments.
glint_add_test(NAME effects_equivalence LABELS unit TIMEOUT 300
  SOURCES ${CMAKE_CURRENT_LIST_DIR}/test_effects_equivalence.c)
glint_add_test(NAME effects_media LABELS unit
  SOURCES ${CMAKE_CURRENT_LIST_DIR}/test_media.c)
glint_add_test(NAME effects_physics LABELS validation TIMEOUT 120
  SOURCES ${CMAKE_CURRENT_LIST_DIR}/test_effects_physics.c)
glint_add_script_test(NAME effects_cli LABELS cli SCRIPT tests/effects/cli_effects.sh)
