# The C++ bridges are built as a shared library loaded at run time (see
# image_loader.c for why); libglint itself holds only the C loader.
set(GLINT_IMAGE_BRIDGE_SOURCES
  ${GLINT_SOURCE_DIR}/image/image_io.cpp
  ${GLINT_SOURCE_DIR}/image/compare.cpp)
set(GLINT_IMAGE_SOURCES
  ${GLINT_SOURCE_DIR}/image/image_loader.c)
