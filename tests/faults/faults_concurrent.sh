#!/usr/bin/env bash
# Two glint report runs into the same --out at once: the second is refused
# while the first holds OUT/.glint-report.lock (exit 4, a message naming the
# lock), the first finishes with complete documents; the staging directory a
# killed run left behind is removed by the next run, and a cost study already
# in OUT is kept when the new report is moved into place.
source "$(dirname "$0")/lib.sh"
need_povray

# How long the fake POV-Ray waits before running the real one: it keeps the
# first report busy (and its lock held) while the second one starts.
HOLD_SECONDS=2
# How long the first report may take to reach POV-Ray.
REACH_SECONDS=30

mkdir -p "$TMP/scenes"
tiny_scene "$TMP/scenes/a.yaml" 32 24
bin="$TMP/bin"
fake_povray "$bin" "/bin/sleep $HOLD_SECONDS; exec \"$REAL_POVRAY\" \"\$@\""
out="$TMP/out-dir"
mkdir -p "$out/.glint-report-stale01/scenes"   # what a killed run leaves
echo junk >"$out/.glint-report-stale01/scenes/x"
# a cost study `glint cost --out OUT/scenes/a/cost` left there: the published
# report keeps it and links it
mkdir -p "$out/scenes/a/cost"
echo "knob,value" >"$out/scenes/a/cost/cost.csv"
h_cost=$(hash_of "$out/scenes/a/cost/cost.csv")

# documents_complete WHAT: summary.json parses and names the scene, index.html ends
documents_complete() {
  python3 -c 'import json,sys; d=json.load(open(sys.argv[1])); assert [s["scene"] for s in d["scenes"]] == ["a"]' \
    "$out/summary.json" && ok || fail "$1: summary.json is not the complete document"
  tail -c 200 "$out/index.html" | grep -q '</html>' && ok || fail "$1: index.html is cut short"
}

# one after the other: the second starts while the first holds the lock
PATH="$bin" "$GLINT" report --scenes "$TMP/scenes" --out "$out" --no-validation >"$TMP/a.out" 2>"$TMP/a.err" &
first=$!
wait_for_file "$bin/povray.pids" "$REACH_SECONDS" && ok || fail "the first report did not reach POV-Ray"
expect_exit 4 env PATH="$bin" "$GLINT" report --scenes "$TMP/scenes" --out "$out" --no-validation
expect_err "glint-report.lock is held by another glint run writing into the same directory"
wait "$first"
rc=$?
[ "$rc" -eq 0 ] && ok || fail "the first report exited $rc: $(head -c 300 "$TMP/a.err")"
documents_complete "one after the other"
expect_no_leftovers "$out" "one after the other"
expect_same "$out/scenes/a/cost/cost.csv" "$h_cost" "the earlier cost study"
grep -q "From an earlier run of the cost study" "$out/index.html" && ok ||
  fail "index.html does not link the earlier cost study"

# both at the same moment: exactly one runs, the other is refused
PATH="$bin" "$GLINT" report --scenes "$TMP/scenes" --out "$out" --no-validation >/dev/null 2>"$TMP/a.err" &
a=$!
PATH="$bin" "$GLINT" report --scenes "$TMP/scenes" --out "$out" --no-validation >/dev/null 2>"$TMP/b.err" &
b=$!
wait "$a"; ra=$?
wait "$b"; rb=$?
if { [ "$ra" -eq 0 ] && [ "$rb" -eq 4 ]; } || { [ "$ra" -eq 4 ] && [ "$rb" -eq 0 ]; }; then ok; else
  fail "together: exits $ra and $rb, want one 0 and one 4: $(cat "$TMP/a.err" "$TMP/b.err" | head -c 400)"
fi
documents_complete "together"
expect_no_leftovers "$out" "together"
finish
