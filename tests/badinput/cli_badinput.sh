#!/usr/bin/env bash
# Bad command lines: every way a glint command line can be wrong gets its exit code
# (DESIGN.md: 2 usage error, 3 invalid input, 4 I/O error) and a message on stderr
# that names the argument at fault. A failed run leaves the working directory as it
# was (no partial or temporary files) and never truncates or replaces an existing
# output file.
set -u
GLINT="${GLINT_EXE:?GLINT_EXE is not set}"
ROOT="${GLINT_SOURCE_ROOT:?GLINT_SOURCE_ROOT is not set}"
S="$ROOT/scenes/depth-0.yaml"
[ -f "$S" ] || S="$ROOT/scenes/course-spheres.yaml"
W=$(mktemp -d /tmp/glint_badinput.XXXXXX)
trap 'chmod -R u+w "$W" 2>/dev/null; rm -rf "$W"' EXIT
cd "$W" || exit 1
mkdir run dir.png dir.exr dir.pov dir.csv
echo "not a directory" > plainfile
failures=0
checks=0
fail() { echo "FAIL: $*"; failures=$((failures + 1)); }

# CPU seconds (user + system) a refused command may take: parsing and, at most,
# loading a small scene (~10 ms) and OpenImageIO's libraries (~0.5 s); 5 s only
# guards against a command that starts the work it should refuse. CPU time, not
# wall time: on a loaded machine loading OpenImageIO's ~260 libraries alone took
# 8-15 s of wall time, which says nothing of the command. The wall clock is
# bounded by the timeout (4x) against a command that hangs.
QUICK_SECONDS=5

# bad CODE PATTERN CMD...: CMD (run in run/, which must stay empty) exits with CODE
# within QUICK_SECONDS of CPU, and its stderr matches PATTERN (grep -E, case-insensitive).
bad() {
  local want=$1 pattern=$2
  shift 2
  local cpu got TIMEFORMAT='%3U %3S'
  # bash's time of the subshell: its children's user and system CPU seconds
  { time (cd run && timeout $((QUICK_SECONDS * 4)) "$@" >"$W/out" 2>"$W/err"); } 2>"$W/time"
  got=$?
  cpu=$(awk '{ print $1 + $2 }' "$W/time")
  checks=$((checks + 1))
  if [ "$got" -ne "$want" ]; then
    fail "exit $got (want $want): $* -- $(head -c 300 "$W/err")"
    return
  fi
  if ! grep -Eiq -- "$pattern" "$W/err"; then
    fail "stderr of '$*' does not name /$pattern/: $(head -c 300 "$W/err")"
  fi
  if [ "$(awk -v c="$cpu" 'BEGIN { print (c > '"$QUICK_SECONDS"') }')" = 1 ]; then
    fail "'$*' took $cpu s of CPU to refuse"
  fi
  if [ -n "$(ls -A run)" ]; then
    fail "'$*' left files behind: $(ls -A run | tr '\n' ' ')"
    rm -rf run/* run/.[!.]* 2>/dev/null
  fi
}

# ---- no command, unknown command
bad 2 "usage" "$GLINT"
bad 2 "unknown command 'bogus'" "$GLINT" bogus
bad 2 "unknown command '--bogus'" "$GLINT" --bogus

# ---- render: missing and unknown arguments
bad 2 "needs a SCENE" "$GLINT" render
bad 2 "needs a SCENE" "$GLINT" render --quiet
bad 2 "'--bogus'" "$GLINT" render "$S" --bogus
bad 2 "'-x'" "$GLINT" render "$S" -x
bad 2 "'second.yaml'" "$GLINT" render "$S" second.yaml
bad 2 "-o needs a value" "$GLINT" render "$S" -o
for opt in --width --height --depth --spp --threshold --threads; do
  bad 2 "$opt needs a value" "$GLINT" render "$S" $opt
done
# ---- render: values that are not numbers, not finite, negative, out of range
for v in abc 1.5 0x10 nan inf "" 12abc 1e3 99999999999999999999; do
  bad 2 "--width" "$GLINT" render "$S" --width "$v"
  bad 2 "--height" "$GLINT" render "$S" --height "$v"
done
for v in -5 0; do
  bad 2 "--width must be between" "$GLINT" render "$S" --width "$v"
  bad 2 "--height must be between" "$GLINT" render "$S" --height "$v"
  bad 2 "--spp must be between" "$GLINT" render "$S" --spp "$v"
  bad 2 "--threads must be between" "$GLINT" render "$S" --threads "$v"
done
bad 2 "--depth must be between 0" "$GLINT" render "$S" --depth -1
bad 2 "--depth must be between 0" "$GLINT" render "$S" --depth 65
bad 2 "--depth expects an integer" "$GLINT" render "$S" --depth two
for v in nan NaN inf -inf 1e400 abc ""; do
  bad 2 "--threshold" "$GLINT" render "$S" --threshold "$v"
done
bad 2 "--threshold must be in \[0, 1\]" "$GLINT" render "$S" --threshold -0.1
bad 2 "--threshold must be in \[0, 1\]" "$GLINT" render "$S" --threshold 1.5
# ---- render: empty or huge images are refused before anything is allocated
bad 2 "--width must be between 1 and" "$GLINT" render "$S" --width 100000 --height 100000 -o big.exr
bad 2 "--height must be between 1 and" "$GLINT" render "$S" --height 100000 -o big.exr
bad 3 "65536 x 65536.*larger than" "$GLINT" render "$S" --width 65536 --height 65536 -o big.exr
bad 3 "too large" "$GLINT" render "$ROOT/scenes/bad/image_huge.yaml" -o big.exr
bad 3 "image" "$GLINT" render "$ROOT/scenes/bad/image_zero.yaml" -o big.exr
# ---- render: scene files that are missing, directories, empty or not text
bad 4 "missing.yaml.*(no such file|cannot open)" "$GLINT" render "$W/missing.yaml" -o "$W/m.png"
bad 4 "$W.*directory" "$GLINT" render "$W" -o "$W/m.png"
bad 4 "plainfile/x.yaml" "$GLINT" render "$W/plainfile/x.yaml" -o "$W/m.png"
: > "$W/empty.yaml"
bad 3 "empty.yaml:1:1: .*empty" "$GLINT" render "$W/empty.yaml" -o "$W/m.png"
head -c 4096 /dev/urandom > "$W/noise.yaml"
bad 3 "noise.yaml:[0-9]+:[0-9]+: " "$GLINT" render "$W/noise.yaml" -o "$W/m.png"
printf 'camera: [1, 2\n' > "$W/cut.yaml"
bad 3 "cut.yaml:[0-9]+:[0-9]+: " "$GLINT" render "$W/cut.yaml" -o "$W/m.png"
# ---- render: outputs that cannot be written
bad 2 "x.tiff: unknown output format" "$GLINT" render "$S" -o x.tiff
bad 2 "noext: unknown output format" "$GLINT" render "$S" -o noext
bad 2 "unknown output format" "$GLINT" render "$S" -o "$W/dir.png/"
bad 4 "dir.png: is a directory" "$GLINT" render "$S" -o "$W/dir.png"
bad 4 "dir.exr: is a directory" "$GLINT" render "$S" -o "$W/good.png" -o "$W/dir.exr"
bad 4 "no/such/dir.*does not exist" "$GLINT" render "$S" -o "$W/no/such/dir/x.png"
bad 4 "plainfile" "$GLINT" render "$S" -o "$W/plainfile/x.png"
bad 4 "/proc/glint-out.png" "$GLINT" render "$S" --width 8 --height 6 -o /proc/glint-out.png
if [ "$(id -u)" -ne 0 ]; then # root writes through permissions
  mkdir "$W/ro" && chmod 555 "$W/ro"
  bad 4 "ro/x.png" "$GLINT" render "$S" -o "$W/ro/x.png"
fi
bad 2 "at most [0-9]+ outputs" "$GLINT" render "$S" -o 1.png -o 2.png -o 3.png -o 4.png \
  -o 5.png -o 6.png -o 7.png -o 8.png -o 9.png
[ ! -e "$W/good.png" ] || fail "a refused render created good.png"

# ---- an existing output is never truncated or replaced by a failed run
"$GLINT" render "$S" --width 12 --height 9 --quiet -o "$W/keep.png" -o "$W/keep.exr" ||
  fail "the reference render for the preservation checks failed"
sum_before=$(cat "$W/keep.png" "$W/keep.exr" | md5sum)
bad 3 "empty" "$GLINT" render "$W/empty.yaml" -o "$W/keep.png" -o "$W/keep.exr"
bad 3 "noise.yaml" "$GLINT" render "$W/noise.yaml" -o "$W/keep.png"
bad 3 "larger than" "$GLINT" render "$S" --width 65536 --height 65536 -o "$W/keep.png"
bad 4 "dir.png: is a directory" "$GLINT" render "$S" --width 16 --height 12 -o "$W/keep.png" -o "$W/dir.png"
bad 4 "/proc/glint-out.exr" "$GLINT" render "$S" --width 16 --height 12 -o "$W/keep.png" \
  -o "$W/keep.exr" -o /proc/glint-out.exr
bad 2 "unknown output format" "$GLINT" render "$S" --width 16 --height 12 -o "$W/keep.png" -o x.bmp
sum_after=$(cat "$W/keep.png" "$W/keep.exr" | md5sum)
[ "$sum_before" = "$sum_after" ] || fail "a failed render changed keep.png or keep.exr"
leftovers=$(ls -A "$W" | grep -E '^\.(keep|glint|x)' || true)
[ -z "$leftovers" ] || fail "temporary files left beside the outputs: $leftovers"

# ---- effects
bad 2 "usage" "$GLINT" effects
bad 2 "'--bogus'" "$GLINT" effects "$S" --bogus
bad 2 "'extra'" "$GLINT" effects "$S" extra
bad 2 "--depth must be between 0" "$GLINT" effects "$S" --depth -3
bad 2 "--spp" "$GLINT" effects "$S" --spp x
bad 4 "missing.yaml" "$GLINT" effects "$W/missing.yaml"
bad 4 "directory" "$GLINT" effects "$W"
bad 3 "empty" "$GLINT" effects "$W/empty.yaml"

# ---- raytree
bad 2 "--pixel" "$GLINT" raytree "$S"
bad 2 "--pixel needs a value" "$GLINT" raytree "$S" --pixel
for v in 1 a,b 1,2,3 "" , 1, ,1 nan,0 0,inf 1e400,0; do
  bad 2 "--pixel" "$GLINT" raytree "$S" --pixel "$v"
done
for v in -1,0 0,-1 1.5,2 0,2.5; do
  bad 2 "--pixel expects two non-negative integers" "$GLINT" raytree "$S" --pixel "$v"
done
bad 2 "outside the" "$GLINT" raytree "$S" --pixel 100000,0
bad 2 "outside the" "$GLINT" raytree "$S" --pixel 0,100000
bad 2 "outside the" "$GLINT" raytree "$S" --pixel 8,0 --width 8 --height 6
bad 2 "json or dot.*'xml'" "$GLINT" raytree "$S" --pixel 0,0 --format xml
bad 2 "--depth must be between 0" "$GLINT" raytree "$S" --pixel 0,0 --depth -1
bad 2 "'--bogus'" "$GLINT" raytree "$S" --pixel 0,0 --bogus
bad 4 "dir.csv: is a directory" "$GLINT" raytree "$S" --pixel 0,0 -o "$W/dir.csv"
bad 4 "/proc/glint-tree.json" "$GLINT" raytree "$S" --pixel 0,0 -o /proc/glint-tree.json
bad 4 "missing.yaml" "$GLINT" raytree "$W/missing.yaml" --pixel 0,0

# ---- fresnel: indices <= 0 or not finite, angles out of range, options missing
bad 2 "--n1 is required" "$GLINT" fresnel --n2 1.5 --cos-i 0.5
bad 2 "--n2 is required" "$GLINT" fresnel --n1 1 --cos-i 0.5
bad 2 "exactly one of --theta-i-deg and --cos-i" "$GLINT" fresnel --n1 1 --n2 1.5
bad 2 "exactly one of --theta-i-deg and --cos-i" "$GLINT" fresnel --n1 1 --n2 1.5 --cos-i 0.5 --theta-i-deg 60
for n in 0 -0 -1.5 -1e-300 nan inf -inf 1e400; do
  bad 3 "--n1 must be a finite refractive index > 0" "$GLINT" fresnel --n1 "$n" --n2 1.5 --cos-i 0.5
  bad 3 "--n2 must be a finite refractive index > 0" "$GLINT" fresnel --n1 1.5 --n2 "$n" --cos-i 0.5
done
for n in abc 1.5x ""; do
  bad 2 "--n1" "$GLINT" fresnel --n1 "$n" --n2 1.5 --cos-i 0.5
done
# indices whose squares overflow or underflow double precision
for n in 1e200 1e-200; do
  bad 3 "--n1 .*refractive index" "$GLINT" fresnel --n1 "$n" --n2 1 --cos-i 0.5
  bad 3 "--n2 .*refractive index" "$GLINT" fresnel --n1 1 --n2 "$n" --cos-i 0.5
done
for c in -0.1 1.0000001 2 nan; do
  bad 3 "--cos-i" "$GLINT" fresnel --n1 1 --n2 1.5 --cos-i "$c"
done
for d in -1 90.5 180 nan inf; do
  bad 3 "--theta-i-deg" "$GLINT" fresnel --n1 1 --n2 1.5 --theta-i-deg "$d"
done
bad 2 "--bogus" "$GLINT" fresnel --n1 1 --n2 1.5 --cos-i 0.5 --bogus
bad 2 "--cos-i" "$GLINT" fresnel --n1 1 --n2 1.5 --cos-i

# ---- curves
bad 2 "usage" "$GLINT" curves
bad 2 "unknown curve 'bogus'" "$GLINT" curves bogus --n1 1 --n2 1.5
bad 2 "--n2 is required" "$GLINT" curves fresnel --n1 1
bad 3 "--n1 .*refractive index" "$GLINT" curves snell --n1 0 --n2 1.5
bad 3 "--n2 .*refractive index" "$GLINT" curves fresnel --n1 1 --n2 -2
for s in 0 -1 91 nan; do
  bad 3 "--step-deg must be in" "$GLINT" curves fresnel --n1 1 --n2 1.5 --step-deg "$s"
done
# a step so small that the row count overflows: refused at once, not looped over
for s in 1e-300 4.9e-324 1e-9; do
  bad 3 "--step-deg" "$GLINT" curves snell --n1 1 --n2 1.5 --step-deg "$s"
done
bad 2 "--absorption expects three numbers" "$GLINT" curves beer --absorption 1,2 --max-distance 1
bad 2 "--absorption" "$GLINT" curves beer --absorption 1,2,x --max-distance 1
bad 3 "--absorption components must be finite and >= 0" "$GLINT" curves beer --absorption -1,2,3 --max-distance 1
bad 3 "--absorption" "$GLINT" curves beer --absorption nan,2,3 --max-distance 1
for d in 0 -1 inf nan; do
  bad 3 "--max-distance" "$GLINT" curves beer --absorption 1,2,3 --max-distance "$d"
done
for n in 0 1.5 -3 1e12; do
  bad 3 "--steps" "$GLINT" curves beer --absorption 1,2,3 --max-distance 1 --steps "$n"
done
bad 2 "--n1" "$GLINT" curves beer --absorption 1,2,3 --max-distance 1 --n1 1.5
bad 4 "dir.csv: is a directory" "$GLINT" curves fresnel --n1 1 --n2 1.5 -o "$W/dir.csv"
bad 4 "/proc/glint-curve.csv" "$GLINT" curves fresnel --n1 1 --n2 1.5 -o /proc/glint-curve.csv

# ---- export-pov
bad 2 "needs a scene" "$GLINT" export-pov
bad 2 "'--bogus'" "$GLINT" export-pov "$S" --bogus
bad 2 "--width must be between" "$GLINT" export-pov "$S" --width 0
bad 2 "--depth" "$GLINT" export-pov "$S" --depth -1
bad 4 "missing.yaml" "$GLINT" export-pov "$W/missing.yaml"
bad 4 "dir.pov: is a directory" "$GLINT" export-pov "$S" -o "$W/dir.pov"
bad 4 "/proc/glint-scene.pov" "$GLINT" export-pov "$S" -o /proc/glint-scene.pov
bad 3 "empty" "$GLINT" export-pov "$W/empty.yaml" -o "$W/e.pov"

# ---- compare
"$GLINT" render "$S" --width 8 --height 6 --quiet -o "$W/a.exr" || fail "render of a.exr failed"
echo "not an image" > "$W/junk.png"
bad 2 "needs two images" "$GLINT" compare
bad 2 "needs two images" "$GLINT" compare "$W/a.exr"
bad 4 "missing.exr" "$GLINT" compare "$W/missing.exr" "$W/a.exr"
bad 4 "junk.png" "$GLINT" compare "$W/junk.png" "$W/a.exr"
bad 4 "dir.exr" "$GLINT" compare "$W/dir.exr" "$W/a.exr"
for opt in --warnthresh --failthresh --hardfail; do
  bad 2 "$opt" "$GLINT" compare "$W/a.exr" "$W/a.exr" $opt nan
  bad 2 "$opt" "$GLINT" compare "$W/a.exr" "$W/a.exr" $opt -1
  bad 2 "$opt" "$GLINT" compare "$W/a.exr" "$W/a.exr" $opt x
done
bad 2 "--failpercent" "$GLINT" compare "$W/a.exr" "$W/a.exr" --failpercent 200
bad 2 "--failpercent" "$GLINT" compare "$W/a.exr" "$W/a.exr" --failpercent -1
bad 2 "'--bogus'" "$GLINT" compare "$W/a.exr" "$W/a.exr" --bogus
bad 4 "dir.png: is a directory" "$GLINT" compare "$W/a.exr" "$W/a.exr" --diff "$W/dir.png"
bad 4 "/proc/glint-diff.png" "$GLINT" compare "$W/a.exr" "$W/a.exr" --diff /proc/glint-diff.png

echo "$checks checks, $failures failed"
[ "$failures" -eq 0 ]
