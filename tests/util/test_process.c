/* The process runner (util/process.h): exit codes, a signal, the timeout, the
 * captured stderr and its cap, the working directory and environment, and the
 * "not installed" case told apart from a failure. */
#define _POSIX_C_SOURCE 200809L
#include <setjmp.h>
#include <stdarg.h>
#include <stddef.h>
#include <stdint.h>

#include <cmocka.h>
#include <errno.h>
#include <signal.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

#include "util/fileio.h"
#include "util/process.h"

/* A hung child must be stopped near its timeout: 0.3 s asked, well under the
 * 5 s the child would sleep, with room for a loaded machine. */
#define TIMEOUT_ASKED 0.3
#define TIMEOUT_SLACK 3.0

static glint_status sh(const char *script, struct glint_process_options *po,
                       struct glint_process_result *pr, const char **argv)
{
    struct glint_error err;
    argv[0] = "sh";
    argv[1] = "-c";
    argv[2] = script;
    argv[3] = NULL;
    po->argv = argv;
    return glint_process_run(po, pr, &err);
}

static void test_exit_and_signal(void **state)
{
    struct glint_process_options po;
    struct glint_process_result pr;
    const char *argv[4] = {NULL, NULL, NULL, NULL};
    (void)state;
    glint_process_options_init(&po, argv);
    assert_int_equal(sh("exit 3", &po, &pr, argv), GLINT_OK);
    assert_int_equal(pr.exit_code, 3);
    assert_int_equal(pr.signal, 0);
    glint_process_result_free(&pr);
    assert_int_equal(sh("kill -TERM $$", &po, &pr, argv), GLINT_OK);
    assert_int_equal(pr.signal, SIGTERM);
    assert_int_equal(pr.exit_code, -1);
    glint_process_result_free(&pr);
}

static void test_timeout(void **state)
{
    struct glint_process_options po;
    struct glint_process_result pr;
    const char *argv[4] = {NULL, NULL, NULL, NULL};
    (void)state;
    glint_process_options_init(&po, argv);
    po.timeout_seconds = TIMEOUT_ASKED;
    assert_int_equal(sh("exec sleep 5", &po, &pr, argv), GLINT_OK);
    assert_int_equal(pr.timed_out, 1);
    assert_int_equal(pr.signal, SIGKILL);
    assert_true(pr.seconds >= TIMEOUT_ASKED && pr.seconds < TIMEOUT_SLACK);
    glint_process_result_free(&pr);
    /* the same with stderr captured: the pipe must not keep it waiting */
    po.capture_stderr = 1;
    assert_int_equal(sh("echo started >&2; exec sleep 5", &po, &pr, argv), GLINT_OK);
    assert_int_equal(pr.timed_out, 1);
    assert_true(pr.seconds < TIMEOUT_SLACK);
    assert_string_equal(pr.output, "started\n");
    glint_process_result_free(&pr);
}

static void test_capture(void **state)
{
    struct glint_process_options po;
    struct glint_process_result pr;
    const char *argv[4] = {NULL, NULL, NULL, NULL};
    (void)state;
    glint_process_options_init(&po, argv);
    po.capture_stderr = 1;
    po.capture_max = 10;
    assert_int_equal(sh("printf 0123456789abcdef >&2; echo out", &po, &pr, argv), GLINT_OK);
    assert_int_equal(pr.exit_code, 0);
    assert_int_equal(pr.output_len, 10);
    assert_string_equal(pr.output, "0123456789");
    assert_int_equal(pr.output_dropped, 6);
    glint_process_result_free(&pr);
}

static void test_cwd_env_files(void **state)
{
    static const char *const env[] = {"GLINT_PROCESS_TEST=yes", NULL};
    char dir[] = "/tmp/glint_process_XXXXXX", path[128], *text = NULL;
    struct glint_process_options po;
    struct glint_process_result pr;
    struct glint_error err;
    const char *argv[4] = {NULL, NULL, NULL, NULL};
    size_t len;
    (void)state;
    assert_non_null(mkdtemp(dir));
    snprintf(path, sizeof path, "%s/out.txt", dir);
    glint_process_options_init(&po, argv);
    po.cwd = dir;
    po.env = env;
    po.stdout_path = path;
    assert_int_equal(sh("echo \"$GLINT_PROCESS_TEST $(basename \"$PWD\")\"", &po, &pr, argv),
                     GLINT_OK);
    assert_int_equal(pr.exit_code, 0);
    assert_int_equal(glint_fileio_read_all(path, &text, &len, &err), GLINT_OK);
    assert_non_null(strstr(text, "yes glint_process_"));
    free(text);
    glint_process_result_free(&pr);
    remove(path);
    remove(dir);
}

static void test_not_found(void **state)
{
    const char *argv[] = {"glint-no-such-program", NULL};
    struct glint_process_options po;
    struct glint_process_result pr;
    struct glint_error err;
    (void)state;
    glint_process_options_init(&po, argv);
    assert_int_equal(glint_process_run(&po, &pr, &err), GLINT_EIO);
    assert_int_equal(pr.start_errno, ENOENT);
    assert_non_null(strstr(err.message, "not installed"));
    glint_process_result_free(&pr);
}

int main(void)
{
    const struct CMUnitTest tests[] = {
        cmocka_unit_test(test_exit_and_signal),
        cmocka_unit_test(test_timeout),
        cmocka_unit_test(test_capture),
        cmocka_unit_test(test_cwd_env_files),
        cmocka_unit_test(test_not_found),
    };
    return cmocka_run_group_tests(tests, NULL, NULL);
}
