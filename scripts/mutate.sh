#!/usr/bin/env bash
# Mutation testing of src/optics, src/geom and the tracer: each mutant (one
# operator change: relational, + and -, a constant off by one or by one ulp, a
# removed statement, swapped arguments; tests/mutation/mutants.py) is applied to
# a copy of the tree, rebuilt, and judged by the ctest labels that cover its file:
# killed when a test fails (or the tests run past their time), survived when all
# pass, invalid when it does not compile. One mutant at a time, in an order fixed
# by the seed (shuffled, files taken in turn), until the time budget is spent.
#   scripts/mutate.sh [--budget SECONDS] [--seed N] [FILE...]   full run: 3600 s
#   scripts/mutate.sh --sample SECONDS [--seed N]                a sample (test.sh)
# Writes out/mutation/mutants.csv (or sample.csv): one row per mutant tried, and
# prints killed / survived / invalid with the score killed / (killed + survived)
# per module. The copy and its build are in build/mutation/ (the tree itself is
# never changed). Exit status: 0 when it ran (survivors are a result, not an
# error); 1 when the unmutated tree fails its own tests; 2 usage.
set -euo pipefail
cd "$(dirname "$0")/.."
root=$(pwd)

# The full run: about an hour of mutants on the 2-core machines (~30-60 s each:
# one file recompiled, the tests relinked, the labels run).
budget=3600
seed=15
out_name=mutants.csv
files=()
while [ $# -gt 0 ]; do
  case $1 in
    --budget) budget=$2; shift 2 ;;
    --sample) budget=$2; out_name=sample.csv; shift 2 ;;
    --seed) seed=$2; shift 2 ;;
    -*) echo "usage: scripts/mutate.sh [--budget SECONDS | --sample SECONDS] [--seed N] [FILE...]" >&2; exit 2 ;;
    *) files+=("$1"); shift ;;
  esac
done
[ ${#files[@]} -gt 0 ] || files=(src/optics/*.c src/geom/*.c src/render/tracer.c)

# A mutant's tests may take this many times the unmutated run before they count
# as hung (a mutant that loops forever is killed by the time limit): 3x leaves
# room for a loaded machine; the tests' own TIMEOUTs are minutes, too long here.
TEST_TIME_FACTOR=3
# Seconds a mutant's rebuild may take: one file and the relinks take ~20 s.
BUILD_SECONDS=300

# labels_of FILE: the ctest labels whose tests cover FILE
labels_of() {
  case $1 in
    src/optics/*) echo 'unit|hardcases|validation' ;;
    src/geom/*) echo 'unit|hardcases' ;;
    src/render/*) echo 'unit|hardcases|validation' ;;
    *) echo 'unit' ;;
  esac
}

tree=build/mutation/tree
build=build/mutation/build
out=out/mutation
mkdir -p "$out" build/mutation
csv="$out/$out_name"

# --- the copy of the tree (what git tracks and what it does not ignore) and its
# build; the copies keep their times, so a second run rebuilds only what changed
rm -rf "$tree"
mkdir -p "$tree"
git ls-files -z --cached --others --exclude-standard | (cd "$root" && xargs -0 cp -p --parents -t "$tree")
cmake -S "$tree" -B "$build" -DCMAKE_BUILD_TYPE=Release -DGLINT_LTO=OFF >"$out/configure.log" 2>&1

# every target: the labels' tests run programs that are not tests themselves
# (scene_format_doc, glint); a non-LTO relink of all of them is seconds
cmake --build "$build" -j2 >"$out/build.log" 2>&1 ||
  { echo "mutate: the unmutated tree does not build (see $out/build.log)" >&2; exit 1; }

# --- the unmutated tree must pass: a failing test cannot judge a mutant
declare -A limit
for labels in $(for f in "${files[@]}"; do labels_of "$f"; done | sort -u); do
  t0=$(date +%s)
  if ! ctest --test-dir "$build" -L "$labels" -j2 >"$out/baseline.log" 2>&1; then
    echo "mutate: the unmutated tree fails ctest -L '$labels' (see $out/baseline.log)" >&2
    exit 1
  fi
  limit[$labels]=$(( ($(date +%s) - t0 + 1) * TEST_TIME_FACTOR ))
done

# --- the mutants, in the seed's order: the modules in turn, their files in turn
python3 "$tree/tests/mutation/mutants.py" list "${files[@]/#/$tree/}" | sed "s|^$tree/||" |
  python3 -c '
import random, sys
rows = [l.rstrip("\n") for l in sys.stdin if l.strip()]
random.seed(int(sys.argv[1]))
random.shuffle(rows)
# modules in turn (optics, geom, the tracer), and the files of each module in turn
by_module = {}
for r in rows:
    f = r.split("\t")[0]
    by_module.setdefault(f.rsplit("/", 1)[0], {}).setdefault(f, []).append(r)
def module_order(files):
    queues = [files[f] for f in sorted(files)]
    while any(queues):
        for q in queues:
            if q: yield q.pop(0)
streams = [module_order(by_module[m]) for m in sorted(by_module)]
while streams:
    for s in list(streams):
        row = next(s, None)
        if row is None: streams.remove(s)
        else: print(row)
' "$seed" >"$out/order.tsv"

restore() { [ -n "${current:-}" ] && cp "$root/$current" "$tree/$current"; current=""; }
q() { printf '"%s"' "${1//\"/\"\"}"; } # a CSV field, quoted
trap restore EXIT
echo "id,file,line,operator,from,to,result,seconds,failed_test" >"$csv"
start=$(date +%s)
id=0
while IFS=$'\t' read -r file line op col from to; do
  [ $(( $(date +%s) - start )) -lt "$budget" ] || break
  id=$((id + 1))
  t0=$(date +%s)
  current=$file
  python3 "$tree/tests/mutation/mutants.py" apply "$root/$file" "$tree/$file" "$line" "$col" "$from" "$to"
  failed=""
  if ! timeout "$BUILD_SECONDS" cmake --build "$build" -j2 >"$out/last-build.log" 2>&1; then
    result=invalid
  else
    labels=$(labels_of "$file")
    if timeout "${limit[$labels]}" ctest --test-dir "$build" -L "$labels" -j2 --stop-on-failure \
        >"$out/last-test.log" 2>&1; then
      result=survived
    else
      result=killed
      failed=$(sed -n 's/^.*Test *#[0-9]*: \([^ ]*\) .*\*\*\*.*/\1/p' "$out/last-test.log" | head -1)
      [ -n "$failed" ] || failed="(time limit)"
    fi
  fi
  restore
  echo "$id,$file,$line,$op,$(q "$from"),$(q "$to"),$result,$(( $(date +%s) - t0 )),$failed" >>"$csv"
  echo "mutant $id: $file:$line $op '$from' -> '$to': $result"
done <"$out/order.tsv"
# the tree as it was, rebuilt, so the next run starts from it
cmake --build "$build" -j2 >"$out/build.log" 2>&1

# --- the score per module
python3 - "$csv" <<'PY'
import csv, sys
rows = list(csv.DictReader(open(sys.argv[1])))
def module(f): return "src/render/tracer.c" if f.endswith("tracer.c") else "/".join(f.split("/")[:2])
mods = sorted({module(r["file"]) for r in rows})
print("%-20s %7s %8s %8s %7s" % ("module", "killed", "survived", "invalid", "score"))
for m in mods + ["all"]:
    rs = [r for r in rows if m == "all" or module(r["file"]) == m]
    k = sum(r["result"] == "killed" for r in rs)
    s = sum(r["result"] == "survived" for r in rs)
    i = sum(r["result"] == "invalid" for r in rs)
    print("%-20s %7d %8d %8d %6.1f%%" % (m, k, s, i, 100.0 * k / (k + s) if k + s else 0.0))
PY
echo "mutate: $csv"
