#!/usr/bin/env bash
# A memory limit (ulimit -v) too small for the image: render, report and cost
# each fail cleanly (exit 4, "memory" in the message), with no crash, no
# signal, no output file and no temporary left. Release builds only: the
# sanitizers reserve terabytes of address space, which no ulimit -v allows.
# Argument 1: GLINT_SANITIZE of the build (ON/OFF).
source "$(dirname "$0")/lib.sh"
case "${1:-OFF}" in
  ON | on | 1 | TRUE | true)
    echo "SKIP: built with the sanitizers (GLINT_SANITIZE=ON), whose shadow memory needs more address space than any ulimit -v leaves"
    exit 77 ;;
esac

# The limit, in KiB: 1 GiB of address space starts glint (its libraries and
# two threads take ~0.3 GiB) and cannot hold the image below.
LIMIT_KIB=1048576
# 10000 x 10000 pixels (the largest count glint accepts, 1e8) of three floats:
# 1.2 GB for the framebuffer alone, beyond the limit.
SIDE=10000

scene="$TMP/s.yaml"
tiny_scene "$scene" 32 24
# limited CMD...: CMD under the limit, in a subshell
limited() { (ulimit -v "$LIMIT_KIB" && exec "$@"); }

# the limit itself lets glint work: the scene's own small render passes
expect_exit 0 limited "$GLINT" render "$scene" -o "$TMP/small.png" --threads 2 --quiet

out="$TMP/render"
mkdir -p "$out"
expect_exit 4 limited "$GLINT" render "$scene" -o "$out/big.exr" --width $SIDE --height $SIDE --threads 2 --quiet
expect_err "[Nn]ot enough memory|[Oo]ut of memory"
[ ! -e "$out/big.exr" ] && ok || fail "render: big.exr was written"
expect_no_leftovers "$out" "render under the limit"

expect_exit 4 limited "$GLINT" cost "$scene" --out "$TMP/cost" --width $SIDE --height $SIDE --runs 1 --knobs depth --threads 2 --quiet
expect_err "[Nn]ot enough memory|[Oo]ut of memory"
[ ! -e "$TMP/cost/cost.csv" ] && ok || fail "cost: cost.csv was written"
expect_no_leftovers "$TMP/cost" "cost under the limit"

# the report records the scene it could not render and writes the rest
mkdir -p "$TMP/scenes"
cp "$scene" "$TMP/scenes/s.yaml"
expect_exit 4 limited "$GLINT" report --scenes "$TMP/scenes" --out "$TMP/rep" --width $SIDE --height $SIDE \
  --no-validation --threads 2
grep -Eq "[Nn]ot enough memory|[Oo]ut of memory" "$TMP/rep/index.html" && ok ||
  fail "report: index.html does not say the scene ran out of memory"
expect_no_leftovers "$TMP/rep" "report under the limit"
finish
