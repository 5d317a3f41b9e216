# The layering of docs/architecture.md, checked on every #include "..." of src/
# and include/glint/ (no module includes one above it or a peer).
glint_add_script_test(NAME layering LABELS unit SCRIPT tests/layering/check_layering.sh)
