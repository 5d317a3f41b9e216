# Image I/O (src/image/): the EXR and PNG writers (OpenEXRCore, libpng), OpenImageIO
# reading, the OpenColorIO display transform, comparison and heat maps, and the
# `glint compare` command.
glint_add_test(NAME image_io LABELS unit
  SOURCES ${CMAKE_CURRENT_LIST_DIR}/test_image_io.c ${CMAKE_CURRENT_LIST_DIR}/../common/image_files.c)
glint_add_test(NAME image_write LABELS unit
  SOURCES ${CMAKE_CURRENT_LIST_DIR}/test_image_write.c ${CMAKE_CURRENT_LIST_DIR}/../common/image_files.c)
glint_add_test(NAME image_compare LABELS unit
  SOURCES ${CMAKE_CURRENT_LIST_DIR}/test_compare.c)
glint_add_script_test(NAME image_cli_compare LABELS cli
  SCRIPT tests/image/cli_compare.sh)
glint_add_script_test(NAME image_idiff_agreement LABELS cli
  SCRIPT tests/image/idiff_agreement.sh)
