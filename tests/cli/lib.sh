# Shared by the CLI test scripts: $GLINT_EXE and $GLINT_SOURCE_ROOT come from ctest.
set -u
GLINT="${GLINT_EXE:?GLINT_EXE is not set}"
ROOT="${GLINT_SOURCE_ROOT:?GLINT_SOURCE_ROOT is not set}"
TMP=$(mktemp -d)
trap 'rm -rf "$TMP"' EXIT
failures=0
checks=0
fail() { echo "FAIL: $*"; failures=$((failures + 1)); }
ok() { checks=$((checks + 1)); }
# expect_exit CODE CMD...: runs CMD, checks its exit code, keeps stderr in $TMP/err
expect_exit() {
  local want=$1; shift
  "$@" >"$TMP/out" 2>"$TMP/err"
  local got=$?
  if [ "$got" -ne "$want" ]; then fail "exit $got (want $want): $* -- $(head -c 300 "$TMP/err")"; else ok; fi
}
# expect_err PATTERN: the last command's stderr matches PATTERN (grep -E)
expect_err() { grep -Eq -- "$1" "$TMP/err" && ok || fail "stderr lacks /$1/: $(head -c 300 "$TMP/err")"; }
expect_out() { grep -Eq -- "$1" "$TMP/out" && ok || fail "stdout lacks /$1/: $(head -c 300 "$TMP/out")"; }
finish() {
  echo "$checks passed, $failures failed"
  [ "$failures" -eq 0 ]
}
