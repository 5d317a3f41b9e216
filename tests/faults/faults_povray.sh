#!/usr/bin/env bash
# POV-Ray missing, crashing and hanging during glint report: the scene POV-Ray
# fails on is marked "could not be compared" with the reason, in index.html and
# summary.json; the other scene is rendered by the real POV-Ray and compared;
# the report is written; glint exits 4 (a scene could not be compared). A hung
# POV-Ray is stopped after $GLINT_POVRAY_TIMEOUT seconds, with its children.
source "$(dirname "$0")/lib.sh"
need_povray

# The timeout the hanging case sets: long enough for the real POV-Ray to render
# the good 32 x 24 scene (~0.1 s), short enough to keep the test quick.
HANG_TIMEOUT_SECONDS=2
# The hanging case's whole report: the timeout plus the good scene, the curves
# and start-up (1 s under the sanitizers), with room to spare.
HANG_REPORT_SECONDS=15

mkdir -p "$TMP/scenes"
tiny_scene "$TMP/scenes/a-good.yaml" 32 24
tiny_scene "$TMP/scenes/b-bad.yaml" 40 30 # its +W40 tells the fakes which scene it is

# bad_only BODY: a povray that runs BODY for scene b (+W40) and the real one otherwise
bad_only() { printf 'case " $* " in *" +W40 "*) %s ;; esac\nexec "%s" "$@"' "$1" "$REAL_POVRAY"; }

# check_report CASE REASON: the report of CASE marks b with REASON, compares a
check_report() {
  local rep="$TMP/rep-$1"
  grep -q "could not be compared" "$rep/index.html" && ok || fail "$1: index.html lacks 'could not be compared'"
  grep -Eq "$2" "$rep/index.html" && ok || fail "$1: index.html lacks the reason /$2/"
  python3 - "$rep/summary.json" "$2" "$1" <<'PY' && ok || fail "$1: summary.json"
import json, re, sys
d = json.load(open(sys.argv[1]))
s = {x["scene"]: x for x in d["scenes"]}
a, b = s["a-good"], s["b-bad"]
bad = []
if a["status"] != "ok": bad.append("a-good not compared: %s" % a.get("error"))
if b["status"] != "error": bad.append("b-bad status %s" % b["status"])
if not re.search("could not be compared", b.get("error", "")): bad.append("b-bad error lacks the verdict")
if not re.search(sys.argv[2], b.get("error", "")): bad.append("b-bad error lacks the reason: %s" % b.get("error"))
if bad: print("FAIL (%s): %s" % (sys.argv[3], "; ".join(bad))); sys.exit(1)
PY
  expect_no_leftovers "$rep" "$1"
}

# run_case CASE BODY REASON [ENV...]: a report with that povray on PATH
run_case() {
  local name=$1 body=$2 reason=$3 bin="$TMP/bin-$1"
  shift 3
  fake_povray "$bin" "$(bad_only "$body")"
  expect_exit 4 env PATH="$bin" "$@" "$GLINT" report --scenes "$TMP/scenes" --out "$TMP/rep-$name" --no-validation
  check_report "$name" "$reason"
}

# crashing: killed by SIGSEGV, or exiting 139 as a shell reports that
run_case crash-signal 'kill -SEGV $$' 'POV-Ray crashed \(killed by signal 11'
run_case crash-139 'exit 139' 'POV-Ray failed on the exported scene \(status 139\)'

# hanging: stopped at the timeout, its child too
t0=$(date +%s)
run_case hang "/bin/sleep 1000 & echo \$! >>\"$TMP/bin-hang/povray.pids\"; wait" \
  "did not finish within $HANG_TIMEOUT_SECONDS s" GLINT_POVRAY_TIMEOUT=$HANG_TIMEOUT_SECONDS
t1=$(date +%s)
[ $((t1 - t0)) -le "$HANG_REPORT_SECONDS" ] && ok || fail "hang: the report took $((t1 - t0)) s"
expect_gone "$(cat "$TMP/bin-hang/povray.pids")" "hang: the stopped POV-Ray and its child"

# an invalid timeout is invalid input (exit 3), named in the report
expect_exit 3 env GLINT_POVRAY_TIMEOUT=soon "$GLINT" report --scenes "$TMP/scenes" --out "$TMP/rep-badtimeout" --no-validation
grep -q "GLINT_POVRAY_TIMEOUT=&#39;soon&#39; is not a number of seconds" "$TMP/rep-badtimeout/index.html" && ok ||
  fail "invalid GLINT_POVRAY_TIMEOUT: the report does not name it"

# missing: no povray on PATH at all (every scene fails the same way)
bin="$TMP/bin-missing"
fake_bin "$bin"
expect_exit 4 env PATH="$bin" "$GLINT" report --scenes "$TMP/scenes" --out "$TMP/rep-missing" --no-validation
grep -q "is POV-Ray 3.7 installed" "$TMP/rep-missing/index.html" && ok || fail "missing: index.html lacks the reason"
python3 - "$TMP/rep-missing/summary.json" <<'PY' && ok || fail "missing: summary.json"
import json, sys
d = json.load(open(sys.argv[1]))
bad = [x["scene"] for x in d["scenes"] if x["status"] != "error" or "could not be compared" not in x["error"]]
if bad: print("FAIL: not marked:", bad); sys.exit(1)
PY
finish
