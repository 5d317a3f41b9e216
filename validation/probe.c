/* glint validation: scenes from text and paths through a traced ray tree. */
#include "probe.h"

#include <stdio.h>
#include <string.h>

#include "glint/scene.h"

struct glint_scene *glint_val_scene(const char *text, const char *name)
{
    struct glint_scene *s = NULL;
    struct glint_error err;
    if (glint_scene_load_string(text, strlen(text), name, &s, &err) != GLINT_OK) {
        fprintf(stderr, "%s: %s\n", name, err.message);
        return NULL;
    }
    return s;
}

struct glint_raytree glint_val_tree(void)
{
    static struct glint_raytree_node nodes[GLINT_VAL_TREE_NODES];
    struct glint_raytree t = {.nodes = nodes, .capacity = GLINT_VAL_TREE_NODES};
    return t;
}
