/* glint: the command-line driver. Everything lives in libglint; this is main(),
 * the one place a status becomes an exit code. */
#include "cli/commands.h"

int main(int argc, char **argv)
{
    return glint_status_exit_code(glint_cli_main(argc, argv));
}
