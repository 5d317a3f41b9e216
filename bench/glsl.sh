#!/usr/bin/env bash
# Mrays/s of the GLSL back end on Mesa's llvmpipe beside the C tracer: the course
# scene at W x H (default 320 x 240), depth 5, RUNS runs each (default 5), the
# three back ends alternately so a change of load hits them alike; the median of
# the trace seconds and Mrays/s each. Each shader is compiled once before the runs
# (Mesa caches the compiled shader on disk, so the runs measure the trace, not the
# compile). The GLSL ray counts are the shader's own: every invocation counts its
# primary, shadow, reflected and refracted rays and adds them to a counter buffer
# once (src/gpu/glsl_main.glsl); they equal the C tracer's (tests/gpu: glsl_render).
# Usage: bench/glsl.sh [BUILD_DIR] [RUNS] [W] [H]
set -euo pipefail
build=${1:-build/release}
runs=${2:-5}
w=${3:-320}
h=${4:-240}
scene=scenes/course-spheres.yaml
tmp=$(mktemp -d)
trap 'rm -rf "$tmp"' EXIT
glint="$build/glint"
for b in glsl glsl-fp64; do
  "$glint" render $scene --width 8 --height 8 --depth 5 --backend $b -o "$tmp/warm.exr" --quiet
done
for r in $(seq "$runs"); do
  for b in c glsl glsl-fp64; do
    "$glint" render $scene --width "$w" --height "$h" --depth 5 --backend $b \
      -o "$tmp/o.exr" --quiet --stats | awk -v b=$b '/Trace time/ {print b, $3, $5}' \
      | tr -d '(' >>"$tmp/runs"
  done
done
echo "backend,median_trace_s,median_mrays_per_s (course scene ${w}x${h}, depth 5, $runs runs)"
for b in c glsl glsl-fp64; do
  grep "^$b " "$tmp/runs" | awk '{print $2, $3}' | sort -n | awk -v b=$b \
    '{s[NR]=$1; m[NR]=$2} END {i=int((NR+1)/2); print b "," s[i] "," m[i]}'
done
echo "machine: $(nproc) cores, $(grep -m1 'model name' /proc/cpuinfo | cut -d: -f2 | sed 's/^ //'), load $(cut -d' ' -f1-3 /proc/loadavg)"
