set(GLINT_SCENE_SOURCES
  ${GLINT_SOURCE_DIR}/scene/scene.c
  ${GLINT_SOURCE_DIR}/scene/load.c
  ${GLINT_SOURCE_DIR}/scene/load_tree.c
  ${GLINT_SOURCE_DIR}/scene/load_table.c
  ${GLINT_SOURCE_DIR}/scene/load_field.c
  ${GLINT_SOURCE_DIR}/scene/load_markdown.c
  ${GLINT_SOURCE_DIR}/scene/effects.c)
