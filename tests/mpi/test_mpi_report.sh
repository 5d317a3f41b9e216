#!/usr/bin/env bash
# glint-mpi report on 2 ranks against glint report, on two scenes at 64 x 48
# (POV-Ray rendering each, no validation suites): the same exit code, the same
# summary.json and summary.csv but for the times, the same files per scene, the
# 2-rank report flagged as contended, and no staging directory left in OUT.
. "$(dirname "$0")/lib.sh"
mkdir -p "$TMP/scenes"
cp "$ROOT/scenes/course-spheres.yaml" "$ROOT/scenes/glass-box-cylinder.yaml" "$TMP/scenes/"
REPORT=(--scenes "$TMP/scenes" --width 64 --height 48 --no-validation --threads 1)

"$GLINT" report "${REPORT[@]}" --out "$TMP/r1" >"$TMP/r1.out" 2>"$TMP/r1.err"
want=$?
expect_exit "$want" glint_mpi 2 report "${REPORT[@]}" --out "$TMP/r2"
expect_err "contended: 2 ranks"
grep -q "2 of 2 scenes pass" "$TMP/r1.out" && ok || fail "glint report: $(cat "$TMP/r1.out" "$TMP/r1.err")"

# summary.json without the times (every key naming seconds, time or timing) and
# the start time
untimed_json() {
  python3 -c 'import json, sys
def untimed(o):
    if isinstance(o, dict):
        return {k: untimed(v) for k, v in o.items()
                if not any(t in k for t in ("seconds", "started", "time", "timing"))}
    if isinstance(o, list):
        return [untimed(v) for v in o]
    return o
print(json.dumps(untimed(json.load(open(sys.argv[1]))), sort_keys=True, indent=1))' "$1/summary.json"
}
# summary.csv without its time columns (found by name in the header)
untimed_csv() {
  awk -F, 'NR == 1 { for (i = 1; i <= NF; i++) drop[i] = ($i ~ /seconds/) }
           { line = ""; for (i = 1; i <= NF; i++) if (!drop[i]) line = line $i ","; print line }' \
    "$1/summary.csv"
}
diff <(untimed_json "$TMP/r1") <(untimed_json "$TMP/r2") >"$TMP/d" && ok ||
  fail "summary.json differs beyond the times: $(head -c 400 "$TMP/d")"
diff <(untimed_csv "$TMP/r1") <(untimed_csv "$TMP/r2") >"$TMP/d" && ok ||
  fail "summary.csv differs beyond the times: $(head -c 400 "$TMP/d")"
[ "$(untimed_csv "$TMP/r2" | wc -l)" -eq 3 ] && ok || fail "summary.csv lacks scenes"
diff <(cd "$TMP/r1" && find scenes -type f | sort) <(cd "$TMP/r2" && find scenes -type f | sort) \
  >"$TMP/d" && ok || fail "the scenes' files differ: $(head -c 400 "$TMP/d")"
grep -q '"timing_contended_processes": 2' "$TMP/r2/summary.json" && ok ||
  fail "the 2-rank summary.json does not flag contention"
! grep -q timing_contended "$TMP/r1/summary.json" && ok || fail "a report alone is flagged as contended"
[ -z "$(find "$TMP/r2" -maxdepth 1 -name '.glint-report-*' -type d)" ] && ok ||
  fail "a staging directory was left in OUT"
finish
