/* strtok_r is POSIX, not ISO C: without this clang (strict C11) declares it
 * implicitly as returning int, truncating the pointer (a crash on 64-bit). */
#define _POSIX_C_SOURCE 200809L
#include "cli/args.h"

#include <errno.h>
#include <math.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

int glint_args_double(const char *option, const char *text, double *out)
{
    char *end = NULL;
    double v;
    if (text == NULL || text[0] == '\0') {
        fprintf(stderr, "glint: %s expects a number, got an empty value.\n", option);
        return -1;
    }
    errno = 0;
    v = strtod(text, &end);
    if (*end != '\0' || end == text || errno == ERANGE || !isfinite(v)) {
        fprintf(stderr, "glint: %s expects a finite number, got '%s'.\n", option, text);
        return -1;
    }
    *out = v;
    return 0;
}

int glint_args_int(const char *option, const char *text, long min, long max, int *out)
{
    char *end = NULL;
    long v;
    if (text == NULL || text[0] == '\0') {
        fprintf(stderr, "glint: %s expects an integer, got an empty value.\n", option);
        return -1;
    }
    errno = 0;
    v = strtol(text, &end, 10);
    if (*end != '\0' || end == text || errno == ERANGE) {
        fprintf(stderr, "glint: %s expects an integer, got '%s'.\n", option, text);
        return -1;
    }
    if (v < min || v > max) {
        fprintf(stderr, "glint: %s must be between %ld and %ld, got %ld.\n", option, min,
                max, v);
        return -1;
    }
    *out = (int)v;
    return 0;
}

int glint_args_doubles(const char *option, const char *text, int count, double *out)
{
    char buf[256];
    char *p, *save = NULL;
    int n = 0;
    if (text == NULL || strlen(text) >= sizeof buf) {
        fprintf(stderr, "glint: %s expects %d comma-separated numbers.\n", option, count);
        return -1;
    }
    strcpy(buf, text);
    for (p = buf;; p = NULL) {
        char *tok = strtok_r(p, ",", &save);
        if (tok == NULL) break;
        if (n >= count || glint_args_double(option, tok, &out[n]) != 0) {
            fprintf(stderr, "glint: %s expects %d comma-separated numbers, got '%s'.\n",
                    option, count, text);
            return -1;
        }
        n++;
    }
    if (n != count) {
        fprintf(stderr, "glint: %s expects %d comma-separated numbers, got '%s'.\n", option,
                count, text);
        return -1;
    }
    return 0;
}

const char *glint_args_value(int argc, char **argv, int *i)
{
    if (*i + 1 >= argc) {
        fprintf(stderr, "glint: %s needs a value.\n", argv[*i]);
        return NULL;
    }
    (*i)++;
    return argv[*i];
}

int glint_args_is_help(const char *s)
{
    return strcmp(s, "-h") == 0 || strcmp(s, "--help") == 0;
}
