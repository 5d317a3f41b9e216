glint_add_script_test(NAME cli_render LABELS cli SCRIPT tests/cli/test_render_cli.sh TIMEOUT 120)
# The conventions every command shares: order, '=', '--', no abbreviations, limits.
glint_add_script_test(NAME cli_options LABELS cli SCRIPT tests/cli/test_options_cli.sh TIMEOUT 120)
glint_add_script_test(NAME cli_experiment LABELS cli SCRIPT tests/cli/test_experiment_cli.sh TIMEOUT 120)
