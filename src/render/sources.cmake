set(GLINT_RENDER_SOURCES
  ${GLINT_SOURCE_DIR}/render/camera.c
  ${GLINT_SOURCE_DIR}/render/media.c
  ${GLINT_SOURCE_DIR}/render/tracer.c
  ${GLINT_SOURCE_DIR}/render/render.c
  ${GLINT_SOURCE_DIR}/render/raytree.c)
