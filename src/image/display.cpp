// glint display transform: the thin C++ bridge to OpenColorIO that gives a PNG
// its sRGB codes (glint_image_display_transform, image_io.h). It is a library of
// its own (libglint_display.so, OpenColorIO and nothing else) so that writing a
// PNG loads OpenColorIO, never OpenImageIO; libglint_image.so carries a copy for
// its heat maps.
#include <cstdlib>
#include <string>

extern "C" {
#include "image/image_io.h"
}

#include "image/cxx_guard.hpp"

#include <OpenColorIO/OpenColorIO.h>

namespace OCIO = OCIO_NAMESPACE;

// A display transform ready to apply (image_io.h).
struct glint_display {
    OCIO::ConstCPUProcessorRcPtr cpu;
};

namespace {

std::string config_path()
{
    const char *env = std::getenv("OCIO");
    if (env != nullptr && env[0] != '\0') return env;
    const char *root = std::getenv("GLINT_SOURCE_ROOT");
    if (root == nullptr || root[0] == '\0') root = GLINT_SOURCE_ROOT;
    return std::string(root) + "/ocio/config.ocio";
}

// Scene-linear (the config's scene_linear role) to the default display and
// view of the config (the shipped config: sRGB / Standard).
OCIO::ConstCPUProcessorRcPtr make_processor(const std::string &cfg_path)
{
    OCIO::ConstConfigRcPtr config = OCIO::Config::CreateFromFile(cfg_path.c_str());
    const char *display = config->getDefaultDisplay();
    const char *view = config->getDefaultView(display);
    OCIO::ConstProcessorRcPtr proc = config->getProcessor(
        OCIO::ROLE_SCENE_LINEAR, display, view, OCIO::TRANSFORM_DIR_FORWARD);
    return proc->getDefaultCPUProcessor();
}

glint_status config_error(const std::string &cfg_path, const OCIO::Exception &e,
                          struct glint_error *err)
{
    return glint_error_set(err, GLINT_EIO,
                           "%s: the OpenColorIO config cannot be used (%s). Set $OCIO "
                           "to a valid config or restore ocio/config.ocio.",
                           cfg_path.c_str(), e.what());
}

glint_status display_open(struct glint_display **out, struct glint_error *err)
{
    const std::string cfg_path = config_path();
    try {
        *out = new glint_display{make_processor(cfg_path)};
    } catch (const OCIO::Exception &e) {
        return config_error(cfg_path, e, err);
    }
    return GLINT_OK;
}

// CPUProcessor::apply is const: one processor serves every thread (as
// OpenImageIO's parallel colour conversion shares one).
glint_status display_apply(const struct glint_display *d, const float *src, float *dst,
                           int width, int height, struct glint_error *err)
{
    try {
        OCIO::PackedImageDesc out(dst, width, height, 3);
        if (src == dst) {
            d->cpu->apply(out);
        } else {
            OCIO::PackedImageDesc in(const_cast<float *>(src), width, height, 3);
            d->cpu->apply(in, out);
        }
    } catch (const OCIO::Exception &e) {
        return glint_error_set(err, GLINT_EIO, "The OpenColorIO display transform failed (%s).",
                               e.what());
    }
    return GLINT_OK;
}

} // namespace

extern "C" glint_status glint_image_display_open(struct glint_display **out,
                                                  struct glint_error *err)
{
    *out = nullptr;
    return glint_image_guard("the display transform", err, [&] { return display_open(out, err); });
}

extern "C" glint_status glint_image_display_apply(const struct glint_display *d, const float *src,
                                                   float *dst, int width, int height,
                                                   struct glint_error *err)
{
    return glint_image_guard("the display transform", err,
                             [&] { return display_apply(d, src, dst, width, height, err); });
}

extern "C" glint_status glint_image_display_close(struct glint_display *d,
                                                   struct glint_error *err)
{
    (void)err;
    delete d;
    return GLINT_OK;
}

extern "C" glint_status glint_image_display_transform(float *rgb, int width, int height,
                                                       struct glint_error *err)
{
    struct glint_display *d = nullptr;
    glint_status st = glint_image_display_open(&d, err);
    if (st == GLINT_OK) st = glint_image_display_apply(d, rgb, rgb, width, height, err);
    glint_image_display_close(d, err);
    return st;
}
