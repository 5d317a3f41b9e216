/* glint scene loading: the YAML text in one pass of libyaml's event parser, into
 * a compact tree whose every node keeps the line and column of its start mark.
 * Building the tree here (rather than with yaml_parser_load) lets the loader see
 * what the document API hides: an alias (at its own position), a second
 * document, and the size of the tree, which it bounds (GLINT_SCENE_NODES_MAX). */
#include "scene/load_internal.h"

#include <stdarg.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>
#include <yaml.h>

/* Deepest nesting accepted. A scene needs 5 levels; the bound keeps the checks
 * below cheap and their recursion shallow whatever the input. */
#define NESTING_MAX 32
/* Longest piece of user text quoted in a message; longer text is cut so a
 * message stays one readable line whatever the file holds. */
#define QUOTE_MAX 40

/* ---- messages ---------------------------------------------------------------- */

glint_status glint_load_fail_pos(struct glint_load *ld, glint_status st, unsigned long line,
                                 unsigned long col, const char *fmt, ...)
{
    char msg[GLINT_ERROR_MESSAGE_MAX];
    va_list ap;
    va_start(ap, fmt);
    vsnprintf(msg, sizeof msg, fmt, ap);
    va_end(ap);
    return glint_error_set(ld->err, st, "%s:%lu:%lu: %s", ld->name, line, col, msg);
}

glint_status glint_load_fail(struct glint_load *ld, uint32_t node, const char *fmt, ...)
{
    char msg[GLINT_ERROR_MESSAGE_MAX];
    unsigned long line = 1, col = 1;
    va_list ap;
    va_start(ap, fmt);
    vsnprintf(msg, sizeof msg, fmt, ap);
    va_end(ap);
    if (node != 0) {
        line = (unsigned long)ld->tree.nodes[node].line + 1;
        col = (unsigned long)ld->tree.nodes[node].col + 1;
    }
    return glint_load_fail_pos(ld, GLINT_EINVALID, line, col, "%s", msg);
}

glint_status glint_load_nomem(struct glint_load *ld, uint32_t node, const char *what)
{
    unsigned long line = node ? (unsigned long)ld->tree.nodes[node].line + 1 : 1;
    unsigned long col = node ? (unsigned long)ld->tree.nodes[node].col + 1 : 1;
    return glint_load_fail_pos(ld, GLINT_ENOMEM, line, col, "out of memory %s.", what);
}

void glint_load_quote(const char *text, size_t len, char *buf, size_t size)
{
    size_t i, o = 0;
    if (size == 0) return;
    for (i = 0; i < len && o + 4 < size; i++) {
        unsigned char ch = (unsigned char)text[i];
        if (i == QUOTE_MAX) {
            memcpy(buf + o, "...", 3);
            o += 3;
            break;
        }
        buf[o++] = (ch < 0x20 || ch == 0x7f) ? '?' : (char)ch;
    }
    buf[o] = '\0';
}

void glint_load_describe(const struct glint_load *ld, uint32_t node, char *buf, size_t size)
{
    const struct glint_tnode *n = &ld->tree.nodes[node];
    char q[QUOTE_MAX + 8], *end;
    if (node == 0 || (n->type == GLINT_TNODE_SCALAR && n->len == 0 && n->plain)) {
        snprintf(buf, size, "nothing");
        return;
    }
    if (n->type != GLINT_TNODE_SCALAR) {
        snprintf(buf, size, "%s", n->type == GLINT_TNODE_SEQUENCE ? "a list" : "a mapping");
        return;
    }
    glint_load_quote(glint_load_text(ld, node), n->len, q, sizeof q);
    /* a plain number reads best as written ("got -1"); other text is quoted */
    if (n->plain && q[0] != '\0' && (strtod(q, &end), *end == '\0'))
        snprintf(buf, size, "%s", q);
    else
        snprintf(buf, size, "'%s'", q);
}

uint32_t glint_load_map_get(const struct glint_load *ld, uint32_t map, const char *key,
                            uint32_t *key_node)
{
    size_t n = strlen(key);
    uint32_t k;
    if (key_node) *key_node = 0;
    if (map == 0 || ld->tree.nodes[map].type != GLINT_TNODE_MAPPING) return 0;
    for (k = ld->tree.nodes[map].first; k != 0; k = ld->tree.nodes[ld->tree.nodes[k].next].next) {
        const struct glint_tnode *kn = &ld->tree.nodes[k];
        if (kn->type == GLINT_TNODE_SCALAR && kn->len == n &&
            memcmp(glint_load_text(ld, k), key, n) == 0) {
            if (key_node) *key_node = k;
            return kn->next;
        }
    }
    return 0;
}

/* ---- building ------------------------------------------------------------------ */

/* Line and column (1-based) of a byte offset, for reader errors, which libyaml
 * reports by offset only. Columns count characters, not UTF-8 continuation bytes. */
static void offset_position(const char *text, size_t len, size_t offset, unsigned long *line,
                            unsigned long *col)
{
    size_t i;
    *line = 1;
    *col = 1;
    if (offset > len) offset = len;
    for (i = 0; i < offset; i++) {
        if (text[i] == '\n') {
            (*line)++;
            *col = 1;
        } else if (((unsigned char)text[i] & 0xC0) != 0x80) {
            (*col)++;
        }
    }
}

static glint_status parser_failure(struct glint_load *ld, const yaml_parser_t *p,
                                   const char *text, size_t len)
{
    unsigned long line, col;
    const char *problem = p->problem ? p->problem : "unknown problem";
    if (p->error == YAML_MEMORY_ERROR) return glint_load_nomem(ld, 0, "while parsing the scene file");
    if (p->error == YAML_READER_ERROR) {
        offset_position(text, len, p->problem_offset, &line, &col);
        return glint_load_fail_pos(ld, GLINT_EINVALID, line, col,
                                   "malformed YAML: %s (the file must be UTF-8 text).", problem);
    }
    line = (unsigned long)p->problem_mark.line + 1;
    col = (unsigned long)p->problem_mark.column + 1;
    if (p->context)
        return glint_load_fail_pos(ld, GLINT_EINVALID, line, col,
                                   "malformed YAML: %s %s (started at line %lu).", problem,
                                   p->context, (unsigned long)p->context_mark.line + 1);
    return glint_load_fail_pos(ld, GLINT_EINVALID, line, col, "malformed YAML: %s.", problem);
}

/* Grows an array to hold at least need elements (doubling), 0 on failure. */
static int grow(void **p, size_t *cap, size_t need, size_t elem)
{
    size_t c = *cap ? *cap : 64;
    void *q;
    if (need <= *cap) return 1;
    while (c < need) c *= 2;
    q = realloc(*p, c * elem);
    if (q == NULL) return 0;
    *p = q;
    *cap = c;
    return 1;
}

/* Appends a node for the event; 0 when the tree is full or memory ran out. */
static glint_status add_node(struct glint_load *ld, const yaml_event_t *ev, uint32_t *out)
{
    struct glint_tree *t = &ld->tree;
    struct glint_tnode *n;
    size_t cap = t->cap;
    if (t->n + 1 >= GLINT_SCENE_NODES_MAX)
        return glint_load_fail_pos(ld, GLINT_EINVALID, (unsigned long)ev->start_mark.line + 1,
                                   (unsigned long)ev->start_mark.column + 1,
                                   "the scene file has more than %lu YAML nodes, more than "
                                   "glint loads; write large sets of spheres as a sphere_field.",
                                   (unsigned long)GLINT_SCENE_NODES_MAX - 1);
    if (!grow((void **)&t->nodes, &cap, (size_t)t->n + 1, sizeof *t->nodes))
        return glint_load_nomem(ld, 0, "while reading the scene file");
    if (t->cap == 0) memset(&t->nodes[0], 0, sizeof t->nodes[0]); /* node 0: none */
    t->cap = (uint32_t)cap;
    n = &t->nodes[t->n];
    memset(n, 0, sizeof *n);
    n->line = (uint32_t)ev->start_mark.line;
    n->col = (uint32_t)ev->start_mark.column;
    if (ev->type == YAML_SCALAR_EVENT) {
        size_t len = ev->data.scalar.length;
        /* offsets are 32-bit; the text is at most the file plus one NUL a node */
        if (t->text_len + len + 1 >= UINT32_MAX)
            return glint_load_fail_pos(ld, GLINT_EINVALID, 1, 1,
                                       "the scene file is larger than 4 GiB; write large sets "
                                       "of spheres as a sphere_field.");
        if (!grow((void **)&t->text, &t->text_cap, t->text_len + len + 1, 1))
            return glint_load_nomem(ld, 0, "while reading the scene file");
        memcpy(t->text + t->text_len, ev->data.scalar.value, len);
        t->text[t->text_len + len] = '\0';
        n->type = GLINT_TNODE_SCALAR;
        n->plain = ev->data.scalar.style == YAML_PLAIN_SCALAR_STYLE;
        n->text = (uint32_t)t->text_len;
        n->len = (uint32_t)len;
        t->text_len += len + 1;
    } else {
        n->type = ev->type == YAML_SEQUENCE_START_EVENT ? GLINT_TNODE_SEQUENCE
                                                        : GLINT_TNODE_MAPPING;
    }
    *out = t->n++;
    return GLINT_OK;
}

/* The containers open while the events arrive: each with its last child. */
struct open_stack {
    uint32_t *node, *last;
    size_t n, cap;
};

static glint_status on_node(struct glint_load *ld, const yaml_event_t *ev,
                            struct open_stack *s)
{
    uint32_t idx = 0;
    glint_status st = add_node(ld, ev, &idx);
    if (st != GLINT_OK) return st;
    if (s->n == 0) {
        if (ld->tree.root == 0) ld->tree.root = idx;
    } else {
        struct glint_tnode *parent = &ld->tree.nodes[s->node[s->n - 1]];
        if (s->last[s->n - 1] != 0)
            ld->tree.nodes[s->last[s->n - 1]].next = idx;
        else
            parent->first = idx;
        parent->count++;
        s->last[s->n - 1] = idx;
    }
    if (ev->type != YAML_SCALAR_EVENT) {
        size_t cap = s->cap;
        if (!grow((void **)&s->node, &cap, s->n + 1, sizeof *s->node) ||
            !grow((void **)&s->last, &s->cap, s->n + 1, sizeof *s->last))
            return glint_load_nomem(ld, 0, "while reading the scene file");
        s->node[s->n] = idx;
        s->last[s->n++] = 0;
    }
    return GLINT_OK;
}

/* One event: what a scene cannot be is refused at the event's own position. */
static glint_status on_event(struct glint_load *ld, const yaml_event_t *ev,
                             struct open_stack *s, int *documents, int *expect_root)
{
    unsigned long line = (unsigned long)ev->start_mark.line + 1;
    unsigned long col = (unsigned long)ev->start_mark.column + 1;
    if (*expect_root) {
        *expect_root = 0;
        if (ev->type != YAML_MAPPING_START_EVENT)
            return glint_load_fail_pos(ld, GLINT_EINVALID, line, col,
                                       "the top level must be a mapping with camera and "
                                       "objects sections.");
    }
    switch (ev->type) {
    case YAML_DOCUMENT_START_EVENT:
        if (++*documents > 1)
            return glint_load_fail_pos(ld, GLINT_EINVALID, line, col,
                                       "a scene file holds one YAML document; found a second "
                                       "one.");
        *expect_root = 1;
        return GLINT_OK;
    case YAML_ALIAS_EVENT:
        return glint_load_fail_pos(ld, GLINT_EINVALID, line, col,
                                   "aliases (*name) are not supported in scene files; write "
                                   "the value out.");
    case YAML_SCALAR_EVENT:
    case YAML_SEQUENCE_START_EVENT:
    case YAML_MAPPING_START_EVENT: return on_node(ld, ev, s);
    case YAML_SEQUENCE_END_EVENT:
    case YAML_MAPPING_END_EVENT:
        if (s->n > 0) s->n--;
        return GLINT_OK;
    default: return GLINT_OK;
    }
}

static glint_status parse_events(struct glint_load *ld, const char *text, size_t len)
{
    yaml_parser_t parser;
    yaml_event_t ev;
    struct open_stack s = {NULL, NULL, 0, 0};
    glint_status st = GLINT_OK;
    int documents = 0, expect_root = 0, done = 0;
    if (!yaml_parser_initialize(&parser)) return glint_load_nomem(ld, 0, "while parsing the scene file");
    yaml_parser_set_input_string(&parser, (const unsigned char *)text, len);
    while (!done && st == GLINT_OK) {
        if (!yaml_parser_parse(&parser, &ev)) {
            st = parser_failure(ld, &parser, text, len);
            break;
        }
        done = ev.type == YAML_STREAM_END_EVENT;
        st = on_event(ld, &ev, &s, &documents, &expect_root);
        yaml_event_delete(&ev);
    }
    yaml_parser_delete(&parser);
    free(s.node);
    free(s.last);
    if (st == GLINT_OK && (documents == 0 || ld->tree.root == 0))
        st = glint_load_fail_pos(ld, GLINT_EINVALID, 1, 1,
                                 "the scene file is empty; expected a mapping with camera and "
                                 "objects sections.");
    return st;
}

/* ---- checks on the whole tree --------------------------------------------------- */

/* A key for sorting: its text and its node, whose index is its document order. */
struct key_ref {
    const char *text;
    uint32_t len, node;
};

static int key_ref_cmp(const void *pa, const void *pb)
{
    const struct key_ref *a = pa, *b = pb;
    size_t n = a->len < b->len ? a->len : b->len;
    int d = memcmp(a->text, b->text, n);
    if (d != 0) return d;
    if (a->len != b->len) return a->len < b->len ? -1 : 1;
    return a->node < b->node ? -1 : a->node > b->node ? 1 : 0;
}

static int key_ref_equal(const struct key_ref *a, const struct key_ref *b)
{
    return a->len == b->len && memcmp(a->text, b->text, a->len) == 0;
}

/* Keys of one mapping are scalars and unique; the earliest repeat in the file is
 * reported, with the line of the first occurrence. */
static glint_status check_keys(struct glint_load *ld, uint32_t map)
{
    const struct glint_tnode *m = &ld->tree.nodes[map];
    size_t n = m->count / 2, i = 0, dup_at = 0;
    struct key_ref *keys = malloc((n ? n : 1) * sizeof *keys);
    const struct key_ref *dup = NULL;
    uint32_t k;
    char q[64];
    if (keys == NULL) return glint_load_nomem(ld, map, "checking the scene");
    for (k = m->first; k != 0; k = ld->tree.nodes[ld->tree.nodes[k].next].next, i++) {
        const struct glint_tnode *kn = &ld->tree.nodes[k];
        if (kn->type != GLINT_TNODE_SCALAR) {
            free(keys);
            return glint_load_fail(ld, k, "mapping keys must be plain names, got %s.",
                                   kn->type == GLINT_TNODE_SEQUENCE ? "a list" : "a mapping");
        }
        keys[i].text = glint_load_text(ld, k);
        keys[i].len = kn->len;
        keys[i].node = k;
    }
    /* sorted by text then position: a key equal to its predecessor is a repeat */
    qsort(keys, n, sizeof *keys, key_ref_cmp);
    for (i = 1; i < n; i++)
        if (key_ref_equal(&keys[i - 1], &keys[i]) && (dup == NULL || keys[i].node < dup->node)) {
            dup = &keys[i];
            dup_at = i;
        }
    if (dup != NULL) {
        /* the first occurrence starts the run of equal keys */
        while (dup_at > 0 && key_ref_equal(&keys[dup_at - 1], dup)) dup_at--;
        glint_load_quote(dup->text, dup->len, q, sizeof q);
        k = dup->node;
        i = ld->tree.nodes[keys[dup_at].node].line;
        free(keys);
        return glint_load_fail(ld, k, "duplicate key '%s' (first given at line %lu).", q,
                               (unsigned long)i + 1);
    }
    free(keys);
    return GLINT_OK;
}

/* Preorder: a mapping's keys before its values; nesting is bounded, so the
 * recursion is at most NESTING_MAX + 1 deep. */
static glint_status check_tree(struct glint_load *ld, uint32_t node, int depth)
{
    const struct glint_tnode *n = &ld->tree.nodes[node];
    uint32_t c;
    int is_map = n->type == GLINT_TNODE_MAPPING, i = 0;
    glint_status st;
    if (n->type == GLINT_TNODE_SCALAR) return GLINT_OK;
    if (depth > NESTING_MAX)
        return glint_load_fail(ld, node, "the scene is nested deeper than %d levels.",
                               NESTING_MAX);
    if (is_map && (st = check_keys(ld, node)) != GLINT_OK) return st;
    for (c = n->first; c != 0; c = ld->tree.nodes[c].next, i++) {
        if (is_map && i % 2 == 0) continue; /* keys are scalars */
        if ((st = check_tree(ld, c, depth + 1)) != GLINT_OK) return st;
    }
    return GLINT_OK;
}

glint_status glint_load_tree_build(struct glint_load *ld, const char *text, size_t len)
{
    glint_status st;
    /* libyaml's marks count characters of UTF-8 text; a UTF-16 file would parse
     * but every position would be off */
    if (len >= 2 && (((unsigned char)text[0] == 0xFF && (unsigned char)text[1] == 0xFE) ||
                     ((unsigned char)text[0] == 0xFE && (unsigned char)text[1] == 0xFF)))
        return glint_load_fail_pos(ld, GLINT_EINVALID, 1, 1,
                                   "the scene file is UTF-16; save it as UTF-8.");
    /* node positions and text offsets are 32-bit */
    if (len >= UINT32_MAX)
        return glint_load_fail_pos(ld, GLINT_EINVALID, 1, 1,
                                   "the scene file is larger than 4 GiB; write large sets of "
                                   "spheres as a sphere_field.");
    ld->tree.n = 1; /* node 0 is none */
    if ((st = parse_events(ld, text, len)) != GLINT_OK) return st;
    return check_tree(ld, ld->tree.root, 0);
}

void glint_load_tree_free(struct glint_tree *t)
{
    free(t->nodes);
    free(t->text);
    memset(t, 0, sizeof *t);
}
