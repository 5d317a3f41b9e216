// glint image comparison: the thin C++ bridge to OpenImageIO's
// ImageBufAlgo::compare (the engine of idiff) and to color_map/render_text for
// difference heat maps. Reached only through the C functions of compare.h.

// glint's C headers have no extern "C" guards; see image_io.cpp.
#include <cmath>
#include <cstddef>
#include <cstdint>
#include <cstdio>
#include <cstdlib>
#include <cstring>
#include <limits>
#include <stdint.h>

extern "C" {
#include "image/compare.h"
#include "image/image_io.h"
#include "util/fileio.h"
}

#include "image/cxx_guard.hpp"

#include <string>
#include <vector>

#include <OpenImageIO/imagebuf.h>
#include <OpenImageIO/imagebufalgo.h>

using OIIO::ImageBuf;
using OIIO::ImageSpec;
using OIIO::ROI;
using OIIO::TypeDesc;
namespace IBA = OIIO::ImageBufAlgo;

namespace {

// idiff's defaults: any difference above one part in a million warns and fails,
// no pixel may fail, and there is no hard limit.
constexpr double kDefaultWarnThresh = 1e-6;
constexpr double kDefaultFailThresh = 1e-6;
constexpr double kDefaultFailPercent = 0.0;

// Heat-map legend geometry, in pixels. The legend is at least kLegendMinWidth
// wide so that five tick labels of up to 7 characters at kFontSize fit side by
// side even under a small image.
constexpr int kLegendMinWidth = 320;
constexpr int kLegendMargin = 10;   // left/right inset of the colour bar
constexpr int kLegendGap = 6;       // space between the image and the bar
constexpr int kBarHeight = 14;      // height of the colour bar
constexpr int kTickLength = 5;      // tick marks below the bar
constexpr int kFontSize = 13;       // label size (pixels per em)
constexpr int kLabelHeight = 18;    // room below the ticks for one line of labels
constexpr int kTickCount = 5;       // ticks at 0, 1/4, 1/2, 3/4 and 1 of the scale

// Fonts tried for the legend labels, in order: OpenImageIO's default, then
// families that Debian ships (found by OpenImageIO's search of /usr/share/fonts).
const char *const kFonts[] = {"", "DejaVuSans", "LiberationSans-Regular", "DroidSans",
                              "NotoSans-Regular", "FreeSans"};

// Wraps a glint image (3 floats per pixel, top row first) as a read-only
// ImageBuf without copying.
ImageBuf wrap(const struct glint_image *img)
{
    ImageSpec spec(img->width, img->height, 3, TypeDesc::FLOAT);
    spec.channelnames = {"R", "G", "B"};
    return ImageBuf(spec, static_cast<void *>(img->rgb));
}

bool valid_image(const struct glint_image *img)
{
    return img != nullptr && img->rgb != nullptr && img->width > 0 && img->height > 0;
}

glint_status check_pair(const struct glint_image *a, const struct glint_image *b,
                        struct glint_error *err)
{
    if (!valid_image(a) || !valid_image(b))
        return glint_error_set(err, GLINT_EINVALID, "An image to compare has no pixels.");
    if (a->width != b->width || a->height != b->height)
        return glint_error_set(err, GLINT_EINVALID,
                               "The images differ in size (%d x %d against %d x %d); only "
                               "images of the same size can be compared.",
                               a->width, a->height, b->width, b->height);
    return GLINT_OK;
}

bool threshold_ok(double v)
{
    return !std::isnan(v) && v >= 0.0;
}

// The first font of kFonts that OpenImageIO can load, or nullptr.
const char *find_font()
{
    for (const char *font : kFonts) {
        ROI r = IBA::text_size("0.5", kFontSize, font);
        if (r.defined()) return font;
    }
    OIIO::geterror(); // clear the messages of the failed attempts
    return nullptr;
}

// Tick label: the value with at most 3 significant digits ("0", "0.025", "1e-05").
std::string tick_label(double v)
{
    char buf[32];
    std::snprintf(buf, sizeof buf, "%.3g", v);
    return buf;
}

// Draws the legend under the map: the colour bar (x from x0 to x1 inclusive runs
// over 0 .. scale) and ticks at k/4 of the scale, labelled when a font is found.
// Returns the font used, or nullptr when the ticks have no labels.
const char *draw_legend(ImageBuf &canvas, int bar_y, int tick_y, const char *colormap,
                        double scale)
{
    const int cw = canvas.spec().width, ch = canvas.spec().height;
    const int x0 = kLegendMargin, x1 = cw - 1 - kLegendMargin;
    std::vector<float> ramp(static_cast<size_t>(x1 - x0 + 1) * kBarHeight);
    for (int y = 0; y < kBarHeight; ++y)
        for (int x = x0; x <= x1; ++x)
            ramp[static_cast<size_t>(y) * static_cast<size_t>(x1 - x0 + 1) +
                 static_cast<size_t>(x - x0)] =
                static_cast<float>(static_cast<double>(x - x0) / static_cast<double>(x1 - x0));
    ImageBuf R(ImageSpec(x1 - x0 + 1, kBarHeight, 1, TypeDesc::FLOAT), ramp.data());
    ImageBuf bar = IBA::color_map(R, 0, colormap);
    IBA::paste(canvas, x0, bar_y, 0, 0, bar);

    const char *font = find_font();
    const float white[3] = {1.0f, 1.0f, 1.0f};
    for (int k = 0; k < kTickCount; ++k) {
        const double f = static_cast<double>(k) / (kTickCount - 1);
        const int x = x0 + static_cast<int>(std::lround(f * (x1 - x0)));
        IBA::fill(canvas, white, ROI(x, x + 1, tick_y, tick_y + kTickLength, 0, 1, 0, 3));
        if (font != nullptr) {
            std::string label = tick_label(f * scale);
            if (k == kTickCount - 1) label = ">=" + label;
            const IBA::TextAlignX align = k == 0 ? IBA::TextAlignX::Left
                                           : k == kTickCount - 1 ? IBA::TextAlignX::Right
                                                                 : IBA::TextAlignX::Center;
            IBA::render_text(canvas, x, ch - 4, label, kFontSize, font, white, align);
        }
    }
    return font;
}

} // namespace

extern "C" void glint_compare_thresholds_default(struct glint_compare_thresholds *t)
{
    t->warnthresh = kDefaultWarnThresh;
    t->failthresh = kDefaultFailThresh;
    t->failpercent = kDefaultFailPercent;
    t->hardfail = std::numeric_limits<double>::infinity();
}

static glint_status compare_images(const struct glint_image *a, const struct glint_image *b,
                                   const struct glint_compare_thresholds *t,
                                   struct glint_compare_result *res, struct glint_error *err)
{
    struct glint_compare_thresholds defaults;
    glint_compare_thresholds_default(&defaults);
    if (t == nullptr) t = &defaults;
    glint_status st = check_pair(a, b, err);
    if (st != GLINT_OK) return st;
    if (!threshold_ok(t->warnthresh) || !threshold_ok(t->failthresh) ||
        !threshold_ok(t->hardfail) || !threshold_ok(t->failpercent) || t->failpercent > 100.0)
        return glint_error_set(err, GLINT_EINVALID,
                               "Comparison thresholds must be >= 0 and the fail percentage "
                               "between 0 and 100 (got warn %g, fail %g, percent %g, hard %g).",
                               t->warnthresh, t->failthresh, t->failpercent, t->hardfail);

    // Per channel d = |a - b|: mean and RMS over all channel values, the
    // maximum and where it is, and the pixels with any channel over each
    // threshold (ImageBufAlgo::compare, as idiff uses it).
    const ImageBuf A = wrap(a), B = wrap(b);
    IBA::CompareResults cr = IBA::compare(A, B, static_cast<float>(t->failthresh),
                                          static_cast<float>(t->warnthresh));
    const double npels = static_cast<double>(a->width) * static_cast<double>(a->height);

    std::memset(res, 0, sizeof *res);
    res->mean_error = cr.meanerror;
    res->rms_error = cr.rms_error;
    res->psnr_db = cr.PSNR; // 20 log10(1 / RMS): +inf for identical images
    res->max_error = cr.maxerror;
    res->max_x = cr.maxx;
    res->max_y = cr.maxy;
    res->max_c = cr.maxc;
    res->nwarn = static_cast<long long>(cr.nwarn);
    res->nfail = static_cast<long long>(cr.nfail);
    res->warn_percent = 100.0 * static_cast<double>(cr.nwarn) / npels;
    res->fail_percent = 100.0 * static_cast<double>(cr.nfail) / npels;

    // idiff's verdict: fail if more than failpercent of the pixels fail or any
    // difference exceeds hardfail. (idiff 2.4 skips the hardfail test when no
    // pixel is over failthresh, so a hardfail below failthresh does nothing
    // there; glint keeps hardfail's documented meaning.) OpenImageIO reports a
    // non-finite value as an infinite maximum error without counting it as
    // failing, which would let NaN pass; glint fails it.
    const bool too_many = static_cast<double>(cr.nfail) > t->failpercent / 100.0 * npels;
    const bool hard = cr.maxerror > t->hardfail;
    const bool nonfinite = !std::isfinite(cr.maxerror);
    res->pass = !(too_many || hard || nonfinite);
    return GLINT_OK;
}

extern "C" int glint_compare_heatmap_has_labels(void)
{
    return find_font() != nullptr;
}

extern "C" glint_status glint_compare_heatmap(const struct glint_image *a,
                                              const struct glint_image *b, double scale,
                                              const char *path, struct glint_error *err)
{
    return glint_compare_heatmap_map(a, b, scale, "inferno", path, err);
}

static glint_status heatmap_map(const struct glint_image *a, const struct glint_image *b,
                                double scale, const char *colormap, const char *path,
                                struct glint_error *err)
{
    glint_status st = check_pair(a, b, err);
    if (st != GLINT_OK) return st;
    if (colormap == nullptr || (std::strcmp(colormap, "inferno") != 0 &&
                                std::strcmp(colormap, "heat") != 0))
        return glint_error_set(err, GLINT_EUSAGE,
                               "Unknown heat-map colour map '%s'; use inferno or heat.",
                               colormap ? colormap : "");
    if (!(scale > 0.0) || !std::isfinite(scale))
        return glint_error_set(err, GLINT_EINVALID,
                               "The heat-map scale must be a positive number (got %g).", scale);
    char ext[16];
    glint_fileio_extension(path, ext, sizeof ext);
    if (std::strcmp(ext, "png") != 0)
        return glint_error_set(err, GLINT_EUSAGE, "%s: a heat map is written as a .png file.",
                               path);
    st = glint_fileio_check_writable(path, err);
    if (st != GLINT_OK) return st;

    // per pixel e = max over channels |a - b| / scale, clamped to [0, 1];
    // a non-finite difference shows as the top of the map.
    const int w = a->width, h = a->height;
    ImageBuf diff = IBA::maxchan(IBA::absdiff(wrap(a), wrap(b)));
    if (!diff.initialized())
        return glint_error_set(err, GLINT_EIO, "%s: the difference image failed (%s).", path,
                               OIIO::geterror().c_str());
    std::vector<float> e(static_cast<size_t>(w) * static_cast<size_t>(h));
    diff.get_pixels(ROI(0, w, 0, h, 0, 1, 0, 1), TypeDesc::FLOAT, e.data());
    for (float &v : e) {
        double s = static_cast<double>(v) / scale;
        v = std::isfinite(s) ? static_cast<float>(s < 1.0 ? s : 1.0) : 1.0f;
    }

    // Canvas: the map on top, the legend strip below.
    const int cw = w > kLegendMinWidth ? w : kLegendMinWidth;
    const int bar_y = h + kLegendGap;
    const int tick_y = bar_y + kBarHeight;
    const int ch = tick_y + kTickLength + kLabelHeight;
    ImageBuf canvas(ImageSpec(cw, ch, 3, TypeDesc::FLOAT)); // zero: black
    ImageSpec espec(w, h, 1, TypeDesc::FLOAT);
    ImageBuf E(espec, e.data());
    ImageBuf map = IBA::color_map(E, 0, colormap);
    if (!map.initialized() || !IBA::paste(canvas, 0, 0, 0, 0, map))
        return glint_error_set(err, GLINT_EIO, "%s: the colour map failed (%s).", path,
                               OIIO::geterror().c_str());

    const char *font = draw_legend(canvas, bar_y, tick_y, colormap, scale);

    // Written through the same display transform and atomic path as any PNG:
    // the colour map values are linear, so they become sRGB codes.
    std::vector<float> rgb(static_cast<size_t>(cw) * static_cast<size_t>(ch) * 3u);
    canvas.get_pixels(ROI(0, cw, 0, ch, 0, 1, 0, 3), TypeDesc::FLOAT, rgb.data());
    struct glint_image out{}; // no extra channels: a PNG holds the beauty only
    out.width = cw;
    out.height = ch;
    out.rgb = rgb.data();
    char scale_text[64], what[128];
    std::snprintf(scale_text, sizeof scale_text, "%.17g", scale);
    std::snprintf(what, sizeof what, "max over RGB of |A - B| / scale, %s colour map",
                  colormap);
    const struct glint_image_attr attrs[3] = {
        {"glint:heatmap", what},
        {"glint:heatmap_scale", scale_text},
        {"glint:legend", font ? "labelled ticks at 0, 1/4, 1/2, 3/4, 1 of the scale"
                              : "ticks at 0, 1/4, 1/2, 3/4, 1 of the scale; no font, no labels"},
    };
    return glint_image_write(path, &out, attrs, 3, err);
}

extern "C" glint_status glint_compare_images(const struct glint_image *a,
                                             const struct glint_image *b,
                                             const struct glint_compare_thresholds *t,
                                             struct glint_compare_result *res,
                                             struct glint_error *err)
{
    return glint_image_guard("comparing two images", err,
                             [&] { return compare_images(a, b, t, res, err); });
}

extern "C" glint_status glint_compare_heatmap_map(const struct glint_image *a,
                                                  const struct glint_image *b, double scale,
                                                  const char *colormap, const char *path,
                                                  struct glint_error *err)
{
    return glint_image_guard(path, err,
                             [&] { return heatmap_map(a, b, scale, colormap, path, err); });
}
