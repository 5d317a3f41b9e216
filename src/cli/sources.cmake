set(GLINT_CLI_LIB_SOURCES
  ${GLINT_SOURCE_DIR}/cli/dispatch.c
  ${GLINT_SOURCE_DIR}/cli/opts.c
  ${GLINT_SOURCE_DIR}/cli/common.c
  ${GLINT_SOURCE_DIR}/cli/cmd_render.c
  ${GLINT_SOURCE_DIR}/cli/cmd_effects.c
  ${GLINT_SOURCE_DIR}/cli/cmd_raytree.c
  ${GLINT_SOURCE_DIR}/cli/cmd_optics.c
  ${GLINT_SOURCE_DIR}/cli/cmd_export_pov.c
  ${GLINT_SOURCE_DIR}/cli/cmd_compare.c
  ${GLINT_SOURCE_DIR}/cli/cmd_report.c
  ${GLINT_SOURCE_DIR}/cli/cmd_cost.c)
set(GLINT_CLI_MAIN_SOURCES ${GLINT_SOURCE_DIR}/cli/main.c)
