/* glint CLI: one function per subcommand, each in its own cmd_*.c file.
 * Each takes the arguments after the subcommand name (argv[0] is the subcommand),
 * prints its own messages and returns an exit code of DESIGN.md:
 * 0 success, 1 comparison failed, 2 usage error, 3 invalid input, 4 I/O error. */
#ifndef GLINT_COMMANDS_H
#define GLINT_COMMANDS_H

int glint_cmd_render(int argc, char **argv);
int glint_cmd_effects(int argc, char **argv);
int glint_cmd_raytree(int argc, char **argv);
int glint_cmd_fresnel(int argc, char **argv);
int glint_cmd_curves(int argc, char **argv);
int glint_cmd_export_pov(int argc, char **argv);
int glint_cmd_compare(int argc, char **argv);
int glint_cmd_report(int argc, char **argv);
int glint_cmd_cost(int argc, char **argv);

/* The whole CLI: argv[0] is the program name. Used by main() and the CLI fuzzer. */
int glint_cli_main(int argc, char **argv);

#endif
