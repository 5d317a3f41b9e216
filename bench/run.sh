#!/usr/bin/env bash
# glint benchmarks: builds Release, runs every benchmark, writes bench/results/*.csv
# and prints the tables. Usage: bench/run.sh [RUNS]   (RUNS >= 5, default 5)
# Environment: BUILD_DIR (default build/bench), POVRAY (default povray), JOBS (2).
#
# Timing rules: every figure is a median of RUNS runs; glint and POV-Ray are run
# ALTERNATELY inside one loop so that a change of machine load hits both alike.
# Whole-process time is the wall time of the command (start-up, parsing, image
# output included); trace-only time is what each program reports (glint --stats
# "Trace time", POV-Ray's "Trace Time" in its statistics on stderr).
set -euo pipefail

ROOT="$(cd "$(dirname "${BASH_SOURCE[0]}")/.." && pwd)"
RUNS="${1:-5}"
BUILD_DIR="${BUILD_DIR:-$ROOT/build/bench}"
POVRAY="${POVRAY:-povray}"
JOBS="${JOBS:-2}"
OUT="$ROOT/bench/results"
SCENE="$ROOT/scenes/course-spheres.yaml"
if [ "$RUNS" -lt 5 ]; then
  echo "bench/run.sh: RUNS must be >= 5 (medians of at least 5 runs)" >&2
  exit 2
fi
mkdir -p "$OUT"
WORK="$(mktemp -d /tmp/glint-bench.XXXXXX)"
trap 'rm -rf "$WORK"' EXIT

echo "== build (Release) in $BUILD_DIR" >&2
cmake -S "$ROOT" -B "$BUILD_DIR" -DCMAKE_BUILD_TYPE=Release >/dev/null
cmake --build "$BUILD_DIR" -j"$JOBS" --target glint bench_fresnel bench_render >/dev/null
GLINT="$BUILD_DIR/glint"
BR="$BUILD_DIR/bench_render"

# ---- machine ----------------------------------------------------------------------
{
  echo "cpu: $(lscpu | sed -n 's/^Model name:[[:space:]]*//p' | head -1)"
  echo "cores: $(nproc)"
  echo "compiler: $(${CC:-cc} --version | head -1)"
  echo "build: Release (-O3 as CMake's default Release flags, -fno-fast-math -ffp-contract=off)"
  echo "povray: $("$POVRAY" --version 2>&1 | sed -n 's/^POV-Ray \([^ ]*\).*/\1/p' | head -1)"
  echo "date: $(date -u +%Y-%m-%dT%H:%M:%SZ)"
  echo "load average at start: $(cut -d' ' -f1-3 /proc/loadavg)"
} > "$OUT/machine.txt"
cat "$OUT/machine.txt"

median() { sort -g | awk '{v[NR]=$1} END {if (NR%2) print v[(NR+1)/2]; else printf "%.6f\n", (v[NR/2]+v[NR/2+1])/2}'; }
now() { date +%s.%N; }
table() { column -t -s, "$1"; echo; }

# ---- function level: Fresnel ------------------------------------------------------
echo "== Fresnel functions (ns per evaluation, worst error against MPFR)" >&2
"$BUILD_DIR/bench_fresnel" > "$OUT/fresnel.csv"
table "$OUT/fresnel.csv"

# ---- renderer throughput ----------------------------------------------------------
echo "== Mrays/s, course scene 1920x1440 depth 10" >&2
{
  "$BR" mrays "$SCENE" 1920 1440 10 1 "$RUNS"
  "$BR" mrays "$SCENE" 1920 1440 10 2 "$RUNS" | tail -n +2
} > "$OUT/mrays.csv"
table "$OUT/mrays.csv"

# ---- glint against POV-Ray ----------------------------------------------------------
# vs_povray_runs.csv: every run; vs_povray.csv: medians and ratios.
echo "== glint against POV-Ray 3.7 (alternating runs)" >&2
echo "config,run,program,wall_seconds,trace_seconds" > "$OUT/vs_povray_runs.csv"
echo "config,width,height,glint_depth,pov_max_trace_level,threads,runs,glint_wall_median,pov_wall_median,wall_ratio_glint_over_pov,glint_trace_median,pov_trace_median,trace_ratio_glint_over_pov" > "$OUT/vs_povray.csv"
vs_povray() { # name width height depth threads
  local name=$1 w=$2 h=$3 d=$4 t=$5 i t0 t1 trace
  "$GLINT" export-pov "$SCENE" -o "$WORK/$name.pov" --width "$w" --height "$h" --depth "$d" 2>/dev/null
  for i in $(seq 1 "$RUNS"); do
    t0=$(now)
    trace=$("$GLINT" render "$SCENE" -o "$WORK/$name-glint.png" --width "$w" --height "$h" \
              --depth "$d" --threads "$t" --stats --quiet | awk '/Trace time/ {print $3}')
    t1=$(now)
    echo "$name,$i,glint,$(echo "$t1 - $t0" | bc -l),$trace" >> "$OUT/vs_povray_runs.csv"
    t0=$(now)
    trace=$(cd "$WORK" && "$POVRAY" "+I$name.pov" "+O$name-pov.png" "+W$w" "+H$h" -D -A +FN16 \
              File_Gamma=1.0 "+WT$t" 2>&1 >/dev/null | sed -n 's/.*Trace Time:.*(\([0-9.]*\) seconds).*/\1/p')
    t1=$(now)
    echo "$name,$i,povray,$(echo "$t1 - $t0" | bc -l),$trace" >> "$OUT/vs_povray_runs.csv"
  done
  local gw pw gt pt
  gw=$(awk -F, -v n="$name" '$1==n && $3=="glint" {print $4}' "$OUT/vs_povray_runs.csv" | median)
  pw=$(awk -F, -v n="$name" '$1==n && $3=="povray" {print $4}' "$OUT/vs_povray_runs.csv" | median)
  gt=$(awk -F, -v n="$name" '$1==n && $3=="glint" {print $5}' "$OUT/vs_povray_runs.csv" | median)
  pt=$(awk -F, -v n="$name" '$1==n && $3=="povray" {print $5}' "$OUT/vs_povray_runs.csv" | median)
  echo "$name,$w,$h,$d,$((d + 1)),$t,$RUNS,$gw,$pw,$(echo "$gw / $pw" | bc -l | xargs printf '%.3f'),$gt,$pt,$(echo "$gt / $pt" | bc -l | xargs printf '%.3f')" >> "$OUT/vs_povray.csv"
}
vs_povray course-1920-d10-t1 1920 1440 10 1
vs_povray course-1920-d10-t2 1920 1440 10 2
vs_povray course-800-d5-t2 800 600 5 2
# the cost of starting each program (dynamic loading, no render)
{
  echo "program,startup_wall_median"
  for p in glint povray; do
    for i in $(seq 1 "$RUNS"); do
      t0=$(now)
      if [ $p = glint ]; then "$GLINT" --version >/dev/null; else "$POVRAY" --version >/dev/null 2>&1 || true; fi
      t1=$(now); echo "$t1 - $t0" | bc -l
    done | median | sed "s/^/$p,/"
  done
} > "$OUT/startup.csv"
table "$OUT/vs_povray.csv"
table "$OUT/startup.csv"

# ---- effect-driven against everything on ---------------------------------------------
echo "== analysed effects against --all-effects" >&2
cat > "$WORK/diffuse.yaml" <<'EOF'
# diffuse spheres on a checkered floor: direct light and shadows only
image:  {width: 800, height: 600}
render: {max_depth: 5, threshold: 0}
camera: {position: [0, 2.2, -7], look_at: [0, 0.9, 0], up: [0, 1, 0], fov_deg: 55}
background: [0.25, 0.35, 0.55]
lights:
  - {position: [-6, 10, -9], color: [1, 1, 1]}
materials:
  floor: {checker: {a: [0.9, 0.9, 0.9], b: [0.15, 0.15, 0.15], size: 1}, ka: [0.1, 0.1, 0.1], kd: [0.7, 0.7, 0.7]}
  red:   {kd: [0.7, 0.2, 0.2], ks: [0.5, 0.5, 0.5], shininess: 40}
objects:
  - {plane: {normal: [0, 1, 0], offset: 0}, material: floor}
  - {sphere: {center: [-3.3, 1, 1], radius: 1}, material: red}
  - {sphere: {center: [-1.1, 1, 1], radius: 1}, material: red}
  - {sphere: {center: [1.1, 1, 1], radius: 1}, material: red}
  - {sphere: {center: [3.3, 1, 1], radius: 1}, material: red}
EOF
{
  "$BR" effects "$WORK/diffuse.yaml" 1920 1440 5 2 "$RUNS" | sed "s|$WORK/||"
  "$BR" effects "$SCENE" 1920 1440 10 2 "$RUNS" | tail -n +2 | sed "s|$ROOT/||"
} > "$OUT/effects.csv"
table "$OUT/effects.csv"

# ---- scaling ---------------------------------------------------------------------------
echo "== scaling with image size (course scene, depth 10, 2 threads)" >&2
"$BR" size "$SCENE" 10 2 "$RUNS" > "$OUT/scaling_size.csv"
table "$OUT/scaling_size.csv"
echo "== scaling with the number of spheres (grid, 320x240, 2 threads): BVH against the plain loop" >&2
"$BR" spheres 320 240 2 "$RUNS" > "$OUT/scaling_spheres.csv"
table "$OUT/scaling_spheres.csv"
echo "load average at end: $(cut -d' ' -f1-3 /proc/loadavg)" >> "$OUT/machine.txt"
echo "results in $OUT" >&2
