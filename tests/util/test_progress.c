/* The progress line (util/progress.h): at most one redraw per
 * GLINT_PROGRESS_INTERVAL of the clock whatever the amount of work, never a
 * smaller percentage than one already shown even when threads race, the final
 * line at 100 %, and nothing at all for work too short to need a line. */
#define _POSIX_C_SOURCE 200809L
#include <setjmp.h>
#include <stdarg.h>
#include <stddef.h>
#include <stdint.h>

#include <cmocka.h>
#include <pthread.h>
#include <stdatomic.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

#include "util/progress.h"

/* The test's clock: every reading advances it by one tick, so the work of a test
 * spans a known time without sleeping. */
static atomic_llong ticks;
static double tick_seconds;

static double fake_now(void)
{
    return (double)atomic_fetch_add(&ticks, 1) * tick_seconds;
}

static void reset_clock(double seconds_per_tick)
{
    atomic_store(&ticks, 0);
    tick_seconds = seconds_per_tick;
}

/* The percentages drawn in text, in order (the first max of them); returns how
 * many were drawn, and in *backwards how often one was below the one before. */
static int percentages(const char *text, int *out, int max, int *backwards)
{
    int n = 0, last = -1;
    const char *p = text;
    *backwards = 0;
    while ((p = strstr(p, "] ")) != NULL) {
        int v = atoi(p + 2);
        if (v < last) (*backwards)++;
        if (n < max) out[n] = v;
        last = v;
        n++;
        p += 2;
    }
    return n;
}

static void test_rate_limit(void **state)
{
    char *text = NULL;
    size_t len = 0;
    FILE *f = open_memstream(&text, &len);
    struct glint_progress p;
    long long k, work = 100000;
    int pct[4096], n, backwards;
    (void)state;
    /* 100000 units of work, each reading 1 ms later: 100 s of clock at most,
     * so at most 100 s / 0.1 s redraws (+1 for the final line) */
    reset_clock(1e-3);
    glint_progress_init_stream(&p, "test", work, f, fake_now);
    for (k = 0; k < work; k++) glint_progress_add(&p, 1);
    glint_progress_finish(&p);
    fclose(f);
    n = percentages(text, pct, 4096, &backwards);
    assert_int_equal(backwards, 0);
    assert_true(p.redraws <= (long long)(100.0 / GLINT_PROGRESS_INTERVAL) + 1);
    assert_true(p.redraws >= (long long)(100.0 / GLINT_PROGRESS_INTERVAL) / 2);
    assert_int_equal(n, (int)p.redraws);
    assert_int_equal(pct[n - 1], 100);
    assert_non_null(strchr(text, '\n'));
    free(text);
}

struct worker {
    struct glint_progress *p;
    long long units;
};

static void *work(void *arg)
{
    struct worker *w = arg;
    long long k;
    for (k = 0; k < w->units; k++) glint_progress_add(w->p, 1);
    return NULL;
}

static void test_never_backwards(void **state)
{
    char *text = NULL;
    size_t len = 0;
    FILE *f = open_memstream(&text, &len);
    struct glint_progress p;
    struct worker w[4];
    pthread_t th[4];
    int last[1], n, k, backwards;
    (void)state;
    /* four threads racing on two cores, and every reading of the clock one interval
     * after the last, so a redraw is due at every unit of work: the thread that
     * draws may be one whose own unit is older than another's already drawn */
    reset_clock(GLINT_PROGRESS_INTERVAL);
    glint_progress_init_stream(&p, "race", 4 * 50000LL, f, fake_now);
    for (k = 0; k < 4; k++) {
        w[k].p = &p;
        w[k].units = 50000;
        assert_int_equal(pthread_create(&th[k], NULL, work, &w[k]), 0);
    }
    for (k = 0; k < 4; k++) pthread_join(th[k], NULL);
    glint_progress_finish(&p);
    fclose(f);
    n = percentages(text, last, 0, &backwards);
    assert_true(n > 1000);
    assert_int_equal(backwards, 0);
    assert_non_null(strstr(text + len - 40, "100%"));
    free(text);
}

static void test_short_work_is_silent(void **state)
{
    char *text = NULL;
    size_t len = 0;
    FILE *f = open_memstream(&text, &len);
    struct glint_progress p;
    int k;
    (void)state;
    /* ten units within 10 ms: no line is due, and finish adds none */
    reset_clock(1e-3);
    glint_progress_init_stream(&p, "short", 10, f, fake_now);
    for (k = 0; k < 10; k++) glint_progress_add(&p, 1);
    glint_progress_finish(&p);
    fclose(f);
    assert_int_equal(len, 0);
    free(text);
}

static void test_disabled(void **state)
{
    struct glint_progress p;
    (void)state;
    glint_progress_init_stream(&p, "off", 10, NULL, fake_now);
    glint_progress_add(&p, 5);
    glint_progress_note(&p, "%s", "nothing");
    glint_progress_finish(&p);
    assert_int_equal(p.redraws, 0);
}

int main(void)
{
    const struct CMUnitTest tests[] = {
        cmocka_unit_test(test_rate_limit),
        cmocka_unit_test(test_never_backwards),
        cmocka_unit_test(test_short_work_is_silent),
        cmocka_unit_test(test_disabled),
    };
    return cmocka_run_group_tests(tests, NULL, NULL);
}
