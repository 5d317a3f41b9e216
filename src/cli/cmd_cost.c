#include <stdio.h>
#include "cli/commands.h"

/* Placeholder until this command is built: says so and exits with a usage error. */
int glint_cmd_cost(int argc, char **argv)
{
    (void)argc;
    fprintf(stderr, "glint: '%s' is not built yet.\n", argv[0]);
    return 2;
}
