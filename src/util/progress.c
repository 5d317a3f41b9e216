#define _POSIX_C_SOURCE 200809L
#include "util/progress.h"

#include <stdarg.h>
#include <string.h>
#include <unistd.h>

#include "util/clock.h"

/* Characters of the bar itself: with the label, percentage, time and note the
 * line stays within an 80-column terminal. */
#define PROGRESS_BAR_WIDTH 30

void glint_progress_init_stream(struct glint_progress *p, const char *label, long long total,
                                FILE *out, double (*now)(void))
{
    p->out = out;
    p->now = now ? now : glint_clock_now;
    snprintf(p->label, sizeof p->label, "%s", label);
    p->total = total > 0 ? total : 0;
    atomic_init(&p->done, 0);
    atomic_flag_clear(&p->drawing);
    p->shown = 0;
    p->t0 = p->last = p->now();
    p->redraws = 0;
    p->note[0] = '\0';
}

void glint_progress_init(struct glint_progress *p, const char *label, long long total, int want)
{
    glint_progress_init_stream(p, label, total, want && isatty(STDERR_FILENO) ? stderr : NULL,
                               NULL);
}

/* Draws the line for the largest count seen; the caller holds p->drawing. */
static void draw(struct glint_progress *p, double t)
{
    long long d = atomic_load(&p->done);
    char bar[PROGRESS_BAR_WIDTH + 1];
    int k, filled, percent;
    if (d < p->shown) d = p->shown; /* monotonic, whatever order threads come in */
    if (p->total > 0 && d > p->total) d = p->total;
    p->shown = d;
    filled = p->total > 0 ? (int)(d * PROGRESS_BAR_WIDTH / p->total) : PROGRESS_BAR_WIDTH;
    percent = p->total > 0 ? (int)(d * 100 / p->total) : 100;
    for (k = 0; k < PROGRESS_BAR_WIDTH; k++) bar[k] = k < filled ? '#' : '.';
    bar[PROGRESS_BAR_WIDTH] = '\0';
    /* \r back to the start, \033[K clears what a longer previous line left */
    fprintf(p->out, "\rglint: %s [%s] %3d%%  %.1f s%s%s\033[K", p->label, bar, percent,
            t - p->t0, p->note[0] ? "  " : "", p->note);
    fflush(p->out);
    p->last = t;
    p->redraws++;
}

/* Redraws when due and no other thread is drawing (that one shows the news). */
static void maybe_draw(struct glint_progress *p)
{
    double t;
    if (atomic_flag_test_and_set(&p->drawing)) return;
    t = p->now();
    if (t - p->last >= GLINT_PROGRESS_INTERVAL) draw(p, t);
    atomic_flag_clear(&p->drawing);
}

void glint_progress_add(struct glint_progress *p, long long n)
{
    if (p->out == NULL) return;
    atomic_fetch_add(&p->done, n);
    maybe_draw(p);
}

void glint_progress_note(struct glint_progress *p, const char *fmt, ...)
{
    va_list ap;
    if (p->out == NULL) return;
    va_start(ap, fmt);
    vsnprintf(p->note, sizeof p->note, fmt, ap);
    va_end(ap);
    maybe_draw(p);
}

void glint_progress_finish(struct glint_progress *p)
{
    if (p->out == NULL || p->redraws == 0) return; /* work too short to have shown a line */
    while (atomic_flag_test_and_set(&p->drawing)) {
    }
    p->note[0] = '\0';
    draw(p, p->now());
    fputc('\n', p->out);
    fflush(p->out);
    atomic_flag_clear(&p->drawing);
}
