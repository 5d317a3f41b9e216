glint_module_sources(GLINT_RENDER_SOURCES render camera.c media.c tracer.c render.c raytree.c
  effects_mask.c)
