set(GLINT_OPTICS_SOURCES
  ${GLINT_SOURCE_DIR}/optics/ddouble.c
  ${GLINT_SOURCE_DIR}/optics/snell.c
  ${GLINT_SOURCE_DIR}/optics/fresnel.c
  ${GLINT_SOURCE_DIR}/optics/beer.c
  ${GLINT_SOURCE_DIR}/optics/curves.c)
