/* glint JSON: every JSON file glint writes or reads goes through jansson (Debian's
 * libjansson-dev) and these few helpers, so escaping, number formatting and
 * atomic writing are done once. Numbers are written with 17 significant digits
 * (jansson's JSON_REAL_PRECISION(17), the %.17g of DESIGN.md), so every double
 * reads back bit for bit; keys keep the order they were added in. */
#ifndef GLINT_JSON_H
#define GLINT_JSON_H

#include <jansson.h>
#include <stdio.h>

#include "util/error.h"

/* Indented by two spaces, keys in insertion order, doubles round-trip. */
#define GLINT_JSON_FLAGS (JSON_INDENT(2) | JSON_PRESERVE_ORDER | JSON_REAL_PRECISION(17))

/* A JSON number, or null when v is not finite (JSON has no NaN or infinity: a
 * missing measurement or the PSNR of identical images). NULL only when out of memory. */
json_t *glint_json_number(double v);

/* Writes root (plus a final newline) to path atomically. root NULL means building
 * it ran out of memory: GLINT_ENOMEM. root is not freed. */
glint_status glint_json_write_file(const char *path, const json_t *root,
                                   struct glint_error *err);

/* Writes root (plus a final newline) to f; GLINT_EIO when writing fails. */
glint_status glint_json_write_stream(FILE *f, const json_t *root, const char *what,
                                     struct glint_error *err);

/* Reads and parses path; *root is the caller's (json_decref). GLINT_EIO when the
 * file cannot be read, GLINT_EINVALID (with line:column) when it is not JSON. */
glint_status glint_json_read_file(const char *path, json_t **root, struct glint_error *err);

/* The number at key of obj (integer or real), or fallback when absent or not a number. */
double glint_json_get_number(const json_t *obj, const char *key, double fallback);

#endif
