/* glint names: the one helper behind every enum <-> name table (cost knobs, Fresnel
 * modes, ray kinds, ...). A table is a static const array of {value, name} rows;
 * the helpers look a value or a name up in it, so each table is written once and
 * both directions agree. */
#ifndef GLINT_NAMES_H
#define GLINT_NAMES_H

#include <stddef.h>

struct glint_name {
    int value;
    const char *name;
};

/* Number of rows of a table declared as an array. */
#define GLINT_NAMES_COUNT(table) (sizeof(table) / sizeof((table)[0]))

/* The name of value in the table, or fallback when no row has it. */
const char *glint_names_name(const struct glint_name *table, size_t count, int value,
                             const char *fallback);

/* Looks up the first len bytes of name (len (size_t)-1: the whole string). 1 and
 * *value set when a row matches, 0 otherwise (*value untouched). */
int glint_names_value(const struct glint_name *table, size_t count, const char *name,
                      size_t len, int *value);

/* The names of the table joined by sep ("depth, threshold, ...") into out;
 * truncated (never overflowing) when out is too small. */
void glint_names_list(const struct glint_name *table, size_t count, const char *sep,
                      char *out, size_t size);

#endif
