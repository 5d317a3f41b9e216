/* glint report: DoLP and AoLP images of a Stokes render (polar.h). */
#define _POSIX_C_SOURCE 200809L
#include "report/polar.h"

#include <math.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

#include "image/image_io.h"
#include "image/png_write.h"
#include "util/fileio.h"
#include "util/vec3.h"

/* viridis (matplotlib's default colour map, perceptually uniform, readable in
 * grey and by colour-blind readers) at 9 equally spaced stops, sRGB codes;
 * between stops it is interpolated linearly in sRGB. */
static const uint8_t VIRIDIS[9][3] = {
    {0x44, 0x01, 0x54}, {0x47, 0x2d, 0x7b}, {0x3b, 0x52, 0x8b}, {0x2c, 0x72, 0x8e},
    {0x21, 0x91, 0x8c}, {0x28, 0xae, 0x80}, {0x5e, 0xc9, 0x62}, {0xad, 0xdc, 0x30},
    {0xfd, 0xe7, 0x25},
};

/* The colour bars' size in pixels (the bar is drawn left to right). */
#define BAR_WIDTH 256
#define BAR_HEIGHT 16

static uint8_t code(double v)
{
    v = v < 0.0 ? 0.0 : (v > 255.0 ? 255.0 : v);
    return (uint8_t)lround(v);
}

void glint_report_polar_viridis(double t, uint8_t rgb[3])
{
    double x;
    int i, c;
    if (!(t > 0.0)) t = 0.0; /* NaN too */
    if (t > 1.0) t = 1.0;
    x = t * 8.0;
    i = (int)x;
    if (i > 7) i = 7;
    x -= (double)i;
    for (c = 0; c < 3; c++)
        rgb[c] = code((1.0 - x) * VIRIDIS[i][c] + x * VIRIDIS[i + 1][c]);
}

/* HSV with full saturation and value: hue h in [0, 6) sextants. The angle's
 * period is 180 deg, so hue = 2 (angle + 90): -90 and 90 deg are both red,
 * 0 deg (horizontal) cyan, +-45 deg chartreuse and violet. */
void glint_report_polar_hue(double angle_deg, uint8_t rgb[3])
{
    double h = fmod((angle_deg + 90.0) / 30.0, 6.0), f;
    int sextant;
    if (!(h >= 0.0)) h = h + 6.0; /* negative angles below -90, and NaN */
    if (!(h >= 0.0 && h < 6.0)) h = 0.0;
    sextant = (int)h;
    f = h - (double)sextant;
    {
        const double up = 255.0 * f, down = 255.0 * (1.0 - f);
        const double r[6] = {255.0, down, 0.0, 0.0, up, 255.0};
        const double g[6] = {up, 255.0, 255.0, down, 0.0, 0.0};
        const double b[6] = {0.0, 0.0, up, 255.0, 255.0, down};
        rgb[0] = code(r[sextant]);
        rgb[1] = code(g[sextant]);
        rgb[2] = code(b[sextant]);
    }
}

static double finite_or_zero(float v)
{
    return isfinite(v) ? (double)v : 0.0;
}

/* Component k of the luminance Stokes vector at pixel i. */
static double luma(float *const ch[3], size_t i)
{
    return GLINT_REPORT_LUMA_R * finite_or_zero(ch[0][i]) +
           GLINT_REPORT_LUMA_G * finite_or_zero(ch[1][i]) +
           GLINT_REPORT_LUMA_B * finite_or_zero(ch[2][i]);
}

/* The 12 Stokes planes of img, ch[k][c]; GLINT_EINVALID naming a missing one. */
static glint_status stokes_planes(const struct glint_image *img, float *ch[4][3],
                                  struct glint_error *err)
{
    static const char colour[3] = {'R', 'G', 'B'};
    int k, c;
    for (k = 0; k < 4; k++)
        for (c = 0; c < 3; c++) {
            char name[16];
            snprintf(name, sizeof name, "stokes.S%d.%c", k, colour[c]);
            if ((ch[k][c] = glint_image_find_channel(img, name)) == NULL)
                return glint_error_set(err, GLINT_EINVALID,
                                       "The render has no channel %s (not a Stokes render).",
                                       name);
        }
    return GLINT_OK;
}

int glint_report_polar_pixel(const struct glint_image *img, int x, int y, double s[4])
{
    float *ch[4][3];
    struct glint_error err;
    size_t i;
    int k;
    if (x < 0 || y < 0 || x >= img->width || y >= img->height ||
        stokes_planes(img, ch, &err) != GLINT_OK)
        return -1;
    i = (size_t)y * (size_t)img->width + (size_t)x;
    for (k = 0; k < 4; k++) s[k] = luma(ch[k], i);
    return 0;
}

glint_status glint_report_polar_compute(const struct glint_image *img,
                                        struct glint_report_polar *p, struct glint_error *err)
{
    float *ch[4][3];
    size_t n = (size_t)img->width * (size_t)img->height, i;
    glint_status st;
    memset(p, 0, sizeof *p);
    if ((st = stokes_planes(img, ch, err)) != GLINT_OK) return st;
    p->dolp = malloc(n * sizeof *p->dolp);
    p->aolp_deg = malloc(n * sizeof *p->aolp_deg);
    if (p->dolp == NULL || p->aolp_deg == NULL) {
        glint_report_polar_destroy(p);
        return glint_error_set(err, GLINT_ENOMEM, "Not enough memory for the DoLP image.");
    }
    p->width = img->width;
    p->height = img->height;
    for (i = 0; i < n; i++) {
        double s0 = luma(ch[0], i), s1 = luma(ch[1], i), s2 = luma(ch[2], i);
        /* no light (or a negative S0 from rounding): no polarization */
        double d = s0 > 0.0 ? hypot(s1, s2) / s0 : 0.0;
        /* the float channels round S0, S1, S2 by 2^-24 each, so fully polarized
           light can come out at 1 + 1e-7: the degree is at most 1 */
        p->dolp[i] = isfinite(d) ? fmin(d, 1.0) : 0.0;
        p->aolp_deg[i] = p->dolp[i] > 0.0 ? atan2(s2, s1) * (90.0 / GLINT_PI) : 0.0;
    }
    return GLINT_OK;
}

void glint_report_polar_destroy(struct glint_report_polar *p)
{
    if (p == NULL) return;
    free(p->dolp);
    free(p->aolp_deg);
    p->dolp = p->aolp_deg = NULL;
}

/* ---- writing ---- */

static glint_status png_stream(FILE *out, const char *path, const void *ctx,
                               struct glint_error *err)
{
    return glint_png_write(out, path, ctx, err);
}

/* 8-bit sRGB codes (3 per pixel) as a PNG, atomically. */
static glint_status write_codes(const char *dir, const char *file, const uint8_t *codes,
                                int width, int height, struct glint_error *err)
{
    char path[4096];
    struct glint_png_spec spec;
    memset(&spec, 0, sizeof spec);
    spec.width = width;
    spec.height = height;
    spec.bit_depth = 8;
    spec.codes = codes;
    spec.srgb = 1;
    snprintf(path, sizeof path, "%s/%s", dir, file);
    return glint_fileio_write_stream(path, png_stream, &spec, err);
}

static void dolp_colour(double dolp, double aolp_deg, uint8_t rgb[3])
{
    (void)aolp_deg;
    glint_report_polar_viridis(dolp, rgb);
}

static void aolp_colour(double dolp, double aolp_deg, uint8_t rgb[3])
{
    if (dolp < GLINT_REPORT_AOLP_MIN_DOLP)
        rgb[0] = rgb[1] = rgb[2] = GLINT_REPORT_AOLP_GREY;
    else
        glint_report_polar_hue(aolp_deg, rgb);
}

typedef void (*colour_fn)(double dolp, double aolp_deg, uint8_t rgb[3]);

/* One map of p into dir/file. */
static glint_status write_map(const struct glint_report_polar *p, colour_fn colour,
                              const char *dir, const char *file, struct glint_error *err)
{
    size_t n = (size_t)p->width * (size_t)p->height, i;
    uint8_t *codes = malloc(3 * n);
    glint_status st;
    if (codes == NULL) return glint_error_set(err, GLINT_ENOMEM, "Not enough memory for %s.", file);
    for (i = 0; i < n; i++) colour(p->dolp[i], p->aolp_deg[i], &codes[3 * i]);
    st = write_codes(dir, file, codes, p->width, p->height, err);
    free(codes);
    return st;
}

/* A colour bar: column x shows the value at t = (x + 0.5) / BAR_WIDTH of the
 * range, DoLP t (AoLP at full polarization) or AoLP -90 + 180 t. */
static glint_status write_bar(colour_fn colour, int is_angle, const char *dir, const char *file,
                              struct glint_error *err)
{
    uint8_t codes[3 * BAR_WIDTH * BAR_HEIGHT];
    int x, y;
    for (x = 0; x < BAR_WIDTH; x++) {
        double t = ((double)x + 0.5) / BAR_WIDTH;
        uint8_t rgb[3];
        if (is_angle)
            colour(1.0, -90.0 + 180.0 * t, rgb);
        else
            colour(t, 0.0, rgb);
        for (y = 0; y < BAR_HEIGHT; y++) memcpy(&codes[3 * (y * BAR_WIDTH + x)], rgb, 3);
    }
    return write_codes(dir, file, codes, BAR_WIDTH, BAR_HEIGHT, err);
}

/* polar.exr: DoLP as a grey beauty, AoLP in degrees as channel polar.aolp_deg. */
static glint_status write_values(const struct glint_report_polar *p, const char *dir,
                                 struct glint_error *err)
{
    struct glint_image img = {0};
    size_t n = (size_t)p->width * (size_t)p->height, i;
    float *aolp;
    char path[4096];
    glint_status st = glint_image_create(&img, p->width, p->height, err);
    if (st == GLINT_OK) st = glint_image_add_channel(&img, "polar.aolp_deg", &aolp, err);
    if (st == GLINT_OK) {
        for (i = 0; i < n; i++) {
            img.rgb[3 * i] = img.rgb[3 * i + 1] = img.rgb[3 * i + 2] = (float)p->dolp[i];
            aolp[i] = (float)p->aolp_deg[i];
        }
        snprintf(path, sizeof path, "%s/polar.exr", dir);
        st = glint_image_write(path, &img, NULL, 0, err);
    }
    glint_image_destroy(&img);
    return st;
}

glint_status glint_report_polar_write(const struct glint_report_polar *p, const char *dir,
                                      struct glint_error *err)
{
    glint_status st = write_map(p, dolp_colour, dir, "dolp.png", err);
    if (st == GLINT_OK) st = write_map(p, aolp_colour, dir, "aolp.png", err);
    if (st == GLINT_OK) st = write_bar(dolp_colour, 0, dir, "dolp-bar.png", err);
    if (st == GLINT_OK) st = write_bar(aolp_colour, 1, dir, "aolp-bar.png", err);
    if (st == GLINT_OK) st = write_values(p, dir, err);
    return st;
}
