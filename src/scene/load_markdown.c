/* glint scene file: docs/scene-format.md, written from the loader's field tables
 * (load_table.c, load_field.c), so the documented keys, types, defaults and ranges
 * are the ones the loader applies. The prose that no table holds (the example,
 * the Fresnel modes, the generator's algorithm, measured load times) is here as
 * text. tests/scene/scene_format_doc.c writes or checks the committed file. */
#include <stdio.h>
#include <string.h>

#include "scene/load_internal.h"

static const char intro[] =
    "# Scene file format\n\n"
    "<!-- Generated from the loader's field tables (src/scene/load_table.c) by\n"
    "     `cmake --build --preset release --target scene-format-doc`; do not edit. -->\n\n"
    "A glint scene is one YAML document whose top level is a mapping. `camera` and\n"
    "`objects` are required; every other section is optional and takes the defaults\n"
    "below. Anything the loader does not understand is an error, never ignored:\n"
    "unknown keys, wrong types, missing required keys, duplicate keys, numbers out of\n"
    "range, and names that refer to nothing. Every error is reported as\n\n"
    "```\npath/to/scene.yaml:LINE:COLUMN: what is wrong and what was expected.\n```\n\n"
    "with 1-based line and column of the offending value (or key), for example\n\n"
    "```\nscenes/x.yaml:12:15: radius must be > 0, got -1.\n"
    "scenes/x.yaml:12:5: unknown key 'radus' in sphere (expected center, radius).\n```\n\n"
    "The exit status of `glint` is 3 for an invalid scene and 4 when the file cannot\n"
    "be read (missing, a directory, unreadable) or memory runs out.\n\n"
    "## Example\n\n```yaml\n"
    "image:   {width: 800, height: 600}\n"
    "render:  {max_depth: 5, threshold: 0, spp: 1, shadows: filtered, offset: scaled, "
    "offset_eps: 1e-4}\n"
    "camera:  {position: [0, 2, -8], look_at: [0, 1, 0], up: [0, 1, 0], fov_deg: 60}\n"
    "background: [0.2, 0.3, 0.5]\nambient_ior: 1.0\n"
    "lights:  [{position: [-5, 10, -10], color: [1, 1, 1]}]\nmaterials:\n"
    "  floor:  {checker: {a: [0.9, 0.9, 0.9], b: [0.1, 0.1, 0.1], size: 1}, kd: [0.9, 0.9, "
    "0.9], ka: [0.1, 0.1, 0.1]}\n"
    "  mirror: {reflect: 1}\n"
    "  glass:  {refract: 1, ior: 1.5, ks: [1, 1, 1], shininess: 50, fresnel: schlick2, "
    "absorption: [0.1, 0.2, 0.3]}\n"
    "  liquid: {refract: 1, ior: 1.333}\nobjects:\n"
    "  - {plane: {normal: [0, 1, 0], offset: 0}, material: floor}\n"
    "  - {sphere: {center: [-3, 1, 0], radius: 1}, material: mirror}\n"
    "  - {hollow_sphere: {center: [1, 1, 0], radius: 1, thickness: 0.1}, material: glass, "
    "fill: liquid}\n"
    "  - {sphere_field: {count: 100, seed: 7, min: [-4, 3, 2], max: [4, 5, 6], radius: "
    "[0.05, 0.1]}, material: mirror}\n```\n\n"
    "Flow style (`{...}`, `[...]`) and block style (indented) may be mixed freely.\n\n"
    "## Value types\n\n| type | written as | rules |\n|---|---|---|\n"
    "| number | `1`, `-0.5`, `.5`, `+2`, `1e-4` | an unquoted scalar that is a number to "
    "its last character; finite: `.nan`, `nan`, `.inf`, `1e999` are errors, and so are C "
    "hexadecimal floats such as `0x1p2` |\n"
    "| integer | `5` | unquoted digits with an optional sign; `2.5` and `640px` are errors |\n"
    "| point | `[x, y, z]` | exactly 3 numbers, each with \\|x\\| <= 1e15 |\n"
    "| direction | `[x, y, z]` | exactly 3 numbers, not all zero; normalised on loading, so "
    "any finite size |\n"
    "| colour | `[r, g, b]` | exactly 3 numbers, each in [0, 1e30] (linear RGB) |\n"
    "| name | `glass` | 1 to 63 bytes |\n\n"
    "A number is the whole scalar: `radius: 1 2`, `width: 640px`, `center: [0, 1x, 0]`,\n"
    "`shininess: 1_000` and `ior: \"1.5\"` (quoted, so a string) are errors at that\n"
    "value, for example\n\n```\nscenes/x.yaml:12:15: radius must be a number, got '1 2'.\n```\n\n"
    "### Magnitude limits\n\n"
    "Finite but absurd magnitudes are refused, so that every quantity the tracer\n"
    "computes from a scene stays finite and meaningful. The limits are inclusive.\n\n"
    "| what | keys | limit | why |\n|---|---|---|---|\n";

static const char fresnel_text[] =
    "Fresnel modes: `none` keeps c_reflect and c_refract constant; `constant` uses R0\n"
    "of the interface at every angle; `schlick` is R0 + (1 - R0)(1 - cos_i)^5;\n"
    "`schlick2` is Schlick with cos_t when the ray goes into the lower index, and 1\n"
    "under total internal reflection; `exact` is (Rs + Rp) / 2. With Fresnel, R is\n"
    "computed per hit and c_reflect += R c_refract, c_refract -= R c_refract.\n\n";

static const char field_text[] =
    "The generator, exactly, so that anyone regenerates the same spheres: a 64-bit\n"
    "unsigned state starts at `seed`; each draw is splitmix64 (arithmetic mod 2^64):\n\n"
    "```\nstate += 0x9E3779B97F4A7C15\nz = state\nz = (z ^ (z >> 30)) * 0xBF58476D1CE4E5B9\n"
    "z = (z ^ (z >> 27)) * 0x94D049BB133111EB\ndraw = z ^ (z >> 31)\n"
    "u = (draw >> 11) * 2^-53            # a double in [0, 1)\n```\n\n"
    "Sphere i = 0, 1, ..., count - 1 takes four draws in the order x, y, z, r: its\n"
    "centre is `min + (max - min) * u` on each axis (IEEE double, each operation\n"
    "rounded once, no fused multiply-add), clamped to `max`, and its radius\n"
    "`r0 + (r1 - r0) * u`. Every sphere takes the entry's `material` and reports the\n"
    "entry's line and column. Spheres may overlap; transparent ones that partly overlap\n"
    "are refused by the media check like any others.\n\n"
    "### Size and memory\n\n"
    "A file holds at most 4 194 303 YAML nodes (the tree costs 32 bytes a node, so at\n"
    "most 128 MiB; a sphere written out is about 12 nodes), and a scene at most\n"
    "10 000 000 objects, sphere fields expanded (an object is `sizeof(struct\n"
    "glint_object)` bytes, 64 on x86-64; a box or cylinder also takes its 240- or\n"
    "248-byte record of parameters and transform). A sphere field costs no tree nodes:\n"
    "its spheres go straight into the object array, which is allocated once at its\n"
    "final size.\n\n"
    "Measured with `/usr/bin/time -v glint effects SCENE` (load, media check and effect\n"
    "analysis; release build, gcc 12, a 2-core machine shared with other builds, median\n"
    "of 3 runs):\n\n"
    "| scene | objects | wall time | peak RSS |\n|---|---|---|---|\n"
    "| bench/scenes/spheres-1e4.yaml | 10 001 | 0.12 s | 3.4 MB |\n"
    "| bench/scenes/spheres-1e6.yaml | 1 000 001 | 2.97 s | 96 MB |\n\n";

static const char tail_text[] =
    "## What is not supported\n\n"
    "- YAML aliases (`*name`) are refused (write the value out); anchors alone are\n"
    "  harmless.\n"
    "- One document per file: a second `---` document is an error.\n"
    "- Nesting deeper than 32 levels is refused (a scene needs 5).\n";

static const char *type_name(const struct glint_field *f, char *buf, size_t size)
{
    size_t o = 0;
    int i;
    switch (f->type) {
    case GLINT_FIELD_INT: return "integer";
    case GLINT_FIELD_NUMBER: return "number";
    case GLINT_FIELD_VEC:
        if (f->size == 3) return f->range->type_doc;
        snprintf(buf, size, "%d numbers", f->size);
        return buf;
    case GLINT_FIELD_ENUM:
        for (i = 0; f->names[i] != NULL; i++)
            o += (size_t)snprintf(buf + o, size - o, "%s`%s`", i ? ", " : "one of ", f->names[i]);
        return buf;
    case GLINT_FIELD_SECTION: return "mapping";
    case GLINT_FIELD_SHAPE: return f->label ? f->label : "mapping";
    case GLINT_FIELD_NAME: return "name";
    case GLINT_FIELD_CUSTOM: return f->label ? f->label : ""; /* a reader's own form */
    default: return "";
    }
}

static void default_text(const struct glint_field *f, char *buf, size_t size)
{
    if (f->required) {
        snprintf(buf, size, "required");
    } else if (f->type == GLINT_FIELD_INT) {
        snprintf(buf, size, "%d", (int)f->def[0]);
    } else if (f->type == GLINT_FIELD_NUMBER) {
        snprintf(buf, size, "%g", f->def[0]);
    } else if (f->type == GLINT_FIELD_VEC) {
        snprintf(buf, size, "[%g, %g, %g]", f->def[0], f->def[1], f->def[2]);
    } else if (f->type == GLINT_FIELD_ENUM) {
        snprintf(buf, size, "`%s`", f->names[(int)f->def[0]]);
    } else {
        snprintf(buf, size, "none");
    }
}

static void rule_text(const struct glint_field *f, char *buf, size_t size)
{
    const struct glint_range *r = f->range;
    const char *sign;
    buf[0] = '\0';
    if (f->type == GLINT_FIELD_INT) {
        snprintf(buf, size, "%lld to %lld", f->imin, f->imax);
        return;
    }
    if (r == NULL || (f->type != GLINT_FIELD_NUMBER && f->type != GLINT_FIELD_VEC)) return;
    sign = r->sign == GLINT_SIGN_NONNEG ? ">= 0" : r->sign == GLINT_SIGN_POSITIVE ? "> 0" : "";
    snprintf(buf, size, "%s%s%s%s", f->type == GLINT_FIELD_VEC && (sign[0] || r->text) ? "each " : "",
             sign, sign[0] && r->text ? ", " : "", r->text ? r->text : "");
}

static void write_table(FILE *out, const struct glint_section *sec)
{
    size_t i;
    fprintf(out, "| key | type | default | rule | meaning |\n|---|---|---|---|---|\n");
    for (i = 0; i < sec->count; i++) {
        const struct glint_field *f = &sec->fields[i];
        char type[160], def[64], rule[160];
        default_text(f, def, sizeof def);
        rule_text(f, rule, sizeof rule);
        fprintf(out, "| `%s` | %s | %s | %s | %s |\n", f->key, type_name(f, type, sizeof type),
                def, rule, f->doc);
    }
    fprintf(out, "\n");
    if (sec->doc) fprintf(out, "%s\n\n", sec->doc);
}

/* The keys that use range r, for the limits table: `key` at the top level,
 * `section.key` below it. */
static void keys_using(FILE *out, const struct glint_section *sec, const char *prefix,
                       const struct glint_range *r, int *n)
{
    size_t i;
    for (i = 0; i < sec->count; i++) {
        const struct glint_field *f = &sec->fields[i];
        if (f->range == r) fprintf(out, "%s`%s%s`", (*n)++ ? ", " : "", prefix, f->key);
        if (f->sub != NULL) {
            char p[64];
            snprintf(p, sizeof p, "%s.", f->key);
            keys_using(out, f->sub, p, r, n);
        }
    }
}

static void write_limits(FILE *out)
{
    size_t i;
    for (i = 0; i < glint_load_range_count; i++) {
        const struct glint_range *r = &glint_load_ranges[i];
        int n = 0;
        if (r->name == NULL) continue;
        fprintf(out, "| %s | ", r->name);
        keys_using(out, &glint_load_top, "", r, &n);
        fprintf(out, " | %s%s | %s |\n", r->sign == GLINT_SIGN_NONNEG ? ">= 0, " : "", r->text,
                r->why);
    }
    fprintf(out, "\n");
}

/* A section's table, then a subsection for each nested mapping it has. */
static void write_section(FILE *out, const struct glint_section *sec, int level)
{
    size_t i;
    write_table(out, sec);
    if (sec == &glint_load_material) fputs(fresnel_text, out);
    if (sec == &glint_load_sphere_field) fputs(field_text, out);
    for (i = 0; i < sec->count; i++) {
        const struct glint_field *f = &sec->fields[i];
        if (f->sub == NULL) continue;
        fprintf(out, "%.*s `%s.%s`\n\n", level, "######", sec->name, f->key);
        write_section(out, f->sub, level + 1);
    }
}

glint_status glint_scene_format_write(FILE *out)
{
    size_t i;
    fputs(intro, out);
    write_limits(out);
    fprintf(out, "## Sections\n\n");
    for (i = 0; i < glint_load_top.count; i++) {
        const struct glint_field *f = &glint_load_top.fields[i];
        char def[64], rule[160], type[64];
        fprintf(out, "### `%s` (%s)\n\n", f->key, f->required ? "required" : "optional");
        if (f->sub != NULL) {
            write_section(out, f->sub, 4);
        } else {
            default_text(f, def, sizeof def);
            rule_text(f, rule, sizeof rule);
            fprintf(out, "A %s (%s), default %s: %s.\n\n", type_name(f, type, sizeof type), rule,
                    def, f->doc);
        }
    }
    fputs(tail_text, out);
    return ferror(out) ? GLINT_EIO : GLINT_OK;
}
