#!/usr/bin/env bash
# `glint compare` against OpenImageIO's idiff on the same image pairs: the report
# lines (mean, RMS, PSNR, max error with location and values, pixel counts over
# the thresholds) must be the same text, and the verdicts must agree (idiff's
# PASS and WARNING are glint's PASS, its FAILURE is glint's FAIL).
set -u
: "${GLINT_EXE:?GLINT_EXE must name the glint executable}"
command -v idiff >/dev/null || { echo "idiff (openimageio-tools) is not installed"; exit 1; }
work=$(mktemp -d /tmp/glint_idiff.XXXXXX)
trap 'rm -rf "$work"' EXIT
cd "$work" || exit 1
failures=0

# A float gradient and the same with Gaussian noise (sigma 0.05) added; a
# 16-bit PNG pair quantized from them (codes divided by 65535 on reading).
oiiotool --pattern fill:topleft=0,0,0:topright=1,0,0:bottomleft=0,1,0:bottomright=1,1,1 \
    96x64 3 -d float -o g1.exr || exit 1
oiiotool g1.exr --pattern noise:type=gaussian:mean=0:stddev=0.05:seed=7 96x64 3 --add \
    -d float -o g2.exr || exit 1
oiiotool g1.exr -d uint16 -o p1.png || exit 1
oiiotool g2.exr --clamp:min=0:max=1 -d uint16 -o p2.png || exit 1

# check ARGS...: the same thresholds to both tools on g1/g2 and p1/p2
check() {
    local pair
    for pair in "g1.exr g2.exr" "p1.png p2.png"; do
        local a=${pair% *} b=${pair#* }
        idiff -v "${idiff_args[@]}" "$a" "$b" >idiff.txt 2>&1
        local irc=$?
        "$GLINT_EXE" compare "$a" "$b" "${glint_args[@]}" >glint.txt 2>&1
        local grc=$?
        # the metric lines, without idiff's verdict line
        grep -E '^  (Mean|RMS|Peak|Max)|pixels \(' idiff.txt >i.lines
        grep -E '^  (Mean|RMS|Peak|Max)|pixels \(' glint.txt >g.lines
        if [ ! -s i.lines ] || ! diff -u i.lines g.lines; then
            echo "FAIL: metric lines differ for $a $b (${glint_args[*]})"
            cat idiff.txt glint.txt
            failures=$((failures + 1))
        fi
        local want
        case $irc in 0 | 1) want=0 ;; 2) want=1 ;; *) want=x ;; esac
        if [ "$want" != "$grc" ]; then
            echo "FAIL: idiff exit $irc but glint exit $grc for $a $b (${glint_args[*]})"
            failures=$((failures + 1))
        fi
        echo "$a $b ${glint_args[*]}: idiff $irc, glint $grc"
    done
}

idiff_args=(); glint_args=(); check
idiff_args=(-warn 0.01 -fail 0.1 -failpercent 5); glint_args=(--warnthresh 0.01 --failthresh 0.1 --failpercent 5); check
idiff_args=(-warn 0.01 -fail 0.1 -failpercent 20); glint_args=(--warnthresh 0.01 --failthresh 0.1 --failpercent 20); check
idiff_args=(-fail 0.05 -failpercent 100 -hardfail 0.15); glint_args=(--failthresh 0.05 --failpercent 100 --hardfail 0.15); check
idiff_args=(-fail 0.05 -failpercent 100 -hardfail 0.5); glint_args=(--failthresh 0.05 --failpercent 100 --hardfail 0.5); check
idiff_args=(-fail 0.3); glint_args=(--failthresh 0.3); check

# One known difference, by design: idiff 2.4 passes whenever no pixel is over
# failthresh (its -allowfailures 0 check comes first), so a hardfail below
# failthresh is ignored. glint keeps hardfail's documented meaning ("any one
# difference above it fails"). Check that the metrics still agree and that the
# verdicts differ exactly there.
idiff -v -fail 0.3 -hardfail 0.1 g1.exr g2.exr >idiff.txt 2>&1
irc=$?
"$GLINT_EXE" compare g1.exr g2.exr --failthresh 0.3 --hardfail 0.1 >glint.txt 2>&1
grc=$?
if ! grep -q '^  0 pixels (0%) over 0.3$' idiff.txt || [ "$irc" -ne 0 ] || [ "$grc" -ne 1 ]; then
    echo "FAIL: hardfail below failthresh: idiff exit $irc (expected 0), glint exit $grc (expected 1)"
    cat idiff.txt glint.txt
    failures=$((failures + 1))
fi

if [ "$failures" -ne 0 ]; then
    echo "$failures check(s) failed"
    exit 1
fi
echo "glint compare agrees with idiff"
