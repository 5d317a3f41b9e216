#include "util/names.h"

#include <stdio.h>
#include <string.h>

const char *glint_names_name(const struct glint_name *table, size_t count, int value,
                             const char *fallback)
{
    size_t k;
    for (k = 0; k < count; k++)
        if (table[k].value == value) return table[k].name;
    return fallback;
}

int glint_names_value(const struct glint_name *table, size_t count, const char *name,
                      size_t len, int *value)
{
    size_t k;
    if (len == (size_t)-1) len = strlen(name);
    for (k = 0; k < count; k++)
        if (strlen(table[k].name) == len && strncmp(table[k].name, name, len) == 0) {
            *value = table[k].value;
            return 1;
        }
    return 0;
}

void glint_names_list(const struct glint_name *table, size_t count, const char *sep,
                      char *out, size_t size)
{
    size_t k, used = 0;
    if (size == 0) return;
    out[0] = '\0';
    for (k = 0; k < count && used < size; k++) {
        int n = snprintf(out + used, size - used, "%s%s", k ? sep : "", table[k].name);
        if (n < 0) break;
        used += (size_t)n;
    }
}
