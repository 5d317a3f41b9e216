# POV-Ray export and references.
# glint-povray-refgen regenerates povray_refs/ (scripts/regen-povray-refs.sh);
# the custom target `povray-refs` runs that script explicitly (never part of all).
add_executable(glint-povray-refgen ${CMAKE_CURRENT_LIST_DIR}/refgen.c)
target_link_libraries(glint-povray-refgen PRIVATE glintlib)
glint_target_flags(glint-povray-refgen)
add_custom_target(povray-refs
  COMMAND bash ${CMAKE_SOURCE_DIR}/scripts/regen-povray-refs.sh ${CMAKE_BINARY_DIR}
  DEPENDS glint-povray-refgen
  WORKING_DIRECTORY ${CMAKE_SOURCE_DIR}
  COMMENT "Regenerating povray_refs/ with POV-Ray (review the diff before committing)"
  USES_TERMINAL)

glint_add_test(NAME povray_export_unit LABELS unit povray
  SOURCES ${CMAKE_CURRENT_LIST_DIR}/test_export.c)
glint_add_test(NAME povray_refs_current LABELS unit povray
  SOURCES ${CMAKE_CURRENT_LIST_DIR}/test_refs_current.c)
glint_add_test(NAME povray_end_to_end LABELS reference povray TIMEOUT 120
  SOURCES ${CMAKE_CURRENT_LIST_DIR}/test_povray_e2e.c)
glint_add_script_test(NAME export_pov_cli LABELS cli povray
  SCRIPT tests/povray/test_export_pov_cli.sh)
