/* glint scene: the NFF reader (load_nff.c, docs/nff.md). glint_scene_load
 * reads a path ending in `.nff` (any case) through it, so every command that
 * takes a SCENE reads NFF. */
#ifndef GLINT_LOAD_NFF_H
#define GLINT_LOAD_NFF_H

#include <stdbool.h>
#include <stddef.h>

#include "util/error.h"

struct glint_scene;

/* Loads an NFF scene from text (length bytes, not NUL-terminated); name is
 * used in messages as the path. As glint_scene_load_string: on success *out
 * owns a new scene (glint_scene_destroy), on failure *out is NULL and err says
 * "name:line:col: ...", GLINT_EINVALID (GLINT_ENOMEM when memory runs out). */
glint_status glint_scene_load_nff_string(const char *text, size_t length, const char *name,
                                         struct glint_scene **out, struct glint_error *err);

/* Whether path names an NFF file (ends in ".nff", any case). */
bool glint_load_is_nff(const char *path);

#endif
