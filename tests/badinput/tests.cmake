# Bad command lines: exit codes, messages naming the argument, no damage to files.
glint_add_script_test(NAME badinput_cli LABELS badinput TIMEOUT 300
  SCRIPT tests/badinput/cli_badinput.sh)
