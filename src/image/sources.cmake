# image: the writers (C: OpenEXRCore, libpng) are in libglint itself; the C++
# bridges are shared libraries loaded at run time by image_loader.c: OpenImageIO's
# (reading, comparison, heat maps) and OpenColorIO's (the PNG display transform).
glint_module_sources(GLINT_IMAGE_WRITER_SOURCES image image_write.c exr_write.c png_write.c)
glint_module_sources(GLINT_IMAGE_SOURCES image image_loader.c)
list(APPEND GLINT_IMAGE_SOURCES ${GLINT_IMAGE_WRITER_SOURCES})
glint_module_sources(GLINT_IMAGE_DISPLAY_SOURCES image display.cpp)
glint_module_sources(GLINT_IMAGE_BRIDGE_SOURCES image image_read.cpp compare.cpp)
