/* glint scene loading: libyaml document helpers (see load_doc.h). */
#include "scene/load_doc.h"

#include <stdio.h>
#include <stdlib.h>
#include <string.h>

/* Longest piece of user text quoted in a message; longer text is cut so a
 * message stays one readable line whatever the file holds. */
#define QUOTE_MAX 40

static int key_equals(const yaml_node_t *node, const char *key)
{
    size_t n = strlen(key);
    return node != NULL && node->type == YAML_SCALAR_NODE &&
           node->data.scalar.length == n &&
           memcmp(node->data.scalar.value, key, n) == 0;
}

static yaml_node_pair_t *find_pair(yaml_document_t *doc, yaml_node_t *map,
                                   const char *key)
{
    yaml_node_pair_t *p;
    if (map == NULL || map->type != YAML_MAPPING_NODE) return NULL;
    for (p = map->data.mapping.pairs.start; p < map->data.mapping.pairs.top; p++)
        if (key_equals(yaml_document_get_node(doc, p->key), key)) return p;
    return NULL;
}

yaml_node_t *glint_scene_doc_map_get(yaml_document_t *doc, yaml_node_t *map,
                                     const char *key)
{
    yaml_node_pair_t *p = find_pair(doc, map, key);
    return p ? yaml_document_get_node(doc, p->value) : NULL;
}

yaml_node_t *glint_scene_doc_map_key(yaml_document_t *doc, yaml_node_t *map,
                                     const char *key)
{
    yaml_node_pair_t *p = find_pair(doc, map, key);
    return p ? yaml_document_get_node(doc, p->key) : NULL;
}

yaml_node_t *glint_scene_doc_seq_get(yaml_document_t *doc, yaml_node_t *seq, size_t i)
{
    if (seq == NULL || seq->type != YAML_SEQUENCE_NODE) return NULL;
    if (i >= (size_t)(seq->data.sequence.items.top - seq->data.sequence.items.start))
        return NULL;
    return yaml_document_get_node(doc, seq->data.sequence.items.start[i]);
}

size_t glint_scene_doc_length(const yaml_node_t *node)
{
    if (node == NULL) return 0;
    if (node->type == YAML_SEQUENCE_NODE)
        return (size_t)(node->data.sequence.items.top - node->data.sequence.items.start);
    if (node->type == YAML_MAPPING_NODE)
        return (size_t)(node->data.mapping.pairs.top - node->data.mapping.pairs.start);
    return 0;
}

yaml_node_t *glint_scene_doc_path(yaml_document_t *doc, yaml_node_t *base,
                                  const char *path)
{
    yaml_node_t *node = base;
    const char *p = path;
    while (node != NULL && *p != '\0') {
        if (*p == '.') {
            p++;
        } else if (*p == '[') {
            char *end;
            unsigned long i = strtoul(p + 1, &end, 10);
            if (*end != ']') return NULL;
            node = glint_scene_doc_seq_get(doc, node, (size_t)i);
            p = end + 1;
        } else {
            char key[64];
            size_t n = strcspn(p, ".[");
            if (n >= sizeof key) return NULL;
            memcpy(key, p, n);
            key[n] = '\0';
            node = glint_scene_doc_map_get(doc, node, key);
            p += n;
        }
    }
    return node;
}

int glint_scene_doc_scalar_is(const yaml_node_t *node, const char *text)
{
    return key_equals(node, text);
}

void glint_scene_doc_quote(const unsigned char *text, size_t len, char *buf,
                           size_t size)
{
    size_t i, o = 0;
    if (size == 0) return;
    for (i = 0; i < len && o + 4 < size; i++) {
        if (i == QUOTE_MAX) {
            memcpy(buf + o, "...", 3);
            o += 3;
            break;
        }
        buf[o++] = (text[i] < 0x20 || text[i] == 0x7f) ? '?' : (char)text[i];
    }
    buf[o] = '\0';
}

void glint_scene_doc_describe(const yaml_node_t *node, char *buf, size_t size)
{
    char q[QUOTE_MAX + 8];
    if (node == NULL) {
        snprintf(buf, size, "nothing");
    } else if (node->type == YAML_SEQUENCE_NODE) {
        snprintf(buf, size, "a list");
    } else if (node->type == YAML_MAPPING_NODE) {
        snprintf(buf, size, "a mapping");
    } else if (node->data.scalar.length == 0 &&
               node->data.scalar.style == YAML_PLAIN_SCALAR_STYLE) {
        snprintf(buf, size, "nothing");
    } else {
        char *end;
        glint_scene_doc_quote(node->data.scalar.value, node->data.scalar.length, q,
                              sizeof q);
        /* a plain number reads best as written ("got -1"); other text is quoted */
        if (node->data.scalar.style == YAML_PLAIN_SCALAR_STYLE && q[0] != '\0' &&
            (strtod(q, &end), *end == '\0'))
            snprintf(buf, size, "%s", q);
        else
            snprintf(buf, size, "'%s'", q);
    }
}
