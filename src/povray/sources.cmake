glint_module_sources(GLINT_POVRAY_SOURCES povray export.c run.c)
