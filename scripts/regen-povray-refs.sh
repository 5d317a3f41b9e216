#!/usr/bin/env bash
# Regenerates povray_refs/: for every scenes/*.yaml the exported .pov, POV-Ray's
# 16-bit linear render at the scene's own size, and manifest.json.
# usage: scripts/regen-povray-refs.sh [BUILD_DIR]   (default: build/release)
# Review `git diff --stat povray_refs/` (and the images) before committing.
set -euo pipefail
root="$(cd "$(dirname "${BASH_SOURCE[0]}")/.." && pwd)"
build="${1:-${GLINT_BUILD_DIR:-$root/build/release}}"
refgen="$build/glint-povray-refgen"
if [[ ! -x "$refgen" ]]; then
  echo "regen-povray-refs: $refgen not found; build the target glint-povray-refgen first:" >&2
  echo "  cmake --build $build --target glint-povray-refgen" >&2
  exit 4
fi
command -v "${GLINT_POVRAY:-povray}" >/dev/null || { echo "regen-povray-refs: povray (3.7) is not installed." >&2; exit 4; }
mkdir -p "$root/povray_refs"
cd "$root"
shopt -s nullglob
scenes=(scenes/*.yaml)
if (( ${#scenes[@]} == 0 )); then echo "regen-povray-refs: no scenes in scenes/." >&2; exit 3; fi
# drop references of scenes that no longer exist
for f in povray_refs/*.pov; do
  n="$(basename "$f" .pov)"
  [[ -f "scenes/$n.yaml" ]] || rm -f "povray_refs/$n.pov" "povray_refs/$n.png"
done
"$refgen" povray_refs "${scenes[@]}"
