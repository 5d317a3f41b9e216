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

namespace {

std::string config_path()
{
    const char *env = std::getenv("OCIO");
    if (env != nullptr && env[0] != '\0') return env;
    const char *root = std::getenv("GLINT_SOURCE_ROOT");
    if (root == nullptr || root[0] == '\0') root = GLINT_SOURCE_ROOT;
    return std::string(root) + "/ocio/config.ocio";
}

glint_status display_transform(float *rgb, int width, int height, struct glint_error *err)
{
    // Scene-linear (the config's scene_linear role) to the default display and
    // view of the config (the shipped config: sRGB / Standard).
    const std::string cfg_path = config_path();
    try {
        OCIO::ConstConfigRcPtr config = OCIO::Config::CreateFromFile(cfg_path.c_str());
        const char *display = config->getDefaultDisplay();
        const char *view = config->getDefaultView(display);
        OCIO::ConstProcessorRcPtr proc = config->getProcessor(
            OCIO::ROLE_SCENE_LINEAR, display, view, OCIO::TRANSFORM_DIR_FORWARD);
        OCIO::ConstCPUProcessorRcPtr cpu = proc->getDefaultCPUProcessor();
        OCIO::PackedImageDesc desc(rgb, width, height, 3);
        cpu->apply(desc);
    } catch (const OCIO::Exception &e) {
        return glint_error_set(err, GLINT_EIO,
                               "%s: the OpenColorIO config cannot be used (%s). Set $OCIO "
                               "to a valid config or restore ocio/config.ocio.",
                               cfg_path.c_str(), e.what());
    }
    return GLINT_OK;
}

} // namespace

extern "C" glint_status glint_image_display_transform(float *rgb, int width, int height,
                                                       struct glint_error *err)
{
    return glint_image_guard("the display transform", err,
                             [&] { return display_transform(rgb, width, height, err); });
}
