#!/usr/bin/env bash
# glint experiment: each sweep's CSV holds the closed form beside the traced
# value, and they agree where the experiment's physics says they must.
. "$(dirname "$0")/lib.sh"

# usage errors: exit 2 with a reason
expect_exit 2 "$GLINT" experiment
expect_exit 2 "$GLINT" experiment nope
expect_err "unknown experiment 'nope'"
expect_exit 2 "$GLINT" experiment furnace
expect_err "furnace takes a SCENE"
expect_exit 2 "$GLINT" experiment prism "$ROOT/scenes/white-furnace.yaml"
expect_exit 4 "$GLINT" experiment prism -o "$TMP/no/such/dir/p.csv"

for x in slab prism lens; do
  expect_exit 0 "$GLINT" experiment "$x" -o "$TMP/$x.csv"
done
# the furnace at a small size (a copy of the scene, 32 x 24)
sed 's/width: 320, height: 240/width: 32, height: 24/' "$ROOT/scenes/white-furnace.yaml" >"$TMP/furnace.yaml"
expect_exit 0 "$GLINT" experiment furnace "$TMP/furnace.yaml" -o "$TMP/furnace.csv"

python3 - "$TMP" <<'PY' || fail "the sweeps disagree with their closed forms"
import csv, math, sys
d = sys.argv[1]
bad = []
def rows(name): return list(csv.DictReader(open("%s/%s.csv" % (d, name))))
# slab: d traced against t sin(theta_i - theta_t) / cos(theta_t); the ray offset
# biases it by ~1e-12 t (validation/check_slab.c), so 1e-11 t here
s = rows("slab")
if len(s) != 3 * 90: bad.append("slab: %d rows" % len(s))
for r in s:
    if abs(float(r["d_traced"]) - float(r["d_closed_form"])) > 1e-11:
        bad.append("slab n=%s theta=%s: %s vs %s" % (r["n"], r["theta_i_deg"], r["d_traced"], r["d_closed_form"]))
# prism: deviation traced exactly where the closed form says a ray emerges, equal to 1e-9 deg
p = rows("prism")
if len(p) != 4 * 89: bad.append("prism: %d rows" % len(p))
for r in p:
    c, t = float(r["deviation_closed_form_deg"]), float(r["deviation_traced_deg"])
    if math.isnan(c) != math.isnan(t) or (not math.isnan(c) and abs(c - t) > 1e-9):
        bad.append("prism A=%s n=%s theta=%s: %r vs %r" % (r["apex_deg"], r["n"], r["theta_i_deg"], c, t))
# lens: every ray to the rim crosses the axis, inside the paraxial focus
# (spherical aberration), closer the higher the ray
l = rows("lens")
if len(l) != 3 * 64: bad.append("lens: %d rows" % len(l))
for a, b in zip(l, l[1:]):
    if a["r1"] != b["r1"]: continue
    fa, fb = float(a["focus_traced"]), float(b["focus_traced"])
    if not (fb < fa < float(a["bfd_paraxial"])): bad.append("lens r1=%s h=%s: %r, %r" % (a["r1"], a["h"], fa, fb))
# furnace: the deficit is the weight cut (float pixels: 1e-6), falling with depth
f = rows("furnace")
if [int(r["depth"]) for r in f] != list(range(17)): bad.append("furnace depths")
for r in f:
    if abs(float(r["mean_deficit"]) - float(r["mean_dropped_weight"])) > 1e-6:
        bad.append("furnace depth %s: %s vs %s" % (r["depth"], r["mean_deficit"], r["mean_dropped_weight"]))
if not float(f[0]["mean_deficit"]) > 0.1 > float(f[-1]["mean_deficit"]): bad.append("furnace: no fall with depth")
print("\n".join(bad[:10]))
sys.exit(1 if bad else 0)
PY
ok
finish
