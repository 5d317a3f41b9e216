/* Test helper: the scene files of scenes/NAME.yaml (sorted), for the tests that
 * walk every scene against povray_refs/. */
#ifndef GLINT_TEST_REFS_COMMON_H
#define GLINT_TEST_REFS_COMMON_H

#include <glob.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

#define REFS_MAX_SCENES 256

struct refs_list {
    int count;
    char root[4096];
    char name[REFS_MAX_SCENES][128]; /* "course-spheres" */
};

/* Fills list from $GLINT_SOURCE_ROOT/scenes/ (every .yaml); returns -1 (after a message)
 * if the root is unknown. */
static inline int refs_list_scenes(struct refs_list *list)
{
    const char *root = getenv("GLINT_SOURCE_ROOT");
    char pattern[4200];
    glob_t g;
    size_t i;
    list->count = 0;
    if (root == NULL || root[0] == '\0') root = GLINT_SOURCE_ROOT;
    snprintf(list->root, sizeof list->root, "%s", root);
    snprintf(pattern, sizeof pattern, "%s/scenes/*.yaml", root);
    if (glob(pattern, 0, NULL, &g) != 0) {
        fprintf(stderr, "no scenes match %s\n", pattern);
        return -1;
    }
    for (i = 0; i < g.gl_pathc && list->count < REFS_MAX_SCENES; i++) {
        const char *b = strrchr(g.gl_pathv[i], '/') + 1;
        size_t n = strlen(b) - strlen(".yaml");
        snprintf(list->name[list->count], sizeof list->name[0], "%.*s", (int)n, b);
        list->count++;
    }
    globfree(&g);
    return 0;
}

#endif
