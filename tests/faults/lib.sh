# Shared by the fault scripts (tests/faults/*.sh), after tests/cli/lib.sh: tiny
# scenes, fake POV-Ray programs, file hashes and leftover checks.
# shellcheck source=../cli/lib.sh
source "$(dirname "${BASH_SOURCE[0]}")/../cli/lib.sh"
# every temporary file glint makes goes below $TMPDIR: a test's own, so that
# what glint leaves behind there is seen
export TMPDIR="$TMP/tmpdir"
mkdir -p "$TMPDIR"
unset GLINT_POVRAY GLINT_POVRAY_TIMEOUT
REAL_POVRAY=$(command -v povray || true)
REAL_GNUPLOT=$(command -v gnuplot || true)

# tiny_scene FILE WIDTH HEIGHT: tests/faults/tiny.yaml at that size
tiny_scene() {
  sed -e "s/WIDTH/$2/" -e "s/HEIGHT/$3/" "$(dirname "${BASH_SOURCE[0]}")/tiny.yaml" >"$1"
}

# need_povray: skips the script (77) without POV-Ray; python3 reads summary.json
need_povray() {
  [ -n "$REAL_POVRAY" ] || { echo "SKIP: povray (3.7) is not installed; glint report needs it"; exit 77; }
  command -v python3 >/dev/null || { echo "python3 is needed to read summary.json"; exit 1; }
}

# fake_bin DIR: a directory for PATH holding gnuplot (the report's curves need
# it) and nothing else; fake_povray DIR BODY adds a `povray` that runs BODY
# (sh). The fake records its process id in DIR/povray.pids.
fake_bin() {
  mkdir -p "$1"
  [ -n "$REAL_GNUPLOT" ] && ln -sf "$REAL_GNUPLOT" "$1/gnuplot"
  return 0
}
fake_povray() {
  fake_bin "$1"
  printf '#!/bin/sh\necho $$ >>"%s/povray.pids"\n%s\n' "$1" "$2" >"$1/povray"
  chmod +x "$1/povray"
}

# hash_of FILE: its SHA-256
hash_of() { sha256sum "$1" | cut -d' ' -f1; }

# expect_same FILE HASH WHAT: FILE still has HASH
expect_same() {
  if [ "$(hash_of "$1")" = "$2" ]; then ok; else fail "$3: $1 was changed"; fi
}

# expect_no_leftovers DIR WHAT: no temporary files of glint's in DIR (its
# ".NAME.tmp-PID-N" outputs, report staging directories) nor in $TMPDIR
expect_no_leftovers() {
  local left
  left=$(find "$1" "$TMPDIR" -mindepth 1 \( -name '.*.tmp-*' -o -name '.glint-report-*' \
         -o -name 'glint-povray-*' \) 2>/dev/null | head -5)
  if [ -z "$left" ]; then ok; else fail "$2: left behind: $left"; fi
}

# wait_for_file FILE SECONDS: waits until FILE exists (1 when it never did)
wait_for_file() {
  local n=0
  while [ ! -s "$1" ]; do
    n=$((n + 1))
    [ "$n" -gt $(($2 * 20)) ] && return 1
    sleep 0.05
  done
  return 0
}

# wait_handler PID SECONDS: waits until process PID catches SIGINT and SIGTERM
# (its /proc status lists them in SigCgt: glint's main() has installed its
# handler); 1 if it never did. A signal before that would kill glint outright.
wait_handler() {
  local n=0 mask
  while :; do
    mask=$(sed -n 's/^SigCgt:\t*//p' "/proc/$1/status" 2>/dev/null)
    # bit 1 is SIGINT (2), bit 14 SIGTERM (15)
    [ -n "$mask" ] && [ $(( 0x$mask & 0x4002 )) -eq $((0x4002)) ] && return 0
    n=$((n + 1))
    [ "$n" -gt $(($2 * 20)) ] && return 1
    sleep 0.05
  done
}

# A process that was sent SIGTERM or SIGKILL is gone once the kernel has run
# its exit: a grandchild of glint's (reparented when its parent died) may take
# a few scheduler ticks more than glint's own exit; 0.5 s (10 looks 0.05 s
# apart) is many of them.
GONE_LOOKS=10
GONE_STEP_SECONDS=0.05
# running PID: the process exists and is not a zombie (dead, not yet reaped)
running() { [ -r "/proc/$1/stat" ] && [ "$(cut -d' ' -f3 "/proc/$1/stat" 2>/dev/null)" != Z ]; }
# expect_gone PIDS WHAT: none of these processes is running (within the looks)
expect_gone() {
  local p alive n=0
  while :; do
    alive=""
    for p in $1; do running "$p" && alive="$alive $p"; done
    [ -z "$alive" ] && { ok; return; }
    n=$((n + 1))
    [ "$n" -gt "$GONE_LOOKS" ] && break
    sleep "$GONE_STEP_SECONDS"
  done
  fail "$2: still running:$alive"
  kill -9 $alive 2>/dev/null
}
