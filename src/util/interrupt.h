/* glint interruption: SIGINT and SIGTERM stop a long command cleanly. The
 * handler only records the signal (an async-signal-safe store); the loops that
 * take time poll it (render tiles, report scenes and suites, cost settings, and
 * the wait for a child process, which stops the child's process group) and
 * return GLINT_EINTERRUPTED after removing their temporary files. main() turns
 * that status into 128 + the signal, as a shell reports it: 130 for SIGINT, 143
 * for SIGTERM. Outputs are renamed into place only when complete, so a stopped
 * run leaves every existing output as it was. */
#ifndef GLINT_INTERRUPT_H
#define GLINT_INTERRUPT_H

#include "util/error.h"

/* Installs the handler for SIGINT and SIGTERM (without SA_RESTART, so a blocking
 * wait returns at once). Called by main(); a program linking libglint that does
 * not call it keeps the default actions. */
void glint_interrupt_install(void);

/* The signal received since start-up (SIGINT or SIGTERM), or 0. */
int glint_interrupt_signal(void);

/* GLINT_OK, or GLINT_EINTERRUPTED with "Interrupted by SIGINT; <what> stopped."
 * in err when a signal was received. */
glint_status glint_interrupt_check(const char *what, struct glint_error *err);

/* The exit code of an interrupted run: 128 + the signal (130 if none was seen). */
int glint_interrupt_exit_code(void);

#endif
