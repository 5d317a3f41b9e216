#include "util/json.h"

#include <math.h>
#include <stdlib.h>
#include <string.h>

#include "util/fileio.h"

json_t *glint_json_number(double v)
{
    return isfinite(v) ? json_real(v) : json_null();
}

glint_status glint_json_write_file(const char *path, const json_t *root,
                                   struct glint_error *err)
{
    char *text;
    size_t len;
    glint_status st;
    if (root == NULL || (text = json_dumps(root, GLINT_JSON_FLAGS)) == NULL)
        return glint_error_set(err, GLINT_ENOMEM, "%s: out of memory building the JSON.", path);
    len = strlen(text);
    /* json_dumps leaves room for nothing more: append the newline on a copy */
    {
        char *line = realloc(text, len + 2);
        if (line == NULL) {
            free(text);
            return glint_error_set(err, GLINT_ENOMEM, "%s: out of memory building the JSON.",
                                   path);
        }
        text = line;
    }
    text[len++] = '\n';
    text[len] = '\0';
    st = glint_fileio_write_atomic(path, text, len, err);
    free(text);
    return st;
}

glint_status glint_json_write_stream(FILE *f, const json_t *root, const char *what,
                                     struct glint_error *err)
{
    if (root == NULL)
        return glint_error_set(err, GLINT_ENOMEM, "%s: out of memory building the JSON.", what);
    if (json_dumpf(root, f, GLINT_JSON_FLAGS) != 0 || fputc('\n', f) == EOF)
        return glint_error_set(err, GLINT_EIO, "%s: writing the JSON failed.", what);
    return GLINT_OK;
}

glint_status glint_json_read_file(const char *path, json_t **root, struct glint_error *err)
{
    char *text = NULL;
    size_t len = 0;
    json_error_t je;
    glint_status st = glint_fileio_read_all(path, &text, &len, err);
    *root = NULL;
    if (st != GLINT_OK) return st;
    *root = json_loadb(text, len, 0, &je);
    free(text);
    if (*root == NULL)
        return glint_error_set(err, GLINT_EINVALID, "%s:%d:%d: not valid JSON: %s.", path,
                               je.line, je.column, je.text);
    return GLINT_OK;
}

double glint_json_get_number(const json_t *obj, const char *key, double fallback)
{
    const json_t *v = json_object_get(obj, key);
    return json_is_number(v) ? json_number_value(v) : fallback;
}
