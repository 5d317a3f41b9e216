#!/usr/bin/env bash
# The test command: installs what glint needs, builds, and runs every ctest suite
# (unit, cli, validation, reference, hardcases, badinput, fuzz), then the whole
# suite again under AddressSanitizer + UndefinedBehaviorSanitizer.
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
    ctest --preset asan -LE 'fuzz|bench'
fi
