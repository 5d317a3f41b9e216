set(GLINT_GEOM_SOURCES
  ${GLINT_SOURCE_DIR}/geom/sphere.c
  ${GLINT_SOURCE_DIR}/geom/shell.c
  ${GLINT_SOURCE_DIR}/geom/plane.c
  ${GLINT_SOURCE_DIR}/geom/shape.c
  ${GLINT_SOURCE_DIR}/geom/frame.c
  ${GLINT_SOURCE_DIR}/geom/offset.c
  ${GLINT_SOURCE_DIR}/geom/bvh.c)
