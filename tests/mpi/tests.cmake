# glint-mpi (label mpi): renders on 1, 2 and 3 ranks bit-identical to glint render,
# --stats summed over the ranks, a killed worker and a killed rank 0, and a small
# cost study and a report on 2 ranks equal to glint cost's and glint report's
# but for the times. mpirun
# runs with --oversubscribe --bind-to none (3 ranks on 2 cores, each rank free
# to use its OpenMP threads) and, as CI runs as root, with OMPI_ALLOW_RUN_AS_ROOT
# and OMPI_ALLOW_RUN_AS_ROOT_CONFIRM set. Exit 77 (skip, with the reason): no
# glint-mpi in this build (no MPI found: libopenmpi-dev) or no mpirun on PATH.
# Under the sanitizers (the asan preset) the label skips, saying why, unless
# -DGLINT_MPI_SANITIZE_TESTS=ON: there every rank links OpenImageIO's tree at
# start-up (1 s a process idle, see CMakeLists.txt) and needs full stacks for its
# leak report (below), so one 2-rank render of 100 x 70 took 72 s on the loaded
# 2-core machine, and the label's ~30 rank starts do not fit its 90 s budget. Run
# by hand with the option, it works: OpenMPI's own never-freed MPI_Init state is
# suppressed by lsan.supp (by its entry points, with fast_unwind_on_malloc=0, as
# OpenMPI has no frame pointers), nothing of glint's leaks, and the image is the
# Release one bit for bit.
option(GLINT_MPI_SANITIZE_TESTS "Run the mpi tests under the sanitizers too" OFF)
if(TARGET glint-mpi)
  set(GLINT_MPI_TEST_EXE $<TARGET_FILE:glint-mpi>)
else()
  set(GLINT_MPI_TEST_EXE "")
endif()
set(GLINT_MPI_SKIP "")
if(GLINT_SANITIZE AND NOT GLINT_MPI_SANITIZE_TESTS)
  set(GLINT_MPI_SKIP "sanitizer build: the mpi label runs in Release (tests/mpi/tests.cmake says why; -DGLINT_MPI_SANITIZE_TESTS=ON runs it here)")
endif()
foreach(t render faults cost report)
  glint_add_script_test(NAME mpi_${t} LABELS mpi SCRIPT tests/mpi/test_mpi_${t}.sh TIMEOUT 150)
  set_property(TEST mpi_${t} APPEND PROPERTY ENVIRONMENT
    "GLINT_MPI_EXE=${GLINT_MPI_TEST_EXE}" "GLINT_MPI_SKIP=${GLINT_MPI_SKIP}"
    "OMPI_ALLOW_RUN_AS_ROOT=1" "OMPI_ALLOW_RUN_AS_ROOT_CONFIRM=1"
    "LSAN_OPTIONS=suppressions=${CMAKE_CURRENT_LIST_DIR}/lsan.supp"
    "ASAN_OPTIONS=detect_leaks=1:abort_on_error=1:fast_unwind_on_malloc=0")
  set_tests_properties(mpi_${t} PROPERTIES SKIP_RETURN_CODE 77)
endforeach()
