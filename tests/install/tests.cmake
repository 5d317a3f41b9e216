# The installed package (cmake --install): a consumer program outside the tree is
# built against it with find_package(glint) and with pkg-config, and run.
glint_add_script_test(NAME install_consumer LABELS install
  SCRIPT tests/install/install_consumer.sh TIMEOUT 300)
