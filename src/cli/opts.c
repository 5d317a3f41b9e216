/* glint CLI options: the table-driven parser on glibc's getopt_long. */
#define _GNU_SOURCE /* getopt_long */
#include "cli/opts.h"

#include <errno.h>
#include <getopt.h>
#include <math.h>
#include <stdarg.h>
#include <stdlib.h>
#include <string.h>

/* getopt_long reports a long option by its `val`: rows are numbered from here,
 * above every char, so a row's index is val - OPT_VAL_BASE. */
#define OPT_VAL_BASE 256
/* getopt_long's array: every row, --help and the terminating row. */
#define OPT_LONG_MAX (GLINT_OPTS_MAX_ROWS + 2)
/* Room for getopt_long's short-option string: ":" first, then "x:" per option. */
#define OPT_SHORT_MAX (2 * OPT_LONG_MAX + 4)
/* Width of the option column of --help, and of a whole line (a terminal's 80
 * columns less one, so that no line wraps). */
#define HELP_COLUMN 24
#define HELP_WIDTH 79

glint_status glint_opts_refuse(const char *cmd, const char *fmt, ...)
{
    va_list ap;
    fprintf(stderr, "glint: %s: ", cmd);
    va_start(ap, fmt);
    vfprintf(stderr, fmt, ap);
    va_end(ap);
    fputc('\n', stderr);
    return GLINT_EUSAGE;
}

/* ---- values */

static glint_status parse_int(const char *cmd, const struct glint_opt *o, const char *text,
                              int *out)
{
    char *end = NULL;
    long v;
    if (text[0] == '\0')
        return glint_opts_refuse(cmd, "--%s expects an integer, got an empty value.", o->name);
    errno = 0;
    v = strtol(text, &end, 10);
    if (*end != '\0' || end == text || errno == ERANGE)
        return glint_opts_refuse(cmd, "--%s expects an integer, got '%s'.", o->name, text);
    if ((double)v < o->min || (double)v > o->max)
        return glint_opts_refuse(cmd, "--%s must be between %.0f and %.0f, got %ld.", o->name,
                                 o->min, o->max, v);
    *out = (int)v;
    return GLINT_OK;
}

enum number_read { NUMBER_READ, NUMBER_NOT_A_NUMBER, NUMBER_NOT_FINITE };

/* Reads a whole string as a number; NUMBER_NOT_FINITE only if finite_only and
 * it is nan, inf or overflows. Prints nothing. */
static enum number_read read_number(const char *text, int finite_only, double *out)
{
    char *end = NULL;
    double v;
    errno = 0;
    v = strtod(text, &end);
    if (*end != '\0' || end == text) return NUMBER_NOT_A_NUMBER;
    if (finite_only && (errno == ERANGE || !isfinite(v))) return NUMBER_NOT_FINITE;
    *out = v;
    return NUMBER_READ;
}

glint_status glint_opts_number(const char *cmd, const struct glint_opt *o, const char *text,
                               int finite_only, double *out)
{
    enum number_read r;
    if (text[0] == '\0')
        return glint_opts_refuse(cmd, "--%s expects a number, got an empty value.", o->name);
    r = read_number(text, finite_only, out);
    if (r == NUMBER_NOT_A_NUMBER) return glint_opts_refuse(cmd, "--%s expects a number, got '%s'.", o->name, text);
    if (r == NUMBER_NOT_FINITE)
        return glint_opts_refuse(cmd, "--%s expects a finite number, got '%s'.", o->name, text);
    return GLINT_OK;
}

static glint_status parse_bounded(const char *cmd, const struct glint_opt *o,
                                  const char *text, double *out)
{
    double v;
    if (glint_opts_number(cmd, o, text, 1, &v) != GLINT_OK) return GLINT_EUSAGE;
    if (v < o->min || v > o->max) {
        if (isinf(o->max))
            return glint_opts_refuse(cmd, "--%s must be >= %g, got '%s'.", o->name, o->min,
                                     text);
        return glint_opts_refuse(cmd, "--%s must be in [%g, %g], got '%s'.", o->name, o->min,
                                 o->max, text);
    }
    *out = v;
    return GLINT_OK;
}

/* The words of "a|b|c" as "a, b or c" into buf. */
static void choice_words(const char *choices, char *buf, size_t size)
{
    const char *p = choices;
    size_t used = 0;
    buf[0] = '\0';
    while (*p && used < size) {
        size_t len = strcspn(p, "|");
        const char *sep = used == 0 ? "" : p[len] == '\0' ? " or " : ", ";
        used += (size_t)snprintf(buf + used, size - used, "%s%.*s", sep, (int)len, p);
        p += len;
        if (*p == '|') p++;
    }
}

static glint_status parse_choice(const char *cmd, const struct glint_opt *o, const char *text,
                                 const char **out)
{
    const char *p = o->choices;
    char words[128];
    size_t n = strlen(text);
    while (*p) {
        size_t len = strcspn(p, "|");
        if (len == n && strncmp(p, text, n) == 0) {
            *out = text;
            return GLINT_OK;
        }
        p += len;
        if (*p == '|') p++;
    }
    choice_words(o->choices, words, sizeof words);
    return glint_opts_refuse(cmd, "--%s must be %s, got '%s'.", o->name, words, text);
}

glint_status glint_opts_doubles(const char *cmd, const struct glint_opt *o, const char *text,
                                int count, int finite_only, double *out)
{
    static const char *const words[] = {"no", "one", "two", "three"};
    const char *p = text;
    int n = 0;
    /* split by hand: an empty field ("1,", ",1", "1,,2") is an error, where
     * strtok would skip it */
    for (;;) {
        char field[128];
        size_t len = strcspn(p, ",");
        if (n == count || len == 0 || len >= sizeof field) break;
        memcpy(field, p, len);
        field[len] = '\0';
        if (read_number(field, finite_only, &out[n]) != NUMBER_READ) break;
        n++;
        p += len;
        if (*p == '\0') {
            if (n == count) return GLINT_OK;
            break;
        }
        p++;
    }
    return glint_opts_refuse(cmd, "--%s expects %s numbers %s, got '%s'.", o->name,
                             count >= 0 && count <= 3 ? words[count] : "more",
                             o->metavar, text);
}

/* Stores one option's value (value is NULL for a flag). */
static glint_status store(const char *cmd, const struct glint_opt *o, const char *value,
                          void *values)
{
    void *field = GLINT_OPT_FIELD(values, o);
    switch (o->kind) {
    case GLINT_OPT_FLAG:
        *(int *)field = 1;
        return GLINT_OK;
    case GLINT_OPT_INT:
        return parse_int(cmd, o, value, (int *)field);
    case GLINT_OPT_NUMBER:
        return parse_bounded(cmd, o, value, (double *)field);
    case GLINT_OPT_REAL:
        return glint_opts_number(cmd, o, value, 0, (double *)field);
    case GLINT_OPT_TEXT:
        *(const char **)field = value;
        return GLINT_OK;
    case GLINT_OPT_CHOICE:
        return parse_choice(cmd, o, value, (const char **)field);
    case GLINT_OPT_CUSTOM:
        return o->parse(cmd, o, value, values);
    }
    return GLINT_EUSAGE;
}

/* ---- getopt_long */

/* getopt_long's tables: one long option per row (val OPT_VAL_BASE + row) and
 * --help; the short options after "-:" ('-': operands come back in order as
 * option 1, so argv is never permuted and POSIXLY_CORRECT changes nothing;
 * ':': a missing value is reported as ':' instead of printed by getopt). */
static glint_status build_tables(const struct glint_cmd_spec *spec, struct option *longs,
                                 char *shorts)
{
    size_t i, n = 0;
    if (spec->nopts > GLINT_OPTS_MAX_ROWS)
        return glint_opts_refuse(spec->name, "the command has %zu options, more than the "
                                 "parser's %d.", spec->nopts, GLINT_OPTS_MAX_ROWS);
    shorts[n++] = '-';
    shorts[n++] = ':';
    for (i = 0; i < spec->nopts; i++) {
        const struct glint_opt *o = &spec->opts[i];
        longs[i].name = o->name;
        longs[i].has_arg = o->kind == GLINT_OPT_FLAG ? no_argument : required_argument;
        longs[i].flag = NULL;
        longs[i].val = OPT_VAL_BASE + (int)i;
        if (o->short_name) {
            shorts[n++] = (char)o->short_name;
            if (o->kind != GLINT_OPT_FLAG) shorts[n++] = ':';
        }
    }
    shorts[n++] = 'h';
    shorts[n] = '\0';
    longs[i].name = "help";
    longs[i].has_arg = no_argument;
    longs[i].flag = NULL;
    longs[i].val = 'h';
    memset(&longs[i + 1], 0, sizeof longs[i + 1]);
    return GLINT_OK;
}

/* True if the argument arg ("--name" or "--name=value") spells name in full. */
static int spelled_out(const char *arg, const char *name)
{
    size_t len = strcspn(arg + 2, "=");
    return strncmp(arg, "--", 2) == 0 && len == strlen(name) && !strncmp(arg + 2, name, len);
}

/* The option as the user wrote it, without "=value", for messages. */
static const char *as_written(const char *arg, int short_name, char *buf, size_t size)
{
    if (strncmp(arg, "--", 2) == 0)
        snprintf(buf, size, "%.*s", (int)strcspn(arg, "="), arg);
    else
        snprintf(buf, size, "-%c", short_name);
    return buf;
}

static const struct glint_opt *row_of(const struct glint_cmd_spec *spec, int c)
{
    size_t i;
    if (c >= OPT_VAL_BASE) return &spec->opts[c - OPT_VAL_BASE];
    for (i = 0; i < spec->nopts; i++)
        if (spec->opts[i].short_name == c) return &spec->opts[i];
    return NULL;
}

/* What getopt_long refused ('?', ':'), or an abbreviation it took, as one
 * sentence; optopt names the option getopt_long matched, if any. */
static glint_status refuse_option(const struct glint_cmd_spec *spec, int c, const char *arg)
{
    const int is_long = strncmp(arg, "--", 2) == 0;
    const char *meant = NULL;
    char text[128];
    as_written(arg, optopt, text, sizeof text);
    if (is_long && optopt >= OPT_VAL_BASE) meant = spec->opts[optopt - OPT_VAL_BASE].name;
    if (is_long && optopt == 'h') meant = "help";
    if (meant != NULL && !spelled_out(arg, meant))
        return glint_opts_refuse(spec->name, "'%s' is not an option; write --%s in full.", text,
                                 meant);
    if (c == ':') return glint_opts_refuse(spec->name, "%s needs a value.", text);
    if (meant != NULL) return glint_opts_refuse(spec->name, "%s takes no value.", text);
    return glint_opts_refuse(spec->name, "unknown option '%s' (see glint %s --help).", text,
                             spec->name);
}

static glint_status check_operands(const struct glint_cmd_spec *spec,
                                   const struct glint_opts_result *res)
{
    size_t i;
    if (res->noperands < spec->min_operands) {
        fprintf(stderr, "glint: %s needs %s.\n", spec->name, spec->operands);
        fputs(spec->synopsis, stderr);
        return GLINT_EUSAGE;
    }
    for (i = 0; i < spec->nopts; i++)
        if (spec->opts[i].required && !res->given[i])
            return glint_opts_refuse(spec->name, "--%s is required (see glint %s --help).",
                                     spec->opts[i].name, spec->name);
    return GLINT_OK;
}

static glint_status add_operand(const struct glint_cmd_spec *spec, const char *arg,
                                struct glint_opts_result *res)
{
    if (res->noperands >= spec->max_operands || res->noperands >= GLINT_OPTS_MAX_OPERANDS)
        return glint_opts_refuse(spec->name, "unexpected argument '%s' (see glint %s --help).",
                                 arg, spec->name);
    res->operands[res->noperands++] = arg;
    return GLINT_OK;
}

glint_status glint_opts_parse(const struct glint_cmd_spec *spec, int argc, char **argv,
                              void *values, struct glint_opts_result *res)
{
    struct option longs[OPT_LONG_MAX];
    char shorts[OPT_SHORT_MAX];
    glint_status st = build_tables(spec, longs, shorts);
    memset(res, 0, sizeof *res);
    if (st != GLINT_OK) return st;
    optind = 0; /* 0, not 1: glibc then also forgets a previous call's state */
    opterr = 0; /* the messages are glint's own */
    for (;;) {
        int at = optind > 0 ? optind : 1; /* the argument getopt_long reads next */
        int c = getopt_long(argc, argv, shorts, longs, NULL);
        const struct glint_opt *o = NULL;
        if (c == -1) break;
        if (c == 1) {
            st = add_operand(spec, optarg, res);
        } else if (c == 'h') {
            if (strncmp(argv[at], "--", 2) == 0 && !spelled_out(argv[at], "help")) {
                optopt = c;
                return refuse_option(spec, '?', argv[at]);
            }
            glint_opts_help(spec, stdout);
            res->help = 1;
            return GLINT_OK;
        } else if (c == '?' || c == ':' || (o = row_of(spec, c)) == NULL) {
            return refuse_option(spec, c == ':' ? ':' : '?', argv[at]);
        } else if (c >= OPT_VAL_BASE && !spelled_out(argv[at], o->name)) {
            optopt = c;
            return refuse_option(spec, '?', argv[at]);
        } else {
            st = store(spec->name, o, optarg, values);
            res->given[o - spec->opts] = 1;
        }
        if (st != GLINT_OK) return st;
    }
    /* after "--" every argument is an operand */
    for (; optind < argc && st == GLINT_OK; optind++) st = add_operand(spec, argv[optind], res);
    return st != GLINT_OK ? st : check_operands(spec, res);
}

int glint_opts_given(const struct glint_cmd_spec *spec, const struct glint_opts_result *res,
                     const char *name)
{
    size_t i;
    for (i = 0; i < spec->nopts; i++)
        if (strcmp(spec->opts[i].name, name) == 0) return res->given[i];
    return 0;
}

/* ---- --help */

/* Prints text from column HELP_COLUMN, wrapped at spaces to HELP_WIDTH. */
static void help_text(FILE *out, const char *text)
{
    const size_t room = HELP_WIDTH - HELP_COLUMN;
    for (;;) {
        size_t len = strlen(text), cut = len;
        if (len > room) {
            for (cut = room; cut > 0 && text[cut] != ' '; cut--) continue;
            if (cut == 0) cut = len; /* one long word: leave it whole */
        }
        fprintf(out, "%.*s\n", (int)cut, text);
        if (cut == len) return;
        text += cut + 1;
        fprintf(out, "%*s", HELP_COLUMN, "");
    }
}

static void help_row(FILE *out, const struct glint_opt *o)
{
    char label[96], text[512];
    const char *metavar = o->metavar ? o->metavar : o->choices;
    int n;
    if (o->short_name)
        n = snprintf(label, sizeof label, "-%c, --%s%s%s", o->short_name, o->name,
                     metavar ? " " : "", metavar ? metavar : "");
    else
        n = snprintf(label, sizeof label, "--%s%s%s", o->name, metavar ? " " : "",
                     metavar ? metavar : "");
    /* ranges come from the table, so --help cannot disagree with the parser */
    if (o->kind == GLINT_OPT_INT)
        snprintf(text, sizeof text, "%s [%.0f, %.0f]", o->help, o->min, o->max);
    else if (o->kind == GLINT_OPT_NUMBER && isfinite(o->max))
        snprintf(text, sizeof text, "%s [%g, %g]", o->help, o->min, o->max);
    else
        snprintf(text, sizeof text, "%s", o->help);
    if (n + 4 > HELP_COLUMN)
        fprintf(out, "  %s\n%*s", label, HELP_COLUMN, "");
    else
        fprintf(out, "  %-*s", HELP_COLUMN - 2, label);
    help_text(out, text);
}

void glint_opts_help(const struct glint_cmd_spec *spec, FILE *out)
{
    size_t i;
    fputs(spec->synopsis, out);
    if (spec->about) fprintf(out, "\n%s", spec->about);
    if (spec->about_fn) {
        fputc('\n', out);
        spec->about_fn(out);
    }
    fprintf(out, "\noptions:\n");
    for (i = 0; i < spec->nopts; i++) help_row(out, &spec->opts[i]);
    fprintf(out, "  %-*s%s\n", HELP_COLUMN - 2, "-h, --help", "this text");
    if (spec->epilogue) fprintf(out, "\n%s", spec->epilogue);
}
