#!/usr/bin/env bash
# glint report: the CLI contract and summary.json / summary.csv on a small scene
# directory (two tiny scenes), the verdict and exit code against a thresholds
# file, --use-refs with a committed reference, and the error paths (2, 3, 4).
set -u
G="${GLINT_EXE:?GLINT_EXE not set}"
ROOT="${GLINT_SOURCE_ROOT:?GLINT_SOURCE_ROOT not set}"
BUILD="${GLINT_BUILD_DIR:?GLINT_BUILD_DIR not set}"
T="$(mktemp -d)"
trap 'rm -rf "$T"' EXIT
fail=0
run() { # expected-status description command...
  local want="$1" what="$2"; shift 2
  "$@" >"$T/out" 2>"$T/err"; local got=$?
  if [[ $got -ne $want ]]; then echo "FAIL: $what: exit $got, expected $want"; cat "$T/out" "$T/err"; fail=1; fi
}
command -v python3 >/dev/null || { echo "python3 is needed to read summary.json"; exit 1; }
command -v "${GLINT_POVRAY:-povray}" >/dev/null || { echo "povray (3.7) is needed by glint report"; exit 1; }

# two tiny scenes: glass + mirror over a checker floor, and a Beer-absorbing sphere
mkdir -p "$T/scenes" "$T/vdir"
cat >"$T/scenes/a-glass.yaml" <<'YAML'
image: {width: 48, height: 36}
render: {max_depth: 4, threshold: 0}
camera: {position: [0, 1.5, -5], look_at: [0, 0.8, 0], up: [0, 1, 0], fov_deg: 60}
background: [0.25, 0.35, 0.55]
lights: [{position: [-5, 10, -10], color: [1, 1, 1]}]
materials:
  floor: {checker: {a: [0.9, 0.9, 0.9], b: [0.15, 0.15, 0.15], size: 1}, ka: [0.1, 0.1, 0.1], kd: [0.7, 0.7, 0.7]}
  glass: {refract: 1, ior: 1.5}
  mirror: {reflect: 1}
objects:
  - {plane: {normal: [0, 1, 0], offset: 0}, material: floor}
  - {sphere: {center: [-1.1, 1, 0.5], radius: 1}, material: glass}
  - {sphere: {center: [1.1, 1, 0.5], radius: 1}, material: mirror}
YAML
cat >"$T/scenes/b-beer.yaml" <<'YAML'
image: {width: 40, height: 30}
render: {max_depth: 3, threshold: 0}
camera: {position: [0, 1, -5], look_at: [0, 1, 0], up: [0, 1, 0], fov_deg: 50}
background: [0.9, 0.9, 0.9]
lights: [{position: [-5, 10, -10], color: [1, 1, 1]}]
materials:
  liquid: {refract: 1, ior: 1.0, absorption: [0.9, 0.3, 0.05]}
objects:
  - {sphere: {center: [0, 1, 0], radius: 1.2}, material: liquid}
YAML
ln -s "$BUILD/validation_critical" "$T/vdir/validation_critical"
# an experiment suite: its sweep becomes a figure of the experiments section
ln -s "$BUILD/validation_prism" "$T/vdir/validation_prism"

# --- usage and error exit codes ---
run 0 "--help" "$G" report --help
grep -q "usage: glint report" "$T/out" || { echo "FAIL: --help text"; fail=1; }
run 2 "missing --out" "$G" report --scenes "$T/scenes"
run 2 "--width without --height" "$G" report --scenes "$T/scenes" --out "$T/x" --width 10
run 2 "unknown option" "$G" report --scenes "$T/scenes" --out "$T/x" --frobnicate
run 4 "missing scene directory" "$G" report --scenes "$T/nope" --out "$T/x" --no-validation
mkdir -p "$T/empty"
run 3 "no scenes in the directory" "$G" report --scenes "$T/empty" --out "$T/x" --no-validation

# --- the main run: two scenes pass with the built-in default thresholds ---
run 0 "report on two tiny scenes" "$G" report --scenes "$T/scenes" --out "$T/rep" \
  --validation-dir "$T/vdir" --thresholds "$T/none.txt" --threads 2
[[ -s "$T/err" ]] && { echo "FAIL: progress or messages on stderr although it is not a terminal"; cat "$T/err"; fail=1; }
for f in index.html summary.json summary.csv curves/fresnel-air-glass.svg curves/fresnel-glass-air.csv \
         curves/snell-air-water.svg curves/snell-water-air.csv curves/beer.svg curves/beer.csv \
         validation/critical.txt experiments/prism.svg experiments/prism.csv; do
  [[ -s "$T/rep/$f" ]] || { echo "FAIL: $f missing"; fail=1; }
done
for s in a-glass b-beer; do
  for f in glint.exr glint.png glint-linear16.png povray.png povray-linear16.png heatmap.png \
           heatmap-auto.png scene.pov scene.yaml; do
    [[ -s "$T/rep/scenes/$s/$f" ]] || { echo "FAIL: scenes/$s/$f missing"; fail=1; }
  done
done
ls -a "$T/rep" "$T/rep/scenes/a-glass" | grep -q '\.tmp-' && { echo "FAIL: temporary files left"; fail=1; }

python3 - "$T/rep/summary.json" "$T/rep/summary.csv" <<'PY' || fail=1
import csv, json, math, sys
s = json.load(open(sys.argv[1]))
bad = []
def need(cond, what):
    if not cond: bad.append(what)
names = [x["scene"] for x in s["scenes"]]
need(names == ["a-glass", "b-beer"], "scenes sorted by name: %r" % names)
for x in s["scenes"]:
    n = x["scene"]
    for k in ("pass", "mean_error", "rms_error", "psnr_db", "max_error", "fail_percent",
              "glint_seconds", "povray_seconds", "deviations"):
        need(k in x, "%s: field %s" % (n, k))
    need(x["status"] == "ok", "%s: status %s" % (n, x.get("status")))
    need(isinstance(x["pass"], bool), "%s: pass is a boolean" % n)
    for k in ("mean_error", "rms_error", "max_error", "fail_percent", "glint_seconds", "povray_seconds"):
        need(isinstance(x[k], (int, float)) and x[k] >= 0, "%s: %s = %r" % (n, k, x[k]))
    need(x["rms_error"] >= x["mean_error"], "%s: rms >= mean" % n)
    need(x["max_error"] >= x["rms_error"], "%s: max >= rms" % n)
    # the exporter maps these scenes exactly: POV-Ray agrees to the PNG precision
    need(x["max_error"] < 1.0 / 255, "%s: max_error %r should be below 1/255" % (n, x["max_error"]))
    need(x["psnr_db"] is None or x["psnr_db"] > 60, "%s: psnr %r" % (n, x["psnr_db"]))
    need(x["pass"] is True, "%s: should pass" % n)
    need(x["fail_percent"] == 0, "%s: fail_percent %r" % (n, x["fail_percent"]))
    need(x["glint_rays"]["primary"] == x["width"] * x["height"], "%s: one primary ray a pixel" % n)
    need(x["povray_rays"]["rays"] > 0, "%s: POV-Ray ray count from its statistics" % n)
    need(x["povray_source"] == "rendered", "%s: rendered now" % n)
    need(all("id" in d and "footprint_pixels" in d for d in x["deviations"]), "%s: deviations" % n)
    need(x["thresholds"]["source"] == "built-in default", "%s: default thresholds" % n)
a = s["scenes"][0]
need((a["width"], a["height"]) == (48, 36), "a-glass at its own size")
need("refraction" in a["effects"] and "reflection" in a["effects"] and "texture" in a["effects"],
     "a-glass effects %r" % a["effects"])
need("absorption" in s["scenes"][1]["effects"], "b-beer effects")
need(s["all_passed"] is True, "all_passed")
v = s["validation"]["suites"]
need([x["suite"] for x in v] == ["critical", "prism"], "two validation suites: %r" % [x["suite"] for x in v])
need(v and v[0]["checks"] > 0 and len(v[0]["results"]) == v[0]["checks"], "suite table parsed")
need(v and v[0]["passed"] is (v[0]["failed"] == 0 and v[0]["exit_code"] == 0), "suite verdict")
need(len(s["curves"]) == 5, "five curves")
need([e["id"] for e in s["experiments"]] == ["prism"], "one experiment figure, the prism's")
rows = list(csv.DictReader(open(sys.argv[2])))
need([r["scene"] for r in rows] == names, "summary.csv rows")
need(all(float(r["max_error"]) == x["max_error"] for r, x in zip(rows, s["scenes"])),
     "CSV numbers round-trip (%.17g)")
if bad:
    print("FAIL: summary.json:\n  " + "\n  ".join(bad))
    sys.exit(1)
PY
grep -q 'id="selfcheck"' "$T/rep/index.html" || { echo "FAIL: no self-check element"; fail=1; }
grep -Eq '(src|href)="(/|https?:|file:)' "$T/rep/index.html" && { echo "FAIL: absolute or external link in index.html"; fail=1; }

# --- a failing verdict: stricter thresholds than a deviating scene meets ---
mkdir -p "$T/dev"
cp "$ROOT/scenes/schlick-variants.yaml" "$T/dev/"
printf '# stricter than the exporter can do for Schlick\ndefault 100 0 # exact\n' >"$T/strict.txt"
run 1 "a scene fails its thresholds" "$G" report --scenes "$T/dev" --out "$T/rep2" --width 64 \
  --height 48 --no-validation --thresholds "$T/strict.txt"
python3 - "$T/rep2/summary.json" <<'PY' || fail=1
import json, sys
x = json.load(open(sys.argv[1]))["scenes"][0]
ok = (x["pass"] is False and x["fail_percent"] > 0 and x["thresholds"]["min_within_percent"] == 100
      and x["thresholds"]["reason"] == "exact" and any(d["id"].startswith("fresnel_schlick") and
      d["severity"] == "approx" and d["footprint_pixels"] > 0 and d["max_error"] > 0
      for d in x["deviations"]))
if not ok:
    print("FAIL: the strict run should fail with measured Schlick deviations: %r" % x)
    sys.exit(1)
PY
[[ -s "$T/rep2/index.html" ]] || { echo "FAIL: a failing run still writes the report"; fail=1; }

# --- --use-refs: the committed depth-0 reference is current at the scene's own size ---
mkdir -p "$T/refscene"
cp "$ROOT/scenes/depth-0.yaml" "$T/refscene/"
run 0 "--use-refs" "$G" report --scenes "$T/refscene" --out "$T/rep3" --use-refs \
  --refs "$ROOT/povray_refs" --no-validation
run 0 "--use-refs at another size re-renders" "$G" report --scenes "$T/refscene" --out "$T/rep4" \
  --use-refs --refs "$ROOT/povray_refs" --no-validation --width 40 --height 30
python3 - "$T/rep3/summary.json" "$T/rep4/summary.json" <<'PY' || fail=1
import json, sys
a = json.load(open(sys.argv[1]))["scenes"][0]
b = json.load(open(sys.argv[2]))["scenes"][0]
bad = []
if a["povray_source"] != "committed": bad.append("own size: %s (%s)" % (a["povray_source"], a["povray_note"]))
if not (a["povray_rays"]["rays"] > 0 and a["povray_seconds"] is not None): bad.append("manifest stats")
if b["povray_source"] != "rendered" or "differs" not in b["povray_note"]: bad.append("other size: %s" % b["povray_note"])
if bad:
    print("FAIL: --use-refs: " + "; ".join(bad)); sys.exit(1)
PY

# --- an invalid scene is reported (exit 3) while the others are still compared ---
cp "$T/scenes/b-beer.yaml" "$T/dev/"
printf 'image: {width: -3, height: 2}\n' >"$T/dev/c-bad.yaml"
run 3 "an invalid scene" "$G" report --scenes "$T/dev" --out "$T/rep5" --width 40 --height 30 \
  --no-validation
python3 - "$T/rep5/summary.json" <<'PY' || fail=1
import json, sys
sc = {x["scene"]: x for x in json.load(open(sys.argv[1]))["scenes"]}
if not (sc["c-bad"]["status"] == "error" and "c-bad.yaml:1:" in sc["c-bad"]["error"]
        and sc["b-beer"]["status"] == "ok" and sc["b-beer"]["pass"] is True):
    print("FAIL: invalid scene handling: %r" % sc); sys.exit(1)
PY

# --- relative paths: the validation suites run in their own directory, so a
# relative --out once sent their CSVs to a directory that did not exist there and
# every suite failed; run from inside $T with relative --scenes and --out ---
mkdir -p "$T/rel/scenes"
cp "$T/scenes/b-beer.yaml" "$T/rel/scenes/"
( cd "$T/rel" && run 0 "relative --scenes and --out, with validation" "$G" report \
    --scenes scenes --out out/rep --width 40 --height 30; exit $fail ) || fail=1
python3 - "$T/rel/out/rep/summary.json" <<'PY' || fail=1
import json, sys
v = json.load(open(sys.argv[1]))["validation"]["suites"]
bad = [x["suite"] for x in v if not x["passed"]]
if not v or bad:
    print("FAIL: relative --out: validation suites failed: %r" % bad); sys.exit(1)
PY

exit $fail
