#!/usr/bin/env bash
# HARD_CASES.md through the command line:
#   - the geometry rows H9-H10c with `glint raytree` on the one-pixel scenes
#     scenes/hard/h*.yaml (the pixel's camera ray is the case's ray), checking t,
#     cos_i and what the secondary rays hit in the JSON;
#   - the optics rows H1-H8 with `glint fresnel` (and `glint curves snell` for the
#     critical angle of H8), parsing the CSV row.
# The checks are in python3 (a test dependency, scripts/install-deps.sh); each
# expected value is the 50-digit value of HARD_CASES.md, compared in ulps when
# it is given to 17+ digits and to half a unit of its last digit otherwise.
set -u
GLINT="${GLINT_EXE:?GLINT_EXE is not set}"
ROOT="${GLINT_SOURCE_ROOT:?GLINT_SOURCE_ROOT is not set}"
W=$(mktemp -d /tmp/glint_cli_hardcases.XXXXXX)
trap 'rm -rf "$W"' EXIT
failures=0
fail() { echo "FAIL: $*"; failures=$((failures + 1)); }

# ---- geometry rows: the ray tree of the only pixel
for c in h9-tangent h9b-near-tangent h10-small-far h10b-small-far-miss h10c-huge-near; do
  if ! "$GLINT" raytree "$ROOT/scenes/hard/$c.yaml" --pixel 0,0 --format json >"$W/$c.json" 2>"$W/err"; then
    fail "glint raytree $c.yaml failed: $(cat "$W/err")"
  fi
done
# ---- optics rows: one CSV row each (header checked by name)
fresnel() { # NAME ARGS...
  local name=$1
  shift
  if ! "$GLINT" fresnel "$@" >"$W/$name.csv" 2>"$W/err"; then
    fail "glint fresnel $* failed: $(cat "$W/err")"
  fi
}
fresnel h1 --n1 1.5 --n2 1 --cos-i 0.7453559924999299
fresnel h2 --n1 1.5 --n2 1 --cos-i 0.74535599249993
fresnel h3 --n1 0.6666666666666666 --n2 1 --cos-i 1e-12
fresnel h4 --n1 0.6666666666666666 --n2 1 --cos-i 0
fresnel h5a --n1 1 --n2 1 --cos-i 0
fresnel h5b --n1 1 --n2 1 --cos-i 1e-9
fresnel h5c --n1 1 --n2 1 --cos-i 1e-8
fresnel h5d --n1 1 --n2 1 --cos-i 0.3
fresnel h6 --n1 0.6666666666666666 --n2 1 --cos-i 1
fresnel h7 --n1 0.6666666666666666 --n2 1 --cos-i 0.5547001962252291
fresnel h8 --n1 1.5 --n2 1.333 --theta-i-deg 45
"$GLINT" curves snell --n1 1.5 --n2 1.333 --step-deg 45 >"$W/h8-snell.csv" 2>"$W/err" ||
  fail "glint curves snell failed: $(cat "$W/err")"

python3 - "$W" <<'EOF' || failures=$((failures + 1))
import csv, json, math, sys

w = sys.argv[1]
bad = 0
# "A robust implementation reproduces them to a few ulps": 4 ulps, as the library
# test (tests/hardcases/test_geom_hardcases.c) and the optics rows use.
ULPS = 4.0

def report(ok, what, got, want, err):
    global bad
    print(("ok   " if ok else "FAIL ") + f"{what}: got {got!r}, expected {want!r} ({err})")
    if not ok:
        bad += 1

def ulps(what, got, want, tol=ULPS):
    if got is None or not math.isfinite(got):
        report(False, what, got, want, "not a finite number")
        return
    e = abs(got - want) / math.ulp(want) if want != 0 else abs(got) / math.ulp(0.0)
    report(e <= tol, what, got, want, f"{e:.3g} ulps")

def digits(what, got, want, n):
    if got is None or not math.isfinite(got):
        report(False, what, got, want, "not a finite number")
        return
    rel = abs(got - want) / abs(want)
    report(rel <= 0.5 * 10 ** (1 - n), what, got, want, f"relative {rel:.3g}, {n} digits")

def exact(what, got, want):
    report(got == want, what, got, want, "exact")

def check(what, cond, detail=""):
    report(bool(cond), what, cond, True, detail)

def tree(name):
    with open(f"{w}/{name}.json") as f:
        return json.load(f)["nodes"]

# H9: tangent: a hit at t = 5 with cos_i = 0; the reflected ray leaves the sphere
n = tree("h9-tangent")
if n[0]["hit"]:
    exact("H9 t", n[0]["t"], 5.0)
    exact("H9 cos_i", n[0]["cos_theta_i"], 0.0)
    check("H9 secondary rays do not re-hit", all(not c["hit"] for c in n[1:]),
          f"{len(n) - 1} children")
else:
    print("ok   H9: consistent miss")
# H9b: near tangent
n = tree("h9b-near-tangent")
check("H9b hit", n[0]["hit"])
ulps("H9b t0", n[0].get("t"), 4.9999999850988388062)
# H10: small far sphere
n = tree("h10-small-far")
check("H10 hit", n[0]["hit"])
ulps("H10 t0", n[0].get("t"), 99999999.133974596216)
# H10b: must miss
n = tree("h10b-small-far-miss")
check("H10b misses", not n[0]["hit"])
# H10c: huge near sphere: t0 within the scaled offset of the exact root, and the
# secondary rays leave the surface on the right side
n = tree("h10c-huge-near")
check("H10c hit", n[0]["hit"])
t0 = n[0].get("t")
# the scaled offset at this hit: 256 ulps of the coordinate magnitude |C| + r
bound = 256 * 2.0 ** -52 * (1e9 + 1 + 1e9)
check("H10c t0 within the offset bound", t0 is not None and abs(t0 - 1.00000000015625) < bound,
      f"t0 = {t0!r}, error {abs(t0 - 1.00000000015625):.3g} < bound {bound:.3g}")
refl = [c for c in n if c["parent"] == 0 and c["ray"] == "reflected"]
refr = [c for c in n if c["parent"] == 0 and c["ray"] == "refracted"]
check("H10c reflected ray traced", len(refl) == 1)
check("H10c reflected ray does not re-hit", refl and not refl[0]["hit"])
check("H10c refracted ray traced", len(refr) == 1)
check("H10c refracted ray reaches the far side",
      refr and refr[0]["hit"] and refr[0]["t"] > 1e9, f"t = {refr[0].get('t') if refr else None}")
sr = n[0].get("shadow_rays", [])
check("H10c shadow ray sees the light", len(sr) == 1 and sr[0]["transmission"] == [1, 1, 1],
      f"{sr}")

# optics rows
def row(name):
    with open(f"{w}/{name}.csv") as f:
        r = list(csv.DictReader(f))
    assert len(r) == 1, f"{name}: {len(r)} rows"
    return {k: (float(v) if v != "" else None) for k, v in r[0].items()}

r = row("h1")
exact("H1 tir", r["tir"], 1.0); exact("H1 R", r["r"], 1.0); exact("H1 T", r["t"], 0.0)
r = row("h2")
exact("H2 tir", r["tir"], 0.0)
digits("H2 R", r["r"], 0.9999998882122212, 16)
digits("H2 T", r["t"], 1.1178778e-7, 8)
digits("H2 cos_t", r["cos_t"], 1.9228084e-8, 8)
r = row("h3")
ulps("H3 R", r["r"], 0.99999999999418622)
digits("H3 T", r["t"], 5.8137767e-12, 8)
ulps("H3 cos_t", r["cos_t"], 0.74535599249992993)
r = row("h4")
exact("H4 R", r["r"], 1.0); exact("H4 T", r["t"], 0.0)
ulps("H4 cos_t", r["cos_t"], 0.74535599249992993)
for k, c in zip("abcd", (0.0, 1e-9, 1e-8, 0.3)):
    r = row("h5" + k)
    exact(f"H5 R (c = {c})", r["r"], 0.0)
    exact(f"H5 cos_t (c = {c})", r["cos_t"], c)
r = row("h6")
ulps("H6 R", r["r"], 0.040000000000000010658)
ulps("H6 Rs", r["rs"], 0.040000000000000010658)
ulps("H6 Rp", r["rp"], 0.040000000000000010658)
ulps("H6 T", r["t"], 0.95999999999999998934)
exact("H6 cos_t", r["cos_t"], 1.0)
r = row("h7")
ulps("H7 Rs", r["rs"], 0.14792899408284025)
digits("H7 Rp", r["rp"], 1.14e-33, 3)  # quoted to 3 digits, as tests/optics does
ulps("H7 R", r["r"], 0.073964497041420125)
ulps("H7 cos_t", r["cos_t"], 0.83205029433784371)
r = row("h8")
exact("H8 tir", r["tir"], 0.0)
digits("H8 theta_t", r["theta_t_deg"], 52.72085986551343, 16)
with open(f"{w}/h8-snell.csv") as f:
    crit = {float(x["critical_deg"]) for x in csv.DictReader(f)}
check("H8 one critical angle", len(crit) == 1)
digits("H8 critical angle", crit.pop() if crit else None, 62.70617607933243, 16)
sys.exit(1 if bad else 0)
EOF

[ "$failures" -eq 0 ] && echo "all hard cases pass through the CLI"
[ "$failures" -eq 0 ]
