/* glint report: the optics curves (Fresnel, Snell, Beer) as CSV and SVG. The CSV
 * is the one of `glint curves` (optics/curves.h, the functions of src/optics/ that
 * the tracer calls) and the figures are report/figures.h's, the same as
 * `glint curves --plot` draws, so the report shows what the renderer computes in
 * the same columns and pictures the CLI gives. */
#define _POSIX_C_SOURCE 200809L
#include <math.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

#include "optics/curves.h"
#include "report/figures.h"
#include "report/report_internal.h"
#include "util/fileio.h"
#include "util/plot.h"

/* Indices of the course notes' media (air 1, water 1.333, crown glass 1.5; the
 * same values as HARD_CASES.md). */
#define CURVE_IOR_AIR 1.0
#define CURVE_IOR_WATER 1.333
#define CURVE_IOR_GLASS 1.5
/* Angle step of the Fresnel and Snell sweeps: 0.25 degrees gives 361 points, fine
 * enough that the line shows the knee at the critical angle. */
#define CURVE_STEP_DEG 0.25
/* Beer curve: absorption of a reddish-absorbing liquid (per scene unit, R, G, B)
 * over 0..5 units, the size range of the course scenes' objects, in 200 steps. */
#define CURVE_BEER_SIGMA_R 0.9
#define CURVE_BEER_SIGMA_G 0.35
#define CURVE_BEER_SIGMA_B 0.1
#define CURVE_BEER_MAX_DISTANCE 5.0
#define CURVE_BEER_STEPS 200

static void curve_path(char *buf, size_t size, const char *out_dir, const char *id,
                       const char *ext)
{
    snprintf(buf, size, "%s/curves/%s.%s", out_dir, id, ext);
}

static void add_curve(struct glint_report *r, const char *id, const char *title,
                      const char *note)
{
    struct glint_report_curve *c;
    if (r->ncurves >= GLINT_REPORT_CURVES_MAX) return;
    c = &r->curves[r->ncurves++];
    snprintf(c->id, sizeof c->id, "%s", id);
    snprintf(c->title, sizeof c->title, "%s", title);
    snprintf(c->note, sizeof c->note, "%s", note);
}

/* The arguments of one CSV: an angle sweep (n1, n2) or the Beer sweep. */
struct csv_args {
    const char *kind; /* "fresnel", "snell" or "beer" */
    double n1, n2;
    glint_vec3 sigma;
};

/* Writes OUT/curves/ID.csv with optics/curves.h, atomically. */
static glint_status write_csv(const char *out_dir, const char *id, const struct csv_args *a,
                              struct glint_error *err)
{
    char path[GLINT_REPORT_PATH_MAX + 64];
    char *data = NULL;
    size_t len = 0;
    glint_status st;
    FILE *f = open_memstream(&data, &len);
    curve_path(path, sizeof path, out_dir, id, "csv");
    if (f == NULL) return glint_error_set(err, GLINT_EIO, "%s: out of memory.", path);
    if (strcmp(a->kind, "fresnel") == 0)
        st = glint_curves_fresnel_csv(f, a->n1, a->n2, CURVE_STEP_DEG, err);
    else if (strcmp(a->kind, "snell") == 0)
        st = glint_curves_snell_csv(f, a->n1, a->n2, CURVE_STEP_DEG, err);
    else
        st = glint_curves_beer_csv(f, a->sigma, CURVE_BEER_MAX_DISTANCE, CURVE_BEER_STEPS, err);
    if (fclose(f) != 0 && st == GLINT_OK)
        st = glint_error_set(err, GLINT_EIO, "%s: out of memory.", path);
    if (st == GLINT_OK) st = glint_fileio_write_atomic(path, data, len, err);
    free(data);
    return st;
}

/* One figure of the report: its CSV (optics/curves.h), its SVG (report/figures.h)
 * and its entry on the page. */
static glint_status curve(struct glint_report *r, const char *out_dir, const char *id,
                          const char *title, const struct csv_args *a, const char *media,
                          struct glint_error *err)
{
    struct glint_figure fig;
    char path[GLINT_REPORT_PATH_MAX + 64];
    glint_status st = write_csv(out_dir, id, a, err);
    if (st != GLINT_OK) return st;
    if (strcmp(a->kind, "fresnel") == 0)
        st = glint_figure_fresnel(&fig, a->n1, a->n2, CURVE_STEP_DEG, media, err);
    else if (strcmp(a->kind, "snell") == 0)
        st = glint_figure_snell(&fig, a->n1, a->n2, CURVE_STEP_DEG, media, err);
    else
        st = glint_figure_beer(&fig, a->sigma, CURVE_BEER_MAX_DISTANCE, CURVE_BEER_STEPS, err);
    curve_path(path, sizeof path, out_dir, id, "svg");
    if (st == GLINT_OK) st = glint_plot_write_svg(path, &fig.plot, err);
    if (st == GLINT_OK) add_curve(r, id, title, fig.note);
    glint_figure_destroy(&fig);
    return st;
}

glint_status glint_report_write_curves(struct glint_report *r, const char *out_dir,
                                       struct glint_error *err)
{
    const struct csv_args air_glass = {"fresnel", CURVE_IOR_AIR, CURVE_IOR_GLASS, {0, 0, 0}};
    const struct csv_args glass_air = {"fresnel", CURVE_IOR_GLASS, CURVE_IOR_AIR, {0, 0, 0}};
    const struct csv_args air_water = {"snell", CURVE_IOR_AIR, CURVE_IOR_WATER, {0, 0, 0}};
    const struct csv_args water_air = {"snell", CURVE_IOR_WATER, CURVE_IOR_AIR, {0, 0, 0}};
    const struct csv_args beer = {"beer", 0, 0,
                                  {CURVE_BEER_SIGMA_R, CURVE_BEER_SIGMA_G, CURVE_BEER_SIGMA_B}};
    char dir[GLINT_REPORT_PATH_MAX + 16];
    glint_status st;
    snprintf(dir, sizeof dir, "%s/curves", out_dir);
    if ((st = glint_fileio_mkdirs(dir, err)) != GLINT_OK) return st;
    r->ncurves = 0;
    if ((st = curve(r, out_dir, "fresnel-air-glass", "Fresnel reflectance, air to glass (1 to 1.5)",
                    &air_glass, "air to glass", err)) != GLINT_OK ||
        (st = curve(r, out_dir, "fresnel-glass-air", "Fresnel reflectance, glass to air (1.5 to 1)",
                    &glass_air, "glass to air", err)) != GLINT_OK ||
        (st = curve(r, out_dir, "snell-air-water", "Snell refraction, air to water (1 to 1.333)",
                    &air_water, "air to water", err)) != GLINT_OK ||
        (st = curve(r, out_dir, "snell-water-air", "Snell refraction, water to air (1.333 to 1)",
                    &water_air, "water to air", err)) != GLINT_OK)
        return st;
    return curve(r, out_dir, "beer", "Beer-Lambert absorption", &beer, NULL, err);
}
