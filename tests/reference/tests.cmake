# Every scene rendered by glint against its committed POV-Ray reference, with
# the thresholds of povray_refs/thresholds.txt.
glint_add_test(NAME reference_povray LABELS reference TIMEOUT 600
  SOURCES ${CMAKE_CURRENT_LIST_DIR}/test_reference.c)
