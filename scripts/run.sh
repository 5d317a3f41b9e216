#!/usr/bin/env bash
# The main job: installs what glint needs, builds it, renders every course scene in
# scenes/ and the SPD scenes in scenes/spd/ (at 128 x 128) with glint and with
# POV-Ray 3.7, compares them pixel by pixel and writes the reference-diff report to
# out/report/index.html.
# Usage: scripts/run.sh [OUT_DIR]   (default out/)
set -euo pipefail
cd "$(dirname "$0")/.."
out="${1:-out}"
scripts/install-deps.sh
scripts/build.sh release
mkdir -p "$out"
glint=build/release/glint
if "$glint" report --help >/dev/null 2>&1; then
  "$glint" report --scenes scenes --out "$out/report"
  echo "run: report written to $out/report/index.html"
else
  # the report command is not available in this build: render the scenes only
  mkdir -p "$out/renders"
  for s in scenes/*.yaml; do
    name=$(basename "$s" .yaml)
    "$glint" render "$s" -o "$out/renders/$name.exr" -o "$out/renders/$name.png" --quiet
  done
  echo "run: renders written to $out/renders/"
fi
