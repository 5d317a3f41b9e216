/* glint: the command-line driver. Everything lives in libglint; this is main(). */
#include "cli/commands.h"

int main(int argc, char **argv)
{
    return glint_cli_main(argc, argv);
}
