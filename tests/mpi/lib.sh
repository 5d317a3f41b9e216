# Shared by the mpi test scripts: $GLINT_EXE, $GLINT_MPI_EXE ("" when this build
# has no glint-mpi) and $GLINT_SOURCE_ROOT come from ctest.
# shellcheck source=../cli/lib.sh
. "${GLINT_SOURCE_ROOT:?GLINT_SOURCE_ROOT is not set}/tests/cli/lib.sh"
MPI_EXE="${GLINT_MPI_EXE-}"
if [ -n "${GLINT_MPI_SKIP-}" ]; then
  echo "SKIP: $GLINT_MPI_SKIP"
  exit 77
fi
if [ -z "$MPI_EXE" ]; then
  echo "SKIP: this build has no glint-mpi (CMake found no MPI; install libopenmpi-dev openmpi-bin)"
  exit 77
fi
if ! command -v mpirun >/dev/null; then
  echo "SKIP: no mpirun on PATH (install openmpi-bin)"
  exit 77
fi
COURSE="$ROOT/scenes/course-spheres.yaml"
# glint_mpi N ARGS...: glint-mpi on N ranks of this machine, as CI runs it
MPIRUN_ARGS=(--oversubscribe --bind-to none)
glint_mpi() {
  local n=$1; shift
  mpirun "${MPIRUN_ARGS[@]}" -n "$n" "$MPI_EXE" "$@"
}
# pixels FILE: the SHA-1 of FILE's decoded pixels, every channel (metadata, such
# as the render time, left out), as scripts/pixel-hashes.sh takes it
pixels() { iinfo --hash "$1" 2>/dev/null | sed -n 's/^ *SHA-1: *//p' | head -n 1 | grep . || echo missing; }
# counters FILE: the --stats output without the lines that hold times
counters() { grep -v -e 'Trace time' -e 'Hierarchy' "$1"; }
