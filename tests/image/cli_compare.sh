#!/usr/bin/env bash
# `glint compare`: exit codes (0 pass, 1 fail, 2 usage, 3 sizes differ, 4
# unreadable), the report lines, --json and --diff. Images are made here with
# OpenImageIO's oiiotool.
set -u
: "${GLINT_EXE:?GLINT_EXE must name the glint executable}"
work=$(mktemp -d /tmp/glint_cli_compare.XXXXXX)
trap 'rm -rf "$work"' EXIT
cd "$work" || exit 1
failures=0

fail() { echo "FAIL: $*"; failures=$((failures + 1)); }

# expect CODE cmd...: runs cmd, checks its exit status, keeps its output in out.txt
expect() {
    local want=$1
    shift
    "$@" >out.txt 2>err.txt
    local got=$?
    if [ "$got" -ne "$want" ]; then
        fail "'$*' exited $got, expected $want"
        sed 's/^/  stdout: /' out.txt
        sed 's/^/  stderr: /' err.txt
    fi
}

# 8 x 4 grey 0.5; B differs at (3, 2) in G by 0.25; C is another size.
oiiotool --pattern constant:color=0.5,0.5,0.5 8x4 3 -d float -o a.exr || exit 1
oiiotool a.exr --fill:color=0.5,0.75,0.5 1x1+3+2 -d float -o b.exr || exit 1
oiiotool --pattern constant:color=0.5,0.5,0.5 8x5 3 -d float -o c.exr || exit 1
echo "not an image" > junk.png

# pass: identical images
expect 0 "$GLINT_EXE" compare a.exr a.exr
grep -qx 'PASS' out.txt || fail "identical images do not print PASS"
grep -q 'Max error  = 0$' out.txt || fail "identical images: max error is not 0"

# fail: one pixel, found where it is
expect 1 "$GLINT_EXE" compare a.exr b.exr
grep -qx 'FAIL' out.txt || fail "a one-pixel difference does not print FAIL"
grep -q 'Max error  = 0.25 @ (3, 2, G)' out.txt || fail "max error or its location is wrong"
grep -q '  1 pixels (3.12%) over 1e-06' out.txt || fail "pixel count over threshold is wrong"

# thresholds decide: 1 of 32 pixels = 3.125 % fails
expect 0 "$GLINT_EXE" compare a.exr b.exr --failpercent 3.125
expect 1 "$GLINT_EXE" compare a.exr b.exr --failpercent 3.1
expect 0 "$GLINT_EXE" compare a.exr b.exr --failthresh 0.25
expect 1 "$GLINT_EXE" compare a.exr b.exr --failpercent 100 --hardfail 0.2
expect 0 "$GLINT_EXE" compare a.exr b.exr --failpercent 100 --hardfail inf

# --json: one object with the metrics
expect 1 "$GLINT_EXE" compare a.exr b.exr --json
python3 - out.txt <<'EOF' || fail "--json output is not the expected JSON"
import json, sys
d = json.load(open(sys.argv[1]))
assert d["max_error"] == 0.25, d
assert (d["max_x"], d["max_y"], d["max_channel"]) == (3, 2, "G"), d
assert d["nfail"] == 1 and d["nwarn"] == 1, d
assert abs(d["mean_error"] - 0.25 / 96) < 1e-15, d
assert d["pass"] is False and d["hardfail"] is None, d
EOF

# --diff writes a heat map (and replaces it atomically)
expect 1 "$GLINT_EXE" compare a.exr b.exr --diff d.png --diff-scale 0.5
[ -s d.png ] || fail "--diff did not write d.png"
oiiotool --info d.png | grep -q '320 x   47, 3 channel, uint8 png' || fail "heat map size or format is wrong"
expect 1 "$GLINT_EXE" compare a.exr b.exr --diff d.png --diff-map heat
expect 4 "$GLINT_EXE" compare a.exr b.exr --diff "$work/no/such/dir/d.png"

# usage errors: 2
expect 2 "$GLINT_EXE" compare a.exr
expect 2 "$GLINT_EXE" compare a.exr b.exr c.exr
expect 2 "$GLINT_EXE" compare a.exr b.exr --failthresh
expect 2 "$GLINT_EXE" compare a.exr b.exr --failthresh abc
expect 2 "$GLINT_EXE" compare a.exr b.exr --failthresh -1
expect 2 "$GLINT_EXE" compare a.exr b.exr --failpercent 101
expect 2 "$GLINT_EXE" compare a.exr b.exr --diff-scale 0 --diff d.png
expect 2 "$GLINT_EXE" compare a.exr b.exr --diff-map rainbow --diff d.png
expect 2 "$GLINT_EXE" compare a.exr b.exr --bogus
expect 2 "$GLINT_EXE" compare a.exr b.exr --diff-scale 1

# sizes differ: 3
expect 3 "$GLINT_EXE" compare a.exr c.exr
grep -q 'differ in size' err.txt || fail "size mismatch message missing"

# unreadable images: 4, with the path in the message
expect 4 "$GLINT_EXE" compare a.exr missing.exr
grep -q 'missing.exr' err.txt || fail "missing file not named"
expect 4 "$GLINT_EXE" compare junk.png a.exr
grep -q 'junk.png' err.txt || fail "unreadable file not named"
expect 4 "$GLINT_EXE" compare "$work" a.exr

# --help: 0, with the usage line
expect 0 "$GLINT_EXE" compare --help
grep -q 'usage: glint compare A B' out.txt || fail "--help has no usage line"

if [ "$failures" -ne 0 ]; then
    echo "$failures check(s) failed"
    exit 1
fi
echo "all glint compare CLI checks passed"
