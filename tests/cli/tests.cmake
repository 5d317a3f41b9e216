glint_add_script_test(NAME cli_render LABELS cli SCRIPT tests/cli/test_render_cli.sh TIMEOUT 120)
