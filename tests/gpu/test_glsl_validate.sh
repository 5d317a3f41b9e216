#!/usr/bin/env bash
# glint glsl: the generated shader compiles with glslangValidator (the Khronos
# reference front end, Debian glslang-tools) for the course scenes the GLSL path
# supports, at several depths, in both precisions and both forms; scenes with
# shapes it lacks are refused with exit 3 naming the shape at file:line:col; a
# depth beyond the unrolled form's limit is refused too. Exit 77 (skip) without
# glslangValidator.
set -u
glint=${GLINT_EXE:?}
root=${GLINT_SOURCE_ROOT:?}
if ! command -v glslangValidator >/dev/null 2>&1; then
  echo "SKIP: glslangValidator is not installed (Debian: glslang-tools)"
  exit 77
fi
tmp=$(mktemp -d)
trap 'rm -rf "$tmp"' EXIT
fail=0
check() { # scene depth precision form
  local out="$tmp/$(basename "$1" .yaml)-$2-$3-$4.comp"
  if ! "$glint" glsl "$1" --depth "$2" --precision "$3" --form "$4" -o "$out"; then
    echo "FAIL: glint glsl $1 --depth $2 --precision $3 --form $4"; fail=1; return
  fi
  if ! glslangValidator --target-env opengl "$out" >"$tmp/log" 2>&1; then
    echo "FAIL: $out does not compile:"; head -20 "$tmp/log"; fail=1
  fi
}
supported="course-spheres absorbing-hollow beer-depth fresnel-vs-r0 schlick-variants snells-window"
for s in $supported; do check "$root/scenes/$s.yaml" 3 fp32 unrolled; done
check "$root/scenes/course-spheres.yaml" 0 fp32 unrolled
check "$root/scenes/course-spheres.yaml" 5 fp64 unrolled
check "$root/scenes/course-spheres.yaml" 5 fp32 iterative
check "$root/scenes/course-spheres.yaml" 32 fp64 iterative
# the unrolled form names the levels as the course notes do, the last shading only
out="$tmp/course-spheres-3-fp32-unrolled.comp"
for f in trace0 trace1 trace2 trace3; do
  grep -q "^rvec3 $f(rvec3 o, rvec3 d, Media media, real weight)" "$out" ||
    { echo "FAIL: no function $f in the depth-3 unrolled shader"; fail=1; }
done
grep -q 'trace4' "$out" && { echo "FAIL: the depth-3 shader calls a level 4"; fail=1; }
# a shape the GLSL path lacks: exit 3, file:line:col and the shape's name
"$glint" glsl "$root/scenes/glass-cube.yaml" -o "$tmp/cube.comp" 2>"$tmp/err"
rc=$?
if [ $rc -ne 3 ] || ! grep -q "glass-cube.yaml:[0-9]*:[0-9]*: .*'box'" "$tmp/err"; then
  echo "FAIL: glass-cube.yaml gave exit $rc and: $(cat "$tmp/err")"; fail=1
fi
[ -e "$tmp/cube.comp" ] && { echo "FAIL: a refused scene left a shader"; fail=1; }
# what the shader does not model is refused too, never rendered as something else:
# a Stokes render (with its analyzer), a spectral one, NFF's additive combination
refused() { # scene, the words the message must hold
  "$glint" glsl "$1" -o "$tmp/refused.comp" 2>"$tmp/err"
  rc=$?
  if [ $rc -ne 3 ] || ! grep -q "$2" "$tmp/err" || [ -e "$tmp/refused.comp" ]; then
    echo "FAIL: $(basename "$1") gave exit $rc and: $(cat "$tmp/err")"; fail=1
  fi
}
refused "$root/scenes/brewster.yaml" "unpolarized light only"
refused "$root/scenes/rainbow.yaml" "RGB only"
sed "s/^  glass:  {refract: 1,/  glass:  {combine: additive, refract: 1,/" \
  "$root/scenes/course-spheres.yaml" > "$tmp/additive.yaml"
grep -q "combine: additive" "$tmp/additive.yaml" ||
  { echo "FAIL: the additive scene was not made"; fail=1; }
refused "$tmp/additive.yaml" "combine: additive"
"$glint" glsl "$root/scenes/course-spheres.yaml" --depth 11 -o "$tmp/deep.comp" 2>"$tmp/err"
rc=$?
[ $rc -eq 3 ] || { echo "FAIL: unrolled depth 11 gave exit $rc"; fail=1; }
[ $fail -eq 0 ] && echo "PASS: every generated shader compiles"
exit $fail
