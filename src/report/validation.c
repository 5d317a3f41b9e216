/* glint report: runs the validation suites (validation_* executables of the build
 * directory) and keeps their printed tables. Each suite prints one line per check
 *   NAME   ok|FAIL   WORST [UNIT] <= TOLERANCE   SAMPLES   WHERE
 * (the unit of WORST either after it or on the indented line below), then
 * "NAME: k of n checks failed". The table is kept verbatim for the page and parsed for summary.json. */
#define _POSIX_C_SOURCE 200809L
#include <errno.h>
#include <glob.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>
#include <sys/stat.h>
#include <unistd.h>

#include "report/report_internal.h"
#include "util/clock.h"
#include "util/fileio.h"
#include "util/interrupt.h"
#include "util/process.h"
#include "util/progress.h"

/* A unit line of the table is indented by this many spaces or more: the check
 * names start in column 0, so any deeper indentation continues the line above. */
#define SUITE_UNIT_INDENT 8
/* A suite still running after this long is stopped: ctest gives each suite
 * 120 s, so only a hung suite reaches 2.5 times that. */
#define SUITE_TIMEOUT_SECONDS 300.0

static void trim(char *s)
{
    size_t n = strlen(s), k = 0;
    while (n > 0 && (s[n - 1] == ' ' || s[n - 1] == '\t' || s[n - 1] == '\r')) s[--n] = '\0';
    while (s[k] == ' ' || s[k] == '\t') k++;
    if (k) memmove(s, s + k, n - k + 1);
}

static int parse_double(const char *s, double *v)
{
    char *end;
    errno = 0;
    *v = strtod(s, &end);
    return end != s && *end == '\0' && errno == 0;
}

static int parse_ll(const char *s, long long *v)
{
    char *end;
    errno = 0;
    *v = strtoll(s, &end, 10);
    return end != s && *end == '\0' && errno == 0;
}

/* Copies token k of the line into buf (NUL-terminated); 0 if it does not fit. */
static int token(const char *const *tok, const size_t *len, int k, char *buf, size_t size)
{
    if (len[k] >= size) return 0;
    memcpy(buf, tok[k], len[k]);
    buf[len[k]] = '\0';
    return 1;
}

/* Tries to read one check line; 1 on success. Two layouts are accepted:
 *   NAME ok|FAIL WORST [UNIT words] <= TOLERANCE SAMPLES WHERE...
 * and the older one with the unit on the indented line below. */
static int parse_check_line(const char *line, struct glint_report_check *c)
{
    const char *tok[48];
    size_t len[48];
    int ntok = 0, j, k;
    const char *p = line;
    while (*p && ntok < 48) {
        while (*p == ' ' || *p == '\t') p++;
        if (!*p) break;
        tok[ntok] = p;
        while (*p && *p != ' ' && *p != '\t') p++;
        len[ntok] = (size_t)(p - tok[ntok]);
        ntok++;
    }
    for (j = 1; j + 4 < ntok; j++) {
        char a[64], b[64], d[64];
        double worst, tol;
        long long n;
        int ok, le = -1;
        if (len[j] == 2 && strncmp(tok[j], "ok", 2) == 0)
            ok = 1;
        else if (len[j] == 4 && strncmp(tok[j], "FAIL", 4) == 0)
            ok = 0;
        else
            continue;
        if (!token(tok, len, j + 1, a, sizeof a) || !parse_double(a, &worst)) continue;
        for (k = j + 2; k < ntok; k++)
            if (len[k] == 2 && strncmp(tok[k], "<=", 2) == 0) {
                le = k;
                break;
            }
        if (le < 0 || le + 2 >= ntok) continue;
        if (!token(tok, len, le + 1, b, sizeof b) || !parse_double(b, &tol)) continue;
        if (!token(tok, len, le + 2, d, sizeof d) || !parse_ll(d, &n)) continue;
        memset(c, 0, sizeof *c);
        snprintf(c->name, sizeof c->name, "%.*s", (int)(tok[j] - line), line);
        trim(c->name);
        c->ok = ok;
        c->worst = worst;
        c->tolerance = tol;
        c->samples = n;
        if (le > j + 2)
            snprintf(c->unit, sizeof c->unit, "%.*s", (int)(tok[le - 1] + len[le - 1] - tok[j + 2]),
                     tok[j + 2]);
        snprintf(c->where, sizeof c->where, "%s", tok[le + 2] + len[le + 2]);
        trim(c->where);
        return 1;
    }
    return 0;
}

void glint_report_parse_suite_table(const char *text, struct glint_report_suite *s)
{
    const char *p = text;
    char line[1024];
    int last_was_check = 0;
    struct glint_report_check scratch;
    s->checks = s->failed = s->checks_dropped = 0;
    s->summary[0] = '\0';
    while (*p) {
        const char *nl = strchr(p, '\n');
        size_t n = nl ? (size_t)(nl - p) : strlen(p);
        size_t indent = 0;
        if (n >= sizeof line) n = sizeof line - 1;
        memcpy(line, p, n);
        line[n] = '\0';
        p = nl ? nl + 1 : p + strlen(p);
        while (line[indent] == ' ') indent++;
        if (last_was_check && indent >= SUITE_UNIT_INDENT && line[indent] != '\0' &&
            s->check[s->checks - 1].unit[0] == '\0') {
            /* the unit of the worst value, on the line below its check */
            struct glint_report_check *c = &s->check[s->checks - 1];
            snprintf(c->unit, sizeof c->unit, "%s", line + indent);
            trim(c->unit);
            last_was_check = 0;
            continue;
        }
        last_was_check = 0;
        if (indent == 0 && s->checks >= GLINT_REPORT_CHECKS_MAX &&
            parse_check_line(line, &scratch)) {
            s->checks_dropped++; /* past the table's size: counted, and said on the page */
            if (!scratch.ok) s->failed++;
        } else if (indent == 0 && s->checks < GLINT_REPORT_CHECKS_MAX &&
            parse_check_line(line, &s->check[s->checks])) {
            if (!s->check[s->checks].ok) s->failed++;
            s->checks++;
            last_was_check = 1;
        } else if (strstr(line, "checks failed") != NULL) {
            snprintf(s->summary, sizeof s->summary, "%s", line);
            trim(s->summary);
        }
    }
}

/* Runs exe with stdout and stderr into the given files, in directory cwd, with
 * GLINT_VALIDATION_OUT=. (the suite's CSV lands in cwd). Returns the exit status
 * (128 + signal if it was killed, as a shell reports it; the timeout kills with
 * SIGKILL), or -1 if it could not run. */
static int run_suite(const char *exe, const char *cwd, const char *out_path,
                     const char *err_path, int *timed_out)
{
    static const char *const env[] = {"GLINT_VALIDATION_OUT=.", NULL};
    const char *argv[2];
    struct glint_process_options po;
    struct glint_process_result pr;
    struct glint_error err;
    argv[0] = exe;
    argv[1] = NULL;
    glint_process_options_init(&po, argv);
    po.cwd = cwd;
    po.stdout_path = out_path;
    po.stderr_path = err_path;
    po.env = env;
    po.timeout_seconds = SUITE_TIMEOUT_SECONDS;
    if (glint_process_run(&po, &pr, &err) != GLINT_OK) return -1;
    glint_process_result_free(&pr);
    *timed_out = pr.timed_out;
    if (pr.signal != 0) return 128 + pr.signal;
    return pr.exit_code;
}

/* validation_NAME is a suite when the source tree has validation/suite_NAME.c
 * (glint_add_validation_suite); other validation_* executables test the checkers.
 * Without a source tree to look in, every executable counts as a suite. */
static int built_as_suite(const char *name)
{
    const char *root = getenv("GLINT_SOURCE_ROOT");
    char path[GLINT_REPORT_PATH_MAX + 160];
    struct stat st;
    if (root == NULL || root[0] == '\0') root = GLINT_SOURCE_ROOT;
    snprintf(path, sizeof path, "%s/validation", root);
    if (stat(path, &st) != 0 || !S_ISDIR(st.st_mode)) return 1;
    snprintf(path, sizeof path, "%s/validation/suite_%s.c", root, name);
    return stat(path, &st) == 0;
}

static int is_suite(const char *path)
{
    struct stat st;
    const char *base = strrchr(path, '/');
    base = base ? base + 1 : path;
    /* validation_NAME, no extension (skips CSVs and build files of the same prefix) */
    if (strchr(base, '.') != NULL) return 0;
    return stat(path, &st) == 0 && S_ISREG(st.st_mode) && access(path, X_OK) == 0;
}

/* The CSVs the suite wrote into vdir (those past s->csv's size are counted). */
static void find_csvs(struct glint_report_suite *s, const char *vdir)
{
    char csvpat[GLINT_REPORT_PATH_MAX + 200];
    glob_t gc;
    size_t k;
    snprintf(csvpat, sizeof csvpat, "%s/*%s*.csv", vdir, s->name);
    if (glob(csvpat, 0, NULL, &gc) != 0) return;
    for (k = 0; k < gc.gl_pathc; k++) {
        if (s->ncsv >= (int)(sizeof s->csv / sizeof s->csv[0])) {
            s->csv_dropped++;
            continue;
        }
        snprintf(s->csv[s->ncsv++], sizeof s->csv[0], "%s", strrchr(gc.gl_pathv[k], '/') + 1);
    }
    globfree(&gc);
}

void glint_report_run_validation(struct glint_report *r, const char *dir, const char *out_dir)
{
    char pattern[GLINT_REPORT_PATH_MAX + 32], vdir[GLINT_REPORT_PATH_MAX + 32];
    glob_t g;
    size_t i;
    struct glint_error err;
    struct glint_progress progress;

    r->nsuites = 0;
    snprintf(vdir, sizeof vdir, "%s/validation", out_dir);
    if (glint_fileio_mkdirs(vdir, &err) != GLINT_OK) {
        snprintf(r->validation_note, sizeof r->validation_note, "%s", err.message);
        return;
    }
    snprintf(pattern, sizeof pattern, "%s/validation_*", dir);
    if (glob(pattern, 0, NULL, &g) != 0) {
        snprintf(r->validation_note, sizeof r->validation_note,
                 "No validation suites (validation_*) were found in %s; build them or pass "
                 "the build directory with --validation-dir.",
                 dir);
        return;
    }
    r->suites = calloc(g.gl_pathc, sizeof *r->suites);
    if (r->suites == NULL) {
        snprintf(r->validation_note, sizeof r->validation_note,
                 "Out of memory for the validation results.");
        globfree(&g);
        return;
    }
    glint_progress_init(&progress, "validation", (long long)g.gl_pathc, r->opt->progress);
    for (i = 0; i < g.gl_pathc; i++) {
        struct glint_report_suite *s;
        char out_path[GLINT_REPORT_PATH_MAX + 200], err_path[GLINT_REPORT_PATH_MAX + 200];
        char tmp[GLINT_REPORT_PATH_MAX + 300];
        const char *base;
        char *text = NULL;
        size_t len = 0;
        double t0;
        glint_progress_add(&progress, 1);
        if (glint_interrupt_signal() != 0) break; /* the report stops (report.c) */
        if (!is_suite(g.gl_pathv[i])) continue;
        s = &r->suites[r->nsuites++];
        base = strrchr(g.gl_pathv[i], '/') + 1;
        snprintf(s->name, sizeof s->name, "%s", base + strlen("validation_"));
        s->is_suite = built_as_suite(s->name);
        glint_progress_note(&progress, "%s", s->name);
        snprintf(out_path, sizeof out_path, "%s/%s.txt", vdir, s->name);
        snprintf(err_path, sizeof err_path, "%s/%s.stderr.txt", vdir, s->name);
        /* stdout goes to a temporary name first, renamed when the suite is done */
        if (glint_fileio_temp_path(out_path, tmp, sizeof tmp, &err) != GLINT_OK) {
            s->exit_code = -1;
            continue;
        }
        t0 = glint_clock_now();
        s->exit_code = run_suite(g.gl_pathv[i], vdir, tmp, err_path, &s->timed_out);
        s->seconds = glint_clock_now() - t0;
        if (glint_fileio_commit(tmp, out_path, &err) != GLINT_OK) continue;
        if (glint_fileio_read_all(out_path, &text, &len, &err) == GLINT_OK) {
            if (s->is_suite) glint_report_parse_suite_table(text, s);
            free(text);
        }
        find_csvs(s, vdir);
    }
    glint_progress_finish(&progress);
    globfree(&g);
    if (r->nsuites == 0)
        snprintf(r->validation_note, sizeof r->validation_note,
                 "No validation suites (validation_*) were found in %s.", dir);
}
