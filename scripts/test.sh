#!/usr/bin/env bash
# The test command: installs what glint needs, builds, and runs every ctest suite
# (unit, cli, validation, reference, hardcases, badinput, faults, fuzz), then the
# whole suite again under AddressSanitizer + UndefinedBehaviorSanitizer, the
# libFuzzer harnesses and a five-minute sample of the mutation tests.
# Usage: scripts/test.sh [--quick]   (--quick: release build only, no sanitizers)
set -euo pipefail
cd "$(dirname "$0")/.."
quick=0
[ "${1:-}" = "--quick" ] && quick=1

scripts/install-deps.sh
scripts/build.sh release
ctest --preset release

if [ "$quick" -eq 0 ]; then
  scripts/build.sh asan
  # leak checking needs ptrace-free LSan; halt on the first UBSan report
  ASAN_OPTIONS=detect_leaks=1:abort_on_error=1 UBSAN_OPTIONS=print_stacktrace=1:halt_on_error=1 \
    ctest --preset asan -LE 'fuzz|bench|golden'

  # libFuzzer harnesses (clang 14): a bounded run of each (tests/fuzz/tests.cmake),
  # failing on a crash, a sanitizer report, a leak or a slow input; 24 s each,
  # two minutes for the five (given here too, as a build tree keeps its cache)
  CC=clang CXX=clang++ cmake -S . -B build/fuzz -DCMAKE_BUILD_TYPE=RelWithDebInfo \
    -DGLINT_FUZZ=ON -DGLINT_FUZZ_SECONDS=24 >/dev/null
  cmake --build build/fuzz --target fuzz_scene fuzz_cli fuzz_json fuzz_thresholds fuzz_image fuzz_nff -j2
  ctest --test-dir build/fuzz -L fuzz --output-on-failure

  # mutation testing: five minutes of mutants of src/optics, src/geom and the
  # tracer, the start of the fixed set of the full run (scripts/mutate.sh: 370
  # mutants, ~10 s each with the coverage map made); its CSV goes to
  # out/mutation/sample.csv
  scripts/mutate.sh --sample 300
fi
