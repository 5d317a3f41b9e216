glint_module_sources(GLINT_CLI_LIB_SOURCES cli dispatch.c opts.c common.c cmd_render.c
  cmd_effects.c cmd_raytree.c cmd_optics.c cmd_export_pov.c cmd_compare.c cmd_report.c
  cmd_cost.c cmd_experiment.c cmd_glsl.c)
glint_module_sources(GLINT_CLI_MAIN_SOURCES cli main.c)
