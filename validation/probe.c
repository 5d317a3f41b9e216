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

const struct glint_raytree_node *glint_val_child(const struct glint_raytree *tree, int parent,
                                                 enum glint_ray_kind kind)
{
    int j;
    for (j = 0; j < tree->count; j++)
        if (tree->nodes[j].parent == parent && tree->nodes[j].kind == kind) return &tree->nodes[j];
    return NULL;
}

const struct glint_raytree_node *glint_val_follow(const struct glint_raytree *tree,
                                                  const enum glint_ray_kind *kinds, int steps)
{
    const struct glint_raytree_node *at = tree->count > 0 ? &tree->nodes[0] : NULL;
    int s;
    for (s = 0; s < steps && at; s++) at = glint_val_child(tree, at->id, kinds[s]);
    return at;
}

struct glint_raytree glint_val_tree(void)
{
    static struct glint_raytree_node nodes[GLINT_VAL_TREE_NODES];
    struct glint_raytree t = {.nodes = nodes, .capacity = GLINT_VAL_TREE_NODES};
    return t;
}
