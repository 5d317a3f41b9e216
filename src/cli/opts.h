/* glint CLI options: one table per command drives parsing (getopt_long), range
 * checks and the option part of --help, so each option lives in one row.
 *
 * Conventions every command shares (README "Command line"):
 *   - options and operands mix in any order; `--` ends the options;
 *   - a value follows as the next argument or after '=' (--depth 3, --depth=3);
 *   - long names must be written in full: getopt_long would take a unique
 *     prefix (--wid for --width), glint refuses it, so that a script keeps its
 *     meaning when an option is added later;
 *   - -h and --help print the help on stdout and end the command with GLINT_OK.
 * Every refusal prints one sentence "glint: CMD: ..." to stderr and returns
 * GLINT_EUSAGE. Who frees: nothing is allocated; text values point into argv. */
#ifndef GLINT_CLI_OPTS_H
#define GLINT_CLI_OPTS_H

#include <stddef.h>
#include <stdio.h>

#include "util/error.h"

enum glint_opt_kind {
    GLINT_OPT_FLAG,   /* no value: sets an int field to 1 */
    GLINT_OPT_INT,    /* a decimal integer in [min, max], into an int */
    GLINT_OPT_NUMBER, /* a finite number in [min, max], into a double */
    GLINT_OPT_REAL,   /* any number, also nan and inf, into a double: the command
                         checks the value itself (an invalid value is EINVALID,
                         exit 3, where a word that is no number is EUSAGE) */
    GLINT_OPT_TEXT,   /* any text, into a const char * */
    GLINT_OPT_CHOICE, /* one of the '|'-separated words of `choices`, into a
                         const char * */
    GLINT_OPT_CUSTOM  /* the row's parse function reads the value */
};

struct glint_opt {
    const char *name;         /* long name, without "--" */
    int short_name;           /* 'o' for -o, or 0 */
    enum glint_opt_kind kind;
    size_t offset;            /* of the field in the command's option struct */
    const char *metavar;      /* value placeholder in --help ("N", "OUT.exr") */
    double min, max;          /* INT and NUMBER: inclusive range */
    const char *choices;      /* CHOICE: "json|dot" */
    /* CUSTOM: reads value into the option struct; prints its own message
     * ("glint: CMD: ...") and returns GLINT_EUSAGE when it refuses */
    glint_status (*parse)(const char *cmd, const struct glint_opt *opt, const char *value,
                          void *values);
    int required;             /* the command line must give it */
    const char *help;         /* one line of --help */
};

/* One command's command line: its options and its operands. */
struct glint_cmd_spec {
    const char *name;                  /* "render", "curves" */
    const char *synopsis;              /* the "usage: ..." lines, each ending in \n */
    const char *about;                 /* what the command does, after the synopsis */
    void (*about_fn)(FILE *out);       /* or printed by this (for texts with numbers) */
    const char *epilogue;              /* printed after the options, or NULL */
    const struct glint_opt *opts;
    size_t nopts;
    const char *operands;              /* "a SCENE file", for the missing-operand message */
    int min_operands, max_operands;
};

/* The .opts and .nopts of a spec from a table array. */
#define GLINT_OPTS_TABLE(table) .opts = (table), .nopts = sizeof(table) / sizeof((table)[0])

/* Up to this many operands are collected; no command takes more than two, and
 * one more than a command's max_operands is enough to refuse the extra one. */
#define GLINT_OPTS_MAX_OPERANDS 4

/* Rows one table may have: the longest (report) has 11. */
#define GLINT_OPTS_MAX_ROWS 30

struct glint_opts_result {
    const char *operands[GLINT_OPTS_MAX_OPERANDS];
    int noperands;
    int help;                              /* --help was given (and printed): done */
    unsigned char given[GLINT_OPTS_MAX_ROWS]; /* row i was on the command line */
};

/* Parses argv[1..argc-1] (argv[0] is the command name) against spec, storing
 * values into the struct at `values` (the caller sets its defaults first).
 * GLINT_OK, or GLINT_EUSAGE after printing the reason. Uses getopt_long's
 * process-wide optind/optarg, which it resets first: call it from one thread. */
glint_status glint_opts_parse(const struct glint_cmd_spec *spec, int argc, char **argv,
                              void *values, struct glint_opts_result *res);

/* True if the row named name (without "--") was on the command line. */
int glint_opts_given(const struct glint_cmd_spec *spec, const struct glint_opts_result *res,
                     const char *name);

/* Prints the whole --help of spec (synopsis, about, generated options, epilogue). */
void glint_opts_help(const struct glint_cmd_spec *spec, FILE *out);

/* A usage error in the shared format: "glint: CMD: <sentence>" on stderr, and
 * GLINT_EUSAGE to return. */
glint_status glint_opts_refuse(const char *cmd, const char *fmt, ...)
#if defined(__GNUC__)
    __attribute__((format(printf, 2, 3)))
#endif
    ;

/* The value of option o as a number (a finite one if finite_only), for the
 * parse functions of CUSTOM rows. GLINT_OK, or GLINT_EUSAGE after a message. */
glint_status glint_opts_number(const char *cmd, const struct glint_opt *o, const char *text,
                               int finite_only, double *out);

/* "A,B" or "A,B,C" as the value of option o: exactly `count` (at most 3)
 * comma-separated numbers, finite ones only if finite_only. GLINT_OK, or
 * GLINT_EUSAGE after "--NAME expects three numbers METAVAR, got '...'". */
glint_status glint_opts_doubles(const char *cmd, const struct glint_opt *o, const char *text,
                                int count, int finite_only, double *out);

/* A macro's value as a string, for defaults in help lines. */
#define GLINT_CLI_STR(x) GLINT_CLI_STR_(x)
#define GLINT_CLI_STR_(x) #x

/* Address of the field of a row in the option struct. */
#define GLINT_OPT_FIELD(values, opt) ((void *)((char *)(values) + (opt)->offset))

#endif
