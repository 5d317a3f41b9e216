# The C++ bridges are built as a shared library loaded at run time (see
# image_loader.c for why); libglint itself holds only the C loader.
glint_module_sources(GLINT_IMAGE_BRIDGE_SOURCES image image_io.cpp compare.cpp)
glint_module_sources(GLINT_IMAGE_SOURCES image image_loader.c)
