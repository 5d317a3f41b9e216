set(GLINT_UTIL_SOURCES
  ${GLINT_SOURCE_DIR}/util/error.c
  ${GLINT_SOURCE_DIR}/util/fileio.c
  ${GLINT_SOURCE_DIR}/util/image.c)
