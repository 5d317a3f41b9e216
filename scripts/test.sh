#!/usr/bin/env bash
# The test command: installs what glint needs, builds, and runs every ctest suite
# (unit, cli, validation, reference, hardcases, badinput, faults, fuzz), then the
# whole suite again under AddressSanitizer + UndefinedBehaviorSanitizer, the
# libFuzzer harnesses and a three-minute sample of the mutation tests.
# Usage: scripts/test.sh [--quick]   (--quick: release build only, no sanitizers)
set -euo pipefail
cd "$(dirname "$0")/.."
quick=0
[ "${1:-}" = "--quick" ] && quick=1

# each phase's wall time, printed at the end (CI's budget is ~20 minutes on 2 cores)
phases=()
t_phase=$(date +%s)
phase() {
  local now
  now=$(date +%s)
  phases+=("$(printf '%5d s  %s' $((now - t_phase)) "$1")")
  t_phase=$now
}
report_phases() {
  printf 'test.sh: phase times\n'
  printf '  %s\n' "${phases[@]}"
}
trap report_phases EXIT

scripts/install-deps.sh
phase "install"
scripts/build.sh release
phase "release build"
ctest --preset release
phase "release ctest"

if [ "$quick" -eq 0 ]; then
  scripts/build.sh asan
  phase "asan build"
  # leak checking needs ptrace-free LSan; halt on the first UBSan report. Left out:
  # the fuzz harnesses (their own build below), benchmarks, the golden hashes (the
  # release run's), and the tests labelled external, whose time is another
  # program's (POV-Ray on the SPD scenes, Chromium on the report): glint's part of
  # them, export-pov, render and report, runs under the sanitizers in the cli tests
  ASAN_OPTIONS=detect_leaks=1:abort_on_error=1 UBSAN_OPTIONS=print_stacktrace=1:halt_on_error=1 \
    ctest --preset asan -LE 'fuzz|bench|golden|external'
  phase "asan ctest"

  # libFuzzer harnesses (clang 14): a bounded run of each (tests/fuzz/tests.cmake),
  # failing on a crash, a sanitizer report, a leak or a slow input; 16 s each,
  # about a minute and a half for the six (given here too, as a build tree keeps its cache)
  CC=clang CXX=clang++ cmake -S . -B build/fuzz -DCMAKE_BUILD_TYPE=RelWithDebInfo \
    -DGLINT_FUZZ=ON -DGLINT_FUZZ_SECONDS=16 >/dev/null
  cmake --build build/fuzz --target fuzz_scene fuzz_cli fuzz_json fuzz_thresholds fuzz_image fuzz_nff -j2
  phase "fuzz build"
  ctest --test-dir build/fuzz -L fuzz --output-on-failure
  phase "fuzz"

  # mutation testing: three minutes of mutants of src/optics, src/geom and the
  # tracer, the start of the fixed set of the full run (scripts/mutate.sh: 370
  # mutants, ~10 s each with the coverage map made); its CSV goes to
  # out/mutation/sample.csv
  scripts/mutate.sh --sample 180
  phase "mutation sample"
fi
