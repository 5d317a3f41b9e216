# Faults (label faults): what glint does when the world goes wrong under it.
# Signals during render, report and cost; a full disk (an LD_PRELOAD library
# that fails writes with ENOSPC, /dev/full, a small tmpfs where mounting is
# allowed); POV-Ray missing, crashing and hanging; two reports into one
# directory; a memory limit. Each script says why it skips a case it cannot
# make on this machine. The whole label runs in well under a minute.
glint_add_script_test(NAME faults_signals LABELS faults SCRIPT tests/faults/faults_signals.sh
  TIMEOUT 120)
# exit 77: POV-Ray is not installed (the scene that is still compared needs it)
glint_add_script_test(NAME faults_povray LABELS faults SCRIPT tests/faults/faults_povray.sh
  TIMEOUT 120)
set_tests_properties(faults_povray PROPERTIES SKIP_RETURN_CODE 77)
glint_add_script_test(NAME faults_concurrent LABELS faults SCRIPT tests/faults/faults_concurrent.sh
  TIMEOUT 120)
set_tests_properties(faults_concurrent PROPERTIES SKIP_RETURN_CODE 77)
# The full disk: a library preloaded into glint that fails writes with ENOSPC
# (built without the sanitizers: it must not bring a second ASan runtime).
add_library(glint_enospc_shim MODULE ${CMAKE_CURRENT_LIST_DIR}/enospc_shim.c)
target_link_libraries(glint_enospc_shim PRIVATE ${CMAKE_DL_LIBS} Threads::Threads)
glint_add_script_test(NAME faults_enospc LABELS faults SCRIPT tests/faults/faults_enospc.sh
  ARGS $<TARGET_FILE:glint_enospc_shim> TIMEOUT 120)
# exit 77 under the sanitizers (no ulimit -v leaves them room)
glint_add_script_test(NAME faults_memory LABELS faults SCRIPT tests/faults/faults_memory.sh
  ARGS ${GLINT_SANITIZE} TIMEOUT 120)
set_tests_properties(faults_memory PROPERTIES SKIP_RETURN_CODE 77)
