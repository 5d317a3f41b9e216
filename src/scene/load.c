/* glint scene loading and validation.
 *
 * Stages, each with file:line:col in its errors:
 *   0. libyaml parses the text (malformed YAML, aliases, empty file, several
 *      documents are refused here) and builds its document tree, whose nodes
 *      carry positions; duplicate keys and absurd nesting are refused on it.
 *   1. libcyaml loads the text against the schema of load_schema.c (unknown keys,
 *      wrong types, missing keys, colours of the wrong length). Its errors come
 *      through its log callback with a backtrace of mapping fields; the loader
 *      follows that backtrace through the schema and the libyaml tree to name
 *      the exact node and the keys or type that were expected.
 *   2. Ranges and cross-references (radius > 0, material names) are checked on
 *      the loaded values, with positions looked up in the libyaml tree by path.
 */
#include "scene/scene.h"

#include <float.h>
#include <inttypes.h>
#include <math.h>
#include <stdarg.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

#include "geom/frame.h"
#include "scene/load_doc.h"
#include "scene/load_schema.h"
#include "util/fileio.h"

/* Bytes of libcyaml log kept per load: its message plus a backtrace of at most
 * a handful of lines fits many times over; the rest is dropped. */
#define LOG_MAX 4096
/* Backtrace entries followed; a scene file is at most 5 levels deep. */
#define LEVELS_MAX 16
/* Deepest nesting accepted in the YAML tree. The schema needs 5 levels; this
 * bound keeps validation of hostile input cheap and non-recursive in effect. */
#define NESTING_MAX 32
/* Largest image, in pixels: the renderer's limit (scene.h), so a scene the loader
 * accepts is one glint can render; it keeps width * height * 12 far below 2^31 * 12. */
#define IMAGE_PIXELS_MAX GLINT_IMAGE_MAX_PIXELS
/* Largest recursion depth. Whitted trees double per level; past 64 levels the
 * weight of any branch is below 2^-64 of the pixel for any c < 1/2. */
#define MAX_DEPTH_MAX 64
/* Most samples per pixel (a 64 x 64 grid); more is a typo, not a setting. */
#define SPP_MAX 4096
/* reflect + refract may exceed 1 by this much: decimal coefficients such as
 * 0.7 + 0.2 + ... are not exact in binary, and a sum a few ulps above 1 is the
 * user's 1, not an energy-creating material. */
#define COEFF_SUM_TOL (4.0 * DBL_EPSILON)
/* Largest |coordinate| (centers, positions, look_at, plane offset, radius,
 * thickness, checker size): below 2^53 = 9.0e15 every integer coordinate is
 * exact (ulp(1e15) = 0.125), squares and products of differences such as |f|^2
 * and b^2 - |f|^2 r^2 stay below ~1e62, far from DBL_MAX, and the scaled offset
 * (a multiple of ulp(|p|)) stays a small fraction of any object a scene at that
 * scale can hold. The hard-case scenes reach 1e13. */
#define COORD_MAX 1e15
/* Largest colour channel (ka, kd, ks, checker a and b, light colour,
 * background): the framebuffer is float (FLT_MAX = 3.4e38), and a pixel sums
 * products of a few such factors over many lights and up to 2^64 branches of
 * weight < 1; 1e30 leaves eight orders of magnitude of room below FLT_MAX. */
#define COLOUR_MAX 1e30
/* Largest Beer coefficient, per scene unit: exp(-c d) is already 0 in double
 * for c d > 746, so at 1e30 any path longer than 1e-27 units is black; more is
 * a typo, and c * d stays finite for every distance up to 1e278. */
#define ABSORPTION_MAX 1e30
/* Largest Phong exponent: at h = 1e6 the highlight cos^h(a) falls to 1/2 at
 * a = sqrt(2 ln 2 / h) = 1.2e-3 rad, about one pixel of a 640-pixel 60 degree
 * view; a larger h is a point no pixel grid resolves, and cos^h loses all
 * relative precision as h ulp(1) approaches 1. */
#define SHININESS_MAX 1e6
/* Range of indices of refraction (ior, ambient_ior): the ratio eta = n_i / n_t
 * of two of them then lies in [1e-12, 1e12] and eta^2 (Snell's
 * 1 - eta^2 (1 - cos_i^2)) in [1e-24, 1e24], finite and far from underflow,
 * and R0 = ((n_i - n_t) / (n_i + n_t))^2 keeps relative precision. Real media
 * lie in [1, 4]; the wide range keeps the hard cases expressible. */
#define IOR_MIN 1e-6
#define IOR_MAX 1e6
/* The text of a limit in messages, as written above ("1e15"). */
#define LIMIT_TEXT_(x) #x
#define LIMIT_TEXT(x) LIMIT_TEXT_(x)

struct load_ctx {
    const char *name;
    struct glint_error *err;
    yaml_document_t doc;
    int have_doc;
    char log[LOG_MAX];
    size_t log_len;
    cyaml_config_t cfg;
    char got[64]; /* scratch for "got ..." texts */
};

/* ---- messages ---------------------------------------------------------- */

static glint_status fail_pos(struct load_ctx *c, unsigned long line, unsigned long col,
                             const char *fmt, ...)
#if defined(__GNUC__)
    __attribute__((format(printf, 4, 5)))
#endif
    ;
static glint_status fail_pos(struct load_ctx *c, unsigned long line, unsigned long col,
                             const char *fmt, ...)
{
    char msg[GLINT_ERROR_MESSAGE_MAX];
    va_list ap;
    va_start(ap, fmt);
    vsnprintf(msg, sizeof msg, fmt, ap);
    va_end(ap);
    return glint_error_set(c->err, GLINT_EINVALID, "%s:%lu:%lu: %s", c->name, line, col,
                           msg);
}

/* Formats into a caller buffer; used by the fail_* helpers below. */
static void vformat(char *buf, size_t size, const char *fmt, va_list ap)
{
    vsnprintf(buf, size, fmt, ap);
}

static glint_status fail_at(struct load_ctx *c, const yaml_node_t *node, const char *fmt,
                            ...)
#if defined(__GNUC__)
    __attribute__((format(printf, 3, 4)))
#endif
    ;
static glint_status fail_at(struct load_ctx *c, const yaml_node_t *node, const char *fmt,
                            ...)
{
    char msg[GLINT_ERROR_MESSAGE_MAX];
    va_list ap;
    va_start(ap, fmt);
    vformat(msg, sizeof msg, fmt, ap);
    va_end(ap);
    if (node == NULL) return fail_pos(c, 1, 1, "%s", msg);
    return fail_pos(c, (unsigned long)node->start_mark.line + 1,
                    (unsigned long)node->start_mark.column + 1, "%s", msg);
}

/* Error at the node at path below base, or at base if the path is absent. */
static glint_status fail_path(struct load_ctx *c, yaml_node_t *base, const char *path,
                              const char *fmt, ...)
#if defined(__GNUC__)
    __attribute__((format(printf, 4, 5)))
#endif
    ;
static glint_status fail_path(struct load_ctx *c, yaml_node_t *base, const char *path,
                              const char *fmt, ...)
{
    char msg[GLINT_ERROR_MESSAGE_MAX];
    yaml_node_t *node = glint_scene_doc_path(&c->doc, base, path);
    va_list ap;
    va_start(ap, fmt);
    vformat(msg, sizeof msg, fmt, ap);
    va_end(ap);
    return fail_at(c, node ? node : base, "%s", msg);
}

/* The text of the node at path, for "got ...". */
static const char *got(struct load_ctx *c, yaml_node_t *base, const char *path)
{
    glint_scene_doc_describe(glint_scene_doc_path(&c->doc, base, path), c->got,
                             sizeof c->got);
    return c->got;
}

/* Last component of a path ("sphere.radius" -> "radius"), for messages. */
static const char *leaf(const char *path)
{
    const char *dot = strrchr(path, '.');
    return dot ? dot + 1 : path;
}

/* ---- stage 0: libyaml ---------------------------------------------------- */

/* Line and column (1-based) of a byte offset, for reader errors, which libyaml
 * reports by offset only. */
static void offset_position(const char *text, size_t len, size_t offset,
                            unsigned long *line, unsigned long *col)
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
            (*col)++; /* columns count characters, not UTF-8 continuation bytes */
        }
    }
}

static glint_status parser_failure(struct load_ctx *c, const yaml_parser_t *p,
                                   const char *text, size_t len)
{
    unsigned long line, col;
    const char *problem = p->problem ? p->problem : "unknown problem";
    if (p->error == YAML_MEMORY_ERROR)
        return fail_pos(c, 1, 1, "out of memory while parsing the scene file.");
    if (p->error == YAML_READER_ERROR) {
        offset_position(text, len, p->problem_offset, &line, &col);
        return fail_pos(c, line, col, "malformed YAML: %s (the file must be UTF-8 text).",
                        problem);
    }
    line = (unsigned long)p->problem_mark.line + 1;
    col = (unsigned long)p->problem_mark.column + 1;
    if (p->context)
        return fail_pos(c, line, col, "malformed YAML: %s %s (started at line %lu).",
                        problem, p->context, (unsigned long)p->context_mark.line + 1);
    return fail_pos(c, line, col, "malformed YAML: %s.", problem);
}

/* One pass over the events: refuses what the document tree would hide (aliases,
 * which resolve silently there and could make any walk exponential) and what a
 * scene cannot be (no document, several documents, a top level that is not a
 * mapping). */
static glint_status prescan(struct load_ctx *c, const char *text, size_t len)
{
    yaml_parser_t parser;
    yaml_event_t ev;
    glint_status st = GLINT_OK;
    int documents = 0, expect_root = 0, done = 0;
    /* Material values are cut out of the text by byte offset, which needs the
     * text to be the UTF-8 that libyaml's marks count characters of. */
    if (len >= 2 && (((unsigned char)text[0] == 0xFF && (unsigned char)text[1] == 0xFE) ||
                     ((unsigned char)text[0] == 0xFE && (unsigned char)text[1] == 0xFF)))
        return fail_pos(c, 1, 1, "the scene file is UTF-16; save it as UTF-8.");
    if (!yaml_parser_initialize(&parser))
        return fail_pos(c, 1, 1, "out of memory while parsing the scene file.");
    yaml_parser_set_input_string(&parser, (const unsigned char *)text, len);
    while (!done && st == GLINT_OK) {
        if (!yaml_parser_parse(&parser, &ev)) {
            st = parser_failure(c, &parser, text, len);
            break;
        }
        unsigned long line = (unsigned long)ev.start_mark.line + 1;
        unsigned long col = (unsigned long)ev.start_mark.column + 1;
        if (expect_root) {
            expect_root = 0;
            if (ev.type != YAML_MAPPING_START_EVENT)
                st = fail_pos(c, line, col,
                              "the top level must be a mapping with camera and objects "
                              "sections.");
        }
        switch (ev.type) {
        case YAML_DOCUMENT_START_EVENT:
            if (++documents > 1)
                st = fail_pos(c, line, col,
                              "a scene file holds one YAML document; found a second one.");
            expect_root = 1;
            break;
        case YAML_ALIAS_EVENT:
            st = fail_pos(c, line, col,
                          "aliases (*name) are not supported in scene files; write the "
                          "value out.");
            break;
        case YAML_STREAM_END_EVENT:
            done = 1;
            break;
        default:
            break;
        }
        yaml_event_delete(&ev);
    }
    yaml_parser_delete(&parser);
    if (st == GLINT_OK && documents == 0)
        st = fail_pos(c, 1, 1,
                      "the scene file is empty; expected a mapping with camera and "
                      "objects sections.");
    return st;
}

static glint_status load_document(struct load_ctx *c, const char *text, size_t len)
{
    yaml_parser_t parser;
    glint_status st = GLINT_OK;
    if (!yaml_parser_initialize(&parser))
        return fail_pos(c, 1, 1, "out of memory while parsing the scene file.");
    yaml_parser_set_input_string(&parser, (const unsigned char *)text, len);
    if (!yaml_parser_load(&parser, &c->doc))
        st = parser_failure(c, &parser, text, len);
    else
        c->have_doc = 1;
    yaml_parser_delete(&parser);
    if (st == GLINT_OK && yaml_document_get_root_node(&c->doc) == NULL)
        st = fail_pos(c, 1, 1, "the scene file is empty; expected a mapping with camera "
                               "and objects sections.");
    return st;
}

struct key_ref {
    const yaml_node_t *key;
};

static int key_ref_cmp(const void *pa, const void *pb)
{
    const yaml_node_t *a = ((const struct key_ref *)pa)->key;
    const yaml_node_t *b = ((const struct key_ref *)pb)->key;
    size_t n = a->data.scalar.length < b->data.scalar.length ? a->data.scalar.length
                                                             : b->data.scalar.length;
    int d = memcmp(a->data.scalar.value, b->data.scalar.value, n);
    if (d != 0) return d;
    if (a->data.scalar.length != b->data.scalar.length)
        return a->data.scalar.length < b->data.scalar.length ? -1 : 1;
    return a->start_mark.index < b->start_mark.index ? -1
           : a->start_mark.index > b->start_mark.index ? 1 : 0;
}

static int key_text_equal(const yaml_node_t *a, const yaml_node_t *b)
{
    return a->data.scalar.length == b->data.scalar.length &&
           memcmp(a->data.scalar.value, b->data.scalar.value, a->data.scalar.length) == 0;
}

/* Keys are scalars and unique in every mapping; nesting is bounded. Without
 * aliases the document is a tree, so each node is visited once. */
static glint_status check_tree(struct load_ctx *c, yaml_node_t *node, int depth)
{
    size_t i, n = glint_scene_doc_length(node);
    if (node == NULL) return GLINT_OK;
    if (depth > NESTING_MAX && node->type != YAML_SCALAR_NODE)
        return fail_at(c, node, "the scene is nested deeper than %d levels.", NESTING_MAX);
    if (node->type == YAML_SEQUENCE_NODE) {
        for (i = 0; i < n; i++) {
            glint_status st =
                check_tree(c, glint_scene_doc_seq_get(&c->doc, node, i), depth + 1);
            if (st != GLINT_OK) return st;
        }
    } else if (node->type == YAML_MAPPING_NODE) {
        struct key_ref *keys = malloc((n ? n : 1) * sizeof *keys);
        const yaml_node_t *dup = NULL;
        glint_status st = GLINT_OK;
        if (keys == NULL) return fail_at(c, node, "out of memory checking the scene.");
        for (i = 0; i < n && st == GLINT_OK; i++) {
            yaml_node_pair_t *p = &node->data.mapping.pairs.start[i];
            yaml_node_t *k = yaml_document_get_node(&c->doc, p->key);
            if (k == NULL || k->type != YAML_SCALAR_NODE)
                st = fail_at(c, k ? k : node, "mapping keys must be plain names, got %s.",
                             k && k->type == YAML_SEQUENCE_NODE ? "a list" : "a mapping");
            keys[i].key = k;
        }
        if (st == GLINT_OK) {
            /* Sorted by text then position: a key equal to its predecessor is a
             * repeat; report the earliest repeat in the file. */
            qsort(keys, n, sizeof *keys, key_ref_cmp);
            size_t dup_at = 0;
            for (i = 1; i < n; i++) {
                const yaml_node_t *a = keys[i - 1].key, *b = keys[i].key;
                if (key_text_equal(a, b) &&
                    (dup == NULL || b->start_mark.index < dup->start_mark.index)) {
                    dup = b;
                    dup_at = i;
                }
            }
            if (dup != NULL) {
                char q[64];
                const yaml_node_t *first;
                /* the first occurrence starts the run of equal keys */
                while (dup_at > 0 && key_text_equal(keys[dup_at - 1].key, dup)) dup_at--;
                first = keys[dup_at].key;
                glint_scene_doc_quote(dup->data.scalar.value, dup->data.scalar.length, q,
                                      sizeof q);
                st = fail_at(c, dup, "duplicate key '%s' (first given at line %lu).", q,
                             (unsigned long)first->start_mark.line + 1);
            }
        }
        free(keys);
        for (i = 0; i < n && st == GLINT_OK; i++) {
            yaml_node_pair_t *p = &node->data.mapping.pairs.start[i];
            st = check_tree(c, yaml_document_get_node(&c->doc, p->value), depth + 1);
        }
        return st;
    }
    return GLINT_OK;
}

/* ---- stage 1: libcyaml and its errors ------------------------------------ */

static void cyaml_log_capture(cyaml_log_t level, void *ctx, const char *fmt, va_list args)
{
    struct load_ctx *c = ctx;
    int n;
    (void)level;
    if (c->log_len + 1 >= sizeof c->log) return;
    n = vsnprintf(c->log + c->log_len, sizeof c->log - c->log_len, fmt, args);
    if (n > 0) {
        c->log_len += (size_t)n;
        if (c->log_len >= sizeof c->log) c->log_len = sizeof c->log - 1;
    }
}

struct bt_entry {
    int is_field;
    char key[64];
    unsigned long index;
    unsigned long line, col;
};

struct level {
    const cyaml_schema_value_t *schema;
    yaml_node_t *node;
    char disp[96];
};

/* Parses libcyaml's log: the first message line into msg, the backtrace lines
 * ("  in mapping field 'k' (line: L, column: C)", "  in sequence entry 'N' ...")
 * into bt, innermost first. Returns the number of entries. */
static int parse_log(const struct load_ctx *c, char *msg, size_t msg_size,
                     struct bt_entry *bt, int bt_max)
{
    const char *p = c->log;
    int n = 0;
    msg[0] = '\0';
    while (*p != '\0') {
        const char *eol = strchr(p, '\n');
        size_t len = eol ? (size_t)(eol - p) : strlen(p);
        char line[512];
        if (len >= sizeof line) len = sizeof line - 1;
        memcpy(line, p, len);
        line[len] = '\0';
        if (strncmp(line, "  in ", 5) == 0) {
            struct bt_entry e;
            const char *q, *pos;
            memset(&e, 0, sizeof e);
            if (strncmp(line + 5, "mapping field '", 15) == 0) {
                size_t k;
                q = line + 20;
                k = strcspn(q, "'");
                if (k >= sizeof e.key) k = sizeof e.key - 1;
                memcpy(e.key, q, k);
                e.key[k] = '\0';
                e.is_field = 1;
            } else if (strncmp(line + 5, "sequence entry '", 16) == 0) {
                e.index = strtoul(line + 21, NULL, 10);
                e.is_field = 0;
            } else {
                e.is_field = -1; /* "in mapping": position only */
            }
            pos = strstr(line, "(line: ");
            if (pos != NULL && sscanf(pos, "(line: %lu, column: %lu)", &e.line, &e.col) != 2)
                e.line = e.col = 0;
            if (n < bt_max) bt[n++] = e;
        } else if (msg[0] == '\0' && strstr(line, "Backtrace") == NULL) {
            const char *m = strncmp(line, "Load: ", 6) == 0 ? line + 6 : line;
            char q[96];
            glint_scene_doc_quote((const unsigned char *)m, strlen(m), q, sizeof q);
            snprintf(msg, msg_size, "%s", q);
            /* drop a trailing period or colon so the message can go on */
            len = strlen(msg);
            while (len > 0 && (msg[len - 1] == '.' || msg[len - 1] == ' ')) msg[--len] = '\0';
        }
        if (eol == NULL) break;
        p = eol + 1;
    }
    return n;
}

static const cyaml_schema_field_t *schema_field(const cyaml_schema_value_t *s,
                                                const char *key)
{
    const cyaml_schema_field_t *f;
    if (s == NULL || s->type != CYAML_MAPPING) return NULL;
    for (f = s->mapping.fields; f->key != NULL; f++)
        if (strcmp(f->key, key) == 0) return f;
    return NULL;
}

/* "a, b, c" of a mapping schema's keys (required ones only if required_only). */
static void schema_keys(const cyaml_schema_value_t *s, int required_only, char *buf,
                        size_t size)
{
    const cyaml_schema_field_t *f;
    size_t o = 0;
    buf[0] = '\0';
    for (f = s->mapping.fields; f->key != NULL; f++) {
        if (required_only && (f->value.flags & CYAML_FLAG_OPTIONAL)) continue;
        int n = snprintf(buf + o, size - o, "%s%s", o ? ", " : "", f->key);
        if (n < 0 || (size_t)n >= size - o) break;
        o += (size_t)n;
    }
}

/* What a schema value expects, for "must be ...". */
static void schema_expect(const cyaml_schema_value_t *s, char *buf, size_t size)
{
    char keys[512];
    uint32_t i;
    size_t o;
    switch (s->type) {
    case CYAML_FLOAT: snprintf(buf, size, "a number"); break;
    case CYAML_INT: snprintf(buf, size, "an integer"); break;
    case CYAML_STRING: snprintf(buf, size, "a name"); break;
    case CYAML_ENUM:
        o = (size_t)snprintf(buf, size, "one of ");
        for (i = 0; i < s->enumeration.count && o < size; i++)
            o += (size_t)snprintf(buf + o, size - o, "%s%s", i ? ", " : "",
                                  s->enumeration.strings[i].str);
        break;
    case CYAML_MAPPING:
        schema_keys(s, 0, keys, sizeof keys);
        snprintf(buf, size, "a mapping (keys: %s)", keys);
        break;
    case CYAML_SEQUENCE_FIXED:
        snprintf(buf, size, "a list of %u numbers", (unsigned)s->sequence.min);
        break;
    case CYAML_SEQUENCE: snprintf(buf, size, "a list"); break;
    default: snprintf(buf, size, "something else"); break;
    }
}

/* A scalar spelled as YAML's or C's infinity or NaN. */
static int looks_nonfinite(const yaml_node_t *node)
{
    char t[16];
    size_t i, n;
    if (node == NULL || node->type != YAML_SCALAR_NODE) return 0;
    n = node->data.scalar.length;
    if (n == 0 || n >= sizeof t) return 0;
    for (i = 0; i < n; i++) {
        unsigned char ch = node->data.scalar.value[i];
        t[i] = (char)(ch >= 'A' && ch <= 'Z' ? ch - 'A' + 'a' : ch);
    }
    t[n] = '\0';
    return strstr(t, "inf") != NULL || strstr(t, "nan") != NULL;
}

/* Turns a libcyaml failure into a message at the node it concerns. */
static glint_status cyaml_failure(struct load_ctx *c, cyaml_err_t e,
                                  const cyaml_schema_value_t *root_schema,
                                  yaml_node_t *root, const char *root_disp)
{
    struct bt_entry bt[LEVELS_MAX];
    struct level lv[LEVELS_MAX + 1];
    char msg[128], expect[640], desc[96];
    int nbt = parse_log(c, msg, sizeof msg, bt, LEVELS_MAX);
    int n = 1, i;
    if (e == CYAML_ERR_OOM) return fail_at(c, root, "out of memory loading the scene.");

    /* follow the backtrace, outermost first, through schema and tree */
    lv[0].schema = root_schema;
    lv[0].node = root;
    snprintf(lv[0].disp, sizeof lv[0].disp, "%s", root_disp);
    for (i = nbt - 1; i >= 0 && n <= LEVELS_MAX; i--) {
        struct level *cur = &lv[n - 1], *next = &lv[n];
        if (bt[i].is_field == 1) {
            const cyaml_schema_field_t *f = schema_field(cur->schema, bt[i].key);
            yaml_node_t *child = glint_scene_doc_map_get(&c->doc, cur->node, bt[i].key);
            if (f == NULL || child == NULL) break;
            next->schema = &f->value;
            next->node = child;
            snprintf(next->disp, sizeof next->disp, "%s", f->key);
        } else if (bt[i].is_field == 0) {
            yaml_node_t *child;
            if (cur->schema->type != CYAML_SEQUENCE &&
                cur->schema->type != CYAML_SEQUENCE_FIXED)
                break;
            if (bt[i].index == 0) break;
            child = glint_scene_doc_seq_get(&c->doc, cur->node, bt[i].index - 1);
            if (child == NULL) break;
            next->schema = cur->schema->sequence.entry;
            next->node = child;
            {
                char parent[sizeof cur->disp];
                memcpy(parent, cur->disp, sizeof parent);
                snprintf(next->disp, sizeof next->disp, "%.60s[%lu]", parent,
                         bt[i].index - 1);
            }
        } else {
            continue;
        }
        n++;
    }

    switch (e) {
    case CYAML_ERR_INVALID_KEY:
        for (i = n - 1; i >= 0; i--) {
            yaml_node_t *node = lv[i].node;
            size_t k, np = glint_scene_doc_length(node);
            if (lv[i].schema->type != CYAML_MAPPING || node->type != YAML_MAPPING_NODE)
                continue;
            for (k = 0; k < np; k++) {
                yaml_node_t *key =
                    yaml_document_get_node(&c->doc, node->data.mapping.pairs.start[k].key);
                char kq[64], name[64];
                size_t kl;
                if (key == NULL || key->type != YAML_SCALAR_NODE) continue;
                kl = key->data.scalar.length < sizeof name - 1 ? key->data.scalar.length
                                                                : sizeof name - 1;
                memcpy(name, key->data.scalar.value, kl);
                name[kl] = '\0';
                if (kl == key->data.scalar.length && schema_field(lv[i].schema, name))
                    continue;
                glint_scene_doc_quote(key->data.scalar.value, key->data.scalar.length, kq,
                                      sizeof kq);
                schema_keys(lv[i].schema, 0, expect, sizeof expect);
                return fail_at(c, key, "unknown key '%s' in %s (expected %s).", kq,
                               lv[i].disp, expect);
            }
        }
        break;
    case CYAML_ERR_MAPPING_FIELD_MISSING:
        for (i = n - 1; i >= 0; i--) {
            const cyaml_schema_field_t *f;
            if (lv[i].schema->type != CYAML_MAPPING ||
                lv[i].node->type != YAML_MAPPING_NODE)
                continue;
            for (f = lv[i].schema->mapping.fields; f->key != NULL; f++) {
                if ((f->value.flags & CYAML_FLAG_OPTIONAL) ||
                    glint_scene_doc_map_get(&c->doc, lv[i].node, f->key) != NULL)
                    continue;
                schema_keys(lv[i].schema, 1, expect, sizeof expect);
                return fail_at(c, lv[i].node,
                               "missing required key '%s' in %s (required: %s).", f->key,
                               lv[i].disp, expect);
            }
        }
        break;
    case CYAML_ERR_SEQUENCE_ENTRIES_MIN:
    case CYAML_ERR_SEQUENCE_ENTRIES_MAX:
        for (i = n - 1; i >= 0; i--) {
            if (lv[i].schema->type != CYAML_SEQUENCE_FIXED) continue;
            return fail_at(c, lv[i].node, "%s must be a list of exactly %u numbers, got %zu.",
                           lv[i].disp, (unsigned)lv[i].schema->sequence.min,
                           glint_scene_doc_length(lv[i].node));
        }
        break;
    case CYAML_ERR_STRING_LENGTH_MAX:
        return fail_at(c, lv[n - 1].node, "%s is too long (names have at most %d bytes).",
                       lv[n - 1].disp, GLINT_NAME_MAX - 1);
    case CYAML_ERR_INVALID_VALUE:
        if (lv[n - 1].schema->type == CYAML_FLOAT && looks_nonfinite(lv[n - 1].node)) {
            glint_scene_doc_describe(lv[n - 1].node, desc, sizeof desc);
            return fail_at(c, lv[n - 1].node, "%s must be a finite number, got %s.",
                           lv[n - 1].disp, desc);
        }
        if (n > 1 || lv[0].node->type != YAML_MAPPING_NODE) {
            schema_expect(lv[n - 1].schema, expect, sizeof expect);
            glint_scene_doc_describe(lv[n - 1].node, desc, sizeof desc);
            return fail_at(c, lv[n - 1].node, "%s must be %s, got %s.", lv[n - 1].disp,
                           expect, desc);
        }
        break;
    default:
        break;
    }
    /* Nothing more precise found: libcyaml's own words at its own position. */
    for (i = 0; i < nbt; i++)
        if (bt[i].line > 0)
            return fail_pos(c, bt[i].line, bt[i].col, "%s: %s.", lv[n - 1].disp,
                            msg[0] ? msg : cyaml_strerror(e));
    return fail_at(c, lv[n - 1].node, "%s: %s.", lv[n - 1].disp,
                   msg[0] ? msg : cyaml_strerror(e));
}

static glint_status cyaml_load(struct load_ctx *c, const char *text, size_t len,
                               const cyaml_schema_value_t *schema, void **out,
                               yaml_node_t *root, const char *root_disp)
{
    cyaml_err_t e;
    *out = NULL;
    c->log_len = 0;
    c->log[0] = '\0';
    e = cyaml_load_data((const uint8_t *)text, len, &c->cfg, schema, (cyaml_data_t **)out,
                        NULL);
    if (e != CYAML_OK) {
        *out = NULL;
        return cyaml_failure(c, e, schema, root, root_disp);
    }
    return GLINT_OK;
}

/* ---- stage 2: values ----------------------------------------------------- */

/* v / m componentwise: with m = max |v_i| the result lies in [-1, 1]^3, so its
 * length neither underflows nor overflows. (v * (1 / m) would overflow for a
 * subnormal m.) */
static glint_vec3 unit_of(glint_vec3 v, double m)
{
    return glint_vec3_normalize(glint_vec3_make(v.x / m, v.y / m, v.z / m));
}

/* 1 if a scalar node is a whole number as YAML writes it: a plain (unquoted)
 * scalar that strtod reads to its last byte. libcyaml stops wherever strtod
 * stops, so "1 2" or "1x" would otherwise load as 1. C's hexadecimal floats
 * ("0x1p2"), which strtod also reads, are not YAML numbers and are refused.
 * libyaml's scalar text is NUL-terminated and a plain scalar holds no NUL byte. */
static int number_text_ok(const yaml_node_t *node)
{
    const char *t;
    char *end;
    if (node->data.scalar.style != YAML_PLAIN_SCALAR_STYLE || node->data.scalar.length == 0)
        return 0;
    t = (const char *)node->data.scalar.value;
    if (strpbrk(t, "xX") != NULL) return 0;
    (void)strtod(t, &end);
    return end == t + node->data.scalar.length;
}

/* The node at path must be written as a number (see number_text_ok). */
static glint_status number_text(struct load_ctx *c, yaml_node_t *base, const char *path)
{
    yaml_node_t *node = glint_scene_doc_path(&c->doc, base, path);
    if (node == NULL || node->type != YAML_SCALAR_NODE || number_text_ok(node))
        return GLINT_OK;
    if (node->data.scalar.style != YAML_PLAIN_SCALAR_STYLE)
        return fail_at(c, node,
                       "%s must be a number, got the quoted text %s (write numbers "
                       "without quotes).",
                       leaf(path), got(c, base, path));
    return fail_at(c, node, "%s must be a number, got %s.", leaf(path), got(c, base, path));
}

static glint_status num(struct load_ctx *c, yaml_node_t *base, const char *path,
                        double v, double *out)
{
    glint_status st = number_text(c, base, path);
    if (st != GLINT_OK) return st;
    if (!isfinite(v))
        return fail_path(c, base, path, "%s must be a finite number, got %s.", leaf(path),
                         got(c, base, path));
    *out = v;
    return GLINT_OK;
}

/* A length at path (radius, thickness, checker size): > 0 is checked by the
 * caller, which has the message for it; here v <= COORD_MAX. */
static glint_status length_max(struct load_ctx *c, yaml_node_t *base, const char *path,
                               double v)
{
    if (v > COORD_MAX)
        return fail_path(c, base, path,
                         "%s must be at most " LIMIT_TEXT(COORD_MAX) " (glint's coordinate "
                         "limit), got %s.",
                         leaf(path), got(c, base, path));
    return GLINT_OK;
}

/* What a 3-vector holds, which sets its range. */
enum vec_kind {
    VEC_DIRECTION, /* normal, up: any finite value, normalised by the caller */
    VEC_POINT,     /* |x| <= COORD_MAX */
    VEC_COLOUR,    /* 0 <= x <= COLOUR_MAX */
    VEC_ABSORPTION /* 0 <= x <= ABSORPTION_MAX */
};

/* A 3-vector at path, each component checked for its kind. */
static glint_status vec(struct load_ctx *c, yaml_node_t *base, const char *path,
                        const double *v, enum vec_kind kind, glint_vec3 *out)
{
    double w[3];
    int i;
    for (i = 0; i < 3; i++) {
        char p[96];
        glint_status st;
        snprintf(p, sizeof p, "%s[%d]", path, i);
        if ((st = number_text(c, base, p))) return st;
        if (!isfinite(v[i]))
            return fail_path(c, base, p, "%s must be a finite number, got %s.", leaf(p),
                             got(c, base, p));
        switch (kind) {
        case VEC_DIRECTION: break;
        case VEC_POINT:
            if (fabs(v[i]) > COORD_MAX)
                return fail_path(c, base, p,
                                 "%s must be between -" LIMIT_TEXT(COORD_MAX) " and "
                                 LIMIT_TEXT(COORD_MAX) " (glint's coordinate limit), got %s.",
                                 leaf(p), got(c, base, p));
            break;
        case VEC_COLOUR:
        case VEC_ABSORPTION:
            if (v[i] < 0.0)
                return fail_path(c, base, p, "%s must be >= 0, got %s.", leaf(p),
                                 got(c, base, p));
            if (kind == VEC_COLOUR && v[i] > COLOUR_MAX)
                return fail_path(c, base, p,
                                 "%s must be at most " LIMIT_TEXT(COLOUR_MAX)
                                 " (glint's colour limit), got %s.",
                                 leaf(p), got(c, base, p));
            if (kind == VEC_ABSORPTION && v[i] > ABSORPTION_MAX)
                return fail_path(c, base, p,
                                 "%s must be at most " LIMIT_TEXT(ABSORPTION_MAX)
                                 " per scene unit, got %s.",
                                 leaf(p), got(c, base, p));
            break;
        }
        w[i] = v[i];
    }
    *out = glint_vec3_make(w[0], w[1], w[2]);
    return GLINT_OK;
}

/* An index of refraction at path: > 0 (its own message) and in [IOR_MIN, IOR_MAX]. */
static glint_status ior_value(struct load_ctx *c, yaml_node_t *base, const char *path,
                              double v, double *out)
{
    glint_status st = num(c, base, path, v, out);
    if (st != GLINT_OK) return st;
    if (!(v > 0.0))
        return fail_path(c, base, path, "%s must be > 0, got %s.", leaf(path),
                         got(c, base, path));
    if (v < IOR_MIN || v > IOR_MAX)
        return fail_path(c, base, path,
                         "%s must be between " LIMIT_TEXT(IOR_MIN) " and " LIMIT_TEXT(
                             IOR_MAX) ", got %s.",
                         leaf(path), got(c, base, path));
    return GLINT_OK;
}

/* An integer at path in [lo, hi]. libcyaml reads "1.5" as an integer without a
 * word, so the text itself must be an integer literal. */
static glint_status integer(struct load_ctx *c, yaml_node_t *base, const char *path,
                            int64_t v, int64_t lo, int64_t hi, int *out)
{
    yaml_node_t *node = glint_scene_doc_path(&c->doc, base, path);
    if (node != NULL && node->type == YAML_SCALAR_NODE) {
        size_t i = 0, n = node->data.scalar.length;
        const unsigned char *t = node->data.scalar.value;
        if (node->data.scalar.style != YAML_PLAIN_SCALAR_STYLE)
            return fail_at(c, node,
                           "%s must be an integer, got the quoted text %s (write numbers "
                           "without quotes).",
                           leaf(path), got(c, base, path));
        if (i < n && (t[i] == '-' || t[i] == '+')) i++;
        if (i == n)
            return fail_at(c, node, "%s must be an integer, got %s.", leaf(path),
                           got(c, base, path));
        for (; i < n; i++)
            if (t[i] < '0' || t[i] > '9')
                return fail_at(c, node, "%s must be an integer, got %s.", leaf(path),
                               got(c, base, path));
    }
    if (v < lo || v > hi)
        return fail_path(c, base, path, "%s must be between %" PRId64 " and %" PRId64
                                        ", got %" PRId64 ".",
                         leaf(path), lo, hi, v);
    *out = (int)v;
    return GLINT_OK;
}

static glint_status settings_from_raw(struct load_ctx *c, yaml_node_t *root,
                                      const struct glint_raw_scene *raw,
                                      struct glint_scene *s)
{
    glint_status st;
    struct glint_render_settings *rs = &s->settings;
    if (raw->image) {
        yaml_node_t *img = glint_scene_doc_map_get(&c->doc, root, "image");
        const struct glint_raw_image *im = raw->image;
        if (im->width &&
            (st = integer(c, img, "width", *im->width, 1, IMAGE_PIXELS_MAX, &rs->width)))
            return st;
        if (im->height &&
            (st = integer(c, img, "height", *im->height, 1, IMAGE_PIXELS_MAX, &rs->height)))
            return st;
        /* both factors are <= 1e8, so the product fits int64 */
        if ((int64_t)rs->width * rs->height > IMAGE_PIXELS_MAX)
            return fail_at(c, img,
                           "image of %d x %d = %" PRId64 " pixels is too large (at most "
                           "%lld pixels).",
                           rs->width, rs->height, (int64_t)rs->width * rs->height,
                           IMAGE_PIXELS_MAX);
    }
    if (raw->render) {
        yaml_node_t *r = glint_scene_doc_map_get(&c->doc, root, "render");
        const struct glint_raw_render *rr = raw->render;
        if (rr->max_depth &&
            (st = integer(c, r, "max_depth", *rr->max_depth, 0, MAX_DEPTH_MAX,
                          &rs->max_depth)))
            return st;
        if (rr->threshold) {
            if ((st = num(c, r, "threshold", *rr->threshold, &rs->threshold))) return st;
            if (rs->threshold < 0.0 || rs->threshold > 1.0)
                return fail_path(c, r, "threshold", "threshold must be in [0, 1], got %s.",
                                 got(c, r, "threshold"));
        }
        if (rr->spp && (st = integer(c, r, "spp", *rr->spp, 1, SPP_MAX, &rs->spp)))
            return st;
        if (rr->shadows) rs->shadows = *rr->shadows;
        if (rr->offset) rs->offset = *rr->offset;
        if (rr->offset_eps) {
            if ((st = num(c, r, "offset_eps", *rr->offset_eps, &rs->offset_eps))) return st;
            if (!(rs->offset_eps > 0.0))
                return fail_path(c, r, "offset_eps", "offset_eps must be > 0, got %s.",
                                 got(c, r, "offset_eps"));
        }
    }
    return GLINT_OK;
}

static glint_status camera_from_raw(struct load_ctx *c, yaml_node_t *root,
                                    const struct glint_raw_camera *rc,
                                    struct glint_camera *cam)
{
    yaml_node_t *cn = glint_scene_doc_map_get(&c->doc, root, "camera");
    glint_status st;
    struct glint_frame frame;
    glint_vec3 dir;
    double m;
    if (rc->position && (st = vec(c, cn, "position", rc->position, VEC_POINT, &cam->position)))
        return st;
    if (rc->look_at && (st = vec(c, cn, "look_at", rc->look_at, VEC_POINT, &cam->look_at)))
        return st;
    if (rc->up && (st = vec(c, cn, "up", rc->up, VEC_DIRECTION, &cam->up))) return st;
    if (rc->fov_deg) {
        if ((st = num(c, cn, "fov_deg", *rc->fov_deg, &cam->fov_deg))) return st;
        if (!(cam->fov_deg > 0.0 && cam->fov_deg < 180.0))
            return fail_path(c, cn, "fov_deg",
                             "fov_deg (full horizontal field of view) must be > 0 and < 180, "
                             "got %s.",
                             got(c, cn, "fov_deg"));
    }
    /* view direction: nonzero and finite (look_at - position can overflow) */
    dir = glint_vec3_sub(cam->look_at, cam->position);
    m = glint_vec3_max_abs(dir);
    if (!(m > 0.0) || !glint_vec3_isfinite(dir))
        return fail_path(c, cn, rc->look_at ? "look_at" : "position",
                         "camera look_at must differ from position (and be a finite "
                         "distance from it).");
    /* up: nonzero and not parallel to the view direction (geom/frame.h, the
     * frame the renderer and the exporter use) */
    if (!glint_frame_look_at(cam->position, cam->look_at, cam->up, &frame))
        return fail_path(c, cn, rc->up ? "up" : "look_at",
                         "camera up must not be zero or parallel to the view direction "
                         "(look_at - position).");
    return GLINT_OK;
}

static glint_status lights_from_raw(struct load_ctx *c, yaml_node_t *root,
                                    const struct glint_raw_scene *raw,
                                    struct glint_scene *s)
{
    yaml_node_t *ln = glint_scene_doc_map_get(&c->doc, root, "lights");
    unsigned i;
    if (raw->lights_count == 0) return GLINT_OK;
    s->lights = calloc(raw->lights_count, sizeof *s->lights);
    if (s->lights == NULL) return fail_at(c, ln, "out of memory loading the lights.");
    for (i = 0; i < raw->lights_count; i++) {
        yaml_node_t *node = glint_scene_doc_seq_get(&c->doc, ln, i);
        struct glint_light *l = &s->lights[i];
        glint_status st =
            vec(c, node, "position", raw->lights[i].position, VEC_POINT, &l->position);
        if (st) return st;
        l->color = glint_vec3_make(1.0, 1.0, 1.0);
        if (raw->lights[i].color &&
            (st = vec(c, node, "color", raw->lights[i].color, VEC_COLOUR, &l->color)))
            return st;
        s->light_count++;
    }
    return GLINT_OK;
}

static glint_status material_from_raw(struct load_ctx *c, yaml_node_t *mn,
                                      const struct glint_raw_material *rm,
                                      struct glint_material *m)
{
    glint_status st;
    if (rm == NULL) return GLINT_OK; /* {}: every default */
    if (rm->ka && (st = vec(c, mn, "ka", rm->ka, VEC_COLOUR, &m->ka))) return st;
    if (rm->kd && (st = vec(c, mn, "kd", rm->kd, VEC_COLOUR, &m->kd))) return st;
    if (rm->ks && (st = vec(c, mn, "ks", rm->ks, VEC_COLOUR, &m->ks))) return st;
    if (rm->shininess) {
        if ((st = num(c, mn, "shininess", *rm->shininess, &m->shininess))) return st;
        if (m->shininess < 0.0)
            return fail_path(c, mn, "shininess", "shininess must be >= 0, got %s.",
                             got(c, mn, "shininess"));
        if (m->shininess > SHININESS_MAX)
            return fail_path(c, mn, "shininess",
                             "shininess must be at most " LIMIT_TEXT(SHININESS_MAX)
                             ", got %s.",
                             got(c, mn, "shininess"));
    }
    if (rm->reflect) {
        if ((st = num(c, mn, "reflect", *rm->reflect, &m->reflect))) return st;
        if (m->reflect < 0.0 || m->reflect > 1.0)
            return fail_path(c, mn, "reflect", "reflect must be in [0, 1], got %s.",
                             got(c, mn, "reflect"));
    }
    if (rm->refract) {
        if ((st = num(c, mn, "refract", *rm->refract, &m->refract))) return st;
        if (m->refract < 0.0 || m->refract > 1.0)
            return fail_path(c, mn, "refract", "refract must be in [0, 1], got %s.",
                             got(c, mn, "refract"));
    }
    if (m->reflect + m->refract > 1.0 + COEFF_SUM_TOL)
        return fail_path(c, mn, "refract",
                         "reflect + refract must be <= 1, got %.17g + %.17g = %.17g.",
                         m->reflect, m->refract, m->reflect + m->refract);
    if (rm->ior) {
        if ((st = ior_value(c, mn, "ior", *rm->ior, &m->ior))) return st;
    }
    if (rm->absorption &&
        (st = vec(c, mn, "absorption", rm->absorption, VEC_ABSORPTION, &m->absorption)))
        return st;
    if (rm->fresnel) m->fresnel = *rm->fresnel;
    if (rm->checker) {
        if ((st = vec(c, mn, "checker.a", rm->checker->a, VEC_COLOUR, &m->checker.a))) return st;
        if ((st = vec(c, mn, "checker.b", rm->checker->b, VEC_COLOUR, &m->checker.b))) return st;
        if ((st = num(c, mn, "checker.size", rm->checker->size, &m->checker.size)))
            return st;
        if (!(m->checker.size > 0.0))
            return fail_path(c, mn, "checker.size", "size must be > 0, got %s.",
                             got(c, mn, "checker.size"));
        if ((st = length_max(c, mn, "checker.size", m->checker.size))) return st;
        m->has_checker = 1;
    }
    return GLINT_OK;
}

/* Byte offset of a libyaml mark index, which counts characters (after a byte
 * order mark, which it skips): the text has passed libyaml's reader, so it is
 * well-formed UTF-8 and every character starts at a non-continuation byte. */
static size_t byte_offset(const char *text, size_t len, size_t char_index)
{
    size_t b = 0, chars = 0;
    if (len >= 3 && memcmp(text, "\xEF\xBB\xBF", 3) == 0) b = 3;
    while (b < len && chars < char_index) {
        b++;
        while (b < len && ((unsigned char)text[b] & 0xC0) == 0x80) b++;
        chars++;
    }
    return b;
}

/* The materials section: a mapping from names, which libcyaml cannot describe,
 * so each value is cut out of the text and loaded with the material schema. The
 * cut keeps its column (spaces in front), so block-style values keep their
 * indentation. */
static glint_status materials_load(struct load_ctx *c, const char *text, size_t len,
                                   yaml_node_t *root, struct glint_scene *s)
{
    yaml_node_t *ms = glint_scene_doc_map_get(&c->doc, root, "materials");
    size_t i, n;
    char desc[96];
    if (ms == NULL) return GLINT_OK;
    if (ms->type != YAML_MAPPING_NODE) {
        glint_scene_doc_describe(ms, desc, sizeof desc);
        return fail_at(c, ms, "materials must be a mapping from names to materials, got %s.",
                       desc);
    }
    n = glint_scene_doc_length(ms);
    if (n == 0) return GLINT_OK;
    s->materials = calloc(n, sizeof *s->materials);
    if (s->materials == NULL) return fail_at(c, ms, "out of memory loading the materials.");
    for (i = 0; i < n; i++) {
        yaml_node_pair_t *p = &ms->data.mapping.pairs.start[i];
        yaml_node_t *key = yaml_document_get_node(&c->doc, p->key);
        yaml_node_t *val = yaml_document_get_node(&c->doc, p->value);
        struct glint_material *m = &s->materials[i];
        struct glint_raw_material *rm = NULL;
        char q[64], disp[96], *cut;
        size_t start, end, col;
        glint_status st;
        /* keys are scalars (check_tree) */
        glint_scene_doc_quote(key->data.scalar.value, key->data.scalar.length, q, sizeof q);
        if (key->data.scalar.length == 0)
            return fail_at(c, key, "a material name must not be empty.");
        if (key->data.scalar.length >= GLINT_NAME_MAX)
            return fail_at(c, key, "material name '%s' is too long (at most %d bytes).", q,
                           GLINT_NAME_MAX - 1);
        if (memchr(key->data.scalar.value, '\0', key->data.scalar.length) != NULL)
            return fail_at(c, key, "material name '%s' contains a NUL byte.", q);
        snprintf(disp, sizeof disp, "material '%s'", q);
        if (val->type != YAML_MAPPING_NODE) {
            glint_scene_doc_describe(val, desc, sizeof desc);
            return fail_at(c, val, "%s must be a mapping of material keys, got %s.", disp,
                           desc);
        }
        glint_material_defaults(m);
        memcpy(m->name, key->data.scalar.value, key->data.scalar.length);
        m->name[key->data.scalar.length] = '\0';
        s->material_count++;

        start = byte_offset(text, len, val->start_mark.index);
        end = byte_offset(text, len, val->end_mark.index);
        col = val->start_mark.column;
        if (start > len || end > len || end < start)
            return fail_at(c, val, "%s could not be located in the text.", disp);
        cut = malloc(col + (end - start) + 1);
        if (cut == NULL) return fail_at(c, val, "out of memory loading %s.", disp);
        memset(cut, ' ', col);
        memcpy(cut + col, text + start, end - start);
        cut[col + end - start] = '\0';
        st = cyaml_load(c, cut, col + (end - start), &glint_scene_schema_material,
                        (void **)&rm, val, disp);
        free(cut);
        if (st == GLINT_OK) st = material_from_raw(c, val, rm, m);
        if (rm) cyaml_free(&c->cfg, &glint_scene_schema_material, rm, 0);
        if (st != GLINT_OK) return st;
    }
    return GLINT_OK;
}

static int material_index(const struct glint_scene *s, const char *name)
{
    int i;
    for (i = 0; i < s->material_count; i++)
        if (strcmp(s->materials[i].name, name) == 0) return i;
    return -1;
}

/* "a, b, c" of the defined material names, for unknown-name messages. */
static void material_names(const struct glint_scene *s, char *buf, size_t size)
{
    size_t o = 0;
    int i;
    if (s->material_count == 0) {
        snprintf(buf, size, "no materials are defined");
        return;
    }
    o = (size_t)snprintf(buf, size, "defined: ");
    for (i = 0; i < s->material_count && o < size; i++) {
        char q[64];
        glint_scene_doc_quote((const unsigned char *)s->materials[i].name,
                              strlen(s->materials[i].name), q, sizeof q);
        o += (size_t)snprintf(buf + o, size - o, "%s%s", i ? ", " : "", q);
    }
}

static glint_status object_from_raw(struct load_ctx *c, yaml_node_t *on, unsigned idx,
                                    const struct glint_raw_object *ro,
                                    const struct glint_scene *s, struct glint_object *o)
{
    static const char *const shapes[] = {"sphere", "plane", "hollow_sphere"};
    glint_status st;
    char names[512], q[64];
    int count = !!ro->sphere + !!ro->plane + !!ro->hollow_sphere;
    memset(o, 0, sizeof *o);
    o->line = (int)on->start_mark.line + 1;
    o->col = (int)on->start_mark.column + 1;
    o->fill_material = -1;

    /* exactly one shape */
    if (count == 0)
        return fail_at(c, on,
                       "objects[%u] has no shape; give exactly one of sphere, plane, "
                       "hollow_sphere.",
                       idx);
    if (count > 1) {
        size_t k, np = glint_scene_doc_length(on);
        const char *first = NULL;
        for (k = 0; k < np; k++) {
            yaml_node_t *key =
                yaml_document_get_node(&c->doc, on->data.mapping.pairs.start[k].key);
            int j;
            for (j = 0; j < 3; j++) {
                if (!glint_scene_doc_scalar_is(key, shapes[j])) continue;
                if (first == NULL) {
                    first = shapes[j];
                } else {
                    return fail_at(c, key,
                                   "objects[%u] has two shapes (%s and %s); give exactly "
                                   "one of sphere, plane, hollow_sphere.",
                                   idx, first, shapes[j]);
                }
            }
        }
        return fail_at(c, on, "objects[%u] has more than one shape.", idx);
    }

    /* material and fill, by name */
    o->material = material_index(s, ro->material);
    if (o->material < 0) {
        glint_scene_doc_quote((const unsigned char *)ro->material, strlen(ro->material), q,
                              sizeof q);
        material_names(s, names, sizeof names);
        return fail_path(c, on, "material", "unknown material '%s' (%s).", q, names);
    }
    if (ro->fill) {
        if (!ro->hollow_sphere)
            return fail_path(c, on, "fill",
                             "fill is only allowed on hollow_sphere objects (it names the "
                             "medium in the cavity).");
        o->fill_material = material_index(s, ro->fill);
        if (o->fill_material < 0) {
            glint_scene_doc_quote((const unsigned char *)ro->fill, strlen(ro->fill), q,
                                  sizeof q);
            material_names(s, names, sizeof names);
            return fail_path(c, on, "fill", "unknown fill material '%s' (%s).", q, names);
        }
    }

    /* the shape */
    if (ro->sphere) {
        o->shape.kind = GLINT_SHAPE_SPHERE;
        if ((st = vec(c, on, "sphere.center", ro->sphere->center, VEC_POINT,
                      &o->shape.sphere.center)))
            return st;
        if ((st = num(c, on, "sphere.radius", ro->sphere->radius, &o->shape.sphere.radius)))
            return st;
        if (!(o->shape.sphere.radius > 0.0))
            return fail_path(c, on, "sphere.radius", "radius must be > 0, got %s.",
                             got(c, on, "sphere.radius"));
        if ((st = length_max(c, on, "sphere.radius", o->shape.sphere.radius))) return st;
    } else if (ro->hollow_sphere) {
        const struct glint_raw_hollow_sphere *h = ro->hollow_sphere;
        o->shape.kind = GLINT_SHAPE_HOLLOW_SPHERE;
        if ((st = vec(c, on, "hollow_sphere.center", h->center, VEC_POINT,
                      &o->shape.shell.center)))
            return st;
        if ((st = num(c, on, "hollow_sphere.radius", h->radius, &o->shape.shell.radius)))
            return st;
        if (!(o->shape.shell.radius > 0.0))
            return fail_path(c, on, "hollow_sphere.radius", "radius must be > 0, got %s.",
                             got(c, on, "hollow_sphere.radius"));
        if ((st = length_max(c, on, "hollow_sphere.radius", o->shape.shell.radius))) return st;
        if ((st = num(c, on, "hollow_sphere.thickness", h->thickness,
                      &o->shape.shell.thickness)))
            return st;
        /* thickness < radius keeps the inner radius radius - thickness > 0 (exact
         * in binary: a > b implies a - b > 0 with gradual underflow); with
         * radius <= COORD_MAX it also keeps thickness within the coordinate limit */
        if (!(o->shape.shell.thickness > 0.0 &&
              o->shape.shell.thickness < o->shape.shell.radius))
            return fail_path(c, on, "hollow_sphere.thickness",
                             "thickness must be > 0 and < radius (%.17g), got %s.",
                             o->shape.shell.radius, got(c, on, "hollow_sphere.thickness"));
    } else {
        glint_vec3 nrm;
        double m;
        o->shape.kind = GLINT_SHAPE_PLANE;
        if ((st = vec(c, on, "plane.normal", ro->plane->normal, VEC_DIRECTION, &nrm))) return st;
        m = glint_vec3_max_abs(nrm);
        if (!(m > 0.0))
            return fail_path(c, on, "plane.normal", "plane normal must be nonzero.");
        /* scale by the largest component first: |n| neither under- nor overflows */
        o->shape.plane.normal = unit_of(nrm, m);
        o->shape.plane.offset = 0.0;
        if (ro->plane->offset) {
            if ((st = num(c, on, "plane.offset", *ro->plane->offset, &o->shape.plane.offset)))
                return st;
            if (fabs(o->shape.plane.offset) > COORD_MAX)
                return fail_path(c, on, "plane.offset",
                                 "offset must be between -" LIMIT_TEXT(COORD_MAX) " and "
                                 LIMIT_TEXT(COORD_MAX) " (glint's coordinate limit), got %s.",
                                 got(c, on, "plane.offset"));
        }
    }
    return GLINT_OK;
}

static glint_status scene_from_raw(struct load_ctx *c, const char *text, size_t len,
                                   yaml_node_t *root, const struct glint_raw_scene *raw,
                                   struct glint_scene *s)
{
    glint_status st;
    yaml_node_t *objs = glint_scene_doc_map_get(&c->doc, root, "objects");
    unsigned i;
    if ((st = settings_from_raw(c, root, raw, s))) return st;
    if ((st = camera_from_raw(c, root, raw->camera, &s->camera))) return st;
    if (raw->background && (st = vec(c, root, "background", raw->background, VEC_COLOUR,
                                     &s->background)))
        return st;
    if (raw->ambient_ior) {
        if ((st = ior_value(c, root, "ambient_ior", *raw->ambient_ior, &s->ambient_ior)))
            return st;
    }
    if ((st = lights_from_raw(c, root, raw, s))) return st;
    if ((st = materials_load(c, text, len, root, s))) return st;

    if (raw->objects_count == 0)
        return fail_at(c, objs, "objects is empty; a scene needs at least one object.");
    s->objects = calloc(raw->objects_count, sizeof *s->objects);
    if (s->objects == NULL) return fail_at(c, objs, "out of memory loading the objects.");
    for (i = 0; i < raw->objects_count; i++) {
        yaml_node_t *on = glint_scene_doc_seq_get(&c->doc, objs, i);
        if ((st = object_from_raw(c, on, i, &raw->objects[i], s, &s->objects[i])))
            return st;
        s->object_count++;
    }
    return GLINT_OK;
}

/* ---- entry points -------------------------------------------------------- */

glint_status glint_scene_load_string(const char *text, size_t length, const char *name,
                                     struct glint_scene **out, struct glint_error *err)
{
    struct load_ctx *c;
    struct glint_raw_scene *raw = NULL;
    struct glint_scene *s = NULL;
    yaml_node_t *root;
    glint_status st;

    *out = NULL;
    glint_error_clear(err);
    if (name == NULL) name = "<string>";
    if (text == NULL) length = 0;
    c = calloc(1, sizeof *c);
    if (c == NULL)
        return glint_error_set(err, GLINT_EINVALID, "%s:1:1: out of memory.", name);
    c->name = name;
    c->err = err;
    c->cfg.log_fn = cyaml_log_capture;
    c->cfg.log_ctx = c;
    c->cfg.mem_fn = cyaml_mem;
    c->cfg.log_level = CYAML_LOG_ERROR;
    c->cfg.flags = CYAML_CFG_NO_ALIAS;

    st = prescan(c, text ? text : "", length);
    if (st == GLINT_OK) st = load_document(c, text, length);
    root = c->have_doc ? yaml_document_get_root_node(&c->doc) : NULL;
    if (st == GLINT_OK) st = check_tree(c, root, 0);
    if (st == GLINT_OK)
        st = cyaml_load(c, text, length, &glint_scene_schema_top, (void **)&raw, root,
                        "the top-level mapping");
    if (st == GLINT_OK && raw == NULL)
        st = fail_at(c, root, "missing required key 'camera' in the top-level mapping.");
    if (st == GLINT_OK) {
        s = malloc(sizeof *s);
        if (s == NULL) {
            st = fail_pos(c, 1, 1, "out of memory.");
        } else {
            glint_scene_defaults(s);
            snprintf(s->path, sizeof s->path, "%s", name);
            st = scene_from_raw(c, text, length, root, raw, s);
        }
    }
    if (raw) cyaml_free(&c->cfg, &glint_scene_schema_top, raw, 0);
    if (c->have_doc) yaml_document_delete(&c->doc);
    free(c);
    if (st != GLINT_OK) {
        glint_scene_destroy(s);
        return st;
    }
    *out = s;
    return GLINT_OK;
}

glint_status glint_scene_load(const char *path, struct glint_scene **out,
                              struct glint_error *err)
{
    char *text = NULL;
    size_t len = 0;
    struct glint_error io;
    glint_status st;
    *out = NULL;
    glint_error_clear(err);
    if (path == NULL || path[0] == '\0')
        return glint_error_set(err, GLINT_EIO, "<none>:1:1: no scene file was given.");
    glint_error_clear(&io);
    st = glint_fileio_read_all(path, &text, &len, &io);
    if (st != GLINT_OK) {
        /* fileio says "path: reason"; scene errors say "path:1:1: reason" */
        size_t plen = strlen(path);
        const char *reason = io.message;
        if (strncmp(reason, path, plen) == 0 && strncmp(reason + plen, ": ", 2) == 0)
            reason += plen + 2;
        return glint_error_set(err, GLINT_EIO, "%s:1:1: %s", path, reason);
    }
    st = glint_scene_load_string(text, len, path, out, err);
    free(text);
    return st;
}
