/* glint scene loading, stage 0: the libyaml document of a scene file, which gives
 * every node its position (start_mark) so that errors found after libcyaml has
 * loaded the values can still say file:line:col. The document is parsed from the
 * same bytes libcyaml reads. */
#ifndef GLINT_SCENE_LOAD_DOC_H
#define GLINT_SCENE_LOAD_DOC_H

#include <stddef.h>
#include <yaml.h>

/* Value node of key in a mapping node, or NULL (also NULL if map is not a mapping). */
yaml_node_t *glint_scene_doc_map_get(yaml_document_t *doc, yaml_node_t *map,
                                     const char *key);
/* Key node of key in a mapping node, or NULL. */
yaml_node_t *glint_scene_doc_map_key(yaml_document_t *doc, yaml_node_t *map,
                                     const char *key);
/* Item i of a sequence node, or NULL. */
yaml_node_t *glint_scene_doc_seq_get(yaml_document_t *doc, yaml_node_t *seq, size_t i);
/* Number of items of a sequence or pairs of a mapping; 0 for a scalar. */
size_t glint_scene_doc_length(const yaml_node_t *node);

/* Follows a path of schema keys and indices from base: "sphere.radius",
 * "center[1]", "lights[0].color[2]". Returns NULL if any step is missing. */
yaml_node_t *glint_scene_doc_path(yaml_document_t *doc, yaml_node_t *base,
                                  const char *path);

/* 1 if node is a scalar equal to text. */
int glint_scene_doc_scalar_is(const yaml_node_t *node, const char *text);

/* Writes a short printable form of a scalar's text into buf ('?' for control
 * bytes, "..." when cut): safe to put in a message whatever the input was. */
void glint_scene_doc_quote(const unsigned char *text, size_t len, char *buf,
                           size_t size);

/* What a node is, for "got ..." in messages: "'abc'" for a scalar, "nothing"
 * for an empty plain scalar, "a list", "a mapping". */
void glint_scene_doc_describe(const yaml_node_t *node, char *buf, size_t size);

#endif
