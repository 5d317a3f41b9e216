// glint image I/O: the thin C++ bridge to OpenImageIO (files) and OpenColorIO
// (the display transform for PNG). Everything here is reached through the C
// functions of image_io.h; no C++ type or exception crosses that boundary.

// The C headers of glint carry no extern "C" guards of their own, so they are
// included inside one here; the C++ standard headers they pull in are included
// first so their guards keep them out of the C-linkage block.
#include <cerrno>
#include <cmath>
#include <cstddef>
#include <cstdint>
#include <cstdio>
#include <cstdlib>
#include <cstring>
#include <stdint.h>

extern "C" {
#include "image/image_io.h"
#include "util/fileio.h"
}

#include "image/cxx_guard.hpp"

#include <memory>
#include <string>
#include <vector>

#include <sys/stat.h>

#include <OpenColorIO/OpenColorIO.h>
#include <OpenImageIO/imageio.h>

namespace OCIO = OCIO_NAMESPACE;
using OIIO::ImageInput;
using OIIO::ImageOutput;
using OIIO::ImageSpec;
using OIIO::TypeDesc;

namespace {

// Largest 8-bit and 16-bit codes; PNG stores code / max as the value.
constexpr double kMax8 = 255.0;
constexpr double kMax16 = 65535.0;

// Path of the temporary file a write goes to before the rename; long enough
// for any path the file system accepts plus the ".name.tmp-PID-N" decoration.
constexpr size_t kTempPathMax = 4200;

// Quantizes v in the way POV-Ray's IntEncode does (POVRAY_FACTS.md section 9):
// clamp to [0, 1], then code = floor(v * max + 0.5).
unsigned quantize(double v, double max)
{
    if (!(v > 0.0)) v = 0.0; // also maps a NaN to 0, although callers refuse NaN first
    if (v > 1.0) v = 1.0;
    return static_cast<unsigned>(std::floor(v * max + 0.5));
}

glint_status check_image(const char *path, const struct glint_image *img,
                         struct glint_error *err)
{
    if (img == nullptr || img->rgb == nullptr || img->width <= 0 || img->height <= 0)
        return glint_error_set(err, GLINT_EINVALID,
                               "%s: the image to write is empty (no pixels).", path);
    // Refuse non-finite values: a NaN or Inf in a file means the renderer let one
    // through, and a display transform or quantizer would hide it.
    const size_t n = static_cast<size_t>(img->width) * static_cast<size_t>(img->height) * 3u;
    for (size_t i = 0; i < n; ++i) {
        if (!std::isfinite(img->rgb[i])) {
            const size_t pixel = i / 3u;
            return glint_error_set(
                err, GLINT_EINVALID,
                "%s: pixel (%d, %d) channel %c is not finite (%g); nothing was written.",
                path, static_cast<int>(pixel % static_cast<size_t>(img->width)),
                static_cast<int>(pixel / static_cast<size_t>(img->width)), "RGB"[i % 3u],
                static_cast<double>(img->rgb[i]));
        }
    }
    for (int k = 0; k < img->channel_count; ++k) {
        const float *data = img->channels[k].data;
        for (size_t i = 0; i < n / 3u; ++i) {
            if (!std::isfinite(data[i]))
                return glint_error_set(
                    err, GLINT_EINVALID,
                    "%s: pixel (%d, %d) of channel %s is not finite (%g); nothing was written.",
                    path, static_cast<int>(i % static_cast<size_t>(img->width)),
                    static_cast<int>(i / static_cast<size_t>(img->width)),
                    img->channels[k].name, static_cast<double>(data[i]));
        }
    }
    return GLINT_OK;
}

// Writes pixels (of type `type`, spec.nchannels interleaved channels) to `path` through a temporary
// file beside it, then renames. On failure the temporary is removed and any
// existing file at `path` is untouched.
glint_status write_atomic(const char *path, const ImageSpec &spec, TypeDesc type,
                          const void *pixels, struct glint_error *err)
{
    glint_status st = glint_fileio_check_writable(path, err);
    if (st != GLINT_OK) return st;
    char tmp[kTempPathMax];
    st = glint_fileio_temp_path(path, tmp, sizeof tmp, err);
    if (st != GLINT_OK) return st;

    // ImageOutput::create picks the writer by the extension, which the
    // temporary path keeps.
    std::unique_ptr<ImageOutput> out = ImageOutput::create(tmp);
    if (!out)
        return glint_error_set(err, GLINT_EIO, "%s: OpenImageIO has no writer for it (%s).",
                               path, OIIO::geterror().c_str());
    if (!out->open(tmp, spec)) {
        std::string why = out->geterror();
        std::remove(tmp);
        return glint_error_set(err, GLINT_EIO, "%s: cannot create the file (%s).", path,
                               why.c_str());
    }
    bool ok = out->write_image(type, pixels);
    std::string why = ok ? std::string() : out->geterror();
    if (!out->close() && ok) {
        ok = false;
        why = out->geterror();
    }
    out.reset();
    if (!ok) {
        std::remove(tmp);
        return glint_error_set(err, GLINT_EIO, "%s: writing failed (%s).", path, why.c_str());
    }
    return glint_fileio_commit(tmp, path, err);
}

void add_attrs(ImageSpec &spec, const struct glint_image_attr *attrs, int attr_count)
{
    for (int i = 0; attrs != nullptr && i < attr_count; ++i) {
        if (attrs[i].name == nullptr || attrs[i].value == nullptr) continue;
        spec.attribute(attrs[i].name, attrs[i].value);
    }
}

glint_status write_exr(const char *path, const struct glint_image *img,
                       const struct glint_image_attr *attrs, int attr_count,
                       struct glint_error *err)
{
    const int extra = img->channel_count;
    ImageSpec spec(img->width, img->height, 3 + extra, TypeDesc::FLOAT);
    spec.channelnames = {"R", "G", "B"};
    for (int k = 0; k < extra; ++k) spec.channelnames.push_back(img->channels[k].name);
    spec.attribute("compression", "zip");
    spec.attribute("oiio:ColorSpace", "Linear");
    add_attrs(spec, attrs, attr_count);
    // The beauty alone is written straight from the image, as it always was; extra
    // channels (docs/aov.md) are interleaved after R, G, B into one buffer.
    if (extra == 0) return write_atomic(path, spec, TypeDesc::FLOAT, img->rgb, err);
    const size_t pixels = static_cast<size_t>(img->width) * static_cast<size_t>(img->height);
    const size_t stride = 3u + static_cast<size_t>(extra);
    std::vector<float> all;
    try {
        all.resize(pixels * stride);
    } catch (const std::bad_alloc &) {
        return glint_error_set(err, GLINT_ENOMEM, "%s: out of memory writing %d channels.",
                               path, 3 + extra);
    }
    for (size_t p = 0; p < pixels; ++p) {
        float *dst = &all[p * stride];
        std::memcpy(dst, &img->rgb[p * 3u], 3u * sizeof(float));
        for (int k = 0; k < extra; ++k) dst[3 + k] = img->channels[k].data[p];
    }
    return write_atomic(path, spec, TypeDesc::FLOAT, all.data(), err);
}

glint_status write_png8(const char *path, const struct glint_image *img,
                        const struct glint_image_attr *attrs, int attr_count,
                        struct glint_error *err)
{
    const size_t n = static_cast<size_t>(img->width) * static_cast<size_t>(img->height) * 3u;
    std::vector<float> display(img->rgb, img->rgb + n);
    glint_status st = glint_image_display_transform(display.data(), img->width, img->height,
                                                    err);
    if (st != GLINT_OK) return st;

    // Display-referred values are clamped and rounded to 8-bit codes.
    std::vector<uint8_t> codes(n);
    for (size_t i = 0; i < n; ++i)
        codes[i] = static_cast<uint8_t>(quantize(static_cast<double>(display[i]), kMax8));
    ImageSpec spec(img->width, img->height, 3, TypeDesc::UINT8);
    spec.channelnames = {"R", "G", "B"};
    spec.attribute("oiio:ColorSpace", "sRGB");
    add_attrs(spec, attrs, attr_count);
    return write_atomic(path, spec, TypeDesc::UINT8, codes.data(), err);
}

std::string config_path()
{
    const char *env = std::getenv("OCIO");
    if (env != nullptr && env[0] != '\0') return env;
    const char *root = std::getenv("GLINT_SOURCE_ROOT");
    if (root == nullptr || root[0] == '\0') root = GLINT_SOURCE_ROOT;
    return std::string(root) + "/ocio/config.ocio";
}

// Keeps the named extra channels (docs/aov.md) of a file read into img: every
// channel after the first three whose name follows the naming scheme. Alpha and
// other bare names (A, Z) are not glint's and are dropped.
glint_status read_channels(const ImageSpec &spec,
                           const std::vector<float> &all, struct glint_image *img,
                           struct glint_error *err)
{
    const size_t c = static_cast<size_t>(spec.nchannels);
    const size_t pixels = static_cast<size_t>(img->width) * static_cast<size_t>(img->height);
    for (size_t k = 3; k < c; ++k) {
        const std::string &name = spec.channel_name(static_cast<int>(k));
        if (glint_image_check_channel_name(name.c_str(), nullptr) != GLINT_OK) continue;
        float *data = nullptr;
        glint_status st = glint_image_add_channel(img, name.c_str(), &data, err);
        if (st != GLINT_OK) { // out of memory, or a name the file holds twice
            glint_image_destroy(img);
            return st;
        }
        for (size_t p = 0; p < pixels; ++p) data[p] = all[p * c + k];
    }
    return GLINT_OK;
}

} // namespace

static glint_status display_transform(float *rgb, int width, int height,
                                      struct glint_error *err)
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

static glint_status write_image(const char *path, const struct glint_image *img,
                                const struct glint_image_attr *attrs, int attr_count,
                                struct glint_error *err)
{
    if (path == nullptr || path[0] == '\0')
        return glint_error_set(err, GLINT_EUSAGE, "An output image path is empty.");
    char ext[16];
    glint_fileio_extension(path, ext, sizeof ext);
    const bool is_exr = std::strcmp(ext, "exr") == 0;
    const bool is_png = std::strcmp(ext, "png") == 0;
    if (!is_exr && !is_png)
        return glint_error_set(err, GLINT_EUSAGE,
                               "%s: unknown image format '%s%s'; glint writes .exr "
                               "(scene-linear float) and .png (sRGB display).",
                               path, ext[0] ? "." : "", ext);
    glint_status st = check_image(path, img, err);
    if (st != GLINT_OK) return st;
    return is_exr ? write_exr(path, img, attrs, attr_count, err)
                  : write_png8(path, img, attrs, attr_count, err);
}

static glint_status write_linear16(const char *path, const struct glint_image *img,
                                   struct glint_error *err)
{
    if (path == nullptr || path[0] == '\0')
        return glint_error_set(err, GLINT_EUSAGE, "An output image path is empty.");
    char ext[16];
    glint_fileio_extension(path, ext, sizeof ext);
    if (std::strcmp(ext, "png") != 0)
        return glint_error_set(err, GLINT_EUSAGE,
                               "%s: a linear 16-bit image must be a .png file.", path);
    glint_status st = check_image(path, img, err);
    if (st != GLINT_OK) return st;

    // No colour transform: code / 65535 is the linear value, as in POV-Ray's
    // `+FN16 File_Gamma=1.0` output.
    const size_t n = static_cast<size_t>(img->width) * static_cast<size_t>(img->height) * 3u;
    std::vector<uint16_t> codes(n);
    for (size_t i = 0; i < n; ++i)
        codes[i] = static_cast<uint16_t>(quantize(static_cast<double>(img->rgb[i]), kMax16));
    ImageSpec spec(img->width, img->height, 3, TypeDesc::UINT16);
    spec.channelnames = {"R", "G", "B"};
    spec.attribute("oiio:ColorSpace", "Linear");
    return write_atomic(path, spec, TypeDesc::UINT16, codes.data(), err);
}

static glint_status read_image(const char *path, struct glint_image *img,
                               struct glint_error *err)
{
    if (img == nullptr)
        return glint_error_set(err, GLINT_EUSAGE, "No image was given to read into.");
    std::memset(img, 0, sizeof *img);
    if (path == nullptr || path[0] == '\0')
        return glint_error_set(err, GLINT_EUSAGE, "An input image path is empty.");

    // Say plainly what is wrong with the path before asking OpenImageIO.
    struct stat sb;
    if (stat(path, &sb) != 0)
        return glint_error_set(err, GLINT_EIO, "%s: cannot open the image (%s).", path,
                               std::strerror(errno));
    if (S_ISDIR(sb.st_mode))
        return glint_error_set(err, GLINT_EIO, "%s: is a directory, not an image.", path);

    std::unique_ptr<ImageInput> in = ImageInput::open(path);
    if (!in)
        return glint_error_set(err, GLINT_EIO, "%s: cannot read the image (%s).", path,
                               OIIO::geterror().c_str());
    const ImageSpec &spec = in->spec();
    const int nch = spec.nchannels;
    if (spec.width <= 0 || spec.height <= 0 || nch <= 0 || spec.depth != 1)
        return glint_error_set(err, GLINT_EIO,
                               "%s: is not a 2D image with pixels (%d x %d x %d, %d channels).",
                               path, spec.width, spec.height, spec.depth, nch);
    // Refuse sizes whose buffers do not fit in memory before allocating.
    const size_t w = static_cast<size_t>(spec.width), h = static_cast<size_t>(spec.height);
    const size_t c = static_cast<size_t>(nch);
    if (w > SIZE_MAX / h || w * h > SIZE_MAX / (sizeof(float) * (c > 3 ? c : 3)))
        return glint_error_set(err, GLINT_EIO, "%s: the image is too large (%d x %d).", path,
                               spec.width, spec.height);

    // Read every channel as float: OpenImageIO divides integer codes by their
    // maximum and applies no colour conversion.
    std::vector<float> all;
    try {
        all.resize(w * h * c);
    } catch (const std::bad_alloc &) {
        return glint_error_set(err, GLINT_ENOMEM, "%s: out of memory reading it.", path);
    }
    if (!in->read_image(0, 0, 0, nch, TypeDesc::FLOAT, all.data())) {
        std::string why = in->geterror();
        return glint_error_set(err, GLINT_EIO, "%s: reading the pixels failed (%s).", path,
                               why.c_str());
    }
    in->close();

    float *rgb = static_cast<float *>(std::malloc(w * h * 3u * sizeof(float)));
    if (rgb == nullptr)
        return glint_error_set(err, GLINT_ENOMEM, "%s: out of memory reading it.", path);
    // Grey (with or without alpha) is expanded to RGB; channels past the third
    // (alpha, depth, ...) are dropped.
    for (size_t p = 0; p < w * h; ++p) {
        const float *src = &all[p * c];
        float *dst = &rgb[p * 3u];
        if (nch < 3) {
            dst[0] = dst[1] = dst[2] = src[0];
        } else {
            dst[0] = src[0];
            dst[1] = src[1];
            dst[2] = src[2];
        }
    }
    img->width = spec.width;
    img->height = spec.height;
    img->rgb = rgb;
    return read_channels(spec, all, img, err);
}

extern "C" glint_status glint_image_write(const char *path, const struct glint_image *img,
                                          const struct glint_image_attr *attrs,
                                          int attr_count, struct glint_error *err)
{
    return glint_image_guard(path, err,
                             [&] { return write_image(path, img, attrs, attr_count, err); });
}

extern "C" glint_status glint_image_write_linear16(const char *path,
                                                   const struct glint_image *img,
                                                   struct glint_error *err)
{
    return glint_image_guard(path, err, [&] { return write_linear16(path, img, err); });
}

extern "C" glint_status glint_image_read(const char *path, struct glint_image *img,
                                         struct glint_error *err)
{
    return glint_image_guard(path, err, [&] { return read_image(path, img, err); });
}

extern "C" glint_status glint_image_display_transform(float *rgb, int width, int height,
                                                       struct glint_error *err)
{
    return glint_image_guard("the display transform", err,
                             [&] { return display_transform(rgb, width, height, err); });
}
