/* glint progress: the one progress line of render, report and cost on stderr.
 * Any thread may report done work (an atomic counter); the line is redrawn at most
 * once per GLINT_PROGRESS_INTERVAL by whichever thread finds it due (the others
 * skip, never wait), and it never goes backwards: the count drawn is the largest
 * seen. It is drawn only when stderr is a terminal (DESIGN.md): in a log or a pipe
 * glint is quiet. Nothing is allocated; the struct lives where the work runs. */
#ifndef GLINT_PROGRESS_H
#define GLINT_PROGRESS_H

#include <stdatomic.h>
#include <stdio.h>

/* Ten redraws a second look continuous to a reader and cost a few hundred bytes a
 * second of terminal output, whatever the amount of work (a per-tile redraw of a
 * 3000 x 2250 render wrote 390 KB). */
#define GLINT_PROGRESS_INTERVAL 0.1

#define GLINT_PROGRESS_LABEL_MAX 32
#define GLINT_PROGRESS_NOTE_MAX 96

struct glint_progress {
    FILE *out;                 /* NULL: disabled (not a terminal, or not wanted) */
    double (*now)(void);       /* the clock: glint_clock_now, or a test's */
    char label[GLINT_PROGRESS_LABEL_MAX];
    long long total;
    atomic_llong done;         /* work done so far, from any thread */
    atomic_flag drawing;       /* held by the one thread drawing */
    /* below: only touched by the thread holding `drawing` */
    long long shown;           /* the largest count drawn: the line never goes back */
    double t0, last;           /* start, and the last redraw */
    long long redraws;         /* lines drawn (for the tests) */
    char note[GLINT_PROGRESS_NOTE_MAX]; /* what is being done now (cost: the setting) */
};

/* Starts a progress line for `total` units of work; drawn only if want is set and
 * stderr is a terminal. */
void glint_progress_init(struct glint_progress *p, const char *label, long long total,
                         int want);

/* The same, drawn on out whatever it is, with the clock now (tests). */
void glint_progress_init_stream(struct glint_progress *p, const char *label, long long total,
                                FILE *out, double (*now)(void));

/* Adds n units of done work (any thread) and redraws if a redraw is due. */
void glint_progress_add(struct glint_progress *p, long long n);

/* Sets what is being done now, shown after the bar. For single-threaded callers
 * (the cost study, the report): it is not synchronised with glint_progress_add. */
void glint_progress_note(struct glint_progress *p, const char *fmt, ...)
#if defined(__GNUC__)
    __attribute__((format(printf, 2, 3)))
#endif
    ;

/* Ends the line: the final count and a newline, when anything was drawn. */
void glint_progress_finish(struct glint_progress *p);

#endif
