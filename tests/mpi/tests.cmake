# glint-mpi (label mpi): renders on 1, 2 and 3 ranks bit-identical to glint render,
# --stats summed over the ranks, a killed worker and a killed rank 0, and a small
# cost study and a report on 2 ranks equal to glint cost's and glint report's
# but for the times. mpirun
# runs with --oversubscribe --bind-to none (3 ranks on 2 cores, each rank free
# to use its OpenMP threads) and, as CI runs as root, with OMPI_ALLOW_RUN_AS_ROOT
# and OMPI_ALLOW_RUN_AS_ROOT_CONFIRM set. Exit 77 (skip, with the reason): no
# glint-mpi in this build (no MPI found: libopenmpi-dev) or no mpirun on PATH.
# Under the sanitizers OpenMPI's own start-up allocations (MPI_Init: opal, pmix,
# hwloc, libevent) are never freed; lsan.supp names those libraries and nothing
# of glint's, so glint-mpi's own code stays leak-checked.
if(TARGET glint-mpi)
  set(GLINT_MPI_TEST_EXE $<TARGET_FILE:glint-mpi>)
else()
  set(GLINT_MPI_TEST_EXE "")
endif()
foreach(t render faults cost report)
  glint_add_script_test(NAME mpi_${t} LABELS mpi SCRIPT tests/mpi/test_mpi_${t}.sh TIMEOUT 60)
  set_property(TEST mpi_${t} APPEND PROPERTY ENVIRONMENT
    "GLINT_MPI_EXE=${GLINT_MPI_TEST_EXE}"
    "OMPI_ALLOW_RUN_AS_ROOT=1" "OMPI_ALLOW_RUN_AS_ROOT_CONFIRM=1"
    "LSAN_OPTIONS=suppressions=${CMAKE_CURRENT_LIST_DIR}/lsan.supp")
  set_tests_properties(mpi_${t} PROPERTIES SKIP_RETURN_CODE 77)
endforeach()
