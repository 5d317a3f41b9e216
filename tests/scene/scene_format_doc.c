#define _POSIX_C_SOURCE 200809L /* open_memstream */
/* docs/scene-format.md from the loader's field tables.
 *   scene_format_doc OUT.md           writes the document (target scene-format-doc)
 *   scene_format_doc --check FILE.md  exit 0 if FILE.md is what the tables give,
 *                                     1 (with the first differing line) if not
 * The ctest scene_format_doc_current runs the check on the committed file, so the
 * documentation cannot drift from the loader. */
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

#include "scene/load_internal.h"

/* The first line where a and b differ (1-based), 0 if they are equal. */
static size_t first_difference(const char *a, size_t na, const char *b, size_t nb)
{
    size_t i, line = 1;
    for (i = 0; i < na && i < nb; i++) {
        if (a[i] != b[i]) return line;
        if (a[i] == '\n') line++;
    }
    return na == nb ? 0 : line;
}

int main(int argc, char **argv)
{
    char *doc = NULL, *committed;
    size_t len = 0, clen;
    FILE *mem, *f;
    int check = argc == 3 && strcmp(argv[1], "--check") == 0;
    if (argc != 2 && !check) {
        fprintf(stderr, "usage: scene_format_doc OUT.md | --check FILE.md\n");
        return 2;
    }
    mem = open_memstream(&doc, &len);
    if (mem == NULL || glint_scene_format_write(mem) != GLINT_OK || fclose(mem) != 0) {
        fprintf(stderr, "scene_format_doc: could not generate the document\n");
        return 4;
    }
    f = fopen(argv[argc - 1], check ? "rb" : "wb");
    if (f == NULL) {
        perror(argv[argc - 1]);
        return 4;
    }
    if (!check) {
        int bad = fwrite(doc, 1, len, f) != len;
        bad |= fclose(f) != 0;
        free(doc);
        return bad ? 4 : 0;
    }
    committed = malloc(len + 2);
    clen = committed ? fread(committed, 1, len + 1, f) : 0;
    fclose(f);
    if (committed == NULL || first_difference(doc, len, committed, clen) != 0) {
        fprintf(stderr,
                "%s differs from the loader's tables at line %zu; regenerate it with "
                "`cmake --build --preset release --target scene-format-doc`.\n",
                argv[2], committed ? first_difference(doc, len, committed, clen) : (size_t)1);
        free(committed);
        free(doc);
        return 1;
    }
    free(committed);
    free(doc);
    return 0;
}
