/* glint: the command-line driver. Everything lives in libglint; this is main(),
 * the one place a status becomes an exit code. */
#include "cli/commands.h"
#include "util/interrupt.h"

int main(int argc, char **argv)
{
    glint_status st;
    glint_interrupt_install();
    st = glint_cli_main(argc, argv);
    /* stopped by a signal: exit as a shell reports it (130 SIGINT, 143 SIGTERM) */
    if (st == GLINT_EINTERRUPTED) return glint_interrupt_exit_code();
    return glint_status_exit_code(st);
}
