#!/bin/bash
# Every SPD scene glint generates (scenes/spd/*.nff) against POV-Ray: glint's
# render and POV-Ray's of the exported .pov, both as EXR (NFF's additive
# shading goes above 1 under three white lights; a PNG would clip it), must
# agree within 1/255 on at least 99.9 % of pixels (the issue's bar). At 64 x
# 64 the six scenes take ~3 s. Skips (77) without POV-Ray.
source "$(dirname "$0")/../cli/lib.sh"
# one 8-bit step: the issue's tolerance
TOL=0.0039216
# the share of pixels allowed beyond it: 0.1 %
PERCENT=0.1
SIZE=64
# Named deviation: POV-Ray's triangle test is not watertight. The rings wall
# is a square cut into two triangles whose shared diagonal passes through the
# image centre; at 64 x 64 nine pixel centres lie on it exactly, and POV-Ray's
# rays pass between the two triangles there and see the background (glint's
# watertight test hits the wall: tests/nff/test_triangle.c). 9 of 4096 pixels
# is 0.22 %; rings-1 is allowed 0.25 %, and only that scene.
declare -A PERCENT_OF=([rings-1]=0.25)
if ! command -v povray >/dev/null 2>&1; then
  echo "SKIP: povray is not installed (scripts/install-deps.sh installs it)"
  exit 77
fi
# Under the sanitizers every glint process spends ~1 s loading OpenImageIO's
# tree: there the size-2 scenes only (4 of the 12), which still cover every
# shape; all of them in other builds.
SCENES=("$ROOT"/scenes/spd/*.nff)
if grep -q '^GLINT_SANITIZE:BOOL=ON' "${GLINT_BUILD_DIR:-/nonexistent}/CMakeCache.txt" 2>/dev/null; then
  SCENES=("$ROOT"/scenes/spd/*-2.nff)
  echo "sanitizer build: the size-2 scenes only"
fi
for nff in "${SCENES[@]}"; do
  base=$(basename "$nff" .nff)
  expect_exit 0 "$GLINT" render "$nff" --width $SIZE --height $SIZE -o "$TMP/$base.exr" --quiet
  expect_exit 0 "$GLINT" export-pov "$nff" --width $SIZE --height $SIZE -o "$TMP/$base.pov"
  (cd "$TMP" && povray +I"$base.pov" +O"$base-pov.exr" +W$SIZE +H$SIZE -D -A +FE \
     File_Gamma=1.0 >/dev/null 2>&1) || fail "povray failed on $base.pov"
  expect_exit 0 "$GLINT" compare "$TMP/$base.exr" "$TMP/$base-pov.exr" \
    --failthresh $TOL --failpercent "${PERCENT_OF[$base]:-$PERCENT}"
  echo "$base: $(grep -E 'over 0.0039|Max error' "$TMP/out" | tr -s ' ' | tr '\n' ' ')"
done
finish
