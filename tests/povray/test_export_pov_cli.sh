#!/usr/bin/env bash
# glint export-pov: CLI contract (stdout, -o atomic file, overrides, warnings on
# stderr, --help, exit codes 2 usage / 3 invalid scene / 4 I/O).
set -u
G="${GLINT_EXE:?GLINT_EXE not set}"
ROOT="${GLINT_SOURCE_ROOT:?GLINT_SOURCE_ROOT not set}"
T="$(mktemp -d)"
trap 'rm -rf "$T"' EXIT
fail=0
check() { # expected-status description command...
  local want="$1" what="$2"; shift 2
  "$@" >"$T/out" 2>"$T/err"; local got=$?
  if [[ $got -ne $want ]]; then echo "FAIL: $what: exit $got, expected $want"; cat "$T/err"; fail=1; fi
}
cat >"$T/s.yaml" <<'YAML'
image: {width: 40, height: 30}
render: {max_depth: 3, threshold: 0}
camera: {position: [0, 1, -5], look_at: [0, 1, 0], up: [0, 1, 0], fov_deg: 60}
background: [0.1, 0.2, 0.3]
lights: [{position: [-5, 10, -10], color: [1, 1, 1]}]
materials:
  water: {refract: 1, ior: 1.333, fresnel: schlick}
objects:
  - {sphere: {center: [0, 1, 0], radius: 1}, material: water}
YAML

check 0 "--help" "$G" export-pov --help
grep -q "usage: glint export-pov" "$T/out" || { echo "FAIL: --help text"; fail=1; }

check 0 "stdout export" "$G" export-pov "$T/s.yaml"
grep -q "#version 3.7;" "$T/out" || { echo "FAIL: no SDL on stdout"; fail=1; }
grep -q "max_trace_level 4" "$T/out" || { echo "FAIL: depth 3 -> max_trace_level 4"; fail=1; }
grep -q "warning: fresnel_schlick:" "$T/err" || { echo "FAIL: Schlick deviation not warned"; fail=1; }
grep -q "#version" "$T/err" && { echo "FAIL: SDL leaked to stderr"; fail=1; }

check 0 "-o with overrides" "$G" export-pov "$T/s.yaml" -o "$T/o.pov" --width 80 --height 60 --depth 7
[[ -s "$T/out" ]] && { echo "FAIL: -o still wrote to stdout"; fail=1; }
grep -q "right <1.3333333333333333, 0, 0>" "$T/o.pov" || { echo "FAIL: aspect of 80x60"; fail=1; }
grep -q "+W80 +H60" "$T/o.pov" || { echo "FAIL: resolution in the header"; fail=1; }
grep -q "max_trace_level 8" "$T/o.pov" || { echo "FAIL: --depth 7"; fail=1; }
ls -a "$T" | grep -q '\.tmp-' && { echo "FAIL: temporary file left behind"; fail=1; }

check 2 "no scene" "$G" export-pov
check 2 "unknown option" "$G" export-pov "$T/s.yaml" --bogus
check 2 "width without height" "$G" export-pov "$T/s.yaml" --width 10
check 2 "bad depth" "$G" export-pov "$T/s.yaml" --depth x
check 2 "two scenes" "$G" export-pov "$T/s.yaml" "$T/s.yaml"
printf 'image: {width: 0, height: 3}\n' >"$T/bad.yaml"
check 3 "invalid scene" "$G" export-pov "$T/bad.yaml"
grep -q "bad.yaml:" "$T/err" || { echo "FAIL: invalid scene message lacks file:line:col"; fail=1; }
check 4 "missing scene" "$G" export-pov "$T/nope.yaml"
check 4 "output directory missing" "$G" export-pov "$T/s.yaml" -o "$T/no/such/dir/o.pov"
echo keep >"$T/keep.pov"
check 4 "output is a directory" "$G" export-pov "$T/s.yaml" -o "$T"
grep -q keep "$T/keep.pov" || { echo "FAIL: unrelated file touched"; fail=1; }
# the course scene exports without an approximate deviation
check 0 "course scene" "$G" export-pov "$ROOT/scenes/course-spheres.yaml"
grep -q "warning:" "$T/err" && { echo "FAIL: course scene has deviations:"; cat "$T/err"; fail=1; }
exit $fail
