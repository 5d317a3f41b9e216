#!/usr/bin/env bash
# glint-mpi cost on 1 and 2 ranks against glint cost, on a small study of the
# course scene (every knob, 40 x 30, two timed renders per setting, which glint-mpi
# hands out apart): every row of
# cost.csv and conclusions.json the same but for the times, the conclusions that
# do not speak of time the same word for word, and the 2-rank study flagged as
# contended (2 ranks on one machine) where the others are not.
. "$(dirname "$0")/lib.sh"
STUDY=(--width 40 --height 30 --runs 2 --threads 1 --quiet)

expect_exit 0 "$GLINT" cost "$COURSE" "${STUDY[@]}" --out "$TMP/c0"
expect_exit 0 glint_mpi 1 cost "$COURSE" "${STUDY[@]}" --out "$TMP/c1"
expect_exit 0 glint_mpi 2 cost "$COURSE" "${STUDY[@]}" --out "$TMP/c2"
expect_err "contended: 2 ranks"

# cost.csv without its three time columns (seconds_median, _min, _max)
untimed_csv() { cut -d, -f1,2,6- "$1/cost.csv"; }
# conclusions.json without the times, the conclusions and the contention flag
untimed_json() {
  python3 -c 'import json, sys
d = json.load(open(sys.argv[1]))
for key in ("conclusions", "timing_contended_processes"): d.pop(key, None)
for r in d["rows"]:
    for key in ("seconds_median", "seconds_min", "seconds_max"): del r[key]
print(json.dumps(d, sort_keys=True, indent=1))' "$1/conclusions.json"
}
for n in 1 2; do
  [ "$(untimed_csv "$TMP/c$n" | wc -l)" -gt 40 ] && ok || fail "$n ranks: cost.csv has too few rows"
  diff <(untimed_csv "$TMP/c0") <(untimed_csv "$TMP/c$n") >"$TMP/d" && ok ||
    fail "$n ranks: cost.csv differs from glint cost's beyond the times: $(head -c 400 "$TMP/d")"
  diff <(untimed_json "$TMP/c0") <(untimed_json "$TMP/c$n") >"$TMP/d" && ok ||
    fail "$n ranks: conclusions.json differs beyond the times: $(head -c 400 "$TMP/d")"
  # a conclusion that does not mention time depends on the pixels only
  diff <(grep -v -e time -e '^timing:' "$TMP/c0/conclusions.txt") \
       <(grep -v -e time -e '^timing:' "$TMP/c$n/conclusions.txt") >"$TMP/d" && ok ||
    fail "$n ranks: conclusions that do not depend on times differ: $(head -c 400 "$TMP/d")"
  # every knob of cost.csv (its first column) has its conclusion
  knobs=$(tail -n +2 "$TMP/c0/cost.csv" | cut -d, -f1 | sort -u | wc -l)
  [ "$knobs" -ge 7 ] && [ "$(grep -cv '^timing:' "$TMP/c$n/conclusions.txt")" -eq "$knobs" ] && ok ||
    fail "$n ranks: conclusions.txt lacks some of the $knobs knobs: $(cat "$TMP/c$n/conclusions.txt")"
done
# the flag: 2 ranks on this machine are contended, 1 rank and glint cost are not
grep -q '^timing: contended: 2 processes' "$TMP/c2/conclusions.txt" && ok ||
  fail "the 2-rank study does not say its times are contended"
grep -q '"timing_contended_processes": 2' "$TMP/c2/conclusions.json" && ok ||
  fail "the 2-rank conclusions.json does not flag contention"
! grep -q '^timing:' "$TMP/c1/conclusions.txt" "$TMP/c0/conclusions.txt" && ok ||
  fail "a study alone is flagged as contended"
finish
