#!/usr/bin/env bash
# glint report takes the SPD scenes (SCENES/spd/NAME.nff, src/report/spd.h):
# three of them beside one YAML scene (brewster, whose DoLP and AoLP images
# are checked to be there), each compared with POV-Ray at the SPD
# size (128 x 128), and each verdict checked against the limits it must be
# judged by:
#   tetra-1  no deviation: the default bar (99.9 % within 1/255), and it passes;
#   gears-1  the named deviation transparent_polygons: its own limits from
#            src/report/spd.c, which it passes, although it is far from the
#            default bar (so the deviation is real and the limits decide);
#   gears-9  gears-1's file under a name the table does not know: no deviation
#            is named, the default bar applies and the scene must fail (a
#            family-wide or global loosening would pass it).
# Exit 77 (skip) without POV-Ray.
set -u
G="${GLINT_EXE:?GLINT_EXE not set}"
ROOT="${GLINT_SOURCE_ROOT:?GLINT_SOURCE_ROOT not set}"
T="$(mktemp -d)"
trap 'rm -rf "$T"' EXIT
command -v "${GLINT_POVRAY:-povray}" >/dev/null || { echo "SKIP: povray (3.7) is not installed"; exit 77; }
command -v python3 >/dev/null || { echo "python3 is needed to read summary.json"; exit 1; }
fail=0
mkdir -p "$T/scenes/spd"
cp "$ROOT/scenes/spd/tetra-1.nff" "$ROOT/scenes/spd/gears-1.nff" "$T/scenes/spd/"
cp "$ROOT/scenes/spd/gears-1.nff" "$T/scenes/spd/gears-9.nff"
# a YAML scene beside them: brewster (a Stokes scene) at 41 x 31, which also
# gets its DoLP and AoLP images (src/report/polar.h)
sed 's/^image: .*/image:  {width: 41, height: 31}/' "$ROOT/scenes/brewster.yaml" >"$T/scenes/brewster.yaml"
# exit 1: gears-9 fails the default bar, as it must
"$G" report --scenes "$T/scenes" --out "$T/rep" --no-validation --threads 2 >"$T/out" 2>"$T/err"
rc=$?
[[ $rc -eq 1 ]] || { echo "FAIL: exit $rc, expected 1 (gears-9 fails)"; cat "$T/out" "$T/err"; fail=1; }
for s in tetra-1 gears-1 gears-9; do
  for f in glint.png povray.png heatmap.png heatmap-auto.png scene.pov scene.nff; do
    [[ -s "$T/rep/scenes/$s/$f" ]] || { echo "FAIL: scenes/$s/$f missing"; fail=1; }
  done
done
python3 - "$T/rep/summary.json" <<'PY' || fail=1
import json, sys
s = json.load(open(sys.argv[1]))
bad = []
def need(cond, what):
    if not cond: bad.append(what)
by = {x["scene"]: x for x in s["scenes"]}
need([x["scene"] for x in s["scenes"]] == ["brewster", "gears-1", "gears-9", "tetra-1"],
     "the YAML scene, then the SPD scenes sorted: %r" % list(by))
b = by.get("brewster", {})
need(b.get("set") == "yaml" and b.get("pass") is True, "brewster: a YAML scene, passing")
pol = b.get("polarization") or {}
need(pol.get("dolp_png") == "scenes/brewster/dolp.png", "brewster: its DoLP image listed")
need(abs(pol.get("dolp_max", 0) - 1) < 1e-6, "brewster: fully polarized somewhere (%r)" % pol.get("dolp_max"))
cf = pol.get("closed_form") or [{}]
need(cf[0].get("ok") is True and abs(cf[0].get("measured", 0) - 1) < 1e-6,
     "brewster: its closed-form row read from the render: %r" % cf[0])
need(all("polarization" not in by[n] for n in ("gears-1", "tetra-1")), "no DoLP image without Stokes")
for n in ("gears-1", "gears-9", "tetra-1"):
    x = by.get(n)
    if x is None:
        bad.append("%s missing from summary.json" % n)
        continue
    t = x["thresholds"]
    need(x["set"] == "spd" and x["status"] == "ok", "%s: an SPD scene, compared" % n)
    need((x["width"], x["height"]) == (128, 128), "%s: rendered at 128 x 128" % n)
    # the verdict follows from the numbers and the limits shown
    right = x["within_percent"] >= t["min_within_percent"] - 1e-9 and \
        x["over_percent"] <= t["max_over_percent"] + 1e-9
    need(x["pass"] is right, "%s: pass %r but the numbers say %r" % (n, x["pass"], right))
t1, g1, g9 = by.get("tetra-1"), by.get("gears-1"), by.get("gears-9")
if t1 and g1 and g9:
    need(t1["pass"] is True and t1["named_deviation"] is None, "tetra-1 passes, no deviation")
    need(t1["thresholds"]["min_within_percent"] == 99.9, "tetra-1: the default bar")
    need(t1["max_error"] < 1.0 / 255, "tetra-1: max error %r" % t1["max_error"])
    need(g1["named_deviation"] == "transparent_polygons", "gears-1 names its deviation")
    need(g1["deviations"][0]["id"] == "transparent_polygons", "gears-1: listed first")
    need("src/report/spd.c" in g1["thresholds"]["source"], "gears-1: limits from spd.c")
    need(g1["thresholds"]["min_within_percent"] < 99.9, "gears-1: its own limit")
    need(g1["pass"] is True, "gears-1 passes its own limits")
    need(g1["within_percent"] < 99.0, "gears-1: the deviation is visible (%r)" % g1["within_percent"])
    need(g9["named_deviation"] is None and g9["thresholds"]["min_within_percent"] == 99.9,
         "gears-9: no deviation named, the default bar")
    need(g9["pass"] is False, "gears-9 fails the default bar")
    need(g9["within_percent"] == g1["within_percent"], "gears-9 is gears-1's image")
if bad:
    print("FAIL: summary.json:\n  " + "\n  ".join(bad))
    sys.exit(1)
PY
H="$T/rep/index.html"
grep -q 'id="scene-gears-1"' "$H" || { echo "FAIL: index.html has no gears-1 section"; fail=1; }
grep -q 'named: <code>transparent_polygons</code>' "$H" || { echo "FAIL: the overview does not name gears-1's deviation"; fail=1; }
grep -q 'src/report/spd.c: transparent_polygons (gears-1)' "$H" || { echo "FAIL: gears-1's limits are not shown with their source"; fail=1; }
for f in dolp.png aolp.png dolp-bar.png aolp-bar.png polar.exr; do
  [[ -s "$T/rep/scenes/brewster/$f" ]] || { echo "FAIL: scenes/brewster/$f missing"; fail=1; }
  grep -q "src=\"scenes/brewster/$f\"" "$H" || [[ $f == polar.exr ]] || { echo "FAIL: index.html does not show $f"; fail=1; }
done
[[ $fail -eq 0 ]] && echo "report_spd: ok"
exit $fail
