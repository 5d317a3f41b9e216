/* glint CLI argument helpers: strict number parsing with messages that name the
 * option, so `--depth x` says what was expected. All return 0 on success, -1 after
 * printing "glint: ..." to stderr. */
#ifndef GLINT_ARGS_H
#define GLINT_ARGS_H

/* Whole string must be a finite number. */
int glint_args_double(const char *option, const char *text, double *out);
/* Whole string must be an integer in [min, max]. */
int glint_args_int(const char *option, const char *text, long min, long max, int *out);
/* "A,B" or "A,B,C" of finite numbers; count is 2 or 3. */
int glint_args_doubles(const char *option, const char *text, int count, double *out);
/* Value after an option that needs one: argv[*i + 1]; advances *i. NULL (after a
 * message) if missing. */
const char *glint_args_value(int argc, char **argv, int *i);
/* True if s equals "-h" or "--help". */
int glint_args_is_help(const char *s);

#endif
