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
if ! command -v povray >/dev/null 2>&1; then
  echo "SKIP: povray is not installed (scripts/install-deps.sh installs it)"
  exit 77
fi
for nff in "$ROOT"/scenes/spd/*.nff; do
  base=$(basename "$nff" .nff)
  expect_exit 0 "$GLINT" render "$nff" --width $SIZE --height $SIZE -o "$TMP/$base.exr" --quiet
  expect_exit 0 "$GLINT" export-pov "$nff" --width $SIZE --height $SIZE -o "$TMP/$base.pov"
  (cd "$TMP" && povray +I"$base.pov" +O"$base-pov.exr" +W$SIZE +H$SIZE -D -A +FE \
     File_Gamma=1.0 >/dev/null 2>&1) || fail "povray failed on $base.pov"
  expect_exit 0 "$GLINT" compare "$TMP/$base.exr" "$TMP/$base-pov.exr" \
    --failthresh $TOL --failpercent $PERCENT
  echo "$base: $(grep -E 'over 0.0039|Max error' "$TMP/out" | tr -s ' ' | tr '\n' ' ')"
done
finish
