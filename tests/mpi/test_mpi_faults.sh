#!/usr/bin/env bash
# glint-mpi when a rank dies: a worker killed (SIGKILL) mid-render, and rank 0
# killed while it renders and gathers. Each run must exit non-zero, a message
# must name the rank that failed, the outputs of an earlier run must be as they
# were (byte for byte), no temporary file may be left beside them, and no rank
# of the job may outlive mpirun.
. "$(dirname "$0")/lib.sh"

# A render of minutes (1920 x 1440 at 64 spp), so the kill lands mid-render.
SLOW=(--width 1920 --height 1440 --spp 64 --threads 1 --quiet)
# CPU seconds the victim must have used before it is killed: start-up (MPI_Init,
# loading the scene) takes well under one even under the sanitizers, so by then
# it is rendering.
CPU_BEFORE_KILL=1.0
# How long mpirun may take to end the job after a rank died (it sends SIGTERM
# to the others, then SIGKILL).
END_SECONDS=30

outdir="$TMP/out"
mkdir -p "$outdir"
# the outputs of an earlier, good run
"$GLINT" render "$COURSE" --width 64 --height 48 --quiet -o "$outdir/img.exr" -o "$outdir/img.png" ||
  fail "the earlier run of glint render failed"
before="$(cd "$outdir" && sha1sum img.exr img.png)"

rank_pid() { # MPIRUN_PID RANK: the pid of that rank (a child of mpirun), or ""
  local c
  for c in $(pgrep -P "$1"); do
    tr '\0' '\n' <"/proc/$c/environ" 2>/dev/null | grep -qx "OMPI_COMM_WORLD_RANK=$2" && echo "$c"
  done
}
cpu_seconds() { # PID: user + system CPU seconds so far
  awk -v hz="$(getconf CLK_TCK)" '{ printf "%.2f", ($14 + $15) / hz }' "/proc/$1/stat" 2>/dev/null || echo 0
}

# kill_case NAME RANKS VICTIM_RANK: the run, the kill, and every check
kill_case() {
  local name=$1 n=$2 victim=$3 mp pid="" waited=0 rc ranks
  # mpirun itself in the background (not a function: $! must be mpirun's pid)
  mpirun "${MPIRUN_ARGS[@]}" -n "$n" "$MPI_EXE" render "$COURSE" "${SLOW[@]}" \
    -o "$outdir/img.exr" -o "$outdir/img.png" >"$TMP/$name.out" 2>"$TMP/$name.err" &
  mp=$!
  # wait for the victim to be rendering (its CPU time), at most END_SECONDS
  while [ "$waited" -lt $((END_SECONDS * 10)) ]; do
    [ -z "$pid" ] && pid="$(rank_pid "$mp" "$victim")"
    if [ -n "$pid" ] && awk -v a="$(cpu_seconds "$pid")" -v b="$CPU_BEFORE_KILL" 'BEGIN { exit !(a >= b) }'; then
      break
    fi
    sleep 0.1
    waited=$((waited + 1))
  done
  if [ -z "$pid" ]; then
    fail "$name: rank $victim never started"
    kill "$mp" 2>/dev/null
    wait "$mp"
    return
  fi
  ranks="$(pgrep -P "$mp" | tr '\n' ' ')"
  kill -9 "$pid"
  wait "$mp"
  rc=$?
  [ "$rc" -ne 0 ] && ok || fail "$name: mpirun exited 0 after rank $victim was killed"
  grep -Eq "rank $victim .*(signal 9|Killed)" "$TMP/$name.err" && ok ||
    fail "$name: no message names rank $victim as killed: $(head -c 400 "$TMP/$name.err")"
  [ "$(cd "$outdir" && sha1sum img.exr img.png)" = "$before" ] && ok ||
    fail "$name: the earlier outputs were changed"
  [ "$(ls -A "$outdir" | grep -vx -e img.exr -e img.png)" = "" ] && ok ||
    fail "$name: files were left beside the outputs: $(ls -A "$outdir")"
  # a rank that is gone or a zombie (mpirun exits before init reaps its children)
  # is done; one still running after a few seconds outlived the job
  local left r tries=0
  while :; do
    left=""
    for r in $ranks; do
      [ "$(awk '{ print $3 }' "/proc/$r/stat" 2>/dev/null || echo Z)" != Z ] && left="$left $r"
    done
    [ -z "$left" ] || [ "$tries" -ge 50 ] && break
    sleep 0.1
    tries=$((tries + 1))
  done
  [ -z "$left" ] && ok || { fail "$name: ranks outlived mpirun:$left"; kill -9 $left 2>/dev/null; }
}

kill_case worker 2 1
kill_case rank0 3 0
finish
