set(GLINT_IMAGE_SOURCES
  ${GLINT_SOURCE_DIR}/image/image_io.cpp
  ${GLINT_SOURCE_DIR}/image/compare.cpp)
