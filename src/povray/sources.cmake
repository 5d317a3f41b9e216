set(GLINT_POVRAY_SOURCES
  ${GLINT_SOURCE_DIR}/povray/export.c
  ${GLINT_SOURCE_DIR}/povray/run.c)
