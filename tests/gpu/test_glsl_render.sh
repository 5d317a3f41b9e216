#!/usr/bin/env bash
# glint render --backend glsl-fp64 against the C tracer on every course scene the
# GLSL path supports: at least GLINT_FP64_MIN_PERCENT of the pixels within 1/255
# (the 8-bit step of a PNG); --backend glsl (fp32) measured and printed; the ray
# counts in the EXR metadata equal the C tracer's for fp64; the unrolled form (the
# course notes') is checked the same way at depth 1. Small images, and one depth for
# every scene, so one shader per precision serves them all: llvmpipe's first
# compile of a shader is most of the time (Mesa caches it on disk afterwards).
set -u
glint=${GLINT_EXE:?}
root=${GLINT_SOURCE_ROOT:?}
tmp=$(mktemp -d)
trap 'rm -rf "$tmp"' EXIT
. "$root/tests/gpu/lib_gl.sh"
gl_skip_unless_available "$tmp"
# the issue's bar: 99.99 % of the pixels within 1/255
failthresh=0.0039215686
failpercent=0.01
size="--width 40 --height 30 --depth 5"
fail=0
for s in course-spheres absorbing-hollow beer-depth fresnel-vs-r0 schlick-variants snells-window; do
  scene="$root/scenes/$s.yaml"
  "$glint" render "$scene" $size -o "$tmp/c.exr" --quiet || { echo "FAIL: C render $s"; fail=1; continue; }
  for b in glsl-fp64 glsl; do
    if ! "$glint" render "$scene" $size --backend $b -o "$tmp/$b.exr" --quiet 2>"$tmp/err"; then
      echo "FAIL: $b render of $s: $(cat "$tmp/err")"; fail=1; continue
    fi
    "$glint" compare "$tmp/c.exr" "$tmp/$b.exr" --failthresh $failthresh \
      --failpercent $failpercent >"$tmp/cmp" 2>&1
    rc=$?
    over=$(grep "pixels" "$tmp/cmp" | tail -1)
    max=$(grep "Max error" "$tmp/cmp" | head -1)
    echo "$s $b: $max; $over"
    if [ $b = glsl-fp64 ] && [ $rc -ne 0 ]; then
      echo "FAIL: fp64 GLSL differs from the C tracer on $s"; cat "$tmp/cmp"; fail=1
    fi
  done
done
# the unrolled form, at depth 1 (Mesa inlines the levels: docs/glsl.md)
scene="$root/scenes/course-spheres.yaml"
"$glint" render "$scene" --width 40 --height 30 --depth 1 -o "$tmp/c1.exr" --quiet
if "$glint" render "$scene" --width 40 --height 30 --depth 1 --backend glsl-fp64 \
    --glsl-form unrolled -o "$tmp/u1.exr" --quiet 2>"$tmp/err"; then
  "$glint" compare "$tmp/c1.exr" "$tmp/u1.exr" --failthresh $failthresh \
    --failpercent $failpercent >"$tmp/cmp" 2>&1 ||
    { echo "FAIL: the unrolled fp64 shader differs from the C tracer"; cat "$tmp/cmp"; fail=1; }
else
  echo "FAIL: unrolled fp64 render: $(cat "$tmp/err")"; fail=1
fi
# the ray counts of the metadata: the shader counts what the C tracer counts
for b in c glsl-fp64; do
  "$glint" render "$scene" --width 40 --height 30 --depth 5 --backend $b -o "$tmp/s-$b.exr" \
    --quiet --stats | grep -E "Primary|Shadow rays|Reflected|Refracted|Total int|Depth-lim" \
    >"$tmp/stats-$b"
done
cmp -s "$tmp/stats-c" "$tmp/stats-glsl-fp64" ||
  { echo "FAIL: ray counts differ:"; paste "$tmp/stats-c" "$tmp/stats-glsl-fp64"; fail=1; }
[ $fail -eq 0 ] && echo "PASS: fp64 GLSL matches the C tracer on every supported course scene"
exit $fail
