#!/usr/bin/env bash
# glint-mpi speed-up on one machine: the 1920 x 1440 render of the course scene on
# 1 rank x 1 thread against 2 ranks x 1 thread (the issue asks >= 1.8x), glint
# render --threads 1 beside them (what MPI costs a single rank), and the course
# cost study on 1 and 2 ranks when glint-mpi has the cost command. Not a ctest
# test: run it on a quiet machine (docs/cluster.md has the model its numbers feed).
#
# Usage: bench/mpi.sh [RUNS]   (RUNS >= 5, default 5)
# Environment: BUILD_DIR (default build/release: glint and glint-mpi built there),
#   OUT_DIR (default bench/results), COST_RUNS (timed renders per cost setting, 5),
#   BENCH_COST=0 to time the render only.
#
# Timing rules (bench/run.sh's): every figure is a median of RUNS runs, and the
# contenders run ALTERNATELY in each round, so a change of load hits all alike.
# The wall time is the whole command's (mpirun's start-up, loading, writing the
# EXR and PNG included); the trace time is what --stats says ("Trace time": from
# the render job's creation to its last tile gathered). wall - trace is the serial
# part (start-up, scene loading, output writing) of docs/cluster.md's model.
set -euo pipefail

ROOT="$(cd "$(dirname "${BASH_SOURCE[0]}")/.." && pwd)"
RUNS="${1:-5}"
BUILD_DIR="${BUILD_DIR:-$ROOT/build/release}"
OUT="${OUT_DIR:-$ROOT/bench/results}"
COST_RUNS="${COST_RUNS:-5}"
GLINT="$BUILD_DIR/glint"
MPI="$BUILD_DIR/glint-mpi"
SCENE="$ROOT/scenes/course-spheres.yaml"
SIZE=(--width 1920 --height 1440)
if [ "$RUNS" -lt 5 ]; then
  echo "bench/mpi.sh: RUNS must be >= 5 (medians of at least 5 runs)" >&2
  exit 2
fi
for exe in "$GLINT" "$MPI"; do
  [ -x "$exe" ] || { echo "bench/mpi.sh: $exe is missing; build with scripts/build.sh release" >&2; exit 2; }
done
command -v mpirun >/dev/null || { echo "bench/mpi.sh: no mpirun (openmpi-bin)" >&2; exit 2; }
# as root (CI machines, containers) OpenMPI wants both variables
export OMPI_ALLOW_RUN_AS_ROOT=1 OMPI_ALLOW_RUN_AS_ROOT_CONFIRM=1
MPIRUN=(mpirun --oversubscribe --bind-to none)
mkdir -p "$OUT"
WORK="$(mktemp -d /tmp/glint-mpi-bench.XXXXXX)"
trap 'rm -rf "$WORK"' EXIT

now() { date +%s.%N; }
median() { sort -g | awk '{ v[NR] = $1 } END { print (NR % 2) ? v[(NR + 1) / 2] : (v[NR / 2] + v[NR / 2 + 1]) / 2 }'; }
trace_of() { awk '/Trace time/ { print $3 }' "$1"; }

# one run of one contender: appends "contender round wall trace" to mpi_runs.csv
render_one() {
  local who=$1 round=$2 t0 t1 log="$WORK/$1.stats"
  t0=$(now)
  case $who in
    glint) "$GLINT" render "$SCENE" "${SIZE[@]}" --threads 1 --stats --quiet \
             -o "$WORK/$who.exr" -o "$WORK/$who.png" >"$log" ;;
    mpi1) "${MPIRUN[@]}" -n 1 "$MPI" render "$SCENE" "${SIZE[@]}" --threads 1 --stats --quiet \
             -o "$WORK/$who.exr" -o "$WORK/$who.png" >"$log" 2>"$WORK/$who.err" ;;
    mpi2) "${MPIRUN[@]}" -n 2 "$MPI" render "$SCENE" "${SIZE[@]}" --threads 1 --stats --quiet \
             -o "$WORK/$who.exr" -o "$WORK/$who.png" >"$log" 2>"$WORK/$who.err" ;;
  esac
  t1=$(now)
  echo "render,$who,$round,$(awk -v a="$t0" -v b="$t1" 'BEGIN { printf "%.4f", b - a }'),$(trace_of "$log")" \
    >>"$OUT/mpi_runs.csv"
}

echo "section,contender,round,wall_seconds,trace_seconds" >"$OUT/mpi_runs.csv"
echo "== render 1920 x 1440, $RUNS rounds: glint, glint-mpi 1 rank, 2 ranks (1 thread each)" >&2
for ((i = 1; i <= RUNS; i++)); do
  for who in glint mpi1 mpi2; do render_one "$who" "$i"; done
done
# the three images are one image (the ctest label mpi checks this at small sizes)
h() { iinfo --hash "$1" | sed -n 's/^ *SHA-1: *//p' | head -n 1; }
[ "$(h "$WORK/glint.exr")" = "$(h "$WORK/mpi2.exr")" ] ||
  { echo "bench/mpi.sh: glint-mpi on 2 ranks gave other pixels than glint" >&2; exit 1; }

# cost: only when this glint-mpi distributes it, and unless BENCH_COST=0 (the
# study's rounds take minutes; the render's take seconds)
COST=0
if [ "${BENCH_COST:-1}" != 0 ] && "$MPI" cost --help >/dev/null 2>&1; then COST=1; fi
if [ "$COST" -eq 1 ]; then
  echo "== cost study of the course scene, $RUNS rounds: 1 rank, 2 ranks" >&2
  for ((i = 1; i <= RUNS; i++)); do
    for n in 1 2; do
      t0=$(now)
      "${MPIRUN[@]}" -n "$n" "$MPI" cost "$SCENE" --runs "$COST_RUNS" --threads 1 --quiet \
        --out "$WORK/cost$n" >/dev/null 2>"$WORK/cost$n.err"
      t1=$(now)
      echo "cost,mpi$n,$i,$(awk -v a="$t0" -v b="$t1" 'BEGIN { printf "%.4f", b - a }')," >>"$OUT/mpi_runs.csv"
    done
  done
fi

# medians and ratios
med() { awk -F, -v s="$1" -v c="$2" -v f="$3" '$1 == s && $2 == c { print $f }' "$OUT/mpi_runs.csv" | median; }
{
  echo "section,contender,wall_median,trace_median,speedup_vs_1_rank"
  w1=$(med render mpi1 4)
  for who in glint mpi1 mpi2; do
    w=$(med render "$who" 4)
    echo "render,$who,$w,$(med render "$who" 5),$(awk -v a="$w1" -v b="$w" 'BEGIN { printf "%.3f", a / b }')"
  done
  if [ "$COST" -eq 1 ]; then
    c1=$(med cost mpi1 4)
    for n in 1 2; do
      c=$(med cost "mpi$n" 4)
      echo "cost,mpi$n,$c,,$(awk -v a="$c1" -v b="$c" 'BEGIN { printf "%.3f", a / b }')"
    done
  fi
} >"$OUT/mpi.csv"
{
  echo "machine: $(uname -n), $(nproc) CPUs, $(grep -m1 'model name' /proc/cpuinfo | cut -d: -f2- | sed 's/^ //')"
  echo "compiler: $(cc --version | head -n 1); $(mpirun --version | head -n 1)"
  echo "load before the run: $(cut -d' ' -f1-3 /proc/loadavg)"
} >"$OUT/mpi_machine.txt"
column -s, -t "$OUT/mpi.csv"
# the model's inputs (docs/cluster.md): the serial part and its fraction at 1 rank
awk -F, '$1 == "render" && $2 == "mpi1" { print "serial_seconds (wall - trace, 1 rank): " $3 - $4 "; serial fraction: " ($3 - $4) / $3 }' "$OUT/mpi.csv"
