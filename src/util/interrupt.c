/* glint interruption (interrupt.h). */
#define _POSIX_C_SOURCE 200809L
#include "util/interrupt.h"

#include <signal.h>
#include <string.h>

/* Written only by the handler (one store of a sig_atomic_t, which is all a
 * handler may do safely), read by the loops that poll it. */
static volatile sig_atomic_t received;

static void on_signal(int sig)
{
    if (received == 0) received = sig;
}

void glint_interrupt_install(void)
{
    struct sigaction sa;
    memset(&sa, 0, sizeof sa);
    sa.sa_handler = on_signal;
    sigemptyset(&sa.sa_mask);
    sa.sa_flags = 0; /* no SA_RESTART: poll, waitpid and nanosleep return EINTR */
    sigaction(SIGINT, &sa, NULL);
    sigaction(SIGTERM, &sa, NULL);
}

int glint_interrupt_signal(void)
{
    return (int)received;
}

glint_status glint_interrupt_check(const char *what, struct glint_error *err)
{
    int sig = glint_interrupt_signal();
    if (sig == 0) return GLINT_OK;
    return glint_error_set(err, GLINT_EINTERRUPTED, "Interrupted by %s; %s stopped.",
                           sig == SIGINT ? "SIGINT" : sig == SIGTERM ? "SIGTERM" : "a signal",
                           what);
}

int glint_interrupt_exit_code(void)
{
    int sig = glint_interrupt_signal();
    return 128 + (sig != 0 ? sig : SIGINT);
}
