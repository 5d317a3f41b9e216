# Scene loading: unit tests (values, defaults, robustness) and bad-input tests
# (every file in scenes/bad/ with its expected message, line and column).
glint_add_test(NAME scene_load_unit LABELS unit scene
  SOURCES ${CMAKE_CURRENT_LIST_DIR}/test_scene_load.c)
glint_add_test(NAME scene_load_badinput LABELS badinput scene
  SOURCES ${CMAKE_CURRENT_LIST_DIR}/test_scene_bad.c)
