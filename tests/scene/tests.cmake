# Scene loading: unit tests (values, defaults, robustness) and bad-input tests
# (every file in scenes/bad/ with its expected message, line and column).
glint_add_test(NAME scene_load_unit LABELS unit scene
  SOURCES ${CMAKE_CURRENT_LIST_DIR}/test_scene_load.c)
glint_add_test(NAME scene_load_badinput LABELS badinput scene
  SOURCES ${CMAKE_CURRENT_LIST_DIR}/test_scene_bad.c)
# docs/scene-format.md is generated from the loader's field tables: the target
# scene-format-doc rewrites it, and scene_format_doc_current fails when the
# committed file differs from what the tables give.
add_executable(scene_format_doc ${CMAKE_CURRENT_LIST_DIR}/scene_format_doc.c)
target_link_libraries(scene_format_doc PRIVATE glintlib)
glint_target_flags(scene_format_doc)
add_custom_target(scene-format-doc
  COMMAND scene_format_doc ${CMAKE_SOURCE_DIR}/docs/scene-format.md
  COMMENT "Writing docs/scene-format.md from the scene loader's tables")
add_test(NAME scene_format_doc_current
  COMMAND scene_format_doc --check ${CMAKE_SOURCE_DIR}/docs/scene-format.md)
set_tests_properties(scene_format_doc_current PROPERTIES LABELS "unit;scene")
glint_add_test(NAME scene_pairs LABELS unit scene
  SOURCES ${CMAKE_CURRENT_LIST_DIR}/test_pairs.c)
