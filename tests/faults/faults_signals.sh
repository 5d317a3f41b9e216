#!/usr/bin/env bash
# SIGINT and SIGTERM during glint render, report and cost: the process stops
# within STOP_SECONDS, stops its children (a POV-Ray that never ends, a gnuplot
# that never ends: their process ids must be gone), removes its temporary files
# and directories (in the output directory and in $TMPDIR), leaves the outputs
# that were there byte for byte as they were, says why on stderr and exits 130
# (SIGINT) or 143 (SIGTERM).
source "$(dirname "$0")/lib.sh"

# The contract: a stopped glint is gone within one second of the signal.
STOP_SECONDS=1
# How long glint may take to start (to install its signal handler): 1 s under
# the sanitizers, where every glint loads OpenImageIO's libraries first.
READY_SECONDS=30
# How long render and cost run after that before the signal: well inside their
# work, which is sized to take far longer (a render of 1600 x 1200 at 16
# samples per pixel; a cost study of every knob at 10 runs each).
WORK_SECONDS=0.5
# How long the report may take to reach POV-Ray (its first scene is 32 x 24).
REACH_SECONDS=30

scene="$TMP/s.yaml"
tiny_scene "$scene" 32 24

# started WHAT: $pid has its handler, and has worked WORK_SECONDS since
started() {
  wait_handler "$pid" "$READY_SECONDS" && ok || fail "$1: no signal handler after $READY_SECONDS s"
  sleep "$WORK_SECONDS"
}

# stop SIG CODE WHAT: sends SIG to $pid, waits, checks code, time and message
stop() {
  local sig=$1 code=$2 what=$3 t0 t1 got
  t0=$(date +%s%N)
  kill -s "$sig" "$pid"
  wait "$pid"
  got=$?
  t1=$(date +%s%N)
  if [ "$got" -eq "$code" ]; then ok; else fail "$what: exit $got, want $code"; fi
  if [ $(((t1 - t0) / 1000000)) -le $((STOP_SECONDS * 1000)) ]; then ok; else
    fail "$what: took $(((t1 - t0) / 1000000)) ms to stop after $sig"; fi
  # the message proves glint handled the signal (a shell reports a process the
  # signal killed with the same 128 + N)
  grep -q "Interrupted by $sig" "$TMP/err" && ok || fail "$what: stderr lacks 'Interrupted by $sig': $(head -c 300 "$TMP/err")"
}

for sig in INT TERM; do
  code=$((128 + $(kill -l "$sig")))

  # --- render: the outputs that were there stay; no staged output is left
  out="$TMP/render-$sig"
  mkdir -p "$out"
  echo "an earlier render" >"$out/a.exr"
  echo "an earlier png" >"$out/a.png"
  h_exr=$(hash_of "$out/a.exr") h_png=$(hash_of "$out/a.png")
  "$GLINT" render "$scene" -o "$out/a.exr" -o "$out/a.png" --width 1600 --height 1200 \
    --spp 16 --quiet >"$TMP/out" 2>"$TMP/err" &
  pid=$!
  started "render SIG$sig"
  stop "SIG$sig" "$code" "render SIG$sig"
  expect_same "$out/a.exr" "$h_exr" "render SIG$sig"
  expect_same "$out/a.png" "$h_png" "render SIG$sig"
  expect_no_leftovers "$out" "render SIG$sig"

  # --- report: stopped while POV-Ray runs (a fake one that never ends, with a
  # child of its own); the earlier report stays as it was
  bin="$TMP/bin-$sig"
  fake_povray "$bin" "/bin/sleep 1000 & echo \$! >>\"$bin/povray.pids\"; wait"
  mkdir -p "$TMP/scenes-$sig"
  cp "$scene" "$TMP/scenes-$sig/s.yaml"
  rep="$TMP/report-$sig"
  mkdir -p "$rep/scenes/s"
  echo "<html>an earlier report</html>" >"$rep/index.html"
  echo "an earlier image" >"$rep/scenes/s/glint.png"
  h_idx=$(hash_of "$rep/index.html") h_img=$(hash_of "$rep/scenes/s/glint.png")
  PATH="$bin" "$GLINT" report --scenes "$TMP/scenes-$sig" --out "$rep" --no-validation \
    >"$TMP/out" 2>"$TMP/err" &
  pid=$!
  if wait_for_file "$bin/povray.pids" "$REACH_SECONDS" && [ "$(wc -l <"$bin/povray.pids")" -ge 2 ]; then
    ok
  else
    fail "report SIG$sig: POV-Ray was not started within $REACH_SECONDS s: $(head -c 300 "$TMP/err")"
  fi
  stop "SIG$sig" "$code" "report SIG$sig"
  expect_gone "$(cat "$bin/povray.pids")" "report SIG$sig: POV-Ray and its child"
  expect_same "$rep/index.html" "$h_idx" "report SIG$sig"
  expect_same "$rep/scenes/s/glint.png" "$h_img" "report SIG$sig"
  [ ! -e "$rep/summary.json" ] && ok || fail "report SIG$sig: a summary.json appeared"
  expect_no_leftovers "$rep" "report SIG$sig"

  # --- cost, while it renders: the earlier study stays
  cst="$TMP/cost-$sig"
  mkdir -p "$cst"
  echo "an earlier study" >"$cst/cost.csv"
  h_csv=$(hash_of "$cst/cost.csv")
  "$GLINT" cost "$scene" --out "$cst" --width 160 --height 120 --runs 10 --quiet \
    >"$TMP/out" 2>"$TMP/err" &
  pid=$!
  started "cost SIG$sig"
  stop "SIG$sig" "$code" "cost SIG$sig (rendering)"
  expect_same "$cst/cost.csv" "$h_csv" "cost SIG$sig (rendering)"
  expect_no_leftovers "$cst" "cost SIG$sig (rendering)"

  # --- cost, while gnuplot draws (a fake one that never ends): gnuplot is
  # stopped and the earlier study stays
  gbin="$TMP/gbin-$sig"
  mkdir -p "$gbin"
  printf '#!/bin/sh\necho $$ >>"%s/gnuplot.pids"\nexec /bin/sleep 1000\n' "$gbin" >"$gbin/gnuplot"
  chmod +x "$gbin/gnuplot"
  PATH="$gbin" "$GLINT" cost "$scene" --out "$cst" --width 8 --height 6 --runs 1 \
    --knobs depth --quiet >"$TMP/out" 2>"$TMP/err" &
  pid=$!
  wait_for_file "$gbin/gnuplot.pids" "$REACH_SECONDS" && ok ||
    fail "cost SIG$sig: gnuplot was not started within $REACH_SECONDS s: $(head -c 300 "$TMP/err")"
  stop "SIG$sig" "$code" "cost SIG$sig (plotting)"
  expect_gone "$(cat "$gbin/gnuplot.pids")" "cost SIG$sig: gnuplot"
  expect_same "$cst/cost.csv" "$h_csv" "cost SIG$sig (plotting)"
  expect_no_leftovers "$cst" "cost SIG$sig (plotting)"
done
finish
