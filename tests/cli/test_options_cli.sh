#!/usr/bin/env bash
# glint's command-line conventions (src/cli/opts.h), the same for every command:
# options and operands in any order, `--` ends the options, values as the next
# argument or after '=', long names only in full (no abbreviations), one-line
# refusals with exit 2, and the limits of scene/limits.h in every command.
. "$(dirname "$0")/lib.sh"
S="$ROOT/scenes/course-spheres.yaml"
cd "$TMP" || exit 1

# expect_one_line: the last command's stderr is a single line
expect_one_line() {
  [ "$(wc -l <"$TMP/err")" -eq 1 ] && ok || fail "stderr is not one line: $(cat "$TMP/err")"
}

# ---- order, '=' and '--'
expect_exit 0 "$GLINT" effects --spp 4 "$S"
expect_out "^antialiasing$"
expect_exit 0 "$GLINT" effects "$S" --spp=4 --threshold=0.01
expect_out "^adaptive_depth$"
expect_exit 0 "$GLINT" effects -- "$S"
expect_exit 2 "$GLINT" effects -- "$S" --spp
expect_err "unexpected argument '--spp'"
expect_exit 0 "$GLINT" render --quiet --width=8 --height=6 -o o1.png "$S"
[ -s o1.png ] && ok || fail "render with options before SCENE wrote no o1.png"
expect_exit 0 "$GLINT" render "$S" --quiet --width 8 --height 6 -oo2.exr
[ -s o2.exr ] && ok || fail "-oFILE wrote no o2.exr"
# POSIXLY_CORRECT does not stop option parsing at the first operand
POSIXLY_CORRECT=1 expect_exit 0 "$GLINT" render "$S" --quiet --width 8 --height 6 -o o3.png
[ -s o3.png ] && ok || fail "POSIXLY_CORRECT render wrote no o3.png"

# ---- abbreviations are refused, with the full name
expect_exit 2 "$GLINT" render "$S" --wid 8
expect_err "'--wid' is not an option; write --width in full"
expect_one_line
expect_exit 2 "$GLINT" render "$S" --wid=8
expect_err "write --width in full"
expect_exit 2 "$GLINT" compare a.exr b.exr --fail 0.5
expect_err "unknown option '--fail'"
expect_exit 2 "$GLINT" curves beer --absorption 1,1,1 --max-dist 5
expect_err "write --max-distance in full"
expect_exit 2 "$GLINT" curves fresnel --n1 1 --n2 1.5 --step 5
expect_err "unknown option '--step'"
expect_exit 2 "$GLINT" effects "$S" --hel
expect_err "write --help in full"
[ ! -s "$TMP/out" ] && ok || fail "--hel printed help"

# ---- refusals are one line, exit 2
expect_exit 2 "$GLINT" render "$S" --quiet=yes
expect_err "--quiet takes no value"
expect_one_line
expect_exit 2 "$GLINT" render "$S" --bogus
expect_err "unknown option '--bogus'"
expect_one_line
expect_exit 2 "$GLINT" raytree "$S" --pixel 0,0 --format=xml
expect_err "--format must be json or dot, got 'xml'"
expect_one_line
expect_exit 2 "$GLINT" render "$S" --width=
expect_err "--width expects an integer, got an empty value"

# ---- --help anywhere, on stdout, with the limits of scene/limits.h
expect_exit 0 "$GLINT" render "$S" --depth 3 --help
expect_out "^usage: glint render"
expect_out "--width W +image width.*\[1, 65536\]"
expect_out "--depth N +recursion depth.*"
expect_out "\[0, 64\]"
expect_out "--spp N .*\[1, 4096\]"
expect_out "--threads N .*"
expect_out "\[1, 256\]"
for c in render effects raytree trace-ray fresnel curves export-pov compare report cost; do
  expect_exit 0 "$GLINT" $c -h
  expect_out "^usage: glint $c"
  expect_out "^  -h, --help"
done

# ---- one set of limits: every command takes what the loader takes
for c in "render $S" "effects $S" "raytree $S --pixel 0,0" "export-pov $S --height 6" \
         "cost $S --out c" "report --out r --height 6"; do
  expect_exit 2 "$GLINT" $c --width 65537
  expect_err "--width must be between 1 and 65536, got 65537"
done
expect_exit 2 "$GLINT" export-pov "$S" --depth 65
expect_err "--depth must be between 0 and 64"
expect_exit 0 "$GLINT" export-pov "$S" --depth 64 -o d64.pov
expect_exit 2 "$GLINT" cost "$S" --out c --threads 257
expect_err "--threads must be between 1 and 256"
expect_exit 2 "$GLINT" cost "$S"
expect_err "--out is required"
[ -z "$(ls -A "$TMP" | grep -v -E '^(out|err|o1.png|o2.exr|o3.png|d64.pov)$')" ] && ok ||
  fail "refused commands left files: $(ls -A "$TMP")"
finish
