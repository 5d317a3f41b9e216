/* glint image loader: starts loading the image library (OpenImageIO and its
 * ~260 dependencies) on a background thread, so its start-up cost overlaps with
 * scene parsing and tracing. Optional: every image function loads it on demand. */
#ifndef GLINT_IMAGE_LOADER_H
#define GLINT_IMAGE_LOADER_H

void glint_image_preload(void);

#endif
