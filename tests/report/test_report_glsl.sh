#!/usr/bin/env bash
# glint report --glsl: the GLSL back end beside the C tracer, per scene
# (src/report/glsl.h), and where the pixels that differ from POV-Ray are
# (src/report/report_attr.c). Four scenes at 48 x 36:
#   course-spheres  supported: fp64 gives the C tracer's pixels (0 over 1/255), fp32
#                   differs on some, each with the effects they involve ranked, far
#                   and grazing hits over-represented among them, and its times;
#                   heat maps and the fp32 render written;
#   glass-cube      a box: not rendered, the note names the shape at file:line:col;
#   brewster        a Stokes render: not rendered, the note says why (the shader
#                   traces unpolarized light; rendering it would show the averaged
#                   image as if it were the analyzer's);
#   absorbing-hollow differs from POV-Ray (its named Beer deviation): the differing
#                   pixels are attributed, absorption first.
# Exit 77 (skip) without POV-Ray or without OpenGL 4.5.
set -u
G="${GLINT_EXE:?GLINT_EXE not set}"
ROOT="${GLINT_SOURCE_ROOT:?GLINT_SOURCE_ROOT not set}"
T="$(mktemp -d)"
trap 'rm -rf "$T"' EXIT
command -v "${GLINT_POVRAY:-povray}" >/dev/null || { echo "SKIP: povray (3.7) is not installed"; exit 77; }
command -v python3 >/dev/null || { echo "python3 is needed to read summary.json"; exit 1; }
mkdir -p "$T/scenes"
for s in course-spheres glass-cube brewster absorbing-hollow; do
  cp "$ROOT/scenes/$s.yaml" "$T/scenes/"
done
"$G" report --scenes "$T/scenes" --out "$T/rep" --no-validation --threads 2 --width 48 --height 36 \
  --glsl >"$T/out" 2>"$T/err"
rc=$?
if grep -q "OpenGL 4.5 is not available" "$T/rep/summary.json" 2>/dev/null; then
  echo "SKIP: $(grep -o 'OpenGL 4.5 is not available[^"]*' "$T/rep/summary.json" | head -1)"
  exit 77
fi
fail=0
[[ $rc -eq 0 || $rc -eq 1 ]] || { echo "FAIL: exit $rc"; cat "$T/out" "$T/err"; fail=1; }
for f in glsl.png glsl-heat.png glsl-fp64-heat.png; do
  [[ -s "$T/rep/scenes/course-spheres/$f" ]] || { echo "FAIL: scenes/course-spheres/$f missing"; fail=1; }
done
[[ -e "$T/rep/scenes/glass-cube/glsl-heat.png" ]] && { echo "FAIL: a refused scene has a heat map"; fail=1; }
grep -q '<table id="glsl-' "$T/rep/index.html" || { echo "FAIL: no GLSL table in index.html"; fail=1; }
grep -q 'that differ from POV-Ray by more than 1/255' "$T/rep/index.html" ||
  { echo "FAIL: no POV-Ray attribution in index.html"; fail=1; }
python3 - "$T/rep/summary.json" <<'PY' || fail=1
import json, sys
s = json.load(open(sys.argv[1]))
by = {x["scene"]: x for x in s["scenes"]}
bad = []
def need(cond, what):
    if not cond: bad.append(what)
c = (by.get("course-spheres") or {}).get("glsl") or {}
need(c.get("done") is True, "course-spheres: rendered on GL: %r" % c.get("note"))
f32, f64 = c.get("glsl") or {}, c.get("glsl-fp64") or {}
need(f64.get("pixels") == 48 * 36, "fp64: every pixel compared")
need(f64.get("differing") == 0 and f64.get("max_error") == 0, "fp64: the C tracer's pixels: %r" % f64)
need((f32.get("differing") or 0) > 0, "fp32: some pixel differs (far checker edges): %r" % f32.get("differing"))
w = f32.get("where") or []
need(len(w) > 0 and w[0]["of_differing"] > w[0]["of_others"],
     "fp32: the first effect is more common among the differing pixels: %r" % w[:1])
need(all(0 <= e["of_differing"] <= 1 and 0 <= e["of_others"] <= 1 for e in w), "shares in [0, 1]")
# fp32's differences sit on far and grazing hits (docs/glsl.md): both loci are more
# common among the differing pixels than among the others
loci = f32.get("loci") or {}
for where in ("far", "grazing"):
    l = loci.get(where) or {}
    need(l.get("of_differing", 0) > l.get("of_others", 1), "fp32: %s hits over-represented: %r" % (where, l))
need(set(loci) == {"far", "grazing", "near_critical"}, "fp32: the three loci: %r" % sorted(loci))
for k in ("glsl", "glsl-fp64"):
    r = c.get(k) or {}
    need((r.get("seconds") or 0) > 0 and r.get("compile_seconds") is not None, k + ": timed")
need((c.get("c_seconds") or 0) > 0, "the C tracer's time beside them")
g = (by.get("glass-cube") or {}).get("glsl") or {}
need(g.get("done") is False and "glass-cube.yaml:" in g.get("note", "") and "'box'" in g.get("note", ""),
     "glass-cube: refused, naming the box at its line: %r" % g.get("note"))
b = (by.get("brewster") or {}).get("glsl") or {}
need(b.get("done") is False and "unpolarized" in b.get("note", ""),
     "brewster: refused as a Stokes render: %r" % b.get("note"))
a = (by.get("absorbing-hollow") or {}).get("povray_where") or {}
aw = a.get("where") or []
need(a.get("differing", 0) > 0 and aw and aw[0]["effect"] == "absorption",
     "absorbing-hollow: the pixels that differ from POV-Ray put down to absorption first: %r" % aw[:2])
need((by.get("course-spheres") or {}).get("povray_where", 0) is None,
     "course-spheres: no pixel differs from POV-Ray, so no attribution")
if bad:
    print("FAIL: " + "; ".join(bad))
    sys.exit(1)
PY
[[ $fail -eq 0 ]] && echo "PASS: GLSL rows and POV-Ray attribution in the report"
exit $fail
