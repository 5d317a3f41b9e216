# Image bridges (src/image/): OpenImageIO read/write, the OpenColorIO display
# transform, comparison and heat maps, and the `glint compare` command.
glint_add_test(NAME image_io LABELS unit
  SOURCES ${CMAKE_CURRENT_LIST_DIR}/test_image_io.c)
