set(GLINT_SCENE_SOURCES
  ${GLINT_SOURCE_DIR}/scene/scene.c
  ${GLINT_SOURCE_DIR}/scene/load.c
  ${GLINT_SOURCE_DIR}/scene/load_doc.c
  ${GLINT_SOURCE_DIR}/scene/load_schema.c
  ${GLINT_SOURCE_DIR}/scene/effects.c)
